"""Property-based tests: the structure of docs/theory/matrices.md, docs/theory/state_space.md holds for random rotors."""

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import ritzedu as rz

positions = st.floats(0.0, 1.0)


@st.composite
def rotors(draw, damped=True, symmetric=False):
    radius = draw(st.floats(0.01, 0.08))
    kappa = 2 * (10 / 9) / (1.3 * radius**2)
    disks = tuple(
        rz.Disk(draw(positions), draw(st.floats(0.05, 2.0)), draw(st.floats(0.0, 0.3)), draw(st.floats(0.0, 0.3)))
        for _ in range(draw(st.integers(0, 3)))
    )
    # two or more bearings at least 0.2 apart, not much softer than the shaft: a well-supported rotor
    # (two soft bearings almost at one point make the rotor nearly free, and its lowest eigenvalues
    # then carry round-off of order eps ||A||, beyond the 1e-9 relative tolerances asserted here)
    xs = draw(st.lists(st.integers(0, 5), min_size=2, max_size=4, unique=True))
    bearings = []
    for x in xs:
        x = x / 5 + draw(st.floats(0.0, 0.0 if x == 5 else 0.05))
        kyy, kzz = draw(st.floats(10.0, 1e3)), draw(st.floats(10.0, 1e3))
        kyz = 0.0 if symmetric else draw(st.floats(-50.0, 50.0))
        kzy = kyz if symmetric else draw(st.floats(-50.0, 50.0))
        c = draw(st.floats(0.0, 10.0)) if damped else 0.0
        bearings.append(rz.Bearing(x, "linear", {"kyy": kyy, "kzz": kzz, "kyz": kyz, "kzy": kzy,
                                                 "cyy": c, "czz": c}))
    ends = st.sampled_from(["free", "pinned", "clamped", "guided"])
    supports = rz.Supports({"y": draw(ends), "z": draw(ends)}, {"y": draw(ends), "z": draw(ends)})
    return rz.Rotor(rz.Shaft(kappa, radius), disks, tuple(bearings), supports)


families = st.sampled_from(["free-free-eb", "legendre", "eb-modes", "piecewise-legendre"])


def build(rotor, family, n):
    """The assembled system, or None when the family cannot serve the rotor's ends or size
    (free-free-eb admits free ends only; piecewise-legendre needs a vertex per station)."""
    try:
        return rz.assemble(rotor, family, n)
    except rz.errors.BasisError:
        return None
sizes = st.integers(2, 12)
speeds = st.floats(0.0, 60.0)
FAST = settings(max_examples=30, deadline=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


@FAST
@given(rotors(), families, sizes, speeds)
def test_matrix_structure(rotor, family, n, speed):
    s = build(rotor, family, n)
    assume(s is not None)
    M, C, G, K = s.matrices(speed)
    assert np.array_equal(M, M.T) and np.linalg.eigvalsh(M).min() > 0
    assert np.array_equal(G, -G.T)
    assert np.allclose(C, C.T)  # the direct damping here is symmetric


@FAST
@given(rotors(symmetric=True), families, sizes)
def test_symmetric_bearings_give_symmetric_k(rotor, family, n):
    s = build(rotor, family, n)
    assume(s is not None)
    K = s.K(0.0)
    assert np.array_equal(K, K.T)


@FAST
@given(rotors(damped=False, symmetric=True), families, sizes, speeds)
def test_undamped_conservative_rotors_have_imaginary_eigenvalues(rotor, family, n, speed):
    s = build(rotor, family, n)
    assume(s is not None)
    lam = rz.modal(s, speed).all_eigenvalues
    # the documented round-off of the solver, 2n eps |B| (B the matrix handed to LAPACK; |B| ~ max|lambda|
    # in the scaled modal form; ritzedu.analysis.eigen.roundoff_bound). A bound per eigenvalue
    # (1e-9 |lambda|) failed for stiff models, whose small eigenvalues carry the round-off of the largest
    from ritzedu.analysis.eigen import roundoff_bound

    assert np.all(np.abs(lam.real) <= roundoff_bound(lam, s, speed))


def eigenvalue_condition(A):
    """Largest eigenvalue condition number 1/|y^H x| (unit left y and right x), by scipy."""
    from scipy.linalg import eig

    _, vl, vr = eig(A, left=True, right=True)
    vl /= np.linalg.norm(vl, axis=0)
    vr /= np.linalg.norm(vr, axis=0)
    return 1.0 / np.abs(np.sum(vl.conj() * vr, axis=0)).min()


@FAST
@given(rotors(), families, sizes, speeds)
def test_bi_orthonormality_for_any_rotor(rotor, family, n, speed):
    system = build(rotor, family, n)
    assume(system is not None)
    result = rz.modal(system, speed)
    try:
        residual = result.biorthogonality_residual()
    except rz.errors.AnalysisError as exc:
        # only a (nearly) defective system may refuse: e.g. equal y and z stiffness with one-sided
        # cross-coupling k_zy makes K = [[A, 0], [B, A]], a Jordan block. The solver refuses a
        # cluster whose unit eigenvectors span less than DEFECT_ANGLE = 1e-4 (smallest singular
        # value), i.e. eigenvalue condition numbers of at least ~1/(sqrt(2) 1e-4) = 7e3; asserted
        # here with a margin of 7 (a threshold at the edge, 1e5 against 99292, failed by luck)
        from ritzedu.analysis.eigen import DEFECT_ANGLE

        assert "defective" in str(exc)
        assert eigenvalue_condition(system.state_matrix(speed)) > 0.1 / DEFECT_ANGLE
    else:
        # the residual is scaled by sqrt(c_i c_j) once; what is left of the round-off grows like
        # eps * max c_j (c_j the eigenvalue condition numbers), so nearly defective systems that are
        # not refused (c ~ 5e6: equal kyy = kzz with one-sided kzy at speed 0) sit above 1e-9
        bound = max(1e-9, 100 * np.finfo(float).eps * eigenvalue_condition(system.state_matrix(speed)))
        assert residual <= bound
