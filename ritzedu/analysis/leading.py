"""Smaller Ritz series from one assembly: leading blocks of a hierarchical system.

When a basis family is hierarchical (:attr:`BasisFamily.hierarchical`), the
first n functions of its size-N basis *are* its size-n basis, so the matrices
of the size-n model (Eqs. 18-21) are the leading n x n blocks of every field's
blocks of the size-N matrices: with q = [q_v; q_alpha; q_w; q_beta] (Eq. 17),
keep the first n coordinates of each field. :func:`leading_block` builds that
smaller :class:`~ritzedu.assembly.RitzSystem` by indexing, without integrating
again; every analysis (``modal``, ``campbell``, critical speeds) runs on it.
Bearing coefficients are still evaluated per speed (a speed-dependent bearing
is rebuilt from its own basis values, restricted to the kept coordinates).

:func:`follow_critical_speeds` continues critical speeds from the size-N model
down to smaller sizes (the paper's rezoning, Section 5, run backwards): at each
smaller size, the critical speed of the same mode is found by a secant
iteration on f(Omega) = Im lambda(Omega) - order * Omega started from the
larger model's speed, the mode being identified by its eigenvector (the larger
model's eigenvector restricted to the kept coordinates, compared by the
mass-weighted MAC).
"""

from __future__ import annotations

import numpy as np

from ..errors import AnalysisError

__all__ = ["leading_block", "leading_sizes", "kept_indices", "follow_critical_speeds",
           "follow_eigenvalues", "mode_at", "check_hierarchical", "solve_critical_speed"]

#: a mode whose best MAC with its larger-model counterpart falls below this is "lost"
LOST_MAC = 0.5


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
    whose eigenvalue is nearest ``eigenvalue`` is taken (mac = 1).
    """
    from .campbell import mac
    from .eigen import eigensolve, half_spectrum

    lam, vec = eigensolve(system, speed)
    idx = half_spectrum(lam)
    lam, vec = lam[idx], vec[:, idx]
    if reference is None:
        k = int(np.argmin(np.abs(lam - eigenvalue)))
        return lam[k], vec[:, k], 1.0
    score = mac(system, reference[:, None], vec)[0]
    if eigenvalue is not None:  # separate (near-)degenerate modes of equal MAC by eigenvalue
        score = score - 1e-3 * np.abs(lam - eigenvalue) / max(abs(eigenvalue), 1.0)
    k = int(np.argmax(score))
    return lam[k], vec[:, k], float(mac(system, reference[:, None], vec[:, k:k + 1])[0, 0])


def _solve_speed(system, start, slope, order, reference, eigenvalue, xtol, max_iter=30):
    """Critical speed near ``start`` of the mode matching ``reference``; secant iteration.

    Returns ``(speed, lambda, vector, mac, slope)`` or None when it does not converge.
    ``slope`` is a first guess of d Im(lambda) / d Omega.
    """
    speed = float(start)
    lam, vec, score = mode_at(system, speed, reference, eigenvalue)
    f = lam.imag - order * speed
    for _ in range(max_iter):
        denominator = slope - order
        if abs(denominator) < 1e-6:
            denominator = -order * 1e-6
        step = -f / denominator
        # keep a step within a fraction of the speed: a secant that flies off is not tracking a mode
        step = float(np.clip(step, -0.2 * max(speed, 1.0), 0.2 * max(speed, 1.0)))
        new = max(speed + step, 0.0)
        lam_new, vec_new, score = mode_at(system, new, vec, lam)
        f_new = lam_new.imag - order * new
        if new != speed:
            slope = (lam_new.imag - lam.imag) / (new - speed)
        speed, lam, vec, f = new, lam_new, vec_new, f_new
        if abs(step) <= xtol * max(1.0, speed) or f == 0.0:
            return speed, lam, vec, score, slope
    return None


def _start_vector(system, critical):
    lam, vec, _ = mode_at(system, critical.speed, eigenvalue=critical.eigenvalue)
    return lam, vec


def _q_mac(system, a, b):
    """Mass-weighted MAC of two displacement vectors (n,) of ``system``."""
    from .campbell import mac

    return float(mac(system, a[:, None], b[:, None])[0, 0])


def solve_critical_speed(system, speed, eigenvalue, vector, order=1, slope=0.0, xtol=1e-10):
    """Critical speed near ``speed`` of the mode of ``system`` resembling ``vector`` (a state
    vector [q; q_t] of ``system``). Newton's method in the second-order form first
    (:func:`~ritzedu.analysis.newton.newton_critical_speed`), a secant iteration on full
    eigen-decompositions when that fails or lands on another mode.

    Returns ``(speed, lambda, state vector, mac)`` or None.
    """
    from .newton import newton_critical_speed

    n = system.n
    q0 = vector[:n]
    found = newton_critical_speed(system, speed, eigenvalue, q0, order, xtol=0.1 * xtol)
    if found is not None:
        root, lam, q = found
        score = _q_mac(system, q0, q)
        if score >= LOST_MAC:
            return root, lam, np.concatenate([q, lam * q]), score
    secant = _solve_speed(system, speed, slope, order, vector, eigenvalue, xtol)
    return None if secant is None else secant[:4]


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
    down = [leading_block(system, n, check=False) for n in ns if n < top]
    up = [leading_block(system, n, check=False) for n in reversed(ns) if n > top]
    speeds = np.full((len(ns), len(critical)), np.nan)
    lams = np.full((len(ns), len(critical)), np.nan, dtype=complex)
    for j, c in enumerate(critical):
        lam, vec = _start_vector(start, c)
        s_down, l_down = _follow_one(c, lam, vec, start, down, xtol)
        s_up, l_up = _follow_one(c, lam, vec, start, up, xtol)
        speeds[:, j] = np.concatenate([s_up[::-1], s_down])
        lams[:, j] = np.concatenate([l_up[::-1], l_down])
    return np.array(ns), speeds, lams


def follow_eigenvalues(system, speed, terms, modes=None):
    """Eigenvalues at one ``speed`` of the leading-block models, each mode followed by MAC.

    Returns ``(terms (t,), eigenvalues (t, k))`` for the ``modes`` (indices into the
    half spectrum of ``system``, default all); NaN once a mode is lost. One
    eigen-decomposition per size; each mode is matched to the eigenvector most like
    its larger-model eigenvector restricted to the kept coordinates.
    """
    from .campbell import mac
    from .eigen import eigensolve, half_spectrum

    check_hierarchical(system)
    lam, vec = eigensolve(system, speed)
    idx = half_spectrum(lam)
    lam, vec = lam[idx], vec[:, idx]
    modes = list(range(lam.size) if modes is None else modes)
    ns = sorted({int(n) for n in terms}, reverse=True)
    out = np.full((len(ns), len(modes)), np.nan, dtype=complex)
    ref_lam, ref_vec = lam[modes], vec[:, modes]
    alive = np.ones(len(modes), dtype=bool)
    big = system
    for i, n in enumerate(ns):
        sub = leading_block(system, n, check=False)
        ref_vec = ref_vec[_state_indices(big, sub)]
        lam, vec = eigensolve(sub, speed)
        idx = half_spectrum(lam)
        lam, vec = lam[idx], vec[:, idx]
        score = mac(sub, ref_vec, vec)
        scale = np.maximum(np.abs(ref_lam), 1.0)[:, None]
        pick = np.argmax(score - 1e-3 * np.abs(ref_lam[:, None] - lam[None, :]) / scale, axis=1)
        best = score[np.arange(len(modes)), pick]
        alive &= best >= LOST_MAC
        for j in np.nonzero(alive)[0]:
            out[i, j] = lam[pick[j]]
        ref_lam = np.where(alive, lam[pick], ref_lam)
        ref_vec = np.where(alive[None, :], vec[:, pick], ref_vec)
        big = sub
    return np.array(ns), out
