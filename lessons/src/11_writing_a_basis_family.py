# %% [markdown]
# # Lesson 11 — Writing your own basis family
#
# **What this lesson covers.** The functions $\psi_j$, $\phi_j$ of the Ritz series (Eq. 7) are a plugin
# too. You will read the `BasisFamily` interface, write a small family in this notebook (powers of $x$),
# put it through the same contract checks every built-in family passes (`ritzedu.testing`) — and watch
# them catch a real flaw — then look at the example plugin `plugins/ritzedu-chebyshev` (installed with the
# course environment) and compare the families on Lee's rotor.

# %%
from importlib import metadata

import numpy as np
import matplotlib.pyplot as plt
from numpy.polynomial import polynomial as P
import ritzedu as rz
from ritzedu import testing
from ritzedu.bases import Basis, BasisFamily, holds_displacement, holds_rotation
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # small dense eigenproblems: one BLAS thread is fastest

rotor = rz.load("lee2002")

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
# condition, theory: [ritz_series](../docs/theory/ritz_series.md)); nothing is imposed at the free end — the natural conditions come out of the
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
# matrix, whose condition number grows like $e^{3.5N}$, about 30 times per added function). The message
# above names the first case that fails at $N = 6$: a **pinned–free** displacement set, whose functions
# all carry the factor $x$ and so are closer to dependent still. The free–free powers fail one function
# later, at $N = 7$ — the next cell prints the scaled condition numbers of both cases against ritzedu's
# limit `testing.MAX_GRAM_CONDITION` ($10^8$, i.e. eight digits lost). That is why ritzedu's polynomial
# families use orthogonal (Legendre) polynomials.

# %%
conditions = {}
for n in (5, 6, 7):
    for ends in (("free", "free"), ("pinned", "free")):
        b = Monomials().build(n, "displacement", *ends)
        xg, wg = np.polynomial.legendre.leggauss(40)
        F = b.values(0.5 * (xg + 1))
        G = F.T @ (0.5 * wg[:, None] * F)
        d = np.sqrt(np.diag(G))
        cond = conditions[n, ends] = np.linalg.cond(G / np.outer(d, d))
        print(f"N = {n}, {ends[0]:6s}-{ends[1]}: scaled Gram condition {cond:8.2e}",
              "fails" if cond > testing.MAX_GRAM_CONDITION else "passes")
free = ("free", "free")
print(f"growth per added function (free-free): {conditions[6, free] / conditions[5, free]:.0f} and "
      f"{conditions[7, free] / conditions[6, free]:.0f} times; e^3.5 = {np.exp(3.5):.0f}")

# %% [markdown]
# In a plugin you would run the same checks under pytest:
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
# $T_{k+1} \pm T_k$ to vanish at held ends. Its `pyproject.toml` registers it in the group `ritzedu.bases`;
# the course environment installs it (`-e plugins/ritzedu-chebyshev` in `environment.txt`), exactly as
# for the bearing plugin of lesson 10, so the installed metadata carries the entry point:

# %%
cheb_dist = metadata.distribution("ritzedu-chebyshev")
for ep in cheb_dist.entry_points:
    print(f"[{ep.group}] {ep.name} = {ep.value}")

from ritzedu_chebyshev import Chebyshev

print("the registry finds the same class:", type(rz.bases.get_family("chebyshev")) is Chebyshev)

# %% [markdown]
# Its own test suite, `plugins/ritzedu-chebyshev/tests/test_contract.py`, is the shipped contract:
#
# ```python
# from ritzedu.testing import BasisFamilyContract
# from ritzedu_chebyshev import Chebyshev
#
# class TestChebyshevContract(BasisFamilyContract):
#     family = Chebyshev
#     terms = 8
# ```

# %%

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
# $H_{ij} = 1/(i + j - 1)$. Write `largest_n(limit)`: scale $H$ to unit diagonal, $H_{ij}/\sqrt{H_{ii}H_{jj}}$, and
# return the largest $N$ (from 2 to 12) whose condition number is at most `limit`. What is
# `largest_n(testing.MAX_GRAM_CONDITION)` (ritzedu's limit, $10^8$)? The check tries other limits too.

# %% tags=["exercise-starter"]
def largest_n(limit):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson11
lesson11.ex1(largest_n)

# %% tags=["exercise-solution"]
def scaled_hilbert_condition(n):
    H = 1.0 / (np.add.outer(np.arange(n), np.arange(n)) + 1.0)     # H_ij = 1 / (i + j - 1), i, j from 1
    d = np.sqrt(np.diag(H))
    return np.linalg.cond(H / np.outer(d, d))

def largest_n(limit):
    return max(n for n in range(2, 13) if scaled_hilbert_condition(n) <= limit)

n_max = largest_n(testing.MAX_GRAM_CONDITION)
testing.check_independence(Monomials, "displacement", "free", "free", n=n_max)    # passes
print("N =", n_max, "passes the contract's independence check")

# %% [markdown]
# **Exercise 2.** A broken family: `Short` builds one function too few (an off-by-one that is easy to make).
# Write `shape_error(family, n)`: run `testing.check_shapes(family, "displacement", "free", "free", n=n)`, catch
# the error — a `rz.errors.BasisError`, raised by `BasisFamily.build` before any array is used — and return
# its message (`str(err)`), or `None` if the check passes. The check calls it on broken families of its
# own (too few functions, too many) and on a sound one.

# %% tags=["exercise-starter"]
class Short(Monomials):
    name = "short"

    def functions(self, n, field, left, right, rotor=None):
        return super().functions(n - 1, field, left, right, rotor)

def shape_error(family, n):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson11.ex2(shape_error, Short)

# %% tags=["exercise-solution"]
class Short(Monomials):
    name = "short"

    def functions(self, n, field, left, right, rotor=None):
        return super().functions(n - 1, field, left, right, rotor)

def shape_error(family, n):
    try:
        testing.check_shapes(family, "displacement", "free", "free", n=n)
    except rz.errors.BasisError as err:
        return str(err)
    return None

print(shape_error(Short, 4))

# %% [markdown]
# **Exercise 3.** Same space, same answer: write `speeds_with(family)`, the critical speeds of Lee's rotor with a
# basis family (a name or a family object) at $N = 10$ (`rz.campbell(..., max_speed=50, count=26).critical_speeds().speeds`).
# Compare `speeds_with(Chebyshev)` with `speeds_with("legendre")`. The check runs it on the installed
# Chebyshev family and on the beam modes.
#
# **Why** do Chebyshev and Legendre polynomials give the same critical speeds to round-off, while the
# free-free beam functions at the same $N$ do not? Answer in two or three sentences below the solution.

# %% tags=["exercise-starter"]
def speeds_with(family):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson11.ex3(speeds_with)

# %% tags=["exercise-solution"]
def speeds_with(family):
    return rz.campbell(rz.assemble(rotor, family, 10), max_speed=50.0, count=26).critical_speeds().speeds

print(speeds_with(Chebyshev) / speeds_with("legendre") - 1)

# %% [markdown] tags=["written-answer"]
# The Ritz method finds the stationary point of the energy over the **space** the functions span, not
# over the particular functions: any basis of the same space gives the same matrices up to a change of
# coordinates $q = T\tilde q$ ($M \to T^T M T$, ...), hence the same eigenvalues. Chebyshev $T_k(2x-1)$
# and Legendre polynomials of degree below $N$ both span all polynomials of degree below $N$, so they
# agree to round-off. The free-free beam functions span a different $N$-dimensional space (two rigid-body
# functions and hyperbolic-trigonometric modes), so their approximation error, and their critical
# speeds, differ.

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 3 (Eq. 7: the series and their admissibility) and the choice of
#   free-free beam functions in Section 6; L. Meirovitch, *Principles and Techniques of Vibrations*
#   (Prentice Hall, 1997), ch. 8 (the Rayleigh–Ritz method: admissible functions, completeness).
# * `plugins/ritzedu-chebyshev/README.md`; `help(ritzedu.testing)`; `help(ritzedu.bases.BasisFamily)`.
# * numpy.polynomial (the pattern ritzedu's families follow); J. P. Boyd, *Chebyshev and Fourier
#   Spectral Methods* (Dover, 2001).
