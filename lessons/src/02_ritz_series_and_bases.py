# %% [markdown]
# # Lesson 02 — The Ritz series and its basis functions (Eq. 7)
#
# **What this lesson covers.** How the four fields $v, \alpha, w, \beta$ are written as finite sums of
# chosen functions (Eq. (7)); two of the registered basis families — the free-free Euler–Bernoulli beam
# modes the paper uses, and orthonormal shifted Legendre polynomials; their orthonormality; and why the
# textbook $\cosh/\sinh$ formula for the beam modes silently loses every digit beyond $N \approx 12$.

# %% [markdown]
# ## 1. The Ritz series — Eq. (7)
#
# $$\begin{aligned}
# v &= \sum_{j=1}^N \psi_j(x)\, q_j^{(v)}(t), & w &= \sum_{j=1}^N \psi_j(x)\, q_j^{(w)}(t),\\
# \alpha &= \sum_{j=1}^N \phi_j(x)\, q_j^{(\alpha)}(t), & \beta &= \sum_{j=1}^N \phi_j(x)\, q_j^{(\beta)}(t)
# \end{aligned} \tag{7}$$
#
# *Meaning:* the unknown functions of $x$ and $t$ become $4N$ unknown functions of $t$ only, the
# generalized coordinates $q$. The $\psi_j$ (displacement) and $\phi_j$ (rotation) must satisfy the
# *geometric* boundary conditions that apply ($\psi_j = 0$ where the displacement is held, $\phi_j = 0$
# where the rotation is held); the natural ones come out of the energy. The paper's rotor has free ends
# and flexible bearings, so no function has to vanish anywhere — the free-free beam modes qualify.
# $N$ counts every function of a series, the two rigid-body modes included.

# %%
import numpy as np
import matplotlib.pyplot as plt
import ritzedu as rz
from ritzedu.bases.free_free_eb import free_free_roots

for name in rz.bases.available():          # the registry: built-ins and installed plugins
    family = rz.bases.get_family(name)
    print(f"{name:14s} max {family.max_terms} terms - {family.description}")

# %% [markdown]
# ## 2. Free-free Euler–Bernoulli modes
#
# $\psi_1 = 1$ (translation), $\psi_2 = \sqrt3(2x - 1)$ (rotation about the midpoint) and, for
# $j \ge 3$ with $k = j - 2$ and $\beta_k$ the $k$-th root of $\cos\beta\cosh\beta = 1$,
#
# $$\psi_j = \cosh\beta_k x + \cos\beta_k x - s_k(\sinh\beta_k x + \sin\beta_k x),\qquad
#   s_k = \frac{\cosh\beta_k - \cos\beta_k}{\sinh\beta_k - \sin\beta_k}.$$
#
# All are orthonormal on $[0, 1]$: $\int_0^1 \psi_j \psi_n\,dx = \delta_{jn}$.

# %%
eb = rz.bases.get_family("free-free-eb")
N = 6
basis = eb.build(N, "displacement")        # a Basis: call it with points x
x = np.linspace(0.0, 1.0, 401)
values, slopes = basis(x)                  # each of shape (401, N)

fig, ax = plt.subplots(figsize=(7, 3.5))
for j in range(N):
    ax.plot(x, values[:, j], label=f"$\\psi_{j + 1}$")
ax.set_xlabel("x"); ax.legend(ncol=3, fontsize="small"); ax.grid(alpha=0.3)
ax.set_title("free-free Euler-Bernoulli modes (Eq. 7 basis, N = 6)")
plt.show()

# %%
betas = free_free_roots(8)
print("beta_k         :", np.round(betas, 6))
print("(k + 1/2) pi   :", np.round((np.arange(1, 9) + 0.5) * np.pi, 6))

# %% [markdown]
# ### Orthonormality, checked by an independent quadrature
#
# We build the Gram matrix $G_{jn} = \int_0^1 \psi_j\psi_n\,dx$ with numpy's own Gauss–Legendre rule
# (not ritzedu's) and compare it with the identity.

# %%
points = 200
nodes, weights = np.polynomial.legendre.leggauss(points)
xg, wg = 0.5 * (nodes + 1.0), 0.5 * weights          # mapped to [0, 1]
big = eb.build(30, "displacement")
B = big.values(xg)
gram = B.T @ (wg[:, None] * B)
print("N = 30: max |G - I| =", np.abs(gram - np.eye(30)).max())

# %% [markdown]
# ## 3. Why the textbook form fails beyond N ≈ 12
#
# In the formula above $\cosh\beta x$ and $s\,\sinh\beta x$ both grow like $e^{\beta x}/2$ while their
# difference stays of order 1: near $x = 1$ two numbers of size $e^{\beta}$ cancel, and with a relative
# rounding error of $10^{-16}$ the result carries an absolute error of about $10^{-16} e^{\beta}$. With
# $\beta_k \approx (k + \tfrac12)\pi$ that error reaches about $10^{-2}$ at $k = 10$ ($N = 12$) and swamps
# the function ($|\psi| \le 2$) by $N = 14$. ritzedu evaluates an algebraically equal form in which every
# term is bounded (see `help(ritzedu.bases.free_free_eb)`). Let us see the textbook form fail:

# %%
def textbook_mode(x, beta):
    # the cosh/sinh form above, evaluated literally
    s = (np.cosh(beta) - np.cos(beta)) / (np.sinh(beta) - np.sin(beta))
    return np.cosh(beta * x) + np.cos(beta * x) - s * (np.sinh(beta * x) + np.sin(beta * x))

K = 22
stable = eb.build(K + 2, "displacement").values(x)[:, 2:]     # ritzedu's flexible modes, (401, K)
roots = free_free_roots(K)
error = [np.abs(textbook_mode(x, roots[k]) - stable[:, k]).max() for k in range(K)]
for k in (4, 8, 9, 10, 11, 12, 14):
    print(f"N = {k + 2:2d} (beta = {roots[k - 1]:6.2f}): max error of the textbook form {error[k - 1]:.1e}")

fig, ax = plt.subplots(figsize=(6, 3.5))
ax.semilogy(np.arange(1, K + 1) + 2, error, "o-", label="textbook cosh/sinh form")
ax.semilogy(np.arange(1, K + 1) + 2, 1e-16 * np.exp(roots), "k--", label=r"$10^{-16} e^{\beta}$")
ax.axhline(2.0, color="gray", lw=0.8)
ax.axhline(0.02, color="gray", lw=0.8, ls=":")
ax.set_xlabel("N (index of the last function)"); ax.set_ylabel("max error on the 401 points of x")
ax.legend(); ax.grid(alpha=0.3)
plt.show()

# %% [markdown]
# ## 4. Orthonormal Legendre polynomials
#
# $\psi_j(x) = \sqrt{2j - 1}\, P_{j-1}(2x - 1)$, evaluated by the three-term recurrence, which is stable
# to high degree. Products of two of them are polynomials, so a Gauss rule with $N$ points integrates
# them exactly.

# %%
leg = rz.bases.get_family("legendre").build(6, "displacement")
fig, ax = plt.subplots(figsize=(7, 3.5))
ax.plot(x, leg.values(x))
ax.set_xlabel("x"); ax.set_title("orthonormal shifted Legendre polynomials, N = 6"); ax.grid(alpha=0.3)
plt.show()

# %% [markdown]
# **Try changing** `N` in the plots, or build `"legendre"` with 100 terms and repeat the Gram check with
# 100 Gauss points. Which family has a built-in limit (`max_terms`), and why might it need one?

# %% [markdown]
# **Why?** The textbook formula and ritzedu's form are algebraically equal. Why does only one of them fail
# at large $N$, and why near $x = 1$ rather than near $x = 0$? Answer in two or three sentences.

# %% [markdown] tags=["written-answer"]
# In the textbook form $\cosh\beta x$ and $s\sinh\beta x$ are each of size about $e^{\beta x}/2$ while
# their difference is of order 1, so the subtraction cancels almost every digit: the rounding error of
# about $10^{-16} e^{\beta x}$ is what is left, and it grows with $x$ and with $\beta \approx (k + \frac12)\pi$.
# Near $x = 0$ the terms are of order 1 and nothing cancels. ritzedu's form rewrites the growing terms as
# decaying exponentials such as $e^{-\beta(1 - x)}$, so no term is large and nothing has to cancel.

# %% [markdown]
# ## 5. Exercises

# %% [markdown]
# **Exercise 1.** Every flexible free-free mode has $\psi(0) = 2$ and $|\psi(1)| = 2$. Write
# `flexible_values(n, x)`: the values of the flexible modes ($j \ge 3$) of ritzedu's free-free basis with
# $N = n$ at the points `x`, an array of shape `(len(x), n - 2)`. Look at `np.abs(flexible_values(40, np.array([0.0, 1.0])))`.
# The check compares with the closed form at small $N$ and at interior points of its choice, and with
# $|\psi| = 2$ at the ends for $N = 40$.

# %% tags=["exercise-starter"]
def flexible_values(n, x):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson02
lesson02.ex1(flexible_values)

# %% tags=["exercise-solution"]
def flexible_values(n, x):
    return eb.build(n, "displacement").values(np.asarray(x, dtype=float))[:, 2:]

print(np.abs(flexible_values(40, np.array([0.0, 1.0]))).round(12).max())

# %% [markdown]
# **Exercise 2.** Using `textbook_mode`, `free_free_roots` and ritzedu's basis `eb`, write
# `first_failure(tolerance)`: the smallest $N$ (index of the last function, $N = k + 2$) at which the textbook
# form's largest error on the lesson's grid `x` (the 401 points of the plots) exceeds `tolerance` — the
# quantity of the table and the figure above. What is `first_failure(0.02)` (the dotted line, 1 % of
# $|\psi| \le 2$)? The check tries several tolerances; measure on `x`, not at one point: the error at a single
# point can be zero by luck of rounding.

# %% tags=["exercise-starter"]
def first_failure(tolerance):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson02.ex2(first_failure)

# %% tags=["exercise-solution"]
def first_failure(tolerance):
    for k, beta in enumerate(free_free_roots(30)):           # N = k + 3 for k = 0, 1, ...
        psi = eb.build(k + 3, "displacement").values(x)[:, -1]
        if np.abs(textbook_mode(x, beta) - psi).max() > tolerance:
            return k + 3

print("first_failure(0.02) =", first_failure(0.02))

# %% [markdown]
# **Exercise 3.** Products of two Legendre polynomials of degree $\le 39$ have degree $\le 78$, which an
# $n$-point Gauss rule integrates exactly when $2n - 1 \ge 78$. Write `gram(n, points)`: the Gram matrix
# $G_{jk} = \int_0^1 \psi_j\psi_k\,dx$ of the Legendre basis with $N = n$, integrated by numpy's `points`-point
# Gauss rule mapped to $[0, 1]$. Compare `gram(40, 40)` and `gram(40, 39)` with the identity. The check also
# uses too few points, where $G \ne I$.

# %% tags=["exercise-starter"]
def gram(n, points):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson02.ex3(gram)

# %% tags=["exercise-solution"]
def gram(n, points):
    nodes, weights = np.polynomial.legendre.leggauss(points)
    L = rz.bases.get_family("legendre").build(n, "displacement").values(0.5 * (nodes + 1))
    return L.T @ (0.5 * weights[:, None] * L)

print(np.abs(gram(40, 40) - np.eye(40)).max(), np.abs(gram(40, 39) - np.eye(40)).max())

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 3 (Eq. 7) and Section 6 (the free-free beam functions).
# * theory: [ritz_series](../docs/theory/ritz_series.md); the module docstrings of `ritzedu.bases.free_free_eb` and `ritzedu.bases.legendre`.
# * Next: [lesson 13](13_lagrange_to_eq16.ipynb) derives the equations of motion, Eq. (16), from the energies
#   and these series; then [lesson 03](03_assembling_the_matrices.ipynb) assembles $M$, $K$, $C$ and $G$ from them.
