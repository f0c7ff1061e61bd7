"""Stability (theory: docs/theory/state_space.md): onset speeds, stability maps, ``ritzedu stability``.

Reference values are closed forms computed here from their formulas:

* the rigid rotor on two bearings (stiffness k, damping c, cross-coupling
  k_yz = q, k_zy = -q) has, per unit mass m, the cylindrical-mode characteristic
  polynomial m lam^2 + 2 c lam + 2 (k - i q) = 0 for r = v + i w, so its forward
  mode goes unstable at q = c sqrt(2 k / m); the conical mode has
  I_T lam^2 + (c/2) lam + (k - i q)/2 = 0 (bearings at the ends, arm 1/2);
* with q = c Omega / 2 and no other dissipation, a forward whirl at omega = Omega / 2
  meets a purely elastic bearing force, so the onset is where a forward branch
  crosses the Omega/2 line (half-frequency whirl).

The test rotor is a uniform shaft on soft bearings (k = 0.01, far below the shaft's
first free-free bending frequency 22.4^2), so the shaft is rigid to about 1e-5.
"""

import json

import numpy as np
import pytest
from scipy.optimize import brentq

import ritzedu as rz
from ritzedu.analysis.stability import _max_real
from ritzedu.cli import main
from ritzedu.errors import ModelError
from ritzedu.model import Bearing, Rotor, Shaft

K, C = 0.01, 0.002
R = 1e-3


def rigid_rotor(q=0.0, bearing=None):
    params = bearing or {"kyy": K, "kzz": K, "kyz": q, "kzy": -q, "cyy": C, "czz": C}
    model = "linear" if bearing is None else "tabulated"
    return Rotor(Shaft(1e6, R), bearings=(Bearing(0.0, model, params), Bearing(1.0, model, params)),
                 name="rigid")


def q_threshold_closed_form():
    return C * np.sqrt(2 * K / 1.0)  # m = rho A L = 1 (dimensionless shaft mass)


def test_rigid_rotor_threshold_matches_closed_form():
    # the smallest q at which a mode grows, from the Ritz model, at speed 1
    def growth(q):
        return _max_real(rz.assemble(rigid_rotor(q), "free-free-eb", 6), 1.0, 1e-9)

    q_star = brentq(growth, 0.5 * q_threshold_closed_form(), 2 * q_threshold_closed_form(), xtol=1e-12)
    assert q_star == pytest.approx(q_threshold_closed_form(), rel=1e-4)


def _upper(z):
    return z if z.imag >= 0 else np.conj(z)


def test_rigid_rotor_eigenvalues_match_characteristic_polynomials():
    q = 1.5 * q_threshold_closed_form()
    result = rz.modal(rz.assemble(rigid_rotor(q), "free-free-eb", 6), 0.0)
    i_t = 1.0 / 12.0 + R**2 / 4.0
    cylindrical = np.roots([1.0, 2 * C, 2 * (K - 1j * q)])
    conical = np.roots([i_t, C / 2, (K - 1j * q) / 2])
    for root in np.concatenate([cylindrical, conical]):
        nearest = result.eigenvalues[np.argmin(np.abs(result.eigenvalues - _upper(root)))]
        assert nearest == pytest.approx(_upper(root), rel=2e-4)
    # the cylindrical root with Re > 0 is the forward one (Im > 0 in r = v + i w)
    unstable = cylindrical[np.argmax(cylindrical.real)]
    assert unstable.real > 0 and unstable.imag > 0
    k = np.argmin(np.abs(result.eigenvalues - unstable))
    assert result.whirl[k] == "forward"
    assert not result.stable


def test_onset_speed_of_speed_proportional_cross_coupling():
    # q(Omega) = a Omega from a two-row table extended linearly: onset at c sqrt(2k/m) / a
    a = 1e-4
    table = {"speeds": [0.0, 1.0], "kyy": [K, K], "kzz": [K, K], "kyz": [0.0, a], "kzy": [0.0, -a],
             "cyy": [C, C], "czz": [C, C], "outside": "linear"}
    result = rz.stability(rigid_rotor(bearing=table), max_speed=6.0, count=25, basis="free-free-eb", terms=6)
    expected = q_threshold_closed_form() / a
    assert result.onset_speed == pytest.approx(expected, rel=1e-4)
    assert result.whirl == "forward"
    assert result.frequency == pytest.approx(np.sqrt(2 * K), rel=1e-4)
    # the growth rate of the onset branch changes sign there, refined by brentq
    g = result.growth_rates[:, result.branch]
    assert g[result.speeds < expected - 0.3].max() < 0 < g[result.speeds > expected + 0.3].min()


def test_half_frequency_whirl_of_the_example():
    result = rz.stability("crosscoupled", max_speed=20.0, count=21, terms=8)
    assert result.whirl == "forward"
    assert result.frequency == pytest.approx(result.onset_speed / 2, rel=1e-8)
    d = result.to_dict()
    assert d["whirl_frequency_ratio"] == pytest.approx(0.5, rel=1e-8)
    assert d["onset_speed"] == result.onset_speed and d["branch"] == result.branch
    assert "onset" in str(result) and "<table" in result._repr_html_()


def test_stable_model_has_no_onset():
    result = rz.stability("lee2002", max_speed=20.0, count=41)
    assert result.stable and result.onset_speed is None and result.whirl is None
    assert result.to_dict()["crossings"] == []


def test_stability_map_over_cross_coupling():
    q0 = q_threshold_closed_form()
    values = np.array([0.5, 0.9, 1.1, 2.0]) * q0
    smap = rz.stability_map(rigid_rotor(), {"bearings[*].kyz": 1.0, "bearings[*].kzy": -1.0}, values,
                            speeds=np.linspace(0.0, 4.0, 5), basis="free-free-eb", terms=6)
    assert smap.max_real.shape == (4, 5)
    # below the threshold stable at every speed, above it unstable from the start
    assert smap.stable[:2].all() and not smap.stable[2:].any()
    assert np.isnan(smap.onset_speeds[:2]).all()
    assert np.all(smap.onset_speeds[2:] == 0.0)
    assert smap.onset_whirl[2:] == ["forward", "forward"]
    d = smap.to_dict()
    assert d["onset_speeds"][0] is None and d["onset_speeds"][3] == 0.0
    assert "stable" in smap.table() and "<table" in smap._repr_html_()


def test_stability_map_refines_onset_in_speed():
    # the crosscoupled example: the onset speed at each disk mass is where a forward branch
    # meets Omega/2; a heavier disk lowers omega_n, hence the onset
    smap = rz.stability_map("crosscoupled", "disks[0].mass_ratio", [0.5, 1.0], max_speed=20.0, count=21,
                            terms=8)
    assert smap.onset_speeds[1] < smap.onset_speeds[0]
    single = rz.stability("crosscoupled", max_speed=20.0, count=21, terms=8)
    assert smap.onset_speeds[1] == pytest.approx(single.onset_speed, rel=1e-6)


def test_plots_draw(tmp_path):
    pytest.importorskip("matplotlib")
    from ritzedu.plotting.figures import save_figure

    result = rz.stability("crosscoupled", max_speed=20.0, count=21, terms=6)
    save_figure(lambda ax: result.plot(ax=ax), tmp_path / "s.png")
    smap = rz.stability_map("crosscoupled", "shaft.external_damping", [0.0, 0.5], max_speed=20.0, count=11, terms=6)
    save_figure(lambda ax: smap.plot(ax=ax), tmp_path / "m.png")
    assert (tmp_path / "s.png").stat().st_size > 0 and (tmp_path / "m.png").stat().st_size > 0


@pytest.mark.parametrize("path, message", [
    ("bearings[5].kyz", "out of range"),
    ("bearings[0].kxy", "unknown parameter 'kxy'"),
    ("shaft.stiffness", "no field 'stiffness'"),
    ("rotor.kyz", "expected shaft.NAME"),
])
def test_stability_map_rejects_bad_parameter_paths(path, message):
    with pytest.raises(ModelError, match=message):
        rz.stability_map(rigid_rotor(), path, [1.0], speeds=[0.0, 1.0], terms=4)


def test_cli_stability_json(capsys):
    assert main(["stability", "crosscoupled", "--max-speed", "20", "--terms", "8", "--count", "41", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["whirl"] == "forward" and isinstance(out["branch"], int)
    assert out["onset_speed"] == pytest.approx(2 * out["frequency"], rel=1e-8)
    assert main(["stability", "lee2002", "--max-speed", "10", "--terms", "6", "--count", "21", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["onset_speed"] is None and out["branch"] is None and out["whirl"] is None


def test_cli_stability_table_and_errors(capsys):
    assert main(["stability", "crosscoupled", "--max-speed", "20", "--terms", "6", "--count", "21"]) == 0
    assert "forward whirl" in capsys.readouterr().out
    assert main(["stability", "crosscoupled", "--max-speed", "-1"]) == 2
    assert "error" in capsys.readouterr().err
