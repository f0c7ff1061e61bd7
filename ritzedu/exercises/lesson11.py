"""Checks of lesson 11 (writing a basis family): the student's functions on the check's inputs.

Exercise 1 is judged by its defining property (the answer is within the limit and the next N is not),
with the condition numbers taken another way than the prompt's (the eigenvalues of the scaled Hilbert
matrix from ``scipy.linalg.hilbert``); exercise 3 against ``find_critical_speeds`` on another grid.
"""

import numpy as np

from . import call, close, exercise, require


def _condition(n):
    """Scaled Hilbert condition number as the ratio of the extreme eigenvalues (symmetric, positive)."""
    from scipy.linalg import eigvalsh, hilbert

    H = hilbert(n)
    inverse_root = np.diag(np.diag(H) ** -0.5)
    eig = eigvalsh(inverse_root @ H @ inverse_root)
    return eig[-1] / eig[0]


@exercise(1)
def ex1(largest_n):
    """The largest N (2..12) whose scaled Hilbert matrix is conditioned within a limit, for three limits."""
    for limit in (1e8, 1e4, 1e12):
        got = call(largest_n, limit, name="largest_n")
        try:
            n = int(got)
        except (TypeError, ValueError):
            n = None
        require(n is not None and n == got and 2 <= n <= 12,
                f"largest_n({limit:g}) should be a whole number from 2 to 12, not {got!r}")
        require(_condition(n) <= limit, f"largest_n({limit:g}) is too large: at that N the scaled condition "
                                        "number already exceeds the limit")
        require(n == 12 or _condition(n + 1) > limit,
                f"largest_n({limit:g}) is too small: the next N is still within the limit")
    return "the scaled Hilbert matrix loses a factor of about 30 per added power: the contract's limit stops at 6."


def _broken(name, extra):
    """A family of the check's making that builds ``extra`` functions more (or fewer) than asked for."""
    from ritzedu.bases import get_family

    class Broken(type(get_family("legendre"))):
        def functions(self, n, field, left, right, rotor=None):
            return super().functions(n + extra, field, left, right, rotor)

    Broken.name = name
    return Broken


@exercise(2)
def ex2(shape_error, Short):
    """The student's function catches BasisError for broken families of the check's making, None for a sound one."""
    from ritzedu.bases import get_family

    for name, extra, n in (("too-short", -1, 4), ("too-short", -1, 6), ("too-long", 1, 5)):
        message = call(shape_error, _broken(name, extra), n, name="shape_error", allow_none=True)
        require(type(message) is str, f"shape_error({name}, {n}) should return the error's message, a str (this "
                                      "family is broken: None is only for a family whose check passes)")
        require(f"'{name}'" in message and f"returned {n + extra} functions" in message and f"expected {n}" in message,
                f"shape_error({name}, {n}) returned {message!r}: the message of the BasisError, str(err)")
    sound = call(shape_error, type(get_family("legendre")), 5, name="shape_error", allow_none=True)
    require(sound is None, f"shape_error(legendre, 5) = {sound!r}: a sound family should give None "
                           "(None is the right answer when the check passes)")
    return "the error names the family and what was wrong."


@exercise(3)
def ex3(speeds_with):
    """Critical speeds at N = 10 from the student's function: Chebyshev equals Legendre; free-free recomputed."""
    from ritzedu.analysis.critical import find_critical_speeds
    from ritzedu.bases import get_family

    from . import lesson_rotor

    def found(family):  # another route to the same roots: find_critical_speeds on a finer bracketing grid
        return find_critical_speeds(lesson_rotor(), max_speed=50.0, count=51, basis=family, terms=10).speeds

    leg = found("legendre")
    close(call(speeds_with, get_family("chebyshev"), name="speeds_with"), leg,
          "speeds_with(chebyshev) (against Legendre; the prompt fixes Lee's rotor and N = 10)", rtol=1e-7)
    close(call(speeds_with, "free-free-eb", name="speeds_with"), found("free-free-eb"),
          "speeds_with('free-free-eb') (Lee's rotor, N = 10)", rtol=1e-8)
    return "Chebyshev and Legendre polynomials span the same space; beam modes do not."
