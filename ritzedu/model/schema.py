"""The model-file schema: every TOML key, in both forms, declared once.

The TOML loader (``ritzedu.model.io``) and the SI constructor (``ritzedu.model.si``) take
their lists of allowed keys from here, and the documentation's model-file reference is generated
from it, so the three cannot disagree (``tests/test_docs_schema.py`` checks that every key
declared here is accepted and every key the loader accepts is declared).

A file is either *dimensionless* (the default) or ``units = "SI"``. Dimensionless values use the
scales of the theory (theory: docs/theory/scaling.md): x = X/L, time by
tau = sqrt(rho A L^4/(E I)), stiffness by EI/L^3, damping by tau EI/L^3, masses by rho A L,
lengths by L. Bearing parameters are declared by each bearing model
(:class:`ritzedu.bearings.Parameter`); :func:`bearing_parameters` lists them from the registry.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Key", "REQUIRED", "FORMS", "TABLES", "KEYS", "keys", "names", "bearing_parameters"]

FORMS = ("dimensionless", "SI")


class _Required:
    def __repr__(self):
        return "REQUIRED"


#: the default of a key that must be given
REQUIRED = _Required()


@dataclass(frozen=True)
class Key:
    """One key of a model file.

    Attributes
    ----------
    table : str
        Where it lives: ``"top"``, ``"shaft"``, ``"supports"``, ``"scales"``, ``"disks"``
        (each ``[[disks]]`` table), ``"bearings"`` (each ``[[bearings]]`` table) or ``"seals"``
        (each ``[[seals]]`` table, the same keys).
    name : str
        The TOML key.
    meaning : str
        What it is, in a sentence.
    unit : str
        Its unit (``"-"`` for a pure number or a text).
    default : object
        The value when it is left out; :data:`REQUIRED` when it must be given.
    allowed : str
        Allowed values or range, as text.
    forms : tuple of str
        The file forms that accept it (``FORMS``).
    """

    table: str
    name: str
    meaning: str
    unit: str = "-"
    default: object = REQUIRED
    allowed: str = ""
    forms: tuple = FORMS


_D, _SI = ("dimensionless",), ("SI",)
_END = '"free", "pinned", "clamped", "guided", or per plane {y = ..., z = ...}'

#: (table, description) in the order a file is written
TABLES = (
    ("top", "top level of the file"),
    ("shaft", "[shaft]: the Timoshenko shaft, uniform or made of [[shaft.sections]]"),
    ("supports", "[supports]: geometric end conditions of the shaft"),
    ("scales", "[scales]: the dimensional scales, to report results in s, rad/s and rpm"),
    ("sections", "[[shaft.sections]]: a shaft of sections, consecutive from x = 0 (instead of the uniform "
                 "shaft's keys); each table is one section and its base layer"),
    ("layers", "[[shaft.sections.layers]]: sleeves over a section (further concentric layers whose stiffness "
               "and inertia add)"),
    ("materials", "[materials.NAME]: named materials that SI sections and layers refer to"),
    ("disks", "[[disks]]: one table per rigid disk"),
    ("bearings", "[[bearings]]: one table per bearing; further keys are the model's parameters"),
    ("seals", "[[seals]]: one table per seal, with exactly the keys of [[bearings]] (a seal is a bearing "
     "model at a station, often a tabulated one with added masses); loaded after the bearings"),
)

KEYS = (
    # top level
    Key("top", "name", "name of the model, shown in results", default="rotor", allowed="text"),
    Key("top", "units", "which form the file is in", default="dimensionless",
        allowed='"dimensionless" or "SI"'),
    Key("top", "shaft", "the shaft table", allowed="a table [shaft]"),
    Key("top", "supports", "the end-conditions table", default="both ends free",
        allowed="a table [supports]"),
    Key("top", "scales", "the scales table (an SI file derives its scales from [shaft])",
        default="none (results dimensionless only)", allowed="a table [scales]", forms=_D),
    Key("top", "materials", "named materials for the sections", default="none",
        allowed="a table of [materials.NAME] tables", forms=_SI),
    Key("top", "disks", "the disks", default="none", allowed="an array of tables [[disks]]"),
    Key("top", "bearings", "the bearings", default="none", allowed="an array of tables [[bearings]]"),
    Key("top", "seals", "the seals (annular seals, dampers: bearing models marked as seals)", default="none",
        allowed="an array of tables [[seals]]"),
    # shaft, dimensionless
    Key("shaft", "kappa_prime", "shear stiffness kappa' = kappa G A L^2/(E I) (Eq. 5)", allowed="> 0",
        forms=_D),
    Key("shaft", "radius", "r: rotary inertia r^2/4 and polar inertia r^2/2 per unit length "
        "(a solid circle: its radius / L)", allowed="> 0", forms=_D),
    Key("shaft", "external_damping", "viscous damping c_e = c_E tau/(rho A) on v_t, w_t per unit length",
        default=0.0, allowed=">= 0", forms=_D),
    Key("shaft", "internal_damping", "Kelvin-Voigt retardation time eta = t_r/tau of the rotating "
        "shaft material (adds eta K_shaft to C and a circulatory term to K)", default=0.0,
        allowed=">= 0", forms=_D),
    # shaft of sections, either form (theory: docs/theory/sections.md)
    Key("shaft", "sections", "the sections of a stepped, tapered, hollow or layered shaft (then kappa_prime "
        "and radius, or the SI shaft's own geometry and material keys, are left out: they follow from the "
        "reference section)", default="none (a uniform shaft)", allowed="an array of tables [[shaft.sections]]"),
    Key("shaft", "reference", "index of the reference section, whose base layer (at its left end) sets the "
        "scales: E I, rho A and so tau", default=0, allowed="a section index, from 0"),
    # shaft, SI
    Key("shaft", "length", "shaft length L", unit="m", allowed="> 0", forms=_SI),
    Key("shaft", "diameter", "outer diameter", unit="m", allowed="> 0", forms=_SI),
    Key("shaft", "inner_diameter", "inner diameter of a hollow shaft", unit="m", default=0.0,
        allowed=">= 0 and < diameter", forms=_SI),
    Key("shaft", "youngs_modulus", "Young's modulus E", unit="Pa", allowed="> 0", forms=_SI),
    Key("shaft", "shear_modulus", "shear modulus G (give it or poisson_ratio, not both)", unit="Pa",
        default="from poisson_ratio", allowed="> 0", forms=_SI),
    Key("shaft", "poisson_ratio", "Poisson's ratio nu (give it or shear_modulus, not both)",
        default="from shear_modulus", allowed="in (-1, 0.5)", forms=_SI),
    Key("shaft", "density", "density rho", unit="kg/m^3", allowed="> 0", forms=_SI),
    Key("shaft", "shear_coefficient", "Timoshenko shear coefficient kappa",
        default="Cowper's 6(1+nu)/(7+6nu)", allowed="> 0", forms=_SI),
    Key("shaft", "external_damping", "viscous damping c_E per unit length on the translations",
        unit="N s/m^2", default=0.0, allowed=">= 0", forms=_SI),
    Key("shaft", "internal_damping", "Kelvin-Voigt retardation time t_r of the shaft material",
        unit="s", default=0.0, allowed=">= 0", forms=_SI),
    # sections (each [[shaft.sections]] table: the section and its base layer)
    Key("sections", "length", "length of the section, a fraction of L (the lengths add up to 1)",
        allowed="> 0", forms=_D),
    Key("sections", "length", "length of the section (the lengths add up to the shaft's length L)", unit="m",
        allowed="> 0", forms=_SI),
    Key("sections", "outer_diameter", "outer diameter / L, or [left, right] for a linear taper",
        allowed="> 0", forms=_D),
    Key("sections", "outer_diameter", "outer diameter, or [left, right] for a linear taper", unit="m",
        allowed="> 0", forms=_SI),
    Key("sections", "inner_diameter", "inner diameter / L (hollow), or [left, right]", default=0.0,
        allowed=">= 0 and < outer_diameter", forms=_D),
    Key("sections", "inner_diameter", "inner diameter (hollow), or [left, right]", unit="m", default=0.0,
        allowed=">= 0 and < outer_diameter", forms=_SI),
    Key("sections", "youngs", "E / E_ref (the reference section's material)", default=1.0, allowed=">= 0",
        forms=_D),
    Key("sections", "density", "rho / rho_ref", default=1.0, allowed=">= 0", forms=_D),
    Key("sections", "shear", "kappa G / E_ref (the layer's shear coefficient times its shear modulus)",
        default=0.0, allowed=">= 0", forms=_D),
    Key("sections", "material", "a material of [materials] (or the four material keys inline)",
        default="the inline keys", allowed="a name in [materials]", forms=_SI),
    Key("sections", "density", "density rho (inline material)", unit="kg/m^3", default="from material",
        allowed=">= 0", forms=_SI),
    Key("sections", "youngs_modulus", "Young's modulus E (inline material)", unit="Pa", default="from material",
        allowed=">= 0", forms=_SI),
    Key("sections", "shear_modulus", "shear modulus G (inline material; or poisson_ratio)", unit="Pa",
        default="from material", allowed=">= 0", forms=_SI),
    Key("sections", "poisson_ratio", "Poisson's ratio (inline material; or shear_modulus)",
        default="from material", allowed="in (-1, 0.5)", forms=_SI),
    Key("sections", "shear_coefficient", "Timoshenko shear coefficient kappa of the section",
        default="Cowper's for a hollow circle (ROSS's \"cowper\")", allowed="> 0", forms=_SI),
    Key("sections", "name", "label", default='""', allowed="text"),
    Key("sections", "layers", "sleeves over this section", default="none",
        allowed="an array of tables [[shaft.sections.layers]]"),
    # layers: the keys of a section's base layer, without length, name and layers
    # materials (SI)
    Key("materials", "density", "density rho", unit="kg/m^3", allowed=">= 0 (> 0 for the reference section)",
        forms=_SI),
    Key("materials", "youngs_modulus", "Young's modulus E", unit="Pa",
        allowed=">= 0 (> 0 for the reference section)", forms=_SI),
    Key("materials", "shear_modulus", "shear modulus G (give it or poisson_ratio)", unit="Pa",
        default="from poisson_ratio", allowed=">= 0", forms=_SI),
    Key("materials", "poisson_ratio", "Poisson's ratio (give it or shear_modulus)", default="from shear_modulus",
        allowed="in (-1, 0.5)", forms=_SI),
    # supports
    Key("supports", "left", "end condition at x = 0", default="free", allowed=_END),
    Key("supports", "right", "end condition at x = 1 (x = L)", default="free", allowed=_END),
    # scales (dimensionless files only)
    Key("scales", "tau", "time scale tau = sqrt(rho A L^4/(E I))", unit="s", allowed="> 0", forms=_D),
    Key("scales", "length", "shaft length L", unit="m", default="unknown", allowed="> 0", forms=_D),
    Key("scales", "flexural_rigidity", "E I", unit="N m^2", default="unknown", allowed="> 0", forms=_D),
    # disks, dimensionless
    Key("disks", "x", "position x = X/L", allowed="in [0, 1]", forms=_D),
    Key("disks", "mass_ratio", "mu = m/(rho A L)", allowed="> 0", forms=_D),
    Key("disks", "polar_gyration", "polar radius of gyration r_L (the paper's r_P) / L", default=0.0,
        allowed=">= 0", forms=_D),
    Key("disks", "transverse_gyration", "transverse radius of gyration r_T / L", default=0.0,
        allowed=">= 0", forms=_D),
    Key("disks", "name", "label in results", default='""', allowed="text"),
    # disks, SI
    Key("disks", "x", "position X from the left end", unit="m", allowed="in [0, length]", forms=_SI),
    Key("disks", "mass", "disk mass m", unit="kg", allowed="> 0", forms=_SI),
    Key("disks", "polar_inertia", "polar mass moment of inertia I_P", unit="kg m^2", default=0.0,
        allowed=">= 0", forms=_SI),
    Key("disks", "transverse_inertia", "transverse (diametral) mass moment of inertia I_T",
        unit="kg m^2", default=0.0, allowed=">= 0", forms=_SI),
    # bearings (the model's own parameters follow; see bearing_parameters())
    Key("bearings", "x", "position x = X/L", allowed="in [0, 1]", forms=_D),
    Key("bearings", "x", "position X from the left end", unit="m", allowed="in [0, length]", forms=_SI),
    Key("bearings", "model", "bearing model, a name registered in the entry-point group "
        "ritzedu.bearings", allowed='a registered name, or "DISTRIBUTION:NAME" (`ritzedu bearings` lists them)'),
    Key("bearings", "name", "label in results", default='""', allowed="text"),
)
# [[seals]]: exactly the keys of [[bearings]]
KEYS += tuple(Key("seals", k.name, k.meaning.replace("bearing model", "seal model (a bearing model)"), k.unit,
                  k.default, k.allowed, k.forms) for k in KEYS if k.table == "bearings")


#: a layer takes the keys of a section's base layer
KEYS = KEYS + tuple(Key("layers", k.name, k.meaning, k.unit, k.default, k.allowed, k.forms) for k in KEYS
                    if k.table == "sections" and k.name not in ("length", "name", "layers"))


def keys(table: str, form: str | None = None) -> tuple[Key, ...]:
    """The declared keys of ``table`` for ``form`` (``None``: either form), in file order.

    Parameters
    ----------
    table : str
        A table of ``TABLES``: ``"top"``, ``"shaft"``, ``"supports"``, ``"scales"``, ``"sections"``, ...
    form : {"dimensionless", "SI"} or None, optional
        The file's form; None: keys of either form.

    Returns
    -------
    tuple of Key
        The keys, in the order a model file writes them.

    Raises
    ------
    KeyError
        For a table or form not declared here (the message lists the declared ones).

    See Also
    --------
    names

    Examples
    --------
    >>> from ritzedu.model.schema import keys
    >>> [k.name for k in keys("supports")]
    ['left', 'right']
    """
    if table not in {t for t, _ in TABLES}:
        raise KeyError(f"unknown model-file table {table!r}; expected one of {', '.join(t for t, _ in TABLES)}")
    if form is not None and form not in FORMS:
        raise KeyError(f"unknown model-file form {form!r}; expected one of {', '.join(FORMS)}")
    return tuple(k for k in KEYS if k.table == table and (form is None or form in k.forms))


def names(table: str, form: str | None = None) -> frozenset[str]:
    """The key names of ``table`` allowed in ``form`` (``None``: either form).

    Parameters
    ----------
    table : str
        A table of ``TABLES``.
    form : {"dimensionless", "SI"} or None, optional
        The file's form; None: keys of either form.

    Returns
    -------
    frozenset of str
        The key names.

    Raises
    ------
    KeyError
        For a table or form not declared here.

    See Also
    --------
    keys

    Examples
    --------
    >>> from ritzedu.model.schema import names
    >>> sorted(names("supports"))
    ['left', 'right']
    """
    return frozenset(k.name for k in keys(table, form))


def bearing_parameters() -> dict:
    """``{model name: (model class, its declared Parameters)}`` for every registered bearing model.

    Returns
    -------
    dict
        ``{name: (BearingModel subclass, tuple of Parameter)}``, one item per registered name
        (``DISTRIBUTION:NAME`` where a name is registered twice).

    See Also
    --------
    ritzedu.bearings.available, ritzedu.bearings.Parameter

    Examples
    --------
    >>> from ritzedu.model.schema import bearing_parameters
    >>> cls, params = bearing_parameters()["linear"]
    >>> [p.name for p in params][:3]
    ['kyy', 'kyz', 'kzy']
    """
    from ..registry import bearings

    out = {}
    for name in bearings.names():
        cls = bearings.get(name)
        out[name] = (cls, tuple(cls.parameters))
    return out
