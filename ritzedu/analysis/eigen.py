"""Left and right eigenproblems of the state-space form (theory: docs/theory/state_space.md, Eqs. 23-29).

With X = [q; q_t], S X_t - R X = F (Eq. 24), the right and left problems are
R Phi_j = lambda_j S Phi_j and R^T PhiL_j = lambda_j S^T PhiL_j (Eq. 27). Both
state-space forms (the paper's S = [[-K, 0], [0, M]], or S = diag(I, M) for a
rotor with rigid-body freedom) share A = S^{-1} R, so the right eigenvectors
come from one call of ``numpy.linalg.eig(A)`` and the left ones from the
inverse of the right eigenvector matrix, PhiL = S^{-T} Phi^{-T}, which is
bi-orthonormal by construction (Eq. 28): PhiL^T S Phi = I, PhiL^T R Phi = Lambda.

Normalisation: each right eigenvector's displacement part q has unit modal
mass, q^H M q = 1, and its largest component is real and positive.

Reported quantities (Eq. 29): whirl frequency Im(lambda) (dimensionless, in
units of 1/tau), log decrement delta = -2 pi Re(lambda)/|Im(lambda)|, damping
ratio zeta = -Re(lambda)/|lambda|. Re(lambda) > 0 is an instability.
"""

from __future__ import annotations

import numpy as np

from ..units import damping_text, si_scales, speed_text, stiffness_text

from ..errors import AnalysisError
from .whirl import WHIRL_THRESHOLD, classify, whirl_ratio

__all__ = ["eigensolve", "half_spectrum", "log_decrement", "damping_ratio", "mode_whirl_ratio",
           "eigenvalues", "roundoff_bound", "conservative", "eigenvalue_conditions",
           "real_part_roundoff", "rigid_body_mask", "check_trust", "restrained", "rayleigh_eigenvalues", "TRUST_LIMIT", "RIGID_STRAIN_FRACTION"]

#: a cluster of repeated eigenvalues whose unit eigenvectors have a smallest singular value below
#: this is (nearly) defective: its eigenvalue condition number is at least ~1/(sqrt(2) DEFECT_ANGLE)
DEFECT_ANGLE = 1e-4
#: largest estimated relative round-off of the lowest mode that is trusted (see check_trust)
TRUST_LIMIT = 1e-2


def roundoff_bound(lam, system=None, speed=0.0):
    """The round-off of computed eigenvalues: ``2n eps max(max|lambda|, |B|)`` for the 2n
    eigenvalues ``lam``, B the matrix handed to the solver (with ``system``; else |B| = max|lambda|).

    The solver works on a matrix similar to A whose undamped part is skew-symmetric
    (:meth:`~ritzedu.assembly.RitzSystem.eigen_matrix`), so |B| ~ max|lambda| and each
    eigenvalue is computed with an error of order eps max|lambda|; the factor 2n (the state
    dimension) covers the accumulation over the QR sweeps. When that scaling is not available
    (rigid-body freedom, a K that is positive only to round-off) B is A itself, with
    |A| ~ max|lambda|^2, and the bound is correspondingly larger. A real part below this bound
    is zero within round-off.
    """
    lam = np.asarray(lam)
    scale = float(np.abs(lam).max(initial=0.0))
    if system is not None:  # max(|B|_1, |B|_inf) >= |B|_2, without an SVD
        with np.errstate(all="ignore"):
            B = np.abs(system.eigen_matrix(speed)[0])
        scale = max(scale, float(B.sum(axis=0).max()), float(B.sum(axis=1).max()))
    return lam.size * np.finfo(float).eps * scale


def conservative(system, speed=0.0) -> bool:
    """True when the rotor is conservative at ``speed``: no damping (C(speed) = 0 exactly: bearing
    and shaft damping, internal or external), no circulatory stiffness (K(speed) symmetric exactly)
    and K positive semi-definite within round-off (2n eps max|eig K|). Gyroscopic coupling (the
    skew Omega G) is conservative. Then every eigenvalue of M q'' + Omega G q' + K q = 0 is exactly
    imaginary (Thomson-Tait: the energy q_t^T M q_t + q^T K q is conserved and positive), so its log
    decrement is exactly zero; an indefinite K (a negative stiffness) can diverge and is not
    included (theory: docs/theory/stability.md, "Round-off and neutral modes")."""
    C, K = system.C(speed), system.K(speed)
    if np.any(C) or not np.array_equal(K, K.T):
        return False
    with np.errstate(all="ignore"):
        w = np.linalg.eigvalsh(K)
    return bool(np.all(np.isfinite(w)) and w.min() >= -2 * K.shape[0] * np.finfo(float).eps * np.abs(w).max())


def _exact_imaginary(system, speed, lam):
    """``lam`` with its real parts set to exactly zero when the system is :func:`conservative`."""
    return 1j * lam.imag if conservative(system, speed) else lam


def eigenvalue_conditions(vl, vr):
    """Condition numbers ``(k,)`` of the eigenvalues of a matrix from its left and right
    eigenvectors (columns): ||y_j|| ||x_j|| / |y_j^H x_j| >= 1 (1 for a normal matrix). A
    perturbation of the matrix by E moves lambda_j by at most about cond_j ||E||."""
    with np.errstate(all="ignore"):
        dots = np.abs(np.sum(vl.conj() * vr, axis=0))
        c = np.linalg.norm(vl, axis=0) * np.linalg.norm(vr, axis=0) / dots
    return np.where(np.isfinite(c), c, np.inf)


def _balanced_conditions(B, vl, vr):
    """Eigenvalue condition numbers of B after the diagonal balancing LAPACK's ``geev`` applies
    (B~ = D^-1 B D: right vectors D^-1 x, left vectors D y), the matrix whose backward error
    :func:`real_part_roundoff` uses."""
    from scipy.linalg import matrix_balance

    with np.errstate(all="ignore"):
        _, (scale, _perm) = matrix_balance(B, permute=False, separate=True)
    return eigenvalue_conditions(vl * scale[:, None], vr / scale[:, None])


def real_part_roundoff(system, speed, lam, cond):
    """Round-off bounds ``(k,)`` on Re(lambda_j) for eigenvalues with condition numbers ``cond``
    (:func:`eigensolve` with ``condition=True``; ``lam`` the full 2n set): the backward error of
    the solver, 2n eps |B~| (B~ the balanced matrix it works on, :func:`_solver_error`), times
    cond_j, since a perturbation E moves lambda_j by at most about cond_j ||E||. 0 for a
    :func:`conservative` system, whose eigenvalues are exactly imaginary. A real part below its
    bound is zero within round-off (theory: docs/theory/stability.md)."""
    if conservative(system, speed):
        return np.zeros(np.shape(cond))
    return _solver_error(system, speed, lam) * np.asarray(cond)


def log_decrement(lam):
    """delta = -2 pi Re(lambda)/|Im(lambda)| (Eq. 29); inf for a non-oscillating mode."""
    lam = np.asarray(lam)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.abs(lam.imag) > 0, -2.0 * np.pi * lam.real / np.abs(lam.imag), np.inf) + 0.0  # no -0


def damping_ratio(lam):
    """zeta = -Re(lambda)/|lambda|; 0 for lambda = 0."""
    lam = np.asarray(lam)
    mag = np.abs(lam)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(mag > 0, -lam.real / np.where(mag > 0, mag, 1.0), 0.0) + 0.0  # no -0


class EigenvalueQuantities:
    """Eq. 29 quantities of an object's ``eigenvalues`` array (any shape), as properties."""

    @property
    def frequencies(self):
        """Whirl frequencies Im(lambda), units of 1/tau."""
        return self.eigenvalues.imag

    @property
    def log_decrements(self):
        """Logarithmic decrements -2 pi Re(lambda)/abs(Im(lambda)) (the paper's Eq. 29; inf where
        Im(lambda) = 0: a mode that does not oscillate)."""
        return log_decrement(self.eigenvalues)

    @property
    def damping_ratios(self):
        """Damping ratios zeta = -Re(lambda)/abs(lambda) (dimensionless; > 0 decays)."""
        return damping_ratio(self.eigenvalues)


def half_spectrum(eigenvalues):
    """Indices of one eigenvalue per conjugate pair, ordered by increasing frequency.

    The n eigenvalues with the largest imaginary parts are kept (an overdamped
    pair shows as real eigenvalues; the larger one of each is kept), then
    sorted by Im(lambda), ties by Re(lambda) descending.
    """
    lam = np.asarray(eigenvalues)
    n = lam.size // 2
    scale = max(np.abs(lam).max(), 1.0)
    im = np.where(np.abs(lam.imag) <= 1e-12 * scale, 0.0, lam.imag)
    top = np.lexsort((-lam.real, -im))[:n]
    return top[np.lexsort((-lam.real[top], im[top]))]


def real_matmul(A, Z):
    """``A @ Z`` for real ``A`` and complex ``Z`` through two real BLAS products
    (numpy's mixed real-complex matmul does not use BLAS and is far slower)."""
    return A @ Z.real + 1j * (A @ Z.imag)


def _normalise(system, vectors):
    """Scale state vectors so q^H M q = 1 and the largest |q_k| is real positive."""
    n = system.n
    q = vectors[:n]
    mass = np.sum(q.conj() * real_matmul(system.M, q), axis=0).real
    mass = np.where(mass > 0, mass, 1.0)
    k = np.argmax(np.abs(q), axis=0)
    phase = q[k, np.arange(q.shape[1])]
    phase = np.where(np.abs(phase) > 0, phase / np.abs(phase), 1.0)
    return vectors / (np.sqrt(mass) * phase)[None, :]


def _check_finite(system, speed, B):
    """Raise AnalysisError naming what is not finite, before LAPACK sees it."""
    if not np.all(np.isfinite(B)):
        system.require_finite(speed, force=True)


def check_trust(system, speed, lam, vectors, limit=TRUST_LIMIT):
    """Raise AnalysisError when round-off swamps the lowest modes (stiffness or damping scale).

    A bearing of stiffness k acting on several basis functions at once (a global basis:
    every function is non-zero at the bearing) mixes k into all of them; round-off then
    moves the lowest eigenvalue lambda_1 by about eps k |psi(x_b)|^2 / |lambda_1|^2
    relatively (k = 1e18 turns 4 critical speeds into 62). Likewise a damping matrix C moves
    it by about eps |C| / |lambda_1|. Either estimate above ``limit`` (TRUST_LIMIT = 1e-2) is
    refused with the remedy: a family whose functions keep the bearing in one of them
    (``piecewise-legendre``, bearing at a vertex) or a geometric support instead of a
    rigid bearing; damping of a physical size. Rigid-body modes and eigenvalues that are zero
    within round-off (:func:`roundoff_bound`) are left out of lambda_1. Then the matrices as
    a whole (:func:`_check_conditioning`): the solver's round-off and the gap between each of the
    lowest eigenvalues and the one its own vector gives (theory: docs/theory/matrices.md, "The
    shear-rigid limit").
    """
    eps = np.finfo(float).eps
    lam = np.asarray(lam)
    live = np.abs(lam[~rigid_body_mask(system, speed, lam, vectors)])
    live = live[live > 2 * roundoff_bound(lam)]  # zero within round-off
    low = float(live.min()) if live.size else 0.0
    worst, why, remedy = 0.0, "", ""
    for i, (model, (py, pz)) in enumerate(zip(system.bearing_models, system.bearing_values)):
        spread = max(int(np.sum(np.abs(v) > 1e-12 * max(np.abs(v).max(), 1e-300))) for v in (py, pz))
        if spread <= 1:
            continue  # the bearing acts on one function per plane: its stiffness stays apart
        k, _ = model.coefficients(float(speed))
        k = float(np.abs(k).max())
        with np.errstate(all="ignore"):
            estimate = float(np.float64(eps * k) * (py @ py + pz @ pz) / np.float64(low) ** 2) if low > 0 else \
                (np.inf if k else 0.0)
        if estimate > worst:
            worst, why = estimate, (f"bearings[{i}] with stiffness {stiffness_text(k, system.rotor)} acts on {spread} "
                                    "basis functions")
            remedy = ("for a very stiff bearing use basis 'piecewise-legendre' (it keeps the bearing in one "
                      "function) or a pinned or clamped support (the model's [supports]) instead of the bearing")
    C = system.C(speed)
    c_norm = float(np.abs(C).sum(axis=0).max(initial=0.0))
    with np.errstate(all="ignore"):
        estimate = float(np.float64(eps * c_norm) / np.float64(low)) if low > 0 else (np.inf if c_norm else 0.0)
    # a damping that is itself past the limit is named first: it also makes the overdamped mode
    # whose tiny |lambda| inflates the stiffness estimate (c = 5e8 is not "stiffness 652")
    if estimate > worst or estimate > limit:
        worst, why = max(worst, estimate), _damping_cause(system, speed, c_norm)
        rotor = system.rotor
        remedy = (f"give damping of a physical size (bearing damping coefficients of order {damping_text(1e-4, rotor)} "
                  f"to {damping_text(1e3, rotor)}" + ("" if si_scales(rotor) else "; the paper's bearings have c = 5.093")
                  + ")")
    if worst > limit:
        raise AnalysisError(
            f"the eigen-solution at speed {speed_text(speed, system.rotor)} cannot be trusted: {why}, so round-off "
            f"moves the lowest modes (|lambda| = {speed_text(low, system.rotor)}) by about {worst:.1e} relatively "
            f"(limit {limit:g}); {remedy}")
    # then the matrices as a whole; after the named causes, so that a stiff bearing or a huge damping
    # is told as itself and not as "too many orders of magnitude"
    _check_conditioning(system, speed, lam, vectors, limit)


def _damping_cause(system, speed, c_norm):
    """What makes the damping matrix large, as the model wrote it: its largest bearing damping
    coefficient (in N s/m for an SI model), or the matrix norm when the shaft's damping dominates."""
    largest, where = 0.0, ""
    for i, model in enumerate(system.bearing_models):
        c = float(np.abs(model.coefficients(float(speed))[1]).max())
        if c > largest:
            largest, where = c, f"bearings[{i}]"
    shaft = float(np.abs(system.C_shaft).sum(axis=0).max(initial=0.0))
    if largest > 0 and shaft < 0.5 * c_norm:
        return f"{where} has damping {damping_text(largest, system.rotor)}"
    return f"the shaft's damping makes the damping matrix {c_norm:.3g} in norm"


def restrained(system, speed=0.0) -> bool:
    """Whether the rotor's supports and bearings hold every rigid-body motion, from the model alone
    (:meth:`~ritzedu.assembly.RitzSystem.is_restrained`; never from K, whose conditioning is in doubt)."""
    return system.is_restrained(speed)


def _solver_error(system, speed, lam):
    """n eps max(max|lambda|, |B~|): the eigensolver's round-off, B~ the matrix it works on
    (:meth:`~ritzedu.assembly.RitzSystem.eigen_matrix`) balanced as LAPACK's ``geev`` does (a
    diagonal similarity that equalises row and column norms, so that a stiff bearing kept in one
    function does not count)."""
    from scipy.linalg import matrix_balance

    with np.errstate(all="ignore"):
        B = system.eigen_matrix(speed)[0]
        balanced = np.abs(matrix_balance(B, permute=True, separate=False)[0])
    scale = max(float(np.abs(lam).max(initial=0.0)), float(balanced.sum(axis=0).max()),
                float(balanced.sum(axis=1).max()))
    return np.asarray(lam).size * np.finfo(float).eps * scale


#: how many of the lowest modes the Rayleigh check of :func:`_check_conditioning` looks at
RAYLEIGH_MODES = 4


def rayleigh_eigenvalues(system, speed, lam, vectors):
    """The eigenvalue each computed mode's own vector gives: the root nearest ``lam`` of
    m l^2 + (c + g) l + k = 0, with m = q^H M q, c + g = q^H (C + G) q, k = q^H K q (Eq. 16), q the
    displacement part of the right eigenvector. Shape of ``lam``.

    For an exact eigenpair it is lambda itself (q^H (lambda^2 M + lambda (C + G) + K) q = 0); the
    quadratic forms are computed from the matrices as assembled, with the round-off of their
    entries only, so a vector that the solver got wrong (a shear penalty or a stiff shaft on soft
    bearings, where the solver's error is spread over every function) gives another value.
    """
    n = system.n
    q = vectors[:n]
    M, C, G, K = system.matrices(speed)
    m = np.sum(q.conj() * real_matmul(M, q), axis=0)
    c = np.sum(q.conj() * real_matmul(C + G, q), axis=0)
    k = np.sum(q.conj() * real_matmul(K, q), axis=0)
    with np.errstate(all="ignore"):
        disc = np.sqrt(c * c - 4 * m * k + 0j)
        roots = np.stack([(-c + disc) / (2 * m), (-c - disc) / (2 * m)])
    pick = np.argmin(np.abs(roots - np.asarray(lam)[None, :]), axis=0)
    return roots[pick, np.arange(roots.shape[1])]


def _check_conditioning(system, speed, lam, vectors, limit):
    """Raise AnalysisError when the eigensolver's own round-off swamps the lowest mode.

    Two estimates: the solver's round-off (:func:`_solver_error`), and, for the lowest
    RAYLEIGH_MODES modes, how far each computed eigenvalue is from the one its own vector gives
    (:func:`rayleigh_eigenvalues`), which sees the errors that no norm of B shows. A rotor that its bearings and
    supports hold (:func:`restrained`) has no zero eigenvalue, so every computed one counts; a
    free rotor's rigid-body modes (:func:`rigid_body_mask`) are left out. The lowest mode is
    trusted when that error is below ``limit`` times its |lambda|. This sees every way the
    matrices can span too many orders of magnitude for double precision: K nearly singular
    against its largest entries (soft bearings under a stiff shaft; a shear penalty), so
    that the solver must work on A itself (|A| ~ max|lambda|^2); a disk much heavier or a
    cross-section much thinner than the rest.
    """
    bound = _solver_error(system, speed, lam)
    held = restrained(system, speed)
    live = np.ones(np.shape(lam), dtype=bool) if held else ~rigid_body_mask(system, speed, lam, vectors)
    if not held:
        live &= np.abs(lam) > 2 * bound
    if not np.any(live):
        return
    mags = np.abs(lam[live])
    low = float(mags.min())
    lowest = np.flatnonzero(live)[np.argsort(mags)[:RAYLEIGH_MODES]]
    with np.errstate(all="ignore"):
        relative = float(np.float64(bound) / np.float64(low)) if low > 0 else np.inf
        own = rayleigh_eigenvalues(system, speed, lam[lowest], vectors[:, lowest])
        gap = np.abs(own - lam[lowest]) / np.abs(lam[lowest])
        worst = float(np.max(gap)) if np.all(np.isfinite(gap)) else np.inf
        if worst > relative:
            relative, bound = worst, float(np.max(np.abs(own - lam[lowest])))
    if not relative > limit:
        return
    rotor = system.rotor
    shear = float(getattr(rotor.shaft, "kappa_prime", 0.0))
    heavy = max((d.mass_ratio for d in rotor.disks), default=0.0)
    soft = min((float(np.abs(m.coefficients(float(speed))[0]).max()) for m in system.bearing_models), default=np.inf)
    if heavy > 1e3:
        cause = f"a disk of mass ratio {heavy:.3g} against the shaft's 1"
        remedy = ("model the disk as the structure and the shaft as its attachment, or use fewer terms "
                  "(the shaft's modes then span less)")
    elif shear >= 1e4 and getattr(system, "shear", None) is None:
        cause = f"a shear stiffness kappa' = {shear:.3g}, a penalty that size against the bending's 1"
        remedy = ("use fewer terms (from kappa' = 1e7 the shaft takes its shear-rigid, Euler-Bernoulli form, "
                  "where no penalty is left)")
    elif soft < 1e-2:
        cause = f"bearings as soft as {soft:.3g} under a shaft whose stiffness is of order 1 and more"
        remedy = "use fewer terms, or stiffer bearings (a rotor this soft on its bearings moves as a rigid body)"
    else:
        cause = f"{system.n} coordinates whose stiffest mode is {float(np.abs(lam).max()):.3g}"
        remedy = "use fewer terms, or basis 'piecewise-legendre'"
    raise AnalysisError(
        f"the eigen-solution at speed {float(speed):g} cannot be trusted: the matrices span too many orders of "
        f"magnitude ({cause}), so round-off ({bound:.2g}) moves the lowest mode (|lambda| = {low:.4g}) by about "
        f"{relative:.1e} relatively (limit {limit:g}); {remedy}")


#: a mode whose strain energy (shaft and bearings) is below this fraction of |lambda|^2 q^H M q
#: is a rigid-body mode (see rigid_body_mask)
RIGID_STRAIN_FRACTION = 1e-3


def rigid_body_mask(system, speed, lam, vectors):
    """Mask of rigid-body modes among ``lam`` (k,) with right eigenvectors ``vectors`` (2n, k).

    Only a system whose K(speed) is singular (:meth:`RitzSystem.has_rigid_body_freedom`) has
    them. A mode is rigid-body when its eigenvalue is zero within round-off
    (|lambda| <= 2 :func:`roundoff_bound`), or when it stores no strain
    energy: with the shaft's
    E_s = |q^H (K_shaft + Omega K_circ1) q| and the bearings' E_b, evaluated bearing by bearing
    from the displacements at the bearing (so a stiff shaft's round-off does not hide them),
    and f = RIGID_STRAIN_FRACTION |lambda|^2,

        E_s <= max(2n eps w_s^2, f) q^H M q   and   E_b <= max(2n eps sum_b |k_b| |d_b|^2, f q^H M q)

    (w_s^2 the largest eigenvalue of K_shaft against M, the shaft's own scale, so that a very
    stiff bearing does not hide real modes; d_b the mode's displacements at bearing b, so that
    a mode moving only along a direction a bearing does not resist, e.g. k = [[1, 1], [1, 1]],
    counts as free), i.e. zero within the round-off of the quadratic forms for the
    zero-frequency translations and tilts, and less than 0.1 % of the mode's kinetic energy
    for the gyroscopic
    nutation of a free rotor, whose frequency grows with the speed. A mode held by a bearing,
    however soft, stores its energy in the bearing and is not rigid-body. Such modes are
    neither critical speeds nor instabilities.
    """
    out = np.zeros(np.shape(lam), dtype=bool)
    if not system.has_rigid_body_freedom(speed):
        return out
    n = system.n
    q = vectors[:n]
    mass = np.sum(q.conj() * real_matmul(system.M, q), axis=0).real
    shaft = np.abs(np.sum(q.conj() * real_matmul(system.K_shaft + float(speed) * system.K_circ1, q), axis=0))
    bearing = np.zeros(q.shape[1])
    reach = np.zeros(q.shape[1])  # sum of |k_b| |d_b|^2: the bearing energy's round-off scale
    for model, (py, pz) in zip(system.bearing_models, system.bearing_values):
        k, _ = model.coefficients(float(speed))
        d = np.vstack([py @ q.real + 1j * (py @ q.imag), pz @ q.real + 1j * (pz @ q.imag)])  # (2, k)
        bearing += np.abs(np.sum(d.conj() * (np.asarray(k) @ d), axis=0))
        reach += float(np.abs(k).max(initial=0.0)) * np.sum(np.abs(d) ** 2, axis=0)
    eps = np.finfo(float).eps
    fraction = RIGID_STRAIN_FRACTION * np.abs(lam) ** 2
    zero = np.abs(lam) <= 2 * roundoff_bound(lam)  # its eigenvector may be noise (a Jordan block)
    return zero | ((shaft <= np.maximum(2 * n * eps * _shaft_scale(system), fraction) * mass)
                   & (bearing <= np.maximum(2 * n * eps * reach, fraction * mass)))


def _shaft_scale(system):
    """Largest eigenvalue of K_shaft q = w^2 M q: the scale of the shaft's quadratic form."""
    if "shaft_scale" not in system._cache:
        from scipy.linalg import eigh

        n = system.n
        top = eigh(0.5 * (system.K_shaft + system.K_shaft.T), system.M, eigvals_only=True,
                   subset_by_index=[n - 1, n - 1])
        system._cache["shaft_scale"] = float(abs(top[0]))
    return system._cache["shaft_scale"]


def eigenvalues(system, speed: float):
    """All 2n eigenvalues of A(speed), without vectors (same matrix and checks as :func:`eigensolve`)."""
    with np.errstate(all="ignore"):
        B, _ = system.eigen_matrix(speed)
    _check_finite(system, speed, B)
    return _exact_imaginary(system, speed, np.linalg.eigvals(B))


def eigensolve(system, speed: float, left: bool = False, condition: bool = False):
    """Eigenvalues and normalised right eigenvectors of A(speed): ``(lam, Phi)``.

    Shapes ``(2n,)`` and ``(2n, 2n)``; column j of Phi is the state vector [q; q_t].
    The solver works on a matrix similar to A in scaled modal coordinates, where the
    undamped problem is skew-symmetric (see :meth:`~ritzedu.assembly.RitzSystem.eigen_matrix`);
    on A itself for a rotor with rigid-body freedom.
    With ``left=True`` also LAPACK's left eigenvectors of A, ``(lam, Phi, vl)``
    (``vl[:, j]^H A = lambda_j vl[:, j]^H``), to be bi-orthonormalised by
    :func:`left_vectors`; with ``condition=True`` (and ``left``) also the eigenvalue condition
    numbers ``(2n,)`` in the solver's own (balanced) matrix (:func:`eigenvalue_conditions`), appended.
    A :func:`conservative` system's eigenvalues are returned exactly imaginary.
    """
    with np.errstate(all="ignore"):  # overflow is reported by name below, not as a RuntimeWarning
        B, scaling = system.eigen_matrix(speed)
    _check_finite(system, speed, B)
    if left:
        from scipy.linalg import eig

        lam, vl, vec = eig(B, left=True, right=True)
        defective = _repair_clusters(B, lam, vec, vl)
        cond = _balanced_conditions(B, vl, vec) if condition else None
    else:
        lam, vec = np.linalg.eig(B)
    lam = _exact_imaginary(system, speed, lam)
    if scaling is not None:  # back from the scaled modal state X' to X = [q; q_t]
        phi, omega = scaling
        n = system.n
        vec = np.concatenate([real_matmul(phi / omega[None, :], vec[:n]), real_matmul(phi, vec[n:])])
        if left:
            mphi = system.M @ phi
            vl = np.concatenate([real_matmul(mphi * omega[None, :], vl[:n]), real_matmul(mphi, vl[n:])])
    if left:
        out = lam, _normalise(system, vec), vl, defective
        return out + (cond,) if condition else out
    return lam, _normalise(system, vec)


def _clusters(lam, rtol=1e-6):
    """Groups (index arrays, size >= 2) of eigenvalues equal to a relative ``rtol``."""
    scale = np.abs(lam).max()
    order = np.argsort(lam.imag + 1e-3 * lam.real)
    groups, current = [], [order[0]]
    for i in order[1:]:
        ref = lam[current[-1]]
        if abs(lam[i] - ref) <= rtol * max(abs(ref), 1e-6 * scale):
            current.append(i)
        else:
            groups.append(current)
            current = [i]
    groups.append(current)
    return [np.array(g) for g in groups if len(g) > 1]


def _repair_clusters(A, lam, vec, vl):
    """Give each repeated eigenvalue well-separated right and left eigenvectors, in place.

    LAPACK may return nearly parallel eigenvectors for a repeated (but not
    defective) eigenvalue, e.g. the y and z modes of an isotropic rotor. For each
    cluster of size k whose vectors are nearly dependent, the k smallest singular vectors of A - mean(lambda) I span
    the right (and left) eigenspace; when fewer than k singular values are at
    round-off level the eigenvalue is defective (a Jordan block). Returns a mask
    of defective eigenvalues.
    """
    defective = np.zeros(lam.size, dtype=bool)
    norm = np.abs(A).max()
    for group in _clusters(lam):
        k = group.size
        block = vec[:, group] / np.linalg.norm(vec[:, group], axis=0)
        if np.linalg.svd(block, compute_uv=False)[-1] > DEFECT_ANGLE:
            continue  # independent enough: LAPACK's vectors serve
        centre = lam[group].mean()
        u, sv, vh = np.linalg.svd(A - centre * np.eye(A.shape[0]))
        if sv[-k] > 1e-8 * norm:
            defective[group] = True
            continue
        vec[:, group] = vh[-k:].conj().T
        vl[:, group] = u[:, -k:]
    return defective


def left_vectors(system, speed, form, lam, vectors, vl, defective=None):
    """Bi-orthonormal left eigenvectors PhiL of the pencil (R, S) (Eqs. 27-28).

    A left eigenvector y of A = S^{-1} R (y^T A = lambda y^T) gives PhiL = S^{-T} y.
    Each is scaled so PhiL_j^T S Phi_j = 1, then the set is corrected by
    (PhiL^T S Phi)^{-1}: that makes the pairs of a repeated eigenvalue (e.g. the
    y and z modes of an isotropic rotor) bi-orthonormal too, so that
    PhiL^T S Phi = I and PhiL^T R Phi = Lambda hold for the whole set.

    Raises :class:`AnalysisError` for a defective eigenvalue (a Jordan block,
    such as the double zero of a rigid-body mode), which has no bi-orthonormal
    left eigenvector.
    """
    if defective is not None and np.any(defective):
        value = complex(lam[np.argmax(defective)])
        raise AnalysisError(
            f"eigenvalue {value:.6g} is defective (a repeated eigenvalue with too few eigenvectors, such "
            "as the double zero of a rigid-body mode, or equal y and z stiffness with one-sided "
            "cross-coupling): it has no bi-orthonormal left eigenvector; add bearings or supports, "
            "or use the direct (frequency-response) route"
        )
    S, _ = system.state_matrices(speed, form)
    L = np.linalg.solve(S.T, vl.conj())
    SP = S @ vectors
    d = np.sum(L * SP, axis=0)
    size = np.linalg.norm(L, axis=0) * np.linalg.norm(SP, axis=0)
    bad = np.abs(d) <= 1e-13 * size  # an exactly defective eigenvalue
    if np.any(bad):
        value = complex(lam[np.argmax(bad)])
        raise AnalysisError(
            f"eigenvalue {value:.6g} is defective (its left and right eigenvectors are S-orthogonal): a "
            "repeated eigenvalue with a single eigenvector, such as the double zero of a rigid-body mode, "
            "has no bi-orthonormal left eigenvector; add bearings or supports, or use the direct "
            "(frequency-response) route"
        )
    L = L / d
    D = L.T @ SP
    cond = np.linalg.cond(D)
    # D is I up to round-off for distinct eigenvalues and well conditioned for a repeated but
    # non-defective one; a defective pair perturbed by round-off makes it singular to ~sqrt(eps)
    if not np.isfinite(cond) or cond > 1e6:
        raise AnalysisError(
            f"the eigenvectors are (nearly) linearly dependent (condition number {cond:.2e}): a defective "
            "or nearly defective eigenvalue, such as the double zero of a rigid-body mode, has no "
            "bi-orthonormal left eigenvector; add bearings or supports, or use the direct "
            "(frequency-response) route"
        )
    return L @ np.linalg.inv(D).T


def mode_whirl_ratio(system, vectors):
    """Mass-weighted whirl ratio (see :mod:`ritzedu.analysis.whirl`) of right eigenvectors.

    ``vectors`` has shape ``(2n, k)`` or ``(n, k)``; uses the v and w parts along
    the shaft (quadrature nodes) and at the disks.
    """
    sl = system.slices
    pv, pw = system._cache.get("whirl_basis") or _whirl_basis(system)
    V = real_matmul(pv, vectors[sl["v"]])
    W = real_matmul(pw, vectors[sl["w"]])
    return whirl_ratio(V, W, system._cache["whirl_weights"])


def _whirl_basis(system):
    x = system.nodes
    weights = system.weights
    disks = system.rotor.disks
    if disks:
        x = np.concatenate([x, [d.x for d in disks]])
        weights = np.concatenate([weights, [d.mass_ratio for d in disks]])
    pv = system.bases["v"].values(x)
    pw = system.bases["w"].values(x)
    system._cache["whirl_basis"] = (pv, pw)
    system._cache["whirl_weights"] = weights
    return pv, pw


def classify_modes(system, vectors, threshold=WHIRL_THRESHOLD):
    """Whirl ratios and labels (forward/backward/mixed) for right eigenvectors."""
    ratio = mode_whirl_ratio(system, vectors)
    return ratio, classify(ratio, threshold)
