"""Across all lessons the index covers the whole paper: Eqs. 1-38, Figs. 3-9 and Table 1.

Read from ``lessons/README.md`` (``test_lessons.py`` checks that each notebook really
mentions what its row claims). A figure not yet covered must be listed under
"Still to come", with the reason it waits (its capability has not landed).
"""

from test_lessons import LESSONS, _index_rows


def _still_to_come():
    text = (LESSONS / "README.md").read_text()
    return text.split("## Still to come", 1)[1].split("\n## ", 1)[0] if "## Still to come" in text else ""


def test_every_equation_is_in_some_lesson():
    covered = {n for _, equations, _ in _index_rows() for n in equations}
    missing = sorted(set(range(1, 39)) - covered)
    assert not missing, f"no lesson covers Eq(s). {missing}"


def test_every_figure_and_table_1_are_in_some_lesson_or_still_to_come():
    claimed = {(kind, int(n)) for _, _, figures in _index_rows() for kind, n in figures}
    assert ("Table", 1) in claimed, "no lesson covers Table 1"
    waiting = _still_to_come()
    for n in range(3, 10):
        if ("Fig", n) not in claimed:
            assert f"Fig. {n}" in waiting, f"Fig. {n} is in no lesson and not listed under 'Still to come'"

