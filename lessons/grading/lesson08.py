from .common import *  # noqa: F401,F403
# Hidden tests of lesson 08 (mode functions and whirl ellipses): the student's functions on the test's inputs.
#
# References: exercise 1 uses ellipses the test tilts itself (closed form: y + iz = e^{i theta}
# (a cos t + i b sin t), shifted in time) and ritzedu's theta of modes of other rotors; exercise 2 bounds
# the sampled radii of a 721-point orbit by the exact half-axes (the nearest sample is at most pi/720 from
# the extreme: a cos(pi/720) <= r_max <= a, |b| <= r_min <= sqrt(b^2 + (a^2 - b^2) sin^2(pi/720)));
# exercise 3 builds its own viewer on another rotor and reads its controls and its curve.

import numpy as np

_HALF_STEP = np.pi / 720          # half the sampling step of a 721-point orbit over one period


def _amplitudes(theta_deg, a, b, phase):
    """Complex amplitudes (V, W) of the ellipse y + iz = e^{i theta} (a cos t + i b sin t), shifted in time."""
    theta = np.radians(theta_deg)
    rf = np.exp(1j * (theta + phase)) * (a + b) / 2
    rb = np.exp(1j * (theta - phase)) * (a - b) / 2
    return rf + np.conj(rb), -1j * rf + 1j * np.conj(rb)


def _system(which=0, terms=8):
    import ritzedu as rz

    return rz.assemble(hidden_rotors()[which], "free-free-eb", terms)


def ex1(tilt):
    import ritzedu as rz

    rng = np.random.default_rng(20260818)
    cases = [(12.0, 1.0, 0.4, 0.3), (-33.0, 2.5, -1.0, -1.2), (61.0, 0.8, 0.05, 2.9), (-88.5, 1.2, 0.6, 0.7),
             (89.2, 3.0, -2.2, -2.6), (0.4, 1.0, -0.999, 1.6)]
    cases += [(rng.uniform(-89, 89), a, rng.uniform(-0.95, 0.95) * a, rng.uniform(-np.pi, np.pi))
              for a in rng.uniform(0.2, 4.0, 6)]
    for theta, a, b, phase in cases:
        V, W = _amplitudes(theta, a, b, phase)
        got = number(call(tilt, V, W, what="tilt"), "tilt(V, W)")
        agree(got, theta, "tilt of an ellipse the test tilted itself", atol=1e-6)
    shape = rz.mode_shape(_system(2), 7.5, 3, x=np.linspace(0.0, 1.0, 11))
    for i in (2, 6, 9):
        got = number(call(tilt, shape.fields["v"][i], shape.fields["w"][i], what="tilt"), "tilt(V, W)")
        agree(got, shape.theta_deg[i], "tilt for a mode of another rotor", atol=1e-6)


def ex2(orbit_radii):
    import ritzedu as rz

    for which, speed, mode, stations in ((0, 12.0, 2, (0.2, 0.83)), (1, 30.0, 5, (0.47,)), (2, 3.0, 0, (0.9,))):
        shape = rz.mode_shape(_system(which), speed, mode)
        for x in stations:
            got = call(orbit_radii, shape, x, what="orbit_radii")
            check(np.shape(got) == (2,), "orbit_radii should return (r_max, r_min)")
            r_max, r_min = number(got[0], "r_max"), number(got[1], "r_min")
            a, b, _ = shape.ellipse_at(np.array([x]))
            a, b = float(a[0]), abs(float(b[0]))
            what = f"for a mode of another rotor at x = {x}"
            check(a * np.cos(_HALF_STEP) * (1 - 1e-9) <= r_max <= a * (1 + 1e-9), f"r_max is not right {what}")
            top = np.sqrt(b**2 + (a**2 - b**2) * np.sin(_HALF_STEP) ** 2)
            check(b * (1 - 1e-9) <= r_min <= top * (1 + 1e-9), f"r_min is not right {what}")


def ex3(show_critical):
    import ritzedu as rz

    system = _system(1)
    critical = rz.campbell(system, max_speed=50.0, count=26).critical_speeds()
    viewer = rz.widgets.ModeExplorer(system, speed=float(critical.speeds[0]), mode=1, stations="0, 0.5, 1")
    for j in (4, 1, 2):
        target = rz.critical_mode_shapes(critical, which=[j - 1])[0]
        got = call(show_critical, viewer, critical, j, what="show_critical")
        values = viewer.values()
        check(np.isclose(values["speed"], critical.speeds[j - 1], rtol=1e-9),
              f"show_critical(viewer, critical, {j}) leaves the viewer at another speed than critical speed {j}")
        check(values["mode"] == target.mode + 1,
              f"show_critical(viewer, critical, {j}) leaves the viewer on another mode than critical mode {j}")
        shown = rz.mode_shape(system, float(critical.speeds[j - 1]), target.mode, x=viewer.x)
        check(isinstance(got, str) and str.__eq__(str(got), shown.whirl),
              f"show_critical(viewer, critical, {j}) should return the viewer's whirl label (a str)")
        agree(viewer.line_a.get_ydata(), shown.a, "the viewer's a(x) curve", rtol=1e-6, atol=1e-9)
