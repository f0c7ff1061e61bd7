"""The hidden tests of lessons 11-15 (``lessons/grading/lessonNN.py``) grade the way an instructor needs.

Each hidden test gets the lesson's own solution (taken from its ``exercise-solution`` cell: it must pass),
a right answer reached by another valid method (it must pass), and every class of cheat the issue
lists (each must raise ``Wrong``): a constant copied from the lesson's printed output, the right answer
for the lesson's rotor / basis / rig when the test asks about another, a 1 % perturbation, an
always-equal object (``__eq__`` always True, ``__float__`` / ``__array__`` giving the lesson's value), a
float (or ndarray) subclass of the lesson's value, and a hard-coded table of the self-check's inputs.

The references inside the hidden tests are stated in each module's docstring (closed forms, exact
sympy integrals, the layers' geometry, or the quantity the prompt defines computed for the test's own
rotors).
"""

import ast
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "lessons"))

from grading import common, lesson11, lesson12, lesson13, lesson14, lesson15  # noqa: E402

Wrong = common.Wrong
jupytext = pytest.importorskip("jupytext")


@pytest.fixture(autouse=True)
def _one_blas_thread(single_blas_thread):
    yield


def solutions(number, **names):
    """The functions defined by lesson ``number``'s solution cells, with the lesson's globals ``names``."""
    source = next((ROOT / "lessons" / "src").glob(f"{number}_*.py"))
    ns = dict(names)
    for cell in jupytext.read(source, fmt="py:percent").cells:
        if "exercise-solution" in cell.metadata.get("tags", []):
            tree = ast.parse(cell.source)
            tree.body = [node for node in tree.body if isinstance(node, ast.FunctionDef)]
            exec(compile(tree, str(source), "exec"), ns)
    return ns


class AlwaysEqual:
    """Equal to everything; converts to the lesson's value."""

    def __init__(self, value):
        self.value = value

    def __eq__(self, other):
        return True

    __hash__ = None

    def __float__(self):
        return float(np.asarray(self.value, dtype=float).reshape(-1)[0])

    def __int__(self):
        return int(self.__float__())

    def __index__(self):
        return int(self.__float__())

    def __array__(self, dtype=None, copy=None):
        return np.asarray(self.value, dtype=dtype)

    def __str__(self):
        return str(self.value)


class FloatEqual(float):
    def __eq__(self, other):
        return True

    __hash__ = float.__hash__


class StrEqual(str):
    def __eq__(self, other):
        return True

    __hash__ = str.__hash__


class ArrayEqual(np.ndarray):
    def __eq__(self, other):
        return np.ones(np.shape(self), dtype=bool)


def array_subclass(value):
    return np.asarray(value, dtype=float).view(ArrayEqual)


def const(value):
    return lambda *args, **kwargs: value


def wrong(exercise, *args):
    with pytest.raises(Wrong):
        exercise(*args)


def cheats(value, perturbed, lesson_answer, table):
    """The cheat classes for a function-valued answer: (label, function)."""
    array_like = np.ndim(value) > 0
    return [("constant copied from the output", const(value)),
            ("right for the lesson's inputs only", lesson_answer),
            ("1 % perturbation", perturbed),
            ("always-equal object", const(AlwaysEqual(value))),
            ("subclass", const(array_subclass(value) if array_like else FloatEqual(value))),
            ("table of the self-check's inputs", table)]


# --- lesson 11 ----------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def s11():
    import ritzedu as rz
    from ritzedu import testing

    return solutions("11", np=np, rz=rz, testing=testing, rotor=rz.load("lee2002"))


def test_11_1_solution_and_another_method_pass(s11):
    lesson11.ex1(s11["largest_n"])

    def by_eigenvalues(limit):  # another valid method: the symmetric matrix's eigenvalue ratio, counting up
        from scipy.linalg import hilbert, eigvalsh

        n = 2
        while n < 12:
            H = hilbert(n + 1)
            e = eigvalsh(H / np.sqrt(np.outer(np.diag(H), np.diag(H))))
            if e[-1] / e[0] > limit:
                break
            n += 1
        return n

    lesson11.ex1(by_eigenvalues)


def test_11_1_cheats_fail(s11):
    table = {1e8: 6, 1e4: 4, 1e12: 9}
    for label, answer in cheats(6, const(6.06), const(6), lambda limit: table.get(limit, 6)) + [
            ("off by one", lambda limit: s11["largest_n"](limit) + 1)]:
        wrong(lesson11.ex1, answer)


def test_11_2_solution_passes_and_cheats_fail(s11):
    lesson11.ex2(s11["shape_error"], None)
    printed = "basis family 'short' returned 3 functions, expected 4"
    faked = lambda family, n: f"basis family '{family.name}' returned {n - 1} functions, expected {n}"
    for label, answer in [("constant", const(printed)), ("None", const(None)), ("the printed form", faked),
                          ("always-equal", const(AlwaysEqual(printed))), ("str subclass", const(StrEqual(printed))),
                          ("table", lambda family, n: {("short", 4): printed}.get((family.name, n), None))]:
        wrong(lesson11.ex2, answer, None)


def test_11_3_solution_passes_and_cheats_fail(s11):
    import ritzedu as rz

    lesson11.ex3(s11["speeds_with"])
    legendre = np.array([4.035437, 4.180503, 27.150559, 30.765365, 33.76438, 41.819308])
    table = {"legendre": legendre}
    rotor = rz.load("lee2002")
    lesson_family = lambda family: rz.campbell(rz.assemble(rotor, "legendre", 10), max_speed=50.0,
                                               count=26).critical_speeds().speeds
    for label, answer in cheats(legendre, lambda family: 1.01 * s11["speeds_with"](family), lesson_family,
                                lambda family: table.get(family, legendre)):
        wrong(lesson11.ex3, answer)


# --- lesson 12 ----------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def s12():
    lesson12._sensitivities()          # once for the module
    return solutions("12", np=np)


LESSON_SIGMA = np.array([0.0052005, 0.0036619, 0.22551697, 0.07149333, 0.18976247, 0.06076686])


def test_12_1_solution_and_another_method_pass(s12):
    lesson12.ex1(s12["linear_sigma"])
    # another valid method: the square root of the diagonal of J Sigma J^T
    lesson12.ex1(lambda sens, sigmas: np.sqrt(np.diag(
        sens.derivatives @ np.diag([sigmas[p] ** 2 for p in sens.parameters]) @ sens.derivatives.T)))


def test_12_1_cheats_fail(s12):
    lesson = s12["linear_sigma"]
    for label, answer in cheats(LESSON_SIGMA, lambda sens, sigmas: 1.01 * lesson(sens, sigmas),
                                lambda sens, sigmas: LESSON_SIGMA[:len(sens.speeds)],
                                lambda sens, sigmas: LESSON_SIGMA) + [
            ("sum instead of root-sum-square", lambda sens, sigmas: np.abs(
                sens.derivatives * np.array([sigmas[p] for p in sens.parameters])).sum(axis=1))]:
        wrong(lesson12.ex1, answer)


def test_12_2_solution_and_another_method_pass(s12):
    lesson12.ex2(s12["most_influential"])

    def by_sorting(sens, index, tolerances):  # another valid method: sort the parameters by their effect
        return sorted(sens.parameters, key=lambda p: -abs(sens.derivatives[index, sens.parameters.index(p)])
                      * tolerances[p])[0]

    lesson12.ex2(by_sorting)


def test_12_2_cases_have_clear_winners():
    cases = lesson12._ranking_cases()
    assert len(cases) >= 10 and len({w for *_, w in cases}) >= 3


def test_12_2_cheats_fail(s12):
    for path in ("bearings[0].kyy", "bearings[1].kyy", "bearings[1].kzz", "disks[0].mass_ratio"):
        wrong(lesson12.ex2, const(path))
        wrong(lesson12.ex2, const(StrEqual(path)))
        wrong(lesson12.ex2, const(AlwaysEqual(path)))
    # the derivative alone (the tolerances ignored) and the signed derivative
    wrong(lesson12.ex2, lambda sens, index, tol: sens.parameters[int(np.argmax(np.abs(sens.derivatives[index])))])
    wrong(lesson12.ex2, lambda sens, index, tol: sens.parameters[int(np.argmax(
        sens.derivatives[index] * np.array([tol[p] for p in sens.parameters])))])


# --- lesson 13 ----------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def s13():
    import sympy as sp

    x = sp.Symbol("x", real=True)
    r, mu, rT, xd = sp.symbols("r mu_d r_T x_d", real=True)
    ns = solutions("13", sp=sp, FIELDS=("v", "alpha", "w", "beta"), half=sp.Rational(1, 2), x=x, r=r, mu=mu, rT=rT,
                   xd=xd)
    return ns, (x, r, mu, rT, xd)


def test_13_1_solution_and_another_method_pass(s13):
    import sympy as sp

    ns, symbols = s13
    x, r, mu, rT, xd = symbols
    lesson13.ex1(ns["mass_matrix"], symbols)

    def from_integrals(psi):  # another valid method: the blocks of Eqs. (9)-(13) written directly
        n = len(psi)
        gram = sp.Matrix(n, n, lambda i, j: sp.integrate(psi[i] * psi[j], (x, 0, 1)))
        at = sp.Matrix([p.subs(x, xd) for p in psi])
        translation = gram + mu * at * at.T
        rotation = r**2 / 4 * gram + mu * rT**2 * at * at.T
        return sp.diag(translation, rotation, translation, rotation)

    lesson13.ex1(from_integrals, symbols)


def test_13_1_cheats_fail(s13):
    import sympy as sp

    ns, symbols = s13
    x, r, mu, rT, xd = symbols
    lesson_M = ns["mass_matrix"]([sp.Integer(1), sp.sqrt(3) * (2 * x - 1)])

    def orthonormal_only(psi):  # right for the lesson's basis: every shaft integral taken as a delta
        n = len(psi)
        at = sp.Matrix([p.subs(x, xd) for p in psi])
        return sp.diag(sp.eye(n) + mu * at * at.T, r**2 / 4 * sp.eye(n) + mu * rT**2 * at * at.T,
                       sp.eye(n) + mu * at * at.T, r**2 / 4 * sp.eye(n) + mu * rT**2 * at * at.T)

    numeric = np.array(lesson_M.subs({r: 0.025, mu: 1.4775, rT: 0.0886, xd: 1.0}).evalf().tolist(), dtype=float)
    for label, answer in [("constant", const(lesson_M)), ("orthonormal only", orthonormal_only),
                          ("1 %", lambda psi: 1.01 * ns["mass_matrix"](psi)),
                          ("always-equal", const(AlwaysEqual(numeric))), ("identity", lambda psi: sp.eye(4 * len(psi))),
                          ("table", lambda psi: lesson_M if len(psi) == 2 else sp.eye(4 * len(psi)))]:
        wrong(lesson13.ex1, answer, symbols)


def test_13_2_solution_passes_and_cheats_fail(s13):
    import sympy as sp

    ns, (x, *_) = s13
    lesson13.ex2(ns["bearing_block"], x)
    printed = ns["bearing_block"]([sp.Integer(1), sp.sqrt(3) * (2 * x - 1)], sp.Rational(1, 2), sp.Symbol("k"))
    for label, answer in [("constant", const(printed)), ("1 %", lambda psi, xb, k: 1.01 * ns["bearing_block"](psi, xb, k)),
                          ("orthonormal only", lambda psi, xb, k: k * sp.eye(len(psi))),
                          ("transposed sign", lambda psi, xb, k: -ns["bearing_block"](psi, xb, k)),
                          ("always-equal", const(AlwaysEqual(np.eye(3))))]:
        wrong(lesson13.ex2, answer, x)


# --- lesson 14 ----------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def s14():
    import ritzedu as rz

    return solutions("14", np=np, rz=rz)


def test_14_1_solution_and_another_method_pass(s14):
    lesson14.ex1(s14["to_micrometres"], None, None)
    lesson14.ex1(lambda a, rotor: a * (rotor.scales.length / 1e-6), None, None)


def test_14_1_cheats_fail(s14):
    at_disk = 275.73066218531324
    for label, answer in cheats(at_disk, lambda a, rotor: 1.01 * s14["to_micrometres"](a, rotor),
                                lambda a, rotor: a * 0.8 * 1e6,
                                lambda a, rotor: {3.2e-5: 25.6, 0.0071: 5680.0}.get(a, at_disk)):
        wrong(lesson14.ex1, answer, None, None)


def test_14_2_solution_and_another_method_pass(s14):
    import ritzedu as rz

    lesson14.ex2(s14["first_critical_hz"], None)

    def from_the_table(text):  # another valid method: the table's own conversion
        model = rz.loads(text)
        return rz.campbell(rz.assemble(model, "free-free-eb", 10), max_speed=40.0,
                           count=81).critical_speeds().speeds_in("Hz")[0]

    lesson14.ex2(from_the_table, None)


def test_14_2_cheats_fail(s14):
    rig_hz = 61.18
    for label, answer in cheats(rig_hz, lambda text: 1.01 * s14["first_critical_hz"](text),
                                lambda text: 6.3419 / (2 * np.pi * 0.0164985),
                                lambda text: 61.18 if "kyy = 2.0e6" in text else 88.0):
        wrong(lesson14.ex2, answer, None)


# --- lesson 15 ----------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def s15():
    import ritzedu as rz

    return solutions("15", np=np, rz=rz)


def test_15_1_solution_and_another_method_pass(s15):
    lesson15.ex1(s15["shaft_mass_kg"], None)

    def fine_midpoints(rotor):  # another valid method: 2000 midpoints per section (error ~ h^2/24, < 1e-8)
        s = rotor.scales
        edges = np.concatenate(([0.0], rotor.shaft.breaks, [1.0]))
        total = 0.0
        for a, b in zip(edges[:-1], edges[1:]):
            xs = a + (b - a) * (np.arange(2000) + 0.5) / 2000
            total += (b - a) * rotor.shaft.properties(xs).mass.mean()
        return total * s.tau ** 2 * s.flexural_rigidity / s.length ** 3

    lesson15.ex1(fine_midpoints, None)


def test_15_1_cheats_fail(s15):
    machine = 190.080431893578
    whole = lambda rotor: 1.01 * s15["shaft_mass_kg"](rotor)
    no_breaks = lambda rotor: np.trapezoid(rotor.shaft.properties(np.linspace(0, 1, 7)).mass, np.linspace(0, 1, 7)) \
        * rotor.scales.tau ** 2 * rotor.scales.flexural_rigidity / rotor.scales.length ** 3
    for label, answer in cheats(machine, whole, const(machine), lambda rotor: machine) + [("coarse", no_breaks)]:
        wrong(lesson15.ex1, answer, None)


@pytest.mark.slow
def test_15_2_solution_passes(s15):
    lesson15.ex2(s15["frequency_error"], None)


def test_15_2_cheats_fail(s15):
    printed = 0.004831052055545237
    for label, answer in cheats(printed, lambda rotor, family, n, speed: 1.01 * s15["frequency_error"](
                                    rotor, family, n, speed),
                                const(printed), lambda rotor, family, n, speed: {("legendre", 20): printed}.get(
                                    (family, n), 1e-3)):
        wrong(lesson15.ex2, answer, None)


def test_15_3_solution_and_another_method_pass(s15):
    import ritzedu as rz

    lesson15.ex3(s15["highest_peak_rpm"])

    def by_hz(system, at, low, high):  # another valid method: via Hz, the tallest of the refined peaks
        response = rz.unbalance_response(system, speeds=(low, high), at=at)
        magnitudes = [p.magnitude for p in response.peaks["w"]]
        return 60.0 * system.rotor.scales.hz(response.peaks["w"][int(np.argmax(magnitudes))].speed)

    lesson15.ex3(by_hz)


def test_15_3_cheats_fail(s15):
    printed = 5588.411531186202
    solution = s15["highest_peak_rpm"]
    for label, answer in cheats(printed, lambda *args: 1.01 * solution(*args),
                                lambda system, at, low, high: solution(system, 0.5, low, high),
                                const(printed)):
        wrong(lesson15.ex3, answer)
