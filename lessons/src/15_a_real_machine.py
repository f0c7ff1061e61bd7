# %% [markdown]
# # Lesson 15 — A real machine: ROSS's compressor, its bases, its Campbell diagram and its unbalance response
#
# **What this lesson covers.** The paper's rotor is a uniform shaft. A real machine is not: its shaft
# steps up and down along its length, is bored hollow and carries impeller hubs, and its bearings and
# seals change their stiffness and damping with speed. Here we load a real compressor rotor from a model
# file, look at it, see what its steps do to the convergence of the Ritz series (theory:
# [sections](../docs/theory/sections.md)), read its Campbell diagram with speed-dependent bearings and seals, and
# compute its unbalance response at an impeller, in rpm and micrometres.
#
# The machine is the compressor example that ships with [ROSS](https://github.com/petrobras/ross), an
# open-source rotordynamics package (Apache-2.0): `ross/tests/data/compressor_example.toml`, 91 shaft
# elements on 55 nodes, 7 impeller disks, 2 fluid-film bearings and 12 seals, each a table of its
# coefficients against speed. ritzedu reads ROSS's file itself (`rz.load(path)`; the map is stated in
# `ritzedu.model.ross` and compared with ROSS in [validation: ROSS](../docs/validation/ross.md)); the file comes with ROSS,
# which the lessons' environment installs.
#
# **Prerequisites:** lessons 05 (Campbell diagram), 07 (convergence and basis families), 09 (unbalance
# response) and 14 (SI units).

# %%
import warnings
import numpy as np
import matplotlib.pyplot as plt
import ritzedu as rz
from ritzedu.model.ross import example_file
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # small dense eigenproblems: one BLAS thread is fastest

# %% [markdown]
# ## 1. Load the machine and look at it
#
# `rz.load` reads a ROSS rotor file as it reads ritzedu's own model files: each ROSS node's shaft
# elements become one *section* (several elements on one node: one section with layers, the base
# annulus first, then sleeves), disks stay disks, bearings and seals become `tabulated` supports. The
# SI model is then scaled to the dimensionless model of lessons 01–09 by its *reference section*, the
# first one.

# %%
path = example_file("compressor_example.toml")
with warnings.catch_warnings():
    warnings.simplefilter("ignore")            # ROSS's axial coefficients are dropped, with a warning
    machine = rz.load(path)
L = machine.scales.length
sections = machine.shaft.sections
print(f"{path.name}: L = {L:.4f} m, tau = {machine.scales.tau * 1e3:.3f} ms, kappa' = {machine.shaft.kappa_prime:.1f}")
print(f"{len(sections)} sections ({sum(len(s.layers) > 1 for s in sections)} with a sleeve), "
      f"{len(machine.shaft.breaks)} steps, {len(machine.disks)} disks")
outer = [d * L * 1e3 for s in sections for d in s.layers[0].outer]
print(f"base diameters from {min(outer):.0f} to {max(outer):.0f} mm")
for b in machine.bearings:
    print(f"{b.role:8s} {b.name!r:13s} at {b.x * L:.3f} m, model {b.model!r}")

# %%
ax = machine.plot(si=True)
ax.set_title("ROSS's compressor (diameters exaggerated)")
plt.show()

# %% [markdown]
# The drawing is made from the model itself (`rotor.plot()`, i.e. `ritzedu.plotting.rotor.plot_rotor`):
# what you see is what the matrices integrate. Across the shaft, four dimensionless functions carry the
# cross-section into the energies of lesson 01 (theory: [sections](../docs/theory/sections.md)), each a sum over the
# layers $k$ of the section that contains $x$:
#
# $$\begin{aligned}m(x) &= \sum_k \frac{\rho_k A_k}{\rho_\mathrm{ref} A_\mathrm{ref}}, &
#   j(x) &= \sum_k \frac{\rho_k I_k}{\rho_\mathrm{ref} A_\mathrm{ref} L^2}, \\
#   e(x) &= \sum_k \frac{E_k I_k}{E_\mathrm{ref} I_\mathrm{ref}}, &
#   s(x) &= \sum_k \frac{\kappa_k G_k A_k L^2}{E_\mathrm{ref} I_\mathrm{ref}}:\end{aligned}$$
#
# mass, rotary inertia, bending and shear stiffness per unit length. They replace the constants
# $(1, r^2/4, 1, \kappa')$ of the uniform shaft inside the integrals of Eqs. (8)–(15), so that, for
# instance, $K_{\alpha\alpha} = \int_0^1 e\,\phi_i'\phi_j'\,dx + \int_0^1 s\,\phi_i\phi_j\,dx$.
# `shaft.properties(x)` evaluates them:

# %%
x = np.linspace(0.0, 1.0, 2001)
props = machine.shaft.properties(x)
fig, ax = plt.subplots(figsize=(8, 3))
ax.semilogy(x * L, props.bending, label="bending stiffness e(x)")
ax.semilogy(x * L, props.mass, label="mass m(x)")
ax.set(xlabel="X (m)", ylabel="relative to section 0", title="section properties along the shaft")
ax.legend(); ax.grid(alpha=0.3, which="both")
plt.show()

# %% [markdown]
# ROSS models the impellers' hubs as sleeves of a material with almost no stiffness ($E = G = 6894.75$
# Pa): they add mass $m(x)$ but no bending stiffness $e(x)$, which is why the mass steps up under the
# impellers where the stiffness does not. At every step $e$ and $s$ jump.
#
# **Try changing** the model: `ritzedu convert` writes it as a ritzedu SI file (run
# `!ritzedu convert {path} -o compressor.toml` in a cell), which you can edit and `rz.load`. Give the
# hub sleeves a real Young's modulus and watch $e(x)$.
#
# ## 2. What a step does to the Ritz series
#
# Across a step the bending moment $e\,\phi'$ and the shear force $s\,(v' - \alpha)$ are continuous,
# but $e$ and $s$ jump — so the curvature $\phi'$ and the shear strain jump, and the exact mode has a
# *kink* in $\phi$ and in $v'$ at every step, as it has at a bearing or a disk (lesson 07). A global
# smooth basis (`legendre`, `free-free-eb`, the beam-mode families) can only approach a kink
# algebraically: the series of Eq. (7) still converge, but slowly. `piecewise-legendre` puts an element
# boundary at every step (and at every disk, bearing and seal) and converges exponentially once each
# element has a few functions — on this machine, with its many stations, only at large $N$.
#
# We compare the first six whirl frequencies at 1000 rad/s against `piecewise-legendre` at $N = 160$.

# %%
speed = rz.rad_per_s(1000)
reference = rz.modal(rz.assemble(machine, "piecewise-legendre", 160), speed=speed).frequencies[:6]
runs = {"piecewise-legendre": (100, 150), "legendre": (20, 40, 60), "free-free-eb": (20, 40),
        "rotor-modes": (10, 20, 30)}
errors = {}
for family, terms in runs.items():
    errors[family] = [np.max(np.abs(rz.modal(rz.assemble(machine, family, n), speed=speed).frequencies[:6]
                                    / reference - 1)) for n in terms]
    print(f"{family:20s}", "  ".join(f"N={n}: {e:.1e}" for n, e in zip(terms, errors[family])))
gains = np.array(errors["rotor-modes"][:-1]) / np.array(errors["rotor-modes"][1:])
print("rotor-modes: each ten more terms gain a factor of", " and ".join(f"{g:.0f}" for g in gains))
try:
    rz.assemble(machine, "piecewise-legendre", 40)
except rz.errors.BasisError as err:
    print(err)

fig, ax = plt.subplots(figsize=(6, 4))
for family, terms in runs.items():
    ax.semilogy(terms, errors[family], "o-", label=family)
ax.set(xlabel="N (terms per field)", ylabel="largest relative error, first 6 frequencies",
       title="compressor at 1000 rad/s")
ax.legend(); ax.grid(alpha=0.3, which="both")
plt.show()

# %% [markdown]
# Read it as lesson 07 taught. The global families are cheap and about half a percent off at $N = 20$,
# but then gain less than a factor of two per twenty terms: the kinks hold them back. The piecewise family
# needs one vertex function per element boundary before it has any interior functions (this machine has
# 50 elements: `rz.assemble(machine, "piecewise-legendre", 40)` says so), and then its error falls in
# bursts, each time every element gains a degree — from about 1e-3 to 1e-7 between $N = 100$ and
# $N = 150$. For a quick Campbell diagram a global family at $N = 40$ is good to a few tenths of a
# percent; for numbers to quote, use the piecewise family (or
# `--estimate`, lesson 07). The table for a smaller stepped rig is in the theory page [sections](../docs/theory/sections.md), and the
# built-in example `stepped_rig` (7 sections and a sleeve, exercises 2 and 3) shows the same in a
# fraction of the time.
#
# A family built for such machines is `rotor-modes` (the last row): the rotor's own modes at rest
# (computed once from a fine piecewise model, here about 500 functions per field, a few seconds) with
# static corrections at the bearings, seals and disks. It carries every kink in its functions, so a few
# tens of terms suffice where the piecewise family needs a hundred and fifty. Its first functions are
# the corrections at the stiff stations (the two bearings and the balance-piston seal), then the modes;
# the corrections at the eleven soft seals, ten to a thousand times softer than the bearings, come only
# after the first eight modes, since a soft support barely changes the low modes (the family's
# docstring, `help(ritzedu.assembly.rotor_modes)`, has the rule and the table). So $N = 10$ is already
# a few parts in ten thousand off, and the next ten terms gain a factor of about sixty, the ten after
# them about twenty. On `stepped_rig` it does better still at $N = 10$ (exercise 2 measures it).
#
# **Try changing** the speed, or add `"timoshenko"` and `"eb-modes"` to `runs`. Then run the same
# comparison on `rz.load("stepped_rig")` with terms up to 50.
#
# ## 3. The Campbell diagram with speed-dependent bearings and seals
#
# Every bearing and seal is a table of its eight coefficients against speed (the model `tabulated`,
# with ROSS's spline). The fluid-film bearings stiffen with speed, and the seals' cross-coupled
# stiffness $k_{yz}$ grows with it (in this file $k_{zy} = k_{yz}$, a symmetric coupling; the
# destabilising term of lesson 06 is the skew part, $k_{yz} = -k_{zy}$). One bearing and one seal:

# %%
bearing, seal = machine.bearings[0], next(b for b in machine.bearings if b.role == "seal")
scale = machine.scales.flexural_rigidity / L**3          # N/m per unit of dimensionless stiffness
print(f"speed (rad/s)   {bearing.name}: k_yy, k_yz (MN/m)    {seal.name}: k_yy, k_yz (MN/m)")
for w in (400, 800, 1200, 1600):
    Omega = rz.rad_per_s(w).dimensionless(machine.scales.tau)       # Omega = omega tau
    Kb, _ = bearing.model_instance().coefficients(Omega)
    Ks, _ = seal.model_instance().coefficients(Omega)
    print(f"{w:13d}   {Kb[0, 0] * scale / 1e6:12.1f} {Kb[0, 1] * scale / 1e6:8.2f}"
          f"   {Ks[0, 0] * scale / 1e6:18.2f} {Ks[0, 1] * scale / 1e6:8.2f}")

# %% [markdown]
# Every speed of the Campbell diagram (lesson 05) then has its own $K(\Omega)$ and $C(\Omega)$ in
# Eq. (16): the branches bend with the supports, not only with the gyroscopic terms. Speeds may be given
# in units (`rz.rad_per_s`, `rz.rpm`, or a string such as `"1500rad/s"`).

# %%
system = rz.assemble(machine, "legendre", 40)
diagram = rz.campbell(system, max_speed="1500rad/s", count=26)
critical = diagram.critical_speeds()
ax = diagram.plot(max_frequency=25.0, units="rpm")        # max_frequency stays dimensionless
ax.set_title("compressor: Campbell diagram (legendre, N = 40)")
plt.show()
print(critical)
print("critical speeds in Hz:", np.round(critical.speeds_in("Hz"), 1))
# the branches that are overdamped (zero frequency) at rest and start to whirl below 25 on the plot
lam, grid = np.asarray(diagram.eigenvalues), np.asarray(diagram.speeds)
starts = [int(np.argmax(np.abs(lam[:, k].imag) > 1e-6)) for k in range(lam.shape[1])
          if abs(lam[0, k].imag) < 1e-9 and 1e-6 < lam[:, k].imag.max() < 25.0]
print(f"{len(starts)} branches start to whirl between {machine.scales.rpm(grid[min(starts) - 1]):.0f} and "
      f"{machine.scales.rpm(grid[max(starts)]):.0f} rpm (neighbouring speeds of the grid)")

# %% [markdown]
# The flat pair near 160 Hz ($\Omega \approx 10.5$) is the first bending mode of the shaft on its
# bearings; it crosses the 1X line near 10 000 rpm, a heavily damped backward and a forward critical speed. Their amplification
# factors are small: the bearings damp this mode well (API 684 counts a critical speed with an
# amplification factor below 2.5 as critically damped). The four branches that climb steeply from zero
# between about 4 600 and 5 200 rpm belong to modes that are overdamped at low speed (zero frequency) and start to whirl as the
# supports change with speed; where they cross the 1X line they are still so heavily damped that the
# table does not count them as critical speeds. This is the seals' and bearings' speed dependence at
# work — a Campbell diagram of constant coefficients has no such branches.
#
# **Try changing** `max_speed` to `"2500rad/s"`, or the basis to `piecewise-legendre` at $N = 150$ (a
# minute or so): do the critical speeds move by more than the convergence study promised?
#
# ## 4. Unbalance response at an impeller
#
# Lesson 09's direct route (Eqs. 31–38) with the adaptive sweep: `rz.unbalance_response(system,
# speeds=(a, b))` clusters speeds at every pole of Eq. (37), refines each peak and finds its half-power
# points. Take a residual unbalance $U = m_d e$ of 50 g mm on the middle impeller (disk 3) and look at
# that impeller. (A smaller $N = 20$ keeps the sweep quick: its pole search follows every mode whose
# supports change with speed.)

# %%
impeller = machine.disks[3]
m_impeller = impeller.mass_ratio * machine.scales.flexural_rigidity * machine.scales.tau**2 / L**3   # kg
e = 50e-6 / m_impeller                                                            # m: U = 50 g mm
unbalance = rz.Unbalance.on_disk(machine, 3, eccentricity=e / L)
response = rz.unbalance_response(rz.assemble(machine, "legendre", 20), speeds=("600rad/s", "1400rad/s"),
                                 unbalances=[unbalance], at=impeller.x)
rpm = machine.scales.rpm(response.speeds)
fig, ax = plt.subplots(figsize=(7, 3.5))
for name, plane in (("v", "horizontal"), ("w", "vertical")):
    ax.semilogy(rpm, response.magnitude(impeller.x, name) * L * 1e6, label=f"|{name}| ({plane})")
for c in critical.speeds_in("rpm"):
    ax.axvline(c, color="gray", lw=0.8, ls="--")
ax.set(xlabel="spin speed (rpm)", ylabel="amplitude (micrometres)",
       title=f"{impeller.name} ({m_impeller:.0f} kg): unbalance response, U = 50 g mm")
ax.legend(); ax.grid(alpha=0.3, which="both")
plt.show()
print(response.peaks)
for p in response.peaks["v"] + response.peaks["w"]:
    af = p.amplification_factor
    print(f"|{p.field}|: {p.magnitude * L * 1e6:6.2f} um at {machine.scales.rpm(p.speed):6.0f} rpm"
          + (f", amplification factor {af:.1f}" if af is not None else ", half-power point outside the sweep"))

# %% [markdown]
# One broad peak in each plane just above the forward critical speed (dashed), about two micrometres
# high: the unbalance drives forward whirl, and the well-damped mode amplifies it only about five times. A
# machine running near 10 000 rpm would sit right on it; API 684 then asks for a separation margin or
# for the amplification factor to stay small.
#
# **Try changing** the station (`at=` another impeller, e.g. `machine.disks[6].x`) and the unbalance
# (on the overhung disk 0: `rz.Unbalance.on_disk(machine, 0, ...)`). Which disk's unbalance shows most
# at its own station?
#
# ## 5. Exercises

# %% [markdown]
# **Exercise 1.** Write `shaft_mass_kg(rotor)`: the mass of the shaft of `rotor` (sections and sleeves,
# no disks) in kilograms. Integrate the dimensionless mass per length $m(x)$
# (`rotor.shaft.properties(x).mass`) over $0 \le x \le 1$ — it jumps at the steps, so integrate section by
# section — and multiply by the mass scale $\rho_\mathrm{ref} A_\mathrm{ref} L = \tau^2 E I_\mathrm{ref}/L^3$
# (`rotor.scales`). Apply it to `machine`; the check weighs shafts of its own making.

# %% tags=["exercise-starter"]
def shaft_mass_kg(rotor):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson15
lesson15.ex1(shaft_mass_kg, machine)

# %% tags=["exercise-solution"]
def shaft_mass_kg(rotor):
    edges = np.concatenate(([0.0], rotor.shaft.breaks, [1.0]))
    t, w = np.polynomial.legendre.leggauss(8)           # exact for the quadratic m(x) of a taper
    total = 0.0
    for a, b in zip(edges[:-1], edges[1:]):
        xs = 0.5 * (a + b) + 0.5 * (b - a) * t
        total += 0.5 * (b - a) * np.dot(w, rotor.shaft.properties(xs).mass)
    s = rotor.scales
    return total * s.tau**2 * s.flexural_rigidity / s.length**3

print(f"{shaft_mass_kg(machine):.1f} kg of shaft")

# %% [markdown]
# The next two exercises use the smaller built-in machine `stepped_rig` (a 1.2 m shaft in seven sections
# with an aluminium sleeve, two impellers, an overhung hub and two bearings tabulated against speed),
# which converges at modest $N$:

# %%
rig = rz.load("stepped_rig")
ax = rig.plot(si=True)
plt.show()

# %% [markdown]
# **Exercise 2.** Write `frequency_error(rotor, family, n, speed)`: the largest relative error of the
# first four whirl frequencies of `rotor` at `speed` (`rz.modal(...).frequencies[:4]`) with basis
# `family` and `n` terms, against `piecewise-legendre` with 60 terms. Try it on `rig` with `"legendre"`
# at $N = 20$; the check also runs it on another stepped rotor, at another speed, with other families.
#
# **Why** is `legendre` still far off at $N = 20$ on this rig while `rotor-modes` is close at $N = 10$?
# Answer in two or three sentences below the solution.

# %% tags=["exercise-starter"]
def frequency_error(rotor, family, n, speed):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson15.ex2(frequency_error, rig)

# %% tags=["exercise-solution"]
def frequency_error(rotor, family, n, speed):
    exact = rz.modal(rz.assemble(rotor, "piecewise-legendre", 60), speed=speed).frequencies[:4]
    approx = rz.modal(rz.assemble(rotor, family, n), speed=speed).frequencies[:4]
    return np.max(np.abs(approx / exact - 1))

print(f"legendre, N = 20: {frequency_error(rig, 'legendre', 20, 20.0):.2e}")
print(f"rotor-modes, N = 10: {frequency_error(rig, 'rotor-modes', 10, 20.0):.2e}")

# %% [markdown] tags=["written-answer"]
# At every step of the shaft the bending stiffness $e(x)$ and the shear stiffness $s(x)$ jump while the
# bending moment $e\,\phi'$ and the shear force stay continuous, so the exact mode has a kink (a jump
# of $\phi'$ and of $v'$) there. A global smooth basis (Legendre polynomials) can approach a kink only
# algebraically, so its error falls slowly with $N$. `rotor-modes` is built from the rotor's own modes at
# rest (from a fine piecewise model) plus static corrections at the stations: its functions already carry
# every kink, so a handful of them spans the low modes almost exactly.

# %% [markdown]
# **Exercise 3.** Write `highest_peak_rpm(system, at, low, high)`: run the adaptive unbalance response of
# `system` (the default unbalance on every disk) over the dimensionless speeds `(low, high)`, looking at
# station `at`, and return the speed **in rpm** of the tallest refined peak of $|w|$ there
# (`response.peaks["w"]`, each with `.speed` and `.magnitude`; `system.rotor.scales.rpm`). For the rig,
# use `rz.assemble(rig, "legendre", 12)` between 8 and 20; the check reruns it on other rotors and
# stations.

# %% tags=["exercise-starter"]
def highest_peak_rpm(system, at, low, high):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson15.ex3(highest_peak_rpm)

# %% tags=["exercise-solution"]
def highest_peak_rpm(system, at, low, high):
    response = rz.unbalance_response(system, speeds=(low, high), at=at)
    top = max(response.peaks["w"], key=lambda p: p.magnitude)
    return system.rotor.scales.rpm(top.speed)

print(f"{highest_peak_rpm(rz.assemble(rig, 'legendre', 12), rig.disks[0].x, 8.0, 20.0):.0f} rpm")

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002): the energies (Eqs. 1–6), the Ritz series (Eq. 7) and the direct
#   unbalance response (Eq. 37), which hold for a shaft of any cross-section along $x$.
# * theory: [sections](../docs/theory/sections.md) (sections, layers, reference section, what a step does to the series);
#   [unbalance](../docs/theory/unbalance.md) (the poles of Eq. 37 and the adaptive sweep).
# * API Standard 684, *Rotordynamic Tutorial* (amplification factor and separation margin).
# * ROSS, Rotordynamic Open Source Software (Petrobras; Apache-2.0): its `compressor_example.toml`, read by
#   `ritzedu.model.ross`; [validation: ROSS](../docs/validation/ross.md) compares the two programs on it.
# * Lessons 05 (Campbell diagram), 06 (cross-coupling), 07 (convergence), 09 (unbalance), 14 (SI units).
# * Next: [lesson 12](12_parameter_studies.ipynb), parameter studies with `ritzedu.studies`.
