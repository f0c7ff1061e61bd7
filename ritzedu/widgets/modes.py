"""The mode and whirl viewer: a, b, theta along x (Figs. 6-8) and orbits at chosen stations.

Controls: spin speed Omega, mode number (1 = lowest whirl frequency at that
speed, as in :func:`ritzedu.modal`), the stations whose orbits are drawn
(text, e.g. ``"0, 0.5, 1"``). Each mode is normalised so that its largest
semi-major axis on the shaft is a = 1 (theory: docs/theory/whirl.md; see
:mod:`ritzedu.analysis.modes`): a, b (> 0 forward whirl) and the tilt theta of
the major axis along x (Eq. 30), and the orbit (v, w) of the cross-section over
one period at each station (a dot marks t = 0).
"""

from __future__ import annotations

import numpy as np
import ipywidgets as W

from .base import Explorer
from ..results import DEFAULT_BASIS, DEFAULT_TERMS
from .common import float_slider, lines_for, parse_stations, slider_style

__all__ = ["ModeExplorer", "mode_explorer"]


class ModeExplorer(Explorer):
    """Interactive mode functions and whirl ellipses of a rotor.

    Parameters
    ----------
    rotor : Rotor, RitzSystem or str, optional
        The rotor, its assembled system, or a bundled example's name (default ``"lee2002"``).
    basis, terms : str, int, optional
        The Ritz basis and series size N >= 1 (ignored when a RitzSystem is given).
    speed, max_speed : float, optional
        The starting spin speed and the top of the speed slider (dimensionless, >= 0).
    mode, modes : int, optional
        The starting mode number (1-based) and how many modes the selector offers, >= 1.
    stations : str or sequence of float, optional
        The starting orbit stations, x in [0, 1] (text such as ``"0, 0.5, 1"`` or numbers).
    points : int, optional
        The number of x points along the shaft, >= 2.
    **kwargs
        ``figsize`` and ``dpi`` of :class:`Explorer`.

    Attributes
    ----------
    system : RitzSystem
        The assembled system the explorer analyses.
    shape : ModeShape
        The current :class:`~ritzedu.analysis.modes.ModeShape`.
    x, stations : ndarray
        The x points of the a, b, theta curves, shape (points,), and the orbit stations, shape (k,).
    line_a, line_b, line_theta : matplotlib.lines.Line2D
        The curves of the mode functions.
    orbit_lines, orbit_dots : list of matplotlib.lines.Line2D
        The whirl ellipse and its marker, one per station.
    """

    title = "Mode and whirl viewer: whirl ellipses a, b, theta along x (Figs. 6-8) and orbits"

    def __init__(self, rotor="lee2002", basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, speed=4.0, max_speed=50.0, mode=1,
                 modes=12, stations="0, 0.5, 0.75, 1", points=101, **kwargs):
        from ..analysis.modal import as_system

        self.system = as_system(rotor, basis, terms)
        self.x = np.linspace(0.0, 1.0, int(points))
        self._start = dict(speed=float(speed), max_speed=float(max_speed), mode=int(mode), modes=int(modes),
                           stations=stations if isinstance(stations, str) else ", ".join(f"{s:g}" for s in stations))
        kwargs.setdefault("figsize", (9.0, 5.5))
        super().__init__(**kwargs)

    def make_controls(self):
        s = self._start
        return {
            "speed": float_slider("spin speed \u03a9", s["speed"], 0.0, s["max_speed"], s["max_speed"] / 500),
            "mode": W.IntSlider(value=s["mode"], min=1, max=s["modes"], description="mode",
                                continuous_update=False, style=slider_style),
            "stations": W.Text(value=s["stations"], description="orbit stations", continuous_update=False,
                               style=slider_style),
        }

    def make_figure(self):
        fig = self.figure
        grid = fig.add_gridspec(3, 2, width_ratios=[1.7, 1.0])
        self.ax_a = fig.add_subplot(grid[0, 0])
        self.ax_b = fig.add_subplot(grid[1, 0], sharex=self.ax_a)
        self.ax_theta = fig.add_subplot(grid[2, 0], sharex=self.ax_a)
        self.ax_orbit = fig.add_subplot(grid[:, 1])
        style = dict(color="tab:red", lw=1.6, animated=True)
        (self.line_a,) = self.ax_a.plot([], [], **style)
        (self.line_b,) = self.ax_b.plot([], [], **style)
        (self.line_theta,) = self.ax_theta.plot([], [], **style)
        (self.station_marks,) = self.ax_a.plot([], [], "ko", ms=4, animated=True)
        self.ax_a.set(ylim=(0.0, 1.1), ylabel="a")
        self.ax_b.set(ylim=(-1.1, 1.1), ylabel="b (> 0 forward)")
        self.ax_b.axhline(0.0, color="k", lw=0.6)
        self.ax_theta.set(ylim=(-95.0, 95.0), ylabel="\u03b8 (deg)", xlabel="x = X/L", xlim=(0.0, 1.0))
        rotor = self.system.rotor
        for ax in (self.ax_a, self.ax_b, self.ax_theta):
            ax.grid(alpha=0.3)
            for b in rotor.bearings:
                ax.axvline(b.x, color="0.5", lw=0.8, ls=":")
            for d in rotor.disks:
                ax.axvline(d.x, color="0.3", lw=1.2, alpha=0.4)
        self.ax_orbit.set(xlim=(-1.1, 1.1), ylim=(-1.1, 1.1), xlabel="v (Y)", ylabel="w (Z)", aspect="equal",
                          title="orbits (dot: t = 0)")
        self.ax_orbit.grid(alpha=0.3)
        self.orbit_lines, self.orbit_dots = [], []
        self.heading = self.ax_a.set_title("placeholder", fontsize="medium")
        fig.tight_layout()

    def dynamic_artists(self):
        return [self.line_a, self.line_b, self.line_theta, self.station_marks, self.heading,
                *self.orbit_lines, *self.orbit_dots]

    def compute(self, values):
        from ..analysis.modes import mode_shape

        self.stations = parse_stations(values["stations"])
        self.shape = mode_shape(self.system, values["speed"], values["mode"] - 1, x=self.x)
        self.orbits = self.shape.orbit(self.stations)

    def draw(self):
        shape = self.shape
        colour = {"forward": "tab:red", "backward": "tab:blue"}.get(shape.whirl, "tab:gray")
        for line, y in ((self.line_a, shape.a), (self.line_b, shape.b), (self.line_theta, shape.theta_deg)):
            line.set_data(self.x, y)
            line.set_color(colour)
        a_st, _, _ = shape.ellipse_at(self.stations)
        self.station_marks.set_data(self.stations, a_st)
        k = self.stations.size
        before = len(self.orbit_lines)
        lines = lines_for(self.ax_orbit, self.orbit_lines, k, lw=1.2)
        dots = lines_for(self.ax_orbit, self.orbit_dots, k, marker="o", ms=4, ls="")
        if len(self.orbit_lines) != before:
            self._background = None  # new artists must be marked animated before the static part is cached
        y, z = self.orbits
        for i, (line, dot) in enumerate(zip(lines, dots)):
            line.set_data(y[i], z[i])
            line.set_color(f"C{i}")
            line.set_label(f"x = {self.stations[i]:g}")
            dot.set_data(y[i, :1], z[i, :1])
            dot.set_color(f"C{i}")
        self.heading.set_text(f"mode {shape.mode + 1} at \u03a9 = {shape.speed:.4g}: frequency "
                              f"{shape.frequency:.4g}, {shape.whirl} whirl")


def mode_explorer(rotor="lee2002", **kwargs) -> ModeExplorer:
    """A :class:`ModeExplorer` for ``rotor`` (display it as the last expression of a cell).

    Parameters
    ----------
    rotor : Rotor, str or path-like, default "lee2002"
        The model of whirl ellipses along x and orbits (the paper's Figs. 6-8).
    **kwargs
        basis, terms, speed, max_speed, mode, modes, stations, points: the mode and where its orbits are drawn.

    Returns
    -------
    ModeExplorer
        Sliders and figure, live in JupyterLab (a static figure of its default state in the book).
    """
    return ModeExplorer(rotor, **kwargs)
