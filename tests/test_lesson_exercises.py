"""Every exercise check of every lesson rejects trivial answers with a hint and accepts the solution.

Each lesson source (``lessons/src/NN_*.py``) is run in this process, cell by cell (matplotlib without a
display). At each exercise, with the names the starter cell assigns:

* the unedited starter is reported "not answered yet";
* trivial answers are rejected with a hint: the constants 0, 1 and True, functions that return them,
  and, per exercise, the values the prompt quotes or the lesson prints (``PROMPT`` below) - as values and
  as functions returning them;
* the solution cell is accepted ("correct").

The checks live in ``ritzedu.exercises.lessonNN`` and recompute from the student's function on a second
rotor or on inputs of their own, which is why a typed-in number cannot pass. The kernel run of
``tests/test_lessons.py`` checks the same solutions again in a fresh Jupyter kernel.
"""

import ast
import functools
import os
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

jupytext = pytest.importorskip("jupytext")
pytest.importorskip("ipywidgets")

LESSONS = Path(__file__).resolve().parent.parent / "lessons"
SOURCES = sorted((LESSONS / "src").glob("[0-9][0-9]_*.py"))
CALL = re.compile(r"^(lesson\d\d)\.(ex\d+)\((.*)\)\s*$", re.M)


def const(value):
    """A student's function that ignores its inputs."""
    return lambda *args, **kwargs: value


# values quoted in the prompt or printed by the lesson, which a student could type in without any work
PROMPT = {
    ("01", 1): [{"kinetic_energy_z": const(0.5 * (1 + 0.4775))}, {"kinetic_energy_z": const(0.5)}],
    ("01", 2): [{"shear_energy": const(2738.0 / 2)}, {"shear_energy": const(0.5)}],
    ("01", 3): [{"bearing_force": const(np.array([-0.5, -6.0]))}, {"bearing_force": const(np.array([0.5, 6.0]))}],
    ("02", 1): [{"flexible_values": lambda n, x: np.full((len(x), n - 2), 2.0)},
                {"flexible_values": lambda n, x: np.full((2, 38), 2.0)}],
    ("02", 2): [{"first_failure": const(14)}, {"first_failure": const(12)}, {"first_failure": const(12.0)}],
    ("02", 3): [{"gram": lambda n, points: np.eye(n)}, {"gram": const(0.0)}],
    ("03", 1): [{"gyro_bar": const(True)}, {"gyro_bar": lambda s: 0.5 * 0.02499**2 * np.eye(10)}],
    ("03", 2): [{"bearing_ww": lambda s: np.zeros((10, 10))}, {"bearing_ww": lambda s: 651.9 * np.eye(10)}],
    ("03", 3): [{"count_zero": const(4)}, {"count_zero": const(0)},
                {"count_zero": lambda A: 4 if A.shape == (40, 40) and not np.linalg.matrix_rank(A) == 40 else 0}],
    ("04", 1): [{"damping_ratio": const(0.13334668)}, {"damping_ratio": const(0.0)}],
    ("04", 2): [{"s_products": lambda left, right, S: np.eye(right.shape[1])}, {"s_products": const(1.0)}],
    ("04", 3): [{"undamped": lambda r: r, "max_real_part": const(0.0)},
                {"undamped": lambda r: r.with_bearing(0, cyy=0.0, czz=0.0).with_bearing(1, cyy=0.0, czz=0.0),
                 "max_real_part": const(1e-9)}],
    ("05", 1): [{"rest_frequencies": const((1.0, 1.0))}, {"rest_frequencies": const((4.04671874, 4.04671874))}],
    ("05", 2): [{"speeds_at": const(np.array([4.10186223, 4.19848435, 30.00972108, 33.02183704, 33.50038889,
                                               42.8027138]))}, {"speeds_at": const(600.0)}],
    ("05", 3): [{"to_rpm": const(24056.704974896827)}, {"to_rpm": lambda speed, tau: speed / tau}],
    ("06", 1): [{"zeta_from_delta": lambda d: d / (2 * np.pi)}, {"zeta_from_delta": const(0.12239436532972424)}],
    ("06", 2): [{"onset_for": const(1.8239696190821921)}, {"onset_for": const(None)}, {"onset_for": const(40.0)}],
    ("06", 3): [{"internal_onset": const(4.09059850717967)}, {"internal_onset": const(None)}],
    ("07", 1): [{"terms_to_stay": const(10)}, {"terms_to_stay": const(None)}, {"terms_to_stay": const(9)},
                {"terms_to_stay": lambda study, name, tol: next(
                    (int(n) for n, e in zip(study.terms, np.nanmax(study.errors(name), axis=1)) if e < tol), None)}],
    ("07", 2): [{"cantilever_frequency": const(3.516)}, {"cantilever_frequency": const(1.8751041**2)}],
    ("07", 3): [{"explorer_speeds": const(np.array([4.035437, 4.180503, 27.150559, 30.765365, 33.76438, 41.819308]))},
                {"explorer_speeds": lambda explorer, n: explorer.study[explorer.values()["bases"][0]]
                 .speeds[explorer.values()["bases"][0]][-1]}],
    ("08", 1): [{"tilt": const(-87.76988792378359)}, {"tilt": lambda V, W: np.degrees(np.angle(V + 1j * W))}],
    ("08", 2): [{"orbit_radii": const((1.0, 0.0))}, {"orbit_radii": const((0.9652424492976853, 0.8722047057684031))}],
    ("08", 3): [{"show_critical": const("forward")}, {"show_critical": const("backward")},
                {"show_critical": lambda viewer, critical, j: viewer.shape.whirl}],
    ("09", 1): [{"disk_amplitude": const(0.0938972774452754)}, {"disk_amplitude": const(1e-3)}],
    ("09", 2): [{"smallest_k": const(12)}, {"smallest_k": const(8)}, {"smallest_k": const(20)},
                {"smallest_k": const(None)}],
    ("09", 3): [{"peaks_at": const(np.array([4.0, 4.2]))}, {"peaks_at": const(0.25)},
                {"peaks_at": lambda explorer, x: explorer.peaks}],
    ("10", 1): [{"spring": 50.0}, {"spring": const((50.0 * np.eye(2), np.zeros((2, 2))))}],
    ("10", 2): [{"stability_with_swirl": const(0.4)}, {"stability_with_swirl": const(12.4863)}],
    ("10", 3): [{"dimensionless": const({"k": 67.5, "c": 1.6875})}, {"dimensionless": const({"k": 2e7, "c": 800.0})}],
    ("11", 1): [{"largest_n": const(6)}, {"largest_n": const(7)}, {"largest_n": const(12)}],
    ("11", 2): [{"shape_error": const("basis family 'short' returned 3 functions, expected 4")},
                {"shape_error": const(None)}],
    ("11", 3): [{"speeds_with": const(np.array([4.035437, 4.180503, 27.150559, 30.765365, 33.76438, 41.819308]))}],
    ("12", 1): [{"linear_sigma": lambda sens, sigmas: np.zeros(len(sens.speeds))},
                {"linear_sigma": lambda sens, sigmas: np.abs(sens.derivatives).sum(axis=1)}],
    ("12", 2): [{"most_influential": const(p)} for p in
                ("bearings[0].kyy", "bearings[1].kyy", "bearings[1].kzz", "disks[0].mass_ratio")],
    ("13", 1): [{"mass_matrix": lambda psi: __import__("sympy").eye(4 * len(psi))},
                {"mass_matrix": lambda psi: __import__("sympy").eye(4 * len(psi)) * 1.4775},
                # every shaft integral taken as a delta: right for an orthonormal basis only (disk terms kept)
                {"mass_matrix": lambda psi, sp=__import__("sympy"): (lambda at, x, mu, r, rT: sp.diag(
                    sp.eye(len(psi)) + mu * at * at.T, r**2 / 4 * sp.eye(len(psi)) + mu * rT**2 * at * at.T,
                    sp.eye(len(psi)) + mu * at * at.T, r**2 / 4 * sp.eye(len(psi)) + mu * rT**2 * at * at.T))(
                    sp.Matrix([p.subs(sp.Symbol("x", real=True), sp.Symbol("x_d", real=True)) for p in psi]),
                    *sp.symbols("x mu_d r r_T", real=True))}],
    ("13", 2): [{"bearing_block": lambda psi, xb, k: __import__("sympy").zeros(len(psi))},
                {"bearing_block": lambda psi, xb, k: k * __import__("sympy").eye(len(psi))}],
    ("14", 1): [{"to_micrometres": lambda a, rotor: a * 0.8 * 1e6}, {"to_micrometres": const(275.73066218531324)}],
    ("14", 2): [{"first_critical_hz": const(61.18)}, {"first_critical_hz": lambda text: 6.3419 / (2 * np.pi * 0.0165)}],
    ("15", 1): [{"shaft_mass_kg": const(190.080431893578)}, {"shaft_mass_kg": const(190.1)},
                {"shaft_mass_kg": lambda r: r.scales.tau ** 2 * r.scales.flexural_rigidity / r.scales.length ** 3}],
    ("15", 2): [{"frequency_error": const(0.004831052055545237)}, {"frequency_error": const(4.83e-3)}],
    ("15", 3): [{"highest_peak_rpm": const(5588.411531186202)},
                {"highest_peak_rpm": lambda system, at, low, high: 60 * 12.9441 / (2 * np.pi * system.rotor.scales.tau)}],
}
GENERIC = [0.0, 1.0, True, const(0.0), const(1.0), const(True)]


def _assigned(source):
    """Names a starter cell defines (functions, classes, assignment targets), in order."""
    names = []
    for node in ast.parse(source).body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.append(node.name)
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                for elt in getattr(target, "elts", [target]):
                    names.append(elt.id)
    return names


def _grade(check_source, ns):
    """The Verdict of a check cell in namespace ``ns`` (its imports run, its call graded, nothing printed)."""
    match = CALL.search(check_source)
    assert match, f"a check cell must call lessonNN.exK(...):\n{check_source}"
    exec(check_source[:match.start()], ns)
    return eval(f"{match.group(1)}.{match.group(2)}.grade({match.group(3)})", ns)


@functools.lru_cache(maxsize=None)
def _run(source):
    """Run one lesson in this process; at each exercise record (number, names, answer label, verdict)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    import ritzedu as rz

    cells = jupytext.read(source, fmt="py:percent").cells
    records, ns, number = [], {"__name__": "__main__"}, 0
    before = {kind: set(getattr(rz, kind).available()) for kind in ("bases", "bearings")}
    cwd = os.getcwd()
    os.chdir(LESSONS)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            for i, cell in enumerate(cells):
                tags = cell.metadata.get("tags", [])
                if cell.cell_type != "code" or "exercise-check" in tags:
                    continue
                if "exercise-solution" in tags:
                    exec(cell.source, ns)
                    records.append((number, names, "solution", _grade(cells[i - 1].source, ns)))
                    continue
                exec(cell.source, ns)
                if "exercise-starter" in tags:
                    number += 1
                    names = _assigned(cell.source)
                    check = cells[i + 1].source
                    records.append((number, names, "starter", _grade(check, dict(ns))))
                    for value in GENERIC:
                        records.append((number, names, f"every answer = {value!r}",
                                        _grade(check, {**ns, **{n: value for n in names}})))
                    for answer in PROMPT.get((source.name[:2], number), []):
                        records.append((number, names, f"prompt value {answer}", _grade(check, {**ns, **answer})))
                plt.close("all")
    finally:
        os.chdir(cwd)
        plt.close("all")
        for kind, names in before.items():  # forget what the lesson registered for its session
            for name in set(getattr(rz, kind).available()) - names:
                rz.registry.unregister(kind, name)
    return records


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem[:2])
def test_every_exercise_has_prompt_values_to_try(source):
    numbers = {n for n, *_ in _exercise_numbers(source)}
    assert numbers, f"{source.name} has no exercises"
    missing = sorted(n for n in numbers if (source.name[:2], n) not in PROMPT)
    assert not missing, f"{source.name}: exercises {missing} have no trivial answers in PROMPT"


def _exercise_numbers(source):
    cells = jupytext.read(source, fmt="py:percent").cells
    starters = [c for c in cells if "exercise-starter" in c.metadata.get("tags", [])]
    return [(n, _assigned(c.source)) for n, c in enumerate(starters, 1)]


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem[:2])
def test_unedited_starters_are_not_answered(source):
    for number, names, label, verdict in _run(source):
        if label == "starter":
            assert verdict.status == "unanswered", f"{source.name} exercise {number}: the starter gives {verdict}"
            assert "not answered yet" in str(verdict)


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem[:2])
def test_trivial_answers_are_rejected_with_a_hint(source):
    tried = 0
    for number, names, label, verdict in _run(source):
        if label not in ("starter", "solution"):
            tried += 1
            assert verdict.status == "hint", f"{source.name} exercise {number} ({', '.join(names)}): {label} gives {verdict}"
            assert len(verdict.message) > 10, f"{source.name} exercise {number}: {label} is rejected without a hint"
    assert tried >= len(GENERIC) * len(_exercise_numbers(source))


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem[:2])
def test_solutions_are_accepted(source):
    solutions = [(n, v) for n, _, label, v in _run(source) if label == "solution"]
    assert len(solutions) == len(_exercise_numbers(source)) >= 2
    for number, verdict in solutions:
        assert verdict.correct, f"{source.name} exercise {number}: the solution gives {verdict}"
