"""Reference critical speeds and the alignment of computed ones with them (one copy for Ritz and FE).

A convergence study puts the critical speeds of each run in *columns*, one per
reference critical speed. :func:`match_speeds` is the one assignment used by the
rezoning study, the finite-element refinement study and their comparison: a
one-to-one pairing of found speeds with column speeds that minimises the total
relative distance |Omega_found - Omega_col| / Omega_col, pairs further apart than
``tolerance`` left unmatched. :func:`resolve_reference` turns what a user may pass
as a reference (nothing, numbers, a CriticalSpeeds, ``(family, N)`` or
``"family:N"``) into speeds and a label. Speeds are dimensionless
(theory: docs/theory/scaling.md).
"""

from __future__ import annotations

import numpy as np

from ..errors import AnalysisError

__all__ = ["match_speeds", "aligned", "resolve_reference", "critical_speeds_of"]


def match_speeds(found, columns, tolerance: float = 0.05) -> np.ndarray:
    """Index into ``found`` for each of ``columns`` (or -1).

    ``found`` (k,) and ``columns`` (c,) are speeds (numbers, or objects with a
    ``speed``); returns (c,) ints. One-to-one, minimising the total relative
    distance; pairs further apart than ``tolerance`` (relative) are left unmatched.
    """
    from scipy.optimize import linear_sum_assignment

    found = np.array([getattr(s, "speed", s) for s in found], dtype=float)
    columns = np.asarray(columns, dtype=float).reshape(-1)
    out = np.full(columns.size, -1)
    if found.size == 0 or columns.size == 0:
        return out
    dist = np.abs(found[None, :] - columns[:, None]) / np.abs(columns[:, None])
    rows, picks = linear_sum_assignment(np.where(dist <= tolerance, dist, 1e6))
    keep = dist[rows, picks] <= tolerance
    out[rows[keep]] = picks[keep]
    return out


def aligned(values, found, columns, tolerance: float = 0.05) -> np.ndarray:
    """``values`` (k,), one per found speed, placed in ``columns`` (c,): NaN where nothing matched."""
    index = match_speeds(found, columns, tolerance)
    values = np.asarray(values, dtype=float)
    if values.size == 0:
        return np.full(index.shape, np.nan)
    return np.where(index >= 0, values[np.maximum(index, 0)], np.nan)


def critical_speeds_of(rotor, basis, terms, max_speed, count, **kwargs):
    """The critical speeds (1X crossings) of ``rotor`` with ``basis`` at ``terms`` terms."""
    from ..analysis.campbell import campbell
    from ..assembly import assemble

    system = assemble(rotor, basis, int(terms), **kwargs)
    return campbell(system, max_speed=max_speed, count=count).critical_speeds()


def resolve_reference(rotor, reference, max_speed, count, **kwargs):
    """``(speeds (c,) or None, label)`` from a reference as users give it.

    ``reference`` is None; critical speeds (numbers or CriticalSpeed objects); or a Ritz
    model ``(family, N)`` / ``"family:N"`` whose critical speeds up to ``max_speed`` are
    computed (``kwargs`` go to :func:`~ritzedu.assembly.assemble`).
    """
    if reference is None:
        return None, ""
    if isinstance(reference, str):
        name, _, n = reference.rpartition(":")
        if not name or not n.isdigit():
            raise AnalysisError(f"reference = {reference!r}: expected FAMILY:N, e.g. piecewise-legendre:30")
        reference = (name, int(n))
    if isinstance(reference, tuple) and len(reference) == 2 and isinstance(reference[0], str):
        found = critical_speeds_of(rotor, reference[0], reference[1], max_speed, count, **kwargs)
        return np.array([c.speed for c in found], dtype=float), f"{reference[0]} N={int(reference[1])}"
    speeds = np.array([getattr(c, "speed", c) for c in reference], dtype=float)
    if speeds.ndim != 1 or speeds.size == 0 or not np.all(np.isfinite(speeds)):
        raise AnalysisError("reference: expected critical speeds (a non-empty sequence of numbers)")
    return speeds, "given"
