"""``ritzedu converge``: the rezoning study (critical speeds against N) for several families."""

from __future__ import annotations

from . import CLIError, emit_json, positive_float


def register(sub):
    p = sub.add_parser("converge", help="rezoning study: critical speeds against N for several basis families")
    p.add_argument("model", metavar="MODEL", help="a TOML model file or a built-in example name (e.g. lee2002)")
    p.add_argument("--basis", default="free-free-eb",
                   help="comma-separated basis families (default: free-free-eb)")
    p.add_argument("--terms", default="4:20", help="START:STOP[:STEP], STOP included (default: 4:20)")
    p.add_argument("--max-speed", type=positive_float, default=50.0, help="largest spin speed (default: 50)")
    p.add_argument("--count", type=int, default=101, help="speeds on the search grid (default: 101)")
    p.add_argument("--reference", metavar="FAMILY:N",
                   help="compute reference critical speeds with this family and size, e.g. piecewise-legendre:30")
    p.add_argument("--plot", metavar="FILE.png", help="write the error (or speed) against N plot to a PNG")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=run)


def run(args):
    from ..analysis.convergence import convergence_study, parse_terms

    bases = [b.strip() for b in args.basis.split(",") if b.strip()]
    if not bases:
        raise CLIError(f"--basis {args.basis!r}: expected one or more family names, e.g. legendre,eb-modes")
    if args.count < 2:
        raise CLIError(f"--count {args.count}: expected at least 2 speeds")
    result = convergence_study(args.model, bases, parse_terms(args.terms), max_speed=args.max_speed,
                               count=args.count, reference=args.reference)
    if args.plot:
        from ..plotting.figures import save_figure

        save_figure(lambda ax: result.plot(ax=ax), args.plot)
    if args.json:
        emit_json(result.to_dict())
    else:
        print(result)
        if args.plot:
            print(f"wrote {args.plot}")
    return 0
