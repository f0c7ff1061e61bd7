"""Adaptive unbalance sweeps resolve every resonance (issue 10, item 3).

References are independent of the sweep: a closed-form single-degree-of-freedom rotor, the
damped critical speeds of the analysis core, and the Eq. 37 solve written out here with numpy
on dense local grids and by bounded scalar maximisation.
"""

import json

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.errors import AnalysisError
from ritzedu.model import Bearing, Rotor, Shaft
from ritzedu.response import Unbalance, disk_unbalances, scale_damping, unbalance_response, unbalance_vector
from ritzedu.response.poles import synchronous_poles


def eq37(system, speeds, Q0):
    """qhat = [K + i Omega (C + Omega G1) - Omega^2 M]^-1 Omega^2 Q0, written out (speed-independent K, C)."""
    K, C, M, G1 = system.K(0.0), system.C(0.0), system.M, system.G1
    return np.array([np.linalg.solve(K + 1j * s * (C + s * G1) - s ** 2 * M, s ** 2 * Q0) for s in speeds])


def station_magnitude(system, Q0, name, x=1.0):
    row = system.field_values(np.array([x]), name)[0]
    sl = system.slices[name]
    return lambda speeds: np.abs(eq37(system, np.atleast_1d(speeds), Q0)[:, sl] @ row)


def true_maximum(f, guess, half_width, points=2001):
    """The maximum of f near ``guess``: the best of a dense grid, zoomed in three times (bounded Brent
    stops at about sqrt(eps) |x|, too coarse for a peak 1.5e-4 wide)."""
    lo, hi = guess - half_width, guess + half_width
    for _ in range(4):
        grid = np.linspace(lo, hi, points)
        m = f(grid)
        i = int(np.argmax(m))
        assert 0 < i < points - 1, "the maximum must lie inside the local grid"
        lo, hi = grid[i - 1], grid[i + 1]
    return grid[i], m[i]


@pytest.fixture(scope="module")
def lee():
    return rz.assemble(rz.load("lee2002"), "free-free-eb", 10)


@pytest.fixture(scope="module")
def light(lee):
    """lee2002 at the paper's 1 % damping, the adaptive sweep over 0..50."""
    return unbalance_response(lee, (0.0, 50.0), damping_scale=0.01)


@pytest.fixture(scope="module")
def nominal(lee):
    return unbalance_response(lee, (0.0, 50.0))


# -- item 3: the sharp 1 % peak of |w(1)| ----------------------------------------------------------
def test_the_sharp_one_percent_peak_near_4_175_is_resolved(lee, light):
    """Issue 10 item 3: the true maximum of |w(1)| near 4.175 is 25.47; 201 uniform speeds show 0.031."""
    system = scale_damping(lee, 0.01)
    f = station_magnitude(system, unbalance_vector(system, disk_unbalances(system.rotor)), "w")
    speed, top = true_maximum(f, 4.17468, 4e-4)
    assert top == pytest.approx(25.47, abs=0.005)
    assert f(np.linspace(0.0, 50.0, 201)).max() < 0.05  # why a uniform sweep is not enough
    peak = min(light.peaks["w"], key=lambda p: abs(p.speed - 4.175))
    assert peak.refined
    assert abs(peak.magnitude - top) <= 1e-4 * top  # converged to 1e-4 relative
    assert peak.magnitude <= top * (1 + 1e-12)  # a sample of the true curve cannot exceed its maximum
    assert abs(peak.speed - speed) < 0.02 * peak.bandwidth
    assert light.magnitude(1.0, "w").max() == pytest.approx(peak.magnitude, rel=1e-12)  # the curve reaches it
    assert light.speeds.size <= 3000  # the budget of the issue


def test_the_half_power_bandwidth_and_af_of_the_sharp_peak_match_a_dense_grid(lee, light):
    """Half-power points of the 1 % w peak near 4.175 (bandwidth about 1.5e-4) against a dense grid."""
    system = scale_damping(lee, 0.01)
    f = station_magnitude(system, unbalance_vector(system, disk_unbalances(system.rotor)), "w")
    peak = min(light.peaks["w"], key=lambda p: abs(p.speed - 4.175))
    grid = np.linspace(peak.speed - 6e-4, peak.speed + 6e-4, 24001)
    m = f(grid)
    level = m.max() / np.sqrt(2)
    above = np.nonzero(m >= level)[0]
    lo, hi = above[0], above[-1]  # linear interpolation of the two crossings
    n1 = np.interp(level, [m[lo - 1], m[lo]], grid[lo - 1:lo + 1])
    n2 = np.interp(-level, [-m[hi], -m[hi + 1]], grid[hi:hi + 2])
    assert peak.bandwidth == pytest.approx(1.5e-4, rel=0.01)
    assert peak.lower == pytest.approx(n1, abs=1e-3 * (n2 - n1))
    assert peak.upper == pytest.approx(n2, abs=1e-3 * (n2 - n1))
    assert peak.amplification_factor == pytest.approx(grid[np.argmax(m)] / (n2 - n1), rel=2e-3)


def test_every_local_maximum_of_the_curve_is_a_refined_peak_and_a_sample(nominal, light):
    for r in (nominal, light):
        for name in ("v", "w"):
            m = r.magnitude(1.0, name)
            i = np.nonzero((m[1:-1] > m[:-2]) & (m[1:-1] >= m[2:]))[0] + 1
            speeds = [p.speed for p in r.peaks[name]]
            assert np.array_equal(r.speeds[i], speeds)
            assert np.allclose(m[i], [p.magnitude for p in r.peaks[name]], rtol=1e-14)


def test_peaks_are_converged_against_bounded_maximisation(lee, light):
    """Each refined peak with a bandwidth is within 1e-4 of the maximum found independently."""
    system = scale_damping(lee, 0.01)
    Q0 = unbalance_vector(system, disk_unbalances(system.rotor))
    for name in ("v", "w"):
        f = station_magnitude(system, Q0, name)
        for p in light.peaks[name]:
            if p.bandwidth is None:
                continue
            _, top = true_maximum(f, p.speed, min(p.bandwidth, p.speed - p.lower, p.upper - p.speed), 201)
            assert top * (1 - 1e-4) <= p.magnitude <= top * (1 + 1e-12), (name, p)


def test_curves_are_sampled_finely_across_each_peak(nominal, light):
    """Speeds at most a quarter of the half-power bandwidth apart across +-3 bandwidths of each peak."""
    for r in (nominal, light):
        for p in r.peaks.all():
            if p.bandwidth is None:
                continue
            near = r.speeds[np.abs(r.speeds - p.speed) <= 3 * p.bandwidth]
            span = near[-1] - near[0]
            assert span >= min(6 * p.bandwidth, 2 * min(p.speed, 50 - p.speed)) * 0.9
            assert np.diff(near).max() <= p.bandwidth / 4 * (1 + 1e-9)


def test_one_percent_peaks_are_a_hundred_times_the_nominal_ones_near_the_first_two_critical_speeds(
        nominal, light):
    """An isolated, lightly damped resonance peaks at ~ 1/(2 zeta), and zeta scales with the damping
    (Fig. 9). Isolated: both half-power points are reached at nominal damping."""
    compared = 0
    for name in ("v", "w"):
        for critical in (4.0307, 4.1749):
            a = max((p for p in nominal.peaks[name] if abs(p.speed - critical) < 0.01), key=lambda p: p.magnitude,
                    default=None)
            if a is None or a.bandwidth is None:
                continue
            compared += 1
            b = max((p for p in light.peaks[name] if abs(p.speed - critical) < 0.01), key=lambda p: p.magnitude)
            assert b.magnitude / a.magnitude == pytest.approx(100.0, rel=0.02)
    assert compared == 3  # v at both, w at the second (w's first is a shoulder of the second)


def test_the_poles_are_the_damped_critical_speeds_of_the_core(lee):
    """Re Omega* is each damped critical speed (Im lambda = Omega) to within the half-bandwidth Im Omega*."""
    for scale in (1.0, 0.01):
        system = scale_damping(lee, scale)
        poles = synchronous_poles(system, 0.0, 50.0)
        critical = rz.find_critical_speeds(system, max_speed=50.0).speeds
        assert poles.size == critical.size
        assert np.all(np.abs(poles.real - critical) <= np.abs(poles.imag))
        assert np.all(poles.imag > 0)  # stable modes


# -- closed forms: a rigid rotor on isotropic bearings -------------------------------------------
ZETA, K_EACH, M_U, ECC = 0.01, 1e-4, 0.1, 1e-3


@pytest.fixture(scope="module")
def rigid():
    """A uniform shaft on two isotropic bearings at its ends, unbalanced at its middle: the bearings are
    so soft (2k = 2e-4 against the first bending stiffness of about 500) that the cylindrical mode is a
    rigid translation of the whole mass 1, omega_n^2 = 2k, damping ratio zeta = 2c / (2 omega_n)."""
    wn = np.sqrt(2 * K_EACH)
    c = ZETA * wn
    bearings = tuple(Bearing(x, "isotropic", {"k": K_EACH, "c": c}) for x in (0.0, 1.0))
    system = rz.assemble(Rotor(Shaft(1000.0, 0.01), bearings=bearings, name="rigid"), "free-free-eb", 6)
    return system, wn


def sdof(wn, zeta):
    """Peak (speed, amplitude) and half-power speeds of X = (m_u e / m) r^2 / |1 - r^2 + 2 i zeta r|, m = 1."""
    scale = M_U * ECC
    r_peak = 1 / np.sqrt(1 - 2 * zeta ** 2)
    amp = 1 / (2 * zeta * np.sqrt(1 - zeta ** 2))
    # X^2 = amp^2 / 2 with u = r^2: (amp^2 - 2) u^2 + amp^2 (4 zeta^2 - 2) u + amp^2 = 0
    u = np.roots([amp ** 2 - 2, amp ** 2 * (4 * zeta ** 2 - 2), amp ** 2])
    r1, r2 = np.sqrt(np.sort(u.real))
    return wn * r_peak, scale * amp, wn * r1, wn * r2


@pytest.mark.parametrize("span", [(0.5, 1.5), (0.0, 3.0)])  # x omega_n; from 0 the conical poles come in
def test_rigid_rotor_peak_half_power_points_and_af_match_the_closed_form(rigid, span):
    """The forward and backward cylindrical poles coincide (isotropic, no gyroscopic coupling): the
    refinement must not be fooled by two seeds a few ulps apart."""
    system, wn = rigid
    speed, amp, n1, n2 = sdof(wn, ZETA)
    r = unbalance_response(system, (span[0] * wn, span[1] * wn), unbalances=Unbalance(0.5, M_U, ECC), at=0.5)
    for name in ("v", "w"):  # isotropic: a circular forward orbit, |v| = |w|
        (p,) = r.peaks[name]
        assert p.magnitude == pytest.approx(amp, rel=1e-4)
        assert abs(p.speed - speed) < 0.02 * (n2 - n1)
        assert p.lower == pytest.approx(n1, abs=1e-4 * (n2 - n1))
        assert p.upper == pytest.approx(n2, abs=1e-4 * (n2 - n1))
        assert p.amplification_factor == pytest.approx(speed / (n2 - n1), rel=1e-4)
        assert p.amplification_factor == pytest.approx(1 / (2 * ZETA), rel=1e-3)  # the API 684 reading


def test_rigid_rotor_pole_is_the_sdof_root(rigid):
    """k - m Omega^2 + i c Omega = 0: Omega* = omega_n (sqrt(1 - zeta^2) + i zeta)."""
    system, wn = rigid
    poles = synchronous_poles(system, 0.0, 2 * wn)
    expected = wn * (np.sqrt(1 - ZETA ** 2) + 1j * ZETA)
    assert np.min(np.abs(poles - expected)) < 1e-5 * wn


# -- API, JSON and the given-speeds mode ----------------------------------------------------------
def test_given_speeds_stay_uniform_and_report_unrefined_peaks(lee):
    r = unbalance_response(lee, "0:50:201", damping_scale=0.01)
    assert r.sweep == "given" and r.speeds.size == 201
    assert not r.peaks.refined
    assert all(not p.refined and p.amplification_factor is None for p in r.peaks.all())
    assert max(p.magnitude for p in r.peaks["w"]) < 0.05


def test_adaptive_sweep_from_a_string_and_a_tuple_agree(lee):
    a = unbalance_response(lee, "1:45")
    b = unbalance_response(lee, (1, 45))
    assert a.sweep == b.sweep == "adaptive"
    np.testing.assert_array_equal(a.speeds, b.speeds)
    assert a.speeds[0] == 1.0 and a.speeds[-1] == 45.0


def test_json_lists_the_refined_peaks(nominal):
    data = json.loads(json.dumps(nominal.to_dict(), allow_nan=False))
    assert set(data["peaks"]) == {"v", "w"}
    p = max(data["peaks"]["w"], key=lambda p: p["magnitude"])
    assert set(p) == {"speed", "magnitude", "half_power", "bandwidth", "amplification_factor", "refined", "speed_error",
                      "speed_rad_s", "speed_rpm"}  # lee2002 has [scales]
    assert p["speed"] == pytest.approx(4.1748, abs=1e-3) and p["refined"] is True
    assert p["amplification_factor"] == pytest.approx(p["speed"] / p["bandwidth"])


def test_modal_route_on_adaptive_speeds_matches_the_direct_one():
    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 4)
    direct = unbalance_response(system, (1, 10), damping_scale=0.01)
    modal = unbalance_response(system, (1, 10), damping_scale=0.01, method="modal")
    np.testing.assert_array_equal(direct.speeds, modal.speeds)
    np.testing.assert_allclose(modal.magnitude(1.0, "w"), direct.magnitude(1.0, "w"), rtol=1e-7)


@pytest.mark.parametrize("speeds, match", [((5, 1), "start < stop"), ((-1, 2), "start < stop"),
                                           ("a:b", "START:STOP"), ((0, np.inf), "speeds")])
def test_bad_adaptive_ranges_say_what_is_expected(lee, speeds, match):
    with pytest.raises(AnalysisError, match=match):
        unbalance_response(lee, speeds)


def test_bad_station_and_tolerance_are_named(lee):
    with pytest.raises(AnalysisError, match="at = 1.5"):
        unbalance_response(lee, (1, 5), at=1.5)
    with pytest.raises(AnalysisError, match="rtol"):
        unbalance_response(lee, (1, 5), rtol=0)


# -- speed-dependent bearings ------------------------------------------------------------------
@pytest.fixture(scope="module")
def crosscoupled():
    return rz.assemble(rz.load("crosscoupled"), "free-free-eb", 6)


def test_poles_with_speed_dependent_bearings_make_the_frozen_dynamic_stiffness_singular(crosscoupled):
    system = crosscoupled
    assert system.speed_dependent
    poles = synchronous_poles(system, 0.0, 30.0)
    assert poles.size >= 1
    for p in poles:
        s = p.real  # bearing coefficients at the pole's speed
        D = system.K(s) + 1j * p * system.C(s) + p ** 2 * (1j * system.G1 - system.M)
        sv = np.linalg.svd(D, compute_uv=False)
        assert sv[-1] < 1e-9 * sv[0]


def test_adaptive_sweep_with_speed_dependent_bearings_finds_the_true_maxima(crosscoupled):
    system = crosscoupled
    r = unbalance_response(system, (1.0, 30.0))
    Q0 = unbalance_vector(system, disk_unbalances(system.rotor))
    row, sl = system.field_values(np.array([1.0]), "v")[0], system.slices["v"]

    def f(speeds):  # Eq. 37 with K(Omega), C(Omega) rebuilt at each speed
        return np.abs([np.linalg.solve(system.K(s) + 1j * s * (system.C(s) + s * system.G1) - s ** 2 * system.M,
                                       s ** 2 * Q0)[sl] @ row for s in np.atleast_1d(speeds)])

    sharp = [p for p in r.peaks["v"] if p.bandwidth is not None]
    assert sharp
    for p in sharp:
        _, top = true_maximum(f, p.speed, min(p.bandwidth, p.speed - p.lower, p.upper - p.speed), 201)
        assert top * (1 - 1e-4) <= p.magnitude <= top * (1 + 1e-12)


# -- lesson 09's Fig. 9 in one line -------------------------------------------------------------
def test_fig9_in_one_line_draws_the_resolved_curves(lee):
    import matplotlib

    matplotlib.use("Agg")
    axes = rz.unbalance_response(lee, speeds=(1, 45)).plot(x=1.0)
    line = axes[0, 1].lines[0]
    f = station_magnitude(lee, unbalance_vector(lee, disk_unbalances(lee.rotor)), "w")
    _, top = true_maximum(f, 4.1748, 0.005)  # |w(1)| near 4.1748 at nominal damping
    assert np.max(line.get_ydata()) == pytest.approx(top, rel=1e-4)
    assert axes.shape == (2, 2)


def test_cli_adaptive_sweep_reports_refined_peaks(capsys):
    from ritzedu.cli import main

    assert main(["unbalance", "lee2002", "--speeds", "0:50", "--at", "1", "--scale-damping", "0.01", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["sweep"] == "adaptive" and len(data["speeds"]) <= 3000
    top = max(data["peaks"]["w"], key=lambda p: p["magnitude"])
    assert top["magnitude"] == pytest.approx(25.47, abs=0.005) and top["speed"] == pytest.approx(4.17468, abs=1e-5)
    assert max(data["w"]["magnitude"]) == top["magnitude"]
    assert main(["unbalance", "lee2002", "--speeds", "0:50", "--at", "1"]) == 0
    out = capsys.readouterr().out
    assert "Peaks of |v| and |w| at x = 1 (refined)" in out and "adaptive" in out


def test_cli_rejects_a_reversed_adaptive_range(capsys):
    from ritzedu.cli import main

    assert main(["unbalance", "lee2002", "--speeds", "5:1", "--at", "1"]) == 2
    assert "start < stop" in capsys.readouterr().err


# -- no damping, and nearly none -----------------------------------------------------------------
def test_undamped_peaks_are_infinite_at_the_critical_speeds(lee):
    undamped = scale_damping(lee, 0.0)
    r = unbalance_response(undamped, (0.0, 50.0))
    critical = rz.find_critical_speeds(undamped, max_speed=50.0).speeds
    for name in ("v", "w"):
        infinite = [p for p in r.peaks[name] if p.magnitude == np.inf]
        assert np.allclose([p.speed for p in infinite], critical, rtol=1e-9, atol=0)
        assert all(p.amplification_factor is None for p in infinite)
    data = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    assert any(p["magnitude"] is None for p in data["peaks"]["w"])  # strict JSON: inf -> null
    assert np.all(np.isfinite(r.magnitude(1.0, "w")))  # never solved at a pole


def test_very_light_damping_gives_one_clean_peak_per_resonance(lee):
    """Damping x 1e-6 (bandwidths ~ 1e-8): round-off of the solve must not pass for peaks."""
    r = unbalance_response(lee, (0.0, 50.0), damping_scale=1e-6)
    poles = synchronous_poles(scale_damping(lee, 1e-6), 0.0, 50.0)
    for name in ("v", "w"):
        sharp = [p for p in r.peaks[name] if p.bandwidth is not None and p.bandwidth < 1e-4]
        assert len(sharp) == poles.size
        # lightly damped, isolated: bandwidth = 2 Im Omega* (theory: docs/theory/unbalance.md)
        assert np.allclose([p.bandwidth for p in sharp], 2 * poles.imag, rtol=1e-3)


def test_speed_dependent_poles_follow_only_those_within_reach_and_lose_none():
    """With speed-dependent bearings each pole is iterated to its fixed point; starting only from the
    poles within a factor ``reach`` of the range finds the same poles in the range as starting from all."""
    for name, basis, n, (low, high) in (("stepped_rig", "legendre", 12, (4.0, 24.0)),
                                        ("crosscoupled", "free-free-eb", 10, (0.0, 30.0))):
        system = rz.assemble(rz.load(name), basis, n)
        assert system.speed_dependent
        near = synchronous_poles(system, low, high)
        every = synchronous_poles(system, low, high, reach=np.inf)
        assert near.size > 0 and near.size == every.size
        assert np.allclose(near, every, rtol=1e-8)
