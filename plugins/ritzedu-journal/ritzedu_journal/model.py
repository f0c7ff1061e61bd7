"""``short-journal``: the short plain journal bearing as a ritzedu bearing model.

Everything ritzedu needs from a bearing plugin is here: a subclass of
:class:`ritzedu.bearings.BearingModel` with a ``name``, a ``description``, the
declared :class:`~ritzedu.bearings.Parameter` s (with their kinds, so SI model
files convert), ``speed_dependent = True`` and ``coefficients(speed)``.
"""

from __future__ import annotations

import math

import numpy as np
from ritzedu.bearings import BearingModel, Parameter
from ritzedu.errors import ModelError

from .short_bearing import eccentricity_ratio, load_frame_coefficients, sommerfeld_number

__all__ = ["ShortJournal"]

_POSITIVE = ("diameter", "length", "clearance", "viscosity", "load")


class ShortJournal(BearingModel):
    """Short plain journal bearing (Ocvirk): eight speed-dependent coefficients.

    At spin speed Omega (dimensionless, like every parameter; SI in SI model files)
    the modified Sommerfeld number S_s = mu Omega D L_b^3 / (8 W c^2) gives the
    eccentricity ratio eps, and K = (W/c) R A(eps) R^T, C = (W/(c Omega)) R B(eps) R^T,
    R turning the load frame (u along the load) onto (y, z) by ``load_angle``.

    Below the speed at which eps would exceed ``max_eccentricity`` (the journal
    nears the bearing wall, and at rest the short-bearing solution has no finite
    limit) the coefficients are held at their values at that speed.
    """

    name = "short-journal"
    description = "short plain journal bearing (Ocvirk): coefficients from the Sommerfeld number"
    speed_dependent = True
    parameters = (
        Parameter("diameter", "journal diameter D", "length"),
        Parameter("length", "bearing length L_b (short-bearing theory wants L_b/D <= 0.5)", "length"),
        Parameter("clearance", "radial clearance c", "length"),
        Parameter("viscosity", "oil viscosity mu", "viscosity"),
        Parameter("load", "static load W carried by the bearing", "force"),
        Parameter("load_angle", "direction of the static load on the journal, degrees from +Y towards +Z",
                  "angle", default=0.0),
        Parameter("max_eccentricity", "eccentricity ratio below which the coefficients follow the speed",
                  default=0.9, minimum=0.05, maximum=0.99),
    )

    @classmethod
    def validate(cls, params, label=None):
        out = super().validate(params, label)  # names, types, finiteness, declared ranges
        label = label or f"bearing {cls.name!r}"
        for name in _POSITIVE:
            if out[name] <= 0.0:
                raise ModelError(f"{label}: {name} = {out[name]!r}: must be positive")
        if out["clearance"] >= out["diameter"] / 2:
            raise ModelError(f"{label}: clearance = {out['clearance']!r}: must be smaller than the radius "
                             f"diameter/2 = {out['diameter'] / 2!r}")
        _derived(out, label)  # values each in range can still overflow or underflow together
        return out

    @classmethod
    def example_parameters(cls):
        # used by ritzedu's contract check when the plugin loads (the default, 1 for every
        # required parameter, would put the clearance at the journal's radius)
        return {"diameter": 0.1, "length": 0.04, "clearance": 1e-4, "viscosity": 1.0, "load": 1.0}

    def __init__(self, label=None, **params):
        super().__init__(label, **params)
        p = self.params
        self._s_per_speed, self.hold_speed = _derived(p, label or f"bearing {self.name!r}")
        angle = math.radians(p["load_angle"])
        self._frame = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])

    def sommerfeld(self, speed: float) -> float:
        """Modified Sommerfeld number at ``speed`` (held below :attr:`hold_speed`)."""
        return self._s_per_speed * max(float(speed), self.hold_speed)

    def eccentricity(self, speed: float) -> float:
        """Static eccentricity ratio e/c at ``speed``."""
        return eccentricity_ratio(self.sommerfeld(speed))

    def coefficients(self, speed):
        omega = max(float(speed), self.hold_speed)
        A, B = load_frame_coefficients(eccentricity_ratio(self._s_per_speed * omega))
        R = self._frame
        scale = self.params["load"] / self.params["clearance"]
        return scale * (R @ A @ R.T), (scale / omega) * (R @ B @ R.T)


def _derived(p, label):
    """``(S_s per unit speed, hold speed)`` of the parameters ``p``, or a ModelError naming them when
    their combination overflows or underflows double precision (a clearance of 1e-200 squares to
    zero; a viscosity of 1e-300 times a length cubed underflows): S_s = mu D L_b^3 / (8 W c^2) must
    be a positive, finite number, and so must the speed below which the coefficients are held,
    the stiffness scale W/c and the damping scale W/(c Omega) there (its largest value)."""
    names = "viscosity, diameter, length, load and clearance"
    with np.errstate(all="ignore"):
        c2 = p["clearance"] ** 2
        s = p["viscosity"] * p["diameter"] * p["length"] ** 3 / (8.0 * p["load"] * c2) if c2 > 0 else math.inf
        hold = sommerfeld_number(p["max_eccentricity"]) / s if 0 < s < math.inf else math.nan
        scale = p["load"] / p["clearance"]
    for what, value in (("the modified Sommerfeld number per unit speed mu D L_b^3/(8 W c^2)", s),
                        ("the speed below which the coefficients are held", hold),
                        ("the stiffness scale W/c", scale),
                        ("the damping scale W/(c Omega) at that speed", scale / hold if hold > 0 else math.nan)):
        if not (0 < value < math.inf):
            raise ModelError(f"{label}: {names} = {p['viscosity']!r}, {p['diameter']!r}, {p['length']!r}, "
                             f"{p['load']!r}, {p['clearance']!r}: {what} is {value!r}, beyond double precision "
                             "(overflow or underflow); give the parameters in units where they are of moderate "
                             "size (a dimensionless model: as scaled in the model-file reference)")
    return s, hold
