"""Checks of lesson 02 (the Ritz series and its bases, Eq. 7): the student's functions at the check's inputs."""

import functools

import numpy as np

from . import Hint, call, close, exercise, require


@functools.lru_cache(maxsize=None)
def _roots(k):
    from ritzedu.bases.free_free_eb import free_free_roots

    return free_free_roots(k)


def _stable(n, x):
    from ritzedu.bases import get_family

    return get_family("free-free-eb").build(n, "displacement").values(x)[:, 2:]


@exercise(1)
def ex1(flexible_values):
    """Values at the check's points against ritzedu's stable form; |psi| = 2 at both ends for N = 40."""
    x = np.array([0.0, 0.37, 0.81, 1.0])
    for n in (8, 13):
        got = call(flexible_values, n, x.copy(), name="flexible_values")
        close(got, _stable(n, x), f"flexible_values({n}, [0, 0.37, 0.81, 1]) (ritzedu's free-free basis, N = {n})",
              rtol=1e-8, atol=1e-9)
    ends = call(flexible_values, 40, np.array([0.0, 1.0]), name="flexible_values")
    close(np.abs(np.asarray(ends, dtype=float)), np.full((2, 38), 2.0), "|flexible_values(40, [0, 1])|", atol=1e-9)
    return "the stable form is exact at the ends up to beta ~ 120, where the textbook form has lost every digit."


@functools.lru_cache(maxsize=None)
def _grid_errors():
    """Largest error of the textbook form on the lesson's 401 points, flexible modes k = 1..22 (N = k + 2)."""
    x = np.linspace(0.0, 1.0, 401)
    stable = _stable(24, x)
    errors = []
    for k, beta in enumerate(_roots(22)):
        s = (np.cosh(beta) - np.cos(beta)) / (np.sinh(beta) - np.sin(beta))
        literal = np.cosh(beta * x) + np.cos(beta * x) - s * (np.sinh(beta * x) + np.sin(beta * x))
        errors.append(np.abs(literal - stable[:, k]).max())
    return np.array(errors)


@exercise(2)
def ex2(first_failure):
    """The defining property: at N the grid error exceeds the tolerance, at every smaller N it does not."""
    errors = _grid_errors()
    for tolerance in (0.02, 1e-6, 3e-9):
        got = call(first_failure, tolerance, name="first_failure")
        require(np.ndim(got) == 0, f"first_failure({tolerance:g}) should return one N, not {type(got).__name__}")
        try:
            n = int(got)
        except (TypeError, ValueError):
            raise Hint(f"first_failure({tolerance:g}) should return an integer N, not {got!r}") from None
        require(n == got and 3 <= n <= 24, f"first_failure({tolerance:g}) should be an integer N with 3 <= N <= 24 "
                                           f"(N = k + 2, k counting the flexible modes from 1)")
        if errors[n - 3] <= tolerance:
            raise Hint(f"first_failure({tolerance:g}) is too small: at that N the largest error on the lesson's "
                       "grid x does not exceed the tolerance yet")
        if np.any(errors[:n - 3] > tolerance):
            raise Hint(f"first_failure({tolerance:g}) is too large: a smaller N already exceeds the tolerance "
                       "(measure the largest error on the lesson's 401-point grid x, not at one point)")
    return (f"the textbook form misses by 1 % of |psi| at N = {int(first_failure(0.02))}, "
            f"and has lost 6 digits by N = {int(first_failure(1e-6))}.")


@exercise(3)
def ex3(gram):
    """Gram matrices with enough Gauss points (the identity) and with too few (not the identity)."""
    from ritzedu.bases import get_family

    legendre = get_family("legendre")
    for n, points in ((40, 40), (40, 24), (7, 4)):
        nodes, weights = np.polynomial.legendre.leggauss(points)
        values = legendre.build(n, "displacement").values(0.5 * (nodes + 1.0))
        want = np.einsum("p,pj,pk->jk", 0.5 * weights, values, values)
        close(call(gram, n, points, name="gram"), want,
              f"gram({n}, {points}) (numpy's {points}-point Gauss rule mapped to [0, 1])", rtol=0, atol=1e-11)
    return "40 points integrate degree 78 exactly; with 24 the Gram matrix is visibly not the identity."
