"""Modal analysis at one spin speed: the result object of the state-space eigenproblem (theory:
docs/theory/state_space.md)."""

from __future__ import annotations

from functools import cached_property

import numpy as np

from .._api import as_system, speed_arguments  # noqa: F401 - the one model -> system conversion (keywords checked there)
from ..errors import AnalysisError
from ..results import DEFAULT_BASIS, DEFAULT_TERMS, Result, freeze
from .eigen import (EigenvalueQuantities, check_trust, classify_modes, conservative, damping_ratio, eigensolve,
                    half_spectrum, left_vectors, log_decrement, real_part_roundoff, rigid_body_mask)

__all__ = ["ModalResult", "modal", "as_system", "convert"]


def convert(values, scales, unit: str):
    """Dimensionless speeds or frequencies (units of 1/tau) in ``"rad/s"``, ``"Hz"`` or ``"rpm"``."""
    from ..errors import AnalysisError

    if unit == "dimensionless":
        return np.asarray(values, dtype=float)
    if scales is None:
        raise AnalysisError(f"unit = {unit!r}: this rotor has no scales (tau); build it with Rotor.from_si "
                            "or give a [scales] table in its model file")
    table = {"rad/s": scales.rad_per_s, "Hz": scales.hz, "rpm": scales.rpm}
    if not isinstance(unit, str) or unit not in table:
        raise AnalysisError(f"unit = {unit!r}: expected 'dimensionless', 'rad/s', 'Hz' or 'rpm'")
    return table[unit](np.asarray(values, dtype=float))


def neutral_note(exact, neutral, roundoff):
    """The line a table adds for modes neutral within round-off ('' when there are none)."""
    if exact:
        return "\nconservative (no damping, no circulatory stiffness): every log decrement is exactly 0"
    if not np.any(neutral):
        return ""
    modes = ", ".join(str(j + 1) for j in np.flatnonzero(neutral))
    return (f"\nmodes {modes}: neutral within round-off (|Re lambda| <= bound, largest bound "
            f"{float(np.max(np.asarray(roundoff)[neutral])):.2g}): log decrement and damping ratio shown as 0")


class ModalResult(Result, EigenvalueQuantities):
    """Eigen-analysis of a Ritz system at spin speed ``speed`` (dimensionless).

    Made by :func:`~ritzedu.modal`: the first-order eigenproblem (theory:
    docs/theory/state_space.md, Eq. (7.3)), one mode per conjugate pair, ascending whirl
    frequency; log decrements and damping ratios as in Eq. (7.6) (the paper's Eq. 29). Arrays
    have shape (n,) unless stated and are read-only.

    Parameters
    ----------
    system : RitzSystem
        The assembled model.
    speed : float
        Spin speed Omega, dimensionless, >= 0.
    form : str, default "auto"
        Which first-order form to solve (``"auto"`` chooses by the system's structure at this
        speed: ``RitzSystem.resolve_form``; theory: docs/theory/state_space.md).

    Attributes
    ----------
    eigenvalues : ndarray of complex
        lambda_j with Im >= 0.
    frequencies : ndarray of float
        Im(lambda), whirl frequency (units of 1/tau).
    log_decrements, damping_ratios : ndarray of float
        -2 pi Re(lambda)/Im(lambda) and -Re(lambda)/abs(lambda).
    whirl_ratios : ndarray of float
        Mass-weighted forward/backward balance in [-1, 1].
    whirl : ndarray of str
        ``"forward"``, ``"backward"`` or ``"mixed"`` per mode.
    vectors : ndarray of complex, shape (2n, n)
        Right eigenvectors (state [q; q_t]), q^H M q = 1.
    left_vectors : ndarray of complex, shape (2n, n)
        Bi-orthonormal left eigenvectors (computed on first use).
    all_eigenvalues, all_vectors, all_left_vectors : ndarray of complex
        The full set of 2n.
    rigid_body : ndarray of bool
        True for rigid-body modes (no strain energy within round-off).
    conservative : bool
        True when the rotor is conservative at this speed (no damping, no circulatory
        stiffness: ``conservative``); its eigenvalues are then
        exactly imaginary and every log decrement exactly zero.
    roundoff : ndarray of float
        The round-off bound on each Re(lambda_j): 2n eps abs(B~) cond_j, the solver's
        backward error (B~ the balanced matrix it works on) times the eigenvalue's condition
        number from its left and right eigenvectors (0 for a conservative rotor: exact;
        ``real_part_roundoff``).
    neutral : ndarray of bool
        True for modes whose abs(Re(lambda)) is within ``roundoff``: neutral within round-off;
        their log decrement and damping ratio are reported as 0, and they are not unstable.

    See Also
    --------
    ritzedu.modal : computes it from a model.
    ritzedu.campbell : the same over a speed range, branches tracked.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.modal("lee2002", 10.0, terms=6)
    >>> print(result.table(rows=2))  # inherited from ritzedu.results.Result
    mode  frequency    rad/s       Hz   log dec.  damping ratio     whirl
    ----  ---------  -------  -------  ---------  -------------  --------
       1    3.99726  2498.28  397.614  0.0184308     0.00293334  backward
       2    4.24438  2652.74  422.196  0.0140043     0.00222884   forward
    >>> [f"{f:.3f}" for f in result.frequencies_in("Hz")[:2]], result.stable
    (['397.614', '422.196'], True)
    >>> result.biorthogonality_residual() < 1e-10
    True
    """

    def __init__(self, system, speed, form="auto"):
        self.system = system
        self.speed = float(speed)
        self.form = system.resolve_form(self.speed, form)
        lam, vec, self._vl, self._defective, cond = eigensolve(system, self.speed, left=True, condition=True)
        self.all_eigenvalues, self.all_vectors = freeze(lam, vec)
        self.index = freeze(half_spectrum(lam))
        self.eigenvalues, self.vectors = freeze(lam[self.index], vec[:, self.index])
        self.conservative = conservative(system, self.speed)
        self.roundoff = freeze(real_part_roundoff(system, self.speed, lam, cond)[self.index])
        self.neutral = freeze(np.abs(self.eigenvalues.real) <= self.roundoff)
        check_trust(system, self.speed, self.eigenvalues, self.vectors)
        self.whirl_ratios, self.whirl = freeze(*classify_modes(system, self.vectors))
        self.rigid_body = freeze(rigid_body_mask(system, self.speed, self.eigenvalues, self.vectors))

    # -- derived quantities -----------------------------------------------------
    def frequencies_in(self, unit: str):
        """Whirl frequencies in ``"rad/s"``, ``"Hz"`` or ``"rpm"`` (needs the rotor's scales);
        ``unit``, the result and the errors as in :meth:`CriticalSpeeds.speeds_in
        <ritzedu.analysis.critical.CriticalSpeeds.speeds_in>`.

        Parameters
        ----------
        unit : {"rad/s", "Hz", "rpm", "dimensionless"}
            The unit of the result.

        Returns
        -------
        ndarray of float
            The whirl frequencies of the kept modes in that unit.

        Raises
        ------
        AnalysisError
            Another unit, or a rotor without scales.
        """
        return convert(self.frequencies, self.system.rotor.scales, unit)

    @property
    def log_decrements(self):
        """Eq. 29, exactly 0 for the modes neutral within round-off (``neutral``)."""
        return np.where(self.neutral, 0.0, log_decrement(self.eigenvalues))

    @property
    def damping_ratios(self):
        """Eq. 29, exactly 0 for the modes neutral within round-off (``neutral``)."""
        return np.where(self.neutral, 0.0, damping_ratio(self.eigenvalues))

    @property
    def stable(self) -> bool:
        """No (non-rigid) mode with a positive real part beyond its round-off bound (and beyond a
        relative 1e-9)."""
        keep = ~self.rigid_body & ~self.neutral
        lam = self.eigenvalues[keep]
        return bool(np.all(lam.real <= 1e-9 * np.maximum(np.abs(lam), 1.0)))

    @property
    def S(self):
        """The state matrix S of the first-order form at this speed (theory: docs/theory/state_space.md,
        Eqs. (7.1)-(7.2)), (2n, 2n)."""
        return self.system.state_matrices(self.speed, self.form)[0]

    @property
    def R(self):
        """The state matrix R of the first-order form at this speed (theory: docs/theory/state_space.md,
        Eqs. (7.1)-(7.2)), (2n, 2n)."""
        return self.system.state_matrices(self.speed, self.form)[1]

    @cached_property
    def all_left_vectors(self):
        return left_vectors(self.system, self.speed, self.form, self.all_eigenvalues, self.all_vectors,
                            self._vl, self._defective)

    @property
    def left_vectors(self):
        """Left eigenvectors of the kept modes, (2n, n) complex, bi-orthonormal to ``vectors`` (Eq.
        (7.4))."""
        return self.all_left_vectors[:, self.index]

    def biorthogonality_residual(self) -> float:
        """Largest scaled deviation from PhiL^T S Phi = I and PhiL^T R Phi = Lambda (Eq. 28).

        Entry (i, j) is divided by sqrt(c_i c_j), c_j = |S^T PhiL_j| |Phi_j| >= 1 the
        condition number of eigenvalue j (for which round-off is unavoidably amplified),
        and the R residual also by max |lambda|. Well-conditioned modes have c_j ~ 1.

        Returns
        -------
        float
            The largest scaled residual, dimensionless (round-off: ~1e-12 and below).
        """
        S, R = self.system.state_matrices(self.speed, self.form)
        L, P, lam = self.all_left_vectors, self.all_vectors, self.all_eigenvalues
        c = np.linalg.norm(S.T @ L, axis=0) * np.linalg.norm(P, axis=0)
        scale = np.sqrt(np.outer(c, c))
        e1 = np.abs(L.T @ S @ P - np.eye(lam.size)) / scale
        e2 = np.abs(L.T @ R @ P - np.diag(lam)) / scale / max(np.abs(lam).max(), 1.0)
        return float(max(e1.max(), e2.max()))

    # -- presentation -----------------------------------------------------------------
    def rows(self, count=None):
        """The first ``count`` modes (default all) as dicts: frequency (and in rad/s and Hz with scales),
        log decrement, damping ratio, whirl; what ``table()`` and ``to_dict()`` show.

        Parameters
        ----------
        count : int, optional
            Number of modes, >= 1 (default: all kept modes).

        Returns
        -------
        list of dict
            One dict per mode: frequency, real_part, log_decrement, damping_ratio, whirl,
            rigid_body, neutral, roundoff (and frequency_rad_s, frequency_hz with scales).

        Raises
        ------
        AnalysisError
            ``count`` is not a whole number >= 1.
        """
        from .._validate import whole

        if count is not None:
            whole("count", count, 1, error=AnalysisError)
        from ..units import frequency_fields

        k = len(self.eigenvalues) if count is None else min(count, len(self.eigenvalues))
        scales = self.system.rotor.scales
        return [
            {
                "frequency": float(self.frequencies[j]),
                **frequency_fields("frequency", float(self.frequencies[j]), scales),
                "real_part": float(self.eigenvalues[j].real),
                "log_decrement": float(self.log_decrements[j]),
                "damping_ratio": float(self.damping_ratios[j]),
                "whirl": str(self.whirl[j]),
                "rigid_body": bool(self.rigid_body[j]),
                "neutral": bool(self.neutral[j]),
                "roundoff": float(self.roundoff[j]),
            }
            for j in range(k)
        ]

    def to_dict(self, count=None):
        """Strict JSON data: speed and per mode frequency, log_decrement (null when infinite:
        a non-oscillating mode), damping_ratio, whirl, rigid_body, neutral (within round-off of
        zero damping: log_decrement and damping_ratio 0) and roundoff (the bound on |Re lambda|);
        the first ``count`` modes.
        When the model has scales, also speed_rad_s and speed_rpm, and per mode frequency_rad_s
        and frequency_hz.

        Parameters
        ----------
        count : int, optional
            Number of modes, >= 1 (default: all kept modes).

        Returns
        -------
        dict
            ``{"speed": ..., "modes": [...]}``, JSON-serializable.

        Raises
        ------
        AnalysisError
            ``count`` is not a whole number >= 1.

        See Also
        --------
        rows
        """
        from ..results import jsonable
        from ..units import speed_fields

        keys = ("frequency", "frequency_rad_s", "frequency_hz", "log_decrement", "damping_ratio", "whirl",
                "rigid_body", "neutral", "roundoff")
        return jsonable({"speed": self.speed, **speed_fields("speed", self.speed, self.system.rotor.scales),
                         "modes": [{k: r[k] for k in keys if k in r} for r in self.rows(count)]})

    def _data(self):
        return self.to_dict()

    def _columns(self):
        si = ["rad/s", "Hz"] if self.system.rotor.scales is not None else []
        return ["mode", "frequency", *si, "log dec.", "damping ratio", "whirl"]

    def _rows(self):
        return [[j + 1, r["frequency"], *([r["frequency_rad_s"], r["frequency_hz"]] if "frequency_hz" in r else []),
                 r["log_decrement"], r["damping_ratio"], r["whirl"] + (" (rigid body)" if r["rigid_body"] else "")
                 + (" (neutral)" if r["neutral"] and not self.conservative else "")]
                for j, r in enumerate(self.rows())]

    _display_rows = 12

    def _title(self):
        scales = self.system.rotor.scales
        si = f" = {scales.rad_per_s(self.speed):.6g} rad/s, {scales.rpm(self.speed):.6g} rpm" if scales else ""
        title = f"Modes of {self.system.rotor.name!r} at speed {self.speed:g}{si} ({self.system.label})"
        return title + neutral_note(self.conservative, self.neutral, self.roundoff)

    def __repr__(self):
        return f"<ModalResult speed={self.speed:g}, {len(self.eigenvalues)} modes>"


@speed_arguments("speed")
def modal(model, speed, basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, form="auto", **kwargs) -> ModalResult:
    """Eigen-analysis of ``model`` (system, Rotor, file or example name) at ``speed``.

    Solves the right and left eigenproblems (theory: docs/theory/state_space.md, Eq. (7.3), the
    paper's Eq. 27) of the first-order form (7.1) (the paper's Eqs. 24-25), or (7.2) when K is
    singular, and keeps one mode per conjugate pair in ascending whirl frequency. The right
    eigenvectors are normalised to q^H M q = 1 and the left ones bi-orthonormal to them, Eq. (7.4)
    (the paper's Eq. 28); frequency, log decrement and damping ratio follow from Eq. (7.6) (the
    paper's Eq. 29). Results stay dimensionless (frequencies in units of 1/tau); with scales,
    ``to_dict()`` and the table add the frequencies in rad/s and Hz.

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        The model: an assembled system, a Rotor, a TOML file or an example name (``"lee2002"``).
    speed : float, Speed or str
        Spin speed Omega = omega tau, dimensionless, from 0 to ``ritzedu.limits.MAX_SPEED``; on a
        model with scales (SI) also in units: ``rz.rpm(4775)``, ``rz.rad_per_s(500)``,
        ``rz.hz(80)``, ``"500rad/s"`` (see :mod:`ritzedu.units`).
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled (see :func:`assemble`).
    terms : int, default 10
        N, functions per displacement series, >= 1 (see :func:`assemble`).
    form : {"auto", "paper", "identity"}, default "auto"
        State-space form: the paper's (7.1) unless K is singular ("auto"), or forced.
    **kwargs
        Other :func:`assemble` keywords (``rotation_basis``, ``rotation_terms``, ``points``);
        refused for an already assembled system.

    Returns
    -------
    ModalResult
        ``eigenvalues`` (complex, Im >= 0), ``frequencies``, ``log_decrements``,
        ``damping_ratios``, ``whirl`` and ``whirl_ratios`` per mode, right ``vectors`` and
        ``left_vectors`` (state [q; q_t]), ``rigid_body`` and ``stable``; ``.table()``,
        ``.plot()``, ``.to_dict()``.

    Raises
    ------
    AnalysisError
        ``speed`` not finite or outside [0, MAX_SPEED], or an unknown ``form``.
    UsageError, ModelFileError, RegistryError, BasisError
        A wrong keyword or ``model``, an unreadable model file, a bad basis (see :func:`assemble`).

    See Also
    --------
    campbell : the same over a range of speeds.
    mode_shape : one mode's shape along the shaft.
    stability : the onset speed of instability.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.modal("lee2002", 10.0, terms=6)
    >>> [f"{f:.3f}" for f in result.frequencies[:2]]
    ['3.997', '4.244']
    >>> [f"{d:.4f}" for d in result.log_decrements[:2]], list(result.whirl[:2])
    (['0.0184', '0.0140'], ['backward', 'forward'])
    >>> f"{rz.modal('lee2002', rz.rpm(4775), terms=6).speed:.4f}"  # 4775 rpm with tau = 1.6 ms
    '0.8001'
    """
    from .._api import speed as checked_speed

    speed = checked_speed(speed)
    return ModalResult(as_system(model, basis, terms, **kwargs), speed, form)
