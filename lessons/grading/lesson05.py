from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 05 (critical speeds and the Campbell diagram, Fig. 3, Table 1).

References: the eigenvalues of the state matrices (Eq. 27) solved here with scipy, ritzedu's campbell
on the rotor rebuilt here (never the student's explorer), and rpm = Omega / tau * 60 / (2 pi).
"""

import numpy as np


def _lesson_rotor(**bearing):
    from ritzedu.model import load

    rotor = load("lee2002")
    for i in range(len(rotor.bearings)):
        rotor = rotor.with_bearing(i, **bearing)
    return rotor


def ex1(rest_frequencies):
    import scipy.linalg
    from ritzedu.assembly import assemble

    for k in (300.0, 520.0, 1200.0):
        system = assemble(_lesson_rotor(kyy=k, kzz=k), "free-free-eb", 10)
        S, R = system.state_matrices(0.0)
        lam = scipy.linalg.eigvals(R, S)
        want = np.sort(lam.imag[lam.imag > 1e-9])[:2]
        got = array(call(rest_frequencies, k, what=f"rest_frequencies({k})"), f"rest_frequencies({k})", shape=(2,))
        agree(np.sort(got), want, f"rest_frequencies({k})", rtol=1e-7)


def ex2(explorer, speeds_at):
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble

    # the explorer is the student's object: it is never read here, only the speeds are compared
    for kyy in (520.0, 730.0):
        want = campbell(assemble(_lesson_rotor(kyy=kyy), "free-free-eb", 10), max_speed=50.0,
                        count=26).critical_speeds().speeds
        got = array(call(speeds_at, kyy, what=f"speeds_at({kyy})"), f"speeds_at({kyy})")
        agree(got, want, f"speeds_at({kyy}) (the critical speeds below 50 with k_yy = {kyy} on both bearings)",
              rtol=1e-7)


def ex3(to_rpm):
    for speed, tau in ((3.7, 0.0021), (41.0, 0.00093), (0.5, 0.8), (12.25, 0.0016)):
        got = number(call(to_rpm, speed, tau, what=f"to_rpm({speed}, {tau})"), f"to_rpm({speed}, {tau})")
        agree(got, speed / tau * 30.0 / np.pi, f"to_rpm({speed}, {tau})", rtol=1e-10)
