"""Model files: TOML in, TOML out, with a lossless round trip.

Dimensionless schema (the scalings of docs/theory/scaling.md)::

    name = "lee2002"
    [shaft]
    kappa_prime = 2738.0
    radius = 0.02499
    external_damping = 0.0  # optional: viscous c_e = c_E tau/(rho A) on v_t, w_t per length
    internal_damping = 0.0  # optional: rotating (Kelvin-Voigt) retardation time eta = t_r/tau
    [supports]              # "free" | "pinned" | "clamped" | "guided"
    left = "free"           # or per plane: left = {y = "pinned", z = "free"}
    right = "free"
    [scales]                # optional: tau [s], length [m], flexural_rigidity [N m^2]
    tau = 0.0016
    [[disks]]
    x = 1.0
    mass_ratio = 0.4775
    polar_gyration = 0.07303
    transverse_gyration = 0.05164
    [[bearings]]
    x = 0.0
    model = "linear"        # required: a name registered in the entry-point group ritzedu.bearings
                            # ("DISTRIBUTION:NAME" picks one registered by several distributions)
    kyy = 407.4
    [[bearings]]            # coefficients against speed (ritzedu.bearings.tabulated)
    x = 0.5
    model = "tabulated"
    speeds = [0.0, 50.0]    # or: file = "table.csv", relative to this file
    kyy = [407.4, 420.0]
    kzz = [651.9, 660.0]
    outside = "hold"        # beyond the table: "error" (default) | "hold" | "linear" | "extrapolate"
    [[seals]]               # exactly the keys of [[bearings]]; a Bearing with role "seal"
    x = 0.25
    model = "tabulated"
    speeds = [0.0, 50.0]
    kyy = [10.0, 30.0]
    kzz = [10.0, 30.0]
    myy = [0.01, 0.01]      # added mass, scaled by rho A L (SI: kg)
    mzz = [0.01, 0.01]
    outside = "hold"

SI schema: the same tables with ``units = "SI"`` at the top and SI fields
(``[shaft]`` length, diameter, inner_diameter, youngs_modulus, shear_modulus or
poisson_ratio, density, shear_coefficient; disks x [m], mass [kg],
polar_inertia and transverse_inertia [kg m^2]; bearings and seals x [m] and their
parameters in N/m, N s/m, kg, rad/s; the shaft's optional external_damping in N s/m^2
and internal_damping as a retardation time in s). A bearing parameter that is a
file path (e.g. the ``file`` of a ``tabulated`` bearing) is read relative to the
model file's folder. An SI file loads into the dimensionless
model with its scales; :func:`save` always writes the dimensionless form with a
``[scales]`` table, so load -> save -> load gives an equal model.
"""

from __future__ import annotations

import difflib
import math
import tomllib
from importlib import resources
from pathlib import Path

from .._files import reading_from
from .._validate import _show
from ..bearings import resolve
from ..errors import ModelError, ModelFileError
from . import schema
from .rotor import Bearing, Disk, EndSupport, Rotor, Scales, Shaft, Supports, located

__all__ = ["load", "loads", "loads_dict", "save", "dumps", "examples"]

# allowed keys: declared once in ritzedu.model.schema (also the documentation's source)
_TOP = schema.names("top")
_SHAFT_DAMPING = ("external_damping", "internal_damping")
_SHAFT = schema.names("shaft", "dimensionless")
_SHAFT_SI = schema.names("shaft", "SI")
_DISK = schema.names("disks", "dimensionless")
_DISK_SI = schema.names("disks", "SI")
_SCALES = schema.names("scales", "dimensionless")
_SUPPORTS = schema.names("supports")


def examples() -> list[str]:
    """Names of the built-in example models.

    The models ship with the package as TOML files; any of these names can be given wherever a
    model is expected (:func:`load`, :func:`~ritzedu.modal`, the CLI).

    Returns
    -------
    list of str
        The example names, sorted.

    See Also
    --------
    load : read one of them (or a TOML file) as a Rotor.

    Examples
    --------
    >>> import ritzedu as rz
    >>> rz.examples()  # doctest: +ELLIPSIS
    [...'lee2002'...]
    """
    folder = resources.files("ritzedu.model") / "examples"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


def load(source) -> Rotor:
    """A :class:`Rotor` from a TOML path or a built-in example name (see :func:`examples`).

    A path ending in ``.json`` is read as a rotor saved by ROSS; any other existing path, or one
    ending in ``.toml``, as a ritzedu model file (UTF-8, a leading byte-order mark allowed; relative
    file paths inside it are read from the file's folder); otherwise ``source`` must be the name of
    a built-in example. The model is dimensionless (theory: docs/theory/scaling.md, Eq. (1.1));
    a ``[scales]`` table in the file gives the SI scales (``rotor.scales``).

    Parameters
    ----------
    source : str, path-like or Rotor
        A TOML (or ROSS JSON) file path, or an example name such as ``"lee2002"``; at most 4096
        characters, no NUL. A Rotor is returned unchanged.

    Returns
    -------
    Rotor
        The validated model: shaft, supports, disks, bearings (and seals), and its scales if known.

    Raises
    ------
    ModelFileError
        ``source`` is not a Rotor, a path or a name; the file cannot be read, is too large, is not
        UTF-8, not valid TOML (or JSON), or describes an invalid model (the message names the
        field); or the name is neither a file nor an example (the message lists the examples).

    See Also
    --------
    loads : the same from TOML text.
    save, dumps : write a Rotor back as TOML.
    examples : the built-in example names.
    assemble : the Ritz matrices of the rotor.

    Examples
    --------
    >>> import ritzedu as rz
    >>> rotor = rz.load("lee2002")
    >>> rotor.name, len(rotor.disks), len(rotor.bearings)
    ('lee2002', 1, 2)
    >>> rotor.scales.tau
    0.0016
    """
    if isinstance(source, Rotor):
        return source
    if not isinstance(source, (str, Path)):
        raise ModelFileError(f"model = {_show(source)}: expected a Rotor, a TOML file path or an example name")
    if "\x00" in str(source) or len(str(source)) > 4096:
        raise ModelFileError(f"model = {_show(source)}: not a usable path or example name (a path has at most "
                             "4096 characters and no NUL)")
    path = Path(source)
    if path.suffix.lower() == ".json":  # ROSS also saves rotors as JSON
        return _load_json(path)
    try:
        exists = path.exists()
    except (OSError, ValueError) as exc:  # a name too long for the file system
        raise ModelFileError(f"model = {_show(source)}: not a usable path ({exc.strerror or exc}) and not an "
                             f"example name; examples: {', '.join(examples())}") from None
    if path.suffix == ".toml" or exists:
        return loads(_read(path), source=str(path), folder=path.parent)
    name = str(source)
    if name in examples():
        text = (resources.files("ritzedu.model") / "examples" / f"{name}.toml").read_text(encoding="utf-8")
        return loads(text, source=name)
    raise ModelFileError(
        f"model {name!r} is neither a TOML file nor a built-in example; examples: {', '.join(examples())}"
    )


def _read(path: Path) -> str:
    """The text of a model file (UTF-8, a leading byte-order mark allowed), or a ModelFileError.
    The size is checked before reading (a regular file of at most :data:`_MAX_FILE_BYTES`)."""
    from .._files import read_bounded

    data = read_bounded(path, _MAX_FILE_BYTES, f"model file {str(path)!r}")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise ModelFileError(f"model file {str(path)!r}: not UTF-8 text (byte {data[exc.start]:#04x} on line "
                             f"{line}); save it with UTF-8 encoding") from None


def _load_json(path: Path) -> Rotor:
    """A ROSS rotor saved as JSON (ritzedu's own model files are TOML)."""
    import json

    try:
        data = json.loads(_read(path))
    except ValueError as exc:
        raise ModelFileError(f"model file {str(path)!r}: not valid JSON: {exc}") from None
    if not isinstance(data, dict) or "ross_version" not in data:
        raise ModelFileError(f"model file {str(path)!r}: a JSON file is read only as a ROSS rotor file "
                             "(with a ross_version key); ritzedu's model files are TOML")
    return loads_dict(data, source=str(path), folder=path.parent)


#: a model file is a few kilobytes; a 10,000-disk model is under 1 MB
_MAX_FILE_BYTES = 10_000_000


def loads(text: str, source: str = "<string>", folder=None) -> Rotor:
    """A :class:`Rotor` from TOML text; relative file paths in it are read from ``folder``
    (default: the working directory). A leading byte-order mark is ignored.

    Parameters
    ----------
    text : str
        The model file's text (the format of ``docs/reference/model_files.rst``).
    source : str, optional
        What the text is called in error messages (default ``"<string>"``).
    folder : path-like, optional
        Folder that relative file paths in the model are read from (default: the working directory).

    Returns
    -------
    Rotor
        The validated, dimensionless model.

    Raises
    ------
    ModelFileError
        ``text`` is not a str, is not valid TOML, is nested too deeply, or describes an invalid
        model (the message names the field and what would be right).

    See Also
    --------
    load : the same from a file or an example name.
    dumps : the inverse, a Rotor as TOML text.

    Examples
    --------
    >>> import ritzedu as rz
    >>> rotor = rz.loads(rz.dumps(rz.load("lee2002")))
    >>> rotor.name, rotor.disks[0].mass_ratio
    ('lee2002', 0.4775)
    """
    if not isinstance(text, str):
        raise ModelFileError(f"{source}: expected TOML text (str), got {type(text).__name__}")
    try:
        data = tomllib.loads(text.removeprefix("\ufeff"))
    except tomllib.TOMLDecodeError as exc:
        raise ModelFileError(f"{source}: not valid TOML: {exc}") from None
    except RecursionError:
        raise ModelFileError(f"{source}: not a model file: arrays or tables nested too deeply") from None
    return loads_dict(data, source, folder)


def loads_dict(data: dict, source: str = "<dict>", folder=None) -> Rotor:
    """A :class:`Rotor` from a parsed model file (a dict as :func:`tomllib.loads` gives). A ROSS
    rotor file (a ``ross_version`` key) is mapped first by :func:`ritzedu.model.ross.to_si`."""
    from . import ross

    try:
        if ross.is_ross(data):
            name = Path(source).stem if source not in ("<string>", "<dict>") else "rotor"
            data = ross.to_si(data, name=name)
        with reading_from(folder):  # every file the model names is read inside its folder (ritzedu._files)
            for key in ("bearings", "seals"):
                _resolve_paths(key, data.get(key, []))
            return _from_dict(data)
    except ModelFileError as exc:
        raise ModelFileError(f"{source}: {exc}") from None
    except ModelError as exc:
        raise ModelFileError(f"{source}: {exc}") from None


def _resolve_paths(key, bearings):
    """Resolve a bearing's path parameters (declared ``type="path"``) in the model's folder: each
    must lie inside it (or an allowed root, :mod:`ritzedu._files`), whichever plugin reads it."""
    if not isinstance(bearings, list):
        return
    from .._files import resolve_inside
    from ..registry import bearings as registry

    for i, b in enumerate(bearings):
        if not isinstance(b, dict) or not isinstance(b.get("model"), str):
            continue
        try:
            cls = registry.get(b["model"])
        except LookupError:
            continue  # reported with the bearing's position by _from_dict
        for p in cls.parameters:
            value = b.get(p.name)
            if p.type == "path" and isinstance(value, str) and value:
                b[p.name] = str(resolve_inside(value, f"{key}[{i}] (model {b['model']!r}): {p.name}"))


def _check_keys(where, table, allowed):
    if not isinstance(table, dict):
        raise ModelFileError(f"{where}: expected a table, got {table!r}")
    for key in table:
        if key not in allowed:
            close = difflib.get_close_matches(key, allowed, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ModelFileError(f"{where}: unknown key {key!r}{hint}; expected {', '.join(sorted(allowed))}")


def _require(where, table, key):
    if key not in table:
        raise ModelFileError(f"{where}: missing required key {key!r}")
    return table[key]


def _from_dict(data: dict) -> Rotor:
    _check_keys("top level", data, _TOP)
    units = data.get("units", "dimensionless")
    if units not in ("dimensionless", "SI"):
        raise ModelFileError(f"units = {units!r}: expected 'dimensionless' or 'SI'")
    name = data.get("name", "rotor")
    if not isinstance(name, str):
        raise ModelFileError(f"name = {name!r}: expected a string")
    disks = data.get("disks", [])
    bearings = data.get("bearings", [])
    seals = data.get("seals", [])
    for where, value in (("disks", disks), ("bearings", bearings), ("seals", seals)):
        if not isinstance(value, list):
            raise ModelFileError(f"{where}: expected an array of tables ([[{where}]])")
    supports = _supports(data.get("supports", {}))
    shaft = _require("top level", data, "shaft")
    if units == "SI":
        return _from_si(name, shaft, disks, bearings, seals, supports, data)
    _check_keys("[shaft]", shaft, _SHAFT)
    if "materials" in data:
        raise ModelFileError("[materials]: only in an SI file (units = \"SI\"); a dimensionless section gives "
                             "its youngs, density and shear ratios")
    if "sections" in shaft:  # a shaft of sections (ritzedu.model.sections_io)
        from .sections_io import sections_from_dict

        shaft_obj = Shaft.stepped(sections_from_dict(shaft["sections"]), shaft.get("reference", 0),
                                  *(shaft.get(k, 0.0) for k in _SHAFT_DAMPING))
        for key in ("kappa_prime", "radius"):  # optional here; if given, they must be the reference's
            if key in shaft:
                Shaft(**{**{k: getattr(shaft_obj, k) for k in ("kappa_prime", "radius")}, key: shaft[key]},
                      sections=shaft_obj.sections, reference=shaft_obj.reference)
    else:
        if "reference" in shaft:
            raise ModelFileError("[shaft]: reference is the index of a section; it needs [[shaft.sections]]")
        shaft_obj = Shaft(_require("[shaft]", shaft, "kappa_prime"), _require("[shaft]", shaft, "radius"),
                          *(shaft.get(k, 0.0) for k in _SHAFT_DAMPING))
    scales = None
    if "scales" in data:
        _check_keys("[scales]", data["scales"], _SCALES)
        _require("[scales]", data["scales"], "tau")
        scales = Scales(**data["scales"])
    disk_objs = []
    for i, d in enumerate(disks):
        where = f"disks[{i}]"
        _check_keys(where, d, _DISK)
        disk_objs.append(located(where, Disk, _require(where, d, "x"), _require(where, d, "mass_ratio"),
                                     d.get("polar_gyration", 0.0), d.get("transverse_gyration", 0.0),
                                     d.get("name", "")))
    bearing_objs = []
    for role, items in (("bearing", bearings), ("seal", seals)):  # seals follow the bearings
        for i, b in enumerate(items):
            where = f"{role}s[{i}]"
            if not isinstance(b, dict):
                raise ModelFileError(f"{where}: expected a table")
            b = dict(b)
            x = _require(where, b, "x")
            b.pop("x")
            model = b.pop("model", None)
            resolve(where, model)  # required; an unknown name says where, what is installed, what may be missing
            bname = b.pop("name", "")
            bearing_objs.append(located(where, Bearing, x, model, b, bname, role))
    return Rotor(shaft_obj, tuple(disk_objs), tuple(bearing_objs), supports, name, scales)


def _from_si(name, shaft, disks, bearings, seals, supports, data):
    from .si import rotor_from_si

    if "scales" in data:
        raise ModelFileError("[scales]: not allowed in an SI file (the scales follow from [shaft])")
    _check_keys("[shaft]", shaft, _SHAFT_SI)
    materials = data.get("materials")
    if "sections" in shaft:
        uniform = sorted(set(shaft) & {"diameter", "inner_diameter", "youngs_modulus", "density", "shear_modulus",
                                       "poisson_ratio", "shear_coefficient", "length"})
        if uniform:
            raise ModelFileError(f"[shaft]: {', '.join(uniform)} describe a uniform shaft; with [[shaft.sections]] "
                                 "each section gives its own length, diameters and material")
    else:
        if "reference" in shaft:
            raise ModelFileError("[shaft]: reference is the index of a section; it needs [[shaft.sections]]")
        if materials is not None:
            raise ModelFileError("[materials]: named materials are for [[shaft.sections]]; a uniform [shaft] "
                                 "gives its youngs_modulus, density and shear_modulus or poisson_ratio")
        for key in schema.keys("shaft", "SI"):  # a missing one is a ModelFileError, not a TypeError
            if key.default is schema.REQUIRED:
                _require("[shaft]", shaft, key.name)
    for i, d in enumerate(disks):
        _check_keys(f"disks[{i}]", d, _DISK_SI)
    return rotor_from_si(disks=disks, bearings=bearings, seals=seals, supports=supports, name=name,
                         materials=materials, **shaft)


def _supports(table) -> Supports:
    _check_keys("[supports]", table, _SUPPORTS)
    return Supports(table.get("left", "free"), table.get("right", "free"))


# ---------------------------------------------------------------------------- writing
def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ModelError(f"cannot write non-finite value {v!r}")
        return repr(v)  # shortest repr that round-trips exactly
    if isinstance(v, str):
        return '"' + "".join(_ESCAPES.get(c) or (f"\\u{ord(c):04x}" if _control(c) else c) for c in v) + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {_value(x)}" for k, x in v.items()) + "}"
    raise ModelError(f"cannot write value {v!r} to TOML")


_ESCAPES = {"\\": "\\\\", '"': '\\"', "\b": "\\b", "\t": "\\t", "\n": "\\n", "\f": "\\f",
            "\r": "\\r"}


def _control(c):
    """Characters a TOML basic string must escape: U+0000-U+001F and DEL."""
    return ord(c) < 0x20 or ord(c) == 0x7F


def _end(end: EndSupport):
    return end.y if end.y == end.z else {"y": end.y, "z": end.z}


def dumps(rotor: Rotor) -> str:
    """TOML text of the dimensionless model (with ``[scales]`` when known).

    Bearing parameters equal to their model's default are left out; seals are written after the
    bearings. :func:`loads` reads the text back to an equal model.

    Parameters
    ----------
    rotor : Rotor
        The model to write.

    Returns
    -------
    str
        The model file's text, ending in a newline.

    Raises
    ------
    UsageError
        ``rotor`` is not a ritzedu Rotor.

    See Also
    --------
    save : write the text to a file.
    loads : read it back.

    Examples
    --------
    >>> import ritzedu as rz
    >>> print(rz.dumps(rz.load("lee2002")))  # doctest: +ELLIPSIS
    name = "lee2002"
    <BLANKLINE>
    [shaft]
    kappa_prime = 2738.0
    radius = 0.02499
    ...
    """
    if not isinstance(rotor, Rotor):
        from ..errors import UsageError

        raise UsageError(f"rotor = {_show(rotor)}: expected a ritzedu Rotor (see ritzedu.load)")
    shaft = rotor.shaft
    lines = [f"name = {_value(rotor.name)}", "", "[shaft]"]
    if shaft.is_stepped:  # kappa' and r follow from the reference section
        from .sections_io import sections_to_lines

        lines.append(f"reference = {shaft.reference}")
    else:
        lines += [f"kappa_prime = {_value(shaft.kappa_prime)}", f"radius = {_value(shaft.radius)}"]
    lines += [f"{k} = {_value(getattr(shaft, k))}" for k in _SHAFT_DAMPING if getattr(shaft, k)]
    if shaft.is_stepped:
        lines += sections_to_lines(shaft, _value)
    lines += ["", "[supports]", f"left = {_value(_end(rotor.supports.left))}",
              f"right = {_value(_end(rotor.supports.right))}"]
    if rotor.scales is not None:
        lines += ["", "[scales]"]
        for key in ("tau", "length", "flexural_rigidity"):
            value = getattr(rotor.scales, key)
            if value is not None:
                lines.append(f"{key} = {_value(value)}")
    for d in rotor.disks:
        lines += ["", "[[disks]]", f"x = {_value(d.x)}", f"mass_ratio = {_value(d.mass_ratio)}",
                  f"polar_gyration = {_value(d.polar_gyration)}",
                  f"transverse_gyration = {_value(d.transverse_gyration)}"]
        if d.name:
            lines.append(f"name = {_value(d.name)}")
    for b in sorted(rotor.bearings, key=lambda b: b.role != "bearing"):  # [[seals]] load after the bearings
        lines += ["", f"[[{b.role}s]]", f"x = {_value(b.x)}", f"model = {_value(b.model)}"]
        if b.name:
            lines.append(f"name = {_value(b.name)}")
        defaults = {p.name: p.default for p in b.model_class().parameters}
        for key, value in b.params.items():
            if defaults.get(key) is None or value != defaults[key]:
                lines.append(f"{key} = {_value(value)}")
    return "\n".join(lines) + "\n"


def save(rotor: Rotor, path) -> Path:
    """Write ``rotor`` to ``path`` as TOML (see :func:`dumps`); returns the path.

    The write is atomic: when it fails, an existing file at ``path`` is kept as it was.

    Parameters
    ----------
    rotor : Rotor
        The model to write.
    path : str or pathlib.Path
        The TOML file to write (created or replaced).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    UsageError
        ``rotor`` is not a ritzedu Rotor.
    ModelFileError
        ``path`` is not a usable path, or the file cannot be written.

    See Also
    --------
    dumps : the text written.
    load : read the file back.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> import ritzedu as rz
    >>> folder = tempfile.mkdtemp()
    >>> path = rz.save(rz.load("lee2002"), pathlib.Path(folder) / "rotor.toml")
    >>> rz.load(path).name
    'lee2002'
    """
    text = dumps(rotor)
    if not isinstance(path, (str, Path)) or not str(path).strip() or "\x00" in str(path):
        raise ModelFileError(f"path = {_show(path)}: expected the path of the TOML file to write")
    path = Path(path)
    from .._files import write_text

    write_text(path, text, "model file", ModelFileError)  # atomic: a failed write keeps the old file
    return path
