"""``.. ritzedu-benchmarks::``: one section per benchmarks/bench_*.py, with what it measures (its own
docstring, read without importing it) and the output recorded by docs/benchmarks/run.py.

A benchmark without a recorded run is listed with a note saying so (not a build error: a benchmark
merged after the last recording must not break the book); record it with
``python docs/benchmarks/run.py bench_NAME``.
"""

import ast
from pathlib import Path

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles

logger = logging.getLogger(__name__)


def benchmarks(root: Path):
    """``[(name, docstring)]`` of every benchmark script."""
    out = []
    for path in sorted((root / "benchmarks").glob("bench_*.py")):
        doc = ast.get_docstring(ast.parse(path.read_text(encoding="utf-8"))) or ""
        out.append((path.stem, doc))
    return out


def render(root: Path, results: Path):
    lines, missing = [], []
    machine = results / "machine.txt"
    if machine.is_file():
        lines += ["Figures from one run on: " + machine.read_text(encoding="utf-8").strip(), ""]
    for name, doc in benchmarks(root):
        title = f"``benchmarks/{name}.py``"
        lines += [title, "-" * len(title), "", "::", ""]
        lines += ["    " + line if line else "" for line in doc.splitlines()] + [""]
        result = results / f"{name}.txt"
        if result.is_file():
            lines += ["Recorded output:", "", ".. code-block:: text", ""]
            lines += ["   " + line if line else "" for line in result.read_text(encoding="utf-8").splitlines()]
            lines += [""]
        else:
            missing.append(name)
            lines += [f"*No recorded run yet*: ``python docs/benchmarks/run.py {name}`` records one.", ""]
    return lines, missing


class BenchmarksDirective(SphinxDirective):
    has_content = False

    def run(self):
        root = Path(self.env.srcdir).parent
        lines, missing = render(root, Path(self.env.srcdir) / "benchmarks" / "results")
        for name in missing:
            logger.info(f"benchmark {name!r} has no recorded run: python docs/benchmarks/run.py {name}")
        for path in (Path(self.env.srcdir) / "benchmarks" / "results").glob("*.txt"):
            self.env.note_dependency(str(path))
        container = nodes.section()
        nested_parse_with_titles(self.state, StringList(lines, source="benchmarks"), container)
        return container.children


def setup(app):
    app.add_directive("ritzedu-benchmarks", BenchmarksDirective)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
