"""The lesson sources are the single source: stored notebooks, student and instructor sets.

* every stored ``lessons/NN_slug.ipynb`` equals, byte for byte, what ``lessons/tools/build.py``
  generates from ``lessons/src/NN_slug.py`` (so nobody edits a notebook by hand);
* every source has a stored notebook and every stored notebook a source;
* the student set has no solution in it but keeps every starter and check;
* the instructor set has the solution code where the starter was, and keeps every check;
* the command line writes both sets into a folder.
"""

import importlib.util
import re
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
pytest.importorskip("jupytext")

LESSONS = Path(__file__).resolve().parent.parent / "lessons"
_spec = importlib.util.spec_from_file_location("lesson_build", LESSONS / "tools" / "build.py")
build = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(build)
SOURCES = build.sources()


def _tagged(nb, tag):
    return [c for c in nb.cells if tag in c.metadata.get("tags", [])]


def test_every_source_has_its_notebook_and_back():
    assert len(SOURCES) >= 11
    stored = {p.stem for p in LESSONS.glob("[0-9][0-9]_*.ipynb")}
    assert stored == {s.stem for s in SOURCES}


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem)
def test_stored_notebook_is_what_the_source_generates(source):
    stored = (LESSONS / (source.stem + ".ipynb")).read_text(encoding="utf-8")
    assert stored == build.text(build.build(source)), \
        f"lessons/{source.stem}.ipynb is stale: run python lessons/tools/build.py"


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem)
def test_student_set_drops_solutions_and_keeps_checks(source):
    stored, student = build.build(source), build.build(source, "student")
    solutions = _tagged(stored, build.SOLUTION)
    assert solutions, f"{source.name} has no exercises"
    assert not _tagged(student, build.SOLUTION)
    assert len(_tagged(student, build.STARTER)) == len(_tagged(student, build.CHECK)) == len(solutions)
    assert [c.source for c in _tagged(student, build.CHECK)] == [c.source for c in _tagged(stored, build.CHECK)]
    text = "\n".join(c.source for c in student.cells)
    for cell in solutions:
        code = re.search(r"```python\n(.*?)\n```", cell.source, re.S).group(1)
        assert code not in text, f"{source.name}: a solution leaks into the student set"


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem)
def test_instructor_set_runs_the_solutions_before_the_checks(source):
    stored, teacher = build.build(source), build.build(source, "instructor")
    assert not _tagged(teacher, build.STARTER)
    assert len(teacher.cells) == len(stored.cells) - len(_tagged(stored, build.SOLUTION))
    for i, cell in enumerate(teacher.cells):
        if build.SOLUTION in cell.metadata.get("tags", []):
            assert cell.cell_type == "code"
            assert build.CHECK in teacher.cells[i + 1].metadata.get("tags", [])


def test_command_line_writes_both_sets(tmp_path):
    assert build.main(["--student", str(tmp_path / "student")]) == 0
    assert build.main(["--instructor", str(tmp_path / "instructor")]) == 0
    for folder in ("student", "instructor"):
        names = sorted(p.name for p in (tmp_path / folder).glob("*.ipynb"))
        assert names == [s.stem + ".ipynb" for s in SOURCES]
        for path in (tmp_path / folder).glob("*.ipynb"):
            nbformat.validate(nbformat.read(path, as_version=4))
    assert build.main(["--check"]) == 0
