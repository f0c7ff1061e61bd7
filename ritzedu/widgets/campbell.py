"""The Campbell explorer: bearings, number of terms and basis family against the Fig. 3 map.

Sliders for the direct stiffness and damping coefficients the rotor's bearing
model declares (for ``linear``: k_yy, k_zz, c_yy, c_zz; dimensionless; theory:
docs/theory/scaling.md), the number of terms N (Eq. 7) and a basis-family dropdown filled
from the ``ritzedu.bases`` registry. On every change the branches, the 1X line,
the critical-speed markers and the critical-speed table are updated in place.
The curves come from a modal reduction, the table from the full Ritz model
(see :mod:`ritzedu.analysis.reduced`).
"""

from __future__ import annotations

import numpy as np
import ipywidgets as W

from .base import Explorer
from ..results import DEFAULT_BASIS, DEFAULT_TERMS
from .fast_campbell import sweep

__all__ = ["CampbellExplorer", "campbell_explorer"]


def _slider(param, value):
    """A slider for a declared bearing parameter: log scale for stiffness, linear for damping."""
    label = f"{param.name[0]}_{param.name[1:]}" if len(param.name) == 3 else param.name
    style = {"description_width": "4em"}
    common = dict(description=label, continuous_update=False, readout_format=".4g", style=style,
                  layout=W.Layout(width="30em"))
    if param.kind == "stiffness":
        top = max(4.0, np.ceil(np.log10(max(value, 1.0))) + 1.0)
        return W.FloatLogSlider(value=max(value, 1.0), base=10, min=0.0, max=top, step=0.01, **common)
    top = float(max(20.0, 4.0 * value))
    return W.FloatSlider(value=value, min=0.0, max=top, step=top / 400, **common)


class CampbellExplorer(Explorer):
    """Interactive critical speed map (Fig. 3) and Table 1 of a rotor.

    Parameters
    ----------
    rotor : Rotor or str, optional
        The rotor, or the name of a bundled example (default ``"lee2002"``).
    basis : str, optional
        A registered basis-family name (the basis control's starting value).
    terms : int, optional
        The series size N, >= 1 (the terms control's starting value).
    max_speed, count : float, int, optional
        The dimensionless speed grid ``linspace(0, max_speed, count)``: max_speed > 0, count >= 2.
    bearings : sequence of int or None, optional
        Indices of the bearings the sliders act on (default: every bearing with the first
        bearing's model). A slider at its starting value leaves each bearing's own value untouched.
    **kwargs
        ``figsize`` and ``dpi`` of :class:`Explorer`.

    Attributes
    ----------
    rotor, system : Rotor, RitzSystem
        The current model (the sliders applied) and its assembled system.
    result : CampbellSweep
        The current sweep of the whirl frequencies over the speed grid.
    critical : CriticalSpeeds
        The current critical speeds (:class:`~ritzedu.analysis.CriticalSpeeds`).
    lines, line_1x, markers : matplotlib artists
        The branch ``Line2D`` s, the synchronous line and the critical-speed markers.
    table : ipywidgets.HTML
        The table of the critical speeds under the picture.
    """

    title = "Campbell explorer: critical speed map (Fig. 3) and critical speeds (Table 1)"

    def __init__(self, rotor="lee2002", basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, max_speed=50.0, count=100,
                 bearings=None, **kwargs):
        from ..model import Rotor, load

        self.base_rotor = rotor if isinstance(rotor, Rotor) else load(rotor)
        self.speeds = np.linspace(0.0, float(max_speed), int(count))
        self.top = 1.1 * float(max_speed)
        self._basis, self._terms = basis, int(terms)
        chosen = list(range(len(self.base_rotor.bearings)) if bearings is None else bearings)
        models = [self.base_rotor.bearings[i].model for i in chosen]
        self.bearing_indices = [i for i, model in zip(chosen, models) if model == models[0]]
        self.table = W.HTML()
        super().__init__(**kwargs)

    # -- controls ------------------------------------------------------------------------
    def _bearing_parameters(self):
        if not self.bearing_indices:
            return []
        first = self.base_rotor.bearings[self.bearing_indices[0]]
        return [p for p in first.model_class().parameters
                if p.kind in ("stiffness", "damping") and p.minimum is not None]

    def families(self):
        """Registered basis families that can serve this rotor's end conditions (broken plugins skipped).

        Returns
        -------
        list of str
            Names of :func:`ritzedu.bases.available` whose family supports the rotor's end conditions
            in both planes, for both fields (the basis control's options).
        """
        from ..bases import available, get_family
        from ..errors import RegistryError

        names = []
        planes = [self.base_rotor.supports.plane(p) for p in ("y", "z")]
        for name in available():
            try:
                family = get_family(name)
            except RegistryError:
                continue
            if all(family.supports(f, left, right) for f in ("displacement", "rotation") for left, right in planes):
                names.append(name)
        return names

    def make_controls(self):
        controls = {}
        first = self.base_rotor.bearings[self.bearing_indices[0]] if self.bearing_indices else None
        self.initial = {}
        for p in self._bearing_parameters():
            controls[p.name] = _slider(p, first.params[p.name])
            self.initial[p.name] = controls[p.name].value
        controls["terms"] = W.IntSlider(value=self._terms, min=3, max=max(20, self._terms), description="N",
                                        continuous_update=False, style={"description_width": "4em"})
        families = self.families()
        if self._basis not in families:
            raise ValueError(f"basis = {self._basis!r}: expected a registered family that serves this rotor's "
                             f"end conditions: {', '.join(families) or 'none'}")
        controls["basis"] = W.Dropdown(options=families, value=self._basis, description="basis",
                                       style={"description_width": "4em"})
        return controls

    def extra_views(self):
        return [self.table]

    def dynamic_artists(self):
        return [*self.lines, self.line_1x, self.markers, self.heading]

    # -- figure -----------------------------------------------------------------------------
    def make_figure(self):
        from matplotlib.lines import Line2D

        from ..plotting.campbell import WHIRL_COLORS

        self.colors = WHIRL_COLORS
        ax = self.ax = self.figure.add_subplot()
        self.lines = []
        (self.line_1x,) = ax.plot(self.speeds, self.speeds, "k--", lw=1)
        (self.markers,) = ax.plot([], [], "ko", mfc="none", ms=7)
        ax.set_xlim(self.speeds[0], self.speeds[-1])
        ax.set_ylim(0.0, self.top)
        ax.set_xlabel(r"spin speed $\Omega$ (dimensionless)")
        ax.set_ylabel("whirl frequency (dimensionless)")
        ax.grid(alpha=0.3)
        handles = [Line2D([], [], color=c, label=w) for w, c in WHIRL_COLORS.items()]
        handles += [Line2D([], [], color="k", ls="--", label="1X"),
                    Line2D([], [], color="k", marker="o", mfc="none", ls="", label="critical speeds")]
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
        self.heading = ax.set_title("placeholder for the layout", fontsize="medium")
        self.figure.tight_layout()

    # -- update ----------------------------------------------------------------------------------
    def current_rotor(self, values):
        """The base rotor with every slider that left its starting value applied.

        Parameters
        ----------
        values : dict
            The control values (:meth:`~Explorer.values`); the bearing sliders' entries are dimensionless
            stiffnesses and dampings (k L^3/(E I), c L^3/(tau E I)).

        Returns
        -------
        ritzedu.Rotor
            ``base_rotor`` itself when no slider moved, else a copy whose bearings (those the explorer
            edits) carry the changed coefficients.
        """
        rotor = self.base_rotor
        changed = {p: values[p] for p in self.initial if values[p] != self.initial[p]}
        if changed:
            for i in self.bearing_indices:
                rotor = rotor.with_bearing(i, **changed)
        return rotor

    def compute(self, values):
        from ..assembly import assemble

        self.rotor = self.current_rotor(values)
        self.system = assemble(self.rotor, values["basis"], values["terms"])
        self.result = sweep(self.system, self.speeds, self.top)

    @property
    def critical(self):
        return self.result.critical

    def draw(self):
        res = self.result
        while len(self.lines) < len(res.plotted):
            (line,) = self.ax.plot([], [], lw=1.5, animated=True)
            self.lines.append(line)
        for line, k in zip(self.lines, res.plotted):
            line.set_data(res.speeds, res.frequencies[:, k])
            line.set_color(self.colors[res.whirl[k]])
            line.set_visible(True)
        for line in self.lines[len(res.plotted):]:
            line.set_data([], [])
            line.set_visible(False)
        self.line_1x.set_data(res.speeds, res.speeds)
        self.markers.set_data(res.critical.speeds, [c.frequency for c in res.critical])
        self.heading.set_text(f"{self.rotor.name}: {self.system.label} "
                              f"(curves from {res.reduced.m} reduced modes)")
        self.table.value = res.critical._repr_html_()


def campbell_explorer(rotor="lee2002", **kwargs) -> CampbellExplorer:
    """A :class:`CampbellExplorer` for ``rotor`` (display it as the last expression of a cell).

    Parameters
    ----------
    rotor : Rotor, str or path-like, default "lee2002"
        The model of the Campbell diagram (the paper's Fig. 3) with the critical speeds of Table 1.
    **kwargs
        basis, terms, max_speed, count, bearings: the Campbell diagram's grid and the bearing sliders.

    Returns
    -------
    CampbellExplorer
        Sliders and figure, live in JupyterLab (a static figure of its default state in the book).
    """
    return CampbellExplorer(rotor, **kwargs)
