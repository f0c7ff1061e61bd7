"""Every lesson runs top to bottom in a fresh kernel, is stored clean, and keeps its promises.

* each ``lessons/*.ipynb`` executes without error in a fresh ``python3`` kernel
  (nbclient) within 60 s;
* it is stored without outputs or execution counts;
* with each exercise's solution (the collapsed ``exercise-solution`` cell) substituted,
  every self-check prints "correct" — so the checks accept the right answer;
* ``lessons/README.md`` lists only lessons that exist, and each notebook mentions
  every equation, figure and table the index claims for it.
"""

import functools
import re
import time
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")
pytest.importorskip("ipykernel")

LESSONS = Path(__file__).resolve().parent.parent / "lessons"
NOTEBOOKS = sorted(LESSONS.glob("[0-9][0-9]_*.ipynb"))
TIME_LIMIT = 60.0


def test_there_are_lessons():
    assert len(NOTEBOOKS) >= 5, f"found {len(NOTEBOOKS)} lessons in {LESSONS}"


def _solution_code(cell):
    match = re.search(r"```python\n(.*?)\n```", cell.source, re.S)
    assert match, f"solution cell without a python block: {cell.source[:80]!r}"
    return match.group(1)


def _solution_cells(nb):
    """For each exercise: its solution as a code cell, then a copy of its self-check."""
    cells = nb.cells
    extra = []
    for i, cell in enumerate(cells):
        if "exercise-starter" in cell.metadata.get("tags", []):
            check, solution = cells[i + 1], cells[i + 2]
            assert "exercise-check" in check.metadata.get("tags", []), f"exercise cell {i} is not followed by a check"
            assert "exercise-solution" in solution.metadata.get("tags", []), f"exercise cell {i} has no solution after its check"
            extra += [nbformat.v4.new_code_cell(_solution_code(solution)), nbformat.v4.new_code_cell(check.source)]
    return extra


@functools.lru_cache(maxsize=None)
def _run(path):
    """Execute a lesson in a fresh kernel; then, in the same kernel, each solution and its check."""
    nb = nbformat.read(path, as_version=4)
    extra = _solution_cells(nb)
    client = nbclient.NotebookClient(nb, timeout=TIME_LIMIT, kernel_name="python3",
                                     resources={"metadata": {"path": str(LESSONS)}})
    with client.setup_kernel():
        start = time.perf_counter()
        for index, cell in enumerate(nb.cells):
            client.execute_cell(cell, index)
        elapsed = time.perf_counter() - start
        for cell in extra:
            nb.cells.append(cell)
            client.execute_cell(cell, len(nb.cells) - 1)
    return nb, elapsed, extra


def _text(cell):
    return "".join(o.get("text", "") for o in cell.get("outputs", []) if o.get("output_type") == "stream")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_stored_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    assert nb.metadata.get("kernelspec", {}).get("name") == "python3"
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "code":
            assert cell.outputs == [], f"{path.name} cell {i} is stored with outputs"
            assert cell.execution_count is None, f"{path.name} cell {i} is stored with an execution count"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_runs_top_to_bottom_within_60_s(path):
    _, elapsed, _ = _run(path)
    assert elapsed < TIME_LIMIT, f"{path.name} took {elapsed:.1f} s"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_self_checks_accept_the_solutions(path):
    nb, _, extra = _run(path)
    assert extra, f"{path.name} has no exercises"
    checks = nb.cells[-len(extra):][1::2]
    assert len(checks) >= 2, f"{path.name} has {len(checks)} exercise(s); lessons have two or three"
    for cell in checks:
        assert "correct" in _text(cell), f"{path.name}: a self-check did not accept its solution:\n{cell.source}"
    # and on the stored path the checks only report "not answered yet"
    for cell in nb.cells[: -len(extra)]:
        if "exercise-check" in cell.metadata.get("tags", []):
            assert "not answered yet" in _text(cell)


def _expand(spec):
    """'Eqs. 1-6' / 'Eq. 7' -> [1, ..., 6] / [7]."""
    numbers = []
    for a, b in re.findall(r"(\d+)(?:\s*-\s*(\d+))?", spec):
        numbers += list(range(int(a), int(b or a) + 1))
    return numbers


def _index_rows():
    rows = []
    for line in (LESSONS / "README.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[1].startswith("`"):
            rows.append((cells[1].strip("`"), _expand(cells[2]), re.findall(r"(Fig|Table)\.?\s*(\d+)", cells[3])))
    return rows


def test_index_lists_every_lesson_and_only_existing_ones():
    rows = _index_rows()
    listed = {name for name, _, _ in rows}
    assert listed, "no lessons found in the index table of lessons/README.md"
    for name in listed:
        assert (LESSONS / name).exists(), f"the index lists {name}, which does not exist"
    assert listed == {p.name for p in NOTEBOOKS}, "every lesson notebook must be in the index"


@pytest.mark.parametrize("name, equations, figures", _index_rows(), ids=lambda v: str(v)[:40])
def test_index_claims_are_in_the_notebook(name, equations, figures):
    nb = nbformat.read(LESSONS / name, as_version=4)
    text = "\n".join(cell.source for cell in nb.cells)
    for n in equations:
        # written out as a numbered display equation (\tag{n}) or referred to as Eq. (n)
        assert re.search(rf"\\tag\{{{n}\}}|Eqs?\. \({n}\)", text), f"{name} does not mention Eq. ({n})"
    for kind, n in figures:
        assert re.search(rf"{kind}\. {n}\b" if kind == "Fig" else rf"Table {n}\b", text), \
            f"{name} does not mention {kind} {n}"


def _still_to_come():
    """(equations, figures) claimed by the README's "Still to come" list."""
    text = (LESSONS / "README.md").read_text()
    equations, figures = set(), set()
    if "## Still to come" not in text:  # everything taught
        return equations, figures
    section = text.split("## Still to come", 1)[1].split("\n## ", 1)[0]
    for line in section.splitlines():
        if line.startswith("- "):
            for group in re.findall(r"Eqs?\.\s*([\d\s,-]+)", line):
                equations.update(_expand(group))
            for kind, numbers in re.findall(r"(Figs?|Table)\.?\s*([\d\s,-]+)", line):
                figures.update((kind.rstrip("s"), n) for n in _expand(numbers))
    return equations, figures


def test_every_equation_and_figure_is_taught_or_planned():
    """Eqs. 1-38, Figs. 3-9 and Table 1: each in a lesson of the index or in the planned ones."""
    equations, figures = _still_to_come()
    for _, eqs, figs in _index_rows():
        equations.update(eqs)
        figures.update((kind, int(n)) for kind, n in figs)
    assert set(range(1, 39)) <= equations, f"equations neither taught nor planned: {sorted(set(range(1, 39)) - equations)}"
    wanted = {("Fig", n) for n in range(3, 10)} | {("Table", 1)}
    assert wanted <= figures, f"figures/tables neither taught nor planned: {sorted(wanted - figures)}"


# --- every number the prose states is printed by a cell ------------------------------------------------

PROSE = Path(__file__).resolve().parent / "lesson_prose"
# a decimal number or a percentage in the prose (code spans, link targets and equation tags removed)
_NUMBER = re.compile(r"(?<![\w.])-?\d+\.\d+(?:\s?%)?|(?<![\w.])\d+\s?%")
_NOT_PROSE = (re.compile(r"`[^`]*`"), re.compile(r"\]\([^)]*\)"), re.compile(r"\\tag\{[^}]*\}"),
              re.compile(r"(?:Eqs?\.|Sections?|§|Figs?\.|Table|[Ll]esson|\()\s*\(?\d+\.\d+"))


def _prose(nb) -> str:
    """The lesson's markdown, solutions excluded (what a student reads as the lesson's claims)."""
    return "\n".join(c.source for c in nb.cells
                     if c.cell_type == "markdown" and "exercise-solution" not in c.metadata.get("tags", []))


def _printed(nb) -> str:
    """Everything the executed lesson's code cells print or display as text."""
    parts = []
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            parts.append(out.get("text", ""))
            parts.append(out.get("data", {}).get("text/plain", ""))
    return "\n".join(parts)


def _claims(path):
    """``tests/lesson_prose/NN.txt``: ``prose text => printed text`` claims and ``number : reason`` exemptions.

    A claim says that ``prose text`` is in the lesson's markdown and ``printed text`` in the output of
    one of its cells (``=> printed text`` may be left out when the two are the same). An exemption says
    why a number of the prose is not a result a cell could print (a parameter the lesson sets, a
    tolerance the prompt chooses, the paper's value quoted for comparison).
    """
    file = PROSE / f"{path.name[:2]}.txt"
    claims, exempt = [], {}
    if file.exists():
        for line in file.read_text(encoding="utf-8").splitlines():
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if "=>" in line:
                prose, printed = (part.strip() for part in line.split("=>", 1))
                claims.append((prose, printed))
            elif " : " in line:
                number, reason = (part.strip() for part in line.split(" : ", 1))
                assert reason, f"{file.name}: exemption of {number!r} without a reason"
                exempt[number] = reason
            else:
                claims.append((line, line))
    return claims, exempt


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_prose_numbers_are_printed(path):
    """Each number the prose quotes is printed by a cell of the same run, or says why it is not a result."""
    nb, _, _ = _run(path)
    prose, printed = _prose(nb), _printed(nb)
    claims, exempt = _claims(path)
    for text, shown in claims:
        assert text in prose, f"{path.name}: the claim {text!r} is not (or no longer) in the lesson's prose"
        assert shown in printed, f"{path.name}: the prose says {text!r}, but no cell prints {shown!r}"
    scanned = prose
    for pattern in _NOT_PROSE:
        scanned = pattern.sub("", scanned)
    for number in _NUMBER.findall(scanned):
        covered = number in exempt or any(number in text for text, _ in claims)
        assert covered, (f"{path.name}: the prose states {number!r}; print it from a cell and add a claim "
                         f"to tests/lesson_prose/{path.name[:2]}.txt, or exempt it there with a reason")
