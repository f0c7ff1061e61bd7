"""The validation cases (ritzedu.validation): closed forms, the paper's statements, the FE comparison
and convergence on lee2002. The documentation's validation page renders these same runs.

Each case's reference is a closed form computed from its formula with numpy/scipy, a statement of
the paper, or the independent finite-element model; see the case's ``source``.
"""

import pytest

from ritzedu import validation

CASES = validation.CASES


@pytest.fixture(autouse=True, scope="module")
def one_blas_thread(single_blas_thread):
    yield


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_validation_case(case):
    outcome = validation.run(case)
    assert outcome.passed, (f"{case.id}: {case.quantity}: ritzedu {validation.format_value(outcome.value)} "
                            f"against {validation.format_value(outcome.reference)} ({case.source}), "
                            f"error {outcome.error}, {validation.describe_tolerance(case)}")


def test_every_group_has_cases_and_ids_are_unique():
    assert {c.group for c in CASES} == set(validation.GROUPS)
    assert len({c.id for c in CASES}) == len(CASES)


def test_a_failing_comparison_is_reported_as_failed():
    case = validation.Case("x", "paper", "q", "s", lambda: 1.0, lambda: 1.1, "rel", 0.05)
    assert not validation.run(case).passed
    case = validation.Case("y", "paper", "q", "s", lambda: (0.0, 1.0), lambda: 2.0, "range")
    assert not validation.run(case).passed


def test_report_protocol():
    report = validation.ValidationReport([validation.run(CASES[0])])
    assert report.passed and "pinned-timoshenko" in str(report)
    assert report.to_dict()["cases"][0]["id"] == "pinned-timoshenko"
