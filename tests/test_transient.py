"""Time integration of M q'' + (C + G(Omega(t))) q' + K q = Q(t) (theory: docs/theory/unbalance.md)."""

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.response import scale_damping, unbalance_response
from ritzedu.response.transient import (constant_speed, integrate, run_up, run_up_response,
                                        unbalance_transient)


@pytest.fixture(scope="module")
def lee():
    return rz.assemble(rz.load("lee2002"), "free-free-eb", 10)


def test_from_rest_at_constant_speed_settles_to_the_harmonic_solution(lee):
    """The steady part of the time history is the direct frequency response (Eq. 37).

    Damping x20 so the start transient dies within the run: at nominal damping the first two
    modes decay at a rate of about 0.01 and would need t ~ 1000.
    """
    system = scale_damping(lee, 20.0)
    speed = 10.0
    history = unbalance_transient(system, speed, duration=60.0, points_per_revolution=400)
    steady = unbalance_response(system, [speed])
    for name in ("v", "w"):
        got = history.harmonic_amplitude(1.0, name)
        want = steady.field(1.0, name)[0]
        assert abs(got - want) <= 1e-3 * abs(want)


def test_undamped_free_whirl_conserves_energy(lee):
    """Gyroscopic forces do no work; the trapezoidal rule keeps the quadratic energy of a
    linear conservative system, so E = (q'^T M q' + q^T K q)/2 stays constant."""
    system = scale_damping(lee, 0.0)
    rng = np.random.default_rng(1)
    q0 = 1e-3 * rng.standard_normal(system.n)
    result = integrate(system, duration=5.0, dt=0.01, speed=30.0, q0=q0)
    K = system.K(30.0)
    energy = 0.5 * (np.einsum("ti,ij,tj->t", result.qdot, system.M, result.qdot)
                    + np.einsum("ti,ij,tj->t", result.q, K, result.q))
    assert np.ptp(energy) <= 1e-10 * energy[0]


def test_given_force_history_settles_to_the_static_deflection(lee):
    """A constant load applied from rest ends, after damping, at q = K^{-1} Q (speed 0)."""
    system = scale_damping(lee, 20.0)
    load = np.zeros(system.n)
    load[system.slices["v"]] = system.field_values(np.array([1.0]), "v")[0] * 0.5
    steps = 4000
    result = integrate(system, duration=steps * 0.02, dt=0.02, force=np.tile(load, (steps + 1, 1)))
    static = np.linalg.solve(system.K(0.0), load)
    assert np.allclose(result.q[-1], static, rtol=0, atol=1e-4 * np.abs(static).max())
    callable_result = integrate(system, duration=1.0, dt=0.02, force=lambda t: load)
    assert np.allclose(callable_result.q, result.q[:callable_result.q.shape[0]], rtol=1e-13, atol=1e-18)


def test_run_up_profile():
    p = run_up(1.0, 5.0, 2.0)
    assert p.duration == pytest.approx(2.0)
    t = np.array([0.0, 1.0, 2.0, 3.0])
    assert np.allclose(p.speed(t), [1, 3, 5, 5])
    assert np.allclose(p.rate(t), [2, 2, 2, 0])
    assert np.allclose(p.angle(t), [0, 2, 6, 11])  # Int_0^t Omega
    c = constant_speed(3.0)
    assert np.allclose(c.angle(t), 3 * t)
    with pytest.raises(ValueError, match="acceleration"):
        run_up(5.0, 1.0, 1.0)


def test_slow_run_up_through_the_first_critical_speeds(lee):
    """A run-up follows the steady response below resonance, and passes the lightly damped
    critical speeds (4.03, 4.17) before the resonance has built up: its peak is lower than the
    steady one and comes later (at a higher speed)."""
    result = run_up_response(lee, 0.0, 6.0, 0.1, points_per_revolution=60)
    speeds, envelope = result.envelope(1.0)
    steady = unbalance_response(lee, np.linspace(0.0, 6.0, 1201))
    a = steady.ellipse(1.0)[0]
    assert speeds[0] >= 0.0 and speeds[-1] <= 6.0
    below = (speeds > 1.5) & (speeds < 3.2)
    assert np.allclose(envelope[below], np.interp(speeds[below], steady.speeds, a), rtol=0.05)
    peak = speeds[np.argmax(envelope)]
    assert 4.17 < peak < 5.0
    assert envelope.max() < a.max()
    assert np.ptp(result.speeds) == pytest.approx(6.0, abs=1e-2)


def test_run_up_can_start_from_the_steady_orbit(lee):
    """Started on the steady orbit, a very slow run-up stays on the steady response."""
    result = run_up_response(lee, 2.0, 2.5, 0.01, initial="steady", points_per_revolution=60)
    speeds, envelope = result.envelope(1.0)
    a = unbalance_response(lee, speeds).ellipse(1.0)[0]
    assert np.allclose(envelope, a, rtol=0.03)


def test_plot_draws(lee):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    result = run_up_response(lee, 3.0, 5.0, 0.5, points_per_revolution=40)
    axes = result.plot(steady=unbalance_response(lee, np.linspace(3, 5, 41)))
    assert len(axes[0].lines) == 2
    plt.close("all")


def test_spin_acceleration_term_is_consistent_with_g1():
    """T_g = -Omega q_t^T A q gives G1 = A^T - A and the Omega' term -A q: so G1 = K_acc - K_acc^T,
    for the Ritz model and for the finite-element model (where A also couples displacements)."""
    from ritzedu.fem import assemble_fem

    rotor = rz.load("lee2002")
    for system in (rz.assemble(rotor, "free-free-eb", 8), assemble_fem(rotor, elements=8)):
        k_acc = system.spin_acceleration_stiffness()
        assert np.abs(k_acc).max() > 0
        assert np.allclose(system.G1, k_acc - k_acc.T, atol=1e-14)
