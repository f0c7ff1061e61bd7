"""Gauss-Legendre rules: they live in :mod:`ritzedu.quadrature` (bases, assembly and FE share them)."""

from ..quadrature import composite_rule, gauss_legendre

__all__ = ["gauss_legendre", "composite_rule"]
