"""Parameter-study and sensitivity figures (prints measured figures; not a test).

    OPENBLAS_NUM_THREADS=1 python benchmarks/bench_studies.py [--samples 10000]

1. Monte Carlo critical speeds of lee2002 (free-free-eb N = 10; k_yy of bearing 0 ~ normal(407.4, 20),
   disk mass ratio ~ uniform(0.45, 0.50)): the nominal Campbell sweep once, then per sample the
   assembly and a Newton continuation of each of the six critical speeds. Samples per second
   serially (target >= 25 per core), then the parallel efficiency on 2 workers through a local
   process pool and through a Dask LocalCluster (2 worker processes, loopback), target >= 80 %.
   A full Campbell sweep per sample is timed on a few samples for comparison.
2. One sensitivity (every eigenvalue's derivative for all scalar parameters of the rotor) against
   one central finite difference (two solves, each an assembly and an eigen-solve), target: all
   parameters for less than the cost of two solves.

Efficiency = serial time / (2 x parallel time); it includes starting the pool or cluster. The
machine may be shared: figures are wall-clock times under whatever else runs.
"""

import argparse
import os
import time

import numpy as np

import ritzedu as rz

VARY = {"bearings[0].kyy": "normal(407.4, 20)", "disks[0].mass_ratio": "uniform(0.45, 0.50)"}


def load():
    return f"load average {os.getloadavg()[0]:.1f}"


def best(fn, repeat=15):
    """The least CPU time of ``repeat`` calls (process time: robust on a shared machine, BLAS on one thread)."""
    times = []
    for _ in range(repeat):
        start = time.process_time()
        fn()
        times.append(time.process_time() - start)
    return min(times)


def monte_carlo(samples):
    from concurrent.futures import ProcessPoolExecutor

    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 10)
    start = time.perf_counter()
    serial = rz.study(system, VARY, samples=samples, seed=1, executor="serial", progress=False)
    total = time.perf_counter() - start
    t_serial = serial.seconds
    methods = serial.frame["method"].value_counts().to_dict()
    print(f"serial: {samples} samples in {t_serial:.1f} s = {samples / t_serial:.1f} samples/s on one core "
          f"(plus {total - t_serial:.1f} s for the nominal sweep and sensitivities, once; methods {methods}, "
          f"{serial.frame['error'].notna().sum()} failed; {load()})")

    start = time.perf_counter()
    with ProcessPoolExecutor(max_workers=2) as pool:
        pooled = rz.study(system, VARY, samples=samples, seed=1, executor=pool, progress=False)
    t_pool = pooled.seconds
    same = pooled.frame.equals(serial.frame)
    print(f"process pool, 2 workers: {t_pool:.1f} s = {samples / t_pool:.1f} samples/s, efficiency "
          f"{t_serial / (2 * t_pool):.0%} (pool start included; rows equal the serial ones: {same}; {load()})")

    from distributed import Client, LocalCluster

    start = time.perf_counter()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        t_up = time.perf_counter() - start
        dasked = rz.study(system, VARY, samples=samples, seed=1, executor=client.get_executor(), progress=False)
    t_dask = dasked.seconds
    same = dasked.frame.equals(serial.frame)
    print(f"Dask LocalCluster, 2 workers: {t_dask:.1f} s = {samples / t_dask:.1f} samples/s, efficiency "
          f"{t_serial / (2 * t_dask):.0%} (cluster start {t_up:.1f} s not included; rows equal the serial "
          f"ones: {same}; {load()})")

    k = 5
    start = time.perf_counter()
    rz.study(system, VARY, samples=k, seed=1, analysis="campbell", count=101, executor="serial", progress=False)
    t_camp = (time.perf_counter() - start) / k
    print(f"for comparison, a Campbell sweep per sample (101 speeds): {1 / t_camp:.2f} samples/s")


def sensitivity_cost():
    from ritzedu.analysis.eigen import eigensolve
    from ritzedu.model.edit import parameter_paths, with_parameter

    rotor = rz.load("lee2002")
    system = rz.assemble(rotor, "free-free-eb", 10)
    paths = parameter_paths(rotor)
    speed = 4.0
    first = time.perf_counter()
    rz.sensitivity(system, speed, paths)
    t_first = time.perf_counter() - first
    t_sens = best(lambda: rz.sensitivity(system, speed + 1e-3 * np.random.rand(), paths))

    def solve(value):
        s = rz.assemble(with_parameter(rotor, "bearings[0].kyy", value), "free-free-eb", 10)
        return eigensolve(s, speed)

    t_solve = best(lambda: solve(407.4 + np.random.rand()))
    t_fd = 2 * t_solve
    print(f"CPU times, least of 15: one solve (assembly + eigen-solve): {1e3 * t_solve:.1f} ms; one central difference (one parameter): "
          f"{1e3 * t_fd:.1f} ms")
    print(f"one sensitivity, all {len(paths)} parameters, every mode: {1e3 * t_sens:.1f} ms "
          f"= {t_sens / t_solve:.2f} solves (first call, building the matrix derivatives: {1e3 * t_first:.1f} ms); "
          f"central differences for all {len(paths)} would take {len(paths) * t_fd:.2f} s")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=10_000)
    parser.add_argument("--sensitivity-only", action="store_true", help="skip the Monte Carlo part")
    args = parser.parse_args()
    print(f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}, {os.cpu_count()} cores "
          f"(shared with other work; load average {os.getloadavg()[0]:.1f})")
    sensitivity_cost()
    if not args.sensitivity_only:
        monte_carlo(args.samples)


if __name__ == "__main__":
    main()
