"""Checks of lesson 02 (the Ritz series and its bases, Eq. 7): the student's functions at the check's inputs."""

import functools

import numpy as np

from . import call, close, exercise, require


def _textbook(x, beta):
    """The cosh/sinh free-free mode evaluated literally (accurate only for small beta)."""
    s = (np.cosh(beta) - np.cos(beta)) / (np.sinh(beta) - np.sin(beta))
    return np.cosh(beta * x) + np.cos(beta * x) - s * (np.sinh(beta * x) + np.sin(beta * x))


@functools.lru_cache(maxsize=None)
def _roots(k):
    from ritzedu.bases.free_free_eb import free_free_roots

    return free_free_roots(k)


@exercise(1)
def ex1(flexible_values):
    """Values at the check's points: the closed form where it is accurate, |psi| = 2 at the ends at N = 40."""
    x = np.array([0.0, 0.37, 0.81, 1.0])
    got = call(flexible_values, 8, x, name="flexible_values")
    want = np.stack([_textbook(x, b) for b in _roots(6)], axis=1)
    close(got, want, "flexible_values(8, [0, 0.37, 0.81, 1]) (compared with the closed form)", rtol=1e-6, atol=1e-7)
    ends = call(flexible_values, 40, np.array([0.0, 1.0]), name="flexible_values")
    close(np.abs(ends), np.full((2, 38), 2.0), "|flexible_values(40, [0, 1])|", atol=1e-9)
    return "the stable form agrees with the closed form where that is accurate, and is exact at the ends up to beta ~ 120."


@exercise(2)
def ex2(first_failure):
    """The first N at which the textbook form's |psi(1)| misses 2 by more than a tolerance, for three tolerances."""
    roots = _roots(40)
    for tolerance in (0.02, 1e-6, 0.5):
        want = next(k + 3 for k in range(40) if abs(abs(_textbook(1.0, roots[k])) - 2.0) > tolerance)
        got = call(first_failure, tolerance, name="first_failure")
        require(np.isscalar(got) or np.ndim(got) == 0, f"first_failure({tolerance}) should return one N, got {got!r}")
        require(got == want, f"first_failure({tolerance}) = {got}, but the textbook form first misses by more "
                             f"than {tolerance} at N = {want} (N = k + 2, k counts the flexible modes from 1)")
    return f"the textbook form breaks at N = {first_failure(0.02)} (1 %), and loses 6 digits already at N = {first_failure(1e-6)}."


@exercise(3)
def ex3(gram):
    """Gram matrices with enough Gauss points (the identity) and with too few (not the identity)."""
    from ritzedu.bases import get_family

    legendre = get_family("legendre")
    for n, points in ((40, 40), (40, 24), (7, 4)):
        nodes, weights = np.polynomial.legendre.leggauss(points)
        L = legendre.build(n, "displacement").values(0.5 * (nodes + 1.0))
        close(call(gram, n, points, name="gram"), L.T @ (0.5 * weights[:, None] * L),
              f"gram({n}, {points})", rtol=0, atol=1e-11)
    return "40 points integrate degree 78 exactly; with 24 the Gram matrix is visibly not the identity."
