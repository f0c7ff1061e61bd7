"""Write the lesson notebooks from their sources ``lessons/src/NN_slug.py``.

Usage::

    python lessons/tools/build.py                    # lessons/NN_slug.ipynb (the stored set)
    python lessons/tools/build.py --student OUT      # OUT/NN_slug.ipynb, solutions removed
    python lessons/tools/build.py --instructor OUT   # OUT/NN_slug.ipynb, solutions in place of starters
    python lessons/tools/build.py --check            # exit 1 if a stored notebook is stale
    python lessons/tools/build.py --nbgrader COURSE  # an nbgrader course (docs/course.md)

The source format is described in ``lessons/src/README.md``. Every notebook is written without
outputs or execution counts, with numbered cell ids and one fixed kernelspec, so a build is
byte-for-byte reproducible; ``tests/test_lessons_build.py`` asserts that the stored notebooks equal
what the sources generate. Three sets come from one source:

* ``stored`` (``lessons/``): each solution is a collapsed ``<details>`` markdown cell after its
  check, never executed by "Run all";
* ``student``: solution cells removed, starters and checks kept;
* ``instructor``: each starter cell replaced by its solution as live code, so "Run all" shows every
  check accepting the model answer.

A markdown cell tagged ``written-answer`` (the model answer to a "why?" prompt) is a collapsed
``<details>`` block in the stored set, an empty "Your answer here." cell in the student set and the
model answer in the instructor set.

``--nbgrader COURSE`` writes an nbgrader course (one assignment ``lessonNN`` per lesson, so each lesson
is released, collected and graded on its own, in the syllabus order): ``COURSE/nbgrader_config.py`` and
``COURSE/source/lessonNN/NN_slug.ipynb``, where each exercise's starter and solution form one
autograded answer cell (the solution between ``### BEGIN SOLUTION`` / ``### END SOLUTION``), each
check cell is a locked autograded test cell (the formative self-check, then the hidden tests of
``lessons/grading/lessonNN.py`` between ``### BEGIN HIDDEN TESTS`` / ``### END HIDDEN TESTS``), each
``written-answer`` cell a manually graded answer cell, and every other markdown cell is read-only.
``nbgrader generate_assignment lessonNN`` (run in ``COURSE``) then writes the student release.
"""

from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path

import jupytext
import nbformat

LESSONS = Path(__file__).resolve().parent.parent
SOURCES = LESSONS / "src"
KERNEL = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
STARTER, CHECK, SOLUTION = "exercise-starter", "exercise-check", "exercise-solution"
WRITTEN = "written-answer"
MODES = ("stored", "student", "instructor")
GRADING = LESSONS / "grading"
#: points of one exercise's autograded test cell and of one written ("why?") answer
TEST_POINTS, WRITTEN_POINTS = 2, 1
#: the student's empty written answer (nbgrader's ``ClearSolutions.text_stub`` too)
ANSWER_STUB = "Your answer here."
#: what replaces a solution region in a released answer cell (``ClearSolutions.code_stub``): nothing,
#: the starter kept above it already says "# your code here"
CODE_STUB = ""
COMMON_IMPORT = "from .common import *  # noqa: F401,F403"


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


def _model_answer(cell):
    text = ("<details><summary>Model answer (click to open)</summary>\n\n" + cell.source
            + "\n\n</details>")
    new = nbformat.v4.new_markdown_cell(text)
    new.metadata["tags"] = [WRITTEN]
    return new


def _exercises(cells):
    """Check the exercise rhythm and the written answers.

    An exercise is three code cells tagged starter, check, solution, in that order. A
    ``written-answer`` cell is a non-empty markdown cell directly after an exercise's solution cell
    or after a markdown prompt (never after another written answer).
    """
    for i, cell in enumerate(cells):
        if STARTER in _tags(cell):
            kinds = [(_tags(c) or [""])[0] for c in cells[i:i + 3]]
            if kinds != [STARTER, CHECK, SOLUTION] or any(c.cell_type != "code" for c in cells[i:i + 3]):
                raise ValueError(f"exercise at cell {i}: expected code cells tagged {STARTER}, {CHECK}, "
                                 f"{SOLUTION} in that order, found {kinds}")
        if WRITTEN in _tags(cell):
            if cell.cell_type != "markdown" or not cell.source.strip():
                raise ValueError(f"cell {i} tagged {WRITTEN} must be a markdown cell holding the model "
                                 f"answer, found a {cell.cell_type} cell{' that is empty' * (not cell.source.strip())}")
            before = cells[i - 1] if i else None
            if before is None or not (SOLUTION in _tags(before) or (before.cell_type == "markdown"
                                                                     and WRITTEN not in _tags(before))):
                raise ValueError(f"cell {i} tagged {WRITTEN} must directly follow an exercise's solution "
                                 "cell or the markdown prompt that asks the question")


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
        if WRITTEN in tags and mode != "instructor":
            cell = _model_answer(cell) if mode == "stored" else nbformat.v4.new_markdown_cell(ANSWER_STUB)
            cell.metadata["tags"] = [WRITTEN]
        out.append(cell)
    return _notebook(out)


def _notebook(cells) -> nbformat.NotebookNode:
    nb = nbformat.v4.new_notebook()
    nb.cells = cells
    nb.metadata = {"kernelspec": dict(KERNEL), "language_info": {"name": "python"}}
    for i, cell in enumerate(nb.cells):
        cell.id = f"cell-{i:02d}"
    nbformat.validate(nb)
    return nb


# --------------------------------------------------------------------------- the nbgrader course

def assignment_name(source: Path) -> str:
    """``02_ritz_series_and_bases.py`` -> ``lesson02``: the nbgrader assignment of one lesson."""
    return "lesson" + source.stem[:2]


def check_calls(check_source: str, lesson: str) -> list[tuple[int, list[str]]]:
    """The self-check calls ``lessonNN.exK(a, b)`` of a check cell, as ``(K, ["a", "b"])``.

    The arguments are kept as source text (they are the names the hidden test ``exK`` takes).
    """
    calls = []
    for node in ast.walk(ast.parse(check_source)):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                and isinstance(node.func.value, ast.Name) and node.func.value.id == lesson
                and node.func.attr.startswith("ex") and node.func.attr[2:].isdigit()):
            if node.keywords or any(isinstance(a, ast.Starred) for a in node.args):
                raise ValueError(f"check cell {lesson}.{node.func.attr}(...): pass the answers as plain "
                                 "positional arguments, e.g. lesson02.ex1(flexible_values)")
            calls.append((int(node.func.attr[2:]), [ast.unparse(a) for a in node.args]))
    return calls


def hidden_source(lesson: str, grading: Path = GRADING) -> tuple[str, dict[str, int]]:
    """The hidden-test code of one lesson: ``common.py`` then ``lessonNN.py`` without its import line.

    Returns the code and, for each ``exK`` it defines, its number of positional parameters. A missing
    module, a module whose first statement (after its docstring) is not exactly
    ``from .common import *  # noqa: F401,F403``, another relative import or code that does not
    compile is a ``ValueError`` naming the file.
    """
    path, common = grading / f"{lesson}.py", grading / "common.py"
    for needed in (common, path):
        if not needed.is_file():
            raise ValueError(f"{needed} is missing: every graded lesson needs its hidden tests there "
                             f"(one function exK per exercise; see {grading / '__init__.py'})")
    text = path.read_text(encoding="utf-8")
    try:
        tree = ast.parse(text, filename=str(path))
    except SyntaxError as err:
        raise ValueError(f"{path} line {err.lineno}: {err.msg} (the hidden tests must be valid Python)") from None
    body = tree.body[1:] if (tree.body and isinstance(tree.body[0], ast.Expr)
                             and isinstance(tree.body[0].value, ast.Constant)) else tree.body
    lines = text.split("\n")
    if not body or lines[body[0].lineno - 1] != COMMON_IMPORT:
        raise ValueError(f"{path}: its first code line must be exactly {COMMON_IMPORT!r} "
                         "(the course build replaces it by common.py)")
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level and node is not body[0]:
            raise ValueError(f"{path} line {node.lineno}: only {COMMON_IMPORT!r} may be a relative "
                             "import (the hidden tests run as one inlined module in the notebook)")
    del lines[body[0].lineno - 1]
    code = common.read_text(encoding="utf-8") + "\n\n" + "\n".join(lines)
    try:
        compile(code, f"{lesson} hidden tests", "exec")
    except SyntaxError as err:
        raise ValueError(f"{path}: {err.msg} once inlined after {common.name} (a __future__ import "
                         "cannot be inlined: leave it out)") from None
    arity = {node.name: len(node.args.posonlyargs) + len(node.args.args)
             for node in tree.body if isinstance(node, ast.FunctionDef)}
    return code, arity


def _nbgrader(cell, grade_id: str, *, solution=False, grade=False, locked=False, points=None):
    meta = {"grade": grade, "grade_id": grade_id, "locked": locked, "schema_version": 3,
            "solution": solution, "task": False}
    if grade:
        meta["points"] = points
    cell.metadata["nbgrader"] = meta
    return cell


def _hidden_block(lesson: str, code: str, number: int, args: list[str]) -> str:
    module = f"_hidden_{lesson}"
    return "\n".join([
        "### BEGIN HIDDEN TESTS",
        f"# the hidden tests of {lesson}, exercise {number}: run in a module of their own, on inputs",
        "# they build themselves; a wrong answer raises AssertionError (zero points for this cell)",
        "import types as _hidden_types",
        f"{module} = _hidden_types.ModuleType({module!r})",
        f"exec(compile({code!r}, {module!r}, 'exec'), {module}.__dict__)",
        f"{module}.ex{number}({', '.join(args)})",
        "### END HIDDEN TESTS",
    ])


def nbgrader_notebook(source: Path, grading: Path = GRADING) -> nbformat.NotebookNode:
    """The nbgrader source notebook of one lesson (see the module docstring).

    Every exercise must have its hidden test ``exK`` in ``grading/lessonNN.py``, taking as many
    arguments as the check cell passes; otherwise a ``ValueError`` names the lesson and exercise.
    """
    lesson = assignment_name(source)
    cells = [_clean(c) for c in jupytext.read(source, fmt="py:percent").cells]
    _exercises(cells)
    code, arity = hidden_source(lesson, grading)
    out, written = [], 0
    for i, cell in enumerate(cells):
        tags = _tags(cell)
        if SOLUTION in tags or CHECK in tags:
            continue
        if STARTER in tags:
            check, solution = cells[i + 1], cells[i + 2]
            calls = check_calls(check.source, lesson)
            if not calls:
                raise ValueError(f"{source.name} cell {i + 1}: the check cell calls no {lesson}.exK(...)")
            for number, args in calls:
                name = f"ex{number}"
                if name not in arity:
                    raise ValueError(f"{source.name}: exercise {number} has no hidden test: define "
                                     f"{name}({', '.join(args)}) in {grading / (lesson + '.py')}")
                if arity[name] != len(args):
                    raise ValueError(f"{grading / (lesson + '.py')}: {name} takes {arity[name]} arguments, "
                                     f"but the check cell passes {len(args)} ({', '.join(args)})")
            ids = "-".join(f"ex{n}" for n, _ in calls)
            answer = nbformat.v4.new_code_cell(cell.source.rstrip("\n") + "\n### BEGIN SOLUTION\n"
                                               + solution.source.rstrip("\n") + "\n### END SOLUTION")
            answer.metadata["tags"] = [STARTER]
            out.append(_nbgrader(answer, f"{lesson}-{ids}-answer", solution=True))
            test = nbformat.v4.new_code_cell(check.source.rstrip("\n") + "\n" + "\n".join(
                _hidden_block(lesson, code, number, args) for number, args in calls))
            test.metadata["tags"] = [CHECK]
            out.append(_nbgrader(test, f"{lesson}-{ids}-test", grade=True, locked=True,
                                 points=TEST_POINTS * len(calls)))
            continue
        if WRITTEN in tags:
            written += 1
            answer = nbformat.v4.new_markdown_cell("### BEGIN SOLUTION\n" + cell.source.rstrip("\n")
                                                   + "\n### END SOLUTION")
            answer.metadata["tags"] = [WRITTEN]
            out.append(_nbgrader(answer, f"{lesson}-why-{written}", solution=True, grade=True,
                                 points=WRITTEN_POINTS))
            continue
        if cell.cell_type == "markdown":
            cell = _nbgrader(cell, f"{lesson}-text-{i:02d}", locked=True)
        out.append(cell)
    return _notebook(out)


CONFIG = '''"""nbgrader configuration of the ritzedu course (written by lessons/tools/build.py --nbgrader)."""

c = get_config()  # noqa: F821 (nbgrader defines it)

c.CourseDirectory.course_id = "ritzedu"
# a released answer cell keeps the starter; the model solution becomes this line
c.ClearSolutions.code_stub = {{"python": {code_stub!r}}}
c.ClearSolutions.text_stub = {text_stub!r}
# a deleted test cell is put back (and run) when grading: deleting it earns nothing
c.OverwriteCells.add_missing_cells = True
# a lesson runs in well under a minute; the hidden tests rerun the student's functions on other rotors
c.Execute.timeout = 600
# where release_assignment / collect exchange files (a shared folder on a multi-user server)
# c.Exchange.root = "/srv/nbgrader/exchange"
'''


def write_course(folder: Path, grading: Path = GRADING, lessons=None) -> list[Path]:
    """Write ``folder/nbgrader_config.py`` and ``folder/source/lessonNN/NN_slug.ipynb``.

    ``lessons`` (e.g. ``["02", "09"]``) limits the course to those lessons; by default every lesson.
    """
    chosen = sources()
    if lessons:
        known = {s.stem[:2]: s for s in chosen}
        unknown = [n for n in lessons if n not in known]
        if unknown:
            raise ValueError(f"no lesson numbered {', '.join(unknown)}; the lessons are {', '.join(known)}")
        chosen = [known[n] for n in lessons]
    notebooks = {s: nbgrader_notebook(s, grading) for s in chosen}  # every error before any file
    folder.mkdir(parents=True, exist_ok=True)
    config = folder / "nbgrader_config.py"
    config.write_text(CONFIG.format(code_stub=CODE_STUB, text_stub=ANSWER_STUB), encoding="utf-8")
    written = [config]
    for source, nb in notebooks.items():
        path = folder / "source" / assignment_name(source) / notebook_name(source)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text(nb), encoding="utf-8")
        written.append(path)
    return written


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
    group.add_argument("--nbgrader", metavar="COURSE", type=Path,
                       help="write an nbgrader course (nbgrader_config.py, source/lessonNN/) to COURSE")
    parser.add_argument("--grading", metavar="DIR", type=Path, default=GRADING,
                        help="folder of the hidden tests common.py, lessonNN.py (default lessons/grading)")
    parser.add_argument("--lessons", metavar="NN", nargs="+",
                        help="with --nbgrader: only these lessons, e.g. --lessons 02 09")
    args = parser.parse_args(argv)
    if args.lessons and not args.nbgrader:
        parser.error("--lessons goes with --nbgrader COURSE")
    if args.nbgrader:
        try:
            paths = write_course(args.nbgrader, args.grading, args.lessons)
        except ValueError as err:
            print(f"error: {err}", file=sys.stderr)
            return 2
        for path in paths:
            print("wrote", path)
        return 0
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
