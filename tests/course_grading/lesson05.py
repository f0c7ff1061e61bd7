from .common import *  # noqa: F401,F403
"""Test-only hidden tests of lesson 05 (references: ritzedu's modal and campbell on rotors rebuilt here,
never the student's explorer; rpm = Omega / tau * 60 / (2 pi))."""

import numpy as np


def _lee(**bearing):
    from ritzedu.model import load

    rotor = load("lee2002")
    for i in range(len(rotor.bearings)):
        rotor = rotor.with_bearing(i, **bearing)
    return rotor


def ex1(rest_frequencies):
    from ritzedu.analysis import modal
    from ritzedu.assembly import assemble

    for k in (300.0, 1200.0):
        want = modal(assemble(_lee(kyy=k, kzz=k), "free-free-eb", 10), speed=0.0).frequencies[:2]
        agree(call(rest_frequencies, k, what=f"rest_frequencies({k})"), want, f"rest_frequencies({k})", rtol=1e-7)


def ex2(explorer, explorer_speeds):
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble

    # a value answer: only the lesson's own case exists; the explorer is never read here
    want = campbell(assemble(_lee(kyy=600.0), "free-free-eb", 10), max_speed=50.0, count=100).critical_speeds()
    agree(explorer_speeds, want.speeds, "explorer_speeds", rtol=1e-7)


def ex3(to_rpm):
    for speed, tau in ((3.7, 0.0021), (41.0, 0.00093), (0.5, 0.8)):
        got = number(call(to_rpm, speed, tau, what=f"to_rpm({speed}, {tau})"), f"to_rpm({speed}, {tau})")
        agree(got, speed / tau * 30.0 / np.pi, f"to_rpm({speed}, {tau})", rtol=1e-10)
