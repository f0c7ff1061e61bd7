"""A drawing of the rotor from its model: the shaft's outline (sections, bores, sleeves), disks and bearings.

Everything is drawn in the model's dimensionless lengths (x = X/L, diameters / L), or in metres
when the model carries its length scale and ``si=True``. Diameters are exaggerated by
``aspect`` (the shaft is usually far longer than thick) and the axes say so.
"""

from __future__ import annotations

import numpy as np

from . import _arguments as _a

__all__ = ["plot_rotor", "shaft_outline", "draw_outline_strip"]


def shaft_outline(rotor):
    """Outline of the shaft: a list of ``(x0, x1, (D0, D1), (d0, d1), layer)`` per layer of every section,
    in x/L and diameters / L (a uniform shaft is one solid layer of diameter 2 r)."""
    shaft = rotor.shaft
    if not shaft.is_stepped:
        d = 2.0 * shaft.radius
        return [(0.0, 1.0, (d, d), (0.0, 0.0), 0)]
    out, x0 = [], 0.0
    for section in shaft.sections:
        x1 = x0 + section.length
        for k, layer in enumerate(section.layers):
            out.append((x0, x1, layer.outer, layer.inner, k))
        x0 = x1
    return out


def _polygon(x0, x1, top, bottom, sign):
    return np.array([[x0, sign * bottom[0]], [x1, sign * bottom[1]], [x1, sign * top[1]], [x0, sign * top[0]]])


@_a.checked(rotor=_a.result("ritzedu.model.rotor:Rotor", "rz.load or rz.Rotor"), labels=_a.flag)
def plot_rotor(rotor, ax=None, si=False, aspect=None, labels=True):
    """Draw ``rotor``: shaft sections (grey; bores white; sleeves lighter), disks (dark bars) and
    bearings (triangles under the shaft). ``aspect``: how much the diameters are magnified
    (default: so that the thickest part is a sixth of the length). Returns the axes.

    Parameters
    ----------
    rotor : Rotor
        The model.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (default: a new figure).
    si : bool, default False
        Axes in metres (needs the rotor's scales with a length) instead of x/L.
    aspect : float, optional
        Magnification of the diameters.
    labels : bool, default True
        Write the disks' and bearings' names.

    Returns
    -------
    matplotlib.axes.Axes
        The axes, the shaft's axis horizontal.

    Examples
    --------
    >>> import ritzedu as rz
    >>> from ritzedu.plotting import plot_rotor
    >>> ax = plot_rotor(rz.load("lee2002"))
    >>> bool(ax.get_xlim()[0] <= 0.0 <= 1.0 <= ax.get_xlim()[1])  # the shaft, x/L from 0 to 1
    True
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    if ax is None:
        _, ax = plt.subplots(figsize=(8.0, 2.6))
    scale = rotor.scales.length if si and rotor.scales is not None and rotor.scales.length else 1.0
    parts = shaft_outline(rotor)
    top = max(max(p[2]) for p in parts)
    aspect = aspect or max(1.0, (1.0 / 6.0) / top)
    for x0, x1, outer, inner, k in parts:
        half_o = tuple(aspect * v / 2.0 for v in outer)
        half_i = tuple(aspect * v / 2.0 for v in inner)
        color = "0.55" if k == 0 else "0.8"
        for sign in (1.0, -1.0):
            ax.add_patch(Polygon(_polygon(x0 * scale, x1 * scale, half_o, half_i, sign) * [1, scale],
                                 closed=True, facecolor=color, edgecolor="0.25", lw=0.6))
    height = aspect * top / 2.0
    for d in rotor.disks:
        radius = max(np.sqrt(2.0) * d.polar_gyration * aspect, 1.6 * height)
        ax.add_patch(Polygon([[(d.x - 0.006) * scale, -radius * scale], [(d.x + 0.006) * scale, -radius * scale],
                              [(d.x + 0.006) * scale, radius * scale], [(d.x - 0.006) * scale, radius * scale]],
                             closed=True, facecolor="firebrick", edgecolor="k", lw=0.5))
        if labels and d.name:
            ax.annotate(d.name, (d.x * scale, radius * scale), fontsize="x-small", ha="center", va="bottom")
    for b in rotor.bearings:
        y = -1.9 * height
        tri = np.array([[b.x - 0.012, y - 0.05 * height * 4], [b.x + 0.012, y - 0.05 * height * 4], [b.x, y]])
        ax.add_patch(Polygon(tri * [scale, scale], closed=True, facecolor="steelblue", edgecolor="k", lw=0.5))
    ax.set_xlim(-0.02 * scale, 1.02 * scale)
    ax.set_ylim(-2.6 * height * scale, 2.6 * height * scale)
    ax.set_xlabel("X (m)" if scale != 1.0 else "x = X/L")
    ax.set_ylabel(f"diameter (x{aspect:.3g})")
    ax.set_yticks([])
    ax.set_title(f"{rotor.name}: {len(rotor.shaft.sections) or 1} shaft sections, {len(rotor.disks)} disks, "
                 f"{len(rotor.bearings)} bearings")
    return ax


def draw_outline_strip(ax, rotor, height=0.12):
    """The shaft's outline as a faint strip along the bottom ``height`` of ``ax`` (x in x/L): the
    stations and steps under a plot along the shaft (mode functions, responses along x)."""
    from matplotlib.transforms import blended_transform_factory

    parts = shaft_outline(rotor)
    top = max(max(p[2]) for p in parts)
    transform = blended_transform_factory(ax.transData, ax.transAxes)
    for x0, x1, outer, _, k in parts:
        if k:
            continue
        ax.fill([x0, x1, x1, x0], [0.0, 0.0, height * outer[1] / top, height * outer[0] / top],
                color="0.6", alpha=0.35, lw=0, transform=transform, zorder=0)
