# %% [markdown]
# # Lesson 05 — Critical speeds and the Campbell diagram (Table 1, Fig. 3)
#
# **What this lesson covers.** How the whirl frequencies of lesson 04 change with the spin speed, how
# branches are followed through crossings, and where they meet the synchronous (1X) line: the critical
# speeds. You will reproduce the paper's critical speed map (Fig. 3) and its table of critical speeds,
# logarithmic decrements and damping ratios (Table 1) for Lee's overhung rotor, then explore how the
# bearings, the number of terms and the basis family move them with the Campbell explorer.

# %% [markdown]
# ## 1. Critical speeds
#
# A critical speed is a spin speed $\Omega$ at which some branch's whirl frequency equals the spin,
#
# $$\mathrm{Im}\,\lambda_j(\Omega) = \Omega \qquad (\text{the 1X line}),$$
#
# so that a synchronous load — unbalance — drives that mode at its own frequency. The eigenvalues depend
# on $\Omega$ through $G = \Omega G_1$ (Eq. (19)); each is found from Eq. (27) at every speed, and the log
# decrement at the crossing comes from Eq. (29). Branches must be followed by **mode identity**
# (ritzedu matches eigenvectors between neighbouring speeds), not by sorting the frequencies: forward and
# backward branches cross and veer, and sorting would silently swap them.

# %%
import numpy as np
import matplotlib.pyplot as plt
import ritzedu as rz

rotor = rz.load("lee2002")
system = rz.assemble(rotor, "free-free-eb", 10)          # the paper's basis and N = 10
diagram = rz.campbell(system, max_speed=50.0, count=101)  # eigenvalues at 101 speeds, tracked
diagram

# %% [markdown]
# ## 2. The critical speed map — Fig. 3

# %%
fig, ax = plt.subplots(figsize=(7, 5))
diagram.plot(ax=ax)          # forward branches red, backward blue, the 1X line dashed
ax.set_title("Fig. 3: critical speed map of Lee's overhung rotor (Ritz, N = 10)")
plt.show()

# %% [markdown]
# ## 3. Critical speeds, log decrements and damping ratios — Table 1

# %%
critical = diagram.critical_speeds()
critical       # speed (dimensionless and rpm), log decrement (Eq. 29), damping ratio, whirl sense

# %% [markdown]
# The paper (Section 6) reports, in words: **six critical speeds** in the range studied, the first
# **backward** and the second **forward**, both near $\Omega = 4$; **four between 25 and 45**; the last
# four strongly damped, with modal damping ratios up to about **0.122**. Each statement is checked here:

# %%
speeds = critical.speeds
whirl = [c.whirl for c in critical]
zeta = np.array([c.damping_ratio for c in critical])
assert len(critical) == 6, f"expected six critical speeds below 50, found {len(critical)}"
assert whirl[0] == "backward" and whirl[1] == "forward", f"first two should be backward, forward: {whirl[:2]}"
assert np.all(np.abs(speeds[:2] - 4.0) < 0.3), f"first two should be near 4: {speeds[:2]}"
assert np.all((speeds[2:] > 25) & (speeds[2:] < 45)), f"four should lie in (25, 45): {speeds[2:]}"
assert abs(zeta.max() - 0.122) < 0.005, f"largest damping ratio {zeta.max():.4f}, the paper says about 0.122"
print(f"{len(critical)} critical speeds; whirl {whirl[0]}, {whirl[1]} at {speeds[0]:.4f}, {speeds[1]:.4f};",
      f"{np.sum((speeds > 25) & (speeds < 45))} between 25 and 45; largest damping ratio {zeta.max():.4f}")

# %% [markdown]
# These are the paper's statements in words, and they hold. Whether the numbers themselves are
# converged at $N = 10$ is another question: lesson 07 sets this table side by side with a converged
# Ritz reference and a finite-element model, and explains the paper's "within 1 % except one at 2.5 %".

# %% [markdown]
# **Try changing** `count` to 26 (a coarse grid): are the critical speeds still the same? (They are
# refined by root finding between grid points.) Then try `rz.assemble(rotor, "legendre", 10)` and compare
# the table — two bases that span different spaces give slightly different answers at the same $N$
# (lesson 07 studies convergence).

# %% [markdown]
# ## 4. The Campbell explorer
#
# Move the sliders: the bearing stiffnesses $k_{yy}, k_{zz}$ and damping $c_{yy}, c_{zz}$ (applied to
# both bearings), the number of terms $N$ and the basis family. The branches, the 1X line and the table
# update in place. The curves come from a modal reduction of the Ritz model (so that a change redraws in
# about a tenth of a second); the table is always solved on the full Ritz model — the same numbers as
# `rz.campbell(...).critical_speeds()`. Errors appear in the box under the table.

# %%
explorer = rz.widgets.CampbellExplorer(rotor, terms=10, max_speed=50.0, count=100)
explorer

# %% [markdown]
# **Try changing** $k_{zz}$ down to $k_{yy}$ (isotropic bearings): what happens to the two branches near
# $\Omega = 4$ at zero speed? Then raise $c_{yy}$ and $c_{zz}$: which critical speeds keep a small log
# decrement? The explorer's state lives in the object: `explorer.critical`, `explorer.system`,
# `explorer.timings` (seconds spent in the last update).

# %% [markdown]
# ## 5. Exercises

# %% [markdown]
# **Exercise 1.** With isotropic bearings ($k_{zz} = k_{yy} = k$ on both) the rotor is axisymmetric, so at zero
# speed each forward/backward pair has one frequency. Write `rest_frequencies(k)`: build that rotor from
# `rotor` with `with_bearing`, run `rz.modal` at speed 0 (`"free-free-eb"`, $N = 10$) and return the first two
# whirl frequencies. Try `rest_frequencies(407.4)`; the check tries another $k$ too.

# %% tags=["exercise-starter"]
def rest_frequencies(k):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson05
lesson05.ex1(rest_frequencies)

# %% tags=["exercise-solution"]
def rest_frequencies(k):
    iso = rotor.with_bearing(0, kyy=k, kzz=k).with_bearing(1, kyy=k, kzz=k)
    return rz.modal(rz.assemble(iso, "free-free-eb", 10), speed=0.0).frequencies[:2]

print(rest_frequencies(407.4))

# %% [markdown]
# **Exercise 2.** The explorer is the package: set its $k_{yy}$ slider to 600 with `explorer.set(kyy=600.0)` and
# store `explorer.critical.speeds` in `explorer_speeds`. The check reads the slider and recomputes the table.

# %% tags=["exercise-starter"]
explorer_speeds = ...  # your code here

# %% tags=["exercise-check"]
lesson05.ex2(explorer, explorer_speeds)

# %% tags=["exercise-solution"]
explorer.set(kyy=600.0)
explorer_speeds = explorer.critical.speeds

# %% [markdown]
# **Exercise 3.** Write `to_rpm(speed, tau)`: a dimensionless spin speed $\Omega$ is in units of $1/\tau$ rad/s, so
# convert it to revolutions per minute by hand. Apply it to `critical.speeds[0]` with $\tau$ =
# `rotor.scales.tau` and compare with the table's rpm column.

# %% tags=["exercise-starter"]
def to_rpm(speed, tau):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson05.ex3(to_rpm)

# %% tags=["exercise-solution"]
def to_rpm(speed, tau):
    return speed / tau * 60 / (2 * np.pi)

print(to_rpm(critical.speeds[0], rotor.scales.tau), critical.to_dict()[0]["speed_rpm"])

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 4 (critical speeds from the 1X line) and Section 6 (Fig. 3,
#   Table 1; Lee's finite-element model, the paper's ref. [20]).
# * theory: [state_space](../docs/theory/state_space.md), [example](../docs/theory/example.md); `help(ritzedu.widgets.fast_campbell)` for how
#   the explorer stays fast.
# * Next: [lesson 06](06_log_decrements_and_stability.ipynb), log decrements and stability.
