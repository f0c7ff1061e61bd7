"""API 684 amplification factors of critical speeds from the half-power points of the resolved
unbalance response (issue 10), with 1/(2 zeta) as the fallback."""

import json

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.errors import AnalysisError
from ritzedu.model import Bearing, Rotor, Shaft
from ritzedu.response import Unbalance, scale_damping, unbalance_response
from ritzedu.response.amplification import amplification_from_response

HALF_POWER = "half-power points of"


@pytest.fixture(scope="module")
def lee():
    return rz.assemble(rz.load("lee2002"), "free-free-eb", 10)


def branch_slope(system, c, h=1e-5):
    """d Im(lambda)/d Omega of the critical speed's branch, by central differences of the eigenvalues."""
    from ritzedu.analysis.eigen import eigenvalues

    near = [lam[np.argmin(np.abs(lam - c.eigenvalue))] for lam in
            (eigenvalues(system, c.speed * (1 + e)) for e in (-h, h))]
    return (near[1].imag - near[0].imag) / (2 * h * c.speed)


def test_half_power_af_of_a_dominant_mode_is_one_over_two_zeta_times_the_campbell_slope_factor(lee):
    """Near a lightly damped crossing |qhat| ~ 1/|i Omega - lambda(Omega)|, and Omega - Im lambda(Omega)
    ~ (1 - s)(Omega - Nc) with s = d Im(lambda)/d Omega: the half-power bandwidth in speed is
    2 |Re lambda| / |1 - s|, so AF = |1 - s| / (2 zeta) (zeta = -Re lambda / |lambda|). Checked, at 1 %
    damping, for the modes that dominate |v| or |w| at x = 1 (peak >= 10 x the response 10 bandwidths
    away); elsewhere the background of the other modes shifts the half-power points (API 684 reads the
    curve as it is), and the value is still the response's."""
    light = scale_damping(lee, 0.01)
    critical = rz.find_critical_speeds(light, max_speed=50.0)
    attached = amplification_from_response(critical)
    response = unbalance_response(light, (0.0, 1.25 * critical.speeds.max()))
    assert np.array_equal(attached.speeds, critical.speeds)
    dominant = []
    for c in attached:
        assert c.amplification_source.startswith(HALF_POWER) and c.amplification_source.endswith("at x = 1")
        name = c.amplification_source.split("|")[1]
        (peak,) = [p for p in response.peaks[name] if p.amplification_factor == c.amplification_factor]
        away = unbalance_response(light, [peak.speed - 10 * peak.bandwidth, peak.speed + 10 * peak.bandwidth])
        if peak.magnitude >= 10 * away.magnitude(1.0, name).max():
            dominant.append(c.speed)
            expected = abs(1 - branch_slope(light, c)) / (2 * c.damping_ratio)
            assert c.amplification_factor == pytest.approx(expected, rel=1e-3)
    assert len(dominant) == 3  # the two bearing modes near 4 and the forward mode near 41.4


def test_heavily_damped_modes_without_a_resolved_peak_keep_one_over_two_zeta(lee):
    """Nominal damping: the first two critical speeds show sharp peaks; the four above 25 (zeta 0.05 to
    0.12) make no peak whose half-power band contains them at x = 1."""
    critical = rz.find_critical_speeds(lee, max_speed=50.0)
    attached = amplification_from_response(critical)
    response = unbalance_response(lee, (0.0, 1.25 * critical.speeds.max()))
    sources = [c.amplification_source for c in attached]
    assert all(s.startswith(HALF_POWER) for s in sources[:2])
    assert sources[2:] == ["1/(2 zeta)"] * 4
    for c in attached[:2]:  # the value is that of the peak whose band holds the critical speed
        band = [p for p in response.peaks.all() if p.bandwidth and p.lower <= c.speed <= p.upper]
        assert c.amplification_factor == min(band, key=lambda p: p.bandwidth).amplification_factor
    for c in attached[2:]:
        assert c.amplification_factor == pytest.approx(1 / (2 * c.damping_ratio))


def test_rigid_rotor_critical_speed_af_is_the_closed_form():
    """A uniform shaft on soft isotropic end bearings, unbalanced at mid-span: the cylindrical mode is a
    single degree of freedom, AF = Nc / (N2 - N1) in closed form (see tests/test_sweeps.py); the conical
    mode is not excited by a mid-span unbalance and keeps 1/(2 zeta)."""
    from test_sweeps import sdof

    zeta, k = 0.01, 1e-4
    wn = np.sqrt(2 * k)
    bearings = tuple(Bearing(x, "isotropic", {"k": k, "c": zeta * wn}) for x in (0.0, 1.0))
    system = rz.assemble(Rotor(Shaft(1000.0, 0.01), bearings=bearings, name="rigid"), "free-free-eb", 6)
    critical = rz.find_critical_speeds(system, max_speed=3 * wn, count=301)
    response = unbalance_response(system, (0.0, 3 * wn), unbalances=Unbalance(0.5, 0.1, 1e-3), at=0.5)
    attached = amplification_from_response(critical, response=response)
    speed, _amp, n1, n2 = sdof(wn, zeta)
    cylindrical = [c for c in attached if abs(c.speed - wn) < 1e-3 * wn]  # forward and backward coincide
    assert len(cylindrical) == 2
    for c in cylindrical:
        assert c.amplification_source == "half-power points of |v| at x = 0.5"
        assert c.amplification_factor == pytest.approx(speed / (n2 - n1), rel=1e-4)
    conical = [c for c in attached if abs(c.speed - wn) >= 1e-3 * wn]
    assert conical and all(c.amplification_source == "1/(2 zeta)" for c in conical)


def test_a_uniform_response_cannot_give_amplification_factors(lee):
    critical = rz.find_critical_speeds(lee, max_speed=10.0)
    with pytest.raises(AnalysisError, match="adaptive"):
        amplification_from_response(critical, response=unbalance_response(lee, "0:10:101"))


def test_cli_critical_reports_the_amplification_and_its_source(capsys, lee):
    from ritzedu.cli import main

    assert main(["critical", "lee2002", "--json"]) == 0  # the default: 1/(2 zeta)
    plain = json.loads(capsys.readouterr().out)["critical_speeds"]
    assert {r["amplification_source"] for r in plain} == {"1/(2 zeta)"}
    assert main(["critical", "lee2002", "--json", "--amplification", "response"]) == 0
    rows = json.loads(capsys.readouterr().out)["critical_speeds"]
    assert [r["speed"] for r in rows] == [r["speed"] for r in plain]  # the same six critical speeds
    assert [r["amplification_source"].startswith(HALF_POWER) for r in rows] == [True] * 2 + [False] * 4
    second = rz.find_critical_speeds(lee, max_speed=10.0)[1]  # the |w(1)| peak near 4.1748 dominates
    expected = abs(1 - branch_slope(lee, second)) / (2 * second.damping_ratio)
    assert rows[1]["amplification_factor"] == pytest.approx(expected, rel=2e-3)
    assert main(["critical", "lee2002", "--amplification", "response"]) == 0
    out = capsys.readouterr().out
    assert "amplification: #1 half-power points of |v| at x = 1; #2 half-power points of |w| at x = 1; " \
           "#3-6 1/(2 zeta)" in out
