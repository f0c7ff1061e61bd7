"""``.. ritzedu-cli::`` renders the command-line reference from ``ritzedu.cli._parser()``.

One section per sub-command, in the parser's order, with its one-line summary and its full
``--help`` text, so the page cannot drift from the code and a new sub-command appears by itself.
"""

import argparse
import os

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles


def subcommands(parser):
    """[(name, summary, sub-parser)] in the order they were registered."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            summaries = {a.dest: a.help or "" for a in action._choices_actions}
            return [(name, summaries.get(name, ""), sub) for name, sub in action.choices.items()]
    return []


def _help(parser):
    old = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = "100"  # argparse wraps to the terminal; fix it so builds are reproducible
    try:
        return parser.format_help().rstrip()
    finally:
        if old is None:
            del os.environ["COLUMNS"]
        else:
            os.environ["COLUMNS"] = old


def render():
    from ritzedu.cli import _parser

    parser = _parser()
    lines = ["``ritzedu``", "-" * 11, "", ".. code-block:: text", ""]
    lines += ["   " + line for line in _help(parser).splitlines()] + [""]
    for name, summary, sub in subcommands(parser):
        title = f"``ritzedu {name}``"
        lines += [title, "-" * len(title), ""]
        if summary:
            lines += [summary[0].upper() + summary[1:] + ("" if summary.endswith(".") else "."), ""]
        lines += [".. code-block:: text", ""]
        lines += ["   " + line if line else "" for line in _help(sub).splitlines()] + [""]
    return lines


class CLIDirective(SphinxDirective):
    has_content = False

    def run(self):
        container = nodes.section()
        nested_parse_with_titles(self.state, StringList(render(), source="ritzedu.cli._parser()"), container)
        return container.children


def setup(app):
    app.add_directive("ritzedu-cli", CLIDirective)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
