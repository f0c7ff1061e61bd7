"""plot_unbalance_response takes one UnbalanceResponse as well as a list of them (what users try first).

The reference is the list form itself: one response alone must draw exactly the curves that
``[response]`` draws. Anything else in ``responses`` (or a labels list of the wrong length) is a
UsageError naming the argument, never a raw TypeError from inside the loop.
"""

import numpy as np
import pytest

pytest.importorskip("matplotlib")
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import ritzedu as rz  # noqa: E402
from ritzedu.errors import UsageError  # noqa: E402
from ritzedu.plotting import plot_unbalance_response  # noqa: E402


@pytest.fixture(scope="module")
def response():
    return rz.unbalance_response("lee2002", "2:6:11", terms=4)


def _curves(axes):
    return [np.asarray(line.get_ydata()) for a in axes.flat for line in a.get_lines()
            if len(line.get_xdata()) > 2]


def test_a_single_response_draws_what_a_list_of_one_draws(response):
    single = plot_unbalance_response(response)
    listed = plot_unbalance_response([response])
    try:
        assert single.shape == (2, 2)
        one, other = _curves(single), _curves(listed)
        assert len(one) == len(other) == 4  # |v|, |w|, phase v, phase w
        for a, b in zip(one, other):
            np.testing.assert_array_equal(a, b)
        assert single[0, 0].get_legend_handles_labels()[1] == ["nominal damping"]
    finally:
        plt.close("all")


@pytest.mark.parametrize("bad", [[], 3.0, "lee2002", [object()], None])
def test_what_is_not_a_response_is_a_usage_error_naming_responses(bad):
    with pytest.raises(UsageError, match=r"^responses = .*expected an UnbalanceResponse"):
        plot_unbalance_response(bad)
    plt.close("all")


def test_labels_must_match_the_responses(response):
    with pytest.raises(UsageError, match=r"^labels: 2 given for 1 responses"):
        plot_unbalance_response(response, labels=["a", "b"])
    plt.close("all")
