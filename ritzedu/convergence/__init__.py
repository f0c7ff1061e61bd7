"""Convergence of the Ritz series: rezoning, error estimates, Fig. 5, the finite-element check.

One place for everything that asks "how good is this N?" (theory: docs/theory/convergence.md):

- :mod:`~ritzedu.convergence.study`: the rezoning study, critical speeds against N for several
  families, one assembly per N (:func:`convergence_study`, :class:`ConvergenceResult`);
- :mod:`~ritzedu.convergence.leading` and :mod:`~ritzedu.convergence.rezoning`: the smaller series
  as leading blocks of one assembly, critical speeds continued through them, and the rezoning
  study from one assembly per family (:func:`rezoning_study`, same result);
- :mod:`~ritzedu.convergence.reference`: reference critical speeds and the one alignment of
  computed speeds with them, shared by the Ritz and the finite-element studies;
- :mod:`~ritzedu.convergence.estimate` and ``tail``: error estimates
  from one assembly (leading blocks), from the observed convergence rate;
- :mod:`~ritzedu.convergence.coordinates`: the generalized-coordinate study (Fig. 5);
- :mod:`~ritzedu.convergence.compare`: Ritz families and the FE model against one reference.

The finite-element refinement study itself is :func:`ritzedu.fem.convergence.fem_convergence`.
"""

from .compare import ErrorComparison, compare_with_fem
from .coordinates import CoordinateStudy, coordinate_study, mode_coordinates
from .estimate import (CriticalSpeedEstimate, CriticalSpeedEstimates, critical_speeds_with_errors,
                       eigenvalues_with_errors, estimate_critical_speeds)
from .reference import match_speeds, resolve_reference
from .rezoning import rezoning_study
from .study import ConvergenceResult, convergence_study, parse_terms

__all__ = ["ConvergenceResult", "convergence_study", "rezoning_study", "parse_terms", "match_speeds", "resolve_reference",
           "CriticalSpeedEstimate", "CriticalSpeedEstimates", "critical_speeds_with_errors",
           "eigenvalues_with_errors", "estimate_critical_speeds", "CoordinateStudy", "coordinate_study",
           "mode_coordinates", "ErrorComparison", "compare_with_fem"]
