"""Mode-function plots: the paper's Figs. 6-8 (a, b, theta along x) and a 3D whirling shaft."""

from __future__ import annotations

import numpy as np

from . import _arguments as _a

__all__ = ["plot_ellipse_parameters", "plot_mode_3d", "plot_mode_orbits"]


def _name(shape):
    """The shape's label with its whirl sense, said once (a critical-mode label already carries it)."""
    return shape.label if shape.whirl in shape.label else f"{shape.label}: {shape.whirl}"


def _axes(ax, rows, figsize, **kwargs):
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(rows, 1, figsize=figsize, sharex=True, **kwargs)
    return np.atleast_1d(ax)


@_a.checked(shapes=_a.result("ritzedu.analysis.modes:ModeShape", "rz.mode_shape", many=True))
def plot_ellipse_parameters(shapes, ax=None, degrees=True, x=None):
    """a, b and theta along x for :class:`~ritzedu.analysis.modes.ModeShape` s (Figs. 6-8).

    ``ax``: three axes (created if None); ``x``: stations (default each shape's own).
    b > 0 is forward whirl; theta is the tilt of the major axis from +Y towards +Z.
    Returns the three axes.

    Parameters
    ----------
    shapes : ModeShape or sequence of ModeShape
        The modes (:func:`~ritzedu.mode_shapes`).
    ax : sequence of three matplotlib.axes.Axes, optional
        Axes for a, b and theta (default: a new figure).
    degrees : bool, default True
        theta in degrees (else radians).
    x : array_like of float, optional
        Stations x/L in [0, 1] (default: each shape's own).

    Returns
    -------
    ndarray of matplotlib.axes.Axes
        The three axes.

    Raises
    ------
    UsageError
        ``shapes`` is neither a ModeShape nor a non-empty list of them.
    """
    from .campbell import WHIRL_COLORS

    shapes = _a.one_or_many(shapes)
    axes = _axes(ax, 3, (6.5, 7.5))
    styles = ["-", "--", "-.", ":"]
    for i, shape in enumerate(shapes):
        xs = shape.x if x is None else np.asarray(x, float)
        a, b, theta = (shape.a, shape.b, shape.theta) if x is None else shape.ellipse_at(xs)
        style = dict(color=WHIRL_COLORS.get(shape.whirl, None) if len(shapes) <= 2 else None,
                     ls=styles[i % len(styles)], label=_name(shape))
        axes[0].plot(xs, a, **style)
        axes[1].plot(xs, b, **style)
        axes[2].plot(xs, np.degrees(theta) if degrees else theta, **style)
    axes[1].axhline(0.0, color="k", lw=0.6)
    axes[0].set_ylabel("semi-major axis a")
    axes[1].set_ylabel("semi-minor axis b\n(> 0 forward)")
    axes[2].set_ylabel("tilt \u03b8 (deg)" if degrees else "tilt \u03b8 (rad)")
    axes[2].set_xlabel("x = X/L")
    norm = shapes[0].normalize if shapes else "peak"
    axes[0].set_title(f"Mode functions as whirl ellipses ({'max a = 1' if norm == 'peak' else 'unit modal mass'})")
    axes[0].legend(fontsize="small")
    for ax in axes:
        ax.grid(alpha=0.3)
        _mark_stations(ax, shapes[0].system.rotor if shapes else None)
    if shapes:
        from .rotor import draw_outline_strip

        draw_outline_strip(axes[0], shapes[0].system.rotor)
    return axes


def _mark_stations(ax, rotor):
    if rotor is None:
        return
    for b in rotor.bearings:
        ax.axvline(b.x, color="0.5", lw=0.8, ls=":")
    for d in rotor.disks:
        ax.axvline(d.x, color="0.3", lw=1.2, ls="-", alpha=0.4)


@_a.checked(shape=_a.result("ritzedu.analysis.modes:ModeShape", "rz.mode_shape"), count=_a.count)
def plot_mode_3d(shape, ax=None, stations=21, snapshots=8, count=73):
    """3D view of a mode: the orbits at ``stations`` points along the shaft (x horizontal,
    v and w across) and the deflected shaft line at ``snapshots`` instants of one period.
    Returns the 3D axes.

    Parameters
    ----------
    shape : ModeShape
        The mode (:func:`~ritzedu.mode_shape`).
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D, optional
        3D axes to draw on (default: a new figure).
    stations : int, default 21
        Number of stations along [0, 1] whose orbits are drawn, >= 2.
    snapshots : int, default 8
        Instants of one period at which the shaft line is drawn.
    count : int, default 73
        Points per orbit.

    Returns
    -------
    mpl_toolkits.mplot3d.axes3d.Axes3D
        The axes drawn on.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        fig = plt.figure(figsize=(8, 5))
        ax = fig.add_subplot(projection="3d")
    xs = np.linspace(0.0, 1.0, int(stations))
    y, z = shape.orbit(xs, count)
    for i, x0 in enumerate(xs):
        ax.plot(np.full(count, x0), y[i], z[i], color="0.55", lw=0.8)
    xl = np.linspace(0.0, 1.0, 201)
    f = shape.at(xl)
    for k, phase in enumerate(np.linspace(0.0, 2 * np.pi, int(snapshots), endpoint=False)):
        rot = np.exp(1j * phase)
        ax.plot(xl, (f["v"] * rot).real, (f["w"] * rot).real, color="tab:red" if k == 0 else "tab:blue",
                lw=2.0 if k == 0 else 0.8, alpha=1.0 if k == 0 else 0.5)
    ax.plot([0, 1], [0, 0], [0, 0], "k-", lw=0.6)
    rotor = shape.system.rotor
    for d in rotor.disks:
        ax.scatter([d.x], [0], [0], color="k", s=40, marker="o")
    for b in rotor.bearings:
        ax.scatter([b.x], [0], [0], color="k", s=40, marker="^")
    ax.set_xlabel("x")
    ax.set_ylabel("v (Y)")
    ax.set_zlabel("w (Z)")
    ax.set_title(f"{_name(shape)} whirl, frequency {shape.frequency:.4g}")
    return ax


@_a.checked(shape=_a.result("ritzedu.analysis.modes:ModeShape", "rz.mode_shape"), stations=_a.stations)
def plot_mode_orbits(shape, stations=(0.0, 0.25, 0.5, 0.75, 1.0), ax=None, count=73):
    """Orbits of the mode at a few stations, side by side on one axes (each centred at its x).

    Each orbit is drawn to the same size, so that its shape and sense show even where the mode barely
    moves; its semi-major axis a (the mode's scale: largest a on the shaft = 1 for "peak"
    normalization) is written under it, its station x above it. A dot marks t = 0 and an arrow the
    sense of the motion from there (counter-clockwise, +Y towards +Z: forward whirl).

    Parameters
    ----------
    shape : ModeShape
        The mode (:func:`~ritzedu.mode_shape`).
    stations : sequence of float, default (0, 0.25, 0.5, 0.75, 1)
        Stations x/L in [0, 1].
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (default: a new figure).
    count : int, default 73
        Points per orbit.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(8, 3))
    stations = np.asarray(stations, float)
    y, z = shape.orbit(stations, count)
    scale = 0.4 * np.min(np.diff(stations)) if stations.size > 1 else 0.4
    size = np.maximum(np.hypot(y, z).max(axis=1), 1e-300)       # semi-major axis a of each orbit
    for i, x0 in enumerate(stations):
        ax.plot(x0 + scale * y[i] / size[i], scale * z[i] / size[i], color="tab:blue")
        ax.plot(x0 + scale * y[i, 0] / size[i], scale * z[i, 0] / size[i], "ko", ms=3)
        k = max(1, (y.shape[1] - 1) // 10)               # a tenth of a period later: the sense of whirl
        ax.annotate("", (x0 + scale * y[i, k] / size[i], scale * z[i, k] / size[i]),
                    (x0 + scale * y[i, 0] / size[i], scale * z[i, 0] / size[i]),
                    arrowprops={"arrowstyle": "->", "color": "k", "lw": 1.2})
        ax.annotate(f"a = {size[i]:.2g}", (x0, -1.3 * scale), ha="center", va="top", fontsize="small")
        ax.annotate(f"x = {x0:g}", (x0, 1.3 * scale), ha="center", va="bottom", fontsize="small")
    ax.set_aspect("equal")
    ax.set_ylim(-1.9 * scale, 1.9 * scale)
    ax.set_xlabel("x (orbits drawn to one size, a under each: Y to the right, Z up, dot at t = 0, arrow: sense)")
    ax.set_yticks([])
    ax.set_title(f"Orbits of {_name(shape)}")
    return ax
