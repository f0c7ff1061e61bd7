"""Critical speeds: crossings of tracked branches with the order * Omega lines
(theory: docs/theory/state_space.md).

A critical speed of order n is a spin speed Omega at which a branch's whirl frequency
Im(lambda_j(Omega)) equals n Omega (n = 1: the 1X synchronous line). Sign changes of
Im(lambda_j) - n Omega on the Campbell grid bracket the roots; each is refined to ``xtol``
(default 1e-10) in speed by :func:`~ritzedu.analysis.crossing.critical_crossing`, the branch
being re-identified at every trial speed by its eigenvector (MAC). A grid interval where the
gap comes within a grid step (times n) of zero is searched on PIECES = 4 pieces, the mode
followed by its eigenvector: two crossings inside one interval show no sign change at its ends
(a branch dipping below the line and back, e.g. under a bearing that stiffens with speed). A sign
change that the mode followed from the interval's start does not resolve (that mode became
another inside the interval: a forward and a backward mode of a heavy disk, close in frequency,
change character there) is searched again from the mode at the interval's end, followed back in
RESCUE_PIECES = 8 steps, so that no sign change of the grid is dropped unrefined.

What counts as a critical speed (the rule):

* a mode whose damping ratio zeta = -Re(lambda)/|lambda| is >= ``OVERDAMPED_RATIO`` = 0.9 at
  the crossing is overdamped or nearly so (e.g. a high series mode made overdamped by
  internal damping): it has no resonance and is left out unless ``all_modes=True``;
* a rigid-body mode (no stiffness within round-off, see
  :func:`~ritzedu.analysis.eigen.rigid_body_mask`) is never a critical speed: its crossings of
  the 1X line near zero speed are round-off, and their number would depend on the basis.

Each critical speed reports an amplification factor, how strongly an unbalance excites the
mode there (API 684): ``1/(2 zeta)`` from the damping ratio (``amplification_source =
"1/(2 zeta)"``), or the value from the half-power points of a resolved unbalance response
attached with :func:`with_amplification`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from .._api import speed_arguments
from ..results import DEFAULT_BASIS, DEFAULT_TERMS, Result
from .eigen import classify_modes, damping_ratio, log_decrement

__all__ = ["OVERDAMPED_RATIO", "CriticalSpeed", "CriticalSpeeds", "critical_speed", "critical_speeds",
           "find_critical_speeds", "with_amplification"]

#: a mode with damping ratio >= this at its crossing is not a critical speed (unless all_modes)
OVERDAMPED_RATIO = 0.9
#: the amplification source when only the damping ratio is known
FROM_DAMPING = "1/(2 zeta)"


@dataclass(frozen=True)
class CriticalSpeed:
    """One critical speed (dimensionless), with the mode's properties there.

    ``branch`` is the 0-based Campbell branch; ``amplification_factor`` is 1/(2 zeta) (inf for
    an undamped or unstable mode) unless a response-based value was attached, and
    ``amplification_source`` says which.
    """

    speed: float
    order: int
    branch: int
    eigenvalue: complex
    log_decrement: float
    damping_ratio: float
    whirl: str
    whirl_ratio: float
    amplification_factor: float = math.inf
    amplification_source: str = FROM_DAMPING
    #: |Re lambda| within its round-off bound ``roundoff`` (0 for a conservative rotor: exact):
    #: log decrement and damping ratio are then reported as 0 (neutral within round-off)
    neutral: bool = False
    roundoff: float = 0.0

    @property
    def frequency(self) -> float:
        """The whirl frequency Im(lambda) at the crossing (dimensionless; order * speed)."""
        return self.eigenvalue.imag

    @property
    def overdamped(self) -> bool:
        """True when the damping ratio is >= ``OVERDAMPED_RATIO`` (no resonance)."""
        return self.damping_ratio >= OVERDAMPED_RATIO


def critical_speed(system, speed, order, branch, eigenvalue, vector) -> CriticalSpeed:
    """The one builder of a :class:`CriticalSpeed` record from a refined crossing."""
    from .eigen import _solver_error, conservative

    lam = complex(eigenvalue)
    if conservative(system, speed):  # exactly imaginary (see conservative)
        lam, bound = complex(0.0, lam.imag), 0.0
    else:  # the solver's backward error (a refined crossing carries no condition number: taken as 1)
        bound = float(_solver_error(system, speed, np.full(2 * system.n, lam)))
    neutral = abs(lam.real) <= bound
    zeta = 0.0 if neutral else float(damping_ratio(lam))
    decrement = 0.0 if neutral else float(log_decrement(lam))
    ratio, label = classify_modes(system, np.asarray(vector)[:, None])
    return CriticalSpeed(float(speed), int(order), int(branch), lam, decrement, zeta,
                         str(label[0]), float(ratio[0]), 1.0 / (2.0 * zeta) if zeta > 0 else math.inf,
                         neutral=bool(neutral), roundoff=bound)


class CriticalSpeeds(Result, Sequence):
    """The :class:`CriticalSpeed` s of a model in ascending speed: a read-only sequence
    (``len``, iteration, indexing) with the result protocol (table, JSON, HTML).

    Made by :func:`~ritzedu.find_critical_speeds` or :meth:`CampbellResult.critical_speeds
    <ritzedu.analysis.campbell.CampbellResult.critical_speeds>` (theory: docs/theory/whirl.md;
    the rule of what counts is in the module docstring). Speeds are dimensionless;
    :meth:`speeds_in` converts them.

    Parameters
    ----------
    items : iterable of CriticalSpeed
        The critical speeds (sorted by speed here).
    system : RitzSystem
        The model they belong to.

    Attributes
    ----------
    speeds : ndarray of float, shape (k,)
        The critical speeds, ascending.
    scales : Scales or None
        The rotor's scales (None: dimensionless only).

    See Also
    --------
    ritzedu.find_critical_speeds : computes them.
    ritzedu.critical_speeds_with_errors : with convergence error estimates.

    Examples
    --------
    >>> import ritzedu as rz
    >>> critical = rz.find_critical_speeds("lee2002", max_speed=20, terms=6)
    >>> print(critical)
    Critical speeds of 'lee2002' (free-free-eb N=6)
    #    speed    rad/s      rpm  log dec.  damping ratio  amplification     whirl
    -  -------  -------  -------  --------  -------------  -------------  --------
    1  4.04882  2530.51  24164.6  0.021162     0.00336802        148.455  backward
    2  4.19342  2620.88  25027.6  0.011327     0.00180274        277.356   forward
    >>> len(critical), critical[0].whirl, [f"{s:.0f}" for s in critical.speeds_in("rpm")]
    (2, 'backward', ['24165', '25028'])
    """

    def __init__(self, items, system):
        self._items = tuple(sorted(items, key=lambda c: c.speed))
        self.system = system

    def __len__(self):
        return len(self._items)

    def __getitem__(self, index):
        if isinstance(index, slice):
            return type(self)(self._items[index], self.system)
        return self._items[index]

    def __eq__(self, other):
        return tuple(self) == tuple(other) if isinstance(other, Sequence) else NotImplemented

    __hash__ = None

    @property
    def speeds(self):
        """The critical speeds, ascending (dimensionless, ndarray of float)."""
        return np.array([c.speed for c in self], dtype=float)

    @property
    def scales(self):
        """The rotor's :class:`~ritzedu.Scales`, or None."""
        return self.system.rotor.scales

    def speeds_in(self, unit: str):
        """Critical speeds in ``"rad/s"``, ``"Hz"`` or ``"rpm"`` (needs the rotor's scales).

        Parameters
        ----------
        unit : str
            ``"rad/s"``, ``"Hz"``, ``"rpm"`` or ``"dimensionless"``.

        Returns
        -------
        ndarray of float
            The speeds in that unit.

        Raises
        ------
        AnalysisError
            Another unit, or a rotor without scales.
        """
        from .modal import convert

        return convert(self.speeds, self.scales, unit)

    def _row(self, c, speed=None):
        """One critical speed's JSON row (``speed`` overrides ``c.speed``, e.g. by an estimate's)."""
        speed = c.speed if speed is None else speed
        row = {"speed": speed, "log_decrement": c.log_decrement, "damping_ratio": c.damping_ratio,
               "whirl": c.whirl, "amplification_factor": c.amplification_factor,
               "amplification_source": c.amplification_source, "neutral": c.neutral, "roundoff": c.roundoff}
        if c.order != 1:
            row["order"] = c.order
        from ..units import speed_fields

        row.update({k: float(v) for k, v in speed_fields("speed", speed, self.scales).items()})
        return row

    def _data(self):
        return [self._row(c) for c in self]

    def to_dict(self):
        """The rows as strict JSON data: a list of dicts (speed, log_decrement, damping_ratio,
        whirl, amplification_factor, amplification_source, neutral and roundoff (see
        :class:`CriticalSpeed`), order when not 1; speed_rad_s and
        speed_rpm when the model has scales).

        Returns
        -------
        list of dict
            One dict per critical speed, JSON-serializable.
        """
        from ..results import jsonable

        return jsonable(self._data())

    def _columns(self):
        head = ["#", "speed", "log dec.", "damping ratio", "amplification", "whirl"]
        if self.scales is not None:
            head[2:2] = ["rad/s", "rpm"]
        if any(c.order != 1 for c in self):
            head.insert(1, "order")
        return head

    def _rows(self):
        rows = []
        for i, c in enumerate(self):
            row = [i + 1, c.speed, c.log_decrement, c.damping_ratio, c.amplification_factor, c.whirl]
            if self.scales is not None:
                row[2:2] = [float(self.scales.rad_per_s(c.speed)), float(self.scales.rpm(c.speed))]
            if any(d.order != 1 for d in self):
                row.insert(1, f"{c.order}X")
            rows.append(row)
        return rows

    def _title(self):
        from .modal import neutral_note

        title = f"Critical speeds of {self.system.rotor.name!r} ({self.system.label})"
        exact = bool(len(self)) and all(c.neutral and c.roundoff == 0.0 for c in self)
        return title + neutral_note(exact, np.array([c.neutral for c in self], dtype=bool),
                                    np.array([c.roundoff for c in self]))

    def __repr__(self):
        return f"<CriticalSpeeds {[round(c.speed, 6) for c in self]}>"


def with_amplification(critical, peaks, source="half-power points", match=0.02) -> CriticalSpeeds:
    """``critical`` with the amplification factors of resolved response peaks attached.

    ``peaks``: items with ``speed`` and ``amplification_factor`` (attributes or dict keys),
    e.g. from the half-power points of an unbalance response. Each critical speed takes the
    factor of the peak nearest in speed within a relative ``match``; the others keep 1/(2 zeta).
    """
    def get(p, key):
        return p[key] if isinstance(p, dict) else getattr(p, key)

    found = [(float(get(p, "speed")), float(get(p, "amplification_factor"))) for p in peaks]
    out = []
    for c in critical:
        near = [(abs(s - c.speed), f) for s, f in found if abs(s - c.speed) <= match * max(c.speed, 1e-300)]
        if near:
            c = replace(c, amplification_factor=min(near)[1], amplification_source=source)
        out.append(c)
    return type(critical)(out, critical.system)


def critical_speeds(result, orders=(1,), branches=None, xtol=1e-10, all_modes=False) -> CriticalSpeeds:
    """Critical speeds from a :class:`~ritzedu.analysis.campbell.CampbellResult`.

    Overdamped modes (damping ratio >= OVERDAMPED_RATIO) are left out unless ``all_modes``;
    rigid-body branches are always left out (see the module docstring).
    """
    from ..errors import AnalysisError
    from .crossing import critical_crossing

    system, speeds = result.system, result.speeds
    found, vectors = [], {}
    from .._api import index
    from .._validate import flag, positive
    from ..errors import UsageError

    xtol, all_modes = positive("xtol", xtol, UsageError), flag("all_modes", all_modes)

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
            roots = []
            for i, j in _intervals(g, speeds, order):
                if result.rigid[i:j + 1, k].any():
                    continue
                if i not in vectors:
                    vectors[i] = result.vectors_at(i)
                hits = 0
                for a, b, ref, lam, ga, gb in _pieces(system, speeds, g, i, j, vectors[i][:, k],
                                                     result.eigenvalues[i, k], order):
                    got = critical_crossing(system, a, b, ref, order, xtol, lam, guess=a + (b - a) * ga / (ga - gb))
                    if got is None:
                        continue  # identity changed inside the interval
                    hits += 1
                    if any(abs(got[0] - r) <= 1e-9 * max(1.0, r) for r in roots):
                        continue  # a root already found
                    roots.append(got[0])
                    c = critical_speed(system, got[0], order, k, got[1], got[2])
                    if all_modes or not c.overdamped:
                        found.append(c)
                if hits or not g[i] * g[j] < 0:
                    continue
                # the grid branch changes sign here, but the mode followed from speeds[i] did not cross:
                # it turned into another mode inside the interval. Search again from the other end
                if j not in vectors:
                    vectors[j] = result.vectors_at(j)
                for got in _rescue(system, speeds, g, i, j, (result.eigenvalues[i, k], vectors[i][:, k]),
                                   (result.eigenvalues[j, k], vectors[j][:, k]), order, xtol):
                    if any(abs(got[0] - c.speed) <= 1e-9 * max(1.0, c.speed) and c.order == order for c in found):
                        continue  # found on another branch (the grid's tracking swapped the two)
                    roots.append(got[0])
                    c = critical_speed(system, got[0], order, k, got[1], got[2])
                    if all_modes or not c.overdamped:
                        found.append(c)
    return CriticalSpeeds(found, system)


#: steps in which a mode is followed across a grid interval whose sign change the first search left
#: unresolved (:func:`_rescue`)
RESCUE_PIECES = 8


def _rescue(system, speeds, g, i, j, start, end, order, xtol):
    """The crossings in [speeds[i], speeds[j]] of a grid sign change that the search from speeds[i]
    did not resolve: the mode followed from speeds[i] by its eigenvector became another mode inside
    the interval (two modes near each other in frequency, a forward and a backward one of a heavy disk
    on anisotropic bearings, change character there; found on random heavy-disk rotors at the
    default grid). The grid's mode at speeds[j] (``end``: eigenvalue, vector) is followed back to
    speeds[i] in RESCUE_PIECES steps, then the mode at speeds[i] (``start``) forward in as many; the
    sign changes of the followed gaps are refined. Yields ``(speed, eigenvalue, vector)``."""
    from .crossing import critical_crossing, sign_brackets
    from .tracking import follow

    for (lam0, vec0), g0, t in ((end, g[j], np.linspace(speeds[j], speeds[i], RESCUE_PIECES + 1)),
                                (start, g[i], np.linspace(speeds[i], speeds[j], RESCUE_PIECES + 1))):
        states, gaps = [(lam0, vec0)], [g0]
        for s in t[1:]:
            lam, vec = follow(system, s, states[-1][1], states[-1][0])
            states.append((lam, vec))
            gaps.append(lam.imag - order * s)
        hits = []
        for p, q in sign_brackets(gaps):
            a, b = sorted((t[p], t[q]))
            ga, gb = (gaps[p], gaps[q]) if t[p] < t[q] else (gaps[q], gaps[p])
            got = critical_crossing(system, a, b, states[p][1], order, xtol, states[p][0],
                                    guess=a + (b - a) * ga / (ga - gb))
            if got is not None:
                hits.append(got)
        if hits:
            yield from hits
            return


#: widest step of a critical-speed search grid (dimensionless speed): find_critical_speeds'
#: default grid at max_speed 50; the command line's 0.5 missed a critical speed it found
SEARCH_STEP = 0.25


def search_count(max_speed) -> int:
    """Speeds of the search grid over [0, ``max_speed``]: at least 201, at most :data:`SEARCH_STEP`
    apart (one rule for the command line, the sensitivities and the studies' continuation)."""
    return max(201, int(float(max_speed) / SEARCH_STEP) + 1)


#: a grid interval where a branch comes within this many grid steps (times the order) of the
#: order x Omega line is searched on a finer local grid: two crossings inside one interval (a
#: branch dipping below the line and back) show no sign change at its ends
NEAR_STEPS = 1.0
#: pieces of such an interval (each needs one eigen-solution)
PIECES = 4


def _intervals(g, speeds, order):
    """``(i, j)`` grid intervals to search on one branch: every sign change (:func:`sign_brackets`)
    and every interval where the gap comes within NEAR_STEPS grid steps of zero (a possible pair of
    crossings inside it), in ascending speed."""
    from .crossing import sign_brackets

    out = set(sign_brackets(g))
    h = np.diff(speeds)
    with np.errstate(invalid="ignore"):
        near = np.minimum(np.abs(g[:-1]), np.abs(g[1:])) < NEAR_STEPS * order * h
    covered = {i for a, b in out for i in range(a, b)}
    out |= {(int(i), int(i) + 1) for i in np.flatnonzero(near) if i not in covered}
    return sorted(out)


def _pieces(system, speeds, g, i, j, vector, eigenvalue, order):
    """Brackets ``(a, b, reference vector, eigenvalue, gap at a, gap at b)`` of the branch's crossings
    in the grid interval [speeds[i], speeds[j]]: the interval itself when it is a sign change of a
    clean sample (j > i + 1: zeros inside) or of an overdamped mode (no critical speed: no finer
    search), else its sign changes on PIECES pieces, the mode being followed from speeds[i] by
    its eigenvector."""
    from .crossing import sign_brackets
    from .tracking import follow

    if j > i + 1 or damping_ratio(eigenvalue) >= OVERDAMPED_RATIO:  # an overdamped mode: no finer search
        return [(speeds[i], speeds[j], vector, eigenvalue, g[i], g[j])] if g[i] * g[j] < 0 else []
    t = np.linspace(speeds[i], speeds[j], PIECES + 1)
    states, gaps = [(eigenvalue, vector)], [g[i]]
    for s in t[1:-1]:
        lam, vec = follow(system, s, states[-1][1], states[-1][0])
        states.append((lam, vec))
        gaps.append(lam.imag - order * s)
    states.append(states[-1])
    gaps.append(g[j])
    return [(t[p], t[q], states[p][1], states[p][0], gaps[p], gaps[q]) for p, q in sign_brackets(gaps)]


@speed_arguments("max_speed")
def find_critical_speeds(model, max_speed=50.0, count=201, orders=(1,), basis=DEFAULT_BASIS, terms=DEFAULT_TERMS,
                         speeds=None, all_modes=False, **kwargs) -> CriticalSpeeds:
    """Critical speeds of ``model`` up to ``max_speed``.

    The speeds where a whirl frequency equals order * Omega (theory: docs/theory/whirl.md,
    Eq. (8.3) for order 1): the branches of :func:`campbell` are bracketed on the grid and each
    crossing refined by a root search on the tracked branch. Overdamped modes are left out unless
    ``all_modes``; rigid-body branches always.

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        The model: an assembled system, a Rotor, a TOML file or an example name (``"lee2002"``).
    max_speed : float or Speed, default 50.0
        Top of the speed range, > 0: dimensionless, or on a model with scales (SI) also in units:
        ``rz.rpm(4775)``, ``rz.rad_per_s(500)``, ``rz.hz(80)``, ``"500rad/s"`` (see
        :mod:`ritzedu.units`).
    count : int, default 201
        Number of speeds of the bracketing grid, >= 2.
    orders : sequence of int, default (1,)
        Excitation orders (whole numbers >= 1): 1 for the synchronous 1X line, 2 for 2X, ...
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled (see :func:`assemble`).
    terms : int, default 10
        N, functions per displacement series, >= 1 (see :func:`assemble`).
    speeds : str or sequence, optional
        An explicit bracketing grid instead of ``max_speed`` and ``count`` (as in :func:`campbell`).
    all_modes : bool, default False
        Keep crossings of overdamped modes as well.
    **kwargs
        Other :func:`assemble` keywords (``rotation_basis``, ``rotation_terms``, ``points``);
        refused for an already assembled system.

    Returns
    -------
    CriticalSpeeds
        A read-only sequence of :class:`~ritzedu.analysis.CriticalSpeed` in ascending speed, each
        with ``speed``, ``order``, ``branch``, ``eigenvalue``, ``log_decrement``,
        ``damping_ratio``, ``whirl`` and ``amplification_factor``; ``.table()``, ``.to_dict()``.

    Raises
    ------
    AnalysisError
        An order that is not a whole number >= 1, or bad speeds (see :func:`campbell`).
    BudgetError
        The Campbell sweep underneath would exceed the time or memory budget.
    UsageError, ModelFileError, RegistryError, BasisError
        A wrong keyword or ``model``, an unreadable model file, a bad basis (see :func:`assemble`).

    See Also
    --------
    campbell : the branches they come from.
    critical_mode_shapes : the mode shapes at the critical speeds.
    critical_speeds_with_errors : with a convergence error estimate.

    Examples
    --------
    >>> import ritzedu as rz
    >>> critical = rz.find_critical_speeds("lee2002", max_speed=20, count=21, terms=6)
    >>> [(f"{c.speed:.3f}", c.whirl) for c in critical]
    [('4.049', 'backward'), ('4.193', 'forward')]
    """
    from .campbell import campbell

    return campbell(model, speeds=speeds, basis=basis, terms=terms, max_speed=max_speed, count=count,
                    **kwargs).critical_speeds(orders=orders, all_modes=all_modes)
