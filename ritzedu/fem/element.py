"""The Timoshenko beam element with interdependent interpolation (Nelson & McVaugh 1976).

One element of dimensionless length h, local coordinate xi = s/h in [0, 1],
nodal degrees of freedom in the y plane ``(v_1, alpha_1, v_2, alpha_2)``.
Displacement and rotation are interpolated by the static solution of the
Timoshenko beam (Nelson & McVaugh, J. Eng. Ind. 98, 1976; Friswell et al., *Dynamics of
Rotating Machines*, 2010, ch. 5):

    v(xi) = N_v(xi) . d,   alpha(xi) = N_alpha(xi) . d,

cubic in v and quadratic in alpha, with the shear parameter
Phi = 12 EI / (kappa G A h^2) = 12 / (kappa' h^2) in ritzedu's variables
(EI -> 1, kappa G A -> kappa', Eq. 5). They satisfy alpha'' + kappa' (v' - alpha) = 0
and (v' - alpha)' = 0 exactly, so a shaft without inertia is solved exactly and
the element does not lock as Phi -> 0 or grows large.

Element matrices are the integrals of docs/theory/matrices.md over the element with these
shape functions in place of the Ritz functions (4-point Gauss, exact for their
degree-6 products), using the integrands of :mod:`ritzedu.assembly.integrands`:

* mass (Eqs. 9-10): Int N_v^T N_v + (r^2/4) N_alpha^T N_alpha ds,
* stiffness (Eq. 13): Int N_alpha'^T N_alpha' + kappa' gamma^T gamma ds,
  gamma = N_v' - N_alpha the shear strain,
* polar (Eq. 11): (r^2/2) Int N_alpha^T N_beta ds, from the y-plane dofs (rows) to the
  z-plane dofs (columns);
* shaft dissipation (theory: docs/theory/energies.md, ``ritzedu.assembly.dissipation``): the
  translational gram Int N_v^T N_v ds (external damping c_e) and the strain cross
  term Int kappa_y^T kappa_z + kappa' gamma_y^T gamma_z ds (internal damping), with the
  fixed-frame strain vectors curvature (alpha', -beta') and shear (v' - alpha, w' + beta).

The z plane (w, beta) has the shear strain w' + beta (theory: docs/theory/energies.md), so beta ~ -w':
with D = diag(1, -1, 1, -1), N_w = N_v D and N_beta = -N_alpha D on the dofs
``(w_1, beta_1, w_2, beta_2)``, and its mass and stiffness are D M D and D K D.

Convergence: the shear strain is constant on an element, so with shear the
frequencies converge as O(h^2); in the Euler-Bernoulli limit (kappa' -> infinity)
the element is the Hermite cubic, O(h^4), and that bending part dominates on
coarse meshes of slender shafts (tests/test_fem.py).
"""

from __future__ import annotations

import numpy as np

from ..assembly import integrands as ig
from ..assembly.quadrature import gauss_legendre

__all__ = ["shear_parameter", "shape_functions", "z_plane_shapes", "element_matrices", "Z_FLIP"]

#: dof sign map from the y plane (v, alpha) to the z plane (w, beta): beta = -(rotation like alpha)
Z_FLIP = np.array([1.0, -1.0, 1.0, -1.0])

_GAUSS_POINTS = 4  # products of cubics are degree 6: exact with 4 points


def shear_parameter(h: float, kappa: float) -> float:
    """Phi = 12 / (kappa' h^2): bending over shear flexibility of an element of length h."""
    return 12.0 / (kappa * h * h)


def shape_functions(xi, h: float, kappa: float):
    """Interdependent Timoshenko shape functions at local points ``xi`` (shape ``(m,)``).

    Returns ``(Nv, dNv, Na, dNa)``, each ``(m, 4)`` over the dofs
    ``(v_1, alpha_1, v_2, alpha_2)``; derivatives are with respect to the axial
    coordinate s = h xi (not xi).
    """
    x = np.asarray(xi, dtype=float)[:, None]
    p = shear_parameter(h, kappa)
    c = 1.0 / (1.0 + p)
    x2, x3 = x * x, x * x * x
    one = np.ones_like(x)
    Nv = c * np.hstack([
        1.0 - 3.0 * x2 + 2.0 * x3 + p * (1.0 - x),
        h * (x - 2.0 * x2 + x3 + 0.5 * p * (x - x2)),
        3.0 * x2 - 2.0 * x3 + p * x,
        h * (-x2 + x3 - 0.5 * p * (x - x2)),
    ])
    dNv = (c / h) * np.hstack([
        -6.0 * x + 6.0 * x2 - p * one,
        h * (1.0 - 4.0 * x + 3.0 * x2 + 0.5 * p * (1.0 - 2.0 * x)),
        6.0 * x - 6.0 * x2 + p * one,
        h * (-2.0 * x + 3.0 * x2 - 0.5 * p * (1.0 - 2.0 * x)),
    ])
    Na = c * np.hstack([
        6.0 * (x2 - x) / h,
        1.0 - 4.0 * x + 3.0 * x2 + p * (1.0 - x),
        6.0 * (x - x2) / h,
        -2.0 * x + 3.0 * x2 + p * x,
    ])
    dNa = (c / h) * np.hstack([
        6.0 * (2.0 * x - 1.0) / h,
        -4.0 + 6.0 * x - p * one,
        6.0 * (1.0 - 2.0 * x) / h,
        -2.0 + 6.0 * x + p * one,
    ])
    return Nv, dNv, Na, dNa


def z_plane_shapes(xi, h: float, kappa: float):
    """``(Nw, dNw, Nb, dNb)`` over ``(w_1, beta_1, w_2, beta_2)``: N_w = N_v D, N_beta = -N_alpha D."""
    Nv, dNv, Na, dNa = shape_functions(xi, h, kappa)
    return Nv * Z_FLIP, dNv * Z_FLIP, -Na * Z_FLIP, -dNa * Z_FLIP


def element_matrices(h: float, kappa: float, radius: float, properties=None, points: int = _GAUSS_POINTS):
    """Mass, stiffness and polar matrices of one element: a dict of ``(4, 4)`` arrays.

    ``"mass_y"``, ``"stiffness_y"`` over ``(v_1, alpha_1, v_2, alpha_2)``;
    ``"mass_z"``, ``"stiffness_z"`` over ``(w_1, beta_1, w_2, beta_2)``;
    ``"polar"`` = Int 2 j N_alpha^T N_beta ds (j = r^2/4 uniform), rows y-plane dofs, columns z-plane
    dofs (the element's part of Bbar; G1 = A^T - A over the full q, theory: docs/theory/matrices.md, Eq. 19).
    ``"translation_y"``, ``"translation_z"`` = Int N^T N ds of the displacement alone;
    ``"strain_cross"`` = Int e kappa_y^T kappa_z + s gamma_y^T gamma_z ds, rows y-plane,
    columns z-plane dofs (K_circ1 = eta (X - X^T) over the full q).

    ``properties``: for an element of a shaft of sections, a function of the local coordinate
    s in [0, h] (an array) returning the :class:`~ritzedu.model.sections.ShaftProperties` there
    (mass, rotary, bending, shear; theory: docs/theory/sections.md), integrated with ``points``
    Gauss points (6 are exact for a tapered element); the shape functions then take the
    element's mean shear over mean bending as kappa'. Default: the uniform shaft (kappa', r).
    """
    from ..model.sections import ShaftProperties

    s, w = gauss_legendre(points, 0.0, h)
    if properties is None:
        p = ShaftProperties(1.0, 0.25 * radius * radius, 1.0, kappa)
    else:
        p = properties(s)
        kappa = float(np.sum(w * p.shear) / np.sum(w * p.bending))
    out, strains = {}, {}
    for plane, shapes in (("y", shape_functions), ("z", z_plane_shapes)):
        N, dN, R, dR = shapes(s / h, h, kappa)
        strain = dN + R if plane == "z" else dN - R  # w' + beta, v' - alpha (Eq. 4)
        out[f"translation_{plane}"] = ig.translational_inertia(N, w)
        out[f"mass_{plane}"] = ig.translational_inertia(N, w, p.mass) + ig.rotary_inertia(R, w, p.rotary)
        out[f"stiffness_{plane}"] = ig.bending(dR, w, p.bending) + ig.shear_displacement(strain, w, p.shear)
        # fixed-frame curvature component (alpha' or -beta'), rotation and shear strain
        strains[plane] = (dR if plane == "y" else -dR, R, strain)
    (ky, ry, gy), (kz, rz, gz) = strains["y"], strains["z"]
    out["polar"] = ig.polar_inertia(ry, rz, w, p.rotary)
    out["strain_cross"] = ig.weighted(ky, kz, w, p.bending) + ig.weighted(gy, gz, w, p.shear)
    return out
