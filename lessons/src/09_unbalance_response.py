# %% [markdown]
# # Lesson 09 — Unbalance response (Eqs. 31–38, Fig. 9)
#
# **What this lesson covers.** An eccentric disk loads the shaft with a force that turns with it. You
# will write that load in Ritz coordinates, compute the steady response two ways — by **modal analysis**
# with the bi-orthonormal left and right eigenvectors of lesson 04, and by the **direct frequency
# response** — check that they agree to round-off, see what truncating the modal sum costs, reproduce the
# paper's Fig. 9 (nominal damping and damping cut to 1 %) and finish with a run-up through the first
# critical speeds in the time domain.

# %%
import numpy as np
import matplotlib.pyplot as plt
import ritzedu as rz
from threadpoolctl import threadpool_limits
threadpool_limits(1)   # small dense eigenproblems: one BLAS thread is fastest

np.set_printoptions(precision=4, linewidth=110)
rotor = rz.load("lee2002")
system = rz.assemble(rotor, "free-free-eb", 10)
critical = rz.campbell(system, max_speed=50.0, count=51).critical_speeds()
n = system.n
unbalance = rz.Unbalance.on_disk(rotor, 0, eccentricity=1e-3)   # the disk at x = 1, eps = 0.001 L
unbalance

# %% [markdown]
# ## 1. The unbalance load — Eqs. (33) and (35)
#
# $$Q^{(v)}_n = \psi_n(x_d)\,m_d\,\varepsilon\,\Omega^2\cos\Omega t,\qquad
#   Q^{(w)}_n = \psi_n(x_d)\,m_d\,\varepsilon\,\Omega^2\sin\Omega t \tag{33}$$
#
# *Meaning:* the centrifugal force $m_d\varepsilon\Omega^2$ of the eccentric disk turns with the shaft;
# $\psi_n(x_d)$ distributes it over the displacement coordinates (the virtual work of a point force).
# Written as $Q = \mathrm{Re}(\hat Q e^{i\Omega t})$:
#
# $$\hat F = \begin{bmatrix}0\\ \hat Q\end{bmatrix},\qquad
#   \hat Q = \begin{bmatrix}\psi(x_d)\\ 0\\ -i\,\psi(x_d)\\ 0\end{bmatrix} m_d\,\varepsilon\,\Omega^2 \tag{35}$$
#
# The $-i$ in the $w$ rows is what makes the load rotate ($\sin\Omega t = \mathrm{Re}(-i e^{i\Omega t})$);
# the printed Eq. (35) drops it (theory: [unbalance](../docs/theory/unbalance.md), [paper_slips](../docs/theory/paper_slips.md)).

# %%
sl = system.slices
psi_d = system.bases["v"].values(np.array([unbalance.x]))[0]          # psi_n(x_d), shape (N,)
Q0 = np.zeros(n, dtype=complex)
Q0[sl["v"]] = psi_d * unbalance.mass_ratio * unbalance.eccentricity
Q0[sl["w"]] = -1j * psi_d * unbalance.mass_ratio * unbalance.eccentricity
print("Eq. (35) by hand equals ritzedu's load:", np.allclose(Q0, rz.response.unbalance_vector(system, [unbalance])))
speed = 10.0
Q_hat = speed**2 * Q0

# %% [markdown]
# ## 2. The modal route — Eqs. (31), (32), (34), (36)
#
# Expand the state in the right eigenvectors and project with the left ones:
#
# $$X = [\Phi_1\ \Phi_2\ \cdots]\,\eta \tag{31}$$
#
# $$\dot\eta_j - \lambda_j\eta_j = \tilde\Phi_j^T F,\qquad j = 1,\dots,8N \tag{32}$$
#
# *Meaning:* thanks to bi-orthogonality (Eq. (28)) the $8N$ first-order equations uncouple. For the
# harmonic load each one is solved at once:
#
# $$\hat Y_j = \frac{\tilde\Phi_j^T \hat F}{i\Omega - \lambda_j} \tag{34}$$
#
# $$\hat X = [\Phi_1\ \Phi_2\ \cdots]\,\hat Y \tag{36}$$
#
# and the upper half of $\hat X$ is $\hat q$. The price: the eigenproblem must be solved again at every
# speed, because $G$ (and possibly the bearings) depend on $\Omega$.

# %%
modes = rz.modal(system, speed=speed)
lam, right, left = modes.all_eigenvalues, modes.all_vectors, modes.all_left_vectors   # all 8N
F_hat = np.concatenate([np.zeros(n), Q_hat])
Y_hat = (left.T @ F_hat) / (1j * speed - lam)          # Eq. (34)
X_hat = right @ Y_hat                                  # Eq. (36)
q_modal = X_hat[:n]
print("8N =", lam.size, "modes;  |v(1)| =", abs(system.bases["v"].values(np.array([1.0]))[0] @ q_modal[sl["v"]]))

# %% [markdown]
# ## 3. The direct route — Eqs. (37) and (38)
#
# $$\hat\Gamma(\Omega) = \left[K + i\Omega\,(C + G(\Omega)) - \Omega^2 M\right]^{-1} \tag{37}$$
#
# $$q = \mathrm{Re}\left(\hat q\,e^{i\Omega t}\right),\qquad \hat q = \hat\Gamma(\Omega)\,\hat Q \tag{38}$$
#
# *Meaning:* substitute $q = \mathrm{Re}(\hat q e^{i\Omega t})$ into Eq. (16) and solve one complex linear
# system per speed — no eigenproblem. (The printed Eq. (37) has $-i\Omega$; with the time factor
# $e^{+i\Omega t}$ of Eq. (38) it is $+i\Omega$.) With all $8N$ modes kept the two routes are the same
# mathematics, so they must agree to round-off:

# %%
K, C, G, M = system.K(speed), system.C(speed), system.G(speed), system.M
q_direct = np.linalg.solve(K + 1j * speed * (C + G) - speed**2 * M, Q_hat)     # Eqs. (37)-(38)
print("relative difference modal vs direct:", np.abs(q_modal - q_direct).max() / np.abs(q_direct).max())

# %% [markdown]
# ## 4. Fig. 9 — the response at the disk, nominal and with 1 % damping
#
# `rz.unbalance_response` does either route over a speed range; `damping_scale=0.01` multiplies the
# damping matrix by 0.01, the paper's second case. Given a range `(start, stop)` it sweeps
# **adaptively**: it seeds speeds at the damped natural frequencies (the poles of the response), adds
# speeds where the curve bends, and refines every peak to a relative $10^{-4}$ in magnitude. A fixed
# grid of 201 speeds steps 0.25 apart — wider than the half-power bandwidth of the first two peaks with
# 1 % damping (printed below) — so it would miss their height by orders of magnitude.
#
# The phase rows show the phase of $v$ against the $y$ component of the force and of $w$ against the
# $z$ component (a lag is negative), wrapped into $(-180°, 180°]$ — the same convention as the explorer of
# section 6, so a jump of 360° in either picture is only the wrap, not a change of the motion.

# %%
nominal = rz.unbalance_response(system, (0.0, 50.0), unbalances=[unbalance])
light = rz.unbalance_response(system, (0.0, 50.0), unbalances=[unbalance], damping_scale=0.01)
print(f"adaptive sweep: {len(nominal.speeds)} speeds (nominal), {len(light.speeds)} (1 % damping)")
bandwidth = [p.speed / p.amplification_factor for p in light.peaks["v"][:2]]
print(f"half-power bandwidths of the first two peaks with 1 % damping: {bandwidth[0]:.2g} and {bandwidth[1]:.2g}")
grid = "0:50:51"
modal_route = rz.unbalance_response(system, grid, unbalances=[unbalance], method="modal")
direct_grid = rz.unbalance_response(system, grid, unbalances=[unbalance])
print("largest relative difference, modal vs direct over all speeds:",
      np.abs(modal_route.q - direct_grid.q).max() / np.abs(direct_grid.q).max())
axes = rz.plotting.plot_unbalance_response([nominal, light], x=1.0, critical=critical, unwrap=False)
axes[0, 0].figure.suptitle("Fig. 9: unbalance response at the disk (x = 1); circles: refined peaks;\n"
                           "phase against the force component, lag negative, in (-180, 180] deg")
plt.show()
light.peaks

# %% [markdown]
# What the resolved peaks show — each peak of $|v|$ next to the critical speed it belongs to (Table 1,
# lesson 05), and its amplification factor $\mathrm{AF} = N_c/(N_2 - N_1)$ (API 684, from the half-power
# speeds) against $1/(2\zeta)$, which it equals for a lightly damped single mode:

# %%
def nearest(speed):
    i = int(np.argmin(np.abs(critical.speeds - speed)))
    return i, critical[i]

print(f"damping ratios at the critical speeds (Table 1): {', '.join(f'{c.damping_ratio:.3f}' for c in critical)}")
for label, response in (("nominal damping", nominal), ("1 % damping", light)):
    print(label)
    for p in response.peaks["v"]:
        i, c = nearest(p.speed)
        af = "  -  " if p.amplification_factor is None else f"{p.amplification_factor:7.1f}"
        print(f"  |v| = {p.magnitude:9.3e} at {p.speed:7.4f}: critical speed {i + 1} ({c.whirl:8s} {c.speed:7.4f})"
              f"  AF {af}   1/(2 zeta) = {1 / (2 * c.damping_ratio * response.damping_scale):8.1f}")

# %% [markdown]
# Read off the printout:
#
# * **Nominal damping.** Two sharp peaks, at critical speeds 1 (backward) and 2 (forward), whose
#   amplification factors equal $1/(2\zeta)$ of Table 1 — each is a single lightly damped mode. Between
#   20 and 40 there is only a low, broad maximum (no half-power points: not a resonance in the API sense)
#   and a rise past the sixth critical speed, displaced from it by that mode's heavy damping
#   ($\zeta \approx 0.05$). Critical speeds 3–5 ($\zeta$ up to 0.12) do not show — the paper's reading.
# * **1 % damping.** A peak appears at each of critical speeds 3–6 (the table's speeds are those of the
#   nominal rotor; with less damping the resonances move slightly; a small extra maximum near
#   critical speed 4 has no half-power bandwidth to speak of), and the first two grow by about the
#   factor 100 by which the damping fell.
# * **Which whirl the unbalance excites best.** The unbalance is a forward-rotating load. Among the
#   higher modes the forward one (6) responds most strongly — the next cell prints by how much. At the
#   first two critical speeds the backward mode responds almost as much as the forward one: there the
#   unequal bearing stiffnesses make both orbits strongly elliptical (lesson 08), so the "backward"
#   mode has a large forward component that the rotating load drives. Backward whirl is excited only
#   through such ellipticity, which is why it is weak where the bearings matter less (modes 3–5).

# %%
v_light = {}                                   # the largest |v| peak next to each critical speed above 20
for p in light.peaks["v"]:
    if p.speed > 20.0:
        i = nearest(p.speed)[0]
        v_light[i] = max(v_light.get(i, 0.0), p.magnitude)
backward = {i + 1: v for i, v in v_light.items() if critical[i].whirl == "backward"}
forward6 = v_light[5]
print("1 % damping, |v| at the disk:", {k: f"{v:.2e}" for k, v in backward.items()}, "(backward 3-5) vs",
      f"{forward6:.2e} (forward 6): {forward6 / max(backward.values()):.0f} times the largest backward one")
first_two = [p.magnitude for p in light.peaks["v"] if p.speed < 10.0]
print(f"critical speeds 1 and 2 (backward, forward): {first_two[0]:.2f} and {first_two[1]:.2f}")
assert sorted(backward) == [3, 4, 5] and forward6 > 10 * max(backward.values())
nominal_v = [p for p in nominal.peaks["v"]]
assert [nearest(p.speed)[0] for p in nominal_v[:2]] == [0, 1], "nominal: peaks at critical speeds 1 and 2"
for p in nominal_v[:2]:
    c = nearest(p.speed)[1]
    assert abs(p.amplification_factor * 2 * c.damping_ratio - 1) < 0.05, "AF = 1/(2 zeta) for the first two"

# %% [markdown]
# **Try changing** the unbalance position, e.g. `rz.Unbalance(0.5, 0.4775, 1e-3)` (over the second
# bearing): which resonances disappear?
#
# **Why?** Compare $v$ with $w$ in the figure: why do their peaks differ, although the unbalance load has
# the same magnitude in both directions (hint: $k_{yy} \neq k_{zz}$)? Answer below.

# %% [markdown] tags=["written-answer"]
# The rotating load is the same in $y$ and $z$, but the supports are not: with $k_{yy} \neq k_{zz}$ the
# rotor is stiffer in one direction, so its natural modes are not circular whirls but ellipses with
# different $y$ and $z$ amplitudes, and the two lowest modes split into a backward and a forward
# critical speed. Near each critical speed the response takes the shape of that mode, so $|v|$ and $|w|$
# peak to different heights (and the softer direction responds more); with isotropic bearings the orbit
# would be a circle and $|v| = |w|$.

# %% [markdown]
# ## 5. Truncating the modal sum
#
# In practice only the lowest modes are kept. `modes=k` keeps the $k$ lowest modes and their conjugate
# partners; the error is measured in the mass norm against the direct solution.

# %%
kept = [2, 4, 6, 8, 12, 20]
errors = [rz.unbalance_response(system, "0:50:51", unbalances=[unbalance], method="modal", modes=k)
          .truncation_error.max() for k in kept]
fig, ax = plt.subplots(figsize=(6, 3.5))
ax.semilogy(kept, errors, "o-")
ax.set(xlabel="modes kept k", ylabel="largest relative error (mass norm)", title="modal truncation, speeds 0-50")
ax.grid(alpha=0.3, which="both")
plt.show()

# %% [markdown]
# A handful of modes is not enough here: the static (stiffness) part of the response of the dropped
# high modes adds up. This is a practical cost of the modal route, not the paper's argument: the paper
# prefers the direct route because the modal route must solve the eigenproblem again at every speed
# ($G$, and possibly the bearings, depend on $\Omega$), while the direct route solves one linear system
# per speed.
#
# ## 6. The unbalance explorer
#
# Move the damping scale (log slider; 0.01 is the paper's 1 % case), the unbalance position and the
# station shown. Magnitude and phase of $v$ and $w$ are updated in place; the table lists the peaks of
# $|v|$.

# %%
explorer = rz.widgets.UnbalanceExplorer(system, max_speed=50.0, count=201)
explorer

# %% [markdown]
# **Try changing** the damping scale slowly from 1 to 0.01 and watch resonances 3–5 emerge; then put
# the unbalance at $x = 0.5$.
#
# ## 7. A run-up in the time domain
#
# Real machines pass through their critical speeds while accelerating. `rz.run_up_response` integrates
# Eq. (16) with $\Omega(t)$ rising at a constant rate (the unbalance load includes the
# angular-acceleration term). A quick run-up passes the resonance before the amplitude has built up,
# so the peak is lower and later than the steady one; the free vibration it leaves behind rings on
# for a long time, because the first two modes are lightly damped ($\zeta \approx 0.002$–$0.003$, Table 1)
# and beats with the forced response.
#
# **Try changing** the acceleration to 0.05 (four times slower, and a few seconds more to compute): the
# peak comes closer to the steady curve.

# %%
run = rz.run_up_response(system, 0.0, 8.0, 0.2, unbalances=[unbalance], points_per_revolution=100, every=2)
steady = rz.unbalance_response(system, "0:8:161", unbalances=[unbalance])
run.plot(x=1.0, steady=steady)
plt.show()

# %% [markdown]
# ## 8. Exercises

# %% [markdown]
# **Exercise 1.** Write `disk_amplitude(system, Q0, speed, x)`: by the direct route (Eq. (37)) solve for $\hat q$ at
# spin speed `speed` with the load $\Omega^2 Q_0$, then return the amplitude $|\hat v(x)|$. Apply it at the
# second critical speed, `disk_amplitude(system, Q0, critical.speeds[1], 1.0)`. The check compares with the
# modal route on this rotor and on a second one, at two speeds each.

# %% tags=["exercise-starter"]
def disk_amplitude(system, Q0, speed, x):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson09
lesson09.ex1(disk_amplitude)

# %% tags=["exercise-solution"]
def disk_amplitude(system, Q0, speed, x):
    D = system.K(speed) + 1j * speed * (system.C(speed) + system.G(speed)) - speed**2 * system.M
    q = np.linalg.solve(D, speed**2 * Q0)
    return abs(system.bases["v"].values(np.array([x]))[0] @ q[system.slices["v"]])

print(disk_amplitude(system, Q0, critical.speeds[1], 1.0))

# %% [markdown]
# **Exercise 2.** Write `smallest_k(system, unbalance, tolerance)`: the smallest number of kept modes $k$ among
# 4, 8, 12, 16, 20 for which the modal route's truncation error
# (`rz.unbalance_response(system, "0:50:6", unbalances=[unbalance], method="modal", modes=k).truncation_error`)
# stays below `tolerance` at every speed; `None` if none of them does. Try
# `smallest_k(system, unbalance, 1e-2)`; the check uses a rotor of its own.

# %% tags=["exercise-starter"]
def smallest_k(system, unbalance, tolerance):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson09.ex2(smallest_k)

# %% tags=["exercise-solution"]
def smallest_k(system, unbalance, tolerance):
    for k in (4, 8, 12, 16, 20):
        r = rz.unbalance_response(system, "0:50:6", unbalances=[unbalance], method="modal", modes=k)
        if r.truncation_error.max() < tolerance:
            return k
    return None

print(smallest_k(system, unbalance, 1e-2))

# %% [markdown]
# **Exercise 3.** Drive the explorer from code: write `peaks_at(explorer, x)`, which cuts the damping to 1 % and
# shows the response at station `x` in one call, `explorer.set(damping_scale=0.01, at=x)`, and returns the
# peak speeds the explorer then lists, `explorer.peaks`. Try `peaks_at(explorer, 0.25)` (a point of the
# bearing-free span). The check builds an explorer of its own, on another rotor, and recomputes the response.

# %% tags=["exercise-starter"]
def peaks_at(explorer, x):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson09.ex3(peaks_at)

# %% tags=["exercise-solution"]
def peaks_at(explorer, x):
    explorer.set(damping_scale=0.01, at=x)
    return explorer.peaks

peaks_at(explorer, 0.25)

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Section 5 (Eqs. 31–38) and Section 6 (Fig. 9).
# * theory: [unbalance](../docs/theory/unbalance.md) and [paper_slips](../docs/theory/paper_slips.md) (the $-i$ of Eq. 35 and the sign in Eq. 37); `help(rz.unbalance_response)`,
#   `help(ritzedu.response.transient)`.
# * Next: [lesson 14](14_si_worked_example.ipynb), a worked example in SI units (rpm, Hz, micrometres); the plugin
#   lessons 10 and 11 come last in the syllabus.
