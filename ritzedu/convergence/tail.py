"""The error still to come: extrapolating the tail of a converging Ritz sequence.

Given the values ``v_n`` of one quantity (a critical speed, an eigenvalue) for the
series sizes ``n = n0, ..., N`` (leading blocks of one assembly), the error of the
size-N value is the sum of the increments still to come,

    |v_N - v_inf| <= sum_{m > N} d_m,     d_m = |v_m - v_{m-1}|.

:func:`tail_estimate` fits how the observed increments decay and sums that decay
beyond N (theory: docs/theory/convergence.md). Two laws, declared per basis family
(:attr:`ritzedu.bases.BasisFamily.convergence`):

``"algebraic"`` (global families: beam modes, global polynomials). A disk or
    bearing acts on the shaft at a point, so the exact mode has a kink in a
    derivative there; a smooth global series resolves it only algebraically,
    |v_N - v_inf| ~ C N^-p. A point force (jump in the shear force) gives p = 3
    for the eigenvalue, a point moment (the disk's rotary inertia and gyroscopic
    moment: a jump in the bending moment) p = 1 asymptotically. The rate p is
    fitted to the upper envelope of the increments, log d_n against log n
    (d_n ~ n^-(p+1)), and kept in [1, 1.5] (RATES): never slower than
    the point-moment rate, and not much faster, because a faster rate seen over a
    few sizes is the point forces' pre-asymptotic one, a false promise for the
    error still to come (the point moments take over). The tail is then
    Richardson's extrapolation from the sizes N - k, k = 2 .. BLOCK = 4,

        tail = max_k |v_N - v_{N-k}| / ((N / (N - k))^p - 1),

    each exact for v_n = v_inf + C n^-p; the largest is kept because a size in a
    stall (functions of the other symmetry, or of a field that does not couple to
    the mode, add nothing for one to three sizes) makes its own difference small.

``"geometric"`` (families that can follow the kinks: piecewise polynomials with
    breakpoints at the disks and bearings). |v_N - v_inf| ~ C rho^N looks, over
    the last few sizes, like an algebraic sequence of the large local exponent
    p = N ln(1/rho); the same Richardson extrapolation is used with p kept in
    [4, 10] (rho between about 0.5 and 0.1 per term at N = 14). Extrapolating
    the geometric envelope itself (Aitken, rho^N summed) was tried and is not
    honest here: a piecewise series adds its bubbles element by element, so its
    increments come in bursts a few sizes apart, and a rate read between two
    bursts can promise 10^3 times too much.

Safety factors and limits were chosen on rezoning data where the exact answer
is known (five rotors - lee2002, crosscoupled, a pinned-pinned shaft with a
disk, a clamped-free shaft with a disk, a three-bearing rotor - five families,
N = 6, 8, 10, 14; tests/test_estimate.py checks them and
benchmarks/bench_estimates.py prints the ratios): the estimate is never below
the true error there. Assumptions, and where the estimate says "unresolved"
(infinite) rather than guess:

- sizes n < FIRST_SIZE = 4 are pre-asymptotic (their increments say nothing of
  the rate) and are not used; at least MIN_INCREMENTS = 5 increments must
  remain, so a series of 8 terms or fewer is unresolved (with 4 increments the
  spread of the observed rates made every honest estimate at N = 8 loose by
  10 to 400 times);
- every size used has the mode (the caller marks a lost mode NaN; only the sizes
  above the last NaN are used).

The result is never below FLOOR = 1e-9 of |v_N| (the tolerance the critical
speeds are solved to).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import AnalysisError

__all__ = ["CONVERGENCE_LAWS", "DEFAULT_CONVERGENCE", "TailEstimate", "tail_estimate", "upper_envelope",
           "convergence_of"]

CONVERGENCE_LAWS = ("algebraic", "geometric")
#: the law assumed for a family that does not declare one: the slower, safer one
DEFAULT_CONVERGENCE = "algebraic"
FIRST_SIZE = 4
MIN_INCREMENTS = 5
BLOCK = 4
#: the exponents p the Richardson extrapolation may use, per law
RATES = {"algebraic": (1.0, 1.5), "geometric": (4.0, 10.0)}
SAFETY = {"algebraic": 1.6, "geometric": 2.75}
FLOOR = 1e-9


@dataclass(frozen=True)
class TailEstimate:
    """``error`` (same units as the values; inf when unresolved), the ``law`` used and
    the ``rate``: the exponent p used (|v_N - v_inf| ~ N^-p locally; NaN when unresolved)."""

    error: float
    law: str
    rate: float

    @property
    def resolved(self) -> bool:
        return math.isfinite(self.error)


def convergence_of(family) -> str:
    """The convergence law a basis family declares (``family.convergence``), checked."""
    law = getattr(family, "convergence", DEFAULT_CONVERGENCE) or DEFAULT_CONVERGENCE
    if law not in CONVERGENCE_LAWS:
        raise AnalysisError(f"basis family {getattr(family, 'name', family)!r}: convergence = {law!r}; "
                            f"expected one of {', '.join(CONVERGENCE_LAWS)}")
    return law


def upper_envelope(x, y):
    """``(a, b)`` of the line y = a + b x lying on or above every point (x_i, y_i) with the
    least total height sum_i (a + b x_i): a line through two points of the upper hull."""
    from scipy.optimize import linprog

    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    found = linprog([x.size, x.sum()], A_ub=-np.column_stack([np.ones_like(x), x]), b_ub=-y,
                    bounds=[(None, None), (None, None)], method="highs")
    if not found.success:  # cannot happen for finite points: any steep enough line is feasible
        raise AnalysisError(f"upper envelope of {x.size} points: {found.message}")
    return float(found.x[0]), float(found.x[1])


def _unresolved(law):
    return TailEstimate(math.inf, law, math.nan)


def tail_estimate(values, terms: int, law: str = DEFAULT_CONVERGENCE) -> TailEstimate:
    """The error of ``values[-1]``, the size-``terms`` value of a converging sequence.

    ``values`` (k,) are the values for sizes ``terms - k + 1, ..., terms`` (increasing
    size, real or complex; NaN where the mode was lost); ``law`` is ``"algebraic"`` or
    ``"geometric"`` (see the module docstring). Returns a :class:`TailEstimate`.
    """
    if law not in CONVERGENCE_LAWS:
        raise AnalysisError(f"law = {law!r}: expected one of {', '.join(CONVERGENCE_LAWS)}")
    v = np.asarray(values)
    n_top = int(terms)
    sizes = np.arange(n_top - v.size + 1, n_top + 1)
    lost = np.nonzero(~np.isfinite(v))[0]
    first = max(FIRST_SIZE, sizes[lost[-1] + 1] if lost.size else sizes[0])
    v = v[sizes >= first]
    if v.size < MIN_INCREMENTS + 1:
        return _unresolved(law)
    scale = abs(v[-1])
    ns = np.arange(n_top - v.size + 1, n_top + 1)
    d = np.maximum(np.abs(np.diff(v)), 1e-16 * max(scale, 1e-300))
    floor = FLOOR * scale
    _, slope = upper_envelope(np.log(ns[1:]), np.log(d))
    low, high = RATES[law]
    p = min(max(-slope - 1.0, low), high)
    tail = max(abs(v[-1] - v[-1 - k]) / ((n_top / (n_top - k)) ** p - 1.0)
               for k in range(2, min(BLOCK, v.size - 1) + 1))
    return TailEstimate(max(SAFETY[law] * tail, floor), law, p)
