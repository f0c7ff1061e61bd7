# %% [markdown]
# # Lesson 07 — Convergence (Fig. 4) and comparing basis families
#
# **What this lesson covers.** A Ritz answer depends on how many functions $N$ each series of Eq. (7)
# keeps, and on *which* functions. You will repeat the paper's **rezoning** study (Fig. 4: solve again
# with more terms until the critical speeds and log decrements stop moving), then compare the five
# basis families ritzedu ships on Lee's rotor, see why the piecewise family wins (the slope of the
# displacement jumps at a bearing), and how families adapt to geometric end conditions.
#
# Then the paper's second view of convergence — the size of the generalized coordinates $q_j$ at one
# $N$ (Fig. 5) — which ritzedu turns into an error estimate from a single run, and a check against an
# independent finite-element model.

# %%
import numpy as np
import matplotlib.pyplot as plt
import ritzedu as rz
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # these small dense eigenproblems run fastest (and steadiest) on one BLAS thread

rotor = rz.load("lee2002")

# %% [markdown]
# ## 1. Rezoning — Fig. 4
#
# Recall the Ritz series (Eq. (7)): $v = \sum_{j=1}^{N}\psi_j(x)\,q^v_j$ and likewise for $w$, $\alpha$,
# $\beta$. For a conservative, non-gyroscopic system (symmetric $M$ and $K$, no $G$, no damping, no
# circulatory terms) the Ritz method is a minimum principle: each natural frequency is an upper bound
# that can only fall as terms are added (Rayleigh's principle; theory: [convergence](../docs/theory/convergence.md)).
# Lee's rotor has gyroscopic coupling and nonconservative bearings, so — as the paper warns — that
# guarantee is gone: a critical speed may approach its limit from either side, and not monotonically.
# What remains is that the critical speeds settle as $N$ grows, which we now watch.
# `rz.convergence_study` solves the Campbell problem of lesson 05 at each $N$ and lines the critical
# speeds up in columns (one column per critical speed).

# %%
study = rz.convergence_study(rotor, bases=("free-free-eb",), terms=range(4, 13, 2), max_speed=50.0, count=51)
study

# %%
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
markers = "osd^v<"
for j in range(study.n_critical):
    ax1.plot(study.terms, study.speeds["free-free-eb"][:, j], marker=markers[j], label=f"{j + 1}")
    ax2.plot(study.terms, study.log_decrements["free-free-eb"][:, j], marker=markers[j], label=f"{j + 1}")
ax1.set(xlabel="terms N", ylabel="critical speed", title="Fig. 4: critical speeds")
ax2.set(xlabel="terms N", ylabel="log decrement (Eq. 29)", title="Fig. 4: log decrements")
ax1.grid(alpha=0.3); ax2.grid(alpha=0.3)
fig.legend(*ax1.get_legend_handles_labels(), title="critical speed", fontsize="small", ncol=6,
           loc="lower center", bbox_to_anchor=(0.5, -0.02))      # below both panels, covering no curve
fig.tight_layout(rect=(0, 0.1, 1, 1))
plt.show()

# %% [markdown]
# A `nan` means that run had no crossing near that column (at small $N$ some modes are missing or far
# off). How much does each step of $N$ move the answers? The relative change from one run to the next:

# %%
speeds_n, decs_n = study.speeds["free-free-eb"], study.log_decrements["free-free-eb"]
for i in range(1, len(study.terms)):
    moved = np.abs(speeds_n[i] / speeds_n[i - 1] - 1)
    if np.isnan(moved).any():
        continue                                             # a critical speed missing at the smaller N
    order = np.argsort(moved)[::-1]
    decs = np.max(np.abs(decs_n[i] / decs_n[i - 1] - 1))
    print(f"N = {study.terms[i - 1]} -> {study.terms[i]}: critical speed {order[0] + 1} moves {100 * moved[order[0]]:.2f} %, "
          f"the others at most {100 * moved[order[1]]:.2f} %; log decrements up to {100 * decs:.1f} %")

# %% [markdown]
# From $N = 8$ to $10$ critical speed 4 still moves by 2.05 %, the others by at most 0.62 %; from $10$ to
# $12$ it moves by 0.89 %, the others at most 0.27 %. The log decrements converge more slowly (up to
# 11.0 % and then 4.5 % per step). The paper concludes "although their convergence rates
# differ, the two quantities have obviously converged by $N = 10$" — true for five critical speeds, but
# critical speed 4 is still moving at $N = 10$, and rezoning says only how much the answer *moves*, not
# how far it is from the truth. A better family tells us more (section 7 finds critical speed 4 at
# $N = 10$ 2.7 % high).

# %% [markdown]
# ## 2. The basis families
#
# Every family is a plugin behind one interface (lesson 11); ritzedu lists what is installed:

# %%
for name in rz.bases.available():
    family = rz.bases.get_family(name)
    print(f"{name:20s} {family.description}")

# %% [markdown]
# ## 3. Comparing the families on Lee's rotor
#
# As a reference take the piecewise family at $N = 12$ and measure every family's relative error
# $|\Omega_N - \Omega_{\mathrm{ref}}|/\Omega_{\mathrm{ref}}$, the largest over the six critical speeds.

# %%
reference = rz.campbell(rz.assemble(rotor, "piecewise-legendre", 12), max_speed=50.0, count=51).critical_speeds()
BUILT_IN = ("eb-modes", "free-free-eb", "legendre", "piecewise-legendre", "timoshenko")   # lesson 11 adds plugins
families = rz.convergence_study(rotor, bases=BUILT_IN, terms=(4, 6, 8, 10), max_speed=50.0,
                                count=51, reference=reference)
families.plot(kind="error")
plt.show()
for name in families.bases:
    print(f"{name:20s} largest error at N = 10: {np.nanmax(families.errors(name)[-1]):.2e}")

# %% [markdown]
# The smooth global families (free-free beam modes, Timoshenko and Euler–Bernoulli modes, Legendre
# polynomials) are still at errors of $5\cdot 10^{-3}$ to $3\cdot 10^{-2}$ at $N = 10$; the piecewise
# family drops fast once it has a few functions per segment.
#
# ## 4. Why the piecewise family wins: a slope jump at a bearing
#
# At a bearing the shaft receives a point force $F$. In a Timoshenko shaft the shear force
# $\kappa'(v' - \alpha)$ (Eq. (4)) must jump by $F$ there, while the bending moment $\alpha'$ stays
# continuous. So the **displacement slope $v'$ has a kink** at each bearing (and at the disk). A smooth
# global function cannot have a kink — it can only round it off, which costs accuracy everywhere. The
# piecewise family puts breakpoints at the bearings and disks, where its functions are only $C^0$.
#
# Here is the shear strain $\gamma = v' - \alpha$ of the mode at critical speed 4, from the basis
# functions' slopes (`system.bases["v"].slopes(x)`) and the mode's coordinates:

# %%
x = np.linspace(0.0, 1.0, 801)
fig, ax = plt.subplots(figsize=(8, 3.5))
for name in ("free-free-eb", "piecewise-legendre"):
    system = rz.assemble(rotor, name, 10)
    critical = rz.campbell(system, max_speed=50.0, count=51).critical_speeds()
    shape = rz.critical_mode_shapes(critical, which=[3], x=x)[0]
    sl = system.slices
    q = shape.q * np.exp(-1j * np.angle(shape.fields["v"][-1]))     # v real at the disk
    gamma = system.bases["v"].slopes(x) @ q[sl["v"]] - system.bases["alpha"].values(x) @ q[sl["alpha"]]
    ax.plot(x, gamma.real, label=name)
for b in rotor.bearings:
    ax.axvline(b.x, color="0.5", ls=":")
ax.set(xlabel="x", ylabel=r"shear strain Re$(v' - \alpha)$", title="mode at critical speed 4")
ax.legend(); ax.grid(alpha=0.3)
plt.show()

# %% [markdown]
# The piecewise solution steps at the bearing $x = 0.5$ and is smooth elsewhere; at the ends its shear
# strain is set by the bearing force ($x = 0$) and the disk's inertia ($x = 1$). The free-free series
# cannot make the step: it oscillates about the true curve along the whole shaft (Gibbs-like) and
# converges slowly.
#
# **Try changing** the bearing stiffness to 4000 on both bearings: the jump (the bearing force) grows —
# do the smooth families fall further behind?

# %% [markdown]
# ## 5. End conditions
#
# Lee's rotor has free ends; a shaft **pinned** or **clamped** at an end needs functions that vanish
# there (theory: [ritz_series](../docs/theory/ritz_series.md): geometric boundary conditions). The paper's free-free functions cannot do that and
# ritzedu says so; the end-condition adapted families can. For a bare pinned–pinned shaft the
# Euler–Bernoulli frequencies are $(n\pi)^2$ (dimensionless), slightly lowered by shear and rotary
# inertia:

# %%
bare = rz.Rotor(rz.Shaft(2738.0, 0.02499), supports=rz.Supports("pinned", "pinned"), name="pinned shaft")
try:
    rz.assemble(bare, "free-free-eb", 8)
except rz.errors.BasisError as err:
    print("BasisError:", err)
pinned = rz.modal(rz.assemble(bare, "legendre", 8), speed=0.0)
print("frequencies / pi^2:", np.round(pinned.frequencies[::2][:3] / np.pi**2, 4), "(Euler-Bernoulli: 1, 4, 9)")

# %% [markdown]
# ## 6. Convergence from one run — Fig. 5
#
# The paper's claim (its Section 6): a Ritz series shows its own convergence from **one** evaluation.
# At a critical speed, the mode's right eigenvector holds the generalized coordinates $q_j$ of Eq. (7)
# for each field. If the last ones are far below the first ones, more functions would change little.
# `rz.analysis.coordinate_study` collects $|q_j| / \max_j |q_j|$ per field (v, α, w, β) at every
# critical speed.

# %%
coords = rz.analysis.coordinate_study(rotor, basis="free-free-eb", terms=10, max_speed=50.0, count=51)
coords.plot()
plt.show()
print("decades between the largest and the last coordinates, per critical speed:",
      np.round(coords.orders_of_magnitude(), 1))

# %% [markdown]
# The paper: "the higher generalized coordinates are two orders of magnitude lower than those for the
# first part of the series". ritzedu goes one step further. For a *hierarchical* family (the first
# $n$ functions of the size-$N$ set are the size-$n$ set) the smaller series are leading blocks of the
# same matrices, so one assembly also gives the answers at $N-1, N-2, \dots$ The estimate extends
# those increments at the slowest rate seen on the test rotors (error falling like $1/N$) and refuses
# (`?`) when the last coordinates are not small. It is honest — on the test rotors the true error never
# exceeded it — but cautious: the next cell prints by how much it overestimates the true error here.

# %%
estimates = rz.analysis.critical_speeds_with_errors(rotor, "free-free-eb", 10, max_speed=50.0, count=51)
estimates

# %%
# the true errors, against the converged reference of section 3
true_error = np.abs(estimates.speeds - reference.speeds)
for e, t in zip(estimates, true_error):
    print(f"{str(e):>16s}   true error {t:.3g}   bounded: {t <= e.error}")
ratios = np.array([e.error / t for e, t in zip(estimates, true_error) if e.error is not None and t > 0])
print(f"the estimate is {ratios.min():.0f} to {ratios.max():.0f} times the true error")

# %% [markdown]
# ## 7. An independent check: finite elements
#
# Lee's own results came from a finite-element model. `ritzedu.fem` builds one from the same rotor
# (Nelson–McVaugh Timoshenko elements with rotary inertia, shear and gyroscopics; nodes at every disk and
# bearing), and the same analyses run on it. Refining the mesh converges on the Ritz reference —
# the two methods agree.

# %%
from ritzedu.fem import assemble_fem
fe = rz.campbell(assemble_fem(rotor, elements=20), max_speed=50.0, count=51).critical_speeds()
print("FE, 20 elements:", np.round(fe.speeds, 4))
print("Ritz reference: ", np.round(reference.speeds, 4))
print("largest relative difference:", f"{np.max(np.abs(fe.speeds / reference.speeds - 1)):.1e}")

# %% [markdown]
# ### Table 1 side by side
#
# Now the paper's Table 1 — its method, free-free beam modes at $N = 10$, computed by ritzedu (lesson 05)
# — next to the two converged references: the piecewise family at $N = 12$ (section 3) and the
# finite-element model above. The paper's accuracy statement reads: "within 1 % of Lee's FE critical
# speeds, except one at 2.5 %".

# %%
paper_method = families.speeds["free-free-eb"][list(families.terms).index(10)]
off = paper_method / reference.speeds - 1
print(" #  whirl      free-free N=10   piecewise N=12   FE 20 el.   N=10 vs reference   FE vs reference")
for i, c in enumerate(reference):
    print(f"{i + 1:2d}  {c.whirl:9s} {paper_method[i]:14.4f} {reference.speeds[i]:16.4f} {fe.speeds[i]:11.4f}"
          f" {100 * off[i]:16.2f} % {100 * (fe.speeds[i] / reference.speeds[i] - 1):15.3f} %")
worst = int(np.argmax(np.abs(off)))
print(f"within 1 %: critical speeds {[i + 1 for i in range(off.size) if abs(off[i]) < 0.01]};",
      f"the exception: critical speed {worst + 1} ({reference[worst].whirl}), {100 * off[worst]:.1f} % high")
assert np.sum(np.abs(off) > 0.01) == 1 and 0.015 < abs(off[worst]) < 0.035

# %% [markdown]
# The numbers explain the paper's sentence. The two references, by different methods, agree with each
# other to about $10^{-4}$ or better, so they are the converged answer; against them five of the
# $N = 10$ critical speeds are within 1 % and **one** — critical speed 4, as printed — is 2.7 % high.
# It is the mode of section 4 above whose shear strain jumps at the bearing $x = 0.5$, which smooth
# beam modes cannot follow. So the "2.5 %" is the truncation error of the paper's basis at $N = 10$ for
# that mode, not a difference between the Ritz and finite-element *models*: refined, both give the
# same numbers.
#
# **Try changing** `elements` to 5 and 40: the FE error falls roughly like $h^2$ (the element's shear
# strain is constant), while the piecewise Ritz family of section 3 converges exponentially in $N$.
#
# **Why?** Rezoning (section 1) moves critical speed 4 by less than 1 % from $N = 10$ to $12$, yet at
# $N = 10$ it is 2.7 % high. Why can the step-to-step change be smaller than the error, and why is it this mode?
# Answer below.

# %% [markdown] tags=["written-answer"]
# Rezoning measures the increment between successive $N$, not the distance to the limit: when a sequence
# converges slowly (algebraically, like $1/N$ here), the remaining error is the sum of all the increments
# still to come, which can be several times the last one. Critical speed 4 converges slowest because its
# mode has a kink in the displacement slope at the bearing $x = 0.5$ (the shear force jumps by the bearing
# force); the smooth free-free beam functions can only round the kink off, so their coefficients decay
# slowly. A basis that can represent the kink (the piecewise family) or an independent method (FE) is
# needed to see the true error.

# %% [markdown]
# ## 8. The convergence explorer
#
# Choose families (ctrl/shift-click) and the range of $N$; switch the view to *relative difference* for
# the log plot. Runs are cached, so going back is instant. The dashed lines are the reference above.

# %%
explorer = rz.widgets.ConvergenceExplorer(rotor, bases=("free-free-eb", "piecewise-legendre"), terms=(4, 8),
                                          count=26, reference=reference)
explorer

# %% [markdown]
# **Try changing** the families to `legendre` and `timoshenko`: which converges faster, global polynomials
# or beam modes? The state lives in the object: `explorer.study`, `explorer.reference_speeds`.

# %% [markdown]
# ## 9. Exercises

# %% [markdown]
# **Exercise 1.** Write `terms_to_stay(study, name, tolerance)`: the smallest $N$ of `study.terms` from which the
# largest relative error over the critical speeds (`study.errors(name)`, one row per $N$) is below `tolerance`
# and *stays* there for every larger $N$ (a critical speed not found, `nan`, counts as not converged);
# `None` if it never does. Apply it to `families` (section 3) for the
# piecewise family and $10^{-3}$. The check hands it studies of its own, whose errors dip and rise again.

# %% tags=["exercise-starter"]
def terms_to_stay(study, name, tolerance):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson07
lesson07.ex1(terms_to_stay)

# %% tags=["exercise-solution"]
def terms_to_stay(study, name, tolerance):
    ok = np.nan_to_num(study.errors(name), nan=np.inf).max(axis=1) < tolerance
    return next((int(n) for i, n in enumerate(study.terms) if ok[i:].all()), None)

print(terms_to_stay(families, "piecewise-legendre", 1e-3))

# %% [markdown]
# **Exercise 2.** Write `cantilever_frequency(shaft)`: clamp a bare shaft at the left end and leave it free at the
# right (`rz.Rotor(shaft, supports=rz.Supports("clamped", "free"))`), solve with `"legendre"` and $N = 8$ at speed
# 0, and return the lowest frequency. For the lesson's slender shaft (`bare.shaft`) the Euler–Bernoulli value
# is $(1.8751)^2 = 3.516$; the check also uses a stubby shaft, where shear matters.

# %% tags=["exercise-starter"]
def cantilever_frequency(shaft):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson07.ex2(cantilever_frequency)

# %% tags=["exercise-solution"]
def cantilever_frequency(shaft):
    cantilever = rz.Rotor(shaft, supports=rz.Supports("clamped", "free"))
    return rz.modal(rz.assemble(cantilever, "legendre", 8), speed=0.0).frequencies[0]

print(cantilever_frequency(bare.shaft))

# %% [markdown]
# **Exercise 3.** Drive an explorer from code: write `explorer_speeds(explorer, n)`, which shows the `legendre`
# family alone for $N$ from 4 to `n` with `explorer.set(bases=("legendre",), terms=(4, n))` and returns the
# critical speeds the explorer then holds at $N = n$ (the last row of
# `explorer.study["legendre"].speeds["legendre"]`). Try `explorer_speeds(explorer, 10)` on the explorer above.
# The check builds an explorer of its own, on another rotor, and solves that $N$ directly.

# %% tags=["exercise-starter"]
def explorer_speeds(explorer, n):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson07.ex3(explorer_speeds)

# %% tags=["exercise-solution"]
def explorer_speeds(explorer, n):
    explorer.set(bases=("legendre",), terms=(4, n))
    return explorer.study["legendre"].speeds["legendre"][-1]

explorer_speeds(explorer, 10)

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 6: Eq. (7), the rezoning study of Fig. 4 (convergence by
#   $N = 10$) and the generalized coordinates at one $N$ (Fig. 5).
# * H. D. Nelson, J. M. McVaugh, "The dynamics of rotor-bearing systems using finite elements",
#   J. Eng. Ind. 98 (1976) 593-600: the reference finite-element model of section 7.
# * B. Szabó, I. Babuška, *Finite Element Analysis* (Wiley, 1991): the p-version and why breakpoints
#   belong where the solution is not smooth.
# * theory: [ritz_series](../docs/theory/ritz_series.md); `help(rz.convergence_study)`; `ritzedu bases` on the command line; lesson 11 (writing a family).
# * Next: [lesson 08](08_mode_functions_and_whirl.ipynb), mode functions and whirl ellipses.
