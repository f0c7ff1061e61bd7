"""The checks at the top of every public analysis function: one model -> system conversion,
keywords, speeds, stations and indices.

* :func:`as_system` turns a RitzSystem, a Rotor, a TOML path or an example name into the
  system an analysis works on. Keywords it does not know are refused (a misspelt
  ``unbalance=`` for ``unbalances=`` must never be dropped silently), and so are assembly
  keywords (``basis``, ``terms``, ``rotation_terms``, ...) when the model is already an
  assembled system that they cannot change.
* :func:`speed_grid` reads ``"START:STOP:COUNT"``, a 1-D increasing sequence or the default
  ``linspace(0, max_speed, count)``, with every speed in [0, ``limits.MAX_SPEED``] and the
  count within the sweep budget (:mod:`ritzedu._budget`), checked before allocating.
* :func:`speed_arguments` (a decorator on every public function with speed arguments) makes
  speeds given in units (``rz.rpm(4775)``, ``"500rad/s"``, ``"0:1500rad/s:100"``, see
  :mod:`ritzedu.units`) dimensionless against the model's ``scales`` before the function runs;
  bare numbers pass unchanged.
* :func:`station` and :func:`index` check a position x in [0, 1] and a 0-based branch or
  mode index.

Errors are :class:`~ritzedu.errors.UsageError` (a ``TypeError`` and a ``ValueError``) for a
wrong keyword, type or shape, and :class:`~ritzedu.errors.AnalysisError` for a value out of
range; each names the argument and what would be right.
"""

from __future__ import annotations

import numpy as np

from ._validate import _show, check_keywords, finite, index, limit_text, speed, stations, whole  # noqa: F401
from .errors import AnalysisError, UsageError
from .limits import MAX_SPEED
from .results import DEFAULT_BASIS, DEFAULT_TERMS

__all__ = ["as_system", "check_keywords", "speed_grid", "speed", "speed_arguments", "station", "stations", "index",
           "ASSEMBLY_KEYWORDS"]

#: keywords of :func:`ritzedu.assemble` besides the rotor (they only apply when assembling)
ASSEMBLY_KEYWORDS = ("basis", "terms", "rotation_basis", "rotation_terms", "points")


def as_system(model, basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, **assembly):
    """The :class:`~ritzedu.assembly.RitzSystem` of ``model`` (a system, a Rotor, a TOML path or an
    example name), assembled with ``basis``, ``terms`` and the other :func:`~ritzedu.assemble`
    keywords. A system passed in is returned as it is; assembly keywords that would change it
    are refused, as is any keyword :func:`~ritzedu.assemble` does not take."""
    from .assembly import RitzSystem, assemble
    from .model import Rotor, load

    check_keywords(assembly, ASSEMBLY_KEYWORDS[2:])
    if isinstance(model, RitzSystem):
        given = dict(assembly)
        if basis != DEFAULT_BASIS and basis not in set(model.basis_names.values()):
            given["basis"] = basis
        if terms != DEFAULT_TERMS and terms != model.sizes.get("v"):
            given["terms"] = terms
        if given:
            key = next(iter(given))
            raise UsageError(f"{key} = {_show(given[key])}: does not apply, the model is already an assembled "
                             f"RitzSystem ({model.label}); pass the Rotor (or its file) to assemble it "
                             "differently, or call ritzedu.assemble yourself")
        return model
    if isinstance(model, (str, bytes)) or hasattr(model, "__fspath__") or isinstance(model, Rotor):
        return assemble(load(model), basis=basis, terms=terms, **assembly)
    raise UsageError(f"model = {_show(model)}: expected a RitzSystem, a Rotor, a TOML file path or an example "
                     "name (e.g. 'lee2002')")


def speed_arguments(*names, model="model"):
    """Decorator: the arguments ``names`` of the decorated function are speeds that may carry units.

    Before the function runs, each of them (also when passed on through ``**kwargs``) that holds a
    speed in units (:mod:`ritzedu.units`) is made dimensionless, Omega = omega tau, with tau from
    the scales of the argument ``model`` (a RitzSystem, a Rotor, a model file or an example name);
    a unit on a model without scales is a :class:`~ritzedu.errors.UsageError` naming the argument.
    Arguments without units are passed on untouched, so the function's own checks see exactly
    what they saw before. This is the one place the analyses resolve units."""
    import functools
    import inspect

    from . import units

    def decorate(func):
        signature = inspect.signature(func)
        extra = next((p.name for p in signature.parameters.values() if p.kind is p.VAR_KEYWORD), None)

        @functools.wraps(func)
        def _with_speed_units(*args, **kwargs):
            try:
                bound = signature.bind(*args, **kwargs)
            except TypeError:  # the function reports its own wrong call
                return func(*args, **kwargs)
            given = dict(bound.arguments)
            where = {n: given for n in names if n in given}
            if extra is not None:
                where.update({n: given[extra] for n in names if n in given.get(extra, {})})
            found = [n for n, d in where.items() if units.has_unit(d[n])]
            for n in ("max_speed",):  # a scalar speed is checked here, as the user named it, whatever
                if n in where and n not in found and where[n][n] is not None:  # the function does with it
                    speed(where[n][n], n)
            if not found:
                return func(*args, **kwargs)
            scales, name = _scales_of(given.get(model))
            for n in found:
                where[n][n] = units.resolve(where[n][n], scales, n, name)
            bound.arguments.update(given)
            return func(*bound.args, **bound.kwargs)

        return _with_speed_units

    return decorate


def _scales_of(model):
    """(scales, name) of ``model``'s rotor: a RitzSystem (or anything with ``.rotor``), a Rotor,
    a model file or an example name; (None, None) when there is none to read."""
    from .model import Rotor, load

    if isinstance(model, Rotor):
        rotor = model
    elif getattr(model, "rotor", None) is not None:
        rotor = model.rotor
    elif isinstance(model, (str, bytes)) or hasattr(model, "__fspath__"):
        rotor = load(model)
    else:
        return None, None
    return getattr(rotor, "scales", None), getattr(rotor, "name", None)


def speed_grid(spec=None, max_speed=50.0, count=201, before=None):
    """Speeds (1-D float array) from ``"START:STOP:COUNT"``, an increasing 1-D sequence, or (``spec``
    None) ``linspace(0, max_speed, count)``. Every speed lies in [0, limits.MAX_SPEED]; before the
    grid is made its count is passed to ``before(count)`` (e.g. the analysis's own memory and work
    check), then checked against the speeds-per-sweep budget."""
    from ._budget import check_speeds as budget

    def check_speeds(num, what):
        if before is not None:
            before(num)
        budget(num, what)

    if spec is None:
        top = speed(max_speed, "max_speed")
        if top <= 0:
            raise AnalysisError(f"max_speed = {top!r}: must be positive")
        num = whole("count", count, 2, error=AnalysisError)
        check_speeds(num, f"count = {num} (a grid from 0 to max_speed = {top:g})")
        return np.linspace(0.0, top, num)
    if isinstance(spec, str):
        parts = spec.split(":")
        try:
            if len(parts) != 3:
                raise ValueError
            start, stop, num = float(parts[0]), float(parts[1]), int(parts[2])
        except (ValueError, OverflowError):
            raise AnalysisError(f"speeds = {spec!r}: expected START:STOP:COUNT, e.g. 0:50:101") from None
        start, stop = speed(start, "speeds START"), speed(stop, "speeds STOP")
        if num < 2 or not start < stop:
            raise AnalysisError(f"speeds = {spec!r}: need 0 <= START < STOP and COUNT >= 2")
        check_speeds(num, f"speeds = {spec!r}")
        return np.linspace(start, stop, num)
    if isinstance(spec, (bytes, dict)) or not hasattr(spec, "__len__"):
        raise UsageError(f"speeds = {_show(spec)}: expected 'START:STOP:COUNT' or a 1-D sequence of speeds")
    check_speeds(len(spec), "speeds")
    try:
        speeds = np.asarray(spec, dtype=float)
    except (TypeError, ValueError):
        raise UsageError(f"speeds = {_show(spec)}: expected a 1-D sequence of numbers") from None
    if speeds.ndim != 1:
        raise UsageError(f"speeds: expected a 1-D sequence of speeds, got an array of shape {speeds.shape}")
    if speeds.size < 1 or not np.all(np.isfinite(speeds)) or np.any(speeds < 0):
        raise AnalysisError("speeds: expected finite, non-negative speeds")
    if speeds.max() > MAX_SPEED:
        raise AnalysisError(f"speeds: {float(speeds.max())!r} is beyond the limit {limit_text(MAX_SPEED)} "
                            "(dimensionless; see ritzedu.limits.MAX_SPEED)")
    if np.any(np.diff(speeds) <= 0):
        raise AnalysisError("speeds: expected strictly increasing speeds")
    return speeds


def station(x, field="x"):
    """A station x = X/L in [0, 1]."""
    value = finite(field, x, AnalysisError)
    if not 0.0 <= value <= 1.0:
        raise AnalysisError(f"{field} = {value!r}: expected a station in [0, 1] (dimensionless position x/L)")
    return value
