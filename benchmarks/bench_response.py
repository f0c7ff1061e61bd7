"""Speed of the unbalance response (issue 5): prints measured figures.

Targets: the direct unbalance response (Eq. 37) of lee2002, N = 10 (40 coordinates),
at 400 speeds within 50 ms of compute (assembly excluded); the adaptive sweep that
resolves every peak of lee2002 (issue 10) in <= 3000 speeds and <= 0.2 s, at nominal
and at 1 % damping.
Run: OPENBLAS_NUM_THREADS=1 python benchmarks/bench_response.py
"""

import time

import numpy as np

import ritzedu as rz
from ritzedu.response import direct_response, disk_unbalances, unbalance_response, unbalance_vector
from ritzedu.response.transient import run_up_response


def best_of(fn, repeat, clock=time.perf_counter):
    times = []
    for _ in range(repeat):
        t0 = clock()
        fn()
        times.append(clock() - t0)
    return min(times), float(np.median(times))


def adaptive(system):
    """The resolved sweeps against uniform ones: largest |w(1)| seen, speeds used, time."""
    for scale in (1.0, 0.01):
        for count in (201, 200001) if scale != 1.0 else (201,):
            t0 = time.perf_counter()
            r = unbalance_response(system, f"0:50:{count}", damping_scale=scale)
            elapsed = time.perf_counter() - t0
            print(f"uniform 0:50:{count}, damping x{scale:g}: largest |w(1)| {r.magnitude(1.0, 'w').max():.4g}, "
                  f"{elapsed:.3f} s")
        for span in ((0.0, 50.0), (1.0, 45.0)):
            run = lambda: unbalance_response(system, span, damping_scale=scale)  # noqa: E731
            best, median = best_of(run, 7)
            cpu, _ = best_of(run, 7, time.process_time)
            r = run()
            top = max(r.peaks["w"], key=lambda p: p.magnitude)
            print(f"adaptive {span[0]:g}:{span[1]:g}, damping x{scale:g}: {r.speeds.size} speeds "
                  f"(target <= 3000), wall best {best * 1e3:.0f} ms, median {median * 1e3:.0f} ms, "
                  f"CPU best {cpu * 1e3:.0f} ms (target 200 ms); "
                  f"{len(r.peaks['v'])} + {len(r.peaks['w'])} peaks, largest |w(1)| {top.magnitude:.6g} at "
                  f"{top.speed:.6f}, bandwidth {top.bandwidth:.3g}, AF {top.amplification_factor:.5g}")


def main():
    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 10)
    speeds = np.linspace(0.0, 50.0, 400)
    Q0 = unbalance_vector(system, disk_unbalances(system.rotor))
    best, median = best_of(lambda: direct_response(system, speeds, Q0), 15)
    print(f"direct route, lee2002 N=10 ({system.n} coordinates), 400 speeds: best {best * 1e3:.1f} ms, "
          f"median {median * 1e3:.1f} ms (target 50 ms)")
    best, median = best_of(lambda: unbalance_response(system, speeds), 15)
    print(f"unbalance_response(..., method='direct') incl. load and grid: best {best * 1e3:.1f} ms, "
          f"median {median * 1e3:.1f} ms")
    adaptive(system)
    few = np.linspace(0.5, 50.0, 40)
    best, _ = best_of(lambda: unbalance_response(system, few, method="modal"), 3)
    print(f"modal route (all 2n modes, eigen-analysis at each speed), 40 speeds: {best * 1e3:.0f} ms "
          f"({best / 40 * 1e3:.1f} ms per speed)")
    t0 = time.perf_counter()
    result = run_up_response(system, 0.0, 10.0, 0.1, points_per_revolution=100)
    elapsed = time.perf_counter() - t0
    steps = result.times.size - 1
    print(f"run-up 0 -> 10 at 0.1 (Newmark, {steps} steps): {elapsed:.2f} s ({elapsed / steps * 1e6:.0f} us per step)")


if __name__ == "__main__":
    main()
