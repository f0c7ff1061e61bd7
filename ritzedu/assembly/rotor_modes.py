"""The rotor's own modes: the modes of the actual shaft with its disks, plus static corrections.

The paper's basis is the free-free Euler-Bernoulli beam; this family generalises it to the
modes of the rotor itself. It is a basis family (registered as ``rotor-modes`` in
``ritzedu.bases``) that lives in the assembly layer because it is built by assembling: the
basis layer must not depend on the assembly (tests/test_import_cycles.py). For each plane (y: v, alpha; z: w, beta) and that plane's end
supports (free, pinned, clamped, guided), a *fine model* of the non-rotating, undamped rotor
is assembled once, ``assemble(fine_rotor, "piecewise-legendre", N_fine)``: the shaft (uniform
or stepped: the piecewise family puts element boundaries at the section changes, the disks
and the bearings, and the assembly integrates EI(x) and the rest) with its disks, the
bearings replaced by their speed-0 direct stiffness (below) at the same stations, which stay
element boundaries. Its y-plane blocks give the eigenproblem

  (K_shaft + K_b) c = omega^2 M c,        c = [c_v; c_alpha],

whose eigenvectors are the rotor's modes, pairs (psi_j, phi_j) = (P_v c_v, P_alpha c_alpha) with P
the fine piecewise-Legendre functions; a function is evaluated as the fine basis at x times a
coefficient matrix (one matrix product, no loop over points). The two planes of an
isotropic shaft with disks are alike, so the plane enters only through its end conditions.

As supported, by default: K_b adds each bearing's (and seal's) direct stiffness at speed 0,
(k_yy + k_zz)/2 (``build_plane`` is not told its plane; a bearing with no usable stiffness at
rest counts as 0), and M a seal's constant added mass, (m_yy + m_zz)/2.
``RotorModes(condition="free-free")`` leaves K_b out, so the basis depends
only on the shaft, the disks, the bearing stations and the ends, and a study that varies
bearing coefficients reuses one fine model (as supported, each new set of coefficients builds
its own, about 0.1 s for lee2002). Measured on lee2002, crosscoupled, a thick shaft
(r = 0.1, stiff bearings k = 1000 at 0.1 and 0.9, a gyroscopic disk at 0.3) and a shaft with 19
light disks on two end bearings, and the stepped, tapered, sleeved SI rig of tests/test_sections.py
(stiff bearings at the ends; tests/test_rotor_modes.py; "lost": a critical speed missing),
largest relative error of the critical speeds below 50 (the rig: below 60):

  N                         6       8       10      12      14      16
  lee2002       supported   9.0e-2  9.9e-6  1.9e-6  3.1e-9  2.2e-11 5.7e-12
                free-free   1.2e-2  1.4e-5  3.0e-7  1.3e-8  1.6e-9  2.4e-10
  crosscoupled  supported   1.3e-2  2.7e-6  8.8e-8  6.4e-8  1.6e-9  9.4e-12
                free-free   6.7e-3  1.6e-5  1.0e-7  4.4e-8  4.5e-9  2.2e-10
  thick shaft   supported   1.4e-2  3.2e-4  2.6e-6  7.4e-8  2.1e-9  4.1e-10
                free-free   5.3e-2  6.3e-4  6.7e-6  1.2e-6  4.7e-7  2.3e-7
  19 light disks supported   lost    9.4e-4  6.5e-6  8.4e-7  1.6e-7  4.5e-8
                free-free   lost    1.8e-4  3.4e-5  1.1e-6  4.0e-7  9.1e-8
  stepped rig   supported   lost    2.4e-7  2.2e-8  1.5e-10 -       1.4e-11
                free-free   1.6e-3  4.6e-4  6.1e-6  3.5e-6  -       1.9e-8

References: piecewise-legendre at N = 24 to 50, converged to 1e-10 or better. Both are far
ahead of the global families (free-free-eb: 2.7e-2 at N = 10) and of piecewise-legendre itself
(1e-5 at N = 14 on lee2002, 1.7e-4 at N = 20 on the thick shaft). From N = 12 on the supported
modes are ahead, most where the bearings are stiff (500 times on the thick shaft at N = 16, 2e4
times on the rig at N = 12; crosscoupled, on soft bearings, is even at N = 12 and 20 times ahead
at N = 16), because the bearings' effect is in the modes and not only in their corrections;
below N = 10 neither condition is uniformly better. And ``--estimate`` stays honest with them: at N = 10 to 20 the estimate was
2.4 to 180 times the true error at the least, where the free-free basis's slower tail on the
thick shaft was underestimated once (0.77 times at N = 12). Hence the default.

Static corrections (attachment functions): the static deflections a = (K + s M)^-1 f under the
loads the non-rotating model lacks. (1) A unit force (v equation) at every bearing station
(seals are bearings at stations too): the bearings' damping, cross-coupling and change with
speed. (2) The gyroscopic moment of each mode, Bbar c_alpha (the polar inertia of shaft and disks
times the mode's rotation; G1's alpha-beta block is -Bbar) in the alpha equation: the spin
couples the planes through it. Without (2) lee2002 is 5e-5 off at N = 10; with one unit moment
per disk instead, a shaft with 19 light disks loses critical speeds up to N = 10 and is 6e-2
off at N = 12 (its corrections crowd out the modes), with (2) 8e-7.
A free-free rotor has rigid-body freedom, so K may be singular; the stiffness is shifted by
s M, s = SHIFT = 1 (omega^2 in units of 1/tau^2), far below the first flexible frequency of a
shaft not dominated by its disks (lee2002 free-free: 16.6^2 = 274). The shifted attachment is
the response at the imaginary frequency omega^2 = -s, so it keeps the rigid-body part of the
static response (inertia relief would project it out), and the first functions alone describe
a rotor bouncing on its bearings: a mode of the supported rotor at frequency omega is exactly a
combination of (K - omega^2 M)^-1 f_b, which a small shift approaches. A load an end holds (a
force at a pinned end) does nothing; its correction is zero and is dropped.

Order and orthonormalisation (hierarchical): the candidates are the force corrections at the
*strong* stations (by station), then the modes by frequency two at a time, each pair followed by
its two gyroscopic corrections, with the force corrections at the *weak* stations after the first
WEAK_AFTER = 4 pairs. A station is strong when its largest stiffness coefficient |k_ij| (at rest,
or anywhere in a tabulated model's speeds) is at least STRONG = 0.1 of the strongest station's;
on a rotor whose stations are all alike (two bearings: every rotor above) all are strong and the
order is the bearing corrections, then the modes. A weak support (a seal 100 times softer than
the bearings) changes the low modes little, so its correction is worth a function only once the
modes that the lowest whirl frequencies need are in. Measured on ROSS's compressor (2 bearings,
12 seals, the strongest of which, the balance piston at k = 518, counts as strong with the
bearings; largest relative error of the two critical speeds below 1500 rad/s and of the first 8
whirl frequencies at 0 and 1500 rad/s, against piecewise-legendre at N = 200,
benchmarks/bench_ross.py):

  N                          12      16      20      24      30      36
  every station first        3.8     1.1e-1  2.5e-3  -       2.6e-6  -
  strong first, weak after   4.1e-3  1.6e-4  9.4e-6  7.4e-6  2.6e-6  6.9e-7

(every station first: 14 corrections before the first mode, so N = 12 holds no mode at all.) Each field takes its part of the candidates in that fixed order and
orthonormalises them by Gram-Schmidt (classical, twice, for round-off) in the fine model's
mass of that field (M_vv with the disk masses, M_alpha_alpha with the disks' transverse inertia),
so the reduced inertia matrix of the shaft and disks is the identity. A candidate whose part in
the field is dependent on those already kept (residual below DEPENDENT = 1e-7 of its mass
norm) is dropped: the rotation part of a rigid translation is zero, the two rigid-body modes
of a free-free rotor carry one rotation between them, a held end's correction vanishes. The
order never depends on the size asked for, so the size-n series is the first n functions of
every larger one, and each field has exactly n functions (``Basis.info["sources"]`` names the
candidate behind each).

N_fine: elements no longer than H_MAX = 0.25 (zero-stiffness stations between the rotor's
stations), and a degree p rising in steps of two from the lowest that gives MAX_TERMS +
stations + 2 functions per field (at least P_START = 8), until the lowest CHECK_MODES = 12
frequencies (the flexible ones) of consecutive degrees agree to FINE_TOL = 1e-10 relative
(solved as M c = mu (K + s M) c, so that the low modes are accurate relative to themselves;
short elements keep the degree, and the round-off that grows with it, low; lee2002 reaches
1e-12); ``Basis.info`` reports ``n_fine``, ``degree``, ``elements`` and the change
reached (``fine_change``). lee2002: 4 elements, p = 15, N_fine = 61 per field. The fine model
is cached per (shaft, disks, stations, end conditions, bearing stiffnesses); the family
converges to it as n grows and can be no more accurate than it.

Quadrature: the functions are piecewise polynomials of the fine model's degree with
breakpoints at its element boundaries; both are declared (``breakpoints``,
``quadrature_points`` = the fine basis's degree + 1), so the assembler integrates every product
exactly.

The increments fall faster than any power seen over a few sizes, so the family declares
``convergence = "geometric"`` (``ritzedu.convergence.tail``); a series of 8 terms or fewer
is reported unresolved by ``--estimate``, as for every family.
"""

from __future__ import annotations

from dataclasses import replace
from functools import lru_cache

import numpy as np

from ..errors import BasisError
from ..bases import Basis, BasisFamily

__all__ = ["SHIFT", "STRONG", "WEAK_AFTER", "DEPENDENT", "FINE_TOL", "CHECK_MODES", "CONDITIONS", "FineModel", "fine_model", "RotorModes"]

#: shift s of the attachment stiffness K_shaft + s M (omega^2 units; s > 0 makes it definite)
SHIFT = 1.0
#: a station is strong when its largest stiffness is at least this fraction of the strongest's
STRONG = 0.1
#: the weak stations' force corrections follow this many pairs of modes
WEAK_AFTER = 4
#: a candidate is dropped from a field when its residual is below this fraction of its mass norm
DEPENDENT = 1e-7
#: relative change of the lowest CHECK_MODES frequencies that accepts the fine model's degree
FINE_TOL = 1e-10
CHECK_MODES = 12
#: degrees of the fine piecewise-Legendre model tried (in steps of two), longest element
P_START, P_MAX, H_MAX = 8, 30, 0.25
#: how the fine model treats the bearings
CONDITIONS = ("as-supported", "free-free")
#: size limit of the family (the fine model always holds more functions than this per field)
MAX_TERMS = 40

#: shaft used when no rotor is given (the lee2002 example's)
DEFAULT_SHAFT = (2738.0, 0.02499)


def _fine_sizes(elements, need):
    """``(degree, N_fine)`` pairs of the degree ladder: vertex hats plus bubbles to that degree,
    starting at the lowest degree that gives ``need`` functions (at least P_START), and no
    larger than the piecewise family delivers."""
    from ..bases.piecewise_legendre import PiecewiseLegendre

    top = PiecewiseLegendre.max_terms
    first = max(P_START, -(-(need - elements - 1) // elements) + 1)
    sizes = [(p, elements + 1 + elements * (p - 1)) for p in range(first, max(P_MAX, first + 12) + 1, 2)]
    sizes = [(p, n) for p, n in sizes if n <= top]
    if not sizes:
        raise BasisError(f"rotor-modes: this rotor's {elements} elements between its stations need a fine model of "
                         f"more than the {top} functions piecewise-legendre delivers; use piecewise-legendre itself")
    return sizes


class FineModel:
    """The fine piecewise-Legendre model of one plane and its orthonormalised candidates.

    ``shaft``, ``disks``, ``stations`` (of the bearings), ``left``, ``right``, ``supported``
    (a tuple of (x, k, m): direct stiffness and added mass at rest for "as-supported", empty for
    free-free) and ``strong`` (per station, whether its correction comes before the modes; all
    by default) identify it.
    ``omega2`` are its eigenvalues omega^2 (ascending; the rigid-body ones zero to round-off),
    ``functions[field]`` the fine coefficients of the field's first MAX_TERMS functions
    (columns, M-orthonormal) and ``sources[field]`` the candidate behind each.
    """

    def __init__(self, shaft, disks, stations, left, right, supported=(), strong=None):
        from ..model import Bearing, Rotor, Supports
        from ..bases.piecewise_legendre import element_vertices

        self.stations = tuple(stations)
        self.strong = tuple(bool(s) for s in strong) if strong is not None else (True,) * len(self.stations)
        self.left, self.right = left, right
        rotor = Rotor(shaft, disks=disks, bearings=tuple(Bearing(x, "linear", {}) for x in self.stations),
                      supports=Supports(left, right), name="rotor-modes fine model")
        # elements no longer than H_MAX (zero-stiffness stations between): a lower degree reaches
        # the same accuracy, and the eigenproblem's round-off grows with the degree
        vertices = element_vertices(rotor)
        cuts = [a + (b - a) * k / m for a, b in zip(vertices[:-1], vertices[1:])
                for m in [int(np.ceil((b - a) / H_MAX - 1e-9))] for k in range(1, m)]
        rotor = rotor.replace(bearings=rotor.bearings + tuple(Bearing(x, "linear", {}) for x in cuts))
        self.elements = element_vertices(rotor).size - 1
        need = MAX_TERMS + len(self.stations) + 2
        previous, change = None, np.inf
        for p, n_fine in _fine_sizes(self.elements, need):
            model = self._solve(rotor, n_fine, supported)
            w2 = model[0][:CHECK_MODES]
            if previous is not None:
                # rigid-body modes (omega^2 below the shift) are zero to round-off: not compared
                flexible = w2 > SHIFT
                change = float(np.max(np.abs(w2 - previous)[flexible] / w2[flexible], initial=0.0))
                if change <= FINE_TOL:
                    break
            previous = w2
        self.degree, self.n_fine, self.change = p, n_fine, change
        self.omega2, self.candidates, self.names, self.bases, self.mass = model
        self.functions = {}
        self.sources = {}
        for field in ("displacement", "rotation"):
            self.functions[field], self.sources[field] = self._orthonormal(field)

    def _solve(self, rotor, n_fine, supported):
        """Eigenvalues omega^2 and the candidates (columns over [c_v; c_alpha]) in their order, with names."""
        from scipy.linalg import cho_factor, cho_solve, eigh

        from .assemble import assemble

        system = assemble(rotor, "piecewise-legendre", n_fine)
        if getattr(system, "shear", None) is not None:  # a ShearRigidSystem: alpha shares v's coordinates
            from ..errors import BasisError

            raise BasisError("basis family 'rotor-modes' builds on the Timoshenko form, which a shaft this stiff in "
                             f"shear (kappa' >= {system.shear['kappa_min']:.3g}) cannot carry; use basis "
                             "'piecewise-legendre' or 'legendre' (both have a shear-rigid form)")
        v, a, b = system.slices["v"], system.slices["alpha"], system.slices["beta"]
        plane = np.r_[np.arange(v.start, v.stop), np.arange(a.start, a.stop)]
        M = system.M[np.ix_(plane, plane)]
        K = np.array(system.K_shaft[np.ix_(plane, plane)])
        nv = v.stop - v.start
        bases = {"displacement": system.bases["v"], "rotation": system.bases["alpha"]}
        M = np.array(M)
        for x, k, m in supported:
            f = bases["displacement"].values(np.array([x]))[0]
            K[:nv, :nv] += k * np.outer(f, f)
            M[:nv, :nv] += m * np.outer(f, f)
        shifted = K + SHIFT * M
        # M c = mu (K + s M) c, mu = 1/(omega^2 + s): the low modes are the largest mu, so they are
        # accurate relative to themselves (eigh's error is eps * mu_max), not to the largest omega^2
        mu, modes = eigh(M, shifted)
        mu, modes = mu[::-1], modes[:, ::-1]
        # unit loads: a force (v equation) at each bearing station; the gyroscopic moment of each
        # mode, polar inertia (shaft and disks: G1's alpha-beta block is -Bbar) times its rotation
        loads = np.zeros((plane.size, len(self.stations) + modes.shape[1]))
        if self.stations:
            loads[:nv, :len(self.stations)] = bases["displacement"].values(np.array(self.stations)).T
        loads[nv:, len(self.stations):] = -system.G1[a, b] @ modes[nv:]
        static = cho_solve(cho_factor(shifted), loads)
        forces, gyroscopic = static[:, :len(self.stations)], static[:, len(self.stations):]
        strong = [i for i, s in enumerate(self.strong) if s]
        weak = [i for i, s in enumerate(self.strong) if not s]
        columns = [forces[:, strong]]
        names = [f"force at x={self.stations[i]:g}" for i in strong]
        for j in range(0, modes.shape[1], 2):  # modes two at a time, then their gyroscopic corrections
            if j == 2 * WEAK_AFTER and weak:
                columns.append(forces[:, weak])
                names += [f"force at x={self.stations[i]:g} (weak station)" for i in weak]
            pair = range(j, min(j + 2, modes.shape[1]))
            columns += [modes[:, pair], gyroscopic[:, pair]]
            names += [f"mode {k + 1}" for k in pair] + [f"gyroscopic correction of mode {k + 1}" for k in pair]
        mass = {"displacement": M[:nv, :nv], "rotation": M[nv:, nv:]}
        return 1.0 / mu - SHIFT, np.hstack(columns), names, bases, mass

    def _orthonormal(self, field):
        """Coefficients of the field's first MAX_TERMS functions (columns) and where each came from."""
        nv = self.mass["displacement"].shape[0]
        part = slice(0, nv) if field == "displacement" else slice(nv, None)
        M = self.mass[field]
        kept, sources = [], []
        Q = np.zeros((M.shape[0], 0))
        for c, name in zip(self.candidates[part].T, self.names):
            size = np.sqrt(max(c @ M @ c, 0.0))
            if size == 0.0:
                continue
            r = c / size
            for _ in range(2):  # classical Gram-Schmidt, repeated: orthogonal to round-off
                r = r - Q @ (Q.T @ (M @ r))
            norm = np.sqrt(max(r @ M @ r, 0.0))
            if norm <= DEPENDENT:
                continue
            kept.append(r / norm)
            sources.append(name)
            Q = np.column_stack(kept)
            if len(kept) == MAX_TERMS:
                break
        return Q, tuple(sources)

    def _fine_values(self, field, x):
        """The fine functions and slopes at ``x``, remembered for the last few point sets (every
        size, both planes and the quadrature of each assembly ask for the same points)."""
        x = np.asarray(x, dtype=float)
        memo = self.__dict__.setdefault("_memo", {})
        key = (field, x.shape, x.tobytes())
        if key not in memo:
            if len(memo) >= 64:  # the quadrature points and each station and disk of a few rotors
                memo.pop(next(iter(memo)))
            memo[key] = tuple(np.asarray(a) for a in self.bases[field].function(x))
        return memo[key]

    def basis(self, field, n, label):
        coef = np.ascontiguousarray(self.functions[field][:, :n])
        if coef.shape[1] < n:  # cannot happen with N_fine >= MAX_TERMS + stations + 2; kept as a guard
            raise BasisError(f"rotor-modes: only {coef.shape[1]} independent {field} functions for this rotor; "
                             f"ask for at most {coef.shape[1]} terms")
        fine = self.bases[field]

        def evaluate(x):
            values, slopes = self._fine_values(field, x)
            return values @ coef, slopes @ coef

        info = {"n_fine": self.n_fine, "degree": self.degree, "elements": self.elements,
                "fine_change": self.change, "shift": SHIFT, "frequencies": np.sqrt(np.abs(self.omega2[:n])),
                "sources": self.sources[field][:n]}
        return Basis(n, evaluate, fine.quadrature_points, fine.breakpoints, label, info)


@lru_cache(maxsize=64)
def fine_model(shaft, disks, stations, left, right, supported=(), strong=None) -> FineModel:
    """The cached :class:`FineModel` of one plane (arguments are hashable model parts)."""
    return FineModel(shaft, disks, stations, left, right, supported, strong)


def _stations(rotor):
    """Sorted distinct bearing stations (seals included: ``rotor.bearings`` holds both roles)."""
    return tuple(sorted({float(b.x) for b in rotor.bearings}))


def _strong_stations(rotor, stations):
    """Per station (sorted, as :func:`_stations`): is its largest |k_ij| at least STRONG times the
    strongest station's? Coefficients at rest and at a tabulated model's speeds; a model that
    fails there counts as 0 (weak), unless every station does (then all are strong)."""
    strength = dict.fromkeys(stations, 0.0)
    for i, b in enumerate(rotor.bearings):
        model = b.model_instance(f"bearings[{i}]")
        speeds = {0.0, *np.ravel(np.asarray(getattr(model, "params", {}).get("speeds", ()) or (), dtype=float))}
        for speed in speeds:
            try:
                k = float(np.max(np.abs(np.asarray(model.coefficients(float(speed))[0], dtype=float))))
            except Exception:  # noqa: BLE001 - a model undefined there gives no strength
                continue
            if np.isfinite(k):
                strength[float(b.x)] = max(strength[float(b.x)], k)
    top = max(strength.values(), default=0.0)
    return tuple(top == 0.0 or strength[x] >= STRONG * top for x in stations)


def _supported_stiffness(rotor):
    """(x, (k_yy + k_zz)/2, (m_yy + m_zz)/2) at speed 0 per bearing or seal, for "as-supported".

    A bearing without a usable stiffness at rest (a model that is undefined there, a
    negative or non-finite value) counts as 0: free-free at that station, which its force
    correction still serves. A constant added mass (a seal's) is added to M likewise.
    """
    out = []
    for i, b in enumerate(rotor.bearings):
        model = b.model_instance(f"bearings[{i}]")
        try:
            K = np.asarray(model.coefficients(0.0)[0], dtype=float)
            k = 0.5 * float(K[0, 0] + K[1, 1])
        except Exception:  # noqa: BLE001 - any model failure at rest falls back to no stiffness
            k = 0.0
        try:
            m = model.constant_mass() if model.has_mass else None
            m = 0.0 if m is None else 0.5 * float(np.trace(np.asarray(m, dtype=float)))
        except Exception:  # noqa: BLE001 - a mass varying with speed: the assembly names it
            m = 0.0
        out.append((float(b.x), k if np.isfinite(k) and k > 0.0 else 0.0, m if np.isfinite(m) and m > 0.0 else 0.0))
    return tuple(out)


class RotorModes(BasisFamily):
    """Modes of the rotor's own shaft and disks (as supported, or free-free), with static corrections."""

    name = "rotor-modes"
    description = "the rotor's own modes (shaft, disks, bearings at rest) plus static corrections"
    max_terms = MAX_TERMS
    hierarchical = True
    convergence = "geometric"
    any_end_conditions = True

    def __init__(self, condition: str = "as-supported"):
        if condition not in CONDITIONS:
            raise BasisError(f"rotor-modes: condition = {condition!r}: expected one of {', '.join(CONDITIONS)}")
        self.condition = condition

    def _model(self, left, right, rotor):
        from ..model import Shaft

        if rotor is None:
            return fine_model(Shaft(*DEFAULT_SHAFT), (), (), left, right)
        supported = _supported_stiffness(rotor) if self.condition == "as-supported" else ()
        # the shaft's dissipation does not enter K_shaft or M: one fine model for every damping
        shaft = rotor.shaft
        if shaft.external_damping or shaft.internal_damping:
            shaft = replace(shaft, external_damping=0.0, internal_damping=0.0)
        stations = _stations(rotor)
        return fine_model(shaft, tuple(rotor.disks), stations, left, right, supported,
                          _strong_stations(rotor, stations))

    def _basis(self, model, n, field):
        label = f"{self.name} ({field}, {model.left}-{model.right}, N={n}, N_fine={model.n_fine})"
        return model.basis(field, n, label)

    def functions(self, n, field, left, right, rotor=None):
        return self._basis(self._model(left, right, rotor), n, field)

    def build_plane(self, n_disp, n_rot, left, right, rotor=None):
        """Displacement and rotation functions from the same fine model (one eigenproblem per plane)."""
        self.check_request(n_disp, "displacement", left, right)
        self.check_request(n_rot, "rotation", left, right)
        model = self._model(left, right, rotor)
        return self._basis(model, int(n_disp), "displacement"), self._basis(model, int(n_rot), "rotation")
