# %% [markdown]
# # Lesson 04 — State space, right and left eigenproblems (Eqs. 23–29)
#
# **What this lesson covers.** Eq. (16) is not symmetric ($G$ is skew, bearings may be cross-coupled),
# so its modes are complex and come in two families: right eigenvectors and left (adjoint) ones. You will
# build the paper's state-space matrices $S$ and $R$, solve both eigenproblems with `ritzedu.modal`,
# verify the bi-orthogonality conditions numerically, and read whirl frequencies and logarithmic
# decrements from the eigenvalues.

# %%
import numpy as np
import scipy.linalg
import ritzedu as rz

np.set_printoptions(precision=4, suppress=True, linewidth=110)
rotor = rz.load("lee2002")
system = rz.assemble(rotor, "free-free-eb", 10)
speed = 4.0                       # a dimensionless spin speed near the first two critical speeds

# %% [markdown]
# ## 1. State-space form — Eqs. (23)–(26)
#
# $$X = \begin{bmatrix} q \\ \dot q\end{bmatrix} \tag{23}$$
#
# $$S\dot X - R X = F \tag{24}$$
#
# $$S = \begin{bmatrix}-K & 0\\ 0 & M\end{bmatrix},\qquad R = -\begin{bmatrix}0 & K\\ K & G + C\end{bmatrix} \tag{25}$$
#
# $$F = \begin{bmatrix}0\\ Q\end{bmatrix} \tag{26}$$
#
# *Meaning:* the first block row is the identity $-K\dot q + K\dot q = 0$, the second is Eq. (16). With
# $4N$ coordinates the state has $8N$ entries. (This form needs $K$ nonsingular; ritzedu switches to
# $S = \mathrm{diag}(I, M)$ for a rotor with rigid-body freedom — `form="auto"`.)

# %%
S, R = system.state_matrices(speed, form="paper")
n = system.n
print("S, R shapes:", S.shape, R.shape, "(8N = 80)")
print("S symmetric:", np.allclose(S, S.T), "  R symmetric:", np.allclose(R, R.T))
print("lower-right block of R is -(G + C):", np.allclose(R[n:, n:], -(system.G(speed) + system.C(speed))))

# %% [markdown]
# ## 2. Right and left eigenproblems — Eq. (27)
#
# $$R\,\Phi_j = \lambda_j S\,\Phi_j,\qquad R^T\tilde\Phi_j = \lambda_j S^T\tilde\Phi_j \tag{27}$$
#
# *Meaning:* the right eigenvectors are the free-vibration modes; the left ones are the modes of the
# adjoint system and are what projects a force onto a mode (lesson 09). The eigenvalues are shared and
# come in complex-conjugate pairs; ritzedu reports one per pair, with $\mathrm{Im}\,\lambda \ge 0$,
# sorted by whirl frequency.

# %%
result = rz.modal(system, speed=speed, form="paper")
result          # a table: frequency, log decrement, damping ratio, whirl sense

# %%
lam = result.eigenvalues[0]
phi = result.vectors[:, 0]            # right eigenvector, state [q; q_t], shape (80,)
phi_left = result.left_vectors[:, 0]  # left eigenvector
print("lambda_1 =", lam)
scale = np.abs(R).max() * np.abs(phi).max()
print("right residual |R phi - lambda S phi| / (|R| |phi|) =", np.abs(R @ phi - lam * S @ phi).max() / scale)
scale_left = np.abs(R).max() * np.abs(phi_left).max()
print("left residual  |R^T phiL - lambda S^T phiL| / (|R| |phiL|) =",
      np.abs(R.T @ phi_left - lam * S.T @ phi_left).max() / scale_left)
print("lower half of phi is lambda times the upper half:", np.allclose(phi[n:], lam * phi[:n]))

# %% [markdown]
# An independent check: scipy's generalized eigensolver applied to $(R, S)$ directly must give the same
# spectrum.

# %%
direct = scipy.linalg.eigvals(R, S)
direct = direct[direct.imag > 1e-9]
direct = direct[np.argsort(direct.imag)][:6]          # lowest six whirl frequencies
print("scipy (R, S):  ", np.round(direct, 6))
print("ritzedu.modal: ", np.round(result.eigenvalues[:6], 6))
print("largest difference:", np.abs(direct - result.eigenvalues[:6]).max())

# %% [markdown]
# ## 3. Bi-orthogonality — Eq. (28)
#
# $$\tilde\Phi_j^T S\,\Phi_n = \delta_{jn},\qquad \tilde\Phi_j^T R\,\Phi_n = \lambda_j\,\delta_{jn} \tag{28}$$
#
# *Meaning:* right and left modes are orthogonal *to each other* (not among themselves) through $S$ and
# $R$; with this normalisation a forced response decouples mode by mode (lesson 09).

# %%
PL, P = result.all_left_vectors, result.all_vectors          # all 80 of each
print("max |PhiL^T S Phi - I|      =", np.abs(PL.T @ S @ P - np.eye(2 * n)).max())
print("max |PhiL^T R Phi - Lambda| =", np.abs(PL.T @ R @ P - np.diag(result.all_eigenvalues)).max())
print("ritzedu's own residual      =", result.biorthogonality_residual())

# %% [markdown]
# ## 4. Whirl frequency and logarithmic decrement — Eq. (29)
#
# $$\delta_j = \frac{-2\pi\,\mathrm{Re}(\lambda_j)}{|\mathrm{Im}(\lambda_j)|} \tag{29}$$
#
# *Meaning:* $\mathrm{Im}\,\lambda$ is the whirl frequency (units of $1/\tau$); $\delta$ is the log of
# the ratio of successive peaks of a free vibration. A negative $\delta$ — a positive real part — is an
# instability (flutter or divergence). The damping ratio is $\zeta = -\mathrm{Re}\,\lambda/|\lambda|$.

# %%
by_hand = -2 * np.pi * result.eigenvalues.real / np.abs(result.eigenvalues.imag)
print("Eq. (29) by hand:", np.round(by_hand[:6], 5))
print("result:          ", np.round(result.log_decrements[:6], 5))
print("whirl:           ", list(result.whirl[:6]))
print("stable:", result.stable)

# %% [markdown]
# **Try changing** `speed` (0, 4, 30) and watch the first two modes: which whirl frequency rises with
# speed and which falls? Then set the bearing damping to zero,
# `rotor.with_bearing(0, cyy=0, czz=0).with_bearing(1, cyy=0, czz=0)`, and look at the real parts.

# %% [markdown]
# ## 5. Exercises

# %% [markdown]
# **Exercise 1.** Write `damping_ratio(eigenvalue)`: $\zeta = -\mathrm{Re}\lambda/|\lambda|$. Apply it to mode 3,
# `result.eigenvalues[2]`. The check also feeds it eigenvalues of its own.

# %% tags=["exercise-starter"]
def damping_ratio(eigenvalue):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson04
lesson04.ex1(damping_ratio)

# %% tags=["exercise-solution"]
def damping_ratio(eigenvalue):
    return -eigenvalue.real / abs(eigenvalue)

print(damping_ratio(result.eigenvalues[2]))

# %% [markdown]
# **Exercise 2.** Check Eq. (28) by hand: write `s_products(left, right, S)`, the matrix of all products
# $\tilde\Phi_j^T S\,\Phi_k$ for the columns of `left` and `right`, and look at
# `s_products(result.left_vectors, result.vectors, S)`. The check also uses vectors and a matrix of its own.

# %% tags=["exercise-starter"]
def s_products(left, right, S):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson04.ex2(s_products)

# %% tags=["exercise-solution"]
def s_products(left, right, S):
    return left.T @ S @ right

P = s_products(result.left_vectors, result.vectors, S)
print("diagonal:", np.round(P.diagonal()[:3], 10), " largest off-diagonal:", np.abs(P - np.diag(P.diagonal())).max())

# %% [markdown]
# **Exercise 3.** Without damping the system is conservative (gyroscopic forces do no work), so every
# eigenvalue is purely imaginary. Write `undamped(rotor)`, a copy of a rotor with $c_{yy} = c_{zz} = 0$ on every
# bearing (`rotor.with_bearing(i, ...)`), and `max_real_part(rotor, speed)`: assemble with `"free-free-eb"`,
# $N = 10$, run `rz.modal` and return the largest $|\mathrm{Re}\,\lambda| / |\lambda|$ over all modes
# (`.all_eigenvalues`). Compare `max_real_part(rotor, 20.0)` with `max_real_part(undamped(rotor), 20.0)`.

# %% tags=["exercise-starter"]
def undamped(rotor):
    return ...  # your code here

def max_real_part(rotor, speed):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson04.ex3(undamped, max_real_part)

# %% tags=["exercise-solution"]
def undamped(rotor):
    for i in range(len(rotor.bearings)):
        rotor = rotor.with_bearing(i, cyy=0.0, czz=0.0)
    return rotor

def max_real_part(rotor, speed):
    ev = rz.modal(rz.assemble(rotor, "free-free-eb", 10), speed=speed).all_eigenvalues
    return np.max(np.abs(ev.real) / np.abs(ev))

print(max_real_part(rotor, 20.0), max_real_part(undamped(rotor), 20.0))

# %% [markdown]
# **Why?** $G = \Omega G_1$ couples the two planes and changes every whirl frequency with speed. Why can it
# not give an eigenvalue a real part (neither damp nor excite a mode) when $C = 0$ and $K$ is symmetric?

# %% [markdown] tags=["written-answer"]
# The gyroscopic force $-G\dot q$ does no work: $\dot q^T G \dot q = 0$ because $G$ is skew-symmetric, so the
# energy $\frac12\dot q^T M\dot q + \frac12 q^T K q$ is conserved. A mode $q = \hat q e^{\lambda t}$ with
# $\mathrm{Re}\,\lambda \ne 0$ would make that energy grow or decay exponentially, so every eigenvalue is
# imaginary. (With cross-coupled bearings $K$ is not symmetric, its skew part does work, and a real part
# appears without any damping: lesson 06.)

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 4, Eqs. 23–29.
# * theory: [state_space](../docs/theory/state_space.md); `help(ritzedu.analysis.eigen)` for the normalisation ritzedu uses.
# * Next: [lesson 05](05_critical_speeds_and_campbell.ipynb) follows the eigenvalues over speed — the Campbell diagram and the critical speeds.
