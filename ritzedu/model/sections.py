"""A shaft made of sections: stepped, tapered, hollow and layered (theory: docs/theory/sections.md).

Dimensionless throughout (theory: docs/theory/scaling.md). A :class:`Section` covers a length
``length`` (a fraction of L) of the shaft and is made of one or more concentric :class:`Layer` s
(annuli): ``layers[0]`` is the base annulus, further layers are sleeves whose stiffness and inertia
add to it (ROSS writes them as several elements on one node). Each layer has its outer and inner
diameter at the section's left and right end (scaled by L; a linear taper between them) and its
material as ratios to the *reference material*: ``youngs`` = E/E_ref, ``density`` = rho/rho_ref and
``shear`` = kappa G / E_ref (kappa: the layer's shear coefficient).

The scales are those of the *reference section* (``Shaft.reference``, default 0): its base layer at
the section's left end has area A_ref and second moment I_ref and is made of the reference
material, so tau = sqrt(rho_ref A_ref L^4 / (E_ref I_ref)) as for a uniform shaft. Along the
shaft (theory: docs/theory/sections.md, Eqs. (5.1)-(5.4)):

    mass(x)    = sum_k density_k A_k(x) / A_ref                (rho A / (rho A)_ref)
    rotary(x)  = sum_k density_k I_k(x) / A_ref                (rho I / ((rho A)_ref L^2))
    bending(x) = sum_k youngs_k I_k(x) / I_ref                 (E I / (E I)_ref)
    shear(x)   = sum_k shear_k A_k(x) / I_ref                  (kappa G A L^2 / (E I)_ref)

with A_k, I_k of layer k in units of L^2 and L^4. The polar inertia per length is 2 rotary(x).
For a uniform shaft these are (1, r^2/4, 1, kappa'), the paper's Eqs. 9-13. In a tapered section
A is quadratic and I quartic in x; the assembly integrates them exactly (Gauss rules per section).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.polynomial import polynomial as P

from .. import limits
from .._validate import _show, nonnegative, positive
from .._validate import name as _name
from ..errors import ModelError

__all__ = ["Layer", "Section", "ShaftProperties", "section_polynomials", "annulus"]


class ShaftProperties(NamedTuple):
    """Dimensionless cross-section properties along the shaft (module docstring): each a float
    (uniform shaft) or an array shaped like the points asked for."""

    mass: object
    rotary: object
    bending: object
    shear: object


def annulus(outer, inner):
    """Area pi (D^2 - d^2)/4 and second moment pi (D^4 - d^4)/64 of an annulus (any units)."""
    return math.pi * (outer**2 - inner**2) / 4.0, math.pi * (outer**4 - inner**4) / 64.0


def _pair(where, value):
    """``value`` as a ``(left, right)`` pair of floats (a number means no taper)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value), float(value)
    if isinstance(value, (str, bytes, Mapping)) or not hasattr(value, "__iter__"):
        raise ModelError(f"{where} = {_show(value)}: expected a diameter or a [left, right] pair")
    value = tuple(value)
    if len(value) != 2:
        raise ModelError(f"{where} = {_show(value)}: expected a diameter or a [left, right] pair "
                         f"(2 values, got {len(value)})")
    return value


@dataclass(frozen=True)
class Layer:
    """One concentric annulus of a :class:`Section` (dimensionless; module docstring).

    Parameters
    ----------
    outer : tuple of float
        (left, right) outer diameters scaled by L, > 0 (different: a taper).
    inner : tuple of float, default (0, 0)
        (left, right) inner diameters scaled by L, 0 <= inner < outer (0: solid).
    youngs, density : float, default 1
        E/E_ref and rho/rho_ref, >= 0 (a sleeve that adds mass but no stiffness has
        youngs = shear = 0).
    shear : float, default 0
        kappa G / E_ref of the layer, >= 0.

    Raises
    ------
    ModelError
        A diameter <= 0, inner >= outer, or a negative modulus ratio; the message names
        the field (``layer.outer``).

    See Also
    --------
    Section : a length of shaft made of layers.

    Examples
    --------
    >>> import ritzedu as rz
    >>> rz.Layer(outer=(0.06, 0.04)).tapered
    True
    """

    outer: tuple
    inner: tuple = (0.0, 0.0)
    youngs: float = 1.0
    density: float = 1.0
    shear: float = 0.0

    def __post_init__(self):
        self._check("layer")

    def _check(self, where):
        outer = _pair(f"{where}.outer", self.outer)
        inner = _pair(f"{where}.inner", self.inner)
        outer = tuple(positive(f"{where}.outer[{i}]", v, maximum=2.0 * limits.MAX_RADIUS) for i, v in
                      enumerate(outer))
        inner = tuple(nonnegative(f"{where}.inner[{i}]", v) for i, v in enumerate(inner))
        for i, side in enumerate(("left", "right")):
            if inner[i] >= outer[i]:
                raise ModelError(f"{where}.inner[{i}] = {inner[i]!r}: the inner diameter at the {side} end must "
                                 f"be smaller than the outer diameter {outer[i]!r}")
        object.__setattr__(self, "outer", outer)
        object.__setattr__(self, "inner", inner)
        for key in ("youngs", "density", "shear"):
            object.__setattr__(self, key, nonnegative(f"{where}.{key}", getattr(self, key),
                                                      maximum=limits.MAX_MASS_RATIO))

    @property
    def tapered(self) -> bool:
        """True when a diameter differs between the layer's two ends."""
        return self.outer[0] != self.outer[1] or self.inner[0] != self.inner[1]


@dataclass(frozen=True)
class Section:
    """A length of shaft (a fraction of L, > 0) made of concentric :class:`Layer` s; ``layers[0]``
    is the base annulus, the others are sleeves over it (module docstring).

    Theory: docs/theory/sections.md, Eqs. (5.1)-(5.4).

    Parameters
    ----------
    length : float
        The section's length as a fraction of L, 0 < length <= 1; a shaft's sections add up to 1.
    layers : tuple of Layer
        The base annulus first, then any sleeves; at least one.
    name : str, default ""
        One line of printable text.

    Raises
    ------
    ModelError
        A length outside (0, 1] or no layers; the message names the field.

    See Also
    --------
    ritzedu.Shaft.stepped : a shaft from its sections.

    Examples
    --------
    >>> import ritzedu as rz
    >>> thick = rz.Section(0.5, (rz.Layer((0.06, 0.06), shear=0.35),))
    >>> thin = rz.Section(0.5, (rz.Layer((0.04, 0.04), shear=0.35),))
    >>> shaft = rz.Shaft.stepped([thick, thin])
    >>> shaft.breaks, thick.tapered, f"{shaft.radius:.3f}"
    ((0.5,), False, '0.030')
    """

    length: float
    layers: tuple = field(default=())
    name: str = ""

    def __post_init__(self):
        self._check("section")

    def _check(self, where):
        object.__setattr__(self, "length", positive(f"{where}.length", self.length, maximum=1.0 + 1e-9))
        layers = self.layers
        if isinstance(layers, Layer):
            layers = (layers,)
        if isinstance(layers, (str, bytes, Mapping)) or not hasattr(layers, "__iter__"):
            raise ModelError(f"{where}.layers = {_show(layers)}: expected a sequence of Layers")
        layers = tuple(layers)
        if not layers:
            raise ModelError(f"{where}.layers: empty; a section needs at least its base layer")
        for i, layer in enumerate(layers):
            if not isinstance(layer, Layer):
                raise ModelError(f"{where}.layers[{i}] = {_show(layer)}: expected a Layer")
        object.__setattr__(self, "layers", layers)
        _name(f"{where}.name", self.name)

    @property
    def tapered(self) -> bool:
        """True when any layer of the section is tapered."""
        return any(layer.tapered for layer in self.layers)


def _layer_polynomials(layer):
    """Coefficients in t = (x - x0)/length in [0, 1] of the layer's area and second moment (L^2, L^4)."""
    do = np.array([layer.outer[0], layer.outer[1] - layer.outer[0]])
    di = np.array([layer.inner[0], layer.inner[1] - layer.inner[0]])
    area = math.pi / 4.0 * P.polysub(P.polypow(do, 2), P.polypow(di, 2))
    inertia = math.pi / 64.0 * P.polysub(P.polypow(do, 4), P.polypow(di, 4))
    return np.pad(area, (0, 5 - area.size)), np.pad(inertia, (0, 5 - inertia.size))


def section_polynomials(sections, reference):
    """Per section, the polynomial coefficients (lowest first, 5 each) of mass, rotary, bending and
    shear in the local coordinate t in [0, 1]: shape ``(n_sections, 4, 5)``; and (A_ref, I_ref)."""
    base = sections[reference].layers[0]
    a_ref, i_ref = (float(c[0]) for c in _layer_polynomials(base))
    out = np.zeros((len(sections), 4, 5))
    for s, section in enumerate(sections):
        for layer in section.layers:
            area, inertia = _layer_polynomials(layer)
            out[s, 0] += layer.density * area / a_ref
            out[s, 1] += layer.density * inertia / a_ref
            out[s, 2] += layer.youngs * inertia / i_ref
            out[s, 3] += layer.shear * area / i_ref
    return out, (a_ref, i_ref)
