from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 02 (the Ritz series and its bases, Eq. 7).

References: ritzedu's stable free-free basis, |psi| = 2 at both ends of every flexible mode, the defining
property of the first failure of the textbook form, and numpy's Gauss-Legendre rule.
"""

import numpy as np


def _flexible(n, x):
    from ritzedu.bases import get_family

    return get_family("free-free-eb").build(n, "displacement").values(x)[:, 2:]


def ex1(flexible_values):
    rng = np.random.default_rng(2)
    for n in (5, 9, 23, 40):
        x = np.concatenate([[0.0, 1.0], np.sort(rng.uniform(0.0, 1.0, 5))])
        got = array(call(flexible_values, n, x.copy(), what=f"flexible_values({n}, x)"),
                    f"flexible_values({n}, x)", shape=(len(x), n - 2))
        check(np.allclose(np.abs(got[:2]), 2.0, rtol=0.0, atol=1e-9),
              f"flexible_values({n}, [0, 1, ...]): |psi| should be 2 at both ends")
        agree(got, _flexible(n, x), f"flexible_values({n}, x) at points of the test's", rtol=1e-8, atol=1e-9)


def _textbook_errors(x):
    """Max over ``x`` of |textbook form - stable form| for the flexible modes k = 1..22 (N = k + 2)."""
    from ritzedu.bases.free_free_eb import free_free_roots

    roots = free_free_roots(22)
    stable = _flexible(24, x)
    errors = []
    for k, beta in enumerate(roots):
        s = (np.cosh(beta) - np.cos(beta)) / (np.sinh(beta) - np.sin(beta))
        literal = np.cosh(beta * x) + np.cos(beta * x) - s * (np.sinh(beta * x) + np.sin(beta * x))
        errors.append(float(np.max(np.abs(literal - stable[:, k]))))
    return np.array(errors)


def ex2(first_failure):
    errors = _textbook_errors(np.linspace(0.0, 1.0, 401))
    # tolerances halfway (geometrically) between the errors at N and N + 1, far from both, so that
    # another fine grid of points gives the same answer; N = 7, 10, 11, 13 (not the lesson's 12)
    for n in (7, 10, 11, 13):
        i = n - 3
        assert np.all(errors[:i + 1] < errors[i + 1])
        tolerance = float(np.sqrt(max(errors[:i + 1]) * errors[i + 1]))
        got = integer(call(first_failure, tolerance, what=f"first_failure({tolerance:.3g})"),
                      f"first_failure({tolerance:.3g})")
        check(got == n + 1, f"first_failure({tolerance:.3g}) is not the first N at which the textbook form's "
                            "largest error on the lesson's grid exceeds the tolerance")


def ex3(gram):
    from ritzedu.bases import get_family

    legendre = get_family("legendre")
    for n, points in ((12, 12), (30, 17), (25, 40), (9, 5)):
        nodes, weights = np.polynomial.legendre.leggauss(points)
        values = legendre.build(n, "displacement").values(0.5 * (nodes + 1.0))
        want = np.einsum("p,pj,pk->jk", 0.5 * weights, values, values)
        agree(call(gram, n, points, what=f"gram({n}, {points})"), want, f"gram({n}, {points})", rtol=0.0, atol=1e-11)
