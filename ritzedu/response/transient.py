"""Time integration of the equations of motion at a varying spin speed (theory: docs/theory/unbalance.md).

Integrates  M q'' + (C(Omega) + Omega G1) q' + (K(Omega) + Omega' K_acc) q = Q(t)
(Eq. 16 with Omega = Omega(t)) from given initial conditions (rest by default),
by the Newmark average-acceleration (trapezoidal) rule with a fixed step dt:
unconditionally stable, no numerical damping, a relative error of about
(omega dt)^2 / 12 in the frequency of a component of frequency omega.

K_acc carries the angular-acceleration term of the shaft's spin kinetic energy
(T contains -Omega alpha_t beta Bbar, theory: docs/theory/energies.md, whose Lagrange derivative
gives -Omega' Bbar beta in the alpha equations); it is the alpha-beta block of G1
and vanishes at constant speed. ``acceleration_terms=False`` drops it and the
Omega' part of the unbalance load (see :mod:`ritzedu.response.forcing`).

Everything is dimensionless: time t/tau, displacements scaled by L.
"""

from __future__ import annotations

import numpy as np

from .._api import speed_arguments
from ..analysis.modal import as_system
from .._validate import finite, optional, whole
from ..errors import AnalysisError, UsageError
from ..results import freeze
from ._fields import SampledFields
from .forcing import Unbalance, disk_unbalances, scale_damping, unbalance_vector

__all__ = ["SpeedProfile", "constant_speed", "run_up", "integrate", "TransientResult",
           "unbalance_transient", "run_up_response"]


class SpeedProfile:
    """Spin speed Omega(t), its rate Omega'(t) and the shaft angle theta(t) = Int Omega dt.

    Each of ``speed``, ``rate``, ``angle`` is a vectorised callable of t.
    """

    def __init__(self, speed, rate, angle, label="speed profile"):
        self.speed, self.rate, self.angle, self.label = speed, rate, angle, label

    def __repr__(self):
        return f"<SpeedProfile {self.label}>"


def constant_speed(speed: float) -> SpeedProfile:
    """Omega(t) = speed."""
    w = float(speed)
    return SpeedProfile(lambda t: np.full_like(np.asarray(t, float), w), lambda t: np.zeros_like(np.asarray(t, float)),
                        lambda t: w * np.asarray(t, float), f"constant {w:g}")


def run_up(start: float, stop: float, acceleration: float) -> SpeedProfile:
    """Omega(t) = start + acceleration t up to t = (stop - start)/acceleration, then held at ``stop``."""
    if not (acceleration > 0 and 0 <= start < stop):
        raise AnalysisError(f"run-up from {start!r} to {stop!r} at {acceleration!r}: need 0 <= start < stop "
                            "and acceleration > 0")
    t_end = (stop - start) / acceleration

    def speed(t):
        return start + acceleration * np.clip(t, 0.0, t_end)

    def rate(t):
        return np.where(np.asarray(t) <= t_end, acceleration, 0.0)

    def angle(t):
        tc = np.clip(t, 0.0, t_end)
        return start * tc + 0.5 * acceleration * tc ** 2 + stop * (np.asarray(t) - tc)

    profile = SpeedProfile(speed, rate, angle, f"run-up {start:g} to {stop:g} at {acceleration:g}")
    profile.duration = t_end
    return profile


def _profile(speed):
    return speed if isinstance(speed, SpeedProfile) else constant_speed(speed)


def integrate(system, duration, dt, force=None, speed=0.0, q0=None, qdot0=None, acceleration_terms=True,
              every=1):
    """Newmark integration over [0, duration] with step ``dt``: a :class:`TransientResult`.

    ``force``: None (free motion), a callable ``force(t) -> (n,)``, or an array
    ``(steps + 1, n)`` sampled at t = 0, dt, 2 dt, ...; ``speed``: a number or a
    :class:`SpeedProfile`; ``q0``, ``qdot0``: initial state (default rest);
    ``every``: keep every k-th step in the result.
    """
    from scipy.linalg import lu_factor, lu_solve

    if not (dt > 0 and duration > 0):
        raise AnalysisError(f"duration = {duration!r}, dt = {dt!r}: both must be positive")
    profile = _profile(speed)
    steps = int(np.ceil(duration / dt - 1e-9))
    t = dt * np.arange(steps + 1)
    n = system.n
    if force is None:
        forces = np.zeros((steps + 1, n))
    elif callable(force) and getattr(force, "vectorised", False):
        forces = np.asarray(force(t), dtype=float)
    elif callable(force):
        forces = np.array([force(ti) for ti in t], dtype=float).reshape(steps + 1, n)
    else:
        forces = np.asarray(force, dtype=float)
        if forces.shape != (steps + 1, n):
            raise AnalysisError(f"force: expected an array of shape {(steps + 1, n)} (one row per time step)")
    omega, rate = profile.speed(t), profile.rate(t) * (1.0 if acceleration_terms else 0.0)
    M, K_acc = system.M, system.spin_acceleration_stiffness()
    q = np.zeros(n) if q0 is None else np.asarray(q0, float).copy()
    qd = np.zeros(n) if qdot0 is None else np.asarray(qdot0, float).copy()

    def matrices(i):
        return system.C(omega[i]) + omega[i] * system.G1, system.K(omega[i]) + rate[i] * K_acc

    C, K = matrices(0)
    qdd = np.linalg.solve(M, forces[0] - C @ qd - K @ q)
    c0, c1 = 4.0 / dt ** 2, 2.0 / dt  # beta = 1/4, gamma = 1/2
    keep = list(range(0, steps + 1, every))
    out_q, out_qd = np.empty((len(keep), n)), np.empty((len(keep), n))
    out_q[0], out_qd[0] = q, qd
    row, key, lu = 1, None, None
    for i in range(1, steps + 1):
        if (omega[i], rate[i]) != key:
            key = (omega[i], rate[i])
            C, K = matrices(i)
            lu = lu_factor(c0 * M + c1 * C + K, check_finite=False)
        rhs = forces[i] + M @ (c0 * q + (4.0 / dt) * qd + qdd) + C @ (c1 * q + qd)
        q_new = lu_solve(lu, rhs, check_finite=False)
        qdd_new = c0 * (q_new - q) - (4.0 / dt) * qd - qdd
        qd = qd + 0.5 * dt * (qdd + qdd_new)
        q, qdd = q_new, qdd_new
        if i % every == 0:
            out_q[row], out_qd[row] = q, qd
            row += 1
    idx = np.array(keep)
    return TransientResult(system, t[idx], profile.speed(t[idx]), profile.angle(t[idx]), out_q, out_qd)


class TransientResult(SampledFields):
    """A time history. Attributes (read-only arrays): ``times`` (T,), ``speeds`` (T,) Omega(t),
    ``angles`` (T,) theta(t), ``q`` and ``qdot`` (T, n) real; ``system``. The table and JSON list
    v and w at x = 1 against time.

    Made by :func:`~ritzedu.run_up_response` (theory: docs/theory/unbalance.md and
    docs/theory/matrices.md, Eq. (4.7)); dimensionless: times in units of tau, displacements
    scaled by L.

    Attributes
    ----------
    system : RitzSystem
        The system integrated.
    times : ndarray of float, shape (T,)
        Time t.
    speeds : ndarray of float, shape (T,)
        Spin speed Omega(t).
    angles : ndarray of float, shape (T,)
        Spin angle theta(t) in radians.
    q, qdot : ndarray of float, shape (T, n)
        Generalized coordinates and their rates.

    See Also
    --------
    ritzedu.run_up_response : computes it.
    ritzedu.plotting.plot_transient : what ``plot()`` draws.

    Examples
    --------
    >>> import ritzedu as rz
    >>> run = rz.run_up_response("lee2002", 2.0, 6.0, 2.0, terms=6)
    >>> run.q.shape[1], f"{run.speeds[-1]:.1f}"
    (24, '6.0')
    """

    def __init__(self, system, times, speeds, angles, q, qdot):
        self.system = system
        self.times, self.speeds, self.angles, self.q, self.qdot = freeze(times, speeds, angles, q, qdot)

    def radius(self, x):
        """Orbit radius sqrt(v^2 + w^2) at ``x``: (T,).

        Parameters
        ----------
        x : float
            Station x/L in [0, 1].

        Returns
        -------
        ndarray
            The radius at every sample time, (T,), scaled by L.

        Raises
        ------
        AnalysisError
            ``x`` outside [0, 1].
        """
        return np.hypot(self.v(x), self.w(x))

    def orbit(self, x, start=None, stop=None):
        """(v, w) at ``x`` for times in [start, stop] (default: the last revolution).

        Parameters
        ----------
        x : float
            Station x/L in [0, 1].
        start, stop : float, optional
            Dimensionless times bounding the samples (default: the last revolution up to the
            end).

        Returns
        -------
        tuple of ndarray
            (v, w) at the samples in [start, stop], scaled by L.

        Raises
        ------
        AnalysisError
            ``x`` outside [0, 1].
        UsageError
            ``start`` or ``stop`` is neither None nor a finite real number.
        """
        start, stop = optional(finite, "start", start, UsageError), optional(finite, "stop", stop, UsageError)
        if start is None:
            start = np.interp(self.angles[-1] - 2 * np.pi, self.angles, self.times)
        stop = self.times[-1] if stop is None else stop
        sel = (self.times >= start) & (self.times <= stop)
        return self.v(x)[sel], self.w(x)[sel]

    def envelope(self, x):
        """Largest orbit radius at ``x`` in each shaft revolution, with the speed at the moment
        it occurs: ``(speeds, radii)``, each (r,).

        Parameters
        ----------
        x : float
            Station x/L in [0, 1].

        Returns
        -------
        tuple of ndarray
            ``(speeds, radii)``: spin speeds (dimensionless) and radii (scaled by L), one
            per complete revolution.

        Raises
        ------
        AnalysisError
            ``x`` outside [0, 1].
        """
        rev = np.floor(self.angles / (2 * np.pi)).astype(int)
        r = self.radius(x)
        edges = np.flatnonzero(np.diff(rev)) + 1
        parts = np.split(np.arange(rev.size), edges)
        parts = [p for p in parts if p.size > 1]
        top = np.array([p[np.argmax(r[p])] for p in parts], dtype=int)
        return self.speeds[top], r[top]

    def harmonic_amplitude(self, x, name="v", revolutions=4):
        """Complex amplitude A of a fit ``Re(A e^{i theta(t)})`` over the last ``revolutions``.

        Parameters
        ----------
        x : float
            Station x/L in [0, 1].
        name : {"v", "w", "alpha", "beta"}, default "v"
            The field.
        revolutions : int, default 4
            Number of final revolutions fitted, >= 1.

        Returns
        -------
        complex
            A, scaled by L (radians for alpha and beta).

        Raises
        ------
        AnalysisError
            ``x`` outside [0, 1], or ``name`` not a field.
        UsageError
            ``revolutions`` is not a whole number >= 1.

        See Also
        --------
        ritzedu.response.unbalance.UnbalanceResponse : the steady amplitude to compare with.
        """
        revolutions = whole("revolutions", revolutions, 1, error=UsageError)
        sel = self.angles >= self.angles[-1] - 2 * np.pi * revolutions
        th = self.angles[sel]
        basis = np.column_stack([np.cos(th), -np.sin(th)])
        (re, im), *_ = np.linalg.lstsq(basis, self.field(x, name)[sel], rcond=None)
        return complex(re, im)

    def plot(self, x=1.0, ax=None, **kwargs):
        """Envelope against speed and the orbit at ``x``; ``ax``: two axes (created when None).
        See :func:`ritzedu.plotting.response.plot_transient`.

        Parameters
        ----------
        x : float, default 1.0
            Station x/L in [0, 1].
        ax : sequence of two matplotlib.axes.Axes, optional
            Envelope axes and orbit axes (default: a new figure).
        **kwargs
            Passed on to :func:`~ritzedu.plotting.plot_transient` (e.g. ``steady``).

        Returns
        -------
        sequence of matplotlib.axes.Axes
            The two axes.
        """
        return self._plot(ax, x=x, **kwargs)

    def _plot(self, ax, x=1.0, **kwargs):
        from ..plotting.response import plot_transient

        return plot_transient(self, x=self._station(x), ax=ax, **kwargs)

    def _title(self):
        return (f"Transient response of {self.system.rotor.name!r} ({self.system.label}): "
                f"{self.times.size} samples, t = 0 to {self.times[-1]:g}")

    def _columns(self):
        return ["t", "speed", "v at x = 1", "w at x = 1"]

    def _rows(self):
        v, w = self.v(1.0), self.w(1.0)
        return [[float(t), float(s), float(a), float(b)] for t, s, a, b in zip(self.times, self.speeds, v, w)]

    def _data(self):
        return {"times": self.times, "speeds": self.speeds, "angles": self.angles, "at": 1.0,
                "v": self.v(1.0), "w": self.w(1.0)}

    def __repr__(self):
        return (f"<TransientResult {self.times.size} samples, t = 0 to {self.times[-1]:g}, "
                f"speed {self.speeds[0]:g} to {self.speeds[-1]:g}>")


def _unbalance_force(system, unbalances, profile, acceleration_terms):
    Q0 = unbalance_vector(system, unbalances)

    def force(t):
        """Q(t) = Re((Omega^2 - i Omega') Q0 e^{i theta}); ``t`` of shape (T,) gives (T, n)."""
        t = np.asarray(t, dtype=float)[..., None]
        w, a = profile.speed(t), profile.rate(t) * (1.0 if acceleration_terms else 0.0)
        return ((w ** 2 - 1j * a) * Q0 * np.exp(1j * profile.angle(t))).real

    force.vectorised = True
    return force


@speed_arguments("speed")
def unbalance_transient(model, speed, duration, dt=None, unbalances=None, eccentricity=1e-3, damping_scale=1.0,
                        acceleration_terms=True, every=1, points_per_revolution=200, initial="rest",
                        basis="free-free-eb", terms=10, **kwargs) -> TransientResult:
    """Unbalance response in time: ``speed`` is a number or a :class:`SpeedProfile`.

    ``initial="rest"`` starts from q = q' = 0; ``initial="steady"`` from the steady
    harmonic solution (Eq. 37) at the initial speed, so that a run-up begun
    above zero speed carries no start transient. Default ``dt``:
    ``points_per_revolution`` steps per revolution at the highest speed.
    """
    system = scale_damping(as_system(model, basis, terms, **kwargs), damping_scale)
    profile = _profile(speed)
    if unbalances is None:
        unbalances = disk_unbalances(system.rotor, eccentricity)
    elif isinstance(unbalances, Unbalance):
        unbalances = (unbalances,)
    if dt is None:
        top = float(np.max(profile.speed(np.linspace(0.0, duration, 101))))
        dt = min(2 * np.pi / (points_per_revolution * top), 0.05) if top > 0 else 0.05
    force = _unbalance_force(system, unbalances, profile, acceleration_terms)
    q0 = qdot0 = None
    if initial == "steady":
        from .unbalance import direct_response

        w0 = float(profile.speed(0.0))
        qhat = direct_response(system, [w0], unbalance_vector(system, unbalances))[0] * np.exp(1j * profile.angle(0.0))
        q0, qdot0 = qhat.real, (1j * w0 * qhat).real
    elif initial != "rest":
        raise AnalysisError(f"initial = {initial!r}: expected 'rest' or 'steady'")
    return integrate(system, duration, dt, force, profile, q0=q0, qdot0=qdot0,
                     acceleration_terms=acceleration_terms, every=every)


@speed_arguments("start", "stop")
def run_up_response(model, start, stop, acceleration, **kwargs) -> TransientResult:
    """Run-up through the critical speeds from ``start`` to ``stop`` at ``acceleration`` (from rest).

    The speed rises as Omega(t) = start + acceleration t until t = (stop - start) / acceleration,
    then stays at ``stop``; the unbalance load of docs/theory/unbalance.md, Eq. (10.1), at the
    running angle (with the terms of the angular acceleration unless ``acceleration_terms=False``)
    drives the equations of motion (docs/theory/matrices.md, Eq. (4.7)), integrated by Newmark's
    method (``unbalance_transient``) up to the end of the ramp.

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        An assembled system, a Rotor, a TOML file or an example name.
    start : float or Speed
        Speed at t = 0, >= 0: dimensionless, or on a model with scales also in units
        (``rz.rpm(...)``, see :mod:`ritzedu.units`).
    stop : float or Speed
        Final speed, > ``start``.
    acceleration : float
        dOmega/dt, > 0 (dimensionless, units of 1/tau^2).
    **kwargs
        Passed to ``unbalance_transient``: ``dt``,
        ``unbalances``, ``eccentricity`` (default 1e-3 on every disk), ``damping_scale``,
        ``acceleration_terms``, ``every``, ``points_per_revolution`` (default 200, for the
        default ``dt``), ``initial`` (``"rest"`` or ``"steady"``), ``basis``, ``terms`` and the
        other :func:`assemble` keywords.

    Returns
    -------
    TransientResult
        ``times`` (T,), ``speeds`` (T,) Omega(t), ``angles`` (T,), ``q`` and ``qdot`` (T, n)
        real; ``radius(x)``, ``envelope``, ``orbit``, ``.plot()``.

    Raises
    ------
    AnalysisError
        Not 0 <= start < stop with acceleration > 0, or an unknown ``initial``.
    UsageError, ModelFileError, RegistryError, BasisError
        A wrong keyword or ``model``, an unreadable model file, or a bad basis.

    See Also
    --------
    unbalance_response : the steady response at constant speeds.
    find_critical_speeds : the speeds the run-up passes.

    Examples
    --------
    >>> import ritzedu as rz
    >>> run = rz.run_up_response("lee2002", 2.0, 6.0, 2.0, terms=6)
    >>> f"{run.times[-1]:.3f}", f"{run.speeds[0]:.1f} -> {run.speeds[-1]:.1f}", run.q.shape[1]
    ('2.000', '2.0 -> 6.0', 24)
    """
    profile = run_up(start, stop, acceleration)
    return unbalance_transient(model, profile, profile.duration, **kwargs)
