"""Parameter studies: vary model parameters by a design, run an analysis per sample, get a tidy table.

``study(rotor, vary={path: values | distribution}, design=..., samples=..., seed=...,
analysis=..., executor=...)`` returns a :class:`StudyResult` whose ``frame`` is a pandas
DataFrame with one row per sample: ``sample``, the sampled parameters (one column per
path), the analysis outputs, and ``error`` (None, or the message of a sample that
failed; its outputs are then NaN). The samples are drawn in the calling process
from ``seed``, so the rows are the same whichever executor evaluates them.
"""

from __future__ import annotations

import os

import numpy as np

from .._api import speed_arguments
from ..results import Result
from .._validate import one_of
from .sampling import StudyError, check_values, design_samples, parse_variable

__all__ = ["study", "StudyResult"]


class StudyResult(Result):
    """The rows of a study and what its plots need.

    Made by :func:`~ritzedu.study`. Values are dimensionless unless an output's name says
    otherwise.

    Attributes
    ----------
    frame : pandas.DataFrame
        One row per sample (sample, parameters..., outputs..., error).
    parameters : list of str
        The parameter paths.
    outputs : list of str
        The output columns.
    nominal : dict of str to float
        Output -> nominal value (the unperturbed rotor).
    nominal_values : dict of str to float
        Parameter path -> nominal parameter value.
    curves : dict of str to ndarray
        Name -> (samples, ...) arrays (NaN for failed samples), e.g. ``"campbell"``,
        ``"unbalance"``.
    curve_x : dict of str to ndarray
        Name -> the abscissa of each curve (speeds).
    sensitivity : SpeedSensitivity or None
        The nominal speed sensitivities (critical / stability analyses), or None.
    interrupted : bool
        True when a KeyboardInterrupt stopped the study (the rows so far are kept).
    seconds : float
        Wall time of the sample evaluations, in s.

    See Also
    --------
    ritzedu.study : runs it.
    ritzedu.sensitivity : local derivatives instead of samples.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.study("lee2002", {"bearings[0].kyy": [380.0, 430.0]}, design="grid", terms=6,
    ...                   max_speed=20)
    >>> result.parameters, result.interrupted
    (['bearings[0].kyy'], False)
    >>> [f"{s:.3f}" for s in result.frame["critical_speed_1"]]
    ['4.045', '4.051']
    """

    def __init__(self, frame, parameters, outputs, nominal, nominal_values, curves, curve_x, sensitivity, design,
                 seed, analysis, interrupted, seconds, nominal_curves=None):
        self.frame = frame
        self.parameters = list(parameters)
        self.outputs = list(outputs)
        self.nominal = dict(nominal)
        self.nominal_values = dict(nominal_values)
        self.curves = curves
        self.curve_x = curve_x
        self.nominal_curves = nominal_curves or {}
        self.sensitivity = sensitivity
        self.design = design
        self.seed = seed
        self.analysis = analysis
        self.interrupted = bool(interrupted)
        self.seconds = float(seconds)

    # -- numbers ------------------------------------------------------------------------
    @property
    def errors(self):
        """The rows of the samples that failed."""
        return self.frame[self.frame["error"].notna()]

    @property
    def samples_per_second(self):
        """Samples evaluated per second of wall time (inf when no time was measured)."""
        return len(self.frame) / self.seconds if self.seconds > 0 else float("inf")

    def numeric_outputs(self):
        """The output columns that hold numbers (list of str): those the plots and ``first_order`` use.

        Returns
        -------
        list of str
            Column names of ``frame``.
        """
        return [c for c in self.outputs if self.frame[c].dtype.kind in "fiu"]

    def first_order(self):
        """The first-order (sensitivity) estimate of the speed outputs for each sample's parameters:
        a DataFrame with the same index and speed columns (critical and stability analyses only).

        Returns
        -------
        pandas.DataFrame
            One row per sample, one column per speed output, dimensionless speeds.

        Raises
        ------
        StudyError
            The analysis has no sensitivities, or the nominal rotor has no onset speed.

        See Also
        --------
        ritzedu.sensitivity
        """
        import pandas as pd

        sens = self.sensitivity
        if sens is None:
            raise StudyError(f"analysis {self.analysis!r} has no sensitivities: a first-order estimate needs "
                             "analysis='critical', 'campbell' or 'stability'")
        if not len(sens.speeds):
            raise StudyError("the nominal rotor has no onset speed (stable up to max_speed): nothing to estimate")
        values = self.frame[self.parameters].to_numpy(dtype=float)
        delta = values - np.array([self.nominal_values[p] for p in self.parameters])[None, :]
        est = np.asarray(sens.speeds)[None, :] + delta @ np.asarray(sens.derivatives).T
        cols = [c for c in self.numeric_outputs() if c.startswith(("critical_speed", "onset_speed"))]
        return pd.DataFrame(est[:, :len(cols)], columns=cols, index=self.frame.index)

    def summary(self):
        """Mean, standard deviation and the 5/50/95 % percentiles of each numeric output (DataFrame).

        Returns
        -------
        pandas.DataFrame
            One row per numeric output: nominal, count, mean, std, min, 5 %, 50 %, 95 %, max.
        """
        data = self.frame[self.numeric_outputs()]
        out = data.describe(percentiles=[0.05, 0.5, 0.95]).T
        out.insert(0, "nominal", [self.nominal.get(c, np.nan) for c in out.index])
        return out

    def to_csv(self, path):
        """Write ``frame`` (one row per sample, no index) to the CSV file ``path``, atomically: a
        failed write (a full disk) leaves a previous file as it was. Returns the path.

        Parameters
        ----------
        path : str or os.PathLike
            The CSV file to write (replaced if it exists).

        Returns
        -------
        str or os.PathLike
            ``path``.

        Raises
        ------
        StudyError
            ``path`` is not a usable file path.
        OutputError
            The file cannot be written (a full disk, a folder without write access); a
            previous file is left unchanged.
        """
        from .._files import writing
        from .._validate import _show

        if not isinstance(path, (str, os.PathLike)) or not str(path).strip() or "\x00" in str(path):
            raise StudyError(f"path = {_show(path)}: expected the path of the CSV file to write")
        with writing(path, "CSV file") as tmp:
            self.frame.to_csv(tmp, index=False)
        return path

    # -- result protocol ------------------------------------------------------------------
    def _columns(self):
        return list(self.frame.columns)

    def _rows(self):
        return [list(r) for r in self.frame.itertuples(index=False)]

    def _data(self):
        return {"design": self.design, "seed": self.seed, "analysis": self.analysis, "parameters": self.parameters,
                "outputs": self.outputs, "nominal": self.nominal, "nominal_values": self.nominal_values,
                "interrupted": self.interrupted,
                "rows": [{k: (None if isinstance(v, float) and not np.isfinite(v) else v) for k, v in r.items()}
                         for r in self.frame.to_dict(orient="records")]}

    def _title(self):
        failed = int(self.frame["error"].notna().sum())
        extra = (f", {failed} failed" if failed else "") + (", interrupted" if self.interrupted else "")
        return f"Study ({self.design}, {len(self.frame)} samples, analysis {self.analysis}{extra})"

    def _plot(self, ax, kind=None, **kwargs):
        kinds = {"histogram": self.plot_histogram, "bands": self.plot_bands, "tornado": self.plot_tornado,
                 "scatter": self.plot_scatter}
        if kind is None:
            kind = "bands" if self.curves else "histogram"
        if kind not in kinds:
            raise StudyError(f"kind = {kind!r}: expected one of {', '.join(kinds)}")
        return kinds[kind](ax=ax, **kwargs)

    # -- plots ------------------------------------------------------------------------------
    def plot_histogram(self, ax=None, columns=None, bins=30, estimate=True, relative=None):
        """Histograms of the critical / onset speeds (or ``columns``), with the first-order normal
        estimate (the first-order speeds of the same samples: their mean and spread) drawn dashed
        when ``estimate``. ``relative`` (default: when several columns) draws each as its change
        from the nominal value in %.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on (default: a new figure).
        columns : sequence of str, optional
            Output columns (default: the speed outputs).
        bins : int, default 30
            Histogram bins.
        estimate : bool, default True
            Draw the first-order normal estimate.
        relative : bool, optional
            Changes from nominal in % (default: when several columns).

        Returns
        -------
        matplotlib.axes.Axes
            The axes drawn on.
        """
        from ..plotting.studies import plot_histograms

        columns = columns or self.numeric_outputs()
        if isinstance(columns, str):
            columns = [columns]
        columns = [one_of("columns", c, self.frame.columns, StudyError) for c in columns]
        est = None
        if estimate and self.sensitivity is not None:
            first = self.first_order()
            est = {c: (float(first[c].mean()), float(first[c].std())) for c in first.columns}
        relative = len(columns) > 1 if relative is None else relative
        reference = {c: self.nominal[c] for c in columns if c in self.nominal} if relative else None
        return plot_histograms(self.frame, columns, ax=ax, bins=bins, estimate=est, reference=reference)

    def plot_bands(self, ax=None, name=None, percentiles=(5, 50, 95), **kwargs):
        """Percentile bands of the per-sample curves: the Campbell branches (``"campbell"``) or the
        unbalance response (``"unbalance"``).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on (default: a new figure).
        name : str, optional
            ``"campbell"`` or ``"unbalance"`` (default: the study's first curve).
        percentiles : sequence of float, default (5, 50, 95)
            The percentiles drawn, each in [0, 100].
        **kwargs
            Passed to the plotting function.

        Returns
        -------
        matplotlib.axes.Axes
            The axes drawn on.
        """
        from ..plotting.studies import plot_bands

        if not self.curves:
            raise StudyError("this study has no curves: bands need analysis='campbell' or 'unbalance'")
        name = one_of("name", name or next(iter(self.curves)), self.curves, StudyError)
        x, curves = self.curve_x[name], self.curves[name]
        nominal = self.nominal_curves.get(name)
        if curves.ndim == 2:
            ax = plot_bands(x, curves, ax=ax, percentiles=percentiles, nominal=nominal, logy=name == "unbalance",
                            **kwargs)
            ax.set_ylabel("|v| at the disk (scaled by L)" if name == "unbalance" else name)
        else:
            for b in range(curves.shape[2]):
                ax = plot_bands(x, curves[:, :, b], ax=ax, percentiles=percentiles, color=f"C{b % 10}",
                                label=f"branch {b + 1}", nominal=None if nominal is None else nominal[:, b], **kwargs)
            ax.plot(x, x, "k:", lw=1, label="1X")
            ax.set_ylabel("whirl frequency")
        ax.set_xlabel("speed (dimensionless)")
        return ax

    def plot_tornado(self, ax=None, index=0, change=0.1, **kwargs):
        """Tornado chart of the nominal sensitivities of speed ``index`` (critical or onset).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on (default: a new figure).
        index : int, default 0
            0-based index of the speed.
        change : float, default 0.1
            Relative change of each parameter the bars show (0.1: +-10 %).
        **kwargs
            Passed to the plotting function.

        Returns
        -------
        matplotlib.axes.Axes
            The axes, one bar per parameter.

        Raises
        ------
        StudyError
            The study's analysis has no sensitivities (not a critical or stability study).
        """
        if self.sensitivity is None:
            raise StudyError(f"analysis {self.analysis!r} has no sensitivities for a tornado chart")
        return self.sensitivity._plot(ax, index=index, change=change, **kwargs)

    def plot_scatter(self, ax=None, x=None, y=None):
        """Output ``y`` against parameter ``x`` (defaults: the first of each), with the first-order line.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on (default: a new figure).
        x : str, optional
            A parameter path of the study.
        y : str, optional
            An output column of the study.

        Returns
        -------
        matplotlib.axes.Axes
            The axes drawn on.
        """
        from ..plotting.studies import plot_scatter

        x = one_of("x", x or self.parameters[0], self.parameters, StudyError)
        y = one_of("y", y or self.numeric_outputs()[0], self.frame.columns, StudyError)
        est = None
        if self.sensitivity is not None and y in self.first_order().columns:
            xs = np.sort(self.frame[x].to_numpy(dtype=float))
            k = self.parameters.index(x)
            j = self.first_order().columns.get_loc(y)
            est = (xs, self.sensitivity.speeds[j] + self.sensitivity.derivatives[j, k] * (xs - self.nominal_values[x]))
        return plot_scatter(self.frame, x, y, ax=ax, estimate=est)


def _frame(paths, samples, results, outputs):
    import pandas as pd

    rows = []
    for index, scalars, _, error in results:
        row = {"sample": index, **dict(zip(paths, samples[index].tolist()))}
        row.update({k: scalars.get(k, np.nan) for k in outputs})
        row["error"] = error
        rows.append(row)
    return pd.DataFrame(rows, columns=["sample", *paths, *outputs, "error"])


def _curves(results, nominal_curves):
    out = {}
    for name, ref in nominal_curves.items():
        stack = np.full((len(results),) + np.shape(ref), np.nan)
        for i, (_, _, curves, _) in enumerate(results):
            if name in curves:
                stack[i] = curves[name]
        out[name] = stack
    return out


@speed_arguments("max_speed", "speeds", model="rotor")
def study(rotor, vary, design="monte-carlo", samples=100, seed=None, analysis="critical", executor=None,
          basis="free-free-eb", terms=10, batch_size=None, progress=None, **options) -> StudyResult:
    """Run ``analysis`` on samples of the parameters in ``vary`` (see the module docstring).

    Each sample sets the parameters (paths as in ``ritzedu.model.edit``), reassembles the
    rotor with the nominal system's basis and sizes and runs the analysis (critical speeds,
    docs/theory/whirl.md, Eq. (8.3); Campbell; stability, docs/theory/stability.md; unbalance,
    docs/theory/unbalance.md); the critical and stability analyses also give the nominal speed
    sensitivities (docs/theory/state_space.md, Eq. (7.7)).

    Parameters
    ----------
    rotor : Rotor, str, path-like or RitzSystem
        A Rotor, model file, example name or RitzSystem (whose basis and sizes are kept).
    vary : dict
        Path -> values (a list), a frozen scipy.stats distribution, or text such as
        ``"normal(407.4, 20)"`` (see ``ritzedu.studies.sampling``); at least one path.
    design : {"grid", "monte-carlo", "latin-hypercube"}, default "monte-carlo"
        How the samples are drawn.
    samples : int, default 100
        Rows of a Monte Carlo / LHS design; points per distribution axis of a grid.
    seed : int, optional
        The numpy ``default_rng`` seed, >= 0 (None: a fresh one).
    analysis : {"critical", "campbell", "stability", "unbalance"} or callable, default "critical"
        The analysis, or a function ``f(system) -> dict`` of outputs.
    executor : None, "serial", int or concurrent.futures.Executor, optional
        None (serial below 400 samples, else a local process pool), "serial", an int (a process
        pool of that many workers) or any ``concurrent.futures.Executor`` (e.g. a Dask
        ``client.get_executor()``); an executor you pass is not shut down. A process pool needs
        an ``analysis`` function it can pickle (defined at module level, not a lambda): one that
        is not runs serially with a warning when the pool was chosen automatically, and is
        refused (StudyError naming it) when you asked for the pool; threads and Dask take any
        function.
    basis : str or BasisFamily, default "free-free-eb"
        Basis family when ``rotor`` is not a RitzSystem.
    terms : int, default 10
        N, functions per displacement series.
    batch_size : int, optional
        Samples submitted together (default: about 8 batches per worker, at most 200 samples).
    progress : bool, optional
        True, False or None (a tqdm.auto bar when the study runs longer than a second).
    **options
        Passed to the analysis (e.g. ``max_speed=50``, ``speeds=`` for unbalance); speeds may
        carry units on a rotor with scales.

    Returns
    -------
    StudyResult
        ``frame`` (a pandas DataFrame, one row per sample: parameters, outputs, error),
        ``parameters``, ``outputs``, ``nominal`` and ``nominal_values``, ``curves``,
        ``sensitivity``, ``interrupted``, ``seconds``; ``.plot()``, ``.table()``.

    Raises
    ------
    StudyError
        ``vary`` empty or not a dict, a path that names nothing or repeats, a distribution that
        cannot be parsed, a value outside a parameter's range, an unknown design or analysis,
        a bad ``seed``, or an unpicklable function for a process pool you asked for.
    UsageError, ModelFileError, RegistryError, BasisError
        A wrong ``rotor``, an unreadable model file, or a bad basis.

    See Also
    --------
    sensitivity : derivatives instead of samples.
    stability_map : one parameter on a grid against speed.
    critical_speed_sensitivity : the slopes of the critical speeds.

    Examples
    --------
    >>> import ritzedu as rz
    >>> result = rz.study("lee2002", {"bearings[0].kyy": [380.0, 430.0]}, design="grid", terms=6,
    ...                   max_speed=20)
    >>> [f"{s:.3f}" for s in result.frame["critical_speed_1"]]
    ['4.045', '4.051']
    """
    from ..analysis.modal import as_system
    from .._validate import whole
    from ..model.edit import check_distinct, check_path
    from .analyses import make_analysis
    from .executors import Job, check_sendable, make_executor, run

    if seed is not None:
        whole("seed", seed, minimum=0, error=StudyError)
    system = as_system(rotor, basis, terms)
    nominal_rotor = system.rotor
    if not isinstance(vary, dict) or not vary:
        raise StudyError(f"vary = {vary!r}: expected a dict {{path: values or distribution}}, e.g. "
                         "{'bearings[0].kyy': 'normal(407.4, 20)'}")
    paths = list(vary)
    try:
        check_distinct(nominal_rotor, [p for p in paths if isinstance(p, str)])
    except ValueError as exc:
        raise StudyError(str(exc)) from None
    variables = []
    for path in paths:
        try:
            check_path(nominal_rotor, path)
        except ValueError as exc:
            raise StudyError(str(exc)) from None
        var = parse_variable(path, vary[path])
        check_values(nominal_rotor, var)
        variables.append(var)
    table = design_samples(variables, design, samples, seed)
    prepared = make_analysis(analysis, system, paths, options)
    names, sizes = system.basis_names, system.sizes
    rotation = names["alpha"] if names["alpha"] != names["v"] else None
    job = Job(nominal_rotor, names["v"], sizes["v"], rotation, sizes["alpha"], paths, prepared)
    automatic = executor is None
    executor, owned = make_executor(executor, len(table))
    try:
        executor = check_sendable(job, executor, automatic)  # before any sample: a lambda hangs a process pool
        results, interrupted, seconds = run(job, table, executor, batch_size, progress)
    finally:
        if owned is not None:
            owned.shutdown(wait=True, cancel_futures=True)
    nominal_curves = getattr(prepared, "nominal_curves", {})
    curve_x = {name: (prepared.grid if name == "campbell" else prepared.speeds) for name in nominal_curves}
    nominal_values = {p: check_path(nominal_rotor, p) for p in paths}
    return StudyResult(_frame(paths, table, results, prepared.outputs), paths, prepared.outputs, prepared.nominal,
                       nominal_values, _curves(results, nominal_curves), curve_x, prepared.sens, design, seed,
                       prepared.name, interrupted, seconds, nominal_curves)
