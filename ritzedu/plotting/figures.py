"""Saving figures from scripts and the CLI without a display.

The file written is exactly the path given: its extension picks the format (matplotlib
would otherwise append ``.png`` to a name without one).
"""

from __future__ import annotations

__all__ = ["save_figure", "write_figure"]


def write_figure(fig, path, dpi=120):
    """Save ``fig`` to exactly ``path``, in the format its extension names; returns the path."""
    from pathlib import Path

    from ..errors import UsageError

    suffix = Path(str(path)).suffix.lower().lstrip(".")
    if not suffix:
        raise UsageError(f"path = {str(path)!r}: no extension; name the format, e.g. {str(path) + '.png'!r}")
    supported = fig.canvas.get_supported_filetypes()
    if suffix not in supported:
        raise UsageError(f"path = {str(path)!r}: unsupported figure format .{suffix}; supported: "
                         + ", ".join("." + s for s in sorted(supported)))
    fig.savefig(path, dpi=dpi, format=suffix)
    return path


def save_figure(draw, path, figsize=(7, 5), dpi=120):
    """Create a figure off-screen, ``draw(ax)`` on it, and save it to exactly ``path``."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize)
    ax = fig.add_subplot()
    draw(ax)
    fig.tight_layout()
    return write_figure(fig, path, dpi)
