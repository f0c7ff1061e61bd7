"""The dimensional (SI) constructor: scales of docs/theory/scaling.md and Eq. 5."""

from __future__ import annotations

import math

from .. import limits
from .._validate import finite, nonnegative, positive
from ..errors import ModelError
from . import schema
from .rotor import Bearing, Disk, Rotor, Scales, Shaft, Supports, located

__all__ = ["rotor_from_si", "section_properties"]


def section_properties(diameter: float, inner_diameter: float = 0.0):
    """Area A (m^2) and second moment I (m^4) of a (hollow) circular section."""
    area = math.pi * (diameter**2 - inner_diameter**2) / 4.0
    inertia = math.pi * (diameter**4 - inner_diameter**4) / 64.0
    return area, inertia


def rotor_from_si(
    *,
    length=None,
    diameter=None,
    youngs_modulus=None,
    density=None,
    shear_modulus=None,
    poisson_ratio=None,
    shear_coefficient=None,
    inner_diameter=0.0,
    external_damping=0.0,
    internal_damping=0.0,
    sections=None,
    reference=0,
    materials=None,
    disks=(),
    bearings=(),
    seals=(),
    supports=None,
    name="rotor",
):
    """A dimensionless :class:`Rotor` with :class:`Scales` from SI inputs.

    Parameters (SI)
    ---------------
    length, diameter, inner_diameter : m
    youngs_modulus, shear_modulus : Pa (give shear_modulus or poisson_ratio)
    density : kg/m^3
    shear_coefficient : Timoshenko kappa; default Cowper's 6(1+nu)/(7+6nu) for a
        solid circle (the paper uses 10/9 in its Eq. 5).
    external_damping : N s/m^2, viscous damping per unit length (c_e = c_E tau/(rho A)).
    internal_damping : s, retardation time of the Kelvin-Voigt material (eta = t_r/tau).
    disks : iterable of dicts ``{x [m], mass [kg], polar_inertia [kg m^2],
        transverse_inertia [kg m^2], name}``
    bearings : iterable of dicts ``{x [m], model, name, <model parameters in SI>}``;
        parameters convert by their declared kind (N/m, N s/m, kg, rad/s).
    seals : the same, for the seals (:class:`Bearing` s with role ``"seal"``, after the bearings).
    supports : as for :class:`Supports` (a name, or ``{"left": ..., "right": ...}``).

    Scaling (theory: docs/theory/scaling.md): tau = sqrt(rho A L^4/(E I)), kappa' = kappa G A L^2/(E I),
    r = 2 sqrt(I/A)/L, mu = m/(rho A L), r_L = sqrt(I_p/m)/L, r_T = sqrt(I_T/m)/L.

    sections, reference, materials : a shaft of sections instead of the uniform keys: the
        ``[[shaft.sections]]`` tables (lengths and diameters in m, each with a material of
        ``materials`` or inline), the reference section's index and the named materials; see
        :mod:`ritzedu.model.sections_io`. The scales are then the reference section's.

    length, diameter, youngs_modulus and density are required for a uniform shaft (a missing one
    raises :class:`~ritzedu.errors.ModelError` naming it); each SI number must lie within
    ``ritzedu.limits.SCALE_RANGE`` so that the scales stay finite.
    """
    disks = _items("disks", disks)
    bearings = _items("bearings", bearings)
    seals = _items("seals", seals)
    if sections is not None:
        shaft, scales, mass_scale, L = _stepped(sections, reference, materials, external_damping, internal_damping)
    else:
        shaft, scales, mass_scale, L = _uniform(length, diameter, youngs_modulus, density, shear_modulus,
                                                poisson_ratio, shear_coefficient, inner_diameter,
                                                external_damping, internal_damping)
    return _with_stations(shaft, scales, mass_scale, L, disks, bearings, seals, supports, name)


def _stepped(sections, reference, materials, external_damping, internal_damping):
    """(Shaft, Scales, rho A_ref L, L) of a shaft of SI sections (theory: docs/theory/sections.md)."""
    from .sections_io import sections_from_si

    parts, reference, L, EI, rhoA = sections_from_si(sections, materials, reference)
    try:
        tau = math.sqrt(rhoA * L**4 / EI)
    except (OverflowError, ZeroDivisionError):
        raise ModelError(f"shaft.sections: length {L!r} m: the scales tau and E I overflow the floating-point "
                         "range") from None
    scales = Scales(tau=tau, length=L, flexural_rigidity=EI)
    try:
        shaft = _stepped_shaft(parts, reference, tau, rhoA, external_damping, internal_damping)
    except ModelError as exc:
        if not str(exc).startswith("shaft.kappa_prime"):
            raise
        raise ModelError(f"shaft.sections[{reference}].outer_diameter (the reference section's): too thin for the "
                         f"shaft's length of {L!r} m (too slender: its shear stiffness kappa G A L^2/(E I) exceeds "
                         "ritzedu.limits.MAX_KAPPA_PRIME); choose a thicker section as shaft.reference") from None
    return shaft, scales, rhoA * L, L


def _stepped_shaft(parts, reference, tau, rhoA, external_damping, internal_damping):
    return Shaft.stepped(parts, reference,
                          external_damping=_si_damping("external_damping", external_damping, tau / rhoA),
                          internal_damping=_si_damping("internal_damping", internal_damping, 1.0 / tau))


def _uniform(length, diameter, youngs_modulus, density, shear_modulus, poisson_ratio, shear_coefficient,
             inner_diameter, external_damping, internal_damping):
    """(Shaft, Scales, rho A L, L) of a uniform SI shaft (Eq. 5)."""
    for key, value in (("length", length), ("diameter", diameter), ("youngs_modulus", youngs_modulus),
                       ("density", density)):
        if value is None:
            raise ModelError(f"shaft: missing required field {key!r}")
    L = positive("shaft.length", length)
    d = positive("shaft.diameter", diameter)
    di = nonnegative("shaft.inner_diameter", inner_diameter)
    if di >= d:
        raise ModelError(f"shaft.inner_diameter = {di!r}: must be smaller than shaft.diameter = {d!r}")
    E = positive("shaft.youngs_modulus", youngs_modulus)
    rho = positive("shaft.density", density)
    if (shear_modulus is None) == (poisson_ratio is None):
        raise ModelError("shaft: give exactly one of shear_modulus (Pa) or poisson_ratio")
    if shear_modulus is not None:
        G = positive("shaft.shear_modulus", shear_modulus)
        nu = E / (2.0 * G) - 1.0
    else:
        nu = finite("shaft.poisson_ratio", poisson_ratio)
        if not -1.0 < nu < 0.5:
            raise ModelError(f"shaft.poisson_ratio = {nu!r}: must lie in (-1, 0.5)")
        G = E / (2.0 * (1.0 + nu))
    if shear_coefficient is None:
        kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu)
    else:
        kappa = positive("shaft.shear_coefficient", shear_coefficient)
    try:
        A, I = section_properties(d, di)
        EI = E * I
        tau = math.sqrt(rho * A * L**4 / EI)
    except (OverflowError, ZeroDivisionError):
        raise ModelError(f"shaft: length = {L!r}, diameter = {d!r}: the scales tau and E I overflow the "
                         "floating-point range") from None
    scales = Scales(tau=tau, length=L, flexural_rigidity=EI)
    radius, kappa_prime = 2.0 * math.sqrt(I / A) / L, kappa * G * A * L**2 / EI
    if radius > limits.MAX_RADIUS:  # r = sqrt(d^2 + d_i^2)/(2 L): told as the diameter written
        top = math.sqrt(max((2.0 * limits.MAX_RADIUS * L) ** 2 - di**2, 0.0))
        raise ModelError(f"shaft.diameter = {d!r} m: beyond the limit {top:.3g} m for this shaft (about twice its "
                         f"length of {L!r} m: a shaft thicker than it is long; see ritzedu.limits.MAX_RADIUS)")
    if kappa_prime > limits.MAX_KAPPA_PRIME:  # kappa' grows as L^2: told as the length written
        raise ModelError(f"shaft.length = {L!r} m: beyond the limit "
                         f"{L * math.sqrt(limits.MAX_KAPPA_PRIME / kappa_prime):.3g} m for a shaft of diameter "
                         f"{d!r} m of this material (too slender: its shear stiffness kappa G A L^2/(E I) would "
                         "exceed ritzedu.limits.MAX_KAPPA_PRIME)")
    shaft = Shaft(kappa_prime=kappa_prime, radius=radius,
                  external_damping=_si_damping("external_damping", external_damping, tau / (rho * A)),
                  internal_damping=_si_damping("internal_damping", internal_damping, 1.0 / tau))
    return shaft, scales, rho * A * L, L


#: the shaft's dissipation keys of an SI file: (SI unit, the dimensionless limit)
_SHAFT_DAMPING = {"external_damping": ("N s/m^2", limits.MAX_EXTERNAL_DAMPING),
                  "internal_damping": ("s", limits.MAX_INTERNAL_DAMPING)}


def _si_damping(key, value, factor):
    """The dimensionless ``shaft.<key>`` (the SI ``value`` times ``factor``), checked against its
    limit in the SI unit written (not as c_E tau/(rho A) or t_r/tau, which the user never wrote)."""
    unit, top = _SHAFT_DAMPING[key]
    value = nonnegative(f"shaft.{key}", value)
    _si_at_most(f"shaft.{key}", value, top / factor, unit, f"ritzedu.limits.MAX_{key.upper()} in its units")
    return value * factor


def _with_stations(shaft, scales, mass_scale, L, disks, bearings, seals, supports, name):
    """The Rotor of ``shaft`` with its SI disks, bearings and seals converted by the scales."""
    disk_objs = []
    for i, spec in enumerate(disks):
        spec = dict(spec)
        where = f"disks[{i}]"
        _check_keys(where, spec, schema.names("disks", "SI"))
        x = _position(where, _required(where, spec, "x"), L)
        m = _si_at_most(f"{where}.mass", positive(f"{where}.mass", _required(where, spec, "mass")),
                        limits.MAX_MASS_RATIO * mass_scale, "kg", "1e6 times the shaft's mass")
        top = m * (limits.MAX_GYRATION * L) ** 2  # the largest radius of gyration: 10 shaft lengths
        ip = _si_at_most(f"{where}.polar_inertia", nonnegative(f"{where}.polar_inertia", spec.get("polar_inertia", 0.0)),
                         top, "kg m^2", "the disk's mass times (10 shaft lengths)^2")
        it = _si_at_most(f"{where}.transverse_inertia",
                         nonnegative(f"{where}.transverse_inertia", spec.get("transverse_inertia", 0.0)),
                         top, "kg m^2", "the disk's mass times (10 shaft lengths)^2")
        disk_objs.append(
            located(where, Disk, x / L, m / mass_scale, math.sqrt(ip / m) / L, math.sqrt(it / m) / L,
                spec.get("name", ""))
        )

    bearing_objs = []
    from ..bearings import resolve

    items = [("bearing", i, spec) for i, spec in enumerate(bearings)] + [("seal", i, s) for i, s in enumerate(seals)]
    for role, i, spec in items:
        where = f"{role}s[{i}]"
        if not isinstance(spec, dict):
            raise ModelError(f"{where} = {spec!r}: expected a table (x, model and the model's parameters)")
        spec = dict(spec)
        x = _position(where, _required(where, spec, "x", pop=True), L)
        model = spec.pop("model", None)
        cls = resolve(where, model)
        bname = spec.pop("name", "")
        label = f"{where} (model {model!r})"  # errors show the SI values as written
        params = cls.from_si(spec, scales, label) if cls.accepts_label() else cls.from_si(spec, scales)
        _check_si_coefficients(cls, spec, params, scales, label)
        bearing_objs.append(located(where, Bearing, x / L, model, params, bname, role))

    sup = Supports() if supports is None else _supports(supports)
    return Rotor(shaft, tuple(disk_objs), tuple(bearing_objs), sup, name, scales)


def _si_at_most(field, value, limit, unit, meaning):
    """``value`` (SI) unless beyond ``limit``: the message shows the value and limit in SI, as written."""
    if value > limit:
        see = "" if "ritzedu.limits" in meaning else "; see ritzedu.limits"
        raise ModelError(f"{field} = {value!r} {unit}: beyond the limit {limit:.3g} {unit} for this shaft "
                         f"({meaning}{see})")
    return value


def _check_si_coefficients(cls, spec, params, scales, label):
    """Every number of a bearing within limits.MAX_COEFFICIENT, told in the SI units written."""
    declared = {p.name: p for p in cls.parameters}
    for key, value in params.items():
        values = value if isinstance(value, (list, tuple)) else (value,)
        for k, v in enumerate(values):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or abs(v) <= limits.MAX_COEFFICIENT:
                continue
            written = spec.get(key, value)
            shown = written[k] if isinstance(written, (list, tuple)) else written
            at = f"{key}[{k}]" if isinstance(value, (list, tuple)) else key
            p = declared.get(key)
            factor = p.si_factor(scales) if p is not None and p.type in ("number", "array") else 1.0
            unit = f" {p.si_unit}" if p is not None and p.si_unit != "-" else ""
            raise ModelError(f"{label}: {at} = {shown!r}{unit}: beyond the limit "
                             f"{limits.MAX_COEFFICIENT / abs(factor):.3g}{unit} for this shaft "
                             "(ritzedu.limits.MAX_COEFFICIENT in its units; for a rigid support use a pinned "
                             "or clamped end)")


def _position(where, value, L):
    """A station's x in m, checked against the shaft in the user's unit (not as x/L)."""
    x = finite(f"{where}.x", value)
    if not 0.0 <= x <= L * (1.0 + 1e-12):
        raise ModelError(f"{where}.x = {x!r}: must lie on the shaft, in [0, {L!r}] m from its left end")
    return min(x, L)


def _items(key, value):
    """``value`` as a list of dicts (the disks or bearings of an SI model), or a ModelError."""
    from collections.abc import Mapping

    from .._validate import _show

    if isinstance(value, (str, bytes, Mapping)) or not hasattr(value, "__iter__"):
        raise ModelError(f"{key} = {_show(value)}: expected a list of tables ({key[:-1]} fields)")
    value = list(value)
    for i, spec in enumerate(value):
        if not isinstance(spec, Mapping):
            raise ModelError(f"{key}[{i}] = {_show(spec)}: expected a table of {key[:-1]} fields")
    return value


def _required(where, spec, key, pop=False):
    if key not in spec:
        raise ModelError(f"{where}: missing required field {key!r}")
    return spec.pop(key) if pop else spec[key]


def _check_keys(where, spec, allowed):
    for key in spec:
        if key not in allowed:
            raise ModelError(f"{where}: unknown field {key!r}; expected {', '.join(sorted(allowed))}")


def _supports(value):
    if isinstance(value, Supports):
        return value
    if isinstance(value, str):
        return Supports(value, value)
    if isinstance(value, dict):
        return Supports(value.get("left", "free"), value.get("right", "free"))
    raise ModelError(f"supports = {value!r}: expected a name or {{'left': ..., 'right': ...}}")
