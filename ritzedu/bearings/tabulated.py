"""A tabulated bearing: the eight coefficients given at a list of spin speeds, interpolated.

Measured or computed bearing coefficients usually come as a table against speed
(docs/theory/scaling.md: "a bearing's coefficients may depend on Omega"). In a model file
the table is given inline (dimensionless, or SI in an SI file)::

    [[bearings]]
    x = 0.0
    model = "tabulated"
    speeds = [0.0, 20.0, 40.0]        # strictly increasing, >= 0
    kyy = [400.0, 420.0, 460.0]       # kyy and kzz are required
    kzz = [650.0, 660.0, 700.0]
    kyz = [0.0, 50.0, 100.0]          # kyz, kzy, cyy, cyz, czy, czz: optional (zero)
    kzy = [0.0, -50.0, -100.0]
    cyy = [5.0, 5.0, 5.0]
    czz = [5.0, 5.0, 5.0]
    interpolation = "linear"          # or "pchip" (shape-preserving cubic)
    outside = "hold"                  # or "linear" or "error"

or in a CSV file, ``file = "coefficients.csv"`` (read relative to the model
file), with a header row naming the columns ``speed`` and any of the eight
coefficients, one row per speed; lines starting with ``#`` are comments. The
file is read when the model is built and its table is kept in the model, so
:func:`ritzedu.save` writes it inline.

Policy outside the table (``outside``)
--------------------------------------
* ``"hold"`` (default): below the first speed the first row is used, above the
  last speed the last row: coefficients are held constant.
* ``"linear"``: extended along the straight line through the two end rows (for
  ``pchip`` too); a direct coefficient may then become negative - your choice.
* ``"error"``: a speed outside the table raises :class:`~ritzedu.errors.AnalysisError`.

A one-row table is a constant bearing under every policy but ``"error"``.
"""

from __future__ import annotations

import csv
import difflib
from pathlib import Path

import numpy as np

from ..errors import AnalysisError, ModelError
from .base import BearingModel, Parameter

__all__ = ["Tabulated", "COLUMNS", "read_table"]

#: the coefficient columns, in the order of K = [[kyy, kyz], [kzy, kzz]] and C likewise
COLUMNS = ("kyy", "kyz", "kzy", "kzz", "cyy", "cyz", "czy", "czz")
REQUIRED = ("kyy", "kzz")
_SPEED_NAMES = ("speed", "speeds")


def _parameters():
    params = [Parameter("speeds", "spin speeds of the table rows, strictly increasing", "speed",
                        default=(), minimum=0.0, type="array")]
    for name in COLUMNS:
        kind = "stiffness" if name[0] == "k" else "damping"
        direct = name[1] == name[2]
        need = "required" if name in REQUIRED else "optional, zero if not given"
        params.append(Parameter(name, f"{kind} {name[0]}_{name[1:]} at each speed ({need}"
                                + ("" if direct else "; cross-coupled, any sign") + ")",
                                kind, default=(), minimum=0.0 if direct else None, type="array"))
    params += [
        Parameter("file", "CSV file with the table (instead of inline lists)", default="", type="path"),
        Parameter("interpolation", "between rows: linear or pchip (shape-preserving cubic)",
                  default="linear", type="text", choices=("linear", "pchip")),
        Parameter("outside", "beyond the table: hold the end rows, extend them linearly, or error",
                  default="hold", type="text", choices=("hold", "linear", "error")),
    ]
    return tuple(params)


def read_table(path, label="bearing 'tabulated'") -> dict:
    """Columns of a coefficient CSV file: ``{"speeds": [...], "kyy": [...], ...}``.

    Raises :class:`ModelError` naming the bearing, the file, the row and the column
    for an unreadable file, an unknown or repeated column, a missing or non-numeric value.
    """
    where = f"{label}: file {str(path)!r}"
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise ModelError(f"{where}: cannot be read ({exc.strerror or exc})") from None
    rows = [(i + 1, row) for i, row in enumerate(csv.reader(text.splitlines()))
            if row and any(c.strip() for c in row) and not row[0].lstrip().startswith("#")]
    if not rows:
        raise ModelError(f"{where}: no header row (expected e.g. speed,kyy,kzz)")
    header = [c.strip().lower() for c in rows[0][1]]
    names = []
    for col in header:
        name = "speeds" if col in _SPEED_NAMES else col
        if name not in COLUMNS + ("speeds",):
            close = difflib.get_close_matches(col, COLUMNS + _SPEED_NAMES, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ModelError(f"{where}: unknown column {col!r}{hint}; expected speed and any of "
                             f"{', '.join(COLUMNS)}")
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
                raise ModelError(f"{where} line {line}: column {col!r} = {cell!r} is not a number") from None
            if not np.isfinite(value):
                raise ModelError(f"{where} line {line}: column {col!r} = {cell!r}: must be a finite number")
            out[name].append(value)
    if not out["speeds"]:
        raise ModelError(f"{where}: no data rows under the header")
    return out


class Tabulated(BearingModel):
    """Coefficients at a list of speeds, interpolated in speed (see the module docstring).

    ``coefficients(speed)`` interpolates every one of the eight columns at
    ``speed`` (linear, or PCHIP), applying the ``outside`` policy beyond the table.
    """

    name = "tabulated"
    description = "coefficients at a list of speeds (inline or CSV), interpolated"
    parameters = _parameters()
    speed_dependent = True

    def __init__(self, label=None, **params):
        super().__init__(label, **params)
        p = self.params
        self._speeds = np.asarray(p["speeds"], dtype=float)
        n = self._speeds.size
        self._table = np.column_stack([np.asarray(p[c], dtype=float) if p[c] else np.zeros(n)
                                       for c in COLUMNS])  # (n, 8)
        self._pchip = None
        if p["interpolation"] == "pchip" and n > 2:
            from scipy.interpolate import PchipInterpolator

            self._pchip = PchipInterpolator(self._speeds, self._table, axis=0, extrapolate=False)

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
            inline = [k for k in ("speeds",) + COLUMNS if params.get(k) not in (None, (), [])]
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
        for name in COLUMNS:
            values = out[name]
            if not values and name in REQUIRED:
                raise ModelError(f"{label}: missing required coefficient {name!r} "
                                 f"({len(speeds)} values, one per speed)")
            if values and len(values) != len(speeds):
                raise ModelError(f"{label}: {name} has {len(values)} values but speeds has {len(speeds)}; "
                                 "every coefficient needs one value per speed")
        return out

    @classmethod
    def from_si(cls, params, scales, label=None):
        label = label or f"bearing {cls.name!r}"
        return super().from_si(cls._read_file(params, label), scales, label)

    @classmethod
    def example_parameters(cls):
        return {"speeds": (0.0, 2.0), "kyy": (1.0, 2.0), "kzz": (1.0, 3.0)}

    # -- interpolation -----------------------------------------------------------------
    def row(self, speed: float) -> np.ndarray:
        """The eight coefficients (order of :data:`COLUMNS`) at ``speed``: shape ``(8,)``."""
        s, T = self._speeds, self._table
        speed = float(speed)
        if s.size == 1 or speed < s[0] or speed > s[-1]:
            policy = self.params["outside"]
            if policy == "error" and (speed < s[0] or speed > s[-1]):
                raise AnalysisError(f"{self.label}: speed {speed:g} is outside the table "
                                    f"[{s[0]:g}, {s[-1]:g}] (outside = 'error'; 'hold' or 'linear' extend it)")
            if policy == "hold" or s.size == 1:
                return T[0].copy() if speed <= s[0] else T[-1].copy()
        elif self._pchip is not None:
            return self._pchip(speed)
        # linear inside; the end segment's straight line outside
        i = int(np.clip(np.searchsorted(s, speed) - 1, 0, s.size - 2))
        t = (speed - s[i]) / (s[i + 1] - s[i])
        return T[i] + t * (T[i + 1] - T[i])

    def coefficients(self, speed):
        r = self.row(speed)
        return r[:4].reshape(2, 2), r[4:].reshape(2, 2)
