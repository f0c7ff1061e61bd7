"""Shaft dissipation (theory: docs/theory/energies.md): viscous external damping and internal (rotating) damping.

Closed form for the check of record: a uniform, slender (r -> 0), shear-stiff
(kappa' -> infinity) shaft, pinned at both ends (here by very stiff bearings),
has undamped whirl frequencies omega_j = (j pi)^2. With external damping c_e per
unit length and Kelvin-Voigt internal damping eta, each mode in r = v + i w obeys

    lam^2 + (c_e + eta omega_j^2) lam + omega_j^2 (1 - i eta Omega) = 0,

so lam = i omega is a root when omega = omega_j and Omega = omega_j + c_e / (eta omega_j):
forward whirl of mode 1 loses stability at that speed (just above the first critical
speed when c_e = 0), and backward whirl never does.
"""

import math

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.assembly import dissipation
from ritzedu.errors import ModelError
from ritzedu.model import Bearing, Rotor, Shaft

PINNED = (Bearing(0.0, "isotropic", {"k": 1e6}), Bearing(1.0, "isotropic", {"k": 1e6}))


def pinned_shaft(c_e, eta):
    return Rotor(Shaft(1e6, 1e-3, external_damping=c_e, internal_damping=eta), bearings=PINNED, name="pp")


@pytest.mark.parametrize("field", ["external_damping", "internal_damping"])
@pytest.mark.parametrize("value", [-0.1, float("nan"), "0.1"])
def test_shaft_damping_is_validated(field, value):
    with pytest.raises(ModelError, match=f"shaft.{field}"):
        Shaft(100.0, 0.02, **{field: value})


def test_toml_round_trip_and_defaults():
    rotor = rz.load("lee2002")
    assert rotor.shaft.external_damping == 0.0 and rotor.shaft.internal_damping == 0.0
    assert "damping" not in rz.dumps(rotor)  # nothing written when absent
    damped = rotor.replace(shaft=Shaft(rotor.shaft.kappa_prime, rotor.shaft.radius, 0.25, 1e-3))
    text = rz.dumps(damped)
    assert "external_damping = 0.25" in text and "internal_damping = 0.001" in text
    assert rz.loads(text) == damped


def test_toml_rejects_bad_damping():
    text = rz.dumps(rz.load("lee2002")).replace("radius = 0.02499", "radius = 0.02499\ninternal_damping = -1.0")
    with pytest.raises(ModelError, match="shaft.internal_damping"):
        rz.loads(text)


def test_si_conversion():
    L, d, E, rho = 0.8, 0.04, 2.0e11, 7800.0
    rotor = Rotor.from_si(length=L, diameter=d, youngs_modulus=E, density=rho, poisson_ratio=0.3,
                          external_damping=3.0, internal_damping=2e-4)
    A, I = math.pi * d**2 / 4, math.pi * d**4 / 64
    tau = math.sqrt(rho * A * L**4 / (E * I))
    assert rotor.shaft.external_damping == pytest.approx(3.0 * tau / (rho * A), rel=1e-12)
    assert rotor.shaft.internal_damping == pytest.approx(2e-4 / tau, rel=1e-12)


def test_external_damping_matrix_is_c_e_times_shaft_translational_mass():
    rotor = Rotor(Shaft(500.0, 0.05, external_damping=0.3), bearings=PINNED)
    s = rz.assemble(rotor, "legendre", 6)
    sl = s.slices
    for f in ("v", "w"):  # no disks: M_v = Int psi psi^T exactly
        np.testing.assert_allclose(s.C_shaft[sl[f], sl[f]], 0.3 * s.M[sl[f], sl[f]], atol=1e-13)
    for f in ("alpha", "beta"):
        assert not s.C_shaft[sl[f]].any()
    assert not s.K_circ1.any()


def test_internal_damping_matrices():
    rotor = rz.load("lee2002")
    rotor = rotor.replace(shaft=Shaft(rotor.shaft.kappa_prime, rotor.shaft.radius, internal_damping=0.02))
    s = rz.assemble(rotor, "free-free-eb", 8)
    # the strain operators reproduce the shaft strain energy (Eq. 4): their signs are the core's
    nodes_vals = {f: s.bases[f](s.nodes) for f in ("v", "alpha", "w", "beta")}
    ops = dissipation.strain_operators(nodes_vals, s.slices, s.n)
    np.testing.assert_allclose(dissipation.strain_energy_matrix(ops, s.weights, rotor.shaft.kappa_prime),
                               s.K_shaft, atol=1e-9 * np.abs(s.K_shaft).max())
    np.testing.assert_allclose(s.C_shaft, 0.02 * s.K_shaft, atol=1e-12)
    assert np.abs(s.K_circ1).max() > 0
    np.testing.assert_allclose(s.K_circ1, -s.K_circ1.T, atol=0)  # circulatory: skew-symmetric
    # K(speed) and the state matrix carry Omega K_circ1
    speed = 3.0
    np.testing.assert_allclose(s.K(speed) - s.K(0.0), speed * s.K_circ1, atol=1e-9)
    A = s.state_matrix(speed)
    n = s.n
    np.testing.assert_allclose(A[n:, :n], -np.linalg.solve(s.M, s.K(speed)), rtol=1e-9,
                               atol=1e-9 * np.abs(A[n:, :n]).max())


@pytest.mark.parametrize("c_e, eta", [(0.5, 0.01), (0.0, 0.01)])
def test_internal_damping_destabilises_forward_whirl_at_closed_form_speed(c_e, eta):
    omega_1 = math.pi**2
    expected = omega_1 + c_e / (eta * omega_1)
    result = rz.stability(rz.assemble(pinned_shaft(c_e, eta), "legendre", 12), max_speed=30.0, count=31)
    assert result.onset_speed == pytest.approx(expected, rel=1e-4)
    assert result.whirl == "forward"
    assert result.frequency == pytest.approx(omega_1, rel=1e-4)


def test_without_internal_damping_the_shaft_stays_stable():
    result = rz.stability(rz.assemble(pinned_shaft(0.5, 0.0), "legendre", 8), max_speed=30.0, count=16)
    assert result.stable


def test_below_onset_all_modes_decay():
    s = rz.assemble(pinned_shaft(0.5, 0.01), "legendre", 10)
    assert rz.modal(s, 14.0).stable and not rz.modal(s, 16.0).stable


def test_speed_dependence_reaches_the_response_code():
    # internal damping makes K depend on speed: the direct route (Eq. 37) must use K(Omega)
    from ritzedu.response.unbalance import direct_response

    s = rz.assemble(pinned_shaft(0.5, 0.01), "legendre", 8)
    assert s.speed_dependent
    Q0 = np.zeros(s.n, dtype=complex)
    Q0[s.slices["v"]] = s.field_values(np.array([0.5]), "v")[0]
    Q0[s.slices["w"]] = -1j * Q0[s.slices["v"]]
    speed = 12.0
    D = (s.K_shaft + s.bearing_matrices(speed)[0] + speed * s.K_circ1
         + 1j * speed * (s.C(speed) + speed * s.G1) - speed**2 * s.M)
    expected = np.linalg.solve(D, speed**2 * Q0)
    np.testing.assert_allclose(direct_response(s, [speed], Q0)[0], expected, rtol=1e-10)
