"""``ritzedu study``: rows, CSV and strict JSON; one-line errors with exit status 2."""

import json

import pandas as pd
import pytest

from ritzedu.cli import main

BASE = ["study", "lee2002", "--vary", "bearings[0].kyy=normal(407.4,20)",
        "--vary", "disks[0].mass_ratio=uniform(0.45,0.50)", "--samples", "4", "--seed", "1"]


def test_json_rows_are_strict_and_reproducible(capsys):
    assert main(BASE + ["--json"]) == 0
    first = capsys.readouterr().out
    data = json.loads(first, parse_constant=lambda c: pytest.fail(f"non-strict JSON constant {c}"))
    assert len(data["rows"]) == 4 and data["parameters"] == ["bearings[0].kyy", "disks[0].mass_ratio"]
    assert all(r["error"] is None and r["critical_speed_1"] > 3.5 for r in data["rows"])
    assert main(BASE + ["--json"]) == 0
    assert capsys.readouterr().out == first


def test_csv_and_latin_hypercube(tmp_path, capsys):
    path = tmp_path / "rows.csv"
    assert main(BASE + ["--design", "latin-hypercube", "--csv", str(path)]) == 0
    frame = pd.read_csv(path)
    assert len(frame) == 4 and "critical_speed_6" in frame.columns
    assert "wrote" in capsys.readouterr().out


def test_workers_give_the_serial_rows(capsys):
    assert main(BASE + ["--json"]) == 0
    serial = json.loads(capsys.readouterr().out)["rows"]
    assert main(BASE + ["--json", "--workers", "2"]) == 0
    assert json.loads(capsys.readouterr().out)["rows"] == serial


@pytest.mark.parametrize("vary, message", [
    ("bearings[0].kxy=normal(1,2)", "unknown parameter 'kxy'"),
    ("bearings[5].kyy=normal(1,2)", "out of range"),
    ("rotor.kyy=1", "expected shaft.NAME"),
    ("bearings[0].kyy=normall(407,20)", "unknown distribution"),
    ("bearings[0].kyy=normal(407;20)", "expected numbers"),
    ("bearings[0].kyy", "expected PATH=DIST"),
    ("bearings[0].kyy=-5,10", "outside the parameter's range"),
    ("shaft.radius=uniform(-0.01,0.02)", "outside the parameter's range"),
])
def test_bad_vary_is_a_one_line_error_with_exit_2(capsys, vary, message):
    assert main(["study", "lee2002", "--vary", vary, "--samples", "2"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("ritzedu: error: ") and message in err and err.count("\n") == 1


def test_workers_and_scheduler_exclude_each_other(capsys):
    assert main(BASE + ["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"]) == 2
    assert "not allowed with" in capsys.readouterr().err


def test_scheduler_runs_the_study_on_a_dask_cluster(capsys):
    """--scheduler ADDR: an in-process LocalCluster (no network) serves the same rows."""
    distributed = pytest.importorskip("distributed")
    assert main(BASE + ["--json"]) == 0
    serial = json.loads(capsys.readouterr().out)["rows"]
    with distributed.LocalCluster(processes=False, n_workers=1, threads_per_worker=1,
                                  dashboard_address=None) as cluster:
        assert main(BASE + ["--json", "--scheduler", cluster.scheduler_address]) == 0
    assert json.loads(capsys.readouterr().out)["rows"] == serial
