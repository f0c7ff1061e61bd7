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


# --------------------------------------------------------------------------- written answers, nbgrader

WRITTEN_SOURCE = '''# %% [markdown]
# # Lesson 04 - a written answer
#
# **Exercise 1.** Write `double(x)`.

# %% tags=["exercise-starter"]
def double(x):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson04
lesson04.ex1(double)

# %% tags=["exercise-solution"]
def double(x):
    return 2 * x

# %% [markdown]
# Why does doubling never change the sign?

# %% [markdown] tags=["written-answer"]
# Because 2 is positive: the model answer.
'''


def _written(tmp_path, text=WRITTEN_SOURCE):
    path = tmp_path / "04_written.py"
    path.write_text(text, encoding="utf-8")
    return path


def test_written_answer_in_the_three_sets(tmp_path):
    source = _written(tmp_path)
    stored, student, teacher = (build.build(source, mode) for mode in build.MODES)
    for nb in (stored, student, teacher):
        cells = _tagged(nb, build.WRITTEN)
        assert len(cells) == 1 and cells[0].cell_type == "markdown"
    assert "<details>" in _tagged(stored, build.WRITTEN)[0].source
    assert "the model answer" in _tagged(stored, build.WRITTEN)[0].source
    assert _tagged(student, build.WRITTEN)[0].source == build.ANSWER_STUB
    assert "the model answer" not in "\n".join(c.source for c in student.cells)
    assert _tagged(teacher, build.WRITTEN)[0].source == "Because 2 is positive: the model answer."


@pytest.mark.parametrize("bad, message", [
    ('# %% tags=["written-answer"]\nx = 1\n', "must be a markdown cell"),
    ('# %% [markdown] tags=["written-answer"]\n', "empty"),
])
def test_bad_written_answer_is_a_build_error(tmp_path, bad, message):
    source = _written(tmp_path, WRITTEN_SOURCE + "\n" + bad)
    with pytest.raises(ValueError, match=message):
        build.build(source)


def test_written_answer_must_follow_a_prompt_or_a_solution(tmp_path):
    text = WRITTEN_SOURCE.replace("# %% [markdown]\n# Why does doubling never change the sign?", "# %%\nprint(1)")
    with pytest.raises(ValueError, match="must directly follow"):
        build.build(_written(tmp_path, text))


def _grading(tmp_path, body="def ex1(double):\n    check(call(double, 3.0) == 6.0, 'double(3)')\n"):
    folder = tmp_path / "grading"
    folder.mkdir(exist_ok=True)
    (folder / "common.py").write_text((LESSONS / "grading" / "common.py").read_text(encoding="utf-8"))
    (folder / "lesson04.py").write_text(build.COMMON_IMPORT + '\n"""Hidden tests."""\n\n' + body)
    return folder


def test_nbgrader_notebook_cells(tmp_path):
    nb = build.nbgrader_notebook(_written(tmp_path), _grading(tmp_path))
    meta = {c.metadata["nbgrader"]["grade_id"]: (c, c.metadata["nbgrader"]) for c in nb.cells
            if "nbgrader" in c.metadata}
    answer, a = meta["lesson04-ex1-answer"]
    assert (a["solution"], a["grade"], a["locked"]) == (True, False, False)
    assert answer.source.startswith("def double(x):\n    return ...  # your code here\n### BEGIN SOLUTION\n")
    assert answer.source.endswith("return 2 * x\n### END SOLUTION")
    test, t = meta["lesson04-ex1-test"]
    assert (t["solution"], t["grade"], t["locked"], t["points"]) == (False, True, True, build.TEST_POINTS)
    visible, hidden = test.source.split("### BEGIN HIDDEN TESTS\n")
    assert visible == "from ritzedu.exercises import lesson04\nlesson04.ex1(double)\n"
    assert hidden.rstrip().endswith("_hidden_lesson04.ex1(double)\n### END HIDDEN TESTS")
    assert build.COMMON_IMPORT not in hidden and "def hidden_rotors" in hidden
    why, w = meta["lesson04-why-1"]
    assert why.cell_type == "markdown" and (w["solution"], w["grade"], w["points"]) == (True, True, build.WRITTEN_POINTS)
    assert "the model answer" in why.source
    assert all(c.metadata["nbgrader"]["locked"] for c in nb.cells
               if c.cell_type == "markdown" and build.WRITTEN not in c.metadata.get("tags", []))
    assert not [c for c in nb.cells if build.SOLUTION in c.metadata.get("tags", [])]


def test_the_hidden_test_cell_runs_and_fails_a_wrong_answer(tmp_path):
    nb = build.nbgrader_notebook(_written(tmp_path), _grading(tmp_path))
    test = next(c for c in nb.cells if c.metadata.get("nbgrader", {}).get("grade_id") == "lesson04-ex1-test")
    hidden = test.source.split("### BEGIN HIDDEN TESTS\n")[1]
    exec(hidden, {"double": lambda x: 2 * x})
    with pytest.raises(AssertionError, match="double"):
        exec(hidden, {"double": lambda x: 2.02 * x})


@pytest.mark.parametrize("body, message", [
    ("def ex2(double):\n    pass\n", "exercise 1 has no hidden test"),
    ("def ex1(double, other):\n    pass\n", "takes 2 arguments"),
    ("from .other import x\ndef ex1(double):\n    pass\n", "only"),
    ("def ex1(double):\n    pass\n  x = 1\n", "must be valid Python"),
    ("from __future__ import annotations\ndef ex1(double):\n    pass\n", "once inlined"),
])
def test_a_missing_or_mismatched_hidden_test_is_a_build_error(tmp_path, body, message):
    with pytest.raises(ValueError, match=message):
        build.nbgrader_notebook(_written(tmp_path), _grading(tmp_path, body))


def test_the_hidden_tests_must_start_with_the_common_import(tmp_path):
    folder = _grading(tmp_path)
    (folder / "lesson04.py").write_text("import numpy\nfrom .common import *\ndef ex1(double):\n    pass\n")
    with pytest.raises(ValueError, match="first code line must be exactly"):
        build.nbgrader_notebook(_written(tmp_path), folder)
    (folder / "lesson04.py").unlink()
    with pytest.raises(ValueError, match="lesson04.py is missing"):
        build.nbgrader_notebook(_written(tmp_path), folder)


def test_command_line_writes_a_course(tmp_path, capsys):
    lesson = next(s for s in SOURCES if s.stem.startswith("04_"))
    calls = [c for cell in build.jupytext.read(lesson, fmt="py:percent").cells
             if build.CHECK in cell.metadata.get("tags", []) for c in build.check_calls(cell.source, "lesson04")]
    folder = _grading(tmp_path, "".join(f"def ex{n}({', '.join(args)}):\n    pass\n" for n, args in calls))
    assert build.main(["--nbgrader", str(tmp_path / "course"), "--grading", str(folder), "--lessons", "04"]) == 0
    config = (tmp_path / "course" / "nbgrader_config.py").read_text()
    assert 'course_id = "ritzedu"' in config and "add_missing_cells = True" in config
    notebook = tmp_path / "course" / "source" / "lesson04" / (lesson.stem + ".ipynb")
    nbformat.validate(nbformat.read(notebook, as_version=4))
    assert build.main(["--nbgrader", str(tmp_path / "c2"), "--grading", str(folder), "--lessons", "99"]) == 2
    assert "no lesson numbered 99" in capsys.readouterr().err
    assert not (tmp_path / "c2").exists()


def test_every_exercise_has_a_hidden_test():
    """The real course: every lesson's every exercise is graded (lessons/grading/lessonNN.py)."""
    if not list((LESSONS / "grading").glob("lesson[0-9][0-9].py")):
        pytest.skip("lessons/grading has no lesson module yet (the lesson helpers' branches bring them)")
    missing = []
    for source in SOURCES:
        try:
            build.nbgrader_notebook(source)
        except ValueError as err:
            missing.append(str(err))
    assert not missing, "\n".join(missing)
