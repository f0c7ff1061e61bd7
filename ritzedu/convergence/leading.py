"""Smaller Ritz series from one assembly: leading blocks of a hierarchical system.

When a basis family is hierarchical (:attr:`BasisFamily.hierarchical`), the
first n functions of its size-N basis *are* its size-n basis, so the matrices
of the size-n model (Eqs. 18-21) are the leading n x n blocks of every field's
blocks of the size-N matrices: with q = [q_v; q_alpha; q_w; q_beta] (Eq. 17),
keep the first n coordinates of each field. :meth:`RitzSystem.leading
<ritzedu.assembly.RitzSystem.leading>` (here :func:`leading_block`) builds that
smaller system by indexing every matrix field it holds, without integrating
again; every analysis (``modal``, ``campbell``, critical speeds) runs on it.
Bearing coefficients are still evaluated per speed (a speed-dependent bearing
is rebuilt from its own basis values, restricted to the kept coordinates).

:func:`follow_critical_speeds` continues critical speeds from the size-N model
down to smaller sizes (the paper's rezoning, Section 5, run backwards): at each
smaller size, the critical speed of the same mode is found by
:func:`~ritzedu.analysis.crossing.critical_crossing_near` on f(Omega) = Im lambda(Omega)
- order * Omega started from the larger model's speed, the mode being identified by its
eigenvector (:mod:`ritzedu.analysis.tracking`; the larger
model's eigenvector restricted to the kept coordinates, compared by the
mass-weighted MAC).
"""

from __future__ import annotations

import numpy as np

from ..analysis.crossing import critical_crossing_near
from ..analysis.tracking import LOST_MAC, best_match, mac, modes

__all__ = ["leading_block", "leading_sizes", "kept_indices", "follow_critical_speeds",
           "follow_eigenvalues", "mode_at", "check_hierarchical", "solve_critical_speed"]


def check_hierarchical(system):
    """Raise :class:`AnalysisError` unless every field's family is hierarchical (nested)."""
    system.check_hierarchical()


def leading_sizes(system, terms: int) -> dict:
    """Field sizes of the model with ``terms`` displacement functions (every field loses
    N - terms functions, so a system with different displacement and rotation sizes keeps their gap)."""
    return system.leading(terms, check=False).sizes


def kept_indices(system, sizes: dict) -> np.ndarray:
    """Indices into q of the first ``sizes[f]`` coordinates of each field, in the order of Eq. 17."""
    return system.kept_indices(sizes)


def leading_block(system, terms: int, check: bool = True):
    """The size-``terms`` model inside ``system`` (a RitzSystem of a hierarchical family):
    :meth:`RitzSystem.leading <ritzedu.assembly.RitzSystem.leading>`, which keeps every matrix
    the system holds (M, K_shaft, C_shaft, G1, K_circ1, ...) by going over its fields."""
    return system.leading(terms, check=check)


def _state_indices(big, small):
    idx = kept_indices(big, small.sizes)
    return np.concatenate([idx, big.n + idx])


def mode_at(system, speed, reference=None, eigenvalue=None):
    """``(lambda, vector, mac)`` of the mode at ``speed`` that best matches ``reference``.

    ``reference`` is a state vector (2n,) of ``system``; without one the mode
    whose eigenvalue is nearest ``eigenvalue`` is taken (mac = 1). The choice is
    :func:`ritzedu.analysis.tracking.best_match`.
    """
    lam, vec = modes(system, speed)
    if reference is None:
        k = int(np.argmin(np.abs(lam - eigenvalue)))
        return lam[k], vec[:, k], 1.0
    ref_lam = None if eigenvalue is None else [eigenvalue]
    pick, score = best_match(system, np.asarray(reference)[:, None], ref_lam, vec, lam)
    k = int(pick[0])
    return lam[k], vec[:, k], float(score[0])


def solve_critical_speed(system, speed, eigenvalue, vector, order=1, slope=0.0, xtol=1e-10):
    """Critical speed near ``speed`` of the mode of ``system`` resembling ``vector`` (a state
    vector [q; q_t] of ``system``): :func:`ritzedu.analysis.crossing.critical_crossing_near`
    (Newton's method, else a bracket search and Brent's method). ``slope`` is not used (kept
    for callers).

    Returns ``(speed, lambda, state vector, mac)`` or None.
    """
    found = critical_crossing_near(system, speed, vector, order, xtol, eigenvalue)
    if found is None:
        return None
    root, lam, vec = found
    return root, lam, vec, float(mac(system, vector, vec)[0, 0])


def _moved(vector, old, new):
    """A state vector of ``old`` expressed in ``new`` (both leading blocks of one assembly):
    restricted to the kept coordinates when ``new`` is smaller, padded with zeros when larger."""
    if new.n == old.n:
        return vector
    if new.n < old.n:
        return vector[_state_indices(old, new)]
    out = np.zeros(2 * new.n, dtype=complex)
    out[_state_indices(new, old)] = vector
    return out


def _follow_one(c, lam, vec, start, subs, xtol):
    """Continue critical speed ``c`` of ``start`` through the models ``subs`` in order."""
    speeds = np.full(len(subs), np.nan)
    lams = np.full(len(subs), np.nan, dtype=complex)
    big, speed = start, c.speed
    for i, sub in enumerate(subs):
        vec = _moved(vec, big, sub)
        found = solve_critical_speed(sub, speed, lam, vec, c.order, xtol=xtol)
        if found is None or found[3] < LOST_MAC:
            break
        speed, lam, vec, _ = found
        speeds[i], lams[i] = speed, lam
        big = sub
    return speeds, lams


def follow_critical_speeds(system, critical, terms, xtol=1e-10, start=None):
    """Critical speeds of the leading-block models of sizes ``terms``, continued from ``critical``.

    Parameters
    ----------
    system : RitzSystem of a hierarchical family, size N (the one assembly)
    critical : sequence of :class:`~ritzedu.analysis.critical.CriticalSpeed` of ``start``
    terms : sizes to visit, below the start size (visited downwards) or above it, up to N
        (visited upwards, the eigenvector padded with zeros for the new coordinates)
    start : the model ``critical`` belong to: ``system`` (default) or one of its leading blocks

    Returns
    -------
    terms : (t,) the sizes, decreasing
    speeds : (t, c) critical speeds (NaN once the mode is lost: no convergence or MAC < LOST_MAC)
    eigenvalues : (t, c) complex eigenvalues there
    """
    check_hierarchical(system)
    start = system if start is None else start
    top = start.sizes["v"]
    ns = sorted({int(n) for n in terms if int(n) != top}, reverse=True)
    down = [system.leading(n, check=False) for n in ns if n < top]
    up = [system.leading(n, check=False) for n in reversed(ns) if n > top]
    speeds = np.full((len(ns), len(critical)), np.nan)
    lams = np.full((len(ns), len(critical)), np.nan, dtype=complex)
    for j, c in enumerate(critical):
        lam, vec, _ = mode_at(start, c.speed, eigenvalue=c.eigenvalue)
        s_down, l_down = _follow_one(c, lam, vec, start, down, xtol)
        s_up, l_up = _follow_one(c, lam, vec, start, up, xtol)
        speeds[:, j] = np.concatenate([s_up[::-1], s_down])
        lams[:, j] = np.concatenate([l_up[::-1], l_down])
    return np.array(ns), speeds, lams


def follow_eigenvalues(system, speed, terms, modes=None):
    """Eigenvalues at one ``speed`` of the leading-block models, each mode followed by MAC.

    Returns ``(terms (t,), eigenvalues (t, k))`` for the ``modes`` (indices into the
    half spectrum of ``system``, default all); NaN once a mode is lost. One
    eigen-decomposition per size; each mode is matched (:func:`~ritzedu.analysis.tracking.best_match`)
    to the eigenvector most like its larger-model eigenvector restricted to the kept coordinates.
    """
    from ..analysis.tracking import modes as half_modes

    check_hierarchical(system)
    lam, vec = half_modes(system, speed)
    modes = list(range(lam.size) if modes is None else modes)
    ns = sorted({int(n) for n in terms}, reverse=True)
    out = np.full((len(ns), len(modes)), np.nan, dtype=complex)
    ref_lam, ref_vec = lam[modes], vec[:, modes]
    alive = np.ones(len(modes), dtype=bool)
    big = system
    for i, n in enumerate(ns):
        sub = system.leading(n, check=False)
        ref_vec = ref_vec[_state_indices(big, sub)]
        lam, vec = half_modes(sub, speed)
        pick, best = best_match(sub, ref_vec, ref_lam, vec, lam)
        alive &= best >= LOST_MAC
        for j in np.nonzero(alive)[0]:
            out[i, j] = lam[pick[j]]
        ref_lam = np.where(alive, lam[pick], ref_lam)
        ref_vec = np.where(alive[None, :], vec[:, pick], ref_vec)
        big = sub
    return np.array(ns), out
