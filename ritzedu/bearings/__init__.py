"""Bearing models: plugins of the entry-point group ``ritzedu.bearings``."""

from .base import BearingModel, Parameter

__all__ = ["BearingModel", "Parameter", "get_model", "available"]


def get_model(name: str):
    """The registered :class:`BearingModel` subclass called ``name``."""
    from ..registry import bearings

    return bearings.get(name)


def available():
    """Registered bearing-model names, sorted."""
    from ..registry import bearings

    return bearings.names()
