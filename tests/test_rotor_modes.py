"""The rotor-modes basis family: the rotor's own free-free modes plus static corrections.

Reference values come from independent models: lee2002's critical speeds from the
piecewise-legendre family at N = 24 and N = 32 (agreeing to ten digits; tests/test_fem.py
checks them against the Nelson-McVaugh finite elements of ritzedu.fem), crosscoupled's from
piecewise-legendre at N = 30 and N = 36 (agreeing to 1e-12; the slow test recomputes them), the
thick shaft's and the many-disk shaft's from piecewise-legendre at N = 40 and 50 (1e-13), and
N = 100 (checked against N = 130 by the slow test).
The other checks use facts of the construction: M-orthonormal functions give an identity
inertia matrix, held ends give zero functions, leading blocks equal direct assemblies.
"""

import json

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.assembly.rotor_modes import CONDITIONS, FINE_TOL, MAX_TERMS, STRONG, WEAK_AFTER, RotorModes, fine_model
from ritzedu.errors import BasisError
from ritzedu.model import Bearing, Disk, Rotor, Shaft
from ritzedu.testing import BasisFamilyContract

LEE2002 = np.array([4.0273892253, 4.1715833279, 26.8271459201, 30.6606756436, 33.3395495914, 41.7142821345])
CROSSCOUPLED = np.array([4.9832411496, 4.9839789578, 19.8369641969, 22.3207989901, 31.8920296285, 31.9510889699,
                         46.8363976995])
THICK = np.array([9.3548109024, 11.4382862882, 23.7721601932, 36.2185804579, 37.7843639857])
MANY_DISKS = np.array([4.7292647952, 4.7989532710, 12.5844925961, 13.0373196618, 20.7192293576, 23.6388309393,
                       34.0892884046, 46.6923770284])


def thick_shaft():
    """r = 0.1 (L/r = 10, kappa' from Eq. 5 with kappa = 10/9, nu = 0.3), stiff bearings, a gyroscopic disk."""
    return Rotor(Shaft(2.0 * (10 / 9) / (1.3 * 0.01), 0.1), disks=(Disk(0.3, 0.5, 0.2, 0.15),),
                 bearings=(Bearing(0.1, "isotropic", {"k": 1000.0}), Bearing(0.9, "isotropic", {"k": 1000.0})),
                 name="thick")


def many_disks():
    """19 light disks between two end bearings: many stations, many small gyroscopic moments."""
    return Rotor(Shaft(2738.0, 0.025), disks=tuple(Disk(x, 0.1, 0.07, 0.05) for x in np.linspace(0.05, 0.95, 19)),
                 bearings=(Bearing(0.0, "isotropic", {"k": 100.0}), Bearing(1.0, "isotropic", {"k": 100.0})),
                 name="many disks")


class TestRotorModesContract(BasisFamilyContract):
    family = RotorModes
    terms = 6


class TestRotorModesContractOnLee2002(BasisFamilyContract):
    family = RotorModes
    terms = 9
    rotor = rz.load("lee2002")


def _speeds(system):
    return np.array([c.speed for c in rz.campbell(system).critical_speeds()])


def _errors(rotor, reference, sizes, family="rotor-modes"):
    rotor = rz.load(rotor) if isinstance(rotor, str) else rotor
    big = rz.assemble(rotor, family, max(sizes))
    out = {}
    for n in sizes:
        speeds = _speeds(big.leading(n))
        assert speeds.size == reference.size, f"{rotor.name}, N={n}: {speeds}"
        out[n] = np.max(np.abs(speeds - reference) / reference)
    return out


def test_lee2002_critical_speeds_converge_fast_to_the_piecewise_reference():
    # measured: 9.0e-2 (N=6), 9.9e-6 (8), 1.9e-6 (10), 3.1e-9 (12), 6e-12 (16); piecewise-legendre
    # itself needs N = 14 for 1e-5 (ritzedu.validation), free-free-eb is 2.7e-2 off at N = 10
    err = _errors("lee2002", LEE2002, (6, 8, 10, 12, 16))
    assert err[8] < 3e-5
    assert err[10] < 5e-6
    assert err[12] < 1e-8
    assert err[16] < 1e-10
    assert err[6] > err[8] > err[10] > err[12] > err[16]


def test_crosscoupled_critical_speeds_converge_fast_to_the_piecewise_reference():
    # measured: 1.3e-2 (N=6), 2.7e-6 (8), 8.8e-8 (10), 6.4e-8 (12), 9.5e-12 (16)
    err = _errors("crosscoupled", CROSSCOUPLED, (6, 8, 10, 12, 16))
    assert err[8] < 1e-5
    assert err[10] < 3e-7
    assert err[12] < 2e-7
    assert err[16] < 1e-10


def test_a_thick_shaft_on_stiff_bearings_converges_with_its_gyroscopic_corrections():
    # measured: 2.6e-6 (N=10), 7.4e-8 (12), 4.1e-10 (16); free-free: 6.7e-6, 1.2e-6, 2.3e-7;
    # piecewise-legendre: 1.7e-4 at N = 20
    err = _errors(thick_shaft(), THICK, (10, 12, 16))
    assert err[10] < 1e-5 and err[12] < 3e-7 and err[16] < 2e-9


@pytest.mark.slow
def test_the_free_free_condition_converges_slower_on_stiff_bearings():
    # measured: 1.2e-6 (N=12), 2.3e-7 (16), 500 times the default's error at N = 16
    free = _errors(thick_shaft(), THICK, (12, 16), RotorModes("free-free"))
    assert free[12] < 5e-6 and free[16] < 1e-6
    assert _errors(thick_shaft(), THICK, (16,))[16] < free[16] / 10


def test_many_light_disks_keep_every_critical_speed_from_n_8():
    # measured: 9.4e-4 (N=8), 6.5e-6 (10), 8.4e-7 (12); one unit moment per disk instead of the
    # gyroscopic corrections lost critical speeds up to N = 10
    err = _errors(many_disks(), MANY_DISKS, (8, 10, 12))
    assert err[8] < 3e-3 and err[10] < 2e-5 and err[12] < 3e-6


@pytest.mark.slow
def test_thick_and_many_disk_references_are_converged():
    assert _speeds(rz.assemble(thick_shaft(), "piecewise-legendre", 50)) == pytest.approx(THICK, rel=1e-10)
    many = rz.campbell(rz.assemble(many_disks(), "piecewise-legendre", 130), max_speed=50.0, count=61)
    assert np.array([c.speed for c in many.critical_speeds()]) == pytest.approx(MANY_DISKS, rel=1e-9)


@pytest.mark.slow
def test_crosscoupled_reference_is_converged():
    rotor = rz.load("crosscoupled")
    for n in (30, 36):
        speeds = _speeds(rz.assemble(rotor, "piecewise-legendre", n))
        assert speeds == pytest.approx(CROSSCOUPLED, rel=1e-9)


def test_leading_blocks_equal_direct_assembly():
    rotor = rz.load("lee2002")
    big = rz.assemble(rotor, "rotor-modes", 14)
    small = rz.assemble(rotor, "rotor-modes", 9)
    lead = big.leading(9)
    for name in ("M", "K_shaft", "G1"):
        a, b = getattr(lead, name), getattr(small, name)
        assert np.max(np.abs(a - b)) <= 1e-10 * np.max(np.abs(b)), name
    for (py, pz), (qy, qz) in zip(lead.bearing_values, small.bearing_values):
        assert py == pytest.approx(qy, abs=1e-12) and pz == pytest.approx(qz, abs=1e-12)


def test_functions_are_mass_orthonormal_so_the_bare_inertia_matrix_is_the_identity():
    system = rz.assemble(rz.load("lee2002"), "rotor-modes", 12)
    assert system.M == pytest.approx(np.eye(system.n), abs=1e-11)


@pytest.mark.parametrize("left,right", [("pinned", "free"), ("clamped", "pinned"), ("guided", "free"),
                                        ("free", "clamped")])
def test_ends_are_respected(left, right):
    rotor = rz.load("lee2002").replace(supports=rz.model.Supports(left, right))
    system = rz.assemble(rotor, "rotor-modes", 8)
    ends = np.array([0.0, 1.0])
    for field, held in (("v", ("pinned", "clamped")), ("alpha", ("clamped", "guided"))):
        values = system.bases[field].values(ends)
        for i, end in enumerate((left, right)):
            size = np.max(np.abs(values[i]))
            if end in held:
                assert size < 1e-12, (field, end, size)
            else:
                assert size > 1e-3, (field, end, size)


def test_pinned_pinned_shaft_modes_are_the_closed_form_frequencies():
    # a bare pinned-pinned Timoshenko shaft: its modes are sin(k pi x), so the Ritz model on the
    # first functions reproduces the lowest frequency of the closed form (tests/test_fem.py's formula)
    from tests.test_fem import timoshenko_frequencies

    shaft = rz.Shaft(2738.0, 0.02499)
    rotor = rz.Rotor(shaft, supports="pinned")
    system = rz.assemble(rotor, "rotor-modes", 4)
    w = np.sort(np.sqrt(np.abs(np.linalg.eigvals(np.linalg.solve(system.M, system.K(0.0))))))
    exact = timoshenko_frequencies(shaft.kappa_prime, shaft.radius, np.pi)[0]
    assert w[0] == pytest.approx(exact, rel=1e-9)


def test_corrections_and_modes_come_in_their_order_and_dependent_candidates_are_dropped():
    rotor = rz.load("lee2002")  # bearings at 0 and 0.5, a disk at 1
    disp = rz.assemble(rotor, "rotor-modes", 8).bases["v"].info["sources"]
    assert disp == ("force at x=0", "force at x=0.5", "mode 1", "mode 2", "gyroscopic correction of mode 1",
                    "gyroscopic correction of mode 2", "mode 3", "mode 4")
    # free-free: the two rigid-body modes carry one rotation between them, so the rotation
    # series skips one of them and still has its 8 functions
    free = rz.assemble(rotor, RotorModes("free-free"), 8)
    rot = free.bases["alpha"].info["sources"]
    assert rot[:4] == ("force at x=0", "force at x=0.5", "mode 1", "gyroscopic correction of mode 1")
    assert "mode 2" not in rot and len(rot) == len(free.bases["v"].info["sources"]) == 8
    assert free.bases["v"].info["frequencies"][:2] == pytest.approx([0.0, 0.0], abs=1e-4)


def test_the_fine_model_is_cached_converged_and_reported():
    rotor = rz.load("lee2002")
    rz.assemble(rotor, "rotor-modes", 6)
    before = fine_model.cache_info().hits
    system = rz.assemble(rotor, "rotor-modes", 10)
    assert fine_model.cache_info().hits > before
    info = system.bases["v"].info
    assert info["fine_change"] <= FINE_TOL
    assert info["n_fine"] >= MAX_TERMS and info["elements"] >= 4
    assert system.bases["v"].breakpoints == pytest.approx(np.linspace(0.0, 1.0, info["elements"] + 1)[1:-1])
    assert f"N_fine={info['n_fine']}" in system.bases["v"].label


def test_bearing_coefficients_change_the_default_basis_but_not_the_free_free_one():
    rotor = rz.load("lee2002")
    stiffer = rotor.with_bearing(0, kyy=4000.0)
    x = np.linspace(0.0, 1.0, 11)
    free = RotorModes("free-free")
    a, b = (rz.assemble(r, free, 8).bases["v"].values(x) for r in (rotor, stiffer))
    assert np.array_equal(a, b)
    a, b = (rz.assemble(r, "rotor-modes", 8).bases["v"].values(x) for r in (rotor, stiffer))
    assert not np.allclose(a, b)
    # the supported modes of lee2002: its speed-0 bearing modes, about 4.1 (the critical speeds are 4.03, 4.17)
    assert rz.assemble(rotor, "rotor-modes", 8).bases["v"].info["frequencies"][0] == pytest.approx(4.11, abs=0.01)


def test_free_free_condition_converges_too():
    # measured: 3.0e-7 at N = 10 (the default: 1.9e-6), 1.3e-8 at N = 12 (3.1e-9)
    speeds = _speeds(rz.assemble(rz.load("lee2002"), RotorModes("free-free"), 10))
    assert speeds == pytest.approx(LEE2002, rel=1e-6)
    assert CONDITIONS[0] == RotorModes().condition == "as-supported"
    with pytest.raises(BasisError, match="condition"):
        RotorModes("supported")


def test_a_bearing_without_coefficients_at_rest_counts_as_free_there():
    # a table that starts at speed 1 and refuses to extrapolate: no stiffness at rest
    table = {"speeds": [1.0, 50.0], "kyy": [400.0, 400.0], "kzz": [600.0, 600.0], "outside": "error"}
    rotor = rz.load("lee2002").replace(bearings=(Bearing(0.0, "tabulated", table),
                                                 rz.load("lee2002").bearings[1]))
    with pytest.raises(Exception):
        rotor.bearings[0].model_instance().coefficients(0.0)
    basis = RotorModes().build(8, "displacement", "free", "free", rotor)
    assert basis.n == 8 and np.all(np.isfinite(basis.values(np.linspace(0.0, 1.0, 5))))


def test_too_many_terms_is_a_basis_error_naming_the_limit():
    with pytest.raises(BasisError, match=f"at most {MAX_TERMS}"):
        rz.assemble(rz.load("lee2002"), "rotor-modes", MAX_TERMS + 1)


def test_cli_critical_with_estimate_and_campbell(capsys):
    from ritzedu.cli import main

    assert main(["critical", "lee2002", "--basis", "rotor-modes", "--terms", "12", "--estimate", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    rows = data["critical_speeds"]
    assert data["basis"] == "rotor-modes" and len(rows) == 6
    speeds = np.array([r["speed"] for r in rows])
    assert speeds == pytest.approx(LEE2002, rel=1e-7)
    errors = [r.get("error", r.get("estimate")) for r in rows]
    assert all(e is not None for e in errors), rows[0]
    assert main(["campbell", "lee2002", "--basis", "rotor-modes", "--terms", "8", "--speeds", "0:40:5",
                 "--json"]) == 0
    assert len(json.loads(capsys.readouterr().out)["speeds"]) == 5


def test_stability_onset_of_crosscoupled_agrees_with_the_piecewise_family():
    # piecewise-legendre at N = 24 gives 9.970501433 (measured; rotor-modes N = 10 is 3e-11 from it)
    onset = rz.stability(rz.assemble(rz.load("crosscoupled"), "rotor-modes", 10)).onset_speed
    assert onset == pytest.approx(9.970501433, rel=1e-8)


@pytest.mark.slow
def test_lee2002_agrees_with_the_finite_element_model():
    # ritzedu.fem, 32 Nelson-McVaugh elements: converged to 1e-4 (tests/test_fem.py)
    from ritzedu.fem import assemble_fem

    fem = rz.campbell(assemble_fem(rz.load("lee2002"), elements=32), max_speed=45.0, count=10)
    fem_speeds = np.array(fem.critical_speeds(xtol=1e-8).speeds)
    ritz = _speeds(rz.assemble(rz.load("lee2002"), "rotor-modes", 10))
    assert ritz == pytest.approx(fem_speeds, rel=1e-4)


# the stepped, tapered, sleeved SI rig of tests/test_sections.py: piecewise-legendre at N = 40
# (N = 30 agrees to 3e-10; the slow test recomputes it)
STEPPED = np.array([7.9449674505, 7.9503453648, 29.8554118169, 32.0344826580, 59.5581908710])


def _stepped_rig():
    from tests.test_sections import RIG

    return rz.loads(RIG)


def _stepped_speeds(system):
    return np.array([c.speed for c in rz.campbell(system, max_speed=60.0, count=121).critical_speeds()])


def test_a_stepped_rotor_gets_its_section_breaks_and_converges():
    # measured: 2.4e-7 (N=8), 2.2e-8 (10), 1.5e-10 (12); free-free: 4.6e-4, 6.1e-6, 3.5e-6
    rig = _stepped_rig()
    big = rz.assemble(rig, "rotor-modes", 12)
    assert {0.3, 0.7} <= {round(b, 12) for b in big.bases["v"].breakpoints}
    err = {n: np.max(np.abs(_stepped_speeds(big.leading(n)) / STEPPED - 1.0)) for n in (8, 10, 12)}
    assert err[8] < 1e-6 and err[10] < 1e-7 and err[12] < 1e-9


@pytest.mark.slow
def test_the_stepped_reference_is_converged():
    speeds = _stepped_speeds(rz.assemble(_stepped_rig(), "piecewise-legendre", 30))
    assert speeds == pytest.approx(STEPPED, rel=1e-9)


def test_a_seal_is_a_station_with_a_force_correction_and_its_added_mass_in_the_modes():
    seal = Bearing(0.3, "tabulated", {"speeds": [0.0, 50.0], "kyy": [20.0, 30.0], "kzz": [20.0, 30.0],
                                      "myy": [0.08, 0.08], "mzz": [0.08, 0.08], "outside": "hold"}, "", "seal")
    rotor = rz.load("lee2002")
    rotor = rotor.replace(bearings=rotor.bearings + (seal,))
    system = rz.assemble(rotor, "rotor-modes", 10)
    # 30 against the bearings' 651.9: a weak station (below STRONG = 0.1 of the strongest), so its
    # correction follows the first WEAK_AFTER pairs of modes (and their gyroscopic corrections)
    assert STRONG * 651.9 > 30.0
    sources = rz.assemble(rotor, "rotor-modes", 30).bases["v"].info["sources"]
    assert sources[:2] == ("force at x=0", "force at x=0.5")
    weak = sources.index("force at x=0.3 (weak station)")
    assert sources.index(f"mode {2 * WEAK_AFTER}") < weak < sources.index(f"mode {2 * WEAK_AFTER + 1}")
    # as strong as the bearings: its correction comes with theirs, before the modes
    strong = Bearing(0.3, "linear", {"kyy": 400.0, "kzz": 400.0}, "", "seal")
    sources = rz.assemble(rotor.replace(bearings=rotor.bearings[:2] + (strong,)), "rotor-modes", 6).bases["v"].info["sources"]
    assert sources[:3] == ("force at x=0", "force at x=0.3", "force at x=0.5")
    # the fine model's M has the seal's added mass, as the assembly's does: still the identity
    assert system.M == pytest.approx(np.eye(system.n), abs=1e-11)
