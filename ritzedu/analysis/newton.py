"""Newton refinement of a critical speed in the second-order form (Eq. 16).

A critical speed of order m is a spin speed Omega with an eigenvalue
lambda = s + i m Omega (theory: docs/theory/state_space.md): the whirl frequency equals m Omega.
With P(lambda, Omega) = lambda^2 M + lambda (C(Omega) + Omega G1) + K(Omega),
the unknowns (q, s, Omega) solve

    P(s + i m Omega, Omega) q = 0,      c^H q = 1   (c fixed: a normalisation),

2n + 2 real equations for 2n + 2 real unknowns (Re q, Im q, s, Omega). Newton's
method on them converges quadratically from a nearby eigenpair, each step one
real linear solve of size 2n + 2 instead of a full 2n x 2n eigen-decomposition.
Speed-dependent bearings enter through dK/dOmega, dC/dOmega by central
differences. The caller checks that the converged mode is the one it tracks.
"""

from __future__ import annotations

import numpy as np

from ..limits import MAX_SPEED

__all__ = ["newton_critical_speed"]


def _speed_derivatives(system, speed):
    """dK/dOmega and dC/dOmega (zero unless a bearing is speed dependent)."""
    if not system.speed_dependent:
        return None, None
    h = 1e-6 * max(1.0, speed)
    lo = max(speed - h, 0.0)
    hi = speed + h
    return (system.K(hi) - system.K(lo)) / (hi - lo), (system.C(hi) - system.C(lo)) / (hi - lo)


def newton_critical_speed(system, speed, eigenvalue, q, order=1, xtol=1e-11, max_iter=25):
    """Refine ``(speed, eigenvalue, q)`` to a critical speed of ``order``.

    Parameters
    ----------
    system : RitzSystem
    speed : float, first guess of Omega
    eigenvalue : complex, first guess of lambda (its imaginary part is not used:
        it is set to order * speed)
    q : (n,) complex, first guess of the displacement part of the eigenvector

    Returns ``(speed, eigenvalue, q)`` or None when Newton's method does not
    converge (to ``xtol`` relative in speed and in Re lambda) or leaves 0 <= Omega <= limits.MAX_SPEED.
    """
    n = system.n
    m = float(order)
    M, G1 = system.M, system.G1
    q = np.asarray(q, dtype=complex).copy()
    c = q / np.vdot(q, q).real
    s = float(np.real(eigenvalue))
    omega = float(speed)
    J = np.zeros((2 * n + 2, 2 * n + 2))
    rhs = np.zeros(2 * n + 2)
    for _ in range(max_iter):
        lam = s + 1j * m * omega
        K, C = system.K(omega), system.C(omega)
        damp = C + omega * G1
        P = lam * lam * M + lam * damp + K
        a = (2.0 * lam * M + damp) @ q
        dK, dC = _speed_derivatives(system, omega)
        b = lam * (G1 @ q)
        if dK is not None:
            b = b + lam * (dC @ q) + dK @ q
        col = 1j * m * a + b
        r = P @ q
        J[:n, :n], J[:n, n:2 * n] = P.real, -P.imag
        J[n:2 * n, :n], J[n:2 * n, n:2 * n] = P.imag, P.real
        J[:n, 2 * n], J[n:2 * n, 2 * n] = a.real, a.imag
        J[:n, 2 * n + 1], J[n:2 * n, 2 * n + 1] = col.real, col.imag
        J[2 * n, :n], J[2 * n, n:2 * n] = c.real, c.imag
        J[2 * n + 1, :n], J[2 * n + 1, n:2 * n] = -c.imag, c.real
        J[2 * n:, 2 * n:] = 0.0
        norm = np.vdot(c, q) - 1.0
        rhs[:n], rhs[n:2 * n] = -r.real, -r.imag
        rhs[2 * n], rhs[2 * n + 1] = -norm.real, -norm.imag
        try:
            step = np.linalg.solve(J, rhs)
        except np.linalg.LinAlgError:
            return None
        q = q + step[:n] + 1j * step[n:2 * n]
        s += step[2 * n]
        omega += step[2 * n + 1]
        if not np.isfinite(omega) or not 0.0 <= omega <= MAX_SPEED:  # the speeds K(Omega) takes
            return None
        if (abs(step[2 * n + 1]) <= xtol * max(1.0, omega)
                and abs(step[2 * n]) <= xtol * max(1.0, abs(s) + m * omega)):
            return omega, complex(s + 1j * m * omega), q
    return None
