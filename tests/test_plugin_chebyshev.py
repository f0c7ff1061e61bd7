"""The example plugin in plugins/ritzedu-chebyshev, installed like a third-party distribution.

It is installed into a temporary folder with pip and used from *another* Python
process whose PYTHONPATH holds that folder: an install made inside the running
test process would not be importable here (its entry points were listed
before it existed). The subprocess shows ``ritzedu bases`` listing the family
with its distribution, an assembly + critical-speed run using it end to end,
and the plugin's own test suite (ritzedu.testing's contract tests) passing.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PLUGIN = ROOT / "plugins" / "ritzedu-chebyshev"


def _pip_install(target):
    cmd = [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-build-isolation",
           "--target", str(target), str(PLUGIN)]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        # an old setuptools without the `wheel` package cannot build in place: build isolated
        cmd.remove("--no-build-isolation")
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        pytest.fail(f"pip could not install {PLUGIN}:\n{done.stdout}\n{done.stderr}")


@pytest.fixture(scope="module")
def plugin_env(tmp_path_factory):
    target = tmp_path_factory.mktemp("site")
    _pip_install(target)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(target), str(ROOT), env.get("PYTHONPATH", "")])
    env.setdefault("OMP_NUM_THREADS", "1")
    return env


def _run(args, env, cwd=None):
    done = subprocess.run([sys.executable] + args, env=env, capture_output=True, text=True, timeout=300,
                          cwd=cwd or ROOT)
    assert done.returncode == 0, f"{args} failed:\n{done.stdout}\n{done.stderr}"
    return done.stdout


def test_ritzedu_bases_lists_the_plugin_with_its_distribution(plugin_env):
    rows = json.loads(_run(["-m", "ritzedu", "bases", "--json"], plugin_env))
    by_name = {r["name"]: r for r in rows}
    assert by_name["chebyshev"]["distribution"] == "ritzedu-chebyshev"
    assert by_name["chebyshev"]["status"] == "ok"
    assert by_name["legendre"]["distribution"] == "ritzedu"  # the built-ins are still there


SCRIPT = r"""
import json, numpy as np, ritzedu as rz
from ritzedu.registry import bases
rotor = rz.load("lee2002")
cheb = rz.assemble(rotor, "chebyshev", 10)
ref = rz.assemble(rotor, "legendre", 10)
out = {"entry": bases.entry("chebyshev").distribution, "label": cheb.label,
       "cheb": [c.speed for c in rz.campbell(cheb, max_speed=45, count=31).critical_speeds()],
       "leg": [c.speed for c in rz.campbell(ref, max_speed=45, count=31).critical_speeds()]}
print(json.dumps(out))
"""


def test_assembly_and_critical_speeds_use_the_plugin(plugin_env):
    out = json.loads(_run(["-c", SCRIPT], plugin_env).strip().splitlines()[-1])
    assert out["entry"] == "ritzedu-chebyshev"
    assert "chebyshev" in out["label"]
    # Chebyshev and Legendre polynomials of degree < 10 span the same space on free ends,
    # so the Ritz models are the same: an independent check that the plugin is wired right
    assert len(out["cheb"]) == len(out["leg"]) == 6
    assert out["cheb"] == pytest.approx(out["leg"], rel=1e-8)


def test_plugin_own_contract_suite_passes(plugin_env):
    out = _run(["-m", "pytest", "-q", "-p", "no:cacheprovider", str(PLUGIN / "tests")], plugin_env,
               cwd=PLUGIN.parent)
    assert "passed" in out and "failed" not in out
