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
    "BudgetError",
    "UsageError",
    "OutputError",
    "RitzeduWarning",
]


class RitzeduError(Exception):
    """Base class of every ritzedu exception."""


class ModelError(RitzeduError, ValueError):
    """A rotor description is invalid (a value out of range, a missing field)."""


class ModelFileError(ModelError):
    """A model file cannot be read (bad TOML, unknown or misspelt keys, wrong types) or written."""


class BasisError(RitzeduError, ValueError):
    """A basis family cannot serve the request (end conditions, number of terms)."""


class RegistryError(RitzeduError, LookupError, ValueError):
    """An unknown or broken plugin name was asked for."""


class AnalysisError(RitzeduError, ValueError):
    """An analysis cannot be carried out on this model (e.g. rigid-body freedom)."""


class BudgetError(AnalysisError):
    """A request would take more memory or work than the stated budget (the message names the
    limit and how to raise it, see ``ritzedu.analysis.budget``)."""


class UsageError(RitzeduError, TypeError, ValueError):
    """A public function was called wrongly: an unknown or irrelevant keyword, an argument of the
    wrong type or shape, or an attempt to change an immutable model. Both a ``TypeError`` and a
    ``ValueError``, so callers catching either built-in keep working."""


class OutputError(RitzeduError, OSError):
    """A result file (a CSV, a figure, a model file) cannot be written; the previous file, if any,
    is left as it was (ritzedu writes every file atomically)."""


class RitzeduWarning(UserWarning):
    """A warning from ritzedu (the command line shows it as one ``ritzedu: warning: ...`` line)."""
