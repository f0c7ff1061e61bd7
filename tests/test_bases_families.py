"""Basis families: the shipped contract suite on every built-in, and each family's own facts.

The contract (ritzedu.testing) is run on every (field, left, right) combination
each built-in supports. The family-specific checks compare with formulas
computed here: numpy's Legendre series, the Euler-Bernoulli frequency
equations, the geometric end conditions of docs/theory/ritz_series.md.
"""

import numpy as np
import pytest

import ritzedu as rz
from ritzedu import testing
from ritzedu.assembly.quadrature import gauss_legendre
from ritzedu.bases import Basis, BasisFamily, get_family
from ritzedu.errors import BasisError
from ritzedu.model import Bearing, Disk, EndSupport, Rotor, Shaft, Supports

BUILTINS = ["free-free-eb", "legendre", "eb-modes", "timoshenko", "piecewise-legendre"]
CASES = [(name, case) for name in BUILTINS for case in testing.contract_cases(name)]
IDS = [f"{n}-{c[0][:4]}-{c[1]}-{c[2]}" for n, c in CASES]


def test_every_builtin_is_registered():
    assert set(BUILTINS) <= set(rz.bases.available())
    assert testing.contract_cases("free-free-eb") == [(f, "free", "free") for f in ("displacement", "rotation")]
    assert len(testing.contract_cases("legendre")) == 32  # 2 fields x 4 x 4 end conditions


@pytest.mark.parametrize("name,case", CASES, ids=IDS)
def test_contract(name, case):
    for check in (testing.check_shapes, testing.check_derivatives, testing.check_end_conditions,
                  testing.check_independence, testing.check_hierarchical):
        check(name, *case, n=6)


@pytest.mark.parametrize("name", BUILTINS)
def test_contract_unsupported_and_smoke_assembly(name):
    testing.check_unsupported_raise(name)
    testing.check_smoke_assembly(name, n=6)


# -- the contract catches broken families (so the tests above can fail) ----------------------------
class _Sines(BasisFamily):
    """sin(j pi x): right for a pinned-pinned displacement, wrong (zero) at a free end."""

    name = "sines"

    def supports(self, field, left, right):
        return True

    def functions(self, n, field, left, right, rotor=None):
        k = np.pi * np.arange(1, n + 1)
        return Basis(n, lambda x: (np.sin(np.outer(x, k)), k * np.cos(np.outer(x, k))), n + 8)


class _BadSlopes(_Sines):
    def functions(self, n, field, left, right, rotor=None):
        good = super().functions(n, field, left, right, rotor)
        return Basis(n, lambda x: (good(x)[0], 1.01 * good(x)[1]), n + 8)


class _Cosines(_Sines):
    """cos(j pi x): nonzero at both ends, wrong where the field is held."""

    def functions(self, n, field, left, right, rotor=None):
        k = np.pi * np.arange(n)
        return Basis(n, lambda x: (np.cos(np.outer(x, k)), -k * np.sin(np.outer(x, k))), n + 8)


def test_contract_rejects_functions_that_break_the_end_conditions():
    testing.check_end_conditions(_Sines, "displacement", "pinned", "pinned")
    with pytest.raises(AssertionError, match="over-constrained"):
        testing.check_end_conditions(_Sines, "displacement", "free", "pinned")
    with pytest.raises(AssertionError, match="held at the left end"):
        testing.check_end_conditions(_Cosines, "rotation", "clamped", "free")


def test_contract_rejects_wrong_slopes_and_dependent_functions():
    with pytest.raises(AssertionError, match="finite difference"):
        testing.check_derivatives(_BadSlopes, "displacement", "pinned", "pinned")

    class Twice(_Sines):
        def functions(self, n, field, left, right, rotor=None):
            return Basis(n, lambda x: (np.ones((x.size, n)), np.zeros((x.size, n))), 4)

    with pytest.raises(AssertionError, match="Gram condition"):
        testing.check_independence(Twice, "displacement", "free", "free")


def test_contract_class_collects_for_a_plugin_family():
    class Check(testing.BasisFamilyContract):
        family = get_family("legendre").__class__
        terms = 4

    suite = Check()
    for name in dir(suite):
        if name.startswith("test_"):
            getattr(suite, name)()


# -- legendre ---------------------------------------------------------------------------------
def test_legendre_free_ends_are_the_orthonormal_shifted_polynomials():
    x = np.linspace(0.0, 1.0, 17)
    values, slopes = get_family("legendre").build(8, "displacement", "free", "free")(x)
    for j in range(8):
        c = np.zeros(j + 1)
        c[j] = np.sqrt(2 * j + 1)
        p = np.polynomial.Legendre(c, domain=[0.0, 1.0])
        assert values[:, j] == pytest.approx(p(x), abs=1e-12)
        assert slopes[:, j] == pytest.approx(p.deriv()(x), abs=1e-10)


@pytest.mark.parametrize("left,right", [("pinned", "free"), ("free", "clamped"), ("clamped", "pinned")])
def test_legendre_adapted_functions_are_well_conditioned_to_60(left, right):
    basis = get_family("legendre").build(60, "displacement", left, right)
    x, w = gauss_legendre(basis.quadrature_points)
    v, s = basis(x)
    gram = v.T @ (w[:, None] * v)
    assert np.diag(gram) == pytest.approx(np.ones(60), abs=1e-12)  # unit norms
    assert np.linalg.cond(gram) < 2e4
    # the slopes of the integrated Legendre functions are orthogonal Legendre polynomials
    stiff = s.T @ (w[:, None] * s)
    off = stiff - np.diag(np.diag(stiff))
    assert np.abs(off).max() < 1e-9 * np.abs(stiff).max()


# -- eb-modes -----------------------------------------------------------------------------------
def _roots(g, count, start=0.5):
    from scipy.optimize import brentq

    grid = np.linspace(start, (count + 2) * np.pi, 40 * (count + 2))
    f = g(grid)
    return np.array([brentq(g, grid[i], grid[i + 1], xtol=1e-14)
                     for i in np.nonzero(np.sign(f[:-1]) != np.sign(f[1:]))[0]][:count])


@pytest.mark.parametrize("left,right,equation", [
    ("clamped", "free", lambda b: np.cos(b) + 1.0 / np.cosh(b)),        # 1 + cos b cosh b = 0
    ("clamped", "clamped", lambda b: np.cos(b) - 1.0 / np.cosh(b)),     # cos b cosh b = 1
    ("pinned", "clamped", lambda b: np.sin(b) - np.cos(b) * np.tanh(b)),  # tan b = tanh b
    ("pinned", "pinned", np.sin),
    ("guided", "pinned", np.cos),
    ("guided", "clamped", lambda b: np.sin(b) + np.cos(b) * np.tanh(b)),  # tan b = -tanh b
])
def test_eb_mode_roots_solve_the_frequency_equations(left, right, equation):
    from ritzedu.bases.eb_modes import eb_roots

    assert eb_roots(40, left, right) == pytest.approx(_roots(equation, 40), rel=1e-12)


@pytest.mark.parametrize("left,right", [("clamped", "free"), ("free", "free"), ("clamped", "clamped"),
                                        ("pinned", "guided")])
def test_eb_modes_stay_orthonormal_to_40_terms(left, right):
    # the modes of a self-adjoint beam problem are orthogonal: a test of every digit, N = 40
    basis = get_family("eb-modes").build(40, "displacement", left, right)
    x, w = gauss_legendre(basis.quadrature_points + 20)
    v, s = basis(x)
    assert v.T @ (w[:, None] * v) == pytest.approx(np.eye(40), abs=1e-11)
    assert np.abs(v).max() < 2.5


def test_eb_modes_free_free_are_the_papers_basis():
    x = np.linspace(0.0, 1.0, 31)
    a = get_family("eb-modes").build(20, "displacement", "free", "free")(x)
    b = get_family("free-free-eb").build(20, "displacement", "free", "free")(x)
    signs = np.sign(np.sum(a[0] * b[0], axis=0))
    assert a[0] * signs == pytest.approx(b[0], abs=1e-11)
    assert a[1] * signs == pytest.approx(b[1], abs=1e-9)


# -- timoshenko ---------------------------------------------------------------------------------
def test_timoshenko_pairs_differ_in_size_and_refuse_modes_above_cutoff():
    rotor = Rotor(Shaft(400.0, 0.08), supports=Supports("pinned", "pinned"))
    fam = get_family("timoshenko")
    d, r = fam.build_plane(6, 4, "pinned", "pinned", rotor)
    assert (d.n, r.n) == (6, 4)
    system = rz.assemble(rotor, "timoshenko", 6, rotation_terms=4)
    assert system.sizes == {"v": 6, "alpha": 4, "w": 6, "beta": 4}
    with pytest.raises(BasisError, match="cut-off"):
        rz.assemble(rotor, "timoshenko", 12)


def test_timoshenko_modes_are_moment_free_at_a_free_end():
    # alpha' = 0 (no bending moment) is the natural condition the modes carry at x = 1
    rotor = Rotor(Shaft(400.0, 0.08))
    _, r = get_family("timoshenko").build_plane(6, 6, "clamped", "free", rotor)
    assert np.abs(r.slopes(np.array([1.0]))).max() < 1e-9 * np.abs(r.slopes(np.linspace(0, 1, 50))).max()
    assert r.info["frequencies"].size >= 6 and r.info["cutoff"] == pytest.approx(2 * np.sqrt(400.0) / 0.08)


# -- piecewise-legendre ---------------------------------------------------------------------------
def test_piecewise_breaks_at_bearings_and_disks_and_integrates_exactly():
    rotor = Rotor(Shaft(2738.0, 0.025), disks=(Disk(0.7, 0.3),),
                  bearings=(Bearing(0.0, "isotropic", {"k": 400.0}), Bearing(0.4, "isotropic", {"k": 400.0})))
    basis = get_family("piecewise-legendre").build(12, "displacement", "free", "free", rotor)
    assert basis.breakpoints == (0.4, 0.7)
    a = rz.assemble(rotor, "piecewise-legendre", 12)
    b = rz.assemble(rotor, "piecewise-legendre", 12, points=a.nodes.size)  # many more points
    assert b.M == pytest.approx(a.M, abs=1e-13)
    assert b.K_shaft == pytest.approx(a.K_shaft, abs=1e-10 * np.abs(a.K_shaft).max())


def test_piecewise_slope_can_jump_at_a_breakpoint():
    rotor = rz.load("lee2002")  # bearing at 0.5
    basis = get_family("piecewise-legendre").build(9, "displacement", "free", "free", rotor)
    left, right = basis.slopes(np.array([0.5 - 1e-12])), basis.slopes(np.array([0.5 + 1e-12]))
    values = basis.values(np.array([0.5 - 1e-12, 0.5 + 1e-12]))
    assert values[0] == pytest.approx(values[1], abs=1e-9)  # C0
    assert np.abs(left - right).max() > 1.0  # but not C1


def test_piecewise_needs_one_function_per_vertex():
    with pytest.raises(BasisError, match="at least 3"):
        rz.assemble(rz.load("lee2002"), "piecewise-legendre", 2)


# -- mixing families, planes and sizes -------------------------------------------------------------
def test_planes_with_different_end_conditions_and_mixed_families():
    rotor = Rotor(Shaft(2738.0, 0.025), disks=(Disk(0.5, 0.4, 0.07, 0.05),),
                  supports=Supports(EndSupport("pinned", "clamped"), EndSupport("pinned", "free")))
    system = rz.assemble(rotor, "piecewise-legendre", 10, rotation_basis="legendre", rotation_terms=8)
    assert system.sizes == {"v": 10, "alpha": 8, "w": 10, "beta": 8}
    ends = {f: system.bases[f].values(np.array([0.0, 1.0])) for f in ("v", "alpha", "w", "beta")}
    assert np.abs(ends["v"]).max(axis=1)[0] < 1e-14 and np.abs(ends["v"][1]).max() < 1e-14  # y plane: pinned-pinned
    assert np.abs(ends["alpha"]).max(axis=1).min() > 0.1  # pinned ends leave alpha free
    assert np.abs(ends["w"][0]).max() < 1e-14 and np.abs(ends["w"][1]).max() > 0.1       # z: clamped-free
    assert np.abs(ends["beta"][0]).max() < 1e-14 and np.abs(ends["beta"][1]).max() > 0.1
    assert system.basis_names == {"v": "piecewise-legendre", "alpha": "legendre", "w": "piecewise-legendre",
                                  "beta": "legendre"}


# -- Ritz frequencies approach from above (nested families) ------------------------------------------
@pytest.mark.parametrize("name", [n for n in BUILTINS if get_family(n).hierarchical])
def test_ritz_frequencies_decrease_as_nested_series_grow(name):
    # lee2002 without damping at zero speed: K and M symmetric, M positive definite, so by the
    # Rayleigh-Ritz (Poincare) separation theorem eigenvalues of a nested series can only fall
    from scipy.linalg import eigh

    rotor = rz.load("lee2002")
    previous = None
    for n in range(4, 17, 2):
        system = rz.assemble(rotor, name, n)
        w2 = eigh(system.K(0.0), system.M, eigvals_only=True)[:8]
        if previous is not None:
            assert np.all(w2 <= previous * (1 + 1e-8))  # equality to round-off once converged
        previous = w2
