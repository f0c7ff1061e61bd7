"""Chebyshev polynomials on [0, 1] as a ritzedu basis family (an example plugin).

With t = 2x - 1 and T_k the Chebyshev polynomials of the first kind:

* nothing held:     f_j = T_{j-1}(t), j = 1..N;
* held at x = 0:    f_j = T_j(t) + T_{j-1}(t)   (T_k(-1) = (-1)^k, so f_j(0) = 0);
* held at x = 1:    f_j = T_j(t) - T_{j-1}(t)   (T_k(1) = 1);
* held at both:     f_j = T_{j+1}(t) - T_{j-1}(t).

Each function is scaled to unit L2 norm on [0, 1]. Values and slopes come from
``numpy.polynomial.chebyshev`` (a Vandermonde matrix times a coefficient
matrix, d/dx = 2 d/dt), one vectorised call for all points.
"""

from __future__ import annotations

import numpy as np
from numpy.polynomial import chebyshev as C

from ritzedu.bases import Basis, BasisFamily, holds_displacement, holds_rotation

__all__ = ["Chebyshev", "chebyshev_coefficients"]
__version__ = "0.1.0"


def chebyshev_coefficients(n: int, left_held: bool, right_held: bool) -> np.ndarray:
    """Chebyshev coefficients of the n functions (columns), shape ``(n + 2, n)``, before scaling."""
    coef = np.zeros((n + 2, n))
    for j in range(n):
        if left_held and right_held:
            coef[j + 2, j], coef[j, j] = 1.0, -1.0
        elif left_held:
            coef[j + 1, j], coef[j, j] = 1.0, 1.0
        elif right_held:
            coef[j + 1, j], coef[j, j] = 1.0, -1.0
        else:
            coef[j, j] = 1.0
    return coef


class Chebyshev(BasisFamily):
    """Chebyshev polynomials, combined to vanish at held ends (any end conditions)."""

    name = "chebyshev"
    description = "Chebyshev polynomials T_k(2x - 1), combined to vanish at held ends (plugin example)"
    max_terms = 60
    hierarchical = True
    any_end_conditions = True

    def functions(self, n, field, left, right, rotor=None):
        holds = holds_displacement if field == "displacement" else holds_rotation
        coef = chebyshev_coefficients(n, holds(left), holds(right))
        deg = coef.shape[0] - 1
        dcoef = np.vstack([C.chebder(coef, axis=0), np.zeros((1, n))])
        # unit L2 norm on [0, 1] by Gauss-Legendre (degree 2 deg is exact with deg + 1 points)
        t, w = np.polynomial.legendre.leggauss(deg + 1)
        norms = np.sqrt(0.5 * w @ (C.chebvander(t, deg) @ coef) ** 2)
        coef, dcoef = coef / norms, dcoef / norms

        def evaluate(x):
            V = C.chebvander(2.0 * np.asarray(x, dtype=float) - 1.0, deg)
            return V @ coef, 2.0 * (V @ dcoef)

        return Basis(n, evaluate, deg + 1, (), f"{self.name} ({field}, N={n})")
