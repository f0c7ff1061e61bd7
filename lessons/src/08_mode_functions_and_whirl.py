# %% [markdown]
# # Lesson 08 — Mode functions and whirl ellipses (Eq. 30, Figs. 6–8)
#
# **What this lesson covers.** An eigenvector of lesson 04 is a list of Ritz coordinates; the *mode
# function* it stands for is a curve along the shaft (Eq. 30). In a rotor the $v$ and $w$ mode functions
# are complex, so each cross-section moves on an **ellipse**. You will build the mode functions, describe
# the ellipses by their semi-axes $a$, $b$ and tilt $\theta$ along $x$ — the paper's Figs. 6–8 for the six
# critical speeds of Lee's rotor — and look at orbits and a 3D view of a whirling shaft.

# %%
import numpy as np
import matplotlib.pyplot as plt
import ritzedu as rz
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # small dense eigenproblems: one BLAS thread is fastest

rotor = rz.load("lee2002")
system = rz.assemble(rotor, "free-free-eb", 10)
critical = rz.campbell(system, max_speed=50.0, count=51).critical_speeds()
critical

# %% [markdown]
# ## 1. Mode functions — Eq. (30)
#
# $$\Psi^{(v)}_n(x) = \sum_{j=1}^{N}\psi_j(x)\,\Phi_{jn},\qquad
#   \Psi^{(\alpha)}_n(x) = \sum_{j=1}^{N}\phi_j(x)\,\Phi_{(j+N)n} \tag{30}$$
#
# and likewise $\Psi^{(w)}_n$, $\Psi^{(\beta)}_n$ from the $w$ and $\beta$ parts of the right eigenvector
# $\Phi_n$. *Meaning:* the Ritz series of Eq. (7) with the eigenvector's entries as coordinates — the
# shape of the shaft in that mode. `rz.critical_mode_shapes` takes the mode at each critical speed and
# normalises it so that the largest semi-major axis on the shaft is 1.

# %%
x = np.linspace(0.0, 1.0, 101)
shapes = rz.critical_mode_shapes(critical, x=x)
shape = shapes[0]
sl = system.slices
psi_v = system.bases["v"].values(x) @ shape.q[sl["v"]]          # Eq. (30), by hand
print("Eq. (30) by hand equals ritzedu's mode function:", np.allclose(psi_v, shape.fields["v"]))
print("V at x = 0, 0.5, 1:", np.round(shape.fields["v"][[0, 50, 100]], 4))
print("W at x = 0, 0.5, 1:", np.round(shape.fields["w"][[0, 50, 100]], 4))

# %% [markdown]
# ## 2. Whirl ellipses
#
# At each $x$ the section moves as $v = \mathrm{Re}(V e^{i\omega t})$, $w = \mathrm{Re}(W e^{i\omega t})$.
# Written as the point $v + i w$ in the $Y$–$Z$ plane this is the sum of a forward and a backward circle,
#
# $$v + i w = r_f\,e^{i\omega t} + r_b\,e^{-i\omega t},\qquad r_f = \tfrac12(V + iW),\quad
#   r_b = \tfrac12(\bar V + i\bar W),$$
#
# so the orbit is an ellipse with semi-major axis $a = |r_f| + |r_b|$, **signed** semi-minor axis
# $b = |r_f| - |r_b|$ ($b > 0$: the section whirls forward, with the spin; $b < 0$: backward) and tilt
# $\theta = \tfrac12(\arg r_f + \arg r_b)$ of the major axis from $+Y$ towards $+Z$ (theory: [whirl](../docs/theory/whirl.md)).

# %%
V, W = shape.fields["v"][-1], shape.fields["w"][-1]      # at the disk, x = 1
rf, rb = (V + 1j * W) / 2, (np.conj(V) + 1j * np.conj(W)) / 2
print("by hand:  a =", abs(rf) + abs(rb), " b =", abs(rf) - abs(rb))
print("ritzedu:  a =", shape.a[-1], " b =", shape.b[-1], " theta =", shape.theta_deg[-1], "deg")

# %% [markdown]
# ## 3. The six critical-speed modes — Figs. 6, 7 and 8
#
# Each figure shows two modes: $a$, $b$ and $\theta$ along the shaft (bearings dotted, the disk at
# $x = 1$).

# %%
for figure, first in (("Fig. 6", 0), ("Fig. 7", 2), ("Fig. 8", 4)):
    axes = rz.plotting.plot_ellipse_parameters(shapes[first:first + 2])
    axes[0].set_title(f"{figure}: whirl ellipses at critical speeds {first + 1} and {first + 2}")
    plt.show()

# %% [markdown]
# What the paper reads from these figures, checked here:
#
# * mode 1 whirls **backward** ($b < 0$) and mode 2 **forward** ($b > 0$) — Fig. 6;
# * a mode can be forward on part of the shaft and backward on another (Figs. 7 and 8);
# * the stiff bearings put a sharp bend into modes 1, 2 and 6, and the large tip mass makes a **node
#   near the end** of the shaft in the last four modes (small $a$ close to $x = 1$).

# %%
b_sign = [np.mean(s.b > 0) for s in shapes]
print("fraction of the shaft whirling forward:", np.round(b_sign, 2))
assert b_sign[0] < 0.1 and b_sign[1] > 0.9, "mode 1 should be backward and mode 2 forward"
assert any(0.2 < f < 0.8 for f in b_sign[2:]), "some of modes 3-6 should be partly forward, partly backward"
far = x > 0.6
nodes = [x[far][np.argmin(s.a[far])] for s in shapes]
print("where a is smallest beyond x = 0.6:", np.round(nodes, 2))
assert all(n > 0.9 for n in nodes[2:]), "the last four modes should have a node near the end"
print("Figs. 6-8: all three observations hold.")

# %% [markdown]
# ## 4. Orbits and a 3D view
#
# The orbit of each section over one period (its station $x$ above it; a dot marks $t = 0$ and an arrow the
# sense of the motion, counter-clockwise from $+Y$ towards $+Z$ being forward), then the whole shaft: orbits at
# 21 stations and the deflected shaft line at eight instants (red: $t = 0$).

# %%
shapes[1].plot(kind="orbits", stations=(0.0, 0.25, 0.5, 0.75, 1.0))
plt.show()
shapes[5].plot(kind="3d")
plt.show()

# %% [markdown]
# **Try changing** the mode (`shapes[3]`, the mixed one) and the stations of the orbit plot: where does
# the orbit turn from forward to backward? It passes through a straight line ($b = 0$) on the way.
#
# **Why?** Why can one mode whirl forward on part of the shaft and backward on another, while the whole
# shaft turns at one frequency? Answer below.

# %% [markdown] tags=["written-answer"]
# Every section moves at the same frequency, but on its own ellipse: the motion is the sum of a forward
# circle $r_f e^{i\omega t}$ and a backward circle $r_b e^{-i\omega t}$ whose radii vary along the shaft
# with the mode functions $V(x)$ and $W(x)$. Where $|r_f| > |r_b|$ the section whirls forward ($b > 0$),
# where $|r_b| > |r_f|$ backward. With unequal bearing stiffnesses ($k_{yy} \ne k_{zz}$) and the disk's
# gyroscopic moments, $V$ and $W$ are not related by a fixed factor $\pm i$ along the shaft, so the
# balance between the two circles changes with $x$; where it passes through $|r_f| = |r_b|$ the orbit
# degenerates to a straight line ($b = 0$) and the sense of whirl reverses.

# %% [markdown]
# ## 5. The mode and whirl viewer
#
# Move the speed and pick a mode (1 = lowest frequency at that speed); type the stations whose orbits
# you want to see. The curves are updated in place; errors (e.g. a station outside $[0, 1]$) appear under
# the picture.

# %%
viewer = rz.widgets.ModeExplorer(system, speed=float(critical.speeds[0]), mode=1, stations="0, 0.5, 1")
viewer

# %% [markdown]
# **Try changing** the speed from 0 to 10 with mode 1 and then mode 2: at zero speed the two are nearly
# flat ellipses ($b \approx 0$, bearings of unequal stiffness); as the speed rises the gyroscopic
# coupling turns them into backward and forward whirls.

# %% [markdown]
# ## 6. Exercises

# %% [markdown]
# **Exercise 1.** Write `tilt(V, W)`: the tilt $\theta$ (in degrees) of the orbit with complex amplitudes $V$, $W$,
# computed by hand from $r_f$ and $r_b$ and folded into $(-90°, 90°]$. Try it on critical mode 2 at $x = 0.5$
# (`shapes[1].fields["v"][50]` and `...["w"][50]`). The check uses ellipses it tilted itself.

# %% tags=["exercise-starter"]
def tilt(V, W):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson08
lesson08.ex1(tilt)

# %% tags=["exercise-solution"]
def tilt(V, W):
    rf, rb = (V + 1j * W) / 2, (np.conj(V) + 1j * np.conj(W)) / 2
    theta = np.degrees(0.5 * (np.angle(rf) + np.angle(rb)))
    return theta - 180.0 * np.ceil((theta - 90.0) / 180.0)

print(tilt(shapes[1].fields["v"][50], shapes[1].fields["w"][50]), shapes[1].theta_deg[50])

# %% [markdown]
# **Exercise 2.** The orbit is an ellipse: its largest distance from the axis is $a$ and its smallest $|b|$. Write
# `orbit_radii(shape, x)`: take the orbit at station `x` with `shape.orbit([x], count=721)` (two arrays $y$,
# $z$, one row per station) and return the largest and smallest radius $\sqrt{y^2+z^2}$. Try critical mode 6
# at $x = 0.75$ (`shapes[5]`). The check uses modes of another rotor.

# %% tags=["exercise-starter"]
def orbit_radii(shape, x):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson08.ex2(orbit_radii)

# %% tags=["exercise-solution"]
def orbit_radii(shape, x):
    y, z = shape.orbit([x], count=721)
    radius = np.hypot(y[0], z[0])
    return radius.max(), radius.min()

print(orbit_radii(shapes[5], 0.75))

# %% [markdown]
# **Exercise 3.** Drive the viewer from code: write `show_critical(viewer, critical, j)`, which shows critical
# mode `j` (1-based, as in Table 1) — set the speed to critical speed `j` and the mode number to that
# critical mode's `mode + 1` (`rz.critical_mode_shapes(critical, which=[j - 1])[0].mode + 1`) in one call,
# `viewer.set(speed=..., mode=...)` — and returns the viewer's whirl label `viewer.shape.whirl`. Try
# `show_critical(viewer, critical, 3)`. The check builds a viewer of its own, on another rotor.

# %% tags=["exercise-starter"]
def show_critical(viewer, critical, j):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson08.ex3(show_critical)

# %% tags=["exercise-solution"]
def show_critical(viewer, critical, j):
    mode = rz.critical_mode_shapes(critical, which=[j - 1])[0].mode
    viewer.set(speed=float(critical.speeds[j - 1]), mode=mode + 1)
    return viewer.shape.whirl

show_critical(viewer, critical, 3)

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 4 (Eq. 30) and Section 6 (Figs. 6–8); the elliptical
#   parameters follow the paper's ref. [24] (Lee, *Vibration Analysis of Rotors*, Kluwer, 1993).
# * theory: [mode_functions](../docs/theory/mode_functions.md), [whirl](../docs/theory/whirl.md); `help(rz.mode_shape)`, `help(ritzedu.analysis.modes)`.
# * Next: [lesson 09](09_unbalance_response.ipynb), the unbalance response — which of these modes an unbalance excites.
