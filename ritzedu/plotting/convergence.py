"""Rezoning plots: relative error (log axes) or critical speed against the number of terms N."""

from __future__ import annotations

import numpy as np

from . import _arguments as _a

__all__ = ["plot_convergence"]

_MARKERS = "osd^v<>ph*"


@_a.checked()
def plot_convergence(result, ax=None, critical=None, kind=None):
    """Draw a :class:`~ritzedu.convergence.study.ConvergenceResult` on ``ax``; returns ``ax``.

    ``kind="error"`` (default when the study has a reference): relative error
    |Omega_N - Omega_ref| / Omega_ref against N on log-log axes, one line per
    family (the largest error over the critical speeds, or critical speed number
    ``critical``, 1-based). ``kind="speed"``: the critical speeds themselves.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 5))
    kind = kind or ("error" if result.reference is not None else "speed")
    if kind not in ("error", "speed"):
        raise ValueError(f"kind = {kind!r}: expected 'error' or 'speed'")
    cols = range(result.n_critical) if critical is None else [int(critical) - 1]
    n = result.terms
    for i, b in enumerate(result.bases):
        marker = _MARKERS[i % len(_MARKERS)]
        if kind == "error":
            err = result.errors(b)[:, list(cols)]
            y = np.where(np.all(np.isnan(err), axis=1), np.nan, np.nanmax(np.nan_to_num(err, nan=-1.0), axis=1))
            # an exact hit would vanish on log axes; show it at round-off level
            ax.loglog(n, np.maximum(y, 1e-16), marker=marker, label=b)
        else:
            for j in cols:
                ax.plot(n, result.speeds[b][:, j], marker=marker, color=f"C{i}",
                        label=b if j == list(cols)[0] else None)
    which = "all critical speeds (largest error)" if critical is None else f"critical speed {critical}"
    if kind == "error":
        ax.set_ylabel(f"relative error, {which}")
        label = result.reference_label if result.reference_label not in ("", "given") else "the given reference"
        ax.set_title(f"Rezoning: {result.rotor.name} against {label}")
    else:
        ax.set_ylabel("critical speed (dimensionless)")
        ax.set_title(f"Rezoning: {result.rotor.name}")
    if kind == "error":  # plain integer N on the log axis
        from matplotlib.ticker import FixedFormatter, FixedLocator, NullFormatter, NullLocator

        ticks = n if n.size <= 12 else n[:: int(np.ceil(n.size / 12))]
        ax.xaxis.set_major_locator(FixedLocator(ticks))
        ax.xaxis.set_major_formatter(FixedFormatter([str(int(t)) for t in ticks]))
        ax.xaxis.set_minor_locator(NullLocator())
        ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("terms N per series")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize="small")
    return ax
