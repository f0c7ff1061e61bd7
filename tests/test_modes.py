"""Mode functions (Eq. 30) and whirl ellipses a, b, theta (theory: docs/theory/mode_functions.md)."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import ritzedu as rz
from ritzedu.analysis.modes import (critical_mode_shapes, ellipse_parameters, mode_functions, mode_shape,
                                    mode_shapes, orbit_points)
from ritzedu.model import Bearing, Disk, Rotor, Shaft


# -- hand-worked ellipses: v = Re(V e^{it}), w = Re(W e^{it}) -------------------------------

def test_forward_circle():
    # v = r cos t, w = r sin t turns from +Y to +Z: forward, a = b = r, no major axis
    a, b, theta = ellipse_parameters(2.0 + 0j, -2.0j)
    assert a == pytest.approx(2.0) and b == pytest.approx(2.0)
    assert np.isnan(theta)


def test_backward_circle():
    # v = r cos t, w = -r sin t turns from +Y to -Z: backward, b = -a
    a, b, theta = ellipse_parameters(0.5 + 0j, 0.5j)
    assert a == pytest.approx(0.5) and b == pytest.approx(-0.5)
    assert np.isnan(theta)


def test_line_at_thirty_degrees():
    # v = cos 30 cos t, w = sin 30 cos t: a straight line of half-length 1 tilted 30 deg, b = 0
    c, s = np.cos(np.pi / 6), np.sin(np.pi / 6)
    a, b, theta = ellipse_parameters(c + 0j, s + 0j)
    assert a == pytest.approx(1.0) and abs(b) < 1e-15
    assert np.degrees(theta) == pytest.approx(30.0)


def test_axis_aligned_ellipse():
    # v = 3 cos t, w = 1 sin t: forward, a = 3 along Y, b = 1
    a, b, theta = ellipse_parameters(3.0 + 0j, -1.0j)
    assert (a, b) == (pytest.approx(3.0), pytest.approx(1.0))
    assert theta == pytest.approx(0.0, abs=1e-15)


_complex = st.complex_numbers(min_magnitude=0.05, max_magnitude=10.0, allow_nan=False, allow_infinity=False)


@settings(max_examples=60, deadline=None)
@given(_complex, _complex)
def test_general_ellipse_against_sampled_orbit(V, W):
    """a = largest radius, |b| = smallest, theta = direction of the largest radius, sign of b =
    sense of rotation (y z' - z y' > 0 forward), all read off the sampled orbit."""
    a, b, theta = ellipse_parameters(V, W)
    y, z = orbit_points(V, W, 200001)
    r = np.hypot(y, z)
    assert a == pytest.approx(r.max(), rel=1e-8)
    assert abs(b) == pytest.approx(r.min(), rel=1e-6, abs=1e-4 * a)  # sampling misses a line's zero
    k = np.argmax(r)
    direction = np.arctan2(z[k], y[k])
    if abs(b) < 0.999 * a:  # a circle has no major axis
        gap = np.angle(np.exp(2j * (direction - theta))) / 2  # compare mod pi
        assert abs(gap) < 1e-4
    sense = np.mean(y * np.gradient(z) - z * np.gradient(y))
    if abs(b) > 1e-6 * a:
        assert np.sign(sense) == np.sign(b)


@settings(max_examples=40, deadline=None)
@given(_complex, _complex, st.floats(0, 2 * np.pi))
def test_ellipse_does_not_depend_on_the_phase_of_the_mode(V, W, phase):
    turn = np.exp(1j * phase)
    a1, b1, t1 = ellipse_parameters(V, W)
    a2, b2, t2 = ellipse_parameters(V * turn, W * turn)
    assert a2 == pytest.approx(a1) and b2 == pytest.approx(b1, abs=1e-12 * a1)
    if not np.isnan(t1):
        assert abs(np.angle(np.exp(2j * (t2 - t1)))) < 1e-9


# -- mode functions ---------------------------------------------------------------------

@pytest.fixture(scope="module")
def lee():
    return rz.assemble(rz.load("lee2002"), "free-free-eb", 10)


def test_mode_functions_are_the_ritz_series(lee):
    """Eq. 30 by hand for one field: Psi_beta(x) = sum_j phi_j(x) Phi_(3N + j)."""
    result = rz.modal(lee, 10.0)
    x = np.array([0.0, 0.3, 1.0])
    vec = result.vectors[:, 3]
    f = mode_functions(lee, vec, x)
    phi = lee.bases["beta"](x)[0]
    n = lee.bases["v"].n
    assert np.allclose(f["beta"], phi @ vec[3 * n:4 * n], rtol=1e-14, atol=0)
    assert set(f) == {"v", "alpha", "w", "beta"}


def test_peak_normalisation_is_max_a_one_on_the_shaft(lee):
    for shape in mode_shapes(lee, 20.0, modes=[0, 1, 4, 7]):
        dense = shape.ellipse_at(np.linspace(0, 1, 2001))[0]
        assert dense.max() == pytest.approx(1.0, rel=1e-4)


def test_mass_normalisation(lee):
    shape = mode_shape(lee, 5.0, 2, normalize="mass")
    assert np.real(shape.q.conj() @ lee.M @ shape.q) == pytest.approx(1.0)


def test_normalisation_phase_puts_the_peak_orbit_on_its_major_axis_at_t0(lee):
    shape = mode_shape(lee, 5.0, 2)
    x = np.union1d(np.linspace(0, 1, 401), lee.rotor.stations)
    a, b, theta = shape.ellipse_at(x)
    k = np.argmax(a)
    f = shape.at(x[k:k + 1])
    # at t = 0 the point sits at a (cos theta, sin theta), with a = 1 and Re V >= 0
    assert f["v"][0].real == pytest.approx(np.cos(theta[k]), abs=1e-9)
    assert f["w"][0].real == pytest.approx(np.sin(theta[k]), abs=1e-9)


def isotropic_rotor():
    bearing = dict(model="isotropic", params={"k": 500.0, "c": 2.0})
    return Rotor(Shaft(2738.0, 0.025), disks=(Disk(1.0, 0.4775, 0.073, 0.052),),
                 bearings=(Bearing(0.0, **bearing), Bearing(0.5, **bearing)), name="isotropic")


def test_isotropic_rotor_modes_are_circles_along_the_whole_shaft():
    """With isotropic bearings each mode whirls on circles, |b| = a at every x, with the
    sense the whirl classification gives."""
    system = rz.assemble(isotropic_rotor(), "free-free-eb", 8)
    for shape in mode_shapes(system, 15.0, modes=range(6)):
        assert np.allclose(np.abs(shape.b), shape.a, rtol=1e-8, atol=1e-10)
        assert shape.whirl == ("forward" if shape.b[np.argmax(shape.a)] > 0 else "backward")
        assert abs(shape.whirl_ratio) == pytest.approx(1.0, abs=1e-8)


def test_lee2002_first_critical_mode_backward_second_forward_at_the_disk(lee):
    """The paper's Fig. 6: b < 0 for the first critical speed's mode, b > 0 for the second."""
    shapes = critical_mode_shapes(rz.campbell(lee, max_speed=10, count=41).critical_speeds(), which=[0, 1],
                                  x=np.linspace(0, 1, 11))
    first, second = shapes
    assert first.speed == pytest.approx(4.03, abs=0.01) and second.speed == pytest.approx(4.17, abs=0.01)
    assert first.b[-1] < 0 and first.whirl == "backward"
    assert second.b[-1] > 0 and second.whirl == "forward"


def test_bad_mode_index_names_the_range(lee):
    with pytest.raises(ValueError, match="mode = 99"):
        mode_shape(lee, 1.0, 99)


def test_plots_draw(lee):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    shapes = mode_shapes(lee, 4.1, modes=[0, 1], x=np.linspace(0, 1, 21))
    axes = shapes[0].plot()
    assert len(axes) == 3 and len(axes[0].lines) >= 1
    ax = shapes[1].plot(kind="3d", stations=5, snapshots=2)
    assert ax.name == "3d"
    shapes[0].plot(kind="orbits")
    plt.close("all")
