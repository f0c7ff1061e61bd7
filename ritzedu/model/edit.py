"""One model parameter by its path, for parameter studies (e.g. a stability map).

Paths::

    shaft.NAME            e.g. shaft.internal_damping, shaft.kappa_prime
    disks[i].NAME         e.g. disks[0].mass_ratio
    bearings[i].NAME      a bearing parameter (e.g. bearings[0].kyz) or its position x
    bearings[*].NAME      the same parameter of every bearing (also: bearings.NAME)

Every change goes through the validating constructors, so a bad name or value
raises :class:`~ritzedu.errors.ModelError` naming the field.
"""

from __future__ import annotations

import re
from dataclasses import fields, replace

from ..errors import ModelError
from .rotor import Bearing, Rotor

__all__ = ["with_parameter", "parameter_value", "parse_path"]

_PATH = re.compile(r"^(shaft|disks|bearings)(?:\[(\d+|\*)\])?\.(\w+)$")


def parse_path(path: str):
    """``(part, index, name)``: index an int, ``"*"`` (all) or None (the shaft)."""
    match = _PATH.match(str(path).strip()) if isinstance(path, str) else None
    if match is None:
        raise ModelError(f"parameter path {path!r}: expected shaft.NAME, disks[i].NAME, bearings[i].NAME "
                         "or bearings[*].NAME")
    part, index, name = match.groups()
    if part == "shaft":
        if index is not None:
            raise ModelError(f"parameter path {path!r}: the shaft takes no index (shaft.NAME)")
        return part, None, name
    if index is None and part == "bearings":
        index = "*"
    if index is None:
        raise ModelError(f"parameter path {path!r}: give the disk's index, e.g. disks[0].{name}")
    return part, (index if index == "*" else int(index)), name


def _indices(rotor, part, index, path):
    items = getattr(rotor, part)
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


def with_parameter(rotor: Rotor, path: str, value) -> Rotor:
    """A copy of ``rotor`` with the parameter at ``path`` set to ``value``."""
    part, index, name = parse_path(path)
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
            items[i] = Bearing(value, old.model, old.params, old.name)
        else:
            items[i] = Bearing(old.x, old.model, {**old.params, name: value}, old.name)
    return replace(rotor, **{part: tuple(items)})


def parameter_value(rotor: Rotor, path: str):
    """The current value at ``path`` (for ``bearings[*]``, the first bearing's)."""
    part, index, name = parse_path(path)
    if part == "shaft":
        _dataclass_field(rotor.shaft, name, path)
        return getattr(rotor.shaft, name)
    obj = getattr(rotor, part)[_indices(rotor, part, index, path)[0]]
    if part == "disks" or name == "x":
        _dataclass_field(obj, name, path)
        return getattr(obj, name)
    if name not in obj.params:
        raise ModelError(f"parameter path {path!r}: bearing model {obj.model!r} has no parameter {name!r}; "
                         f"it takes {', '.join(obj.params)}")
    return obj.params[name]
