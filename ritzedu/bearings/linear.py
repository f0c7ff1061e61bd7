"""Linear bearings with constant coefficients: ``linear`` (all eight) and ``isotropic``."""

from __future__ import annotations

import numpy as np

from .base import BearingModel, Parameter

__all__ = ["Linear", "Isotropic"]

_NAMES = {"yy": "y force per y motion", "yz": "y force per z motion",
          "zy": "z force per y motion", "zz": "z force per z motion"}


def _coefficient_parameters():
    params = []
    for kind, letter in (("stiffness", "k"), ("damping", "c")):
        for ij, meaning in _NAMES.items():
            direct = ij[0] == ij[1]
            params.append(
                Parameter(
                    f"{letter}{ij}",
                    f"{kind} {letter}_{ij}: {meaning}" + ("" if direct else " (cross-coupled, any sign)"),
                    kind,
                    default=0.0,
                    minimum=0.0 if direct else None,
                )
            )
    return tuple(params)


class Linear(BearingModel):
    """Eight constant coefficients k_yy, k_yz, k_zy, k_zz, c_yy, c_yz, c_zy, c_zz.

    Direct coefficients must be >= 0; cross-coupled ones take any sign and need
    not be symmetric (k_yz != k_zy models e.g. fluid-film cross-coupling).
    """

    name = "linear"
    description = "constant 2x2 stiffness and damping, any cross-coupling"
    parameters = _coefficient_parameters()

    def coefficients(self, speed):
        p = self.params
        K = np.array([[p["kyy"], p["kyz"]], [p["kzy"], p["kzz"]]], dtype=float)
        C = np.array([[p["cyy"], p["cyz"]], [p["czy"], p["czz"]]], dtype=float)
        return K, C


class Isotropic(BearingModel):
    """The same stiffness k and damping c in every direction, no cross-coupling."""

    name = "isotropic"
    description = "isotropic stiffness k and damping c"
    parameters = (
        Parameter("k", "direct stiffness in y and z", "stiffness", minimum=0.0),
        Parameter("c", "direct damping in y and z", "damping", default=0.0, minimum=0.0),
    )

    def coefficients(self, speed):
        eye = np.eye(2)
        return self.params["k"] * eye, self.params["c"] * eye
