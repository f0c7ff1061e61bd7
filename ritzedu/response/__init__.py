"""Forced response: steady unbalance response (Eqs. 31-38) and time integration (SPEC section 7)."""

from .forcing import Unbalance, disk_unbalances, scale_damping, unbalance_vector
from .transient import (SpeedProfile, TransientResult, constant_speed, integrate, run_up, run_up_response,
                        unbalance_transient)
from .unbalance import UnbalanceResponse, direct_response, modal_response, unbalance_response

__all__ = ["Unbalance", "disk_unbalances", "scale_damping", "unbalance_vector", "UnbalanceResponse",
           "direct_response", "modal_response", "unbalance_response", "SpeedProfile", "TransientResult",
           "constant_speed", "integrate", "run_up", "run_up_response", "unbalance_transient"]
