"""Checks of lesson 14 (an SI worked example): the student's conversions on rigs of the check's making.

Exercise 1 is judged by its defining property (the conversion is linear, and its factor in metres per
unit of dimensionless displacement is the rotor's length scale); exercise 2 against the critical-speed
table's own Hz column (``speeds_in("Hz")``), for model files the check makes.
"""

import numpy as np

from . import call, close, exercise


@exercise(1)
def ex1(to_micrometres, rig, big_rig):
    """Linear in the amplitude, with the factor L (m) per unit, for the rig and the rig twice the size."""
    for what, rotor in (("the rig", rig), ("the rig twice the size", big_rig)):
        length = rotor.scales.length
        got = [np.asarray(call(to_micrometres, a, rotor, name="to_micrometres"), dtype=float) for a in (3.2e-5, 0.0071)]
        close(got[0] * 1e-6 / 3.2e-5, length, f"to_micrometres(3.2e-5, {what}) in metres per unit of dimensionless "
              "displacement (displacements are scaled by the rotor's length)", rtol=1e-12)
        close(got[1] / got[0], 0.0071 / 3.2e-5, f"to_micrometres for {what}: the ratio of two amplitudes' "
              "conversions (the conversion is linear)", rtol=1e-12)
    return "displacements are scaled by L: times L for metres, times 1e6 for micrometres."


def _variants(text):
    """Model files the check makes from the lesson's: stiffer bearings, a thicker and a longer shaft."""
    stiff = text.replace("kyy = 2.0e6", "kyy = 9.0e6").replace("kzz = 3.0e6", "kzz = 1.1e7")
    thick = text.replace("diameter = 0.030", "diameter = 0.041")
    return [("the lesson's rig", text), ("stiffer bearings", stiff), ("a thicker shaft", thick)]


@exercise(2)
def ex2(first_critical_hz, text):
    """The first critical speed in Hz from the student's function, for three SI files, from the table's Hz column."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble
    from ritzedu.model import loads

    for what, variant in _variants(text):
        table = campbell(assemble(loads(variant), "free-free-eb", 10), max_speed=40.0, count=81).critical_speeds()
        close(call(first_critical_hz, variant, name="first_critical_hz"), table.speeds_in("Hz")[0],
              f"first_critical_hz for {what} (free-free-eb, N = 10, as the prompt fixes)", rtol=1e-9)
    return f"{first_critical_hz(text):.2f} Hz for the rig: Omega / (2 pi tau)."
