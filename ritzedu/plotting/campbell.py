"""The critical speed map (the paper's Fig. 3): Campbell diagram with the nX lines."""

from __future__ import annotations

import numpy as np

from ..errors import AnalysisError
from . import _arguments as _a

__all__ = ["plot_campbell", "WHIRL_COLORS"]

WHIRL_COLORS = {"forward": "tab:red", "backward": "tab:blue", "mixed": "tab:gray"}


@_a.checked(result=_a.result("ritzedu.analysis.campbell:CampbellResult", "rz.campbell"))
def plot_campbell(result, ax=None, orders=(1,), max_frequency=None, branches=None, critical=True,
                  units="dimensionless"):
    """Draw a :class:`~ritzedu.analysis.CampbellResult` on ``ax`` (created if None); returns ``ax``.

    Branches are coloured by their dominant whirl (red forward, blue backward,
    grey mixed); the lines frequency = order * speed are dashed; critical speeds
    are marked when ``critical``. ``units="rpm"`` (speed) with Hz (frequency)
    needs the rotor's scales. Only branches below ``max_frequency`` (default 1.1
    times the largest nX line) are drawn.

    Parameters
    ----------
    result : CampbellResult
        The tracked branches (:func:`~ritzedu.campbell`).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (default: a new figure).
    orders : sequence of int, default (1,)
        Orders n of the lines frequency = n speed, each >= 1.
    max_frequency : float, optional
        Highest frequency drawn (dimensionless, or in Hz with ``units="rpm"``).
    branches : sequence of int, optional
        0-based branches to draw (default all below ``max_frequency``).
    critical : bool, default True
        Mark the critical speeds.
    units : str, default "dimensionless"
        ``"dimensionless"`` or ``"rpm"`` (speed in rpm, frequency in Hz).

    Returns
    -------
    matplotlib.axes.Axes
        The axes, speed across and whirl frequency up.

    Examples
    --------
    >>> import ritzedu as rz
    >>> from ritzedu.plotting import plot_campbell
    >>> ax = plot_campbell(rz.campbell("lee2002", max_speed=10, count=11, terms=4), branches=range(4))
    >>> print(ax.get_xlabel())
    spin speed $\\Omega$ (dimensionless)
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 5))
    speeds = result.speeds
    freqs = result.frequencies
    sx, sy, xlabel, ylabel = 1.0, 1.0, r"spin speed $\Omega$ (dimensionless)", "whirl frequency (dimensionless)"
    if units == "rpm":
        scales = result.system.rotor.scales
        if scales is None:
            raise AnalysisError("units = 'rpm': this rotor has no scales (tau); plot in dimensionless units")
        sx, sy = scales.rpm(1.0), scales.hz(1.0)
        xlabel, ylabel = "spin speed (rpm)", "whirl frequency (Hz)"
    elif units != "dimensionless":
        raise AnalysisError(f"units = {units!r}: expected 'dimensionless' or 'rpm'")
    top = max_frequency if max_frequency is not None else 1.1 * max(orders) * speeds[-1]
    ks = range(result.n_branches) if branches is None else branches
    seen = set()
    for k in ks:
        if np.min(freqs[:, k]) > top:
            continue
        whirl = result.branch_whirl(k)
        label = whirl if whirl not in seen else None
        seen.add(whirl)
        ax.plot(speeds * sx, freqs[:, k] * sy, color=WHIRL_COLORS[whirl], lw=1.5, label=label)
    for order in orders:
        ax.plot(speeds * sx, order * speeds * sy, "k--", lw=1, label=f"{order}X")
    if critical:
        cs = result.critical_speeds(orders=orders)
        if len(cs):
            ax.plot([c.speed * sx for c in cs], [c.frequency * sy for c in cs], "ko", mfc="none", ms=7,
                    label="critical speeds")
    ax.set_xlim(speeds[0] * sx, speeds[-1] * sx)
    ax.set_ylim(0, top * sy)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(f"Critical speed map: {result.system.rotor.name} ({result.system.label})")
    ax.legend(loc="upper left", fontsize="small")
    ax.grid(alpha=0.3)
    return ax
