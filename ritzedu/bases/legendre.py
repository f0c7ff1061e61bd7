"""Legendre polynomials on [0, 1], adapted to the geometric end conditions.

Free (nothing held at either end, theory: docs/theory/ritz_series.md): the orthonormal shifted
Legendre polynomials f_j(x) = sqrt(2j - 1) P_{j-1}(2x - 1), j = 1..N, so that
Int_0^1 f_j f_k dx = delta_jk.

Held at one or both ends (a displacement series at a pinned or clamped end, a
rotation series at a clamped or guided end): *integrated Legendre* functions,
whose slopes are the orthonormal Legendre polynomials g_k = sqrt(2k - 1) P_{k-1}:

* held at x = 0 only: F_k(x) = Int_0^x g_k, k = 1..N (F_1 = x);
* held at x = 1 only: F_1 = x - 1, then F_k for k = 2..N (each vanishes at both ends);
* held at both ends:  F_k for k = 2..N+1.

With t = 2x - 1, F_k = (P_k(t) - P_{k-2}(t)) / (2 sqrt(2k - 1)) for k >= 2. Each
function is scaled to unit L2 norm; the Gram matrix is banded (bandwidth 2) and
its condition number grows only like N^2 (about 4e3 at N = 60), against
10^(1.5 N) for monomials. A held end gets exactly F = 0 there; a free end is
never forced to zero (x or x - 1 carries the end value). Values and slopes come
from the three-term recurrence and P'_{k+1} = P'_{k-1} + (2k + 1) P_k.
"""

from __future__ import annotations

import numpy as np

from .base import Basis, BasisFamily, holds_displacement, holds_rotation

__all__ = ["legendre_table", "legendre_values", "integrated_legendre", "held_ends", "Legendre"]


def legendre_table(t, n: int):
    """P_0..P_{n-1} and their t-derivatives at ``t`` (shape ``(m,)``): two ``(m, n)`` arrays."""
    t = np.asarray(t, dtype=float)
    p = np.zeros((t.size, n))
    dp = np.zeros((t.size, n))
    p[:, 0] = 1.0
    if n > 1:
        p[:, 1] = t
        dp[:, 1] = 1.0
    for k in range(1, n - 1):
        p[:, k + 1] = ((2 * k + 1) * t * p[:, k] - k * p[:, k - 1]) / (k + 1)
        dp[:, k + 1] = dp[:, k - 1] + (2 * k + 1) * p[:, k]
    return p, dp


def legendre_values(x, n: int):
    """Orthonormal shifted Legendre values and slopes at ``x`` (shape ``(m,)``): two ``(m, n)`` arrays."""
    p, dp = legendre_table(2.0 * np.asarray(x, dtype=float) - 1.0, n)
    scale = np.sqrt(2.0 * np.arange(n) + 1.0)
    return p * scale, dp * (2.0 * scale)


def _bubble_norms(k):
    # || P_k - P_{k-2} ||^2 on t in [-1, 1] is 2/(2k+1) + 2/(2k-3); on x in [0, 1] half of it
    k = np.asarray(k, dtype=float)
    return np.sqrt(1.0 / (2 * k + 1) + 1.0 / (2 * k - 3))


def integrated_legendre(x, n: int, left_held: bool, right_held: bool):
    """The held-end functions of the module docstring at ``x``: two ``(m, n)`` arrays.

    Each function has unit L2 norm on [0, 1] and vanishes exactly at the held ends.
    """
    x = np.asarray(x, dtype=float)
    first = 2 if (left_held and right_held) else 1
    top = first + n - 1  # highest k, degree of F_k is k
    p, _ = legendre_table(2.0 * x - 1.0, top + 1)
    values = np.empty((x.size, n))
    slopes = np.empty((x.size, n))
    col = 0
    if first == 1:
        # F_1 = x (held left) or x - 1 (held right); unit norm: sqrt(3) x, sqrt(3) (x - 1)
        values[:, 0] = np.sqrt(3.0) * (x if left_held else x - 1.0)
        slopes[:, 0] = np.sqrt(3.0)
        col = 1
    k = np.arange(max(first, 2), top + 1)
    if k.size:
        norm = _bubble_norms(k)
        values[:, col:] = (p[:, k] - p[:, k - 2]) / norm
        # d/dx (P_k - P_{k-2})(2x - 1) = 2 (2k - 1) P_{k-1}
        slopes[:, col:] = 2.0 * (2 * k - 1) * p[:, k - 1] / norm
    return values, slopes


def held_ends(field: str, left: str, right: str):
    """``(left_held, right_held)``: whether ``field`` must vanish at each end (theory: docs/theory/ritz_series.md)."""
    holds = holds_displacement if field == "displacement" else holds_rotation
    return holds(left), holds(right)


class Legendre(BasisFamily):
    """Legendre polynomials: orthonormal for free ends, integrated Legendre where an end is held."""

    name = "legendre"
    description = "Legendre polynomials on [0, 1] (integrated Legendre where an end is held)"
    max_terms = 120
    hierarchical = True
    any_end_conditions = True

    def functions(self, n, field, left, right, rotor=None):
        lh, rh = held_ends(field, left, right)
        if not (lh or rh):
            def evaluate(x):
                return legendre_values(x, n)

            # product of two degree n-1 polynomials: degree 2n-2, exact with n Gauss points
            return Basis(n, evaluate, n, (), f"{self.name} ({field}, N={n})")

        def evaluate(x):
            return integrated_legendre(x, n, lh, rh)

        # degree at most n + 1: products of degree 2n + 2 need n + 2 points
        return Basis(n, evaluate, n + 2, (), f"{self.name} ({field}, N={n}, held ends)")
