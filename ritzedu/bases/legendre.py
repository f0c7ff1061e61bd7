"""Orthonormal shifted Legendre polynomials on [0, 1].

f_j(x) = sqrt(2j - 1) P_{j-1}(2x - 1), j = 1..N, so that Int_0^1 f_j f_k dx = delta_jk.
Evaluated by the three-term recurrence (stable to high degree) together with
the derivative recurrence P'_{k+1} = P'_{k-1} + (2k + 1) P_k. The same functions
serve displacement and rotation; free ends only.
"""

from __future__ import annotations

import numpy as np

from .base import Basis, BasisFamily

__all__ = ["legendre_values", "Legendre"]


def legendre_values(x, n: int):
    """Orthonormal shifted Legendre values and slopes at ``x`` (shape ``(m,)``): two ``(m, n)`` arrays."""
    t = 2.0 * np.asarray(x, dtype=float) - 1.0
    p = np.zeros((t.size, n))
    dp = np.zeros((t.size, n))
    p[:, 0] = 1.0
    if n > 1:
        p[:, 1] = t
        dp[:, 1] = 1.0
    for k in range(1, n - 1):
        p[:, k + 1] = ((2 * k + 1) * t * p[:, k] - k * p[:, k - 1]) / (k + 1)
        dp[:, k + 1] = dp[:, k - 1] + (2 * k + 1) * p[:, k]
    scale = np.sqrt(2.0 * np.arange(n) + 1.0)
    return p * scale, dp * (2.0 * scale)


class Legendre(BasisFamily):
    """Orthonormal shifted Legendre polynomials (free ends)."""

    name = "legendre"
    description = "orthonormal shifted Legendre polynomials on [0, 1]"
    max_terms = 120
    hierarchical = True

    def functions(self, n, field, left, right, rotor=None):
        def evaluate(x):
            return legendre_values(x, n)

        # product of two degree n-1 polynomials: degree 2n-2, exact with n Gauss points
        return Basis(n, evaluate, n, (), f"{self.name} ({field}, N={n})")
