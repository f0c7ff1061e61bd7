"""Ritz series against finite elements: relative errors of the critical speeds against degrees of freedom.

:func:`compare_with_fem` puts a rezoning study (:class:`~ritzedu.convergence.study.ConvergenceResult`)
and an FE refinement study (:class:`~ritzedu.fem.convergence.FEMConvergence`) on one footing:
relative errors |Omega - Omega_ref| / Omega_ref, shape (t, c), against the number of
coordinates (4N for a Ritz run with N terms per series: v, alpha, w, beta; ``system.n``
for a mesh). The reference is the rezoning study's own when it has one; otherwise the
FE model's finest mesh, whose critical speeds define the columns (the Ritz columns are
aligned to it by :func:`~ritzedu.convergence.reference.match_speeds`, the finest mesh
itself left out). The plotting module only draws the result.
"""

from __future__ import annotations

import numpy as np

from ..results import Result, freeze
from .reference import match_speeds

__all__ = ["ErrorComparison", "compare_with_fem"]


class ErrorComparison(Result):
    """Errors of Ritz families and of FE meshes against one reference.

    The arrays are read-only.

    Attributes
    ----------
    model : str
        The rotor's name.
    reference : ndarray of float, shape (c,)
        Reference critical speeds (dimensionless).
    reference_label : str
        Where the reference comes from.
    ritz : dict of str to tuple
        Family -> ``(dofs (t,), errors (t, c))``, relative errors.
    fem : tuple of ndarray
        ``(dofs (e,), errors (e, c))`` of the FE meshes.

    See Also
    --------
    ritzedu.convergence_study, ritzedu.rezoning_study : the Ritz side
        (``ritzedu.convergence.compare_with_fem`` computes the comparison).
    ritzedu.fem.convergence.FEMConvergence : the finite-element side.

    Examples
    --------
    >>> import ritzedu as rz
    >>> from ritzedu.convergence import compare_with_fem
    >>> from ritzedu.fem.convergence import fem_convergence
    >>> ritz = rz.convergence_study("lee2002", terms=[4, 6], max_speed=10, count=11)
    >>> fem = fem_convergence("lee2002", elements=(4, 8), max_speed=10, count=11)
    >>> comparison = compare_with_fem(ritz, fem)  # no reference given: the finest mesh is one
    >>> comparison.reference_label, comparison.ritz["free-free-eb"][0].tolist()
    ('FE, 8 elements', [16, 24])
    >>> [f"{e:.4f}" for e in comparison.ritz["free-free-eb"][1][-1]]
    ['0.0053', '0.0052']
    """

    def __init__(self, model, reference, reference_label, ritz, fem):
        self.model = model
        self.reference = freeze(np.array(reference, dtype=float))
        self.reference_label = reference_label
        self.ritz = {b: freeze(np.array(d), np.array(e, dtype=float)) for b, (d, e) in ritz.items()}
        self.fem = freeze(np.array(fem[0]), np.array(fem[1], dtype=float))

    def _title(self):
        return f"Ritz series and finite elements: {self.model} against {self.reference_label}"

    def _columns(self):
        return ["model", "dof"] + [f"rel. error {j + 1}" for j in range(self.reference.size)]

    def _rows(self):
        rows = []
        for b, (dofs, err) in self.ritz.items():
            rows += [[f"Ritz: {b}", int(d)] + [float(v) for v in e] for d, e in zip(dofs, err)]
        rows += [["Timoshenko FE", int(d)] + [float(v) for v in e] for d, e in zip(*self.fem)]
        return rows

    def _data(self):
        return {"model": self.model, "reference": self.reference, "reference_label": self.reference_label,
                "ritz": {b: {"dofs": d, "relative_errors": e} for b, (d, e) in self.ritz.items()},
                "fem": {"dofs": self.fem[0], "relative_errors": self.fem[1]}}

    def _plot(self, ax, **kwargs):
        from .._validate import plot_critical
        from ..plotting.fem import plot_error_against_dofs

        return plot_error_against_dofs(self, ax=ax, **plot_critical(kwargs, self.reference.size, None))


def compare_with_fem(convergence, fem, dofs_per_term: int = 4) -> ErrorComparison:
    """The errors of ``convergence`` (a rezoning study) and ``fem`` (an FE refinement) against one reference."""
    if convergence.reference is not None:
        ref, label = convergence.reference, convergence.reference_label or "reference"
        ritz = {b: convergence.errors(b) for b in convergence.bases}
        fem_rows = slice(None)
    else:
        ref, label = fem.speeds[-1], f"FE, {fem.elements[-1]} elements"
        cols = match_speeds(convergence.columns, ref, fem.tolerance)
        ritz = {}
        for b in convergence.bases:
            s = np.where(cols >= 0, convergence.speeds[b][:, np.maximum(cols, 0)], np.nan)
            ritz[b] = np.abs(s - ref) / np.abs(ref)
        fem_rows = slice(None, -1)
    dofs = dofs_per_term * np.asarray(convergence.terms)
    return ErrorComparison(convergence.rotor.name, ref, label, {b: (dofs, e) for b, e in ritz.items()},
                           (fem.dofs[fem_rows], fem.errors(ref)[fem_rows]))
