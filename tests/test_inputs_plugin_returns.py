"""Whatever a bearing plugin raises or returns, the analyses get a real, finite (2, 2) array or an
error naming the bearing and the plugin (issue 22, 4): never a raw KeyError, never a 3x3 array
truncated to 2x2, a complex value with its imaginary part dropped, or a scalar broadcast.

Each broken plugin passes the load-time smoke test (speeds 0.5 and 1) and misbehaves above it.
"""

import numpy as np
import pytest

import ritzedu as rz
from ritzedu import registry
from ritzedu.bearings import BearingModel, Parameter
from ritzedu.cli import main
from ritzedu.errors import AnalysisError

GOOD = (np.diag([400.0, 650.0]), np.zeros((2, 2)))


def broken(name, bad):
    """A bearing model that is ``linear``-like below speed 1.5 and returns ``bad(speed)`` above."""
    def coefficients(self, speed):
        return GOOD if speed < 1.5 else bad(speed)
    return type(name.title().replace("-", ""), (BearingModel,), {
        "name": name, "description": "broken on purpose", "parameters": (Parameter("k", "stiffness", "stiffness",
                                                                                    default=1.0, minimum=0.0),),
        "speed_dependent": True, "coefficients": coefficients, "__module__": "brokenplugin"})


def raise_key_error(speed):
    raise KeyError("kyy")


BROKEN = [
    ("raises-keyerror", raise_key_error, "raised KeyError: 'kyy'"),
    ("returns-three", lambda s: (*GOOD, 0.0), "expected a pair (K, C)"),
    ("returns-complex", lambda s: (GOOD[0] + 1j, GOOD[1]), "complex values"),
    ("returns-scalar", lambda s: (400.0, 0.0), "returned a float; expected a real (2, 2) array"),
    ("returns-1d", lambda s: (np.array([400.0, 650.0]), GOOD[1]), "shape (2,)"),
    ("returns-3x3", lambda s: (np.eye(3) * 400.0, np.zeros((3, 3))), "shape (3, 3)"),
    ("returns-nan", lambda s: (GOOD[0] * np.nan, GOOD[1]), "non-finite"),
    ("returns-text", lambda s: ("400", GOOD[1]), "returned a str"),
    ("returns-ragged", lambda s: ([[1.0, 2.0], [3.0]], GOOD[1]), "expected a real (2, 2) array"),
]


def rotor_with(name):
    lee = rz.load("lee2002")
    return lee.replace(bearings=(rz.Bearing(0.0, name, {"k": 1.0}), lee.bearings[1]))


@pytest.mark.parametrize("name, bad, named", BROKEN, ids=[b[0] for b in BROKEN])
def test_a_broken_plugin_return_is_an_error_naming_the_bearing_and_the_plugin(name, bad, named):
    with registry.registered("bearings", name, broken(name, bad)):
        system = rz.assemble(rotor_with(name), "free-free-eb", 6)
        rz.modal(system, 1.0)  # below 1.5 it is a good bearing
        with pytest.raises(AnalysisError) as info:
            rz.modal(system, 2.0)
    text = str(info.value)
    assert named in text and "at speed 2" in text, text
    assert "bearings[0]" in text and "[plugin brokenplugin:" in text, text


@pytest.mark.parametrize("name, bad, named", BROKEN[:3], ids=[b[0] for b in BROKEN[:3]])
def test_the_command_line_shows_a_broken_plugin_as_one_error_line(capsys, tmp_path, name, bad, named):
    path = tmp_path / "m.toml"
    path.write_text('[shaft]\nkappa_prime = 2738.0\nradius = 0.02499\n[[disks]]\nx = 1.0\nmass_ratio = 0.4775\n'
                    f'[[bearings]]\nx = 0.0\nmodel = "{name}"\nk = 1.0\n'
                    '[[bearings]]\nx = 0.5\nmodel = "linear"\nkyy = 407.4\nkzz = 651.9\n')
    with registry.registered("bearings", name, broken(name, bad)):
        code = main(["modal", str(path), "--speed", "2", "--terms", "6"])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("ritzedu: error: ") and len(err.splitlines()) == 1, err
    assert named in err


def test_a_mass_of_the_wrong_shape_is_refused_not_truncated():
    class Heavy(BearingModel):
        name, description, has_mass = "heavy-3x3", "mass 3x3 at rest", True
        parameters = (Parameter("k", "stiffness", "stiffness", default=1.0, minimum=0.0),)
        __module__ = "brokenplugin"

        def coefficients(self, speed):
            return GOOD

        def mass(self, speed):
            return np.eye(2) * 0.01

        def constant_mass(self):
            return np.eye(3) * 0.01

    with registry.registered("bearings", "heavy-3x3", Heavy):
        with pytest.raises(AnalysisError, match=r"constant_mass returned a ndarray of shape \(3, 3\)"):
            rz.assemble(rotor_with("heavy-3x3"), "free-free-eb", 6)


def test_a_constructor_that_raises_is_named():
    class Picky(BearingModel):
        name, description = "picky", "refuses k > 5 with a KeyError"
        parameters = (Parameter("k", "stiffness", "stiffness", default=1.0, minimum=0.0),)
        __module__ = "brokenplugin"

        def __init__(self, label=None, **params):
            super().__init__(label, **params)
            if self.params["k"] > 5:
                raise KeyError("k too big")

        def coefficients(self, speed):
            return GOOD

    with registry.registered("bearings", "picky", Picky):
        lee = rz.load("lee2002")
        rotor = lee.replace(bearings=(rz.Bearing(0.0, "picky", {"k": 10.0}), lee.bearings[1]))
        with pytest.raises(AnalysisError, match=r"bearings\[0\].*\[plugin brokenplugin:.*failed to construct: KeyError"):
            rz.assemble(rotor, "free-free-eb", 6)


def test_a_checked_built_in_is_unchanged_and_pickles():
    import pickle

    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 6)
    model = system.bearing_models[0]
    K, C = model.coefficients(1.0)
    assert K.shape == (2, 2) and K[0, 0] == 407.4 and model.params["kyy"] == 407.4
    again = pickle.loads(pickle.dumps(model))
    assert np.array_equal(again.coefficients(1.0)[0], K) and "plugin" not in again.who
