"""Bearing models: the contract, the tabulated model, bad input
(theory: docs/theory/scaling.md, docs/theory/energies.md, docs/theory/matrices.md).

Every registered built-in goes through the same contract checks. Reference values
for the tabulated bearing are the table rows and straight-line interpolation
written out here; symmetric/nonsymmetric K and left/right eigenvectors follow from
the structure of Eqs. 20 and 27.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ritzedu as rz
from ritzedu.bearings.tabulated import COLUMNS, Tabulated
from ritzedu.errors import AnalysisError, ModelError
from ritzedu.model import Bearing, Rotor
from ritzedu.model.si import rotor_from_si
from ritzedu.registry import bearings as registry

BUILTINS = ["linear", "isotropic", "tabulated"]


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_contract(name):
    cls = registry.get(name)
    assert registry.entry(name).distribution == "ritzedu"
    cls.check_contract()
    params = cls.validate(cls.example_parameters())
    assert cls.validate(params) == params  # validation is idempotent (the model keeps its params)
    K, C = cls(**params).coefficients(0.7)
    assert K.shape == C.shape == (2, 2)
    for p in cls.parameters:
        assert p.name and p.meaning and p.si_unit
    assert cls.speed_dependent == (name == "tabulated")


# -- tabulated: interpolation and the policy outside the table ---------------------------
TABLE = {"speeds": [0.0, 10.0, 30.0], "kyy": [100.0, 120.0, 200.0], "kzz": [150.0, 150.0, 150.0],
         "kyz": [0.0, 20.0, 60.0], "kzy": [0.0, -20.0, -60.0], "cyy": [2.0, 3.0, 5.0]}


def test_tabulated_reproduces_rows_and_interpolates_linearly():
    b = Tabulated(**TABLE)
    for i, s in enumerate(TABLE["speeds"]):
        K, C = b.coefficients(s)
        assert K.tolist() == [[TABLE["kyy"][i], TABLE["kyz"][i]], [TABLE["kzy"][i], TABLE["kzz"][i]]]
        assert C.tolist() == [[TABLE["cyy"][i], 0.0], [0.0, 0.0]]  # omitted columns are zero
    K, C = b.coefficients(20.0)  # halfway between rows 1 and 2
    assert K[0, 0] == pytest.approx(160.0) and K[0, 1] == pytest.approx(40.0) and C[0, 0] == pytest.approx(4.0)


def test_tabulated_pchip_passes_through_rows_and_preserves_monotonicity():
    b = Tabulated(**TABLE, interpolation="pchip")
    for i, s in enumerate(TABLE["speeds"]):
        assert b.coefficients(s)[0][0, 0] == pytest.approx(TABLE["kyy"][i], abs=1e-12)
    values = [b.coefficients(s)[0][0, 0] for s in np.linspace(0, 30, 61)]
    assert np.all(np.diff(values) >= -1e-12)  # kyy rises through the table, so does the curve


def test_tabulated_outside_policies():
    assert Tabulated.validate(dict(TABLE))["outside"] == "error"  # the default: refuse beyond the table
    hold = Tabulated(**TABLE, outside="hold")
    assert hold.coefficients(50.0)[0][0, 0] == 200.0 and hold.coefficients(1e6)[0][0, 1] == 60.0
    linear = Tabulated(**TABLE, outside="linear")
    # end chord: kyy rises 80 over 20 speed units from 10 to 30
    assert linear.coefficients(40.0)[0][0, 0] == pytest.approx(200.0 + 80.0 / 20.0 * 10.0)
    pchip_linear = Tabulated(**TABLE, outside="linear", interpolation="pchip")
    assert pchip_linear.coefficients(40.0)[0][0, 0] == pytest.approx(240.0)
    strict = Tabulated(label="bearing 'front'", **{**TABLE, "speeds": [1.0, 10.0, 30.0]}, outside="error")
    assert strict.coefficients(30.0)[0][0, 0] == 200.0
    with pytest.raises(AnalysisError, match=r"bearing 'front': speed 31 is outside the table \[1, 30\]"):
        strict.coefficients(31.0)
    with pytest.raises(AnalysisError, match="outside the table"):
        strict.coefficients(0.0)
    one_row = Tabulated(speeds=[5.0], kyy=[7.0], kzz=[8.0], outside="linear")
    assert one_row.coefficients(0.0)[0][1, 1] == 8.0 == one_row.coefficients(100.0)[0][1, 1]


def _rotor(model, params, **kw):
    return Rotor(rz.load("lee2002").shaft, rz.load("lee2002").disks,
                 (Bearing(0.0, model, params), Bearing(0.5, model, params)), **kw)


def test_speed_dependent_bearing_everywhere_a_speed_is_involved():
    tab = _rotor("tabulated", {**TABLE, "outside": "hold"})
    s_tab = rz.assemble(tab, "free-free-eb", 8)
    # at speed 20 the table is (by hand) kyy=160, kyz=40, kzy=-40, kzz=150, cyy=4
    lin = _rotor("linear", {"kyy": 160.0, "kyz": 40.0, "kzy": -40.0, "kzz": 150.0, "cyy": 4.0})
    s_lin = rz.assemble(lin, "free-free-eb", 8)
    np.testing.assert_allclose(s_tab.K(20.0), s_lin.K(20.0), atol=1e-9)
    np.testing.assert_allclose(s_tab.C(20.0), s_lin.C(20.0), atol=1e-12)
    np.testing.assert_allclose(rz.modal(s_tab, 20.0).eigenvalues, rz.modal(s_lin, 20.0).eigenvalues, rtol=1e-9)
    assert not np.allclose(s_tab.K(0.0), s_tab.K(20.0))
    # a constant table behaves as the linear bearing in Campbell diagrams and critical speeds
    const = {k: [v[0], v[0]] for k, v in TABLE.items() if k != "speeds"}
    s_const = rz.assemble(_rotor("tabulated", {"speeds": [0.0, 1.0], **const, "outside": "hold"}), "free-free-eb", 8)
    s_ref = rz.assemble(_rotor("linear", {k: v[0] for k, v in const.items()}), "free-free-eb", 8)
    a = rz.campbell(s_const, max_speed=30.0, count=31).critical_speeds().speeds
    b = rz.campbell(s_ref, max_speed=30.0, count=31).critical_speeds().speeds
    assert a.size > 0
    np.testing.assert_allclose(a, b, rtol=1e-9)


# -- symmetric and nonsymmetric stiffness, left and right eigenvectors ------------------------
def _parallel(a, b):
    """|a^H b|^2 / (|a|^2 |b|^2): 1 when the vectors are parallel (Cauchy-Schwarz)."""
    return np.abs(np.sum(a.conj() * b, axis=0)) ** 2 / (np.sum(np.abs(a) ** 2, 0) * np.sum(np.abs(b) ** 2, 0))


def test_symmetric_bearing_gives_symmetric_K_and_left_equal_right_vectors():
    s = rz.assemble(rz.load("lee2002"), "free-free-eb", 8)
    K = s.K(0.0)
    np.testing.assert_allclose(K, K.T, atol=1e-12 * np.abs(K).max())
    # at speed 0 (G = 0) with symmetric K and C the paper's S and R are symmetric (Eq. 25):
    # the left eigenvectors are the right ones
    result = rz.modal(s, 0.0, form="paper")
    np.testing.assert_allclose(_parallel(result.left_vectors, result.vectors), 1.0, atol=1e-8)


def test_cross_coupling_makes_K_nonsymmetric_and_left_vectors_differ():
    params = {"kyy": 407.4, "kzz": 651.9, "cyy": 5.093, "czz": 5.093, "kyz": 150.0, "kzy": -150.0}
    s = rz.assemble(_rotor("linear", params), "free-free-eb", 8)
    K = s.K(0.0)
    assert np.abs(K - K.T).max() > 1.0
    # (K - K^T) in the v rows, w columns is (k_yz - k_zy) sum_b psi(x_b) psi(x_b)^T (Eq. 20)
    sl = s.slices
    skew = (K - K.T)[sl["v"], sl["w"]]
    psi0, psi1 = s.bearing_values[0][0][sl["v"]], s.bearing_values[1][0][sl["v"]]
    np.testing.assert_allclose(skew, 300.0 * (np.outer(psi0, psi0) + np.outer(psi1, psi1)), atol=1e-9)
    result = rz.modal(s, 0.0, form="paper")
    assert _parallel(result.left_vectors, result.vectors).min() < 0.9
    assert result.biorthogonality_residual() < 1e-8  # still bi-orthonormal (Eq. 28)


# -- model files ---------------------------------------------------------------------------------
def _bearing_toml(body, model="tabulated"):
    return f"""name = "t"
[shaft]
kappa_prime = 2738.0
radius = 0.025
[[bearings]]
x = 0.0
model = "{model}"
{body}
[[bearings]]
x = 1.0
model = "isotropic"
k = 100.0
"""


INLINE = 'speeds = [0.0, 10.0]\nkyy = [1.0, 2.0]\nkzz = [3.0, 4.0]\nkyz = [0.0, 0.5]'


def test_tabulated_toml_round_trip():
    rotor = rz.loads(_bearing_toml(INLINE + '\ninterpolation = "pchip"\noutside = "error"'))
    p = rotor.bearings[0].params
    assert p["speeds"] == (0.0, 10.0) and p["kyz"] == (0.0, 0.5) and p["kzy"] == ()
    assert rz.loads(rz.dumps(rotor)) == rotor


def test_tabulated_csv_file_is_read_relative_to_the_model(tmp_path):
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "brg.csv").write_text("# measured\nspeed, kyy, kzz, kyz\n0, 1, 3, 0\n10, 2, 4, 0.5\n")
    model = tmp_path / "m.toml"
    model.write_text(_bearing_toml('file = "data/brg.csv"'))
    rotor = rz.load(model)
    assert rotor == rz.loads(_bearing_toml(INLINE))
    saved = rz.dumps(rotor)
    assert "file" not in saved and "kyy = [1.0, 2.0]" in saved  # the table is kept in the model


def test_tabulated_si_conversion_by_parameter_kind():
    L, d, E, rho = 0.5, 0.03, 2.1e11, 7800.0
    text = f"""units = "SI"
[shaft]
length = {L}
diameter = {d}
youngs_modulus = {E}
density = {rho}
poisson_ratio = 0.3
[[bearings]]
x = 0.0
model = "tabulated"
speeds = [0.0, 1000.0]
kyy = [1e6, 2e6]
kzz = [1e6, 1e6]
cyy = [100.0, 200.0]
[[bearings]]
x = {L}
model = "isotropic"
k = 1e6
"""
    rotor = rz.loads(text)
    A, I = math.pi * d**2 / 4, math.pi * d**4 / 64
    EI, tau = E * I, math.sqrt(rho * A * L**4 / (E * I))
    p = rotor.bearings[0].params
    assert p["speeds"][1] == pytest.approx(1000.0 * tau, rel=1e-12)
    assert p["kyy"] == pytest.approx((1e6 * L**3 / EI, 2e6 * L**3 / EI), rel=1e-12)
    assert p["cyy"] == pytest.approx((100.0 * L**3 / (tau * EI), 200.0 * L**3 / (tau * EI)), rel=1e-12)


# -- bad input: a clear ModelError (a ValueError) naming the bearing and the field ------------------
BAD = [
    ("unsorted speeds", 'speeds = [0.0, 10.0, 5.0]\nkyy = [1, 2, 3]\nkzz = [1, 2, 3]', r"speeds\[2\].*strictly increasing"),
    ("repeated speeds", 'speeds = [0.0, 10.0, 10.0]\nkyy = [1, 2, 3]\nkzz = [1, 2, 3]', r"speeds\[2\].*repeats"),
    ("missing coefficient", 'speeds = [0.0, 10.0]\nkyy = [1.0, 2.0]', "missing required coefficient 'kzz'"),
    ("short column", 'speeds = [0.0, 10.0]\nkyy = [1.0]\nkzz = [1.0, 2.0]', "kyy has 1 values but speeds has 2"),
    ("NaN", 'speeds = [0.0, 10.0]\nkyy = [1.0, nan]\nkzz = [1.0, 2.0]', r"kyy\[1\] = nan: must be a finite"),
    ("negative direct", 'speeds = [0.0, 10.0]\nkyy = [1.0, -2.0]\nkzz = [1.0, 2.0]', r"kyy\[1\] = -2.0: must be >= 0"),
    ("negative speed", 'speeds = [-1.0, 10.0]\nkyy = [1.0, 2.0]\nkzz = [1.0, 2.0]', r"speeds\[0\] = -1.0: must be >= 0"),
    ("unknown name", INLINE + '\nkxy = [0.0, 0.0]', "unknown parameter 'kxy'"),
    ("bad choice", INLINE + '\noutside = "sideways"', "outside = 'sideways': expected one of"),
    ("scalar for a list", 'speeds = 0.0\nkyy = [1.0]\nkzz = [1.0]', "speeds = 0.0: expected a list"),
    ("no speeds", 'kyy = [1.0]\nkzz = [1.0]', "missing required parameter 'speeds'"),
    ("file and inline", INLINE + '\nfile = "x.csv"', "either in file or inline"),
    ("missing file", 'file = "nonexistent-table.csv"', "does not exist"),
    ("absolute file", 'file = "/etc/passwd"', "outside the model's folder"),
]


@pytest.mark.parametrize("case, body, message", BAD, ids=[b[0] for b in BAD])
def test_tabulated_bad_input(case, body, message):
    with pytest.raises(ModelError, match=message) as info:
        rz.loads(_bearing_toml(body))
    assert isinstance(info.value, ValueError)
    assert "bearings[0]" in str(info.value) and "tabulated" in str(info.value)


BAD_CSV = [
    ("empty cell", "speed,kyy,kzz\n0,1,2\n10,,3\n", "line 3: no value for column 'kyy'"),
    ("unknown column", "speed,kyy,kzz,kxy\n0,1,2,3\n", "column 4 of the header is not a column name"),
    ("not a number", "speed,kyy,kzz\n0,1,two\n", "column 'kzz': not a number"),
    ("nan", "speed,kyy,kzz\n0,1,nan\n", "column 'kzz': must be a finite"),
    ("no speed column", "kyy,kzz\n1,2\n", "no 'speed' column"),
    ("unsorted", "speed,kyy,kzz\n10,1,2\n0,1,2\n", "strictly increasing"),
]


@pytest.mark.parametrize("case, csv, message", BAD_CSV, ids=[b[0] for b in BAD_CSV])
def test_tabulated_bad_csv(tmp_path, case, csv, message):
    (tmp_path / "t.csv").write_text(csv)
    (tmp_path / "m.toml").write_text(_bearing_toml('file = "t.csv"'))
    with pytest.raises(ModelError, match=message) as info:
        rz.load(tmp_path / "m.toml")
    assert "bearings[0]" in str(info.value)


@pytest.mark.parametrize("model, body, message", [
    ("linear", "kyy = -5.0", "kyy = -5.0: must be >= 0"),
    ("linear", "kxy = 5.0", "unknown parameter 'kxy'"),
    ("linear", "kyy = nan", "kyy = nan: must be a finite"),
    ("isotropic", "c = 1.0", "missing required parameter 'k'"),
    ("isotropic", "k = [1.0]", "k = \\[1.0\\]: expected a real number"),
])
def test_constant_bearings_bad_input(model, body, message):
    with pytest.raises(ModelError, match=message) as info:
        rz.loads(_bearing_toml(body, model))
    assert "bearings[0]" in str(info.value) and model in str(info.value)


# -- the bearing's model: required, and an unknown one says where and what may be missing ----------------
NO_MODEL = '[shaft]\nkappa_prime = 1000.0\nradius = 0.02\n[[bearings]]\nx = 0.0\nmodel = "isotropic"\nk = 1.0\n' \
    '[[bearings]]\nx = 1.0\nkyy = 100.0\n'


def test_a_bearing_without_a_model_is_an_error_naming_it_and_the_choices():
    with pytest.raises(ModelError) as info:
        rz.loads(NO_MODEL, source="rig.toml")
    text = str(info.value)
    assert text.startswith("rig.toml: bearings[1]: missing required key 'model'")
    # every built-in is listed (an installed plugin such as short-journal may stand between them)
    assert all(name in text for name in ("isotropic", "linear", "tabulated"))
    with pytest.raises(ModelError, match=r"bearings\[0\]: missing required key 'model'"):
        rotor_from_si(length=1.0, diameter=0.04, youngs_modulus=2.1e11, poisson_ratio=0.3,
                      density=7850.0, bearings=[{"x": 0.0, "kyy": 1e6}])
    with pytest.raises(ModelError, match="bearing: missing required key 'model'"):
        Bearing(0.5)


def test_an_unknown_model_names_the_file_the_bearing_and_a_missing_plugin():
    with pytest.raises(ModelError) as info:
        rz.loads(NO_MODEL.replace("kyy = 100.0", 'model = "hydro"'), source="rig.toml")
    text = str(info.value)
    assert text.startswith("rig.toml: bearings[1].model = 'hydro': unknown bearing model 'hydro'; available: ")
    assert all(name in text for name in ("isotropic", "linear", "tabulated")) and "may not be installed" in text
    assert "`ritzedu bearings` lists them" in text


@pytest.mark.parametrize("units", ["dimensionless", "SI"])
def test_a_table_file_that_is_not_a_path_names_the_field(units):
    shaft = ('[shaft]\nkappa_prime = 1000.0\nradius = 0.02\n' if units == "dimensionless" else
             'units = "SI"\n[shaft]\nlength = 1.0\ndiameter = 0.04\nyoungs_modulus = 2.1e11\n'
             'poisson_ratio = 0.3\ndensity = 7850.0\n')
    with pytest.raises(ModelError) as info:
        rz.loads(shaft + '[[bearings]]\nx = 0.0\nmodel = "tabulated"\nfile = 5\n', source="rig.toml")
    assert str(info.value) == ("rig.toml: bearings[0] (model 'tabulated'): file = 5: expected a string, the path "
                               "of a CSV file with the table (relative to the model file)")


SI_SHAFT = ('units = "SI"\n[shaft]\nlength = 1.0\ndiameter = 0.04\nyoungs_modulus = 2.1e11\n'
            'poisson_ratio = 0.3\ndensity = 7850.0\n[[bearings]]\nx = 0.0\n')


@pytest.mark.parametrize("body, shown", [
    ('model = "isotropic"\nk = -1e6', "bearings[0] (model 'isotropic'): k = -1000000.0: must be >= 0.0"),
    ('model = "linear"\nkyy = 1e6\nczz = -50.0', "czz = -50.0: must be >= 0.0"),
    ('model = "tabulated"\nspeeds = [0.0, 200.0, 100.0]\nkyy = [1e6, 1e6, 1e6]\nkzz = [1e6, 1e6, 1e6]',
     "speeds[2] = 100.0 is below speeds[1] = 200.0"),
    ('model = "tabulated"\nspeeds = [0.0, 100.0]\nkyy = [1e6, -2e6]\nkzz = [1e6, 1e6]',
     "kyy[1] = -2000000.0: must be >= 0.0"),
])
def test_si_file_errors_show_the_values_written(body, shown):
    with pytest.raises(ModelError) as info:
        rz.loads(SI_SHAFT + body, source="rig.toml")
    assert str(info.value).startswith("rig.toml: bearings[0] (model ") and shown in str(info.value)


def test_columns_cover_the_eight_coefficients():
    assert COLUMNS == tuple(f"{a}{i}{j}" for a in "kc" for i in "yz" for j in "yz")


# -- a property of every table: rows reproduced, values bounded by the neighbouring rows -----------
@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(0.0, 100.0), min_size=2, max_size=6, unique=True),
       st.data(), st.sampled_from(["linear", "pchip"]))
def test_tabulated_property(speeds, data, interpolation):
    speeds = sorted(speeds)
    if min(np.diff(speeds)) < 1e-6:
        return
    kyy = data.draw(st.lists(st.floats(0.0, 1e3), min_size=len(speeds), max_size=len(speeds)))
    b = Tabulated(speeds=speeds, kyy=kyy, kzz=kyy, interpolation=interpolation, outside="hold")
    for s, k in zip(speeds, kyy):
        assert b.coefficients(s)[0][0, 0] == pytest.approx(k, abs=1e-9)
    s = data.draw(st.floats(speeds[0], speeds[-1]))
    i = min(int(np.searchsorted(speeds, s, side="right")) - 1, len(speeds) - 2)
    lo, hi = sorted((kyy[i], kyy[i + 1]))
    assert lo - 1e-9 <= b.coefficients(s)[0][0, 0] <= hi + 1e-9  # linear and PCHIP do not overshoot
    assert b.coefficients(speeds[-1] + 1.0)[0][0, 0] == pytest.approx(kyy[-1])  # hold
