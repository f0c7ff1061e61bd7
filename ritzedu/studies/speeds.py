"""Sensitivities of critical speeds and of the onset speed, from the eigenvalue sensitivities.

A critical speed of order n solves f(Omega, p) = Im lambda(Omega, p) - n Omega = 0
(theory: docs/theory/state_space.md); by the implicit-function theorem

    dOmega_c/dp = -Im(d lambda/dp) / (Im(d lambda/dOmega) - n),

with both partial derivatives of lambda at Omega_c from one eigen-solve
(:func:`ritzedu.studies.sensitivity.eigenvalue_derivative`; d lambda/dOmega
includes G1, K_circ1 and speed-dependent bearings). The onset speed solves
Re lambda(Omega, p) = 0, so dOmega_o/dp = -Re(d lambda/dp) / Re(d lambda/dOmega)
(theory: docs/theory/stability.md).
"""

from __future__ import annotations

import numpy as np

from .._api import speed_arguments
from ..results import Result, freeze
from .derivatives import matrix_derivative, speed_derivative
from .sensitivity import eigenvalue_derivatives, repeated_groups, resolve_parameters

__all__ = ["SpeedSensitivity", "critical_speed_sensitivity", "onset_speed_sensitivity", "mode_at"]


def mode_at(system, speed, eigenvalue):
    """``(modes, k)``: the :class:`~ritzedu.studies.modes.Modes` at ``speed`` and the index (into
    ``modes.all_eigenvalues``) of the eigenvalue nearest ``eigenvalue``."""
    from .modes import Modes

    modal = Modes(system, speed)
    k = int(np.argmin(np.abs(modal.all_eigenvalues - eigenvalue)))
    return modal, k


def _partials(system, derivs, speed, eigenvalue):
    """``(lambda, d lambda/dp (P,), d lambda/dOmega, vector)`` of the mode nearest ``eigenvalue`` at
    ``speed``."""
    modal, k = mode_at(system, speed, eigenvalue)
    both = eigenvalue_derivatives(modal, [d.at(speed) for d in derivs] + [speed_derivative(system, speed)], [k])[0]
    if repeated_groups(modal, [k]):
        # two branches meet here and a change of p and of the speed split them along different
        # directions: no one branch crosses, and the speed's derivative is not defined
        import warnings

        warnings.warn(f"the eigenvalue {complex(modal.all_eigenvalues[k]):.6g} at speed {speed:g} is repeated: "
                      "the derivative of a speed defined by it is not defined (NaN); perturb the model "
                      "(e.g. unequal y and z stiffness) to separate the modes", RuntimeWarning, stacklevel=4)
        both = np.full_like(both, np.nan)
    dp, dw = both[:-1], both[-1]
    return modal.all_eigenvalues[k], dp, dw, modal.all_vectors[:, k]


class SpeedSensitivity(Result):
    """d(speed)/dp of critical speeds (``kind="critical"``) or of the onset speed (``"onset"``).

    Made by :func:`~ritzedu.critical_speed_sensitivity` or
    :func:`~ritzedu.onset_speed_sensitivity` from one eigen-solve at each speed (theory:
    docs/theory/state_space.md, Eqs. (7.7)-(7.8)). Dimensionless.

    Attributes
    ----------
    speeds : ndarray of float, shape (K,)
        The critical speeds (or the one onset speed).
    orders : ndarray of int, shape (K,)
        nX order of each critical speed.
    whirl : ndarray of str, shape (K,)
        Each speed's mode whirl.
    parameters : list of str
        The P parameter paths.
    values : ndarray of float, shape (P,)
        Their values.
    derivatives : ndarray of float, shape (K, P)
        dOmega/dp.
    relative : ndarray of float, shape (K, P)
        p dOmega/dp, the change of speed per unit relative change of p.
    eigenvalues : ndarray of complex, shape (K,)
        lambda at each speed.
    vectors : ndarray of complex, shape (2n, K)
        The modes (state vectors).

    See Also
    --------
    ritzedu.critical_speed_sensitivity, ritzedu.onset_speed_sensitivity
    ritzedu.sensitivity : derivatives of the eigenvalues at one speed.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.onset_speed_sensitivity("crosscoupled", ["bearings[0].kyz[1]"], max_speed=15,
    ...                                     count=11, terms=6)
    >>> print(result.table())  # inherited from ritzedu.results.Result
    #  onset speed    whirl           parameter  value  dOmega/dp  p dOmega/dp
    -  -----------  -------  ------------------  -----  ---------  -----------
    1      10.0239  forward  bearings[0].kyz[1]     25  -0.100298     -2.50746
    """

    def __init__(self, system, kind, speeds, orders, whirl, eigenvalues, vectors, parameters, values, derivatives):
        self.system = system
        self.kind = kind
        self.speeds = freeze(np.asarray(speeds, dtype=float))
        self.orders = list(orders)
        self.whirl = list(whirl)
        self.eigenvalues = freeze(np.asarray(eigenvalues, dtype=complex))
        self.vectors = vectors
        self.parameters = list(parameters)
        self.values = freeze(np.asarray(values, dtype=float))
        self.derivatives = freeze(np.asarray(derivatives, dtype=float).reshape(len(self.speeds), len(self.parameters)))

    @property
    def relative(self):
        """p dOmega/dp, (K, P): the change of each speed per unit relative change of each parameter."""
        return self.derivatives * self.values[None, :]

    def predict(self, changes: dict):
        """First-order estimate of the speeds for parameter changes ``{path: delta}``: shape (K,).

        Parameters
        ----------
        changes : dict of str to float
            Absolute change of each parameter, by path (a path not given: no change).

        Returns
        -------
        ndarray of float, shape (K,)
            speeds + derivatives @ delta (dimensionless).
        """
        delta = np.array([float(changes.get(p, 0.0)) for p in self.parameters])
        return self.speeds + self.derivatives @ delta

    def frame(self):
        """A tidy pandas DataFrame: one row per (speed, parameter).

        Returns
        -------
        pandas.DataFrame
            The rows of ``table()``, one column per key.
        """
        import pandas as pd

        keys = ["index", "speed", "whirl", "parameter", "value", "derivative", "relative"]
        return pd.DataFrame([dict(zip(keys, row)) for row in self._rows()])

    def _columns(self):
        return ["#", f"{self.kind} speed", "whirl", "parameter", "value", "dOmega/dp", "p dOmega/dp"]

    def _rows(self):
        return [[i + 1, float(s), self.whirl[i], p, float(self.values[k]), float(self.derivatives[i, k]),
                 float(self.relative[i, k])]
                for i, s in enumerate(self.speeds) for k, p in enumerate(self.parameters)]

    def _data(self):
        return {"kind": self.kind, "parameters": self.parameters, "values": self.values,
                "speeds": [{"speed": float(s), "order": self.orders[i], "whirl": self.whirl[i],
                            "derivatives": dict(zip(self.parameters, self.derivatives[i].tolist()))}
                           for i, s in enumerate(self.speeds)]}

    def _title(self):
        return f"Sensitivities of the {self.kind} speeds of {self.system.rotor.name!r} ({self.system.label})"

    def _plot(self, ax, index=0, change=0.1, **kwargs):
        """Tornado chart: the change of speed ``index`` for a relative ``change`` of each parameter."""
        from ..plotting.studies import plot_tornado

        from .._validate import index as checked

        index = checked(index, len(self.speeds), "index", f"{self.kind} speeds")
        label = f"change of {self.kind} speed {index + 1} ({self.speeds[index]:.4g})"
        return plot_tornado(self.parameters, self.relative[index] * change, ax=ax, xlabel=label, change=change,
                            **kwargs)


@speed_arguments("max_speed")
def critical_speed_sensitivity(model, parameters=None, critical_speeds=None, max_speed=50.0, orders=(1,),
                               basis="free-free-eb", terms=10) -> SpeedSensitivity:
    """dOmega_c/dp of every critical speed of ``model`` (found up to ``max_speed`` unless given).

    A critical speed of order n solves Im lambda(Omega, p) - n Omega = 0, so by the
    implicit-function theorem dOmega_c/dp = -Im(d lambda/dp) / (Im(d lambda/dOmega) - n),
    with both partial derivatives of lambda from one eigen-solve and the left eigenvector
    (theory: docs/theory/state_space.md, Eqs. (7.7)-(7.8)).

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        An assembled system, a Rotor, a TOML file or an example name.
    parameters : sequence of str, optional
        Parameter paths such as ``"bearings[0].kyy"``, ``"disks[0].mass_ratio"``,
        ``"shaft.kappa_prime"`` (default: every scalar parameter of the rotor).
    critical_speeds : CriticalSpeeds, optional
        The critical speeds to differentiate (default: :func:`find_critical_speeds` up to
        ``max_speed``).
    max_speed : float or Speed, default 50.0
        Top of the search when ``critical_speeds`` is not given (dimensionless or in units).
    orders : sequence of int, default (1,)
        Excitation orders of that search, whole numbers >= 1.
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled.
    terms : int, default 10
        N, functions per displacement series.

    Returns
    -------
    SpeedSensitivity
        ``speeds`` (K,), ``orders``, ``whirl``, ``parameters`` (P,) and their ``values``,
        ``derivatives`` (K, P) dOmega_c/dp and ``relative`` (K, P) p dOmega_c/dp, all
        dimensionless; ``.plot()`` draws a tornado chart.

    Raises
    ------
    UsageError
        ``critical_speeds`` is not a result of :func:`find_critical_speeds`.
    AnalysisError, ModelError
        An empty or malformed ``parameters`` list, or a path naming no scalar parameter.

    See Also
    --------
    sensitivity : d lambda/dp of every mode at one speed.
    onset_speed_sensitivity : the same for the onset speed.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.critical_speed_sensitivity("lee2002", ["bearings[0].kyy", "disks[0].mass_ratio"],
    ...                                        max_speed=20, terms=6)
    >>> [[f"{d:.4f}" for d in row] for row in result.relative]
    [['0.0487', '-1.5416'], ['0.0064', '-1.5911']]
    """
    from ..analysis import find_critical_speeds
    from ..analysis.critical import search_count
    from ..analysis.eigen import classify_modes
    from ..analysis.modal import as_system

    system = as_system(model, basis, terms)
    paths = resolve_parameters(system.rotor, parameters)
    derivs = [matrix_derivative(system, p) for p in paths]
    if critical_speeds is None:
        critical_speeds = find_critical_speeds(system, max_speed=max_speed, orders=orders,
                                               count=search_count(max_speed))
    critical_speeds = _given_critical_speeds(critical_speeds)
    rows, lams, vecs = [], [], []
    for c in critical_speeds:
        lam, dp, dw, vec = _partials(system, derivs, c.speed, c.eigenvalue)
        rows.append(-dp.imag / (dw.imag - c.order))
        lams.append(lam)
        vecs.append(vec)
    vectors = np.column_stack(vecs) if vecs else np.zeros((2 * system.n, 0), dtype=complex)
    whirl = list(classify_modes(system, vectors)[1]) if vecs else []
    return SpeedSensitivity(system, "critical", [c.speed for c in critical_speeds],
                            [c.order for c in critical_speeds], whirl, lams, vectors, paths,
                            [d.value for d in derivs], np.array(rows).reshape(len(rows), len(paths)))


@speed_arguments("max_speed")
def onset_speed_sensitivity(model, parameters=None, max_speed=50.0, count=201, basis="free-free-eb",
                            terms=10) -> SpeedSensitivity:
    """dOmega_o/dp of the onset speed of instability (none when stable up to ``max_speed``).

    The onset speed solves Re lambda(Omega, p) = 0 (theory: docs/theory/stability.md), so
    dOmega_o/dp = -Re(d lambda/dp) / Re(d lambda/dOmega), with the eigenvalue derivatives of
    docs/theory/state_space.md, Eqs. (7.7)-(7.8), from one eigen-solve at the onset found by
    :func:`stability`.

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        An assembled system, a Rotor, a TOML file or an example name.
    parameters : sequence of str, optional
        Parameter paths, e.g. ``"bearings[0].kyz[1]"`` (an entry of a speed-dependent
        coefficient) or ``"shaft.internal_damping"`` (default: every scalar parameter).
    max_speed : float or Speed, default 50.0
        Top of the stability search, > 0 (dimensionless or in units).
    count : int, default 201
        Speeds of the search grid, >= 2.
    basis : str or BasisFamily, default "free-free-eb"
        Family of the Ritz series (ignored for an assembled system).
    terms : int, default 10
        N, the size of each displacement series, >= 1.

    Returns
    -------
    SpeedSensitivity
        ``kind="onset"``: one row (``speeds`` (1,), ``derivatives`` (1, P), ``relative``) at
        the onset, or none (0 rows) when the rotor is stable up to ``max_speed`` or unstable
        from the start.

    Raises
    ------
    AnalysisError, ModelError
        A malformed ``parameters`` list or path, or bad speeds (see :func:`stability`).

    See Also
    --------
    stability : the onset speed.
    stability_map : the onset speed over a grid of parameter values.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.onset_speed_sensitivity("crosscoupled", ["bearings[0].kyz[1]"], max_speed=15,
    ...                                     count=11, terms=6)
    >>> f"{result.speeds[0]:.3f}", f"{result.derivatives[0, 0]:.4f}"
    ('10.024', '-0.1003')
    """
    from ..analysis import stability
    from ..analysis.modal import as_system

    system = as_system(model, basis, terms)
    paths = resolve_parameters(system.rotor, parameters)
    derivs = [matrix_derivative(system, p) for p in paths]
    result = stability(system, max_speed=max_speed, count=count)
    if result.onset is None or result.onset.kind != "onset":
        return SpeedSensitivity(system, "onset", [], [], [], [], np.zeros((2 * system.n, 0), dtype=complex),
                                paths, [d.value for d in derivs], np.zeros((0, len(paths))))
    lam, dp, dw, vec = _partials(system, derivs, result.onset_speed, result.eigenvalue)
    return SpeedSensitivity(system, "onset", [result.onset_speed], [None], [result.whirl], [lam], vec[:, None],
                            paths, [d.value for d in derivs], (-dp.real / dw.real)[None, :])


def _given_critical_speeds(critical_speeds):
    """The ``critical_speeds`` argument as a list of CriticalSpeed (what find_critical_speeds gives)."""
    from .._validate import _show
    from ..errors import UsageError

    def usable(c):
        return all(hasattr(c, a) for a in ("speed", "eigenvalue", "order"))

    items = list(critical_speeds) if hasattr(critical_speeds, "__iter__") else None
    if items is None or not all(usable(c) for c in items):
        bad = critical_speeds if items is None else next(c for c in items if not usable(c))
        raise UsageError(f"critical_speeds: {_show(bad)} is not a critical speed; expected the result of "
                         "ritzedu.find_critical_speeds (or campbell(...).critical_speeds()), or None to find them")
    return items
