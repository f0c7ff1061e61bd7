"""A shaft stiff in shear on soft bearings (issue 21): the shear-rigid form and the conditioning check.

The rotor is lee2002's (shaft, disk at x = 1, bearings at 0 and 0.5) with kappa' = 1e12 and
bearings a thousand times softer (kyy 0.4074, kzz 0.6519, c 0.005). Before the shear-rigid form
the families gave 64, 82 and 6 critical speeds below 40 (legendre, free-free-eb,
piecewise-legendre), timoshenko a bare LinAlgError, all with exit 0; the FE reference (80
elements) gives 7: 0.3262, 0.4121, 1.2571, 1.5891, 15.679, 17.703, 39.552.
"""

import numpy as np
import pytest
import scipy.linalg as sl

import ritzedu as rz
from ritzedu.assembly import shear_rigid
from ritzedu.fem import assemble_fem
from ritzedu.model import Bearing, Disk, Rotor, Shaft

KYY, KZZ, C = 0.4074, 0.6519, 0.005
R, MU, RL, RT = 0.02499, 0.4775, 0.07303, 0.05164


def soft_rotor(kappa=1e12, scale=1.0, radius=R, mu=MU, k=None):
    """lee2002's geometry on bearings ``scale`` times the soft ones (or all of stiffness ``k``)."""
    ky, kz = (KYY * scale, KZZ * scale) if k is None else (k, k)
    params = {"kyy": ky, "kzz": kz, "cyy": C * scale, "czz": C * scale}
    return Rotor(Shaft(kappa, radius), disks=(Disk(1.0, mu, RL, RT),),
                 bearings=(Bearing(0.0, "linear", params), Bearing(0.5, "linear", params)), name="soft")


def rigid_body_critical_speeds(kyy, kzz, xb=(0.0, 0.5), mu=MU, rt=RT, rl=RL, r=R, xd=1.0):
    """Closed form: a rigid shaft (mass 1, length 1) with a disk at ``xd`` on two springs.

    Coordinates (v0, alpha, w0, beta), v = v0 + alpha x, w = w0 - beta x; undamped, a synchronous
    whirl q e^{i Omega t} at Omega = omega solves (K - Omega^2 (M - i G1)) q = 0: a 4 x 4 Hermitian
    pencil, so the critical speeds are the square roots of its positive eigenvalues (the roots of
    a quartic in Omega^2). Polar inertia r^2/2 + mu r_L^2, transverse 1/3 + mu xd^2 + r^2/4 + mu r_T^2.
    """
    m, s = 1.0 + mu, 0.5 + mu * xd
    inertia = 1.0 / 3.0 + mu * xd ** 2 + r * r / 4 + mu * rt ** 2
    polar = r * r / 2 + mu * rl ** 2
    M = np.zeros((4, 4))
    K = np.zeros((4, 4))
    G = np.zeros((4, 4))
    M[:2, :2] = [[m, s], [s, inertia]]
    M[2:, 2:] = [[m, -s], [-s, inertia]]
    for x in xb:
        K[:2, :2] += kyy * np.array([[1, x], [x, x * x]])
        K[2:, 2:] += kzz * np.array([[1, -x], [-x, x * x]])
    G[1, 3], G[3, 1] = -polar, polar
    w2 = sl.eigvals(K, M - 1j * G)
    return np.sqrt(np.sort(w2.real[w2.real > 0]))


def critical(system, max_speed=40.0, count=41):
    return np.asarray(rz.campbell(system, max_speed=max_speed, count=count).critical_speeds().speeds)


@pytest.fixture(autouse=True)
def _restore_threshold():
    keep = shear_rigid.SHEAR_RIGID_KAPPA
    yield
    shear_rigid.SHEAR_RIGID_KAPPA = keep


def test_the_soft_bearing_modes_are_those_of_a_rigid_body_on_two_springs():
    """Closed form against the FE reference and the shear-rigid form: the difference is the
    shaft's flexibility, of the order of the bearing against the shaft stiffness, so it falls
    like the bearings' scale (4.0e-3 at the issue's bearings, at most 5e-5 at a hundredth)."""
    for scale, tol in ((1.0, 5e-3), (1e-2, 5e-5)):
        closed = rigid_body_critical_speeds(KYY * scale, KZZ * scale)
        rotor = soft_rotor(scale=scale)
        top = 1.2 * closed.max()
        fe = critical(assemble_fem(rotor, 40), top, 25)[:4]
        ritz = critical(rz.assemble(rotor, "legendre", 16), top, 25)[:4]
        assert np.allclose(fe, closed, rtol=tol) and np.allclose(ritz, closed, rtol=tol)
        assert np.allclose(ritz, fe, rtol=1e-5)  # the flexible answers agree (FE's 40 elements: 1.5e-6)


@pytest.mark.parametrize("basis", ["legendre", "piecewise-legendre", "eb-modes"])
def test_kappa_1e12_equals_the_euler_bernoulli_limit_of_the_timoshenko_form(basis):
    """Independent method: the Timoshenko form itself, well conditioned at kappa' = 1e5 and 1e6,
    differs from its limit by c/kappa'; Richardson's extrapolation of the two gives the limit to
    O(1/kappa'^2). The shear-rigid form at 1e12 equals it to 1e-8 (measured 1.1e-9 to 9.6e-9)."""
    rigid = critical(rz.assemble(soft_rotor(1e12), basis, 16), 20.0, 21)
    t5, t6 = (critical(rz.assemble(soft_rotor(k), basis, 16), 20.0, 21) for k in (1e5, 1e6))
    assert len(rigid) == len(t5) == len(t6) == 6
    assert np.allclose(rigid, (10 * t6 - t5) / 9, rtol=1e-8, atol=0)


@pytest.mark.slow
def test_the_issue_rotor_agrees_with_the_fe_reference():
    """legendre and piecewise-legendre at N = 30 against the FE reference (80 elements) and each
    other: the seven critical speeds below 40 to 1e-5 (FE) and 1e-6 (measured 1.7e-7)."""
    rotor = soft_rotor()
    fe = critical(assemble_fem(rotor, 80))
    leg = critical(rz.assemble(rotor, "legendre", 30))
    pw = critical(rz.assemble(rotor, "piecewise-legendre", 30))
    assert len(fe) == len(leg) == len(pw) == 7
    assert np.allclose(leg, pw, rtol=1e-6) and np.allclose(leg, fe, rtol=1e-5)
    assert np.allclose(fe[:4], [0.3262, 0.4121, 1.2571, 1.5891], atol=1e-4)


def test_shear_rigid_form_keeps_every_legendre_function_and_is_hierarchical():
    system = rz.assemble(soft_rotor(), "legendre", 12)
    assert system.shear["kept"] == (12, 12) and system.shear["nested"] and "shear-rigid" in system.label
    small = rz.assemble(soft_rotor(), "legendre", 8)
    assert np.allclose(system.leading(8).M, small.M) and np.allclose(system.leading(8).K(0.0), small.K(0.0))
    # the rotation is the slope of the displacement (alpha = v', beta = -w')
    x = np.linspace(0.0, 1.0, 7)
    q = np.random.default_rng(1).normal(size=system.n)
    sl_ = system.slices
    v = system.bases["v"].slopes(x) @ q[sl_["v"]]
    alpha = system.bases["alpha"].values(x) @ q[sl_["alpha"]]
    w = system.bases["w"].slopes(x) @ q[sl_["w"]]
    beta = system.bases["beta"].values(x) @ q[sl_["beta"]]
    assert np.allclose(alpha, v, atol=1e-9 * np.abs(v).max()) and np.allclose(beta, -w, atol=1e-9 * np.abs(w).max())


def test_stepped_shaft_takes_the_shear_rigid_form_only_when_every_section_is_stiff_in_shear():
    """s(x) enters through shaft.properties: the form is decided from min s(x)/e(x) over the nodes."""
    assert shear_rigid.applies(np.array([1e9, 2e12]), np.array([1.0, 3.0]))
    assert not shear_rigid.applies(np.array([1e9, 2e6]), np.array([1.0, 3.0]))
    stepped = rz.load("stepped_rig")
    system = rz.assemble(stepped, "piecewise-legendre", 12)
    assert getattr(system, "shear", None) is None  # a real steel shaft keeps its Timoshenko form


def test_families_that_cannot_carry_the_limit_are_refused_with_the_remedy():
    """timoshenko's own modes degenerate at kappa' = 1e12 (two displacement functions coincide:
    smallest singular value 1e-11 of the sampled functions); free-free-eb locks. One line naming
    the cause and the families that work."""
    with pytest.raises(rz.errors.BasisError, match="linearly dependent.*eb-modes"):
        rz.assemble(soft_rotor(), "timoshenko", 30)
    # free-free-eb locks: 22 of 30 functions left, its seventh critical speed 6.6 % off (42.17, not 39.55)
    with pytest.raises(rz.errors.BasisError, match="only 22 of its 30 v functions.*legendre"):
        rz.assemble(soft_rotor(), "free-free-eb", 30)


def test_rotor_modes_on_a_shear_rigid_shaft_is_refused_with_the_remedy():
    """rotor-modes builds its functions on the Timoshenko form of a fine piecewise model."""
    with pytest.raises(rz.errors.BasisError, match="rotor-modes.*piecewise-legendre"):
        rz.assemble(soft_rotor(), "rotor-modes", 10)


def test_cli_gives_the_seven_critical_speeds_or_one_error_line(tmp_path, capsys):
    from ritzedu.cli import main

    path = tmp_path / "soft.toml"
    path.write_text(
        'name = "soft"\n[shaft]\nkappa_prime = 1e12\nradius = 0.02499\n'
        '[[disks]]\nx = 1.0\nmass_ratio = 0.4775\npolar_gyration = 0.07303\ntransverse_gyration = 0.05164\n'
        + "".join(f'[[bearings]]\nx = {x}\nmodel = "linear"\nkyy = 0.4074\nkzz = 0.6519\ncyy = 0.005\nczz = 0.005\n'
                  for x in (0.0, 0.5)))
    import json

    assert main(["critical", str(path), "--basis", "legendre", "--terms", "30", "--max-speed", "40", "--json"]) in (0, None)
    speeds = [c["speed"] for c in json.loads(capsys.readouterr().out)["critical_speeds"]]
    assert len(speeds) == 7 and abs(speeds[0] - 0.3262) < 1e-4
    assert main(["critical", str(path), "--basis", "timoshenko", "--terms", "30"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "eb-modes" in err[0]


def test_the_timoshenko_form_past_its_range_is_refused_not_reported():
    """The old behaviour, forced (the Timoshenko form at every kappa'): at 1e10 and 1e12 the
    spectrum is garbage (legendre: 1.12 instead of 0.326), and the check refuses it."""
    shear_rigid.SHEAR_RIGID_KAPPA = np.inf
    for basis in ("legendre", "piecewise-legendre"):
        with pytest.raises(rz.errors.AnalysisError, match="cannot be trusted.*kappa'"):
            critical(rz.assemble(soft_rotor(1e12), basis, 30), 40.0, 5)
    # where the Timoshenko form still holds (1e6), it differs from the limit by the shear, 1.1e-5
    shear_rigid.SHEAR_RIGID_KAPPA = 1e7
    near = critical(rz.assemble(soft_rotor(1e6), "legendre", 20), 20.0, 21)
    limit = critical(rz.assemble(soft_rotor(1e12), "legendre", 20), 20.0, 21)
    assert np.allclose(near, limit, rtol=2e-5) and not np.allclose(near, limit, rtol=1e-6)


@pytest.mark.parametrize("change", [{"k": 1e-6}, {"mu": 1e6}])
def test_extreme_but_valid_rotors_are_refused_or_right(change):
    """Soft bearings (1e-6) and a heavy disk (1e6): the lowest modes' error is estimated and
    refused with a cause; a result that is reported agrees with the FE reference."""
    rotor = soft_rotor(2738.0, **change)
    try:
        ritz = critical(rz.assemble(rotor, "legendre", 20), 40.0, 21)
    except rz.errors.AnalysisError as error:
        assert "cannot be trusted" in str(error) and len(str(error).splitlines()) == 1
        return
    fe = critical(assemble_fem(rotor, 60), 40.0, 21)
    assert len(ritz) == len(fe) and np.allclose(ritz, fe, rtol=1e-3)


FAMILIES = ["legendre", "piecewise-legendre", "free-free-eb", "eb-modes", "timoshenko"]
SWEEP = ([{"kappa": k} for k in (1e2, 1e4, 1e6, 1e7, 1e9, 1e12)]
         + [{"radius": r} for r in (1e-3, 0.1, 0.5)]
         + [{"k": k} for k in (1e-6, 1e-3, 1.0, 1e4, 1e8, 1e12)]
         + [{"mu": m} for m in (1e-6, 1e2, 1e4, 1e6)])


def _lowest(system, count=4):
    """The lowest whirl frequencies at speed 1 (gyroscopics on), or the refusal."""
    try:
        return np.sort(rz.modal(system, speed=1.0).frequencies)[:count]
    except (rz.errors.AnalysisError, rz.errors.BasisError) as error:
        assert len(str(error).splitlines()) == 1
        return None


@pytest.mark.slow
@pytest.mark.parametrize("change", SWEEP, ids=[",".join(f"{k}={v:g}" for k, v in c.items()) for c in SWEEP])
def test_sweep_every_case_agrees_with_the_references_or_is_refused(change):
    """One parameter at a time from the soft rotor (kappa' 2738 unless swept): every family at
    N = 10 and 40 either is refused in one line or agrees, on the four lowest whirl frequencies
    at speed 1, with piecewise-legendre at N = 40 and the FE reference (60 elements), which
    must agree with each other first (to 1e-4; else the case is skipped as unresolved by the
    references). Agreement to 5e-2: the global families' own convergence error at N = 10."""
    kw = {"kappa": 2738.0} | change
    rotor = soft_rotor(**kw)
    ref = _lowest(rz.assemble(rotor, "piecewise-legendre", 40))
    fe = _lowest(assemble_fem(rotor, 60))
    if ref is None or fe is None or not np.allclose(ref, fe, rtol=1e-4):
        pytest.skip("the references do not resolve this case")
    for basis in FAMILIES:
        for n in (10, 40):
            try:
                system = rz.assemble(rotor, basis, n)
            except rz.errors.BasisError as error:
                assert len(str(error).splitlines()) == 1
                continue
            got = _lowest(system)
            if got is not None:
                assert np.allclose(got, ref, rtol=5e-2), (basis, n, got, ref)


def test_sensitivity_of_the_shear_rigid_form_matches_a_finite_difference():
    """dOmega_1/dk_yy of bearing 0 (re-assembled matrices) against a central difference of the
    critical speed itself (h = 1e-4): 0.0628485 both."""
    from ritzedu.model.edit import with_parameter

    rotor = soft_rotor()
    result = rz.critical_speed_sensitivity(rz.assemble(rotor, "legendre", 12), ["bearings[0].kyy"], max_speed=0.5)

    def first(k):
        system = rz.assemble(with_parameter(rotor, "bearings[0].kyy", k), "legendre", 12)
        return critical(system, 0.5, 11)[0]

    h = 1e-4
    assert np.isclose(np.ravel(result.derivatives)[0], (first(KYY + h) - first(KYY - h)) / (2 * h), rtol=1e-5)


@pytest.mark.slow
@pytest.mark.parametrize("mu", [1e2, 1e4])
def test_estimate_bounds_the_error_on_a_heavy_disk_rotor(mu):
    """lee2002 with a disk of mass ratio 100 and 1e4 (about 200 and 20000 times its own): ``critical --estimate`` (legendre
    and free-free-eb, N = 30) against piecewise-legendre at N = 40 (which agrees with the FE
    reference to 4e-6, issue 21). Measured: the true errors are 1.5e-6 to 0.22 (free-free-eb's
    fifth, at 47.9), the estimates 1.7 to 3.1 times larger, never below."""
    from ritzedu.convergence.estimate import critical_speeds_with_errors
    from ritzedu.model.edit import with_parameter

    rotor = with_parameter(rz.load("lee2002"), "disks[0].mass_ratio", mu)
    ref = critical(rz.assemble(rotor, "piecewise-legendre", 40), 50.0, 51)
    for basis in ("legendre", "free-free-eb"):
        for e in critical_speeds_with_errors(rotor, basis, 30, max_speed=50.0, count=51):
            true = np.min(np.abs(ref - e.speed))
            assert e.error >= true, (basis, e.speed, e.error, true)


@pytest.mark.parametrize("ends, exact", [(("clamped", "free"), 1.8751040687 ** 2), (("pinned", "pinned"), np.pi ** 2),
                                         (("clamped", "clamped"), 4.7300407449 ** 2)])
@pytest.mark.parametrize("basis", ["legendre", "piecewise-legendre", "eb-modes"])
def test_shear_rigid_beams_have_the_euler_bernoulli_frequencies(basis, ends, exact):
    """Closed form: the first Euler-Bernoulli frequency (beta_1 L)^2 of a slender shaft (kappa' = 1e12,
    r = 1e-4) with geometric ends; the held slopes cost the polynomial families one function each."""
    rotor = rz.Rotor(rz.Shaft(1e12, 1e-4), supports=rz.Supports(*ends))
    first = np.sort(rz.modal(rz.assemble(rotor, basis, 12), speed=0.0).frequencies)[0]
    assert first == pytest.approx(exact, rel=1e-7)


def test_a_stepped_shaft_stiff_in_shear_takes_the_shear_rigid_form_and_agrees_with_fe():
    """Stepped shaft (diameters 0.04, 0.06, 0.04 of L; layer shear kappa G/E = 1e5, so s/e >= 1e7
    in every section) on soft bearings: legendre and piecewise-legendre in the shear-rigid form
    against the FE reference (60 elements; 120 moves them by 3e-7) on the four lowest whirl
    frequencies at speed 1: piecewise-legendre (21 of 24 functions, C1 at its three interior
    vertices) to 1e-6 (measured 1e-8), legendre to 3e-4 (measured 1.6e-4: a global polynomial
    converges algebraically across the steps, where the curvature jumps)."""
    from ritzedu.model.sections import Layer, Section

    sections = [Section(length, (Layer((d, d), shear=1e5),)) for length, d in ((0.3, 0.04), (0.4, 0.06), (0.3, 0.04))]
    shaft = Shaft.stepped(sections)
    params = {"kyy": 0.5, "kzz": 0.8, "cyy": 0.005, "czz": 0.005}
    rotor = Rotor(shaft, disks=(Disk(1.0, MU, RL, RT),),
                  bearings=(Bearing(0.0, "linear", params), Bearing(0.6, "linear", params)), name="stepped")
    fe = np.sort(rz.modal(assemble_fem(rotor, 60), speed=1.0).frequencies)[:4]
    for basis, tol in (("legendre", 3e-4), ("piecewise-legendre", 1e-6)):
        system = rz.assemble(rotor, basis, 24)
        assert system.shear is not None and system.shear["kappa_min"] >= 1e7
        got = np.sort(rz.modal(system, speed=1.0).frequencies)[:4]
        assert np.allclose(got, fe, rtol=tol), (basis, got, fe)
