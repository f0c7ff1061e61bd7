"""The command-line contract, one test per class of break in issue 11 ("Inputs (CLI and API)"):
exit 0; or ONE ``ritzedu: error: ...`` line and exit 2; or, for a bug, ONE ``ritzedu: internal
error: ...`` line and exit 1 (``--traceback`` for the details); warnings as one formatted line;
strict JSON; quiet when the reader stops early."""

import json
import subprocess
import sys
import warnings

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ritzedu.cli import main

LEE = """name = "lee2002"
[shaft]
kappa_prime = 2738.0
radius = 0.02499
{shaft}
[[disks]]
x = 1.0
mass_ratio = 0.4775
polar_gyration = 0.07303
transverse_gyration = 0.05164
[[bearings]]
x = 0.0
model = "linear"
kyy = {k}
kzz = 651.9
[[bearings]]
x = 0.5
model = "linear"
kyy = 407.4
kzz = 651.9
"""

SI = """units = "SI"
[shaft]
length = 1.0
diameter = 0.05
youngs_modulus = 2.1e11
density = 7800.0
poisson_ratio = 0.3
[[bearings]]
x = 0.0
model = "linear"
kyy = 1e6
kzz = 1e6
"""


def strict(text):
    def refuse(name):
        raise ValueError(f"not strict JSON: {name}")
    return json.loads(text, parse_constant=refuse)


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def refused(capsys, *argv, named=""):
    code, out, err = run(capsys, *argv)
    assert code == 2, (code, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("ritzedu: error: "), err
    assert named in lines[0], lines[0]
    return lines[0]


@pytest.fixture
def model(tmp_path):
    def write(text, name="model.toml"):
        path = tmp_path / name
        path.write_bytes(text if isinstance(text, bytes) else text.encode())
        return path
    return write


# -- tracebacks that reached users ------------------------------------------------------------
def test_a_400_digit_integer_is_refused_naming_the_item(capsys, model):
    refused(capsys, "critical", model(LEE.format(shaft="", k="1" + "0" * 400)), named="bearings[0]")


def test_a_5000_deep_array_is_refused(capsys, model):
    path = model(LEE.format(shaft="", k="[" * 5000 + "]" * 5000))
    refused(capsys, "critical", path, named="nested too deeply")


@pytest.mark.parametrize("key", ["length", "density", "diameter", "youngs_modulus"])
def test_an_si_file_missing_a_required_shaft_field_names_it(capsys, model, key):
    text = "\n".join(line for line in SI.splitlines() if not line.startswith(key + " "))
    refused(capsys, "critical", model(text), named=f"[shaft]: missing required key {key!r}")


def test_si_bearings_given_as_an_integer_are_refused(capsys, model):
    refused(capsys, "critical", model(SI.split("[[bearings]]")[0].replace('units = "SI"', 'units = "SI"\nbearings = 5')),
            named="bearings")


# -- files -------------------------------------------------------------------------------------
def test_a_file_that_is_not_utf8_is_named(capsys, model):
    path = model(LEE.format(shaft="", k="407.4").replace("lee2002", "lee\xe9").encode("latin-1"))
    line = refused(capsys, "critical", path, named=str(path))
    assert "UTF-8" in line


def test_a_utf8_byte_order_mark_is_accepted(capsys, model):
    code, out, err = run(capsys, "critical", model(b"\xef\xbb\xbf" + LEE.format(shaft="", k="407.4").encode()))
    assert code == 0 and err == ""


def test_a_directory_is_reported_as_a_directory(capsys, tmp_path):
    refused(capsys, "critical", tmp_path, named="is a directory")


# -- silently wrong answers: values refused with the item and the limit named ----------------------
@pytest.mark.parametrize("shaft, k, named", [
    ("external_damping = 1e308", "407.4", "shaft.external_damping = 1e+308: beyond the limit 1e6"),
    ("", "1e22", "kyy = 1e+22: beyond the limit 1e20"),
    ("", "1e18", "piecewise-legendre"),  # finite matrices, but an untrustworthy eigen-solution (the core)
    ("internal_damping = 1e30", "407.4", "internal_damping"),
])
def test_values_that_overflow_are_refused_naming_item_and_limit(capsys, model, shaft, k, named):
    refused(capsys, "critical", model(LEE.format(shaft=shaft, k=k)), named=named)


@pytest.mark.parametrize("argv", [("campbell", "lee2002", "--speeds", "0:1e300:5"),
                                  ("unbalance", "lee2002", "--at", "1", "--speeds", "0:1e300"),
                                  ("unbalance", "lee2002", "--at", "1", "--speeds", "0:1e300:5")])
def test_speeds_beyond_the_stated_maximum_are_refused(capsys, argv):
    line = refused(capsys, *argv, named="STOP")
    assert "1e6" in line and "MAX_SPEED" in line


# -- budgets ---------------------------------------------------------------------------------
@pytest.mark.parametrize("argv", [
    ("critical", "lee2002", "--max-speed", "1e6"),
    ("campbell", "lee2002", "--speeds", "0:10:10000000"),
    ("unbalance", "lee2002", "--at", "1", "--speeds", "0:10:100000000"),
])
def test_sweeps_beyond_the_speed_budget_are_refused_before_allocating(capsys, argv):
    # the analysis's memory and work limits, or the speeds-per-sweep limit, whichever is met first
    line = refused(capsys, *argv, named="beyond the")
    assert any(v in line for v in ("RITZEDU_MEMORY_LIMIT", "RITZEDU_WORK_LIMIT", "RITZEDU_SPEEDS_LIMIT"))


def test_a_model_with_10000_disks_is_refused_naming_the_limit(capsys, model):
    head, tail = LEE.format(shaft="", k="407.4").split("[[bearings]]", 1)
    disks = "".join(f"[[disks]]\nx = {i / 10000!r}\nmass_ratio = 0.01\n" for i in range(10000))
    refused(capsys, "critical", model(head + disks + "[[bearings]]" + tail), named="limit of 1000 together")


def test_an_assembly_beyond_the_memory_limit_is_refused_before_allocating(capsys):
    line = refused(capsys, "--max-memory", "100K", "modal", "lee2002", "--speed", "1", named="memory limit")
    assert "RITZEDU_MEMORY_LIMIT" in line and "--max-memory" in line


def test_the_budgets_can_be_raised_or_lowered(capsys, monkeypatch):
    refused(capsys, "--max-speeds", "10", "campbell", "lee2002", "--speeds", "0:1:11", named="10 speeds")
    monkeypatch.setenv("RITZEDU_SPEEDS_LIMIT", "5")
    refused(capsys, "campbell", "lee2002", "--speeds", "0:1:11", named="limit of 5 speeds")
    code, _, err = run(capsys, "--max-speeds", "20", "campbell", "lee2002", "--speeds", "0:1:11")
    assert code == 0 and err == ""
    refused(capsys, "--max-memory", "1K", "modal", "lee2002", "--speed", "1", named="memory limit of 1 KiB")


# -- --plot and counts ------------------------------------------------------------------------------
@pytest.mark.parametrize("target, named", [
    ("DIR", "is a directory"), ("", "empty path"), ("DIR/fig", "unsupported figure format (no extension)"),
    ("DIR/missing/f.png", "does not exist"), ("DIR/f.xyz", "supported: .png, .pdf, .svg"),
])
def test_plot_paths_that_cannot_be_written_are_refused(capsys, tmp_path, target, named):
    target = target.replace("DIR", str(tmp_path))
    refused(capsys, "campbell", "lee2002", "--speeds", "0:5:3", "--plot", target, named=named)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", ["f.png", "f.svg", "f.pdf"])
def test_plot_writes_exactly_the_path_given(capsys, tmp_path, name):
    code, out, _ = run(capsys, "campbell", "lee2002", "--speeds", "0:5:3", "--plot", tmp_path / name)
    assert code == 0 and [p.name for p in tmp_path.iterdir()] == [name]
    assert out.strip().endswith(f"wrote {tmp_path / name}")


@pytest.mark.parametrize("argv", [
    ("modal", "lee2002", "--speed", "1", "--modes", "-1"),
    ("modal", "lee2002", "--speed", "1", "--modes", "0"),
    ("campbell", "lee2002", "--speeds", "0:5:3", "--branches", "-3"),
    ("stability", "lee2002", "--count", "0"),
])
def test_counts_below_one_are_refused(capsys, argv):
    refused(capsys, *argv, named="expected a whole number >= 1")


# -- the last line of defence --------------------------------------------------------------------
def test_an_unexpected_exception_is_one_internal_error_line_exit_1(capsys, monkeypatch):
    import ritzedu.cli.cmd_analysis as cmd

    def bug(args):
        raise ZeroDivisionError("float division by zero")
    monkeypatch.setattr(cmd, "run_modal", bug)
    code, out, err = run(capsys, "modal", "lee2002", "--speed", "1")
    assert code == 1 and out == ""
    assert err == ("ritzedu: internal error: ZeroDivisionError: float division by zero "
                   "(run with --traceback for the details)\n")
    code, _, err = run(capsys, "--traceback", "modal", "lee2002", "--speed", "1")
    assert code == 1 and "Traceback (most recent call last)" in err and "ZeroDivisionError" in err


def test_warnings_are_one_formatted_line_each(capsys, monkeypatch):
    import ritzedu.cli.cmd_analysis as cmd
    from ritzedu.errors import RitzeduWarning

    def noisy(args):
        import numpy as np

        warnings.warn("name 'x' is provided by two plugins", RitzeduWarning)
        warnings.warn("name 'x' is provided by two plugins", RitzeduWarning)
        np.float64(1e308) * 10  # numpy's RuntimeWarning: overflow (raised here, in the tests)
        print("result")
        return 0
    monkeypatch.setattr(cmd, "run_modal", noisy)
    code, out, err = run(capsys, "modal", "lee2002", "--speed", "1")
    assert code == 0 and out == "result\n"
    assert err.splitlines() == ["ritzedu: warning: name 'x' is provided by two plugins",
                                "ritzedu: warning: RuntimeWarning: overflow encountered in scalar multiply"]


# -- strict JSON ---------------------------------------------------------------------------------
@pytest.mark.parametrize("argv", [
    ("campbell", "MODEL", "--speeds", "0:5:3", "--json"),
    ("modal", "MODEL", "--speed", "1", "--json"),
    ("critical", "MODEL", "--max-speed", "5", "--json"),
])
def test_json_of_a_free_shaft_is_strict(capsys, model, argv):
    path = model('name = "free"\n[shaft]\nkappa_prime = 2738.0\nradius = 0.025\n')
    code, out, err = run(capsys, *[path if a == "MODEL" else a for a in argv])
    assert code == 0, err
    strict(out)


def test_output_cut_short_by_the_reader_ends_quietly():
    cmd = f"{sys.executable} -m ritzedu campbell lee2002 --speeds 0:50:501 --json | head -c 100 >/dev/null"
    p = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True, timeout=120)
    assert p.stderr == "" and p.returncode == 0


# -- issue 22: the files a model names are read inside its folder, bounded, never echoed -----------------
TABLE_MODEL = LEE.format(shaft="", k="407.4").replace(
    '[[bearings]]\nx = 0.5\nmodel = "linear"\nkyy = 407.4\nkzz = 651.9\n',
    '[[bearings]]\nx = 0.5\nmodel = "tabulated"\nfile = "{file}"\noutside = "hold"\n')


@pytest.mark.parametrize("file", ["/proc/self/environ", "/etc/passwd", "../secret.csv", "sub/../../secret.csv",
                                  "/dev/zero", "/dev/stdin"])
def test_a_table_file_outside_the_models_folder_is_refused_unread(capsys, tmp_path, monkeypatch, file):
    monkeypatch.setenv("RITZEDU_TEST_SECRET", "sekrit-4711")
    (tmp_path / "secret.csv").write_text("RITZEDU_TEST_SECRET=sekrit-4711\n")
    folder = tmp_path / "models"
    (folder / "sub").mkdir(parents=True)
    path = folder / "model.toml"
    path.write_text(TABLE_MODEL.replace("{file}", file))
    line = refused(capsys, "critical", path, named="outside the model's folder")
    assert "bearings[1]" in line and "RITZEDU_FILE_ROOTS" in line and "sekrit" not in line


def test_a_symbolic_link_out_of_the_folder_is_refused(capsys, tmp_path):
    (tmp_path / "secret.csv").write_text("speed,kyy,kzz\n0,1,1\n")
    folder = tmp_path / "models"
    folder.mkdir()
    (folder / "table.csv").symlink_to(tmp_path / "secret.csv")
    path = folder / "model.toml"
    path.write_text(TABLE_MODEL.replace("{file}", "table.csv"))
    refused(capsys, "critical", path, named="outside the model's folder")


def test_a_folder_listed_in_ritzedu_file_roots_may_be_read(capsys, tmp_path, monkeypatch):
    (tmp_path / "extra").mkdir()
    (tmp_path / "extra" / "t.csv").write_text("speed,kyy,kzz\n0,407.4,651.9\n")
    (tmp_path / "models").mkdir()
    path = tmp_path / "models" / "model.toml"
    path.write_text(TABLE_MODEL.replace("{file}", "../extra/t.csv"))
    refused(capsys, "critical", path, named="outside")
    monkeypatch.setenv("RITZEDU_FILE_ROOTS", str(tmp_path / "extra"))
    code, out, err = run(capsys, "critical", path, "--max-speed", "20")
    assert code == 0 and err == "", err


def test_a_table_file_whose_header_is_not_a_table_is_named_not_echoed(capsys, tmp_path):
    (tmp_path / "t.csv").write_text("RITZEDU_TEST_SECRET=sekrit-4711,x\n1,2\n")
    path = tmp_path / "model.toml"
    path.write_text(TABLE_MODEL.replace("{file}", "t.csv"))
    line = refused(capsys, "critical", path, named="column 1 of the header is not a column name")
    assert "sekrit" not in line and "RITZEDU_TEST_SECRET" not in line


def test_a_table_cell_that_is_not_a_number_is_named_not_echoed(capsys, tmp_path):
    (tmp_path / "t.csv").write_text("speed,kyy,kzz\n0,1,sekrit-4711\n")
    path = tmp_path / "model.toml"
    path.write_text(TABLE_MODEL.replace("{file}", "t.csv"))
    line = refused(capsys, "critical", path, named="line 2: column 'kzz': not a number")
    assert "sekrit" not in line


def test_a_fifo_in_the_folder_is_refused_at_once(tmp_path):
    import os

    os.mkfifo(tmp_path / "t.csv")
    path = tmp_path / "model.toml"
    path.write_text(TABLE_MODEL.replace("{file}", "t.csv"))
    p = subprocess.run([sys.executable, "-m", "ritzedu", "critical", str(path)], capture_output=True, text=True,
                       timeout=60, stdin=subprocess.DEVNULL)
    assert p.returncode == 2 and "is not a regular file" in p.stderr and len(p.stderr.splitlines()) == 1, p.stderr


@pytest.mark.parametrize("name, named", [("t.csv", "beyond the limit of 10000000 bytes"),
                                         ("model.toml", "beyond the limit of 10000000 bytes")])
def test_files_beyond_their_size_limit_are_refused_before_reading(capsys, tmp_path, monkeypatch, name, named):
    import os

    with open(tmp_path / name, "wb") as f:
        f.truncate(3 * 2 ** 30)  # a sparse 3 GiB file: reading it whole would exhaust the memory
    if name == "t.csv":
        (tmp_path / "model.toml").write_text(TABLE_MODEL.replace("{file}", "t.csv"))
    reads = []
    real_read = os.read
    monkeypatch.setattr(os, "read", lambda fd, n: reads.append(os.fstat(fd).st_size) or real_read(fd, n))
    refused(capsys, "critical", tmp_path / "model.toml", named=named)
    assert 3 * 2 ** 30 not in reads  # refused by its size, not by reading it


# -- issue 22: closed streams, progress bars --------------------------------------------------------
def test_a_closed_stdout_is_not_a_crash():
    p = subprocess.run(["bash", "-c", f"{sys.executable} -m ritzedu critical lee2002 --terms 6 >&-"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and p.stderr == "", p.stderr
    p = subprocess.run(["bash", "-c", f"{sys.executable} -m ritzedu critical nope >&- 2>&-"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2


def test_no_progress_bar_on_a_stderr_that_is_not_a_terminal(monkeypatch):
    from ritzedu.studies import executors

    monkeypatch.setattr(sys, "stderr", open(__import__("os").devnull, "w"))
    assert isinstance(executors._bar(10, None), executors._NoBar)
    assert not isinstance(executors._bar(10, True), executors._NoBar)


# -- issue 22: unbounded work is refused, by the budgets or by the sweep's trust check ----------------------
@pytest.mark.parametrize("scale", ["1e8", "1e300"])
def test_an_adaptive_sweep_dominated_by_round_off_is_refused_at_once(capsys, scale):
    import time

    start = time.perf_counter()
    refused(capsys, "unbalance", "lee2002", "--speeds", "0.1:45", "--at", "1", "--scale-damping", scale,
            named="round-off dominates it")
    assert time.perf_counter() - start < 60


@pytest.mark.parametrize("argv, named", [
    # how many speeds it starts with depends on the round-off peaks of this hopelessly damped
    # sweep (445 on one build, 453 on another): beyond 300 is what matters
    (("--max-speeds", "300"), "the adaptive sweep starts with"),
    (("--max-speeds", "1000"), "the adaptive sweep has solved"),
    (("--max-work", "1e7"), "work of 1e+07 floating-point operations"),
])
def test_an_adaptive_sweep_keeps_to_the_budgets(capsys, argv, named):
    line = refused(capsys, *argv, "unbalance", "lee2002", "--speeds", "0.1:45", "--at", "1", "--scale-damping",
                   "1e8", named=named)
    assert "beyond the limit" in line
    if "starts with" in named:
        import re

        assert int(re.search(r"starts with (\d+) speeds", line).group(1)) > 300


@pytest.mark.parametrize("argv, named", [
    (("converge", "lee2002", "--terms", "1:999999999"), "999999999 values of N, beyond the limit of 1000"),
    (("converge", "lee2002", "--terms", "4:400"), "RITZEDU_WORK_LIMIT, ritzedu --max-work on the command line"),
    (("converge", "lee2002", "--fem", "10000000"), "--fem 10000000 would need about"),
    (("converge", "lee2002", "--fem", "10,5"), "increasing numbers of elements"),
    (("study", "lee2002", "--vary", "bearings[0].kyy=400,410", "--samples", "999999999"), "RITZEDU_SAMPLES_LIMIT"),
    (("study", "lee2002", "--vary", "bearings[0].kyy=400,410", "--workers", "24"),
     "--workers 24: a pool of 24 worker processes would need about 2.34 GiB"),
    (("study", "lee2002", "--vary", "bearings[0].kyy=1000", "--vary", "bearings[00].kyy=100"),
     "'bearings[0].kyy' and 'bearings[00].kyy' both set bearings[0].kyy"),
    (("study", "lee2002", "--vary", "bearings[*].kyy=1000", "--vary", "bearings[0].kyy=100"), "both set"),
    (("--max-memory", "0.5", "modal", "lee2002", "--speed", "1"), "--max-memory 0.5: memory budget '0.5'"),
])
def test_issue_22_work_beyond_a_budget_is_refused_before_it_starts(capsys, argv, named):
    line = refused(capsys, *argv, named=named)
    if "max-memory" in argv:
        assert "RITZEDU_MEMORY_LIMIT" not in line  # the user wrote --max-memory, not the variable


@pytest.mark.parametrize("option, value, named", [
    ("--csv", "DIR", "is a directory"), ("--csv", "", "empty path"), ("--csv", "DIR/missing/r.csv", "does not exist"),
    ("--scheduler", "", "expected a value, got an empty one"),
])
def test_issue_22_study_outputs_and_options_are_checked_before_the_samples(capsys, tmp_path, monkeypatch, option,
                                                                           value, named):
    import ritzedu.studies

    monkeypatch.setattr(ritzedu.studies, "study", lambda *a, **k: pytest.fail("the study ran"))
    refused(capsys, "study", "lee2002", "--vary", "bearings[0].kyy=400,410", option,
            value.replace("DIR", str(tmp_path)), named=named)


@pytest.mark.parametrize("argv", [("converge", "lee2002", "--fem", ""), ("converge", "lee2002", "--reference", ""),
                                  ("convert", "x.toml", "-o", "")])
def test_issue_22_an_empty_option_is_refused_not_ignored(capsys, argv):
    refused(capsys, *argv, named="expected a value, got an empty one")


# -- issue 22: messages name what the user wrote ------------------------------------------------------
def test_a_huge_bearing_damping_is_blamed_on_the_damping_not_the_stiffness(capsys, model):
    text = LEE.format(shaft="", k="407.4").replace("kzz = 651.9\n", "kzz = 651.9\ncyy = 5e8\nczz = 5e8\n", 1)
    line = refused(capsys, "critical", model(text), named="bearings[0] has damping 5e+08")
    assert "stiffness" not in line and "N s/m" not in line  # a dimensionless model: no SI units


def test_matplotlibs_postscript_warning_is_one_formatted_line(capsys, tmp_path):
    code, out, err = run(capsys, "campbell", "lee2002", "--speeds", "0:5:3", "--plot", tmp_path / "f.eps")
    assert code == 0
    assert err.splitlines() == ["ritzedu: warning: matplotlib: The PostScript backend does not support transparency; "
                                "partially transparent artists will be rendered opaque."]


@pytest.mark.parametrize("change, named", [
    (("mass = 5.0", "mass = 5e12"), "disks[0].mass = 5000000000000.0 kg: beyond the limit 3.06e+07 kg"),
    (("polar_inertia = 0.01", "polar_inertia = 1e9"), "disks[0].polar_inertia = 1000000000.0 kg m^2: beyond"),
    (("kyy = 1e6", "kyy = 1e30"), "kyy = 1e+30 N/m: beyond the limit 8.05e+23 N/m"),
])
def test_an_si_model_is_refused_in_the_si_values_written(capsys, model, change, named):
    text = SI.replace("length = 1.0", "length = 2.0") + ("[[disks]]\nx = 1.0\nmass = 5.0\npolar_inertia = 0.01\n"
                                                          "transverse_inertia = 0.005\n")
    line = refused(capsys, "critical", model(text.replace(*change)), named=named)
    assert "mass_ratio" not in line and "gyration" not in line


# -- issue 20 item 8: internal errors reachable from input, each now one line naming the field -------------
def test_a_table_field_beyond_the_csv_field_limit_is_named(capsys, tmp_path):
    (tmp_path / "t.csv").write_text("speed,kyy,kzz\n0," + "4" * 140000 + ",600\n100,400,600\n")
    path = tmp_path / "model.toml"
    path.write_text(TABLE_MODEL.replace("{file}", "t.csv"))
    line = refused(capsys, "critical", path, named="line 2: not a table of numbers (a field longer than 131072")
    assert "44444" not in line and "field larger than field limit" not in line


def test_an_si_bearing_integer_beyond_the_float_range_is_named(capsys, model):
    text = SI + '[[bearings]]\nx = 1.0\nmodel = "isotropic"\nk = 1' + "0" * 400 + "\n"
    refused(capsys, "critical", model(text), named="bearings[1] (model 'isotropic'): k = 1000")
    text = SI.replace("kyy = 1e6", "kyy = -1" + "0" * 400)
    refused(capsys, "critical", model(text), named="beyond the floating-point range")


def test_a_tls_scheduler_without_tls_settings_is_one_line_naming_the_option(capsys):
    pytest.importorskip("distributed")
    line = refused(capsys, "study", "lee2002", "--terms", "4", "--vary", "bearings[0].kyy=400,410", "--design", "grid",
                   "--scheduler", "tls://127.0.0.1:1", named="--scheduler tls://127.0.0.1:1: cannot connect")
    assert "TLS settings" in line
    refused(capsys, "study", "lee2002", "--terms", "4", "--vary", "bearings[0].kyy=400,410", "--design", "grid",
            "--scheduler", "bogus://x", named="--scheduler bogus://x: cannot connect")


def test_a_terminal_as_model_or_table_file_is_refused_at_once(capsys, tmp_path, monkeypatch):
    import os
    import pty

    master, slave = pty.openpty()
    try:
        name = os.ttyname(slave)
        refused(capsys, "critical", name, named="is not a regular file")
        monkeypatch.setenv("RITZEDU_FILE_ROOTS", os.path.dirname(name))
        path = tmp_path / "model.toml"
        path.write_text(TABLE_MODEL.replace("{file}", name))
        refused(capsys, "critical", path, named="is not a regular file")
    finally:
        os.close(master)
        os.close(slave)


def test_a_study_that_succeeds_writes_nothing_to_a_stderr_that_is_not_a_terminal(capsys, monkeypatch):
    from ritzedu.studies import executors

    monkeypatch.setattr(executors, "_in_kernel", lambda: False)
    code, out, err = run(capsys, "study", "lee2002", "--terms", "4", "--vary", "bearings[0].kyy=normal(407.4,20)",
                         "--samples", "30", "--seed", "1", "--max-speed", "10")
    assert code == 0 and err == "", err


# -- issue 22 (a): an SI model is told in SI, a dimensionless one never in SI --------------------------------
@pytest.mark.parametrize("change, named", [
    (("diameter = 0.05", "diameter = 5.0"), "shaft.diameter = 5.0 m: beyond the limit 2 m"),
    (("diameter = 0.05", "diameter = 1e-7"), "shaft.length = 1.0 m: beyond the limit"),
    (("poisson_ratio = 0.3", "poisson_ratio = 0.3\nexternal_damping = 1e30"),
     "shaft.external_damping = 1e+30 N s/m^2: beyond the limit"),
    (("poisson_ratio = 0.3", "poisson_ratio = 0.3\ninternal_damping = 1e3"), "shaft.internal_damping = 1000.0 s:"),
    (("kzz = 1e6\n", "kzz = 1e6\ncyy = 1e13\nczz = 1e13\n"), "bearings[0] has damping 1e+13 N s/m"),
])
def test_an_si_shaft_and_its_trust_check_are_told_in_si(capsys, model, change, named):
    line = refused(capsys, "critical", model(SI.replace(*change)), "--terms", "6", named=named)
    for word in ("kappa_prime =", "shaft.radius", "x/L", "dimensionless", "c = 5.093"):
        assert word not in line, (word, line)


STEPPED = (__import__("importlib.resources").resources.files("ritzedu.model") / "examples" / "stepped_rig.toml")


@pytest.mark.parametrize("change, named", [
    (("outer_diameter = 0.05      # m", "outer_diameter = 5.0"), "shaft.sections[0].outer_diameter = 5.0 m: beyond"),
    (("outer_diameter = 0.07\n", "outer_diameter = 50.0\n"), "shaft.sections[1].outer_diameter = 50.0 m: beyond"),
    (("outer_diameter = 0.05      # m", "outer_diameter = 1e-9"), "shaft.sections[0].outer_diameter (the reference"),
])
def test_a_stepped_si_shaft_is_told_in_the_diameters_written(capsys, model, change, named):
    line = refused(capsys, "critical", model(STEPPED.read_text().replace(*change, 1)), named=named)
    assert "outer[0]" not in line and "kappa_prime =" not in line


SI_WORDS = (" N/m", " N s/m", " kg", " m)", " m:", " m ", "rad/s", " Pa")
DIMENSIONLESS_WORDS = ("mass_ratio", "gyration", "kappa_prime =", "shaft.radius", "x/L", "the paper's bearings",
                       "dimensionless")


@settings(max_examples=30, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(si=st.booleans(), field=st.sampled_from(["a", "b", "c", "d", "e", "f"]),
       exponent=st.sampled_from([-300, -30, -9, 9, 15, 30, 300]), sign=st.sampled_from([1, -1]))
def test_messages_speak_the_units_the_model_was_written_in(capsys, tmp_path_factory, si, field, exponent, sign):
    """A random field of a rotor (several disks and bearings, cross-coupled and damped) set far out of
    range: an SI model's error is told in SI and names no dimensionless quantity; a dimensionless
    model's error has no SI unit in it."""
    scale = sign * 10.0 ** exponent
    if si:
        values = {"a": f"diameter = {0.05 * abs(scale)!r}", "b": f"kzy = {1e6 * scale!r}",
                  "c": f"cyy = {1e3 * abs(scale)!r}", "d": f"mass = {5.0 * scale!r}",
                  "e": f"external_damping = {abs(scale)!r}", "f": f"x = {0.5 * scale!r}"}
        pick = {k: (v if k == field else None) for k, v in values.items()}
        text = SI.replace("diameter = 0.05", pick["a"] or "diameter = 0.05")
        text = text.replace("poisson_ratio = 0.3", "poisson_ratio = 0.3\n" + (pick["e"] or ""))
        text += (f"kyz = 2e5\n{pick['b'] or 'kzy = -2e5'}\n{pick['c'] or 'cyy = 1e3'}\n"
                 '[[bearings]]\nx = 1.0\nmodel = "linear"\nkyy = 2e6\nkzz = 3e6\nczz = 50.0\n'
                 f"[[disks]]\n{pick['f'] or 'x = 0.5'}\n{pick['d'] or 'mass = 5.0'}\n"
                 "polar_inertia = 0.01\ntransverse_inertia = 0.005\n"
                 "[[disks]]\nx = 0.8\nmass = 3.0\npolar_inertia = 0.01\ntransverse_inertia = 0.005\n")
        forbidden = DIMENSIONLESS_WORDS
    else:
        values = {"a": f"radius = {0.025 * abs(scale)!r}", "b": f"kzy = {407.4 * scale!r}",
                  "c": f"cyy = {5.0 * abs(scale)!r}", "d": f"mass_ratio = {0.4775 * scale!r}",
                  "e": f"external_damping = {abs(scale)!r}", "f": f"x = {0.5 * scale!r}"}
        pick = {k: (v if k == field else None) for k, v in values.items()}
        text = LEE.format(shaft=pick["e"] or "", k="407.4").replace("radius = 0.02499", pick["a"] or "radius = 0.02499")
        text = text.replace("x = 1.0\nmass_ratio = 0.4775", f"{pick['f'] or 'x = 1.0'}\n{pick['d'] or 'mass_ratio = 0.4775'}")
        text += (f"kyz = 50.0\n{pick['b'] or 'kzy = -50.0'}\n{pick['c'] or 'cyy = 5.093'}\n"
                 "[[disks]]\nx = 0.3\nmass_ratio = 0.2\npolar_gyration = 0.05\ntransverse_gyration = 0.04\n")
        forbidden = SI_WORDS
    path = tmp_path_factory.mktemp("units") / "model.toml"
    path.write_text(text)
    code, out, err = run(capsys, "modal", path, "--terms", "4", "--speed", "0")
    assert code in (0, 2), err
    for word in forbidden if code == 2 else ():
        assert word not in err, (word, err)
    key, written = values[field].split(" = ")
    if code == 2 and si and f".{key} = " in err:  # the field is named with the value written, not a scaled one
        assert f".{key} = {written}" in err, err
