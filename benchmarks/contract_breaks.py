"""Count the input-contract breaks of issue 11 ("Inputs (CLI and API)") and item 4 of issue 10.

Not a test: a before/after tally. Each CLI case runs ``python -m ritzedu`` in a subprocess
(address space limited to 2 GiB, 120 s timeout) and checks the contract: exit 0 or 2 (1 only
with "internal error"), at most one stderr line, no traceback, strict JSON with --json, plus
the case's own expectation (e.g. "must be refused"). Each API case runs in-process and
expects a ritzedu error (or, for the round trips, equality).

    OPENBLAS_NUM_THREADS=1 python benchmarks/contract_breaks.py [-v] [--api]

Measured (61 cases: 35 CLI, 26 API): at bdf1e1c (before issue 11) 48 breaks (CLI 28, API 20);
on branch inputs (merged with core, plugins and main) 0. To measure another tree, run the
script from that tree's folder with ``PYTHONPATH`` pointing at it.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
from pathlib import Path

LEE = """name = "lee2002"
[shaft]
kappa_prime = 2738.0
radius = 0.02499
{shaft_extra}
[[disks]]
x = 1.0
mass_ratio = 0.4775
polar_gyration = 0.07303
transverse_gyration = 0.05164
{disk_extra}
[[bearings]]
x = 0.0
model = "linear"
kyy = {k}
kzz = 651.9
cyy = 5.093
czz = 5.093
{bearing_extra}
[[bearings]]
x = 0.5
model = "linear"
kyy = 407.4
kzz = 651.9
"""

SI = """units = "SI"
[shaft]
{shaft}
[[bearings]]
x = 0.0
model = "linear"
kyy = 1e6
kzz = 1e6
"""

SI_SHAFT = {"length": "1.0", "diameter": "0.05", "youngs_modulus": "2.1e11", "density": "7800.0",
            "poisson_ratio": "0.3"}


def lee(k="407.4", shaft_extra="", disk_extra="", bearing_extra=""):
    return LEE.format(k=k, shaft_extra=shaft_extra, disk_extra=disk_extra, bearing_extra=bearing_extra)


def si(drop=(), extra=""):
    lines = [f"{k} = {v}" for k, v in SI_SHAFT.items() if k not in drop]
    return SI.format(shaft="\n".join(lines)) + extra


def many_disks(n):
    body = lee().split("[[bearings]]", 1)
    disks = "".join(f"[[disks]]\nx = {i / n!r}\nmass_ratio = 0.01\n" for i in range(n))
    return body[0] + disks + "[[bearings]]" + body[1]


def free_shaft():
    return 'name = "free"\n[shaft]\nkappa_prime = 2738.0\nradius = 0.025\n'


def cases(tmp: Path):
    """(label, argv, file text or bytes or None, expectation) with MODEL standing for the file."""
    deep = "[" * 5000 + "]" * 5000
    yield "400-digit integer", ["critical", "MODEL"], lee(k="1" + "0" * 400), "refused"
    yield "5000-deep array", ["critical", "MODEL"], lee(bearing_extra=f"cxy = {deep}"), "refused"
    yield "SI without length", ["critical", "MODEL"], si(drop=("length",)), "refused"
    yield "SI without density", ["critical", "MODEL"], si(drop=("density",)), "refused"
    yield "SI bearings = 5", ["critical", "MODEL"], si().split("[[bearings]]")[0].replace(
        'units = "SI"', 'units = "SI"\nbearings = 5'), "refused"
    yield "tabulated file = 5", ["critical", "MODEL"], lee(bearing_extra="")[:0] + lee().replace(
        'x = 0.5\nmodel = "linear"\n', 'x = 0.5\nmodel = "tabulated"\nfile = 5\n', 1), "refused"
    yield "non-UTF-8 file", ["critical", "MODEL"], lee().replace("lee2002", "lee\xe9").encode("latin-1"), "names-file"
    yield "UTF-8 BOM", ["critical", "MODEL"], b"\xef\xbb\xbf" + lee().encode(), "ok"
    yield "directory as model", ["critical", str(tmp)], None, "says-directory"
    yield "external_damping = 1e308", ["critical", "MODEL"], lee(shaft_extra="external_damping = 1e308"), "refused"
    yield "bearing k = 1e18", ["critical", "MODEL"], lee(k="1e18"), "refused"
    yield "bearing k = -1e300", ["critical", "MODEL"], lee(k="-1e300"), "refused"
    yield "mass_ratio = 1e300", ["critical", "MODEL"], lee(disk_extra="").replace("0.4775", "1e300"), "refused:mass_ratio"
    yield "disk name = 5", ["critical", "MODEL"], lee(disk_extra="name = 5"), "refused"
    yield "bearing name = [1, 2]", ["critical", "MODEL"], lee(bearing_extra="name = [1, 2]"), "refused"
    yield "disk name with DEL", ["critical", "MODEL"], lee(disk_extra='name = "a\\u007fb"'), "refused"
    yield "--speeds 0:1e300:5", ["campbell", "lee2002", "--speeds", "0:1e300:5"], None, "refused"
    yield "critical --max-speed 1e6", ["critical", "lee2002", "--max-speed", "1e6"], None, "refused"
    yield "campbell 10^7 speeds", ["campbell", "lee2002", "--speeds", "0:10:10000000"], None, "refused"
    yield "10000 disks", ["critical", "MODEL"], many_disks(10000), "refused"
    yield "--terms 100000", ["modal", "lee2002", "--speed", "1", "--terms", "100000"], None, "refused"
    yield "unbalance 10^8 speeds", ["unbalance", "lee2002", "--at", "1", "--speeds", "0:10:100000000"], None, "refused"
    yield "--modes -1", ["modal", "lee2002", "--speed", "1", "--modes", "-1"], None, "refused"
    yield "--modes 0", ["modal", "lee2002", "--speed", "1", "--modes", "0"], None, "refused"
    yield "--branches -3", ["campbell", "lee2002", "--branches", "-3", "--speeds", "0:5:3"], None, "refused"
    yield "--plot DIR", ["campbell", "lee2002", "--speeds", "0:5:3", "--plot", str(tmp)], None, "refused"
    yield "--plot ''", ["campbell", "lee2002", "--speeds", "0:5:3", "--plot", ""], None, "refused"
    yield "--plot no extension", ["campbell", "lee2002", "--speeds", "0:5:3", "--plot", str(tmp / "fig")], None, \
        "refused"
    yield "--plot missing folder", ["campbell", "lee2002", "--speeds", "0:5:3", "--plot",
                                    str(tmp / "nope" / "f.png")], None, "refused"
    yield "--plot .xyz", ["campbell", "lee2002", "--speeds", "0:5:3", "--plot", str(tmp / "f.xyz")], None, "refused"
    yield "--plot f.svg writes f.svg", ["campbell", "lee2002", "--speeds", "0:5:3", "--plot",
                                        str(tmp / "f.svg")], None, ("writes", tmp / "f.svg")
    yield "free shaft campbell --json", ["campbell", "MODEL", "--speeds", "0:5:3", "--json"], free_shaft(), "ok"
    yield "free shaft modal --json", ["modal", "MODEL", "--speed", "1", "--json"], free_shaft(), "ok"
    yield "free shaft critical --json", ["critical", "MODEL", "--json", "--max-speed", "5"], free_shaft(), "ok"
    yield "| head", ["campbell", "lee2002", "--speeds", "0:50:2001", "--json"], None, "head"


def run_cli(argv, tmp, text, head=False):
    model = None
    if text is not None:
        model = tmp / "model.toml"
        model.write_bytes(text if isinstance(text, bytes) else text.encode())
    argv = [str(model) if a == "MODEL" else a for a in argv]

    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))

    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "PYTHONWARNINGS": ""}
    cmd = [sys.executable, "-m", "ritzedu", *argv]
    if head:
        cmd = ["bash", "-c", " ".join(map(repr, cmd)) + " | head -1 >/dev/null"]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120, preexec_fn=limit, env=env)
    except subprocess.TimeoutExpired:
        return None, "", "timeout"
    return p.returncode, p.stdout, p.stderr


def judge(code, out, err, argv, expect):
    """The list of contract breaks of one run (empty: fine)."""
    bad = []
    if code is None:
        return ["timeout (no budget)"]
    lines = [ln for ln in err.splitlines() if ln.strip()]
    if "Traceback" in err:
        bad.append("traceback")
    if len(lines) > 1:
        bad.append(f"{len(lines)} stderr lines")
    if code not in (0, 2) and not (code == 1 and "internal error" in err):
        bad.append(f"exit {code}")
    if code == 0 and "--json" in argv and expect != "head":
        try:
            json.loads(out, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
        except ValueError as exc:
            bad.append(f"not strict JSON ({str(exc)[:40]})")
    if isinstance(expect, str) and expect.startswith("refused"):
        if code != 2:
            bad.append("not refused")
        elif ":" in expect and expect.split(":")[1] not in err:
            bad.append(f"{expect.split(':')[1]} not named")
    if expect == "head" and err.strip():
        bad.append("not quiet")
    if expect == "ok" and code != 0:
        bad.append("failed")
    if expect == "names-file" and ("model.toml" not in err or code != 2):
        bad.append("file not named")
    if expect == "says-directory" and "directory" not in err:
        bad.append("directory not said")
    if isinstance(expect, tuple) and not (code == 0 and expect[1].is_file()):
        bad.append(f"{expect[1].name} not written")
    return bad


def api_cases():
    """(label, callable) pairs; the callable returns a list of breaks."""
    import numpy as np

    import ritzedu as rz
    from ritzedu.errors import RitzeduError

    rotor = rz.load("lee2002")
    system = rz.assemble(rotor, "free-free-eb", 6)

    def refused(f):
        def check():
            try:
                f()
            except RitzeduError:
                return []
            except Exception as exc:  # noqa: BLE001
                return [f"foreign {type(exc).__name__}"]
            return ["accepted"]
        return check

    def roundtrip(name):
        def check():
            try:
                r = rotor.replace(name=name)
            except RitzeduError:
                return []  # refused at construction: fine
            try:
                return [] if rz.loads(rz.dumps(r)) == r else ["loads back different"]
            except Exception as exc:  # noqa: BLE001
                return [f"does not load back ({type(exc).__name__})"]
        return check

    def params_read_only():
        try:
            rz.load("lee2002").bearings[0].params["kyy"] = -1e6
        except TypeError:
            return []
        return ["params writable"]

    def hashable():
        try:
            hash(rotor)
        except TypeError:
            return ["unhashable"]
        return []

    u = rz.Unbalance(1.0, 0.4775, 1e-2)
    yield "unbalance= misspelt", refused(lambda: rz.unbalance_response(system, [1.0, 2.0], unbalance=[u]))
    yield "campbell basis= with a system", refused(lambda: rz.campbell(system, basis="legendre", count=3))
    yield "campbell max_speed=-5", refused(lambda: rz.campbell(system, max_speed=-5))
    yield "campbell count=1", refused(lambda: rz.campbell(system, count=1))
    yield "campbell count=2.7", refused(lambda: rz.campbell(system, count=2.7))
    yield "campbell 2-D speeds", refused(lambda: rz.campbell(system, speeds=[[0.0, 1.0], [2.0, 3.0]]))
    yield "mode_shape x=1.5", refused(lambda: rz.mode_shape(system, 1.0, x=1.5))
    yield "mode_shape mode=-1", refused(lambda: rz.mode_shape(system, 1.0, mode=-1))
    yield "campbell to_dict branches=[-1]", refused(
        lambda: rz.campbell(system, count=3).to_dict(branches=[-1]))
    yield "unbalance to_dict(1.5)", refused(lambda: rz.unbalance_response(system, [1.0, 2.0]).to_dict(1.5))
    yield "modal speed='fast'", refused(lambda: rz.modal(system, "fast"))
    yield "modal terms=0", refused(lambda: rz.modal(rotor, 1.0, terms=0))
    yield "assemble terms=2.5", refused(lambda: rz.assemble(rotor, terms=2.5))
    yield "Disk name=5", refused(lambda: rz.Disk(0.5, 1.0, name=5))
    yield "Bearing name=[1, 2]", refused(lambda: rz.Bearing(0.5, "linear", {"kyy": 1.0}, name=[1, 2]))
    yield "params read-only", params_read_only
    yield "hash(rotor)", hashable
    for label, name in (("newline", "a\nb"), ("CR", "a\rb"), ("NUL", "a\x00b"), ("DEL", "a\x7fb"),
                        ("quote+backslash", 'a"\\b'), ("tab", "a\tb")):
        yield f"save/load name with {label}", roundtrip(name)
    yield "rotor_from_si bearings=5", refused(lambda: rz.Rotor.from_si(
        length=1.0, diameter=0.05, youngs_modulus=2.1e11, density=7800.0, poisson_ratio=0.3, bearings=5))
    yield "rotor_from_si disks=[5]", refused(lambda: rz.Rotor.from_si(
        length=1.0, diameter=0.05, youngs_modulus=2.1e11, density=7800.0, poisson_ratio=0.3, disks=[5]))
    yield "strict JSON free shaft", lambda: _strict_json_free(rz, np)


def _strict_json_free(rz, np):
    free = rz.Rotor(rz.Shaft(2738.0, 0.025), name="free")
    data = rz.modal(free, 1.0, terms=4).to_dict()
    try:
        json.dumps(data, allow_nan=False)
    except ValueError:
        return ["to_dict not strict JSON"]
    return []


def main():
    verbose = "-v" in sys.argv
    cli_breaks = api_breaks = 0
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        print("CLI cases")
        for label, argv, text, expect in cases(tmp):
            if "--api" in sys.argv:
                break
            code, out, err = run_cli(argv, tmp, text, head=expect == "head")
            bad = judge(code, out, err, argv, expect)
            cli_breaks += bool(bad)
            print(f"  {'BREAK' if bad else 'ok   '} {label}: {', '.join(bad)}")
            if verbose and err:
                print("        " + err.strip().splitlines()[-1][:150])
    print("API cases")
    for label, check in api_cases():
        try:
            bad = check()
        except Exception as exc:  # noqa: BLE001
            bad = [f"case crashed: {type(exc).__name__}: {exc}"[:120]]
        api_breaks += bool(bad)
        print(f"  {'BREAK' if bad else 'ok   '} {label}: {', '.join(bad)}")
    print(f"contract breaks: CLI {cli_breaks}, API {api_breaks}, total {cli_breaks + api_breaks}")


if __name__ == "__main__":
    main()
