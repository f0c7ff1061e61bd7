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
    with pytest.raises(RegistryError, match="unknown basis family 'chebychev'; available: .*free-free-eb"):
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
