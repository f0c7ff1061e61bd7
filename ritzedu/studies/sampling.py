"""What a study varies and how it samples it: parameter variables, distributions, designs.

A variable is a parameter path (see ``ritzedu.model.edit``) with either a list
of values or a distribution: a frozen ``scipy.stats`` distribution, or text:

    normal(MEAN, SD)              truncnormal(MEAN, SD, LOW, HIGH)
    uniform(LOW, HIGH)            triangular(LOW, MODE, HIGH)
    lognormal(MEDIAN, SIGMA)      (SIGMA: of the log)
    linspace(START, STOP, COUNT)  V1, V2, ...  (values)        V  (one value)

Designs (``samples`` rows, reproducible from ``seed`` through numpy's ``default_rng``):
``"grid"`` - the Cartesian product of the value lists (a distribution gives
``samples`` points at the quantiles (i + 1/2)/samples), first variable slowest;
``"monte-carlo"`` - independent draws (values lists: uniform choice);
``"latin-hypercube"`` - ``scipy.stats.qmc.LatinHypercube`` mapped through each
distribution's quantile function (values lists: equal-probability bins).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from ..errors import RitzeduError

__all__ = ["StudyError", "Variable", "parse_variable", "parse_distribution", "design_samples", "DESIGNS"]

DESIGNS = ("grid", "monte-carlo", "latin-hypercube")
_CALL = re.compile(r"^\s*([a-z_]+)\s*\((.*)\)\s*$")
_ARITY = {"normal": 2, "uniform": 2, "truncnormal": 4, "triangular": 3, "lognormal": 2, "linspace": 3}


class StudyError(RitzeduError, ValueError):
    """A study cannot be set up: a path that names nothing, a distribution that cannot be parsed,
    a value outside a parameter's range, an unknown design or analysis."""


@dataclass(frozen=True)
class Variable:
    """One varied parameter: ``path`` and either ``values`` (tuple) or a frozen ``dist``."""

    path: str
    values: tuple | None = None
    dist: object = None
    text: str = ""

    @property
    def label(self):
        return self.text or (f"{len(self.values)} values" if self.values is not None else "distribution")


def _numbers(path, text, args):
    try:
        return [float(a) for a in args]
    except ValueError:
        raise StudyError(f"{path} = {text!r}: expected numbers in the parentheses") from None


def parse_distribution(path, text):
    """A :class:`Variable` from text (see the module docstring); raises :class:`StudyError`."""
    from scipy import stats

    text = str(text).strip()
    m = _CALL.match(text)
    if m is None:
        try:
            values = tuple(float(t) for t in text.split(",") if t.strip())
        except ValueError:
            values = ()
        if not values or not all(np.isfinite(values)):
            raise StudyError(f"{path} = {text!r}: expected a distribution like normal(407.4, 20) or "
                             "uniform(0.45, 0.5), linspace(START, STOP, COUNT), or values V1,V2,...")
        return Variable(path, values=values, text=text)
    name, body = m.groups()
    if name not in _ARITY:
        raise StudyError(f"{path} = {text!r}: unknown distribution {name!r}; expected one of {', '.join(_ARITY)}")
    args = _numbers(path, text, [a for a in body.split(",") if a.strip()])
    if len(args) != _ARITY[name]:
        raise StudyError(f"{path} = {text!r}: {name} takes {_ARITY[name]} numbers, got {len(args)}")
    if not all(np.isfinite(args)):
        raise StudyError(f"{path} = {text!r}: the numbers must be finite")
    if name == "linspace":
        count = int(args[2])
        if count != args[2] or count < 1:
            raise StudyError(f"{path} = {text!r}: COUNT must be a whole number >= 1")
        return Variable(path, values=tuple(np.linspace(args[0], args[1], count)), text=text)
    rules = {"normal": ("SD > 0", lambda a: a[1] > 0),
             "uniform": ("LOW < HIGH", lambda a: a[0] < a[1]),
             "truncnormal": ("SD > 0 and LOW < HIGH", lambda a: a[1] > 0 and a[2] < a[3]),
             "triangular": ("LOW <= MODE <= HIGH and LOW < HIGH", lambda a: a[0] <= a[1] <= a[2] and a[0] < a[2]),
             "lognormal": ("MEDIAN > 0 and SIGMA > 0", lambda a: a[0] > 0 and a[1] > 0)}
    rule, ok = rules[name]
    if not ok(args):
        raise StudyError(f"{path} = {text!r}: needs {rule}")
    if name == "normal":
        dist = stats.norm(args[0], args[1])
    elif name == "uniform":
        dist = stats.uniform(args[0], args[1] - args[0])
    elif name == "truncnormal":
        mu, sd, lo, hi = args
        dist = stats.truncnorm((lo - mu) / sd, (hi - mu) / sd, loc=mu, scale=sd)
    elif name == "triangular":
        lo, mode, hi = args
        dist = stats.triang((mode - lo) / (hi - lo), loc=lo, scale=hi - lo)
    else:
        dist = stats.lognorm(args[1], scale=args[0])
    return Variable(path, dist=dist, text=text)


def parse_variable(path, spec):
    """A :class:`Variable` from a value list, a frozen scipy.stats distribution or text."""
    if isinstance(spec, Variable):
        return spec
    if isinstance(spec, str):
        return parse_distribution(path, spec)
    if hasattr(spec, "ppf") and hasattr(spec, "rvs"):
        return Variable(path, dist=spec, text=_describe(spec))
    try:
        values = tuple(float(v) for v in np.atleast_1d(np.asarray(spec, dtype=float)))
    except (TypeError, ValueError):
        raise StudyError(f"vary[{path!r}] = {spec!r}: expected values, a scipy.stats distribution or text like "
                         "'normal(407.4, 20)'") from None
    if not values or not all(np.isfinite(values)):
        raise StudyError(f"vary[{path!r}]: expected at least one finite value")
    return Variable(path, values=values)


def _describe(dist):
    name = getattr(getattr(dist, "dist", None), "name", "distribution")
    args = ", ".join(f"{a:g}" for a in getattr(dist, "args", ()))
    kwds = ", ".join(f"{k}={v:g}" for k, v in getattr(dist, "kwds", {}).items())
    return f"{name}({', '.join(t for t in (args, kwds) if t)})"


def check_values(rotor, var):
    """Raise :class:`StudyError` when ``var`` gives values outside the parameter's range: every listed
    value, and for a distribution its 0.1 % and 99.9 % quantiles (a wider tail fails per sample)."""
    from ..model.edit import with_parameter

    if var.values is not None:
        points = [(v, "value") for v in var.values]
    else:
        points = [(float(var.dist.ppf(q)), f"{q:.1%} quantile") for q in (0.001, 0.5, 0.999)]
    for value, where in points:
        try:
            with_parameter(rotor, var.path, value)
        except ValueError as exc:
            raise StudyError(f"{var.path} = {var.label}: its {where} {value:.6g} is outside the parameter's "
                             f"range: {exc}") from None


def design_samples(variables, design="monte-carlo", samples=100, seed=None):
    """The sampled parameter values: a float array of shape ``(rows, len(variables))``."""
    if design not in DESIGNS:
        raise StudyError(f"design = {design!r}: expected one of {', '.join(DESIGNS)}")
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 1:
        raise StudyError(f"samples = {samples!r}: expected a whole number >= 1")
    k = len(variables)
    from .._budget import check_samples

    if design == "grid":
        rows = 1
        for v in variables:
            rows *= len(v.values) if v.values is not None else int(samples)
        check_samples(rows, f"samples = {samples}, design = 'grid' over {k} parameters")
    else:
        check_samples(int(samples), f"samples = {samples}")
    if design == "grid":
        axes = [np.asarray(v.values) if v.values is not None
                else v.dist.ppf((np.arange(samples) + 0.5) / samples) for v in variables]
        mesh = np.meshgrid(*axes, indexing="ij")
        return np.column_stack([m.ravel() for m in mesh]) if k else np.zeros((1, 0))
    rng = np.random.default_rng(seed)
    if design == "monte-carlo":
        cols = [rng.choice(np.asarray(v.values), samples) if v.values is not None
                else np.asarray(v.dist.rvs(size=samples, random_state=rng), dtype=float) for v in variables]
        return np.column_stack(cols) if k else np.zeros((samples, 0))
    from scipy.stats import qmc

    u = qmc.LatinHypercube(d=max(k, 1), seed=rng).random(samples)
    cols = []
    for j, v in enumerate(variables):
        if v.values is not None:
            vals = np.asarray(v.values)
            cols.append(vals[np.minimum((u[:, j] * vals.size).astype(int), vals.size - 1)])
        else:
            cols.append(v.dist.ppf(u[:, j]))
    return np.column_stack(cols) if k else np.zeros((samples, 0))
