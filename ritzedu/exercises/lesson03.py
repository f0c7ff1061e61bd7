"""Checks of lesson 03 (assembling the matrices, Eqs. 11-20): the student's builders on two rotors."""

import functools

import numpy as np

from . import Hint, call, close, exercise, lesson_rotor, require, second_rotor


@functools.lru_cache(maxsize=None)
def _system(which):
    from ritzedu.assembly import assemble

    return assemble(lesson_rotor() if which == "lesson" else second_rotor(), "free-free-eb", 10)


@exercise(1)
def ex1(gyro_bar):
    """B-bar of Eq. (11) from the student's function equals -G1 (alpha, beta) and +G1^T (beta, alpha), two rotors."""
    for which in ("lesson", "second"):
        system = _system(which)
        sl = system.slices
        B = close(call(gyro_bar, system, name="gyro_bar"), -system.G1[sl["alpha"], sl["beta"]],
                  f"gyro_bar on the {which} rotor (against -G1[alpha, beta])", rtol=1e-9, atol=1e-12)
        close(B.T, system.G1[sl["beta"], sl["alpha"]], f"gyro_bar^T on the {which} rotor (against G1[beta, alpha])",
              rtol=1e-9, atol=1e-12)
    return "G1 holds -Bbar in (alpha, beta) and +Bbar^T in (beta, alpha), as Eq. (19) says, for both rotors."


@exercise(2)
def ex2(bearing_ww):
    """K-hat^(ww) of Eq. (15) from the student's function equals the bearing part of K, two rotors."""
    for which in ("lesson", "second"):
        system = _system(which)
        sl = system.slices
        want = (system.K(0.0) - system.K_shaft)[sl["w"], sl["w"]]
        close(call(bearing_ww, system, name="bearing_ww"), want, f"bearing_ww on the {which} rotor",
              rtol=1e-9, atol=1e-9)
    return "the bearing part of K is a sum of rank-one terms k psi(x_b) psi(x_b)^T."


def _with_zeros(n, zeros, seed):
    """A symmetric positive semi-definite n x n matrix with exactly ``zeros`` zero eigenvalues."""
    q, _ = np.linalg.qr(np.random.default_rng(seed).standard_normal((n, n)))
    d = np.concatenate([np.zeros(zeros), np.geomspace(1e-3, 1e3, n - zeros)])
    return (q * d) @ q.T


@exercise(3)
def ex3(count_zero):
    """Zero eigenvalues of K_shaft (4), K(0) (0) and matrices the check builds with a known count."""
    system = _system("lesson")
    cases = [(system.K_shaft, 4, "K_shaft"), (system.K(0.0), 0, "K(0)"),
             (_system("second").K_shaft, 4, "K_shaft of a second rotor"),
             (_with_zeros(12, 3, 1), 3, "a 12 x 12 matrix with 3 zero eigenvalues"),
             (_with_zeros(9, 1, 2), 1, "a 9 x 9 matrix with 1 zero eigenvalue")]
    for A, want, what in cases:
        got = call(count_zero, A.copy(), name="count_zero")
        try:
            count = int(got)
        except (TypeError, ValueError):
            raise Hint(f"count_zero({what}) should return an integer, not {type(got).__name__}") from None
        require(count == got, f"count_zero({what}) should return a whole number")
        require(count <= want, f"count_zero({what}) counts too many zero eigenvalues (threshold 1e-8 times the "
                               "largest magnitude, not an absolute one)")
        require(count >= want, f"count_zero({what}) counts too few zero eigenvalues (compare magnitudes |lambda|)")
    return "four rigid-body motions for the free shaft (two per plane); the bearings hold all of them."
