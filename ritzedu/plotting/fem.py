"""Finite-element convergence plots, alone or on one plot with the Ritz families' rezoning errors."""

from __future__ import annotations

import numpy as np

from . import _arguments as _a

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


@_a.checked()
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


@_a.checked()
def plot_error_against_dofs(comparison, ax=None, critical=None):
    """Draw an :class:`~ritzedu.convergence.compare.ErrorComparison` (from
    :func:`ritzedu.convergence.compare_with_fem`): each Ritz family and the FE model,
    relative error against degrees of freedom on log-log axes; returns ``ax``."""
    ax = _axes(ax)
    markers = "osd^v<>ph*"
    for i, (b, (dofs, err)) in enumerate(comparison.ritz.items()):
        ax.loglog(dofs, _largest(err, critical), marker=markers[i % len(markers)], label=f"Ritz: {b}")
    dofs, err = comparison.fem
    ax.loglog(dofs, _largest(err, critical), marker="s", color="k", ls="--", label="Timoshenko FE")
    return _finish(ax, comparison._title(), critical)
