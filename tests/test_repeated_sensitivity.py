"""Sensitivities of repeated eigenvalues (issue 20, item 3): the split from the cluster's reduced
problem, flagged, never an arbitrary number.

A y-z symmetric rotor at rest has every eigenvalue twice. A change of p splits a double eigenvalue
into lambda + h mu_1, lambda + h mu_2: the reference is the one-sided finite difference of the two
perturbed eigenvalues nearest lambda, sorted by (Im, Re) as the result sorts its derivatives, at two
steps h and h/2 (O(h) truncation: the Richardson value 2 d(h/2) - d(h) is good to O(h^2), and the
two steps must agree to the stated tolerance, so the agreement is not luck).
"""

import warnings

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.analysis.eigen import eigensolve
from ritzedu.model.edit import parameter_value, with_parameter


def isotropic(rotor):
    for i, b in enumerate(rotor.bearings):
        rotor = with_parameter(rotor, f"bearings[{i}].kzz", b.params["kyy"])
        rotor = with_parameter(rotor, f"bearings[{i}].czz", b.params["cyy"])
    return rotor


def sorted_split(lam, centre, k=2):
    near = lam[np.argsort(np.abs(lam - centre))[:k]]
    return near


def split_fd(f, centre, h):
    """(d(h) - d(h/2), Richardson): one-sided differences of the two eigenvalues nearest ``centre``."""
    def d(step):
        near = sorted_split(f(step), centre)
        slope = (near - centre) / step
        return slope[np.lexsort((slope.real, slope.imag))]

    coarse, fine = d(h), d(h / 2)
    return coarse - fine, 2 * fine - coarse


def check_clusters(system, result, paths, speed=0.0, modes=6, tol=1e-6):
    rotor = system.rotor
    assert result.repeated, "a symmetric rotor at rest has repeated eigenvalues"
    for group in result.repeated[:modes // 2]:
        rows = np.array(group) - 1
        centre = result.eigenvalues[rows[0]]
        for k, path in enumerate(paths):
            x0 = parameter_value(rotor, path)
            h = 1e-4 * abs(x0)

            def f(step, path=path, x0=x0):
                return eigensolve(rz.assemble(with_parameter(rotor, path, x0 + step), "free-free-eb", 10), speed)[0]

            change, ref = split_fd(f, centre, h)
            got = result.derivatives[rows, k]
            scale = max(np.abs(ref).max(), 1e-3 * np.abs(result.derivatives[:, k]).max())
            assert np.abs(change).max() < 1e-3 * scale + 1e-9, (path, group, change)  # the step study
            assert np.abs(got - ref).max() < tol * scale + 1e-9, (path, group, got, ref)
        # the speed: forward and backward whirl split from the double eigenvalue at rest
        change, ref = split_fd(lambda step: eigensolve(system, speed + step)[0], centre, 1e-4)
        got = result.speed_derivatives[rows]
        assert np.abs(got - ref).max() < tol * np.abs(ref).max() + 1e-9, (group, got, ref)


def test_the_issue_example_splits_as_the_finite_differences_do():
    """lee2002 with kzz = kyy (and czz = cyy) at speed 0: d lambda / d kyy of the second pair is one branch
    moving (6.319e-4 + 2.690e-3 i at N = 10) and the other not at all (0); before: two arbitrary numbers
    with nothing said, and d lambda / dOmega 120 times too small."""
    system = rz.assemble(isotropic(rz.load("lee2002")), "free-free-eb", 10)
    with pytest.warns(RuntimeWarning, match="repeated eigenvalues"):
        result = rz.sensitivity(system, 0.0, ["bearings[0].kyy"])
    assert [3, 4] in result.repeated
    second = result.derivatives[[2, 3], 0]
    assert abs(second[0]) < 1e-8 * abs(second[1])
    np.testing.assert_allclose(second[1], 6.3195e-4 + 2.68952e-3j, rtol=1e-4)
    assert "repeated eigenvalue" in str(result) and result.to_dict()["repeated"][1] == [3, 4]
    check_clusters(system, result, ["bearings[0].kyy"])


def test_a_symmetric_change_moves_both_branches_alike():
    """A disk's mass keeps the y-z symmetry: both branches of each double eigenvalue get the same derivative."""
    system = rz.assemble(isotropic(rz.load("lee2002")), "free-free-eb", 10)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = rz.sensitivity(system, 0.0, ["disks[0].mass_ratio"])
    for group in result.repeated[:4]:
        d = result.derivatives[np.array(group) - 1, 0]
        assert abs(d[0] - d[1]) <= 1e-7 * abs(d[0])
    check_clusters(system, result, ["disks[0].mass_ratio"])


def test_a_critical_speed_on_a_repeated_eigenvalue_has_no_derivative():
    """Where the critical eigenvalue is repeated, no one branch crosses: NaN and a warning."""
    from ritzedu.studies.speeds import _partials
    from ritzedu.studies.derivatives import matrix_derivative

    system = rz.assemble(isotropic(rz.load("lee2002")), "free-free-eb", 10)
    lam = eigensolve(system, 0.0)[0]
    with pytest.warns(RuntimeWarning, match="is repeated"):
        _, dp, dw, _ = _partials(system, [matrix_derivative(system, "bearings[0].kyy")], 0.0,
                                 lam[np.argmax(lam.imag > 1)])
    assert np.isnan(dp).all() and np.isnan(dw)


def random_symmetric_rotor(seed):
    """Two to four disks, two or three bearings with equal y and z stiffness and damping (no cross-coupling):
    every eigenvalue at rest is double."""
    rng = np.random.default_rng(seed)
    xs = np.sort(rng.choice(np.arange(0, 11), size=rng.integers(2, 4), replace=False)) / 10
    bearings = []
    for x in xs:
        k, c = rng.uniform(100, 900), rng.uniform(0.5, 6)
        bearings.append(rz.Bearing(float(x), "linear", {"kyy": k, "kzz": k, "cyy": c, "czz": c}))
    disks = tuple(rz.Disk(float(x), *rng.uniform([0.2, 0.05, 0.05], [1.5, 0.2, 0.3]))
                  for x in rng.uniform(0, 1, rng.integers(2, 5)))
    radius = rng.uniform(0.02, 0.05)
    return rz.Rotor(rz.Shaft(2 * (10 / 9) / (1.3 * radius ** 2), radius), disks, tuple(bearings))


@pytest.mark.parametrize("seed", [3, 4, 5])
def test_random_symmetric_rotors_split_as_the_finite_differences_do(seed):
    """Random y-z symmetric rotors at rest: a bearing's kyy and cyy (break the symmetry), a disk's mass
    (keeps it) and the speed, every double eigenvalue of the lowest three, against the split's finite
    differences."""
    system = rz.assemble(random_symmetric_rotor(seed), "free-free-eb", 10)
    paths = ["bearings[0].kyy", "bearings[1].cyy", "disks[1].mass_ratio"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = rz.sensitivity(system, 0.0, paths)
    check_clusters(system, result, paths, tol=1e-5)
