# %% [markdown]
# # Lesson 01 — Kinematics and energies (Eqs. 1–6)
#
# **What this lesson covers.** The variables that describe a spinning Timoshenko shaft with rigid disks
# on flexible bearings, how everything is made dimensionless, and the three ingredients from which the
# whole Ritz model follows: the kinetic energy (Eqs. (1)–(3)), the strain energy (Eq. (4), with the shear
# parameter of Eq. (5)) and the virtual work of the bearing forces (Eq. (6)).
#
# You will load the paper's rotor (Zirkelback & Ginsberg 2002, Fig. 2), look at its dimensionless
# parameters, and evaluate energies of simple motions with ritzedu's matrices, checking them against the
# integrals done by hand.

# %% [markdown]
# ## 1. Variables and scaling
#
# * The shaft of length $L$ lies along the fixed axis $X$; $x = X/L \in [0, 1]$.
# * $v(x,t)$ and $w(x,t)$ are the transverse displacements along $Y$ and $Z$ (scaled by $L$);
#   $\alpha$ (about $Z$) and $\beta$ (about $Y$) are the cross-section rotations.
#   The shear strains are $v' - \alpha$ and $w' + \beta$, with $' = \partial/\partial x$.
# * Time is scaled by $\tau = \sqrt{\rho A L^4 / (E I)}$ and energies by $EI/L$.
#   The shaft spins at the constant dimensionless rate $\Omega$ about $+X$.
# * *Forward whirl* turns from $+Y$ towards $+Z$, the same sense as the spin.
#
# Everything in ritzedu is dimensionless unless a result says otherwise.

# %%
import numpy as np
import ritzedu as rz

rotor = rz.load("lee2002")      # the paper's Fig. 2 rotor, shipped with ritzedu
print(rz.dumps(rotor))          # the same model as a TOML file

# %%
disk = rotor.disks[0]
print("shaft:", rotor.shaft)
print("disk at x =", disk.x, "mass ratio mu_d =", disk.mass_ratio,
      "r_L =", disk.polar_gyration, "r_T =", disk.transverse_gyration)
print("time scale tau =", rotor.scales.tau, "s;  Omega = 1 is", rotor.scales.rpm(1.0), "rpm")

# %% [markdown]
# ## 2. Kinetic energy — Eqs. (1), (2), (3)
#
# **Eq. (1)**, the shaft, less the constant spin terms:
#
# $$T_\text{shaft} = \frac12 \int_0^1 \Big[ \dot v^2 + \dot w^2 + \frac{r^2}{4}\big(\dot\alpha^2 + \dot\beta^2\big)
#   - r^2\,\Omega\,\dot\alpha\,\beta \Big]\,dx \tag{1}$$
#
# **Eq. (2)**: the system's kinetic energy is the shaft's plus each disk's,
#
# $$T = T_\text{shaft} + \sum_d T_d \tag{2}$$
#
# **Eq. (3)**, disk $d$ at $x_d$ with mass ratio $\mu_d = m_d/(\rho A L)$ and radii of gyration $r_T$, $r_L$:
#
# $$T_d = \frac12 \mu_d \Big[ \dot v^2 + \dot w^2 + r_T^2\big(\dot\alpha^2 + \dot\beta^2\big)
#   - 2 r_L^2\,\Omega\,\dot\alpha\,\beta \Big]_{x = x_d} \tag{3}$$
#
# *Meaning:* translational inertia, rotary (Rayleigh) inertia, and the gyroscopic term that couples the
# two rotations in proportion to the spin. **Sign convention** (theory: [energies](../docs/theory/energies.md),
# [paper_slips](../docs/theory/paper_slips.md)): the printed paper writes this term with a **plus** sign in Eqs. (1) and
# (3), and keeps that sign in the Ritz form of the kinetic energy, Eq. (8) — those three agree with each
# other, so this is not a garbled print. But Lagrange's equations applied to them give a gyroscopic
# matrix of the opposite sign to the paper's own Eq. (19): the printed Eqs. (1), (3), (8) are
# inconsistent with Eq. (19). Which is right follows from Eq. (4): its shear strains $v' - \alpha$ and
# $w' + \beta$ make $\alpha$ a rotation about $+Z$ ($\alpha \approx v'$) and $\beta$ one about $+Y$
# ($\beta \approx -w'$). A section turned by $\alpha$ about $Z$ and $\beta$ about $Y$ spins about its own
# axis at $\Omega - \dot\alpha\beta$ to second order (turning in the other order gives
# $\Omega + \alpha\dot\beta$, which differs by the time derivative of $\alpha\beta$ and so gives the same
# equations of motion), and its polar inertia $r^2/2$ per unit length turns
# $\frac12\frac{r^2}{2}(\Omega - \dot\alpha\beta)^2$ into the $-r^2\Omega\dot\alpha\beta/2$ above. That sign
# reproduces Eq. (19) and makes the forward whirl of a disk mode *stiffen* with speed; ritzedu follows
# it. Lesson 13 derives Eq. (16) from these energies and shows both signs side by side.

# %% [markdown]
# ### Energies of simple motions with ritzedu's matrices
#
# A Ritz model (lesson 02) writes each field as a sum of basis functions times coordinates $q$, so the
# energies become quadratic forms: $T = \frac12 \dot q^T M \dot q + \dots$ and $V = \frac12 q^T K q$.
# Here we only *use* that: we assemble the rotor with orthonormal Legendre polynomials, project a chosen
# motion onto them, and evaluate the energy with the package's matrices.

# %%
system = rz.assemble(rotor, "legendre", 6)   # 6 polynomials per field, q = [q_v; q_alpha; q_w; q_beta]
x, wq = system.nodes, system.weights          # the quadrature rule ritzedu integrates with
slices = system.slices

def coordinates(system, **fields):
    # Ritz coordinates q of given fields f(x) (orthonormal basis: q_j = integral of f psi_j)
    x, wq = system.nodes, system.weights
    q = np.zeros(system.n)
    for name, f in fields.items():
        q[system.slices[name]] = system.bases[name].values(x).T @ (wq * f(x))
    return q

# a unit-velocity rigid translation in Y: v_t = 1 everywhere
qdot = coordinates(system, v=lambda s: np.ones_like(s))
print("T = 1/2 qdot^T M qdot =", 0.5 * qdot @ system.M @ qdot)
print("by hand from Eqs. (1)-(3): 1/2 (1 + mu_d) =", 0.5 * (1 + disk.mass_ratio))

# %% [markdown]
# ## 3. Strain energy — Eqs. (4) and (5)
#
# $$V = \frac12 \int_0^1 \Big[ \alpha'^2 + \beta'^2 + \kappa' \big( (v' - \alpha)^2 + (w' + \beta)^2 \big) \Big] dx \tag{4}$$
#
# *Meaning:* bending energy in the curvature of the rotations plus shear energy in the difference between
# the slope of the centreline and the rotation of the section. The shear parameter is
#
# $$\kappa' = \frac{\kappa G A L^2}{E I} = \frac{2\kappa}{(1+\nu)\,r^2} \tag{5}$$
#
# — large for a slender shaft, so shear strain is then expensive and $v' \approx \alpha$ (Euler–Bernoulli).
# The paper gives $\kappa'$ but no $r$: ritzedu's example uses $\kappa = 10/9$, $\nu = 0.3$ and Eq. (5).

# %%
kappa, nu, r = 10 / 9, 0.3, rotor.shaft.radius
from_r = 2 * kappa / ((1 + nu) * r**2)
print(f"Eq. (5) with the file's r = {r}: kappa' = {from_r:.2f};  model file: kappa' = {rotor.shaft.kappa_prime}")

# %% [markdown]
# The two differ because the paper gives $\kappa' = 2738$ and the model file keeps that value, while $r$
# is derived from it by Eq. (5) and stored rounded to four significant digits. Solving Eq. (5) for $r$
# without rounding recovers the paper's value; the rounding moves $\kappa'$ by a few parts in ten
# thousand. In the model $\kappa'$ sets the shear stiffness and $r$ only the rotary and polar inertia
# ($r^2/4$, $r^2/2$ in Eq. (1)), so the rounding is harmless:

# %%
r_exact = np.sqrt(2 * kappa / ((1 + nu) * rotor.shaft.kappa_prime))
print(f"r from Eq. (5) and kappa' = 2738: {r_exact:.7f}, rounded to 4 digits: {r_exact:.4g}")
print(f"kappa' from the rounded r is off by {abs(from_r / rotor.shaft.kappa_prime - 1):.2%}")

# %%
# pure bending without shear: alpha = x - 1/2 and v = (x - 1/2)^2 / 2, so v' = alpha and alpha' = 1
q = coordinates(system, v=lambda s: 0.5 * (s - 0.5) ** 2, alpha=lambda s: s - 0.5)
print("V = 1/2 q^T K_shaft q =", 0.5 * q @ system.K_shaft @ q, "  by hand from Eq. (4): 1/2")

# %% [markdown]
# **Try changing** the bending field to $\alpha = (x - 1/2)^2$, $v = (x-1/2)^3/3$ (still no shear) and
# predict $V$ first: $\frac12\int_0^1 4(x-\frac12)^2 dx = 1/6$.

# %% [markdown]
# **Why?** A slender shaft has a large $\kappa'$. Why does that make the shear term of Eq. (4) force
# $v' \approx \alpha$, and what does the model become in the limit $\kappa' \to \infty$?

# %% [markdown] tags=["written-answer"]
# The shear term costs $\frac12\kappa'\int (v' - \alpha)^2 dx$: with $\kappa'$ in the thousands any shear
# strain stores far more energy than bending with the same rotations, so the motions of low energy (the
# low modes) keep $v' - \alpha$ and $w' + \beta$ small. As $\kappa' \to \infty$ the shear strain must vanish,
# the rotations become the slopes ($\alpha = v'$, $\beta = -w'$), and the Timoshenko model reduces to an
# Euler-Bernoulli beam with rotary inertia (a Rayleigh beam).

# %% [markdown]
# ## 4. Bearing virtual work — Eq. (6)
#
# $$\delta W_b = -\big[k_{yy} v + k_{yz} w + c_{yy}\dot v + c_{yz}\dot w\big]\,\delta v
#                -\big[k_{zz} w + k_{zy} v + c_{zz}\dot w + c_{zy}\dot v\big]\,\delta w \quad \text{at } x = x_b \tag{6}$$
#
# *Meaning:* the bearing pushes back on the shaft with a force linear in the displacement and velocity at
# $x_b$; the coefficients (stiffness scaled by $EI/L^3$, damping by $\tau EI/L^3$) need not be
# symmetric, which is how fluid-film cross-coupling enters. A bearing *model* returns the matrices
# $K = [[k_{yy}, k_{yz}], [k_{zy}, k_{zz}]]$ and $C$ likewise (row = force direction, column = motion).

# %%
bearing = rotor.bearings[0]
K_b, C_b = bearing.model_instance().coefficients(0.0)   # dimensionless, at spin speed 0
print("K =\n", K_b, "\nC =\n", C_b)
motion, velocity = np.array([0.01, 0.0]), np.array([0.0, 0.02])   # (v, w) and (v_t, w_t) at x_b
print("force on the shaft (F_y, F_z) =", -(K_b @ motion + C_b @ velocity))

# %% [markdown]
# **Try changing** the bearing to a cross-coupled one,
# `rz.Bearing(0.0, "linear", {"kyy": 400, "kzz": 400, "kyz": 50, "kzy": -50})`, and see how a $w$
# displacement now produces a $y$ force. `ritzedu bearings` on the command line lists every model and its
# parameters.

# %% [markdown]
# ## 5. Exercises

# %% [markdown]
# **Exercise 1.** A rigid translation in $Z$ with unit velocity ($\dot w = 1$ everywhere). Write a function
# `kinetic_energy_z(system)` that projects this motion with `coordinates(system, ...)` and returns its
# kinetic energy $\frac12 \dot q^T M \dot q$. The check runs it on the lesson's rotor *and* on a second
# rotor with another disk, and compares with Eqs. (1)-(3) by hand.

# %% tags=["exercise-starter"]
def kinetic_energy_z(system):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson01
lesson01.ex1(kinetic_energy_z)

# %% tags=["exercise-solution"]
def kinetic_energy_z(system):
    qdot_z = coordinates(system, w=lambda s: np.ones_like(s))
    return 0.5 * qdot_z @ system.M @ qdot_z

# %% [markdown]
# **Exercise 2.** A pure shear field: $v = x$, $\alpha = 0$ (so $v' - \alpha = 1$). Write `shear_energy(system)`
# returning its strain energy $\frac12 q^T K_\text{shaft} q$. What does Eq. (4) predict? (The check uses a
# second shaft with another $\kappa'$.)

# %% tags=["exercise-starter"]
def shear_energy(system):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson01.ex2(shear_energy)

# %% tags=["exercise-solution"]
def shear_energy(system):
    q_shear = coordinates(system, v=lambda s: s)
    return 0.5 * q_shear @ system.K_shaft @ q_shear

# %% [markdown]
# **Exercise 3.** Write `bearing_force(bearing, w)`: the force $(F_y, F_z)$ on the shaft (Eq. (6)) from an
# `rz.Bearing` without damping when the shaft is displaced by $w$ only (take the coefficients from
# `bearing.model_instance().coefficients(0.0)`). Try it on `rz.Bearing(0.0, "linear", {"kyy": 400, "kzz": 600,
# "kyz": 50, "kzy": -50})` with $w = 0.01$; the check also uses a bearing of its own.

# %% tags=["exercise-starter"]
def bearing_force(bearing, w):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson01.ex3(bearing_force)

# %% tags=["exercise-solution"]
def bearing_force(bearing, w):
    K, C = bearing.model_instance().coefficients(0.0)
    return -(K @ np.array([0.0, w]))

print(bearing_force(rz.Bearing(0.0, "linear", {"kyy": 400, "kzz": 600, "kyz": 50, "kzy": -50}), 0.01))

# %% [markdown]
# ## References
# * N. L. Zirkelback and J. H. Ginsberg, *Ritz Series Analysis of Rotating Shaft System: Validation,
#   Convergence, Mode Functions, and Unbalance Response*, J. Vib. Acoust. 124 (2002), Section 2, Eqs. 1–6.
# * ritzedu's physics reference, theory: [scaling](../docs/theory/scaling.md) and [energies](../docs/theory/energies.md) (variables, scaling, the sign of the gyroscopic term).
# * Next: [lesson 02](02_ritz_series_and_bases.ipynb), the Ritz series (Eq. 7) and the basis functions.
