"""Error estimates bound the true error on rotors they were not tuned on (issue 20, item 1).

Random rotors with several disks and bearings (anisotropic, cross-coupled, damped bearings;
station positions drawn over the whole shaft, ends included) and one fixed rotor of the kind
the issue reports (three disks, three such bearings). For each, every critical speed's estimate
from ``estimate_critical_speeds`` must be at least its true error or say "unresolved".

Reference: the same rotor in the piecewise-legendre family (exponentially convergent) at
degree 8 on every element, its critical speeds continued there by eigenvector from a scan at
degree 4, paired with the tested ones by speed; its own uncertainty is measured against degree 6
and a case counts only where the true error is 100 times larger than that. (The finite-element model agrees:
``test_reference_agrees_with_the_finite_element_model`` in tests/test_estimate.py.)
"""

import math

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.bases.piecewise_legendre import element_vertices
from ritzedu.convergence.estimate import estimate_critical_speeds
from ritzedu.convergence.leading import follow_critical_speeds
from ritzedu.convergence.reference import match_speeds
from ritzedu.model import Bearing, Disk, Rotor, Shaft

pytestmark = pytest.mark.usefixtures("single_blas_thread")

GRID = dict(max_speed=40.0, count=41)
_REFERENCES = {}


def bearing(x, rng):
    ky, kz = rng.uniform(100.0, 2000.0, 2)
    kyz = rng.uniform(-0.2, 0.2) * ky
    c = rng.uniform(0.5, 5.0)
    return Bearing(float(x), "linear", dict(kyy=ky, kzz=kz, kyz=kyz, kzy=-kyz * rng.uniform(0.5, 1.5),
                                            cyy=c, czz=c * rng.uniform(0.5, 2.0), cyz=0.1 * c, czy=0.1 * c))


def random_rotor(seed):
    """Two or three disks and two or three bearings at random stations (an end with odds 0.3 each)."""
    rng = np.random.default_rng(seed)
    nd, nb = rng.integers(2, 4), rng.integers(2, 4)
    xs = rng.uniform(0.0, 1.0, nd + nb)
    if rng.random() < 0.3:
        xs[0] = 0.0
    if rng.random() < 0.3:
        xs[-1] = 1.0
    disks = tuple(Disk(float(x), float(rng.uniform(0.1, 0.6)), float(rng.uniform(0.04, 0.12)),
                       float(rng.uniform(0.03, 0.08))) for x in xs[:nd])
    return Rotor(Shaft(2738.0, 0.02499), disks=disks, bearings=tuple(bearing(x, rng) for x in xs[nd:]),
                 name=f"random-{seed}")


def three_three():
    """Three disks on three anisotropic, cross-coupled, damped bearings (the issue's kind of rotor)."""
    def b(x, ky, kz, kyz, c):
        return Bearing(x, "linear", dict(kyy=ky, kzz=kz, kyz=kyz, kzy=-kyz, cyy=c, czz=1.5 * c,
                                         cyz=0.3 * c, czy=0.3 * c))

    return Rotor(Shaft(2738.0, 0.02499),
                 disks=(Disk(0.2, 0.4, 0.07, 0.05), Disk(0.55, 0.3, 0.06, 0.045), Disk(0.9, 0.35, 0.08, 0.055)),
                 bearings=(b(0.05, 300.0, 500.0, 40.0, 2.0), b(0.45, 900.0, 600.0, 60.0, 3.0),
                           b(0.75, 400.0, 700.0, 30.0, 1.5)), name="three-three")


def reference(rotor, grid=GRID):
    key = rotor.name, tuple(sorted(grid.items()))
    if key not in _REFERENCES:
        _REFERENCES[key] = _reference(rotor, grid)
    return _REFERENCES[key]


def _reference(rotor, grid):
    """(speeds, uncertainty) of the critical speeds below GRID's top: piecewise-legendre at degree 4
    on every element scanned, its critical speeds continued (by eigenvector, one assembly) to degree
    6 and 8."""
    elements = element_vertices(rotor).size - 1
    sizes = [elements + 1 + (degree - 1) * elements for degree in (4, 6, 8)]
    big = rz.assemble(rotor, "piecewise-legendre", sizes[-1])
    scan = big.leading(sizes[0])
    critical = rz.campbell(scan, **grid).critical_speeds()
    _, speeds, _ = follow_critical_speeds(big, critical, sizes[1:], start=scan)
    return speeds[0], np.abs(speeds[0] - speeds[1])  # rows: decreasing size


def check(rotor, family, terms, grid=GRID):
    """The (estimate, true error) pairs of every critical speed paired with a reference one;
    asserts that each is honest."""
    system = rz.assemble(rotor, family, terms)
    est = estimate_critical_speeds(system, rz.campbell(system, **grid).critical_speeds())
    ref, spread = reference(rotor, grid)
    assert np.all(np.isfinite(ref)), f"{rotor.name}: the reference lost a mode ({ref})"
    pairs = []
    for k, i in enumerate(match_speeds(est.speeds, ref, 0.3)):
        if i < 0:
            continue
        e, true = est[i], abs(est[i].speed - ref[k])
        if true > 100 * spread[k]:
            pairs.append((e.error, true))
            assert not e.resolved or e.error >= true, (
                f"{rotor.name} {family} N={terms}: {e} but the true error is {true:.3e}")
    return pairs


FAMILIES = ("free-free-eb", "eb-modes", "legendre", "piecewise-legendre", "timoshenko")


@pytest.mark.parametrize("family, terms", [("piecewise-legendre", 20), ("timoshenko", 20), ("eb-modes", 20)])
def test_three_disks_three_bearings(family, terms):
    # the kind of rotor; before, critical speed 5 (35.09) was estimated 35.179 +/- 0.04 by
    # timoshenko N = 20, true error 0.087 (2.3 times more), eb-modes likewise (0.035 against 0.086)
    assert check(three_three(), family, terms)


def test_random_rotor_fast_subset():
    # before: critical speed 4 (22.65) of this rotor by eb-modes N = 14 was +/- 0.036, true error 0.064
    assert len(check(random_rotor(0), "eb-modes", 14, dict(max_speed=24.0, count=13))) >= 3


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("family", FAMILIES)
def test_random_rotors_every_family(seed, family):
    rotor = random_rotor(seed)
    supports = rz.bases.get_family(family)
    if not all(supports.supports(f, *rotor.supports.plane(p)) for f in ("displacement", "rotation") for p in "yz"):
        pytest.skip(f"{family} does not build these ends")
    terms = 20 if family == "piecewise-legendre" else 14
    pairs = check(rotor, family, terms)
    resolved = [e for e, _ in pairs if math.isfinite(e)]
    assert len(pairs) >= 1 and (family == "piecewise-legendre" or resolved)
