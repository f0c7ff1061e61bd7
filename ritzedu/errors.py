"""Exceptions raised by ritzedu.

Every error subclasses a built-in (python-control style), so callers can catch
either the ritzedu class or the built-in one. Messages name the offending field
and say what would be right.
"""

__all__ = [
    "RitzeduError",
    "ModelError",
    "ModelFileError",
    "BasisError",
    "RegistryError",
    "AnalysisError",
]


class RitzeduError(Exception):
    """Base class of every ritzedu exception."""


class ModelError(RitzeduError, ValueError):
    """A rotor description is invalid (a value out of range, a missing field)."""


class ModelFileError(ModelError):
    """A model file cannot be read: bad TOML, unknown or misspelt keys, wrong types."""


class BasisError(RitzeduError, ValueError):
    """A basis family cannot serve the request (end conditions, number of terms)."""


class RegistryError(RitzeduError, LookupError, ValueError):
    """An unknown or broken plugin name was asked for."""


class AnalysisError(RitzeduError, ValueError):
    """An analysis cannot be carried out on this model (e.g. rigid-body freedom)."""
