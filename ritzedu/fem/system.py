"""Assembly of the reference finite-element model: a :class:`~ritzedu.assembly.RitzSystem`.

:func:`assemble_fem` builds the rotor's M, K_shaft, C_shaft and G1 from the
Timoshenko elements of :mod:`ritzedu.fem.element` on a mesh with a node at each
end, disk and bearing (:mod:`ritzedu.fem.mesh`), in the variables and sign
conventions of the theory pages (docs/theory/scaling.md, docs/theory/energies.md,
docs/theory/ritz_series.md, docs/theory/matrices.md). The result is a :class:`FEMSystem`, a
:class:`~ritzedu.assembly.RitzSystem` whose generalized coordinates are nodal
values, so ``ritzedu.modal``, ``ritzedu.campbell(...).critical_speeds()`` and
``ritzedu.response.unbalance_response`` run on it unchanged.

Coordinates: q = [v_0..v_E; alpha_0..alpha_E; w_0..w_E; beta_0..beta_E] (the
field order of Eq. 17) over the nodes 0..E, less the dofs held by the geometric
end conditions of each plane (pinned: displacement; clamped: displacement and
rotation; guided: rotation; free: none), which are eliminated.

Disks are point inertias at their nodes (Eqs. 9-11): mu_d on v and w, mu_d r_T^2
on alpha and beta, mu_d r_L^2 in Bbar. Bearings act through the unit vectors of
their nodes' v and w dofs (Eqs. 15, 20-21). The gyroscopic matrix is
G1 = A^T - A with A = (r^2/2) Int alpha beta dx + disks (theory: docs/theory/matrices.md), from
T = ... - (r^2/2) Omega Int alpha_t beta dx; because the element's rotation
depends on its nodal displacements too, G1 also couples v and w dofs.
Shaft dissipation follows ``ritzedu.assembly.dissipation``: C_shaft =
c_e Int N_v^T N_v + eta K_shaft, K_circ1 = eta (X - X^T) from the elements' strain
cross terms (so K(Omega) = K_shaft + Omega K_circ1 + bearings).

``bases`` are hat functions of the nodal values (piecewise-linear interpolation,
:mod:`ritzedu.fem.hats`): exact at the nodes, linear between them, used for
mode plots, the response at a station and the whirl classification only; the
quadrature ``nodes``/``weights`` (2 Gauss points per element) weight the whirl.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..assembly import added_mass
from ..assembly.quadrature import composite_rule
from ..assembly.system import FIELDS, RitzSystem, scaling_note, system_field
from ..bases.base import holds_displacement, holds_rotation
from .element import element_matrices
from .hats import hat_basis
from .mesh import Mesh, build_mesh

__all__ = ["FEMSystem", "assemble_fem", "DEFAULT_ELEMENTS", "fem_bytes", "check_fem_memory"]

#: default number of elements
DEFAULT_ELEMENTS = 20
NAME = "timoshenko-fe"


@dataclass(eq=False, frozen=True, kw_only=True)
class FEMSystem(RitzSystem):
    """A :class:`~ritzedu.assembly.RitzSystem` from finite elements; ``mesh`` is its :class:`Mesh`."""

    mesh: Mesh | None = system_field("shared", default=None)
    #: A of the gyroscopic energy T_g = -Omega q_t^T A q (G1 = A^T - A); it couples displacement
    #: dofs too, because an element's rotation depends on its nodal displacements
    gyro_A: np.ndarray | None = system_field("matrix", default=None)

    def spin_acceleration_stiffness(self) -> np.ndarray:
        """K_acc = -A (see :meth:`RitzSystem.spin_acceleration_stiffness`)."""
        return -self.gyro_A

    @property
    def elements(self) -> int:
        return self.mesh.elements

    @property
    def label(self) -> str:
        return f"Timoshenko FE, {self.elements} elements, {self.n} dof{scaling_note(self.rotor)}"

    def __repr__(self):
        return f"<FEMSystem {self.rotor.name!r}: {self.label}>"


def _held(rotor, nn):
    """Full-numbering indices of the dofs held by the end conditions (field k at node i: k nn + i)."""
    held = []
    for plane, (disp, rot) in (("y", (0, 1)), ("z", (2, 3))):
        for node, end in zip((0, nn - 1), rotor.supports.plane(plane)):
            if holds_displacement(end):
                held.append(disp * nn + node)
            if holds_rotation(end):
                held.append(rot * nn + node)
    return held


def _shaft_matrices(mesh, shaft):
    """Full (4 nn, 4 nn) matrices of the shaft, all nodes free: a dict with M, K, A (polar, for
    G1 = A^T - A), T (translational gram, for external damping) and X (strain cross term,
    for K_circ1 = eta (X - X^T)). A shaft of sections has a node at every section boundary
    (:func:`~ritzedu.fem.mesh.build_mesh`), and each element integrates its own properties."""
    nn = mesh.x.size
    size = 4 * nn
    out = {k: np.zeros((size, size)) for k in ("M", "K", "A", "T", "X")}
    points = 4 + (shaft.property_degree + 1) // 2
    for i, h in enumerate(mesh.lengths):
        if shaft.is_stepped:
            e = element_matrices(float(h), shaft.kappa_prime, shaft.radius, points=points,
                                 properties=lambda s, a=float(mesh.x[i]): shaft.properties(a + s))
        else:
            e = element_matrices(float(h), shaft.kappa_prime, shaft.radius)
        y = np.array([i, nn + i, i + 1, nn + i + 1])
        z = y + 2 * nn
        for dofs, plane in ((y, "y"), (z, "z")):
            block = np.ix_(dofs, dofs)
            out["M"][block] += e[f"mass_{plane}"]
            out["K"][block] += e[f"stiffness_{plane}"]
            out["T"][block] += e[f"translation_{plane}"]
        out["A"][np.ix_(y, z)] += e["polar"]
        out["X"][np.ix_(y, z)] += e["strain_cross"]
    return out


def fem_bytes(elements: int) -> int:
    """Memory of :func:`assemble_fem` with ``elements`` elements, bytes (an upper bound): the five
    full shaft matrices of size 4 (E + 1), the reduced and symmetrised copies of them and of the
    system, 24 dense matrices of that size (the peak traced at 500 elements is 22 of them)."""
    return 24 * 8 * (4 * (int(elements) + 1)) ** 2


def check_fem_memory(elements) -> None:
    """Refuse ``elements`` (a whole number) whose matrices would exceed the memory budget
    (:mod:`ritzedu._budget`), before anything is allocated; other values are left to the mesh."""
    from numbers import Integral

    from .._budget import check_memory

    if isinstance(elements, Integral) and not isinstance(elements, bool) and elements > 0:
        check_memory(fem_bytes(elements), f"elements = {int(elements)}: the finite-element model with "
                     f"{4 * (int(elements) + 1)} coordinates", "use fewer elements")


def assemble_fem(rotor, elements: int = DEFAULT_ELEMENTS) -> FEMSystem:
    """The finite-element model of ``rotor`` with ``elements`` Timoshenko elements.

    The independent reference for the Ritz results: the same energies (theory:
    docs/theory/energies.md) discretised by finite elements: inertia, gyroscopic, stiffness and
    damping matrices of the kinds in docs/theory/matrices.md, Eqs. (4.1)-(4.7), in nodal
    coordinates instead of Ritz coefficients. Disks add their
    mass and rotary inertia at their nodes; held end dofs are removed. The result works with
    every analysis (:func:`modal`, :func:`campbell`, ...) like a RitzSystem.

    Parameters
    ----------
    rotor : Rotor
        The dimensionless model.
    elements : int, default 20
        Total number of elements, >= 2 and at least one per segment between the ends, disks,
        bearings and section boundaries; they are shared among the segments by length.

    Returns
    -------
    FEMSystem
        ``n = 4 (elements + 1)`` coordinates less the held end dofs; all matrices dimensionless.

    Raises
    ------
    UsageError
        ``rotor`` is not a Rotor.
    ModelError
        ``elements`` is not a whole number large enough for the segments.
    BudgetError
        The matrices would exceed the memory budget.

    See Also
    --------
    assemble : the Ritz model.
    modal : analyse either.

    Examples
    --------
    >>> import ritzedu as rz
    >>> fem = rz.assemble_fem(rz.load("lee2002"), 8)
    >>> fem.n, [f"{f:.3f}" for f in rz.modal(fem, 10.0).frequencies[:2]]
    (36, ['3.973', '4.224'])
    """
    from ..model import Rotor

    if not isinstance(rotor, Rotor):
        from .._validate import _show
        from ..errors import UsageError

        raise UsageError(f"rotor = {_show(rotor)}: expected a ritzedu Rotor (see ritzedu.load)")
    check_fem_memory(elements)
    mesh = build_mesh(rotor, elements)
    nn = mesh.x.size
    shaft = rotor.shaft
    full = _shaft_matrices(mesh, shaft)
    M, K, A = full["M"], full["K"], full["A"]
    for d in rotor.disks:
        i = mesh.node_at(d.x)
        for k in (0, 2):  # v, w
            M[k * nn + i, k * nn + i] += d.mass_ratio
        for k in (1, 3):  # alpha, beta
            M[k * nn + i, k * nn + i] += d.mass_ratio * d.transverse_gyration ** 2
        A[nn + i, 3 * nn + i] += d.mass_ratio * d.polar_gyration ** 2

    held = set(_held(rotor, nn))
    keep = np.array([j for j in range(4 * nn) if j not in held])
    position = {int(j): p for p, j in enumerate(keep)}
    n = keep.size
    sub = np.ix_(keep, keep)
    M, K, G1 = M[sub], K[sub], (A.T - A)[sub]
    # shaft dissipation (theory: docs/theory/energies.md, as in ritzedu.assembly.dissipation)
    C_shaft = shaft.external_damping * full["T"][sub] + shaft.internal_damping * K
    K_circ1 = shaft.internal_damping * (full["X"] - full["X"].T)[sub]

    bearing_values, models = [], []
    labels = added_mass.labels(rotor)
    for b, label in zip(rotor.bearings, labels):
        i = mesh.node_at(b.x)
        pair = []
        for k in (0, 2):  # the force planes y (v rows) and z (w rows)
            unit = np.zeros(n)
            if k * nn + i in position:  # a bearing at a pinned end acts on a held dof: no effect
                unit[position[k * nn + i]] = 1.0
            pair.append(unit)
        bearing_values.append(tuple(pair))
        models.append(b.model_instance(label))
    M = added_mass.with_added_mass(0.5 * (M + M.T), models, bearing_values, labels)

    bases = {}
    for k, f in enumerate(FIELDS):
        kept_nodes = [i for i in range(nn) if k * nn + i not in held]
        bases[f] = hat_basis(mesh.x, kept_nodes, f"{NAME} hats ({f}, {len(kept_nodes)} nodes)")
    x, w = composite_rule(2, mesh.x[1:-1])
    return FEMSystem(rotor=rotor, bases=bases, basis_names={f: NAME for f in FIELDS}, M=0.5 * (M + M.T),
                     K_shaft=0.5 * (K + K.T), C_shaft=0.5 * (C_shaft + C_shaft.T), G1=0.5 * (G1 - G1.T),
                     K_circ1=0.5 * (K_circ1 - K_circ1.T), nodes=x, weights=w, bearing_values=bearing_values,
                     bearing_models=models, mesh=mesh, gyro_A=A[sub])
