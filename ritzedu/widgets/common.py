"""Small helpers shared by the explorers (not part of the lesson-facing API)."""

from __future__ import annotations

import ipywidgets as W
import numpy as np

__all__ = ["set_limits", "lines_for", "slider_style", "parse_stations", "float_slider"]

slider_style = {"description_width": "8em"}


def set_limits(explorer, ax, xlim=None, ylim=None, log=False):
    """Set axis limits; when they change, the explorer's cached static background is redrawn.

    ``log``: pad the y limits by a factor (log axes) instead of 5 % of the span.
    """
    changed = False
    for lim, get, put in ((xlim, ax.get_xlim, ax.set_xlim), (ylim, ax.get_ylim, ax.set_ylim)):
        if lim is None:
            continue
        lo, hi = float(lim[0]), float(lim[1])
        if not (np.isfinite(lo) and np.isfinite(hi)) or hi <= lo:
            continue
        if not np.allclose(get(), (lo, hi), rtol=1e-9, atol=0.0):
            put(lo, hi)
            changed = True
    if changed:
        explorer._background = None  # the base re-rasterises the static part on the next render
    return changed


def lines_for(ax, lines, count, **style):
    """Grow ``lines`` (a list of animated Line2D) to ``count``; hide the extra ones. Returns the first ``count``."""
    while len(lines) < count:
        (line,) = ax.plot([], [], animated=True, **style)
        lines.append(line)
    for line in lines[count:]:
        line.set_data([], [])
        line.set_visible(False)
    for line in lines[:count]:
        line.set_visible(True)
    return lines[:count]


def parse_stations(text):
    """Stations from text like ``"0, 0.5, 1"``: a sorted float array in [0, 1]."""
    try:
        values = np.array([float(v) for v in str(text).replace(";", ",").split(",") if v.strip()])
    except ValueError:
        raise ValueError(f"stations = {text!r}: expected numbers between 0 and 1 separated by commas") from None
    if values.size == 0 or np.any((values < 0) | (values > 1)):
        raise ValueError(f"stations = {text!r}: expected one or more numbers between 0 and 1")
    return np.unique(values)


def float_slider(description, value, lo, hi, step, readout=".3g", log=False):
    common = dict(description=description, continuous_update=False, style=slider_style,
                  layout=W.Layout(width="32em"), readout_format=readout)
    if log:
        return W.FloatLogSlider(value=value, base=10, min=lo, max=hi, step=step, **common)
    return W.FloatSlider(value=value, min=lo, max=hi, step=step, **common)
