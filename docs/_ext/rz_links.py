"""Theory citations in docstrings become links in the book.

ritzedu's docstrings cite the theory as plain text, readable in ``help()`` and in an editor:
``(theory: docs/theory/matrices.md, Eqs. (4.1)-(4.7))``. In the API pages

* ``docs/theory/<page>.md`` (an ``#anchor`` after it is dropped) becomes a ``:doc:`` link to that page;
* an equation number of the theory pages, ``Eq. (4.1)`` or each number of ``Eqs. (4.1)-(4.7)``,
  becomes a link to that equation, resolved after Sphinx has numbered the equations (the role
  ``rz-eq`` below), so the link text is the number the page shows; a number no theory page has
  is a warning (an error under -W), never a dead link.

"Eq. 20" without parentheses is the paper's equation 20 and stays text (see the theory index).
Text inside ``inline literals`` is left alone.

A Python cross-reference written with the name the code uses (where the object is defined or
imported from) is resolved to the one place the API reference documents that object
(:func:`resolve_python`).
"""

import inspect
import re
import types

from docutils import nodes
from sphinx.addnodes import pending_xref
from sphinx.util import logging
from sphinx.util.nodes import make_refnode

logger = logging.getLogger(__name__)

_LITERAL = re.compile(r"(``.*?``)")
_PAGE = re.compile(r"docs/theory/(?P<page>[A-Za-z_]+)\.md(?:#(?P<anchor>[\w-]+))?")
#: "Eq. (4.1)", "Eqs. (4.1)-(4.7)", "Eqs. (7.7), (7.8)": the numbers in parentheses after Eq./Eqs.
_EQS = re.compile(r"\b(?P<word>Eqs?\.\s*)(?P<list>\(\d+\.\d+\)(?:\s*(?:-|,|and|to)\s*\(\d+\.\d+\))*)")
_NUMBER = re.compile(r"\((\d+\.\d+)\)")


def _link_segment(text):
    text = _PAGE.sub(lambda m: f":doc:`{m['page']} </theory/{m['page']}>`", text)
    return _EQS.sub(lambda m: m["word"] + _NUMBER.sub(r":rz-eq:`\1`", m["list"]), text)


def theory_links(app, what, name, obj, options, lines):
    """autodoc-process-docstring: rewrite the plain-text theory citations of one docstring."""
    # the whole docstring at once: a citation may wrap ("Eqs." at the end of a line, "(7.1)" on the
    # next); the number of lines stays the same (a role never spans a line)
    text = "\n".join(lines)
    if "docs/theory/" not in text and "Eq" not in text:
        return
    parts = _LITERAL.split(text)
    lines[:] = "".join(p if p.startswith("``") else _link_segment(p) for p in parts).split("\n")


def eq_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    """``:rz-eq:`4.1``` -- a link to the theory equation Sphinx numbers (4.1)."""
    node = pending_xref(rawtext, refdomain="", reftype="rz-eq", reftarget=text, refexplicit=False,
                        refwarn=True)
    node += nodes.inline(rawtext, f"({text})", classes=["xref", "eq"])
    return [node], []


def resolve_eq(app, env, node, contnode):
    if node.get("reftype") != "rz-eq":
        return None
    target = node["reftarget"]
    for docname, kinds in env.toc_fignumbers.items():
        if not docname.startswith("theory/"):
            continue
        for node_id, number in kinds.get("displaymath", {}).items():
            if ".".join(map(str, number)) == target:
                uri = app.builder.get_relative_uri(node["refdoc"], docname) + "#" + node_id
                ref = nodes.reference("", "", internal=True, refuri=uri, reftitle=f"({target})")
                ref += contnode
                return ref
    logger.warning("theory equation (%s) cited in a docstring is on no theory page "
                   "(numbers are (page.n) as the theory index explains)", target,
                   location=node, type="ref", subtype="rz-eq")
    return contnode


def setup(app):
    app.add_role("rz-eq", eq_role)
    # before numpydoc (500) parses the sections: the links then sit in its rST like any other text
    app.connect("autodoc-process-docstring", theory_links, priority=450)
    app.connect("missing-reference", resolve_eq)
    app.connect("missing-reference", resolve_python)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


# ------------------------------------------------------- Python names written as the code knows them
# Docstrings name an object where it is defined or where the code imports it from
# (``ritzedu.analysis.CampbellResult``, ``ritzedu.model.Rotor``, ``ModeShape`` inside its module);
# the API reference documents each object once, under one name (``ritzedu.CampbellResult``). A
# reference Sphinx cannot find under the written name is resolved here by importing it -- in the
# docstring's module and class, then in ``ritzedu`` -- and linking to wherever that same object is
# documented. A name that imports but is documented nowhere stays a warning (an error under -W).

def _import(name, module_wanted=False):
    """The object ``name`` names, or None. An attribute of a package wins over a submodule of the
    same name (``ritzedu.assembly.assemble`` is the function) unless a module is wanted."""
    import importlib

    parts = name.split(".")
    if not module_wanted and len(parts) > 1:
        parent = _import(".".join(parts[:-1]), module_wanted=True)
        if parent is not None:
            try:
                found = inspect.getattr_static(parent, parts[-1]) if inspect.isclass(parent) \
                    else getattr(parent, parts[-1])
            except AttributeError:
                found = None
            if found is not None and not isinstance(found, types.ModuleType):
                return found
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for attr in parts[i:]:
                obj = inspect.getattr_static(obj, attr) if inspect.isclass(obj) else getattr(obj, attr)
        except AttributeError:
            return None
        return obj
    return None


_KINDS = (types.ModuleType, type, types.FunctionType, property, classmethod, staticmethod)


def _documented(env):
    """id(object) -> (documented full name, docname, node id), for the objects the py domain holds."""
    cache = getattr(env, "_rz_documented", None)
    if cache is None or cache[0] != len(env.get_domain("py").objects):
        found = {}
        for fullname, entry in env.get_domain("py").objects.items():
            if entry.aliased:
                continue
            obj = _import(fullname)
            if isinstance(obj, _KINDS):
                found.setdefault(id(obj), (fullname, entry.docname, entry.node_id))
        cache = (len(env.get_domain("py").objects), found)
        env._rz_documented = cache
    return cache[1]


def _documented_attribute(env, owner, attr):
    """A documented attribute ``attr`` of class ``owner`` or of one of its bases."""
    objects = env.get_domain("py").objects
    documented = _documented(env)
    for cls in owner.__mro__:
        hit = documented.get(id(cls))
        if hit and f"{hit[0]}.{attr}" in objects:
            entry = objects[f"{hit[0]}.{attr}"]
            return f"{hit[0]}.{attr}", entry.docname, entry.node_id
    return None


def resolve_python(app, env, node, contnode):
    if node.get("refdomain") != "py":
        return None
    target = node["reftarget"]
    module, cls = node.get("py:module"), node.get("py:class")
    # where the docstring comes from ("...: docstring of ritzedu.analysis.modes.mode_shape") and the
    # page it is on (api/generated/ritzedu.analysis.modes.ModeShape): the scopes it may mean
    scopes = []
    for where in (str(node.source or "").rpartition("docstring of ")[2], node["refdoc"].rpartition("/")[2]):
        parts = where.split(".") if where.startswith("ritzedu") else []
        scopes += [".".join(parts[:i]) for i in range(len(parts), 0, -1)]
    candidates = ([f"{module}.{cls}.{target}"] if module and cls else []) + \
                 ([f"{module}.{target}"] if module else []) + [f"{scope}.{target}" for scope in scopes] + \
                 [target, f"ritzedu.{target}"]
    documented = _documented(env)
    wants_module = node.get("reftype") == "mod"
    # a summary line on the API index has no scope: a short class or function name documented
    # exactly once (one object, whatever its aliases) is that one
    if "." not in target and not scopes and not module:
        same = {id(_import(full)): (full, doc, nid) for full, doc, nid in documented.values()
                if full.rsplit(".", 1)[-1] == target}
        if len(same) == 1:
            fullname, docname, node_id = next(iter(same.values()))
            return make_refnode(app.builder, node["refdoc"], docname, node_id, contnode, fullname)
    for name in dict.fromkeys(candidates):
        obj = _import(name, module_wanted=wants_module)
        hit = documented.get(id(obj)) if isinstance(obj, _KINDS) else None
        if hit is None and "." in name:
            owner = _import(name.rsplit(".", 1)[0])
            if inspect.isclass(owner):
                hit = _documented_attribute(env, owner, name.rsplit(".", 1)[1])
        if hit is not None:
            fullname, docname, node_id = hit
            return make_refnode(app.builder, node["refdoc"], docname, node_id, contnode, fullname)
    return None
