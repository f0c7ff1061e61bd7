"""The example plugin ``plugins/ritzedu-journal``: a short plain journal bearing.

The plugin's closed-form coefficients are checked against an independent
computation done here: the short-bearing Reynolds equation
d/dz (h^3 dp/dz) = 12 mu [(Omega/2) dh/dtheta + dh/dt] solved in z,
p = (6 mu / h^3) [(Omega/2) h_theta + h_t] (z^2 - L_b^2/4), with negative pressures
set to zero (pi film), integrated over the film by Gauss quadrature; the static
position under a load and the eight coefficients (by central differences of the
film force in displacement and velocity) follow from that force alone.

Then the distribution is installed with pip into a temporary folder and used from
a subprocess: ``ritzedu bearings`` lists it with its distribution, and a model
using it runs end to end.
"""

import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from numpy.polynomial.legendre import leggauss
from scipy.optimize import brentq

from ritzedu.errors import ModelError

PLUGIN = Path(__file__).resolve().parents[1] / "plugins" / "ritzedu-journal"


@pytest.fixture(scope="module")
def journal():
    sys.path.insert(0, str(PLUGIN))
    try:
        import ritzedu_journal

        yield ritzedu_journal
    finally:
        sys.path.remove(str(PLUGIN))


# -- the independent short-bearing film force (R = L_b = c = mu = 1 unless given) -------------------
def film_force(y, z, yd=0.0, zd=0.0, omega=1.0, mu=1.0, radius=1.0, length=1.0, clearance=1.0):
    """Force (F_y, F_z) of the pi film on a journal at (y, z) moving at (yd, zd).

    h = c - y cos(theta) - z sin(theta); the axially integrated pressure is
    P = -(mu L_b^3 / h^3) [(Omega/2) h_theta + h_t], kept where positive; F = -R Int P n dtheta.
    """
    a, b = -(omega / 2) * z - yd, (omega / 2) * y - zd  # (Omega/2) h_theta + h_t = a cos + b sin
    start = math.atan2(b, a) + math.pi / 2  # the half turn where that is negative (P > 0)
    t, w = leggauss(96)
    theta = start + math.pi * (t + 1) / 2
    w = w * math.pi / 2
    h = clearance - y * np.cos(theta) - z * np.sin(theta)
    P = -(mu * length**3 / h**3) * (a * np.cos(theta) + b * np.sin(theta))
    return -radius * np.array([np.sum(w * P * np.cos(theta)), np.sum(w * P * np.sin(theta))])


def film_coefficients(eps, phi=0.4, step=1e-6):
    """Load, attitude angle and (A, B) in the load frame from the film force by central differences."""
    x0 = eps * np.array([math.cos(phi), math.sin(phi)])
    f0 = film_force(*x0)
    load = float(np.hypot(*f0))
    u = -f0 / load  # the load on the journal balances the film force
    v = np.array([-u[1], u[0]])
    frame = np.column_stack([u, v])
    K, C = np.zeros((2, 2)), np.zeros((2, 2))
    for j in range(2):
        d = np.zeros(4)
        d[j] = step
        K[:, j] = -(film_force(*(np.r_[x0, 0, 0] + d)) - film_force(*(np.r_[x0, 0, 0] - d))) / (2 * step)
        d = np.zeros(4)
        d[2 + j] = step
        C[:, j] = -(film_force(*(np.r_[x0, 0, 0] + d)) - film_force(*(np.r_[x0, 0, 0] - d))) / (2 * step)
    attitude = math.atan2(u[0] * x0[1] - u[1] * x0[0], u @ x0)  # from the load line to the centre
    return load, attitude, frame.T @ K @ frame / load, frame.T @ C @ frame / load


ECCENTRICITIES = [0.1, 0.3, 0.5, 0.7, 0.9]


@pytest.mark.parametrize("eps", ECCENTRICITIES)
def test_coefficients_match_the_short_bearing_film(journal, eps):
    load, attitude, A_film, B_film = film_coefficients(eps)
    A, B = journal.load_frame_coefficients(eps)
    np.testing.assert_allclose(A, A_film, rtol=1e-6, atol=1e-6 * np.abs(A_film).max())
    np.testing.assert_allclose(B, B_film, rtol=1e-6, atol=1e-6 * np.abs(B_film).max())
    # S_s = mu Omega D L_b^3 / (8 W c^2) with D = 2 and everything else 1
    assert journal.sommerfeld_number(eps) == pytest.approx(2.0 / (8.0 * load), rel=1e-9)
    assert journal.attitude_angle(eps) == pytest.approx(attitude, rel=1e-9)
    assert journal.eccentricity_ratio(journal.sommerfeld_number(eps)) == pytest.approx(eps, rel=1e-10)
    # the cross-coupling that drives forward whirl: A_uv - A_vu > 0
    assert A[0, 1] - A[1, 0] > 0


def test_model_in_the_fixed_frame(journal):
    """At a speed, with a load at 30 degrees: equilibrium found here from the film force alone."""
    D, L_b, c, mu, W, angle, speed = 0.1, 0.03, 2e-4, 0.5, 40.0, 30.0, 7.0
    bearing = journal.ShortJournal(diameter=D, length=L_b, clearance=c, viscosity=mu, load=W, load_angle=angle)

    def load_at(eps):  # film load at eccentricity eps for this bearing (scaled film force)
        return film_coefficients(eps)[0] * mu * speed * (D / 2) * L_b**3 / c**2

    eps = brentq(lambda e: load_at(e) - W, 0.01, 0.99, xtol=1e-13)
    assert bearing.eccentricity(speed) == pytest.approx(eps, rel=1e-8)
    _, _, A, B = film_coefficients(eps)
    t = math.radians(angle)
    R = np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])
    K, C = bearing.coefficients(speed)
    np.testing.assert_allclose(K, (W / c) * R @ A @ R.T, rtol=1e-6, atol=1e-6 * np.abs(K).max())
    np.testing.assert_allclose(C, (W / (c * speed)) * R @ B @ R.T, rtol=1e-6, atol=1e-6 * np.abs(C).max())


def test_coefficients_are_held_below_the_hold_speed(journal):
    bearing = journal.ShortJournal(diameter=0.1, length=0.03, clearance=2e-4, viscosity=0.5, load=40.0)
    assert bearing.eccentricity(bearing.hold_speed) == pytest.approx(0.9, rel=1e-9)
    K0, C0 = bearing.coefficients(0.0)
    K1, C1 = bearing.coefficients(bearing.hold_speed)
    np.testing.assert_array_equal(K0, K1)
    np.testing.assert_array_equal(C0, C1)
    assert bearing.eccentricity(10 * bearing.hold_speed) < 0.9


@pytest.mark.parametrize("params, message", [
    ({"clearance": 0.06}, "clearance = 0.06: must be smaller than the radius"),
    ({"viscosity": 0.0}, "viscosity = 0.0: must be positive"),
    ({"load": float("nan")}, "load = nan: must be a finite"),
    ({"max_eccentricity": 1.0}, "max_eccentricity = 1.0: must be <= 0.99"),
    ({"gap": 1.0}, "unknown parameter 'gap'"),
    # issue 20 item 8: each value in range, their combination beyond double precision (was ZeroDivisionError)
    ({"clearance": 1e-200}, "Sommerfeld number per unit speed .* is inf, beyond double precision"),
    ({"viscosity": 1e-20, "load": 1e20, "clearance": 1e-150}, "damping scale .* is inf, beyond double precision"),
])
def test_bad_input(journal, params, message):
    base = {"diameter": 0.1, "length": 0.03, "clearance": 2e-4, "viscosity": 0.5, "load": 40.0}
    with pytest.raises(ModelError, match=message):
        journal.ShortJournal(label="bearing 'front'", **{**base, **params})


def test_short_journal_passes_the_bearing_model_contract(journal):
    from ritzedu.testing import check_bearing_model

    check_bearing_model(journal.ShortJournal, {"diameter": 0.1, "length": 0.04, "clearance": 1e-4,
                                               "viscosity": 1.0, "load": 1.0, "load_angle": 30.0})


# -- installed with pip, used from a subprocess ----------------------------------------------------------
SI_MODEL = """name = "journal-rotor"
units = "SI"
[shaft]
length = 0.6
diameter = 0.05
youngs_modulus = 2.1e11
poisson_ratio = 0.3
density = 7800.0
[[disks]]
x = 0.3
mass = 10.0
polar_inertia = 0.05
transverse_inertia = 0.025
""" + "".join(f"""[[bearings]]
x = {x}
model = "short-journal"
diameter = 0.05
length = 0.02
clearance = 5e-5
viscosity = 0.02
load = 94.0
load_angle = 180.0
""" for x in (0.0, 0.6))


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    target = tmp_path_factory.mktemp("site")
    source = tmp_path_factory.mktemp("src") / "ritzedu-journal"  # build a copy: leave the tree clean
    shutil.copytree(PLUGIN, source, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    proc = subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-build-isolation",
                           "--target", str(target), str(source)], capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.fail(f"pip could not install the plugin (needs setuptools and wheel):\n{proc.stderr[-2000:]}")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(target)] + [p for p in [env.get("PYTHONPATH")] if p])
    env.setdefault("OPENBLAS_NUM_THREADS", "1")  # small matrices: threads only contend
    return env


def _ritzedu(env, *args):
    proc = subprocess.run([sys.executable, "-m", "ritzedu", *args], capture_output=True, text=True, env=env,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def test_installed_plugin_is_listed_with_its_distribution(installed):
    rows = {r["name"]: r for r in json.loads(_ritzedu(installed, "bearings", "--json"))}
    row = rows["short-journal"]
    assert row["status"] == "ok"
    assert row["distribution"].replace("_", "-").lower() == "ritzedu-journal"
    assert row["target"] == "ritzedu_journal:ShortJournal"
    units = {p["name"]: p["unit (SI)"] for p in row["parameters"]}
    assert units["clearance"] == "m" and units["viscosity"] == "Pa s" and units["load"] == "N"
    assert rows["linear"]["distribution"] == "ritzedu"


def test_installed_plugin_runs_end_to_end(installed, tmp_path):
    model = tmp_path / "journal.toml"
    model.write_text(SI_MODEL)
    out = json.loads(_ritzedu(installed, "stability", str(model), "--terms", "6", "--max-speed", "12", "--json"))
    assert out["whirl"] == "forward" and out["onset_speed"] > 0
    # oil whirl: the short-bearing rotor goes unstable whirling forward at close to half the spin speed
    assert 0.45 < out["whirl_frequency_ratio"] < 0.55
    crit = json.loads(_ritzedu(installed, "critical", str(model), "--terms", "6", "--max-speed", "12", "--json"))
    assert crit["critical_speeds"]


def test_plugin_own_contract_suite_passes(installed):
    proc = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(PLUGIN / "tests")],
                          capture_output=True, text=True, env=installed, cwd=PLUGIN.parent, timeout=300)
    assert proc.returncode == 0 and "passed" in proc.stdout, proc.stdout + proc.stderr
