"""Timoshenko beam modes for the shaft's kappa' and r and the rotor's end conditions.

The bare shaft (no disks, no bearings, no spin) in ritzedu's dimensionless form,
T = 1/2 Int (v_t^2 + rho alpha_t^2), V = 1/2 Int (alpha'^2 + kappa' (v' - alpha)^2),
rho = r^2/4, vibrates in modes (V, A) e^{i omega t} with

  V' = A + Q/kappa',  A' = M,  Q' = -omega^2 V,  M' = -Q - rho omega^2 A,

Q the shear force and M the bending moment. Each end sets two of (V, A, Q, M)
to zero: free (Q, M), pinned (V, M), clamped (V, A), guided (A, Q). Solutions
e^{sx} have s^2 = u with u^2 + omega^2 (rho + 1/kappa') u + omega^2 (rho omega^2/kappa' - 1) = 0:
one root u_b < 0 always (a travelling wave) and one u_a > 0 below the cut-off
omega_c = sqrt(kappa'/rho), < 0 above it. With g = u + omega^2/kappa' the pair

  (V, A) = (C, g S)  and  (u S, g C),   C = cosh(sqrt(u) x), S = sinh(sqrt(u) x)/sqrt(u),

is entire in u (smooth through the cut-off); when sqrt(u_a) > 1 it is replaced by
the bounded exponentials e^{-sqrt(u) x} and e^{-sqrt(u)(1 - x)} (a change of basis
with positive determinant, so the frequency determinant keeps its sign). The
4 x 4 end-condition determinant, rows scaled to unit size, is bracketed on a
grid in sqrt(omega) and bisected; the mode is its null vector.

The family offers the modes below the cut-off only (all of the first, bending
spectrum there). Above it the second spectrum's displacement shapes repeat the
first's (exactly, for pinned ends), so V_k would no longer be independent, and
its roots come in near-coincident pairs that no grid can be trusted to
separate; asking for more terms than there are modes below the cut-off is a
:class:`~ritzedu.errors.BasisError` saying how many there are. Rigid-body
modes come first (translation V = 1, A = 0; rotation V = a + b x, A = 1). Like
``eb-modes``, when both ends hold the displacement the rotation series starts
with a low-order polynomial of nonzero mean (the A = 1 mode of a pinned-pinned
beam sits exactly at the cut-off with V = 0). Every function has unit L2 norm.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..errors import BasisError
from .base import Basis, BasisFamily, holds_displacement, holds_rotation
from .eb_modes import _mean_polynomial, bisect_roots, rigid_modes

__all__ = ["END_COMPONENTS", "timoshenko_frequencies", "TimoshenkoModes", "Timoshenko"]

#: state components (0 V, 1 A, 2 Q, 3 M) that vanish at each kind of end
END_COMPONENTS = {"free": (2, 3), "pinned": (0, 3), "clamped": (0, 1), "guided": (1, 2)}

#: shaft used when no rotor is given (the lee2002 example's)
DEFAULT_SHAFT = (2738.0, 0.02499)


def _roots_u(omega, kappa, rho):
    w2 = omega * omega
    disc = np.sqrt(w2 * w2 * (rho - 1.0 / kappa) ** 2 + 4.0 * w2)
    return 0.5 * (-w2 * (rho + 1.0 / kappa) + disc), 0.5 * (-w2 * (rho + 1.0 / kappa) - disc)


def _cs(u, x):
    """C = cosh(sqrt(u) x) and S = sinh(sqrt(u) x)/sqrt(u) (cos and sin/sqrt(-u) for u < 0): entire in u."""
    lam = np.sqrt(np.abs(u))
    lx = lam * x
    pos = u > 0
    safe = np.where(lam > 0, lam, 1.0)
    with np.errstate(over="ignore", invalid="ignore"):
        C = np.where(pos, np.cosh(np.where(pos, lx, 0.0)), np.cos(lx))
        S = np.where(pos, np.sinh(np.where(pos, lx, 0.0)), np.sin(lx)) / safe
    return C, np.where(lam > 0, S, x)


def _columns(omega, kappa, rho, x):
    """(V, V', A, A') of the four fundamental solutions at ``x``: shape ``(4, 4) + bcast``.

    Axis 0: quantity; axis 1: solution (pair a, pair b).
    """
    omega = np.asarray(omega, dtype=float)
    ua, ub = _roots_u(omega, kappa, rho)
    w2k = omega * omega / kappa
    cols = []
    for u in (ua, ub):
        g = u + w2k
        C, S = _cs(u, x)
        cols.append((C, u * S, g * S, g * C))            # (V, V', A, A')
        cols.append((u * S, u * C, g * C, g * u * S))
    # bounded exponentials for the evanescent pair when sqrt(u_a) > 1
    lam = np.sqrt(np.maximum(ua, 0.0))
    g = ua + w2k
    with np.errstate(over="ignore"):
        eg = np.exp(-lam * (1.0 - x))
        ed = np.exp(-lam * x)
    expo = [(lam * eg, ua * eg, g * eg, g * lam * eg), (-lam * ed, ua * ed, g * ed, -g * lam * ed)]
    use = lam > 1.0
    for j in range(2):
        cols[j] = tuple(np.where(use, e, c) for e, c in zip(expo[j], cols[j]))
    return np.array([[c[q] for c in cols] for q in range(4)]), use


def _end_rows(omega, kappa, rho, left, right):
    """End-condition matrices, shape ``omega.shape + (4, 4)``, each row scaled to unit max."""
    rows = []
    for end, x in ((left, 0.0), (right, 1.0)):
        (V, dV, A, dA), _ = _columns(omega, kappa, rho, x)
        state = (V, A, dV - A, dA)  # (V, A, Q/kappa', M)
        rows += [state[c] for c in END_COMPONENTS[end]]
    mat = np.moveaxis(np.array(rows), (0, 1), (-2, -1))
    return mat / np.max(np.abs(mat), axis=-1, keepdims=True)


def _determinant(omega, kappa, rho, left, right):
    return np.linalg.det(_end_rows(omega, kappa, rho, left, right))


def _scan_grid(top, kappa, rho, start=0.1):
    """Grid in beta = sqrt(omega) fine enough to separate neighbouring roots.

    Bending-type roots are about pi apart in beta; above the cut-off roots of the
    shear-type waves are pi min(sqrt(kappa'), 1/sqrt(rho)) apart in omega, i.e.
    that over 2 beta in beta. The step is a tenth of the smaller spacing.
    """
    c = 0.1 * np.pi * min(np.sqrt(kappa), 1.0 / np.sqrt(rho)) / 2.0
    knee = max(c / 0.1, start)
    uniform = np.arange(start, min(knee, top), 0.1)
    if top <= knee:
        return uniform
    count = int(np.ceil((top * top - knee * knee) / (2.0 * c))) + 1
    return np.concatenate([uniform, np.sqrt(knee * knee + 2.0 * c * np.arange(count))])


def timoshenko_frequencies(top, kappa, rho, left, right):
    """All roots omega > 0 of the frequency determinant with sqrt(omega) below ``top``, ascending."""
    beta = _scan_grid(top, kappa, rho)
    f = _determinant(beta ** 2, kappa, rho, left, right)
    i = np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)[0]
    # brackets are a few per cent wide: 48 halvings reach round-off
    return bisect_roots(lambda om: _determinant(om, kappa, rho, left, right),
                        beta[i] ** 2, beta[i + 1] ** 2, f[i], steps=48)


class TimoshenkoModes:
    """The modes of a bare Timoshenko shaft below its cut-off: enough for ``n`` functions per field."""

    def __init__(self, n, kappa, radius, left, right):
        self.kappa, self.rho = float(kappa), 0.25 * float(radius) ** 2
        self.left, self.right = left, right
        self.rigid = rigid_modes(left, right)
        self.cutoff = np.sqrt(self.kappa / self.rho)
        with_slope = sum(1 for _, b in self.rigid if b != 0.0)
        extra = int(holds_displacement(left) and holds_displacement(right))
        need = max(n - len(self.rigid), n - with_slope - extra, 0)
        roots = timoshenko_frequencies(np.sqrt(self.cutoff) * (1.0 - 1e-9), self.kappa, self.rho, left, right)
        if roots.size < need:
            raise BasisError(
                f"timoshenko: this shaft (kappa' = {kappa:g}, r = {radius:g}, {left}-{right}) has only "
                f"{roots.size + len(self.rigid)} modes below its shear cut-off omega_c = "
                f"sqrt(kappa'/(r^2/4)) = {self.cutoff:.4g}; above it the second spectrum repeats the "
                f"displacement shapes, so ask for at most {roots.size + min(len(self.rigid), with_slope + extra)}"
                " terms, or use legendre or piecewise-legendre")
        self.omegas = roots[:need]
        self.coef = self._null_vectors(self.omegas)
        self.quadrature_points = int(np.ceil(0.6 * self._wavenumber())) + 24
        from ..quadrature import gauss_legendre

        xq, wq = gauss_legendre(self.quadrature_points)
        V, _, A, _ = self._flexible(xq)
        self.norm_v = np.sqrt(wq @ V ** 2)
        self.norm_a = np.sqrt(wq @ A ** 2)

    def _wavenumber(self):
        if self.omegas.size == 0:
            return 0.0
        ua, ub = _roots_u(self.omegas[-1], self.kappa, self.rho)
        return float(np.sqrt(max(-ub, abs(ua))))

    def _null_vectors(self, omegas):
        if omegas.size == 0:
            return np.empty((0, 4))
        coef = np.linalg.svd(_end_rows(omegas, self.kappa, self.rho, self.left, self.right))[2][:, -1, :]
        big = np.argmax(np.abs(coef), axis=1)
        return coef * np.sign(coef[np.arange(coef.shape[0]), big])[:, None]

    def _fields(self, x, omegas, coef):
        x = np.asarray(x, dtype=float)[:, None]
        cols, _ = _columns(omegas[None, :], self.kappa, self.rho, x)
        # cols: (4 quantities, 4 solutions, m, k) -> combine solutions with coef (k, 4)
        return tuple(np.einsum("smk,ks->mk", cols[q], coef) for q in range(4))

    def _flexible(self, x):
        return self._fields(x, self.omegas, self.coef)

    def evaluate(self, x, field, n):
        """``n`` functions of ``field`` at ``x``: ``(values, slopes)``, each ``(m, n)``."""
        x = np.asarray(x, dtype=float)
        V, dV, A, dA = self._flexible(x)
        if field == "displacement":
            cols = [(a + b * x, np.full_like(x, b)) for a, b in self.rigid]
            values = np.column_stack([c[0] for c in cols] + [V / self.norm_v])
            slopes = np.column_stack([c[1] for c in cols] + [dV / self.norm_v])
            return values[:, :n], slopes[:, :n]
        cols = [(np.ones_like(x), np.zeros_like(x)) for a, b in self.rigid if b != 0.0]
        if holds_displacement(self.left) and holds_displacement(self.right):
            cols.insert(0, _mean_polynomial(holds_rotation(self.left), holds_rotation(self.right))(x))
        values = np.column_stack([c[0] for c in cols] + [A / self.norm_a])
        slopes = np.column_stack([c[1] for c in cols] + [dA / self.norm_a])
        return values[:, :n], slopes[:, :n]


@lru_cache(maxsize=64)
def _modes(n, kappa, radius, left, right):
    return TimoshenkoModes(n, kappa, radius, left, right)


def _shaft(rotor):
    if rotor is None:
        return DEFAULT_SHAFT
    return float(rotor.shaft.kappa_prime), float(rotor.shaft.radius)


class Timoshenko(BasisFamily):
    """Free-vibration modes of the rotor's bare Timoshenko shaft, paired (V_k, A_k)."""

    name = "timoshenko"
    description = "Timoshenko beam modes for the shaft's kappa' and r and the rotor's end conditions"
    max_terms = 60
    hierarchical = True
    any_end_conditions = True

    def _basis(self, modes, n, field):
        def evaluate(x):
            return modes.evaluate(x, field, n)

        label = f"{self.name} ({field}, {modes.left}-{modes.right}, N={n})"
        return Basis(n, evaluate, modes.quadrature_points, (), label,
                     {"frequencies": modes.omegas, "cutoff": modes.cutoff})

    def functions(self, n, field, left, right, rotor=None):
        return self._basis(_modes(n, *_shaft(rotor), left, right), n, field)

    def build_plane(self, n_disp, n_rot, left, right, rotor=None):
        """Displacement and rotation parts of the same modes (V_k and A_k), sizes may differ."""
        self.check_request(n_disp, "displacement", left, right)
        self.check_request(n_rot, "rotation", left, right)
        modes = _modes(max(int(n_disp), int(n_rot)), *_shaft(rotor), left, right)
        return self._basis(modes, int(n_disp), "displacement"), self._basis(modes, int(n_rot), "rotation")
