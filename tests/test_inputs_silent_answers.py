"""Inputs that gave a silently wrong answer (issue 22, 2): each is now right, or refused.

Each test is one example of the issue, deterministic, and fails on the code before the fix.
"""

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.analysis.crossing import sign_brackets
from ritzedu.model.edit import with_parameter


# -- a critical speed exactly on a grid speed ------------------------------------------------------------
def test_a_critical_speed_on_a_grid_node_is_found():
    rotor = with_parameter(rz.load("lee2002"), "bearings[1].x", 0.5592884736056256)
    camp = rz.campbell(rotor, max_speed=70.48856882957108, count=301)
    # the example: with the round-off of the build it was found on, one branch crossed 1X
    # exactly at a grid speed (gap == 0.0) and the crossing was dropped. Whether a given build's
    # round-off lands exactly on zero again is luck, so the exact zero itself is tested on sampled
    # values (test_sign_brackets_keep_exact_zeros, and the property test in test_inputs_fuzz.py);
    # here, the example's critical speed is found whatever the last bit does
    gap = camp.frequencies - camp.speeds[:, None]
    assert np.min(np.abs(gap)) < 1e-9  # still (all but) on a grid node
    speeds = [c.speed for c in camp.critical_speeds()]
    assert any(abs(s - 46.99238) < 1e-4 for s in speeds), speeds


@pytest.mark.parametrize("values, brackets", [
    ([1.0, 0.0, -1.0], [(0, 2)]),          # a zero between opposite signs: a root on the node
    ([1.0, 0.0, 0.0, -1.0], [(0, 3)]),
    ([1.0, 0.0, 1.0], []),                 # touches the axis: no crossing
    ([1.0, -1.0, np.nan, -1.0, 1.0], [(0, 1), (3, 4)]),  # NaN never brackets
    ([1.0, 2.0, 0.0], []),                 # zeros at the ends (a mode without frequency at speed 0)
    ([0.0, -1.0, -2.0], []),
    ([0.0, 0.0, 0.0], []),
])
def test_sign_brackets_keep_exact_zeros(values, brackets):
    assert sign_brackets(values) == brackets


# -- a study's unbalance peak is the refined peak, and speeds mean what they mean in unbalance_response --------
@pytest.fixture(scope="module")
def lee10():
    return rz.assemble(rz.load("lee2002"), "free-free-eb", 10)


def test_a_study_reports_the_refined_unbalance_peak(lee10):
    study = rz.study(lee10, {"bearings[0].kyy": [407.4]}, design="grid", analysis="unbalance", max_speed=45.0)
    refined = max(p.magnitude for p in rz.unbalance_response(lee10, (0.5, 45.0)).peaks["v"])
    assert study.frame["peak_amplitude"][0] == pytest.approx(refined, rel=1e-9)


def test_a_study_reads_a_speed_pair_as_a_range_as_unbalance_response_does(lee10):
    study = rz.study(lee10, {"bearings[0].kyy": [407.4]}, design="grid", analysis="unbalance", speeds=(1, 45))
    x = study.curve_x["unbalance"]
    assert x.size == 200 and x[0] == 1.0 and x[-1] == 45.0
    refined = max(p.magnitude for p in rz.unbalance_response(lee10, (1, 45)).peaks["v"])
    assert study.frame["peak_amplitude"][0] == pytest.approx(refined, rel=1e-9)


# -- one resonance is one peak ------------------------------------------------------------------------------
def test_round_off_jitter_on_one_resonance_is_one_peak(lee10):
    response = rz.unbalance_response(lee10, "0.1:45", damping_scale=1e6)
    for name in ("v", "w"):
        speeds = np.array([p.speed for p in response.peaks[name]])
        assert np.all(np.diff(speeds) > 1e-6 * speeds[1:]), speeds  # it listed 33.1335 seven times


# -- the command line searches the grid the API searches ---------------------------------------------------
def test_the_command_line_finds_the_critical_speeds_find_critical_speeds_finds(tmp_path, capsys):
    import json

    from ritzedu.cli import main

    rotor = with_parameter(rz.load("lee2002"), "shaft.internal_damping", 0.002)
    rz.save(rotor, tmp_path / "m.toml")
    assert main(["critical", str(tmp_path / "m.toml"), "--basis", "legendre", "--terms", "8", "--all-modes",
                 "--json"]) == 0
    cli = [c["speed"] for c in json.loads(capsys.readouterr().out)["critical_speeds"]]
    api = rz.find_critical_speeds(rz.assemble(rotor, "legendre", 8), all_modes=True).speeds
    assert np.allclose(cli, api, rtol=1e-9)  # the 0.5 grid of the command line had one fewer


# -- two crossings inside one grid interval -------------------------------------------------------------
def test_two_crossings_inside_one_grid_interval_are_found_at_the_default_grid():
    lee = rz.load("lee2002")

    def stiffening(x):  # bearings that stiffen from 407 to 2e4 between speeds 4.3 and 4.5
        return rz.Bearing(x, "tabulated", {"speeds": [0.0, 4.3, 4.5, 50.0], "kyy": [407.4, 407.4, 2e4, 2e4],
                                           "kzz": [407.4, 407.4, 2e4, 2e4], "cyy": [5.093] * 4, "czz": [5.093] * 4})

    system = rz.assemble(lee.replace(bearings=(stiffening(0.0), stiffening(0.5))), "piecewise-legendre", 8)
    fine = rz.campbell(system, max_speed=50.0, count=2001).critical_speeds().speeds
    assert any(abs(s - 4.3096) < 1e-3 for s in fine) and any(abs(s - 4.4022) < 1e-3 for s in fine)
    for count in (101, 201):  # both lay between the grid speeds 4.0 and 4.5 and were missed
        found = rz.campbell(system, max_speed=50.0, count=count).critical_speeds().speeds
        assert np.allclose(found, fine, rtol=1e-8), (count, found, fine)
