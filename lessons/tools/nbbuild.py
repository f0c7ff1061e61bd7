"""Tiny helpers to write lesson notebooks with nbformat (no outputs, no execution counts).

A lesson is a list of cells made with :func:`md`, :func:`code` and
:func:`exercise`. An exercise is three cells: the student's code cell (tag
``exercise``) whose answer starts as ``...``; a self-check cell (tag ``check``)
that says "not answered yet" while the answer is ``...`` and otherwise asserts
with a clear message and prints "correct"; and a collapsed markdown solution
(tag ``solution``, a ``<details>`` block) that is never executed.
``tests/test_lessons.py`` substitutes each solution for its exercise cell and
checks that every self-check then prints "correct".
"""

from __future__ import annotations

import textwrap

import nbformat

KERNEL = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}


def _clean(text: str) -> str:
    return textwrap.dedent(text).strip("\n")


def md(text: str, tags=()):
    cell = nbformat.v4.new_markdown_cell(_clean(text))
    if tags:
        cell.metadata["tags"] = list(tags)
    return [cell]


def code(text: str, tags=()):
    cell = nbformat.v4.new_code_cell(_clean(text))
    if tags:
        cell.metadata["tags"] = list(tags)
    return [cell]


def exercise(number: int, task: str, starter: str, check: str, solution: str):
    """Task text, starter cell, self-check cell and a collapsed solution."""
    solution = _clean(solution)
    return (
        md(f"**Exercise {number}.** {_clean(task)}")
        + code(starter, tags=("exercise",))
        + code(check, tags=("check",))
        + md(
            "<details><summary>Solution (click to open)</summary>\n\n```python\n"
            + solution
            + "\n```\n\n</details>",
            tags=("solution",),
        )
    )


def notebook(cells) -> nbformat.NotebookNode:
    nb = nbformat.v4.new_notebook()
    nb.cells = [c for group in cells for c in group]
    nb.metadata["kernelspec"] = KERNEL
    nb.metadata["language_info"] = {"name": "python"}
    for i, cell in enumerate(nb.cells):
        cell.id = f"cell-{i:02d}"
    return nb


def write(nb, path) -> None:
    nbformat.validate(nb)
    nbformat.write(nb, str(path))
