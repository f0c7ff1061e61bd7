"""Derivatives of the assembled matrices with respect to one model parameter (a path).

For a parameter p named by a path (see :mod:`ritzedu.model.edit`) this gives
dM/dp, dC/dp, dG1/dp, dK/dp of the Ritz model (theory: docs/theory/matrices.md,
Eqs. 9-21), split as the assembly splits them: shaft parts (dK_shaft, dC_shaft,
dK_circ1), the gyroscopic matrix per unit speed (dG1) and the bearing sums
(dKb, dCb, which may depend on the speed). At a speed Omega the second-order
derivatives are

    dM,   dD = dC + Omega dG1,   dK = dK_shaft + Omega dK_circ1 + dKb(Omega)

with D = C + G the velocity matrix of M q'' + D q' + K q = Q (Eq. 16).

Analytic, from the basis values and slopes the assembly uses:
  shaft.kappa_prime, shaft.radius, shaft.external_damping, shaft.internal_damping,
  disks[i].mass_ratio / polar_gyration / transverse_gyration / x, bearings[i].x.
Bearing coefficients: the bearing's 2x2 coefficients are differentiated by a
Richardson-extrapolated central difference of the model's ``coefficients``
(exact for the linear models, truncation O(h^4) otherwise, h = 1e-3 |p|), then
combined exactly with the basis values at the bearing. An added mass (a bearing's
parameters of kind "mass", and the x of a bearing that has one) is in M, so it goes
by the re-assembled difference below.
Anything else - and every parameter of a basis family that depends on the rotor
(e.g. Timoshenko modes depend on kappa' and r, piecewise Legendre on the
stations) - falls back to the same Richardson central difference of the fully
re-assembled matrices: error O(h^4) + O(eps / h), about 1e-12 relative.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..assembly import dissipation
from ..assembly.integrands import gram
from ..assembly.system import FIELDS
from ..model.edit import check_path, parse_path, split_entry, with_parameter

__all__ = ["MatrixDerivative", "matrix_derivative", "speed_derivative", "reassemble", "STEP"]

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


def _embed(system, field, vec):
    out = np.zeros(system.n)
    out[system.slices[field]] = vec
    return out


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


# -- disks -------------------------------------------------------------------------------------
def _disks(system, indices, name, path, value):
    n, sl = system.n, system.slices
    dM, dG1 = _zero(n), _zero(n)
    for i in indices:
        d = system.rotor.disks[i]
        at = {f: system.bases[f](np.array([d.x])) for f in FIELDS}
        v = {f: at[f][0][0] for f in FIELDS}
        s = {f: at[f][1][0] for f in FIELDS}

        def sym(f, g=None):
            g = g or f
            return np.outer(s[f], v[g]) + np.outer(v[f], s[g])

        mu, rt2, rl2 = d.mass_ratio, d.transverse_gyration ** 2, d.polar_gyration ** 2
        if name == "mass_ratio":
            disp = {f: np.outer(v[f], v[f]) for f in FIELDS}
            trans, rot, polar = 1.0, rt2, rl2
        elif name == "transverse_gyration":
            disp = {f: np.outer(v[f], v[f]) for f in FIELDS}
            trans, rot, polar = 0.0, 2 * mu * d.transverse_gyration, 0.0
        elif name == "polar_gyration":
            disp = {f: np.outer(v[f], v[f]) for f in FIELDS}
            trans, rot, polar = 0.0, 0.0, 2 * mu * d.polar_gyration
        elif name == "x":
            disp = {f: sym(f) for f in FIELDS}
            trans, rot, polar = mu, mu * rt2, mu * rl2
        else:
            return None
        for f in ("v", "w"):
            dM[sl[f], sl[f]] += trans * disp[f]
        for f in ("alpha", "beta"):
            dM[sl[f], sl[f]] += rot * disp[f]
        dB = polar * (sym("alpha", "beta") if name == "x" else np.outer(v["alpha"], v["beta"]))
        dG1[sl["alpha"], sl["beta"]] -= dB
        dG1[sl["beta"], sl["alpha"]] += dB.T
    return MatrixDerivative(path, value, dM, _zero(n), _zero(n), dG1, _zero(n))


# -- bearings ----------------------------------------------------------------------------------
def _outer_sum(k, rows, cols):
    n = rows[0].size
    out = np.zeros((n, n))
    for i in range(2):
        for j in range(2):
            if k[i, j]:
                out += k[i, j] * np.outer(rows[i], cols[j])
    return out


def _bearings(system, indices, name, path, value):
    rotor = system.rotor
    n = system.n
    terms = []
    for i in indices:
        b = rotor.bearings[i]
        rows = system.bearing_values[i]
        model = system.bearing_models[i]
        cls = b.model_class()
        kind = next((q.kind for q in cls.parameters if q.name == split_entry(name)[0]), None)
        if cls.has_mass and (kind == "mass" or (name == "x" and np.any(b.model_instance().constant_mass()))):
            return None  # the added mass is in M: the re-assembled difference (_assembled) differentiates it
        if name == "x":
            slopes = (_embed(system, "v", system.bases["v"].slopes(np.array([b.x]))[0]),
                      _embed(system, "w", system.bases["w"].slopes(np.array([b.x]))[0]))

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
    return MatrixDerivative(path, value, Z, Z, Z, Z, Z, bearings=bearings)


# -- any parameter: the re-assembled matrices ---------------------------------------------------
def reassemble(system, rotor):
    """``rotor`` assembled with ``system``'s basis families and sizes."""
    from ..assembly import assemble

    names, sizes = system.basis_names, system.sizes
    rotation = names["alpha"] if names["alpha"] != names["v"] else None
    return assemble(rotor, names["v"], sizes["v"], rotation_basis=rotation, rotation_terms=sizes["alpha"])


def _assembled(system, path, value):
    cache = {}

    def build(x):
        if x not in cache:
            cache[x] = reassemble(system, with_parameter(system.rotor, path, x))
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

    return MatrixDerivative(path, value, field("M"), field("K_shaft"), field("C_shaft"), field("G1"),
                            field("K_circ1"), bearings=bearings, method="assembled difference")


def _basis_depends(system, path, value):
    """True when the basis family builds different functions for the perturbed rotor."""
    from ..assembly.assemble import _bases

    names = system.basis_names
    sizes = system.sizes
    for sign in (1.0, -1.0):
        try:
            rotor = with_parameter(system.rotor, path, value + sign * _step(value))
            bases, _ = _bases(rotor, names["v"], sizes["v"], names["alpha"], sizes["alpha"])
            break
        except ValueError:
            continue
    else:
        return True
    x = np.linspace(0.0, 1.0, 23)
    return any(not np.array_equal(bases[f](x)[0], system.bases[f](x)[0]) for f in FIELDS)


def matrix_derivative(system, path: str) -> MatrixDerivative:
    """d/dp of ``system``'s matrices for the parameter at ``path`` (cached on the system)."""
    key = f"studies.derivative:{path}"
    if key in system._cache:
        return system._cache[key]
    value = check_path(system.rotor, path)
    part, index, name = parse_path(path)
    out = None
    shear = getattr(system, "shear", None)  # a ShearRigidSystem (ritzedu.assembly.shear_rigid)
    if shear is not None and not shear["nested"]:
        from ..errors import AnalysisError

        raise AnalysisError(
            f"sensitivities of the shear-rigid form of {system.basis_names['v']!r} are not available: its "
            "coordinates are combinations found anew at each assembly; use basis 'legendre' (free ends) or "
            "'eb-modes', whose shear-rigid forms keep every function")
    if shear is not None or part == "sections" or (part == "shaft" and name in ("kappa_prime", "radius")
                                                   and system.rotor.shaft.is_stepped):
        # a section's parameter enters through the properties along x, and the shear-rigid form
        # through its projection: the re-assembled matrices
        pass
    elif not _basis_depends(system, path, value):
        if part == "shaft":
            out = _shaft(system, name, value)
        else:
            items = getattr(system.rotor, part)
            indices = range(len(items)) if index == "*" else [index]
            out = (_disks if part == "disks" else _bearings)(system, indices, name, path, value)
    if out is None:
        out = _assembled(system, path, value)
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
