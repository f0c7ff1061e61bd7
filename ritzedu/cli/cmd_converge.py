"""``ritzedu converge``: the rezoning study (critical speeds against N) for several families."""

from __future__ import annotations

from . import (SPEED_HELP, CLIError, emit_json, load_model, nonempty, plot_path, positive_int, positive_speed,
               resolve_speed)


def register(sub):
    p = sub.add_parser("converge", help="rezoning study: critical speeds against N for several basis families")
    p.add_argument("model", metavar="MODEL", help="a TOML model file or a built-in example name (e.g. lee2002)")
    p.add_argument("--basis", default="free-free-eb",
                   help="comma-separated basis families (default: free-free-eb)")
    p.add_argument("--terms", default="4:20", help="START:STOP[:STEP], STOP included (default: 4:20)")
    p.add_argument("--max-speed", type=positive_speed, default=50.0, help="largest spin speed (default: 50; " + SPEED_HELP + ", e.g. 1500rad/s)")
    p.add_argument("--count", type=positive_int, default=101, help="speeds on the search grid (default: 101)")
    p.add_argument("--reference", metavar="FAMILY:N", type=nonempty,
                   help="compute reference critical speeds with this family and size, e.g. piecewise-legendre:30")
    p.add_argument("--fem", metavar="E1,E2,...", type=nonempty,
                   help="also the reference finite-element model with these numbers of elements, e.g. 5,10,20,40")
    p.add_argument("--estimate", action="store_true",
                   help="error estimates of each family's critical speeds at its largest N, from one assembly")
    p.add_argument("--plot", metavar="FILE.png", type=plot_path, help="write the error (or speed) against N plot to a PNG "
                   "(with --fem: error against degrees of freedom, Ritz families and FE on one plot)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=run)


def run(args):
    from ..convergence.study import convergence_study, parse_terms

    bases = [b.strip() for b in args.basis.split(",") if b.strip()]
    if not bases:
        raise CLIError(f"--basis {args.basis!r}: expected one or more family names, e.g. legendre,eb-modes")
    if args.count < 2:
        raise CLIError(f"--count {args.count}: expected at least 2 speeds")
    terms = parse_terms(args.terms)
    elements = _elements(args.fem) if args.fem is not None else None  # refused before any work
    args.model = load_model(args)  # the rotor, loaded once; an output over a file it read is refused here
    args.max_speed = resolve_speed(args.max_speed, args.model, "--max-speed")
    if elements is not None:
        from ..convergence.study import check_study_work

        check_study_work(f"--fem {args.fem}", [4 * (e + 1) for e in elements], args.count)
    result = convergence_study(args.model, bases, terms, max_speed=args.max_speed,
                               count=args.count, reference=args.reference)
    fem = _fem(args, elements) if elements is not None else None
    estimates = {}
    if args.estimate:
        from ..convergence.estimate import critical_speeds_with_errors

        for basis in bases:
            estimates[basis] = critical_speeds_with_errors(args.model, basis, max(terms), max_speed=args.max_speed)
    if args.plot:
        from ..plotting.figures import save_figure

        if fem is not None:
            from ..convergence.compare import compare_with_fem

            comparison = compare_with_fem(result, fem)
            save_figure(lambda ax: comparison.plot(ax=ax), args.plot, what="--plot")
        else:
            save_figure(lambda ax: result.plot(ax=ax), args.plot, what="--plot")
    if args.json:
        data = result.to_dict()
        if fem is not None:
            data["fem"] = fem.to_dict()
        if estimates:
            data["estimates"] = {basis: e.to_dict() for basis, e in estimates.items()}
        emit_json(data)
    else:
        print(result)
        if fem is not None:
            print()
            print(fem)
        for basis, e in estimates.items():
            print()
            print(e)
        if args.plot:
            print(f"wrote {args.plot}")
    return 0


def _elements(text):
    try:
        elements = tuple(int(t) for t in text.split(","))
    except ValueError:
        raise CLIError(f"--fem {text!r}: expected whole numbers of elements, e.g. 5,10,20") from None
    if min(elements) < 1 or any(b <= a for a, b in zip(elements, elements[1:])):
        raise CLIError(f"--fem {text!r}: expected increasing numbers of elements >= 1, e.g. 5,10,20")
    return elements


def _fem(args, elements):
    from ..fem.convergence import fem_convergence

    reference = args.reference if args.reference else None
    return fem_convergence(args.model, elements, max_speed=args.max_speed, count=args.count, reference=reference)
