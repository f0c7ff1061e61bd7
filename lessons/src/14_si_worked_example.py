# %% [markdown]
# # Lesson 14 — A worked example in SI units: a test rig in metres, kilograms and newtons
#
# **What this lesson covers.** Every lesson so far worked in the paper's dimensionless variables. A real
# machine comes in metres, kilograms, newtons and seconds, and its answers are wanted in rpm, Hz and
# micrometres. Here a laboratory test rig is given as an SI model file (`units = "SI"`), loaded with
# `rz.loads`, analysed, and its results converted back — with every conversion written out, so that you
# can see which dimensionless groups carry the physics (theory: [scaling](../docs/theory/scaling.md)).
#
# **Prerequisites:** lessons 01 (the scaling), 05 (critical speeds) and 09 (unbalance response).

# %%
import numpy as np
import matplotlib.pyplot as plt
import ritzedu as rz
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # small dense eigenproblems: one BLAS thread is fastest

# %% [markdown]
# ## 1. The rig, in SI
#
# A solid steel shaft 0.8 m long and 30 mm across, on two rolling-element bearings with pedestals that
# are stiffer vertically ($z$) than horizontally ($y$), and a steel disk 200 mm across and 25 mm thick,
# 0.6 m from the left end. The disk's mass and inertias follow from its size:
# $m = \rho\,\pi D^2 h/4$, $I_p = m D^2/8$, $I_T = m(3D^2/4 + h^2)/12$.

# %%
rho, D, h = 7850.0, 0.200, 0.025                  # kg/m^3, m, m
m_disk = rho * np.pi * D**2 * h / 4
Ip, It = m_disk * D**2 / 8, m_disk * (3 * D**2 / 4 + h**2) / 12
print(f"disk: m = {m_disk:.3f} kg, I_p = {Ip:.5f} kg m^2, I_T = {It:.5f} kg m^2")

RIG = f"""
name = "test rig"
units = "SI"

[shaft]
length = 0.8              # m
diameter = 0.030          # m
youngs_modulus = 2.1e11   # Pa
poisson_ratio = 0.3
density = {rho}           # kg/m^3
shear_coefficient = {10 / 9!r}   # kappa = 10/9, as in the paper's Eq. (5)

[[disks]]
x = 0.6                   # m from the left end
mass = {m_disk!r}         # kg
polar_inertia = {Ip!r}    # kg m^2
transverse_inertia = {It!r}

[[bearings]]
x = 0.05                  # m
model = "linear"
kyy = 2.0e6               # N/m
kzz = 3.0e6
cyy = 200.0               # N s/m
czz = 200.0

[[bearings]]
x = 0.75
model = "linear"
kyy = 2.0e6
kzz = 3.0e6
cyy = 200.0
czz = 200.0
"""
rig = rz.loads(RIG)
rig.scales

# %% [markdown]
# ## 2. The dimensionless groups, by hand
#
# `rz.loads` turned the SI file into the dimensionless model of lessons 01–09. The scales (Eq. 5 and the
# scaling of lesson 01) are
#
# $$\tau = \sqrt{\frac{\rho A L^4}{E I}},\quad \kappa' = \frac{\kappa G A L^2}{E I},\quad r = \frac{2}{L}\sqrt{\frac{I}{A}},$$
#
# $$\mu_d = \frac{m}{\rho A L},\quad r_L = \frac{1}{L}\sqrt{\frac{I_p}{m}},\quad r_T = \frac{1}{L}\sqrt{\frac{I_T}{m}},$$
#
# $$\bar k = k\,\frac{L^3}{E I},\qquad \bar c = c\,\frac{L^3}{\tau\,E I},\qquad \bar x = \frac{X}{L}.$$
#
# Let us compute each from the SI numbers and compare with what ritzedu made of the file:

# %%
L, d, E, nu, kappa = 0.8, 0.030, 2.1e11, 0.3, 10 / 9
A, I = np.pi * d**2 / 4, np.pi * d**4 / 64
EI, G = E * I, E / (2 * (1 + nu))
tau = np.sqrt(rho * A * L**4 / EI)
by_hand = {
    "tau (s)": (tau, rig.scales.tau),
    "kappa'": (kappa * G * A * L**2 / EI, rig.shaft.kappa_prime),
    "r": (2 * np.sqrt(I / A) / L, rig.shaft.radius),
    "mu_d": (m_disk / (rho * A * L), rig.disks[0].mass_ratio),
    "r_L": (np.sqrt(Ip / m_disk) / L, rig.disks[0].polar_gyration),
    "r_T": (np.sqrt(It / m_disk) / L, rig.disks[0].transverse_gyration),
    "x_d": (0.6 / L, rig.disks[0].x),
    "k_yy": (2.0e6 * L**3 / EI, rig.bearings[0].params["kyy"]),
    "k_zz": (3.0e6 * L**3 / EI, rig.bearings[0].params["kzz"]),
    "c_yy": (200.0 * L**3 / (tau * EI), rig.bearings[0].params["cyy"]),
}
for name, (hand, model) in by_hand.items():
    print(f"{name:8s} by hand {hand:12.6g}   ritzedu {model:12.6g}")
    assert np.isclose(hand, model, rtol=1e-12)

# %% [markdown]
# Read them as a designer would: $\kappa' \approx 5000$ says the shaft is slender (shear matters
# little, lesson 01); $\mu_d > 1$ — the disk outweighs the shaft; $\bar k \sim 100$ — the bearings
# are soft compared with the shaft's bending stiffness $EI/L^3$, so the lowest modes will be the
# shaft moving on its bearings, and $\bar c < 1$ — lightly damped.
#
# ## 3. Critical speeds in rpm and Hz
#
# A dimensionless speed $\Omega$ is measured in units of $1/\tau$ rad/s, so
#
# $$\Omega_\text{rad/s} = \frac{\Omega}{\tau},\qquad f_\text{Hz} = \frac{\Omega}{2\pi\tau},\qquad
#   n_\text{rpm} = \frac{60\,\Omega}{2\pi\tau}.$$
#
# The same factors convert whirl *frequencies*. At a critical speed the two coincide (the 1X line).

# %%
system = rz.assemble(rig, "free-free-eb", 10)
critical = rz.campbell(system, max_speed=40.0, count=81).critical_speeds()
print(f"1/tau = {1 / tau:.2f} rad/s per unit of dimensionless speed")
print(" #  Omega (dimensionless)     rad/s        Hz        rpm   whirl     zeta")
for i, c in enumerate(critical):
    print(f"{i + 1:2d}  {c.speed:20.4f}  {c.speed / tau:9.2f}  {c.speed / (2 * np.pi * tau):8.2f}  "
          f"{60 * c.speed / (2 * np.pi * tau):9.0f}   {c.whirl:8s} {c.damping_ratio:.4f}")
rpm_table = [row["speed_rpm"] for row in critical.to_dict()]
assert np.allclose(rpm_table, 60 * critical.speeds / (2 * np.pi * tau))
critical

# %% [markdown]
# The table's own rpm column is the same conversion. The first two critical speeds — the shaft on
# its bearings, backward then forward, split by the horizontal/vertical stiffness difference — lie
# at 3671 and 3968 rpm; a rig that runs to, say, 6000 rpm must cross them.
#
# The conversion also runs the other way. This model carries its scales, so every speed argument
# takes a unit: `rz.rpm(6000)`, `rz.rad_per_s(600)`, `rz.hz(100)` or a string such as `"6000rpm"`
# (`ritzedu modal rig.toml --speed 6000rpm` on the command line). ritzedu turns it into
# $\Omega = \omega\,\tau$ before it computes; a bare number stays dimensionless.

# %%
at_top = rz.modal(system, speed=rz.rpm(6000))
assert np.isclose(at_top.speed, 6000 * 2 * np.pi / 60 * tau)
at_top

# %% [markdown]
# ## 4. Unbalance response in micrometres
#
# Balance quality is given as a residual unbalance $U = m_d\,e$; take $U = 50$ g mm on the disk, i.e. an
# eccentricity $e = U/m_d$. Displacements are scaled by $L$, so $\bar e = e/L$ goes in and
# $|\hat v|\,L$ comes out; multiply by $10^6$ for micrometres.

# %%
U = 50e-3 * 1e-3                      # 50 g mm in kg m
e = U / m_disk                        # m
print(f"eccentricity e = U / m = {e * 1e6:.2f} um  ->  dimensionless e/L = {e / L:.3e}")
unbalance = rz.Unbalance.on_disk(rig, 0, eccentricity=e / L)
top = 1.2 * critical.speeds[1]
response = rz.unbalance_response(system, (0.0, top), unbalances=[unbalance], at=rig.disks[0].x)   # peaks at the disk
rpm = 60 * response.speeds / (2 * np.pi * tau)
um = {name: response.magnitude(rig.disks[0].x, name) * L * 1e6 for name in ("v", "w")}

fig, ax = plt.subplots(figsize=(7, 3.5))
for name in ("v", "w"):
    ax.semilogy(rpm, um[name], label=f"|{name}| at the disk (horizontal)" if name == "v" else f"|{name}| at the disk (vertical)")
for i, c in enumerate(critical.speeds[:2]):
    ax.axvline(60 * c / (2 * np.pi * tau), color="gray", lw=0.8, ls="--")
ax.set(xlabel="spin speed (rpm)", ylabel="amplitude (micrometres)",
       title="test rig: unbalance response at the disk, U = 50 g mm")
ax.legend(loc="lower right"); ax.grid(alpha=0.3, which="both")
plt.show()

print(f"at the disk, x = {rig.disks[0].x:.4g} (X = {rig.disks[0].x * L:.4g} m):")
for p in response.peaks["v"] + response.peaks["w"]:
    print(f"peak of |{p.field}|: {p.magnitude * L * 1e6:8.1f} um at {60 * p.speed / (2 * np.pi * tau):6.0f} rpm"
          f" ({p.speed / (2 * np.pi * tau):5.1f} Hz), {p.magnitude * L / e:5.1f} times e")

# %% [markdown]
# At low speed the amplitude grows like $\Omega^2$ (the load is $m e\,\Omega^2$); well above the
# critical speeds it would settle towards the order of $e$ itself (about 8 µm here), the disk turning
# about its centre of mass. At the critical speeds the amplification of lesson 09 multiplies it to
# hundreds of micrometres: the tallest peaks at the disk are 275.7 µm horizontally ($|v|$, 34 times $e$,
# at the first critical speed) and 635.7 µm vertically ($|w|$, 78 times $e$, at the second).
#
# ## 5. The dimensionless groups at work: a rig twice the size
#
# Scale every length of the rig by 2 (shaft, disk, positions), keep the materials, and scale the bearing
# stiffness by 2 and the damping by 4. Every dimensionless group of section 2 is unchanged — check
# $\bar k = kL^3/EI$: $k \to 2k$, $L^3 \to 8L^3$, $EI \to 16\,EI$ — so the dimensionless model is the
# *same rotor*, with the same $\Omega$ at every critical speed. Only $\tau \propto L$ changes: the big rig
# reaches its critical speeds at half the rpm.

# %%
big = RIG
for old, new in (("length = 0.8 ", "length = 1.6 "), ("diameter = 0.030", "diameter = 0.060"),
                 ("x = 0.6 ", "x = 1.2 "), ("x = 0.05", "x = 0.10"), ("x = 0.75", "x = 1.50"),
                 (f"mass = {m_disk!r}", f"mass = {8 * m_disk!r}"), (f"polar_inertia = {Ip!r}", f"polar_inertia = {32 * Ip!r}"),
                 (f"transverse_inertia = {It!r}", f"transverse_inertia = {32 * It!r}"),
                 ("kyy = 2.0e6", "kyy = 4.0e6"), ("kzz = 3.0e6", "kzz = 6.0e6"),
                 ("cyy = 200.0", "cyy = 800.0"), ("czz = 200.0", "czz = 800.0")):
    assert old in big, old
    big = big.replace(old, new)
big_rig = rz.loads(big)
print(f"tau: {rig.scales.tau:.5f} s -> {big_rig.scales.tau:.5f} s (ratio {big_rig.scales.tau / rig.scales.tau:.3f})")
same = (np.isclose(big_rig.shaft.kappa_prime, rig.shaft.kappa_prime) and np.isclose(big_rig.shaft.radius, rig.shaft.radius)
        and all(np.isclose(a, b) for a, b in zip(big_rig.bearings[0].params.values(), rig.bearings[0].params.values())))
print("the same dimensionless rotor:", same)
big_critical = rz.campbell(rz.assemble(big_rig, "free-free-eb", 10), max_speed=40.0, count=81).critical_speeds()
print("first critical speed:", f"{rpm_table[0]:.0f} rpm (rig) and {big_critical.to_dict()[0]['speed_rpm']:.0f} rpm (twice the size)")
assert same and np.allclose(big_critical.speeds, critical.speeds, rtol=1e-9)

# %% [markdown]
# **Try changing** the bearing stiffness in the SI file (e.g. `kyy = 2.0e7`): which dimensionless group
# moves, and which critical speeds follow it? Then halve the shaft diameter: four groups move at once
# ($\tau$, $\kappa'$, $r$ and $\mu_d$) — which dominates the change in rpm?
#
# **Why** does the rig twice the size reach its critical speeds at half the rpm, although its
# dimensionless model is the same rotor? Say how $\tau$ scales with the size, from its definition.

# %% [markdown] tags=["written-answer"]
# The dimensionless critical speeds $\Omega$ are the same, and a speed in rad/s is $\Omega/\tau$. With
# $\tau = \sqrt{\rho A L^4/(E I)}$, $A \propto d^2$ and $I \propto d^4$, scaling every length by 2 gives
# $\rho A L^4/(EI) \propto d^2 L^4 / d^4 \propto L^2$ (the material unchanged), so $\tau \propto L$ doubles
# and every critical speed in rad/s, Hz or rpm halves. Physically: the mass grows like $L^3$, the bending
# stiffness $EI/L^3$ only like $L$, so the natural frequencies $\sqrt{k/m}$ fall like $1/L$.

# %% [markdown]
# ## 6. Exercises

# %% [markdown]
# **Exercise 1.** Write `to_micrometres(amplitude, rotor)`: a dimensionless displacement amplitude of
# `rotor` (scaled by its length) in micrometres. Apply it to the largest horizontal amplitude at the disk,
# `response.magnitude(rig.disks[0].x, "v")` (the station of section 4's figure and peaks). The check
# converts other amplitudes for rotors of its own, of other lengths.

# %% tags=["exercise-starter"]
def to_micrometres(amplitude, rotor):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson14
lesson14.ex1(to_micrometres, rig, big_rig)

# %% tags=["exercise-solution"]
def to_micrometres(amplitude, rotor):
    return amplitude * rotor.scales.length * 1e6

print(to_micrometres(response.magnitude(rig.disks[0].x, "v").max(), rig))

# %% [markdown]
# **Exercise 2.** Write `first_critical_hz(toml_text)`: load an SI model file with `rz.loads`, assemble it
# with `"free-free-eb"` and $N = 10$, find the critical speeds with `rz.campbell(..., max_speed=40,
# count=81)` and return the first one **in Hz**. Try it on `RIG`; the check also hands it model files of
# its own (stiffer bearings, another shaft).

# %% tags=["exercise-starter"]
def first_critical_hz(toml_text):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson14.ex2(first_critical_hz, RIG)

# %% tags=["exercise-solution"]
def first_critical_hz(toml_text):
    model = rz.loads(toml_text)
    table = rz.campbell(rz.assemble(model, "free-free-eb", 10), max_speed=40.0, count=81).critical_speeds()
    return table.speeds[0] / (2 * np.pi * model.scales.tau)

print(f"{first_critical_hz(RIG):.2f} Hz")

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 2 (the scaling) and Eq. (5).
# * theory: [scaling](../docs/theory/scaling.md); the SI schema in `help(ritzedu.model.io)`.
# * Lessons 05 (critical speeds), 09 (unbalance response, amplification factors).
# * Next: [lesson 15](15_a_real_machine.ipynb), a real machine: ROSS's compressor rotor in SI units.
