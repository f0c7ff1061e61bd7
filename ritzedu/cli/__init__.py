"""The ``ritzedu`` command line (also ``python -m ritzedu``).

Each sub-command lives in a module ``ritzedu.cli.cmd_<name>`` that defines
``register(subparsers)``; modules are found automatically. Errors print one
line, ``ritzedu: error: ...``, and exit with status 2; no traceback.
"""

from __future__ import annotations

import argparse
import importlib
import json
import pkgutil
import sys

__all__ = ["main", "add_model_options", "emit_json", "CLIError"]


class CLIError(Exception):
    """An error to report in one line."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        raise CLIError(f"{self.prog}: {message}")


def add_model_options(parser, speed_option=True):
    """MODEL, --basis and --terms (defaults: free-free-eb, 10), --json."""
    parser.add_argument("model", metavar="MODEL", help="a TOML model file or a built-in example name (e.g. lee2002)")
    parser.add_argument("--basis", default="free-free-eb", help="basis family (default: free-free-eb)")
    parser.add_argument("--terms", type=_positive_int, default=10, help="terms N per series (default: 10)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def _positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {text!r}")
    return value


def nonnegative_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not value >= 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a finite number >= 0, got {text!r}")
    return value


def positive_float(text):
    value = nonnegative_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a number > 0, got {text!r}")
    return value


def emit_json(data):
    json.dump(data, sys.stdout, indent=2, allow_nan=True)
    sys.stdout.write("\n")


def build_system(args):
    from ..assembly import assemble
    from ..model import load

    return assemble(load(args.model), basis=args.basis, terms=args.terms)


def _parser():
    parser = _Parser(prog="ritzedu", description="Rotordynamics by the Ritz series method (Zirkelback & Ginsberg 2002).")
    from .. import __version__

    parser.add_argument("--version", action="version", version=f"ritzedu {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name.startswith("cmd_"):
            importlib.import_module(f"{__name__}.{info.name}").register(sub)
    return parser


def main(argv=None) -> int:
    import os

    # ritzedu's matrices are small: threaded BLAS only fights over the cores (several times slower
    # on a 2-core machine). Set before numpy loads; a user's own setting wins.
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    from ..errors import RitzeduError
    from ._warnings import one_line_warnings

    try:
        with one_line_warnings():  # a ritzedu warning is one line: "ritzedu: warning: ..."
            args = _parser().parse_args(argv)
            return int(args.func(args) or 0)
    except CLIError as exc:
        print(f"ritzedu: error: {exc}", file=sys.stderr)
    except (RitzeduError, ValueError, LookupError, OSError) as exc:
        print(f"ritzedu: error: {exc}", file=sys.stderr)
    except KeyboardInterrupt:
        print("ritzedu: interrupted", file=sys.stderr)
        return 130
    return 2
