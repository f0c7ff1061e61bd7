# %% [markdown]
# # Lesson 10 — Writing your own bearing plugin
#
# **What this lesson covers.** ritzedu's bearings are plugins: small classes behind one interface,
# found through Python *entry points*. You will read the interface, walk through the example plugin in
# `plugins/ritzedu-journal` (a short plain journal bearing, installed with the course environment), write
# a small bearing model in this notebook, check it the way ritzedu does, register it for this session
# with `rz.registry.register`, and use it in a stability analysis — where it reproduces the
# `crosscoupled` example of lesson 06.

# %%
from importlib import metadata

import numpy as np
import ritzedu as rz
from ritzedu.bearings import BearingModel, Parameter
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # small dense eigenproblems: one BLAS thread is fastest

print("installed bearing models:", rz.bearings.available())

# %% [markdown]
# ## 1. What a bearing model is
#
# A bearing at $x_b$ exerts on the shaft (theory: [energies](../docs/theory/energies.md), the virtual work of Eq. (6))
#
# $$F_y = -(k_{yy}v + k_{yz}w + c_{yy}\dot v + c_{yz}\dot w),\qquad
#   F_z = -(k_{zy}v + k_{zz}w + c_{zy}\dot v + c_{zz}\dot w),$$
#
# which the assembler adds to $K$ and $C$ as $k_{ij}\,\psi(x_b)\psi(x_b)^T$ blocks (Eqs. (20), (21)). So a
# model only has to answer one question: *what are the $2\times 2$ matrices*
# $K = \begin{bmatrix}k_{yy}&k_{yz}\\k_{zy}&k_{zz}\end{bmatrix}$ *and* $C$ *at spin speed $\Omega$?* That is
# the abstract method `coefficients(speed)` of `BearingModel`. Everything else is declared:
# `name`, `description`, `speed_dependent`, and the `parameters`, each a `Parameter(name, meaning,
# kind, default, minimum, maximum)`. The built-in `linear` model shows the pattern:

# %%
linear = rz.bearings.get_model("linear")
print(linear.name, "-", linear.description, "| speed dependent:", linear.speed_dependent)
for p in linear.parameters:
    print(f"  {p.name:4s} kind={p.kind:10s} default={p.default!s:5s} unit {p.si_unit:6s} {p.meaning}")

# %% [markdown]
# The *kind* is what lets ritzedu convert SI model files (stiffness scaled by $L^3/EI$, damping by
# $L^3/(\tau EI)$, speed by $\tau$; theory: [scaling](../docs/theory/scaling.md)), and the declared ranges are what turn a typo into a clear
# error rather than a silently wrong rotor.
#
# ## 2. The example plugin: `plugins/ritzedu-journal`
#
# A plugin is an ordinary Python distribution. Its `pyproject.toml` holds the one line that makes it a
# plugin — an entry point in the group `ritzedu.bearings`, `NAME = "module:Class"`:
#
# ```toml
# [project.entry-points."ritzedu.bearings"]
# short-journal = "ritzedu_journal:ShortJournal"
# ```
#
# The course environment installs it (`environment.txt` has the line `-e plugins/ritzedu-journal`), so
# the installed distribution's metadata carries that entry point — which is all ritzedu's registry reads:

# %%
journal_dist = metadata.distribution("ritzedu-journal")
print(journal_dist.metadata["Name"], journal_dist.version)
for ep in journal_dist.entry_points:
    print(f"  [{ep.group}] {ep.name} = {ep.value}")

# %% [markdown]
# The physics lives in plain functions (`short_bearing.py`: Sommerfeld number, eccentricity,
# load-frame coefficients — testable on their own); `model.py` is the thin `BearingModel` class around
# them. It is an installed package, so we import it like any other, and call it directly:

# %%
from ritzedu_journal import ShortJournal

print("the registry finds the same class:", rz.bearings.get_model("short-journal") is ShortJournal)
for p in ShortJournal.parameters:
    print(f"  {p.name:17s} kind={p.kind:13s} default={p.default!s:5s} {p.meaning}")
journal = ShortJournal(diameter=0.08, length=0.03, clearance=1e-4, viscosity=0.12, load=100.0)
unit = 100.0 / 1e-4                                   # W / c
for speed in (2.0, 10.0, 50.0):
    K, C = journal.coefficients(speed)
    print(f"speed {speed:4.0f}: eccentricity ratio {journal.eccentricity(speed):.3f},  K / (W/c) =",
          np.round(K / unit, 3).tolist())

# %% [markdown]
# As the speed rises the journal lifts towards the centre (the eccentricity ratio falls) and the
# stiffness is **not symmetric**: the cross terms $k_{yz}$, $k_{zy}$ are as large as the direct ones and
# $k_{yz} \ne k_{zy}$ — the oil film's cross-coupling that drives oil whirl (lesson 06). `speed_dependent = True` tells ritzedu to ask again
# at every speed.
#
# ## 3. Writing a model in this notebook
#
# Our model: a bearing whose fluid swirls at a fraction $f$ of the spin speed. Damping acts on the
# journal's velocity *relative to the swirling fluid*, $c\,(\dot{\mathbf r} - f\Omega\,\mathbf e_x\times\mathbf r)$,
# which gives direct stiffness $k$, damping $c$ and the cross-coupling $k_{yz} = -k_{zy} = f\,c\,\Omega$.
# With $f = 1/2$ this is exactly the `crosscoupled` example of lesson 06 (there given as a table).

# %%
class SwirlBearing(BearingModel):
    '''Isotropic bearing with fluid swirl: k_yz = -k_zy = f c Omega (dimensionless).'''

    name = "swirl"
    description = "isotropic k and c with cross-coupling f c Omega from a swirling fluid"
    speed_dependent = True
    parameters = (
        Parameter("k", "direct stiffness", "stiffness", minimum=0.0),
        Parameter("c", "direct damping", "damping", minimum=0.0),
        Parameter("swirl", "fluid swirl ratio f (fluid speed / spin speed)", "dimensionless",
                  default=0.5, minimum=0.0, maximum=1.0),
    )

    def coefficients(self, speed):
        k, c, f = self.params["k"], self.params["c"], self.params["swirl"]
        q = f * c * speed
        return np.array([[k, q], [-q, k]]), np.array([[c, 0.0], [0.0, c]])

bearing = SwirlBearing(k=100.0, c=1.0)
print(bearing, "\nK(20) =", bearing.coefficients(20.0)[0].tolist())

# %% [markdown]
# ## 4. Checking it the way ritzedu does
#
# When ritzedu loads a plugin it checks that it subclasses `BearingModel` and runs its smoke test
# `check_contract()` (two finite $2\times2$ arrays at two speeds). The declared parameters are checked
# on every construction — names, required values, ranges:

# %%
SwirlBearing.check_contract()
print("contract: ok")
for bad in ({"k": 100.0, "c": 1.0, "swirl": 2.0}, {"k": 100.0, "cc": 1.0}, {"k": 100.0}):
    try:
        SwirlBearing(**bad)
    except rz.errors.ModelError as err:
        print("ModelError:", err)

# %% [markdown]
# ## 5. Registering it
#
# For a distribution, the entry point above is the registration: in your own `pyproject.toml` you would
# write
#
# ```toml
# [project.entry-points."ritzedu.bearings"]
# swirl = "my_bearings:SwirlBearing"
# ```
#
# and `pip install` it; pip writes that line into the `.dist-info` folder, where `importlib.metadata` —
# and so ritzedu's registry — finds it in every later session. For a model defined in a notebook there is
# nothing to install: `rz.registry.register(kind, name, obj)` adds it to the registry for this session
# only (kind `"bearings"` or `"bases"`). ritzedu runs the same load-time checks on it as on an installed
# plugin, and `ritzedu bearings` run in this process lists it.

# %%
rz.registry.register("bearings", "swirl", SwirlBearing)
print("installed bearing models:", rz.bearings.available())
print("lookup gives our class:", rz.bearings.get_model("swirl") is SwirlBearing)

# %% [markdown]
# A misspelt name gets the list of what is available (and a broken plugin is skipped with a warning
# naming its distribution, never breaking ritzedu):

# %%
try:
    rz.bearings.get_model("swril")
except rz.errors.RegistryError as err:
    print("RegistryError:", err)

# %% [markdown]
# ## 6. Using it
#
# The registered name works everywhere a bearing model does: in `Bearing(...)`, in TOML model files
# (`model = "swirl"`), in every analysis. Replace the tabulated bearings of the `crosscoupled` rotor by
# ours with $f = 1/2$: the onset of instability must be the same.

# %%
cc = rz.load("crosscoupled")
ours = cc.replace(bearings=tuple(rz.Bearing(b.x, "swirl", {"k": 100.0, "c": 1.0}) for b in cc.bearings),
                  name="swirl rotor")
mine = rz.stability(ours, max_speed=60.0, count=61, terms=8)
table = rz.stability(cc, max_speed=60.0, count=61, terms=8)
print(mine.summary())
print("crosscoupled example, tabulated:", table.summary())
assert np.isclose(mine.onset_speed, table.onset_speed, rtol=1e-8)
print(rz.dumps(ours).split("[[bearings]]")[1])

# %% [markdown]
# **Try changing** the swirl ratio $f$ to 0.3 and 0.45: the onset speed is the forward whirl frequency
# divided by $f$.
#
# **Why?** Why is the onset speed the forward whirl frequency divided by $f$, whatever the damping $c$?
# Answer below (hint: energy in per cycle $\propto f c\Omega$, energy out $\propto c\,\omega$).

# %% [markdown] tags=["written-answer"]
# On a forward circular whirl of frequency $\omega$ and radius $r$ the swirl bearing's force is
# $c$ times the journal's velocity relative to the fluid, $(\omega - f\Omega)\,r$. The work it does per
# cycle is therefore proportional to $c\,(\omega - f\Omega)$: negative (damping) while $f\Omega < \omega$
# and positive (driving) once $f\Omega > \omega$. The onset is where it changes sign,
# $\Omega = \omega / f$; $c$ multiplies both the energy fed in and the energy taken out, so it cancels,
# and the unstable mode whirls at $\omega = f\,\Omega$ at the onset.

# %% [markdown]
# ## 7. Exercises

# %% [markdown]
# **Exercise 1.** Write a bearing model `Spring` (a `BearingModel` subclass, `name = "spring"`) with one required
# stiffness parameter `k` and no damping: $K = k I$, $C = 0$. Create `spring = Spring(k=50.0)`. The check builds
# more springs from your class, with stiffnesses of its own.

# %% tags=["exercise-starter"]
spring = ...  # your code here: the class, then the instance

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson10
lesson10.ex1(spring)

# %% tags=["exercise-solution"]
class Spring(BearingModel):
    name = "spring"
    description = "isotropic spring, no damping"
    parameters = (Parameter("k", "stiffness", "stiffness", minimum=0.0),)

    def coefficients(self, speed):
        return self.params["k"] * np.eye(2), np.zeros((2, 2))

spring = Spring(k=50.0)

# %% [markdown]
# **Exercise 2.** Write `stability_with_swirl(f)`: give the `crosscoupled` rotor's bearings the registered `swirl`
# model (`k = 100`, `c = 1`, swirl ratio `f`) and return `rz.stability(..., max_speed=60, count=61, terms=8)`.
# Look at `stability_with_swirl(0.4)`; the check runs two ratios and compares the whirl ratio at the onset
# with $f$.

# %% tags=["exercise-starter"]
def stability_with_swirl(f):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson10.ex2(stability_with_swirl)

# %% tags=["exercise-solution"]
def stability_with_swirl(f):
    swirling = cc.replace(bearings=tuple(rz.Bearing(b.x, "swirl", {"k": 100.0, "c": 1.0, "swirl": f})
                                         for b in cc.bearings))
    return rz.stability(swirling, max_speed=60.0, count=61, terms=8)

print(stability_with_swirl(0.4).summary())

# %% [markdown]
# **Exercise 3.** SI model files are converted by the declared kinds. Write `dimensionless(k, c, length, EI, tau)`
# returning `{"k": ..., "c": ...}`, the dimensionless stiffness and damping of a bearing with $k$ in N/m and
# $c$ in N s/m, by hand (theory: [scaling](../docs/theory/scaling.md)). Try $L = 0.6$ m, $EI = 6.4\cdot10^4$ N m²,
# $\tau = 0.0016$ s, $k = 2\cdot10^7$ N/m, $c = 800$ N s/m and compare with
# `SwirlBearing.from_si({"k": 2e7, "c": 800.0}, rz.Scales(tau, length, flexural_rigidity))`. The check
# converts a second machine too.

# %% tags=["exercise-starter"]
def dimensionless(k, c, length, EI, tau):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson10.ex3(dimensionless)

# %% tags=["exercise-solution"]
def dimensionless(k, c, length, EI, tau):
    return {"k": k * length**3 / EI, "c": c * length**3 / (tau * EI)}

print(dimensionless(2e7, 800.0, 0.6, 6.4e4, 0.0016))
print(SwirlBearing.from_si({"k": 2e7, "c": 800.0}, rz.Scales(tau=0.0016, length=0.6, flexural_rigidity=6.4e4)))

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 2 (Eq. 6: bearing virtual work, all four cross terms allowed)
#   and Eqs. (20)–(21).
# * `plugins/ritzedu-journal/README.md` (the full walk-through, its tests against a direct Reynolds
#   solution); F. W. Ocvirk, NACA TN 2808 (1952); D. W. Childs, *Turbomachinery Rotordynamics* (1993), ch. 3.
# * Python Packaging User Guide, *Entry points specification*; `help(ritzedu.registry)`,
#   `help(ritzedu.bearings.BearingModel)`.
# * Next: [lesson 11](11_writing_a_basis_family.ipynb) — writing your own basis family.
