"""The rezoning study from one assembly agrees with the per-N study (independent assemblies)."""

import numpy as np
import pytest

from ritzedu.convergence.study import ConvergenceResult, convergence_study
from ritzedu.convergence.rezoning import rezoning_study
from ritzedu.bases.legendre import Legendre

GRID = dict(max_speed=45.0, count=46)


pytestmark = pytest.mark.usefixtures("single_blas_thread")


def test_one_assembly_matches_separate_assemblies():
    fast = rezoning_study("lee2002", ["legendre", "piecewise-legendre"], range(4, 15), **GRID)
    slow = convergence_study("lee2002", ["legendre", "piecewise-legendre"], [9, 14], **GRID)
    assert isinstance(fast, ConvergenceResult) and fast.n_critical == 6
    for fam in ("legendre", "piecewise-legendre"):
        np.testing.assert_allclose(fast.speeds[fam][[5, 10]], slow.speeds[fam], rtol=1e-8)
        np.testing.assert_allclose(fast.log_decrements[fam][[5, 10]], slow.log_decrements[fam], rtol=1e-6)
    assert "piecewise-legendre" in str(fast)


def test_reference_and_non_hierarchical_fallback(monkeypatch):
    fast = rezoning_study("lee2002", ["legendre"], [6, 10], reference=[4.0274, 4.1716], **GRID)
    assert fast.n_critical == 2 and np.all(fast.errors("legendre")[1] < 1e-2)
    monkeypatch.setattr(Legendre, "hierarchical", False)
    slow = rezoning_study("lee2002", ["legendre"], [6], **GRID)  # falls back to per-N assembly
    assert slow.terms.tolist() == [6]
