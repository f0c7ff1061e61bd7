"""Seals and bearings as real machines have them: twelve coefficients against speed, [[seals]], added mass
(theory: docs/theory/energies.md, docs/theory/matrices.md; ritzedu.bearings.tabulated, ritzedu.assembly.added_mass).

Reference values:
* interpolation: straight-line data, which every method must reproduce exactly (a line is a
  linear interpolant, a shape-preserving cubic and a smoothing spline with zero residual); the
  "spline" method against scipy.interpolate.UnivariateSpline called directly on the same table
  (ROSS's call), and in an SI file on the SI values; three rows against the quadratic through them
  (Lagrange's formula written out here);
* added mass: the same mass as a disk of zero gyration at the station (an independent path through
  the assembly: both must give M to round-off), the closed-form rigid-rotor frequencies
  omega^2 = 2k / (1 + 2 m_a) (bounce) and 2k (1/2)^2 / (1/12 + r^2/4 + 2 m_a (1/2)^2) (tilt) of a
  shaft far stiffer than its supports, and the SI scale m / (rho A L) written out.
"""

import math

import numpy as np
import pytest
from scipy.interpolate import UnivariateSpline

import ritzedu as rz
from ritzedu.bearings.contract import check_bearing_model, check_mass
from ritzedu.bearings.tabulated import Tabulated
from ritzedu.errors import AnalysisError, ModelError
from ritzedu.model import Bearing, Disk, Rotor, Shaft

SPEEDS = [0.0, 5.0, 12.0, 20.0, 31.0, 40.0]


def _line(a, b, speeds=SPEEDS):
    return [a + b * s for s in speeds]


# -- interpolation ---------------------------------------------------------------------------------
@pytest.mark.parametrize("rows", [2, 3, 6])
@pytest.mark.parametrize("method", ["linear", "pchip", "spline"])
def test_straight_line_data_is_reproduced_exactly_by_every_method(method, rows):
    speeds = SPEEDS[:rows]
    table = {"speeds": speeds, "kyy": _line(100.0, 2.0, speeds), "kzz": _line(50.0, 0.5, speeds),
             "kyz": _line(-3.0, 1.5, speeds), "cyy": _line(4.0, 0.1, speeds), "myy": _line(0.2, 0.01, speeds)}
    b = Tabulated(**table, interpolation=method, outside="extrapolate")
    top = speeds[-1]
    for s in np.linspace(0.0, 1.5 * top, 37):  # inside, and the interpolant's own continuation beyond
        K, C = b.coefficients(s)
        assert K[0, 0] == pytest.approx(100.0 + 2.0 * s, rel=1e-12)
        assert K[0, 1] == pytest.approx(-3.0 + 1.5 * s, rel=1e-12, abs=1e-12)
        assert C[0, 0] == pytest.approx(4.0 + 0.1 * s, rel=1e-12)
        assert b.mass(s)[0, 0] == pytest.approx(0.2 + 0.01 * s, rel=1e-12)
        assert K[1, 0] == 0.0 and b.mass(s)[1, 1] == 0.0  # columns not given are zero
    linear = Tabulated(**table, interpolation=method, outside="linear")
    assert linear.coefficients(2 * top)[0][0, 0] == pytest.approx(100.0 + 4.0 * top, rel=1e-12)


def _curved():
    s = np.array(SPEEDS)
    return {"speeds": list(s), "kyy": list(400.0 + 3.0 * s + 0.4 * s**2 + 15.0 * np.sin(s / 4.0)),
            "kzz": list(600.0 + 0.1 * s**2), "cyy": list(5.0 + 0.3 * np.cos(s / 7.0)),
            "myy": list(0.05 + 0.002 * s)}


def test_spline_is_scipys_univariate_spline_with_its_default_smoothing():
    table = _curved()
    b = Tabulated(**table, interpolation="spline", outside="extrapolate")
    for name, entry in (("kyy", (0, 0)), ("kzz", (1, 1))):
        ref = UnivariateSpline(table["speeds"], table[name])  # ROSS's call: cubic, s = number of rows
        # the same cubic pieces, re-expressed as one piecewise polynomial of every column: equal to
        # round-off, inside the table and beyond it (extrapolated by the end pieces)
        for s in np.linspace(-10.0, 60.0, 57):
            assert b.coefficients(s)[0][entry] == pytest.approx(float(ref(s)), rel=1e-13)
    ref_c = UnivariateSpline(table["speeds"], table["cyy"])
    ref_m = UnivariateSpline(table["speeds"], table["myy"])
    for s in (0.0, 7.5, 33.0, 45.0):
        assert b.coefficients(s)[1][0, 0] == pytest.approx(float(ref_c(s)), rel=1e-13)
        assert b.mass(s)[0, 0] == pytest.approx(float(ref_m(s)), rel=1e-13)
    # a smoothing spline need not pass through the rows (s = 6 on values of order 400)
    zero = Tabulated(**table, interpolation="spline", smoothing=[0.0, 0.0, 0.0])
    exact = UnivariateSpline(table["speeds"], table["kyy"], s=0.0)
    assert zero.coefficients(17.0)[0][0, 0] == pytest.approx(float(exact(17.0)), rel=1e-13)
    np.testing.assert_allclose([zero.coefficients(s)[0][0, 0] for s in SPEEDS], table["kyy"], rtol=1e-12)


def test_spline_with_three_rows_is_the_quadratic_through_them():
    s, k = [0.0, 10.0, 30.0], [100.0, 130.0, 90.0]
    b = Tabulated(speeds=s, kyy=k, kzz=[1.0, 1.0, 1.0], interpolation="spline", outside="extrapolate")

    def lagrange(x):
        return sum(k[i] * math.prod((x - s[j]) / (s[i] - s[j]) for j in range(3) if j != i) for i in range(3))

    for x in (0.0, 3.0, 10.0, 22.0, 30.0, 41.0):
        assert b.coefficients(x)[0][0, 0] == pytest.approx(lagrange(x), rel=1e-12)


SI_SHAFT = """units = "SI"
name = "si seal"
[shaft]
length = 0.8
diameter = 0.05
youngs_modulus = 2.1e11
density = 7850.0
poisson_ratio = 0.3
[[bearings]]
x = 0.0
model = "isotropic"
k = 2.0e6
[[bearings]]
x = 0.8
model = "isotropic"
k = 2.0e6
"""


def _si_scales():
    L, d, E, rho = 0.8, 0.05, 2.1e11, 7850.0
    A, I = math.pi * d**2 / 4, math.pi * d**4 / 64
    return L, E * I, math.sqrt(rho * A * L**4 / (E * I)), rho * A * L


def test_an_si_spline_is_fitted_to_the_si_values_as_ross_does():
    w = [0.0, 100.0, 250.0, 400.0, 600.0, 800.0]  # rad/s
    kyy = [1.0e7 + 3.0e3 * x + 40.0 * x**2 + 2.0e5 * math.sin(x / 90.0) for x in w]  # N/m
    cyy = [2.0e3 + 0.5 * x + 80.0 * math.cos(x / 150.0) for x in w]  # N s/m
    text = SI_SHAFT + f"""[[seals]]
x = 0.4
model = "tabulated"
speeds = {w}
kyy = {kyy}
kzz = {kyy}
cyy = {cyy}
interpolation = "spline"
outside = "extrapolate"
"""
    rotor = rz.loads(text)
    L, EI, tau, _ = _si_scales()
    seal = rotor.bearings[2].model_instance()
    assert rotor.bearings[2].params["smoothing"] == pytest.approx(
        (6 * (L**3 / EI) ** 2, 6 * (L**3 / (tau * EI)) ** 2, 6 * (L**3 / (tau**2 * EI)) ** 2), rel=1e-12)
    ross_k, ross_c = UnivariateSpline(w, kyy), UnivariateSpline(w, cyy)
    for x in (50.0, 333.0, 700.0, 900.0):  # rad/s, the last beyond the table
        K, C = seal.coefficients(x * tau)
        assert K[0, 0] / (L**3 / EI) == pytest.approx(float(ross_k(x)), rel=1e-9)
        assert C[0, 0] / (L**3 / (tau * EI)) == pytest.approx(float(ross_c(x)), rel=1e-9)
    assert rz.loads(rz.dumps(rotor)) == rotor  # the dimensionless smoothing is written and read back


# -- the policy outside the table -------------------------------------------------------------------
def test_outside_policies_and_the_default_refusal():
    table = _curved()
    assert Tabulated.validate(dict(table))["outside"] == "error"  # the default: a table is data
    refuse = Tabulated(label="seals[0] (model 'tabulated')", **table)
    with pytest.raises(AnalysisError) as info:
        refuse.coefficients(41.0)
    text = str(info.value)
    assert text.startswith("seals[0] (model 'tabulated'): speed 41 is outside the table [0, 40]")
    assert "outside = 'hold', 'linear' or 'extrapolate'" in text
    for method in ("linear", "pchip", "spline"):
        hold = Tabulated(**table, interpolation=method, outside="hold")
        inner = Tabulated(**table, interpolation=method, outside="error")
        assert np.array_equal(hold.coefficients(100.0)[0], inner.coefficients(40.0)[0])  # the curve's end value
        assert np.array_equal(hold.mass(-1.0), inner.mass(0.0))  # below the first speed too
        line = Tabulated(**table, interpolation=method, outside="linear")
        end, before = inner.coefficients(40.0)[0][0, 0], inner.coefficients(31.0)[0][0, 0]
        assert line.coefficients(49.0)[0][0, 0] == pytest.approx(end + (end - before), rel=1e-12)
    spline = Tabulated(**table, interpolation="spline", outside="extrapolate")
    assert spline.coefficients(55.0)[0][0, 0] == pytest.approx(
        float(UnivariateSpline(table["speeds"], table["kyy"])(55.0)), rel=1e-13)


def test_a_speed_outside_a_seal_table_is_refused_in_the_analysis_naming_the_seal():
    rotor = rz.load("lee2002")
    seal = Bearing(0.3, "tabulated", {"speeds": [0.0, 10.0], "kyy": [5.0, 6.0], "kzz": [5.0, 6.0]},
                   "inlet", "seal")
    system = rz.assemble(rotor.replace(bearings=rotor.bearings + (seal,)), "free-free-eb", 8)
    rz.modal(system, speed=10.0)
    with pytest.raises(AnalysisError, match=r"^seals\[0\] 'inlet' \(model 'tabulated'\): speed 12 is outside "
                                            r"the table \[0, 10\]"):
        rz.modal(system, speed=12.0)


# -- added mass in M -----------------------------------------------------------------------------------
def _shaft_rotor(extra_bearings=(), disks=(), k=400.0):
    shaft = Shaft(2738.0, 0.025)
    ends = (Bearing(0.0, "isotropic", {"k": k}), Bearing(1.0, "isotropic", {"k": k}))
    return Rotor(shaft, tuple(disks), ends + tuple(extra_bearings))


def _seal(x, m, **more):
    table = {"speeds": [0.0, 50.0], "kyy": [20.0, 30.0], "kzz": [20.0, 30.0], "myy": [m, m], "mzz": [m, m],
             "outside": "hold", **more}
    return Bearing(x, "tabulated", table, "", "seal")


@pytest.mark.parametrize("basis", ["free-free-eb", "piecewise-legendre"])
def test_an_added_mass_is_a_disk_of_zero_gyration_at_the_station(basis):
    seals = (_seal(0.3, 0.08), _seal(0.8, 0.05))
    no_mass = tuple(_seal(s.x, 0.0) for s in seals)
    with_mass = rz.assemble(_shaft_rotor(seals), basis, 10)
    as_disks = rz.assemble(_shaft_rotor(no_mass, (Disk(0.3, 0.08), Disk(0.8, 0.05))), basis, 10)
    np.testing.assert_allclose(with_mass.M, as_disks.M, rtol=0, atol=1e-14 * np.abs(as_disks.M).max())
    for speed in (0.0, 20.0, 70.0):
        a, b = rz.modal(with_mass, speed=speed), rz.modal(as_disks, speed=speed)
        np.testing.assert_allclose(a.frequencies, b.frequencies, rtol=1e-10)
        np.testing.assert_allclose(a.log_decrements, b.log_decrements, rtol=1e-8, atol=1e-12)


def test_an_added_mass_is_a_disk_of_zero_gyration_on_a_stepped_shaft_too():
    from ritzedu.model.sections import Layer, Section

    shaft = Shaft.stepped([Section(0.4, (Layer(outer=0.05, shear=0.3),)),
                           Section(0.6, (Layer(outer=(0.08, 0.06), shear=0.3),))])
    ends = (Bearing(0.0, "isotropic", {"k": 400.0}), Bearing(1.0, "isotropic", {"k": 400.0}))
    with_mass = rz.assemble(Rotor(shaft, (), ends + (_seal(0.7, 0.2),)), "piecewise-legendre", 8)
    as_disk = rz.assemble(Rotor(shaft, (Disk(0.7, 0.2),), ends + (_seal(0.7, 0.0),)), "piecewise-legendre", 8)
    np.testing.assert_allclose(with_mass.M, as_disk.M, rtol=0, atol=1e-14 * np.abs(as_disk.M).max())


def test_the_finite_element_model_adds_the_same_mass():
    from ritzedu.fem import assemble_fem

    seal = _seal(0.5, 0.1)
    with_mass = assemble_fem(_shaft_rotor((seal,)), 10)
    as_disk = assemble_fem(_shaft_rotor((_seal(0.5, 0.0),), (Disk(0.5, 0.1),)), 10)
    np.testing.assert_allclose(with_mass.M, as_disk.M, rtol=0, atol=1e-14 * np.abs(as_disk.M).max())


def _rigid_errors(k, m_a, r=0.025):
    """Relative errors of the bounce and tilt frequencies against the rigid-rotor closed forms."""
    def support(x):
        return Bearing(x, "tabulated", {"speeds": [0.0], "kyy": [k], "kzz": [k], "myy": [m_a], "mzz": [m_a],
                                        "outside": "hold"}, "", "seal")

    rotor = Rotor(Shaft(2738.0, r), (), (support(0.0), support(1.0)))
    f = rz.modal(rz.assemble(rotor, "free-free-eb", 10), speed=0.0).frequencies  # pairs: y and z planes
    bounce = math.sqrt(2 * k / (1 + 2 * m_a))
    tilt = math.sqrt(2 * k * 0.25 / (1 / 12 + r**2 / 4 + 2 * m_a * 0.25))
    assert f[1] == pytest.approx(f[0], rel=1e-9) and f[3] == pytest.approx(f[2], rel=1e-9)  # isotropic
    return np.array([f[0] / bounce - 1, f[2] / tilt - 1])


@pytest.mark.parametrize("m_a", [0.0, 0.3])
def test_a_rigid_rotor_on_springs_with_added_mass_has_the_closed_form_frequencies(m_a):
    # omega^2 = 2k / (1 + 2 m_a) and 2k (1/2)^2 / (1/12 + r^2/4 + 2 m_a (1/2)^2) for a rigid shaft; the
    # flexible shaft's correction is O(k / lambda_bending): it must fall tenfold with k
    soft, softer = _rigid_errors(0.05, m_a), _rigid_errors(0.005, m_a)
    assert np.abs(softer).max() < 5e-5
    np.testing.assert_allclose(soft / softer, 10.0, rtol=0.02)


def test_a_symmetric_cross_mass_couples_the_v_and_w_blocks():
    seal = _seal(0.4, 0.1, myz=[0.02, 0.02], mzy=[0.02, 0.02])
    s = rz.assemble(_shaft_rotor((seal,)), "free-free-eb", 8)
    plain = rz.assemble(_shaft_rotor((_seal(0.4, 0.0),)), "free-free-eb", 8)
    sl = s.slices
    psi = s.bearing_values[2][0][sl["v"]]
    np.testing.assert_allclose((s.M - plain.M)[sl["v"], sl["w"]], 0.02 * np.outer(psi, psi), atol=1e-14)
    np.testing.assert_allclose((s.M - plain.M)[sl["v"], sl["v"]], 0.1 * np.outer(psi, psi), atol=1e-14)
    np.testing.assert_array_equal(s.M, s.M.T)


@pytest.mark.parametrize("change, message", [
    ({"myz": [0.02, 0.02], "mzy": [-0.02, -0.02]}, "myz = 0.02 differs from mzy = -0.02: a nonsymmetric mass"),
    ({"myy": [0.1, 0.2]}, "its added mass varies with speed"),
    ({"myz": [50.0, 50.0], "mzy": [50.0, 50.0]}, "the inertia matrix M is not positive definite"),
])
def test_added_masses_the_analyses_cannot_take_are_refused_naming_the_seal(change, message):
    rotor = _shaft_rotor((_seal(0.4, 0.1, **change),))
    with pytest.raises(ModelError, match=r"^seals\[0\] \(model 'tabulated'\): .*" + message.split(":")[0]):
        rz.assemble(rotor, "free-free-eb", 8)


def test_sensitivity_to_an_added_mass_is_the_basis_outer_product():
    from ritzedu.studies.derivatives import matrix_derivative

    def rotor(myy):  # anisotropic supports: the y and z modes are apart, their derivatives defined
        seal = Bearing(0.4, "tabulated", {"speeds": [0.0], "kyy": [20.0], "kzz": [20.0], "myy": [myy],
                                          "mzz": [0.1], "outside": "hold"}, "", "seal")
        ends = tuple(Bearing(x, "linear", {"kyy": 400.0, "kzz": 650.0}) for x in (0.0, 1.0))
        return Rotor(Shaft(2738.0, 0.025), (), ends + (seal,))

    s = rz.assemble(rotor(0.1), "free-free-eb", 8)
    d = matrix_derivative(s, "bearings[2].myy[0]")
    sl = s.slices
    psi = s.bearing_values[2][0][sl["v"]]
    np.testing.assert_allclose(d.dM[sl["v"], sl["v"]], np.outer(psi, psi), atol=1e-8)
    assert np.abs(d.dM[sl["w"], sl["w"]]).max() < 1e-8
    moved = matrix_derivative(s, "bearings[2].x")  # the mass moves with the seal: M changes too
    assert moved.method == "analytic" and np.abs(moved.dM).max() > 1e-3
    # the eigenvalue sensitivity against a Richardson-extrapolated central difference of re-assembled models
    result = rz.sensitivity(s, 5.0, parameters=["bearings[2].myy[0]"])

    def eigenvalues(myy):
        return rz.modal(rz.assemble(rotor(myy), "free-free-eb", 8), speed=5.0).eigenvalues

    central = [(eigenvalues(0.1 + h)[:4] - eigenvalues(0.1 - h)[:4]) / (2 * h) for h in (2e-4, 1e-4)]
    fd = (4 * central[1] - central[0]) / 3
    # the differences' round-off: eigenvalues of |lambda| ~ 35 to about 1e-13 relative, over 2h = 2e-4,
    # a few 1e-9 (measured up to 1.2e-9: the real parts, exactly 0 here, come out as 1e-10 to 7e-10);
    # larger steps do not help: at h = 1e-3 the truncation error is already 3e-5 relative
    for k, lam in enumerate(eigenvalues(0.1)[:4]):
        got = result.derivatives[np.argmin(np.abs(result.eigenvalues - lam)), 0]
        assert got == pytest.approx(fd[k], rel=1e-6, abs=5e-9)


# -- [[seals]] in model files, SI kg, round trips ------------------------------------------------------
SEAL_TOML = """name = "with seals"
[shaft]
kappa_prime = 2738.0
radius = 0.025
[[bearings]]
x = 0.0
model = "isotropic"
k = 400.0
[[bearings]]
x = 1.0
model = "isotropic"
k = 400.0
[[seals]]
x = 0.3
model = "tabulated"
name = "balance piston"
speeds = [0.0, 20.0, 40.0, 60.0]
kyy = [10.0, 14.0, 20.0, 28.0]
kzz = [10.0, 14.0, 20.0, 28.0]
kyz = [0.0, 3.0, 6.0, 9.0]
kzy = [0.0, -3.0, -6.0, -9.0]
cyy = [0.5, 0.5, 0.5, 0.5]
czz = [0.5, 0.5, 0.5, 0.5]
myy = [0.02, 0.02, 0.02, 0.02]
mzz = [0.02, 0.02, 0.02, 0.02]
interpolation = "pchip"
outside = "hold"
[[seals]]
x = 0.7
model = "linear"
kyy = 5.0
kzz = 5.0
"""


def test_seals_load_as_bearings_marked_seal_and_save_back_as_seals():
    rotor = rz.loads(SEAL_TOML)
    assert [b.role for b in rotor.bearings] == ["bearing", "bearing", "seal", "seal"]
    assert rotor.bearings[2].name == "balance piston"
    text = rz.dumps(rotor)
    assert text.count("[[seals]]") == 2 and text.count("[[bearings]]") == 2
    assert rz.loads(text) == rotor
    assert "myy = [0.02, 0.02, 0.02, 0.02]" in text
    system = rz.assemble(rotor, "free-free-eb", 8)
    assert np.isfinite(rz.modal(system, speed=30.0).frequencies).all()


def test_seal_tables_take_exactly_the_bearing_keys_and_errors_name_the_seal():
    with pytest.raises(rz.errors.ModelFileError, match=r"seals\[1\]: missing required key 'model'"):
        rz.loads(SEAL_TOML.replace('x = 0.7\nmodel = "linear"\n', "x = 0.7\n"))
    with pytest.raises(rz.errors.ModelFileError, match=r"seals\[1\] \(model 'linear'\): unknown parameter 'kxy'"):
        rz.loads(SEAL_TOML + "kxy = 1.0\n")
    with pytest.raises(rz.errors.ModelFileError, match=r"seals\[0\].x = 1.3"):
        rz.loads(SEAL_TOML.replace("x = 0.3", "x = 1.3"))
    with pytest.raises(rz.errors.ModelFileError, match=r"seals\[0\] .*smoothing has 2 values"):
        rz.loads(SEAL_TOML.replace('interpolation = "pchip"', 'interpolation = "spline"\nsmoothing = [1.0, 1.0]'))
    with pytest.raises(ModelError, match=r"role = 'gland': expected one of 'bearing', 'seal'"):
        Bearing(0.3, "linear", {}, "", "gland")


def test_si_seal_masses_are_in_kilograms():
    L, EI, tau, mass_scale = _si_scales()
    text = SI_SHAFT + """[[seals]]
x = 0.2
model = "tabulated"
speeds = [0.0, 1000.0]
kyy = [1.0e5, 2.0e5]
kzz = [1.0e5, 2.0e5]
myy = [1.5, 1.5]
mzz = [1.5, 1.5]
myz = [0.25, 0.25]
mzy = [0.25, 0.25]
outside = "hold"
"""
    rotor = rz.loads(text)
    p = rotor.bearings[2].params
    assert rotor.bearings[2].role == "seal" and rotor.bearings[2].x == pytest.approx(0.25)
    assert p["myy"] == pytest.approx((1.5 / mass_scale,) * 2, rel=1e-12)
    assert p["myz"][0] == pytest.approx(0.25 * L**3 / (tau**2 * EI), rel=1e-12)  # the same scale, written out
    assert rz.loads(rz.dumps(rotor)) == rotor
    # the same 1.5 kg as an SI disk without inertia (the disk path of ritzedu.model.si) gives the same M
    disk = SI_SHAFT + "[[disks]]\nx = 0.2\nmass = 1.5\n" + text[len(SI_SHAFT):].replace(
        "myy = [1.5, 1.5]\nmzz = [1.5, 1.5]\nmyz = [0.25, 0.25]\nmzy = [0.25, 0.25]\n", "")
    a = rz.assemble(rz.loads(text.replace("myz = [0.25, 0.25]\nmzy = [0.25, 0.25]\n", "")), "legendre", 10)
    b = rz.assemble(rz.loads(disk), "legendre", 10)
    np.testing.assert_allclose(a.M, b.M, rtol=0, atol=1e-13 * np.abs(b.M).max())


def test_a_csv_table_may_carry_the_mass_columns(tmp_path):
    (tmp_path / "seal.csv").write_text("speed,kyy,kzz,myy,mzz\n0,10,10,0.02,0.02\n40,20,20,0.02,0.02\n")
    model = tmp_path / "m.toml"
    model.write_text(SEAL_TOML.split("[[seals]]")[0] + '[[seals]]\nx = 0.3\nmodel = "tabulated"\n'
                     'file = "seal.csv"\noutside = "hold"\n')
    seal = rz.load(model).bearings[2]
    assert seal.params["myy"] == (0.02, 0.02) and seal.role == "seal"


# -- the contract, with mass ------------------------------------------------------------------------
SEAL_PARAMS = [
    {"speeds": (0.0, 2.0), "kyy": (1.0, 2.0), "kzz": (1.0, 3.0), "myy": (0.1, 0.1), "mzz": (0.2, 0.2),
     "outside": "hold"},
    {"speeds": (0.0, 2.0, 4.0, 6.0), "kyy": (1.0, 2.0, 2.5, 4.0), "kzz": (1.0, 3.0, 3.0, 3.5),
     "myy": (0.1, 0.2, 0.25, 0.3), "outside": "extrapolate"},
]


@pytest.mark.parametrize("params", SEAL_PARAMS)
def test_the_tabulated_model_with_mass_passes_the_contract(params):
    check_bearing_model(Tabulated, params)


def test_the_spline_passes_the_contract_but_the_si_round_trip():
    """An SI spline's smoothing follows the SI values (rows * factor^2), not one declared factor."""
    from ritzedu.bearings import contract

    params = {**SEAL_PARAMS[1], "interpolation": "spline"}
    for check in (contract.check_declared_parameters, contract.check_coefficients, contract.check_mass,
                  contract.check_speed_dependence, contract.check_validation_errors, contract.check_toml_round_trip):
        check(Tabulated, params)
    scales = contract.contract_scales()
    si = Tabulated.from_si(contract._to_si(Tabulated, Tabulated.validate(params), scales), scales)
    assert si["smoothing"] == pytest.approx(Tabulated.ross_smoothing(4, scales), rel=1e-12)


def test_the_mass_contract_catches_an_undeclared_mass():
    from ritzedu.bearings.linear import Isotropic

    class Sneaky(Isotropic):
        name = "sneaky"

        def mass(self, speed):
            return np.eye(2)

    with pytest.raises(AssertionError, match="has_mass is False"):
        check_mass(Sneaky, {"k": 1.0})


def test_edits_keep_a_seal_a_seal():
    from ritzedu.model.edit import with_parameter

    rotor = rz.loads(SEAL_TOML)
    assert rotor.with_bearing(3, kyy=6.0).bearings[3].role == "seal"
    moved = with_parameter(rotor, "bearings[2].x", 0.35)
    assert moved.bearings[2].role == "seal" and moved.bearings[2].x == 0.35
    assert with_parameter(rotor, "bearings[2].kyy[1]", 15.0).bearings[2].role == "seal"
