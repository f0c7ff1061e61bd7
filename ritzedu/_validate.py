"""Small validators shared by the model, the bearings, the analyses and the CLI.

Each takes the field's name (as the user would write it, e.g. ``"disks[1].x"`` or ``"speeds"``),
the value and the error class to raise, and returns the checked value.
"""

import difflib
import math
import sys
from numbers import Integral, Real

from .errors import AnalysisError, ModelError, UsageError

__all__ = ["finite", "positive", "nonnegative", "unit_interval", "at_most", "whole", "name", "text",
           "check_keywords", "stations", "index", "one_of", "plot_critical", "speed", "flag", "optional"]


def finite(field, value, error=ModelError):
    """Return ``value`` as a float, or raise ``error`` naming ``field``."""
    if isinstance(value, bool) or not isinstance(value, Real):
        raise error(f"{field} = {_show(value)}: expected a real number")
    try:
        value = float(value)
    except OverflowError:  # an integer beyond the float range (e.g. 400 digits)
        raise error(f"{field} = {_show(value)}: too large, beyond the floating-point range") from None
    if not math.isfinite(value):
        raise error(f"{field} = {value!r}: must be a finite number")
    return value


def positive(field, value, error=ModelError, maximum=None):
    value = at_most(field, finite(field, value, error), maximum, error)
    if value <= 0.0:
        raise error(f"{field} = {value!r}: must be positive")
    return value


def nonnegative(field, value, error=ModelError, maximum=None):
    value = at_most(field, finite(field, value, error), maximum, error)
    if value < 0.0:
        raise error(f"{field} = {value!r}: must be zero or positive")
    return value


def speed(value, field="speed", error=AnalysisError):
    """A spin speed Omega: a finite number in [0, limits.MAX_SPEED] (dimensionless), as a float;
    else ``error`` naming ``field`` (what every analysis and every ``RitzSystem`` method checks)."""
    from .limits import MAX_SPEED

    if type(value) is not float or not 0.0 <= value <= MAX_SPEED:  # a plain float in range: no more checks
        value = finite(field, value, error)
        if not 0.0 <= value <= MAX_SPEED:
            raise error(f"{field} = {value!r}: expected a speed from 0 to {limit_text(MAX_SPEED)} "
                        "(dimensionless; see ritzedu.limits.MAX_SPEED)")
    return value


def optional(check, field, value, *args, **kwargs):
    """``None``, or ``check(field, value, *args, **kwargs)`` (e.g. ``optional(finite, "low", low)``)."""
    return None if value is None else check(field, value, *args, **kwargs)


def flag(field, value, error=UsageError):
    """``value`` if it is True or False (numpy's bool too); 'yes', 1 or None are refused, not read as truth."""
    import numpy as np

    if not isinstance(value, (bool, np.bool_)):
        raise error(f"{field} = {_show(value)}: expected True or False")
    return bool(value)


def at_most(field, value, maximum, error=ModelError):
    """``value`` (a float) unless ``|value| > maximum`` (``None``: no limit)."""
    if maximum is not None and abs(value) > maximum:
        raise error(f"{field} = {value!r}: beyond the limit {limit_text(maximum)} (see ritzedu.limits)")
    return value


def unit_interval(field, value, error=ModelError):
    value = finite(field, value, error)
    if not 0.0 <= value <= 1.0:
        raise error(f"{field} = {value!r}: must lie in [0, 1] (dimensionless position x/L)")
    return value


def whole(field, value, minimum=None, maximum=None, error=ModelError):
    """``value`` as an int (bool and floats such as 2.7 refused), within ``[minimum, maximum]``."""
    if isinstance(value, bool) or not isinstance(value, Integral):
        raise error(f"{field} = {_show(value)}: expected a whole number")
    value = int(value)
    if minimum is not None and value < minimum:
        raise error(f"{field} = {value!r}: must be >= {minimum}")
    if maximum is not None and value > maximum:
        raise error(f"{field} = {value!r}: must be <= {maximum}")
    return value


def text(field, value, error=ModelError, maximum=None):
    """``value`` if it is a printable string: no newline, tab, NUL, DEL or other control or
    separator character (what a one-line name in a model file and a table can show)."""
    if not isinstance(value, str):
        raise error(f"{field} = {_show(value)}: expected a string")
    if not value.isprintable():
        bad = next(c for c in value if not c.isprintable())
        raise error(f"{field} = {_show(value)}: contains the unprintable character {bad!r} "
                    "(names are one line of printable text)")
    if maximum is not None and len(value) > maximum:
        raise error(f"{field}: {len(value)} characters, beyond the limit {maximum} (see ritzedu.limits)")
    return value


def name(field, value, error=ModelError):
    """A rotor, disk or bearing name: printable text of at most ``limits.MAX_NAME_LENGTH`` characters."""
    from .limits import MAX_NAME_LENGTH

    return text(field, value, error, MAX_NAME_LENGTH)


def limit_text(value) -> str:
    """A limit as a user would write it: 10, 0.5, 1e6, 2.5e7, 1e-100."""
    value = float(value)
    if abs(value) >= 1e4 or 0 < abs(value) < 1e-3:
        mantissa, exponent = f"{value:.15e}".split("e")
        return f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"
    return f"{value:g}"


def _show(value, width=60):
    """``repr(value)``, shortened: a 400-digit integer or a huge list stays readable in one line."""
    try:
        text = repr(value)
    except (ValueError, RecursionError):  # e.g. int too large to print, or deep nesting
        text = f"<{type(value).__name__}>"
    return text if len(text) <= width else text[: width - 12] + f"... ({len(text)} chars)"


def _entry(frame):
    """(name, parameter names) of the outermost public ritzedu function on the call stack from
    ``frame`` up: the one the user called; its keywords (and those of the public functions it
    passes its keywords on to) are the valid ones."""
    name, params = None, set()
    while frame is not None:
        module = frame.f_globals.get("__name__", "")
        if not module.startswith("ritzedu.") or module.startswith(("ritzedu.cli", "ritzedu.widgets")):
            break
        code = frame.f_code
        if not code.co_name.startswith("_"):
            args = code.co_varnames[: code.co_argcount + code.co_kwonlyargcount]
            params.update(a for a in args if not a.startswith("_") and a not in ("self", "cls", "model"))
            name = code.co_qualname
        frame = frame.f_back
    return name, params


def check_keywords(kwargs: dict, allowed=()) -> None:
    """Refuse keywords not in ``allowed``, naming the function the user called and its keywords."""
    unknown = [k for k in kwargs if k not in allowed]
    if not unknown:
        return
    name, params = _entry(sys._getframe(1))
    valid = sorted(params | set(allowed))
    key = unknown[0]
    close = difflib.get_close_matches(key, valid, n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    raise UsageError(f"{name or 'this function'}() got an unexpected keyword {key!r}{hint}; "
                     f"valid keywords: {', '.join(valid)}")


def stations(x, field="x"):
    """Stations x = X/L in [0, 1]: a float array of ``x``'s shape (a scalar gives a 0-d array)."""
    import numpy as np

    if isinstance(x, (bool, np.bool_)):
        raise UsageError(f"{field} = {x!r}: expected a station in [0, 1] or an array of them, not a truth value")
    try:
        values = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise UsageError(f"{field} = {_show(x)}: expected a station in [0, 1] or an array of them") from None
    bad = ~((values >= 0.0) & (values <= 1.0))
    if np.any(bad):
        raise AnalysisError(f"{field} = {float(values[bad].flat[0])!r}: expected stations in [0, 1] "
                            "(dimensionless position x/L)")
    return values


def index(value, size, field="index", what="entries"):
    """A 0-based index into ``size`` entries (negative indices refused: they would count from the end)."""
    import numpy as np

    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise UsageError(f"{field} = {_show(value)}: expected a whole number from 0 to {size - 1}")
    if not 0 <= value < size:
        raise AnalysisError(f"{field} = {value!r}: expected 0 to {size - 1} (there are {size} {what})")
    return int(value)


def indices(value, size, field="indices", what="entries"):
    """A selector of 0-based indices into ``size`` entries: None (all), one index, or a list, tuple,
    range or 1-d integer array of them (each checked by :func:`index`): a list of ints."""
    import numpy as np

    if value is None:
        return list(range(size))
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        return [index(value, size, field, what)]
    if isinstance(value, np.ndarray) and value.ndim == 1:
        value = value.tolist()
    if not isinstance(value, (list, tuple, range)):
        raise UsageError(f"{field} = {_show(value)}: expected an index from 0 to {size - 1}, a list of them, "
                         "or None for all")
    return [index(k, size, field, what) for k in value]


def one_of(field, value, choices, error=UsageError):
    """``value`` if it is one of ``choices`` (e.g. a study's column names), else ``error`` listing them."""
    choices = list(choices)
    try:
        ok = value in choices
    except TypeError:  # an unhashable or incomparable value
        ok = False
    if not ok:
        close = difflib.get_close_matches(str(value), [str(c) for c in choices], n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise error(f"{field} = {_show(value)}{hint}: expected one of {', '.join(map(repr, choices)) or 'none'}")
    return value


def plot_critical(kwargs, count, kinds=None):
    """``kwargs`` of a convergence plot with ``critical`` (1-based, 1 to ``count``) and ``kind``
    (one of ``kinds``) checked: plotting draws, the result checks what it is asked to draw."""
    critical = kwargs.get("critical")
    if critical is not None:
        if isinstance(critical, bool) or not isinstance(critical, Integral) or not 1 <= critical <= count:
            raise UsageError(f"critical = {_show(critical)}: expected a critical speed number from 1 to {count} "
                             "(1-based), or None for all")
    if kinds is not None and kwargs.get("kind") is not None:
        one_of("kind", kwargs["kind"], kinds)
    return kwargs
