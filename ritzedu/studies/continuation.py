"""Fast per-sample critical and onset speeds: continue the nominal ones instead of a Campbell sweep.

For a perturbed sample (parameter changes dp) each nominal critical speed is
predicted to first order, Omega_c + (dOmega_c/dp) dp (:mod:`ritzedu.studies.speeds`),
then refined by Newton's method on Im lambda(Omega) = n Omega in the
second-order form (:func:`ritzedu.analysis.newton.newton_critical_speed`: one
real linear solve of size 2n + 2 per step, no eigen-decomposition). The
converged mode must continue the nominal one (mass-weighted MAC >= ``MIN_MAC``).
A large change can carry a mode through a veering (e.g. the y and z modes mixing
as k_yy approaches k_zz), where the nominal shape no longer resembles the new one:
then the parameters are moved from the nominal values in steps (a homotopy), each
step's Newton starting from the previous step's mode. Only when that fails too
does the sample fall back to a full Campbell sweep, its critical speeds assigned
to the nominal ones by MAC.

The onset speed (Re lambda = 0) is continued the same way, by Newton steps with
d Re(lambda)/dOmega from the left and right eigenvectors; it is accepted when no
other mode is unstable just below it, otherwise a full stability sweep decides.
"""

from __future__ import annotations

import numpy as np

from ..analysis.critical import search_count
from ..analysis.tracking import LOST_MAC, mac
from .derivatives import speed_derivative
from .sensitivity import eigenvalue_derivative

__all__ = ["CriticalContinuation", "OnsetContinuation", "MIN_MAC"]

#: smallest MAC between a continued mode and its nominal mode
MIN_MAC = 0.7


#: numbers of parameter steps tried, in turn, when the direct prediction does not converge
HOMOTOPY_STEPS = (4, 16, 64)


def _state(q, lam):
    return np.concatenate([q, lam * q])[:, None]


def _continue(system, guess, lam, q, order):
    """Newton from ``(guess, lam, q)``: ``(speed, lambda, q)`` when it converges to the same mode
    (MAC >= MIN_MAC with ``q``), else None. (The tangent prediction uses the nominal slopes.)"""
    from ..analysis.newton import newton_critical_speed

    res = newton_critical_speed(system, max(guess, 1e-9), lam.real, q, order=order)
    if res is None or mac(system, res[2], q)[0, 0] < MIN_MAC:
        return None
    return res


class CriticalContinuation:
    """Nominal critical speeds of a system and their sensitivities, continued to perturbed systems.

    ``sens`` is a :class:`~ritzedu.studies.speeds.SpeedSensitivity` (kind ``"critical"``).
    Picklable (numbers and arrays only).
    """

    def __init__(self, sens, max_speed, orders=(1,)):
        n = sens.vectors.shape[0] // 2
        self.speeds = np.asarray(sens.speeds)
        self.orders = list(sens.orders)
        self.eigenvalues = np.asarray(sens.eigenvalues)
        self.q = np.asarray(sens.vectors[:n])
        self.derivatives = np.asarray(sens.derivatives)
        self.values = np.asarray(sens.values)
        self.max_speed = float(max_speed)
        self.grid_orders = tuple(orders)

    def predict(self, values):
        """First-order critical speeds at parameter ``values`` (P,): shape (K,)."""
        return self.speeds + self.derivatives @ (np.asarray(values, dtype=float) - self.values)

    def __call__(self, system, values, build=None):
        """``(speeds (K,), method)`` at parameter ``values`` (P,) of ``system``.

        ``method`` is "newton" (from the first-order prediction), "homotopy" (the parameters
        moved from the nominal ones in steps, Newton from the previous step, the mode followed
        by MAC step to step; needs ``build(values) -> system``) or "campbell" (a full sweep).
        """
        out = self._newton_all(system, values)
        if out is not None:
            return out, "newton"
        if build is not None:
            for steps in HOMOTOPY_STEPS:
                out = self._homotopy(system, values, build, steps)
                if out is not None:
                    return out, "homotopy"
        return self._fallback(system), "campbell"

    def _newton_all(self, system, values):
        guess = self.predict(values)
        out = np.empty(self.speeds.size)
        for k in range(self.speeds.size):
            res = _continue(system, guess[k], self.eigenvalues[k], self.q[:, k], self.orders[k])
            if res is None:
                return None
            out[k] = res[0]
        return out

    def _homotopy(self, system, values, build, steps):
        values = np.asarray(values, dtype=float)
        states = [(s, lam, self.q[:, k]) for k, (s, lam) in enumerate(zip(self.speeds, self.eigenvalues))]
        for i in range(1, steps + 1):
            t = i / steps
            step = system if i == steps else build(self.values + t * (values - self.values))
            delta = (values - self.values) / steps
            for k, (speed, lam, q) in enumerate(states):
                res = _continue(step, speed + float(self.derivatives[k] @ delta), lam, q, self.orders[k])
                if res is None:
                    return None
                states[k] = res
        return np.array([s[0] for s in states])

    def _fallback(self, system):
        """Critical speeds from a full Campbell sweep, assigned to the nominal modes by MAC."""
        from ..analysis import find_critical_speeds

        top = max(self.max_speed, 1.5 * self.speeds.max()) if self.speeds.size else self.max_speed
        found = find_critical_speeds(system, max_speed=top, orders=self.grid_orders,
                                     count=search_count(top))
        return self.assign(system, found)

    def assign(self, system, found):
        """The speeds of ``found`` (CriticalSpeeds of ``system``) that continue the nominal ones, by MAC
        (Hungarian assignment, same order only); NaN where none continues: shape (K,)."""
        from scipy.optimize import linear_sum_assignment

        from .speeds import mode_at

        out = np.full(self.speeds.size, np.nan)
        if not len(found) or not self.speeds.size:
            return out
        vecs = []
        for c in found:
            modal, j = mode_at(system, c.speed, c.eigenvalue)
            vecs.append(modal.all_vectors[:, j])
        nominal = np.column_stack([_state(self.q[:, k], self.eigenvalues[k])[:, 0] for k in range(self.speeds.size)])
        score = mac(system, nominal, np.column_stack(vecs))
        for j, c in enumerate(found):  # only the same order may continue a nominal critical speed
            score[[i for i in range(self.speeds.size) if self.orders[i] != c.order], j] = 0.0
        rows, cols = linear_sum_assignment(-score)
        for r, c in zip(rows, cols):
            if score[r, c] >= LOST_MAC:
                out[r] = found[c].speed
        return out


class OnsetContinuation:
    """The nominal onset speed and its sensitivity, continued to perturbed systems."""

    def __init__(self, sens, max_speed, count=201):
        self.speed = float(sens.speeds[0]) if sens.speeds.size else None
        self.eigenvalue = complex(sens.eigenvalues[0]) if sens.speeds.size else None
        self.vector = np.asarray(sens.vectors[:, 0]) if sens.speeds.size else None
        self.derivatives = np.asarray(sens.derivatives[0]) if sens.speeds.size else None
        self.values = np.asarray(sens.values)
        self.max_speed = float(max_speed)
        self.count = int(count)

    def predict(self, values):
        if self.speed is None:
            return np.nan
        return self.speed + float(self.derivatives @ (np.asarray(values, dtype=float) - self.values))

    def __call__(self, system, values, xtol=1e-10, max_iter=30):
        """``(onset speed or NaN, whirl frequency or NaN, method)``."""
        from .modes import Modes

        if self.speed is None:
            return self._fallback(system)
        speed, ref = max(self.predict(values), 1e-6), self.vector
        for _ in range(max_iter):
            modal = Modes(system, speed)
            k = int(np.argmax(mac(system, ref[:, None], modal.all_vectors)[0]))
            lam = modal.all_eigenvalues[k]
            d = eigenvalue_derivative(modal, speed_derivative(system, speed), np.array([k]))[0]
            if not d.real:
                break
            step = -lam.real / d.real
            speed, ref = speed + step, modal.all_vectors[:, k]
            if not np.isfinite(speed) or speed <= 0:
                break
            if abs(step) <= xtol * max(1.0, speed):
                below = np.linalg.eigvals(system.state_matrix(speed * (1 - 1e-7)))
                if np.all(below.real <= 1e-9 * np.maximum(1.0, np.abs(below))):
                    return speed, float(abs(lam.imag)), "newton"
                break
        return self._fallback(system)

    def _fallback(self, system):
        from ..analysis import stability

        result = stability(system, max_speed=self.max_speed, count=self.count)
        if result.onset is None:
            return np.nan, np.nan, "sweep"
        return float(result.onset_speed), float(abs(result.frequency)), "sweep"
