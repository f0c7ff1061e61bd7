# %% [markdown]
# # Lesson 03 — Assembling the matrices (Eqs. 8–22)
#
# **What this lesson covers.** Substituting the Ritz series (Eq. (7)) into the energies and the virtual
# work turns them into quadratic forms whose coefficients are the inertia, stiffness, damping and
# gyroscopic matrices. You will assemble the paper's rotor with `ritzedu.assemble`, print and inspect
# every block, and check the structure the physics demands: $M$ symmetric positive definite, $K$
# symmetric unless the bearings are cross-coupled, $G$ skew-symmetric.

# %%
import numpy as np
import matplotlib.pyplot as plt
import ritzedu as rz

np.set_printoptions(precision=4, suppress=True, linewidth=110)
rotor = rz.load("lee2002")
system = rz.assemble(rotor, "free-free-eb", 10)      # N = 10 functions per field, as in the paper
sl = system.slices                                    # where each field's coordinates sit in q
print(system)
print({name: (s.start, s.stop) for name, s in sl.items()})

# %% [markdown]
# ## 1. Kinetic energy and inertia — Eqs. (8)–(11), (18)
#
# $$\begin{aligned}
# T^{(\mathrm{disp})} &= \frac12\sum_{j,n}\Big[M^{(v)}_{jn}\dot q^{(v)}_j\dot q^{(v)}_n + M^{(w)}_{jn}\dot q^{(w)}_j\dot q^{(w)}_n\Big],\\
# T^{(\mathrm{rot})} &= \frac12\sum_{j,n}\Big[M^{(\alpha)}_{jn}\dot q^{(\alpha)}_j\dot q^{(\alpha)}_n + M^{(\beta)}_{jn}\dot q^{(\beta)}_j\dot q^{(\beta)}_n\Big]
#   - \Omega\sum_{j,n}\bar B_{jn}\,\dot q^{(\alpha)}_j q^{(\beta)}_n
# \end{aligned} \tag{8}$$
#
# $$M^{(v)}_{jn} = M^{(w)}_{jn} = \int_0^1\psi_j\psi_n\,dx + \sum_d \mu_d\,\psi_j(x_d)\psi_n(x_d) \tag{9}$$
#
# $$M^{(\alpha)}_{jn} = M^{(\beta)}_{jn} = \frac{r^2}{4}\int_0^1\phi_j\phi_n\,dx + \sum_d \mu_d r_{T,d}^2\,\phi_j(x_d)\phi_n(x_d) \tag{10}$$
#
# $$\bar B_{jn} = \frac{r^2}{2}\int_0^1\phi_j\phi_n\,dx + \sum_d \mu_d r_{L,d}^2\,\phi_j(x_d)\phi_n(x_d) \tag{11}$$
#
# and $M = \mathrm{diag}(M^{(v)}, M^{(\alpha)}, M^{(w)}, M^{(\beta)})$ (Eq. (18)) in the order of Eq. (17).
# *Meaning:* shaft and disk translational inertia, rotary inertia, and the polar inertia that the spin
# turns into gyroscopic coupling. (The sign of the gyroscopic term: theory: [energies](../docs/theory/energies.md); see lessons 01 and 13.)
# Because the basis is orthonormal, the shaft part of $M^{(v)}$ is the identity and the disk adds a
# rank-one term:

# %%
M_v = system.M[sl["v"], sl["v"]]
print("M_v (first 5 x 5):\n", M_v[:5, :5])
disk = rotor.disks[0]
psi_d = system.bases["v"].values(np.array([disk.x]))[0]          # psi_j(x_d), shape (10,)
print("max |M_v - (I + mu_d psi psi^T)| =", np.abs(M_v - (np.eye(10) + disk.mass_ratio * np.outer(psi_d, psi_d))).max())
print("M symmetric:", np.allclose(system.M, system.M.T), " smallest eigenvalue:", np.linalg.eigvalsh(system.M).min())

# %% [markdown]
# ## 2. Strain energy and shaft stiffness — Eqs. (12), (13)
#
# $$\begin{aligned}
# V = \frac12\sum_{j,n}\Big[&K^{(vv)}_{jn} q^{(v)}_j q^{(v)}_n + K^{(\alpha\alpha)}_{jn} q^{(\alpha)}_j q^{(\alpha)}_n + 2K^{(v\alpha)}_{jn} q^{(v)}_j q^{(\alpha)}_n\\
#   &+ K^{(ww)}_{jn} q^{(w)}_j q^{(w)}_n + K^{(\beta\beta)}_{jn} q^{(\beta)}_j q^{(\beta)}_n + 2K^{(w\beta)}_{jn} q^{(w)}_j q^{(\beta)}_n\Big]
# \end{aligned} \tag{12}$$
#
# $$\begin{aligned}
# K^{(vv)}_{jn} = K^{(ww)}_{jn} &= \kappa'\int_0^1\psi_j'\psi_n'\,dx,\\
# K^{(\alpha\alpha)}_{jn} = K^{(\beta\beta)}_{jn} &= \int_0^1\big[\phi_j'\phi_n' + \kappa'\phi_j\phi_n\big]dx,\\
# K^{(v\alpha)}_{jn} = -K^{(w\beta)}_{jn} &= -\kappa'\int_0^1\psi_j'\phi_n\,dx
# \end{aligned} \tag{13}$$
#
# *Meaning:* shear stiffness of the displacements, bending plus shear stiffness of the rotations, and the
# shear coupling between them, whose sign flips between the planes because the shear strains are
# $v' - \alpha$ and $w' + \beta$ (Eq. (4)).

# %%
K = system.K_shaft
print("K_vv (first 4 x 4):\n", K[sl["v"], sl["v"]][:4, :4])
print("K_v_alpha (first 4 x 4):\n", K[sl["v"], sl["alpha"]][:4, :4])
print("K_v_alpha = -K_w_beta:", np.allclose(K[sl["v"], sl["alpha"]], -K[sl["w"], sl["beta"]]))
print("K_shaft symmetric:", np.allclose(K, K.T))

# %% [markdown]
# ## 3. Bearings: virtual work and generalized forces — Eqs. (14), (15)
#
# $$\begin{aligned}
# \delta W = \sum_n\Big[&Q^{(v)}_n - \sum_j\big(\hat K^{(vv)}_{jn}q^{(v)}_j + \hat K^{(vw)}_{jn}q^{(w)}_j + \hat C^{(vv)}_{jn}\dot q^{(v)}_j + \hat C^{(vw)}_{jn}\dot q^{(w)}_j\big)\Big]\delta q^{(v)}_n\\
#   + \sum_n\Big[&Q^{(w)}_n - \sum_j\big(\hat K^{(ww)}_{jn}q^{(w)}_j + \hat K^{(wv)}_{jn}q^{(v)}_j + \hat C^{(ww)}_{jn}\dot q^{(w)}_j + \hat C^{(wv)}_{jn}\dot q^{(v)}_j\big)\Big]\delta q^{(w)}_n
# \end{aligned} \tag{14}$$
#
# $$\hat K^{(vv)}_{jn} = \sum_b k_{yy,b}\,\psi_j(x_b)\psi_n(x_b),\qquad \hat K^{(vw)}_{jn} = \sum_b k_{yz,b}\,\psi_j(x_b)\psi_n(x_b),\ \dots \tag{15}$$
#
# *Meaning:* each bearing acts only through the displacement functions at its station; the
# coefficients go straight into the $v$ and $w$ rows (row = equation, column = coordinate). ritzedu keeps
# them apart from the shaft: `system.K(speed)` $=$ `K_shaft` $+\ \hat K$ and `system.C(speed)` likewise.

# %%
K_hat = system.K(0.0) - system.K_shaft
C_hat = system.C(0.0) - system.C_shaft
for name in ("v", "alpha", "w", "beta"):
    print(f"bearing stiffness in the {name:5s} rows: max |entry| = {np.abs(K_hat[sl[name]]).max():.4g}")
print("C_hat_vv (first 3 x 3):\n", C_hat[sl["v"], sl["v"]][:3, :3])

# %% [markdown]
# ## 4. Equations of motion and the full matrices — Eqs. (16)–(22)
#
# $$M\ddot q + (C + G)\dot q + K q = Q \tag{16}$$
#
# with $q = [q^{(v)}; q^{(\alpha)}; q^{(w)}; q^{(\beta)}]$ (Eq. (17)), $M$ block diagonal (Eq. (18)) and
#
# $$G = \Omega G_1,\quad G_1 = \begin{bmatrix}0&0&0&0\\0&0&0&-\bar B\\0&0&0&0\\0&\bar B^T&0&0\end{bmatrix} \tag{19}$$
#
# $$K = \begin{bmatrix}K^{(vv)}+\hat K^{(vv)} & K^{(v\alpha)} & \hat K^{(vw)} & 0\\ K^{(v\alpha)T} & K^{(\alpha\alpha)} & 0 & 0\\
#   \hat K^{(wv)} & 0 & K^{(ww)}+\hat K^{(ww)} & K^{(w\beta)}\\ 0 & 0 & K^{(w\beta)T} & K^{(\beta\beta)}\end{bmatrix} \tag{20}$$
#
# $C$ has the layout of the bearing part of $K$, from the $c_{ij}$ (Eq. (21)), plus any shaft dissipation,
# and the generalized force has no rotation entries, $Q = [Q^{(v)}; 0; Q^{(w)}; 0]$ (Eq. (22)).
# *Meaning:* $G$ is skew-symmetric and proportional to the spin — it does no work, it only turns
# motion in one plane into motion in the other.

# %%
M, C, G, Kfull = system.matrices(speed=10.0)
print("G = 10 G1:", np.allclose(G, 10.0 * system.G1), "  G1 skew-symmetric:", np.allclose(system.G1, -system.G1.T))
fig, axes = plt.subplots(1, 4, figsize=(12, 3.6))
blocks = {"v": "$v$", "alpha": r"$\alpha$", "w": "$w$", "beta": r"$\beta$"}
centres = [(s.start + s.stop - 1) / 2 for s in sl.values()]
for ax, (name, A) in zip(axes, [("M", M), ("K", Kfull), ("C", C), ("G1", system.G1)]):
    ax.spy(A, precision=1e-12, markersize=2)
    ax.set_title(name)
    for s in sl.values():
        ax.axhline(s.start - 0.5, color="gray", lw=0.5); ax.axvline(s.start - 0.5, color="gray", lw=0.5)
    # label the field blocks: rows are equations, columns coordinates, in the order of Eq. (17)
    ax.set_xticks(centres, list(blocks.values())); ax.set_yticks(centres, list(blocks.values()))
    ax.tick_params(length=0, labeltop=False, labelbottom=True)
fig.suptitle("nonzero entries by field block (rows: equations, columns: coordinates)", fontsize="medium")
plt.show()

# %% [markdown]
# ### Using Eq. (16) statically: the deflection under a tip load
#
# A static load $P$ in $Y$ at the disk gives $Q^{(v)}_n = P\,\psi_n(x_d)$ (Eq. (22)) and $K q = Q$. The
# deflected shape comes back through the Ritz series (Eq. (7)).

# %%
P = 1.0
Q = np.zeros(system.n)
Q[sl["v"]] = P * psi_d
q = np.linalg.solve(system.K(0.0), Q)
x = np.linspace(0, 1, 201)
v = system.bases["v"].values(x) @ q[sl["v"]]
plt.figure(figsize=(6, 3)); plt.plot(x, v); plt.xlabel("x"); plt.ylabel("v"); plt.grid(alpha=0.3)
plt.title("static deflection under a unit tip load"); plt.show()
print("tip deflection v(1) =", v[-1])

# %% [markdown]
# **Try changing** the bearing to a cross-coupled one —
# `rotor.with_bearing(0, kyz=100.0, kzy=-100.0)` — re-assemble, and check `np.allclose(K, K.T)`.
# Which blocks of $K - K^T$ are non-zero? Then try `terms=4` and watch the tip deflection change.

# %% [markdown]
# ## 5. Exercises

# %% [markdown]
# **Exercise 1.** Write `gyro_bar(system)`: $\bar B$ from Eq. (11) built by hand — shaft part
# $\frac{r^2}{2} I$ (the basis is orthonormal) plus the disk term $\mu_d r_L^2\, \phi(x_d)\phi(x_d)^T$ — from
# `system.rotor` and `system.bases["alpha"]`. Compare it with the $\alpha$-row/$\beta$-column block of
# `system.G1` (it should be $-\bar B$) and with the $\beta$/$\alpha$ block ($+\bar B^T$, Eq. (19)). The check
# runs your function on a second rotor too.

# %% tags=["exercise-starter"]
def gyro_bar(system):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson03
lesson03.ex1(gyro_bar)

# %% tags=["exercise-solution"]
def gyro_bar(system):
    rotor = system.rotor
    B = 0.5 * rotor.shaft.radius**2 * np.eye(system.sizes["alpha"])
    for d in rotor.disks:
        phi_d = system.bases["alpha"].values(np.array([d.x]))[0]
        B = B + d.mass_ratio * d.polar_gyration**2 * np.outer(phi_d, phi_d)
    return B

print(np.allclose(system.G1[sl["alpha"], sl["beta"]], -gyro_bar(system)))

# %% [markdown]
# **Exercise 2.** Write `bearing_ww(system)`: $\hat K^{(ww)}$ from Eq. (15) — the sum over the bearings of
# $k_{zz,b}\,\psi(x_b)\psi(x_b)^T$ — from `system.rotor.bearings` and `system.bases["w"]` (shape (10, 10) for
# the lesson's system). The check compares it with the bearing part of $K$ on two rotors.

# %% tags=["exercise-starter"]
def bearing_ww(system):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson03.ex2(bearing_ww)

# %% tags=["exercise-solution"]
def bearing_ww(system):
    total = 0.0
    for b in system.rotor.bearings:
        psi_b = system.bases["w"].values(np.array([b.x]))[0]
        total = total + b.params["kzz"] * np.outer(psi_b, psi_b)
    return total

# %% [markdown]
# **Exercise 3.** A free shaft has rigid-body motions that cost no strain energy: in each plane a translation
# and a rotation with $v' = \alpha$ constant. Write `count_zero(A)`: the number of (numerically) zero
# eigenvalues of a symmetric matrix `A` (threshold $10^{-8}$ times the largest magnitude). How many has
# `system.K_shaft`, how many `system.K(0.0)`? The check also hands your function matrices of its own.

# %% tags=["exercise-starter"]
def count_zero(A):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson03.ex3(count_zero)

# %% tags=["exercise-solution"]
def count_zero(A):
    e = np.abs(np.linalg.eigvalsh(A))
    return int(np.sum(e < 1e-8 * e.max()))

print(count_zero(system.K_shaft), count_zero(system.K(0.0)))

# %% [markdown]
# **Why?** Why does `K_shaft` have exactly four zero eigenvalues, and why does adding the bearings remove all
# of them? Answer in two or three sentences.

# %% [markdown] tags=["written-answer"]
# A zero eigenvalue of the shaft stiffness is a motion with no strain energy: by Eq. (4) it needs
# $\alpha' = 0$ and $v' = \alpha$ (and likewise $\beta' = 0$, $w' = -\beta$), so $\alpha$ is constant and $v$
# linear, a rigid translation plus a rigid rotation in each plane: two per plane, four in all, and both lie
# in the span of any basis that contains 1 and $x$. The bearings add $\sum_b k\,\psi(x_b)\psi(x_b)^T$:
# two bearings at different stations resist both the translation and the rotation in each plane, so no
# rigid motion is left free and $K(0)$ is positive definite.

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 3, Eqs. 8–22.
# * theory: [matrices](../docs/theory/matrices.md) (block layout, row = equation, column = coordinate); `help(ritzedu.assembly.integrands)`
#   lists the physics integrands with their equation numbers.
# * Next: [lesson 04](04_state_space_and_eigenproblems.ipynb) puts Eq. (16) into state-space form and solves the two eigenproblems.
