"""Bearing models: plugins of the entry-point group ``ritzedu.bearings``."""

from .._files import read_model_file
from .base import BearingModel, Parameter

__all__ = ["BearingModel", "Parameter", "get_model", "available", "resolve", "read_model_file"]


def get_model(name: str):
    """The registered :class:`BearingModel` subclass called ``name`` (``NAME`` or ``DISTRIBUTION:NAME``).

    Parameters
    ----------
    name : str
        A registered name, ``NAME`` or ``DISTRIBUTION:NAME`` (``ritzedu bearings`` lists them).

    Returns
    -------
    type
        The :class:`BearingModel` subclass (not an instance).

    Raises
    ------
    ritzedu.errors.RegistryError
        For a name no model is registered under (the message lists those that are).

    See Also
    --------
    available, resolve

    Examples
    --------
    >>> from ritzedu.bearings import get_model
    >>> get_model("linear").name
    'linear'
    """
    from ..registry import bearings

    return bearings.get(name)


def available():
    """Registered bearing-model names, sorted (``DISTRIBUTION:NAME`` where a name is registered twice).

    Returns
    -------
    list of str
        The names :func:`get_model` accepts.

    See Also
    --------
    get_model

    Examples
    --------
    >>> from ritzedu.bearings import available
    >>> "linear" in available()
    True
    """
    from ..registry import bearings

    return bearings.names()


def resolve(where: str, model):
    """The model class a bearing's ``model`` names, or a :class:`~ritzedu.errors.ModelError`
    naming the bearing (``where``, e.g. ``"bearings[2]"``) and the choices.

    ``model`` is required: a bearing never silently becomes ``linear``.

    Parameters
    ----------
    where : str
        The bearing, for the message (``"bearings[2]"``).
    model : str or None
        The model name the bearing gives (``NAME`` or ``DISTRIBUTION:NAME``); None or blank is refused.

    Returns
    -------
    type
        The :class:`BearingModel` subclass.

    Raises
    ------
    ritzedu.errors.ModelError
        When ``model`` is missing, not a string, or names no registered model; the message names
        ``where`` and lists the usable models.

    See Also
    --------
    get_model
    """
    from ..errors import ModelError, RegistryError
    from ..registry import bearings

    if model is None or (isinstance(model, str) and not model.strip()):
        raise ModelError(f"{where}: missing required key 'model', the bearing model (one of "
                         f"{', '.join(bearings.usable())}; e.g. model = \"linear\")")
    if not isinstance(model, str):
        raise ModelError(f"{where}.model = {model!r}: expected the name of a bearing model (one of "
                         f"{', '.join(bearings.usable())})")
    try:
        return bearings.get(model)
    except RegistryError as exc:
        raise ModelError(f"{where}.model = {model!r}: {exc}") from None
