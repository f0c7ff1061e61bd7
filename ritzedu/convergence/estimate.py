"""A-posteriori error estimates of critical speeds and eigenvalues from one assembly.

The paper's Section 6 claim: a Ritz series shows its own convergence. For a
hierarchical family the size-n models, n < N, are leading blocks of the size-N
matrices (:mod:`ritzedu.analysis.leading`), so one assembly gives the whole
sequence Omega_n, n = N - w, ..., N, of a critical speed (each continued from
the size-N mode by its eigenvector). The estimate of the error of Omega_N is

    error = SAFETY * max_{N-w < n <= N} d_n n^2 / N,   d_n = |Omega_n - Omega_{n-1}|,

w = 4 increments, SAFETY = 1.5, and a floor of 1e-9 |Omega_N| (the solver
tolerance). Why: the true error is the sum of the increments still to come,
sum_{m>N} d_m. On a shaft with point forces (bearings, disks) the mode shapes
have slope kinks that global smooth series resolve only algebraically; the
slowest decay seen there is d_m ~ m^-2 (error ~ 1/N). An increment d_n
observed at size n, continued at that rate, adds up to sum_{m>N} d_n n^2/m^2
~ d_n n^2 / N beyond N; the estimate takes the largest such tail over the
window. The window of four sizes spans the periodic stalls of a family (added
functions that do not couple to the mode, e.g. of the other symmetry, or a
piecewise family adding a bubble on another element), and SAFETY covers the
scatter seen beyond that. The rule was calibrated on rezoning data (three
rotors, five families, N = 6..14; tests/test_estimate.py checks it): the
estimate exceeds the true error by a factor of about 2.5 to 250 for the global
families (typically 5 to 40 at N >= 10). It is very conservative for
exponentially converging series (the piecewise family, factors 1e3 to 1e6):
it never assumes a faster rate than 1/N, because the global families show
stalls that would make an observed fast rate a false promise.

The generalized coordinates are the second, independent indicator (the
paper's Fig. 5): ``tail`` is the largest of the last two relative coordinate
magnitudes of the mode (worst field, :mod:`ritzedu.convergence.coordinates`).
The estimate is infinite (reported as unresolved, never a number that could
mislead) when the last coordinates are not below TAIL_UNRESOLVED = 0.1 of the
largest (the series does not resolve the mode), or when a smaller series of
the window has lost the mode (no continuation), as happens at N = 6 or 8.

Eigenvalues at one speed (:func:`eigenvalues_with_errors`) use the same rule
on |lambda_n - lambda_{n-1}|. Non-hierarchical families have no leading
blocks; asking for an estimate raises :class:`~ritzedu.errors.AnalysisError`
naming the family (assemble each size separately and compare instead).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import AnalysisError
from ..tables import html_table, text_table
from ..analysis.critical import CriticalSpeeds

__all__ = ["SAFETY", "TAIL_UNRESOLVED", "window", "increment_bound", "format_with_error",
           "CriticalSpeedEstimate", "CriticalSpeedEstimates", "estimate_critical_speeds",
           "critical_speeds_with_errors", "eigenvalues_with_errors"]

SAFETY = 1.5
WINDOW = 4
FLOOR = 1e-9
TAIL_UNRESOLVED = 0.1


def window(terms: int) -> int:
    """Number of increments used at size N: WINDOW (4), at most N - 1."""
    return max(1, min(WINDOW, int(terms) - 1))


def increment_bound(values, terms: int) -> float:
    """The estimate from a sequence: ``values[-1]`` is the size-``terms`` result,
    the entries before it the sizes terms - 1, terms - 2, ... (increasing n; complex or real).

    Returns SAFETY * max d_n n^2 / N over the last ``window(N)`` increments, at least
    FLOOR * |value|; inf when an entry of the window is missing (NaN: the mode was lost)
    or there is no increment at all.
    """
    v = np.asarray(values)
    n_top = int(terms)
    w = window(n_top)
    last = v[-(w + 1):]
    if last.size < 2 or not np.all(np.isfinite(last)):
        return math.inf
    ns = np.arange(n_top - last.size + 2, n_top + 1)  # the n of each increment v_n - v_{n-1}
    tail = float(np.max(np.abs(np.diff(last)) * ns ** 2)) / n_top
    return max(SAFETY * tail, FLOOR * abs(v[-1]))


def format_with_error(value: float, error: float) -> str:
    """``"30.71 +/- 0.05"``: the error rounded up to one significant digit, the value to match."""
    if not math.isfinite(error):
        return f"{value:.6g} +/- ? (unresolved)"
    if error <= 0:
        return f"{value:.10g} +/- 0"
    exponent = math.floor(math.log10(error))
    digit = math.ceil(error / 10 ** exponent - 1e-9)
    if digit == 10:
        digit, exponent = 1, exponent + 1
    decimals = max(0, -exponent)
    return f"{value:.{decimals}f} +/- {digit * 10.0 ** exponent:.{decimals}f}"


@dataclass(frozen=True)
class CriticalSpeedEstimate:
    """A critical speed (dimensionless) with an error estimate of the same units.

    ``critical`` is the :class:`~ritzedu.analysis.critical.CriticalSpeed`;
    ``history`` the (terms, speed) pairs of the smaller series used; ``tail``
    the largest relative magnitude of the mode's last generalized coordinates.
    """

    speed: float
    error: float
    critical: object
    history: tuple
    tail: float

    @property
    def relative_error(self) -> float:
        return self.error / abs(self.speed) if self.speed else math.inf

    @property
    def resolved(self) -> bool:
        return math.isfinite(self.error)

    def __str__(self):
        return format_with_error(self.speed, self.error)

    def __format__(self, spec):
        return format(str(self), spec)


class CriticalSpeedEstimates(CriticalSpeeds):
    """Tuple of :class:`CriticalSpeedEstimate` in ascending speed, with tables and JSON
    (``speeds``, ``speeds_in`` and ``scales`` as for :class:`CriticalSpeeds`)."""

    @property
    def errors(self):
        return np.array([e.error for e in self])

    _HEAD = ["#", "critical speed +/- error", "rel. error", "log dec.", "whirl", "last coords"]

    def _head(self):
        return self._HEAD

    def _rows(self):
        return [[i + 1, str(e), e.relative_error, e.critical.log_decrement, e.critical.whirl, f"{e.tail:.1e}"]
                for i, e in enumerate(self)]

    def table(self) -> str:
        return text_table(self._HEAD, self._rows(), digits=2)

    def __str__(self):
        return (f"Critical speeds of {self.system.rotor.name!r} with error estimates ({self.system.label})\n"
                + self.table())

    def __repr__(self):
        return f"<CriticalSpeedEstimates {[str(e) for e in self]}>"

    def _repr_html_(self):
        return html_table(self._HEAD, self._rows(), caption=f"Critical speeds +/- error ({self.system.label})",
                          digits=2)

    def to_dict(self):
        return [{"speed": e.speed, "error": e.error if e.resolved else None,
                 "relative_error": e.relative_error if e.resolved else None,
                 "log_decrement": e.critical.log_decrement, "whirl": e.critical.whirl, "tail": e.tail,
                 "history": [{"terms": int(n), "speed": float(s)} for n, s in e.history]}
                for e in self]


def _tails(system, critical):
    from .coordinates import FIELDS, mode_coordinates
    from ..analysis.leading import mode_at

    out = []
    for c in critical:
        _, vec, _ = mode_at(system, c.speed, eigenvalue=c.eigenvalue)
        mags = mode_coordinates(system, vec[: system.n], "field")
        out.append(max(float(np.max(mags[f][-2:])) for f in FIELDS if np.all(np.isfinite(mags[f]))))
    return out


def estimate_critical_speeds(system, critical) -> CriticalSpeedEstimates:
    """Error estimates for the critical speeds ``critical`` of ``system`` (one assembly)."""
    from ..analysis.leading import check_hierarchical, follow_critical_speeds

    check_hierarchical(system)
    n = system.sizes["v"]
    w = window(n)
    smaller = range(max(1, n - w), n)
    ns, speeds, _ = follow_critical_speeds(system, critical, smaller)
    ns, speeds = ns[::-1], speeds[::-1]  # increasing n
    out = []
    for j, (c, tail) in enumerate(zip(critical, _tails(system, critical))):
        seq = np.append(speeds[:, j], c.speed)
        error = increment_bound(seq, n) if tail <= TAIL_UNRESOLVED else math.inf
        history = tuple((int(k), float(s)) for k, s in zip(ns, speeds[:, j]) if np.isfinite(s))
        out.append(CriticalSpeedEstimate(c.speed, error, c, history, tail))
    return CriticalSpeedEstimates(out, system)


def critical_speeds_with_errors(model, basis="free-free-eb", terms=10, max_speed=50.0, count=201,
                                orders=(1,), **kwargs) -> CriticalSpeedEstimates:
    """Critical speeds of ``model`` up to ``max_speed``, each with an error estimate.

    ``model`` is a RitzSystem, Rotor, TOML path or example name; one assembly
    with ``basis`` and ``terms`` (a hierarchical family) serves all sizes.
    """
    from ..analysis.campbell import campbell
    from ..analysis.leading import check_hierarchical
    from ..analysis.modal import as_system

    system = as_system(model, basis, terms, **kwargs)
    check_hierarchical(system)
    critical = campbell(system, max_speed=max_speed, count=count).critical_speeds(orders=orders)
    return estimate_critical_speeds(system, critical)


def eigenvalues_with_errors(model, speed, basis="free-free-eb", terms=10, modes=None, **kwargs):
    """Eigenvalues at ``speed`` with error estimates: ``(eigenvalues (k,), errors (k,))``.

    The same rule as for critical speeds, on |lambda_n - lambda_{n-1}| of each mode
    followed down the leading-block models; errors bound |lambda_N - lambda_exact|.
    ``modes`` are indices into the half spectrum (ascending frequency), default all.
    """
    from ..analysis.leading import follow_eigenvalues
    from ..analysis.modal import as_system

    system = as_system(model, basis, terms, **kwargs)
    n = system.sizes["v"]
    ns, lams = follow_eigenvalues(system, speed, range(max(1, n - window(n)), n + 1), modes)
    lams = lams[::-1]  # increasing n, last row = size N
    errors = np.array([increment_bound(lams[:, j], n) for j in range(lams.shape[1])])
    if not np.all(np.isfinite(lams[-1])):
        raise AnalysisError("eigenvalues_with_errors: a mode of the full model was not found")
    return lams[-1], errors
