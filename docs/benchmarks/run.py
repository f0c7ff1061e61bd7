"""Run every benchmark (benchmarks/bench_*.py) and record its output for the benchmarks page.

    python docs/benchmarks/run.py            # all of them, a few minutes
    python docs/benchmarks/run.py bench_core # one (its result file then names its own machine and load)

Each benchmark runs in its own process with one BLAS thread, as the README asks; its output goes to
docs/benchmarks/results/<name>.txt and the machine (CPU, cores, memory, load, Python, numpy, date)
to docs/benchmarks/results/machine.txt. Commit the results with the page.
"""

import os
import platform
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
RESULTS = Path(__file__).resolve().parent / "results"


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        pages, size = os.sysconf("SC_PHYS_PAGES"), os.sysconf("SC_PAGE_SIZE")
        memory = f"{pages * size / 2**30:.0f} GiB"
    except (ValueError, OSError, AttributeError):
        memory = "unknown"
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg()) if hasattr(os, "getloadavg") else "unknown"
    import numpy

    return (f"{cpu}, {os.cpu_count()} cores, {memory} memory; load average {load} at the start; "
            f"{platform.system()} {platform.release()}, Python {platform.python_version()}, "
            f"numpy {numpy.__version__}; {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")


def run(name: str) -> None:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1", MPLBACKEND="Agg")
    script = ROOT / "benchmarks" / f"{name}.py"
    start = time.perf_counter()
    out = subprocess.run([sys.executable, str(script)], cwd=ROOT, env=env, capture_output=True, text=True,
                         timeout=1200)
    text = out.stdout.rstrip() + "\n"
    if out.returncode:
        text += f"[exit status {out.returncode}]\n{out.stderr[-2000:]}"
    (RESULTS / f"{name}.txt").write_text(text, encoding="utf-8")
    print(f"{name}: {time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    RESULTS.mkdir(exist_ok=True)
    names = sys.argv[1:] or sorted(p.stem for p in (ROOT / "benchmarks").glob("bench_*.py"))
    if not sys.argv[1:]:  # all of them: one machine line for the page
        (RESULTS / "machine.txt").write_text(machine() + "\n", encoding="utf-8")
    for name in names:
        here = machine()
        run(name)
        if sys.argv[1:]:  # some of them, later than the rest: each says where and when it ran
            with (RESULTS / f"{name}.txt").open("a", encoding="utf-8") as out:
                out.write(f"(recorded apart from the others: {here})\n")
