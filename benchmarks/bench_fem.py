"""Finite-element reference model on lee2002: accuracy and cost against the number of elements.

Run: ``python benchmarks/bench_fem.py`` (set ``OPENBLAS_NUM_THREADS=1`` on a shared
machine: multithreaded eigensolves of a few hundred dof are much slower there).
Prints, per mesh, the assembly time, the time of the critical-speed search
(Campbell grid of 10 speeds on [0, 45], refined to 1e-8), the largest relative
error of the six critical speeds and of their log decrements against a converged
Ritz reference (piecewise-legendre N = 32, see tests/test_fem.py), and the
observed order in h from successive doublings. Asserts nothing.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

import ritzedu as rz
from ritzedu.fem import assemble_fem

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from test_fem import LEE2002_RITZ  # noqa: E402

ELEMENTS = (5, 10, 20, 40, 80)


def main():
    rotor = rz.load("lee2002")
    ref_s = np.array(LEE2002_RITZ["speeds"])
    ref_d = np.array(LEE2002_RITZ["log_decrements"])
    print(f"{'elements':>8} {'dof':>5} {'assemble ms':>11} {'critical s':>10} {'speed err':>10} "
          f"{'log dec err':>11} {'order':>6}")
    previous = None
    for e in ELEMENTS:
        start = time.perf_counter()
        system = assemble_fem(rotor, e)
        t_asm = time.perf_counter() - start
        start = time.perf_counter()
        cs = rz.campbell(system, max_speed=45.0, count=10).critical_speeds(xtol=1e-8)
        t_cs = time.perf_counter() - start
        speeds = cs.speeds
        decs = np.array([c.log_decrement for c in cs])
        err_s = np.abs(speeds / ref_s - 1).max() if speeds.size == ref_s.size else np.nan
        err_d = np.abs(decs / ref_d - 1).max() if decs.size == ref_d.size else np.nan
        order = np.log2(previous / err_s) if previous is not None else np.nan
        previous = err_s
        print(f"{e:>8} {system.n:>5} {1e3 * t_asm:>11.1f} {t_cs:>10.2f} {err_s:>10.2e} {err_d:>11.2e} "
              f"{order:>6.2f}")


if __name__ == "__main__":
    main()
