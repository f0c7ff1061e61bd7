"""Every resonance peak an adaptive sweep calls refined is refined in speed, not only in magnitude
(issue 20, item 4).

The references are independent of the sweep: the Eq. 37 solve written out with numpy, maximised by
a dense local grid and golden-section search, and the half-power points found by Brent's method on
the same curve. The old refinement stopped when the best sample's neighbours were within rtol in
magnitude: over one grid step the top of a broad peak falls by far less than that, so broad peaks
were reported at grid values (lee2002, free-free-eb N = 10: 27.5 for 27.5376, 43.4375 for 43.4249).
"""

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

import ritzedu as rz
from ritzedu.response import disk_unbalances, unbalance_response, unbalance_vector

RTOL = 1e-4  # the sweep's default


def station_magnitude(system, name, x=1.0):
    """|name(x)| of qhat = [K + i Omega (C + Omega G1) - Omega^2 M]^-1 Omega^2 Q0, written out here."""
    Q0 = unbalance_vector(system, disk_unbalances(system.rotor))
    row = system.field_values(np.array([x]), name)[0]
    sl = system.slices[name]

    def f(speeds):
        out = []
        for s in np.atleast_1d(speeds):
            K, C = system.K(s), system.C(s)
            q = np.linalg.solve(K + 1j * s * (C + s * system.G1) - s ** 2 * system.M, s ** 2 * Q0)
            out.append(abs(q[sl] @ row))
        return np.array(out)
    return f


def golden_maximum(f, lo, hi, points=201):
    """The maximum of f on [lo, hi]: the best of a dense grid (which must be interior), then
    golden-section search on its two neighbours down to 1e-11 relative: (speed, value)."""
    grid = np.linspace(lo, hi, points)
    m = f(grid)
    i = int(np.argmax(m))
    assert 0 < i < points - 1, f"the maximum near {grid[i]} is not inside [{lo}, {hi}]"
    a, b = grid[i - 1], grid[i + 1]
    g = (np.sqrt(5.0) - 1) / 2
    x1, x2 = b - g * (b - a), a + g * (b - a)
    f1, f2 = f(x1)[0], f(x2)[0]
    while b - a > 1e-11 * abs(b):
        if f1 >= f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - g * (b - a)
            f1 = f(x1)[0]
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + g * (b - a)
            f2 = f(x2)[0]
    return (x1, f1) if f1 >= f2 else (x2, f2)


def check_peak(f, p, rtol=RTOL):
    """A peak the sweep calls refined is within its speed_error <= rtol Nc of the independent
    maximum, and its magnitude within rtol (never above it: a sample cannot exceed the maximum)."""
    half = 3 * max(p.speed_error, rtol * p.speed)
    speed, top = golden_maximum(f, p.speed - half, p.speed + half)
    assert abs(p.speed - speed) <= p.speed_error * (1 + 1e-9) + 1e-9 * speed, (p, speed)
    if p.refined:
        assert p.speed_error <= rtol * p.speed * (1 + 1e-9)
        assert top * (1 - rtol) <= p.magnitude <= top * (1 + 1e-9), (p, top)
    return speed, top


def half_power_point(f, speed, level, step, reach):
    """The nearest speed from ``speed`` in the direction of ``step`` where f falls to ``level``: f
    sampled every |step| up to ``reach`` away, the first sample below the level bracketing the
    crossing for Brent's method (None when it does not fall that far)."""
    xs = speed + step * np.arange(1, int(reach / abs(step)) + 2)
    m = f(xs)
    below = np.flatnonzero(m < level)
    if not below.size:
        return None
    j = below[0]
    a, b = sorted((xs[j - 1] if j else speed, xs[j]))
    return brentq(lambda x: f(x)[0] - level, a, b, xtol=1e-13)


def independent_af(f, p, speed, top):
    """AF = Nc / (N2 - N1) from the independent maximum and the nearest crossings of top / sqrt(2) on
    either side (found by a walk of bandwidth / 100 steps and Brent's method)."""
    level, step = top / np.sqrt(2), p.bandwidth / 100
    n1 = half_power_point(f, speed, level, -step, 2 * p.bandwidth)
    n2 = half_power_point(f, speed, level, step, 2 * p.bandwidth)
    assert n1 is not None and n2 is not None, (p, n1, n2)
    return n1, n2, speed / (n2 - n1)


@pytest.fixture(scope="module", params=[("free-free-eb", 10), ("piecewise-legendre", 16)], ids=str)
def lee(request):
    system = rz.assemble(rz.load("lee2002"), *request.param)
    return request.param, system, unbalance_response(system, (0.0, 50.0))


# -- the examples of the issue ----------------------------------------------------------------------
def test_broad_peaks_of_lee2002_are_refined_in_speed(lee):
    """The broad |v(1)| peaks near 27.5 and 43.4: true maxima (golden-section, above) 27.53761 and
    43.42490 (free-free-eb N = 10), 27.50749 and 43.12926 (piecewise-legendre N = 16); the sweep
    used to report the grid values 27.5 and 43.4375 (43.125)."""
    (family, _n), system, r = lee
    f = station_magnitude(system, "v")
    truth = {"free-free-eb": (27.53761, 43.42490), "piecewise-legendre": (27.50749, 43.12926)}[family]
    broad = [p for p in r.peaks["v"] if p.speed > 20]
    assert len(broad) == 2
    for p, expected in zip(broad, truth):
        assert p.refined
        speed, _top = check_peak(f, p)
        assert speed == pytest.approx(expected, abs=2e-5)
        assert abs(p.speed - speed) <= RTOL * speed
        assert p.speed not in (27.5, 43.4375, 43.125)  # not the grid values any more


def test_every_peak_of_lee2002_is_within_its_stated_tolerance(lee):
    _family, system, r = lee
    for name in ("v", "w"):
        f = station_magnitude(system, name)
        for p in r.peaks[name]:
            assert p.refined, p
            check_peak(f, p)


def test_amplification_factors_of_lee2002_match_independent_half_power_points(lee):
    """Measured: AF within 8e-6 relative of the independent value (the half-power level is the
    sample's magnitude, within rtol of the maximum, so the bound asserted is rtol)."""
    _family, system, r = lee
    checked = 0
    for p in r.peaks.all():
        if p.bandwidth is None:
            continue
        f = station_magnitude(system, p.field)
        speed, top = check_peak(f, p)
        n1, n2, af = independent_af(f, p, speed, top)
        assert p.lower == pytest.approx(n1, abs=RTOL * (n2 - n1))
        assert p.upper == pytest.approx(n2, abs=RTOL * (n2 - n1))
        assert p.amplification_factor == pytest.approx(af, rel=RTOL)
        checked += 1
    assert checked >= 3


def test_a_tolerance_below_round_off_says_not_refined():
    """rtol = 1e-8 asks for more than the round-off of the solve allows on lee2002's broad peak (its
    top is flat within round-off over about 1e-6 of its speed): the peak says refined = False, the
    table says so, and its speed_error still bounds the distance to the true maximum."""
    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 10)
    r = unbalance_response(system, (0.0, 50.0), rtol=1e-8)
    p = min(r.peaks["v"], key=lambda p: abs(p.speed - 27.5376))
    assert not p.refined and p.speed_error > 1e-8 * p.speed
    check_peak(station_magnitude(system, "v"), p, rtol=1e-8)
    assert "refined = no" in str(r.peaks) and "no" in r.peaks.table()
    data = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    row = min(data["peaks"]["v"], key=lambda q: abs(q["speed"] - 27.5376))
    assert row["refined"] is False and row["speed_error"] == p.speed_error


def test_cli_unbalance_lists_the_speed_tolerance(capsys):
    from ritzedu.cli import main

    assert main(["unbalance", "lee2002", "--speeds", "0:50", "--at", "1", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    broad = [q for q in data["peaks"]["v"] if q["speed"] > 20]
    assert [q["speed"] for q in broad] == pytest.approx([27.53761, 43.42490], rel=RTOL)  # golden-section, above
    assert all(q["refined"] and q["speed_error"] <= RTOL * q["speed"] for q in broad)


def test_study_unbalance_peak_speed_is_the_refined_peak():
    """``study --analysis unbalance`` reports the highest |v| peak of the adaptive sweep, and so
    inherits its tolerance (lee2002: the sharp peak near 4.17538)."""
    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 10)
    study = rz.study(system, {"bearings[0].kyy": [system.rotor.bearings[0].params["kyy"]]}, design="grid",
                     analysis="unbalance", speeds=(0.5, 45.0), x=1.0)
    best = max(unbalance_response(system, (0.5, 45.0)).peaks["v"], key=lambda p: p.magnitude)
    assert best.refined and study.frame["peak_speed"][0] == best.speed
    speed, _top = check_peak(station_magnitude(system, "v"), best)
    assert speed == pytest.approx(4.17538, abs=1e-5)


# -- random damped rotors -----------------------------------------------------------------------------
@st.composite
def damped_rotors(draw):
    """One to three disks, two or three anisotropic, cross-coupled, damped bearings, free ends."""
    radius = draw(st.floats(0.02, 0.06))
    kappa = 2 * (10 / 9) / (1.3 * radius ** 2)
    disks = tuple(rz.Disk(draw(st.floats(0.1, 0.9)), draw(st.floats(0.2, 2.0)), draw(st.floats(0.0, 0.2)),
                          draw(st.floats(0.0, 0.2))) for _ in range(draw(st.integers(1, 3))))
    xs = draw(st.lists(st.sampled_from([0.0, 0.3, 0.6, 1.0]), min_size=2, max_size=3, unique=True))
    bearings = []
    for x in xs:
        c = draw(st.floats(0.2, 5.0))
        bearings.append(rz.Bearing(x, "linear", {
            "kyy": draw(st.floats(20.0, 500.0)), "kzz": draw(st.floats(20.0, 500.0)),
            "kyz": draw(st.floats(-30.0, 30.0)), "kzy": draw(st.floats(-30.0, 30.0)),
            "cyy": c, "czz": c * draw(st.floats(0.5, 2.0)), "cyz": draw(st.floats(-0.1, 0.1)) * c,
            "czy": draw(st.floats(-0.1, 0.1)) * c}))
    return rz.Rotor(rz.Shaft(kappa, radius), disks, tuple(bearings))


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(damped_rotors())
def test_random_damped_rotors_peaks_are_refined_to_the_stated_tolerance(rotor):
    """Every peak: its speed within speed_error of the independent maximum (always), within rtol of
    it and its magnitude within rtol when refined; every half-power pair against Brent's method."""
    system = rz.assemble(rotor, "free-free-eb", 6)
    r = unbalance_response(system, (0.0, 30.0))
    at = r.at
    for p in r.peaks.all():
        if not np.isfinite(p.magnitude):
            continue
        f = station_magnitude(system, p.field, at)
        speed, top = check_peak(f, p)
        if p.refined and p.bandwidth is not None:
            n1, n2, af = independent_af(f, p, speed, top)
            assert p.amplification_factor == pytest.approx(af, rel=4 * RTOL)
