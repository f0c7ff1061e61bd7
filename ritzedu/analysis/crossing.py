"""Crossing refinement: the one place where a speed with a property of a tracked mode is solved.

Two crossings are solved for a mode followed by its eigenvector (:mod:`ritzedu.analysis.tracking`)
(theory: docs/theory/state_space.md, docs/theory/stability.md):

* a **critical speed** of order m: Im lambda(Omega) = m Omega (m = 1: the 1X line);
* an **onset of instability**: Re lambda(Omega) = 0.

:func:`critical_crossing` and :func:`onset_crossing` take a bracket [a, b] (from a speed grid)
and a reference state vector of the mode. A critical speed is first refined by Newton's method
in the second-order form (:mod:`ritzedu.analysis.newton`, quadratic, one small linear solve per
step) from the linear interpolation of the bracket; the result is accepted only when it lies in
the bracket and its eigenvector still resembles the starting one (MAC > 0.5). Otherwise,
and for onsets, the bracketed root is found by :func:`refine_root` (Brent's method), the mode
being re-identified at every trial speed. :func:`critical_crossing_near` continues a critical
speed from a nearby guess without a bracket (leading blocks of another size).

Results are ``(speed, eigenvalue, state vector)`` or None when the bracket holds no clean
crossing of that mode (its identity changed inside the interval).
"""

from __future__ import annotations

import numpy as np

from .tracking import LOST_MAC, follow, mac

__all__ = ["sign_brackets", "refine_root", "critical_crossing", "critical_crossing_near", "onset_crossing"]


def sign_brackets(values):
    """``[(i, j), ...]``: index pairs of a sampled function ``values`` (s,) that bracket a root.

    A root is a sign change between two neighbouring nonzero samples, exact zeros between them
    included: a zero on a grid speed between samples of opposite signs is bracketed by them
    (``j > i + 1``), where ``sign(g[i]) * sign(g[i + 1]) < 0`` alone would drop it. A zero where
    the function only touches the axis (one sign on both sides) is no crossing, nor are zeros at
    the ends of the grid (a mode without frequency at speed 0 has Im lambda - Omega = 0 there,
    which is no critical speed). NaN never brackets.
    """
    g = np.asarray(values, dtype=float)
    nonzero = np.flatnonzero(g != 0.0)
    return [(int(i), int(j)) for i, j in zip(nonzero[:-1], nonzero[1:]) if g[i] * g[j] < 0]  # False for NaN


def refine_root(f, a, b, xtol=1e-10):
    """The root of ``f`` in [a, b] by Brent's method, to ``xtol`` absolute (plus 4 eps relative).

    ``f(a)`` and ``f(b)`` must have opposite signs (or one be zero); returns None otherwise.
    """
    from scipy.optimize import brentq

    memo = {}

    def g(x):
        x = float(x)
        if x not in memo:
            memo[x] = float(f(x))
        return memo[x]

    fa, fb = g(a), g(b)
    if fa == 0.0:
        return float(a)
    if fb == 0.0:
        return float(b)
    if np.sign(fa) == np.sign(fb) or not (np.isfinite(fa) and np.isfinite(fb)):
        return None
    return float(brentq(g, float(a), float(b), xtol=xtol, rtol=4 * np.finfo(float).eps))


def _tracked(system, reference_vector, reference_eigenvalue, solver):
    cache = {}

    def at(speed):
        speed = float(speed)
        if speed not in cache:
            cache[speed] = follow(system, speed, reference_vector, reference_eigenvalue, solver)
        return cache[speed]

    return at


def _newton(system, speed, lam, vector, order, xtol):
    """Newton's method from ``(speed, lam, vector)``: ``(speed, lambda, state vector)`` or None.

    The converged pair solves the second-order eigenproblem (to ``xtol``); it is the followed
    mode when its MAC with the starting vector exceeds LOST_MAC = 0.5 (two different modes,
    nearly M-orthogonal, cannot both resemble one vector that much).
    """
    from .eigen import _normalise
    from .newton import newton_critical_speed

    n = system.n
    found = newton_critical_speed(system, speed, lam, vector[:n], order, xtol=0.1 * xtol)
    if found is None:
        return None
    root, lam_n, q = found
    if mac(system, vector[:n], q)[0, 0] <= LOST_MAC:
        return None
    state = _normalise(system, np.concatenate([q, lam_n * q])[:, None])[:, 0]
    return float(root), complex(lam_n), state


def critical_crossing(system, a, b, reference_vector, order=1, xtol=1e-10, reference_eigenvalue=None,
                      solver=None, guess=None, start=None):
    """The critical speed of order ``order`` in [a, b] of the mode like ``reference_vector`` (2n,).

    Solves Im lambda(Omega) = order * Omega for the mode followed from the reference (see the
    module docstring): Newton's method from ``guess`` (default: the linear interpolation of
    the gaps at a and b) and the followed mode there (or ``start = (lambda, vector)``, an
    approximation of it, e.g. from a reduced model), accepted when it lands in [a, b] on the
    same mode; else Brent's method on [a, b]. Returns ``(speed, eigenvalue, vector)`` or None when Im lambda - order
    Omega of the followed mode does not change sign on [a, b].
    """
    at = _tracked(system, reference_vector, reference_eigenvalue, solver)

    def gap(speed):
        return at(speed)[0].imag - order * speed

    if solver is None:
        if guess is None:
            ga, gb = gap(a), gap(b)
            guess = a + (b - a) * ga / (ga - gb) if ga != gb else 0.5 * (a + b)
        lam, vec = at(guess) if start is None else start
        found = _newton(system, guess, lam, np.asarray(vec), order, xtol)
        if found is not None and a <= found[0] <= b:
            return found
    root = refine_root(gap, a, b, xtol)
    if root is None:
        return None
    lam, vec = at(root)
    return float(root), complex(lam), vec


def critical_crossing_near(system, speed, reference_vector, order=1, xtol=1e-10, reference_eigenvalue=None,
                           max_steps=12):
    """The critical speed nearest ``speed`` of the mode like ``reference_vector``, without a bracket.

    Newton's method from ``speed`` first; when it fails or lands on another mode, a bracket
    is searched by steps of growing length (5 % of the speed, doubling) towards the side where
    Im lambda - order Omega shrinks, then refined by :func:`critical_crossing`. Returns
    ``(speed, eigenvalue, vector)`` or None.
    """
    at = _tracked(system, reference_vector, reference_eigenvalue, None)
    speed = float(speed)
    lam, vec = at(speed)
    found = _newton(system, speed, lam, vec, order, xtol)
    if found is not None:
        return found

    def gap(s):
        return at(s)[0].imag - order * s

    g0 = gap(speed)
    h = 0.05 * max(speed, 1.0)
    direction = 1.0 if gap(speed + 1e-3 * h) * g0 < g0 * g0 else -1.0
    lo = speed
    for _ in range(max_steps):
        hi = max(lo + direction * h, 0.0)
        if hi == lo:
            return None
        if np.sign(gap(hi)) != np.sign(g0):
            a, b = sorted((lo, hi))
            return critical_crossing(system, a, b, at(lo)[1], order, xtol, at(lo)[0])
        lo, h = hi, 2.0 * h
    return None


def onset_crossing(system, a, b, reference_vector, xtol=1e-10, threshold=0.0, reference_eigenvalue=None):
    """Where Re lambda of the mode like ``reference_vector`` crosses zero in [a, b] (onset or
    restabilisation): ``(speed, eigenvalue, vector)`` or None.

    When round-off hides the sign change of Re lambda itself, the crossing of Re lambda =
    ``threshold`` (the level that decides what counts as unstable) is taken instead.
    """
    at = _tracked(system, reference_vector, reference_eigenvalue, None)
    root = refine_root(lambda s: at(s)[0].real, a, b, xtol)
    if root is None and threshold:
        root = refine_root(lambda s: at(s)[0].real - threshold, a, b, xtol)
    if root is None:
        return None
    lam, vec = at(root)
    return float(root), complex(lam), vec
