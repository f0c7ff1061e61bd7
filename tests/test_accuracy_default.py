"""The default output says how converged the critical speeds are (issue 20, item 9).

``ritzedu critical`` shows each speed with its a-posteriori error estimate
(:mod:`ritzedu.convergence.estimate`) and one warning line when an estimate is above
ACCURACY_TOLERANCE of its speed or unresolved; ``--no-estimate`` leaves it out; in Python
``rz.analysis.estimate_critical_speeds(system, critical)`` or ``rz.critical_speeds_with_errors``.

The issue's example: lee2002 with its disk moved to x = 0, whose global families converge
slowly (a disk at a shaft end), silently 1e-3 to 7e-3 off at N = 30. Reference: the
piecewise-legendre family at N = 26 (breakpoints at the stations: exponentially convergent;
N = 30 and N = 44 agree to 1e-12 on this rotor, N = 26 to better than 1e-9 of the speed), each
critical speed continued there by its eigenvector from a scan at N = 14.
"""

import json
from dataclasses import replace

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.bases.legendre import Legendre
from ritzedu.cli import main
from ritzedu.convergence.estimate import ACCURACY_TOLERANCE, CriticalSpeedEstimates
from ritzedu.convergence.leading import follow_critical_speeds
from ritzedu.convergence.reference import match_speeds

pytestmark = pytest.mark.usefixtures("single_blas_thread")


@pytest.fixture(scope="module")
def disk_at_end(tmp_path_factory):
    lee = rz.load("lee2002")
    rotor = replace(lee, disks=(replace(lee.disks[0], x=0.0),), name="lee2002-disk-at-0")
    return rotor, rz.save(rotor, tmp_path_factory.mktemp("rotor") / "disk0.toml")


def converged(rotor, max_speed):
    big = rz.assemble(rotor, "piecewise-legendre", 26)
    scan = big.leading(14)
    critical = rz.campbell(scan, max_speed=max_speed, count=int(max_speed) + 1).critical_speeds()
    _, speeds, _ = follow_critical_speeds(big, critical, [26], start=scan)
    return speeds[0]


def cli_json(capsys, *args):
    assert main(["critical", *map(str, args), "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def check_example(capsys, rotor, path, basis, terms, max_speed):
    data = cli_json(capsys, path, "--basis", basis, "--terms", terms, "--max-speed", max_speed)
    rows = data["critical_speeds"]
    speeds = np.array([r["speed"] for r in rows])
    ref = converged(rotor, max_speed)
    pick = match_speeds(speeds, ref, 0.3)
    assert np.all(pick >= 0)
    true = np.abs(speeds[pick] - ref)
    errors = np.array([np.inf if rows[i]["error"] is None else rows[i]["error"] for i in pick])
    assert np.all(errors >= true), (true, errors)  # honest, and shown without asking
    assert data["accuracy"].startswith("warning:")  # above the tolerance: said in one line
    return true / ref


def test_disk_at_a_shaft_end_default_output_warns(capsys, disk_at_end):
    rotor, path = disk_at_end
    rel = check_example(capsys, rotor, path, "free-free-eb", 14, 30)
    assert rel.max() > ACCURACY_TOLERANCE  # the warning is deserved
    assert main(["critical", str(path), "--basis", "free-free-eb", "--terms", "14", "--max-speed", "30"]) == 0
    out = capsys.readouterr().out
    assert "+/-" in out and out.strip().splitlines()[-1].startswith("warning: critical speed")


@pytest.mark.parametrize("basis", ["timoshenko", "free-free-eb"])
def test_disk_at_a_shaft_end_the_issue_cases(capsys, disk_at_end, basis):
    # the issue: timoshenko N = 30 up to 7.3e-3 off, free-free-eb N = 30 1.6e-3 off, exit 0, no word
    rotor, path = disk_at_end
    rel = check_example(capsys, rotor, path, basis, 30, 50)
    assert rel.max() > ACCURACY_TOLERANCE


def test_no_estimate_and_a_converged_run(capsys):
    assert main(["critical", "lee2002", "--no-estimate", "--max-speed", "30"]) == 0
    assert "+/-" not in capsys.readouterr().out
    data = cli_json(capsys, "lee2002", "--no-estimate", "--max-speed", "30")
    assert "error" not in data["critical_speeds"][0] and data["accuracy"] is None
    # piecewise-legendre N = 14 on lee2002: converged (to about 1e-6), no warning
    data = cli_json(capsys, "lee2002", "--basis", "piecewise-legendre", "--terms", "14", "--max-speed", "30")
    assert data["accuracy"] is None
    assert all(r["relative_error"] <= ACCURACY_TOLERANCE for r in data["critical_speeds"])
    assert main(["critical", "lee2002", "--estimate", "--no-estimate"]) == 2
    assert "--no-estimate" in capsys.readouterr().err


def test_a_family_without_leading_blocks_says_so(capsys, monkeypatch):
    monkeypatch.setattr(Legendre, "hierarchical", False)
    assert main(["critical", "lee2002", "--basis", "legendre", "--terms", "8", "--max-speed", "45"]) == 0
    out = capsys.readouterr().out
    assert "+/-" not in out and "no error estimate" in out and "not hierarchical" in out
    assert main(["critical", "lee2002", "--basis", "legendre", "--terms", "8", "--estimate"]) == 2
    assert "not hierarchical" in capsys.readouterr().err


def test_python_results_carry_it():
    # the Python way to the same estimates: from the critical speeds of one assembly, or from a model
    system = rz.assemble(rz.load("lee2002"), "legendre", 12)
    critical = rz.campbell(system, max_speed=45.0, count=46).critical_speeds()
    est = rz.analysis.estimate_critical_speeds(system, critical)
    assert isinstance(est, CriticalSpeedEstimates)
    np.testing.assert_array_equal(est.speeds, critical.speeds)
    assert np.all(est.errors > 0) and "+/-" in str(est)
    assert est[0].log_decrement == critical[0].log_decrement and est[0].whirl == critical[0].whirl
    again = rz.critical_speeds_with_errors(system, max_speed=45.0, count=46)
    np.testing.assert_allclose(again.errors, est.errors, rtol=1e-6)
