"""The error still to come: extrapolating the tail of a converging Ritz sequence.

Given the values ``v_n`` of one quantity (a critical speed, an eigenvalue) for the
series sizes ``n = n0, ..., N`` (leading blocks of one assembly), the error of the
size-N value is the sum of the increments still to come,

    |v_N - v_inf| <= sum_{m > N} d_m,     d_m = |v_m - v_{m-1}|.

:func:`tail_estimate` fits how the increments decay and sums that decay beyond N
(theory: docs/theory/convergence.md, which also says what it was checked on). The
first version read the rate from the last four sizes, assuming every size adds
comparable information; on rotors with several disks and bearings that fails
(many stations share the series: only every few sizes adds a function that sees
the station that matters, so a mode stalls, then jumps), and it promised up to 13
times too much. Two laws, declared per basis family
(:attr:`ritzedu.bases.BasisFamily.convergence`):

``"algebraic"`` (global families: beam modes, global polynomials). A disk or
    bearing acts on the shaft at a point, so the exact mode has a kink in a
    derivative there; a smooth global series resolves it only algebraically,
    |v_N - v_inf| ~ C N^-p (a point force p = 3, a point moment p = 1
    asymptotically). The rate p is fitted to the upper envelope of the increments
    (d_n ~ n^-(p+1)) and kept in [1, 1.5] (RATES); the tail is Richardson's
    extrapolation from the sizes N - k, k = 2 .. BLOCK = 4,

        tail = max_k |v_N - v_{N-k}| / ((N / (N - k))^p - 1),

    each exact for v_n = v_inf + C n^-p. The same is then taken over the long
    baseline (every N - k >= max(LONG_FROM, N / 2)) at the slowest rate the late
    sizes show (:func:`late_rate`, at most 1): a stall longer than BLOCK sizes
    hides in the short baseline, and a slow pre-asymptotic regime shows only in
    the long one; a late rate below SLOWEST = 0.25 is unresolved. (The caller,
    :mod:`ritzedu.convergence.estimate`, adds the coordinates' floor.)

``"geometric"`` (piecewise families: breakpoints at the stations, one bubble per
    element and degree). Read by rounds of ``period`` = E functions (one more
    degree on every element per round, so every round has the same phase): with
    D_j = |v_{N-(j-1)E} - v_{N-jE}|, tail = D_1 rho / (1 - rho), rho = the largest
    of D_1 / D_2, D_2 / D_3 and RHO_MIN = 0.3 (a faster ratio read between two
    bursts is not trusted); fewer than MIN_ROUNDS = 3 rounds, or rho >= RHO_MAX =
    0.7 (no geometric decay yet), is unresolved.

Both are multiplied by SAFETY and then by the backtest factor
(:func:`backtest_factor`): the rule applied at each of the last BACKTEST sizes
(rounds) M should have covered |v_M - v_N|; the largest shortfall seen scales the
estimate, and above MAX_BACKTEST it is unresolved. Further limits:

- sizes n < FIRST_SIZE = 4 (and below ``first``, a piecewise series' vertex
  functions) are pre-asymptotic and not used; at least MIN_INCREMENTS = 5
  increments must remain, so a series of 8 terms or fewer is unresolved;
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
#: the long baseline reaches back to size max(LONG_FROM, N / 2)
LONG_FROM = 8
#: slowest late rate accepted: below it the increments do not yet show convergence (unresolved)
SLOWEST = 0.25
MAX_RATE = 20.0
#: the exponents p the Richardson extrapolation may use, per law
RATES = {"algebraic": (1.0, 1.5), "geometric": (4.0, 10.0)}
SAFETY = {"algebraic": 1.6, "geometric": 2.0}
FLOOR = 1e-9
#: geometric law: round increments needed, ratios of successive rounds read, and the limits of rho
MIN_ROUNDS = 3
RATIO_ROUNDS = 2
RHO_MIN = 0.3
RHO_MAX = 0.7
#: the self-check on the sequence's own past: rounds looked back, largest factor accepted
BACKTEST = 4
MAX_BACKTEST = 100.0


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


def _usable(values, terms, first):
    """``(v, sizes)``: the entries for sizes >= ``first`` above the last lost (NaN) one."""
    v = np.asarray(values)
    sizes = np.arange(int(terms) - v.size + 1, int(terms) + 1)
    lost = np.nonzero(~np.isfinite(v))[0]
    first = max(first, sizes[lost[-1] + 1] if lost.size else sizes[0])
    keep = sizes >= first
    return v[keep], sizes[keep]


def three_point_rate(low, mid, top, far, near):
    """The p of v_n = v_inf + C n^-p through sizes low < mid < top, from far = |v_mid - v_low| and
    near = |v_top - v_mid|: the root of (low^-p - mid^-p) / (mid^-p - top^-p) = far / near (that
    ratio grows with p from ln(mid / low) / ln(top / mid) at p = 0); 0 below, MAX_RATE above."""
    from scipy.optimize import brentq

    if near == 0:
        return MAX_RATE
    target = far / near

    def gap(p):
        return (low ** -p - mid ** -p) / (mid ** -p - top ** -p) - target

    if target <= math.log(mid / low) / math.log(top / mid):
        return 0.0
    if gap(MAX_RATE) <= 0:
        return MAX_RATE
    return float(brentq(gap, 1e-9, MAX_RATE, xtol=1e-6))


def late_rate(v, ns):
    """The slowest algebraic rate the late sizes show: min over l of :func:`three_point_rate`
    through l, m = round(sqrt(N l)), N, for l from LONG_FROM to N / 2 (each exact, p, for
    v_n = v_inf + C n^-p; a stall between bursts makes some ladder slow, never all fast).
    MAX_RATE when no ladder fits."""
    n_top = int(ns[-1])
    at = {int(n): x for n, x in zip(ns, v)}
    rates = []
    for low in range(max(LONG_FROM, int(ns[0])), n_top // 2 + 1):
        mid = int(round(math.sqrt(n_top * low)))
        far, near = abs(at[mid] - at[low]), abs(at[n_top] - at[mid])
        if low < mid < n_top and far > FLOOR * abs(at[n_top]):  # else: converged, no rate to read
            rates.append(three_point_rate(low, mid, n_top, far, near))
    return min(rates, default=MAX_RATE)


def _algebraic(v, ns):
    """Richardson's extrapolation with the fitted algebraic rate (module docstring): (tail, p)."""
    n_top = int(ns[-1])
    scale = abs(v[-1])
    d = np.maximum(np.abs(np.diff(v)), 1e-16 * max(scale, 1e-300))
    _, slope = upper_envelope(np.log(ns[1:]), np.log(d))
    low, high = RATES["algebraic"]
    p = min(max(-slope - 1.0, low), high)
    tail = max(abs(v[-1] - v[-1 - k]) / ((n_top / (n_top - k)) ** p - 1.0)
               for k in range(2, min(BLOCK, v.size - 1) + 1))
    # the long baseline (sizes from max(LONG_FROM, N / 2)), at the slowest rate: a stall longer than
    # BLOCK sizes (many stations share the series, and only every few sizes adds a function that sees
    # them) hides in the short one, and a slow regime (a natural condition the functions cannot meet)
    # shows only there; its own envelope rate, if below the slowest asymptotic one, is used instead
    start = max(LONG_FROM, (n_top + 1) // 2)
    if ns[0] <= start:
        p_long = min(late_rate(v, ns), low)
        if p_long < SLOWEST:
            return math.inf, math.nan
        tail = max([tail] + [abs(v[-1] - v[-1 - k]) / ((n_top / (n_top - k)) ** p_long - 1.0)
                             for k in range(2, n_top - start + 1)])
    return SAFETY["algebraic"] * tail, p


def _geometric(v, ns, period, min_rounds=MIN_ROUNDS):
    """The geometric law by rounds of ``period`` functions (module docstring): (tail, rho)."""
    rounds = v[::-1][::period]  # v_N, v_{N-P}, v_{N-2P}, ...
    d = np.abs(np.diff(rounds))  # d[0] = |v_N - v_{N-P}|, ...
    if d.size < min_rounds:
        return math.inf, math.nan
    d = np.where(d <= FLOOR * abs(v[-1]), 0.0, d)  # below the solve tolerance: no change seen
    if not np.any(d[:RATIO_ROUNDS + 1]):
        return 0.0, RHO_MIN  # converged to the tolerance the values are solved to
    ratios = [d[j] / d[j + 1] if d[j + 1] > 0 else (0.0 if d[j] == 0 else math.inf)
              for j in range(min(RATIO_ROUNDS, d.size - 1))]
    rho = max(max(ratios), RHO_MIN)
    if rho >= RHO_MAX:
        return math.inf, math.nan
    return SAFETY["geometric"] * d[0] * rho / (1.0 - rho), rho


def _rule(v, ns, law, period, min_rounds=MIN_ROUNDS):
    """The estimate of the last entry from the entries ``v`` of sizes ``ns`` alone: (tail, rate)."""
    if v.size < MIN_INCREMENTS + 1:
        return math.inf, math.nan
    if law == "geometric":
        return _geometric(v, ns, period, min_rounds)
    return _algebraic(v, ns)


def backtest_factor(v, ns, law, period=1):
    """How far the rule fell short on this sequence's own past: max(1, |v_M - v_N| / e_M) over the
    sizes M = N - BACKTEST * period .. N - 1 whose estimate e_M (from the sizes up to M) is a number.
    |v_M - v_N| is what the rule at M should have covered (the error of v_M, to within that of v_N)."""
    factor = 1.0
    for m in range(int(ns[-1]) - BACKTEST * period, int(ns[-1])):
        keep = ns <= m
        if not np.any(keep):
            continue
        e_m, _ = _rule(v[keep], ns[keep], law, period, min_rounds=2)
        if math.isfinite(e_m):
            factor = max(factor, abs(v[keep][-1] - v[-1]) / max(e_m, FLOOR * abs(v[-1]), 1e-300))
    return factor


def tail_estimate(values, terms: int, law: str = DEFAULT_CONVERGENCE, period: int = 1,
                  first: int = FIRST_SIZE) -> TailEstimate:
    """The error of ``values[-1]``, the size-``terms`` value of a converging sequence.

    ``values`` (k,) are the values for sizes ``terms - k + 1, ..., terms`` (increasing
    size, real or complex; NaN where the mode was lost); ``law`` is ``"algebraic"`` or
    ``"geometric"`` (see the module docstring); ``period`` the functions per round of a
    geometric series (its elements: one bubble each per degree) and ``first`` the first
    size used (at least FIRST_SIZE; for a piecewise series, its vertex functions).
    Returns a :class:`TailEstimate` (rate: p of the algebraic law, rho per round of the
    geometric one).
    """
    if law not in CONVERGENCE_LAWS:
        raise AnalysisError(f"law = {law!r}: expected one of {', '.join(CONVERGENCE_LAWS)}")
    period = max(1, int(period))
    v, ns = _usable(values, terms, max(FIRST_SIZE, int(first)))
    if v.size < MIN_INCREMENTS + 1:
        return _unresolved(law)
    tail, rate = _rule(v, ns, law, period)
    if not math.isfinite(tail):
        return _unresolved(law)
    factor = backtest_factor(v, ns, law, period)
    if factor > MAX_BACKTEST:
        return _unresolved(law)
    return TailEstimate(max(factor * tail, FLOOR * abs(v[-1])), law, rate)
