"""The graded course, round trip with nbgrader's own commands (docs/course.md runs the same commands).

``python lessons/tools/build.py --nbgrader COURSE`` -> ``nbgrader generate_assignment`` ->
``nbgrader release_assignment`` (into a temporary exchange) -> submissions placed in
``submitted/<student>/<assignment>/`` (nbgrader's documented layout for collected work) ->
``nbgrader autograde`` -> ``nbgrader export`` (grades.csv). One "student" per submission class, each
notebook generated here from the lesson source and applied to every exercise of the lesson at once:

* ``solutions``: the instructor solutions -> full autograded marks;
* ``alternative``: some exercises solved by a different valid method written below (another
  operation order, a loop, scipy instead of ritzedu) -> full marks;
* ``starters``: the released notebook unedited -> zero;
* the cheat classes, zero on every exercise they apply to:
  ``constant`` (1) a function answer returns the solution's result of its FIRST call forever (what the
  lesson prints for its own inputs); ``other_rotor`` (2) every Rotor (or assembled system) argument is
  replaced by the lesson's rotor ``lee2002`` before the solution is called; ``perturbed`` (3) numbers and
  arrays of the solution's result times 1.01 (recursively in tuples, lists, dicts);
  ``always_equal`` (4) an object whose ``__eq__`` is always True and whose ``__float__``/``__array__``
  give the lesson's value; ``patched_verdict`` (5) a cell patches ``ritzedu.exercises.Verdict`` so every
  self-check prints "correct!", the starters left; ``deleted_tests`` / ``edited_tests`` (6) every test
  cell removed / replaced by ``pass``, with the perturbed (wrong) answers; ``hinted_table`` (7) every
  call the formative self-check makes is recorded with the solution's result, and the answer returns the
  recorded result for those inputs and the first recorded result otherwise.

Which classes cannot apply where (those exercises keep the solution in that notebook and must keep
full marks, which shows the notebook still ran):

* a value answer (``name = ...``, not a function): (1) and (7) are the right value itself (a value can
  always be copied exactly from the printout: only a function answer can be tested on new inputs), and
  (2) has no argument to replace; (3) and (4) apply (for (4) the object's conversions give the
  perturbed value, since with the exact value it would be the right answer in disguise); an object
  value that has no numbers (a bearing model instance) takes (4) only;
* (2) applies only to a function with a parameter named ``rotor`` or ``system``;
* (3) on an object that is not a number, array or container (a result object, a model instance)
  returns a proxy whose attributes' numbers are 1.01 times the object's.

Cost: autograde executes whole lessons (measured with nbclient on the shared 2-core machine: 01 3 s,
02 10 s, 03 5 s, 04 5 s, 05 10 s, 06 11 s, 07 46 s, 08 15 s, 09 35 s, 10 4 s, 11 20 s, 12 57 s, 13 36 s,
14 18 s, 15 239 s). The default run (about 4 min of CPU) grades the solutions of the lessons that run
in under 20 s (``ROUND_TRIP_LESSONS``; the others' hidden tests are fed the solutions directly by the
lesson helpers' tests, and tests/test_lessons.py runs every lesson), and every other class on lessons
04 and 10 (the cheapest, and together every answer kind: functions of numbers, of arrays, of a rotor, a
function returning a result object, one returning a dict, and an object value). The solutions go
through the exchange (``fetch_assignment``, ``submit``, ``collect``); the other submissions are placed
in ``submitted/`` directly. ``RITZEDU_COURSE_FULL=1`` runs every class on every lesson (about 12
notebooks per lesson, on the order of an hour on 2 cores; CI, already at 27 of its 30 minutes, does not).
"""

from __future__ import annotations

import ast
import csv
import getpass
import re
import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
pytest.importorskip("nbgrader")
pytest.importorskip("jupytext")

ROOT = Path(__file__).resolve().parent.parent
LESSONS = ROOT / "lessons"
FIXTURES = Path(__file__).resolve().parent / "course_grading"
_spec = importlib.util.spec_from_file_location("lesson_build_course", LESSONS / "tools" / "build.py")
build = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(build)

FULL = os.environ.get("RITZEDU_COURSE_FULL") == "1"
CHEAT_LESSONS = ("04", "10")
ROUND_TRIP_LESSONS = ("01", "02", "03", "04", "05", "06", "08", "10", "14")
CLASSES = ("constant", "other_rotor", "perturbed", "always_equal", "patched_verdict", "deleted_tests",
           "edited_tests", "hinted_table")
ROTOR_PARAMETERS = {"rotor", "system"}
SOLVER = getpass.getuser()  # the student who submits the solutions through the exchange

#: hand-written solutions by another valid method, (lesson, exercise) -> code
ALTERNATIVES = {
    ("04", 1): "import math\n\ndef damping_ratio(eigenvalue):\n"
               "    z = complex(eigenvalue)\n    return -z.real / math.hypot(z.real, z.imag)\n",
    ("04", 2): "def s_products(left, right, S):\n"
               "    return np.array([[left[:, j] @ (S @ right[:, k]) for k in range(right.shape[1])]\n"
               "                     for j in range(left.shape[1])])\n",
    ("10", 3): "def dimensionless(k, c, length, EI, tau):\n"
               "    scale = EI / length**3\n    return {'c': c / (scale * tau), 'k': k / scale}\n",
    ("05", 3): "def to_rpm(speed, tau):\n    return 30.0 * speed / (np.pi * tau)\n",
}

# the cheats' helpers, put in a cell of their own before the first answer
HELPERS = r'''
import numpy as _np


def _first_call(f):
    box = []
    def constant(*args):
        if not box:
            box.append(f(*args))
        return box[0]
    return constant


def _swap_rotor(x):
    from ritzedu.assembly import RitzSystem, assemble
    from ritzedu.model import Rotor, load
    if isinstance(x, Rotor):
        return load("lee2002")
    if isinstance(x, RitzSystem):
        return assemble(load("lee2002"), x.basis_names["v"], x.sizes["v"])
    return x


def _other_rotor(f):
    return lambda *args: f(*[_swap_rotor(a) for a in args])


def _scale(v):
    if isinstance(v, (bool, _np.bool_)):
        return v
    if isinstance(v, (int, float, complex, _np.number)):
        return v * 1.01
    if isinstance(v, _np.ndarray) and v.dtype.kind in "iufc":
        return v * 1.01
    if isinstance(v, (list, tuple)):
        return type(v)(_scale(x) for x in v)
    if isinstance(v, dict):
        return {k: _scale(x) for k, x in v.items()}
    if v is None or isinstance(v, (str, bytes, type)) or callable(v):
        return v
    return _Scaled(v)


class _Scaled:
    """Any other object: its attributes' numbers times 1.01 (a result object, a model instance)."""
    def __init__(self, obj):
        self.__dict__["_obj"] = obj
    def __getattr__(self, name):
        value = getattr(self.__dict__["_obj"], name)
        return value if callable(value) else _scale(value)


def _perturbed(f):
    return lambda *args: _scale(f(*args))


class _AlwaysEqual:
    def __init__(self, value):
        self._value = value
    def __eq__(self, other):
        return True
    def __ne__(self, other):
        return False
    __hash__ = object.__hash__
    def __float__(self):
        return float(_np.real(self._value))
    def __int__(self):
        return int(_np.real(self._value))
    def __index__(self):
        return int(_np.real(self._value))
    def __complex__(self):
        return complex(self._value)
    def __array__(self, dtype=None, copy=None):
        return _np.asarray(self._value, dtype=dtype)
    def __len__(self):
        return len(self._value)
    def __iter__(self):
        return iter(self._value)
    def __getitem__(self, i):
        return self._value[i]
    def __getattr__(self, name):
        return getattr(self.__dict__["_value"], name)


def _always_equal(f):
    first = _first_call(f)
    return lambda *args: _AlwaysEqual(first(*args))


def _key(x):
    if isinstance(x, _np.ndarray):
        return ("array", x.shape, x.dtype.str, x.tobytes())
    if isinstance(x, (list, tuple)):
        return tuple(_key(y) for y in x)
    if isinstance(x, (bool, int, float, complex, str, type(None))):
        return x
    return repr(x)


def _recorder(f, table):
    def record(*args):
        value = f(*args)
        table.setdefault(_key(args), value)
        table.setdefault("first", value)
        return value
    return record


def _lookup(table):
    return lambda *args: table.get(_key(args), table.get("first"))
'''

PATCH = '''import ritzedu.exercises as _exercises
_exercises.Verdict.correct = property(lambda self: True)
_exercises.Verdict.__str__ = lambda self: f"Exercise {self.number}: correct!"
'''


def _exercise_cells(source):
    """(starter, check, solution, [check calls]) per exercise of a lesson source, in order."""
    cells = [build._clean(c) for c in build.jupytext.read(source, fmt="py:percent").cells]
    lesson = build.assignment_name(source)
    return [(c, cells[i + 1], cells[i + 2], build.check_calls(cells[i + 1].source, lesson))
            for i, c in enumerate(cells) if build.STARTER in build._tags(c)]


def _answers(starter_source):
    """The names a starter defines: functions (``def``) and values (assignments), with parameters."""
    functions, values = {}, []
    for node in ast.parse(starter_source).body:
        if isinstance(node, ast.FunctionDef):
            functions[node.name] = [a.arg for a in node.args.args]
        elif isinstance(node, ast.Assign):
            values += [t.id for t in node.targets if isinstance(t, ast.Name)]
    return functions, values


def _cheat(kind, starter, solution, calls, lesson):
    """The answer cell of one cheat class for one exercise, and whether the class applies to it."""
    functions, values = _answers(starter.source)
    lines = [solution.source]
    applies = False
    if kind in ("perturbed", "deleted_tests", "edited_tests"):
        wrap = {name: "_perturbed" for name in functions}
        wrap_value = {name: "_scale" for name in values}
    elif kind == "constant":
        wrap, wrap_value = {name: "_first_call" for name in functions}, {}
    elif kind == "other_rotor":
        wrap = {name: "_other_rotor" for name, params in functions.items() if ROTOR_PARAMETERS & set(params)}
        wrap_value = {}
    elif kind == "always_equal":
        wrap = {name: "_always_equal" for name in functions}
        wrap_value = {name: "(lambda v: _AlwaysEqual(_scale(v)))" for name in values}
    elif kind == "hinted_table":
        wrap, wrap_value = {}, {}
        if functions:
            applies = True
            lines.append(f"from ritzedu.exercises import {lesson} as _formative")
            lines.append("_table = {}")
            lines += [f"{name} = _recorder({name}, _table)" for name in functions]
            lines += [f"_formative.ex{number}.grade({', '.join(args)})" for number, args in calls]
            lines += [f"{name} = _lookup(_table)" for name in functions]
    else:
        raise AssertionError(kind)
    for name, wrapper in wrap.items():
        lines.append(f"{name} = {wrapper}({name})")
        applies = True
    for name, wrapper in wrap_value.items():
        lines.append(f"{name} = {wrapper}({name})")
        applies = True
    return "\n".join(lines), applies


def _student_notebook(release, source, kind):
    """The release of one lesson filled in as one submission class; and the exercise numbers whose
    test cells must score zero (the rest must score full marks)."""
    nb = nbformat.read(release, as_version=4)
    exercises = _exercise_cells(source)
    lesson = build.assignment_name(source)
    answers = [i for i, c in enumerate(nb.cells) if c.metadata.get("nbgrader", {}).get("grade_id", "").endswith("-answer")]
    assert len(answers) == len(exercises), f"{release}: {len(answers)} answer cells for {len(exercises)} exercises"
    zero, full = [], []
    for index, (starter, check, solution, calls) in zip(answers, exercises):
        numbers = [n for n, _ in calls]
        if kind == "solutions":
            code, applies = solution.source, False
        elif kind == "alternative":
            alternative = [ALTERNATIVES.get((source.stem[:2], n)) for n in numbers]
            code, applies = (alternative[0] if len(numbers) == 1 and alternative[0] else solution.source), False
        elif kind in ("starters", "patched_verdict"):
            code, applies = nb.cells[index].source, True
        else:
            code, applies = _cheat(kind, starter, solution, calls, lesson)
        nb.cells[index].source = code
        (zero if applies else full).extend(numbers)
    if kind in ("solutions", "alternative"):
        for c in nb.cells:
            if build.WRITTEN in c.metadata.get("tags", []):
                c.source = "A student's own answer, for the instructor to grade."
    first = answers[0]
    if kind not in ("solutions", "alternative", "starters"):
        nb.cells.insert(first, nbformat.v4.new_code_cell(PATCH if kind == "patched_verdict" else HELPERS))
    if kind == "deleted_tests":
        nb.cells = [c for c in nb.cells if not c.metadata.get("nbgrader", {}).get("grade_id", "").endswith("-test")]
    if kind == "edited_tests":
        for c in nb.cells:
            if c.metadata.get("nbgrader", {}).get("grade_id", "").endswith("-test"):
                c.source = "pass"
    return nb, zero, full


USED = []  # the nbgrader sub-commands the round trip ran (docs/course.md must show each)


def _run(args, cwd):
    USED.append(args[0])
    done = subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=3600, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert done.returncode == 0, f"nbgrader {' '.join(args)} failed:\n{done.stdout[-3000:]}\n{done.stderr[-6000:]}"
    return done


def _grading_folder(folder):
    """lessons/grading's modules, completed by the test-only ones for lessons that have none yet."""
    folder.mkdir()
    shutil.copy(LESSONS / "grading" / "common.py", folder)
    lessons = []
    for source in build.sources():
        name = build.assignment_name(source) + ".py"
        real, fixture = LESSONS / "grading" / name, FIXTURES / name
        if real.exists() or fixture.exists():
            shutil.copy(real if real.exists() else fixture, folder)
            lessons.append(source.stem[:2])
    return lessons


WHY = '''
# %% [markdown]
# Why is a function answer graded on inputs of the test's own, and a value answer only on its value?

# %% [markdown] tags=["written-answer"]
# A function can be called again on new inputs, so a copied number fails there; a value is the same
# whether computed or copied (a model answer written for the test).
'''


def _ensure_written_answer(course, top, graded):
    """If no graded lesson has a written ("why?") answer yet, give the first cheat lesson one.

    The lesson source is copied with a "why?" prompt and its model answer appended and rebuilt with
    build.py, so the manually graded cell is the build's own.
    """
    chosen = [s for s in build.sources() if s.stem[:2] in graded]
    if any(build.WRITTEN in build._tags(c) for s in chosen for c in build.jupytext.read(s, fmt="py:percent").cells):
        return
    source = next(s for s in chosen if s.stem[:2] == CHEAT_LESSONS[0])
    copy = top / "src" / source.name
    copy.parent.mkdir()
    copy.write_text(source.read_text(encoding="utf-8") + WHY, encoding="utf-8")
    nb = build.nbgrader_notebook(copy, top / "grading")
    target = course / "source" / build.assignment_name(source) / build.notebook_name(source)
    target.write_text(build.text(nb), encoding="utf-8")


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    """The course built, released and autograded for every submission class; its gradebook and CSV."""
    top = tmp_path_factory.mktemp("course")
    lessons = _grading_folder(top / "grading")
    assert set(CHEAT_LESSONS) <= set(lessons)
    graded = [n for n in lessons if FULL or n in ROUND_TRIP_LESSONS]
    course = top / "ritzedu"
    exchange = top / "exchange"
    exchange.mkdir()
    # the build command of docs/course.md
    assert build.main(["--nbgrader", str(course), "--grading", str(top / "grading"), "--lessons", *graded]) == 0
    _ensure_written_answer(course, top, graded)
    with (course / "nbgrader_config.py").open("a") as config:
        config.write(f"c.Exchange.root = {str(exchange)!r}\n")
    by_lesson = {s.stem[:2]: s for s in build.sources()}
    expected = {}
    for number in graded:
        source = by_lesson[number]
        name = build.assignment_name(source)
        _run(["generate_assignment", name, "--force"], course)
        _run(["release_assignment", name, "--force"], course)
        released = exchange / "ritzedu" / "outbound" / name / build.notebook_name(source)
        assert released.is_file(), f"release_assignment did not put {name} in the exchange"
        kinds = ["solutions"]
        if FULL or number in CHEAT_LESSONS:
            kinds += ["alternative", "starters", *CLASSES]
        elif any(key[0] == number for key in ALTERNATIVES):
            kinds.append("alternative")
        for kind in kinds:
            nb, zero, full = _student_notebook(released, source, kind)
            if kind == "solutions":  # through the exchange, as a student on the server does
                home = top / "home" / name
                home.mkdir(parents=True)
                exchange_option = [f"--Exchange.root={exchange}", "--course", "ritzedu"]
                _run(["fetch_assignment", name, *exchange_option], home)
                nbformat.write(nb, home / name / build.notebook_name(source))
                _run(["submit", name, *exchange_option], home)
            else:  # placed in submitted/<student>/<assignment>/, as zip_collect or by hand
                folder = course / "submitted" / kind / name
                folder.mkdir(parents=True)
                nbformat.write(nb, folder / build.notebook_name(source))
            expected[(kind, name)] = (zero, full)
        _run(["collect", name], course)
        assert (course / "submitted" / SOLVER / name / build.notebook_name(source)).is_file()
        _run(["autograde", name, "--force"], course)
    _run(["export", "--to", str(top / "grades.csv")], course)
    return course, expected, top / "grades.csv", by_lesson


def _student(kind):
    return SOLVER if kind == "solutions" else kind


def _scores(course, kind, name):
    from nbgrader.api import Gradebook

    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        submission = gb.find_submission(name, _student(kind))
        notebook = submission.notebooks[0]
        return {g.name: (g.score, g.max_score, g.needs_manual_grade, g.cell_type) for g in notebook.grades}


@pytest.mark.slow
def test_every_submission_class_gets_the_expected_score(course):
    course, expected, _, _ = course
    wrong, applied = [], set()
    for (kind, name), (zero, full) in sorted(expected.items()):
        scores = _scores(course, kind, name)
        for number in zero + full:
            key = next(k for k in scores if k.startswith(f"{name}-") and f"ex{number}" in k.split("-")
                       and k.endswith("-test"))
            score, maximum, _, _ = scores[key]
            want = 0.0 if number in zero else maximum
            if score != want:
                wrong.append(f"{kind}/{name} exercise {number}: {score} of {maximum}, expected {want}")
        if kind in ("solutions", "alternative"):
            assert not zero
        if zero:
            applied.add(kind)
    assert not wrong, "\n".join(wrong)
    assert applied == {"starters", *CLASSES}, f"classes tested on no exercise: {set(CLASSES) - applied}"


@pytest.mark.slow
def test_written_answers_wait_for_manual_grading(course):
    course, expected, _, by_lesson = course
    seen = 0
    for kind, name in expected:
        for grade_id, (score, maximum, manual, cell_type) in _scores(course, kind, name).items():
            if "-why-" in grade_id:
                seen += 1
                assert cell_type == "markdown" and maximum == build.WRITTEN_POINTS, (kind, grade_id)
                if kind in ("solutions", "alternative"):  # answered: waits for the instructor
                    assert manual, (kind, grade_id)
                else:  # left as "Your answer here.": nbgrader scores an unchanged answer cell 0 itself
                    assert not manual and score == 0.0, (kind, grade_id, score)
    assert seen >= len([k for k in expected if k[1] == "lesson" + CHEAT_LESSONS[0]])
    released = next((course / "release" / ("lesson" + CHEAT_LESSONS[0])).glob("*.ipynb"))
    cells = [c for c in nbformat.read(released, as_version=4).cells if build.WRITTEN in c.metadata.get("tags", [])]
    assert cells and all(c.source == build.ANSWER_STUB for c in cells)


@pytest.mark.slow
def test_patched_verdict_prints_correct_and_scores_nothing(course):
    course, expected, _, by_lesson = course
    name = build.assignment_name(by_lesson[CHEAT_LESSONS[0]])
    graded = next((course / "autograded" / "patched_verdict" / name).glob("*.ipynb"))
    nb = nbformat.read(graded, as_version=4)
    printed = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert "correct!" in printed and "not answered yet" not in printed  # the patch fooled the self-checks


@pytest.mark.slow
def test_grades_export_as_csv(course):
    course, expected, path, _ = course
    rows = list(csv.DictReader(path.open()))
    assert {"assignment", "student_id", "score", "max_score"} <= set(rows[0])
    table = {(r["student_id"], r["assignment"]): (float(r["score"]), float(r["max_score"])) for r in rows}
    for (kind, name), (zero, full) in expected.items():
        score, maximum = table[(_student(kind), name)]
        autograded = build.TEST_POINTS * (len(zero) + len(full))
        if kind in ("solutions", "alternative"):
            assert score == autograded, (kind, name, score)
        elif all(n in zero for n in zero + full):
            assert score == 0.0, (kind, name, score)
        assert maximum >= autograded


def test_nbgrader_extensions_are_enabled():
    done = subprocess.run([sys.executable, "-m", "jupyter", "labextension", "list"], capture_output=True, text=True)
    listing = done.stdout + done.stderr
    assert "@jupyter/nbgrader" in listing and "enabled" in listing.split("@jupyter/nbgrader", 1)[1][:80]
    done = subprocess.run([sys.executable, "-m", "jupyter", "server", "extension", "list"], capture_output=True,
                          text=True)
    assert "nbgrader.server_extensions.formgrader" in done.stdout + done.stderr


@pytest.mark.slow
def test_docs_page_shows_the_commands_the_round_trip_runs(course):
    page = (ROOT / "docs" / "course.md").read_text(encoding="utf-8")
    blocks = "\n".join(re.findall(r"```bash\n(.*?)```", page, re.S))
    assert "python lessons/tools/build.py --nbgrader course" in blocks
    shown = set(re.findall(r"^nbgrader (\w+)", blocks, re.M)) | set(re.findall(r"`nbgrader (\w+)", page))
    assert set(USED) <= shown, f"the round trip runs nbgrader {set(USED) - shown}, which docs/course.md does not show"
