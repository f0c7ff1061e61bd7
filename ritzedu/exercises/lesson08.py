"""Checks of lesson 08 (mode functions and whirl, Eqs. 30-33, Figs. 6-8): the student's functions, other orbits."""

import numpy as np

from . import call, close, exercise, require


def _amplitudes(theta_deg, a, b, phase):
    """Complex amplitudes (V, W) of the ellipse y + iz = e^{i theta} (a cos t + i b sin t), shifted in time."""
    theta = np.radians(theta_deg)
    rf = np.exp(1j * (theta + phase)) * (a + b) / 2
    rb = np.exp(1j * (theta - phase)) * (a - b) / 2
    return rf + np.conj(rb), -1j * rf + 1j * np.conj(rb)


@exercise(1)
def ex1(tilt, shapes):
    """The tilt from r_f and r_b: ritzedu's for the lesson's modes, the known tilt of the check's ellipses."""
    for k, i in ((1, 50), (3, 80), (4, 20)):
        V, W = shapes[k].fields["v"][i], shapes[k].fields["w"][i]
        close(call(tilt, V, W, name="tilt"), shapes[k].theta_deg[i],
              f"tilt for critical mode {k + 1} at x = {shapes[k].x[i]:.2f}", atol=1e-6)
    for theta, a, b, phase in ((30.0, 2.0, 0.5, 1.0), (-70.0, 1.0, -0.3, 2.5), (85.0, 3.0, 1.0, -2.0)):
        V, W = _amplitudes(theta, a, b, phase)
        close(call(tilt, V, W, name="tilt"), theta, f"tilt of an ellipse the check tilted by {theta} deg", atol=1e-6)
    return f"theta = {tilt(shapes[1].fields['v'][50], shapes[1].fields['w'][50]):.2f} deg for mode 2 at x = 0.5."


@exercise(2)
def ex2(orbit_radii, shapes):
    """Largest and smallest radius of the orbit: the half-axes a and |b| (Eq. 33), at two modes and stations."""
    for k, x in ((5, 0.75), (2, 0.3), (0, 1.0)):
        got = call(orbit_radii, shapes[k], x, name="orbit_radii")
        require(np.shape(got) == (2,), f"orbit_radii should return (r_max, r_min), got {got!r}")
        a, b, _ = shapes[k].ellipse_at(np.array([x]))
        close(got[0], a[0], f"r_max of mode {k + 1} at x = {x}", rtol=1e-4)
        close(got[1], abs(b[0]), f"r_min of mode {k + 1} at x = {x}", rtol=1e-3, atol=2e-4 * a[0])  # 721 samples
    return "a and |b| are the orbit's half-axes."


@exercise(3)
def ex3(viewer, whirl_3, critical):
    """The viewer is at critical speed 3 on its mode, and the stored label is that mode's whirl."""
    from ritzedu.analysis.modes import critical_mode_shapes, mode_shape

    values = viewer.values()
    target = critical_mode_shapes(critical, which=[2])[0]
    require(np.isclose(values["speed"], critical.speeds[2], rtol=1e-9),
            f"the viewer's speed is {values['speed']:.6g}, critical speed 3 is {critical.speeds[2]:.6g}")
    require(values["mode"] == target.mode + 1, f"the viewer shows mode {values['mode']}; critical mode 3 is "
                                               f"mode {target.mode + 1} at that speed")
    require(whirl_3 == critical[2].whirl, f"whirl_3 = {whirl_3!r}, but the viewer (and Table 1) say "
                                          f"{critical[2].whirl!r}")
    a = mode_shape(viewer.system, critical.speeds[2], target.mode, x=viewer.x).a
    close(viewer.line_a.get_ydata(), a, "the viewer's a(x)", rtol=1e-6, atol=1e-9)
    return f"critical mode 3 whirls {whirl_3}."
