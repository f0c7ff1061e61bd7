from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 15 (a real machine): the student's functions on stepped rotors made here.

References: ex1 the shaft's mass from its layers' geometry (the exact volume of each conical layer,
pi L/12 (D0^2 + D0 D1 + D1^2 - d0^2 - d0 d1 - d1^2), times its density), for a rotor written here and
the built-in ``stepped_rig``; ex2 and ex3 the quantities the prompts define (modal frequencies against
piecewise-legendre N = 60; the tallest refined |w| peak of the adaptive unbalance response), computed
here for rotors, families, N, speeds and stations the lesson and the self-check do not use.
"""

import numpy as np

_STEPPED = """
units = "SI"
name = "grading stepped rotor"
materials.steel = {density = 7870.0, youngs_modulus = 2.07e11, poisson_ratio = 0.3}
materials.brass = {density = 8500.0, youngs_modulus = 1.0e11, poisson_ratio = 0.33}
disks = [{x = 0.33, mass = 9.0, polar_inertia = 0.05, transverse_inertia = 0.027},
         {x = 0.82, mass = 3.1, polar_inertia = 0.011, transverse_inertia = 0.006}]
bearings = [{x = 0.03, model = "linear", kyy = 1.1e7, kzz = 1.6e7, cyy = 1200.0, czz = 1500.0},
            {x = 0.7, model = "linear", kyy = 9.0e6, kzz = 1.3e7, cyy = 1000.0, czz = 1100.0}]
[shaft]
sections = [
  {length = 0.18, outer_diameter = 0.04, material = "steel"},
  {length = 0.3, outer_diameter = [0.05, 0.062], inner_diameter = 0.012, material = "steel", LAYERS},
  {length = 0.22, outer_diameter = 0.062, inner_diameter = [0.012, 0.03], material = "steel"},
  {length = 0.15, outer_diameter = 0.038, material = "steel"},
]
""".replace("LAYERS", 'layers = [{outer_diameter = 0.085, inner_diameter = [0.05, 0.062], material = "brass"}]')
_ROTORS = {}


def _rotor(name):
    """The test's stepped rotor ("stepped") or the built-in stepped_rig ("stepped_rig"), loaded once."""
    if name not in _ROTORS:
        import ritzedu as rz

        _ROTORS[name] = rz.loads(_STEPPED, source="grading rotor") if name == "stepped" else rz.load(name)
    return _ROTORS[name]


def _mass_kg(rotor):
    """Shaft mass: each layer a truncated cone (or cylinder) of its density, volume by the exact formula."""
    total = 0.0
    for section in rotor.shaft.sections:
        for layer in section.layers:
            (D0, D1), (d0, d1) = layer.outer, layer.inner
            total += layer.density * section.length * ((D0 * D0 + D0 * D1 + D1 * D1) - (d0 * d0 + d0 * d1 + d1 * d1)) / 3
    ref = rotor.shaft.sections[rotor.shaft.reference].layers[0]
    s = rotor.scales
    return total / (ref.outer[0] ** 2 - ref.inner[0] ** 2) * s.tau ** 2 * s.flexural_rigidity / s.length ** 3


def ex1(shaft_mass_kg, machine):
    """shaft_mass_kg for the test's stepped rotor (a taper, a bore, a brass sleeve) and stepped_rig."""
    for name in ("stepped", "stepped_rig"):
        rotor = _rotor(name)
        what = f"shaft_mass_kg({name})"
        agree(number(call(shaft_mass_kg, rotor, what=what), what), _mass_kg(rotor), what, rtol=1e-7)


_ERRORS = {}


def _frequency_error(name, family, n, speed):
    """The prompt's error of the first four whirl frequencies (computed once per case)."""
    key = (name, family, n, speed)
    if key not in _ERRORS:
        import ritzedu as rz

        rotor = _rotor(name)
        exact = rz.modal(rz.assemble(rotor, "piecewise-legendre", 60), speed=speed).frequencies[:4]
        approx = rz.modal(rz.assemble(rotor, family, n), speed=speed).frequencies[:4]
        _ERRORS[key] = float(np.max(np.abs(approx / exact - 1)))
    return _ERRORS[key]


def ex2(frequency_error, rig):
    """frequency_error on the test's rotor and on stepped_rig, families, N and speeds of the test's choice."""
    for name, family, n, speed in (("stepped", "legendre", 16, 9.0), ("stepped", "timoshenko", 12, 4.0),
                                   ("stepped_rig", "free-free-eb", 18, 13.0)):
        rotor = _rotor(name)
        what = f"frequency_error({name}, {family!r}, {n}, {speed})"
        agree(number(call(frequency_error, rotor, family, n, speed, what=what), what),
              _frequency_error(name, family, n, speed), what, rtol=1e-6)


_PEAKS = []


def ex3(highest_peak_rpm):
    """highest_peak_rpm on systems, stations and speed ranges of the test's choice."""
    import ritzedu as rz

    if not _PEAKS:
        for what, system, at, low, high in (
                ("the test's stepped rotor", rz.assemble(_rotor("stepped"), "legendre", 12), 0.95, 1.0, 30.0),
                ("a hidden rotor", rz.assemble(hidden_rotors()[0], "free-free-eb", 10), 0.71, 2.0, 40.0)):
            peaks = rz.unbalance_response(system, speeds=(low, high), at=at).peaks["w"]
            check(len(peaks) > 0, f"the test's case ({what}) should have a peak")
            tallest = max(peaks, key=lambda p: p.magnitude)
            _PEAKS.append((what, system, at, low, high, float(system.rotor.scales.rpm(tallest.speed))))
    for what, system, at, low, high, want in _PEAKS:
        label = f"highest_peak_rpm({what}, at = {at}, {low} to {high})"
        agree(number(call(highest_peak_rpm, system, at, low, high, what=label), label), want, label, rtol=1e-6)
