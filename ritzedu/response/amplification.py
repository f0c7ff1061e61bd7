"""API 684 amplification factors of critical speeds from the resolved unbalance response.

A critical speed's amplification factor is read from the half-power points of the
peak it produces in the unbalance response (API 684: AF = Nc / (N2 - N1), see
:mod:`ritzedu.response.peaks`); 1/(2 zeta) from the damping ratio is the fallback
when no such peak is found. The response is the adaptive sweep of
:func:`~ritzedu.response.unbalance_response` with the default unbalance (the same
eccentricity on every disk, phase 0), observed at one station (default: the first
disk). A critical speed takes the peak of |v| or |w| whose half-power band
[N1, N2] contains it, the narrowest such band if several do (a broad band belongs to
a shoulder between resonances, not to this mode); only 1X critical speeds can be
matched, since an unbalance excites the 1X line.
"""

from __future__ import annotations

from .._validate import unit_interval
from ..errors import AnalysisError

__all__ = ["resonance_peak", "amplification_from_response", "amplification_sources"]

#: the sweep runs this far past the highest critical speed, so its upper half-power point is reached
_REACH = 1.25


def resonance_peak(peaks, speed):
    """The :class:`~ritzedu.response.peaks.Peak` of ``peaks`` whose half-power band contains
    ``speed`` (narrowest band first), or None."""
    inside = [p for p in peaks.all() if p.bandwidth is not None and p.lower <= speed <= p.upper]
    return min(inside, key=lambda p: (p.bandwidth, -p.magnitude), default=None)


def amplification_from_response(critical, at=None, eccentricity=1e-3, response=None):
    """``critical`` (a :class:`~ritzedu.analysis.CriticalSpeeds`) with each 1X critical speed's
    amplification factor taken from the half-power points of the resolved unbalance response.

    ``response``: an :class:`~ritzedu.response.UnbalanceResponse` from an adaptive sweep to read
    the peaks from; by default one is computed on ``critical.system`` over [0, 1.25 x the highest
    critical speed] at station ``at`` (default: the first disk), with ``eccentricity`` on every
    disk. A rotor without disks, or a critical speed without a matching peak, keeps 1/(2 zeta).
    ``amplification_source`` names the peak used, e.g. ``"half-power points of |w| at x = 1"``.
    """
    from ..analysis.critical import with_amplification

    system = critical.system
    first = [c for c in critical if c.order == 1]
    if response is None:
        if not first or not system.rotor.disks:
            return critical
        at = system.rotor.disks[0].x if at is None else unit_interval("at", at, AnalysisError)
        from .unbalance import unbalance_response

        response = unbalance_response(system, (0.0, _REACH * max(c.speed for c in first)), at=at,
                                      eccentricity=eccentricity)
    elif response.sweep != "adaptive":
        raise AnalysisError("response: amplification factors need the refined peaks of an adaptive sweep, "
                            "e.g. unbalance_response(model, speeds=(0, 50))")
    out = critical
    for c in first:
        peak = resonance_peak(response.peaks, c.speed)
        if peak is not None:
            source = f"half-power points of |{peak.field}| at x = {peak.at:g}"
            out = with_amplification(out, [peak], source=source, match=_match(peak, c.speed))
    return out


def amplification_sources(critical):
    """One line naming where each amplification factor of ``critical`` comes from, by row number
    (1-based, as in the table), e.g. ``"amplification: #1 half-power points of |v| at x = 1; #2-6 1/(2 zeta)"``."""
    groups = []
    for i, c in enumerate(critical, start=1):
        if groups and groups[-1][0] == c.amplification_source and groups[-1][2] == i - 1:
            groups[-1][2] = i
        else:
            groups.append([c.amplification_source, i, i])
    parts = [f"#{a} {s}" if a == b else f"#{a}-{b} {s}" for s, a, b in groups]
    return "amplification: " + "; ".join(parts)


def _match(peak, speed):
    """A relative speed window that takes ``peak`` for the critical speed at ``speed`` only."""
    return max(abs(peak.speed - speed), 1e-12 * speed) / speed * (1 + 1e-9)
