"""The machinery behind :mod:`ritzedu.registry`: entries, discovery, resolution, session registrations.

See :mod:`ritzedu.registry` for the rules; this module holds the :class:`Registry`
class that both registries (basis families, bearing models) are instances of.
"""

from __future__ import annotations

import difflib
import importlib
import re
import warnings
from dataclasses import dataclass, field
from importlib import metadata

from .errors import RegistryError

__all__ = ["PluginWarning", "Entry", "Registry", "OWN_DISTRIBUTION", "SESSION"]

OWN_DISTRIBUTION = "ritzedu"
#: the distribution shown for classes registered in the running session
SESSION = "(session)"


class PluginWarning(UserWarning):
    """A plugin was skipped, shadowed, or lost a name clash to ritzedu's own."""


def _canonical(name: str) -> str:
    return str(name).strip().lower().replace("_", "-")


def _distribution_key(name: str) -> str:
    """PEP 503 normalised distribution name: ``Ritzedu_Journal`` -> ``ritzedu-journal``."""
    return re.sub(r"[-_.]+", "-", str(name).strip()).lower()


@dataclass(frozen=True)
class Entry:
    """One registered plugin: its name, ``module:attr`` target and distribution."""

    name: str
    value: str
    distribution: str
    obj: object = field(default=None, compare=False, repr=False)  # set for session registrations

    @property
    def qualified(self) -> str:
        """``"DISTRIBUTION:NAME"``, the name that always means this entry."""
        return f"{self.distribution}:{self.name}"

    @property
    def key(self) -> tuple[str, str]:
        return _distribution_key(self.distribution), self.name

    def load(self):
        """The plugin object: the session's ``obj`` when set, else ``value``'s ``module:attr`` imported.

        Returns
        -------
        object
            The registered object (a :class:`~ritzedu.bearings.BearingModel` or
            :class:`~ritzedu.bases.BasisFamily` subclass, ...); importing it may import the plugin's module.

        Raises
        ------
        ImportError
            When the module named in ``value`` cannot be imported.
        AttributeError
            When the module has no attribute ``attr``.

        See Also
        --------
        Registry.load_entry : the same, with the plugin's errors turned into a RegistryError.
        """
        if self.obj is not None:
            return self.obj
        module_name, _, attr = self.value.partition(":")
        obj = importlib.import_module(module_name)
        for part in filter(None, attr.split(".")):
            obj = getattr(obj, part)
        return obj


def _distribution_name(ep) -> str:
    dist = getattr(ep, "dist", None)
    name = getattr(dist, "name", None) if dist is not None else None
    return name or "<unknown distribution>"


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
    command : str
        The ``ritzedu`` sub-command that lists this registry.
    qualify : str
        Where a user writes a qualified name, for messages.
    """

    def __init__(self, group: str, kind: str, base: str, builtins: dict[str, str], command: str = "",
                 qualify: str = ""):
        self.group = group
        self.kind = kind
        self.command = command
        self.qualify = qualify
        self._base = base
        self._builtins = dict(builtins)
        self._found: dict[str, list[Entry]] | None = None
        self._session: dict[str, Entry] = {}
        self._loaded: dict[tuple, object] = {}
        self._errors: dict[tuple, tuple[RegistryError, Exception]] = {}
        self._warned: set[str] = set()

    # discovery ---------------------------------------------------------------
    def refresh(self) -> None:
        """Forget the cache: entry points are listed again on next use (session registrations stay)."""
        self._found = None
        self._loaded.clear()
        self._errors.clear()
        self._warned.clear()

    def _discover(self) -> dict[str, list[Entry]]:
        if self._found is not None:
            return self._found
        found: dict[str, list[Entry]] = {}
        for ep in metadata.entry_points(group=self.group):
            entry = Entry(_canonical(ep.name), ep.value, _distribution_name(ep))
            bucket = found.setdefault(entry.name, [])
            if entry not in bucket:  # editable installs can list an entry twice
                bucket.append(entry)
        if not any(e.distribution == OWN_DISTRIBUTION for b in found.values() for e in b):
            for name, value in self._builtins.items():
                found.setdefault(name, []).insert(0, Entry(name, value, OWN_DISTRIBUTION))
        self._found = {name: sorted(found[name], key=lambda e: (not _own(e), e.key, e.value))
                       for name in sorted(found)}
        return self._found

    @property
    def clashes(self) -> list[tuple[str, list[Entry]]]:
        """``(name, entries)`` for every name registered by more than one distribution."""
        return [(name, list(b)) for name, b in self._discover().items() if len(b) > 1]

    # listing (never raises for clashes) -----------------------------------------
    def entries(self) -> list[tuple[str, Entry]]:
        """``(name to write, entry)`` for every registered plugin, sorted; nothing is imported.

        The name to write is NAME when it means that entry, else ``"DISTRIBUTION:NAME"``.

        Returns
        -------
        list of tuple
            ``(name to write, Entry)`` pairs, sorted by name.
        """
        rows = []
        for name in sorted(set(self._discover()) | set(self._session)):
            session = self._session.get(name)
            found = self._discover().get(name, [])
            plain = session or (found[0] if len(found) == 1 or (found and _own(found[0])) else None)
            for e in ([session] if session else []) + found:
                rows.append((name if e is plain else e.qualified, e))
        return sorted(rows, key=lambda r: (r[1].name, r[0]))

    def names(self) -> list[str]:
        """The names to write, sorted: each means one plugin (nothing is imported, so a
        plugin that fails to load is listed until it is asked for; see :meth:`usable`).

        Returns
        -------
        list of str
            The names to write.
        """
        return [name for name, _ in self.entries()]

    def usable(self) -> list[str]:
        """The names of the plugins that load and pass the contract (imports each one).

        Returns
        -------
        list of str
            The names of the plugins that load.

        See Also
        --------
        failures : those that do not.
        """
        out = []
        for name, entry in self.entries():
            try:
                self.load_entry(entry)
            except RegistryError:
                continue
            out.append(name)
        return out

    def failures(self) -> list[tuple[str, Entry, str]]:
        """``(name to write, entry, reason)`` for every plugin that fails to load (imports each one).

        Returns
        -------
        list of tuple
            ``(name to write, Entry, reason)`` triples; empty when every plugin loads.

        See Also
        --------
        usable
        """
        out = []
        for name, entry in self.entries():
            try:
                self.load_entry(entry)
            except RegistryError:
                out.append((name, entry, self.load_error(entry)))
        return out

    # resolution ------------------------------------------------------------------
    def entry(self, name: str) -> Entry:
        """The one entry that ``name`` (``NAME`` or ``DISTRIBUTION:NAME``) means.

        Raises :class:`~ritzedu.errors.RegistryError` for an unknown or ambiguous name.

        Parameters
        ----------
        name : str
            ``NAME`` or ``DISTRIBUTION:NAME`` (as :meth:`names` lists them).

        Returns
        -------
        Entry
            The entry (nothing is imported).

        Raises
        ------
        RegistryError
            An unknown or ambiguous name, or one not registered by the distribution named.
        """
        if not isinstance(name, str) or not name.strip():
            raise RegistryError(f"{self.kind} name = {name!r}: expected a registered name "
                                f"(one of {', '.join(self.usable()) or 'none'})")
        dist, sep, bare = name.rpartition(":")
        key = _canonical(bare)
        session = self._session.get(key)
        found = self._discover().get(key, [])
        if sep:
            dkey = _distribution_key(dist)
            for e in ([session] if session else []) + found:
                if _distribution_key(e.distribution) == dkey:
                    return e
            if session or found:
                by = ", ".join(repr(e.distribution) for e in ([session] if session else []) + found)
                raise RegistryError(f"{self.kind} {bare!r} is not registered by distribution {dist!r}; "
                                    f"it is registered by {by}")
            raise self._unknown(name)
        if session:
            return session
        if not found:
            raise self._unknown(name)
        if len(found) == 1:
            return found[0]
        if _own(found[0]):
            self._warn_priority(key, found)
            return found[0]
        listed = " and ".join(f"{e.distribution!r} ({e.value})" for e in found)
        choices = " or ".join(repr(e.qualified) for e in found)
        where = f" ({self.qualify})" if self.qualify else ""
        raise RegistryError(f"{self.kind} {key!r} is registered by {len(found)} distributions, {listed}; "
                            f"ritzedu will not guess: write {choices}{where}")

    def get(self, name: str):
        """The plugin class that ``name`` means, imported and checked on first use.

        Parameters
        ----------
        name : str
            ``NAME`` or ``DISTRIBUTION:NAME`` (as :meth:`names` lists them).

        Returns
        -------
        type
            The plugin class (a BasisFamily or BearingModel subclass).

        Raises
        ------
        RegistryError
            An unknown or ambiguous name (the message lists the usable ones), or a plugin that
            fails to load or to pass its contract check.
        """
        return self.load_entry(self.entry(name))

    def load_all(self) -> dict[str, object]:
        """Every plugin that loads, by name to write; broken ones are skipped with a :class:`PluginWarning`.

        Returns
        -------
        dict of str to type
            Name to write -> plugin class, for every plugin that loads.
        """
        out = {}
        for name, entry in self.entries():
            try:
                out[name] = self.load_entry(entry)
            except RegistryError as exc:
                warnings.warn(f"skipping {exc}", PluginWarning, stacklevel=2)
        return out

    def load_error(self, entry: Entry) -> str | None:
        """Why ``entry`` failed to load (``"ImportError: ..."``), or None if it loads.

        Parameters
        ----------
        entry : Entry
            An entry of :meth:`entries`.

        Returns
        -------
        str or None
            The reason, or None when the entry loads.
        """
        try:
            self.load_entry(entry)
        except RegistryError:
            return _reason(self._errors[entry.key][1])
        return None

    def load_entry(self, entry: Entry):
        """The class behind ``entry``, imported and checked once (RegistryError if it fails).

        Parameters
        ----------
        entry : Entry
            An entry of :meth:`entries`.

        Returns
        -------
        type
            The plugin class.

        Raises
        ------
        RegistryError
            The plugin fails to import, is not a subclass of the registry's base class, or
            fails its contract check.
        """
        if entry.key in self._loaded:
            return self._loaded[entry.key]
        if entry.key in self._errors:
            raise self._errors[entry.key][0]
        try:
            obj = entry.load()
            self._check(entry, obj)
        except Exception as exc:  # a broken plugin must not break the host
            err = RegistryError(f"{self.kind} {entry.name!r} ({entry.value}) from distribution "
                                f"{entry.distribution!r} failed to load: {_reason(exc)}")
            self._errors[entry.key] = (err, exc)
            raise err from exc
        self._loaded[entry.key] = obj
        return obj

    def _check(self, entry: Entry, obj) -> None:
        module_name, _, cls_name = self._base.partition(":")
        base = getattr(importlib.import_module(module_name), cls_name)
        if not (isinstance(obj, type) and issubclass(obj, base)):
            raise TypeError(f"{entry.value} is not a subclass of {base.__module__}.{base.__qualname__}")
        check = getattr(obj, "check_contract", None)
        if check is not None:
            check()

    def _unknown(self, name) -> RegistryError:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            usable, failed = self.usable(), self.failures()
        close = difflib.get_close_matches(_canonical(name), usable, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        broken = "; failed to load: " + ", ".join(f"{n} ({e.distribution})" for n, e, _ in failed) if failed else ""
        listing = f"`ritzedu {self.command}` lists them" if self.command else "see the registry"
        return RegistryError(f"unknown {self.kind} {name!r}{hint}; available: {', '.join(usable) or 'none'}"
                             f"{broken} (a plugin that provides {name!r} may not be installed; {listing})")

    def _warn_priority(self, key, found):
        if key in self._warned:
            return
        self._warned.add(key)
        others = ", ".join(f"{e.distribution!r} ({e.value})" for e in found[1:])
        write = " or ".join(repr(e.qualified) for e in found[1:])
        warnings.warn(f"{self.kind} {key!r} is also registered by {others}; using ritzedu's own "
                      f"(write {write} for the other)", PluginWarning, stacklevel=4)

    # session registrations ----------------------------------------------------------
    def register(self, name: str, obj) -> Entry | None:
        """Register class ``obj`` as ``name`` for this session; returns the replaced session entry.

        Parameters
        ----------
        name : str
            The name to register, non-empty, without ':' or spaces, not one of ritzedu's own.
        obj : type
            The plugin class (a subclass of the registry's base class; its contract check
            runs now).

        Returns
        -------
        Entry or None
            The session entry replaced, or None.

        Raises
        ------
        RegistryError
            A bad or reserved name, or a class that fails its check.

        See Also
        --------
        unregister
        """
        if not isinstance(name, str) or not name.strip() or ":" in name or any(c.isspace() for c in name.strip()):
            raise RegistryError(f"{self.kind} name = {name!r}: expected a non-empty name without ':' or spaces")
        key = _canonical(name)
        found = self._discover().get(key, [])
        if any(_own(e) for e in found):
            raise RegistryError(f"{self.kind} {key!r} is one of ritzedu's own; register yours under another name")
        value = f"{getattr(obj, '__module__', '?')}:{getattr(obj, '__qualname__', repr(obj))}"
        entry = Entry(key, value, SESSION, obj)
        try:
            self._check(entry, obj)
        except Exception as exc:
            raise RegistryError(f"cannot register {self.kind} {key!r} ({value}): {_reason(exc)}") from exc
        previous = self._session.get(key)
        self._session[key] = entry
        self._loaded[entry.key] = obj
        if found and previous is None:
            shadowed = ", ".join(repr(e.distribution) for e in found)
            write = " or ".join(repr(e.qualified) for e in found)
            warnings.warn(f"{self.kind} {key!r} registered in this session shadows the one from {shadowed}; "
                          f"write {write} for that one", PluginWarning, stacklevel=3)
        return previous

    def unregister(self, name: str) -> Entry:
        """Remove the session registration of ``name``; returns it.

        Parameters
        ----------
        name : str
            A name registered in this session (:meth:`register`).

        Returns
        -------
        Entry
            The session entry removed.

        Raises
        ------
        RegistryError
            ``name`` is not registered in this session.
        """
        key = _canonical(name)
        if key not in self._session:
            registered_here = ", ".join(sorted(self._session)) or "none"
            raise RegistryError(f"{self.kind} {name!r} is not registered in this session "
                                f"(session registrations: {registered_here})")
        entry = self._session.pop(key)
        self._loaded.pop(entry.key, None)
        return entry

    def _restore(self, name: str, previous: Entry | None) -> None:
        key = _canonical(name)
        self._session.pop(key, None)
        self._loaded.pop((_distribution_key(SESSION), key), None)
        if previous is not None:
            self._session[key] = previous
            self._loaded[previous.key] = previous.obj


def _own(entry: Entry) -> bool:
    return entry.distribution == OWN_DISTRIBUTION


def _reason(exc: Exception) -> str:
    return f"{type(exc).__name__}: {exc}"
