"""The bearing-model interface (theory: docs/theory/scaling.md, docs/theory/energies.md, Eq. 6).

Conventions
-----------
A bearing at x_b exerts on the shaft the force (dimensionless, theory: docs/theory/energies.md)

  F_y = -(k_yy v + k_yz w + c_yy v_t + c_yz w_t),
  F_z = -(k_zy v + k_zz w + c_zy v_t + c_zz w_t),

with stiffness scaled by EI/L^3 and damping by tau EI/L^3. A model returns
``K = [[k_yy, k_yz], [k_zy, k_zz]]`` and ``C`` likewise (row = force direction,
column = motion direction) at a dimensionless spin speed Omega; none of the
cross terms is assumed symmetric and any coefficient may depend on Omega. A model
may also have an added mass (seals): ``mass(speed)`` gives
``[[m_yy, m_yz], [m_zy, m_zz]]`` scaled by rho A L, the force -m (v_tt, w_tt);
ritzedu adds a constant one to M (a symmetric one: see docs/theory/matrices.md).

A model declares its :class:`Parameter` s (name, meaning, kind, default, range)
so that the TOML loader, the CLI and the widgets can list and validate them,
and so that SI values convert by kind (:meth:`BearingModel.from_si`). A kind of
the plugin's own (say a stiffness per speed squared) declares its scale as
exponents of the built-in kinds' scales, ``si_scale={"stiffness": 1, "speed": -2}``,
or as a function of the :class:`~ritzedu.model.Scales`, with its ``unit``.
"""

from __future__ import annotations

import difflib
import inspect
import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Callable, Mapping

import numpy as np

from .._validate import _show, finite
from ..errors import ModelError

__all__ = ["Parameter", "BearingModel", "SI_UNITS", "TYPES", "si_factors"]

#: SI unit of each parameter kind, for listings and the SI model files
SI_UNITS = {"stiffness": "N/m", "damping": "N s/m", "mass": "kg", "dimensionless": "-", "speed": "rad/s",
            "length": "m", "force": "N", "viscosity": "Pa s", "angle": "deg"}

#: value types a parameter may take: a number, a sequence of numbers (stored as a
#: tuple of floats), a text (optionally one of ``choices``) or a file path
TYPES = ("number", "array", "text", "path")


def si_factors(scales) -> dict:
    """Multiplier taking an SI value of each kind to its dimensionless value (theory: docs/theory/scaling.md).

    stiffness L^3/EI, damping L^3/(tau EI), mass L^3/(tau^2 EI) = 1/(rho A L) (the rotor's
    mass scale, as for a disk's mass ratio), speed tau, length 1/L, force L^2/EI,
    viscosity L^4/(tau EI) (so that mu Omega R L_b^3/(c^2 W) keeps its value).
    """
    L, EI, tau = scales.length, scales.flexural_rigidity, scales.tau
    factors = {"speed": tau, "dimensionless": 1.0, "angle": 1.0}
    if L is not None and EI is not None:
        factors.update({"stiffness": L**3 / EI, "damping": L**3 / (tau * EI), "mass": L**3 / (tau**2 * EI),
                        "length": 1.0 / L,
                        "force": L**2 / EI, "viscosity": L**4 / (tau * EI)})
    return factors


def _one_dimensional(field, value, p):
    """``value`` as a sequence of entries for an ``"array"`` parameter: a list, tuple or 1-d numeric
    array; anything else (a string, a mapping, a set, a single number, a 0-d or n-d array, a
    complex or non-numeric array) is refused with a message naming the field."""
    what = f"expected a list of numbers, one per entry ({p.meaning})"
    if hasattr(value, "__array__") and not isinstance(value, np.ndarray):  # a pandas Series, an xarray
        value = np.asarray(value)
    if isinstance(value, np.ndarray):
        if value.ndim != 1:
            shape = "a 0-d array (a single number)" if value.ndim == 0 else f"an array of shape {value.shape}"
            raise ModelError(f"{field}: {what}, got {shape}; give a one-dimensional list, e.g. [1.0, 2.0]")
        if value.dtype.kind not in "biuf":
            raise ModelError(f"{field}: {what}, got an array of dtype {value.dtype} (real numbers only)")
        return value.tolist()
    if not isinstance(value, (list, tuple, range)):
        raise ModelError(f"{field} = {_show(value)}: {what}")
    return value


@dataclass(frozen=True)
class Parameter:
    """A declared bearing parameter.

    ``kind`` is one of ``"stiffness"`` (dimensionless k L^3/EI; SI N/m),
    ``"damping"`` (c L^3/(tau EI); SI N s/m), ``"mass"`` (an added mass m / (rho A L),
    the rotor's mass scale; SI kg), ``"speed"`` (Omega tau; SI rad/s),
    ``"length"`` (scaled by L; SI m), ``"force"`` (scaled by EI/L^2; SI N),
    ``"viscosity"`` (scaled by tau EI/L^4; SI Pa s), ``"angle"`` (degrees) or
    ``"dimensionless"`` -- or a kind of the plugin's own, which then declares

    * ``si_scale``: the multiplier taking its SI value to the dimensionless one,
      either as exponents of the built-in kinds' multipliers (a stiffness per speed
      squared, k = k2 Omega^2: ``{"stiffness": 1, "speed": -2}``, i.e.
      L^3/(EI tau^2)) or as a function ``si_scale(scales) -> float`` of the
      :class:`~ritzedu.model.Scales`;
    * ``unit``: its SI unit for listings (``"N s^2/m"``); with exponents it
      defaults to the product of the built-in units.

    ``default`` None means required. ``minimum`` and ``maximum`` are inclusive
    bounds on the dimensionless value (None: unbounded), applied to every entry of
    an array. ``type`` is one of ``TYPES`` (default ``"number"``); a
    ``"text"`` parameter may list its allowed ``choices``; a ``"path"`` given in a
    model file is read relative to that file's folder.

    Parameters
    ----------
    name : str
        The parameter's name in a model file.
    meaning : str
        What it is, in a few words (listings, errors).
    kind : str, default "dimensionless"
        Its physical kind (above): how it is scaled and its SI unit.
    default : float, tuple, str or None, default None
        Its default value (None: required).
    minimum, maximum : float or None, default None
        Inclusive bounds on the dimensionless value (None: unbounded).
    type : str, default "number"
        One of ``TYPES``.
    choices : tuple of str, default ()
        Allowed values of a ``"text"`` parameter.
    si_scale : mapping or callable, optional
        For a kind of the plugin's own: exponents of the built-in multipliers, or
        ``si_scale(scales) -> float``.
    unit : str, optional
        The SI unit shown in listings.

    Raises
    ------
    TypeError
        An unknown ``type`` or ``kind``, or an ``si_scale`` of the wrong form (a plugin's
        programming error, raised when the plugin's class is defined).

    See Also
    --------
    BearingModel : declares its parameters as a tuple of these.

    Examples
    --------
    >>> import ritzedu as rz
    >>> k = rz.Parameter("k", "direct stiffness", kind="stiffness", minimum=0.0)
    >>> k.si_unit, k.default is None
    ('N/m', True)
    """

    name: str
    meaning: str
    kind: str = "dimensionless"
    default: float | tuple | str | None = None
    minimum: float | None = None
    maximum: float | None = None
    type: str = "number"
    choices: tuple = ()
    si_scale: Mapping | Callable | None = None
    unit: str | None = None

    def __post_init__(self):
        where = f"Parameter {self.name!r}"
        if self.type not in TYPES:
            raise TypeError(f"{where}: type = {self.type!r}, expected one of {', '.join(TYPES)}")
        if not isinstance(self.kind, str) or not self.kind:
            raise TypeError(f"{where}: kind = {self.kind!r}, expected a name")
        scale = self.si_scale
        if isinstance(scale, tuple):  # the stored form, ((kind, exponent), ...)
            try:
                scale = dict(scale)
            except (TypeError, ValueError):
                raise TypeError(f"{where}: si_scale = {scale!r}: expected a mapping of exponents") from None
        if isinstance(scale, Mapping):
            for kind, power in scale.items():
                if kind not in SI_UNITS or isinstance(power, bool) or not isinstance(power, (int, float)):
                    raise TypeError(f"{where}: si_scale = {dict(scale)!r}: expected exponents (numbers) of "
                                    f"the built-in kinds {', '.join(SI_UNITS)}")
            object.__setattr__(self, "si_scale", tuple(scale.items()))  # hashable, in the order declared
        elif scale is not None and not callable(scale):
            raise TypeError(f"{where}: si_scale = {scale!r}: expected a mapping of exponents or a function "
                            "of the scales")
        if self.kind not in SI_UNITS and self.si_scale is None:
            raise TypeError(f"{where}: kind {self.kind!r} is none of {', '.join(SI_UNITS)}; a kind of your own "
                            "needs si_scale (e.g. {'stiffness': 1, 'speed': -2}) and unit")
        if callable(self.si_scale) and self.unit is None and self.kind not in SI_UNITS:
            raise TypeError(f"{where}: a kind of your own with an si_scale function needs its unit (e.g. unit='N s^2/m')")

    @property
    def si_unit(self) -> str:
        """The SI unit shown in listings and expected in SI model files."""
        if self.unit is not None:
            return self.unit
        if isinstance(self.si_scale, tuple):
            parts = [SI_UNITS[k] if p == 1 else f"({SI_UNITS[k]})^{p:g}" for k, p in self.si_scale
                     if SI_UNITS[k] != "-"]
            return " ".join(parts) or "-"
        return SI_UNITS.get(self.kind, "-")

    def si_factor(self, scales) -> float:
        """The multiplier taking this parameter's SI value to its dimensionless value.

        Parameters
        ----------
        scales : Scales
            The rotor's scales (:class:`~ritzedu.model.Scales`) with ``length``, ``tau`` and
            ``flexural_rigidity`` set, SI.

        Returns
        -------
        float
            SI value times this factor is the dimensionless value.

        Raises
        ------
        ModelError
            ``scales`` lacks a scale this parameter's kind needs.
        """
        factors = si_factors(scales)
        if callable(self.si_scale):
            return float(self.si_scale(scales))
        needed = [k for k, _ in self.si_scale] if isinstance(self.si_scale, tuple) else [self.kind]
        missing = [k for k in needed if k not in factors]
        if missing:
            raise ModelError(f"parameter {self.name!r} of kind {self.kind!r} needs the length and flexural "
                             "rigidity scales")
        if isinstance(self.si_scale, tuple):
            return math.prod(factors[k] ** p for k, p in self.si_scale)
        return factors[self.kind]


class BearingModel(ABC):
    """A linear bearing (or seal): 2x2 stiffness and damping at a spin speed, and an optional added mass.

    Subclasses set ``name``, ``description``, ``parameters`` and
    :attr:`speed_dependent`, and implement :meth:`coefficients`; a model with an added
    mass (seals, squeeze films) also sets :attr:`has_mass` (and
    :attr:`mass_speed_dependent`) and implements :meth:`mass`. Construct with
    keyword parameters; they are checked against the declarations (unknown names,
    missing required ones, non-finite or out-of-range values raise
    :class:`~ritzedu.errors.ModelError` naming the bearing and the field).

    Everything is dimensionless: stiffness scaled by EI/L^3, damping by tau EI/L^3, mass by
    rho A L (theory: docs/theory/scaling.md; the bearing's virtual work:
    docs/theory/energies.md). ``K[0, 1]`` is k_yz, the y-force per unit w displacement.

    Parameters
    ----------
    label : str, optional
        Names the bearing in error messages (default ``"bearing '<name>'"``).
    **params
        The model's declared parameters (``parameters``), dimensionless.

    Raises
    ------
    ModelError
        An unknown or missing parameter, or a value out of its declared range.

    See Also
    --------
    ritzedu.Bearing : a bearing of a rotor, by model name.
    ritzedu.testing.BearingModelContract : the contract tests a model must pass.

    Examples
    --------
    >>> import ritzedu as rz
    >>> isotropic = rz.registry.bearings.get("isotropic")
    >>> [p.name for p in isotropic.parameters], isotropic.speed_dependent
    (['k', 'c'], False)
    >>> stiffness, damping = isotropic(k=400.0, c=1.0).coefficients(0.0)
    >>> stiffness
    array([[400.,   0.],
           [  0., 400.]])
    """

    name: str = ""
    description: str = ""
    parameters: tuple[Parameter, ...] = ()
    #: True when any coefficient depends on the spin speed
    speed_dependent: bool = False
    #: True when the model may have an added mass (:meth:`mass` is not always zero)
    has_mass: bool = False
    #: True when the added mass may depend on the spin speed (ritzedu's assembly refuses
    #: a mass that does: M stays speed-independent, see :meth:`constant_mass`)
    mass_speed_dependent: bool = False

    def __init__(self, label: str | None = None, **params):
        self.label = label or f"bearing {self.name!r}"
        self.params = self.validate(params, self.label)

    # -- declared parameters ------------------------------------------------------
    @classmethod
    def parameter_names(cls) -> list[str]:
        """The declared parameters' names, in declaration order (list of str).

        Returns
        -------
        list of str
            The names of the class's ``parameters``.
        """
        return [p.name for p in cls.parameters]

    @classmethod
    def validate(cls, params: dict, label: str | None = None) -> dict:
        """Checked, complete parameters (defaults filled in); raises :class:`ModelError`.

        Parameters
        ----------
        params : dict
            Parameter name to value, dimensionless (numbers, lists of numbers or text, as
            each :class:`Parameter` declares).
        label : str, optional
            How messages name the bearing (default ``"bearing '<model name>'"``).

        Returns
        -------
        dict
            Every declared parameter, checked, with defaults filled in.

        Raises
        ------
        ModelError
            An unknown or missing parameter, or a value of the wrong type or outside its
            declared bounds; the message names the bearing and the parameter.

        See Also
        --------
        validate_si : the same checks on SI values.
        """
        label = label or f"bearing {cls.name!r}"
        known = {p.name: p for p in cls.parameters}
        for key in params:
            if key not in known:
                close = difflib.get_close_matches(str(key), known, n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                raise ModelError(
                    f"{label}: unknown parameter {key!r}{hint}; model {cls.name!r} takes "
                    f"{', '.join(known) or 'no parameters'}"
                )
        out = {}
        for p in cls.parameters:
            if p.name not in params:
                if p.default is None:
                    raise ModelError(f"{label}: missing required parameter {p.name!r} ({p.meaning})")
                out[p.name] = float(p.default) if p.type == "number" else p.default
                continue
            value = cls._check_value(f"{label}: {p.name}", params[p.name], p)
            out[p.name] = value
        return out

    @classmethod
    def _check_value(cls, field, value, p: Parameter):
        if p.type == "array":
            value = _one_dimensional(field, value, p)
            return tuple(cls._check_number(f"{field}[{i}]", v, p) for i, v in enumerate(value))
        if p.type in ("text", "path"):
            if not isinstance(value, str):
                raise ModelError(f"{field} = {value!r}: expected a string ({p.meaning})")
            if p.choices and value not in p.choices:
                raise ModelError(f"{field} = {value!r}: expected one of {', '.join(map(repr, p.choices))}")
            return value
        return cls._check_number(field, value, p)

    @staticmethod
    def _check_number(field, value, p: Parameter):
        if isinstance(value, np.ndarray):
            if value.ndim:
                raise ModelError(f"{field}: expected one number ({p.meaning}), got an array of shape {value.shape}")
            value = value.item()  # a 0-d array is one number
        value = finite(field, value)
        if p.minimum is not None and value < p.minimum:
            raise ModelError(f"{field} = {value!r}: must be >= {p.minimum} ({p.meaning})")
        if p.maximum is not None and value > p.maximum:
            raise ModelError(f"{field} = {value!r}: must be <= {p.maximum} ({p.meaning})")
        return value

    @classmethod
    def from_si(cls, params: dict, scales, label: str | None = None) -> dict:
        """Convert SI parameters to dimensionless ones by their declared kind (or ``si_scale``).

        ``scales`` is a :class:`~ritzedu.model.Scales` with ``length``, ``tau`` and
        ``flexural_rigidity`` set (see ``si_factors``). Numbers and lists of
        numbers are converted; text, and names the model does not declare, are
        passed through. The result is validated here, so that a rejected value is
        reported as the user wrote it (in SI units, see :meth:`validate_si`).

        Parameters
        ----------
        params : dict
            Parameter name to value in SI units (N/m, N s/m, ...).
        scales : Scales
            The rotor's scales (:class:`~ritzedu.model.Scales`) with ``length``, ``tau`` and
            ``flexural_rigidity`` set, SI.
        label : str, optional
            How messages name the bearing (default ``"bearing '<model name>'"``).

        Returns
        -------
        dict
            The parameters, dimensionless (not yet completed with defaults).

        Raises
        ------
        ModelError
            A value is not finite, a needed scale is missing, or the converted parameters
            fail :meth:`validate` (reported with the SI values).
        """
        label = label or f"bearing {cls.name!r}"
        out = {}
        for key, value in params.items():
            factor = cls._si_factor(key, value, scales, label)
            # finite(): an integer beyond the float range (``k = 1`` and 400 zeros) is named, not an OverflowError
            if _number(value):
                out[key] = finite(f"{label}: {key}", value) * factor
            elif isinstance(value, (list, tuple)) and value and all(_number(v) for v in value):
                out[key] = [finite(f"{label}: {key}[{i}]", v) * factor for i, v in enumerate(value)]
            else:
                out[key] = value
        try:
            cls.validate(dict(out), label)
        except ModelError as exc:
            try:
                cls.validate_si(params, scales, label)
            except ModelError as si_exc:  # the same failure, told with the values the user wrote
                raise si_exc from None
            raise exc from None
        return out

    @classmethod
    def _si_factor(cls, key, value, scales, label):
        declared = {p.name: p for p in cls.parameters}
        if key not in declared or not (_number(value) or isinstance(value, (list, tuple))):
            return 1.0
        try:
            return declared[key].si_factor(scales)
        except ModelError as exc:
            raise ModelError(f"{label}: {exc}") from None

    @classmethod
    def validate_si(cls, params: dict, scales, label: str | None = None) -> dict:
        """:meth:`validate` applied to SI values, with the declared bounds scaled to SI.

        The checks are the model's own (its :meth:`validate`), so a message shows
        the value the user wrote: ``k = -1000000.0: must be >= 0.0``, not its
        dimensionless image. Checks that compare parameters of one kind give the
        same verdict in either unit system; :meth:`from_si` calls this only after
        the dimensionless validation has failed, and that failure stands.

        Parameters
        ----------
        params : dict
            Parameter name to value in SI units.
        scales : Scales
            The rotor's scales (:class:`~ritzedu.model.Scales`) with ``length``, ``tau`` and
            ``flexural_rigidity`` set, SI.
        label : str, optional
            How messages name the bearing (default ``"bearing '<model name>'"``).

        Returns
        -------
        dict
            The parameters as :meth:`validate` returns them (still SI).

        Raises
        ------
        ModelError
            As :meth:`validate`, with the bounds in SI.
        """
        scaled = []
        for p in cls.parameters:
            if p.type in ("number", "array") and (p.minimum is not None or p.maximum is not None):
                f = p.si_factor(scales)
                lo, hi = (None if b is None else b / f for b in (p.minimum, p.maximum))
                p = replace_bounds(p, *((lo, hi) if f > 0 else (hi, lo)))
            scaled.append(p)
        si_cls = type(cls.__name__, (cls,), {"parameters": tuple(scaled), "__module__": cls.__module__})
        return si_cls.validate(dict(params), label)

    # -- what the assembler calls -------------------------------------------------
    @abstractmethod
    def coefficients(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """Dimensionless ``(K, C)`` at spin speed ``speed``, each a (2, 2) float array.

        ``K[0, 1]`` is k_yz: the y-force per unit w displacement (theory: docs/theory/energies.md).

        Parameters
        ----------
        speed : float
            Spin speed Omega (dimensionless), >= 0.

        Returns
        -------
        tuple of ndarray
            ``(K, C)``, dimensionless stiffness and damping, each (2, 2); rows are the
            force directions (y, z), columns the motions (v, w).
        """

    def mass(self, speed: float) -> np.ndarray:
        """Dimensionless added mass ``[[m_yy, m_yz], [m_zy, m_zz]]`` at ``speed``, a (2, 2) array.

        Scaled by rho A L (the rotor's mass scale; SI kg). The bearing then also exerts
        F_y = -(m_yy v_tt + m_yz w_tt), F_z = -(m_zy v_tt + m_zz w_tt) (theory:
        docs/theory/energies.md). Default: zero (set :attr:`has_mass` when overriding).

        Parameters
        ----------
        speed : float
            Spin speed Omega (dimensionless), >= 0.

        Returns
        -------
        ndarray
            The (2, 2) added mass, dimensionless.
        """
        return np.zeros((2, 2))

    def constant_mass(self) -> np.ndarray | None:
        """The added mass when it is the same at every speed (zeros without mass), else None.

        The assembly adds it to M; None (a mass that varies with speed) is refused there.
        A model whose mass may vary (:attr:`mass_speed_dependent`) but is constant for the
        parameters given (a table whose mass columns repeat) overrides this.

        Returns
        -------
        ndarray or None
            The (2, 2) dimensionless added mass, or None when it varies with speed.
        """
        if not self.has_mass:
            return np.zeros((2, 2))
        if self.mass_speed_dependent:
            return None
        return np.array(self.mass(0.0), dtype=float)

    @classmethod
    def example_parameters(cls) -> dict:
        """Parameters for a smoke test: defaults, and 1 (or the minimum) for required numbers.

        Models with required non-numeric parameters (a table, a file) override this.

        Returns
        -------
        dict
            Parameter name to value, dimensionless, accepted by :meth:`validate`.
        """
        return {p.name: (p.default if p.default is not None else max(1.0, p.minimum or 1.0))
                for p in cls.parameters}

    @classmethod
    def check_contract(cls) -> None:
        """Smoke test run when the plugin is loaded: two finite (2, 2) arrays at speeds 0.5 and 1.

        Raises
        ------
        TypeError
            ``coefficients`` or ``mass`` return arrays of the wrong shape or non-finite values.

        See Also
        --------
        ritzedu.testing : the fuller contract tests a plugin runs.
        """
        model = cls(**cls.example_parameters())
        for speed in (0.5, 1.0):
            K, C = model.coefficients(speed)
            if np.shape(K) != (2, 2) or np.shape(C) != (2, 2):
                raise TypeError(f"bearing model {cls.__name__}.coefficients must return two (2, 2) arrays")
            if not (np.all(np.isfinite(K)) and np.all(np.isfinite(C))):
                raise TypeError(f"bearing model {cls.__name__}.coefficients returned non-finite values "
                                f"at speed {speed}")
            m = np.asarray(model.mass(speed))
            if m.shape != (2, 2) or not np.all(np.isfinite(m)):
                raise TypeError(f"bearing model {cls.__name__}.mass must return a finite (2, 2) array "
                                f"(speed {speed}: {m.tolist()})")

    @classmethod
    def accepts_label(cls) -> bool:
        """Whether this model's :meth:`from_si` takes ``label`` (plugins written before it did not).

        Returns
        -------
        bool
            True when ``from_si`` has a ``label`` parameter (or takes ``**kwargs``).
        """
        sig = inspect.signature(cls.from_si).parameters
        return "label" in sig or any(p.kind is inspect.Parameter.VAR_KEYWORD for p in sig.values())

    def __repr__(self):
        def show(v):
            if isinstance(v, float):
                return f"{v:g}"
            if isinstance(v, tuple):
                return "[" + ", ".join(f"{x:g}" for x in v[:4]) + (", ...]" if len(v) > 4 else "]")
            return repr(v)

        args = ", ".join(f"{k}={show(v)}" for k, v in self.params.items())
        return f"{type(self).__name__}({args})"


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def replace_bounds(p: Parameter, minimum, maximum) -> Parameter:
    """``p`` with other bounds (a dataclass copy)."""
    from dataclasses import replace

    return replace(p, minimum=minimum, maximum=maximum)
