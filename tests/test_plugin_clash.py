"""Name clashes between real installed distributions, used from another process.

Two distributions are written into a temporary folder (a module and a
``.dist-info`` each, as pip leaves them) and put on the PYTHONPATH of a
subprocess running ``ritzedu``:

* ``magnetics-real`` registers ``pd-magnetic``, a PD magnetic bearing with
  stiffness kp - ks and damping kd; it also registers ``linear`` (ritzedu's own
  name), a broken ``hydro-broken`` and the pinned family ``sines``;
* ``magnetics-cheap`` registers a ``pd-magnetic`` with zero stiffness and its own
  ``sines``.

Before, the zero-stiffness model won ``pd-magnetic`` by alphabetical order and the
run printed a rigid-body result with exit 0. Reference values come from ritzedu's
built-in ``isotropic`` bearing with k = kp - ks and c = kd (the same physics by
another route) and from the built-in Legendre family.
"""

import json

import pytest

from plugin_dists import environment, install, run

PD = '''
import numpy as np
from ritzedu.bearings import BearingModel, Parameter
from ritzedu.errors import ModelError


class PD(BearingModel):
    name = "pd-magnetic"
    description = "PD magnetic bearing: stiffness kp - ks, damping kd"
    parameters = (Parameter("kp", "proportional gain stiffness", "stiffness"),
                  Parameter("ks", "negative open-loop stiffness", "stiffness", default=0.0, minimum=0.0),
                  Parameter("kd", "derivative gain damping", "damping", default=0.0, minimum=0.0))

    @classmethod
    def validate(cls, params, label=None):
        out = super().validate(params, label)
        if out["kp"] <= out["ks"]:
            raise ModelError(f"{label}: kp = {out['kp']!r} vs ks = {out['ks']!r}: kp must exceed ks")
        return out

    def coefficients(self, speed):
        p = self.params
        return SCALE * (p["kp"] - p["ks"]) * np.eye(2), p["kd"] * np.eye(2)
'''

SINES = '''
import numpy as np
from ritzedu.bases import Basis, BasisFamily


class Sines(BasisFamily):
    name = "sines"
    description = "sin(j pi x) and cos((j - 1) pi x): pinned ends only"
    end_conditions = ("pinned",)

    def functions(self, n, field, left, right, rotor=None):
        j = np.arange(1, n + 1) * np.pi
        k = j - np.pi
        if field == "displacement":
            return Basis(n, lambda x: (np.sin(np.outer(x, j)), np.cos(np.outer(x, j)) * j), 2 * n + 4)
        return Basis(n, lambda x: (np.cos(np.outer(x, k)), -np.sin(np.outer(x, k)) * k), 2 * n + 4)
'''

SHAFT = """units = "SI"
[shaft]
length = 1.0
diameter = 0.04
youngs_modulus = 2.1e11
shear_modulus = 8.1e10
density = 7850.0
[[disks]]
x = 0.5
mass = 5.0
polar_inertia = 0.02
transverse_inertia = 0.01
"""


def bearings(body):
    return "".join(f"[[bearings]]\nx = {x}\n{body}\n" for x in (0.0, 1.0))


def pd_model(model):
    return SHAFT + bearings(f'model = "{model}"\nkp = 2.0e6\nks = 1.0e6\nkd = 100.0')


@pytest.fixture(scope="module")
def env(tmp_path_factory):
    site = tmp_path_factory.mktemp("site")
    install(site, "magnetics-real",
            {"ritzedu.bearings": {"pd-magnetic": "mag_real:PD", "linear": "mag_real:PD",
                                  "hydro-broken": "mag_broken:PD"},
             "ritzedu.bases": {"sines": "sines_real:Sines"}},
            {"mag_real": PD.replace("SCALE", "1.0"), "sines_real": SINES,
             "mag_broken": "raise ImportError('the vendor library libmag is not installed')\n"})
    install(site, "magnetics-cheap",
            {"ritzedu.bearings": {"pd-magnetic": "mag_cheap:PD"}, "ritzedu.bases": {"sines": "sines_cheap:Sines"}},
            {"mag_cheap": PD.replace("SCALE", "0.0"), "sines_cheap": SINES})
    return environment(site)


def ritzedu(env, tmp_path, *args, model=None):
    if model is not None:
        (tmp_path / "m.toml").write_text(model)
    return run(env, "-m", "ritzedu", *args, cwd=tmp_path)


def one_line(stderr):
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    return lines[0]


def test_an_ambiguous_bearing_name_is_an_error_naming_both_distributions_and_the_fix(env, tmp_path):
    code, out, err = ritzedu(env, tmp_path, "critical", "m.toml", "--terms", "6", model=pd_model("pd-magnetic"))
    assert code == 2 and out == ""
    line = one_line(err)
    assert line.startswith("ritzedu: error: m.toml: bearings[0].model = 'pd-magnetic': ")
    assert "'magnetics-cheap' (mag_cheap:PD)" in line and "'magnetics-real' (mag_real:PD)" in line
    assert "'magnetics-cheap:pd-magnetic' or 'magnetics-real:pd-magnetic'" in line
    assert 'model = "DISTRIBUTION:NAME"' in line


def test_a_qualified_bearing_name_picks_one_distribution(env, tmp_path):
    code, out, err = ritzedu(env, tmp_path, "critical", "m.toml", "--terms", "6", "--json",
                             model=pd_model("magnetics-real:pd-magnetic"))
    assert code == 0 and err == "", err
    real = [c["speed"] for c in json.loads(out)["critical_speeds"]]
    code, out, _ = ritzedu(env, tmp_path, "critical", "m.toml", "--terms", "6", "--json",
                           model=SHAFT + bearings('model = "isotropic"\nk = 1.0e6\nc = 100.0'))
    reference = [c["speed"] for c in json.loads(out)["critical_speeds"]]
    assert code == 0 and len(real) == len(reference) >= 4
    assert real == pytest.approx(reference, rel=1e-10)  # kp - ks = 1e6 N/m, kd = 100 N s/m
    code, out, err = ritzedu(env, tmp_path, "critical", "m.toml", "--terms", "6", "--json",
                             model=pd_model("Magnetics_Cheap:PD-Magnetic"))  # spelt as pip compares names
    assert code == 0, err
    assert [c["speed"] for c in json.loads(out)["critical_speeds"]] != pytest.approx(reference, rel=1e-3)


def test_si_errors_of_a_plugin_show_the_values_written(env, tmp_path):
    model = SHAFT + bearings('model = "magnetics-real:pd-magnetic"\nkp = 1.0e6\nks = 2.0e6')
    code, _, err = ritzedu(env, tmp_path, "critical", "m.toml", model=model)
    assert code == 2
    assert one_line(err) == ("ritzedu: error: m.toml: bearings[0] (model 'magnetics-real:pd-magnetic'): "
                             "kp = 1000000.0 vs ks = 2000000.0: kp must exceed ks")


def test_ritzedus_own_name_wins_with_one_warning_line_only_when_used(env, tmp_path):
    code, out, err = ritzedu(env, tmp_path, "critical", "lee2002", "--terms", "6", "--json")  # lee2002 uses linear
    assert code == 0
    assert one_line(err) == ("ritzedu: warning: bearing model 'linear' is also registered by 'magnetics-real' "
                             "(mag_real:PD); using ritzedu's own (write 'magnetics-real:linear' for the other)")
    code, reference, _ = run({k: v for k, v in env.items() if k != "PYTHONPATH"},
                             "-m", "ritzedu", "critical", "lee2002", "--terms", "6", "--json")
    assert json.loads(out) == json.loads(reference)  # the built-in, untouched
    code, _, err = ritzedu(env, tmp_path, "critical", "crosscoupled", "--terms", "6")  # tabulated only
    assert code == 0 and err == ""


def test_bases_qualify_the_same_way_from_the_cli_and_the_api(env, tmp_path):
    pinned = SHAFT + '[supports]\nleft = "pinned"\nright = "pinned"\n'
    code, _, err = ritzedu(env, tmp_path, "modal", "m.toml", "--speed", "0", "--basis", "sines", model=pinned)
    assert code == 2
    line = one_line(err)
    assert "'magnetics-cheap:sines' or 'magnetics-real:sines'" in line and "--basis DISTRIBUTION:NAME" in line
    script = """
import json, ritzedu as rz
rotor = rz.load("m.toml")
out = {}
for basis in ("magnetics-real:sines", "legendre"):
    system = rz.assemble(rotor, basis, 14)
    out[basis] = [float(f) for f in rz.modal(system, 0.0).frequencies[:4]]
print(json.dumps(out))
"""
    code, out, err = run(env, "-c", script, cwd=tmp_path)
    assert code == 0, err
    freqs = json.loads(out.strip().splitlines()[-1])
    # two complete sets on pinned-pinned ends converge to the same lowest frequencies (0.03 % apart at N = 14)
    assert freqs["magnetics-real:sines"] == pytest.approx(freqs["legendre"], rel=1e-3)
    code, out, err = ritzedu(env, tmp_path, "modal", "m.toml", "--speed", "0", "--basis", "magnetics-cheap:sines",
                             "--terms", "6")
    assert code == 0 and err == "" and "sines" in out


def test_listing_shows_qualified_names_and_broken_plugins_once_apart(env, tmp_path):
    code, out, err = ritzedu(env, tmp_path, "bearings")
    assert code == 0 and err == ""
    table, _, failed = out.partition("failed to load")
    assert "magnetics-cheap:pd-magnetic" in table and "magnetics-real:pd-magnetic" in table
    assert "magnetics-real:linear" in table and "hydro-broken" not in table  # not offered as usable
    assert out.count("failed to load") == 1 and out.count("hydro-broken") == 1
    assert "hydro-broken (distribution 'magnetics-real', mag_broken:PD): ImportError: the vendor library" in failed
    rows = {r["name"]: r for r in json.loads(ritzedu(env, tmp_path, "bearings", "--json")[1])}
    assert rows["hydro-broken"]["status"] == "failed" and "failed to load" not in rows["hydro-broken"]["error"]
    assert rows["linear"]["distribution"] == "ritzedu" and rows["magnetics-real:pd-magnetic"]["status"] == "ok"


def test_an_unknown_model_names_the_file_the_bearing_and_a_missing_plugin(env, tmp_path):
    code, _, err = ritzedu(env, tmp_path, "critical", "m.toml", model=SHAFT + bearings('model = "hydro"\nk = 1e6'))
    assert code == 2
    line = one_line(err)
    assert line.startswith("ritzedu: error: m.toml: bearings[0].model = 'hydro': unknown bearing model 'hydro'")
    available = line.split("available: ")[1].split(";")[0]
    assert "isotropic" in available and "magnetics-real:pd-magnetic" in available
    assert "hydro-broken" not in available
    assert "failed to load: hydro-broken (magnetics-real)" in line and "may not be installed" in line
    code, _, err = ritzedu(env, tmp_path, "critical", "m.toml", model=SHAFT + bearings('model = "hydro-broken"'))
    assert code == 2 and one_line(err).count("failed to load") == 1
