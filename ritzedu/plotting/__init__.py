"""Plots of ritzedu results (matplotlib, imported only when a plot is made)."""

from .campbell import plot_campbell

__all__ = ["plot_campbell"]
