"""C0 piecewise Legendre polynomials (p-version), split at the rotor's bearings, disks and steps.

A point force (bearing, disk) makes the shear force of a Timoshenko shaft jump,
so v' = alpha + Q/kappa' has a kink there: a global smooth basis can only
approach it algebraically. This family puts element boundaries (breakpoints)
at the rotor's interior stations (``rotor.stations`` inside (0, 1)), so the
kink is represented exactly and convergence is again exponential. A step of a
shaft of sections (``rotor.shaft.breaks``) makes the slope of the rotation jump
(the bending moment is continuous, E I is not), and is an element boundary too.

Functions on elements e = [x_e, x_{e+1}], local t = 2 (x - x_e)/h_e - 1:

* one *hat* per vertex (linear on the two neighbouring elements, 1 at its
  vertex), leaving out the vertex at a held end (docs/theory/ritz_series.md: the field must
  vanish there, and only there);
* *bubbles* b_k = (P_k(t) - P_{k-2}(t)) / sqrt(2 (2k - 1)), k = 2, 3, ..., zero at
  both ends of their element, added degree by degree, element by element.

``n`` counts all functions of the series (hats first, then bubbles of degree
2 on every element, degree 3, ...), so smaller series are leading blocks of
larger ones (hierarchical). The assembler splits its quadrature at the
breakpoints; ``quadrature_points`` = highest degree + 1 integrates every
product exactly on each element.
"""

from __future__ import annotations

import numpy as np

from ..errors import BasisError
from .base import Basis, BasisFamily
from .legendre import held_ends, legendre_table

__all__ = ["element_vertices", "piecewise_layout", "piecewise_values", "PiecewiseLegendre"]


#: shortest element: closer stations are merged into one vertex
MIN_ELEMENT = 1e-6


def element_vertices(rotor=None, breakpoints=()) -> np.ndarray:
    """Sorted element vertices, 0 and 1 included, from the rotor's stations, its shaft's section
    boundaries and extra breakpoints."""
    cuts = list(breakpoints)
    if rotor is not None:
        cuts += list(rotor.stations) + list(rotor.shaft.breaks)
    # stations closer than MIN_ELEMENT to a vertex already placed (or to an end) share it: an
    # element of length 1e-10 would make K hopelessly ill-conditioned (~kappa'/h^2)
    vertices = [0.0]
    for c in sorted({float(c) for c in cuts}):
        if c - vertices[-1] >= MIN_ELEMENT and 1.0 - c >= MIN_ELEMENT:
            vertices.append(c)
    return np.array(vertices + [1.0])


def piecewise_layout(n: int, elements: int, left_held: bool, right_held: bool):
    """Which functions make a size-``n`` series: ``(hat vertices, [(element, degree), ...])``."""
    hats = list(range(elements + 1))
    if left_held:
        hats.remove(0)
    if right_held:
        hats.remove(elements)
    if n < len(hats):
        raise BasisError(
            f"piecewise-legendre: terms = {n} is fewer than the {len(hats)} vertex functions this rotor "
            f"needs ({elements} elements between its bearings and disks); ask for at least {len(hats)}")
    bubbles = []
    degree = 2
    while len(hats) + len(bubbles) < n:
        for e in range(elements):
            if len(hats) + len(bubbles) < n:
                bubbles.append((e, degree))
        degree += 1
    return hats, bubbles


def piecewise_values(x, vertices, hats, bubbles):
    """Values and slopes at ``x`` (shape ``(m,)``): two ``(m, len(hats) + len(bubbles))`` arrays."""
    x = np.asarray(x, dtype=float)
    ne = vertices.size - 1
    e = np.clip(np.searchsorted(vertices, x, side="right") - 1, 0, ne - 1)
    a, h = vertices[e], np.diff(vertices)[e]
    t = 2.0 * (x - a) / h - 1.0
    top = max([d for _, d in bubbles], default=1)
    p, _ = legendre_table(t, top + 1)
    n = len(hats) + len(bubbles)
    values = np.zeros((x.size, n))
    slopes = np.zeros((x.size, n))
    for j, v in enumerate(hats):
        # rising on element v - 1, falling on element v
        rise, fall = e == v - 1, e == v
        values[:, j] = np.where(rise, 0.5 * (1.0 + t), 0.0) + np.where(fall, 0.5 * (1.0 - t), 0.0)
        slopes[:, j] = np.where(rise, 1.0 / h, 0.0) - np.where(fall, 1.0 / h, 0.0)
    for j, (el, k) in enumerate(bubbles, start=len(hats)):
        on = e == el
        scale = 1.0 / np.sqrt(2.0 * (2 * k - 1))
        values[:, j] = np.where(on, (p[:, k] - p[:, k - 2]) * scale, 0.0)
        # d/dx = (2/h) d/dt and d/dt (P_k - P_{k-2}) = (2k - 1) P_{k-1}
        slopes[:, j] = np.where(on, (2.0 / h) * (2 * k - 1) * p[:, k - 1] * scale, 0.0)
    return values, slopes


class PiecewiseLegendre(BasisFamily):
    """C0 p-version Legendre family with element boundaries at the rotor's stations."""

    name = "piecewise-legendre"
    description = "C0 piecewise Legendre (p-version), breakpoints at the rotor's bearings, disks and steps"
    # a real machine has tens of sections and stations (ROSS's compressor: 50 elements, so 51 vertex
    # functions before the first bubble), and the rotor-modes family's fine model needs ~10 degrees
    # on each of them: 1000 functions, within the memory budget that assemble checks first
    max_terms = 1000
    hierarchical = True
    convergence = "geometric"  # breakpoints at the stations: exponential in N
    any_end_conditions = True

    def functions(self, n, field, left, right, rotor=None):
        vertices = element_vertices(rotor)
        lh, rh = held_ends(field, left, right)
        hats, bubbles = piecewise_layout(n, vertices.size - 1, lh, rh)

        def evaluate(x):
            return piecewise_values(x, vertices, hats, bubbles)

        degree = max([d for _, d in bubbles], default=1)
        return Basis(n, evaluate, degree + 1, tuple(vertices[1:-1]),
                     f"{self.name} ({field}, {vertices.size - 1} elements, N={n})",
                     {"vertices": vertices, "hats": hats, "bubbles": bubbles,
                      # functions per round (one bubble per element and degree): the convergence
                      # estimate reads a piecewise series by rounds (ritzedu.convergence.tail)
                      "round": vertices.size - 1})
