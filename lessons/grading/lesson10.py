from .common import *  # noqa: F401,F403
# Hidden tests of lesson 10 (writing a bearing plugin): the student's class, analysis and conversion.
#
# References: exercise 1 builds new instances of the student's class with stiffnesses of the test's (K = k I,
# C = 0 exactly), checks the declared parameter (required, of kind "stiffness", so from_si scales it by
# L^3/EI); exercise 2 compares with the same rotor on *tabulated* bearings whose cross-coupling f c Omega
# is a straight line in speed (an independent route, exact for a linear table); exercise 3 compares with
# ritzedu's conversion by declared kind (the built-in linear model's from_si).

import numpy as np


def ex1(spring):
    from ritzedu.bearings import BearingModel
    from ritzedu.errors import ModelError
    from ritzedu.model import Scales

    check(isinstance(spring, BearingModel) and type(spring) is not BearingModel,
          "spring should be an instance of your BearingModel subclass")
    cls = type(spring)
    check(cls.name == "spring", "the class should be named 'spring' (name = \"spring\")")
    params = cls.parameters
    check(len(params) == 1 and params[0].name == "k" and params[0].kind == "stiffness",
          "the class should declare exactly one parameter, k, of kind 'stiffness'")
    agree(number(spring.params["k"], "spring.params['k']"), 50.0, "the stiffness of spring", rtol=1e-12)
    for k, speed in ((3.7, 0.0), (812.0, 13.0), (0.05, 47.5)):
        model = call(lambda: cls(k=k), what=f"your class with k = {k:g}")
        K, C = call(model.coefficients, speed, what=f"coefficients({speed:g})")
        agree(K, k * np.eye(2), f"K of a spring of the test's (k = {k:g}) at speed {speed:g}", rtol=1e-12)
        agree(C, np.zeros((2, 2)), f"C of a spring of the test's (k = {k:g})", atol=0.0)
    try:
        cls()
    except ModelError:
        pass
    else:
        raise Wrong("k should be required: constructing the class without k should raise a ModelError")
    scales = Scales(tau=0.003, length=0.9, flexural_rigidity=1.1e5)
    converted = call(cls.from_si, {"k": 2.5e6}, scales, what="from_si")
    agree(number(converted["k"], "from_si(...)['k']"), 2.5e6 * 0.9**3 / 1.1e5,
          "k converted from SI by its declared kind", rtol=1e-12)


def _tabulated(f):
    import ritzedu as rz

    cc = rz.load("crosscoupled")
    top = 60.0
    table = {"speeds": [0.0, top], "kyy": [100.0, 100.0], "kzz": [100.0, 100.0], "kyz": [0.0, f * top],
             "kzy": [0.0, -f * top], "cyy": [1.0, 1.0], "czz": [1.0, 1.0], "outside": "linear"}
    return cc.replace(bearings=tuple(rz.Bearing(b.x, "tabulated", table) for b in cc.bearings))


def ex2(stability_with_swirl):
    import ritzedu as rz

    for f in (0.35, 0.45):
        want = rz.stability(_tabulated(f), max_speed=60.0, count=61, terms=8)
        result = call(stability_with_swirl, f, what="stability_with_swirl")
        what = f"stability_with_swirl({f})"
        try:
            onset, frequency = result.onset_speed, result.frequency
        except AttributeError:
            raise Wrong(f"{what} should return the result of rz.stability") from None
        agree(number(onset, f"{what}.onset_speed"), want.onset_speed, f"{what}.onset_speed", rtol=1e-7)
        agree(number(frequency, f"{what}.frequency"), want.frequency, f"{what}.frequency", rtol=1e-7)


def ex3(dimensionless):
    from ritzedu.bearings import get_model
    from ritzedu.model import Scales

    linear = get_model("linear")
    for k, c, L, EI, tau in ((8.1e6, 310.0, 0.45, 3.3e4, 0.0021), (1.2e8, 4.5e3, 2.2, 9.7e6, 0.011),
                             (6.0e5, 12.0, 0.3, 1.5e3, 0.0009)):
        got = call(dimensionless, k, c, L, EI, tau, what="dimensionless")
        want = linear.from_si({"kyy": k, "cyy": c}, Scales(tau=tau, length=L, flexural_rigidity=EI))
        try:
            got_k, got_c = got["k"], got["c"]
        except (TypeError, KeyError, IndexError):
            raise Wrong("dimensionless should return a dict {'k': ..., 'c': ...}") from None
        agree(number(got_k, "k"), want["kyy"], f"k for a machine of the test's (k = {k:g} N/m)", rtol=1e-12)
        agree(number(got_c, "c"), want["cyy"], f"c for a machine of the test's (c = {c:g} N s/m)", rtol=1e-12)
