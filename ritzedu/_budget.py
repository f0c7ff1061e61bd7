"""The budgets (one place for the limits) and the cost checks of the input layer: assembly memory
and speeds per sweep. ``ritzedu.analysis.budget`` estimates and checks the sweeps themselves.

* memory: ``MEMORY_LIMIT`` (2 GiB; environment variable ``RITZEDU_MEMORY_LIMIT`` in bytes,
  ``ritzedu --max-memory 8G`` on the command line, or ``budget.set_limits(memory=...)``);
* work: ``WORK_LIMIT`` floating-point operations (``RITZEDU_WORK_LIMIT``, ``--max-work``);

plus, checked here before a speed grid is even built, at most :data:`DEFAULT_SPEEDS_LIMIT`
speeds per sweep (``RITZEDU_SPEEDS_LIMIT``, ``ritzedu --max-speeds N``), and at most
:data:`DEFAULT_SAMPLES_LIMIT` rows per study (``RITZEDU_SAMPLES_LIMIT``). A request beyond a
budget raises :class:`~ritzedu.errors.BudgetError` naming the limit and how to raise it. The
estimates are upper bounds of the arrays ritzedu itself holds, not a measurement.
"""

from __future__ import annotations

import os

from .errors import BudgetError

__all__ = ["MEMORY_LIMIT", "WORK_LIMIT", "limits", "set_limits", "DEFAULT_SPEEDS_LIMIT", "max_memory", "max_speeds",
           "check_memory", "check_speeds", "DEFAULT_SAMPLES_LIMIT", "check_samples", "parse_size", "format_size", "assembly_bytes"]

#: memory limit of one analysis, bytes (2 GiB; RITZEDU_MEMORY_LIMIT)
MEMORY_LIMIT = 2 * 2 ** 30
#: work limit of one analysis, floating-point operations (a few minutes on one core; RITZEDU_WORK_LIMIT)
WORK_LIMIT = 2e12
_session = {}


def _env(name, default):
    text = os.environ.get(name)
    if text is None:
        return default
    try:
        value = float(text)
    except ValueError:
        raise BudgetError(f"environment variable {name} = {text!r}: expected a number") from None
    if not value > 0:
        raise BudgetError(f"environment variable {name} = {text!r}: expected a number > 0")
    return value


def limits():
    """``(memory bytes, work flops)`` in force: :func:`set_limits`, else the environment, else the defaults."""
    return (_session.get("memory", _env("RITZEDU_MEMORY_LIMIT", MEMORY_LIMIT)),
            _session.get("work", _env("RITZEDU_WORK_LIMIT", WORK_LIMIT)))


def set_limits(memory=None, work=None):
    """Set the session's limits (bytes, flops); ``None`` keeps the current one."""
    for key, value in (("memory", memory), ("work", work)):
        if value is not None:
            if not float(value) > 0:
                raise BudgetError(f"{key} = {value!r}: expected a number > 0")
            _session[key] = float(value)


#: speeds of one sweep (a Campbell diagram, a response curve, a critical-speed search grid)
DEFAULT_SPEEDS_LIMIT = 200_000

_UNITS = {"": 1, "K": 1 << 10, "M": 1 << 20, "G": 1 << 30, "T": 1 << 40}


def parse_size(text) -> int:
    """Bytes from ``"2147483648"``, ``"500M"``, ``"4G"``, ``"1.5GiB"`` (K, M, G, T: powers of 1024)."""
    s = str(text).strip().upper().removesuffix("B").removesuffix("I")
    unit = s[-1:] if s[-1:] in _UNITS and s[-1:] else ""
    try:
        value = float(s[: len(s) - len(unit)]) * _UNITS[unit]
    except ValueError:
        value = float("nan")
    if not 1 <= value < float("inf"):  # 0.5 bytes would round to a limit of 0
        raise BudgetError(f"memory budget {text!r}: expected a size of at least one byte, such as 500M, 4G or "
                          "a number of bytes")
    return int(value)


def format_size(nbytes: float) -> str:
    for unit, size in (("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if nbytes >= size:
            return f"{nbytes / size:.3g} {unit}"
    return f"{int(nbytes)} bytes"


def max_memory() -> float:
    """The memory budget in bytes (:func:`limits`)."""
    return limits()[0]


def max_speeds() -> int:
    """The largest number of speeds in one sweep (``RITZEDU_SPEEDS_LIMIT``, default 200000)."""
    return _whole_env("RITZEDU_SPEEDS_LIMIT", DEFAULT_SPEEDS_LIMIT, 2)


#: rows of one parameter study (each row is a whole analysis: 100000 critical-speed searches of
#: lee2002 at N = 10 take about an hour on one core)
DEFAULT_SAMPLES_LIMIT = 100_000


def _whole_env(name, default, minimum):
    text = os.environ.get(name, "").strip()
    if not text:
        return default
    if not text.isdigit() or int(text) < minimum:
        raise BudgetError(f"environment variable {name} = {text!r}: expected a whole number >= {minimum}")
    return int(text)


def check_samples(count: int, what: str = "samples") -> None:
    """Refuse a study of more than ``RITZEDU_SAMPLES_LIMIT`` rows (default 100000), before any row is drawn."""
    limit = _whole_env("RITZEDU_SAMPLES_LIMIT", DEFAULT_SAMPLES_LIMIT, 1)
    if count > limit:
        raise BudgetError(f"{what}: {count} rows, beyond the limit of {limit} rows per study; use fewer samples, "
                          "or raise the limit (environment variable RITZEDU_SAMPLES_LIMIT)")


def check_memory(nbytes: float, what: str, remedy: str) -> None:
    """Refuse ``what`` when its estimated ``nbytes`` exceed the budget; ``remedy`` says how to ask less."""
    limit = max_memory()
    if nbytes > limit:
        raise BudgetError(f"{what} would need about {format_size(nbytes)}, beyond the memory limit of "
                          f"{format_size(limit)}; {remedy}, or raise the limit (environment variable "
                          "RITZEDU_MEMORY_LIMIT in bytes, ritzedu --max-memory 8G, or "
                          "ritzedu.analysis.budget.set_limits)")


def check_speeds(count: int, what: str = "speeds") -> None:
    """Refuse a sweep of more than the budgeted number of speeds (before any allocation)."""
    limit = max_speeds()
    if count > limit:
        raise BudgetError(f"{what}: {count} speeds, beyond the limit of {limit} speeds per sweep; use fewer "
                          f"speeds (an adaptive START:STOP range where offered), or raise the limit "
                          f"(environment variable RITZEDU_SPEEDS_LIMIT, or ritzedu --max-speeds N)")


def assembly_bytes(points: int, n: int) -> int:
    """Assembly of an n-coordinate system on ``points`` quadrature points: basis values and slopes of
    the four fields, the strain operators of the shaft damping (about 16 real (points, n) arrays)
    and a dozen dense (n, n) matrices. This also bounds the per-speed working set of the mode
    classification at the quadrature points (about six complex (points, n) arrays)."""
    return 8 * (16 * points * n + 12 * n * n)
