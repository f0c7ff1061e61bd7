"""Entry-point registries for basis families and bearing models.

Plugins are found in two entry-point groups (``importlib.metadata``):

* ``ritzedu.bases`` -- basis families, subclasses of :class:`ritzedu.bases.BasisFamily`;
* ``ritzedu.bearings`` -- bearing models, subclasses of :class:`ritzedu.bearings.BearingModel`.

ritzedu registers its own built-ins the same way, in its ``pyproject.toml``.
Discovery is cached and lazy: entry points are listed once (``refresh()`` lists
them again) and a plugin is imported only when it is asked for.

Names (after xarray's backend plugins, with its pitfalls avoided)
-----------------------------------------------------------------
* ``"NAME"`` is the plugin registered as NAME, when exactly one distribution
  registers it. ``"DISTRIBUTION:NAME"`` picks the one from that distribution,
  e.g. ``model = "magnetics-real:pd-magnetic"`` in a bearing table,
  ``--basis ritzedu-chebyshev:chebyshev`` or ``assemble(rotor, "ritzedu:legendre")``.
  Names and distributions compare case-insensitively, ``_`` and ``-`` alike.
* A NAME registered by two or more third-party distributions is ambiguous: using
  it raises a :class:`~ritzedu.errors.RegistryError` that names every distribution
  and the qualified names to write instead. Listing never raises: the listings
  show such entries by their qualified names.
* ritzedu's own names keep priority: when a third-party distribution also
  registers one of them, NAME is ritzedu's and the other stays reachable as
  ``"DISTRIBUTION:NAME"``; one :class:`PluginWarning` says so, the first time the
  name is used (not when it is listed).
* A plugin that fails to import, or breaks the contract (wrong base class, a
  smoke call that fails), raises a :class:`~ritzedu.errors.RegistryError` naming
  the entry point, its distribution and the error when it is asked for; listings
  report it apart from the usable ones, and "available:" lists leave it out.
* An unknown name raises a :class:`~ritzedu.errors.RegistryError` listing the
  usable names and hinting that the plugin providing it may not be installed.

Session registrations (:func:`register`)
----------------------------------------
A class defined in a notebook or script can be registered for the running
process only, without packaging: ``register("bearings", "swirl", SwirlBearing)``.
It passes the same contract checks as an entry point, is listed by
:func:`ritzedu.bearings.available` / :func:`ritzedu.bases.available` and by
``ritzedu.cli.main(["bearings"])`` run in the same process (not by a ``ritzedu``
command in another process), and is found by every name lookup (model files,
``Bearing(...)``, ``assemble``). The rules:

* registering a NAME again in the session replaces the earlier registration
  (so a notebook cell can be run again); bearings already built refer to their
  model by name and use the newest class;
* ritzedu's own names cannot be registered (choose another name);
* a NAME that an installed third-party distribution also registers means the
  session's class, with a :class:`PluginWarning` at registration; the installed
  one stays reachable as ``"DISTRIBUTION:NAME"``;
* :func:`unregister` removes a session registration; :func:`registered` is a
  context manager that registers on entry and restores the previous state on exit.
"""

from __future__ import annotations

from contextlib import contextmanager
from importlib import metadata  # noqa: F401  (tests stub metadata.entry_points through this name)

from ._registry import OWN_DISTRIBUTION, SESSION, Entry, PluginWarning, Registry
from .errors import RegistryError

__all__ = ["PluginWarning", "Entry", "Registry", "bases", "bearings", "refresh", "register",
           "unregister", "registered", "SESSION", "OWN_DISTRIBUTION"]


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
        "rotor-modes": "ritzedu.assembly.rotor_modes:RotorModes",
    },
    command="bases",
    qualify='--basis DISTRIBUTION:NAME, or assemble(rotor, "DISTRIBUTION:NAME")',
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
    command="bearings",
    qualify='model = "DISTRIBUTION:NAME" in the bearing\'s table',
)

_KINDS = {"bases": bases, "bearings": bearings}


def _registry(kind) -> Registry:
    if kind not in _KINDS:
        raise RegistryError(f"kind = {kind!r}: expected 'bases' (basis families) or 'bearings' (bearing models)")
    return _KINDS[kind]


def refresh() -> None:
    """Re-list the entry points of both registries (after installing a plugin)."""
    bases.refresh()
    bearings.refresh()


def register(kind: str, name: str, obj=None):
    """Register ``obj`` (a BasisFamily or BearingModel subclass) as ``name`` for this session.

    ``kind`` is ``"bases"`` or ``"bearings"``. Returns ``obj``; without ``obj``
    returns a class decorator. See the module docstring for the rules (a second
    registration of a name replaces the first; ritzedu's own names are refused)::

        ritzedu.registry.register("bearings", "swirl", SwirlBearing)
        rotor = rotor.replace(bearings=(ritzedu.Bearing(0.0, "swirl", {"k": 100.0}),))

    Parameters
    ----------
    kind : {"bases", "bearings"}
        Which registry: basis families or bearing models.
    name : str
        The name to register, non-empty, without ':' or spaces, not one of ritzedu's own.
    obj : type, optional
        The plugin class (default: return a class decorator).

    Returns
    -------
    type or callable
        ``obj``, or the decorator when ``obj`` is None.

    Raises
    ------
    RegistryError
        A bad kind or name, or a class that fails its contract check.

    See Also
    --------
    unregister, registered
    """
    registry = _registry(kind)
    if obj is None:
        def decorate(cls):
            registry.register(name, cls)
            return cls

        return decorate
    registry.register(name, obj)
    return obj


def unregister(kind: str, name: str) -> None:
    """Remove the session registration of ``name`` (RegistryError if there is none).

    Parameters
    ----------
    kind : {"bases", "bearings"}
        Which registry: basis families or bearing models.
    name : str
        A name registered in this session.

    Raises
    ------
    RegistryError
        A bad kind, or ``name`` is not registered in this session.
    """
    _registry(kind).unregister(name)


@contextmanager
def registered(kind: str, name: str, obj):
    """Register ``obj`` as ``name`` inside a ``with`` block (for tests); restores what was there before.

    Parameters
    ----------
    kind : {"bases", "bearings"}
        Which registry: basis families or bearing models.
    name : str
        The name to register (as :func:`register`).
    obj : type
        The plugin class.

    Yields
    ------
    type
        ``obj``, registered until the block ends.

    Raises
    ------
    RegistryError
        As :func:`register`.
    """
    registry = _registry(kind)
    previous = registry.register(name, obj)
    try:
        yield obj
    finally:
        registry._restore(name, previous)
