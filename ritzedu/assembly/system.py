"""The assembled Ritz model: M, K(Omega), C(Omega), G = Omega G1 and its state-space forms
(theory: docs/theory/matrices.md, docs/theory/state_space.md, Eqs. 8-26); built by :func:`ritzedu.assembly.assemble`.

Coordinate order (Eq. 17): q = [q_v; q_alpha; q_w; q_beta], blocks of sizes
(n_v, n_alpha, n_w, n_beta). Row = equation (virtual displacement), column =
coordinate. Bearing terms are kept apart from the shaft terms, so a speed
dependent bearing rebuilds only its own 2x2 coefficient sums.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace

import numpy as np

from .._validate import nonnegative, speed as _speed
from ..errors import AnalysisError, UsageError
from .state_space import StateSpace

__all__ = ["FIELDS", "ROLES", "RitzSystem", "system_field", "scaling_note"]

#: the four Ritz fields in the order of Eq. 17
FIELDS = ("v", "alpha", "w", "beta")


def system_field(role, *, damping=False, **kwargs):
    """A dataclass field tagged with how a restriction to fewer coordinates treats it.

    Roles: ``"matrix"`` (an (n, n) array over q: keep the rows and columns of the kept
    coordinates), ``"coordinate vectors"`` (a sequence of tuples of (n,) arrays over q, the
    bearing basis values: keep the kept entries), ``"bases"`` (dict field -> Basis: keep the
    leading functions), ``"shared"`` (independent of the coordinates: kept as it is).
    ``damping=True`` marks a matrix that scales with the rotor's damping
    (:meth:`RitzSystem.with_damping_scale`).
    """
    return field(metadata={"role": role, "damping": damping}, **kwargs)


ROLES = ("matrix", "coordinate vectors", "bases", "shared")


@dataclass(eq=False, frozen=True, kw_only=True)
class RitzSystem(StateSpace):
    """Assembled Ritz model of a rotor. Matrices are dimensionless (theory: docs/theory/matrices.md).

    Construction is keyword-only and the system is immutable: its matrices are read-only and
    attributes cannot be assigned. Derived systems (:meth:`restrict`, :meth:`leading`,
    :meth:`with_damping_scale`) are built by going over every dataclass field by its declared
    role (see ``system_field``), so a field added later is carried along, never dropped.

    Attributes
    ----------
    rotor : Rotor
        The model that was assembled.
    bases : dict of str to Basis
        The basis of each field ``"v"``, ``"alpha"``, ``"w"``, ``"beta"``.
    basis_names : dict of str to str
        Each field's registered family name.
    sizes : dict of str to int
        Number of functions of each field.
    slices : dict of str to slice
        Each field's slice into the generalized coordinates q.
    M : ndarray, shape (n, n)
        Inertia matrix (Eqs. 9, 10, 18), symmetric positive definite.
    K_shaft : ndarray, shape (n, n)
        Shaft stiffness (Eqs. 13, 20 without bearings), symmetric.
    C_shaft : ndarray, shape (n, n)
        Shaft dissipation: external c_e Int psi psi^T plus internal eta K_shaft
        (zero unless the Shaft has external_damping or internal_damping; see
        ``ritzedu.assembly.dissipation``).
    G1 : ndarray, shape (n, n)
        Gyroscopic matrix per unit speed (Eq. 19), skew-symmetric; G = Omega G1.
    K_circ1 : ndarray, shape (n, n)
        Circulatory stiffness per unit speed from internal damping, skew-symmetric (zero
        without internal damping); K(Omega) includes Omega K_circ1.
    nodes, weights : ndarray, shape (m,)
        The quadrature rule used on [0, 1].
    bearing_values : tuple of tuple of ndarray
        Per bearing, (psi_y(x_b), psi_z(x_b)), each (n,) over the full q.
    bearing_models : tuple of BearingModel
        Per bearing, the model object giving its coefficients at a speed.

    See Also
    --------
    ritzedu.assemble : builds it (theory: docs/theory/matrices.md).
    ritzedu.modal : its eigenproblem at one speed.

    Examples
    --------
    >>> import ritzedu as rz
    >>> system = rz.assemble(rz.load("lee2002"), terms=4)
    >>> system.n, system.sizes["v"], system.label
    (16, 4, 'free-free-eb N=4')
    >>> bool(abs(system.M - system.M.T).max() == 0), bool(abs(system.G1 + system.G1.T).max() == 0)
    (True, True)
    """

    rotor: object = system_field("shared")
    bases: dict = system_field("bases")
    basis_names: dict = system_field("shared")
    M: np.ndarray = system_field("matrix")
    K_shaft: np.ndarray = system_field("matrix")
    C_shaft: np.ndarray = system_field("matrix", damping=True)
    G1: np.ndarray = system_field("matrix")
    K_circ1: np.ndarray | None = system_field("matrix", damping=True, default=None)
    nodes: np.ndarray = system_field("shared")
    weights: np.ndarray = system_field("shared")
    bearing_values: tuple = system_field("coordinate vectors", default=())
    bearing_models: tuple = system_field("shared", default=())
    _cache: dict = field(init=False, repr=False, compare=False, default_factory=dict)

    def __post_init__(self):
        n = np.shape(self.M)[0]
        if self.K_circ1 is None:
            object.__setattr__(self, "K_circ1", np.zeros((n, n)))
        if len(self.bearing_values) != len(self.bearing_models):
            raise ValueError(f"bearing_values ({len(self.bearing_values)}) and bearing_models "
                             f"({len(self.bearing_models)}) must have one entry per bearing")
        for f in fields(self):
            role = f.metadata.get("role")
            value = getattr(self, f.name)
            if role == "matrix" and value is not None:
                value = np.asarray(value, dtype=float)
                if value.shape != (n, n):
                    raise ValueError(f"{f.name}: expected shape {(n, n)}, got {value.shape}")
                object.__setattr__(self, f.name, _frozen(value))
            elif role == "coordinate vectors":
                object.__setattr__(self, f.name, tuple(tuple(_frozen(np.asarray(v, dtype=float)) for v in pair)
                                                       for pair in value))
        object.__setattr__(self, "bearing_models", tuple(self.bearing_models))

    # -- derived systems (generic over every field) -------------------------------------
    def _derived(self, **transforms):
        """A copy with field ``name`` replaced by ``transforms[role or name](value)``."""
        changes = {}
        for f in fields(self):
            if not f.init:
                continue
            role = f.metadata.get("role")
            if role not in ROLES:
                raise TypeError(f"{type(self).__name__}.{f.name} declares no role (one of {', '.join(ROLES)}): "
                                "every field must say how a restriction treats it")
            fn = transforms.get(f.name, transforms.get(role))
            if fn is not None:
                changes[f.name] = fn(f, getattr(self, f.name))
        return replace(self, **changes)

    def kept_indices(self, sizes: dict) -> np.ndarray:
        """Indices into q of the first ``sizes[f]`` coordinates of each field, in the order of Eq. 17.

        Parameters
        ----------
        sizes : dict of str to int
            Functions kept per field ``"v"``, ``"alpha"``, ``"w"``, ``"beta"`` (every field
            named), each from 1 to the field's size in :attr:`sizes`.

        Returns
        -------
        ndarray of int
            Indices into q of the kept coordinates, ascending.

        Raises
        ------
        AnalysisError
            A field is missing or its size is outside 1 to the field's size.

        See Also
        --------
        restrict : the system on these coordinates.
        """
        sl = self.slices
        for f in FIELDS:
            if f not in sizes or not 1 <= int(sizes[f]) <= self.sizes[f]:
                raise AnalysisError(f"sizes[{f!r}] = {sizes.get(f)!r}: expected a whole number from 1 to "
                                 f"{self.sizes[f]}")
        return np.concatenate([np.arange(sl[f].start, sl[f].start + int(sizes[f])) for f in FIELDS])

    def restrict(self, sizes: dict) -> "RitzSystem":
        """The system on the first ``sizes[f]`` coordinates of each field (a Galerkin restriction).

        Every matrix field keeps the rows and columns of the kept coordinates, the bearing
        values their kept entries, each basis its leading functions; nothing is integrated
        again. For a hierarchical family this *is* the smaller Ritz model (:meth:`leading`).

        Parameters
        ----------
        sizes : dict of str to int
            Functions kept per field ``"v"``, ``"alpha"``, ``"w"``, ``"beta"``, each from 1 to
            the field's size in :attr:`sizes`.

        Returns
        -------
        RitzSystem
            The restricted system (this one when ``sizes`` equals :attr:`sizes`).

        Raises
        ------
        AnalysisError
            A size is missing or outside 1 to the field's size (:meth:`kept_indices`).

        See Also
        --------
        leading : the same number of functions dropped from every field.
        """
        sizes = {f: int(sizes[f]) if f in sizes else None for f in FIELDS}
        if sizes == self.sizes:
            return self
        idx = self.kept_indices(sizes)
        n = self.n

        def matrix(f, a):
            return None if a is None else a[np.ix_(idx, idx)]

        def vectors(f, pairs):
            return tuple(tuple(v[idx] for v in pair) for pair in pairs)

        def bases(f, b):
            return {k: _truncated(basis, sizes[k]) for k, basis in b.items()}

        def shared(f, value):
            if isinstance(value, np.ndarray) and value.shape[:1] == (n,) and value.ndim == 2:
                raise TypeError(f"{type(self).__name__}.{f.name} is an ({n}, n) array declared 'shared': "
                                "declare it a 'matrix' so that restrictions keep it consistent")
            return value

        return self._derived(matrix=matrix, **{"coordinate vectors": vectors}, bases=bases, shared=shared)

    def leading(self, terms: int, check: bool = True) -> "RitzSystem":
        """The size-``terms`` model inside this one (every field loses N - ``terms`` functions).

        For a hierarchical family (:attr:`BasisFamily.hierarchical`) the first functions of
        the size-N basis are the size-n basis, so this equals a direct assembly at
        ``terms``; ``check`` raises :class:`~ritzedu.errors.AnalysisError` otherwise.

        Parameters
        ----------
        terms : int
            Functions kept in the v field, 1 <= ``terms`` <= N; every field loses the same
            number, and each must keep at least one.
        check : bool, default True
            Require a hierarchical basis family (:meth:`check_hierarchical`).

        Returns
        -------
        RitzSystem
            The leading-block system.

        Raises
        ------
        AnalysisError
            ``terms`` is not a whole number in range, or (with ``check``) a family is not
            hierarchical.

        See Also
        --------
        restrict, ritzedu.assemble
        """

        if check:
            self.check_hierarchical()
        if isinstance(terms, bool) or not isinstance(terms, (int, np.integer)):
            raise AnalysisError(f"terms = {terms!r}: expected a whole number")
        drop = self.sizes["v"] - int(terms)
        sizes = {f: n - drop for f, n in self.sizes.items()}
        if drop < 0 or min(sizes.values()) < 1:
            raise AnalysisError(
                f"terms = {terms}: a leading block needs 1 <= terms <= {self.sizes['v']} and at least one "
                f"function left in every field (sizes {self.sizes})")
        return self.restrict(sizes)

    def check_hierarchical(self):
        """Raise :class:`AnalysisError` unless every field's family is hierarchical (nested).

        Raises
        ------
        AnalysisError
            A field's basis family is not hierarchical (or not registered).

        See Also
        --------
        leading
        """
        from ..bases import get_family
        from ..errors import AnalysisError, RegistryError

        for f, name in self.basis_names.items():
            try:
                family = get_family(name)
            except RegistryError:
                family = None
            if not getattr(family, "hierarchical", False):
                raise AnalysisError(
                    f"basis family {name!r} ({f}) is not hierarchical: its smaller series are not leading "
                    "blocks of the larger matrices, so they cannot be taken from one assembly; assemble "
                    "each size separately")

    def with_bearing_models(self, models) -> "RitzSystem":
        """A copy with other bearing models (one per bearing, same stations).

        Parameters
        ----------
        models : sequence of BearingModel
            One model instance per bearing of the rotor, in the rotor's order
            (:meth:`ritzedu.model.rotor.Bearing.model_instance`).

        Returns
        -------
        RitzSystem
            The copy; the shaft matrices are shared, not assembled again.
        """
        return replace(self, bearing_models=tuple(models))

    # -- sizes ---------------------------------------------------------------
    @property
    def sizes(self) -> dict:
        """Number of functions of each field ``"v"``, ``"alpha"``, ``"w"``, ``"beta"`` (dict of str to
        int)."""
        return {f: self.bases[f].n for f in FIELDS}

    @property
    def slices(self) -> dict:
        """Each field's slice into the generalized coordinates q (dict of str to slice)."""
        out, start = {}, 0
        for f in FIELDS:
            out[f] = slice(start, start + self.bases[f].n)
            start += self.bases[f].n
        return out

    @property
    def n(self) -> int:
        """Number of generalized coordinates (8N/2 = 4N when all series have N terms)."""
        return self.M.shape[0]

    @property
    def label(self) -> str:
        """A short description of the bases, e.g. ``"free-free-eb N=10"``."""
        names = {self.basis_names[f] for f in FIELDS}
        sizes = {self.bases[f].n for f in FIELDS}
        name = "/".join(sorted(names))
        size = "/".join(str(s) for s in sorted(sizes))
        return f"{name} N={size}{scaling_note(self.rotor)}"

    # -- speed-dependent parts ------------------------------------------------------
    def bearing_matrices(self, speed: float = 0.0):
        """Bearing stiffness and damping (Eqs. 15, 20, 21) at ``speed``: two (n, n) arrays.

        Kb_ij = sum_b k_ij psi_i(x_b) psi_j(x_b)^T, with i the force plane (rows, the v
        or w equations) and j the motion plane (columns).

        Parameters
        ----------
        speed : float, default 0
            Spin speed Omega (dimensionless), >= 0; used by speed-dependent bearings only.

        Returns
        -------
        tuple of ndarray
            ``(Kb, Cb)``, each (n, n), dimensionless.

        Raises
        ------
        AnalysisError
            ``speed`` is not a number from 0 to ``limits.MAX_SPEED``.

        See Also
        --------
        bearing_blocks : the per-bearing coefficient blocks.
        """
        speed = _speed(speed)
        key = ("bearings", float(speed) if self._bearings_vary else None)
        if key in self._cache:
            return self._cache[key]
        n = self.n
        Kb = np.zeros((n, n))
        Cb = np.zeros((n, n))
        with np.errstate(all="ignore"):  # overflow shows as inf: require_finite names it
            self._add_bearings(float(speed), Kb, Cb)
        if len(self._cache) > 256:  # forget per-speed entries only, keep the factorisation of M
            for stale in [k for k in self._cache if isinstance(k, tuple)]:
                del self._cache[stale]
        self._cache[key] = (Kb, Cb)
        return Kb, Cb

    def _add_bearings(self, speed, Kb, Cb):
        """Kb += P^T blockdiag(k_b) P (Cb likewise), P the rows psi_y(x_b), psi_z(x_b) of every bearing."""
        if not self.bearing_models:
            return
        k_blocks, c_blocks = self.bearing_blocks(speed)
        P = self.bearing_rows
        Kb += spread(P, k_blocks)
        Cb += spread(P, c_blocks)

    @property
    def bearing_rows(self) -> np.ndarray:
        """``P``, (2 n_bearings, n): the rows psi_y(x_b), psi_z(x_b) of every bearing in turn."""
        if "bearing_rows" not in self._cache:
            rows = [row for pair in self.bearing_values for row in pair]
            self._cache["bearing_rows"] = np.array(rows).reshape(len(rows), self.n)
        return self._cache["bearing_rows"]

    def bearing_blocks(self, speed: float = 0.0):
        """blockdiag(k_b) and blockdiag(c_b) at ``speed``: two (2 n_bearings, 2 n_bearings) arrays
        (rows and columns in the order of :attr:`bearing_rows`), so that Kb = P^T blockdiag(k_b) P.

        Parameters
        ----------
        speed : float, default 0
            Spin speed Omega (dimensionless), >= 0.

        Returns
        -------
        tuple of ndarray
            ``(blockdiag(k_b), blockdiag(c_b))``, each (2 n_bearings, 2 n_bearings), dimensionless.

        Raises
        ------
        AnalysisError
            ``speed`` is not a number from 0 to ``limits.MAX_SPEED``.

        See Also
        --------
        bearing_matrices, bearing_rows
        """
        speed = _speed(speed)
        nb = len(self.bearing_models)
        k_blocks, c_blocks = np.zeros((2 * nb, 2 * nb)), np.zeros((2 * nb, 2 * nb))
        for b, model in enumerate(self.bearing_models):
            k, c = model.coefficients(float(speed))
            k_blocks[2 * b:2 * b + 2, 2 * b:2 * b + 2] = k
            c_blocks[2 * b:2 * b + 2, 2 * b:2 * b + 2] = c
        return k_blocks, c_blocks

    @property
    def speed_dependent(self) -> bool:
        """True when K or C change with speed besides G = Omega G1: a speed-dependent bearing,
        or internal shaft damping (Omega K_circ1 in K)."""
        return self._bearings_vary or bool(np.any(self.K_circ1))

    @property
    def _bearings_vary(self) -> bool:
        return any(m.speed_dependent for m in self.bearing_models)

    def K(self, speed: float = 0.0) -> np.ndarray:
        """Stiffness K (Eq. 20) at ``speed``: shaft, bearings and the circulatory
        Omega K_circ1 of internal damping (nonsymmetric when either is nonconservative).

        Parameters
        ----------
        speed : float, default 0
            Spin speed Omega (dimensionless), >= 0.

        Returns
        -------
        ndarray
            K, (n, n), dimensionless.

        Raises
        ------
        AnalysisError
            ``speed`` is not a number from 0 to ``limits.MAX_SPEED``.

        See Also
        --------
        matrices : M, C, G and K together.
        """
        speed = _speed(speed)
        return self.K_shaft + self.bearing_matrices(speed)[0] + float(speed) * self.K_circ1

    def C(self, speed: float = 0.0) -> np.ndarray:
        """Damping C (Eq. 21) at ``speed``: shaft dissipation plus bearings.

        Parameters
        ----------
        speed : float, default 0
            Spin speed Omega (dimensionless), >= 0.

        Returns
        -------
        ndarray
            C, (n, n), dimensionless.

        Raises
        ------
        AnalysisError
            ``speed`` is not a number from 0 to ``limits.MAX_SPEED``.

        See Also
        --------
        matrices : M, C, G and K together.
        """
        speed = _speed(speed)
        return self.C_shaft + self.bearing_matrices(speed)[1]

    def with_damping_scale(self, factor: float) -> "RitzSystem":
        """A copy whose whole damping is ``factor`` times this one's: every matrix field marked
        ``damping`` (the shaft dissipation C_shaft, the circulatory K_circ1 that internal
        damping brings) and every bearing's damping coefficients (the paper's 1 % case is
        ``factor = 0.01``).

        Parameters
        ----------
        factor : float
            Multiplier of all damping (dimensionless), >= 0; 1 returns this system.

        Returns
        -------
        RitzSystem
            The copy with scaled damping.

        Raises
        ------
        UsageError
            ``factor`` is not a finite number >= 0 (negative damping would be a silent wrong answer).
        """
        factor = nonnegative("factor", factor, UsageError)
        if factor == 1.0:
            return self

        def scaled(f, a):
            return a if not f.metadata["damping"] or a is None else factor * a

        return self._derived(matrix=scaled,
                             bearing_models=lambda f, ms: tuple(_ScaledDamping(m, factor) for m in ms))

    def spin_acceleration_stiffness(self) -> np.ndarray:
        """K_acc with which a changing spin enters the equations: + Omega' K_acc q.

        With the gyroscopic kinetic energy T_g = -Omega q_t^T A q (A = Bbar in the alpha
        rows, beta columns; theory: docs/theory/energies.md), Lagrange's equations give G = Omega (A^T - A)
        and the extra term -Omega' A q; so K_acc = -A, here the (alpha, beta) block of G1.

        Returns
        -------
        ndarray
            K_acc, (n, n), dimensionless (nonzero in the (alpha, beta) block only).

        See Also
        --------
        ritzedu.run_up_response : where a changing spin is integrated.
        """
        out = np.zeros_like(self.G1)
        a, b = self.slices["alpha"], self.slices["beta"]
        out[a, b] = self.G1[a, b]
        return out

    def G(self, speed: float) -> np.ndarray:
        """Gyroscopic matrix G = Omega G1 (Eq. 19), skew-symmetric (n, n), at ``speed`` (Omega,
        dimensionless).

        Parameters
        ----------
        speed : float
            Spin speed Omega (dimensionless).

        Returns
        -------
        ndarray
            G, (n, n), skew-symmetric, dimensionless.

        Raises
        ------
        AnalysisError
            ``speed`` is not a number from 0 to ``limits.MAX_SPEED``.

        See Also
        --------
        matrices : M, C, G and K together.
        """
        speed = _speed(speed)
        return float(speed) * self.G1

    def matrices(self, speed: float = 0.0):
        """``(M, C, G, K)`` at ``speed`` for M q'' + (C + G) q' + K q = Q (Eq. 16).

        Theory: docs/theory/matrices.md, Eq. (4.7).

        Parameters
        ----------
        speed : float, default 0
            Spin speed Omega (dimensionless), >= 0; the bearings' coefficients are taken there.

        Returns
        -------
        tuple of ndarray
            M, C, G and K, each (n, n), dimensionless.

        Examples
        --------
        >>> import ritzedu as rz
        >>> M, C, G, K = rz.assemble(rz.load("lee2002"), terms=4).matrices(10.0)
        >>> M.shape, bool(abs(G + G.T).max() == 0)
        ((16, 16), True)
        """
        return self.M, self.C(speed), self.G(speed), self.K(speed)

    # -- fields ------------------------------------------------------------------------
    def field_values(self, x, fieldname: str):
        """Basis values of ``fieldname`` at ``x`` (stations in [0, 1]): shape ``np.shape(x) + (n_field,)``.

        Parameters
        ----------
        x : float or array_like of float
            Stations x/L in [0, 1].
        fieldname : {"v", "alpha", "w", "beta"}
            The field whose basis is evaluated.

        Returns
        -------
        ndarray
            Basis function values, shape ``np.shape(x) + (n_field,)``, dimensionless.

        Raises
        ------
        AnalysisError
            ``fieldname`` is not one of the fields, or a station is outside [0, 1].
        UsageError
            ``x`` is not a number or an array of numbers.
        """
        from .._validate import stations

        if not isinstance(fieldname, str) or fieldname not in self.bases:
            raise AnalysisError(f"field = {fieldname!r}: expected one of {', '.join(self.bases)}")
        return self.bases[fieldname].values(stations(x))

    def __repr__(self):
        return f"<RitzSystem {self.rotor.name!r}: {self.label}, {self.n} coordinates>"


class _ScaledDamping:
    """A bearing model whose damping is ``factor`` times that of ``model``."""

    def __init__(self, model, factor):
        self.model = model
        self.factor = factor
        self.speed_dependent = model.speed_dependent

    def coefficients(self, speed):
        k, c = self.model.coefficients(speed)
        return k, self.factor * np.asarray(c)


def spread(P, blocks):
    """P^T blocks P with its symmetric and skew parts each made exactly so (a symmetric bearing
    gives an exactly symmetric matrix, which the checks for conservative systems look at)."""
    sym = P.T @ (0.5 * (blocks + blocks.T)) @ P
    out = 0.5 * (sym + sym.T)
    if np.any(blocks != blocks.T):
        skew = P.T @ (0.5 * (blocks - blocks.T)) @ P
        out += 0.5 * (skew - skew.T)
    return out


def scaling_note(rotor) -> str:
    """``", scaled by shaft section i"`` for a shaft of sections (every result's title says which
    section's E I and rho A the dimensionless numbers are scaled by); empty for a uniform shaft."""
    shaft = getattr(rotor, "shaft", None)
    if shaft is None or not shaft.is_stepped:
        return ""
    return f", scaled by shaft section {shaft.reference}"


def _frozen(a):
    """``a`` read-only; a writeable array is copied first, so the caller's array stays writeable."""
    if a.flags.writeable:
        a = a.copy()
        a.flags.writeable = False
    return a


def _truncated(basis, n):
    """The first ``n`` functions of ``basis`` (itself when it has ``n``)."""
    from ..bases import Basis

    if n == basis.n:
        return basis

    def evaluate(x):
        values, slopes = basis.function(x)
        return values[:, :n], slopes[:, :n]

    return Basis(n, evaluate, basis.quadrature_points, basis.breakpoints,
                 f"{basis.label} (leading {n})", dict(basis.info))
