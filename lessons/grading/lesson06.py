from .common import *  # noqa: F401,F403
# Hidden tests of lesson 06 (log decrements and stability): the student's functions on the test's inputs.
#
# References: exercise 1 inverts Eq. (29)'s delta = 2 pi zeta / sqrt(1 - zeta^2) for damping ratios the
# test chooses (closed form); exercise 2 recomputes rz.stability for cross-couplings the lesson never uses
# (one of them stable: onset None); exercise 3 compares with the forward critical speed of the undamped
# isotropic rotor (an independent route: a Campbell crossing, not a stability onset), which the onset
# equals to ~1e-10 here.

import numpy as np


def _lee():
    import ritzedu as rz

    return rz.load("lee2002")


def ex1(zeta_from_delta):
    for zeta in (0.0017, 0.047, 0.2, 0.55, 0.91):
        delta = 2 * np.pi * zeta / np.sqrt(1 - zeta**2)
        got = number(call(zeta_from_delta, delta, what="zeta_from_delta"), "zeta_from_delta(delta)")
        agree(got, zeta, f"zeta_from_delta for a decrement of the test's (zeta near {zeta:.2g})", rtol=1e-9)


def _coupled(q):
    rotor = _lee()
    for i in range(len(rotor.bearings)):
        rotor = rotor.with_bearing(i, kyz=q, kzy=-q)
    return rotor


def ex2(onset_for):
    import ritzedu as rz

    for q in (27.5, 36.0, 47.0, 12.0):
        want = rz.stability(_coupled(q), max_speed=50.0, count=51, terms=8).onset_speed
        got = call(onset_for, q, what="onset_for")
        if want is None:
            check(got is None, f"onset_for({q}) is not right")
        else:
            check(got is not None, f"onset_for({q}) is None, but the rotor goes unstable below speed 50")
            agree(number(got, f"onset_for({q})"), want, f"onset_for({q})", rtol=1e-6)


def _forward_critical(k):
    import ritzedu as rz

    from ritzedu.model.edit import with_parameters

    rotor = with_parameters(_lee(), {"bearings[*].kyy": k, "bearings[*].kzz": k, "bearings[*].cyy": 0.0,
                                     "bearings[*].czz": 0.0})
    table = rz.campbell(rz.assemble(rotor, "free-free-eb", 10), max_speed=10.0, count=41).critical_speeds()
    return next(c.speed for c in table if c.whirl == "forward")


def ex3(internal_onset):
    for k in (290.0, 520.0, 880.0):
        got = call(internal_onset, k, what="internal_onset")
        check(got is not None, f"internal_onset({k}) is None, but the rotor goes unstable below speed 10")
        agree(number(got, f"internal_onset({k})"), _forward_critical(k), f"internal_onset({k})", rtol=1e-6)
