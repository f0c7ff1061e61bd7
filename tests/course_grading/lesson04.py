from .common import *  # noqa: F401,F403
"""Test-only hidden tests of lesson 04 (references: the definition of zeta, the plain products
left^T S right, ritzedu's modal analysis of the hidden rotors)."""

import numpy as np


def ex1(damping_ratio):
    for lam in (-0.71 + 2.2j, 0.04 + 0.9j, -3.5 + 0.25j, -0.02 + 31.0j):
        got = number(call(damping_ratio, lam, what=f"damping_ratio({lam})"), f"damping_ratio({lam})")
        agree(got, -lam.real / abs(lam), f"damping_ratio({lam})", rtol=1e-10, atol=1e-15)


def ex2(s_products):
    rng = np.random.default_rng(4)
    for rows, j, k in ((6, 3, 4), (10, 5, 5)):
        left = rng.standard_normal((rows, j)) + 1j * rng.standard_normal((rows, j))
        right = rng.standard_normal((rows, k)) + 1j * rng.standard_normal((rows, k))
        S = rng.standard_normal((rows, rows))
        agree(call(s_products, left.copy(), right.copy(), S.copy(), what="s_products"),
              np.einsum("rj,rs,sk->jk", left, S, right), f"s_products on {rows}-row vectors", rtol=1e-10, atol=1e-12)


def ex3(undamped, max_real_part):
    from ritzedu.analysis import modal
    from ritzedu.assembly import assemble

    for rotor, speed in zip(hidden_rotors()[:2], (7.5, 33.0)):
        quiet = call(undamped, rotor, what="undamped(rotor)")
        try:
            C = array(assemble(quiet, "legendre", 6).C(0.0), "C of undamped(rotor)")
        except Wrong:
            raise
        except Exception:
            raise Wrong("undamped(rotor) should return a rotor") from None
        check(np.all(C == 0.0), "undamped(rotor) should have no bearing damping")
        ev = modal(assemble(rotor, "free-free-eb", 10), speed=speed).all_eigenvalues
        got = number(call(max_real_part, rotor, speed, what="max_real_part"), f"max_real_part at speed {speed}")
        agree(got, np.max(np.abs(ev.real) / np.abs(ev)), f"max_real_part at speed {speed}", rtol=1e-6)
