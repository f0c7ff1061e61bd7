"""Resonance peaks of an unbalance response: the refined maxima, half-power points and the
API 684 amplification factor.

A peak is an interior local maximum of |v| or |w| at one station against speed.
Its half-power points N1 < Nc < N2 are the nearest speeds on either side where the
magnitude has fallen to 1/sqrt(2) of the peak value (without rising again first);
the half-power bandwidth is N2 - N1 and the amplification factor (API 684)

    AF = Nc / (N2 - N1),

with Nc the speed of the peak. For a lightly damped single mode AF ~ 1/(2 zeta)
(theory: docs/theory/unbalance.md). When a half-power point is not reached (a
neighbouring peak or the end of the speed range comes first, or heavy damping),
bandwidth and AF are undefined (None).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..results import Result

__all__ = ["Peak", "Peaks", "local_maxima", "NAMES", "NOISE", "PROMINENCE"]

#: the fields whose peaks are reported (the two transverse displacements)
NAMES = ("v", "w")
#: local maxima below this fraction of the largest response are round-off, not peaks
NOISE = 1e-9


#: a maximum rising less than this fraction of its height above the valleys on either side is
#: round-off of the solve (cond(D) eps reaches 1e-7 at damping ratios of 1e-8), not a peak
PROMINENCE = 1e-6


def local_maxima(magnitude, floor=0.0, prominence=0.0):
    """Indices i of interior local maxima (m[i-1] < m[i] >= m[i+1]) with m[i] > floor and a
    prominence above ``prominence`` m[i]: ``(k,)`` int. The prominence is the height above the
    higher of the two valleys (the lowest values between i and the nearest higher sample on
    each side, or the end), as in ``scipy.signal.peak_prominences``."""
    m = np.asarray(magnitude)
    i = np.nonzero((m[1:-1] > m[:-2]) & (m[1:-1] >= m[2:]))[0] + 1
    i = i[m[i] > floor]
    if prominence > 0 and i.size:
        i = np.array([k for k in i if m[k] - _valley(m, k) > prominence * m[k]], dtype=int)
    return i


def _valley(m, k):
    higher = np.flatnonzero(m[:k] > m[k])
    left = m[(higher[-1] + 1 if higher.size else 0):k].min()
    higher = np.flatnonzero(m[k + 1:] > m[k])
    right = m[k + 1:(k + 1 + higher[0] if higher.size else m.size)].min()
    return max(left, right)


@dataclass(frozen=True)
class Peak:
    """One resonance peak of |``field``| at station ``at``.

    ``speed`` Nc and ``magnitude``: the maximum. When ``refined``, both are within the
    sweep's ``rtol`` (default 1e-4) of the maximum of the computed curve: |Nc - N*| <=
    ``speed_error`` <= rtol Nc and the magnitude within a relative rtol (for a locally
    parabolic top). ``refined`` False: the largest sample of the given grid, or a peak an
    adaptive sweep could not pin down to rtol because its top is flat within round-off
    (``speed_error`` then says how far off the speed may be). ``speed_error``: a bound on
    |Nc - N*| certified against the round-off of the solve (None: not computed, given
    speeds or an undamped peak at its pole). ``lower``, ``upper``: the half-power speeds
    N1, N2 (None when not reached or not refined). All speeds dimensionless.
    """

    field: str
    at: float
    speed: float
    magnitude: float
    lower: float | None = None
    upper: float | None = None
    refined: bool = True
    speed_error: float | None = None

    @property
    def bandwidth(self):
        """Half-power bandwidth N2 - N1 (None when either point is missing)."""
        if self.lower is None or self.upper is None:
            return None
        return self.upper - self.lower

    @property
    def amplification_factor(self):
        """API 684 amplification factor Nc / (N2 - N1) (None without both half-power points)."""
        bw = self.bandwidth
        return None if bw is None or bw <= 0 else self.speed / bw

    def to_dict(self):
        """The peak as plain data: speed, magnitude, half-power speeds, bandwidth, amplification factor,
        refined, speed_error.

        Returns
        -------
        dict
            speed, magnitude, half_power, bandwidth, amplification_factor, refined and
            speed_error; speeds dimensionless.
        """
        return {"speed": self.speed, "magnitude": self.magnitude, "half_power": [self.lower, self.upper],
                "bandwidth": self.bandwidth, "amplification_factor": self.amplification_factor,
                "refined": self.refined, "speed_error": self.speed_error}


class Peaks(Result, Mapping):
    """The peaks of an unbalance response: a mapping ``"v"`` / ``"w"`` -> list of :class:`Peak`
    in ascending speed, with a table (``print(peaks)``) and JSON ``{"v": [...], "w": [...]}``.

    See Also
    --------
    ritzedu.response.unbalance.UnbalanceResponse : holds them as ``peaks``.
    Peak : one of them.

    Examples
    --------
    >>> import ritzedu as rz
    >>> peaks = rz.unbalance_response("lee2002", speeds=(1, 10), terms=6).peaks
    >>> top = peaks["w"][-1]  # the largest w peak: the forward critical speed
    >>> f"{top.speed:.3f}", f"{top.amplification_factor:.0f}", top.refined
    ('4.193', '275', True)
    >>> len(peaks.all())
    5
    """

    def __init__(self, peaks, at, refined, local=None):
        self._peaks = {name: tuple(sorted(peaks.get(name, ()), key=lambda p: p.speed)) for name in NAMES}
        self.at = float(at)
        self.refined = bool(refined)
        self._local = local

    def __getitem__(self, name):
        return self._peaks[name]

    def __iter__(self):
        return iter(self._peaks)

    def __len__(self):
        return len(self._peaks)

    def __call__(self, x, name="v", low=None, high=None):
        """Deprecated: the old ``response.peaks(x, name, low, high)``; use ``response.local_maxima``."""
        import warnings

        warnings.warn("response.peaks(x, name) is now response.local_maxima(x, name); response.peaks is "
                      "the mapping of refined peaks {'v': [...], 'w': [...]}", DeprecationWarning, stacklevel=2)
        return self._local(x, name, low, high)

    def all(self):
        """Every peak of both fields, ascending in speed.

        Returns
        -------
        list of Peak
            The peaks of v and w together.
        """
        return sorted((p for name in NAMES for p in self._peaks[name]), key=lambda p: (p.speed, p.field))

    def _title(self):
        kind = "refined" if self.refined else "largest samples of the given speeds, not refined"
        flat = sum(not p.refined for p in self.all()) if self.refined else 0
        if flat:
            kind += (f"; {flat} with refined = no: their top is flat within round-off, the speed known "
                     "only to +-")
        return f"Peaks of |v| and |w| at x = {self.at:g} ({kind})"

    def _columns(self):
        return ["field", "speed", "+-", "magnitude", "N1", "N2", "bandwidth", "AF", "refined"]

    def _rows(self):
        return [[p.field, p.speed, *("-" if v is None else v for v in
                                     (p.speed_error, p.magnitude, p.lower, p.upper, p.bandwidth,
                                      p.amplification_factor)), "yes" if p.refined else "no"]
                for p in self.all()]

    def _data(self):
        return {name: [p.to_dict() for p in self._peaks[name]] for name in NAMES}

    def __repr__(self):
        return f"<Peaks at x = {self.at:g}: {len(self['v'])} of |v|, {len(self['w'])} of |w|>"
