"""Install tiny real distributions into a folder: a module and a ``NAME-VERSION.dist-info``.

This is what pip leaves behind (``METADATA`` and ``entry_points.txt``), so
``importlib.metadata`` -- and ritzedu's registry -- find the entry points of a
process whose ``sys.path`` holds the folder (``PYTHONPATH``).
"""

import os
import re
import subprocess
import sys
from pathlib import Path


def install(site, distribution, entry_points, modules):
    """Write ``modules`` (``{name: source}``) and the dist-info of ``distribution`` into ``site``.

    ``entry_points`` is ``{group: {name: "module:attr"}}``.
    """
    site = Path(site)
    site.mkdir(parents=True, exist_ok=True)
    for module, text in modules.items():
        (site / f"{module}.py").write_text(text)
    info = site / f"{re.sub(r'[-_.]+', '_', distribution)}-0.1.dist-info"
    info.mkdir(exist_ok=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {distribution}\nVersion: 0.1\n")
    lines = []
    for group, eps in entry_points.items():
        lines += [f"[{group}]"] + [f"{name} = {value}" for name, value in eps.items()] + [""]
    (info / "entry_points.txt").write_text("\n".join(lines))
    return site


def environment(site):
    """``os.environ`` with ``site`` first on PYTHONPATH and single-threaded BLAS."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(site)] + [p for p in [env.get("PYTHONPATH")] if p])
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    return env


def run(env, *args, cwd=None):
    """``python *args`` in a subprocess: ``(returncode, stdout, stderr)``."""
    proc = subprocess.run([sys.executable, *args], capture_output=True, text=True, env=env, cwd=cwd,
                          timeout=300)
    return proc.returncode, proc.stdout, proc.stderr
