"""One protocol for every result object: ``table()``, ``to_dict()``, ``_repr_html_()``, ``plot(ax=)``.

A result class derives from :class:`Result` and supplies three small hooks:

``_columns()``  -> list of column headings (str)
``_rows()``     -> list of row sequences (one per table line)
``_data()``     -> a plain dict of the result's values (numpy arrays, numbers, str, None allowed)

and optionally ``_title()`` (first line of ``str(result)`` and the HTML caption) and
``_plot(ax, **kwargs)`` (drawing, delegated to :mod:`ritzedu.plotting`). Everything else is
derived here, once: the text table, ``__str__``, the notebook HTML table, a strictly JSON-safe
``to_dict()`` (non-finite numbers become ``None``, arrays become lists) and ``plot(ax=None)``.
Arrays a result holds are made read-only with :func:`freeze`.
"""

from __future__ import annotations

import math

import numpy as np

from .tables import html_table, text_table

__all__ = ["Result", "jsonable", "freeze", "DEFAULT_BASIS", "DEFAULT_TERMS"]

#: the basis family used when none is named (the paper's choice)
DEFAULT_BASIS = "free-free-eb"
#: the number of terms per series used when none is given (the paper's N = 10)
DEFAULT_TERMS = 10


def jsonable(value):
    """``value`` as strict JSON data: dicts, lists, str, bool, finite numbers and ``None``.

    NaN and +-inf become ``None`` (JSON has no such numbers); numpy scalars and arrays
    become Python numbers and (nested) lists; complex numbers become ``{"re", "im"}``.

    Parameters
    ----------
    value : object
        Any result data: dicts, lists, tuples, numpy arrays and scalars, complex numbers, objects
        with ``to_dict()``; anything else becomes its ``str``.

    Returns
    -------
    object
        The same data as ``json.dumps`` writes it without NaN or Infinity.

    See Also
    --------
    Result.to_dict

    Examples
    --------
    >>> import numpy as np
    >>> from ritzedu.results import jsonable
    >>> jsonable({"speeds": np.array([1.0, np.inf]), "root": 1 + 2j, "n": np.int64(3)})
    {'speeds': [1.0, None], 'root': {'re': 1.0, 'im': 2.0}, 'n': 3}
    """
    if value is None or isinstance(value, (str, bool)):
        return value
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, (np.bool_,)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (complex, np.complexfloating)):
        return {"re": jsonable(float(value.real)), "im": jsonable(float(value.imag))}
    if isinstance(value, (float, np.floating)):
        value = float(value)
        return value if math.isfinite(value) else None
    if hasattr(value, "to_dict"):
        return jsonable(value.to_dict())
    return str(value)


def freeze(*arrays):
    """Mark numpy arrays read-only (in place) and return them; ``None`` passes through.

    Parameters
    ----------
    *arrays : ndarray or None
        The arrays (anything else is passed through unchanged).

    Returns
    -------
    ndarray or tuple
        The one argument, or the tuple of them when there are several (the same objects, now read-only).

    Examples
    --------
    >>> import numpy as np
    >>> from ritzedu.results import freeze
    >>> a = freeze(np.zeros(2))
    >>> a.flags.writeable
    False
    """
    for a in arrays:
        if isinstance(a, np.ndarray):
            a.flags.writeable = False
    return arrays[0] if len(arrays) == 1 else arrays


def table_rows(rows):
    """The ``rows`` selector of every ``table()``: None (all rows) or a whole number >= 0, else a
    :class:`~ritzedu.errors.UsageError` naming the argument (never a TypeError from slicing)."""
    if rows is None:
        return None
    from ._validate import whole
    from .errors import UsageError

    try:
        return whole("rows", rows, 0, error=UsageError)
    except UsageError as exc:
        raise UsageError(f"{exc}; table(rows) takes the number of rows to show (None: all)") from None


class Result:
    """Mixin deriving the shared result protocol from ``_columns``, ``_rows`` and ``_data``."""

    #: rows shown by ``str()`` and ``_repr_html_()`` (``table()`` shows all)
    _display_rows = 40

    # -- hooks ---------------------------------------------------------------
    def _columns(self) -> list:
        raise NotImplementedError

    def _rows(self) -> list:
        raise NotImplementedError

    def _data(self) -> dict:
        raise NotImplementedError

    def _title(self) -> str:
        return type(self).__name__

    def _plot(self, ax, **kwargs):
        raise NotImplementedError(f"{type(self).__name__} has no plot")

    # -- derived ---------------------------------------------------------------
    def table(self, rows: int | None = None) -> str:
        """The result as a plain-text table (all rows, or the first ``rows`` >= 0).

        Parameters
        ----------
        rows : int, optional
            How many rows to show, >= 0 (default: all).

        Returns
        -------
        str
            Column headings, a rule and the rows; numbers as the analysis gives them
            (dimensionless, with SI columns when the rotor has scales).

        Raises
        ------
        UsageError
            ``rows`` is not a whole number >= 0.
        """
        rows = table_rows(rows)
        body = self._rows()
        return text_table(self._columns(), body if rows is None else body[:rows])

    def to_dict(self) -> dict:
        """The result as strict JSON data (``json.dumps(result.to_dict())`` always works).

        Returns
        -------
        dict
            Lists, finite numbers, str, bool and None only: NaN and infinities become None,
            arrays become lists, complex numbers ``{"re", "im"}`` (:func:`jsonable`).
        """
        return jsonable(self._data())

    def plot(self, ax=None, **kwargs):
        """Draw the result on ``ax`` (a new figure when ``None``); returns the axes.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on (some results draw on several; see :mod:`ritzedu.plotting`).
        **kwargs
            Options of the result's plotting function (e.g. ``branches`` for a Campbell diagram).

        Returns
        -------
        matplotlib.axes.Axes or ndarray of Axes
            The axes drawn on.
        """
        return self._plot(ax, **kwargs)

    def __str__(self):
        body = self._rows()
        more = len(body) - self._display_rows
        text = self._title() + "\n" + text_table(self._columns(), body[: self._display_rows])
        return text + (f"\n... {more} more rows (table() shows all)" if more > 0 else "")

    def _repr_html_(self):
        return html_table(self._columns(), self._rows()[: self._display_rows], caption=self._title())
