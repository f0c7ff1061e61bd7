"""A tabulated bearing or seal: the eight coefficients and four added masses at a list of spin speeds.

Measured or computed bearing and seal coefficients usually come as a table against speed
(docs/theory/scaling.md: "a bearing's coefficients may depend on Omega"; ROSS's ``frequency``
arrays). In a model file the table is given inline (dimensionless, or SI in an SI file)::

    [[bearings]]                      # or [[seals]], with exactly the same keys
    x = 0.0
    model = "tabulated"
    speeds = [0.0, 20.0, 40.0]        # strictly increasing, >= 0
    kyy = [400.0, 420.0, 460.0]       # kyy and kzz are required
    kzz = [650.0, 660.0, 700.0]
    kyz = [0.0, 50.0, 100.0]          # kyz, kzy, cyy, cyz, czy, czz: optional (zero)
    kzy = [0.0, -50.0, -100.0]
    cyy = [5.0, 5.0, 5.0]
    czz = [5.0, 5.0, 5.0]
    myy = [0.01, 0.01, 0.01]          # added mass myy, myz, mzy, mzz: optional (zero)
    mzz = [0.01, 0.01, 0.01]
    interpolation = "linear"          # or "pchip" or "spline"
    outside = "error"                 # or "hold", "linear", "extrapolate"

Units: stiffness by EI/L^3 (SI N/m), damping by tau EI/L^3 (SI N s/m), added mass by
rho A L (the rotor's mass scale, as a disk's mass ratio; SI kg), speeds by 1/tau (SI rad/s).
Or in a CSV file, ``file = "coefficients.csv"`` (read relative to the model file), with a
header row naming the columns ``speed`` and any of the twelve coefficients, one row per speed;
lines starting with ``#`` are comments. The file must lie in the model file's folder or below
it (links followed), or in a folder listed in the environment variable ``RITZEDU_FILE_ROOTS``;
it must be a regular file of at most 10 MB, and errors name its line and column, never its
text (:mod:`ritzedu._files`: a model file may come from someone else). The file is read when the model is built and its table
is kept in the model, so :func:`ritzedu.save` writes it inline.

Interpolation between rows (``interpolation``)
----------------------------------------------
* ``"linear"`` (default): straight lines between neighbouring rows.
* ``"pchip"``: SciPy's PchipInterpolator, a shape-preserving cubic through every row
  (linear for a two-row table).
* ``"spline"``: what ROSS does with its tables (``ross/bearing_seal_element.py``): each column
  is fitted by ``scipy.interpolate.UnivariateSpline(speeds, column, s=...)``, a cubic
  *smoothing* spline: it need not pass through the rows; with two or three rows (too few for a
  cubic) ``interp1d`` of kind 1 or 2, through the rows. The smoothing factor s bounds the sum of
  squared residuals, so it depends on the unit of the values: ``smoothing = [s_k, s_c, s_m]``
  gives it for the stiffness, damping and mass columns, in squares of the dimensionless values
  stored. Left out, it is SciPy's default s = number of rows *in the units the table was
  written in*: in an SI file the values in N/m, N s/m and kg, exactly as ROSS fits them (the
  loader stores the dimensionless equivalent, rows * factor^2, which :func:`ritzedu.save` writes);
  in a dimensionless file the dimensionless values. ``smoothing = [0, 0, 0]`` interpolates.

A column whose values are all equal is that constant under every method and policy.

Policy outside the table (``outside``)
--------------------------------------
* ``"error"`` (default): a speed outside [first, last speed] raises
  :class:`~ritzedu.errors.AnalysisError` naming the bearing, the speed and the table's range:
  a table is data, and ritzedu does not invent coefficients beyond it unless told to.
* ``"hold"``: the curve's end values are held constant below the first and above the last speed.
* ``"linear"``: the straight line through the curve's values at the two end speeds (the two end
  rows, for linear and pchip); a direct coefficient may then become negative - your choice.
* ``"extrapolate"``: the interpolant's own continuation (ROSS's behaviour): the end segment's
  line for ``linear``, the end cubics for ``pchip`` and ``spline``.

A one-row table is a constant bearing under every policy but ``"error"``.
"""

from __future__ import annotations

import csv
import difflib

import numpy as np

from ..errors import AnalysisError, ModelError
from .base import BearingModel, Parameter, si_factors

__all__ = ["Tabulated", "COLUMNS", "MASS_COLUMNS", "ALL_COLUMNS", "INTERPOLATIONS", "OUTSIDE", "read_table"]

#: the coefficient columns, in the order of K = [[kyy, kyz], [kzy, kzz]] and C likewise
COLUMNS = ("kyy", "kyz", "kzy", "kzz", "cyy", "cyz", "czy", "czz")
#: the added-mass columns, in the order of [[myy, myz], [mzy, mzz]]
MASS_COLUMNS = ("myy", "myz", "mzy", "mzz")
ALL_COLUMNS = COLUMNS + MASS_COLUMNS
REQUIRED = ("kyy", "kzz")
INTERPOLATIONS = ("linear", "pchip", "spline")
OUTSIDE = ("error", "hold", "linear", "extrapolate")
_KINDS = {"k": "stiffness", "c": "damping", "m": "mass"}
_SPEED_NAMES = ("speed", "speeds")


def _parameters():
    params = [Parameter("speeds", "spin speeds of the table rows, strictly increasing", "speed",
                        default=(), minimum=0.0, type="array")]
    for name in ALL_COLUMNS:
        kind = _KINDS[name[0]]
        direct = name[1] == name[2]
        need = "required" if name in REQUIRED else "optional, zero if not given"
        what = "added mass" if kind == "mass" else kind
        params.append(Parameter(name, f"{what} {name[0]}_{name[1:]} at each speed ({need}"
                                + ("" if direct else "; cross-coupled, any sign") + ")",
                                kind, default=(), minimum=0.0 if direct else None, type="array"))
    params += [
        Parameter("file", "CSV file with the table (instead of inline lists), in the model file's folder",
                  default="", type="path"),
        Parameter("interpolation", "between rows: linear, pchip (shape-preserving cubic) or spline "
                  "(ROSS's cubic smoothing spline)", default="linear", type="text", choices=INTERPOLATIONS),
        Parameter("outside", "beyond the table: error, hold the end values, extend the end chord linearly, "
                  "or extrapolate the interpolant", default="error", type="text", choices=OUTSIDE),
        Parameter("smoothing", "spline only: UnivariateSpline smoothing s of the stiffness, damping and mass "
                  "columns [s_k, s_c, s_m] (squares of the dimensionless values; empty: the number of rows "
                  "in the units the table was written in; an SI file gives them in (N/m)^2, (N s/m)^2, kg^2)",
                  default=(), minimum=0.0, type="array", unit="(N/m)^2, (N s/m)^2, kg^2"),
    ]
    return tuple(params)


def read_table(path, label="bearing 'tabulated'") -> dict:
    """Columns of a coefficient CSV file: ``{"speeds": [...], "kyy": [...], ...}`` (any of :data:`ALL_COLUMNS`).

    Raises :class:`ModelError` naming the bearing, the file, the row and the column
    for an unreadable file, an unknown or repeated column, a missing or non-numeric value.
    """
    from .._files import read_model_file

    where = f"{label}: file {str(path)!r}"
    data = read_model_file(path, f"{label}: file")  # inside the model's folder, regular, bounded
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise ModelError(f"{where}: not UTF-8 text (line {line}); save it as UTF-8 CSV") from None
    rows = []
    reader = csv.reader(text.splitlines())
    try:
        for row in reader:
            if row and any(c.strip() for c in row) and not row[0].lstrip().startswith("#"):
                rows.append((reader.line_num, row))
    except csv.Error:  # a field beyond csv.field_size_limit() (131072 characters), a NUL byte, ...
        raise ModelError(f"{where} line {reader.line_num}: not a table of numbers (a field longer than "
                         f"{csv.field_size_limit()} characters, or a character a CSV file cannot hold); "
                         "expected a header such as speed,kyy,kzz and one row of numbers per speed") from None
    if not rows:
        raise ModelError(f"{where}: no header row (expected e.g. speed,kyy,kzz)")
    header = [c.strip().lower() for c in rows[0][1]]
    names = []
    for k, col in enumerate(header):
        name = "speeds" if col in _SPEED_NAMES else col
        if name not in ALL_COLUMNS + ("speeds",):  # the file's text is never echoed (it may be any file)
            close = difflib.get_close_matches(col, ALL_COLUMNS + _SPEED_NAMES, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ModelError(f"{where} line {rows[0][0]}: column {k + 1} of the header is not a column "
                             f"name{hint}; expected speed and any of {', '.join(ALL_COLUMNS)}")
        if name in names:
            raise ModelError(f"{where}: column {col!r} appears twice")
        names.append(name)
    if "speeds" not in names:
        raise ModelError(f"{where}: no 'speed' column")
    out = {name: [] for name in names}
    for line, row in rows[1:]:
        cells = [c.strip() for c in row] + [""] * (len(names) - len(row))
        if len(row) > len(names):
            raise ModelError(f"{where} line {line}: {len(row)} values for {len(names)} columns")
        for name, col, cell in zip(names, header, cells):
            if not cell:
                raise ModelError(f"{where} line {line}: no value for column {col!r} "
                                 "(every coefficient needs a value at every speed)")
            try:
                value = float(cell)
            except ValueError:
                raise ModelError(f"{where} line {line}: column {col!r}: not a number") from None
            if not np.isfinite(value):
                raise ModelError(f"{where} line {line}: column {col!r}: must be a finite number")
            out[name].append(value)
    if not out["speeds"]:
        raise ModelError(f"{where}: no data rows under the header")
    return out


_INTERPOLANTS: dict = {}


def _cached_interpolant(speeds, table, method, smoothing):
    """:func:`_interpolant`, built once per table (a model is instantiated for every analysis; the
    fit is a pure function of the rows, so equal tables share it; the 64 latest are kept)."""
    smoothing = tuple(float(v) for v in smoothing) if smoothing else None
    key = (speeds.tobytes(), table.shape, table.tobytes(), method, smoothing)
    if key not in _INTERPOLANTS:
        if len(_INTERPOLANTS) >= 64:
            _INTERPOLANTS.pop(next(iter(_INTERPOLANTS)))
        constant = np.all(table == table[0], axis=0)
        _INTERPOLANTS[key] = _interpolant(speeds, table, method, smoothing, constant)
    return _INTERPOLANTS[key]


def _interpolant(speeds, table, method, smoothing, constant):
    """``curve(speed) -> (12,)``: the columns of ``table`` (rows at ``speeds``) by ``method``,
    continued beyond the table by the interpolant itself; constant columns stay exact."""
    n = speeds.size
    if n == 1:
        return lambda speed: table[0].copy()
    if method == "spline" and n >= 4:
        import warnings

        from scipy.interpolate import UnivariateSpline

        from math import factorial

        fits = {}
        for j, name in enumerate(ALL_COLUMNS):
            if constant[j]:
                continue
            s = float(n) if not smoothing else smoothing["kcm".index(name[0])]
            with warnings.catch_warnings():  # as ROSS: FITPACK's notes on s do not change the fit
                warnings.simplefilter("ignore")
                fits[j] = UnivariateSpline(speeds, table[:, j], k=3, s=s)
        columns = list(fits)
        if not columns:
            return lambda speed: table[0].copy()
        # the same cubic pieces as one piecewise polynomial of all the columns (one call per speed,
        # not one per column): on the union of the fits' knots, each piece's Taylor coefficients at
        # its left end; beyond the table it continues the end pieces, as FITPACK's splev does
        breaks = np.unique(np.concatenate([fit.get_knots() for fit in fits.values()]))
        coef = np.empty((4, breaks.size - 1, len(columns)))
        for m in range(4):
            coef[3 - m] = np.column_stack([fits[j].derivative(m)(breaks[:-1]) if m else fits[j](breaks[:-1])
                                           for j in columns]) / factorial(m)
        last = breaks.size - 2

        def fn(speed):  # PPoly(coef, breaks, extrapolate=True)(speed), by hand: one speed at a time
            i = min(max(int(np.searchsorted(breaks, speed, side="right")) - 1, 0), last)
            dx = speed - breaks[i]
            c = coef[:, i]
            return ((c[0] * dx + c[1]) * dx + c[2]) * dx + c[3]
    elif method == "spline" or (method == "pchip" and n > 2):
        from scipy.interpolate import PchipInterpolator, interp1d

        if method == "pchip":
            fit = PchipInterpolator(speeds, table, axis=0, extrapolate=True)
        else:  # too few rows for a cubic: ROSS's interp1d of kind len - 1, through the rows
            fit = interp1d(speeds, table, kind=n - 1, axis=0, fill_value="extrapolate", assume_sorted=True)
        fn, columns = (lambda speed: np.asarray(fit(speed), dtype=float)), None
    else:  # linear; a two-row pchip is the straight line too

        def fn(speed):
            i = int(np.clip(np.searchsorted(speeds, speed) - 1, 0, n - 2))
            t = (speed - speeds[i]) / (speeds[i + 1] - speeds[i])
            return table[i] + t * (table[i + 1] - table[i])
        columns = None

    def curve(speed):
        out = table[0].copy()
        values = fn(float(speed))
        if columns is None:
            out[~constant] = values[~constant]
        elif columns:
            out[columns] = values
        return out

    return curve


class Tabulated(BearingModel):
    """Coefficients and added masses at a list of speeds, interpolated in speed (see the module docstring).

    ``coefficients(speed)`` interpolates the eight stiffness and damping columns at
    ``speed``, ``mass(speed)`` the four mass columns, by ``interpolation``, applying the
    ``outside`` policy beyond the table.
    """

    name = "tabulated"
    description = "coefficients and added masses against speed, interpolated"
    parameters = _parameters()
    speed_dependent = True
    has_mass = True
    mass_speed_dependent = True

    def __init__(self, label=None, **params):
        super().__init__(label, **params)
        p = self.params
        self._speeds = np.asarray(p["speeds"], dtype=float)
        n = self._speeds.size
        self._table = np.column_stack([np.asarray(p[c], dtype=float) if p[c] else np.zeros(n)
                                       for c in ALL_COLUMNS])  # (n, 12)
        self._constant = np.all(self._table == self._table[0], axis=0)
        self._curve = _cached_interpolant(self._speeds, self._table, p["interpolation"], p["smoothing"])

    # -- validation ------------------------------------------------------------------
    @classmethod
    def _read_file(cls, params, label) -> dict:
        """``params`` with the table of ``file`` (when given) read in and ``file`` emptied."""
        params = dict(params)
        path = params.get("file", "")
        if not isinstance(path, str):
            raise ModelError(f"{label}: file = {path!r}: expected a string, the path of a CSV file "
                             "with the table (relative to the model file)")
        if path:
            inline = [k for k in ("speeds",) + ALL_COLUMNS if params.get(k) not in (None, (), [])]
            if inline:
                raise ModelError(f"{label}: give the table either in file or inline, not both "
                                 f"(file = {path!r} and {inline[0]} = ...)")
            params.update(read_table(path, label))
            params["file"] = ""  # the table is now part of the model
        return params

    @classmethod
    def validate(cls, params, label=None):
        label = label or f"bearing {cls.name!r}"
        out = super().validate(cls._read_file(params, label), label)
        speeds = out["speeds"]
        if not speeds:
            raise ModelError(f"{label}: missing required parameter 'speeds' (the table's spin speeds), "
                             "or a 'file' with the table")
        for i in range(len(speeds) - 1):
            if speeds[i + 1] == speeds[i]:
                raise ModelError(f"{label}: speeds[{i + 1}] = {speeds[i + 1]!r} repeats speeds[{i}]; "
                                 "each speed may appear once")
            if speeds[i + 1] < speeds[i]:
                raise ModelError(f"{label}: speeds[{i + 1}] = {speeds[i + 1]!r} is below speeds[{i}] = "
                                 f"{speeds[i]!r}; speeds must be strictly increasing")
        for name in ALL_COLUMNS:
            values = out[name]
            if not values and name in REQUIRED:
                raise ModelError(f"{label}: missing required coefficient {name!r} "
                                 f"({len(speeds)} values, one per speed)")
            if values and len(values) != len(speeds):
                raise ModelError(f"{label}: {name} has {len(values)} values but speeds has {len(speeds)}; "
                                 "every coefficient needs one value per speed")
        if out["smoothing"] and len(out["smoothing"]) != 3:
            raise ModelError(f"{label}: smoothing has {len(out['smoothing'])} values; expected three, "
                             "[s_k, s_c, s_m] for the stiffness, damping and mass columns (or none)")
        return out

    @classmethod
    def from_si(cls, params, scales, label=None):
        """SI table to dimensionless (by kind); the spline's smoothing follows its SI values.

        ``smoothing`` in an SI file is in (N/m)^2, (N s/m)^2 and kg^2; left out with
        ``interpolation = "spline"`` it is SciPy's default, the number of rows, for the
        SI values, as ROSS fits them. Either is stored as its dimensionless equivalent
        (s times the square of the kind's factor), so the fitted curve is ROSS's.
        """
        label = label or f"bearing {cls.name!r}"
        params = cls._read_file(params, label)
        smoothing = params.pop("smoothing", None)
        out = super().from_si(params, scales, label)
        if smoothing in (None, [], ()) and out.get("interpolation") == "spline":
            smoothing = [float(len(out["speeds"]))] * 3
        if smoothing is not None:
            checked = cls.validate({**out, "smoothing": smoothing}, label)["smoothing"]  # reported as written
            if checked:
                factors = si_factors(scales)
                if "mass" not in factors:
                    raise ModelError(f"{label}: smoothing needs the length and flexural rigidity scales")
                out["smoothing"] = [s * factors[kind] ** 2 for s, kind in zip(checked, _KINDS.values())]
        return out

    @staticmethod
    def ross_smoothing(rows: int, scales) -> list:
        """The dimensionless ``smoothing`` that makes ``"spline"`` fit a table of ``rows`` rows as
        ROSS does in SI units (SciPy's default s = rows on N/m, N s/m and kg)."""
        factors = si_factors(scales)
        return [rows * factors[kind] ** 2 for kind in _KINDS.values()]

    @classmethod
    def example_parameters(cls):
        return {"speeds": (0.0, 2.0), "kyy": (1.0, 2.0), "kzz": (1.0, 3.0), "outside": "hold"}

    # -- interpolation -----------------------------------------------------------------
    def _row(self, speed: float) -> np.ndarray:
        """All twelve columns (order of :data:`ALL_COLUMNS`) at ``speed``, by the ``outside`` policy.

        The rows of the last few speeds are remembered (a sweep asks for the same speed several
        times: the stiffness, the damping, the added mass, the checks); a copy is returned."""
        speed = float(speed)
        memo = self.__dict__.setdefault("_memo", {})
        if speed not in memo:
            if len(memo) >= 8:
                memo.pop(next(iter(memo)))
            memo[speed] = self._evaluate(speed)
        return memo[speed].copy()

    def _evaluate(self, speed: float) -> np.ndarray:
        s = self._speeds
        if s[0] <= speed <= s[-1]:
            return self._curve(speed)
        policy = self.params["outside"]
        if policy == "error":
            raise AnalysisError(f"{self.label}: speed {speed:g} is outside the table [{s[0]:g}, {s[-1]:g}] "
                                "(outside = 'error', the default): extend the table to this speed, or say how "
                                "to continue it: outside = 'hold', 'linear' or 'extrapolate'")
        if s.size == 1:
            return self._table[0].copy()
        if policy == "extrapolate":
            return self._curve(speed)
        left = speed < s[0]
        end = s[0] if left else s[-1]
        if policy == "hold":
            return self._curve(end)
        a, b = (s[0], s[1]) if left else (s[-2], s[-1])  # "linear": the end chord of the curve
        fa, fb = self._curve(a), self._curve(b)
        return (fa if left else fb) + (speed - end) * (fb - fa) / (b - a)

    def row(self, speed: float) -> np.ndarray:
        """The eight coefficients (order of :data:`COLUMNS`) at ``speed``: shape ``(8,)``."""
        return self._row(speed)[:8]

    def coefficients(self, speed):
        r = self._row(speed)
        return r[:4].reshape(2, 2), r[4:8].reshape(2, 2)

    def mass(self, speed):
        """The added mass at ``speed`` (a constant mass column is that constant at every speed)."""
        if self._constant[8:].all():
            return self._table[0, 8:].reshape(2, 2).copy()
        return self._row(speed)[8:].reshape(2, 2)

    def constant_mass(self):
        return self._table[0, 8:].reshape(2, 2).copy() if self._constant[8:].all() else None
