"""The basis-family interface: what the assembler asks of a set of Ritz functions.

Conventions (theory: docs/theory/ritz_series.md, Eq. 7)
-----------------------------------
* Coordinates are dimensionless, x = X/L in [0, 1]; no hidden domain mapping.
* A :class:`Basis` is ``n`` functions of x. Calling it with points ``x`` returns
  ``(values, slopes)``, each of shape ``x.shape + (n,)``: ``values[..., j]`` is
  f_j(x) and ``slopes[..., j]`` is df_j/dx.
* Geometric end conditions (theory: docs/theory/ritz_series.md): *pinned* holds the displacement,
  *clamped* holds displacement and rotation, *guided* holds the rotation, *free*
  holds nothing. A displacement basis must vanish where the displacement is held,
  a rotation basis where the rotation is held.
* A :class:`BasisFamily` builds the bases of one plane (y: v and alpha, or z: w
  and beta) for given end conditions, sizes and rotor. Families that cannot
  serve a combination of end conditions raise :class:`~ritzedu.errors.BasisError`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field as dc_field
from typing import Callable

import numpy as np

from ..errors import BasisError

__all__ = [
    "END_CONDITIONS",
    "FIELDS",
    "holds_displacement",
    "holds_rotation",
    "Basis",
    "BasisFamily",
]

END_CONDITIONS = ("free", "pinned", "clamped", "guided")
FIELDS = ("displacement", "rotation")
#: a station this close to a breakpoint of a basis is at it (:meth:`Basis.station_slopes`); the
#: piecewise family merges closer stations into one element vertex (its MIN_ELEMENT)
AT_BREAKPOINT = 1e-6
#: spacing of the points from which :meth:`Basis.station_slopes` extrapolates a one-sided slope
STATION_STEP = 1e-9


def holds_displacement(end: str) -> bool:
    """True where the end condition holds the transverse displacement (v or w = 0).

    Parameters
    ----------
    end : str
        An end condition: ``"free"``, ``"pinned"``, ``"clamped"`` or ``"guided"``.

    Returns
    -------
    bool
        True for ``"pinned"`` and ``"clamped"``; False otherwise.

    See Also
    --------
    holds_rotation

    Examples
    --------
    >>> from ritzedu.bases import holds_displacement
    >>> [holds_displacement(e) for e in ("free", "pinned", "clamped", "guided")]
    [False, True, True, False]
    """
    return end in ("pinned", "clamped")


def holds_rotation(end: str) -> bool:
    """True where the end condition holds the cross-section rotation (alpha or beta = 0).

    Parameters
    ----------
    end : str
        An end condition: ``"free"``, ``"pinned"``, ``"clamped"`` or ``"guided"``.

    Returns
    -------
    bool
        True for ``"clamped"`` and ``"guided"``; False otherwise.

    See Also
    --------
    holds_displacement

    Examples
    --------
    >>> from ritzedu.bases import holds_rotation
    >>> [holds_rotation(e) for e in ("free", "pinned", "clamped", "guided")]
    [False, False, True, True]
    """
    return end in ("clamped", "guided")


@dataclass(frozen=True, eq=False)
class Basis:
    """``n`` Ritz functions on [0, 1] with their first derivatives.

    Attributes
    ----------
    n : int
        Number of functions.
    function : callable
        ``function(x) -> (values, slopes)`` for a 1-D float array ``x`` of shape
        ``(m,)``; each output has shape ``(m, n)``.
    quadrature_points : int
        Gauss-Legendre points per smooth segment that integrate the product of
        any two functions (or of their derivatives) exactly for polynomials, or
        to round-off for transcendental functions.
    breakpoints : tuple of float
        Interior points where the functions are only C0 (derivative jumps);
        the assembler splits its quadrature there.
    label : str
        Human-readable description, e.g. ``"free-free-eb (displacement, N=10)"``.

    See Also
    --------
    BasisFamily.build : how a family makes one (theory: docs/theory/ritz_series.md).

    Examples
    --------
    >>> import numpy as np
    >>> import ritzedu as rz
    >>> basis = rz.registry.bases.get("free-free-eb")().build(4, "displacement", "free", "free")
    >>> basis.label, basis.n
    ('free-free-eb (displacement, N=4)', 4)
    >>> basis.values(np.array([0.0, 1.0])).round(4)
    array([[ 1.    , -1.7321,  2.    ,  2.    ],
           [ 1.    ,  1.7321,  2.    , -2.    ]])
    """

    n: int
    function: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]
    quadrature_points: int
    breakpoints: tuple = ()
    label: str = ""
    info: dict = dc_field(default_factory=dict)

    def __call__(self, x):
        """Values and slopes at ``x``: two arrays of shape ``np.shape(x) + (n,)``."""
        x = np.asarray(x, dtype=float)
        flat = np.atleast_1d(x).ravel()
        values, slopes = self.function(flat)
        shape = x.shape + (self.n,)
        return values.reshape(shape), slopes.reshape(shape)

    def values(self, x):
        """f_j(x), shape ``np.shape(x) + (n,)``.

        Parameters
        ----------
        x : float or array_like of float
            Stations x/L in [0, 1] (dimensionless).

        Returns
        -------
        ndarray
            The function values, dimensionless.

        See Also
        --------
        slopes, station_slopes
        """
        return self(x)[0]

    def slopes(self, x):
        """df_j/dx, shape ``np.shape(x) + (n,)``.

        Parameters
        ----------
        x : float or array_like of float
            Stations x/L in [0, 1] (dimensionless).

        Returns
        -------
        ndarray
            The derivatives with respect to x/L, dimensionless.

        See Also
        --------
        values, station_slopes : slopes at breakpoints taken as the mean of both sides.
        """
        return self(x)[1]

    def station_slopes(self, x):
        """df_j/dx at stations ``x`` (1-D), shape ``(m, n)``, with a slope that jumps taken as the mean of
        its two sides.

        At a breakpoint (within ``AT_BREAKPOINT``) the functions are only C0, and a point load
        moved off it sees the slope of the side it moves to: a quantity such as f(x_d)^2 of a disk
        at x_d then has two one-sided derivatives, 2 f f'(x-) and 2 f f'(x+), and the central
        derivative is their mean (for the true, converged mode it is the derivative itself: the
        jump of its slope is made by the load at x_d). Each one-sided limit is extrapolated from
        four points 1e-9 apart on its side (error ~1e-36 |f^(5)|, round-off ~15 eps |f'|). At the
        ends 0 and 1 the slope is the one-sided limit from inside, as the functions give it.

        Parameters
        ----------
        x : array_like of float
            Stations x/L in [0, 1], one-dimensional (m stations).

        Returns
        -------
        ndarray
            df_j/dx, shape (m, n), dimensionless.

        See Also
        --------
        slopes
        """
        x = np.atleast_1d(np.asarray(x, dtype=float))
        out = np.array(self.slopes(x), dtype=float).reshape(x.size, self.n)
        breaks = np.asarray(self.breakpoints, dtype=float)
        if breaks.size == 0:
            return out
        for i, xi in enumerate(x):
            near = np.abs(breaks - xi)
            if near.min() > AT_BREAKPOINT:
                continue
            b = float(breaks[np.argmin(near)])
            steps = STATION_STEP * np.arange(1, 5)
            # Lagrange extrapolation to 0 from 1, 2, 3, 4 steps: weights 4, -6, 4, -1
            weights = np.array([4.0, -6.0, 4.0, -1.0])
            left = weights @ self.slopes(b - steps)
            right = weights @ self.slopes(b + steps)
            out[i] = 0.5 * (left + right)
        return out

    def __repr__(self):
        return f"<Basis {self.label or self.n}>"


class BasisFamily(ABC):
    """A family of Ritz functions, registered under a name in ``ritzedu.bases``.

    Subclasses set ``name``, ``description``, :attr:`max_terms`,
    :attr:`hierarchical` and implement :meth:`functions` (or override
    :meth:`build_plane` when displacement and rotation functions come in pairs,
    as for Timoshenko beam modes). Theory: docs/theory/ritz_series.md; writing one: the
    plugin guide.

    Attributes
    ----------
    name, description : str
        What a subclass sets: the registered name and a one-line description.
    max_terms : int or None
        The most terms it delivers reliably.
    hierarchical : bool
        Whether smaller series are leading blocks of larger ones.
    convergence : str
        ``"algebraic"`` or ``"geometric"``, for the error estimates.
    any_end_conditions : bool
        Whether every combination of end conditions is served.
    end_conditions : tuple of str
        Otherwise the conditions served at either end.

    See Also
    --------
    ritzedu.testing.BasisFamilyContract : the contract tests a family must pass.
    ritzedu.registry.register : registering a family under its name.

    Examples
    --------
    >>> import ritzedu as rz
    >>> family = rz.registry.bases.get("free-free-eb")()
    >>> family.supports("displacement", "free", "free")
    True
    >>> family.build(3, "rotation", "free", "free").label
    'free-free-eb (rotation, N=3)'
    """

    #: registry name
    name: str = ""
    #: one-line description for ``ritzedu bases``
    description: str = ""
    #: largest number of terms the family can deliver reliably (None: no limit)
    max_terms: int | None = None
    #: True when the first n functions of a size-N basis are the size-n basis,
    #: so smaller series are leading blocks of larger matrices.
    hierarchical: bool = True
    #: how critical speeds converge as N grows, which the error estimates assume
    #: (``ritzedu.convergence.tail``): "algebraic" (a global smooth series at the
    #: kinks point forces and moments make, the safe default) or "geometric" (a
    #: series whose element boundaries sit at those points).
    convergence: str = "algebraic"
    #: True when the family serves every combination of end conditions.
    any_end_conditions: bool = False
    #: the end conditions the family serves at either end, in any combination, for
    #: both fields (when ``any_end_conditions`` is False): ``("free",)`` by default,
    #: ``("pinned",)`` for a family of sines. Finer rules: override :meth:`supports`.
    end_conditions: tuple[str, ...] = ("free",)

    # -- what a family must provide ------------------------------------------
    def supports(self, field: str, left: str, right: str) -> bool:
        """Whether the family can build ``field`` functions for these end conditions.

        Parameters
        ----------
        field : {"displacement", "rotation"}
            Which field the functions are for.
        left, right : {"free", "pinned", "clamped", "guided"}
            The end conditions of that plane at x = 0 and x = 1.

        Returns
        -------
        bool
            True when :meth:`functions` can build them.
        """
        return self.any_end_conditions or (left in self.end_conditions and right in self.end_conditions)

    @abstractmethod
    def functions(self, n: int, field: str, left: str, right: str, rotor=None) -> Basis:
        """``n`` functions for ``field`` ("displacement" or "rotation") in one plane.

        ``left`` and ``right`` are that plane's end conditions (one of
        ``END_CONDITIONS``); ``rotor`` is the :class:`~ritzedu.model.Rotor`
        (families may place breakpoints at its disks and bearings, or use its
        shaft parameters). Arguments have been checked by :meth:`build`.

        Parameters
        ----------
        n : int
            Number of functions, >= 1 (and at most :attr:`max_terms`).
        field : {"displacement", "rotation"}
            Which field the functions are for.
        left, right : {"free", "pinned", "clamped", "guided"}
            The end conditions of that plane at x = 0 and x = 1.
        rotor : Rotor, optional
            The rotor being assembled (None in the contract check).

        Returns
        -------
        Basis
            ``n`` functions of x/L in [0, 1].

        See Also
        --------
        build : the checked entry point that calls this.
        """

    # -- what the assembler calls ------------------------------------------------
    def build(self, n: int, field: str, left: str = "free", right: str = "free", rotor=None) -> Basis:
        """Checked entry point: validates ``n``, ``field`` and the end conditions.

        Parameters
        ----------
        n : int
            Number of functions, >= 1 (and at most :attr:`max_terms`).
        field : {"displacement", "rotation"}
            Which field the functions are for.
        left, right : {"free", "pinned", "clamped", "guided"}
            The end conditions of that plane at x = 0 and x = 1.
            Default ``"free"`` at both ends.
        rotor : Rotor, optional
            The rotor being assembled.

        Returns
        -------
        Basis
            The ``n`` functions.

        Raises
        ------
        BasisError
            A bad request (:meth:`check_request`), or the family returned a basis of the
            wrong size.
        """
        self.check_request(n, field, left, right)
        basis = self.functions(int(n), field, left, right, rotor)
        if basis.n != int(n):
            raise BasisError(f"basis family {self.name!r} returned {basis.n} functions, expected {n}")
        return basis

    def build_plane(self, n_disp: int, n_rot: int, left: str, right: str, rotor=None):
        """Displacement and rotation bases of one plane: ``(Basis, Basis)``.

        Parameters
        ----------
        n_disp, n_rot : int
            Number of displacement and rotation functions, each >= 1.
        left, right : {"free", "pinned", "clamped", "guided"}
            The plane's end conditions at x = 0 and x = 1.
        rotor : Rotor, optional
            The rotor being assembled.

        Returns
        -------
        tuple of Basis
            ``(displacement basis, rotation basis)``.

        Raises
        ------
        BasisError
            A bad request (:meth:`check_request`).
        """
        return (
            self.build(n_disp, "displacement", left, right, rotor),
            self.build(n_rot, "rotation", left, right, rotor),
        )

    def check_request(self, n, field, left, right) -> None:
        """Raise :class:`~ritzedu.errors.BasisError` unless ``field`` is a field name, ``left`` and
        ``right`` are end condition names and the family serves them, and ``n`` is a whole number of
        terms within :attr:`max_terms`.

        Parameters
        ----------
        n : int
            Number of functions requested.
        field : {"displacement", "rotation"}
            Which field the functions are for.
        left, right : {"free", "pinned", "clamped", "guided"}
            The end conditions of that plane at x = 0 and x = 1.

        Raises
        ------
        BasisError
            What is wrong with the request, and what would be right.
        """
        if field not in FIELDS:
            raise BasisError(f"field = {field!r}: expected one of {', '.join(FIELDS)}")
        for side, end in (("left", left), ("right", right)):
            if end not in END_CONDITIONS:
                raise BasisError(f"{side} end = {end!r}: expected one of {', '.join(END_CONDITIONS)}")
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
            raise BasisError(f"terms = {n!r}: expected a whole number >= 1")
        if self.max_terms is not None and n > self.max_terms:
            raise BasisError(
                f"terms = {n}: basis family {self.name!r} supports at most {self.max_terms} terms"
            )
        if not self.supports(field, left, right):
            raise BasisError(
                f"basis family {self.name!r} cannot build {field} functions for end conditions "
                f"left={left!r}, right={right!r}; {self.supported_description()}"
            )

    def supported_description(self) -> str:
        """Which end conditions the family supports, in words (used in errors).

        Returns
        -------
        str
            A clause such as ``"it supports free ends only ..."``.
        """
        if self.any_end_conditions:
            return "it supports every combination of free, pinned, clamped and guided ends"
        if tuple(self.end_conditions) == ("free",):
            return "it supports free ends only (try a family that admits geometric end conditions)"
        return f"it supports {' and '.join(self.end_conditions)} ends only"

    @classmethod
    def check_contract(cls) -> None:
        """Smoke test run when the plugin is loaded: right shapes on a small call.

        Raises
        ------
        TypeError
            The family's functions have the wrong shapes or non-finite values.
        BasisError
            The family rejects a small request it claims to support.

        See Also
        --------
        ritzedu.testing : the fuller contract tests a plugin runs.
        """
        family = cls()
        field, left, right = "displacement", "free", "free"
        if not family.supports(field, left, right):
            for end in END_CONDITIONS:
                if family.supports(field, end, end):
                    left = right = end
                    break
            else:
                for end in END_CONDITIONS:  # e.g. clamped-free only
                    other = next((e for e in END_CONDITIONS if family.supports(field, end, e)), None)
                    if other is not None:
                        left, right = end, other
                        break
        basis = family.build(3, field, left, right, None)
        x = np.linspace(0.0, 1.0, 5)
        values, slopes = basis(x)
        if values.shape != (5, 3) or slopes.shape != (5, 3):
            raise TypeError(
                f"basis family {cls.__name__} returned shapes {values.shape}, {slopes.shape}; "
                "expected (5, 3) for 3 functions at 5 points"
            )
        if not (np.all(np.isfinite(values)) and np.all(np.isfinite(slopes))):
            raise TypeError(f"basis family {cls.__name__} returned non-finite values")

    def __repr__(self):
        return f"<BasisFamily {self.name!r}>"
