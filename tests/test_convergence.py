"""The rezoning study (critical speeds against N) and ``ritzedu converge``.

On lee2002 the bearing at x = 0.5 puts a kink in v (a jump of the shear force),
which a global smooth series approaches only algebraically. The piecewise
family, with an element boundary there, converges exponentially: it reaches
the converged critical speeds with far fewer terms. The reference is checked
independently: the global Legendre series at a much larger N moves towards it.
"""

import json

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.convergence.study import convergence_study, parse_terms
from ritzedu.cli import main
from ritzedu.errors import AnalysisError

GRID = dict(max_speed=45.0, count=31)


@pytest.fixture(autouse=True, scope="module")
def one_blas_thread(single_blas_thread):
    # many small eigenproblems: threads only fight each other on a shared machine
    yield


@pytest.fixture(scope="module")
def study():
    return convergence_study("lee2002", ["free-free-eb", "legendre", "piecewise-legendre"], (8, 14),
                             reference=("piecewise-legendre", 18), **GRID)


def test_piecewise_family_converges_with_far_fewer_terms(study):
    assert study.n_critical == 6  # the paper's six critical speeds below 45
    err = {b: np.nanmax(study.errors(b), axis=1) for b in study.bases}
    assert err["piecewise-legendre"][1] < 1e-5                 # N = 14
    assert err["legendre"][1] > 100 * err["piecewise-legendre"][1]
    assert err["free-free-eb"][1] > 100 * err["piecewise-legendre"][1]
    assert study.terms_to_reach("piecewise-legendre", 1e-5) == 14
    assert study.terms_to_reach("legendre", 1e-5) is None


def test_reference_is_where_the_global_series_is_heading(study):
    far = rz.campbell(rz.assemble(rz.load("lee2002"), "legendre", 26), **GRID).critical_speeds().speeds
    at14 = study.speeds["legendre"][1]
    assert np.all(np.abs(far - study.reference) < np.abs(at14 - study.reference))
    assert far == pytest.approx(study.reference, rel=1e-3)


def test_free_free_eb_at_ten_terms_is_percent_level_off_as_in_the_paper():
    # the paper: agreement with FE within 1 % except one critical speed at 2.5 %
    result = convergence_study("lee2002", ["free-free-eb"], [10], reference=("piecewise-legendre", 16), **GRID)
    err = result.errors("free-free-eb")[0]
    assert 0.015 < np.nanmax(err) < 0.035
    assert np.sum(err > 0.01) == 1


def test_log_decrements_and_whirl_are_reported(study):
    dec = study.log_decrements["piecewise-legendre"][1]
    assert np.all(dec > 0)  # the bearings damp every mode
    assert list(study.whirl["piecewise-legendre"][1][:2]) == ["backward", "forward"]


def test_table_html_dict_and_plot(study):
    text = str(study)
    assert "piecewise-legendre" in text and "max rel. error" in text and "reference" in text
    assert study._repr_html_().startswith("<table>")
    data = study.to_dict()
    assert data["terms"] == [8, 14] and len(data["reference"]) == 6
    assert set(data["families"]) == {"free-free-eb", "legendre", "piecewise-legendre"}
    assert len(data["families"]["legendre"]["relative_errors"][0]) == 6
    json.dumps(data)
    import matplotlib

    matplotlib.use("Agg")
    ax = study.plot()
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert len(ax.get_lines()) == 3
    ax = study.plot(kind="speed", critical=3)
    assert ax.get_yscale() == "linear"


def test_a_family_that_cannot_be_built_is_reported_not_raised():
    result = convergence_study("lee2002", ["piecewise-legendre"], [2], **GRID)
    assert ("piecewise-legendre", 2) in result.failures and result.n_critical == 0


def test_parse_terms():
    assert parse_terms("4:8") == (4, 5, 6, 7, 8)
    assert parse_terms("4:20:8") == (4, 12, 20)
    for bad in ("4", "8:4", "0:3", "a:b"):
        with pytest.raises(AnalysisError):
            parse_terms(bad)


def test_cli_converge_json(capsys):
    code = main(["converge", "lee2002", "--basis", "legendre,piecewise-legendre", "--terms", "14:14",
                 "--max-speed", "45", "--count", "31", "--reference", "piecewise-legendre:18", "--json"])
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    assert data["terms"] == [14]
    assert data["reference_label"] == "piecewise-legendre N=18"
    pw = np.array(data["families"]["piecewise-legendre"]["relative_errors"][0], dtype=float)
    assert np.nanmax(pw) < 1e-5


def test_cli_converge_table_and_errors(capsys):
    assert main(["converge", "lee2002", "--basis", "legendre", "--terms", "6:6", "--max-speed", "10",
                 "--count", "11"]) == 0
    out = capsys.readouterr().out
    assert "Rezoning study of 'lee2002'" in out and "legendre" in out
    assert main(["converge", "lee2002", "--terms", "9:3"]) == 2
    assert "START <= STOP" in capsys.readouterr().err
    assert main(["converge", "lee2002", "--basis", "nope", "--terms", "4:5"]) == 2
    assert "available" in capsys.readouterr().err


def test_columns_are_matched_one_to_one():
    # one crossing near two close reference speeds fills only the nearer column
    from types import SimpleNamespace

    from ritzedu.convergence.reference import match_speeds

    found = [SimpleNamespace(speed=4.15), SimpleNamespace(speed=30.0)]
    assert list(match_speeds(found, [4.03, 4.17, 26.8], 0.05)) == [-1, 0, -1]
    assert list(match_speeds([4.15, 30.0], [4.03, 4.17, 26.8], 0.05)) == [-1, 0, -1]  # plain numbers too
