"""Contract checks for bearing models, shipped for plugin authors (see :mod:`ritzedu.testing`).

Every built-in model passes them; a plugin's own test suite runs the same::

    from ritzedu.testing import BearingModelContract
    from my_plugin import MyBearing

    class TestMyBearing(BearingModelContract):
        model = MyBearing
        parameters = {"k": 1.0e2, "c": 1.0}   # optional: default model.example_parameters()

pytest then collects ``test_coefficients``, ``test_mass``, ``test_declared_parameters``,
``test_speed_dependence``, ``test_si_round_trip``, ``test_toml_round_trip`` and
``test_validation_errors``. The plain functions (``check_coefficients(model,
params)``, ...) can be called directly; ``check_bearing_model(model)`` runs all.
Failures are ``AssertionError`` with a message naming the model and the check.
"""

from __future__ import annotations

import math
from contextlib import nullcontext

import numpy as np

__all__ = ["CONTRACT_SPEEDS", "contract_scales", "check_coefficients", "check_mass", "check_declared_parameters",
           "check_speed_dependence", "check_si_round_trip", "check_toml_round_trip", "check_validation_errors",
           "check_bearing_model", "BearingModelContract"]

#: dimensionless spin speeds at which the coefficients are checked
CONTRACT_SPEEDS = (0.0, 0.5, 1.0, 7.0, 50.0)
LABEL = "bearing 'contract'"


def contract_scales():
    """SI scales of a small steel shaft (L = 0.9 m, EI = 2.6e4 N m^2, tau = 1.6 ms).

    Returns
    -------
    ritzedu.model.Scales
        ``Scales(tau=1.6e-3, length=0.9, flexural_rigidity=2.6e4)`` (s, m, N m^2).

    Examples
    --------
    >>> from ritzedu.testing import contract_scales
    >>> contract_scales().length
    0.9
    """
    from ..model import Scales

    return Scales(tau=1.6e-3, length=0.9, flexural_rigidity=2.6e4)


def _who(model) -> str:
    return f"bearing model {getattr(model, 'name', '') or model.__name__!r} ({model.__name__})"


def _params(model, params=None) -> dict:
    return model.validate(dict(model.example_parameters() if params is None else params), LABEL)


def _same(a, b) -> bool:
    if isinstance(a, (tuple, list)) or isinstance(b, (tuple, list)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) or isinstance(b, float):
        return math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-300)
    return a == b


def check_coefficients(model, params=None, speeds=CONTRACT_SPEEDS):
    """``coefficients(speed)`` gives two finite (2, 2) float arrays ``(K, C)`` at every speed.

    Parameters
    ----------
    model : type
        The :class:`~ritzedu.bearings.BearingModel` subclass checked.
    params : dict or None, optional
        Dimensionless parameters, valid for ``model``; default ``model.example_parameters()``.
    speeds : sequence of float, optional
        Dimensionless spin speeds (Omega = omega tau), >= 0; default ``CONTRACT_SPEEDS``.

    Raises
    ------
    AssertionError
        With a message naming the model and what is wrong.
    """
    bearing = model(label=LABEL, **_params(model, params))
    for speed in speeds:
        out = bearing.coefficients(speed)
        assert isinstance(out, tuple) and len(out) == 2, f"{_who(model)}: coefficients({speed}) must return (K, C)"
        for what, m in zip("KC", out):
            m = np.asarray(m)
            assert m.shape == (2, 2), f"{_who(model)}: {what} at speed {speed} has shape {m.shape}, expected (2, 2)"
            assert np.issubdtype(m.dtype, np.floating) or np.issubdtype(m.dtype, np.integer), (
                f"{_who(model)}: {what} at speed {speed} is not a real array ({m.dtype})")
            assert np.all(np.isfinite(m)), f"{_who(model)}: {what} at speed {speed} is not finite: {m.tolist()}"


def check_mass(model, params=None, speeds=CONTRACT_SPEEDS):
    """``mass(speed)`` gives a finite, repeatable (2, 2) real array at every speed, zero unless
    ``has_mass``, the same at every speed unless ``mass_speed_dependent``; ``constant_mass()``
    is that constant (or None, only for a mass that may vary with speed).

    Parameters
    ----------
    model : type
        The :class:`~ritzedu.bearings.BearingModel` subclass checked.
    params : dict or None, optional
        Dimensionless parameters, valid for ``model``; default ``model.example_parameters()``.
    speeds : sequence of float, optional
        Dimensionless spin speeds (Omega = omega tau), >= 0; default ``CONTRACT_SPEEDS``.

    Raises
    ------
    AssertionError
        With a message naming the model and what is wrong.
    """
    bearing = model(label=LABEL, **_params(model, params))
    who = _who(model)
    masses = []
    for speed in speeds:
        m = np.asarray(bearing.mass(speed))
        assert m.shape == (2, 2), f"{who}: mass({speed}) has shape {m.shape}, expected (2, 2)"
        assert np.issubdtype(m.dtype, np.floating) or np.issubdtype(m.dtype, np.integer), (
            f"{who}: mass({speed}) is not a real array ({m.dtype})")
        assert np.all(np.isfinite(m)), f"{who}: mass({speed}) is not finite: {m.tolist()}"
        assert np.array_equal(m, np.asarray(bearing.mass(speed))), (
            f"{who}: mass({speed}) differs between two calls; it must depend on the speed only")
        masses.append(m)
    if not model.has_mass:
        assert not any(np.any(m) for m in masses), (
            f"{who}: mass() is not zero but has_mass is False; set has_mass = True")
    elif not model.mass_speed_dependent:
        assert all(np.array_equal(m, masses[0]) for m in masses), (
            f"{who}: the added mass changes with speed but mass_speed_dependent is False")
    constant = bearing.constant_mass()
    if constant is None:
        assert model.mass_speed_dependent, f"{who}: constant_mass() is None but mass_speed_dependent is False"
    else:
        constant = np.asarray(constant)
        assert constant.shape == (2, 2) and all(np.array_equal(m, constant) for m in masses), (
            f"{who}: constant_mass() = {constant.tolist()} but mass() gives {[m.tolist() for m in masses]}")


def check_declared_parameters(model, params=None):
    """Name, description and :class:`Parameter` declarations are complete and consistent.

    Unique identifier names with a meaning and an SI unit; defaults fill in what is
    not given; validation returns exactly the declared names and is idempotent; the
    caller's dict is not changed.

    Parameters
    ----------
    model : type
        The :class:`~ritzedu.bearings.BearingModel` subclass checked.
    params : dict or None, optional
        Dimensionless parameters, valid for ``model``; default ``model.example_parameters()``.

    Raises
    ------
    AssertionError
        With a message naming the model and what is wrong.

    See Also
    --------
    ritzedu.bearings.Parameter
    """
    from ..errors import ModelError
    from .base import Parameter

    who = _who(model)
    assert isinstance(model.name, str) and model.name, f"{who}: set `name`, the registered name"
    assert isinstance(model.description, str) and model.description, f"{who}: set a one-line `description`"
    assert isinstance(model.parameters, tuple), f"{who}: `parameters` must be a tuple of Parameter"
    names = [p.name for p in model.parameters]
    assert len(set(names)) == len(names), f"{who}: parameter names repeat: {names}"
    for p in model.parameters:
        assert isinstance(p, Parameter), f"{who}: {p!r} is not a ritzedu.bearings.Parameter"
        assert p.name.isidentifier(), f"{who}: parameter name {p.name!r} is not usable as a model-file key"
        assert p.meaning, f"{who}: parameter {p.name!r} has no meaning"
        assert isinstance(p.si_unit, str) and p.si_unit, f"{who}: parameter {p.name!r} has no SI unit"
    given = dict(model.example_parameters() if params is None else params)
    before = dict(given)
    out = model.validate(given, LABEL)
    assert given == before, f"{who}: validate() changed the caller's parameters"
    assert set(out) == set(names), f"{who}: validate() returned {sorted(out)}, declared {sorted(names)}"
    again = model.validate(dict(out), LABEL)
    assert all(_same(again[k], out[k]) for k in out), f"{who}: validating validated parameters changes them"
    for p in model.parameters:
        if p.default is not None and p.name in given:
            rest = {k: v for k, v in given.items() if k != p.name}
            try:
                filled = model.validate(rest, LABEL)[p.name]
            except ModelError as exc:  # the model needs it after all (e.g. a table's speeds): say which
                assert p.name in str(exc), f"{who}: {p.name!r} left out is refused without naming it: {exc}"
                continue
            assert _same(filled, p.default if p.type != "number" else float(p.default)), (
                f"{who}: {p.name!r} left out gives {filled!r}, not its declared default {p.default!r}")


def check_speed_dependence(model, params=None, speeds=CONTRACT_SPEEDS):
    """Coefficients are a function of speed (repeatable) and constant unless ``speed_dependent``.

    Parameters
    ----------
    model : type
        The :class:`~ritzedu.bearings.BearingModel` subclass checked.
    params : dict or None, optional
        Dimensionless parameters, valid for ``model``; default ``model.example_parameters()``.
    speeds : sequence of float, optional
        Dimensionless spin speeds (Omega = omega tau), >= 0; default ``CONTRACT_SPEEDS``.

    Raises
    ------
    AssertionError
        With a message naming the model and what is wrong.
    """
    bearing = model(label=LABEL, **_params(model, params))
    first = [tuple(np.array(m, dtype=float) for m in bearing.coefficients(s)) for s in speeds]
    for s, (K, C) in zip(speeds, first):
        K2, C2 = bearing.coefficients(s)
        assert np.array_equal(K, K2) and np.array_equal(C, C2), (
            f"{_who(model)}: coefficients({s}) differ between two calls; they must depend on the speed only")
    if not model.speed_dependent:
        for s, (K, C) in zip(speeds[1:], first[1:]):
            assert np.array_equal(K, first[0][0]) and np.array_equal(C, first[0][1]), (
                f"{_who(model)}: the coefficients change between speeds {speeds[0]} and {s} but "
                "speed_dependent is False; set speed_dependent = True (ritzedu reuses constant ones)")


def _to_si(model, params, scales) -> dict:
    declared = {p.name: p for p in model.parameters}
    out = {}
    for key, value in params.items():
        p = declared[key]
        if p.type == "number":
            out[key] = value / p.si_factor(scales)
        elif p.type == "array":
            out[key] = [v / p.si_factor(scales) for v in value]
        else:
            out[key] = value
    return out


def check_si_round_trip(model, params=None, scales=None):
    """SI values (dimensionless / the declared scale) convert back by ``from_si`` to the same model.

    Parameters
    ----------
    model : type
        The :class:`~ritzedu.bearings.BearingModel` subclass checked.
    params : dict or None, optional
        Dimensionless parameters, valid for ``model``; default ``model.example_parameters()``.
    scales : ritzedu.model.Scales or None, optional
        The SI scales of the conversions; default :func:`contract_scales`.

    Raises
    ------
    AssertionError
        With a message naming the model and what is wrong.

    See Also
    --------
    ritzedu.bearings.BearingModel.from_si
    """
    scales = scales or contract_scales()
    who = _who(model)
    for p in model.parameters:
        if p.type in ("number", "array"):
            f = p.si_factor(scales)
            assert math.isfinite(f) and f > 0, f"{who}: parameter {p.name!r} has SI scale {f!r}; expected > 0"
    dimensionless = _params(model, params)
    back = model.validate(model.from_si(_to_si(model, dimensionless, scales), scales), LABEL)
    for key, value in dimensionless.items():
        assert _same(back[key], value), (
            f"{who}: {key} = {value!r} -> SI -> from_si gives {back[key]!r}; the SI scale does not round-trip")


def check_toml_round_trip(model, params=None):
    """A rotor with this bearing saves to TOML and loads back equal (parameters and name).

    Parameters
    ----------
    model : type
        The :class:`~ritzedu.bearings.BearingModel` subclass checked.
    params : dict or None, optional
        Dimensionless parameters, valid for ``model``; default ``model.example_parameters()``.

    Raises
    ------
    AssertionError
        With a message naming the model and what is wrong.

    See Also
    --------
    ritzedu.dumps, ritzedu.loads
    """
    from .. import registry
    from ..model import Bearing, dumps, loads
    from ..testing import contract_rotor

    name = next((n for n, e in registry.bearings.entries() if _loads_as(registry.bearings, e, model)), None)
    scope = registry.registered("bearings", f"contract-{model.__name__.lower()}", model) if name is None else None
    with scope or nullcontext():
        name = name or f"contract-{model.__name__.lower()}"
        rotor = contract_rotor().replace(bearings=(Bearing(0.5, name, _params(model, params), "probe"),))
        text = dumps(rotor)
        back = loads(text).bearings[0]
    want = rotor.bearings[0]
    assert back.model == want.model and back.name == want.name, f"{_who(model)}: model or name lost in {text!r}"
    for key, value in want.params.items():
        assert _same(back.params[key], value), f"{_who(model)}: {key} = {value!r} reads back as {back.params[key]!r}"


def _loads_as(reg, entry, model) -> bool:
    try:
        return reg.load_entry(entry) is model
    except Exception:
        return False


def _rejects(model, params, field, what, value=None):
    from ..errors import ModelError

    try:
        model.validate(params, LABEL)
    except ModelError as exc:
        text = str(exc)
        assert field in text and LABEL in text, (
            f"{_who(model)}: {what}: the error must name the bearing and the field {field!r}: {text!r}")
        if value is not None:
            assert value in text, f"{_who(model)}: {what}: the error must show the value written ({value}): {text!r}"
        return
    except Exception as exc:  # a foreign exception is a traceback for the user
        raise AssertionError(f"{_who(model)}: {what}: raised {type(exc).__name__}: {exc}, "
                             "expected a ritzedu ModelError naming the field") from None
    raise AssertionError(f"{_who(model)}: {what}: accepted; expected a ModelError naming {field!r}")


def _below(bound):
    return bound - (abs(bound) + 1.0)


def check_validation_errors(model, params=None, scales=None):
    """Bad parameters raise :class:`~ritzedu.errors.ModelError` naming the bearing and the field.

    An unknown name, each required parameter left out, a non-finite or non-numeric
    number, a value beyond a declared bound, a text outside its choices, a path that
    is not a string; and in an SI file a value beyond a bound is shown as written.

    Parameters
    ----------
    model : type
        The :class:`~ritzedu.bearings.BearingModel` subclass checked.
    params : dict or None, optional
        Dimensionless parameters, valid for ``model``; default ``model.example_parameters()``.
    scales : ritzedu.model.Scales or None, optional
        The SI scales of the conversions; default :func:`contract_scales`.

    Raises
    ------
    AssertionError
        With a message naming the model and what is wrong.
    """
    base = _params(model, params)
    _rejects(model, {**base, "no_such_parameter": 1.0}, "no_such_parameter", "an unknown parameter")
    for p in model.parameters:
        if p.default is None:
            _rejects(model, {k: v for k, v in base.items() if k != p.name}, p.name, f"{p.name} left out")
        if p.type == "number":
            _rejects(model, {**base, p.name: float("nan")}, p.name, f"{p.name} = nan")
            _rejects(model, {**base, p.name: "stiff"}, p.name, f"{p.name} = 'stiff'")
        if p.type == "array":
            n = max(len(base[p.name]), 1)
            _rejects(model, {**base, p.name: [float("nan")] * n}, p.name, f"{p.name} = [nan, ...]")
            _rejects(model, {**base, p.name: "stiff"}, p.name, f"{p.name} = 'stiff'")
        if p.type in ("text", "path"):
            _rejects(model, {**base, p.name: 5}, p.name, f"{p.name} = 5")
            if p.choices:
                _rejects(model, {**base, p.name: "no-such-choice"}, p.name, f"{p.name} = 'no-such-choice'")
        for bound, beyond in ((p.minimum, _below), (p.maximum, lambda b: -_below(-b))):
            if bound is None or p.type not in ("number", "array"):
                continue
            bad = beyond(bound)
            value = bad if p.type == "number" else [bad] * max(len(base[p.name]), 1)
            _rejects(model, {**base, p.name: value}, p.name, f"{p.name} = {bad!r} beyond {bound!r}")
            _rejects_si(model, base, p, bad, scales or contract_scales())


def _rejects_si(model, base, p, bad, scales):
    from ..errors import ModelError

    si = _to_si(model, {**base, p.name: bad if p.type == "number" else [bad] * max(len(base[p.name]), 1)}, scales)
    shown = repr(float(si[p.name] if p.type == "number" else si[p.name][0]))
    try:
        model.from_si(si, scales, LABEL) if model.accepts_label() else model.from_si(si, scales)
    except ModelError as exc:
        assert p.name in str(exc) and shown in str(exc), (
            f"{_who(model)}: an SI {p.name} beyond its bound must be reported as written ({shown}): {exc}")
        return
    raise AssertionError(f"{_who(model)}: from_si accepted SI {p.name} = {shown} beyond its bound")


def check_bearing_model(model, params=None, scales=None):
    """Every check above; raises AssertionError at the first failure.

    Parameters
    ----------
    model : type
        The :class:`~ritzedu.bearings.BearingModel` subclass checked.
    params : dict or None, optional
        Dimensionless parameters, valid for ``model``; default ``model.example_parameters()``.
    scales : ritzedu.model.Scales or None, optional
        The SI scales of the conversions; default :func:`contract_scales`.

    Raises
    ------
    AssertionError
        With a message naming the model and what is wrong.

    See Also
    --------
    BearingModelContract : the same checks as pytest tests.

    Examples
    --------
    >>> from ritzedu.bearings import get_model
    >>> from ritzedu.testing import check_bearing_model
    >>> check_bearing_model(get_model("linear"))  # passes: returns None
    """
    for check in (check_declared_parameters, check_coefficients, check_mass, check_speed_dependence,
                  check_validation_errors):
        check(model, params)
    check_si_round_trip(model, params, scales)
    check_toml_round_trip(model, params)


class BearingModelContract:
    """Subclass as ``TestSomething`` with ``model = YourBearingModel`` to get the contract tests in pytest.

    ``parameters``: a valid set (default ``model.example_parameters()``); ``scales``:
    the :class:`~ritzedu.model.Scales` for the SI checks (default :func:`contract_scales`).
    """

    model = None
    parameters = None
    scales = None

    def _model(self):
        if self.model is None:
            raise AssertionError("set `model = YourBearingModel` on the test class")
        return self.model

    def test_coefficients(self):
        """Run :func:`check_coefficients` on ``model`` (a pytest test; the class attributes set the model, parameters and scales).

        Raises
        ------
        AssertionError
            When ``model`` is not set, or the check fails.
        """
        check_coefficients(self._model(), self.parameters)

    def test_mass(self):
        """Run :func:`check_mass` on ``model`` (a pytest test; the class attributes set the model, parameters and scales).

        Raises
        ------
        AssertionError
            When ``model`` is not set, or the check fails.
        """
        check_mass(self._model(), self.parameters)

    def test_declared_parameters(self):
        """Run :func:`check_declared_parameters` on ``model`` (a pytest test; the class attributes set the model, parameters and scales).

        Raises
        ------
        AssertionError
            When ``model`` is not set, or the check fails.
        """
        check_declared_parameters(self._model(), self.parameters)

    def test_speed_dependence(self):
        """Run :func:`check_speed_dependence` on ``model`` (a pytest test; the class attributes set the model, parameters and scales).

        Raises
        ------
        AssertionError
            When ``model`` is not set, or the check fails.
        """
        check_speed_dependence(self._model(), self.parameters)

    def test_si_round_trip(self):
        """Run :func:`check_si_round_trip` on ``model`` (a pytest test; the class attributes set the model, parameters and scales).

        Raises
        ------
        AssertionError
            When ``model`` is not set, or the check fails.
        """
        check_si_round_trip(self._model(), self.parameters, self.scales)

    def test_toml_round_trip(self):
        """Run :func:`check_toml_round_trip` on ``model`` (a pytest test; the class attributes set the model, parameters and scales).

        Raises
        ------
        AssertionError
            When ``model`` is not set, or the check fails.
        """
        check_toml_round_trip(self._model(), self.parameters)

    def test_validation_errors(self):
        """Run :func:`check_validation_errors` on ``model`` (a pytest test; the class attributes set the model, parameters and scales).

        Raises
        ------
        AssertionError
            When ``model`` is not set, or the check fails.
        """
        check_validation_errors(self._model(), self.parameters, self.scales)
