"""Response plots: the paper's Fig. 9 (unbalance response against speed), orbits, run-ups."""

from __future__ import annotations

import numpy as np

from . import _arguments as _a

__all__ = ["plot_unbalance_response", "plot_response_orbits", "plot_transient"]


def _responses(responses, labels):
    """``responses`` (checked by :func:`_a.result`) as a list, one alone wrapped, checked with ``labels``."""
    from ..errors import UsageError

    items = _a.one_or_many(responses)
    if labels is not None and len(list(labels)) != len(items):
        raise UsageError(f"labels: {len(list(labels))} given for {len(items)} responses: expected one label "
                         "per response, or None")
    return items


def _label(response):
    scale = response.damping_scale
    return "nominal damping" if scale == 1.0 else f"damping x {scale:g}"


@_a.checked(responses=_a.result("ritzedu.response.unbalance:UnbalanceResponse", "rz.unbalance_response", many=True), labels=_a.texts_or_none)
def plot_unbalance_response(responses, x=1.0, ax=None, labels=None, log=True, critical=None, unwrap=True,
                            peaks=True):
    """Magnitude and phase of v and w at ``x`` against speed for one or more
    :class:`~ritzedu.response.UnbalanceResponse` (Fig. 9: nominal and 1 % damping).

    ``ax``: a 2x2 array of axes (magnitude row, phase row; v column, w column), created
    if None. ``critical``: speeds (or critical-speed records) to mark with vertical
    lines. ``peaks``: mark the refined peaks of an adaptive sweep computed at ``x``.
    Returns the axes.

    Parameters
    ----------
    responses : UnbalanceResponse or sequence of UnbalanceResponse
        One response or several (:func:`~ritzedu.unbalance_response`), drawn over each
        other (one response alone is also ``response.plot()``).
    x : float, default 1.0
        Station x/L in [0, 1].
    ax : 2x2 array of matplotlib.axes.Axes, optional
        Magnitude row, phase row; v column, w column (default: a new figure).
    labels : sequence of str, optional
        A legend label per response (as many as responses; default: the damping scale).
    log : bool, default True
        Logarithmic magnitude axis.
    critical : sequence of float or of CriticalSpeed, optional
        Speeds to mark with vertical lines.
    unwrap : bool, default True
        Unwrap the phase (no jumps of 360 degrees).
    peaks : bool, default True
        Mark the refined peaks of an adaptive sweep computed at ``x``.

    Returns
    -------
    ndarray of matplotlib.axes.Axes
        The 2x2 axes.

    Raises
    ------
    UsageError
        ``responses`` is neither an UnbalanceResponse nor a non-empty list of them, or
        ``labels`` does not give one label per response.

    Examples
    --------
    >>> import ritzedu as rz
    >>> from ritzedu.plotting import plot_unbalance_response
    >>> response = rz.unbalance_response("lee2002", "2:6:21", terms=4)
    >>> axes = plot_unbalance_response(response)  # one response, or a list of several
    >>> axes.shape
    (2, 2)
    """
    import matplotlib.pyplot as plt

    responses = _responses(responses, labels)
    if ax is None:
        _, ax = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    axes = np.asarray(ax).reshape(2, 2)
    labels = labels or [_label(r) for r in responses]
    for r, label in zip(responses, labels):
        for col, name in enumerate(("v", "w")):
            (line,) = axes[0, col].plot(r.speeds, r.magnitude(x, name), label=label)
            axes[1, col].plot(r.speeds, r.phase_deg(x, name, unwrap=unwrap), label=label, color=line.get_color())
            if peaks and r.sweep == "adaptive" and r.at == x and r.peaks[name]:
                axes[0, col].plot([p.speed for p in r.peaks[name]], [p.magnitude for p in r.peaks[name]], "o",
                                  ms=3, mfc="none", color=line.get_color())
    for col, name in enumerate(("v", "w")):
        if log:
            axes[0, col].set_yscale("log")
        axes[0, col].set_ylabel(f"|{name}| at x = {x:g}")
        axes[1, col].set_ylabel(f"phase of {name} (deg)")
        axes[1, col].set_xlabel("spin speed \u03a9 (dimensionless)")
        axes[0, col].set_title(f"Unbalance response {name} at x = {x:g}")
        for a in axes[:, col]:
            a.grid(alpha=0.3)
            for c in (critical if critical is not None else []):
                a.axvline(getattr(c, "speed", c), color="0.5", lw=0.8, ls=":")
    axes[0, 0].legend(fontsize="small")
    return axes


@_a.checked(response=_a.result("ritzedu.response.unbalance:UnbalanceResponse", "rz.unbalance_response"), stations=_a.stations)
def plot_response_orbits(response, speed, stations=(0.0, 0.25, 0.5, 0.75, 1.0), ax=None, count=73):
    """Steady unbalance orbits at ``stations`` at the grid speed nearest ``speed`` (common scale).

    Parameters
    ----------
    response : UnbalanceResponse
        The steady response (:func:`~ritzedu.unbalance_response`).
    speed : float
        Spin speed (dimensionless); the nearest grid speed is drawn.
    stations : sequence of float, default (0, 0.25, 0.5, 0.75, 1)
        Where along the shaft (x/L in [0, 1]) an orbit is drawn.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on (default: a new figure).
    count : int, default 73
        Samples of one revolution per orbit.

    Returns
    -------
    matplotlib.axes.Axes
        The axes, one orbit per station on a common scale.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(8, 3))
    stations = np.asarray(stations, float)
    orbits = [response.orbit(x0, speed, count) for x0 in stations]
    top = max(max(np.abs(y).max(), np.abs(z).max()) for y, z in orbits) or 1.0
    scale = 0.4 * (np.min(np.diff(stations)) if stations.size > 1 else 1.0)
    for x0, (y, z) in zip(stations, orbits):
        ax.plot(x0 + scale * y / top, scale * z / top, color="tab:red")
        ax.plot(x0 + scale * y[0] / top, scale * z[0] / top, "ko", ms=3)
    i = int(np.argmin(np.abs(response.speeds - speed)))
    ax.set_aspect("equal")
    ax.set_yticks([])
    ax.set_xlabel("x (orbits: Y to the right, Z up; dot at t = 0)")
    ax.set_title(f"Unbalance orbits at speed {response.speeds[i]:.4g} (largest radius {top:.3g})")
    return ax


@_a.checked(result=_a.result("ritzedu.response.transient:TransientResult", "rz.run_up_response"))
def plot_transient(result, x=1.0, ax=None, steady=None):
    """Run-up envelope (largest radius per revolution) against speed and the orbit at ``x``.

    ``steady``: an :class:`~ritzedu.response.UnbalanceResponse` whose semi-major
    axis a at ``x`` is drawn for comparison. ``ax``: two axes (created when None).
    Returns the two axes.

    Parameters
    ----------
    result : TransientResult
        The run-up (:func:`~ritzedu.run_up_response`).
    x : float, default 1.0
        Station x/L in [0, 1].
    ax : sequence of two matplotlib.axes.Axes, optional
        Envelope and orbit axes (default: a new figure).
    steady : UnbalanceResponse, optional
        A steady response to compare with.

    Returns
    -------
    sequence of matplotlib.axes.Axes
        The two axes.
    """
    import matplotlib.pyplot as plt

    axes = ax
    if axes is None:
        _, axes = plt.subplots(1, 2, figsize=(11, 4), gridspec_kw={"width_ratios": [2, 1]})
    speeds, env = result.envelope(x)
    axes[0].plot(speeds, env, label="transient: max radius per revolution")
    if steady is not None:
        axes[0].plot(steady.speeds, steady.ellipse(x)[0], "k--", lw=1, label="steady: semi-major axis a")
    axes[0].set_xlabel("spin speed \u03a9 (dimensionless)")
    axes[0].set_ylabel(f"orbit radius at x = {x:g}")
    axes[0].set_yscale("log")
    axes[0].grid(alpha=0.3)
    axes[0].legend(fontsize="small")
    y, z = result.v(x), result.w(x)
    axes[1].plot(y, z, lw=0.3)
    axes[1].set_aspect("equal")
    axes[1].set_xlabel("v (Y)")
    axes[1].set_ylabel("w (Z)")
    axes[1].set_title(f"orbit at x = {x:g}")
    return axes
