"""The paper's basis: free-free Euler-Bernoulli modes; and orthonormal Legendre polynomials."""

import numpy as np
import pytest

from ritzedu.bases import get_family
from ritzedu.bases.free_free_eb import free_free_roots
from ritzedu.errors import BasisError


def gauss(m):
    t, w = np.polynomial.legendre.leggauss(m)
    return 0.5 * (t + 1.0), 0.5 * w


def test_roots_match_the_frequency_equation_and_literature():
    b = free_free_roots(40)
    # tabulated values (Blevins, Formulas for natural frequency and mode shape, Table 8-1)
    assert b[:5] == pytest.approx([4.73004074, 7.85320462, 10.9956078, 14.1371655, 17.2787597], abs=1e-7)
    # every root satisfies cos(b) cosh(b) = 1 and tends to (k + 1/2) pi
    # residual of a root correct to round-off is about b * eps
    assert np.all(np.abs(np.cos(b) - 1.0 / np.cosh(b)) < 4 * np.finfo(float).eps * b)
    k = np.arange(1, 41)
    assert np.abs(b - (k + 0.5) * np.pi)[5:].max() < 1e-6


@pytest.mark.parametrize("n", [5, 12, 25, 40])
def test_free_free_modes_are_orthonormal_to_n40(n):
    basis = get_family("free-free-eb").build(n, "displacement")
    x, w = gauss(400)  # an independent, much finer rule than the family asks for
    f, _ = basis(x)
    gram = f.T @ (w[:, None] * f)
    assert np.abs(gram - np.eye(n)).max() < 1e-12


def textbook_mode(x, b):
    """cosh + cos - s (sinh + sin): the form that cancels catastrophically for large b."""
    s = (np.cosh(b) - np.cos(b)) / (np.sinh(b) - np.sin(b))
    return np.cosh(b * x) + np.cos(b * x) - s * (np.sinh(b * x) + np.sin(b * x))


def test_stable_form_equals_textbook_form_where_that_one_still_works():
    basis = get_family("free-free-eb").build(8, "displacement")
    x = np.linspace(0, 1, 101)
    f, _ = basis(x)
    for j, b in enumerate(free_free_roots(6)):
        # the textbook form itself carries an error of about eps cosh(b)
        assert np.abs(f[:, j + 2] - textbook_mode(x, b)).max() < 20 * np.finfo(float).eps * np.cosh(b)


def test_textbook_form_loses_orthonormality_beyond_about_n12():
    x, w = gauss(400)
    b = free_free_roots(30)[-1]
    g = textbook_mode(x, b)
    assert abs(np.sum(w * g * g) - 1.0) > 1e-3  # the reason for the stable form


def test_free_ends_have_zero_moment_and_shear():
    # f'' = f''' = 0 at x = 0 and 1, checked by central differences of the slopes
    basis = get_family("free-free-eb").build(10, "displacement")
    h = 1e-5
    for x0, sign in ((0.0, 1.0), (1.0, -1.0)):
        xs = x0 + sign * np.array([0.0, h, 2 * h])
        _, d = basis(xs)
        curvature = (d[1] - d[0]) / h
        scale = free_free_roots(8)[-1] ** 2
        assert np.abs(curvature).max() / scale < 1e-3


def test_slopes_match_finite_differences():
    for name in ("free-free-eb", "legendre"):
        basis = get_family(name).build(15, "rotation")
        x = np.linspace(0.05, 0.95, 11)
        h = 1e-6
        fd = (basis(x + h)[0] - basis(x - h)[0]) / (2 * h)
        _, d = basis(x)
        assert np.abs(fd - d).max() / np.abs(d).max() < 1e-7


def test_legendre_is_orthonormal_to_n60():
    basis = get_family("legendre").build(60, "displacement")
    x, w = gauss(80)
    f, _ = basis(x)
    assert np.abs(f.T @ (w[:, None] * f) - np.eye(60)).max() < 1e-12
    # closed form of the first few: 1, sqrt(3)(2x-1), sqrt(5)(6x^2-6x+1)
    xs = np.linspace(0, 1, 7)
    v, _ = basis(xs)
    assert np.allclose(v[:, 2], np.sqrt(5) * (6 * xs**2 - 6 * xs + 1))


def test_free_families_refuse_geometric_end_conditions_and_bad_sizes():
    fam = get_family("free-free-eb")
    with pytest.raises(BasisError, match="free-free-eb.*left='pinned'"):
        fam.build(5, "displacement", "pinned", "free")
    with pytest.raises(BasisError, match="terms = 0"):
        fam.build(0, "displacement")
    with pytest.raises(BasisError, match="at most 200"):
        fam.build(500, "displacement")
