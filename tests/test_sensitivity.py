"""Eigenvalue, critical-speed and onset-speed sensitivities against independent finite differences.

The reference is a Richardson-extrapolated central difference of eigenvalues of the fully
re-assembled model (error O(h^4) + O(eps/h), well below 1e-7 relative at the steps used);
critical speeds at the perturbed points are refined independently (Newton in the second-order
form; onset speeds by Brent's method on the largest real part), so nothing here reuses the
left-eigenvector formula under test.
"""

import numpy as np
import pytest
from scipy.optimize import brentq

import ritzedu as rz
from ritzedu.analysis.eigen import eigensolve
from ritzedu.analysis.newton import newton_critical_speed
from ritzedu.model.edit import with_parameter, with_parameters
from ritzedu.studies.derivatives import matrix_derivative, reassemble

TOL = 1e-6
MODES = 8


def richardson(f, p, h):
    """df/dp: Richardson-extrapolated central difference; one-sided (3-point) at a bound."""
    def ok(x):
        try:
            f.check(x)
            return True
        except ValueError:
            return False

    if ok(p - h) and ok(p + h):
        d = lambda h: (f(p + h) - f(p - h)) / (2 * h)  # noqa: E731
    else:
        h = h if ok(p + 2 * h) else -h
        f0 = f(p)
        d = lambda h: (-3 * f0 + 4 * f(p + h) - f(p + 2 * h)) / (2 * h)  # noqa: E731
    return (4 * d(h / 2) - d(h)) / 3


class Eigenvalues:
    """lambda(p) near ``refs`` of the re-assembled rotor at ``speed`` (mode matched by nearest eigenvalue)."""

    def __init__(self, system, path, speed, refs):
        self.system, self.path, self.speed, self.refs = system, path, speed, refs

    def check(self, x):
        with_parameter(self.system.rotor, self.path, x)

    def __call__(self, x):
        s = reassemble(self.system, with_parameter(self.system.rotor, self.path, x))
        lam, _ = eigensolve(s, self.speed)
        return np.array([lam[np.argmin(np.abs(lam - r))] for r in self.refs])


def damped_rotor():
    """lee2002 with Kelvin-Voigt internal damping and external damping: circulatory Omega K_circ1."""
    return with_parameters(rz.load("lee2002"), {"shaft.internal_damping": 0.002, "shaft.external_damping": 0.05})


# path -> relative step (absolute for parameters whose value is 0). A station's x only inside the
# shaft: at an end the derivative is that of the converged model, not of this one
# (tests/test_station_sensitivity.py)
CASES = {
    "lee2002": (lambda: rz.load("lee2002"), 4.0, {
        "bearings[0].kyy": 3e-3, "bearings[1].kzz": 3e-3, "bearings[0].cyy": 3e-3, "bearings[1].x": 1e-3,
        "disks[0].mass_ratio": 3e-3, "disks[0].polar_gyration": 3e-3,
        "shaft.kappa_prime": 3e-3, "shaft.radius": 3e-3, "bearings[0].kyz": 1.0}),
    "crosscoupled": (lambda: rz.load("crosscoupled"), 20.0, {
        "bearings[*].kyz[1]": 3e-3, "bearings[0].kyy[0]": 3e-3, "bearings[1].cyy[1]": 3e-3,
        "disks[0].mass_ratio": 3e-3, "shaft.radius": 3e-3}),
    "damped": (damped_rotor, 10.0, {
        "shaft.internal_damping": 3e-3, "shaft.external_damping": 3e-3, "shaft.kappa_prime": 3e-3,
        "bearings[0].kyy": 3e-3, "disks[0].transverse_gyration": 3e-3}),
}


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request):
    make, speed, steps = CASES[request.param]
    system = rz.assemble(make(), "free-free-eb", 10)
    return request.param, system, speed, steps


def _step(value, rel):
    return rel * abs(value) if value else rel


def oscillating(result, count=MODES):
    """The first ``count`` modes that oscillate (damping ratio < 0.3): Kelvin-Voigt internal damping
    makes the high Ritz modes overdamped (Re lambda ~ -eta omega^2), which are no one's interest."""
    lam = result.eigenvalues
    return np.nonzero(np.abs(lam.real) < 0.3 * np.abs(lam))[0][:count]


def relative_error(reference, derivative, floor=1e-6):
    """|FD - analytic| / |analytic| per mode; modes whose derivative is below ``floor`` times the
    largest are compared against that floor (their relative error is meaningless)."""
    floor = floor * np.abs(derivative).max()
    return np.abs(reference - derivative) / np.maximum(np.abs(derivative), floor)


def test_eigenvalue_derivatives_match_finite_differences(case):
    name, system, speed, steps = case
    result = rz.sensitivity(system, speed, parameters=list(steps))
    modes = oscillating(result)
    refs = result.eigenvalues[modes]
    worst = {}
    for k, path in enumerate(result.parameters):
        fd = richardson(Eigenvalues(system, path, speed, refs), result.values[k], _step(result.values[k], steps[path]))
        worst[path] = relative_error(fd, result.derivatives[modes, k]).max()
    assert max(worst.values()) < TOL, (name, worst)


def test_speed_derivatives_match_finite_differences(case):
    """d lambda/dOmega: G1, plus K_circ1 (damped) and the speed-dependent bearings (crosscoupled)."""
    name, system, speed, _ = case
    result = rz.sensitivity(system, speed, parameters=["disks[0].mass_ratio"])
    modes = oscillating(result)
    refs = result.eigenvalues[modes]

    def lam(s):
        values, _ = eigensolve(system, s)
        return np.array([values[np.argmin(np.abs(values - r))] for r in refs])

    h = 1e-2
    d1 = (lam(speed + h) - lam(speed - h)) / (2 * h)
    d2 = (lam(speed + h / 2) - lam(speed - h / 2)) / h
    fd = (4 * d2 - d1) / 3
    assert relative_error(fd, result.speed_derivatives[modes]).max() < TOL, name


def test_both_state_space_forms_give_the_same_derivatives(lee_system):
    """The paper's S = [[-K, 0], [0, M]] and S = diag(I, M) are different pencils with the same
    eigenvalues: the formula PhiL^T (dR - lambda dS) Phi must not depend on the form."""
    paths = ["bearings[0].kyy", "disks[0].mass_ratio", "shaft.radius"]
    paper = rz.sensitivity(lee_system, 4.0, paths, form="paper")
    identity = rz.sensitivity(lee_system, 4.0, paths, form="identity")
    inverse = rz.sensitivity(lee_system, 4.0, paths)  # left vectors from the inverse of the right ones
    scale = np.abs(paper.derivatives).max(axis=0)
    assert np.all(np.abs(paper.derivatives - identity.derivatives) <= 1e-8 * scale)
    assert np.all(np.abs(paper.derivatives - inverse.derivatives) <= 1e-8 * scale)


def test_the_conjugate_right_eigenvector_gives_the_wrong_damping_derivative(lee_system):
    """Bearing damping makes the system non-self-adjoint: the Rayleigh-quotient guess with conj(q) in
    place of the left eigenvector, -q^H (lambda^2 dM + lambda dD + dK) q / q^H (2 lambda M + D) q,
    misses d Re(lambda)/dk_yy of the first mode entirely (the exact one is checked against finite
    differences above)."""
    from ritzedu.analysis.modal import ModalResult

    result = rz.sensitivity(lee_system, 4.0, ["bearings[0].kyy"])
    modal = ModalResult(lee_system, 4.0)
    dM, dD, dK = matrix_derivative(lee_system, "bearings[0].kyy").at(4.0)
    M, C, G, _ = lee_system.matrices(4.0)
    n = lee_system.n
    q, lam = modal.vectors[:n, 0], modal.eigenvalues[0]
    guess = -(q.conj() @ (lam**2 * dM + lam * dD + dK) @ q) / (q.conj() @ (2 * lam * M + C + G) @ q)
    exact = result.derivatives[0, 0]
    assert abs(guess.real - exact.real) > 0.5 * abs(exact.real)
    assert abs(guess - exact) > 1e-2 * abs(exact)


def test_analytic_matrix_derivatives_equal_the_reassembled_difference(lee_system):
    """Each analytic dA/dp against the Richardson difference of re-assembled matrices."""
    from ritzedu.studies.derivatives import _assembled

    damped = rz.assemble(damped_rotor(), "free-free-eb", 10)
    cross = rz.assemble(rz.load("crosscoupled"), "free-free-eb", 10)
    for system, path in [(lee_system, "shaft.radius"), (cross, "disks[0].x"), (lee_system, "bearings[1].x"),
                         (lee_system, "disks[0].transverse_gyration"), (damped, "shaft.kappa_prime"),
                         (damped, "shaft.internal_damping"), (lee_system, "bearings[0].cyy")]:
        analytic = matrix_derivative(system, path)
        assert analytic.method == "analytic"
        numeric = _assembled(system, path, analytic.value)
        # the re-assembled difference carries round-off of K (~1e5) / h: judged against the largest derivative
        scale = max(np.abs(b).max() for b in numeric.at(7.0))
        for a, b in zip(analytic.at(7.0), numeric.at(7.0)):
            assert np.abs(a - b).max() <= 1e-6 * scale, path


def test_a_basis_built_from_the_rotor_is_held_fixed():
    """Timoshenko beam modes are built from kappa' and r: d lambda/dp holds them fixed (the perturbed
    rotor in the same functions), so kappa' goes by the analytic formula, as for any family."""
    system = rz.assemble(rz.load("lee2002"), "timoshenko", 6)
    assert matrix_derivative(system, "shaft.kappa_prime").method == "analytic"
    assert matrix_derivative(system, "bearings[0].kyy").method == "analytic"


# Newton's critical speeds are reproducible to ~1e-12 absolute: a small parameter (c_e = 0.05) needs a
# larger relative step for the difference quotient to resolve a small derivative to 1e-6
CRITICAL_STEPS = {("damped", "shaft.external_damping"): 2e-2}
# the onset speed is found to ~1e-10 (Re lambda carries eps * max|lambda| of the overdamped modes):
# kappa' moves it little, so its difference quotient needs a larger step
ONSET_STEPS = {("damped", "shaft.kappa_prime"): 3e-2}


def _newton_critical(system, c, q):
    res = newton_critical_speed(system, c.speed, c.eigenvalue.real, q, order=c.order, xtol=1e-12)
    assert res is not None
    return res[0]


class CriticalSpeeds:
    """The critical speeds of the perturbed rotor, each refined by Newton from the nominal one."""

    def __init__(self, system, path, crit):
        from ritzedu.studies.speeds import mode_at

        self.system, self.path, self.crit = system, path, crit
        self.q = []
        for c in crit:
            modal, k = mode_at(system, c.speed, c.eigenvalue)
            self.q.append(modal.all_vectors[: system.n, k])

    def check(self, x):
        with_parameter(self.system.rotor, self.path, x)

    def __call__(self, x):
        s = reassemble(self.system, with_parameter(self.system.rotor, self.path, x))
        return np.array([_newton_critical(s, c, q) for c, q in zip(self.crit, self.q)])


def test_critical_speed_derivatives_match_finite_differences(case):
    name, system, _, steps = case
    crit = rz.find_critical_speeds(system, max_speed=50.0, count=101)
    paths = list(steps)[:4]
    result = rz.critical_speed_sensitivity(system, paths, critical_speeds=crit)
    assert len(result.speeds) >= 2
    for k, path in enumerate(paths):
        rel = CRITICAL_STEPS.get((name, path), steps[path])
        fd = richardson(CriticalSpeeds(system, path, crit), result.values[k], _step(result.values[k], rel))
        # the refined speeds carry ~1e-12 of Newton tolerance: a speed the parameter hardly moves
        # (derivative below 1e-3 of the largest) is compared against that floor
        assert relative_error(fd, result.derivatives[:, k], floor=1e-3).max() < TOL, (name, path)


def _onset(system, guess):
    def growth(s):  # the scaled modal eigensolver: Re(lambda) to round-off of max |lambda| * eps
        return eigensolve(system, s)[0].real.max()

    return brentq(growth, guess - 0.3, guess + 0.3, xtol=1e-14, rtol=1e-15)


@pytest.mark.parametrize("name", ["crosscoupled", "damped"])
def test_onset_speed_derivatives_match_finite_differences(name):
    make, _, steps = CASES[name]
    system = rz.assemble(make(), "free-free-eb", 10)
    paths = list(steps)[:3]
    result = rz.onset_speed_sensitivity(system, paths, max_speed=30.0, count=121)
    assert len(result.speeds) == 1
    onset = result.speeds[0]
    for k, path in enumerate(paths):
        class Onset:
            def check(self, x):
                with_parameter(system.rotor, path, x)

            def __call__(self, x):
                return _onset(reassemble(system, with_parameter(system.rotor, path, x)), onset)

        rel = ONSET_STEPS.get((name, path), steps[path])
        fd = richardson(Onset(), result.values[k], _step(result.values[k], rel))
        assert abs(fd - result.derivatives[0, k]) <= TOL * abs(result.derivatives[0, k]), (name, path)


def test_sensitivity_result_protocol(lee_system):
    import json

    result = rz.sensitivity(lee_system, 4.0, ["bearings[0].kyy", "disks[0].mass_ratio"])
    assert result.derivatives.shape == (lee_system.n, 2)
    json.dumps(result.to_dict(), allow_nan=False)
    assert "bearings[0].kyy" in str(result)
    frame = result.frame()
    assert list(frame["parameter"][:2]) == ["bearings[0].kyy", "disks[0].mass_ratio"]
    ax = result.plot(mode=0)
    assert len(ax.patches) == 4


def test_sensitivity_rejects_paths_that_name_nothing(lee_system):
    from ritzedu.errors import ModelError

    with pytest.raises(ModelError, match="kxy"):
        rz.sensitivity(lee_system, 4.0, ["bearings[0].kxy"])
    with pytest.raises(ModelError, match="out of range"):
        rz.sensitivity(lee_system, 4.0, ["disks[3].mass_ratio"])
