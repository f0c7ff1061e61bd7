"""The work and memory an analysis may take before it is refused (one place for the limits).

A sweep is estimated before anything is allocated: ``speeds`` eigen-decompositions of the
2n x 2n state matrix cost about ``EIG_FLOPS (2n)^3`` floating-point operations each, and a
Campbell result holds per speed its eigenvalues, whirl ratios and labels (and the
eigenvectors, 2n x n complex, only when asked with ``keep_vectors=True``). Beyond the limits
below a :class:`BudgetError` names the limit and how to raise it:

* ``MEMORY_LIMIT`` bytes (default 2 GiB; environment variable ``RITZEDU_MEMORY_LIMIT``),
* ``WORK_LIMIT`` floating-point operations (default 2e12, a few minutes on one core;
  environment variable ``RITZEDU_WORK_LIMIT``),

or :func:`set_limits` in a session. Argument validators may import these names.
"""

from __future__ import annotations

import os

from ..errors import AnalysisError

__all__ = ["MEMORY_LIMIT", "WORK_LIMIT", "EIG_FLOPS", "BudgetError", "limits", "set_limits",
           "check_memory", "check_work", "check_sweep", "sweep_bytes", "sweep_flops"]

MEMORY_LIMIT = 2 * 2 ** 30
WORK_LIMIT = 2e12
#: flops of one dense nonsymmetric eigen-decomposition of size m with vectors, per m^3
EIG_FLOPS = 25.0

_session = {}


class BudgetError(AnalysisError):
    """An analysis would take more memory or work than the stated budget."""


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


def _refuse(what, need, limit, kind, env):
    raise BudgetError(
        f"{what} would need about {need}, beyond the {kind} limit of {limit}; ask for fewer speeds or "
        f"terms, or raise the limit (environment variable {env}, or ritzedu.analysis.budget.set_limits)")


def check_memory(what, nbytes):
    """Refuse ``nbytes`` of memory beyond the limit (:class:`BudgetError` naming it)."""
    limit = limits()[0]
    if nbytes > limit:
        _refuse(what, f"{nbytes / 2 ** 30:.3g} GiB", f"{limit / 2 ** 30:.3g} GiB", "memory",
                "RITZEDU_MEMORY_LIMIT in bytes")


def check_work(what, flops):
    """Refuse ``flops`` floating-point operations beyond the limit (:class:`BudgetError` naming it)."""
    limit = limits()[1]
    if flops > limit:
        _refuse(what, f"{flops:.2g} floating-point operations", f"{limit:.2g}", "work", "RITZEDU_WORK_LIMIT")


def sweep_bytes(speeds: int, n: int, keep_vectors: bool = False) -> float:
    """Bytes a Campbell result of ``speeds`` speeds and n coordinates holds."""
    per_speed = n * (16 + 8 + 8)  # eigenvalues, whirl ratios, labels
    if keep_vectors:
        per_speed += 2 * n * n * 16
    return float(speeds) * per_speed + 2 * (2 * n) ** 2 * 16  # plus one speed's working set


def sweep_flops(speeds: int, n: int) -> float:
    """Operations of ``speeds`` eigen-decompositions of the 2n x 2n state matrix."""
    return float(speeds) * EIG_FLOPS * (2 * n) ** 3


def check_sweep(what, speeds: int, n: int, keep_vectors: bool = False):
    """Refuse a sweep of ``speeds`` speeds on an n-coordinate model beyond the budget."""
    check_memory(what, sweep_bytes(speeds, n, keep_vectors))
    check_work(what, sweep_flops(speeds, n))
