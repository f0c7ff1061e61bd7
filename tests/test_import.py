"""``import ritzedu`` stays light."""

import subprocess
import sys


def test_import_loads_neither_matplotlib_nor_ipywidgets():
    code = ("import sys, ritzedu; heavy = [m for m in ('matplotlib', 'ipywidgets', 'scipy') if m in sys.modules];"
            "print(','.join(heavy))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == ""


def test_public_names_resolve_lazily():
    code = ("import sys, ritzedu as rz; rz.load; assert 'matplotlib' not in sys.modules;"
            "rz.campbell; assert 'matplotlib' not in sys.modules; print(sorted(rz.__all__)[:3])")
    subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)
