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
# # 03 — Model-predictive gust load alleviation with prediction-error correction
#
# **What is reproduced.** Slides 40–51 of the talk (H. H. T. Liu, UTIAS, 2014; "Highly Flexible Wing with
# Active Control"): the "improved MPC" whose prediction is corrected by the prediction error,
# $X_p = HU + Gx_k + G_oLe_k$ (slides 40–42), applied to gust load alleviation (GLA) of the flexible HALE aircraft
# of notebook 02 and compared with plain MPC and LQR: the stress-level reduction for 1-cos gusts of
# $L_g$ = 1.0, 0.5, 0.25 s (slide 44, table), the response figures of slides 44–45, the Dryden-gust RMS and peak
# table (slide 46), the same for a "crippled" aircraft (slides 47–49), the terminal-weight stability condition
# (slide 50) and the non-minimum-phase remark (slide 51).
#
# **What the source claims.** MPC with prediction-error correction (PE) reduces the peak stress most
# (45.4 / 43.9 / 42.9 % for $L_g$ = 1.0 / 0.5 / 0.25 s, nearly independent of the gust length), plain MPC and LQR
# less and less so for short gusts; in Dryden turbulence only MPC with PE lowers the RMS root stress below the
# uncontrolled aircraft (and plain MPC and LQR *raise* the RMS load factor by about 30 %); on the crippled aircraft
# MPC with PE stays far better than LQR.
#
# **Assumptions where the source is silent** (all in `data/03_mpc_gla_design.yaml`, each with its reason): weights,
# horizons ($N_p$ = 30, $N_u$ = 10), sample time (0.02 s), actuator position limits (±10°) and rate limits
# (60°/s), the correction gain $L = I$, the tracked outputs (load factor, root stress, pitch, altitude), the
# prediction model, the crippling (elevator and aileron effectiveness halved) and the number of Dryden realisations
# averaged. The source's weights, model and sample time are unknown, so its percentages cannot be expected to
# match: where a shown sweep of a named unknown (the input weight $R$, or the gust preview below) spans the source's
# value the status is `bracketed`, otherwise `differs` — nothing is fitted.
#
# **The prediction-error correction.** The headline "MPC with PE" is slide 42's: $G_o = [I; A; A^2; \dots]$, the
# correction $L e_k$ added to the first predicted step and propagated by the model. The variant "MPC with PE
# (bias)" holds $L e_k$ as a constant bias over the horizon (a disturbance-model reading); both are shown.
#
# **Gust preview (a named unknown).** The source does not say whether its controller knew the gust ahead. Preview
# $p$ = the number of coming gust samples the MPCs are told ($p$ = 0: none, the design; $p$ = 1: the gust of the
# current step, as a vane at the wing would measure it); it is swept in section 2.
#
# **Plant vs prediction model (deliberate mismatch).** The simulated plant is notebook 02's unified model with
# R. T. Jones's unsteady lags, 6 wing modes and the wing-to-tail gust delay (39 states); the controllers' model is
# quasi-steady, with 4 modes and no gust delay (13 states). The controllers measure the 13 model states of the plant
# (rigid-body states and the 4 modal coordinates and rates), not the lag/delay states or the 2 truncated modes.
# The gust is not measured or previewed: it reaches the controllers only through the states, and for MPC with PE
# through the one-step prediction error $e_k = x_k - (A x_{k-1} + B u_{k-1})$ (unless previewed, section 2).
# Section 8 closes the loop of the headline controller on the *nonlinear* unified model of notebook 02.

# %% tags=["parameters"]
design_file = "../data/03_mpc_gla_design.yaml"   # every design knob (value, unit, assumption)
gust_durations = [1.0, 0.5, 0.25]                # 1-cos gust durations L_g [s] (slide 44)
figure_duration = 0.25                           # L_g of the response figures [s] (slides 44-45, 47-48)
r_scales = [0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0]  # multipliers of the input weight R for the bracketing sweep
previews = [0, 1, 2, 3, 4, 5, 6, 8, 12, 20, 31]  # gust samples told ahead (0: none; 31 = Np + 1: the horizon)
nonlinear_durations = [0.25]                     # L_g of the closed loops on the nonlinear plant [s]
nonlinear_substeps = 8                           # ROS2 steps per 0.02 s sample on the nonlinear plant
qp_solver = "daqp"                               # "daqp" (exact dual active set) or "osqp"
nmp_horizons = [[20, 20], [40, 5]]               # (Np, Nu) pairs of the slide-51 demonstration
nmp_input_weights = [0.0, 10.0]                  # R of the slide-51 demonstration [1/rad^2]
nmp_steps = 150                                  # steps of the slide-51 simulation (3 s)

# %%
import time

import control as ct
import matplotlib.pyplot as plt
import numpy as np

from aselib.aircraft.hale import gla_ledger, gla_plots
from aselib.aircraft.hale import gust_alleviation as gla
from aselib.aircraft.hale.data import DESIGN_MASS_CALIBRATION
from aselib.aircraft.hale.model import make_hale_aircraft, mode_labels
from aselib.control.mpc import MpcController, closed_loop_spectral_radius, mpc_model, simulate_closed_loop, unconstrained_gain
from aselib.pipeline.outputs import PAPER_DIR, NotebookOutputs
from aselib.pipeline.provenance import load_all_paper_values
from aselib.pipeline.status_rules import claim_status
from aselib.pipeline.sweep import map_cases

out = NotebookOutputs("03_mpc_gla")
out.calibration(**DESIGN_MASS_CALIBRATION, affects=["mpc.*"])   # the aircraft's mass is fitted to slide 74's C_L
paper = load_all_paper_values(PAPER_DIR)            # the source's numbers (data/paper/03_mpc_gla.yaml)
t_start = time.perf_counter()
design = gla.load_gla_design(design_file)
LABEL = {"no_gla": "no GLA", "lqr": "LQR", "mpc": "MPC", "mpc_pe": "MPC with PE", "mpc_pe_bias": "MPC with PE (bias)"}
COLOR = {"no_gla": "0.45", "lqr": "C0", "mpc": "C2", "mpc_pe": "C3", "mpc_pe_bias": "C1"}
STYLE = {"no_gla": ":", "lqr": "--", "mpc": "-.", "mpc_pe": "-", "mpc_pe_bias": (0, (1, 1))}
STYLES = gla_plots.Styles(LABEL, COLOR, STYLE)
SOURCE_ROWS = ("lqr", "mpc", "mpc_pe")              # the controllers the source's tables print
KEY = {1.0: "1p0", 0.5: "0p5", 0.25: "0p25"}
out.result("mpc.gust.amplitude", design.gust_amplitude, "m/s", note="1-cos peak and Dryden sigma_w")
for Lg in gust_durations:
    out.result(f"mpc.gust_length.{KEY[Lg]}", Lg, "s",
               note="read as the gust duration L_g/V (aselib.dynamics.gusts.one_minus_cosine_gust_by_duration)")


def record(entry):
    """Record one entry of aselib.aircraft.hale.gla_ledger (its status rule applied there)."""
    return out.result(entry.id, entry.value, entry.unit, status=entry.status, note=entry.note)


def recorded(ledger_rows):
    """Record each row's entry; the table rows end with the recorded status unless the row fixes it."""
    rows = []
    for row in ledger_rows:
        status = record(row.entry).status if row.entry is not None else None
        rows.append(row.cells + [row.fixed_status or status])
    return rows

# %% [markdown]
# ## 1. Plant, prediction model and controllers

# %%
ac_plant = make_hale_aircraft(n_modes=design.plant_modes)
ac_model = make_hale_aircraft(n_modes=design.model_modes)
setup = gla.build_setup_from_design(design, ac_plant, ac_model)
ctrls = gla.design_controllers(setup, design, solver=qp_solver)
lq = ctrls["_lqr_gain"]
info = setup.info
rows = [["states", info["plant_states"], info["model_states"]],
        ["aerodynamics", info["plant_aero"] + " (2 lag states per generalised force)", info["model_aero"]],
        ["wing modes", info["plant_modes"], info["model_modes"]],
        ["gust delay wing -> tail", "Pade, 2 states", "none"],
        ["measured by the controllers", "-", "u, w, q, theta, h, xi_1..4, eta_1..4"]]
out.table("models", ["", "simulated plant", "prediction model"], rows,
          caption="Deliberate model mismatch between the simulated plant and the controllers' prediction model")
Ap = np.asarray(setup.plant_d.A)
Bp = np.asarray(setup.plant_d.B)[:, :2]
rho_lqr_plant = max(abs(np.linalg.eigvals(Ap - Bp @ lq.K @ setup.state_map)))
K_mpc = unconstrained_gain(ctrls["mpc"])
rho_mpc_plant = max(abs(np.linalg.eigvals(Ap - Bp @ K_mpc @ setup.state_map)))
out.result("mpc.gla.lqr_closed_loop_spectral_radius_plant", rho_lqr_plant, "-",
           note="LQR designed on the 13-state model, applied to the 39-state plant (unconstrained)")
out.result("mpc.gla.mpc_closed_loop_spectral_radius_plant", rho_mpc_plant, "-",
           note="unconstrained MPC law (no PE) on the plant")
print(f"closed-loop spectral radius on the plant: LQR {rho_lqr_plant:.5f}, MPC {rho_mpc_plant:.5f}; "
      f"open loop {max(abs(np.linalg.eigvals(Ap))):.5f}")

# %% [markdown]
# **Slide 50 (stability).** The MPC's terminal weight is the LQR's Riccati solution $X$ of the same cost on the
# prediction model (with the cross term that the load factor's direct elevator feedthrough brings), so
# $Q_f \succeq Q + K'RK + (A-BK)'Q_f(A-BK)$ holds with equality for the LQR gain $K$: checked below with the
# stage cost written in the state (the margin's eigenvalues are round-off).

# %%
mm = setup.mpc_model
Acl = mm.A - mm.B @ lq.K
margin = lq.X - (lq.Qx - lq.N @ lq.K - lq.K.T @ lq.N.T + lq.K.T @ lq.R @ lq.K) - Acl.T @ lq.X @ Acl
rel_margin = float(np.max(np.abs(np.linalg.eigvalsh((margin + margin.T) / 2))) / np.linalg.norm(lq.X, 2))
out.result("mpc.gla.terminal_condition_rel_margin", rel_margin, "-",
           note="max |eig(Qf - stage(K) - (A-BK)'Qf(A-BK))| / ||Qf||: slide 50 with equality")
rows = [["sample time", design.dt, "s"], ["prediction / control horizon", f"{design.Np} / {design.Nu}", "steps"],
        ["Q (load factor, root stress, pitch, altitude)", " / ".join(f"{v:g}" for v in np.diag(design.Q)),
         "1/g^2, 1/MPa^2, 1/rad^2, 1/m^2"],
        ["R (elevator, aileron)", " / ".join(f"{v:g}" for v in np.diag(design.R)), "1/rad^2"],
        ["terminal weight", "LQR Riccati solution (slide 50)", ""],
        ["surface limits", " / ".join(f"{np.degrees(v):g}" for v in design.u_max), "deg"],
        ["rate limits", " / ".join(f"{np.degrees(v):g}" for v in design.rate_max), "deg/s"],
        ["correction gain L, profile rho", f"{design.pe_gain:g} I, {design.pe_decay:g} (slide 42's G_o); "
                                           "variant: rho = 1 (bias)", ""],
        ["QP solver", qp_solver, ""]]
out.table("design", ["knob", "value", "unit"], rows, caption="Controller design (assumptions, see the data file)")

# %% [markdown]
# ## 2. Discrete gusts: stress-level reduction (slide 44)
#
# Each controller flies through 1-cos gusts of 5 m/s lasting $L_g$; the stress-level reduction is
# $100\,(1 - \max|\Delta\sigma_{root}| / \max|\Delta\sigma_{root}|_{\text{no GLA}})$, the peak *incremental*
# root bending stress (the trim stress, 135 MPa, is common to all). "No GLA" holds the surfaces at trim.

# %%
runs = gla.one_minus_cosine_runs(setup, ctrls, design, gust_durations)
red = gla.stress_reductions(runs, gust_durations)
NAMES = gla.CONTROLLERS[1:]                          # lqr, mpc, mpc_pe, mpc_pe_bias
sweep = gla.input_weight_sweep(setup, design, r_scales, gust_durations, solver=qp_solver, mapper=map_cases)
PREVIEWED = ("mpc", "mpc_pe", "mpc_pe_bias")
psweep = gla.preview_sweep(setup, ctrls, design, previews, gust_durations, names=PREVIEWED, mapper=map_cases)
source = {(n, Lg): paper[f"mpc.stress_reduction.{n}.{KEY[Lg]}"].value for n in SOURCE_ROWS for Lg in gust_durations}
rows = []
for name in NAMES:
    j = NAMES.index(name)
    for k, Lg in enumerate(gust_durations):
        value = red[(name, Lg)]
        src = source[("mpc_pe" if name == "mpc_pe_bias" else name, Lg)]
        lo, hi = sweep[:, j, k].min(), sweep[:, j, k].max()
        base = f"R x {r_scales[0]:g}..{r_scales[-1]:g} sweep gives {lo:.1f}..{hi:.1f} %"
        plo = phi = None
        if name in PREVIEWED:
            pv = psweep[:, PREVIEWED.index(name), k]
            plo, phi = pv.min(), pv.max()
            base += f"; gust preview 0..{previews[-1]} samples gives {plo:.1f}..{phi:.1f} %"
        rid = f"mpc.stress_reduction.{name}.{KEY[Lg]}"
        if name == "mpc_pe_bias":
            rec = out.result(rid, value, "%", note=f"variant (correction held as a bias, rho = 1); the source's MPC "
                                                   f"with PE: {src:g} %; " + base)
            status = "(variant)"
        elif abs(value - src) <= 2.0:
            rec = out.result(rid, value, "%", note=base)
            status = rec.status
        elif lo < src < hi or (plo is not None and plo < src < phi):
            by_r = bool(lo < src < hi)         # the input-weight sweep brackets; else the preview sweep does
            rec = out.result(rid, value, "%", status="bracketed", sweep=(lo, hi) if by_r else (plo, phi),
                             unknown=(f"input weight R x {r_scales[0]:g}..{r_scales[-1]:g}" if by_r else
                                      f"gust preview 0..{previews[-1]} samples ({previews[-1] * design.dt:g} s)"),
                             note=base + "; spanned by the sweep of " + ("the input weight R" if by_r else
                                                                         "the gust preview") + " (unknown in the "
                                         "source)" + ("; the preview sweep spans it too" if by_r and plo is not None
                                                      and plo < src < phi else ""))
            status = rec.status
        else:
            rec = out.result(rid, value, "%", status="differs",
                             note=base + "; no sweep reaches the source's value: the source's weights, model, "
                                         "preview and limits are unknown")
            status = rec.status
        rows.append([LABEL[name], Lg, src, value, lo, hi, plo, phi, status])
out.table("stress_reduction", ["controller", "L_g [s]", "source [%]", "ours [%]", "R sweep min [%]",
                               "R sweep max [%]", "preview sweep min [%]", "preview sweep max [%]", "status"], rows,
          caption="Peak root-stress reduction relative to no GLA, 5 m/s 1-cos gusts (slide 44); ours without "
                  "preview. The bias variant is compared with the source's MPC with PE")

# %%
fig, axes = plt.subplots(1, 3, figsize=(7, 3.4), sharey=True)
for k, Lg in enumerate(gust_durations):
    ax = axes[k]
    for j, name in enumerate(NAMES):
        ax.semilogx(r_scales, sweep[:, j, k], marker="o", ms=3, color=COLOR[name], ls=STYLE[name],
                    label=LABEL[name])
        if name in SOURCE_ROWS:
            ax.axhline(source[(name, Lg)], color=COLOR[name], lw=0.8, alpha=0.6)
    ax.axvline(1.0, color="k", lw=0.6)
    ax.set_title(f"$L_g$ = {Lg:g} s", fontsize=9)
    ax.set_xlabel("R / R$_{design}$")
axes[0].set_ylabel("peak root-stress reduction [%]")
axes[0].legend(fontsize=6, loc="lower left")
fig.suptitle("Slide 44 vs the input weight, no preview (thin lines: the source's values)", fontsize=10)
fig.tight_layout()
out.figure(fig, "stress_reduction_sweep", r_scales=np.array(r_scales), reductions=sweep,
           durations=np.array(gust_durations))
plt.show()

# %% [markdown]
# **The gust preview.** With the slide's $G_o$ and no preview, MPC with PE loses effectiveness for short gusts
# like plain MPC and LQR, while the source's stays nearly flat (45.4 → 42.9 %). A controller that knows the gust a
# few samples ahead acts before the stress builds up. The sweep below tells the MPCs the next $p$ gust samples
# (the later ones are taken as zero); the thin lines are the source's values.

# %%
fig, axes = plt.subplots(1, 3, figsize=(7, 3.4), sharey=True)
tp = np.array(previews) * design.dt * 1e3
for k, Lg in enumerate(gust_durations):
    ax = axes[k]
    for j, name in enumerate(PREVIEWED):
        ax.plot(tp, psweep[:, j, k], marker="o", ms=3, color=COLOR[name], ls=STYLE[name], label=LABEL[name])
    for name in ("mpc", "mpc_pe"):
        ax.axhline(source[(name, Lg)], color=COLOR[name], lw=0.8, alpha=0.6)
    ax.set_xscale("symlog", linthresh=20.0)
    ax.set_xlim(-1.0, 1.2 * tp[-1])
    ax.set_title(f"$L_g$ = {Lg:g} s", fontsize=9)
    ax.set_xlabel("preview [ms]")
axes[0].set_ylabel("peak root-stress reduction [%]")
axes[0].legend(fontsize=6, loc="lower right")
fig.suptitle(f"Slide 44 vs the gust preview (1 sample = {1e3 * design.dt:g} ms = {design.dt * design.speed:g} m "
             "of flight)", fontsize=10)
fig.tight_layout()
out.figure(fig, "stress_reduction_preview", preview_samples=np.array(previews), reductions=psweep,
           durations=np.array(gust_durations))
plt.show()

rows, best_preview = [], {}
for j, name in enumerate(PREVIEWED):
    src_name = "mpc_pe" if name == "mpc_pe_bias" else name
    srcs = np.array([source[(src_name, Lg)] for Lg in gust_durations])
    for k, Lg in enumerate(gust_durations):
        p_star = gla.crossing(previews, psweep[:, j, k], srcs[k])
        rid = f"mpc.preview.{name}.{KEY[Lg]}.crossing_samples"
        if np.isfinite(p_star):
            out.result(rid, p_star, "samples", note=f"preview (interpolated) at which the reduction meets the "
                                                    f"source's {LABEL[src_name]} value {srcs[k]:g} %; "
                                                    f"{p_star * design.dt * 1e3:.0f} ms, "
                                                    f"{p_star * design.dt * design.speed:.1f} m ahead")
        out.result(f"mpc.preview.{name}.{KEY[Lg]}.reduction_full_preview", psweep[-1, j, k], "%",
                   note=f"the whole horizon previewed ({previews[-1]} samples)")
        rows.append([LABEL[name], Lg, srcs[k], psweep[0, j, k], p_star, p_star * design.dt * 1e3, psweep[-1, j, k]])
    err = np.abs(psweep[:, j, :] - srcs[None, :]).max(axis=1)
    best = int(np.argmin(err))
    best_preview[name] = previews[best]
    out.result(f"mpc.preview.{name}.best_common_preview", previews[best], "samples",
               note=f"the one preview that brings all three reductions closest to the source's "
                    f"({', '.join(f'{v:.1f}' for v in psweep[best, j])} % vs "
                    f"{', '.join(f'{v:g}' for v in srcs)} %)")
    out.result(f"mpc.preview.{name}.best_common_max_abs_error", float(err[best]), "%",
               note="largest |ours - source| over the three gusts at that preview; the slide-44 tolerance is 2 "
                    "points" + ("" if err[best] <= 2.0 else ": no single preview reproduces the three"))
out.table("preview", ["controller", "L_g [s]", "source [%]", "no preview [%]", "preview meeting the source "
                      "[samples]", "[ms]", "whole horizon previewed [%]"], rows,
          caption="Gust preview needed to reach the source's reductions (the bias variant against the source's "
                  "MPC with PE)")

# %% [markdown]
# ## 3. Responses to the 0.25 s gust (layout of slides 44–45)

# %%
def response_figures(runs, names, suffix, title):
    for stem, fig, arrays in gla_plots.response_figures(runs, names, figure_duration, ac_plant, design.u_max, title,
                                                        STYLES, gla_mode_labels):
        out.figure(fig, f"{stem}_{suffix}", **arrays)
        plt.show()


gla_mode_labels = mode_labels(ac_plant)
response_figures(runs, list(gla.CONTROLLERS), "healthy", "Healthy aircraft")

# %% [markdown]
# **Constraints honoured.** The MPC moves stay within the position and rate limits (QP constraints); the LQR's are
# clipped to them. Checked over every 1-cos run:

# %%
rows = []
for name in NAMES:
    u = np.vstack([runs[(name, Lg)].u for Lg in gust_durations])
    du = np.vstack([np.diff(runs[(name, Lg)].u, axis=0, prepend=0.0) for Lg in gust_durations])
    rows.append([LABEL[name], *np.degrees(np.abs(u).max(axis=0)), *np.degrees(np.abs(du).max(axis=0)) / design.dt])
    assert np.all(np.abs(u) <= design.u_max + 1e-9) and np.all(np.abs(du) <= design.rate_max * design.dt + 1e-9)
out.table("constraints", ["controller", "max |elevator| [deg]", "max |aileron| [deg]", "max elevator rate [deg/s]",
                          "max aileron rate [deg/s]"], rows,
          caption=f"Largest deflections and rates over the 1-cos runs (limits {np.degrees(design.u_max[0]):g} deg, "
                  f"{np.degrees(design.rate_max[0]):g} deg/s)")

# %% [markdown]
# ## 4. Dryden turbulence (slide 46)
#
# Seeded realisations (the number is a data-file knob, stated in the captions) of 30 s of Dryden vertical
# turbulence, $\sigma_w$ = 5 m/s (slide 43), $L_w$ = 533.4 m; every controller flies the same realisations. The
# table gives the RMS and the peak of each increment averaged over the realisations ("average RMS and peak values",
# slide 46) with the standard deviation over the realisations.

# %%
SIG_UNIT = {"load_factor": "-", "root_stress": "MPa", "elevator": "deg", "aileron": "deg"}
N_REAL = design.dryden_realisations


def dryden_table(stats, names, prefix, name, caption):
    rows = recorded(gla_ledger.dryden_rows(stats, names, prefix, paper, LABEL))
    out.table(name, ["", "controller", "signal", "source", f"ours (mean of {N_REAL})", "std over realisations",
                     "status"], rows, caption=caption)


dry = gla.dryden_runs(setup, ctrls, design, mapper=map_cases)
stats = gla.dryden_statistics(dry)
low_share = float(np.mean([gla.variance_share_below(r.out("root_stress"), design.dt, 0.5) for r in dry["no_gla"]]))
out.result("mpc.dryden.no_gla.root_stress_variance_share_below_0p5hz", low_share, "-",
           note=f"mean over the {N_REAL} realisations (Welch PSD): the turbulence stress is mostly the quasi-static "
                "response to the long Dryden wavelengths (L_w = 533 m), not the 1-4 Hz response of slide 44's gusts")
dryden_table(stats, list(gla.CONTROLLERS), "mpc.dryden", "dryden",
             f"Average RMS and peak of the increments over {N_REAL} Dryden realisations (slide 46); load factor in "
             "g, root stress in MPa, surfaces in deg")

# %% [markdown]
# **The headline comparison: each controller relative to no GLA.** The ratio of a controller's average RMS to the
# no-GLA average RMS is free of the units and of the aircraft's absolute gust sensitivity; the source's ratio is
# that of its two printed entries. The error bars are the standard deviation over the realisations of the
# per-realisation ratio.


# %%
def ratio_rows(stats, names, prefix):
    return recorded(gla_ledger.ratio_rows(stats, names, prefix, paper, LABEL))


rows = ratio_rows(stats, NAMES, "mpc.dryden")
out.table("dryden_ratios", ["controller", "signal", "source RMS ratio to no GLA", "ours", "std over realisations",
                            "status"], rows,
          caption=f"Dryden turbulence: each controller's average RMS relative to no GLA ({N_REAL} realisations)")
for n in NAMES:
    for s in ("load_factor", "root_stress"):
        ours = stats[n].mean("peak", s) / stats["no_gla"].mean("peak", s)
        src = paper.get(f"mpc.dryden.{n}.{s}.peak")
        note = "our average peak over the no-GLA average peak"
        if src is not None:
            note += (f"; source ratio as printed {src.value / paper[f'mpc.dryden.no_gla.{s}.peak'].value:.3f}"
                     + (" (garbled peak stresses: see section 5)" if s == "root_stress" else ""))
        out.result(f"mpc.dryden.{n}.{s}.peak_ratio_to_no_gla", ours, "-", note=note)


def ratio_figure(stats, names, prefix, fname, title):
    arrays = gla_ledger.ratio_arrays(stats, names, prefix, paper)
    out.figure(gla_plots.ratio_figure(arrays, names, title, STYLES), fname, **arrays)
    plt.show()


ratio_figure(stats, NAMES, "mpc.dryden", "dryden_ratios",
             f"Slide 46 relative to no GLA (bars: ours, mean of {N_REAL}, +- std; black: source)")

# %% [markdown]
# **Does the preview that best fits slide 44 also explain slide 46?** MPC with PE flies the same realisations knowing
# the gust `best_common_preview` samples ahead (section 2).

# %%
p_best = best_preview["mpc_pe"]
dry_p = gla.dryden_runs(setup, ctrls, design, names=("mpc_pe",), preview_steps=p_best, mapper=map_cases)
stats_p = gla.dryden_statistics({**dry_p, "no_gla": dry["no_gla"]})
for s in ("load_factor", "root_stress"):
    i = gla.SIGNALS.index(s)
    ours = stats_p["mpc_pe"].mean("rms", s) / stats["no_gla"].mean("rms", s)
    src = paper[f"mpc.dryden.mpc_pe.{s}.rms_ratio_to_no_gla"].value
    out.result(f"mpc.preview.dryden.mpc_pe.{s}.rms_ratio_to_no_gla", ours, "-",
               note=f"MPC with PE told {p_best} gust samples ahead, {N_REAL} realisations (std of the "
                    f"per-realisation ratio {np.std(stats_p['mpc_pe'].ratio_rms[:, i], ddof=1):.3f}); the source's "
                    f"ratio {src:.3f}; without preview {stats['mpc_pe'].mean('rms', s) / stats['no_gla'].mean('rms', s):.3f}")
    print(f"{s}: with {p_best} samples of preview {ours:.3f} (source {src:.3f})")

# %%
r0 = {n: dry[n][0] for n in gla.CONTROLLERS}
t = r0["no_gla"].t
fig, axes = plt.subplots(4, 1, figsize=(7, 7), sharex=True)
arrays = {"t": t, "gust": r0["no_gla"].gust}
axes[0].plot(t, r0["no_gla"].gust, color="k", lw=0.8)
axes[0].set_ylabel("gust [m/s]")
for n in gla.CONTROLLERS:
    lw = 1.2 if n in ("no_gla", "mpc_pe") else 0.8
    axes[1].plot(t, r0[n].out("load_factor"), color=COLOR[n], lw=lw, label=LABEL[n])
    axes[2].plot(t, r0[n].out("root_stress") / 1e6, color=COLOR[n], lw=lw)
    arrays[f"{n}_load_factor"] = r0[n].out("load_factor")
    arrays[f"{n}_root_stress"] = r0[n].out("root_stress") / 1e6
    if n != "no_gla":
        axes[3].plot(t, np.degrees(r0[n].aileron), color=COLOR[n], lw=lw)
        arrays[f"{n}_aileron"] = np.degrees(r0[n].aileron)
axes[1].set_ylabel("load factor [g]")
axes[2].set_ylabel("root stress [MPa]")
axes[3].set_ylabel("aileron [deg]")
axes[3].set_xlabel("time [s]")
axes[1].legend(fontsize=6, ncol=3)
axes[0].set_title("Dryden turbulence, realisation 0, first 10 s", fontsize=10)
axes[3].set_xlim(0, 10)
fig.tight_layout()
out.figure(fig, "dryden_response", **arrays)
plt.show()

# %% [markdown]
# ## 5. The crippled aircraft (slides 47–49)
#
# The damage is not described in the talk. Here: elevator and aileron effectiveness halved (their input columns of
# the plant scaled by 0.5), the controllers unchanged and not told. The prediction error of MPC with PE sees the
# missing control force as a model error. Slide 49 prints no no-GLA row; with surfaces held at trim our crippled
# no-GLA aircraft is the healthy one, and the source's healthy no-GLA row is taken as its reference for the ratios
# (stated in data/paper); the MPC-with-PE-to-LQR ratio needs no such assumption.

# %%
CRIP = ("no_gla", "lqr", "mpc_pe", "mpc_pe_bias")
crip = gla.crippled(setup.plant_d, elevator=design.crippled_elevator, aileron=design.crippled_aileron)
runs_c = gla.one_minus_cosine_runs(setup, ctrls, design, [figure_duration], plant_d=crip, names=CRIP)
response_figures(runs_c, ["no_gla", "lqr", "mpc_pe", "mpc_pe_bias"], "crippled", "Crippled aircraft")
red_c = gla.stress_reductions(runs_c, [figure_duration])
for n in CRIP[1:]:
    out.result(f"mpc.crippled.stress_reduction.{n}.{KEY[figure_duration]}", red_c[(n, figure_duration)], "%",
               note="crippled aircraft, 1-cos gust (not printed in the source)")
dry_c = gla.dryden_runs(setup, ctrls, design, names=CRIP, plant_d=crip, mapper=map_cases)
stats_c = gla.dryden_statistics(dry_c)
dryden_table(stats_c, list(CRIP), "mpc.crippled", "crippled",
             f"Crippled aircraft: average RMS and peak over {N_REAL} Dryden realisations (slide 49); no-GLA row: "
             "ours only")
rows = ratio_rows(stats_c, CRIP[1:], "mpc.crippled")
for s in ("load_factor", "root_stress"):
    i = gla.SIGNALS.index(s)
    ours = stats_c["mpc_pe"].mean("rms", s) / stats_c["lqr"].mean("rms", s)
    per = stats_c["mpc_pe"].rms[:, i] / stats_c["lqr"].rms[:, i]
    rid = f"mpc.crippled.mpc_pe.{s}.rms_ratio_to_lqr"
    note = f"ratio of the averages over {N_REAL} realisations; per-realisation {per.min():.3f}..{per.max():.3f}"
    rec = out.result(rid, ours, "-", note=note) if paper[rid].admits(ours, paper[rid].tolerance) else \
        out.result(rid, ours, "-", status="differs", note=note + "; " + gla_ledger.ratio_reason(
            "mpc_pe", s, ours, paper[rid].value, LABEL["mpc_pe"], "mpc.crippled"))
    rows.append(["MPC with PE / LQR", s, paper[rid].value, ours, float(np.std(per, ddof=1)), rec.status])
out.table("crippled_ratios", ["controller", "signal", "source RMS ratio", "ours", "std over realisations", "status"],
          rows, caption="Crippled aircraft: RMS relative to no GLA (the source's reference: slide 46's healthy "
                        "no-GLA row) and MPC with PE relative to LQR")
ratio_figure(stats_c, list(CRIP[1:]), "mpc.crippled", "crippled_ratios",
             f"Slide 49 relative to no GLA (bars: ours, mean of {N_REAL}, +- std; black: source)")

# %% [markdown]
# ### The units of the source's stress column (slides 46, 49, 62, 76)
#
# As printed, the source's RMS stress per RMS g in turbulence is 6–11 MPa/g, and four "peak" stresses lie below
# their own RMS. The same talk's other HALE figures show far larger stresses for comparable load factors: the gust
# case of slides 61–62 plots up to 250 MPa with a load-factor axis up to 4.5 g, slide 76 up to 3.0 × 10⁸ Pa with a
# load-factor axis up to 3 g (axis limits, so only the order of magnitude). Every stress entry of slides 46 and 49
# lies in [1, 10), unlike the other columns: the hypothesis tested here is that the column holds the mantissas of
# values in Pa whose power of ten was lost by extraction (MATLAB's 4.7404e+07), against reading it as MPa.

# %%
ROWS46 = [("mpc.dryden", n) for n in ("mpc_pe", "mpc", "lqr", "no_gla")] + \
         [("mpc.crippled", n) for n in ("mpc_pe", "lqr")]
printed = {k: np.array([paper[f"{pre}.{n}.{k}"].value for pre, n in ROWS46])
           for k in ("root_stress.rms", "root_stress.peak", "load_factor.rms")}
readings = gla.stress_readings(printed["root_stress.rms"], printed["root_stress.peak"], printed["load_factor.rms"])
axis62 = paper["mixnorm.gust_80.max_stress.axis_max"].value / paper["mixnorm.gust_80.load_factor.axis_max"].value
axis76 = paper["mdo.gust_stress_max.axis_max"].value / 1e6 / paper["mdo.maneuver_load_factor.axis_max"].value
ours_per_g = np.array([stats[n].mean("rms", "root_stress") / stats[n].mean("rms", "load_factor") for n in NAMES +
                       ("no_gla",)])
static_per_g = setup.plant.trim.root_stress / 1e6 / np.cos(setup.plant.trim.alpha)
rows = []
for i, (pre, n) in enumerate(ROWS46):
    a, b = readings["as_printed"], readings["pa_mantissa"]
    rows.append([("slide 46, " if pre == "mpc.dryden" else "slide 49, ") + LABEL[n], a.rms_mpa[i], a.peak_mpa[i],
                 a.peak_over_rms[i], a.mpa_per_g[i], b.rms_mpa[i], b.peak_mpa[i], b.peak_over_rms[i], b.mpa_per_g[i]])
out.table("stress_units", ["row", "MPa: RMS", "MPa: peak", "MPa: peak/RMS", "MPa: RMS MPa per g",
                           "Pa mantissa: RMS [MPa]", "Pa mantissa: peak [MPa]", "Pa mantissa: peak/RMS",
                           "Pa mantissa: MPa per g"], rows,
          caption="Two readings of the stress column of slides 46 and 49 (stress per g: RMS stress / RMS load "
                  "factor of the same row)")
for key, r in readings.items():
    out.result(f"mpc.stress_units.{key}.peak_over_rms_min", float(r.peak_over_rms.min()), "-",
               note="smallest peak/RMS over the six rows of slides 46 and 49 (a peak below its RMS is impossible)")
    out.result(f"mpc.stress_units.{key}.peak_over_rms_max", float(r.peak_over_rms.max()), "-",
               note="largest peak/RMS over the six rows")
    out.result(f"mpc.stress_units.{key}.mpa_per_g_min", float(r.mpa_per_g.min()), "MPa/g",
               note="smallest RMS stress per RMS load factor over the six rows")
    out.result(f"mpc.stress_units.{key}.mpa_per_g_max", float(r.mpa_per_g.max()), "MPa/g",
               note="largest RMS stress per RMS load factor over the six rows")
out.result("mpc.stress_units.slide62_axis_mpa_per_g", axis62, "MPa/g",
           note="slides 61-62 (same aircraft, 80 m/s gust): stress axis limit / load-factor axis limit (order only)")
out.result("mpc.stress_units.slide76_axis_mpa_per_g", axis76, "MPa/g",
           note="slide 76 (MDO wing, gust): stress axis limit / load-factor axis limit (order only)")
out.result("mpc.stress_units.ours_turbulence_mpa_per_g_min", float(ours_per_g.min()), "MPa/g",
           note="our RMS root stress per RMS load factor in Dryden turbulence, over the controllers")
out.result("mpc.stress_units.ours_turbulence_mpa_per_g_max", float(ours_per_g.max()), "MPa/g",
           note="our RMS root stress per RMS load factor in Dryden turbulence, over the controllers")
out.result("mpc.stress_units.ours_static_mpa_per_g", static_per_g, "MPa/g",
           note="our trimmed 1-g root stress per g (quasi-static loading)")
pa_no_gla = readings["pa_mantissa"].rms_mpa[3]
out.result("mpc.stress_units.pa_mantissa.ours_over_source_stress_rms_no_gla",
           stats["no_gla"].mean("rms", "root_stress") / pa_no_gla, "-",
           note="our no-GLA RMS root stress over the source's read as Pa mantissas")
out.result("mpc.stress_units.as_printed.ours_over_source_stress_rms_no_gla",
           stats["no_gla"].mean("rms", "root_stress") / printed["root_stress.rms"][3], "-",
           note="our no-GLA RMS root stress over the source's read as MPa")
out.result("mpc.stress_units.ours_over_source_load_factor_rms_no_gla",
           stats["no_gla"].mean("rms", "load_factor") / printed["load_factor.rms"][3], "-",
           note="our no-GLA RMS load factor over the source's (the same under both readings)")
a, b = readings["as_printed"], readings["pa_mantissa"]
print(f"as MPa: peak/RMS {a.peak_over_rms.min():.2f}..{a.peak_over_rms.max():.2f}, {a.mpa_per_g.min():.1f}.."
      f"{a.mpa_per_g.max():.1f} MPa/g; as Pa mantissas: peak/RMS {b.peak_over_rms.min():.2f}.."
      f"{b.peak_over_rms.max():.2f}, {b.mpa_per_g.min():.0f}..{b.mpa_per_g.max():.0f} MPa/g; slides 61-62 axes "
      f"{axis62:.0f}, slide 76 axes {axis76:.0f} MPa/g; ours in turbulence {ours_per_g.min():.0f}.."
      f"{ours_per_g.max():.0f} MPa/g, static {static_per_g:.0f} MPa/g")

# %% [markdown]
# ## 6. QP solvers in the closed loop
#
# The same 1-cos run of MPC with PE with DAQP (exact dual active set, warm-started by the previous active set) and
# with OSQP (ADMM, tolerance 1e-6). The times are the solvers' own (C code only, no Python overhead);
# `benchmarks/03_mpc_qp.py` times whole controller steps against cvxpy.

# %%
other = "osqp" if qp_solver == "daqp" else "daqp"
ctrl_other = gla.design_controllers(setup, design, solver=other)
Lg = float(gust_durations[0])
r_a = runs[("mpc_pe", Lg)]
r_b = gla.one_minus_cosine_runs(setup, {**ctrl_other, "no_gla": ctrls["no_gla"], "lqr": ctrls["lqr"]}, design,
                                [Lg])[("mpc_pe", Lg)]
du = float(np.degrees(np.abs(r_a.u - r_b.u).max()))
out.result("mpc.gla.daqp_vs_osqp_max_input_difference", du, "deg",
           note=f"MPC with PE, L_g = {Lg:g} s: {qp_solver} vs {other}")
# Solve times vary from run to run, so they are printed here, not saved (the saved outputs must regenerate exactly).
for s_name, r in ((qp_solver, r_a), (other, r_b)):
    print(f"{s_name}: median solver-reported time {1e3 * np.median(r.solve_time):.4f} ms, "
          f"p95 {1e3 * np.percentile(r.solve_time, 95):.4f} ms")
rows = [[s_name, int(np.median(r.iterations)), int(r.iterations.max())] for s_name, r in ((qp_solver, r_a), (other, r_b))]
out.table("qp_solvers", ["solver", "median iterations", "max iterations"], rows,
          caption=f"QP iterations per step in the HALE closed loop ({ctrls['mpc_pe'].Nu * 2} variables, "
                  f"{ctrls['mpc_pe'].constraint_matrix.shape[0]} constraint rows); max input difference {du:.1e} deg")

# %% [markdown]
# ## 7. Non-minimum phase: internal instability of the inverting MPC (slide 51)
#
# Slide 51: with $R = 0$ and $N_u = N_p$, $H$ is square and $U^* = H^{-1}(\dots)$ inverts the plant, cancelling
# its unstable zeros with unstable poles. The HALE model's elevator → load-factor channel is non-minimum phase, but
# it has a direct feedthrough (the elevator's own lift), so the square-$H$ inversion argument does not apply
# literally; the strictly proper elevator → **altitude** channel of the prediction model has the classic zero at
# $s = +4.1$ rad/s (discrete $z = 1.086$). Regulating the altitude after a vertical-speed disturbance
# ($w_0$ = 1 m/s), unconstrained MPC:

# %%
nmp_model = mpc_model(setup.model.select(["altitude"], ["elevator"]), 1, dt=design.dt)
zeros = np.asarray(ct.zeros(nmp_model.sys))
z_nmp = float(np.max(np.abs(zeros)))
x0 = np.zeros(nmp_model.n_states)
x0[setup.model.state_names.index("w")] = 1.0
rows, sims = [], {}
ROUNDOFF_M = 1e-6                     # m: altitudes below this are round-off of the inverting controller


def nmp_case(case):
    """One (Np, Nu, R) of slide 51: the unconstrained MPC's spectral radius and its closed-loop run from x0."""
    Np, Nu, R = case
    c = MpcController(nmp_model, Np, Nu, 1.0, R)
    return closed_loop_spectral_radius(c), simulate_closed_loop(nmp_model.sys, c, x0, None, nmp_steps)


nmp_cases = [(Np, Nu, R) for Np, Nu in nmp_horizons for R in nmp_input_weights]
for (Np, Nu, R), (rho, sim) in zip(nmp_cases, map_cases(nmp_case, nmp_cases)):
    sims[(Np, Nu, R)] = sim
    peak = float(np.abs(sim.y[5:, 0]).max())
    # perfect inversion leaves round-off (1e-7 m, machine-dependent): shown as the bound it meets
    rows.append([Np, Nu, R, rho, peak if peak >= ROUNDOFF_M else f"< {ROUNDOFF_M:g}",
                 float(np.degrees(np.abs(sim.u).max()))])
out.table("nmp", ["Np", "Nu", "R [1/rad^2]", "closed-loop spectral radius", "max |altitude| after 0.1 s [m]",
                  "max |elevator| [deg]"], rows,
          caption=f"Slide 51 on the HALE elevator -> altitude channel (discrete NMP zero {z_nmp:.4f}); the open "
                  f"loop's slow real pole {max(abs(np.linalg.eigvals(nmp_model.A))):.6f} is nearly cancelled by a "
                  "zero and stays")
inv = sims[(nmp_horizons[0][0], nmp_horizons[0][1], nmp_input_weights[0])]
pen = sims[(nmp_horizons[-1][0], nmp_horizons[-1][1], nmp_input_weights[-1])]
out.result("mpc.nmp.inverse_spectral_radius", closed_loop_spectral_radius(
    MpcController(nmp_model, *nmp_horizons[0], 1.0, nmp_input_weights[0])), "-",
    note=f"R = 0, Nu = Np: equals the NMP zero {z_nmp:.5f} (cancelled)")
out.result("mpc.nmp.penalised_spectral_radius", closed_loop_spectral_radius(
    MpcController(nmp_model, *nmp_horizons[-1], 1.0, nmp_input_weights[-1])), "-",
    note="R > 0 and Np > Nu: internally stable up to the open loop's nearly unobservable slow pole")
fig, axes = plt.subplots(2, 1, figsize=(7, 4.8), sharex=True)
tt = np.arange(nmp_steps) * design.dt
for sim, label, col in ((inv, f"R = 0, Nu = Np = {nmp_horizons[0][0]}", "C3"),
                        (pen, f"R = {nmp_input_weights[-1]:g}, Np = {nmp_horizons[-1][0]} > Nu = "
                              f"{nmp_horizons[-1][1]}", "C0")):
    axes[0].plot(tt, sim.y[:, 0], color=col, label=label)
    axes[1].semilogy(tt, np.maximum(np.degrees(np.abs(sim.u[:, 0])), 1e-6), color=col)
axes[0].set_ylabel("altitude [m]")
axes[0].legend(fontsize=8)
axes[1].set_ylabel("|elevator| [deg]")
axes[1].set_xlabel("time [s]")
axes[0].set_title("Slide 51: the inverting MPC tracks perfectly while its input diverges", fontsize=10)
fig.tight_layout()
out.figure(fig, "nmp", t=tt, inverse_altitude=np.where(np.abs(inv.y[:, 0]) < ROUNDOFF_M, 0.0, inv.y[:, 0]),
           inverse_elevator=inv.u[:, 0],
           penalised_altitude=pen.y[:, 0], penalised_elevator=pen.u[:, 0])
plt.show()

# %% [markdown]
# ## 8. The headline controller on the nonlinear plant
#
# The controllers were designed on a linear model and, so far, flown on the linear plant. Here MPC with PE (slide
# 42's $G_o$) closes the loop on the unified *nonlinear* model of notebook 02 (`aselib.aircraft.hale.nonlinear`: the
# nonlinear generalised forces with the deformation-dependent mass matrix of slide 37, the full inertial terms of
# slides 34–35, Jones's lags on the nonlinear loads and the gust delay to the tail; its linearisation is the linear
# plant, a unit test). Between samples the move and the gust are held and the plant is integrated by ROS2
# (`nonlinear_substeps` steps per sample).

# %%
from aselib.aircraft.hale.nonlinear import nonlinear_plant

nl_plant = nonlinear_plant(ac_plant, design.speed, design.altitude, aero=design.plant_aero,
                           gust_delay=design.plant_gust_delay)
rows, nl_runs = [], {}
for Lg in nonlinear_durations:
    w = gla.one_minus_cosine_gust(setup, design, Lg)
    for n in ("no_gla", "mpc_pe"):
        nl_runs[(n, Lg)] = gla.run_gla_nonlinear(setup, ctrls[n], w, nl_plant, substeps=nonlinear_substeps)
    ref_nl = gla.gla_metrics(nl_runs[("no_gla", Lg)]).peak["root_stress"]
    pe_nl = gla.gla_metrics(nl_runs[("mpc_pe", Lg)]).peak["root_stress"]
    red_nl = gla.stress_reduction(pe_nl, ref_nl)
    du = float(np.degrees(np.abs(nl_runs[("mpc_pe", Lg)].u - runs[("mpc_pe", Lg)].u).max()))
    dn = {n: float(np.abs(nl_runs[(n, Lg)].out("root_stress") - runs[(n, Lg)].out("root_stress")).max()
                   / np.abs(runs[(n, Lg)].out("root_stress")).max()) for n in ("no_gla", "mpc_pe")}
    out.result(f"mpc.nonlinear.stress_reduction.mpc_pe.{KEY[Lg]}", red_nl, "%",
               note=f"MPC with PE on the nonlinear plant; {red[('mpc_pe', Lg)]:.2f} % on the linear plant")
    out.result(f"mpc.nonlinear.mpc_pe.{KEY[Lg]}.max_input_difference", du, "deg",
               note="largest difference of the surface moves, nonlinear vs linear plant")
    for n in ("no_gla", "mpc_pe"):
        out.result(f"mpc.nonlinear.{n}.{KEY[Lg]}.root_stress_max_rel_difference", dn[n], "-",
                   note="max |stress(nonlinear) - stress(linear)| / max |stress(linear)| over the run")
    rows.append([Lg, ref_nl, gla.gla_metrics(runs[("no_gla", Lg)]).peak["root_stress"], red_nl, red[("mpc_pe", Lg)],
                 du])
out.table("nonlinear_plant", ["L_g [s]", "no-GLA peak stress, nonlinear [MPa]", "linear [MPa]",
                              "MPC-with-PE reduction, nonlinear [%]", "linear [%]", "max move difference [deg]"],
          rows, caption="The headline controller on the nonlinear unified model vs the linear plant")
Lg = float(nonlinear_durations[0])
fig, axes = plt.subplots(3, 1, figsize=(7, 6), sharex=True)
arrays = {"t": nl_runs[("no_gla", Lg)].t}
for n in ("no_gla", "mpc_pe"):
    for plant_name, r, ls in (("nonlinear", nl_runs[(n, Lg)], "-"), ("linear", runs[(n, Lg)], ":")):
        axes[0].plot(r.t, r.out("root_stress") / 1e6, color=COLOR[n], ls=ls, label=f"{LABEL[n]}, {plant_name}")
        axes[1].plot(r.t, r.out("load_factor"), color=COLOR[n], ls=ls)
        arrays[f"{n}_{plant_name}_root_stress"] = r.out("root_stress") / 1e6
        arrays[f"{n}_{plant_name}_load_factor"] = r.out("load_factor")
        if n == "mpc_pe":
            axes[2].step(r.t, np.degrees(r.aileron), where="post", color="C3", ls=ls, label=f"aileron, {plant_name}")
            axes[2].step(r.t, np.degrees(r.elevator), where="post", color="C0", ls=ls, label=f"elevator, {plant_name}")
            arrays[f"{plant_name}_aileron"], arrays[f"{plant_name}_elevator"] = np.degrees(r.aileron), np.degrees(
                r.elevator)
axes[0].set_ylabel("root stress increment [MPa]", fontsize=8)
axes[1].set_ylabel("load factor increment [g]", fontsize=8)
axes[2].set_ylabel("MPC with PE moves [deg]", fontsize=8)
axes[0].legend(fontsize=6, ncol=2)
axes[2].legend(fontsize=6, ncol=2)
axes[2].set_xlabel("time [s]")
axes[2].set_xlim(0, 4)
axes[0].set_title(f"Nonlinear (solid) vs linear (dotted) plant, $L_g$ = {Lg:g} s", fontsize=10)
fig.tight_layout()
out.figure(fig, "nonlinear_plant", **arrays)
plt.show()

# %% [markdown]
# ## The source's claims (slides 44–51), evaluated on ours
#
# Each qualitative statement of the slides is a row of `data/paper` (`kind: claim`), evaluated on our numbers:
# `reproduced`/`calibrated` when it holds on ours (calibrated: our aircraft's mass is fitted to slide 74's C_L),
# `contradicted` with the reason when it does not.

# %%
def claim(cid, values=None, observed=None, why=""):
    """Evaluate one claim; when it does not hold, record it 'contradicted' with the reason ``why``."""
    status = claim_status(out.source(cid).form, values=values, observed=observed)
    return out.claim(cid, values=values, observed=observed, status=status, note=why)


for Lg in gust_durations:
    claim(f"mpc.claim.stress_reduction_ordering.{KEY[Lg]}", values={n: red[(n, Lg)] for n in SOURCE_ROWS},
          why="no preview, slide 42's G_o; ours: LQR and plain MPC within a point of each other (same cost and "
              "terminal weight), so their order is not robust")
claim("mpc.claim.mpc_pe_best", observed=all(red[("mpc_pe", Lg)] > red[(n, Lg)] for Lg in gust_durations
                                            for n in ("lqr", "mpc")),
      why="at every L_g, no preview")
grid = sorted(gust_durations)
for n in SOURCE_ROWS:
    out.claim(f"mpc.claim.stress_reduction_trend.{n}", values=[red[(n, Lg)] for Lg in grid], grid=grid,
              note="reductions at L_g = " + ", ".join(f"{Lg:g}" for Lg in grid) + " s")
names4 = ["mpc", "lqr", "no_gla", "mpc_pe"]
for cid, kind, s in (("rms_load_factor", "rms", "load_factor"), ("rms_root_stress", "rms", "root_stress"),
                     ("peak_load_factor", "peak", "load_factor")):
    claim(f"mpc.claim.dryden.{cid}", values={n: stats[n].mean(kind, s) for n in names4},
          why=f"means over {N_REAL} realisations; slide 42's one-step correction does not counter the slowly "
              "varying turbulence (the bias variant does: "
              f"{stats['mpc_pe_bias'].mean(kind, s) / stats['no_gla'].mean(kind, s):.2f} of no GLA)")
rms_s = {n: stats[n].mean("rms", "root_stress") for n in ("mpc_pe", "no_gla", "lqr", "mpc")}
claim("mpc.claim.dryden.only_mpc_pe_lowers_rms_stress",
      observed=rms_s["mpc_pe"] < rms_s["no_gla"] <= min(rms_s["lqr"], rms_s["mpc"]),
      why=", ".join(f"{LABEL[n]} {v:.3g} MPa" for n, v in rms_s.items()) + f" (means of {N_REAL}); the bias variant "
          f"lowers it to {stats['mpc_pe_bias'].mean('rms', 'root_stress'):.3g} MPa")
claim("mpc.claim.dryden.mpc_pe_elevator_rms",
      values={n: stats[n].mean("rms", "elevator") for n in ("no_gla", "mpc_pe", "lqr")},
      why="our no-GLA aircraft holds its surfaces at trim (zero elevator); the source's baseline moves the elevator "
          "(an undescribed pitch loop)")
for kind, s, cid in (("rms", "load_factor", "rms_load_factor"), ("peak", "load_factor", "peak_load_factor"),
                     ("rms", "root_stress", "rms_root_stress"), ("rms", "aileron", "rms_aileron"),
                     ("peak", "aileron", "peak_aileron"), ("rms", "elevator", "rms_elevator"),
                     ("peak", "elevator", "peak_elevator")):
    claim(f"mpc.claim.crippled.{cid}", values={n: stats_c[n].mean(kind, s) for n in ("mpc_pe", "lqr")},
          why=f"crippling assumed (effectiveness halved), means of {N_REAL}; the bias variant: "
              f"{stats_c['mpc_pe_bias'].mean(kind, s):.4g}" + ("; every peak at the 10 deg limit" if kind == "peak"
                                                               and s == "aileron" else ""))
claim("mpc.claim.crippled.worse_than_healthy",
      values={"crippled": stats_c["lqr"].mean("rms", "load_factor"), "healthy": stats["lqr"].mean("rms", "load_factor")},
      why="halving the control effectiveness barely changes the LQR's turbulence response here; the source's "
          "damage changes the aircraft more")
rho_model = float(max(abs(np.linalg.eigvals(mm.A - mm.B @ K_mpc))))
claim("mpc.claim.terminal_penalty_stabilises", observed=bool(rel_margin < 1e-8 and rho_model < 1.0),
      why=f"terminal condition with equality (margin {rel_margin:.1e}); unconstrained MPC law on the prediction "
          f"model: spectral radius {rho_model:.6f}")
R_low = design.R * 0.01                       # a cheap-control example: Np = 2, Nu = 1
rho_free = closed_loop_spectral_radius(MpcController(mm, 2, 1, design.Q, R_low))
rho_term = closed_loop_spectral_radius(MpcController(mm, 2, 1, design.Q, R_low, terminal="state",
                                                     Qf=gla.lqr_gain(mm, design.Q, R_low).X))
claim("mpc.claim.finite_horizon_not_stabilising", observed=bool(rho_free > 1.0 > rho_term),
      why=f"HALE prediction model, Np = 2, Nu = 1, R = design R x 0.01, unconstrained: spectral radius "
          f"{rho_free:.4f} with the stage weight as terminal weight, {rho_term:.6f} with slide 50's terminal penalty")
rho_inv = closed_loop_spectral_radius(MpcController(nmp_model, *nmp_horizons[0], 1.0, nmp_input_weights[0]))
rho_pen = closed_loop_spectral_radius(MpcController(nmp_model, *nmp_horizons[-1], 1.0, nmp_input_weights[-1]))
claim("mpc.claim.nmp_cancellation", observed=bool(rho_inv > 1.0),
      why=f"elevator -> altitude channel, R = 0, Nu = Np: spectral radius {rho_inv:.5f} (the NMP zero)")
pen_ctrl = MpcController(nmp_model, *nmp_horizons[-1], 1.0, nmp_input_weights[-1])
pen_poles = np.linalg.eigvals(nmp_model.A - nmp_model.B @ unconstrained_gain(pen_ctrl))
slow_open = float(max(abs(np.linalg.eigvals(nmp_model.A))))
claim("mpc.claim.nmp_remedy",
      observed=bool(np.min(np.abs(pen_poles - z_nmp)) > 1e-3 and rho_pen <= slow_open + 1e-9),
      why=f"R > 0 and Np > Nu: no closed-loop pole at the NMP zero {z_nmp:.4f} (nearest "
          f"{np.min(np.abs(pen_poles - z_nmp)):.3f} away); spectral radius {rho_pen:.7f}, set by the open loop's "
          f"slow pole ({slow_open:.7f}), nearly unobservable from the altitude")

# %% [markdown]
# ## 9. Summary
#
# * **Slide 44 (1-cos gusts).** With slide 42's $G_o$ and no preview, MPC with PE reduces the peak root stress most
#   at every gust length (37.1 / 30.0 / 17.8 % for 1.0 / 0.5 / 0.25 s), then LQR, then plain MPC (LQR and MPC
#   within a point of each other: same cost, same terminal weight); all fall as the gust shortens. The source's
#   MPC with PE stays nearly flat (45.4 → 42.9 %). The constant-bias variant of the correction reaches
#   77.4 / 59.4 / 30.5 %, more than the source for long gusts and less for short ones. Every source value is
#   spanned by the input-weight sweep or by the gust-preview sweep (`bracketed`): a preview of 2.2 / 2.6 / 3.3
#   samples (45–66 ms, 3.6–5.3 m ahead of the wing) meets the source's three MPC-with-PE values, but no single
#   preview meets all three within the 2-point tolerance (best: 3 samples, 50.7 / 47.8 / 39.9 %, 5.3 points off):
#   a short preview flattens the dependence on gust length towards the source's, which supports the reading that
#   the source's controller knew the gust somewhat ahead (or had a disturbance model), without reproducing it.
#   (Plain MPC told 2 samples ahead comes within 1.9 points of all three of the source's MPC values: one knob
#   fitted to three numbers, not a reproduction; the source says nothing of a preview for either MPC.)
# * **Slide 46 (Dryden), scale-free.** Over 10 realisations the ratios to no GLA scatter widely from realisation to
#   realisation (std 0.13–0.25 for LQR, MPC and MPC with PE): about 88 % of the no-GLA stress variance lies below
#   0.5 Hz, the quasi-static response to long wavelengths, which these controllers barely change. The source's
#   pattern — only MPC with PE lowers the RMS stress (0.55), LQR and MPC raise it slightly (1.05, 1.07) — is met by
#   LQR and MPC (1.01, 1.15: within the 10 % tolerance, `calibrated` since the aircraft's mass is fitted, at the
#   resolution of a standard error of 0.05–0.08) and not by the headline MPC with PE (1.07): slide 42's one-step
#   correction decays within the horizon and does not counter a slowly varying gust. The bias variant does (0.28,
#   below the source's 0.55). The source's RMS load factor rises by about 30 % with LQR and MPC; ours by 2 and 11 %.
#   With the 3-sample preview that best fits slide 44, MPC with PE gives 0.96 in load factor (source 0.95) but
#   0.89 in stress (source 0.55): the preview does not explain slide 46's stress.
# * **Slide 49 (crippled).** The source's crippled LQR has 1.9 times the healthy no-GLA RMS stress: its undescribed
#   damage changes the aircraft itself (or destabilises its loop); halving the control effectiveness (ours) cannot
#   do that, so its ratios `differ`; the ordering MPC with PE < LQR is met only by the bias variant.
# * **The stress units (slides 46, 49, 62, 76).** Read as MPa, the source's stress column gives four peaks below
#   their RMS and 6–11 MPa of RMS stress per RMS g; read as the mantissas of values in Pa whose power of ten was
#   lost (4.7404 for 4.7404e+07 Pa), every peak/RMS becomes 1.99–2.28 (the two ungarbled rows give 2.00 and 1.99)
#   and the stress per g 62–108 MPa/g, the order of slides 61–62 (56 MPa/g from their axes) and 76 (100) and of our
#   model (61–132 in turbulence, 135 static). Finding: the column is most likely in Pa with the exponent lost, not
#   in MPa; then our no-GLA RMS stress is 0.58 of the source's and our RMS load factor 0.49 — the same factor for
#   both, i.e. our aircraft is about half as sensitive to the same turbulence, consistently in stress and in g.
# * **Nonlinear plant.** The headline controller on the nonlinear unified model reduces the 0.25 s gust's peak stress
#   by 17.85 % (17.83 % on the linear plant); stresses differ by under 1 %: for 5 m/s gusts the linear design model
#   is adequate (notebook 02 shows where it stops being so).
#
# | what moved | before | now | why |
# | --- | --- | --- | --- |
# | MPC-with-PE correction | constant bias (77.4 / 59.4 / 30.5 %) | slide 42's $G_o$ (37.1 / 30.0 / 17.8 %); bias kept as a variant | the slide's method is the headline |
# | slide-44 statuses of MPC with PE | 2 `bracketed` by the weight sweep | `bracketed` by the weight or preview sweep | gust preview swept as a named unknown |
# | Dryden averages | 4 realisations, no spread | 10, with std and per-realisation ratios | the source averages; the spread is large |
# | slide 46/49 comparison | absolute levels, ratios without status | RMS ratios to no GLA (and MPC-PE/LQR) with statuses | scale-free, independent of the stress units |
# | stress units | "our spar is several times more stressed" | the column read as Pa mantissas (tested on slides 46, 49, 62, 76) | a unit, not a structural difference |
# | plant | linear only | the headline case also on the nonlinear unified model | issue: nonlinear model in the loop |

# %%
print(f"notebook compute time {time.perf_counter() - t_start:.1f} s")
out.finish()
