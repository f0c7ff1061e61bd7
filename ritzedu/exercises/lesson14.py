"""Checks of lesson 14 (an SI worked example): the student's conversions on rigs of the check's making.

Both use rotors and model files the check makes (its own SI rig and the built-in ``stepped_rig``),
never the objects the notebook passes. Exercise 1 is judged by its defining property (the conversion is
linear, and its factor in metres per unit of dimensionless displacement is the rotor's length scale);
exercise 2 against the critical-speed table's own Hz column (``speeds_in("Hz")``).
"""

import numpy as np

from . import call, close, exercise


# the check's own SI rig (not the lesson's): a longer, thicker shaft, the disk nearer the middle
_RIG = """
name = "check rig"
units = "SI"
[shaft]
length = 0.9
diameter = 0.032
youngs_modulus = 2.1e11
poisson_ratio = 0.3
density = 7850.0
[[disks]]
x = 0.5
mass = 7.2
polar_inertia = 0.036
transverse_inertia = 0.0185
[[bearings]]
x = 0.04
model = "linear"
kyy = 2.5e6
kzz = 3.5e6
cyy = 250.0
czz = 220.0
[[bearings]]
x = 0.86
model = "isotropic"
k = 2.5e6
c = 250.0
"""


def _rotors():
    """The check's rig and the built-in stepped_rig (length scales 0.9 m and 1.2 m)."""
    from ritzedu.model import load, loads

    return (("the check's rig", loads(_RIG, source="check rig")), ("the built-in stepped_rig", load("stepped_rig")))


@exercise(1)
def ex1(to_micrometres, rig, big_rig):
    """Linear in the amplitude, with the factor L (m) per unit, for rotors of the check's choosing."""
    for what, rotor in _rotors():
        length = rotor.scales.length
        got = [np.asarray(call(to_micrometres, a, rotor, name="to_micrometres"), dtype=float) for a in (3.2e-5, 0.0071)]
        close(got[0] * 1e-6 / 3.2e-5, length, f"to_micrometres(3.2e-5, {what}) in metres per unit of dimensionless "
              "displacement (displacements are scaled by the rotor's length)", rtol=1e-12)
        close(got[1] / got[0], 0.0071 / 3.2e-5, f"to_micrometres for {what}: the ratio of two amplitudes' "
              "conversions (the conversion is linear)", rtol=1e-12)
    return "displacements are scaled by L: times L for metres, times 1e6 for micrometres."


def _variants():
    """Model files the check makes: its own rig, with stiffer bearings, and with a thicker shaft."""
    stiff = _RIG.replace("kyy = 2.5e6", "kyy = 9.0e6").replace("kzz = 3.5e6", "kzz = 1.1e7")
    thick = _RIG.replace("diameter = 0.032", "diameter = 0.041")
    return [("the check's rig", _RIG), ("its rig with stiffer bearings", stiff), ("its rig with a thicker shaft", thick)]


@exercise(2)
def ex2(first_critical_hz, text):
    """The first critical speed in Hz from the student's function, for three SI files, from the table's Hz column."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble
    from ritzedu.model import loads

    for what, variant in _variants():
        table = campbell(assemble(loads(variant), "free-free-eb", 10), max_speed=40.0, count=81).critical_speeds()
        close(call(first_critical_hz, variant, name="first_critical_hz"), table.speeds_in("Hz")[0],
              f"first_critical_hz for {what} (free-free-eb, N = 10, as the prompt fixes)", rtol=1e-9)
    return "Omega / (2 pi tau): a dimensionless speed in units of 1/tau rad/s, divided by 2 pi."
