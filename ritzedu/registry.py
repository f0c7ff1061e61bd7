"""Entry-point registries for basis families and bearing models.

Plugins are found in two entry-point groups (``importlib.metadata``):

* ``ritzedu.bases`` -- basis families, subclasses of :class:`ritzedu.bases.BasisFamily`;
* ``ritzedu.bearings`` -- bearing models, subclasses of :class:`ritzedu.bearings.BearingModel`.

ritzedu registers its own built-ins the same way, in its ``pyproject.toml``.
Discovery is cached and lazy: entry points are listed once (``refresh()`` lists
them again) and a plugin is imported only when it is asked for.

Rules (after xarray's backend plugins, with its pitfalls avoided):

* a name registered by several distributions is resolved the same way every
  run: ritzedu's own entry wins, otherwise the distribution whose name sorts
  first; a :class:`PluginWarning` names both distributions;
* a plugin that fails to import, or breaks the contract (wrong base class, a
  smoke call that fails), is skipped with a warning naming the entry point, its
  distribution and the error when everything is listed (``load_all``); asking
  for it by name raises that error as a :class:`~ritzedu.errors.RegistryError`;
* an unknown name raises a :class:`~ritzedu.errors.RegistryError` listing the
  available names.
"""

from __future__ import annotations

import importlib
import warnings
from dataclasses import dataclass
from importlib import metadata

from .errors import RegistryError

__all__ = ["PluginWarning", "Entry", "Registry", "bases", "bearings", "refresh"]

OWN_DISTRIBUTION = "ritzedu"


class PluginWarning(UserWarning):
    """A plugin was skipped or a name clash was resolved."""


@dataclass(frozen=True)
class Entry:
    """One registered plugin: its name, ``module:attr`` target and distribution."""

    name: str
    value: str
    distribution: str

    def load(self):
        module_name, _, attr = self.value.partition(":")
        obj = importlib.import_module(module_name)
        for part in filter(None, attr.split(".")):
            obj = getattr(obj, part)
        return obj


def _distribution_name(ep) -> str:
    dist = getattr(ep, "dist", None)
    name = getattr(dist, "name", None) if dist is not None else None
    return name or "<unknown distribution>"


def _canonical(name: str) -> str:
    return name.lower().replace("_", "-")


class Registry:
    """A lazily discovered, cached set of plugins of one entry-point group.

    Parameters
    ----------
    group : str
        Entry-point group name, e.g. ``"ritzedu.bases"``.
    kind : str
        Human name used in messages ("basis family", "bearing model").
    base : str
        ``"module:Class"`` of the abstract base every plugin must subclass
        (imported only when a plugin is loaded).
    builtins : dict
        ``name -> "module:attr"`` used only when the ritzedu distribution itself
        registers nothing (running from an uninstalled source tree).
    """

    def __init__(self, group: str, kind: str, base: str, builtins: dict[str, str]):
        self.group = group
        self.kind = kind
        self._base = base
        self._builtins = dict(builtins)
        self._entries: dict[str, Entry] | None = None
        self._loaded: dict[str, object] = {}
        self._errors: dict[str, Exception] = {}
        self.clashes: list[tuple[str, Entry, Entry]] = []

    # discovery ---------------------------------------------------------------
    def refresh(self) -> None:
        """Forget the cache: entry points are listed again on next use."""
        self._entries = None
        self._loaded.clear()
        self._errors.clear()
        self.clashes = []

    def _discover(self) -> dict[str, Entry]:
        if self._entries is not None:
            return self._entries
        found: dict[str, list[Entry]] = {}
        for ep in metadata.entry_points(group=self.group):
            entry = Entry(_canonical(ep.name), ep.value, _distribution_name(ep))
            bucket = found.setdefault(entry.name, [])
            if entry not in bucket:  # editable installs can list an entry twice
                bucket.append(entry)
        if not any(e.distribution == OWN_DISTRIBUTION for b in found.values() for e in b):
            for name, value in self._builtins.items():
                found.setdefault(name, []).insert(0, Entry(name, value, OWN_DISTRIBUTION))
        entries = {}
        for name in sorted(found):
            ranked = sorted(
                found[name],
                key=lambda e: (e.distribution != OWN_DISTRIBUTION, e.distribution.lower(), e.value),
            )
            entries[name] = ranked[0]
            for loser in ranked[1:]:
                self.clashes.append((name, ranked[0], loser))
                warnings.warn(
                    f"{self.kind} {name!r} is registered by both {ranked[0].distribution!r} "
                    f"({ranked[0].value}) and {loser.distribution!r} ({loser.value}); "
                    f"using the one from {ranked[0].distribution!r}",
                    PluginWarning,
                    stacklevel=3,
                )
        self._entries = entries
        return entries

    # access --------------------------------------------------------------------
    def names(self) -> list[str]:
        """Registered names, sorted (nothing is imported)."""
        return list(self._discover())

    def entry(self, name: str) -> Entry:
        entries = self._discover()
        key = _canonical(str(name))
        if key not in entries:
            available = ", ".join(entries) or "none"
            raise RegistryError(f"unknown {self.kind} {name!r}; available: {available}")
        return entries[key]

    def get(self, name: str):
        """The plugin class registered as ``name``, imported and checked on first use."""
        entry = self.entry(name)
        if entry.name in self._loaded:
            return self._loaded[entry.name]
        if entry.name in self._errors:
            raise self._errors[entry.name]
        try:
            obj = entry.load()
            self._check(entry, obj)
        except Exception as exc:  # a broken plugin must not break the host
            err = RegistryError(
                f"{self.kind} {entry.name!r} ({entry.value}) from distribution "
                f"{entry.distribution!r} failed to load: {type(exc).__name__}: {exc}"
            )
            err.__cause__ = exc
            self._errors[entry.name] = err
            raise err from exc
        self._loaded[entry.name] = obj
        return obj

    def load_all(self) -> dict[str, object]:
        """Every plugin that loads; broken ones are skipped with a :class:`PluginWarning`."""
        out = {}
        for name in self.names():
            try:
                out[name] = self.get(name)
            except RegistryError as exc:
                warnings.warn(f"skipping {exc}", PluginWarning, stacklevel=2)
        return out

    def _check(self, entry: Entry, obj) -> None:
        module_name, _, cls_name = self._base.partition(":")
        base = getattr(importlib.import_module(module_name), cls_name)
        if not (isinstance(obj, type) and issubclass(obj, base)):
            raise TypeError(f"{entry.value} is not a subclass of {base.__module__}.{base.__qualname__}")
        check = getattr(obj, "check_contract", None)
        if check is not None:
            check()


bases = Registry(
    "ritzedu.bases",
    "basis family",
    "ritzedu.bases.base:BasisFamily",
    {
        "free-free-eb": "ritzedu.bases.free_free_eb:FreeFreeEB",
        "legendre": "ritzedu.bases.legendre:Legendre",
        "eb-modes": "ritzedu.bases.eb_modes:EBModes",
        "timoshenko": "ritzedu.bases.timoshenko:Timoshenko",
        "piecewise-legendre": "ritzedu.bases.piecewise_legendre:PiecewiseLegendre",
    },
)

bearings = Registry(
    "ritzedu.bearings",
    "bearing model",
    "ritzedu.bearings.base:BearingModel",
    {
        "linear": "ritzedu.bearings.linear:Linear",
        "isotropic": "ritzedu.bearings.linear:Isotropic",
        "tabulated": "ritzedu.bearings.tabulated:Tabulated",
    },
)


def refresh() -> None:
    """Re-list the entry points of both registries (after installing a plugin)."""
    bases.refresh()
    bearings.refresh()
