"""The course book builds with warnings as errors, and its generated pages cover what they claim.

The full build (``python -m sphinx -W -b html docs docs/_build/html``, lessons executed and cached)
runs in ``.ci/run``; here the book is built once without executing the lessons (they have their own
test, tests/test_lessons.py), into a temporary folder, and the generated references are checked
against the code they come from: every public name of ``ritzedu.__all__`` and the result classes on
the API page, every sub-command of the parser on the CLI page, every schema key on the model-file
page, every validation case on the validation page, a download link on every lesson page.
"""

import html
import re
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("sphinx")
pytest.importorskip("myst_nb")
pytest.importorskip("numpydoc")
pytest.importorskip("pydata_sphinx_theme")

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
sys.path.insert(0, str(DOCS / "_ext"))

THEORY = ["scaling", "energies", "ritz_series", "matrices", "state_space", "mode_functions", "unbalance",
          "example", "lagrange", "whirl", "paper_slips", "convergence", "stability"]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("html")
    doctrees = tmp_path_factory.mktemp("doctrees")
    cmd = [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html", "-d", str(doctrees),
           "-D", "nb_execution_mode=off", str(DOCS), str(out)]
    run = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, f"sphinx -W failed:\n{run.stderr[-4000:]}"
    return out


def _text(path):
    text = html.unescape(re.sub(r"<[^>]+>", "", path.read_text(encoding="utf-8")))
    return " ".join(text.split())


@pytest.mark.slow
def test_every_theory_page_the_code_cites_is_built(built):
    for name in THEORY + ["index"]:
        assert (built / "theory" / f"{name}.html").is_file(), name


@pytest.mark.slow
def test_api_page_documents_the_public_api_and_every_result_class(built):
    import rz_api

    import ritzedu

    page = _text(built / "api" / "index.html")
    for name in rz_api.public_names():
        assert f"ritzedu.{name}" in page, name
        assert (built / "api" / "generated" / f"ritzedu.{name}.html").is_file(), name
    for qualified in rz_api.result_classes():
        cls = qualified.rsplit(".", 1)[1]
        assert cls in page, qualified
    for required in ("assemble", "modal", "campbell", "stability", "unbalance_response", "convergence_study"):
        doc = _text(built / "api" / "generated" / f"ritzedu.{required}.html")
        first_line = (getattr(ritzedu, required).__doc__ or "").strip().splitlines()[0]
        assert first_line.split()[0] in doc, required


@pytest.mark.slow
def test_cli_page_shows_every_subcommand_from_the_parser(built):
    import rz_cli

    from ritzedu.cli import _parser

    page = _text(built / "reference" / "cli.html")
    names = [name for name, _, _ in rz_cli.subcommands(_parser())]
    assert len(names) >= 8
    for name in names:
        assert f"ritzedu {name}" in page, name
        assert f"usage: ritzedu {name}" in page, name


@pytest.mark.slow
def test_model_file_page_lists_every_schema_key_and_bearing_parameter(built):
    from ritzedu.model import schema

    page = _text(built / "reference" / "model_files.html")
    for key in schema.KEYS:
        assert key.name in page, key
    for name, (_, params) in schema.bearing_parameters().items():
        assert f'model = "{name}"' in page, name
        for p in params:
            assert p.name in page, (name, p.name)


@pytest.mark.slow
def test_validation_page_shows_every_case(built):
    from ritzedu import validation

    page = _text(built / "validation.html")
    for case in validation.CASES:
        assert case.quantity in page, case.id
    assert "FAIL" not in page


@pytest.mark.slow
def test_every_lesson_page_links_its_notebook(built):
    lessons = sorted((ROOT / "lessons").glob("[0-9][0-9]_*.ipynb"))
    assert lessons
    for nb in lessons:
        page = (built / "lessons" / f"{nb.stem}.html").read_text(encoding="utf-8")
        assert re.search(rf'href="[^"]*_downloads/[^"]*/{re.escape(nb.name)}"', page), nb.name
        assert f"jupyter lab lessons/{nb.name}" in page, nb.name


@pytest.mark.slow
def test_lesson_pages_link_the_theory_pages_they_cite(built):
    """Every theory page a lesson links (tests/test_lesson_links.py) is an href of its page that exists."""
    from test_lesson_links import markdown_cells, relative_targets

    for nb in sorted((ROOT / "lessons").glob("[0-9][0-9]_*.ipynb")):
        page_path = built / "lessons" / f"{nb.stem}.html"
        page = page_path.read_text(encoding="utf-8")
        hrefs = set(re.findall(r'href="([^"#?]+)(?:[#?][^"]*)?"', page))
        local = [h for h in hrefs if not re.match(r"[a-z][a-z0-9+.-]*:", h)]
        assert not [h for h in local if not (page_path.parent / html.unescape(h)).exists()], nb.name
        cited = {Path(t.split("#")[0]).stem for text in markdown_cells(nb) for t in relative_targets(text)
                 if "/docs/theory/" in t}
        linked = {Path(h).stem for h in local if h.startswith("../theory/")}
        assert cited <= linked, f"{nb.name}: {sorted(cited - linked)} cited but not linked"
        assert "docs/theory/" not in _text(page_path), nb.name


@pytest.mark.slow
def test_lesson_pages_follow_the_syllabus_order(built):
    """The lessons page, then the syllabus, then the lessons in the syllabus table's order: each page's
    "next" link is the following one (the order read independently in tests/test_lessons_syllabus.py)."""
    from test_lessons_syllabus import _table_numbers

    stems = {p.name[:2]: p.stem for p in (ROOT / "lessons").glob("[0-9][0-9]_*.ipynb")}
    order = [stems[n] for n in _table_numbers((ROOT / "lessons" / "README.md").read_text(encoding="utf-8"))]
    pages = ["lessons.html", "lessons/syllabus.html"] + [f"lessons/{stem}.html" for stem in order]
    for page, following in zip(pages, pages[1:]):
        text = (built / page).read_text(encoding="utf-8")
        link = re.search(r'<a class="right-next"\s+href="([^"#]+)"', text)
        assert link, f"{page} has no next link"
        assert (built / page).parent.joinpath(link[1]).resolve() == (built / following).resolve(), page
    syllabus = _text(built / "lessons" / "syllabus.html")
    assert "You will be able to" in syllabus and "13 From the energies to Eq. 16" in syllabus


@pytest.mark.slow
def test_reference_pages_and_the_version_are_in_the_book(built):
    import ritzedu

    for page in ("getting_started", "install", "bibliography", "changelog"):
        assert (built / f"{page}.html").is_file(), page
        assert f"{page}.html" in (built / "index.html").read_text(encoding="utf-8"), page
    for page in ("index.html", "theory/matrices.html", "lessons/syllabus.html"):
        text = (built / page).read_text(encoding="utf-8")
        assert f"ritzedu {ritzedu.__version__}" in text, page  # the title and the navbar
    bibliography = (built / "bibliography.html").read_text(encoding="utf-8")
    assert 'href="https://doi.org/10.1115/1.1501081"' in bibliography  # the seed paper (its first page)
    assert "API Standard 684" in bibliography


def test_the_changelog_names_the_packages_version():
    import ritzedu

    versions = re.findall(r"^## (\S+)", (DOCS / "changelog.md").read_text(encoding="utf-8"), re.M)
    assert versions and versions[0] == ritzedu.__version__, versions


def test_lesson_copies_keep_the_lesson_and_add_the_note_and_the_working_folder():
    import json

    import rz_lessons

    source = sorted((ROOT / "lessons").glob("[0-9][0-9]_*.ipynb"))[0]
    original = json.loads(source.read_text(encoding="utf-8"))
    copy = rz_lessons.lesson_copy(source)
    assert len(copy["cells"]) == len(original["cells"]) + 2
    assert copy["cells"][0]["metadata"]["tags"] == ["remove-cell"]
    assert "lessons" in copy["cells"][0]["source"]
    assert source.name in copy["cells"][2]["source"]
    # the lesson's cells, with its links into docs/ retargeted from lessons/ to docs/lessons/
    kept = ["".join(c["source"]) for c in copy["cells"][1:2] + copy["cells"][3:]]
    assert kept == [rz_lessons.book_links("".join(c["source"])) if c["cell_type"] == "markdown"
                    else "".join(c["source"]) for c in original["cells"]]
    assert any("](../theory/energies.md)" in text for text in kept)


@pytest.mark.slow
def test_benchmarks_page_describes_every_benchmark_and_shows_the_recorded_runs(built):
    page = _text(built / "benchmarks.html")
    for script in sorted((ROOT / "benchmarks").glob("bench_*.py")):
        assert f"benchmarks/{script.name}" in page, script.name
        recorded = DOCS / "benchmarks" / "results" / f"{script.stem}.txt"
        if recorded.is_file():
            first = recorded.read_text(encoding="utf-8").strip().splitlines()[0]
            assert " ".join(first.split()) in page, script.name
        else:
            assert f"run.py {script.stem}" in page, script.name
    assert "cores" in page


def test_lesson_copies_draw_svg_figures_with_alt_text():
    """The book's copies set the inline backend to SVG in their hidden first cell and give every code
    cell's images an alt text naming the lesson and section (tests/test_book_offline.py checks the
    executed pages); rz.css wraps long code lines of the cells instead of cutting them off."""
    import rz_lessons

    for source in sorted((ROOT / "lessons").glob("[0-9][0-9]_*.ipynb")):
        copy = rz_lessons.lesson_copy(source)
        assert "InlineBackend.figure_formats = ['svg']" in copy["cells"][0]["source"], source.name
        number = source.name[:2]
        for cell in copy["cells"][1:]:
            if cell["cell_type"] == "code":
                alt = cell["metadata"]["mystnb"]["image"]["alt"]
                assert alt.startswith(f"Figure of Lesson {number}"), (source.name, alt)
    css = (DOCS / "_static" / "rz.css").read_text(encoding="utf-8")
    assert re.search(r"div\.cell_input div\.highlight pre\s*\{[^}]*white-space:\s*pre-wrap", css)


@pytest.mark.slow
def test_api_page_is_grouped_by_task(built):
    import rz_api

    source = (built / "api" / "index.html").read_text(encoding="utf-8")
    headings = [html.unescape(re.sub(r"<[^>]+>", "", h)).strip()
                for h in re.findall(r"<h2[^>]*>(.*?)<a class=\"headerlink\"", source, re.S)]
    assert headings == [title for title, *_ in rz_api.GROUPS], headings
    for module in ("ritzedu.widgets", "ritzedu.plotting", "ritzedu.exercises", "ritzedu.testing"):
        assert (built / "api" / "generated" / f"{module}.html").is_file(), module
    # the exercises' checking mechanism, not the lessons' own checks
    assert not list((built / "api" / "generated").glob("ritzedu.exercises.lesson*.html"))


_LINK = re.compile(r'<a [^>]*href="(?P<href>[^"]*theory/(?P<page>\w+)\.html(?:#(?P<id>[\w-]+))?)"[^>]*>(?P<text>.*?)</a>',
                   re.S)


@pytest.mark.slow
def test_api_pages_link_the_theory_pages_and_equations_their_docstrings_cite(built):
    """docs/_ext/rz_links.py: "docs/theory/matrices.md" in a docstring is a link to the page, "Eq. (4.1)" a
    link to the equation the theory page numbers (4.1); no plain-text citation is left."""
    pages = sorted((built / "api" / "generated").glob("*.html"))
    plain = [p.name for p in pages if "docs/theory/" in _text(p)]
    assert not plain, f"API pages with a plain-text theory citation: {plain}"
    links = [(p, m) for p in pages for m in _LINK.finditer(p.read_text(encoding="utf-8"))]
    cited_pages = {m["page"] for _, m in links}
    assert {"matrices", "state_space", "scaling", "unbalance", "whirl", "stability"} <= cited_pages, cited_pages
    equations = [(p, m) for p, m in links if m["id"] and m["id"].startswith("equation-")]
    assert len(equations) >= 20, f"only {len(equations)} equation links on the API pages"
    for page, m in equations:
        number = re.sub(r"<[^>]+>", "", m["text"]).strip()
        theory = (built / "theory" / f"{m['page']}.html").read_text(encoding="utf-8")
        # the equation's own number on its page: <span class="eqno">(4.1)<a ... href="#equation-...">
        shown = re.search(r'<span class="eqno">(\([\d.]+\))<a class="headerlink" href="#' + re.escape(m["id"]) + '"',
                          theory)
        assert shown and shown[1] == number, (page.name, m["href"], number, shown and shown[1])


@pytest.mark.slow
def test_gallery_pages_are_in_the_book(built):
    index = (built / "gallery" / "index.html").read_text(encoding="utf-8")
    pages = sorted(p.stem for p in (DOCS / "gallery").glob("*.md") if p.stem != "index")
    assert len(pages) >= 3
    for name in pages:
        assert (built / "gallery" / f"{name}.html").is_file(), name
        assert f"{name}.html" in index, name
    assert "gallery/index.html" in (built / "index.html").read_text(encoding="utf-8")
