"""Checks of lesson 13 (Lagrange's equations to Eq. 16): the student's symbolic builders, evaluated."""

import numpy as np

from . import Hint, call, close, exercise, lesson_rotor, require, second_rotor


def _legendre(x, n):
    import sympy as sp

    return [sp.sqrt(2 * j + 1) * sp.legendre(j, 2 * x - 1) for j in range(n)]


def _numeric(matrix, values, what):
    import sympy as sp

    try:
        A = sp.Matrix(matrix).subs(values).evalf()
        return np.array(A, dtype=float)
    except (TypeError, ValueError, sp.SympifyError) as err:
        raise Hint(f"{what} should be a sympy Matrix of the lesson's symbols ({type(err).__name__}: {err})") from None


@exercise(1)
def ex1(mass_matrix, symbols):
    """M from the student's Lagrangian for Legendre bases N = 2, 3, two rotors, against rz.assemble."""
    from ritzedu.assembly import assemble

    x, r, mu, rT, xd = symbols
    for n in (2, 3):
        M = call(mass_matrix, _legendre(x, n), name="mass_matrix")
        for rotor in (lesson_rotor(), second_rotor()):
            d = rotor.disks[0]
            values = {r: rotor.shaft.radius, mu: d.mass_ratio, rT: d.transverse_gyration, xd: d.x}
            got = _numeric(M, values, f"mass_matrix (N = {n})")
            close(got, assemble(rotor, "legendre", n).M, f"mass_matrix for N = {n}, disk at x = {d.x}",
                  rtol=1e-10, atol=1e-13)
    return "the Hessian of T in the rates is M of Eq. (16), for any basis."


@exercise(2)
def ex2(bearing_block, x):
    """The v-w bearing block k_yz psi(x_b) psi(x_b)^T (Eq. 20) from the student's virtual work, three cases."""
    import sympy as sp

    for n, xb, k in ((2, sp.Rational(1, 2), 37.5), (3, sp.Rational(3, 10), -12.0), (3, sp.Integer(0), 250.0)):
        psi = _legendre(x, n)
        got = _numeric(call(bearing_block, psi, xb, k, name="bearing_block"), {}, "bearing_block")
        p = np.array([float(f.subs(x, xb)) for f in psi])
        require(got.shape == (n, n), f"bearing_block for N = {n} has shape {got.shape}, expected ({n}, {n})")
        close(got, k * np.outer(p, p), f"bearing_block(N = {n}, x_b = {xb}, k_yz = {k})", rtol=1e-12, atol=1e-12)
    return "k_yz sits in the v rows and w columns: the force in y from a displacement in z."
