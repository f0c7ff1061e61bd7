"""One model parameter by its path, for parameter studies and sensitivities.

Paths::

    shaft.NAME            e.g. shaft.internal_damping, shaft.kappa_prime, shaft.radius
    disks[i].NAME         e.g. disks[0].mass_ratio, disks[0].x
    bearings[i].NAME      a bearing parameter (e.g. bearings[0].kyz) or its position x
    bearings[*].NAME      the same parameter of every bearing (also: bearings.NAME)
    bearings[i].NAME[k]   entry k of an array parameter (e.g. a tabulated bearing's kyz[1])
    shaft.sections[i].NAME  a section of a shaft of sections: its length (the boundary with the next
                          section moves; the last section's with the one before), or its base
                          layer's outer_diameter / inner_diameter (the mean of the two ends: a taper
                          is shifted, not changed), youngs, density or shear (docs/theory/sections.md)

Every change goes through the validating constructors, so a bad name or value
raises :class:`~ritzedu.errors.ModelError` naming the field.
"""

from __future__ import annotations

import re
from dataclasses import fields, replace

from ..errors import ModelError
from .rotor import Bearing, Rotor

__all__ = ["with_parameter", "with_parameters", "parameter_value", "parameter_paths", "parse_path", "check_path",
           "targets", "check_distinct"]

_PATH = re.compile(r"^(shaft|disks|bearings)(?:\[(\d+|\*)\])?\.(\w+)(?:\[(\d+)\])?$")
_SECTION = re.compile(r"^shaft\.sections\[(\d+)\]\.(\w+)$")
#: the parameters of a section that a path may name (its base layer's, and its length)
SECTION_PARAMETERS = ("length", "outer_diameter", "inner_diameter", "youngs", "density", "shear")


def parse_path(path: str):
    """``(part, index, name)``: index an int, ``"*"`` (all) or None (the shaft).

    An array entry ``NAME[k]`` is returned as the name ``"NAME[k]"``; see :func:`split_entry`.
    """
    section = _SECTION.match(path.strip()) if isinstance(path, str) else None
    if section is not None:
        return "sections", int(section.group(1)), section.group(2)
    match = _PATH.match(str(path).strip()) if isinstance(path, str) else None
    if match is None:
        raise ModelError(f"parameter path {path!r}: expected shaft.NAME, disks[i].NAME, bearings[i].NAME "
                         "or bearings[*].NAME")
    part, index, name, entry = match.groups()
    if entry is not None:
        if part != "bearings":
            raise ModelError(f"parameter path {path!r}: only bearing parameters are arrays (bearings[i].NAME[k])")
        name = f"{name}[{entry}]"
    if part == "shaft":
        if index is not None:
            raise ModelError(f"parameter path {path!r}: the shaft takes no index (shaft.NAME)")
        return part, None, name
    if index is None and part == "bearings":
        index = "*"
    if index is None:
        raise ModelError(f"parameter path {path!r}: give the disk's index, e.g. disks[0].{name}")
    return part, (index if index == "*" else int(index)), name


def split_entry(name: str):
    """``("kyz", 1)`` for ``"kyz[1]"``, ``("kyy", None)`` for ``"kyy"``."""
    if name.endswith("]"):
        base, entry = name[:-1].split("[")
        return base, int(entry)
    return name, None


def _indices(rotor, part, index, path):
    items = rotor.shaft.sections if part == "sections" else getattr(rotor, part)
    if index == "*":
        if not items:
            raise ModelError(f"parameter path {path!r}: the rotor has no {part}")
        return range(len(items))
    if not 0 <= index < len(items):
        raise ModelError(f"parameter path {path!r}: index {index} out of range; the rotor has "
                         f"{len(items)} {part}")
    return [index]


def _dataclass_field(obj, name, path):
    names = [f.name for f in fields(obj) if f.name != "name"]
    if name not in names:
        raise ModelError(f"parameter path {path!r}: {type(obj).__name__} has no field {name!r}; "
                         f"expected one of {', '.join(names)}")


def _bearing_param(bearing, name, path):
    base, entry = split_entry(name)
    if base not in bearing.params:
        import difflib

        close = difflib.get_close_matches(base, list(bearing.params) + ["x"], n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ModelError(f"parameter path {path!r}: unknown parameter {base!r}{hint}; bearing model "
                         f"{bearing.model!r} takes x, {', '.join(bearing.params)}")
    value = bearing.params[base]
    if entry is None:
        if isinstance(value, tuple):
            raise ModelError(f"parameter path {path!r}: {base} is an array of {len(value)} values; "
                             f"name one entry, e.g. {path}[0]")
        if not isinstance(value, (int, float)):
            raise ModelError(f"parameter path {path!r}: {base} = {value!r} is not a number")
        return base, entry, value
    if not isinstance(value, tuple):
        raise ModelError(f"parameter path {path!r}: {base} is a number, not an array (drop the [{entry}])")
    if not 0 <= entry < len(value):
        raise ModelError(f"parameter path {path!r}: entry {entry} out of range; {base} has {len(value)} values")
    return base, entry, value


def _section_value(rotor, index, name, path):
    if name not in SECTION_PARAMETERS:
        raise ModelError(f"parameter path {path!r}: a section has no parameter {name!r}; expected one of "
                         f"{', '.join(SECTION_PARAMETERS)}")
    section = rotor.shaft.sections[_indices(rotor, "sections", index, path)[0]]
    if name == "length":
        return section.length
    base = section.layers[0]
    if name in ("outer_diameter", "inner_diameter"):
        pair = base.outer if name == "outer_diameter" else base.inner
        return 0.5 * (pair[0] + pair[1])
    return getattr(base, name)


def _with_section(rotor, index, name, value, path):
    """The rotor with section ``index``'s parameter ``name`` set (see the module docstring)."""
    from .._validate import finite
    from .sections import Layer, Section

    shaft = rotor.shaft
    old = _section_value(rotor, index, name, path)
    value = finite(path, value)
    sections = list(shaft.sections)
    section = sections[index]
    if name == "length":
        if len(sections) == 1:
            raise ModelError(f"parameter path {path!r}: the only section's length is the whole shaft (1)")
        other = index + 1 if index + 1 < len(sections) else index - 1
        rest = sections[other].length - (value - old)
        if rest <= 0.0:
            raise ModelError(f"parameter path {path!r} = {value!r}: leaves shaft.sections[{other}] a length of "
                             f"{rest!r}; a section's length must stay positive")
        sections[other] = replace(sections[other], length=rest)
        sections[index] = replace(section, length=value)
    else:
        if index == shaft.reference:
            raise ModelError(f"parameter path {path!r}: shaft.sections[{index}] is the reference section, whose base "
                             "layer sets the scales (changing it rescales every dimensionless quantity); vary "
                             "another section, or make another one the reference (shaft.reference)")
        base = section.layers[0]
        if name in ("outer_diameter", "inner_diameter"):
            key = "outer" if name == "outer_diameter" else "inner"
            pair = getattr(base, key)
            base = Layer(**{**_layer_fields(base), key: (pair[0] + value - old, pair[1] + value - old)})
        else:
            base = Layer(**{**_layer_fields(base), name: value})
        sections[index] = Section(section.length, (base,) + section.layers[1:], section.name)
    new = type(shaft).stepped(sections, shaft.reference, shaft.external_damping, shaft.internal_damping)
    return replace(rotor, shaft=new)


def _layer_fields(layer):
    return {f.name: getattr(layer, f.name) for f in fields(layer)}


def with_parameter(rotor: Rotor, path: str, value) -> Rotor:
    """A copy of ``rotor`` with the parameter at ``path`` set to ``value``."""
    part, index, name = parse_path(path)
    if part == "sections":
        return _with_section(rotor, _indices(rotor, part, index, path)[0], name, value, path)
    if part == "shaft":
        _dataclass_field(rotor.shaft, name, path)
        return replace(rotor, shaft=replace(rotor.shaft, **{name: value}))
    items = list(getattr(rotor, part))
    for i in _indices(rotor, part, index, path):
        old = items[i]
        if part == "disks":
            _dataclass_field(old, name, path)
            items[i] = replace(old, **{name: value})
        elif name == "x":
            items[i] = Bearing(value, old.model, old.params, old.name, old.role)
        else:
            base, entry, current = _bearing_param(old, name, path)
            new = value if entry is None else current[:entry] + (value,) + current[entry + 1:]
            items[i] = Bearing(old.x, old.model, {**old.params, base: new}, old.name, old.role)
    return replace(rotor, **{part: tuple(items)})


def with_parameters(rotor: Rotor, values: dict) -> Rotor:
    """A copy of ``rotor`` with every ``path: value`` of ``values`` set, in order."""
    for path, value in values.items():
        rotor = with_parameter(rotor, path, value)
    return rotor


def parameter_value(rotor: Rotor, path: str):
    """The current value at ``path`` (for ``bearings[*]``, the first bearing's)."""
    part, index, name = parse_path(path)
    if part == "sections":
        return _section_value(rotor, index, name, path)
    if part == "shaft":
        _dataclass_field(rotor.shaft, name, path)
        return getattr(rotor.shaft, name)
    obj = getattr(rotor, part)[_indices(rotor, part, index, path)[0]]
    if part == "disks" or name == "x":
        _dataclass_field(obj, name, path)
        return getattr(obj, name)
    _, entry, value = _bearing_param(obj, name, path)
    return value if entry is None else value[entry]


def check_path(rotor: Rotor, path: str) -> float:
    """The numeric value at ``path``, after checking that every item it names has that number.

    Raises :class:`ModelError` for a path that names nothing or a parameter that is not a number.
    """
    part, index, name = parse_path(path)
    value = parameter_value(rotor, path)
    if part == "bearings" and name != "x":
        for i in _indices(rotor, part, index, path):
            _bearing_param(rotor.bearings[i], name, path)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ModelError(f"parameter path {path!r}: {value!r} is not a number")
    return float(value)


def targets(rotor: Rotor, path: str) -> set:
    """The numbers ``path`` sets, each as ``(part, index, name, entry)``, whatever way it is
    written: ``bearings[00].kyy``, ``bearings[0].kyy`` and ``bearings[*].kyy`` (for bearing 0)
    all name ``("bearings", 0, "kyy", None)``; an entry ``kyy[1]`` is ``("bearings", i, "kyy", 1)``,
    an array as a whole has entry ``None``."""
    part, index, name = parse_path(path)
    if part == "shaft":
        return {(part, None, name, None)}
    base, entry = split_entry(name)
    return {(part, i, base, entry) for i in _indices(rotor, part, index, path)}


def check_distinct(rotor: Rotor, paths, error=ModelError) -> None:
    """Refuse two ``paths`` that set one number (compared by :func:`targets`, not as text): the
    later would silently overwrite the earlier, whose value a table would still show."""
    seen = {}  # (part, index, name) -> [(entry, path)]
    for path in paths:
        for part, i, base, entry in targets(rotor, path):
            earlier = seen.setdefault((part, i, base), [])
            clash = next((p for e, p in earlier if e is None or entry is None or e == entry), None)
            if clash is not None:
                where = f"{part}[{i}].{base}" if i is not None else f"{part}.{base}"
                raise error(f"parameter paths {clash!r} and {path!r} both set {where}; vary each parameter once")
            earlier.append((entry, path))


def parameter_paths(rotor: Rotor) -> list:
    """Every scalar numeric parameter of ``rotor`` by its path: the shaft's fields, each disk's,
    each bearing's position and numeric parameters (array entries are not listed), and each
    section's parameters of a shaft of sections (its kappa_prime and radius are the reference
    section's and cannot be set on their own)."""
    shaft = rotor.shaft
    out = [f"shaft.{f.name}" for f in fields(shaft) if f.name not in ("sections", "reference")
           and not (shaft.is_stepped and f.name in ("kappa_prime", "radius"))]
    for i in range(len(shaft.sections)):
        out += [f"shaft.sections[{i}].{k}" for k in SECTION_PARAMETERS
                if (k == "length" and len(shaft.sections) > 1) or (k != "length" and i != shaft.reference)]
    for i, d in enumerate(rotor.disks):
        out += [f"disks[{i}].{f.name}" for f in fields(d) if f.name != "name"]
    for i, b in enumerate(rotor.bearings):
        out.append(f"bearings[{i}].x")
        out += [f"bearings[{i}].{k}" for k, v in b.params.items()
                if isinstance(v, (int, float)) and not isinstance(v, bool)]
    return out
