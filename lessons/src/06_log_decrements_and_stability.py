# %% [markdown]
# # Lesson 06 — Log decrements and stability (Eq. 29)
#
# **What this lesson covers.** The real part of an eigenvalue says whether a free motion decays or
# grows. You will follow the logarithmic decrement and the damping ratio along every branch of the
# Campbell diagram of Lee's rotor, then meet the two classical ways a rotor loses stability:
# **cross-coupled bearing stiffness** (the `crosscoupled` example, a stability map over the
# cross-coupling) and **internal shaft damping**, which destabilises forward whirl above a critical
# speed.

# %%
import numpy as np
import matplotlib.pyplot as plt
import ritzedu as rz
from ritzedu.model.edit import with_parameter   # change one model field by its path
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # small dense eigenproblems: one BLAS thread is fastest (and steady on a shared machine)

rotor = rz.load("lee2002")
system = rz.assemble(rotor, "free-free-eb", 10)

# %% [markdown]
# ## 1. The logarithmic decrement — Eq. (29)
#
# $$\delta_j = \frac{-2\pi\,\mathrm{Re}(\lambda_j)}{|\mathrm{Im}(\lambda_j)|} \tag{29}$$
#
# *Meaning:* a free vibration in mode $j$ behaves like $e^{\mathrm{Re}\lambda_j t}\cos(\mathrm{Im}\lambda_j t)$;
# over one period $2\pi/|\mathrm{Im}\lambda_j|$ its amplitude shrinks by the factor $e^{-\delta_j}$. So
# $\delta > 0$ is a decaying mode and $\delta < 0$ a **growing** one — an instability (the paper calls it
# flutter, or divergence when the frequency is zero). With the damping ratio
# $\zeta = -\mathrm{Re}\lambda/|\lambda|$ the two are linked by $\delta = 2\pi\zeta/\sqrt{1-\zeta^2}$.

# %%
result = rz.modal(system, speed=30.0)
lam = result.eigenvalues[:6]
delta = -2 * np.pi * lam.real / np.abs(lam.imag)                     # Eq. (29)
zeta = result.damping_ratios[:6]
print("Eq. (29):            ", np.round(delta, 5))
print("ritzedu:             ", np.round(result.log_decrements[:6], 5))
print("2 pi zeta/sqrt(1-z^2):", np.round(2 * np.pi * zeta / np.sqrt(1 - zeta**2), 5))

# %% [markdown]
# ## 2. Log decrements along the Campbell branches
#
# Every tracked branch of lesson 05 carries its eigenvalue at every speed, so its log decrement is a
# curve too. The log decrements of Table 1 are these curves read at the critical speeds (circles: ritzedu's
# values for the paper's model, free-free beam modes with $N = 10$; lesson 07 compares them with a
# converged reference).

# %%
diagram = rz.campbell(system, max_speed=50.0, count=51)
critical = diagram.critical_speeds()
colours = {"forward": "tab:red", "backward": "tab:blue", "mixed": "tab:gray"}
low = [k for k in range(diagram.n_branches) if diagram.frequencies[:, k].max() < 55]

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
for k in low:
    c = colours[diagram.branch_whirl(k)]
    ax1.plot(diagram.speeds, diagram.log_decrements[:, k], color=c)
    ax2.plot(diagram.speeds, diagram.damping_ratios[:, k], color=c)
ax1.plot(critical.speeds, [c.log_decrement for c in critical], "ko", mfc="none",
         label="at the critical speeds\n(ritzedu, free-free N = 10)")
ax2.plot(critical.speeds, [c.damping_ratio for c in critical], "ko", mfc="none")
ax1.set(xlabel=r"spin speed $\Omega$", ylabel=r"log decrement $\delta$ (Eq. 29)", yscale="log")
ax2.set(xlabel=r"spin speed $\Omega$", ylabel=r"damping ratio $\zeta$", yscale="log")
ax1.legend(fontsize="small"); ax1.grid(alpha=0.3); ax2.grid(alpha=0.3)
plt.show()
print(f"damping ratios at the critical speeds: {', '.join(f'{c.damping_ratio:.3f}' for c in critical)}; "
      f"largest {max(c.damping_ratio for c in critical):.3f}")
critical

# %% [markdown]
# (Red: forward branches, blue: backward, grey: mixed.) Every curve stays positive: Lee's rotor is stable over the whole range, because its bearings only
# *dissipate* (direct damping $c_{yy}, c_{zz}$) and the gyroscopic matrix does no work. The first two
# modes have small decrements (the bearings barely move in them), the last four large ones — up to
# $\zeta \approx 0.122$, which is why they hardly show in the unbalance response (lesson 09).
#
# **Try changing** the bearing damping: `rotor.with_bearing(0, cyy=0.5, czz=0.5).with_bearing(1, cyy=0.5, czz=0.5)`.
# Which decrements fall roughly in proportion, and which barely move?

# %% [markdown]
# ## 3. Cross-coupled bearings and the onset of instability
#
# A fluid-film bearing pushes back not only against a displacement but also *sideways*: with
# $k_{yz} = +q$, $k_{zy} = -q$ (theory: [energies](../docs/theory/energies.md), Eq. 6) the bearing force has a part
# $(F_y, F_z) = q\,(-w, v)$, perpendicular to the displacement and turned in the sense of spin. On a
# forward whirl orbit this force points along the motion and feeds energy in at a rate proportional to
# $q$; the bearing damping takes energy out at a rate proportional to $c\,\omega$. The motion grows once
# $q > c\,\omega$. In the `crosscoupled` example the cross-coupling grows with speed, $q = c\,\Omega/2$
# (a tabulated bearing), so the onset is at $\Omega \approx 2\omega_n$ — *half-frequency whirl*.

# %%
cc = rz.load("crosscoupled")
model = cc.bearings[0].model_instance()
for speed in (0.0, 10.0, 20.0):
    K, C = model.coefficients(speed)
    print(f"speed {speed:4.0f}: K = {K.tolist()},  C = {C.tolist()}")

# %%
onset = rz.stability(cc, max_speed=60.0, count=61, terms=8)
print(onset)
print(f"whirl frequency / spin speed at the onset: {onset.frequency / onset.onset_speed:.3f}")
ax = onset.plot(max_frequency=40.0)
growth = onset.growth_rates[:, onset.branch]       # the branch that goes unstable
ax.set_ylim(3 * growth.min(), 2 * growth.max())    # zoom on it: the other branches decay far faster
ax.set_title("crosscoupled: growth rates near zero (zoomed on the unstable branch)")
plt.show()

def describe(result):
    """What "branch k" in a stability report means, in terms of the modes of the rotor."""
    freq = result.campbell.frequencies
    k = result.branch
    rank = int(np.argsort(freq[0], kind="stable").tolist().index(k)) + 1
    overdamped = int(np.sum(freq[0] < 1e-9))            # real eigenvalues: frequency 0, listed first
    at_onset = int(np.argmin(np.abs(rz.modal(result.system, speed=result.onset_speed).frequencies - result.frequency))) + 1
    print(f"branch {k + 1} of {freq.shape[1]}: number {rank} in ascending frequency at speed {result.speeds[0]:g} "
          f"({freq[0, k]:.4g}), after {overdamped} overdamped branches of frequency 0; at the onset "
          f"({result.onset_speed:.4g}) it is mode {at_onset} of rz.modal, whirling {result.whirl} at {result.frequency:.4g}")

describe(onset)

# %% [markdown]
# `rz.stability` follows each branch (by mode identity, as in lesson 05) and refines the speed where its
# real part crosses zero with Brent's method. (The plot is zoomed on the branch that goes unstable: the
# other branches decay much faster, and on their scale its crossing would sit flat on the zero line.) The onset mode whirls **forward** at half the spin speed.
#
# **What "branch" means.** The report names the unstable mode by its *branch*: the index (from 1) of
# the tracked eigenvalue branch in the Campbell result the analysis ran on. With $N = 8$ functions per
# field there are $4N = 32$ branches (one per conjugate pair), numbered by whirl frequency at the first
# speed of the grid and then followed by mode identity — so a branch number is bookkeeping. `describe`
# above translates it: where the branch stood at the start, which mode of `rz.modal` it is at the onset,
# and its whirl and frequency, which are what identify the mode physically. Section 5 shows why a number
# can be surprisingly high.
#
# ## 4. A stability map
#
# Now give Lee's rotor a constant cross-coupling $q$ on both bearings and sweep it: a path such as
# `"bearings[*].kyz"` names the field, and the dictionary sets $k_{yz} = q$, $k_{zy} = -q$ from one value.
# The colour is the largest growth rate $\max\mathrm{Re}\,\lambda$ over all modes; the black line is the
# stability boundary; dots mark the onset speeds.

# %%
q_values = np.linspace(0.0, 50.0, 11)
smap = rz.stability_map(rotor, {"bearings[*].kyz": 1.0, "bearings[*].kzy": -1.0}, q_values,
                        max_speed=50.0, count=26, terms=8)
smap.plot(label=r"cross-coupling $q$ ($k_{yz} = -k_{zy} = q$)")
plt.show()
smap

# %%
c_bearing = rotor.bearings[0].params["cyy"]
first_forward = next(c for c in critical if c.whirl == "forward")
print(f"estimate of the threshold: q = c omega = {c_bearing:.4g} x {first_forward.speed:.3g} = "
      f"{c_bearing * first_forward.speed:.3g}")
unstable = ~np.isnan(smap.onset_speeds)
print(f"stable up to speed 50 for q <= {smap.values[~unstable].max():g}; unstable from q = "
      f"{smap.values[unstable].min():g}")

# %% [markdown]
# Small $q$ is absorbed by the bearing damping. The threshold is close to the estimate of section 3,
# $q \approx c\,\omega$ for the first forward mode (printed above: about 21); above it the rotor goes
# unstable at a low speed — as soon as the gyroscopic effect has turned the first modes into forward
# and backward whirls (at rest the unequal bearing stiffnesses keep the orbits nearly flat) — and the
# larger $q$, the lower the onset speed. Compare the `crosscoupled` example, whose $q$ grows with speed.
#
# **Try changing** the sign: $k_{yz} = -q$, $k_{zy} = +q$ (factors $-1$ and $+1$). Which whirl direction
# goes unstable now?

# %% [markdown]
# ## 5. Internal shaft damping destabilises forward whirl
#
# Damping *in the shaft material* (Kelvin–Voigt, retardation time $\eta$: `shaft.internal_damping`) acts
# on the strain rate seen in the **rotating** shaft. In the fixed frame it adds $\eta K$ to $C$ and a
# skew, *circulatory* stiffness $\Omega\,\eta\,K_{\mathrm{circ}}$. A forward whirl at frequency $\omega$ is
# seen by the shaft at $\omega - \Omega$: below a critical speed ($\Omega < \omega$) the internal damping
# damps it, above ($\Omega > \omega$) it drives it. Bearing damping pushes the onset a little beyond the
# critical speed.

# %%
damped_shaft = with_parameter(rotor, "shaft.internal_damping", 0.05)
internal = rz.stability(damped_shaft, max_speed=50.0, count=51, terms=8)
print(internal)
describe(internal)

# %% [markdown]
# The onset is reported on a high Campbell branch number (printed above) although it is a low mode:
# its *mode* number in the report — the position in ascending frequency at the onset speed, as in
# `rz.modal` — is what `describe` also finds.
# The reason is printed above: internal damping adds $\eta K$ to $C$, damping proportional to
# stiffness, so every mode with $\omega \gtrsim 2/\eta$ (here 40) is **overdamped** — its eigenvalues are
# real, its "frequency" 0 — and those branches come first in ascending frequency at speed 0. Counted
# among the oscillating modes it is the lowest one at speed 0 (the frequency printed), and at the onset
# it whirls forward at a frequency close to the forward critical speed of the same rotor without
# internal damping:

# %%
forward = next(c for c in critical if c.whirl == "forward")
print(f"onset whirl frequency {internal.frequency:.4g}; forward critical speed without internal damping "
      f"{forward.speed:.4g}")

# %% [markdown]
# **Try changing** $\eta$ (0.01, 0.1) and the bearing damping: does the onset move? Then make the
# bearings isotropic ($k_{zz} = k_{yy}$): anisotropic supports are known to *raise* the onset speed.
#
# **Why?** Bearing damping stabilises every mode at every speed, yet internal (shaft) damping destabilises
# forward whirl above the critical speed. What is the difference between the two? Answer in two or three
# sentences below.

# %% [markdown] tags=["written-answer"]
# Bearing damping acts on the absolute velocity of the journal, which is fixed in space, so it always
# removes energy from any whirl. Internal damping acts on the strain rate in the *rotating* shaft, which
# sees a forward whirl at the relative frequency $\omega - \Omega$: below the critical speed
# ($\Omega < \omega$) it still opposes the motion, above it ($\Omega > \omega$) the shaft turns faster than
# the orbit and the damping force points along the motion, feeding energy from the spin into the whirl
# (the circulatory term $\Omega\,\eta\,K_{\mathrm{circ}}$). Backward whirl is always seen at
# $\omega + \Omega > 0$ and stays damped.

# %% [markdown]
# ## 6. Exercises

# %% [markdown]
# **Exercise 1.** Write `zeta_from_delta(delta)`, the damping ratio recovered from a log decrement by
# inverting $\delta = 2\pi\zeta/\sqrt{1-\zeta^2}$, and apply it to critical speed 3 of Table 1
# (`critical[2].log_decrement`). The check also uses decrements of its own.

# %% tags=["exercise-starter"]
def zeta_from_delta(delta):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson06
lesson06.ex1(zeta_from_delta)

# %% tags=["exercise-solution"]
def zeta_from_delta(delta):
    return delta / np.sqrt(4 * np.pi**2 + delta**2)

print(zeta_from_delta(critical[2].log_decrement), critical[2].damping_ratio)

# %% [markdown]
# **Exercise 2.** Write `onset_for(q)`: give both bearings of Lee's rotor the constant cross-coupling $q$
# ($k_{yz} = q$, $k_{zy} = -q$), run `rz.stability` up to speed 50 with `count=51, terms=8`, and return the onset
# speed (`None` when the rotor stays stable up to 50, as `rz.stability` reports it). Compare `onset_for(40.0)` with
# the stability map of section 4; the check tries other values of $q$, one of them small.

# %% tags=["exercise-starter"]
def onset_for(q):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson06.ex2(onset_for)

# %% tags=["exercise-solution"]
def onset_for(q):
    coupled = rotor
    for i in range(2):
        coupled = coupled.with_bearing(i, kyz=q, kzy=-q)
    return rz.stability(coupled, max_speed=50.0, count=51, terms=8).onset_speed

print(onset_for(40.0), smap.onset_speeds[int(np.argmin(np.abs(smap.values - 40.0)))])

# %% [markdown]
# **Exercise 3.** Internal damping alone, on a symmetric rotor, goes unstable exactly at the forward critical
# speed. Write `internal_onset(k)`: make both bearings isotropic ($k_{yy} = k_{zz} = k$) and undamped
# ($c_{yy} = c_{zz} = 0$), set `shaft.internal_damping` to 0.01 with `with_parameter`, and return
# `rz.stability(..., max_speed=10, count=41).onset_speed` (N = 10). Try $k = 407.4$; the check tries a second $k$
# and compares with the forward critical speed.

# %% tags=["exercise-starter"]
def internal_onset(k):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson06.ex3(internal_onset)

# %% tags=["exercise-solution"]
def internal_onset(k):
    iso = rotor
    for i in range(2):
        iso = iso.with_bearing(i, kyy=k, kzz=k, cyy=0.0, czz=0.0)
    iso = with_parameter(iso, "shaft.internal_damping", 0.01)
    return rz.stability(iso, max_speed=10.0, count=41).onset_speed

print(internal_onset(407.4))

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 4 (Eq. 29; instabilities as eigenvalues with positive real
#   part) and Table 1 (log decrements at the critical speeds).
# * D. W. Childs, *Turbomachinery Rotordynamics* (Wiley, 1993), ch. 3: cross-coupled stiffness and
#   half-frequency whirl. M. I. Friswell et al., *Dynamics of Rotating Machines* (CUP, 2010), §5.8:
#   internal (rotating) damping.
# * theory: [energies](../docs/theory/energies.md), [state_space](../docs/theory/state_space.md), [stability](../docs/theory/stability.md); `help(rz.stability)`, `help(rz.stability_map)`, `help(ritzedu.model.edit)`.
# * Next: [lesson 07](07_convergence_and_basis_families.ipynb), convergence and the basis families.
