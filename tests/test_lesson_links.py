"""Lessons cite the theory pages by links that resolve, in JupyterLab and in the book.

A lesson's markdown links a theory page relative to ``lessons/``, as
``[energies](../docs/theory/energies.md)``: JupyterLab (started in the repository root, as the lessons'
README says) opens it from the notebook. The book's copy of the lesson lives in ``docs/lessons/``, so
``docs/_ext/rz_lessons.py`` retargets the link to ``../theory/energies.md`` (the page's HTML in the
built book; tests/test_docs.py checks the built pages' hrefs).

These checks read the lesson sources (``lessons/src/*.py``) and the stored notebooks: every mention of a
``docs/...`` file in a lesson's text is the target of a link (no plain-text citation), and every relative
link target of a lesson exists in the repository.
"""

import json
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
LESSONS = ROOT / "lessons"
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

NOTEBOOKS = sorted(LESSONS.glob("[0-9][0-9]_*.ipynb"))
SOURCES = sorted((LESSONS / "src").glob("[0-9][0-9]_*.py"))
#: a markdown link's target (inline links only; the lessons use no reference-style links)
LINK = re.compile(r"\]\(([^()\s]+)\)")
#: a docs/... path written in the text (a link's target is removed before this is searched)
DOCS_PATH = re.compile(r"(?<![\w/.-])docs/[\w./-]*[\w/]")


def markdown_cells(notebook: Path) -> list[str]:
    cells = json.loads(notebook.read_text(encoding="utf-8"))["cells"]
    return ["".join(c["source"]) if isinstance(c["source"], list) else c["source"]
            for c in cells if c["cell_type"] == "markdown"]


def plain_citations(text: str) -> list[str]:
    """The ``docs/...`` paths of ``text`` that are not a link's target (nor inside inline code)."""
    text = LINK.sub("]()", text)
    text = re.sub(r"`[^`\n]*`", "", text)
    return DOCS_PATH.findall(text)


def relative_targets(text: str) -> list[str]:
    """Every link target of ``text`` that is a path (not a URL, not an anchor on the same page)."""
    return [t for t in LINK.findall(text) if not re.match(r"[a-z][a-z0-9+.-]*:|#", t)]


def test_the_checks_see_a_plain_citation_and_a_link():
    text = "see (theory: docs/theory/energies.md, Eq. 6) and [scaling](../docs/theory/scaling.md#units)"
    assert plain_citations(text) == ["docs/theory/energies.md"]
    assert relative_targets(text + " [web](https://example.org) [here](#top)") == ["../docs/theory/scaling.md#units"]


def test_there_are_lessons_with_theory_links():
    assert NOTEBOOKS and len(SOURCES) == len(NOTEBOOKS)
    links = [t for nb in NOTEBOOKS for text in markdown_cells(nb) for t in relative_targets(text)
             if "/docs/theory/" in t]
    assert len(links) >= 36  # the issue counted 36 plain-text citations; each became a link


@pytest.mark.parametrize("path", SOURCES + NOTEBOOKS, ids=lambda p: p.name)
def test_theory_is_cited_by_links_not_plain_text(path):
    texts = markdown_cells(path) if path.suffix == ".ipynb" else [path.read_text(encoding="utf-8")]
    plain = [c for text in texts for c in plain_citations(text)]
    assert not plain, f"{path.name} cites {plain} as plain text: write [name](../docs/theory/name.md)"


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.name)
def test_every_relative_link_of_a_lesson_exists(notebook):
    for text in markdown_cells(notebook):
        for target in relative_targets(text):
            assert (LESSONS / target.split("#")[0]).exists(), f"{notebook.name}: no file {target} (from lessons/)"


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.name)
def test_the_book_copy_links_the_same_files_from_docs_lessons(notebook):
    import rz_lessons

    book_dir = (ROOT / "docs" / "lessons").resolve()

    def in_repo(path):
        """A file the copy links: a lesson next to it in docs/lessons/ is a copy of lessons/NN_*.ipynb."""
        return LESSONS / path.name if path.parent == book_dir else path

    before = [(LESSONS / t.split("#")[0]).resolve() for text in markdown_cells(notebook)
              for t in relative_targets(text)]
    copy = rz_lessons.lesson_copy(notebook)
    after = [in_repo((book_dir / t.split("#")[0]).resolve())
             for c in copy["cells"] if c["cell_type"] == "markdown"
             for t in relative_targets("".join(c["source"]))
             if not t.startswith("../../lessons/")]  # the note's download link
    assert after == before
    assert all(p.is_file() for p in after)


def test_the_syllabus_links_resolve_and_cite_no_plain_path():
    readme = (LESSONS / "README.md").read_text(encoding="utf-8")
    targets = relative_targets(readme)
    assert {t for t in targets if t.endswith(".ipynb")} == {nb.name for nb in NOTEBOOKS}
    assert all((LESSONS / t.split("#")[0]).exists() for t in targets), targets
    assert not plain_citations(readme)


@pytest.mark.parametrize("readme", sorted((ROOT / "plugins").glob("*/README.md")), ids=lambda p: p.parent.name)
def test_the_example_plugins_readmes_link_the_theory_pages(readme):
    text = readme.read_text(encoding="utf-8")
    assert not plain_citations(text), f"{readme}: write [name](../../docs/theory/name.md)"
    for target in relative_targets(text):
        assert (readme.parent / target.split("#")[0]).exists(), f"{readme}: no file {target}"
