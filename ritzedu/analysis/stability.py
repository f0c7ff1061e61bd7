"""Stability: the onset speed of instability, and a stability map (theory: docs/theory/stability.md).

An eigenvalue with Re(lambda) > 0 is a growing motion: the rotor is unstable.
Nonconservative forces - cross-coupled bearing stiffness (k_yz != k_zy), the
circulatory term of internal shaft damping - can drive a mode's real part
through zero as the spin speed rises.

* :func:`stability` follows the branches of a Campbell diagram by mode identity
  (MAC), finds where Re(lambda) of a branch changes sign on the grid and refines
  each crossing with ``onset_crossing`` (Brent's
  method, the branch re-identified at every trial speed by its eigenvector). The
  *onset speed* is the lowest speed at which a branch becomes unstable; the mode is
  described as a student would look it up: its whirl frequency and direction at the
  onset and its number among the modes at that speed in ascending frequency
  (``mode`` 0-based; "mode 3" in tables), besides its Campbell branch.
* :func:`stability_map` sweeps one model parameter (e.g. a bearing's
  cross-coupled stiffness, given by a path like ``"bearings[*].kyz"``) and the
  speed, and gives the largest real part over all modes on the grid, with the
  onset speed at each parameter value.

A mode counts as unstable when Re(lambda) > tolerance * max(1, |lambda|)
(default 1e-9), so that the round-off of an undamped model is not an instability.
Rigid-body modes of an under-supported rotor (no strain energy within round-off,
:func:`~ritzedu.analysis.eigen.rigid_body_mask`) are never instabilities: a free shaft is
neutrally stable, not "unstable at speed 0".
Everything is dimensionless (speeds and growth rates in units of 1/tau).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._api import speed_arguments
from ..results import DEFAULT_BASIS, DEFAULT_TERMS, Result, freeze
from .campbell import campbell
from .crossing import onset_crossing, refine_root
from .eigen import classify_modes, eigensolve, eigenvalues, rigid_body_mask
from .tracking import follow, modes

__all__ = ["Crossing", "StabilityResult", "stability", "StabilityMap", "stability_map"]

TOLERANCE = 1e-9


@dataclass(frozen=True)
class Crossing:
    """Where branch ``branch`` (0-based, as in the Campbell result) changes stability.

    ``kind`` is ``"onset"`` (becomes unstable), ``"restabilising"`` or
    ``"unstable at start"`` (already unstable at the first speed of the grid). ``mode`` is
    the 0-based number of the mode among the modes at ``speed`` in ascending whirl frequency
    (as in :func:`ritzedu.modal`).
    """

    speed: float
    branch: int
    kind: str
    eigenvalue: complex
    whirl: str
    whirl_ratio: float
    mode: int = -1

    @property
    def frequency(self) -> float:
        """Whirl frequency Im(lambda) at the crossing."""
        return float(self.eigenvalue.imag)

    def describe(self) -> str:
        """The mode in words: "mode 3 (forward whirl, frequency 12.3)".

        Returns
        -------
        str
            Mode number (1-based), whirl direction and frequency (dimensionless).
        """
        return f"mode {self.mode + 1} ({self.whirl} whirl, frequency {self.frequency:.6g})"


def _growth_threshold(lam, tolerance):
    return tolerance * np.maximum(1.0, np.abs(lam))


def _nonrigid(system, speed):
    """All eigenvalues at ``speed`` less the rigid-body ones."""
    if not system.has_rigid_body_freedom(speed):
        return eigenvalues(system, speed)
    lam, vec = eigensolve(system, speed)
    return lam[~rigid_body_mask(system, speed, lam, vec)]


def _growth(system, speed, tolerance):
    """``(largest Re(lambda), largest Re(lambda) - threshold)`` over the (non-rigid) modes at ``speed``."""
    lam = _nonrigid(system, speed)
    if lam.size == 0:
        return -np.inf, -np.inf
    return float(lam.real.max()), float(np.max(lam.real - _growth_threshold(lam, tolerance)))


def _max_real(system, speed, tolerance):
    return _growth(system, speed, tolerance)[1]


def _mode_number(system, speed, lam):
    """0-based index of ``lam`` among the modes at ``speed`` in ascending frequency."""
    all_lam, _ = modes(system, speed)
    return int(np.argmin(np.abs(all_lam - lam)))


def _most_unstable_mode(system, speed):
    lam, vec = modes(system, speed)
    growth = np.where(rigid_body_mask(system, speed, lam, vec), -np.inf, lam.real)
    k = int(np.argmax(growth))
    ratio, label = classify_modes(system, vec[:, [k]])
    return complex(lam[k]), str(label[0]), float(ratio[0])


def _refine_onset(system, a, b, tolerance, xtol):
    """Where the largest real part over all modes crosses zero in [a, b] (a stable, b unstable);
    of that part less the threshold when round-off hides the sign change; ``b`` when neither
    is bracketed (e.g. another mode already unstable at a: the grid point is the estimate)."""
    for k in (0, 1):
        root = refine_root(lambda s, k=k: _growth(system, s, tolerance)[k], a, b, xtol)
        if root is not None:
            return root
    return float(b)


def _of_onset(name, doc):
    return property(lambda self: None if self.onset is None else getattr(self.onset, name), doc=doc)


class StabilityResult(Result):
    """Stability of a model over a speed range: onset speed and the mode that goes unstable.

    Made by :func:`~ritzedu.stability` (theory: docs/theory/stability.md). Speeds and growth
    rates are dimensionless (units of 1/tau).

    Attributes
    ----------
    campbell : CampbellResult
        The tracked branches the crossings come from.
    crossings : tuple of Crossing
        Every change of sign of a branch's growth rate, by ascending speed.
    onset_speed : float or None
        Lowest speed at which a branch becomes unstable, or None (stable on the whole range);
        equals the first speed when unstable from the start.
    mode : int or None
        0-based number of the onset mode among the modes at the onset speed, ascending
        frequency (None when stable).
    whirl : str or None
        The onset mode's whirl, ``"forward"``, ``"backward"`` or ``"mixed"``.
    eigenvalue : complex or None
        The onset mode's eigenvalue lambda.
    frequency : float or None
        Its whirl frequency Im(lambda).
    branch : int or None
        Its 0-based Campbell branch.
    growth_rates : ndarray of float, shape (s, b)
        Re(lambda) of the tracked branches (read-only); > 0 is unstable.

    See Also
    --------
    ritzedu.stability : computes it.
    ritzedu.stability_map : the onset speed over a grid of two parameters.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.stability("crosscoupled", max_speed=30, count=31, terms=4)
    >>> f"{result.onset_speed:.3f}", result.whirl, result.mode
    ('10.262', 'forward', 1)
    """

    def __init__(self, campbell_result, crossings, tolerance):
        self.campbell = campbell_result
        self.system = campbell_result.system
        self.speeds = campbell_result.speeds
        self.crossings = tuple(sorted(crossings, key=lambda c: (c.speed, c.branch)))
        self.tolerance = tolerance
        onsets = [c for c in self.crossings if c.kind != "restabilising"]
        self.onset = onsets[0] if onsets else None

    onset_speed = _of_onset("speed", "Lowest speed at which a branch is unstable (None: stable)")
    branch = _of_onset("branch", "0-based Campbell branch of the onset (None: stable)")
    mode = _of_onset("mode", "0-based number of the onset mode in ascending frequency at the onset speed")
    whirl = _of_onset("whirl", "'forward' | 'backward' | 'mixed' whirl of the onset mode (None: stable)")
    eigenvalue = _of_onset("eigenvalue", "lambda of the onset mode, Re(lambda) = 0 (None: stable)")
    frequency = _of_onset("frequency", "Whirl frequency Im(lambda) at the onset (None: stable)")

    @property
    def stable(self) -> bool:
        """True when no branch is unstable anywhere on the speed range."""
        return self.onset is None

    @property
    def growth_rates(self):
        """Re(lambda) of the tracked branches, (s, b), read-only (> 0: growing)."""
        return freeze(self.campbell.eigenvalues.real.copy())

    def _data(self):
        out = {"model": self.system.rotor.name, "max_speed": float(self.speeds[-1]),
               "onset_speed": self.onset_speed, "mode": self.mode, "branch": self.branch, "whirl": self.whirl,
               "frequency": self.frequency}
        scales = self.system.rotor.scales
        if self.onset is not None:
            out["whirl_frequency_ratio"] = self.frequency / self.onset_speed if self.onset_speed else None
            if scales is not None:
                from ..units import frequency_fields

                out["onset_speed_rad_s"] = float(scales.rad_per_s(self.onset_speed))
                out["onset_speed_rpm"] = float(scales.rpm(self.onset_speed))
                out.update({k: float(v) for k, v in frequency_fields("frequency", self.frequency, scales).items()})
        out["crossings"] = [{"speed": c.speed, "mode": c.mode, "branch": c.branch, "kind": c.kind,
                             "whirl": c.whirl, "frequency": c.frequency} for c in self.crossings]
        return out

    def _columns(self):
        return ["speed", "mode", "change", "whirl", "frequency", "branch"]

    def _rows(self):
        return [[c.speed, c.mode + 1, c.kind, c.whirl, c.frequency, c.branch + 1] for c in self.crossings]

    def summary(self) -> str:
        """One paragraph in words: stable over the range, or the onset speed (and rpm with scales), its
        mode, whirl and frequency.

        Returns
        -------
        str
            The paragraph.

        See Also
        --------
        ritzedu.stability
        """
        top = self.speeds[-1]
        scales = self.system.rotor.scales
        rpm = (lambda speed: f" = {scales.rpm(speed):.6g} rpm") if scales is not None else (lambda speed: "")
        if self.onset is None:
            return f"stable up to speed {top:g}{rpm(top)} (all modes have Re(lambda) <= 0)"
        where = "from the start of the range" if self.onset.kind == "unstable at start" else \
            f"at speed {self.onset_speed:.6g}{rpm(self.onset_speed)}"
        return f"unstable {where}: {self.onset.describe()}, Campbell branch {self.branch + 1}"

    def _title(self):
        return (f"Stability of {self.system.rotor.name!r} ({self.system.label}), speeds 0 to "
                f"{self.speeds[-1]:g}: {self.summary()}")

    def __str__(self):
        return self._title() + ("\n" + self.table() if self.crossings else "")

    def __repr__(self):
        return f"<StabilityResult onset_speed={self.onset_speed}>"

    def _repr_html_(self):
        from ..tables import html_table

        return html_table(self._columns(), self._rows(), caption=self.summary())

    def _plot(self, ax, **kwargs):
        """Re(lambda) of the branches against speed (see :func:`ritzedu.plotting.plot_stability`)."""
        from ..plotting.stability import plot_stability
        from .campbell import _checked_branches

        return plot_stability(self, ax=ax, **_checked_branches(kwargs, self.campbell.n_branches))


def _crossing(system, speed, branch, kind, lam, vec):
    ratio, label = classify_modes(system, vec[:, None])
    return Crossing(float(speed), int(branch), kind, complex(lam), str(label[0]), float(ratio[0]),
                    _mode_number(system, speed, lam))


@speed_arguments("max_speed", "speeds")
def stability(model, max_speed=50.0, count=201, speeds=None, basis=DEFAULT_BASIS, terms=DEFAULT_TERMS,
              tolerance=TOLERANCE, xtol=1e-10, **kwargs) -> StabilityResult:
    """Onset speed of instability of ``model`` (system, Rotor, file or example name).

    Branches are tracked over ``speeds`` (default ``linspace(0, max_speed, count)``) as in
    :func:`campbell`; each sign change of Re(lambda) is refined to ``xtol`` by Brent's method
    (``onset_crossing``). A mode counts as unstable when
    Re(lambda) > ``tolerance`` * max(1, abs(lambda)), so that the round-off of an undamped model
    is not an instability. Rigid-body branches are skipped. The mechanisms are those of
    docs/theory/stability.md: cross-coupled bearings, Eq. (11.1), and the circulatory term of
    internal damping, Eqs. (11.2)-(11.4).

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        The model: an assembled system, a Rotor, a TOML file or an example name (``"lee2002"``).
    max_speed : float or Speed, default 50.0
        Top of the default grid, > 0: dimensionless, or on a model with scales (SI) also in
        units: ``rz.rpm(4775)``, ``rz.rad_per_s(500)``, ``rz.hz(80)``, ``"500rad/s"`` (see
        :mod:`ritzedu.units`).
    count : int, default 201
        Number of speeds of the default grid, >= 2.
    speeds : str or sequence, optional
        An explicit grid (as in :func:`campbell`), dimensionless or in units.
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled (see :func:`assemble`).
    terms : int, default 10
        N, functions per displacement series, >= 1 (see :func:`assemble`).
    tolerance : float, default 1e-9
        Relative growth threshold, >= 0 (dimensionless).
    xtol : float, default 1e-10
        Absolute tolerance of each refined crossing speed (dimensionless).
    **kwargs
        Other :func:`assemble` keywords (``rotation_basis``, ``rotation_terms``, ``points``);
        refused for an already assembled system.

    Returns
    -------
    StabilityResult
        ``onset_speed`` (None when stable on the whole range; the first speed when unstable from
        the start), the onset ``mode``, ``branch``, ``whirl``, ``eigenvalue`` and ``frequency``,
        every ``crossings`` (onset or restabilising), ``growth_rates`` (s, b), ``stable``.

    Raises
    ------
    AnalysisError
        A negative ``tolerance``, or bad speeds (see :func:`campbell`).
    BudgetError
        The sweep would exceed the time or memory budget.
    UsageError, ModelFileError, RegistryError, BasisError
        A wrong keyword or ``model``, an unreadable model file, a bad basis (see :func:`assemble`).

    See Also
    --------
    stability_map : the onset speed over a model parameter.
    onset_speed_sensitivity : its derivative with respect to a parameter.
    campbell : the branches.

    Examples
    --------
    >>> import ritzedu as rz
    >>> f"{rz.stability('crosscoupled', max_speed=20, count=21, terms=6).onset_speed:.3f}"
    '10.024'
    >>> rz.stability("lee2002", max_speed=20, count=21, terms=6).onset_speed is None
    True
    """
    from .._validate import nonnegative
    from ..errors import AnalysisError

    tolerance = nonnegative("tolerance", tolerance, AnalysisError)
    result = campbell(model, speeds=speeds, basis=basis, terms=terms, max_speed=max_speed, count=count,
                      **kwargs)
    system, grid, lam = result.system, result.speeds, result.eigenvalues
    growth = np.where(result.rigid, -np.inf, lam.real - _growth_threshold(lam, tolerance))
    crossings, vectors = [], {}

    def vectors_at(i):
        if i not in vectors:
            vectors[i] = result.vectors_at(i)
        return vectors[i]

    for k in range(result.n_branches):
        g = growth[:, k]
        if g[0] > 0:
            crossings.append(_crossing(system, grid[0], k, "unstable at start", lam[0, k], vectors_at(0)[:, k]))
        for i in np.nonzero((g[:-1] > 0) != (g[1:] > 0))[0]:
            if result.rigid[i, k] or result.rigid[i + 1, k]:
                continue
            ref = vectors_at(i + 1)[:, k]
            level = float(_growth_threshold(lam[i + 1, k], tolerance))
            a, b = grid[i], grid[i + 1]
            onset = g[i + 1] > 0
            got = onset_crossing(system, a, b, ref, xtol, threshold=level, reference_eigenvalue=lam[i + 1, k])
            if got is not None:
                root = got[0]
            elif onset:  # the tracked identity changed inside the interval: use all modes
                root = _refine_onset(system, a, b, tolerance, xtol)
            else:
                continue
            lam_r, vec_r = follow(system, root, ref, lam[i + 1, k])
            crossings.append(_crossing(system, root, k, "onset" if onset else "restabilising", lam_r, vec_r))
    return StabilityResult(result, crossings, tolerance)


# ----------------------------------------------------------------------------- map
def _setter(parameter):
    from ..model.edit import with_parameter

    if callable(parameter):
        return parameter, getattr(parameter, "__name__", "parameter")
    if isinstance(parameter, str):
        parameter = {parameter: 1.0}
    if not isinstance(parameter, dict) or not parameter:
        raise TypeError(f"parameter = {parameter!r}: expected a path like 'bearings[0].kyz', a dict "
                        "{path: factor}, or a function (rotor, value) -> rotor")
    items = [(path, float(factor)) for path, factor in parameter.items()]

    def apply(rotor, value):
        for path, factor in items:
            rotor = with_parameter(rotor, path, factor * value)
        return rotor

    label = ", ".join(path if factor == 1.0 else f"{path} (x {factor:g})" for path, factor in items)
    return apply, label


class StabilityMap(Result):
    """Stability over a grid of one parameter's ``values`` (p,) and ``speeds`` (s,).

    Made by :func:`~ritzedu.stability_map` (theory: docs/theory/stability.md); dimensionless;
    the arrays are read-only.

    Attributes
    ----------
    parameter : str
        Label of the swept parameter.
    values : ndarray of float, shape (p,)
        Parameter values.
    speeds : ndarray of float, shape (s,)
        Spin speeds.
    max_real : ndarray of float, shape (p, s)
        Largest Re(lambda) over the non-rigid modes (the growth rate).
    stable : ndarray of bool, shape (p, s)
        True where no mode grows.
    onset_speeds : ndarray of float, shape (p,)
        Onset speed at each value, refined by Brent's method; NaN when stable over the whole
        range (the first speed when unstable from the start).
    onset_whirl : ndarray of str, shape (p,)
        Whirl of the mode that goes unstable (``""`` when none).

    See Also
    --------
    ritzedu.stability_map : computes it.
    ritzedu.plotting.plot_stability_map : what ``plot()`` draws.

    Examples
    --------
    >>> import ritzedu as rz
    >>> skew = {"bearings[*].kyz[1]": 1, "bearings[*].kzy[1]": -1}
    >>> result = rz.stability_map("crosscoupled", skew, [15, 25], max_speed=20, count=11, terms=6)
    >>> result.stable.shape, [str(w) for w in result.onset_whirl]
    ((2, 11), ['forward', 'forward'])
    """

    def __init__(self, parameter, values, speeds, max_real, stable, onset_speeds, onset_whirl, label):
        self.parameter = parameter
        self.values, self.speeds, self.max_real, self.stable, self.onset_speeds = freeze(
            values, speeds, max_real, stable, onset_speeds)
        self.onset_whirl = list(onset_whirl)
        self.label = label

    def _data(self):
        return {"parameter": self.parameter, "values": self.values, "speeds": self.speeds,
                "max_real": self.max_real, "onset_speeds": self.onset_speeds,
                "onset_whirl": [w or None for w in self.onset_whirl]}

    def _rows(self):
        return [[float(v), "stable" if np.isnan(s) else float(s), w or "-"]
                for v, s, w in zip(self.values, self.onset_speeds, self.onset_whirl)]

    def _columns(self):
        return [self.parameter, "onset speed", "whirl"]

    def _title(self):
        return f"Stability map of {self.label}: {self.parameter} x speed 0 to {self.speeds[-1]:g}"

    def __repr__(self):
        return f"<StabilityMap {self.parameter}: {self.values.size} values x {self.speeds.size} speeds>"

    def _plot(self, ax, **kwargs):
        """Growth rate over (speed, parameter) with the stability boundary
        (see :func:`ritzedu.plotting.plot_stability_map`)."""
        from ..plotting.stability import plot_stability_map

        return plot_stability_map(self, ax=ax, **kwargs)


def _assembler(model, basis, terms, kwargs):
    from ..assembly import RitzSystem, assemble
    from ..model import load

    if isinstance(model, RitzSystem):
        names, sizes = model.basis_names, model.sizes
        return model.rotor, lambda rotor: assemble(rotor, names["v"], sizes["v"], rotation_basis=names["alpha"],
                                                   rotation_terms=sizes["alpha"], **kwargs)
    return load(model), lambda rotor: assemble(rotor, basis, terms, **kwargs)


@speed_arguments("speeds", "max_speed")
def stability_map(model, parameter, values, speeds=None, max_speed=50.0, count=101, basis=DEFAULT_BASIS,
                  terms=DEFAULT_TERMS, tolerance=TOLERANCE, xtol=1e-8, **kwargs) -> StabilityMap:
    """Growth rate and onset speed over a grid of ``parameter`` values and speeds.

    For each value the rotor is changed, reassembled, and at every speed the largest Re(lambda)
    over the non-rigid modes is the growth rate; the first unstable speed is refined by Brent's
    method to ``xtol``. A mode counts as unstable when Re(lambda) > ``tolerance`` *
    max(1, abs(lambda)). The mechanisms: docs/theory/stability.md, Eqs. (11.1)-(11.4).

    Parameters
    ----------
    model : Rotor, str, path-like or RitzSystem
        A Rotor, file, example name or RitzSystem (whose basis and sizes are then kept).
    parameter : str, dict or callable
        A path (``"bearings[0].kyz"``, ``"bearings[*].kyz"``, ``"shaft.internal_damping"``; see
        ``ritzedu.model.edit``), a dict ``{path: factor}`` setting several fields from one
        value (e.g. ``{"bearings[*].kyz": 1, "bearings[*].kzy": -1}`` for a skew cross-coupling
        q), or a function ``(rotor, value) -> rotor``.
    values : sequence of float
        The parameter values (in the parameter's own dimensionless units).
    speeds : str or sequence, optional
        The speed grid (as in :func:`campbell`); default ``linspace(0, max_speed, count)``.
        ``speeds`` and ``max_speed`` are dimensionless, or on a model with scales (SI) also in
        units: ``rz.rpm(4775)``, ``rz.rad_per_s(500)``, ``rz.hz(80)``, ``"500rad/s"`` (see
        :mod:`ritzedu.units`).
    max_speed : float or Speed, default 50.0
        Top of the default grid, > 0.
    count : int, default 101
        Speeds of the default grid, >= 2.
    basis : str or BasisFamily, default "free-free-eb"
        Basis family for a model that is not a RitzSystem.
    terms : int, default 10
        N, functions per displacement series.
    tolerance : float, default 1e-9
        Relative growth threshold (dimensionless), >= 0.
    xtol : float, default 1e-8
        Tolerance of each refined onset speed (dimensionless).
    **kwargs
        Other :func:`assemble` keywords.

    Returns
    -------
    StabilityMap
        ``values`` (p,), ``speeds`` (s,), ``max_real`` (p, s) growth rates, ``stable`` (p, s),
        ``onset_speeds`` (p,) (NaN when stable over the whole range; the first speed when
        unstable from the start) and ``onset_whirl``; ``.plot()``.

    Raises
    ------
    AnalysisError
        ``values`` not numbers, or bad speeds.
    TypeError
        ``parameter`` is neither a path, a dict nor a function.
    ModelError
        A path naming no parameter, or a value the model refuses.
    BudgetError
        The map would exceed the sweep budget.

    See Also
    --------
    stability : one model's onset speed.
    onset_speed_sensitivity : the slope of the onset speed.

    Examples
    --------
    >>> import ritzedu as rz
    >>> skew = {"bearings[*].kyz[1]": 1, "bearings[*].kzy[1]": -1}  # kyz = -kzy at the speed 50 grid point
    >>> result = rz.stability_map("crosscoupled", skew, [15, 25], max_speed=20, count=11, terms=6)
    >>> [f"{s:.3f}" for s in result.onset_speeds], result.max_real.shape
    (['16.713', '10.024'], (2, 11))
    """
    from .campbell import speed_grid

    rotor, build = _assembler(model, basis, terms, kwargs)
    apply, plabel = _setter(parameter)
    from .budget import check_sweep

    try:
        values = np.asarray(values, dtype=float).ravel()
    except (TypeError, ValueError):
        from ..errors import AnalysisError

        raise AnalysisError(f"values = {values!r}: expected a sequence of numbers for {plabel}") from None
    grid = speed_grid(speeds, max_speed, count)
    check_sweep(f"a stability map of {values.size} values x {grid.size} speeds", values.size * grid.size,
                build(rotor).n)
    max_real = np.empty((values.size, grid.size))
    stable = np.empty((values.size, grid.size), dtype=bool)
    onset = np.full(values.size, np.nan)
    whirl = [""] * values.size
    for i, value in enumerate(values):
        system = build(apply(rotor, float(value)))
        growth = np.array([_growth(system, s, tolerance) for s in grid])
        max_real[i], stable[i] = growth[:, 0], growth[:, 1] <= 0
        unstable = np.nonzero(~stable[i])[0]
        if unstable.size:
            j = unstable[0]
            onset[i] = grid[0] if j == 0 else _refine_onset(system, grid[j - 1], grid[j], tolerance, xtol)
            whirl[i] = _most_unstable_mode(system, onset[i] + (xtol if j else 0.0))[1]
    return StabilityMap(plabel, values, grid, max_real, stable, onset, whirl, rotor.name)
