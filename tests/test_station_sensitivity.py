"""Sensitivities to a station's parameters (its x, a disk's inertia, a bearing's coefficients), at the
shaft's ends and inside, for every basis family: the basis is held fixed (issue 20, item 2).

References, never the formula under test:

* the *converged* quantity: eigenvalues (or critical speeds) of the perturbed rotor assembled anew with
  piecewise-legendre at N = 30 (its element boundaries follow the stations; converged to ~1e-10 on these
  rotors), differenced centrally inside the shaft and one-sided (3 points, inwards) at an end, at two
  steps that must agree with each other (a step study: the agreement is not luck);
* the *same-basis* quantity: the perturbed rotor in the unperturbed functions
  (:func:`ritzedu.assembly.assemble.assemble_in_basis`), whose derivative the analytic one is for every
  parameter but an end station's x (there the derivative of the converged eigenvalue also sees the
  unloaded shaft between the station and the end, which no fixed basis holds).
"""

import functools
import warnings

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.analysis.eigen import eigensolve
from ritzedu.model.edit import parameter_value, with_parameter
from ritzedu.studies.derivatives import reassemble, same_basis

SPEED = 4.0
REF_N = 30


def nearest(lam, refs):
    return np.array([lam[np.argmin(np.abs(lam - r))] for r in refs])


def converged(rotor, refs, speed=SPEED):
    lam, _ = eigensolve(rz.assemble(rotor, "piecewise-legendre", REF_N), speed)
    return nearest(lam, refs)


def difference(f, x0, h):
    """Central difference inside [0, 1]-bounded x, one-sided 3-point inwards at an end."""
    if x0 - h < 0.0 or x0 + h > 1.0:
        d = 1.0 if x0 - h < 0.0 else -1.0
        return (-3 * f(x0) + 4 * f(x0 + d * h) - f(x0 + 2 * d * h)) / (2 * d * h)
    return (f(x0 + h) - f(x0 - h)) / (2 * h)


def converged_fd(rotor, path, refs, rel, speed=SPEED):
    """The converged derivative: ``(d(h) - d(h/2), Richardson extrapolation of the two)``, the first
    the step study (O(h^2) truncation, so the Richardson value is good to O(h^3)); h = rel |p|
    (rel itself for x or a parameter that is 0)."""
    x0 = parameter_value(rotor, path)
    h = rel if path.endswith(".x") or not x0 else rel * abs(x0)
    f = lambda x: converged(with_parameter(rotor, path, x), refs, speed)  # noqa: E731
    coarse, fine = difference(f, x0, h), difference(f, x0, h / 2)
    return coarse - fine, (4 * fine - coarse) / 3


def modes_derivatives(result, k, refs):
    return np.array([result.derivatives[np.argmin(np.abs(result.eigenvalues - r)), k] for r in refs])


# -- the example ---------------------------------------------------------------------------
# lee2002, piecewise-legendre N = 16, the disk at the end x = 1: the finite differences of the
# converged critical speeds (-6.87, -7.42, -14.8, -41.9, -0.72, -105.5), measured again here with the
# rotor re-assembled at N = 30 with the disk at 1 - h, 1 - 2h (one-sided, 3 points): h = 1e-3 and
# 2e-3 agree to 2.5e-4 relative (mode 5, the smallest: 7e-4). Before the fix: -1e10 to -3.5e11.
LEE_DISK_END = np.array([-6.87356, -7.42179, -14.8065, -41.858, -0.7190, -105.495])


@pytest.mark.slow
def test_critical_speeds_move_with_a_disk_at_the_end_as_the_converged_ones_do():
    system = rz.assemble(rz.load("lee2002"), "piecewise-legendre", 16)
    result = rz.critical_speed_sensitivity(system, ["disks[0].x"])
    got = np.asarray(result.derivatives)[:, 0]
    assert got.size == LEE_DISK_END.size
    np.testing.assert_allclose(got, LEE_DISK_END, rtol=5e-4, atol=2e-3)


# -- every family, station parameters at the ends and inside ---------------------------------------
FAMILIES = [("piecewise-legendre", 16), ("rotor-modes", 14), ("legendre", 20), ("free-free-eb", 20),
            ("eb-modes", 20), ("timoshenko", 14)]
# lee2002: the disk at the end x = 1, bearing 0 at the end x = 0, bearing 1 inside at 0.5
INSIDE = ["bearings[1].x", "disks[0].mass_ratio", "disks[0].transverse_gyration", "disks[0].polar_gyration",
          "bearings[1].kyy", "bearings[0].cyy", "bearings[0].kyz"]
ENDS = ["disks[0].x", "bearings[0].x"]


def one_sided(f, x0, h):
    """(forward, backward) 3-point differences."""
    f0 = f(x0)
    return ((-3 * f0 + 4 * f(x0 + h) - f(x0 + 2 * h)) / (2 * h),
            (3 * f0 - 4 * f(x0 - h) + f(x0 - 2 * h)) / (2 * h))


@pytest.mark.parametrize("family, n", FAMILIES)
def test_station_derivatives_are_those_of_the_same_basis(family, n):
    """Inside the shaft, every station parameter's d lambda/dp is the derivative of the same-basis
    eigenvalues. A station's x sits at a breakpoint of the piecewise families (their functions are
    only C0 there), where the same-basis eigenvalue has two one-sided slopes; their mean is the
    derivative (module docstring of ritzedu.studies.derivatives), so the reference is the mean of a
    forward and a backward 3-point difference, at two steps."""
    rotor = rz.load("lee2002")
    system = rz.assemble(rotor, family, n)
    result = rz.sensitivity(system, SPEED, INSIDE)
    refs = result.eigenvalues[:4]
    for k, path in enumerate(INSIDE):
        assert result.methods[k] == "analytic", path
        got = modes_derivatives(result, k, refs)
        x0 = result.values[k]

        def f(x):
            lam, _ = eigensolve(same_basis(system, with_parameter(rotor, path, x)), SPEED)
            return nearest(lam, refs)

        fds = []
        h = 2e-4 if path.endswith(".x") else (1e-3 * abs(x0) if x0 else 1.0)
        for h in (h, h / 2):
            fds.append(np.mean(one_sided(f, x0, h), axis=0) if path.endswith(".x")
                       else (f(x0 + h) - f(x0 - h)) / (2 * h))
        scale = np.max(np.abs(got))
        errors = [np.max(np.abs(fd - got)) / scale for fd in fds]
        # the step study: O(h^2) truncation, so the error falls with the step (up to round-off) and
        # the Richardson extrapolation of the two steps agrees to 1e-6 of the largest derivative
        assert errors[1] <= 0.3 * errors[0] + 1e-8, (family, path, errors)
        richardson = (4 * fds[1] - fds[0]) / 3
        assert np.max(np.abs(richardson - got)) < 1e-6 * scale, (family, path, errors)


# the end stations' x against the converged derivative (lowest 4 modes, largest error over them against
# the largest derivative). Measured: piecewise-legendre N = 16 1.0e-4, rotor-modes N = 14 1.7e-6: they
# converge like their eigenvalues. The global series approach the kink a station makes algebraically,
# slowly: legendre N = 20 1.1e-2, free-free-eb N = 20 4.0e-2, eb-modes N = 20 0.14, timoshenko N = 14
# 0.16 (the disk's x; the bearing's 3 to 7 times less). Before the fix the piecewise families were off
# by 1e10, and without the unloaded gap at the end (the functions' own one-sided slope) the disk's x is
# 8.1e-2 off for piecewise-legendre and rotor-modes (the tolerances here catch that), 6.2e-2 for legendre.
END_TOLERANCE = {"piecewise-legendre": 1e-3, "rotor-modes": 1e-4, "legendre": 3e-2, "free-free-eb": 0.1,
                 "eb-modes": 0.3, "timoshenko": 0.3}


@pytest.fixture(scope="module")
def lee_end_reference():
    rotor = rz.load("lee2002")
    lam, _ = eigensolve(rz.assemble(rotor, "piecewise-legendre", REF_N), SPEED)
    from ritzedu.analysis.eigen import half_spectrum

    refs = lam[half_spectrum(lam)][:4]
    out = {}
    for path in ENDS:
        change, value = converged_fd(rotor, path, refs, 1e-3)
        # the step study: h = 1e-3 and 5e-4 agree to 5e-4 (one-sided, O(h^2) truncation: measured 3e-4)
        assert np.max(np.abs(change)) < 5e-4 * np.max(np.abs(value)), path
        out[path] = value
    return rotor, refs, out


@pytest.mark.parametrize("family, n", FAMILIES)
def test_end_station_positions_converge_to_the_converged_derivative(family, n, lee_end_reference):
    rotor, refs, reference = lee_end_reference
    result = rz.sensitivity(rz.assemble(rotor, family, n), SPEED, ENDS)
    for k, path in enumerate(ENDS):
        got = modes_derivatives(result, k, refs)
        error = np.max(np.abs(got - reference[path])) / np.max(np.abs(reference[path]))
        assert error < END_TOLERANCE[family], (family, path, error)


@pytest.mark.slow
def test_an_end_bearing_of_crosscoupled_matches_the_converged_critical_speeds():
    """crosscoupled's bearing 1 at x = 1 (the issue: -3e10 before): against the converged critical
    speeds' derivatives (N = 30, one-sided, h = 1e-3 and 2e-3: 6.55380, 0.7315, -2.5133, -26.166, -30.766
    for speeds 1, 3, 4, 6, 7; speeds 2 and 5 lie close to others and were not separated reliably)."""
    system = rz.assemble(rz.load("crosscoupled"), "piecewise-legendre", 16)
    result = rz.critical_speed_sensitivity(system, ["bearings[1].x"])
    got = np.asarray(result.derivatives)[[0, 2, 3, 5, 6], 0]
    np.testing.assert_allclose(got, [-6.5538, -0.7315, 2.5133, 26.166, 30.766], rtol=3e-3, atol=3e-3)


# -- property: random rotors -----------------------------------------------------------------------
def random_rotor(seed):
    """Three bearings (one at each end, one inside; anisotropic, cross-coupled, damped), two or three
    disks (one at an end), a free-free shaft; stations at least 0.1 apart."""
    rng = np.random.default_rng(seed)
    inner = np.sort(rng.choice(np.arange(1, 10), size=3, replace=False)) / 10 + rng.uniform(-0.02, 0.02, 3)
    bearings = []
    for x in (0.0, inner[0], 1.0):
        kyy, kzz = rng.uniform(100, 800, 2)
        kyz, kzy = rng.uniform(-60, 60, 2)
        cyy, czz = rng.uniform(0.5, 6, 2)
        bearings.append(rz.Bearing(float(x), "linear", {"kyy": kyy, "kzz": kzz, "kyz": kyz, "kzy": kzy,
                                                        "cyy": cyy, "czz": czz}))
    end = 1.0 if rng.random() < 0.5 else 0.0
    disks = [rz.Disk(end, *rng.uniform([0.3, 0.05, 0.05], [1.2, 0.2, 0.3]))]
    disks += [rz.Disk(float(x), *rng.uniform([0.3, 0.05, 0.05], [1.2, 0.2, 0.3])) for x in inner[1:]]
    radius = rng.uniform(0.02, 0.05)
    return rz.Rotor(rz.Shaft(2 * (10 / 9) / (1.3 * radius ** 2), radius), tuple(disks), tuple(bearings))


STATION_PATHS = ["disks[0].x", "disks[1].x", "bearings[0].x", "bearings[1].x", "bearings[2].x",
                 "disks[0].mass_ratio", "disks[1].polar_gyration", "bearings[1].kyz", "bearings[2].czz"]


@functools.lru_cache(maxsize=None)
def random_reference(seed):
    """``(rotor, paths, refs, {path: converged derivative})`` of random rotor ``seed`` at speed 2, with the
    step study asserted (h = 1e-3 and 5e-4 agree to 1e-3 of the largest derivative)."""
    rotor = random_rotor(seed)
    # the first disk is at 0 or 1, where bearing 0 or 2 also is: that end is shared, so its stations'
    # x are not available (tested below); the other end's bearing and the inner stations move
    shared = 0 if rotor.disks[0].x == 0.0 else 2
    paths = [p for p in STATION_PATHS if p not in (f"bearings[{shared}].x", "disks[0].x")]
    lam, _ = eigensolve(rz.assemble(rotor, "piecewise-legendre", REF_N), 2.0)
    from ritzedu.analysis.eigen import half_spectrum

    refs = lam[half_spectrum(lam)][:4]
    out = {}
    for path in paths:
        change, value = converged_fd(rotor, path, refs, 1e-3, speed=2.0)
        assert np.max(np.abs(change)) < 1e-3 * np.max(np.abs(value)), (seed, path)  # the step study
        out[path] = value
    return rotor, paths, refs, out


@pytest.mark.parametrize("seed", [1, 2])
@pytest.mark.parametrize("family, n", [("piecewise-legendre", 20), ("rotor-modes", 14)])
def test_random_rotors_station_derivatives_match_the_converged_ones(seed, family, n):
    """Every station parameter of random rotors (an end bearing moved inwards, the inner stations both
    ways, a disk's inertia, a bearing's cross-coupling and damping) against the converged finite
    differences, lowest four modes (measured: below 3e-4 of the largest derivative)."""
    rotor, paths, refs, reference = random_reference(seed)
    result = rz.sensitivity(rz.assemble(rotor, family, n), 2.0, paths)
    for k, path in enumerate(paths):
        got = modes_derivatives(result, k, refs)
        scale = np.max(np.abs(reference[path]))
        assert np.max(np.abs(got - reference[path])) < 2e-3 * scale, (seed, family, path, got, reference[path])


def test_a_station_that_shares_an_end_with_another_is_not_available():
    """The disk at x = 0 on the bearing at x = 0: moving either inwards leaves the other's load in the
    shaft between them, whose slope the basis does not give: NaN and a warning, not a number."""
    rotor = rz.load("lee2002")
    rotor = with_parameter(rotor, "disks[0].x", 0.0)
    system = rz.assemble(rotor, "piecewise-legendre", 16)
    with pytest.warns(RuntimeWarning, match="shares the end"):
        result = rz.sensitivity(system, SPEED, ["disks[0].x", "disks[0].mass_ratio"])
    assert np.all(np.isnan(result.derivatives[:, 0])) and np.all(np.isfinite(result.derivatives[:, 1]))


def test_a_station_on_another_inside_the_shaft_is_said_to_have_a_kink():
    rotor = with_parameter(rz.load("lee2002"), "disks[0].x", 0.5)  # on bearing 1
    system = rz.assemble(rotor, "piecewise-legendre", 16)
    with pytest.warns(RuntimeWarning, match="kink"):
        result = rz.sensitivity(system, SPEED, ["disks[0].x"])
    assert "one-sided" in result.methods[0]


def test_a_fixed_basis_derivative_costs_about_one_solve():
    """The derivative of a station's x assembles nothing (the issue: three calls took minutes, most of
    it re-assembling and re-building bases); its share of a sensitivity is below the eigen-solve's."""
    import time

    system = rz.assemble(rz.load("lee2002"), "piecewise-legendre", 16)
    from ritzedu.studies.derivatives import matrix_derivative

    t0 = time.process_time()
    for path in ("disks[0].x", "bearings[0].x", "bearings[1].x", "disks[0].mass_ratio", "bearings[1].kyy"):
        matrix_derivative(system, path).at(SPEED)
    derivatives = time.process_time() - t0
    t0 = time.process_time()
    for _ in range(3):
        eigensolve(system, SPEED)
    solve = (time.process_time() - t0) / 3
    assert derivatives < 5 * solve + 0.05, (derivatives, solve)


@pytest.mark.parametrize("family", ["legendre", "piecewise-legendre"])
def test_shear_rigid_systems_keep_their_form_in_the_same_basis(family):
    """assemble_in_basis on a shear-rigid system (kappa' = 1e9; legendre keeps every function, the
    piecewise family combinations of them, which were refused before) reproduces its matrices for the
    same rotor, and the derivatives match the same-basis differences (a station's x at a breakpoint:
    the mean of the one-sided ones)."""
    rotor = with_parameter(rz.load("lee2002"), "shaft.kappa_prime", 1e9)
    system = rz.assemble(rotor, family, 12)
    assert system.shear is not None
    again = same_basis(system, rotor)
    for name in ("M", "K_shaft", "G1"):
        assert np.abs(getattr(again, name) - getattr(system, name)).max() <= 1e-12 * np.abs(getattr(system, name)).max()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = rz.sensitivity(system, SPEED, ["bearings[1].x", "shaft.radius"])
    refs = result.eigenvalues[:4]
    for k, path in enumerate(result.parameters):
        x0 = result.values[k]
        h = 1e-4 if path.endswith(".x") else 1e-3 * x0

        def f(x):
            return nearest(eigensolve(same_basis(system, with_parameter(rotor, path, x)), SPEED)[0], refs)

        if path.endswith(".x"):
            coarse, fine = (np.mean(one_sided(f, x0, d), axis=0) for d in (h, h / 2))
        else:
            coarse, fine = ((f(x0 + d) - f(x0 - d)) / (2 * d) for d in (h, h / 2))
        got = modes_derivatives(result, k, refs)
        assert np.max(np.abs((4 * fine - coarse) / 3 - got)) < 1e-6 * np.max(np.abs(got)), path
    assert result.methods == ["analytic", "same-basis difference"]


def test_reassemble_still_builds_the_basis_anew():
    """reassemble (what a section's length uses) builds the perturbed rotor's own functions: with the disk
    moved off the end, piecewise-legendre gets one element more."""
    rotor = rz.load("lee2002")
    system = rz.assemble(rotor, "piecewise-legendre", 16)
    moved = with_parameter(rotor, "disks[0].x", 0.9)
    assert len(reassemble(system, moved).bases["v"].breakpoints) == len(system.bases["v"].breakpoints) + 1
    assert len(same_basis(system, moved).bases["v"].breakpoints) == len(system.bases["v"].breakpoints)
