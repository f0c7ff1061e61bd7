"""Checks of lesson 10 (writing a bearing plugin): the student's class, analysis and conversion, rerun.

Feedback only (grading happens elsewhere). Exercise 1 builds new instances of the student's class;
exercise 2 compares with the same rotor on tabulated bearings (the cross-coupling f c Omega as a straight
line in speed, exact for a linear table), not with the student's own result object; exercise 3 compares
with ritzedu's conversion by declared kind.
"""

import numpy as np

from . import call, close, exercise, require


@exercise(1)
def ex1(spring):
    """A BearingModel subclass with one declared stiffness k: K = k I and C = 0 for k of the check's choice."""
    from ritzedu.bearings import BearingModel

    require(isinstance(spring, BearingModel), f"spring should be an instance of a BearingModel subclass, "
                                              f"not {type(spring).__name__}")
    cls = type(spring)
    require([p.kind for p in cls.parameters] == ["stiffness"] and cls.parameters[0].name == "k",
            "declare exactly one parameter, Parameter('k', ..., 'stiffness', ...)")
    cls.check_contract()
    for k, speed in ((50.0, 3.0), (7.25, 0.0), (1234.0, 41.0)):
        K, C = cls(k=k).coefficients(speed)
        close(K, k * np.eye(2), f"K of Spring(k={k}) at speed {speed}")
        close(C, np.zeros((2, 2)), f"C of Spring(k={k})", atol=0.0)
    return "a model only answers: what are K and C at this speed?"


def _tabulated(f):
    """The crosscoupled rotor on tabulated bearings with k_yz = -k_zy = f c Omega (k = 100, c = 1)."""
    from ritzedu.model import Bearing, load

    cc, top = load("crosscoupled"), 60.0
    table = {"speeds": [0.0, top], "kyy": [100.0, 100.0], "kzz": [100.0, 100.0], "kyz": [0.0, f * top],
             "kzy": [0.0, -f * top], "cyy": [1.0, 1.0], "czz": [1.0, 1.0], "outside": "linear"}
    return cc.replace(bearings=tuple(Bearing(b.x, "tabulated", table) for b in cc.bearings))


@exercise(2)
def ex2(stability_with_swirl):
    """For two swirl ratios: the onset and its whirl frequency, against tabulated bearings with the same law."""
    from ritzedu.analysis import stability

    for f in (0.4, 0.3):
        result = call(stability_with_swirl, f, name="stability_with_swirl")
        require(hasattr(result, "onset_speed") and hasattr(result, "frequency"),
                f"stability_with_swirl({f}) should return what rz.stability returns")
        want = stability(_tabulated(f), max_speed=60.0, count=61, terms=8)
        require(result.onset_speed is not None, f"stability_with_swirl({f}) finds no onset below speed 60, but "
                                                "the rotor does go unstable there (is swirl = f on every bearing?)")
        close(result.onset_speed, want.onset_speed, f"stability_with_swirl({f}).onset_speed (compared with "
                                                    "tabulated bearings of the same law)", rtol=1e-7)
        close(result.frequency, want.frequency, f"stability_with_swirl({f}).frequency", rtol=1e-7)
    return "the unstable mode whirls at f times the spin speed: energy in ~ f c Omega, out ~ c omega."


@exercise(3)
def ex3(dimensionless):
    """k L^3/EI and c L^3/(tau EI) by hand, against ritzedu's conversion by declared kind, two machines."""
    from ritzedu.bearings import get_model
    from ritzedu.model import Scales

    linear = get_model("linear")
    for k, c, L, EI, tau in ((2e7, 800.0, 0.6, 6.4e4, 0.0016), (3.5e6, 120.0, 1.2, 2.1e5, 0.004)):
        got = call(dimensionless, k, c, L, EI, tau, name="dimensionless")
        want = linear.from_si({"kyy": k, "cyy": c}, Scales(tau=tau, length=L, flexural_rigidity=EI))
        require(isinstance(got, dict) and {"k", "c"} <= set(got), "dimensionless should return {'k': ..., 'c': ...}")
        close(got["k"], want["kyy"], f"k for k = {k:g} N/m, L = {L} m, EI = {EI:g} N m^2", rtol=1e-12)
        close(got["c"], want["cyy"], f"c for c = {c:g} N s/m, tau = {tau} s", rtol=1e-12)
    return "stiffness scales by L^3/EI, damping by L^3/(tau EI)."
