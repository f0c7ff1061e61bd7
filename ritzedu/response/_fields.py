"""Shared access to the four Ritz fields of results that hold q at many samples (speeds or times)."""

from __future__ import annotations

import numpy as np

from .._validate import unit_interval
from ..errors import AnalysisError
from ..results import Result


class SampledFields(Result):
    """Result mixin: ``self.q`` has shape ``(samples, n)`` (real or complex) for ``self.system``."""

    @staticmethod
    def _station(x):
        """``x`` checked to be a station (a number, or numbers, in [0, 1])."""
        if np.ndim(x) == 0:
            return unit_interval("x", x, AnalysisError)
        xs = np.asarray(x, dtype=float)
        if xs.ndim != 1 or not np.all(np.isfinite(xs)) or np.any((xs < 0) | (xs > 1)):
            raise AnalysisError(f"x = {x!r}: stations must lie in [0, 1] (dimensionless position x/L)")
        return xs

    @staticmethod
    def _one_station(x, field="x"):
        """``x`` checked to be one station, a number in [0, 1] (the selector of tables and JSON)."""
        if np.ndim(x) != 0:
            raise AnalysisError(f"{field} = {x!r}: expected one station, a number in [0, 1] (dimensionless "
                                "position x/L)")
        return unit_interval(field, x, AnalysisError)

    def field(self, x, name="v"):
        """``name`` ("v", "alpha", "w", "beta") at ``x``: ``(samples,)`` for scalar x, else ``(samples, m)``."""
        if not isinstance(name, str) or name not in self.system.slices:
            raise AnalysisError(f"field = {name!r}: expected one of v, alpha, w, beta")
        x = self._station(x)
        values = self.system.field_values(np.atleast_1d(np.asarray(x, dtype=float)), name)
        out = self.q[:, self.system.slices[name]] @ values.T
        return out[:, 0] if np.ndim(x) == 0 else out

    def v(self, x):
        return self.field(x, "v")

    def w(self, x):
        return self.field(x, "w")
