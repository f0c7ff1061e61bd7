"""Checks of lesson 13 (Lagrange's equations to Eq. 16): the student's symbolic builders, evaluated.

Exercise 1 is compared with ``rz.assemble`` for orthonormal Legendre bases and, for bases that are not
orthonormal (such as ``[1, x, x^2]``), through the congruence ``M_psi = B M_P B^T`` with the Legendre
functions ``P`` of the same space (``T_ij = int psi_i P_j dx``, ``B = diag(T, T, T, T)``), so that every
shaft integral of Eqs. (9)-(13) is a full matrix rather than a delta.
"""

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


def _congruence(x, psi):
    """B = diag(T, T, T, T) with T_ij = int_0^1 psi_i P_j dx: psi = T P for a basis of the Legendre space."""
    import sympy as sp

    legendre = _legendre(x, len(psi))
    T = np.array([[float(sp.integrate(sp.expand(f * p), (x, 0, 1))) for p in legendre] for f in psi])
    return np.kron(np.eye(4), T)


@exercise(1)
def ex1(mass_matrix, symbols):
    """M from the student's Lagrangian for Legendre bases N = 2, 3 and for [1, x, x^2], two rotors."""
    import sympy as sp

    from ritzedu.assembly import assemble

    x, r, mu, rT, xd = symbols
    cases = [(f"the Legendre basis, N = {n}", _legendre(x, n), np.eye(4 * n)) for n in (2, 3)]
    powers = [sp.Integer(1), x, x**2]
    cases.append(("[1, x, x^2] (not orthonormal)", powers, _congruence(x, powers)))
    for what, psi, B in cases:
        n = len(psi)
        M = call(mass_matrix, psi, name="mass_matrix")
        for rotor in (lesson_rotor(), second_rotor()):
            d = rotor.disks[0]
            values = {r: rotor.shaft.radius, mu: d.mass_ratio, rT: d.transverse_gyration, xd: d.x}
            got = _numeric(M, values, f"mass_matrix for {what}")
            close(got, B @ assemble(rotor, "legendre", n).M @ B.T, f"mass_matrix for {what}, disk at x = {d.x}",
                  rtol=1e-10, atol=1e-13)
    return "the Hessian of T in the rates is M of Eq. (16), for any basis."


@exercise(2)
def ex2(bearing_block, x):
    """The v-w bearing block k_yz psi(x_b) psi(x_b)^T (Eq. 20) from the student's virtual work, four cases."""
    import sympy as sp

    cases = ((_legendre(x, 2), "Legendre", sp.Rational(1, 2), 37.5), (_legendre(x, 3), "Legendre", sp.Rational(3, 10), -12.0),
             (_legendre(x, 3), "Legendre", sp.Integer(0), 250.0), ([sp.Integer(1), x, x**2], "[1, x, x^2]", sp.Rational(2, 3), 5.0))
    for psi, name, xb, k in cases:
        n = len(psi)
        got = _numeric(call(bearing_block, psi, xb, k, name="bearing_block"), {}, "bearing_block")
        p = np.array([float(f.subs(x, xb)) for f in psi])
        require(got.shape == (n, n), f"bearing_block for N = {n} has shape {got.shape}, expected ({n}, {n})")
        close(got, k * np.outer(p, p), f"bearing_block({name}, N = {n}, x_b = {xb}, k_yz = {k})", rtol=1e-12, atol=1e-12)
    return "k_yz sits in the v rows and w columns: the force in y from a displacement in z."
