"""Euler-Bernoulli beam modes for any mix of free, pinned, clamped and guided ends.

Displacement functions: the free-vibration modes of a uniform Euler-Bernoulli
beam on [0, 1] with the rotor's own end conditions, W'''' = beta^4 W,

* free:    W'' = W''' = 0      * pinned: W = W'' = 0
* clamped: W = W' = 0          * guided: W' = W''' = 0

rigid-body modes first (translation 1 when no end holds the displacement,
rotation about the one pinned end, or sqrt(3)(2x - 1) when both ends are free),
then the flexible modes in order of beta. Each mode is written in *bounded*
exponentials,

  W = a cos(bx) + b sin(bx) + c e^{-bx} + d e^{-b(1 - x)},

so no term exceeds a few units and nothing cancels (the textbook cosh/sinh form
loses every digit beyond beta ~ 36). beta is a root of the 4 x 4 determinant of
the end conditions in this basis (all entries bounded), bracketed on a grid and
refined by bisection; (a, b, c, d) is its null vector (SVD).

Rotation functions: the slopes W_k' of the same modes (alpha -> v' in the
Euler-Bernoulli limit), which vanish exactly where the rotation is held
(clamped, guided: W' = 0) and not where it is free. Translation has no slope
and is skipped. When both ends hold the displacement every slope has zero mean,
so the rotation series starts with one low-order polynomial that does not: 1,
x, 1 - x or x (1 - x), by which ends hold the rotation. Every function has unit
L2 norm on [0, 1].
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .base import Basis, BasisFamily, holds_displacement, holds_rotation

__all__ = ["END_DERIVATIVES", "bisect_roots", "eb_roots", "eb_modes", "rigid_modes", "EBModes"]

#: the two derivative orders that vanish at an end of each kind
END_DERIVATIVES = {"free": (2, 3), "pinned": (0, 2), "clamped": (0, 1), "guided": (1, 3)}

# d-th derivative / beta^d of cos, sin at x = 0 and e^{-bx} at 0: cyclic patterns
_COS0 = (1.0, 0.0, -1.0, 0.0)
_SIN0 = (0.0, 1.0, 0.0, -1.0)


def _trig_derivative(d, bx):
    """(cos^(d), sin^(d)) / beta^d at argument ``bx``."""
    c, s = np.cos(bx), np.sin(bx)
    return [(c, s), (-s, c), (-c, -s), (s, -c)][d % 4]


def _end_matrix(beta, left, right):
    """End-condition matrices, shape ``beta.shape + (4, 4)``; columns cos, sin, e^{-bx}, e^{-b(1-x)}."""
    beta = np.asarray(beta, dtype=float)
    eb = np.exp(-beta)
    rows = []
    for d in END_DERIVATIVES[left]:
        rows.append([np.full_like(beta, _COS0[d]), np.full_like(beta, _SIN0[d]),
                     np.full_like(beta, (-1.0) ** d), eb])
    for d in END_DERIVATIVES[right]:
        c, s = _trig_derivative(d, beta)
        rows.append([c, s, (-1.0) ** d * eb, np.ones_like(beta)])
    return np.moveaxis(np.array(rows), (0, 1), (-2, -1))


def _determinant(beta, left, right):
    return np.linalg.det(_end_matrix(beta, left, right))


def bisect_roots(f, a, b, fa, steps=60):
    """Refine brackets [a, b] (arrays) of sign changes of the vectorised ``f`` by bisection."""
    for _ in range(steps):
        m = 0.5 * (a + b)
        fm = f(m)
        same = np.sign(fm) == np.sign(fa)
        a, fa, b = np.where(same, m, a), np.where(same, fm, fa), np.where(same, b, m)
    return 0.5 * (a + b)


@lru_cache(maxsize=128)
def eb_roots(n: int, left: str, right: str) -> np.ndarray:
    """The first ``n`` positive roots beta_k of the frequency equation, shape ``(n,)``.

    The smallest possible root is pi/2 (guided-pinned); roots are about pi
    apart, so a grid of step 0.05 from 0.5 brackets each one, and 60 bisection
    steps refine all of them at once to machine precision.
    """
    found = np.empty(0)
    start = 0.5
    while found.size < n:
        stop = start + (n - found.size + 2) * np.pi
        grid = np.arange(start, stop, 0.05)
        f = _determinant(grid, left, right)
        i = np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)[0]
        roots = bisect_roots(lambda b: _determinant(b, left, right), grid[i], grid[i + 1], f[i])
        found = np.concatenate([found, roots])
        start = grid[-1]
    out = found[:n].copy()
    out.flags.writeable = False
    return out


def _coefficients(betas, left, right):
    """Null vectors (a, b, c, d) of the end matrices, shape ``(k, 4)``, deterministic sign."""
    A = _end_matrix(betas, left, right)
    A = A / np.linalg.norm(A, axis=-1, keepdims=True)
    coef = np.linalg.svd(A)[2][:, -1, :]
    sign = np.where(np.abs(coef[:, 0]) >= np.abs(coef[:, 1]), np.sign(coef[:, 0]), np.sign(coef[:, 1]))
    return coef * sign[:, None]


def _mode_derivatives(x, betas, coef, orders):
    """Derivatives of the given orders of the flexible modes at ``x``: list of ``(m, k)`` arrays."""
    x = np.asarray(x, dtype=float)[:, None]
    b = betas[None, :]
    a1, b1, c1, d1 = (coef[None, :, j] for j in range(4))
    bx = b * x
    decay, grow = np.exp(-bx), np.exp(-b * (1.0 - x))
    out = []
    for d in orders:
        c, s = _trig_derivative(d, bx)
        out.append(b ** d * (a1 * c + b1 * s + c1 * (-1.0) ** d * decay + d1 * grow))
    return out


def rigid_modes(left: str, right: str):
    """Rigid-body modes as ``(value, slope)`` pairs of linear functions a + b x (unit L2 norm)."""
    held_v = [holds_displacement(e) for e in (left, right)]
    held_a = [holds_rotation(e) for e in (left, right)]
    modes = []
    if not any(held_v):
        modes.append((1.0, 0.0))  # translation
    if not any(held_a) and not all(held_v):
        if held_v[0]:
            modes.append((0.0, np.sqrt(3.0)))  # rotation about x = 0
        elif held_v[1]:
            modes.append((-np.sqrt(3.0), np.sqrt(3.0)))  # about x = 1
        else:
            modes.append((-np.sqrt(3.0), 2.0 * np.sqrt(3.0)))  # about the midpoint
    return modes


class _Modes:
    """The first ``n`` modes for (left, right): rigid ones, then flexible ones with their norms."""

    def __init__(self, n, left, right):
        self.rigid = rigid_modes(left, right)[:n]
        k = n - len(self.rigid)
        self.betas = eb_roots(k, left, right) if k > 0 else np.empty(0)
        self.coef = _coefficients(self.betas, left, right) if k > 0 else np.empty((0, 4))
        self.quadrature_points = int(np.ceil(0.6 * (self.betas[-1] if k else 0.0))) + 24
        from ..quadrature import gauss_legendre

        xq, wq = gauss_legendre(self.quadrature_points)
        w0, w1 = _mode_derivatives(xq, self.betas, self.coef, (0, 1))
        self.norm0 = np.sqrt(wq @ w0 ** 2)
        self.norm1 = np.sqrt(wq @ w1 ** 2)

    def evaluate(self, x, slope_functions=False):
        """Values and slopes of the modes (or of their normalised slopes): two ``(m, k)`` arrays."""
        x = np.asarray(x, dtype=float)
        if slope_functions:  # a rigid mode's slope is constant: 1 after scaling (0 for translation)
            rigid = [(np.full_like(x, float(b != 0.0)), np.zeros_like(x)) for _, b in self.rigid]
            w1, w2 = _mode_derivatives(x, self.betas, self.coef, (1, 2))
            flex = (w1 / self.norm1, w2 / self.norm1)
        else:
            rigid = [(a + b * x, np.full_like(x, b)) for a, b in self.rigid]
            w0, w1 = _mode_derivatives(x, self.betas, self.coef, (0, 1))
            flex = (w0 / self.norm0, w1 / self.norm0)
        values = np.column_stack([r[0] for r in rigid] + [flex[0]])
        slopes = np.column_stack([r[1] for r in rigid] + [flex[1]])
        return values, slopes


@lru_cache(maxsize=128)
def _modes(n, left, right):
    return _Modes(n, left, right)


def _mean_polynomial(left_held: bool, right_held: bool):
    """Lowest-order polynomial with the rotation's zeros and nonzero mean: (value, slope) at x."""
    if left_held and right_held:
        return lambda x: (np.sqrt(30.0) * x * (1.0 - x), np.sqrt(30.0) * (1.0 - 2.0 * x))
    if left_held:
        return lambda x: (np.sqrt(3.0) * x, np.full_like(x, np.sqrt(3.0)))
    if right_held:
        return lambda x: (np.sqrt(3.0) * (1.0 - x), np.full_like(x, -np.sqrt(3.0)))
    return lambda x: (np.ones_like(x), np.zeros_like(x))


def eb_modes(x, n: int, left: str, right: str, field: str = "displacement"):
    """The family's ``n`` functions at ``x`` (shape ``(m,)``): ``(values, slopes)``, each ``(m, n)``."""
    return EBModes().build(n, field, left, right)(x)


class EBModes(BasisFamily):
    """Euler-Bernoulli beam modes with the rotor's end conditions (slopes for the rotations)."""

    name = "eb-modes"
    description = "Euler-Bernoulli beam modes for the rotor's end conditions (slopes for rotations)"
    max_terms = 120
    hierarchical = True
    any_end_conditions = True

    def functions(self, n, field, left, right, rotor=None):
        label = f"{self.name} ({field}, {left}-{right}, N={n})"
        if field == "displacement":
            modes = _modes(n, left, right)

            def evaluate(x):
                return modes.evaluate(x)

            return Basis(n, evaluate, modes.quadrature_points, (), label, {"roots": modes.betas})
        extra = holds_displacement(left) and holds_displacement(right)
        translation = not (holds_displacement(left) or holds_displacement(right))
        modes = _modes(n - extra + translation, left, right)
        first = _mean_polynomial(holds_rotation(left), holds_rotation(right)) if extra else None

        def evaluate(x):
            values, slopes = modes.evaluate(x, slope_functions=True)
            if translation:  # the translation mode has no slope
                values, slopes = values[:, 1:], slopes[:, 1:]
            if first is not None:
                v0, s0 = first(np.asarray(x, dtype=float))
                values, slopes = np.column_stack([v0, values]), np.column_stack([s0, slopes])
            return values, slopes

        return Basis(n, evaluate, modes.quadrature_points, (), label, {"roots": modes.betas})
