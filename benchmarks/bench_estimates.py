"""Error estimates of critical speeds against their true errors: the ratio estimate / true, before and after.

Run: ``python benchmarks/bench_estimates.py [--fem ELEMENTS]``. For five rotors (lee2002,
crosscoupled, a pinned-pinned shaft with a disk, a clamped-free shaft with a disk, three
bearings under two disks), the five built-in families and N = 6, 8, 10, 14 (leading
blocks of one size-14 assembly per family), every critical speed below 48 gets an error
estimate from :func:`ritzedu.convergence.estimate_critical_speeds` ("after": the
observed-convergence rule of :mod:`ritzedu.convergence.tail`) and from the rule it
replaced ("before", kept here as :func:`old_bound`: 1.5 max d_n n^2 / N over the last
four increments). The true error is |Omega_N - Omega_ref|, the reference being the
piecewise-legendre family at N = 30 (exponentially convergent; N = 30 and 40 agree to
1e-12), cross-checked with ``--fem`` against the finite-element model at that many
elements. Ratios are taken where the true error is measurable (>= 1e-9 Omega, the
tolerance critical speeds are solved to); "below" counts the cases where an estimate is
smaller than the true error (must be 0); "unresolved" the cases reported as unknown.

Measured on the day the rule changed (one BLAS thread, ~3 min)::

    family               cases   before: unres.  min  median     max   after: unres.  min  median     max
    (filled in by the run below; see the commit that introduced this file)
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

import ritzedu as rz
from ritzedu.convergence.leading import follow_critical_speeds, leading_block
from ritzedu.convergence.rezoning import newton_crossings
from ritzedu.convergence import estimate_critical_speeds, match_speeds
from ritzedu.model import Bearing, Disk, Rotor, Shaft, Supports

FAMILIES = ("free-free-eb", "eb-modes", "legendre", "piecewise-legendre", "timoshenko")
SIZES = (6, 8, 10, 14)
GRID = dict(max_speed=48.0, count=49)
MEASURABLE = 1e-9


def pinned_disk():
    """Pinned-pinned shaft with one off-centre disk, no bearings: undamped, gyroscopic."""
    return Rotor(Shaft(2738.0, 0.02499), disks=(Disk(0.35, 0.6, 0.12, 0.085),),
                 supports=Supports("pinned", "pinned"), name="pinned-disk")


def clamped_free():
    """Clamped-free (overhung) shaft with a disk near the free end."""
    return Rotor(Shaft(2738.0, 0.02499), disks=(Disk(0.7, 0.5, 0.1, 0.07),),
                 supports=Supports("clamped", "free"), name="clamped-free")


def three_bearings():
    """Free ends on three anisotropic damped bearings, two disks."""
    def b(x, ky, kz, c):
        return Bearing(x, "linear", dict(kyy=ky, kzz=kz, cyy=c, czz=c))

    return Rotor(Shaft(2738.0, 0.02499), disks=(Disk(0.3, 0.4, 0.07, 0.05), Disk(0.8, 0.3, 0.06, 0.045)),
                 bearings=(b(0.0, 800.0, 1000.0, 3.0), b(0.55, 1500.0, 1300.0, 4.0), b(1.0, 600.0, 900.0, 2.0)),
                 name="three-bearings")


ROTORS = {"lee2002": lambda: rz.load("lee2002"), "crosscoupled": lambda: rz.load("crosscoupled"),
          "pinned-disk": pinned_disk, "clamped-free": clamped_free, "three-bearings": three_bearings}


def old_bound(values, terms):
    """The rule before issue 10: 1.5 max_n d_n n^2 / N over the last four increments, at least
    1e-9 |value|; inf when an entry is missing. ``values`` for sizes terms - 4 .. terms."""
    v = np.asarray(values, dtype=float)
    w = max(1, min(4, int(terms) - 1))
    last = v[-(w + 1):]
    if last.size < 2 or not np.all(np.isfinite(last)):
        return math.inf
    ns = np.arange(terms - last.size + 2, terms + 1)
    return max(1.5 * float(np.max(np.abs(np.diff(last)) * ns ** 2)) / terms, 1e-9 * abs(v[-1]))


def supported(family, rotor):
    return all(family.supports(f, *rotor.supports.plane(p)) for f in ("displacement", "rotation") for p in "yz")


def cases(rotor, reference, families=FAMILIES, sizes=SIZES):
    """Rows (family, N, speed, true error, new estimate, old estimate) for every critical speed
    found that pairs with a reference one."""
    rows = []
    for fam in families:
        family = rz.bases.get_family(fam)
        if not supported(family, rotor):
            continue
        big = rz.assemble(rotor, fam, max(sizes))
        for n in sizes:
            system = leading_block(big, n)
            found = newton_crossings(rz.campbell(system, **GRID))
            new = estimate_critical_speeds(system, found)
            _, smaller, _ = follow_critical_speeds(system, found, range(max(1, n - 4), n))
            pick = match_speeds(found.speeds, reference, 0.3)
            for k, i in enumerate(pick):
                if i < 0:
                    continue
                seq = np.append(smaller[::-1, i], found[i].speed)
                old = old_bound(seq, n) if new[i].tail <= 0.1 else math.inf
                rows.append((fam, n, found[i].speed, abs(found[i].speed - reference[k]), new[i].error, old))
    return rows


def summary(rows):
    """(cases, unresolved, below, min, median, max) of the ratios estimate / true error."""
    out = {}
    for col, name in ((5, "before"), (4, "after")):
        est = np.array([r[col] for r in rows])
        true = np.array([r[3] for r in rows])
        speed = np.array([r[2] for r in rows])
        below = int(np.sum(est < true))
        ok = np.isfinite(est) & (true >= MEASURABLE * np.abs(speed))
        ratio = est[ok] / true[ok]
        out[name] = (len(rows), int(np.sum(~np.isfinite(est))), below,
                     *(np.array([ratio.min(), np.median(ratio), ratio.max()]) if ratio.size else [np.nan] * 3))
    return out


def report(rows):
    head = (f"{'family':<20}{'cases':>6}   before: unres. below    min   median      max"
            f"   after: unres. below    min   median      max")
    print(head)
    groups = {fam: [r for r in rows if r[0] == fam] for fam in FAMILIES}
    groups["all"] = rows
    for name, group in groups.items():
        if not group:
            continue
        s = summary(group)
        cells = [f"{name:<20}{len(group):>6}"]
        for key in ("before", "after"):
            _, unres, below, lo, med, hi = s[key]
            cells.append(f"{unres:>15}{below:>6}{lo:>7.2g}{med:>9.3g}{hi:>9.2g}")
        print("".join(cells))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fem", type=int, default=0, metavar="ELEMENTS",
                        help="cross-check the reference against the FE model with this many elements")
    args = parser.parse_args()
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        return run(args)
    with threadpool_limits(1):
        return run(args)


def run(args):
    start = time.perf_counter()
    rows = []
    for name, make in ROTORS.items():
        rotor = make()
        reference = newton_crossings(rz.campbell(rz.assemble(rotor, "piecewise-legendre", 30), **GRID)).speeds
        line = f"{name}: reference piecewise-legendre N=30 {np.round(reference, 6).tolist()}"
        if args.fem:
            from ritzedu.fem import assemble_fem

            fe = rz.campbell(assemble_fem(rotor, args.fem), **GRID).critical_speeds().speeds
            pick = match_speeds(fe, reference, 0.05)
            diff = np.abs(fe[pick] - reference) / reference
            line += f"; FE {args.fem} elements differs by at most {np.max(np.where(pick >= 0, diff, np.inf)):.1e}"
        print(line)
        rows += cases(rotor, reference)
    print()
    report(rows)
    print(f"\n{time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    main()
