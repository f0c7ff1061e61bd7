"""The physics of docs/theory/matrices.md as small named integrands (Eqs. 9-15, 19).

Each function returns an ``(n_i, n_j)`` block. Arguments are the basis values
(``f``, ``g``) or slopes (``df``, ``dg``) at the quadrature nodes, shape
``(m, n)``, and the weights ``w``, shape ``(m,)``; point terms take values at
a station, shape ``(n,)``. ``gram(a, b, w) = Int_0^1 a_i b_j dx``.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "gram",
    "point",
    "translational_inertia",
    "rotary_inertia",
    "polar_inertia",
    "bending",
    "shear_displacement",
    "shear_coupling",
    "shear_rotation",
]


def gram(a, b, w):
    """Int_0^1 a_i(x) b_j(x) dx by the rule (x, w): ``a.T @ diag(w) @ b``."""
    return a.T @ (w[:, None] * b)


def point(a, b, weight=1.0):
    """A point term ``weight * a b^T`` (disk or bearing at one station)."""
    return weight * np.outer(a, b)


def translational_inertia(f, w):
    """Shaft part of M_v = M_w (Eq. 9): Int psi_j psi_n dx."""
    return gram(f, f, w)


def rotary_inertia(f, w, r):
    """Shaft part of M_alpha = M_beta (Eq. 10): (r^2/4) Int phi_j phi_n dx."""
    return 0.25 * r * r * gram(f, f, w)


def polar_inertia(fa, fb, w, r):
    """Shaft part of Bbar (Eq. 11, theory: docs/theory/matrices.md): (r^2/2) Int phi_j^(alpha) phi_n^(beta) dx."""
    return 0.5 * r * r * gram(fa, fb, w)


def bending(df, w):
    """Bending part of K_alpha_alpha (Eq. 13): Int phi_j' phi_n' dx."""
    return gram(df, df, w)


def shear_displacement(df, w, kappa):
    """K_vv = K_ww (Eq. 13): kappa' Int psi_j' psi_n' dx."""
    return kappa * gram(df, df, w)


def shear_rotation(f, w, kappa):
    """Shear part of K_alpha_alpha (Eq. 13): kappa' Int phi_j phi_n dx."""
    return kappa * gram(f, f, w)


def shear_coupling(dpsi, phi, w, kappa):
    """K_v_alpha = -K_w_beta (Eq. 13) up to sign: kappa' Int psi_j' phi_n dx.

    From the shear strains (v' - alpha) and (w' + beta) of Eq. 4: the v-alpha
    block is ``-shear_coupling`` and the w-beta block ``+shear_coupling``.
    """
    return kappa * gram(dpsi, phi, w)
