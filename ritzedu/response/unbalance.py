"""Steady unbalance response over a speed range (SPEC section 7, Eqs. 31-38).

With Q = Re(Qhat e^{i Omega t}) and q = Re(qhat e^{i Omega t}) in
M q'' + (C + G(Omega)) q' + K q = Q (Eq. 16):

* direct route (Eqs. 37-38): qhat = [K + i Omega (C + G(Omega)) - Omega^2 M]^{-1} Qhat.
  (The printed Eq. 37 reads -i Omega; +i follows from the time factor e^{+i Omega t}.)
* modal route (Eqs. 31-36): with X = [q; q_t], S X_t - R X = F, F = [0; Q] (the same
  F for the paper's S = [[-K, 0], [0, M]] and for S = diag(I, M)), and the
  bi-orthonormal left/right eigenvectors at each Omega (PhiL^T S Phi = I),
  Yhat_j = PhiL_j^T Fhat / (i Omega - lambda_j), Xhat = sum_j Phi_j Yhat_j.
  The eigenpairs come from the core solver, accurate enough that the route stays
  within about 1e-10 of the direct one even at a lightly damped critical speed.
  Truncated to the k lowest modes, each with its conjugate partner; the
  truncation error is reported as ||qhat_k - qhat|| / ||qhat|| in the mass norm
  (||q||^2 = q^H M q), against the direct solution.

Both routes rebuild K(Omega), C(Omega) at every speed when a bearing is speed
dependent. Everything is dimensionless; displacements are scaled by L.
Phases are those of the response relative to the same component of the
unbalance force of the first unbalance: v against cos(Omega t + phase_1), w
against sin(Omega t + phase_1), in degrees in (-180, 180] (a lag is negative).
"""

from __future__ import annotations

import numpy as np

from ..analysis.modal import as_system
from ..analysis.modes import ellipse_parameters, orbit_points
from ..errors import AnalysisError
from ..tables import html_table, text_table
from ._fields import SampledFields
from .forcing import Unbalance, disk_unbalances, scale_damping, unbalance_vector

__all__ = ["METHODS", "direct_response", "modal_response", "UnbalanceResponse", "unbalance_response"]

METHODS = ("direct", "modal")
_CHUNK = 256


def _dynamic_stiffness(system, speeds):
    """D(Omega) = K + i Omega (C + Omega G1) - Omega^2 M for each speed: ``(s, n, n)`` complex."""
    w = speeds[:, None, None]
    if system.speed_dependent:
        K = np.stack([system.K(s) for s in speeds])
        C = np.stack([system.C(s) for s in speeds])
    else:
        K, C = system.K(0.0), system.C(0.0)
    D = np.empty((speeds.size, system.n, system.n), dtype=complex)
    D.real = K - w ** 2 * system.M
    D.imag = w * (C + w * system.G1)
    return D


def direct_response(system, speeds, Q0):
    """qhat at each speed by Eq. 37 for the load Qhat = Omega^2 Q0: ``(s, n)`` complex."""
    speeds = np.asarray(speeds, dtype=float)
    out = np.zeros((speeds.size, system.n), dtype=complex)
    nonzero = np.nonzero(speeds > 0)[0]  # at rest the unbalance load vanishes
    for start in range(0, nonzero.size, _CHUNK):
        idx = nonzero[start:start + _CHUNK]
        D = _dynamic_stiffness(system, speeds[idx])
        rhs = (speeds[idx] ** 2)[:, None] * Q0[None, :]
        out[idx] = np.linalg.solve(D, rhs[..., None])[..., 0]
    return out


def _kept(result, modes):
    """Indices into the full 2n set: the ``modes`` lowest modes and their conjugate partners."""
    from scipy.optimize import linear_sum_assignment

    lam = result.all_eigenvalues
    half = result.index
    other = np.setdiff1d(np.arange(lam.size), half)
    cost = np.abs(lam[other][None, :] - np.conj(lam[half])[:, None])
    rows, cols = linear_sum_assignment(cost)
    partner = np.empty(half.size, dtype=int)
    partner[rows] = other[cols]
    return np.concatenate([half[:modes], partner[:modes]])


def modal_response(system, speeds, Q0, modes=None, form="auto"):
    """qhat at each speed by the modal route (Eq. 34): ``(s, n)`` complex.

    ``modes`` None keeps all 2n state-space modes (``all_eigenvalues``,
    ``all_vectors``, ``all_left_vectors`` of :class:`~ritzedu.analysis.ModalResult`);
    an integer k keeps the k lowest modes (and their conjugates). ``form``: the
    state-space form of the eigen-analysis (``"auto"``, ``"paper"``, ``"identity"``);
    F = [0; Qhat] is the same for both.
    """
    from ..analysis.modal import ModalResult

    speeds = np.asarray(speeds, dtype=float)
    n = system.n
    out = np.zeros((speeds.size, n), dtype=complex)
    for i, speed in enumerate(speeds):
        if speed == 0:
            continue
        result = ModalResult(system, speed, form)
        lam, right, left = result.all_eigenvalues, result.all_vectors, result.all_left_vectors
        F = np.zeros(2 * n, dtype=complex)  # F = [0; Qhat] for either state-space form
        F[n:] = speed ** 2 * Q0
        Y = (left.T @ F) / (1j * speed - lam)
        keep = slice(None) if modes is None else _kept(result, modes)
        out[i] = (right[:, keep] @ Y[keep])[:n]
    return out


def _mass_norm(system, q):
    return np.sqrt(np.einsum("si,ij,sj->s", q.conj(), system.M, q).real)


class UnbalanceResponse(SampledFields):
    """Steady unbalance response over speeds.

    Attributes
    ----------
    system : the RitzSystem used (damping already scaled)
    speeds : (s,) spin speeds
    q : (s, n) complex generalized amplitudes qhat
    unbalances : tuple of :class:`Unbalance`
    method : ``"direct"`` or ``"modal"``; modes : modes kept (None: all)
    damping_scale : factor applied to C
    truncation_error : (s,) relative mass-norm error of a truncated modal solution (None otherwise)
    """

    def __init__(self, system, speeds, q, unbalances, method, damping_scale=1.0, modes=None,
                 truncation_error=None):
        self.system = system
        self.speeds = speeds
        self.q = q
        self.unbalances = tuple(unbalances)
        self.method = method
        self.damping_scale = damping_scale
        self.modes = modes
        self.truncation_error = truncation_error

    @property
    def reference_phase(self) -> float:
        return self.unbalances[0].phase

    def magnitude(self, x, name="v"):
        return np.abs(self.field(x, name))

    def phase_deg(self, x, name="v", unwrap=False):
        """Phase of ``name`` at ``x`` in degrees, (-180, 180] unless ``unwrap``: v and alpha against
        the v component of the force (cos(Omega t + phase_1)), w and beta against the w component
        (sin(Omega t + phase_1)). Zero where the response is exactly zero (Omega = 0)."""
        ref = np.exp(-1j * self.reference_phase) * (1j if name in ("w", "beta") else 1.0)
        ph = np.angle(self.field(x, name) * ref)
        return np.degrees(np.unwrap(ph, axis=0) if unwrap else ph)

    def ellipse(self, x):
        """Orbit ellipse (a, b, theta) at ``x`` against speed (b > 0: forward whirl)."""
        return ellipse_parameters(self.v(x), self.w(x))

    def orbit(self, x, speed, count=73):
        """Orbit (y, z) over one revolution at ``x`` at the grid speed nearest ``speed``."""
        i = int(np.argmin(np.abs(self.speeds - speed)))
        return orbit_points(self.v(x)[i], self.w(x)[i], count)

    def peaks(self, x, name="v", low=None, high=None):
        """Speeds of the local maxima of the magnitude of ``name`` at ``x`` within [low, high]."""
        m = self.magnitude(x, name)
        i = np.nonzero((m[1:-1] > m[:-2]) & (m[1:-1] >= m[2:]))[0] + 1
        s = self.speeds[i]
        keep = np.ones(s.size, bool)
        if low is not None:
            keep &= s >= low
        if high is not None:
            keep &= s <= high
        return s[keep]

    def to_dict(self, x):
        out = {"speeds": self.speeds.tolist(), "at": float(x)}
        for name in ("v", "w"):
            out[name] = {"magnitude": self.magnitude(x, name).tolist(), "phase_deg": self.phase_deg(x, name).tolist()}
        return out

    def plot(self, x=1.0, axes=None, **kwargs):
        """Magnitude and phase of v and w at ``x`` against speed (the paper's Fig. 9)."""
        from ..plotting.response import plot_unbalance_response

        return plot_unbalance_response([self], x=x, axes=axes, **kwargs)

    _HEAD = ["speed", "|v|", "phase v (deg)", "|w|", "phase w (deg)"]

    def rows(self, x, count=None):
        idx = range(self.speeds.size) if count is None else np.unique(
            np.linspace(0, self.speeds.size - 1, min(count, self.speeds.size)).round().astype(int))
        mv, pv, mw, pw = (self.magnitude(x, "v"), self.phase_deg(x, "v"), self.magnitude(x, "w"),
                          self.phase_deg(x, "w"))
        return [[float(self.speeds[i]), float(mv[i]), float(pv[i]), float(mw[i]), float(pw[i])] for i in idx]

    def table(self, x=1.0, count=None) -> str:
        return text_table(self._HEAD, self.rows(x, count))

    def __str__(self):
        return (f"Unbalance response of {self.system.rotor.name!r} at x = 1 ({self.method}, "
                f"{self.system.label}, damping x{self.damping_scale:g})\n" + self.table(1.0, 21))

    def __repr__(self):
        return f"<UnbalanceResponse {self.speeds.size} speeds, {self.method}>"

    def _repr_html_(self):
        return html_table(self._HEAD, self.rows(1.0, 21), caption=f"Unbalance response at x = 1 ({self.method})")


def unbalance_response(model, speeds, unbalances=None, eccentricity=1e-3, method="direct", modes=None,
                       damping_scale=1.0, basis="free-free-eb", terms=10, **kwargs) -> UnbalanceResponse:
    """Steady unbalance response of ``model`` (system, Rotor, file or example name).

    ``speeds``: ``"START:STOP:COUNT"`` or an increasing sequence. ``unbalances``:
    a sequence of :class:`Unbalance` (default: ``eccentricity`` on every disk, phase 0).
    ``method``: ``"direct"`` (Eq. 37) or ``"modal"`` (Eq. 34, optionally with
    ``modes`` = k lowest modes kept). ``damping_scale`` multiplies C (0.01: the
    paper's 1 % case).
    """
    from ..analysis import speed_grid

    if method not in METHODS:
        raise AnalysisError(f"method = {method!r}: expected 'direct' or 'modal'")
    base = as_system(model, basis, terms, **kwargs)
    system = scale_damping(base, damping_scale)
    grid = speed_grid(speeds)
    if unbalances is None:
        unbalances = disk_unbalances(system.rotor, eccentricity)
    elif isinstance(unbalances, Unbalance):
        unbalances = (unbalances,)
    Q0 = unbalance_vector(system, unbalances)
    error = None
    if method == "direct":
        if modes is not None:
            raise AnalysisError("modes: truncation applies to method='modal' only")
        q = direct_response(system, grid, Q0)
    else:
        if modes is not None and (isinstance(modes, bool) or not isinstance(modes, (int, np.integer))
                                  or not 1 <= modes <= system.n):
            raise AnalysisError(f"modes = {modes!r}: expected a whole number from 1 to {system.n}, or None for all")
        q = modal_response(system, grid, Q0, modes)
        if modes is not None:
            exact = direct_response(system, grid, Q0)
            norm = _mass_norm(system, exact)
            error = np.where(norm > 0, _mass_norm(system, q - exact) / np.where(norm > 0, norm, 1.0), 0.0)
    return UnbalanceResponse(system, grid, q, unbalances, method, float(damping_scale), modes, error)
