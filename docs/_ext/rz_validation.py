"""``.. ritzedu-validation::`` runs ``ritzedu.validation`` at build time and renders its tables.

One table per group (option ``:group:``; default all groups), with the reference, its source, the
value ritzedu computes, the error and the tolerance: the same runs ``tests/test_validation.py``
checks. A failing case is a build warning (an error under ``-W``), so the page cannot show a
failure silently.
"""

from docutils.parsers.rst import directives
from docutils.statemachine import StringList
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles

from rz_schema import list_table

logger = logging.getLogger(__name__)


def render(group=None):
    from ritzedu import validation as v

    lines = []
    for key, title in v.GROUPS.items():
        if group is not None and key != group:
            continue
        outcomes = [v.run(c) for c in v.CASES if c.group == key]
        if group is None:
            lines += [title, "~" * len(title), ""]
        rows = []
        for o in outcomes:
            rows.append([o.case.quantity, o.case.source, v.format_value(o.reference), v.format_value(o.value),
                         "" if o.error is None else f"{o.error:.2g}", v.describe_tolerance(o.case),
                         "pass" if o.passed else "**FAIL**"])
        lines += list_table(["quantity", "reference from", "reference", "ritzedu", "error", "tolerance", ""],
                            rows, [24, 24, 14, 14, 7, 9, 5])
        yield lines, [o for o in outcomes if not o.passed]
        lines = []


class ValidationDirective(SphinxDirective):
    option_spec = {"group": directives.unchanged}

    def run(self):
        from docutils import nodes

        container = nodes.section()
        for lines, failed in render(self.options.get("group")):
            for o in failed:
                logger.warning(f"validation case {o.case.id!r} fails: {o.value!r} against {o.reference!r}",
                               location=(self.env.docname, self.lineno))
            nested_parse_with_titles(self.state, StringList(lines, source="ritzedu.validation"), container)
        return container.children


def setup(app):
    app.add_directive("ritzedu-validation", ValidationDirective)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
