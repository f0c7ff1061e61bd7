"""Issue 10's analysis core: answers that stay right once damping and new code come in.

Reference values come from an independent route: a direct assembly at the smaller size
(for leading blocks), the definition of the damping ratio (for overdamped modes), the
JSON standard (no Infinity/NaN tokens).
"""

import json
from dataclasses import replace

import numpy as np
import pytest

import ritzedu as rz
from ritzedu.model import Bearing, Disk, Rotor, Shaft, Supports


def with_internal_damping(rotor, eta=0.002, c_e=0.0):
    return replace(rotor, shaft=replace(rotor.shaft, internal_damping=eta, external_damping=c_e))


@pytest.fixture(scope="module")
def lee_internal():
    """lee2002 with internal_damping = 0.002 in [shaft] (issue 10, items 1 and 2)."""
    return with_internal_damping(rz.load("lee2002"))


# -- item 1: leading blocks keep every matrix -------------------------------------------------------
def test_leading_blocks_of_an_internally_damped_rotor_equal_direct_assembly(lee_internal):
    """Issue 10 item 1: the N = 8 block of a legendre N = 12 assembly gives the direct N = 8
    critical speeds 26.881, 30.710, 33.836, 41.763 (before: 26.990, 30.660, 33.707, 41.633,
    K_circ1 dropped)."""
    big = rz.assemble(lee_internal, "legendre", 12)
    block = big.leading(8)
    direct = rz.assemble(lee_internal, "legendre", 8)
    for name in ("M", "K_shaft", "C_shaft", "G1", "K_circ1"):
        assert np.allclose(getattr(block, name), getattr(direct, name), rtol=1e-12, atol=1e-12), name
    speeds = rz.campbell(block, max_speed=50.0, count=101).critical_speeds().speeds
    expected = rz.campbell(direct, max_speed=50.0, count=101).critical_speeds().speeds
    assert np.allclose(speeds, expected, rtol=1e-8)
    top = speeds[speeds > 20]
    assert np.allclose(top, [26.881, 30.710, 33.836, 41.763], atol=6e-4)


# -- item 2: overdamped series modes are not critical speeds -----------------------------------------
def test_overdamped_modes_are_not_critical_speeds(lee_internal):
    """Issue 10 item 2: at N = 8 the rows 0.53, 1.00, 1.55 (damping ratio 0.99999) are high
    series modes made overdamped by the Kelvin-Voigt term: not critical speeds by default."""
    from ritzedu.analysis.critical import OVERDAMPED_RATIO

    system = rz.assemble(lee_internal, "legendre", 8)
    result = rz.campbell(system, max_speed=50.0, count=101)
    cs = result.critical_speeds()
    assert all(c.damping_ratio < OVERDAMPED_RATIO for c in cs)
    assert np.allclose(cs.speeds, [4.0356, 4.1800, 26.881, 30.710, 33.836, 41.763], atol=6e-4)
    every = result.critical_speeds(all_modes=True)
    heavy = [c for c in every if c.damping_ratio >= OVERDAMPED_RATIO]
    assert np.allclose([c.speed for c in heavy], [0.5312, 1.0006, 1.5522], atol=1e-3)
    assert len(every) == len(cs) + len(heavy)


def test_amplification_factor_is_one_over_twice_the_damping_ratio(lee_campbell):
    cs = lee_campbell.critical_speeds()
    for c in cs:
        assert c.amplification_source == "1/(2 zeta)"
        assert c.amplification_factor == pytest.approx(1.0 / (2.0 * c.damping_ratio))
    row = cs.to_dict()[0]
    assert row["amplification_factor"] == pytest.approx(cs[0].amplification_factor)
    assert row["amplification_source"] == "1/(2 zeta)"


# -- item 4: strict JSON ---------------------------------------------------------------------------------
def free_shaft():
    return Rotor(Shaft(2738.0, 0.02499), name="free")


def test_free_shaft_results_are_strict_json():
    """Issue 10 item 4: rigid-body log decrements are infinite; JSON has null for them."""
    system = rz.assemble(free_shaft(), "free-free-eb", 10)
    for result in (rz.campbell(system, max_speed=10.0, count=11), rz.modal(system, 1.0)):
        json.dumps(result.to_dict(), allow_nan=False)
