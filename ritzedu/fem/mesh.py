"""The finite-element mesh of the shaft: nodes at both ends, every disk, every bearing and every
section boundary of a shaft of sections.

The stations 0, x_disks, x_bearings, the section boundaries and 1 cut [0, 1] into segments; the requested
number of elements is shared among them in proportion to their lengths (at
least one element per segment, largest remainders first, ties to the left), and
each segment is divided uniformly. Coordinates are dimensionless, x = X/L.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ModelError

__all__ = ["Mesh", "build_mesh", "MIN_ELEMENT"]


@dataclass(frozen=True, eq=False)
class Mesh:
    """Node positions ``x`` (shape ``(elements + 1,)``, increasing, x[0] = 0, x[-1] = 1)."""

    x: np.ndarray

    @property
    def elements(self) -> int:
        return self.x.size - 1

    @property
    def lengths(self) -> np.ndarray:
        """Element lengths h_e, shape ``(elements,)``."""
        return np.diff(self.x)

    def node_at(self, position: float) -> int:
        """Index of the node at ``position`` (a disk or bearing station)."""
        i = int(np.argmin(np.abs(self.x - position)))
        if abs(self.x[i] - position) > 1e-12:
            raise ModelError(f"x = {position!r}: no mesh node there (nodes are at the stations)")
        return i

    def __repr__(self):
        return f"<Mesh {self.elements} elements, h in [{self.lengths.min():.3g}, {self.lengths.max():.3g}]>"


def _share(lengths, total):
    """Whole numbers >= 1 summing to ``total``, proportional to ``lengths``."""
    ideal = total * lengths / lengths.sum()
    counts = np.maximum(1, np.floor(ideal).astype(int))
    while counts.sum() > total:  # the minimum of one per segment overshot: take from the finest
        counts[np.argmax(np.where(counts > 1, counts - ideal, -np.inf))] -= 1
    order = np.argsort(-(ideal - counts), kind="stable")
    for k in order[: total - counts.sum()]:
        counts[k] += 1
    return counts


#: shortest element (scaled by L): its bending stiffness grows as 1/h^3, so a shorter one (two
#: stations 1e-9 apart) makes the assembled matrices round-off (hundreds of spurious critical speeds)
MIN_ELEMENT = 1e-6


def build_mesh(rotor, elements: int) -> Mesh:
    """A mesh of about uniform element length with a node at every station of ``rotor`` and at every
    boundary between its shaft's sections."""
    cuts = np.unique(np.concatenate(([0.0, 1.0], np.asarray(rotor.stations, dtype=float),
                                     np.asarray(rotor.shaft.breaks, dtype=float))))
    segments = cuts.size - 1
    gaps = np.diff(cuts)
    if gaps.size and gaps.min() < MIN_ELEMENT:
        k = int(np.argmin(gaps))
        raise ModelError(f"stations x = {float(cuts[k])!r} and x = {float(cuts[k + 1])!r} are only {gaps[k]:.3g} apart (scaled by "
                         f"L): the finite element between them (shorter than {MIN_ELEMENT:g}) would be so stiff, "
                         "about 1/h^3, that round-off swamps the rest of the model; merge the two stations or "
                         f"move them at least {MIN_ELEMENT:g} apart")
    if isinstance(elements, bool) or not isinstance(elements, (int, np.integer)) or elements < segments:
        raise ModelError(
            f"elements = {elements!r}: expected a whole number >= {segments} (one element per segment "
            f"between the ends, disks, bearings and section boundaries of rotor {rotor.name!r})"
        )
    counts = _share(np.diff(cuts), int(elements))
    pieces = [np.linspace(a, b, k + 1)[:-1] for a, b, k in zip(cuts[:-1], cuts[1:], counts)]
    return Mesh(np.concatenate(pieces + [[1.0]]))
