"""``ritzedu unbalance``: steady unbalance response at one station over a speed range."""

from __future__ import annotations

from . import (SPEED_HELP, CLIError, add_model_options, build_system, emit_json, nonnegative_float, plot_path,
               positive_float, resolve_speed, speed_range)


def register(sub):
    p = sub.add_parser("unbalance", help="steady unbalance response (magnitude, phase) at one station")
    add_model_options(p)
    p.add_argument("--speeds", type=speed_range, required=True,
                   help="START:STOP (adaptive: speeds chosen to resolve every peak at --at, the refined "
                        "peaks with half-power points and API 684 amplification factors listed) or "
                        "START:STOP:COUNT (COUNT uniform speeds, e.g. 0:50:401; peaks are the largest "
                        "samples, not refined); the speeds " + SPEED_HELP + ", written once for START "
                        "and STOP (0:1500rad/s) or on each")
    p.add_argument("--at", type=station, required=True, metavar="X", help="station x = X/L in [0, 1]")
    p.add_argument("--eccentricity", type=positive_float, default=1e-3,
                   help="eccentricity of every disk, scaled by L (default: 1e-3; phase 0)")
    p.add_argument("--scale-damping", type=nonnegative_float, default=1.0, metavar="F",
                   help="multiply the damping matrix by F (0.01: the paper's 1 %% case; default 1)")
    p.add_argument("--method", choices=("modal", "direct"), default="direct",
                   help="direct frequency response (Eq. 37, default) or modal sum (Eq. 34)")
    p.add_argument("--plot", metavar="FILE.png", type=plot_path, help="write magnitude and phase of v and w to a PNG")
    p.set_defaults(func=run_unbalance)


def station(text):
    import argparse

    value = nonnegative_float(text)
    if value > 1:
        raise argparse.ArgumentTypeError(f"expected a station x in [0, 1], got {text!r}")
    return value


def run_unbalance(args):
    from ..response import unbalance_response

    system = build_system(args)
    if not system.rotor.disks:
        raise CLIError(f"model {system.rotor.name!r} has no disks: the default unbalance sits on every disk")
    result = unbalance_response(system, resolve_speed(args.speeds, system, "--speeds"), eccentricity=args.eccentricity, method=args.method,
                                damping_scale=args.scale_damping, at=args.at)
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        axes = result.plot(x=args.at)
        fig = axes[0, 0].figure
        fig.tight_layout()
        from ..plotting.figures import write_figure

        write_figure(fig, args.plot, what="--plot")
    if args.json:
        emit_json(result.to_dict())
    else:
        print(f"Unbalance response of {system.rotor.name!r} at x = {args.at:g} ({args.method}, {system.label}, "
              f"eccentricity {args.eccentricity:g}, damping x{args.scale_damping:g}, "
              f"{result.speeds.size} speeds, {result.sweep})")
        print(result.table())
        print()
        print(result.peaks)
        if not result.peaks.refined:
            print("(the largest samples of the given speeds; --speeds START:STOP resolves the peaks)")
        if args.plot:
            print(f"wrote {args.plot}")
    return 0
