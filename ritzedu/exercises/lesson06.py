"""Checks of lesson 06 (log decrements and stability, Eq. 29): the student's functions, recomputed."""

import numpy as np

from . import call, close, exercise, lesson_rotor, require


@exercise(1)
def ex1(zeta_from_delta):
    """Inverting delta = 2 pi zeta / sqrt(1 - zeta^2): Table 1's third row and the check's own decrements."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble

    third = campbell(assemble(lesson_rotor(), "free-free-eb", 10), max_speed=50.0, count=51).critical_speeds()[2]
    cases = [(third.log_decrement, third.damping_ratio)]
    cases += [(2 * np.pi * z / np.sqrt(1 - z * z), z) for z in (0.01, 0.3, 0.7)]
    for delta, want in cases:
        close(call(zeta_from_delta, delta, name="zeta_from_delta"), want, f"zeta_from_delta({delta:.6g})", rtol=1e-8)
    return f"zeta = {third.damping_ratio:.4f} for critical speed 3, the most strongly damped one."


def _onset(q, **kw):
    from ritzedu.analysis import stability

    rotor = lesson_rotor()
    for i in range(len(rotor.bearings)):
        rotor = rotor.with_bearing(i, kyz=q, kzy=-q)
    return stability(rotor, max_speed=50.0, count=51, terms=8).onset_speed


@exercise(2)
def ex2(onset_for):
    """The onset speed for constant cross-coupling q, recomputed by the check at q = 40 and q = 30."""
    for q in (40.0, 30.0):
        got, want = call(onset_for, q, name="onset_for"), _onset(q)
        require(got is not None, f"onset_for({q}) is None, but the rotor goes unstable at {want:.4f}")
        close(got, want, f"onset_for({q})", rtol=1e-6)
    return f"unstable above speed {onset_for(40.0):.4f} at q = 40, {onset_for(30.0):.4f} at q = 30."


def _forward_critical(k):
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble

    rotor = lesson_rotor()
    for i in range(len(rotor.bearings)):
        rotor = rotor.with_bearing(i, kyy=k, kzz=k, cyy=0.0, czz=0.0)
    table = campbell(assemble(rotor, "free-free-eb", 10), max_speed=10.0, count=41).critical_speeds()
    return next(c.speed for c in table if c.whirl == "forward")


@exercise(3)
def ex3(internal_onset):
    """Internal damping alone on a symmetric rotor: onset at the forward critical speed, for two k."""
    for k in (407.4, 650.0):
        got = call(internal_onset, k, name="internal_onset")
        want = _forward_critical(k)
        require(got is not None, f"internal_onset({k}) is None: the rotor should be unstable below speed 10")
        close(got, want, f"internal_onset({k}) (against the forward critical speed)", rtol=1e-4)
    return ("the rotating shaft sees the forward whirl at omega - Omega, which changes sign at the "
            "critical speed.")
