"""Checks of lesson 10 (writing a bearing plugin): the student's class, analysis and conversion, rerun."""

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


@exercise(2)
def ex2(stability_with_swirl):
    """For two swirl ratios: the bearings carry f, the onset is recomputed, and the whirl ratio is f."""
    from ritzedu.analysis import stability

    for f in (0.4, 0.3):
        result = call(stability_with_swirl, f, name="stability_with_swirl")
        rotor = result.system.rotor
        require(all(b.model == "swirl" and b.params.get("swirl") == f for b in rotor.bearings),
                f"stability_with_swirl({f}) should use the 'swirl' model with swirl = {f} on every bearing")
        again = stability(rotor, max_speed=60.0, count=61, terms=8)
        require(result.onset_speed is not None, f"no onset found for f = {f} below speed 60")
        close(result.onset_speed, again.onset_speed, f"the onset speed for f = {f}", rtol=1e-8)
        close(result.frequency / result.onset_speed, f, f"whirl frequency / onset speed for f = {f}", rtol=1e-5)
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
