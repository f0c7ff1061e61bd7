"""A-posteriori error estimates of critical speeds and eigenvalues from one assembly.

The paper's Section 6 claim: a Ritz series shows its own convergence. For a
hierarchical family the size-n models, n < N, are leading blocks of the size-N
matrices (:mod:`ritzedu.convergence.leading`), so one assembly gives the whole
sequence Omega_n, n = 4, ..., N, of a critical speed (each continued from the
size-N mode by its eigenvector). The error of Omega_N is the sum of the
increments still to come; :func:`ritzedu.convergence.tail.tail_estimate`
fits how the observed increments decay - algebraically (global families) or
geometrically (piecewise families), as the basis family declares
(``BasisFamily.convergence``) - and extrapolates that decay beyond N, with a
safety factor (theory: docs/theory/convergence.md). When the fields use
different families, the slower law (algebraic) is assumed.

On the rotors and families it was checked on (tests/test_estimate.py, five
rotors; tests/test_estimate_random.py, random rotors with several disks and
anisotropic, cross-coupled, damped bearings; docs/theory/convergence.md) the
estimate is never below the true error, and 11 to 15 times larger in the median
(the rule before issue 20 was 3.7 times larger in the median on the five rotors,
and up to 13 times too small on rotors with many stations).

The generalized coordinates are the second, independent indicator (the
paper's Fig. 5): ``tail`` is the largest of the last two relative coordinate
magnitudes of the mode (worst field, :mod:`ritzedu.convergence.coordinates`).
For a global (algebraic) series the error is taken at least TAIL_FACTOR = 4 times
``tail`` times the speed: in a slow, pre-asymptotic regime (stations close
together, a disk at a free end) the increments are small long before the error
is, while the coordinates still show what is unresolved. On the rotors checked
(664 global-family critical speeds at N = 10 to 20) the true relative error was a
median 0.44 and at most 7 times ``tail``: neither the floor nor the increments
alone bound every case, together they did.
The estimate is infinite (reported as unresolved, never a number that could
mislead) when the last coordinates are not below TAIL_UNRESOLVED = 0.1 of the
largest (the series does not resolve the mode), when too few sizes remain once
the smaller series have lost the mode, or for N < 9 (see
``ritzedu.convergence.tail``).

Eigenvalues at one speed (:func:`eigenvalues_with_errors`) use the same rule
on the complex sequence lambda_n. Non-hierarchical families have no leading
blocks; asking for an estimate raises :class:`~ritzedu.errors.AnalysisError`
naming the family (assemble each size separately and compare instead).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._api import speed_arguments
from ..errors import AnalysisError
from ..analysis.critical import CriticalSpeeds
from ..results import DEFAULT_BASIS, DEFAULT_TERMS
from .tail import FIRST_SIZE, convergence_of, tail_estimate

__all__ = ["TAIL_UNRESOLVED", "ACCURACY_TOLERANCE", "accuracy_note", "with_estimates", "series_rounds", "format_with_error", "convergence_law", "CriticalSpeedEstimate",
           "CriticalSpeedEstimates", "estimate_critical_speeds", "critical_speeds_with_errors",
           "eigenvalues_with_errors"]

TAIL_UNRESOLVED = 0.1
#: a global series' error is at least this many times its last coordinates' relative magnitude
TAIL_FACTOR = 4.0
#: the relative error above which the command line warns (one line under the table)
ACCURACY_TOLERANCE = 1e-3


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


def convergence_law(system) -> str:
    """The convergence law of ``system``'s series: ``"geometric"`` only when every field's family
    declares it, else ``"algebraic"`` (the slower law governs)."""
    from ..bases import get_family

    laws = {convergence_of(get_family(name)) for name in system.basis_names.values()}
    return "geometric" if laws == {"geometric"} else "algebraic"


def series_rounds(system) -> tuple:
    """``(period, first)`` of ``system``'s series for :func:`~ritzedu.convergence.tail.tail_estimate`:
    the functions per round its basis declares (``Basis.info["round"]``: a piecewise family adds one
    bubble per element and degree, so its elements; 1 otherwise) and the first size with every
    vertex function (``Basis.info["hats"]``; FIRST_SIZE without)."""
    period = max(int(b.info.get("round", 1)) for b in system.bases.values())
    first = max([len(b.info.get("hats", ())) for b in system.bases.values()] + [FIRST_SIZE])
    return period, first


def _tail(values, system, law):
    period, first = series_rounds(system) if law == "geometric" else (1, FIRST_SIZE)
    return tail_estimate(values, system.sizes["v"], law, period, first)


@dataclass(frozen=True)
class CriticalSpeedEstimate:
    """A critical speed (dimensionless) with an error estimate of the same units.

    ``critical`` is the :class:`~ritzedu.analysis.critical.CriticalSpeed`;
    ``history`` the (terms, speed) pairs of the smaller series used; ``tail``
    the largest relative magnitude of the mode's last generalized coordinates;
    ``law`` and ``rate`` the convergence law assumed and its fitted rate (p of
    N^-p, or rho of rho^N; NaN when unresolved).
    """

    speed: float
    error: float
    critical: object
    history: tuple
    tail: float
    law: str = "algebraic"
    rate: float = math.nan

    def __getattr__(self, name):
        # the critical speed's own attributes (log_decrement, whirl, order, amplification_factor, ...)
        if name == "critical" or name.startswith("__"):
            raise AttributeError(name)
        return getattr(self.critical, name)

    @property
    def relative_error(self) -> float:
        """error / abs(speed) (inf for a zero speed)."""
        return self.error / abs(self.speed) if self.speed else math.inf

    @property
    def resolved(self) -> bool:
        """True when the error bound is finite (the series' tail could be estimated)."""
        return math.isfinite(self.error)

    def __str__(self):
        return format_with_error(self.speed, self.error)

    def __format__(self, spec):
        return format(str(self), spec)


class CriticalSpeedEstimates(CriticalSpeeds):
    """The :class:`CriticalSpeedEstimate` of one system, in ascending speed: a read-only sequence
    with the result protocol, as :class:`~ritzedu.analysis.critical.CriticalSpeeds` (``speeds``,
    ``speeds_in(unit)``, ``scales``) plus ``errors``, (c,) dimensionless.

    See Also
    --------
    ritzedu.critical_speeds_with_errors : computes them (its Examples show some).
    CriticalSpeedEstimate : one of them.

    Examples
    --------
    >>> import ritzedu as rz
    >>> estimates = rz.critical_speeds_with_errors("lee2002", max_speed=10, count=11, terms=10)
    >>> [f"{s:.3f}" for s in estimates.speeds], [f"{e:.2f}" for e in estimates.errors]
    (['4.031', '4.175'], ['0.04', '0.04'])
    >>> [str(e) for e in estimates]
    ['4.03 +/- 0.05', '4.17 +/- 0.05']
    """

    @property
    def errors(self):
        """Each estimate's error bound on its speed (dimensionless, ndarray of float; inf when unresolved)."""
        return np.array([e.error for e in self], dtype=float)

    # -- the result protocol ------------------------------------------------------
    def _title(self):
        return f"Critical speeds of {self.system.rotor.name!r} with error estimates ({self.system.label})"

    def _columns(self):
        head = super()._columns()
        head[head.index("speed")] = "critical speed +/- error"
        return head + ["rel. error", "last coords", "law"]

    def _rows(self):
        at = self._columns().index("critical speed +/- error")
        rows = super()._rows()
        for row, e in zip(rows, self):
            row[at] = str(e)
            row += [f"{e.relative_error:.1e}" if e.resolved else "?", f"{e.tail:.1e}", e.law]
        return rows

    def __repr__(self):
        return f"<CriticalSpeedEstimates {[str(e) for e in self]}>"

    def _data(self):
        out = []
        for e in self:
            row = self._row(e.critical, speed=e.speed)
            row.update(error=e.error, relative_error=e.relative_error, tail=e.tail, law=e.law, rate=e.rate,
                       history=[{"terms": int(n), "speed": float(s)} for n, s in e.history])
            out.append(row)
        return out


def _tails(system, critical):
    from .leading import mode_at
    from .coordinates import FIELDS, mode_coordinates

    out = []
    for c in critical:
        _, vec, _ = mode_at(system, c.speed, eigenvalue=c.eigenvalue)
        mags = mode_coordinates(system, vec[: system.n], "field")
        out.append(max(float(np.max(mags[f][-2:])) for f in FIELDS if np.all(np.isfinite(mags[f]))))
    return out


def estimate_critical_speeds(system, critical) -> CriticalSpeedEstimates:
    """Error estimates for the critical speeds ``critical`` of ``system`` (one assembly)."""
    from .leading import check_hierarchical, follow_critical_speeds

    check_hierarchical(system)
    law = convergence_law(system)
    n = system.sizes["v"]
    smaller = range(min(FIRST_SIZE, n), n)
    ns, speeds, _ = follow_critical_speeds(system, critical, smaller)
    ns, speeds = ns[::-1], speeds[::-1]  # increasing n
    out = []
    for j, (c, tail) in enumerate(zip(critical, _tails(system, critical))):
        seq = np.append(speeds[:, j], c.speed)
        fit = _tail(seq, system, law)
        error = fit.error if tail <= TAIL_UNRESOLVED else math.inf
        if law == "algebraic":  # the coordinates' floor (module docstring)
            error = max(error, TAIL_FACTOR * tail * abs(c.speed))
        rate = fit.rate if math.isfinite(error) else math.nan
        history = tuple((int(k), float(s)) for k, s in zip(ns, speeds[:, j]) if np.isfinite(s))
        out.append(CriticalSpeedEstimate(c.speed, error, c, history, tail, law, rate))
    return CriticalSpeedEstimates(out, system)


def accuracy_note(estimates, tolerance=ACCURACY_TOLERANCE):
    """One line on the critical speeds whose estimated relative error is above ``tolerance`` or
    unresolved (``None`` when every one is within it)."""
    above = [i + 1 for i, e in enumerate(estimates) if e.resolved and e.relative_error > tolerance]
    unknown = [i + 1 for i, e in enumerate(estimates) if not e.resolved]
    if not above and not unknown:
        return None
    parts = []
    if above:
        worst = max((e for e in estimates if e.resolved), key=lambda e: e.relative_error)
        parts.append(f"critical speed {', '.join(map(str, above))}: estimated error above {tolerance:g} of the "
                     f"speed (up to {worst.relative_error:.1e})")
    if unknown:
        parts.append(f"critical speed {', '.join(map(str, unknown))}: error unresolved")
    return "warning: " + "; ".join(parts) + "; raise --terms, or use --basis piecewise-legendre, to resolve them"


def with_estimates(system, critical, required=False):
    """``(estimates, note)``: the critical speeds with their error estimates and the
    :func:`accuracy_note`, or, for a family without leading blocks, ``(critical, note)`` saying
    there is no estimate (an :class:`~ritzedu.errors.AnalysisError` when ``required``)."""
    try:
        system.check_hierarchical()
    except AnalysisError as exc:
        if required:
            raise
        return critical, f"no error estimate: {exc}; compare two sizes (ritzedu converge) instead"
    try:
        estimates = estimate_critical_speeds(system, critical)
    except AnalysisError as exc:
        if required:
            raise
        return critical, f"no error estimate: {exc}"
    return estimates, accuracy_note(estimates)


@speed_arguments("max_speed")
def critical_speeds_with_errors(model, basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, max_speed=50.0, count=201,
                                orders=(1,), **kwargs) -> CriticalSpeedEstimates:
    """Critical speeds of ``model`` up to ``max_speed``, each with an error estimate.

    One assembly with ``basis`` and ``terms`` (a hierarchical family) serves all sizes: the
    size-n models, n < N, are its leading blocks, so each critical speed's sequence Omega_n,
    n = 4, ..., N, comes from one assembly. The error of Omega_N is the tail of the increments
    still to come, Eq. (12.1) of docs/theory/convergence.md, extrapolated from the observed
    decay (algebraic or geometric, as the family declares) with a safety factor, and for a
    global series at least 4 times the coordinates' tail times the speed (see the module
    docstring).

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        An assembled system, a Rotor, a TOML file or an example name (``"lee2002"``).
    basis : str or BasisFamily, default "free-free-eb"
        A hierarchical (nested) family (see :func:`assemble`).
    terms : int, default 10
        N, the largest size; the estimates need several sizes below it.
    max_speed : float or Speed, default 50.0
        Top of the speed range, > 0: dimensionless, or on a model with scales also in units
        (``rz.rpm(4775)``, ``"500rad/s"``; see :mod:`ritzedu.units`).
    count : int, default 201
        Speeds of the bracketing grid, >= 2.
    orders : sequence of int, default (1,)
        Excitation orders, whole numbers >= 1.
    **kwargs
        Other :func:`assemble` keywords.

    Returns
    -------
    CriticalSpeedEstimates
        A read-only sequence of ``CriticalSpeedEstimate`` in ascending speed (``speed``,
        ``error``, ``critical``, ``history`` of (n, Omega_n), ``tail``, ``law``), with
        ``speeds``, ``errors`` (dimensionless; inf where unresolved), ``.table()``.

    Raises
    ------
    AnalysisError
        A family that is not hierarchical, or bad speeds or orders (see
        :func:`find_critical_speeds`).
    UsageError, ModelFileError, RegistryError, BasisError
        A wrong keyword or ``model``, an unreadable model file, or a bad basis.

    See Also
    --------
    find_critical_speeds : the critical speeds alone.
    convergence_study : the speeds against N for several families.

    Examples
    --------
    >>> import ritzedu as rz
    >>> estimates = rz.critical_speeds_with_errors("lee2002", max_speed=20, count=21, terms=10)
    >>> [f"{c.speed:.3f} +/- {c.error:.2f}" for c in estimates]
    ['4.031 +/- 0.04', '4.175 +/- 0.04']
    """
    from ..analysis.campbell import campbell
    from .leading import check_hierarchical
    from ..analysis.modal import as_system

    system = as_system(model, basis, terms, **kwargs)
    check_hierarchical(system)
    critical = campbell(system, max_speed=max_speed, count=count).critical_speeds(orders=orders)
    return estimate_critical_speeds(system, critical)


@speed_arguments("speed")
def eigenvalues_with_errors(model, speed, basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, modes=None, **kwargs):
    """Eigenvalues at ``speed`` with error estimates: ``(eigenvalues (k,), errors (k,))``.

    The same rule as for critical speeds, on the complex lambda_n of each mode
    followed down the leading-block models; errors bound |lambda_N - lambda_exact|
    (inf where unresolved). ``modes`` are indices into the half spectrum (ascending
    frequency), default all. Unlike the critical speeds' estimates these carry no
    coordinates' floor (TAIL_FACTOR), so on a global family in a slow regime they are the
    less safe of the two; the random-rotor checks (docs/theory/convergence.md) were run on
    critical speeds.
    """
    from .leading import follow_eigenvalues
    from ..analysis.modal import as_system

    system = as_system(model, basis, terms, **kwargs)
    law = convergence_law(system)
    n = system.sizes["v"]
    ns, lams = follow_eigenvalues(system, speed, range(min(FIRST_SIZE, n), n + 1), modes)
    lams = lams[::-1]  # increasing n, last row = size N
    if not np.all(np.isfinite(lams[-1])):
        raise AnalysisError("eigenvalues_with_errors: a mode of the full model was not found")
    errors = np.array([_tail(lams[:, j], system, law).error for j in range(lams.shape[1])])
    return lams[-1], errors
