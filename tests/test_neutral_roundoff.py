"""Round-off is not reported as physics (issue 20, item 5).

A conservative rotor (no damping, no circulatory stiffness; gyroscopic coupling allowed) has exactly
imaginary eigenvalues (Thomson-Tait), so its log decrements are exactly zero: that is the reference
here, a closed-form fact, not a tolerance. On a damped rotor a real part within its round-off bound
(the solver's backward error times the eigenvalue's condition number) is neutral within round-off,
and one well above it is kept as computed.
"""

import json

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import ritzedu as rz
from ritzedu.analysis.eigen import conservative, log_decrement


def stiff_rotor(k=1e12, disks=None, speeds_bearing=(0.0, 1.0)):
    """The issue's example: lee2002's shaft and disk, isotropic k = 1e12 at both ends, no damping."""
    lee = rz.load("lee2002")
    bearings = tuple(rz.Bearing(x, "linear", {"kyy": k, "kzz": k}) for x in speeds_bearing)
    return rz.Rotor(lee.shaft, lee.disks if disks is None else disks, bearings, name="stiff")


def test_the_stiff_undamped_rotor_is_conservative_and_every_log_decrement_is_exactly_zero():
    system = rz.assemble(stiff_rotor(), "free-free-eb", 10)
    B, _ = system.eigen_matrix(10.0)
    raw = np.linalg.eigvals(B)
    assert np.abs(raw.real).max() > 0  # the solver's own real parts are round-off, not zero
    for speed in (0.0, 10.0, 40.0):
        assert conservative(system, speed)
        m = rz.modal(system, speed)
        assert m.conservative and m.stable
        assert np.all(m.eigenvalues.real == 0) and np.all(m.log_decrements == 0) and np.all(m.damping_ratios == 0)
        assert not np.any(np.signbit(m.log_decrements))  # no -0 in tables either
    table = str(rz.modal(system, 10.0))
    assert "every log decrement is exactly 0" in table


def test_critical_speeds_of_the_stiff_rotor_are_neutral_with_infinite_amplification(capsys):
    system = rz.assemble(stiff_rotor(), "free-free-eb", 10)
    crit = rz.find_critical_speeds(system, max_speed=50.0)
    assert len(crit) >= 2
    for c in crit:
        assert c.log_decrement == 0.0 and c.damping_ratio == 0.0 and c.neutral and c.roundoff == 0.0
        assert c.amplification_factor == float("inf")
    assert "exactly 0" in str(crit)
    stab = rz.stability(system, max_speed=50.0)
    assert stab.onset_speed is None and "stable up to speed 50" in str(stab)


def test_cli_critical_json_marks_neutral_modes(tmp_path, capsys):
    from ritzedu.cli import main

    path = tmp_path / "stiff.toml"
    path.write_text(_toml())
    assert main(["critical", str(path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    rows = data["critical_speeds"]
    assert rows and all(r["neutral"] is True and r["log_decrement"] == 0.0 for r in rows)


def _toml():
    """lee2002's model file with both bearings at the ends, k = 1e12 and no damping."""
    from pathlib import Path

    text = (Path(rz.__file__).parent / "model" / "examples" / "lee2002.toml").read_text()
    text = text.replace("x = 0.5\n", "x = 1.0\n").replace("407.4", "1e12").replace("651.9", "1e12")
    assert text.count("5.093") == 4
    return text.replace("5.093", "0.0")


# -- random rotors ------------------------------------------------------------------------------------
@st.composite
def rotors(draw, damped):
    radius = draw(st.floats(0.02, 0.06))
    kappa = 2 * (10 / 9) / (1.3 * radius ** 2)
    disks = tuple(rz.Disk(draw(st.floats(0.05, 0.95)), draw(st.floats(0.1, 2.0)), draw(st.floats(0.0, 0.3)),
                          draw(st.floats(0.0, 0.2))) for _ in range(draw(st.integers(1, 3))))
    xs = draw(st.lists(st.sampled_from([0.0, 0.25, 0.5, 0.75, 1.0]), min_size=2, max_size=3, unique=True))
    bearings = []
    for x in xs:
        if damped:  # anisotropic, cross-coupled, damped
            c = draw(st.floats(0.5, 10.0))
            params = {"kyy": draw(st.floats(50.0, 1e3)), "kzz": draw(st.floats(50.0, 1e3)),
                      "kyz": draw(st.floats(-30.0, 30.0)), "kzy": draw(st.floats(-30.0, 30.0)),
                      "cyy": c, "czz": c * draw(st.floats(0.5, 2.0))}
        else:  # stiff, anisotropic, symmetric coupling, no damping: conservative
            kyy, kzz = 10.0 ** draw(st.floats(2.0, 12.0)), 10.0 ** draw(st.floats(2.0, 12.0))
            kyz = draw(st.floats(-0.3, 0.3)) * min(kyy, kzz)
            params = {"kyy": kyy, "kzz": kzz, "kyz": kyz, "kzy": kyz}
        bearings.append(rz.Bearing(x, "linear", params))
    return rz.Rotor(rz.Shaft(kappa, radius), disks, tuple(bearings))


FAST = settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@FAST
@given(rotors(damped=False), st.sampled_from(["free-free-eb", "piecewise-legendre"]), st.floats(0.0, 80.0))
def test_random_conservative_rotors_have_no_unstable_mode(rotor, family, speed):
    """Gyroscopic, stiff (up to 1e12), anisotropic, any speed: no mode is unstable, every log decrement 0."""
    try:
        system = rz.assemble(rotor, family, 8)
        m = rz.modal(system, speed)
    except rz.errors.AnalysisError as exc:  # refused as untrustworthy (a stiffness that swamps the shaft)
        assert "cannot be trusted" in str(exc) or "round-off" in str(exc)
        return
    assert m.conservative and m.stable
    assert np.all(m.log_decrements == 0) and np.all(m.damping_ratios >= 0)


@FAST
@given(rotors(damped=True), st.sampled_from(["free-free-eb", "piecewise-legendre"]), st.floats(0.0, 40.0))
def test_random_damped_rotors_keep_real_parts_above_their_bound(rotor, family, speed):
    """Damped rotors are not conservative; a real part more than twice its bound is reported as
    computed (Eq. 29), and only real parts within the bound are shown as zero."""
    system = rz.assemble(rotor, family, 8)
    m = rz.modal(system, speed)
    assert not m.conservative
    lam = m.eigenvalues
    clear = np.abs(lam.real) > 2 * m.roundoff
    assert clear.sum() >= lam.size // 2  # the bound is not so loose that it hides the damping
    assert not np.any(m.neutral[clear])
    assert np.array_equal(m.log_decrements[clear], log_decrement(lam[clear]))
    assert np.all(m.log_decrements[m.neutral] == 0)
    assert np.all(m.roundoff > 0)
