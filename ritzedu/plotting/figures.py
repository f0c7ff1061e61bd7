"""Saving figures from scripts and the CLI without a display.

The file written is exactly the path given: its extension picks the format (matplotlib
would otherwise append ``.png`` to a name without one).
"""

from __future__ import annotations

import contextlib

__all__ = ["save_figure", "write_figure"]


def write_figure(fig, path, dpi=120, what="figure"):
    """Save ``fig`` to exactly ``path``, in the format its extension names; returns the path.

    Written atomically (:func:`ritzedu._files.writing`): a failed write leaves a previous file as it
    was; ``what`` names the output in that error (e.g. ``"--plot"``)."""
    from pathlib import Path

    from ..errors import UsageError

    suffix = Path(str(path)).suffix.lower().lstrip(".")
    if not suffix:
        raise UsageError(f"path = {str(path)!r}: no extension; name the format, e.g. {str(path) + '.png'!r}")
    supported = fig.canvas.get_supported_filetypes()
    if suffix not in supported:
        raise UsageError(f"path = {str(path)!r}: unsupported figure format .{suffix}; supported: "
                         + ", ".join("." + s for s in sorted(supported)))
    from .._files import writing

    # atomic: a failed write (a full disk, a file-size limit) leaves a previous figure as it was
    with _matplotlib_log_as_warnings(), writing(path, what) as tmp:
        fig.savefig(tmp, dpi=dpi, format=suffix)
    return path


@contextlib.contextmanager
def _matplotlib_log_as_warnings():
    """Within this block, matplotlib's warnings to its logger (e.g. the PostScript backend's
    "does not support transparency") become :class:`~ritzedu.errors.RitzeduWarning` (one
    ``ritzedu: warning:`` line on the command line) instead of raw lines on stderr."""
    import logging
    import warnings

    from ..errors import RitzeduWarning

    class AsWarning(logging.Handler):
        def emit(self, record):
            warnings.warn(f"matplotlib: {record.getMessage()}", RitzeduWarning, stacklevel=2)

    log, handler = logging.getLogger("matplotlib"), AsWarning(level=logging.WARNING)
    propagate, log.propagate = log.propagate, False
    log.addHandler(handler)
    try:
        yield
    finally:
        log.removeHandler(handler)
        log.propagate = propagate


def save_figure(draw, path, figsize=(7, 5), dpi=120, what="figure"):
    """Create a figure off-screen, ``draw(ax)`` on it, and save it to exactly ``path``."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize)
    ax = fig.add_subplot()
    draw(ax)
    fig.tight_layout()
    return write_figure(fig, path, dpi, what)
