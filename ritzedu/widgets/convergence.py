"""The convergence explorer: critical speeds against the number of terms N (rezoning, Fig. 4).

Controls: the basis families compared (several may be chosen), the range
of N and the view (the critical speeds, or their relative distance from the
reference on a log axis). For each family a rezoning study (:func:`ritzedu.convergence_study`) gives
the critical speeds at each N, one column per critical speed of the reference
(dashed lines: the reference family at a large N). Studies are cached per
(family, N range), so going back to a setting is instant. A table lists, for
each family, the largest relative distance from the reference at the largest N.
"""

from __future__ import annotations

import numpy as np
import ipywidgets as W

from .base import Explorer, _one_blas_thread
from .common import lines_for, set_limits, slider_style

__all__ = ["ConvergenceExplorer", "convergence_explorer"]

_MARKERS = "osd^v<>ph*"
VIEWS = ("critical speeds", "relative difference")


class ConvergenceExplorer(Explorer):
    """Interactive rezoning study of a rotor's critical speeds.

    Parameters
    ----------
    rotor : Rotor or str, optional
        The rotor, or a bundled example's name (default ``"lee2002"``).
    bases, options : sequence of str, optional
        The families selected at the start, and those offered (default: every registered one).
    terms : (int, int), optional
        The starting (N_min, N_max), 2 <= N_min <= N_max <= max_terms.
    step, max_terms : int, optional
        The spacing of N (>= 1) and the top of the N slider.
    max_speed, count : float, int, optional
        The dimensionless speed grid searched for critical speeds (max_speed > 0, count >= 2).
    reference : tuple, sequence of float or CriticalSpeeds, optional
        ``(family, N)`` whose critical speeds define the columns and the dashed lines, or those
        critical speeds themselves.
    **kwargs
        ``figsize`` and ``dpi`` of :class:`Explorer`.

    Attributes
    ----------
    study : dict
        ``family -> ConvergenceResult`` (:class:`~ritzedu.convergence.study.ConvergenceResult`), current.
    reference_speeds : ndarray
        The critical speeds of the reference, shape (c,), dimensionless.
    lines : list of matplotlib.lines.Line2D
        One per (family, critical speed), in that order: the critical speeds against N, or (``view`` =
        "relative difference") abs(Omega_N - Omega_ref) / Omega_ref.
    table : ipywidgets.HTML
        The table of the study under the picture.
    """

    title = "Convergence explorer: critical speeds against the number of terms N (rezoning, Fig. 4)"

    def __init__(self, rotor="lee2002", bases=("free-free-eb", "piecewise-legendre"), options=None, terms=(4, 10),
                 step=2, max_terms=20, max_speed=50.0, count=51, reference=("piecewise-legendre", 12), **kwargs):
        from ..convergence.study import convergence_study
        from ..bases import available
        from ..model import Rotor, load

        self.rotor = rotor if isinstance(rotor, Rotor) else load(rotor)
        self.max_speed, self.count, self.step = float(max_speed), int(count), int(step)
        self.max_terms = int(max_terms)
        self.options = tuple(options or available())
        self._start = dict(bases=tuple(bases), terms=tuple(int(t) for t in terms))
        if isinstance(reference, tuple) and len(reference) == 2 and isinstance(reference[0], str):
            with _one_blas_thread():
                ref = convergence_study(self.rotor, bases=(reference[0],), terms=[int(reference[1])],
                                        max_speed=self.max_speed, count=self.count)
            self.reference_label = f"{reference[0]} N={int(reference[1])}"
            self.reference_speeds = ref.columns
        else:  # given critical speeds (numbers or a CriticalSpeeds)
            self.reference_label = "the given speeds"
            self.reference_speeds = np.array([getattr(c, "speed", c) for c in reference], dtype=float)
        self._cache = {}
        self.table = W.HTML()
        kwargs.setdefault("figsize", (8.5, 5.0))
        super().__init__(**kwargs)

    def make_controls(self):
        s = self._start
        return {
            "bases": W.SelectMultiple(options=self.options, value=s["bases"], description="families",
                                      rows=min(6, len(self.options)), style=slider_style),
            "terms": W.IntRangeSlider(value=s["terms"], min=2, max=self.max_terms, step=1, description="N range",
                                      continuous_update=False, style=slider_style, layout=W.Layout(width="32em")),
            "view": W.Dropdown(options=VIEWS, value=VIEWS[0], description="show", style=slider_style),
        }

    def extra_views(self):
        return [self.table]

    def make_figure(self):
        ax = self.ax = self.figure.add_subplot()
        for s in self.reference_speeds:
            ax.axhline(s, color="0.4", ls="--", lw=0.8)
        ax.set(ylim=(0.0, 1.05 * self.max_speed), xlabel="terms N per series", ylabel="critical speed (dimensionless)")
        ax.grid(alpha=0.3)
        self.lines = []
        self.reference_lines = ax.get_lines()
        self.heading = ax.set_title("placeholder", fontsize="medium")
        self.figure.tight_layout()
        self._view = VIEWS[0]

    def dynamic_artists(self):
        return [*self.lines, self.heading]

    def terms(self, values):
        """The series sizes compared: the N-range slider's span, every ``step``-th size.

        Parameters
        ----------
        values : dict
            The control values (:meth:`~Explorer.values`); ``values["terms"]`` is ``(N_min, N_max)``.

        Returns
        -------
        tuple of int
            ``N_min, N_min + step, ...`` up to ``N_max`` (at least ``(N_min,)``).
        """
        lo, hi = values["terms"]
        return tuple(range(int(lo), int(hi) + 1, self.step)) or (int(lo),)

    def compute(self, values):
        from ..convergence.study import convergence_study

        if not values["bases"]:
            raise ValueError("choose at least one basis family")
        terms = self.terms(values)
        self.study = {}
        for family in values["bases"]:
            key = (family, terms)
            if key not in self._cache:
                self._cache[key] = convergence_study(self.rotor, bases=(family,), terms=terms,
                                                     max_speed=self.max_speed, count=self.count,
                                                     reference=self.reference_speeds)
            self.study[family] = self._cache[key]

    def draw(self):
        c = self.reference_speeds.size
        before = len(self.lines)
        lines = lines_for(self.ax, self.lines, c * len(self.study), lw=1.2)
        if len(self.lines) != before:
            self._background = None
        rows = []
        for i, (family, result) in enumerate(self.study.items()):
            relative = self.values()["view"] == VIEWS[1]
            values = result.errors(family) if relative else result.speeds[family]
            for j in range(c):
                line = lines[i * c + j]
                line.set_data(result.terms, values[:, j])
                line.set(color=f"C{i}", marker=_MARKERS[j % len(_MARKERS)], ms=5)
            err = result.errors(family)[-1]
            worst = float(np.nanmax(err)) if np.any(np.isfinite(err)) else float("nan")
            rows.append(f"<tr><td>{family}</td><td>{int(result.terms[-1])}</td><td>{worst:.3g}</td>"
                        f"<td>{int(np.sum(np.isnan(result.speeds[family][-1])))}</td></tr>")
        values = self.values()
        terms = self.terms(values)
        set_limits(self, self.ax, xlim=(terms[0] - 0.5, terms[-1] + 0.5))
        if values["view"] != self._view:
            self._view = values["view"]
            relative = self._view == VIEWS[1]
            self.ax.set_yscale("log" if relative else "linear")
            self.ax.set_ylim(*((1e-7, 1.0) if relative else (0.0, 1.05 * self.max_speed)))
            self.ax.set_ylabel("|speed - reference| / reference" if relative else "critical speed (dimensionless)")
            for line in self.reference_lines:
                line.set_visible(not relative)
            self._background = None
        self.heading.set_text(f"colours: {', '.join(self.study)}; markers: critical speed; "
                              f"reference: {self.reference_label}")
        self.table.value = ("<table><caption>at the largest N: largest relative distance from "
                            f"{self.reference_label}</caption><tr><th>family</th><th>N</th>"
                            "<th>max rel. difference</th><th>missing</th></tr>" + "".join(rows) + "</table>")


def convergence_explorer(rotor="lee2002", **kwargs) -> ConvergenceExplorer:
    """A :class:`ConvergenceExplorer` for ``rotor`` (display it as the last expression of a cell).

    Parameters
    ----------
    rotor : Rotor, str or path-like, default "lee2002"
        The model of critical speeds against N (the paper's Fig. 4).
    **kwargs
        bases, options, terms, step, max_terms, max_speed, count, reference: the families compared and the N range.

    Returns
    -------
    ConvergenceExplorer
        Sliders and figure, live in JupyterLab (a static figure of its default state in the book).
    """
    return ConvergenceExplorer(rotor, **kwargs)
