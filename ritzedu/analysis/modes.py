"""Natural mode functions along the shaft (Eq. 30) and their whirl ellipses (theory: docs/theory/whirl.md).

Mode functions (Eq. 30): for the right eigenvector Phi of a mode (state [q; q_t]),
Psi_v(x) = sum_j psi_j(x) Phi_(j), Psi_alpha(x) = sum_j phi_j(x) Phi_(N+j), and
likewise Psi_w, Psi_beta, each complex, evaluated at any x in [0, 1].

Whirl ellipse at one x: with v = Re(V e^{i w t}), w = Re(W e^{i w t}) the point
v + i w traces r_f e^{i w t} + r_b e^{-i w t}, r_f = (V + i W)/2 (forward circle,
turning from +Y to +Z with the spin), r_b = (conj V + i conj W)/2 (backward). So

    a = |r_f| + |r_b|      semi-major axis,
    b = |r_f| - |r_b|      signed semi-minor axis, b > 0 forward whirl,
    theta = (arg r_f + arg r_b)/2   tilt of the major axis from +Y towards +Z,

theta in (-pi/2, pi/2] (an axis has no direction). theta does not change when
(V, W) is multiplied by a complex number, so it does not depend on the phase of
the eigenvector; it is NaN where the orbit is a circle or a point (no major axis).

Normalization ("peak", the default): each mode is scaled so that the largest
semi-major axis on the shaft is a = 1 (found on a fixed grid of 401 points plus
the disk and bearing stations, whatever x is asked for), and its phase is turned
so that at that station the orbit is at the end of its major axis at t = 0 with
Re V >= 0. a, b (and theta) therefore compare across modes and speeds.
``normalize="mass"`` keeps the modal-mass scaling of :func:`~ritzedu.analysis.modal`
(q^H M q = 1) with the same phase rule.

Forward, backward or mixed is decided for the whole mode by the mass-weighted
whirl ratio of :mod:`ritzedu.analysis.whirl` (dominant sense along the shaft),
not by the sign of b at one station.
"""

from __future__ import annotations

import numpy as np

from .._api import speed_arguments
from ..errors import AnalysisError

from ..assembly.system import FIELDS
from ..results import DEFAULT_BASIS, DEFAULT_TERMS, Result, freeze
from .eigen import classify_modes

__all__ = ["ellipse_parameters", "orbit_points", "mode_functions", "ModeShape", "mode_shape",
           "mode_shapes", "critical_mode_shapes", "NORMALIZATIONS"]

NORMALIZATIONS = ("peak", "mass")
_REFERENCE_POINTS = 401
_CIRCLE_TOL = 1e-9


def ellipse_parameters(V, W):
    """Semi-major a, signed semi-minor b (> 0 forward) and tilt theta of the orbits of V, W.

    ``V`` and ``W`` are complex arrays of the same shape; the three outputs share
    it. theta (radians, in (-pi/2, pi/2]) is NaN where |r_f| or |r_b| is below
    1e-9 a (a circle or a point has no major axis).
    """
    from .whirl import circular_components

    rf, rb = circular_components(V, W)
    mf, mb = np.abs(rf), np.abs(rb)
    a = mf + mb
    b = mf - mb
    theta = 0.5 * (np.angle(rf) + np.angle(rb))
    # fold into (-pi/2, pi/2]
    theta = theta - np.pi * np.ceil((theta - np.pi / 2) / np.pi)
    degenerate = np.minimum(mf, mb) <= _CIRCLE_TOL * np.where(a > 0, a, 1.0)
    theta = np.where(degenerate, np.nan, theta)
    return a, b, theta


def orbit_points(V, W, count: int = 73):
    """The orbit (y(t), z(t)) = (Re V e^{it}, Re W e^{it}) at ``count`` phases over one period.

    Returns two arrays of shape ``np.shape(V) + (count,)``; a ``count`` that is not a whole
    number from 2 to 1000000 is a :class:`~ritzedu.errors.UsageError` (every orbit method checks here).
    """
    from .._validate import whole
    from ..errors import UsageError

    count = whole("count", count, 2, 1_000_000, UsageError)
    phase = np.exp(1j * np.linspace(0.0, 2.0 * np.pi, count))
    V = np.asarray(V)[..., None]
    W = np.asarray(W)[..., None]
    return (V * phase).real, (W * phase).real


def mode_functions(system, vectors, x):
    """Eq. 30: the four mode functions at ``x`` for right eigenvectors ``vectors``.

    ``vectors`` has shape ``(2n,)``/``(n,)`` or ``(2n, k)``/``(n, k)`` (only the q
    part is used); ``x`` shape ``(m,)``. Returns a dict field -> complex array of
    shape ``(m,)`` or ``(m, k)``.
    """
    from .._api import stations

    x = np.atleast_1d(stations(x))
    sl = system.slices
    return {f: system.field_values(x, f) @ np.asarray(vectors)[sl[f]] for f in FIELDS}


def _reference_x(system):
    return np.union1d(np.linspace(0.0, 1.0, _REFERENCE_POINTS), system.rotor.stations)


def _normalizing_factor(system, q, normalize):
    """Complex c such that c q satisfies the stated normalization (see module docstring)."""
    if normalize not in NORMALIZATIONS:
        raise AnalysisError(f"normalize = {normalize!r}: expected one of {', '.join(NORMALIZATIONS)}")
    f = mode_functions(system, q, _reference_x(system))
    a, _, _ = ellipse_parameters(f["v"], f["w"])
    k = int(np.argmax(a))
    from .whirl import circular_components

    rf, rb = circular_components(f["v"][k], f["w"][k])
    # multiplying V, W by c turns r_f by arg c and r_b by -arg c
    if abs(rf) > 0 and abs(rb) > 0:
        turn = np.exp(0.5j * (np.angle(rb) - np.angle(rf)))  # r_f, r_b aligned at t = 0
    elif abs(rf) > 0:
        turn = np.exp(-1j * np.angle(rf))
    else:
        turn = np.exp(1j * np.angle(rb))
    if (turn * f["v"][k]).real < -1e-12 * a[k]:
        turn = -turn
    if normalize == "mass":
        mass = np.real(np.conj(q) @ system.M @ q)
        return turn / np.sqrt(mass) if mass > 0 else turn
    return turn / a[k] if a[k] > 0 else turn


class ModeShape(Result):
    """One natural mode along the shaft at one spin speed.

    Made by :func:`~ritzedu.mode_shape` (theory: docs/theory/mode_functions.md, the paper's
    Eq. 30). Dimensionless throughout; arrays are read-only.

    Attributes
    ----------
    system : RitzSystem
        The assembled model.
    speed : float
        Spin speed Omega (dimensionless), >= 0.
    eigenvalue : complex
        lambda (Im >= 0); the frequency is Im(lambda).
    mode : int
        0-based index of the mode in :func:`~ritzedu.modal` order (ascending frequency).
    q : ndarray of complex, shape (n,)
        Generalized coordinates of the normalized mode.
    x : ndarray of float, shape (m,)
        Stations along the shaft, x/L in [0, 1].
    fields : dict of str to ndarray
        ``"v"``, ``"alpha"``, ``"w"``, ``"beta"`` -> (m,) complex mode functions (Eq. 30).
    a, b, theta : ndarray of float, shape (m,)
        Whirl ellipse along x: semi-axes a >= b >= 0 and orientation theta in radians.
    whirl_ratio : float
        Dominant whirl ratio of the whole mode, -1 (backward) to 1 (forward).
    whirl : str
        ``"forward"``, ``"backward"`` or ``"mixed"``.
    normalize : str
        ``"peak"`` (max a = 1 on the shaft) or ``"mass"`` (q^H M q = 1).
    label : str
        A short legend label.

    See Also
    --------
    ritzedu.mode_shape, ritzedu.mode_shapes, ritzedu.critical_mode_shapes
    ritzedu.plotting.plot_mode_orbits : what ``plot()`` draws.

    Examples
    --------
    >>> import ritzedu as rz
    >>> shape = rz.mode_shape("lee2002", 10.0, 0, terms=6)
    >>> shape.whirl, shape.normalize, shape.x.shape == shape.a.shape
    ('backward', 'peak', True)
    >>> f"{shape.a.max():.3f}"
    '1.000'
    """

    def __init__(self, system, speed, eigenvalue, vector, x=None, normalize="peak", mode=None, label=None):
        self.system = system
        self.speed = float(speed)
        self.eigenvalue = complex(eigenvalue)
        self.mode = mode
        self.normalize = normalize
        vector = np.asarray(vector)
        ratio, whirl = classify_modes(system, vector[:, None])
        self.whirl_ratio, self.whirl = float(ratio[0]), str(whirl[0])
        q = vector[: system.n]
        self.q = freeze(q * _normalizing_factor(system, q, normalize))
        from .._api import stations

        self.x = freeze(np.linspace(0.0, 1.0, 101) if x is None else np.array(stations(x), dtype=float, ndmin=1))
        self.fields = {f: freeze(v) for f, v in mode_functions(system, self.q, self.x).items()}
        self.a, self.b, self.theta = freeze(*ellipse_parameters(self.fields["v"], self.fields["w"]))
        which = "mode" if mode is None else f"mode {mode + 1}"
        self.label = label or f"{which} at speed {self.speed:.4g}"

    @property
    def frequency(self) -> float:
        """The whirl frequency Im(lambda) (dimensionless)."""
        return self.eigenvalue.imag

    @property
    def theta_deg(self):
        """The ellipse orientation theta along x, in degrees (ndarray)."""
        return np.degrees(self.theta)

    def at(self, x):
        """Mode functions at other stations: dict field -> complex array like ``x``.

        Parameters
        ----------
        x : float or array_like of float
            Stations x/L in [0, 1].

        Returns
        -------
        dict of str to ndarray
            ``"v"``, ``"alpha"``, ``"w"``, ``"beta"`` -> complex values shaped like ``x``
            (theory: docs/theory/mode_functions.md).
        """
        return mode_functions(self.system, self.q, x)

    def ellipse_at(self, x):
        """(a, b, theta) at other stations: semi-axes a >= abs(b), b > 0 forward whirl, and the
        orientation theta in radians; each shaped like ``x`` (stations x/L in [0, 1]).

        Parameters
        ----------
        x : float or array_like of float
            Stations x/L in [0, 1].

        Returns
        -------
        tuple of ndarray
            ``(a, b, theta)``: semi-axes in the mode's normalization and theta in radians.

        See Also
        --------
        orbit
        """
        f = self.at(x)
        return ellipse_parameters(f["v"], f["w"])

    def orbit(self, x, count=73):
        """Orbit (y, z) of the cross-section at ``x`` over one period: two arrays ``(m, count)``.

        Parameters
        ----------
        x : float or array_like of float
            The m stations x/L in [0, 1].
        count : int, default 73
            Samples of one period, >= 2.

        Returns
        -------
        tuple of ndarray
            (y, z), each of shape (m, count), in the mode's normalization.
        """
        f = self.at(x)
        return orbit_points(f["v"], f["w"], count)

    def _data(self):
        return {"speed": self.speed, "frequency": self.frequency, "whirl": self.whirl,
                "whirl_ratio": self.whirl_ratio, "normalize": self.normalize, "x": self.x,
                "a": self.a, "b": self.b, "theta_deg": self.theta_deg}

    def plot(self, kind="ellipse", ax=None, **kwargs):
        """``kind="ellipse"``: a, b, theta along x (the paper's Figs. 6-8); ``"3d"``: the whirling
        shaft; ``"orbits"``: orbits at a few stations.

        Parameters
        ----------
        kind : {"ellipse", "3d", "orbits"}, default "ellipse"
            Which figure.
        ax : matplotlib.axes.Axes, optional
            Axes to draw on (``"ellipse"``: three axes; default: a new figure).
        **kwargs
            Passed on to :func:`~ritzedu.plotting.plot_ellipse_parameters`,
            :func:`~ritzedu.plotting.plot_mode_3d` or :func:`~ritzedu.plotting.plot_mode_orbits`.

        Returns
        -------
        matplotlib.axes.Axes or ndarray of Axes
            What the plotting function returns.

        Raises
        ------
        AnalysisError
            ``kind`` is not one of the three.
        """
        from ..plotting import modes as pm

        if kind == "ellipse":
            return pm.plot_ellipse_parameters([self], ax=ax, **kwargs)
        if kind == "3d":
            return pm.plot_mode_3d(self, ax=ax, **kwargs)
        if kind == "orbits":
            return pm.plot_mode_orbits(self, ax=ax, **kwargs)
        raise AnalysisError(f"kind = {kind!r}: expected 'ellipse', '3d' or 'orbits'")

    def _columns(self):
        return ["x", "a", "b", "theta (deg)"]

    def _rows(self, count=11):
        idx = np.unique(np.linspace(0, self.x.size - 1, min(count, self.x.size)).round().astype(int))
        return [[float(self.x[i]), float(self.a[i]), float(self.b[i]), float(self.theta_deg[i])] for i in idx]

    def _title(self):
        return (f"{self.label}: frequency {self.frequency:.6g}, {self.whirl} whirl "
                f"(ratio {self.whirl_ratio:+.3f}), normalized {self.normalize!r}")

    def __repr__(self):
        return f"<ModeShape speed={self.speed:g} frequency={self.frequency:.6g} {self.whirl}>"


@speed_arguments("speed")
def mode_shape(model, speed, mode=0, x=None, normalize="peak", basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, **kwargs):
    """The ``mode``-th mode (0 = lowest frequency) of ``model`` at ``speed`` as a :class:`ModeShape`.

    The mode functions are the Ritz series evaluated with the mode's eigenvector (theory:
    docs/theory/mode_functions.md, Eq. (9.1), the paper's Eq. 30); at each station the motion
    is an ellipse, Eqs. (9.2)-(9.3), with semi-axes a, b and angle theta; its whirl as in
    docs/theory/whirl.md, Eq. (8.2).

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        An assembled system, a Rotor, a TOML file or an example name (``"lee2002"``).
    speed : float, Speed or str
        Spin speed, dimensionless (0 to ``ritzedu.limits.MAX_SPEED``), or on a model with scales
        (SI) also in units: ``rz.rpm(4775)``, ``rz.rad_per_s(500)``, ``rz.hz(80)``,
        ``"500rad/s"`` (see :mod:`ritzedu.units`).
    mode : int, default 0
        0-based index of the mode in :func:`modal` order (ascending frequency), 0 to n - 1.
    x : float or array_like, optional
        Stations x = X/L in [0, 1] (default: 101 equally spaced).
    normalize : {"peak", "mass"}, default "peak"
        "peak": largest ellipse semi-axis a on the shaft = 1; "mass": q^H M q = 1.
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled (see :func:`assemble`).
    terms : int, default 10
        N, functions per displacement series (see :func:`assemble`).
    **kwargs
        Other :func:`assemble` keywords.

    Returns
    -------
    ModeShape
        ``frequency``, ``eigenvalue``, ``whirl`` and ``whirl_ratio``; along ``x`` the complex
        ``fields`` v, alpha, w, beta and the ellipse ``a``, ``b``, ``theta``; ``.plot()``.

    Raises
    ------
    AnalysisError
        ``mode`` out of range, an unknown ``normalize``, stations outside [0, 1], or a bad
        ``speed``.
    UsageError, ModelFileError, RegistryError, BasisError
        As for :func:`modal`.

    See Also
    --------
    mode_shapes : several modes at once.
    critical_mode_shapes : the modes at the critical speeds.
    modal : the eigen-analysis.

    Examples
    --------
    >>> import ritzedu as rz
    >>> shape = rz.mode_shape("lee2002", 10.0, mode=0, terms=6)
    >>> f"{shape.frequency:.3f}", shape.whirl, f"{shape.whirl_ratio:.3f}"
    ('3.997', 'backward', '-0.884')
    >>> shape.x.shape, round(float(shape.a.max()), 6)
    ((101,), 1.0)
    """
    return mode_shapes(model, speed, [mode], x, normalize, basis, terms, **kwargs)[0]


@speed_arguments("speed")
def mode_shapes(model, speed, modes=(0, 1), x=None, normalize="peak", basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, **kwargs):
    """Several modes at one speed: a list of :class:`ModeShape` (``modes`` are 0-based indices).

    One eigen-analysis (:func:`modal`) for all of them; each shape as in :func:`mode_shape`
    (theory: docs/theory/mode_functions.md, Eqs. (9.1)-(9.3)).

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        An assembled system, a Rotor, a TOML file or an example name.
    speed : float, Speed or str
        Spin speed, dimensionless or in units (as for :func:`mode_shape`).
    modes : sequence of int, default (0, 1)
        0-based mode indices in ascending frequency, each 0 to n - 1.
    x : float or array_like, optional
        Stations in [0, 1] (default: 101 equally spaced).
    normalize : {"peak", "mass"}, default "peak"
        Normalisation of each shape (see :func:`mode_shape`).
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled.
    terms : int, default 10
        N, functions per displacement series.
    **kwargs
        Other :func:`assemble` keywords.

    Returns
    -------
    list of ModeShape
        One per entry of ``modes``, in that order.

    Raises
    ------
    AnalysisError
        A mode index out of range (the message gives the range), or the errors of
        :func:`mode_shape`.

    See Also
    --------
    mode_shape : one mode.

    Examples
    --------
    >>> import ritzedu as rz
    >>> shapes = rz.mode_shapes("lee2002", 10.0, modes=(0, 1, 2), terms=6)
    >>> [(s.mode, s.whirl) for s in shapes]
    [(0, 'backward'), (1, 'forward'), (2, 'backward')]
    """
    from ..errors import AnalysisError
    from .modal import modal

    result = modal(model, speed, basis=basis, terms=terms, **kwargs)
    count = len(result.eigenvalues)
    out = []
    for k in modes:
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 0 <= k < count:
            raise AnalysisError(f"mode = {k!r}: expected a whole number from 0 to {count - 1} (0 = lowest)")
        out.append(ModeShape(result.system, result.speed, result.eigenvalues[k], result.vectors[:, k], x,
                             normalize, mode=int(k)))
    return out


def critical_mode_shapes(critical, which=None, x=None, normalize="peak"):
    """Mode shapes at critical speeds (the paper's Figs. 6-8).

    The mode at each critical speed is the one whose eigenvalue there is closest to the critical
    speed's eigenvalue; its shape as in :func:`mode_shape` (theory: docs/theory/mode_functions.md,
    Eqs. (9.1)-(9.3)), labelled "critical speed i (speed, whirl)".

    Parameters
    ----------
    critical : CriticalSpeeds
        The result of :func:`find_critical_speeds` (its system is reused, not reassembled).
    which : int or sequence of int, optional
        0-based indices of the critical speeds to take, each 0 to ``len(critical) - 1``
        (default all).
    x : float or array_like, optional
        Stations x = X/L in [0, 1] (default: 101 equally spaced).
    normalize : {"peak", "mass"}, default "peak"
        "peak": largest ellipse semi-axis on the shaft = 1; "mass": q^H M q = 1.

    Returns
    -------
    list of ModeShape
        One per critical speed taken, in the order of ``which``.

    Raises
    ------
    AnalysisError
        An index in ``which`` out of range, an unknown ``normalize`` or stations outside [0, 1].

    See Also
    --------
    find_critical_speeds : the critical speeds.
    mode_shape : a mode at any speed.

    Examples
    --------
    >>> import ritzedu as rz
    >>> critical = rz.find_critical_speeds("lee2002", max_speed=20, count=21, terms=6)
    >>> [(f"{s.frequency:.3f}", s.whirl) for s in rz.critical_mode_shapes(critical)]
    [('4.049', 'backward'), ('4.193', 'forward')]
    """
    from .modal import modal

    system = critical.system
    from .._api import index

    idx = range(len(critical)) if which is None else [
        index(i, len(critical), "which", "critical speeds") for i in np.atleast_1d(which).tolist()]
    out = []
    for i in idx:
        c = critical[i]
        result = modal(system, c.speed)
        k = int(np.argmin(np.abs(result.eigenvalues - c.eigenvalue)))
        out.append(ModeShape(system, c.speed, result.eigenvalues[k], result.vectors[:, k], x, normalize,
                             mode=k, label=f"critical speed {i + 1} ({c.speed:.4g}, {c.whirl})"))
    return out
