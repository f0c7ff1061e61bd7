"""Property-based fuzzing of the command line (issue 11, "Done when"): random malformed model
files (mutations of the example files: wrong types, missing keys, huge, negative and non-finite
numbers, odd strings, deep nesting, broken bytes) and random argument lists, run in-process through
``ritzedu.cli.main`` (and a few real subprocesses), must keep the contract:

* exit 0 or 2, or 1 only with "ritzedu: internal error: ...";
* stderr: lines that all start with "ritzedu: ", at most one of them not a warning, and exactly
  one line (the error) when the exit status is not 0; never a traceback;
* with exit 0, no numpy RuntimeWarning (overflow, invalid value) was raised on the way, and with
  --json stdout is strict JSON (no NaN or Infinity).

Bounded in time: small models (N <= 6), small sweeps, and a sweep budget of 300 speeds so that a
huge request is refused at once; the number of examples is capped.
"""

import copy
import json
import math
import subprocess
import sys
import tomllib
from importlib import resources

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ritzedu.cli import main

EXAMPLES = {p.name: tomllib.loads(p.read_text()) for p in (resources.files("ritzedu.model") / "examples").iterdir()
            if p.name.endswith(".toml")}
EXAMPLES["si.toml"] = {"units": "SI", "name": "si",
                       "shaft": {"length": 1.0, "diameter": 0.05, "youngs_modulus": 2.1e11, "density": 7800.0,
                                 "poisson_ratio": 0.3},
                       "disks": [{"x": 0.5, "mass": 5.0, "polar_inertia": 0.01, "transverse_inertia": 0.005}],
                       "bearings": [{"x": 0.0, "model": "linear", "kyy": 1e6, "kzz": 1e6}, {"x": 1.0, "model": "isotropic", "k": 1e6}]}

FUZZ = settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                        HealthCheck.function_scoped_fixture])


# -- a TOML writer for arbitrary data (every value inline, so any shape can be written) -------------
class Deep:
    """An array nested ``depth`` levels deep (written as text: no recursion in the writer)."""

    def __init__(self, depth):
        self.depth = depth


def toml_value(v):
    if isinstance(v, Deep):
        return "[" * v.depth + "]" * v.depth
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf") if math.isinf(v) else repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return "{" + ", ".join(f"{json.dumps(str(k))} = {toml_value(x)}" for k, x in v.items()) + "}"


def toml_text(data):
    return "".join(f"{json.dumps(str(k))} = {toml_value(v)}\n" for k, v in data.items())


def paths(data, prefix=()):
    """Every (path, value) in nested dicts and lists."""
    out = [(prefix, data)]
    if isinstance(data, dict):
        for k, v in data.items():
            out += paths(v, prefix + (k,))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            out += paths(v, prefix + (i,))
    return out


replacement = st.one_of(
    st.sampled_from([1e308, -1e308, 1e18, -1.0, 0.0, 1e-320, float("nan"), float("inf"), -float("inf"),
                     10**400, -(10**30), 2**63, True, "", "a\nb", "\x00", "x" * 5000, "lee2002", "linear",
                     "pinned", [], {}, [1, 2], {"a": 1}, [[1.0]], [{"x": 0.5}],
                     # issue 22: paths a model may not read (a tabulated bearing's file)
                     "/proc/self/environ", "/etc/passwd", "../../../etc/passwd", "/dev/zero", "/dev/stdin",
                     "tabulated"]),
    st.integers(2, 6000).map(Deep),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-10**6, 10**6),
    st.text(max_size=8),
)


@st.composite
def malformed_model(draw):
    name = draw(st.sampled_from(sorted(EXAMPLES)))
    data = json.loads(json.dumps(EXAMPLES[name]))  # a deep copy
    for _ in range(draw(st.integers(1, 3))):
        targets = paths(data)[1:]
        if not targets:
            break
        path, _ = draw(st.sampled_from(targets))
        parent = data
        for key in path[:-1]:
            parent = parent[key]
        action = draw(st.sampled_from(["replace", "replace", "replace", "delete", "add"]))
        if action == "delete":
            del parent[path[-1]]
        elif action == "add" and isinstance(parent, dict):
            parent[draw(st.sampled_from(["extra", "kyy", "name", "model", "file", "units", "x"]))] = \
                copy.deepcopy(draw(replacement))
        else:  # a copy: the sampled values are shared objects, never to be nested in themselves
            parent[path[-1]] = copy.deepcopy(draw(replacement))
    text = toml_text(data).encode("utf-8", "surrogatepass")
    damage = draw(st.sampled_from(["none", "none", "none", "truncate", "bom", "latin-1", "garbage"]))
    if damage == "truncate":
        text = text[: draw(st.integers(0, len(text)))]
    elif damage == "bom":
        text = b"\xef\xbb\xbf" + text
    elif damage == "latin-1":
        text = text + b"# caf\xe9\n"
    elif damage == "garbage":
        text = text + draw(st.binary(max_size=20))
    return text


COMMANDS = {
    "critical": [["--max-speed", "20"], ["--orders", "1,2"], ["--max-speed", "1e6"]],
    "campbell": [["--speeds", "0:20:5"], ["--speeds", "0:5:3", "--branches", "2"]],
    "modal": [["--speed", "3"], ["--speed", "0", "--modes", "3"]],
    "stability": [["--max-speed", "10", "--count", "11"]],
    "unbalance": [["--speeds", "0:10:5", "--at", "1"], ["--speeds", "1:5:3", "--at", "0.5", "--method", "modal"]],
}


SECRET = "sekrit-22-4711"  # in the environment of every fuzzed run: it must never be echoed


def check_contract(code, out, err, argv):
    assert "Traceback" not in err, err
    assert SECRET not in err and SECRET not in out, err
    lines = err.splitlines()
    assert all(line.startswith("ritzedu: ") for line in lines), err
    assert len([ln for ln in lines if not ln.startswith("ritzedu: warning: ")]) <= 1, err
    if code == 0:
        # numerical trouble (overflow, NaN) in an answer given with exit 0 is a silently wrong answer
        assert "RuntimeWarning" not in err, err
        if "--json" in argv:
            json.loads(out, parse_constant=lambda c: pytest.fail(f"not strict JSON: {c}"))
    elif code == 2:
        assert len(lines) == 1 and lines[0].startswith("ritzedu: error: "), err
    else:
        assert code == 1 and len(lines) == 1 and lines[0].startswith("ritzedu: internal error: "), (code, err)


def run_main(capsys, argv):
    code = main(argv)
    out, err = capsys.readouterr()
    check_contract(code, out, err, argv)
    return code, out, err


@pytest.fixture(autouse=True)
def small_budget(monkeypatch):
    monkeypatch.setenv("RITZEDU_SPEEDS_LIMIT", "300")
    monkeypatch.setenv("RITZEDU_FUZZ_SECRET", SECRET)


@FUZZ
@given(text=malformed_model(), command=st.sampled_from(sorted(COMMANDS)), data=st.data())
def test_malformed_model_files_keep_the_contract(tmp_path, capsys, text, command, data):
    path = tmp_path / "model.toml"
    path.write_bytes(text)
    options = data.draw(st.sampled_from(COMMANDS[command]))
    json_flag = data.draw(st.sampled_from([[], ["--json"]]))
    run_main(capsys, [command, str(path), "--terms", "4", *options, *json_flag])


ARGUMENTS = st.sampled_from([
    "lee2002", "crosscoupled", "nope", "", "-", "--json", "--terms", "0", "-1", "3", "6", "1e9", "abc",
    "--basis", "legendre", "piecewise-legendre", "nope", "--speeds", "0:5:3", "5:0:3", "0:1e300:5", "a:b:c",
    "0:5:1", "0:5:10000000", "0:5", "0:1e300", "1e300:1e301", "--speed", "nan", "inf", "1e300", "2", "--max-speed", "1e6", "--modes",
    "--branches", "--count", "--at", "1.5", "0.5", "--plot", "/nonexistent/x.png", "--orders", "0", "1,2", "x",
    "--method", "modal", "--eccentricity", "--scale-damping", "--estimate", "--max-memory",
    "1K", "--max-speeds", "--help", "--version", "\x00", "é",
    # issue 22
    "1e8", "1e300", "5e-324", "1e308", "0.5", "0.1:45", "--max-work", "1e7",
])


@FUZZ
@given(command=st.sampled_from(sorted(COMMANDS) + ["bases", "bearings", "nope"]),
       args=st.lists(ARGUMENTS, max_size=7))
def test_random_argument_lists_keep_the_contract(capsys, command, args):
    argv = [command, *args]
    if "--terms" not in argv:
        argv += ["--terms", "4"]  # small models: bounded time
    if any(a in argv for a in ("--help", "--version")):
        argv = [a for a in argv if a not in ("--help", "--version")]
    run_main(capsys, argv)


@pytest.mark.parametrize("text", [
    b'name = "x"\n[shaft]\nkappa_prime = ' + b"9" * 400 + b"\nradius = 0.02\n",
    b"x = " + b"[" * 5000 + b"]" * 5000 + b"\n",
    b'name = "caf\xe9"\n',
    b'[shaft]\nkappa_prime = 2738.0\nradius = 0.02\nexternal_damping = 1e308\n',
])
def test_real_processes_keep_the_contract(tmp_path, text):
    path = tmp_path / "model.toml"
    path.write_bytes(text)
    argv = ["critical", str(path), "--json"]
    p = subprocess.run([sys.executable, "-m", "ritzedu", *argv], capture_output=True, text=True, timeout=120)
    check_contract(p.returncode, p.stdout, p.stderr, argv)
    assert p.returncode == 2


# -- issue 22: every root of a sampled function is bracketed, exact zeros on the grid included ------------
@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from([-2.0, -1.0, 0.0, 0.0, 1.0, 2.0]), min_size=2, max_size=30))
def test_sign_brackets_find_every_crossing_of_a_sampled_function(values):
    from ritzedu.analysis.crossing import sign_brackets

    g = np.array(values)
    nonzero = np.flatnonzero(g)
    expected = sum(g[i] * g[j] < 0 for i, j in zip(nonzero[:-1], nonzero[1:]))
    found = sign_brackets(g)
    assert len(found) == expected
    for i, j in found:
        assert i < j and g[i] * g[j] < 0 and not np.any(g[i + 1:j])


# -- issue 22: hostile table files, study and converge options --------------------------------------------
HOSTILE_FILES = ["/proc/self/environ", "/etc/passwd", "/dev/zero", "/dev/stdin", "../secret.csv", "sub/../../secret.csv",
                 "link.csv", "secret-link.csv", "table.csv", "", "\x00", "x" * 5000, "sub", "missing.csv"]
TABLE_TEXTS = st.one_of(
    st.sampled_from(["speed,kyy,kzz\n0,407.4,651.9\n50,420,660\n", f"{SECRET},kyy\n1,2\n", f"speed,kyy,kzz\n0,1,{SECRET}\n",
                     "speed,kyy\n0,1\n", "", "\xef\xbb\xbfspeed,kyy,kzz\n0,1,2\n", "speed,kyy,kzz\n0,1,2,3\n",
                     # issue 20 item 8: a field beyond csv's field limit (131072 characters), a NUL byte
                     "speed,kyy,kzz\n0," + "4" * 140000 + ",1\n", "speed,kyy,kzz\n0,1\x00,2\n"]),
    st.text(max_size=40).map(lambda t: "speed,kyy,kzz\n" + t),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                   HealthCheck.function_scoped_fixture])
@given(file=st.sampled_from(HOSTILE_FILES), table=TABLE_TEXTS)
def test_hostile_table_files_keep_the_contract_and_are_never_echoed(tmp_path_factory, capsys, file, table):
    root = tmp_path_factory.mktemp("hostile")
    (root / "secret.csv").write_text(f"{SECRET}\n")
    folder = root / "models"
    (folder / "sub").mkdir(parents=True)
    (folder / "table.csv").write_text(table)
    (folder / "link.csv").symlink_to(folder / "table.csv")
    (folder / "secret-link.csv").symlink_to(root / "secret.csv")
    model = folder / "model.toml"
    model.write_text('[shaft]\nkappa_prime = 2738.0\nradius = 0.02499\n[[disks]]\nx = 1.0\nmass_ratio = 0.4775\n'
                     '[[bearings]]\nx = 0.0\nmodel = "linear"\nkyy = 407.4\nkzz = 651.9\n'
                     f'[[bearings]]\nx = 0.5\nmodel = "tabulated"\nfile = {json.dumps(file)}\noutside = "hold"\n')
    code, out, err = run_main(capsys, ["critical", str(model), "--terms", "4", "--max-speed", "20"])
    assert code in (0, 2)
    if file not in ("table.csv", "link.csv"):
        assert code == 2


STUDY_ARGUMENTS = st.sampled_from([
    "--samples", "1", "2", "0", "-1", "999999999", "--seed", "-1", "1.5", "abc", "--workers", "24", "--scheduler",
    "", "--csv", "/", "/nonexistent/x.csv", "--design", "grid", "latin-hypercube", "--analysis", "unbalance",
    "stability", "--vary", "bearings[0].kyy=400,410", "bearings[00].kyy=100", "bearings[*].kyy=5", "x=1",
    "bearings[9].kyy=1", "--max-speed", "5", "nan",
    "tls://127.0.0.1:1", "bogus://x",  # issue 20 item 8: --scheduler tls:// without TLS settings
])


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                   HealthCheck.function_scoped_fixture])
@given(args=st.lists(STUDY_ARGUMENTS, max_size=8))
def test_random_study_arguments_keep_the_contract(capsys, args):
    argv = ["study", "lee2002", "--terms", "4", "--max-speed", "5", "--vary", "bearings[1].kzz=650,660", *args]
    if "--samples" not in argv or argv.index("--samples") == len(argv) - 1:
        argv += ["--samples", "2"]
    code, out, err = run_main(capsys, argv)
    assert code in (0, 2)


CONVERGE_ARGUMENTS = st.sampled_from([
    "--terms", "4:6", "1:999999999", "4:400", "6:4", "--fem", "", "5", "10,5", "10000000", "0,5", "--reference", "",
    "legendre:8", "--count", "11", "--max-speed", "5", "--plot", "/", "--basis", "legendre",
])


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                   HealthCheck.function_scoped_fixture])
@given(args=st.lists(CONVERGE_ARGUMENTS, max_size=6))
def test_random_converge_arguments_keep_the_contract(capsys, args):
    argv = ["converge", "lee2002", "--terms", "4:5", "--count", "11", "--max-speed", "5", *args]
    code, out, err = run_main(capsys, argv)
    assert code in (0, 2)
