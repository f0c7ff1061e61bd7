"""Forced response: steady unbalance response (Eqs. 31-38), its resolved peaks, and time integration
(theory: docs/theory/unbalance.md)."""

from .amplification import amplification_from_response
from .forcing import Unbalance, disk_unbalances, scale_damping, unbalance_vector
from .peaks import Peak, Peaks
from .poles import synchronous_poles
from .transient import (SpeedProfile, TransientResult, constant_speed, integrate, run_up, run_up_response,
                        unbalance_transient)
from .unbalance import UnbalanceResponse, direct_response, modal_response, unbalance_response

__all__ = ["Unbalance", "disk_unbalances", "scale_damping", "unbalance_vector", "UnbalanceResponse",
           "direct_response", "modal_response", "unbalance_response", "Peak", "Peaks", "synchronous_poles",
           "amplification_from_response", "SpeedProfile", "TransientResult", "constant_speed", "integrate",
           "run_up", "run_up_response", "unbalance_transient"]
