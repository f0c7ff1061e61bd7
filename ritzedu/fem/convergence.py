"""Mesh refinement of the finite-element model: critical speeds against elements and dof.

A discretisation shows its convergence only by solving again on finer meshes
(the paper's Section 6 contrasts this with the Ritz series). :func:`fem_convergence`
does that: for each number of elements it assembles :func:`~ritzedu.fem.assemble_fem`,
finds the critical speeds (1X crossings; theory: docs/theory/state_space.md) and aligns them in
columns, one per reference critical speed, by the alignment the Ritz rezoning study
uses (:func:`ritzedu.convergence.reference.match_speeds`). Errors are relative,
|Omega_E - Omega_ref| / Omega_ref; the observed order p in the element length h
comes from three successive meshes with the same refinement ratio q:
p = ln(|S_1 - S_2| / |S_2 - S_3|) / ln q (no reference needed).
"""

from __future__ import annotations

import time

import numpy as np

from .._api import speed_arguments
from ..errors import AnalysisError
from ..convergence.reference import aligned, resolve_reference
from ..results import Result, freeze

__all__ = ["FEMConvergence", "fem_convergence"]


class FEMConvergence(Result):
    """Critical speeds of the FE model against mesh size.

    Dimensionless speeds; the arrays are read-only.

    Attributes
    ----------
    rotor : Rotor
        The model meshed.
    elements, dofs : ndarray of int, shape (t,)
        Numbers of elements and of degrees of freedom (system.n) of each mesh.
    speeds, log_decrements : ndarray of float, shape (t, c)
        Critical speeds and their log decrements (NaN where a mesh has no crossing in a column).
    columns : ndarray of float, shape (c,)
        The speeds that define the columns (the reference, or the finest mesh).
    reference : ndarray of float, shape (c,), or None
        Reference critical speeds, or None (errors are then against the finest mesh).
    seconds : ndarray of float, shape (t,)
        Wall time in s of assembly plus critical-speed search per mesh.
    found : list of ndarray
        Per mesh, all the critical speeds it found, (k,) arrays (before alignment).

    See Also
    --------
    ritzedu.assemble_fem : the FE model of one mesh.

    Examples
    --------
    >>> from ritzedu.fem.convergence import fem_convergence
    >>> fem = fem_convergence("lee2002", elements=(4, 8), max_speed=10, count=11)
    >>> fem.dofs.tolist(), [[f"{s:.4f}" for s in row] for row in fem.speeds]
    ([20, 36], [['4.0274', '4.1716'], ['4.0274', '4.1716']])
    >>> fem.reference_label, [f"{e:.1e}" for e in fem.errors()[0]]  # against the finest mesh
    ('8 elements', ['1.2e-05', '1.3e-05'])
    """

    def __init__(self, rotor, elements, dofs, speeds, log_decrements, columns, reference, seconds,
                 reference_label="", tolerance=0.05, found=None):
        self.rotor = rotor
        self.elements = freeze(np.array(elements))
        self.dofs = freeze(np.array(dofs))
        self.speeds = freeze(np.array(speeds, dtype=float))
        self.log_decrements = freeze(np.array(log_decrements, dtype=float))
        self.columns = freeze(np.array(columns, dtype=float))
        self.reference = None if reference is None else freeze(np.array(reference, dtype=float))
        self.reference_label = reference_label or (f"{self.elements[-1]} elements" if reference is None else "")
        self.seconds = freeze(np.array(seconds, dtype=float))
        self.tolerance = tolerance
        rows = [row[np.isfinite(row)] for row in self.speeds] if found is None else found
        self.found = [freeze(np.array(row, dtype=float)) for row in rows]

    @property
    def n_critical(self) -> int:
        """Number of columns c, the critical speeds followed (int)."""
        return self.columns.size

    def errors(self, reference=None):
        """Relative errors, shape (t, c'), against ``reference`` speeds (c',) if given, else
        against the study's reference (the finest mesh when it has none).

        Parameters
        ----------
        reference : array_like of float or CriticalSpeeds, optional
            Reference critical speeds (c',), dimensionless, ascending; each mesh's speeds are
            matched to them (default: the study's reference, else the finest mesh).

        Returns
        -------
        ndarray
            Relative errors, (t, c') (or (t, c) without ``reference``), dimensionless; NaN
            where a mesh has no speed matching a reference speed.

        See Also
        --------
        observed_order
        """
        if reference is None:
            ref = self.reference if self.reference is not None else self.speeds[-1]
            return np.abs(self.speeds - ref) / np.abs(ref)
        ref = np.asarray(getattr(reference, "speeds", reference), dtype=float)
        out = np.full((self.elements.size, ref.size), np.nan)
        for i, row in enumerate(self.found):
            out[i] = np.abs(aligned(row, row, ref, self.tolerance) - ref) / np.abs(ref)
        return out

    def log_decrement_errors(self):
        """|delta_E - delta_finest| / |delta_finest|, shape (t, c).

        Returns
        -------
        ndarray
            Relative errors of the log decrements, (t, c), dimensionless.
        """
        ref = self.log_decrements[-1]
        return np.abs(self.log_decrements - ref) / np.abs(ref)

    def observed_order(self):
        """Order p in h from successive meshes, shape (t - 2, c): row k uses meshes k, k+1, k+2.

        Needs the same refinement ratio E_{k+1}/E_k = E_{k+2}/E_{k+1} (NaN otherwise).

        Returns
        -------
        ndarray
            (t - 2, c), the observed order p (dimensionless), NaN where the ratios differ.

        See Also
        --------
        errors
        """
        s, e = self.speeds, self.elements.astype(float)
        out = np.full((max(s.shape[0] - 2, 0), s.shape[1]), np.nan)
        for k in range(out.shape[0]):
            q1, q2 = e[k + 1] / e[k], e[k + 2] / e[k + 1]
            if abs(q1 - q2) > 1e-9 * q1:
                continue
            with np.errstate(divide="ignore", invalid="ignore"):
                out[k] = np.log(np.abs(s[k] - s[k + 1]) / np.abs(s[k + 1] - s[k + 2])) / np.log(q1)
        return out

    # -- the result protocol ----------------------------------------------------------
    def _title(self):
        return (f"Finite-element mesh refinement of {self.rotor.name!r}: critical speeds (dimensionless), "
                f"errors against {self.reference_label}")

    def _columns(self):
        return (["elements", "dof"] + [f"speed {j + 1}" for j in range(self.n_critical)]
                + ["max rel. error", "seconds"])

    def _rows(self):
        err = self.errors()
        rows = []
        if self.reference is not None:
            rows.append([f"reference {self.reference_label}".strip(), ""] + list(map(float, self.reference))
                        + ["", ""])
        for i, e in enumerate(self.elements):
            finite = err[i][np.isfinite(err[i])]
            rows.append([int(e), int(self.dofs[i])] + [float(v) for v in self.speeds[i]]
                        + [float(finite.max()) if finite.size else float("nan"), round(float(self.seconds[i]), 3)])
        return rows

    def __repr__(self):
        return f"<FEMConvergence {self.elements.size} meshes, {self.n_critical} critical speeds>"

    def _data(self):
        return {"model": self.rotor.name, "elements": self.elements, "dofs": self.dofs,
                "columns": self.columns, "reference": self.reference,
                "reference_label": self.reference_label, "critical_speeds": np.atleast_2d(self.speeds),
                "log_decrements": np.atleast_2d(self.log_decrements),
                "relative_errors": np.atleast_2d(self.errors()), "seconds": self.seconds}

    def _plot(self, ax, **kwargs):
        """Error (or speed) against dof; see :func:`ritzedu.plotting.fem.plot_fem_convergence`."""
        from .._validate import plot_critical
        from ..plotting.fem import plot_fem_convergence

        return plot_fem_convergence(self, ax=ax, **plot_critical(kwargs, self.n_critical, ("error", "speed")))


@speed_arguments("max_speed")
def fem_convergence(model, elements=(5, 10, 20, 40), max_speed=50.0, count=101, reference=None,
                    tolerance=0.05) -> FEMConvergence:
    """Critical speeds and log decrements of the FE model for each number of ``elements``.

    Parameters
    ----------
    model : Rotor, TOML path or example name
    elements : increasing numbers of elements (doubling ones give the observed order)
    max_speed, count : the speed grid searched for 1X crossings (dimensionless)
    reference : None (errors against the finest mesh); critical speeds (numbers or a
        :class:`~ritzedu.analysis.CriticalSpeeds`) that define the columns; or ``"family:N"``,
        a Ritz model whose critical speeds are computed
    tolerance : relative distance within which a crossing is attributed to a column
    """
    from ..analysis.campbell import campbell
    from ..model import Rotor, load
    from .system import assemble_fem

    rotor = model if isinstance(model, Rotor) else load(model)
    counts = [int(e) for e in np.atleast_1d(elements)]
    if not counts or any(b <= a for a, b in zip(counts, counts[1:])):
        raise AnalysisError(f"elements = {elements!r}: expected an increasing sequence of whole numbers")
    if counts[0] < 1:
        raise AnalysisError(f"elements = {elements!r}: expected numbers of elements >= 1")
    from ..convergence.study import check_study_work

    check_study_work(f"the finite-element study on {counts[-1]} elements", [4 * (e + 1) for e in counts], count)
    runs, dofs, seconds = [], [], []
    for e in counts:
        start = time.perf_counter()
        system = assemble_fem(rotor, e)
        runs.append(campbell(system, max_speed=max_speed, count=count).critical_speeds())
        seconds.append(time.perf_counter() - start)
        dofs.append(system.n)
    ref, label = resolve_reference(rotor, reference, max_speed, count)
    columns = ref if ref is not None else runs[-1].speeds
    speeds = np.array([aligned(r.speeds, r.speeds, columns, tolerance) for r in runs])
    decs = np.array([aligned([c.log_decrement for c in r], r.speeds, columns, tolerance) for r in runs])
    return FEMConvergence(rotor, counts, dofs, speeds.reshape(len(runs), -1), decs.reshape(len(runs), -1),
                          columns, ref, seconds, label, tolerance, [r.speeds for r in runs])
