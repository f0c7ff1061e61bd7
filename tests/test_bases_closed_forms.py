"""Ritz frequencies of bare shafts against closed forms computed here from their formulas.

ritzedu's dimensionless Timoshenko shaft (theory: docs/theory/scaling.md, docs/theory/energies.md), rho = r^2/4:
  T = 1/2 Int (v_t^2 + rho alpha_t^2),  V = 1/2 Int (alpha'^2 + kappa' (v' - alpha)^2)
gives  v_tt = kappa' (v'' - alpha')  and  rho alpha_tt = alpha'' + kappa' (v' - alpha).

* Pinned-pinned: v = a sin(k x), alpha = b cos(k x), k = n pi, turn the equations
  into (kappa' k^2 - w^2) a - kappa' k b = 0 and -kappa' k a + (k^2 + kappa' - rho w^2) b = 0,
  whose determinant is the quadratic  rho w^4 - (rho kappa' k^2 + k^2 + kappa') w^2 + kappa' k^4 = 0.
* Spinning at Omega (docs/theory/energies.md: T gains -r^2 Omega alpha_t beta, polar inertia r^2/2 = 2 rho):
  with zeta = v + i w, gamma = alpha - i beta and zeta = a sin(kx) e^{i w t} (w > 0 forward, w < 0
  backward), gamma = b cos(kx) e^{i w t}, the alpha equation gains +2 rho Omega w b, so
  (kappa' k^2 - w^2)(k^2 + kappa' - rho w^2 + 2 rho Omega w) - kappa'^2 k^2 = 0, a quartic in w.
* Clamped-free and clamped-clamped: v = C1 cosh(ax) + C2 sinh(ax) + C3 cos(bx) + C4 sin(bx)
  below the cut-off, a^2 and -b^2 the roots u of u^2 + w^2 (rho + 1/kappa') u + w^2 (rho w^2/kappa' - 1) = 0
  (from e^{sx}: (kappa' s^2 + w^2) a = kappa' s b and the alpha equation), alpha from
  alpha = (s + w^2/(kappa' s)) v for each exponential; the 4 x 4 determinant of the end
  conditions (clamped v = alpha = 0, free alpha' = 0 and v' - alpha = 0) is solved by brentq.
  That determinant is itself checked against the Euler-Bernoulli equations 1 + cos(b) cosh(b) = 0
  and cos(b) cosh(b) = 1 in the slender limit.
Frequencies come from the y-plane blocks of K and M (scipy.linalg.eigh, no bearings, no disks).
"""

import numpy as np
import pytest
from scipy.linalg import eigh
from scipy.optimize import brentq

import ritzedu as rz
from ritzedu.errors import BasisError
from ritzedu.model import Rotor, Shaft, Supports

KAPPA, R = 400.0, 0.08  # a stubby shaft: shear and rotary inertia change the frequencies by tens of per cent
RHO = R * R / 4.0
FAMILIES = ["legendre", "eb-modes", "timoshenko", "piecewise-legendre"]


def beam(left, right, kappa=KAPPA, r=R):
    return Rotor(Shaft(kappa, r), supports=Supports(left, right), name=f"{left}-{right}")


def ritz_frequencies(rotor, family, n, count=3):
    """Lowest frequencies of the y plane (v, alpha), from the symmetric problem K q = w^2 M q."""
    system = rz.assemble(rotor, family, n)
    sl = slice(0, system.slices["alpha"].stop)
    w2 = eigh(system.K(0.0)[sl, sl], system.M[sl, sl], eigvals_only=True)
    return np.sqrt(np.clip(w2[:count], 0.0, None))


def pinned_pinned_exact(count=3, kappa=KAPPA, rho=RHO):
    k = np.pi * np.arange(1, count + 1)
    a, b, c = rho, -(rho * kappa * k ** 2 + k ** 2 + kappa), kappa * k ** 4
    return np.sqrt((-b - np.sqrt(b * b - 4 * a * c)) / (2 * a))


def _u_roots(w, kappa, rho):
    p, q = w * w * (rho + 1.0 / kappa), w * w * (rho * w * w / kappa - 1.0)
    d = np.sqrt(p * p - 4 * q)
    return (-p + d) / 2.0, (-p - d) / 2.0  # a^2 > 0 (below the cut-off), -b^2 < 0


def _end_determinant(w, left, right, kappa, rho):
    ua, ub = _u_roots(w, kappa, rho)
    a, b = np.sqrt(ua), np.sqrt(-ub)
    ta, tb = a + w * w / (kappa * a), b - w * w / (kappa * b)

    def state(x):
        ch, sh, c, s = np.cosh(a * x), np.sinh(a * x), np.cos(b * x), np.sin(b * x)
        v = np.array([ch, sh, c, s])
        al = np.array([ta * sh, ta * ch, -tb * s, tb * c])
        dal = np.array([ta * a * ch, ta * a * sh, -tb * b * c, -tb * b * s])
        # v' - alpha with a - ta = -w^2/(kappa' a) and b - tb = w^2/(kappa' b) taken out by hand
        # (the difference of two nearly equal terms for a slender shaft), row scaled by kappa'/w^2
        shear = np.array([-sh / a, -ch / a, -s / b, c / b])
        return {"clamped": (v, al), "free": (dal, shear)}

    rows = list(state(0.0)[left]) + list(state(1.0)[right])
    return np.linalg.det(np.array(rows))


def timoshenko_exact(left, right, count=3, kappa=KAPPA, rho=RHO, top=None):
    top = top or 0.9 * np.sqrt(kappa / rho)
    grid = np.linspace(0.3, top, 4000)
    f = np.array([_end_determinant(w, left, right, kappa, rho) for w in grid])
    roots = [brentq(_end_determinant, grid[i], grid[i + 1], args=(left, right, kappa, rho), xtol=1e-14)
             for i in np.nonzero(np.sign(f[:-1]) != np.sign(f[1:]))[0]]
    assert len(roots) >= count
    return np.array(roots[:count])


def euler_bernoulli_roots(equation, count=3):
    """beta_k of 1 + cos b cosh b = 0 ("cf") or cos b cosh b = 1 ("cc"), as cos b + -sech b = 0."""
    sign = 1.0 if equation == "cf" else -1.0
    g = lambda b: np.cos(b) + sign / np.cosh(b)
    grid = np.linspace(0.5, (count + 1) * np.pi, 2000)
    vals = g(grid)
    return np.array([brentq(g, grid[i], grid[i + 1]) for i in np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]][:count])


def _first_n_within(rotor, family, exact, tol=1e-6, sizes=(4, 6, 8, 10, 12, 14, 16, 18, 20)):
    for n in sizes:
        try:
            err = np.max(np.abs(ritz_frequencies(rotor, family, n, exact.size) / exact - 1.0))
        except BasisError:
            continue
        if err <= tol:
            return n, err
    return None, err


def test_the_timoshenko_determinant_tends_to_euler_bernoulli_for_a_slender_shaft():
    # a check of the closed form itself: kappa' -> oo, r -> 0 leaves w = beta^2
    for ends, eq in ((("clamped", "free"), "cf"), (("clamped", "clamped"), "cc")):
        w = timoshenko_exact(*ends, kappa=1e10, rho=1e-12, top=200.0)
        assert np.sqrt(w) == pytest.approx(euler_bernoulli_roots(eq), rel=1e-7)


@pytest.mark.parametrize("family", FAMILIES)
def test_pinned_pinned_timoshenko_beam_quadratic(family):
    exact = pinned_pinned_exact()
    n, err = _first_n_within(beam("pinned", "pinned"), family, exact)
    assert n is not None, f"{family}: best relative error {err:.2e}"


@pytest.mark.parametrize("family", ["legendre", "timoshenko", "piecewise-legendre"])
@pytest.mark.parametrize("ends", [("clamped", "free"), ("clamped", "clamped")])
def test_clamped_beams_reach_the_timoshenko_frequency_equation(family, ends):
    exact = timoshenko_exact(*ends)
    n, err = _first_n_within(beam(*ends), family, exact)
    assert n is not None, f"{family} {ends}: best relative error {err:.2e}"


@pytest.mark.parametrize("ends", [("clamped", "free"), ("clamped", "clamped")])
def test_eb_modes_on_clamped_timoshenko_shafts_converge_slowly_but_from_above(ends):
    # Euler-Bernoulli clamped modes also force v' = 0 at the clamp, where a Timoshenko shaft
    # has a shear strain: not a geometric condition, so the series still converges, but only
    # algebraically (the family for this case is timoshenko or a polynomial one)
    exact = timoshenko_exact(*ends)
    errors = [ritz_frequencies(beam(*ends), "eb-modes", n)[0] / exact[0] - 1.0 for n in (4, 8, 12, 16, 20)]
    assert all(e > 0 for e in errors)
    assert all(b < a for a, b in zip(errors, errors[1:]))
    assert errors[-1] < 1e-2


def test_eb_modes_reach_euler_bernoulli_clamped_beams_on_a_slender_shaft():
    for ends, eq in ((("clamped", "free"), "cf"), (("clamped", "clamped"), "cc")):
        kappa, r = 1e5, 2e-3
        exact = timoshenko_exact(*ends, kappa=kappa, rho=r * r / 4, top=200.0)
        assert np.sqrt(exact) == pytest.approx(euler_bernoulli_roots(eq), rel=2e-3)  # nearly EB
        got = ritz_frequencies(beam(*ends, kappa=kappa, r=r), "eb-modes", 16)
        assert got == pytest.approx(exact, rel=1e-4)


def test_free_free_eb_refuses_pinned_ends():
    with pytest.raises(BasisError, match="free ends only"):
        rz.assemble(beam("pinned", "pinned"), "free-free-eb", 6)


def rotating_exact(speed, count=6, kappa=KAPPA, rho=RHO):
    """Lowest |w| of the quartic over n = 1..8 with their whirl sense (w > 0 forward)."""
    out = []
    for k in np.pi * np.arange(1, 9):
        coef = [rho, -2 * rho * speed, -(rho * kappa * k * k + k * k + kappa), 2 * rho * speed * kappa * k * k,
                kappa * k ** 4]
        roots = np.roots(coef)
        assert np.all(np.abs(roots.imag) < 1e-9 * np.abs(roots))
        out += [(abs(w), "forward" if w > 0 else "backward") for w in roots.real]
    out.sort()
    return np.array([w for w, _ in out[:count]]), [s for _, s in out[:count]]


@pytest.mark.parametrize("family", FAMILIES)
def test_pinned_pinned_spinning_shaft_quartic_forward_and_backward(family):
    speed = 30.0
    exact, sense = rotating_exact(speed)
    n = 10 if family == "timoshenko" else 16  # timoshenko: the 10 modes below the shear cut-off
    result = rz.modal(rz.assemble(beam("pinned", "pinned"), family, n), speed)
    assert result.frequencies[:6] == pytest.approx(exact, rel=1e-6)
    assert list(result.whirl[:6]) == sense
    # the gyroscopic stiffening: each forward whirl above the standing frequency, each backward below
    standing = pinned_pinned_exact(3)
    assert np.all(exact[[s == "forward" for s in sense]] > standing)
    assert np.all(exact[[s == "backward" for s in sense]] < standing)


def test_timoshenko_family_is_exact_with_as_many_terms_as_modes():
    # its functions are the modes: N = 3 gives the clamped-free frequencies to round-off
    exact = timoshenko_exact("clamped", "free")
    assert ritz_frequencies(beam("clamped", "free"), "timoshenko", 3) == pytest.approx(exact, rel=1e-9)
