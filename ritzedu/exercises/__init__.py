"""Self-checks for the lesson exercises (``lessons/src/NN_*.py``), one module per lesson.

A check recomputes from the student's own work: it calls the student's function on the lesson's
rotor *and* on a second rotor (or on inputs the check chooses), or it checks structure and value
together, so that no constant, no number quoted in the prompt and no unedited starter passes.

Each check is a plain function decorated with :func:`exercise`; it raises :class:`Hint` with a
message that says what to look at, and returns a short remark when the answer is right. The
decorated object, called from a notebook cell, *prints* one line::

    Exercise 2: not answered yet.           # an answer is ``...`` or a function returning ``...``
    Exercise 2: not yet - <hint>            # wrong: what is off and where to look
    Exercise 2: correct! <remark>

and ``.grade(...)`` returns the :class:`Verdict` instead, which is how
``tests/test_lesson_exercises.py`` feeds trivial answers to every check without running a notebook.
Checks never raise on a wrong answer: an error inside the student's code becomes a hint that names it.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

__all__ = ["Hint", "Verdict", "exercise", "call", "require", "close", "number", "unanswered", "lesson_rotor",
           "second_rotor"]


class Hint(Exception):
    """The answer is wrong; the message says what is off and what would be right.

    Parameters
    ----------
    message : str
        What is off in the answer and where to look (never the value the check computed).

    See Also
    --------
    exercise : turns a raised Hint into a "not yet" verdict.
    require, close, call
    """


class _Unanswered(Exception):
    pass


@dataclass(frozen=True)
class Verdict:
    """Outcome of one self-check: ``status`` is "correct", "hint" or "unanswered".

    Attributes
    ----------
    number : int
        The exercise's number in its lesson, >= 1.
    status : str
        ``"correct"``, ``"hint"`` or ``"unanswered"``.
    message : str
        The hint (``"hint"``) or the check's remark (``"correct"``); empty otherwise.

    See Also
    --------
    exercise : whose ``.grade(...)`` returns a Verdict.

    Examples
    --------
    >>> from ritzedu.exercises import Verdict
    >>> print(Verdict(2, "hint", "the stiffness is too small"))
    Exercise 2: not yet - the stiffness is too small
    >>> Verdict(2, "correct").correct
    True
    """

    number: int
    status: str
    message: str = ""

    @property
    def correct(self) -> bool:
        return self.status == "correct"

    def __str__(self) -> str:
        if self.status == "unanswered":
            return f"Exercise {self.number}: not answered yet - replace ... above and run both cells."
        if self.status == "hint":
            return f"Exercise {self.number}: not yet - {self.message}"
        return f"Exercise {self.number}: correct! {self.message}".rstrip()


def unanswered(value) -> bool:
    """True for the starter's placeholder ``...``.

    Parameters
    ----------
    value : object
        An answer as the student left it.

    Returns
    -------
    bool
        True when ``value`` is ``Ellipsis`` (``...``), else False.

    Examples
    --------
    >>> from ritzedu.exercises import unanswered
    >>> unanswered(...), unanswered(0.0)
    (True, False)
    """
    return value is Ellipsis


def call(function, *args, name: str = "your function", allow_none: bool = False):
    """Call the student's function; its ``...`` (an unedited starter body) means "not answered".

    Parameters
    ----------
    function : callable
        The student's function (``...`` for an unanswered exercise).
    *args : object
        The arguments it is called with (the lesson's or the check's own inputs).
    name : str, optional
        How the hint names the function.
    allow_none : bool, optional
        Accept a return value of None (otherwise a hint: "end it with return ...").

    Returns
    -------
    object
        What ``function(*args)`` returned.

    Raises
    ------
    Hint
        When ``function`` is not callable, raises an exception (named in the hint), or returns None
        where ``allow_none`` is False.

    See Also
    --------
    exercise, require, close

    Examples
    --------
    >>> from ritzedu.exercises import Hint, call
    >>> call(lambda k: 2 * k, 3.0)
    6.0
    >>> try:
    ...     call(lambda k: None, 3.0, name="stiffness")
    ... except Hint as hint:
    ...     print(hint)
    stiffness returned None: end it with return ...
    """
    if unanswered(function):
        raise _Unanswered
    if not callable(function):
        raise Hint(f"{name} should be a function (def ...), not the value {function!r}: "
                   "the check calls it on a second rotor")
    try:
        value = function(*args)
    except (Hint, _Unanswered):
        raise
    except Exception as err:  # the student's code failed: say where, do not crash the lesson
        raise Hint(f"{name}{args!r:.80} raised {type(err).__name__}: {err}") from None
    if unanswered(value):
        raise _Unanswered
    if value is None and not allow_none:
        raise Hint(f"{name} returned None: end it with return ...")
    return value


def require(condition, message: str) -> None:
    """Hint unless ``condition`` holds: a structural check of an answer.

    Parameters
    ----------
    condition : object
        What must be true of the answer (any value; its truth is used).
    message : str
        The hint when it is not: what is off and what would be right.

    Raises
    ------
    Hint
        With ``message``, when ``condition`` is false.

    See Also
    --------
    close, call

    Examples
    --------
    >>> from ritzedu.exercises import Hint, require
    >>> require(3 > 2, "never shown")
    >>> try:
    ...     require([], "give the list of critical speeds")
    ... except Hint as hint:
    ...     print(hint)
    give the list of critical speeds
    """
    if not condition:
        raise Hint(message)


def _band(relative: float) -> str:
    """A relative difference as a coarse band: the size of the miss, never the value it misses."""
    for limit, text in ((1e-3, "less than 0.1 %"), (1e-2, "0.1-1 %"), (1e-1, "1-10 %"), (1.0, "10-100 %")):
        if relative < limit:
            return text
    return "more than 100 %"


def _direction(got: np.ndarray, want: np.ndarray, what: str) -> str:
    """Where ``got`` and ``want`` differ most, in which direction and by roughly how much.

    The hint names the entry (for an array) and says "too large" / "too small" / "of the wrong sign"
    with a band of the relative difference, so a student learns where to look without being handed
    the expected value.
    """
    difference = np.abs(got - want)
    index = np.unravel_index(int(np.argmax(difference)), got.shape) if got.ndim else ()
    g, w = complex(got[index]), complex(want[index])
    where = f"{what}[{', '.join(map(str, index))}]" if index else what
    scale = float(np.max(np.abs(want))) or 1.0
    relative = abs(g - w) / max(abs(w), 1e-3 * scale)
    if w.imag == 0 and g.imag == 0:
        if w.real != 0 and np.sign(g.real) != np.sign(w.real):
            return f"{where} has the wrong sign"
        side = "too large" if abs(g.real) > abs(w.real) else "too small"
        return f"{where} is {side} in magnitude by {_band(relative)}"
    return f"{where} is off by {_band(relative)} (as a complex number)"


def close(got, want, what: str, rtol: float = 1e-8, atol: float = 0.0) -> np.ndarray:
    """``got`` has ``want``'s shape and agrees with it; otherwise a hint naming ``what``.

    ``got`` is converted with ``np.asarray`` to plain numbers first, so an object that claims to be
    equal to everything is not a number here. The hint says which entry is off, in which direction
    and by roughly how much (a band such as "1-10 %"), never the value the check computed.

    Parameters
    ----------
    got : array_like
        The student's value (a number or an array of numbers, real or complex).
    want : array_like
        The value the check computed from the student's inputs.
    what : str
        How the hint names the value (``"K[0, 0]"``, ``"the first critical speed"``).
    rtol, atol : float, optional
        Relative and absolute tolerances of :func:`numpy.allclose`, >= 0 (in ``want``'s units).

    Returns
    -------
    ndarray
        ``got`` as a numpy array of numbers.

    Raises
    ------
    Hint
        When ``got`` is not numeric, has another shape, is not finite or is not close to ``want``.

    See Also
    --------
    require, call

    Examples
    --------
    >>> from ritzedu.exercises import Hint, close
    >>> close([1.0, 2.0], [1.0, 2.0], "speeds")
    array([1., 2.])
    >>> try:
    ...     close([1.0, 2.1], [1.0, 2.0], "speeds")
    ... except Hint as hint:
    ...     print(hint)
    speeds[1] is too large in magnitude by 1-10 %
    """
    want = np.asarray(want)
    got = _converted(got, want, what)
    if not np.allclose(got, want, rtol=rtol, atol=atol):
        raise Hint(_direction(got, want, what))
    return got


def _converted(got, want: np.ndarray, what: str) -> np.ndarray:
    """``got`` as a finite numeric array of ``want``'s shape; otherwise a hint naming ``what``."""
    try:
        got = np.asarray(got)
        if got.dtype.kind not in "biufc":
            got = got.astype(complex if want.dtype.kind == "c" else float)
    except (TypeError, ValueError):
        raise Hint(f"{what} should be a number or array of numbers, not {type(got).__name__}") from None
    if got.shape != want.shape:
        raise Hint(f"{what} has shape {got.shape}, expected {want.shape}")
    if not np.all(np.isfinite(got)):
        raise Hint(f"{what} contains inf or nan")
    return got


def number(got, what: str) -> float:
    """``got`` as a plain finite float (converted as :func:`close` converts); otherwise a hint.

    For a check that tests the value by a property rather than against a number of its own.

    Parameters
    ----------
    got : object
        The student's value: one real number.
    what : str
        How the hint names the value.

    Returns
    -------
    float
        ``got`` converted.

    Raises
    ------
    Hint
        When ``got`` is not one finite number.

    Examples
    --------
    >>> from ritzedu.exercises import number
    >>> number(0.25, "zeta")
    0.25
    """
    return float(_converted(got, np.asarray(0.0), what))


def exercise(number: int):
    """Decorate a check ``f(*answers) -> remark``: calling it prints the verdict, ``.grade`` returns it.

    Parameters
    ----------
    number : int
        The exercise's number in its lesson, >= 1 (shown in the verdict).

    Returns
    -------
    callable
        A decorator: it turns the check into a function that prints the :class:`Verdict` when
        called with the answers, and has ``.grade(*answers)`` returning it, and ``.number``.

    See Also
    --------
    Verdict, Hint

    Examples
    --------
    >>> from ritzedu.exercises import exercise, require
    >>> @exercise(1)
    ... def check(answer):
    ...     require(answer > 0, "the stiffness is positive")
    ...     return "well done"
    >>> check(...)
    Exercise 1: not answered yet - replace ... above and run both cells.
    >>> check(-1.0)
    Exercise 1: not yet - the stiffness is positive
    >>> check.grade(2.0).status
    'correct'
    """

    def decorate(check):
        @functools.wraps(check)
        def grade(*answers) -> Verdict:
            if any(unanswered(a) for a in answers):
                return Verdict(number, "unanswered")
            try:
                remark = check(*answers)
            except _Unanswered:
                return Verdict(number, "unanswered")
            except Hint as hint:
                return Verdict(number, "hint", str(hint))
            except Exception as err:  # a malformed answer (wrong type, missing attribute)
                return Verdict(number, "hint", f"the check could not use your answer: {type(err).__name__}: {err}")
            return Verdict(number, "correct", remark or "")

        @functools.wraps(check)
        def show(*answers) -> None:
            print(grade(*answers))

        show.grade = grade
        show.number = number
        return show

    return decorate


@functools.lru_cache(maxsize=None)
def lesson_rotor():
    """The paper's Fig. 2 rotor, as every lesson loads it.

    Returns
    -------
    ritzedu.Rotor
        The bundled model ``lee2002`` (dimensionless), loaded once and cached: the same object on
        every call.

    See Also
    --------
    second_rotor

    Examples
    --------
    >>> from ritzedu.exercises import lesson_rotor
    >>> lesson_rotor() is lesson_rotor()
    True
    """
    from ritzedu.model import load

    return load("lee2002")


@functools.lru_cache(maxsize=None)
def second_rotor():
    """Another rotor the checks rerun the student's code on: lighter disk, further in, other bearings.

    Its numbers are the check's choice, not the lesson's, so an answer typed in for the lesson's rotor
    fails here.

    Returns
    -------
    ritzedu.Rotor
        A dimensionless rotor derived from :func:`lesson_rotor` (disk mass ratio 0.31 at x = 0.85,
        other shaft radius and bearing coefficients), cached.

    See Also
    --------
    lesson_rotor

    Examples
    --------
    >>> from ritzedu.exercises import second_rotor
    >>> second_rotor().disks[0].x
    0.85
    """
    from ritzedu.model.edit import with_parameter

    rotor = lesson_rotor()
    for path, value in (("disks[0].mass_ratio", 0.31), ("disks[0].x", 0.85),
                        ("disks[0].polar_gyration", 0.09), ("disks[0].transverse_gyration", 0.064),
                        ("shaft.kappa_prime", 1500.0), ("shaft.radius", 0.0365)):
        rotor = with_parameter(rotor, path, value)
    for i, (kyy, kzz, c) in enumerate(((300.0, 820.0, 3.1), (520.0, 610.0, 7.4))):
        rotor = rotor.with_bearing(i, kyy=kyy, kzz=kzz, cyy=c, czz=1.3 * c)
    return rotor
