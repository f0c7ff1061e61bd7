"""Campbell diagram: whirl frequencies against spin speed, branches tracked by mode identity.

Branches are followed from one speed to the next by assigning modes so that the
summed modal assurance criterion of the eigenvectors is largest (Hungarian
assignment, ``scipy.optimize.linear_sum_assignment``), not by sorting, so that
branches that cross or veer keep their labels (SPEC section 5). The MAC uses
the mass inner product of the displacement parts:
MAC_ij = |q_i^H M q_j|^2 / ((q_i^H M q_i)(q_j^H M q_j)).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..tables import html_table, text_table
from .eigen import EigenvalueQuantities, classify_modes, eigensolve, half_spectrum, real_matmul

__all__ = ["mac", "CampbellResult", "campbell", "speed_grid"]


def mac(system, a, b):
    """Mass-weighted modal assurance criterion between state vectors ``a`` (2n, i) and ``b`` (2n, j)."""
    n = system.n
    qa, qb = a[:n], b[:n]
    Mb = real_matmul(system.M, qb)
    cross = np.abs(qa.conj().T @ Mb) ** 2
    na = np.sum(qa.conj() * real_matmul(system.M, qa), axis=0).real
    nb = np.sum(qb.conj() * Mb, axis=0).real
    return cross / np.outer(na, nb)


def _match(system, previous, lam_prev, vectors, lam):
    """Permutation p so that column p[k] of ``vectors`` continues column k of ``previous``."""
    score = mac(system, previous, vectors)
    # a small eigenvalue-distance term breaks ties between degenerate modes (e.g. at zero speed)
    scale = max(np.abs(lam_prev).max(), 1.0)
    dist = np.abs(lam_prev[:, None] - lam[None, :]) / scale
    rows, cols = linear_sum_assignment(-(score - 1e-3 * dist))
    perm = np.empty_like(cols)
    perm[rows] = cols
    return perm


def speed_grid(spec=None, max_speed=50.0, count=201):
    """Speeds from ``"START:STOP:COUNT"`` or a sequence; default ``linspace(0, max_speed, count)``
    (checked against the speed limit and the sweep budget: :func:`ritzedu._api.speed_grid`)."""
    from .._api import speed_grid as grid

    return grid(spec, max_speed, count)


class CampbellResult(EigenvalueQuantities):
    """Tracked eigenvalue branches over a speed grid.

    Attributes
    ----------
    speeds : (s,) dimensionless spin speeds
    eigenvalues : (s, b) complex, branch k at speed i (Im >= 0)
    vectors : (s, 2n, b) complex right eigenvectors (state), when kept
    whirl_ratios : (s, b); whirl : (s, b) labels
    frequencies, log_decrements, damping_ratios : (s, b)
    """

    def __init__(self, system, speeds, eigenvalues, vectors, whirl_ratios, whirl):
        self.system = system
        self.speeds = speeds
        self.eigenvalues = eigenvalues
        self.vectors = vectors
        self.whirl_ratios = whirl_ratios
        self.whirl = whirl

    @property
    def n_branches(self):
        return self.eigenvalues.shape[1]

    def branch_whirl(self, k):
        """Dominant whirl label of branch k over the speed range (majority of speeds > 0)."""
        from .._api import index

        k = index(k, self.n_branches, "branch", "branches")
        labels = list(self.whirl[self.speeds > 0, k]) or list(self.whirl[:, k])
        return max(("forward", "backward", "mixed"), key=labels.count)

    def critical_speeds(self, orders=(1,), branches=None, xtol=1e-10):
        """Crossings of the branches with the lines Im(lambda) = order * Omega (SPEC section 5)."""
        from .critical import critical_speeds

        return critical_speeds(self, orders=orders, branches=branches, xtol=xtol)

    def to_dict(self, branches=None):
        from .._api import index

        ks = range(self.n_branches) if branches is None else [
            index(k, self.n_branches, "branches", "branches") for k in branches]
        return {
            "speeds": self.speeds.tolist(),
            "branches": [
                {
                    "frequency": self.frequencies[:, k].tolist(),
                    "log_decrement": self.log_decrements[:, k].tolist(),
                    "whirl": [str(w) for w in self.whirl[:, k]],
                }
                for k in ks
            ],
        }

    def plot(self, ax=None, **kwargs):
        """The Campbell diagram (see :func:`ritzedu.plotting.plot_campbell`)."""
        from ..plotting import plot_campbell

        return plot_campbell(self, ax=ax, **kwargs)

    def _rows(self, count):
        k = min(count, self.n_branches)
        return [[j + 1, self.frequencies[0, j], self.frequencies[-1, j], self.branch_whirl(j)] for j in range(k)]

    _HEAD = ["branch", "freq. at first speed", "freq. at last speed", "whirl"]

    def __str__(self):
        return (f"Campbell diagram of {self.system.rotor.name!r}, speeds {self.speeds[0]:g} to "
                f"{self.speeds[-1]:g} ({self.speeds.size} points, {self.system.label})\n"
                + text_table(self._HEAD, self._rows(12)))

    def __repr__(self):
        return f"<CampbellResult {self.speeds.size} speeds x {self.n_branches} branches>"

    def _repr_html_(self):
        return html_table(self._HEAD, self._rows(12), caption=f"Campbell diagram ({self.system.label})")


def campbell(model, speeds=None, basis="free-free-eb", terms=10, max_speed=50.0, count=201,
             keep_vectors=True, **kwargs) -> CampbellResult:
    """Eigenvalue branches of ``model`` over ``speeds`` (default ``linspace(0, max_speed, count)``).

    ``model`` is a RitzSystem, Rotor, TOML path or example name; ``speeds`` is a
    ``"START:STOP:COUNT"`` string or an increasing sequence.
    """
    from .modal import as_system

    from .._budget import check_memory, sweep_bytes

    system = as_system(model, basis, terms, **kwargs)
    grid = speed_grid(speeds, max_speed, count)
    n = system.n
    check_memory(sweep_bytes(n, grid.size, points=system.nodes.size), f"a Campbell sweep of {grid.size} speeds "
                 f"({system.label}, {system.nodes.size} quadrature points)", "use fewer speeds or terms")
    lam_out = np.empty((grid.size, n), dtype=complex)
    vec_out = np.empty((grid.size, 2 * n, n), dtype=complex)
    prev_vec = prev_lam = None
    for i, speed in enumerate(grid):
        lam, vec = eigensolve(system, speed)
        idx = half_spectrum(lam)
        lam, vec = lam[idx], vec[:, idx]
        if prev_vec is not None:
            perm = _match(system, prev_vec, prev_lam, vec, lam)
            lam, vec = lam[perm], vec[:, perm]
        lam_out[i], vec_out[i] = lam, vec
        prev_vec, prev_lam = vec, lam
    ratios, labels = classify_modes(system, vec_out.transpose(1, 0, 2).reshape(2 * n, -1))
    ratios = ratios.reshape(grid.size, n)
    labels = np.asarray(labels, dtype=object).reshape(grid.size, n)
    return CampbellResult(system, grid, lam_out, vec_out if keep_vectors else None, ratios, labels)
