"""Composite Gauss-Legendre quadrature on [0, 1], split at given breakpoints (a leaf: bases, assembly and
the FE model use it, so it belongs to none of them)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

__all__ = ["gauss_legendre", "composite_rule"]


@lru_cache(maxsize=64)
def _leggauss(m: int):
    t, w = np.polynomial.legendre.leggauss(m)
    t.flags.writeable = False
    w.flags.writeable = False
    return t, w


def gauss_legendre(m: int, a: float = 0.0, b: float = 1.0):
    """``m``-point Gauss-Legendre nodes and weights on [a, b], shapes ``(m,)``.

    Exact for polynomials of degree 2m - 1.
    """
    t, w = _leggauss(int(m))
    half = 0.5 * (b - a)
    return a + half * (t + 1.0), half * w


def composite_rule(points_per_segment: int, breakpoints=()):
    """Nodes and weights on [0, 1] with segments split at ``breakpoints``.

    Breakpoints outside (0, 1) and duplicates are ignored. Returns ``(x, w)``
    with shape ``(k m,)`` for k segments, nodes in increasing order.
    """
    cuts = np.unique(np.concatenate(([0.0, 1.0], np.asarray(breakpoints, dtype=float))))
    cuts = cuts[(cuts >= 0.0) & (cuts <= 1.0)]
    t, w = _leggauss(int(points_per_segment))
    a, b = cuts[:-1, None], cuts[1:, None]
    half = 0.5 * (b - a)
    x = (a + half * (t + 1.0)).ravel()
    weights = (half * w).ravel()
    return x, weights
