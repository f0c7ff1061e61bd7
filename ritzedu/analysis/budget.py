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

# the limits themselves live below every layer (ritzedu._budget), so that the input checks of the
# model and assembly layers read the same numbers without importing the analysis layer
from .._budget import MEMORY_LIMIT, WORK_LIMIT, limits, set_limits  # noqa: F401
from ..errors import BudgetError  # one class for every budget refusal (also ritzedu._budget)

__all__ = ["MEMORY_LIMIT", "WORK_LIMIT", "EIG_FLOPS", "BudgetError", "limits", "set_limits",
           "check_memory", "check_work", "check_sweep", "sweep_bytes", "sweep_flops"]

#: flops of one dense nonsymmetric eigen-decomposition of size m with vectors, per m^3
EIG_FLOPS = 25.0


def _refuse(what, need, limit, kind, env):
    raise BudgetError(
        f"{what} would need about {need}, beyond the {kind} limit of {limit}; ask for fewer speeds or "
        f"terms, or raise the limit (environment variable {env}, ritzedu --max-{kind} on the command line, "
        "or ritzedu.analysis.budget.set_limits)")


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
