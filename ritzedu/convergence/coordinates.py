"""Generalized-coordinate study (the paper's Section 6, Fig. 5).

At a critical speed the eigenvector's displacement part q = [q_v; q_alpha;
q_w; q_beta] (Eq. 17; theory: docs/theory/ritz_series.md) says how much each Ritz function contributes to the
mode. A series that has converged shows it in the coordinates themselves:
the last ones are small compared with the first. This module reports, for each
critical speed and each field f in (v, alpha, w, beta),

    m_j^f = |q_j^f| / max_k |q_k^f|,   j = 1..N_f,

the magnitude of coordinate j relative to the largest one of the same field
(``normalize="field"``, the paper's presentation), or relative to the largest
coordinate of the whole mode (``normalize="mode"``), which also shows how the
fields compare. Magnitudes are dimensionless; a field that carries no motion
in a mode (max |q^f| below 1e-10 of the mode's largest) is NaN.

The eigenvectors are the right eigenvectors of the state-space problem (Eq. 27)
at each critical speed, q part, normalized q^H M q = 1 (see
:mod:`ritzedu.analysis.eigen`; theory: docs/theory/state_space.md).
"""

from __future__ import annotations

import numpy as np

from .._api import speed_arguments
from ..errors import AnalysisError
from ..results import DEFAULT_BASIS, DEFAULT_TERMS, Result, freeze

__all__ = ["CoordinateStudy", "coordinate_study", "mode_coordinates"]

FIELDS = ("v", "alpha", "w", "beta")
_QUIET = 1e-10


def mode_coordinates(system, q, normalize="field"):
    """Relative magnitudes of the displacement vector ``q`` (n,) by field: dict f -> (n_f,)."""
    if normalize not in ("field", "mode"):
        raise AnalysisError(f"normalize = {normalize!r}: expected 'field' or 'mode'")
    mag = np.abs(np.asarray(q)[: system.n])
    top = mag.max() if mag.size else 0.0
    out = {}
    for f, sl in system.slices.items():
        part = mag[sl]
        big = part.max() if part.size else 0.0
        if top == 0.0 or big <= _QUIET * top:
            out[f] = np.full(part.shape, np.nan)
        else:
            out[f] = part / (big if normalize == "field" else top)
    return out


class CoordinateStudy(Result):
    """Relative magnitudes of the generalized coordinates at each critical speed.

    The arrays are read-only.

    Attributes
    ----------
    system : RitzSystem
        The system (size N).
    critical : CriticalSpeeds
        The critical speeds analysed.
    normalize : str
        ``"field"`` or ``"mode"``.
    magnitudes : dict of str to ndarray
        Field -> (c, N_f) array, row k for critical speed k.

    See Also
    --------
    ritzedu.coordinate_study : computes it (its Examples show one).

    Examples
    --------
    >>> import ritzedu as rz
    >>> study = rz.coordinate_study("lee2002", terms=6, max_speed=10, count=11)
    >>> [f"{s:.3f}" for s in study.speeds], study.magnitudes["v"].shape
    (['4.049', '4.193'], (2, 6))
    >>> [f"{d:.1f}" for d in study.orders_of_magnitude()]  # decades down to the last coordinates
    ['1.8', '1.9']
    """

    def __init__(self, system, critical, magnitudes, normalize):
        self.system = system
        self.critical = critical
        self.magnitudes = {f: freeze(np.array(m, dtype=float)) for f, m in magnitudes.items()}
        self.normalize = normalize

    @property
    def speeds(self):
        """The analysed critical speeds, ascending (dimensionless, ndarray of float)."""
        return np.array([c.speed for c in self.critical])

    def last_ratio(self, last=2):
        """(c, 4) array: the largest of the last ``last`` magnitudes of each field (order of FIELDS).

        With ``normalize="field"`` this is how far below the field's largest
        coordinate its last ones sit; NaN for a field without motion.

        Parameters
        ----------
        last : int, default 2
            Number of trailing coordinates per field looked at, >= 1.

        Returns
        -------
        ndarray
            (c, 4), dimensionless, one row per critical speed, columns v, alpha, w, beta.

        See Also
        --------
        orders_of_magnitude
        """
        out = np.full((len(self.critical), len(FIELDS)), np.nan)
        for i, f in enumerate(FIELDS):
            m = self.magnitudes[f]
            if m.shape[1]:
                out[:, i] = np.max(m[:, -last:], axis=1)
        return out

    def orders_of_magnitude(self, last=2):
        """(c,) decades between each mode's largest coordinate and its last ones
        (worst field, -log10 of :meth:`last_ratio` maximised over the fields).

        Parameters
        ----------
        last : int, default 2
            Number of trailing coordinates per field looked at, >= 1.

        Returns
        -------
        ndarray
            (c,) decades, one per critical speed.

        See Also
        --------
        last_ratio
        """
        return -np.log10(np.nanmax(self.last_ratio(last), axis=1))

    # -- the result protocol ------------------------------------------------------
    def _title(self):
        return (f"Generalized coordinates at the critical speeds of {self.system.rotor.name!r} "
                f"({self.system.label}), |q_j| / max |q| per {self.normalize}")

    def _columns(self):
        width = max(m.shape[1] for m in self.magnitudes.values())
        return ["#", "speed", "field"] + [f"q{j + 1}" for j in range(width)]

    def _rows(self):
        width = max(m.shape[1] for m in self.magnitudes.values())
        rows = []
        for k, c in enumerate(self.critical):
            for f in FIELDS:
                m = list(map(float, self.magnitudes[f][k]))
                rows.append([k + 1 if f == "v" else "", c.speed if f == "v" else "", f]
                            + [f"{v:.1e}" if np.isfinite(v) else "nan" for v in m] + [""] * (width - len(m)))
        return rows

    def __repr__(self):
        return f"<CoordinateStudy {len(self.critical)} critical speeds, {self.system.label}>"

    def _data(self):
        return {"model": self.system.rotor.name, "system": self.system.label, "normalize": self.normalize,
                "critical_speeds": [
                    {"speed": c.speed, "whirl": c.whirl,
                     "magnitudes": {f: self.magnitudes[f][k] for f in FIELDS}}
                    for k, c in enumerate(self.critical)]}

    def _plot(self, ax, **kwargs):
        """Fig. 5: log magnitudes against j on four axes ``ax`` (v, alpha, w, beta);
        see :func:`ritzedu.plotting.coordinates.plot_coordinates`."""
        from ..plotting.coordinates import plot_coordinates

        return plot_coordinates(self, ax=ax, **kwargs)


@speed_arguments("max_speed")
def coordinate_study(model, basis=DEFAULT_BASIS, terms=DEFAULT_TERMS, critical=None, max_speed=50.0, count=201,
                     normalize="field", **kwargs) -> CoordinateStudy:
    """Relative generalized-coordinate magnitudes at the critical speeds of ``model``.

    The paper's Fig. 5: at each critical speed, the magnitudes of the mode's Ritz coordinates
    (the coefficients of the series, docs/theory/ritz_series.md, Eq. (3.1)) by field; coordinates
    that fall off with the index show a converged series. Fields whose largest coordinate is
    negligible against the mode's give NaN.

    Parameters
    ----------
    model : RitzSystem, Rotor, str or path-like
        An assembled system, a Rotor, a TOML path or an example name.
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``model`` is not yet assembled.
    terms : int, default 10
        N, functions per displacement series.
    critical : CriticalSpeeds, optional
        The critical speeds to analyse (default: found on ``linspace(0, max_speed, count)``).
    max_speed : float or Speed, default 50.0
        Top of that search (dimensionless or in units).
    count : int, default 201
        Speeds of the search grid, >= 2.
    normalize : {"field", "mode"}, default "field"
        Divide by each field's largest coordinate, or by the mode's largest.
    **kwargs
        Other :func:`assemble` keywords.

    Returns
    -------
    CoordinateStudy
        ``critical``, ``magnitudes`` (dict field -> (c, N_f), row k for critical speed k),
        ``last_ratio``, ``orders_of_magnitude``; ``.plot()``.

    Raises
    ------
    AnalysisError
        An unknown ``normalize``, or bad speeds.
    UsageError, ModelFileError, RegistryError, BasisError
        A wrong keyword or ``model``, an unreadable model file, or a bad basis.

    See Also
    --------
    convergence_study : the critical speeds against N.
    critical_speeds_with_errors : the error estimate that uses these coordinates.

    Examples
    --------
    >>> import ritzedu as rz
    >>> study = rz.coordinate_study("lee2002", terms=6, max_speed=20, count=21)
    >>> study.magnitudes["v"].shape, [f"{m:.2f}" for m in study.magnitudes["v"][0, :3]]
    ((2, 6), ['0.73', '1.00', '0.45'])
    """
    from ..analysis.campbell import campbell
    from .leading import mode_at
    from ..analysis.modal import as_system

    system = as_system(model, basis, terms, **kwargs)
    if critical is None:
        critical = campbell(system, max_speed=max_speed, count=count).critical_speeds()
    mode_coordinates(system, np.zeros(system.n), normalize)  # checks ``normalize`` early
    rows = {f: [] for f in FIELDS}
    for c in critical:
        _, vec, _ = mode_at(system, c.speed, eigenvalue=c.eigenvalue)
        for f, m in mode_coordinates(system, vec[: system.n], normalize).items():
            rows[f].append(m)
    sizes = system.sizes
    magnitudes = {f: np.array(rows[f]).reshape(len(critical), sizes[f]) for f in FIELDS}
    return CoordinateStudy(system, critical, magnitudes, normalize)
