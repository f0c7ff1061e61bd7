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


def test_lightly_damped_critical_speeds_take_the_half_power_af_close_to_one_over_two_zeta(lee):
    """At 1 % damping every mode of lee2002 is lightly damped and isolated: AF ~ 1/(2 zeta)."""
    light = scale_damping(lee, 0.01)
    critical = rz.find_critical_speeds(light, max_speed=50.0)
    attached = amplification_from_response(critical)
    assert np.array_equal(attached.speeds, critical.speeds)
    for c in attached:
        assert c.amplification_source.startswith(HALF_POWER) and c.amplification_source.endswith("at x = 1")
        assert c.amplification_factor == pytest.approx(1 / (2 * c.damping_ratio), rel=0.03)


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
    cylindrical = min(attached, key=lambda c: abs(c.speed - wn))
    assert cylindrical.amplification_source == "half-power points of |v| at x = 0.5"
    assert cylindrical.amplification_factor == pytest.approx(speed / (n2 - n1), rel=1e-4)
    others = [c for c in attached if c is not cylindrical]
    assert others and all(c.amplification_source == "1/(2 zeta)" for c in others)


def test_a_uniform_response_cannot_give_amplification_factors(lee):
    critical = rz.find_critical_speeds(lee, max_speed=10.0)
    with pytest.raises(AnalysisError, match="adaptive"):
        amplification_from_response(critical, response=unbalance_response(lee, "0:10:101"))


def test_cli_critical_reports_the_amplification_and_its_source(capsys):
    from ritzedu.cli import main

    assert main(["critical", "lee2002", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["critical_speeds"]
    assert len(rows) == 6
    assert np.allclose([r["speed"] for r in rows[:2]], [4.03074, 4.17487], atol=1e-5)
    assert [r["amplification_source"].startswith(HALF_POWER) for r in rows] == [True] * 2 + [False] * 4
    assert main(["critical", "lee2002", "--json", "--amplification", "damping"]) == 0
    rows = json.loads(capsys.readouterr().out)["critical_speeds"]
    assert {r["amplification_source"] for r in rows} == {"1/(2 zeta)"}
    assert main(["critical", "lee2002"]) == 0
    assert "half-power" in capsys.readouterr().out
