"""Plots of ritzedu results (matplotlib, imported only when a plot is made)."""

from .campbell import plot_campbell
from .stability import plot_stability, plot_stability_map

__all__ = ["plot_campbell", "plot_stability", "plot_stability_map"]
