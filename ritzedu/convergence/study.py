"""Rezoning study: critical speeds and log decrements against the number of terms N.

The paper (its Section 5) checks convergence by *rezoning*: solving again with
more terms until the critical speeds stop moving. :func:`convergence_study`
does that for several basis families on one rotor, so their rates can be
compared; with a reference (known critical speeds, or a family at a large N)
it also reports relative errors |Omega_N - Omega_ref| / Omega_ref.

Critical speeds are the crossings of the tracked whirl branches with the 1X
line (theory: docs/theory/state_space.md), found on a speed grid up to ``max_speed`` and refined.
Columns are aligned by speed: each column is one reference critical speed and
every run contributes its nearest crossing within a relative ``match``
tolerance (NaN when it has none there).
"""

from __future__ import annotations

import numpy as np

from .._api import speed_arguments
from ..errors import AnalysisError, BasisError
from ..results import DEFAULT_BASIS, Result, freeze
from .reference import critical_speeds_of, match_speeds, resolve_reference

__all__ = ["ConvergenceResult", "convergence_study", "parse_terms"]


def parse_terms(spec):
    """Terms from ``"START:STOP"`` / ``"START:STOP:STEP"`` (STOP included) or a sequence of ints."""
    if isinstance(spec, str):
        parts = spec.split(":")
        try:
            if len(parts) not in (2, 3):
                raise ValueError
            start, stop = int(parts[0]), int(parts[1])
            step = int(parts[2]) if len(parts) == 3 else 1
        except ValueError:
            raise AnalysisError(f"terms = {spec!r}: expected START:STOP or START:STOP:STEP, e.g. 4:20") from None
        if start < 1 or stop < start or step < 1:
            raise AnalysisError(f"terms = {spec!r}: need 1 <= START <= STOP and STEP >= 1")
        values = range(start, stop + 1, step)
        if len(values) > MAX_TERM_VALUES:  # before building the list (1:999999999)
            raise AnalysisError(f"terms = {spec!r}: {len(values)} values of N, beyond the limit of {MAX_TERM_VALUES}; "
                                "use a STEP, e.g. 4:40:4")
        return tuple(values)
    terms = tuple(int(t) for t in np.atleast_1d(spec))
    if not terms or min(terms) < 1:
        raise AnalysisError("terms: expected whole numbers >= 1")
    if len(terms) > MAX_TERM_VALUES:
        raise AnalysisError(f"terms: {len(terms)} values of N, beyond the limit of {MAX_TERM_VALUES}")
    return terms


#: most values of N in one convergence study (each is an assembly and a critical-speed search)
MAX_TERM_VALUES = 1000


def check_study_work(what, sizes, count):
    """Refuse a study of critical-speed searches on systems of ``sizes`` coordinates each (``count``
    speeds per search) beyond the work or memory budget, before the first one runs."""
    from ..analysis.budget import check_sweep, check_work, sweep_flops

    sizes = [int(n) for n in sizes]
    check_work(what, sum(sweep_flops(count, n) for n in sizes))
    check_sweep(f"{what} (its largest system, {max(sizes)} coordinates)", count, max(sizes))


class ConvergenceResult(Result):
    """Critical speeds and log decrements of several families against N.

    Dimensionless speeds (theory: docs/theory/convergence.md); the arrays are read-only.

    Attributes
    ----------
    rotor : Rotor
        The model studied.
    bases : tuple of str
        The family names.
    terms : ndarray of int, shape (t,)
        The N values.
    speeds, log_decrements : dict of str to ndarray
        Family -> (t, c) arrays (NaN where a run has no crossing in that column, or the
        family could not be built).
    whirl : dict of str to ndarray
        Family -> (t, c) object array of whirl labels.
    columns : ndarray of float, shape (c,)
        Speeds that define the columns (the reference, or the last run).
    reference : ndarray of float, shape (c,), or None
        Reference critical speeds.
    failures : dict of tuple to str
        (family, N) -> message of the BasisError that stopped that run.

    See Also
    --------
    ritzedu.convergence_study : computes it (its Examples show one).
    ritzedu.plotting : the figures behind every ``plot()``.

    Examples
    --------
    >>> import ritzedu as rz
    >>> study = rz.convergence_study("lee2002", terms=[4, 6], max_speed=10, count=11)
    >>> study.bases, study.terms.tolist()
    (('free-free-eb',), [4, 6])
    >>> [[f"{s:.3f}" for s in row] for row in study.speeds["free-free-eb"]]
    [['4.154', '4.309'], ['4.049', '4.193']]
    """

    def __init__(self, rotor, bases, terms, speeds, log_decrements, whirl, columns, reference, failures,
                 reference_label=""):
        self.rotor = rotor
        self.bases = tuple(bases)
        self.terms = freeze(np.array(terms))
        self.speeds = {b: freeze(np.array(v, dtype=float)) for b, v in speeds.items()}
        self.log_decrements = {b: freeze(np.array(v, dtype=float)) for b, v in log_decrements.items()}
        self.whirl = {b: freeze(np.array(v, dtype=object)) for b, v in whirl.items()}
        self.columns = freeze(np.array(columns, dtype=float))
        self.reference = None if reference is None else freeze(np.array(reference, dtype=float))
        self.reference_label = reference_label
        self.failures = dict(failures)

    @property
    def n_critical(self) -> int:
        """Number of columns c, the critical speeds followed (int)."""
        return self.columns.size

    def errors(self, basis):
        """Relative errors |Omega_N - Omega_ref| / Omega_ref, shape (t, c); needs a reference.

        Parameters
        ----------
        basis : str
            One of ``bases``.

        Returns
        -------
        ndarray of float, shape (t, c)
            NaN where a run has no crossing in a column.

        Raises
        ------
        AnalysisError
            The study has no reference.
        """
        if self.reference is None:
            raise AnalysisError("errors need a reference: pass reference= to convergence_study")
        return np.abs(self.speeds[basis] - self.reference) / np.abs(self.reference)

    def terms_to_reach(self, basis, tolerance):
        """Smallest N from which every critical speed stays within ``tolerance`` of the reference.

        Parameters
        ----------
        basis : str
            One of ``bases``.
        tolerance : float
            Relative error, > 0 (0.01: one per cent).

        Returns
        -------
        int or None
            That N, or None when no N of the study reaches it for good.
        """
        err = np.nanmax(np.where(np.isnan(self.errors(basis)), np.inf, self.errors(basis)), axis=1)
        ok = err <= tolerance
        for i in range(ok.size):
            if ok[i:].all():
                return int(self.terms[i])
        return None

    # -- the result protocol ------------------------------------------------------
    def _title(self):
        return f"Rezoning study of {self.rotor.name!r}: critical speeds against N (dimensionless)"

    def _columns(self):
        head = ["basis", "N"] + [f"speed {j + 1}" for j in range(self.n_critical)]
        if self.reference is not None:
            head.append("max rel. error")
        return head

    def _rows(self):
        rows = []
        if self.reference is not None:
            rows.append([f"reference {self.reference_label}".strip(), ""] + list(map(float, self.reference))
                        + [""])
        for b in self.bases:
            err = self.errors(b) if self.reference is not None else None
            for i, n in enumerate(self.terms):
                row = [b, int(n)] + [float(v) for v in self.speeds[b][i]]
                if err is not None:
                    e = err[i]
                    row.append(float(np.nanmax(e)) if np.any(np.isfinite(e)) else float("nan"))
                rows.append(row)
        return rows

    def __str__(self):
        out = [self._title(), self.table()]
        for (b, n), msg in self.failures.items():
            out.append(f"{b} N={n}: {msg}")
        return "\n".join(out)

    def __repr__(self):
        return f"<ConvergenceResult {len(self.bases)} families x {self.terms.size} sizes, {self.n_critical} critical speeds>"

    def _data(self):
        out = {"model": self.rotor.name, "terms": self.terms, "columns": self.columns,
               "reference": self.reference, "reference_label": self.reference_label, "families": {}}
        for b in self.bases:
            fam = {"critical_speeds": self.speeds[b], "log_decrements": self.log_decrements[b],
                   "whirl": [[str(w) for w in row] for row in self.whirl[b]]}
            if self.reference is not None:
                fam["relative_errors"] = self.errors(b)
            out["families"][b] = fam
        out["failures"] = [{"basis": b, "terms": int(n), "error": m} for (b, n), m in self.failures.items()]
        return out

    def _plot(self, ax, **kwargs):
        """Error (or critical speed) against N; see :func:`ritzedu.plotting.convergence.plot_convergence`."""
        from .._validate import plot_critical
        from ..plotting.convergence import plot_convergence

        return plot_convergence(self, ax=ax, **plot_critical(kwargs, self.n_critical, ("error", "speed")))


@speed_arguments("max_speed")
def convergence_study(model, bases=(DEFAULT_BASIS,), terms=range(4, 21), max_speed=50.0, count=101,
                      reference=None, match=0.05, **kwargs) -> ConvergenceResult:
    """Critical speeds and log decrements against N for each family in ``bases``.

    Each (family, N) is assembled and its 1X critical speeds found (theory: docs/theory/whirl.md,
    Eq. (8.3)); the crossings are attributed to columns (the reference speeds, or the last run's)
    within a relative distance ``match``, giving the paper's convergence tables (Section 6;
    theory: docs/theory/convergence.md, Eq. (12.1) for the error of a converging sequence). A
    family that cannot be built at some N (a :class:`~ritzedu.errors.BasisError`) leaves NaN
    there and its message in ``failures``.

    Parameters
    ----------
    model : Rotor, str or path-like
        A Rotor, TOML path or example name.
    bases : sequence of str or BasisFamily, default ("free-free-eb",)
        Family names (or families); at least one.
    terms : sequence of int or str, default range(4, 21)
        The N values, a sequence or ``"START:STOP[:STEP]"``.
    max_speed : float or Speed, default 50.0
        Top of the speed grid searched for 1X crossings (dimensionless or in units).
    count : int, default 101
        Speeds of that grid, >= 2.
    reference : None, sequence of float, tuple or str, optional
        None; known critical speeds (numbers or CriticalSpeed objects); or ``(family, N)`` /
        ``"family:N"`` to compute them.
    match : float, default 0.05
        Relative distance within which a crossing is attributed to a column (dimensionless).
    **kwargs
        Passed to :func:`~ritzedu.assembly.assemble` (e.g. ``rotation_basis``).

    Returns
    -------
    ConvergenceResult
        ``terms`` (t,), per family ``speeds``, ``log_decrements`` and ``whirl`` (t, c) (NaN where
        a run has no crossing in a column), ``columns``, ``reference``, ``failures``;
        ``.table()``, ``.plot()``.

    Raises
    ------
    AnalysisError
        No family, malformed ``terms``, or a study beyond the work budget (``BudgetError``).
    RegistryError
        An unknown family name.
    ModelFileError
        ``model`` is neither a Rotor, a model file nor an example.

    See Also
    --------
    rezoning_study : the same from one assembly per family.
    critical_speeds_with_errors : an error estimate from one N.

    Examples
    --------
    >>> import ritzedu as rz
    >>> study = rz.convergence_study("lee2002", terms=[4, 6, 8], max_speed=20, count=21)
    >>> [[f"{s:.3f}" for s in row] for row in study.speeds["free-free-eb"]]
    [['4.154', '4.309'], ['4.049', '4.193'], ['4.034', '4.179']]
    """
    from ..bases import get_family
    from ..model import Rotor, load

    rotor = model if isinstance(model, Rotor) else load(model)
    names = [get_family(b).name for b in bases]
    if not names:
        raise AnalysisError("bases: give at least one basis family")
    ns = parse_terms(terms) if isinstance(terms, str) else parse_terms(list(terms))
    check_study_work(f"a convergence study of {len(names)} families at {len(ns)} values of N up to {max(ns)}",
                     [4 * n for n in ns] * len(names), count)  # four fields of N terms each
    ref, ref_label = resolve_reference(rotor, reference, max_speed, count, **kwargs)
    runs, failures = {}, {}
    for b, name in zip(bases, names):
        for n in ns:
            try:
                runs[name, n] = critical_speeds_of(rotor, b, n, max_speed, count, **kwargs)
            except BasisError as exc:
                runs[name, n] = ()
                failures[name, n] = str(exc)
    if ref is not None:
        columns = ref
    else:
        done = [runs[names[0], n] for n in ns if runs[names[0], n]]
        columns = np.array([c.speed for c in done[-1]]) if done else np.empty(0)
    shape = (len(ns), columns.size)
    speeds = {n: np.full(shape, np.nan) for n in names}
    decs = {n: np.full(shape, np.nan) for n in names}
    whirl = {n: np.full(shape, "", dtype=object) for n in names}
    for name in names:
        for i, n in enumerate(ns):
            found = runs[name, n]
            for j, k in enumerate(match_speeds(found, columns, match)):
                if k >= 0:
                    speeds[name][i, j] = found[k].speed
                    decs[name][i, j] = found[k].log_decrement
                    whirl[name][i, j] = found[k].whirl
    return ConvergenceResult(rotor, names, ns, speeds, decs, whirl, columns, ref, failures, ref_label)
