"""The plugin guide's packaging snippets install and work as written (docs/plugins.md).

The guide shows a bearing plugin's files as code blocks whose first line is ``# file: PATH``: the module
``my_package/bearing.py`` (an executed cell of the page), ``my_package/__init__.py``, ``pyproject.toml``,
the plugin's ``tests/test_contract.py`` and a model file ``rotor.toml``. This test takes them from the page
exactly as written, puts them in a temporary folder, installs that with
``pip install --no-deps --no-build-isolation --target SITE`` (as tests/test_plugin_journal.py installs the
example plugin) and, in a subprocess with ``PYTHONPATH=SITE``, runs the guide's commands: ``ritzedu
bearings`` lists the model with its distribution and entry point, the plugin's contract suite passes, and
``ritzedu stability rotor.toml`` finds the onset of whirl that the guide's in-page run (the class
registered for the session) finds; its whirl is at half the spin speed, where the tangential bearing force
``(q - c omega) r = c (Omega/2 - omega) r`` of this model changes sign (docs/theory/stability.md).
"""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from plugin_dists import environment, run

ROOT = Path(__file__).resolve().parent.parent
GUIDE = ROOT / "docs" / "plugins.md"
#: a fenced block of the guide (``` or ```{code-cell} with a language) and its text
FENCE = re.compile(r"^```(?:\{code-cell\}\s*)?(\w+)\n(.*?)^```\s*$", re.S | re.M)
FILE = re.compile(r"#\s*file:\s*(\S+)\n")


def guide_files(text: str) -> dict[str, str]:
    """``{path: text}`` of every fenced block whose first line is ``# file: PATH``."""
    files = {}
    for _, body in FENCE.findall(text):
        head = FILE.match(body)
        if head:
            assert head[1] not in files, f"docs/plugins.md gives {head[1]} twice"
            files[head[1]] = body
    return files


def test_guide_files_are_found():
    text = "```{code-cell} python\n# file: a/b.py\nx = 1\n```\n\n```toml\n[x]\n```\n\n```toml\n# file: p.toml\ny = 2\n```\n"
    assert guide_files(text) == {"a/b.py": "# file: a/b.py\nx = 1\n", "p.toml": "# file: p.toml\ny = 2\n"}


def test_the_guides_pyproject_declares_its_build_and_version():
    """pip would build a pyproject without [build-system] by the legacy setuptools path, silently; a
    standard build front end (``python -m build``, ``pip`` with isolation) needs the table."""
    import tomllib

    project = tomllib.loads(guide_files(GUIDE.read_text(encoding="utf-8"))["pyproject.toml"])
    assert project["build-system"]["build-backend"] and project["build-system"]["requires"]
    assert {"name", "version", "dependencies"} <= set(project["project"])
    assert "ritzedu" in project["project"]["dependencies"]


@pytest.fixture(scope="module")
def plugin(tmp_path_factory):
    files = guide_files(GUIDE.read_text(encoding="utf-8"))
    assert {"pyproject.toml", "my_package/__init__.py", "my_package/bearing.py", "tests/test_contract.py",
            "rotor.toml"} <= set(files), sorted(files)
    source = tmp_path_factory.mktemp("src") / "my-ritzedu-bearing"
    for path, text in files.items():
        (source / path).parent.mkdir(parents=True, exist_ok=True)
        (source / path).write_text(text, encoding="utf-8")
    site = tmp_path_factory.mktemp("site")
    proc = subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-build-isolation",
                           "--target", str(site), str(source)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"the guide's package does not install as written:\n{proc.stderr[-3000:]}"
    return source, files, environment(site)


def _ritzedu(env, *args, cwd=None):
    code, out, err = run(env, "-m", "ritzedu", *args, cwd=cwd)
    assert code == 0, err
    return out


@pytest.mark.slow
def test_the_installed_plugin_is_listed_with_its_distribution(plugin):
    source, files, env = plugin
    entry = re.search(r'^film-like\s*=\s*"([^"]+)"', files["pyproject.toml"], re.M)[1]
    rows = {r["name"]: r for r in json.loads(_ritzedu(env, "bearings", "--json"))}
    row = rows["film-like"]
    assert row["status"] == "ok", row
    assert row["distribution"].replace("_", "-").lower() == "my-ritzedu-bearing"
    assert row["target"] == entry == "my_package:FilmLike"


@pytest.mark.slow
def test_the_plugins_contract_suite_passes(plugin):
    source, _, env = plugin
    code, out, err = run(env, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests", cwd=source)
    assert code == 0 and "passed" in out, out + err


@pytest.mark.slow
def test_the_model_file_runs_with_the_installed_plugin_as_in_the_session(plugin):
    import ritzedu as rz
    from ritzedu import registry

    source, files, env = plugin
    out = json.loads(_ritzedu(env, "stability", "rotor.toml", "--max-speed", "20", "--terms", "8", "--json",
                              cwd=source))
    assert out["whirl"] == "forward" and out["onset_speed"] is not None
    assert abs(out["whirl_frequency_ratio"] - 0.5) < 1e-3  # half-frequency whirl (see the module docstring)
    # the same class registered for this session (as the guide's cells do) gives the same onset
    namespace = {}
    exec(compile(files["my_package/bearing.py"], "my_package/bearing.py", "exec"), namespace)
    with registry.registered("bearings", "film-like", namespace["FilmLike"]):
        session = rz.stability(rz.load(source / "rotor.toml"), max_speed=20.0, terms=8)
    assert session.onset_speed == pytest.approx(out["onset_speed"], rel=1e-9)
    # and the overridden validate speaks for the model file, through the CLI
    bad = source / "bad.toml"
    bad.write_text(files["rotor.toml"].replace("k = 100.0\nc = 1.0", "k = 0.0\nc = 0.0", 1), encoding="utf-8")
    code, _, err = run(env, "-m", "ritzedu", "stability", str(bad), "--json")
    assert code == 2 and "k = 0 and c = 0" in err and "Traceback" not in err, err
