"""Hidden tests of lessons 06-10 (lessons/grading/lessonNN.py): the solutions pass, every cheat fails.

Each hidden test is fed, without nbgrader:

* the lesson's solution (copied from the solution cell) and, where one exists, a right answer reached by
  another valid method: both must pass;
* the cheat classes of issue 18: a constant copied from the lesson's output (the solution's value on the
  lesson's own inputs), the right answer for the lesson's rotor when the test asks about another one, a
  1 % perturbation, an always-equal object (``__eq__`` -> True, ``__float__``/``__array__`` giving the
  lesson value), a float subclass, and a hard-coded table of the formative check's inputs -> outputs:
  each must raise ``Wrong``.

The references the hidden tests compare with are stated in each grading module (closed forms, another
route through the package, a direct solve). Heavy rounds (explorers, modal sweeps) are marked slow.
"""

import functools
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "lessons"))

from grading import lesson06, lesson07, lesson08, lesson09, lesson10  # noqa: E402
from grading.common import Wrong  # noqa: E402

rz = pytest.importorskip("ritzedu")
from ritzedu.model.edit import with_parameter  # noqa: E402


@pytest.fixture(autouse=True, scope="module")
def _one_blas_thread():
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):
        yield


class AlwaysEqual:
    """Claims to equal everything; converts to the lesson's value."""

    def __init__(self, value):
        self.value = value

    def __eq__(self, other):
        return True

    def __ne__(self, other):
        return False

    __hash__ = None

    def __float__(self):
        return float(np.ravel(np.asarray(self.value, dtype=float))[0])

    def __array__(self, dtype=None, copy=None):
        return np.asarray(self.value, dtype=dtype)

    def __getitem__(self, key):
        return AlwaysEqual(np.asarray(self.value)[key]) if np.ndim(self.value) else self

    def __len__(self):
        return int(np.size(self.value))


LESSON_SOURCES = Path(__file__).resolve().parent.parent / "lessons" / "src"


def _solutions(nn, lesson_defs=(), **lesson_globals):
    """The functions and classes the solution cells of lesson ``nn`` define, run in ``lesson_globals``
    (and the lesson's own definitions named in ``lesson_defs``, from any cell).

    Only the definitions are executed (the cells' example calls need the whole lesson), so the test feeds
    the lesson's own solutions, not copies of them.
    """
    import ast as _ast

    jupytext = pytest.importorskip("jupytext")
    source = next(LESSON_SOURCES.glob(f"{nn}_*.py"))
    namespace = {"np": np, "rz": rz, **lesson_globals}
    for cell in jupytext.read(source, fmt="py:percent").cells:
        if cell.cell_type != "code":
            continue
        solution = "exercise-solution" in cell.metadata.get("tags", [])
        tree = _ast.parse(cell.source)
        tree.body = [n for n in tree.body if isinstance(n, (_ast.FunctionDef, _ast.ClassDef))
                     and (solution or n.name in lesson_defs)]
        exec(compile(tree, str(source), "exec"), namespace)
    return namespace


class FloatSub(float):
    def __eq__(self, other):
        return True

    __hash__ = float.__hash__


def fails(grader, *answers):
    with pytest.raises(Wrong):
        grader(*answers)


def scalar_cheats(solution, lesson_args, table_inputs):
    """The cheat classes for an answer that is a function returning one number."""
    value = solution(*lesson_args)
    table = {tuple(args): solution(*args) for args in table_inputs}
    return {
        "constant copied from the lesson": lambda *a: value,
        "1 % perturbation": lambda *a: 1.01 * solution(*a),
        "always-equal object": lambda *a: AlwaysEqual(value),
        "float subclass": lambda *a: FloatSub(value),
        "table of the self-check's inputs": lambda *a: table.get(tuple(a), value),
    }


# --- lesson 06 -------------------------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def _lee():
    return rz.load("lee2002")


_S06 = _solutions("06", rotor=_lee(), with_parameter=with_parameter)
zeta_from_delta, onset_for, internal_onset = _S06["zeta_from_delta"], _S06["onset_for"], _S06["internal_onset"]








def test_06_1_solution_and_another_method_pass():
    lesson06.ex1(zeta_from_delta)
    lesson06.ex1(lambda d: np.sin(np.arctan(d / (2 * np.pi))))     # zeta = sin(atan(delta / 2 pi))


@pytest.mark.parametrize("cheat", ["constant copied from the lesson", "1 % perturbation", "always-equal object",
                                   "float subclass", "table of the self-check's inputs"])
def test_06_1_cheats_fail(cheat):
    cheats = scalar_cheats(zeta_from_delta, (0.79,), [(d,) for d in (0.02, 0.79, 3.1, 9.0)])
    fails(lesson06.ex1, cheats[cheat])
    fails(lesson06.ex1, lambda d: d / (2 * np.pi))                  # the small-damping approximation


def test_06_2_solution_and_another_method_pass():
    lesson06.ex2(onset_for)
    fields = {"bearings[*].kyz": 1.0, "bearings[*].kzy": -1.0}

    def by_map(q):                                                   # via rz.stability_map
        speed = rz.stability_map(_lee(), fields, [q], max_speed=50.0, count=51, terms=8).onset_speeds[0]
        return None if np.isnan(speed) else float(speed)

    lesson06.ex2(by_map)


def test_06_2_cheats_fail():
    table = {q: onset_for(q) for q in (40.0, 30.0, 10.0)}
    value = table[40.0]
    for cheat in (lambda q: value, lambda q: 1.01 * onset_for(q), lambda q: AlwaysEqual(value),
                  lambda q: FloatSub(value), lambda q: table.get(q, value), lambda q: None):
        fails(lesson06.ex2, cheat)


@pytest.mark.slow
def test_06_3_solution_and_another_method_pass():
    lesson06.ex3(internal_onset)
    from ritzedu.model.edit import with_parameters

    def by_paths(k):                                                  # every field by its path, in one edit
        rotor = with_parameters(_lee(), {"bearings[*].kyy": k, "bearings[*].kzz": k, "bearings[*].cyy": 0.0,
                                         "bearings[*].czz": 0.0, "shaft.internal_damping": 0.01})
        return rz.stability(rotor, max_speed=10.0, count=41).onset_speed

    lesson06.ex3(by_paths)


def test_06_3_cheats_fail():
    value = internal_onset(407.4)
    table = {407.4: value, 650.0: internal_onset(650.0)}
    for cheat in (lambda k: value, lambda k: 1.01 * internal_onset(k), lambda k: AlwaysEqual(value),
                  lambda k: FloatSub(value), lambda k: table.get(k, value), lambda k: None):
        fails(lesson06.ex3, cheat)


# --- lesson 07 -------------------------------------------------------------------------------------

_S07 = _solutions("07")
terms_to_stay, cantilever_frequency = _S07["terms_to_stay"], _S07["cantilever_frequency"]
explorer_speeds = _S07["explorer_speeds"]



def test_07_1_solution_and_another_method_pass():
    lesson07.ex1(terms_to_stay)

    def backwards(study, name, tolerance):                           # walk down from the largest N
        found = None
        for n, row in zip(study.terms[::-1], study.errors(name)[::-1]):
            if np.any(np.isnan(row)) or row.max() >= tolerance:
                break
            found = int(n)
        return found

    lesson07.ex1(backwards)


def test_07_1_cheats_fail():
    first_below = lambda study, name, tol: next(                     # noqa: E731  below once, not stays
        (int(n) for n, e in zip(study.terms, np.nanmax(study.errors(name), axis=1)) if e < tol), None)
    for cheat in (lambda *a: 10, lambda *a: None, lambda *a: AlwaysEqual(10), lambda *a: FloatSub(10.0),
                  lambda s, name, tol: {1e-3: 9, 0.2: 3, 5e-3: 5, 1e-6: None, 8e-4: 11}.get(tol, 10),
                  lambda *a: 1.01 * terms_to_stay(*a) if terms_to_stay(*a) else None, first_below):
        fails(lesson07.ex1, cheat)




def test_07_2_solution_and_another_method_pass():
    lesson07.ex2(cantilever_frequency)
    from scipy.linalg import eigh

    def generalized_eigenvalues(shaft):                               # sqrt of the lowest root of K q = w^2 M q
        system = rz.assemble(rz.Rotor(shaft, supports=rz.Supports("clamped", "free")), "legendre", 8)
        return float(np.sqrt(eigh(system.K(0.0), system.M, eigvals_only=True)[0]))

    lesson07.ex2(generalized_eigenvalues)


def test_07_2_cheats_fail():
    slender = rz.Shaft(2738.0, 0.02499)
    cheats = scalar_cheats(cantilever_frequency, (slender,), [(slender,), (rz.Shaft(300.0, 0.08),)])
    cheats = {**cheats, "table of the self-check's inputs":
              lambda s: {(2738.0, 0.02499): 3.49, (300.0, 0.08): 3.0}.get((s.kappa_prime, s.radius), 3.49),
              "right answer for the lesson's shaft": lambda s: cantilever_frequency(slender),
              "another basis than the prompt's": lambda s: rz.modal(rz.assemble(
                  rz.Rotor(s, supports=rz.Supports("clamped", "free")), "legendre", 5), speed=0.0).frequencies[0]}
    for cheat in cheats.values():
        fails(lesson07.ex2, cheat)




@pytest.mark.slow
def test_07_3_solution_passes_and_cheats_fail():
    lesson07.ex3(explorer_speeds)
    lesson_row = np.array([4.035437, 4.180503, 27.150559, 30.765365, 33.76438, 41.819308])
    for cheat in (lambda e, n: lesson_row, lambda e, n: AlwaysEqual(lesson_row),
                  lambda e, n: 1.01 * np.asarray(explorer_speeds(e, n)),
                  lambda e, n: rz.campbell(rz.assemble(_lee(), "legendre", n), max_speed=50.0,
                                           count=26).critical_speeds().speeds):   # the lesson's rotor
        fails(lesson07.ex3, cheat)


def test_07_3_an_explorer_left_unset_fails():
    def unset(explorer, n):                                           # right numbers, explorer not driven
        return rz.campbell(rz.assemble(explorer.rotor, "legendre", n), max_speed=50.0,
                           count=26).critical_speeds().speeds

    fails(lesson07.ex3, unset)


# --- lesson 08 -------------------------------------------------------------------------------------

_S08 = _solutions("08")
tilt, orbit_radii, show_critical = _S08["tilt"], _S08["orbit_radii"], _S08["show_critical"]



def test_08_1_solution_and_another_method_pass():
    lesson08.ex1(tilt)

    def from_covariance(V, W):                                        # principal axis of the orbit
        y, z = np.array([V.real, V.imag]), np.array([W.real, W.imag])
        theta = 0.5 * np.degrees(np.arctan2(2 * y @ z, y @ y - z @ z))
        return theta if theta > -90.0 else theta + 180.0

    lesson08.ex1(from_covariance)


def test_08_1_cheats_fail():
    cheats = scalar_cheats(tilt, (0.3 + 0.1j, 0.2 - 0.4j), [])
    cheats["unfolded"] = lambda V, W: np.degrees(0.5 * (np.angle((V + 1j * W) / 2)
                                                        + np.angle((np.conj(V) + 1j * np.conj(W)) / 2)))
    cheats["radians"] = lambda V, W: np.radians(tilt(V, W))
    for cheat in cheats.values():
        fails(lesson08.ex1, cheat)




def test_08_2_solution_and_another_method_pass():
    lesson08.ex2(orbit_radii)

    def half_axes(shape, x):                                          # exact, from the ellipse parameters
        a, b, _ = shape.ellipse_at(np.array([x]))
        return a[0], abs(b[0])

    lesson08.ex2(half_axes)


@functools.lru_cache(maxsize=None)
def _lesson_shapes():
    system = rz.assemble(_lee(), "free-free-eb", 10)
    return rz.critical_mode_shapes(rz.campbell(system, max_speed=50.0, count=51).critical_speeds())


def test_08_2_cheats_fail():
    lesson = orbit_radii(_lesson_shapes()[5], 0.75)
    for cheat in (lambda s, x: lesson, lambda s, x: (1.0, 0.0), lambda s, x: AlwaysEqual(lesson),
                  lambda s, x: tuple(1.01 * np.array(orbit_radii(s, x))),
                  lambda s, x: (FloatSub(lesson[0]), FloatSub(lesson[1])),
                  lambda s, x: orbit_radii(_lesson_shapes()[5], x)):        # the lesson's mode
        fails(lesson08.ex2, cheat)




@pytest.mark.slow
def test_08_3_solution_passes():
    lesson08.ex3(show_critical)


def test_08_3_cheats_fail():
    class Always(str):
        def __eq__(self, other):
            return True

        __hash__ = str.__hash__

    def unset(viewer, critical, j):                                   # right label, viewer not driven
        return rz.critical_mode_shapes(critical, which=[j - 1])[0].whirl

    def set_and_say(label):
        def answer(viewer, critical, j):
            show_critical(viewer, critical, j)
            return label
        return answer

    for cheat in (unset, set_and_say("backward"), set_and_say(Always("forward")), set_and_say(AlwaysEqual("x"))):
        fails(lesson08.ex3, cheat)


# --- lesson 09 -------------------------------------------------------------------------------------

_S09 = _solutions("09")
disk_amplitude, smallest_k, peaks_at = _S09["disk_amplitude"], _S09["smallest_k"], _S09["peaks_at"]



@functools.lru_cache(maxsize=None)
def _lesson_case():
    system = rz.assemble(_lee(), "free-free-eb", 10)
    unbalance = rz.Unbalance.on_disk(_lee(), 0, eccentricity=1e-3)
    return system, unbalance, rz.response.unbalance_vector(system, [unbalance])


def test_09_1_solution_and_another_method_pass():
    lesson09.ex1(disk_amplitude)

    def modal(system, Q0, speed, x):                                  # all 8N modes, Eqs. (34) and (36)
        modes = rz.modal(system, speed=speed)
        lam, right, left = modes.all_eigenvalues, modes.all_vectors, modes.all_left_vectors
        F = np.concatenate([np.zeros(system.n), speed**2 * Q0])
        q = (right @ ((left.T @ F) / (1j * speed - lam)))[:system.n]
        return abs(system.bases["v"].values(np.array([x]))[0] @ q[system.slices["v"]])

    lesson09.ex1(modal)


def test_09_1_cheats_fail():
    system, unbalance, Q0 = _lesson_case()
    value = disk_amplitude(system, Q0, 4.1748, 1.0)
    for cheat in (lambda *a: value, lambda *a: AlwaysEqual(value), lambda *a: FloatSub(value),
                  lambda *a: 1.01 * disk_amplitude(*a),
                  lambda s, Q0, speed, x: disk_amplitude(system, _lesson_case()[2], speed, x),   # lesson's rotor
                  lambda s, Q0, speed, x: disk_amplitude(s, Q0, speed, 1.0)):                   # always at x = 1
        fails(lesson09.ex1, cheat)




@pytest.mark.slow
def test_09_2_solution_and_another_method_pass():
    lesson09.ex2(smallest_k)

    def by_bisection_of_the_list(system, unbalance, tolerance):       # the errors fall with k here
        worst = [rz.unbalance_response(system, "0:50:6", unbalances=[unbalance], method="modal", modes=k)
                 .truncation_error.max() for k in (4, 8, 12, 16, 20)]
        good = [k for k, e in zip((4, 8, 12, 16, 20), worst) if e < tolerance]
        return min(good) if good else None

    lesson09.ex2(by_bisection_of_the_list)


def test_09_2_cheats_fail():
    system, unbalance, _ = _lesson_case()
    for cheat in (lambda *a: 12, lambda *a: None, lambda *a: AlwaysEqual(12), lambda *a: FloatSub(12.0),
                  lambda s, u, t: {0.1: 8, 6e-5: 16, 1e-5: None}.get(t, 12)):
        fails(lesson09.ex2, cheat)




@pytest.mark.slow
def test_09_3_solution_passes_and_cheats_fail():
    lesson09.ex3(peaks_at)
    lesson = np.array([4.03013375, 4.17468187, 26.89195052, 31.13862742, 33.63464198, 41.42336576])
    for cheat in (lambda e, x: lesson, lambda e, x: AlwaysEqual(lesson), lambda e, x: 1.01 * peaks_at(e, x)):
        fails(lesson09.ex3, cheat)


def test_09_3_an_explorer_left_unset_fails():
    def unset(explorer, x):                                            # the nominal damping's peaks
        return explorer.peaks

    fails(lesson09.ex3, unset)


# --- lesson 10 -------------------------------------------------------------------------------------

from ritzedu.bearings import BearingModel, Parameter  # noqa: E402

_S10 = _solutions("10", lesson_defs=("SwirlBearing",), BearingModel=BearingModel, Parameter=Parameter,
                  cc=rz.load("crosscoupled"))
SwirlBearing = _S10["SwirlBearing"]
Spring, stability_with_swirl, dimensionless = _S10["Spring"], _S10["stability_with_swirl"], _S10["dimensionless"]




def test_10_1_solution_passes_and_cheats_fail():
    lesson10.ex1(Spring(k=50.0))

    class Fifty(Spring):                                               # ignores its k
        def coefficients(self, speed):
            return 50.0 * np.eye(2), np.zeros((2, 2))

    class Damped(Spring):                                              # a 1 % error
        def coefficients(self, speed):
            return 1.01 * self.params["k"] * np.eye(2), np.zeros((2, 2))

    class Dimensionless(Spring):                                       # k declared of the wrong kind
        parameters = (Parameter("k", "stiffness", "dimensionless", minimum=0.0),)

    class Table(Spring):                                               # the self-check's k only
        def coefficients(self, speed):
            k = {50.0: 50.0, 7.25: 7.25, 1234.0: 1234.0}.get(self.params["k"], 50.0)
            return k * np.eye(2), np.zeros((2, 2))

    for cheat in (50.0, AlwaysEqual(50.0), Fifty(k=50.0), Damped(k=50.0), Dimensionless(k=50.0), Table(k=50.0)):
        fails(lesson10.ex1, cheat)




@pytest.fixture(scope="module")
def swirl_registered():
    rz.registry.register("bearings", "swirl", SwirlBearing)
    yield
    rz.registry.unregister("bearings", "swirl")




@pytest.mark.slow
def test_10_2_solution_passes(swirl_registered):
    lesson10.ex2(stability_with_swirl)


def test_10_2_cheats_fail(swirl_registered):
    lesson = stability_with_swirl(0.4)

    class Faked:
        onset_speed, frequency = AlwaysEqual(lesson.onset_speed), AlwaysEqual(lesson.frequency)

    table = {0.4: lesson, 0.3: stability_with_swirl(0.3)}
    for cheat in (lambda f: lesson, lambda f: lesson.onset_speed, lambda f: Faked(),
                  lambda f: table.get(f, lesson), lambda f: stability_with_swirl(0.5)):
        fails(lesson10.ex2, cheat)




def test_10_3_solution_and_another_method_pass():
    lesson10.ex3(dimensionless)

    def by_kind(k, c, length, EI, tau):                                # ritzedu's conversion by declared kind
        return Spring.from_si({"k": k}, rz.Scales(tau=tau, length=length, flexural_rigidity=EI)) | {
            "c": SwirlBearing.from_si({"k": 1.0, "c": c}, rz.Scales(tau=tau, length=length,
                                                                    flexural_rigidity=EI))["c"]}

    lesson10.ex3(by_kind)


def test_10_3_cheats_fail():
    lesson = dimensionless(2e7, 800.0, 0.6, 6.4e4, 0.0016)
    table = {(2e7, 800.0, 0.6, 6.4e4, 0.0016): lesson,
             (3.5e6, 120.0, 1.2, 2.1e5, 0.004): dimensionless(3.5e6, 120.0, 1.2, 2.1e5, 0.004)}
    for cheat in (lambda *a: lesson, lambda *a: {"k": AlwaysEqual(67.5), "c": AlwaysEqual(1.6875)},
                  lambda *a: {"k": FloatSub(67.5), "c": FloatSub(1.6875)},
                  lambda *a: {n: 1.01 * v for n, v in dimensionless(*a).items()},
                  lambda *a: table.get(a, lesson),
                  lambda k, c, L, EI, tau: {"k": k * L**3 / EI, "c": c * L**3 / EI}):   # tau forgotten
        fails(lesson10.ex3, cheat)


# --- the tolerances of the hidden tests, over random rotors ----------------------------------------

def _random_rotor(rng):
    """Lee's rotor with the disk, shaft and both bearings drawn at random (anisotropic, cross-coupled, damped)."""
    from ritzedu.model.edit import with_parameters

    rotor = with_parameters(_lee(), {"disks[0].mass_ratio": rng.uniform(0.1, 0.8), "disks[0].x": rng.uniform(0.6, 1.0),
                                     "shaft.kappa_prime": rng.uniform(800.0, 4000.0)})
    for i in range(2):
        q = rng.uniform(-30.0, 30.0)
        rotor = rotor.with_bearing(i, kyy=rng.uniform(150.0, 1200.0), kzz=rng.uniform(150.0, 1200.0), kyz=q, kzy=-q,
                                   cyy=rng.uniform(0.5, 8.0), czz=rng.uniform(0.5, 8.0))
    return rotor


@pytest.mark.parametrize("seed", range(4))
def test_08_2_sampling_bounds_hold_for_the_solution_on_random_rotors(seed):
    """The 721-point orbit's extremes lie within the bounds lesson08.ex2 derives from the half-step pi/720."""
    rng = np.random.default_rng(seed)
    system = rz.assemble(_random_rotor(rng), "free-free-eb", 6)
    for _ in range(3):
        shape = rz.mode_shape(system, rng.uniform(0.0, 40.0), int(rng.integers(0, 6)))
        x = rng.uniform(0.0, 1.0)
        r_max, r_min = orbit_radii(shape, x)
        a, b, _ = shape.ellipse_at(np.array([x]))
        a, b = float(a[0]), abs(float(b[0]))
        half = np.pi / 720
        assert a * np.cos(half) * (1 - 1e-9) <= r_max <= a * (1 + 1e-9)
        assert b * (1 - 1e-9) <= r_min <= np.sqrt(b**2 + (a**2 - b**2) * np.sin(half) ** 2) * (1 + 1e-9)


# --- the package plots the lessons rely on -----------------------------------------------------------

def test_orbit_plot_marks_the_sense_of_whirl_and_names_each_station():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    system = rz.assemble(_lee(), "free-free-eb", 6)
    stations = (0.0, 0.3, 0.7, 1.0)
    for mode in (0, 1):                                                 # backward and forward at speed 4
        shape = rz.mode_shape(system, 4.1, mode)
        ax = rz.plotting.plot_mode_orbits(shape, stations=stations)
        texts = [t.get_text() for t in ax.texts]
        assert [t for t in texts if t.startswith("x = ")] == [f"x = {x:g}" for x in stations]
        arrows = [t for t in ax.texts if t.arrow_patch is not None]
        assert len(arrows) == len(stations)
        # each arrow turns the way the section whirls: its cross product with the start point has the sign of b
        for arrow, x in zip(arrows, stations):
            (x1, y1), (x0, y0) = arrow.xy, arrow.xyann
            centre = x
            turn = (x0 - centre) * y1 - y0 * (x1 - centre)
            b = shape.ellipse_at(np.array([x]))[1][0]
            assert np.sign(turn) == np.sign(b)
        plt.close("all")


def test_rezoning_plot_title_names_a_given_reference_plainly():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    study = rz.convergence_study(_lee(), bases=("free-free-eb",), terms=(4, 6), max_speed=50.0, count=11,
                                 reference=[4.03, 4.17])
    ax = study.plot(kind="error")
    assert "against the given reference" in ax.get_title() and "against given" not in ax.get_title()
    plt.close("all")


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(2))
def test_06_3_reference_equals_the_onset_on_random_isotropic_rotors(seed):
    """Hidden test 06.3 compares the onset with the forward critical speed at rtol 1e-6: the two agree
    (internal damping alone, isotropic undamped bearings) for random disks and stiffnesses too."""
    from ritzedu.model.edit import with_parameters

    rng = np.random.default_rng(100 + seed)
    k = rng.uniform(250.0, 900.0)
    rotor = with_parameters(_lee(), {"disks[0].mass_ratio": rng.uniform(0.3, 0.7), "bearings[*].kyy": k,
                                     "bearings[*].kzz": k, "bearings[*].cyy": 0.0, "bearings[*].czz": 0.0})
    table = rz.campbell(rz.assemble(rotor, "free-free-eb", 10), max_speed=10.0, count=41).critical_speeds()
    forward = next(c.speed for c in table if c.whirl == "forward")
    onset = rz.stability(with_parameter(rotor, "shaft.internal_damping", 0.01), max_speed=10.0, count=41).onset_speed
    assert onset == pytest.approx(forward, rel=1e-6)
