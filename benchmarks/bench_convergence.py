"""The full rezoning study N = 2..20 for one family on lee2002 (target: within 2 s).

Run: ``python benchmarks/bench_convergence.py``. For each built-in family it
prints the best of three timings of :func:`ritzedu.convergence.rezoning.rezoning_study` (one
assembly at N = 20; a Campbell scan, 101 speeds on [0, 50], of the leading
block at N = 13; every critical speed continued up to 20 and down to 2 by
Newton's method on leading blocks) next to the per-N study
:func:`ritzedu.convergence.study.convergence_study` for comparison (one
family only, it takes tens of seconds), and the largest difference between
the two at N = 10, 15, 20. BLAS runs on one thread (many small dense
problems: more threads only fight each other on a shared machine).
"""

from __future__ import annotations

import time

import numpy as np

from ritzedu.convergence.study import convergence_study
from ritzedu.convergence.rezoning import rezoning_study

TARGET_S = 2.0
FAMILIES = ("free-free-eb", "eb-modes", "legendre", "piecewise-legendre", "timoshenko")


def timed(fn, repeats=3):
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


def main():
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        run()
        return
    with threadpool_limits(1):
        run()


def run():
    print(f"rezoning study of lee2002, N = 2..20, 101 speeds on [0, 50]; target {TARGET_S:.1f} s")
    print(f"{'family':>20}  {'one assembly (s)':>16}  {'ok':>3}")
    results = {}
    for fam in FAMILIES:
        t, results[fam] = timed(lambda: rezoning_study("lee2002", [fam], range(2, 21)))
        print(f"{fam:>20}  {t:16.2f}  {'yes' if t <= TARGET_S else 'NO':>3}")
    fam = "legendre"
    start = time.perf_counter()
    slow = convergence_study("lee2002", [fam], [10, 15, 20])
    t_slow = time.perf_counter() - start
    fast = results[fam].speeds[fam][[8, 13, 18]]
    diff = np.nanmax(np.abs(slow.speeds[fam] - fast) / slow.speeds[fam])
    print(f"per-N convergence_study ({fam}, only N = 10, 15, 20): {t_slow:.2f} s; "
          f"largest relative difference from the one-assembly study {diff:.1e}")


if __name__ == "__main__":
    main()
