from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 11 (writing a basis family): the student's functions on the test's own inputs.

References: ex1 the scaled Hilbert matrix's condition number from ``scipy.linalg.hilbert`` (its
eigenvalue ratio; limits at the geometric midpoints between consecutive N, so no round-off decides);
ex2 the message ``ritzedu.testing.check_shapes`` itself raises for broken families made here; ex3 the
critical speeds computed here for families the self-check does not use.
"""

import numpy as np


def _scaled_hilbert_conditions():
    """{N: condition number of the Hilbert matrix scaled to unit diagonal}, N = 2..12 (eigenvalue ratio)."""
    from scipy.linalg import hilbert

    result = {}
    for n in range(2, 13):
        H = hilbert(n)
        scale = 1.0 / np.sqrt(np.diag(H))
        eig = np.linalg.eigvalsh(H * scale[:, None] * scale[None, :])
        result[n] = float(eig[-1] / eig[0])
    return result


def ex1(largest_n):
    """largest_n(limit) for limits between consecutive N (and ritzedu's 1e8), none of the self-check's others."""
    conditions = _scaled_hilbert_conditions()
    for n in (2, 5, 8, 10, 6, 3):
        limit = float(np.sqrt(conditions[n] * conditions[n + 1])) if n != 6 else 1e8
        got = integer(call(largest_n, limit, what=f"largest_n({limit:.3g})"), f"largest_n({limit:.3g})")
        check(got == n, f"largest_n({limit:.3g}) is not the largest N within that limit")
    got = integer(call(largest_n, 1e17, what="largest_n(1e17)"), "largest_n(1e17)")
    check(got == 12, "largest_n(1e17): every N up to 12 is within that limit")


def _broken_families():
    """Families made here: one function too few, one too many (built on other built-in families)."""
    from ritzedu.bases import get_family

    class Fewer(type(get_family("free-free-eb"))):
        name = "fewer-here"

        def functions(self, n, field, left, right, rotor=None):
            return super().functions(n - 1, field, left, right, rotor)

    class More(type(get_family("legendre"))):
        name = "more-here"

        def functions(self, n, field, left, right, rotor=None):
            return super().functions(n + 1, field, left, right, rotor)

    return Fewer, More


def _message(family, n):
    from ritzedu import testing
    from ritzedu.errors import BasisError

    try:
        testing.check_shapes(family, "displacement", "free", "free", n=n)
    except BasisError as err:
        return str(err)
    return None


def ex2(shape_error, Short):
    """shape_error on the test's broken families (too few, too many) and sizes, and on two sound families."""
    from ritzedu.bases import get_family

    Fewer, More = _broken_families()
    for family, n in ((Fewer, 5), (More, 4), (Fewer, 7), (More, 6)):
        what = f"shape_error({family.name}, {n})"
        want = _message(family, n)
        got = call(shape_error, family, n, what=what)
        check(type(got) is str, f"{what} should return the error's message, a str")
        check(got == want, f"{what} is not the message of the BasisError (str(err))")
    for name in ("timoshenko", "chebyshev"):
        got = call(shape_error, type(get_family(name)), 5, what=f"shape_error({name}, 5)")
        check(got is None, f"shape_error({name}, 5): a sound family should give None")


_SPEEDS = {}


def _speeds(family):
    """Critical speeds of Lee's rotor with ``family`` at N = 10 (computed once per family)."""
    key = family if isinstance(family, str) else type(family).__name__
    if key not in _SPEEDS:
        import ritzedu as rz

        rotor = rz.load("lee2002")
        _SPEEDS[key] = rz.campbell(rz.assemble(rotor, family, 10), max_speed=50.0, count=26).critical_speeds().speeds
    return _SPEEDS[key]


def ex3(speeds_with):
    """speeds_with for families the self-check does not try (Lee's rotor, N = 10, as the prompt fixes)."""
    from ritzedu.bases import get_family

    for family, what in (("timoshenko", "'timoshenko'"), (get_family("eb-modes"), "the eb-modes family object")):
        agree(call(speeds_with, family, what=f"speeds_with({what})"), _speeds(family),
              f"speeds_with({what}) (Lee's rotor, N = 10)", rtol=1e-7)
