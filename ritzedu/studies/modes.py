"""The eigen-solve behind a sensitivity: eigenvalues, right eigenvectors and left ones, cheaply.

Only the lower half y_j of each bi-orthonormal left eigenvector enters the
derivative -y_j^T (lambda_j^2 M' + lambda_j D' + K') q_j (see
:mod:`ritzedu.studies.sensitivity`). With Phi the right eigenvector matrix of
A = S^{-1} R, PhiL = S^{-T} Phi^{-T} is bi-orthonormal (PhiL^T S Phi = I,
theory: docs/theory/state_space.md, Eq. 28), and for both state-space forms
(S = [[-K, 0], [0, M]] or diag(I, M)) its lower half is y = M^{-1} (Phi^{-T})_lower.
So one right eigen-solve and one linear solve with Phi^T (for the modes asked)
replace the separate left eigen-solve. Where the selected eigenvalues are
repeated (a cluster whose vectors LAPACK may return nearly parallel), the full
:class:`~ritzedu.analysis.modal.ModalResult` with its cluster repair is used instead.
"""

from __future__ import annotations

import numpy as np

__all__ = ["Modes", "left_lower"]


class Modes:
    """Eigenvalues ``all_eigenvalues`` (2n,), right eigenvectors ``all_vectors`` (2n, 2n) at ``speed``,
    ``index`` (one per conjugate pair, ascending frequency) and :meth:`left_lower`."""

    def __init__(self, system, speed):
        from ..analysis.eigen import _clusters, eigensolve, half_spectrum

        self.system = system
        self.speed = float(speed)
        self.all_eigenvalues, self.all_vectors = eigensolve(system, self.speed)
        self.index = half_spectrum(self.all_eigenvalues)
        self._repeated = {int(i) for group in _clusters(self.all_eigenvalues) for i in group}
        self._modal = None

    @property
    def eigenvalues(self):
        return self.all_eigenvalues[self.index]

    @property
    def vectors(self):
        return self.all_vectors[:, self.index]

    def modal(self):
        """The full ModalResult (left eigen-solve, cluster repair), built once when needed."""
        if self._modal is None:
            from ..analysis.modal import ModalResult

            self._modal = ModalResult(self.system, self.speed)
        return self._modal

    def left_lower(self, index):
        """Lower halves y (n, k) of the bi-orthonormal left eigenvectors of modes ``index``."""
        index = np.asarray(index)
        if self._repeated & set(index.tolist()):
            return self.modal().all_left_vectors[self.system.n:, index]
        n = self.system.n
        unit = np.zeros((2 * n, index.size))
        unit[index, np.arange(index.size)] = 1.0
        W = np.linalg.solve(self.all_vectors.T, unit)[n:]
        return np.linalg.solve(self.system.M, W.real) + 1j * np.linalg.solve(self.system.M, W.imag)


def left_lower(modes, index):
    """y (n, k) for a :class:`Modes` or a ModalResult (its own left eigenvectors)."""
    if hasattr(modes, "left_lower"):
        return modes.left_lower(index)
    return modes.all_left_vectors[modes.system.n:, np.asarray(index)]
