# %% [markdown]
# # Lesson 11 — Writing your own basis family
#
# **What this lesson covers.** The functions $\psi_j$, $\phi_j$ of the Ritz series (Eq. 7) are a plugin
# too. You will read the `BasisFamily` interface, write a small family in this notebook (powers of $x$),
# put it through the same contract checks every built-in family passes (`ritzedu.testing`) — and watch
# them catch a real flaw — then look at the example plugin `plugins/ritzedu-chebyshev` and compare the
# families on Lee's rotor.

# %%
import sys
from pathlib import Path

import numpy as np
import matplotlib.pyplot as plt
from numpy.polynomial import polynomial as P
import ritzedu as rz
from ritzedu import testing
from ritzedu.bases import Basis, BasisFamily, holds_displacement, holds_rotation
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # small dense eigenproblems: one BLAS thread is fastest

rotor = rz.load("lee2002")
PLUGIN = Path("..") / "plugins" / "ritzedu-chebyshev"

# %% [markdown]
# ## 1. The interface
#
# The Ritz series of Eq. (7),
#
# $$v = \sum_{j=1}^{N}\psi_j(x)\,q^v_j,\qquad \alpha = \sum_{j=1}^{N}\phi_j(x)\,q^\alpha_j \tag{7}$$
#
# (and likewise $w$, $\beta$), needs from a family only the **values and first derivatives** of its
# functions at the quadrature points; the assembler does all the integrals of Eqs. (8)–(21). A family is a
# subclass of `BasisFamily` with
#
# * `name`, `description`, `max_terms`, `hierarchical` (are the first $n$ functions of size $N$ the size-$n$ set?);
# * `supports(field, left, right)`: which end conditions it can serve (`field` is `"displacement"` or
#   `"rotation"`; ends are `free`, `pinned`, `clamped`, `guided`);
# * `functions(n, field, left, right, rotor)` returning a `Basis(n, function, quadrature_points,
#   breakpoints, label)`, where `function(x)` maps points of shape `(m,)` to `(values, slopes)`, each `(m, n)`.
#
# A built-in family at work — Legendre functions for a displacement pinned at the left end:

# %%
legendre = rz.bases.get_family("legendre")
basis = legendre.build(4, "displacement", "pinned", "free")
values, slopes = basis(np.array([0.0, 0.5, 1.0]))
print(basis, "| quadrature points:", basis.quadrature_points, "| breakpoints:", basis.breakpoints)
print("values at x = 0, 0.5, 1 (rows):\n", np.round(values, 4))

# %% [markdown]
# The functions vanish at $x = 0$, where a pinned end holds the displacement (a *geometric* boundary
# condition, SPEC §3); nothing is imposed at the free end — the natural conditions come out of the
# energy.
#
# ## 2. A family of our own: powers of $x$
#
# $f_j(x) = x^{j-1}\,w(x)$ with $w = x$ if the left end holds the field, $(1-x)$ if the right end does,
# both or neither. Values and slopes come from one polynomial Vandermonde matrix (vectorised, no loop
# over points); $n + \deg w$ Gauss points integrate the products exactly.

# %%
class Monomials(BasisFamily):
    name = "monomials"
    description = "powers x^k, times x and/or (1 - x) where an end holds the field (lesson 11)"
    hierarchical = True

    def supports(self, field, left, right):
        return True

    def supported_description(self):
        return "it supports every end condition"

    def functions(self, n, field, left, right, rotor=None):
        holds = holds_displacement if field == "displacement" else holds_rotation
        weight = P.polymul(P.polypow([0.0, 1.0], int(holds(left))), P.polypow([1.0, -1.0], int(holds(right))))
        degree = n - 1 + len(weight) - 1
        coef = np.zeros((degree + 1, n))                 # column j: coefficients of x^j w(x)
        for j in range(n):
            coef[j:j + len(weight), j] = weight
        dcoef = np.vstack([P.polyder(coef, axis=0), np.zeros((1, n))])

        def evaluate(x):
            V = P.polyvander(x, degree)                  # (m, degree + 1)
            return V @ coef, V @ dcoef

        return Basis(n, evaluate, degree + 1, (), f"monomials ({field}, N={n})")

mono = Monomials().build(4, "displacement", "clamped", "free")
print(np.round(mono.values(np.array([0.0, 0.5, 1.0])), 4))

# %% [markdown]
# ## 3. The contract checks — `ritzedu.testing`
#
# ritzedu ships the checks its own families pass, for plugin authors: shapes, slopes against finite
# differences, end conditions, linear independence (the condition number of the Gram matrix
# $\int f_i f_j\,dx$), the hierarchy, that unsupported cases raise, and a smoke assembly ($M$ symmetric
# positive definite, $G_1$ skew). Each loops over every case the family says it supports:

# %%
print(len(testing.contract_cases(Monomials)), "supported (field, left, right) cases")
testing.check_family(Monomials, n=5)
print("check_family(Monomials, n=5): every check passes")
try:
    testing.check_family(Monomials, n=6)
except AssertionError as err:
    print("n = 6 fails:", err)

# %% [markdown]
# The checks caught a genuine flaw: powers of $x$ are nearly dependent (their Gram matrix is the Hilbert
# matrix, whose condition number grows like $e^{3.5N}$). By $N \approx 7$ a free–free set has lost eight
# digits — which is why ritzedu's polynomial families use orthogonal (Legendre) polynomials. In a plugin
# you would run the same checks under pytest:
#
# ```python
# # tests/test_my_family.py
# from ritzedu.testing import BasisFamilyContract
# from my_family import Monomials
#
# class TestMonomials(BasisFamilyContract):
#     family = Monomials
#     terms = 5
# ```
#
# ## 4. Using it without installing
#
# `rz.assemble` and `rz.convergence_study` accept a family object (or class) wherever they accept a
# registered name. The Ritz answer depends only on the **space** the functions span: powers and Legendre
# polynomials of degree below $N$ span the same space, so the critical speeds agree — to the digits the
# powers' ill-conditioning leaves.

# %%
ours = rz.campbell(rz.assemble(rotor, Monomials(), 8), max_speed=50.0, count=26).critical_speeds()
theirs = rz.campbell(rz.assemble(rotor, "legendre", 8), max_speed=50.0, count=26).critical_speeds()
print("monomials N=8:", np.round(ours.speeds, 6))
print("legendre  N=8:", np.round(theirs.speeds, 6))
print("largest relative difference:", np.max(np.abs(ours.speeds - theirs.speeds) / theirs.speeds))

# %% [markdown]
# ## 5. The example plugin: `plugins/ritzedu-chebyshev`
#
# A complete third-party distribution with one family: Chebyshev polynomials $T_k(2x-1)$, combined as
# $T_{k+1} \pm T_k$ to vanish at held ends. Its `pyproject.toml` registers it in the group `ritzedu.bases`
# (installing works exactly as for the bearing plugin of lesson 10), and its own test suite is the
# shipped contract:

# %%
toml = (PLUGIN / "pyproject.toml").read_text()
print(toml[toml.index("[project.entry-points"):].split("\n\n")[0])
print((PLUGIN / "tests" / "test_contract.py").read_text())

# %%
sys.path.insert(0, str(PLUGIN))                      # import it from the folder, without installing
from ritzedu_chebyshev import Chebyshev

testing.check_family(Chebyshev, n=8)
print("Chebyshev passes the contract at N = 8")
comparison = rz.convergence_study(rotor, bases=(Chebyshev, "legendre", "piecewise-legendre"), terms=(4, 6, 8, 10),
                                  max_speed=50.0, count=26, reference=("piecewise-legendre", 12))
comparison.plot(kind="error")
plt.show()

# %% [markdown]
# Chebyshev and Legendre lie on top of each other — same space again — and the piecewise family, with
# its breakpoints at the bearings and the disk (lesson 07), is ahead of both.
#
# **Try changing** `Monomials` to use $(2x-1)^k$ instead of $x^k$ (replace `[0.0, 1.0]`-based powers by
# powers of `[-1.0, 2.0]`): how much larger an $N$ passes the independence check? Then give your family
# `breakpoints=(0.5,)` and piecewise functions — you have started writing `piecewise-legendre`.

# %% [markdown]
# ## 6. Exercises

# %% [markdown]
# **Exercise 1.** The Gram matrix of $1, x, \dots, x^{N-1}$ on $[0, 1]$ is the Hilbert matrix
#         $H_{ij} = 1/(i + j - 1)$. Scale it to unit diagonal, $H_{ij}/\sqrt{H_{ii}H_{jj}}$, and find the
#         largest $N$ (from 2 to 12) whose condition number is at most $10^8$ (ritzedu's limit,
#         `testing.MAX_GRAM_CONDITION`). Store it in `n_max`.

# %% tags=["exercise-starter"]
n_max = ...  # your code here

# %% tags=["exercise-check"]
if n_max is ...:
    print("Exercise 1: not answered yet.")
else:
    testing.check_independence(Monomials, "displacement", "free", "free", n=n_max)
    try:
        testing.check_independence(Monomials, "displacement", "free", "free", n=n_max + 1)
    except AssertionError:
        print(f"Exercise 1: correct! The contract check agrees: N = {n_max} passes, N = {n_max + 1} fails.")
    else:
        raise AssertionError(f"n_max = {n_max}: N = {n_max + 1} still passes ritzedu's independence check")

# %% tags=["exercise-solution"]
def scaled_hilbert_condition(n):
    i = np.arange(1, n + 1)
    H = 1.0 / (i[:, None] + i[None, :] - 1)
    d = np.sqrt(np.diag(H))
    return np.linalg.cond(H / np.outer(d, d))

n_max = max(n for n in range(2, 13) if scaled_hilbert_condition(n) <= testing.MAX_GRAM_CONDITION)

# %% [markdown]
# **Exercise 2.** A broken family: `Short` builds one function too few (an off-by-one that is easy to make). Run
#         `testing.check_shapes(Short, "displacement", "free", "free", n=4)`, catch the error — a
#         `rz.errors.BasisError`, raised by `BasisFamily.build` before any array is used — and store its
#         message (`str(err)`) in `message`.

# %% tags=["exercise-starter"]
class Short(Monomials):
    name = "short"

    def functions(self, n, field, left, right, rotor=None):
        return super().functions(n - 1, field, left, right, rotor)

message = ...  # your code here

# %% tags=["exercise-check"]
if message is ...:
    print("Exercise 2: not answered yet.")
else:
    assert "'short'" in message and "expected 4" in message, f"unexpected message: {message!r}"
    print("Exercise 2: correct! The error names the family and what was wrong:\n ", message)

# %% tags=["exercise-solution"]
class Short(Monomials):
    name = "short"

    def functions(self, n, field, left, right, rotor=None):
        return super().functions(n - 1, field, left, right, rotor)

try:
    testing.check_shapes(Short, "displacement", "free", "free", n=4)
except rz.errors.BasisError as err:
    message = str(err)

# %% [markdown]
# **Exercise 3.** Same space, same answer: compute the critical speeds of Lee's rotor with the Chebyshev family at
#         $N = 10$ (`rz.campbell(..., max_speed=50, count=26).critical_speeds()`) and store their `.speeds` in
#         `cheb_10`.

# %% tags=["exercise-starter"]
cheb_10 = ...  # your code here

# %% tags=["exercise-check"]
if cheb_10 is ...:
    print("Exercise 3: not answered yet.")
else:
    leg_10 = rz.campbell(rz.assemble(rotor, "legendre", 10), max_speed=50.0, count=26).critical_speeds().speeds
    assert np.allclose(cheb_10, leg_10, rtol=1e-7), f"chebyshev {cheb_10} vs legendre {leg_10}"
    print("Exercise 3: correct! Chebyshev and Legendre polynomials span the same space.")

# %% tags=["exercise-solution"]
cheb_10 = rz.campbell(rz.assemble(rotor, Chebyshev, 10), max_speed=50.0, count=26).critical_speeds().speeds

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 3 (Eq. 7: the series and their admissibility) and the choice of
#   free-free beam functions in Section 6; L. Meirovitch, *Principles and Techniques of Vibrations*
#   (Prentice Hall, 1997), ch. 8 (the Rayleigh–Ritz method: admissible functions, completeness).
# * `plugins/ritzedu-chebyshev/README.md`; `help(ritzedu.testing)`; `help(ritzedu.bases.BasisFamily)`.
# * numpy.polynomial (the pattern ritzedu's families follow); J. P. Boyd, *Chebyshev and Fourier
#   Spectral Methods* (Dover, 2001).
