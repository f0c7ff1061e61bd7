"""Adaptive speed sweeps that resolve every resonance of the steady unbalance response.

The speeds are chosen in four steps, all solved by the direct route (Eq. 37,
theory: docs/theory/unbalance.md):

1. a coarse uniform grid of ``coarse`` speeds over [start, stop];
2. around every pole Omega* of the response (:func:`~ritzedu.response.poles.synchronous_poles`:
   the damped critical speeds, every mode included), speeds Re Omega* + t |Im Omega*| with
   t = 0, +-0.5, ..., +-3, then growing geometrically until they meet the coarse spacing
   (|Im Omega*| is half the half-power bandwidth of a lightly damped mode);
3. each interior local maximum of |v| and |w| at the station ``at`` is refined by
   bisection of its bracket (the best sample keeps its two neighbours) until both sides
   are at most ``rtol`` times the speed long, and the best sample exceeds both neighbours
   by at most ``rtol`` of its value, the two sides within a factor 2 of each other: for a
   locally parabolic maximum the true peak then exceeds the reported sample by at most
   ``rtol`` of it. The speed is then certified against round-off: the nearest samples on
   either side lying more than twice the solve's round-off bound below the peak (see
   ``_Curve.roundoff``) enclose the exact maximum, and their farther distance is the peak's
   ``speed_error``; a peak whose ``speed_error`` exceeds ``rtol`` times its speed (the top
   is flat within round-off) is reported with ``refined`` False;
4. the half-power speeds of each peak are found by bracketed root-finding on the same
   curve, and speeds 0.25 bandwidth apart are added across +-3 bandwidths, so the curve
   can be drawn through the peak. Steps 3-4 repeat for any local maximum the new
   speeds reveal.

The speeds solved are counted against the budgets (:mod:`ritzedu._budget`: speeds per
sweep, memory, work): where round-off dominates the response (a damping so heavy that the
dynamic stiffness is ill-conditioned) every new sample can show a new maximum, and the
sweep is refused with a :class:`~ritzedu.errors.BudgetError` instead of running on.

Every speed solved along the way is part of the returned curve; each refined peak is
one of its samples. An undamped pole (|Im Omega*| <= 1e-12 Re Omega*) has an infinite peak:
the speeds approach it geometrically (to 1e-6 of the coarse spacing) and its peak is
reported with magnitude inf at Re Omega*, without half-power points. Everything is
dimensionless.
"""

from __future__ import annotations

import numpy as np

from .peaks import NAMES, NOISE, PROMINENCE, Peak, local_maxima
from .poles import synchronous_poles

__all__ = ["adaptive_sweep", "pole_speeds"]

_INNER = np.arange(0.5, 3.01, 0.5)  # multiples of |Im Omega*| (bandwidth / 2) near a pole
_DRAW = (3.0, 0.25)  # around a peak: +-3 bandwidths, speeds at most 0.25 bandwidth apart
_ROUNDS = 4
#: a pole this close to the real axis (relative) is undamped: its peak is infinite
_UNDAMPED = 1e-12


#: undamped poles are approached to spacing 2^-_APPROACH; maxima closer than twice that are the pole's
_APPROACH = 20


def _undamped(pole):
    return abs(pole.imag) <= _UNDAMPED * abs(pole.real)


def pole_speeds(poles, start, stop, spacing):
    """Speeds clustered around each pole (step 2 above): ``(k,)`` float, unsorted."""
    out = []
    for p in poles:
        half = abs(p.imag)
        if _undamped(p):  # an infinite peak: approach it geometrically, never solve at it
            out.extend(p.real + spacing * np.outer([-1.0, 1.0], 0.5 ** np.arange(1, _APPROACH + 1)).ravel())
            continue
        out.append(p.real)
        if half >= spacing:
            continue
        t = list(_INNER) + [4.0, 5.0, 6.0, 8.0]
        while t[-1] * half < spacing:
            t.append(1.5 * t[-1])
        t = np.array(t)
        out.extend(p.real - half * t)
        out.extend(p.real + half * t)
    s = np.array(out, dtype=float)
    return s[(s > start) & (s < stop)]


def _fill(speeds, regions, start, stop):
    """Speeds to add so that each region (bandwidth, centre), narrowest first, is sampled at most
    0.25 bandwidth apart across +-3 bandwidths: ``(k,)`` float."""
    s = np.asarray(speeds)
    added = []
    for bw, c in regions:
        reach, step = _DRAW[0] * bw, _DRAW[1] * bw
        lo, hi = max(start, c - reach), min(stop, c + reach)
        inside = s[(s > lo) & (s < hi)]
        pts = np.concatenate([[lo], inside, [hi]])
        new = [np.linspace(a, b, int(np.ceil((b - a) / step)) + 1)[1:-1] for a, b in zip(pts[:-1], pts[1:])
               if b - a > step]
        ends = [e for e in (lo, hi) if np.min(np.abs(s - e)) > 0.5 * step]
        new = np.concatenate(new + [np.array(ends)]) if new or ends else np.empty(0)
        if new.size:
            added.append(new)
            s = np.union1d(s, new)
    return np.concatenate(added) if added else np.empty(0)


class _Curve:
    """The direct solution at every speed solved so far, with |v| and |w| at one station.

    Speeds solved while root-finding the half-power points are *probes*: part of the curve, but
    left out when local maxima are sought (clustered within a few ulps, their round-off could
    pass for maxima at very light damping).
    """

    def __init__(self, system, Q0, at, span=(0.0, 1.0)):
        from .unbalance import direct_response

        self._solve = lambda s: direct_response(system, s, Q0)
        self._system, self._Q0 = system, Q0
        sl = system.slices
        self._rows = {name: (sl[name], system.field_values(np.array([at]), name)[0]) for name in NAMES}
        self._speeds, self._q, self._probe = [], [], []
        self._count, self._n, self._span = 0, system.n, span

    def _check_budget(self, more):
        """Refuse to solve beyond the speeds-per-sweep, memory and work budgets. The refinement
        stops by itself on a smooth curve; on one that round-off dominates (a damping so heavy
        that the dynamic stiffness is ill-conditioned) every sample can show a new maximum."""
        from .._budget import max_memory, max_speeds
        from ..analysis.budget import limits
        from ..errors import BudgetError

        total = self._count + more
        limit_speeds, (limit_bytes, limit_flops) = max_speeds(), (max_memory(), limits()[1])
        over = [(total > limit_speeds, f"{limit_speeds} speeds per sweep",
                 "RITZEDU_SPEEDS_LIMIT, or ritzedu --max-speeds N"),
                (total * 16.0 * (self._n + 4) > limit_bytes, f"memory of {limit_bytes / 2 ** 20:.3g} MiB",
                 "RITZEDU_MEMORY_LIMIT, or ritzedu --max-memory SIZE"),
                (total * 32.0 * self._n ** 3 > limit_flops, f"work of {limit_flops:.2g} floating-point operations",
                 "RITZEDU_WORK_LIMIT, or ritzedu --max-work N")]
        for hit, limit, how in over:
            if hit and not self._count:
                a, b = self._span
                raise BudgetError(f"speeds = {a:g}:{b:g}: the adaptive sweep starts with {more} speeds (its coarse "
                                  "grid and the speeds around each resonance), beyond the limit of "
                                  f"{limit}; use a smaller coarse grid, or raise the limit ({how})")
            if hit:
                a, b = self._span
                raise BudgetError(f"speeds = {a:g}:{b:g}: the adaptive sweep has solved {self._count} speeds and "
                                  f"asks for {more} more, beyond the limit of {limit}, without resolving its peaks (round-off "
                                  "dominates the response, e.g. under a damping so heavy that the dynamic stiffness "
                                  "is ill-conditioned); give explicit speeds START:STOP:COUNT, lighter damping, or "
                                  f"raise the limit ({how})")

    def solve(self, speeds, probe=False):
        """Solve at ``speeds`` (s,); returns {name: |field|} each (s,)."""
        speeds = np.asarray(speeds, dtype=float)
        self._check_budget(speeds.size)
        self._count += speeds.size
        q = self._solve(speeds)
        self._speeds.append(speeds)
        self._q.append(q)
        self._probe.append(np.full(speeds.size, probe))
        return {name: np.abs(q[:, sl] @ row) for name, (sl, row) in self._rows.items()}

    def magnitude(self, speed, name):
        return float(self.solve([speed], probe=True)[name][0])

    def roundoff(self, speed, name):
        """A first-order bound on the round-off error of |``name``| at ``speed``: n eps |y|^T B |qhat|
        with D^T y = r (r the row that picks the field at the station) and B = |K| + Omega^2 |M| +
        Omega |C| + Omega^2 |G1| (elementwise). Forming D = K + i Omega (C + Omega G1) - Omega^2 M
        and solving it by LU with partial pivoting amounts to (D + dD) qhat = Qhat with |dD| of
        order n eps B elementwise (B, not |D|: near a resonance D's entries cancel), and dD moves
        r^T qhat by y^T dD qhat to first order. (The normwise bound eps ||D|| ||qhat|| ||y|| is
        10^4 to 10^6 times larger on these badly scaled matrices; the round-off seen on the
        samples is 2 to 40 times smaller than this one.)"""
        system, w = self._system, float(speed)
        from .unbalance import _dynamic_stiffness

        D = _dynamic_stiffness(system, np.array([w]))[0]
        B = np.abs(system.K(w)) + w ** 2 * np.abs(system.M) + w * np.abs(system.C(w)) + w ** 2 * np.abs(system.G1)
        sl, row = self._rows[name]
        r = np.zeros(self._n, dtype=complex)
        r[sl] = row
        q = np.linalg.solve(D, w ** 2 * self._Q0)
        y = np.linalg.solve(D.T, r)
        return float(self._n * np.finfo(float).eps * (np.abs(y) @ B @ np.abs(q)))

    def arrays(self, probes=True):
        """Sorted unique speeds (s,), q (s, n) and {name: |field| (s,)} (without probes if not ``probes``)."""
        s, idx = np.unique(np.concatenate(self._speeds), return_index=True)
        q, probe = np.concatenate(self._q)[idx], np.concatenate(self._probe)[idx]
        self._speeds, self._q, self._probe = [s], [q], [probe]
        if not probes:
            s, q = s[~probe], q[~probe]
        return s, q, {name: np.abs(q[:, sl] @ row) for name, (sl, row) in self._rows.items()}


def _refine(curve, brackets, rtol):
    """Bisect each bracket [name, a, c, b, fa, fc, fb] (fc >= fa, fb) in place until converged;
    returns each bracket's ``speed_error`` (see :func:`_speed_error`), a list of floats.

    Each pass halves both sides, or only the wider one while it is more than twice the other.
    Converged: both sides at most ``rtol`` c long (the speed), both drops fc - fa, fc - fb at
    most ``rtol`` fc with the sides within a factor 2 (the magnitude: that bounds the true
    maximum by fc (1 + rtol) for a locally parabolic peak), and the speed certified against
    round-off to rtol c (:func:`_speed_error`; bisecting on centres c on the maximum, so that
    samples rtol c away on either side fall clearly below it). A test of the drops alone stops a
    broad peak at its first grid sample: over a grid step its top falls by far less than rtol.
    A bracket that has shrunk to rtol c / 256 without being certified is flat within round-off.
    """
    noise = [None] * len(brackets)
    active = list(range(len(brackets)))
    while active:
        trial = []
        for j in active:
            a, c, b = brackets[j][1:4]
            trial.append(((a + c) / 2 if c - a >= (b - c) / 2 else None, (c + b) / 2 if b - c >= (c - a) / 2 else None))
        speeds = [s for pair in trial for s in pair if s is not None]
        values = curve.solve(speeds)
        k, still, samples = 0, [], None
        for j, (left, right) in zip(active, trial):
            br = brackets[j]
            name, a, c, b, fa, fc, fb = br
            xs, fs = [a], [fa]
            for s in (left, c, right):
                if s is None:
                    continue
                xs.append(s)
                fs.append(fc if s == c else values[name][k])
                k += s != c
            xs.append(b)
            fs.append(fb)
            i = int(np.argmax(fs[1:-1])) + 1
            br[1:] = [xs[i - 1], xs[i], xs[i + 1], fs[i - 1], fs[i], fs[i + 1]]
            name, a, c, b, fa, fc, fb = br
            side = max(c - a, b - c)
            done = side <= 2 * min(c - a, b - c) and fc - min(fa, fb) <= rtol * fc and side <= rtol * c
            if done and side > rtol * c / 256:
                if noise[j] is None:
                    noise[j] = curve.roundoff(c, name)
                if samples is None:
                    samples = curve.arrays()
                s_all, _q, m_all = samples
                done = _speed_error(s_all, m_all[name], int(np.searchsorted(s_all, c)), noise[j]) <= rtol * c
            if not done and b - a > 8 * np.spacing(c):
                still.append(j)
        active = still
    s_all, _q, m_all = curve.arrays()
    return [_speed_error(s_all, m_all[name], int(np.searchsorted(s_all, c)), curve.roundoff(c, name))
            for name, _a, c, *_ in brackets]


def _speed_error(speeds, m, i, noise):
    """A bound on |c - N*| for the sample c = ``speeds[i]`` and the maximum N* of the exact curve:
    the distance to the farther of the nearest samples on either side that lie more than twice
    the round-off bound ``noise`` below m[i] (inf when a side has none). The exact curve is then
    higher at c than at both, so its maximum (unimodal there) lies between them."""
    below = m < m[i] - 2 * noise
    left, right = np.flatnonzero(below[:i]), np.flatnonzero(below[i + 1:])
    if not left.size or not right.size:
        return np.inf
    return max(speeds[i] - speeds[left[-1]], speeds[i + 1 + right[0]] - speeds[i])


def _half_power(curve, speeds, m, i, name, step):
    """The half-power speed of the peak at index ``i`` on the side ``step`` (+1 or -1), or None."""
    from ..analysis.crossing import refine_root

    level = m[i] / np.sqrt(2.0)
    j = i + step
    while 0 <= j < m.size and m[j] >= level:
        if m[j] > m[j - step]:
            return None  # the curve rises again before falling to the half-power level
        j += step
    if not 0 <= j < m.size:
        return None
    a, b = sorted((speeds[j - step], speeds[j]))
    xtol = max(1e-6 * abs(speeds[i] - speeds[j]), 64 * np.spacing(speeds[j]))
    return refine_root(lambda s: curve.magnitude(s, name) - level, a, b, xtol=xtol)


def _distinct(peaks):
    """One peak per resonance: a maximum inside the half-power band of a higher one (or within a
    relative 1e-6 of its speed) is round-off jitter on that resonance's top, not another peak
    (at --scale-damping 1e6 one resonance of lee2002 was listed 7 times)."""
    kept = []
    for p in sorted(peaks, key=lambda p: -p.magnitude):
        def same(q):
            if q.lower is not None and q.upper is not None and q.lower <= p.speed <= q.upper:
                return True
            return abs(p.speed - q.speed) <= 1e-6 * max(abs(q.speed), 1e-300)
        if not any(same(q) for q in kept):
            kept.append(p)
    return sorted(kept, key=lambda p: p.speed)


#: a refinement round may bracket at most this many maxima per pole (and field) before the curve
#: counts as round-off: a resonance gives one maximum per field, a shoulder or two more
_MAXIMA_PER_POLE = 10


def _trusted(brackets, poles):
    """Refuse a round that brackets far more maxima than the poles explain: the curve is then
    round-off (jitter of an ill-conditioned solve), whose every sample can show a new maximum."""
    from ..errors import AnalysisError

    allowed = _MAXIMA_PER_POLE * (len(poles) + 1) * len(NAMES)
    if len(brackets) > allowed:
        centres = np.array([br[2] for br in brackets])
        raise AnalysisError(f"the unbalance response has {len(brackets)} local maxima between speeds "
                            f"{centres.min():.6g} and {centres.max():.6g} for {len(poles)} resonances: round-off "
                            "dominates it (the dynamic stiffness is ill-conditioned, e.g. under a damping so heavy "
                            "that the bearings act as rigid supports), so its peaks cannot be resolved; use lighter "
                            "damping, or explicit speeds START:STOP:COUNT to see the curve")


def adaptive_sweep(system, Q0, start, stop, at=1.0, rtol=1e-4, coarse=101):
    """Resolve the unbalance response over [start, stop]: ``(speeds (s,), q (s, n), peaks)``.

    ``peaks``: {"v": [Peak, ...], "w": [...]} of |v| and |w| at station ``at``; ``Q0``
    the unbalance load per unit Omega^2 (:func:`~ritzedu.response.unbalance_vector`).
    """
    curve = _Curve(system, Q0, at, (start, stop))
    spacing = (stop - start) / (coarse - 1)
    poles = synchronous_poles(system, start, stop)
    curve.solve(np.concatenate([np.linspace(start, stop, coarse), pole_speeds(poles, start, stop, spacing)]))
    found = {name: {} for name in NAMES}  # name -> {speed: Peak}
    undamped = np.array([p.real for p in poles if _undamped(p)])
    infinite = {name: {} for name in NAMES}
    for _ in range(_ROUNDS):
        s, _q, m = curve.arrays(probes=False)
        floor = NOISE * max(float(v.max()) for v in m.values())
        brackets = []
        for name in NAMES:
            for i in local_maxima(m[name], floor, PROMINENCE):
                at_pole = undamped[((undamped > s[i - 1]) & (undamped < s[i + 1]))
                                   | (np.abs(undamped - s[i]) <= spacing * 0.5 ** (_APPROACH - 1))]
                if at_pole.size:
                    infinite[name][at_pole[0]] = Peak(name, float(at), float(at_pole[0]), np.inf, refined=True)
                elif s[i] not in found[name]:
                    brackets.append([name, s[i - 1], s[i], s[i + 1], m[name][i - 1], m[name][i], m[name][i + 1]])
        if not brackets:
            break
        _trusted(brackets, poles)
        errors = _refine(curve, brackets, rtol)
        s, _q, m = curve.arrays()
        regions = []
        for (name, a, c, b, fa, fc, fb), error in zip(brackets, errors):
            i = int(np.searchsorted(s, c))
            lower, upper = (_half_power(curve, s, m[name], i, name, step) for step in (-1, 1))
            flat = max(c - a, b - c) <= 2 * min(c - a, b - c) and fc - min(fa, fb) <= rtol * fc
            peak = Peak(name, float(at), float(c), float(m[name][i]), lower, upper,
                        bool(flat and error <= rtol * c * (1 + 1e-12)), float(error))
            found[name][c] = peak
            if peak.bandwidth:
                regions.append((peak.bandwidth, c))
        s, *_ = curve.arrays()
        extra = _fill(s, sorted(regions), start, stop)
        if extra.size:
            curve.solve(extra)
    # keep only peaks that are still local maxima of the final curve (a neighbour's speeds can
    # reveal that a maximum belonged to a shoulder)
    s, q, m = curve.arrays(probes=False)
    peaks = {}
    for name in NAMES:
        maxima = set(s[local_maxima(m[name], 0.0, PROMINENCE)])
        peaks[name] = _distinct([p for c, p in found[name].items() if c in maxima]) + list(infinite[name].values())
    s, q, _m = curve.arrays()
    return s, q, peaks
