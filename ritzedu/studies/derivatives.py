"""Derivatives of the assembled matrices with respect to one model parameter (a path).

For a parameter p named by a path (see ``ritzedu.model.edit``) this gives
dM/dp, dC/dp, dG1/dp, dK/dp of the Ritz model (theory: docs/theory/matrices.md,
Eqs. 9-21), split as the assembly splits them: shaft parts (dK_shaft, dC_shaft,
dK_circ1), the gyroscopic matrix per unit speed (dG1) and the bearing sums
(dKb, dCb, which may depend on the speed). At a speed Omega the second-order
derivatives are

    dM,   dD = dC + Omega dG1,   dK = dK_shaft + Omega dK_circ1 + dKb(Omega)

with D = C + G the velocity matrix of M q'' + D q' + K q = Q (Eq. 16).

The basis is held fixed (what a station's x sees: :mod:`ritzedu.assembly.stations`). A
family may build its functions from the rotor (element boundaries at the stations, the
rotor's own modes, beam modes of its shaft, the shear-rigid combinations): its functions for a perturbed rotor are another basis, and a difference
across two bases is no derivative (a disk at the shaft's end moved inwards makes a new
element: the difference quotient was 1e10 where the derivative is -7). What is
differentiated is the perturbed rotor in the unperturbed functions
(:func:`ritzedu.assembly.assemble.assemble_in_basis`); its derivative tends to the true
one as the series converges, as the eigenvalue does.

Analytic, from the basis values and slopes the assembly uses, for every family:
  shaft.kappa_prime, shaft.radius, shaft.external_damping, shaft.internal_damping (a
  uniform shaft, not in the shear-rigid form), every disk parameter and bearings[i].x.
A station's x needs the functions' slopes there: at a breakpoint of the basis (an element
boundary of piecewise-legendre, or of the fine model behind rotor-modes) the slope jumps
and the mean of its two sides is used (:meth:`~ritzedu.bases.base.Basis.station_slopes`),
which is the derivative of the converged eigenvalue too (the jump is the station's own
load). Where the station shares its x with another station or a step of the shaft, the
eigenvalues have a kink in p there (the station passes a load or a step) and the
derivative is not defined: the mean of the two one-sided ones is returned, with a warning,
and the method says so.
Bearing coefficients (and an added mass): the bearing's 2x2 coefficients are
differentiated by a Richardson-extrapolated central difference of the model's
``coefficients`` (and ``constant_mass``; exact for the linear models, truncation O(h^4)
otherwise, h = 1e-3 |p|), then combined exactly with the basis values at the bearing.
Anything else (a section's property, kappa' and r of a stepped shaft, the shaft parameters of
the shear-rigid form) goes by a Richardson central difference of the matrices assembled in the
same basis: error O(h^4) + O(eps / h), about 1e-12 relative. A section's length moves a step
of the shaft, where the strain jumps and which the piecewise families hold as an element
boundary; the fixed basis would keep its kink behind, so there the basis is re-assembled
with the step (its element boundary moves, their number stays).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..assembly import dissipation
from ..assembly.stations import embed, shared_station, station_vectors
from ..assembly.integrands import gram
from ..assembly.system import FIELDS
from ..model.edit import check_path, parse_path, split_entry, with_parameter

__all__ = ["MatrixDerivative", "matrix_derivative", "speed_derivative", "reassemble", "same_basis", "STEP"]

#: relative step of the Richardson-extrapolated central differences
STEP = 1e-3


@dataclass(eq=False)
class MatrixDerivative:
    """d/dp of the Ritz model's matrices, ``(n, n)`` each; ``bearings(speed) -> (dKb, dCb)`` or None."""

    path: str
    value: float
    dM: np.ndarray
    dK_shaft: np.ndarray
    dC_shaft: np.ndarray
    dG1: np.ndarray
    dK_circ1: np.ndarray
    bearings: object = None
    method: str = "analytic"

    def at(self, speed: float):
        """``(dM, dD, dK)`` at ``speed``: dD = dC + Omega dG1, dK = dK_shaft + Omega dK_circ1 + dKb."""
        speed = float(speed)
        dD = self.dC_shaft + speed * self.dG1
        dK = self.dK_shaft + speed * self.dK_circ1
        if self.bearings is not None:
            dKb, dCb = self.bearings(speed)
            dK = dK + dKb
            dD = dD + dCb
        return self.dM, dD, dK


def _richardson(f, p, h, ok=None):
    """df/dp by Richardson-extrapolated central differences, error O(h^4); where ``ok(p - h)`` or
    ``ok(p + h)`` is False (a bound), the 3-point one-sided difference on the valid side with a
    step h/10, O(h^3)."""
    def valid(x):
        return True if ok is None else ok(x)

    if valid(p - h) and valid(p + h):
        d1 = (f(p + h) - f(p - h)) / (2 * h)
        d2 = (f(p + h / 2) - f(p - h / 2)) / h
        return (4 * d2 - d1) / 3
    h = h / 10 if valid(p + 0.2 * h) else -h / 10
    f0 = f(p)
    d1 = (-3 * f0 + 4 * f(p + h) - f(p + 2 * h)) / (2 * h)
    d2 = (-3 * f0 + 4 * f(p + h / 2) - f(p + h)) / h
    return (4 * d2 - d1) / 3


def _step(value):
    return STEP * max(abs(value), 1e-3 if value == 0 else abs(value))


def _zero(n):
    return np.zeros((n, n))


def _nodes(system):
    key = "studies.nodes"
    if key not in system._cache:
        system._cache[key] = {f: system.bases[f](system.nodes) for f in FIELDS}
    return system._cache[key]


# -- shaft -----------------------------------------------------------------------------------
def _shaft(system, name, value):
    n, sl, w = system.n, system.slices, system.weights
    vals = _nodes(system)
    shaft = system.rotor.shaft
    dM, dK, dC, dG1, dKc = (_zero(n) for _ in range(5))
    if name == "kappa_prime":  # K_shaft = bending + kappa' * shear (Eq. 13); C_int = eta K; K_circ1 likewise
        for disp, rot, sign in (("v", "alpha", -1.0), ("w", "beta", 1.0)):
            psi, dpsi = vals[disp]
            phi, _ = vals[rot]
            dK[sl[disp], sl[disp]] = gram(dpsi, dpsi, w)
            dK[sl[rot], sl[rot]] = gram(phi, phi, w)
            coupling = sign * gram(dpsi, phi, w)
            dK[sl[disp], sl[rot]] = coupling
            dK[sl[rot], sl[disp]] = coupling.T
        dK = 0.5 * (dK + dK.T)
        if shaft.internal_damping:
            dC = shaft.internal_damping * dK
            ops = dissipation.strain_operators(vals, sl, n)
            dKc = (dissipation.internal_circulatory(ops, w, 1.0, shaft.internal_damping)
                   - dissipation.internal_circulatory(ops, w, 0.0, shaft.internal_damping))
    elif name == "radius":  # (r^2/4) Int phi phi in M_a, (r^2/2) Int phi phi in Bbar (Eqs. 10-11)
        r = shaft.radius
        for rot in ("alpha", "beta"):
            phi = vals[rot][0]
            dM[sl[rot], sl[rot]] = 0.5 * r * gram(phi, phi, w)
        dB = r * gram(vals["alpha"][0], vals["beta"][0], w)
        dG1[sl["alpha"], sl["beta"]] = -dB
        dG1[sl["beta"], sl["alpha"]] = dB.T
    elif name == "external_damping":
        for disp in ("v", "w"):
            psi = vals[disp][0]
            dC[sl[disp], sl[disp]] = gram(psi, psi, w)
    elif name == "internal_damping":
        dC = system.K_shaft.copy()
        ops = dissipation.strain_operators(vals, sl, n)
        prop = shaft.properties(system.nodes)  # e(x), s(x) of a shaft of sections; (1, kappa') when uniform
        dKc = dissipation.internal_circulatory(ops, w, prop.shear, 1.0, prop.bending)
    else:
        return None
    return MatrixDerivative(f"shaft.{name}", value, dM, dK, dC, dG1, dKc)


# -- stations ----------------------------------------------------------------------------------
def _one_sided_note(system, part, indices, name, path):
    """The method's note (and a warning) when a moved station shares its x with something else."""
    import warnings

    if name != "x":
        return ""
    notes = []
    for i in indices:
        x = getattr(system.rotor, part)[i].x
        end = shared_station(system.rotor, part, i, x, ends=True) if min(x, 1.0 - x) <= 1e-6 else None
        inside = shared_station(system.rotor, part, i, x)
        if end:
            notes.append((f"{part}[{i}] shares the end x = {x:g} with {end}: the slope of the shaft between "
                          "them is not known from the basis, so d/dp is not available (NaN)", ", not available"))
        elif inside:
            notes.append((f"{part}[{i}] is at {inside}, so the eigenvalues have a kink there (moving it left "
                          "and right are two different changes) and d/dp is not defined; the mean of the two "
                          "one-sided derivatives is returned", ", mean of the one-sided derivatives"))
    for message, _ in notes:
        warnings.warn(f"{path}: {message}", RuntimeWarning, stacklevel=4)
    return "".join(sorted({note for _, note in notes}))


# -- disks -------------------------------------------------------------------------------------
def _disks(system, indices, name, path, value):
    n = system.n
    dM, dG1 = _zero(n), _zero(n)
    for i in indices:
        d = system.rotor.disks[i]
        if name == "x":
            v, s = station_vectors(system, "disks", i, d.x)
        else:
            v = {f: embed(system, f, system.bases[f].values(np.array([d.x]))[0]) for f in FIELDS}

        def dsym(f, g):  # d/dx of f(x) g(x)^T: slopes times values
            return np.outer(s[f], v[g]) + np.outer(v[f], s[g])

        def product(f, g):
            return dsym(f, g) if name == "x" else np.outer(v[f], v[g])

        mu, rt, rl = d.mass_ratio, d.transverse_gyration, d.polar_gyration
        weights = {"mass_ratio": (1.0, rt ** 2, rl ** 2), "transverse_gyration": (0.0, 2 * mu * rt, 0.0),
                   "polar_gyration": (0.0, 0.0, 2 * mu * rl), "x": (mu, mu * rt ** 2, mu * rl ** 2)}
        if name not in weights:
            return None
        trans, rot, polar = weights[name]
        for f, weight in (("v", trans), ("w", trans), ("alpha", rot), ("beta", rot)):
            if weight:
                dM += weight * product(f, f)
        if polar:  # G1 = Bbar terms: b a^T - a b^T with a, b the alpha and beta value vectors (Eq. 19)
            dB = polar * product("alpha", "beta")
            dG1 += dB.T - dB
    dM = 0.5 * (dM + dM.T)
    method = "analytic" + _one_sided_note(system, "disks", indices, name, path)
    return MatrixDerivative(path, value, dM, _zero(n), _zero(n), dG1, _zero(n), method=method)


# -- bearings ----------------------------------------------------------------------------------
def _outer_sum(k, rows, cols):
    n = rows[0].size
    out = np.zeros((n, n))
    for i in range(2):
        for j in range(2):
            if k[i, j]:
                out += k[i, j] * np.outer(rows[i], cols[j])
    return out


def _symmetric_mass(model):
    """The model's constant added mass, symmetrised as the assembly adds it (ritzedu.assembly.added_mass)."""
    m = model.constant_mass()
    m = np.zeros((2, 2)) if m is None else np.asarray(m, dtype=float)
    return 0.5 * (m + m.T)


def _bearings(system, indices, name, path, value):
    rotor = system.rotor
    n = system.n
    terms = []
    dM = _zero(n)
    for i in indices:
        b = rotor.bearings[i]
        rows = system.bearing_values[i]
        model = system.bearing_models[i]
        has_mass = b.model_class().has_mass
        if name == "x":
            _, s = station_vectors(system, "bearings", i, b.x)
            slopes = (s["v"], s["w"])
            if has_mass:  # the added mass moves with the station (it is in M)
                m = _symmetric_mass(b.model_instance())
                dM += _outer_sum(m, slopes, rows) + _outer_sum(m, rows, slopes)

            def term(speed, model=model, rows=rows, slopes=slopes):
                k, c = model.coefficients(speed)
                k, c = np.asarray(k), np.asarray(c)
                return (_outer_sum(k, slopes, rows) + _outer_sum(k, rows, slopes),
                        _outer_sum(c, slopes, rows) + _outer_sum(c, rows, slopes))
        else:
            base, entry = split_entry(name)
            p = float(b.params[base] if entry is None else b.params[base][entry])
            h = _step(p)
            spec = next((q for q in b.model_class().parameters if q.name == base), None)

            def in_range(x, spec=spec):
                return spec is None or ((spec.minimum is None or x >= spec.minimum)
                                        and (spec.maximum is None or x <= spec.maximum))
            models = {}

            def instance(x, b=b, i=i):
                if x not in models:
                    models[x] = with_parameter(rotor, f"bearings[{i}].{name}", x).bearings[i].model_instance()
                return models[x]

            if has_mass:
                dm = _richardson(lambda x, instance=instance: _symmetric_mass(instance(x)), p, h, in_range)
                dM += _outer_sum(dm, rows, rows)

            def term(speed, rows=rows, p=p, h=h, in_range=in_range, instance=instance):
                def coef(x):
                    k, c = instance(x).coefficients(speed)
                    return np.concatenate([np.ravel(k), np.ravel(c)])

                d = _richardson(coef, p, h, in_range)
                return _outer_sum(d[:4].reshape(2, 2), rows, rows), _outer_sum(d[4:].reshape(2, 2), rows, rows)
        terms.append(term)

    cache = {}

    def bearings(speed):
        key = float(speed) if system._bearings_vary else None
        if key not in cache:
            parts = [t(speed) for t in terms]
            cache[key] = (sum(p[0] for p in parts), sum(p[1] for p in parts))
        return cache[key]

    Z = _zero(n)
    method = "analytic" + _one_sided_note(system, "bearings", indices, name, path)
    return MatrixDerivative(path, value, dM, Z, Z, Z, Z, bearings=bearings, method=method)


# -- any parameter: the matrices assembled again ------------------------------------------------
def reassemble(system, rotor):
    """``rotor`` assembled with ``system``'s basis families and sizes (its functions built anew for ``rotor``)."""
    from ..assembly import assemble

    names, sizes = system.basis_names, system.sizes
    rotation = names["alpha"] if names["alpha"] != names["v"] else None
    return assemble(rotor, names["v"], sizes["v"], rotation_basis=rotation, rotation_terms=sizes["alpha"])


def same_basis(system, rotor):
    """``rotor`` assembled in ``system``'s own functions (:func:`ritzedu.assembly.assemble.assemble_in_basis`)."""
    from ..assembly.assemble import assemble_in_basis

    return assemble_in_basis(system, rotor)


def _assembled(system, path, value, moving=False):
    """Richardson difference of the matrices of the perturbed rotors: in ``system``'s basis, or with the
    basis built anew for each (``moving``, a section's length: module docstring)."""
    cache = {}
    build_system = reassemble if moving else same_basis

    def build(x):
        if x not in cache:
            cache[x] = build_system(system, with_parameter(system.rotor, path, x))
        return cache[x]

    h = _step(value)

    def ok(x):
        try:
            with_parameter(system.rotor, path, x)
            return True
        except ValueError:
            return False

    def field(name):
        return _richardson(lambda x: getattr(build(x), name), value, h, ok)

    speed_cache = {}

    def bearings(speed):
        key = float(speed) if system._bearings_vary else None
        if key not in speed_cache:
            both = _richardson(lambda x: np.concatenate(build(x).bearing_matrices(speed)), value, h, ok)
            speed_cache[key] = (both[: system.n], both[system.n:])
        return speed_cache[key]

    method = "re-assembled difference (the basis moves with the step)" if moving else "same-basis difference"
    return MatrixDerivative(path, value, field("M"), field("K_shaft"), field("C_shaft"), field("G1"),
                            field("K_circ1"), bearings=bearings, method=method)


def matrix_derivative(system, path: str) -> MatrixDerivative:
    """d/dp of ``system``'s matrices for the parameter at ``path``, in its basis (cached on the system)."""
    key = f"studies.derivative:{path}"
    if key in system._cache:
        return system._cache[key]
    value = check_path(system.rotor, path)
    part, index, name = parse_path(path)
    out = None
    rigid = getattr(system, "shear", None) is not None  # a ShearRigidSystem (ritzedu.assembly.shear_rigid)
    if part in ("disks", "bearings"):
        items = getattr(system.rotor, part)
        indices = range(len(items)) if index == "*" else [index]
        out = (_disks if part == "disks" else _bearings)(system, indices, name, path, value)
    elif part == "shaft" and not rigid and not (name in ("kappa_prime", "radius") and system.rotor.shaft.is_stepped):
        # a step's properties enter through the properties along x, the shear-rigid form through
        # its projection: those go by the same-basis difference
        out = _shaft(system, name, value)
    if out is None:
        out = _assembled(system, path, value, moving=part == "sections" and name == "length")
    out.path = path
    system._cache[key] = out
    return out


def speed_derivative(system, speed: float):
    """``(dM, dD, dK)`` = d/dOmega at ``speed``: 0, G1 + dCb/dOmega, K_circ1 + dKb/dOmega.

    A speed-dependent bearing's coefficients are differentiated by a Richardson
    central difference (forward near Omega = 0), step 1e-3 max(Omega, 1).
    """
    speed = float(speed)
    n = system.n
    dD = system.G1.copy()
    dK = system.K_circ1.copy()
    if system._bearings_vary:
        h = STEP * max(speed, 1.0)
        both = _richardson(lambda s: np.concatenate(system.bearing_matrices(s)), speed, h, lambda s: s >= 0)
        dK = dK + both[:n]
        dD = dD + both[n:]
    return _zero(n), dD, dK
