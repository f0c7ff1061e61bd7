"""Write the lesson notebooks from their sources ``lessons/src/NN_slug.py``.

Usage::

    python lessons/tools/build.py                    # lessons/NN_slug.ipynb (the stored set)
    python lessons/tools/build.py --student OUT      # OUT/NN_slug.ipynb, solutions removed
    python lessons/tools/build.py --instructor OUT   # OUT/NN_slug.ipynb, solutions in place of starters
    python lessons/tools/build.py --check            # exit 1 if a stored notebook is stale

The source format is described in ``lessons/src/README.md``. Every notebook is written without
outputs or execution counts, with numbered cell ids and one fixed kernelspec, so a build is
byte-for-byte reproducible; ``tests/test_lessons_build.py`` asserts that the stored notebooks equal
what the sources generate. Three sets come from one source:

* ``stored`` (``lessons/``): each solution is a collapsed ``<details>`` markdown cell after its
  check, never executed by "Run all";
* ``student``: solution cells removed, starters and checks kept;
* ``instructor``: each starter cell replaced by its solution as live code, so "Run all" shows every
  check accepting the model answer.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import jupytext
import nbformat

LESSONS = Path(__file__).resolve().parent.parent
SOURCES = LESSONS / "src"
KERNEL = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
STARTER, CHECK, SOLUTION = "exercise-starter", "exercise-check", "exercise-solution"
MODES = ("stored", "student", "instructor")


def sources() -> list[Path]:
    """Every lesson source, in lesson order (lesson 12 from the studies helper included)."""
    return sorted(SOURCES.glob("[0-9][0-9]_*.py"))


def _tags(cell) -> list[str]:
    return list(cell.metadata.get("tags", []))


def _clean(cell):
    """A cell with only its source and tags: no jupytext or editor metadata survives."""
    tags = _tags(cell)
    if cell.cell_type == "markdown":
        new = nbformat.v4.new_markdown_cell(cell.source)
    else:
        new = nbformat.v4.new_code_cell(cell.source)
    if tags:
        new.metadata["tags"] = tags
    return new


def _collapsed(solution):
    text = ("<details><summary>Solution (click to open)</summary>\n\n```python\n"
            + solution.source + "\n```\n\n</details>")
    cell = nbformat.v4.new_markdown_cell(text)
    cell.metadata["tags"] = [SOLUTION]
    return cell


def _exercises(cells):
    """Check the exercise rhythm: starter, check, solution, in that order, as code cells."""
    for i, cell in enumerate(cells):
        if STARTER in _tags(cell):
            kinds = [(_tags(c) or [""])[0] for c in cells[i:i + 3]]
            if kinds != [STARTER, CHECK, SOLUTION] or any(c.cell_type != "code" for c in cells[i:i + 3]):
                raise ValueError(f"exercise at cell {i}: expected code cells tagged {STARTER}, {CHECK}, "
                                 f"{SOLUTION} in that order, found {kinds}")


def build(source: Path, mode: str = "stored") -> nbformat.NotebookNode:
    """The notebook of one lesson source in one of ``MODES``."""
    if mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}, not {mode!r}")
    cells = [_clean(c) for c in jupytext.read(source, fmt="py:percent").cells]
    _exercises(cells)
    out = []
    for i, cell in enumerate(cells):
        tags = _tags(cell)
        if SOLUTION in tags:
            if mode == "stored":
                out.append(_collapsed(cell))
            continue
        if STARTER in tags and mode == "instructor":
            solution = cells[i + 2]
            cell = nbformat.v4.new_code_cell(solution.source)
            cell.metadata["tags"] = [SOLUTION]
        out.append(cell)
    nb = nbformat.v4.new_notebook()
    nb.cells = out
    nb.metadata = {"kernelspec": dict(KERNEL), "language_info": {"name": "python"}}
    for i, cell in enumerate(nb.cells):
        cell.id = f"cell-{i:02d}"
    nbformat.validate(nb)
    return nb


def text(nb) -> str:
    return nbformat.writes(nb) + "\n"


def notebook_name(source: Path) -> str:
    return source.stem + ".ipynb"


def write_set(folder: Path, mode: str) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for source in sources():
        path = folder / notebook_name(source)
        path.write_text(text(build(source, mode)), encoding="utf-8")
        written.append(path)
    return written


def stale() -> list[str]:
    """Names of stored notebooks that differ from (or lack) what their sources generate."""
    bad = []
    for source in sources():
        path = LESSONS / notebook_name(source)
        if not path.exists() or path.read_text(encoding="utf-8") != text(build(source)):
            bad.append(path.name)
    return bad


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--student", metavar="OUT", type=Path, help="write the student set to OUT")
    group.add_argument("--instructor", metavar="OUT", type=Path, help="write the instructor set to OUT")
    group.add_argument("--check", action="store_true", help="report stale stored notebooks, exit 1 if any")
    args = parser.parse_args(argv)
    if args.check:
        bad = stale()
        for name in bad:
            print(f"stale: lessons/{name} (run python lessons/tools/build.py)")
        return 1 if bad else 0
    folder, mode = ((args.student, "student") if args.student else
                    (args.instructor, "instructor") if args.instructor else (LESSONS, "stored"))
    for path in write_set(folder, mode):
        print("wrote", path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
