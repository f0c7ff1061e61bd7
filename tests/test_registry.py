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
        reg = registry.Registry("ritzedu.test", "basis family", "ritzedu.bases.base:BasisFamily", {})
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


def test_name_clashes_resolve_the_same_way_every_run(fake_registry):
    eps = [
        _fake("cheb", "zeta_pkg:Cheb", "zeta-dist"),
        _fake("cheb", "alpha_pkg:Cheb", "alpha-dist"),
        _fake("legendre", "other:Legendre", "other-dist"),
        _fake("legendre", "ritzedu.bases.legendre:Legendre", "ritzedu"),
    ]
    for order in (eps, eps[::-1]):
        reg = fake_registry(order)
        with pytest.warns(registry.PluginWarning, match="registered by both") as caught:
            assert reg.entry("cheb").distribution == "alpha-dist"
        assert reg.entry("legendre").distribution == "ritzedu"  # the package's own entry wins
        messages = " ".join(str(w.message) for w in caught)
        assert "zeta-dist" in messages and "other-dist" in messages
        assert len(reg.clashes) == 2


def test_refresh_lists_again(fake_registry, monkeypatch):
    reg = fake_registry([_fake("legendre", "ritzedu.bases.legendre:Legendre", "ritzedu")])
    assert reg.names() == ["legendre"]
    monkeypatch.setattr(registry.metadata, "entry_points", lambda group: [])
    assert reg.names() == ["legendre"]  # cached
    reg.refresh()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert reg.names() == []  # no fallback built-ins in this test registry
