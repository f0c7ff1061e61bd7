"""Parameter studies: designs, reproducibility, failing and interrupted samples, continued critical speeds."""

import json
import subprocess
import sys

import numpy as np
import pytest
from scipy import stats

import ritzedu as rz
from ritzedu.studies import StudyError
from ritzedu.studies.sampling import design_samples, parse_variable

VARY = {"bearings[0].kyy": "normal(407.4, 20)", "disks[0].mass_ratio": "uniform(0.45, 0.50)"}


@pytest.fixture(scope="module")
def mc(lee_system):
    return rz.study(lee_system, VARY, samples=24, seed=3, executor="serial", progress=False)


def test_import_ritzedu_stays_light():
    code = "import sys, ritzedu; print([m for m in ('pandas', 'dask', 'tqdm', 'distributed') if m in sys.modules])"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_rows_are_tidy_parameters_then_outputs(mc):
    cols = list(mc.frame.columns)
    assert cols[:3] == ["sample", "bearings[0].kyy", "disks[0].mass_ratio"]
    assert cols[3:9] == [f"critical_speed_{i}" for i in range(1, 7)] and cols[-1] == "error"
    assert len(mc.frame) == 24 and mc.frame["error"].isna().all()
    assert mc.frame["disks[0].mass_ratio"].between(0.45, 0.50).all()


def test_same_seed_same_rows_other_seed_other_rows(lee_system, mc):
    again = rz.study(lee_system, VARY, samples=24, seed=3, executor="serial", progress=False)
    assert again.frame.equals(mc.frame)
    other = rz.study(lee_system, VARY, samples=24, seed=4, executor="serial", progress=False)
    assert not np.allclose(other.frame["bearings[0].kyy"], mc.frame["bearings[0].kyy"])


def test_continued_critical_speeds_equal_campbell_ones_on_perturbed_samples(lee_system, mc):
    """The Newton continuation per sample against an independent full Campbell sweep + Brent."""
    for i in (0, 7, 19):
        row = mc.frame.iloc[i]
        rotor = lee_system.rotor.with_bearing(0, kyy=row["bearings[0].kyy"])
        rotor = rz.model.edit.with_parameter(rotor, "disks[0].mass_ratio", row["disks[0].mass_ratio"])
        found = rz.find_critical_speeds(rz.assemble(rotor, "free-free-eb", 10), max_speed=50.0, count=201).speeds
        continued = row[[f"critical_speed_{k}" for k in range(1, 7)]].to_numpy(dtype=float)
        assert found.size == 6
        assert np.allclose(continued, found, rtol=1e-8, atol=0)
        assert row["method"] == "newton"


def test_large_changes_follow_the_modes_through_the_veering(lee_system):
    """Doubling and quadrupling k_yy carries it past k_zz = 651.9: the y and z modes mix and the
    nominal shapes no longer match. The continuation moves k_yy in steps (homotopy); the speeds it
    finds are the Campbell sweep's, assigned to modes by identity (so not in ascending order)."""
    result = rz.study(lee_system, {"bearings[*].kyy": [800.0, 1600.0]}, design="grid", executor="serial",
                      progress=False)
    cols = [f"critical_speed_{k}" for k in range(1, 7)]
    for _, row in result.frame.iterrows():
        rotor = rz.model.edit.with_parameter(lee_system.rotor, "bearings[*].kyy", row["bearings[*].kyy"])
        found = rz.find_critical_speeds(rz.assemble(rotor, "free-free-eb", 10), max_speed=50.0, count=201).speeds
        assert row["method"] == "homotopy"
        assert np.allclose(np.sort(row[cols].to_numpy(dtype=float)), found, rtol=1e-8, atol=0)
    assert result.frame["critical_speed_4"][0] > result.frame["critical_speed_5"][0]  # two modes crossed


def test_first_order_estimate_is_close_for_small_tolerances(mc):
    """Within +-5 % of kyy and +-5 % of the disk mass the critical speeds are nearly linear."""
    first = mc.first_order()
    err = (first - mc.frame[first.columns]).abs().to_numpy() / mc.frame[first.columns].to_numpy()
    assert err.max() < 2e-3


def test_a_failing_sample_records_its_error_and_the_others_survive(lee_system):
    def touchy(system):
        mu = system.rotor.disks[0].mass_ratio
        if mu > 0.49:
            raise RuntimeError("too heavy")
        return {"mass": mu}

    result = rz.study(lee_system, {"disks[0].mass_ratio": [0.46, 0.495, 0.47]}, design="grid", analysis=touchy,
                      executor="serial", progress=False)
    assert list(result.frame["error"].notna()) == [False, True, False]
    assert "too heavy" in result.frame["error"][1] and np.isnan(result.frame["mass"][1])
    assert list(result.frame["mass"][[0, 2]]) == [0.46, 0.47]


def test_an_interrupted_study_returns_the_rows_it_has(lee_system):
    def stop_at_third(system):
        if system.rotor.disks[0].mass_ratio == 0.47:
            raise KeyboardInterrupt
        return {"mass": system.rotor.disks[0].mass_ratio}

    result = rz.study(lee_system, {"disks[0].mass_ratio": [0.45, 0.46, 0.47, 0.48]}, design="grid",
                      analysis=stop_at_third, executor="serial", progress=False)
    assert result.interrupted and list(result.frame["mass"]) == [0.45, 0.46]


def test_designs():
    a = parse_variable("p", "uniform(0, 1)")
    b = parse_variable("q", [1.0, 2.0, 3.0])
    grid = design_samples([a, b], "grid", samples=4)
    assert grid.shape == (12, 2) and np.allclose(np.unique(grid[:, 0]), [0.125, 0.375, 0.625, 0.875])
    lhs = design_samples([a, parse_variable("r", stats.norm(0, 1))], "latin-hypercube", samples=10, seed=1)
    # one sample in each tenth of the uniform's range: the defining property of a Latin hypercube
    assert sorted(np.floor(lhs[:, 0] * 10).astype(int)) == list(range(10))
    mc = design_samples([a, b], "monte-carlo", samples=50, seed=2)
    assert set(mc[:, 1]) <= {1.0, 2.0, 3.0} and np.all((0 <= mc[:, 0]) & (mc[:, 0] <= 1))


def test_stability_study_continues_the_onset_speed():
    system = rz.assemble(rz.load("crosscoupled"), "free-free-eb", 10)
    result = rz.study(system, {"bearings[*].kyz[1]": "uniform(22, 28)"}, samples=4, seed=1, analysis="stability",
                      executor="serial", progress=False, max_speed=30.0)
    assert (result.frame["method"] == "newton").all()
    for _, row in result.frame.iterrows():  # an independent full stability sweep of the sample
        rotor = rz.model.edit.with_parameter(system.rotor, "bearings[*].kyz[1]", row["bearings[*].kyz[1]"])
        onset = rz.stability(rz.assemble(rotor, "free-free-eb", 10), max_speed=30.0, count=121).onset_speed
        assert row["onset_speed"] == pytest.approx(onset, rel=1e-8)


def test_unbalance_and_campbell_studies_give_bands(lee_system):
    import matplotlib

    matplotlib.use("Agg")
    unb = rz.study(lee_system, {"bearings[*].cyy": [4.0, 6.0]}, design="grid", analysis="unbalance",
                   speeds=np.linspace(1.0, 8.0, 30), executor="serial", progress=False)
    assert unb.curves["unbalance"].shape == (2, 30)
    assert unb.frame["peak_amplitude"][0] > unb.frame["peak_amplitude"][1]  # less damping, higher peak
    unb.plot(kind="bands")
    camp = rz.study(lee_system, {"bearings[0].kyy": [400.0, 415.0]}, design="grid", analysis="campbell",
                    max_speed=10.0, count=21, executor="serial", progress=False)
    assert camp.curves["campbell"].shape == (2, 21, 8)
    camp.plot(kind="bands")
    for kind in ("histogram", "tornado", "scatter"):
        camp.plot(kind=kind)


def test_study_result_protocol(mc):
    data = mc.to_dict()
    json.dumps(data, allow_nan=False)
    assert data["rows"][0]["sample"] == 0 and len(data["rows"]) == 24
    assert "critical_speed_1" in str(mc)
    assert "critical_speed_1" in mc.summary().index


@pytest.mark.parametrize("vary, match", [
    ({"bearings[0].kxy": [1.0]}, "kxy"),
    ({"disks[2].mass_ratio": [1.0]}, "out of range"),
    ({"bearings[0].kyy": "gauss(1, 2)"}, "unknown distribution"),
    ({"bearings[0].kyy": "normal(1)"}, "takes 2 numbers"),
    ({"bearings[0].kyy": "uniform(5, 1)"}, "LOW < HIGH"),
    ({"bearings[0].kyy": [-5.0, 10.0]}, "outside the parameter's range"),
    ({"disks[0].mass_ratio": "uniform(-0.1, 0.4)"}, "outside the parameter's range"),
])
def test_bad_study_inputs_raise_study_errors(lee_system, vary, match):
    with pytest.raises(ValueError, match=match):
        rz.study(lee_system, vary, samples=2, progress=False)


def test_unknown_design_and_analysis(lee_system):
    with pytest.raises(StudyError, match="design"):
        rz.study(lee_system, VARY, design="sobol", samples=2, progress=False)
    with pytest.raises(StudyError, match="analysis"):
        rz.study(lee_system, VARY, analysis="modal", samples=2, progress=False)


def test_a_misspelt_analysis_option_is_named(lee_system):
    with pytest.raises(StudyError, match="max_sped"):
        rz.study(lee_system, VARY, samples=2, progress=False, max_sped=30.0)
