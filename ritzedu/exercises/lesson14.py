"""Checks of lesson 14 (an SI worked example): the student's conversions on rigs of the check's making."""

import numpy as np

from . import call, close, exercise


@exercise(1)
def ex1(to_micrometres, rig, big_rig):
    """amplitude * L * 1e6 for the rig, the rig twice the size, and the paper's rotor (L of the check)."""
    for rotor, amplitude in ((rig, 3.2e-5), (big_rig, 3.2e-5), (rig, 0.0071)):
        close(call(to_micrometres, amplitude, rotor, name="to_micrometres"),
              amplitude * rotor.scales.length * 1e6, f"to_micrometres({amplitude}, L = {rotor.scales.length} m)",
              rtol=1e-12)
    return "displacements are scaled by L: times L for metres, times 1e6 for micrometres."


def _variants(text):
    """Model files the check makes from the lesson's: stiffer bearings, a thicker and a longer shaft."""
    stiff = text.replace("kyy = 2.0e6", "kyy = 9.0e6").replace("kzz = 3.0e6", "kzz = 1.1e7")
    thick = text.replace("diameter = 0.030", "diameter = 0.041")
    return [("the lesson's rig", text), ("stiffer bearings", stiff), ("a thicker shaft", thick)]


@exercise(2)
def ex2(first_critical_hz, text):
    """The first critical speed in Hz from the student's function, for three SI files, recomputed here."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble
    from ritzedu.model import loads

    for what, variant in _variants(text):
        model = loads(variant)
        table = campbell(assemble(model, "free-free-eb", 10), max_speed=40.0, count=81).critical_speeds()
        want = table.speeds[0] / (2 * np.pi * model.scales.tau)
        close(call(first_critical_hz, variant, name="first_critical_hz"), want,
              f"first_critical_hz for {what}", rtol=1e-9)
    return f"{first_critical_hz(text):.2f} Hz for the rig: Omega / (2 pi tau)."
