# %% [markdown]
# # Lesson 12 — Parameter studies: sensitivities from one solve, tolerances by Monte Carlo
#
# **What this lesson covers.** A drawing says $k_{yy} = 407.4 \pm 5\,\%$. How far do the critical
# speeds of Lee's rotor move, which bearing coefficient matters most, and when is a straight-line
# estimate good enough? You will
#
# 1. differentiate every eigenvalue with respect to any model parameter from **one** eigen-solve, using
#    the left and right eigenvectors of lesson 04 (Eqs. 24-28) — and see why the left one is needed;
# 2. turn that into the derivative of each critical speed, and draw a tornado chart;
# 3. run a Monte Carlo study of bearing-stiffness tolerances (a tidy table, one row per sample) and
#    compare its spread with the first-order estimate from the sensitivities;
# 4. find where the linear estimate stops being enough (a mode veering), and draw percentile bands of
#    the Campbell diagram and of the unbalance response.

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
# ## 1. The derivative of an eigenvalue — Eqs. (24)-(28) differentiated
#
# The state-space form of lesson 04, $S\dot X - R X = F$ (Eq. (24), with $S$ and $R$ from Eq. (25) and $F = [0;\ Q]$ from Eq. (26)),
# has the eigenproblem $R\,\Phi_j = \lambda_j S\,\Phi_j$ and the left eigenvectors
# $R^T \Phi^L_j = \lambda_j S^T \Phi^L_j$ (Eq. (27)), normalised so that $\Phi^{L\,T}_j S\,\Phi_n = \delta_{jn}$ (Eq. (28)).
# Let a parameter $p$ (a bearing stiffness, a disk mass...) change. Differentiate $R\Phi_j = \lambda_j S\Phi_j$:
#
# $$ R'\Phi_j + R\,\Phi_j' = \lambda_j' S\Phi_j + \lambda_j S'\Phi_j + \lambda_j S\,\Phi_j' .$$
#
# The unknown $\Phi_j'$ is in the way. Multiply by $\Phi^{L\,T}_j$ from the left: since
# $\Phi^{L\,T}_j R = \lambda_j \Phi^{L\,T}_j S$, the two $\Phi_j'$ terms cancel, and with Eq. (28)
#
# $$ \frac{d\lambda_j}{dp} = \Phi^{L\,T}_j \left( \frac{\partial R}{\partial p} - \lambda_j \frac{\partial S}{\partial p} \right) \Phi_j . \tag{S1}$$
#
# *Meaning:* one eigen-solve (both eigenvector sets) gives the derivative of **every** eigenvalue for
# **every** parameter; only $\partial R/\partial p$, $\partial S/\partial p$ are needed, and the matrices
# are linear (or quadratic) in most parameters. `rz.sensitivity` does exactly this.

# %%
paths = ["bearings[0].kyy", "bearings[0].kzz", "bearings[1].kyy", "bearings[1].kzz", "disks[0].mass_ratio"]
sens = rz.sensitivity(system, speed=4.0, parameters=paths)
sens.frame().query("mode <= 2")[["mode", "frequency", "whirl", "parameter", "d_frequency", "relative_d_frequency"]]

# %% [markdown]
# `relative_d_frequency` is $p\,\partial\,\mathrm{Im}\lambda/\partial p$: the change of the whirl frequency for a
# 100 % change of $p$ (so a 5 % tolerance moves it by 5 % of that). Check one number against a finite
# difference — two more solves for one parameter, where the formula gave all of them at once:

# %%
from ritzedu.analysis.eigen import eigensolve

def eigenvalues_at(kyy, speed=4.0):
    lam, _ = eigensolve(rz.assemble(with_parameter(rotor, "bearings[0].kyy", kyy), "free-free-eb", 10), speed)
    return lam

h = 1.0
lam0 = sens.eigenvalues[0]
pick = lambda lam: lam[np.argmin(np.abs(lam - lam0))]
fd = (pick(eigenvalues_at(407.4 + h)) - pick(eigenvalues_at(407.4 - h))) / (2 * h)
print("left/right formula:", sens.derivatives[0, 0])
print("central difference:", fd)

# %% [markdown]
# ### Why the left eigenvector?
#
# Write $\Phi_j = [q_j;\ \lambda_j q_j]$ and $y_j$ for the lower half of $\Phi^L_j$. The formula then reduces to
#
# $$ \frac{d\lambda_j}{dp} = -\,y_j^T\left(\lambda_j^2 M' + \lambda_j (C' + G') + K'\right) q_j ,$$
#
# the same number for the paper's $S = [[-K, 0], [0, M]]$ and for $S = \mathrm{diag}(I, M)$. For a
# self-adjoint system (symmetric $M$, $K$, no damping, no spin) $y_j$ is just $\bar q_j$ scaled, and the
# familiar Rayleigh-quotient formula $-\bar q^T(\lambda^2 M' + \lambda D' + K')q / \bar q^T(2\lambda M + D)q$ works.
# A spinning, damped rotor is **not** self-adjoint: the bearing damping $C$ and (for other rotors)
# cross-coupled or circulatory stiffness make the left eigenvector differ from the conjugate right one.
# Using $\bar q$ in its place:

# %%
from ritzedu.analysis.modal import ModalResult
from ritzedu.studies.derivatives import matrix_derivative

modal = ModalResult(system, 4.0)
n = system.n
M, C, G, K = system.matrices(4.0)
dM, dD, dK = matrix_derivative(system, "bearings[0].kyy").at(4.0)     # dR/dp pieces: here only K moves
for j in range(3):
    q, y, lam = modal.vectors[:n, j], modal.left_vectors[n:, j], modal.eigenvalues[j]
    exact = -(y @ (lam**2 * dM + lam * dD + dK) @ q)
    rayleigh = -(q.conj() @ (lam**2 * dM + lam * dD + dK) @ q) / (q.conj() @ (2 * lam * M + C + G) @ q)
    print(f"mode {j + 1}: left vector {exact:.6e}   conjugate right vector {rayleigh:.6e}")

# %% [markdown]
# The frequency derivatives (imaginary parts) come out nearly right, but the **decay-rate** derivatives
# (real parts) are wrong — in mode 1 even the sign: a stiffer bearing *reduces* that mode's damping, the
# self-adjoint guess says it does not change it. Damping is exactly what the non-self-adjoint part of the
# model carries, and only the left eigenvector accounts for it.

# %% [markdown]
# ## 2. Critical-speed sensitivities and a tornado chart
#
# A critical speed solves $f(\Omega, p) = \mathrm{Im}\,\lambda(\Omega, p) - \Omega = 0$. Implicit
# differentiation gives
#
# $$ \frac{d\Omega_c}{dp} = -\frac{\partial\,\mathrm{Im}\lambda/\partial p}{\partial\,\mathrm{Im}\lambda/\partial\Omega - 1}, $$
#
# and $\partial\lambda/\partial\Omega$ comes from the same formula with $\partial R/\partial\Omega$ (the
# gyroscopic $G_1$, speed-dependent bearings, internal damping). One solve per critical speed:

# %%
bearing_paths = [f"bearings[{i}].{c}" for i in (0, 1) for c in ("kyy", "kzz", "cyy", "czz")]
crit_sens = rz.critical_speed_sensitivity(system, bearing_paths + ["disks[0].mass_ratio", "shaft.radius"])
fig, axes = plt.subplots(1, 2, figsize=(12, 4))
crit_sens.plot(ax=axes[0], index=0, change=0.05)
crit_sens.plot(ax=axes[1], index=3, change=0.05)
plt.tight_layout(); plt.show()
print(np.round(crit_sens.speeds, 4))

# %% [markdown]
# The first (backward) critical speed listens to the $y$ stiffness of the bearing at $x = 0.5$ and to
# the disk's mass; the fourth, a strongly damped bending mode, to quite different things. **Try changing**
# `index` to see each critical speed's own ranking.

# %% [markdown]
# ## 3. Tolerances by Monte Carlo
#
# Now let all four bearing stiffnesses scatter independently, normal with a standard deviation of 2.5 %
# (so that $\pm 5\,\%$ is two standard deviations). `rz.study` draws the samples from the seed, continues
# each nominal critical speed by Newton's method (starting from the first-order prediction
# $\Omega_c + \sum_p \partial\Omega_c/\partial p\,\Delta p$) and returns one row per sample:

# %%
nominal = {p: rotor.bearings[int(p[9])].params[p[-3:]] for p in bearing_paths if p[-3] == "k"}
vary = {p: f"normal({v}, {0.025 * v})" for p, v in nominal.items()}
mc = rz.study(system, vary, design="monte-carlo", samples=200, seed=1, analysis="critical", executor="serial")
mc.frame.head()

# %% [markdown]
# The first-order estimate: each critical speed is (to first order) a linear combination of the
# normal parameters, hence normal itself, with standard deviation
# $\sigma_{\Omega} = \sqrt{\sum_p (\partial\Omega_c/\partial p\ \sigma_p)^2}$. The histograms show each critical
# speed's change from its nominal value; the dashed curves are the normal densities of the first-order
# estimates:

# %%
k_sens = rz.critical_speed_sensitivity(system, list(nominal))
sigma_p = np.array([0.025 * v for v in nominal.values()])
sigma_linear = np.sqrt(((k_sens.derivatives * sigma_p) ** 2).sum(axis=1))
summary = mc.summary()
summary["std (first order)"] = sigma_linear
print(summary[["nominal", "mean", "std", "std (first order)", "5%", "95%"]].round(5))

fig, axes = plt.subplots(1, 2, figsize=(12, 4))
mc.plot(kind="histogram", ax=axes[0], columns=["critical_speed_1", "critical_speed_2"])
mc.plot(kind="histogram", ax=axes[1], columns=["critical_speed_3", "critical_speed_4", "critical_speed_6"])
plt.tight_layout(); plt.show()

# %% [markdown]
# How close is close? A standard deviation estimated from $n$ samples has a relative standard error of
# about $1/\sqrt{2(n-1)}$, so the Monte Carlo column itself is uncertain by a few per cent. To tell that
# sampling error from a real failure of the linear estimate, evaluate the **linear model on the same
# samples**, $\Omega_c + \sum_p \partial\Omega_c/\partial p\,\Delta p$ for each row: it has the same
# sampling error as the Monte Carlo column but no nonlinearity.

# %%
columns = [f"critical_speed_{i + 1}" for i in range(len(k_sens.speeds))]
shifts = mc.frame[list(nominal)].to_numpy() - np.array(list(nominal.values()))
same_samples = k_sens.speeds + shifts @ k_sens.derivatives.T       # the linear model, row by row
n_samples = len(mc.frame)
print(f"relative standard error of a standard deviation from {n_samples} samples: {100 / np.sqrt(2 * (n_samples - 1)):.1f} %")
print("                   Monte Carlo      linear, same samples   Monte Carlo")
print("                   vs first order   vs first order         vs linear, same samples")
for i, column in enumerate(columns):
    full, linear = mc.frame[column].std(), same_samples[:, i].std(ddof=1)
    print(f"{column}   {100 * (full / sigma_linear[i] - 1):+6.1f} %         {100 * (linear / sigma_linear[i] - 1):+6.1f} %"
          f"                {100 * (full / linear - 1):+6.1f} %")
mean_shift = mc.frame["critical_speed_4"].mean() - k_sens.speeds[3]
print(f"critical_speed_4: Monte Carlo mean - nominal = {mean_shift:+.4f} = {mean_shift / sigma_linear[3]:+.2f} first-order standard deviations")

# %% [markdown]
# For five of the six critical speeds the Monte Carlo standard deviation lies $+2.6\,\%$ to $+7.6\,\%$
# above the first-order one, within about one and a half standard errors of a 200-sample estimate, and
# the linear model on the same samples shows the same excess (it agrees with the full model to within
# 1 %, 3.4 % for critical speed 5): that difference is sampling error, not a flaw of the estimate. For
# these, **one** sensitivity solve replaces hundreds of samples.
#
# Critical speed 4 is the exception: its Monte Carlo spread is 12.2 % above first order and 16.3 % above
# the linear model on the same samples, and its mean moved from the nominal value by a third of a
# standard deviation — which no linear function of zero-mean scatter can do. At $\pm 5\,\%$ this strongly
# damped bending mode is already outside the range where the straight line is enough. The Monte Carlo
# study remains the check — and the only honest answer when the response is not linear.
#
# **Try changing** `0.025` to `0.10`: which standard deviations still agree?
#
# **Why** does a nonlinear dependence show up as a shifted mean and a larger spread, while the
# first-order estimate can only ever give a normal distribution centred on the nominal value? Answer
# in a few sentences.

# %% [markdown] tags=["written-answer"]
# To first order $\Omega_c \approx \Omega_{c,0} + \sum_p \partial\Omega_c/\partial p\,\Delta p$ is a linear
# combination of zero-mean normal variables: normal, centred on $\Omega_{c,0}$, with
# $\sigma^2 = \sum_p (\partial\Omega_c/\partial p\,\sigma_p)^2$. The second-order terms
# $\tfrac12\sum_{p,q}\partial^2\Omega_c/\partial p\,\partial q\,\Delta p\,\Delta q$ have a non-zero mean
# ($\tfrac12\sum_p \partial^2\Omega_c/\partial p^2\,\sigma_p^2$), which shifts the mean, and add a variance of
# order $\sigma_p^4$ (plus their covariance with the linear part), which widens or narrows the spread and
# skews the distribution. The first-order formula has no place for either; the Monte Carlo study, which
# evaluates the full model at every sample, sees both. Comparing with the linear model on the same
# samples removes the sampling error, so what is left is the curvature.

# %% [markdown]
# ## 4. Where the linear estimate stops being enough
#
# Scale both bearings' $k_{yy}$ together over a wide range. The $y$ and $z$ stiffnesses then pass each
# other ($k_{zz} = 651.9$): near $k_{yy} = k_{zz}$ the bearings are isotropic, the $y$ and $z$ modes
# mix and two branches **veer**. The first-order line from the nominal point cannot know that.

# %%
grid = rz.study(system, {"bearings[*].kyy": np.linspace(250.0, 1000.0, 16)}, design="grid", executor="serial")
first = grid.first_order()
fig, ax = plt.subplots(figsize=(7, 4))
x = grid.frame["bearings[*].kyy"]
for i, col in enumerate(["critical_speed_1", "critical_speed_2"]):
    ax.plot(x, grid.frame[col], "o-", color=f"C{i}", label=f"{col} (continued)")
    ax.plot(x, first[col], "--", color=f"C{i}", label=f"{col} (first order)")
ax.axvline(651.9, color="k", lw=0.8, ls=":")
ax.set(xlabel=r"$k_{yy}$ of both bearings", ylabel="critical speed"); ax.legend(fontsize="small")
plt.show()
grid.frame[["bearings[*].kyy", "critical_speed_1", "critical_speed_2", "method"]]

# %% [markdown]
# Close to the nominal $k_{yy} = 407.4$ line and points coincide; the error grows like $\Delta p^2$ and the
# line overshoots badly past the veering at $k_{yy} \approx k_{zz}$, where the first branch flattens out.
# The `method` column says how each sample was found: `newton` straight from the first-order prediction,
# `homotopy` when the parameters had to be moved in steps because the mode changed its shape too much
# for the nominal one to recognise it (mass-weighted MAC, lesson 05).

# %% [markdown]
# ## 5. Percentile bands: Campbell diagram and unbalance response
#
# `analysis="campbell"` runs a full Campbell sweep per sample (slow: use few samples) and keeps the
# branches for bands; `analysis="unbalance"` keeps the response magnitude at the disk.

# %%
wide = {p: f"normal({v}, {0.10 * v})" for p, v in nominal.items()}     # 10 % scatter: wider bands
camp = rz.study(system, wide, samples=12, seed=2, analysis="campbell", max_speed=6.0, count=13, branches=2,
                executor="serial")
unb = rz.study(system, wide, samples=40, seed=3, analysis="unbalance", speeds=np.linspace(3.5, 4.7, 121),
               executor="serial")
fig, axes = plt.subplots(1, 2, figsize=(12, 4))
camp.plot(kind="bands", ax=axes[0])
axes[0].set_ylim(3.5, 4.6); axes[0].legend(fontsize="small")
unb.plot(kind="bands", ax=axes[1])
axes[1].legend(fontsize="small")
plt.tight_layout(); plt.show()

# %% [markdown]
# Left: the two lowest branches (5-95 % band, median, nominal dashed) cross the 1X line at the first two
# critical speeds. Right: the response at the disk peaks there; the scatter of the stiffnesses shifts the
# peaks and changes the dip between them most.

# %% [markdown]
# ## 6. From a laptop to a cluster
#
# Every study takes an `executor=`: `"serial"`, a number of local worker processes, or any
# `concurrent.futures.Executor` — a Dask cluster's `client.get_executor()` included. The samples are drawn
# here from the seed and sent out in batches, so the rows are the same wherever they are computed:
#
# ```python
# from dask.distributed import Client
# client = Client("tcp://scheduler:8786")
# big = rz.study(system, vary, samples=100_000, seed=1, executor=client.get_executor())
# ```
#
# and on the command line `ritzedu study lee2002 --vary 'bearings[0].kyy=normal(407.4,20)' --samples 1000
# --workers 2` (or `--scheduler tcp://HOST:8786`).

# %% [markdown]
# **Exercise 1.** Write `linear_sigma(sens, sigmas)`: given a `SpeedSensitivity` (from
# `rz.critical_speed_sensitivity`) and a dict `{path: standard deviation}` for *its* parameters, return the
# first-order standard deviations of all its critical speeds (an array, one per critical speed). The check
# calls it on new sensitivities (other parameters and tolerances) and compares with finite differences of
# the full model's critical speeds.

# %% tags=["exercise-starter"]
def linear_sigma(sens, sigmas):
    return ...  # your code here

# %% tags=["exercise-check"]
from ritzedu.exercises import lesson12

lesson12.ex1(linear_sigma)

# %% tags=["exercise-solution"]
def linear_sigma(sens, sigmas):
    s = np.array([sigmas[p] for p in sens.parameters])
    return np.sqrt(((sens.derivatives * s) ** 2).sum(axis=1))

print(linear_sigma(k_sens, {p: 0.025 * v for p, v in nominal.items()}))

# %% [markdown]
# **Exercise 2.** Write `most_influential(sens, index, tolerances)`: the path (a string) of the parameter
# whose tolerance moves critical speed `index` the most, to first order ($|\partial\Omega_c/\partial p|\,\sigma_p$
# largest). `tolerances` is a dict `{path: sigma}` over `sens.parameters`. The check builds its own
# sensitivity and tolerances, and moves each parameter by its tolerance in the full model (Newton from the
# nominal critical speed) to see which one really moves the speed most.

# %% tags=["exercise-starter"]
def most_influential(sens, index, tolerances):
    return ...  # your code here

# %% tags=["exercise-check"]
lesson12.ex2(most_influential)

# %% tags=["exercise-solution"]
def most_influential(sens, index, tolerances):
    effect = [abs(sens.derivatives[index, k]) * tolerances[p] for k, p in enumerate(sens.parameters)]
    return sens.parameters[int(np.argmax(effect))]

print(most_influential(crit_sens, 0, {p: 0.05 * abs(v) for p, v in zip(crit_sens.parameters, crit_sens.values)}))

# %% [markdown]
# ## References
# * Zirkelback & Ginsberg (2002), Eqs. (24)-(28): the state-space form and the bi-orthonormal left and
#   right eigenvectors that make one-solve sensitivities possible; (S1) is their derivative (not in the paper).
# * R. L. Fox & M. P. Kapoor, "Rates of change of eigenvalues and eigenvectors", *AIAA J.* 6 (1968);
#   M. I. Friswell & J. E. Mottershead, *Finite Element Model Updating in Structural Dynamics* (Kluwer,
#   1995), ch. 7: eigenvalue sensitivities of non-self-adjoint systems.
# * M. D. McKay, R. J. Beckman & W. J. Conover, "A comparison of three methods for selecting values of
#   input variables...", *Technometrics* 21 (1979): Latin-hypercube sampling.
# * Theory pages: [state_space](../docs/theory/state_space.md) (Eqs. 24-28), [stability](../docs/theory/stability.md).
# * `help(rz.sensitivity)`, `help(rz.critical_speed_sensitivity)`, `help(rz.study)`,
#   `help(ritzedu.model.edit)`; `ritzedu study --help`.
# * Next: [lesson 10](10_writing_a_bearing_plugin.ipynb), writing a bearing plugin.
