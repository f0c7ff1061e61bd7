from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 04 (state space and the eigenproblems, Eqs. 23-29).

References: the definition zeta = -Re(lambda)/|lambda|; the plain (unconjugated) products
left^T S right; ritzedu's own modal analysis of rotors built here, with and without bearing damping.
"""

import numpy as np


def ex1(damping_ratio):
    from ritzedu.analysis import modal
    from ritzedu.assembly import assemble

    result = modal(assemble(hidden_rotors()[1], "free-free-eb", 8), speed=13.0)
    cases = [complex(lam) for lam in result.eigenvalues[[0, 3, 5]]]
    cases += [-0.71 + 2.2j, 0.04 + 0.9j, -3.5 + 0.25j]
    for lam in cases:
        for form in (lam, np.complex128(lam)):
            got = number(call(damping_ratio, form, what=f"damping_ratio({lam:.4g})"), f"damping_ratio({lam:.4g})")
            agree(got, -lam.real / abs(lam), f"damping_ratio({lam:.4g})", rtol=1e-10, atol=1e-15)


def ex2(s_products):
    rng = np.random.default_rng(4)
    for rows, j, k in ((6, 3, 4), (10, 5, 5), (4, 1, 2)):
        left = rng.standard_normal((rows, j)) + 1j * rng.standard_normal((rows, j))
        right = rng.standard_normal((rows, k)) + 1j * rng.standard_normal((rows, k))
        S = rng.standard_normal((rows, rows))
        want = np.einsum("rj,rs,sk->jk", left, S, right)
        agree(call(s_products, left.copy(), right.copy(), S.copy(), what="s_products(left, right, S)"), want,
              f"s_products on {rows}-row vectors of the test's", rtol=1e-10, atol=1e-12)


def _reference_max(rotor, speed):
    from ritzedu.analysis import modal
    from ritzedu.assembly import assemble

    ev = modal(assemble(rotor, "free-free-eb", 10), speed=speed).all_eigenvalues
    return float(np.max(np.abs(ev.real) / np.abs(ev)))


def ex3(undamped, max_real_part):
    from ritzedu.assembly import assemble

    for rotor, speed in zip(hidden_rotors(), (7.5, 33.0, 18.0)):
        quiet = call(undamped, rotor, what="undamped(rotor)")
        try:
            before, after = assemble(rotor, "legendre", 6), assemble(quiet, "legendre", 6)
        except Exception:
            raise Wrong("undamped(rotor) should return a rotor (the test could not assemble it)") from None
        agree(array(after.C(0.0), "C of undamped(rotor)"), np.zeros_like(before.C(0.0)),
              "the damping matrix of undamped(rotor) (every bearing's damping should be zero)", atol=0.0)
        for name in ("M", "K_shaft", "G1"):
            agree(array(getattr(after, name), f"{name} of undamped(rotor)"), getattr(before, name),
                  f"{name} of undamped(rotor) (only the bearing damping should change)", rtol=1e-12, atol=1e-12)
        agree(array(after.K(0.0), "K of undamped(rotor)"), before.K(0.0),
              "the bearing stiffness of undamped(rotor) (only the damping should change)", rtol=1e-12, atol=1e-12)
        got = number(call(max_real_part, rotor, speed, what="max_real_part(rotor, speed)"),
                     f"max_real_part(rotor, {speed})")
        agree(got, _reference_max(rotor, speed), f"max_real_part on a rotor of the test's at speed {speed}",
              rtol=1e-6)
        if any(float(b.params.get("kyz", 0.0)) != float(b.params.get("kzy", 0.0)) for b in rotor.bearings):
            continue  # cross-coupled: K is not symmetric, so real parts remain without damping (lesson 06)
        quiet_max = number(call(max_real_part, quiet, speed, what="max_real_part(undamped(rotor), speed)"),
                           f"max_real_part(undamped(rotor), {speed})")
        check(abs(quiet_max) < 1e-8, f"max_real_part(undamped(rotor), {speed}) should vanish: without damping "
                                     "every eigenvalue is imaginary")
