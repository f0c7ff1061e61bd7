"""State-space eigen-analysis (theory: docs/theory/state_space.md): structure, closed forms and the paper's rotor."""

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.errors import AnalysisError

from conftest import rigid_closed_form, rigid_rotor


def test_undamped_eigenvalues_are_purely_imaginary(lee2002):
    undamped = lee2002.with_bearing(0, cyy=0.0, czz=0.0).with_bearing(1, cyy=0.0, czz=0.0)
    for speed in (0.0, 10.0, 40.0):
        lam = rz.modal(undamped, speed).all_eigenvalues
        assert np.all(np.abs(lam.real) <= 1e-9 * np.abs(lam))


def test_bi_orthonormality(lee_system):
    for speed in (0.0, 4.0, 31.5):
        result = rz.modal(lee_system, speed)
        assert result.form == "paper"
        assert result.biorthogonality_residual() <= 1e-9
        # left eigenvectors solve the adjoint problem R^T PhiL = lambda S^T PhiL (Eq. 27)
        S, R = result.S, result.R
        L, lam = result.left_vectors, result.eigenvalues
        assert np.abs(R.T @ L - (S.T @ L) * lam).max() <= 1e-8 * np.abs(R).max()


def test_rigid_rotor_against_its_closed_form():
    rotor = rigid_rotor(k=1e-4)
    for speed in (0.0, 0.02, 0.1):
        exact = rigid_closed_form(rotor, speed)
        result = rz.modal(rotor, speed)
        freqs = result.frequencies[:4]
        # translation is a double root (y and z); the conical pair splits with speed
        expected = sorted([exact["translation"]] * 2 + [exact["forward"], exact["backward"]])
        assert freqs == pytest.approx(expected, rel=1e-4)


def _conical(result, exact):
    """The forward and backward conical modes: nearest to the closed-form frequencies."""
    f = result.frequencies
    return int(np.argmin(np.abs(f - exact["forward"]))), int(np.argmin(np.abs(f - exact["backward"])))


def test_forward_rises_and_backward_falls_with_speed():
    rotor = rigid_rotor(k=1e-4)
    previous = None
    for speed in (0.02, 0.05, 0.1):
        result = rz.modal(rotor, speed)
        ex = rigid_closed_form(rotor, speed)
        kf, kb = _conical(result, ex)
        # the translation pair is degenerate (unaffected by speed), the conical pair is not:
        # its two modes are pure forward and pure backward circles
        assert result.whirl[kf] == "forward" and result.whirl[kb] == "backward"
        assert result.whirl_ratios[kf] == pytest.approx(1.0, abs=1e-4)
        assert result.whirl_ratios[kb] == pytest.approx(-1.0, abs=1e-4)
        pair = result.frequencies[kf], result.frequencies[kb]
        if previous is not None:
            assert pair[0] > previous[0] and pair[1] < previous[1]
        previous = pair


def test_log_decrement_and_damping_ratio_definitions():
    result = rz.modal(rigid_rotor(c=1e-3), 0.1)
    lam = result.eigenvalues
    assert np.allclose(result.log_decrements, -2 * np.pi * lam.real / np.abs(lam.imag))
    assert np.allclose(result.damping_ratios, -lam.real / np.abs(lam))
    assert np.all(result.log_decrements[:4] > 0) and result.stable


def test_rigid_body_freedom_uses_the_identity_form():
    rotor = rigid_rotor().replace(bearings=())  # no support at all
    system = rz.assemble(rotor, "free-free-eb", 8)
    assert system.has_rigid_body_freedom()
    result = rz.modal(system, 0.5)
    assert result.form == "identity"
    assert result.rigid_body.sum() >= 3  # translation (y, z) and rotation: zero eigenvalues
    rigid = result.frequencies[result.rigid_body]
    moving = result.frequencies[~result.rigid_body]
    # a free spinning rigid body nutates at Omega I_p / I_t (closed form): a rigid-body mode too
    # (no strain energy); then the bending modes
    ex = rigid_closed_form(rigid_rotor(), 0.5)
    assert rigid.max() == pytest.approx(0.5 * ex["I_p"] / ex["I_t"], rel=1e-3)
    assert np.all(moving[0:3] > 10.0)
    with pytest.raises(AnalysisError, match="rigid-body"):
        result.left_vectors
    with pytest.raises(AnalysisError, match="nonsingular K"):
        rz.modal(system, 0.5, form="paper")


def test_state_matrices_paper_form(lee_system):
    S, R = lee_system.state_matrices(2.0, "paper")
    M, C, G, K = lee_system.matrices(2.0)
    n = lee_system.n
    assert np.array_equal(S[:n, :n], -K) and np.array_equal(S[n:, n:], M)
    assert np.array_equal(R[n:, n:], -(G + C)) and np.array_equal(R[:n, n:], -K)
    A = lee_system.state_matrix(2.0)
    assert np.allclose(S @ A, R, atol=1e-9 * np.abs(R).max())


# --- the paper's statements about lee2002 (theory: docs/theory/example.md) -------------------------------
def test_lee2002_six_critical_speeds_as_the_paper_describes(lee_campbell):
    cs = lee_campbell.critical_speeds()
    speeds = cs.speeds
    assert len(cs) == 6
    # the first backward and the second forward, both near Omega = 4
    assert cs[0].whirl == "backward" and cs[1].whirl == "forward"
    assert np.all(np.abs(speeds[:2] - 4.0) < 0.5)
    # four between 25 and 45, strongly damped, modal damping ratios up to about 0.122
    assert np.all((speeds[2:] > 25) & (speeds[2:] < 45))
    zeta = np.array([c.damping_ratio for c in cs])
    assert zeta[2:].min() > 5 * zeta[:2].max()
    assert zeta.max() == pytest.approx(0.122, abs=0.005)
    # Fig. 8 / Sec. 6: the fifth is backward and the sixth forward
    assert cs[4].whirl == "backward" and cs[5].whirl == "forward"


def test_lee2002_rezoning_has_converged_by_n10(lee2002):
    at10 = rz.find_critical_speeds(lee2002, terms=10).speeds
    at16 = rz.find_critical_speeds(lee2002, terms=16).speeds
    # the paper: converged by N = 10; ours within 3 % of the N = 16 values, the first two far closer
    assert np.all(np.abs(at10 / at16 - 1) < 0.03)
    assert np.all(np.abs(at10[:2] / at16[:2] - 1) < 1e-3)


@pytest.mark.parametrize("k", [0.0, 1e-12, 1e-9, 1e-6, 1e-3, 1.0, 400.0, 1e6])
@pytest.mark.parametrize("cross", [0.0, 0.5])
@pytest.mark.parametrize("basis", ["free-free-eb", "piecewise-legendre"])
def test_the_rigid_body_test_agrees_with_the_singular_values(k, cross, basis):
    """The cheap test (one Cholesky factorisation of sym(K) - t I) decides only where it is sure;
    its answer equals the definition, sigma_min(K) <= 1e-10 sigma_max(K), computed here directly
    (soft to stiff bearings, with and without cross-coupling k_yz = -k_zy = cross k)."""
    from ritzedu.model import Bearing

    bearings = tuple(Bearing(x, "linear", {"kyy": k, "kzz": 1.5 * k, "kyz": cross * k, "kzy": -cross * k})
                     for x in (0.0, 0.6))
    system = rz.assemble(rz.load("lee2002").replace(bearings=bearings), basis, 10)
    s = np.linalg.svd(system.K(0.0), compute_uv=False)
    assert system.has_rigid_body_freedom() == bool(s[-1] <= 1e-10 * s[0])
