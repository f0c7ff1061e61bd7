"""``ritzedu critical``, ``campbell`` and ``modal``."""

from __future__ import annotations

from . import (SPEED_HELP, add_model_options, build_system, emit_json, plot_path, positive_int, positive_speed,
               resolve_speed, speed_range, speed_value)
from .cmd_unbalance import station


def register(sub):
    p = sub.add_parser("critical", help="critical speeds (crossings with the 1X line, or nX)")
    add_model_options(p)
    p.add_argument("--max-speed", type=positive_speed, default=50.0, help="largest spin speed (default: 50; " + SPEED_HELP + ", e.g. 1500rad/s)")
    p.add_argument("--orders", default="1", help="comma-separated nX orders (default: 1)")
    p.add_argument("--estimate", action="store_true",
                   help="require the a-posteriori error estimates (the default for hierarchical families; with "
                        "this flag a family without them is an error)")
    p.add_argument("--no-estimate", action="store_true",
                   help="leave out the error estimates (they cost one continuation of each critical speed "
                        "through the smaller series, about one more Campbell scan)")
    p.add_argument("--amplification", choices=("damping", "response"), default="damping",
                   help="amplification factor (API 684) of each critical speed: 'damping' (default) 1/(2 zeta); "
                        "'response' from the half-power points of the resolved unbalance response (eccentricity "
                        "1e-3 on every disk, seen at --at), 1/(2 zeta) where no resolved peak belongs to a 1X "
                        "critical speed or the rotor has no disks. The JSON and a line under the table name the "
                        "source of each value.")
    p.add_argument("--at", type=station, default=None, metavar="X",
                   help="station x of the response for --amplification response (default: the first disk)")
    p.add_argument("--all-modes", action="store_true",
                   help="also list overdamped modes (damping ratio >= 0.9), which are not critical speeds")
    p.set_defaults(func=run_critical)

    p = sub.add_parser("campbell", help="Campbell diagram: tracked whirl-frequency branches against speed")
    add_model_options(p)
    p.add_argument("--speeds", type=speed_range, default="0:50:201",
                   help="START:STOP:COUNT (default: 0:50:201); the speeds " + SPEED_HELP
                        + ", written once for START and STOP (0:1500rad/s:100) or on each")
    p.add_argument("--branches", type=positive_int, default=12, help="branches to report (default: 12)")
    p.add_argument("--plot", metavar="FILE.png", type=plot_path,
                   help="write the diagram with the 1X line to this file (.png, .pdf, .svg, ...)")
    p.set_defaults(func=run_campbell)

    p = sub.add_parser("modal", help="modes at one spin speed")
    add_model_options(p)
    p.add_argument("--speed", type=speed_value, required=True,
                   help="spin speed: " + SPEED_HELP + " (e.g. 4.0, 500rad/s, 4775rpm, 80Hz)")
    p.add_argument("--modes", type=positive_int, default=12, help="modes to report (default: 12)")
    p.set_defaults(func=run_modal)


def _orders(text):
    from . import CLIError

    try:
        orders = tuple(int(t) for t in text.split(","))
    except ValueError:
        raise CLIError(f"--orders {text!r}: expected whole numbers like 1 or 1,2") from None
    if any(o < 1 for o in orders):
        raise CLIError(f"--orders {text!r}: orders must be >= 1")
    return orders


def _grid_count(max_speed):
    from ..analysis.critical import search_count

    return search_count(max_speed)


def run_critical(args):
    from ..analysis import campbell

    if args.estimate and args.no_estimate:  # before any work
        from . import CLIError

        raise CLIError("--estimate and --no-estimate: give one of them")
    orders = _orders(args.orders)
    system = build_system(args)
    max_speed = resolve_speed(args.max_speed, system, "--max-speed")
    result = campbell(system, max_speed=max_speed, count=_grid_count(max_speed * max(orders)))
    cs = result.critical_speeds(orders=orders, all_modes=args.all_modes)
    if args.amplification == "response":
        from ..response.amplification import amplification_from_response, amplification_sources

        cs = amplification_from_response(cs, at=args.at)
        sources = amplification_sources(cs)
    note = None
    if not args.no_estimate:
        from ..convergence.estimate import with_estimates

        cs, note = with_estimates(system, cs, required=args.estimate)
    if args.json:
        emit_json({"model": system.rotor.name, "basis": args.basis, "terms": args.terms,
                   "critical_speeds": cs.to_dict(), "accuracy": note})
    else:
        print(cs)
        if args.amplification == "response":
            print(sources)
        if note:
            print(note)
    return 0


def run_campbell(args):
    from ..analysis import campbell

    system = build_system(args)
    result = campbell(system, speeds=resolve_speed(args.speeds, system, "--speeds"))
    if args.plot:
        from ..plotting.figures import save_figure

        save_figure(lambda ax: result.plot(ax=ax), args.plot, what="--plot")
    if args.json:
        emit_json(result.to_dict(branches=range(min(args.branches, result.n_branches))))
    else:
        print(result)
        if args.plot:
            print(f"wrote {args.plot}")
    return 0


def run_modal(args):
    from ..analysis import modal

    system = build_system(args)
    result = modal(system, resolve_speed(args.speed, system, "--speed"))
    if args.json:
        emit_json(result.to_dict(args.modes))
    else:
        print(result._title() + "\n" + result.table(args.modes))
    return 0
