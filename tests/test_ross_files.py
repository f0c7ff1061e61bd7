"""ROSS rotor files (ritzedu.model.ross): the map onto the SI layout, its refusals and warnings, the
TOML writer, ``ritzedu convert``. Reference values: ROSS's own formulas (Cowper's shear
coefficient, ross/shaft_element.py) and the element tables as written; no ROSS install needed."""

import copy
import tomllib
import warnings

import pytest

from ritzedu.cli import main
from ritzedu.errors import ModelFileError, RitzeduWarning
from ritzedu.model import ross
from ritzedu.model.si_toml import dumps_si

STEEL = {"name": "steel", "rho": 7810.0, "E": 211e9, "G_s": 81.2e9}
SOFT = {"name": "soft", "rho": 7810.0, "E": 6894.75, "G_s": 6894.75}


def _shaft(n, tag, L, od, id_=0.0, material=STEEL, **extra):
    return {"n": n, "L": L, "idl": id_, "odl": od, "idr": id_, "odr": od, "axial_force": 0, "torque": 0,
            "shear_effects": True, "rotary_inertia": True, "gyroscopic": True, "shear_method_calc": "cowper",
            "tag": tag, "alpha": 0.0, "beta": 0.0, "material": dict(material), **extra}


def small():
    """A ROSS 2.3 file's tables: 3 nodes, a sleeve on node 1, a disk, a tabulated bearing, a constant seal."""
    table = {"frequency": [100.0, 200.0, 300.0, 400.0], "kxx": [1e7, 1.1e7, 1.2e7, 1.3e7],
             "kyy": [2e7, 2.1e7, 2.2e7, 2.3e7], "kxy": [1e5, 2e5, 3e5, 4e5], "kyx": [-1e5, -2e5, -3e5, -4e5],
             "cxx": [1e3] * 4, "cyy": [2e3] * 4, "cxy": [0] * 4, "cyx": [0] * 4, "kzz": [0] * 4, "czz": [0] * 4,
             "mxx": [0] * 4, "mxy": [0] * 4, "myx": [0] * 4, "myy": [0] * 4, "mzz": [0] * 4}
    return {
        "ross_version": "2.3.0", "parameters": {},
        "ShaftElement_s0": _shaft(0, "s0", 0.2, 0.05),
        "ShaftElement_s1": _shaft(1, "s1", 0.3, 0.06),
        "ShaftElement_s1b": _shaft(1, "s1b", 0.3, 0.10, 0.06, SOFT),
        "ShaftElement_s2": _shaft(2, "s2", 0.25, 0.05),
        "DiskElement_d": {"n": 2, "m": 5.0, "Id": 0.02, "Ip": 0.04, "tag": "d"},
        "BearingElement_b0": {"n": 0, "tag": "b0", **table},
        "SealElement_s": {"n": 1, "tag": "s", "kxx": 1e6, "kyy": 1e6, "kxy": 2e5, "kyx": -2e5, "cxx": 50.0,
                          "cyy": 50.0},
    }


def test_sections_layers_and_positions():
    d = ross.to_si(small(), name="small")
    s = d["shaft"]["sections"]
    assert [x["length"] for x in s] == [0.2, 0.3, 0.25]
    assert s[1]["outer_diameter"] == 0.06 and "inner_diameter" not in s[1]
    (sleeve,) = s[1]["layers"]  # the sleeve on node 1, innermost layer first
    assert sleeve == {"outer_diameter": 0.10, "inner_diameter": 0.06, "material": "soft",
                      "shear_coefficient": pytest.approx(ross.shear_coefficient("cowper", -0.5, 0.06, 0.1, 0.06, 0.1))}
    assert s[1]["name"] == "s1 + s1b"
    nu = 211e9 / (2 * 81.2e9) - 1
    assert s[0]["shear_coefficient"] == pytest.approx(6 * (1 + nu) / (7 + 6 * nu), rel=1e-14)  # Cowper, solid
    assert d["materials"]["steel"] == {"density": 7810.0, "youngs_modulus": 211e9, "shear_modulus": 81.2e9}
    assert d["disks"] == [{"x": pytest.approx(0.5), "mass": 5.0, "polar_inertia": 0.04,
                           "transverse_inertia": 0.02, "name": "d"}]


def test_bearing_axes_and_tables():
    d = ross.to_si(small())
    (b,) = d["bearings"]
    assert b["model"] == "tabulated" and b["interpolation"] == "spline" and b["outside"] == "extrapolate"
    assert b["speeds"] == [100.0, 200.0, 300.0, 400.0] and b["x"] == 0.0
    # ROSS x -> y, y -> z: kxx -> kyy, kyy -> kzz, kxy (x force per y motion) -> kyz, kyx -> kzy
    assert b["kyy"][0] == 1e7 and b["kzz"][0] == 2e7 and b["kyz"][3] == 4e5 and b["kzy"][3] == -4e5
    assert b["cyy"] == [1e3] * 4 and b["czz"] == [2e3] * 4 and "cyz" not in b and "myy" not in b
    (s,) = d["seals"]  # constant: a linear seal
    assert s == {"x": pytest.approx(0.2), "name": "s", "model": "linear", "kyy": 1e6, "kyz": 2e5,
                 "kzy": -2e5, "kzz": 1e6, "cyy": 50.0, "czz": 50.0}


def test_ross_default_kyy_is_kxx():
    data = small()
    del data["SealElement_s"]["kyy"]
    assert ross.to_si(data)["seals"][0]["kzz"] == 1e6


def test_axial_coefficients_dropped_with_one_warning():
    data = small()
    data["BearingElement_b0"]["kzz"] = [5e6] * 4
    with pytest.warns(RitzeduWarning, match=r"BearingElement 'b0': axial kzz dropped.*safe for lateral"):
        d = ross.to_si(data)
    assert "kzz" in d["bearings"][0]  # the lateral kzz (ROSS kyy) stays


def test_no_warning_for_a_clean_file():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ross.to_si(small())


@pytest.mark.parametrize("change, message", [
    (lambda d: d.update(ross_version="3.0.0"), r"ross_version = '3.0.0': newer than the ROSS files ritzedu reads"),
    (lambda d: d.update(ross_version="2.4.1"), r"newer than .*ROSS 2.0 to 2.3"),
    (lambda d: d.update(ross_version="1.5.0"), r"older than the ROSS files ritzedu reads"),
    (lambda d: d.update(ross_version="unknown"), r"not a version number"),
    (lambda d: d.update({"MagneticBearingElement_amb": {"n": 1, "tag": "amb"}}),
     r"MagneticBearingElement 'amb': not mapped: an active magnetic bearing with its controller"),
    (lambda d: d.update({"BallBearingElement_bb": {"n": 1, "tag": "bb"}}), r"'bb'.*ritzedu.from_ross"),
    (lambda d: d.update({"FancyElement_f": {"n": 1, "tag": "f"}}),
     r"FancyElement 'f': not mapped: an element class ritzedu does not know"),
    (lambda d: d["ShaftElement_s0"].update(shear_effects=False), r"ShaftElement 's0': shear_effects = False"),
    (lambda d: d["ShaftElement_s2"].update(gyroscopic=False), r"'s2': gyroscopic = False"),
    (lambda d: d["ShaftElement_s2"].update(axial_force=1000.0), r"'s2': axial_force = 1000.0.*must be 0"),
    (lambda d: d["ShaftElement_s2"].update(torque=5.0), r"'s2': torque = 5.0"),
    (lambda d: d["ShaftElement_s2"].update(alpha=0.1), r"'s2': alpha = 0.1: ROSS's proportional damping"),
    (lambda d: d["ShaftElement_s1b"].update(L=0.31), r"'s1b': L = 0.31 on node 1.*same length"),
    (lambda d: d["ShaftElement_s2"].update(n=3), r"no element starts at node 2"),
    (lambda d: d["ShaftElement_s2"].update(shear_method_calc="magic"), r"shear_method_calc = 'magic'"),
    (lambda d: d["DiskElement_d"].update(n=7), r"DiskElement 'd': n = 7: not a shaft node.*0 to 3"),
    (lambda d: d["BearingElement_b0"].update(n_link=9), r"'b0': n_link = 9: a bearing on a support mass"),
    (lambda d: d["BearingElement_b0"].update(kxy=[1.0, 2.0]), r"'b0': kxy has 2 values but frequency has 4"),
    (lambda d: d["BearingElement_b0"].update(frequency=[1.0, 3.0, 2.0, 4.0]), r"'b0': frequency .*increase"),
    (lambda d: d["ShaftElement_s0"].update(idl=0.06), r"'s0': idl = 0.06, odl = 0.05"),
])
def test_refusals_name_the_element(change, message):
    data = copy.deepcopy(small())
    change(data)
    with pytest.raises(ModelFileError, match=message) as info:
        ross.to_si(data)
    assert "\n" not in str(info.value)


def test_writer_round_trip():
    d = ross.to_si(small(), name="small")
    text = dumps_si(d, "a header\nof two lines")
    assert text.startswith("# a header\n# of two lines\n")
    assert tomllib.loads(text) == d
    assert "[[shaft.sections.layers]]" in text and "[materials.steel]" in text and "[[seals]]" in text


def _write_ross(tmp_path, data, name="rotor.toml"):
    path = tmp_path / name
    path.write_text(dumps_si(data), encoding="utf-8")  # the generic writer writes ROSS's layout too
    return path


def test_cli_convert(tmp_path, capsys):
    src = _write_ross(tmp_path, small())
    assert main(["convert", str(src), "-o", str(tmp_path / "si.toml")]) == 0
    out, err = capsys.readouterr()
    assert "3 sections, 1 disks, 1 bearings, 1 seals" in out and not err
    assert tomllib.loads((tmp_path / "si.toml").read_text()) == ross.to_si(small(), name="rotor")
    assert main(["convert", str(src)]) == 0 and 'units = "SI"' in capsys.readouterr().out


@pytest.mark.parametrize("change, message", [
    (lambda d: d.update(ross_version="9.0.0"), "newer than the ROSS files ritzedu reads"),
    (lambda d: d.update({"GearElement_g": {"n": 1, "tag": "g"}}), "GearElement 'g': not mapped"),
])
def test_cli_refuses_in_one_line(tmp_path, capsys, change, message):
    data = small()
    change(data)
    src = _write_ross(tmp_path, data)
    for argv in (["convert", str(src), "-o", str(tmp_path / "si.toml")], ["modal", str(src), "--speed", "1"]):
        assert main(argv) == 2
        out, err = capsys.readouterr()
        assert err.count("\n") == 1 and err.startswith("ritzedu: error: ") and message in err
    assert not (tmp_path / "si.toml").exists()


def test_cli_convert_output_checks(tmp_path, capsys):
    src = _write_ross(tmp_path, small())
    before = src.read_bytes()
    assert main(["convert", str(src), "-o", str(src)]) == 2
    err = capsys.readouterr().err
    # the check every command shares (an output never replaces an input): it names -o and says why
    assert "-o" in err and "would write over its own input" in err and len(err.strip().splitlines()) == 1
    assert src.read_bytes() == before
    assert main(["convert", str(src), "-o", str(tmp_path / "x.txt")]) == 2
    assert "ends in .toml" in capsys.readouterr().err


def test_json_ross_file_is_read(tmp_path):
    import json

    import ritzedu as rz

    path = tmp_path / "rotor.json"
    path.write_text(json.dumps(small()))
    assert ross.read(path) == ross.to_si(small(), name="rotor")
    assert rz.load(path) == rz.load(_write_ross(tmp_path, small()))
    (tmp_path / "other.json").write_text("{}")
    with pytest.raises(ModelFileError, match="a JSON file is read only as a ROSS rotor file"):
        rz.load(tmp_path / "other.json")


def test_load_reads_a_ross_file_as_its_converted_model(tmp_path, capsys):
    """rz.load of the ROSS file and of the file `ritzedu convert` wrote give the same Rotor; the
    stepped shaft's properties follow the sections (lengths and positions in m)."""
    import ritzedu as rz

    src = _write_ross(tmp_path, small())
    assert main(["convert", str(src), "-o", str(tmp_path / "si.toml")]) == 0
    capsys.readouterr()
    rotor = rz.load(src)
    assert rotor == rz.load(tmp_path / "si.toml")
    L = rotor.scales.length
    assert L == pytest.approx(0.75) and len(rotor.shaft.sections) == 3
    assert [round(b.x * L, 12) for b in rotor.bearings] == [0.0, 0.2]  # the bearing, then the seal
    assert [b.role for b in rotor.bearings] == ["bearing", "seal"]
    assert rotor.disks[0].x * L == pytest.approx(0.5)  # node 2: where element s2 starts
    assert main(["modal", str(src), "--speed", "1", "--basis", "piecewise-legendre", "--terms", "12"]) == 0


def test_example_file_finds_ross_data_without_importing_ross(monkeypatch):
    import importlib.util
    import sys

    if importlib.util.find_spec("ross") is not None:
        was_imported = "ross" in sys.modules
        path = ross.example_file()
        assert path.name == "compressor_example.toml" and path.is_file()
        assert ("ross" in sys.modules) == was_imported  # found, not imported
        assert ross.is_ross(tomllib.loads(path.read_text(encoding="utf-8")))
        with pytest.raises(ModelFileError, match="no example file 'nope.toml'"):
            ross.example_file("nope.toml")
    monkeypatch.setattr(importlib.util, "find_spec", lambda name: None)
    with pytest.raises(ModelFileError, match="pip install ross-rotordynamics"):
        ross.example_file()
