"""Stability plots: growth rates against speed, and the stability map (theory: docs/theory/stability.md)."""

from __future__ import annotations

import numpy as np

from .campbell import WHIRL_COLORS
from . import _arguments as _a

__all__ = ["plot_stability", "plot_stability_map"]


@_a.checked(result=_a.result("ritzedu.analysis.stability:StabilityResult", "rz.stability"))
def plot_stability(result, ax=None, branches=None, max_frequency=None):
    """Re(lambda) of the tracked branches of a :class:`~ritzedu.analysis.StabilityResult`
    against speed, coloured by whirl; the onset speed is marked. Returns ``ax``.

    Only branches whose frequency stays below ``max_frequency`` (default: all) are drawn.

    Parameters
    ----------
    result : StabilityResult
        The stability analysis (:func:`~ritzedu.stability`).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (default: a new figure).
    branches : sequence of int, optional
        0-based branches to draw (default all below ``max_frequency``).
    max_frequency : float, optional
        Highest frequency of a branch drawn (dimensionless).

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 4))
    camp = result.campbell
    speeds, growth = camp.speeds, result.growth_rates
    ks = range(camp.n_branches) if branches is None else branches
    seen = set()
    for k in ks:
        if max_frequency is not None and np.min(camp.frequencies[:, k]) > max_frequency:
            continue
        whirl = camp.branch_whirl(k)
        ax.plot(speeds, growth[:, k], color=WHIRL_COLORS[whirl], lw=1.2,
                label=whirl if whirl not in seen else None)
        seen.add(whirl)
    ax.axhline(0.0, color="k", lw=0.8)
    if result.onset is not None:
        ax.axvline(result.onset_speed, color="k", ls="--", lw=1,
                   label=f"onset {result.onset_speed:.4g} ({result.whirl})")
    ax.set_xlim(speeds[0], speeds[-1])
    ax.set_xlabel(r"spin speed $\Omega$ (dimensionless)")
    ax.set_ylabel(r"growth rate Re$(\lambda)$ (dimensionless)")
    ax.set_title(f"Stability: {result.system.rotor.name} ({result.system.label})")
    ax.legend(loc="best", fontsize="small")
    ax.grid(alpha=0.3)
    return ax


@_a.checked(smap=_a.result("ritzedu.analysis.stability:StabilityMap", "rz.stability_map"))
def plot_stability_map(smap, ax=None, cmap="RdBu_r", label=None):
    """The growth rate max Re(lambda) of a :class:`~ritzedu.analysis.StabilityMap` over
    (speed, parameter), diverging about zero, with the boundary Re = 0 and the onset speeds.
    ``label``: the parameter's name on the axis and in the title (default: its path, e.g. a swept q
    shows as its fields, "bearings[*].kyz, bearings[*].kzy (x -1)").

    Parameters
    ----------
    smap : StabilityMap
        The map (:func:`~ritzedu.stability_map`).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (default: a new figure).
    cmap : str, default "RdBu_r"
        A matplotlib colormap name (diverging: growth red, decay blue).
    label : str, optional
        The parameter's name on the axis and in the title.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    import matplotlib.pyplot as plt
    from matplotlib.colors import TwoSlopeNorm

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 5))
    z = smap.max_real
    span = float(np.nanmax(np.abs(z))) or 1.0
    norm = TwoSlopeNorm(vcenter=0.0, vmin=min(-1e-12, float(z.min()), -span * 1e-3),
                        vmax=max(1e-12, float(z.max()), span * 1e-3))
    mesh = ax.pcolormesh(smap.speeds, smap.values, z, cmap=cmap, norm=norm, shading="auto")
    ax.figure.colorbar(mesh, ax=ax, label=r"max Re$(\lambda)$")
    if smap.values.size > 1 and smap.speeds.size > 1:
        ax.contour(smap.speeds, smap.values, smap.stable.astype(float), levels=[0.5], colors="k",
                   linewidths=1.2)
    found = ~np.isnan(smap.onset_speeds)
    ax.plot(smap.onset_speeds[found], smap.values[found], "ko", ms=3, label="onset speed")
    ax.set_xlabel(r"spin speed $\Omega$ (dimensionless)")
    ax.set_ylabel(label or smap.parameter)
    ax.set_title(f"Stability map: {label or smap.label} (red: unstable)")
    if found.any():
        ax.legend(loc="best", fontsize="small")
    return ax
