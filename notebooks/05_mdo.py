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
# # 05 — Control-integrated aeroservoelastic design optimisation of the HALE wing
#
# **What is reproduced.** Slides 65–77 of the talk (H. H. T. Liu, UTIAS, 2014): the pieces of the MDA of
# slide 66 shown one by one — the ERA reduced-order model (slide 68), the co-rotational beam (slides 69–72), the
# aerostructural trim (slide 73) — then the optimisation of the HALE wing with the load alleviation controller OFF
# and ON (slide 74), the thickness and twist distributions (slide 75), the stress envelopes (slide 76), and the
# time histories of slide 76 (each optimum rebuilt as a flexible aircraft and flown by notebook 04's controllers).
#
# **The source's claims** (slide 74): with load alleviation the optimum wing is 14.5 % smaller (219.18 → 191.47 m²),
# 41.5 % lighter (13,378 → 7,817 kg) and has a 21.7 % higher endurance factor (31.90 → 38.83), at about the same
# aspect ratio (13.98 → 14.03) and L/D (34.29 → 34.37).
#
# **How, and what differs from the source** (every number in `data/05_mdo_design.yaml` with its source or
# assumption; the code in `aselib/aircraft/hale/mdo.py`, `aselib/aero/era.py`, `aselib/structures/corotational_beam.py`):
# * *Engine.* The source's MDA (unsteady panel code + ERA, nonlinear co-rotational beam, controller synthesis inside
#   the loop) is replaced by OpenAeroStruct: a vortex lattice coupled to a tubular 7075-T6 spar (radius 7.5 % of the
#   chord, wall thickness the design variable) at 45 % chord, solved by block Gauss–Seidel, stresses by von Mises
#   with KS aggregation, optimised by SLSQP with analytic derivatives. The ERA and co-rotational pieces are shown on
#   their own (sections 1–2); the co-rotational beam then re-solves the optima's spars under their converged
#   manoeuvre loads (section 4d), outside the loop.
# * *Design variables* (slide 66): span and chord scale (hence area and aspect ratio; taper 0.48 fixed), twist
#   (4 B-spline control points, root fixed because the angle of attack carries the incidence), spar wall thickness
#   (4 control points), one angle of attack per flight point.
# * *Points and constraints.* Cruise at 80 m/s, 2000 m, trimmed for lift = weight; limit manoeuvre n = 2.5
#   (14 CFR 25.337); gust at Pratt's load factor (U_de = 50 ft/s, NACA Rep. 1206). Stress: von Mises ≤ σ_ult/1.5 at
#   the manoeuvre and gust points; wall ≤ radius; cruise C_L ≤ 0.903 (1.2 V_stall).
# * *Controller.* The load alleviation controller lowers the load above 1 g by a fraction r,
#   n_eff = 1 + (1 − r)(n − 1). At both points r is **computed** on each optimum and the optimisation and the
#   controller designs alternate to a fixed point R(r) = r (section 4c; synthesis inside every SLSQP evaluation with
#   finite differences would cost about fifteen-fold). Manoeuvre: notebook 04's laws synthesised on notebook 02's
#   model of the optimum and flown. Gust: notebook 03's MPC (its weights, horizons, terminal weight, ±10° surface
#   and 60°/s rate limits, reduced quasi-steady prediction model) designed on notebook 02's model of the optimum and
#   flown through the optimisation's design gust (Pratt's 1-cos of 25 mean chords at 50 ft/s EAS), r being slide
#   44's peak root-stress reduction against the controls held (04's state-feedback laws cannot fly that gust).
#   Before, the gust kept notebook 03's 0.31 (its 5 m/s, 1-s gust), assumed; that value still sets the runs at an
#   assumed r, and r at both points is swept, as the named unknown of the bracketing statuses.
# * *Objective.* The source maximises "Endurance" without defining it. We minimise the cruise power P = D V at the
#   fixed cruise speed (endurance for a given stored energy ∝ 1/P), in which the wing weight enters through the
#   induced drag of the required lift. The table's *endurance factor* is C_L^{3/2}/C_D of the aircraft (wing +
#   fuselage/tails drag area 1.1 m²) at cruise — the definition consistent with slide 74's own numbers
#   (EF/(L/D) = C_L^{1/2}). Maximising C_L^{3/2}/C_D itself rewards a *heavier* aircraft at fixed area (higher C_L),
#   so it is offered as an option (`objective`) but not used.
# * *Masses.* Everything but the wing: 42,365 kg (notebook 02's design mass minus its wing); wing = spar + 15 kg/m².

# %% tags=["parameters"]
load_alleviation_reduction = 0.31      # fraction of the load above 1 g removed by the controller (notebook 03 MPC)
maneuver_reduction = -1.0              # same for the manoeuvre; < 0: equal to load_alleviation_reduction
reduction_sweep = [0.15, 0.42, 0.6, 0.75]   # extra optima for the sweep of r (0 and the ON value always run)
objective = "power"                    # "power" (cruise power, default) or "endurance_factor" (C_L^1.5/C_D)
num_y = 15                             # OpenAeroStruct spanwise nodes, full span (odd)
mesh_check_num_y = [15, 31, 61]        # meshes of the lift-slope convergence check
era_dt = 0.04                          # ERA sample time [s]
era_samples = 1000                     # Markov parameters used by ERA
era_tol = 1.0e-7                       # ERA order: Hankel singular values above era_tol * the largest
beam_elements = 20                     # co-rotational benchmark: elements of the cantilever
elastica_loads = [1.0, 2.0, 5.0, 10.0] # tip-load parameters P L^2 / EI of the elastica benchmark
rho_stress_factors = [1.0, 10.0, 100.0, 1000.0]   # ON controller's stress weight / notebook 04's, swept (slide 76)
source_span_max = 55.35                # headline case: span bounded by the source's OFF span sqrt(AR S) [m] (slide 74)
span_bounded_sweep = [0.6, 0.75]       # extra r of the span-bounded case (0 and the ON value are always run)
loop_tol = 0.01                        # controllers in the loop: tolerance on |R(r) - r| of each reduction
loop_max_iter = 4                      # controller in the loop: outer iterations at most
gla_gust = "pratt"                     # gust of the MPC design in the loop: "pratt" (the optimisation's design gust:
                                       # 50 ft/s EAS, 25 mean chords) or "notebook03" (5 m/s lasting 1 s)
gla_controller = "mpc"                 # notebook 03's MPC in the loop: "mpc" (its 31 % row) or "mpc_pe"

# %%
import dataclasses
import time

import control as ct
import matplotlib.pyplot as plt
import numpy as np

from aselib.structures import corotational_beam as cb
from aselib.aero import era
from aselib.aircraft.hale import model as fa
from aselib.aircraft.hale import norm_design as hd
from aselib.aircraft.hale import mdo
from aselib.aircraft.hale import gust_alleviation as gla
from aselib.aircraft.hale.data import DESIGN_MASS_CALIBRATION
from aselib.aircraft.hale import mdo_flight as md
from aselib.dynamics.atmosphere import isa
from aselib.datafile import load_parameters
from aselib.pipeline.outputs import PAPER_DIR, NotebookOutputs
from aselib.pipeline.provenance import load_all_paper_values
from aselib.pipeline.sweep import map_cases

out = NotebookOutputs("05_mdo")
# the aircraft's mass is fitted to slide 74's C_L: every source row computed on it is calibrated (the ERA and
# co-rotational benchmarks are not)
out.calibration(**DESIGN_MASS_CALIBRATION, affects=["mdo.s_ref.*", "mdo.aspect_ratio.*", "mdo.lift_to_drag.*",
                                                    "mdo.wing_mass.*", "mdo.endurance_factor.*",
                                                    "mdo.flying_wing.*", "mdo.*.axis_max", "mdo.*.axis_min"])
out.cross_machine_tolerance(0.05, "measured 2026-12-17 between two machine types: the coupled aerostructural residual (1.99e-8 vs 1.93e-8, a solver-tolerance quantity) and the ERA fit error (2.19e-4 vs 2.12e-4) differ by 3 %; nothing else moved")
paper = load_all_paper_values(PAPER_DIR)          # the source numbers, to choose statuses
t_start = time.perf_counter()
settings = dict(load_alleviation_reduction=0.0, objective=objective, num_y=num_y)
if maneuver_reduction >= 0:
    settings["maneuver_alleviation_reduction"] = maneuver_reduction
cfg_off = mdo.MDOConfig.from_file(**settings)

# %% [markdown]
# ## 1. ERA reduced-order model (slide 68)
#
# The source builds its aerodynamic reduced-order model from pulse responses by ERA. Two checks: (a) a system of
# known order — two lightly damped modes and a real pole, 2 inputs, 2 outputs — whose order, poles and Markov
# parameters ERA must recover exactly (python-control's `eigensys_realization` gives the same model, see the tests);
# (b) the HALE aircraft of notebook 02 (39 states, gust → root stress): the ERA model's order follows from the Hankel
# singular values and its frequency response must match the full model's.

# %%
wn, zeta = np.array([2.0, 7.0]), np.array([0.03, 0.05])
A = np.zeros((5, 5))
for k in range(2):
    A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[0, 1], [-wn[k] ** 2, -2 * zeta[k] * wn[k]]]
A[4, 4] = -1.5
known = ct.c2d(ct.ss(A, [[0, 0], [1, 0.5], [0, 0], [0.3, 1], [1, -1]], [[1, 0, 1, 0, 0.5], [0, 1, 0, -1, 1]],
                     np.zeros((2, 2))), 0.05, "zoh")
Y_known = era.markov_parameters(known, 120)
era_known = era.era(Y_known, 0.05, tol=1e-9)
poles_true = np.sort_complex(np.linalg.eigvals(A))
poles_era = np.sort_complex(np.log(era_known.poles) / 0.05)
pole_err = float(np.max(np.abs(poles_era - poles_true)))
markov_err = float(np.max(np.abs(era.markov_parameters(era_known.sys, 120) - Y_known)) / np.abs(Y_known).max())
out.result("mdo.era.known_system_order", era_known.order, "-", note="true order 5 (Hankel rank)")
out.claim("mdo.claim.era_reconstructs", observed=bool(era_known.order == 5 and pole_err < 1e-9),
          note=f"a known 5-state system from its pulse responses: order {era_known.order}, poles within {pole_err:.1e} "
               "rad/s")
out.result("mdo.era.known_system_pole_error", pole_err, "rad/s", note="max |s_ERA - s_true|")
out.result("mdo.era.known_system_markov_error", markov_err, "-", note="max relative Markov-parameter error, 120 samples")

# %%
hale = fa.make_hale_aircraft(n_modes=6)
hale_model = fa.build_hale_model(80.0, 2000.0, 6, "unified", aircraft=hale)
G = hale_model.select(["root_stress"], ["gust"])
Gd = ct.c2d(G, era_dt, "zoh")
era_hale = era.era(era.markov_parameters(Gd, era_samples), era_dt, tol=era_tol)
w = np.logspace(-1.5, np.log10(0.9 * np.pi / era_dt), 300)
z = np.exp(1j * w * era_dt)
H_full = np.array([complex(np.squeeze(Gd(zz))) for zz in z])
H_era = np.array([complex(np.squeeze(era_hale.sys(zz))) for zz in z])
era_rel = float(np.max(np.abs(H_full - H_era)) / np.max(np.abs(H_full)))
out.result("mdo.era.hale_rom_order", era_hale.order, "-", note=f"gust -> root stress, full model {G.nstates} states")
out.result("mdo.era.hale_rom_max_rel_error", era_rel, "-", note="max |H_full - H_ERA| / max |H_full| up to 0.9 Nyquist")

fig, axes = plt.subplots(1, 2, figsize=(7, 3.6))
sv = era_hale.singular_values
axes[0].semilogy(np.arange(1, 41), sv[:40] / sv[0], "o", ms=3)
axes[0].axvline(era_hale.order + 0.5, color="C3", ls="--", label=f"order {era_hale.order}")
axes[0].set_xlabel("index")
axes[0].set_ylabel("Hankel singular value / largest")
axes[0].legend()
axes[1].loglog(w, np.abs(H_full) / 1e6, label=f"full ({G.nstates} states)")
axes[1].loglog(w, np.abs(H_era) / 1e6, "--", label=f"ERA ({era_hale.order} states)")
axes[1].set_xlabel("frequency [rad/s]")
axes[1].set_ylabel("|root stress / gust| [MPa/(m/s)]")
axes[1].legend(fontsize=8)
fig.suptitle("ERA of the HALE gust response (slide 68)")
fig.tight_layout()
out.figure(fig, "era_hale", singular_values=sv[:40], omega=w, mag_full=np.abs(H_full), mag_era=np.abs(H_era))
plt.show()

# %% [markdown]
# ## 2. Co-rotational beam (slides 69–72)
#
# The planar co-rotational element of `aselib.structures.corotational_beam` (Crisfield 1990; Battini & Pacoste 2002; local
# elongation u_l = (l_n² − l_o²)/(l_n + l_o) as on slide 71, tangent K_t = FᵀK_lF + Σ q_il δf as on slide 72).
# Benchmarks with exact answers: a tip moment M = 2πEI/L rolls the cantilever into a full circle (tip back at the
# clamp, rotation 2π); a dead tip load gives the elastica (reference: the exact BVP, which reproduces Mattiasson's
# 1981 table, e.g. P L²/EI = 1 → tip deflection 0.30172 L).

# %%
L_b, EI_b, EA_b = 1.0, 1.0, 1.0e5
beam = cb.cantilever(L_b, beam_elements, EA_b, EI_b)
moment = np.zeros(beam.n_dof)
moment[-1] = 2 * np.pi * EI_b / L_b
circle = cb.solve_static(beam, moment, [0, 1, 2], n_steps=16)
tip_circle = circle.tip(beam)
out.result("mdo.corot.circle_tip_distance", float(np.hypot(*tip_circle[:2])), "m",
           note="tip distance from the clamp for M = 2 pi EI/L (exact: 0)")
out.result("mdo.corot.circle_tip_rotation", float(tip_circle[2]), "rad", note="exact: 2 pi")
out.claim("mdo.claim.corotational_large_rotation",
          observed=bool(np.hypot(*tip_circle[:2]) < 1e-9 * L_b and abs(tip_circle[2] - 2 * np.pi) < 1e-9),
          note=f"tip moment 2 pi EI/L: tip {np.hypot(*tip_circle[:2]):.1e} m from the clamp, rotation "
               f"{tip_circle[2]:.12f} rad (exact: 0 and 2 pi)")
rows = []
for k in elastica_loads:
    load = np.zeros(beam.n_dof)
    load[-2] = k * EI_b / L_b ** 2
    sol = cb.solve_static(beam, load, [0, 1, 2], n_steps=max(4, int(k)))
    x, y, th = sol.tip(beam)
    ref = cb.elastica_tip_load(k)
    rows.append([k, ref[1], y / L_b, ref[0], (L_b - x) / L_b, ref[2], th, int(sol.iterations.max())])
out.table("elastica", ["P L^2/EI", "w/L exact", "w/L co-rot.", "u/L exact", "u/L co-rot.", "tip angle exact [rad]",
                       "tip angle co-rot. [rad]", "max Newton its"], rows, digits=5,
          caption=f"Cantilever with a dead tip load: {beam_elements} co-rotational elements vs the exact elastica")
out.result("mdo.corot.elastica_max_rel_error", float(max(abs(r[2] - r[1]) / r[1] for r in rows)), "-",
           note="tip deflection, over the load parameters of the table")

fig, ax = plt.subplots(figsize=(7, 4.2))
arrays = {}
for j in (4, 8, 12, 16):
    u = circle.displacements[j]
    xs, ys = beam.nodes[:, 0] + u[0::3], beam.nodes[:, 1] + u[1::3]
    ax.plot(xs, ys, "o-", ms=2, label=f"M = {circle.load_factors[j] * 2:.2f} pi EI/L")
    arrays[f"x_{j}"], arrays[f"y_{j}"] = xs, ys
s = np.linspace(0, 2 * np.pi, 200)
ax.plot(np.sin(s) / (2 * np.pi), (1 - np.cos(s)) / (2 * np.pi), "k:", lw=1, label="exact circle, R = L/(2 pi)")
ax.set_aspect("equal")
ax.set_xlabel("x / L")
ax.set_ylabel("y / L")
ax.set_title("Co-rotational cantilever under a tip moment (slides 69-72)")
ax.legend(fontsize=8, loc="upper right")
out.figure(fig, "corotational_circle", **arrays)
plt.show()

# %% [markdown]
# ## 3. The aerostructural model and its trim (slide 73)
#
# Hand checks of OpenAeroStruct on the slide-65 wing: the rigid wing's lift slope against Helmbold's formula
# (a₀ = 2π) with a mesh convergence check, the spar's tip deflection under a tip load against beam theory, then the
# trimmed cruise (lift = weight by the angle of attack; OpenAeroStruct's wing has no tail, so the pitch trim of
# slide 73 — elevator — comes from notebook 02's full HALE model for comparison).

# %%
a_helmbold = mdo.helmbold_lift_slope(cfg_off.span0 ** 2 / cfg_off.area0)
rows = []
for ny in mesh_check_num_y:
    a_vlm = mdo.wing_lift_slope(mdo.MDOConfig.from_file(num_y=ny))
    rows.append([ny, (ny - 1) // 2, a_vlm, a_helmbold, a_vlm / a_helmbold - 1])
a_elastic = mdo.wing_lift_slope(cfg_off, rigid=False)
spar = mdo.spar_tip_deflection(cfg_off, tip_load=1.0e4, wall=0.02)
out.table("lift_slope", ["num_y", "elements per half wing", "VLM dC_L/dalpha [1/rad]", "Helmbold [1/rad]",
                         "VLM/Helmbold - 1"], rows, digits=5,
          caption="Rigid-wing lift slope of the slide-65 wing (AR 17.5, taper 0.48)")
out.result("mdo.check.lift_slope_vlm", rows[0][2], "1/rad", note=f"OpenAeroStruct, num_y = {rows[0][0]}, rigid")
out.result("mdo.check.lift_slope_helmbold", a_helmbold, "1/rad", note="Helmbold, a0 = 2 pi")
out.result("mdo.check.lift_slope_elastic", a_elastic, "1/rad",
           note="flexible wing: spar behind the aerodynamic centre, lift twists the unswept wing nose-up")
out.result("mdo.check.spar_tip_deflection_rel_error", abs(spar.deflection_oas / spar.deflection_theory - 1), "-",
           note=f"uniform tube, 10 kN tip load: OAS {spar.deflection_oas:.4f} m vs P L^3/(3EI)")

# %%
# the slide-65 wing is trimmed here and again as the start of optimisations with the same model (section 4): one
# trim per distinct model, design and starting angles (aselib.aircraft.hale.mdo.StartTrims; the same results)
trims = mdo.StartTrims()
base = mdo.analyse(cfg_off, trims=trims)
trim02 = fa.trim_aircraft(hale, 80.0, 2000.0)
c = base.point("cruise")
rows = [["angle of attack (from zero lift, OAS wing)", c.alpha_deg, "deg"],
        ["C_L cruise", base.CL, "-"], ["L/D (aircraft)", base.lift_to_drag, "-"],
        ["endurance factor C_L^1.5/C_D", base.endurance_factor, "-"], ["cruise power", base.power / 1e3, "kW"],
        ["tip deflection (static, cruise)", c.tip_deflection, "m"],
        ["tip deflection / semispan", c.tip_deflection / (cfg_off.span0 / 2), "-"],
        ["spar mass (5 cm wall)", base.spar_mass, "kg"], ["wing mass", base.wing_mass, "kg"],
        ["total mass", base.total_mass, "kg"], ["Pratt gust load factor", base.n_gust, "-"],
        ["L/(nW) - 1 after trim", c.lift_equals_weight, "-"],
        ["coupled residual norm (aero + structure)", c.coupled_residual, "-"],
        ["notebook 02 model: alpha / elevator", f"{np.degrees(trim02.alpha):.3f} / {np.degrees(trim02.elevator):.4f}",
         "deg"], ["notebook 02 model: tip deflection", trim02.tip_deflection, "m"],
        ["notebook 02 model: max |force residual| / weight", float(np.max(np.abs(trim02.residual))
                                                                   / (hale.mass * 9.80665)), "-"]]
out.table("baseline_trim", ["quantity", "value", "unit"], rows,
          caption="Aerostructural trim of the slide-65 baseline wing at 80 m/s, 2000 m (slide 73)")
out.result("mdo.baseline.tip_deflection", c.tip_deflection, "m", note="OpenAeroStruct, trimmed cruise")
out.result("mdo.baseline.trim_residual", abs(c.lift_equals_weight), "-", note="|L/W - 1| after the secant trim")
out.result("mdo.baseline.coupled_residual", c.coupled_residual, "-", note="norm of the coupled group's residuals")
out.result("mdo.baseline.endurance_factor", base.endurance_factor, "-", note="slide-65 wing, 5 cm uniform wall")

# %% [markdown]
# ## 4. The optimisation (slide 66), load alleviation OFF and ON
#
# Both runs start from the baseline wing. Convergence: SLSQP's objective and the largest constraint violation over
# all model evaluations (line searches included); at the optimum, the first-order (KKT) residual
# |∇f + Σλᵢ∇gᵢ|/|∇f| with least-squares multipliers of the active constraints and bounds.

# %%
# every optimisation of the notebook: the independent ones as sweep cases (aselib.pipeline.sweep.map_cases, local
# processes), in two waves because the sweeps of r start from the OFF optima of the first wave
bounded_settings = {**settings, "span_max": source_span_max}
bounded_start = dataclasses.replace(mdo.baseline_design(cfg_off), span=source_span_max)  # slide-65 wing cut to it

# the controller in the loop (section 4c): notebook 04's laws and notebook 03's MPC designed on notebook 02's model
# of each optimum
dyn = load_parameters(mdo.DATA_FILE)
design04 = load_parameters(hd.DESIGN_FILE)
weights04 = hd.HaleDesignWeights.from_file()
n_syn, n_sim = int(design04.si("synthesis_model.n_modes")), int(design04.si("simulation_model.n_modes"))
V_cruise, h_cruise = cfg_off.speed, cfg_off.altitude
sigma_density = cfg_off.atmosphere.density / isa(0.0).density
gust_tas = cfg_off.gust_velocity / np.sqrt(sigma_density)
h_step = dyn.si("dynamics.maneuver_altitude_command")
factor_on = dyn.si("dynamics.stress_weight_factor_on")
maneuver_case = ("maneuver", V_cruise, dyn.si("dynamics.maneuver_duration"), dyn.si("dynamics.maneuver_step"))
loop_fly = dict(weights=weights04, n_synthesis_modes=n_syn, n_simulation_modes=n_sim, speed=V_cruise,
                altitude=h_cruise, cases=[maneuver_case], altitude_command=h_step, gust_amplitude=gust_tas,
                gust_length=1.0, gust_start=dyn.si("dynamics.gust_start_time"),   # no gust case in the loop
                stress_weight_factor=factor_on)
gla_design = gla.load_gla_design()                # notebook 03's MPC design (data/03_mpc_gla_design.yaml)
gla_gusts = {"pratt": md.GustSpec(gust_tas, length_chords=dyn.si("dynamics.gust_length_chords")),
             "notebook03": md.GustSpec(gla_design.gust_amplitude, duration=dyn.si("dynamics.gla_notebook03_duration"))}
loop_gust = dict(design=gla_design, gust=gla_gusts[gla_gust], controller=gla_controller)
loop_settings = {k: v for k, v in settings.items()
                 if k not in ("maneuver_alleviation_reduction", "load_alleviation_reduction")}
# both loops start at the assumed values (manoeuvre, gust): the runs of r assumed
r_first = (maneuver_reduction if maneuver_reduction >= 0 else load_alleviation_reduction, load_alleviation_reduction)


def run_case(case):
    """One case of a wave: an optimisation, or a controller-in-the-loop fixed point."""
    kind, args = case
    if kind == "optimise":
        return mdo.optimise_case(args, trims)
    return md.controller_in_the_loop(*args, gust=loop_gust, tol=loop_tol, max_iter=loop_max_iter, trims=trims)


# the free-planform loop starts from the baseline wing at r = 0.31 at both points: its first iterate is the
# assumed-r ON optimum (one optimisation less); likewise the span-bounded loop's first iterate is the span-bounded
# optimum at r = 0.31
wave1 = {"loop_free": ("loop", (loop_settings, None, loop_fly, r_first)),
         "off": ("optimise", (settings, None)),
         "bounded_off": ("optimise", (bounded_settings, bounded_start)),
         "fixed_off": ("optimise", ({**settings, "free_planform": False}, None)),
         "fixed_on": ("optimise", ({**settings, "load_alleviation_reduction": load_alleviation_reduction,
                                    "free_planform": False}, None))}
t0 = time.perf_counter()
first = dict(zip(wave1, map_cases(run_case, list(wave1.values()))))
t_wave1 = time.perf_counter() - t0
res_off = first["off"]
off = res_off.state
loop_free = first["loop_free"]

sweep_r = [r for r in reduction_sweep if r not in (0.0, load_alleviation_reduction)]
bounded_r = [x for x in span_bounded_sweep if x not in (0.0, load_alleviation_reduction)]
wave2 = ([("loop", ({**loop_settings, "span_max": source_span_max}, first["bounded_off"].state.design, loop_fly,
                    r_first))]
         + [("optimise", ({**settings, "load_alleviation_reduction": r}, off.design)) for r in sweep_r]
         + [("optimise", ({**bounded_settings, "load_alleviation_reduction": r}, first["bounded_off"].state.design))
            for r in bounded_r])
t0 = time.perf_counter()
second = map_cases(run_case, wave2)
t_wave2 = time.perf_counter() - t0
loop_bounded = second[0]
swept_results = dict(zip(sweep_r, second[1:1 + len(sweep_r)]))
bounded_results = {load_alleviation_reduction: loop_bounded.results[0],
                   **dict(zip(bounded_r, second[1 + len(sweep_r):]))}
on_assumed = loop_free.results[0].state         # r = load_alleviation_reduction assumed at both points
res_on = loop_free.final                        # the ON optimum: both reductions computed (section 4c)
on = res_on.state
print(f"optimisations: first wave {t_wave1:.1f} s, second wave {t_wave2:.1f} s (each with a controller loop)")

fig, axes = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
for res, label in ((res_off, "OFF"), (res_on, "ON (last iterate of the controller loop)")):
    h = res.history
    axes[0].plot(np.arange(1, h["power"].size + 1), h["power"] / 1e3, ".-", label=label)
    axes[1].semilogy(np.arange(1, h["power"].size + 1), np.maximum(h["max_violation"], 1e-12), ".-", label=label)
axes[0].set_ylabel("cruise power [kW]")
axes[0].legend()
axes[1].set_ylabel("max constraint violation")
axes[1].set_xlabel("model evaluation (SLSQP)")
axes[0].set_title("Optimiser convergence")
fig.tight_layout()
out.figure(fig, "convergence", power_off=res_off.history["power"], power_on=res_on.history["power"],
           violation_off=res_off.history["max_violation"], violation_on=res_on.history["max_violation"])
plt.show()

rows = []
for res, label in ((res_off, "OFF"), (res_on, "ON (controller loop, last iterate)")):
    rows.append([label, res.iterations, res.n_evaluations, res.message, res.max_violation, res.kkt_residual,
                 "; ".join(k.replace("wing_perf.", "") for k in res.active)])
out.table("optimizer", ["load alleviation", "SLSQP iterations", "evaluations", "message", "max violation (scaled)",
                        "KKT residual", "active constraints and bounds"], rows, digits=4,
          caption="Optimiser status at the optimum")
for res, tag in ((res_off, "off"), (res_on, "on")):
    st = res.state
    out.result(f"mdo.optimum.maneuver_tip_deflection_ratio.{tag}",
               st.point("maneuver").tip_deflection / (st.design.span / 2), "-",
               note="tip deflection / semispan at the limit manoeuvre (linear beam in OpenAeroStruct)")
    out.result(f"mdo.optimizer.kkt_residual.{tag}", res.kkt_residual, "-",
               note="|grad f + J_active^T lambda| / |grad f| (scaled variables)")
    out.result(f"mdo.optimizer.max_violation.{tag}", res.max_violation, "-", note="largest scaled violation")

# %% [markdown]
# ## 4c. The controllers synthesised in the loop
#
# Slide 66 synthesises the controller inside the MDA for every candidate wing (step 5). Here the two alternate
# (`aselib.aircraft.hale.mdo_flight.controller_in_the_loop`), because one synthesis and simulation per design
# variable per SLSQP iteration (finite differences through the synthesis) would multiply the optimisation's cost
# about fifteen-fold: (1) the wing is optimised with the manoeuvre and gust loads above 1 g reduced by r_k (one r
# per point); (2) on that optimum notebook 02's flexible model of the wing is built and
#
# * *manoeuvre*: notebook 04's two laws are synthesised on it (OFF: H2 tracking; ON: mixed H2/Hg with the stress
#   weight of section 6b), the manoeuvre is flown with each, and R_m(r_k) = 1 − max(σ_ON − σ_trim)/max(σ_OFF −
#   σ_trim) is the fraction of the stress increment the ON law removes (in the linear closed loop independent of the
#   command's size);
# * *gust*: notebook 03's MPC is designed on it (`mdo_flight.gust_load_reduction`: 03's 39-state plant with Jones
#   lags and the gust delay, 03's reduced 13-state quasi-steady prediction model, weights, horizons 30/10, LQR
#   terminal weight, ±10° surface and 60°/s rate limits) and the plant flies the design gust with the controls held
#   and with the MPC; R_g(r_k) = 1 − max|Δσ_root|_MPC / max|Δσ_root|_held is slide 44's stress-level reduction (the
#   root stress of one spar is proportional to its root bending moment). The gust is the optimisation's own
#   (`gla_gust`): Pratt's 1-cos of 25 mean chords (about 1 s here) at 50 ft/s EAS, 16.8 m/s true — 3.4 times
#   notebook 03's 5 m/s, so the MPC's surfaces run into their limits and its reduction is lower than in 03's
#   gusts (both are reported below);
#
# (3) r_{k+1} = R(r_k), then secant steps on R(r) − r = 0 per point, until |R − r| ≤ `loop_tol` at both. Both
# loops start at the assumed r = 0.31 at both points, so their first iterates are the assumed-r optima (free planform
# from the slide-65 wing, span-bounded from its OFF optimum).

# %%
rows = []
for label, lp in (("free planform", loop_free), (f"span <= {source_span_max:g} m", loop_bounded)):
    for k, res in enumerate(lp.results):
        st = res.state
        rm, Rm, rg, Rg = (lp.reductions["maneuver"][k], lp.computed["maneuver"][k], lp.reductions["gust"][k],
                          lp.computed["gust"][k])
        ga = lp.gust[k]
        rows.append([label, k, rm, Rm, rg, Rg, ga.peak_open / 1e6, ga.peak_closed / 1e6,
                     float(np.degrees(ga.peak_surfaces.max())), st.S_planform, st.aspect_ratio, st.wing_mass,
                     st.spar_mass, st.power / 1e3, res.iterations])
out.table("controller_loop", ["case", "iteration", "r used (manoeuvre)", "R computed (manoeuvre)", "r used (gust)",
                              "R computed (gust)", "gust root stress peak, held [MPa]", "with MPC [MPa]",
                              "MPC peak surface [deg]", "S_ref [m^2]", "AR", "wing mass [kg]", "spar mass [kg]",
                              "power [kW]", "SLSQP iterations"], rows, digits=5,
          caption="Controllers in the loop: the manoeuvre reduction of notebook 04's ON law and the gust reduction "
                  "of notebook 03's MPC on each optimum (root stress: increments over trim)")
other_gust = "notebook03" if gla_gust == "pratt" else "pratt"
gust_txt = {"pratt": f"the optimisation's design gust (Pratt's 1-cos of 25 mean chords, {gust_tas:.1f} m/s true)",
            "notebook03": f"notebook 03's gust ({gla_design.gust_amplitude:g} m/s lasting "
                          f"{gla_gusts['notebook03'].duration:g} s)"}
other = {}
for tag, lp in (("free", loop_free), ("span_bounded", loop_bounded)):
    status_txt = "converged" if lp.converged else f"NOT converged in {lp.iterations} iterations"
    for ch, what in (("maneuver", "synthesis of notebook 04's ON law"), ("gust", f"notebook 03's MPC ({gla_controller}) "
                                                                               f"in {gust_txt[gla_gust]}")):
        r_fin, R_fin = float(lp.reductions[ch][-1]), float(lp.computed[ch][-1])
        out.result(f"mdo.controller_loop.{ch}_reduction.{tag}", R_fin, "-",
                   note=f"computed by {what} on the last optimum ({status_txt}, |R - r| = {abs(R_fin - r_fin):.2g}, "
                        f"tol {loop_tol:g}); the assumed value was {load_alleviation_reduction:g} (notebook 03's "
                        "MPC reduction in its 5 m/s, 1-s gust on notebook 02's aircraft)")
    out.result(f"mdo.controller_loop.fixed_point_residual.{tag}", lp.residual(), "-",
               note=f"max over the two points of |R(r) - r| at the last of {lp.iterations} outer iterations")
    ga = lp.gust[-1]
    out.result(f"mdo.controller_loop.gust_mpc_peak_surface.{tag}", float(np.degrees(ga.peak_surfaces.max())), "deg",
               note=f"largest |elevator| or |aileron| of the MPC in the design gust (limit "
                    f"{np.degrees(gla_design.u_max.max()):g} deg)")
    # the same MPC on the same converged wing in the other gust: the reduction depends on the gust's size because
    # the surfaces saturate
    other[tag] = md.gust_load_reduction(lp.final.state, mdo.MDOConfig.from_file(**loop_settings), gla_design,
                                        gla_gusts[other_gust], controller=gla_controller)
    out.result(f"mdo.controller_loop.gust_reduction_{other_gust}_gust.{tag}", other[tag].reduction, "-",
               note=f"the loop's converged wing, the MPC in {gust_txt[other_gust]} instead (peak surface "
                    f"{np.degrees(other[tag].peak_surfaces.max()):.1f} deg): not fed back")
out.claim("mdo.claim.mpc_gust_alleviation_in_mdo",
          observed=bool(all(lp.computed["gust"][-1] > 0 for lp in (loop_free, loop_bounded))),
          note="notebook 03's MPC designed on notebook 02's model of each converged optimum lowers the peak root "
               f"stress in {gust_txt[gla_gust]} by {100 * loop_free.computed['gust'][-1]:.1f} % (free planform) and "
               f"{100 * loop_bounded.computed['gust'][-1]:.1f} % (span bounded), within its surface limits, and "
               "the reduction is fed back into the optimisation")
fig, axes = plt.subplots(1, 2, figsize=(8, 3.8))
grid = np.linspace(0, 1, 2)
arrays = {}
for ax, ch, title in ((axes[0], "maneuver", "manoeuvre (notebook 04's ON law)"),
                      (axes[1], "gust", f"gust (notebook 03's MPC)")):
    ax.plot(grid, grid, "k:", lw=1, label="R(r) = r")
    for lp, label, m, tag, offset in ((loop_free, "free planform", "o-", "free", (4, -11)),
                                      (loop_bounded, f"span <= {source_span_max:g} m", "s-", "bounded", (-10, 5))):
        ax.plot(lp.reductions[ch], lp.computed[ch], m, label=label)
        for k in sorted({0, lp.iterations - 1}):     # first and last iterate (the others lie between them)
            ax.annotate(str(k), (lp.reductions[ch][k], lp.computed[ch][k]), textcoords="offset points",
                        xytext=(offset[0] + 6 * k, offset[1]), fontsize=7)
        arrays[f"r_{ch}_{tag}"], arrays[f"R_{ch}_{tag}"] = lp.reductions[ch], lp.computed[ch]
    ax.set_xlabel("load reduction r used by the optimisation")
    ax.set_title(title, fontsize=9)
axes[0].set_ylabel("reduction R(r) delivered")
axes[0].legend(fontsize=8)
fig.suptitle("Controllers in the loop: iterates towards R(r) = r at each point", fontsize=10)
fig.tight_layout()
out.figure(fig, "controller_loop", **arrays)
plt.show()


def loop_r_text(lp):
    """The converged reductions of a controller loop, as the notes quote them."""
    return f"manoeuvre r = {lp.computed['maneuver'][-1]:.3f}, gust r = {lp.computed['gust'][-1]:.3f}, both computed"

# %% [markdown]
# ## 4d. The optima's spars with geometric nonlinearity (co-rotational beam)
#
# OpenAeroStruct's beam is linear, and the optima deflect about a third of the semispan at the limit manoeuvre.
# The check (`aselib.aircraft.hale.mdo.corotational_check`): the converged manoeuvre loads of each trimmed optimum
# (vertical forces and bending moments at the spar nodes: aerodynamic loads plus structural weight) applied to a
# planar co-rotational cantilever with the same nodes and tube sections (section 2's element), solved by Newton in
# load steps. Its linearised solution must reproduce OpenAeroStruct's deflection (two implementations of the same
# linear beam, torsion left out); the co-rotational solution then gives the effect of geometric nonlinearity with
# the loads held as they are (dead loads: neither the aerodynamic redistribution on the deformed wing nor the
# tilting of the lift with it, which the source's coupled MDA would include).

# %%
cfg_loop_on = mdo.MDOConfig.from_file(**loop_settings,
                                      maneuver_alleviation_reduction=float(loop_free.reductions["maneuver"][-1]),
                                      load_alleviation_reduction=float(loop_free.reductions["gust"][-1]))
checks = dict(zip(("off", "on"), map_cases(lambda c: mdo.corotational_check(*c),
                                           [(cfg_off, off.design), (cfg_loop_on, on.design)])))
rows = []
for tag, ch in checks.items():
    semi = ch.y[-1]
    rows.append([tag.upper(), ch.deflection_oas[-1] / semi, ch.deflection_linear[-1] / semi,
                 ch.deflection_nonlinear[-1] / semi, ch.inboard_shift[-1] / semi, 100 * ch.tip_change,
                 np.max(np.abs(ch.stress_linear)) / 1e6, np.max(np.abs(ch.stress_nonlinear)) / 1e6,
                 100 * ch.peak_stress_change, ch.newton_iterations])
    out.result(f"mdo.corotational_check.linear_tip_vs_oas.{tag}",
               abs(ch.deflection_linear[-1] / ch.deflection_oas[-1] - 1), "-",
               note="planar linear beam (the co-rotational element linearised) vs OpenAeroStruct's 6-DOF linear "
                    "beam under the same loads: two implementations of one linear model (torsion left out)")
    out.result(f"mdo.corotational_check.tip_deflection_change_pct.{tag}", 100 * ch.tip_change, "%",
               note="co-rotational (geometrically nonlinear) vs linear tip deflection, manoeuvre loads held "
                    "(dead loads)")
    out.result(f"mdo.corotational_check.peak_bending_stress_change_pct.{tag}", 100 * ch.peak_stress_change, "%",
               note="largest spanwise bending stress E r (theta_2 - theta_1)/L, co-rotational vs linear, dead "
                    "manoeuvre loads: the stress constraint of the linear optimisation errs by this much")
out.table("corotational_check", ["optimum", "tip w / semispan, OAS", "linear planar", "co-rotational",
                                 "inboard tip shift / semispan", "tip change [%]", "peak bending stress, linear [MPa]",
                                 "co-rotational [MPa]", "stress change [%]", "max Newton its"], rows, digits=4,
          caption="The optima's limit-manoeuvre loads on the co-rotational beam (dead loads)")
fig, ax = plt.subplots(figsize=(7, 3.8))
arrays = {}
for (tag, ch), color in zip(checks.items(), ("C1", "C0")):
    semi = ch.y[-1]
    ax.plot(ch.y / semi, ch.deflection_linear / semi, "--", color=color, label=f"{tag.upper()}: linear")
    ax.plot((ch.y - ch.inboard_shift) / semi, ch.deflection_nonlinear / semi, "-o", ms=3, color=color,
            label=f"{tag.upper()}: co-rotational")
    arrays.update({f"y_{tag}": ch.y, f"w_linear_{tag}": ch.deflection_linear, f"w_corot_{tag}": ch.deflection_nonlinear,
                   f"shift_{tag}": ch.inboard_shift})
ax.set_aspect("equal")
ax.set_xlabel("y / (b/2)")
ax.set_ylabel("w / (b/2)")
ax.set_title("Limit-manoeuvre deflection of the optima: linear vs co-rotational")
ax.legend(fontsize=8)
out.figure(fig, "corotational_optima", **arrays)
plt.show()

# %% [markdown]
# **The structural effect alone.** With the planform frozen at the slide-65 wing (only twist and spar thickness
# free), the controller's load reduction goes entirely into the spar: this isolates the structural saving that the
# full optimum trades for span.

# %%
f_off, f_on = first["fixed_off"].state, first["fixed_on"].state      # computed in the first wave above
rows = [[label, st.spar_mass, st.wing_mass, st.lift_to_drag, st.endurance_factor, st.power / 1e3]
        for label, st in (("OFF", f_off), ("ON", f_on))]
rows.append(["ON vs OFF [%]", 100 * (f_on.spar_mass / f_off.spar_mass - 1), 100 * (f_on.wing_mass / f_off.wing_mass - 1),
             100 * (f_on.lift_to_drag / f_off.lift_to_drag - 1),
             100 * (f_on.endurance_factor / f_off.endurance_factor - 1), 100 * (f_on.power / f_off.power - 1)])
out.table("fixed_planform", ["load alleviation", "spar mass [kg]", "wing mass [kg]", "L/D", "endurance factor",
                             "power [kW]"], rows, digits=5,
          caption="Slide-65 planform fixed (S = 196 m^2, AR 17.5): twist and spar thickness optimised")
out.result("mdo.fixed_planform.spar_mass_reduction_pct", 100 * (1 - f_on.spar_mass / f_off.spar_mass), "%",
           note=f"r = {load_alleviation_reduction:g}, planform of slide 65")
out.result("mdo.fixed_planform.wing_mass_reduction_pct", 100 * (1 - f_on.wing_mass / f_off.wing_mass), "%",
           note="spar + 15 kg/m^2 non-structural")

# %% [markdown]
# ## 4b. The headline case: the span bounded by the source's
#
# The free-planform optimum stretches the wing to aspect ratio 18-20, while the source's optima keep AR ≈ 14 and
# spans sqrt(AR S) of 55.35 m (OFF) and 51.83 m (ON) (slide 74). With the span bounded above by the source's OFF
# span, the controller's load reduction cannot be spent on span and goes into the structure: this is the case whose
# wing-mass saving is set against the source's 41.5 % (`mdo.wing_mass.reduction_pct`); the free planform's saving
# is kept as `mdo.free_planform.wing_mass_reduction_pct`.

# %%
# computed above: OFF from the slide-65 wing cut to the bound (its 58.6 m span is above it), the others from the
# bounded OFF optimum
bounded = {0.0: first["bounded_off"].state, **{r: res.state for r, res in bounded_results.items()}}
rb = np.array(sorted(bounded))
b_off = bounded[0.0]
b_loop = loop_bounded.final.state
rows = [[r, st.design.span, st.S_planform, st.aspect_ratio, st.spar_mass, st.wing_mass, st.lift_to_drag,
         st.endurance_factor, st.power / 1e3, 100 * (1 - st.wing_mass / b_off.wing_mass),
         100 * (1 - st.spar_mass / b_off.spar_mass)] for r, st in ((r, bounded[r]) for r in rb)]
rows.append([f"loop: {loop_bounded.computed['maneuver'][-1]:.3f} (manoeuvre), "
             f"{loop_bounded.computed['gust'][-1]:.3f} (gust)",
             b_loop.design.span, b_loop.S_planform, b_loop.aspect_ratio, b_loop.spar_mass, b_loop.wing_mass,
             b_loop.lift_to_drag, b_loop.endurance_factor, b_loop.power / 1e3,
             100 * (1 - b_loop.wing_mass / b_off.wing_mass), 100 * (1 - b_loop.spar_mass / b_off.spar_mass)])
rows.append(["source OFF -> ON", "55.35 -> 51.83", "219.18 -> 191.47", "13.98 -> 14.03", "", "13378 -> 7817",
             "34.29 -> 34.37", "31.90 -> 38.83", "", 41.5, ""])
out.table("span_bounded", ["r", "span [m]", "S_ref [m^2]", "AR", "spar mass [kg]", "wing mass [kg]", "L/D",
                           "endurance factor", "power [kW]", "wing mass saving vs OFF [%]", "spar mass saving [%]"],
          rows, digits=5, caption=f"Optima with the span bounded by the source's OFF span ({source_span_max:g} m)")
for r in rb[1:]:
    st = bounded[r]
    tag = f"r_{r:g}".replace(".", "p")
    out.result(f"mdo.span_bounded.wing_mass_reduction_pct.{tag}", 100 * (1 - st.wing_mass / b_off.wing_mass), "%",
               note=f"span <= {source_span_max:g} m, r = {r:g}; wing = spar + 15 kg/m^2")
    out.result(f"mdo.span_bounded.spar_mass_reduction_pct.{tag}", 100 * (1 - st.spar_mass / b_off.spar_mass), "%",
               note=f"span <= {source_span_max:g} m, r = {r:g}")
out.result("mdo.span_bounded.wing_mass_reduction_pct.controller_loop", 100 * (1 - b_loop.wing_mass / b_off.wing_mass),
           "%", note=f"span <= {source_span_max:g} m, controllers in the loop ({loop_r_text(loop_bounded)})")
out.result("mdo.span_bounded.spar_mass_reduction_pct.controller_loop", 100 * (1 - b_loop.spar_mass / b_off.spar_mass),
           "%", note=f"span <= {source_span_max:g} m, controller in the loop")
for st, tag in ((bounded[0.0], "off"), (b_loop, "on")):
    out.result(f"mdo.span_bounded.span.{tag}", st.design.span, "m", note=f"bound {source_span_max:g} m")
    out.result(f"mdo.span_bounded.aspect_ratio.{tag}", st.aspect_ratio, "-", note="source: 13.98 OFF, 14.03 ON")

# %% [markdown]
# ## 5. The results table of slide 74
#
# Statuses: the stand-in differs from the source in its aerodynamics (steady VLM + viscous strip drag vs an unsteady
# panel code), its structure (a tube filling the section vs the source's unpublished spar), its objective (cruise
# power; the source's "Endurance" is undefined), the masses (assumed) and the way the controller enters (reduced
# loads vs synthesis in the loop). q_elastic and q_rigid are not defined in the talk (possibly the weights of the
# mixed-norm controller synthesis of slide 66, step 5): not reproducible here.

# %%
common = ("stand-in: OpenAeroStruct VLM + tube spar, cruise-power objective, assumed non-wing mass and drag area; "
          "{ctrl}")
controller_text = {"off": "no load alleviation",
                   "on": f"controllers in the loop: {loop_r_text(loop_free)} (notebook 04's ON law, notebook 03's "
                         "MPC, each designed on the optimum)"}
rows = [["S_ref [m^2]", 219.18, off.S_planform, 191.47, on.S_planform],
        ["AR", 13.98, off.aspect_ratio, 14.03, on.aspect_ratio],
        ["L/D", 34.29, off.lift_to_drag, 34.37, on.lift_to_drag],
        ["q_elastic (rho of the stress channel)", 1499.95, 0.0, 1499.88, weights04.rho_stress * factor_on],
        ["q_rigid (rho of the tracking channel)", 90.63, weights04.rho_tracking, 75.71, weights04.rho_tracking],
        ["wing mass [kg]", 13378, off.wing_mass, 7817, on.wing_mass],
        ["endurance factor", 31.90, off.endurance_factor, 38.83, on.endurance_factor],
        ["cruise C_L", None, off.CL, None, on.CL], ["spar mass [kg]", None, off.spar_mass, None, on.spar_mass],
        ["cruise power [kW]", None, off.power / 1e3, None, on.power / 1e3],
        ["span [m]", 55.35, off.design.span, 51.83, on.design.span]]
out.table("slide74", ["quantity", "source OFF", "ours OFF", "source ON", "ours ON"], rows, digits=5,
          caption="Optimisation results with and without load alleviation (slide 74; source spans from sqrt(AR S))")

for tag, st in (("off", off), ("on", on)):
    note = common.format(ctrl=controller_text[tag])
    for rid, value in ((f"mdo.s_ref.{tag}", st.S_planform), (f"mdo.aspect_ratio.{tag}", st.aspect_ratio),
                       (f"mdo.lift_to_drag.{tag}", st.lift_to_drag), (f"mdo.wing_mass.{tag}", st.wing_mass),
                       (f"mdo.endurance_factor.{tag}", st.endurance_factor)):
        sv = paper[rid]
        within = sv.admits(value, sv.tolerance)
        extra = {"mdo.aspect_ratio": " The power objective trades the controller's structural saving for span "
                 "(induced drag), so AR rises above the source's ~14.",
                 "mdo.wing_mass": " Wing = tube spar + 15 kg/m^2; the source's structure is not published.",
                 "mdo.endurance_factor": " EF = C_L^1.5/C_D of the aircraft at cruise (our definition)."}
        key = rid.rsplit(".", 1)[0]
        if within:
            out.result(rid, value, sv.unit, note=note + ". Within tolerance, calibrated: the non-wing mass comes "
                       "from notebook 02's design mass, chosen to give the C_L = 0.866 implied by this column (our "
                       f"optimum flies at C_L = {st.CL:.3f}), and the models differ (agreement in magnitude)."
                       + extra.get(key, ""))
        else:
            out.result(rid, value, sv.unit, status="differs", note=note + "." + extra.get(key, ""))
    # slide 66's XDSM passes rho_rigid and rho_elastic to the synthesis (step 5): the weights of the rigid-body
    # (tracking) and flexible (stress) channels of the mixed-norm objective of slides 53-54
    q_values = {"q_rigid": weights04.rho_tracking,
                "q_elastic": 0.0 if tag == "off" else weights04.rho_stress * factor_on}
    q_why = {"q_rigid": "rho of the H2 tracking channel (notebook 04's rho_t)" + (
                 "; the OFF law is the H2 optimum of the tracking channel alone, which any rho_t gives" if tag == "off"
                 else ""),
             "q_elastic": ("no stress channel in the OFF law (H2 tracking only)" if tag == "off" else
                           f"rho of the Hg stress channel: notebook 04's rho_s x {factor_on:g} (section 6b)")}
    for q, value in q_values.items():
        out.result(f"mdo.{q}.{tag}", value, "-", status="differs",
                   note=f"{q_why[q]}. Read as slide 66's rho_rigid / rho_elastic (the talk defines neither row); "
                        "ours are set weights, not optimiser outputs, and their size depends on each channel's "
                        "normalisation (slide-52 weights, not printed in the talk), so the values are not comparable")

# The slide's claims on the direction of each change with load alleviation ON (evaluated on the rows above, so they
# inherit the design-mass calibration).
for claim_id in ("mdo.claim.s_ref_smaller_on", "mdo.claim.aspect_ratio_higher_on", "mdo.claim.lift_to_drag_higher_on",
                 "mdo.claim.wing_mass_lighter_on", "mdo.claim.endurance_higher_on"):
    out.claim(claim_id)
out.claim("mdo.claim.q_rigid_lower_on", status="not-reproducible",
          note="q_rigid is not defined in the talk; read as slide 66's rho_rigid it is an optimiser output there, "
               "while ours is a set synthesis weight (equal OFF and ON, mdo.q_rigid.*), so the claim cannot be tested")

for rid in ("mdo.flying_wing.power_reduction_pct", "mdo.flying_wing.structural_weight_reduction_pct"):
    out.result(rid, None, "%", status="not-reproducible",
               note="slide 77's flying-wing design case is not described anywhere in the talk (no geometry or data)")

# %% [markdown]
# ## 6. Thickness and twist distributions (slide 75) and stress envelopes (slide 76)
#
# First the static envelopes of the optimisation itself: the stresses at the Pratt gust and limit manoeuvre load
# factors (alleviated ON). Both optima are sized to be fully stressed at their own load (the manoeuvre constraint
# is active), so the two envelopes nearly coincide: the controller's effect shows in the load factor of each curve,
# and the ON wing spends it on a longer span rather than a thinner spar. Slide 76's own envelopes come from
# simulated responses: they follow in section 6b.

# %%
fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
for st, label, style in ((on, "Load alleviation: ON", "-"), (off, "Load alleviation: OFF", "--")):
    edges = st.y_nodes / (st.design.span / 2)                  # beam nodes: the walls are constant per element
    axes[0].stairs(st.thickness, edges, linestyle=style, lw=1.5, label=label)
    axes[1].plot(edges, st.twist, style, label=label)
for st, label, style in ((f_on, "ON, slide-65 planform fixed", "-"), (f_off, "OFF, slide-65 planform fixed", "--")):
    edges = st.y_nodes / (st.design.span / 2)
    axes[0].stairs(st.thickness, edges, linestyle=style, lw=1.0, color="C2" if "ON" in label else "C3",
                   label=label)
    axes[1].plot(edges, st.twist, style, lw=1.0, color="C2" if "ON" in label else "C3", label=label)
axes[0].set_ylabel("t_spar [m]")
axes[0].legend(fontsize=8)
axes[1].set_ylabel("twist [deg]")
axes[1].set_xlabel("span position y / (b/2)")
axes[0].set_title("Thickness and twist distributions (slide 75)")
fig.tight_layout()
out.figure(fig, "thickness_twist", y_off=off.y_nodes, t_off=off.thickness, y_on=on.y_nodes, t_on=on.thickness,
           twist_off=off.twist, twist_on=on.twist, y_fixed=f_off.y_nodes, t_fixed_off=f_off.thickness,
           t_fixed_on=f_on.thickness, twist_fixed_off=f_off.twist, twist_fixed_on=f_on.twist)
plt.show()

fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
arrays = {}
for ax, point, title in ((axes[0], "gust", "Gust"), (axes[1], "maneuver", "Maneuver")):
    for st, label, style in ((on, "ON", "-"), (off, "OFF", "--")):
        p = st.point(point)
        eta = st.y_elements / (st.design.span / 2)
        ax.plot(eta, p.vonmises[::-1] / 1e8, style + "o", ms=3, label=f"{label}, n = {p.load_factor:.2f}")
        arrays[f"{point}_{label.lower()}_eta"], arrays[f"{point}_{label.lower()}_sigma"] = eta, p.vonmises[::-1]
    ax.axhline(off.sigma_allow / 1e8, color="k", lw=0.8, ls=":", label="allowable sigma_ult / 1.5")
    ax.set_ylabel(f"{title} sigma_max [1e8 Pa]")
    ax.legend(fontsize=8)
axes[1].set_xlabel("span position y / (b/2)")
axes[0].set_title("Stress envelopes at the gust and manoeuvre points (slide 76)")
fig.tight_layout()
out.figure(fig, "stress_envelopes", **arrays)
plt.show()

# %%
both = np.r_[off.thickness, on.thickness]
tw = np.r_[off.twist, on.twist]
axis_note = ("figure axis limit of the source vs the extreme of our plotted distributions (OFF and ON; for the "
             "stresses the static envelopes of section 6, the simulated ones of section 6b being mdo.dynamic.*)")
for rid, value in (("mdo.spar_thickness.axis_min", both.min()), ("mdo.spar_thickness.axis_max", both.max()),
                   ("mdo.twist.axis_min", tw.min()), ("mdo.twist.axis_max", tw.max()),
                   ("mdo.gust_stress_max.axis_max", max(off.point("gust").vonmises.max(),
                                                         on.point("gust").vonmises.max())),
                   ("mdo.maneuver_stress_max.axis_max", max(off.point("maneuver").vonmises.max(),
                                                             on.point("maneuver").vonmises.max()))):
    sv = paper[rid]
    if sv.admits(value):
        out.result(rid, value, sv.unit, note=axis_note + "; within the slide's axis (a bound)")
    else:
        reason = {"mdo.spar_thickness.axis_min": "our outboard wall sits at the 3 mm minimum gauge (a bound)",
                  "mdo.maneuver_stress_max.axis_max": "our stress constraint is active at sigma_ult/1.5 = 381 MPa; "
                  "the source's allowable is not printed (its axis stops at 300 MPa)",
                  "mdo.gust_stress_max.axis_max": "our gust envelope reaches the allowable sigma_ult/1.5 = 381 MPa "
                  "near the root; the source's curve stays under its 300 MPa axis"}.get(rid, "twist is set by "
                  "the induced-drag / root-bending trade of our model")
        out.result(rid, value, sv.unit, status="differs", note=axis_note + "; " + reason)

# %% [markdown]
# ## 6b. Time histories of slide 76: each optimum flown in a manoeuvre and a gust
#
# A dynamic model of each optimised wing: notebook 02's flexible aircraft rebuilt with the optimum's span, area,
# wing mass, spar wall and twist (`aselib.aircraft.hale.mdo_flight.design_aircraft`; the spar tube takes the optimisation's
# radius). Each is flown at 80 m/s by notebook 04's state-feedback controllers, designed on its own model:
# **OFF** is the H2 tracking controller (no stress term: no load alleviation), **ON** the mixed H2/Hg controller
# (tracking plus the energy-to-peak norm of the root stress), with the stress weight rho_s raised above notebook
# 04's (data file `dynamics.stress_weight_factor_on`: the sweep below shows why). The manoeuvre is notebook 04's
# 100 m altitude step; the gust a 1-cos of Pratt's shape, 25 mean chords long, at the optimisation's 50 ft/s EAS.
# The envelopes are the spanwise maxima over time of the bending stress |sigma_trim + dsigma| at the spar's outer
# fibre (notebook 04's convention; the optimisation's constraint is OpenAeroStruct's von Mises stress, which also
# counts the torsional shear, so the two measures are not identical).
#
# The ON wing is the controller loop's (section 4c): its manoeuvre reduction was computed with these same laws
# (the same stress weight), so the manoeuvre here is a consistency check; its gust reduction comes from notebook
# 03's MPC in the loop (section 4c), and the gust below shows that 04's laws could not deliver one. The stress
# weight factor was chosen (2026-12-18) on the assumed-r ON optimum, before the loop, and is kept as an input.

# %%
def fly(state, rho_factor):
    """The OFF and ON laws designed on one optimum, the manoeuvre and the gust flown (aselib.aircraft.hale.mdo_flight)."""
    mean_chord = state.S_planform / state.design.span
    cases = [("maneuver", V_cruise, dyn.si("dynamics.maneuver_duration"), dyn.si("dynamics.maneuver_step")),
             ("gust", V_cruise, dyn.si("dynamics.gust_duration"), dyn.si("dynamics.gust_step"))]
    return md.fly_design(state, cfg_off, weights04, n_synthesis_modes=n_syn, n_simulation_modes=n_sim,
                         speed=V_cruise, altitude=h_cruise, cases=cases, altitude_command=h_step,
                         gust_amplitude=gust_tas, gust_length=dyn.si("dynamics.gust_length_chords") * mean_chord,
                         gust_start=dyn.si("dynamics.gust_start_time"), stress_weight_factor=rho_factor)


def peak(flight, kind, name):
    return float(flight.responses[(kind, V_cruise, name)]["max_stress"].max())


def peak_elevator_deg(flight, kind, name):
    return float(np.degrees(np.abs(flight.responses[(kind, V_cruise, name)]["elevator"]).max()))


OFF_LAW, ON_LAW, FIXED = md.LOAD_ALLEVIATION_OFF, md.LOAD_ALLEVIATION_ON, md.CONTROLS_FIXED
rows = []
sweep = {f: fly(on, f) for f in rho_stress_factors}
for f, fl in sweep.items():
    climb = fl.responses[("maneuver", V_cruise, ON_LAW)]["altitude"][-1]
    rows.append([f, peak(fl, "maneuver", ON_LAW) / 1e6, peak(fl, "maneuver", OFF_LAW) / 1e6,
                 peak(fl, "gust", ON_LAW) / 1e6, climb])
out.table("on_controller_stress_weight", ["rho_s / rho_s(04)", "manoeuvre peak, ON law (MPa)",
                                          "manoeuvre peak, OFF law (MPa)", "gust peak, ON law (MPa)",
                                          "climb reached in the window (m)"], rows, digits=4,
          caption=f"The ON wing flown by the mixed controller for several stress weights (allowable "
                  f"{on.sigma_allow / 1e6:.0f} MPa)")
flights = {"OFF": fly(off, factor_on), "ON": sweep[factor_on] if factor_on in sweep else fly(on, factor_on)}
for label, fl in flights.items():
    worst = max(float(np.max(p.real)) for p in fl.poles.values())
    print(f"{label} wing: slowest closed-loop pole {worst:.2e} 1/s; wing mass (dynamic model) "
          f"{fl.aircraft.wing_mass:.0f} kg")
print(f"{time.perf_counter() - t_start:.1f} s so far")

# %% [markdown]
# The figure in slide 76's layout. Manoeuvre: each wing with its own controller (OFF wing, OFF law; ON wing, ON
# law). Gust: each wing with its controls held at trim, because both of notebook 04's state-feedback laws answer
# this gust with elevator deflections of tens to hundreds of degrees (table below): they are tracking laws, tuned
# on a 5 m/s gust at most, and without actuator limits their linear closed loops are meaningless here. The
# envelopes are drawn at the stations where the dynamic model defines the stress, the inboard end of each of its
# elements. Its wall is OpenAeroStruct's interpolated linearly between OpenAeroStruct's element centres (where
# OpenAeroStruct samples its thickness B-spline): with the wall held constant per OpenAeroStruct element, as
# before, the finer elements of notebook 02's beam met a step in wall every 2-3 elements, and the envelope
# zig-zagged with a stress jump at each step.

# %%
fig, axes = plt.subplots(2, 2, figsize=(9, 6.4))
arrays = {}
for label, law, style in (("OFF", OFF_LAW, "--"), ("ON", ON_LAW, "-")):
    fl = flights[label]
    st = off if label == "OFF" else on
    m, g = fl.responses[("maneuver", V_cruise, law)], fl.responses[("gust", V_cruise, FIXED)]
    eta = fl.span.y / (st.design.span / 2)
    axes[0, 0].plot(m["t"], 1 + m["load_factor"], style, label=f"Load alleviation: {label}")
    axes[1, 0].plot(m["t"], h_cruise + m["altitude"], style)
    axes[0, 1].plot(eta, g["max_stress"], linestyle=style, marker=".", label=f"{label} wing, controls fixed")
    axes[1, 1].plot(eta, m["max_stress"], linestyle=style, marker=".")
    tag = label.lower()
    arrays.update({"t_maneuver": m["t"], f"load_factor_{tag}": 1 + m["load_factor"],
                   f"altitude_{tag}": h_cruise + m["altitude"], f"eta_{tag}": eta,
                   f"gust_max_stress_{tag}": g["max_stress"], f"maneuver_max_stress_{tag}": m["max_stress"]})
for ax in (axes[0, 1], axes[1, 1]):
    ax.axhline(on.sigma_allow, color="k", lw=0.8, ls=":", label="allowable sigma_ult / 1.5")
    ax.set_xlabel("span position y / (b/2)")
axes[0, 0].set_ylabel("Load factor (g)")
axes[1, 0].set_ylabel("Altitude (m)")
axes[1, 0].set_xlabel("time (s)")
axes[0, 1].set_ylabel("Gust sigma_max (Pa)")
axes[1, 1].set_ylabel("Maneuver sigma_max (Pa)")
axes[0, 0].legend(fontsize=8)
axes[0, 1].legend(fontsize=8)
fig.suptitle(f"Slide 76 layout: {h_step:g} m climb; {gust_tas:.1f} m/s (TAS) 1-cos gust of 25 mean chords; "
             f"{V_cruise:g} m/s")
fig.tight_layout()
out.figure(fig, "slide76_time_histories", **arrays)
plt.show()

rows = []
for label, fl in flights.items():
    st = off if label == "OFF" else on
    for law in (OFF_LAW, ON_LAW, FIXED):
        m, g = fl.responses[("maneuver", V_cruise, law)], fl.responses[("gust", V_cruise, law)]
        flies = law != FIXED          # with the controls fixed there is no manoeuvre
        rows.append([f"{label} wing", law,
                     float(1 + m["load_factor"].max()) if flies else "", float(m["altitude"][-1]) if flies else "",
                     peak(fl, "maneuver", law) / 1e6 if flies else "", float(1 + g["load_factor"].max()),
                     peak(fl, "gust", law) / 1e6, peak_elevator_deg(fl, "gust", law)])
    rows.append([f"{label} wing", "Pratt (static, the optimisation's gust point)", "", "", "", st.n_gust,
                 st.point("gust").vonmises.max() / 1e6, ""])
out.table("dynamic_peaks", ["design", "controller", "manoeuvre n max (g)", "climb reached (m)",
                            "manoeuvre peak stress (MPa)", "gust n max (g)", "gust peak stress (MPa)",
                            "gust peak elevator (deg)"], rows, digits=4,
          caption=f"Peaks of the slide-76 responses (allowable {on.sigma_allow / 1e6:.0f} MPa; the Pratt row's "
                  f"stress is the optimisation's von Mises stress at its gust load factor, without alleviation "
                  f"on the OFF wing and alleviated on the ON wing)")
reduction = 1 - peak(flights["ON"], "maneuver", ON_LAW) / peak(flights["ON"], "maneuver", OFF_LAW)
out.result("mdo.dynamic.maneuver_stress_reduction_on_wing", 100 * reduction, "%",
           note=f"ON law against OFF law on the ON wing, total manoeuvre peak stress; the ON wing comes from the "
                f"controller loop, whose manoeuvre r = {loop_free.computed['maneuver'][-1]:.3f} is the same "
                f"comparison on the stress above trim (section 4c)")
for label, fl in flights.items():
    law = OFF_LAW if label == "OFF" else ON_LAW
    out.result(f"mdo.dynamic.maneuver_peak_stress.{label.lower()}", peak(fl, "maneuver", law) / 1e6, "MPa",
               note=f"{label} wing, {law}; allowable {on.sigma_allow / 1e6:.0f} MPa")
    out.result(f"mdo.dynamic.gust_peak_stress.{label.lower()}", peak(fl, "gust", FIXED) / 1e6, "MPa",
               note=f"{label} wing, controls fixed, Pratt-shaped gust; allowable {on.sigma_allow / 1e6:.0f} MPa")
    out.result(f"mdo.dynamic.gust_peak_load_factor.{label.lower()}",
               float(1 + fl.responses[("gust", V_cruise, FIXED)]["load_factor"].max()), "g",
               note=f"{label} wing, controls fixed; Pratt's static value {(off if label == 'OFF' else on).n_gust:.3g}")

# figure-level comparison with slide 76's axes (notebook 04's convention: inside the axis range is all an axis
# limit can say)
curves = {"maneuver_load_factor": [arrays[f"load_factor_{t}"] for t in ("off", "on")],
          "altitude": [arrays[f"altitude_{t}"] for t in ("off", "on")]}
for quantity, ys in curves.items():
    lo, hi = min(float(y.min()) for y in ys), max(float(y.max()) for y in ys)
    a_lo, a_hi = paper[f"mdo.{quantity}.axis_min"].value, paper[f"mdo.{quantity}.axis_max"].value
    start = min(float(y[0]) for y in ys)
    for which, value in (("axis_min", lo), ("axis_max", hi)):
        rid = f"mdo.{quantity}.{which}"
        note = (f"figure-level: our curves (OFF and ON wings, own controllers) span [{lo:.4g}, {hi:.4g}], slide "
                f"axis [{a_lo:.4g}, {a_hi:.4g}]; ")
        if paper[rid].admits(value) and which == "axis_min" and value == start:
            out.result(rid, value, paper[rid].unit, status="coincident", from_input="the initial (trim) value",
                       note=note + "the minimum is the initial value of the run, an input (the cruise condition): "
                                   "inside the axis, but no evidence")
        elif paper[rid].admits(value):
            out.result(rid, value, paper[rid].unit,
                       note=note + "within the slide's axis (a bound); the manoeuvre command is not printed")
        else:
            out.result(rid, value, paper[rid].unit, status="differs",
                       note=note + "outside the slide's axis range" + (" (our 100 m climb is far smaller than the "
                                                                       "slide's)" if quantity == "altitude" else ""))

# %% [markdown]
# ## 7. Sweep of the load reduction r
#
# How the optimum moves with the controller's effectiveness r, assumed at both points (r = 0: OFF; 0.31: notebook
# 03's MPC; 0.42: the talk's slide-44 MPC value): the named unknown of the bracketing statuses below, against which
# the controller loop's optimum (both reductions computed) is set. The sweep starts each run from the OFF
# optimum.

# %%
sweep = {0.0: off, load_alleviation_reduction: on_assumed}
for r in reduction_sweep:
    if r in sweep:
        continue
    sweep[r] = swept_results[r].state            # computed in section 4, from the OFF optimum
rs = np.array(sorted(sweep))
states = [sweep[r] for r in rs]
rows = [[r, s.S_planform, s.aspect_ratio, s.wing_mass, s.spar_mass, s.lift_to_drag, s.endurance_factor,
         s.power / 1e3] for r, s in zip(rs, states)]
out.table("reduction_sweep", ["r", "S_ref [m^2]", "AR", "wing mass [kg]", "spar mass [kg]", "L/D", "endurance factor",
                              "power [kW]"], rows, digits=5, caption="Optimum vs the controller's load reduction r")
fig, ax = plt.subplots(figsize=(7, 4.2))
for key, label in (("S_planform", "S_ref"), ("wing_mass", "wing mass"), ("spar_mass", "spar mass"),
                   ("endurance_factor", "endurance factor"), ("power", "cruise power")):
    vals = np.array([getattr(s, key) for s in states])
    ax.plot(rs, 100 * (vals / vals[0] - 1), "o-", label=label)
ax.plot([0.42], [100 * (191.47 / 219.18 - 1)], "C0*", ms=10, label="source S_ref (slide 74)")
ax.plot([0.42], [100 * (7817 / 13378 - 1)], "C1*", ms=10, label="source wing mass")
ax.plot([0.42], [100 * (38.83 / 31.90 - 1)], "C3*", ms=10, label="source endurance factor")
ax.set_xlabel("load reduction by the controller r")
ax.set_ylabel("change from OFF [%]")
ax.set_title("Optimum vs load alleviation effectiveness (source stars at r = 0.42)")
ax.legend(fontsize=7, ncol=2)
out.figure(fig, "reduction_sweep", r=rs, S=np.array([s.S_planform for s in states]),
           wing_mass=np.array([s.wing_mass for s in states]), ef=np.array([s.endurance_factor for s in states]),
           power=np.array([s.power for s in states]))
plt.show()
# the claims to test: relative effects ON vs OFF at the ON value of r, and over the sweep
def effects(st_off, st_on):
    return {"mdo.s_ref.reduction_pct": 100 * (st_off.S_planform - st_on.S_planform) / st_on.S_planform,  # basis: ON
            "mdo.wing_mass.reduction_pct": 100 * (st_off.wing_mass - st_on.wing_mass) / st_off.wing_mass,
            "mdo.endurance_factor.improvement_pct": 100 * (st_on.endurance_factor / st_off.endurance_factor - 1)}


ours = effects(off, on)
swept = [effects(off, st) for st in states]
# the headline wing-mass claim comes from the span-bounded case (section 4b) and its own sweep of r
WING = "mdo.wing_mass.reduction_pct"
out.result("mdo.free_planform.wing_mass_reduction_pct", ours[WING], "%",
           note=f"free planform, controllers in the loop ({loop_r_text(loop_free)}): the optimum spends the "
                "structural saving on span")
ours_free_wing = ours[WING]
b_on = loop_bounded.final.state                 # span-bounded ON: controller in the loop
ours[WING] = effects(b_off, b_on)[WING]
bounded_swept = [effects(b_off, bounded[r])[WING] for r in rb]
why = {"mdo.s_ref.reduction_pct": "(S_off - S_on)/S_on, the source's basis (relative to OFF: "
       f"{100 * (off.S_planform - on.S_planform) / off.S_planform:.1f} %); the lighter wing needs less area, and the "
       "optimiser spends part of the saving on span",
       "mdo.wing_mass.reduction_pct": f"span bounded by the source's {source_span_max:g} m (section 4b); our wing "
       "mass includes 15 kg/m^2 non-structural mass that only shrinks with the area (free planform: "
       f"{ours_free_wing:.1f} %; slide-65 planform fixed: {100 * (1 - f_on.wing_mass / f_off.wing_mass):.1f} %)",
       "mdo.endurance_factor.improvement_pct": "the source's 21.7 % needs C_L to rise from 0.87 to 1.28 "
       "(EF/(L/D) = C_L^0.5 with its own numbers): at one speed and altitude that is a 47 % higher wing loading and a "
       "29 % heavier aircraft (C_L S ratio) ON, although its wing is 5.6 t lighter; slide 74 is not internally "
       "consistent with a fixed flight condition (the source may have let speed or altitude vary)"}
def loop_r_txt(rid):
    return loop_r_text(loop_bounded if rid == WING else loop_free)


rows = []
for rid, value in ours.items():
    sv = paper[rid]
    sweep_r, sweep_v = (rb, bounded_swept) if rid == WING else (rs, [e[rid] for e in swept])
    lo, hi = min(sweep_v), max(sweep_v)
    span_txt = f"the sweep r = {min(sweep_r):g}-{max(sweep_r):g} gives {lo:.1f}-{hi:.1f} %"
    if lo < sv.value < hi:
        r_match = float(np.interp(sv.value, sweep_v, sweep_r))
        out.result(rid, value, "%", status="bracketed", sweep=(lo, hi),
                   unknown=f"the controller's load reduction r = {min(sweep_r):g}-{max(sweep_r):g}",
                   note=f"ours (controllers in the loop: {loop_r_txt(rid)}) gives {value:.1f} %; {span_txt} (r "
                        "at both points), "
                        f"spanning the source at r ~ {r_match:.2f} (direction reproduced). " + why[rid])
    else:
        out.result(rid, value, "%", status="differs",
                   note=f"ours (controllers in the loop: {loop_r_txt(rid)}) gives {value:.1f} %; direction "
                        "reproduced, magnitude not: "
                        f"{span_txt} (r at both points). " + why[rid])
    rows.append([rid, sv.value, value, lo, hi])
out.table("relative_effects", ["claim", "source [%]", "ours, controller in the loop [%]",
                               "sweep min [%]", "sweep max [%]"], rows, digits=4,
          caption="The claims of slide 74: relative effects of load alleviation on the optimum")
out.result("mdo.sweep.wing_mass_reduction_at_max_r", 100 * (1 - states[-1].wing_mass / states[0].wing_mass), "%",
           note=f"wing-mass saving at r = {rs[-1]:g}: the source's 41.5 % is not reached in the swept range")
print(f"computation time {time.perf_counter() - t_start:.1f} s")

# %% [markdown]
# ## 7b. What moved, and why
#
# Against the previous committed run (2026-12-19), in which the manoeuvre load reduction was computed in the loop
# and the gust's was assumed (r = 0.31, notebook 03's MPC in its 5 m/s gust on notebook 02's aircraft).

# %%
def gust_binds(res):
    """Whether the gust point's stress constraint is active at an optimum."""
    return any("AS_gust" in k and "failure" in k for k in res.active)


free_why = (f"free planform: a second loop round (gust r {loop_free.computed['gust'][-1]:.3f}, not 0.31), at "
            f"manoeuvre r = {loop_free.reductions['maneuver'][-1]:.4f}; gust constraint "
            + ("active: the gust r sizes the spar" if gust_binds(res_on) else
               "not active: the small manoeuvre-r change moves it"))
bounded_why = (f"span bounded: gust r {loop_bounded.computed['gust'][-1]:.3f} computed (MPC saturated), not 0.31; "
               "gust constraint " + ("active: the gust r sizes the spar" if gust_binds(loop_bounded.final)
                                     else "not active"))
prev = {"mdo.s_ref.on": 212.5292, "mdo.aspect_ratio.on": 20.40642, "mdo.wing_mass.on": 13411.17,
        "mdo.lift_to_drag.on": 36.50657, "mdo.endurance_factor.on": 32.63566, "mdo.s_ref.reduction_pct": 6.205830,
        "mdo.endurance_factor.improvement_pct": 5.939880, "mdo.free_planform.wing_mass_reduction_pct": 5.891813,
        "mdo.controller_loop.maneuver_reduction.free": 0.3087926, WING: 26.50664,
        "mdo.span_bounded.spar_mass_reduction_pct.controller_loop": 32.85541,
        "mdo.span_bounded.aspect_ratio.on": 18.06464, "mdo.controller_loop.maneuver_reduction.span_bounded": 0.8053941,
        "mdo.gust_stress_max.axis_max [MPa]": 316.378,
        "mdo.dynamic.maneuver_peak_stress.on [MPa]": 358.0909, "mdo.dynamic.gust_peak_stress.on [MPa]": 334.2389}
now = {"mdo.s_ref.on": on.S_planform, "mdo.aspect_ratio.on": on.aspect_ratio, "mdo.wing_mass.on": on.wing_mass,
       "mdo.lift_to_drag.on": on.lift_to_drag, "mdo.endurance_factor.on": on.endurance_factor,
       "mdo.s_ref.reduction_pct": ours["mdo.s_ref.reduction_pct"],
       "mdo.endurance_factor.improvement_pct": ours["mdo.endurance_factor.improvement_pct"],
       "mdo.free_planform.wing_mass_reduction_pct": ours_free_wing,
       "mdo.controller_loop.maneuver_reduction.free": loop_free.computed["maneuver"][-1], WING: ours[WING],
       "mdo.span_bounded.spar_mass_reduction_pct.controller_loop": 100 * (1 - b_on.spar_mass / b_off.spar_mass),
       "mdo.span_bounded.aspect_ratio.on": b_on.aspect_ratio,
       "mdo.controller_loop.maneuver_reduction.span_bounded": loop_bounded.computed["maneuver"][-1],
       "mdo.gust_stress_max.axis_max [MPa]": max(off.point("gust").vonmises.max(),
                                                 on.point("gust").vonmises.max()) / 1e6,
       "mdo.dynamic.maneuver_peak_stress.on [MPa]": peak(flights["ON"], "maneuver", ON_LAW) / 1e6,
       "mdo.dynamic.gust_peak_stress.on [MPa]": peak(flights["ON"], "gust", FIXED) / 1e6}
bounded_rows = (WING, "mdo.span_bounded.spar_mass_reduction_pct.controller_loop", "mdo.span_bounded.aspect_ratio.on",
                "mdo.controller_loop.maneuver_reduction.span_bounded")
why_moved = {"mdo.gust_stress_max.axis_max [MPa]": "the ON wing's static gust envelope at its alleviated Pratt load "
             f"factor with the computed gust r ({loop_free.computed['gust'][-1]:.3f}, was "
             f"{load_alleviation_reduction:g}): a higher gust load, still below the allowable"}
moved = [[rid, prev[rid], now[rid], why_moved.get(rid, bounded_why if rid in bounded_rows else free_why)]
         for rid in prev]
moved += [["mdo.controller_loop.gust_reduction.* (new)", "0.31 assumed",
           f"free {loop_free.computed['gust'][-1]:.3f}, span-bounded {loop_bounded.computed['gust'][-1]:.3f}",
           f"notebook 03's MPC designed on each optimum and flown through {gust_txt[gla_gust]}"],
          [f"mdo.controller_loop.gust_reduction_{other_gust}_gust.* (new)", "",
           f"free {other['free'].reduction:.3f}, span-bounded {other['span_bounded'].reduction:.3f}",
           f"the same MPC on the converged wings in {gust_txt[other_gust]}: the reduction depends on the gust's size "
           "(surface saturation)"],
          ["mdo.claim.mpc_gust_alleviation_in_mdo (new)", "", "see the claims table", "slide 41's claim, now tested"],
          ["OFF optimum, sweeps of r, fixed planform", "", "within 1e-12", "the trim's secant steps now taken for "
           "the three points together (same iterates to solver tolerance): the rows move at round-off only, the "
           "baseline's coupled residual (a solver-tolerance quantity) from 1.93e-8 to "
           f"{base.point('cruise').coupled_residual:.3g}"]]
for row in moved:              # a row whose value stayed (to 1e-3) did not move: say so
    if isinstance(row[1], float) and abs(row[2] - row[1]) <= 1e-3 * abs(row[1]):
        row[3] = "unchanged to 1e-3; " + row[3]
out.table("what_moved", ["row", "previous run", "this run", "why"], moved, digits=5,
          caption="What moved against the previous committed run, and why")

# %% [markdown]
# ## 8. Summary (default parameters)
#
# * The MDA pieces agree with answers nobody tuned: ERA recovers a known 5-state system (order, poles, Markov
#   parameters) and reduces the 39-state HALE gust → root-stress response to 21 states (0.02 % error); the
#   co-rotational element rolls a cantilever into the exact circle and matches the elastica to < 0.05 %;
#   OpenAeroStruct's lift slope is within 2 % of Helmbold's and its spar matches beam theory exactly; the trim
#   converges to |L/W − 1| ~ 1e-11.
# * OFF, the stand-in optimum is close in magnitude to the source's S_ref, L/D and endurance factor (within 5 %),
#   but *calibrated*, not reproduced: the non-wing mass comes from notebook 02's design mass, chosen to give the
#   cruise C_L that this very column implies; the models differ besides (agreement in magnitude only). The wing is
#   6.5 % heavier and the aspect ratio much higher (18 vs 14).
# * The source's endurance-factor gain would need a 47 % higher cruise C_L ON, which its own table cannot give at
#   one flight condition; slide 77's flying wing is not described anywhere in the talk.
# * The numbers of this run that the controller loop, the co-rotational check and the smooth wall set are below
#   (computed, so that the text cannot drift from the tables); "what moved" is the table of section 7b.

# %%
from IPython.display import Markdown, display

lf, lb = loop_free, loop_bounded
lines = [
    f"* **Controllers in the loop** (section 4c). Manoeuvre: the reduction notebook 04's ON law (mixed H2/Hg, "
    f"synthesised on notebook 02's model of each optimum) delivers; gust: slide 44's peak root-stress reduction of "
    f"notebook 03's MPC designed on the same model, in {gust_txt[gla_gust]}. Free planform: manoeuvre "
    f"{lf.computed['maneuver'][-1]:.3f}, gust {lf.computed['gust'][-1]:.3f} after {lf.iterations} outer iterations "
    f"({'converged' if lf.converged else 'not converged'}, max |R - r| = {lf.residual():.2g}); span bounded by "
    f"{source_span_max:g} m: {lb.computed['maneuver'][-1]:.3f} and {lb.computed['gust'][-1]:.3f} after "
    f"{lb.iterations} ({'converged' if lb.converged else 'not converged'}, {lb.residual():.2g}). The gust's "
    f"{load_alleviation_reduction:g} was assumed before; in {gust_txt[other_gust]} the same MPC on the converged "
    f"wings gives {other['free'].reduction:.3f} and {other['span_bounded'].reduction:.3f} (its surfaces saturate "
    f"in the larger gust).",
    f"* **ON against OFF, free planform**: S_ref {on.S_planform:.1f} vs {off.S_planform:.1f} m^2 (reduction "
    f"{ours['mdo.s_ref.reduction_pct']:.1f} % on the source's basis; source 14.5 %), wing "
    f"{on.wing_mass:.0f} vs {off.wing_mass:.0f} kg ({ours_free_wing:.1f} % lighter), AR {on.aspect_ratio:.2f}, "
    f"endurance factor {ours['mdo.endurance_factor.improvement_pct']:+.1f} % (source +21.7 %).",
    f"* **Headline case, span <= {source_span_max:g} m**: the wing is {ours[WING]:.1f} % lighter ON (spar "
    f"{100 * (1 - b_on.spar_mass / b_off.spar_mass):.1f} %), AR {b_off.aspect_ratio:.2f} OFF and "
    f"{b_on.aspect_ratio:.2f} ON; the source's 41.5 % against the sweep r = 0-{max(rb):g} of "
    f"{min(bounded_swept):.1f}-{max(bounded_swept):.1f} %.",
    f"* **q_rigid, q_elastic**: read as slide 66's synthesis weights rho_rigid, rho_elastic (slides 53-54, 66); "
    f"ours are {weights04.rho_tracking:g} and {weights04.rho_stress * factor_on:g} (ON; 0 OFF), set, not "
    f"optimised, in another normalisation: differs (source 75.71, 1499.88).",
    f"* **Geometric nonlinearity** (section 4d): under the limit-manoeuvre loads held as dead loads, the "
    f"co-rotational spar deflects {100 * checks['off'].tip_change:.1f} % (OFF) and "
    f"{100 * checks['on'].tip_change:.1f} % (ON) at the tip against the linear beam, and its peak bending stress "
    f"changes by {100 * checks['off'].peak_stress_change:.1f} % and {100 * checks['on'].peak_stress_change:.1f} %: "
    f"the linear optimisation's stress constraint is conservative by that much under dead loads; the lift tilting "
    f"with the wing and the aerodynamic redistribution on the deformed wing are not included.",
    f"* **Slide 76, flown**: with the smooth wall the envelopes have no steps; the manoeuvre peaks are "
    f"{peak(flights['OFF'], 'maneuver', OFF_LAW) / 1e6:.0f} MPa (OFF wing, OFF law) and "
    f"{peak(flights['ON'], 'maneuver', ON_LAW) / 1e6:.0f} MPa (ON wing, ON law) against the "
    f"{on.sigma_allow / 1e6:.0f} MPa allowable; with the controls held, the design gust gives "
    f"{peak(flights['OFF'], 'gust', FIXED) / 1e6:.0f} and {peak(flights['ON'], 'gust', FIXED) / 1e6:.0f} MPa.",
    "* **Not done**: one controller flying both the manoeuvre and the gust (04's laws for the one, 03's MPC for the "
    "other), the rho weights as design variables, the unsteady panel aerodynamics, and the co-rotational beam "
    "inside the aerostructural loop (follower aerodynamic loads)."]
display(Markdown("\n".join(lines)))
print("\n".join(lines))

# %%
out.finish()
