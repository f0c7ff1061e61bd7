"""Checks of lesson 06 (log decrements and stability, Eq. 29): the student's functions on the check's inputs.

Feedback only (grading happens elsewhere). Each check builds its own inputs and verifies a defining
property or compares with another route through the package: exercise 1 puts the returned damping
ratio back into Eq. (29); exercise 2 reads the onset off ``rz.stability_map``; exercise 3 compares with
the forward critical speed (a Campbell crossing) of the undamped isotropic rotor.
"""

import numpy as np

from . import call, close, exercise, lesson_rotor, number, require


@exercise(1)
def ex1(zeta_from_delta):
    """The returned zeta reproduces delta through Eq. (29), for decrements the check chooses."""
    for delta in (0.02, 0.79, 3.1, 9.0):
        zeta = number(call(zeta_from_delta, delta, name="zeta_from_delta"), f"zeta_from_delta({delta})")
        require(0.0 < float(zeta) < 1.0, f"zeta_from_delta({delta}) should be a damping ratio between 0 and 1")
        back = 2 * np.pi * float(zeta) / np.sqrt(1 - float(zeta) ** 2)
        close(back, delta, f"2 pi zeta / sqrt(1 - zeta^2) with your zeta_from_delta({delta}) (it should give "
                           f"back {delta})", rtol=1e-8)
    return "zeta = delta / sqrt(4 pi^2 + delta^2); for small delta, zeta ~ delta / (2 pi)."


@exercise(2)
def ex2(onset_for):
    """The onset for constant cross-coupling q, against rz.stability_map at the same q (and a stable q)."""
    from ritzedu.analysis import stability_map

    fields = {"bearings[*].kyz": 1.0, "bearings[*].kzy": -1.0}
    qs = (40.0, 30.0, 10.0)
    smap = stability_map(lesson_rotor(), fields, qs, max_speed=50.0, count=51, terms=8)
    for q, want in zip(qs, smap.onset_speeds):
        got = call(onset_for, q, name="onset_for", allow_none=True)   # None: stable up to speed 50
        if np.isnan(want):
            require(got is None, f"onset_for({q}) is off: at this q the rotor stays stable up to speed 50 "
                                 "(the prompt says what to return then)")
            continue
        require(got is not None, f"onset_for({q}) is None, but at this q the rotor goes unstable below speed 50")
        close(got, want, f"onset_for({q}) (compared with rz.stability_map at q = {q}; the prompt fixes "
                         "max_speed=50, count=51, terms=8)", rtol=1e-6)
    return "the larger the cross-coupling, the lower the onset speed; small q is absorbed by the damping."


def _forward_critical(k):
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble
    from ritzedu.model.edit import with_parameters

    rotor = with_parameters(lesson_rotor(), {"bearings[*].kyy": k, "bearings[*].kzz": k,
                                             "bearings[*].cyy": 0.0, "bearings[*].czz": 0.0})
    table = campbell(assemble(rotor, "free-free-eb", 10), max_speed=10.0, count=41).critical_speeds()
    return next(c.speed for c in table if c.whirl == "forward")


@exercise(3)
def ex3(internal_onset):
    """Internal damping alone on a symmetric rotor: onset at the forward critical speed, for two k."""
    for k in (407.4, 650.0):
        got = call(internal_onset, k, name="internal_onset", allow_none=True)
        require(got is not None, f"internal_onset({k}) is None: with these bearings the rotor should go "
                                 "unstable below speed 10 (check the damping you removed and eta = 0.01)")
        close(got, _forward_critical(k), f"internal_onset({k}) (compared with the forward critical speed of "
                                         "the same rotor without internal damping; the prompt fixes N = 10, "
                                         "max_speed=10, count=41)", rtol=1e-6)
    return ("the rotating shaft sees the forward whirl at omega - Omega, which changes sign at the "
            "critical speed.")
