"""The unbalance explorer: steady unbalance response (Eqs. 31-38, Fig. 9) against speed.

Controls: the damping scale (the factor on C; 0.01 is the paper's 1 % case),
the axial position of the unbalance, and the station x at which the response is
shown. The magnitude and phase of v and w at x (theory: docs/theory/unbalance.md;
phases against the same component of the unbalance force, lag negative) are drawn
against the spin speed, and the refined peaks of |v| are listed with their API 684
amplification factors. The unbalance keeps the amplitude m eps of the rotor's first
disk (eccentricity ``eccentricity``) wherever it is placed; the response is the
adaptive sweep of :func:`ritzedu.response.unbalance_response` over [0, max_speed]
(direct route, Eq. 37, on the full Ritz model), so even the 1 % damping peaks,
about 1.5e-4 wide, are drawn to their refined maxima.
"""

from __future__ import annotations

import numpy as np
import ipywidgets as W

from .base import Explorer
from .common import float_slider, set_limits

__all__ = ["UnbalanceExplorer", "unbalance_explorer"]


class UnbalanceExplorer(Explorer):
    """Interactive unbalance response of a rotor (the paper's Fig. 9).

    Parameters
    ----------
    rotor : Rotor, RitzSystem or str, optional
        The rotor, its assembled system, or a bundled example's name (default ``"lee2002"``).
    basis, terms : str, int, optional
        The Ritz basis and series size N >= 1 (ignored when a RitzSystem is given).
    max_speed, count : float, int, optional
        The adaptive sweep over [0, max_speed] (dimensionless, > 0) on a coarse grid of ``count``
        speeds (>= 2).
    damping_scale, position, at : float, optional
        The controls' starting values: the factor on every damping (> 0), the unbalance's x in
        [0, 1] (default the first disk's) and the station shown (default x = 1).
    eccentricity, mass_ratio : float, optional
        The unbalance's eps (scaled by L, > 0) and its mass ratio m (default mu of the first disk).
    **kwargs
        ``figsize`` and ``dpi`` of :class:`Explorer`.

    Attributes
    ----------
    system : RitzSystem
        The nominal system (damping scale 1).
    response : UnbalanceResponse
        The current :class:`~ritzedu.response.UnbalanceResponse`.
    speeds : ndarray
        The speeds of the current response (chosen by the adaptive sweep), dimensionless.
    lines : dict
        ``("v" or "w", "magnitude", "phase" or "peaks") -> Line2D``.
    peaks : ndarray
        The speeds of the refined peaks of abs(v) at x.
    table : ipywidgets.HTML
        The table listing the peaks.
    """

    title = "Unbalance explorer: magnitude and phase of v and w at x against speed (Fig. 9)"

    def __init__(self, rotor="lee2002", basis="free-free-eb", terms=10, max_speed=50.0, count=201,
                 damping_scale=1.0, position=None, at=1.0, eccentricity=1e-3, mass_ratio=None, **kwargs):
        from ..analysis.modal import as_system

        self.system = as_system(rotor, basis, terms)
        disks = self.system.rotor.disks
        if mass_ratio is None and not disks:
            raise ValueError("the rotor has no disk: give the unbalance's mass_ratio")
        self.mass_ratio = float(mass_ratio if mass_ratio is not None else disks[0].mass_ratio)
        self.eccentricity = float(eccentricity)
        self.max_speed, self.count = float(max_speed), int(count)
        self.speeds = np.linspace(0.0, self.max_speed, self.count)
        x0 = float(position if position is not None else (disks[0].x if disks else 1.0))
        self._start = dict(damping_scale=float(damping_scale), position=x0, at=float(at))
        self.table = W.HTML()
        kwargs.setdefault("figsize", (9.0, 5.5))
        super().__init__(**kwargs)

    def make_controls(self):
        s = self._start
        return {
            "damping_scale": float_slider("damping scale", s["damping_scale"], -3.0, 1.0, 0.05, log=True),
            "position": float_slider("unbalance at x", s["position"], 0.0, 1.0, 0.01),
            "at": float_slider("response at x", s["at"], 0.0, 1.0, 0.01),
        }

    def extra_views(self):
        return [self.table]

    def make_figure(self):
        axes = self.figure.subplots(2, 2, sharex=True)
        self.axes = axes
        self.lines = {}
        for col, name in enumerate(("v", "w")):
            (self.lines[name, "magnitude"],) = axes[0, col].plot([], [], color="tab:red", animated=True)
            (self.lines[name, "phase"],) = axes[1, col].plot([], [], color="tab:red", animated=True)
            (self.lines[name, "peaks"],) = axes[0, col].plot([], [], "o", ms=4, mfc="none", color="k",
                                                            animated=True)
            axes[0, col].set(yscale="log", ylabel=f"|{name}|", xlim=(self.speeds[0], self.speeds[-1]))
            axes[1, col].set(ylabel=f"phase of {name} (deg)", ylim=(-185.0, 185.0),
                             xlabel="spin speed \u03a9 (dimensionless)", yticks=[-180, -90, 0, 90, 180])
            for ax in axes[:, col]:
                ax.grid(alpha=0.3)
        self.heading = self.figure.suptitle("placeholder", fontsize="medium")
        self.figure.tight_layout()

    def dynamic_artists(self):
        return [*self.lines.values(), self.heading]

    def compute(self, values):
        from ..response import Unbalance, unbalance_response

        self.unbalance = Unbalance(values["position"], self.mass_ratio, self.eccentricity)
        self.at = values["at"]
        self.response = unbalance_response(self.system, (0.0, self.max_speed), unbalances=(self.unbalance,),
                                           damping_scale=values["damping_scale"], at=self.at, coarse=self.count)
        self.speeds = self.response.speeds
        self.peaks = np.array([p.speed for p in self.response.peaks["v"]])

    def draw(self):
        r, x = self.response, self.at
        top = []
        for col, name in enumerate(("v", "w")):
            m = r.magnitude(x, name)
            self.lines[name, "magnitude"].set_data(r.speeds, m)
            self.lines[name, "phase"].set_data(r.speeds, r.phase_deg(x, name))
            self.lines[name, "peaks"].set_data([p.speed for p in r.peaks[name]], [p.magnitude for p in r.peaks[name]])
            top.append(m[r.speeds > 0])
        m = np.concatenate(top)
        m = m[m > 0]
        if m.size:
            for col in range(2):
                set_limits(self, self.axes[0, col], ylim=(m.min() / 3.0, m.max() * 3.0))
        self.heading.set_text(f"unbalance at x = {self.unbalance.x:.3g}, response at x = {x:.3g}, "
                              f"damping x {r.damping_scale:.3g}")
        rows = "".join(f"<tr><td>{i + 1}</td><td>{p.speed:.4g}</td><td>{p.magnitude:.4g}</td>"
                       f"<td>{_number(p.amplification_factor)}</td></tr>" for i, p in enumerate(r.peaks["v"]))
        self.table.value = ("<table><caption>refined peaks of |v| at x = " + f"{x:.3g}</caption>"
                            "<tr><th>#</th><th>speed</th><th>|v|</th><th>AF (half-power)</th></tr>" + rows
                            + "</table>")


def _number(value):
    return "-" if value is None else f"{value:.4g}"


def unbalance_explorer(rotor="lee2002", **kwargs) -> UnbalanceExplorer:
    """An :class:`UnbalanceExplorer` for ``rotor`` (display it as the last expression of a cell).

    Parameters
    ----------
    rotor : Rotor, str or path-like, default "lee2002"
        The model of the unbalance response (the paper's Fig. 9).
    **kwargs
        basis, terms, max_speed, count, damping_scale, position, at, eccentricity, mass_ratio: the sweep and the unbalance.

    Returns
    -------
    UnbalanceExplorer
        Sliders and figure, live in JupyterLab (a static figure of its default state in the book).
    """
    return UnbalanceExplorer(rotor, **kwargs)
