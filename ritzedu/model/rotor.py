"""The rotor model: shaft, disks, bearings, end supports and scales (theory: docs/theory/scaling.md).

Everything is dimensionless (theory: docs/theory/scaling.md): positions x = X/L in [0, 1], the
shaft radius r scaled by L, disk masses scaled by rho A L, radii of gyration by
L, bearing stiffness by EI/L^3 and damping by tau EI/L^3, time by
tau = sqrt(rho A L^4 / (E I)), spin speed Omega by 1/tau. :class:`Scales` keeps
the dimensional scales, when known, so results can also be reported in rad/s,
Hz and rpm.

All classes are frozen dataclasses validated on construction: a bad value
raises :class:`~ritzedu.errors.ModelError` naming the field. Every number has a
documented range (:mod:`ritzedu.limits`); names are one line of printable text.
Models are immutable and hashable: bearing parameters are a read-only mapping
(:class:`~ritzedu.model.frozen.FrozenDict`); change a model by building a copy
(:meth:`Rotor.replace`, :meth:`Rotor.with_bearing`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from .. import limits
from .._validate import _show, limit_text, nonnegative, positive, unit_interval
from .._validate import name as _name
from ..errors import ModelError, UsageError
from .frozen import FrozenDict
from .sections import Section, ShaftProperties, section_polynomials

__all__ = ["Shaft", "Disk", "Bearing", "EndSupport", "Supports", "Scales", "Rotor", "END_CONDITIONS", "ROLES",
           "located", "places"]

END_CONDITIONS = ("free", "pinned", "clamped", "guided")
#: what a :class:`Bearing` is in its model file: a ``[[bearings]]`` or a ``[[seals]]`` table
ROLES = ("bearing", "seal")


@dataclass(frozen=True)
class Shaft:
    """Timoshenko shaft on [0, 1], uniform or made of sections, with an optional dissipation model
    (theory: docs/theory/energies.md, docs/theory/sections.md).

    A uniform shaft is given by ``kappa_prime`` and ``radius``. A shaft of sections (stepped,
    tapered, hollow, layered) is built with :meth:`stepped`: ``sections`` is then the tuple of
    :class:`~ritzedu.model.sections.Section` s, ``reference`` the index of the section whose base
    layer sets the scales, and ``kappa_prime`` and ``radius`` are that reference section's;
    :meth:`properties` gives mass, rotary inertia, bending and shear stiffness along the shaft.

    Parameters
    ----------
    kappa_prime : float
        kappa G A L^2 / (E I) (Eq. 5), the dimensionless shear stiffness;
        0 < kappa_prime <= limits.MAX_KAPPA_PRIME (1e12).
    radius : float
        r, the cross-section radius of gyration scaled so that rotary inertia per
        length is r^2/4 and polar inertia r^2/2 (for a solid circle, r = radius/L);
        0 < r <= limits.MAX_RADIUS (1).
    external_damping : float, default 0
        c_e >= 0, viscous damping per unit length on the shaft's
        translations in the fixed frame (e.g. a surrounding fluid): the force per
        length is -c_e (v_t, w_t). Scaled: c_e = c_E tau / (rho A), c_E in N s/m^2.
        Adds c_e Int psi psi^T to the v and w blocks of C. At most
        limits.MAX_EXTERNAL_DAMPING (1e6).
    internal_damping : float, default 0
        eta >= 0, the retardation time of a Kelvin-Voigt shaft material
        (stress = E (strain + eta strain_t), G likewise) scaled by tau. The damping
        acts on the strain rate seen in the rotating shaft; in the fixed frame it adds
        eta K_shaft to C and the circulatory, skew-symmetric Omega K_circ1 to K, which
        destabilises forward whirl above a critical speed (see
        ``ritzedu.assembly.dissipation``). At most limits.MAX_INTERNAL_DAMPING (10).
    sections : tuple of Section, default ()
        The sections, empty for a uniform shaft (build a stepped one with :meth:`stepped`).
    reference : int, default 0
        The reference section's 0-based index (0 for a uniform shaft).

    Raises
    ------
    ModelError
        A value out of its range, naming the field (``shaft.radius = -1: ...``).

    See Also
    --------
    Rotor, ritzedu.Section, ritzedu.Layer

    Examples
    --------
    >>> import ritzedu as rz
    >>> shaft = rz.Shaft(kappa_prime=100.0, radius=0.05)
    >>> shaft.is_stepped, shaft.damped, f"{shaft.properties(0.5).rotary:.6f}"  # r^2/4
    (False, False, '0.000625')
    >>> rz.Shaft(kappa_prime=100.0, radius=-0.05)
    Traceback (most recent call last):
    ...
    ritzedu.errors.ModelError: shaft.radius = -0.05: ...
    """

    kappa_prime: float
    radius: float
    external_damping: float = 0.0
    internal_damping: float = 0.0
    sections: tuple = ()
    reference: int = 0

    def __post_init__(self):
        object.__setattr__(self, "kappa_prime", positive("shaft.kappa_prime", self.kappa_prime,
                                                         maximum=limits.MAX_KAPPA_PRIME))
        object.__setattr__(self, "radius", positive("shaft.radius", self.radius, maximum=limits.MAX_RADIUS))
        for name, top in (("external_damping", limits.MAX_EXTERNAL_DAMPING),
                          ("internal_damping", limits.MAX_INTERNAL_DAMPING)):
            object.__setattr__(self, name, nonnegative(f"shaft.{name}", getattr(self, name), maximum=top))
        if self.sections or self.reference:
            self._check_sections()

    # -- sections (theory: docs/theory/sections.md) ----------------------------------------
    @classmethod
    def stepped(cls, sections, reference: int = 0, external_damping: float = 0.0,
                internal_damping: float = 0.0) -> "Shaft":
        """A shaft made of :class:`~ritzedu.model.sections.Section` s (consecutive from x = 0, lengths
        adding up to 1). ``kappa_prime`` and ``radius`` are those of the reference section's base
        layer at its left end (``reference``: a 0-based section index), whose material is the
        reference material (youngs = density = 1).

        Parameters
        ----------
        sections : sequence of Section
            The sections from x = 0 to x = 1, consecutive, lengths (dimensionless) adding
            up to 1.
        reference : int, default 0
            0-based index of the reference section, 0 <= ``reference`` < len(sections).
        external_damping, internal_damping : float, default 0
            Viscous external and internal (rotating) damping coefficients, dimensionless,
            >= 0.

        Returns
        -------
        Shaft
            The stepped shaft.

        Raises
        ------
        ModelError
            Sections that do not tile [0, 1], or ``reference`` out of range.

        See Also
        --------
        ritzedu.model.sections.Section, ritzedu.model.sections.Layer
        """
        sections = _checked_sections(sections)
        reference = _reference_index(reference, len(sections))
        polys, (a_ref, i_ref) = section_polynomials(sections, reference)
        kappa = float(polys[reference, 3, 0])
        return cls(kappa_prime=kappa, radius=2.0 * math.sqrt(i_ref / a_ref), external_damping=external_damping,
                   internal_damping=internal_damping, sections=sections, reference=reference)

    def _check_sections(self):
        sections = _checked_sections(self.sections)
        reference = _reference_index(self.reference, len(sections))
        base = sections[reference].layers[0]
        if abs(base.youngs - 1.0) > 1e-12 or abs(base.density - 1.0) > 1e-12:
            raise ModelError(f"shaft.sections[{reference}].layers[0]: youngs = {base.youngs!r}, density = "
                             f"{base.density!r}: the reference section's base layer is the reference material "
                             "(both 1); choose another shaft.reference or rescale the ratios")
        polys, (a_ref, i_ref) = section_polynomials(sections, reference)
        for key, value in (("kappa_prime", float(polys[reference, 3, 0])),
                           ("radius", 2.0 * math.sqrt(i_ref / a_ref))):
            if not math.isclose(getattr(self, key), value, rel_tol=1e-9):
                raise ModelError(f"shaft.{key} = {getattr(self, key)!r}: a stepped shaft's {key} is its reference "
                                 f"section's ({value!r}, sections[{reference}]); build it with Shaft.stepped")
        object.__setattr__(self, "sections", sections)
        object.__setattr__(self, "reference", reference)
        object.__setattr__(self, "_polys", polys)
        edges = np.concatenate(([0.0], np.cumsum([s.length for s in sections])))
        edges[-1] = 1.0
        object.__setattr__(self, "_edges", edges)

    @property
    def is_stepped(self) -> bool:
        """True when the shaft is given as sections (a uniform shaft has none)."""
        return bool(self.sections)

    @property
    def breaks(self) -> tuple:
        """Interior section boundaries x/L where the properties change (empty when uniform): two
        neighbouring sections with the same properties make no break."""
        if not self.sections:
            return ()
        polys = self._polys
        return tuple(float(x) for i, x in enumerate(self._edges[1:-1])
                     if not np.array_equal(polys[i], polys[i + 1]))

    @property
    def property_degree(self) -> int:
        """Polynomial degree in x of the properties within a section: 0 (constant) or up to 4 (taper)."""
        return 4 if any(s.tapered for s in self.sections) else 0

    def properties(self, x) -> ShaftProperties:
        """Mass, rotary inertia, bending and shear stiffness along the shaft at ``x`` (module
        ``ritzedu.model.sections``): floats (1, r^2/4, 1, kappa') for a uniform shaft, else
        arrays shaped like ``x``. A point on a boundary takes the section to its right (the last
        section at x = 1); the assembly only asks at interior Gauss points.

        Parameters
        ----------
        x : float or array_like of float
            Stations x/L in [0, 1].

        Returns
        -------
        ShaftProperties
            Mass, rotary inertia, bending and shear stiffness per unit length, dimensionless
            (relative to the reference section).
        """
        if not self.sections:
            return ShaftProperties(1.0, 0.25 * self.radius * self.radius, 1.0, self.kappa_prime)
        x = np.asarray(x, dtype=float)
        edges = self._edges
        idx = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, len(self.sections) - 1)
        t = (x - edges[idx]) / (edges[idx + 1] - edges[idx])
        c = self._polys[idx]  # x.shape + (4, 5)
        powers = t[..., None] ** np.arange(5)  # x.shape + (5,)
        values = np.einsum("...pk,...k->p...", c, powers)
        return ShaftProperties(*values)

    @property
    def damped(self) -> bool:
        """True when either shaft dissipation coefficient is nonzero."""
        return bool(self.external_damping or self.internal_damping)


def _checked_sections(sections):
    """``sections`` as a tuple of Sections whose lengths add up to 1 (ModelError naming the index)."""
    if isinstance(sections, (str, bytes, Mapping)) or not hasattr(sections, "__iter__"):
        raise ModelError(f"shaft.sections = {_show(sections)}: expected a sequence of Sections")
    sections = tuple(sections)
    if not sections:
        raise ModelError("shaft.sections: empty; a stepped shaft needs at least one section")
    if len(sections) > limits.MAX_STATIONS:
        raise ModelError(f"shaft.sections: {len(sections)} sections, beyond the limit of {limits.MAX_STATIONS}")
    for i, s in enumerate(sections):
        if not isinstance(s, Section):
            raise ModelError(f"shaft.sections[{i}] = {_show(s)}: expected a Section")
    total = math.fsum(s.length for s in sections)
    if abs(total - 1.0) > 1e-9:
        raise ModelError(f"shaft.sections: the lengths add up to {total!r} of the shaft, not 1 (sections are "
                         "consecutive from x = 0 and must cover the shaft exactly, without gaps or overlaps)")
    return sections


def _reference_index(reference, count):
    if isinstance(reference, bool) or not isinstance(reference, int) or not 0 <= reference < count:
        raise ModelError(f"shaft.reference = {_show(reference)}: expected a section index from 0 to {count - 1}")
    return reference


@dataclass(frozen=True)
class Disk:
    """Rigid disk at x in [0, 1]: mass ratio mu = m/(rho A L) (0 < mu <= limits.MAX_MASS_RATIO,
    1e6), polar (r_L) and transverse (r_T) radii of gyration scaled by L (Eq. 3; 0 to
    limits.MAX_GYRATION, 10); ``name``: printable text (limits.MAX_NAME_LENGTH characters).

    Theory: docs/theory/energies.md (the disk's kinetic energy) and docs/theory/matrices.md.

    Parameters
    ----------
    x : float
        Position x/L, 0 to 1.
    mass_ratio : float
        mu = m/(rho A L), 0 < mu <= 1e6.
    polar_gyration : float, default 0
        r_L, the polar radius of gyration scaled by L, 0 to 10.
    transverse_gyration : float, default 0
        r_T, the transverse radius of gyration scaled by L, 0 to 10.
    name : str, default ""
        One line of printable text.

    Raises
    ------
    ModelError
        x outside [0, 1], mass_ratio <= 0 or above 1e6, or a gyration radius out of
        [0, 10]; the message names the field (``disk.x = 1.5: ...``).

    See Also
    --------
    Rotor, ritzedu.Unbalance.on_disk

    Examples
    --------
    >>> import ritzedu as rz
    >>> rz.Disk(x=1.0, mass_ratio=0.4775, polar_gyration=0.07303, transverse_gyration=0.05164)
    Disk(x=1.0, mass_ratio=0.4775, polar_gyration=0.07303, transverse_gyration=0.05164, name='')
    """

    x: float
    mass_ratio: float
    polar_gyration: float = 0.0
    transverse_gyration: float = 0.0
    name: str = ""

    def __post_init__(self):
        self._check("disk")

    def _check(self, where):
        object.__setattr__(self, "x", unit_interval(f"{where}.x", self.x))
        object.__setattr__(self, "mass_ratio", positive(f"{where}.mass_ratio", self.mass_ratio,
                                                        maximum=limits.MAX_MASS_RATIO))
        for key in ("polar_gyration", "transverse_gyration"):
            object.__setattr__(self, key, nonnegative(f"{where}.{key}", getattr(self, key),
                                                      maximum=limits.MAX_GYRATION))
        _name(f"{where}.name", self.name)


@dataclass(frozen=True)
class Bearing:
    """Bearing at x with a registered model name and its dimensionless parameters.

    ``params`` are completed with the model's defaults and checked on
    construction, and kept as a read-only mapping; every number in them is at most
    limits.MAX_COEFFICIENT (1e20) in magnitude (a rigid support is an end condition,
    not a huge bearing). :meth:`model_instance` gives the :class:`BearingModel`.
    ``name``: printable text (limits.MAX_NAME_LENGTH characters). ``role``: ``"bearing"``
    or ``"seal"`` (a model file's ``[[seals]]``; the analyses treat both alike, a seal is a
    bearing model at a station, often with an added mass), kept in ``Rotor.bearings``.

    Theory: docs/theory/energies.md (the bearing's virtual work) and docs/theory/matrices.md.

    Parameters
    ----------
    x : float
        The station x/L in [0, 1] where the bearing acts on the shaft.
    model : str
        A registered bearing model name (``"linear"``, ``"isotropic"``, ``"tabulated"``, ...;
        see ``ritzedu.registry.bearings``).
    params : dict, default {}
        The model's parameters, dimensionless (stiffness by EI/L^3, damping by tau EI/L^3);
        missing ones take the model's defaults.
    name : str, default ""
        One line of printable text.
    role : str, default "bearing"
        ``"bearing"`` or ``"seal"``.

    Raises
    ------
    ModelError
        An unknown model, a parameter the model refuses, or a value beyond its limit.

    See Also
    --------
    ritzedu.BearingModel : the model behind a name.

    Examples
    --------
    >>> import ritzedu as rz
    >>> bearing = rz.Bearing(0.0, "linear", {"kyy": 407.4, "kzz": 651.9})
    >>> bearing.params["kzz"], bearing.params["cyy"]
    (651.9, 0.0)
    >>> bearing.model_instance().coefficients(0.0)[0]
    array([[407.4,   0. ],
           [  0. , 651.9]])
    """

    x: float
    model: str = None  # required: a registered name (checked below), never silently "linear"
    params: dict = field(default_factory=dict)
    name: str = ""
    role: str = "bearing"

    def __post_init__(self):
        self._check("bearing")

    def _check(self, where):
        from ..bearings import resolve

        if self.role not in ROLES:
            raise ModelError(f"{where}.role = {_show(self.role)}: expected one of {', '.join(map(repr, ROLES))}")
        object.__setattr__(self, "x", unit_interval(f"{where}.x", self.x))
        _name(f"{where}.name", self.name)
        if not isinstance(self.params, Mapping):
            raise ModelError(f"{where}.params = {_show(self.params)}: expected a mapping of parameter names "
                             "to values")
        cls = resolve(where, self.model)
        label = f"{where} (model {self.model!r})"
        try:
            params = cls.validate(dict(self.params), label)
        except (ModelError, UsageError):
            raise
        except Exception as exc:  # noqa: BLE001 - a plugin's validate: told as the plugin's
            raise ModelError(f"{label}: the model's validate raised {type(exc).__name__}: {exc} "
                             f"(plugin {cls.__module__}:{cls.__qualname__})") from exc
        for key, value in params.items():
            for i, v in enumerate(value if isinstance(value, tuple) else (value,)):
                if isinstance(v, (int, float)) and not isinstance(v, bool) and abs(v) > limits.MAX_COEFFICIENT:
                    at = f"{key}[{i}]" if isinstance(value, tuple) else key
                    raise ModelError(f"{label}: {at} = {v!r}: beyond the limit {limit_text(limits.MAX_COEFFICIENT)} "
                                     "(see ritzedu.limits; for a rigid support use a pinned or clamped end)")
        object.__setattr__(self, "params", FrozenDict(params))

    def model_class(self):
        """The registered :class:`~ritzedu.bearings.BearingModel` subclass named by ``model``.

        Returns
        -------
        type
            The :class:`~ritzedu.bearings.BearingModel` subclass.

        Raises
        ------
        RegistryError
            No bearing model of that name is registered.
        """
        from ..registry import bearings

        return bearings.get(self.model)

    def model_instance(self, label=None):
        """The :class:`~ritzedu.bearings.BearingModel` for this bearing (``label`` names it in
        errors, e.g. ``"seals[0] 'inlet' (model 'tabulated')"``; default: the bearing's name), behind
        ``Checked``: whatever the model raises or returns that is not
        a real, finite (2, 2) array is an :class:`~ritzedu.errors.AnalysisError` naming it.

        Parameters
        ----------
        label : str, optional
            How errors name the bearing (default: the bearing's name).

        Returns
        -------
        BearingModel
            The checked model instance.

        Raises
        ------
        ModelError
            The bearing's parameters are rejected by the model.
        RegistryError
            No bearing model of that name is registered.
        """
        from ..bearings.checked import checked_instance

        return checked_instance(self.model_class(), label or self.name or None, self.params)


@dataclass(frozen=True)
class EndSupport:
    """Geometric end condition at one end, per plane (y: v, alpha; z: w, beta).

    Theory: docs/theory/ritz_series.md (the geometric end conditions the basis must meet).

    Parameters
    ----------
    y, z : str, default "free"
        The condition in each plane: ``"free"``, ``"pinned"`` (no displacement),
        ``"clamped"`` (no displacement, no rotation) or ``"guided"`` (no rotation).

    Raises
    ------
    ModelError
        Another name.

    See Also
    --------
    Supports : both ends.

    Examples
    --------
    >>> import ritzedu as rz
    >>> rz.EndSupport.both("pinned")
    EndSupport(y='pinned', z='pinned')
    """

    y: str = "free"
    z: str = "free"

    def __post_init__(self):
        for plane in ("y", "z"):
            value = getattr(self, plane)
            if value not in END_CONDITIONS:
                raise ModelError(
                    f"supports.{plane} = {value!r}: expected one of {', '.join(END_CONDITIONS)}"
                )

    @classmethod
    def both(cls, condition: str) -> "EndSupport":
        """The same ``condition`` (an end condition name) in both planes.

        Parameters
        ----------
        condition : {"free", "pinned", "clamped", "guided"}
            The end condition.

        Returns
        -------
        EndSupport
            ``EndSupport(condition, condition)``.

        Raises
        ------
        ModelError
            ``condition`` is not an end condition name.
        """
        return cls(condition, condition)


@dataclass(frozen=True)
class Supports:
    """End conditions at x = 0 (left) and x = 1 (right); free by default.

    Parameters
    ----------
    left, right : EndSupport, str or dict, default free
        Each end's condition: an :class:`EndSupport`, one name for both planes
        (``"pinned"``) or a ``{"y": ..., "z": ...}`` table.

    Raises
    ------
    ModelError
        An unknown condition or plane, naming the end.

    See Also
    --------
    EndSupport : one end.

    Examples
    --------
    >>> import ritzedu as rz
    >>> rz.Supports("pinned", {"z": "clamped"}).plane("z")
    ('pinned', 'clamped')
    """

    left: EndSupport = field(default_factory=EndSupport)
    right: EndSupport = field(default_factory=EndSupport)

    def __post_init__(self):
        for side in ("left", "right"):
            value = getattr(self, side)
            if isinstance(value, str):
                object.__setattr__(self, side, _end_support(f"supports.{side}", value))
            elif isinstance(value, dict):
                object.__setattr__(self, side, _end_support(f"supports.{side}", value))
            elif not isinstance(value, EndSupport):
                raise ModelError(f"supports.{side} = {value!r}: expected an end condition name or EndSupport")

    def plane(self, plane: str) -> tuple[str, str]:
        """``(left, right)`` end conditions of plane ``"y"`` or ``"z"``.

        Parameters
        ----------
        plane : {"y", "z"}
            The plane (y: v and alpha; z: w and beta).

        Returns
        -------
        tuple of str
            The end conditions at x = 0 and x = 1.

        Raises
        ------
        UsageError
            ``plane`` is not ``"y"`` or ``"z"``.
        """
        from .._validate import one_of

        one_of("plane", plane, ("y", "z"))
        return getattr(self.left, plane), getattr(self.right, plane)


def _scale(field_name, value):
    low, high = limits.SCALE_RANGE
    value = positive(field_name, value, maximum=high)
    if value < low:
        raise ModelError(f"{field_name} = {value!r}: below the limit {limit_text(low)} (see ritzedu.limits)")
    return value


def _end_support(field_name, value):
    if isinstance(value, EndSupport):
        return value
    if isinstance(value, str):
        if value not in END_CONDITIONS:
            raise ModelError(f"{field_name} = {value!r}: expected one of {', '.join(END_CONDITIONS)}")
        return EndSupport.both(value)
    if isinstance(value, dict):
        unknown = set(value) - {"y", "z"}
        if unknown:
            raise ModelError(f"{field_name}: unknown plane {sorted(unknown)[0]!r}; expected 'y' and/or 'z'")
        try:
            return EndSupport(value.get("y", "free"), value.get("z", "free"))
        except ModelError as exc:
            raise ModelError(str(exc).replace("supports.", f"{field_name}.", 1)) from None
    raise ModelError(f"{field_name} = {value!r}: expected an end condition name or a {{y, z}} table")


@dataclass(frozen=True)
class Scales:
    """Dimensional scales: tau = sqrt(rho A L^4/(E I)) in s; length L in m and
    flexural rigidity E I in N m^2 when known (needed to convert forces and
    displacements; speeds need tau only). Each lies in limits.SCALE_RANGE (1e-100 to 1e100).

    Theory: docs/theory/scaling.md, Eq. (1.1): Omega = omega tau.

    Parameters
    ----------
    tau : float
        The time scale sqrt(rho A L^4/(E I)), in s.
    length : float, optional
        L, in m.
    flexural_rigidity : float, optional
        E I, in N m^2.

    Raises
    ------
    ModelError
        A value out of limits.SCALE_RANGE.

    See Also
    --------
    ritzedu.rpm, ritzedu.hz, ritzedu.rad_per_s : speeds given in units.

    Examples
    --------
    >>> import ritzedu as rz
    >>> scales = rz.Scales(tau=0.0016)
    >>> f"{scales.rad_per_s(4.0):.1f}", f"{scales.hz(4.0):.2f}", f"{scales.rpm(4.0):.0f}"
    ('2500.0', '397.89', '23873')
    """

    tau: float
    length: float | None = None
    flexural_rigidity: float | None = None

    def __post_init__(self):
        for name in ("tau", "length", "flexural_rigidity"):
            value = getattr(self, name)
            if value is not None or name == "tau":
                object.__setattr__(self, name, _scale(f"scales.{name}", value))

    def rad_per_s(self, omega):
        """Dimensionless speed or frequency -> rad/s: omega / tau.

        Parameters
        ----------
        omega : float or ndarray
            Dimensionless speed or frequency.

        Returns
        -------
        float or ndarray
            The same in rad/s.
        """
        return omega / self.tau

    def hz(self, omega):
        """Dimensionless speed or frequency -> Hz: omega / (2 pi tau); ``omega`` and the
        result as in :meth:`rad_per_s` (float or array).

        Parameters
        ----------
        omega : float or ndarray
            Dimensionless speed or frequency.

        Returns
        -------
        float or ndarray
            The same in Hz.

        See Also
        --------
        rad_per_s
        """
        return omega / (2.0 * math.pi * self.tau)

    def rpm(self, omega):
        """Dimensionless speed or frequency -> revolutions per minute: 60 omega / (2 pi tau);
        ``omega`` and the result as in :meth:`rad_per_s` (float or array).

        Parameters
        ----------
        omega : float or ndarray
            Dimensionless speed or frequency.

        Returns
        -------
        float or ndarray
            The same in rev/min.

        See Also
        --------
        rad_per_s
        """
        return omega * 60.0 / (2.0 * math.pi * self.tau)


@dataclass(frozen=True)
class Rotor:
    """A shaft with disks and bearings, the seed paper's system (theory: docs/theory/scaling.md, docs/theory/energies.md).

    Use :meth:`from_si` to build one from SI quantities; :func:`ritzedu.load`
    reads a TOML file or a built-in example by name. Dimensionless throughout (module
    docstring); :meth:`plot` draws it.

    Parameters
    ----------
    shaft : Shaft
        The shaft on [0, 1].
    disks : sequence of Disk, default ()
        Rigid disks.
    bearings : sequence of Bearing, default ()
        Bearings and seals; disks and bearings together at most limits.MAX_STATIONS.
    supports : Supports, str or dict, default free-free
        Geometric end conditions (a name or table applies to both ends).
    name : str, default "rotor"
        One line of printable text.
    scales : Scales, optional
        The dimensional scales, when known (SI results).

    Raises
    ------
    ModelError
        A part of the wrong kind or a value out of its range, naming the field.

    See Also
    --------
    ritzedu.load : a rotor from a model file or an example.
    ritzedu.assemble : its Ritz matrices.

    Examples
    --------
    >>> import ritzedu as rz
    >>> rotor = rz.Rotor(rz.Shaft(kappa_prime=2738.0, radius=0.02499),
    ...                  disks=[rz.Disk(1.0, 0.4775, 0.07303, 0.05164)],
    ...                  bearings=[rz.Bearing(0.0, "isotropic", {"k": 400.0}),
    ...                            rz.Bearing(0.5, "isotropic", {"k": 400.0})])
    >>> rotor.stations, rotor.supports.plane("y")
    ((0.0, 0.5, 1.0), ('free', 'free'))
    >>> stiffer = rotor.with_bearing(0, k=800.0)
    >>> stiffer.bearings[0].params["k"], rotor.bearings[0].params["k"]
    (800.0, 400.0)
    """

    shaft: Shaft
    disks: tuple = ()
    bearings: tuple = ()
    supports: Supports = field(default_factory=Supports)
    name: str = "rotor"
    scales: Scales | None = None

    def __post_init__(self):
        if not isinstance(self.shaft, Shaft):
            raise ModelError(f"shaft = {self.shaft!r}: expected a Shaft(kappa_prime, radius)")
        for key in ("disks", "bearings"):
            value = getattr(self, key)
            if isinstance(value, (str, bytes, Mapping)) or not hasattr(value, "__iter__"):
                raise ModelError(f"{key} = {_show(value)}: expected a sequence of {key[:-1].capitalize()}s")
            object.__setattr__(self, key, tuple(value))
        if len(self.disks) + len(self.bearings) > limits.MAX_STATIONS:
            raise ModelError(f"disks and bearings: {len(self.disks)} disks and {len(self.bearings)} bearings, "
                             f"beyond the limit of {limits.MAX_STATIONS} together (see ritzedu.limits.MAX_STATIONS)")
        for i, d in enumerate(self.disks):
            if not isinstance(d, Disk):
                raise ModelError(f"disks[{i}] = {d!r}: expected a Disk")
        for i, b in enumerate(self.bearings):
            if not isinstance(b, Bearing):
                raise ModelError(f"bearings[{i}] = {b!r}: expected a Bearing")
        if isinstance(self.supports, (str, dict)):
            object.__setattr__(self, "supports", Supports(self.supports, self.supports))
        if not isinstance(self.supports, Supports):
            raise ModelError(f"supports = {self.supports!r}: expected Supports(left, right)")
        if self.scales is not None and not isinstance(self.scales, Scales):
            raise ModelError(f"scales = {self.scales!r}: expected Scales(tau, length, flexural_rigidity)")
        _name("name", self.name)

    # convenience -------------------------------------------------------------
    def replace(self, **changes) -> "Rotor":
        """A copy with some fields changed (``dataclasses.replace``).

        Parameters
        ----------
        **changes
            New values of fields (``name="rig"``, ``disks=(...)``), checked like the constructor's.

        Returns
        -------
        Rotor
            A new rotor with ``changes`` applied, validated as a whole (this one is unchanged).

        Raises
        ------
        UsageError
            A keyword that is not a field (the message lists the fields).
        """
        from dataclasses import fields

        from .._validate import check_keywords

        check_keywords(changes, [f.name for f in fields(self)])
        return replace(self, **changes)

    def with_bearing(self, index: int, **params) -> "Rotor":
        """A copy with bearing ``index``'s (0-based) parameters updated.

        Parameters
        ----------
        index : int
            0-based bearing index.
        **params
            New values of the bearing model's parameters (dimensionless).

        Returns
        -------
        Rotor
            The copy; this rotor is unchanged.

        Raises
        ------
        UsageError
            ``index`` out of range.
        ModelError
            A parameter the model refuses.
        """
        from .._validate import index as checked

        index = checked(index, len(self.bearings), "index", "bearings")
        bearings = list(self.bearings)
        old = bearings[index]
        bearings[index] = Bearing(old.x, old.model, {**old.params, **params}, old.name, old.role)
        return replace(self, bearings=tuple(bearings))

    def plot(self, ax=None, **kwargs):
        """Draw the rotor (shaft outline, disks, bearings): :func:`ritzedu.plotting.rotor.plot_rotor`.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on (default: a new figure).
        **kwargs
            Passed to :func:`~ritzedu.plotting.rotor.plot_rotor`.

        Returns
        -------
        matplotlib.axes.Axes
            The axes drawn on.
        """
        from ..plotting.rotor import plot_rotor

        return plot_rotor(self, ax=ax, **kwargs)

    @property
    def stations(self) -> tuple:
        """Sorted distinct axial positions of disks and bearings."""
        return tuple(sorted({d.x for d in self.disks} | {b.x for b in self.bearings}))

    @property
    def speed_dependent(self) -> bool:
        """True when any bearing's coefficients depend on the spin speed."""
        return any(b.model_class().speed_dependent for b in self.bearings)

    @classmethod
    def from_si(cls, **kwargs) -> "Rotor":
        """Build a rotor from SI quantities; see ``ritzedu.model.si.rotor_from_si``.

        Parameters
        ----------
        **kwargs
            The keyword arguments of ``ritzedu.model.si.rotor_from_si``, in SI units:
            ``length`` and ``diameter`` (m), ``youngs_modulus`` (Pa), ``density`` (kg/m^3),
            ``shear_modulus`` (Pa) or ``poisson_ratio``, ``disks``, ``bearings``, ``seals``,
            ``supports``, ``name``, ...

        Returns
        -------
        Rotor
            The dimensionless rotor, its :class:`Scales` set.

        Raises
        ------
        ModelError
            A missing or invalid SI input, named.

        See Also
        --------
        ritzedu.load : the same from a model file.
        """
        from .si import rotor_from_si

        return rotor_from_si(**kwargs)


def places(bearings) -> list[str]:
    """Where each of ``bearings`` (a ``Rotor.bearings``) is written in a model file:
    ``"bearings[j]"`` or ``"seals[j]"``, counted per role, for error messages."""
    count = {role: 0 for role in ROLES}
    out = []
    for b in bearings:
        out.append(f"{b.role}s[{count[b.role]}]")
        count[b.role] += 1
    return out


def located(where: str, cls, *args, **kwargs):
    """``cls(*args, **kwargs)``, with a :class:`ModelError` re-worded to name the item's place, e.g. a
    "disk.x = 1.5: ..." raised for the second disk of a file becomes "disks[1].x = 1.5: ..."."""
    try:
        return cls(*args, **kwargs)
    except ModelError as exc:
        msg = str(exc)
        prefix = cls.__name__.lower()
        raise ModelError(msg.replace(prefix, where, 1) if msg.startswith(prefix) else f"{where}: {msg}") from None
