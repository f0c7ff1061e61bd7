"""``ritzedu study``: a Monte Carlo / Latin-hypercube / grid parameter study (one row per sample)."""

from __future__ import annotations

from . import _positive_int as _count
from . import SPEED_HELP, add_model_options, csv_path, load_model, nonempty, positive_speed, resolve_speed


def register(sub):
    p = sub.add_parser(
        "study", help="parameter study: vary model parameters, one row of outputs per sample",
        description="Sample the parameters given by --vary PATH=DIST (DIST: normal(MEAN,SD), uniform(LOW,HIGH), "
                    "truncnormal(MEAN,SD,LOW,HIGH), triangular(LOW,MODE,HIGH), lognormal(MEDIAN,SIGMA), "
                    "linspace(START,STOP,COUNT) or V1,V2,...) and run --analysis on each sample. Prints a table, "
                    "writes --csv FILE, or prints JSON {design, seed, analysis, parameters, outputs, nominal, rows}.")
    add_model_options(p)
    p.add_argument("--vary", action="append", required=True, metavar="PATH=DIST",
                   help="a parameter path and its distribution or values, e.g. 'bearings[0].kyy=normal(407.4,20)'")
    p.add_argument("--samples", type=_count, default=100, help="samples (grid: points per distribution; default 100)")
    p.add_argument("--design", choices=("monte-carlo", "latin-hypercube", "grid"), default="monte-carlo")
    p.add_argument("--analysis", choices=("critical", "stability", "unbalance", "campbell"), default="critical")
    p.add_argument("--seed", type=int, default=None, help="random seed (reproducible rows)")
    p.add_argument("--max-speed", type=positive_speed, default=50.0, help="largest spin speed (default: 50; " + SPEED_HELP + ", e.g. 1500rad/s)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=_count, default=None, help="a local process pool of this many workers")
    where.add_argument("--scheduler", metavar="ADDR", type=nonempty, help="a Dask scheduler, e.g. tcp://HOST:8786")
    p.add_argument("--csv", metavar="FILE", type=csv_path, help="write the rows to a CSV file")
    p.set_defaults(func=run)


def _vary(items):
    from . import CLIError

    out = {}
    for item in items:
        path, sep, spec = item.partition("=")
        if not sep or not path.strip() or not spec.strip():
            raise CLIError(f"--vary {item!r}: expected PATH=DIST, e.g. 'bearings[0].kyy=normal(407.4,20)'")
        if path.strip() in out:
            raise CLIError(f"--vary {item!r}: {path.strip()} is varied twice")
        out[path.strip()] = spec.strip()
    return out


def _connect(address):
    """A Dask client of the scheduler at ``address``; whatever fails on the way (no such host, a
    refused connection, a ``tls://`` address without TLS settings: Dask raises a TypeError) is one
    error line naming --scheduler."""
    from . import CLIError
    from ._contract import one_line

    try:
        from distributed import Client
    except ImportError:
        raise CLIError(f"--scheduler {address}: needs the 'distributed' package (pip install distributed)") from None
    try:
        return Client(address, timeout=10)
    except Exception as exc:  # noqa: BLE001 - any failure to connect is the address's or the setup's
        hint = (" (a tls:// address needs Dask's TLS settings: distributed.comm.tls in its configuration)"
                if address.strip().lower().startswith("tls://") else "")
        raise CLIError(f"--scheduler {address}: cannot connect: {type(exc).__name__}: {one_line(exc)}{hint}; "
                       "expected the address of a running Dask scheduler, e.g. tcp://HOST:8786") from None


def run(args):
    from ..assembly import assemble
    from ..results import jsonable
    from ..studies import study
    from . import emit_json

    vary = _vary(args.vary)
    if args.workers is not None:  # before the model is even assembled
        from .._budget import check_memory
        from ..studies.executors import WORKER_BYTES

        check_memory(args.workers * WORKER_BYTES, f"--workers {args.workers}: a pool of {args.workers} worker "
                     "processes", "use fewer workers")
    system = assemble(load_model(args), basis=args.basis, terms=args.terms)
    options = {"max_speed": resolve_speed(args.max_speed, system, "--max-speed")}
    client = None
    executor = args.workers
    if args.scheduler:
        client = _connect(args.scheduler)
        executor = client.get_executor()
    try:
        result = study(system, vary, design=args.design, samples=args.samples, seed=args.seed,
                       analysis=args.analysis, executor=executor,
                       progress=None if not args.json else False, **options)
    finally:
        if client is not None:
            client.close()
    if args.csv:
        from .._files import writing

        with writing(args.csv, "--csv") as tmp:
            result.frame.to_csv(tmp, index=False)
    if args.json:
        emit_json(jsonable(result.to_dict()))
    else:
        print(result)
        if args.csv:
            print(f"wrote {args.csv}")
    return 130 if result.interrupted else 0
