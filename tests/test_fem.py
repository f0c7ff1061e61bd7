"""The reference finite-element model: Timoshenko elements checked against beam theory and the Ritz series.

Reference values: closed forms derived here from the field equations (pinned and
guided Timoshenko beams, spinning or not), the published stiffness matrix of the
element (Przemieniecki 1968; Friswell et al., *Dynamics of Rotating Machines*, 2010, ch. 5),
the Euler-Bernoulli cantilever root 1.8751, and lee2002's critical speeds from an
independent, converged Ritz model (see LEE2002_RITZ).
"""

import numpy as np
import pytest
from scipy.linalg import eigh

import ritzedu as rz
from ritzedu.fem import assemble_fem, build_mesh, element_matrices, shape_functions
from ritzedu.fem.convergence import fem_convergence
from ritzedu.fem.element import Z_FLIP


# lee2002's six critical speeds and log decrements from the piecewise-legendre Ritz family
# (C0 p-version split at the bearing and disk) at N = 24 and N = 32: the two
# agree to all ten digits shown, so these are converged (an independent method: global Ritz
# functions, not nodal elements).
LEE2002_RITZ = {
    "speeds": [4.0273892253, 4.1715833279, 26.8271459201, 30.6606756436, 33.3395495914, 41.7142821345],
    "log_decrements": [0.0207553488, 0.0112260450, 0.7336937256, 0.3548760936, 0.4313054359, 0.3090161764],
}


def thick_shaft(supports="pinned", radius=0.1):
    """A stubby shaft, r = 0.1 (L/r = 10), kappa' from Eq. 5 with kappa = 10/9, nu = 0.3: shear and
    rotary inertia change its frequencies by several per cent."""
    return rz.Rotor(rz.Shaft(2.0 * (10 / 9) / (1.3 * radius**2), radius), supports=supports, name="thick")


def timoshenko_frequencies(kappa, r, k, speed=0.0):
    """Whirl frequencies of sin/cos(kx) modes of the spinning Timoshenko shaft (theory: docs/theory/scaling.md, docs/theory/energies.md).

    Field equations (y plane, z plane with gamma = -beta, as in the element):
    v_tt - kappa'(v'' - alpha') = 0, (r^2/4) alpha_tt - (r^2/2) Omega beta_t - alpha'' - kappa'(v' - alpha) = 0,
    w_tt - kappa'(w'' + beta') = 0, (r^2/4) beta_tt + (r^2/2) Omega alpha_t - beta'' + kappa'(w' + beta) = 0.
    With u = v + i w, theta = alpha - i beta: u = U sin(kx) e^{i w t}, theta = A cos(kx) e^{i w t}:
    (kappa' k^2 - w^2) U - kappa' k A = 0 and -kappa' k U + (k^2 + kappa' - (r^2/4) w^2 + (r^2/2) Omega w) A = 0.
    The determinant is a quartic in w; a root w > 0 whirls forward (from +Y to +Z), w < 0 backward.
    Returns (forward, backward) of the lower (flexural) pair, both positive.
    """
    a = r * r / 4.0
    if speed == 0.0:  # a quadratic in w^2: a w^4 - (a kappa k^2 + k^2 + kappa) w^2 + kappa k^4 = 0
        b = a * kappa * k * k + k * k + kappa
        w = np.sqrt(2.0 * kappa * k**4 / (b + np.sqrt(b * b - 4.0 * a * kappa * k**4)))  # small root, stably
        return w, w
    g = r * r / 2.0 * speed
    # (kappa k^2 - w^2)(k^2 + kappa - a w^2 + g w) - kappa^2 k^2 = 0, expanded in powers of w
    poly = np.polynomial.Polynomial([kappa * k * k, 0.0, -1.0]) * np.polynomial.Polynomial(
        [k * k + kappa, g, -a]) - kappa * kappa * k * k
    roots = poly.roots().real
    return roots[roots > 0].min(), -roots[roots < 0].max()


def _frequencies(system):
    """Undamped, non-spinning natural frequencies sqrt(eig(K, M)), ascending."""
    return np.sqrt(eigh(system.K(0.0), system.M, eigvals_only=True))


# -- the element ---------------------------------------------------------------------------
@pytest.mark.parametrize("h, kappa", [(0.05, 2738.0), (0.25, 171.0), (0.1, 1e7)])
def test_element_matrices_are_symmetric_and_rigid_motions_cost_no_energy(h, kappa):
    e = element_matrices(h, kappa, 0.05)
    for plane in ("y", "z"):
        M, K = e[f"mass_{plane}"], e[f"stiffness_{plane}"]
        assert np.allclose(M, M.T, rtol=0, atol=1e-15 * np.abs(M).max())
        assert np.allclose(K, K.T, rtol=0, atol=1e-13 * np.abs(K).max())
        assert np.all(np.linalg.eigvalsh(M) > 0)
        # displacement = x: alpha = +1 (strain v' - alpha), beta = -1 (strain w' + beta, Eq. 4)
        s = 1.0 if plane == "y" else Z_FLIP[1]
        translation = np.array([1.0, 0.0, 1.0, 0.0])
        rotation = np.array([0.0, s, h, s])
        for d in (translation, rotation):
            assert np.abs(K @ d).max() <= 1e-9 * np.abs(K).max()
        assert translation @ M @ translation == pytest.approx(h, rel=1e-13)  # rho A h, scaled
    # polar part of Bbar for alpha = 1 and beta = 1 throughout: (r^2/2) h
    dy, dz = np.array([0.0, 1.0, h, 1.0]), np.array([0.0, 1.0, -h, 1.0])
    assert dy @ e["polar"] @ dz == pytest.approx(0.5 * 0.05**2 * h, rel=1e-12)


@pytest.mark.parametrize("h, kappa", [(0.05, 2738.0), (0.3, 50.0)])
def test_element_stiffness_is_the_published_timoshenko_matrix(h, kappa):
    """K = EI / (h^3 (1 + Phi)) [[12, 6h, -12, 6h], [6h, (4 + Phi)h^2, -6h, (2 - Phi)h^2], ...],
    Phi = 12 EI / (kappa G A h^2), with EI = 1 and kappa G A = kappa' (Eq. 5)."""
    p = 12.0 / (kappa * h * h)
    K = np.array([[12, 6 * h, -12, 6 * h], [6 * h, (4 + p) * h * h, -6 * h, (2 - p) * h * h],
                  [-12, -6 * h, 12, -6 * h], [6 * h, (2 - p) * h * h, -6 * h, (4 + p) * h * h]]) / (h**3 * (1 + p))
    e = element_matrices(h, kappa, 0.02)
    assert np.allclose(e["stiffness_y"], K, rtol=1e-12, atol=0)
    D = np.diag(Z_FLIP)
    assert np.allclose(e["stiffness_z"], D @ K @ D, rtol=1e-12, atol=0)


def test_shape_functions_solve_the_static_timoshenko_equations():
    """Nelson-McVaugh interpolation: the nodal values, and alpha'' + kappa'(v' - alpha) = 0, (v' - alpha)' = 0."""
    h, kappa = 0.2, 120.0
    Nv, dNv, Na, dNa = shape_functions(np.array([0.0, 1.0]), h, kappa)
    assert np.allclose(Nv, [[1, 0, 0, 0], [0, 0, 1, 0]], atol=1e-15)
    assert np.allclose(Na, [[0, 1, 0, 0], [0, 0, 0, 1]], atol=1e-15)
    xi = np.linspace(0.1, 0.9, 5)
    step = 1e-4
    up, down = shape_functions(xi + step, h, kappa), shape_functions(xi - step, h, kappa)
    _, dNv, Na, dNa = shape_functions(xi, h, kappa)
    # the functions are polynomials of degree <= 3: central differences are exact up to round-off
    assert np.allclose((up[0] - down[0]) / (2 * step * h), dNv, atol=1e-7)
    strain = dNv - Na
    assert np.allclose(strain, strain[0], atol=1e-12)
    moment_slope = (up[3] - down[3]) / (2 * step * h)
    assert np.allclose(moment_slope + kappa * strain, 0.0, atol=1e-6 * np.abs(kappa * strain).max())


# -- the assembled system ------------------------------------------------------------------
def test_fem_system_is_a_ritz_system_with_nodes_at_the_stations(lee2002):
    system = assemble_fem(lee2002, elements=8)
    assert isinstance(system, rz.RitzSystem)
    assert system.n == 4 * 9  # free-free: every node keeps v, alpha, w, beta
    assert set(lee2002.stations) <= set(system.mesh.x)
    assert np.allclose(system.M, system.M.T, atol=0) and np.allclose(system.K_shaft, system.K_shaft.T, atol=0)
    assert np.array_equal(system.G1, -system.G1.T) and np.abs(system.G1).max() > 0
    assert np.all(np.linalg.eigvalsh(system.M) > 0)
    # a bearing acts on the v and w dofs of its node only
    sl = system.slices
    for b, (py, pz) in zip(lee2002.bearings, system.bearing_values):
        node = system.mesh.node_at(b.x)
        assert py[sl["v"]][node] == 1.0 and pz[sl["w"]][node] == 1.0 and py.sum() == 1.0 and pz.sum() == 1.0
    # hats reproduce nodal values at the nodes and interpolate linearly between them
    q = np.arange(9.0) ** 2
    assert np.allclose(system.field_values(system.mesh.x, "v") @ q, q)
    mid = 0.5 * (system.mesh.x[:-1] + system.mesh.x[1:])
    assert np.allclose(system.field_values(mid, "beta") @ q, 0.5 * (q[:-1] + q[1:]))
    assert "8 elements" in system.label


def test_mesh_shares_elements_by_length_and_rejects_too_few():
    rotor = rz.Rotor(rz.Shaft(1e3, 0.02), disks=(rz.Disk(0.3, 0.1),), bearings=(rz.Bearing(0.9, "linear"),))
    mesh = build_mesh(rotor, 10)
    assert mesh.elements == 10 and {0.3, 0.9} <= set(np.round(mesh.x, 12))
    assert np.ptp(mesh.lengths) < 0.05  # segments 0.3, 0.6, 0.1 get 3, 6, 1 elements of 0.1
    with pytest.raises(rz.errors.ModelError, match="elements = 2: expected a whole number >= 3"):
        build_mesh(rotor, 2)


@pytest.mark.parametrize("supports, held", [
    ("free", 0), ("pinned", 2 * 2), ("clamped", 2 * 4), ("guided", 2 * 2),
    (rz.Supports(rz.EndSupport("clamped", "pinned"), rz.EndSupport("free", "guided")), 2 + 1 + 1),
])
def test_end_conditions_eliminate_the_held_dofs(supports, held):
    rotor = rz.Rotor(rz.Shaft(1e3, 0.02), supports=supports)
    system = assemble_fem(rotor, elements=5)
    assert system.n == 4 * 6 - held
    assert sum(system.sizes.values()) == system.n


def test_a_bearing_at_a_pinned_end_acts_on_a_held_dof_and_changes_nothing():
    shaft = rz.Shaft(1e3, 0.02)
    bare = assemble_fem(rz.Rotor(shaft, supports="pinned"), 6)
    beared = assemble_fem(rz.Rotor(shaft, bearings=(rz.Bearing(0.0, "isotropic", {"k": 50.0}),), supports="pinned"), 6)
    assert np.array_equal(bare.K(0.0), beared.K(0.0))
    assert rz.assemble_fem is assemble_fem


@pytest.mark.parametrize("supports, wavenumber", [
    ("pinned", lambda n: n * np.pi),  # v = sin(n pi x), alpha = A cos(n pi x)
    (rz.Supports("guided", "pinned"), lambda n: (n - 0.5) * np.pi),  # v = cos(kx), alpha = A sin(kx)
])
def test_thick_beam_frequencies_match_the_timoshenko_closed_form(supports, wavenumber):
    rotor = thick_shaft(supports)
    system = assemble_fem(rotor, elements=64)
    fe = _frequencies(system)[::2][:3]  # the y and z planes give equal pairs
    exact = np.array([timoshenko_frequencies(rotor.shaft.kappa_prime, 0.1, wavenumber(n))[0] for n in (1, 2, 3)])
    # Euler-Bernoulli would be k^2: shear and rotary inertia matter here
    assert np.all(np.abs(exact / [wavenumber(n) ** 2 for n in (1, 2, 3)] - 1) > 0.005)
    assert np.all(np.abs(fe / exact - 1) < [1e-5, 1e-4, 4e-4])


def test_slender_cantilever_tends_to_euler_bernoulli():
    """Clamped-free, kappa' -> infinity, r -> 0: omega_1 = 1.875104^2 (Euler-Bernoulli)."""
    rotor = rz.Rotor(rz.Shaft(1e9, 1e-4), supports=rz.Supports("clamped", "free"))
    fe = _frequencies(assemble_fem(rotor, elements=16))[0]
    assert fe == pytest.approx(1.8751040687**2, rel=1e-6)


def test_spinning_thick_shaft_splits_into_the_closed_form_forward_and_backward_whirls():
    """Checks the gyroscopic signs in both planes: the forward whirl stiffens (theory: docs/theory/energies.md)."""
    rotor = thick_shaft("pinned")
    speed = 40.0
    forward, backward = timoshenko_frequencies(rotor.shaft.kappa_prime, 0.1, np.pi, speed)
    assert forward > backward * 1.005
    result = rz.modal(assemble_fem(rotor, elements=32), speed)
    f, whirl = result.frequencies[:2], list(result.whirl[:2])
    assert whirl == ["backward", "forward"]
    assert f == pytest.approx([backward, forward], rel=5e-5)


def test_mesh_refinement_converges_at_second_order_and_fourth_in_the_slender_limit():
    """The element's shear strain is constant, so with shear the eigenvalue error is O(h^2); without
    (Euler-Bernoulli limit) the cubic displacement gives the Hermite element's O(h^4)."""
    for rotor, order in ((thick_shaft("pinned"), 2.0), (rz.Rotor(rz.Shaft(1e9, 1e-4), supports="pinned"), 4.0)):
        kappa, r = rotor.shaft.kappa_prime, rotor.shaft.radius
        exact = np.array([timoshenko_frequencies(kappa, r, n * np.pi)[0] for n in (1, 2)])
        errors = np.array([np.abs(_frequencies(assemble_fem(rotor, e))[::2][:2] / exact - 1) for e in (4, 8, 16, 32)])
        assert np.all(np.diff(errors, axis=0) < 0)
        observed = np.log2(errors[-2] / errors[-1])
        assert observed == pytest.approx([order, order], abs=0.1)


@pytest.mark.parametrize("c_e, eta", [(0.5, 0.01), (0.0, 0.01)])
def test_internal_damping_destabilises_forward_whirl_at_the_closed_form_speed(c_e, eta):
    """Slender pinned shaft, omega_1 = pi^2: lambda^2 + (c_e + eta omega^2) lambda + omega^2 (1 - i eta Omega) = 0
    has lambda = i omega_1 at Omega = omega_1 + c_e / (eta omega_1) (see tests/test_shaft_damping.py)."""
    shaft = rz.Shaft(1e6, 1e-3, external_damping=c_e, internal_damping=eta)
    system = assemble_fem(rz.Rotor(shaft, supports="pinned"), elements=16)
    np.testing.assert_allclose(system.K_circ1, -system.K_circ1.T, atol=0)
    assert np.abs(system.K_circ1).max() > 0
    np.testing.assert_allclose(system.C_shaft - eta * system.K_shaft, (system.C_shaft - eta * system.K_shaft).T, atol=0)
    omega_1 = np.pi**2
    result = rz.stability(system, max_speed=30.0, count=31)
    assert result.onset_speed == pytest.approx(omega_1 + c_e / (eta * omega_1), rel=1e-4)
    assert result.whirl == "forward"


# -- lee2002: the finite-element model against the Ritz series -------------------------------------
@pytest.fixture(scope="module")
def lee_fem(lee2002):
    return assemble_fem(lee2002, elements=32)


@pytest.fixture(scope="module")
def lee_fem_critical(lee_fem):
    return rz.campbell(lee_fem, max_speed=45.0, count=10).critical_speeds(xtol=1e-8)


def test_lee2002_fem_agrees_with_a_converged_ritz_model_to_1e4(lee_fem_critical, lee_campbell):
    cs = lee_fem_critical
    assert len(cs) == 6
    assert np.allclose(cs.speeds, LEE2002_RITZ["speeds"], rtol=1e-4, atol=0)
    assert np.allclose([c.log_decrement for c in cs], LEE2002_RITZ["log_decrements"], rtol=1e-4, atol=0)
    ritz = lee_campbell.critical_speeds()  # the paper's model, free-free-eb N = 10
    assert [c.whirl for c in cs] == [c.whirl for c in ritz]


def test_lee2002_fem_agrees_with_a_live_split_ritz_model(lee2002, lee_fem_critical):
    """Live, with the piecewise-legendre family (split at the stations): N = 16 is
    converged to about 1e-6 on lee2002, far below the FE model's own error."""
    from ritzedu.registry import bases

    if "piecewise-legendre" not in bases.names():
        pytest.skip("the piecewise-legendre basis family is not installed")
    ritz = rz.campbell(rz.assemble(lee2002, "piecewise-legendre", 16), max_speed=45.0, count=10).critical_speeds()
    assert np.allclose(lee_fem_critical.speeds, ritz.speeds, rtol=1e-4, atol=0)
    assert np.allclose([c.log_decrement for c in lee_fem_critical], [c.log_decrement for c in ritz], rtol=1e-4, atol=0)
    assert [c.whirl for c in lee_fem_critical] == [c.whirl for c in ritz]


def test_lee2002_paper_ritz_model_is_within_one_percent_of_fe_except_one(lee_fem_critical, lee_campbell):
    """The paper (Sec. 5): its N = 10 critical speeds agree with Lee's FE model within 1 %, except one at 2.5 %."""
    ritz = lee_campbell.critical_speeds().speeds
    deviation = np.sort(np.abs(ritz / lee_fem_critical.speeds - 1))
    assert np.all(deviation[:-1] < 0.01) and 0.01 < deviation[-1] < 0.03


def test_lee2002_fem_passes_the_structural_checks(lee_fem):
    result = rz.modal(lee_fem, 30.0)
    assert result.biorthogonality_residual() <= 1e-9
    assert result.stable
    speeds = np.linspace(3.0, 5.0, 5)
    direct = rz.unbalance_response(lee_fem, speeds)
    modal = rz.unbalance_response(lee_fem, speeds, method="modal")
    assert np.allclose(modal.v(1.0), direct.v(1.0), rtol=1e-8, atol=0)


def test_lee2002_mesh_refinement_study(lee2002):
    study = fem_convergence(lee2002, elements=(5, 10, 20), max_speed=45.0, count=10,
                            reference=LEE2002_RITZ["speeds"])
    err = study.errors()
    assert err.shape == (3, 6) and np.all(np.isfinite(err))
    assert np.all(np.diff(err, axis=0) < 0)
    assert study.dofs.tolist() == [24, 44, 84]
    order = study.observed_order()[0]
    # between the shear O(h^2) and the bending O(h^4): coarse meshes are not yet asymptotic
    assert np.all((order > 1.9) & (order < 4.5))
    text = str(study)
    assert "elements" in text and "max rel. error" in text
    ax = study.plot()
    assert ax.get_xscale() == "log" and len(ax.lines) == 1


def test_fem_and_ritz_errors_on_one_plot(lee2002):
    from ritzedu import convergence

    ritz = convergence.convergence_study(lee2002, ("free-free-eb",), (4, 6), max_speed=45.0, count=10,
                                         reference=LEE2002_RITZ["speeds"])
    fem = fem_convergence(lee2002, elements=(5, 10), max_speed=45.0, count=10, reference=LEE2002_RITZ["speeds"])
    comparison = convergence.compare_with_fem(ritz, fem)
    ax = comparison.plot()
    labels = [line.get_label() for line in ax.lines]
    assert labels == ["Ritz: free-free-eb", "Timoshenko FE"]
    assert list(ax.lines[0].get_xdata()) == [16, 24] and list(ax.lines[1].get_xdata()) == [24, 44]


def test_refinement_study_reference_from_a_ritz_model_and_errors_named(lee2002):
    study = fem_convergence(lee2002, elements=(5, 10), max_speed=45.0, count=10, reference="free-free-eb:6")
    assert study.reference_label == "free-free-eb N=6" and study.reference.size == study.n_critical
    assert np.all(np.isfinite(study.errors(LEE2002_RITZ["speeds"])))
    with pytest.raises(rz.errors.AnalysisError, match="expected FAMILY:N"):
        fem_convergence(lee2002, elements=(5,), reference="free-free-eb")
    with pytest.raises(rz.errors.AnalysisError, match="increasing sequence"):
        fem_convergence(lee2002, elements=(10, 5))
