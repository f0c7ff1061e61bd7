# %% [markdown]
# # Lesson 10 — Writing your own bearing plugin
#
# **What this lesson covers.** ritzedu's bearings are plugins: small classes behind one interface,
# found through Python *entry points*. You will read the interface, walk through the example plugin in
# `plugins/ritzedu-journal` (a short plain journal bearing), write a small bearing model in this notebook,
# check it the way ritzedu does, register it for this session without installing anything, and use it
# in a stability analysis — where it reproduces the `crosscoupled` example of lesson 06.

# %%
import sys
import tempfile
from pathlib import Path

import numpy as np
import ritzedu as rz
from ritzedu.bearings import BearingModel, Parameter
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # small dense eigenproblems: one BLAS thread is fastest

PLUGIN = Path("..") / "plugins" / "ritzedu-journal"      # the example plugin, next to the lessons
print("installed bearing models:", rz.bearings.available())

# %% [markdown]
# ## 1. What a bearing model is
#
# A bearing at $x_b$ exerts on the shaft (SPEC §2, the virtual work of Eq. (6))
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
# $L^3/(\tau EI)$, speed by $\tau$, SPEC §1), and the declared ranges are what turn a typo into a clear
# error rather than a silently wrong rotor.
#
# ## 2. The example plugin: `plugins/ritzedu-journal`
#
# A plugin is an ordinary Python distribution. Its `pyproject.toml` holds the one line that makes it a
# plugin — an entry point in the group `ritzedu.bearings`, `NAME = "module:Class"`:

# %%
toml = (PLUGIN / "pyproject.toml").read_text()
print(toml[toml.index("[project.entry-points"):].split("\n\n")[0])

# %% [markdown]
# The physics lives in plain functions (`short_bearing.py`: Sommerfeld number, eccentricity,
# load-frame coefficients — testable on their own); `model.py` is the thin `BearingModel` class around
# them. We can import it from the folder without installing it, and call it directly:

# %%
sys.path.insert(0, str(PLUGIN))
from ritzedu_journal import ShortJournal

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
# ## 5. Registering it — the entry point
#
# In your own distribution's `pyproject.toml` you would write
#
# ```toml
# [project.entry-points."ritzedu.bearings"]
# swirl = "my_bearings:SwirlBearing"
# ```
#
# and `pip install` it. What pip does with that line is write it into a file `entry_points.txt` in the
# distribution's `.dist-info` folder, where `importlib.metadata` — and so ritzedu's registry — finds it.
# We can do the same by hand for this session: a `.dist-info` folder in a temporary directory on
# `sys.path`, pointing at the class defined in this notebook (module `__main__`). Then
# `rz.registry.refresh()` lists the entry points again.

# %%
site = Path(tempfile.mkdtemp(prefix="ritzedu-lesson10-"))
info = site / "lesson10_bearings-0.1.dist-info"
info.mkdir()
(info / "METADATA").write_text("Metadata-Version: 2.1\nName: lesson10-bearings\nVersion: 0.1\n")
(info / "entry_points.txt").write_text("[ritzedu.bearings]\nswirl = __main__:SwirlBearing\n")
sys.path.append(str(site))
rz.registry.refresh()

print("installed bearing models:", rz.bearings.available())
print(rz.registry.bearings.entry("swirl"))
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
# divided by $f$ — why? (Energy in per cycle $\propto f c\Omega$, energy out $\propto c\,\omega$.)

# %% [markdown]
# ## 7. Exercises

# %% [markdown]
# **Exercise 1.** Write a bearing model `Spring` (a `BearingModel` subclass, `name = "spring"`) with one required
#         stiffness parameter `k` and no damping: $K = k I$, $C = 0$. Create `spring = Spring(k=50.0)`.

# %% tags=["exercise-starter"]
spring = ...  # your code here: the class, then the instance

# %% tags=["exercise-check"]
if spring is ...:
    print("Exercise 1: not answered yet.")
else:
    assert isinstance(spring, BearingModel), "Spring must subclass ritzedu.bearings.BearingModel"
    type(spring).check_contract()
    K, C = spring.coefficients(3.0)
    assert np.allclose(K, 50.0 * np.eye(2)) and np.allclose(C, 0.0), f"K = {K}, C = {C}"
    assert [p.kind for p in type(spring).parameters] == ["stiffness"], "declare k with kind 'stiffness'"
    print("Exercise 1: correct!")

# %% tags=["exercise-solution"]
class Spring(BearingModel):
    name = "spring"
    description = "isotropic spring, no damping"
    parameters = (Parameter("k", "stiffness", "stiffness", minimum=0.0),)

    def coefficients(self, speed):
        return self.params["k"] * np.eye(2), np.zeros((2, 2))

spring = Spring(k=50.0)

# %% [markdown]
# **Exercise 2.** With the registered `swirl` model, give the `crosscoupled` rotor's bearings a swirl ratio of
#         0.4 and store the result of `rz.stability(..., max_speed=60, count=61, terms=8)` in `st_04`.

# %% tags=["exercise-starter"]
st_04 = ...  # your code here

# %% tags=["exercise-check"]
if st_04 is ...:
    print("Exercise 2: not answered yet.")
else:
    assert st_04.system.rotor.bearings[0].params["swirl"] == 0.4, "set swirl = 0.4 on the bearings"
    ratio = st_04.frequency / st_04.onset_speed
    assert np.isclose(ratio, 0.4, rtol=1e-5), f"whirl frequency / onset speed = {ratio}"
    print(f"Exercise 2: correct! Onset at {st_04.onset_speed:.4f}: the mode whirls at f times the spin.")

# %% tags=["exercise-solution"]
swirl_04 = cc.replace(bearings=tuple(rz.Bearing(b.x, "swirl", {"k": 100.0, "c": 1.0, "swirl": 0.4})
                                     for b in cc.bearings))
st_04 = rz.stability(swirl_04, max_speed=60.0, count=61, terms=8)

# %% [markdown]
# **Exercise 3.** SI model files are converted by the declared kinds. For a shaft with $L = 0.6$ m,
#         $EI = 6.4\cdot10^4$ N m² and $\tau = 0.0016$ s, convert $k = 2\cdot10^7$ N/m, $c = 800$ N s/m with
#         `SwirlBearing.from_si(params, scales)` (scales: `rz.Scales(tau, length, flexural_rigidity)`) and
#         store the dictionary in `dimensionless`.

# %% tags=["exercise-starter"]
dimensionless = ...  # your code here

# %% tags=["exercise-check"]
if dimensionless is ...:
    print("Exercise 3: not answered yet.")
else:
    L, EI, tau = 0.6, 6.4e4, 0.0016
    assert np.isclose(dimensionless["k"], 2e7 * L**3 / EI), f"k: expected k L^3/EI = {2e7 * L**3 / EI}"
    assert np.isclose(dimensionless["c"], 800.0 * L**3 / (tau * EI)), "c: expected c L^3/(tau EI)"
    print(f"Exercise 3: correct! k = {dimensionless['k']:.4g}, c = {dimensionless['c']:.4g}")

# %% tags=["exercise-solution"]
scales = rz.Scales(tau=0.0016, length=0.6, flexural_rigidity=6.4e4)
dimensionless = SwirlBearing.from_si({"k": 2e7, "c": 800.0}, scales)

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 2 (Eq. 6: bearing virtual work, all four cross terms allowed)
#   and Eqs. (20)–(21).
# * `plugins/ritzedu-journal/README.md` (the full walk-through, its tests against a direct Reynolds
#   solution); F. W. Ocvirk, NACA TN 2808 (1952); D. W. Childs, *Turbomachinery Rotordynamics* (1993), ch. 3.
# * Python Packaging User Guide, *Entry points specification*; `help(ritzedu.registry)`,
#   `help(ritzedu.bearings.BearingModel)`.
# * Next: lesson 11 — writing your own basis family.
