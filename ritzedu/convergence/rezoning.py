"""The rezoning study from one assembly per family (Fig. 4, fast).

:func:`~ritzedu.convergence.study.convergence_study` assembles and scans a
Campbell diagram at every N. For a hierarchical family the size-n models are
leading blocks of the size-N one (:mod:`ritzedu.convergence.leading`), so
:func:`rezoning_study` assembles once at the largest N, finds the critical
speeds of a fair leading block (:func:`scan_size`: Campbell grid, crossings
refined by :func:`ritzedu.analysis.crossing.critical_crossing`), and continues
each one up and down to every size by its eigenvector. A mode that the scan
size does not yet have is not followed: the study's columns are the scan's
critical speeds, continued to the largest N. Columns are the critical speeds of the largest N
(or the reference's, aligned one to one as in ``convergence_study``); a
column is NaN from the size at which the smaller series no longer has that
mode. Whirl labels are those of the tracked mode at the largest N. The result
is a :class:`~ritzedu.convergence.study.ConvergenceResult` (table, plot,
JSON). Non-hierarchical families fall back to ``convergence_study``.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .._api import speed_arguments
from ..errors import AnalysisError, BasisError
from ..results import DEFAULT_BASIS

__all__ = ["rezoning_study", "newton_crossings", "scan_size"]


def newton_crossings(result, orders=(1,)):
    """Critical speeds from a CampbellResult: :meth:`CampbellResult.critical_speeds`, whose
    crossings are refined by Newton's method first (:func:`~ritzedu.analysis.crossing.critical_crossing`).
    Kept under this name for callers."""
    return result.critical_speeds(orders=orders)


def scan_size(ns) -> int:
    """The size whose Campbell diagram is scanned for crossings: the largest N up to 12,
    else max(12, 2 N_max / 3) (a fair series, a third of the cost of the largest)."""
    top = max(ns)
    return top if top <= 12 else max(12, (2 * top) // 3)


def _one_family(rotor, basis, ns, max_speed, count, kwargs):
    from ..assembly import assemble
    from ..analysis.campbell import campbell
    from ..analysis.eigen import log_decrement
    from .leading import follow_critical_speeds

    top = max(ns)
    system = assemble(rotor, basis, top, **kwargs)
    scan = system.leading(scan_size(ns), check=False)
    critical = campbell(scan, max_speed=max_speed, count=count).critical_speeds()
    sizes, speeds, lams = follow_critical_speeds(system, critical, ns, start=scan)
    table = {int(n): (s, l) for n, s, l in zip(sizes, speeds, lams)}
    table[scan.sizes["v"]] = (critical.speeds, np.array([c.eigenvalue for c in critical]))
    # columns: the critical speeds of the largest model (where the scan's modes are continued to)
    top_speeds = table[top][0]
    rows = [table.get(int(n), (np.full(len(critical), np.nan), np.full(len(critical), np.nan + 0j)))
            for n in ns]
    sp = np.array([r[0] for r in rows]).reshape(len(ns), len(critical))
    dec = np.array([log_decrement(r[1]) for r in rows]).reshape(len(ns), len(critical))
    whirl = np.array([[c.whirl for c in critical]] * len(ns), dtype=object).reshape(len(ns), len(critical))
    return top_speeds, sp, np.where(np.isnan(sp), np.nan, dec), whirl


@speed_arguments("max_speed")
def rezoning_study(model, bases=(DEFAULT_BASIS,), terms=range(2, 21), max_speed=50.0, count=101,
                   reference=None, match=0.05, **kwargs):
    """Critical speeds and log decrements against N, one assembly per family.

    Same parameters and result as :func:`~ritzedu.convergence.study.convergence_study`, but
    for hierarchical families the size-n models are the leading blocks of one size-max(N)
    assembly, so the study costs one assembly per family; with a
    non-hierarchical family it falls back to :func:`convergence_study`.

    Parameters
    ----------
    model : Rotor, str or path-like
        The rotor, or the model file or example name to load.
    bases : sequence of str or BasisFamily, default ("free-free-eb",)
        The families compared (at least one); hierarchical ones share one assembly.
    terms : sequence of int or str, default range(2, 21)
        Sizes N to report, as a sequence or as ``"START:STOP[:STEP]"`` text.
    max_speed : float or Speed, default 50.0
        Top of the 1X search grid (dimensionless or in units).
    count : int, default 101
        Speeds of that grid, >= 2.
    reference : None, sequence of float, tuple or str, optional
        As in :func:`convergence_study`.
    match : float, default 0.05
        Relative distance for attributing a crossing to a column.
    **kwargs
        Passed to :func:`~ritzedu.assembly.assemble`.

    Returns
    -------
    ConvergenceResult
        As :func:`convergence_study`'s.

    Raises
    ------
    AnalysisError, RegistryError, ModelFileError
        As for :func:`convergence_study`.

    See Also
    --------
    convergence_study : one assembly per (family, N).

    Examples
    --------
    >>> import ritzedu as rz
    >>> study = rz.rezoning_study("lee2002", terms=[4, 6, 8], max_speed=20, count=21)
    >>> [f"{s:.3f}" for s in study.speeds["free-free-eb"][:, 0]]
    ['4.154', '4.049', '4.034']
    """
    from ..bases import get_family
    from ..model import Rotor, load
    from .reference import match_speeds, resolve_reference
    from .study import ConvergenceResult, convergence_study, parse_terms

    rotor = model if isinstance(model, Rotor) else load(model)
    families = [get_family(b) for b in bases]
    if not families:
        raise AnalysisError("bases: give at least one basis family")
    if not all(f.hierarchical for f in families):
        return convergence_study(rotor, bases, terms, max_speed, count, reference, match, **kwargs)
    ns = parse_terms(terms) if isinstance(terms, str) else parse_terms(list(terms))
    ref, ref_label = resolve_reference(rotor, reference, max_speed, count, **kwargs)
    names = [f.name for f in families]
    runs, failures = {}, {}
    for family in families:
        try:
            runs[family.name] = _one_family(rotor, family, ns, max_speed, count, kwargs)
        except BasisError as exc:
            failures[family.name, max(ns)] = str(exc)
    if ref is not None:
        columns = ref
    elif names[0] in runs:
        columns = runs[names[0]][0]
    else:
        columns = np.empty(0)
    shape = (len(ns), columns.size)
    speeds = {n: np.full(shape, np.nan) for n in names}
    decs = {n: np.full(shape, np.nan) for n in names}
    whirl = {n: np.full(shape, "", dtype=object) for n in names}
    for name, (top, sp, dec, wh) in runs.items():
        found = [SimpleNamespace(speed=s) for s in top]
        for j, k in enumerate(match_speeds(found, columns, match)):
            if k >= 0:
                speeds[name][:, j], decs[name][:, j], whirl[name][:, j] = sp[:, k], dec[:, k], wh[:, k]
    return ConvergenceResult(rotor, names, ns, speeds, decs, whirl, columns, ref, failures, ref_label)
