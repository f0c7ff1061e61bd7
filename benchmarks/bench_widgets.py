"""Time the Campbell explorer's update per control change (target: < 100 ms at N = 10, 100 speeds).

Prints, for each kind of change, the median and worst seconds of the whole
refresh (compute: reassembly, reduced sweep, full-model critical speeds; draw:
artist updates; render: PNG of the picture), measured by the explorer itself.
Run: ``python benchmarks/bench_widgets.py``.
"""

import os
import statistics
import time

import numpy as np

from ritzedu.widgets import CampbellExplorer

REPEATS = int(os.environ.get("BENCH_REPEATS", "5"))


def main():
    t0 = time.perf_counter()
    explorer = CampbellExplorer("lee2002", terms=10, count=100)
    print(f"Campbell explorer, lee2002, N = 10, {explorer.speeds.size} speeds; "
          f"first display {time.perf_counter() - t0:.3f} s, {explorer.result.reduced.m} reduced modes")
    changes = {
        "kyy": np.linspace(300.0, 900.0, REPEATS),
        "czz": np.linspace(1.0, 10.0, REPEATS),
        "terms": [9, 10] * ((REPEATS + 1) // 2),
        "basis": ["legendre", "free-free-eb"] * ((REPEATS + 1) // 2),
    }
    print(f"{'control':>8}  {'median total':>12}  {'worst total':>11}  {'compute':>8}  {'render':>7}")
    worst_all = 0.0
    for name, values in changes.items():
        totals, computes, renders = [], [], []
        for value in values:
            explorer.controls[name].value = value
            if explorer.error is not None:
                raise explorer.error
            totals.append(explorer.timings["total"])
            computes.append(explorer.timings["compute"])
            renders.append(explorer.timings["render"])
        worst_all = max(worst_all, max(totals))
        print(f"{name:>8}  {statistics.median(totals) * 1e3:9.1f} ms  {max(totals) * 1e3:8.1f} ms  "
              f"{statistics.median(computes) * 1e3:5.1f} ms  {statistics.median(renders) * 1e3:4.1f} ms")
    print(f"worst update: {worst_all * 1e3:.1f} ms (target 100 ms)")


if __name__ == "__main__":
    main()
