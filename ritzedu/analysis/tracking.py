"""Mode tracking: which mode at one speed (or one model size) continues a mode of another.

A mode is recognised by its eigenvector, not by its place in a sorted list, so that branches
that cross or veer keep their identity (theory: docs/theory/state_space.md). The measure is the
mass-weighted modal assurance criterion of the displacement parts q of state vectors [q; q_t]:

    MAC(a, b) = |a^H M b|^2 / ((a^H M a)(b^H M b)),   0 <= MAC <= 1,

1 for the same shape (whatever the complex scale), 0 for M-orthogonal shapes. Ties between
(nearly) degenerate modes of equal MAC, e.g. the y and z modes of an isotropic rotor at
zero speed, are broken by a small eigenvalue-distance term, TIE_BREAK |lambda - lambda_ref| /
max(|lambda_ref|, 1), which never outweighs a real difference of shape.

Everything that follows modes goes through this module: Campbell branches (:func:`match`,
Hungarian assignment), critical speeds and onset speeds (:func:`follow` at each trial speed),
the leading-block continuation over model sizes (:func:`best_match`), the explorers.
"""

from __future__ import annotations

import numpy as np

__all__ = ["TIE_BREAK", "LOST_MAC", "mac", "modes", "match", "best_match", "follow"]

#: weight of the eigenvalue-distance term that separates modes of equal MAC
TIE_BREAK = 1e-3
#: a mode whose best MAC with its reference falls below this is "lost" (not the same mode)
LOST_MAC = 0.5


def _mass(system):
    """The mass matrix of the MAC: ``system.M``; an array is taken as the mass itself, None as I."""
    if system is None or isinstance(system, np.ndarray):
        return system
    return system.M


def _weighted(mass, q):
    from .eigen import real_matmul

    return q if mass is None else real_matmul(mass, q)


def mac(system, a, b):
    """Mass-weighted MAC between state vectors ``a`` (2n, i) and ``b`` (2n, j): shape (i, j).

    ``system`` gives the mass matrix M (n, n) (a RitzSystem, an array, or None for I); only the
    first n rows (the displacements q) of ``a`` and ``b`` are used, so (n, k) arrays serve too.
    1-D vectors are taken as single columns.
    """
    mass = _mass(system)
    a = np.asarray(a)
    b = np.asarray(b)
    a = a[:, None] if a.ndim == 1 else a
    b = b[:, None] if b.ndim == 1 else b
    n = a.shape[0] if mass is None else mass.shape[0]
    qa, qb = a[:n], b[:n]
    Mb = _weighted(mass, qb)
    cross = np.abs(qa.conj().T @ Mb) ** 2
    na = np.sum(qa.conj() * _weighted(mass, qa), axis=0).real
    nb = np.sum(qb.conj() * Mb, axis=0).real
    with np.errstate(divide="ignore", invalid="ignore"):
        out = cross / np.outer(na, nb)
    return np.where(np.isfinite(out), out, 0.0)


def modes(system, speed):
    """One eigenvalue per conjugate pair at ``speed``, ascending frequency, with its right
    eigenvector: ``(lam (n,), vectors (2n, n))`` (see :func:`~ritzedu.analysis.eigen.half_spectrum`)."""
    from .eigen import eigensolve, half_spectrum

    lam, vec = eigensolve(system, speed)
    idx = half_spectrum(lam)
    return lam[idx], vec[:, idx]


def _score(system, ref_vectors, ref_eigenvalues, vectors, eigenvalues):
    """MAC (r, k) and the tie-broken score used for the choice."""
    score = mac(system, ref_vectors, vectors)
    if ref_eigenvalues is None:
        return score, score
    ref = np.atleast_1d(np.asarray(ref_eigenvalues))
    scale = np.maximum(np.abs(ref), 1.0)[:, None]
    dist = np.abs(ref[:, None] - np.asarray(eigenvalues)[None, :]) / scale
    return score, score - TIE_BREAK * dist


def match(system, prev_vectors, prev_eigenvalues, vectors, eigenvalues):
    """Permutation ``p`` so that column ``p[k]`` of ``vectors`` continues column k of ``prev_vectors``.

    One-to-one (Hungarian assignment, ``scipy.optimize.linear_sum_assignment``) maximising the
    summed tie-broken MAC; both sets have the same number of columns.
    """
    from scipy.optimize import linear_sum_assignment

    _, score = _score(system, prev_vectors, prev_eigenvalues, vectors, eigenvalues)
    rows, cols = linear_sum_assignment(-score)
    perm = np.empty_like(cols)
    perm[rows] = cols
    return perm


def best_match(system, ref_vectors, ref_eigenvalues, vectors, eigenvalues):
    """For each reference column, the index of the most similar column of ``vectors`` and its MAC.

    Not one-to-one (each reference chooses on its own): ``(indices (r,), mac (r,))``.
    ``ref_eigenvalues`` (r,) or None (no tie-break).
    """
    score, tied = _score(system, ref_vectors, ref_eigenvalues, vectors, eigenvalues)
    pick = np.argmax(tied, axis=1)
    return pick, score[np.arange(score.shape[0]), pick]


def follow(system, speed, reference_vector, reference_eigenvalue=None, solver=None):
    """The one mode at ``speed`` that continues a reference mode: ``(eigenvalue, vector)``.

    ``reference_vector`` is a state vector (2n,) of ``system`` (from another speed or size);
    the mode of largest MAC with it is taken, ties broken by the distance to
    ``reference_eigenvalue`` when given. ``solver(speed) -> (lam, vectors)`` replaces the full
    half spectrum of :func:`modes` (e.g. a reduced model's).
    """
    lam, vec = (solver or (lambda s: modes(system, s)))(speed)
    ref_lam = None if reference_eigenvalue is None else [reference_eigenvalue]
    pick, _ = best_match(system, np.asarray(reference_vector)[:, None], ref_lam, vec, lam)
    k = int(pick[0])
    return lam[k], vec[:, k]
