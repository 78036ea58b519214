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
# # 04 — Two-degree-of-freedom mixed H2 / generalised-H2 / H∞ LMI control of the flexible aircraft
#
# **What is reproduced.** Slides 52–64 of the talk (H. H. T. Liu, UTIAS, 2014): the 2-DOF architecture
# $K = [K_{fb}\;K_{ff}]$ with weights $W_u, W_{ref}, W_e, W_s, W_g$ (slide 52), the generalised plant with the
# channels $z_{rigid} = \{e, u\}$ and $z_{flexible} = \{s, u\}$ (slides 53–54), the H2, generalised-H2 ("Hg",
# energy-to-peak) and H∞ LMIs (slides 55–56), the mixed objective $\min \gamma + \sum_i \rho_i \alpha_i$ (slide 57),
# the speed uncertainty $A = A_0 + A_1\delta_V + A_2\delta_V^2$, $\delta_V = (V - V_0)/(0.2 V_0)$, and its LFT by
# SVD (slide 58); and the result figures (slides 59–64): altitude manoeuvre at 80 and 96 m/s, 1-cos gust
# ($L_g$ = 20 m) at 80 and 68 m/s, load factor, altitude, root bending moment and spanwise maximum stress, "H2" vs
# "H2/H∞".
#
# **What the source claims.** Only figures: the mixed controller lowers the stresses and stays well behaved at the
# off-design speeds. The only numbers are the speeds, $L_g$ and the figures' axis ranges
# (`data/paper/04_mixed_norm_lmi.yaml`): these are **figure-level comparisons** — an axis limit bounds a plotted
# curve, it is not a computed value, so none of them can be "reproduced" in the strict sense (statuses below).
#
# **Assumptions where the source is silent** (`data/04_mixed_norm_lmi_design.yaml`, each with its reason): every
# weight and $\rho_i$, the altitude command (100 m), the gust amplitude (5 m/s), the fit speeds (66–96 m/s: the
# model stalls below ≈65.5 m/s at 2000 m, so slide 58's 64 m/s lower edge is out of reach, $\delta_V \in$
# [−0.875, 1]). Synthesis uses the reduced model (quasi-steady aerodynamics, 4 wing modes, no gust delay, 17 states
# with the weights); every simulation uses notebook 02's full unified model (Jones lags, 6 modes, Padé gust delay),
# the gain applied to the states the reduced model shares with it.
#
# **Departures from the source, found here and stated plainly.**
# 1. *Output feedback at the nominal plant; state feedback over the speed range.* The source's change of variables
#    $M C_y = C_y X$ (slides 56–57) with the physical sensors (altitude, pitch, pitch rate, airspeed, angle of
#    attack) and the reference-filter states gives trusted gains for the nominal H2 tracking problem and for the
#    nominal mixed H2 + Hg problem ("H2 (output feedback)", "H2/Hg (output feedback)"; the latter on the fitted
#    80 m/s plant, the solver failing on the real one). For the mixed objective at three speeds the same LMIs are
#    certified infeasible: the equality forces $X$ to leave the measured subspace invariant, and no modal quantity
#    is measured. A full-order *dynamic* output feedback (Scherer, Gahinet & Chilali 1997) solves the nominal mixed
#    problem too ("H2/Hg (dynamic OF)"); over the speed range no output-feedback controller of any order can be
#    robust with one Lyapunov matrix, because it would imply a robust state feedback that is certified infeasible
#    (the argument is given with the designs below). The robust mixed design is therefore state feedback $u = K x$
#    over the aircraft and weight states (a full-state estimate assumed; $K$ splits into $K_{fb}$, aircraft and
#    error-weight states, and $K_{ff}$, reference-filter states). The figures carry six controllers: "H2" (state
#    feedback, the Riccati optimum), "H2/Hg (robust)" and "H2/Hg/Hinf (guaranteed)" (state feedback, see 2.), and
#    the three output-feedback designs at the nominal plant.
# 2. *Robustness by vertices, or guaranteed on part of the range only.* The LFT of slide 58 is built and checked
#    (reconstruction exact to rounding), but no LMI design with $\|T_{y_\Delta u_\Delta}\|_\infty < 1$ is
#    obtained: its minimum is about 100, so the small-gain theorem (unstructured $\Delta$) certifies nothing, and
#    with block scalings that respect the repeated-scalar structure the least scaled gain is still about 2. The
#    polytopic route (LMIs at the vertices of a polygon covering the curve $(\delta_V, \delta_V^2)$, one Lyapunov
#    matrix) is *certified infeasible* over the fitted range with 4 tangents (with 3 the solver answered
#    "infeasible" or "inaccurate" depending on round-off): no state feedback with one quadratic Lyapunov function
#    stabilises that polygon. (The polygon contains the speed curve, so this does not prove that the curve itself
#    admits no such design; a tighter polygon, 6 tangents, is infeasible too.) Both guaranteed routes agree on
#    about 72-88 m/s (block-scaled small gain; the polygon over that range is feasible, an independent check).
#    The full slide-54 objective with its H∞ term is solved but its gain is unstable between the vertices
#    (messages tabled below). The figures therefore carry two counterparts of the slides' "H2/H∞": the
#    mixed H2 (tracking) + Hg (stress) design imposed with one Lyapunov matrix at the fitted plants of 66, 80 and
#    96 m/s — a robust *multi-model* design, not guaranteed between the vertices, its stability checked densely on
#    the real models ("H2/Hg (robust)") — and the nominal H2 + Hg design with the block-scaled H∞ bound 2.2 on the
#    uncertainty channel, guaranteed for about 72-88 m/s ("H2/Hg/Hinf (guaranteed)"). The H∞ norm of the
#    uncertainty channel is reported for each controller.
# 3. *Figures of slide 60/62/64 "Max. Stress vs span position"*: the spanwise maximum over time of the bending
#    stress at the spar tube's outer fibre, recovered from the modal coordinates by the mode-displacement method
#    (the model's own root-stress output at the root).

# %% tags=["parameters"]
V0 = 80.0                          # nominal speed of the fit and of the H2 design [m/s] (slide 58)
speed_scale = 0.2                  # dV = (V - V0)/(speed_scale V0) (slide 58)
maneuver_speeds = [80.0, 96.0]     # altitude manoeuvre speeds [m/s] (slides 59-60, 63)
gust_speeds = [80.0, 68.0]         # gust speeds [m/s] (slides 61-62, 64)
gust_length = 20.0                 # 1-cos gust length L_g [m] (slides 61-64)
maneuver_duration = 40.0           # [s] (slides 59, 63 time axes)
gust_duration = 10.0               # [s] (slides 61, 62, 64 time axes)
maneuver_dt = 0.02                 # output step of the manoeuvre simulation [s]
gust_dt = 0.005                    # output step of the gust simulation [s]
robust_vertex_speeds = [66.0, 80.0, 96.0]   # speeds whose fitted plants carry the mixed LMIs [m/s]
polygon_tangents = 4               # tangents of the polygon covering (dV, dV^2) in the polytopic routes
dense_speeds_n = 31                # speeds 66..96 m/s of the dense stability check
solver = "CLARABEL"                # LMI solver (SCS: the benchmark's cross-check)
riccati_coordinates = True         # condition the LMIs in the H2 optimum's Gramian coordinates (False: balancing only)
lyapunov_coordinates = True        # re-solve each design LMI in its own Lyapunov matrix's coordinates (False: one solve)

# %%
import functools
import time

import matplotlib.pyplot as plt
import numpy as np

from aselib.aircraft.hale import norm_design as hd
from aselib.aircraft.hale import speed_range
from aselib.aircraft.hale.norm_plots import ResponseCurve
from aselib.aircraft.hale.norm_plots import case_figure as case_figure_of
from aselib.control import norm_lmi as nl
from aselib.control import norm_checks as ck
from aselib.control import dscaling
from aselib.control import dynamic_lmi as dl
from aselib.control import speed_lft
from aselib.aircraft.hale.data import DESIGN_MASS_CALIBRATION
from aselib.aircraft.hale.model import HaleModelBuilds, make_hale_aircraft
from aselib.control.generalized_plant import balancing_scaling
from aselib.control.lmi import LmiError
from aselib.datafile import load_parameters
from aselib.pipeline.outputs import NotebookOutputs
from aselib.pipeline.provenance import load_paper_file

out = NotebookOutputs("04_mixed_norm_lmi")
out.calibration(**DESIGN_MASS_CALIBRATION, affects=["mixnorm.*"])   # the aircraft's mass is fitted to slide 74's C_L
t_start = time.perf_counter()
design_file = hd.DESIGN_FILE
cfg = load_parameters(design_file)  # value, unit and source/assumption of every knob, in SI
weights = hd.HaleDesignWeights.from_file(design_file)
altitude = cfg.si("flight.altitude")
n_syn = int(cfg.si("synthesis_model.n_modes"))
n_sim = int(cfg.si("simulation_model.n_modes"))
fit_speeds = np.linspace(cfg.si("flight.fit_speed_min"), cfg.si("flight.fit_speed_max"),
                         int(cfg.si("flight.fit_speed_count")))
h_cmd = cfg.si("manoeuvre.altitude_command")
gust_amp = cfg.si("gust.amplitude")
gust_t0 = cfg.si("gust.start_time")
scaled_level = cfg.si("robust.scaled_gain_level")
weights

# %%
ac_syn = make_hale_aircraft(n_modes=n_syn)
ac_sim = make_hale_aircraft(n_modes=n_sim)


# The models per speed, each speed built once (the stability grid and the response cases revisit speeds); every
# call returns its own copy.
synthesis_model = HaleModelBuilds(ac_syn, altitude, "unified", aero="quasi_steady", gust_delay=False)
simulation_model = HaleModelBuilds(ac_sim, altitude, "unified", aero="jones", gust_delay=True)


@functools.cache      # the dense stability checks below revisit the same speeds (about 50 ms a plant)
def design_plant(V):
    return hd.hale_design_plant(synthesis_model(V), weights)


def design_lmi(plants, specs, **options):
    """One design LMI: re-solved in its own Lyapunov coordinates (`norm_lmi.synthesize_conditioned`) unless
    `lyapunov_coordinates` is False."""
    if lyapunov_coordinates:
        return nl.synthesize_conditioned(plants, specs, solver=solver, **options)
    return nl.synthesize(plants, specs, solver=solver, **options)


print(f"synthesis plant: {design_plant(V0).n_states} states {design_plant(V0).x_names}")
print(f"simulation model: {simulation_model(V0).sys.nstates} states")

# %% [markdown]
# ## Speed uncertainty (slide 58): quadratic fit, LFT by SVD, residual against the real models
# The weighted plant is built at the fit speeds, all in one set of coordinates, and $[A\;B_u\;B_w]$ is fitted by
# least squares in $\delta_V$. The LFT factors $[A_i\;B_i\;B_{w,i}] = L_i R_i$ by SVD. The fit is then compared
# with the real models at speeds *between* the fit speeds.
#
# *Coordinates.* The states mix metres, radians and mass-normalised modal coordinates, and the LMI solvers are
# sensitive to it: with a diagonal balancing alone the nominal H2 LMI stopped 65 % above the Riccati optimum of the
# same problem on the fitted 80 m/s plant (earlier versions of this notebook), and stops 9 % above it on the real
# 80 m/s plant (table `coordinates`): the solver stalls on a badly scaled $X$. On top of the balancing the plants
# are therefore put in the coordinates in which the H2-optimal closed loop's controllability Gramian is the identity
# (`norm_lmi_checks.riccati_coordinates`, a similarity:
# every norm and every gain is unchanged), so the optimal $X$ is near $I$. The table `coordinates` shows both.

# %%
family = hd.fit_speed_family(design_plant, fit_speeds, V0, speed_scale,
                             riccati_channel="tracking" if riccati_coordinates else None)
lft = family.lft
check_speeds = np.array([70.0, 77.0, 84.0, 92.0])
misfit = [family.relative_misfit(family.to_coordinates(design_plant(V)), V) for V in check_speeds]
recon = max(np.abs(np.hstack(lft.reconstruct(float(speed_lft.normalized_speed(V, V0, speed_scale))))
                   - np.hstack([family.fit_A(V), family.fit_B_u(V), family.fit_B_w(V)])).max()
            for V in np.linspace(66, 96, 31))
scale_A = np.abs(family.nominal.A).max()
out.table("speed_fit", ["speed (m/s)", "dV", "relative misfit of [A B_u B_w]", "role"],
          [[V, float(speed_lft.normalized_speed(V, V0, speed_scale)), family.relative_misfit(P, V), "fit"]
           for V, P in zip(fit_speeds, family.plants)]
          + [[V, float(speed_lft.normalized_speed(V, V0, speed_scale)), m, "check (not fitted)"]
             for V, m in zip(check_speeds, misfit)],
          caption="Quadratic speed fit of the scaled design plant: max entry error / max entry of the real model")
print(f"LFT ranks r1, r2 = {lft.ranks}; reconstruction error {recon:.2e} (max |A0| = {scale_A:.3g})")
out.result("mixnorm.uncertainty.speed_scale", speed_scale, "-")
out.result("mixnorm.fit.residual_at_check_speeds", max(misfit), "-",
           note="max relative entry misfit of the quadratic fit at 70, 77, 84, 92 m/s (real models, not fitted)")
out.result("mixnorm.fit.lft_rank_r1", lft.ranks[0], "-", note="rank of [A1 B1 Bw1] (singular values > 1e-9 max)")
out.result("mixnorm.fit.lft_rank_r2", lft.ranks[1], "-", note="rank of [A2 B2 Bw2]")

# %% [markdown]
# ## The LMI coordinates: the H2 LMI against the Riccati optimum
# The nominal H2 state-feedback LMI is exact (Scherer et al. 1997): its optimum must equal the LQR Riccati optimum
# of the same channel, computed without LMIs (`norm_lmi_checks`). In the balancing coordinates alone the solver
# stops well above it; in the Riccati coordinates it reaches it.

# %%
nominal = family.nominal                               # the fit at dV = 0 (the LFT's centre)
plant_V0 = family.to_coordinates(design_plant(V0))     # the real 80 m/s plant: the nominal designs' plant
riccati = ck.h2_state_feedback_riccati(plant_V0, "tracking")
P_bal = design_plant(V0)
P_bal = P_bal.scale_states(balancing_scaling(P_bal.A))
coordinate_rows = []
for label, plant in (("diagonal balancing only (80 m/s plant)", P_bal),
                     ("this notebook's coordinates" + (" (balancing, then Riccati)" if riccati_coordinates else ""),
                      plant_V0)):
    d = nl.synthesize(plant, hd.h2_specs(), solver=solver)
    res = d.channels["tracking:h2"]
    coordinate_rows.append([label, res.bound, res.achieved, res.achieved / riccati.level - 1])
out.table("coordinates", ["LMI coordinates", "H2 LMI bound", "achieved (closed loop)", "achieved / Riccati - 1"],
          coordinate_rows, caption=f"Nominal H2 tracking design, {solver}; Riccati optimum {riccati.level:.6g}")
out.result("mixnorm.h2.tracking_h2.lmi_over_riccati_minus_1", coordinate_rows[-1][3], "-",
           note="achieved H2 norm of the LMI gain / LQR Riccati optimum - 1, in this notebook's coordinates "
                "(exact problem: 0 up to solver tolerance)")

# %% [markdown]
# ## The source's static output feedback ($M C_y = C_y X$, slides 56–57) with the physical sensors
# The measurements are the aircraft sensors (altitude, pitch, pitch rate, airspeed, angle of attack: the feedback
# part $K_{fb}$) and the reference-filter states (the feed-forward part $K_{ff}$); no modal quantity is measured.
# The equality $M C_y = C_y X$ forces $X$ to leave the measured subspace invariant (in these coordinates a
# different, workable restriction: with the balancing alone the solver failed). The nominal H2 tracking design is
# feasible; the mixed objective at three speeds (below) is not (certified by the solver).

# %%
t0 = time.perf_counter()
of_design = design_lmi(plant_V0, hd.h2_specs(), feedback="output")
t_of = time.perf_counter() - t0
of_res = of_design.channels["tracking:h2"]
output_feedback_message = (f"feasible: bound {of_res.bound:.4g}, achieved {of_res.achieved:.4g} (state-feedback "
                           f"optimum {riccati.level:.4g}); K_fb on {len(of_design.gain_blocks()['feedback'][0])} "
                           f"sensors, K_ff on {len(of_design.gain_blocks()['feedforward'][0])} reference states")
print("static output feedback (M C_y = C_y X):", output_feedback_message)

# %% [markdown]
# ## The state-feedback controllers
# * **H2**: the H2 norm of the tracking channel (references → $W_e e$, $W_u u$; $z_{rigid}$ of slide 53 sees the
#   manoeuvre commands only) at the real 80 m/s plant alone, checked against the LQR Riccati optimum
#   (`norm_lmi_checks`). It ignores the gust and the stresses.
# * **H2/Hg (robust)**: $\rho_t\,\alpha_{H2}^{tracking} + \rho_s\,\alpha_{Hg}^{stress}$ with both LMIs imposed at the
#   fitted plants of 66, 80 and 96 m/s with one Lyapunov matrix; the stress channel ($z_{flexible}$) sees the
#   references and the gust.
# Then the routes to a *guaranteed* robust design: the LFT uncertainty channel of slide 54 with its H∞ norm
# minimised (small gain needs < 1), unscaled and block-scaled, and the polytope covering the speed curve.

# %%
t0 = time.perf_counter()
h2_design = design_lmi(plant_V0, hd.h2_specs())
t_h2 = time.perf_counter() - t0
vertices = [family.fitted_plant(V) for V in robust_vertex_speeds]
mixed_specs = hd.mixed_specs(weights)
t0 = time.perf_counter()
mixed_design = design_lmi(vertices, mixed_specs, accept_inaccurate=True)
t_mixed = time.perf_counter() - t0
print(f"H2: {t_h2:.1f} s, mixed: {t_mixed:.1f} s (status {mixed_design.solution.status})")
try:
    nl.synthesize(vertices, mixed_specs, feedback="output", solver=solver, accept_inaccurate=True)
    of_mixed_message = "feasible"
except LmiError as exc:
    of_mixed_message = str(exc)
print("mixed objective by output feedback:", of_mixed_message)

# %% [markdown]
# ## The mixed objective by output feedback at the nominal plant
# **Static** ($M C_y = C_y X$, the source's structure): the three-speed problem above is infeasible, but at the
# real 80 m/s plant alone the mixed H2 + Hg objective is solved: the "H2/Hg (output feedback)" controller, nominal,
# with the source's sensors and its 2-DOF split. **Dynamic, full order**: the LMIs of Scherer, Gahinet & Chilali
# (IEEE TAC 42(7), 1997; `aselib.control.dynamic_lmi`) with the same sensors give a controller with as many states
# as the plant (17), "H2/Hg (dynamic OF)", also nominal. (Its single-channel optima equal slycot's Riccati-based
# full-order optima in the tests.)
#
# **Why no robust output-feedback design over the speed range.** For a fixed controller of any order and one
# closed-loop Lyapunov matrix $P$, write $P^{-1} = [[X, M], [M', \cdot]]$: the (1,1) block of the Lyapunov
# inequality at a plant $(A_k, B_{u,k})$ is $A_k X + B_{u,k}(D_K C_y X + C_K M') + (\cdot)' < 0$, the
# state-feedback LMI with $W = D_K C_y X + C_K M'$ common to every plant ($C_y$ does not depend on the speed). So a
# robust output-feedback controller over the polygon covering the speed curve would give a state feedback over it
# with one Lyapunov matrix, and that is certified infeasible below (table `routes`, polytope over the fitted range).
# Likewise the small-gain route: for every fixed scaling the full-order output-feedback H∞ optimum is at least the
# state-feedback one (Doyle, Glover, Khargonekar & Francis, IEEE TAC 34(8), 1989), so the least scaled gain by
# output feedback is at least the state feedback's (about 2, below), and it certifies at most the same 72-88 m/s.
# Both facts are theorems applied to numbers this notebook computes; they hold for the fitted model.

# %%
t0 = time.perf_counter()
of_mixed_plant = "the real 80 m/s plant"
try:
    try:
        of_mixed_design = design_lmi(plant_V0, mixed_specs, feedback="output", accept_inaccurate=True)
    except LmiError as exc:      # Clarabel fails on the real plant's data; the fitted centre differs by ~1e-4
        of_mixed_plant = "the fitted 80 m/s plant (the LFT centre; on the real 80 m/s plant the solver failed)"
        of_mixed_design = design_lmi(nominal, mixed_specs, feedback="output", accept_inaccurate=True)
    r_t, r_s = of_mixed_design.channels["tracking:h2"], of_mixed_design.channels["stress:hg"]
    of_mixed_nominal_message = (f"feasible ({of_mixed_design.solution.status}): H2 tracking bound {r_t.bound:.4g}, "
                                f"achieved {r_t.achieved:.4g}; Hg stress bound {r_s.bound:.4g}, achieved "
                                f"{r_s.achieved:.4g}; stabilising at 80 m/s (max Re "
                                f"{of_mixed_design.max_real_pole:.3g} 1/s); designed on {of_mixed_plant}")
except LmiError as exc:
    of_mixed_design, of_mixed_nominal_message = None, str(exc)
t_of_mixed = time.perf_counter() - t0
print("static output feedback, mixed, nominal:", of_mixed_nominal_message)
t0 = time.perf_counter()
dynamic_design = dl.synthesize_dynamic(plant_V0, mixed_specs, solver=solver, accept_inaccurate=True)
t_dynamic = time.perf_counter() - t0
d_t, d_s = dynamic_design.channels["tracking:h2"], dynamic_design.channels["stress:hg"]
dynamic_message = (f"solved ({dynamic_design.solution.status}), {dynamic_design.controller.A.shape[0]}-state "
                   f"controller: H2 tracking bound {d_t.bound:.4g}, achieved {d_t.achieved:.4g}; Hg stress bound "
                   f"{d_s.bound:.4g}, achieved {d_s.achieved:.4g}")
print("full-order dynamic output feedback, mixed, nominal:", dynamic_message)

# %%
robust_plant = speed_lft.add_uncertainty_channel(nominal, lft)
try:
    lft_design = nl.synthesize(robust_plant, [nl.ChannelSpec("delta", "hinf")], solver=solver,
                               accept_inaccurate=True)
    lft_message = f"min ||T_ydelta,udelta||_inf = {lft_design.channels['delta:hinf'].achieved:.4g} (LMI bound " \
                  f"{lft_design.channels['delta:hinf'].bound:.4g})"
except LmiError as exc:
    lft_design, lft_message = None, str(exc)
print("LFT small-gain route:", lft_message)

# %% [markdown]
# The unstructured small gain treats $\Delta$ as any matrix of norm ≤ 1; the speed enters as two repeated scalars,
# $\Delta = \mathrm{diag}(\delta_V I_{r_1}, \delta_V^2 I_{r_2})$, so block scalings $D = \mathrm{blkdiag}(D_1, D_2)$
# that commute with it may be used (`aselib.control.dscaling`: gain and scalings together, least $\gamma$ by bisection,
# each accepted point verified by the scaled closed loop's H∞ norm).

# %%
NEUTRAL = speed_range.NEUTRAL_POLE   # 1/s: the neutral speed mode (its sign and size are solver round-off)


def dense_worst_pole(K_physical, speeds=np.linspace(fit_speeds[0], fit_speeds[-1], 31)):
    return speed_range.worst_pole(K_physical, design_plant, V0, speeds)


try:
    scaled = dscaling.min_scaled_gain(robust_plant, "delta", lft.ranks, rtol=1e-2, solver=solver)
    scaled_message = (f"least scaled gain {scaled.scaled_hinf:.4g} (no verified solution at {scaled.lower:.4g}): "
                      f"{'certifies' if scaled.certifies else 'does not certify'} robust stability")
    out.result("mixnorm.lft.dscaled_gain", scaled.scaled_hinf, "-",
               note="least ||D^1/2 T D^-1/2||_inf of the LFT channel over block scalings and state-feedback gains "
                    "(small gain needs < 1)")
    # what it does certify: |Delta| < 1/gamma, i.e. |dV| < 1/gamma (then |dV^2| < 1/gamma too)
    reach = scaled.reach
    certified = (V0 * (1 - speed_scale * reach), V0 * (1 + speed_scale * reach))
    worst_certified = dense_worst_pole(family.physical_gain(scaled.K), speeds=np.linspace(*certified, 17))
    on_real = speed_range.describe_worst_pole(worst_certified)
    scaled_message += (f"; it certifies the fitted model for |dV| < {reach:.3g}, {certified[0]:.1f}-{certified[1]:.1f} "
                       f"m/s (its gain on the real models there: {on_real})")
    out.result("mixnorm.lft.dscaled_certified_speed_min", certified[0], "m/s",
               note="lower edge of the speed range certified by the scaled small gain (fitted model)")
    out.result("mixnorm.lft.dscaled_certified_speed_max", certified[1], "m/s",
               note="upper edge of the same range")
except LmiError as exc:
    scaled_message = str(exc)
print("D-scaled small gain:", scaled_message)

# %% [markdown]
# The whole objective of slide 54, $\rho_\Delta \gamma_\Delta + \rho_t \alpha_{H2} + \rho_s \alpha_{Hg}$, with the
# H∞ term on the LFT channel at the nominal plant and the H2/Hg terms at the three speeds, is tried too
# ($\rho_\Delta$ in the design file); its gain is checked on the real models across the speed range.

# %%
i_nominal = int(np.argmin(np.abs(np.asarray(robust_vertex_speeds) - V0)))   # the LFT is centred there
try:
    full_objective = nl.synthesize(
        [family.with_uncertainty_channel(P) for P in vertices],
        mixed_specs + [nl.ChannelSpec("delta", "hinf", weights.rho_uncertainty, vertices=(i_nominal,))],
        solver=solver, accept_inaccurate=True)
    r = full_objective.channels["delta:hinf"]
    worst = dense_worst_pole(family.physical_gain(full_objective.K))
    full_objective_message = (f"solved ({full_objective.solution.status}): ||T_ydelta,udelta||_inf bound {r.bound:.4g}, "
                              f"achieved {r.achieved:.4g}; on the real models 66-96 m/s max Re(pole) = {worst:.2g} 1/s"
                              f"{' (unstable between the vertices: not used)' if worst >= 0 else ''}")
except LmiError as exc:
    full_objective_message = str(exc)
print("slide-54 objective with the H-infinity term:", full_objective_message)
# %% [markdown]
# **A guaranteed design on part of the range.** The scaled small gain can carry the H2/Hg terms under one $X$
# (`ChannelSpec(..., scaling_blocks=...)`): the nominal H2 + Hg objective with $\|D^{1/2} T D^{-1/2}\|_\infty \le$
# the design file's level (2.2, above the least achievable ≈ 1.98) certifies robust stability of the *fitted* model
# for $|\delta_V| < 1/2.2$: the "H2/Hg/H∞ (guaranteed)" controller, the closest to the source's structure that this
# plant allows.

# %%
guaranteed_specs = mixed_specs + [nl.ChannelSpec("delta", "hinf", 0.0, scaled_level, scaling_blocks=lft.ranks)]
t0 = time.perf_counter()
guaranteed_design = design_lmi(robust_plant, guaranteed_specs, accept_inaccurate=True)
t_guaranteed = time.perf_counter() - t0
g_reach = min(1.0, 1.0 / guaranteed_design.channels["delta:hinf"].achieved)
guaranteed_range = (V0 * (1 - speed_scale * g_reach), V0 * (1 + speed_scale * g_reach))
guaranteed_message = (f"solved ({guaranteed_design.solution.status}): scaled gain "
                      f"{guaranteed_design.channels['delta:hinf'].achieved:.4g} <= {scaled_level:g}, certifies "
                      f"{guaranteed_range[0]:.1f}-{guaranteed_range[1]:.1f} m/s for the fitted model")
print("guaranteed mixed design:", guaranteed_message)
out.result("mixnorm.guaranteed.certified_speed_min", guaranteed_range[0], "m/s",
           note="lower edge of the speed range certified by the guaranteed design's scaled small gain (fitted model)")
out.result("mixnorm.guaranteed.certified_speed_max", guaranteed_range[1], "m/s", note="upper edge")
# %% [markdown]
# **The polytopic route.** For $V_{min} \le V \le V_{max}$ the point $(\delta_V, \delta_V^2)$ lies in the polygon
# bounded by the chord of the parabola and its tangents (`speed_lft.covering_polygon`; the slide-58 triangle is the
# two-tangent case on $[-1, 1]$), so the mixed LMIs with one $X$ at its vertices hold at every speed between: over
# the fitted range, and, as an independent check of the scaled small gain, over the guaranteed design's range.
# Without hard bounds the H2/Hg LMIs are feasible exactly when a common quadratic Lyapunov function and a state
# feedback stabilise every vertex, so an infeasibility certificate rules that out for the polygon.

# %%
full_route = speed_range.polytope_route(family, fit_speeds[0], fit_speeds[-1], polygon_tangents, mixed_specs,
                                        dense_worst_pole, solver=solver)
reduced_route = speed_range.polytope_route(family, *guaranteed_range, polygon_tangents, mixed_specs, dense_worst_pole,
                                           solver=solver)
full_polytope, full_polytope_message = full_route.design, full_route.message
reduced_polytope, reduced_polytope_message = reduced_route.design, reduced_route.message
print("polytope, fitted range:", full_polytope_message)
print("polytope, guaranteed range:", reduced_polytope_message)

# %%
out.table("routes", ["route", "outcome"],
          [["static output feedback, M C_y = C_y X (slides 56-57), H2 tracking, nominal plant", output_feedback_message],
           ["static output feedback, mixed H2 + Hg at 66, 80, 96 m/s", of_mixed_message],
           ["static output feedback, mixed H2 + Hg, nominal 80 m/s plant (the 'H2/Hg (output feedback)' controller)",
            of_mixed_nominal_message],
           ["full-order dynamic output feedback (Scherer, Gahinet & Chilali 1997), mixed H2 + Hg, nominal 80 m/s "
            "plant (the 'H2/Hg (dynamic OF)' controller)", dynamic_message],
           ["robust output feedback (any order) with one Lyapunov matrix over the polygon covering the fitted range",
            "none exists: it would give a state feedback with one Lyapunov matrix over that polygon (the (1,1) block "
            "of the closed-loop Lyapunov inequality), which is certified infeasible (row 'polytope covering the "
            "curve' below)"],
           ["robust output feedback by the scaled small gain",
            "certifies at most what state feedback does (the output-feedback H-inf optimum is never below the "
            "state-feedback one for a fixed scaling): the range of the row 'LFT channel with block scalings'"],
           ["LFT channel, min ||T_ydelta,udelta||_inf (small gain needs < 1)", lft_message],
           ["LFT channel with block scalings D = blkdiag(D1, D2) (repeated scalars dV, dV^2)", scaled_message],
           [f"slide-54 objective: rho_delta = {weights.rho_uncertainty:g} on gamma_delta (nominal) + H2 + Hg "
            "(66, 80, 96 m/s)", full_objective_message],
           [f"H2 + Hg (nominal) with the scaled small gain <= {scaled_level:g} (the 'guaranteed' controller)",
            guaranteed_message],
           [f"polytope covering the curve, {fit_speeds[0]:g}-{fit_speeds[-1]:g} m/s ({polygon_tangents} tangents), "
            "H2 + Hg", full_polytope_message],
           [f"polytope covering the curve over the guaranteed range {guaranteed_range[0]:.1f}-"
            f"{guaranteed_range[1]:.1f} m/s, H2 + Hg", reduced_polytope_message]],
          caption="The source's output feedback, the guaranteed robust routes and the full slide-54 objective on "
                  "the HALE plant")
designs = {"H2": h2_design, "H2/Hg (robust)": mixed_design, "H2 (output feedback)": of_design,
           "H2/Hg/Hinf (guaranteed)": guaranteed_design, "H2/Hg (output feedback)": of_mixed_design,
           "H2/Hg (dynamic OF)": dynamic_design}
designs = {name: d for name, d in designs.items() if d is not None}
TAG = {"H2": "h2", "H2/Hg (robust)": "mixed", "H2 (output feedback)": "h2_of", "H2/Hg/Hinf (guaranteed)": "guaranteed",
       "H2/Hg (output feedback)": "output_feedback.mixed", "H2/Hg (dynamic OF)": "output_feedback.dynamic"}
ARRAY_TAG = {name: tag.replace(".", "_") for name, tag in TAG.items()}
COLOR = {"H2": "C0", "H2/Hg (robust)": "C3", "H2 (output feedback)": "C2", "H2/Hg/Hinf (guaranteed)": "C1",
         "H2/Hg (output feedback)": "C4", "H2/Hg (dynamic OF)": "C5"}
FEEDBACK = {name: getattr(d, "feedback", "dynamic") for name, d in designs.items()}
# state feedback: the gain on the physical states; output feedback: u = K y needs no conversion; dynamic: the
# controller itself (it reads the measurements, which are the same in every coordinates)
K = {name: (family.physical_gain(d.K) if FEEDBACK[name] == "state" else d.K if FEEDBACK[name] == "output"
            else d.controller) for name, d in designs.items()}
P0 = design_plant(V0)


def channel_loop(name, plant, channel):
    """Channel `channel` of `plant` (a plant in the family's coordinates) closed by controller `name`."""
    d = designs[name]
    if FEEDBACK[name] == "dynamic":
        return dl.closed_loop(plant, d.controller, channel)
    return plant.closed_loop(d.K, channel, d.feedback)


def delta_hinf(name):
    """||T_ydelta,udelta||_inf about the fitted nominal, or None where the loop is unstable there."""
    cl = channel_loop(name, robust_plant, "delta")
    return nl.hinf_norm(cl) if np.linalg.eigvals(cl.A).real.max() < 0 else None


delta_norm = {name: delta_hinf(name) for name in designs}
print("||T_ydelta,udelta||_inf of the controllers:", delta_norm)
rows = []
for name, d in designs.items():
    for key, res in d.channels.items():
        # the only designed delta:hinf term is the guaranteed design's, and it bounds the *scaled* norm
        label = key + (" (scaled)" if key == "delta:hinf" else "")
        rows.append([name, label, "nominal" if len(res.achieved_per_vertex) == 1 else
                     ", ".join(f"{v:g}" for v in robust_vertex_speeds) + " m/s", res.bound, res.achieved, res.gap])
    for ch, norm in (("tracking", "h2"), ("stress", "hg")):
        if f"{ch}:{norm}" not in d.channels:
            rows.append([name, f"{ch}:{norm}", "nominal (not designed)", None,
                         nl.achieved_norm(channel_loop(name, plant_V0, ch), norm), None])
    where = "LFT channel, unscaled" + ("" if "delta:hinf" in d.channels else " (not designed)")
    rows.append([name, "delta:hinf", where, None,
                 "unstable at the fitted nominal" if delta_norm[name] is None else delta_norm[name], None])
rows.append(["LQR (Riccati)", "tracking:h2", "nominal", None, riccati.level, None])
out.table("norms", ["controller", "channel:norm", "plants", "LMI bound", "achieved (closed loop)",
                    "bound/achieved - 1"], rows,
          caption="Each norm recomputed from the closed loop (Gramians, python-control H-inf) against its LMI bound")
for name, d in designs.items():
    for key, res in d.channels.items():
        tag = key.replace(":", "_") + ("_scaled" if key == "delta:hinf" else "")
        out.result(f"mixnorm.{TAG[name]}.{tag}.bound", res.bound, "-", note="LMI bound on the norm (worst vertex)")
        out.result(f"mixnorm.{TAG[name]}.{tag}.achieved", res.achieved, "-", note="recomputed from the closed loop")
out.result("mixnorm.h2.tracking_h2.riccati_optimum", riccati.level, "-", note="LQR Riccati optimum, independent")
for name, v in delta_norm.items():
    if v is not None:
        out.result(f"mixnorm.{TAG[name]}.delta_hinf.achieved", v, "-", note="small gain would need < 1")

# %% [markdown]
# ## Closed-loop stability over the speed range, on the real models (not the fit)

# %%
dense = np.linspace(fit_speeds[0], fit_speeds[-1], dense_speeds_n)
max_re = {name: {"reduced": [], "full": []} for name in K}
for V in dense:
    reduced, full = design_plant(V), hd.hale_design_plant(simulation_model(V), weights)
    for name, k in K.items():
        max_re[name]["reduced"].append(hd.closed_loop_poles(k, P0, reduced, FEEDBACK[name]).real.max())
        max_re[name]["full"].append(hd.closed_loop_poles(k, P0, full, FEEDBACK[name]).real.max())
fig, ax = plt.subplots(figsize=(7, 4.2))
for name in K:
    ax.plot(dense, max_re[name]["reduced"], color=COLOR[name], ls="--", label=f"{name}, synthesis model")
    ax.plot(dense, max_re[name]["full"], color=COLOR[name], label=f"{name}, full model (Jones, 6 modes)")
ax.axhline(0, color="k", lw=0.8)
ax.set_yscale("symlog", linthresh=1e-3)
ax.set_xlabel("Airspeed V (m/s)")
ax.set_ylabel("max Re(closed-loop pole) (1/s)")
ax.set_title("Closed-loop stability, 66-96 m/s")
ax.legend(fontsize=8, loc="center left")
out.figure(fig, "stability_vs_speed", speed=dense, **{f"{ARRAY_TAG[n]}_{m}": np.array(v)
                                                      for n in max_re for m, v in max_re[n].items()})


for name in K:
    tag = TAG[name]
    for model, what in (("full", "full simulation model"), ("reduced", "synthesis model")):
        value, neutral = speed_range.saved_slowest_pole(max_re[name][model])
        out.result(f"mixnorm.{tag}.max_real_pole_66_96.{model}", value, "1/s",
                   note=f"max over {len(dense)} speeds 66-96 m/s of max Re(pole), {what}{neutral}")

# %% [markdown]
# ## Responses (layout of slides 59–64), simulated on the full model
# Load factor $n = 1 + \Delta n$ (g); altitude change (m); root bending moment *increment* over the 1-g trim
# value (N m; the gust panels of slide 62 start at 0, so the slides plot increments); spanwise maximum over time of
# the total bending stress $|\sigma_{trim}(y) + \Delta\sigma(y, t)|$ at the spar's outer fibre (MPa).

# %%
span = hd.spanwise_stress_modal(ac_sim)
half_span = ac_sim.data["geometry.wing_span"] / 2
cases = [("maneuver", V, maneuver_duration, maneuver_dt) for V in maneuver_speeds] + \
        [("gust", V, gust_duration, gust_dt) for V in gust_speeds]
responses = hd.simulate_cases(simulation_model, K, P0, weights, FEEDBACK, span, cases, altitude_command=h_cmd,
                              gust_amplitude=gust_amp, gust_length=gust_length, gust_start=gust_t0)


def stable_at(name, V):
    """Whether controller `name` keeps the full model stable at V (neutral speed mode allowed)."""
    return max_re[name]["full"][int(np.argmin(np.abs(dense - V)))] <= NEUTRAL


def cut_index(kind, V, name):
    """Samples of controller `name`'s response kept in the figure (all for a stable loop)."""
    r = responses[(kind, V, name)]
    if stable_at(name, V):
        return len(r["t"])
    return speed_range.cut_index(r, [responses[(kind, V, n)] for n in K if stable_at(n, V)])


def case_figure(kind, V):
    curves = [ResponseCurve(name, ARRAY_TAG[name], COLOR[name], responses[(kind, V, name)], stable_at(name, V),
                            cut_index(kind, V, name)) for name in K]
    what = "Altitude manoeuvre" if kind == "maneuver" else f"1-cos gust, L_g = {gust_length:g} m"
    fig, arrays = case_figure_of(curves, span, ac_sim_trim[V], half_span, n_sim, V,
                                 f"{what}, V = {V:g} m/s (full model)")
    out.figure(fig, f"{kind}_{V:g}", **arrays)
    plt.show()


ac_sim_trim = {V: simulation_model(V).trim.xi for _, V, _, _ in cases}


for kind, V, _, _ in cases:
    case_figure(kind, V)

# %% [markdown]
# ## Peak values against the slides' axis ranges (figure-level comparison)
# Each slide's axis range bounds the plotted curves of its two controllers (H2 and H2/H∞); our value is the
# envelope over our counterparts, "H2", "H2/Hg (robust)" and "H2/Hg/Hinf (guaranteed)", where each is stable (the
# output-feedback curve is ours, not the slides').
# Status rule: an axis limit is not a computed value, and the source's weights, command and gust
# amplitude are unknown, so nothing is `reproduced`: inside the slide's axis range → `not-reproducible` (consistent
# with the figure, nothing more can be said); outside it → `differs` (the reason in the note).

# %%
SLIDE_CONTROLLERS = ("H2", "H2/Hg (robust)", "H2/Hg/Hinf (guaranteed)")


def envelope(kind, V, quantity):
    return speed_range.envelope([responses[(kind, V, n)] for n in SLIDE_CONTROLLERS if stable_at(n, V)], quantity)


paper = load_paper_file(out.paper_dir / "04_mixed_norm_lmi.yaml")
axis = {e.id: e.value for e in paper}
peak_rows = []
for e in paper:
    parts = e.id.split(".")
    if e.kind != "result" or not parts[-1].startswith("axis_"):
        continue
    case, quantity, which = parts[1], parts[2], parts[3]
    kind, V = case.split("_")[0], float(case.split("_")[1])
    lo, hi = envelope(kind, V, quantity)
    value = lo if which == "axis_min" else hi
    other = axis.get(f"mixnorm.{case}.{quantity}.{'axis_max' if which == 'axis_min' else 'axis_min'}")
    a_lo = e.value if which == "axis_min" else (other if other is not None else 0.0)
    a_hi = e.value if which == "axis_max" else (other if other is not None else np.inf)
    inside = e.admits(value)     # an axis limit is a bound (README, "Status words"): our curve within it
    unstable = [n for n in SLIDE_CONTROLLERS if not stable_at(n, V)]
    note = (f"figure-level: our {'minimum' if which == 'axis_min' else 'maximum'} over H2, H2/Hg and H2/Hg/Hinf "
            f"{value:.4g} {e.unit}; range of our curves [{lo:.4g}, {hi:.4g}], slide axis "
            f"[{a_lo:.4g}, {a_hi:.4g}]; ")
    for n in [n for n in SLIDE_CONTROLLERS if stable_at(n, V)]:
        y = speed_range.plotted_quantity(responses[(kind, V, n)], quantity)
        note += f"{n} [{y.min():.4g}, {y.max():.4g}]; "
    if unstable:
        note += f"{', '.join(unstable)} unstable at this speed on our model (diverging, left out of the envelope); "
    if inside:
        status = None
        note += ("within the slide's axis (a bound: our curve would fit the source's plot); the weights are unknown, "
                 "so this is all an axis limit can say")
    else:
        status = "differs"
        note += ("outside the slide's axis range: our assumed weights/command/gust amplitude and our aircraft model "
                 "(sized in notebook 02, not the source's) give other amplitudes")
    out.result(e.id, value, e.unit, status=status, note=note)
    peak_rows.append([e.id, e.value, value, lo, hi, out.results[e.id].status])
for name in K:
    tag = TAG[name]
    for kind, V, _, _ in cases:
        if not stable_at(name, V):
            continue
        r = responses[(kind, V, name)]
        out.result(f"mixnorm.{kind}_{V:g}.{tag}.peak_max_stress", float(r["max_stress"].max() / 1e6), "MPa",
                   note="spanwise maximum of |trim + incremental| bending stress")
        out.result(f"mixnorm.{kind}_{V:g}.{tag}.peak_abs_root_moment_increment",
                   float(np.abs(r["root_bending_moment"]).max()), "N m", note="")
for kind, V, _, _ in cases:
    for name in ("H2/Hg (robust)", "H2/Hg/Hinf (guaranteed)"):
        if not (stable_at("H2", V) and stable_at(name, V)):
            continue
        ratio = responses[(kind, V, name)]["max_stress"].max() / responses[(kind, V, "H2")]["max_stress"].max()
        out.result(f"mixnorm.{kind}_{V:g}.max_stress_{TAG[name]}_over_h2", ratio, "-",
                   note=f"ratio of the spanwise-maximum stress peaks, {name} / H2 (where both are stable)")
out.table("peaks_vs_axes", ["id", "slide axis limit", "ours", "our min", "our max", "status"], peak_rows,
          caption="Envelope of the H2, H2/Hg and H2/Hg/Hinf responses vs the slides' printed axis limits (figure-level)")

# %% [markdown]
# **The slides' claims.** Slides 60, 62 and 64 show the mixed H2/H∞ design (our H2/Hg/Hinf, guaranteed) lowering
# the spanwise maximum stress below the H2 design's, and slides 59–64 fly both designs at 68, 80 and 96 m/s. The
# stress orderings are checked on the peaks recorded above; the flying range on the closed-loop poles of the full
# model over the dense speed grid (the neutral speed mode allowed). All rest on the design mass (calibrated).

# %%
for case in ("maneuver_80", "gust_80", "gust_68"):
    ids = [f"mixnorm.{case}.{tag}.peak_max_stress" for tag in ("guaranteed", "h2")]
    if all(i in out.results for i in ids):
        record = out.source(f"mixnorm.claim.{case}.mixed_lowers_stress").form.evaluate(
            {i: out.results[i].value for i in ids})
        out.claim(f"mixnorm.claim.{case}.mixed_lowers_stress",
                  **({} if record.holds else {"status": "contradicted",
                                              "note": "our H2/Hg/Hinf design stresses the wing more than our H2 here"}))
    else:
        out.claim(f"mixnorm.claim.{case}.mixed_lowers_stress", status="not-reproducible",
                  note="one of the two designs is unstable at this speed on our model: no stress to compare")
for name, cid in (("H2", "mixnorm.claim.h2_flies_68_96"), ("H2/Hg/Hinf (guaranteed)", "mixnorm.claim.mixed_flies_68_96")):
    growth = np.array(max_re[name]["full"]) - NEUTRAL
    holds = out.source(cid).form.evaluate(growth, dense).holds
    out.claim(cid, values=growth, grid=dense, **({} if holds else {
        "status": "contradicted",
        "note": f"{name} loses stability inside the range on our model (certified range of the guaranteed design "
                f"{guaranteed_range[0]:.0f}-{guaranteed_range[1]:.0f} m/s; its polytopic LMIs over 66-96 m/s are "
                "infeasible); the H2/Hg (robust) design stays stable over the grid but raises the stress"}))
out.claim("mixnorm.claim.quadratic_speed_model", observed=bool(max(misfit) < 0.01),
          note=f"largest relative entry misfit of the quadratic at the check speeds: {max(misfit):.2e}")

# %% [markdown]
# ## What the figures show
# * The fit of slide 58 matches the real models between the fit speeds to a few 1e-4 (relative), and its LFT
#   reproduces the fit exactly. No design is guaranteed over the whole fitted range: the polytopic LMIs over it are
#   certified infeasible (table `routes`; the polygon contains the curve, so this is not a proof for the curve).
#   The block scalings
#   lower the small-gain level from about 100 to about 2 and so certify about half the range, roughly 72-88 m/s
#   (`dscaled_certified_speed_*`), and the polytope over that range is feasible: two independent guaranteed routes
#   agree. The full slide-54 objective with its H∞ term gives a gain unstable between the vertices.
# * With the LMIs solved to their optimum (table `coordinates`: the H2 LMI now equals the Riccati optimum to
#   1e-6), the nominal H2 design is fragile: stable from 66 to 80 m/s, its design speed, and unstable from 81 m/s
#   up (poles up to +8 1/s at 96 m/s; figure `stability_vs_speed`), so at 96 m/s (slide 63's case) it diverges.
#   The earlier version of this notebook (balancing-only coordinates, fitted nominal plant) used an LMI gain 65 %
#   above that plant's optimum, which happened to stay stable to about 91 m/s: its robustness was a solver artefact.
# * The source's static output feedback (nominal H2 and nominal mixed H2/Hg, physical sensors) and the multi-vertex
#   mixed design do not diverge anywhere from 66 to 96 m/s on either model; the output-feedback designs leave the
#   speed mode (no throttle) neutral, their slowest poles within 3e-4 1/s of the axis (saved as 0 in
#   `max_real_pole_66_96`); the multi-vertex design's slowest pole is now -4.2e-4 1/s.
# * The multi-vertex mixed design, re-solved in its own Lyapunov coordinates, reaches its LMI optimum (objective
#   446.9, 24 % below the single solve's 552: that solve had stopped early, its X spanning six decades) and repeats
#   under round-off twins (gain 6e-4). Its controller is therefore not the one of the earlier version of this
#   notebook: its stress peaks are still *above* H2's (2.07 of H2's in the 80 m/s manoeuvre, 1.31 in the 80 m/s
#   gust, 1.71 at 68 m/s: `max_stress_*_over_h2`), and it climbs about 81 of the 100 m at 80 m/s in 40 s. With our
#   weights it does not show the slides' claim; its common Lyapunov matrix over three speeds dominates it.
# * The slides' qualitative claim, lower stresses with the mixed controller than with H2, holds for the guaranteed
#   H2/Hg/H∞ design (the source's structure: H2 tracking, Hg stress and an H∞ bound on the uncertainty channel, here
#   block-scaled) at 80 m/s: its stress peaks are about 0.54 of H2's in the manoeuvre and 0.85 in the gust (0.97
#   in the 68 m/s gust), at the price of a slower climb (about 66 of the 100 m in 40 s) — the trade of slides
#   59-62. It is certified for 72-88 m/s only (fitted model) and on the real models it loses stability, slowly
#   (+1.4e-3 1/s at 96 m/s), above about 90 m/s, so slide 63's 96 m/s case is out of its reach.
# * The claim holds too for the *nominal static output-feedback* mixed design, the source's own structure: stress
#   peaks 256 MPa against H2's 375 in the 80 m/s manoeuvre (0.68), 179 against 235 in the 80 m/s gust, 174 against
#   208 at 68 m/s, and it stays stable (neutral speed mode) up to 96 m/s where H2 diverges, climbing 85 of the 100 m.
#   It is not guaranteed off 80 m/s, and its numbers move by about 1 % under round-off twins (below). The full-order
#   dynamic output-feedback design of the same nominal problem is stable only from 79 to 84 m/s on the real models:
#   a nominal full-order design does not carry over in speed, and it is drawn dashed (cut where it diverges) at 68
#   and 96 m/s.
# * The LMI bounds of the mixed and output-feedback designs are far above the achieved norms (one Lyapunov matrix
#   for two channels and three vertices; the structure M C_y = C_y X): every bound holds (verified), but it is a
#   loose certificate, as the library's notes predicted.
# * What moved in this version and why: the multi-vertex mixed design (its LMI now solved to its optimum, see
#   above), the guaranteed design by what round-off moves its solve (against the previous version: stress norm 3.5 %,
#   stress peaks 1.5 %), two output-feedback designs added
#   (`mixnorm.output_feedback.mixed.*`, `mixnorm.output_feedback.dynamic.*`), the figures now drawing every design
#   with unstable ones dashed and cut at a cross where they diverge, the legend below the axes; and the notebook's
#   cross-machine tolerance is back to the default, with the round-off-sensitive numbers named (last section).
# * Amplitudes differ from the slides' axes where noted (e.g. the gust's altitude excursion): the weights, the
#   command, the gust amplitude and the aircraft's structure are assumptions here.

# %%
for key in ("mixnorm.maneuver.speed_80", "mixnorm.maneuver.speed_96"):
    out.result(key, maneuver_speeds[0] if key.endswith("80") else maneuver_speeds[1], "m/s")
out.result("mixnorm.gust.speed_80", gust_speeds[0], "m/s")
out.result("mixnorm.gust.speed_68", gust_speeds[1], "m/s")
out.result("mixnorm.gust.length", gust_length, "m")
out.result("mixnorm.maneuver.duration", maneuver_duration, "s")
out.result("mixnorm.gust.duration", gust_duration, "s")
# Wall times vary from run to run: printed, not saved (benchmarks/04_norm_lmi.py measures them).
print(f"synthesis wall time with {solver}: H2 {t_h2:.2f} s, mixed (3 vertices) {t_mixed:.2f} s, "
      f"output feedback {t_of:.2f} s, guaranteed {t_guaranteed:.2f} s")
print(f"notebook compute time so far {time.perf_counter() - t_start:.1f} s")

# %% [markdown]
# ## Round-off twins: which designs repeat
# Each design LMI was solved twice on this machine, the second time with the plant matrices multiplied entry by entry
# by 1 + 1e-13 n (n standard normal): a round-off-sized change, smaller than what two machine types' BLAS differ by.
# Before the Lyapunov coordinates, the robust H2/Hg design's LMI optimum moved by 1 % and its gain by 1.5 % (its
# solve had stopped 24 % above the optimum, its X spanning six decades); re-solved in its own Lyapunov coordinates it
# reaches the optimum and its gain moves by 6e-4, its achieved norms by at most 8e-4. The H2 designs (state and
# output feedback) move by less than 1e-4. Three designs still move beyond the portable 1e-3: the guaranteed
# H2/Hg/H∞ design (its re-solve in Lyapunov coordinates fails, so it keeps its first solve: gain 1.3 %, scaled gain
# 0.9 %, stress norm 0.4 %), the static output-feedback mixed design (no re-solve succeeds: gain 3 %, norms 1 %) and
# the dynamic output-feedback design (stress norm 0.25 %). Their numbers (results, the norm, route and peak tables)
# are declared round-off sensitive below, so the portable comparison checks their structure and statuses only. So are
# the response figures: simulated with the twin of the static output-feedback mixed design, the 80 m/s manoeuvre's
# elevator history moves by 8 % of its largest value and the root stress by 6.6 % (beyond the portable 2 %), and the
# stability figure, whose near-neutral slowest poles are round-off. The strict same-machine comparison still checks
# every value; everything else in this notebook is compared at the default portable tolerances.

# %%
TWIN_REASON = ("round-off twins (plant entries times 1 + 1e-13 n, measured on one machine): the {what} moves by "
               "{how}; the LMI optimum is reached only to the solver's accuracy on this ill-conditioned problem")
SENSITIVE = {"guaranteed": ("guaranteed H2/Hg/Hinf design", "1.3 % (gain), 0.9 % (scaled gain), 0.4 % (stress norm)"),
             "output_feedback.mixed": ("static output-feedback mixed design", "3 % (gain), 1 % (norms)"),
             "output_feedback.dynamic": ("dynamic output-feedback design", "0.25 % (stress norm)")}
for tag, (what, how) in SENSITIVE.items():
    names = [rid for rid in out.results if f".{tag}." in rid or rid.endswith(f"_{tag}_over_h2")]
    out.round_off_sensitive(names, TWIN_REASON.format(what=what, how=how))
claims_on_sensitive = [rid for rid in out.results if rid.startswith("mixnorm.claim.") and
                       ("lowers_stress" in rid or rid == "mixnorm.claim.mixed_flies_68_96")]
out.round_off_sensitive(claims_on_sensitive,
                        TWIN_REASON.format(what="guaranteed design (these claims read its peaks and growth rates)",
                                           how="1.3 % (gain), 0.4 % (stress norm)"))
out.round_off_sensitive(["norms", "routes", "peaks_vs_axes"],
                        TWIN_REASON.format(what="guaranteed and output-feedback mixed designs' numbers in these tables",
                                           how="up to 3 % (gain)"))
out.round_off_sensitive([f"{kind}_{V:g}" for kind, V, _, _ in cases],
                        TWIN_REASON.format(what="static output-feedback mixed design's simulated 80 m/s manoeuvre",
                                           how="8 % (elevator), 6.6 % (root stress), 0.9 % (load factor) of each "
                                               "history's largest value"))
out.round_off_sensitive("stability_vs_speed",
                        "the slowest poles of the designs that leave the speed mode neutral lie within 3e-4 1/s of the "
                        "axis and change size and sign with the solver's round-off; the output-feedback mixed "
                        "designs' gains move by up to 3 % under round-off twins")
out.round_off_sensitive([e.id for e in paper if e.id in out.results and e.id.split(".")[-1].startswith("axis_")],
                        TWIN_REASON.format(what="envelope over H2, H2/Hg and the guaranteed design",
                                           how="up to 0.4 % with the guaranteed design's curves"))

# %%
out.finish()
