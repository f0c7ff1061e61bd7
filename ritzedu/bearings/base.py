"""The bearing-model interface (SPEC sections 1 and 2, Eq. 6).

Conventions
-----------
A bearing at x_b exerts on the shaft the force (dimensionless, SPEC section 2)

  F_y = -(k_yy v + k_yz w + c_yy v_t + c_yz w_t),
  F_z = -(k_zy v + k_zz w + c_zy v_t + c_zz w_t),

with stiffness scaled by EI/L^3 and damping by tau EI/L^3. A model returns
``K = [[k_yy, k_yz], [k_zy, k_zz]]`` and ``C`` likewise (row = force direction,
column = motion direction) at a dimensionless spin speed Omega; none of the
cross terms is assumed symmetric and any coefficient may depend on Omega.

A model declares its :class:`Parameter` s (name, meaning, kind, default, range)
so that the TOML loader, the CLI and the widgets can list and validate them,
and so that SI values convert by kind (:meth:`BearingModel.from_si`).
"""

from __future__ import annotations

import difflib
from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from .._validate import finite
from ..errors import ModelError

__all__ = ["Parameter", "BearingModel", "SI_UNITS", "TYPES", "si_factors"]

#: SI unit of each parameter kind, for listings and the SI model files
SI_UNITS = {"stiffness": "N/m", "damping": "N s/m", "dimensionless": "-", "speed": "rad/s",
            "length": "m", "force": "N", "viscosity": "Pa s", "angle": "deg"}

#: value types a parameter may take: a number, a sequence of numbers (stored as a
#: tuple of floats), a text (optionally one of ``choices``) or a file path
TYPES = ("number", "array", "text", "path")


def si_factors(scales) -> dict:
    """Multiplier taking an SI value of each kind to its dimensionless value (SPEC section 1).

    stiffness L^3/EI, damping L^3/(tau EI), speed tau, length 1/L, force L^2/EI,
    viscosity L^4/(tau EI) (so that mu Omega R L_b^3/(c^2 W) keeps its value).
    """
    L, EI, tau = scales.length, scales.flexural_rigidity, scales.tau
    factors = {"speed": tau, "dimensionless": 1.0, "angle": 1.0}
    if L is not None and EI is not None:
        factors.update({"stiffness": L**3 / EI, "damping": L**3 / (tau * EI), "length": 1.0 / L,
                        "force": L**2 / EI, "viscosity": L**4 / (tau * EI)})
    return factors


@dataclass(frozen=True)
class Parameter:
    """A declared bearing parameter.

    ``kind`` is one of ``"stiffness"`` (dimensionless k L^3/EI; SI N/m),
    ``"damping"`` (c L^3/(tau EI); SI N s/m), ``"speed"`` (Omega tau; SI rad/s),
    ``"length"`` (scaled by L; SI m), ``"force"`` (scaled by EI/L^2; SI N),
    ``"viscosity"`` (scaled by tau EI/L^4; SI Pa s), ``"angle"`` (degrees) or
    ``"dimensionless"``. ``default`` None means required. ``minimum`` and
    ``maximum`` are inclusive bounds (None: unbounded), applied to every entry of
    an array. ``type`` is one of :data:`TYPES` (default ``"number"``); a
    ``"text"`` parameter may list its allowed ``choices``; a ``"path"`` given in a
    model file is read relative to that file's folder.
    """

    name: str
    meaning: str
    kind: str = "dimensionless"
    default: float | tuple | str | None = None
    minimum: float | None = None
    maximum: float | None = None
    type: str = "number"
    choices: tuple = ()

    def __post_init__(self):
        if self.type not in TYPES:
            raise TypeError(f"Parameter {self.name!r}: type = {self.type!r}, expected one of {', '.join(TYPES)}")

    @property
    def si_unit(self) -> str:
        return SI_UNITS.get(self.kind, "-")


class BearingModel(ABC):
    """A linear bearing: 2x2 stiffness and damping at a spin speed.

    Subclasses set :attr:`name`, :attr:`description`, :attr:`parameters` and
    :attr:`speed_dependent`, and implement :meth:`coefficients`. Construct with
    keyword parameters; they are checked against the declarations (unknown names,
    missing required ones, non-finite or out-of-range values raise
    :class:`~ritzedu.errors.ModelError` naming the bearing and the field).
    """

    name: str = ""
    description: str = ""
    parameters: tuple[Parameter, ...] = ()
    #: True when any coefficient depends on the spin speed
    speed_dependent: bool = False

    def __init__(self, label: str | None = None, **params):
        self.label = label or f"bearing {self.name!r}"
        self.params = self.validate(params, self.label)

    # -- declared parameters ------------------------------------------------------
    @classmethod
    def parameter_names(cls) -> list[str]:
        return [p.name for p in cls.parameters]

    @classmethod
    def validate(cls, params: dict, label: str | None = None) -> dict:
        """Checked, complete parameters (defaults filled in); raises :class:`ModelError`."""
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
            if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__iter__"):
                raise ModelError(f"{field} = {value!r}: expected a list of numbers ({p.meaning})")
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
        value = finite(field, value)
        if p.minimum is not None and value < p.minimum:
            raise ModelError(f"{field} = {value!r}: must be >= {p.minimum} ({p.meaning})")
        if p.maximum is not None and value > p.maximum:
            raise ModelError(f"{field} = {value!r}: must be <= {p.maximum} ({p.meaning})")
        return value

    @classmethod
    def from_si(cls, params: dict, scales) -> dict:
        """Convert SI parameters to dimensionless ones by their declared kind.

        ``scales`` is a :class:`~ritzedu.model.Scales` with ``length``, ``tau`` and
        ``flexural_rigidity`` set (see :func:`si_factors`). Numbers and lists of
        numbers are converted; text, and names the model does not declare, are
        passed through, to be reported by :meth:`validate`.
        """
        kinds = {p.name: p.kind for p in cls.parameters}
        factors = si_factors(scales)

        def number(v):
            return isinstance(v, (int, float)) and not isinstance(v, bool)

        out = {}
        for key, value in params.items():
            kind = kinds.get(key, "dimensionless")
            if kind not in factors and (number(value) or isinstance(value, (list, tuple))):
                raise ModelError(f"bearing model {cls.name!r}: parameter {key!r} of kind {kind!r} "
                                 "needs the length and flexural rigidity scales")
            if number(value):
                out[key] = value * factors[kind]
            elif isinstance(value, (list, tuple)) and all(number(v) for v in value):
                out[key] = [v * factors[kind] for v in value]
            else:
                out[key] = value
        return out

    # -- what the assembler calls -------------------------------------------------
    @abstractmethod
    def coefficients(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """Dimensionless ``(K, C)`` at spin speed ``speed``, each a (2, 2) float array.

        ``K[0, 1]`` is k_yz: the y-force per unit w displacement (SPEC section 2).
        """

    @classmethod
    def example_parameters(cls) -> dict:
        """Parameters for a smoke test: defaults, and 1 (or the minimum) for required numbers.

        Models with required non-numeric parameters (a table, a file) override this.
        """
        return {p.name: (p.default if p.default is not None else max(1.0, p.minimum or 1.0))
                for p in cls.parameters}

    @classmethod
    def check_contract(cls) -> None:
        """Smoke test run when the plugin is loaded: two finite (2, 2) arrays at speeds 0.5 and 1."""
        model = cls(**cls.example_parameters())
        for speed in (0.5, 1.0):
            K, C = model.coefficients(speed)
            if np.shape(K) != (2, 2) or np.shape(C) != (2, 2):
                raise TypeError(f"bearing model {cls.__name__}.coefficients must return two (2, 2) arrays")
            if not (np.all(np.isfinite(K)) and np.all(np.isfinite(C))):
                raise TypeError(f"bearing model {cls.__name__}.coefficients returned non-finite values "
                                f"at speed {speed}")

    def __repr__(self):
        def show(v):
            if isinstance(v, float):
                return f"{v:g}"
            if isinstance(v, tuple):
                return "[" + ", ".join(f"{x:g}" for x in v[:4]) + (", ...]" if len(v) > 4 else "]")
            return repr(v)

        args = ", ".join(f"{k}={show(v)}" for k, v in self.params.items())
        return f"{type(self).__name__}({args})"
