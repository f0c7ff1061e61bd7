"""The command line's last line of defence: one line per outcome, never a traceback.

:func:`run` calls a command and turns what it raises into the contract stated in
:mod:`ritzedu.cli`: exit 0; or one ``ritzedu: error: ...`` line and exit 2; or, for an
exception nobody expected, one ``ritzedu: internal error: ...`` line and exit 1 (the full
traceback with ``--traceback``). Warnings raised while the command runs are collected and
shown afterwards as ``ritzedu: warning: ...`` lines, once each; :func:`format_warning` is
the one place that words them (plugins and analyses only call ``warnings.warn``).
"""

from __future__ import annotations

import os
import sys
import warnings

__all__ = ["run", "format_warning", "one_line", "MAX_WARNINGS"]

#: distinct warnings shown after a command (the rest are counted)
MAX_WARNINGS = 5


def one_line(exc) -> str:
    """The message of ``exc`` as one line (newlines folded, surrounding space removed)."""
    text = " ".join(str(exc).split()) if str(exc).strip() else type(exc).__name__
    if isinstance(exc, KeyError) and text.startswith("'") and text.endswith("'"):
        text = text[1:-1]  # KeyError quotes its message
    return text


def format_warning(message, category, module: str = "") -> str:
    """The text after ``ritzedu: warning: `` for a warning: ritzedu's own (a category defined in
    ritzedu, e.g. :class:`~ritzedu.errors.RitzeduWarning` or the registry's PluginWarning) as
    they are; others (numpy's RuntimeWarning, ...) with their category and the module that
    raised them."""
    from ..errors import RitzeduWarning

    text = one_line(message)
    if issubclass(category, RitzeduWarning) or category.__module__.startswith("ritzedu"):
        return text
    origin = f" (in {module})" if module else ""
    return f"{category.__name__}: {text}{origin}"


def _module_of(record) -> str:
    path = os.path.normpath(record.filename or "")
    parts = path.split(os.sep)
    if "ritzedu" in parts:
        i = len(parts) - 1 - parts[::-1].index("ritzedu")
        return ".".join(parts[i:]).removesuffix(".py")
    for name in ("numpy", "scipy", "matplotlib"):
        if name in parts:
            return name
    return ""


def _say(line):
    try:
        print(line, file=sys.stderr, flush=True)
    except (OSError, ValueError):  # stderr closed: nothing more to do
        pass


def _quiet_pipe():
    """The reader closed stdout (``| head``): stop quietly. Point stdout at devnull so that the
    interpreter's final flush does not fail again (recipe from the Python docs, signal module)."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):  # stdout is not a real file (tests)
        pass
    return 0


def run(command, traceback: bool = False) -> int:
    """Run ``command()`` (returns an exit status) under the command-line contract."""
    from ..errors import RitzeduError
    from . import CLIError

    _closed_streams_to_devnull()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            code = command()
            sys.stdout.flush()
        except BrokenPipeError:
            return _quiet_pipe()
        except KeyboardInterrupt:
            _say("ritzedu: interrupted")
            return 130
        except SystemExit as exc:  # --help, --version
            return exc.code if isinstance(exc.code, int) else 0
        except MemoryError:
            _trace(traceback)
            _say("ritzedu: error: out of memory: use fewer terms or speeds, or a smaller model "
                 "(the memory limit is set by RITZEDU_MEMORY_LIMIT or ritzedu --max-memory)")
            return 2
        except (CLIError, RitzeduError, ValueError, LookupError, OSError) as exc:
            _trace(traceback)
            _say(f"ritzedu: error: {one_line(exc)}")
            return 2
        except Exception as exc:  # noqa: BLE001 - the last line of defence
            _trace(traceback)
            _say(f"ritzedu: internal error: {type(exc).__name__}: {one_line(exc)}"
                 + ("" if traceback else " (run with --traceback for the details)"))
            return 1
    _show_warnings(caught)
    return code


def _closed_streams_to_devnull():
    """A stream the shell closed (``ritzedu critical lee2002 >&-``) is None in Python: what would be
    written there goes to devnull, as it would to a closed descriptor, and the command still runs."""
    for name in ("stdout", "stderr"):
        if getattr(sys, name) is None:
            setattr(sys, name, open(os.devnull, "w", encoding="utf-8"))  # noqa: SIM115 - for the process


def _trace(enabled):
    if enabled:
        import traceback

        traceback.print_exc()


def _show_warnings(records):
    seen = []
    for r in records:
        text = format_warning(r.message, r.category, _module_of(r))
        if text not in seen:
            seen.append(text)
    for text in seen[:MAX_WARNINGS]:
        _say(f"ritzedu: warning: {text}")
    if len(seen) > MAX_WARNINGS:
        _say(f"ritzedu: warning: ... and {len(seen) - MAX_WARNINGS} more warnings")
