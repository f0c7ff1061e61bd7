# %% [markdown]
# # Lesson 13 — From the energies to Eq. (16) by Lagrange's equations
#
# **Where this lesson sits.** After lesson 02 (the Ritz series) and before lesson 03 (the matrices): it
# is the step between them. Lesson 01 wrote down the energies (Eqs. 1–6), lesson 02 the series (Eq. 7);
# lesson 03 *uses* the matrices of Eq. (16). Here we **derive** Eq. (16),
#
# $$M\ddot q + (C + G)\,\dot q + K q = Q \tag{16}$$
#
# symbolically with sympy for $N = 2$ functions per field, and check that every entry equals what
# `rz.assemble` builds numerically — to round-off. Along the way we see which sign of the gyroscopic
# term the paper's Eq. (19) needs (theory: [lagrange](../docs/theory/lagrange.md), [paper_slips](../docs/theory/paper_slips.md)).

# %%
import numpy as np
import sympy as sp
import ritzedu as rz

sp.init_printing()
rotor = rz.load("lee2002")

# %% [markdown]
# ## 1. Lagrange's equations with nonconservative forces
#
# For generalized coordinates $q_j$ with Lagrangian $\mathcal L = T - V$ and generalized forces $Q_j$
# from the virtual work of everything not in $V$ (here: the bearings, Eq. (6), whose cross terms need
# not be symmetric and so have no potential),
#
# $$\frac{d}{dt}\frac{\partial\mathcal L}{\partial\dot q_j} - \frac{\partial\mathcal L}{\partial q_j} = Q_j,
#   \qquad Q_j = \sum_b \Big(F_{y,b}\,\frac{\partial v(x_b)}{\partial q_j} + F_{z,b}\,\frac{\partial w(x_b)}{\partial q_j}\Big).$$
#
# ## 2. The Ritz series with $N = 2$ (Eq. 7)
#
# We take the first two orthonormal shifted Legendre polynomials, $\psi_1 = 1$, $\psi_2 = \sqrt3\,(2x-1)$,
# for both displacements and rotations ($\phi_j = \psi_j$) — exactly what `rz.assemble(rotor, "legendre", 2)`
# uses — so all integrals are of polynomials and sympy does them exactly. The coordinates are ordered
# $q = [q^v; q^\alpha; q^w; q^\beta]$ (Eq. 17).

# %%
t, x = sp.symbols("t x", real=True)
Omega, kp, r, mu, rT, rL, xd = sp.symbols("Omega kappa' r mu_d r_T r_L x_d", real=True)
sigma = sp.Symbol("sigma", real=True)      # the sign of the gyroscopic terms: -1 in ritzedu, see section 5
N = 2
psi = [sp.Integer(1), sp.sqrt(3) * (2 * x - 1)]
phi = psi
FIELDS = ("v", "alpha", "w", "beta")
q = {f: [sp.Function(f"q^{f}_{j + 1}")(t) for j in range(N)] for f in FIELDS}
v, alpha, w, beta = (sum(f_j * q_j for f_j, q_j in zip(psi if f in ("v", "w") else phi, q[f])) for f in FIELDS)
coords = [c for f in FIELDS for c in q[f]]
print(len(coords), "coordinates:", coords)
v

# %% [markdown]
# ## 3. The energies (Eqs. 1, 3, 4) and the bearing forces (Eq. 6)
#
# Kinetic energy of the shaft and of the disk, strain energy of the shaft (lesson 01), with the
# gyroscopic terms written with a sign $\sigma$ so that we can follow both readings:
#
# $$\begin{aligned}T = {}&\tfrac12\!\int_0^1\!\Big[\dot v^2 + \dot w^2 + \tfrac{r^2}{4}(\dot\alpha^2 + \dot\beta^2)
#   + \sigma r^2\Omega\dot\alpha\beta\Big]dx \\
#   &+ \tfrac12\mu_d\Big[\dot v^2 + \dot w^2 + r_T^2(\dot\alpha^2 + \dot\beta^2) + 2\sigma r_L^2\Omega\dot\alpha\beta\Big]_{x_d}\end{aligned}$$
#
# $$V = \tfrac12\int_0^1\Big[\alpha'^2 + \beta'^2 + \kappa'\big((v' - \alpha)^2 + (w' + \beta)^2\big)\Big]dx$$

# %%
dt = lambda e: sp.diff(e, t)
dx = lambda e: sp.diff(e, x)
half = sp.Rational(1, 2)
T_shaft = half * sp.integrate(sp.expand(dt(v)**2 + dt(w)**2 + r**2 / 4 * (dt(alpha)**2 + dt(beta)**2)
                                        + sigma * r**2 * Omega * dt(alpha) * beta), (x, 0, 1))
T_disk = half * mu * (dt(v)**2 + dt(w)**2 + rT**2 * (dt(alpha)**2 + dt(beta)**2)
                      + 2 * sigma * rL**2 * Omega * dt(alpha) * beta).subs(x, xd)
V = half * sp.integrate(sp.expand(dx(alpha)**2 + dx(beta)**2
                                  + kp * ((dx(v) - alpha)**2 + (dx(w) + beta)**2)), (x, 0, 1))
Lagrangian = T_shaft + T_disk - V

# the bearings of Lee's rotor sit at x = 0 and x = 1/2; every coefficient is a symbol, none assumed symmetric
bearings = []
for i, xb in enumerate((sp.Integer(0), sp.Rational(1, 2))):
    k = {ij: sp.Symbol(f"k_{ij},{i + 1}") for ij in ("yy", "yz", "zy", "zz")}
    c = {ij: sp.Symbol(f"c_{ij},{i + 1}") for ij in ("yy", "yz", "zy", "zz")}
    bearings.append((xb, k, c))

def generalized_force(coordinate):
    total = 0
    for xb, k, c in bearings:
        vb, wb = v.subs(x, xb), w.subs(x, xb)
        Fy = -(k["yy"] * vb + k["yz"] * wb + c["yy"] * dt(vb) + c["yz"] * dt(wb))    # Eq. (6)
        Fz = -(k["zy"] * vb + k["zz"] * wb + c["zy"] * dt(vb) + c["zz"] * dt(wb))
        total += Fy * sp.diff(vb, coordinate) + Fz * sp.diff(wb, coordinate)
    return total

# T_shaft is long: show its terms one per row (their sum is T_shaft), so the display fits the page
sp.Matrix(sp.Add.make_args(T_shaft))

# %% [markdown]
# ## 4. Lagrange's equations, and the matrices read off them
#
# Each equation is linear in $\ddot q$, $\dot q$ and $q$, so $M$, $C + G$ and $K$ are its Jacobians with
# respect to them (the test below confirms nothing is left over).

# %%
equations = [sp.expand(dt(sp.diff(Lagrangian, dt(c))) - sp.diff(Lagrangian, c) - generalized_force(c))
             for c in coords]
acc, vel, pos = (sp.symbols(f"{s}0:{4 * N}") for s in ("a", "u", "p"))
E = sp.Matrix(equations)
E = E.subs({sp.diff(c, t, 2): s for c, s in zip(coords, acc)})
E = E.subs({sp.diff(c, t): s for c, s in zip(coords, vel)}).subs(dict(zip(coords, pos)))
M_sym, CG_sym, K_sym = E.jacobian(acc), E.jacobian(vel), E.jacobian(pos)
rest = sp.simplify(E - M_sym * sp.Matrix(acc) - CG_sym * sp.Matrix(vel) - K_sym * sp.Matrix(pos))
print("left over after M a + (C + G) u + K p:", rest.T)
print("M symmetric:", sp.simplify(M_sym - M_sym.T) == sp.zeros(4 * N))

# %% [markdown]
# The blocks are those of lesson 03 (Eqs. 11–21). For instance, the $\alpha$ rows and $\beta$ columns of
# $C + G$ hold $\sigma\,\Omega\,\bar B$ with $\bar B = \frac{r^2}{2} I + \mu_d r_L^2\,\phi(x_d)\phi(x_d)^T$
# (Eq. 11), the $\beta$/$\alpha$ block its negative — $G$ is skew-symmetric:

# %%
sl = {f: slice(i * N, (i + 1) * N) for i, f in enumerate(FIELDS)}
G_ab = sp.simplify(CG_sym[sl["alpha"], sl["beta"]])
G_ba = sp.simplify(CG_sym[sl["beta"], sl["alpha"]])
print("G_ab + G_ba^T = 0:", sp.simplify(G_ab + G_ba.T) == sp.zeros(N))
# the entries one per row (j, k, G_ab[j, k]): a 2 x 2 matrix of long entries would overflow the page
sp.Matrix([[j + 1, k + 1, sp.factor(G_ab[j, k])] for j in range(N) for k in range(N)])

# %% [markdown]
# and the shaft's shear coupling between $v$ and $\alpha$ (Eq. 20's $K_{v\alpha} = -\kappa' I[\psi'\phi]$),
# with the bearings' cross-coupling $k_{yz}$ in the $v$ rows and $w$ columns:

# %%
sp.simplify(K_sym[sl["v"], sl["alpha"]]), sp.simplify(K_sym[sl["v"], sl["w"]])

# %% [markdown]
# ## 5. The symbolic matrices equal the assembled ones
#
# Substitute Lee's rotor (lesson 01) and a spin speed, and compare with `rz.assemble(rotor, "legendre", 2)`.
# With $\sigma = -1$ every entry agrees to round-off:

# %%
system = rz.assemble(rotor, "legendre", 2)
disk = rotor.disks[0]
speed = 3.7
values = {kp: rotor.shaft.kappa_prime, r: rotor.shaft.radius, mu: disk.mass_ratio, rT: disk.transverse_gyration,
          rL: disk.polar_gyration, xd: disk.x, Omega: speed}
for (xb, k, c), b in zip(bearings, rotor.bearings):
    assert float(xb) == b.x
    values.update({k[ij]: b.params["k" + ij] for ij in k})
    values.update({c[ij]: b.params["c" + ij] for ij in c})

def numeric(A, s):
    return np.array(A.subs(values).subs(sigma, s).evalf(), dtype=float)

for name, A, B in (("M", M_sym, system.M), ("K", K_sym, system.K(speed)),
                   ("C + G", CG_sym, system.C(speed) + system.G(speed))):
    diff = np.abs(numeric(A, -1) - B).max() / np.abs(B).max()
    print(f"{name:6s} largest relative difference, symbolic (sigma = -1) vs rz.assemble: {diff:.1e}")
    assert diff < 1e-12
wrong = np.abs(numeric(CG_sym, +1) - (system.C(speed) + system.G(speed))).max()
print(f"with sigma = +1 the gyroscopic blocks differ by {wrong:.3g}: G changes sign")

# %% [markdown]
# ## 6. Which sign? The paper's Eqs. (1), (3) and (8) against its Eq. (19)
#
# The printed paper writes the gyroscopic terms of Eqs. (1) and (3) with a **plus** sign ($\sigma = +1$)
# and carries that sign on into the Ritz form of the kinetic energy, Eq. (8). Those three equations are
# consistent with each other — it is not a garbled print. But Lagrange's equations applied to them give
# $+\Omega\bar B$ in the $\alpha$ rows and $\beta$ columns (section 4 with $\sigma = +1$), whereas the
# paper's own gyroscopic matrix, Eq. (19), has $-\bar B$ there. So Eqs. (1), (3), (8) and Eq. (19) cannot
# all hold for the same $\alpha$, $\beta$. Which one is right follows from the definitions of Eq. (4): the
# shear strains $v' - \alpha$ and $w' + \beta$ make $\alpha$ the rotation about $+Z$ ($\approx v'$) and
# $\beta$ the rotation about $+Y$ ($\approx -w'$). A section so turned spins about its own axis at
# $\Omega - \dot\alpha\beta$ to second order (lesson 01), so $\frac12 I_p(\Omega - \dot\alpha\beta)^2$ holds
# $-I_p\Omega\dot\alpha\beta$: $\sigma = -1$, the sign of Eq. (19). The physical test of record is the whirl:
# for a spinning disk the gyroscopic moment *stiffens* forward whirl. We compute the whirl of the
# $N = 2$ model with both signs:

# %%
# the spin rate of a section turned by alpha about Z, then beta about Y, spinning by phi about its axis
a_, b_, phi_ = (sp.Function(n)(t) for n in ("alpha", "beta", "phi"))
def rot(axis, angle):
    c, s_ = sp.cos(angle), sp.sin(angle)
    return {"x": sp.Matrix([[1, 0, 0], [0, c, -s_], [0, s_, c]]), "y": sp.Matrix([[c, 0, s_], [0, 1, 0], [-s_, 0, c]]),
            "z": sp.Matrix([[c, -s_, 0], [s_, c, 0], [0, 0, 1]])}[axis]
R = rot("z", a_) * rot("y", b_) * rot("x", phi_)
omega_x = sp.simplify((R.T * R.diff(t))[2, 1])                  # body-frame angular velocity about the axis
eps = sp.Symbol("epsilon")
print("spin rate to second order:", sp.series(omega_x.subs({a_: eps * a_, b_: eps * b_}).doit(), eps, 0, 3).removeO().subs(eps, 1))

# %%
def whirls(s, spin):
    """Undamped N = 2 model: (frequency, forward?) pairs at a spin speed, sorted by frequency."""
    vals = {**values, Omega: spin}
    Mn = np.array(M_sym.subs(vals).evalf(), dtype=float)
    Kn = np.array(K_sym.subs(vals).subs({c_: 0 for _, _, cs in bearings for c_ in cs.values()}).evalf(), dtype=float)
    Gn = np.array(CG_sym.subs(vals).subs(sigma, s).subs({c_: 0 for _, _, cs in bearings for c_ in cs.values()}).evalf(),
                  dtype=float)
    n = Mn.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(Mn, Kn), -np.linalg.solve(Mn, Gn)]])
    lam, vec = np.linalg.eig(A)
    out = []
    for k in np.argsort(lam.imag):
        if lam[k].imag > 1e-9:
            V = sum(float(p.subs(x, 1)) * vec[i, k] for i, p in zip(range(sl["v"].start, sl["v"].stop), psi))
            W = sum(float(p.subs(x, 1)) * vec[i, k] for i, p in zip(range(sl["w"].start, sl["w"].stop), psi))
            rf, rb = abs(V + 1j * W) / 2, abs(np.conj(V) + 1j * np.conj(W)) / 2
            out.append((lam[k].imag, "forward" if rf > rb else "backward"))
    return out

for s in (-1, +1):
    at0, at20 = whirls(s, 0.0), whirls(s, 20.0)
    moved = [(w, f0, f20) for (f0, _), (f20, w) in zip(at0, at20) if abs(f20 - f0) > 0.1]
    print(f"sigma = {s:+d}, spin 0 -> 20:", "; ".join(f"{w} {f0:.1f} -> {f20:.1f}" for w, f0, f20 in moved))
    print("           modes hardly moved by the spin:", len(at0) - len(moved))
    assert all((f20 > f0) == (w == "forward") for w, f0, f20 in moved) == (s == -1)

# %% [markdown]
# The low modes of this crude $N = 2$ model are the rigid shaft on its bearings, whose orbits the
# unequal bearing stiffnesses keep flat, so spin hardly moves them. The pairs that the spin splits —
# equal at rest, with large section rotations — tell the signs apart: with $\sigma = -1$ the forward
# member rises with spin and the backward one falls, as a spinning disk's gyroscopic moment requires;
# with $\sigma = +1$ the senses come out reversed.
# ritzedu therefore follows Eq. (19) and the minus sign in Eqs. (1) and (3) (lesson 01).
#
# **Try changing** `N` to 3 (add $\sqrt5\,(6x^2 - 6x + 1)$ to `psi`) and rerun: the comparison with
# `rz.assemble(rotor, "legendre", 3)` still holds to round-off, it just takes sympy a little longer.

# %% [markdown]
# ## 7. The general case: a basis that is not orthonormal
#
# With the orthonormal Legendre functions every shaft integral $\int_0^1\psi_i\psi_j\,dx$ collapsed to
# $\delta_{ij}$, which hides the structure of Eqs. (9)–(13). Take instead the plain powers
# $\psi = \phi = [1, x, x^2]$: the integrals $I[\psi\psi]$, $I[\psi'\psi']$, $I[\psi'\phi]$, $I[\phi\phi]$,
# $I[\phi'\phi']$ are full matrices ($I[\psi\psi]$ is the Hilbert matrix of lesson 11), and the shaft's
# stiffness, read off $V$ as in section 4, is built from them block by block (Eq. 20):
#
# $$\begin{aligned}K_{vv} &= \kappa' I[\psi'\psi'], & K_{ww} &= K_{vv},\\
#   K_{v\alpha} &= -\kappa' I[\psi'\phi], & K_{w\beta} &= -K_{v\alpha},\\
#   K_{\alpha\alpha} &= I[\phi'\phi'] + \kappa' I[\phi\phi], & K_{\beta\beta} &= K_{\alpha\alpha}.\end{aligned}$$

# %%
general = [sp.Integer(1), x, x**2]
n3 = len(general)
slopes = [dx(f) for f in general]
integral = lambda a, b: sp.Matrix(n3, n3, lambda i, j: sp.integrate(a[i] * b[j], (x, 0, 1)))
I_pp, I_dd, I_dp = integral(general, general), integral(slopes, slopes), integral(slopes, general)
print("I[psi psi] =", I_pp.tolist(), "(the Hilbert matrix)")
print("I[psi' psi'] =", I_dd.tolist())
print("I[psi' phi] =", I_dp.tolist())
Z = sp.zeros(n3)
K_general = sp.BlockMatrix([[kp * I_dd, -kp * I_dp, Z, Z], [-kp * I_dp.T, I_dd + kp * I_pp, Z, Z],
                            [Z, Z, kp * I_dd, kp * I_dp], [Z, Z, kp * I_dp.T, I_dd + kp * I_pp]]).as_explicit()

# %% [markdown]
# `rz.assemble` has no family of plain powers, but it need not: $[1, x, x^2]$ spans the same space as the
# first three orthonormal Legendre functions $P_j$, so $\psi = T P$ with $T_{ij} = \int_0^1 \psi_i P_j\,dx$,
# and every matrix transforms by congruence, $K_\psi = B K_P B^T$ with $B = \mathrm{diag}(T, T, T, T)$. For
# the shaft alone (bearings set to zero, so that only the integrals of Eqs. 9–13 enter):

# %%
legendre3 = [sp.sqrt(2 * j + 1) * sp.legendre(j, 2 * x - 1) for j in range(n3)]
T_map = np.array(integral(general, legendre3).evalf(), dtype=float)
B = np.kron(np.eye(4), T_map)
bare = rotor
for i, b in enumerate(rotor.bearings):
    bare = bare.with_bearing(i, **{name: 0.0 for name in b.params})
K_P = rz.assemble(bare, "legendre", n3).K(0.0)
K_num = np.array(K_general.subs(kp, rotor.shaft.kappa_prime).evalf(), dtype=float)
print(f"K from the integrals for [1, x, x^2] vs B K_P B^T: largest relative difference "
      f"{np.abs(K_num - B @ K_P @ B.T).max() / np.abs(K_num).max():.1e}")

# %% [markdown]
# The two agree to round-off: the integrals of Eqs. (9)–(13) hold for any basis, orthonormal or not.
# Exercise 1 asks for the mass matrix in the same generality, and its check uses such bases.
#
# **Why** do the matrices change with the basis while the natural frequencies of the model do not (as
# long as the functions span the same space)? And why would one still prefer an orthonormal basis?
# Answer in a few sentences.

# %% [markdown] tags=["written-answer"]
# A change of basis within the same space is a change of coordinates $q_P = B^T q_\psi$; it multiplies
# every matrix of Eq. (16) by the same congruence, $M_\psi = B M_P B^T$ and likewise $C$, $G$, $K$, so
# $\det(\lambda^2 M + \lambda(C + G) + K)$ only gains the factor $\det(B)^2 \neq 0$ and the eigenvalues are
# unchanged. An orthonormal basis still matters numerically: its Gram matrix $I[\psi\psi]$ is the
# identity, while the powers' Hilbert matrix becomes ill-conditioned quickly (lesson 11), so round-off
# in the eigen-solve grows with $N$ for the powers and not for the orthonormal functions.

# %% [markdown]
# ## 8. Exercises

# %% [markdown]
# **Exercise 1.** The derivation above is mechanical, so it can be reused: write `mass_matrix(psi)`,
# the symbolic mass matrix $M$ from Lagrange's equations for a list `psi` of displacement functions
# of `x` (use the same list for the rotations), with the symbols `r`, `mu`, `rT`, `xd` of this lesson —
# for instance by $M_{jk} = \partial^2 T / \partial\dot q_j\,\partial\dot q_k$. The check evaluates it
# for bases of its own choice, orthonormal and not (such as $[1, x, x^2]$, through the congruence of
# section 7), and compares with `rz.assemble`.

# %% tags=["exercise-starter"]
def mass_matrix(psi):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson13
lesson13.ex1(mass_matrix, (x, r, mu, rT, xd))

# %% tags=["exercise-solution"]
def mass_matrix(psi):
    n = len(psi)
    qd = {f: sp.symbols(f"d{f}0:{n}") for f in FIELDS}
    fields = {f: sum(p * s for p, s in zip(psi, qd[f])) for f in FIELDS}
    T = half * sp.integrate(sp.expand(fields["v"]**2 + fields["w"]**2
                                      + r**2 / 4 * (fields["alpha"]**2 + fields["beta"]**2)), (x, 0, 1))
    T += half * mu * (fields["v"]**2 + fields["w"]**2 + rT**2 * (fields["alpha"]**2 + fields["beta"]**2)).subs(x, xd)
    rates = [s for f in FIELDS for s in qd[f]]
    return sp.hessian(T, rates)

print(mass_matrix(psi)[:2, :2])

# %% [markdown]
# **Exercise 2.** Write `bearing_block(psi, xb, kyz)`: the $v$-row/$w$-column block that one bearing at
# `xb` with cross-coupling `kyz` adds to $K$, obtained as $-\partial Q_j/\partial q^w_k$ from its virtual
# work (section 3), for a list `psi` of functions of `x`. The check uses its own functions, positions and
# coefficients.

# %% tags=["exercise-starter"]
def bearing_block(psi, xb, kyz):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson13.ex2(bearing_block, x)

# %% tags=["exercise-solution"]
def bearing_block(psi, xb, kyz):
    n = len(psi)
    qv, qw = sp.symbols(f"v0:{n}"), sp.symbols(f"w0:{n}")
    vb = sum(p.subs(x, xb) * s for p, s in zip(psi, qv))
    wb = sum(p.subs(x, xb) * s for p, s in zip(psi, qw))
    Fy = -kyz * wb
    Q = [Fy * sp.diff(vb, s) for s in qv]
    return -sp.Matrix(Q).jacobian(qw)

print(bearing_block(psi, sp.Rational(1, 2), sp.Symbol("k")))

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Eqs. (1)–(8), (16), (19)–(21).
# * theory: [lagrange](../docs/theory/lagrange.md) (this derivation for general $N$), [energies](../docs/theory/energies.md),
#   [matrices](../docs/theory/matrices.md), [paper_slips](../docs/theory/paper_slips.md) (the gyroscopic sign).
# * Next: [lesson 03](03_assembling_the_matrices.ipynb) builds the same matrices numerically for $N = 10$ and looks at their structure.
