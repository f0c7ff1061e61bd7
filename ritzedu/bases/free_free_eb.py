"""Free-free Euler-Bernoulli beam modes: the seed paper's basis (its Section 6).

Functions on x in [0, 1], all orthonormal in the plain L2 inner product
(Int_0^1 f_j f_k dx = delta_jk), N counting the two rigid-body modes:

* j = 1: translation, f = 1;
* j = 2: rotation about the midpoint, f = sqrt(3) (2x - 1);
* j >= 3: flexible mode k = j - 2 with root beta_k of cos(beta) cosh(beta) = 1,
  f = cosh(bx) + cos(bx) - s (sinh(bx) + sin(bx)),
  s = (cosh b - cos b) / (sinh b - sin b), which has f(0) = 2.

The textbook form above loses every digit beyond b ~ 36 (N ~ 12) because cosh
and s sinh cancel. It is evaluated here in the equivalent form

  f = cos(bx) - s sin(bx) + c1 exp(-b (1 - x)) + (1 + s)/2 exp(-b x),
  c1 = (cos b - sin b - e^{-b}) / (1 - e^{-2b} - 2 e^{-b} sin b),  s = 1 - 2 c1 e^{-b},

in which every term is bounded by 2, so the family is stable to any N.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from .base import Basis, BasisFamily

__all__ = ["free_free_roots", "free_free_modes", "FreeFreeEB"]


def _frequency_equation(beta):
    # cos(b) cosh(b) - 1 = 0 written as cos(b) - sech(b) = 0, bounded for large b
    return np.cos(beta) - 1.0 / np.cosh(beta)


def free_free_roots(n: int) -> np.ndarray:
    """The first ``n`` positive roots beta_k of cos(beta) cosh(beta) = 1, shape ``(n,)``.

    Root k lies in (k pi, (k + 1) pi) and tends to (k + 1/2) pi; it is found by
    Brent's method to machine precision.
    """
    roots = np.empty(n)
    for k in range(1, n + 1):
        lo, hi = k * np.pi, (k + 1) * np.pi
        roots[k - 1] = brentq(_frequency_equation, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps)
    return roots


def free_free_modes(x, betas):
    """Flexible free-free modes and slopes at ``x`` (shape ``(m,)``) for roots ``betas`` (``(k,)``).

    Returns ``(values, slopes)``, each of shape ``(m, k)``, in the cancellation-free
    form of the module docstring; each mode has unit L2 norm on [0, 1].
    """
    x = np.asarray(x, dtype=float)[:, None]
    b = np.asarray(betas, dtype=float)[None, :]
    eb = np.exp(-b)
    sb, cb = np.sin(b), np.cos(b)
    c1 = (cb - sb - eb) / (1.0 - eb * eb - 2.0 * eb * sb)
    s = 1.0 - 2.0 * c1 * eb
    c2 = 0.5 * (1.0 + s)
    bx = b * x
    grow = np.exp(-b * (1.0 - x))
    decay = np.exp(-bx)
    cos, sin = np.cos(bx), np.sin(bx)
    values = cos - s * sin + c1 * grow + c2 * decay
    slopes = b * (-sin - s * cos + c1 * grow - c2 * decay)
    return values, slopes


def free_free_basis(x, n: int, betas):
    """All ``n`` functions (rigid-body modes first) and slopes at ``x``: two ``(m, n)`` arrays."""
    x = np.asarray(x, dtype=float)
    values = np.empty((x.size, n))
    slopes = np.empty((x.size, n))
    values[:, 0], slopes[:, 0] = 1.0, 0.0
    if n >= 2:
        values[:, 1], slopes[:, 1] = np.sqrt(3.0) * (2.0 * x - 1.0), 2.0 * np.sqrt(3.0)
    if n >= 3:
        values[:, 2:], slopes[:, 2:] = free_free_modes(x, betas[: n - 2])
    return values, slopes


class FreeFreeEB(BasisFamily):
    """Free-free Euler-Bernoulli modes (the paper's choice), rigid-body modes included.

    The same functions serve displacement and rotation. Free ends only: a rotor
    with geometric end conditions needs a family that satisfies them.
    """

    name = "free-free-eb"
    description = "free-free Euler-Bernoulli beam modes, 2 rigid-body modes first (the paper's basis)"
    max_terms = 200
    hierarchical = True

    def functions(self, n, field, left, right, rotor=None):
        betas = free_free_roots(max(n - 2, 0))

        def evaluate(x):
            return free_free_basis(x, n, betas)

        beta_max = betas[-1] if betas.size else 0.0
        # products oscillate at up to 2 beta_max on [0, 1], i.e. beta_max on Gauss's [-1, 1]
        points = int(np.ceil(0.6 * beta_max)) + 24
        return Basis(n, evaluate, points, (), f"{self.name} ({field}, N={n})", {"roots": betas})
