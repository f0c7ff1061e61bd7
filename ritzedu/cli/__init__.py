"""The ``ritzedu`` command line (also ``python -m ritzedu``).

Each sub-command lives in a module ``ritzedu.cli.cmd_<name>`` that defines
``register(subparsers)``; modules are found automatically.

The contract every command keeps:

* success: exit status 0;
* a bad input or request: ONE line ``ritzedu: error: ...`` on stderr, exit status 2;
* an unexpected exception (a bug): ONE line ``ritzedu: internal error: <type>: <message>
  (run with --traceback for the details)``, exit status 1; the global ``--traceback`` flag
  prints the full traceback instead, for bug reports;
* warnings are shown as one line each, ``ritzedu: warning: ...`` (never a raw Python
  warning), after the output; none when the command ends with an error;
* ``--json`` output is strict JSON (``null`` where a value is undefined or infinite);
* output cut short by the reader (``ritzedu ... | head``) ends quietly;
* a file option (``--csv``, ``--plot``, ``demo --out``, ``convert -o``) never names a file the
  command reads (MODEL, FILE, a bearing's table: one error line, before any work), and every
  file is written atomically (a temporary file in the same folder, then renamed), so that a
  write that fails part-way (a full disk, a file-size limit) leaves the previous file as it was.
"""

from __future__ import annotations

import argparse
import importlib
import json
import pkgutil
import sys

__all__ = ["main", "add_model_options", "emit_json", "CLIError", "positive_int", "plot_path", "PLOT_FORMATS",
           "speed_value", "positive_speed", "speed_range", "resolve_speed", "SPEED_HELP"]

#: how the help of every speed option ends
SPEED_HELP = "dimensionless, or with a unit (rad/s, rpm, Hz) on a model with scales"

#: file extensions ``--plot`` and ``demo --out`` accept (matplotlib writes each without extra software)
PLOT_FORMATS = ("png", "pdf", "svg", "eps", "ps", "jpg", "jpeg", "tif", "tiff", "webp")


class CLIError(Exception):
    """An error to report in one line."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        raise CLIError(f"{self.prog}: {message}")


def add_model_options(parser, speed_option=True):
    """MODEL, --basis and --terms (defaults: free-free-eb, 10), --json."""
    parser.add_argument("model", metavar="MODEL", help="a TOML model file or a built-in example name (e.g. lee2002)")
    parser.add_argument("--basis", default="free-free-eb", help="basis family (default: free-free-eb)")
    parser.add_argument("--terms", type=positive_int, default=10, help="terms N per series (default: 10)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def positive_int(text):
    """argparse type: a whole number >= 1 (at most 9 digits: counts, not sizes in bytes)."""
    text = text.strip()
    if not (text.isdigit() and text.isascii()) or len(text) > 9 or int(text) < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {text!r}")
    return int(text)


_positive_int = positive_int


def output_path(text, formats=None, example="results.csv"):
    """A file to write, exactly as given, checked before any work is done: not empty, not a
    directory, in a folder that exists, and (``formats``: extensions without the dot) of a
    format that can be written. Raises ``argparse.ArgumentTypeError``."""
    from pathlib import Path

    if not text.strip():
        raise argparse.ArgumentTypeError(f"expected a file name such as {example}, got an empty path")
    path = Path(text)
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{text!r} is a directory; give a file name such as "
                                         f"{str(path / example)!r}")
    suffix = path.suffix.lower().lstrip(".")
    if formats is not None and suffix not in formats:
        raise argparse.ArgumentTypeError(f"{text!r}: unsupported figure format "
                                         f"{('.' + suffix) if suffix else '(no extension)'}; "
                                         f"supported: {', '.join('.' + f for f in formats)}")
    if not path.parent.is_dir():
        raise argparse.ArgumentTypeError(f"{text!r}: the folder {str(path.parent)!r} does not exist")
    return text


def plot_path(text):
    """argparse type: a figure file to write, exactly as given (nothing is appended).

    Refused: an empty path, a directory, a missing folder, an extension matplotlib does not
    write as a figure (:data:`PLOT_FORMATS` are supported).
    """
    return output_path(text, PLOT_FORMATS, "figure.png")


def csv_path(text):
    """argparse type: a CSV file to write (checked as :func:`output_path`, before the work)."""
    return output_path(text, None, "results.csv")


def nonempty(text):
    """argparse type: any text but an empty one (an empty option must not be silently ignored)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a value, got an empty one")
    return text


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


def speed_value(text):
    """argparse type: a spin speed >= 0, dimensionless (a float) or with a unit (``500rad/s``,
    ``4775rpm``, ``80Hz``: a :class:`ritzedu.units.Speed`, made dimensionless once the model is
    known, by :func:`resolve_speed` or the analysis itself)."""
    from ..errors import RitzeduError
    from ..units import parse

    try:
        value = parse(text, "speed")
    except RitzeduError as exc:
        raise argparse.ArgumentTypeError(str(exc).removeprefix(f"speed = {text!r}: ")) from None
    if not (value if isinstance(value, float) else value.value) >= 0:
        raise argparse.ArgumentTypeError(f"expected a speed >= 0, got {text!r}")
    return value


def positive_speed(text):
    """argparse type: :func:`speed_value`, > 0."""
    value = speed_value(text)
    if (value if isinstance(value, float) else value.value) <= 0:
        raise argparse.ArgumentTypeError(f"expected a speed > 0, got {text!r}")
    return value


def speed_range(text):
    """argparse type: ``START:STOP[:COUNT]`` whose units, if any, are well formed (``0:1500rad/s:100``,
    the unit written once or on each); returned as the text, which the analysis resolves."""
    from ..errors import RitzeduError
    from ..units import has_unit, parse_range

    if has_unit(text):
        try:
            parse_range(text, "speeds")
        except RitzeduError as exc:
            raise argparse.ArgumentTypeError(str(exc).removeprefix(f"speeds = {text!r}: ")) from None
    return text


def resolve_speed(value, model, option):
    """``value`` (from :func:`speed_value`) made dimensionless against ``model``'s scales (a
    system, a rotor, or the MODEL argument); an error names ``option`` (e.g. ``"--max-speed"``)."""
    from .._api import _scales_of
    from ..units import has_unit, resolve

    if not has_unit(value):
        return value
    scales, name = _scales_of(model)
    return resolve(value, scales, option, name)


def emit_json(data):
    """Print ``data`` as strict JSON (:func:`ritzedu.results.jsonable`: NaN and inf become null)."""
    from ..results import jsonable

    sys.stdout.write(json.dumps(jsonable(data), indent=2, allow_nan=False) + "\n")


def build_system(args):
    from ..assembly import assemble

    return assemble(load_model(args), basis=args.basis, terms=args.terms)


def load_model(args):
    """The rotor of the MODEL argument; then, before any work, no output option may name a file
    that loading it read (a tabulated bearing's table: ``--csv table.csv``)."""
    from .._files import is_input
    from ..model import load

    rotor = load(args.model)
    for dest, option in _OUTPUT_OPTIONS.items():
        out = getattr(args, dest, None)
        if isinstance(out, str) and is_input(out):
            raise CLIError(f"{option} {out}: is a file the model {args.model} reads (a bearing's table); the "
                           "command would write over its own input: give another file name")
    return rotor


def _parser():
    parser = _Parser(prog="ritzedu", description="Rotordynamics by the Ritz series method (Zirkelback & Ginsberg 2002).")
    from .. import __version__

    parser.add_argument("--version", action="version", version=f"ritzedu {__version__}")
    parser.add_argument("--traceback", action="store_true",
                        help="on an error, print the full Python traceback (for bug reports)")
    parser.add_argument("--max-memory", metavar="SIZE",
                        help="memory limit of one analysis, e.g. 500M or 8G (default: RITZEDU_MEMORY_LIMIT or 2G)")
    parser.add_argument("--max-work", metavar="FLOPS", type=positive_float,
                        help="work limit in floating-point operations (default: RITZEDU_WORK_LIMIT or 2e12)")
    parser.add_argument("--max-speeds", metavar="N", type=positive_int,
                        help="speeds per sweep (default: RITZEDU_SPEEDS_LIMIT or 200000)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name.startswith("cmd_"):
            importlib.import_module(f"{__name__}.{info.name}").register(sub)
    return parser


def main(argv=None) -> int:
    """Run the command line with ``argv`` (default ``sys.argv[1:]``); returns the exit status."""
    import os

    # ritzedu's matrices are small: threaded BLAS only fights over the cores (several times slower
    # on a 2-core machine). Set before numpy loads; a user's own setting wins.
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    argv = sys.argv[1:] if argv is None else [str(a) for a in argv]
    from ._contract import run

    return run(lambda: _dispatch(argv), traceback="--traceback" in argv)


_BUDGET_VARIABLES = ("RITZEDU_MEMORY_LIMIT", "RITZEDU_WORK_LIMIT", "RITZEDU_SPEEDS_LIMIT")


def _set_budgets(args):
    """--max-memory, --max-work and --max-speeds override the environment for this run
    (ritzedu.analysis.budget and ritzedu._budget read it)."""
    import os

    from .._budget import parse_size

    if args.max_memory is not None:
        try:
            size = parse_size(args.max_memory)
        except ValueError as exc:
            raise CLIError(f"--max-memory {args.max_memory}: {exc}") from None
        os.environ["RITZEDU_MEMORY_LIMIT"] = str(size)
    if args.max_work is not None:
        os.environ["RITZEDU_WORK_LIMIT"] = repr(args.max_work)
    if args.max_speeds is not None:
        os.environ["RITZEDU_SPEEDS_LIMIT"] = str(max(2, args.max_speeds))


#: the options that name a file a command writes, and the arguments that name a file it reads
_OUTPUT_OPTIONS = {"csv": "--csv", "plot": "--plot", "out": "--out", "output": "-o"}
_INPUT_ARGUMENTS = {"model": "MODEL", "source": "FILE"}


def _check_outputs(args):
    """Before any work: no output file may be an input of the same command (``--csv m.toml`` on
    the model m.toml), nor two outputs the same file. Files the model itself names (a bearing's
    table) are refused when written (:func:`ritzedu._files.writing` within ``recording_inputs``)."""
    import os

    outputs = [(opt, getattr(args, dest)) for dest, opt in _OUTPUT_OPTIONS.items()
               if isinstance(getattr(args, dest, None), str)]
    inputs = [(name, getattr(args, dest)) for dest, name in _INPUT_ARGUMENTS.items()
              if isinstance(getattr(args, dest, None), str)]
    for k, (option, out) in enumerate(outputs):
        for name, given in inputs + outputs[:k]:
            try:
                same = os.path.exists(out) and os.path.exists(given) and os.path.samefile(out, given)
            except (OSError, ValueError):
                same = False
            if same or (name not in _INPUT_ARGUMENTS.values() and os.path.realpath(out) == os.path.realpath(given)):
                raise CLIError(f"{option} {out}: is the same file as {name} {given}; the command would write "
                               f"over its own {'input' if name in _INPUT_ARGUMENTS.values() else 'output'}: "
                               "give another file name")


def _dispatch(argv):
    # --traceback is global: accepted anywhere on the line (read by main before parsing)
    import os

    from .._files import recording_inputs

    args = _parser().parse_args([a for a in argv if a != "--traceback"])
    _check_outputs(args)
    saved = {k: os.environ.get(k) for k in _BUDGET_VARIABLES}
    try:
        _set_budgets(args)
        with recording_inputs():  # a file read on the way (a bearing's table) is never written over
            return int(args.func(args) or 0)
    finally:  # main() called in-process (tests, notebooks) leaves the environment as it was
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value
