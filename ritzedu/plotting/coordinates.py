"""Fig. 5: relative magnitudes of the generalized coordinates against their index j."""

from __future__ import annotations

import numpy as np

from . import _arguments as _a

__all__ = ["plot_coordinates"]

_LABELS = {"v": "v", "alpha": r"$\alpha$", "w": "w", "beta": r"$\beta$"}


@_a.checked()
def plot_coordinates(study, ax=None, floor=1e-16):
    """Draw a :class:`~ritzedu.convergence.coordinates.CoordinateStudy`: one panel per field
    (v, alpha, w, beta), |q_j| relative against j on a log scale, one line per critical
    speed. ``ax``: four matplotlib axes (default: a new 2 x 2 figure). Returns the axes."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, grid = plt.subplots(2, 2, figsize=(9, 7), sharex=True, sharey=True)
        ax = grid.ravel()
    axes = list(np.ravel(ax))
    if len(axes) != 4:
        raise ValueError(f"ax: expected 4 axes (v, alpha, w, beta), got {len(axes)}")
    for ax, f in zip(axes, ("v", "alpha", "w", "beta")):
        m = study.magnitudes[f]
        j = np.arange(1, m.shape[1] + 1)
        for k, c in enumerate(study.critical):
            ax.semilogy(j, np.maximum(m[k], floor), marker="o", ms=3,
                        label=f"{k + 1}: {c.speed:.4g} ({c.whirl})")
        ax.set_title(f"field {_LABELS[f]}")
        ax.set_xlabel("coordinate j")
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel(f"|q_j| / max |q| ({study.normalize})")
    axes[2].set_ylabel(f"|q_j| / max |q| ({study.normalize})")
    axes[0].legend(fontsize="x-small", title="critical speed")
    axes[0].figure.suptitle(f"Generalized coordinates at the critical speeds ({study.system.label})")
    return axes
