"""Core speed figures (issue 2), measured in one run on this machine.

1. The lee2002 Campbell diagram, N = 10, 100 speeds, with eigenvectors and tracking,
   against bare ``numpy.linalg.eig`` on the same 100 state matrices (target: within 2x).
2. ``ritzedu critical lee2002``: the compute inside the command (target: under 1 s).

Run: ``python benchmarks/bench_core.py``. Prints figures; asserts nothing.
"""

import time

import numpy as np

import ritzedu as rz
from ritzedu.cli import main


def best_of(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main_bench():
    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 10)
    speeds = np.linspace(0.0, 50.0, 100)
    matrices = [system.state_matrix(s) for s in speeds]
    bare = best_of(lambda: [np.linalg.eig(a) for a in matrices])
    full = best_of(lambda: rz.campbell(system, speeds=speeds))
    print(f"Campbell lee2002 N=10, 100 speeds: {full * 1e3:.1f} ms; bare numpy.linalg.eig x100: "
          f"{bare * 1e3:.1f} ms; ratio {full / bare:.2f} (target <= 2)")

    import contextlib
    import io

    def critical():
        with contextlib.redirect_stdout(io.StringIO()):
            main(["critical", "lee2002"])

    critical()  # warm the imports
    t = best_of(critical, repeat=3)
    print(f"ritzedu critical lee2002 (compute, imports warm): {t * 1e3:.0f} ms (target < 1000 ms)")


if __name__ == "__main__":
    main_bench()
