"""Every public method that takes a speed, a number, a flag, a name or a result refuses a wrong
one with ritzedu's own error naming the argument (property test over random rotors).

The class of failure: a method passing its argument straight to ``float()``, numpy or
``getattr`` (``RitzSystem.K("a")``: a raw ValueError; ``local_maxima(low="a")``: numpy's
UFuncTypeError; ``Supports().plane("q")``: an AttributeError), or accepting a value that
gives a silently wrong answer (``with_damping_scale(-1)``: negative damping; ``K(nan)``: a
NaN matrix). The reference is the documented contract of each method (its Parameters and
Raises sections): no numerical reference is involved.
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ritzedu as rz
from ritzedu.errors import RitzeduError

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")


@st.composite
def rotors(draw):
    """A rotor with 1-3 disks (an unbalance response needs one) and 2-3 anisotropic,
    cross-coupled, damped linear bearings."""
    disks = tuple(rz.Disk(draw(st.floats(0.0, 1.0)), draw(st.floats(0.05, 1.0)), draw(st.floats(0.0, 0.2)),
                          draw(st.floats(0.0, 0.2))) for _ in range(draw(st.integers(1, 3))))
    xs = draw(st.lists(st.integers(0, 4), min_size=2, max_size=3, unique=True))
    bearings = tuple(rz.Bearing(x / 4, "linear", {
        "kyy": draw(st.floats(50.0, 1e3)), "kzz": draw(st.floats(50.0, 1e3)),
        "kyz": draw(st.floats(-30.0, 30.0)), "kzy": draw(st.floats(-30.0, 30.0)),
        "cyy": draw(st.floats(0.0, 5.0)), "czz": draw(st.floats(0.0, 5.0))}) for x in xs)
    return rz.Rotor(rz.Shaft(2738.0, 0.025), disks, bearings)


class Objects:
    """The system and results of one rotor, each made only when a case asks for it."""

    def __init__(self, rotor):
        self.rotor = rotor
        self.system = rz.assemble(rotor, "legendre", 4)

    def __getattr__(self, name):
        made = {"response": lambda: rz.unbalance_response(self.system, [1.0, 2.0, 3.0]),
                "campbell": lambda: rz.campbell(self.system, count=5, max_speed=5.0),
                "shape": lambda: rz.mode_shape(self.system, 1.0),
                "modal": lambda: rz.modal(self.system, 1.0),
                "stability": lambda: rz.stability(self.system, max_speed=5.0, count=5),
                "transient": lambda: rz.run_up_response(self.system, 1.0, 3.0, acceleration=1.0)}[name]()
        setattr(self, name, made)
        return made


SPEEDS = ["a", None, [1.0, 2.0], float("nan"), float("inf"), -1.0, True, 1e300, 1j]
NUMBERS = ["a", None, [1.0, 2.0], float("nan"), float("inf"), True, 1j]
FACTORS = NUMBERS + [-1.0, -1e-9]
FLAGS = ["yes", 1, 0.0, None, [True]]
COUNTS = ["a", None, -1, 0, 1, 2.5, 1e300, True, 10 ** 9]
INDICES = ["a", None, -1, 2.5, 10 ** 6, True, [0, 1]]
NAMES = ["q", 5, None, [1], ["v"], ""]
RESULTS = [3.0, "lee2002", None, [], [3.0], (), {"a": 1}]

P = "ritzedu.plotting"
SPEED_METHODS = ["K", "C", "G", "matrices", "bearing_matrices", "bearing_blocks", "state_matrices", "state_matrix",
                 "eigen_matrix", "require_finite", "has_rigid_body_freedom", "is_restrained"]


def _system_method(method):
    return lambda o, v: getattr(o.system, method)(v)


# (argument named in the message, bad values, call on (objects, value))
CASES = [("speed", SPEEDS, _system_method(m)) for m in SPEED_METHODS] + [
    ("factor", FACTORS, lambda o, v: o.system.with_damping_scale(v)),
    ("terms", [c for c in COUNTS if c != 1], lambda o, v: o.system.leading(v)),
    ("field", NAMES, lambda o, v: o.system.field_values(0.5, v)),
    ("x", ["a", None, True, -0.1, 1.5, float("nan")], lambda o, v: o.system.field_values(v, "v")),
    ("plane", NAMES, lambda o, v: o.rotor.supports.plane(v)),
    ("low", NUMBERS[:1] + NUMBERS[2:], lambda o, v: o.response.local_maxima(1.0, low=v)),
    ("high", NUMBERS[:1] + NUMBERS[2:], lambda o, v: o.response.local_maxima(1.0, high=v)),
    ("field", NAMES, lambda o, v: o.response.local_maxima(1.0, v)),
    ("field", NAMES, lambda o, v: o.response.magnitude(1.0, v)),
    ("unwrap", FLAGS, lambda o, v: o.response.phase_deg(1.0, "v", v)),
    ("speed", SPEEDS, lambda o, v: o.response.orbit(1.0, v)),
    ("count", COUNTS, lambda o, v: o.response.orbit(1.0, 1.0, v)),
    ("count", COUNTS, lambda o, v: o.shape.orbit(0.5, v)),
    ("x", ["a", None, True, -0.1, 1.5, float("nan")], lambda o, v: o.shape.at(v)),
    ("unit", NAMES, lambda o, v: o.modal.frequencies_in(v)),
    ("count", ["a", -1, 0, 2.5, True], lambda o, v: o.modal.rows(v)),
    ("i", INDICES, lambda o, v: o.campbell.vectors_at(v)),
    ("branch", INDICES, lambda o, v: o.campbell.branch_whirl(v)),
    ("xtol", FACTORS + [0.0], lambda o, v: o.campbell.critical_speeds(xtol=v)),
    ("all_modes", FLAGS, lambda o, v: o.campbell.critical_speeds(all_modes=v)),
    ("unit", NAMES, lambda o, v: o.campbell.critical_speeds().speeds_in(v)),
    ("start", NUMBERS[:1] + NUMBERS[2:], lambda o, v: o.transient.orbit(1.0, v)),
    ("stop", NUMBERS[:1] + NUMBERS[2:], lambda o, v: o.transient.orbit(1.0, None, v)),
    ("revolutions", [c for c in COUNTS if c not in (1, 10 ** 9)],
     lambda o, v: o.transient.harmonic_amplitude(1.0, "v", v)),
    # plot helpers: the result drawn, one or (where documented) a list of them
    ("result", RESULTS + ["system"], lambda o, v: _plot("plot_campbell", o, v)),
    ("shapes", RESULTS + ["system"], lambda o, v: _plot("plot_ellipse_parameters", o, v)),
    ("shape", RESULTS + ["response"], lambda o, v: _plot("plot_mode_3d", o, v)),
    ("shape", RESULTS + ["response"], lambda o, v: _plot("plot_mode_orbits", o, v)),
    ("response", RESULTS + ["shape"], lambda o, v: _plot("plot_response_orbits", o, v, 1.0)),
    ("responses", RESULTS + ["campbell"], lambda o, v: _plot("plot_unbalance_response", o, v)),
    ("result", RESULTS + ["response"], lambda o, v: _plot("plot_transient", o, v)),
    ("rotor", RESULTS + ["system"], lambda o, v: _plot("plot_rotor", o, v)),
    ("result", RESULTS + ["campbell"], lambda o, v: _plot("plot_stability", o, v)),
    ("smap", RESULTS + ["stability"], lambda o, v: _plot("plot_stability_map", o, v)),
]


def _plot(name, objects, value, *args):
    """Call plot helper ``name`` on ``value``, a bad value or the name of a result of the wrong kind."""
    import importlib

    import matplotlib.pyplot as plt

    if isinstance(value, str) and value in ("system", "response", "shape", "campbell", "stability"):
        value = getattr(objects, value)
    try:
        return getattr(importlib.import_module(P), name)(value, *args)
    finally:
        plt.close("all")


@st.composite
def misuse(draw):
    index = draw(st.integers(0, len(CASES) - 1))
    named, values, call = CASES[index]
    return index, named, draw(st.sampled_from(values)), call


@settings(max_examples=40, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(rotor=rotors(), case=misuse())
def test_a_wrong_argument_to_any_public_method_is_a_ritzedu_error_naming_it(rotor, case):
    index, named, value, call = case
    objects = Objects(rotor)
    try:
        call(objects, value)
    except RitzeduError as exc:
        message = str(exc)
        assert message.startswith(f"{named} ") or f" {named} = " in message or message.startswith(f"{named}:"), \
            f"case {index}: {message!r} does not name {named!r}"
        assert "\n" not in message
    except Exception as exc:  # noqa: BLE001 - the point of the test
        pytest.fail(f"case {index} ({named} = {value!r}) raised a foreign {type(exc).__name__}: {exc}")
    else:
        pytest.fail(f"case {index}: {named} = {value!r} was accepted")


def test_every_case_of_the_table_is_refused_on_one_rotor():
    """The table itself, value by value, on the paper's rotor: no case passes by luck of the draw."""
    objects, wrong = Objects(rz.load("lee2002")), []
    for index, (named, values, call) in enumerate(CASES):
        for value in values:
            try:
                call(objects, value)
                wrong.append((index, named, value, "accepted"))
            except RitzeduError as exc:
                if named not in str(exc):
                    wrong.append((index, named, value, str(exc)))
            except Exception as exc:  # noqa: BLE001 - the point of the test
                wrong.append((index, named, value, f"{type(exc).__name__}: {exc}"))
    assert not wrong, wrong


def test_good_arguments_of_every_numeric_kind_are_still_accepted():
    """numpy scalars, ints and plain floats are speeds, counts and flags as before."""
    system = rz.assemble(rz.load("lee2002"), "legendre", 4)
    np.testing.assert_array_equal(system.K(np.float64(2.0)), system.K(2))
    np.testing.assert_array_equal(system.K(np.float32(2.0)), system.K(2.0))
    assert system.with_damping_scale(0).C_shaft.max() == 0.0 and system.with_damping_scale(1) is system
    response = rz.unbalance_response(system, [1.0, 2.0, 3.0])
    assert response.orbit(1.0, np.float64(2.0), np.int64(5))[0].shape == (5,)
    np.testing.assert_array_equal(response.phase_deg(1.0, "v", np.bool_(True)), response.phase_deg(1.0, "v", True))
    assert rz.Supports().plane("z") == ("free", "free")
    np.testing.assert_array_equal(response.local_maxima(1.0, low=np.float64(0.0), high=10),
                                  response.local_maxima(1.0, low=0.0, high=10.0))
    camp = rz.campbell(system, count=5, max_speed=5.0)
    assert camp.vectors_at(np.int64(0)).shape == camp.vectors_at(0).shape
