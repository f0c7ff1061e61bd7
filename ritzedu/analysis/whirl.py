"""Forward and backward whirl from a mode's orbits along the shaft (theory: docs/theory/whirl.md).

At each x the complex amplitudes V, W (v = Re(V e^{i w t}), w = Re(W e^{i w t}),
w > 0) split into a forward circle r_f = (V + i W)/2 turning from +Y to +Z
with the spin, and a backward circle r_b = (conj V + i conj W)/2. A mode's
*whirl ratio* is the mass-weighted balance

    rho = (E_f - E_b) / (E_f + E_b),  E = Int |r|^2 dx + sum_d mu_d |r(x_d)|^2,

in [-1, 1]: +1 is a pure forward circular whirl, -1 pure backward. The mode is
called forward when rho >= threshold, backward when rho <= -threshold and
mixed otherwise (default threshold 0.1, i.e. one sense carries at least 55 % of
the translational kinetic energy). A sign change of b near a node, where the
orbit is small, barely moves rho, so it does not make a mode mixed.
"""

from __future__ import annotations

import numpy as np

__all__ = ["WHIRL_THRESHOLD", "circular_components", "whirl_ratio", "classify"]

WHIRL_THRESHOLD = 0.1


def circular_components(V, W):
    """Forward and backward circle amplitudes ``(r_f, r_b)`` of complex amplitudes V, W."""
    V = np.asarray(V)
    W = np.asarray(W)
    return 0.5 * (V + 1j * W), 0.5 * (np.conj(V) + 1j * np.conj(W))


def whirl_ratio(V, W, weights):
    """Mass-weighted whirl ratio of orbits at stations with ``weights`` (axis 0).

    ``V`` and ``W`` have shape ``(m,)`` or ``(m, k)`` (k modes); ``weights`` shape ``(m,)``.
    Returns shape ``()`` or ``(k,)``.
    """
    rf, rb = circular_components(V, W)
    w = np.asarray(weights).reshape((-1,) + (1,) * (np.ndim(V) - 1))
    ef = np.sum(w * np.abs(rf) ** 2, axis=0)
    eb = np.sum(w * np.abs(rb) ** 2, axis=0)
    total = ef + eb
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(total > 0, (ef - eb) / np.where(total > 0, total, 1.0), 0.0)


def classify(ratio, threshold: float = WHIRL_THRESHOLD):
    """``"forward"``, ``"backward"`` or ``"mixed"`` for whirl ratio(s); same shape as input."""
    ratio = np.asarray(ratio, dtype=float)
    out = np.where(ratio >= threshold, "forward", np.where(ratio <= -threshold, "backward", "mixed"))
    return out.astype(object) if out.ndim else str(out)
