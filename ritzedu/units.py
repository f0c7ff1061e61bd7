"""Spin speeds in the user's units: rad/s, rpm and Hz, resolved against a rotor's time scale.

ritzedu computes with the dimensionless spin speed Omega = omega tau (omega in rad/s, tau =
sqrt(rho A L^4 / (E I)) in s, the rotor's ``scales.tau``; theory: docs/theory/scaling.md). A
model that carries its scales (an SI model file, ``Rotor.from_si`` or a ``[scales]`` table)
also takes speeds in units, wherever a speed is an argument:

* value objects: ``rpm(4775)``, ``rad_per_s(500)``, ``hz(80)`` (a :class:`Speed`: value and
  unit; the value may be an array, e.g. ``rpm(numpy.linspace(0, 14000, 50))``);
* strings: ``"4775rpm"``, ``"500 rad/s"``, ``"80Hz"``; ranges ``"0:1500rad/s:100"`` and
  ``"0:1500rad/s"``, the unit written once (on START or STOP, applying to both) or on each;
* tuples and lists of these (``(rpm(0), rpm(14000))``), bare numbers mixed in.

Conversions: 1 rpm = 2 pi / 60 rad/s, 1 Hz (revolutions per second) = 2 pi rad/s,
Omega = omega[rad/s] * tau. A bare number (or a string without a unit) stays dimensionless,
exactly as before. Units are ``rad/s``, ``rpm`` and ``Hz`` (case does not matter).

A unit on a model without scales raises :class:`~ritzedu.errors.UsageError` naming the argument;
a malformed string :class:`~ritzedu.errors.AnalysisError` (a bad value, as for any speed), naming
the argument and listing the accepted units. :func:`resolve` is the one seam the
analyses (``ritzedu._api.speed_arguments``) and the command line use. This module imports no
numpy unless an array is converted, so ``import ritzedu`` stays light.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from .errors import AnalysisError, UsageError

__all__ = ["Speed", "rpm", "rad_per_s", "hz", "UNITS", "parse", "resolve", "has_unit", "to_rad_per_s", "si_scales",
           "stiffness_text", "damping_text", "speed_text"]

#: accepted unit -> rad/s per unit
UNITS = {"rad/s": 1.0, "rpm": 2.0 * math.pi / 60.0, "Hz": 2.0 * math.pi}
_CANONICAL = {name.lower(): name for name in UNITS}
_ACCEPTED = "rad/s, rpm or Hz"
_NUMBER = re.compile(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


@dataclass(frozen=True)
class Speed:
    """A spin speed with its unit: ``value`` (a number, or an array of them) in ``unit``
    (``"rad/s"``, ``"rpm"`` or ``"Hz"``). :meth:`dimensionless` gives Omega = omega tau."""

    value: object
    unit: str

    def __post_init__(self):
        unit = _CANONICAL.get(str(self.unit).lower()) if isinstance(self.unit, str) else None
        if unit is None:
            raise UsageError(f"unit = {self.unit!r}: expected {_ACCEPTED}")
        object.__setattr__(self, "unit", unit)
        value = self.value
        if isinstance(value, bool):
            raise UsageError(f"{unit} value = {value!r}: expected a number or an array of numbers")
        if isinstance(value, (int, float)) or type(value).__module__ == "numpy" and getattr(value, "ndim", 1) == 0:
            try:
                value = float(value)
            except OverflowError:  # an integer beyond the float range
                raise UsageError(f"{unit} value: too large, beyond the floating-point range") from None
            if not math.isfinite(value):
                raise UsageError(f"{unit} value = {value!r}: must be a finite number")
        else:
            import numpy as np

            try:
                value = np.array(value, dtype=float)
            except (TypeError, ValueError):
                raise UsageError(f"{unit} value = {value!r:.60}: expected a number or an array of numbers") from None
            if value.ndim == 0 or not np.all(np.isfinite(value)):
                raise UsageError(f"{unit} value = {self.value!r:.60}: expected a finite number or an array of them")
            value.flags.writeable = False
        object.__setattr__(self, "value", value)

    @property
    def rad_per_s(self):
        """The speed in rad/s."""
        return self.value * UNITS[self.unit]

    def dimensionless(self, tau: float):
        """Omega = omega[rad/s] * tau (tau in s, the rotor's ``scales.tau``).

        Parameters
        ----------
        tau : float
            The rotor's time scale in s (``rotor.scales.tau``), > 0.

        Returns
        -------
        float or ndarray
            The dimensionless speed (shaped like ``value``).
        """
        return self.rad_per_s * tau

    def __eq__(self, other):
        if not isinstance(other, Speed):
            return NotImplemented
        if isinstance(self.value, float) and isinstance(other.value, float):
            return self.unit == other.unit and self.value == other.value
        import numpy as np

        return self.unit == other.unit and bool(np.array_equal(self.value, other.value))

    __hash__ = None

    def __str__(self):
        value = f"{self.value:g}" if isinstance(self.value, float) else f"{self.value.tolist()}"
        return f"{value} {self.unit}"

    def __repr__(self):
        return f"ritzedu.units.Speed({self.value!r}, {self.unit!r})"


def rpm(value) -> Speed:
    """A spin speed in revolutions per minute (1 rpm = 2 pi / 60 rad/s).

    Any analysis's speed argument accepts it on a model with scales: the analysis makes it
    dimensionless, Omega = omega tau (theory: docs/theory/scaling.md, Eq. (1.1)), with tau
    from ``rotor.scales``; results stay dimensionless.

    Parameters
    ----------
    value : float or array_like of float
        The speed(s) in rpm; finite. The sign is checked by the analysis that uses it
        (speeds from 0 up).

    Returns
    -------
    Speed
        ``value`` with the unit ``"rpm"``; ``.rad_per_s`` converts, ``.dimensionless(tau)``
        gives Omega.

    Raises
    ------
    UsageError
        ``value`` is not a finite number or array of numbers (a bool is refused).

    See Also
    --------
    rad_per_s, hz : the other units.
    modal : an analysis taking a speed in units.

    Examples
    --------
    >>> import ritzedu as rz
    >>> speed = rz.rpm(4775)
    >>> print(speed, f"= {speed.rad_per_s:.2f} rad/s")
    4775 rpm = 500.04 rad/s
    >>> round(rz.modal("lee2002", speed, terms=6).speed, 4)
    0.8001
    """
    return Speed(value, "rpm")


def rad_per_s(value) -> Speed:
    """A spin speed in rad/s.

    On a model with scales, an analysis turns it into Omega = omega tau (theory:
    docs/theory/scaling.md, Eq. (1.1)), tau in s from ``rotor.scales``.

    Parameters
    ----------
    value : float or array_like of float
        The angular speed(s) in rad/s; finite (negative values are refused by the analyses).

    Returns
    -------
    Speed
        ``value`` with the unit ``"rad/s"``.

    Raises
    ------
    UsageError
        ``value`` is not a finite number or an array of finite numbers.

    See Also
    --------
    rpm, hz : the other units.

    Examples
    --------
    >>> import ritzedu as rz
    >>> speed = rz.rad_per_s(500)
    >>> speed.dimensionless(0.0016)  # tau = 0.0016 s (the lee2002 rotor)
    0.8
    """
    return Speed(value, "rad/s")


def hz(value) -> Speed:
    """A spin speed in Hz, revolutions per second (1 Hz = 2 pi rad/s).

    As for :func:`rpm`: an analysis on a model with scales makes it dimensionless,
    Omega = 2 pi f tau (theory: docs/theory/scaling.md, Eq. (1.1)).

    Parameters
    ----------
    value : float or array_like of float
        The rotation rate(s) in revolutions per second; finite.

    Returns
    -------
    Speed
        ``value`` with the unit ``"Hz"``.

    Raises
    ------
    UsageError
        ``value`` is not a finite number or array of numbers.

    See Also
    --------
    rpm, rad_per_s : the other units.

    Examples
    --------
    >>> import ritzedu as rz
    >>> f"{rz.hz(80).rad_per_s:.3f}"
    '502.655'
    """
    return Speed(value, "Hz")


def to_rad_per_s(value: float, unit: str) -> float:
    """``value`` in ``unit`` (rad/s, rpm or Hz) as rad/s.

    Parameters
    ----------
    value : float or ndarray
        The speed in ``unit``; any real value.
    unit : str
        ``"rad/s"``, ``"rpm"`` or ``"Hz"`` (case does not matter).

    Returns
    -------
    float or ndarray
        The speed in rad/s (1 rpm = 2 pi / 60 rad/s, 1 Hz = 2 pi rad/s).

    Raises
    ------
    ritzedu.errors.UsageError
        For a unit other than the three accepted ones, or a value that is not a finite number
        (or array of them).

    See Also
    --------
    resolve : speeds in units made dimensionless against a rotor's time scale.

    Examples
    --------
    >>> from ritzedu.units import to_rad_per_s
    >>> f"{to_rad_per_s(60, 'rpm'):.4f}"
    '6.2832'
    """
    return Speed(value, unit).rad_per_s


def parse(text: str, field: str = "speed"):
    """One speed written as text: a float (no unit: dimensionless) or a :class:`Speed`.

    ``"4775rpm"``, ``"4775 rpm"``, ``"500rad/s"``, ``"80Hz"``, ``"4.0"``. A malformed text or
    an unknown unit raises :class:`~ritzedu.errors.AnalysisError` naming ``field`` and listing
    the accepted units.

    Parameters
    ----------
    text : str
        A number, optionally followed by a unit (rad/s, rpm or Hz, any case, space allowed).
    field : str, optional
        The argument's name, for the message of a malformed text.

    Returns
    -------
    float or Speed
        The number (dimensionless) when no unit is written, else a :class:`Speed` in that unit.

    Raises
    ------
    ritzedu.errors.AnalysisError
        When ``text`` is not a finite number with an optional accepted unit.

    See Also
    --------
    resolve : the same, made dimensionless against a rotor's scales.

    Examples
    --------
    >>> from ritzedu.units import parse
    >>> parse("4775 rpm"), parse("4.0")
    (ritzedu.units.Speed(4775.0, 'rpm'), 4.0)
    """
    match = _NUMBER.fullmatch(text) if isinstance(text, str) else None
    if match is None:
        raise AnalysisError(f"{field} = {text!r}: expected a number, dimensionless, or a number with a unit "
                         f"({_ACCEPTED}), e.g. 4.0, 500rad/s, 4775rpm or 80Hz")
    number, unit = match.groups()
    value = float(number)
    if not math.isfinite(value):
        raise AnalysisError(f"{field} = {text!r}: must be a finite number")
    if not unit:
        return value
    if unit.lower() not in _CANONICAL:
        raise AnalysisError(f"{field} = {text!r}: unknown unit {unit!r}; accepted units: {_ACCEPTED} "
                         "(or none: dimensionless)")
    return Speed(value, unit)


def parse_range(text: str, field: str = "speeds"):
    """``"START:STOP[:COUNT]"`` with units: (start, stop, count-text or None), START and STOP
    floats or :class:`Speed` (a unit written on one of them applies to both)."""
    parts = text.split(":")
    if len(parts) not in (2, 3):
        raise AnalysisError(f"{field} = {text!r}: expected START:STOP:COUNT (or START:STOP), the speeds "
                         f"dimensionless or with a unit ({_ACCEPTED}), e.g. 0:50:101 or 0:1500rad/s:100")
    try:
        start, stop = parse(parts[0], f"{field} START"), parse(parts[1], f"{field} STOP")
    except AnalysisError as exc:
        raise AnalysisError(f"{exc}; {field} is START:STOP:COUNT (or START:STOP), e.g. 0:50:101 or "
                            "0:1500rad/s:100") from None
    if isinstance(start, Speed) != isinstance(stop, Speed):  # written once: applies to both
        unit = (start if isinstance(start, Speed) else stop).unit
        start, stop = (s if isinstance(s, Speed) else Speed(s, unit) for s in (start, stop))
    return start, stop, (parts[2] if len(parts) == 3 else None)


def has_unit(value) -> bool:
    """True when ``value`` (a Speed, a string, a tuple or list of them) carries a unit.

    Parameters
    ----------
    value : object
        A :class:`Speed`, a string, a tuple or list of them (and numbers), or anything else.

    Returns
    -------
    bool
        True when a unit is written on it or on one of its items; False for numbers and other objects.

    Examples
    --------
    >>> from ritzedu.units import has_unit, rpm
    >>> has_unit("80Hz"), has_unit((0.0, rpm(100))), has_unit(4.0), has_unit("1e3")
    (True, True, False, False)
    """
    if isinstance(value, Speed):
        return True
    if isinstance(value, str):
        return bool(re.search(r"[a-zA-Z/]", value.replace("e", "").replace("E", "")))
    if isinstance(value, (tuple, list)):
        return any(isinstance(v, (Speed, str)) and has_unit(v) for v in value)
    return False


def _tau(scales, field, value, model_name):
    if scales is None or getattr(scales, "tau", None) is None:
        name = f"model {model_name!r}" if model_name else "the model"
        raise UsageError(f"{field} = {_show(value)}: a speed in units needs the rotor's time scale tau, but {name} "
                         "has no [scales] (it is not an SI model); give the speed dimensionless (Omega = omega tau), "
                         "or load an SI model (units = \"SI\") or one with a [scales] table")
    return scales.tau


def resolve(value, scales, field: str = "speed", model_name: str | None = None):
    """``value`` with every speed in units made dimensionless against ``scales`` (a
    :class:`ritzedu.model.Scales`, or None for a model without them).

    A :class:`Speed` becomes a float (or array); a string becomes a float (one speed) or a
    dimensionless ``"START:STOP[:COUNT]"`` string (a range); a tuple or list stays a tuple or
    list, its speeds made floats. Values without units are returned as they are (the analyses check them as before).

    Parameters
    ----------
    value : Speed, str, float, tuple or list
        The speed argument as the user gave it (a speed, a ``"START:STOP[:COUNT]"`` range, a
        sequence of speeds), with or without units.
    scales : ritzedu.model.Scales or None
        The rotor's scales; their ``tau`` (s) converts a speed in units, Omega = omega tau.
    field : str, optional
        The argument's name, for messages.
    model_name : str or None, optional
        The model's name, for the message when a unit meets a model without scales.

    Returns
    -------
    object
        ``value`` with its speeds dimensionless (floats, arrays, a dimensionless range string, or a
        tuple or list of the same type); a value without units unchanged.

    Raises
    ------
    ritzedu.errors.UsageError
        A speed in units on a model whose scales have no ``tau``.
    ritzedu.errors.AnalysisError
        A malformed speed or range string, or an unknown unit.

    See Also
    --------
    parse, has_unit

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> from ritzedu.units import resolve
    >>> scales = SimpleNamespace(tau=0.01)
    >>> resolve("0:100rad/s:5", scales), resolve(2.0, None)
    ('0.0:1.0:5', 2.0)
    """
    if isinstance(value, Speed):
        return value.dimensionless(_tau(scales, field, value, model_name))
    if isinstance(value, str):
        if ":" in value:
            start, stop, count = parse_range(value, field)
            if not isinstance(start, Speed):
                return value
            tau = _tau(scales, field, value, model_name)
            ends = f"{start.dimensionless(tau)!r}:{stop.dimensionless(tau)!r}"
            return ends if count is None else f"{ends}:{count}"
        speed = parse(value, field)
        return speed if isinstance(speed, float) else speed.dimensionless(_tau(scales, field, value, model_name))
    if isinstance(value, (tuple, list)) and has_unit(value):
        return type(value)(resolve(v, scales, f"{field}[{i}]", model_name) if isinstance(v, (Speed, str)) else v
                           for i, v in enumerate(value))
    return value


def _show(value):
    from ._validate import _show as show

    return show(str(value) if isinstance(value, Speed) else value)


def speed_fields(name: str, values, scales) -> dict:
    """``{name_rad_s, name_rpm}``: dimensionless speeds ``values`` (a number or an array) in rad/s
    and rpm, for a result's JSON rows; empty when the model has no scales."""
    if scales is None:
        return {}
    return {f"{name}_rad_s": scales.rad_per_s(values), f"{name}_rpm": scales.rpm(values)}


def frequency_fields(name: str, values, scales) -> dict:
    """``{name_rad_s, name_hz}``: dimensionless whirl frequencies ``values`` in rad/s and Hz
    (omega / tau and omega / (2 pi tau)); empty when the model has no scales."""
    if scales is None:
        return {}
    return {f"{name}_rad_s": scales.rad_per_s(values), f"{name}_hz": scales.hz(values)}


# -- numbers in messages: in the units the model was written in ------------------------------------------
def si_scales(rotor):
    """The rotor's :class:`~ritzedu.model.Scales` when they convert forces as well as speeds (length and
    flexural rigidity known: a model given in SI), else None. Messages about such a rotor speak SI;
    about any other, the dimensionless quantities its model file wrote.

    Parameters
    ----------
    rotor : ritzedu.Rotor
        Any rotor (an object without ``scales`` counts as one without them).

    Returns
    -------
    ritzedu.model.Scales or None
        The rotor's scales when their ``length`` and ``flexural_rigidity`` are known, else None.
    """
    scales = getattr(rotor, "scales", None)
    if scales is None or scales.length is None or scales.flexural_rigidity is None:
        return None
    return scales


def stiffness_text(k: float, rotor) -> str:
    """A bearing stiffness ``k`` (dimensionless, k L^3/EI) as the model's user wrote it: N/m for an SI
    model (:func:`si_scales`), else the dimensionless number.

    Parameters
    ----------
    k : float
        The stiffness, dimensionless (k L^3 / (E I)).
    rotor : ritzedu.Rotor
        The rotor it belongs to; its scales (:func:`si_scales`) decide the unit.

    Returns
    -------
    str
        ``"1.23e+06 N/m"`` for an SI model, else the dimensionless number (3 significant digits).

    See Also
    --------
    damping_text, speed_text
    """
    s = si_scales(rotor)
    return f"{k:.3g}" if s is None else f"{k * s.flexural_rigidity / s.length ** 3:.3g} N/m"


def damping_text(c: float, rotor) -> str:
    """A bearing damping ``c`` (dimensionless, c L^3/(tau EI)) as written: N s/m for an SI model.

    Parameters
    ----------
    c : float
        The damping, dimensionless (c L^3 / (tau E I)).
    rotor : ritzedu.Rotor
        The rotor it belongs to; its scales (:func:`si_scales`) decide the unit.

    Returns
    -------
    str
        The damping in N s/m for an SI model, else the dimensionless number (3 significant digits).

    See Also
    --------
    stiffness_text, speed_text
    """
    s = si_scales(rotor)
    return f"{c:.3g}" if s is None else f"{c * s.tau * s.flexural_rigidity / s.length ** 3:.3g} N s/m"


def speed_text(speed: float, rotor) -> str:
    """A spin speed (dimensionless, Omega tau) as written: rad/s for an SI model, else the number.

    Parameters
    ----------
    speed : float
        The spin speed, dimensionless (Omega = omega tau).
    rotor : ritzedu.Rotor
        The rotor it belongs to; its scales (:func:`si_scales`) decide the unit.

    Returns
    -------
    str
        The speed in rad/s (4 significant digits) for an SI model, else the dimensionless number.

    See Also
    --------
    stiffness_text, damping_text
    """
    s = si_scales(rotor)
    return f"{float(speed):g}" if s is None else f"{float(speed) / s.tau:.4g} rad/s"
