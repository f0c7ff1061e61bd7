"""The command line: output formats, JSON schemas, and one-line errors with exit status 2."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from ritzedu.cli import main


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_critical_json_schema(capsys):
    code, out, _ = run(capsys, "critical", "lee2002", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["model"] == "lee2002" and data["basis"] == "free-free-eb" and data["terms"] == 10
    speeds = [c["speed"] for c in data["critical_speeds"]]
    assert speeds == sorted(speeds) and len(speeds) == 6
    for c in data["critical_speeds"]:
        # the error estimate is part of the default output (issue 20 item 9)
        assert set(c) == {"speed", "log_decrement", "damping_ratio", "whirl", "speed_rad_s", "speed_rpm",
                          "amplification_factor", "amplification_source", "neutral", "roundoff",
                          "error", "relative_error", "tail", "law", "rate", "history"}
        assert c["amplification_factor"] == pytest.approx(1 / (2 * c["damping_ratio"]))
        assert c["whirl"] in ("forward", "backward", "mixed")
        assert c["speed_rpm"] == pytest.approx(c["speed"] / 0.0016 * 60 / (2 * 3.141592653589793))
        assert c["speed_rad_s"] == pytest.approx(c["speed"] / 0.0016)  # lee2002's [scales] tau = 0.0016 s


def test_modal_json_schema(capsys):
    code, out, _ = run(capsys, "modal", "lee2002", "--speed", "4", "--json")
    data = json.loads(out)
    assert code == 0 and data["speed"] == 4.0
    freqs = [m["frequency"] for m in data["modes"]]
    assert freqs == sorted(freqs)
    assert set(data["modes"][0]) == {"frequency", "frequency_rad_s", "frequency_hz", "log_decrement", "damping_ratio",
                                     "whirl", "rigid_body", "neutral", "roundoff"}  # rad/s and Hz: lee2002 has [scales]
    assert not any(m["rigid_body"] for m in data["modes"])


def test_campbell_json_and_plot(capsys, tmp_path):
    png = tmp_path / "c.png"
    code, out, _ = run(capsys, "campbell", "lee2002", "--speeds", "0:20:21", "--json", "--plot", str(png))
    data = json.loads(out)
    assert code == 0 and len(data["speeds"]) == 21
    assert len(data["branches"][0]["frequency"]) == 21
    assert png.stat().st_size > 10_000


def test_demo_prints_table1_and_writes_fig3(capsys, tmp_path):
    png = tmp_path / "fig3.png"
    code, out, _ = run(capsys, "demo", "--out", str(png))
    assert code == 0
    assert "Table 1" in out and "backward" in out and "forward" in out
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_registry_listings(capsys):
    code, out, _ = run(capsys, "bases")
    assert code == 0 and "free-free-eb" in out and "legendre" in out and "ritzedu" in out
    code, out, _ = run(capsys, "bearings", "--json")
    names = {row["name"]: row for row in json.loads(out)}
    assert names["linear"]["distribution"] == "ritzedu"
    assert {p["name"] for p in names["isotropic"]["parameters"]} == {"k", "c"}


@pytest.mark.parametrize(
    "args, words",
    [
        (["critical", "nosuchmodel"], ["nosuchmodel", "lee2002"]),
        (["critical", "lee2002", "--terms", "0"], ["--terms", ">= 1"]),
        (["critical", "lee2002", "--basis", "fourier"], ["fourier", "available"]),
        (["critical", "lee2002", "--max-speed", "-3"], ["--max-speed"]),
        (["modal", "lee2002"], ["--speed"]),
        (["campbell", "lee2002", "--speeds", "a:b:c"], ["START:STOP:COUNT"]),
        (["frobnicate"], ["frobnicate"]),
    ],
)
def test_errors_are_one_line_with_exit_2(capsys, args, words):
    code, out, err = run(capsys, *args)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("ritzedu: error:")
    assert "Traceback" not in err
    for word in words:
        assert word in lines[0]


def test_bad_model_file_is_one_line(capsys, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[shaft]\nkappa_prime = 1.0\nradius = 0.1\nradious = 3\n")
    code, _, err = run(capsys, "critical", str(bad))
    assert code == 2 and "radious" in err and len(err.strip().splitlines()) == 1


def _console_script():
    beside = Path(sys.executable).with_name("ritzedu")  # the environment running the tests
    return str(beside) if beside.exists() else shutil.which("ritzedu")


def test_console_script_and_module_entry_point():
    script = _console_script()
    assert script, "the ritzedu console script is not installed"
    for cmd in ([script], [sys.executable, "-m", "ritzedu"]):
        proc = subprocess.run(cmd + ["critical", "lee2002", "--json"], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr
        assert len(json.loads(proc.stdout)["critical_speeds"]) == 6
    proc = subprocess.run([sys.executable, "-m", "ritzedu", "modal", "lee2002"], capture_output=True, text=True)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
