"""Critical speeds: crossings of tracked branches with the order * Omega lines (SPEC section 5).

A critical speed of order n is a spin speed Omega at which a branch's whirl
frequency Im(lambda_j(Omega)) equals n Omega (n = 1: the 1X synchronous line).
Sign changes of Im(lambda_j) - n Omega on the Campbell grid bracket the roots;
each is refined by Brent's method to ``xtol`` (default 1e-10) in speed, the
branch being re-identified at every trial speed by its eigenvector (MAC).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from ..tables import html_table, text_table
from .campbell import mac
from .eigen import classify_modes, damping_ratio, eigensolve, half_spectrum, log_decrement

__all__ = ["CriticalSpeed", "CriticalSpeeds", "critical_speeds", "find_critical_speeds"]


@dataclass(frozen=True)
class CriticalSpeed:
    """One critical speed (dimensionless), with the mode's properties there."""

    speed: float
    order: int
    branch: int
    eigenvalue: complex
    log_decrement: float
    damping_ratio: float
    whirl: str
    whirl_ratio: float

    @property
    def frequency(self) -> float:
        return self.eigenvalue.imag


class CriticalSpeeds(tuple):
    """A tuple of :class:`CriticalSpeed` in ascending speed, with tables and JSON."""

    def __new__(cls, items, system):
        obj = super().__new__(cls, sorted(items, key=lambda c: c.speed))
        obj.system = system
        return obj

    @property
    def speeds(self):
        return np.array([c.speed for c in self])

    @property
    def scales(self):
        return self.system.rotor.scales

    def speeds_in(self, unit: str):
        """Critical speeds in ``"rad/s"``, ``"Hz"`` or ``"rpm"`` (needs the rotor's scales)."""
        from .modal import convert

        return convert(self.speeds, self.scales, unit)

    def to_dict(self):
        out = []
        for c in self:
            row = {"speed": c.speed, "log_decrement": c.log_decrement, "damping_ratio": c.damping_ratio,
                   "whirl": c.whirl}
            if c.order != 1:
                row["order"] = c.order
            if self.scales is not None:
                row["speed_rpm"] = float(self.scales.rpm(c.speed))
            out.append(row)
        return out

    def _head(self):
        head = ["#", "speed", "log dec.", "damping ratio", "whirl"]
        if self.scales is not None:
            head.insert(2, "rpm")
        if any(c.order != 1 for c in self):
            head.insert(1, "order")
        return head

    def _rows(self):
        rows = []
        for i, c in enumerate(self):
            row = [i + 1, c.speed, c.log_decrement, c.damping_ratio, c.whirl]
            if self.scales is not None:
                row.insert(2, float(self.scales.rpm(c.speed)))
            if any(d.order != 1 for d in self):
                row.insert(1, f"{c.order}X")
            rows.append(row)
        return rows

    def table(self) -> str:
        return text_table(self._head(), self._rows())

    def __str__(self):
        return f"Critical speeds of {self.system.rotor.name!r} ({self.system.label})\n" + self.table()

    def __repr__(self):
        return f"<CriticalSpeeds {[round(c.speed, 6) for c in self]}>"

    def _repr_html_(self):
        return html_table(self._head(), self._rows(), caption=f"Critical speeds ({self.system.label})")


def _tracked(system, speed, reference):
    """Eigenvalue and vector at ``speed`` of the mode that best matches ``reference`` (2n,)."""
    lam, vec = eigensolve(system, speed)
    idx = half_spectrum(lam)
    lam, vec = lam[idx], vec[:, idx]
    k = int(np.argmax(mac(system, reference[:, None], vec)[0]))
    return lam[k], vec[:, k]


def critical_speeds(result, orders=(1,), branches=None, xtol=1e-10) -> CriticalSpeeds:
    """Critical speeds from a :class:`~ritzedu.analysis.campbell.CampbellResult`."""
    from ..errors import AnalysisError

    if result.vectors is None:
        raise AnalysisError("critical speeds need the eigenvectors: run campbell(..., keep_vectors=True)")
    system = result.system
    speeds = result.speeds
    found = []
    from .._api import index

    ks = range(result.n_branches) if branches is None else [
        index(k, result.n_branches, "branches", "branches") for k in np.atleast_1d(branches).tolist()]
    if isinstance(orders, (str, bytes)) or not hasattr(orders, "__iter__"):
        raise AnalysisError(f"orders = {orders!r}: expected a sequence of whole numbers >= 1, e.g. (1,) or (1, 2)")
    for order in orders:
        if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 1:
            raise AnalysisError(f"order = {order!r}: expected a whole number >= 1 (1 for the 1X line)")
        gap = result.frequencies - order * speeds[:, None]
        for k in ks:
            g = gap[:, k]
            for i in np.nonzero(np.sign(g[:-1]) * np.sign(g[1:]) < 0)[0]:
                ref = result.vectors[i, :, k]

                def f(speed, ref=ref, order=order):
                    return _tracked(system, speed, ref)[0].imag - order * speed

                a, b = speeds[i], speeds[i + 1]
                if np.sign(f(a)) == np.sign(f(b)):
                    continue  # identity changed inside the interval: not a clean crossing
                root = brentq(f, a, b, xtol=xtol, rtol=4 * np.finfo(float).eps)
                lam, vec = _tracked(system, root, ref)
                ratio, label = classify_modes(system, vec[:, None])
                found.append(CriticalSpeed(float(root), int(order), int(k), complex(lam),
                                           float(log_decrement(lam)), float(damping_ratio(lam)),
                                           str(label[0]), float(ratio[0])))
    return CriticalSpeeds(found, system)


def find_critical_speeds(model, max_speed=50.0, count=201, orders=(1,), basis="free-free-eb", terms=10,
                         speeds=None, **kwargs) -> CriticalSpeeds:
    """Critical speeds of ``model`` up to ``max_speed`` (dimensionless)."""
    from .campbell import campbell

    return campbell(model, speeds=speeds, basis=basis, terms=terms, max_speed=max_speed, count=count,
                    **kwargs).critical_speeds(orders=orders)
