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
    """A :class:`BasisFamily` instance from a registered name, a class or an instance."""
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
    """Registered basis-family names, sorted."""
    from ..registry import bases

    return bases.names()
