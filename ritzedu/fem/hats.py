"""Piecewise-linear (hat-function) interpolation of nodal values, as a :class:`~ritzedu.bases.Basis`.

The finite-element fields are cubic (v, w) and quadratic (alpha, beta) inside an
element, and each depends on the displacement *and* rotation dofs of its nodes
(:mod:`ritzedu.fem.element`). The analyses of ritzedu evaluate one field from
its own block of q only (mode functions, whirl classification, response at a
station), so the FE system offers, per field, the hat functions of its nodes:
exact at the nodes (every disk and bearing is a node), linear in between. They
are for plots and the whirl weighting, not for the matrices.
"""

from __future__ import annotations

import numpy as np

from ..bases.base import Basis

__all__ = ["hat_values", "hat_basis"]


def hat_values(x, nodes):
    """Hat functions of ``nodes`` (shape ``(k,)``, increasing) at ``x`` (shape ``(m,)``).

    Returns ``(values, slopes)``, each ``(m, k)``; the slope at a node is that of
    the element to its right (the last element's at x = 1). Zero outside [nodes[0], nodes[-1]].
    """
    x = np.asarray(x, dtype=float)
    e = np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, nodes.size - 2)
    h = nodes[e + 1] - nodes[e]
    t = (x - nodes[e]) / h
    inside = (x >= nodes[0]) & (x <= nodes[-1])
    rows = np.arange(x.size)
    values = np.zeros((x.size, nodes.size))
    slopes = np.zeros((x.size, nodes.size))
    values[rows, e] = np.where(inside, 1.0 - t, 0.0)
    values[rows, e + 1] = np.where(inside, t, 0.0)
    slopes[rows, e] = np.where(inside, -1.0 / h, 0.0)
    slopes[rows, e + 1] = np.where(inside, 1.0 / h, 0.0)
    return values, slopes


def hat_basis(nodes, kept, label: str) -> Basis:
    """The hat functions of the nodes with indices ``kept`` (the unconstrained dofs of one field)."""
    nodes = np.asarray(nodes, dtype=float)
    kept = np.asarray(kept, dtype=int)

    def evaluate(x):
        values, slopes = hat_values(x, nodes)
        return values[:, kept], slopes[:, kept]

    # products of two linear pieces are quadratic: 2 Gauss points per element
    return Basis(kept.size, evaluate, 2, tuple(float(v) for v in nodes[1:-1]), label,
                 {"nodes": nodes, "kept": kept})
