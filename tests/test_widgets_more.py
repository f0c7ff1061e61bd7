"""The mode, unbalance and convergence explorers, headless: a control change redraws the right physics.

Each reference is computed here with ritzedu's public API on the changed inputs
(``rz.mode_shape``, ``rz.unbalance_response``, ``rz.convergence_study``), not read
back from the explorer; where possible by a different route (the unbalance
explorer uses the direct solve, Eq. 37: the test uses the modal route, Eq. 34).
"""

import numpy as np
import pytest

pytest.importorskip("ipywidgets")

import ritzedu as rz  # noqa: E402
from ritzedu.widgets import ConvergenceExplorer, Explorer, ModeExplorer, UnbalanceExplorer  # noqa: E402


@pytest.fixture(autouse=True, scope="module")
def one_blas_thread():
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):
        yield


@pytest.fixture(scope="module")
def system():
    return rz.assemble(rz.load("lee2002"), "free-free-eb", 10)


def output_text(explorer):
    return "".join(o.get("text", "") for o in explorer.output.outputs)


# -- mode and whirl viewer ------------------------------------------------------------------
@pytest.fixture(scope="module")
def modes(system):
    return ModeExplorer(system, speed=4.0, mode=1, stations="0, 1", points=41)


def test_mode_viewer_speed_and_mode_change_the_ellipse_curves(modes, system):
    figure, line_a = modes.figure, modes.line_a
    before = np.array(modes.line_a.get_ydata(), copy=True)
    modes.set(speed=30.0, mode=4)
    assert modes.error is None, modes.error
    assert modes.figure is figure and modes.line_a is line_a
    ref = rz.mode_shape(system, 30.0, 3, x=np.linspace(0.0, 1.0, 41))
    assert not np.allclose(modes.line_a.get_ydata(), before)
    np.testing.assert_allclose(modes.line_a.get_ydata(), ref.a, atol=1e-9)
    np.testing.assert_allclose(modes.line_b.get_ydata(), ref.b, atol=1e-9)
    theta_drawn = np.asarray(modes.line_theta.get_ydata(), float)
    finite = np.isfinite(ref.theta_deg)
    np.testing.assert_allclose(theta_drawn[finite], ref.theta_deg[finite], atol=1e-6)
    assert f"frequency {ref.frequency:.4g}" in modes.heading.get_text()
    assert ref.whirl in modes.heading.get_text()
    assert max(ref.a) == pytest.approx(1.0)  # peak normalisation: the drawn a reaches 1


def test_mode_viewer_orbits_at_the_chosen_stations(modes, system):
    modes.controls["stations"].value = "0.25, 0.5, 1"
    assert modes.error is None, modes.error
    visible = [line for line in modes.orbit_lines if line.get_visible()]
    assert len(visible) == 3
    ref = rz.mode_shape(system, modes.controls["speed"].value, modes.controls["mode"].value - 1)
    y, z = ref.orbit([0.25, 0.5, 1.0])
    for line, yi, zi in zip(visible, y, z):
        np.testing.assert_allclose(line.get_xdata(), yi, atol=1e-9)
        np.testing.assert_allclose(line.get_ydata(), zi, atol=1e-9)
    # the orbit's half-axes are the ellipse's a and |b| at that station
    a, b, _ = ref.ellipse_at(np.array([0.5]))
    radius = np.hypot(y[1], z[1])
    assert radius.max() == pytest.approx(a[0], rel=1e-3) and radius.min() == pytest.approx(abs(b[0]), abs=1e-3)


def test_mode_viewer_bad_stations_show_in_the_output_area(modes):
    picture = modes.image.value
    modes.controls["stations"].value = "0.5, two"
    assert isinstance(modes.error, ValueError)
    assert "stations" in output_text(modes)
    assert modes.image.value == picture
    modes.controls["stations"].value = "0, 1"
    assert modes.error is None and modes.output.outputs == ()


# -- unbalance explorer -----------------------------------------------------------------------
@pytest.fixture(scope="module")
def unbalance(system):
    return UnbalanceExplorer(system, max_speed=50.0, count=101)


def reference_response(system, explorer, damping_scale, position, method="modal"):
    u = rz.Unbalance(position, system.rotor.disks[0].mass_ratio, 1e-3)
    return rz.unbalance_response(system, explorer.speeds, unbalances=(u,), damping_scale=damping_scale,
                                 method=method)


def test_unbalance_damping_scale_changes_magnitude_and_phase(unbalance, system):
    lines = dict(unbalance.lines)
    before = np.array(unbalance.lines["v", "magnitude"].get_ydata(), copy=True)
    unbalance.controls["damping_scale"].value = 0.01
    assert unbalance.error is None, unbalance.error
    assert unbalance.lines == lines  # same artists, new data
    ref = reference_response(system, unbalance, 0.01, 1.0)
    for name in ("v", "w"):
        np.testing.assert_allclose(unbalance.lines[name, "magnitude"].get_ydata(), ref.magnitude(1.0, name),
                                   rtol=1e-7, atol=1e-15)
        np.testing.assert_allclose(unbalance.lines[name, "phase"].get_ydata(), ref.phase_deg(1.0, name), atol=1e-5)
    # 1 % damping: the resonance peaks rise about a hundredfold (the curves are resolved, issue 10)
    assert np.max(unbalance.lines["v", "magnitude"].get_ydata()) > 30 * np.max(before)
    # with 1 % damping the four resonances between 25 and 45 show (paper, Section 6)
    assert np.sum((unbalance.peaks > 25) & (unbalance.peaks < 45)) >= 4
    for s in unbalance.peaks:
        assert f"{s:.4g}" in unbalance.table.value
    # the curve reaches the refined 1 % peak of |w(1)| near 4.175: 25.47 (issue 10 item 3, the maximum
    # of the direct solve refined independently in tests/test_sweeps.py)
    w = np.asarray(unbalance.lines["w", "magnitude"].get_ydata())
    assert w.max() == pytest.approx(25.47, abs=0.005)
    assert w.max() == max(p.magnitude for p in unbalance.response.peaks["w"])


def test_unbalance_position_and_station(unbalance, system):
    unbalance.set(damping_scale=1.0, position=0.25, at=0.75)
    assert unbalance.error is None, unbalance.error
    ref = reference_response(system, unbalance, 1.0, 0.25)
    np.testing.assert_allclose(unbalance.lines["w", "magnitude"].get_ydata(), ref.magnitude(0.75, "w"),
                               rtol=1e-7, atol=1e-15)
    np.testing.assert_array_equal(unbalance.peaks, ref.local_maxima(0.75, "v"))
    assert "unbalance at x = 0.25, response at x = 0.75" in unbalance.heading.get_text()


def test_unbalance_error_shows_in_the_output_area(unbalance, monkeypatch):
    import ritzedu.response as response

    def broken(*args, **kwargs):
        raise RuntimeError("boom from the solver")

    monkeypatch.setattr(response, "unbalance_response", broken)
    unbalance.controls["at"].value = 0.5
    assert isinstance(unbalance.error, RuntimeError)
    assert "RuntimeError: boom from the solver" in output_text(unbalance)
    monkeypatch.undo()
    unbalance.controls["at"].value = 1.0
    assert unbalance.error is None


# -- convergence explorer -------------------------------------------------------------------------
@pytest.fixture(scope="module")
def convergence():
    return ConvergenceExplorer("lee2002", bases=("free-free-eb",), terms=(4, 8), count=26,
                               reference=("piecewise-legendre", 10))


def test_convergence_families_and_range(convergence):
    reference = rz.campbell(rz.assemble(rz.load("lee2002"), "piecewise-legendre", 10), max_speed=50.0,
                            count=26).critical_speeds()
    np.testing.assert_allclose(convergence.reference_speeds, reference.speeds, rtol=1e-10)
    c = reference.speeds.size
    convergence.set(bases=("free-free-eb", "legendre"), terms=(6, 10))
    assert convergence.error is None, convergence.error
    visible = [line for line in convergence.lines if line.get_visible()]
    assert len(visible) == 2 * c
    for i, family in enumerate(("free-free-eb", "legendre")):
        ref = rz.convergence_study("lee2002", bases=(family,), terms=(6, 8, 10), count=26, reference=reference)
        for j in range(c):
            x, y = (np.asarray(a, float) for a in visible[i * c + j].get_data())
            np.testing.assert_array_equal(x, [6, 8, 10])
            np.testing.assert_allclose(y, ref.speeds[family][:, j], rtol=1e-10)
        assert f"<td>{family}</td><td>10</td><td>{np.nanmax(ref.errors(family)[-1]):.3g}</td>" in convergence.table.value


def test_convergence_relative_view(convergence):
    convergence.set(bases=("free-free-eb",), terms=(6, 10), view="relative difference")
    assert convergence.error is None, convergence.error
    assert convergence.ax.get_yscale() == "log"
    ref = rz.convergence_study("lee2002", bases=("free-free-eb",), terms=(6, 8, 10), count=26,
                               reference=convergence.reference_speeds)
    y = np.asarray(convergence.lines[0].get_ydata(), float)
    np.testing.assert_allclose(y, ref.errors("free-free-eb")[:, 0], rtol=1e-8)
    convergence.set(view="critical speeds")
    assert convergence.ax.get_yscale() == "linear"


def test_convergence_no_family_is_an_error_in_the_output_area(convergence):
    convergence.controls["bases"].value = ()
    assert isinstance(convergence.error, ValueError)
    assert "choose at least one basis family" in output_text(convergence)
    convergence.controls["bases"].value = ("free-free-eb",)
    assert convergence.error is None


def test_all_are_explorers():
    for cls in (ModeExplorer, UnbalanceExplorer, ConvergenceExplorer):
        assert issubclass(cls, Explorer)
        for hook in ("make_controls", "make_figure", "compute", "draw"):
            assert getattr(cls, hook) is not getattr(Explorer, hook)


def test_the_static_view_is_the_live_picture_with_its_tables_and_a_live_in_jupyterlab_note(unbalance):
    """What the course book shows (no kernel, no widget JavaScript): the same picture, as a PNG."""
    import base64
    import io
    import re

    from PIL import Image

    bundle = unbalance._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle  # JupyterLab still gets the live widget
    page = bundle["text/html"]
    png = base64.b64decode(re.search(r'src="data:image/png;base64,([^"]+)"', page).group(1))
    static = Image.open(io.BytesIO(png))
    live = Image.open(io.BytesIO(unbalance.image.value))
    assert static.size == (2 * live.size[0], 2 * live.size[1])  # twice the live resolution

    def curves(image):  # share of strongly coloured pixels: the response curves (axes and text are grey)
        rgb = np.asarray(image.convert("RGB"), dtype=int)
        return float(((rgb.max(axis=-1) - rgb.min(axis=-1)) > 80).mean())

    assert curves(live) > 2e-3  # the live picture has its curves
    assert curves(static) == pytest.approx(curves(live), rel=0.3)  # and so has the static one
    assert "JupyterLab" in page and "http" not in page
    assert unbalance._repr_mimebundle_(exclude={"text/html"}).get("text/html") is None
