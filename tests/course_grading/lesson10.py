from .common import *  # noqa: F401,F403
"""Test-only hidden tests of lesson 10 (references: K = k I, C = 0 by definition; the onset speed of a
swirl-bearing rotor computed here with a bearing class of the test's own; k L^3/EI, c L^3/(tau EI))."""

import numpy as np


def ex1(spring):
    from ritzedu.bearings import BearingModel

    cls = type(spring)  # the class itself, never what the object says about itself
    check(isinstance(cls, type) and issubclass(cls, BearingModel), "spring should be an instance of a "
                                                                    "BearingModel subclass")
    agree(number(spring.params["k"], "spring's k"), 50.0, "spring's k")
    for k, speed in ((7.25, 0.0), (1234.0, 41.0)):
        try:
            K, C = cls(k=k).coefficients(speed)
        except Exception:
            raise Wrong(f"Spring(k={k}).coefficients({speed}) failed") from None
        agree(K, k * np.eye(2), f"K of Spring(k={k}) at speed {speed}")
        agree(C, np.zeros((2, 2)), f"C of Spring(k={k}) at speed {speed}")


def _onset(f):
    from ritzedu.analysis import stability
    from ritzedu.bearings import BearingModel, Parameter
    from ritzedu.model import Bearing, load
    from ritzedu.registry import register

    class HiddenSwirl(BearingModel):
        name = "hidden-swirl"
        description = "the test's own swirl bearing"
        speed_dependent = True
        parameters = (Parameter("k", "k", "stiffness"), Parameter("c", "c", "damping"),
                      Parameter("swirl", "f", "dimensionless"))

        def coefficients(self, speed):
            q = self.params["swirl"] * self.params["c"] * speed
            return np.array([[self.params["k"], q], [-q, self.params["k"]]]), self.params["c"] * np.eye(2)

    register("bearings", "hidden-swirl", HiddenSwirl)
    cc = load("crosscoupled")
    rotor = cc.replace(bearings=tuple(Bearing(b.x, "hidden-swirl", {"k": 100.0, "c": 1.0, "swirl": f})
                                      for b in cc.bearings))
    return stability(rotor, max_speed=60.0, count=61, terms=8).onset_speed


def ex2(stability_with_swirl):
    for f in (0.35, 0.45):
        result = call(stability_with_swirl, f, what=f"stability_with_swirl({f})")
        try:
            got = result.onset_speed
        except Exception:
            raise Wrong(f"stability_with_swirl({f}) should return rz.stability's result") from None
        agree(number(got, f"the onset speed for f = {f}"), _onset(f), f"the onset speed for f = {f}", rtol=1e-7)


def ex3(dimensionless):
    for k, c, L, EI, tau in ((3.5e6, 120.0, 1.2, 2.1e5, 0.004), (9.1e5, 47.0, 0.35, 1.3e4, 0.0007)):
        got = call(dimensionless, k, c, L, EI, tau, what="dimensionless")
        check(isinstance(got, dict) and {"k", "c"} <= set(got), "dimensionless should return {'k': ..., 'c': ...}")
        agree(number(got["k"], "k"), k * L**3 / EI, f"k for k = {k:g} N/m, L = {L} m", rtol=1e-12)
        agree(number(got["c"], "c"), c * L**3 / (tau * EI), f"c for c = {c:g} N s/m, tau = {tau} s", rtol=1e-12)
