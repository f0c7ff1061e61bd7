"""A Campbell sweep fast enough for a slider: reduced diagram, full-model critical speeds.

The explorers must redraw within ~100 ms, but one full eigen-solve of the 8N state
matrix at N = 10 already costs a few ms, so a 100-speed :func:`ritzedu.campbell`
cannot be redone per slider move. This module splits the work in two:

* **The diagram** is drawn from a modal reduction of the Ritz model: the
  undamped, non-spinning modes of ``K(0) u = w^2 M u`` (a Ritz subspace of the
  Ritz subspace) with ``w`` up to ``cutoff`` times the top of the plot are kept
  (``Phi^T M Phi = I``), and M, C, G1, K are projected onto them. The reduced
  state matrix A_r = [[0, I], [-K_r, -(C_r + Omega G_r)]] (SPEC section 5) is
  small, so the sweep over all speeds is cheap. Branches are followed by mode
  identity (MAC of the reduced displacement parts plus Hungarian assignment),
  as in :func:`ritzedu.campbell`.
* **The critical speeds** are then solved on the *full* model: each sign change
  of Im(lambda) - Omega on the reduced grid seeds a secant iteration on
  Im(lambda(Omega)) - Omega, where lambda is the full state matrix's eigenvalue
  (``RitzSystem.state_matrix``) found by shifted inverse iteration from the
  reduced prediction. The table therefore holds the same numbers as
  ``ritzedu.campbell(...).critical_speeds()`` (to ~1e-10 in speed); the drawn
  curves differ from the full ones by the reduction error (relative ~1e-3 at
  most for lee2002 with the default cutoff 4, under a pixel).

All quantities are dimensionless (SPEC section 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh, lu_factor, lu_solve
from scipy.optimize import brentq, linear_sum_assignment

from ..analysis import CriticalSpeed, CriticalSpeeds, damping_ratio, log_decrement
from ..analysis.eigen import classify_modes, half_spectrum

__all__ = ["ReducedModel", "CampbellSweep", "sweep"]


@dataclass
class ReducedModel:
    """The Ritz model projected on its ``m`` lowest undamped, non-spinning modes.

    ``basis`` (n, m) maps reduced coordinates to q (``basis.T @ M @ basis = I``);
    ``K, C, G1`` are (m, m). Speed-dependent bearings are re-projected per speed.
    """

    system: object
    basis: np.ndarray
    K: np.ndarray
    C: np.ndarray
    G1: np.ndarray

    @classmethod
    def of(cls, system, top: float, cutoff: float = 4.0, minimum: int = 8) -> "ReducedModel":
        """Keep the modes with w <= ``cutoff * top`` (at least ``minimum`` of them)."""
        w2, phi = eigh(system.K(0.0), system.M)
        keep = max(int(np.sum(w2 <= (cutoff * top) ** 2)), min(minimum, system.n))
        basis = phi[:, :keep]
        return cls(system, basis, *cls._project(system, basis, 0.0), basis.T @ system.G1 @ basis)

    @staticmethod
    def _project(system, basis, speed):
        return basis.T @ system.K(speed) @ basis, basis.T @ system.C(speed) @ basis

    @property
    def m(self) -> int:
        return self.basis.shape[1]

    def state_matrix(self, speed: float) -> np.ndarray:
        """A_r(speed), shape (2m, 2m)."""
        m = self.m
        K, C = self._project(self.system, self.basis, speed) if self.system.speed_dependent else (self.K, self.C)
        A = np.zeros((2 * m, 2 * m))
        A[:m, m:] = np.eye(m)
        A[m:, :m] = -K
        A[m:, m:] = -(C + float(speed) * self.G1)
        return A

    def modes(self, speed: float):
        """One eigenvalue per conjugate pair and its reduced displacement vector: (m,), (m, m)."""
        lam, vec = np.linalg.eig(self.state_matrix(speed))
        idx = half_spectrum(lam)
        return lam[idx], vec[: self.m, idx]

    def all_modes(self, speeds):
        """:meth:`modes` at every speed, one batched eigen-solve: (s, m) and (s, m, m)."""
        if self.system.speed_dependent:
            stack = np.stack([self.state_matrix(speed) for speed in speeds])
        else:  # A_r(Omega) = A_r(0) + Omega dA, dA holding -G_r
            base, step = self.state_matrix(0.0), self.state_matrix(1.0)
            step -= base
            stack = base[None] + np.asarray(speeds, dtype=float)[:, None, None] * step[None]
        lam, vec = np.linalg.eig(stack)
        out_lam = np.empty((len(speeds), self.m), dtype=complex)
        out_vec = np.empty((len(speeds), self.m, self.m), dtype=complex)
        for i in range(len(speeds)):
            idx = half_spectrum(lam[i])
            out_lam[i], out_vec[i] = lam[i, idx], vec[i, : self.m, idx].T
        return out_lam, out_vec


def _mac(a, b):
    """MAC between reduced displacement vectors (mass matrix = identity): (i, j)."""
    cross = np.abs(a.conj().T @ b) ** 2
    return cross / np.outer(np.sum(np.abs(a) ** 2, 0), np.sum(np.abs(b) ** 2, 0))


def _follow(prev_vec, prev_lam, vec, lam):
    """Permutation continuing the previous speed's branches (MAC, ties by eigenvalue distance)."""
    dist = np.abs(prev_lam[:, None] - lam[None, :]) / max(np.abs(prev_lam).max(), 1.0)
    rows, cols = linear_sum_assignment(-(_mac(prev_vec, vec) - 1e-3 * dist))
    perm = np.empty_like(cols)
    perm[rows] = cols
    return perm


class CampbellSweep:
    """Tracked reduced branches over ``speeds`` and the full model's 1X critical speeds.

    Attributes
    ----------
    speeds : (s,) spin speeds
    eigenvalues : (s, m) reduced eigenvalues, branch k in column k
    plotted : indices of branches whose frequency dips below ``top``
    whirl : dict branch -> dominant whirl label ("forward", "backward", "mixed")
    critical : :class:`ritzedu.analysis.CriticalSpeeds` of the full model
    """

    def __init__(self, system, speeds, top=None, cutoff=4.0, xtol=1e-10):
        self.system = system
        self.speeds = np.asarray(speeds, dtype=float)
        self.top = float(top if top is not None else 1.1 * self.speeds[-1])
        self.reduced = ReducedModel.of(system, self.top, cutoff)
        self._xtol = xtol
        self._track()
        self.critical = CriticalSpeeds(self._critical(), system)

    @property
    def frequencies(self):
        return self.eigenvalues.imag

    def _track(self):
        s, m = self.speeds.size, self.reduced.m
        self.eigenvalues = np.empty((s, m), dtype=complex)
        self.vectors = np.empty((s, m, m), dtype=complex)
        lam_all, vec_all = self.reduced.all_modes(self.speeds)
        prev = None
        for i in range(s):
            lam, vec = lam_all[i], vec_all[i]
            if prev is not None:
                perm = _follow(prev[1], prev[0], vec, lam)
                lam, vec = lam[perm], vec[:, perm]
            self.eigenvalues[i], self.vectors[i] = lam, vec
            prev = (lam, vec)
        self.plotted = [k for k in range(m) if self.frequencies[:, k].min() <= self.top]
        self.whirl = {}
        positive = self.speeds > 0 if np.any(self.speeds > 0) else np.ones(s, bool)
        for k in self.plotted:
            q = self.reduced.basis @ self.vectors[positive, :, k].T
            labels = list(classify_modes(self.system, q)[1])
            self.whirl[k] = max(("forward", "backward", "mixed"), key=labels.count)

    # -- full-model critical speeds ---------------------------------------------------
    def _predict(self, speed, ref):
        """Reduced eigenvalue and vector at ``speed`` of the branch matching ``ref`` (m,)."""
        lam, vec = self.reduced.modes(speed)
        k = int(np.argmax(_mac(ref[:, None], vec)[0]))
        return lam[k], vec[:, k]

    def _full_eigenvalue(self, speed, shift, x):
        """Eigenvalue of the full A(speed) nearest ``shift`` and its vector, from the guess ``x`` (2n,).

        Shifted inverse iteration with the shift updated each step (Rayleigh-quotient
        style, on the inverse); falls back to the nearest of the full spectrum.
        """
        A = self.system.state_matrix(speed).astype(complex)
        eye = np.eye(A.shape[0])
        lam = complex(shift)
        for _ in range(8):
            y = lu_solve(lu_factor(A - lam * eye, check_finite=False), x, check_finite=False)
            new = lam + (x.conj() @ x) / (x.conj() @ y)
            x = y / np.linalg.norm(y)
            if abs(new - lam) <= 1e-13 * max(abs(new), 1.0):
                return new, x
            lam = new
        all_lam, all_vec = np.linalg.eig(A)  # did not settle: the nearest of the full spectrum
        k = int(np.argmin(np.abs(all_lam - shift)))
        return complex(all_lam[k]), all_vec[:, k]

    def _gap(self, speed, ref):
        """Full-model eigenvalue and vector at ``speed`` of the branch ``ref``, seeded by the reduced model."""
        lam_r, vec_r = self._predict(speed, ref)
        q = self.reduced.basis @ vec_r
        return self._full_eigenvalue(speed, lam_r, np.concatenate([q, lam_r * q]))

    def _critical(self):
        found = []
        gap = self.frequencies - self.speeds[:, None]
        for k in self.plotted:
            g = gap[:, k]
            for i in np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)[0]:
                root = self._refine(i, k, g)
                if root is not None:
                    found.append(root)
        return found

    def _secant(self, a, b, x0, lam0, vec):
        """Secant on Im(lambda) - Omega from x0, each shift extrapolated from the last two."""
        x1 = x0 + 1e-4 * (b - a)
        lam1, vec = self._full_eigenvalue(x1, lam0, vec)
        for _ in range(12):
            f0, f1 = lam0.imag - x0, lam1.imag - x1
            if f1 == f0:
                return None
            x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
            if not (a - (b - a) <= x2 <= b + (b - a)):
                return None
            lam2, vec = self._full_eigenvalue(x2, lam1 + (lam1 - lam0) * (x2 - x1) / (x1 - x0), vec)
            x0, lam0, x1, lam1 = x1, lam1, x2, lam2
            if abs(x1 - x0) <= self._xtol * max(1.0, abs(x1)):
                return x1, lam1
        return None

    def _refine(self, i, k, g):
        a, b = self.speeds[i], self.speeds[i + 1]
        ref = self.vectors[i, :, k]
        x0 = a + (b - a) * g[i] / (g[i] - g[i + 1])
        found = self._secant(a, b, x0, *self._gap(x0, ref))
        if found is not None:
            root, lam = found
            lam_r, vec_r = self.reduced.modes(root)
            mine = int(np.argmax(_mac(ref[:, None], vec_r)[0]))
            if int(np.argmin(np.abs(lam_r - lam))) != mine:
                found = None  # the iteration slid onto a neighbouring branch
        if found is None:  # fall back to a bracketed solve, re-identifying the branch each time
            def f(speed):
                return self._gap(speed, ref)[0].imag - speed

            if np.sign(f(a)) == np.sign(f(b)):
                return None
            root = brentq(f, a, b, xtol=self._xtol)
            lam = self._gap(root, ref)[0]
            lam_r, vec_r = self.reduced.modes(root)
            mine = int(np.argmax(_mac(ref[:, None], vec_r)[0]))
        ratio, label = classify_modes(self.system, (self.reduced.basis @ vec_r[:, mine])[:, None])
        return CriticalSpeed(float(root), 1, int(k), complex(lam), float(log_decrement(lam)),
                             float(damping_ratio(lam)), str(label[0]), float(ratio[0]))


def sweep(system, speeds, top=None, cutoff=4.0) -> CampbellSweep:
    """Reduced Campbell branches and full-model 1X critical speeds of ``system`` over ``speeds``."""
    return CampbellSweep(system, speeds, top, cutoff)
