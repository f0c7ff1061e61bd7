"""Checks of lesson 08 (mode functions and whirl, Eqs. 30-33, Figs. 6-8): the student's functions on the check's inputs.

Feedback only (grading happens elsewhere). Exercise 1 uses ellipses the check tilted itself (their tilt
is known by construction); exercise 2 compares the sampled radii with the half-axes of a mode the check
computes on a second rotor, within the sampling error of 721 points; exercise 3 builds its own viewer.
"""

import numpy as np

from . import call, close, exercise, require, second_rotor


def _amplitudes(theta_deg, a, b, phase):
    """Complex amplitudes (V, W) of the ellipse y + iz = e^{i theta} (a cos t + i b sin t), shifted in time."""
    theta = np.radians(theta_deg)
    rf = np.exp(1j * (theta + phase)) * (a + b) / 2
    rb = np.exp(1j * (theta - phase)) * (a - b) / 2
    return rf + np.conj(rb), -1j * rf + 1j * np.conj(rb)


@exercise(1)
def ex1(tilt):
    """The tilt from r_f and r_b, for ellipses the check tilted itself (forward, backward, near +-90 deg)."""
    for theta, a, b, phase in ((30.0, 2.0, 0.5, 1.0), (-70.0, 1.0, -0.3, 2.5), (85.0, 3.0, 1.0, -2.0),
                               (-89.0, 1.5, 0.2, 0.4), (5.0, 1.0, -0.9, -2.8)):
        V, W = _amplitudes(theta, a, b, phase)
        close(call(tilt, V, W, name="tilt"), theta, f"tilt of an ellipse the check tilted by {theta} deg "
                                                     "(in degrees, folded into (-90, 90])", atol=1e-6)
    return "the tilt is half the sum of the angles of the forward and backward circles."


@exercise(2)
def ex2(orbit_radii):
    """Largest and smallest radius of the orbit: the half-axes a and |b|, for modes of a second rotor."""
    from ritzedu.analysis.modes import mode_shape
    from ritzedu.assembly import assemble

    system = assemble(second_rotor(), "free-free-eb", 8)
    half_step = np.pi / 720                     # a 721-point orbit samples every 2 pi / 720
    for speed, mode, x in ((6.0, 1, 0.75), (20.0, 3, 0.3), (2.0, 0, 1.0)):
        shape = mode_shape(system, speed, mode)
        got = call(orbit_radii, shape, x, name="orbit_radii")
        require(np.shape(got) == (2,), f"orbit_radii should return the pair (r_max, r_min), got {type(got).__name__}")
        a, b, _ = shape.ellipse_at(np.array([x]))
        a, b = float(a[0]), abs(float(b[0]))
        where = f"for mode {mode + 1} of the check's rotor at speed {speed:g}, x = {x}"
        # the sampled extremes lie within half a sampling step of the true ones
        close(got[0], a * (1 + np.cos(half_step)) / 2, f"r_max {where}", atol=a * (1 - np.cos(half_step)))
        top = np.sqrt(b**2 + (a**2 - b**2) * np.sin(half_step) ** 2)
        close(got[1], (b + top) / 2, f"r_min {where}", atol=(top - b) / 2 + 1e-9 * a)
    return "a and |b| are the orbit's half-axes."


@exercise(3)
def ex3(show_critical):
    """On a viewer of the check's (second rotor): the viewer is at critical speed j on its mode."""
    from ritzedu.analysis import campbell
    from ritzedu.analysis.modes import critical_mode_shapes, mode_shape
    from ritzedu.assembly import assemble
    from ritzedu.widgets import ModeExplorer

    system = assemble(second_rotor(), "free-free-eb", 8)
    critical = campbell(system, max_speed=50.0, count=26).critical_speeds()
    viewer = ModeExplorer(system, speed=float(critical.speeds[0]), mode=1, stations="0, 0.5, 1")
    for j in (3, 2):
        target = critical_mode_shapes(critical, which=[j - 1])[0]
        got = call(show_critical, viewer, critical, j, name="show_critical")
        values = viewer.values()
        require(np.isclose(values["speed"], critical.speeds[j - 1], rtol=1e-9),
                f"on the check's viewer, show_critical(viewer, critical, {j}) leaves the speed "
                f"{'above' if values['speed'] > critical.speeds[j - 1] else 'below'} critical speed {j}")
        require(values["mode"] == target.mode + 1,
                f"on the check's viewer, show_critical(viewer, critical, {j}) shows mode {values['mode']}, "
                f"not the mode of critical speed {j} (shapes[{j - 1}].mode + 1 in the lesson)")
        shown = mode_shape(system, float(critical.speeds[j - 1]), target.mode, x=viewer.x)
        require(isinstance(got, str) and got == shown.whirl,
                f"show_critical(viewer, critical, {j}) should return viewer.shape.whirl, the viewer's label")
        close(viewer.line_a.get_ydata(), shown.a, "the viewer's a(x) curve", rtol=1e-6, atol=1e-9)
    return "the viewer shows the critical mode; its whirl label is the one of Table 1."
