"""Assembly time of every built-in basis family at N = 40 (target: within 50 ms).

Run: ``python benchmarks/bench_bases.py``. Prints, per family, the time of a
cold assembly (root and mode caches emptied: eb-modes and timoshenko solve
their frequency equations) and the median of warm ones (lee2002: 2 bearings,
1 disk; 4 x 40 = 160 coordinates). The timoshenko family offers only the modes
below the shaft's shear cut-off, 31 terms for lee2002's shaft, so it is timed
at N = 31 on lee2002 and at N = 40 on a more slender shaft (r halved,
kappa' x 4, the same Eq. 5 material).
"""

from __future__ import annotations

import statistics
import time

import ritzedu as rz
from ritzedu.bases import eb_modes, timoshenko

TARGET_MS = 50.0


def clear_caches():
    eb_modes.eb_roots.cache_clear()
    eb_modes._modes.cache_clear()
    timoshenko._modes.cache_clear()


def timed(rotor, family, n, repeats=7):
    clear_caches()
    t0 = time.perf_counter()
    rz.assemble(rotor, family, n)
    cold = (time.perf_counter() - t0) * 1e3
    warm = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        rz.assemble(rotor, family, n)
        warm.append((time.perf_counter() - t0) * 1e3)
    return cold, statistics.median(warm)


def main():
    lee = rz.load("lee2002")
    slender = lee.replace(shaft=rz.Shaft(4.0 * lee.shaft.kappa_prime, 0.5 * lee.shaft.radius), name="slender")
    cases = [(lee, name, 40) for name in ("free-free-eb", "legendre", "eb-modes", "piecewise-legendre")]
    cases += [(lee, "timoshenko", 31), (slender, "timoshenko", 40)]
    for _, name, _ in cases:  # imports (scipy.optimize, ...) out of the timings
        rz.assemble(lee, name, 4)
    print(f"{'family':>20} {'rotor':>8} {'N':>3} {'cold ms':>8} {'warm ms':>8}  within {TARGET_MS:g} ms")
    for rotor, name, n in cases:
        cold, warm = timed(rotor, name, n)
        verdict = "yes" if cold <= TARGET_MS else ("warm only" if warm <= TARGET_MS else "NO")
        print(f"{name:>20} {rotor.name:>8} {n:>3} {cold:8.1f} {warm:8.1f}  {verdict}")


if __name__ == "__main__":
    main()
