"""Error estimates from one assembly (the paper's Section 6): leading blocks, honest and tight bounds.

Reference values: the piecewise-legendre family at N = 30 (exponentially convergent
on these rotors; N = 30 and N = 40 agree to 1e-12), refined by Newton's method, and
cross-checked against the finite-element model (an independent discretisation). The
size-N models for N = 6, 8, 10, 14 are leading blocks of one size-14 assembly per
family; that they equal separate assemblies is itself tested here.
"""

import math

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.convergence.estimate import (CriticalSpeedEstimate, convergence_law, critical_speeds_with_errors,
                                          eigenvalues_with_errors, estimate_critical_speeds, format_with_error)
from ritzedu.convergence.reference import match_speeds
from ritzedu.convergence.tail import RHO_MAX, RHO_MIN, SAFETY, tail_estimate
from ritzedu.convergence.leading import follow_critical_speeds, leading_block
from ritzedu.convergence.rezoning import newton_crossings
from ritzedu.bases.legendre import Legendre
from ritzedu.errors import AnalysisError
from ritzedu.model import Bearing, Disk, Rotor, Shaft, Supports

FAMILIES = ("free-free-eb", "eb-modes", "legendre", "piecewise-legendre", "timoshenko")
SIZES = (6, 8, 10, 14)
GRID = dict(max_speed=48.0, count=49)


pytestmark = pytest.mark.usefixtures("single_blas_thread")


def pinned_disk():
    """Pinned-pinned shaft with one off-centre disk, no bearings: undamped, gyroscopic."""
    return Rotor(Shaft(2738.0, 0.02499), disks=(Disk(0.35, 0.6, 0.12, 0.085),),
                 supports=Supports("pinned", "pinned"), name="pinned-disk")


def three_bearings():
    """Free ends on three anisotropic damped bearings, two disks."""
    def b(x, ky, kz, c):
        return Bearing(x, "linear", dict(kyy=ky, kzz=kz, cyy=c, czz=c))

    return Rotor(Shaft(2738.0, 0.02499), disks=(Disk(0.3, 0.4, 0.07, 0.05), Disk(0.8, 0.3, 0.06, 0.045)),
                 bearings=(b(0.0, 800.0, 1000.0, 3.0), b(0.55, 1500.0, 1300.0, 4.0), b(1.0, 600.0, 900.0, 2.0)),
                 name="three-bearings")


def clamped_free():
    """Clamped-free (overhung) shaft with a disk near the free end."""
    return Rotor(Shaft(2738.0, 0.02499), disks=(Disk(0.7, 0.5, 0.1, 0.07),),
                 supports=Supports("clamped", "free"), name="clamped-free")


ROTORS = {"lee2002": lambda: rz.load("lee2002"), "crosscoupled": lambda: rz.load("crosscoupled"),
          "pinned-disk": pinned_disk, "clamped-free": clamped_free, "three-bearings": three_bearings}
#: the rotors the estimate is checked on: both examples, held ends (pinned, clamped-free), three bearings
CHECKED = tuple(ROTORS)
#: true errors below this fraction of the speed are not measurable (critical speeds are solved to 1e-10)
MEASURABLE = 1e-9


@pytest.fixture(scope="module")
def rotors():
    return {name: make() for name, make in ROTORS.items()}


@pytest.fixture(scope="module")
def references(rotors):
    return {name: newton_crossings(rz.campbell(rz.assemble(r, "piecewise-legendre", 30), **GRID)).speeds
            for name, r in rotors.items()}


@pytest.fixture(scope="module")
def assemblies(rotors):
    out = {}
    for name, r in rotors.items():
        for fam in FAMILIES:
            family = rz.bases.get_family(fam)
            if all(family.supports(f, *r.supports.plane(p)) for f in ("displacement", "rotation") for p in "yz"):
                out[name, fam] = rz.assemble(r, fam, max(SIZES))
    return out


def test_smaller_series_are_leading_blocks_of_one_assembly(rotors):
    for fam in FAMILIES:
        big = rz.assemble(rotors["lee2002"], fam, 12)
        small = rz.assemble(rotors["lee2002"], fam, 7)
        block = leading_block(big, 7)
        assert block.sizes == small.sizes
        for a in ("M", "K_shaft", "G1"):
            np.testing.assert_allclose(getattr(block, a), getattr(small, a), atol=1e-11 * np.abs(getattr(small, a)).max())
        np.testing.assert_allclose(block.K(3.0), small.K(3.0), atol=1e-9 * np.abs(small.K(3.0)).max())
        x = np.linspace(0, 1, 7)
        np.testing.assert_allclose(block.bases["v"].values(x), small.bases["v"].values(x), atol=1e-12)


def test_continuation_in_n_agrees_with_direct_critical_speeds(assemblies):
    system = assemblies["lee2002", "legendre"]
    top = rz.campbell(system, **GRID).critical_speeds()
    ns, speeds, _ = follow_critical_speeds(system, top, [10])
    direct = rz.campbell(leading_block(system, 10), **GRID).critical_speeds().speeds
    np.testing.assert_allclose(speeds[0], direct, rtol=1e-9)


@pytest.fixture(scope="module")
def checked_cases(assemblies, references):
    """(rotor, family, N, estimate, true error) of every critical speed that pairs with a reference one."""
    out = []
    for rotor in CHECKED:
        ref = references[rotor]
        for fam in FAMILIES:
            if (rotor, fam) not in assemblies:
                continue  # e.g. free-free-eb cannot build pinned ends (a BasisError, tested in the basis suite)
            for n in SIZES:
                system = leading_block(assemblies[rotor, fam], n)
                found = newton_crossings(rz.campbell(system, **GRID))  # Brent's refinement agrees: test_rezoning
                est = estimate_critical_speeds(system, found)
                pick = match_speeds(est.speeds, ref, 0.3)
                if n >= 10:  # every reference critical speed is found once the series is fair
                    assert np.all(pick[ref < 0.9 * GRID["max_speed"]] >= 0), f"{rotor} {fam} N={n}"
                out += [(rotor, fam, n, est[i], abs(est[i].speed - ref[k])) for k, i in enumerate(pick) if i >= 0]
    return out


def test_reference_agrees_with_the_finite_element_model(rotors, references):
    # an independent discretisation: 50 Timoshenko elements are within about 3e-5 of the converged speeds
    from ritzedu.fem import assemble_fem

    fe = rz.campbell(assemble_fem(rotors["lee2002"], 50), **GRID).critical_speeds().speeds
    np.testing.assert_allclose(fe, references["lee2002"], rtol=1e-4)


def test_estimate_is_never_below_the_true_error(checked_cases):
    assert len(checked_cases) >= 150
    below = [(r, f, n, str(e), t) for r, f, n, e, t in checked_cases if not t <= e.error]
    assert below == []


def test_estimate_is_tight_median_overestimate_at_most_sixteen(checked_cases, record_property):
    # 3.7 before issue 20, when on rotors with several disks and bearings it was up to 13 times too
    # small; the long baseline, the coordinates' floor and the rounds of a piecewise series made it
    # honest there (tests/test_estimate_random.py) at this price
    ratios = np.array([e.error / t for r, f, n, e, t in checked_cases
                       if e.resolved and t >= MEASURABLE * e.speed])
    record_property("ratios", (float(ratios.min()), float(np.median(ratios)), float(ratios.max())))
    assert ratios.size >= 100  # most estimates are numbers, not "unresolved"
    assert np.median(ratios) <= 16.0


def test_the_law_comes_from_the_family(assemblies):
    assert convergence_law(assemblies["lee2002", "legendre"]) == "algebraic"
    assert convergence_law(assemblies["lee2002", "piecewise-legendre"]) == "geometric"
    est = critical_speeds_with_errors(leading_block(assemblies["lee2002", "piecewise-legendre"], 10), **GRID)
    # the geometric rate is rho per round (one more degree on each element), RHO_MIN <= rho < RHO_MAX
    assert {e.law for e in est} == {"geometric"} and all(RHO_MIN <= e.rate < RHO_MAX for e in est if e.resolved)


def test_free_free_eb_at_ten_terms_the_paper_case(assemblies, references):
    # the paper: N = 10 free-free modes, one critical speed 2.5 % off; the estimate must say so
    est = critical_speeds_with_errors(leading_block(assemblies["lee2002", "free-free-eb"], 10), **GRID)
    rel = est.errors / est.speeds
    true = np.abs(est.speeds - references["lee2002"]) / references["lee2002"]
    assert true.max() > 0.015 and np.all(rel >= true)
    assert np.all(rel < 0.5)  # useful: not everything is "unknown"


def test_estimate_of_a_converged_series_is_small(assemblies, references):
    est = estimate_critical_speeds(assemblies["lee2002", "piecewise-legendre"],
                                   rz.campbell(assemblies["lee2002", "piecewise-legendre"], **GRID).critical_speeds())
    # the geometric law: far below the global families (and 10 times below the 1e-2 of the old 1/N rule)
    assert np.all(est.errors / est.speeds < 1e-3)
    assert np.all(np.abs(est.speeds - references["lee2002"]) <= est.errors)


def test_tail_of_an_algebraic_sequence():
    # Omega_n = 1 + 1/n: the error at N is exactly 1/N (closed form); Richardson with p = 1 recovers it
    for N in (10, 20, 40):
        seq = 1.0 + 1.0 / np.arange(1, N + 1)
        fit = tail_estimate(seq, N, "algebraic")
        assert 1.0 <= fit.rate <= 1.2  # the envelope of d_n = 1/(n(n - 1)) ~ n^-2: p = 1, a bit more at small n
        assert 1.0 / N <= fit.error <= 1.01 * SAFETY["algebraic"] / N


def test_tail_of_a_geometric_sequence_and_missing_entries():
    # Omega_n = 2 + 0.5^n: the error at N = 12 is 0.5^12 (closed form)
    seq = 2.0 + 0.5 ** np.arange(1, 13)
    fit = tail_estimate(seq, 12, "geometric")
    assert fit.rate == 0.5  # the ratio of successive rounds (period 1), exactly
    assert 0.5 ** 12 <= fit.error <= 10 * 0.5 ** 12
    # a mode lost below size 7 leaves sizes 7..12, five increments: enough; lost below 8: unresolved
    assert tail_estimate(np.r_[np.nan, seq[-6:]], 12, "geometric").resolved
    assert not tail_estimate(np.r_[np.nan, seq[-5:]], 12, "geometric").resolved
    assert not tail_estimate(1.0 + 1.0 / np.arange(1, 9), 8, "algebraic").resolved  # N = 8: four increments past 4
    with pytest.raises(AnalysisError, match="expected one of"):
        tail_estimate(seq, 12, "exponential")


def test_eigenvalue_errors_bound_the_true_error(assemblies):
    system = leading_block(assemblies["three-bearings", "legendre"], 10)
    lam, err = eigenvalues_with_errors(system, 20.0, modes=range(6))
    ref_system = rz.assemble(three_bearings(), "piecewise-legendre", 30)
    ref = rz.modal(ref_system, 20.0).eigenvalues
    for l, e in zip(lam, err):
        assert np.min(np.abs(ref - l)) <= e


def test_format_and_result_objects(assemblies):
    import json

    assert format_with_error(30.7149, 0.043) == "30.71 +/- 0.05"
    assert format_with_error(4.027389, 3.2e-7) == "4.0273890 +/- 0.0000004"
    assert format_with_error(41.7, 12.0) == "42 +/- 20"
    assert "unresolved" in format_with_error(41.7, math.inf)
    est = critical_speeds_with_errors(leading_block(assemblies["lee2002", "legendre"], 10), **GRID)
    assert isinstance(est[0], CriticalSpeedEstimate)
    assert f"{est[0]}".startswith("4") and "+/-" in str(est)
    assert est._repr_html_().startswith("<table>")
    data = est.to_dict()
    assert len(data) == len(est) and data[0]["error"] > 0
    assert [h["terms"] for h in data[0]["history"]] == [4, 5, 6, 7, 8, 9]
    assert data[0]["law"] == "algebraic" and json.loads(json.dumps(data)) == data


def test_non_hierarchical_family_is_a_clear_error(rotors, monkeypatch):
    monkeypatch.setattr(Legendre, "hierarchical", False)
    system = rz.assemble(rotors["lee2002"], "legendre", 6)
    with pytest.raises(AnalysisError, match="not hierarchical"):
        critical_speeds_with_errors(system, **GRID)


def test_cli_critical_estimate(capsys):
    import json

    from ritzedu.cli import main

    assert main(["critical", "lee2002", "--basis", "legendre", "--terms", "10", "--max-speed", "45",
                 "--estimate"]) == 0
    out = capsys.readouterr().out
    assert "+/-" in out and "with error estimates" in out
    assert main(["critical", "lee2002", "--basis", "legendre", "--terms", "10", "--max-speed", "45",
                 "--estimate", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["critical_speeds"]) == 6 and all(c["error"] > 0 for c in data["critical_speeds"])


def test_history_of_an_internally_damped_rotor_equals_direct_assembly(tmp_path, capsys):
    """Issue 10 item 1 through the estimate: ``ritzedu critical M.toml --basis legendre --terms 12
    --estimate --json`` on lee2002 with internal_damping = 0.002 reports, in each history, the
    N = 8 values of direct assembly at N = 8, 26.881, 30.710, 33.836, 41.763 (before the leading
    blocks kept K_circ1: 26.990, 30.660, 33.707, 41.633)."""
    import json
    from dataclasses import replace

    from ritzedu.cli import main

    lee = rz.load("lee2002")
    rotor = replace(lee, shaft=replace(lee.shaft, internal_damping=0.002))
    path = rz.save(rotor, tmp_path / "internal.toml")
    assert main(["critical", str(path), "--basis", "legendre", "--terms", "12", "--estimate", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["critical_speeds"]
    at8 = np.array([h["speed"] for row in rows for h in row["history"] if h["terms"] == 8])
    direct = rz.campbell(rz.assemble(rotor, "legendre", 8), max_speed=50.0, count=101).critical_speeds().speeds
    top = np.sort(at8[at8 > 20])
    np.testing.assert_allclose(top, direct[direct > 20], rtol=1e-8)
    np.testing.assert_allclose(top, [26.881, 30.710, 33.836, 41.763], atol=6e-4)
