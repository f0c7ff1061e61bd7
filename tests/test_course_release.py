"""What a student receives contains no reference solution and no hidden test.

* **The solution-leak rule.** For each exercise solution cell of each lesson source, every expression
  of at least 8 expression nodes (the value of an assignment, augmented assignment, return or
  expression statement, at any depth, and every comprehension or generator expression), except
  ``print(...)`` calls and expressions whose canonical form also occurs in the lesson's non-solution
  cells, must not occur in the released student notebooks (nbgrader's release and build.py's student
  set) nor in any ``.py`` file of the importable ``ritzedu`` package. The canonical form is
  ``ast.dump`` with every variable name and every parameter name replaced by ``_`` (attributes and
  constants kept), so renaming variables does not hide a copy. Every leak is reported in one message.
* the nbgrader release has no ``BEGIN SOLUTION`` / ``HIDDEN TESTS`` text and no line of
  ``lessons/grading``;
* ``lessons/grading`` is not part of the package: ``import ritzedu`` cannot reach it and neither a
  wheel nor an sdist built from the project contains it.
"""

from __future__ import annotations

import ast
import copy
import importlib.util
import os
import shutil
import subprocess
import sys
import tarfile
import zipfile
from functools import lru_cache
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
pytest.importorskip("jupytext")

ROOT = Path(__file__).resolve().parent.parent
LESSONS = ROOT / "lessons"
GRADING = LESSONS / "grading"
_spec = importlib.util.spec_from_file_location("lesson_build_release", LESSONS / "tools" / "build.py")
build = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(build)
SOURCES = build.sources()
MIN_NODES = 8

#: genuine coincidences of a solution expression with package code: (lesson, canonical-form prefix)
#: -> reason. Empty: add an entry only with the reason it is not a leak.
ALLOWED: dict[tuple[str, str], str] = {}


def _canonical(node: ast.AST) -> str:
    node = copy.deepcopy(node)
    for sub in ast.walk(node):
        if isinstance(sub, ast.Name):
            sub.id = "_"
        elif isinstance(sub, ast.arg):
            sub.arg = "_"
    return ast.dump(node, annotate_fields=False)


def _size(node: ast.AST) -> int:
    return sum(isinstance(sub, ast.expr) for sub in ast.walk(node))


def _is_print(node: ast.AST) -> bool:
    return isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "print"


def _candidates(tree: ast.AST):
    """The expressions the rule looks at: statement values and comprehensions, at any depth."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.Assign, ast.AugAssign, ast.Return, ast.Expr)) and node.value is not None:
            yield node.value
        elif isinstance(node, (ast.ListComp, ast.SetComp, ast.DictComp, ast.GeneratorExp)):
            yield node


def _forms(code: str) -> set[str]:
    """The canonical form of every expression node of some code (unparsable code has none)."""
    try:
        tree = ast.parse(code)
    except SyntaxError:
        return set()
    return {_canonical(node) for node in ast.walk(tree) if isinstance(node, ast.expr)}


def _code_of(nb) -> str:
    """The code cells of a notebook as Python (IPython magics and shell lines dropped)."""
    return "\n".join("\n".join(line for line in cell.source.splitlines() if not line.lstrip().startswith(("%", "!")))
                     for cell in nb.cells if cell.cell_type == "code")


def _lesson_cells(source):
    return [build._clean(c) for c in build.jupytext.read(source, fmt="py:percent").cells]


@lru_cache(maxsize=None)
def _solution_expressions():
    """(lesson, exercise index, source text, canonical form) of every expression the rule checks."""
    found = []
    for source in SOURCES:
        cells = _lesson_cells(source)
        others = set().union(*(_forms(c.source) for c in cells
                               if c.cell_type == "code" and build.SOLUTION not in build._tags(c)))
        solutions = [c for c in cells if build.SOLUTION in build._tags(c)]
        for k, cell in enumerate(solutions, start=1):
            for node in _candidates(ast.parse(cell.source)):
                if _size(node) < MIN_NODES or _is_print(node):
                    continue
                form = _canonical(node)
                if form not in others:
                    found.append((source.stem, k, ast.unparse(node), form))
    return found


def _package_forms():
    import ritzedu

    forms = {}
    for path in sorted(Path(ritzedu.__file__).parent.rglob("*.py")):
        for form in _forms(path.read_text(encoding="utf-8")):
            forms.setdefault(form, path.relative_to(ROOT) if path.is_relative_to(ROOT) else path)
    return forms


def _placeholder_grading(folder: Path) -> Path:
    """lessons/grading, with a placeholder hidden test for a lesson that has none yet.

    The release never contains hidden tests (that is tested here), so what they are does not change
    the release; the placeholders only let nbgrader build a lesson whose tests are still being written.
    """
    folder.mkdir()
    shutil.copy(GRADING / "common.py", folder)
    for source in SOURCES:
        name = build.assignment_name(source)
        if (GRADING / f"{name}.py").exists():
            shutil.copy(GRADING / f"{name}.py", folder)
            continue
        lines = [build.COMMON_IMPORT, ""]
        for cell in _lesson_cells(source):
            if build.CHECK in build._tags(cell):
                for number, args in build.check_calls(cell.source, name):
                    parameters = ", ".join(f"a{i}" for i in range(len(args)))
                    lines.append(f"def ex{number}({parameters}):\n    raise Wrong('placeholder: no hidden test yet')\n")
        (folder / f"{name}.py").write_text("\n".join(lines), encoding="utf-8")
    return folder


@pytest.fixture(scope="module")
def released(tmp_path_factory):
    """The student notebooks: nbgrader's release of every lesson and build.py's student set."""
    pytest.importorskip("nbgrader")
    top = tmp_path_factory.mktemp("release")
    grading = _placeholder_grading(top / "grading")
    course = top / "course"
    assert build.main(["--nbgrader", str(course), "--grading", str(grading)]) == 0
    done = subprocess.run([sys.executable, "-m", "nbgrader", "generate_assignment", "*", "--force"], cwd=course,
                          capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=900)
    assert done.returncode == 0, done.stderr[-4000:]
    assert build.main(["--student", str(top / "student")]) == 0
    notebooks = sorted((course / "release").rglob("*.ipynb")) + sorted((top / "student").glob("*.ipynb"))
    assert len(notebooks) == 2 * len(SOURCES), [p.name for p in notebooks]
    return {path: nbformat.read(path, as_version=4) for path in notebooks}


def test_solution_expressions_are_found():
    expressions = _solution_expressions()
    lessons = {lesson for lesson, *_ in expressions}
    print(f"solution-leak rule: {len(expressions)} solution expressions of {len(lessons)} lessons checked")
    assert len(lessons) == len(SOURCES), f"lessons with nothing to check: {set(s.stem for s in SOURCES) - lessons}"


def test_no_solution_in_the_package():
    package = _package_forms()
    expressions = _solution_expressions()
    leaks = [f"{lesson} exercise {k}: {text[:100]}  (also in {package[form]})"
             for lesson, k, text, form in expressions
             if form in package and not any(lesson[:2] == a and form.startswith(p) for a, p in ALLOWED)]
    print(f"checked {len(expressions)} solution expressions against {len(package)} package expressions")
    assert not leaks, f"{len(leaks)} solution expressions occur in the ritzedu package:\n" + "\n".join(leaks)


@pytest.mark.slow
def test_no_solution_in_the_release(released):
    expressions = _solution_expressions()
    leaks = []
    for path, nb in released.items():
        forms = _forms(_code_of(nb))
        lesson = path.stem
        leaks += [f"{path.parent.name}/{path.name} exercise {k}: {text[:100]}"
                  for name, k, text, form in expressions if name == lesson and form in forms]
    print(f"checked {len(expressions)} solution expressions against {len(released)} released notebooks")
    assert not leaks, f"{len(leaks)} solution expressions occur in a student notebook:\n" + "\n".join(leaks)


@pytest.mark.slow
def test_release_has_no_solution_region_and_no_hidden_test(released):
    grading_lines = {line.strip() for path in GRADING.glob("*.py")
                     for line in path.read_text(encoding="utf-8").splitlines() if len(line.strip()) >= 30}
    # a line a hidden test shares with the lesson's own teaching cells (an import, the lesson's formula)
    # is the lesson's, not a leak: only the other lines of lessons/grading must stay out of the release
    taught = {source.stem: {line.strip() for cell in _lesson_cells(source)
                            if not {build.SOLUTION, build.WRITTEN} & set(build._tags(cell))
                            for line in cell.source.splitlines()} for source in SOURCES}
    for path, nb in released.items():
        text = "\n".join(cell.source for cell in nb.cells)
        for marker in ("BEGIN SOLUTION", "END SOLUTION", "HIDDEN TESTS", "hidden_rotors", "_hidden_"):
            assert marker not in text, f"{path}: {marker!r} reaches the student"
        lines = {line.strip() for line in text.splitlines()} - taught[path.stem]
        assert not grading_lines & lines, f"{path}: lines of lessons/grading: {sorted(grading_lines & lines)[:3]}"
        for cell in nb.cells:
            if build.WRITTEN in cell.metadata.get("tags", []):
                assert cell.source.strip() == build.ANSWER_STUB, f"{path}: a model answer reaches the student"


def test_grading_is_not_importable_from_the_package(tmp_path):
    """The installed package (run from elsewhere, as a student's kernel would) reaches no hidden test."""
    code = ("import importlib.util, ritzedu\n"
            "for name in ('grading', 'lessons', 'ritzedu.grading', 'ritzedu.exercises.grading'):\n"
            "    assert importlib.util.find_spec(name) is None, name\n")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    import ritzedu

    package = Path(ritzedu.__file__).parent
    assert not [p for p in package.rglob("*grading*")]


@pytest.mark.slow
def test_wheel_and_sdist_leave_grading_out(tmp_path):
    """Build both from a copy of the project (package, lessons, metadata) and list what they hold."""
    project = tmp_path / "project"
    project.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, project)
    for name in ("ritzedu", "lessons"):
        shutil.copytree(ROOT / name, project / name, ignore=shutil.ignore_patterns("__pycache__", "*.ipynb"))
    dist = tmp_path / "dist"
    for kind in ("wheel", "sdist"):
        code = f"import sys; from setuptools import build_meta; build_meta.build_{kind}(sys.argv[1])"
        done = subprocess.run([sys.executable, "-c", code, str(dist)], cwd=project, capture_output=True,
                              text=True, timeout=600)
        assert done.returncode == 0, done.stderr[-3000:]
    wheel, sdist = next(dist.glob("*.whl")), next(dist.glob("*.tar.gz"))
    names = zipfile.ZipFile(wheel).namelist() + tarfile.open(sdist).getnames()
    assert any(n.startswith("ritzedu/") or "/ritzedu/" in n for n in names)
    assert not [n for n in names if "grading" in n or n.startswith("lessons/") or "/lessons/" in n], \
        [n for n in names if "grading" in n][:5]


def test_the_rule_sees_through_renamed_variables():
    """A solution expression with every variable and parameter renamed is still found (the rule can fail)."""
    lesson, k, text, form = _solution_expressions()[0]

    class Rename(ast.NodeTransformer):
        def visit_Name(self, node):
            return ast.copy_location(ast.Name(id="renamed_" + node.id, ctx=node.ctx), node)

    copied = ast.unparse(Rename().visit(ast.parse(text)))
    assert copied != text
    assert form in _forms(f"def answer(x):\n    y = {copied}\n    return y\n")
