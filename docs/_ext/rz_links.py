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
"""

import re

from docutils import nodes
from sphinx.addnodes import pending_xref
from sphinx.util import logging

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
    for i, line in enumerate(lines):
        if "docs/theory/" not in line and "Eq" not in line:
            continue
        parts = _LITERAL.split(line)
        lines[i] = "".join(p if p.startswith("``") else _link_segment(p) for p in parts)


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
    return {"parallel_read_safe": True, "parallel_write_safe": True}
