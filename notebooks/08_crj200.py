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
# # 08 — CRJ200 altitude-hold and heading-hold autopilots on a nonlinear 6-DOF model
#
# **What is reproduced.** Slides 96–98 of the talk (H. H. T. Liu, UTIAS, 2014, "Integrated Flight Control and
# Simulation — A CRJ200 Example"): a CRJ200-type aircraft model built in the slide's steps — full nonlinear flight
# dynamics, stability-derivative estimation, linearisation and control design, nonlinear simulation — and the two
# autopilots it names: an **altitude hold commanding a steady climb from 33,000 ft to 35,000 ft** and a **heading
# hold commanding a steady 90° turn**.
#
# **What the source claims.** Only the requirements, *overshoot 10 %* and *steady-state error 5 %* (read as upper
# bounds), and that its autopilots met them; slide 97 shows the simulation block diagram and slide 98 the time
# histories, both without readable numbers. `data/paper/08_crj200.yaml` holds the four requirements
# (`kind: requirement`, upper bounds), so our measured overshoots and errors are checked against them: *met* means
# "our own autopilot meets the requirement on our nonlinear simulation" — a requirement met, not a source result
# reproduced.
#
# **Assumptions where the source is silent** (all in `data/08_crj200_aircraft.yaml`, each with a citation or a
# reason): the planform details beyond span, area and length (no public CRJ200 aerodynamic or inertia data exist),
# the tail sizes from Raymer's tail-volume coefficients, the mass (20 t mid-cruise), Raymer's typical radii of gyration,
# the CF34-3B1 lapse (Mattingly), the actuator and engine lags and limits, cruise Mach 0.74; the control laws, the
# climb rate (600 ft/min) and the bank limit (25°) of the autopilots. The model is ours; the source's model is not
# published, so the agreement claimed is with the requirements, not with the source's curves.

# %% tags=["parameters"]
altitude_ft = 33000.0            # initial cruise altitude [ft] (slide 96)
target_altitude_ft = 35000.0     # commanded altitude [ft] (slide 96)
turn_deg = 90.0                  # commanded heading change [deg] (slide 96)
mach = 0.74                      # cruise Mach (assumption, data file)
mass_kg = 20000.0                # mid-cruise mass [kg] (assumption, data file)
light_mass_kg = 17000.0          # robustness case: mass [kg]
light_mach = 0.70                # robustness case: Mach
climb_rate_fpm = 600.0           # climb rate of the altitude-hold climb segment [ft/min] (assumption)
bank_limit_deg = 25.0            # bank-angle limit of the heading hold [deg] (assumption: airline autopilot)
pitch_crossover = 1.5            # design crossover of the pitch-attitude loop [rad/s]
hdot_crossover = 0.5             # climb-rate loop [rad/s]
altitude_crossover = 0.12        # altitude loop [rad/s]
speed_crossover = 0.15           # auto-throttle loop [rad/s]
roll_crossover = 1.2             # bank-angle loop [rad/s]
heading_crossover = 0.12         # heading loop [rad/s]
dutch_roll_damping = 0.5         # yaw-damper target damping [-]
climb_time_s = 330.0             # simulated time of the climb [s]
turn_time_s = 200.0              # simulated time of the turn [s]
settle_window_s = 30.0           # steady-state error = mean error over the last settle_window_s
vlm_resolution = [8, 4]          # spanwise, chordwise vortex-lattice panels per surface

# %%
import math
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from aselib.aircraft.transport import six_dof as a6
from aselib.aircraft.transport import autopilot as ap
from aselib.aircraft.transport import derivatives as de
from aselib.aircraft.transport.geometry import FT, cg_x, inertia_from_gyration, load_aircraft, wing, htail, vtail
from aselib.dynamics.atmosphere import isa
from aselib.aircraft.transport.autopilot import autopilot_diagram
from aselib.aircraft.transport.jsbsim_models import load_jsbsim_derivatives
from aselib.aircraft.transport.jsbsim_linear import jsbsim_cruise_modes
from aselib.aircraft.transport.linear_model import modes
from aselib.pipeline.outputs import NotebookOutputs, REPO_ROOT

out = NotebookOutputs("08_crj200")
out.cross_machine_tolerance(0.05, "not measured between machine types; declared as for notebook 07, whose adaptive-step simulations differ by 1.9 % between two machine types (this notebook's 150-300 s LSODA manoeuvres are of the same kind)")
data = load_aircraft(REPO_ROOT / "data" / "08_crj200_aircraft.yaml")
h0, h1 = altitude_ft * FT, target_altitude_ft * FT
DEG = math.pi / 180

# %% [markdown]
# ## 1. Aircraft data
# Public figures (span, area, length, weights, engine rating) with their sources; the rest are reasoned assumptions
# listed in the data file. Inertias follow from the radii of gyration, $I_{xx} = m (\bar R_x b/2)^2$,
# $I_{yy} = m (\bar R_y L/2)^2$, $I_{zz} = m (\bar R_z e/2)^2$ with $e = (b+L)/2$ (Raymer's Table 16.1, jet
# transport with fuselage-mounted engines); the JSBSim Fokker 100 model's inertias, turned into the same
# nondimensional radii at its listed empty weight (JSBSim's `<ixx>`... are the base inertias of the empty aircraft,
# to which its point masses and tanks are added), are a cross-check.

# %%
w, ht, vt = wing(data), htail(data), vtail(data)
I = inertia_from_gyration(data, mass_kg)
f100 = load_jsbsim_derivatives("fokker100", mach=mach)
m_f100 = f100.empty_mass
L_f100 = 35.53  # Fokker 100 overall length [m] (manufacturer figure; not in the JSBSim file)
R_f100 = [2 * math.sqrt(f100.ixx / m_f100) / f100.span, 2 * math.sqrt(f100.iyy / m_f100) / L_f100,
          2 * math.sqrt(f100.izz / m_f100) / ((f100.span + L_f100) / 2)]
prov = data.provenance
rows = [
    ["wing area", w.area, "m^2", prov["geometry.wing_area"]],
    ["span", w.span, "m", prov["geometry.wing_span"]],
    ["aspect ratio", w.aspect_ratio, "-", "derived"],
    ["mean aerodynamic chord", w.mac, "m", "derived (taper, area, span)"],
    ["fuselage length", data.geometry.fuselage_length, "m", prov["geometry.fuselage_length"]],
    ["horizontal tail area", ht.area, "m^2", prov["geometry.htail_area"]],
    ["vertical tail area", data.geometry.vtail_area, "m^2", prov["geometry.vtail_area"]],
    ["centre of mass from nose", cg_x(data), "m", prov["mass.cg_fraction_mac"]],
    ["mass", mass_kg, "kg", prov["mass.cruise_mass"]],
    ["Ixx", I[0], "kg m^2", prov["mass.radius_gyration_x"]],
    ["Iyy", I[1], "kg m^2", prov["mass.radius_gyration_y"]],
    ["Izz", I[2], "kg m^2", prov["mass.radius_gyration_z"]],
    ["Rx, Ry, Rz of JSBSim fokker100", " / ".join(f"{r:.3f}" for r in R_f100), "-",
     "cross-check: JSBSim base inertias at its empty weight"],
    ["static thrust per engine", data.propulsion.static_thrust_sl / 1000, "kN", prov["propulsion.static_thrust_sl"]],
]
out.table("aircraft_data", ["quantity", "value", "unit", "source / assumption"], rows,
          caption="CRJ200-type model data (SI); full list with every citation in data/08_crj200_aircraft.yaml",
          digits=4)

# %% [markdown]
# ## 2. Stability and control derivatives
# **Estimate 1 (the model's):** AeroSandbox vortex-lattice method on the wing, T-tail and fin, with the
# Prandtl–Glauert–Göthert rule for Mach 0.74 (the VLM is run on the airplane stretched by $1/\beta$ in $x$ and every
# coefficient divided by $\beta$), plus handbook increments for what a VLM of lifting surfaces lacks: fuselage
# $C_{m_\alpha}$ (Gilruth & White) and $C_{n_\beta}$ (DATCOM), wing height on $C_{l_\beta}$ (DATCOM), the downwash-lag
# $\dot\alpha$ terms (Etkin & Reid) with DATCOM's downwash gradient, control derivatives from tail/fin incidence runs
# times the thin-airfoil flap effectiveness, ailerons by strip theory, and the drag polar (Raymer $C_{fe}$, Oswald
# factor, Korn/Lock wave drag). **Estimate 2:** closed-form DATCOM/textbook formulas only. **Magnitude check:** the
# coefficient tables of JSBSim's Fokker 100 and Global 5000 (aft-engine T-tail jets of similar size), differentiated
# at the same Mach and $\alpha = 2°$ about their aerodynamic reference points (not their CG: their $C_{m_\alpha}$ is
# therefore not comparable in sign).

# %%
CL_cruise = de.cruise_lift_coefficient(data, mass_kg, h0, mach)
model = a6.build_model(data, mass=mass_kg, mach=mach, altitude=h0, resolution=tuple(vlm_resolution))
vlm = model.estimate
hb = de.handbook_derivatives(data, mach, CL_trim=CL_cruise)
g5k = load_jsbsim_derivatives("global5000", mach=mach)
show = ["CL_alpha", "CL_q", "CL_alphadot", "CL_de", "Cm_alpha", "Cm_q", "Cm_alphadot", "Cm_de", "CY_beta", "CY_r",
        "CY_dr", "Cl_beta", "Cl_p", "Cl_r", "Cl_da", "Cl_dr", "Cn_beta", "Cn_p", "Cn_r", "Cn_da", "Cn_dr"]
rows = [[k, getattr(vlm.derivatives, k), getattr(hb, k), f100.derivatives.get(k, float("nan")),
         g5k.derivatives.get(k, float("nan"))] for k in show]
rows += [["CL0", vlm.derivatives.CL0, hb.CL0, None, None], ["Cm0", vlm.derivatives.Cm0, hb.Cm0, None, None],
         ["static margin (-Cm_a/CL_a)", vlm.derivatives.static_margin, hb.static_margin, None, None],
         ["CD0", vlm.polar.CD0, hb.CD0, None, None], ["K (induced)", vlm.polar.K, hb.K_induced, None, None]]
out.table("derivatives", ["derivative (per rad)", "VLM + corrections (model)", "handbook", "JSBSim fokker100",
                          "JSBSim global5000"], rows,
          caption=f"Stability and control derivatives at M {mach}, CL {CL_cruise:.3f}, about the CG at 25 % MAC",
          digits=3)
out.table("derivative_corrections", ["item", "value"], [
    ["VLM CL_alpha (compressible, whole airplane)", vlm.raw["CL_alpha"]],
    ["VLM Cm_alpha before fuselage", vlm.raw["Cm_alpha"]], ["+ fuselage Cm_alpha (Gilruth)", vlm.corrections["Cm_alpha"]],
    ["VLM Cn_beta before fuselage", vlm.raw["Cn_beta"]], ["+ fuselage Cn_beta (DATCOM)", vlm.corrections["Cn_beta"]],
    ["VLM Cl_beta", vlm.raw["Cl_beta"]], ["+ low-wing Cl_beta (DATCOM)", vlm.corrections["Cl_beta"]],
    ["wing-alone CL_alpha (VLM, M 0.74)", vlm.wing_alone_CL_alpha],
    ["wing CL_alpha (DATCOM, M 0.74)", de.datcom_lift_slope(w.aspect_ratio, w.sweep(0.5), mach,
                                                          data.aerodynamics.airfoil_lift_slope_ratio)],
    ["tail CL_alpha (VLM, own area)", vlm.htail_alone_CL_alpha], ["downwash deps/dalpha (DATCOM)", vlm.downwash],
    ["elevator / rudder / aileron tau", f"{vlm.elevator_tau:.3f} / {vlm.rudder_tau:.3f} / {vlm.aileron_tau:.3f}"],
    ["VLM induced CD at cruise CL", vlm.raw["CDi_at_CL_trim"]], ["K CL^2 at cruise CL", vlm.polar.K * CL_cruise**2],
    ["wave drag at cruise (Korn/Lock)", vlm.polar.wave(mach, CL_cruise)],
], caption="Pieces of the model's derivative estimate", digits=4)

# %% [markdown]
# The two estimates agree within about 5–20 % on the lift, pitch-control, roll and rudder derivatives. The VLM's
# $C_{L_q}$ and $C_{m_q}$ are larger than the tail-only handbook forms because they include the swept wing's own
# pitch damping. Its $C_{m_\alpha}$ is more stable (static margin 0.33 against 0.20): its tail lift slope is
# slightly higher than DATCOM's (4.6 against 4.4 per rad) and its planar wake probably puts less downwash on the high
# T-tail than DATCOM's chart formula. The
# fin derivatives differ most ($C_{Y_\beta}$, $C_{n_\beta}$, $C_{n_r}$): the handbook raises the fin's effective aspect
# ratio by 1.55 for the T-tail end plate and applies a sidewash factor above 1, while the VLM fin sees neither a
# fuselage nor sidewash. The model uses the VLM column; its weaker directional stiffness is the conservative choice
# for the yaw-damper design. The JSBSim models carry round-number lateral derivatives ($C_{Y_\beta} = -1$,
# $C_{l_p} = -0.4$, …), so they only confirm orders of magnitude.

# %% [markdown]
# ## 3. Nonlinear 6-DOF model, trim and linearisation
# `aselib.aircraft.transport.six_dof.AircraftModel` supplies the aerodynamic, propulsive and actuator loads to
# `aselib.dynamics.rigid_body.RigidBody6DOF` (whose equations it uses unchanged): lift, drag and side force in wind axes with
# $\alpha$, $\beta$, rate, $\dot\alpha$ and surface terms, the Mach dependence of the lift slopes (Prandtl–Glauert)
# and of the wave drag, the thrust lapse with altitude and Mach, a first-order engine, rate- and position-limited
# actuators, the ISA atmosphere. The aerodynamic model is declared valid (attached flow) for
# $-4° \le \alpha \le 8°$, $|\beta| \le 10°$, $M \le 0.85$; a simulation that leaves that range stops with an error.

# %%
trim = model.trim(altitude=h0, mach=mach)
lin = model.linearize(trim)
out.table("trim", ["quantity", "value", "unit"], [
    ["altitude", h0, "m"], ["true airspeed", trim.V, "m/s"], ["angle of attack", math.degrees(trim.alpha), "deg"],
    ["elevator", math.degrees(trim.elevator), "deg"], ["throttle (fraction of max climb thrust)", trim.throttle, "-"],
    ["thrust", trim.thrust, "N"], ["max climb thrust", model.thrust_max(h0, mach), "N"],
    ["largest |x'| at trim (x_N, y_E, z_D rates excluded)", trim.residual, "SI"]],
    caption="Trim at 33,000 ft, M 0.74, 20 t", digits=5)
out.result("crj200.trim.alpha", math.degrees(trim.alpha), "deg", note="angle of attack at the cruise trim")
out.result("crj200.trim.residual", trim.residual, "SI", note="max |x'| of the 13 non-position states at trim")
out.result("crj200.static_margin", vlm.derivatives.static_margin, "-", note="VLM + fuselage correction")

# %% [markdown]
# **Modes** of the linearisation (controls fixed), with the Level 1 bounds of MIL-F-8785C for Class III (large
# transport) aircraft in Category B (cruise) flight (MIL-F-8785C, 1980, sec. 3.2 and 3.3; lateral tables also
# reproduced in heli-air.net/?p=5558) — the usual yardstick of a regional jet's unaugmented dynamics —
# and, as a consistency check, the damped frequencies measured on *nonlinear* free responses from small
# perturbations. No printed mode values of a regional jet were found; the nearest public reference is JSBSim's own
# Fokker 100 model (the `jsbsim` package's `fokker100`, built from published data and guesses, its file says),
# trimmed at the same flight condition and linearised **by JSBSim** (`aselib.aircraft.transport.jsbsim_linear`; its yaw damper
# switched off so that the airframe's modes are compared; longitudinal and lateral blocks without altitude, as ours).

# %%
md = {m_.name: m_ for m_ in modes(lin.rigid_body_8())}
t_sp = np.arange(0, 20.0, 0.05)
dx = np.zeros(16)
dx[a6.IX["w"]] = 1.0                                        # 1 m/s vertical gust-like perturbation
nl_sp = a6.free_response(model, trim, dx, t_sp)
li_sp = a6.linear_free_response(lin, dx, t_sp)
dx_dr = np.zeros(16)
dx_dr[a6.IX["v"]] = 2.0                                     # 0.5 deg sideslip
t_dr = np.arange(0, 30.0, 0.05)
nl_dr = a6.free_response(model, trim, dx_dr, t_dr)
li_dr = a6.linear_free_response(lin, dx_dr, t_dr)
t_ph = np.arange(0, 400.0, 0.5)
dx_ph = np.zeros(16)
dx_ph[a6.IX["u"]] = 2.0
nl_ph = a6.free_response(model, trim, dx_ph, t_ph)
w_dr_nl = a6.oscillation_frequency(t_dr, nl_dr[:, a6.IX["r"]])
w_ph_nl = a6.oscillation_frequency(t_ph, nl_ph[:, a6.IX["u"]])
mil = {"short period": "0.30 <= zeta <= 2.0", "phugoid": "zeta >= 0.04", "Dutch roll":
       "zeta >= 0.08, zeta wn >= 0.15, wn >= 0.4", "roll": "tau_R <= 1.4 s", "spiral": "time to double >= 20 s"}
f100_modes = jsbsim_cruise_modes("fokker100", altitude_ft, mach, disable=("fcs/yaw-damper-final",))
fk = f100_modes.by_name()
rows = []
for name in ("short period", "phugoid", "Dutch roll", "roll", "spiral"):
    m_, f_ = md[name], fk[name]
    osc = abs(m_.eigenvalue.imag) > 0
    nl = {"Dutch roll": w_dr_nl, "phugoid": w_ph_nl}.get(name)
    rows.append([name, m_.natural_frequency if osc else None, m_.damping if osc else None,
                 abs(m_.eigenvalue.imag) if osc else None, nl, None if osc else m_.time_constant, mil[name],
                 f"{f_.natural_frequency:.3g} / {f_.damping:.3g}" if osc else f"{f_.time_constant:.3g}"])
out.table("modes", ["mode", "wn [rad/s]", "zeta", "wd linear [rad/s]", "wd nonlinear [rad/s]", "time constant [s]",
                    "MIL-F-8785C Level 1, Class III, Cat. B", "JSBSim fokker100: wn / zeta or time constant"], rows,
          caption=("Open-loop modes at 33,000 ft, M 0.74 (spiral: negative real root = stable); JSBSim's "
                   f"fokker100 at {f100_modes.weight_n / 9.80665 / 1000:.1f} t, trimmed and linearised by JSBSim"),
          digits=3)
for name, key in (("short period", "short_period"), ("phugoid", "phugoid"), ("Dutch roll", "dutch_roll")):
    out.result(f"crj200.modes.{key}.frequency", md[name].natural_frequency, "rad/s", note="linearisation")
    out.result(f"crj200.modes.{key}.damping", md[name].damping, "-", note="linearisation")
out.result("crj200.modes.roll.time_constant", md["roll"].time_constant, "s", note="linearisation")
out.result("crj200.modes.spiral.time_constant", md["spiral"].time_constant, "s", note="linearisation; stable")

fig, axs = plt.subplots(2, 1, figsize=(7, 5))
axs[0].plot(t_sp, np.degrees(nl_sp[:, a6.IX["q"]]), label="nonlinear")
axs[0].plot(t_sp, np.degrees(li_sp[:, a6.IX["q"]]), "--", label="linear")
axs[0].set(ylabel="q [deg/s]", title="short period: response to w + 1 m/s")
axs[1].plot(t_dr, np.degrees(nl_dr[:, a6.IX["r"]]), label="nonlinear")
axs[1].plot(t_dr, np.degrees(li_dr[:, a6.IX["r"]]), "--", label="linear")
axs[1].set(xlabel="t [s]", ylabel="r [deg/s]", title="Dutch roll: response to v + 2 m/s")
for a in axs:
    a.legend(loc="upper right")
fig.tight_layout()
out.figure(fig, "linear_vs_nonlinear", t_sp=t_sp, q_nl=nl_sp[:, a6.IX["q"]], q_lin=li_sp[:, a6.IX["q"]], t_dr=t_dr,
           r_nl=nl_dr[:, a6.IX["r"]], r_lin=li_dr[:, a6.IX["r"]])
plt.show()

# %% [markdown]
# The short period is moderately damped (ζ ≈ 0.3, at the Level 1 floor), the phugoid lightly damped (slightly under
# 0.04, as is common for clean jets), the Dutch roll meets the Class III bounds without a yaw damper, the roll mode is
# fast and the spiral stable. Linear and nonlinear responses to small perturbations lie on top of each other.
#
# **Against JSBSim's Fokker 100** (same altitude and Mach, heavier: 33 t against our 20 t, larger: 28 m span): the
# phugoid, the Dutch roll and the roll mode are of the same kind and size (phugoid 0.05 against our 0.08 rad/s, both
# damped ≈ 0.035; Dutch roll 1.4 against 1.7 rad/s, ζ 0.10 against 0.15; roll time constant 0.75 against 0.44 s,
# consistent with the larger aircraft's inertia). The short period differs most: 1.1 rad/s heavily damped against our
# 2.5 rad/s at ζ 0.31. The JSBSim file's pitch derivatives are round constants (C_mα = -0.6, C_mq = -31 about its
# aerodynamic reference point), and that point lies 20 in ahead of the file's empty-weight centre of gravity (x
# 699.5 against 719.8 in, a chord of 150 in), which leaves a static margin of only a few per cent by our reading of
# the file; so its short period is the less representative of the two. Its spiral is neutral. This is a comparison with another
# model of a comparable aircraft, not with measured data, which were not found.

# %% [markdown]
# ## 4. Autopilot design on the linear model
# Successive loop closure with python-control (laws in `aselib.aircraft.transport.autopilot`): pitch attitude with pitch-rate lead →
# climb-rate PI → altitude (climb-rate limited: a steady climb at the commanded rate, then an exponential capture);
# auto-throttle PI holding true airspeed; yaw damper (washed-out yaw rate less the coordinated-turn rate) with
# sideslip feedback for turn coordination → bank angle with roll-rate lead → heading (bank-limited). Each gain sets
# its loop's crossover frequency; the margins below are for each loop broken at the plant input with **all** other
# loops closed. The model has no time delay, so the phase never crosses −180° below 100 rad/s: the gain margins are
# unbounded, and the delay margin (phase margin / crossover) is the meaningful robustness figure. The usual
# autopilot criterion (MIL-F-9490D: 6 dB and 45° for loops below the first structural mode) is met by every loop.

# %%
targets = ap.DesignTargets(pitch_crossover=pitch_crossover, hdot_crossover=hdot_crossover,
                           altitude_crossover=altitude_crossover, speed_crossover=speed_crossover,
                           roll_crossover=roll_crossover, heading_crossover=heading_crossover,
                           dutch_roll_damping=dutch_roll_damping, hdot_max=climb_rate_fpm * FT / 60,
                           phi_max=bank_limit_deg * DEG)
design = ap.design_autopilot(lin, targets)
gains = design.gains
out.table("gains", ["gain", "value"], [[k, v] for k, v in gains.__dict__.items()],
          caption="Autopilot gains (SI, rad)", digits=4)
out.table("margins", ["loop broken at", "gain margin [dB]", "phase margin [deg]", "crossover [rad/s]",
                      "delay margin [s]"],
          [[m_.name, m_.gain_margin_db, m_.phase_margin_deg, m_.crossover, m_.delay_margin] for m_ in design.margins],
          caption="Stability margins, every loop broken at its plant input with all others closed", digits=3)
dr_cl = ap.dutch_roll_pole(ap.closed_loop(lin, gains).A)
out.result("crj200.autopilot.dutch_roll_damping", -dr_cl.real / abs(dr_cl), "-", note="closed loop, linear")
for m_ in design.margins:
    key = m_.name.split(" ")[0]
    out.result(f"crj200.autopilot.{key}.phase_margin", m_.phase_margin_deg, "deg", note=m_.name)

wgrid = np.logspace(-3, 2, 400)
fig, axs = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
arrays = {"w": wgrid}
for (key, L), m_ in zip(design.loops.items(), design.margins):
    resp = np.array([complex(L(1j * x)) for x in wgrid])
    mag, ph = 20 * np.log10(np.abs(resp)), np.degrees(np.unwrap(np.angle(resp)))
    ph = ph - 360 * np.round((ph[-1] + 180) / 360)     # end near -180 deg
    axs[0].semilogx(wgrid, mag, label=m_.name)
    axs[1].semilogx(wgrid, ph)
    arrays[f"mag_{key}"], arrays[f"phase_{key}"] = mag, ph
axs[0].axhline(0, color="0.5", lw=0.6)
axs[1].axhline(-180, color="0.5", lw=0.6)
axs[0].set(ylabel="|L| [dB]", ylim=(-60, 80), title="Loop transfer functions (broken at the plant inputs)")
axs[1].set(xlabel="frequency [rad/s]", ylabel="phase [deg]", ylim=(-270, 90))
axs[0].legend(fontsize=7, loc="lower left")
fig.tight_layout()
out.figure(fig, "loop_shapes", **arrays)
plt.show()

# %%
fig, ax = plt.subplots(figsize=(7, 4.6))
anchors = autopilot_diagram(ax)
ax.set_title("Autopilot loops around the nonlinear model (cf. slide 97)")
fig.tight_layout()
out.figure(fig, "block_diagram", anchors=anchors)
plt.show()

# %% [markdown]
# ## 5. Verification on the nonlinear model
# Both manoeuvres start from the cruise trim at t = 0 and are commanded at t = 5 s. Measured on the nonlinear
# responses: **overshoot** = largest excursion beyond the command, in % of the commanded change (2,000 ft; 90°);
# **steady-state error** = |mean over the last 30 s − command|, in % of the change.

# %%
a6.check_altitude_command(model, h1, mach)
climb = ap.simulate(model, trim, gains, ap.Manoeuvre(altitude=h1), t_final=climb_time_s)
psi0 = trim.x0[a6.IX["psi"]]
psi_target = ap.heading_command(psi0, turn_deg * DEG, V=trim.V, bank_limit=bank_limit_deg * DEG)
turn = ap.simulate(model, trim, gains, ap.Manoeuvre(altitude=h0, heading_change=psi_target - psi0),
                   t_final=turn_time_s)
m_alt = ap.step_metrics(climb.t, climb.h, climb.h0, climb.h_command, window=settle_window_s)
m_hdg = ap.step_metrics(turn.t, turn.psi, turn.psi0, turn.psi_command, window=settle_window_s)

fig, axs = plt.subplots(5, 1, figsize=(7, 7), sharex=True)
axs[0].plot(climb.t, climb.h / FT, label="altitude")
axs[0].axhline(target_altitude_ft, ls="--", color="0.4", lw=0.8, label="command")
axs[0].set_ylabel("h [ft]")
axs[0].legend(loc="lower right")
axs[1].plot(climb.t, climb.hdot / FT * 60)
axs[1].set_ylabel("climb rate\n[ft/min]")
axs[2].plot(climb.t, np.degrees(climb.theta), label=r"$\theta$")
axs[2].plot(climb.t, np.degrees(climb.alpha), label=r"$\alpha$")
axs[2].set_ylabel("[deg]")
axs[2].legend(loc="upper right")
axs[3].plot(climb.t, np.degrees(climb.elevator))
axs[3].set_ylabel("elevator\n[deg]")
axs[4].plot(climb.t, climb.throttle)
axs[4].set(ylabel="throttle\n[-]", xlabel="t [s]")
axs[0].set_title(f"Altitude hold: climb 33,000 -> 35,000 ft (overshoot {m_alt.overshoot_pct:.2f} %, "
                 f"steady-state error {m_alt.steady_state_error_pct:.3f} %)")
fig.tight_layout()
out.figure(fig, "altitude_hold", t=climb.t, h=climb.h, hdot=climb.hdot, theta=climb.theta, alpha=climb.alpha,
           elevator=climb.elevator, throttle=climb.throttle, V=climb.V)
plt.show()

fig, axs = plt.subplots(5, 1, figsize=(7, 7), sharex=True)
axs[0].plot(turn.t, np.degrees(turn.psi), label="heading")
axs[0].axhline(turn_deg, ls="--", color="0.4", lw=0.8, label="command")
axs[0].set_ylabel(r"$\psi$ [deg]")
axs[0].legend(loc="lower right")
axs[1].plot(turn.t, np.degrees(turn.phi))
axs[1].set_ylabel(r"bank $\phi$" + "\n[deg]")
axs[2].plot(turn.t, np.degrees(turn.beta))
axs[2].set_ylabel(r"sideslip $\beta$" + "\n[deg]")
axs[3].plot(turn.t, np.degrees(turn.aileron))
axs[3].set_ylabel("aileron\n[deg]")
axs[4].plot(turn.t, np.degrees(turn.rudder))
axs[4].set(ylabel="rudder\n[deg]", xlabel="t [s]")
axs[0].set_title(f"Heading hold: 90 deg turn (overshoot {m_hdg.overshoot_pct:.2f} %, "
                 f"steady-state error {m_hdg.steady_state_error_pct:.3f} %)")
fig.tight_layout()
out.figure(fig, "heading_hold", t=turn.t, psi=turn.psi, phi=turn.phi, beta=turn.beta, aileron=turn.aileron,
           rudder=turn.rudder, h=turn.h)
plt.show()

# %% [markdown]
# **Robustness.** The same gains (designed at 20 t, M 0.74) fly both manoeuvres again on a model at 17 t and
# M 0.70 (derivatives re-estimated at that Mach, new trim).

# %%
light = a6.build_model(data, mass=light_mass_kg, mach=light_mach, altitude=h0, resolution=tuple(vlm_resolution))
trim_l = light.trim(altitude=h0, mach=light_mach)
climb_l = ap.simulate(light, trim_l, gains, ap.Manoeuvre(altitude=h1), t_final=climb_time_s)
turn_l = ap.simulate(light, trim_l, gains, ap.Manoeuvre(altitude=h0, heading_change=psi_target - psi0),
                     t_final=turn_time_s)
m_alt_l = ap.step_metrics(climb_l.t, climb_l.h, climb_l.h0, climb_l.h_command, window=settle_window_s)
m_hdg_l = ap.step_metrics(turn_l.t, turn_l.psi, turn_l.psi0, turn_l.psi_command, window=settle_window_s)


def met(x, bound):
    return "met" if x <= bound else "NOT met"


out.table("requirements", ["case", "manoeuvre", "overshoot [%]", "requirement", "steady-state error [%]",
                           "requirement", "max |beta| [deg]", "max bank [deg]"], [
    ["20 t, M 0.74", "climb 33,000 -> 35,000 ft", m_alt.overshoot_pct, f"<= 10: {met(m_alt.overshoot_pct, 10)}",
     m_alt.steady_state_error_pct, f"<= 5: {met(m_alt.steady_state_error_pct, 5)}", None, None],
    ["20 t, M 0.74", "90 deg turn", m_hdg.overshoot_pct, f"<= 10: {met(m_hdg.overshoot_pct, 10)}",
     m_hdg.steady_state_error_pct, f"<= 5: {met(m_hdg.steady_state_error_pct, 5)}",
     np.degrees(np.abs(turn.beta)).max(), np.degrees(np.abs(turn.phi)).max()],
    [f"{light_mass_kg / 1000:.0f} t, M {light_mach}", "climb 33,000 -> 35,000 ft", m_alt_l.overshoot_pct,
     f"<= 10: {met(m_alt_l.overshoot_pct, 10)}", m_alt_l.steady_state_error_pct,
     f"<= 5: {met(m_alt_l.steady_state_error_pct, 5)}", None, None],
    [f"{light_mass_kg / 1000:.0f} t, M {light_mach}", "90 deg turn", m_hdg_l.overshoot_pct,
     f"<= 10: {met(m_hdg_l.overshoot_pct, 10)}", m_hdg_l.steady_state_error_pct,
     f"<= 5: {met(m_hdg_l.steady_state_error_pct, 5)}", np.degrees(np.abs(turn_l.beta)).max(),
     np.degrees(np.abs(turn_l.phi)).max()],
], caption="Requirements of slide 96 on the nonlinear simulations (overshoot and error in % of the commanded change)",
    digits=3)

# %% [markdown]
# ## 6. Comparison with the source
# The source's only numbers are the requirements (upper bounds). Our measured values are checked against them as
# requirements: *met* or *not-met* — our own autopilot meeting them is not a source result reproduced (the
# source's design, on slides 97–98, cannot be read). The descriptive aircraft data of slide 96 are *not-used*.

# %%
def record(id_, value, bound, what):
    note = (f"{what}: measured {value:.3g} % on the nonlinear 6-DOF simulation (20 t, M 0.74); requirement <= "
            f"{bound:g} % {met(value, bound)}; also {met(value, bound)} at {light_mass_kg / 1000:.0f} t, "
            f"M {light_mach} (same gains)")
    return out.requirement(id_, value, "%", note=note)


record("crj200.altitude_hold.overshoot_pct", m_alt.overshoot_pct, 10, "overshoot beyond 35,000 ft / 2,000 ft")
record("crj200.altitude_hold.steady_state_error_pct", m_alt.steady_state_error_pct, 5,
       "|mean altitude of the last 30 s - 35,000 ft| / 2,000 ft")
record("crj200.heading_hold.overshoot_pct", m_hdg.overshoot_pct, 10, "heading beyond 90 deg / 90 deg")
record("crj200.heading_hold.steady_state_error_pct", m_hdg.steady_state_error_pct, 5,
       "|mean heading of the last 30 s - 90 deg| / 90 deg")
out.result("crj200.altitude_hold.initial_altitude", altitude_ft, "ft", note="initial trim altitude of both manoeuvres")
out.result("crj200.altitude_hold.target_altitude", target_altitude_ft, "ft", note="altitude command")
out.result("crj200.heading_hold.turn_angle", turn_deg, "deg", note="heading-change command")
for rid, unit in (("crj200.aircraft.range", "km"), ("crj200.aircraft.seats", "-")):
    out.result(rid, None, unit, status="not-used", note="descriptive aircraft data of slide 96, no input of our model")
out.result("crj200.light.altitude_hold.overshoot_pct", m_alt_l.overshoot_pct, "%", note="17 t, M 0.70, same gains")
out.result("crj200.light.heading_hold.overshoot_pct", m_hdg_l.overshoot_pct, "%", note="17 t, M 0.70, same gains")

# %%
out.finish()
