"""Assembled matrices have the structure of docs/theory/matrices.md."""

import numpy as np
import pytest
from scipy.integrate import quad

import ritzedu as rz
from ritzedu.errors import BasisError


def test_structure_of_lee2002(lee_system):
    s = lee_system
    M, C, G, K = s.matrices(3.0)
    assert np.array_equal(M, M.T)
    assert np.linalg.eigvalsh(M).min() > 0
    assert np.abs(s.G1 + s.G1.T).max() == 0.0
    assert np.array_equal(K, K.T)  # the bearings are symmetric (no cross-coupling)
    assert np.allclose(G, 3.0 * s.G1)
    # G1 couples only alpha and beta (Eq. 19)
    sl = s.slices
    mask = np.zeros_like(s.G1, dtype=bool)
    mask[sl["alpha"], sl["beta"]] = mask[sl["beta"], sl["alpha"]] = True
    assert np.abs(s.G1[~mask]).max() == 0.0


def test_entries_against_independent_integration(lee2002):
    """A few entries recomputed with scipy.integrate.quad from the formulas of docs/theory/matrices.md."""
    s = rz.assemble(lee2002, "free-free-eb", 6)
    sl = s.slices
    psi = s.bases["v"]
    r, kap = lee2002.shaft.radius, lee2002.shaft.kappa_prime
    disk = lee2002.disks[0]

    def f(j, x):
        return psi.values(np.array([x]))[0, j]

    def d(j, x):
        return psi.slopes(np.array([x]))[0, j]

    j, n = 3, 5
    mv = quad(lambda x: f(j, x) * f(n, x), 0, 1, limit=200)[0] + disk.mass_ratio * f(j, 1.0) * f(n, 1.0)
    assert s.M[sl["v"], sl["v"]][j, n] == pytest.approx(mv, abs=1e-10)
    ma = r**2 / 4 * quad(lambda x: f(j, x) * f(n, x), 0, 1, limit=200)[0] \
        + disk.mass_ratio * disk.transverse_gyration**2 * f(j, 1.0) * f(n, 1.0)
    assert s.M[sl["alpha"], sl["alpha"]][j, n] == pytest.approx(ma, abs=1e-12)
    jj, nn = 3, 4  # an entry that is not zero by symmetry
    kva = -kap * quad(lambda x: d(jj, x) * f(nn, x), 0, 1, limit=200)[0]
    assert abs(kva) > 1.0
    assert s.K_shaft[sl["v"], sl["alpha"]][jj, nn] == pytest.approx(kva, rel=1e-9)
    assert s.K_shaft[sl["w"], sl["beta"]][jj, nn] == pytest.approx(-kva, rel=1e-9)
    kaa = quad(lambda x: d(j, x) * d(n, x) + kap * f(j, x) * f(n, x), 0, 1, limit=200)[0]
    assert s.K_shaft[sl["alpha"], sl["alpha"]][j, n] == pytest.approx(kaa, rel=1e-9)
    bbar = r**2 / 2 * quad(lambda x: f(j, x) * f(n, x), 0, 1, limit=200)[0] \
        + disk.mass_ratio * disk.polar_gyration**2 * f(j, 1.0) * f(n, 1.0)
    assert s.G1[sl["alpha"], sl["beta"]][j, n] == pytest.approx(-bbar, abs=1e-12)
    assert s.G1[sl["beta"], sl["alpha"]][n, j] == pytest.approx(bbar, abs=1e-12)
    # bearing stiffness Kb_yy = sum_b k_yy psi(x_b) psi(x_b)^T (Eq. 15)
    kb = sum(b.params["kyy"] * f(j, b.x) * f(n, b.x) for b in lee2002.bearings)
    assert s.K(0.0)[sl["v"], sl["v"]][j, n] - s.K_shaft[sl["v"], sl["v"]][j, n] == pytest.approx(kb, rel=1e-12)


def test_quadrature_is_exact(lee2002):
    a = rz.assemble(lee2002, "free-free-eb", 12)
    b = rz.assemble(lee2002, "free-free-eb", 12, points=3 * a.bases["v"].quadrature_points)
    for name in ("M", "K_shaft", "G1"):
        A, B = getattr(a, name), getattr(b, name)
        assert np.abs(A - B).max() <= 1e-12 * np.abs(B).max()
    c = rz.assemble(lee2002, "legendre", 9)
    d = rz.assemble(lee2002, "legendre", 9, points=40)
    assert np.abs(c.K_shaft - d.K_shaft).max() <= 1e-12 * np.abs(d.K_shaft).max()


def test_cross_coupled_bearing_places_kyz_in_v_rows_w_columns(lee2002):
    rotor = lee2002.with_bearing(0, kyz=10.0, kzy=-3.0)
    s = rz.assemble(rotor, "free-free-eb", 6)
    sl = s.slices
    K = s.K(0.0)
    psi0 = s.bases["v"].values(np.array([0.0]))[0]
    assert np.allclose(K[sl["v"], sl["w"]], 10.0 * np.outer(psi0, psi0))
    assert np.allclose(K[sl["w"], sl["v"]], -3.0 * np.outer(psi0, psi0))
    assert not np.allclose(K, K.T)


def test_different_rotation_size_and_family(lee2002):
    s = rz.assemble(lee2002, "free-free-eb", 8, rotation_basis="legendre", rotation_terms=5)
    assert s.sizes == {"v": 8, "alpha": 5, "w": 8, "beta": 5}
    assert s.M.shape == (26, 26)
    assert s.G1[s.slices["alpha"], s.slices["beta"]].shape == (5, 5)


def test_bad_requests():
    rotor = rz.load("lee2002")
    with pytest.raises(BasisError, match="terms = 0"):
        rz.assemble(rotor, "free-free-eb", 0)
    with pytest.raises(ValueError, match="unknown basis family 'fourier'.*available"):
        rz.assemble(rotor, "fourier", 5)
    pinned = rotor.replace(supports=rz.Supports("pinned", "free"))
    with pytest.raises(BasisError, match="cannot build displacement functions"):
        rz.assemble(pinned, "free-free-eb", 5)


def test_bearing_matrices_are_the_sum_of_outer_products_of_eqs_15_20_21():
    """Kb = sum_b sum_ij k_ij psi_i(x_b) psi_j(x_b)^T (Cb likewise), written out term by term here,
    on three anisotropic, cross-coupled (skew and symmetric), damped bearings."""
    from ritzedu.model import Bearing

    params = ({"kyy": 400.0, "kzz": 650.0, "kyz": 80.0, "kzy": -80.0, "cyy": 5.0, "czz": 3.0, "cyz": 1.0},
              {"kyy": 10.0, "kzz": 20.0, "kyz": 3.0, "kzy": 3.0, "czy": -2.0},
              {"kyy": 1e3, "kzz": 2e3, "cyy": 0.5, "czz": 0.7})
    rotor = rz.load("lee2002").replace(bearings=tuple(Bearing(x, "linear", p) for x, p in zip((0.0, 0.45, 0.9), params)))
    for basis in ("free-free-eb", "piecewise-legendre"):
        system = rz.assemble(rotor, basis, 8)
        Kb, Cb = system.bearing_matrices(0.0)
        K_ref, C_ref = np.zeros_like(Kb), np.zeros_like(Cb)
        for model, pair in zip(system.bearing_models, system.bearing_values):
            k, c = model.coefficients(0.0)
            for i in range(2):
                for j in range(2):
                    K_ref += k[i, j] * np.outer(pair[i], pair[j])
                    C_ref += c[i, j] * np.outer(pair[i], pair[j])
        np.testing.assert_allclose(Kb, K_ref, rtol=0, atol=1e-12 * np.abs(K_ref).max())
        np.testing.assert_allclose(Cb, C_ref, rtol=0, atol=1e-12 * np.abs(C_ref).max())
