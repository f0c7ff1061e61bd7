"""Plots of parameter studies: tornado charts, histograms, percentile bands (values come computed)."""

from __future__ import annotations

import numpy as np

from . import _arguments as _a

__all__ = ["plot_tornado", "plot_histograms", "plot_bands", "plot_scatter"]


def _axes(ax):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(6.4, 4.0))
    return ax


@_a.checked()
def plot_tornado(labels, effects, ax=None, xlabel="change", change=None, top=12, color="C0"):
    """Horizontal bars of ``effects`` (one per label: the change of an output for +change of the
    parameter; the bar for -change is its mirror, to first order), largest |effect| on top."""
    ax = _axes(ax)
    effects = np.asarray(effects, dtype=float)
    order = np.argsort(-np.abs(effects))[:top][::-1]
    y = np.arange(order.size)
    ax.barh(y, effects[order], color=color, label=f"+{change:.0%}" if change else None)
    ax.barh(y, -effects[order], color=color, alpha=0.35, label=f"-{change:.0%}" if change else None)
    ax.set_yticks(y)
    ax.set_yticklabels([labels[i] for i in order])
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel(xlabel + ("" if change is None else f" (parameter {change:+.0%} / {-change:+.0%})"))
    if change:
        ax.legend(loc="lower right", fontsize="small")
    return ax


@_a.checked(bins=_a.bins)
def plot_histograms(frame, columns, ax=None, bins=30, estimate=None, reference=None):
    """Histograms of ``columns`` of a study's DataFrame on one axes; ``estimate``: optional
    ``{column: (mean, std)}`` drawn as normal densities (e.g. the first-order estimate).
    ``reference``: ``{column: nominal}`` to draw each as its change from the nominal value in %
    (so that speeds far apart share one axis)."""
    ax = _axes(ax)
    for i, col in enumerate(columns):
        data = np.asarray(frame[col], dtype=float)
        data = data[np.isfinite(data)]
        if data.size == 0:
            continue
        ref = None if reference is None else reference.get(col)

        def scale(v, ref=ref):
            return v if ref is None else 100.0 * (np.asarray(v) / ref - 1.0)

        ax.hist(scale(data), bins=bins, density=True, alpha=0.5, color=f"C{i}", label=col)
        if estimate and col in estimate:
            mean, std = estimate[col]
            if ref is not None:
                mean, std = scale(mean), 100.0 * std / ref
            if std > 0:
                x = np.linspace(scale(data.min()), scale(data.max()), 200)
                ax.plot(x, np.exp(-0.5 * ((x - mean) / std) ** 2) / (std * np.sqrt(2 * np.pi)), color=f"C{i}",
                        lw=1.5, ls="--")
    ax.set_xlabel("speed (dimensionless)" if reference is None else "change from the nominal value (%)")
    ax.set_ylabel("density")
    ax.legend(fontsize="small")
    return ax


@_a.checked()
def plot_bands(x, curves, ax=None, percentiles=(5, 50, 95), color="C0", label=None, nominal=None, logy=False):
    """Percentile band of ``curves`` ``(samples, points)`` over ``x``: the outer percentiles shaded,
    the middle one drawn; ``nominal`` ``(points,)`` drawn dashed."""
    ax = _axes(ax)
    curves = np.asarray(curves, dtype=float)
    lo, mid, hi = np.nanpercentile(curves, percentiles, axis=0)
    ax.fill_between(x, lo, hi, color=color, alpha=0.3, lw=0,
                    label=f"{label + ': ' if label else ''}{percentiles[0]}-{percentiles[-1]} %")
    ax.plot(x, mid, color=color, lw=1.2, label=f"{label + ': ' if label else ''}median")
    if nominal is not None:
        ax.plot(x, nominal, color="k", lw=0.8, ls="--", label="nominal" if label is None else None)
    if logy:
        ax.set_yscale("log")
    return ax


@_a.checked()
def plot_scatter(frame, x, y, ax=None, estimate=None):
    """Output ``y`` against parameter ``x`` for each sample; ``estimate`` ``(xs, ys)`` drawn as a line."""
    ax = _axes(ax)
    ax.plot(frame[x], frame[y], ".", ms=3, label="samples")
    if estimate is not None:
        ax.plot(*estimate, "k--", lw=1, label="first-order estimate")
        ax.legend(fontsize="small")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    return ax
