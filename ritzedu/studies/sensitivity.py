"""Eigenvalue sensitivities from one solve: d lambda_j / dp for every mode and parameter.

The state-space pencil (theory: docs/theory/state_space.md, Eqs. 24-28) is
R Phi_j = lambda_j S Phi_j with bi-orthonormal left eigenvectors,
PhiL^T S Phi = I. Differentiating R Phi = lambda S Phi and multiplying by PhiL_j^T
(the left eigenvector removes the unknown d Phi_j) gives

    d lambda_j / dp = PhiL_j^T (dR/dp - lambda_j dS/dp) Phi_j.

The system is not self-adjoint (gyroscopic G, damping, cross-coupled or
circulatory stiffness): PhiL_j is not Phi_j, and using Phi_j in its place gives
the wrong derivative. With D = C + G and Phi = [p1; p2], PhiL = [l1; l2]:

* paper form, S = [[-K, 0], [0, M]], R = -[[0, K], [K, D]]:
  d lambda = -(l1^T dK p2 + l2^T dK p1 + l2^T dD p2) - lambda (-l1^T dK p1 + l2^T dM p2)
* rigid-body form, S = diag(I, M), R = [[0, I], [-K, -D]]:
  d lambda = -(l2^T dK p1 + l2^T dD p2) - lambda l2^T dM p2

Both reduce to the same number: with Phi = [q; lambda q] (X = [q; q_t]) and y the lower
half of PhiL, d lambda = -y^T (lambda^2 dM + lambda dD + dK) q, the sensitivity of the
quadratic eigenproblem (lambda^2 M + lambda D + K) q = 0 with the normalisation that the
state-space bi-orthonormality implies. That is what is computed. The same
formula with d/dOmega (dD = G1 + dCb/dOmega, dK = K_circ1 + dKb/dOmega) gives
the eigenvalues' speed derivatives.

A repeated eigenvalue (the y and z modes of an isotropic rotor at rest, forward and backward
whirl together) has no derivative of its own: a change of p splits it, and the formula above
with whichever eigenvectors the solver returned in the eigenspace gives arbitrary numbers.
For such modes (:func:`repeated_groups`, equal to 1e-6 relative) the derivatives are the
eigenvalues of the cluster's reduced k x k problem (:func:`cluster_derivatives`), the
directional derivatives of the branches for an increase of p, and the result says which
modes they are (``SensitivityResult.repeated``, and a warning).
"""

from __future__ import annotations

import numpy as np

from .._api import speed_arguments
from ..results import Result, freeze
from .derivatives import matrix_derivative, speed_derivative

__all__ = ["eigenvalue_derivative", "eigenvalue_derivatives", "cluster_derivatives", "repeated_groups",
           "SensitivityResult", "sensitivity", "resolve_parameters"]


def eigenvalue_derivatives(modal, mats, index=None):
    """d lambda / dp for a list of ``(dM, dD, dK)`` (one per parameter): complex ``(m, P)``.

    ``modal``: a :class:`~ritzedu.studies.modes.Modes` or a ModalResult (whose own left
    eigenvectors, of its state-space form, are then used).
    ``index``: which of ``modal.all_eigenvalues`` (default ``modal.index``, one per pair).
    Uses the reduced form -y^T (lambda^2 dM + lambda dD + dK) q (module docstring): one
    stacked real matrix product per matrix kind for all parameters at once. The modes of a
    repeated eigenvalue (:func:`repeated_groups`) get the eigenvalues of the cluster's reduced
    matrix instead (:func:`cluster_derivatives`).
    """
    from .modes import left_lower

    index = modal.index if index is None else np.asarray(index)
    n = modal.system.n
    lam = modal.all_eigenvalues[index]
    q = modal.all_vectors[:n, index]
    y = left_lower(modal, index)
    out = -_bilinear(mats, y, q, lam).T
    for positions in repeated_groups(modal, index):
        out[positions] = cluster_derivatives(modal, mats, index[positions[0]])[:positions.size]
    return out


def _bilinear(mats, y, q, lam):
    """sum_kind weight * y_j^T A_p q_j for every parameter p and mode j: ``(P, m)``."""
    n, m = q.shape
    count = len(mats)
    out = np.zeros((count, m), dtype=complex)
    for part, weight in ((0, lam * lam), (1, lam), (2, 1.0)):
        A = np.stack([np.asarray(mat[part], dtype=float) for mat in mats]).reshape(count * n, n)
        T = (A @ q.real + 1j * (A @ q.imag)).reshape(count, n, m)
        out += weight * np.sum(T * y[None, :, :], axis=1)
    return out


def _cluster_source(modal):
    """Right and left eigenvectors from one solve (a ModalResult: consistent within a cluster)."""
    return modal.modal() if hasattr(modal, "modal") else modal


def repeated_groups(modal, index):
    """Positions into ``index`` of the modes that share a repeated eigenvalue, one array per
    eigenvalue (sizes >= 1: a selected mode whose twin is not selected is a group too)."""
    from ..analysis.eigen import _clusters

    index = np.asarray(index)
    lam = modal.all_eigenvalues
    out = []
    for group in _clusters(lam):
        positions = np.nonzero(np.isin(index, group))[0]
        if positions.size:
            order = np.lexsort((lam[index[positions]].real, lam[index[positions]].imag))
            out.append(positions[order])
    return out


def cluster_derivatives(modal, mats, member):
    """The derivatives of the k eigenvalues that split from the repeated eigenvalue of mode ``member``
    (an index into ``modal.all_eigenvalues``): complex ``(k, P)``, each column sorted by
    (Im, Re) ascending.

    For a semisimple eigenvalue lambda of multiplicity k with bi-orthonormal right and left
    eigenvectors Phi_c, PhiL_c of the cluster (PhiL_c^T S Phi_c = I), a change dp splits it into
    lambda + dp mu_i + o(dp), mu_i the eigenvalues of the k x k matrix
    E = PhiL_c^T (dR - lambda dS) Phi_c = -Y^T (lambda^2 dM + lambda dD + dK) Q (the reduced form
    of the module docstring, entry by entry; theory: docs/theory/state_space.md). These are the
    one-sided derivatives of the branches for an increase of p (for a decrease the same values,
    reversed in order: the derivative is directional). Different parameters split the cluster
    along different directions, so row i of one column and of another are not one mode. A
    defective eigenvalue (a Jordan block, which splits like sqrt(dp)) has no derivative: the
    left eigenvectors raise :class:`~ritzedu.errors.AnalysisError` naming it.
    """
    from ..analysis.eigen import _clusters

    source = _cluster_source(modal)
    target = modal.all_eigenvalues[member]
    lam = source.all_eigenvalues
    group = next((g for g in _clusters(lam) if np.min(np.abs(lam[g] - target)) <= 1e-6 * max(abs(target), 1e-300)),
                 None)
    if group is None:  # the other solve did not see a cluster: the nearest eigenvalue alone
        group = np.array([int(np.argmin(np.abs(lam - target)))])
    n = modal.system.n
    centre = lam[group].mean()
    q = source.all_vectors[:n, group]
    y = source.all_left_vectors[n:, group]
    out = np.zeros((group.size, len(mats)), dtype=complex)
    for p, mat in enumerate(mats):
        A = centre ** 2 * np.asarray(mat[0]) + centre * np.asarray(mat[1]) + np.asarray(mat[2])
        mu = np.linalg.eigvals(-(y.T @ A @ q))
        out[:, p] = mu[np.lexsort((mu.real, mu.imag))]
    return out


def eigenvalue_derivative(modal, mats, index=None):
    """d lambda / dp of the modes of ``modal`` (Modes or ModalResult) for ``mats = (dM, dD, dK)``.

    ``index``: which of ``modal.all_eigenvalues`` (default ``modal.index``, one per pair).
    Returns a complex array of their derivatives.
    """
    return eigenvalue_derivatives(modal, [mats], index)[:, 0]


def resolve_parameters(rotor, parameters):
    """A list of parameter paths: ``None`` means every scalar parameter of the rotor."""
    from ..errors import AnalysisError
    from ..model.edit import parameter_paths

    if parameters is None:
        return parameter_paths(rotor)
    if isinstance(parameters, str):
        return [parameters]
    try:
        out = list(parameters)
    except TypeError:
        raise AnalysisError(f"parameters = {parameters!r}: expected a list of paths like 'bearings[0].kyy'") from None
    if not out or not all(isinstance(p, str) for p in out):
        raise AnalysisError(f"parameters = {parameters!r}: expected a non-empty list of paths like "
                            "'bearings[0].kyy'")
    return out


class SensitivityResult(Result):
    """d lambda_j / dp for the modes at one speed (one per conjugate pair, ascending frequency).

    Made by :func:`~ritzedu.sensitivity` from the left and right eigenvectors (theory:
    docs/theory/state_space.md, Eq. (7.7)). Dimensionless, like the parameters themselves.

    Attributes
    ----------
    speed : float
        Dimensionless spin speed Omega, >= 0.
    parameters : list of str
        The P parameter paths (``"bearings[0].kyy"``).
    values : ndarray of float, shape (P,)
        Their current values.
    eigenvalues : ndarray of complex, shape (m,)
        lambda_j, one per conjugate pair, ascending frequency.
    derivatives : ndarray of complex, shape (m, P)
        d lambda_j / dp.
    speed_derivatives : ndarray of complex, shape (m,)
        d lambda_j / dOmega.
    whirl : ndarray of str, shape (m,)
        Each mode's whirl label.
    relative : ndarray of complex, shape (m, P)
        p d lambda_j / dp, the change of lambda per unit relative change of p.
    methods : list of str
        How each dR/dp was obtained (``"analytic"``, ``"same-basis difference"``, ...).
    repeated : list of list of int
        Mode numbers (1-based) sharing a repeated eigenvalue: their rows are the one-sided
        derivatives of the branches that split from it for an increase of p, sorted by
        (Im, Re) per parameter (module docstring), not of one mode each.

    See Also
    --------
    ritzedu.sensitivity : computes it.
    ritzedu.critical_speed_sensitivity : derivatives of the critical speeds instead.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.sensitivity("lee2002", 10.0, ["bearings[0].kyy"], terms=6)
    >>> result.methods, list(result.whirl[:2]), result.repeated
    (['analytic'], ['backward', 'forward'], [])
    >>> f"{result.relative[0, 0].imag:.4f}"
    '0.0397'
    """

    def __init__(self, system, speed, parameters, values, eigenvalues, derivatives, speed_derivatives, whirl,
                 methods, repeated=()):
        self.system = system
        self.repeated = [list(g) for g in repeated]
        self.speed = float(speed)
        self.parameters = list(parameters)
        self.values = freeze(np.asarray(values, dtype=float))
        self.eigenvalues = freeze(np.asarray(eigenvalues))
        self.derivatives = freeze(np.asarray(derivatives))
        self.speed_derivatives = freeze(np.asarray(speed_derivatives))
        self.whirl = list(whirl)
        self.methods = list(methods)

    @property
    def relative(self):
        """p d lambda_j / dp, (m, P) complex: the change of lambda per unit relative change of each
        parameter."""
        return self.derivatives * self.values[None, :]

    def frame(self):
        """A tidy pandas DataFrame: one row per (mode, parameter).

        Returns
        -------
        pandas.DataFrame
            The rows of ``table()``, one column per key.
        """
        import pandas as pd

        return pd.DataFrame([dict(zip(self._keys, row)) for row in self._rows()])

    _keys = ["mode", "frequency", "growth_rate", "whirl", "parameter", "value", "d_growth_rate", "d_frequency",
             "relative_d_frequency"]

    def _columns(self):
        return ["mode", "frequency", "Re(lambda)", "whirl", "parameter", "value", "d Re(lambda)/dp",
                "d Im(lambda)/dp", "p d Im/dp"]

    def _rows(self):
        rows = []
        for j, lam in enumerate(self.eigenvalues):
            for k, path in enumerate(self.parameters):
                d = self.derivatives[j, k]
                rows.append([j + 1, float(lam.imag), float(lam.real), self.whirl[j], path, float(self.values[k]),
                             float(d.real), float(d.imag), float((self.values[k] * d).imag)])
        return rows

    def _data(self):
        return {"speed": self.speed, "parameters": self.parameters, "values": self.values,
                "repeated": self.repeated,
                "modes": [{"eigenvalue": complex(lam), "whirl": self.whirl[j],
                           "derivatives": {p: complex(self.derivatives[j, k]) for k, p in enumerate(self.parameters)},
                           "speed_derivative": complex(self.speed_derivatives[j])}
                          for j, lam in enumerate(self.eigenvalues)]}

    def _title(self):
        note = "".join(f"; modes {', '.join(map(str, g))} share a repeated eigenvalue (one-sided derivatives "
                       "of the branches that split from it, sorted by frequency change)" for g in self.repeated)
        return (f"Eigenvalue sensitivities of {self.system.rotor.name!r} at speed {self.speed:g} "
                f"({self.system.label}){note}")

    def _plot(self, ax, mode=0, quantity="frequency", change=0.1, **kwargs):
        """Tornado chart of mode ``mode``'s frequency (or ``quantity="growth_rate"``) for a relative
        ``change`` of every parameter (see :func:`ritzedu.plotting.studies.plot_tornado`)."""
        from ..plotting.studies import plot_tornado

        part = np.imag if quantity == "frequency" else np.real
        effect = part(self.relative[mode]) * change
        label = f"mode {mode + 1} {quantity.replace('_', ' ')} change"
        return plot_tornado(self.parameters, effect, ax=ax, xlabel=label, change=change, **kwargs)


@speed_arguments("speed")
def sensitivity(model, speed, parameters=None, basis="free-free-eb", terms=10, form=None) -> SensitivityResult:
    """d lambda_j / dp of every mode of ``model`` at ``speed`` for each parameter path.

    One eigen-solve (right and left eigenvectors) serves every parameter: d lambda/dp =
    Phi_L^T (dR/dp - lambda dS/dp) Phi (theory: docs/theory/state_space.md, Eq. (7.7); Eq. (7.8)
    in second-order form; repeated eigenvalues as in its "Repeated eigenvalues" section); see
    the module docstring for how dR/dp is obtained.

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        An assembled system, a Rotor, a model file or an example name.
    speed : float, Speed or str
        Spin speed, dimensionless, >= 0 (or in units on a model with scales).
    parameters : sequence of str, optional
        Paths such as ``"bearings[0].kyy"``, ``"disks[0].mass_ratio"``, ``"shaft.kappa_prime"``
        (default: every scalar parameter of the rotor).
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled.
    terms : int, default 10
        N, functions per displacement series.
    form : {None, "paper", "identity", "auto"}, default None
        None: the left eigenvectors from the inverse of the right ones
        (``ritzedu.studies.modes``); otherwise the left eigenvectors of that state-space
        pencil (:class:`~ritzedu.analysis.ModalResult`).

    Returns
    -------
    SensitivityResult
        ``eigenvalues`` (m,), ``derivatives`` (m, P) complex d lambda_j/dp, ``relative`` (m, P)
        p d lambda_j/dp, ``speed_derivatives`` (m,) d lambda_j/dOmega, ``whirl``, ``methods``
        and ``repeated`` (1-based mode numbers sharing a repeated eigenvalue: their rows are the
        one-sided derivatives of the branches that split from it); dimensionless.

    Raises
    ------
    AnalysisError, ModelError
        A negative ``speed``, or a malformed ``parameters`` list or path.

    Warns
    -----
    RuntimeWarning
        When modes share repeated eigenvalues (their rows are branch derivatives).

    See Also
    --------
    critical_speed_sensitivity, onset_speed_sensitivity : derivatives of speeds.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.sensitivity("lee2002", 10.0, ["bearings[0].kyy"], terms=6)
    >>> result.derivatives.shape, f"{result.derivatives[0, 0].imag:.2e}"
    ((24, 1), '9.74e-05')
    """
    from .._validate import nonnegative
    from ..analysis.eigen import classify_modes
    from ..analysis.modal import ModalResult, as_system
    from .modes import Modes
    from ..errors import AnalysisError

    speed = nonnegative("speed", speed, AnalysisError)
    system = as_system(model, basis, terms)
    paths = resolve_parameters(system.rotor, parameters)
    derivs = [matrix_derivative(system, p) for p in paths]
    modal = Modes(system, speed) if form is None else ModalResult(system, speed, form)
    both = eigenvalue_derivatives(modal, [d.at(speed) for d in derivs] + [speed_derivative(system, speed)])
    table, dspeed = both[:, :-1], both[:, -1]
    whirl = modal.whirl if form is not None else classify_modes(system, modal.vectors)[1]
    repeated = [[int(j) + 1 for j in g] for g in repeated_groups(modal, modal.index) if g.size > 1]
    if repeated:
        import warnings

        warnings.warn(f"sensitivity at speed {speed:g}: modes {repeated} share repeated eigenvalues; their "
                      "derivatives are those of the branches that split from each (one-sided, for an increase "
                      "of the parameter, sorted by frequency change), not of one mode each", RuntimeWarning,
                      stacklevel=3)
    return SensitivityResult(system, speed, paths, [d.value for d in derivs], modal.eigenvalues, table, dspeed,
                             whirl, [d.method for d in derivs], repeated)
