"""Saving figures from scripts and the CLI without a display."""

from __future__ import annotations

__all__ = ["save_figure"]


def save_figure(draw, path, figsize=(7, 5), dpi=120):
    """Create a figure off-screen, ``draw(ax)`` on it, and save it to ``path``."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize)
    ax = fig.add_subplot()
    draw(ax)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    return path
