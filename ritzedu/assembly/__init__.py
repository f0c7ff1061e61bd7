"""Assembly of the Ritz matrices (SPEC section 4)."""

from .assemble import assemble
from .system import FIELDS, RitzSystem

__all__ = ["FIELDS", "RitzSystem", "assemble"]
