"""Assembly of M, K, C and G = Omega G1 from a rotor and its bases (theory: docs/theory/matrices.md, Eqs. 8-21).

Coordinate order (Eq. 17): q = [q_v; q_alpha; q_w; q_beta]; the result is a
:class:`~ritzedu.assembly.system.RitzSystem`. Physics integrands are in
:mod:`ritzedu.assembly.integrands`, shaft dissipation in ``ritzedu.assembly.dissipation``.
"""

from __future__ import annotations

import numpy as np

from ..bases import get_family
from ..errors import BasisError, UsageError
from ..results import DEFAULT_BASIS, DEFAULT_TERMS
from . import added_mass, dissipation, shear_rigid
from . import integrands as ig
from .quadrature import composite_rule
from .system import FIELDS, RitzSystem

__all__ = ["assemble", "assemble_in_basis"]


def _bases(rotor, basis, terms, rotation_basis, rotation_terms):
    disp_family = get_family(basis)
    rot_family = get_family(rotation_basis if rotation_basis is not None else basis)
    n_rot = terms if rotation_terms is None else rotation_terms
    out, names = {}, {}
    for plane, (dfield, rfield) in (("y", ("v", "alpha")), ("z", ("w", "beta"))):
        left, right = rotor.supports.plane(plane)
        if disp_family is rot_family or type(disp_family) is type(rot_family):
            d, r = disp_family.build_plane(terms, n_rot, left, right, rotor)
        else:
            d = disp_family.build(terms, "displacement", left, right, rotor)
            r = rot_family.build(n_rot, "rotation", left, right, rotor)
        out[dfield], out[rfield] = d, r
        names[dfield], names[rfield] = disp_family.name, rot_family.name
    return out, names


def _check_budget(rotor, bases, points):
    """Refuse, before allocating, an assembly beyond the memory budget (ritzedu._budget)."""
    from .._budget import assembly_bytes, check_memory

    n = sum(b.n for b in bases.values())
    stations = len(rotor.disks) + len(rotor.bearings)
    check_memory(assembly_bytes(points, n), f"assembling {n} coordinates on {points} quadrature points "
                 f"({stations} disks and bearings)", "use fewer terms, or fewer disks and bearings")


def assemble(rotor, basis=DEFAULT_BASIS, terms: int = DEFAULT_TERMS, rotation_basis=None, rotation_terms=None,
             points=None, **unknown) -> RitzSystem:
    """Assemble the Ritz model of ``rotor`` (theory: docs/theory/matrices.md).

    Each of the four fields v, alpha, w, beta is a Ritz series (theory: docs/theory/ritz_series.md,
    Eq. (3.1), the paper's Eq. 7), and the dimensionless matrices are the integrals of products of
    the basis functions: the inertia M (Eqs. (4.1)-(4.2) of docs/theory/matrices.md, the paper's
    Eqs. 9, 10, 18), the gyroscopic G1 per unit speed (4.3) (Eq. 19), the stiffness of shaft and
    bearings (4.4)-(4.5) (Eqs. 13, 20) and the damping (4.6) (Eq. 21), for the equations of motion
    (4.7). The quadrature is split at every disk, bearing, section boundary and basis breakpoint,
    with enough points per segment to integrate every product exactly (polynomials; two more for a
    tapered section's properties) or to round-off (transcendental functions). A shaft of sections
    enters through its properties along x (theory: docs/theory/sections.md).

    A shaft stiff in shear (min s(x)/e(x) >= 1e7, kappa' for a uniform shaft) gives its
    shear-rigid, Euler-Bernoulli form (alpha = v', beta = -w', Eq. (4.8)), a
    ``ShearRigidSystem``: the shear penalty of order kappa'
    would drown the low modes in round-off (theory: docs/theory/matrices.md, "The shear-rigid
    limit").

    Parameters
    ----------
    rotor : Rotor
        The dimensionless model (see :func:`load`).
    basis : str or BasisFamily, default "free-free-eb"
        Family for the displacements v, w (and the rotations unless ``rotation_basis``): a
        registered name (``ritzedu bases`` lists them) or a family object.
    terms : int, default 10
        N, the number of functions in each displacement series (Eq. 7); a whole number >= 1.
    rotation_basis : str or BasisFamily, optional
        Family for the rotations alpha and beta (default: ``basis``).
    rotation_terms : int, optional
        Number of functions in each rotation series, >= 1 (default: ``terms``).
    points : int, optional
        Gauss points per segment, 1 to 1000: at least (and by default) what the bases say is
        exact; fewer are refused (under-integrated matrices have spurious modes).

    Returns
    -------
    RitzSystem
        The assembled system: ``M``, ``G1``, ``K_shaft``, the bearings' coefficients and the state
        matrices at any speed; ``n`` coordinates (4N for equal series), all dimensionless. A
        ``ShearRigidSystem`` for a shear-rigid shaft.

    Raises
    ------
    UsageError
        ``rotor`` is not a Rotor, or a keyword is unknown.
    BasisError
        ``terms``, ``rotation_terms`` or ``points`` is not a whole number in range, too few points
        are asked for, or the family cannot carry the shear-rigid form.
    RegistryError
        ``basis`` names no registered family (the message lists those installed).
    BudgetError
        The matrices would exceed the memory budget (use fewer terms, disks or bearings).

    See Also
    --------
    load : the rotor from a file or an example name.
    modal : the eigen-analysis of the system at one speed.
    assemble_fem : the finite-element reference model.

    Examples
    --------
    >>> import numpy as np
    >>> import ritzedu as rz
    >>> system = rz.assemble(rz.load("lee2002"), "free-free-eb", 6)
    >>> system.n, system.M.shape, system.label
    (24, (24, 24), 'free-free-eb N=6')
    >>> bool(np.allclose(system.M, system.M.T)), bool(np.allclose(system.G1, -system.G1.T))
    (True, True)
    """
    from .._validate import check_keywords
    from ..model import Rotor

    check_keywords(unknown)
    if points is not None and (isinstance(points, bool) or not isinstance(points, (int, np.integer))
                               or not 1 <= points <= 1000):
        raise BasisError(f"points = {points!r}: expected a whole number of Gauss points per segment, 1 to 1000")
    if not isinstance(rotor, Rotor):
        raise UsageError(f"rotor = {rotor!r}: expected a ritzedu Rotor (see ritzedu.load)")
    for name, value in (("terms", terms), ("rotation_terms", rotation_terms)):
        if value is None and name == "rotation_terms":
            continue
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise BasisError(f"{name} = {value!r}: expected a whole number >= 1")
    bases, names = _bases(rotor, basis, int(terms), rotation_basis,
                          None if rotation_terms is None else int(rotation_terms))
    return _assemble(rotor, bases, names, points, f"{names['v']}, {int(terms)} terms")


def assemble_in_basis(system, rotor) -> RitzSystem:
    """``rotor`` assembled in ``system``'s own functions: the same basis, a changed rotor.

    What a derivative with respect to a model parameter differentiates (ritzedu.studies.derivatives):
    the bases are *not* rebuilt for ``rotor``, so a family that builds its functions from the rotor
    (element boundaries at the stations, the rotor's own modes, beam modes of its shaft) gives
    matrices in the same coordinates, and a station moved off an element boundary or an end stays
    inside the element it was in. A system in the shear-rigid form
    (``ShearRigidSystem``) keeps that form and its shear-free
    combinations: the rotation functions stay the slopes of the displacement ones of ``system``.
    The quadrature is split at ``rotor``'s stations and steps and at the bases' breakpoints.
    """
    rigid = getattr(system, "shear", None) is not None
    out = _assemble(rotor, dict(system.bases), dict(system.basis_names), None, system.label, rigid=rigid)
    if not rigid:
        return out
    # the four fields of the combined bases, (n_y, n_y, n_z, n_z), onto the shared coordinates [c_y; c_z]
    ny, nz = system.bases["v"].n, system.bases["w"].n
    E = np.zeros((out.n, ny + nz))
    for f, rows, cols in (("v", out.slices["v"], slice(0, ny)), ("alpha", out.slices["alpha"], slice(0, ny)),
                          ("w", out.slices["w"], slice(ny, ny + nz)), ("beta", out.slices["beta"], slice(ny, ny + nz))):
        E[rows, cols] = np.eye(ny if f in ("v", "alpha") else nz)
    return shear_rigid.project(out, E, dict(system.bases), dict(system.shear))


def _assemble(rotor, bases, names, points, what, rigid=None) -> RitzSystem:
    """The matrices of ``rotor`` in ``bases`` (module docstring); ``rigid``: None decides the shear-rigid
    form from the shaft (and reduces to it), True/False assembles without/with the shear stiffness."""
    shaft = rotor.shaft
    breaks = set(rotor.stations) | set(shaft.breaks)
    for b in bases.values():
        breaks.update(b.breakpoints)
    # a tapered section's properties are polynomials of degree up to 4: (degree + 1) // 2 more points
    need = max(b.quadrature_points for b in bases.values()) + (shaft.property_degree + 1) // 2
    if points is not None and points < need:  # fewer points would integrate M and K wrongly, silently
        raise BasisError(f"points = {points}: below the {need} Gauss points per segment that integrate the "
                         f"products of these bases ({what}) exactly; give at least "
                         f"{need}, or leave points unset")
    m = points or need
    _check_budget(rotor, bases, m * (len(breaks) + 1))
    x, w = composite_rule(m, sorted(breaks))
    vals = {f: bases[f](x) for f in FIELDS}  # (values, slopes), each (m, n_f)

    # cross-section properties at the nodes (floats for a uniform shaft; theory: docs/theory/sections.md)
    prop = shaft.properties(x)
    sizes = [bases[f].n for f in FIELDS]
    offsets = np.concatenate(([0], np.cumsum(sizes)))
    sl = {f: slice(offsets[i], offsets[i + 1]) for i, f in enumerate(FIELDS)}
    n = int(offsets[-1])
    M = np.zeros((n, n))
    K = np.zeros((n, n))  # bending
    S = np.zeros((n, n))  # shear, kept apart: the shear-rigid form drops it (assembly/shear_rigid.py)
    G1 = np.zeros((n, n))

    # shaft integrals (Eqs. 9-13)
    for disp, rot, sign in (("v", "alpha", -1.0), ("w", "beta", 1.0)):
        psi, dpsi = vals[disp]
        phi, dphi = vals[rot]
        M[sl[disp], sl[disp]] = ig.translational_inertia(psi, w, prop.mass)
        M[sl[rot], sl[rot]] = ig.rotary_inertia(phi, w, prop.rotary)
        K[sl[rot], sl[rot]] = ig.bending(dphi, w, prop.bending)
        S[sl[disp], sl[disp]] = ig.shear_displacement(dpsi, w, prop.shear)
        S[sl[rot], sl[rot]] = ig.shear_rotation(phi, w, prop.shear)
        coupling = sign * ig.shear_coupling(dpsi, phi, w, prop.shear)
        S[sl[disp], sl[rot]] = coupling
        S[sl[rot], sl[disp]] = coupling.T
    reduce = rigid is None and shear_rigid.applies(prop.shear, prop.bending)
    rigid = reduce if rigid is None else rigid
    if not rigid:
        K = K + S
    Bbar = ig.polar_inertia(vals["alpha"][0], vals["beta"][0], w, prop.rotary)

    # disks (Eqs. 9-11): evaluate every basis at all disk stations at once
    if rotor.disks:
        xd = np.array([d.x for d in rotor.disks])
        mu = np.array([d.mass_ratio for d in rotor.disks])
        rt2 = np.array([d.transverse_gyration for d in rotor.disks]) ** 2
        rl2 = np.array([d.polar_gyration for d in rotor.disks]) ** 2
        at = {f: bases[f].values(xd) for f in FIELDS}  # (n_disks, n_f)
        for disp, rot in (("v", "alpha"), ("w", "beta")):
            M[sl[disp], sl[disp]] += at[disp].T @ (mu[:, None] * at[disp])
            M[sl[rot], sl[rot]] += at[rot].T @ ((mu * rt2)[:, None] * at[rot])
        Bbar = Bbar + at["alpha"].T @ ((mu * rl2)[:, None] * at["beta"])

    # gyroscopic coupling (Eq. 19): alpha rows / beta columns get -Bbar, beta rows / alpha columns +Bbar^T
    G1[sl["alpha"], sl["beta"]] = -Bbar
    G1[sl["beta"], sl["alpha"]] = Bbar.T

    # bearings: displacement basis values at each bearing, embedded in full-length vectors
    bearing_values, models, labels = [], [], added_mass.labels(rotor)
    for b, label in zip(rotor.bearings, labels):
        py = np.zeros(n)
        pz = np.zeros(n)
        py[sl["v"]] = bases["v"].values(np.array([b.x]))[0]
        pz[sl["w"]] = bases["w"].values(np.array([b.x]))[0]
        bearing_values.append((py, pz))
        models.append(b.model_instance(label))

    # M and the shaft K are symmetric by construction; remove the round-off of the products
    M = 0.5 * (M + M.T)
    K = 0.5 * (K + K.T)
    M = added_mass.with_added_mass(M, models, bearing_values, labels)  # seals' added mass (added_mass.py)

    # shaft dissipation (theory: docs/theory/energies.md; assembly/dissipation.py)
    C_shaft = np.zeros((n, n))
    K_circ1 = np.zeros((n, n))
    if shaft.external_damping:
        C_shaft += dissipation.external_damping(vals, w, sl, n, shaft.external_damping)
    if shaft.internal_damping:
        C_shaft += shaft.internal_damping * K
        ops = dissipation.strain_operators(vals, sl, n)
        K_circ1 = dissipation.internal_circulatory(ops, w, 0.0 if rigid else prop.shear, shaft.internal_damping,
                                                   prop.bending)
    system = RitzSystem(rotor=rotor, bases=bases, basis_names=names, M=M, K_shaft=K, C_shaft=C_shaft, G1=G1,
                      K_circ1=K_circ1, nodes=x, weights=w, bearing_values=bearing_values, bearing_models=models)
    return shear_rigid.reduce(system, 0.5 * (S + S.T)) if reduce else system
