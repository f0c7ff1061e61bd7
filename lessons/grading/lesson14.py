from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 14 (an SI worked example): the student's conversions on SI rigs made here.

References: ex1 amplitude * L * 1e6 with L the rotor's own length scale (a rig of 1.35 m, one of
0.42 m and the built-in ``stepped_rig``); ex2 the first critical speed of SI files written here
(other shafts, disks and bearings than the lesson's and the self-check's), Omega / (2 pi tau), found
as the prompt fixes (free-free-eb, N = 10, ``rz.campbell(max_speed=40, count=81)``).
"""

import numpy as np

_RIG = """
name = "grading rig"
units = "SI"

[shaft]
length = {length}
diameter = {diameter}
youngs_modulus = 2.05e11
poisson_ratio = 0.29
density = 7800.0

[[disks]]
x = {disk_x}
mass = {mass}
polar_inertia = {polar}
transverse_inertia = {transverse}

{bearings}"""

_DESIGNS = (
    {"length": 1.35, "diameter": 0.045, "disk_x": 0.42, "mass": 14.0, "polar": 0.07, "transverse": 0.036,
     "left": 0.06, "right": 1.29, "kyy": 4.5e6, "kzz": 6.0e6},
    {"length": 0.42, "diameter": 0.022, "disk_x": 0.3, "mass": 2.6, "polar": 0.004, "transverse": 0.0021,
     "left": 0.02, "right": 0.36, "kyy": 1.2e6, "kzz": 0.8e6},
)


def _texts():
    """The SI files of the designs: two equal linear bearings each (damping 350 and 420 N s/m)."""
    texts = []
    for design in _DESIGNS:
        bearing = "[[bearings]]\nx = {}\nmodel = \"linear\"\nkyy = {kyy}\nkzz = {kzz}\ncyy = 350.0\nczz = 420.0\n"
        bearings = "\n".join(bearing.format(design[end], **design) for end in ("left", "right"))
        texts.append(_RIG.format(bearings=bearings, **design))
    return texts


def ex1(to_micrometres, rig, big_rig):
    """to_micrometres for rigs of 1.35 m and 0.42 m and the built-in stepped_rig, three amplitudes."""
    import ritzedu as rz

    rotors = [rz.loads(text) for text in _texts()] + [rz.load("stepped_rig")]
    for k, rotor in enumerate(rotors):
        for amplitude in (2.7e-5, 4.4e-4, 1.3e-6):
            what = f"to_micrometres({amplitude:g}, test rotor {k + 1})"
            agree(call(to_micrometres, amplitude, rotor, what=what), amplitude * rotor.scales.length * 1e6, what,
                  rtol=1e-10)


_FIRST_HZ = {}


def _first_hz(text):
    """The first critical speed of an SI file in Hz, as the prompt defines it (computed once per file)."""
    if text not in _FIRST_HZ:
        import ritzedu as rz

        model = rz.loads(text)
        speeds = rz.campbell(rz.assemble(model, "free-free-eb", 10), max_speed=40.0, count=81).critical_speeds().speeds
        check(len(speeds) > 0, "the test's rig should have a critical speed below 40")
        _FIRST_HZ[text] = speeds[0] / (2 * np.pi * model.scales.tau)
    return _FIRST_HZ[text]


def ex2(first_critical_hz, RIG):
    """first_critical_hz for two SI files written here."""
    for k, text in enumerate(_texts()):
        what = f"first_critical_hz(test rig {k + 1})"
        agree(number(call(first_critical_hz, text, what=what), what), _first_hz(text), what, rtol=1e-8)
