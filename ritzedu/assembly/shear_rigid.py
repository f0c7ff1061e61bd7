"""The shear-rigid (Euler-Bernoulli) form of a Ritz model (theory: docs/theory/matrices.md, "The
shear-rigid limit").

The shaft's stiffness is K = K_bend + S (Eqs. 13, 20), S the shear part, of order kappa'. For a
shaft very stiff in shear (kappa' of 1e7 and more) S is a penalty that holds the shear strains
v' - alpha and w' + beta (Eq. 4) at zero: its eigenvalues span kappa'/(r^2/4) against the O(1)
of the bending modes, and double precision loses the low modes in round-off (kappa' = 1e12 on
soft bearings turns 7 critical speeds into 64). In the limit the model is the Euler-Bernoulli
one, alpha = v', beta = -w'. This module builds it without ever forming S + K_bend:

* in each plane, the rotation coordinates that make the shear strain as small as possible for
  given displacement coordinates a are b = D a, D = -S_rr^{-1} S_rd (least squares in the energy
  norm of S; S_rr = Int s phi phi^T, S_rd = +-Int s phi psi'^T), which is exact, b = psi' in the
  rotation functions, when the rotation series holds the slopes of the displacement series;
* the shear left over, R = S_dd + S_rd^T D (the Schur complement), vanishes on the displacement
  functions whose slopes the rotation series holds; its null space Z (all of them, Z = I, for
  ``legendre`` with free ends; the C1 functions for ``piecewise-legendre``) carries the
  shear-free motions q = T c, T = [Z; D Z] in the plane's (v, alpha) or (w, beta) coordinates;
* every matrix is projected, T^T M T, T^T K_bend T, T^T G1 T, ... (a Galerkin restriction of
  the Timoshenko model to its shear-free subspace, which is its kappa' -> infinity limit), and
  the bases become psi Z for v and phi D Z for alpha (the same coordinates c: alpha = v').

A family whose rotation series does not hold its displacement slopes (``free-free-eb``: the
slope of a beam mode is no beam mode; 22 of 30 functions are left, and the seventh critical
speed of the soft-bearing rotor of tests/test_shear_rigid.py is 6.6 % off at N = 30) *locks*:
a family that loses more functions than one per breakpoint and per end holding the rotation,
plus one, is refused with the remedy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import BasisError
from .system import FIELDS, RitzSystem, system_field

__all__ = ["SHEAR_RIGID_KAPPA", "applies", "shear_free_map", "reduce", "project", "ShearRigidSystem"]

#: smallest s(x)/e(x) (kappa' for a uniform shaft) from which the shear-rigid form is used. What it
#: drops is the shear correction, of relative order k^2/kappa' for a mode of wavenumber k: on the
#: soft-bearing rotor of tests/test_shear_rigid.py the Timoshenko form's critical speeds (up to 40)
#: differ from the shear-rigid ones by 1.09e1/kappa' (1.1e-6 at 1e7). The Timoshenko form's
#: round-off grows like eps kappa' N^4: at 1e7 and N = 40 it is refused by check_trust
SHEAR_RIGID_KAPPA = 1e7
#: relative size (against S_dd) of the shear energy left over that still counts as none
NULL_TOL = 1e-9


def applies(shear, bending=1.0) -> bool:
    """Whether the shaft is shear-rigid: min s(x)/e(x) >= SHEAR_RIGID_KAPPA (floats or node arrays)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.asarray(shear, dtype=float) / np.asarray(bending, dtype=float)
    return bool(np.all(ratio >= SHEAR_RIGID_KAPPA))


def shear_free_map(S, disp, rot, mass=None, tol=NULL_TOL):
    """The shear-free coordinates of one plane: ``(Z, D, nested)``.

    ``S`` is the (n, n) shear matrix, ``disp`` and ``rot`` the slices of the plane's
    displacement and rotation coordinates, ``mass`` the (n_d, n_d) Gram matrix of the
    displacement functions (for the null space of R; identity if None). Z is (n_d, n_z), D
    (n_r, n_d); the plane's coordinates are [Z c; D Z c]. ``nested`` is True when Z = I (every
    displacement function has its slope in the rotation series), so that the leading functions
    stay the smaller model.
    """
    Srr, Srd, Sdd = S[rot, rot], S[rot, disp], S[disp, disp]
    scale = float(np.abs(Srr).max(initial=0.0))
    if scale == 0.0:
        raise BasisError("the shaft has no shear stiffness: the shear-rigid form needs s(x) > 0")
    Srr, Srd, Sdd = Srr / scale, Srd / scale, Sdd / scale
    D = -np.linalg.solve(Srr, Srd)
    R = Sdd + Srd.T @ D
    R = 0.5 * (R + R.T)
    top = float(np.abs(np.diag(Sdd)).max(initial=0.0)) or 1.0
    nd = Sdd.shape[0]
    if np.all(np.abs(np.diag(R)) <= tol * np.maximum(np.abs(np.diag(Sdd)), top * 1e-3)):
        return np.eye(nd), D, True
    from scipy.linalg import eigh

    G = np.eye(nd) if mass is None else 0.5 * (mass + mass.T)
    r, vec = eigh(R, G)
    keep = r <= tol * max(float(r[-1]), top)
    return vec[:, keep], D, False


@dataclass(eq=False, frozen=True, kw_only=True)
class ShearRigidSystem(RitzSystem):
    """A :class:`RitzSystem` in the shear-rigid form: alpha = v', beta = -w' (module docstring).

    The coordinates are q = [c_y; c_z]; the v and alpha bases share c_y (``slices["alpha"] ==
    slices["v"]``), w and beta share c_z. ``shear`` records the map: ``{"kappa_min": min s/e,
    "kept": (n_y, n_z), "of": (N_y, N_z), "nested": bool}``.
    """

    shear: dict = system_field("shared", default=None)

    @property
    def slices(self) -> dict:
        ny, nz = self.bases["v"].n, self.bases["w"].n
        y, z = slice(0, ny), slice(ny, ny + nz)
        return {"v": y, "alpha": y, "w": z, "beta": z}

    def kept_indices(self, sizes: dict) -> np.ndarray:
        from ..errors import AnalysisError

        for disp, rot in (("v", "alpha"), ("w", "beta")):
            if sizes.get(rot, sizes.get(disp)) != sizes.get(disp):
                raise AnalysisError(f"sizes[{rot!r}] = {sizes.get(rot)!r}: in the shear-rigid form the "
                                    f"rotation is the slope of the displacement, so it keeps {disp}'s size")
        one = {"v": sizes["v"], "w": sizes["w"]}
        sl = self.slices
        for f in one:
            if not 1 <= int(one[f]) <= self.sizes[f]:
                raise AnalysisError(f"sizes[{f!r}] = {one[f]!r}: expected a whole number from 1 to {self.sizes[f]}")
        return np.concatenate([np.arange(sl[f].start, sl[f].start + int(one[f])) for f in one])

    def check_hierarchical(self):
        super().check_hierarchical()
        if not self.shear["nested"]:
            from ..errors import AnalysisError

            raise AnalysisError(
                f"the shear-rigid form of {self.basis_names['v']!r} keeps combinations of its functions (those "
                "whose slopes its rotation series holds), so its smaller series are not leading blocks; "
                "assemble each size separately, or use basis 'legendre' (free ends keep every function)")

    @property
    def label(self) -> str:
        return super().label + ", shear-rigid"


def reduce(system: RitzSystem, S) -> ShearRigidSystem:
    """The shear-rigid form of ``system`` (assembled with its bending stiffness only; ``S`` its
    shear matrix): every matrix projected on the shear-free coordinates (module docstring).

    Raises :class:`~ritzedu.errors.BasisError` when the family locks (it loses more functions than
    one per breakpoint and per end holding the rotation, plus one) or its displacement functions
    are linearly dependent.
    """
    sl = system.slices
    n = system.n
    blocks, bases, kept, of = [], dict(system.bases), [], []
    nested = True
    for disp, rot in (("v", "alpha"), ("w", "beta")):
        mass = system.M[sl[disp], sl[disp]]
        Z, D, flat = shear_free_map(S, sl[disp], sl[rot], mass)
        nested = nested and flat
        T = np.zeros((n, Z.shape[1]))
        T[sl[disp]] = Z
        T[sl[rot]] = D @ Z
        blocks.append(T)
        kept.append(Z.shape[1])
        of.append(Z.shape[0])
        bases[disp] = _combined(system.bases[disp], Z, flat, "")
        bases[rot] = _combined(system.bases[rot], D @ Z, False, f"slope of {disp}, ")
    family = system.basis_names["v"]
    from ..bases.base import holds_rotation

    for (disp, _), plane, k, total in zip((("v", "alpha"), ("w", "beta")), "yz", kept, of):
        # the limit may cost one function per breakpoint (a C0 family's slope must not jump there),
        # one per end that holds the rotation (the slope must vanish there), and one more (the last
        # slope of a polynomial series with held ends); more is locking
        held = sum(holds_rotation(end) for end in system.rotor.supports.plane(plane))
        if total - k > len(system.bases[disp].breakpoints) + held + 1:
            raise BasisError(
                f"basis family {family!r} cannot represent a shear-rigid shaft: only {k} of its {total} {disp} "
                "functions have slopes that its rotation functions hold, so the shear penalty (kappa' >= "
                f"{SHEAR_RIGID_KAPPA:g}) locks the rest; use basis 'legendre' or 'piecewise-legendre'")
    for disp in ("v", "w"):
        values = bases[disp].values(system.nodes)
        gram = np.linalg.eigvalsh(values.T @ (system.weights[:, None] * values))
        if gram[0] <= 1e-10 * gram[-1]:
            raise BasisError(
                f"basis family {family!r} gives linearly dependent {disp} functions for this shaft (kappa' = "
                f"{np.min(system.rotor.shaft.kappa_prime):.3g}): its functions degenerate in the shear-rigid "
                "limit; use basis 'eb-modes' (that limit of the shaft's modes), 'legendre' or 'piecewise-legendre'")
    T = np.hstack(blocks)
    with np.errstate(divide="ignore", invalid="ignore"):
        prop = system.rotor.shaft.properties(system.nodes)
        ratio = np.asarray(prop.shear, dtype=float) / np.asarray(prop.bending, dtype=float)
    info = {"kappa_min": float(np.min(ratio)), "kept": tuple(kept), "of": tuple(of), "nested": nested}
    return project(system, T, bases, info)


def project(system: RitzSystem, T, bases, info) -> ShearRigidSystem:
    """``system`` (assembled without the shear stiffness) on the shear-free coordinates q = T c: every
    matrix T^T A T, the bearing rows T^T psi; ``bases`` the functions of c, ``info`` the ``shear`` record."""
    def project_(a):
        return None if a is None else T.T @ a @ T

    fields_ = {name: project_(getattr(system, name)) for name in ("M", "K_shaft", "C_shaft", "G1", "K_circ1")}
    fields_["M"] = 0.5 * (fields_["M"] + fields_["M"].T)
    fields_["K_shaft"] = 0.5 * (fields_["K_shaft"] + fields_["K_shaft"].T)
    values = tuple(tuple(T.T @ v for v in pair) for pair in system.bearing_values)
    return ShearRigidSystem(rotor=system.rotor, bases=bases, basis_names=system.basis_names,
                            nodes=system.nodes, weights=system.weights, bearing_values=values,
                            bearing_models=system.bearing_models, shear=info, **fields_)


def _combined(basis, C, identity, note):
    """A :class:`Basis` of the functions ``basis @ C`` (``basis`` itself when ``identity``)."""
    from ..bases import Basis

    if identity:
        return basis
    C = np.array(C)

    def evaluate(x):
        values, slopes = basis.function(x)
        return values @ C, slopes @ C

    return Basis(C.shape[1], evaluate, basis.quadrature_points, basis.breakpoints,
                 f"{basis.label} ({note}shear-rigid)", dict(basis.info))
