"""Basis families: Ritz functions for displacement and rotation (theory: docs/theory/ritz_series.md).

Families are plugins of the entry-point group ``ritzedu.bases``; look one up
with :func:`get_family` and list them with :func:`available`.
"""

from .base import END_CONDITIONS, FIELDS, Basis, BasisFamily, holds_displacement, holds_rotation

__all__ = [
    "END_CONDITIONS",
    "FIELDS",
    "Basis",
    "BasisFamily",
    "holds_displacement",
    "holds_rotation",
    "get_family",
    "available",
]


def get_family(name_or_family):
    """A :class:`BasisFamily` instance from a registered name, a class or an instance.

    Parameters
    ----------
    name_or_family : str, BasisFamily subclass or BasisFamily
        A registered name (``ritzedu bases`` lists them), a family class (instantiated without
        arguments) or an instance (returned as it is).

    Returns
    -------
    BasisFamily
        The family instance.

    Raises
    ------
    ritzedu.errors.RegistryError
        For a name no family is registered under (the message lists those that are), or an
        argument of another type.

    See Also
    --------
    available

    Examples
    --------
    >>> from ritzedu.bases import get_family
    >>> get_family("legendre").name
    'legendre'
    """
    from ..errors import RegistryError
    from ..registry import bases

    if isinstance(name_or_family, BasisFamily):
        return name_or_family
    if isinstance(name_or_family, type) and issubclass(name_or_family, BasisFamily):
        return name_or_family()
    if not isinstance(name_or_family, str):
        raise RegistryError(f"basis = {name_or_family!r}: expected a registered name or a BasisFamily")
    return bases.get(name_or_family)()


def available():
    """Registered basis-family names, sorted.

    Returns
    -------
    list of str
        The names ``get_family`` accepts.

    See Also
    --------
    get_family

    Examples
    --------
    >>> from ritzedu.bases import available
    >>> "legendre" in available()
    True
    """
    from ..registry import bases

    return bases.names()
