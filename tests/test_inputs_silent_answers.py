"""Inputs that gave a silently wrong answer (issue 22, 2): each is now right, or refused.

Each test is one example of the issue, deterministic, and fails on the code before the fix.
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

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


# -- issue 22 (d): heavy disks, light damping: the default grid finds what a dense grid finds ---------------------
def _heavy_rotor(rng, heaviest):
    """Two heavy disks (mass ratio 10^0.5 to 10^heaviest, polar gyration up to twice the transverse) on
    two anisotropic, cross-coupled, lightly damped bearings (c from 1e-4 to 1e-2)."""
    disks = tuple(rz.Disk(float(rng.uniform(0.0, 1.0)), float(10 ** rng.uniform(0.5, heaviest)),
                          polar_gyration=float(g * rng.uniform(0.5, 2.0)), transverse_gyration=float(g))
                  for g in rng.uniform(0.05, 0.4, 2))
    bearings = tuple(rz.Bearing(x, "linear", {"kyy": float(rng.uniform(50, 2000)), "kzz": float(rng.uniform(50, 2000)),
                                              "kyz": float(rng.uniform(-20, 20)), "kzy": float(rng.uniform(-20, 20)),
                                              "cyy": float(10 ** rng.uniform(-4, -2)),
                                              "czz": float(10 ** rng.uniform(-4, -2))})
                     for x in (0.0, float(rng.uniform(0.4, 1.0))))
    return rz.load("lee2002").replace(disks=disks, bearings=bearings)


def test_a_heavy_disk_crossing_where_two_modes_change_character_is_found_at_the_default_grid():
    # found by the property test below (the heavy-disk miss): between the grid speeds 1.75 and
    # 2.0 a backward and a forward mode of the 810-mass-ratio disk, 0.04 apart in frequency, change
    # character; the mode followed from 1.75 became the forward one, which does not cross, and the
    # backward mode's critical speed 1.8935 was dropped. Reference: the 1001-speed grid (steps of 0.05)
    disks = (rz.Disk(0.7427044538885719, 33.676429027918324, 0.4444382378523355, 0.2686633320123803),
             rz.Disk(0.8513410130861883, 810.1097681499433, 0.24279587428640892, 0.23972189206441286))
    bearings = (rz.Bearing(0.0, "linear", {"kyy": 543.9815868313049, "kyz": 13.879848960817824,
                                           "kzy": 17.62411667576145, "kzz": 1268.1805798524742,
                                           "cyy": 0.003379377594676125, "czz": 0.004907052849422036}),
                rz.Bearing(0.8969969787939034, "linear", {"kyy": 1725.4566490728573, "kyz": -13.597686015347472,
                                                          "kzy": -0.08490220124637204, "kzz": 1020.51253495675,
                                                          "cyy": 0.00029290156973522263, "czz": 0.000473923556969427}))
    system = rz.assemble(rz.load("lee2002").replace(disks=disks, bearings=bearings), "legendre", 8)
    found = rz.campbell(system, max_speed=3.0, count=13).critical_speeds()  # the default grid's 0.25 steps
    assert any(abs(c.speed - 1.893533432736) < 1e-8 and c.whirl == "backward" for c in found), found.speeds
    dense = rz.campbell(system, max_speed=3.0, count=61).critical_speeds()
    assert np.allclose(found.speeds, dense.speeds, rtol=1e-8), (found.speeds, dense.speeds)


@pytest.mark.slow
@settings(max_examples=4, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10**6))
def test_heavy_disk_rotors_lose_no_critical_speed_at_the_default_grid(seed):
    """Random heavy-disk rotors (:func:`_heavy_rotor`, disks up to mass ratio 1000), legendre N = 8: the
    critical speeds of the default search grid (search_count: steps of 0.25 up to 50) are those of a
    grid five times denser (reference: the same refinement on the dense grid). Before the fix, one of
    the first two such rotors (random seeds) lost a critical speed at the default grid."""
    from ritzedu.analysis.critical import search_count

    system = rz.assemble(_heavy_rotor(np.random.default_rng(seed), 3.0), "legendre", 8)
    default = rz.campbell(system, max_speed=50.0, count=search_count(50.0)).critical_speeds().speeds
    dense = rz.campbell(system, max_speed=50.0, count=5 * (search_count(50.0) - 1) + 1).critical_speeds().speeds
    assert default.size == dense.size and np.allclose(default, dense, rtol=1e-6), (default, dense)
