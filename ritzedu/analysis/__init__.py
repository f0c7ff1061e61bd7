"""Eigen-analysis, Campbell diagrams and critical speeds (theory: docs/theory/state_space.md)."""

from .campbell import CampbellResult, campbell, mac, speed_grid
from .critical import CriticalSpeed, CriticalSpeeds, critical_speeds, find_critical_speeds
from .eigen import damping_ratio, log_decrement
from .modal import ModalResult, modal
from .stability import Crossing, StabilityMap, StabilityResult, stability, stability_map
from .whirl import WHIRL_THRESHOLD, circular_components, classify, whirl_ratio

__all__ = ["CampbellResult", "campbell", "mac", "speed_grid", "CriticalSpeed", "CriticalSpeeds",
           "critical_speeds", "find_critical_speeds", "damping_ratio", "log_decrement", "ModalResult",
           "modal", "WHIRL_THRESHOLD", "circular_components", "classify", "whirl_ratio",
           "Crossing", "StabilityMap", "StabilityResult", "stability", "stability_map", "CoordinateStudy",
           "coordinate_study", "CriticalSpeedEstimate", "CriticalSpeedEstimates", "critical_speeds_with_errors",
           "eigenvalues_with_errors", "estimate_critical_speeds"]


# moved to ritzedu.convergence; still reachable here, loaded on first use (no import cycle)
_CONVERGENCE = {"CoordinateStudy", "coordinate_study", "CriticalSpeedEstimate", "CriticalSpeedEstimates",
                "critical_speeds_with_errors", "eigenvalues_with_errors", "estimate_critical_speeds"}


def __getattr__(name):
    if name in _CONVERGENCE:
        from .. import convergence

        return getattr(convergence, name)
    raise AttributeError(f"module 'ritzedu.analysis' has no attribute {name!r}")
