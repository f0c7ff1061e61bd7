"""Steady unbalance response over a speed range (theory: docs/theory/unbalance.md, Eqs. 31-38).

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

from .._api import speed_arguments
from ..analysis.modal import as_system
from ..analysis.modes import ellipse_parameters, orbit_points
from .._validate import finite, flag, optional, positive, speed as _speed, unit_interval
from ..errors import AnalysisError, UsageError
from ..results import freeze, jsonable, table_rows
from ..tables import text_table
from ._fields import SampledFields
from .peaks import NAMES, Peak, Peaks, local_maxima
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

    Made by :func:`~ritzedu.unbalance_response` (theory: docs/theory/unbalance.md, Eqs.
    (10.1)-(10.5)). Dimensionless: speeds in units of 1/tau, amplitudes scaled by L (the
    model's unbalance eccentricities are dimensionless the same way).

    Attributes
    ----------
    system : RitzSystem
        The system used (damping already scaled).
    speeds : ndarray of float, shape (s,)
        Spin speeds Omega, increasing (read-only).
    q : ndarray of complex, shape (s, n)
        Generalized amplitudes qhat at each speed (read-only).
    unbalances : tuple of Unbalance
        The unbalances driving the response.
    method : str
        ``"direct"`` (Eq. (10.3)) or ``"modal"`` (Eq. (10.4)).
    modes : int or None
        Number of modes kept by the modal route (None: all).
    damping_scale : float
        Factor applied to C, >= 0.
    truncation_error : ndarray of float, shape (s,), or None
        Relative mass-norm error of a truncated modal solution (None otherwise).
    at : float
        The station x in [0, 1] whose abs(v) and abs(w) the peaks (and table, JSON) refer to.
    sweep : str
        ``"adaptive"`` (speeds chosen to resolve every peak) or ``"given"``.
    peaks : Peaks
        {"v": [Peak, ...], "w": [...]} at ``at``: refined maxima with half-power points and
        amplification factors for an adaptive sweep; for given speeds the largest samples,
        not refined (no half-power points).

    See Also
    --------
    ritzedu.unbalance_response : computes it.
    ritzedu.run_up_response : the transient response during a run-up.
    ritzedu.plotting.plot_unbalance_response : what ``plot()`` draws.

    Examples
    --------
    >>> import ritzedu as rz
    >>> response = rz.unbalance_response("lee2002", speeds="2:6:41", terms=6)
    >>> response.method, response.sweep, response.at, response.q.shape
    ('direct', 'given', 1.0, (41, 24))
    >>> print(response.table(rows=2))  # inherited from ritzedu.results.Result
    speed          |v|  phase v (deg)          |w|  phase w (deg)
    -----  -----------  -------------  -----------  -------------
        2  0.000237577      -0.250588  0.000222184     -0.0999906
      2.1  0.000270544      -0.272699  0.000252406      -0.108367
    """

    def __init__(self, system, speeds, q, unbalances, method, damping_scale=1.0, modes=None,
                 truncation_error=None, at=1.0, peaks=None, sweep="given"):
        self.system = system
        self.speeds, self.q, self.truncation_error = freeze(np.asarray(speeds, dtype=float), q, truncation_error)
        self.unbalances = tuple(unbalances)
        self.method = method
        self.damping_scale = damping_scale
        self.modes = modes
        self.at = self._station(at)
        self.sweep = sweep
        self._peaks = None if peaks is None else Peaks(peaks, self.at, True, self.local_maxima)

    @property
    def peaks(self):
        """The resonance peaks of |v| and |w| at ``at`` (see the class docstring)."""
        if self._peaks is None:
            found = {}
            for name in NAMES:
                m = self.magnitude(self.at, name)
                found[name] = [Peak(name, self.at, float(self.speeds[i]), float(m[i]), refined=False)
                               for i in local_maxima(m)]
            self._peaks = Peaks(found, self.at, False, self.local_maxima)
        return self._peaks

    @property
    def reference_phase(self) -> float:
        """The phase of the first unbalance (radians), the zero of the phases reported."""
        return self.unbalances[0].phase

    def magnitude(self, x, name="v"):
        """abs of field ``name`` (``"v"``, ``"w"``, ``"alpha"`` or ``"beta"``) at station ``x`` in [0, 1]
        over the speeds, (s,), scaled by L like the unbalance eccentricity.

        Parameters
        ----------
        x : float
            Station x/L in [0, 1].
        name : {"v", "w", "alpha", "beta"}, default "v"
            The field.

        Returns
        -------
        ndarray
            The magnitude at every speed, (s,), scaled by L (radians for alpha and beta).

        Raises
        ------
        AnalysisError
            ``x`` outside [0, 1], or ``name`` not a field.

        See Also
        --------
        phase_deg
        """
        return np.abs(self.field(x, name))

    def phase_deg(self, x, name="v", unwrap=False):
        """Phase of ``name`` at ``x`` in degrees, (-180, 180] unless ``unwrap``: v and alpha against
        the v component of the force (cos(Omega t + phase_1)), w and beta against the w component
        (sin(Omega t + phase_1)). Zero where the response is exactly zero (Omega = 0).

        Parameters
        ----------
        x : float
            Station x/L in [0, 1].
        name : {"v", "w", "alpha", "beta"}, default "v"
            The field.
        unwrap : bool, default False
            Unwrap the phase along the speeds (no jumps of 360 degrees).

        Returns
        -------
        ndarray
            The phase at every speed, (s,), in degrees.

        Raises
        ------
        AnalysisError
            ``x`` outside [0, 1], or ``name`` not a field.
        UsageError
            ``unwrap`` is not True or False.

        See Also
        --------
        magnitude
        """
        ref = np.exp(-1j * self.reference_phase) * (1j if name in ("w", "beta") else 1.0)
        ph = np.angle(self.field(x, name) * ref)
        return np.degrees(np.unwrap(ph, axis=0) if flag("unwrap", unwrap) else ph)

    def ellipse(self, x):
        """Orbit ellipse (a, b, theta) at ``x`` against speed (b > 0: forward whirl); ``x`` a
        station x/L in [0, 1], each array of shape (s,), theta in radians.

        Parameters
        ----------
        x : float
            Station x/L in [0, 1].

        Returns
        -------
        tuple of ndarray
            ``(a, b, theta)``, each (s,): semi-axes scaled by L, theta in radians.

        Raises
        ------
        AnalysisError
            ``x`` outside [0, 1].

        See Also
        --------
        orbit
        """
        return ellipse_parameters(self.v(x), self.w(x))

    def orbit(self, x, speed, count=73):
        """Orbit (y, z) over one revolution at ``x`` at the grid speed nearest ``speed``.

        Parameters
        ----------
        x : float
            Station x/L in [0, 1].
        speed : float
            Spin speed (dimensionless); the nearest speed of ``speeds`` is taken.
        count : int, default 73
            Samples of the revolution.

        Returns
        -------
        tuple of ndarray
            (y, z), each of shape (count,), scaled by L.

        Raises
        ------
        AnalysisError
            ``x`` outside [0, 1], or ``speed`` not a number from 0 to ``limits.MAX_SPEED``.
        UsageError
            ``count`` is not a whole number from 2 to 1000000.
        """
        i = int(np.argmin(np.abs(self.speeds - _speed(speed))))
        return orbit_points(self.v(x)[i], self.w(x)[i], count)

    def local_maxima(self, x, name="v", low=None, high=None):
        """Speeds of the sampled local maxima of the magnitude of ``name`` at ``x`` within [low, high]
        (no refinement: for resolved peaks see :attr:`peaks`).

        Parameters
        ----------
        x : float
            Station x/L in [0, 1].
        name : {"v", "w", "alpha", "beta"}, default "v"
            The field.
        low, high : float, optional
            Speed range kept (dimensionless; default: all speeds).

        Returns
        -------
        ndarray
            The speeds of the sampled maxima, ascending, dimensionless.

        Raises
        ------
        AnalysisError
            ``x`` outside [0, 1], or ``name`` not a field.
        UsageError
            ``low`` or ``high`` is neither None nor a finite real number.

        See Also
        --------
        peaks : refined peaks of an adaptive sweep.
        """
        low, high = optional(finite, "low", low, UsageError), optional(finite, "high", high, UsageError)
        s = self.speeds[local_maxima(self.magnitude(x, name))]
        keep = np.ones(s.size, bool)
        if low is not None:
            keep &= s >= low
        if high is not None:
            keep &= s <= high
        return s[keep]

    # -- result protocol -----------------------------------------------------------
    def _title(self):
        return (f"Unbalance response of {self.system.rotor.name!r} at x = {self.at:g} ({self.method}, "
                f"{self.system.label}, damping x{self.damping_scale:g}, {self.speeds.size} speeds, {self.sweep})")

    def _columns(self):
        return ["speed", "|v|", "phase v (deg)", "|w|", "phase w (deg)"]

    def _rows(self, x=None):
        x = self.at if x is None else self._one_station(x)
        cols = (self.magnitude(x, "v"), self.phase_deg(x, "v"), self.magnitude(x, "w"), self.phase_deg(x, "w"))
        return [[float(s), *(float(c[i]) for c in cols)] for i, s in enumerate(self.speeds)]

    def _data(self, x=None):
        from ..units import speed_fields

        x = self.at if x is None else self._one_station(x)
        scales = self.system.rotor.scales
        out = {"speeds": self.speeds, **speed_fields("speeds", self.speeds, scales), "at": x, "sweep": self.sweep}
        for name in ("v", "w"):
            out[name] = {"magnitude": self.magnitude(x, name), "phase_deg": self.phase_deg(x, name)}
        if x == self.at:
            out["peaks"] = self.peaks.to_dict()
            for row in (row for rows in out["peaks"].values() for row in rows):
                row.update(speed_fields("speed", row["speed"], scales))
        return out

    def table(self, rows=None, x=None, *, at=None) -> str:
        """All speeds (or the first ``rows`` >= 0) with |v|, |w| and phases at station ``x`` (also
        spelt ``at``, as the attribute; default ``at``).

        Parameters
        ----------
        rows : int, optional
            Number of speeds shown, >= 0 (default: all).
        x : float, optional
            Station x/L in [0, 1] (default: the response's ``at``).
        at : float, optional
            Another spelling of ``x`` (keyword only; give one of the two).

        Returns
        -------
        str
            The plain-text table.

        Raises
        ------
        AnalysisError
            The station is outside [0, 1], or both ``x`` and ``at`` are given.
        UsageError
            ``rows`` is not a whole number >= 0.
        """
        rows, x = table_rows(rows), _station_keyword(x, at)
        body = self._rows(x)
        return text_table(self._columns(), body if rows is None else body[:rows])

    def to_dict(self, x=None, *, at=None) -> dict:
        """Strict JSON data at station ``x`` (also spelt ``at``; default ``at``; the peaks are
        included at ``at``); with the model's scales also speeds_rad_s and speeds_rpm, and each
        peak's speed_rad_s and speed_rpm.

        Parameters
        ----------
        x : float, optional
            Station x/L in [0, 1] (default: the response's ``at``).
        at : float, optional
            Another spelling of ``x`` (keyword only; give one of the two).

        Returns
        -------
        dict
            speeds, at, sweep, v and w (magnitude and phase_deg), peaks; JSON-serializable.

        Raises
        ------
        AnalysisError
            The station is outside [0, 1], or both ``x`` and ``at`` are given.
        """
        return jsonable(self._data(_station_keyword(x, at)))

    def plot(self, x=None, ax=None, **kwargs):
        """Magnitude and phase of v and w at ``x`` (default ``at``) against speed (the paper's Fig. 9);
        ``ax``: a 2x2 array of axes (created when None). Returns the axes.

        Parameters
        ----------
        x : float, optional
            Station x/L in [0, 1] (default: the response's ``at``).
        ax : 2x2 array of matplotlib.axes.Axes, optional
            Magnitude row, phase row; v column, w column (default: a new figure).
        **kwargs
            Passed on to :func:`~ritzedu.plotting.plot_unbalance_response` (``log``,
            ``critical``, ``unwrap``, ``peaks``, ``labels``).

        Returns
        -------
        ndarray of matplotlib.axes.Axes
            The 2x2 axes.

        See Also
        --------
        ritzedu.plotting.plot_unbalance_response : several responses on one figure.
        """
        return self._plot(ax, x=x, **kwargs)

    def _plot(self, ax, x=None, **kwargs):
        from ..plotting.response import plot_unbalance_response

        x = self.at if x is None else self._station(x)
        return plot_unbalance_response([self], x=x, ax=ax, **kwargs)

    def __repr__(self):
        return f"<UnbalanceResponse {self.speeds.size} speeds, {self.method}, {self.sweep}>"


def _station_keyword(x, at):
    """The station a table or JSON call selects, given as ``x`` or as ``at`` (not both)."""
    if at is not None and x is not None:
        raise AnalysisError(f"x = {x!r} and at = {at!r}: give the station once (x or at)")
    return SampledFields._one_station(at, "at") if at is not None else x


def _adaptive_range(speeds):
    """(start, stop) for an adaptive sweep, or None when ``speeds`` names explicit speeds."""
    if isinstance(speeds, str) and speeds.count(":") == 1:
        try:
            start, stop = (float(p) for p in speeds.split(":"))
        except ValueError:
            raise AnalysisError(f"speeds = {speeds!r}: expected START:STOP (adaptive) or START:STOP:COUNT, "
                                "e.g. 0:50 or 0:50:101") from None
    elif isinstance(speeds, tuple) and len(speeds) == 2:
        start, stop = (finite("speeds", s, AnalysisError) for s in speeds)
    else:
        return None
    if not (0 <= start < stop) or not np.isfinite(stop):
        raise AnalysisError(f"speeds = {speeds!r}: an adaptive sweep needs 0 <= start < stop")
    from .._api import speed

    return speed(start, "speeds START"), speed(stop, "speeds STOP")  # within limits.MAX_SPEED


@speed_arguments("speeds")
def unbalance_response(model, speeds, unbalances=None, eccentricity=1e-3, method="direct", modes=None,
                       damping_scale=1.0, basis="free-free-eb", terms=10, at=1.0, rtol=1e-4, coarse=101,
                       **kwargs) -> UnbalanceResponse:
    """Steady unbalance response of ``model`` (system, Rotor, file or example name).

    The unbalance load (theory: docs/theory/unbalance.md, Eqs. (10.1)-(10.2)) is synchronous,
    so the steady response is q = Re(q_hat exp(i Omega t)) with q_hat from the direct route,
    Eq. (10.3) (the paper's Eq. 37), or the modal route, Eq. (10.4) (the paper's Eq. 34: the
    bi-orthogonal modes of docs/theory/state_space.md, optionally only the ``modes`` lowest).
    An adaptive sweep (``speeds`` a pair) resolves every resonance peak of abs(v) and abs(w) at
    station ``at`` (each peak's speed and magnitude to a relative ``rtol``, the speed certified
    against round-off: a peak whose top is flat within round-off over more than that says
    ``refined`` False and gives its ``speed_error``; on top of a ``coarse``-point uniform grid;
    see ``ritzedu.response.sweep``), with the half-power points and amplification factor of
    Eq. (10.5); it chooses its speeds by the direct route either way.

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        An assembled system, a Rotor, a TOML file or an example name (``"lee2002"``).
    speeds : tuple, str or sequence
        ``(start, stop)`` or ``"START:STOP"`` for an adaptive sweep, or explicit speeds:
        ``"START:STOP:COUNT"`` or an increasing sequence (list or array); from 0 to
        ``ritzedu.limits.MAX_SPEED``. Dimensionless, or on a model with scales (SI) also in units:
        ``rz.rpm(4775)``, ``rz.rad_per_s(500)``, ``rz.hz(80)``, ``"500rad/s"``,
        ``"0:1500rad/s"`` or ``(rz.rpm(0), rz.rpm(14000))`` (see :mod:`ritzedu.units`).
    unbalances : Unbalance or sequence of Unbalance, optional
        The unbalances (station, mass ratio, eccentricity, phase); default: ``eccentricity`` on
        every disk, phase 0.
    eccentricity : float, default 1e-3
        Disk eccentricity scaled by the shaft length L (dimensionless), for the default unbalances.
    method : {"direct", "modal"}, default "direct"
        The route: Eq. (10.3) or Eq. (10.4).
    modes : int, optional
        With ``method="modal"``, keep only the k lowest modes (1 to n); the result then holds the
        relative truncation error against the direct route. None keeps all.
    damping_scale : float, default 1.0
        Factor on the damping matrix C (0.01: the paper's 1 % case).
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled (see :func:`assemble`).
    terms : int, default 10
        N, functions per displacement series (see :func:`assemble`).
    at : float, default 1.0
        Station x = X/L in [0, 1] whose peaks an adaptive sweep resolves.
    rtol : float, default 1e-4
        Relative tolerance of the peaks of an adaptive sweep, > 0.
    coarse : int, default 101
        Speeds of the adaptive sweep's starting uniform grid, >= 3.
    **kwargs
        Other :func:`assemble` keywords (``rotation_basis``, ``rotation_terms``, ``points``).

    Returns
    -------
    UnbalanceResponse
        ``speeds`` (s,), the complex coordinates ``q`` (s, n), fields and magnitudes along the
        shaft (``magnitude(x, "w")``, ``phase_deg``, ``orbit``, ``ellipse``), ``peaks`` (adaptive
        sweeps: per field, the refined peaks with half-power points and amplification factor),
        ``truncation_error`` (modal route with ``modes``); ``.plot(x=...)``, ``.table()``.

    Raises
    ------
    AnalysisError
        An unknown ``method``, ``modes`` with the direct route or out of range, ``at`` outside
        [0, 1], ``rtol`` <= 0, ``coarse`` < 3, bad speeds, or a rotor without disks and no
        ``unbalances``.
    BudgetError
        Too many speeds for the sweep budget.
    UsageError, ModelFileError, RegistryError, BasisError
        A wrong keyword or ``model``, an unreadable model file, or a bad basis.

    See Also
    --------
    run_up_response : the response during a run-up through the critical speeds.
    find_critical_speeds : where the peaks come from.
    ritzedu.Unbalance : one unbalance.

    Examples
    --------
    ``rz.unbalance_response("lee2002", speeds=(1, 45)).plot(x=1.0)`` draws Fig. 9's nominal curve
    with both peaks near 4 resolved; ``.peaks["w"]`` lists them. With fewer terms and a shorter
    range:

    >>> import ritzedu as rz
    >>> response = rz.unbalance_response("lee2002", speeds=(1, 10), terms=6)
    >>> [f"{p.speed:.3f}" for p in response.peaks["w"]]
    ['3.959', '4.056', '4.193']
    >>> f"{response.peaks['w'][-1].magnitude:.3f}"
    '0.252'
    >>> grid = rz.unbalance_response("lee2002", "1:10:10", terms=6)
    >>> grid.q.shape, f"{grid.magnitude(1.0, 'w')[0]:.3e}"
    ((10, 24), '4.568e-05')
    """
    if method not in METHODS:
        raise AnalysisError(f"method = {method!r}: expected 'direct' or 'modal'")
    at = unit_interval("at", at, AnalysisError)
    rtol = positive("rtol", rtol, AnalysisError)
    if isinstance(coarse, bool) or not isinstance(coarse, (int, np.integer)) or coarse < 3:
        raise AnalysisError(f"coarse = {coarse!r}: expected a whole number of speeds >= 3")
    from .._budget import check_speeds

    check_speeds(int(coarse), f"coarse = {coarse}")
    base = as_system(model, basis, terms, **kwargs)
    system = scale_damping(base, damping_scale)
    span = _adaptive_range(speeds)
    if span is None:
        from ..analysis import speed_grid

        grid = speed_grid(speeds)
    if unbalances is None:
        unbalances = disk_unbalances(system.rotor, eccentricity)
    elif isinstance(unbalances, Unbalance):
        unbalances = (unbalances,)
    Q0 = unbalance_vector(system, unbalances)
    peaks = None
    if span is not None:
        from .sweep import adaptive_sweep

        grid, direct, peaks = adaptive_sweep(system, Q0, *span, at=at, rtol=rtol, coarse=int(coarse))
    error = None
    if method == "direct":
        if modes is not None:
            raise AnalysisError("modes: truncation applies to method='modal' only")
        q = direct if span is not None else direct_response(system, grid, Q0)
    else:
        if modes is not None and (isinstance(modes, bool) or not isinstance(modes, (int, np.integer))
                                  or not 1 <= modes <= system.n):
            raise AnalysisError(f"modes = {modes!r}: expected a whole number from 1 to {system.n}, or None for all")
        q = modal_response(system, grid, Q0, modes)
        if modes is not None:
            exact = direct if span is not None else direct_response(system, grid, Q0)
            norm = _mass_norm(system, exact)
            error = np.where(norm > 0, _mass_norm(system, q - exact) / np.where(norm > 0, norm, 1.0), 0.0)
    return UnbalanceResponse(system, grid, q, unbalances, method, float(damping_scale), modes, error, at=at,
                             peaks=peaks, sweep="adaptive" if span is not None else "given")
