"""Timings of the stability analysis (prints measured figures; not a test).

    python benchmarks/bench_stability.py

Small dense eigenproblems: set OPENBLAS_NUM_THREADS=1 (threads only contend on them).
"""

import time

import numpy as np

import ritzedu as rz


def timed(label, fn):
    start = time.perf_counter()
    out = fn()
    print(f"{label:<62s} {time.perf_counter() - start:7.2f} s")
    return out


def main():
    system = rz.assemble(rz.load("crosscoupled"), "free-free-eb", 10)
    res = timed("stability, crosscoupled (speed-dependent table), N=10, 201 speeds",
                lambda: rz.stability(system, max_speed=50.0, count=201))
    print(f"  onset speed {res.onset_speed:.8g}, whirl {res.whirl}, frequency {res.frequency:.8g}")
    lee = rz.assemble(rz.load("lee2002"), "free-free-eb", 10)
    timed("stability, lee2002 (constant bearings), N=10, 201 speeds", lambda: rz.stability(lee, count=201))
    smap = timed("stability map, crosscoupled, 11 disk masses x 51 speeds, N=8",
                 lambda: rz.stability_map("crosscoupled", "disks[0].mass_ratio", np.linspace(0.5, 1.5, 11),
                                          max_speed=50.0, count=51, terms=8))
    print("  onset speeds", np.round(smap.onset_speeds, 4).tolist())


if __name__ == "__main__":
    main()
