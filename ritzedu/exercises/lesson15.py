"""Checks of lesson 15 (a real machine): the student's functions rerun on stepped rotors of the check's making."""

import functools

import numpy as np

from . import Hint, call, exercise, lesson_rotor, require

# a second stepped shaft, not the lesson's: solid ends, a hollow tapered middle with a heavy sleeve
_OTHER = """
units = "SI"
name = "check rig"
[materials]
steel = {density = 7800.0, youngs_modulus = 2.0e11, poisson_ratio = 0.29}
bronze = {density = 8800.0, youngs_modulus = 1.1e11, poisson_ratio = 0.34}
[shaft]
[[shaft.sections]]
material = "steel"
length = 0.25
outer_diameter = 0.035
[[shaft.sections]]
material = "steel"
length = 0.45
outer_diameter = [0.055, 0.045]
inner_diameter = [0.015, 0.02]
[[shaft.sections.layers]]
outer_diameter = [0.075, 0.065]
inner_diameter = [0.055, 0.045]
material = "bronze"
[[shaft.sections]]
material = "steel"
length = 0.2
outer_diameter = 0.035
[[disks]]
x = 0.45
mass = 6.5
polar_inertia = 0.03
transverse_inertia = 0.016
[[bearings]]
x = 0.02
model = "linear"
kyy = 8.0e6
kzz = 1.2e7
cyy = 900.0
czz = 900.0
[[bearings]]
x = 0.88
model = "isotropic"
k = 9.0e6
c = 700.0
"""


@functools.lru_cache(maxsize=None)
def other_rig():
    """The check's own stepped rotor (SI file above): other steps, sleeve, disk and bearings."""
    from ritzedu.model import loads

    return loads(_OTHER, source="check rig")


@functools.lru_cache(maxsize=None)
def bare_rig():
    """The check's rig without its sleeve (a stepped, bored shaft only)."""
    from ritzedu.model import loads

    head, tail = _OTHER.split("[[shaft.sections.layers]]")
    return loads(head + tail.split("material = \"bronze\"\n", 1)[1], source="bare check rig")


def _one_number(got, what):
    """``got`` converted to one finite float (an object claiming equality is not a number here)."""
    try:
        got = float(np.asarray(got, dtype=float).reshape(()))
    except (TypeError, ValueError):
        raise Hint(f"{what} should be one number, not {type(got).__name__} {np.shape(got)}") from None
    require(np.isfinite(got), f"{what} is not finite")
    return got


def _agree(got, want, what, rtol):
    """``got`` is one finite number within ``rtol`` of ``want``; the hint never shows ``want``."""
    got = _one_number(got, what)
    if abs(got - want) > rtol * abs(want):
        raise Hint(f"{what} is too {'large' if got > want else 'small'}")
    return got


def _mass_by_geometry(rotor):
    """Shaft mass in kg from the layers' geometry: each layer's exact volume times its density ratio."""
    total = 0.0
    shaft = rotor.shaft
    for section in shaft.sections:
        for layer in section.layers:
            (D0, D1), (d0, d1) = layer.outer, layer.inner
            # integral over t in [0, 1] of (D(t)^2 - d(t)^2), D and d linear: Simpson is exact
            mid = ((D0 + D1) / 2) ** 2 - ((d0 + d1) / 2) ** 2
            area = (D0 ** 2 - d0 ** 2 + 4 * mid + D1 ** 2 - d1 ** 2) / 6
            total += layer.density * area * section.length
    reference = shaft.sections[shaft.reference].layers[0]
    area_ref = reference.outer[0] ** 2 - reference.inner[0] ** 2
    s = rotor.scales
    return total / area_ref * s.tau ** 2 * s.flexural_rigidity / s.length ** 3


@exercise(1)
def ex1(shaft_mass_kg, rig):
    """The shaft's mass of rotors the check loads itself, from the layers' geometry (exact volumes)."""
    from ritzedu.model import load

    for what, rotor in (("the check's stepped rig", other_rig()), ("the check's rig without its sleeve", bare_rig()),
                        ("the built-in stepped_rig", load("stepped_rig"))):
        _agree(call(shaft_mass_kg, rotor, name="shaft_mass_kg"), _mass_by_geometry(rotor),
               f"shaft_mass_kg for {what}", rtol=1e-6)
    return "the integral of m(x), section by section, times the mass scale rho A_ref L = tau^2 E I_ref / L^3."


@functools.lru_cache(maxsize=None)
def _frequencies(which, family, n, speed):
    """The first four whirl frequencies of the check's rig ("other") or the lesson's ("stepped_rig")."""
    from ritzedu.analysis.modal import ModalResult
    from ritzedu.assembly import assemble
    from ritzedu.model import load

    rotor = other_rig() if which == "other" else load(which)
    return ModalResult(assemble(rotor, family, n), speed).frequencies[:4]


@exercise(2)
def ex2(frequency_error, rig):
    """The student's error on the lesson's rig and on the check's rig, other families, N and speeds."""
    from ritzedu.model import load

    cases = (("other", "the check's rig", "free-free-eb", 14, 7.5), ("other", "the check's rig", "piecewise-legendre", 24, 15.0),
             ("other", "the check's rig", "rotor-modes", 8, 12.0), ("stepped_rig", "the lesson's rig", "legendre", 20, 20.0))
    for which, what, family, n, speed in cases:
        exact, approx = _frequencies(which, "piecewise-legendre", 60, speed), _frequencies(which, family, n, speed)
        want = max(abs(a - e) / e for a, e in zip(approx, exact))
        rotor = other_rig() if which == "other" else load(which)
        got = call(frequency_error, rotor, family, n, speed, name="frequency_error")
        _agree(got, want, f"frequency_error for {what}, {family!r}, N = {n}, speed {speed} (the prompt fixes "
               "four frequencies and piecewise-legendre N = 60 as the reference)", rtol=1e-6)
    return "the global families stay algebraically slow across the steps; the piecewise family and rotor-modes do not."


@functools.lru_cache(maxsize=None)
def _case(k):
    """(what, system, at, low, high, peaks of |w|) of the check's k-th case (constant bearings)."""
    from ritzedu.assembly import assemble
    from ritzedu.response import unbalance_response

    what, rotor, family, n, at, low, high = (
        ("the check's rig", other_rig(), "piecewise-legendre", 24, 0.5, 2.0, 20.0),
        ("the paper's rotor", lesson_rotor(), "free-free-eb", 10, 1.0, 1.0, 45.0),
        ("the paper's rotor", lesson_rotor(), "free-free-eb", 10, 0.25, 20.0, 45.0))[k]
    system = assemble(rotor, family, n)
    return what, system, at, low, high, tuple(unbalance_response(system, speeds=(low, high), at=at).peaks["w"])


@exercise(3)
def ex3(highest_peak_rpm):
    """The answer, back in dimensionless speed, is the refined |w| peak with the largest magnitude."""
    for k in range(3):
        what, system, at, low, high, peaks = _case(k)
        label = f"highest_peak_rpm for {what} at x = {at} between {low} and {high}"
        got = _one_number(call(highest_peak_rpm, system, at, low, high, name="highest_peak_rpm"), label)
        speed = got * 2 * np.pi * system.rotor.scales.tau / 60.0          # rpm -> dimensionless
        hits = [p for p in peaks if abs(p.speed - speed) <= 1e-6 * p.speed]
        require(hits, f"{label}: that speed is not one of the refined peaks of |w| there (convert with "
                      "60 / (2 pi tau), and look at the station asked for)")
        require(hits[0].magnitude >= max(p.magnitude for p in peaks),
                f"{label}: that is a peak of |w|, but not the tallest one")
    return "the tallest refined peak of |w|, converted with 60 / (2 pi tau)."
