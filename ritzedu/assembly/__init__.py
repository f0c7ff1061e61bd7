"""Assembly of the Ritz matrices (SPEC section 4)."""

from .system import FIELDS, RitzSystem, assemble

__all__ = ["FIELDS", "RitzSystem", "assemble"]
