"""ROSS against ritzedu on ROSS's compressor example: a Campbell diagram, side by side in one run.

Run: ``python benchmarks/bench_ross.py`` (needs ROSS: the ``test`` extra installs it). Both read
ROSS's own file, ``ross/tests/data/compressor_example.toml`` (55 nodes, 91 shaft elements, 7 disks,
2 bearings, 12 seals; ROSS: 336 dof). The task: the Campbell diagram at 100 speeds from 0 to
1500 rad/s, the first 12 branches.

* ROSS: ``rotor.run_campbell(speeds, frequencies=12)``, timed after one ``run_modal`` that
  compiles ROSS's numba code (that first call is printed too).
* ritzedu: ``rz.load(file)`` (the ROSS file itself), ``rz.assemble(rotor, BASIS, N)`` and
  ``rz.campbell(system, speeds)``, at the smallest N whose critical speeds below 1500 rad/s (the
  rule of ritzedu.analysis.critical: damping ratio < 0.9) and first 8 whirl frequencies at 0 and
  1500 rad/s are all within 1e-4 (relative) of ritzedu's most refined answer (N = N_REF).
  Timed: assembly + Campbell diagram + critical speeds, one run each. rotor-modes is used where
  it builds on the rotor, else piecewise-legendre (the output says which and why). rotor-modes'
  fine model is built once per rotor and cached (by the first call, which checks that the family
  builds), so the table's times leave it out; the last rows, a new rotor each, show what it costs
  (about 2 s on the compressor).

Then the reduced sweep (``ritzedu.analysis.reduced.sweep``, what the Campbell explorer draws):
the same assembled model projected on its non-spinning modes at 0 and 1500 rad/s, pooled, up to
twice the 12th frequency (CUTOFF), the 100 speeds solved on that reduced model in one batched call,
and the critical speeds refined by Newton's method on the full model. Timed: assembly, the two
full-model solutions that find the 12th frequency, the sweep and the critical speeds. It is timed as the
median of REPEATS = 5 runs (the task is short and the machine shared). Its error is
measured like the full diagram's (critical speeds, and the first 8 frequencies of the reduced
model at 0 and 1500 rad/s, against the reference), and its 12 branches against the full model's
own diagram at every speed (untimed).

Then how ritzedu's cost grows with the number of basis functions N and with the number of
sections (the compressor's sections each split into 2 and 4 equal parts: the same rotor).
"""

from __future__ import annotations

import statistics
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import ross_reference as R  # noqa: E402

import ritzedu as rz  # noqa: E402
from ritzedu.registry import bases  # noqa: E402
from ritzedu.analysis.budget import set_limits  # noqa: E402
from ritzedu.errors import RitzeduError  # noqa: E402

SPEEDS = np.linspace(0.0, 1500.0, 100)  # rad/s
BRANCHES = 12
TOL = 1e-4
N_REF = 200  # piecewise-legendre terms per field of the reference answer (800 dof; N = 300 moves it by 4e-8)
SIZES = {"rotor-modes": (8, 12, 16, 18, 20, 24, 30, 40), "piecewise-legendre": (100, 150)}
WINDOW = np.linspace(950.0, 1100.0, 7)  # rad/s: holds the compressor's two critical speeds below 1500


def basis_for(rotor):
    """rotor-modes where it builds on this rotor, else piecewise-legendre; and why."""
    if "rotor-modes" in bases.names():
        try:
            rz.assemble(rotor, "rotor-modes", 8)
            return "rotor-modes", "rotor-modes builds on this rotor"
        except RitzeduError as exc:
            return "piecewise-legendre", f"rotor-modes does not build on this rotor: {exc}"
    return "piecewise-legendre", "rotor-modes is not installed"


def figures(system, speeds):
    """Critical speeds (rad/s) found on the Campbell diagram over ``speeds``, and the first 8 whirl
    frequencies at 0 and 1500 rad/s."""
    tau = system.rotor.scales.tau
    camp = rz.campbell(system, speeds=speeds * tau)
    out = {"crit": np.array([c.speed for c in camp.critical_speeds()]) / tau, "campbell": camp}
    for key, speed in (("f0", 0.0), ("f1", 1500.0)):
        m = rz.modal(system, speed=speed * tau)
        out[key] = m.frequencies[m.frequencies > 0][:8] / tau
    return out


def ritz_run(rotor, basis, n, speeds=SPEEDS):
    """Assembly, the Campbell diagram over ``speeds`` and its critical speeds: (figures, seconds)."""
    t0 = time.perf_counter()
    system = rz.assemble(rotor, basis, n)
    tau = rotor.scales.tau
    camp = rz.campbell(system, speeds=speeds * tau)
    crit = np.array([c.speed for c in camp.critical_speeds()]) / tau
    seconds = time.perf_counter() - t0
    out = figures(system, WINDOW)  # the 0 and 1500 rad/s frequencies (not timed)
    out["crit"] = crit
    out["dof"] = system.M.shape[0]
    return out, seconds


CUTOFF = 2.0
REDUCED_SIZES = (16, 20, 24)
REPEATS = 5  # the reduced task takes under a second: the median of 5 runs (ROSS's 20 s: one run)


def underdamped(lam, count):
    """The lowest ``count`` positive frequencies of modes with damping ratio below 0.9."""
    f = np.sort(lam.imag[(lam.imag > 0) & (np.abs(lam.real) < 0.9 * np.abs(lam))])
    return f[:count]


def reduced_run(rotor, basis, n, speeds=SPEEDS, repeats=REPEATS):
    """Assembly, the reduced sweep (12 branches) and its full-model critical speeds: (figures, the
    median seconds of ``repeats`` runs). The 0 and 1500 rad/s frequencies are the reduced model's
    (its first and last speeds)."""
    from ritzedu.analysis.reduced import sweep

    tau = rotor.scales.tau

    def task():
        system = rz.assemble(rotor, basis, n)
        top = max(underdamped(rz.modal(system, speed=s * tau).eigenvalues, BRANCHES)[-1]
                  for s in (speeds[0], speeds[-1]))
        return system, sweep(system, speeds * tau, top=top, cutoff=CUTOFF)

    (system, sw), seconds = timed(task, repeats)
    crit = np.array([c.speed for c in sw.critical]) / tau
    out = {"crit": crit, "dof": sw.reduced.m, "f0": underdamped(sw.eigenvalues[0], 8) / tau,
           "f1": underdamped(sw.eigenvalues[-1], 8) / tau}
    out["crit_error"] = lambda ref: float(np.max(np.abs(crit / ref["crit"] - 1))) if crit.shape == ref["crit"].shape else np.inf
    full = rz.campbell(system, speeds=speeds * tau)  # untimed: the full diagram, to compare the branches
    worst = 0.0
    for lam, reduced in zip(full.eigenvalues, sw.frequencies):
        worst = max(worst, max(np.min(np.abs(reduced - f)) / f for f in underdamped(lam, BRANCHES)))
    out["branches"] = worst
    return out, seconds


def error(a, ref):
    if a["crit"].shape != ref["crit"].shape:
        return np.inf
    return max(float(np.max(np.abs(a[k] / ref[k] - 1), initial=0.0)) for k in ("crit", "f0", "f1"))


def timed(fn, repeats=1):
    """``(result, median seconds)`` of ``repeats`` calls of ``fn``."""
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return out, statistics.median(times)


def split_sections(path, parts):
    """The compressor's SI model with every section split into ``parts`` equal sections."""
    from ritzedu.model import ross
    from ritzedu.model.si_toml import dumps_si

    model = ross.read(path)
    sections = []
    for s in model["shaft"]["sections"]:
        for j in range(parts):
            sections.append({**s, "length": s["length"] / parts, "name": f"{s['name']} part {j}"})
    model["shaft"]["sections"] = sections
    return rz.loads(dumps_si(model))


def main():
    set_limits(work=1e15)  # these sweeps are larger than the interactive default of 2e12 flops
    path = R.compressor_file()
    model = rz.load(path)
    basis, why = basis_for(model)
    print(f"ROSS's compressor example: {path.name}; ritzedu basis {basis} ({why})", flush=True)

    # --- ROSS
    rotor = R.compressor()
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        rotor.run_modal(0.0, num_modes=2 * (BRANCHES + 2))
    first = time.perf_counter() - t0
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        rotor.run_campbell(SPEEDS, frequencies=BRANCHES)
    ross_s = time.perf_counter() - t0
    print(f"ROSS run_campbell, {SPEEDS.size} speeds, {BRANCHES} branches, {rotor.ndof} dof: {ross_s:.1f} s "
          f"(first run_modal, numba compilation: {first:.1f} s, not counted)", flush=True)

    # --- ritzedu: the reference, then the smallest size within TOL, timed on the full task
    t0 = time.perf_counter()
    system = rz.assemble(model, "piecewise-legendre", N_REF)
    ref = figures(system, WINDOW)
    print(f"ritzedu reference piecewise-legendre N = {N_REF} ({system.M.shape[0]} dof, {time.perf_counter() - t0:.0f} s): "
          "critical speeds " + ", ".join(f"{c:.4f}" for c in ref["crit"]) + " rad/s", flush=True)
    print(f"{'N':>4} {'dof':>5} {'max rel. error':>15} {'seconds':>8}  (assembly + Campbell diagram + critical speeds)")
    chosen = None
    for n in SIZES[basis]:
        result, seconds = ritz_run(model, basis, n)
        err = error(result, ref)
        print(f"{n:4d} {result['dof']:5d} {err:15.2e} {seconds:8.2f}", flush=True)
        if err <= TOL:
            chosen = (n, result["dof"], seconds, err)
            break
    if chosen is None:
        print(f"no size up to N = {SIZES[basis][-1]} within {TOL:g}")
        return 1
    n, dof, seconds, err = chosen
    print(f"\nritzedu {basis} N = {n}: {dof} dof (ROSS {rotor.ndof}; target <= {rotor.ndof / 10:g}), "
          f"{seconds:.1f} s, error {err:.1e}")
    print(f"speed-up: ROSS {ross_s:.1f} s / ritzedu {seconds:.1f} s = {ross_s / seconds:.2g}x (target >= 50x)")

    # --- the reduced sweep: the same model, the diagram from a modal reduction of it
    print(f"\nthe reduced sweep (ritzedu.analysis.reduced.sweep, cutoff {CUTOFF:g}: the non-spinning modes at the "
          "first and last speed up to the cutoff times the 12th frequency, pooled; critical speeds refined on "
          "the full model):")
    best = None
    for m_terms in REDUCED_SIZES:
        out, secs = reduced_run(model, basis, m_terms)
        err = error(out, ref)
        print(f"  N = {m_terms:3d} ({4 * m_terms} dof) reduced to {out['dof']} dof: {secs:5.2f} s, max rel. error "
              f"{err:.1e} (critical speeds {out['crit_error'](ref):.1e}), branches against the full model's "
              f"diagram {out['branches']:.1e}; ROSS / ritzedu = {ross_s / secs:.0f}x", flush=True)
        if best is None and err <= TOL:
            best = (m_terms, out["dof"], secs, err, out["branches"])
    if best is not None:
        m_terms, dof, secs, err, branches = best
        print(f"ritzedu reduced sweep, N = {m_terms}: {dof} dof (ROSS {rotor.ndof}; target <= {rotor.ndof / 10:g}), "
              f"{secs:.2f} s, error {err:.1e} (its 12 branches {branches:.1e} from the full model's)")
        print(f"speed-up: ROSS {ross_s:.1f} s / ritzedu {secs:.2f} s = {ross_s / secs:.0f}x (target >= 50x)")

    # --- cost growth: one Campbell speed (assembly apart)
    print("\ncost of one speed (eigenvalues, vectors, tracking; the mean of 3) against N, 55 sections:")
    for m in sorted({SIZES[basis][0], n, SIZES[basis][-1]}):
        system = rz.assemble(model, basis, m)
        _, s = timed(lambda: rz.campbell(system, speeds=SPEEDS[40:43] * model.scales.tau), repeats=1)
        print(f"  N = {m:4d}: {system.M.shape[0]:5d} dof, {s / 3:.2f} s per speed", flush=True)
    print("assembly against the number of sections (each split into equal parts: the same rotor; equal "
          "neighbours are no step, so the piecewise elements stay the same), N fixed:")
    for parts in (1, 2, 4):
        split = split_sections(path, parts)
        _, s = timed(lambda: rz.assemble(split, basis, n))
        print(f"  {55 * parts:4d} sections: N = {n}, assembly {s:.2f} s", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
