"""Write the lesson notebooks from their sources in this folder (lessonNN.py).

Usage: ``python lessons/tools/make_lessons.py`` (needs nbformat). The
notebooks are written without outputs or execution counts; edit the sources,
not the notebooks, and re-run this script.
"""

import importlib
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from nbbuild import notebook, write  # noqa: E402


def main(names=None):
    sources = sorted(p.stem for p in HERE.glob("lesson[0-9][0-9].py"))
    for name in names or sources:
        module = importlib.import_module(name)
        path = HERE.parent / module.FILENAME
        write(notebook(module.CELLS), path)
        print("wrote", path.relative_to(HERE.parent.parent))


if __name__ == "__main__":
    main(sys.argv[1:])
