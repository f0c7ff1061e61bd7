"""What a station's position enters a Ritz model by: the basis values there and the slopes a move sees.

Used by the derivatives with respect to a station's x (:mod:`ritzedu.studies.derivatives`), which
hold the basis fixed. Conventions: x dimensionless in [0, 1]; vectors are full length (n,) over
q = [q_v; q_alpha; q_w; q_beta] (Eq. 17), so that f(x_s) = values[f] @ q.
"""

from __future__ import annotations

import numpy as np

from .system import FIELDS

__all__ = ["station_vectors", "shared_station", "embed"]


def embed(system, field, vec):
    """``vec`` (the field's (n_f,) coefficients) as a full-length (n,) vector over q."""
    out = np.zeros(system.n)
    out[system.slices[field]] = vec
    return out


#: the slope of each field in the shaft between a station just moved off an end and that end, where
#: no load acts: no shear force (v' = alpha, w' = -beta, Eq. 4) and no bending moment (alpha' = beta' = 0)
_GAP = {"v": ("alpha", 1.0), "w": ("beta", -1.0), "alpha": (None, 0.0), "beta": (None, 0.0)}


def station_vectors(system, part, index, x):
    """``(values, slopes)``: per field, full-length (n,) vectors with f(x_s) = values[f] @ q and the slope
    that a change of the station's x sees, slopes[f] @ q (NaN where that is not defined).

    The slope of the true mode jumps at a station, by the station's own load (and by any other
    load at the same x); the derivative of the eigenvalues sees the mean of the slopes on its two
    sides. Inside the shaft that is the mean of the functions' two sides
    (:meth:`~ritzedu.bases.base.Basis.station_slopes`: a smooth series approaches the same mean).
    At an end, the station can only move inwards, and the side beyond it is then the unloaded
    shaft between it and the end (:data:`_GAP`), not the side the functions have there: the mean
    of the inner slope and that one. When another station shares the end, the shaft between
    them carries that station's load and the slope there is not known from the functions: NaN.
    """
    from ..bases.base import AT_BREAKPOINT

    values = {f: embed(system, f, system.bases[f].values(np.array([x]))[0]) for f in FIELDS}
    inner = {f: embed(system, f, system.bases[f].station_slopes(np.array([x]))[0]) for f in FIELDS}
    if min(x, 1.0 - x) > AT_BREAKPOINT:
        return values, inner
    if shared_station(system.rotor, part, index, x, ends=True):
        return values, {f: np.full(system.n, np.nan) for f in FIELDS}
    gap = {f: (sign * values[other] if other else np.zeros(system.n)) for f, (other, sign) in _GAP.items()}
    return values, {f: 0.5 * (inner[f] + gap[f]) for f in FIELDS}


def shared_station(rotor, part, index, x, ends=False):
    """What else sits at ``x`` (another disk or bearing, a step of the shaft), in words, or None;
    at an end (0 or 1) only when ``ends``."""
    from ..bases.base import AT_BREAKPOINT

    if min(x, 1.0 - x) <= AT_BREAKPOINT and not ends:
        return None
    others = [f"{kind}[{i}]" for kind in ("disks", "bearings") for i, item in enumerate(getattr(rotor, kind))
              if (kind, i) != (part, index) and abs(item.x - x) <= AT_BREAKPOINT]
    others += [f"a step of the shaft at {b:g}" for b in rotor.shaft.breaks if abs(b - x) <= AT_BREAKPOINT]
    return ", ".join(others) or None
