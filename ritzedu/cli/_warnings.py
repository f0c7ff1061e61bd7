"""Warnings raised by ritzedu, shown by the CLI as one line: ``ritzedu: warning: ...``.

Python's default format takes two lines (``file:line: Category: message`` and the
source line), which reads as a crash in a terminal. Warnings of other packages
keep their usual format.
"""

from __future__ import annotations

import sys
import warnings
from contextlib import contextmanager

__all__ = ["one_line_warnings", "format_warning"]


def _ours(category) -> bool:
    return getattr(category, "__module__", "").split(".")[0] == "ritzedu"


def format_warning(message) -> str:
    """The one line the CLI prints for a ritzedu warning."""
    return "ritzedu: warning: " + " ".join(str(message).splitlines())


@contextmanager
def one_line_warnings():
    """Inside the block, a warning whose category is defined in ritzedu prints as one line on stderr."""
    original = warnings.showwarning

    def show(message, category, filename, lineno, file=None, line=None):
        if _ours(category):
            print(format_warning(message), file=file or sys.stderr)
        else:
            original(message, category, filename, lineno, file, line)

    warnings.showwarning = show
    try:
        yield
    finally:
        warnings.showwarning = original
