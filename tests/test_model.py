"""The rotor model, the SI constructor and model files (TOML round trip, clear errors)."""

import math

import pytest

import ritzedu as rz
from ritzedu.errors import ModelError, ModelFileError


def test_lee2002_is_the_papers_rotor(lee2002):
    # docs/theory/example.md: Fig. 2 of the paper
    assert lee2002.shaft.kappa_prime == 2738.0
    assert [b.x for b in lee2002.bearings] == [0.0, 0.5]
    (disk,) = lee2002.disks
    assert (disk.x, disk.mass_ratio, disk.polar_gyration, disk.transverse_gyration) == (1.0, 0.4775, 0.07303, 0.05164)
    for b in lee2002.bearings:
        assert b.params["kyy"] == 407.4 and b.params["kzz"] == 651.9
        assert b.params["cyy"] == b.params["czz"] == 5.093
        assert b.params["kyz"] == b.params["kzy"] == 0.0
    # Eq. (5) with kappa = 10/9, nu = 0.3 gives r = 0.02499
    r = math.sqrt(2 * (10 / 9) / (1.3 * 2738.0))
    assert lee2002.shaft.radius == pytest.approx(r, rel=1e-3)
    assert lee2002.scales.tau == 0.0016


def test_round_trip_is_lossless(lee2002, tmp_path):
    path = rz.save(lee2002, tmp_path / "lee.toml")
    again = rz.load(path)
    assert again == lee2002
    assert rz.load(rz.save(again, tmp_path / "lee2.toml")) == again


def test_round_trip_per_plane_supports_and_awkward_floats(tmp_path):
    rotor = rz.Rotor(
        rz.Shaft(1234.5678901234567, 0.1 + 0.2),
        (rz.Disk(1 / 3, 0.1, 0.0, 1e-7, name="disk A"),),
        (rz.Bearing(2 / 3, "linear", {"kyy": 1.0, "kyz": -0.25, "czz": 1e-300}),),
        rz.Supports({"y": "pinned", "z": "free"}, "clamped"),
        name='odd "name"',
    )
    text = rz.dumps(rotor)
    assert rz.loads(text) == rotor
    assert "left = {y = \"pinned\", z = \"free\"}" in text


def test_si_constructor_scales():
    # independent hand computation of docs/theory/scaling.md and Eq. 5
    L, d, E, rho, nu, kappa = 1.2, 0.05, 2.0e11, 7800.0, 0.3, 0.9
    rotor = rz.Rotor.from_si(
        length=L, diameter=d, youngs_modulus=E, density=rho, poisson_ratio=nu, shear_coefficient=kappa,
        disks=[{"x": 0.6, "mass": 10.0, "polar_inertia": 0.05, "transverse_inertia": 0.03}],
        bearings=[{"x": 0.0, "model": "linear", "kyy": 1e7, "kzz": 2e7, "cyy": 1e3},
                  {"x": L, "model": "isotropic", "k": 5e6}],
    )
    A = math.pi * d**2 / 4
    I = math.pi * d**4 / 64
    G = E / (2 * (1 + nu))
    tau = math.sqrt(rho * A * L**4 / (E * I))
    assert rotor.scales.tau == pytest.approx(tau, rel=1e-14)
    assert rotor.shaft.kappa_prime == pytest.approx(kappa * G * A * L**2 / (E * I), rel=1e-14)
    assert rotor.shaft.kappa_prime == pytest.approx(2 * kappa / ((1 + nu) * rotor.shaft.radius**2), rel=1e-12)
    assert rotor.shaft.radius == pytest.approx(d / 2 / L, rel=1e-14)
    disk = rotor.disks[0]
    assert disk.x == pytest.approx(0.5)
    assert disk.mass_ratio == pytest.approx(10.0 / (rho * A * L))
    assert disk.polar_gyration == pytest.approx(math.sqrt(0.05 / 10.0) / L)
    b0, b1 = rotor.bearings
    assert b0.params["kyy"] == pytest.approx(1e7 * L**3 / (E * I))
    assert b0.params["cyy"] == pytest.approx(1e3 * L**3 / (tau * E * I))
    assert b1.x == 1.0 and b1.params["k"] == pytest.approx(5e6 * L**3 / (E * I))
    # speeds convert with tau only
    assert rotor.scales.rpm(1.0) == pytest.approx(60 / (2 * math.pi * tau))


def test_si_file_loads_and_round_trips(tmp_path):
    text = """
units = "SI"
name = "si rotor"
[shaft]
length = 1.0
diameter = 0.04
youngs_modulus = 2.1e11
shear_modulus = 8.1e10
density = 7850.0
[[disks]]
x = 0.5
mass = 5.0
polar_inertia = 0.02
transverse_inertia = 0.01
[[bearings]]
x = 0.0
model = "isotropic"
k = 1.0e6
c = 100.0
[[bearings]]
x = 1.0
model = "isotropic"
k = 1.0e6
"""
    rotor = rz.loads(text)
    assert rotor.scales is not None and rotor.scales.length == 1.0
    assert rz.load(rz.save(rotor, tmp_path / "si.toml")) == rotor


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda: rz.Disk(1.5, 0.1), ["x", "[0, 1]"]),
        (lambda: rz.Disk(0.5, 0.0), ["mass_ratio", "positive"]),
        (lambda: rz.Disk(0.5, float("nan")), ["mass_ratio", "finite"]),
        (lambda: rz.Shaft(-1.0, 0.02), ["kappa_prime", "positive"]),
        (lambda: rz.Shaft(100.0, float("inf")), ["radius", "finite"]),
        (lambda: rz.Bearing(-0.1, "linear", {"kyy": 1.0}), ["x", "[0, 1]"]),
        (lambda: rz.Bearing(0.1, "linear", {"kyy": -1.0}), ["kyy", ">= 0"]),
        (lambda: rz.Bearing(0.1, "linear", {"kxx": 1.0}), ["kxx", "kyy"]),
        (lambda: rz.Bearing(0.1, "isotropic", {}), ["missing", "'k'"]),
        (lambda: rz.Supports("hinged", "free"), ["hinged", "pinned"]),
    ],
)
def test_bad_values_name_the_field(make, words):
    with pytest.raises(ValueError) as info:
        make()
    assert isinstance(info.value, ModelError)
    for word in words:
        assert word in str(info.value)


def test_unknown_bearing_model_lists_available():
    with pytest.raises(ValueError, match="unknown bearing model 'magnetic'.*isotropic.*linear"):
        rz.Bearing(0.1, "magnetic", {})


@pytest.mark.parametrize(
    "snippet, words",
    [
        ("[shaft]\nkappa_prime = 1.0\nradius = 0.1\nradious = 2\n", ["radious", "did you mean 'radius'"]),
        ("[shaft]\nkappa_prime = 1.0\nradius = 0.1\n[[disks]]\nx = 0.5\nmass = 1.0\n", ["disks[0]", "mass"]),
        ("[shaft]\nkappa_prime = 1.0\nradius = 0.1\n[[disks]]\nx = 2.0\nmass_ratio = 1.0\n", ["disks[0].x", "[0, 1]"]),
        ("[shaft]\nkappa_prime = 1.0\n", ["missing", "radius"]),
        ("[shaft]\nkappa_prime = 1.0\nradius = 0.1\n[[bearings]]\nx = 0.0\nmodel = 'linear'\nkyy = 'stiff'\n",
         ["bearings[0]", "kyy", "real number"]),
        ("[shaft]\nkappa_prime = 1.0\nradius = 0.1\n[[bearings]]\nx = 0.0\nmodel = 'linear'\nkyy = 1.0\nkzz = nan\n",
         ["bearings[0]", "kzz", "finite"]),
        ("shaft = 3\nname = [", ["not valid TOML"]),
        ("[shaft]\nkappa_prime = 1.0\nradius = 0.1\n[supports]\nleft = {y = 'pinned', x = 'free'}\n",
         ["supports.left", "plane"]),
        ("colour = 'red'\n[shaft]\nkappa_prime = 1.0\nradius = 0.1\n", ["colour", "unknown key"]),
    ],
)
def test_bad_files_name_the_field(snippet, words):
    with pytest.raises(ModelFileError) as info:
        rz.loads(snippet)
    for word in words:
        assert word in str(info.value), str(info.value)


def test_unknown_model_name_lists_examples():
    with pytest.raises(ModelFileError, match="lee2002"):
        rz.load("no-such-rotor")
    assert "lee2002" in rz.examples()


def test_results_in_si_units(lee_campbell, lee_system):
    cs = lee_campbell.critical_speeds()
    tau = 0.0016
    assert cs.speeds_in("rad/s") == pytest.approx(cs.speeds / tau)
    assert cs.speeds_in("Hz") == pytest.approx(cs.speeds / (2 * math.pi * tau))
    assert cs.speeds_in("rpm") == pytest.approx(cs.speeds / (2 * math.pi * tau) * 60)
    modes = rz.modal(lee_system, 4.0)
    assert modes.frequencies_in("Hz") == pytest.approx(modes.frequencies / (2 * math.pi * tau))
    bare = rz.modal(lee_system.rotor.replace(scales=None), 4.0)
    with pytest.raises(ValueError, match="no scales"):
        bare.frequencies_in("rpm")
