"""Misuse of the public API raises ritzedu's own errors, naming the argument (issue 11, "API").

Each case was found raising a foreign exception (TypeError, IndexError, KeyError, numpy's
errors, AttributeError) or being accepted silently; each must now raise a
:class:`~ritzedu.errors.RitzeduError` subclass (which also subclasses the matching built-in)
whose message names the argument.
"""

import pickle

import numpy as np

import matplotlib
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ritzedu as rz
from ritzedu.errors import RitzeduError, UsageError

matplotlib.use("Agg")


@pytest.fixture(scope="module")
def ctx():
    rotor = rz.load("lee2002")
    system = rz.assemble(rotor, "free-free-eb", 6)
    camp = rz.campbell(system, count=21, max_speed=10.0)
    return {"rotor": rotor, "shaft": rotor.shaft, "system": system, "camp": camp,
            "cs": camp.critical_speeds(), "resp": rz.unbalance_response(system, [1.0, 2.0]),
            "modal": rz.modal(system, 1.0), "u": rz.Unbalance(1.0, 0.4775, 1e-2)}


# (id, call on the context, text the message must contain)
CASES = [
    # the model
    ("Shaft kappa_prime text", lambda c: rz.Shaft("a", 0.02), "kappa_prime"),
    ("Shaft radius beyond limit", lambda c: rz.Shaft(2738.0, 5.0), "radius"),
    ("Shaft external_damping 1e308", lambda c: rz.Shaft(2738.0, 0.02, external_damping=1e308), "external_damping"),
    ("Shaft 400-digit integer", lambda c: rz.Shaft(10**400, 0.02), "kappa_prime"),
    ("Disk name 5", lambda c: rz.Disk(0.5, 1.0, name=5), "name"),
    ("Disk name list", lambda c: rz.Disk(0.5, 1.0, name=[1, 2]), "name"),
    ("Disk mass_ratio 1e300", lambda c: rz.Disk(0.5, 1e300), "mass_ratio"),
    ("Bearing name list", lambda c: rz.Bearing(0.5, "linear", {"kyy": 1.0}, name=[1, 2]), "name"),
    ("Bearing params list", lambda c: rz.Bearing(0.5, "linear", [1, 2]), "params"),
    ("Bearing params None", lambda c: rz.Bearing(0.5, "linear", None), "params"),
    ("Bearing kyy 1e22", lambda c: rz.Bearing(0.5, "linear", {"kyy": 1e22}), "kyy"),
    ("Bearing model 5", lambda c: rz.Bearing(0.5, 5), "model"),
    ("Rotor disks 5", lambda c: rz.Rotor(c["shaft"], disks=5), "disks"),
    ("Rotor disks [5]", lambda c: rz.Rotor(c["shaft"], disks=[5]), "disks[0]"),
    ("Rotor bearings 5", lambda c: rz.Rotor(c["shaft"], bearings=5), "bearings"),
    ("Rotor name 5", lambda c: rz.Rotor(c["shaft"], name=5), "name"),
    ("Scales length text", lambda c: rz.Scales(0.001, length="a"), "length"),
    ("Scales tau 1e300", lambda c: rz.Scales(1e300), "tau"),
    ("from_si bearings 5", lambda c: rz.Rotor.from_si(length=1.0, diameter=0.05, youngs_modulus=2.1e11,
                                                     density=7800.0, poisson_ratio=0.3, bearings=5), "bearings"),
    ("from_si disks [5]", lambda c: rz.Rotor.from_si(length=1.0, diameter=0.05, youngs_modulus=2.1e11,
                                                    density=7800.0, poisson_ratio=0.3, disks=[5]), "disks[0]"),
    ("from_si without density", lambda c: rz.Rotor.from_si(length=1.0, diameter=0.05, youngs_modulus=2.1e11,
                                                          poisson_ratio=0.3), "density"),
    ("with_bearing index 5", lambda c: c["rotor"].with_bearing(5, kyy=1.0), "index"),
    ("with_bearing index -1", lambda c: c["rotor"].with_bearing(-1, kyy=1.0), "index"),
    ("with_bearing index text", lambda c: c["rotor"].with_bearing("a", kyy=1.0), "index"),
    ("replace misspelt field", lambda c: c["rotor"].replace(disk=()), "'disk' (did you mean 'disks'?)"),
    ("params are read-only", lambda c: c["rotor"].bearings[0].params.__setitem__("kyy", -1e6), "read-only"),
    ("params update refused", lambda c: c["rotor"].bearings[0].params.update(kyy=-1e6), "read-only"),
    # files
    ("load an integer", lambda c: rz.load(5), "model = 5"),
    ("loads bytes", lambda c: rz.loads(b"name = 'x'"), "TOML text"),
    ("save into a missing folder", lambda c: rz.save(c["rotor"], "/nonexistent-dir/x.toml"), "/nonexistent-dir/x.toml"),
    ("dumps a string", lambda c: rz.dumps("rotor"), "rotor"),
    # assembly
    ("assemble a name", lambda c: rz.assemble("lee2002"), "rotor"),
    ("assemble terms 2.5", lambda c: rz.assemble(c["rotor"], terms=2.5), "terms"),
    ("assemble points -1", lambda c: rz.assemble(c["rotor"], points=-1), "points"),
    ("assemble misspelt keyword", lambda c: rz.assemble(c["rotor"], term=4), "'term' (did you mean 'terms'?)"),
    # keywords with a RitzSystem
    ("unbalance= for unbalances=", lambda c: rz.unbalance_response(c["system"], [1.0, 2.0], unbalance=[c["u"]]),
     "'unbalance' (did you mean 'unbalances'?)"),
    ("campbell basis with a system", lambda c: rz.campbell(c["system"], basis="legendre", count=3), "basis"),
    ("modal terms with a system", lambda c: rz.modal(c["system"], 1.0, terms=8), "terms"),
    ("modal rotation_terms with a system", lambda c: rz.modal(c["system"], 1.0, rotation_terms=3), "rotation_terms"),
    ("modal unknown keyword", lambda c: rz.modal(c["system"], 1.0, sped=2.0), "'sped'"),
    ("find_critical_speeds unknown keyword", lambda c: rz.find_critical_speeds(c["system"], max_speeds=5), "max_speeds"),
    ("modal of an integer", lambda c: rz.modal(5, 1.0), "model"),
    # speeds
    ("modal speed text", lambda c: rz.modal(c["system"], "fast"), "speed"),
    ("modal speed 1e300", lambda c: rz.modal(c["system"], 1e300), "speed"),
    ("modal form", lambda c: rz.modal(c["system"], 1.0, form="x"), "form"),
    ("campbell max_speed -5", lambda c: rz.campbell(c["system"], max_speed=-5), "max_speed"),
    ("campbell count 1", lambda c: rz.campbell(c["system"], count=1), "count"),
    ("campbell count 2.7", lambda c: rz.campbell(c["system"], count=2.7), "count"),
    ("campbell 2-D speeds", lambda c: rz.campbell(c["system"], speeds=[[0.0, 1.0], [2.0, 3.0]]), "speeds"),
    ("campbell speeds 0:1e300:5", lambda c: rz.campbell(c["system"], speeds="0:1e300:5"), "STOP"),
    ("campbell text speeds", lambda c: rz.campbell(c["system"], speeds=["a", "b"]), "speeds"),
    ("campbell speeds integer", lambda c: rz.campbell(c["system"], speeds=5), "speeds"),
    ("campbell count beyond budget", lambda c: rz.campbell(c["system"], count=10**8), "RITZEDU_MEMORY_LIMIT"),
    ("speeds beyond the sweep limit", lambda c: rz.unbalance_response(c["system"], "0:1:100000000"),
     "RITZEDU_SPEEDS_LIMIT"),
    ("stability tolerance text", lambda c: rz.stability(c["system"], tolerance="x", count=5), "tolerance"),
    ("stability_map values text", lambda c: rz.stability_map(c["rotor"], "bearings[0].kyy", "ab", count=5,
                                                            terms=4), "values"),
    # indices and stations
    ("critical_speeds orders text", lambda c: c["camp"].critical_speeds(orders="1"), "orders"),
    ("critical_speeds branch 99", lambda c: c["camp"].critical_speeds(branches=[99]), "branches"),
    ("critical_speeds branch -1", lambda c: c["camp"].critical_speeds(branches=[-1]), "branches"),
    ("campbell to_dict branch -3", lambda c: c["camp"].to_dict(branches=[-3]), "branches"),
    ("branch_whirl 99", lambda c: c["camp"].branch_whirl(99), "branch"),
    ("modal table -1", lambda c: c["modal"].table(-1), "rows"),
    ("mode_shape x 1.5", lambda c: rz.mode_shape(c["system"], 1.0, x=1.5), "x = 1.5"),
    ("mode_shape x text", lambda c: rz.mode_shape(c["system"], 1.0, x="a"), "x"),
    ("mode_shape normalize", lambda c: rz.mode_shape(c["system"], 1.0, normalize="x"), "normalize"),
    ("mode_shape at 1.5", lambda c: rz.mode_shape(c["system"], 1.0).at(1.5), "x = 1.5"),
    ("mode_shape plot kind", lambda c: rz.mode_shape(c["system"], 1.0).plot(kind="x"), "kind"),
    ("critical_mode_shapes which 99", lambda c: rz.critical_mode_shapes(c["cs"], which=99), "which"),
    ("critical_mode_shapes which -1", lambda c: rz.critical_mode_shapes(c["cs"], which=-1), "which"),
    ("unbalances integer", lambda c: rz.unbalance_response(c["system"], [1.0, 2.0], unbalances=5), "unbalances"),
    ("response to_dict x 1.5", lambda c: c["resp"].to_dict(1.5), "x = 1.5"),
    ("response magnitude x 1.5", lambda c: c["resp"].magnitude(1.5), "x = 1.5"),
    ("response plot x 1.5", lambda c: c["resp"].plot(x=1.5), "x = 1.5"),
    ("response field name", lambda c: c["resp"].magnitude(1.0, name="q"), "field"),
    ("campbell plot units", lambda c: c["camp"].plot(units="furlong"), "units"),
    ("convergence_study unknown keyword", lambda c: rz.convergence_study(c["rotor"], terms=[4], foo=1), "'foo'"),
]


def test_there_are_at_least_45_misuse_cases():
    assert len(CASES) >= 45


@pytest.mark.parametrize("call, named", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_misuse_raises_a_ritzedu_error_naming_the_argument(ctx, call, named):
    with pytest.raises(RitzeduError) as info:
        call(ctx)
    assert named in str(info.value)
    assert "\n" not in str(info.value)


def test_a_misspelt_keyword_is_also_a_type_error_as_python_would_raise():
    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 4)
    with pytest.raises(TypeError, match="valid keywords: .*unbalances"):
        rz.unbalance_response(system, [1.0, 2.0], unbalance=[rz.Unbalance(1.0, 0.4775, 1e-2)])


def test_keywords_that_match_the_system_passed_are_accepted():
    system = rz.assemble(rz.load("lee2002"), "legendre", 6)
    assert rz.modal(system, 1.0, basis="legendre", terms=6).system is system


def test_models_are_immutable_and_hashable_values():
    rotor = rz.load("lee2002")
    with pytest.raises(TypeError):
        rotor.bearings[0].params["kyy"] = -1e6
    assert rotor.bearings[0].params["kyy"] == 407.4
    assert hash(rotor) == hash(rz.load("lee2002")) and {rotor: 1}[rz.load("lee2002")] == 1
    changed = rotor.with_bearing(0, kyy=500.0)
    assert changed.bearings[0].params["kyy"] == 500.0 and rotor.bearings[0].params["kyy"] == 407.4
    assert hash(changed) != hash(rotor)
    copy = pickle.loads(pickle.dumps(rotor))
    assert copy == rotor and hash(copy) == hash(rotor)


def test_usage_errors_are_both_type_and_value_errors():
    assert issubclass(UsageError, TypeError) and issubclass(UsageError, ValueError)


# -- issue 22 ---------------------------------------------------------------------------------------
CASES_22 = [
    ("load a 5000-character name", lambda c: rz.load("a" * 5000), "model = "),
    ("load a name with NUL", lambda c: rz.load("lee\x002002"), "model = "),
    ("tabulated file outside the folder", lambda c: rz.Bearing(0.5, "tabulated", {"file": "/etc/passwd"}),
     "file = '/etc/passwd': outside the model's folder"),
    ("tabulated file ../", lambda c: rz.Bearing(0.5, "tabulated", {"file": "../../t.csv"}), "outside"),
    ("loads with an absolute table path", lambda c: rz.loads(
        '[shaft]\nkappa_prime = 2738.0\nradius = 0.025\n[[bearings]]\nx = 0.0\nmodel = "tabulated"\n'
        'file = "/proc/self/environ"\n'), "bearings[0] (model 'tabulated'): file = '/proc/self/environ'"),
]


def _study(c):
    if "study" not in c:
        c["study"] = rz.study(c["system"], {"bearings[0].kyy": [400.0, 420.0]}, design="grid", samples=2,
                              max_speed=10.0)
    return c["study"]


def _shut_down_pool():
    from concurrent.futures import ThreadPoolExecutor

    pool = ThreadPoolExecutor(1)
    pool.shutdown()
    return pool


KYY = {"bearings[0].kyy": "normal(407.4, 20)"}
CASES_22 += [
    ("save to None", lambda c: rz.save(c["rotor"], None), "path = None"),
    ("save to ''", lambda c: rz.save(c["rotor"], ""), "path = ''"),
    ("study seed -1", lambda c: rz.study(c["system"], KYY, samples=2, seed=-1), "seed = -1: must be >= 0"),
    ("study seed 1.5", lambda c: rz.study(c["system"], KYY, samples=2, seed=1.5), "seed = 1.5"),
    ("study seed text", lambda c: rz.study(c["system"], KYY, samples=2, seed="abc"), "seed = 'abc'"),
    ("study executor 'threads'", lambda c: rz.study(c["system"], KYY, samples=2, executor="threads"), "executor"),
    ("study executor True", lambda c: rz.study(c["system"], KYY, samples=2, executor=True), "executor = True"),
    ("study executor -1", lambda c: rz.study(c["system"], KYY, samples=2, executor=-1), "executor = -1"),
    ("study executor shut down", lambda c: rz.study(c["system"], KYY, samples=2, seed=1, max_speed=5.0,
                                                    executor=_shut_down_pool()), "takes no more work"),
    ("study executor 24 workers", lambda c: rz.study(c["system"], KYY, samples=2, executor=24),
     "beyond the memory limit"),
    ("study samples 999999999", lambda c: rz.study(c["system"], KYY, samples=999999999), "RITZEDU_SAMPLES_LIMIT"),
    ("study grid 1000 x 1000", lambda c: rz.study(c["system"], {**KYY, "bearings[1].kyy": "uniform(600, 700)"},
                                                  design="grid", samples=1000), "1000000 rows"),
    ("study paths [0] and [00]", lambda c: rz.study(c["system"], {"bearings[0].kyy": [1000.0],
                                                                  "bearings[00].kyy": [100.0]}, design="grid"),
     "'bearings[0].kyy' and 'bearings[00].kyy' both set bearings[0].kyy"),
    ("study paths [*] and [0]", lambda c: rz.study(c["system"], {"bearings[*].kyy": [1000.0],
                                                                 "bearings[0].kyy": [100.0]}, design="grid"),
     "both set bearings[0].kyy"),
    ("study paths kyy[1] and kyy", lambda c: rz.study(c["system"], {"bearings.kyy": [1.0],
                                                                    "bearings[1].kyy": [2.0]}, design="grid"),
     "both set bearings[1].kyy"),
    ("study histogram unknown column", lambda c: _study(c).plot_histogram(columns=["nope"]), "columns = 'nope'"),
    ("study scatter unknown x", lambda c: _study(c).plot_scatter(x="nope"), "x = 'nope'"),
    ("study tornado index 99", lambda c: _study(c).plot_tornado(index=99), "index = 99"),
    ("campbell plot branch 99", lambda c: c["camp"].plot(branches=[99]), "branches = 99"),
    ("convergence plot critical 99", lambda c: rz.convergence_study(c["rotor"], terms=[4, 5], count=11,
                                                                    max_speed=10.0).plot(critical=99),
     "critical = 99: expected a critical speed number from 1 to"),
    ("convergence plot critical 0", lambda c: rz.convergence_study(c["rotor"], terms=[4, 5], count=11,
                                                                   max_speed=10.0).plot(critical=0), "critical = 0"),
    ("convergence plot kind", lambda c: rz.convergence_study(c["rotor"], terms=[4, 5], count=11,
                                                             max_speed=10.0).plot(kind="x"), "kind = 'x'"),
    ("stability plot branch -1", lambda c: rz.stability(c["system"], max_speed=5.0, count=5).plot(branches=[-1]),
     "branches = -1"),
    ("critical_speed_sensitivity floats", lambda c: rz.critical_speed_sensitivity(
        c["system"], ["bearings[0].kyy"], critical_speeds=[4.0]), "critical_speeds: 4.0 is not a critical speed"),
    ("assemble_fem a name", lambda c: rz.assemble_fem("lee2002"), "rotor = 'lee2002'"),
    ("radius 1e-9", lambda c: rz.modal(rz.assemble(c["rotor"].replace(shaft=rz.Shaft(2738.0, 1e-9)),
                                                   "free-free-eb", 6), 1.0), "mass matrix M"),
    ("campbell max_speed nan", lambda c: rz.campbell(c["system"], max_speed=float("nan")), "max_speed = nan"),
    ("FE stations 1e-9 apart", lambda c: rz.assemble_fem(c["rotor"].replace(
        disks=c["rotor"].disks + (rz.Disk(0.5 + 1e-9, 0.1),)), 40), "stations x = 0.5 and x = 0.500000001"),
    ("study max_speed nan", lambda c: rz.study(c["system"], {"bearings[0].kyy": [400.0]}, design="grid",
                                               max_speed=float("nan")), "max_speed = nan"),
    ("study unbalance max_speed nan", lambda c: rz.study(c["system"], {"bearings[0].kyy": [400.0]}, design="grid",
                                                         analysis="unbalance", max_speed=float("nan")),
     "max_speed = nan"),
    ("critical_speed_sensitivity max_speed nan", lambda c: rz.critical_speed_sensitivity(
        c["system"], ["bearings[0].kyy"], max_speed=float("nan")), "max_speed = nan"),
    ("eccentricity 1e308", lambda c: rz.unbalance_response(c["system"], [1.0, 2.0], eccentricity=1e308),
     "eccentricity = 1e+308: beyond the limit 1"),
    ("eccentricity 5e-324", lambda c: rz.unbalance_response(c["system"], [1.0, 2.0], eccentricity=5e-324),
     "eccentricity = 5e-324: below 1e-100"),
    ("assemble piecewise points=4", lambda c: rz.assemble(c["rotor"], "piecewise-legendre", 10, points=4),
     "points = 4: below the 6 Gauss points"),
    ("assemble legendre N=12 points=5", lambda c: rz.assemble(c["rotor"], "legendre", 12, points=5),
     "points = 5: below the 12 Gauss points"),
]


@pytest.mark.parametrize("call, named", [c[1:] for c in CASES_22], ids=[c[0] for c in CASES_22])
def test_issue_22_misuse_raises_a_ritzedu_error_naming_the_argument(ctx, call, named):
    test_misuse_raises_a_ritzedu_error_naming_the_argument(ctx, call, named)


def test_a_study_of_repeated_paths_never_labels_one_value_and_computes_another():
    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 6)
    with pytest.raises(RitzeduError, match="both set bearings"):
        rz.study(system, {"bearings[0].kyy": [1000.0], "bearings[00].kyy": [100.0]}, design="grid")
    two = rz.study(system, {"bearings[0].kyy": [1000.0], "bearings[1].kyy": [100.0]}, design="grid", max_speed=20.0)
    assert list(two.frame["bearings[0].kyy"]) == [1000.0] and list(two.frame["bearings[1].kyy"]) == [100.0]


def test_issue_22_coarse_beyond_the_speed_budget_is_refused_before_solving(ctx):
    with pytest.raises(RitzeduError, match="coarse = 10000000: 10000000 speeds, beyond the limit"):
        rz.unbalance_response(ctx["system"], (1.0, 45.0), coarse=10 ** 7)


# -- issue 20, item 6: selectors of result tables and JSON, array-like bearing inputs ------------------------
def _tabulated(**change):
    params = {"speeds": [0.0, 1.0], "kyy": [1.0, 2.0], "kzz": [1.0, 2.0]}
    params.update(change)
    return rz.Bearing(0.0, "tabulated", params)


CASES_20 = [
    # the issue's examples: a TypeError from slicing, numpy's "iteration over a 0-d array"
    ("response table at text", lambda c: c["resp"].table(at="x"), "at = 'x'"),
    ("response table rows text", lambda c: c["resp"].table("x"), "rows = 'x'"),
    ("tabulated speeds 0-d array", lambda c: _tabulated(speeds=np.array(1.0)), "speeds: expected a list of numbers"),
    # the class: every table's rows, every station selector, every branch selector
    ("response table rows -1", lambda c: c["resp"].table(rows=-1), "rows = -1"),
    ("response table rows 2.5", lambda c: c["resp"].table(rows=2.5), "rows = 2.5"),
    ("response table two stations", lambda c: c["resp"].table(x=[0.5, 1.0]), "expected one station"),
    ("response table x and at", lambda c: c["resp"].table(x=1.0, at=0.5), "give the station once"),
    ("response to_dict at 2", lambda c: c["resp"].to_dict(at=2.0), "at = 2.0"),
    ("response peaks table rows text", lambda c: c["resp"].peaks.table("x"), "rows = 'x'"),
    ("campbell table rows text", lambda c: c["camp"].table("x"), "rows = 'x'"),
    ("critical table rows -1", lambda c: c["cs"].table(-1), "rows = -1"),
    ("campbell to_dict branches text", lambda c: c["camp"].to_dict(branches="ab"), "branches = 'ab'"),
    ("campbell to_dict branches float", lambda c: c["camp"].to_dict(branches=2.0), "branches = 2.0"),
    # array-like bearing inputs: shape, dtype, finiteness, each naming the field
    ("tabulated kyy 0-d array", lambda c: _tabulated(kyy=np.array(5.0)), "kyy: expected a list of numbers"),
    ("tabulated speeds 2-d array", lambda c: _tabulated(speeds=np.array([[0.0, 1.0]])), "speeds: expected a list"),
    ("tabulated kzz complex", lambda c: _tabulated(kzz=np.array([1.0, 2j])), "kzz: expected a list"),
    ("tabulated kzz strings", lambda c: _tabulated(kzz=np.array(["a", "b"])), "dtype"),
    ("tabulated speeds set", lambda c: _tabulated(speeds={0.0, 1.0}), "speeds = "),
    ("tabulated speeds nan", lambda c: _tabulated(speeds=np.array([0.0, np.nan])), "speeds[1] = nan"),
    ("tabulated kyy inf", lambda c: _tabulated(kyy=np.array([1.0, np.inf])), "kyy[1] = inf"),
    ("linear kyy array", lambda c: rz.Bearing(0.0, "linear", {"kyy": np.array([1.0, 2.0])}), "kyy: expected one"),
]


@pytest.mark.parametrize("call, named", [c[1:] for c in CASES_20], ids=[c[0] for c in CASES_20])
def test_issue_20_misuse_raises_a_ritzedu_error_naming_the_argument(ctx, call, named):
    test_misuse_raises_a_ritzedu_error_naming_the_argument(ctx, call, named)


def test_issue_20_array_likes_that_are_well_formed_are_accepted(ctx):
    """1-d numeric arrays, ranges and a 0-d array for a single number are values, not misuse."""
    b = _tabulated(speeds=np.array([0.0, 1.0]), kyy=np.array([1, 2]), kzz=range(1, 3))
    assert b.params["speeds"] == (0.0, 1.0) and b.params["kzz"] == (1.0, 2.0)
    assert rz.Bearing(0.0, "linear", {"kyy": np.array(3.0)}).params["kyy"] == 3.0
    assert ctx["resp"].table(at=1.0) == ctx["resp"].table(x=1.0)
    assert len(ctx["camp"].to_dict(branches=1)["branches"]) == 1


# -- issue 20 item 10: hangs and raw errors in the Python API ------------------------------------------
def test_a_lambda_analysis_on_the_automatic_pool_runs_serially_with_a_warning(monkeypatch):
    # the issue: samples=400 with the default executor hung in the process pool, or raised a bare
    # PicklingError; the threshold and the core count are lowered/raised here so the pool is chosen
    from ritzedu.studies import executors

    monkeypatch.setattr(executors, "POOL_THRESHOLD", 4)
    monkeypatch.setattr(executors.os, "cpu_count", lambda: 2)
    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 4)
    with pytest.warns(rz.errors.RitzeduWarning, match="analysis = .*lambda.* cannot be sent to worker processes.*"
                                                      "serially"):
        result = rz.study(system, KYY, samples=6, seed=1, analysis=lambda s: {"n": s.n}, progress=False)
    assert list(result.frame["n"]) == [system.n] * 6 and result.frame["error"].isna().all()


def test_a_lambda_analysis_on_a_pool_asked_for_is_a_clear_error_before_any_sample():
    import time

    from ritzedu.studies.sampling import StudyError

    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 4)

    def local(s):
        return {"n": s.n}

    for func in (lambda s: {"n": s.n}, local):
        start = time.perf_counter()
        with pytest.raises(StudyError, match="analysis = .*cannot be sent.*module level.*executor='serial'"):
            rz.study(system, KYY, samples=6, seed=1, analysis=func, executor=2, progress=False)
        assert time.perf_counter() - start < 10  # refused at once, never waiting on the pool


def test_a_lambda_analysis_runs_on_threads_and_serially():
    from concurrent.futures import ThreadPoolExecutor

    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 4)
    with ThreadPoolExecutor(2) as pool:
        threads = rz.study(system, KYY, samples=3, seed=1, analysis=lambda s: {"n": s.n}, executor=pool)
    serial = rz.study(system, KYY, samples=3, seed=1, analysis=lambda s: {"n": s.n}, executor="serial")
    assert list(threads.frame["n"]) == list(serial.frame["n"]) == [system.n] * 3


def test_assemble_fem_beyond_the_memory_budget_is_refused_before_allocating(ctx):
    # the issue: assemble_fem(rotor, 80 and more) on a rotor of close stations raised a bare MemoryError
    from ritzedu.errors import BudgetError

    with pytest.raises(BudgetError, match="elements = 100000: the finite-element model with 400004 coordinates "
                                          "would need about .*use fewer elements"):
        rz.assemble_fem(ctx["rotor"], 100000)
    close = ctx["rotor"].replace(disks=ctx["rotor"].disks + (rz.Disk(0.5 + 2e-6, 0.1),))
    assert rz.assemble_fem(close, 80).n == 4 * 81  # within the budget: built


# -- issue 22 (b): plot helpers check their arguments (a bad cmap was a raw matplotlib error) ----------------
PLOT_CASES = [
    ("stability map cmap", lambda c: c["smap"].plot(cmap="nope"), "cmap = 'nope'"),
    ("stability map cmap 5", lambda c: c["smap"].plot(cmap=5), "cmap = 5: expected a matplotlib colormap"),
    ("stability map label", lambda c: c["smap"].plot(label=5), "label = 5"),
    ("stability map ax", lambda c: c["smap"].plot(ax=3), "ax = 3: expected a matplotlib Axes"),
    ("stability map unknown keyword", lambda c: c["smap"].plot(camp="x"), "unknown argument 'camp' (did you mean 'cmap'?)"),
    ("campbell max_frequency text", lambda c: c["camp"].plot(max_frequency="a"), "max_frequency = 'a'"),
    ("campbell orders text", lambda c: c["camp"].plot(orders="x"), "orders = 'x'"),
    ("stability max_frequency", lambda c: rz.stability(c["system"], max_speed=5.0, count=5).plot(max_frequency=-1),
     "max_frequency = -1"),
    ("unbalance log", lambda c: c["resp"].plot(log="maybe"), "log = 'maybe': expected True or False"),
    ("unbalance labels", lambda c: c["resp"].plot(labels=3), "labels = 3"),
    ("rotor labels", lambda c: c["rotor"].plot(labels="x"), "labels = 'x'"),
]


@pytest.fixture(scope="module")
def plot_ctx(ctx):
    out = dict(ctx)
    out["smap"] = rz.stability_map(ctx["system"], "bearings[0].kyy", [300.0, 400.0], max_speed=5.0, count=5)
    return out


@pytest.mark.parametrize("call, named", [c[1:] for c in PLOT_CASES], ids=[c[0] for c in PLOT_CASES])
def test_plot_helpers_refuse_bad_arguments_naming_them(plot_ctx, call, named):
    import matplotlib.pyplot as plt

    try:
        test_misuse_raises_a_ritzedu_error_naming_the_argument(plot_ctx, call, named)
    finally:
        plt.close("all")


BAD_PLOT_VALUES = ["nope", 5, -1, 0, 1.5, float("nan"), True, [], ("a",), {"a": 1}, (0.5, 2.0), [1, 2]]
PLOT_KEYWORDS = ["ax", "cmap", "color", "max_frequency", "orders", "label", "labels", "count", "bins", "log",
                 "unwrap", "peaks", "stations", "bogus", "x", "units", "critical"]


@settings(max_examples=40, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(which=st.sampled_from(["camp", "smap", "resp", "rotor", "stab"]), keyword=st.sampled_from(PLOT_KEYWORDS),
       value=st.sampled_from(BAD_PLOT_VALUES))
def test_any_bad_plot_argument_is_a_ritzedu_error_never_a_foreign_one(plot_ctx, which, keyword, value):
    import matplotlib.pyplot as plt

    target = plot_ctx[which] if which != "stab" else rz.stability(plot_ctx["system"], max_speed=5.0, count=5)
    try:
        target.plot(**{keyword: value})
    except RitzeduError as exc:
        assert keyword in str(exc), str(exc)  # the argument is named
    except Exception as exc:  # noqa: BLE001 - the point of the test
        pytest.fail(f"{which}.plot({keyword}={value!r}) raised a foreign {type(exc).__name__}: {exc}")
    finally:
        plt.close("all")


# -- the docs helper's cases: a raw numpy/Python error, or bad input accepted silently -----------------
CASES_INPUTS = [
    # the five cases found
    ("plot_ellipse_parameters a number", lambda c: _plot_ellipse(3.0),
     "shapes = 3.0: expected a ModeShape (from rz.mode_shape) or a non-empty list of them"),
    ("local_maxima low text", lambda c: c["resp"].local_maxima(1.0, low="a"), "low = 'a': expected a real number"),
    ("Supports plane q", lambda c: rz.Supports().plane("q"), "plane = 'q': expected one of 'y', 'z'"),
    ("RitzSystem K text", lambda c: c["system"].K("a"), "speed = 'a': expected a real number"),
    ("with_damping_scale -1", lambda c: c["system"].with_damping_scale(-1), "factor = -1.0: must be zero or positive"),
    # the class: every speed, factor, count, flag, name and result argument of the same kind
    ("with_damping_scale nan", lambda c: c["system"].with_damping_scale(float("nan")), "factor = nan"),
    ("K nan", lambda c: c["system"].K(float("nan")), "speed = nan: must be a finite number"),
    ("C text", lambda c: c["system"].C("a"), "speed = 'a'"),
    ("matrices -1", lambda c: c["system"].matrices(-1.0), "speed = -1.0: expected a speed from 0 to 1e6"),
    ("bearing_matrices None", lambda c: c["system"].bearing_matrices(None), "speed = None"),
    ("state_matrix list", lambda c: c["system"].state_matrix([1.0, 2.0]), "speed = [1.0, 2.0]"),
    ("has_rigid_body_freedom text", lambda c: c["system"].has_rigid_body_freedom("a"), "speed = 'a'"),
    ("field_values list", lambda c: c["system"].field_values(0.5, ["v"]), "field = ['v']"),
    ("field_values x True", lambda c: c["system"].field_values(True, "v"), "x = True"),
    ("local_maxima high list", lambda c: c["resp"].local_maxima(1.0, high=[1, 2]), "high = [1, 2]"),
    ("magnitude field list", lambda c: c["resp"].magnitude(1.0, ["v"]), "field = ['v']"),
    ("phase_deg unwrap text", lambda c: c["resp"].phase_deg(1.0, "v", "yes"), "unwrap = 'yes': expected True or False"),
    ("response orbit speed text", lambda c: c["resp"].orbit(1.0, "a"), "speed = 'a'"),
    ("response orbit count -1", lambda c: c["resp"].orbit(1.0, 1.0, -1), "count = -1: must be >= 2"),
    ("mode orbit count text", lambda c: rz.mode_shape(c["system"], 1.0).orbit(0.5, "a"), "count = 'a'"),
    ("frequencies_in list", lambda c: c["modal"].frequencies_in(["Hz"]), "unit = ['Hz']"),
    ("speeds_in list", lambda c: c["cs"].speeds_in(["Hz"]), "unit = ['Hz']"),
    ("vectors_at 2.5", lambda c: c["camp"].vectors_at(2.5), "i = 2.5"),
    ("vectors_at 99", lambda c: c["camp"].vectors_at(99), "i = 99"),
    ("critical_speeds xtol -1", lambda c: c["camp"].critical_speeds(xtol=-1), "xtol = -1.0: must be positive"),
    ("critical_speeds all_modes text", lambda c: c["camp"].critical_speeds(all_modes="no"), "all_modes = 'no'"),
    ("plot_campbell a system", lambda c: _plot("plot_campbell", c["system"]), "result = <RitzSystem"),
    ("plot_mode_3d a number", lambda c: _plot("plot_mode_3d", 3.0), "shape = 3.0: expected a ModeShape"),
    ("plot_rotor a name", lambda c: _plot("plot_rotor", "lee2002"), "rotor = 'lee2002': expected a Rotor"),
    ("plot_stability a campbell", lambda c: _plot("plot_stability", c["camp"]), "result = "),
    ("plot_response_orbits a list", lambda c: _plot("plot_response_orbits", [c["resp"]], 1.0),
     "response = [<"),
]


def _plot(name, *args):
    import matplotlib.pyplot as plt

    from ritzedu import plotting

    try:
        return getattr(plotting, name)(*args)
    finally:
        plt.close("all")


def _plot_ellipse(shapes):
    return _plot("plot_ellipse_parameters", shapes)


@pytest.mark.parametrize("call, named", [c[1:] for c in CASES_INPUTS], ids=[c[0] for c in CASES_INPUTS])
def test_method_arguments_raise_a_ritzedu_error_naming_them(ctx, call, named):
    test_misuse_raises_a_ritzedu_error_naming_the_argument(ctx, call, named)


def test_plot_ellipse_parameters_takes_one_shape_as_a_list_of_one(ctx):
    """As plot_unbalance_response: one ModeShape alone draws exactly what ``[shape]`` draws."""
    shape = rz.mode_shape(ctx["system"], 1.0)
    one, listed = _plot_ellipse(shape), _plot_ellipse([shape])
    lines = [[np.asarray(line.get_ydata()) for line in a.get_lines()] for a in (*one, *listed)]
    assert len(lines[0]) >= 1 and all(len(a) == len(b) for a, b in zip(lines[:3], lines[3:]))
    for a, b in zip(lines[:3], lines[3:]):
        for u, v in zip(a, b):
            np.testing.assert_array_equal(u, v)
