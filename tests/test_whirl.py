"""Whirl direction from the orbits along the whole shaft (theory: docs/theory/mode_functions.md)."""

import numpy as np
import pytest

from ritzedu.analysis.whirl import circular_components, classify, whirl_ratio


def test_pure_circles_and_a_line():
    # v = cos t, w = sin t turns from +Y to +Z: forward; V = 1, W = -i
    rf, rb = circular_components(1.0, -1j)
    assert abs(rf) == pytest.approx(1.0) and abs(rb) == pytest.approx(0.0)
    rf, rb = circular_components(1.0, 1j)  # w = -sin t: backward
    assert abs(rf) == pytest.approx(0.0) and abs(rb) == pytest.approx(1.0)
    w = np.ones(3)
    assert whirl_ratio(np.ones(3), -1j * np.ones(3), w) == pytest.approx(1.0)
    assert whirl_ratio(np.ones(3), 1j * np.ones(3), w) == pytest.approx(-1.0)
    assert whirl_ratio(np.ones(3), np.ones(3), w) == pytest.approx(0.0)  # a straight line
    assert classify(np.array([1.0, -1.0, 0.0])).tolist() == ["forward", "backward", "mixed"]


def test_a_sign_change_of_b_near_a_node_does_not_make_a_mode_mixed():
    x = np.linspace(0, 1, 201)
    weights = np.full(x.size, 1 / x.size)
    # a forward mode shape with a node at x = 0.6, plus a small backward part that survives at the node
    amplitude = np.sin(np.pi * x / 0.6 * 0.5) * (0.6 - x) / 0.6
    V = amplitude + 0.02
    W = -1j * amplitude + 0.02j
    rf, rb = circular_components(V, W)
    b = np.abs(rf) - np.abs(rb)
    assert np.any(b < 0) and np.any(b > 0)  # b changes sign near the node
    assert classify(whirl_ratio(V, W, weights)) == "forward"


def test_balanced_orbits_are_mixed():
    x = np.linspace(0, 1, 101)
    weights = np.full(x.size, 0.01)
    V = np.where(x < 0.5, 1.0, 1.0)
    W = np.where(x < 0.5, -1j, 1j)  # forward on one half, backward on the other
    assert classify(whirl_ratio(V, W, weights)) == "mixed"
