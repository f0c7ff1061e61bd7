"""Checks of lesson 05 (critical speeds and the Campbell diagram, Fig. 3, Table 1)."""

import numpy as np

from . import call, close, exercise, lesson_rotor, require


def _rest_pair(k):
    from ritzedu.analysis import modal
    from ritzedu.assembly import assemble

    rotor = lesson_rotor()
    for i in range(len(rotor.bearings)):
        rotor = rotor.with_bearing(i, kyy=k, kzz=k)
    return modal(assemble(rotor, "free-free-eb", 10), speed=0.0).frequencies[:2]


@exercise(1)
def ex1(rest_frequencies):
    """The first pair at rest with isotropic bearings k: equal, and equal to the check's own solve, two k."""
    for k in (407.4, 905.0):
        got = call(rest_frequencies, k, name="rest_frequencies")
        want = _rest_pair(k)
        close(got, want, f"rest_frequencies({k})", rtol=1e-8)
        require(abs(got[0] - got[1]) < 1e-6 * abs(got[0]), f"rest_frequencies({k}) = {got}: should be an equal pair")
    return "an axisymmetric rotor has equal pairs at rest; k_yy != k_zz is what splits them in Fig. 3."


@exercise(2)
def ex2(explorer, explorer_speeds):
    """The explorer's k_yy slider is at 600 and the stored speeds are rz.campbell's for that rotor."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble

    require(explorer.values()["kyy"] == 600.0, f"the explorer's kyy slider is at {explorer.values()['kyy']}: "
                                               "use explorer.set(kyy=600.0)")
    stiffer = lesson_rotor()
    for i in range(len(stiffer.bearings)):
        stiffer = stiffer.with_bearing(i, kyy=600.0)
    reference = campbell(assemble(stiffer, "free-free-eb", 10), max_speed=50.0,
                         count=len(explorer.speeds)).critical_speeds()
    close(explorer_speeds, reference.speeds, "explorer_speeds (against rz.campbell for k_yy = 600)", rtol=1e-8)
    return "the explorer's table is ritzedu.campbell's, for the changed rotor."


@exercise(3)
def ex3(to_rpm):
    """rpm = Omega / tau * 60 / (2 pi), at the lesson's first critical speed and at the check's numbers."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble

    rotor = lesson_rotor()
    first = campbell(assemble(rotor, "free-free-eb", 10), max_speed=50.0, count=101).critical_speeds()
    cases = [(first.speeds[0], rotor.scales.tau, first.to_dict()[0]["speed_rpm"]),
             (3.0, 0.01, 3.0 / 0.01 * 30 / np.pi), (17.25, 0.0042, 17.25 / 0.0042 * 30 / np.pi)]
    for speed, tau, want in cases:
        close(call(to_rpm, speed, tau, name="to_rpm"), want, f"to_rpm({speed:.6g}, {tau})", rtol=1e-10)
    return f"the first critical speed is {to_rpm(first.speeds[0], rotor.scales.tau):.0f} rpm."
