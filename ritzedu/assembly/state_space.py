"""The state-space forms of a Ritz model (theory: docs/theory/state_space.md, Eqs. 23-26).

:class:`StateSpace` is the part of :class:`~ritzedu.assembly.RitzSystem` that turns
M, C(Omega), G = Omega G1 and K(Omega) into the first-order forms S X_t - R X = F with
X = [q; q_t], the state matrix A = S^{-1} R, and the scaled modal matrix handed to the
eigensolver; it also checks that the matrices are finite before LAPACK sees them.
It uses only ``M, G1, K_shaft, C_shaft, K_circ1``, ``K()``, ``C()``, ``matrices()``,
``bearing_matrices()``, ``bearing_models``, ``bearing_values``, ``n``, ``speed_dependent``
and the private ``_bearings_vary`` and ``_cache`` of the system.
"""

from __future__ import annotations

from dataclasses import fields

import numpy as np

from .._validate import speed as _speed

__all__ = ["StateSpace"]


class StateSpace:
    """Mixin of :class:`~ritzedu.assembly.RitzSystem`: state-space forms and their checks."""

    def require_finite(self, speed: float = 0.0, force: bool = False):
        """Raise :class:`~ritzedu.errors.AnalysisError` naming what is infinite or NaN at ``speed``
        (a shaft matrix, a bearing's coefficients, or their sums), before LAPACK sees it.
        With ``force`` it raises even when each part is finite (their products overflowed);
        a ``speed`` that is not a number from 0 to ``limits.MAX_SPEED`` is an
        :class:`~ritzedu.errors.AnalysisError`."""
        from ..errors import AnalysisError

        speed = _speed(speed)
        key = ("finite", float(speed) if self.speed_dependent else None)
        if not force and key in self._cache:
            return
        where = []
        for f in fields(self):
            value = getattr(self, f.name)
            if f.metadata.get("role") == "matrix" and value is not None and not np.all(np.isfinite(value)):
                where.append(f"the shaft matrix {f.name}")
        for i, model in enumerate(self.bearing_models):
            k, c = model.coefficients(float(speed))
            if not (np.all(np.isfinite(k)) and np.all(np.isfinite(c))):
                where.append(f"bearings[{i}] coefficients at speed {float(speed):g}")
        if not where:
            with np.errstate(all="ignore"):
                K, C = self.K(speed), self.C(speed)
            if np.all(np.isfinite(K)) and np.all(np.isfinite(C)) and not force:
                self._cache[key] = True
                return
            for i, (model, (py, pz)) in enumerate(zip(self.bearing_models, self.bearing_values)):
                k, c = model.coefficients(float(speed))
                with np.errstate(all="ignore"):
                    size = max(np.abs(k).max(), np.abs(c).max()) * max(np.abs(py).max(), np.abs(pz).max()) ** 2
                if not size < 1e300:
                    where.append(f"bearings[{i}] coefficients (up to {max(np.abs(k).max(), np.abs(c).max()):.3g}) "
                                 "overflow when spread over the basis functions")
            where = where or ["the sums or products of the matrices overflow (values near the floating-point limit)"]
        raise AnalysisError(
            f"the model's matrices at speed {float(speed):g} are infinite or NaN ({'; '.join(where)}): its "
            "stiffness or damping values are too large for double precision; give values of a physical size "
            "(dimensionless stiffness and damping of order 1e-6 to 1e12)")

    def has_rigid_body_freedom(self, speed: float = 0.0, rcond: float = 1e-10) -> bool:
        """True when K is singular (too few supports): the paper's S = [[-K, 0], [0, M]]
        cannot be used.

        The test is sigma_min(K) <= ``rcond`` sigma_max(K) (singular values). It is first tried
        the cheap way: when sym(K) - t I with t = rcond ||K||_F is positive definite (one Cholesky
        factorisation), sigma_min(K) >= lambda_min(sym K) > t >= rcond sigma_max(K), so K is
        not singular (the same answer as the singular values, at a twelfth of their cost, per
        speed of a Campbell sweep); otherwise the singular values decide."""
        self.require_finite(speed)
        key = ("rigid", float(speed) if self.speed_dependent else None, rcond)
        if key not in self._cache:
            K = self.K(speed)
            t = rcond * np.linalg.norm(K)
            try:
                np.linalg.cholesky(0.5 * (K + K.T) - t * np.eye(K.shape[0]))
                rigid = False if t > 0 else None
            except np.linalg.LinAlgError:
                rigid = None
            if rigid is None:
                s = np.linalg.svd(K, compute_uv=False)
                rigid = bool(s[-1] <= rcond * s[0]) if s[0] > 0 else True
            self._cache[key] = rigid
        return self._cache[key]

    def is_restrained(self, speed: float = 0.0, rcond: float = 1e-10) -> bool:
        """Whether the rotor's supports and bearings hold every rigid-body motion, from the model
        alone (never from K: a stiff shaft on soft bearings makes K singular to working precision,
        and :meth:`has_rigid_body_freedom` says so, although the rotor is held).

        The rigid motions of each plane are a translation and a tilt, v = a + b x (w likewise); a
        held displacement at an end removes what moves that end, a held rotation the tilt; the
        bearings' stiffness k (2 x 2 per bearing, at ``speed``) acts on the displacements at their
        stations. Restrained when the bearings' stiffness on the motions the supports leave free
        has no singular value below ``rcond`` times its largest. Raises
        :class:`~ritzedu.errors.AnalysisError` when ``speed`` is not a number from 0 to ``limits.MAX_SPEED``.
        """
        speed = _speed(speed)
        from scipy.linalg import null_space

        from ..bases.base import holds_displacement, holds_rotation

        rotor = self.rotor
        motions = []  # (plane index, a, b): the displacement a + b x
        for p, plane in enumerate("yz"):
            cons = []
            for end, x in zip(rotor.supports.plane(plane), (0.0, 1.0)):
                if holds_displacement(end):
                    cons.append([1.0, x])
                if holds_rotation(end):
                    cons.append([0.0, 1.0])
            free = null_space(np.array(cons)) if cons else np.eye(2)
            motions += [(p, col[0], col[1]) for col in free.T]
        if not motions:
            return True
        K = np.zeros((len(motions), len(motions)))
        for b, model in zip(rotor.bearings, self.bearing_models):
            D = np.zeros((2, len(motions)))
            for j, (p, a, slope) in enumerate(motions):
                D[p, j] = a + slope * b.x
            k, _ = model.coefficients(float(speed))
            K += D.T @ np.asarray(k, dtype=float) @ D
        s = np.linalg.svd(K, compute_uv=False)
        return bool(s[0] > 0 and s[-1] > rcond * s[0])

    def state_matrices(self, speed: float = 0.0, form: str = "auto"):
        """``(S, R)`` of S X_t - R X = F, X = [q; q_t] (Eqs. 23-26).

        ``form="paper"``: S = [[-K, 0], [0, M]], R = -[[0, K], [K, G + C]] (Eq. 25; K must be
        nonsingular). ``form="identity"``: S = [[I, 0], [0, M]], R = [[0, I], [-K, -(G + C)]],
        valid for rotors with rigid-body freedom. ``"auto"`` chooses ``"paper"`` unless K is
        singular. Both give the same eigenvalues and right eigenvectors. Raises
        :class:`~ritzedu.errors.AnalysisError` when ``speed`` is not a number from 0 to ``limits.MAX_SPEED``.
        """
        speed = _speed(speed)
        form = self.resolve_form(speed, form)
        M, C, G, K = self.matrices(speed)
        n = self.n
        Z = np.zeros((n, n))
        if form == "paper":
            S = np.block([[-K, Z], [Z, M]])
            R = -np.block([[Z, K], [K, G + C]])
        else:
            S = np.block([[np.eye(n), Z], [Z, M]])
            R = np.block([[Z, np.eye(n)], [-K, -(G + C)]])
        return S, R

    def resolve_form(self, speed: float, form: str) -> str:
        if form not in ("auto", "paper", "identity"):
            from ..errors import AnalysisError

            raise AnalysisError(f"form = {form!r}: expected 'auto', 'paper' or 'identity'")
        if form == "auto":
            return "identity" if self.has_rigid_body_freedom(speed) else "paper"
        if form == "paper" and self.has_rigid_body_freedom(speed):
            from ..errors import AnalysisError

            raise AnalysisError(
                "form = 'paper' needs a nonsingular K, but this rotor has rigid-body freedom "
                "(too few bearings or supports); use form='identity' or 'auto'"
            )
        return form

    def state_matrix(self, speed: float = 0.0) -> np.ndarray:
        """A = S^{-1} R = [[0, I], [-M^{-1} K, -M^{-1}(C + G)]], the same for both forms
        (:class:`~ritzedu.errors.AnalysisError` when ``speed`` is not a number from 0 to ``limits.MAX_SPEED``)."""
        speed = _speed(speed)
        minv_k, minv_c, minv_g1 = self._minv(speed)
        n = self.n
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -minv_k
        A[n:, n:] = -(minv_c + float(speed) * minv_g1)
        return A

    def modal_scaling(self):
        """The similarity that makes A skew-symmetric plus damping: ``(Phi0, omega0)`` or None.

        Phi0, omega0^2 solve the symmetric-definite problem sym(K(0)) Phi0 = M Phi0 omega0^2
        (Phi0^T M Phi0 = I). In the state X' = [omega0 Phi0^{-1} q; Phi0^{-1} q_t] the
        state matrix is B = [[0, omega0], [-Phi0^T K Phi0 / omega0, -Phi0^T (C + G) Phi0]]:
        for symmetric K and no damping, [[0, omega0], [-omega0, -G~]] is skew-symmetric, so
        its eigenvalues are computed with round-off of order eps * max|lambda| (A itself,
        with ||A|| ~ max|lambda|^2, loses far more digits for stiff Ritz models). None when
        sym(K) is not positive definite beyond round-off, w0^2_min <= 2n eps w0^2_max
        (rigid-body freedom, strong cross-coupling).
        """
        if "modal_scaling" not in self._cache:
            from scipy.linalg import LinAlgError, eigh

            K0 = self.K(0.0)
            result = None
            try:
                w2, phi = eigh(0.5 * (K0 + K0.T), self.M)
                # positive beyond eigh's round-off (2n eps w2_max): omega0 is meaningful
                if w2[0] > 2 * self.n * np.finfo(float).eps * w2[-1]:
                    result = (phi, np.sqrt(w2))
            except (LinAlgError, ValueError):
                result = None
            self._cache["modal_scaling"] = result
        return self._cache["modal_scaling"]

    def eigen_matrix(self, speed: float = 0.0):
        """The matrix handed to the eigensolver and the map back: ``(B, scaling)``.

        ``B`` is similar to A (same eigenvalues); ``scaling`` is the ``(Phi0, omega0)`` of
        :meth:`modal_scaling`, with right eigenvectors X = blockdiag(Phi0 / omega0, Phi0) X'
        and left ones y = blockdiag(M Phi0 omega0, M Phi0) y'; None when B is A itself.
        """
        self.require_finite(speed)
        # a held rotor whose K is singular to working precision (a stiff shaft on soft bearings) still
        # takes the scaled form when sym(K) is positive definite beyond eigh's round-off
        free = self.has_rigid_body_freedom(speed) and not self.is_restrained(speed)
        scaling = None if free else self.modal_scaling()
        if scaling is None:
            return self.state_matrix(speed), None
        phi, omega = scaling
        M, C, G, K = self.matrices(speed)
        n = self.n
        B = np.zeros((2 * n, 2 * n))
        B[:n, n:] = np.diag(omega)
        B[n:, :n] = -(phi.T @ K @ phi) / omega[None, :]
        B[n:, n:] = -(phi.T @ (C + G) @ phi)
        return B, scaling

    def _minv(self, speed):
        if "chol" not in self._cache:
            from scipy.linalg import cho_factor, cho_solve

            from numpy.linalg import LinAlgError

            try:
                factor = cho_factor(self.M)
            except LinAlgError:  # M lost its positive definiteness in round-off (e.g. radius 1e-9)
                from ..errors import AnalysisError

                raise AnalysisError(f"the mass matrix M of {self.label} is not positive definite in floating "
                                    "point (a shaft far thinner or disks far heavier than the shaft, or too many "
                                    "terms): use fewer terms, or a model within ritzedu.limits") from None
            self._cache["chol"] = factor
            self._cache["minv_g1"] = cho_solve(factor, self.G1)
            self._cache["minv_shaft"] = (cho_solve(factor, self.K_shaft), cho_solve(factor, self.C_shaft))
            self._cache["minv_circ1"] = cho_solve(factor, self.K_circ1)
        key = ("minv_bearings", float(speed) if self._bearings_vary else None)
        if key not in self._cache:
            from scipy.linalg import cho_solve

            Kb, Cb = self.bearing_matrices(speed)
            mk, mc = self._cache["minv_shaft"]
            both = cho_solve(self._cache["chol"], np.hstack([Kb, Cb]))
            self._cache[key] = (mk + both[:, : self.n], mc + both[:, self.n:])
        minv_k, minv_c = self._cache[key]
        if speed:
            minv_k = minv_k + float(speed) * self._cache["minv_circ1"]
        return minv_k, minv_c, self._cache["minv_g1"]

