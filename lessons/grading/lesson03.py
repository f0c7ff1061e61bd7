from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 03 (assembling the matrices, Eqs. 8-22): the student's builders on other rotors.

References: ritzedu's assembled G1 (-B-bar in the alpha/beta block, Eq. 19) and K(0) - K_shaft (the
bearing part, Eq. 15); for the zero count, matrices built here with a known number of zero eigenvalues.
"""

import numpy as np


def _systems():
    from ritzedu.assembly import assemble

    return [assemble(rotor, basis, n) for rotor, (basis, n) in
            zip(hidden_rotors(), (("free-free-eb", 10), ("legendre", 7), ("free-free-eb", 8)))]


def ex1(gyro_bar):
    for system in _systems():
        sl = system.slices
        agree(call(gyro_bar, system, what="gyro_bar(system)"), -system.G1[sl["alpha"], sl["beta"]],
              f"gyro_bar on a rotor of the test's ({system.label})", rtol=1e-9, atol=1e-12)


def ex2(bearing_ww):
    for system in _systems():
        sl = system.slices
        want = (system.K(0.0) - system.K_shaft)[sl["w"], sl["w"]]
        agree(call(bearing_ww, system, what="bearing_ww(system)"), want,
              f"bearing_ww on a rotor of the test's ({system.label})", rtol=1e-9, atol=1e-9)


def _with_zeros(n, zeros, seed):
    q, _ = np.linalg.qr(np.random.default_rng(seed).standard_normal((n, n)))
    d = np.concatenate([np.zeros(zeros), np.geomspace(1e-4, 1e2, n - zeros)])
    return (q * d) @ q.T


def ex3(count_zero):
    system = _systems()[1]
    cases = [(system.K_shaft, 4, "K_shaft of a rotor of the test's"), (system.K(0.0), 0, "K(0) of that rotor"),
             (_with_zeros(16, 5, 11), 5, "a 16 x 16 matrix of the test's"),
             (_with_zeros(7, 2, 12), 2, "a 7 x 7 matrix of the test's"),
             (_with_zeros(10, 0, 13), 0, "a 10 x 10 matrix of the test's"),
             # the threshold is relative (1e-8 times the largest magnitude): scaled matrices tell
             (1e9 * _with_zeros(8, 3, 14), 3, "a large 8 x 8 matrix of the test's"),
             (1e-7 * _with_zeros(9, 2, 15), 2, "a small 9 x 9 matrix of the test's")]
    for A, want, what in cases:
        got = integer(call(count_zero, A.copy(), what=f"count_zero({what})"), f"count_zero({what})")
        check(got == want, f"count_zero({what}) is not right")
