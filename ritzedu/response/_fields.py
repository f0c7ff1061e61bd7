"""Shared access to the four Ritz fields of results that hold q at many samples (speeds or times)."""

from __future__ import annotations

import numpy as np

from ..errors import AnalysisError


class SampledFields:
    """Mixin: ``self.q`` has shape ``(samples, n)`` (real or complex) for ``self.system``."""

    def field(self, x, name="v"):
        """``name`` ("v", "alpha", "w", "beta") at ``x``: ``(samples,)`` for scalar x, else ``(samples, m)``."""
        if name not in self.system.slices:
            raise AnalysisError(f"field = {name!r}: expected one of v, alpha, w, beta")
        values = self.system.field_values(np.atleast_1d(np.asarray(x, dtype=float)), name)
        out = self.q[:, self.system.slices[name]] @ values.T
        return out[:, 0] if np.ndim(x) == 0 else out

    def v(self, x):
        return self.field(x, "v")

    def w(self, x):
        return self.field(x, "w")
