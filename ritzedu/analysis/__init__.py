"""Eigen-analysis, Campbell diagrams and critical speeds (SPEC section 5)."""

from .campbell import CampbellResult, campbell, mac, speed_grid
from .coordinates import CoordinateStudy, coordinate_study
from .critical import CriticalSpeed, CriticalSpeeds, critical_speeds, find_critical_speeds
from .eigen import damping_ratio, log_decrement
from .estimate import (CriticalSpeedEstimate, CriticalSpeedEstimates, critical_speeds_with_errors,
                       eigenvalues_with_errors, estimate_critical_speeds)
from .modal import ModalResult, modal
from .stability import Crossing, StabilityMap, StabilityResult, stability, stability_map
from .whirl import WHIRL_THRESHOLD, circular_components, classify, whirl_ratio

__all__ = ["CampbellResult", "campbell", "mac", "speed_grid", "CriticalSpeed", "CriticalSpeeds",
           "critical_speeds", "find_critical_speeds", "damping_ratio", "log_decrement", "ModalResult",
           "modal", "WHIRL_THRESHOLD", "circular_components", "classify", "whirl_ratio",
           "Crossing", "StabilityMap", "StabilityResult", "stability", "stability_map", "CoordinateStudy",
           "coordinate_study", "CriticalSpeedEstimate", "CriticalSpeedEstimates", "critical_speeds_with_errors",
           "eigenvalues_with_errors", "estimate_critical_speeds"]
