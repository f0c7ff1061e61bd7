"""Rotor files saved by ROSS (``ross.Rotor.save``), read into ritzedu's SI model (no ROSS needed).

A ROSS rotor file is a TOML (or JSON) file with a ``ross_version`` key, a ``[parameters]`` table and
one table per element, named ``"<Class>_<tag>"``. ``to_si`` maps it onto the SI model file of
docs/reference/model_files.rst (``units = "SI"``, ``[[shaft.sections]]``, ``[[disks]]``,
``[[bearings]]``, ``[[seals]]``); :func:`read` does so for a path; ``ritzedu.load`` and every command
line sub-command accept such a file directly, and ``ritzedu convert FILE -o MODEL.toml`` writes the
equivalent SI model file.

The map (ROSS 2.0 to 2.3; theory of both sides: docs/validation/ross.md)

* ``ShaftElement`` (node ``n``, ``L``, ``idl, odl, idr, odr`` in m, ``material`` rho, E, G_s): one
  section per node, in node order from x = 0; several elements on one node (ROSS's layered
  elements: a shaft inside a sleeve) become one section with layers, the innermost first (the base
  layer). ROSS computes each element's shear coefficient from its own Poisson ratio
  nu = E/(2 G_s) - 1 and mean diameter ratio r = (idl + idr)/(odl + odr) (Cowper's or Hutchinson's
  formula, ``shear_method_calc``); that number is written as the layer's ``shear_coefficient``, so
  ritzedu uses exactly ROSS's kappa. Refused: ``shear_effects``, ``rotary_inertia`` or
  ``gyroscopic`` false (ritzedu's shaft is always a Timoshenko shaft with rotary inertia and
  gyroscopic coupling), proportional damping ``alpha``/``beta``, an axial force or torque (they
  change the lateral stiffness, which ritzedu does not model), elements on one node of different
  lengths, and gaps in the node numbering.
* ``DiskElement`` (``m`` kg, ``Id`` and ``Ip`` kg m^2 at node ``n``): a disk at the node's
  position, ``transverse_inertia = Id``, ``polar_inertia = Ip``. ``PointMass`` with mx = my on a
  shaft node: a disk of that mass without inertia.
* ``BearingElement`` and ``SealElement`` (``kxx ... myx`` against ``frequency`` in rad/s, ROSS's
  spin speed): a ``tabulated`` bearing (``[[bearings]]``, or ``[[seals]]`` for a seal) with
  ``interpolation = "spline"`` and ``outside = "extrapolate"``: ROSS fits each column with
  ``scipy.interpolate.UnivariateSpline`` (s = number of rows, in SI units) and evaluates it at any
  speed, inside the table or not (ross/bearing_seal_element.py, ``_process_coefficient``). Constant
  coefficients (one row) become a ``linear`` bearing. ROSS's x is ritzedu's y, ROSS's y ritzedu's
  z, ROSS's spin axis z ritzedu's X: (x, y, z) -> (y, z, X) is a cyclic permutation, so both frames
  are right-handed and a positive spin turns +x to +y in ROSS, +y to +z in ritzedu. Both write
  the bearing force as F = -(K q + C q' + M q''), K[row = force, column = motion]: ROSS's kxy
  (x force per y motion) is ritzedu's kyz, kyx is kzy, and the signs carry over unchanged.
  Axial terms (kzz, czz, mzz) act on a degree of freedom ritzedu does not have; they are dropped
  with one warning when not zero (safe for the lateral analysis: ROSS's axial and lateral motion
  are uncoupled in these elements). ``n_link`` (a bearing on a support mass) is refused.
* Anything else (``MagneticBearingElement`` with its controller, ``BallBearingElement`` and the other
  bearings that save their physical inputs rather than coefficients, ``CouplingElement``,
  ``GearElement``, ...): refused with one line naming the element's tag. ROSS's own axial and
  torsional degrees of freedom are not part of ritzedu's model; for the elements above they are
  uncoupled from the lateral ones, so the lateral modes are the same.
"""

from __future__ import annotations

import math
import warnings
from collections import defaultdict

from ..errors import ModelError, ModelFileError, RitzeduWarning

__all__ = ["is_ross", "to_si", "read", "from_ross", "example_file", "SUPPORTED", "shear_coefficient", "node_positions"]

#: the ROSS file versions (``ross_version``) this reader knows, inclusive: (major, minor)
SUPPORTED = ((2, 0), (2, 3))

_COLUMNS = {"kxx": "kyy", "kxy": "kyz", "kyx": "kzy", "kyy": "kzz",
            "cxx": "cyy", "cxy": "cyz", "cyx": "czy", "cyy": "czz",
            "mxx": "myy", "mxy": "myz", "myx": "mzy", "myy": "mzz"}
_AXIAL = ("kzz", "czz", "mzz")
_BEARINGS = {"BearingElement": "bearings", "SealElement": "seals"}
_CLASS_HINTS = {
    "MagneticBearingElement": "an active magnetic bearing with its controller, which ritzedu does not model",
    "BallBearingElement": "its file keeps the ball-bearing inputs, not coefficients: load the rotor in ROSS "
                          "and convert it with ritzedu.from_ross(rotor), which reads the computed coefficients",
    "RollerBearingElement": "its file keeps the roller-bearing inputs, not coefficients: load the rotor in "
                            "ROSS and convert it with ritzedu.from_ross(rotor)",
    "CylindricalBearing": "its file keeps the journal-bearing inputs, not coefficients: load the rotor in "
                          "ROSS and convert it with ritzedu.from_ross(rotor)",
    "BearingFluidFlow": "its file keeps the fluid-film inputs, not coefficients: load the rotor in ROSS "
                        "and convert it with ritzedu.from_ross(rotor)",
    "CouplingElement": "a coupling (torsional and lateral spring between shafts), which ritzedu does not model",
    "GearElement": "a gear (a mesh couples torsion and lateral motion), which ritzedu does not model",
}
_KNOWN = ("ShaftElement", "DiskElement", "PointMass", *_BEARINGS)


def is_ross(data) -> bool:
    """True for the parsed TOML of a ROSS rotor file (it has a ``ross_version`` key)."""
    return isinstance(data, dict) and "ross_version" in data


def _version(value):
    if not isinstance(value, str):
        raise ModelFileError(f"ross_version = {value!r}: expected a version string such as '2.3.0'")
    try:
        parts = tuple(int(p) for p in value.split(".")[:2])
    except ValueError:
        raise ModelFileError(f"ross_version = {value!r}: not a version number (expected e.g. '2.3.0')") from None
    lo, hi = SUPPORTED
    if parts > hi:
        raise ModelFileError(f"ross_version = {value!r}: newer than the ROSS files ritzedu reads "
                             f"(ROSS {lo[0]}.{lo[1]} to {hi[0]}.{hi[1]}); save the rotor with ROSS "
                             f"{hi[0]}.{hi[1]}, or update ritzedu")
    if parts < lo:
        raise ModelFileError(f"ross_version = {value!r}: older than the ROSS files ritzedu reads "
                             f"(ROSS {lo[0]}.{lo[1]} to {hi[0]}.{hi[1]}); load it in ROSS {hi[0]}.{hi[1]} "
                             "and save it again")


def shear_coefficient(method, poisson, idl, odl, idr, odr, tag="") -> float:
    """ROSS's Timoshenko shear coefficient of a (tapered, hollow) element (ross/shaft_element.py):
    Cowper's (``"cowper"``) or Hutchinson's (``"hutchinson"``) formula for a hollow circle with
    the mean diameter ratio r = (idl + idr)/(odl + odr) and Poisson's ratio ``poisson``."""
    r2 = ((idl + idr) / (odl + odr)) ** 2
    r12 = (1 + r2) ** 2
    nu = poisson
    if method == "cowper":
        return 6 * r12 * (1 + nu) / (r12 * (7 + 6 * nu) + r2 * (20 + 12 * nu))
    if method == "hutchinson":
        return 6 * r12 * (1 + nu) / (r12 * (7 + 12 * nu + 4 * nu**2) + 4 * r2 * (5 + 6 * nu + 2 * nu**2))
    raise ModelFileError(f"{tag}: shear_method_calc = {method!r}: expected 'cowper' or 'hutchinson' "
                     "(the two ROSS computes)")


def _elements(data):
    """``[(class, tag, table)]`` of a ROSS file's element tables, in file order."""
    out = []
    for key, value in data.items():
        if key in ("ross_version", "parameters") or key.startswith("_"):
            continue
        if not isinstance(value, dict):
            raise ModelFileError(f"{key!r}: expected an element table, got {value!r}")
        cls = key.split("_")[0]
        tag = value.get("tag", key[len(cls) + 1:])
        out.append((cls, str(tag), value))
    return out


def _need(cls, tag, table, key):
    if key not in table:
        raise ModelFileError(f"{cls} {tag!r}: missing {key!r}")
    return table[key]


def _number(cls, tag, table, key, default=None):
    value = table.get(key, default) if default is not None else _need(cls, tag, table, key)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ModelFileError(f"{cls} {tag!r}: {key} = {value!r}: expected a finite number")
    return float(value)


def node_positions(shaft_elements):
    """Node positions (m) from ROSS shaft elements ``(tag, table)``: node n starts where the elements
    on node n-1 end. Returns ``(positions, by_node)``; refuses gaps and unequal lengths on a node."""
    by_node = defaultdict(list)
    for tag, table in shaft_elements:
        n = table.get("n")
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ModelFileError(f"ShaftElement {tag!r}: n = {n!r}: expected a node number >= 0")
        by_node[n].append((tag, table))
    if not by_node:
        raise ModelFileError("no ShaftElement: a ROSS rotor needs at least one shaft element")
    nodes = sorted(by_node)
    if nodes != list(range(nodes[-1] + 1)):
        missing = sorted(set(range(nodes[-1] + 1)) - set(nodes))
        raise ModelFileError(f"shaft elements: no element starts at node {missing[0]} (nodes must run "
                             f"0, 1, ..., {nodes[-1]} without gaps)")
    x = [0.0]
    for n in nodes:
        group = by_node[n]
        lengths = [_number("ShaftElement", t, e, "L") for t, e in group]
        if lengths[0] <= 0:
            raise ModelFileError(f"ShaftElement {group[0][0]!r}: L = {lengths[0]!r}: must be > 0 (m)")
        for (t, _), length in zip(group[1:], lengths[1:]):
            if not math.isclose(length, lengths[0], rel_tol=1e-9):
                raise ModelFileError(f"ShaftElement {t!r}: L = {length!r} on node {n}, where ShaftElement "
                                     f"{group[0][0]!r} has L = {lengths[0]!r}: elements on one node overlap "
                                     "and must have the same length (split the longer one)")
        x.append(x[-1] + lengths[0])
    return x, by_node


def _material(tag, table, materials):
    mat = _need("ShaftElement", tag, table, "material")
    if not isinstance(mat, dict):
        raise ModelFileError(f"ShaftElement {tag!r}: material = {mat!r}: expected a table (rho, E, G_s)")
    rho = _number("ShaftElement", tag, mat, "rho")
    E = _number("ShaftElement", tag, mat, "E")
    if "G_s" in mat:
        G = _number("ShaftElement", tag, mat, "G_s")
    else:
        G = E / (2 * (1 + _number("ShaftElement", tag, mat, "Poisson")))
    props = {"density": rho, "youngs_modulus": E, "shear_modulus": G}
    name = str(mat.get("name") or "material")
    base, i = name, 1
    while name in materials and materials[name] != props:  # same name, other values: keep both
        i += 1
        name = f"{base}_{i}"
    materials[name] = props
    return name, E / (2 * G) - 1


def _layer(tag, e, materials):
    for flag in ("shear_effects", "rotary_inertia", "gyroscopic"):
        if e.get(flag, True) is not True:
            raise ModelFileError(f"ShaftElement {tag!r}: {flag} = {e[flag]!r}: ritzedu's shaft is a Timoshenko "
                                 "shaft with shear, rotary inertia and gyroscopic coupling; set it true in ROSS")
    for key in ("alpha", "beta"):
        if _number("ShaftElement", tag, e, key, 0.0) != 0.0:
            raise ModelFileError(f"ShaftElement {tag!r}: {key} = {e[key]!r}: ROSS's proportional damping "
                                 "has no equivalent in ritzedu (its shaft damping is external_damping, "
                                 "internal_damping); set it to 0")
    for key in ("axial_force", "torque"):
        if _number("ShaftElement", tag, e, key, 0.0) != 0.0:
            raise ModelFileError(f"ShaftElement {tag!r}: {key} = {e[key]!r}: an axial force or torque changes "
                                 "the lateral stiffness, which ritzedu does not model; it must be 0")
    d = {k: _number("ShaftElement", tag, e, k) for k in ("idl", "odl", "idr", "odr")}
    for side in "lr":
        if not 0 <= d[f"id{side}"] < d[f"od{side}"]:
            raise ModelFileError(f"ShaftElement {tag!r}: id{side} = {d[f'id{side}']!r}, od{side} = "
                                 f"{d[f'od{side}']!r}: need 0 <= inner < outer diameter (m)")
    material, nu = _material(tag, e, materials)
    kappa = shear_coefficient(e.get("shear_method_calc", "cowper"), nu, d["idl"], d["odl"], d["idr"],
                              d["odr"], f"ShaftElement {tag!r}")
    same = lambda a, b: a if a == b else [a, b]  # noqa: E731
    layer = {"outer_diameter": same(d["odl"], d["odr"])}
    if d["idl"] or d["idr"]:
        layer["inner_diameter"] = same(d["idl"], d["idr"])
    layer.update(material=material, shear_coefficient=kappa)
    return layer, (d["idl"] + d["idr"], d["odl"] + d["odr"])


def _sections(shaft_elements, materials):
    x, by_node = node_positions(shaft_elements)
    sections = []
    for n in sorted(by_node):
        layers = sorted((_layer(t, e, materials) + (t,) for t, e in by_node[n]), key=lambda item: item[1])
        (base, _, tag), rest = layers[0], layers[1:]
        # length as written, not x[n+1] - x[n]; the name lists the elements, base layer first
        section = {"length": float(by_node[n][0][1]["L"]), **base, "name": " + ".join([tag] + [t for *_, t in rest])}
        if rest:
            section["layers"] = [layer for layer, _, _ in rest]
        sections.append(section)
    return x, sections


def _node(cls, tag, table, x):
    n = table.get("n")
    if isinstance(n, bool) or not isinstance(n, int) or not 0 <= n < len(x):
        raise ModelFileError(f"{cls} {tag!r}: n = {n!r}: not a shaft node (the shaft has nodes 0 to {len(x) - 1})")
    return x[n]


def _column(cls, tag, table, key, rows):
    value = table.get(key, 0.0)
    values = value if isinstance(value, list) else [value] * rows
    if len(values) != rows:
        raise ModelFileError(f"{cls} {tag!r}: {key} has {len(values)} values but frequency has {rows}; "
                             "every coefficient needs one value per frequency")
    for v in values:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ModelFileError(f"{cls} {tag!r}: {key} = {value!r}: expected finite numbers")
    return [float(v) for v in values]


def _bearing(cls, tag, table, x):
    if table.get("n_link") is not None:
        raise ModelFileError(f"{cls} {tag!r}: n_link = {table['n_link']!r}: a bearing on a support mass "
                             "(a node off the shaft); ritzedu's bearings connect the shaft to ground")
    pos = _node(cls, tag, table, x)
    freq = table.get("frequency")
    rows = len(freq) if isinstance(freq, list) else 1
    cols = {}
    for key in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy", "mxx", "mxy", "myx", "myy", *_AXIAL):
        if key in ("kyy", "cyy", "myy") and key not in table:  # ROSS: kyy=None means kyy = kxx
            cols[key] = cols[key[0] + "xx"]
        else:
            cols[key] = _column(cls, tag, table, key, rows)
    axial = [k for k in _AXIAL if any(cols[k])]
    if axial:
        warnings.warn(f"{cls} {tag!r}: axial {', '.join(axial)} dropped: they act on ROSS's axial degree of "
                      "freedom, which ritzedu does not have (safe for lateral analysis)", RitzeduWarning,
                      stacklevel=4)
    out = {"x": pos, "name": tag}
    varying = rows > 1 and any(len(set(v)) > 1 for k, v in cols.items() if k not in _AXIAL)
    if not varying:
        out["model"] = "linear"
        if any(cols[k][0] for k in ("mxx", "mxy", "myx", "myy")):
            out["model"] = "tabulated"  # linear has no added mass: a one-row table
            out["speeds"] = [0.0]
            out.update({_COLUMNS[k]: [v[0]] for k, v in cols.items() if k in _COLUMNS})
        else:
            out.update({_COLUMNS[k]: v[0] for k, v in cols.items() if k in _COLUMNS and k[0] != "m" and v[0]})
            out.setdefault("kyy", 0.0)
            out.setdefault("kzz", 0.0)
        return out
    speeds = [float(f) for f in freq]
    if any(b <= a for a, b in zip(speeds, speeds[1:])):
        raise ModelFileError(f"{cls} {tag!r}: frequency = {freq!r}: must increase strictly (rad/s)")
    out.update(model="tabulated", speeds=speeds)
    for k, v in cols.items():
        if k in _COLUMNS and (any(v) or _COLUMNS[k] in ("kyy", "kzz")):
            out[_COLUMNS[k]] = v
    out.update(interpolation="spline", outside="extrapolate")
    return out


def to_si(data: dict, name: str = "rotor") -> dict:
    """The SI model dict (the layout of an SI model file) of a parsed ROSS rotor file.

    Raises :class:`~ritzedu.errors.ModelFileError` with one line naming the element and what would be
    right for whatever does not map; warns (RitzeduWarning) for what is dropped as safe.
    """
    if not is_ross(data):
        raise ModelFileError("not a ROSS rotor file (no ross_version key)")
    _version(data["ross_version"])
    params = data.get("parameters", {})
    if isinstance(params, dict) and params.get("tag"):
        name = str(params["tag"])
    elements = _elements(data)
    for cls, tag, _ in elements:
        if cls not in _KNOWN:
            why = _CLASS_HINTS.get(cls, "an element class ritzedu does not know")
            raise ModelFileError(f"{cls} {tag!r}: not mapped: {why}")
    materials = {}
    x, sections = _sections([(t, e) for c, t, e in elements if c == "ShaftElement"], materials)
    out = {"units": "SI", "name": name, "materials": materials, "shaft": {"sections": sections},
           "supports": {"left": "free", "right": "free"}, "disks": [], "bearings": [], "seals": []}
    for cls, tag, e in elements:
        if cls == "DiskElement":
            out["disks"].append({"x": _node(cls, tag, e, x), "mass": _number(cls, tag, e, "m"),
                                 "polar_inertia": _number(cls, tag, e, "Ip", 0.0),
                                 "transverse_inertia": _number(cls, tag, e, "Id", 0.0), "name": tag})
        elif cls == "PointMass":
            mx, my = (_number(cls, tag, e, k, e.get("m", 0.0)) for k in ("mx", "my"))
            if mx != my:
                raise ModelFileError(f"PointMass {tag!r}: mx = {mx!r}, my = {my!r}: ritzedu's disks have one "
                                     "mass for both directions")
            out["disks"].append({"x": _node(cls, tag, e, x), "mass": mx, "name": tag})
        elif cls in _BEARINGS:
            out[_BEARINGS[cls]].append(_bearing(cls, tag, e, x))
    for key in ("disks", "bearings", "seals"):
        if not out[key]:
            del out[key]
    return out


def read(path) -> dict:
    """``to_si`` of the ROSS rotor file at ``path`` (TOML, or JSON as ROSS also writes)."""
    import json
    import tomllib
    from pathlib import Path

    from .._files import read_bounded
    from .io import _MAX_FILE_BYTES

    path = Path(path)
    data = read_bounded(path, _MAX_FILE_BYTES, f"ROSS file {str(path)!r}")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise ModelFileError(f"ROSS file {str(path)!r}: not UTF-8 text; save it with UTF-8 encoding") from None
    try:
        data = json.loads(text) if path.suffix.lower() == ".json" else tomllib.loads(text)
    except (ValueError, tomllib.TOMLDecodeError) as exc:
        raise ModelFileError(f"{path}: not a valid ROSS file: {exc}") from None
    try:
        return to_si(data, name=path.stem)
    except ModelError as exc:
        raise ModelFileError(f"{path}: {exc}") from None


def example_file(name: str = "compressor_example.toml"):
    """The path of an example rotor file that ROSS ships (``ross/tests/data/NAME``, e.g. its compressor).

    ROSS is found without importing it; ritzedu does not copy ROSS's files (ROSS is Apache-2.0
    licensed), so the file comes with an installed ROSS (``pip install ross-rotordynamics``; the
    ``test`` and ``lessons`` extras install it). Raises :class:`~ritzedu.errors.ModelFileError`
    naming the fix when ROSS or the file is missing.
    """
    import importlib.util
    from pathlib import Path

    spec = importlib.util.find_spec("ross")
    if spec is None or not spec.submodule_search_locations:
        raise ModelFileError(f"ROSS's example {name!r} comes with ROSS, which is not installed: "
                             "pip install ross-rotordynamics")
    path = Path(list(spec.submodule_search_locations)[0]) / "tests" / "data" / name
    if not path.is_file():
        raise ModelFileError(f"ROSS (at {path.parent.parent.parent}) has no example file {name!r} in tests/data")
    return path


def from_ross(rotor, name="rotor"):
    """A ritzedu :class:`~ritzedu.model.Rotor` from a live ``ross.Rotor`` (needs ROSS installed).

    Reads the element objects (so bearings whose files keep only their physical inputs, e.g.
    ``BallBearingElement``, convert too, through the coefficients ROSS computed) into the
    layout of a ROSS file and maps it as ``to_si`` does: the SI shaft, disks and bearings
    are made dimensionless by the scales of docs/theory/scaling.md, Eq. (1.1), which the rotor
    keeps (``rotor.scales``), so speeds in units work on it.

    Parameters
    ----------
    rotor : ross.Rotor
        A rotor built with ROSS (``pip install ross-rotordynamics``).
    name : str, default "rotor"
        The model's name (a ``tag`` in the ROSS parameters takes precedence).

    Returns
    -------
    Rotor
        The dimensionless ritzedu model, with its SI scales.

    Raises
    ------
    ModelError
        ROSS is not installed, or ``rotor`` is not a ``ross.Rotor``.
    ModelFileError
        An element that does not map onto the model (one line naming the element and what would
        be right); what is dropped as safe is a RitzeduWarning instead.

    See Also
    --------
    load : reads a ROSS rotor saved as JSON as well.
    modal : analyse the converted rotor.

    Examples
    --------
    Not run in the test suite: importing ROSS takes several seconds.

    >>> import ross  # doctest: +SKIP
    >>> import ritzedu as rz
    >>> rotor = rz.from_ross(ross.rotor_example(), name="ross example")  # doctest: +SKIP
    >>> rz.modal(rotor, rz.rpm(3000)).frequencies_in("Hz")[:2]  # doctest: +SKIP
    """
    from .ross_live import rotor_tables
    from .io import loads_dict

    return loads_dict(to_si(rotor_tables(rotor), name=name), source=f"ross.Rotor {name!r}")
