"""Plugin registries: built-ins through entry points, lazy and cached, broken plugins skipped."""

import warnings
from importlib import metadata
from types import SimpleNamespace

import pytest

from ritzedu import registry
from ritzedu.errors import RegistryError


def test_builtins_are_registered_by_the_package_metadata():
    bases = {ep.name: ep.dist.name for ep in metadata.entry_points(group="ritzedu.bases")}
    bearings = {ep.name: ep.dist.name for ep in metadata.entry_points(group="ritzedu.bearings")}
    assert bases["free-free-eb"] == bases["legendre"] == "ritzedu"
    assert bearings["linear"] == bearings["isotropic"] == "ritzedu"


def test_lookup_is_cached_and_unknown_names_list_the_available():
    cls = registry.bases.get("free-free-eb")
    assert registry.bases.get("FREE_FREE_EB") is cls
    # with the Chebyshev plugin installed (environment.txt) the message also suggests 'chebyshev'
    with pytest.raises(RegistryError, match=r"unknown basis family 'chebychev'( \(did you mean 'chebyshev'\?\))?; "
                                            r"available: .*free-free-eb"):
        registry.bases.get("chebychev")


def _fake(name, value, dist):
    return SimpleNamespace(name=name, value=value, dist=SimpleNamespace(name=dist) if dist else None)


@pytest.fixture
def fake_registry(monkeypatch):
    def make(eps):
        reg = registry.Registry("ritzedu.test", "basis family", "ritzedu.bases.base:BasisFamily", {}, command="bases")
        monkeypatch.setattr(registry.metadata, "entry_points", lambda group: list(eps))
        return reg

    return make


def test_broken_plugin_is_skipped_with_a_warning_naming_it(fake_registry):
    reg = fake_registry([
        _fake("free-free-eb", "ritzedu.bases.free_free_eb:FreeFreeEB", "ritzedu"),
        _fake("broken", "no_such_module_xyz:Family", "broken-dist"),
        _fake("notabasis", "ritzedu.bearings.linear:Linear", "wrong-dist"),
    ])
    with pytest.warns(registry.PluginWarning) as caught:
        loaded = reg.load_all()
    assert list(loaded) == ["free-free-eb"]
    text = " ".join(str(w.message) for w in caught)
    assert "'broken'" in text and "broken-dist" in text and "No module named 'no_such_module_xyz'" in text
    assert "'notabasis'" in text and "wrong-dist" in text and "not a subclass" in text
    with pytest.raises(RegistryError, match="broken-dist"):
        reg.get("broken")


def test_a_third_party_clash_is_an_error_at_use_that_names_both_and_the_fix(fake_registry):
    eps = [
        _fake("cheb", "zeta_pkg:Cheb", "zeta-dist"),
        _fake("cheb", "alpha_pkg:Cheb", "alpha-dist"),
        _fake("legendre", "ritzedu.bases.legendre:Legendre", "ritzedu"),
    ]
    for order in (eps, eps[::-1]):  # the same answer whatever order the entry points come in
        reg = fake_registry(order)
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # listing neither raises nor warns
            assert reg.names() == ["alpha-dist:cheb", "zeta-dist:cheb", "legendre"]
        with pytest.raises(RegistryError) as err:
            reg.entry("cheb")
        text = str(err.value)
        assert "'alpha-dist' (alpha_pkg:Cheb)" in text and "'zeta-dist' (zeta_pkg:Cheb)" in text
        assert "'alpha-dist:cheb' or 'zeta-dist:cheb'" in text
        assert reg.entry("zeta-dist:cheb").value == "zeta_pkg:Cheb"
        assert reg.entry("Alpha_Dist:CHEB").value == "alpha_pkg:Cheb"  # compared like pip compares names
        with pytest.raises(RegistryError, match="not registered by distribution 'beta-dist'.*'alpha-dist'"):
            reg.entry("beta-dist:cheb")


def test_ritzedus_own_name_wins_with_one_warning_only_when_used(fake_registry):
    reg = fake_registry([_fake("legendre", "other:Legendre", "other-dist"),
                         _fake("legendre", "ritzedu.bases.legendre:Legendre", "ritzedu"),
                         _fake("free-free-eb", "ritzedu.bases.free_free_eb:FreeFreeEB", "ritzedu")])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert reg.names() == ["free-free-eb", "legendre", "other-dist:legendre"]
        assert reg.entry("free-free-eb").distribution == "ritzedu"  # no clash: no warning
    with pytest.warns(registry.PluginWarning) as caught:
        assert reg.entry("legendre").distribution == "ritzedu"
        assert reg.entry("legendre").distribution == "ritzedu"
    assert len(caught) == 1  # once, not at every lookup
    message = str(caught[0].message)
    assert "\n" not in message and "'other-dist' (other:Legendre)" in message and "'other-dist:legendre'" in message
    assert reg.entry("other-dist:legendre").value == "other:Legendre"


def test_unknown_names_list_only_usable_plugins_and_failures_once(fake_registry):
    reg = fake_registry([_fake("legendre", "ritzedu.bases.legendre:Legendre", "ritzedu"),
                         _fake("broken", "no_such_module_xyz:Family", "broken-dist")])
    with pytest.raises(RegistryError) as err:
        reg.get("hydro")
    text = str(err.value)
    assert "available: legendre;" in text  # the broken one is not offered as usable
    assert "failed to load: broken (broken-dist)" in text
    assert "may not be installed" in text and "`ritzedu bases`" in text
    with pytest.raises(RegistryError) as err:
        reg.get("broken")
    assert str(err.value).count("failed to load") == 1
    assert reg.usable() == ["legendre"]
    assert [(n, reason) for n, _, reason in reg.failures()] == [
        ("broken", "ModuleNotFoundError: No module named 'no_such_module_xyz'")]


def test_refresh_lists_again(fake_registry, monkeypatch):
    reg = fake_registry([_fake("legendre", "ritzedu.bases.legendre:Legendre", "ritzedu")])
    assert reg.names() == ["legendre"]
    monkeypatch.setattr(registry.metadata, "entry_points", lambda group: [])
    assert reg.names() == ["legendre"]  # cached
    reg.refresh()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert reg.names() == []  # no fallback built-ins in this test registry


# -- session registrations: ritzedu.registry.register ------------------------------------------------
import numpy as np  # noqa: E402

import ritzedu as rz  # noqa: E402
from ritzedu.bearings import BearingModel, Parameter  # noqa: E402


class Swirl(BearingModel):
    """Isotropic k, c plus a cross-coupling q = swirl * k (a model defined in a notebook)."""

    name = "swirl"
    description = "isotropic bearing with swirl cross-coupling"
    parameters = (Parameter("k", "stiffness", "stiffness", minimum=0.0),
                  Parameter("swirl", "cross-coupling ratio", default=0.0))

    def coefficients(self, speed):
        k, q = self.params["k"], self.params["swirl"] * self.params["k"]
        return np.array([[k, q], [-q, k]]), np.zeros((2, 2))


def test_a_session_registration_is_found_listed_and_used(capsys):
    with registry.registered("bearings", "swirl", Swirl) as cls:
        assert cls is Swirl and "swirl" in rz.bearings.available()
        bearing = rz.Bearing(0.0, "swirl", {"k": 100.0, "swirl": 0.25})
        K, _ = bearing.model_instance().coefficients(1.0)
        assert K.tolist() == [[100.0, 25.0], [-25.0, 100.0]]
        rotor = rz.loads('[shaft]\nkappa_prime = 1000.0\nradius = 0.02\n[[bearings]]\nx = 0.0\nmodel = "swirl"\nk = 1.0\n')
        assert rotor.bearings[0].params == {"k": 1.0, "swirl": 0.0}
        assert rz.cli.main(["bearings"]) == 0
        line = next(l for l in capsys.readouterr().out.splitlines() if l.strip().startswith("swirl"))
        assert "(session)" in line and "isotropic bearing with swirl cross-coupling" in line
    assert "swirl" not in rz.bearings.available()  # the block's end restores the registry
    with pytest.raises(RegistryError, match="unknown bearing model 'swirl'"):
        rz.bearings.get_model("swirl")


def test_registering_again_replaces_and_bearings_built_before_use_the_newest():
    class Stiffer(Swirl):
        def coefficients(self, speed):
            K, C = super().coefficients(speed)
            return 2.0 * K, C

    try:
        registry.register("bearings", "swirl", Swirl)
        bearing = rz.Bearing(0.0, "swirl", {"k": 100.0})
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # re-running a notebook cell is not worth a warning
            registry.register("bearings", "swirl", Stiffer)
        assert bearing.model_instance().coefficients(0.0)[0][0, 0] == 200.0
    finally:
        registry.unregister("bearings", "swirl")
    with pytest.raises(RegistryError, match="not registered in this session"):
        registry.unregister("bearings", "swirl")


def test_session_registrations_pass_the_entry_point_contract():
    class NotABearing:
        pass

    class Broken(Swirl):
        def coefficients(self, speed):
            return np.zeros(3), np.zeros((2, 2))

    with pytest.raises(RegistryError, match="cannot register bearing model 'x'.*not a subclass"):
        registry.register("bearings", "x", NotABearing)
    with pytest.raises(RegistryError, match=r"cannot register bearing model 'x'.*\(2, 2\)"):
        registry.register("bearings", "x", Broken)
    with pytest.raises(RegistryError, match="'linear' is one of ritzedu's own"):
        registry.register("bearings", "linear", Swirl)
    with pytest.raises(RegistryError, match="kind = 'bearing': expected 'bases'"):
        registry.register("bearing", "x", Swirl)
    with pytest.raises(RegistryError, match="without ':'"):
        registry.register("bearings", "mine:x", Swirl)
    assert "x" not in rz.bearings.available()


def test_a_session_family_is_used_by_assemble_and_the_decorator_form():
    from ritzedu.bases.legendre import Legendre

    @registry.register("bases", "my-legendre")
    class MyLegendre(Legendre):
        name = "my-legendre"

    try:
        rotor = rz.load("lee2002")
        mine, ref = rz.assemble(rotor, "my-legendre", 8), rz.assemble(rotor, "legendre", 8)
        assert np.array_equal(mine.M, ref.M) and "my-legendre" in rz.bases.available()
    finally:
        registry.unregister("bases", "my-legendre")


def test_a_session_name_shadowing_an_installed_plugin_warns_once_and_keeps_it_reachable(fake_registry):
    from ritzedu.bases.legendre import Legendre

    reg = fake_registry([_fake("cheb", "ritzedu.bases.legendre:Legendre", "cheb-dist")])
    with pytest.warns(registry.PluginWarning, match="'cheb' registered in this session shadows .*'cheb-dist:cheb'"):
        reg.register("cheb", Legendre)
    assert reg.entry("cheb").distribution == registry.SESSION
    assert reg.entry("cheb-dist:cheb").distribution == "cheb-dist"
    assert reg.names() == ["cheb", "cheb-dist:cheb"]
    reg.refresh()  # re-listing entry points keeps what the session registered
    assert reg.entry("cheb").distribution == registry.SESSION


def test_the_cli_prints_ritzedu_warnings_as_one_line(capsys, monkeypatch):
    from ritzedu.cli._warnings import one_line_warnings

    others = []
    with warnings.catch_warnings():
        warnings.simplefilter("always")
        monkeypatch.setattr(warnings, "showwarning", lambda message, category, *a, **k: others.append(category))
        with one_line_warnings():
            warnings.warn("bearing model 'x' is also registered by 'd'", registry.PluginWarning)
            warnings.warn("not ours", UserWarning)
    assert capsys.readouterr().err.splitlines() == ["ritzedu: warning: bearing model 'x' is also registered by 'd'"]
    assert others == [UserWarning]  # other packages' warnings keep their usual display
