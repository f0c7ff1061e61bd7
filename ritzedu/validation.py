"""Validation cases: what ritzedu is checked against, each with its source and tolerance.

Every case pairs a *reference* (a closed form computed here from its formula with numpy/scipy only,
a statement of the paper, or an independent method: the Timoshenko finite-element model
``ritzedu.fem``) with a *computation* through ritzedu's public API, and says how they are
compared. The test suite runs every case (``tests/test_validation.py``) and the documentation's
validation page renders the same runs, so the page shows the values the tests check.

>>> from ritzedu import validation
>>> report = validation.run_all()            # doctest: +SKIP
>>> report.passed                            # doctest: +SKIP
True

Comparisons (``Case.check``): ``"rel"`` max relative error <= tolerance; ``"abs"`` max absolute
error <= tolerance; ``"equal"`` equal values; ``"range"`` the value lies in the closed interval
``reference``.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .results import Result, freeze

__all__ = ["Case", "Outcome", "ValidationReport", "CASES", "GROUPS", "run", "run_all"]

GROUPS = {
    "closed-form": "Closed forms (exact solutions of the same shaft equations)",
    "paper": "The paper's statements on its Fig. 2 rotor (lee2002, free-free-eb, N = 10)",
    "fem": "The finite-element comparison (Timoshenko elements, ritzedu.fem)",
    "convergence": "Convergence of the Ritz series on lee2002",
}


@dataclass(frozen=True)
class Case:
    """One validation case: ``compute()`` is compared with ``reference()`` by ``check``."""

    id: str
    group: str
    quantity: str
    source: str
    reference: Callable[[], object]
    compute: Callable[[], object]
    check: str = "rel"
    tolerance: float = 0.0


@dataclass(frozen=True)
class Outcome:
    """The result of one case: reference and computed values, the error measure, pass/fail."""

    case: Case
    reference: object
    value: object
    error: float | None
    passed: bool


def _max_rel(value, reference):
    value, reference = np.atleast_1d(np.asarray(value, float)), np.atleast_1d(np.asarray(reference, float))
    if value.shape != reference.shape:
        return np.inf
    return float(np.max(np.abs(value / reference - 1.0)))


def run(case: Case) -> Outcome:
    """Run one case.

    Parameters
    ----------
    case : Case
        One of ``CASES``.

    Returns
    -------
    Outcome
        The reference, the computed value, the error (None for ``equal`` and ``range``
        checks) and whether the case passed.

    Raises
    ------
    ValueError
        The case's ``check`` is not one of rel, abs, equal or range.
    """
    reference, value = case.reference(), case.compute()
    if case.check == "rel":
        error = _max_rel(value, reference)
        passed = error <= case.tolerance
    elif case.check == "abs":
        diff = np.abs(np.asarray(value, float) - np.asarray(reference, float))
        error = float(np.max(diff))
        passed = error <= case.tolerance
    elif case.check == "equal":
        error, passed = None, value == reference
    elif case.check == "range":
        lo, hi = reference
        error, passed = None, bool(lo <= value <= hi)
    else:
        raise ValueError(f"case {case.id!r}: check = {case.check!r}, expected rel, abs, equal or range")
    return Outcome(case, reference, value, error, bool(passed))


class ValidationReport(Result):
    """Outcomes of a set of validation cases; ``passed`` when all passed.

    Parameters
    ----------
    outcomes : iterable of Outcome
        One per case run (:func:`run`).

    Attributes
    ----------
    outcomes : tuple of Outcome
        The outcomes, in the order given.
    passed : bool
        True when every case passed.
    errors : ndarray of float, shape (k,)
        Each case's error (relative or absolute, as its check says); NaN for a check
        without one (``equal``, ``range``).

    See Also
    --------
    run_all : runs every case (or one group).

    Examples
    --------
    >>> from ritzedu import validation
    >>> case = next(c for c in validation.CASES if c.id == "pinned-timoshenko")
    >>> report = validation.ValidationReport([validation.run(case)])
    >>> report.passed, bool(report.errors[0] < 1e-6)
    (True, True)
    """

    def __init__(self, outcomes):
        self.outcomes = tuple(outcomes)
        self.passed = all(o.passed for o in self.outcomes)
        self.errors = freeze(np.array([np.nan if o.error is None else o.error for o in self.outcomes]))

    def _title(self):
        return f"Validation: {sum(o.passed for o in self.outcomes)} of {len(self.outcomes)} cases pass"

    def _columns(self):
        return ("case", "quantity", "reference", "ritzedu", "error", "tolerance", "passed")

    def _rows(self):
        return [(o.case.id, o.case.quantity, format_value(o.reference), format_value(o.value),
                 "" if o.error is None else f"{o.error:.2g}", describe_tolerance(o.case), o.passed)
                for o in self.outcomes]

    def _data(self):
        return {"passed": self.passed, "cases": [
            {"id": o.case.id, "group": o.case.group, "quantity": o.case.quantity, "source": o.case.source,
             "check": o.case.check, "tolerance": o.case.tolerance, "error": o.error, "passed": o.passed}
            for o in self.outcomes]}


def run_all(group: str | None = None) -> ValidationReport:
    """Run every case (or those of one ``group``, a key of ``GROUPS``).

    Parameters
    ----------
    group : str, optional
        One of ``GROUPS`` (``"closed-form"``, ``"paper"``, ``"fem"``, ``"convergence"``);
        default: every case.

    Returns
    -------
    ValidationReport
        The outcomes, in the order of ``CASES``.

    Raises
    ------
    ValueError
        ``group`` is not a key of ``GROUPS``.

    See Also
    --------
    run : one case.
    """
    if group is not None and group not in GROUPS:
        raise ValueError(f"group = {group!r}: expected one of {', '.join(GROUPS)}")
    return ValidationReport(run(c) for c in CASES if group is None or c.group == group)


def format_value(value) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, tuple) and all(isinstance(v, str) for v in value):
        return ", ".join(value)
    if isinstance(value, tuple) and len(value) == 2 and all(np.isscalar(v) for v in value):
        return f"[{value[0]:.4g}, {value[1]:.4g}]"
    array = np.atleast_1d(np.asarray(value))
    if array.dtype.kind in "iub":
        return ", ".join(str(v) for v in array)
    return ", ".join(f"{v:.6g}" for v in array)


def describe_tolerance(case: Case) -> str:
    return {"rel": f"rel. <= {case.tolerance:g}", "abs": f"abs. <= {case.tolerance:g}",
            "equal": "equal", "range": "in range"}[case.check]


# ------------------------------------------------------------------------------ closed forms
STUBBY = dict(kappa=400.0, r=0.08)  # shear and rotary inertia change the frequencies by tens of per cent


def _beam(left, right, kappa, r):
    import ritzedu as rz

    return rz.Rotor(rz.Shaft(kappa, r), supports=rz.Supports(left, right), name=f"{left}-{right}")


def _plane_frequencies(rotor, family, n, count):
    """Lowest frequencies of the v-alpha plane at rest: K q = w^2 M q on the y blocks."""
    from scipy.linalg import eigh

    import ritzedu as rz

    system = rz.assemble(rotor, family, n)
    sl = slice(0, system.slices["alpha"].stop)
    w2 = eigh(system.K(0.0)[sl, sl], system.M[sl, sl], eigvals_only=True)
    return np.sqrt(np.clip(w2[:count], 0.0, None))


def pinned_timoshenko_frequencies(count=3, kappa=STUBBY["kappa"], r=STUBBY["r"]):
    """v = sin(k x), alpha = cos(k x), k = n pi: rho w^4 - (rho kappa' k^2 + k^2 + kappa') w^2 + kappa' k^4 = 0."""
    rho = r * r / 4.0
    k = np.pi * np.arange(1, count + 1)
    a, b, c = rho, -(rho * kappa * k**2 + k**2 + kappa), kappa * k**4
    return np.sqrt((-b - np.sqrt(b * b - 4 * a * c)) / (2 * a))


def pinned_spinning_whirls(speed, count=6, kappa=STUBBY["kappa"], r=STUBBY["r"]):
    """|w| of (kappa' k^2 - w^2)(k^2 + kappa' - rho w^2 + 2 rho Omega w) - kappa'^2 k^2 = 0 (w > 0 forward)."""
    rho = r * r / 4.0
    out = []
    for k in np.pi * np.arange(1, 9):
        coef = [rho, -2 * rho * speed, -(rho * kappa * k * k + k * k + kappa), 2 * rho * speed * kappa * k * k,
                kappa * k**4]
        out += [(abs(w), "forward" if w > 0 else "backward") for w in np.roots(coef).real]
    out.sort()
    return np.array([w for w, _ in out[:count]]), tuple(s for _, s in out[:count])


def cantilever_euler_bernoulli(count=3):
    """w_k = beta_k^2 with 1 + cos(beta) cosh(beta) = 0 (a slender clamped-free beam)."""
    from scipy.optimize import brentq

    g = lambda b: np.cos(b) + 1.0 / np.cosh(b)  # noqa: E731  (the equation divided by cosh)
    grid = np.linspace(0.5, (count + 1) * np.pi, 2000)
    vals = g(grid)
    roots = [brentq(g, grid[i], grid[i + 1], xtol=1e-14) for i in np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]]
    return np.array(roots[:count]) ** 2


def internal_damping_onset(c_e=0.5, eta=0.01):
    """Pinned-pinned slender shaft: forward whirl at w_1 = pi^2 goes unstable at Omega = w_1 + c_e/(eta w_1)."""
    w1 = np.pi**2
    return w1 + c_e / (eta * w1)


def _spinning_ritz(speed):
    import ritzedu as rz

    result = rz.modal(rz.assemble(_beam("pinned", "pinned", **STUBBY), "legendre", 16), speed)
    return result.frequencies[:6]


def _spinning_whirl(speed):
    import ritzedu as rz

    result = rz.modal(rz.assemble(_beam("pinned", "pinned", **STUBBY), "legendre", 16), speed)
    return tuple(result.whirl[:6])


def _internal_damping_ritz(c_e=0.5, eta=0.01):
    import ritzedu as rz

    shaft = rz.Shaft(1e6, 1e-3, external_damping=c_e, internal_damping=eta)
    rotor = rz.Rotor(shaft, supports=rz.Supports("pinned", "pinned"), name="pinned")
    return rz.stability(rz.assemble(rotor, "legendre", 12), max_speed=30.0, count=31).onset_speed


# ------------------------------------------------------------------------------ lee2002
@functools.lru_cache(maxsize=None)
def _lee_critical(basis="free-free-eb", terms=10):
    import ritzedu as rz

    system = rz.assemble(rz.load("lee2002"), basis, terms)
    return rz.campbell(system, max_speed=45.0, count=31).critical_speeds()


@functools.lru_cache(maxsize=None)
def _lee_fem_critical(elements=32):
    import ritzedu as rz

    system = rz.assemble_fem(rz.load("lee2002"), elements=elements)
    return rz.campbell(system, max_speed=45.0, count=10).critical_speeds(xtol=1e-8)


def _speeds(critical):
    return np.asarray(critical.speeds, float)


def _fe_deviations():
    """|Ritz N = 10 / FE - 1| of the six critical speeds, sorted: (largest, second largest)."""
    dev = np.sort(np.abs(_speeds(_lee_critical()) / _speeds(_lee_fem_critical()) - 1.0))
    return dev


def _last_coordinates():
    """Largest |q_j| of the last two coordinates of a field over the field's largest, worst field and
    worst of the six critical modes (free-free-eb, N = 10)."""
    import ritzedu as rz

    system = rz.assemble(rz.load("lee2002"), "free-free-eb", 10)
    worst = 0.0
    for c in _lee_critical():
        modal = rz.modal(system, c.speed)
        q = modal.vectors[: system.n, int(np.argmin(np.abs(modal.frequencies - c.speed)))]
        for field in ("v", "alpha", "w", "beta"):
            a = np.abs(q[system.slices[field]])
            worst = max(worst, float(a[-2:].max() / a.max()))
    return worst


def _max_error(basis, terms, reference=("piecewise-legendre", 18)):
    ref = _speeds(_lee_critical(*reference))
    return _max_rel(_speeds(_lee_critical(basis, terms)), ref)


CASES = (
    Case("pinned-timoshenko", "closed-form",
         "lowest three frequencies, stubby pinned-pinned shaft (kappa' = 400, r = 0.08), legendre N = 16",
         "Timoshenko frequency equation for v = sin(n pi x), alpha = cos(n pi x)",
         pinned_timoshenko_frequencies,
         lambda: _plane_frequencies(_beam("pinned", "pinned", **STUBBY), "legendre", 16, 3),
         "rel", 1e-6),
    Case("pinned-spinning", "closed-form",
         "six lowest whirl frequencies of the same shaft spinning at Omega = 30",
         "the quartic of the spinning Timoshenko shaft (gyroscopic term of the polar inertia r^2/2)",
         lambda: pinned_spinning_whirls(30.0)[0], lambda: _spinning_ritz(30.0), "rel", 1e-6),
    Case("pinned-spinning-whirl", "closed-form",
         "whirl direction of those six (forward: the root w > 0 of the quartic)",
         "sign of the quartic's roots",
         lambda: pinned_spinning_whirls(30.0)[1], lambda: _spinning_whirl(30.0), "equal"),
    Case("cantilever-euler-bernoulli", "closed-form",
         "lowest three frequencies of a slender cantilever (kappa' = 1e6, r = 1e-3), eb-modes N = 6",
         "Euler-Bernoulli: w = beta^2, 1 + cos(beta) cosh(beta) = 0 (shear and rotary inertia of "
         "this shaft lower them by about 5e-5)",
         cantilever_euler_bernoulli,
         lambda: _plane_frequencies(_beam("clamped", "free", 1e6, 1e-3), "eb-modes", 6, 3),
         "rel", 1e-4),
    Case("internal-damping-onset", "closed-form",
         "onset speed of a pinned shaft with internal (eta = 0.01) and external (c_e = 0.5) damping",
         "Omega = w_1 + c_e/(eta w_1), w_1 = pi^2 (the circulatory term of the rotating damping)",
         internal_damping_onset, _internal_damping_ritz, "rel", 1e-4),
    Case("paper-six-critical", "paper", "number of critical speeds below Omega = 45",
         "Sec. 5: six critical speeds in the range studied", lambda: 6, lambda: len(_lee_critical()), "equal"),
    Case("paper-first-two-whirl", "paper", "whirl of the first two critical speeds",
         "Sec. 5: the first backward, the second forward", lambda: ("backward", "forward"),
         lambda: tuple(c.whirl for c in list(_lee_critical())[:2]), "equal"),
    Case("paper-first-two-near-4", "paper", "the first two critical speeds",
         "Sec. 5: both near Omega = 4", lambda: (3.8, 4.3),
         lambda: float(np.max(_speeds(_lee_critical())[:2])), "range"),
    Case("paper-four-between-25-45", "paper", "critical speeds between Omega = 25 and 45",
         "Sec. 5: four between 25 and 45", lambda: 4,
         lambda: int(np.sum((_speeds(_lee_critical()) > 25) & (_speeds(_lee_critical()) < 45))), "equal"),
    Case("paper-damping-ratio", "paper", "largest modal damping ratio of the last four",
         "Sec. 5: strongly damped, damping ratios up to about 0.122", lambda: 0.122,
         lambda: max(c.damping_ratio for c in list(_lee_critical())[2:]), "abs", 0.002),
    Case("paper-fe-within-1-percent", "paper", "second-largest deviation from the FE critical speeds",
         "Sec. 5: agreement with the FE model within 1 % except one", lambda: (0.0, 0.01),
         lambda: float(_fe_deviations()[-2]), "range"),
    Case("paper-fe-one-at-2.5-percent", "paper", "largest deviation from the FE critical speeds",
         "Sec. 5: one critical speed at 2.5 %", lambda: (0.015, 0.035),
         lambda: float(_fe_deviations()[-1]), "range"),
    Case("paper-last-coordinates", "paper",
         "last two generalized coordinates over the largest (worst field, worst of the six modes)",
         "Sec. 6, Fig. 5: at N = 10 the last coordinates are about two orders of magnitude below the first",
         lambda: (0.0, 0.05), _last_coordinates, "range"),
    Case("fem-against-ritz", "fem", "six critical speeds of lee2002: 32 Timoshenko elements",
         "converged Ritz series (piecewise-legendre, N = 16)", lambda: _speeds(_lee_critical("piecewise-legendre", 16)),
         lambda: _speeds(_lee_fem_critical()), "rel", 1e-4),
    Case("fem-whirl", "fem", "whirl directions of the FE critical speeds",
         "the Ritz model's (free-free-eb, N = 10)", lambda: tuple(c.whirl for c in _lee_critical()),
         lambda: tuple(c.whirl for c in _lee_fem_critical()), "equal"),
    Case("convergence-piecewise-14", "convergence", "piecewise-legendre N = 14: max. rel. error",
         "against piecewise-legendre N = 18 (exponential convergence: a break at each station)",
         lambda: (0.0, 1e-5), lambda: _max_error("piecewise-legendre", 14), "range"),
    Case("convergence-free-free-eb-10", "convergence", "free-free-eb N = 10 (the paper's model): max. rel. error",
         "against piecewise-legendre N = 18; the paper's 2.5 % from the FE model", lambda: (0.015, 0.035),
         lambda: _max_error("free-free-eb", 10), "range"),
    Case("convergence-legendre-14", "convergence", "global legendre N = 14: max. rel. error",
         "algebraic convergence: the slope jump at the bearing x = 0.5 (more than 100 x piecewise N = 14)",
         lambda: (100 * _max_error("piecewise-legendre", 14), 1.0),
         lambda: _max_error("legendre", 14), "range"),
)
