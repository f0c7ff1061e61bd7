"""The Campbell explorer, headless: a control change must redraw the right physics in place.

Reference values come from ``ritzedu.campbell(...).critical_speeds()`` run in the
test on the changed rotor — the full Ritz model, by a different code path from
the explorer's reduced sweep and secant refinement.
"""

import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("ipywidgets")

import ritzedu as rz  # noqa: E402
from ritzedu.tables import format_value  # noqa: E402
from ritzedu.widgets import CampbellExplorer, Explorer  # noqa: E402


def test_import_ritzedu_stays_light():
    code = ("import sys, ritzedu; heavy = [m for m in ('ipywidgets', 'matplotlib') if m in sys.modules]; "
            "assert not heavy, heavy")
    subprocess.run([sys.executable, "-c", code], check=True)


@pytest.fixture(scope="module")
def explorer():
    return CampbellExplorer("lee2002", terms=10, max_speed=50.0, count=100)


def reference(rotor, speeds, basis="free-free-eb", terms=10):
    """The full model's Campbell result for ``rotor`` (independent of the explorer)."""
    return rz.campbell(rz.assemble(rotor, basis, terms), speeds=speeds)


def assert_matches(explorer, full):
    ref = full.critical_speeds()
    got = explorer.critical
    assert len(got) == len(ref), f"explorer has {len(got)} critical speeds, campbell {len(ref)}"
    np.testing.assert_allclose(got.speeds, ref.speeds, rtol=1e-8)
    np.testing.assert_allclose([c.log_decrement for c in got], [c.log_decrement for c in ref], rtol=1e-6)
    assert [c.whirl for c in got] == [c.whirl for c in ref]
    # the table widget shows these numbers
    for c in ref:
        assert format_value(c.speed) in explorer.table.value
    # markers sit on the 1X line at the critical speeds
    xs, ys = explorer.markers.get_data()
    np.testing.assert_allclose(xs, ref.speeds, rtol=1e-8)
    np.testing.assert_allclose(ys, ref.speeds, rtol=1e-7)


def assert_curves_follow(explorer, full):
    """Each drawn point lies on some branch of the full model (reduction error < 1 % of the plot)."""
    frequencies = full.frequencies  # (s, b)
    visible = [line for line in explorer.lines if line.get_visible()]
    assert visible, "no branch drawn"
    for line in visible:
        x, y = (np.asarray(a) for a in line.get_data())
        np.testing.assert_array_equal(x, explorer.speeds)
        gap = np.min(np.abs(frequencies - y[:, None]), axis=1)
        assert gap.max() < 0.01 * explorer.top, f"a drawn branch is {gap.max():.3g} off the full model"


def test_starts_with_the_papers_rotor(explorer):
    assert explorer.error is None
    assert_matches(explorer, reference(rz.load("lee2002"), explorer.speeds))
    np.testing.assert_array_equal(explorer.line_1x.get_data()[1], explorer.speeds)


def test_stiffness_slider_updates_lines_and_table_in_place(explorer):
    figure, ax, lines = explorer.figure, explorer.ax, list(explorer.lines)
    before_table = explorer.table.value
    before_y = np.array(lines[0].get_ydata(), copy=True)
    explorer.controls["kyy"].value = 700.0
    assert explorer.error is None, explorer.error
    assert explorer.table.value != before_table
    assert not np.allclose(explorer.lines[0].get_ydata(), before_y)
    assert explorer.figure is figure and explorer.ax is ax and explorer.lines[: len(lines)] == lines
    changed = rz.load("lee2002").with_bearing(0, kyy=700.0).with_bearing(1, kyy=700.0)
    assert [b.params["kyy"] for b in explorer.rotor.bearings] == [700.0, 700.0]
    full = reference(changed, explorer.speeds)
    assert_matches(explorer, full)
    assert_curves_follow(explorer, full)


def test_damping_terms_and_basis_controls(explorer):
    explorer.set(kyy=407.4, czz=1.0, terms=8, basis="legendre")
    assert explorer.error is None, explorer.error
    changed = rz.load("lee2002").with_bearing(0, czz=1.0).with_bearing(1, czz=1.0)
    assert explorer.rotor.bearings[0].params["kyy"] == 407.4  # back at its start: untouched
    full = reference(changed, explorer.speeds, "legendre", 8)
    assert_matches(explorer, full)
    assert_curves_follow(explorer, full)
    assert "legendre N=8" in explorer.heading.get_text()
    options = explorer.controls["basis"].options
    assert {"free-free-eb", "legendre"} <= set(options) <= set(rz.bases.available())


def test_callback_error_shows_in_the_output_area(explorer, monkeypatch):
    import ritzedu.widgets.campbell as module

    picture = explorer.image.value

    def broken(*args, **kwargs):
        raise RuntimeError("boom from the sweep")

    monkeypatch.setattr(module, "sweep", broken)
    explorer.controls["cyy"].value = 2.0  # must not raise into the caller
    assert isinstance(explorer.error, RuntimeError)
    text = "".join(o.get("text", "") for o in explorer.output.outputs)
    assert "RuntimeError: boom from the sweep" in text
    assert explorer.image.value == picture  # the last good picture stays
    monkeypatch.undo()
    explorer.controls["cyy"].value = 3.0
    assert explorer.error is None and explorer.output.outputs == ()


def test_sliders_can_act_on_one_bearing_only():
    one = CampbellExplorer("lee2002", bearings=[1], count=40)
    one.set(kyy=800.0)
    assert [b.params["kyy"] for b in one.rotor.bearings] == [407.4, 800.0]
    changed = rz.load("lee2002").with_bearing(1, kyy=800.0)
    assert_matches(one, reference(changed, one.speeds))


def test_unknown_basis_is_a_clear_error():
    with pytest.raises(ValueError, match="basis = 'no-such-family'.*free-free-eb"):
        CampbellExplorer("lee2002", basis="no-such-family")


def test_explorer_base_is_shared():
    assert issubclass(CampbellExplorer, Explorer)
    for hook in ("make_controls", "make_figure", "compute", "draw"):
        assert getattr(CampbellExplorer, hook) is not getattr(Explorer, hook)
