"""Inputs that gave a silently wrong answer (issue 22, 2): each is now right, or refused.

Each test is one example of the issue, deterministic, and fails on the code before the fix.
"""

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.analysis.crossing import sign_brackets
from ritzedu.model.edit import with_parameter


# -- a critical speed exactly on a grid speed ------------------------------------------------------------
def test_a_critical_speed_on_a_grid_node_is_found():
    rotor = with_parameter(rz.load("lee2002"), "bearings[1].x", 0.5592884736056256)
    camp = rz.campbell(rotor, max_speed=70.48856882957108, count=301)
    gap = camp.frequencies - camp.speeds[:, None]
    assert np.any(gap == 0.0)  # the example: one branch crosses 1X exactly at a grid speed
    speeds = [c.speed for c in camp.critical_speeds()]
    assert any(abs(s - 46.99238) < 1e-4 for s in speeds), speeds


@pytest.mark.parametrize("values, brackets", [
    ([1.0, 0.0, -1.0], [(0, 2)]),          # a zero between opposite signs: a root on the node
    ([1.0, 0.0, 0.0, -1.0], [(0, 3)]),
    ([1.0, 0.0, 1.0], []),                 # touches the axis: no crossing
    ([1.0, -1.0, np.nan, -1.0, 1.0], [(0, 1), (3, 4)]),  # NaN never brackets
    ([1.0, 2.0, 0.0], []),                 # zeros at the ends (a mode without frequency at speed 0)
    ([0.0, -1.0, -2.0], []),
    ([0.0, 0.0, 0.0], []),
])
def test_sign_brackets_keep_exact_zeros(values, brackets):
    assert sign_brackets(values) == brackets
