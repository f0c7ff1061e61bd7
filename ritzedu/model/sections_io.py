"""Shafts of sections in model files: the ``[[shaft.sections]]`` tables, dimensionless and SI.

Dimensionless form (diameters scaled by L, materials as ratios to the reference material;
``ritzedu.model.sections``)::

    [shaft]
    reference = 0                     # the section whose base layer sets the scales (default 0)
    [[shaft.sections]]
    length = 0.25                     # fraction of L; the lengths add up to 1
    outer_diameter = 0.05             # d/L, or [left, right] for a linear taper
    inner_diameter = 0.0              # optional
    youngs = 1.0                      # E/E_ref (optional, 1)
    density = 1.0                     # rho/rho_ref (optional, 1)
    shear = 2.2e-1                    # kappa G/E_ref
    [[shaft.sections.layers]]         # optional sleeves over the same length (same keys but length)
    outer_diameter = 0.07
    inner_diameter = 0.05
    youngs = 0.0
    density = 0.3
    shear = 0.0

SI form (``units = "SI"``): lengths and diameters in m, and each section (and layer) names a
``material`` of the ``[materials]`` table (or gives ``density``, ``youngs_modulus`` and
``shear_modulus`` or ``poisson_ratio`` inline) and optionally its ``shear_coefficient`` (default
Cowper's for a hollow circle, with the diameter ratio m = d_i/d_o of the mean diameters:
kappa = 6 (1 + nu)(1 + m^2)^2 / ((7 + 6 nu)(1 + m^2)^2 + (20 + 12 nu) m^2), ROSS's ``"cowper"``).
The scales are the reference section's (theory: docs/theory/sections.md): tau = sqrt(rho_ref A_ref
L^4 / (E_ref I_ref)) with A_ref, I_ref of its base layer at its left end, E I scale E_ref I_ref,
mass scale rho_ref A_ref L.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from .. import limits
from .._validate import _show, finite, nonnegative, positive
from ..errors import ModelError
from . import schema
from .rotor import located
from .sections import Layer, Section, annulus

__all__ = ["sections_from_dict", "sections_from_si", "sections_to_lines", "SECTION_KEYS", "SECTION_KEYS_SI",
           "MATERIAL_KEYS", "cowper"]

# the keys, declared once in ritzedu.model.schema
SECTION_KEYS = schema.names("sections", "dimensionless")
_LAYER = schema.names("layers", "dimensionless")
SECTION_KEYS_SI = schema.names("sections", "SI")
_LAYER_SI = schema.names("layers", "SI")
MATERIAL_KEYS = schema.names("materials", "SI")


def _tables(where, value):
    if isinstance(value, Mapping) or not isinstance(value, list):
        raise ModelError(f"{where}: expected an array of tables ([[{where}]])")
    for i, t in enumerate(value):
        if not isinstance(t, Mapping):
            raise ModelError(f"{where}[{i}] = {_show(t)}: expected a table")
    return value


def _check(where, table, allowed):
    import difflib

    for key in table:
        if key not in allowed:
            close = difflib.get_close_matches(key, sorted(allowed), n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ModelError(f"{where}: unknown key {key!r}{hint}; expected {', '.join(sorted(allowed))}")


def _pair(where, value, default=None):
    if value is None:
        if default is None:
            raise ModelError(f"{where}: missing required key")
        return default
    if isinstance(value, (list, tuple)):
        if len(value) != 2:
            raise ModelError(f"{where} = {_show(value)}: expected a diameter or [left, right] (2 values)")
        return tuple(finite(f"{where}[{i}]", v) for i, v in enumerate(value))
    v = finite(where, value)
    return v, v


# -- dimensionless --------------------------------------------------------------------------
def _layer(where, t):
    if "outer_diameter" not in t:
        raise ModelError(f"{where}: missing required key 'outer_diameter'")
    return located(where, Layer, outer=_pair(f"{where}.outer_diameter", t["outer_diameter"]),
                    inner=_pair(f"{where}.inner_diameter", t.get("inner_diameter"), (0.0, 0.0)),
                    youngs=t.get("youngs", 1.0), density=t.get("density", 1.0), shear=t.get("shear", 0.0))


def _section_tables(value, section_keys, layer_keys, unit=""):
    """Per ``[[shaft.sections]]`` table: ``(where, table, [(where, layer table), ...])``, the base layer
    first (the section's own layer keys), its keys checked."""
    for i, t in enumerate(_tables("shaft.sections", value)):
        where = f"shaft.sections[{i}]"
        _check(where, t, section_keys)
        if "length" not in t:
            raise ModelError(f"{where}: missing required key 'length'{unit}")
        layers = [(where, {k: v for k, v in t.items() if k in layer_keys})]
        for j, lt in enumerate(_tables(f"{where}.layers", t.get("layers", []))):
            _check(f"{where}.layers[{j}]", lt, layer_keys)
            layers.append((f"{where}.layers[{j}]", lt))
        yield where, t, layers


def sections_from_dict(value) -> tuple:
    """Sections of a dimensionless ``[[shaft.sections]]`` array (errors name ``shaft.sections[i]``)."""
    return tuple(located(where, Section, length=t["length"], layers=tuple(_layer(w, lt) for w, lt in layers),
                          name=t.get("name", ""))
                 for where, t, layers in _section_tables(value, SECTION_KEYS, _LAYER))


def sections_to_lines(shaft, value) -> list:
    """TOML lines of ``shaft``'s sections (dimensionless form), ``value`` the TOML value writer."""
    lines = []
    for s in shaft.sections:
        lines += ["", "[[shaft.sections]]", f"length = {value(s.length)}"]
        if s.name:
            lines.append(f"name = {value(s.name)}")
        for k, layer in enumerate(s.layers):
            if k:
                lines += ["", "[[shaft.sections.layers]]"]
            lines += [f"outer_diameter = {value(list(layer.outer))}", f"inner_diameter = {value(list(layer.inner))}",
                      f"youngs = {value(layer.youngs)}", f"density = {value(layer.density)}",
                      f"shear = {value(layer.shear)}"]
    return lines


# -- SI ------------------------------------------------------------------------------------------
def cowper(nu: float, ratio: float = 0.0) -> float:
    """Cowper's shear coefficient of a hollow circle, ``ratio`` = inner / outer diameter."""
    m2 = ratio * ratio
    r12 = (1.0 + m2) ** 2
    return 6.0 * r12 * (1.0 + nu) / (r12 * (7.0 + 6.0 * nu) + m2 * (20.0 + 12.0 * nu))


def _material(where, table, materials):
    """(E, rho, G, nu) of a layer: its named ``material`` or its inline keys."""
    inline = {k: table[k] for k in MATERIAL_KEYS if k in table}
    if "material" in table:
        if inline:
            raise ModelError(f"{where}: give either material = {table['material']!r} or the inline "
                             f"{', '.join(sorted(inline))}, not both")
        name = table["material"]
        if not isinstance(name, str) or name not in materials:
            known = ", ".join(sorted(materials)) or "none: add a [materials.NAME] table"
            raise ModelError(f"{where}.material = {_show(name)}: not in [materials] (defined: {known})")
        where, inline = f"materials.{name}", materials[name]
    for key in ("density", "youngs_modulus"):
        if key not in inline:
            raise ModelError(f"{where}: missing required key {key!r} (or a material = NAME of [materials])")
    E = nonnegative(f"{where}.youngs_modulus", inline["youngs_modulus"])
    rho = nonnegative(f"{where}.density", inline["density"])
    if ("shear_modulus" in inline) == ("poisson_ratio" in inline):
        raise ModelError(f"{where}: give exactly one of shear_modulus (Pa) or poisson_ratio")
    if "shear_modulus" in inline:
        G = nonnegative(f"{where}.shear_modulus", inline["shear_modulus"])
        nu = E / (2.0 * G) - 1.0 if G > 0 else 0.3
    else:
        nu = finite(f"{where}.poisson_ratio", inline["poisson_ratio"])
        if not -1.0 < nu < 0.5:
            raise ModelError(f"{where}.poisson_ratio = {nu!r}: must lie in (-1, 0.5)")
        G = E / (2.0 * (1.0 + nu))
    return E, rho, G, nu


def _layer_si(where, t, materials):
    """(outer, inner) in m, E, rho and kappa G of one SI layer."""
    if "outer_diameter" not in t:
        raise ModelError(f"{where}: missing required key 'outer_diameter'")
    outer = _pair(f"{where}.outer_diameter", t["outer_diameter"])
    inner = _pair(f"{where}.inner_diameter", t.get("inner_diameter"), (0.0, 0.0))
    for i, side in enumerate(("left", "right")):
        positive(f"{where}.outer_diameter", outer[i])
        nonnegative(f"{where}.inner_diameter", inner[i])
        if inner[i] >= outer[i]:
            raise ModelError(f"{where}.inner_diameter = {_show(t.get('inner_diameter'))}: at the {side} end it "
                             f"must be smaller than the outer diameter ({inner[i]!r} >= {outer[i]!r})")
    E, rho, G, nu = _material(where, t, materials)
    if "shear_coefficient" in t:
        kappa = positive(f"{where}.shear_coefficient", t["shear_coefficient"])
    else:
        kappa = cowper(nu, (inner[0] + inner[1]) / (outer[0] + outer[1]))
    return outer, inner, E, rho, kappa * G


def sections_from_si(value, materials=None, reference=0):
    """Dimensionless sections and the scales of an SI ``[[shaft.sections]]`` array.

    Returns ``(sections, reference, L, EI_ref, rhoA_ref)``: the shaft length L (m), the reference
    flexural rigidity E_ref I_ref (N m^2) and mass per length rho_ref A_ref (kg/m).
    """
    materials = {} if materials is None else materials
    if not isinstance(materials, Mapping):
        raise ModelError(f"materials = {_show(materials)}: expected a table of [materials.NAME] tables")
    for name, m in materials.items():
        if not isinstance(m, Mapping):
            raise ModelError(f"materials.{name} = {_show(m)}: expected a table (density, youngs_modulus, ...)")
        _check(f"materials.{name}", m, MATERIAL_KEYS)
    tables = list(_section_tables(value, SECTION_KEYS_SI, _LAYER_SI, " (m)"))
    raw = [(positive(f"{where}.length", t["length"]), [_layer_si(w, lt, materials) for w, lt in layers],
            t.get("name", "")) for where, t, layers in tables]
    if not raw:
        raise ModelError("shaft.sections: empty; a stepped shaft needs at least one section")
    if isinstance(reference, bool) or not isinstance(reference, int) or not 0 <= reference < len(raw):
        raise ModelError(f"shaft.reference = {_show(reference)}: expected a section index from 0 to {len(raw) - 1}")
    L = math.fsum(r[0] for r in raw)
    top = 2.0 * limits.MAX_RADIUS * L  # d/L <= 2 MAX_RADIUS (ritzedu.model.sections), told in m as written
    for (_, _, layers), (_, parts, _) in zip(tables, raw):
        for (w, _), (o, _, _, _, _) in zip(layers, parts):
            if max(o) > top:
                raise ModelError(f"{w}.outer_diameter = {max(o)!r} m: beyond the limit {top:.3g} m for this shaft "
                                 f"(twice its length of {L!r} m; see ritzedu.limits.MAX_RADIUS)")
    outer, inner, E_ref, rho_ref, _ = raw[reference][1][0]
    if E_ref <= 0 or rho_ref <= 0:
        raise ModelError(f"shaft.sections[{reference}]: the reference section's material needs a positive "
                         "density and youngs_modulus (choose another shaft.reference)")
    A_ref, I_ref = annulus(outer[0], inner[0])
    sections = []
    for i, (length, layers, name) in enumerate(raw):
        dimless = tuple(located(f"shaft.sections[{i}]" + (f".layers[{k - 1}]" if k else ""), Layer,
                                 outer=(o[0] / L, o[1] / L), inner=(d[0] / L, d[1] / L), youngs=E / E_ref,
                                 density=rho / rho_ref, shear=kg / E_ref)
                        for k, (o, d, E, rho, kg) in enumerate(layers))
        sections.append(located(f"shaft.sections[{i}]", Section, length=length / L, layers=dimless, name=name))
    return tuple(sections), reference, L, E_ref * I_ref, rho_ref * A_ref
