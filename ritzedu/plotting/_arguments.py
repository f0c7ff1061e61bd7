"""The arguments of every plot helper, checked before matplotlib sees them.

A plot helper passes its styling arguments on to matplotlib, whose errors name matplotlib's
internals (``'nope' is not a valid value for cmap``, ``'int' object has no attribute
'pcolormesh'``, a ufunc loop for ``max_frequency='a'``). :func:`checked` wraps a helper so that
an unknown keyword (with a close match suggested) and a bad value of a known argument raise
:class:`~ritzedu.errors.UsageError` naming the argument and what would be right. The checks are
by argument name, the same for every helper that takes the argument (:data:`CHECKS`);
a helper whose argument of the same name means something else names its own check.
The result a helper draws (its first argument) is checked by :func:`result`: a value of
another kind (a number, a name, another result) is a UsageError naming the argument and the
function that makes the right kind, never an AttributeError from inside the drawing.
"""

from __future__ import annotations

import difflib
import functools
import importlib
import inspect
import math
from numbers import Integral, Real

from .._validate import _show
from ..errors import UsageError

__all__ = ["checked", "CHECKS", "result", "one_or_many"]


def _fail(name, value, expected):
    raise UsageError(f"{name} = {_show(value)}: expected {expected}")


def axes(name, value):
    """None, a matplotlib Axes, or a sequence (or array) of Axes."""
    if value is None:
        return
    items = list(value.flat) if hasattr(value, "flat") else (list(value) if isinstance(value, (list, tuple)) else [value])
    if not items or not all(hasattr(a, "plot") and hasattr(a, "figure") for a in items):
        _fail(name, value, "a matplotlib Axes (e.g. from plt.subplots()) or None for a new figure")


def colormap(name, value):
    """A registered matplotlib colormap name, or a Colormap."""
    from matplotlib import colormaps
    from matplotlib.colors import Colormap

    if isinstance(value, Colormap):
        return
    known = list(colormaps)
    if not isinstance(value, str) or value not in known:
        close = difflib.get_close_matches(str(value), known, n=3)
        hint = f" (did you mean {', '.join(map(repr, close))}?)" if close else ""
        raise UsageError(f"{name} = {_show(value)}{hint}: expected a matplotlib colormap name such as "
                         "'RdBu_r' or 'viridis' (matplotlib.colormaps lists them), or a Colormap")


def color(name, value):
    from matplotlib.colors import is_color_like

    if not is_color_like(value):
        _fail(name, value, "a matplotlib colour such as 'C0', 'k', 'tab:red' or '#1f77b4'")


def positive_or_none(name, value):
    if value is None:
        return
    if isinstance(value, bool) or not isinstance(value, Real) or not (math.isfinite(value) and value > 0):
        _fail(name, value, "a positive finite number, or None")


def positive(name, value):
    if isinstance(value, bool) or not isinstance(value, Real) or not (math.isfinite(value) and value > 0):
        _fail(name, value, "a positive finite number")


def count(name, value):
    if isinstance(value, bool) or not isinstance(value, Integral) or value < 1 or value > 100_000:
        _fail(name, value, "a whole number from 1 to 100000")


def text_or_none(name, value):
    if value is not None and not isinstance(value, str):
        _fail(name, value, "a text (str), or None")


def texts_or_none(name, value):
    if value is None:
        return
    items = None if isinstance(value, str) else _sequence(value)
    if items is None or not all(isinstance(v, str) for v in items):
        _fail(name, value, "a list of texts (one per curve), or None")


def bins(name, value):
    edges = _sequence(value)
    if edges is not None and len(edges) >= 2 and all(
            isinstance(b, Real) and not isinstance(b, bool) and math.isfinite(b) for b in edges):
        return
    if isinstance(value, bool) or not isinstance(value, Integral) or not 1 <= value <= 100_000:
        _fail(name, value, "a number of bins from 1 to 100000, or a list of bin edges")


def flag(name, value):
    if not isinstance(value, bool):
        _fail(name, value, "True or False")


def _sequence(value):
    """``value`` as a list when it is a sequence of items (list, tuple, range, 1-D array), else None."""
    if isinstance(value, (list, tuple, range)):
        return list(value)
    if hasattr(value, "ndim") and getattr(value, "ndim", 0) == 1:
        return [v.item() if hasattr(v, "item") else v for v in value]
    return None


def orders(name, value):
    items = _sequence(value)
    if not items or not all(isinstance(o, Integral) and not isinstance(o, bool) and o >= 1 for o in items):
        _fail(name, value, "a tuple of whole numbers >= 1, e.g. (1,) or (1, 2)")


def percentiles(name, value):
    items = _sequence(value)
    if not items or not all(isinstance(p, Real) and not isinstance(p, bool) and 0 <= p <= 100 for p in items):
        _fail(name, value, "a tuple of percentiles in [0, 100], e.g. (5, 50, 95)")


def stations(name, value):
    items = _sequence(value)
    if not items or not all(isinstance(x, Real) and not isinstance(x, bool) and 0 <= x <= 1 for x in items):
        _fail(name, value, "a tuple of stations x in [0, 1] (dimensionless position x/L), e.g. (0, 0.5, 1)")


def result(kind, source, many=False):
    """The check of a helper's first argument, the result it draws: an instance of ``kind``
    (``"module:Class"``, imported only when checked) made by ``source`` (e.g. ``"rz.campbell"``);
    with ``many``, also a non-empty list or tuple of them (see :func:`one_or_many`)."""
    module, _, class_name = kind.partition(":")

    def check(name, value):
        cls = getattr(importlib.import_module(module), class_name)
        items = [value] if isinstance(value, cls) else (list(value) if many and isinstance(value, (list, tuple))
                                                        else None)
        if not items or not all(isinstance(v, cls) for v in items):
            article = "an" if class_name[0] in "AEIOU" else "a"
            _fail(name, value, f"{article} {class_name} (from {source})" + (" or a non-empty list of them"
                                                                            if many else ""))

    return check


def one_or_many(value):
    """A checked ``result(..., many=True)`` argument as a list: one result alone is wrapped."""
    return list(value) if isinstance(value, (list, tuple)) else [value]


#: argument name -> check, for every helper that takes it (see :func:`checked` for exceptions)
CHECKS = {"ax": axes, "cmap": colormap, "color": color, "max_frequency": positive_or_none, "orders": orders,
          "label": text_or_none, "xlabel": text_or_none, "count": count, "snapshots": count, "bins": bins,
          "top": count, "log": flag, "logy": flag, "unwrap": flag, "degrees": flag, "si": flag, "peaks": flag,
          "percentiles": percentiles, "floor": positive, "change": positive_or_none}


def checked(*, skip=(), **own):
    """Decorator: check the arguments of a plot helper (by :data:`CHECKS`, or ``own`` checks by
    name; ``skip``: names whose meaning here differs and that the helper checks itself) and
    refuse unknown keywords, before the helper runs."""
    def wrap(func):
        signature = inspect.signature(func)
        table = {**{k: v for k, v in CHECKS.items() if k not in skip}, **own}

        @functools.wraps(func)
        def helper(*args, **kwargs):
            try:
                bound = signature.bind(*args, **kwargs)
            except TypeError as exc:
                unknown = [k for k in kwargs if k not in signature.parameters]
                if not unknown:
                    raise UsageError(f"{func.__name__}: {exc}") from None
                close = difflib.get_close_matches(unknown[0], list(signature.parameters), n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                expected = ", ".join(list(signature.parameters)[1:])  # the first is the result drawn
                raise UsageError(f"{func.__name__}: unknown argument {unknown[0]!r}{hint}; it takes "
                                 f"{expected}") from None
            for name, value in bound.arguments.items():
                check = table.get(name)
                default = signature.parameters[name].default
                if check is not None and not (value is default and default is not inspect.Parameter.empty):
                    check(name, value)
            return func(*args, **kwargs)

        return helper
    return wrap
