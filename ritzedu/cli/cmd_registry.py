"""``ritzedu bases`` and ``ritzedu bearings``: what is registered, with distributions."""

from __future__ import annotations

import warnings

from ..tables import text_table
from . import emit_json


def register(sub):
    for name, help_text in (("bases", "registered basis families"), ("bearings", "registered bearing models")):
        p = sub.add_parser(name, help=help_text)
        p.add_argument("--json", action="store_true", help="print JSON")
        p.set_defaults(func=run, registry_name=name)


def _describe(name, registry, entry):
    try:
        obj = registry.get(name)
    except Exception as exc:  # reported, not raised: a broken plugin must not break the listing
        return {"name": name, "distribution": entry.distribution, "target": entry.value,
                "status": f"failed to load: {exc}"}
    row = {"name": name, "distribution": entry.distribution, "target": entry.value, "status": "ok",
           "description": getattr(obj, "description", "")}
    params = getattr(obj, "parameters", None)
    if params is not None and not callable(params):
        row["parameters"] = [{"name": p.name, "meaning": p.meaning, "unit (SI)": p.si_unit,
                              "default": p.default} for p in params]
    return row


def run(args):
    from .. import registry as reg

    registry = getattr(reg, args.registry_name)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        rows = [_describe(name, registry, registry.entry(name)) for name in registry.names()]
    if args.json:
        emit_json(rows)
        return 0
    table = [[r["name"], r["distribution"], r.get("description", r["status"])] for r in rows]
    print(text_table(["name", "distribution", "description"], table))
    for w in caught:
        print(f"warning: {w.message}")
    for r in rows:
        if "parameters" in r:
            params = ", ".join(f"{p['name']} [{p['unit (SI)']}]" for p in r["parameters"])
            print(f"  {r['name']}: {params}")
    return 0
