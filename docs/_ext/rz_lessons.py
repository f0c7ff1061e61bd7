"""Bring the lessons into the book: ../lessons/NN_*.ipynb -> docs/lessons/NN_*.ipynb.

Each copy gets two cells on top: a note with a download link to the notebook (as stored, without
outputs) and how to open it in JupyterLab; and a hidden cell that moves the kernel into the real
``lessons/`` folder, so a lesson's relative paths (``../plugins/...``) mean what they mean when a
student runs it. Links from a lesson into ``docs/`` (``[energies](../docs/theory/energies.md)``, right
for JupyterLab) are retargeted for the copy's folder (:func:`book_links`). A copy is rewritten only
when it would change, so Sphinx and the execution cache (myst-nb ``nb_execution_mode = "cache"``)
re-run only lessons whose code changed, or all of them when the ritzedu package itself changed (its
hash is in the hidden cell).
"""

import ast
import functools
import hashlib
import json
import re
from pathlib import Path

from docutils.statemachine import StringList
from sphinx.directives.other import TocTree

PATTERN = "[0-9][0-9]_*.ipynb"
#: the book's lesson figures are SVG: text stays sharp at any zoom (the notebooks' own 100 dpi PNGs,
#: shrunk to the column, made labels a few pixels high); in the hidden first cell, so a change re-runs
FIGURES = ("%config InlineBackend.figure_formats = ['svg']  "
           "# the book's figures: SVG")
SYLLABUS = "syllabus.md"  # the copy of lessons/README.md in docs/lessons/
#: a row of the syllabus table: "| 3 | [13 From the energies to Eq. 16](13_lagrange_to_eq16.ipynb) | ..."
SYLLABUS_ROW = re.compile(r"^\|\s*(\d+)\s*\|\s*\[?(\d\d) [^|]*\|")
#: a lesson's link into the book's sources, as written for JupyterLab (relative to lessons/), e.g.
#: ](../docs/theory/x.md) or ](../docs/theory/x.md#a-heading)
DOCS_LINK = re.compile(r"\]\(\.\./docs/([^()\s]+)\)")


def book_links(markdown: str) -> str:
    """A lesson's markdown with its links into docs/ retargeted for the book's copy in docs/lessons/.

    In the repository ``[energies](../docs/theory/energies.md)`` is relative to ``lessons/`` (so it opens
    the page in JupyterLab); the copy lives in ``docs/lessons/``, where the same page is
    ``../theory/energies.md``, which MyST turns into a link to the page's HTML (an unresolved target is a
    warning, so the ``-W`` build fails on a link to a page that does not exist).
    """
    return DOCS_LINK.sub(r"](../\1)", markdown)


def _note(name, source=None):
    origin = (f" The notebook is generated from its source `lessons/src/{source}` (a jupytext percent "
              "file); edit that, not the notebook." if source else "")
    return (
        "```{admonition} Run this lesson yourself\n"
        ":class: tip\n"
        f"{{download}}`Download {name} <../../lessons/{name}>` (stored without outputs), or from a clone\n"
        "of the repository, after the set-up in the README:\n\n"
        f"    jupyter lab lessons/{name}\n\n"
        "then *Run → Run All Cells*. The page below was executed when the book was built; the\n"
        f"interactive explorers need a running kernel.{origin}\n"
        "```\n"
    )


def _code_only(source: bytes) -> bytes:
    """A Python module's code without its docstrings (module, class and function), as a canonical
    dump of its syntax tree: editing a docstring does not change the lessons' outputs, so it must
    not make the cache re-run every lesson. A file that does not parse is taken as it is."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return source
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                del body[0]
    return ast.dump(tree).encode()


@functools.lru_cache(maxsize=None)
def package_hash(package: Path) -> str:
    """A hash of the package's Python code (docstrings left out, :func:`_code_only`) and data files:
    part of each copy's hidden cell, so that the execution cache (keyed on the notebook's code)
    re-runs the lessons when ritzedu's behaviour may have changed."""
    digest = hashlib.sha256()
    for path in sorted(package.rglob("*")):
        if path.is_file() and path.suffix in (".py", ".toml", ".csv") and "__pycache__" not in path.parts:
            digest.update(path.relative_to(package).as_posix().encode())
            data = path.read_bytes()
            digest.update(_code_only(data) if path.suffix == ".py" else data)
    return digest.hexdigest()[:16]


def _title(cells) -> str:
    first = "".join(cells[0]["source"]) if cells and cells[0]["cell_type"] == "markdown" else ""
    return first.lstrip("# ").splitlines()[0].strip() if first.strip() else "a lesson"


def describe_figures(cells, title: str):
    """Give every code cell's figures an alt text: the lesson and the section they are drawn in.

    Without it an image's alt text is its file name, a hash. Set as myst-nb's cell-level image option
    (``metadata.mystnb.image.alt``), which applies to the image outputs only; a cell that has its own
    image options keeps them.
    """
    section = ""
    for cell in cells:
        text = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        if cell["cell_type"] == "markdown":
            headings = [line.lstrip("#").strip() for line in text.splitlines() if re.match(r"#{2,4} ", line)]
            section = headings[-1] if headings else section
        elif cell["cell_type"] == "code":
            options = cell.setdefault("metadata", {}).setdefault("mystnb", {}).setdefault("image", {})
            options.setdefault("alt", f"Figure of {title}" + (f", section {section}" if section else ""))


def lesson_copy(source: Path) -> dict:
    nb = json.loads(source.read_text(encoding="utf-8"))
    cells = nb["cells"]
    for cell in cells:
        if cell["cell_type"] == "markdown":
            text = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
            if book_links(text) != text:
                cell["source"] = book_links(text)
    describe_figures(cells, title=_title(cells))
    # the note goes after the title cell, so the page keeps the lesson's own title
    head = 1 if cells and cells[0]["cell_type"] == "markdown" else 0
    src = source.parent / "src" / f"{source.stem}.py"
    note = {"cell_type": "markdown", "metadata": {}, "source": _note(source.name, src.name if src.is_file() else None)}
    chdir = {"cell_type": "code", "execution_count": None, "metadata": {"tags": ["remove-cell"]},
             "outputs": [], "source": "import os\nos.chdir(os.path.join('..', '..', 'lessons'))\n"
                                      f"{FIGURES}\n"
                                      f"# ritzedu sources {package_hash(source.parent.parent / 'ritzedu')}"}
    if (nb.get("nbformat"), nb.get("nbformat_minor", 0)) >= (4, 5):
        note["id"], chdir["id"] = "ritzedu-docs-note", "ritzedu-docs-chdir"
    nb["cells"] = [chdir] + cells[:head] + [note] + cells[head:]
    return nb


def syllabus_order(lessons: Path) -> list[str]:
    """The lessons' file stems in the order of the syllabus table of ``lessons/README.md``.

    Raises
    ------
    ValueError
        When the table's "Order" column is not 1, 2, 3, ..., when a lesson file is not in the table
        or is in it twice, or when the table names a lesson number that has no notebook.
    """
    files = {path.name[:2]: path.stem for path in sorted(lessons.glob(PATTERN))}
    rows = [SYLLABUS_ROW.match(line) for line in (lessons / "README.md").read_text(encoding="utf-8").splitlines()]
    rows = [(int(m[1]), m[2]) for m in rows if m]
    where = f"the syllabus table of {lessons / 'README.md'}"
    if [order for order, _ in rows] != list(range(1, len(rows) + 1)):
        raise ValueError(f"{where}: the Order column must read 1, 2, 3, ...; it reads {[o for o, _ in rows]}")
    numbers = [number for _, number in rows]
    twice = sorted({n for n in numbers if numbers.count(n) > 1})
    unknown = sorted(set(numbers) - set(files))
    missing = sorted(set(files) - set(numbers))
    if twice or unknown or missing:
        raise ValueError(f"{where} must list every lesson notebook once: listed twice {twice}, "
                         f"no such notebook {unknown}, not listed {[files[n] for n in missing]}")
    return [files[number] for number in numbers]


class LessonsToctree(TocTree):
    """``ritzedu-lessons-toctree``: a toctree of the syllabus page and the lessons in syllabus order.

    It takes the toctree's options; its entries come from :func:`syllabus_order` (``lessons/`` next to
    the book's source folder), as absolute document names ``/lessons/NN_slug``.
    """

    has_content = False

    def run(self):
        lessons = Path(self.env.srcdir).parent / "lessons"
        self.env.note_dependency(str(lessons / "README.md"))
        entries = [f"/lessons/{Path(SYLLABUS).stem}"] + [f"/lessons/{stem}" for stem in syllabus_order(lessons)]
        self.content = StringList(entries, source="lessons/README.md")
        return super().run()


def sync_lessons(app, config=None):
    src = Path(app.srcdir)
    lessons = src.parent / "lessons"
    out = src / "lessons"
    out.mkdir(exist_ok=True)
    wanted = set()
    for source in sorted(lessons.glob(PATTERN)):
        target = out / source.name
        wanted.add(target.name)
        text = json.dumps(lesson_copy(source), indent=1, ensure_ascii=False) + "\n"
        if not target.exists() or target.read_text(encoding="utf-8") != text:
            target.write_text(text, encoding="utf-8")
    for stale in out.glob(PATTERN):
        if stale.name not in wanted:
            stale.unlink()
    syllabus = book_links((lessons / "README.md").read_text(encoding="utf-8"))
    target = out / SYLLABUS
    if not target.exists() or target.read_text(encoding="utf-8") != syllabus:
        target.write_text(syllabus, encoding="utf-8")


def setup(app):
    app.connect("config-inited", sync_lessons)  # before Sphinx lists the sources
    app.add_directive("ritzedu-lessons-toctree", LessonsToctree)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
