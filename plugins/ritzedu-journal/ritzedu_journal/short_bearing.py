"""The short plain journal bearing (Ocvirk's short-bearing solution), as plain functions.

Theory
------
A journal of diameter D = 2R turns at Omega in a bearing of length L_b and radial
clearance c, carrying a static load W through an oil film of viscosity mu. When
L_b/D is small (below about 0.5) the circumferential pressure flow can be
neglected in Reynolds' equation (Ocvirk 1952); with the negative pressures set
to zero (the pi film, half-Sommerfeld condition) the film force balances W at an
eccentricity ratio eps = e/c given by the modified Sommerfeld (Ocvirk) number

    S_s = mu Omega D L_b^3 / (8 W c^2)
        = (1 - eps^2)^2 / (pi eps sqrt(16 eps^2 / pi^2 + 1 - eps^2)),

and the journal centre lies at the attitude angle psi = atan(pi sqrt(1 - eps^2) / (4 eps))
from the load line, rotated in the sense of spin.

Linearised about that position, the film force on the journal is
-K dx - C dx_t with (Friswell et al., *Dynamics of Rotating Machines*, 2010,
Sec. 5.5; Childs, *Turbomachinery Rotordynamics*, 1993, Ch. 3)

    K = (W / c) A(eps),   C = (W / (c Omega)) B(eps).

Here A and B are written in the *load frame*: u along the static load on the
journal, v = u turned by +90 degrees in the sense of spin. With
h0 = 1 / (pi^2 (1 - eps^2) + 16 eps^2)^(3/2) and s = sqrt(1 - eps^2):

    A_uu = 4 h0 [pi^2 (1 + 2 eps^2) + 32 eps^2 (1 + eps^2) / (1 - eps^2)]
    A_uv = h0 pi [pi^2 (1 - eps^2)(1 + 2 eps^2) + 32 eps^2 (1 + eps^2)] / (eps s)
    A_vu = -h0 pi [pi^2 (1 - eps^2)^2 - 16 eps^4] / (eps s)
    A_vv = 4 h0 [pi^2 (2 - eps^2) + 16 eps^2]
    B_uu = 2 pi h0 [pi^2 (1 - eps^2)^2 + 48 eps^2] / (eps s)
    B_uv = B_vu = 8 h0 [pi^2 (1 + 2 eps^2) - 16 eps^2]
    B_vv = 2 pi h0 s [pi^2 (1 + 2 eps^2) - 16 eps^2] / eps

(the textbook's frame has its first axis along our v and its second against the
load; the entries are the same up to that relabelling). A is not symmetric:
A_uv - A_vu > 0 is the cross-coupling that drives forward whirl (oil whirl).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["sommerfeld_number", "eccentricity_ratio", "attitude_angle", "load_frame_coefficients"]


def sommerfeld_number(eps: float) -> float:
    """Modified Sommerfeld number S_s = mu Omega D L_b^3/(8 W c^2) at eccentricity ratio ``eps``."""
    eps = float(eps)
    if not 0.0 < eps < 1.0:
        raise ValueError(f"eccentricity ratio {eps!r}: must lie in (0, 1)")
    return (1.0 - eps**2) ** 2 / (math.pi * eps * math.sqrt(16.0 * eps**2 / math.pi**2 + 1.0 - eps**2))


def eccentricity_ratio(sommerfeld: float) -> float:
    """The eccentricity ratio eps in (0, 1) at which the film carries the load, from S_s > 0.

    S_s(eps) falls monotonically from infinity (eps -> 0) to 0 (eps -> 1), so the
    root is bracketed and found by Brent's method.
    """
    from scipy.optimize import brentq

    s = float(sommerfeld)
    if not (s > 0.0 and math.isfinite(s)):
        raise ValueError(f"Sommerfeld number {sommerfeld!r}: must be positive and finite")
    return brentq(lambda e: math.log(sommerfeld_number(e)) - math.log(s), 1e-12, 1.0 - 1e-12, xtol=1e-15)


def attitude_angle(eps: float) -> float:
    """Angle (radians) from the load line to the journal centre, in the sense of spin."""
    return math.atan2(math.pi * math.sqrt(1.0 - eps**2), 4.0 * eps)


def load_frame_coefficients(eps: float):
    """Dimensionless ``(A, B)``, each (2, 2), in the load frame (u along the load, v ahead).

    The bearing's stiffness is (W/c) A and its damping (W/(c Omega)) B.
    """
    eps = float(eps)
    if not 0.0 < eps < 1.0:
        raise ValueError(f"eccentricity ratio {eps!r}: must lie in (0, 1)")
    pi2, e2 = math.pi**2, eps**2
    s = math.sqrt(1.0 - e2)
    h0 = 1.0 / (pi2 * (1.0 - e2) + 16.0 * e2) ** 1.5
    A = np.array([
        [4.0 * h0 * (pi2 * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2) / (1.0 - e2)),
         h0 * math.pi * (pi2 * (1.0 - e2) * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2)) / (eps * s)],
        [-h0 * math.pi * (pi2 * (1.0 - e2) ** 2 - 16.0 * e2**2) / (eps * s),
         4.0 * h0 * (pi2 * (2.0 - e2) + 16.0 * e2)],
    ])
    b_cross = 8.0 * h0 * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2)
    B = np.array([
        [2.0 * math.pi * h0 * (pi2 * (1.0 - e2) ** 2 + 48.0 * e2) / (eps * s), b_cross],
        [b_cross, 2.0 * math.pi * h0 * s * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2) / eps],
    ])
    return A, B
