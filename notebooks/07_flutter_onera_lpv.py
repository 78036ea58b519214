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
# # 07 — Active flutter suppression: wing section, ONERA stall, LPV H2 control
# Reproduces talk slides 88–95 (W. Fan, H. H. T. Liu, R. Kwong, ASME DSCC 2014). The source's claims: a plunge–pitch
# section with a trailing-edge flap (slides 89–90) and ONERA dynamic-stall aerodynamics on a NACA 0012 has its
# **linear flutter at 11 m/s** and **first LCOs at 10.6 m/s** (slide 92); an **LPV H2 gain-scheduled state feedback**
# designed on the grid U = 10…15 m/s, eps = 1, 0.8, 0.5 with |U'| ≤ 1 m/s² gives **gamma = 8.207** (slides 91–92) and
# suppresses the oscillations with a ±15° flap (slides 93–95), better than an LQR designed at one speed.
#
# The talk gives no section data. Assumptions where it is silent (all in `data/07_flutter_onera_lpv_section.yaml`
# with their reasons): the Texas A&M test section of Ko, Kurdila & Strganac (JGCD 1997) for b, a, masses, k_h,
# damping, lift and flap coefficients; the **total mass in the coupling term** (slide 90 writes one m); the **pitch
# stiffness fitted** so that the linear flutter speed is 11 m/s (so that number is `calibrated`, and the LCO onset is
# then a prediction); the **static NACA 0012 lift curve from the published tables** of Sheldahl & Klimas (Sandia
# SAND80-2114, 1981) at the rig's Reynolds number (about 2e5 for the 0.27 m chord; `data/07_flutter_onera_lpv_
# naca0012_lift.yaml`); Peters' (1985) ONERA stall constants; zero mean angle of attack; a hardening pitch spring for
# the nonlinear runs only (slide 89's springs are linear: the notebook shows what happens without it); the H2 index on
# the physical states exactly as slide 91 writes it (B1 = I, C = I), so the one weight the talk does not give, the
# input weight w_u, is the only knob of gamma, and gamma can only be bracketed by sweeping it.

# %% tags=["parameters"]
section_file = "../data/07_flutter_onera_lpv_section.yaml"  # model inputs with sources and assumptions
lift_table_file = "../data/07_flutter_onera_lpv_naca0012_lift.yaml"  # NACA 0012 static lift, Sheldahl & Klimas 1981
reynolds_speed = 10.6        # m/s, the speed whose Reynolds number selects the static lift curve (the source's onset)
flutter_target = 11.0        # m/s, the source's linear flutter speed (slide 92), used to fit k_theta
refit_k_theta = True         # refit k_theta here (False: use the file's value)
speed_plot = [5.0, 16.0]     # m/s, range of the damping/frequency figure
lco_speeds_down = [5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 9.0, 10.0, 11.0, 12.0]   # m/s, decreasing sweep (large motion)
lco_speeds_up = [9.0, 10.0, 10.5, 11.0, 11.5, 12.0, 12.5, 13.0, 14.0]  # m/s, increasing sweep (from a small one)
lco_time = 6.0               # s per run of the decreasing sweeps (short: the continuation carries the state on)
lco_time_up = 15.0           # s per run of the increasing sweep (the growth just above the Hopf point is slow)
lco_threshold = 0.05         # rad, a sustained pitch oscillation above this counts as an LCO
theta_small = 0.02           # rad, initial pitch of the increasing sweep
theta_large = 0.3            # rad, initial pitch of the decreasing sweep
stall_angles_deg = [9.0, 10.0, 11.0, 12.0]  # stall angle of the smooth stand-in curve, for the onset sensitivity
lco_speeds_sensitivity = [8.5, 9.0, 9.5, 10.0, 10.5, 11.0, 11.5]  # m/s, decreasing sweeps of that sensitivity
lco_speeds_columns = [5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 9.0, 10.0]  # m/s, decreasing sweeps with each table column
lco_speeds_linear = [4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0]  # m/s, decreasing sweep with linear springs
design_speeds = [10.0, 11.0, 12.0, 13.0, 14.0, 15.0]   # m/s, slide 92
design_eps = [1.0, 0.8, 0.5]  # flap effectiveness grid, slide 92
rate_bound = 1.0              # m/s^2, slide 92
input_weight = 1.0            # w_u (1/rad), weight of the flap angle in z = [x; w_u beta] (assumption: source silent)
input_weights_bracket = [0.01, 0.03, 0.1, 0.3, 1.0, 3.0]   # w_u sweep to bracket the source's gamma
solver_state_scale = [0.01, 0.1, 0.1, 1.0, 0.1, 0.1]  # m, rad, m/s, rad/s, m, m: solver variables only (gamma invariant)
solver_input_scale = 0.1      # rad, likewise for the flap angle
lqr_speed = 11.0              # m/s, the single design point of the LQR comparison (eps = 1)
flap_limit_deg = 15.0         # slide 92
sim_time = 20.0               # s, closed-loop runs (slides 93-95)
theta0 = 0.25                 # rad, initial pitch of the closed-loop runs
theta0_sweep = [0.1, 0.15, 0.2, 0.25]   # rad, initial pitches tried for the claims of slides 93-95
ramp = [9.0, 15.0, 0.3]       # m/s start, end, m/s^2 rate of the speed ramp
ramp_pitch0 = 0.05            # rad, initial pitch of the ramp runs

# %%
import math
import time

import matplotlib.pyplot as plt
import numpy as np
from dataclasses import replace

from aselib.aero.onera import load_lift_table
from aselib.control import lpv
from aselib.aircraft.section import typical_section as ts
from aselib.aircraft.section.closed_loop import closed_loop_metrics, final_pitch_amplitude_deg, oscillation_persists, \
    panel_extremes
from aselib.aircraft.section.plots import closed_loop_figure
from aselib.pipeline.outputs import PAPER_DIR, NotebookOutputs
from aselib.pipeline.provenance import load_all_paper_values
from aselib.pipeline.status_rules import axis_limit_verdict
from aselib.pipeline.sweep import map_cases

out = NotebookOutputs("07_flutter_onera_lpv")
out.cross_machine_tolerance(0.05, "measured 2026-12-17 between two machine types: the adaptive-step ONERA limit-cycle and closed-loop runs differ pointwise by up to 1.9 % of their scale, the scalar results by up to 2e-4")
paper = load_all_paper_values(PAPER_DIR)
clock = time.perf_counter()


def status(result_id, word):
    """The status word for ids the source prints (data/paper); own quantities take none."""
    return word if result_id in paper else None


# %% [markdown]
# ## The flutter function on a published typical section
# `ts.flutter_speed` takes any section in the classical nondimensional form. On Hodges & Pierce's problem-5.5
# section (2011; a = -1/5, x_theta = 0.1, r^2 = 6/25, mu = 20, omega_h/omega_theta = 2/5) its answer with each
# approximation of Theodorsen's function sits beside the published one. Both published values are second-hand
# quotations that name their aerodynamic model (the book could not be read here; `tests/aircraft/section/test_typical_section.py`
# gives the exact routes): 2.165 / 0.6545 with Peters' 6-state inflow (quoted by AeroBeams.jl), 2.170 / 0.6443 as
# the problem's printed answer (quoted in a public script), which R. T. Jones's lags reproduce to every digit.

# %%
from aselib.aero.strip import peters_inflow

HP = dict(a=-0.2, x_theta=0.1, r2=6 / 25, mu=20.0, omega_ratio=0.4)
hp_jones = ts.flutter_speed(**HP, semichord=1.0, density=1.0, omega_theta=1.0)
_peters6 = peters_inflow(6)
hp_peters = ts.flutter_theodorsen_exact(**HP, lift_deficiency=lambda k: _peters6.lift_deficiency([k])[0])
hp_exact = ts.flutter_theodorsen_exact(**HP)
out.table("textbook_section", ["aerodynamics", "U_F/(b w_theta) ours", "w_F/w_theta ours",
                               "U_F/(b w_theta) published", "w_F/w_theta published"],
          [["R. T. Jones lags (eigenvalue sweep)", hp_jones.reduced_speed, hp_jones.frequency_ratio, 2.170, 0.6443],
           ["Peters 6-state inflow (k method)", hp_peters[0], hp_peters[1], 2.165, 0.6545],
           ["exact Theodorsen (k method)", hp_exact[0], hp_exact[1], "none found", "none found"]],
          caption="Hodges & Pierce problem 5.5 section: ours against the published finite-state results")

# %% [markdown]
# ## Model and the one fitted parameter
# `aselib.aircraft.section.typical_section` holds the section (slide 90) with three aerodynamic models behind one
# interface: quasi-steady (C(k) = 1), linear unsteady (Theodorsen through R. T. Jones's two lag states,
# `aselib.aero.unsteady`) and ONERA (the unsteady model plus the stall lag equation of `aselib.aero.onera`, here on the
# published static lift curve of the next section). The pitch stiffness is fitted to the source's linear flutter
# speed; a check that the wing mass alone in the coupling term would not flutter at all.

# %%
data = ts.load_section(section_file)
section = data.section
if refit_k_theta:
    k_theta = ts.calibrate_k_theta(section, flutter_target, (13.0, 15.5))
    section = replace(section, k_theta=k_theta)
lift_table = load_lift_table(lift_table_file)
chord = 2 * section.semichord
rig_reynolds = reynolds_speed * chord / lift_table.kinematic_viscosity
measured = lift_table.curve(rig_reynolds, section.cl_alpha)
unsteady = ts.SectionDynamics(section, "unsteady")
quasi = ts.SectionDynamics(section, "quasi_steady")
onera = ts.SectionDynamics(section, "onera", stall=measured, onera=data.onera)
wing_mass_only = ts.find_flutter(ts.SectionDynamics(replace(section, mass_coupling=2.049), "unsteady"), 100.0,
                                 speed_min=1.0, n_grid=200)
f_unsteady = ts.find_flutter(unsteady, 40.0, speed_min=1.0, n_grid=120)
f_quasi = ts.find_flutter(quasi, 40.0, speed_min=1.0, n_grid=120)
f_onera = ts.find_flutter(onera, 40.0, speed_min=1.0, n_grid=120)
out.table("linear_instability", ["model", "kind", "speed (m/s)", "frequency (Hz)"],
          [["unsteady (Theodorsen/Jones)", f_unsteady.kind, f_unsteady.speed, f_unsteady.frequency_hz],
           ["quasi-steady (C = 1)", f_quasi.kind, f_quasi.speed, f_quasi.frequency_hz],
           ["ONERA, linearised at alpha0", f_onera.kind, f_onera.speed, f_onera.frequency_hz],
           ["unsteady, wing mass 2.049 kg in coupling", wing_mass_only.kind, wing_mass_only.speed,
            wing_mass_only.frequency_hz]],
          caption=f"Linear instability; k_theta = {section.k_theta:.4f} N m/rad (fitted to {flutter_target} m/s)")

# %%
out.calibration("k_theta", fitted_to="flutter.linear_speed (slide 92, 11 m/s)", affects=["flutter.*"],
                note="every result of the section depends on the section's pitch stiffness")
out.result("flutter.k_theta_fitted", section.k_theta, "N m/rad",
           note="pitch stiffness fitted so the Theodorsen/Jones flutter speed is 11 m/s (slide 92)")
out.result("flutter.linear_speed", f_unsteady.speed, "m/s", status=status("flutter.linear_speed", "calibrated"),
           calibrated_by="k_theta",
           note="k_theta fitted to this number (the talk gives no section data); the flutter frequency "
                f"{f_unsteady.frequency_hz:.3f} Hz and everything below are predictions. With other admissible "
                "choices (mass in the coupling term, inertia, span) the flutter speed moves by several m/s.")
out.result("flutter.linear_frequency", f_unsteady.frequency_hz, "Hz", note="at the linear flutter speed")
out.result("flutter.quasi_steady_speed", f_quasi.speed, "m/s", note="C(k) = 1: conservative, far below")

# %%
sweep_speeds = np.linspace(*speed_plot, 111)
sw_u = ts.flutter_sweep(unsteady, sweep_speeds)
sw_q = ts.flutter_sweep(quasi, sweep_speeds)
fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 5.6))
for sweep, colour, name in ((sw_u, "C0", "unsteady"), (sw_q, "C1", "quasi-steady")):
    unstable = int(np.argmin(sweep.damping_ratio[-1]))   # the mode that flutters
    for mode in (0, 1):
        style = "-" if mode == unstable else "--"
        label = f"{name}, {'flutter mode' if mode == unstable else 'other mode'}"
        ax1.plot(sweep_speeds, sweep.damping_ratio[:, mode], colour, ls=style, label=label)
        ax2.plot(sweep_speeds, sweep.frequency_hz[:, mode], colour, ls=style)
for ax in (ax1, ax2):
    ax.axvline(f_unsteady.speed, color="k", lw=0.8, ls=":")
ax1.axhline(0, color="k", lw=0.6)
ax1.set_ylabel("damping ratio")
ax1.set_ylim(-0.1, 0.3)
ax1.legend(fontsize=8, ncol=2)
ax1.set_title(f"Linear flutter: U_F = {f_unsteady.speed:.2f} m/s, {f_unsteady.frequency_hz:.2f} Hz (dotted)")
ax2.set_xlabel("U (m/s)")
ax2.set_ylabel("frequency (Hz)")
fig.tight_layout()
out.figure(fig, "flutter_damping_frequency", speed=sweep_speeds, damping_unsteady=sw_u.damping_ratio,
           frequency_unsteady=sw_u.frequency_hz, damping_quasi=sw_q.damping_ratio, frequency_quasi=sw_q.frequency_hz)
plt.show()

# %% [markdown]
# ## The static lift curve: the NACA 0012 at the rig's Reynolds number
# The talk names the aerofoil (slide 92) and nothing else. With the section's 0.27 m chord the Reynolds number is
# about 2e5 over the speeds of interest, where the published NACA 0012 tables of Sheldahl & Klimas (Sandia report
# SAND80-2114, 1981) give a column at 1.6e5 (synthesised by the report's code from its measurements) and one at 3.6e5
# (the report's lowest measured Reynolds number). The curve used below interpolates them in log(Re) at the Reynolds
# number of 10.6 m/s; their lift is rescaled by 0.36 % so that the attached-flow slope is the section's cl_alpha
# (the deficit that drives the ONERA correction is then zero below stall). Beside them the smooth stand-in of earlier
# versions of this notebook (stall 9°), kept only for the sensitivity to the stall angle further down.

# %%
angles = np.radians(np.linspace(0.0, 25.0, 251))
fig, ax = plt.subplots(figsize=(7, 4.2))
for (re_, (a_tab, cl_tab)), marker in zip(sorted(lift_table.columns.items()), ("o", "s")):
    keep = a_tab <= math.radians(25.0)
    ax.plot(np.degrees(a_tab[keep]), cl_tab[keep], marker, mfc="none", label=f"SAND80-2114, Re = {re_:.3g}")
ax.plot(np.degrees(angles), measured.lift(angles), "k-", label=f"used: Re = {rig_reynolds:.3g} (U = {reynolds_speed} m/s)")
ax.plot(np.degrees(angles), data.stall.lift(angles), "C3--", lw=0.9, label="smooth stand-in, stall 9° (sensitivity only)")
ax.plot(np.degrees(angles), section.cl_alpha * angles, color="0.6", lw=0.7, ls=":", label="cl_alpha alpha")
ax.set_xlabel("angle of attack (deg)")
ax.set_ylabel("static lift coefficient C_l")
ax.set_ylim(0, 1.4)
ax.legend(fontsize=8)
ax.set_title("NACA 0012 static lift at the rig's Reynolds number")
fig.tight_layout()
out.figure(fig, "static_lift_curve", alpha_deg=np.degrees(angles), cl_used=measured.lift(angles),
           cl_smooth=data.stall.lift(angles), **{f"table_alpha_{int(r)}": np.degrees(a) for r, (a, _) in
                                                 lift_table.columns.items()},
           **{f"table_cl_{int(r)}": c for r, (_, c) in lift_table.columns.items()})
plt.show()

# %%
stall_index = int(np.argmax(measured.lift(angles)))
out.result("flutter.rig_reynolds_number", rig_reynolds, "-",
           note=f"U c / nu at {reynolds_speed} m/s, c = {chord:.3f} m (the section file's semichord), nu = "
                f"{lift_table.kinematic_viscosity:.4g} m^2/s; {10.0 * chord / lift_table.kinematic_viscosity:.3g} at "
                f"10 m/s, {15.0 * chord / lift_table.kinematic_viscosity:.3g} at 15 m/s")
out.result("flutter.static_lift.cl_max", float(measured.lift(angles[stall_index])), "-",
           note="largest C_l of the interpolated NACA 0012 curve (Sheldahl & Klimas 1981: 0.8527 at 9 deg for "
                "Re 1.6e5, 0.9811 at 10 deg for Re 3.6e5)")
out.result("flutter.static_lift.stall_angle", float(np.degrees(angles[stall_index])), "deg",
           note="angle of the largest C_l of the curve used (0.1 deg grid): the published NACA 0012 stalls at 9-10 deg "
                "at this Reynolds number, and loses most of its lift within 2 deg after")

# %% [markdown]
# ## Limit cycles with the ONERA model
# Time runs below the linear flutter speed: a small disturbance decays, a large one grows into a limit cycle — the
# subcritical (bistable) behaviour that makes the first LCO appear below the Hopf point. The bifurcation diagram
# follows the branches by continuation: up from a small disturbance, down from a large motion.

# %%
pert_small = np.zeros(onera.n_states)
pert_small[1] = theta_small
pert_large = np.zeros(onera.n_states)
pert_large[1] = theta_large
starts = ((10.0, pert_small), (10.0, pert_large), (11.5, pert_small))
runs = dict(zip([(speed, start[1]) for speed, start in starts], map_cases(
    lambda case: onera.simulate(10.0, onera.equilibrium(case[0]) + case[1], case[0], rtol=1e-5, atol=1e-7,
                                max_step=0.05), starts)))
fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
for (speed, th), run in runs.items():
    ax = axes[0] if th >= theta_large else axes[1]
    ax.plot(run.t, np.degrees(run.state("theta")), label=f"U = {speed} m/s, theta0 = {th} rad")
axes[0].set_ylabel("pitch (deg)")
axes[1].set_ylabel("pitch (deg)")
axes[1].set_xlabel("time (s)")
axes[0].legend(fontsize=8, loc="upper right")
axes[1].legend(fontsize=8, loc="upper right")
axes[0].set_title("ONERA model, open loop: large disturbance (top), small disturbances (bottom)")
fig.tight_layout()
keys = list(runs)
out.figure(fig, "lco_time_histories", t=runs[keys[0]].t,
           **{f"theta_{i}": runs[k].state("theta") for i, k in enumerate(keys)},
           **{f"h_{i}": runs[k].state("h") for i, k in enumerate(keys)})
plt.show()

# %%
up = ts.lco_sweep(onera, lco_speeds_up, direction="up", t_final=lco_time_up, perturbation=pert_small, rtol=1e-4,
                  atol=1e-6)
down = ts.lco_sweep(onera, lco_speeds_down, direction="down", t_final=lco_time, perturbation=pert_large, rtol=1e-4,
                    atol=1e-6)
onset = down.onset_speed(lco_threshold)
fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 5.6))
for sweep, marker, colour, label in ((up, "^", "C0", "increasing U (from small motion)"),
                                     (down, "v", "C1", "decreasing U (from LCO)")):
    kept = sweep.sustained(lco_threshold)
    ax1.plot(sweep.speeds, np.degrees(sweep.pitch_amplitude), "-", color=colour, lw=0.8)
    ax1.plot(sweep.speeds[kept], np.degrees(sweep.pitch_amplitude[kept]), marker, color=colour, label=label)
    ax1.plot(sweep.speeds[~kept], np.degrees(sweep.pitch_amplitude[~kept]), marker, color=colour, mfc="none")
    ax2.plot(sweep.speeds, sweep.plunge_amplitude * 100, "-", color=colour, lw=0.8)
    ax2.plot(sweep.speeds[kept], sweep.plunge_amplitude[kept] * 100, marker, color=colour, label=label)
    ax2.plot(sweep.speeds[~kept], sweep.plunge_amplitude[~kept] * 100, marker, color=colour, mfc="none")
for ax in (ax1, ax2):
    ax.axvline(f_unsteady.speed, color="k", ls=":", lw=0.8, label="linear flutter")
    ax.axvline(10.6, color="C3", ls="--", lw=0.8, label="source's first LCO (10.6)")
ax1.axvline(onset, color="C2", ls="-.", lw=0.8, label=f"our onset ({onset:.2f})")
ax1.set_ylabel("pitch amplitude (deg)")
ax2.set_ylabel("plunge amplitude (cm)")
ax2.set_xlabel("U (m/s)")
ax1.legend(fontsize=7, loc="upper left")
ax1.set_title("LCO amplitude at the end of each run (open markers: still decaying)")
fig.tight_layout()
out.figure(fig, "lco_bifurcation", speed_up=up.speeds, pitch_up=up.pitch_amplitude, plunge_up=up.plunge_amplitude,
           speed_down=down.speeds, pitch_down=down.pitch_amplitude, plunge_down=down.plunge_amplitude,
           sustained_up=up.sustained(lco_threshold), sustained_down=down.sustained(lco_threshold))
plt.show()

# %% [markdown]
# Which assumptions move the onset: the fold of the subcritical branch depends on the static stall curve (where and
# how steeply the lift is lost), on the hardening of the pitch spring, on the ONERA constants and on the mean angle of
# attack; the linear flutter speed depends on none of them. Two checks of the lift curve: each table column alone
# (the rig's Reynolds number lies between them), and the smooth stand-in with its stall angle swept (decreasing
# sweeps only). Then slide 89's linear springs (no hardening).

# %%
def lco_onset(stall, speeds):
    """LCO onset speed of a decreasing sweep over `speeds` with the static lift curve `stall` (one case)."""
    dyn = ts.SectionDynamics(section, "onera", stall=stall, onera=data.onera)
    sweep = ts.lco_sweep(dyn, speeds, direction="down", t_final=lco_time, perturbation=pert_large, rtol=1e-4,
                         atol=1e-6)
    return sweep.onset_speed(lco_threshold)


column_onsets = dict(zip([float(re_) for re_ in lift_table.reynolds_numbers], map_cases(
    lambda re_: lco_onset(lift_table.curve(float(re_), section.cl_alpha), lco_speeds_columns),
    lift_table.reynolds_numbers)))
onsets = np.array(map_cases(lambda angle: lco_onset(replace(data.stall, stall_angle=math.radians(angle)),
                                                    lco_speeds_sensitivity), stall_angles_deg))
fig, ax = plt.subplots(figsize=(7, 3.6))
ax.plot(stall_angles_deg, onsets, "o-", label="smooth stand-in curve, stall angle swept")
ax.axhline(onset, color="k", ls="-.", label=f"published NACA 0012 curve at Re {rig_reynolds:.2g}: {onset:.2f} m/s")
ax.axhline(10.6, color="C3", ls="--", label="source: 10.6 m/s")
ax.axhline(f_unsteady.speed, color="k", ls=":", label="linear flutter")
ax.set_xlabel("static stall angle of the smooth stand-in (deg)")
ax.set_ylabel("LCO onset (m/s)")
ax.legend(fontsize=7)
fig.tight_layout()
out.figure(fig, "lco_onset_vs_stall_angle", stall_angle_deg=np.array(stall_angles_deg), onset=onsets,
           onset_published_curve=np.array(onset))
plt.show()

# %% [markdown]
# With slide 89's linear springs (k_theta_cubic = 0) and the same published lift curve, from the same large motion:

# %%
linear_springs = ts.SectionDynamics(replace(section, k_theta_cubic=0.0), "onera", stall=measured, onera=data.onera)
down_linear = ts.lco_sweep(linear_springs, lco_speeds_linear, direction="down", t_final=lco_time,
                           perturbation=pert_large, rtol=1e-4, atol=1e-6)
bounded_linear = (~down_linear.escaped) & down_linear.sustained(lco_threshold)
rows_linear = [[u, bool(esc), np.degrees(amp) if np.isfinite(amp) else "left the model range", ratio]
               for u, esc, amp, ratio in zip(down_linear.speeds, down_linear.escaped, down_linear.pitch_amplitude,
                                             down_linear.amplitude_ratio)]
out.table("lco_linear_springs", ["U (m/s)", "left the range |theta| > 1.5 rad", "pitch amplitude (deg)",
                                 "amplitude ratio (last 30 % / previous)"], rows_linear,
          caption="Decreasing sweep with slide 89's linear springs and the published NACA 0012 curve")
escaping = down_linear.speeds[down_linear.escaped]
out.result("flutter.lco_linear_springs.bounded_count", float(np.sum(bounded_linear)), "-",
           note=f"speeds of the decreasing sweep {lco_speeds_linear} m/s that end on a bounded sustained LCO with "
                f"linear springs: the large motion either leaves the model range (|theta| > 1.5 rad) or decays")
out.result("flutter.lco_linear_springs.lowest_escape_speed",
           float(escaping.min()) if len(escaping) else float("nan"), "m/s",
           note="lowest speed at which the large motion grows out of the model range with linear springs (there is "
                "no bounded branch to stop it). Slide 93 shows a bounded open-loop oscillation at 10.8 m/s, so some "
                "amplitude-limiting nonlinearity is required: the hardening pitch spring (an assumption, as in the "
                "Texas A&M apparatus) is kept for the nonlinear runs for that reason")

# %%
out.result("flutter.lco_onset_speed", onset, "m/s", status=status("flutter.lco_onset_speed", "differs"),
           note=f"fold of the subcritical branch with the published NACA 0012 static lift (Sheldahl & Klimas 1981, "
                f"interpolated to Re {rig_reynolds:.3g}): lowest speed of the decreasing sweep "
                f"{lco_speeds_down} m/s ending on a non-decaying pitch LCO above {lco_threshold} rad. Subcritical as "
                f"in the source (below the 11 m/s Hopf point) but far lower: the published curve stalls at "
                f"{np.degrees(angles[stall_index]):.1f} deg and loses most of its lift within 2 deg. Each table column "
                f"alone: " + ", ".join(f"Re {r:.2g}: {v:.2f} m/s" for r, v in column_onsets.items())
                + f". The smooth stand-in reaches 10.6 only with a stall between 11 and 12 deg (sweep "
                f"{stall_angles_deg} deg: {np.round(onsets, 2).tolist()} m/s), which the NACA 0012 at this Reynolds "
                "number does not have. Remaining unknowns: Peters' generic ONERA constants (not fitted to this "
                "aerofoil or Reynolds number), the spring hardening, the mean angle of attack")

# %% [markdown]
# ## LPV H2 gain-scheduled state feedback (slide 91)
# Plant: the linear unsteady model A(U) (6 states: h, theta, their rates and the two aerodynamic lag states),
# B(eps) = eps B. **The controller feeds back the full state including the two aerodynamic lag states**, which cannot
# be measured (an observer would be needed in practice); the ONERA stall states are not fed back. States and input
# enter as slide 91 writes them, in SI units (h in m, theta in rad, rates per second; the lag states in m/s s), with
# B1 = I and C = I; z = [x; w_u beta]; gamma = sqrt(trace Z) ("Trace(W) < gamma^2"). The only weight the talk leaves
# open is then w_u (1/rad): gamma is swept against it below. (Earlier versions applied B1 = I, C = I to scaled
# states, a second, unnamed knob of gamma: removed. The solver still works in scaled variables for its conditioning,
# with B1 and C transformed along, so gamma and the gain are those of the SI problem; `tests/control/test_lpv.py`
# checks that invariance.) Y and W are affine in U and eps; eps is taken as frozen, and in the simulations the
# scheduler is assumed to know U and eps (a detected flap fault).

# %%
def plant(speed, eps):
    model = unsteady.linearize(speed)
    return model.A, model.B * eps


solver_variables = lpv.ScaledPlant(np.array(solver_state_scale), solver_input_scale)
design = lpv.synthesize_lpv_h2(plant, design_speeds, design_eps, rate_bound=rate_bound, scaling=solver_variables,
                               input_weight=input_weight, solver="CLARABEL")
dense = lpv.verify_design(design, np.arange(10.0, 15.001, 0.25), [1.0, 0.9, 0.8, 0.65, 0.5])
print(f"{design.n_lmis} LMIs, {design.solution.solver} {design.solution.status} in {design.solution.seconds:.2f} s; "
      f"gamma = {design.gamma:.4f}; dense grid: all stable {dense.all_stable}, worst H2 {dense.worst_h2:.4f}")

# %%
fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(7, 5.4))
for j, eps in enumerate(dense.effectiveness):
    ax1.plot(dense.speeds, dense.h2[:, j], label=f"eps = {eps}")
    ax2.plot(dense.speeds, dense.max_real[:, j])
ax1.axhline(design.gamma, color="k", ls="--", label=f"gamma = {design.gamma:.3f}")
for u in design_speeds:
    ax1.axvline(u, color="0.85", lw=0.6, zorder=0)
ax1.set_ylabel("frozen H2 norm")
ax1.legend(fontsize=7, ncol=3)
ax1.set_title("LPV design checked between grid points (grey lines: design speeds)")
ax2.set_ylabel("max Re(eig) closed loop (1/s)")
ax2.set_xlabel("U (m/s)")
fig.tight_layout()
out.figure(fig, "lpv_verification", speed=dense.speeds, eps=dense.effectiveness, h2=dense.h2, max_real=dense.max_real,
           gamma=np.array(design.gamma))
plt.show()

# %%
others = [w for w in input_weights_bracket if w != input_weight]   # one problem, the weight its parameter
other_gamma = dict(zip(others, (d.gamma for d in lpv.synthesize_lpv_h2_weights(
    plant, design_speeds, design_eps, rate_bound=rate_bound, scaling=solver_variables, input_weights=others))))
gammas = np.array([design.gamma if w == input_weight else other_gamma[w] for w in input_weights_bracket])
fig, ax = plt.subplots(figsize=(7, 3.4))
ax.semilogx(input_weights_bracket, gammas, "o-", label="LPV design")
ax.axhline(8.207, color="C3", ls="--", label="source: 8.207")
ax.set_xlabel("input weight w_u (1/rad), states unscaled (SI)")
ax.set_ylabel("gamma = sqrt(trace Z)")
ax.legend(fontsize=8)
fig.tight_layout()
out.figure(fig, "gamma_vs_input_weight", input_weight=np.array(input_weights_bracket), gamma=gammas)
plt.show()

# %%
brackets = bool(gammas.min() <= 8.207 <= gammas.max())
out.result("flutter.lpv_gamma", design.gamma, "-",
           status=status("flutter.lpv_gamma", "bracketed" if brackets else "differs"),
           sweep=(float(gammas.min()), float(gammas.max())) if brackets else None,
           unknown=f"input weight w_u {input_weights_bracket} 1/rad" if brackets else None,
           note=f"gamma = sqrt(trace Z) (slide 91) on the SI states with B1 = I, C = I and w_u = {input_weight} "
                f"(1/rad), the one weight the talk does not give (no state weighting or scaling). The w_u sweep "
                f"{input_weights_bracket} gives {np.round(gammas, 3).tolist()}"
                + (" and spans 8.207." if brackets else ", not spanning 8.207."))
if brackets and np.all(np.diff(gammas) > 0):
    out.result("flutter.lpv_gamma.input_weight_at_source_value",
               float(np.exp(np.interp(8.207, gammas, np.log(input_weights_bracket)))), "1/rad",
               note="where the source's 8.207 falls on the w_u sweep (log-linear interpolation between the swept "
                    "designs; a reading of the figure, not a design used elsewhere)")
out.result("flutter.lpv_dense_worst_h2", dense.worst_h2, "-", note="worst frozen H2 norm on the 21 x 5 dense grid")

# %% [markdown]
# ## Closed loop with the ±15° flap (slides 93–95)
# The LQR uses the same weights at one point (U = 11 m/s, eps = 1). All runs use the nonlinear ONERA model.

# %%
for result_id, value, unit in (
        [(f"flutter.lpv_grid.speed_{int(u)}", u, "m/s") for u in design_speeds]
        + [(f"flutter.lpv_grid.effectiveness_{str(e).replace('.', 'p')}", e, "-") for e in design_eps]
        + [("flutter.lpv.speed_rate_bound", rate_bound, "m/s^2"), ("flutter.flap_limit", flap_limit_deg, "deg"),
           ("flutter.sim.ol_cl.speed", 10.8, "m/s"), ("flutter.sim.ol_cl.effectiveness", 1.0, "-"),
           ("flutter.sim.lpv_vs_lqr_a.speed", 12.6, "m/s"), ("flutter.sim.lpv_vs_lqr_a.effectiveness", 0.5, "-"),
           ("flutter.sim.lpv_vs_lqr_b.speed", 15.0, "m/s"), ("flutter.sim.lpv_vs_lqr_b.effectiveness", 0.5, "-"),
           ("flutter.sim.duration", sim_time, "s"), ("flutter.airfoil.naca_designation", 12, "-")]):
    out.result(result_id, value, unit, note="used as printed")
flap_limit = math.radians(flap_limit_deg)
k_lqr = lpv.lqr_gain(plant, lqr_speed, 1.0, solver_variables, input_weight)


def lpv_controller(t, x, speed, eps):
    return float((design.gain(speed, eps) @ x[:6])[0])


def lqr_controller(t, x, speed, eps):
    return float((k_lqr @ x[:6])[0])


def run(speed, eps, controller, t_final=sim_time, pitch0=theta0):
    start = onera.equilibrium(speed if not callable(speed) else speed(0.0)) + pert_large * (pitch0 / theta_large)
    return onera.simulate(t_final, start, speed, eps=eps, controller=controller, flap_limit=flap_limit, rtol=1e-5,
                          atol=1e-7, max_step=0.05, amplitude_limit=1.5, on_escape="stop")


def slide_figure(name, runs_labels, title):
    fig, arrays = closed_loop_figure(runs_labels, title, flap_limit_deg)
    out.figure(fig, name, **arrays)
    plt.show()


# %%
CONTROLLER = {"open loop": None, "LPV": lpv_controller, "LQR": lqr_controller}
ol, cl = map_cases(lambda c: run(10.8, 1.0, CONTROLLER[c]), ["open loop", "LPV"])
slide_figure("closed_loop_u10p8_eps1", [(cl, "closed loop (LPV)"), (ol, "open loop")],
             "U = 10.8 m/s, eps = 1.0 (slide 93)")

# %%
pairs = [(speed, name) for speed in (12.6, 15.0) for name in ("LPV", "LQR")]
sims = dict(zip(pairs, map_cases(lambda c: run(c[0], 0.5, CONTROLLER[c[1]]), pairs)))
cases = {speed: (sims[(speed, "LPV")], sims[(speed, "LQR")]) for speed in (12.6, 15.0)}
for speed in cases:
    slide_figure(f"closed_loop_u{str(speed).replace('.', 'p')}_eps0p5",
                 [(cases[speed][0], "designed (LPV)"), (cases[speed][1], f"LQR at {lqr_speed} m/s")],
                 f"U = {speed} m/s, eps = 0.5 (slide {94 if speed < 14 else 95})")


# %%
def metrics(sim):
    return closed_loop_metrics(sim, flap_limit).row()


rows = [["10.8, eps 1", "open loop"] + metrics(ol), ["10.8, eps 1", "LPV"] + metrics(cl)]
for speed, (a, b) in cases.items():
    rows += [[f"{speed}, eps 0.5", "LPV"] + metrics(a), [f"{speed}, eps 0.5", "LQR"] + metrics(b)]
figure_note = ("our plotted extreme beside the slide's axis limit (figure-read). The talk gives neither the initial "
               "disturbance nor the section data; its axes reach 0.4-1.5 m of plunge, two orders above this "
               "apparatus' motion (about 2 cm here), and its flap stays within +-5 to +-10 deg where ours saturates "
               f"at +-15 deg from theta0 = {theta0} rad, so the amplitudes cannot be compared")
# an axis limit read off a slide is a bound on our plotted extreme; an extreme that is the assumed initial
# disturbance itself is 'coincident' (an input); within the axes the outputs' default applies (k_theta is calibrated)
for tag, runs_ in (("ol_cl", (ol, cl)), ("lpv_vs_lqr_a", cases[12.6]), ("lpv_vs_lqr_b", cases[15.0])):
    for panel, ext in panel_extremes(runs_).items():
        for bound, value in (("axis_min", ext.low), ("axis_max", ext.high)):
            rid = f"flutter.sim.{tag}.{panel}.{bound}"
            if rid in paper:
                verdict = axis_limit_verdict(paper[rid], value, figure_note, at_start=ext.at_start(value))
                out.result(rid, value, ext.unit, status=verdict.status, note=verdict.note,
                           from_input=verdict.from_input)

out.table("closed_loop_metrics", ["case", "controller", "peak pitch (deg)", "rms pitch (deg)",
                                  "rms plunge (cm)", "settling time |theta| < 0.5 deg (s)",
                                  "time fraction at flap limit", "escaped"], rows,
          caption="Closed-loop runs with the nonlinear ONERA model and the ±15° flap")

# %% [markdown]
# ## Speed ramp through the flutter speed
# U rises linearly through 11 m/s at a rate below the design bound; LPV (scheduled on the current U) against the
# open loop.

# %%
u_start, u_end, u_rate = ramp
ramp_time = (u_end - u_start) / u_rate


def speed_profile(t):
    return min(u_start + u_rate * t, u_end)


ramp_ol = run(speed_profile, 1.0, None, ramp_time, ramp_pitch0)
ramp_cl = run(speed_profile, 1.0, lpv_controller, ramp_time, ramp_pitch0)
fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 6.4))
axes[0].plot(ramp_cl.t, ramp_cl.speed, "k")
for sim, label in ((ramp_cl, "LPV"), (ramp_ol, "open loop")):
    axes[1].plot(sim.t, np.degrees(sim.state("theta")), label=label)
    axes[2].plot(sim.t, np.degrees(sim.beta), label=label)
axes[0].axhline(f_unsteady.speed, color="k", ls=":", lw=0.8)
axes[0].set_ylabel("U (m/s)")
axes[1].set_ylabel("pitch (deg)")
axes[2].set_ylabel("flap (deg)")
axes[2].set_xlabel("time (s)")
axes[1].legend(fontsize=8)
axes[0].set_title(f"Speed ramp {u_start}->{u_end} m/s at {u_rate} m/s^2, eps = 1")
fig.tight_layout()
out.figure(fig, "speed_ramp", t_cl=ramp_cl.t, theta_cl=ramp_cl.state("theta"), beta_cl=ramp_cl.beta,
           speed_cl=ramp_cl.speed, t_ol=ramp_ol.t, theta_ol=ramp_ol.state("theta"), speed_ol=ramp_ol.speed)
plt.show()

# %%
dense_lqr = lpv.verify_design(design, dense.speeds, dense.effectiveness, fixed_gain=k_lqr)
out.table("lpv_vs_lqr_linear", ["controller", "all frozen points stable", "worst H2 norm", "mean H2 norm",
                                "worst max Re(eig) (1/s)"],
          [["LPV (scheduled)", dense.all_stable, dense.worst_h2, float(np.mean(dense.h2)), float(dense.max_real.max())],
           [f"LQR at {lqr_speed} m/s, eps 1", dense_lqr.all_stable, dense_lqr.worst_h2, float(np.mean(dense_lqr.h2)),
            float(dense_lqr.max_real.max())]],
          caption="Frozen linear closed loops on the dense grid U = 10..15 m/s, eps = 0.5..1 (same weights)")

# %% [markdown]
# ## Does LPV beat LQR here?
# Hardly, and for a structural reason. With B1 = I and z = [x; w_u beta], the H2 norm of a frozen closed loop is the
# LQR cost with Q = I, R = w_u^2, so at every frozen point the LQR designed *there* is the H2-optimal state feedback;
# the LPV design, which must share a Lyapunov matrix affine in U and eps and pay for the speed rate, can only approach
# it. Against an LQR designed at the single point U = 11 m/s, eps = 1 the scheduled gain gains little on this
# section: A(U) changes little over 10–15 m/s, and the LQR's guaranteed gain margin [1/2, inf) covers a flap that has
# lost half its effectiveness (eps = 0.5); the frozen-grid table above gives the numbers. In the nonlinear runs from
# theta0 = 0.25 rad the published lift curve's stalled limit cycle is beyond a ±15° flap: both controllers saturate
# for the whole run and neither suppresses it. Which initial pitch each controller recovers from (20 s runs, the
# amplitude over the last 30 %):

# %%
recovery_rows = []
recovery = {}
sustained = {}    # the oscillation does not decay: last 30 % at least 0.95 of the 30 % before, above 0.5 deg
RECOVERY_CASES = (("10.8", 10.8, 1.0), ("12.6", 12.6, 0.5), ("15.0", 15.0, 0.5))


def recovery_case(case):
    """One run of the table: (pitch amplitude over the last 30 % in deg, whether the oscillation persists)."""
    speed, eps, name, pitch0 = case
    sim = run(speed, eps, CONTROLLER[name], pitch0=pitch0)
    return final_pitch_amplitude_deg(sim), oscillation_persists(sim)


recovery_cases = [(speed, eps, name, pitch0) for _, speed, eps in RECOVERY_CASES for name in CONTROLLER
                  for pitch0 in theta0_sweep]
# The runs from theta0 above (slides 93-95) are cases of this table with the same arguments: reused, not run again.
earlier = {(10.8, 1.0, "open loop", theta0): ol, (10.8, 1.0, "LPV", theta0): cl,
           **{(speed, 0.5, name, theta0): sim for (speed, name), sim in sims.items()}}
recovered = {case: (final_pitch_amplitude_deg(sim), oscillation_persists(sim)) for case, sim in earlier.items()
             if case in recovery_cases}
fresh_cases = [case for case in recovery_cases if case not in recovered]
recovered.update(zip(fresh_cases, map_cases(recovery_case, fresh_cases)))
for tag, speed, eps in RECOVERY_CASES:
    for name in CONTROLLER:
        amplitudes = [recovered[(speed, eps, name, p)][0] for p in theta0_sweep]
        growing = [recovered[(speed, eps, name, p)][1] for p in theta0_sweep]
        recovery[(tag, name)] = np.array(amplitudes)
        sustained[(tag, name)] = np.array(growing) & (np.array(amplitudes) > 0.5)
        recovery_rows.append([f"{tag}, eps {eps}", name]
                             + [a if np.isfinite(a) else "left the model range" for a in amplitudes])
out.table("initial_pitch_recovery", ["case", "controller"] + [f"theta0 = {p} rad" for p in theta0_sweep],
          recovery_rows, caption="Pitch amplitude (deg) over the last 30 % of 20 s runs against the initial pitch; "
                                 "below 0.5 deg counts as suppressed")

# %%
settle_lpv = [metrics(cases[s][0])[3] for s in cases]
settle_lqr = [metrics(cases[s][1])[3] for s in cases]
rms_lpv = [metrics(cases[s][0])[1] for s in cases]
rms_lqr = [metrics(cases[s][1])[1] for s in cases]
out.result("flutter.lpv_vs_lqr_settling_ratio_15", settle_lpv[-1] / settle_lqr[-1], "-",
           note=f"settling time (|theta| < 0.5 deg) LPV / LQR at 15 m/s, eps = 0.5 ({settle_lpv[-1]:.2f} s vs "
                f"{settle_lqr[-1]:.2f} s; 20 s = not settled); at 12.6 m/s {settle_lpv[0]:.2f} s vs "
                f"{settle_lqr[0]:.2f} s; rms pitch ratio {rms_lpv[-1] / rms_lqr[-1]:.4f} (15 m/s), "
                f"{rms_lpv[0] / rms_lqr[0]:.4f} (12.6 m/s)")

# %% [markdown]
# ## The claims of slides 88–95
# Each claim of the slides as a row (`claims` table), evaluated on our model.

# %%
stalled_lco = bool(np.any(down.sustained(lco_threshold) & (down.speeds < f_unsteady.speed)))
out.claim("flutter.claim.stall_flutter_captured", observed=stalled_lco,
          note="the decreasing sweep with the ONERA model ends on sustained pitch LCOs below the linear flutter "
               f"speed (stall-limited, amplitudes {np.degrees(np.nanmin(down.pitch_amplitude)):.0f}-"
               f"{np.degrees(np.nanmax(down.pitch_amplitude)):.0f} deg), which the linear model cannot have")
out.claim("flutter.claim.linear_springs_bounded_lco", observed=bool(np.sum(bounded_linear) > 0) and not len(escaping),
          status=None if (np.sum(bounded_linear) > 0 and not len(escaping)) else "contradicted",
          note=f"with slide 89's linear springs the large motion leaves the model range (|theta| > 1.5 rad) at "
               f"{escaping.tolist()} m/s and ends bounded at only {int(np.sum(bounded_linear))} of "
               f"{len(lco_speeds_linear)} speeds: with the published NACA 0012 curve and Peters' constants the "
               "stall alone does not bound the motion (the hardening spring of the section file does)")
out.claim("flutter.claim.lco_below_linear",
          note="our onset (the fold of the subcritical branch) below our linear flutter speed; k_theta fitted to "
               "the latter")
stable_speed = dense.max_real.max(axis=1)
out.claim("flutter.claim.lpv_stable_over_grid", values=stable_speed, grid=dense.speeds,
          note=f"largest real part of the frozen LPV closed loops over eps = {dense.effectiveness.tolist()} at each "
               "speed of the dense grid (linear model; the nonlinear runs below are another matter)")
ol_persists = sustained[("10.8", "open loop")]
cl_suppressed = recovery[("10.8", "LPV")] < 0.5
both = [p for p, a, b in zip(theta0_sweep, ol_persists, cl_suppressed) if a and b]
out.claim("flutter.claim.closed_loop_suppresses_lco", observed=bool(both),
          note=(f"at 10.8 m/s the open loop does not decay within 20 s from theta0 = "
                f"{[p for p, a in zip(theta0_sweep, ol_persists) if a]} rad (final pitch amplitudes "
                f"{np.round(recovery[('10.8', 'open loop')], 1).tolist()} deg: the weakly damped linear mode just "
                f"below the flutter speed, or the stalled LCO) and the LPV suppresses it from "
                f"{[p for p, b in zip(theta0_sweep, cl_suppressed) if b]} rad: both hold at {both} rad; from larger "
                "disturbances the ±15 deg flap cannot stop the stalled LCO"))
for key, index in (("12p6", 0), ("15", 1)):
    lpv_rms, lqr_rms = rms_lpv[index], rms_lqr[index]
    recovered_lpv = recovery[(("12.6", "15.0")[index], "LPV")] < 0.5
    recovered_lqr = recovery[(("12.6", "15.0")[index], "LQR")] < 0.5
    detail = (f"rms pitch LPV {lpv_rms:.4f} deg against LQR {lqr_rms:.4f} deg from theta0 = {theta0} rad; both "
              f"saturate the flap for the whole run and suppress nothing, so the difference is no evidence. From "
              f"the initial pitches {theta0_sweep} rad the LPV suppresses at {np.array(theta0_sweep)[recovered_lpv].tolist()}, "
              f"the LQR at {np.array(theta0_sweep)[recovered_lqr].tolist()}")
    holds = lpv_rms < lqr_rms
    out.claim(f"flutter.claim.lpv_better_than_lqr.{key}", values={"lpv": lpv_rms, "lqr": lqr_rms},
              status="coincident" if holds else "contradicted", note=detail)

print(f"notebook compute time {time.perf_counter() - clock:.1f} s")

# %%
out.finish()
