"""Finite-element convergence plots, alone or on one plot with the Ritz families' rezoning errors."""

from __future__ import annotations

import numpy as np

__all__ = ["plot_fem_convergence", "plot_error_against_dofs"]


def _largest(err, critical):
    """Largest error over the critical speeds (or that of critical speed ``critical``, 1-based), per row."""
    err = np.asarray(err, dtype=float)
    if critical is not None:
        err = err[:, [int(critical) - 1]]
    y = np.where(np.isnan(err), -1.0, err).max(axis=1)
    # a row without any match has no error to show; an exact hit is drawn at round-off level
    return np.where(y < 0, np.nan, np.maximum(y, 1e-16))


def _plain_log_ticks(axis):
    """Plain numbers (20, 30, 100), not 2x10^1, on a logarithmic axis."""
    from matplotlib.ticker import FuncFormatter

    plain = FuncFormatter(lambda value, _: f"{value:g}")
    axis.set_major_formatter(plain)
    axis.set_minor_formatter(plain)


def _finish(ax, title, critical):
    _plain_log_ticks(ax.xaxis)
    which = "all critical speeds (largest error)" if critical is None else f"critical speed {critical}"
    ax.set_xlabel("degrees of freedom (size of q)")
    ax.set_ylabel(f"relative error, {which}")
    ax.set_title(title)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize="small")
    return ax


def _axes(ax):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(7, 5))
    return ax


def plot_fem_convergence(result, ax=None, critical=None, kind="error"):
    """Draw a :class:`~ritzedu.fem.convergence.FEMConvergence` on ``ax``; returns ``ax``.

    ``kind="error"``: relative error of the critical speeds against the number of
    degrees of freedom on log-log axes (against the study's reference, or its
    finest mesh, which is then left out). ``kind="speed"``: the critical speeds.
    """
    ax = _axes(ax)
    if kind == "speed":
        for j in range(result.n_critical):
            ax.plot(result.dofs, result.speeds[:, j], marker="o", label=f"critical speed {j + 1}")
        ax.set_xscale("log")
        _plain_log_ticks(ax.xaxis)
        ax.set_xlabel("degrees of freedom (size of q)")
        ax.set_ylabel("critical speed (dimensionless)")
        ax.set_title(f"FE mesh refinement: {result.rotor.name}")
        ax.legend(fontsize="small")
        return ax
    if kind != "error":
        raise ValueError(f"kind = {kind!r}: expected 'error' or 'speed'")
    rows = slice(None) if result.reference is not None else slice(None, -1)
    ax.loglog(result.dofs[rows], _largest(result.errors()[rows], critical), marker="s", color="k",
              label="Timoshenko FE")
    return _finish(ax, f"FE mesh refinement: {result.rotor.name} against {result.reference_label}", critical)


def plot_error_against_dofs(convergence, fem, ax=None, critical=None, dofs_per_term=4):
    """Ritz families (a rezoning ``ConvergenceResult``) and the FE model on one error-vs-dof plot.

    ``convergence`` is the result of :func:`ritzedu.analysis.convergence.convergence_study`
    (with a reference: its errors are used as they are); ``fem`` a
    :class:`~ritzedu.fem.convergence.FEMConvergence`, whose errors are taken against the
    same reference speeds. A Ritz run with N terms per series has ``dofs_per_term * N``
    coordinates (4N: v, alpha, w, beta). Without a reference in ``convergence`` both are
    measured against the FE model's finest mesh.
    """
    ax = _axes(ax)
    markers = "osd^v<>ph*"
    if convergence.reference is not None:
        ref, label = convergence.reference, convergence.reference_label or "reference"
        ritz_errors = {b: convergence.errors(b) for b in convergence.bases}
    else:  # align the Ritz columns to the finest FE mesh
        from ..fem.convergence import match_speeds

        ref, label = fem.speeds[-1], f"FE, {fem.elements[-1]} elements"
        cols = match_speeds(convergence.columns, ref, fem.tolerance)
        ritz_errors = {}
        for b in convergence.bases:
            s = np.where(cols >= 0, convergence.speeds[b][:, np.maximum(cols, 0)], np.nan)
            ritz_errors[b] = np.abs(s - ref) / np.abs(ref)
    for i, b in enumerate(convergence.bases):
        ax.loglog(dofs_per_term * np.asarray(convergence.terms), _largest(ritz_errors[b], critical),
                  marker=markers[i % len(markers)], label=f"Ritz: {b}")
    fe_err = fem.errors(ref)
    rows = slice(None) if convergence.reference is not None else slice(None, -1)
    ax.loglog(fem.dofs[rows], _largest(fe_err[rows], critical), marker="s", color="k", ls="--",
              label="Timoshenko FE")
    return _finish(ax, f"Ritz series and finite elements: {convergence.rotor.name} against {label}", critical)
