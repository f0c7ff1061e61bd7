"""Generalized-coordinate study (the paper's Section 6, Fig. 5).

The paper's statement (theory: docs/theory/example.md): at N = 10 on lee2002 with free-free
Euler-Bernoulli modes, the last generalized coordinates are about two orders of
magnitude below the first ones. With too few terms they are not.
"""

import json

import numpy as np
import pytest

from ritzedu.convergence.coordinates import FIELDS, coordinate_study, mode_coordinates
from ritzedu.errors import AnalysisError

GRID = dict(max_speed=45.0, count=46)


@pytest.fixture(scope="module")
def study():
    return coordinate_study("lee2002", "free-free-eb", 10, **GRID)


def test_six_critical_speeds_and_normalized_magnitudes(study):
    assert len(study.critical) == 6
    for f in FIELDS:
        m = study.magnitudes[f]
        assert m.shape == (6, 10)
        np.testing.assert_allclose(np.nanmax(m, axis=1), 1.0)  # |q_j| / max_j |q_j| per field
        assert np.all((m >= 0) & (m <= 1))


def test_last_coordinates_two_orders_below_the_first_at_n10(study):
    decades = study.orders_of_magnitude(last=2)  # worst field of each mode
    assert np.all(decades > 1.2)
    assert 1.5 < np.mean(decades) < 3.0


def test_with_too_few_terms_the_last_coordinates_are_not_small():
    few = coordinate_study("lee2002", "free-free-eb", 4, **GRID)
    assert np.nanmin(few.orders_of_magnitude(last=1)) < 1.0


def test_mode_normalization_compares_fields():
    from ritzedu import assemble, load

    system = assemble(load("lee2002"), "legendre", 4)
    q = np.zeros(system.n)
    q[system.slices["v"]] = [4.0, -2.0, 1.0, 0.0]
    q[system.slices["beta"]] = [0.0, 1.0, 0.0, 0.5]
    by_field = mode_coordinates(system, q, "field")
    by_mode = mode_coordinates(system, q, "mode")
    np.testing.assert_allclose(by_field["v"], [1.0, 0.5, 0.25, 0.0])
    np.testing.assert_allclose(by_field["beta"], [0.0, 1.0, 0.0, 0.5])
    np.testing.assert_allclose(by_mode["beta"], [0.0, 0.25, 0.0, 0.125])
    assert np.all(np.isnan(by_field["alpha"]))  # no motion in that field
    with pytest.raises(AnalysisError, match="normalize"):
        mode_coordinates(system, q, "largest")


def test_table_html_dict_and_plot(study, tmp_path):
    text = str(study)
    assert "q10" in text and "alpha" in text
    assert study._repr_html_().startswith("<table>")
    data = study.to_dict()
    assert len(data["critical_speeds"]) == 6 and len(data["critical_speeds"][0]["magnitudes"]["w"]) == 10
    json.dumps(data)
    import matplotlib

    matplotlib.use("Agg")
    axes = study.plot()
    assert len(axes) == 4 and axes[0].get_yscale() == "log" and len(axes[0].lines) == 6
    axes[0].figure.savefig(tmp_path / "fig5.png")
