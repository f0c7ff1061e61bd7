"""Cost estimates made before allocating, and the budgets they are held to.

An analysis estimates the memory of its largest arrays (and a sweep its number of
eigen-solutions) before it allocates them, and refuses a request beyond the budget with
a :class:`~ritzedu.errors.BudgetError` that names the limit and how to raise it:

* memory: ``RITZEDU_MAX_MEMORY`` (bytes, or with a unit: ``500M``, ``4G``; default
  :data:`DEFAULT_MAX_MEMORY`, 2 GiB), also ``ritzedu --max-memory 4G``;
* speeds per sweep: ``RITZEDU_MAX_SPEEDS`` (default :data:`DEFAULT_MAX_SPEEDS`), also
  ``ritzedu --max-speeds N``.

The estimates are upper bounds of the arrays ritzedu itself holds (complex numbers take
16 bytes, real 8); they are not a measurement of the process.
"""

from __future__ import annotations

import os

from .errors import BudgetError

__all__ = ["DEFAULT_MAX_MEMORY", "DEFAULT_MAX_SPEEDS", "max_memory", "max_speeds", "check_memory",
           "check_speeds", "parse_size", "format_size", "assembly_bytes", "sweep_bytes"]

#: memory budget for the arrays of one analysis, bytes (2 GiB)
DEFAULT_MAX_MEMORY = 2 << 30
#: speeds of one sweep (a Campbell diagram, a response curve, a critical-speed search grid)
DEFAULT_MAX_SPEEDS = 200_000

_UNITS = {"": 1, "B": 1, "K": 1 << 10, "M": 1 << 20, "G": 1 << 30, "T": 1 << 40}


def parse_size(text) -> int:
    """Bytes from ``"2147483648"``, ``"500M"``, ``"4G"``, ``"1.5GiB"`` (K, M, G, T: powers of 1024)."""
    s = str(text).strip().upper().removesuffix("IB").removesuffix("B")
    unit = s[-1:] if s[-1:] in _UNITS and s[-1:] else ""
    number = s[: len(s) - len(unit)] if unit else s
    try:
        value = float(number) * _UNITS[unit]
    except ValueError:
        value = float("nan")
    if not value > 0 or value == float("inf"):
        raise BudgetError(f"memory budget {text!r}: expected a size such as 500M, 4G or a number of bytes")
    return int(value)


def format_size(nbytes: float) -> str:
    for unit, size in (("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if nbytes >= size:
            return f"{nbytes / size:.3g} {unit}"
    return f"{int(nbytes)} bytes"


def max_memory() -> int:
    """The memory budget in bytes (``RITZEDU_MAX_MEMORY``, default 2 GiB)."""
    text = os.environ.get("RITZEDU_MAX_MEMORY", "").strip()
    return parse_size(text) if text else DEFAULT_MAX_MEMORY


def max_speeds() -> int:
    """The largest number of speeds in one sweep (``RITZEDU_MAX_SPEEDS``)."""
    text = os.environ.get("RITZEDU_MAX_SPEEDS", "").strip()
    if not text:
        return DEFAULT_MAX_SPEEDS
    if not text.isdigit() or int(text) < 2:
        raise BudgetError(f"RITZEDU_MAX_SPEEDS = {text!r}: expected a whole number >= 2")
    return int(text)


def check_memory(nbytes: float, what: str, remedy: str) -> None:
    """Refuse ``what`` when its estimated ``nbytes`` exceed the budget; ``remedy`` says how to ask less."""
    limit = max_memory()
    if nbytes > limit:
        raise BudgetError(f"{what} would need about {format_size(nbytes)}, beyond the memory budget of "
                          f"{format_size(limit)}; {remedy}, or raise the budget with RITZEDU_MAX_MEMORY "
                          f"(e.g. RITZEDU_MAX_MEMORY=8G, or ritzedu --max-memory 8G)")


def check_speeds(count: int, what: str = "speeds") -> None:
    """Refuse a sweep of more than the budgeted number of speeds (before any allocation)."""
    limit = max_speeds()
    if count > limit:
        raise BudgetError(f"{what}: {count} speeds, beyond the budget of {limit} speeds per sweep; use fewer "
                          f"speeds (an adaptive START:STOP range where offered), or raise the budget with "
                          f"RITZEDU_MAX_SPEEDS (or ritzedu --max-speeds N)")


def assembly_bytes(points: int, n: int) -> int:
    """Assembly of an n-coordinate system on ``points`` quadrature points: basis values and slopes of
    the four fields, the strain operators of the shaft damping (about 16 real (points, n) arrays)
    and a dozen dense (n, n) matrices."""
    return 8 * (16 * points * n + 12 * n * n)


def sweep_bytes(n: int, count: int, points: int = 0, vectors: bool = True) -> int:
    """A sweep over ``count`` speeds of an n-coordinate system: eigenvalues and tracked state vectors
    ((count, 2n, n) complex when kept), and the mode classification's field values at the
    ``points`` quadrature points (about six (points, count n) complex arrays; measured: five)."""
    per_speed = 16 * (n + (2 * n * n if vectors else 0) + 6 * points * n)
    return count * per_speed
