"""The book takes the lessons in the syllabus's order (lessons/README.md), not their file numbers.

``docs/_ext/rz_lessons.py`` reads the order from the syllabus table and lists the syllabus page and the
lessons in that order (the ``ritzedu-lessons-toctree`` directive of docs/lessons.md), which also sets the
pages' previous/next links; tests/test_docs.py follows the built pages' "next" links. Here: the order is
the table's, every notebook is in it once, and a table that forgets or repeats a lesson stops the build
with a message that names it.
"""

import re
import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
LESSONS = ROOT / "lessons"
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import rz_lessons  # noqa: E402


def _table_numbers(readme: str) -> list[str]:
    """The two-digit lesson numbers of the syllabus table, read independently of rz_lessons."""
    section = readme.split("## Syllabus", 1)[1].split("\n## ", 1)[0]
    return [re.search(r"\b(\d\d) ", line.split("|")[2])[1] for line in section.splitlines()
            if re.match(r"\|\s*\d+\s*\|", line)]


def test_the_order_is_the_syllabus_table_and_holds_every_lesson_once():
    order = rz_lessons.syllabus_order(LESSONS)
    notebooks = sorted(p.stem for p in LESSONS.glob("[0-9][0-9]_*.ipynb"))
    assert sorted(order) == notebooks
    assert [stem[:2] for stem in order] == _table_numbers((LESSONS / "README.md").read_text(encoding="utf-8"))
    # the README says so in words: 13 between 02 and 03, the plugin lessons last
    assert order.index("13_lagrange_to_eq16") == order.index("02_ritz_series_and_bases") + 1
    assert order.index("03_assembling_the_matrices") == order.index("13_lagrange_to_eq16") + 1
    assert [stem[:2] for stem in order[-2:]] == ["10", "11"]


@pytest.fixture
def lessons_copy(tmp_path):
    folder = tmp_path / "lessons"
    folder.mkdir()
    for nb in LESSONS.glob("[0-9][0-9]_*.ipynb"):
        (folder / nb.name).write_text("{}", encoding="utf-8")
    shutil.copy(LESSONS / "README.md", folder / "README.md")
    return folder


def _edit_readme(folder, old, new):
    readme = folder / "README.md"
    text = readme.read_text(encoding="utf-8")
    assert old in text
    readme.write_text(text.replace(old, new, 1), encoding="utf-8")


def test_a_lesson_left_out_of_the_table_stops_the_build(lessons_copy):
    (lessons_copy / "16_a_new_lesson.ipynb").write_text("{}", encoding="utf-8")
    with pytest.raises(ValueError, match="not listed.*16_a_new_lesson"):
        rz_lessons.syllabus_order(lessons_copy)


def test_a_lesson_listed_twice_or_not_there_stops_the_build(lessons_copy):
    _edit_readme(lessons_copy, "| 3 | [13 ", "| 3 | [02 ")
    with pytest.raises(ValueError, match=r"listed twice \['02'\].*not listed \['13_lagrange_to_eq16'\]"):
        rz_lessons.syllabus_order(lessons_copy)
    _edit_readme(lessons_copy, "| 3 | [02 ", "| 3 | [17 ")
    with pytest.raises(ValueError, match=r"no such notebook \['17'\]"):
        rz_lessons.syllabus_order(lessons_copy)


def test_a_gap_in_the_order_column_stops_the_build(lessons_copy):
    _edit_readme(lessons_copy, "| 3 | [13 ", "| 4 | [13 ")
    with pytest.raises(ValueError, match="Order column must read 1, 2, 3"):
        rz_lessons.syllabus_order(lessons_copy)


_NEXT = re.compile(r"Next:\s*\[lesson (\d\d)\]\((\d\d_[a-z0-9_]+)\.ipynb\)")


def test_each_lesson_links_the_next_one_in_the_syllabus_order():
    """The notebooks' own "Next:" links (last cell of each source) follow the syllabus, not the file numbers."""
    order = rz_lessons.syllabus_order(LESSONS)
    for stem, successor in zip(order, order[1:] + [None]):
        source = (LESSONS / "src" / f"{stem}.py").read_text(encoding="utf-8")
        last_cell = source.rsplit("# %%", 1)[1]
        links = _NEXT.findall(source)
        if successor is None:
            assert not links, f"{stem} is the syllabus's last lesson but links a next one: {links}"
            continue
        assert links, f"{stem}: its last cell should say 'Next: [lesson {successor[:2]}]({successor}.ipynb)'"
        assert all(link == (successor[:2], successor) for link in links), \
            f"{stem} links the next lesson {links}; the syllabus's next is {successor}"
        assert _NEXT.search(last_cell), f"{stem}: the 'Next:' link should be in the lesson's last cell"
