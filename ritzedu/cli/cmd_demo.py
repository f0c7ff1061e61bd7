"""``ritzedu demo``: the paper's Table 1 and Fig. 3 for lee2002 (free-free-eb, N = 10)."""

from __future__ import annotations

from . import plot_path


def register(sub):
    p = sub.add_parser("demo", help="reproduce the paper's Table 1 and Fig. 3 (lee2002, free-free-eb, N=10)")
    p.add_argument("--out", default="lee2002-campbell.png", type=plot_path, help="PNG for the critical speed map "
                   "(default: lee2002-campbell.png)")
    p.set_defaults(func=run)


def run(args):
    from ..analysis import campbell
    from ..assembly import assemble
    from ..model import load
    from ..plotting.figures import save_figure

    system = assemble(load("lee2002"), "free-free-eb", 10)
    result = campbell(system, max_speed=50.0, count=201)
    cs = result.critical_speeds()
    print("Zirkelback & Ginsberg (2002), Table 1: lee2002 rotor, free-free Euler-Bernoulli basis, N = 10")
    print("(dimensionless speeds; rpm from tau = 0.0016 s)\n")
    print(cs.table())
    save_figure(lambda ax: result.plot(ax=ax, max_frequency=55.0), args.out, what="--out")
    print(f"\nFig. 3, the critical speed map with the 1X line: wrote {args.out}")
    return 0
