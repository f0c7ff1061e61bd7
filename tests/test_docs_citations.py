"""No tracked file cites a document that is not in the repository.

A citation of the project's physics must point at its theory pages, e.g.
"(theory: docs/theory/matrices.md, Eq. 20)". This test fails on

* the old physics reference, which was never part of the repository (its name, in capitals,
  with or without ``.md``; or a path into a ``shared`` folder outside the repository);
* a ``docs/...`` path that does not exist (generated folders excepted: docs/_build, docs/api,
  docs/lessons).

Rerun the sweep by hand::

    python tests/test_docs_citations.py          # list the offending lines
    python tests/test_docs_citations.py --fix    # rewrite the old citations by the fixed mapping

``--fix`` maps "<old> section N", "<old> sections N-M", "<old> §N", "`<old>.md` §§N–M", "<old> Eq. N"
to the theory pages (section 1 scaling, 2 energies, 3 ritz_series, 4 matrices, 5 state_space,
6 mode_functions, 7 unbalance, 8 example); review the diff, then regenerate the lesson notebooks
from their sources (``python lessons/tools/build.py``) if a lesson source changed.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OLD = "SP" + "EC"  # spelt in two pieces so that this file does not cite it
PAGES = {1: "scaling", 2: "energies", 3: "ritz_series", 4: "matrices", 5: "state_space",
         6: "mode_functions", 7: "unbalance", 8: "example"}
#: the paper's equations by theory page, for a bare "<old> Eq. N"
EQUATION_PAGES = ((1, 6, "energies"), (7, 7, "ritz_series"), (8, 22, "matrices"), (23, 29, "state_space"),
                  (30, 30, "mode_functions"), (31, 38, "unbalance"))
GENERATED = ("docs/_build", "docs/api", "docs/lessons")
SELF = Path(__file__).resolve()

# a citation: "<old>.md", "<old> section 4", "<old> §2", "<old> sec. 4", "<old> Eq. 19", "the <old> formulas",
# "(<old>)"; not a metavar such as PATH=<OLD> in a command-line help text
_OLD_WORD = re.compile(
    rf"\b{OLD}(?:\.md\b|\s*(?:§|sections?\b|sec\.|Eqs?\.|formulas?\b|conventions?\b|'s\b))"
    rf"|\b(?:the|see|in|per|from)\s+{OLD}\b|\({OLD}\)|(?<![=\w]){OLD}(?=[,;:.]?\s*$)")
_SHARED = re.compile(r"(?:\.\./|/work/)shared\b")
_DOCS_PATH = re.compile(r"(?<![\w/.-])docs/[\w./-]*[\w/]")


def tracked_files(root: Path = ROOT) -> list[Path]:
    """The repository's tracked text files (git ls-files; a walk when git is not available)."""
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=root, capture_output=True, check=True).stdout
        paths = [root / p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        paths = [p for p in root.rglob("*") if p.is_file() and ".git" not in p.parts]
    return [p for p in paths if p.is_file() and p.resolve() != SELF]


def _read(path: Path):
    try:
        return path.read_text(encoding="utf-8")
    except (UnicodeDecodeError, OSError):
        return None  # binary


def _docs_path_exists(text: str, root: Path) -> bool:
    path = text.rstrip("/.")
    if path.startswith(GENERATED):
        return True
    return (root / path).exists()


def offenders(root: Path = ROOT) -> list[tuple[str, int, str]]:
    """``[(path, line number, line)]`` of every citation of a document not in the repository."""
    found = []
    for path in tracked_files(root):
        text = _read(path)
        if text is None:
            continue
        rel = path.relative_to(root).as_posix()
        for number, line in enumerate(text.splitlines(), 1):
            bad = bool(_OLD_WORD.search(line) or _SHARED.search(line))
            bad = bad or any(not _docs_path_exists(m.group(0), root) for m in _DOCS_PATH.finditer(line))
            if bad:
                found.append((rel, number, line.strip()))
    return found


# ------------------------------------------------------------------------------ the fixed mapping
_SECTION = re.compile(
    rf"(?P<tick>`?){OLD}(?:\.md)?`?\s*"
    r"(?:§§?\s*|sections?\s+|sec\.\s*)"
    r"(?P<list>\d(?:\s*(?:–|-|,\s*and|,|and)\s*(?:§\s*)?\d)*)")
_EQUATION = re.compile(rf"{OLD}(?:\.md)?\s+Eqs?\.\s*(?P<eq>\d+)")


def _pages(listing: str) -> list[str]:
    """"1", "1-2", "1–2", "4 and 5", "1, 2, 4", "2 and §5" -> the theory pages, in order."""
    numbers = []
    for part in re.split(r"\s*(?:,\s*and|,|and)\s*", listing):
        ends = [int(x) for x in re.findall(r"\d", part)]
        numbers += list(range(ends[0], ends[-1] + 1)) if len(ends) == 2 else ends
    return [f"docs/theory/{PAGES[n]}.md" for n in dict.fromkeys(numbers) if n in PAGES]


def _section(match: re.Match) -> str:
    pages = _pages(match["list"])
    if match["tick"]:
        return ", ".join(f"`{p}`" for p in pages)
    before = match.string[:match.start()].rstrip()[-1:]
    after = match.string[match.end():].lstrip()[:1]
    # "(theory: docs/theory/x.md)" inside a parenthesis or after a comma; a bare path in running text
    # ("follows docs/theory/energies.md;") and before a colon ("(docs/theory/x.md: the field ...")
    if before in ("(", ",") and after != ":":
        return "theory: " + ", ".join(pages)
    return ", ".join(pages)


def _equation(match: re.Match) -> str:
    eq = int(match["eq"])
    page = next((p for lo, hi, p in EQUATION_PAGES if lo <= eq <= hi), "matrices")
    return f"theory: docs/theory/{page}.md, Eq. {eq}"


_SCALINGS = re.compile(rf"{OLD}(?:\.md)? section 1 scalings")


def rewrite(text: str) -> str:
    """``text`` with the old section and equation citations replaced by the theory pages."""
    text = _SCALINGS.sub("the scalings of docs/theory/scaling.md", text)
    text = _SECTION.sub(_section, text)
    text = _EQUATION.sub(_equation, text)
    return text.replace("(theory: theory: ", "(theory: ")


def fix(root: Path = ROOT) -> list[str]:
    """Apply :func:`rewrite` to every tracked file; returns the paths changed."""
    changed = []
    for path in tracked_files(root):
        text = _read(path)
        if text is None or OLD not in text:
            continue
        new = rewrite(text)
        if new != text:
            path.write_text(new, encoding="utf-8")
            changed.append(path.relative_to(root).as_posix())
    return changed


# ------------------------------------------------------------------------------ tests
def test_no_file_cites_a_document_that_is_not_in_the_repository():
    found = offenders()
    listing = "\n".join(f"{p}:{n}: {line[:120]}" for p, n, line in found[:40])
    assert not found, f"{len(found)} citations of documents not in the repository:\n{listing}"


def test_the_theory_pages_of_the_mapping_exist():
    for page in PAGES.values():
        assert (ROOT / "docs" / "theory" / f"{page}.md").is_file(), page
    for extra in ("lagrange", "whirl", "paper_slips", "convergence", "stability"):
        assert (ROOT / "docs" / "theory" / f"{extra}.md").is_file(), extra


def test_the_mapping_rewrites_each_form():
    old = OLD
    cases = {
        f"(Eqs. 8-21, {old} section 4)": "(Eqs. 8-21, theory: docs/theory/matrices.md)",
        f"({old} sections 4-5, Eqs. 8-26)": "(theory: docs/theory/matrices.md, docs/theory/state_space.md, Eqs. 8-26)",
        f"({old} sections 1 and 2, Eq. 6)": "(theory: docs/theory/scaling.md, docs/theory/energies.md, Eq. 6)",
        f"* `{old}.md` §3; the docstrings": "* `docs/theory/ritz_series.md`; the docstrings",
        f"(sign convention, {old} §2)": "(sign convention, theory: docs/theory/energies.md)",
        f"G1: {old} section 4": "G1: docs/theory/matrices.md",
        f"Bearing models ({old} sections 1, 2, 4): the": "Bearing models (theory: docs/theory/scaling.md, "
        "docs/theory/energies.md, docs/theory/matrices.md): the",
        f"conventions of {old} sections 1-4. The": "conventions of docs/theory/scaling.md, docs/theory/energies.md, "
        "docs/theory/ritz_series.md, docs/theory/matrices.md. The",
        f"follows {old} §2; see": "follows docs/theory/energies.md; see",
        f"(held ends, {old} section 3: pinned": "(held ends, docs/theory/ritz_series.md: pinned",
        f"Dimensionless ({old} section 1 scalings):": "Dimensionless (the scalings of docs/theory/scaling.md):",
        f"`{old}.md` §§1–2 (variables)": "`docs/theory/scaling.md`, `docs/theory/energies.md` (variables)",
        f"over the full q, {old} Eq. 19)": "over the full q, theory: docs/theory/matrices.md, Eq. 19)",
        f"(Eq. 11, {old} sec. 4)": "(Eq. 11, theory: docs/theory/matrices.md)",
    }
    for before, after in cases.items():
        assert rewrite(before) == after, before
    assert offenders.__doc__ and not _OLD_WORD.search(rewrite(" ".join(cases)))


def test_a_missing_docs_path_is_an_offender(tmp_path):
    (tmp_path / "docs" / "theory").mkdir(parents=True)
    (tmp_path / "docs" / "theory" / "matrices.md").write_text("# M\n")
    (tmp_path / "a.py").write_text("ok: docs/theory/matrices.md\nbad: docs/theory/nowhere.md\n"
                                   f"old: {OLD} section 2\nbuilt: docs/_build/html/index.html\n"
                                   f"metavar: --vary PATH={OLD} is not a citation\nbad: see {OLD}.md\n"
                                   f"bad: from the {OLD} formulas\n")
    found = offenders(tmp_path)
    assert [(p, n) for p, n, _ in found] == [("a.py", 2), ("a.py", 3), ("a.py", 6), ("a.py", 7)]


if __name__ == "__main__":
    if "--fix" in sys.argv[1:]:
        for changed in fix():
            print("rewrote", changed)
    remaining = offenders()
    for p, n, line in remaining:
        print(f"{p}:{n}: {line}")
    print(f"{len(remaining)} offending lines")
    sys.exit(1 if remaining else 0)
