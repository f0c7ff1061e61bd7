"""``ritzedu convert``: a ROSS rotor file as the equivalent ritzedu SI model file (ritzedu.model.ross)."""

from __future__ import annotations


def register(sub):
    p = sub.add_parser(
        "convert", help="write the ritzedu SI model file of a ROSS rotor file",
        description="Read a rotor file saved by ROSS (ross.Rotor.save: TOML or JSON with a ross_version key) "
                    "and write the equivalent ritzedu SI model file: one [[shaft.sections]] per ROSS node "
                    "(layered elements as [[shaft.sections.layers]], ROSS's shear coefficients), disks, "
                    "bearings and seals (tabulated, spline, extrapolated as ROSS does; ROSS x -> y, y -> z). "
                    "What does not map is refused with one line naming the element; axial coefficients "
                    "are dropped with a warning. Without -o the file is printed.")
    p.add_argument("source", metavar="FILE", help="a ROSS rotor file (.toml or .json)")
    from . import nonempty

    p.add_argument("-o", "--output", metavar="MODEL", type=nonempty, help="the SI model file to write (e.g. compressor.toml)")
    p.set_defaults(func=run)


def run(args):
    from pathlib import Path

    from ..model import ross
    from ..model.si_toml import dumps_si
    from . import CLIError

    source = Path(args.source)
    model = ross.read(source)
    header = (f"ritzedu SI model file converted from the ROSS rotor file {source.name} by `ritzedu convert`.\n"
              "ROSS x -> ritzedu y, ROSS y -> ritzedu z (kxy -> kyz, kyx -> kzy); ROSS's axial and torsional\n"
              "degrees of freedom are not modelled (uncoupled from the lateral ones in these elements).")
    text = dumps_si(model, header)
    if args.output is None:
        print(text, end="")
        return 0
    out = Path(args.output)
    if out.resolve() == source.resolve():
        raise CLIError(f"-o {args.output}: is the ROSS file itself; give another file name")
    if out.suffix != ".toml":
        raise CLIError(f"-o {args.output}: a model file ends in .toml (e.g. {out.with_suffix('.toml').name})")
    if not out.parent.is_dir():
        raise CLIError(f"-o {args.output}: the folder {str(out.parent)!r} does not exist")
    from .._files import write_text

    write_text(out, text, "-o")
    n = model["shaft"]["sections"]
    print(f"wrote {out}: {len(n)} sections, {len(model.get('disks', []))} disks, "
          f"{len(model.get('bearings', []))} bearings, {len(model.get('seals', []))} seals")
    return 0
