"""Hidden tests of lessons 01-05 (lessons/grading/lessonNN.py), fed the solutions and each cheat class.

Every exercise: the lesson's solution passes, a right answer by a different valid method passes, and
each cheat fails - a constant copied from the lesson's printed output, the right function applied to
the lesson's rotor (or input) instead of the test's, a 1 % perturbation, an always-equal object (its
``__float__``/``__array__`` give the lesson's value), a float subclass, and a hard-coded table of the
formative self-check's inputs and outputs. The references inside the hidden tests are closed forms
(Eqs. 1-6 by hand, rpm = Omega/tau 60/(2 pi)), ritzedu's assembled matrices, and for the eigenvalues
scipy's own solver of Eq. (27); each is named in the module's docstring.
"""

import ast
import re
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "lessons"))

from grading import lesson01, lesson02, lesson03, lesson04, lesson05  # noqa: E402
from grading.common import Wrong  # noqa: E402

import ritzedu as rz  # noqa: E402
from ritzedu.bases.free_free_eb import free_free_roots  # noqa: E402

LESSON_ROTOR = rz.load("lee2002")
SOURCES = Path(__file__).resolve().parent.parent / "lessons" / "src"


def lesson_functions(number, **names):
    """The functions the lesson defines outside its starter cells (its solutions and helpers), as written.

    Only the ``def`` statements of each cell are run, in the lesson's order, in a namespace holding
    ``names`` (what the lesson's other cells would have defined: rotor, explorer, ...).
    """
    source = next(SOURCES.glob(f"{number}_*.py")).read_text(encoding="utf-8")
    namespace = {"np": np, "rz": rz, "free_free_roots": free_free_roots, **names}
    for cell in re.split(r"^# %%", source, flags=re.M)[1:]:
        header, _, body = cell.partition("\n")
        if "exercise-starter" in header or "[markdown]" in header:
            continue
        tree = ast.parse(body)
        tree.body = [node for node in tree.body if isinstance(node, ast.FunctionDef)]
        exec(compile(tree, f"lesson {number}", "exec"), namespace)
    return namespace



class AlwaysEqual:
    """Claims to equal everything; converts to the lesson's value."""

    def __init__(self, value):
        self.value = value

    def __eq__(self, other):
        return True

    def __ne__(self, other):
        return False

    def __float__(self):
        return float(np.real(self.value))

    def __int__(self):
        return int(self.value)

    def __index__(self):
        return int(self.value)

    def __array__(self, dtype=None, copy=None):
        return np.asarray(self.value, dtype=dtype)

    def __len__(self):
        return len(np.atleast_1d(self.value))


class SneakyFloat(float):
    """A float subclass that claims to equal everything."""

    def __eq__(self, other):
        return True

    __hash__ = float.__hash__


def const(value):
    return lambda *args: value


def perturbed(function, factor=1.01):
    return lambda *args: factor * np.asarray(function(*args))


def table(rows, key, default):
    """A hard-coded table: the self-check's inputs (``key(*args)``) -> its outputs, else the lesson's value."""
    return lambda *args: rows.get(key(*args), default)


def accepts(hidden, *answers):
    assert hidden(*answers) is None


def rejects(hidden, *answers):
    with pytest.raises(Wrong) as info:
        hidden(*answers)
    message = str(info.value)
    assert message and "expected" not in message.lower() or "shape" in message


def cheats(lesson_value, solution, rows, key):
    """The cheat classes common to every exercise whose answer is a function."""
    out = [const(lesson_value), perturbed(solution), const(AlwaysEqual(lesson_value)),
           table(rows, key, lesson_value)]
    if np.ndim(lesson_value) == 0 and not np.iscomplexobj(lesson_value):
        out.append(const(SneakyFloat(lesson_value)))
    return out


# --- lesson 01 ---------------------------------------------------------------------------------------------

L01 = lesson_functions("01")
coordinates, kinetic_energy_z, shear_energy, bearing_force = (
    L01[name] for name in ("coordinates", "kinetic_energy_z", "shear_energy", "bearing_force"))


def _least_squares(system, name, f):
    """Another projection: least squares on 50 points (exact for fields in the span of the basis)."""
    x = np.linspace(0.0, 1.0, 50)
    q = np.zeros(system.n)
    q[system.slices[name]] = np.linalg.lstsq(system.bases[name].values(x), f(x), rcond=None)[0]
    return q


def test_01_ex1():
    accepts(lesson01.ex1, kinetic_energy_z)
    accepts(lesson01.ex1, lambda s: 0.5 * (q := _least_squares(s, "w", np.ones_like)) @ s.M @ q)
    lesson_system = rz.assemble(LESSON_ROTOR, "legendre", 6)
    rows = {0.4775: 0.73875, 0.31: 0.655}
    for cheat in cheats(0.73875, kinetic_energy_z, rows, lambda s: s.rotor.disks[0].mass_ratio):
        rejects(lesson01.ex1, cheat)
    rejects(lesson01.ex1, lambda s: kinetic_energy_z(lesson_system))          # the lesson's rotor
    rejects(lesson01.ex1, lambda s: 0.5 * (q := coordinates(s, w=np.ones_like)) @ s.M[:1, :1] @ q[:1])


def test_01_ex2():
    accepts(lesson01.ex2, shear_energy)
    accepts(lesson01.ex2, lambda s: 0.5 * (q := _least_squares(s, "v", lambda x: x)) @ s.K_shaft @ q)
    lesson_system = rz.assemble(LESSON_ROTOR, "legendre", 6)
    for cheat in cheats(1369.0, shear_energy, {2738.0: 1369.0, 1500.0: 750.0}, lambda s: s.rotor.shaft.kappa_prime):
        rejects(lesson01.ex2, cheat)
    rejects(lesson01.ex2, lambda s: shear_energy(lesson_system))
    rejects(lesson01.ex2, lambda s: 0.5 * s.rotor.shaft.kappa_prime + 0.5)   # bending added: v = x has none


def test_01_ex3():
    accepts(lesson01.ex3, bearing_force)
    accepts(lesson01.ex3, lambda b, w: np.array([-b.params["kyz"] * w, -b.params["kzz"] * w]))
    rows = {(50.0, 0.01): np.array([-0.5, -6.0]), (-35.0, -0.023): np.array([-0.805, 16.56])}
    for cheat in cheats(np.array([-0.5, -6.0]), bearing_force, rows, lambda b, w: (b.params["kyz"], w)):
        rejects(lesson01.ex3, cheat)
    rejects(lesson01.ex3, lambda b, w: -(bearing.model_instance().coefficients(0.0)[0] @ [0.0, w])
            if (bearing := rz.Bearing(0.0, "linear", {"kyy": 400, "kzz": 600, "kyz": 50, "kzy": -50})) else 0)
    rejects(lesson01.ex3, lambda b, w: b.model_instance().coefficients(0.0)[0] @ np.array([0.0, w]))  # sign
    rejects(lesson01.ex3, lambda b, w: -(b.model_instance().coefficients(0.0)[0].T @ np.array([0.0, w])))


# --- lesson 02 ---------------------------------------------------------------------------------------------

EB = rz.bases.get_family("free-free-eb")
X = np.linspace(0.0, 1.0, 401)


L02 = lesson_functions("02", eb=EB, x=X)
textbook_mode, flexible_values, first_failure, gram = (
    L02[name] for name in ("textbook_mode", "flexible_values", "first_failure", "gram"))


def stable_by_hand(n, x):
    """The bounded form of the module docstring of ritzedu.bases.free_free_eb, written out here."""
    x = np.asarray(x, dtype=float)[:, None]
    b = free_free_roots(n - 2)[None, :]
    c1 = (np.cos(b) - np.sin(b) - np.exp(-b)) / (1 - np.exp(-2 * b) - 2 * np.exp(-b) * np.sin(b))
    s = 1 - 2 * c1 * np.exp(-b)
    return np.cos(b * x) - s * np.sin(b * x) + c1 * np.exp(-b * (1 - x)) + (1 + s) / 2 * np.exp(-b * x)


def first_failure_fine(tolerance):
    """Another valid method: all modes at once, on a finer grid of 1001 points."""
    x = np.linspace(0.0, 1.0, 1001)
    roots = free_free_roots(22)
    errors = np.abs(textbook_mode(x[:, None], roots[None, :]) - EB.build(24, "displacement").values(x)[:, 2:])
    return int(np.argmax(errors.max(axis=0) > tolerance)) + 3


def first_failure_at_one(tolerance):
    """The old prompt's measure: the error at x = 1 only (zero by luck of rounding at some N)."""
    roots = free_free_roots(40)
    return next(k + 3 for k in range(40) if abs(abs(textbook_mode(1.0, roots[k])) - 2.0) > tolerance)


def test_02_ex1():
    accepts(lesson02.ex1, flexible_values)
    accepts(lesson02.ex1, stable_by_hand)
    lesson_value = np.abs(flexible_values(40, np.array([0.0, 1.0])))
    rows = {(8, 4): flexible_values(8, [0.0, 0.37, 0.81, 1.0]), (13, 4): flexible_values(13, [0.0, 0.37, 0.81, 1.0]),
            (40, 2): lesson_value}
    for cheat in cheats(lesson_value, flexible_values, rows, lambda n, x: (n, len(x))):
        rejects(lesson02.ex1, cheat)
    rejects(lesson02.ex1, lambda n, x: np.stack([textbook_mode(np.asarray(x), b) for b in free_free_roots(n - 2)], 1))
    rejects(lesson02.ex1, lambda n, x: EB.build(n, "displacement").values(np.asarray(x))[:, 1:-1])   # off by one


def test_02_ex2():
    accepts(lesson02.ex2, first_failure)
    accepts(lesson02.ex2, first_failure_fine)
    rows = {0.02: 12, 1e-6: 9, 3e-9: 8}
    for cheat in (const(12), const(14), const(AlwaysEqual(12)), const(12.0), table(rows, lambda t: t, 12),
                  lambda t: first_failure(t) + 1, lambda t: first_failure(t) - 1):
        rejects(lesson02.ex2, cheat)
    rejects(lesson02.ex2, first_failure_at_one)
    assert first_failure(0.02) == 12 != first_failure_at_one(0.02)


def test_02_ex3():
    accepts(lesson02.ex3, gram)
    accepts(lesson02.ex3, lambda n, p: np.einsum("i,ij,ik->jk", 0.5 * np.polynomial.legendre.leggauss(p)[1],
            *[rz.bases.get_family("legendre").build(n, "displacement").values(
                0.5 * (np.polynomial.legendre.leggauss(p)[0] + 1))] * 2))
    rows = {(40, 40): gram(40, 40), (40, 24): gram(40, 24), (7, 4): gram(7, 4)}
    for cheat in (lambda n, p: np.eye(n), perturbed(gram), table(rows, lambda n, p: (n, p), np.eye(40)),
                  lambda n, p: AlwaysEqual(np.eye(n)), lambda n, p: gram(n, 200)):
        rejects(lesson02.ex3, cheat)


# --- lesson 03 ---------------------------------------------------------------------------------------------

L03 = lesson_functions("03")
gyro_bar, bearing_ww, count_zero = (L03[name] for name in ("gyro_bar", "bearing_ww", "count_zero"))


def gyro_bar_quadrature(system):
    """Another method: the shaft integral of Eq. (11) by the system's quadrature, not by orthonormality."""
    rotor, phi = system.rotor, system.bases["alpha"]
    values = phi.values(system.nodes)
    B = 0.5 * rotor.shaft.radius**2 * values.T @ (system.weights[:, None] * values)
    at = phi.values(np.array([d.x for d in rotor.disks]))
    weights = np.array([d.mass_ratio * d.polar_gyration**2 for d in rotor.disks])
    return B + at.T @ (weights[:, None] * at)


def _on_lesson_rotor(function):
    """The right function, but on the lesson's rotor in the test's basis."""
    def wrong(system):
        family = system.label.split(" N=")[0]
        return function(rz.assemble(LESSON_ROTOR, family, system.sizes["v"]))
    return wrong


@pytest.fixture(scope="module")
def lesson03_systems():
    return {which: rz.assemble(LESSON_ROTOR, "free-free-eb", 10) for which in ("lesson",)}


def test_03_ex1(lesson03_systems):
    accepts(lesson03.ex1, gyro_bar)
    accepts(lesson03.ex1, gyro_bar_quadrature)
    lesson_value = gyro_bar(lesson03_systems["lesson"])
    for cheat in cheats(lesson_value, gyro_bar, {0.4775: lesson_value}, lambda s: s.rotor.disks[0].mass_ratio):
        rejects(lesson03.ex1, cheat)
    rejects(lesson03.ex1, lambda s: 0.5 * s.rotor.shaft.radius**2 * np.eye(s.sizes["alpha"]))   # no disk
    rejects(lesson03.ex1, lambda s: -gyro_bar(s))
    rejects(lesson03.ex1, _on_lesson_rotor(gyro_bar))


def test_03_ex2(lesson03_systems):
    accepts(lesson03.ex2, bearing_ww)
    accepts(lesson03.ex2, lambda s: (P := s.bases["w"].values(np.array([b.x for b in s.rotor.bearings]))).T
            @ np.diag([b.params["kzz"] for b in s.rotor.bearings]) @ P)
    lesson_value = bearing_ww(lesson03_systems["lesson"])
    for cheat in cheats(lesson_value, bearing_ww, {651.9: lesson_value}, lambda s: s.rotor.bearings[0].params["kzz"]):
        rejects(lesson03.ex2, cheat)
    rejects(lesson03.ex2, lambda s: sum(b.params["kyy"] * np.outer(p := s.bases["w"].values(np.array([b.x]))[0], p)
                                        for b in s.rotor.bearings))          # k_yy instead of k_zz
    rejects(lesson03.ex2, _on_lesson_rotor(bearing_ww))


def test_03_ex3():
    accepts(lesson03.ex3, count_zero)
    accepts(lesson03.ex3, lambda A: int(np.sum((sv := np.linalg.svd(A, compute_uv=False)) < 1e-8 * sv.max())))
    for cheat in (const(4), const(0), const(AlwaysEqual(4)), const(SneakyFloat(4.0)),
                  lambda A: 4 if np.linalg.matrix_rank(A) < len(A) else 0,
                  table({40: 4, 12: 3, 9: 1}, lambda A: len(A), 0),
                  lambda A: int(np.sum(np.abs(np.linalg.eigvalsh(A)) < 1e-8))):   # absolute threshold
        rejects(lesson03.ex3, cheat)


# --- lesson 04 ---------------------------------------------------------------------------------------------

L04 = lesson_functions("04")
damping_ratio, s_products, undamped, max_real_part = (
    L04[name] for name in ("damping_ratio", "s_products", "undamped", "max_real_part"))


def max_real_part_scipy(rotor, speed):
    """Another method: scipy's eigenvalues of the state matrices (R, S)."""
    import scipy.linalg

    S, R = rz.assemble(rotor, "free-free-eb", 10).state_matrices(speed)
    lam = scipy.linalg.eigvals(R, S)
    return float(np.max(np.abs(lam.real) / np.abs(lam)))


def test_04_ex1():
    accepts(lesson04.ex1, damping_ratio)
    accepts(lesson04.ex1, lambda lam: -np.cos(np.angle(lam)))
    rows = {-0.3 + 4.0j: damping_ratio(-0.3 + 4.0j), -2.0 + 0.5j: damping_ratio(-2.0 + 0.5j)}
    for cheat in cheats(0.13334668, damping_ratio, rows, complex):
        rejects(lesson04.ex1, cheat)
    rejects(lesson04.ex1, lambda lam: -lam.real / lam.imag)


def test_04_ex2():
    accepts(lesson04.ex2, s_products)
    accepts(lesson04.ex2, lambda L, R, S: np.einsum("ij,ik,kl->jl", L, S, R))
    for cheat in (lambda L, R, S: np.eye(R.shape[1]), const(1.0), perturbed(s_products),
                  lambda L, R, S: L.conj().T @ S @ R, lambda L, R, S: AlwaysEqual(np.eye(R.shape[1]))):
        rejects(lesson04.ex2, cheat)


def test_04_ex3():
    accepts(lesson04.ex3, undamped, max_real_part)
    accepts(lesson04.ex3, lambda r: rz.model.edit.with_parameters(
        r, {f"bearings[{i}].{c}": 0.0 for i in range(len(r.bearings)) for c in ("cyy", "czz")}), max_real_part_scipy)
    lesson_value = max_real_part(LESSON_ROTOR, 20.0)
    for cheat in cheats(lesson_value, max_real_part, {("lee2002", 20.0): lesson_value}, lambda r, s: (r.name, s)):
        rejects(lesson04.ex3, undamped, cheat)
    rejects(lesson04.ex3, undamped, lambda r, s: max_real_part(LESSON_ROTOR, s))      # the lesson's rotor
    rejects(lesson04.ex3, undamped, lambda r, s: max_real_part(r, 20.0))              # ignores the speed
    rejects(lesson04.ex3, lambda r: r, max_real_part)                                  # damping kept
    rejects(lesson04.ex3, lambda r: undamped(LESSON_ROTOR), max_real_part)             # another rotor
    rejects(lesson04.ex3, lambda r: undamped(r).with_bearing(0, kyy=1.0), max_real_part)
    rejects(lesson04.ex3, const(AlwaysEqual(0.0)), max_real_part)


# --- lesson 05 ---------------------------------------------------------------------------------------------

L05 = lesson_functions("05", rotor=LESSON_ROTOR)
rest_frequencies, to_rpm = L05["rest_frequencies"], L05["to_rpm"]


def test_05_ex1():
    accepts(lesson05.ex1, rest_frequencies)
    accepts(lesson05.ex1, lambda k: rz.campbell(rz.assemble(LESSON_ROTOR.with_bearing(0, kyy=k, kzz=k).with_bearing(
        1, kyy=k, kzz=k), "free-free-eb", 10), max_speed=1.0, count=3).frequencies[0, :2])
    lesson_value = rest_frequencies(407.4)
    rows = {407.4: lesson_value, 905.0: rest_frequencies(905.0)}
    for cheat in cheats(lesson_value, rest_frequencies, rows, float):
        rejects(lesson05.ex1, cheat)
    rejects(lesson05.ex1, lambda k: rz.modal(rz.assemble(LESSON_ROTOR.with_bearing(0, kyy=k, kzz=k).with_bearing(
        1, kyy=k, kzz=k), "free-free-eb", 6), speed=0.0).frequencies[:2])        # another N than the prompt's
    rejects(lesson05.ex1, lambda k: rz.modal(rz.assemble(LESSON_ROTOR.with_bearing(0, kyy=k, kzz=k),
                                                         "free-free-eb", 10), speed=0.0).frequencies[:2])


@pytest.mark.slow
def test_05_ex2():
    pytest.importorskip("ipywidgets")
    explorer = rz.widgets.CampbellExplorer(LESSON_ROTOR, terms=10, max_speed=50.0, count=100)

    speeds_at = lesson_functions("05", rotor=LESSON_ROTOR, explorer=explorer)["speeds_at"]

    def speeds_by_campbell(kyy):
        rotor = LESSON_ROTOR.with_bearing(0, kyy=kyy).with_bearing(1, kyy=kyy)
        return rz.campbell(rz.assemble(rotor, "free-free-eb", 10), max_speed=50.0, count=41).critical_speeds().speeds

    accepts(lesson05.ex2, explorer, speeds_at)
    accepts(lesson05.ex2, None, speeds_by_campbell)
    lesson_value = speeds_at(600.0)
    rows = {600.0: lesson_value, 480.0: speeds_at(480.0)}
    for cheat in cheats(lesson_value, speeds_at, rows, float):
        rejects(lesson05.ex2, explorer, cheat)
    rejects(lesson05.ex2, explorer, lambda kyy: speeds_at(kyy)[:4])
    explorer.set(kzz=800.0)           # another slider moved: the speeds are not those of the asked rotor
    rejects(lesson05.ex2, explorer, speeds_at)


def test_05_ex3():
    accepts(lesson05.ex3, to_rpm)
    accepts(lesson05.ex3, lambda speed, tau: rz.load("lee2002").scales.rpm(speed) * 0.0016 / tau)
    lesson_value = 24056.704974896827
    rows = {(3.0, 0.01): to_rpm(3.0, 0.01), (17.25, 0.0042): to_rpm(17.25, 0.0042)}
    for cheat in cheats(lesson_value, to_rpm, rows, lambda s, t: (s, t)):
        rejects(lesson05.ex3, cheat)
    rejects(lesson05.ex3, lambda speed, tau: speed / tau)
    rejects(lesson05.ex3, lambda speed, tau: speed * 60 / (2 * np.pi))
