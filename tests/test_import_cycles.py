"""No import cycles in ritzedu, and plotting only draws.

The graph is built from the source with :mod:`ast` (nothing is imported). A node is a
module of the package (a package is its ``__init__``); an edge A -> B means that running A
imports B. ``from X import name`` is an edge to ``X.name`` when that is a module, else to
``X``; importing ``a.b.c`` also runs the packages ``a.b`` and ``a`` unless they are
packages A already lives in (those are being initialised when A runs).

Two graphs, two rules:

1. **Module level** (statements run on import, class bodies included; ``if TYPE_CHECKING``
   blocks left out): no cycle at all. A cycle here is a partially initialised module at
   import time, whose outcome depends on which module a user imports first.
2. **Every import, function-local ones included**: no cycle between *layers* (the
   subpackages and top-level modules), with two kinds of edges left out because they do
   not make one layer depend on another's logic: a result's ``plot()`` delegating to
   :mod:`ritzedu.plotting` (drawing is a leaf), and a PEP 562 ``__getattr__`` that
   re-exports a name under its old address (an alias, loaded on first use). Function-local
   imports are how ritzedu stays light to import, so a cycle *inside* one layer through
   them is allowed; a cycle between layers means two concepts know each other's
   internals (as ``fem.convergence`` and ``plotting.fem`` once did). Known back edges left to
   their owners are listed in ``KNOWN_BACK_EDGES``.
3. :mod:`ritzedu.plotting` draws what analysis computed: its modules import nothing of
   ritzedu but plotting itself, ``results``, ``tables`` and ``errors``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import ritzedu

ROOT = Path(ritzedu.__file__).parent
#: (also the leaf helpers that import only ritzedu.errors: argument checks and the atomic file writer)
PLOTTING_MAY_IMPORT = ("ritzedu.plotting", "ritzedu.results", "ritzedu.tables", "ritzedu.errors", "ritzedu._validate",
                       "ritzedu._files")
#: known function-local back edges (module, layer) that close a cycle between layers, left to their
#: owners: the bearing contract builds test rotors (model) and reuses the contract helpers of
#: ritzedu.testing, while model and testing import bearings. Listed so that any *new* cycle fails;
#: an entry that no longer exists fails too, so the list only shrinks.
KNOWN_BACK_EDGES = {("ritzedu.bearings.contract", "model"), ("ritzedu.bearings.contract", "testing")}


def _modules():
    out = {}
    for path in sorted(ROOT.rglob("*.py")):
        parts = ("ritzedu",) + path.relative_to(ROOT).with_suffix("").parts
        if parts[-1] == "__init__":
            out[".".join(parts[:-1])] = (path, True)
        else:
            out[".".join(parts)] = (path, False)
    return out


MODULES = _modules()


def _imports(tree):
    """``(node, local, in_getattr)`` for every import statement of a module."""
    found = []

    def visit(node, local, getattr_, type_checking):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.Import, ast.ImportFrom)) and not type_checking:
                found.append((child, local, getattr_))
            elif isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
                visit(child, True, getattr_ or (not local and getattr(child, "name", "") == "__getattr__"),
                      type_checking)
            elif isinstance(child, ast.If) and "TYPE_CHECKING" in ast.unparse(child.test):
                visit(child, local, getattr_, True)
            else:
                visit(child, local, getattr_, type_checking)

    visit(tree, False, False, False)
    return found


def _targets(module, is_package, node):
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if node.level:
        base = module.split(".") if is_package else module.split(".")[:-1]
        base = base[: len(base) - (node.level - 1)]
        source = ".".join(base + ([node.module] if node.module else []))
    else:
        source = node.module or ""
    return [f"{source}.{a.name}" if f"{source}.{a.name}" in MODULES else source for a in node.names]


def _edges(module, is_package, target):
    """The package modules that running ``module`` runs when it imports ``target``."""
    if not (target == "ritzedu" or target.startswith("ritzedu.")):
        return set()
    parts = target.split(".")
    mine = module.split(".")
    own = {".".join(mine[:k]) for k in range(1, len(mine) + (1 if is_package else 0))}
    out = set()
    for k in range(1, len(parts) + 1):
        name = ".".join(parts[:k])
        if name in MODULES and (name not in own or k == len(parts)) and name != module:
            out.add(name)
    return out


def import_graph():
    """``{module: [(target, local, in_getattr), ...]}`` over every module of ritzedu."""
    graph = {}
    for module, (path, is_package) in MODULES.items():
        rows = []
        for node, local, getattr_ in _imports(ast.parse(path.read_text(), str(path))):
            for target in _targets(module, is_package, node):
                rows += [(t, local, getattr_) for t in _edges(module, is_package, target)]
        graph[module] = rows
    return graph


def cycles(edges):
    """The strongly connected components with more than one node (or a self-loop), sorted."""
    index, low, stack, on, out = {}, {}, [], set(), []
    nodes = sorted(set(edges) | {b for bs in edges.values() for b in bs})

    def strong(v):  # Tarjan, recursive (the graph is small)
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1 or v in edges.get(v, ()):
                out.append(sorted(comp))

    for v in nodes:
        if v not in index:
            strong(v)
    return sorted(out)


def layer(module):
    """The subpackage (or top-level module) a module belongs to: ``ritzedu.analysis.campbell`` -> ``analysis``."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "ritzedu"


def test_the_graph_sees_known_imports():
    # guards the walker itself: a walker that finds nothing would pass every check below
    graph = import_graph()
    assert len(graph) > 50
    top = {t for t, local, _ in graph["ritzedu.analysis"] if not local}
    assert "ritzedu.analysis.campbell" in top
    study = {t for t, _, _ in graph["ritzedu.convergence.study"]}
    assert {"ritzedu.convergence.reference", "ritzedu.results", "ritzedu.plotting.convergence"} <= study
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"a"}}) == [["a"]] and cycles({"a": {"b"}}) == []


def test_no_import_cycle_at_module_level():
    graph = import_graph()
    edges = {m: {t for t, local, _ in rows if not local} for m, rows in graph.items()}
    assert cycles(edges) == []


def test_no_cycle_between_layers_counting_function_local_imports():
    graph = import_graph()
    edges, seen = {}, set()
    for module, rows in graph.items():
        for target, local, in_getattr in rows:
            a, b = layer(module), layer(target)
            if a == b or in_getattr or b == "plotting":
                continue
            if local and (module, b) in KNOWN_BACK_EDGES:
                seen.add((module, b))
                continue
            edges.setdefault(a, set()).add(b)
    assert cycles(edges) == []
    assert seen == KNOWN_BACK_EDGES  # a fixed back edge leaves the list


def test_plotting_imports_only_drawing_helpers():
    graph = import_graph()
    wrong = sorted({(m, t) for m, rows in graph.items() if layer(m) == "plotting" for t, _, _ in rows
                    if not t.startswith(PLOTTING_MAY_IMPORT)})
    assert wrong == []
