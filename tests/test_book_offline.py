"""The built course book read in a real browser with no network: math, explorers, narrow screens.

A student on a train or behind a campus proxy opens the book from disk. This test does the same:
Debian's ``chromium``, driven by ``playwright``, opens the built pages from ``file://`` with every
request that is not a local file aborted (and recorded), and checks

* no request left the disk (the MathJax renderer, its fonts, the theme's fonts and icons, the
  explorers' pictures are all shipped with the book);
* on theory pages every formula is typeset by MathJax (no ``\\begin``, ``\\frac``, ``$$`` left in
  the visible text, no MathJax error box);
* a lesson page with an explorer shows the explorer's static figure (and no empty widget area);
* at 1366 px (a laptop) every display equation of the text fits its column, with its number (a
  formula computed by a lesson's cell, as sympy's, may scroll sideways inside the column); at phone
  width (390 px) it fits or scrolls sideways inside the column, never past the screen's edge;
* lesson code lines wrap instead of being cut off, and lesson figures are SVG with an alt text.

It needs the book built with its lessons executed (``python -m sphinx -W -b html docs
docs/_build/html``, as ``.ci/run`` does just before running this file), named by ``RITZEDU_BOOK``
(the html folder). Without ``RITZEDU_BOOK`` it skips; with ``RITZEDU_REQUIRE_BROWSER=1`` (CI) a
missing browser or book is a failure.
"""

import importlib.util
import os
from pathlib import Path

import pytest

CHROMIUM = os.environ.get("RITZEDU_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--allow-file-access-from-files"]
REQUIRED = os.environ.get("RITZEDU_REQUIRE_BROWSER") == "1"
BOOK = os.environ.get("RITZEDU_BOOK", "")
TIMEOUT_MS = 1000 * float(os.environ.get("RITZEDU_BROWSER_TIMEOUT", "120"))

# pages with the most and the widest formulas (the clipped equations are on these)
THEORY_PAGES = ["theory/matrices.html", "theory/state_space.html", "theory/energies.html",
                "theory/unbalance.html", "theory/convergence.html"]
EXPLORER_PAGES = ["lessons/05_critical_speeds_and_campbell.html", "lessons/09_unbalance_response.html"]
RAW_TEX = ("\\begin", "\\frac", "\\omega", "\\Omega", "$$", "\\(", "\\[")


def _book():
    missing = []
    if not (os.path.exists(CHROMIUM) and os.access(CHROMIUM, os.X_OK)):
        missing.append(f"{CHROMIUM} (see .ci/browser-deps)")
    if importlib.util.find_spec("playwright") is None:
        missing.append("python package playwright")
    book = Path(BOOK) if BOOK else None
    if book is None or not (book / "index.html").is_file():
        missing.append("a built book named by RITZEDU_BOOK (python -m sphinx -W -b html docs docs/_build/html)")
    if missing:
        message = "offline book test needs " + ", ".join(missing)
        if REQUIRED and BOOK:
            pytest.fail(message + " (RITZEDU_REQUIRE_BROWSER=1)")
        pytest.skip(message)
    return book.resolve()


@pytest.fixture(scope="module")
def browser():
    book = _book()
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            yield book, chromium
        finally:
            chromium.close()


class Page:
    """One page opened offline; ``blocked`` and ``failed`` list what it tried to fetch."""

    def __init__(self, browser, path, width=1366, height=900):
        book, chromium = browser
        self.path = book / path
        assert self.path.is_file(), f"the book has no {path}"
        self.blocked, self.failed, self.errors = [], [], []
        self.context = chromium.new_context(viewport={"width": width, "height": height})
        self.context.route("**/*", self._route)
        self.page = self.context.new_page()
        self.page.on("requestfailed", lambda r: self.failed.append(f"{r.url} ({r.failure})"))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(self.path.as_uri(), wait_until="load", timeout=TIMEOUT_MS)
        if not self.blocked:  # a renderer that was blocked will never start: report the request instead
            self.wait_for_math()

    def _route(self, route):
        if route.request.url.startswith(("file://", "data:", "blob:")):
            route.continue_()
        else:
            self.blocked.append(route.request.url)
            route.abort()

    def wait_for_math(self):
        has_math = self.page.evaluate("document.querySelectorAll('.math').length > 0")
        if has_math:
            self.page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                                        timeout=TIMEOUT_MS)
            self.page.evaluate("() => MathJax.startup.promise")
        self.page.wait_for_load_state("networkidle", timeout=TIMEOUT_MS)

    def close(self):
        self.context.close()

    def text(self):
        return self.page.inner_text("article") if self.page.query_selector("article") else self.page.inner_text("body")


@pytest.fixture
def open_page(browser):
    pages = []

    def _open(path, **kwargs):
        page = Page(browser, path, **kwargs)
        pages.append(page)
        return page

    yield _open
    for page in pages:
        page.close()


def _assert_offline(page):
    assert page.blocked == [], f"{page.path.name} asked the network for {page.blocked[:5]}"
    assert page.failed == [], f"{page.path.name}: failed requests {page.failed[:5]}"


@pytest.mark.parametrize("path", THEORY_PAGES + ["index.html"])
def test_a_theory_page_typesets_every_formula_with_no_network(open_page, path):
    page = open_page(path)
    _assert_offline(page)
    formulas = page.page.evaluate("document.querySelectorAll('.math').length")
    typeset = page.page.evaluate("document.querySelectorAll('mjx-container').length")
    if path != "index.html":
        assert formulas > 5, f"{path} has only {formulas} formulas: is it the theory page?"
    assert typeset >= formulas, f"{path}: {typeset} typeset of {formulas} formulas"
    assert page.page.evaluate("document.querySelectorAll('mjx-merror, .MathJax_Error').length") == 0
    text = page.text()
    raw = [token for token in RAW_TEX if token in text]
    assert not raw, f"{path} shows raw TeX {raw} (MathJax did not run)"


@pytest.mark.parametrize("path", EXPLORER_PAGES)
def test_an_explorer_page_shows_its_static_figure_offline(open_page, path):
    page = open_page(path)
    _assert_offline(page)
    figures = page.page.query_selector_all("figure.rz-explorer-static img")
    assert figures, f"{path} has no static explorer figure"
    for img in figures:
        size = img.evaluate("i => [i.naturalWidth, i.naturalHeight, i.getBoundingClientRect().width]")
        assert size[0] > 300 and size[1] > 150 and size[2] > 200, f"{path}: explorer figure {size}"
    assert "JupyterLab" in page.text()
    # no widget view left empty for want of its JavaScript, and no widget manager or require.js loaded
    # (the saved widget state stays in the page as inert JSON: it fetches nothing)
    assert page.page.evaluate(
        "document.querySelectorAll('.jupyter-widgets, script[src*=widget], script[src*=require]').length") == 0


_CLIPPED = """() => {
    const bad = [];
    const mustFit = document.documentElement.clientWidth >= 1000;
    for (const m of document.querySelectorAll('mjx-container[display="true"]')) {
        const scrolls = ['auto', 'scroll'].includes(getComputedStyle(m).overflowX);
        const fits = m.scrollWidth <= m.clientWidth + 1;
        const r = m.getBoundingClientRect();
        const inside = r.right <= document.documentElement.clientWidth + 1 && r.left >= -1;
        const eqno = (m.parentElement.querySelector('.eqno') || {}).textContent || '';
        // a formula a lesson computes (sympy's output, lesson 13) may be wider than any column: it
        // scrolls, as a wide table does; the formulas the text writes must fit
        const output = m.closest('div.cell_output') !== null;
        if (!(inside && (fits || (scrolls && (!mustFit || output))))) bad.push([eqno.replace('#', ''), m.scrollWidth, m.clientWidth]);
    }
    return bad;
}"""


def _clipped(open_page, path, width):
    page = open_page(path, width=width, height=844)
    _assert_offline(page)
    return page.page.evaluate(_CLIPPED)


def test_every_display_equation_fits_its_column_at_1366_px(browser, open_page):
    book = browser[0]
    pages = sorted(p.relative_to(book).as_posix() for folder in ("theory", "lessons", "validation")
                   for p in (book / folder).glob("*.html"))
    assert len(pages) > 20, pages
    clipped = {}
    for path in pages:
        bad = _clipped(open_page, path, 1366)
        if bad:
            clipped[path] = bad
    assert clipped == {}, f"display equations wider than the column at 1366 px (number, width, column): {clipped}"


@pytest.mark.parametrize("path", THEORY_PAGES)
def test_at_phone_width_no_display_equation_runs_off_the_screen(open_page, path):
    bad = _clipped(open_page, path, 390)
    assert bad == [], f"{path} at 390 px: display equations clipped (number, width, column): {bad[:3]}"


_LESSON_LAYOUT = """() => {
    const cut = [], images = [];
    for (const pre of document.querySelectorAll('div.cell_input pre')) {
        if (pre.scrollWidth > pre.clientWidth + 1) cut.push(pre.textContent.split('\\n')[0].slice(0, 60));
    }
    // an explorer's static figure is the widget's own picture (checked above), not a matplotlib output
    for (const img of document.querySelectorAll('div.cell_output img:not(figure.rz-explorer-static img)')) {
        const r = img.getBoundingClientRect();
        images.push([img.getAttribute('src'), img.getAttribute('alt') || '', r.width, img.naturalWidth]);
    }
    return [cut, images];
}"""


def test_lesson_code_fits_the_column_and_figures_are_sharp_with_alt_text(browser, open_page):
    """No lesson code line is cut off at 1366 px (rz.css wraps cell inputs); each lesson figure is an
    SVG (rz_lessons sets the inline backend) with an alt text that names the lesson, not a file hash."""
    book = browser[0]
    cut, figures = {}, 0
    for path in sorted(p.relative_to(book).as_posix() for p in (book / "lessons").glob("[0-9][0-9]_*.html")):
        page = open_page(path)
        _assert_offline(page)
        lines, images = page.page.evaluate(_LESSON_LAYOUT)
        if lines:
            cut[path] = lines
        for src, alt, width, natural in images:
            figures += 1
            assert src.endswith(".svg"), f"{path}: figure {src} is not an SVG"
            assert alt.startswith("Figure of Lesson") and not alt.startswith(src.rsplit("/", 1)[-1][:8]), \
                f"{path}: figure {src} has alt text {alt!r}"
            assert width <= 1366, f"{path}: figure {src} is {width} px wide"
    assert figures > 20, f"only {figures} lesson figures: was the book built with its lessons executed?"
    assert cut == {}, f"lesson code lines cut off at the column edge: {cut}"
