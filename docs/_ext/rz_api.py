"""Write the API reference page (docs/api/index.rst) from the package itself, so it cannot drift.

* the public names: ``ritzedu.__all__`` (the ``_LAZY`` map), one autosummary entry each;
* the result classes: every public class in a ritzedu module that derives from
  ``ritzedu.results.Result`` (and, while not every result class does yet, one with a ``table`` or
  ``plot`` method outside the widgets), documented where it is defined;
* the modules the lessons and plugin authors use (registry, bearings, bases, errors, results,
  widgets, plotting, the exercises' checking mechanism, testing, validation, the model schema);

all grouped by task (``GROUPS``: model, assembly, analysis, response, convergence, studies, plugins,
widgets, plotting, exercises, testing), each name in the group of the module that defines it.

autosummary (``autosummary_generate = True``) then writes one page per entry under api/generated/.
The page is regenerated on every build (at config-inited, before Sphinx lists the sources) and is not tracked.
"""

import importlib
import inspect
import pkgutil
import re
from pathlib import Path

SKIP_MODULES = ("ritzedu.__main__", "ritzedu.cli", "ritzedu.widgets", "ritzedu.exercises.lesson")


def public_names():
    import ritzedu

    return sorted(name for name in ritzedu.__all__ if not name.startswith("_"))


def _modules():
    import ritzedu

    for info in pkgutil.walk_packages(ritzedu.__path__, "ritzedu."):
        name = info.name
        if name.startswith(SKIP_MODULES) or any(part.startswith("_") for part in name.split(".")):
            continue
        yield importlib.import_module(name)


def result_classes():
    """Qualified names of the result classes, where they are defined."""
    from ritzedu.results import Result

    found = set()
    for module in _modules():
        for name, obj in vars(module).items():
            if name.startswith("_") or not inspect.isclass(obj) or obj.__module__ != module.__name__:
                continue
            if obj is Result:
                continue
            if issubclass(obj, Result) or callable(getattr(obj, "table", None)) or (
                    callable(getattr(obj, "plot", None)) and not issubclass(obj, BaseException)):
                found.add(f"{obj.__module__}.{obj.__qualname__}")
    return sorted(found, key=lambda q: (q.rsplit(".", 1)[1], q))


#: the task groups of the reference, in reading order: (title, intro, module prefixes of the
#: top-level names and result classes it takes, modules documented whole on it)
GROUPS = [
    ("Model: rotors, units and model files",
     "Describe a rotor (shaft of sections, disks, bearings, supports, unbalance), convert speeds, "
     "read and write model files (:doc:`../reference/model_files`).",
     ("ritzedu.model", "ritzedu.units", "ritzedu.response.forcing"), ["ritzedu.units", "ritzedu.model.schema"]),
    ("Assembly: bases and the Ritz matrices",
     "The Ritz series and the matrices M, K, C, G (theory: :doc:`../theory/ritz_series`, "
     ":doc:`../theory/matrices`).",
     ("ritzedu.assembly", "ritzedu.bases"), []),
    ("Analysis: modes, Campbell diagrams, critical speeds, stability",
     "The state-space eigenproblem and what is read from it (theory: :doc:`../theory/state_space`, "
     ":doc:`../theory/whirl`, :doc:`../theory/stability`).",
     ("ritzedu.analysis",), []),
    ("Response: unbalance and run-up",
     "Forced response to unbalance, steady and transient (theory: :doc:`../theory/unbalance`).",
     ("ritzedu.response",), []),
    ("Convergence",
     "How fast the series converge, error estimates and the finite-element reference (theory: "
     ":doc:`../theory/convergence`).",
     ("ritzedu.convergence", "ritzedu.fem"), []),
    ("Studies: sensitivities and uncertainty",
     "Parameter sensitivities of the critical speeds and the onset of instability, and sampled "
     "studies of uncertain inputs.",
     ("ritzedu.studies",), []),
    ("Plugins: registries, bearing models, basis families, errors, results",
     "The modules a plugin author works with (:doc:`../plugins`).",
     ("ritzedu.bearings", "ritzedu.registry", "ritzedu.errors", "ritzedu.results"),
     ["ritzedu.registry", "ritzedu.bearings", "ritzedu.bases", "ritzedu.errors", "ritzedu.results"]),
    ("Widgets: the lessons' explorers",
     "Interactive explorers (ipywidgets; live in JupyterLab, a static figure in the book).",
     ("ritzedu.widgets",), ["ritzedu.widgets"]),
    ("Plotting",
     "The matplotlib figures behind every result's ``plot()``.",
     ("ritzedu.plotting",), ["ritzedu.plotting"]),
    ("Exercises: the lessons' self-checks",
     "How a lesson's exercise is checked: :func:`~ritzedu.exercises.exercise`, "
     ":class:`~ritzedu.exercises.Hint` and :class:`~ritzedu.exercises.Verdict`.",
     ("ritzedu.exercises",), ["ritzedu.exercises"]),
    ("Testing and validation",
     "Contract tests a plugin runs against its basis family or bearing model, and the validation "
     "cases of the book.",
     ("ritzedu.testing", "ritzedu.validation"), ["ritzedu.testing", "ritzedu.validation"]),
]


#: the items the result containers hold (one critical speed, one peak, ...): documented where they
#: are defined, beside their results
RECORDS = ["ritzedu.analysis.critical.CriticalSpeed", "ritzedu.analysis.stability.Crossing",
           "ritzedu.response.peaks.Peak", "ritzedu.convergence.estimate.CriticalSpeedEstimate"]


def _group_of(module):
    """The index of the group whose prefixes take ``module`` (the longest prefix wins)."""
    best, length = None, -1
    for i, (_, _, prefixes, _) in enumerate(GROUPS):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > length:
                best, length = i, len(prefix)
    if best is None:
        raise ValueError(f"{module} is in no group of docs/_ext/rz_api.py GROUPS; add its prefix")
    return best


def _autosummary(names):
    lines = [".. autosummary::", "   :toctree: generated", "   :nosignatures:", ""]
    lines += [f"   {name}" for name in names]
    return "\n".join(lines) + "\n"


def _heading(text, char):
    return f"{text}\n{char * len(text)}\n"


def render():
    import ritzedu

    top = public_names()
    documented = {f"{getattr(ritzedu, n).__module__}.{getattr(ritzedu, n).__qualname__}"
                  for n in top if inspect.isclass(getattr(ritzedu, n))}
    entries = [[] for _ in GROUPS]  # (kind, name) per group
    for n in top:
        obj = getattr(ritzedu, n)
        kind = "class" if inspect.isclass(obj) else "function"
        entries[_group_of(obj.__module__)].append((kind, f"ritzedu.{n}"))
    for q in result_classes():
        if q not in documented:
            entries[_group_of(q.rsplit(".", 1)[0])].append(("result", q))
    for q in RECORDS:
        entries[_group_of(q.rsplit(".", 1)[0])].append(("record", q))
    parts = [
        ".. This page is generated by docs/_ext/rz_api.py on every build; do not edit.\n",
        _heading("API reference", "="),
        "Everything ``import ritzedu as rz`` offers (``rz.__all__``), every result class, and the "
        "modules the lessons and plugin authors work with, grouped by task. Quantities are "
        "dimensionless unless a docstring says otherwise (theory: :doc:`../theory/scaling`). "
        "Every result class has ``table()``, ``to_dict()`` and ``plot(ax=None)`` "
        "(:class:`ritzedu.results.Result`).\n",
    ]
    for (title, intro, _, modules), items in zip(GROUPS, entries):
        modules = [m for m in modules if importlib.util.find_spec(m) is not None]
        if not items and not modules:
            continue
        parts += [_heading(title, "-"), intro + "\n"]
        for kind, label in (("function", "Functions"), ("class", "Classes"), ("result", "Result classes"),
                            ("record", "Items of the results")):
            names = [name for k, name in items if k == kind]
            if names:
                parts += [f"**{label}**\n", _autosummary(names)]
        if modules:
            parts += ["**Modules**\n", _autosummary(modules)]
    return "\n".join(parts)


def write_api_page(app, config=None):
    # a module page leaves out what has its own page: the top-level names and the result classes
    context = app.config.autosummary_context
    context["toplevel"] = sorted(set(context.get("toplevel", []))
                                 | {q.rsplit(".", 1)[1] for q in result_classes() + RECORDS})
    target = Path(app.srcdir) / "api" / "index.rst"
    target.parent.mkdir(exist_ok=True)
    text = render()
    if not target.exists() or target.read_text(encoding="utf-8") != text:
        target.write_text(text, encoding="utf-8")
    # stubs of names that moved or went away would be documents of a module that no longer exists
    listed = set(re.findall(r"^   (ritzedu[\w.]*)$", text, re.M))
    for stub in (target.parent / "generated").glob("*.rst"):
        if stub.stem not in listed:
            stub.unlink()


def skip_toplevel(app, what, name, obj, skip, options):
    """A module page leaves out the names with a page of their own (``toplevel``), but only as members
    of the module: a method of the same name (``Entry.load``) stays on its class's page, which a
    template ``:exclude-members:`` (applied at every level) would drop."""
    if what == "module" and name in app.config.autosummary_context.get("toplevel", ()):
        return True
    return None


def setup(app):
    # before Sphinx lists the source files and autosummary scans them for its directives
    app.connect("config-inited", write_api_page)
    app.connect("autodoc-skip-member", skip_toplevel)
    app.connect("autodoc-process-docstring", qualified_section_headers, priority=400)  # before numpydoc
    # after numpydoc (priority 500) has turned its sections into rST
    app.connect("autodoc-process-docstring", plain_field_lists, priority=900)
    app.connect("autodoc-process-docstring", escape_pipes, priority=901)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


# ------------------------------------------------------------------ docstrings written as plain text
_LITERAL = re.compile(r"(``.*?``)")


def escape_pipes(app, what, name, obj, options, lines):
    """ritzedu's docstrings write |x| for an absolute value (and ||x|| for a norm), which rST would
    read as a substitution reference; escape those pipes, outside inline literals and line blocks."""
    for i, line in enumerate(lines):
        stripped = line.strip()
        if "|" not in line or stripped == "|" or stripped.startswith("| "):  # a line block
            continue
        parts = _LITERAL.split(line)
        lines[i] = "".join(p if p.startswith("``") else p.replace("|", r"\|") for p in parts)


_FIELD = re.compile(r"^(?P<ind>\s*)(?P<name>[A-Za-z_][\w]*(?:, [A-Za-z_][\w]*)*) : (?P<rest>\S.*)$")


def _indent(line):
    return len(line) - len(line.lstrip())


def plain_field_lists(app, what, name, obj, options, lines):
    """Docstrings that list fields as ``name : text`` with indented continuation lines (outside a
    numpydoc section) become rST definition lists: ``name`` as the term, the text as its definition.
    As plain text they read the same; as rST they would be a paragraph with an unexpected indent."""
    out, i, n = [], 0, len(lines)
    while i < n:
        m = _FIELD.match(lines[i])
        nxt = next((l for l in lines[i + 1:] if l.strip()), "")
        if not m or not (_indent(nxt) > len(m["ind"]) or (_FIELD.match(nxt) and _indent(nxt) == len(m["ind"]))):
            out.append(lines[i])
            i += 1
            continue
        ind = m["ind"]
        if out and out[-1].strip():
            out.append("")
        while i < n:
            m = _FIELD.match(lines[i])
            if m and m["ind"] == ind:
                out += [f"{ind}{m['name']}", f"{ind}    {m['rest']}"]
            elif lines[i].strip() and _indent(lines[i]) > len(ind):
                out.append(lines[i])
            else:
                break
            i += 1
        out.append("")
    lines[:] = out


_SECTIONS = ("Parameters", "Attributes", "Returns", "Yields", "Raises", "Warns", "Other Parameters",
             "See Also", "Notes", "References", "Examples", "Methods")
_QUALIFIED = re.compile(rf"^(?P<ind>\s*)(?P<name>{'|'.join(_SECTIONS)})\s*\((?P<note>[^)]*)\)\s*$")


def qualified_section_headers(app, what, name, obj, options, lines):
    """A numpydoc section header with a remark, ``Attributes (arrays read-only)``, becomes the plain
    header with the remark as a sentence above it (numpydoc knows only the plain names)."""
    for i in range(len(lines) - 1):
        m = _QUALIFIED.match(lines[i])
        if m and set(lines[i + 1].strip()) == {"-"}:
            note = m["note"].strip()
            lines[i] = f"{m['ind']}{m['name']}"
            lines[i + 1] = f"{m['ind']}{'-' * len(m['name'])}"
            lines[i:i] = [f"{m['ind']}{m['name']}: {note}.", ""]
            return qualified_section_headers(app, what, name, obj, options, lines)
