"""A user's files (issue 20, item 7): a command never writes over one of its own inputs, and every
file ritzedu writes is written atomically, so that a write that fails part-way (a full disk, a
file-size limit) leaves the previous file exactly as it was and no temporary file behind.

The failing write is real: the subprocess runs under a file-size limit (``RLIMIT_FSIZE``, as
``prlimit --fsize`` sets it, with SIGXFSZ ignored so the write fails with EFBIG instead of
killing the process) smaller than the new file but larger than the old one.
"""

import os
import resource
import signal
import subprocess
import sys
from importlib import resources

import pytest

import ritzedu as rz
from ritzedu import _files
from ritzedu.cli import main
from ritzedu.errors import OutputError

LEE = (resources.files("ritzedu.model") / "examples" / "lee2002.toml").read_text()
TABLE_MODEL = LEE.split("[[bearings]]")[0] + """[[bearings]]
x = 0.0
model = "tabulated"
file = "{table}"

[[bearings]]
x = 0.5
model = "linear"
kyy = 407.4
kzz = 651.9
"""


def _one_error(capsys, *words):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("ritzedu: error: "), err
    for word in words:
        assert word in err[0], (word, err[0])
    return err[0]


@pytest.mark.parametrize("argv, option", [
    (["study", "{m}", "--vary", "bearings[0].kyy=400,410", "--design", "grid", "--csv", "{o}"], "--csv"),
    (["campbell", "{m}", "--speeds", "0:5:3", "--terms", "4", "--plot", "{o}"], "--plot"),
    (["converge", "{m}", "--terms", "4:5", "--plot", "{o}"], "--plot"),
])
def test_an_output_that_is_the_model_file_is_refused_before_any_work(tmp_path, capsys, monkeypatch, argv, option):
    # the examples: `study m.toml --csv m.toml`, `campbell m.svg --plot m.svg`
    name = "m.toml" if option == "--csv" else "m.svg"
    model = tmp_path / name
    model.write_text(LEE)
    monkeypatch.chdir(tmp_path)
    calls = []
    monkeypatch.setattr("ritzedu.assembly.assemble", lambda *a, **k: calls.append(a))  # no work may start
    for out in (name, "./" + name, str(model)):  # the same file, however it is spelt
        code = main([a.format(m=name, o=out) for a in argv])
        assert code == 2 and not calls
        _one_error(capsys, option, "MODEL", name)
        assert model.read_text() == LEE


def test_an_output_over_a_table_file_the_model_reads_is_refused(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    table = "speed,kyy,kzz\n0,400,600\n100,400,600\n"
    (tmp_path / "t.csv").write_text(table)
    (tmp_path / "t.png").write_text(table)
    (tmp_path / "m.toml").write_text(TABLE_MODEL.format(table="t.csv"))
    (tmp_path / "p.toml").write_text(TABLE_MODEL.format(table="t.png"))
    for argv, option in ((["study", "m.toml", "--vary", "bearings[1].kyy=400,410", "--design", "grid",
                           "--csv", "t.csv"], "--csv"),
                         (["campbell", "p.toml", "--speeds", "0:5:3", "--terms", "4", "--plot", "t.png"], "--plot"),
                         (["converge", "p.toml", "--terms", "4:5", "--plot", "t.png"], "--plot")):
        assert main(argv) == 2
        _one_error(capsys, option, argv[-1], "reads")
    assert (tmp_path / "t.csv").read_text() == table and (tmp_path / "t.png").read_text() == table


def test_convert_refuses_to_write_over_its_source(tmp_path, capsys):
    source = tmp_path / "r.toml"
    source.write_text("ross_version = '1'\n")
    assert main(["convert", str(source), "-o", str(source)]) == 2
    _one_error(capsys, "-o", "FILE")
    assert source.read_text() == "ross_version = '1'\n"


def _limited(size):
    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))
    return limit


OLD = "the user's previous file\n" * 30  # 750 bytes: under the limit; every new file is over it


@pytest.mark.skipif(not hasattr(resource, "RLIMIT_FSIZE"), reason="needs RLIMIT_FSIZE")
@pytest.mark.parametrize("name, argv", [
    ("out.csv", ["study", "lee2002", "--terms", "4", "--vary", "bearings[0].kyy=400,401,402,403,404,405,406,407,408,409,410,411",
                 "--design", "grid", "--csv", "out.csv"]),
    ("out.svg", ["campbell", "lee2002", "--terms", "4", "--speeds", "0:5:3", "--plot", "out.svg"]),
    pytest.param("out.png", ["demo", "--out", "out.png"], marks=pytest.mark.slow),  # 200 speeds at N = 10
])
def test_a_write_that_fails_part_way_leaves_the_previous_file_intact(tmp_path, name, argv):
    target = tmp_path / name
    target.write_text(OLD)
    env = dict(os.environ, PYTHONPATH=os.getcwd() + os.pathsep + os.environ.get("PYTHONPATH", ""))
    run = subprocess.run([sys.executable, "-m", "ritzedu", *argv], cwd=tmp_path, capture_output=True, text=True,
                         preexec_fn=_limited(800), env=env, timeout=120)
    assert run.returncode == 2, run.stderr
    err = run.stderr.strip().splitlines()
    assert len(err) == 1 and "File too large" in err[0] and "previous file is unchanged" in err[0], err
    assert target.read_text() == OLD
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]  # no temporary file left behind


@pytest.mark.skipif(not hasattr(resource, "RLIMIT_FSIZE"), reason="needs RLIMIT_FSIZE")
def test_python_save_under_a_file_size_limit_keeps_the_old_model_file(tmp_path):
    target = tmp_path / "m.toml"
    target.write_text(OLD[:100])
    code = ("import ritzedu as rz, sys\n"
            "try:\n    rz.save(rz.load('lee2002'), sys.argv[1])\n"
            "except rz.errors.ModelFileError as exc:\n    print(exc); sys.exit(3)\n")
    env = dict(os.environ, PYTHONPATH=os.getcwd() + os.pathsep + os.environ.get("PYTHONPATH", ""))
    run = subprocess.run([sys.executable, "-c", code, str(target)], capture_output=True, text=True,
                         preexec_fn=_limited(200), env=env, timeout=60)
    assert run.returncode == 3, run.stderr
    assert "File too large" in run.stdout and target.read_text() == OLD[:100]
    assert [p.name for p in tmp_path.iterdir()] == ["m.toml"]


def test_writing_replaces_only_when_complete_and_cleans_up(tmp_path):
    target = tmp_path / "f.txt"
    target.write_text("old")
    os.chmod(target, 0o640)
    with pytest.raises(RuntimeError):
        with _files.writing(target, "f") as tmp:
            with open(tmp, "w") as handle:
                handle.write("half")
            raise RuntimeError("interrupted")
    assert target.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["f.txt"]
    _files.write_text(target, "new", "f")
    assert target.read_text() == "new" and os.stat(target).st_mode & 0o777 == 0o640  # permissions kept
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    _files.write_text(link, "via link", "f")
    assert link.is_symlink() and target.read_text() == "via link"
    with pytest.raises(OutputError, match="no-such-folder"):
        _files.write_text(tmp_path / "no-such-folder" / "x.txt", "x", "f")


def test_study_to_csv_is_atomic_and_refuses_bad_paths(tmp_path):
    result = rz.study(rz.assemble(rz.load("lee2002"), "free-free-eb", 4), {"bearings[0].kyy": [400.0, 410.0]},
                      design="grid", max_speed=10.0, executor="serial", progress=False)
    out = result.to_csv(tmp_path / "rows.csv")
    assert (tmp_path / "rows.csv").read_text().startswith("sample,bearings[0].kyy,")
    assert out == tmp_path / "rows.csv"
    with pytest.raises(ValueError, match="path = None"):
        result.to_csv(None)


# -- issue 22 (c): the safe read is public, for plugins that read their own files ---------------------------
def test_plugins_read_model_files_through_the_public_safe_reader(tmp_path, monkeypatch):
    import time

    from ritzedu.bearings import read_model_file
    from ritzedu.errors import ModelFileError

    folder = tmp_path / "model"
    folder.mkdir()
    (folder / "map.csv").write_text("speed,k\n0,1\n")
    (tmp_path / "secret.txt").write_text("sekrit-4711\n")
    os.mkfifo(folder / "pipe.csv")
    (folder / "big.csv").write_bytes(b"0" * 2000)
    monkeypatch.delenv(_files.ROOTS_VARIABLE, raising=False)
    with _files.reading_from(folder):  # as while a model file in ``folder`` loads
        assert read_model_file("map.csv", "bearings[0] (model 'map'): file") == b"speed,k\n0,1\n"
        for path, named in (("../secret.txt", "outside the model's folder"), (str(tmp_path / "secret.txt"), "outside"),
                            ("pipe.csv", "is not a regular file"), ("big.csv", "beyond the limit of 1000 bytes"),
                            ("missing.csv", "does not exist"), ("", "expected the path of a file")):
            start = time.perf_counter()
            with pytest.raises(ModelFileError, match=named) as info:
                read_model_file(path, "bearings[0] (model 'map'): file", limit=1000)
            assert time.perf_counter() - start < 5 and "sekrit" not in str(info.value)
            assert "bearings[0] (model 'map'): file" in str(info.value)


def test_a_stream_as_output_is_written_directly(capsys, tmp_path):
    # /dev/null (and /dev/stdout, a FIFO) is not a file to keep: no temporary file next to it
    assert main(["study", "lee2002", "--terms", "4", "--vary", "bearings[0].kyy=400,410", "--design", "grid",
                 "--max-speed", "5", "--csv", os.devnull]) == 0
    assert capsys.readouterr().err == ""
    assert not [p for p in os.listdir(os.path.dirname(os.devnull)) if p.startswith(".null.")]


from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@pytest.mark.slow
@settings(max_examples=10, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(command=st.sampled_from(["study", "campbell", "converge"]),
       target=st.sampled_from(["model", "./model", "absolute model", "table", "other", "new"]))
def test_no_command_ever_changes_a_file_it_reads(tmp_path_factory, capsys, monkeypatch, command, target):
    """Whatever output file a command is given, the files it reads (the model, a bearing's table)
    are left byte for byte as they were; an output over one of them is one error line (exit 2);
    any other output file is replaced whole."""
    folder = tmp_path_factory.mktemp("outputs")
    monkeypatch.chdir(folder)
    ext = ".csv" if command == "study" else ".png"
    table = "speed,kyy,kzz\n0,400,600\n100,400,600\n"
    files = {"model" + ext: TABLE_MODEL.format(table="table" + ext), "table" + ext: table, "other" + ext: OLD}
    for name, text in files.items():
        (folder / name).write_text(text)
    out = {"model": "model" + ext, "./model": "./model" + ext, "absolute model": str(folder / ("model" + ext)),
           "table": "table" + ext, "other": "other" + ext, "new": "new" + ext}[target]
    argv = {"study": ["study", "model.csv", "--terms", "4", "--vary", "bearings[1].kyy=400,410", "--design", "grid",
                      "--max-speed", "5", "--csv", out],
            "campbell": ["campbell", "model.png", "--terms", "4", "--speeds", "0:5:3", "--plot", out],
            "converge": ["converge", "model.png", "--terms", "4:5", "--count", "11", "--max-speed", "5", "--plot", out]}
    code = main(argv[command])
    err = capsys.readouterr().err.strip().splitlines()
    inputs = {"model" + ext, "table" + ext}
    for name in inputs:
        assert (folder / name).read_text() == files[name]
    if target in ("model", "./model", "absolute model", "table"):
        assert code == 2 and len(err) == 1 and err[0].startswith("ritzedu: error: "), err
    else:
        assert code == 0, err
        assert (folder / out).read_bytes() != OLD.encode()
    assert not [p for p in os.listdir(folder) if p.endswith(".tmp")]
