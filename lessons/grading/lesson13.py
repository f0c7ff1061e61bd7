from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 13 (Lagrange's equations to Eq. 16): the student's symbolic builders on bases
that are not orthonormal, so every shaft integral of Eqs. (9)-(13) is a full matrix, not a delta.

The test makes its own sympy symbols with the lesson's names and assumptions (sympy treats equal
names and assumptions as the same symbol), so it substitutes into the student's expressions without
using the objects the check cell passes. References: ex1 the mass matrix of Eqs. (9)-(13),
M_vv = int psi psi^T dx + mu_d psi(x_d) psi(x_d)^T and M_aa = r^2/4 int psi psi^T dx
+ mu_d r_T^2 psi(x_d) psi(x_d)^T (exact sympy integrals), for the hidden rotors' numbers; ex2 the
bearing block k_yz psi(x_b) psi(x_b)^T of Eq. (20).
"""

import numpy as np


def _symbols():
    import sympy as sp

    x = sp.Symbol("x", real=True)
    r, mu, rT, xd = sp.symbols("r mu_d r_T x_d", real=True)
    return x, r, mu, rT, xd


def _bases(x):
    """Bases of the test's choice: monomials, a non-orthogonal mix, and the orthonormal N = 2 set."""
    import sympy as sp

    return (("[1, x, x^2]", [sp.Integer(1), x, x**2]),
            ("[x, 1 - x, x^2 (1 - x)]", [x, 1 - x, x**2 * (1 - x)]),
            ("orthonormal Legendre, N = 2", [sp.Integer(1), sp.sqrt(3) * (2 * x - 1)]))


def _numeric(matrix, values, what):
    import sympy as sp

    try:
        A = sp.Matrix(matrix).subs(values).evalf()
    except Exception:  # anything that is not a matrix of expressions in the lesson's symbols
        raise Wrong(f"{what} should be a sympy Matrix of the lesson's symbols") from None
    return array(A.tolist(), what)


def _mass(psi, x, rotor):
    """M of Eqs. (9)-(13) for the basis psi (the same list for displacements and rotations), in floats."""
    import sympy as sp

    n = len(psi)
    gram = np.array([[float(sp.integrate(sp.expand(psi[i] * psi[j]), (x, 0, 1))) for j in range(n)]
                     for i in range(n)])
    disk = rotor.disks[0]
    at = np.array([float(f.subs(x, disk.x)) for f in psi])
    translation = gram + disk.mass_ratio * np.outer(at, at)
    rotation = rotor.shaft.radius ** 2 / 4 * gram + disk.mass_ratio * disk.transverse_gyration ** 2 * np.outer(at, at)
    M = np.zeros((4 * n, 4 * n))
    for block, part in enumerate((translation, rotation, translation, rotation)):
        M[block * n:(block + 1) * n, block * n:(block + 1) * n] = part
    return M


def ex1(mass_matrix, symbols):
    """mass_matrix for two non-orthonormal bases (N = 3) and the orthonormal N = 2, two hidden rotors."""
    x, r, mu, rT, xd = _symbols()
    rotors = hidden_rotors()[:2]
    for name, psi in _bases(x):
        M = call(mass_matrix, list(psi), what=f"mass_matrix({name})")
        for k, rotor in enumerate(rotors):
            d = rotor.disks[0]
            values = {r: rotor.shaft.radius, mu: d.mass_ratio, rT: d.transverse_gyration, xd: d.x}
            what = f"mass_matrix({name}) for the test's rotor {k + 1}"
            agree(_numeric(M, values, what), _mass(psi, x, rotor), what, rtol=1e-10, atol=1e-12)


def ex2(bearing_block, x):
    """bearing_block for non-orthonormal bases, positions and coefficients of the test's choice."""
    import sympy as sp

    x = _symbols()[0]
    bases = dict(_bases(x))
    for name, xb, k in (("[1, x, x^2]", sp.Rational(2, 5), 61.25), ("[x, 1 - x, x^2 (1 - x)]", sp.Rational(7, 8), -8.5),
                        ("[1, x, x^2]", sp.Integer(1), 140.0), ("[x, 1 - x, x^2 (1 - x)]", sp.Integer(0), 3.0)):
        psi = bases[name]
        what = f"bearing_block({name}, x_b = {xb}, k_yz = {k})"
        got = _numeric(call(bearing_block, list(psi), xb, k, what=what), {}, what)
        at = np.array([float(f.subs(x, xb)) for f in psi])
        agree(got, k * np.outer(at, at), what, rtol=1e-12, atol=1e-12)
