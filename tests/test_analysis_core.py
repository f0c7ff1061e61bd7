"""Issue 10's analysis core: answers that stay right once damping and new code come in.

Reference values come from an independent route: a direct assembly at the smaller size
(for leading blocks), the definition of the damping ratio (for overdamped modes), the
JSON standard (no Infinity/NaN tokens).
"""

import json
from dataclasses import replace

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.model import Bearing, Disk, Rotor, Shaft, Supports


def with_internal_damping(rotor, eta=0.002, c_e=0.0):
    return replace(rotor, shaft=replace(rotor.shaft, internal_damping=eta, external_damping=c_e))


@pytest.fixture(scope="module")
def lee_internal():
    """lee2002 with internal_damping = 0.002 in [shaft] (issue 10, items 1 and 2)."""
    return with_internal_damping(rz.load("lee2002"))


# -- item 1: leading blocks keep every matrix -------------------------------------------------------
def test_leading_blocks_of_an_internally_damped_rotor_equal_direct_assembly(lee_internal):
    """Issue 10 item 1: the N = 8 block of a legendre N = 12 assembly gives the direct N = 8
    critical speeds 26.881, 30.710, 33.836, 41.763 (before: 26.990, 30.660, 33.707, 41.633,
    K_circ1 dropped)."""
    big = rz.assemble(lee_internal, "legendre", 12)
    block = big.leading(8)
    direct = rz.assemble(lee_internal, "legendre", 8)
    for name in ("M", "K_shaft", "C_shaft", "G1", "K_circ1"):
        a, b = getattr(block, name), getattr(direct, name)
        assert np.abs(a - b).max() <= 1e-11 * max(np.abs(b).max(), 1.0), name  # quadrature round-off
    speeds = rz.campbell(block, max_speed=50.0, count=101).critical_speeds().speeds
    expected = rz.campbell(direct, max_speed=50.0, count=101).critical_speeds().speeds
    assert np.allclose(speeds, expected, rtol=1e-8)
    top = speeds[speeds > 20]
    assert np.allclose(top, [26.881, 30.710, 33.836, 41.763], atol=6e-4)


# -- item 2: overdamped series modes are not critical speeds -----------------------------------------
def test_overdamped_modes_are_not_critical_speeds(lee_internal):
    """Issue 10 item 2: at N = 8 the rows 0.53, 1.00, 1.55 (damping ratio 0.99999) are high
    series modes made overdamped by the Kelvin-Voigt term: not critical speeds by default."""
    from ritzedu.analysis.critical import OVERDAMPED_RATIO

    system = rz.assemble(lee_internal, "legendre", 8)
    result = rz.campbell(system, max_speed=50.0, count=101)
    cs = result.critical_speeds()
    assert all(c.damping_ratio < OVERDAMPED_RATIO for c in cs)
    assert np.allclose(cs.speeds, [4.0356, 4.1800, 26.881, 30.710, 33.836, 41.763], atol=6e-4)
    every = result.critical_speeds(all_modes=True)
    heavy = [c for c in every if c.damping_ratio >= OVERDAMPED_RATIO]
    assert np.allclose([c.speed for c in heavy], [0.5312, 1.0006, 1.5522], atol=1e-3)
    assert len(every) == len(cs) + len(heavy)


def test_amplification_factor_is_one_over_twice_the_damping_ratio(lee_campbell):
    cs = lee_campbell.critical_speeds()
    for c in cs:
        assert c.amplification_source == "1/(2 zeta)"
        assert c.amplification_factor == pytest.approx(1.0 / (2.0 * c.damping_ratio))
    row = cs.to_dict()[0]
    assert row["amplification_factor"] == pytest.approx(cs[0].amplification_factor)
    assert row["amplification_source"] == "1/(2 zeta)"


# -- item 4: strict JSON ---------------------------------------------------------------------------------
def free_shaft():
    return Rotor(Shaft(2738.0, 0.02499), name="free")


def test_free_shaft_results_are_strict_json():
    """Issue 10 item 4: rigid-body log decrements are infinite; JSON has null for them."""
    system = rz.assemble(free_shaft(), "free-free-eb", 10)
    for result in (rz.campbell(system, max_speed=10.0, count=11), rz.modal(system, 1.0)):
        json.dumps(result.to_dict(), allow_nan=False)


def every_dissipation_rotor():
    """Free ends; a cross-coupled linear bearing, an isotropic one and a tabulated speed-dependent
    one; external and internal shaft damping; two disks."""
    tab = {"speeds": [0.0, 20.0, 40.0], "kyy": [400.0, 450.0, 520.0], "kzz": [600.0, 640.0, 700.0],
           "kyz": [0.0, 40.0, 90.0], "kzy": [0.0, -40.0, -90.0], "cyy": [4.0, 4.5, 5.0], "czz": [4.0, 4.0, 4.0]}
    bearings = (Bearing(0.0, "linear", {"kyy": 407.4, "kzz": 651.9, "kyz": 30.0, "kzy": -20.0,
                                        "cyy": 5.0, "czz": 5.0, "cyz": 0.5, "czy": 0.3}),
                Bearing(0.5, "isotropic", {"k": 500.0, "c": 3.0}),
                Bearing(1.0, "tabulated", tab))
    shaft = Shaft(2738.0, 0.02499, external_damping=0.05, internal_damping=0.002)
    return Rotor(shaft, (Disk(0.3, 0.4, 0.07, 0.05), Disk(0.8, 0.3, 0.06, 0.045)), bearings, name="everything")


@pytest.mark.parametrize("family", ["free-free-eb", "eb-modes", "legendre", "piecewise-legendre", "timoshenko"])
def test_leading_blocks_equal_direct_assembly_for_every_dissipation_and_bearing(family):
    """Every hierarchical family: the N = 7 block of an N = 10 assembly is the N = 7 model, at
    speeds where the tabulated bearing changes (its coefficients are evaluated per speed)."""
    from ritzedu.bases import get_family

    rotor = every_dissipation_rotor()
    assert get_family(family).hierarchical
    try:
        big = rz.assemble(rotor, family, 10)
        direct = rz.assemble(rotor, family, 7)
    except rz.errors.BasisError as exc:
        pytest.skip(str(exc))
    block = big.leading(7)
    assert block.sizes == direct.sizes
    for speed in (0.0, 13.0, 37.0):
        for a, b in zip(block.matrices(speed), direct.matrices(speed)):
            assert np.abs(a - b).max() <= 1e-10 * max(np.abs(b).max(), 1.0)
        lam_block = np.sort_complex(rz.modal(block, speed).eigenvalues)
        lam_direct = np.sort_complex(rz.modal(direct, speed).eigenvalues)
        assert np.abs(lam_block - lam_direct).max() <= 1e-8 * np.abs(lam_direct).max()


def test_every_field_declares_how_a_restriction_treats_it():
    """A field added later cannot be dropped: each one has a role, and restrict goes over all."""
    from dataclasses import fields

    from ritzedu.assembly.system import ROLES
    from ritzedu.fem.system import FEMSystem

    for cls in (rz.assembly.RitzSystem, FEMSystem):
        for f in fields(cls):
            assert not f.init or f.metadata.get("role") in ROLES, f.name


def test_damping_scale_scales_every_damping_field():
    system = rz.assemble(every_dissipation_rotor(), "legendre", 6)
    scaled = system.with_damping_scale(0.01)
    assert np.allclose(scaled.C(13.0), 0.01 * system.C(13.0), rtol=1e-13, atol=0)
    assert np.array_equal(scaled.K_circ1, 0.01 * system.K_circ1) and np.any(system.K_circ1)
    assert np.array_equal(scaled.bearing_matrices(13.0)[0], system.bearing_matrices(13.0)[0])


def test_systems_are_immutable(lee_system):
    with pytest.raises(ValueError):
        lee_system.M[0, 0] = 1.0
    with pytest.raises(AttributeError):
        lee_system.M = lee_system.M
    with pytest.raises(TypeError):
        rz.assembly.RitzSystem(lee_system.rotor, lee_system.bases)  # keyword-only


# -- rigid-body modes (issue 11: a free shaft without bearings) ----------------------------------------
@pytest.mark.parametrize("family", ["free-free-eb", "legendre", "piecewise-legendre", "eb-modes"])
def test_a_free_shaft_has_no_rigid_body_critical_speeds_and_is_not_unstable(family):
    """A free uniform shaft: its only 1X crossings are the first bending pair near 22.2-22.4 (free-free
    Euler-Bernoulli beta L = 4.730, omega = 22.37 at rest; split by the gyroscopic term), whatever
    the basis; and it is neutrally stable, not "unstable at speed 0"."""
    system = rz.assemble(free_shaft(), family, 10)
    cs = rz.campbell(system, max_speed=50.0, count=101).critical_speeds()
    assert len(cs) == 2 and np.all((cs.speeds > 21.5) & (cs.speeds < 23.0)), cs.speeds
    result = rz.stability(system, max_speed=50.0, count=101)
    assert result.stable and result.crossings == ()
    modal = rz.modal(system, 20.0)
    assert modal.rigid_body.sum() == 4 and modal.stable  # 2 translations, tilt, nutation (y and z halves)


def test_a_soft_suspension_is_not_a_rigid_body():
    """Soft bearings hold the rotor: the suspension modes store their energy in the bearings."""
    from conftest import rigid_closed_form, rigid_rotor

    rotor = rigid_rotor(k=1e-3)
    modal = rz.modal(rz.assemble(rotor, "free-free-eb", 6), 0.5)
    assert not modal.rigid_body.any()
    assert np.min(np.abs(modal.frequencies - rigid_closed_form(rotor, 0.5)["translation"])) < 1e-6


# -- trust (issue 11: silently wrong, leaks) --------------------------------------------------------------
def stiff_bearings(k):
    lee = rz.load("lee2002")
    return replace(lee, bearings=tuple(Bearing(b.x, "linear", {**b.params, "kyy": k, "kzz": k}) for b in lee.bearings))


def test_stiff_bearings_with_a_global_basis_are_refused_with_the_remedy():
    """Bearings of 1e18 with a global basis gave 62 critical speeds instead of 4."""
    with pytest.raises(rz.errors.AnalysisError, match="piecewise-legendre"):
        rz.campbell(rz.assemble(stiff_bearings(1e18), "free-free-eb", 10), max_speed=50.0, count=101)
    # the localized family keeps the bearing in one function: four critical speeds, those of a
    # moderately stiff bearing (1e10, trusted by both families) to 1e-3
    cs = rz.campbell(rz.assemble(stiff_bearings(1e18), "piecewise-legendre", 10), max_speed=50.0,
                     count=101).critical_speeds()
    ref = rz.campbell(rz.assemble(stiff_bearings(1e10), "piecewise-legendre", 10), max_speed=50.0,
                      count=101).critical_speeds()
    assert len(cs) == 4 and np.allclose(cs.speeds, ref.speeds, rtol=1e-3)


@pytest.mark.parametrize("c_e", [1e200, 1e308])
def test_absurd_damping_is_refused_not_reported(c_e, capfd):
    """external_damping = 1e308 gave 690 critical speeds with damping ratio -1, and LAPACK's
    DLASCL message or numpy's RuntimeWarning on the terminal."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        # refused where the value is given (ritzedu.limits: ModelError naming the field), or by the analysis
        with pytest.raises((rz.errors.ModelError, rz.errors.AnalysisError), match="damping|infinite"):
            rotor = with_internal_damping(rz.load("lee2002"), eta=0.0, c_e=c_e)
            rz.campbell(rz.assemble(rotor, "free-free-eb", 10), max_speed=50.0, count=11)
    out, err = capfd.readouterr()
    assert "DLASCL" not in out + err and "RuntimeWarning" not in err


def test_non_finite_matrices_are_named_before_lapack(capfd):
    # refused where the value is given (ritzedu.limits: ModelError naming the parameter), or by the analysis
    with pytest.raises((rz.errors.ModelError, rz.errors.AnalysisError), match=r"bearings\[0\]|kyy = 1e\+308"):
        rz.modal(rz.assemble(stiff_bearings(1e308), "free-free-eb", 6), 1.0)
    out, err = capfd.readouterr()
    assert "DLASCL" not in out + err


def test_sweeps_beyond_the_budget_are_refused_before_allocating():
    from ritzedu.analysis.budget import BudgetError

    with pytest.raises(BudgetError, match="RITZEDU_MEMORY_LIMIT"):
        rz.campbell("lee2002", speeds="0:10:10000000")
    with pytest.raises(BudgetError, match="limit"):
        rz.campbell("lee2002", max_speed=1e6, count=2_000_001)


def test_campbell_memory_is_per_speed(lee_system):
    """A 5000-speed Campbell diagram peaked at 1.9 GB: eigenvectors are kept only when asked."""
    import tracemalloc

    tracemalloc.start()
    result = rz.campbell(lee_system, max_speed=50.0, count=1000)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert result.vectors is None and peak < 20e6  # kept vectors alone would be 1000*80*40*16 = 51 MB
    # the reference vectors of a crossing are recomputed exactly
    i = 10
    kept = rz.campbell(lee_system, speeds=result.speeds[i:i + 2], keep_vectors=True)
    assert np.allclose(np.abs(result.vectors_at(i)), np.abs(kept.vectors[0]), atol=1e-12)


# -- stability: the onset mode as a student looks it up ---------------------------------------------------
def test_onset_mode_is_named_by_its_number_at_that_speed():
    result = rz.stability("crosscoupled", max_speed=20.0, count=21, terms=8)
    modes = rz.modal(result.system, result.onset_speed)
    k = result.mode
    assert modes.eigenvalues[k] == pytest.approx(result.eigenvalue, rel=1e-6)
    assert modes.whirl[k] == result.whirl == "forward"
    assert f"mode {k + 1} (forward whirl, frequency" in result.summary()
    assert result.to_dict()["mode"] == k


def test_results_are_read_only(lee_campbell):
    for array in (lee_campbell.eigenvalues, lee_campbell.speeds, lee_campbell.whirl_ratios):
        with pytest.raises(ValueError):
            array[0] = 0
    modal = rz.modal(lee_campbell.system, 1.0)
    with pytest.raises(ValueError):
        modal.eigenvalues[0] = 0


def test_critical_speeds_are_a_sequence_not_a_tuple(lee_campbell):
    from collections.abc import Sequence

    cs = lee_campbell.critical_speeds()
    assert isinstance(cs, Sequence) and not isinstance(cs, tuple)
    assert len(cs) == 6 and cs[0] is list(cs)[0] and len(cs[1:3]) == 2
    assert np.allclose(cs.speeds, [4.0307, 4.1749, 27.007, 31.501, 33.480, 41.967], atol=6e-4)
    assert [c.whirl[0] for c in cs] == list("bfbbbf")


def test_attached_half_power_amplification_replaces_the_damping_estimate(lee_campbell):
    from ritzedu.analysis.critical import with_amplification

    cs = lee_campbell.critical_speeds()
    peaks = [{"speed": cs[0].speed * (1 + 1e-4), "amplification_factor": 123.0}]
    out = with_amplification(cs, peaks)
    assert out[0].amplification_factor == 123.0 and out[0].amplification_source == "half-power points"
    assert out[1].amplification_source == "1/(2 zeta)"


def test_cli_estimate_history_uses_every_matrix(tmp_path, capsys, lee_internal):
    """Issue 10 item 1 through the CLI: the N = 8 history values of `critical --estimate` from a
    legendre N = 12 assembly are the direct N = 8 critical speeds (before: 26.990, 30.660, 33.707,
    41.633 against 26.881, 30.710, 33.836, 41.763)."""
    from ritzedu.cli import main
    from ritzedu.model import save

    path = tmp_path / "internal.toml"
    save(lee_internal, path)
    assert main(["critical", str(path), "--basis", "legendre", "--terms", "12", "--estimate", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["critical_speeds"]
    at8 = [h["speed"] for c in rows for h in c["history"] if h["terms"] == 8]
    direct = rz.campbell(rz.assemble(lee_internal, "legendre", 8), max_speed=50.0, count=101).critical_speeds()
    assert np.allclose(at8, direct.speeds, rtol=1e-7)
    assert np.allclose(at8[2:], [26.881, 30.710, 33.836, 41.763], atol=6e-4)
    assert main(["critical", str(path), "--basis", "legendre", "--terms", "8", "--all-modes", "--json"]) == 0
    every = json.loads(capsys.readouterr().out)["critical_speeds"]
    # the 0.25 search grid (issue 22) also brackets the overdamped crossing at 0.467 (shown only with --all-modes)
    assert len(every) == 10 and sum(c["damping_ratio"] >= 0.9 for c in every) == 4
