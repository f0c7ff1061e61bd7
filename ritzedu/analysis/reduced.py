"""A Campbell sweep fast enough for a slider: reduced diagram, full-model critical speeds.

The explorers must redraw within ~100 ms, but one full eigen-solve of the 8N state
matrix at N = 10 already costs a few ms, so a 100-speed :func:`ritzedu.campbell`
cannot be redone per slider move. This module splits the work in two:

* **The diagram** is drawn from a modal reduction of the Ritz model: the
  undamped, non-spinning modes of ``K(0) u = w^2 M u`` (a Ritz subspace of the
  Ritz subspace) with ``w`` up to ``cutoff`` times the top of the plot are kept
  (``Phi^T M Phi = I``), and M, C, G1, K are projected onto them. When the bearings change with
  speed, the modes of sym K at the first and at the last speed of the sweep are pooled (a
  fluid-film bearing that stiffens tenfold moves the modes out of the span of those at rest:
  on such a rotor, tests/test_reduced.py, the pooled basis follows the branches 50 times better). The reduced
  state matrix A_r = [[0, I], [-K_r, -(C_r + Omega G_r)]] (theory: docs/theory/state_space.md) is
  small, so the sweep over all speeds is cheap. Branches are followed by mode
  identity (:func:`ritzedu.analysis.tracking.match` on the reduced displacement
  parts, whose mass matrix is I), as in :func:`ritzedu.campbell`.
* **The critical speeds** are then solved on the *full* model by the core's
  :func:`~ritzedu.analysis.crossing.critical_crossing`: each sign change of
  Im(lambda) - Omega on the reduced grid gives a bracket (widened by a grid step)
  and a reference mode (the reduced eigenvector lifted to the full coordinates),
  refined by Newton's method with the mode followed by MAC. The table therefore holds
  the same numbers as ``ritzedu.campbell(...).critical_speeds()`` (to ~1e-10 in speed),
  by the same rule (overdamped and rigid-body modes left out); the drawn
  curves differ from the full ones by the reduction error (relative ~1e-3 at
  most for lee2002 with the default cutoff 4, under a pixel).

All quantities are dimensionless (theory: docs/theory/scaling.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh

from .critical import CriticalSpeeds, critical_speed
from .crossing import critical_crossing, sign_brackets
from .eigen import classify_modes, half_spectrum, rigid_body_mask
from .tracking import match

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
    def of(cls, system, top: float, cutoff: float = 4.0, minimum: int = 8, at=(0.0,)) -> "ReducedModel":
        """Keep the modes with w <= ``cutoff * top`` (at least ``minimum`` of them).

        ``at``: the speeds whose undamped, non-spinning modes, of sym(K(speed)) u = w^2 M u, are
        pooled (for speed-dependent bearings, the ends of a sweep: a bearing that stiffens tenfold
        over the range changes the modes more than the modes of one speed can follow). The pool is
        made M-orthonormal again (eigenvectors of its Gram matrix, twice; directions whose Gram
        eigenvalue is below 1e-10 of the largest, already held by the others, are dropped), so
        ``basis.T @ M @ basis = I`` still holds. One speed: its modes as they are.
        """
        at = tuple(float(a) for a in np.atleast_1d(np.asarray(at, dtype=float)))
        pool = []
        for speed in at:
            K = system.K(speed)
            w2, phi = eigh(0.5 * (K + K.T), system.M)
            keep = max(int(np.sum(w2 <= (cutoff * top) ** 2)), min(minimum, system.n))
            pool.append(phi[:, :keep])
        basis = pool[0]
        if len(pool) > 1:
            basis = np.hstack(pool)
            for _ in range(2):  # twice: the first pass leaves eps / (smallest kept Gram eigenvalue)
                gram, vectors = eigh(basis.T @ system.M @ basis)
                kept = gram > 1e-10 * gram[-1]
                basis = basis @ (vectors[:, kept] / np.sqrt(gram[kept]))
        return cls(system, basis, *cls._project(system, basis, at[0]), basis.T @ system.G1 @ basis)

    @staticmethod
    def _project(system, basis, speed):
        """basis^T K(speed) basis and basis^T C(speed) basis; for a system whose bearings change
        with speed, the shaft parts are projected once and the bearings through their rows
        (P basis)^T blockdiag(k_b) (P basis), without forming the full K(speed)."""
        if not (system.speed_dependent and hasattr(system, "bearing_blocks")):
            return basis.T @ system.K(speed) @ basis, basis.T @ system.C(speed) @ basis
        from ..assembly.system import spread

        key = ("reduced shaft", basis.shape, basis.tobytes())
        cache = system._cache
        if key not in cache:
            if len([k for k in cache if isinstance(k, tuple) and k[0] == "reduced shaft"]) >= 4:
                for stale in [k for k in cache if isinstance(k, tuple) and k[0] == "reduced shaft"]:
                    del cache[stale]
            cache[key] = (basis.T @ system.K_shaft @ basis, basis.T @ system.K_circ1 @ basis,
                          basis.T @ system.C_shaft @ basis, system.bearing_rows @ basis)
        k_shaft, k_circ, c_shaft, rows = cache[key]
        K, C = k_shaft + float(speed) * k_circ, c_shaft.copy()
        if system.bearing_models:
            k_blocks, c_blocks = system.bearing_blocks(speed)
            K = K + spread(rows, k_blocks)
            C = C + spread(rows, c_blocks)
        return K, C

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


class CampbellSweep:
    """Tracked reduced branches over ``speeds`` and the full model's 1X critical speeds.

    Attributes
    ----------
    speeds : (s,) spin speeds
    eigenvalues : (s, m) reduced eigenvalues, branch k in column k
    plotted : indices of branches whose frequency dips below ``top``
    whirl : dict branch -> dominant whirl label ("forward", "backward", "mixed")
    critical : :class:`ritzedu.analysis.CriticalSpeeds` of the full model, by the same rule as
        :meth:`CampbellResult.critical_speeds` (overdamped and rigid-body modes left out)
    """

    def __init__(self, system, speeds, top=None, cutoff=4.0, xtol=1e-10):
        self.system = system
        self.speeds = np.asarray(speeds, dtype=float)
        self.top = float(top if top is not None else 1.1 * self.speeds[-1])
        # speed-dependent bearings: the modes at both ends of the sweep (see ReducedModel.of)
        at = (self.speeds[0], self.speeds[-1]) if system.speed_dependent and self.speeds.size > 1 else (0.0,)
        self.reduced = ReducedModel.of(system, self.top, cutoff, at=at)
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
            if prev is not None:  # reduced coordinates are M-orthonormal: the MAC's mass is I
                perm = match(None, prev[1], prev[0], vec, lam)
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
    def _critical(self):
        found = []
        gap = self.frequencies - self.speeds[:, None]
        for k in self.plotted:
            g = gap[:, k]
            for i, j in sign_brackets(g):  # an exact zero on a grid speed is a crossing too
                c = self._refine(i, j, k, g)
                if c is not None and not c.overdamped:
                    found.append(c)
        return found

    def _refine(self, i, j, k, g):
        """The full model's crossing seeded by reduced branch k on [speeds[i], speeds[j]]: the
        bracket is widened by one grid step each side (the reduction moves crossings slightly)."""
        s = self.speeds
        a, b = s[max(i - 1, 0)], s[min(j + 1, s.size - 1)]
        lam_r = self.eigenvalues[i, k]
        q = self.reduced.basis @ self.vectors[i, :, k]
        t = g[i] / (g[i] - g[j])
        guess = s[i] + (s[j] - s[i]) * t
        lam_g = (1 - t) * lam_r + t * self.eigenvalues[j, k]  # the reduced model's prediction
        ref = np.concatenate([q, lam_r * q])
        got = critical_crossing(self.system, a, b, ref, 1, self._xtol, lam_r, guess=guess, start=(lam_g, ref))
        if got is None:
            return None
        root, lam, vec = got
        if rigid_body_mask(self.system, root, np.array([lam]), vec[:, None])[0]:
            return None
        return critical_speed(self.system, root, 1, k, lam, vec)


def sweep(system, speeds, top=None, cutoff=4.0) -> CampbellSweep:
    """Reduced Campbell branches and full-model 1X critical speeds of ``system`` over ``speeds``."""
    return CampbellSweep(system, speeds, top, cutoff)
