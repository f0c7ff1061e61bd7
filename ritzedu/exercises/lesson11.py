"""Checks of lesson 11 (writing a basis family): the student's functions on the check's inputs."""

import numpy as np

from . import call, close, exercise, require


def _scaled_hilbert_condition(n):
    i = np.arange(1, n + 1)
    H = 1.0 / (i[:, None] + i[None, :] - 1)
    d = np.sqrt(np.diag(H))
    return np.linalg.cond(H / np.outer(d, d))


@exercise(1)
def ex1(largest_n):
    """The largest N (2..12) whose scaled Hilbert matrix is conditioned within a limit, for three limits."""
    for limit in (1e8, 1e4, 1e12):
        want = max(n for n in range(2, 13) if _scaled_hilbert_condition(n) <= limit)
        got = call(largest_n, limit, name="largest_n")
        require(got == want, f"largest_n({limit:g}) = {got}, but the scaled condition number at N = {want + 1} "
                             f"is {_scaled_hilbert_condition(want + 1):.3g} and at N = {want} "
                             f"{_scaled_hilbert_condition(want):.3g}")
    return f"N = {largest_n(1e8)} within ritzedu's limit 1e8: the contract's independence check agrees."


def _too_short():
    from ritzedu.bases import get_family

    base = type(get_family("legendre"))

    class TooShort(base):
        name = "too-short"

        def functions(self, n, field, left, right, rotor=None):
            return super().functions(n - 1, field, left, right, rotor)

    return TooShort


@exercise(2)
def ex2(shape_error, Short):
    """The student's function catches BasisError for two broken families and sizes, and None for a sound one."""
    from ritzedu.bases import get_family

    for family, name, n in ((Short, "short", 4), (Short, "short", 6), (_too_short(), "too-short", 5)):
        message = call(shape_error, family, n, name="shape_error")
        require(isinstance(message, str), f"shape_error({name}, {n}) should return the message, a str")
        require(f"'{name}'" in message and f"expected {n}" in message,
                f"shape_error({name}, {n}) returned {message!r}: the message of the BasisError, str(err)")
    sound = call(shape_error, type(get_family("legendre")), 5, name="shape_error", allow_none=True)
    require(sound is None, f"shape_error(legendre, 5) = {sound!r}: a sound family should give None")
    return "the error names the family and what was wrong."


@exercise(3)
def ex3(speeds_with):
    """Critical speeds at N = 10 from the student's function: Chebyshev equals Legendre; free-free recomputed."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble
    from ritzedu.bases import get_family
    from ritzedu.model import load

    rotor = load("lee2002")

    def direct(family):
        return campbell(assemble(rotor, family, 10), max_speed=50.0, count=26).critical_speeds().speeds

    leg = direct("legendre")
    close(call(speeds_with, get_family("chebyshev"), name="speeds_with"), leg,
          "speeds_with(chebyshev) (against Legendre, N = 10)", rtol=1e-7)
    close(call(speeds_with, "free-free-eb", name="speeds_with"), direct("free-free-eb"),
          "speeds_with('free-free-eb')", rtol=1e-9)
    return "Chebyshev and Legendre polynomials span the same space; beam modes do not."
