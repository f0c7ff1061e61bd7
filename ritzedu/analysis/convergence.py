"""Rezoning study: critical speeds and log decrements against the number of terms N.

The paper (its Section 5) checks convergence by *rezoning*: solving again with
more terms until the critical speeds stop moving. :func:`convergence_study`
does that for several basis families on one rotor, so their rates can be
compared; with a reference (known critical speeds, or a family at a large N)
it also reports relative errors |Omega_N - Omega_ref| / Omega_ref.

Critical speeds are the crossings of the tracked whirl branches with the 1X
line (SPEC section 5), found on a speed grid up to ``max_speed`` and refined.
Columns are aligned by speed: each column is one reference critical speed and
every run contributes its nearest crossing within a relative ``match``
tolerance (NaN when it has none there).
"""

from __future__ import annotations

import numpy as np

from ..errors import AnalysisError, BasisError
from ..tables import html_table, text_table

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
        return tuple(range(start, stop + 1, step))
    terms = tuple(int(t) for t in np.atleast_1d(spec))
    if not terms or min(terms) < 1:
        raise AnalysisError("terms: expected whole numbers >= 1")
    return terms


def _critical(rotor, basis, n, max_speed, count, kwargs):
    from ..assembly import assemble
    from .campbell import campbell

    system = assemble(rotor, basis, n, **kwargs)
    return campbell(system, max_speed=max_speed, count=count).critical_speeds()


def _align(found, columns, match):
    """For each column speed, the index of its found speed (or -1): a one-to-one assignment
    minimising the total relative distance, pairs further apart than ``match`` dropped."""
    from scipy.optimize import linear_sum_assignment

    out = np.full(len(columns), -1)
    speeds = np.array([c.speed for c in found])
    if speeds.size == 0 or len(columns) == 0:
        return out
    cols = np.asarray(columns, dtype=float)
    dist = np.abs(speeds[None, :] - cols[:, None]) / np.abs(cols)[:, None]
    rows, picks = linear_sum_assignment(np.where(dist <= match, dist, 1e6))
    for j, k in zip(rows, picks):
        if dist[j, k] <= match:
            out[j] = k
    return out


class ConvergenceResult:
    """Critical speeds and log decrements of several families against N.

    Attributes
    ----------
    rotor : Rotor
    bases : tuple of family names
    terms : (t,) int, the N values
    speeds, log_decrements : dict family -> (t, c) arrays (NaN where a run has no
        crossing in that column, or the family could not be built)
    whirl : dict family -> (t, c) object array of labels
    columns : (c,) speeds that define the columns (the reference, or the last run)
    reference : (c,) reference critical speeds or None
    failures : dict (family, N) -> message of the BasisError that stopped that run
    """

    def __init__(self, rotor, bases, terms, speeds, log_decrements, whirl, columns, reference, failures,
                 reference_label=""):
        self.rotor = rotor
        self.bases = tuple(bases)
        self.terms = np.asarray(terms)
        self.speeds = speeds
        self.log_decrements = log_decrements
        self.whirl = whirl
        self.columns = np.asarray(columns)
        self.reference = None if reference is None else np.asarray(reference, dtype=float)
        self.reference_label = reference_label
        self.failures = failures

    @property
    def n_critical(self) -> int:
        return self.columns.size

    def errors(self, basis):
        """Relative errors |Omega_N - Omega_ref| / Omega_ref, shape (t, c); needs a reference."""
        if self.reference is None:
            raise AnalysisError("errors need a reference: pass reference= to convergence_study")
        return np.abs(self.speeds[basis] - self.reference) / np.abs(self.reference)

    def terms_to_reach(self, basis, tolerance):
        """Smallest N from which every critical speed stays within ``tolerance`` of the reference."""
        err = np.nanmax(np.where(np.isnan(self.errors(basis)), np.inf, self.errors(basis)), axis=1)
        ok = err <= tolerance
        for i in range(ok.size):
            if ok[i:].all():
                return int(self.terms[i])
        return None

    # -- presentation -----------------------------------------------------------
    def _head(self):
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

    def table(self) -> str:
        return text_table(self._head(), self._rows())

    def __str__(self):
        out = [f"Rezoning study of {self.rotor.name!r}: critical speeds against N (dimensionless)",
               self.table()]
        for (b, n), msg in self.failures.items():
            out.append(f"{b} N={n}: {msg}")
        return "\n".join(out)

    def __repr__(self):
        return f"<ConvergenceResult {len(self.bases)} families x {self.terms.size} sizes, {self.n_critical} critical speeds>"

    def _repr_html_(self):
        return html_table(self._head(), self._rows(), caption=f"Rezoning study ({self.rotor.name})")

    def to_dict(self):
        def clean(a):
            return [[None if not np.isfinite(v) else float(v) for v in row] for row in a]

        out = {"model": self.rotor.name, "terms": self.terms.tolist(), "columns": self.columns.tolist(),
               "reference": None if self.reference is None else self.reference.tolist(),
               "reference_label": self.reference_label, "families": {}}
        for b in self.bases:
            fam = {"critical_speeds": clean(self.speeds[b]), "log_decrements": clean(self.log_decrements[b]),
                   "whirl": [[str(w) for w in row] for row in self.whirl[b]]}
            if self.reference is not None:
                fam["relative_errors"] = clean(self.errors(b))
            out["families"][b] = fam
        out["failures"] = [{"basis": b, "terms": int(n), "error": m} for (b, n), m in self.failures.items()]
        return out

    def plot(self, ax=None, **kwargs):
        """Error (or critical speed) against N; see :func:`ritzedu.plotting.convergence.plot_convergence`."""
        from ..plotting.convergence import plot_convergence

        return plot_convergence(self, ax=ax, **kwargs)


def _reference(rotor, reference, max_speed, count, kwargs):
    """Reference speeds and a label from None, speeds, CriticalSpeeds, or (family, N) / "family:N"."""
    if reference is None:
        return None, ""
    if isinstance(reference, str):
        name, _, n = reference.rpartition(":")
        if not name or not n.isdigit():
            raise AnalysisError(f"reference = {reference!r}: expected FAMILY:N, e.g. piecewise-legendre:30")
        reference = (name, int(n))
    if isinstance(reference, tuple) and len(reference) == 2 and isinstance(reference[0], str):
        cs = _critical(rotor, reference[0], int(reference[1]), max_speed, count, kwargs)
        return np.array([c.speed for c in cs]), f"{reference[0]} N={int(reference[1])}"
    speeds = np.array([getattr(c, "speed", c) for c in reference], dtype=float)
    if speeds.ndim != 1 or speeds.size == 0 or not np.all(np.isfinite(speeds)):
        raise AnalysisError("reference: expected critical speeds (a non-empty sequence of numbers)")
    return speeds, "given"


def convergence_study(model, bases=("free-free-eb",), terms=range(4, 21), max_speed=50.0, count=101,
                      reference=None, match=0.05, **kwargs) -> ConvergenceResult:
    """Critical speeds and log decrements against N for each family in ``bases``.

    Parameters
    ----------
    model : Rotor, TOML path or example name
    bases : family names (or families)
    terms : N values, a sequence or ``"START:STOP[:STEP]"``
    max_speed, count : the speed grid searched for 1X crossings (dimensionless)
    reference : None; known critical speeds; or ``(family, N)`` / ``"family:N"`` to compute them
    match : relative distance within which a crossing is attributed to a column
    **kwargs : passed to :func:`~ritzedu.assembly.assemble` (e.g. ``rotation_basis``)

    A family that cannot be built at some N (a :class:`~ritzedu.errors.BasisError`)
    leaves NaN there and its message in ``failures``.
    """
    from ..bases import get_family
    from ..model import Rotor, load

    rotor = model if isinstance(model, Rotor) else load(model)
    names = [get_family(b).name for b in bases]
    if not names:
        raise AnalysisError("bases: give at least one basis family")
    ns = parse_terms(terms) if isinstance(terms, str) else parse_terms(list(terms))
    ref, ref_label = _reference(rotor, reference, max_speed, count, kwargs)
    runs, failures = {}, {}
    for b, name in zip(bases, names):
        for n in ns:
            try:
                runs[name, n] = _critical(rotor, b, n, max_speed, count, kwargs)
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
            for j, k in enumerate(_align(found, columns, match)):
                if k >= 0:
                    speeds[name][i, j] = found[k].speed
                    decs[name][i, j] = found[k].log_decrement
                    whirl[name][i, j] = found[k].whirl
    return ConvergenceResult(rotor, names, ns, speeds, decs, whirl, columns, ref, failures, ref_label)
