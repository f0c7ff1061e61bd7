"""The reduced Campbell sweep (ritzedu.analysis.reduced) on bearings that stiffen with speed.

Reference: the full Ritz model's own Campbell diagram (``rz.campbell``, no reduction) and its
critical speeds; the reduction is a Galerkin projection of that model, so its branches must
approach the full ones as the pooled modes grow.
"""

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.analysis.reduced import ReducedModel, sweep
from ritzedu.model import Bearing


def _stiffening():
    """lee2002 on tabulated bearings that stiffen tenfold from speed 0 to 40 (as fluid films do)."""
    speeds = [0.0, 10.0, 20.0, 30.0, 40.0]
    table = {"speeds": speeds, "kyy": [60.0, 150.0, 300.0, 450.0, 600.0], "kzz": [90.0, 200.0, 380.0, 560.0, 900.0],
             "kyz": [0.0, 5.0, 10.0, 15.0, 20.0], "kzy": [0.0, -5.0, -10.0, -15.0, -20.0],
             "cyy": [2.0] * 5, "czz": [2.5] * 5, "interpolation": "pchip"}
    rotor = rz.load("lee2002")
    return rotor.replace(bearings=tuple(Bearing(b.x, "tabulated", table) for b in rotor.bearings))


def _underdamped(lam, count):
    f = np.sort(lam.imag[(lam.imag > 0) & (np.abs(lam.real) < 0.9 * np.abs(lam))])
    return f[:count]


def _branch_error(full, frequencies, count):
    """Largest relative distance of the full diagram's lowest ``count`` branches to the reduced ones."""
    return max(max(np.min(np.abs(red - f)) / f for f in _underdamped(lam, count))
               for lam, red in zip(full.eigenvalues, frequencies))


def test_modes_pooled_from_both_ends_follow_bearings_that_stiffen():
    system = rz.assemble(_stiffening(), "piecewise-legendre", 16)
    speeds = np.linspace(0.0, 40.0, 41)
    full = rz.campbell(system, speeds=speeds)
    pooled = ReducedModel.of(system, 45.0, 4.0, at=(0.0, 40.0))
    alone = ReducedModel.of(system, 45.0, 4.0, at=(0.0,))
    assert pooled.basis.T @ system.M @ pooled.basis == pytest.approx(np.eye(pooled.m), abs=1e-12)
    assert pooled.m > alone.m  # the far end adds directions
    e_pooled = _branch_error(full, pooled.all_modes(speeds)[0].imag, 4)
    e_alone = _branch_error(full, alone.all_modes(speeds)[0].imag, 4)
    # measured: 1.2e-4 (22 modes) against 6.1e-3 (12 modes of speed 0 alone)
    assert e_pooled < 3e-4 and e_pooled < e_alone / 10
    # the sweep pools both ends for such a system, and its critical speeds are the full model's
    # (refined on it), to the Newton tolerance
    sw = sweep(system, speeds, top=45.0)
    assert sw.reduced.m == pooled.m
    ref = np.array([c.speed for c in full.critical_speeds()])
    got = np.array([c.speed for c in sw.critical])
    assert got == pytest.approx(ref, rel=1e-8)


def test_one_speed_keeps_its_modes_as_they_are():
    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 10)
    reduced = ReducedModel.of(system, 20.0, 4.0)
    w2, _ = np.linalg.eigh(np.linalg.solve(np.linalg.cholesky(system.M), np.linalg.solve(
        np.linalg.cholesky(system.M), system.K(0.0)).T))
    kept = reduced.basis.T @ system.K(0.0) @ reduced.basis
    assert np.diag(kept) == pytest.approx(np.sort(w2)[:reduced.m], rel=1e-9)
