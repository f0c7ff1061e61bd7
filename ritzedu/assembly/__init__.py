"""Assembly of the Ritz matrices (theory: docs/theory/matrices.md)."""

from .assemble import assemble
from .system import FIELDS, RitzSystem

__all__ = ["FIELDS", "RitzSystem", "assemble"]
