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

# %% [markdown]
# The first two critical speeds lie close together near $\Omega = 4$: at the scale of the whole map their
# circles overlap, so the right panel enlarges that corner. Each circle carries its number in the table
# below.

# %%
fig, (ax, zoom) = plt.subplots(1, 2, figsize=(11, 4.8), gridspec_kw={"width_ratios": [3, 2]})
diagram.plot(ax=ax)          # forward branches red, backward blue, mixed grey, the 1X line dashed
diagram.plot(ax=zoom)
zoom.set_xlim(3.8, 4.4); zoom.set_ylim(3.8, 4.4); zoom.get_legend().remove()
zoom.set_title(r"enlarged near $\Omega = 4$", fontsize="medium")
for number, c in enumerate(diagram.critical_speeds(), 1):
    target = zoom if c.speed < 10 else ax
    target.annotate(str(number), (c.speed, c.frequency), textcoords="offset points", xytext=(6, -12))
ax.set_title("Fig. 3: critical speed map of Lee's overhung rotor (Ritz, N = 10)", fontsize="medium")
fig.tight_layout()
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
# **A "mixed" branch with a "backward" critical speed.** The grey branch of Fig. 3 is the one that
# crosses the 1X line at critical speed 4, which the table calls *backward*. Both labels are right: the
# whirl of a mode is not fixed along its branch. The branch's colour is its whirl at most speeds of the
# map, the table's label its whirl at the crossing. The whirl ratio (+1 a forward circle, -1 a backward
# circle, 0 a straight line; lesson 08) along that branch:

# %%
branch = critical[3].branch
for speed in (0.0, 10.0, 20.0, 25.0, 30.0, 40.0, 50.0):
    i = int(np.argmin(np.abs(diagram.speeds - speed)))
    print(f"Omega = {diagram.speeds[i]:4.1f}: whirl ratio {diagram.whirl_ratios[i, branch]:+.3f}")
print(f"at critical speed 4 (Omega = {critical[3].speed:.2f}): whirl ratio {critical[3].whirl_ratio:+.3f},",
      critical[3].whirl)

# %% [markdown]
# At rest the mode whirls in a straight line (the bearings are stiffer in $Z$ than in $Y$), with speed it
# opens into a flat forward ellipse, turns back through a line near $\Omega \approx 25$ and is a flat
# backward ellipse where it meets the 1X line. Near the crossing the gyroscopic coupling mixes it with
# its neighbour, which is how a branch changes its whirl without ever crossing another.

# %% [markdown]
# **Why?** Why can a whirl frequency that falls with speed belong to a mode labelled forward at some
# speeds? Answer in a sentence or two.

# %% [markdown] tags=["written-answer"]
# The label describes the orbit, the sense in which the shaft's centre turns, not the slope of the
# branch. With bearings stiffer in $Z$ than in $Y$ every mode is a mix of a forward and a backward circle
# (lesson 08): at rest the two are equal and the orbit is a line; the gyroscopic coupling $\Omega G_1$
# shifts the balance as the speed changes, and on this branch it tips from forward to backward while the
# frequency goes on falling. Only the whirl at the crossing with the 1X line matters for unbalance
# (lesson 09), which is why the table reports that one.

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
# **Exercise 2.** The explorer is the package. Write `speeds_at(kyy)`: move the explorer's $k_{yy}$ slider to
# `kyy` (`explorer.set(kyy=...)`) and return the critical speeds of its table, `explorer.critical.speeds`. Try
# `speeds_at(600.0)`. The check calls it with other values and compares with `rz.campbell` for the rotor with
# that $k_{yy}$ on both bearings and every other slider at its starting value; it puts $k_{yy}$ back afterwards.

# %% tags=["exercise-starter"]
def speeds_at(kyy):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson05.ex2(explorer, speeds_at)

# %% tags=["exercise-solution"]
def speeds_at(kyy):
    explorer.set(kyy=kyy)
    return explorer.critical.speeds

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
