"""Campbell diagram: whirl frequencies against spin speed, branches tracked by mode identity.

Branches are followed from one speed to the next by assigning modes so that the summed
modal assurance criterion of the eigenvectors is largest (Hungarian assignment,
:func:`ritzedu.analysis.tracking.match`), not by sorting, so that branches that cross or veer
keep their labels (theory: docs/theory/state_space.md). The MAC uses the mass inner product of
the displacement parts: MAC_ij = |q_i^H M q_j|^2 / ((q_i^H M q_i)(q_j^H M q_j)).

The sweep is streamed: per speed it keeps the eigenvalues, whirl ratios and labels and a
rigid-body mask (:func:`~ritzedu.analysis.eigen.rigid_body_mask`); the eigenvectors of every
speed are kept only with ``keep_vectors=True`` (otherwise :meth:`CampbellResult.vectors_at`
recomputes one speed's exactly). The cost is estimated and checked against the budget of
``ritzedu.analysis.budget`` before anything is allocated.
"""

from __future__ import annotations

import numpy as np

from .._api import speed_arguments
from ..results import DEFAULT_BASIS, DEFAULT_TERMS, Result, freeze
from .eigen import (EigenvalueQuantities, check_trust, classify_modes, eigensolve, half_spectrum,
                    rigid_body_mask)
from .tracking import mac, match

__all__ = ["mac", "CampbellResult", "campbell", "speed_grid"]


def speed_grid(spec=None, max_speed=50.0, count=201, system=None):
    """Speeds from ``"START:STOP:COUNT"`` or a sequence; default ``linspace(0, max_speed, count)``.


    With ``system``, a sweep of that many speeds is checked against the budget
    (:func:`ritzedu.analysis.budget.check_sweep`). The speeds themselves are read and checked
    (every speed within ``ritzedu.limits.MAX_SPEED``, the count within the sweep budget, before
    the grid is built) by :func:`ritzedu._api.speed_grid`.
    """
    from .._api import speed_grid as grid
    from .budget import check_sweep

    def check(num):
        if system is not None:
            check_sweep(f"a sweep of {num} speeds on {system.n} coordinates", num, system.n)

    return grid(spec, max_speed, count, before=check)


class CampbellResult(Result, EigenvalueQuantities):
    """Tracked eigenvalue branches over a speed grid.

    Made by :func:`~ritzedu.campbell`: at each speed the state-space eigenproblem (theory:
    docs/theory/state_space.md, Eq. (7.3)) is solved and the modes are matched to the previous
    speed's by their eigenvectors, so column k is one branch followed through crossings;
    frequencies and log decrements as in Eq. (7.6), whirl as in docs/theory/whirl.md, Eq. (8.2).
    Everything is dimensionless (frequencies and speeds in units of 1/tau); ``table()`` and
    ``to_dict()`` add Hz, rad/s and rpm when the rotor has scales.

    Parameters
    ----------
    system : RitzSystem
        The assembled model the eigenvalues belong to.
    speeds : array_like of float, shape (s,)
        Dimensionless spin speeds Omega, increasing, >= 0.
    eigenvalues : ndarray of complex, shape (s, b)
        Eigenvalue of branch k at speed i, Im >= 0.
    vectors : ndarray of complex, shape (s, 2n, b), or None
        Right (state) eigenvectors, or None when they are recomputed on demand.
    whirl_ratios : ndarray of float, shape (s, b)
        Whirl ratio of each branch at each speed, -1 (backward) to 1 (forward).
    whirl : ndarray of str, shape (s, b)
        ``"forward"``, ``"backward"`` or ``"mixed"``.
    rigid : ndarray of bool, shape (s, b), optional
        True for rigid-body modes (no strain energy within round-off); default all False.

    Attributes
    ----------
    speeds, eigenvalues, vectors, whirl_ratios, whirl, rigid : ndarray
        The arrays above, read-only.
    frequencies : ndarray of float, shape (s, b)
        Whirl frequencies Im(lambda), dimensionless (inherited).
    log_decrements : ndarray of float, shape (s, b)
        Logarithmic decrements -2 pi Re(lambda)/Im(lambda) (inherited; inf where Im = 0).
    damping_ratios : ndarray of float, shape (s, b)
        Damping ratios -Re(lambda)/abs(lambda) (inherited).

    See Also
    --------
    ritzedu.campbell : computes it.
    ritzedu.find_critical_speeds : the crossings with the 1X line from a model.
    ritzedu.plotting.plot_campbell : what ``plot()`` draws.

    Examples
    --------
    >>> import ritzedu as rz
    >>> diagram = rz.campbell("lee2002", max_speed=20, count=21, terms=6)
    >>> diagram.n_branches, diagram.speeds.size
    (24, 21)
    >>> diagram.branch_whirl(0)
    'backward'
    >>> [f"{c.speed:.3f}" for c in diagram.critical_speeds()][:2]
    ['4.049', '4.193']
    >>> print(diagram.table(rows=2))  # inherited from ritzedu.results.Result
    branch  freq. at first speed  freq. at last speed  Hz at first  Hz at last     whirl
    ...
         1               4.06422               3.8947      404.275     387.413  backward
         2               4.17694              4.34836      415.488      432.54   forward
    """

    def __init__(self, system, speeds, eigenvalues, vectors, whirl_ratios, whirl, rigid=None):
        self.system = system
        self.speeds = freeze(np.asarray(speeds, dtype=float))
        self.eigenvalues = freeze(eigenvalues)
        self.vectors = freeze(vectors)
        self.whirl_ratios = freeze(whirl_ratios)
        self.whirl = freeze(whirl)
        self.rigid = freeze(np.zeros(eigenvalues.shape, dtype=bool) if rigid is None else rigid)

    @property
    def n_branches(self):
        """Number of tracked branches b (int)."""
        return self.eigenvalues.shape[1]

    def vectors_at(self, i):
        """Right eigenvectors (2n, b) of the branches at speed index ``i`` (kept, or recomputed:
        the same eigensolve gives the same eigenvalues, each branch takes its own).

        Parameters
        ----------
        i : int
            Index into ``speeds``, 0 to s - 1.

        Returns
        -------
        ndarray of complex, shape (2n, b)
            Column k is branch k's state eigenvector at ``speeds[i]``.

        Raises
        ------
        UsageError
            ``i`` is not a whole number; AnalysisError: not from 0 to s - 1.
        """
        from .._api import index

        i = index(i, len(self.speeds), "i", "speeds")
        if self.vectors is not None:
            return self.vectors[i]
        lam, vec = eigensolve(self.system, self.speeds[i])
        idx = half_spectrum(lam)
        lam, vec = lam[idx], vec[:, idx]
        pick = np.argmin(np.abs(self.eigenvalues[i][:, None] - lam[None, :]), axis=1)
        return vec[:, pick]

    def branch_whirl(self, k):
        """Dominant whirl label of branch k over the speed range (majority of speeds > 0).

        Parameters
        ----------
        k : int
            0-based branch index, 0 to b - 1.

        Returns
        -------
        str
            ``"forward"``, ``"backward"`` or ``"mixed"``.

        Raises
        ------
        UsageError
            When ``k`` is not a branch index.
        """
        from .._api import index

        k = index(k, self.n_branches, "branch", "branches")
        labels = list(self.whirl[self.speeds > 0, k]) or list(self.whirl[:, k])
        return max(("forward", "backward", "mixed"), key=labels.count)

    def critical_speeds(self, orders=(1,), branches=None, xtol=1e-10, all_modes=False):
        """Crossings of the branches with the lines Im(lambda) = order * Omega (see
        ``ritzedu.analysis.critical.critical_speeds``: overdamped modes only with ``all_modes``).

        Parameters
        ----------
        orders : sequence of int, default (1,)
            Orders n of the lines Im(lambda) = n Omega (1: synchronous, 1X), each >= 1.
        branches : sequence of int, optional
            0-based branches to search (default all).
        xtol : float, default 1e-10
            Tolerance of each crossing in dimensionless speed, > 0.
        all_modes : bool, default False
            Also report overdamped modes (damping ratio >= 0.9 at the crossing).

        Returns
        -------
        CriticalSpeeds
            The crossings, by increasing speed (theory: docs/theory/whirl.md).

        Raises
        ------
        UsageError
            ``xtol`` is not a positive finite number, or ``all_modes`` not True or False.
        """
        from .critical import critical_speeds

        return critical_speeds(self, orders=orders, branches=branches, xtol=xtol, all_modes=all_modes)

    def to_dict(self, branches=None):
        """Strict JSON data: speeds and, per branch, frequency, log_decrement (null where
        infinite: a non-oscillating mode), whirl and rigid_body. When the model has scales, also
        speeds_rad_s and speeds_rpm, and per branch frequency_rad_s and frequency_hz.

        Parameters
        ----------
        branches : sequence of int, optional
            0-based branches to include (default all).

        Returns
        -------
        dict
            JSON-safe data (lists, numbers, str, None).
        """
        from ..results import jsonable
        from ..units import frequency_fields, speed_fields

        from .._validate import indices

        ks = indices(branches, self.n_branches, "branches", "branches")
        scales = self.system.rotor.scales
        return jsonable({
            "speeds": self.speeds,
            **speed_fields("speeds", self.speeds, scales),
            "branches": [
                {
                    "frequency": self.frequencies[:, k],
                    **frequency_fields("frequency", self.frequencies[:, k], scales),
                    "log_decrement": self.log_decrements[:, k],
                    "whirl": [str(w) for w in self.whirl[:, k]],
                    "rigid_body": bool(self.rigid[:, k].all()),
                }
                for k in ks
            ],
        })

    def _data(self):
        return self.to_dict()

    def _plot(self, ax, **kwargs):
        from ..plotting import plot_campbell

        return plot_campbell(self, ax=ax, **_checked_branches(kwargs, self.n_branches))

    def _columns(self):
        si = ["Hz at first", "Hz at last"] if self.system.rotor.scales is not None else []
        return ["branch", "freq. at first speed", "freq. at last speed", *si, "whirl"]

    def _rows(self):
        scales = self.system.rotor.scales
        return [[j + 1, self.frequencies[0, j], self.frequencies[-1, j],
                 *([scales.hz(self.frequencies[0, j]), scales.hz(self.frequencies[-1, j])] if scales else []),
                 self.branch_whirl(j)] for j in range(self.n_branches)]

    _display_rows = 12

    def _title(self):
        scales = self.system.rotor.scales
        si = (f" (= {scales.rpm(self.speeds[0]):.6g} to {scales.rpm(self.speeds[-1]):.6g} rpm)"
              if scales is not None else "")
        return (f"Campbell diagram of {self.system.rotor.name!r}, speeds {self.speeds[0]:g} to "
                f"{self.speeds[-1]:g}{si} ({self.speeds.size} points, {self.system.label})")

    def __repr__(self):
        return f"<CampbellResult {self.speeds.size} speeds x {self.n_branches} branches>"


@speed_arguments("speeds", "max_speed")
def campbell(model, speeds=None, basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, max_speed=50.0, count=201,
             keep_vectors=False, **kwargs) -> CampbellResult:
    """Eigenvalue branches of ``model`` over ``speeds`` (default ``linspace(0, max_speed, count)``).

    At each speed the eigenproblem (theory: docs/theory/state_space.md, Eq. (7.3)) is solved as
    in :func:`modal`, and the modes are matched to the previous speed's by their eigenvectors, so
    each column is one branch followed through crossings and veerings; frequencies and log
    decrements as in Eq. (7.6), whirl as in docs/theory/whirl.md, Eq. (8.2). Memory is per speed
    unless ``keep_vectors`` (every eigenvector, (s, 2n, n) complex) is asked for.

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        The model: an assembled system, a Rotor, a TOML file or an example name (``"lee2002"``).
    speeds : str, sequence of float or of Speed, optional
        ``"START:STOP:COUNT"`` or a strictly increasing 1-D sequence, each speed from 0 to
        ``ritzedu.limits.MAX_SPEED``; dimensionless (Omega = omega tau), or on a model with
        scales (SI) also in units: ``rz.rpm(4775)``, ``rz.rad_per_s(500)``, ``rz.hz(80)``,
        ``"500rad/s"``, ``"0:1500rad/s:100"`` or ``(rz.rpm(0), rz.rpm(14000))`` (see
        :mod:`ritzedu.units`). Default: ``linspace(0, max_speed, count)``.
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled (see :func:`assemble`).
    terms : int, default 10
        N, functions per displacement series, >= 1 (see :func:`assemble`).
    max_speed : float or Speed, default 50.0
        Top of the default grid, > 0 (dimensionless or in units).
    count : int, default 201
        Number of speeds of the default grid, >= 2.
    keep_vectors : bool, default False
        Keep every eigenvector (memory (s, 2n, n) complex) instead of recomputing on demand.
    **kwargs
        Other :func:`assemble` keywords (``rotation_basis``, ``rotation_terms``, ``points``);
        refused for an already assembled system.

    Returns
    -------
    CampbellResult
        ``speeds`` (s,), ``eigenvalues``, ``frequencies``, ``log_decrements`` and ``whirl``
        (s, n) by branch, ``rigid`` (rigid-body branches); ``.critical_speeds()``, ``.plot()``,
        ``.table()``.

    Raises
    ------
    AnalysisError
        Malformed, negative, non-increasing or too large speeds, ``count`` < 2 or
        ``max_speed`` <= 0.
    BudgetError
        The sweep would exceed the time or memory budget (fewer speeds or terms).
    UsageError, ModelFileError, RegistryError, BasisError
        A wrong keyword or ``model``, an unreadable model file, a bad basis (see :func:`assemble`).

    See Also
    --------
    find_critical_speeds : where the branches cross Omega (or order * Omega).
    stability : where a branch's Re(lambda) changes sign.
    modal : one speed.

    Examples
    --------
    >>> import ritzedu as rz
    >>> diagram = rz.campbell("lee2002", max_speed=20, count=21, terms=6)
    >>> diagram.frequencies.shape
    (21, 24)
    >>> f"{diagram.frequencies[0, 0]:.3f} -> {diagram.frequencies[-1, 0]:.3f}", str(diagram.whirl[-1, 0])
    ('4.064 -> 3.895', 'backward')
    """
    from .budget import check_sweep
    from .modal import as_system

    system = as_system(model, basis, terms, **kwargs)
    grid = speed_grid(speeds, max_speed, count, system=system)
    n = system.n
    check_sweep(f"a Campbell diagram of {grid.size} speeds on {n} coordinates", grid.size, n, keep_vectors)
    lam_out = np.empty((grid.size, n), dtype=complex)
    vec_out = np.empty((grid.size, 2 * n, n), dtype=complex) if keep_vectors else None
    ratios = np.empty((grid.size, n))
    labels = np.empty((grid.size, n), dtype=object)
    rigid = np.zeros((grid.size, n), dtype=bool)
    prev_vec = prev_lam = None
    for i, speed in enumerate(grid):
        lam, vec = eigensolve(system, speed)
        idx = half_spectrum(lam)
        lam, vec = lam[idx], vec[:, idx]
        if prev_vec is None:
            check_trust(system, speed, lam, vec)
        else:
            perm = match(system, prev_vec, prev_lam, vec, lam)
            lam, vec = lam[perm], vec[:, perm]
        lam_out[i] = lam
        if keep_vectors:
            vec_out[i] = vec
        ratios[i], labels[i] = classify_modes(system, vec)
        rigid[i] = rigid_body_mask(system, speed, lam, vec)
        prev_vec, prev_lam = vec, lam
    return CampbellResult(system, grid, lam_out, vec_out, ratios, labels, rigid)


def _checked_branches(kwargs, n_branches):
    """``kwargs`` with its ``branches`` checked as indices 0 to n_branches - 1 (plotting draws, it
    does not validate)."""
    from .._api import index

    branches = kwargs.get("branches")
    if branches is not None:
        kwargs = {**kwargs, "branches": [index(k, n_branches, "branches", "branches")
                                         for k in np.atleast_1d(branches).tolist()]}
    return kwargs
