"""Response results follow the one result protocol: read-only arrays, table, strict JSON, plot(x=, ax=)."""

import json

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.errors import AnalysisError
from ritzedu.response import TransientResult, UnbalanceResponse, unbalance_response, unbalance_transient
from ritzedu.results import Result


@pytest.fixture(scope="module")
def small():
    return rz.assemble(rz.load("lee2002"), "free-free-eb", 4)


@pytest.fixture(scope="module")
def steady(small):
    return unbalance_response(small, (1, 10))


@pytest.fixture(scope="module")
def transient(small):
    return unbalance_transient(small, 3.0, 2.0)


def test_response_results_derive_from_result(steady, transient):
    assert isinstance(steady, Result) and isinstance(steady, UnbalanceResponse)
    assert isinstance(transient, Result) and isinstance(transient, TransientResult)
    assert isinstance(steady.peaks, Result)


def test_result_arrays_are_read_only(steady, transient):
    for a in (steady.speeds, steady.q, transient.times, transient.speeds, transient.angles, transient.q,
              transient.qdot):
        with pytest.raises(ValueError):
            a[0] = 0


def test_tables_and_strict_json(steady, transient):
    for r in (steady, transient, steady.peaks):
        json.dumps(r.to_dict(), allow_nan=False)
        assert r.table().splitlines()[0].split()[0] in ("speed", "t", "field")
        assert "<table>" in r._repr_html_()
    assert len(steady.table().splitlines()) == steady.speeds.size + 2
    assert steady.to_dict(0.5)["at"] == 0.5 and "peaks" not in steady.to_dict(0.5)  # peaks belong to `at`


def test_plot_takes_x_and_ax(steady, transient):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2)
    assert steady.plot(x=0.5, ax=axes) is not None
    assert len(axes[0, 0].lines) == 1  # no peak markers: the peaks were refined at x = 1, not 0.5
    fig, pair = plt.subplots(1, 2)
    assert transient.plot(x=0.5, ax=pair)[0] is pair[0]
    plt.close("all")


@pytest.mark.parametrize("bad", [-0.1, 1.5, np.nan])
def test_a_station_outside_the_shaft_is_an_error_naming_x(steady, transient, bad):
    for call in (lambda: steady.plot(x=bad), lambda: steady.magnitude(bad, "v"), lambda: transient.plot(x=bad),
                 lambda: transient.v(bad), lambda: steady.field([0.5, bad], "w")):
        with pytest.raises(AnalysisError, match="x = "):
            call()
