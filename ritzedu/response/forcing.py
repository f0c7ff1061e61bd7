"""Unbalance loads (theory: docs/theory/unbalance.md, Eqs. 33-35) and a damping-scaled copy of a system.

An unbalance of mass ratio m (scaled by rho A L) at eccentricity eps (scaled by
L) and angle phase, at station x, on a shaft turning through the angle
theta(t) (theta' = Omega), loads the v and w equations with

    Q^v = psi(x) m eps (Omega^2 cos(theta + phase) + Omega' sin(theta + phase)),
    Q^w = psi(x) m eps (Omega^2 sin(theta + phase) - Omega' cos(theta + phase)),

the inertia of the eccentric mass (the Omega' terms vanish at constant speed).
With the speed-independent complex vector Q0 (Q0^v = psi(x) m eps e^{i phase},
Q0^w = -i Q0^v) this is Q(t) = Re((Omega^2 - i Omega') Q0 e^{i theta}); at
constant speed Qhat = Omega^2 Q0 (Eq. 35 with the -i the printed paper drops:
without it the load would not rotate forward).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import finite, nonnegative, positive, unit_interval
from ..errors import AnalysisError

__all__ = ["Unbalance", "disk_unbalances", "unbalance_vector", "scale_damping"]


@dataclass(frozen=True)
class Unbalance:
    """An unbalance at station ``x``: mass ratio, eccentricity (scaled by L), phase (radians).

    Use :meth:`on_disk` for the paper's case, an eccentric disk (m = mu_d). Theory:
    docs/theory/unbalance.md, Eq. (10.1): the force has magnitude m eps Omega^2 and turns with
    the shaft.

    Parameters
    ----------
    x : float
        Station x/L, 0 to 1.
    mass_ratio : float
        m/(rho A L) of the unbalance mass, > 0.
    eccentricity : float
        eps, its distance from the axis scaled by L, 0 or within limits.ECCENTRICITY_RANGE.
    phase : float, default 0
        Angular position at t = 0, in radians.

    Raises
    ------
    AnalysisError
        x outside [0, 1], mass_ratio <= 0, an eccentricity out of its range or a
        non-finite phase; the message names the field (``unbalance.x``).

    See Also
    --------
    ritzedu.unbalance_response, ritzedu.run_up_response

    Examples
    --------
    >>> import ritzedu as rz
    >>> unbalance = rz.Unbalance.on_disk(rz.load("lee2002"), 0, 1e-3)
    >>> unbalance.x, unbalance.mass_ratio, f"{unbalance.amplitude:.4e}"
    (1.0, 0.4775, '4.7750e-04')
    """

    x: float
    mass_ratio: float
    eccentricity: float
    phase: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "x", unit_interval("unbalance.x", self.x, AnalysisError))
        from ..limits import ECCENTRICITY_RANGE, MAX_MASS_RATIO

        object.__setattr__(self, "mass_ratio", positive("unbalance.mass_ratio", self.mass_ratio, AnalysisError,
                                                        maximum=MAX_MASS_RATIO))
        low, high = ECCENTRICITY_RANGE
        e = nonnegative("unbalance.eccentricity", self.eccentricity, AnalysisError, maximum=high)
        if 0.0 < e < low:
            raise AnalysisError(f"unbalance.eccentricity = {e!r}: below {low:g}, where the response underflows "
                                "to zero (it is linear in the eccentricity: compute at 1e-3 and scale; see "
                                "ritzedu.limits.ECCENTRICITY_RANGE)")
        object.__setattr__(self, "eccentricity", e)
        object.__setattr__(self, "phase", finite("unbalance.phase", self.phase, AnalysisError))

    @classmethod
    def on_disk(cls, rotor, index: int, eccentricity: float, phase: float = 0.0) -> "Unbalance":
        """The eccentricity ``eccentricity`` of disk ``index`` of ``rotor`` (mass ratio mu_d).

        Parameters
        ----------
        rotor : Rotor
            The model.
        index : int
            0-based disk index.
        eccentricity : float
            The disk's mass centre's distance from the axis, scaled by L.
        phase : float, default 0
            Angular position at t = 0, in radians.

        Returns
        -------
        Unbalance
            At the disk's x, with its mass ratio.

        Raises
        ------
        AnalysisError
            ``index`` is not a disk of ``rotor``, or a value is out of range.
        """
        disks = rotor.disks
        if isinstance(index, bool) or not isinstance(index, (int, np.integer)) or not 0 <= index < len(disks):
            raise AnalysisError(f"disk index = {index!r}: the rotor has {len(disks)} disk(s) "
                                f"(indices 0 to {len(disks) - 1})")
        d = disks[index]
        return cls(d.x, d.mass_ratio, eccentricity, phase)

    @property
    def amplitude(self) -> float:
        """m eps: the force per unit Omega^2."""
        return self.mass_ratio * self.eccentricity


def disk_unbalances(rotor, eccentricity: float = 1e-3, phase: float = 0.0) -> tuple:
    """The same eccentricity and phase on every disk (the CLI default)."""
    if not rotor.disks:
        raise AnalysisError(f"rotor {rotor.name!r} has no disks: give the unbalances explicitly, "
                            "e.g. Unbalance(x=1.0, mass_ratio=0.1, eccentricity=1e-3)")
    return tuple(Unbalance.on_disk(rotor, i, eccentricity, phase) for i in range(len(rotor.disks)))


def unbalance_vector(system, unbalances):
    """Q0, shape ``(n,)`` complex: the unbalance load per unit Omega^2 (Qhat = Omega^2 Q0)."""
    unbalances = tuple(unbalances) if hasattr(unbalances, "__iter__") else ()
    if not unbalances or not all(isinstance(u, Unbalance) for u in unbalances):
        raise AnalysisError("unbalances: expected one or more Unbalance(x, mass_ratio, eccentricity, phase)")
    sl = system.slices
    x = np.array([u.x for u in unbalances])
    amp = np.array([u.amplitude * np.exp(1j * u.phase) for u in unbalances])
    Q0 = np.zeros(system.n, dtype=complex)
    Q0[sl["v"]] = system.field_values(x, "v").T @ amp
    Q0[sl["w"]] = -1j * (system.field_values(x, "w").T @ amp)
    return Q0


def scale_damping(system, factor: float):
    """A copy of ``system`` whose damping (shaft and bearings) is ``factor`` times the original.

    ``factor = 0.01`` is the paper's 1 % case (Fig. 9); ``factor = 1`` returns
    ``system`` itself. See :meth:`~ritzedu.assembly.RitzSystem.with_damping_scale`.
    """
    factor = nonnegative("damping scale", factor, AnalysisError)
    return system.with_damping_scale(factor)
