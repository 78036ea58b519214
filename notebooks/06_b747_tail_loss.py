# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 06 — B747 vertical-tail loss: the maximum tolerable damage degree
#
# **Reproduced:** talk slides 78–87 (H. H. T. Liu, UTIAS, 2014): the parameter-dependent model
# x' = (A − μ ΔA) x + (B − μ ΔB) u of a B747-200 losing a fraction μ of its vertical tail (slides 80–81), the
# quadratic-stabilisation LMIs with initial-state and actuator-limit constraints (slide 82), the bisection on μ
# (slide 83), the data of slide 84, the table of critical damage degrees of slide 85 (LQR 0.101, quadratic
# stabilisation 0.205, guaranteed cost 0.158, guaranteed cost with robust pole placement 0.106) and the time
# responses of slides 86–87.
#
# **Headline model:** slide 81's, derivatives only (A − μ ΔA, B − μ ΔB from the increments of slide 84). Slide 79 also
# lists mass, inertia and centre-of-gravity changes among the effects of damage; they are not in slide 81's model and
# not in this notebook.
#
# **One criterion for every design**, the one slide 86 shows: a design tolerates μ if its closed loop
# A(m) + B(m) K is stable (every eigenvalue in the open left half-plane) for every m in [0, μ]; an unstable closed
# loop diverges, as the LQR responses of slide 86 do at μ = 0.15. The LMI designs are found by slide 83's bisection
# and each accepted gain is checked by that criterion (and for the input bound in a simulation from x(0)).
#
# **One fitted knob.** The source gives none of: the LQR weights, the initial state x(0) and actuator limit ρ of
# LMIs (45)–(46), the guaranteed-cost weights, the pole region. Here one weighting is shared by the LQR and the
# guaranteed-cost designs (Q = I, R = I on the scaled states, a stated convention, not fitted), the pole region is
# Re(s) < −1/T with T = 200 s, the length of slide 86–87's runs (stated, not fitted), x(0) is read from the plot
# ranges of slides 86–87, and only ρ (only |x(0)|/ρ matters) is fitted, to the quadratic-stabilisation row. The
# other three rows are predictions; sweeps of their unknowns show whether they span the source's numbers. The
# underlying papers (Li & Liu, J. Dyn. Sys. Meas. Control 134(3) 031006, 2012; Hitachi & Liu, CASJ 56(2) 2010) were
# not available.
#
# **Assumptions:** Ixx = 18.2e6 slug ft² (Roskam App. B; slide 84's 182e6 is a typo — see the data file);
# `df` is the throttle, as a fraction of trim thrust (no derivative given); jet thrust independent of speed
# (CTxu = −2 CTx); Etkin & Reid's stability-axis equations; the LMIs are solved on states scaled by u0
# (u/u0, w/u0, v/u0), which changes conditioning only (the LMIs are invariant under a state change of variables;
# the weights Q = I, R = I are meant on these scaled states).

# %% tags=["parameters"]
x0_imperial = [10.0, 1.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.01]   # x(0): u w [ft/s], q [rad/s], theta [rad], v [ft/s], p r [rad/s], phi [rad] (assumption, from the plot ranges of slides 86-87)
shared_weight = 1.0             # Q = I, R = shared_weight I on the scaled states: LQR and GCC (stated convention, not fitted)
lqr_r_grid = [1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3, 1e4]   # LQR input weights R = r I swept (Q = I)
lqr_lateral_q = [0.01, 100.0]   # LQR weights on v, p, r, phi swept in all combinations (longitudinal states 1)
lqr_pattern_r = [0.01, 1.0, 100.0]   # with these input weights R = r I
lqr_channel_r = [1e-3, 0.1, 10.0, 1e3, 1e5]   # aileron and rudder weights swept in all combinations (Q = I)
rho_grid = [3e-5, 1e-4, 2e-4, 4e-4, 1e-3, 3e-3, 1e-2]           # actuator limit rho [rad-equivalent] swept (QS, eq. 46)
x0_direction_ratio_grid = [1e-3, 1e-2, 1e-1, 1.0]               # rho/|x0| swept for single-state x(0) directions
gcc_weight_grid = [1.0, 3.0, 10.0, 15.0, 22.0, 26.0, 35.0]      # GCC weights Qw = w I, Rw = w I (scaled states) swept
pp_alpha = 0.005                # pole region Re(s) < -alpha [1/s]: 1 / (200 s), the length of the runs of slides 86-87
pp_alpha_grid = [0.001, 0.004, 0.005, 0.006, 0.0062, 0.0064, 0.0066, 0.007]  # pole region swept
calibrate = True                # fit rho to the source's QS number (else use rho_fixed)
rho_fixed = 3.24e-4
bisection_tol = 1e-3            # width of the final bracket on mu
mu_search_max = 0.5             # upper end of the GCC / GCC+PP searches (a value that reaches it is visible as 0.5)
sweep_tol = 4e-3                # bracket width in the knob sweeps
surface_limit_deg = 20.0        # saturation of de, da, dr in the time responses [deg] (assumption)
throttle_limit = 0.5            # saturation of df in the time responses [fraction of trim thrust] (assumption)
sim_mus = [0.0, 0.05, 0.10, 0.15]   # damage degrees of slides 86-87
sim_t_end = 200.0               # s
solver = "CLARABEL"             # conic solver of the LMIs

# %%
import numpy as np
import matplotlib.pyplot as plt

from aselib.aircraft.transport import linear_model as la
from aselib.control import robust_lmi as rl
from aselib.control.lmi import LmiInfeasible, LmiSolverFailure
from aselib.pipeline.outputs import DATA_DIR, PAPER_DIR, NotebookOutputs
from aselib.pipeline.provenance import load_paper_file
from aselib.pipeline.status_rules import sweep_status
from aselib.pipeline.sweep import map_cases

out = NotebookOutputs("06_b747_tail_loss")
paper = {v.id: v for v in load_paper_file(PAPER_DIR / "06_b747_tail_loss.yaml")}
data_file = DATA_DIR / "06_b747_tail_loss_aircraft.yaml"

# %% [markdown]
# ## Aircraft data (slide 84) and the inputs the source prints
# Every number of slide 84 is in `data/06_b747_tail_loss_aircraft.yaml` with its source. Ixx is printed as
# 182 × 10⁶ slug ft²; Roskam's value is 18.2 × 10⁶ (and 182e6 > Izz is physically impossible), so it is recorded
# as *corrected*.

# %%
for entry in la.source_inputs(data_file):
    sv = paper.get(entry.paper_id)
    if sv is None:
        continue
    if entry.value == entry.printed:
        out.result(entry.paper_id, entry.value, sv.unit)
    else:
        out.result(entry.paper_id, entry.value, sv.unit, status="corrected",
                   note=f"slide prints {entry.printed:g}; {entry.note}")
for key, value in (("b747.polytope.vertices", 2), ("b747.sim.mu.0", sim_mus[0]), ("b747.sim.mu.0p05", sim_mus[1]),
                   ("b747.sim.mu.0p10", sim_mus[2]), ("b747.sim.mu.0p15", sim_mus[3]),
                   ("b747.sim.duration_uw", sim_t_end), ("b747.sim.duration_v", 4.0),
                   ("b747.sim.duration_phi", 100.0)):
    out.result(key, value, paper[key].unit)

aircraft = la.load_aircraft(data_file)
family = la.damaged_family(aircraft)
scaling = la.StateScaling.by_speed(aircraft.u0)
fam_s = family.scaled(scaling)
x0 = np.array(x0_imperial) * np.array([la.FT, la.FT, 1, 1, la.FT, 1, 1, 1])   # SI
x0_s = scaling.to_scaled(x0)
out.result("b747.check.trim_thrust_over_drag", aircraft.thrust / (aircraft.dynamic_pressure * aircraft.S *
           aircraft.coefficients["CD"]), "-", note="4 x 9870 lbf against q S CD: the thrust is per engine")

# %% [markdown]
# ## Healthy modes and the open-loop effect of the damage
# The classical modes of the healthy model. The spiral is stable; the Dutch roll is lightly damped. With tail
# loss the Dutch roll loses damping and the open-loop lateral plant becomes unstable at the μ printed below.

# %%
mode_rows = []
for mode in la.modes(family.A):
    mode_rows.append([mode.name, mode.eigenvalue.real, abs(mode.eigenvalue.imag), mode.natural_frequency,
                      mode.damping, mode.time_constant])
    key = mode.name.replace(" ", "_")
    out.result(f"b747.healthy.{key}.real", mode.eigenvalue.real, "1/s")
    if mode.eigenvalue.imag:
        out.result(f"b747.healthy.{key}.damping", mode.damping, "-")
        out.result(f"b747.healthy.{key}.frequency", mode.natural_frequency, "rad/s")
out.table("healthy_modes", ["mode", "Re [1/s]", "Im [rad/s]", "omega_n [rad/s]", "zeta [-]", "-1/Re [s]"],
          mode_rows, caption="Healthy B747-200 (cruise low), modes of the model built from slide 84 "
          "(no handbook mode values were found for this flight condition to compare with)")
mu_open = family.open_loop_stability_limit()
out.result("b747.open_loop_instability_mu", mu_open, "-", note="first mu with an eigenvalue Re >= 0 (grid 1/2000)")

mu_line = np.linspace(0, 1, 101)
lat_eigs = np.array([np.sort_complex(np.linalg.eigvals(family.at(m)[0][4:, 4:])) for m in mu_line])
fig, ax = plt.subplots(figsize=(7, 4.2))
sc = None
for k in range(4):
    sc = ax.scatter(lat_eigs[:, k].real, lat_eigs[:, k].imag, c=mu_line, cmap="viridis", s=8)
ax.axvline(0, color="k", lw=0.8)
ax.set_xlabel("Re(s) [1/s]")
ax.set_ylabel("Im(s) [rad/s]")
ax.set_title(f"Open-loop lateral eigenvalues, mu = 0 ... 1 (unstable from mu = {mu_open:.3f})")
fig.colorbar(sc, ax=ax, label="damage degree mu [-]")
out.figure(fig, "open_loop_lateral_eigenvalues", mu=mu_line, real=lat_eigs.real, imag=lat_eigs.imag)
plt.show()

# %% [markdown]
# ## LQR on the healthy plant, and which weights would make it diverge near μ = 0.15
# One LQR gain is designed on the healthy plant (Q = I, R = I on the scaled states, the shared weighting) and kept as
# the tail is lost. By the criterion of this notebook it fails where its closed loop first becomes unstable. Slide 86
# shows it failing between μ = 0.10 and 0.15 (w and φ grow to 10¹⁶ and 10²⁹); the table says 0.101. Which weightings
# would do that? Swept below: R = r I (Q = I), every combination of light and heavy weights on the lateral states
# v, p, r, φ with three input weights, and separate aileron and rudder weights.

# %%
Qw_shared = np.eye(8)
Rw_shared = shared_weight * np.eye(4)
crit_lqr = rl.critical_damage(fam_s, "lqr", Qw=Qw_shared, Rw=Rw_shared, lqr_criterion="eigenvalue",
                              tol=bisection_tol)


def lqr_mu(weights):
    """One case of the LQR weight sweeps: the critical mu of the healthy design with weights (Q diagonal, R diagonal)."""
    q, r = weights
    return rl.critical_damage(fam_s, "lqr", Qw=np.diag(q), Rw=np.diag(r), lqr_criterion="eigenvalue",
                              tol=sweep_tol).mu


lqr_r_mu = np.array(map_cases(lqr_mu, [([1.0] * 8, [r] * 4) for r in lqr_r_grid]))
# every combination of light and heavy lateral weights with three input weights, then separate aileron and rudder
pattern_knobs = [[qv, qp, qr, qphi, r, r, r, r] for qv in lqr_lateral_q for qp in lqr_lateral_q
                 for qr in lqr_lateral_q for qphi in lqr_lateral_q for r in lqr_pattern_r]
pattern_knobs += [[1.0, 1.0, 1.0, 1.0, 1.0, 1.0, ra, rr] for ra in lqr_channel_r for rr in lqr_channel_r]
pattern_mu = np.array(map_cases(lqr_mu, [([1.0] * 4 + k[:4], k[4:]) for k in pattern_knobs]))
pattern_rows = [k + [mu] for k, mu in zip(pattern_knobs, pattern_mu.tolist())]
lowest = pattern_rows[int(np.argmin(pattern_mu))]
n_weightings = len(lqr_r_grid) + len(pattern_rows)
lqr_min_mu = float(min(lqr_r_mu.min(), pattern_mu.min()))

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7, 4.0), gridspec_kw=dict(width_ratios=[1.3, 1]))
ax1.semilogx(lqr_r_grid, lqr_r_mu, "o-", label="Q = I, R = r I")
ax1.axhline(paper["b747.critical_mu.lqr"].value, color="C3", lw=1, label="source, slide 85: 0.101")
ax1.axhspan(0.10, 0.15, color="C3", alpha=0.12, label="slide 86: stable at 0.10, diverging at 0.15")
ax1.axhline(mu_open, color="0.4", ls=":", label=f"open loop unstable from {mu_open:.3f}")
ax1.set_xlabel("LQR input weight r [-]")
ax1.set_ylabel("critical damage degree mu [-]")
ax1.set_ylim(0, 1.02)
ax1.legend(fontsize=7)
ax2.hist(pattern_mu, bins=np.linspace(0, 1, 41), color="C0")
ax2.axvspan(0.10, 0.15, color="C3", alpha=0.12)
ax2.set_xlabel("critical mu [-]")
ax2.set_ylabel("number of weightings")
ax2.set_title(f"{len(pattern_rows)} other weightings", fontsize=9)
fig.suptitle("LQR on the healthy plant: first mu with an unstable closed loop", fontsize=10)
fig.tight_layout()
out.figure(fig, "lqr_critical_mu_vs_weights", r=np.array(lqr_r_grid), mu_r=lqr_r_mu, mu_patterns=pattern_mu)
plt.show()
out.table("lqr_weightings", ["q_v", "q_p", "q_r", "q_phi", "r_e", "r_f", "r_a", "r_r", "critical mu"],
          pattern_rows, caption="LQR weightings tried (Q = diag(1, 1, 1, 1, q_v, q_p, q_r, q_phi), R = diag(r_e, "
          "r_f, r_a, r_r), scaled states) and the first mu at which the healthy design's closed loop is unstable")
out.result("b747.lqr.min_critical_mu_over_weights", lqr_min_mu, "-",
           note=f"lowest eigenvalue-critical mu of the healthy LQR design over the {n_weightings} weightings tried "
                f"(lowest at q_v, q_p, q_r, q_phi = {lowest[:4]}, r_a = {lowest[6]:g}, r_r = {lowest[7]:g}): no "
                "weighting tried makes the LQR closed loop unstable between 0.10 and 0.15 as slide 86 shows. A "
                "healthy LQR keeps this derivatives-only model stable until near the open-loop limit or beyond")

# %% [markdown]
# ## Quadratic stabilisation with the initial-state and actuator LMIs (slides 82–83): the one fitted knob
# Without LMIs (45)–(46) quadratic stabilisation is feasible up to μ = 1; the actuator limit is what bounds the
# answer, and only the ratio |x(0)|/ρ matters (both LMIs are homogeneous in (x0, ρ)). As ρ → 0 the answer tends
# to the largest μ for which the open-loop vertices share a Lyapunov function. For the assumed x(0), ρ is fitted
# to 0.205 (*calibrated*): the only fitted knob of this notebook, used unchanged by the guaranteed-cost designs.

# %%
qs_kwargs = lambda rho: dict(x0=x0_s, rho=rho)  # noqa: E731
sweep_qs = rl.sweep_critical_damage(fam_s, "qs", "rho", rho_grid, qs_kwargs, tol=sweep_tol, solver=solver,
                                    mapper=map_cases)
mu_qs_noinput = rl.critical_damage(fam_s, "qs", tol=sweep_tol, solver=solver).mu
open_loop = la.DamagedFamily(fam_s.A, 0 * fam_s.B, fam_s.dA, 0 * fam_s.dB)        # K = 0: common Lyapunov function
mu_common_lyap = rl.critical_damage(open_loop, "qs", tol=sweep_tol, solver=solver).mu
out.result("b747.open_loop_common_lyapunov_mu", mu_common_lyap, "-",
           note="largest mu for which A and A - mu dA share a Lyapunov function (the rho -> 0 limit of QS)")
if calibrate:
    cal_qs = rl.calibrate_knob(fam_s, "qs", "rho", sweep_qs, paper["b747.critical_mu.qs"].value, qs_kwargs,
                               tol=bisection_tol, solver=solver)
    rho, crit_qs = cal_qs.value, cal_qs.result
else:
    rho = rho_fixed
    crit_qs = rl.critical_damage(fam_s, "qs", **qs_kwargs(rho), tol=bisection_tol, solver=solver)

# the direction of x(0) matters as much as |x(0)|/rho: three single-state initial conditions for comparison
ratio_grid = np.array(x0_direction_ratio_grid)
direction_sweeps = {}
for label, k in (("u(0) only", 0), ("v(0) only", 4), ("phi(0) only", 7)):
    e = np.zeros(8)
    e[k] = 1.0
    direction_sweeps[label] = rl.sweep_critical_damage(fam_s, "qs", "rho/|x0|", ratio_grid,
                                                       lambda q, e=e: dict(x0=e, rho=q), tol=2 * sweep_tol,
                                                       solver=solver, mapper=map_cases)

fig, ax = plt.subplots(figsize=(7, 4.2))
ax.semilogx(sweep_qs.values / np.linalg.norm(x0_s), sweep_qs.mu, "o-", lw=2,
            label="x(0) of the parameters cell")
for (label, sw), color in zip(direction_sweeps.items(), ("C1", "C2", "C4")):
    ax.semilogx(sw.values, sw.mu, ".--", lw=1, color=color, label=label)
ax.axhline(mu_qs_noinput, color="0.5", ls=":", label=f"without (45)-(46): {mu_qs_noinput:.3f}")
ax.axhline(mu_common_lyap, color="0.3", ls="-.", lw=1, label=f"open loop, common Lyapunov function: {mu_common_lyap:.3f}")
ax.axhline(paper["b747.critical_mu.qs"].value, color="C3", lw=1, label="source, slide 85: 0.205")
ax.plot([rho / np.linalg.norm(x0_s)], [crit_qs.mu], "*", color="C3", ms=14,
        label=f"calibrated rho = {rho:.3g} (rho/|x0| = {rho / np.linalg.norm(x0_s):.3g})")
ax.set_xlabel("rho / |x(0)| (||u||_2 <= rho; x(0) in scaled states u/u0, w/u0, v/u0, rad) [-]")
ax.set_ylabel("critical damage degree mu [-]")
ax.set_title("Quadratic stabilisation: critical damage against the actuator limit")
ax.set_xlim(right=1.5)
ax.set_ylim(0, 1.02)
ax.legend(fontsize=8)
out.figure(fig, "qs_critical_mu_vs_rho", rho=sweep_qs.values, mu=sweep_qs.mu, rho_calibrated=np.array([rho]),
           mu_calibrated=np.array([crit_qs.mu]), ratio=ratio_grid,
           **{f"mu_{k.split('(')[0]}_only": sw.mu for k, sw in direction_sweeps.items()})
plt.show()

# %% [markdown]
# ## Guaranteed-cost control, then with robust pole placement: predictions
# Guaranteed cost adds, at both vertices, the LMI that bounds J = ∫ x'Qw x + u'Rw u dt by x0'X⁻¹x0 ≤ 1, with the
# same X, x(0) and ρ: it can only lower the critical μ (GCC ≤ QS). Robust pole placement (Chilali & Gahinet 1996)
# adds the region Re(s) < −α for both vertices with the same X again: GCC+PP ≤ GCC. Both use the shared weighting
# (Qw = I, Rw = I) and the fitted ρ; α = 1/(200 s). Nothing is fitted here: the sweeps of the weight w
# (Qw = Rw = w I) and of α show whether the source's numbers lie within reach of these unknowns.

# %%
gcc_kwargs = lambda w: dict(x0=x0_s, rho=rho, Qw=w * Qw_shared, Rw=w * Rw_shared)  # noqa: E731
crit_gcc = rl.critical_damage(fam_s, "gcc", **gcc_kwargs(1.0), tol=bisection_tol, solver=solver,
                              upper=mu_search_max)
sweep_gcc = rl.sweep_critical_damage(fam_s, "gcc", "w", gcc_weight_grid, gcc_kwargs, tol=sweep_tol, solver=solver,
                                     upper=mu_search_max, mapper=map_cases)
pp_kwargs = lambda a: dict(gcc_kwargs(1.0), regions=[rl.HalfPlane(a)])  # noqa: E731
crit_pp = rl.critical_damage(fam_s, "gcc_pp", **pp_kwargs(pp_alpha), tol=bisection_tol, solver=solver,
                             upper=mu_search_max)
sweep_pp = rl.sweep_critical_damage(fam_s, "gcc_pp", "alpha", pp_alpha_grid, pp_kwargs, tol=sweep_tol,
                                    solver=solver, upper=mu_search_max, mapper=map_cases)

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7, 4.2), sharey=True)
ax1.plot(sweep_gcc.values, sweep_gcc.mu, "o-", color="C1", label="guaranteed cost, weight swept")
ax1.axhline(crit_qs.mu, color="C0", ls="--", lw=1, label=f"QS, same x(0), rho: {crit_qs.mu:.3f}")
ax1.axhline(paper["b747.critical_mu.gcc"].value, color="C3", lw=1, label="source: 0.158")
ax1.plot([1.0], [crit_gcc.mu], "*", color="k", ms=12, label=f"shared weight w = 1: {crit_gcc.mu:.3f}")
ax1.set_xlabel("GCC weight w (Qw = w I, Rw = w I) [-]")
ax1.set_ylabel("critical damage degree mu [-]")
ax1.set_title(f"GCC (rho = {rho:.2g})", fontsize=10)
ax1.legend(fontsize=7, loc="lower left")
ax2.plot(sweep_pp.values, sweep_pp.mu, "o-", color="C2", label="GCC + pole placement, alpha swept")
ax2.axhline(crit_gcc.mu, color="C1", ls="--", lw=1, label=f"GCC, w = 1: {crit_gcc.mu:.3f}")
ax2.axhline(paper["b747.critical_mu.gcc_pp"].value, color="C3", lw=1, label="source: 0.106")
ax2.plot([pp_alpha], [crit_pp.mu], "*", color="k", ms=12, label=f"alpha = 1/(200 s): {crit_pp.mu:.3f}")
ax2.set_xlabel("pole region Re(s) < -alpha, alpha [1/s]")
ax2.set_title("GCC + robust pole placement (w = 1)", fontsize=10)
ax2.legend(fontsize=7, loc="lower left")
ax1.set_ylim(0, 0.25)
out.figure(fig, "gcc_critical_mu_vs_knobs", w=sweep_gcc.values, mu_gcc=sweep_gcc.mu, alpha=sweep_pp.values,
           mu_gcc_pp=sweep_pp.mu, knobs_nominal=np.array([1.0, pp_alpha]),
           mu_nominal=np.array([crit_gcc.mu, crit_pp.mu]))
plt.show()

# %% [markdown]
# ## The table of slide 85
# One knob fitted (ρ, to the QS row); the other three rows are predictions at the stated weighting and pole region,
# judged by the same criterion. A prediction outside tolerance is `bracketed` when the shown sweep of its named
# unknown spans the source's number, `differs` when it does not. What holds whatever the knobs, for the same x(0)
# and ρ, is the ordering GCC + PP ≤ GCC ≤ QS (checked below on the nominal values and on every point of the sweeps).

# %%
ordering_ok = bool(crit_pp.mu <= crit_gcc.mu + 1e-9 <= crit_qs.mu + 2e-9)
sweep_order_ok = bool(np.all(sweep_gcc.mu[np.isfinite(sweep_gcc.mu)] <= crit_qs.mu + bisection_tol + sweep_tol)
                      and np.all(sweep_pp.mu[np.isfinite(sweep_pp.mu)] <= crit_gcc.mu + bisection_tol + sweep_tol))
if not (ordering_ok and sweep_order_ok):
    raise RuntimeError(f"ordering GCC+PP <= GCC <= QS violated: {crit_pp.mu}, {crit_gcc.mu}, {crit_qs.mu}")
out.result("b747.ordering_gccpp_gcc_qs_holds", float(ordering_ok and sweep_order_ok), "-",
           note="1 = GCC+PP <= GCC <= QS at the nominal knobs and across the sweeps")


lqr_swept = np.concatenate([lqr_r_mu, pattern_mu])
# within tolerance: reproduced (calibrated when the design uses the fitted rho); else bracketed if the sweep spans it
statuses = {"lqr": sweep_status(paper["b747.critical_mu.lqr"], crit_lqr.mu, lqr_swept),
            "qs": "calibrated",
            "gcc": sweep_status(paper["b747.critical_mu.gcc"], crit_gcc.mu, sweep_gcc.mu, calibrated=True),
            "gcc_pp": sweep_status(paper["b747.critical_mu.gcc_pp"], crit_pp.mu, sweep_pp.mu, calibrated=True)}
notes = {
    "lqr": (crit_lqr, f"prediction: LQR on the healthy plant, Q = I, R = {shared_weight:g} I (scaled states, the "
            f"shared weighting); critical mu = first mu with an unstable closed loop. Over the {n_weightings} "
            f"weightings tried it lies in [{lqr_swept.min():.3f}, {lqr_swept.max():.3f}]: no weighting reaches 0.101, "
            "and none makes the closed loop diverge near 0.15 as slide 86 shows", "weights", shared_weight),
    "qs": (crit_qs, f"calibrated: rho = {rho:.4g} fitted to this number (x(0) as in the parameters cell; only "
           f"|x0|/rho matters); rho -> 0 tends to the open-loop common-Lyapunov limit {mu_common_lyap:.3f}", "rho", rho),
    "gcc": (crit_gcc, f"prediction: guaranteed cost J <= x0'X^-1 x0 <= 1 with the shared weighting Qw = I, Rw = I, "
            f"the same x(0) and fitted rho. The weight sweep w = {gcc_weight_grid} (Qw = Rw = w I) gives "
            f"{np.round(sweep_gcc.mu, 3).tolist()}", "w", 1.0),
    "gcc_pp": (crit_pp, f"prediction: GCC as above plus Re(s) < -alpha at both vertices with the same X, alpha = "
               f"{pp_alpha:g} 1/s = 1/(200 s) (stated, not fitted); the sweep alpha = {pp_alpha_grid} 1/s gives "
               f"{np.round(sweep_pp.mu, 3).tolist()} (nan: the LMIs are infeasible even for the healthy aircraft)"
               + (", so the region alone cannot bring the prediction down to 0.106 at this weight"
                  if statuses["gcc_pp"] == "differs" else ""), "alpha", pp_alpha),
}
sweeps = {"lqr": (lqr_swept, f"LQR weights ({n_weightings} weightings: R = r I and lateral Q, R patterns)"),
          "gcc": (sweep_gcc.mu, f"GCC weight w = {gcc_weight_grid} (Qw = Rw = w I)"),
          "gcc_pp": (sweep_pp.mu, f"pole region alpha = {pp_alpha_grid} 1/s")}
out.calibration("rho", fitted_to="b747.critical_mu.qs (slide 85, 0.205)",
                affects=["b747.critical_mu.qs", "b747.critical_mu.gcc", "b747.critical_mu.gcc_pp", "b747.sim.qs.*"],
                note="actuator limit of LMI (46) for the assumed x(0); the guaranteed-cost designs use it unchanged")
rows = []
for key, (crit, note, knob, value) in notes.items():
    ident = f"b747.critical_mu.{key}"
    extra = {}
    if statuses[key] == "calibrated":
        extra = dict(calibrated_by="rho")
    elif statuses[key] == "bracketed":
        finite = sweeps[key][0][np.isfinite(sweeps[key][0])]
        extra = dict(sweep=(float(finite.min()), float(finite.max())), unknown=sweeps[key][1])
    out.result(ident, crit.mu, paper[ident].unit, status=statuses[key], note=note, **extra)
    rows.append([key, paper[ident].value, crit.mu, crit.upper, statuses[key], knob, value, crit.criterion,
                 crit.verification.max_real_eigenvalue, crit.verification.max_input_norm])
out.result("b747.knob.qs.rho", rho, "rad", note="the one fitted knob: actuator limit of LMI (46), fitted to the QS row")
fitted_knobs = ["rho"]    # the knobs fitted to a number of slide 85 (declared with out.calibration above)
out.result("b747.calibration.fitted_knobs", float(len(fitted_knobs)), "-",
           note=f"knobs fitted to the four numbers of slide 85: {', '.join(fitted_knobs)} (to the QS row); the LQR, "
                "GCC and GCC+PP rows are predictions with the shared weighting Q = I, R = I and alpha = 1/(200 s). "
                "(x(0), read from the plots of slides 86-87, enters the table only through |x0|/rho.) Earlier "
                "versions fitted four knobs to the four numbers")
out.table("critical_damage", ["method", "source (slide 85)", "ours (accepted)", "first rejected", "status", "knob",
                              "knob value", "criterion", "max Re eig on [0, mu]", "max ||u|| from x0"],
          rows, caption="Critical damage degree, slide 85: one fitted knob (rho); every accepted gain verified on a "
                        "101-point mu grid (closed-loop eigenvalues)")

# %% [markdown]
# ## Time responses (slides 86–87)
# The healthy-plant LQR gain and the QS gain found at the critical μ, from the same x(0), for μ = 0, 0.05, 0.10,
# 0.15, with the surfaces saturated at ±20° and the throttle at ±50 % (assumptions). The source's LQR plots grow
# to 10¹⁶ ft/s in w and 10²⁹ rad in φ at μ = 0.15: a linear, unsaturated, unstable closed loop in which the lateral
# damage also drives w. In this model the healthy LQR closed loop is still stable at μ = 0.15 (its critical μ is
# printed below), the longitudinal and lateral blocks are decoupled and the LQR gain is block diagonal, so w cannot
# see the damage; and with saturated inputs on an open-loop-stable lateral plant (μ < 0.33) nothing can grow without
# bound. The divergence of slide 86 is not reproduced, and the table below records the difference. The QS gain keeps ||u|| ≤ ρ by construction (the ellipsoid argument of
# slide 82), so its saturation never acts and its responses stay bounded, as on slide 87.

# %%
t = np.linspace(0.0, sim_t_end, 4001)
limits = np.array([np.deg2rad(surface_limit_deg), throttle_limit, np.deg2rad(surface_limit_deg),
                   np.deg2rad(surface_limit_deg)])
K_lqr = scaling.gain_to_physical(crit_lqr.design.K)
K_qs = scaling.gain_to_physical(crit_qs.design.K)
responses = {}
for name, K in (("lqr", K_lqr), ("qs", K_qs)):
    for m in sim_mus:
        A_m, B_m = family.at(m)
        responses[(name, m)] = rl.simulate_state_feedback(A_m, B_m, K, x0, t, u_limit=limits, allow_divergence=True)

windows = {"u": (0, sim_t_end), "v": (0, 4.0), "w": (0, sim_t_end), "phi": (0, 100.0)}
index = {"u": 0, "w": 1, "v": 4, "phi": 7}
to_plot = {"u": lambda x: (aircraft.u0 + x) / la.FT, "v": lambda x: x / la.FT, "w": lambda x: x / la.FT,
           "phi": lambda x: x}
units = {"u": "u0 + u [ft/s]", "v": "v [ft/s]", "w": "w [ft/s]", "phi": "phi [rad]"}
sim_rows = []
out.calibration("x(0)", fitted_to="the initial values read off the plots of slides 86-87 (x0_imperial)")
for name, title in (("lqr", "LQR (healthy design)"), ("qs", "quadratic stabilisation")):
    fig, axes = plt.subplots(2, 2, figsize=(7, 6))
    arrays = {"t": t}
    for ax, var in zip(axes.flat, ("u", "v", "w", "phi")):
        lo, hi = windows[var]
        sel = (t >= lo) & (t <= hi)
        for m in sim_mus:
            y = to_plot[var](responses[(name, m)].x[:, index[var]])
            ax.plot(t[sel], y[sel], label=f"mu = {m:.2f}")
            arrays[f"{var}_mu{int(round(m * 100)):03d}"] = y
        ax.set_xlabel("time [s]")
        ax.set_ylabel(units[var])
        ax.set_xlim(lo, hi)
        sim_id_min, sim_id_max = f"b747.sim.{name}.{var}.axis_min", f"b747.sim.{name}.{var}.axis_max"
        ys = np.concatenate([to_plot[var](responses[(name, m)].x[sel, index[var]]) for m in sim_mus])
        y0 = to_plot[var](x0[index[var]])
        for ident, value in ((sim_id_min, float(np.nanmin(ys))), (sim_id_max, float(np.nanmax(ys)))):
            sv = paper[ident]
            at_start = abs(value - y0) <= 1e-9 * max(1.0, abs(y0))
            at_trim = var == "u" and abs(value - aircraft.u0 / la.FT) < 0.1    # ft/s: the curve settles on trim
            kw = {}
            if not sv.admits(value):
                status = "differs"
                why = ("source's axis limit (a bound: our curve lies outside the slide's axes); our saturated "
                       "simulation of the decoupled linear model from the assumed x(0) "
                       + ("cannot diverge (see text)" if name == "lqr" else "has another x(0)/gain"))
            elif at_start:
                status, why = "calibrated", "the extreme is x(0) itself, and x(0) was read from this plot"
                kw = dict(calibrated_by="x(0)", from_input="x(0), read from this plot")
            elif at_trim:
                status = "coincident"
                why = ("the extreme is the trim airspeed u0 = 673 ft/s (slide 84), an input: the perturbation "
                       "settles on it, so the curve inside the axis is no evidence")
                kw = dict(from_input="the trim airspeed u0 (slide 84)")
            else:
                status, why = None, "our curve within the source's axes (a bound; x(0) read from the plots)"
            out.result(ident, value, sv.unit, status=status, note=why, **kw)
            sim_rows.append([ident, sv.value, value, status or "reproduced"])
    axes[1, 1].legend(fontsize=8, loc="upper right")
    fig.suptitle(f"{title}: responses from x(0), inputs saturated", fontsize=11)
    fig.tight_layout()
    out.figure(fig, f"time_response_{name}", **arrays)
    plt.show()
out.table("time_response_ranges", ["id", "source axis limit", "ours (min/max in window)", "status"], sim_rows,
          caption="Plot ranges of slides 86-87 against the simulated ranges")
for name in ("lqr", "qs"):
    out.result(f"b747.sim.{name}.max_input_over_limit",
               max(float(np.nanmax(np.abs(responses[(name, m)].u) / limits)) for m in sim_mus), "-",
               note="largest |u_i| / saturation limit over the four runs (>= 1 means saturated)")

# %% [markdown]
# ## The claims of slides 78–87
# Each claim of the slides as a row (`claims` table): evaluated on our models where they can be, by the criterion of
# this notebook (closed-loop eigenvalues: the growth rate is the largest real part).

# %%
def growth_rates(K_scaled, mus):
    """Largest real part of the closed-loop eigenvalues of A(m) + B(m) K (scaled states) at each m."""
    return list(rl.closed_loop_growth_rates(fam_s, K_scaled, mus))


out.claim("b747.claim.incidents_motivate_tolerance", status="not-reproducible",
          note="historical examples shown as motivation; the slide gives no data of these aircraft or events")
out.claim("b747.claim.damage_changes_mass_inertia_cg", status="not-reproducible",
          note="slide 81's model, used here as in the source's table, carries the derivative changes only; the talk "
               "gives no mass, inertia or centre-of-gravity change of the damaged B747 to evaluate")
between = np.linspace(0.0, crit_qs.mu, 101)
out.claim("b747.claim.polytope_gain_stabilises_between_vertices",
          observed=bool(max(growth_rates(crit_qs.design.K, between)) < 0),
          note=f"the QS gain found with the vertices mu = 0 and {crit_qs.mu:.3f}: closed-loop eigenvalues on 101 "
               "points between them")
lmi_qs = rl.DamageFamilyLmi(fam_s, "qs", x0=x0_s, rho=rho)
feasibility = []
for m in np.linspace(0.0, 0.4, 9):
    try:
        lmi_qs.solve(float(m), solver, **rl.SOLVER_SETTINGS.get(solver, {}))
        feasibility.append(True)
    except (LmiInfeasible, LmiSolverFailure):
        feasibility.append(False)
out.claim("b747.claim.bisection_monotone",
          observed=bool(all(a or not b for a, b in zip(feasibility, feasibility[1:]))) and feasibility[0]
          and not feasibility[-1],
          note=f"QS LMIs (45)-(46) at the fitted rho on mu = 0, 0.05, ..., 0.4: feasible {feasibility} (no feasible "
               "mu above an infeasible one)")
ordering_holds = crit_qs.mu > crit_gcc.mu > crit_pp.mu > crit_lqr.mu
out.claim("b747.claim.tolerance_ordering", status=None if ordering_holds else "contradicted",
          note=f"QS {crit_qs.mu:.3f}, GCC {crit_gcc.mu:.3f}, GCC+PP {crit_pp.mu:.3f}, LQR {crit_lqr.mu:.3f}"
               + ("" if ordering_holds else ": the healthy LQR tolerates the most damage by the eigenvalue criterion "
                  f"({lqr_min_mu:.3f} or more for every weighting tried), so it is not last"))
lqr_rates = growth_rates(crit_lqr.design.K, sim_mus)
out.claim("b747.claim.lqr.bounded_below_critical", values=lqr_rates[:3], grid=sim_mus[:3],
          note="largest real part of the LQR closed loop (Q = I, R = I) at mu = 0, 0.05, 0.10")
out.claim("b747.claim.lqr.diverges_at_0p15", values=[lqr_rates[3]], grid=[sim_mus[3]], status="contradicted",
          note=f"the healthy LQR closed loop is still stable at mu = 0.15 (largest real part {lqr_rates[3]:.3g} 1/s; "
               f"it becomes unstable at {crit_lqr.mu:.3f}, and at {lqr_min_mu:.3f} or more for every weighting "
               "tried): slide 86's divergence needs another model (e.g. damage that couples w to the lateral motion)")
qs_grid = np.linspace(0.0, 0.15, 16)
out.claim("b747.claim.qs.bounded_all", values=growth_rates(crit_qs.design.K, qs_grid), grid=qs_grid,
          calibrated_by="rho", note="largest real part of the QS closed loop (gain at the fitted rho) on 16 points")

# %% [markdown]
# ## Reading of the results
# * One knob is fitted (ρ, to the QS row). With one shared weighting and a stated pole region the GCC and GCC + PP
#   rows are predictions; their sweeps show how far the source's numbers are from them and whether the unknown
#   weight and region can reach them (status in the table).
# * By the criterion slide 86 shows (an unstable closed loop diverges) the healthy LQR design of this
#   derivatives-only model tolerates far more damage than 0.101 for every weighting tried: slide 85's LQR number
#   and slide 86's divergence at μ = 0.15 are not reproduced. A model in which the damage couples the longitudinal
#   and lateral motion (slide 86's w diverges with a lateral damage), or slide 79's mass, inertia and centre-of-gravity
#   changes, would be needed to test that; neither is in slide 81's model.
# * What does not depend on the knobs: GCC + PP ≤ GCC ≤ QS for the same x(0) and ρ (checked).
# * The calibrated ρ is very small against physical surface limits for the assumed x(0): either the source's
#   x(0) was much larger, or its inputs are scaled differently (the throttle `df` unit is not given).

# %%
out.finish()
