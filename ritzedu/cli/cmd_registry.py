"""``ritzedu bases`` and ``ritzedu bearings``: what is registered, with distributions.

The table lists the usable plugins by the name to write (``DISTRIBUTION:NAME``
where a name is registered by several distributions); plugins that fail to load
are listed once, apart, with their error. Classes registered in the running
process (:func:`ritzedu.registry.register`) show the distribution ``(session)``.
"""

from __future__ import annotations

from ..tables import text_table
from . import emit_json


def register(sub):
    for name, help_text in (("bases", "registered basis families"), ("bearings", "registered bearing models")):
        p = sub.add_parser(name, help=help_text)
        p.add_argument("--json", action="store_true", help="print JSON")
        p.set_defaults(func=run, registry_name=name)


def _describe(name, registry, entry):
    from ..errors import RegistryError

    row = {"name": name, "qualified": entry.qualified, "distribution": entry.distribution,
           "target": entry.value}
    try:
        obj = registry.load_entry(entry)
    except RegistryError:  # reported, not raised: a broken plugin must not break the listing
        row.update(status="failed", error=registry.load_error(entry))
        return row
    row.update(status="ok", description=getattr(obj, "description", ""))
    params = getattr(obj, "parameters", None)
    if params is not None and not callable(params):
        row["parameters"] = [{"name": p.name, "meaning": p.meaning, "kind": p.kind, "unit (SI)": p.si_unit,
                              "default": p.default} for p in params]
    return row


def run(args):
    from .. import registry as reg

    registry = getattr(reg, args.registry_name)
    rows = [_describe(name, registry, entry) for name, entry in registry.entries()]
    if args.json:
        emit_json(rows)
        return 0
    ok = [r for r in rows if r["status"] == "ok"]
    print(text_table(["name", "distribution", "description"], [[r["name"], r["distribution"], r["description"]]
                                                               for r in ok]))
    for bare, entries in registry.clashes:
        if not any(e.distribution == reg.OWN_DISTRIBUTION for e in entries):
            print(f"note: {bare!r} is registered by " + " and ".join(repr(e.distribution) for e in entries)
                  + "; write " + " or ".join(repr(e.qualified) for e in entries))
    for r in ok:
        if "parameters" in r:
            params = ", ".join(f"{p['name']} [{p['unit (SI)']}]" for p in r["parameters"])
            print(f"  {r['name']}: {params}")
    failed = [r for r in rows if r["status"] == "failed"]
    if failed:
        print(f"failed to load ({len(failed)}, not usable):")
        for r in failed:
            print(f"  {r['name']} (distribution {r['distribution']!r}, {r['target']}): {r['error']}")
    return 0
