"""Every value a bearing model returns is checked where the analyses receive it.

The load-time smoke test (:meth:`BearingModel.check_contract`) calls a model at two speeds with
its example parameters; a plugin can still raise, or return a list, a complex number, a scalar,
a 1-D or a 3x3 array, at another speed or with other parameters. :class:`Checked` stands between
every bearing model and the assembly (:meth:`ritzedu.Bearing.model_instance` returns one): it
turns what the model raises into an :class:`~ritzedu.errors.AnalysisError` naming the bearing,
the model and its distribution, and refuses any return that is not real, finite and exactly
(2, 2), rather than let numpy broadcast, truncate or drop an imaginary part.
"""

from __future__ import annotations

import functools

import numpy as np

from ..errors import AnalysisError, RitzeduError

__all__ = ["Checked", "checked_instance", "as_matrix"]


def _describe(value) -> str:
    """A short account of what a model returned (type and shape, never a long repr)."""
    try:
        shape = np.shape(value)
    except Exception:  # noqa: BLE001 - ragged lists: numpy refuses their shape
        shape = None
    kind = type(value).__name__
    return f"a {kind} of shape {shape}" if shape not in (None, ()) else f"a {kind}"


def as_matrix(value, who: str, what: str, speed) -> np.ndarray:
    """``value`` as a real, finite (2, 2) float array, or an AnalysisError naming ``who`` and ``what``."""
    if type(value) is np.ndarray and value.shape == (2, 2) and value.dtype == np.float64 and np.isfinite(value).all():
        return value  # the common case, first and cheaply (it is asked at every speed of a sweep)
    at = f" at speed {float(speed):g}" if speed is not None else ""
    if isinstance(value, (str, bytes, dict)) or value is None:
        raise AnalysisError(f"{who}: {what}{at} returned {_describe(value)}; expected a real (2, 2) array")
    try:
        array = np.asarray(value)
    except Exception:  # noqa: BLE001 - a ragged list
        raise AnalysisError(f"{who}: {what}{at} returned {_describe(value)}; expected a real (2, 2) array") from None
    if array.shape != (2, 2):
        raise AnalysisError(f"{who}: {what}{at} returned {_describe(value)}; expected a real (2, 2) array "
                            "[[yy, yz], [zy, zz]]")
    if np.iscomplexobj(array):
        raise AnalysisError(f"{who}: {what}{at} returned complex values; expected a real (2, 2) array "
                            "(a bearing's coefficients are real)")
    try:
        array = array.astype(float)
    except (TypeError, ValueError):
        raise AnalysisError(f"{who}: {what}{at} returned {array.dtype} values; expected real numbers") from None
    if not np.all(np.isfinite(array)):
        raise AnalysisError(f"{who}: {what}{at} returned non-finite values {array.tolist()}; expected finite "
                            "numbers")
    return array


class Checked:
    """A bearing model whose every return is checked (see the module docstring).

    ``coefficients(speed) -> (K, C)``, ``mass(speed)`` and ``constant_mass()`` as the model's,
    with (2, 2) float arrays; other attributes are the model's own.
    """

    def __init__(self, model, who: str):
        self.model = model
        self.who = who

    def __getattr__(self, name):  # only for names not found on Checked itself
        if name.startswith("__") or name in ("model", "who"):  # unpickling: no model yet
            raise AttributeError(name)
        return getattr(self.model, name)

    def _call(self, what, fn, *args):
        try:
            return fn(*args)
        except (RitzeduError, MemoryError):
            raise
        except Exception as exc:  # noqa: BLE001 - a plugin's own failure, told as the plugin's
            at = f" at speed {float(args[0]):g}" if args else ""
            raise AnalysisError(f"{self.who}: {what}{at} raised {type(exc).__name__}: {exc}") from exc

    def coefficients(self, speed):
        out = self._call("coefficients", self.model.coefficients, speed)
        if not isinstance(out, (tuple, list)) or len(out) != 2:
            raise AnalysisError(f"{self.who}: coefficients at speed {float(speed):g} returned {_describe(out)}; "
                                "expected a pair (K, C) of real (2, 2) arrays")
        return (as_matrix(out[0], self.who, "coefficients K", speed),
                as_matrix(out[1], self.who, "coefficients C", speed))

    def mass(self, speed):
        return as_matrix(self._call("mass", self.model.mass, speed), self.who, "mass", speed)

    def constant_mass(self):
        out = self._call("constant_mass", self.model.constant_mass)
        return None if out is None else as_matrix(out, self.who, "constant_mass", None)

    def __repr__(self):
        return repr(self.model)


def checked_instance(cls, label, params):
    """``cls(label=label, **params)`` wrapped in :class:`Checked`; a failing constructor is an
    AnalysisError naming the bearing and the plugin."""
    who = f"{label or 'bearing ' + repr(getattr(cls, 'name', '?'))}{_origin(cls)}"
    try:
        model = cls(label=label, **params)
    except (RitzeduError, MemoryError):
        raise
    except Exception as exc:  # noqa: BLE001 - a plugin's constructor
        raise AnalysisError(f"{who}: the model failed to construct: {type(exc).__name__}: {exc}") from exc
    return Checked(model, who)


@functools.lru_cache(maxsize=None)
def _distributions():
    from importlib.metadata import packages_distributions

    return packages_distributions()


def _origin(cls) -> str:
    """``""`` for ritzedu's own models; ``" [plugin module:Class from distribution 'x']"`` for others."""
    module = getattr(cls, "__module__", "?") or "?"
    if module == "ritzedu" or module.startswith("ritzedu."):
        return ""
    try:
        dists = _distributions().get(module.split(".")[0])
    except Exception:  # noqa: BLE001 - metadata is a nicety here
        dists = None
    origin = f" from distribution {dists[0]!r}" if dists else ""
    return f" [plugin {module}:{getattr(cls, '__qualname__', '?')}{origin}]"
