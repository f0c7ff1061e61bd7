"""Small validators shared by the model, the bearings and the CLI."""

import math
from numbers import Real

from .errors import ModelError

__all__ = ["finite", "positive", "nonnegative", "unit_interval"]


def finite(field, value, error=ModelError):
    """Return ``value`` as a float, or raise ``error`` naming ``field``."""
    if isinstance(value, bool) or not isinstance(value, Real):
        raise error(f"{field} = {value!r}: expected a real number")
    value = float(value)
    if not math.isfinite(value):
        raise error(f"{field} = {value!r}: must be a finite number")
    return value


def positive(field, value, error=ModelError):
    value = finite(field, value, error)
    if value <= 0.0:
        raise error(f"{field} = {value!r}: must be positive")
    return value


def nonnegative(field, value, error=ModelError):
    value = finite(field, value, error)
    if value < 0.0:
        raise error(f"{field} = {value!r}: must be zero or positive")
    return value


def unit_interval(field, value, error=ModelError):
    value = finite(field, value, error)
    if not 0.0 <= value <= 1.0:
        raise error(f"{field} = {value!r}: must lie in [0, 1] (dimensionless position x/L)")
    return value
