"""What a study computes per sample: ``"critical"``, ``"campbell"``, ``"stability"``, ``"unbalance"`` or a callable.

An analysis is prepared once on the nominal system (in the calling process) and
then evaluated on each sample's system, in any process: it holds numbers and
arrays only, so it pickles. ``analysis(system, values, build)`` (``build(values) ->
system`` assembles the rotor at other parameter values, for continuation) returns
``(scalars, curves)``: a dict of the row's outputs and a dict of arrays (one
curve per sample, for percentile bands; e.g. the Campbell branches).

* ``"critical"``: the nominal critical speeds continued by Newton's method
  (:mod:`ritzedu.studies.continuation`); columns ``critical_speed_1..K`` and ``method``.
* ``"campbell"``: a full Campbell sweep per sample (slow; for bands): the same
  columns (assigned by MAC) and the curves ``"campbell"``: (speeds, branches) frequencies.
* ``"stability"``: the onset speed continued from the nominal one; ``onset_speed``,
  ``onset_frequency``, ``method`` (NaN: stable up to ``max_speed``).
* ``"unbalance"``: the unbalance response magnitude |v| at ``x`` (default: the first disk);
  ``peak_amplitude`` and ``peak_speed``, the highest peak of |v| refined by the adaptive sweep
  (``ritzedu.response.sweep``) over ``speeds`` read as :func:`~ritzedu.unbalance_response`
  reads them (``(start, stop)`` or ``"START:STOP"``: that range; explicit speeds: their range;
  default 0.5 to ``max_speed``), and the curve ``"unbalance"`` on ``count`` speeds over that
  range (the explicit speeds, when given), the same for every sample.
* a callable ``f(system) -> dict or number``, run on each sample's
  :class:`~ritzedu.assembly.RitzSystem` (``system.rotor`` is the sample's rotor);
  it must be picklable (a module-level function) for a process pool or Dask.
"""

from __future__ import annotations

import numpy as np

from .sampling import StudyError

__all__ = ["ANALYSES", "make_analysis"]

ANALYSES = ("critical", "campbell", "stability", "unbalance")


class _Critical:
    name = "critical"

    def __init__(self, system, paths, max_speed=50.0, orders=(1,)):
        from .continuation import CriticalContinuation
        from .speeds import critical_speed_sensitivity

        self.sens = critical_speed_sensitivity(system, paths, max_speed=max_speed, orders=orders)
        self.cont = CriticalContinuation(self.sens, max_speed, orders)
        k = self.cont.speeds.size
        self.speed_columns = [f"critical_speed_{i + 1}" for i in range(k)]
        self.outputs = self.speed_columns + ["method"]
        self.nominal = dict(zip(self.speed_columns, self.cont.speeds.tolist()))

    def __getstate__(self):
        state = dict(self.__dict__)
        state["sens"] = None  # holds the system (not picklable); the continuation has the numbers
        return state

    def __call__(self, system, values, build=None):
        speeds, method = self.cont(system, values, build)
        return {**dict(zip(self.speed_columns, speeds.tolist())), "method": method}, {}


class _Campbell(_Critical):
    name = "campbell"

    def __init__(self, system, paths, max_speed=50.0, count=101, branches=8, orders=(1,)):
        super().__init__(system, paths, max_speed, orders)
        from ..analysis import campbell

        self.grid = np.linspace(0.0, float(max_speed), int(count))
        self.branches = int(branches)
        self.outputs = self.speed_columns
        self.nominal_curves = {"campbell": campbell(system, speeds=self.grid).frequencies[:, :self.branches]}

    def __call__(self, system, values, build=None):
        from ..analysis import campbell

        result = campbell(system, speeds=self.grid)
        speeds = self.cont.assign(system, result.critical_speeds(orders=self.cont.grid_orders))
        return dict(zip(self.speed_columns, speeds.tolist())), {"campbell": result.frequencies[:, :self.branches]}


class _Stability:
    name = "stability"
    outputs = ["onset_speed", "onset_frequency", "method"]

    def __init__(self, system, paths, max_speed=50.0, count=201):
        from .continuation import OnsetContinuation
        from .speeds import onset_speed_sensitivity

        self.sens = onset_speed_sensitivity(system, paths, max_speed=max_speed, count=count)
        self.cont = OnsetContinuation(self.sens, max_speed, count)
        self.nominal = {"onset_speed": np.nan if self.cont.speed is None else self.cont.speed}

    __getstate__ = _Critical.__getstate__

    def __call__(self, system, values, build=None):
        speed, freq, method = self.cont(system, values)
        return {"onset_speed": speed, "onset_frequency": freq, "method": method}, {}


class _Unbalance:
    name = "unbalance"
    outputs = ["peak_amplitude", "peak_speed"]

    def __init__(self, system, paths, speeds=None, x=None, eccentricity=1e-3, max_speed=50.0, count=200):
        from .._validate import positive, whole
        from ..analysis import speed_grid
        from ..response.unbalance import _adaptive_range

        count = whole("count", count, minimum=3, error=StudyError)
        span = _adaptive_range(speeds if speeds is not None else (0.5, max_speed))
        if span is None:  # explicit speeds: the curve on them, the peak refined over their range
            self.grid = np.asarray(speed_grid(speeds), dtype=float)
            span = (float(self.grid[0]), float(self.grid[-1]))
            if not span[0] < span[1]:
                raise StudyError(f"speeds = {speeds!r}: expected at least two different speeds")
        else:
            self.grid = np.linspace(*span, count)
        self.span = tuple(float(s) for s in span)
        self.speeds = self.grid  # the curves' x (StudyResult.curve_x)
        disks = system.rotor.disks
        self.x = float(x if x is not None else (disks[0].x if disks else 1.0))
        self.eccentricity = positive("eccentricity", eccentricity, StudyError)
        self.sens = None
        scalars, curves = self(system, None)
        self.nominal, self.nominal_curves = scalars, curves

    def __call__(self, system, values, build=None):
        from ..response import unbalance_response

        swept = unbalance_response(system, speeds=self.span, eccentricity=self.eccentricity, at=self.x)
        peaks = swept.peaks["v"]
        best = max(peaks, key=lambda p: p.magnitude) if peaks else None
        m = swept.magnitude(self.x)
        i = int(np.argmax(m))
        if best is None or m[i] > best.magnitude:  # the largest value at an end of the range, not a peak
            amplitude, speed = float(m[i]), float(swept.speeds[i])
        else:
            amplitude, speed = best.magnitude, best.speed
        curve = unbalance_response(system, speeds=self.grid, eccentricity=self.eccentricity).magnitude(self.x)
        return {"peak_amplitude": amplitude, "peak_speed": speed}, {"unbalance": curve}


class _Callable:
    name = "callable"

    def __init__(self, func, system):
        self.func = func
        self.sens = None
        scalars, _ = self(system, None)
        self.outputs = list(scalars)
        self.nominal = scalars

    def __call__(self, system, values, build=None):
        out = self.func(system)
        if isinstance(out, dict):
            return {str(k): v for k, v in out.items()}, {}
        return {getattr(self.func, "__name__", "output"): out}, {}


def make_analysis(analysis, system, paths, options):
    """The prepared analysis for ``analysis`` (a name of :data:`ANALYSES` or a callable)."""
    if callable(analysis):
        if options:
            raise StudyError(f"options {sorted(options)} apply to the named analyses only, not to a callable")
        return _Callable(analysis, system)
    table = {"critical": _Critical, "campbell": _Campbell, "stability": _Stability, "unbalance": _Unbalance}
    if analysis not in table:
        raise StudyError(f"analysis = {analysis!r}: expected one of {', '.join(ANALYSES)} or a function "
                         "f(system) -> dict")
    try:
        return table[analysis](system, paths, **options)
    except TypeError as exc:
        raise StudyError(f"analysis {analysis!r}: {exc}") from None
