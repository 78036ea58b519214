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
# # 09 — LQR vibration control and gust alleviation of a very flexible blended-wing-body (the thesis)
#
# **Reproduced**: P. A. Chiego, *Vibration Control and Gust Alleviation of Highly Flexible Blended-Wing-Body
# Aircraft*, M.S. thesis, The University of Alabama: sec. 2.1 (strain-based beam coupled with the rigid body
# and Peters inflow, eq. 2.4–2.22), sec. 2.1.6 (trim at 6096 m, root locus 100 → 125 m/s, figures
# 2.6–2.7), sec. 2.2 (LQR, eq. 2.23–2.31), sec. 2.1.7 (1-cos and Dryden gusts) and the cases of chapter 3.
#
# **The source's claims**: trim at 90, 110, 120 m/s; the coupled bending modes become unstable at 112 m/s while
# phugoid and short period stay stable; an LQR on strains and strain rates cuts the pitch oscillations (7 → 3
# periods in 4 s at 90 m/s, 11 → 5 at 110 m/s), the root bending moment (by ~100 N m at 90 m/s, by an order of
# magnitude at 120 m/s), with elevon swings of ±4 to ±8 deg; the open loop at 120 m/s departs (pitch → −90 deg
# within 10 s); the controller fails at 125 m/s.
#
# **How, and what is assumed where the source is silent**:
# * The aircraft is Su & Cesnik's BWB (J. Aircraft 47(5), 2010; data transcribed via AeroBeams.jl,
#   `data/09_bwb_lqr_model.yaml`, right half). **Symmetric half model**: the right half's strain-based beam is
#   clamped at the centreline to a body frame that moves in the plane of symmetry (forward and vertical velocity,
#   pitch rate, pitch angle; no quaternion needed); all the thesis's cases are symmetric. The whole aircraft (both
#   halves, six degrees of freedom, quaternion attitude) is built from the same file to check that, and for its
#   antisymmetric modes (sections below). Gravity, thrust (along
#   the body axis through the centreline reference point: the thrust line is not published) and strip
#   aerodynamics with Peters inflow (`aselib.aero.strip`) and the elevon. Extension strains are held rigid
#   (EA ~ 1e8 N). Constant density at 6096 m.
# * Stiffness-proportional structural damping C = c K (parameter below; the source is silent). Without it the
#   edgewise modes and the highest torsion modes sit at zero damping to round-off and make "first unstable root"
#   meaningless.
# * **Time responses come from the nonlinear model** (`aselib.aircraft.bwb.simulation`): the ROS2 Rosenbrock W-method
#   on a fixed 2.5 ms grid with the closed-loop linearisation as its matrix, recomputed after large motion (the
#   stiff high bending and torsion modes are damped out, not resolved), the independent runs split into a few
#   lockstep batches that run in parallel processes, as the sweeps do (`aselib.pipeline.sweep`: one pool of
#   processes, started once for all of them; a case's response does not depend on the split or on where it runs),
#   the LQR in the loop
#   with the elevon command clipped at ±30 deg about trim and a 20 ms first-order elevon servo (assumptions: the
#   thesis prints no limit and models no actuator; without a servo the LQR loop has a 3e5 rad/s pole and a clipped
#   elevon turns it into a bang-bang loop that fixed-step integration does not follow; with it the closed-loop
#   stability is unchanged, table below). The linear model's responses, with the same servo, are drawn beside them.
# * The Dryden gust is lagged over one wing-chord transit (0.549 m / V) before it reaches the strips: the Dryden
#   vertical filter's rate is white noise, so the gust-rate (apparent-mass) input would otherwise grow as the step
#   shrinks (a stand-in for gust penetration, which strip theory with a chord-uniform gust leaves out).
# * **The section of a swept member: the peers' convention** (data file keys `strip_section` and
#   `chord_direction`). Both published codes of this aircraft formulate the strips so, and this notebook adopts it
#   by default: AeroBeams.jl (L. G. P. dos Santos, open Julia code, `create_BWB`, src/Aerodynamics.jl and
#   src/AeroProperties.jl, the versions whose documented BWB flutter example, docs/src/literate/BWBflutter.md, finds
#   132.5 m/s at sea level beside UM/NAST's 137.7 m/s) resolves each strip in a basis W, the beam basis yawed by the
#   sweep: the section **pitches about the axis normal to the flight direction** (a swept wing's bending-slope rate
#   pitches it, its moment acts about that axis), the tabulated chord is **streamwise** (per unit beam length the
#   loads 1/2 rho U^2 c cos^2(sweep) [c_t, c_n, c c_m], the independence principle, sweep from the members' key points:
#   30.0 deg on the wing, 8.2 deg forward on the body), and cm0, the elevon and cd0 are the streamwise section's
#   (`aselib.aero.strip.FlowNormalStrips`). UM/NAST (2024 version, its trim tables shipped with AeroBeams.jl) trims
#   this aircraft as that formulation does (table `peers_trim`). The section normal to the reference line pitching
#   about it (Chiego's w frame, sec. 2.1.1; this notebook's default before) is the named comparison case
#   `beam_normal`, and the chord read normal to the beam (AeroBeams' later versions, 118.1 m/s) the case
#   `chord_normal`; what each choice moves is computed below. Structural damping is not part of the convention: the
#   two peers differ (AeroBeams' example none, UM/NAST 5e-4 s read off its eigenvalue table), ours stays the stated
#   assumption between them, and UM/NAST's value is a case of the gap study.
# * The one calibration: the factor on the wing's flat-bending rigidity (Chiego's "larger flat bending rigidity"
#   is not printed), chosen so that the bending instability appears at 112 m/s, if the factor can do it.
# * **Two scenarios.** The headline keeps the thesis's 6096 m. The second, named `sea_level`, tests the hypothesis
#   that the thesis's root locus used sea-level density (its 112 m/s at 6096 m is 82 m/s equivalent airspeed,
#   below every published number for this aircraft): the factor is calibrated to 112 m/s at sea level and the
#   thesis's cases are flown there too, with every claim of the thesis a row in both scenarios.
# * LQR: Bryson's rule on strains and strain rates only (zero weight on the rigid-body and inflow states), the
#   elevon as the control (thrust held at trim). The gain of the full model's Riccati solution uses all states; a
#   gain restricted to strains (the structural-subsystem design, the literal reading of eq. 2.26) is also computed,
#   shown to destabilise this model and diagnosed (which root, which path); the output-feedback designs on strains
#   and strain rates tried instead are the LQ-optimal static output feedback (Levine & Athans 1970) and an LQG
#   (the full-state gain on a Kalman estimate from strain and strain-rate measurements).
# * Gusts: 1-cos of eq. 2.32 read as a 25 m gust **length** (not 25 chords, not a 25 m radius), peak 3.6 m/s,
#   uniform along the span, its leading edge 18 m ahead of the centreline reference point at t = 0, frozen (each
#   strip meets it at its own fore-aft position). Dryden: the MIL-spec vertical spectrum (the thesis's eq. 2.33 is
#   garbled), sigma_w = 6 m/s, L_w = 533.4 m (MIL-F-8785C above 2000 ft), a fixed seed.

# %% tags=["parameters"]
altitude_m = 6096.0                   # trim altitude (thesis sec. 2.1.6)
n_inflow = 4                          # Peters inflow states per strip (modest: run time)
structural_damping_s = 1.0e-4         # stiffness-proportional damping C = c K (assumption: source silent)
calibration_factors = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0]   # wing EI_flat factors swept for the instability speed
calibration_search_speeds = [110.0, 135.0, 160.0, 185.0, 210.0]   # grid (m/s) on which the instability is sought
calibration_xtol = 0.2                # m/s, refinement of each instability speed
target_instability_speed = 112.0      # m/s (thesis sec. 2.1.6)
validation_search_speeds = [100.0, 125.0, 150.0]  # m/s, sea-level grid of the UM/NAST validation point
peer_gap_cases = ["baseline", "inflow_6", "inflow_8", "damping_3e-5", "damping_umnast", "no_gravity",
                  "section_coefficients", "flow_normal_pitch", "flow_normal", "flow_normal+inflow_6",
                  "flow_normal+damping_umnast", "flow_normal+inflow_6+damping_umnast"]   # peers.GAP_CASES
peer_gap_search_speeds = [100.0, 125.0, 150.0, 175.0]   # m/s, grid of the gap study
peer_trim_speeds = [80.0, 100.0, 130.0, 160.0]           # m/s, trims compared with UM/NAST's
sensitivity_cases = [["beam_normal"], ["outer_elevon"], ["prandtl_glauert"], ["chord_normal"],   # one assumption
                     ["cm0_zero"], ["sea_level", "prandtl_glauert"]]   # per case (~10 s each; variants.CHANGES)
sea_level_changes = ["sea_level", "chord_normal"]  # scenario 'sea_level' (see the scenario's section for the chord)
sea_level_factors = [2.5, 3.0, 3.5, 4.0]          # wing EI_flat factors swept at sea level
sea_level_streamwise_factors = [2.0, 4.0, 6.0]    # the same sweep with the streamwise chord (shown: out of reach)
sea_level_search_speeds = [90.0, 105.0, 120.0, 135.0, 150.0]   # m/s
sea_level_root_locus_speeds = [100.0, 105.0, 110.0, 112.5, 115.0, 120.0, 125.0]
sensitivity_xtol = 0.5                # m/s, refinement of the sensitivity instability speeds
trim_speeds = [90.0, 110.0, 120.0, 125.0]           # m/s
root_locus_speeds = [100.0, 102.5, 105.0, 107.5, 110.0, 112.5, 115.0, 117.5, 120.0, 122.5, 125.0]
lqr_speeds = [110.0, 120.0, 125.0]    # closed-loop eigenvalues (thesis sec. 3.3)
bryson_max_strain = 0.01              # 1/m (curvatures, twist rate): Bryson's rule start (assumption)
bryson_max_strain_rate = 0.1          # 1/(m s)
bryson_max_elevon_deg = 10.0          # deg
q_weight = 1.0                        # Q scale of all cases but Dryden 90 m/s (thesis sec. 3.2.1: '12 compared to 1')
q_weight_dryden_90 = 12.0             # Q scale of the Dryden 90 m/s case
gust_speeds = [90.0, 110.0, 120.0]    # m/s
gust_length_m = 25.0                  # eq. 2.32 read as a 25 m gust length
gust_amplitude = 3.6                  # m/s, w_o
gust_offset_m = 18.0                  # m ahead at t = 0
dryden_sigma_w = 6.0                  # m/s
dryden_seed = 9                       # fixed seed of the Dryden series
t_end = 10.0                          # s
dt = 0.0025                           # s, step of the nonlinear (ROS2) and linear (zero-order hold) responses
elevon_limit_deg = 30.0               # deg, elevon travel about trim in the nonlinear runs (assumption: not printed)
elevon_servo_s = 0.02                 # s, first-order elevon servo in the nonlinear runs (assumption: thesis has none)
dryden_penetration_chord_m = 0.549    # m, gust lagged over one chord transit (the raw Dryden rate is white noise)
nogust_pitch_rate_deg_s = 1.0         # deg/s, initial pitch-rate disturbance of the no-gust runs (assumption)
departure_pitch_deg = 60.0            # deg, pitch deviation taken as loss of control ('pitch to -90 deg')
check_window_s = 1.0                  # s, window of the half-step integration check
twin_strain_rate = 1e-12              # 1/(m s), initial strain-rate change of the round-off twins of the Dryden runs
period_window = 4.0                   # s (thesis: 'in the first four seconds')
roll_kick_rate_deg_s = 2.0            # deg/s, initial roll rate of the whole-aircraft run (assumption: a small kick)
roll_kick_duration_s = 10.0           # s
roll_kick_step_s = 0.005              # s, ROS2 step of that run
simulation_batches = 4                # lockstep batches of the nonlinear runs, run in parallel (speed only)

# %%
import time

import matplotlib.pyplot as plt
import numpy as np

from aselib.aircraft.bwb import analysis as bwa
from aselib.aircraft.bwb import flight as ff
from aselib.aircraft.bwb import simulation as fsim
from aselib.aircraft.bwb import thesis_cases as tc
from aselib.aircraft.bwb import whole_aircraft as ff6
from aselib.aircraft.bwb.compiled import CompiledResidual
from aselib.aircraft.bwb.variants import ModelSettings
from aselib.pipeline.compare import PORTABLE_ATOL_SCALE
from aselib.dynamics.gusts import dryden_scales
from aselib.pipeline.outputs import DATA_DIR, NotebookOutputs
from aselib.pipeline.sweep import WorkerPool

out = NotebookOutputs("09_bwb_lqr")
SWEEPS = WorkerPool()          # the processes of every sweep below, started once (none on a single core)
MODEL = DATA_DIR / "09_bwb_lqr_model.yaml"
DATA = ff.load_model_data(MODEL)
clock = time.perf_counter()
HEADLINE = ModelSettings(altitude_m, n_inflow=n_inflow, stiffness_damping=structural_damping_s)
SEA_LEVEL = ModelSettings(altitude_m, n_inflow=n_inflow, stiffness_damping=structural_damping_s,
                          changes=tuple(sea_level_changes))


def build(factor, settings=HEADLINE):
    return settings.with_factor(factor).build(DATA)


for key, value, unit in [("bwb.trim.altitude", altitude_m, "m"), ("bwb.root_locus.speed_min", root_locus_speeds[0], "m/s"),
                         ("bwb.root_locus.speed_max", root_locus_speeds[-1], "m/s"),
                         ("bwb.gust.discrete.length", gust_length_m, "m"),
                         ("bwb.gust.discrete.amplitude", gust_amplitude, "m/s"),
                         ("bwb.gust.discrete.offset", gust_offset_m, "m"),
                         ("bwb.gust.dryden.sigma_w", dryden_sigma_w, "m/s"),
                         ("bwb.lqr.q_weight.dryden_90", q_weight_dryden_90, "-"),
                         ("bwb.lqr.q_weight.other_cases", q_weight, "-"),
                         ("bwb.analysis.period_count_window", period_window, "s"),
                         ("bwb.robustness.speed_125", 125.0, "m/s")]:
    out.result(key, value, unit, note="used as printed")

# %% [markdown]
# ## The model: mass and free-free vibration
# Reference frequencies: the UM/NAST (2024 version) eigenvalues of the same BWB, published as reference data of the
# open AeroBeams.jl code (`test/referenceData/BWB/freqs.txt`, in Hz, full aircraft at sea level, in flight at
# 30 m/s, so with aerodynamics; our modes are in vacuo). UM/NAST lists 3.256, 7.893, 14.779 Hz (and 40.1 Hz) where
# our symmetric half model has 3.18, 7.89, 14.73 and 39.95 Hz; its 4.995, 13.840 and 17.894 Hz modes have no
# counterpart here and are read as antisymmetric. The structural transcription (stiffness, mass, point masses) is
# thereby checked to about 2 % (the first mode, which is lowered by the aerodynamics at 30 m/s, 2.4 %).

# %%
base = build(1.0)
modes = base.free_free_modes(n_modes=9)
out.result("bwb.model.total_mass", base.total_mass(), "kg",
           note="whole aircraft, twice the half model (Su & Cesnik data via AeroBeams.jl)")
out.result("bwb.model.n_rigid_modes_symmetric", modes.n_rigid, "-", note="fore-aft, plunge, pitch")
# the rigid-body "frequencies" are round-off (1e-5 rad/s, machine-dependent): tabled as exactly zero
freqs = np.where(np.arange(len(modes.frequencies)) < modes.n_rigid, 0.0, modes.frequencies)
rows = [[i + 1, f, f / (2 * np.pi)] for i, f in enumerate(freqs)]
out.table("free_free_frequencies", ["mode", "omega (rad/s)", "f (Hz)"], rows,
          caption="Free-free symmetric modes in vacuo, unmodified Su & Cesnik stiffness (extension rigid)")
for i in range(3):
    out.result(f"bwb.model.free_free_mode_{i + 1}_hz", modes.frequencies[3 + i] / (2 * np.pi), "Hz",
               note="first flexible symmetric modes, factor 1")

# %% [markdown]
# ## The whole aircraft in six degrees of freedom
# The thesis's cases are all symmetric, so the analyses below use the half model. The whole aircraft, both halves
# (the left one the mirror image of the right: `aselib.aircraft.bwb.whole_aircraft`), free in all six rigid-body degrees of
# freedom with a quaternion attitude, is built from the same file. In vacuo it has six rigid-body modes, repeats
# every symmetric frequency of the half model, and adds the antisymmetric modes, which UM/NAST puts at 4.995,
# 13.840 and 17.894 Hz (same reference as above): this checks the mirror image (frames, strip and control signs).

# %%
UM_NAST_ANTISYMMETRIC_HZ = [4.995, 13.840, 17.894]     # AeroBeams.jl test/referenceData/BWB/freqs.txt
whole_base = HEADLINE.build(DATA, cls=ff6.FlexibleAircraft6DOF)
whole_modes = whole_base.free_free_modes(n_modes=14)
out.result("bwb.model.n_rigid_modes_whole", whole_modes.n_rigid, "-", note="whole aircraft, both halves, 6 DOF")
elastic = whole_modes.frequencies[whole_modes.n_rigid:] / (2 * np.pi)
symmetric_hz = modes.frequencies[modes.n_rigid:] / (2 * np.pi)
is_symmetric = bwa.match_eigenvalues(symmetric_hz, elastic, rtol=1e-6).matched
antisymmetric_hz = [f for f, sym in zip(elastic, is_symmetric) if not sym]
rows, k = [], 0
for i, (f, sym) in enumerate(zip(elastic, is_symmetric)):
    ref = "" if sym or k >= len(UM_NAST_ANTISYMMETRIC_HZ) else UM_NAST_ANTISYMMETRIC_HZ[k]
    k += 0 if sym else 1
    rows.append([i + 1, f, "symmetric (= half model)" if sym else "antisymmetric", ref])
out.table("free_free_whole_aircraft", ["elastic mode", "f (Hz)", "symmetry", "UM/NAST (Hz)"], rows,
          caption="Free-free modes of the whole aircraft in vacuo (six rigid-body modes at zero not listed)")
for i, (f, ref) in enumerate(zip(antisymmetric_hz, UM_NAST_ANTISYMMETRIC_HZ)):
    out.result(f"bwb.model.antisymmetric_mode_{i + 1}_hz", f, "Hz",
               note=f"UM/NAST {ref:g} Hz (in flight at 30 m/s); ours in vacuo, {100 * (f / ref - 1):+.1f} %")

# %% [markdown]
# ## Calibration: the wing flat-bending factor against the 112 m/s instability
# For each factor the first speed at which an oscillatory root (|Im| > 1 rad/s) enters the right half plane is
# found on a grid and refined by Brent's method (each point a Newton trim and an exact linearisation).
# The stability sweeps of this notebook (these searches, the validation, gap and sensitivity studies, the root loci)
# evaluate the residual and its complex-step Jacobians by the compiled kernel (`aselib.aircraft.bwb.compiled`), the
# same equations as the numpy statement of the model to round-off (1e-11; the speeds found agree to about 1e-8 m/s,
# tests) and about four times faster; the trims and linear models from which the LQR designs and the nonlinear runs
# start are the numpy reference's, as before (the Dryden closed-loop runs follow their round-off).

# %%
cal = ff.calibrate_flat_bending(build, calibration_factors, target_instability_speed, calibration_search_speeds,
                                xtol=calibration_xtol, mapper=SWEEPS.map,     # the factors in parallel processes
                                make_evaluator=CompiledResidual)
fig, ax = plt.subplots(figsize=(7, 4.2))
ax.plot(cal.factors, cal.speeds, "o-", label="instability speed (ours)")
ax.axhline(target_instability_speed, color="k", ls="--", lw=1, label="thesis: 112 m/s")
ax.set_xlabel("factor on the wing flat-bending rigidity EI_flat")
ax.set_ylabel("instability speed (m/s) at 6096 m")
ax.legend()
ax.set_title("Calibration sweep")
out.figure(fig, "calibration_instability_speed", factor=cal.factors, speed=cal.speeds, frequency=cal.frequencies)
plt.show()
CLAIM_NAMES = tc.THESIS_CLAIMS
out.calibration("wing EI_flat factor", fitted_to="bwb.flutter_speed (thesis sec. 2.1.6, 112 m/s): the factor "
                "nearest the target when it is out of reach",
                affects=["bwb.discrete.*", "bwb.dryden.*", "bwb.nogust.speed_120.root_moment_reduction_factor",
                         "bwb.elevator_jump.*"] + [f"bwb.claim.{name}" for name in CLAIM_NAMES],
                note="every result of the headline below depends on the chosen stiffness factor")
factor = cal.factor
model = build(factor)
# the chosen model's instability speed by the numpy reference (it sets the speeds of the scaled runs below, which
# start from the reference's trims); the sweep's compiled search found it to round-off
U_f, w_f = ff.instability_speed_search(model, calibration_search_speeds, xtol=calibration_xtol)
if cal.bracketed:
    out.result("bwb.flutter_speed", U_f, "m/s", status="calibrated", calibrated_by="wing EI_flat factor",
               note=f"wing EI_flat factor {factor:.3g} fitted to it (calibration sweep figure)")
else:
    out.result("bwb.flutter_speed", U_f, "m/s", status="differs",
               note=(f"calibration attempted but out of reach: over factors {cal.factors.min():g}-"
                     f"{cal.factors.max():g} the instability speed stays within {np.nanmin(cal.speeds):.0f}-"
                     f"{np.nanmax(cal.speeds):.0f} m/s; the factor nearest the target ({factor:g}) is used from here "
                     "on. The baseline (factor 1) already flutters above the target (sea-level check against "
                     "UM/NAST below); none of the modelling assumptions tried moves it near the target (sensitivity "
                     "table), and a stiffer wing makes a lower-frequency coupled mode critical instead. Chiego's "
                     "unpublished changes to the model, or another density (scenario sea_level below), remain"))
out.result("bwb.calibration.flat_bending_factor", factor, "-",
           note="used for everything below" + ("" if cal.bracketed else " (nearest the target; target not reached)"))
out.result("bwb.calibration.instability_frequency", w_f, "rad/s", note="critical root at the instability speed")
print(f"factor used: {factor:g}; instability speed {U_f:.1f} m/s at {w_f:.1f} rad/s; "
      f"{time.perf_counter() - clock:.1f} s so far")

# %% [markdown]
# ## Validation of the baseline against UM/NAST and AeroBeams.jl, and why the calibration fails
# **Published references, same data (Su & Cesnik's BWB, factor 1, sea level).** UM/NAST (2024 version) finds the
# flutter speed at **137.7 m/s**, 47.5 rad/s (the reference data shipped with AeroBeams.jl, `test/referenceData/BWB`;
# its crossing mode is the 7.9 Hz one, damping -0.99 1/s at 135 m/s and +0.87 1/s at 140 m/s; its antisymmetric
# modes stay damped to 160 m/s, so a symmetric model can show the first instability). AeroBeams.jl finds
# **132.5 m/s** in the versions that read the chord streamwise (documentation page `BWBflutter`) and **118.1 m/s**,
# 47.9 rad/s, in the later versions that read it normal to the beam (example `eigenAeroelastic/BWBflutter.jl`, which
# reports the 14 % gap to UM/NAST). AeroBeams' BWB aerofoil has the lift slope 2 pi / beta, but `create_BWB` updates
# it with the flight Mach number only when asked (`updateAirfoilParameters`, default false, not set in the
# documented example), so its 132.5 m/s rests on the aerofoil built at Mach 0: 2 pi, as ours. We compute the same
# point with the default (the peers' section, chord streamwise), with the beam-normal section, and with the chord read
# normal to the beam.

# %%
SEA_BASE = ModelSettings(0.0, n_inflow=n_inflow, stiffness_damping=structural_damping_s)
READINGS_SL = {"flow-normal section, chord streamwise (the peers', default)": (),
               "beam-normal section, chord streamwise (the earlier default)": ("beam_normal",),
               "flow-normal section, chord normal to the reference line": ("chord_normal",),
               "beam-normal section, chord normal to the reference line": ("beam_normal", "chord_normal")}
found_sl = dict(zip(READINGS_SL, SWEEPS.map(lambda changes: ff.instability_speed_search(
    build(1.0, SEA_BASE.with_changes(*changes)), validation_search_speeds, xtol=calibration_xtol,
    make_evaluator=CompiledResidual),
    list(READINGS_SL.values()))))
(U_sl, w_sl), (U_sl_b, w_sl_b), (U_sl_n, w_sl_n), (U_sl_bn, w_sl_bn) = found_sl.values()
NORMAL_SL = SEA_BASE.with_changes("chord_normal")
pct = lambda ours, ref: f"{100 * (ours / ref - 1):+.1f} %"
target_met = "met" if abs(U_sl / 132.5 - 1) <= 0.03 else "not met"
out.result("bwb.validation.sea_level_instability_speed", U_sl, "m/s",
           note=f"factor 1, sea level, the peers' section (flow-normal pitch axis, streamwise chord and coefficients, "
                f"the default): AeroBeams.jl 132.5 m/s ({pct(U_sl, 132.5)}; target within 3 % {target_met}), "
                f"UM/NAST 137.7 m/s ({pct(U_sl, 137.7)}); lift slope 2 pi in ours and in AeroBeams' example")
out.result("bwb.validation.sea_level_instability_frequency", w_sl, "rad/s",
           note="critical root; UM/NAST 47.5 rad/s, AeroBeams 47.9 rad/s")
out.result("bwb.validation.sea_level_instability_speed.beam_normal", U_sl_b, "m/s",
           note=f"the comparison case: section normal to the reference line pitching about it (the earlier default), "
                f"chord streamwise: AeroBeams.jl {pct(U_sl_b, 132.5)}, UM/NAST {pct(U_sl_b, 137.7)}")
out.result("bwb.validation.sea_level_instability_speed.chord_normal", U_sl_n, "m/s",
           note=f"the default section with the chord read normal to the reference line: AeroBeams.jl's later "
                f"reading, 118.1 m/s ({pct(U_sl_n, 118.1)}), whose section formulation was not checked; UM/NAST "
                f"{pct(U_sl_n, 137.7)}")
out.result("bwb.validation.sea_level_instability_speed.beam_normal_chord_normal", U_sl_bn, "m/s",
           note=f"beam-normal section, chord read normal: AeroBeams.jl's later 118.1 m/s {pct(U_sl_bn, 118.1)}")
rows = [[name, U, w, 132.5 if "streamwise" in name else 118.1, pct(U, 132.5 if "streamwise" in name else 118.1),
         137.7, pct(U, 137.7)] for name, (U, w) in found_sl.items()]
out.table("peers_sea_level", ["section and reading of the tabulated chord", "ours (m/s)", "ours (rad/s)",
                              "AeroBeams.jl, same chord reading (m/s)", "ours vs AeroBeams", "UM/NAST (m/s)",
                              "ours vs UM/NAST"], rows,
          caption="Sea-level instability of the baseline BWB (factor 1) against the two codes with the same data")
print(f"sea level, factor 1: " + "; ".join(f"{n}: {U:.1f} m/s at {w:.1f} rad/s" for n, (U, w) in found_sl.items())
      + f"; {time.perf_counter() - clock:.1f} s so far")

# %% [markdown]
# ### From the thesis's section to the peers', difference by difference (the gap to UM/NAST)
# With the beam-normal section and the streamwise chord (the earlier default) ours is 0.8 % below AeroBeams.jl and
# 4.5 % below UM/NAST; this study is what led to adopting the peers' section. What the peers publish fixes
# part of the comparison before any run (`data/09_bwb_lqr_peers.yaml`, `aselib.aircraft.bwb.peers`):
# * **Both numbers are interpolations on 5 m/s grids.** UM/NAST's 137.7 m/s is the linear interpolation of its
#   critical mode's real part between 135 m/s (-0.99 1/s) and 140 m/s (+0.87 1/s), a jump after a nearly flat
#   curve (-0.65 at 100 m/s): its table establishes only the bracket 135-140 m/s. AeroBeams.jl's "approximately
#   132.5 m/s" comes from a 30:5:150 m/s sweep.
# * **UM/NAST has structural damping, five times ours.** Its antisymmetric 13.8 Hz mode has the same real part,
#   -1.894 1/s, from 30 to 120 m/s (no aerodynamic damping): a stiffness-proportional damping C = c K with
#   c = 5.0e-4 s (the 7.9 Hz mode at 30 m/s gives the same). Ours is 1e-4 s; AeroBeams' example sets none.
# * **Lift slope**: 2 pi in AeroBeams' example (cell above); Su & Cesnik's "2 pi with compressibility" would
#   lower UM/NAST's speed, not raise it (ours with Prandtl-Glauert: sensitivity table).
# * **The section of a swept member, beyond the chord.** AeroBeams.jl (the versions read) resolves each strip's
#   velocities in a basis W, the beam basis yawed by the sweep, so the section pitches about the axis normal to the
#   flight direction: a swept wing's bending-slope rate pitches it, its moment acts about that axis, and cm0, the
#   elevon and cd0 multiply the streamwise section's dynamic pressure and chord. The beam-normal strips pitch about
#   the beam axis (`FlowNormalStrips`, now the default, is the other formulation, same lift, apparent mass and
#   reduced time otherwise).
#
# Each difference is tested alone on the beam-normal sea-level baseline (factor 1, the change `beam_normal`), then
# the streamwise-section formulation (the default) with the others; the trim (body angle = root angle of attack,
# elevon) is compared with UM/NAST's trim table.

# %%
from aselib.aircraft.bwb import peers

PEER = peers.load_peer_data(DATA_DIR / "09_bwb_lqr_peers.yaml")
um_cross = PEER.umnast_crossing()
c_umnast = PEER.umnast_structural_damping()[PEER.speeds <= 120.0]
out.result("bwb.validation.peers.umnast_crossing_low", um_cross.low, "m/s",
           note=f"UM/NAST's table: critical mode still damped here; its {PEER.umnast_speed:g} m/s is the linear "
                f"interpolation ({um_cross.speed:.2f} m/s recomputed) up to {um_cross.high:g} m/s, unstable there")
out.result("bwb.validation.peers.umnast_crossing_high", um_cross.high, "m/s", note="first unstable sample of UM/NAST")
out.result("bwb.validation.peers.umnast_structural_damping", float(np.median(c_umnast)), "s",
           note=f"c of C = c K implied by UM/NAST's 13.8 Hz antisymmetric mode, 30-120 m/s ({c_umnast.min():.3g}-"
                f"{c_umnast.max():.3g} s); ours {structural_damping_s:g} s")
BEAM_SL = SEA_BASE.with_changes("beam_normal")          # the gap study starts from the beam-normal section
GAP = {r.name: r for r in SWEEPS.map(peers.gap_case_instability,
                                    [(name, BEAM_SL, DATA, peer_gap_search_speeds, calibration_xtol, 130.0,
                                      CompiledResidual)
                                     for name in peer_gap_cases])}
gap_base = GAP["baseline"].speed
um_aoa, um_elev = (float(np.interp(130.0, PEER.speeds, v)) for v in (PEER.trim_aoa_deg, PEER.trim_elevon_deg))
rows = []
for name, r in GAP.items():
    share = (r.speed - gap_base) / (PEER.umnast_speed - gap_base)
    rows.append([peers.GAP_CASES[name].description, r.speed, r.frequency, r.speed - gap_base, 100 * share,
                 pct(r.speed, PEER.umnast_speed), pct(r.speed, PEER.aerobeams_speed), r.trim_aoa_deg,
                 r.trim_elevon_deg])
    out.result("bwb.validation.gap." + name.replace("+", "_with_").replace("-", "_"), r.speed, "m/s",
               note=f"{peers.GAP_CASES[name].description}: {r.speed - gap_base:+.1f} m/s on the baseline, "
                    f"{100 * share:+.0f} % of the gap to UM/NAST; {r.frequency:.1f} rad/s; vs UM/NAST "
                    f"{pct(r.speed, PEER.umnast_speed)} (bracket {um_cross.low:g}-{um_cross.high:g} m/s), vs "
                    f"AeroBeams.jl {pct(r.speed, PEER.aerobeams_speed)}")
rows.append(["UM/NAST 2024 (interpolated; bracket 135-140 m/s)", PEER.umnast_speed, PEER.umnast_frequency, "", "",
             "", "", um_aoa, um_elev])
rows.append(["AeroBeams.jl, streamwise chord (5 m/s grid)", PEER.aerobeams_speed, "", "", "", "", "", "", ""])
out.table("peers_gap", ["case (sea level, factor 1)", "instability (m/s)", "frequency (rad/s)",
                        "change (m/s)", "share of the gap to UM/NAST (%)", "vs UM/NAST", "vs AeroBeams.jl",
                        "trim AoA at 130 m/s (deg)", "trim elevon at 130 m/s (deg)"], rows,
          caption="Each modelling difference tested against the peers (sea level, wing EI_flat factor 1)")
# the trim against UM/NAST's table: the default (the peers' section) and the beam-normal section
models = {"default": build(1.0, SEA_BASE), "beam-normal": build(1.0, BEAM_SL)}
trim_rows, start = [], {k: None for k in models}
for U in peer_trim_speeds[::-1]:
    row = [U, float(np.interp(U, PEER.speeds, PEER.trim_aoa_deg)), float(np.interp(U, PEER.speeds,
                                                                                  PEER.trim_elevon_deg))]
    for k, m in models.items():
        start[k] = m.trim(U, start=start[k])
        row += [np.degrees(start[k].theta), np.degrees(start[k].controls[0])]
    trim_rows.append(row)
out.table("peers_trim", ["speed (m/s)", "UM/NAST AoA (deg)", "UM/NAST elevon (deg)", "default AoA (deg)",
                         "default elevon (deg)", "beam-normal section AoA (deg)", "beam-normal section elevon (deg)"],
          trim_rows[::-1], caption="Sea-level trim against UM/NAST's (root angle of attack = body angle, elevon)")
# ours read as UM/NAST's table is read: the growth of the 40-60 rad/s roots on its 5 m/s grid, interpolated
um_like = peers.GAP_CASES["flow_normal+damping_umnast"].build(BEAM_SL, DATA)
grid = [U for U in PEER.speeds if 125.0 <= U <= 145.0]
growth, start, um_residual = [], None, CompiledResidual(um_like)
for U in grid:
    start = um_like.trim(U, start=start, evaluator=um_residual)
    r = ff.open_loop_roots(um_like, start, um_residual)
    growth.append(float(r.real[(np.abs(r.imag) > 40.0) & (np.abs(r.imag) < 60.0)].max()))
ours_grid = peers.crossing_bracket(grid, growth)
out.result("bwb.validation.gap.umnast_grid_crossing", ours_grid.speed, "m/s",
           note=f"streamwise section and UM/NAST's damping, sampled at UM/NAST's speeds {grid[0]:g}-{grid[-1]:g} m/s "
                f"and interpolated as its 137.7 m/s is: {pct(ours_grid.speed, PEER.umnast_speed)}; bracket "
                f"{ours_grid.low:g}-{ours_grid.high:g} m/s as UM/NAST's; growth (1/s) "
                + ", ".join(f"{g:+.2f} at {U:g}" for U, g in zip(grid, growth)))
print(f"gap study: {len(GAP)} cases; {time.perf_counter() - clock:.1f} s so far")

# %% [markdown]
# **What closes the gap.** AeroBeams.jl's streamwise section (`flow_normal`: pitch about the flow-normal axis and
# the streamwise section's coefficients) moves the beam-normal baseline from 131.5 to 136.0 m/s, 1.2 % below UM/NAST, at
# 48.1 rad/s (UM/NAST 47.5), and puts our trim onto UM/NAST's (table `peers_trim`): the root angle of attack within
# 0.03 deg and the elevon within 0.2 deg at 80-160 m/s, where the beam-normal strips are 0.15-0.4 deg and up to
# 1.1 deg off. Of its two halves, the pitch axis gives the speed (136.3 m/s) but not the trim, the coefficients the elevon
# but not the speed (130.7 m/s): both are needed. UM/NAST's trim thus says it formulates the swept section as
# AeroBeams.jl does, which our beam-normal strips (Chiego's w frame) do not. With it, UM/NAST's own structural
# damping (5.0e-4 s) gives 136.6 m/s at 47.7 rad/s, and our critical mode then has about UM/NAST's real parts at
# its grid speeds (UM/NAST -0.99 1/s at 135 m/s, +0.87 at 140; ours in the note of
# `bwb.validation.gap.umnast_grid_crossing`); read as UM/NAST's table is read, interpolated on its grid, ours
# crosses at that row's value (137.4 m/s in the run of 2026-12-19, 0.2 % below UM/NAST's 137.7 m/s).
# Six inflow states instead of four add about 1-2 m/s (Peters' truncation; 8 states 0.7 m/s on the baseline).
# So the gap to UM/NAST is explained, to within UM/NAST's 135-140 m/s bracket, by the section formulation with its
# damping. On the beam-normal baseline UM/NAST's damping is not a correction but a change of mechanism: the
# baseline's crossing (a weakly destabilised 7.8 Hz mode, growth at most +0.36 1/s near 140 m/s) disappears, and a
# 64 rad/s mode goes unstable at 146.4 m/s. Excluded as explanations: the inflow states alone (+1 m/s at most), the
# lift slope (Prandtl-Glauert lowers it), the elements (16 wing elements: 131.5 m/s, run in this investigation),
# the half model (the whole aircraft's antisymmetric roots stay damped at 125-135 m/s, run in this investigation),
# gravity (both peers trim with it; without it ours is 136.0 m/s by a different trim). Not explained: AeroBeams.jl's
# own 132.5 m/s. The same section formulation puts ours 2.6 % above it, outside its 130-135 m/s grid interval, and
# the differences left between the two (its two-state Wagner indicial aerodynamics, close to Peters with 8 states
# here, and no structural damping) move ours by about 1 m/s each, not 3.5 m/s.
#
# **What is adopted, and what not.** The section formulation, both halves, is the default of this notebook
# (`strip_section: flow_normal` in the model file, with its citation): both peers formulate the swept section so,
# and UM/NAST's trim table tells the two formulations apart. UM/NAST's structural damping is **not** adopted: it is
# a property of UM/NAST's model, not of the section convention; AeroBeams.jl, the code whose 132.5 m/s is the 3 %
# target, sets none; and on the peers' section it moves the instability by about 0.6 m/s (136.0 to 136.6 m/s,
# rows `bwb.validation.gap.flow_normal` and `..._with_damping_umnast`). Ours stays the stated assumption 1e-4 s,
# between the peers' 0 and 5e-4 s (zero itself is no option: the text above the parameters says why), and
# UM/NAST's value remains a case of this table.

# %% [markdown]
# **Sensitivity experiments** (factor 1 unless stated, 6096 m unless stated; first oscillatory root with
# |Im| > 1 rad/s crossing into the right half plane). The cases of the parameter `sensitivity_cases` (names of
# `aselib.aircraft.bwb.variants.CHANGES`, one assumption each) are computed in this run (about 10 s each); further
# changes there ("inflow_6", "inflow_2", "wing_elements_16", "no_wing_point_masses", "half_gravity") were run the
# same way during the investigation of 2026-12-14 under the earlier chord reading and section (0.3-1.6 m/s each): set the
# parameter to rerun them. "no_damping" is not a meaningful case here: without structural damping the edgewise and
# highest torsion modes sit at zero damping to round-off, so the search finds a "growing" root at its first speed.

# %%
search_grid = [90.0, 110.0, 135.0, 160.0, 185.0, 210.0]
# The baseline at 6096 m is the factor-1 point of the calibration sweep, the sea-level ones the validation above.
SENSITIVITY = [("baseline (factor 1, 6096 m)", float(cal.speeds[list(cal.factors).index(1.0)]),
                float(cal.frequencies[list(cal.factors).index(1.0)]), False),
               ("sea level", U_sl, w_sl, True), ("sea level; " + NORMAL_SL.describe(), U_sl_n, w_sl_n, True),
               ("sea level; " + BEAM_SL.describe(), U_sl_b, w_sl_b, True)]
found = SWEEPS.map(lambda changes: ff.instability_speed_search(HEADLINE.with_changes(*changes).build(DATA),
                                                               search_grid, xtol=sensitivity_xtol,
                                                               make_evaluator=CompiledResidual), sensitivity_cases)
SENSITIVITY += [(HEADLINE.with_changes(*changes).describe(), U, w, "sea_level" in changes)
                for changes, (U, w) in zip(sensitivity_cases, found)]
print(f"sensitivity cases done; {time.perf_counter() - clock:.1f} s so far")
base_speed = SENSITIVITY[0][1]
out.table("sensitivity", ["case", "instability speed (m/s)", "change (m/s)", "frequency (rad/s)"],
          [[n, U, U - (U_sl if sea else base_speed), w] for n, U, w, sea in SENSITIVITY],
          caption="First instability of the baseline BWB (factor 1) with one assumption changed "
                  "(sea-level cases against the sea-level baseline)")

# %% [markdown]
# ## Trim for level flight at 6096 m
# Newton on the free strains, the body angle (= angle of attack in level flight), the elevon and the thrust, with
# an exact (complex-step) Jacobian; the residual is the norm of the generalised forces (N, N m).

# %%
trims = {}
start = None
rows = []


def residual_bound(r):
    """Trim residuals are round-off (1e-13..1e-11, machine-dependent): record the bound they satisfy."""
    return 1e-9 if r < 1e-9 else float(r)


for U in trim_speeds:
    start = trims[U] = model.trim(U, start=start)
    tr = trims[U]
    rows.append([U, np.degrees(tr.theta), np.degrees(tr.controls[0]), tr.thrust, model.tip_height(tr.eps),
                 model.root_moment(tr.eps), residual_bound(tr.residual_norm), tr.iterations])
out.table("trim", ["speed (m/s)", "body angle (deg)", "elevon (deg)", "thrust (N)", "tip height (m)",
                   "wing-root moment (N m)", "residual", "Newton iterations"], rows,
          caption=f"Level-flight trim at {altitude_m:g} m (wing EI_flat factor {factor:g})")
for U in (90.0, 110.0, 120.0):
    out.result(f"bwb.trim.speed_{int(U)}", U, "m/s", note="trimmed")
    out.result(f"bwb.trim.speed_{int(U)}.body_angle", np.degrees(trims[U].theta), "deg", note="not printed by the thesis")
    out.result(f"bwb.trim.speed_{int(U)}.elevon", np.degrees(trims[U].controls[0]), "deg", note="not printed")
    out.result(f"bwb.trim.speed_{int(U)}.thrust", trims[U].thrust, "N", note="not printed")
    out.result(f"bwb.trim.speed_{int(U)}.residual", residual_bound(trims[U].residual_norm), "-",
               note="generalised-force norm, as the bound 1e-9 when below it (its exact size is round-off)")
try:
    model.trim(25.0, start=trims[trim_speeds[0]])
except ff.TrimError as exc:
    print("as expected:", exc)

# %% [markdown]
# ### The whole aircraft at 90 m/s: the same trim, and its lateral-directional modes
# Trimmed in wings-level flight, the whole aircraft must reproduce the half model's trim (its lateral forces vanish
# by symmetry), and the half model's eigenvalues must be among its own. The eigenvalues it adds are the
# antisymmetric ones: the lateral-directional flight modes and the antisymmetric elastic modes. The thesis gives no
# lateral results, so these are predictions of the model; the BWB has no vertical tail and the strips give no side
# force, so weak directional stability is to be expected.

# %%
whole = HEADLINE.with_factor(factor).build(DATA, cls=ff6.FlexibleAircraft6DOF)
whole_trim = whole.trim(90.0)
half_trim = trims[90.0]
trim_difference = max(abs(whole_trim.theta / half_trim.theta - 1), abs(whole_trim.thrust / half_trim.thrust - 1),
                      float(np.max(np.abs(whole_trim.controls / half_trim.controls[0] - 1))),
                      float(np.max(np.abs(whole_trim.eps - whole.symmetric_strains(half_trim.eps)))))
out.result("bwb.whole.speed_90.trim_difference", residual_bound(trim_difference), "-",
           note="largest relative difference of body angle, thrust, elevons and strains from the half model's trim "
                "(as the bound 1e-9 when below it: round-off)")
lins = {90.0: model.linearize(half_trim)}           # the half model's linearisation at 90 m/s, used again below
eig_half = lins[90.0].eigenvalues()
whole_lin = whole.linearize(whole_trim)
eig_whole = whole_lin.eigenvalues()
match = bwa.match_eigenvalues(eig_half, eig_whole, rtol=1e-6)
out.result("bwb.whole.speed_90.half_model_eigenvalue_mismatch", residual_bound(match.mismatch), "-",
           note="largest relative distance of a half-model eigenvalue from the whole aircraft's (bound 1e-9)")
lateral, n_neutral = bwa.slow_roots(match.extra)
rows = [[e.real, e.imag, abs(e.imag) / (2 * np.pi), -e.real / abs(e), 2 * np.pi / e.imag if e.imag > 0 else ""]
        for e in lateral]
out.table("whole_aircraft_lateral_roots", ["Re (1/s)", "Im (rad/s)", "f (Hz)", "damping ratio", "period (s)"], rows,
          caption="New slow roots of the whole aircraft at 90 m/s (antisymmetric: lateral-directional flight modes)")
print(f"{n_neutral} more neutral roots (heading, lateral position, quaternion norm); lateral roots:",
      np.round(lateral, 4))
oscillatory = lateral[lateral.imag > 0.3]
if len(oscillatory):
    dutch = oscillatory[np.argmin(np.abs(oscillatory))]
    out.result("bwb.whole.speed_90.dutch_roll_real", dutch.real, "1/s",
               note="the slow oscillatory antisymmetric root (Dutch-roll-like); prediction, thesis silent")
    out.result("bwb.whole.speed_90.dutch_roll_frequency", dutch.imag, "rad/s", note="prediction, thesis silent")

# %% [markdown]
# The same motion in the nonlinear model: an initial roll rate (open loop, the parameters cell), integrated by
# `aselib.aircraft.bwb.simulation` as the symmetric runs below are. Bank is the inclination of the right-wing axis
# (right wing down negative), heading the yaw of the forward axis (nose left positive), sideslip the angle of the
# velocity of B from its forward axis (velocity to the right positive).

# %%
t_roll = np.arange(0.0, roll_kick_duration_s + roll_kick_step_s / 2, roll_kick_step_s)
kick = np.zeros(whole.nx)
kick[whole.index["beta"].start + 4] = np.radians(roll_kick_rate_deg_s)        # w_y: roll rate about y_B
roll_run = fsim.simulate(whole, [fsim.GustCase(whole_lin, dx0=kick, name="roll kick 90 m/s")], t_roll)[0]
R_roll = whole.body_rotation(roll_run.x)
bank = np.degrees(np.arcsin(R_roll[:, 2, 0]))
heading = np.degrees(np.arctan2(-R_roll[:, 0, 1], R_roll[:, 1, 1]))
beta_roll = roll_run.x[:, whole.index["beta"]]
sideslip = np.degrees(np.arctan2(beta_roll[:, 0], beta_roll[:, 1]))
tip_z = {side: whole.beam.kinematics(whole.full_strains(roll_run.x[:, whole.index["q"]]),
                                     stations=[whole.beam.node(member, len(whole.beam.member_elements[member]))]
                                     ).H[:, 0, 2, 3] for side, member in (("right", "wing"), ("left", "wing_left"))}
fig, axes = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
axes[0, 0].plot(t_roll, bank)
axes[0, 0].set_ylabel("bank (deg)")
axes[0, 1].plot(t_roll, heading)
axes[0, 1].set_ylabel("heading (deg)")
axes[1, 0].plot(t_roll, sideslip)
axes[1, 0].set_ylabel("sideslip (deg)")
for side, z in tip_z.items():
    axes[1, 1].plot(t_roll, z - z[0], label=f"{side} tip")
axes[1, 1].set_ylabel("tip height in B, change (m)")
axes[1, 1].legend(fontsize=8)
for ax in axes[1]:
    ax.set_xlabel("time (s)")
fig.suptitle(f"Whole aircraft, 90 m/s, open loop: initial roll rate {roll_kick_rate_deg_s:g} deg/s")
fig.tight_layout()
out.figure(fig, "whole_aircraft_roll_kick", t=t_roll, bank_deg=bank, heading_deg=heading, sideslip_deg=sideslip,
           right_tip=tip_z["right"] - tip_z["right"][0], left_tip=tip_z["left"] - tip_z["left"][0])
plt.show()
out.result("bwb.whole.speed_90.roll_kick.min_bank", float(bank.min()), "deg",
           note=f"nonlinear, open loop, {roll_kick_rate_deg_s:g} deg/s initial roll rate, {roll_kick_duration_s:g} s")
print(f"roll kick: bank {bank.min():.2f} to {bank.max():.2f} deg, heading {heading.min():.2f} to "
      f"{heading.max():.2f} deg, {roll_run.jacobian_refreshes} matrix refreshes; "
      f"{time.perf_counter() - clock:.1f} s so far")

# %% [markdown]
# ## Root locus 100 → 125 m/s (thesis figures 2.6–2.7)

# %%
rl = ff.root_locus(model, root_locus_speeds, trim_start=trims[110.0], make_evaluator=CompiledResidual)
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7, 4.2))
cmap = plt.get_cmap("viridis")
for k, (U, r) in enumerate(zip(rl.speeds, rl.roots)):
    c = cmap(k / max(1, len(rl.speeds) - 1))
    sel = (np.abs(r.imag) < 60) & (r.real > -8) & (np.abs(r) > 1e-8)
    marker = "^" if k == 0 else ("s" if k == len(rl.speeds) - 1 else ".")
    for ax in (ax1, ax2):
        ax.plot(r.real[sel], r.imag[sel], marker, color=c, ms=5 if marker != "." else 3)
ax1.set_xlim(-8, 1)
ax1.set_ylim(0, 60)
ax1.set_title("roots, |Im| < 60 rad/s")
ax2.set_xlim(-3, 0.3)
ax2.set_ylim(0, 25)
ax2.set_title("zoom: phugoid, short period/1st bending")
for ax in (ax1, ax2):
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel("real (1/s)")
ax1.set_ylabel("imag (rad/s)")
fig.suptitle("100 m/s (triangle) to 125 m/s (square)")
fig.tight_layout()
allr = np.concatenate([bwa.sorted_roots(r) for r in rl.roots])
spd = np.concatenate([np.full(len(r), U) for U, r in zip(rl.speeds, rl.roots)])
out.figure(fig, "root_locus", speed=spd, real=allr.real, imag=allr.imag)
plt.show()
locus = [bwa.locus_point(U, r, max_frequency=60.0) for U, r in zip(rl.speeds, rl.roots)]
slow_rows = [[p.speed, p.slow_max_real, p.slow_max_imag, p.oscillatory_max_real, p.oscillatory_frequency]
             for p in locus]
out.table("root_locus_summary", ["speed (m/s)", "max Re slow roots (1/s)", "phugoid |Im| (rad/s)",
                                 "max Re |Im|>1 (1/s)", "its |Im| (rad/s)"], slow_rows,
          caption="Slow (phugoid) roots and the least damped oscillatory root below 60 rad/s")

# %% [markdown]
# ## LQR on strains and strain rates (thesis eq. 2.23–2.31)

# %%
max_el = np.radians(bryson_max_elevon_deg)
lqrs, rows = {}, []
for U in sorted(set(lqr_speeds) | set(gust_speeds)):
    if U not in lins:
        lins[U] = model.linearize(trims[U] if U in trims else model.trim(U, start=trims[110.0]))
    lqrs[U] = ff.strain_lqr(lins[U], bryson_max_strain, bryson_max_strain_rate, max_el, q_weight=q_weight)
studies, start = {}, None
for U in lqr_speeds:          # the output-feedback design at each speed starts from the one before (continuation)
    studies[U] = bwa.closed_loop_study(lins[U], bryson_max_strain, bryson_max_strain_rate, max_el, q_weight=q_weight,
                                       actuator_time=elevon_servo_s, output_feedback_start=start)
    start = studies[U].output_feedback_gain if studies[U].output_feedback_gain is not None else start
    out.result(f"bwb.lqr.speed_{int(U)}.closed_loop_max_real", studies[U].lqr, "1/s",
               note="largest real part, full-state LQR with strain-only weights")
    out.result(f"bwb.lqr.speed_{int(U)}.strain_only_max_real", studies[U].strain_only, "1/s",
               note="the LQR of eq. 2.26 read literally (designed on strains and strain rates, root clamped)")
    if studies[U].output_feedback is not None:
        out.result(f"bwb.lqr.speed_{int(U)}.output_feedback_max_real", studies[U].output_feedback, "1/s",
                   note="LQ-optimal static output feedback on strains and strain rates, designed on the whole model")
    if studies[U].lqg is not None:
        out.result(f"bwb.lqr.speed_{int(U)}.lqg_max_real", studies[U].lqg, "1/s",
                   note="full-state gain on a Kalman estimate from strain and strain-rate measurements")
out.table("closed_loop", list(bwa.ClosedLoopStudy.COLUMNS), [studies[U].row() for U in lqr_speeds],
          caption=f"Largest real part of the eigenvalues (altitude integrator excluded), {altitude_m:g} m")
out.table("strain_only_diagnosis", ["speed (m/s)"] + list(bwa.StrainFeedbackDiagnosis.COLUMNS),
          [[U] + studies[U].diagnosis.row() for U in lqr_speeds],
          caption="The strain-only LQR (eq. 2.26) on the free aircraft: its most unstable root, where that root's "
                  "motion is (eigenvector share per state group), and the loop recomputed with parts held")
fig, ax = plt.subplots(figsize=(7, 4.2))
for U, m_ in zip(lqr_speeds, ["o", "s", "^"]):
    e = np.linalg.eigvals(ff.closed_loop_matrix(lins[U], lqrs[U]))
    e = e[(np.abs(e.imag) < 60) & (e.real > -15)]
    ax.plot(e.real, e.imag, m_, mfc="none", label=f"closed loop {U:g} m/s")
    e = lins[U].eigenvalues()
    e = e[(np.abs(e.imag) < 60) & (e.real > -15)]
    ax.plot(e.real, e.imag, ".", color="0.5")
ax.plot([], [], ".", color="0.5", label="open loop")
ax.axvline(0, color="k", lw=0.8)
ax.set_xlabel("real (1/s)")
ax.set_ylabel("imag (rad/s)")
ax.legend()
allc = np.concatenate([bwa.sorted_roots(np.linalg.eigvals(ff.closed_loop_matrix(lins[U], lqrs[U]))) for U in lqr_speeds])
out.figure(fig, "closed_loop_eigenvalues", real=allc.real, imag=allc.imag)
plt.show()

# %% [markdown]
# ## Nonlinear simulations, open vs closed loop (thesis ch. 3)
# Deviations from trim. Outputs: plunge (altitude change), pitch, vertical tip displacement relative to the body
# frame, wing-root flat bending moment (EI_flat times the first wing element's bending strain), and the elevon
# deflection added by the controller. Solid: the **nonlinear** model (open loop grey, LQR blue); dashed: the linear
# model with the same LQR, for reference. The no-gust runs start from trim with a pitch-rate disturbance of
# `nogust_pitch_rate_deg_s` (the thesis does not say what disturbs them). Because our instability lies above the
# thesis's post-flutter speeds, the no-gust runs are also made at the same *relative* position to our instability
# speed U_f: 120/112 U_f and 125/112 U_f ("scaled post-flutter" runs), which is where the thesis's claims about
# loss of control and controller failure can be tested.

# %%
t = np.arange(0.0, t_end + 0.5 * dt, dt)
L_w = dryden_scales(altitude_m, severity="moderate").L_w
scaled_speeds = {120: U_f * 120.0 / 112.0, 125: U_f * 125.0 / 112.0}
for U in scaled_speeds.values():
    if U not in lins:
        lins[U] = model.linearize(model.trim(U, start=trims[125.0]))
        lqrs[U] = ff.strain_lqr(lins[U], bryson_max_strain, bryson_max_strain_rate, max_el, q_weight=q_weight)
CASES = tc.CaseSettings(gust_speeds=tuple(gust_speeds), gust_amplitude=gust_amplitude, gust_length=gust_length_m,
                        gust_offset=gust_offset_m, dryden_sigma_w=dryden_sigma_w, dryden_scale=L_w,
                        dryden_seed=dryden_seed, penetration_chord=dryden_penetration_chord_m,
                        max_strain=bryson_max_strain, max_strain_rate=bryson_max_strain_rate, max_control=max_el,
                        q_weight=q_weight, q_weight_dryden_90=q_weight_dryden_90,
                        nogust_pitch_rate=np.radians(nogust_pitch_rate_deg_s))
cases, keys = tc.thesis_cases(model, lins, lqrs, t, CASES, scaled_speeds)
RUN_OPTIONS = dict(control_limit=np.radians(elevon_limit_deg), actuator_time=elevon_servo_s, on_divergence="stop")
# the round-off twins of the Dryden closed-loop runs (section below) join the same batch of independent runs
dryden_cl = [(U, c) for (kind, U, loop), c in zip(keys, cases) if kind == "dryden" and loop == "cl"]
clock_sim = time.perf_counter()
runs = tc.simulate_parallel(model, cases + [tc.twin_case(model, c, twin_strain_rate) for _, c in dryden_cl], t,
                           simulation_batches, mapper=SWEEPS.map, **RUN_OPTIONS)
runs, twin_runs = runs[:len(cases)], runs[len(cases):]
print(f"{len(cases)} nonlinear runs of {t_end:g} s and {len(twin_runs)} twins, in parallel: "
      f"{time.perf_counter() - clock_sim:.1f} s wall")
sims = dict(zip(keys, runs))
for (kind, U, loop), r in sims.items():
    if r.diverged:
        print("stopped:", r.diverged)
linear_refs = {}
for kind, U, loop in keys:
    if loop == "cl" and kind in ("discrete", "dryden"):
        c = cases[keys.index((kind, U, loop))]
        linear_refs[(kind, U)] = ff.linear_response(model, c.lin, c.lqr, t, c.wg, c.wgd, actuator_time=elevon_servo_s)


TITLES = {"discrete": "1-cos gust, {:g} m/s", "dryden": "Dryden, {:g} m/s", "nogust": "no gust, {:g} m/s",
          "scaled": "no gust, {:.1f} m/s = {}/112 U_f"}
for kind, U, loop in keys:
    if loop != "cl":
        continue
    ol, cl = sims[(kind, U, "ol")], sims[(kind, U, "cl")]
    if kind == "scaled":
        title = TITLES[kind].format(scaled_speeds[U], U)
    else:
        title = TITLES[kind].format(U)
    fig, arrays = tc.plot_responses(title, ol, cl, linear_refs.get((kind, U)), t_end=t_end)
    out.figure(fig, f"{kind}_{int(U)}", **arrays)
    plt.show()
responses = {(k, U): (sims[(k, U, "ol")], sims[(k, U, "cl")]) for k, U, loop in keys if loop == "cl"}
rows = [[c.name, r.t[-1], r.diverged or "", 100 * r.saturated_fraction, r.jacobian_refreshes,
         np.degrees(np.max(np.abs(r.y["pitch"])))] for c, r in zip(cases, runs)]
out.table("nonlinear_runs", ["run", "end (s)", "stopped because", "elevon command clipped (% of steps)",
                             "Jacobian refreshes", "peak |pitch dev.| (deg)"], rows,
          caption=f"The nonlinear runs (ROS2, h = {dt * 1e3:g} ms, elevon limit {elevon_limit_deg:g} deg, "
                  f"servo {elevon_servo_s * 1e3:g} ms)")
print(f"{time.perf_counter() - clock:.1f} s so far")

# %% [markdown]
# **Integration check.** The same 1-cos case at 110 m/s (open and closed loop, first `check_window_s` seconds)
# again with half the step: the difference, relative to each output's peak, is the integration uncertainty of the
# runs above (ROS2 is second order; with the controller in the loop a matrix taken away from the current state
# costs accuracy, so the closed loop is the harder case: aselib.aircraft.bwb.simulation's docstring).

# %%
t_half = np.arange(0.0, check_window_s + 0.25 * dt, dt / 2)
t_full = t_half[::2]
chk = [c for c in cases if c.name.startswith("discrete 110")]
half_cases = [fsim.GustCase(c.lin, c.lqr, *ff.discrete_gust_inputs(model, c.lin.trim, t_half, gust_amplitude,
                                                                    gust_length_m, gust_offset_m), name=c.name)
              for c in chk]
half = fsim.simulate(model, half_cases, t_half, control_limit=np.radians(elevon_limit_deg),
                     actuator_time=elevon_servo_s, on_divergence="stop")
rows = []
for c, r2 in zip(chk, half):
    r1 = sims[("discrete", 110.0, c.name.split()[-1])]
    n = len(t_full)
    rows.append([c.name] + [float(np.max(np.abs(r1.y[k][:n] - r2.y[k][::2][:n])) / np.max(np.abs(r2.y[k][:n])))
                            for k in ("pitch", "tip_displacement", "root_moment")])
out.table("integration_check", ["run", "pitch", "tip displacement", "root moment"], rows,
          caption=f"max |y(h) - y(h/2)| / max |y(h/2)| over the first {check_window_s:g} s, h = {dt * 1e3:g} ms")

# %% [markdown]
# **Round-off twins.** In turbulence the closed loop asks for more elevon than its travel and clips in bursts. Each
# Dryden closed-loop run is repeated with every initial strain rate moved by `twin_strain_rate`, a change far below
# anything physical: where the twins part, the run past that time is one of a family that round-off (another
# machine, another order of operations) picks from, and only its statistics mean something. (Measured once,
# 2026-12-18: the same runs with the numpy reference kinematics, 1e-15 away from the compiled kernel, part
# alike.) Outputs whose twins differ beyond the portable comparison tolerance are declared round-off sensitive:
# the comparison tests then check their structure only. Quantities reached before the parting (the peaks) agree.
# The integrator's Jacobian policy moves even those: measured once (2026-12-19, 1 s of the 110 m/s Dryden closed loop),
# ROS2 with its Jacobian refreshed at every step instead of when a strain has moved by 0.05 gives a response that
# differs by 1-2 times its peak, and a refresh at 0.002 still by 6-10 % (the 1-cos closed loop: 8.7 % at the
# default, 2.4 % at 0.002). So the Dryden closed-loop histories are not converged in the integrator either: like
# the twins, they are one member of a family, and the table `integration_check` (1-cos runs only) does not cover
# them.

# %%
twin_gaps = [tc.twin_gap(model, sims[("dryden", U, "cl")], twin) for (U, _), twin in zip(dryden_cl, twin_runs)]
rows, parted = [], []
for (U, c), g in zip(dryden_cl, twin_gaps):
    rows.append([g.name, g.parting_time, g.largest_gap, g.peak_gaps["root_moment"], g.peak_gaps["tip_displacement"],
                 100 * g.saturated[0], 100 * g.saturated[1]])
    if g.largest_gap > PORTABLE_ATOL_SCALE:     # beyond what the portable comparison admits between machines
        parted.append(U)
        when = f"from {g.parting_time:.2f} s" if g.parting_time is not None else "in pitch or elevon"
        why = (f"its round-off twin ({twin_strain_rate:g} 1/(m s) away) parts {when}, by up to {g.largest_gap:.0%} "
               "of the peak (table round_off_twins)")
        out.round_off_sensitive(f"dryden_{int(U)}", "the closed-loop time histories: " + why)
        for k, name in (("root_moment", "peak_root_moment"), ("tip_displacement", "peak_tip")):
            if g.peak_gaps[k] > 1e-4:            # the peak itself was reached after the parting
                out.round_off_sensitive(f"bwb.dryden.speed_{int(U)}.{name}.closed_loop", why)
        if U == 120.0 and g.peak_gaps["root_moment"] > 1e-4:
            out.round_off_sensitive("bwb.dryden.speed_120.root_moment_reduction_factor", why)
out.table("round_off_twins", ["run", "twins part (s, root moment 1 % of peak)", "largest difference / peak",
                              "peak root moment, relative difference", "peak tip, relative difference",
                              "clipped % (run)", "clipped % (twin)"],
          rows, caption=f"Dryden closed-loop runs against twins started {twin_strain_rate:g} 1/(m s) away")
if parted:
    out.round_off_sensitive(["nonlinear_runs", "round_off_twins"],
                            f"clipped shares, refresh counts and twin gaps of the Dryden closed-loop runs at "
                            f"{', '.join(f'{U:g}' for U in parted)} m/s, whose round-off twins part")
print("twins part at", parted or "no speed")

# %% [markdown]
# ## The thesis's quantitative claims against the nonlinear simulations
# Readings: periods are local maxima of the pitch deviation in the first 4 s (prominence > 5 % of its range);
# amplitudes are peak |deviation|; moment reductions compare peak |root-moment deviation| open vs closed loop;
# elevon numbers are the controller's deflection about trim.

# %%
def claim(id, value, unit, why, coincident=None):
    """Record; when outside the source's tolerance, status `differs` with the reason (never a silent fit); a match
    that is no evidence (`coincident` says why: another physical case) is `coincident`."""
    if out.source(id).admits(value):
        if coincident:
            return out.result(id, value, unit, status="coincident", note=why + "; " + coincident)
        return out.result(id, value, unit, note=why)
    return out.result(id, value, unit, status="differs", note=why)


peak = tc.peak


NL = "nonlinear model; "
at_limit = lambda v: (f"; at the assumed +-{elevon_limit_deg:g} deg travel limit (clipped), so the controller "
                      "asked for more" if abs(abs(v) - elevon_limit_deg) < 1e-6 else "")
trims_at = {U: lin.trim for U, lin in lins.items()}
READINGS = {"altitude_6096": tc.quantitative_claims(responses, sims, trims_at, period_window, departure_pitch_deg,
                                                    scaled_speeds, U_f)}
by_reading = {r.key: r for r in READINGS["altitude_6096"]}
swing = by_reading["discrete.speed_90.elevator_swing_max"].value, by_reading["discrete.speed_90.elevator_swing_time"].value
for r in READINGS["altitude_6096"]:
    note = r.note + (at_limit(r.value) if r.key.startswith("elevator_jump") else "")
    why_coincident = None
    if r.key == "discrete.speed_90.elevator_swing_min":
        why_coincident = (f"its maximum ({swing[0]:.2f} deg vs +4) and the swing time ({swing[1]:.2f} s vs 0.1 s) "
                          "differ: the minimum alone is no evidence of the same elevon history")
    elif "speed_120" in r.key and U_f > 120.0:
        why_coincident = (f"120 m/s is pre-flutter in our model (instability at {U_f:.0f} m/s) but post-flutter in "
                          "the thesis, so this is another physical case")
    if r.value is None:
        out.result("bwb." + r.key, None, r.unit, status="not-reproducible", note=note)
    else:
        claim("bwb." + r.key, r.value, r.unit, note, coincident=why_coincident)
for (kind, U, loop), r in sims.items():
    if kind in ("nogust", "scaled"):
        d = tc.departure_time(r, departure_pitch_deg)
        out.result(f"bwb.nonlinear.{kind}_{U}.{loop}.peak_pitch_deviation", np.degrees(tc.peak(r, "pitch")), "deg",
                   note=NL + ("speed as printed" if kind == "nogust" else f"{scaled_speeds[U]:.1f} m/s = {U}/112 U_f")
                   + ("" if d is None else f"; departs at {d:.2f} s"))
out.result("bwb.nogust.speed_120.past_flutter_pct", None, "%", status="not-used",
           note="recorded as printed; inconsistent with the thesis's own 112 m/s (7.1 %); our runs use 120/112 of "
                "our instability speed instead")
out.result("bwb.nogust.speed_125.past_flutter_pct", None, "%", status="not-used",
           note="recorded as printed; inconsistent with the thesis's own 112 m/s (11.6 %); our runs use 125/112 "
                "of our instability speed instead")
out.result("bwb.literature.dillsaver_speed", None, "m/s", status="not-used",
           note="literature context only (Dillsaver et al.'s flight speed), no input of our model")
for key, (ol, cl) in responses.items():
    kind, U = key
    if kind not in ("discrete", "dryden"):
        continue
    out.result(f"bwb.{kind}.speed_{int(U)}.peak_root_moment.open_loop", peak(ol, "root_moment"), "N m", note=NL)
    out.result(f"bwb.{kind}.speed_{int(U)}.peak_root_moment.closed_loop", peak(cl, "root_moment"), "N m", note=NL)
    out.result(f"bwb.{kind}.speed_{int(U)}.peak_tip.open_loop", peak(ol, "tip_displacement"), "m", note=NL)
    out.result(f"bwb.{kind}.speed_{int(U)}.peak_tip.closed_loop", peak(cl, "tip_displacement"), "m", note=NL)
    lin_ref = linear_refs[key]
    out.result(f"bwb.{kind}.speed_{int(U)}.peak_root_moment.closed_loop_linear", peak(lin_ref, "root_moment"), "N m",
               note="the linear model with the same LQR (no elevon limit), for comparison")
# %% [markdown]
# ## Scenario `sea_level`: the thesis's root locus at sea-level density
# **Hypothesis.** Chiego's 112 m/s at 6096 m is 82 m/s equivalent airspeed, below every published number for this
# aircraft; if his root locus used sea-level density, a stiffer wing ("larger flat bending rigidity") could put
# the instability at 112 m/s. Under the default (the peers' section, chord streamwise) the factor cannot do it:
# the sweep below stays near 131 m/s at best. Under the other chord reading (the tabulated chord normal to the
# reference line, the reading of AeroBeams.jl's later versions; which one Chiego's code used is not known) it comes
# to about 114 m/s, and no further: factors 3.25 to 5 all give 114.0-114.3 m/s (run in this investigation), 1.8-2 %
# above 112 m/s, just outside the 1.5 % tolerance of `bwb.flutter_speed` (with the beam-normal section of the
# earlier default this reading reached 113.1 m/s at factor 3.5, within it). The scenario therefore takes sea-level
# density **and** the normal reading with the default section, and uses the factor of its sweep nearest 112 m/s
# (status words in the notes of the `bwb.claim.sea_level.*` rows; a named scenario, not a finding about the
# thesis's model). Everything else is as in the headline; the thesis's cases are flown again and every claim is
# read the same way.

# %%
cal_sl = ff.calibrate_flat_bending(lambda f: build(f, SEA_LEVEL), sea_level_factors, target_instability_speed,
                                   sea_level_search_speeds, xtol=calibration_xtol, mapper=SWEEPS.map,
                                   make_evaluator=CompiledResidual)
STREAM_SL = ModelSettings(0.0, n_inflow=n_inflow, stiffness_damping=structural_damping_s)
stream_sl = [(1.0, U_sl, w_sl)] + [(f, *found) for f, found in zip(sea_level_streamwise_factors, SWEEPS.map(
    lambda f: ff.instability_speed_search(build(f, STREAM_SL), sea_level_search_speeds, xtol=calibration_xtol,
                                          make_evaluator=CompiledResidual),
    sea_level_streamwise_factors))]
fig, ax = plt.subplots(figsize=(7, 4.2))
ax.plot(cal_sl.factors, cal_sl.speeds, "o-", label="sea level, chord normal (the scenario)")
ax.plot([r[0] for r in stream_sl], [r[1] for r in stream_sl], "s--", label="sea level, chord streamwise (default)")
ax.axhline(target_instability_speed, color="k", ls="--", lw=1, label="thesis: 112 m/s")
ax.set_xlabel("factor on the wing flat-bending rigidity EI_flat")
ax.set_ylabel("instability speed (m/s) at sea level")
ax.legend()
ax.set_title("Calibration of the sea-level scenario")
out.figure(fig, "sea_level_calibration", factor=cal_sl.factors, speed=cal_sl.speeds, frequency=cal_sl.frequencies,
           factor_streamwise=np.array([r[0] for r in stream_sl]), speed_streamwise=np.array([r[1] for r in stream_sl]))
plt.show()
factor_sl = cal_sl.factor
model_sl = build(factor_sl, SEA_LEVEL)
out.calibration("sea-level wing flat-bending factor", fitted_to="bwb.flutter_speed read under the sea-level "
                "hypothesis (112 m/s at sea level, chord read normal)", affects=["bwb.claim.sea_level.*"])
if cal_sl.bracketed:
    U_f_sl, w_f_sl = ff.instability_speed_search(model_sl, sea_level_search_speeds, xtol=calibration_xtol)
else:
    U_f_sl = float(cal_sl.speeds[list(cal_sl.factors).index(factor_sl)])
    w_f_sl = float(cal_sl.frequencies[list(cal_sl.factors).index(factor_sl)])
within = abs(U_f_sl / target_instability_speed - 1) <= 0.015
sl_status = ("calibrated" if cal_sl.bracketed else
             "calibrated (nearest factor of the sweep, 112 m/s itself not reached, within the 1.5 % tolerance)"
             if within else "differs (out of reach of the factor)")
out.result("bwb.claim.sea_level.flat_bending_factor", factor_sl, "-",
           note=f"{sl_status}; swept {cal_sl.factors.min():g}-{cal_sl.factors.max():g}: speeds "
                f"{np.nanmin(cal_sl.speeds):.1f}-{np.nanmax(cal_sl.speeds):.1f} m/s; with the streamwise chord "
                f"{np.nanmin([r[1] for r in stream_sl]):.1f} m/s at best")
out.result("bwb.claim.sea_level.instability_speed", U_f_sl, "m/s",
           note=f"{sl_status}; the thesis's 112 m/s read under the sea-level hypothesis (bwb.flutter_speed, rel. "
                f"tolerance 0.015): {100 * (U_f_sl / target_instability_speed - 1):+.1f} %")
out.result("bwb.claim.sea_level.instability_frequency", w_f_sl, "rad/s", note="critical root at the instability")
print(f"sea level scenario: factor {factor_sl:g}, instability {U_f_sl:.1f} m/s at {w_f_sl:.1f} rad/s ({sl_status}); "
      f"{time.perf_counter() - clock:.1f} s so far")

# %%
trims_sl, start = {}, None
for U in sorted(set(trim_speeds) | set(gust_speeds) | set(lqr_speeds)):
    start = trims_sl[U] = model_sl.trim(U, start=start)
scaled_sl = {}                 # the printed 120 and 125 m/s are post-flutter here: no scaled runs needed
lins_sl = {U: model_sl.linearize(tr) for U, tr in trims_sl.items()}
lqrs_sl = {U: ff.strain_lqr(lin, bryson_max_strain, bryson_max_strain_rate, max_el, q_weight=q_weight)
           for U, lin in lins_sl.items()}
rl_sl = ff.root_locus(model_sl, sea_level_root_locus_speeds, trim_start=trims_sl[110.0],
                      make_evaluator=CompiledResidual)
out.table("sea_level_root_locus_summary", ["speed (m/s)", "max Re slow roots (1/s)", "max Re |Im|>1 (1/s)",
                                           "its |Im| (rad/s)"],
          [[p.speed, p.slow_max_real, p.oscillatory_max_real, p.oscillatory_frequency]
           for p in (bwa.locus_point(U, r) for U, r in zip(rl_sl.speeds, rl_sl.roots))],
          caption=f"Scenario sea_level (factor {factor_sl:g}): slow roots and the least damped oscillatory root")
studies_sl, start = {}, None
for U in lqr_speeds:
    studies_sl[U] = bwa.closed_loop_study(lins_sl[U], bryson_max_strain, bryson_max_strain_rate, max_el,
                                          q_weight=q_weight, actuator_time=elevon_servo_s, output_feedback_start=start)
    start = studies_sl[U].output_feedback_gain if studies_sl[U].output_feedback_gain is not None else start
out.table("sea_level_closed_loop", list(bwa.ClosedLoopStudy.COLUMNS), [studies_sl[U].row() for U in lqr_speeds],
          caption="Scenario sea_level: largest real part of the eigenvalues (altitude integrator excluded)")
out.table("sea_level_strain_only_diagnosis", ["speed (m/s)"] + list(bwa.StrainFeedbackDiagnosis.COLUMNS),
          [[U] + studies_sl[U].diagnosis.row() for U in lqr_speeds],
          caption="Scenario sea_level: the strain-only LQR (eq. 2.26) on the free aircraft")
print(f"sea level scenario: trims, root locus and closed-loop studies; {time.perf_counter() - clock:.1f} s so far")

# %%
cases_sl, keys_sl = tc.thesis_cases(model_sl, lins_sl, lqrs_sl, t, CASES, scaled_sl)   # same gusts as the headline
twins_sl = [(U, c) for (kind, U, loop), c in zip(keys_sl, cases_sl) if kind == "dryden" and loop == "cl"]
runs_sl = tc.simulate_parallel(model_sl, cases_sl + [tc.twin_case(model_sl, c, twin_strain_rate) for _, c in twins_sl],
                              t, simulation_batches, mapper=SWEEPS.map, **RUN_OPTIONS)     # runs and twins together
runs_sl, twin_runs_sl = runs_sl[:len(cases_sl)], runs_sl[len(cases_sl):]
sims_sl = dict(zip(keys_sl, runs_sl))
responses_sl = {(k, U): (sims_sl[(k, U, "ol")], sims_sl[(k, U, "cl")]) for k, U, loop in keys_sl if loop == "cl"}
out.table("sea_level_nonlinear_runs", ["run", "end (s)", "stopped because", "elevon command clipped (% of steps)",
                                       "peak |pitch dev.| (deg)"],
          [[c.name, r.t[-1], r.diverged or "", 100 * r.saturated_fraction, np.degrees(np.max(np.abs(r.y["pitch"])))]
           for c, r in zip(cases_sl, runs_sl)], caption="Scenario sea_level: the nonlinear runs")
fig, axes = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
panels = [(("discrete", 120.0), "1-cos gust, 120 m/s"), (("dryden", 110.0), "Dryden, 110 m/s"),
          (("nogust", 120), "no gust, 120 m/s"), (("nogust", 125), "no gust, 125 m/s")]
arrays = {}
for ax, (key, title) in zip(axes.ravel(), panels):
    ol, cl = responses_sl[key]
    ax.plot(ol.t, np.degrees(ol.y["pitch"]), color="0.5", label="open loop")
    ax.plot(cl.t, np.degrees(cl.y["pitch"]), color="C0", label="LQR")
    ax.set_title(title, fontsize=9)
    ax.set_ylabel("pitch dev. (deg)", fontsize=8)
    tag = f"{key[0]}_{int(key[1])}"
    arrays |= {f"{tag}_t_ol": ol.t, f"{tag}_ol_pitch": ol.y["pitch"], f"{tag}_t_cl": cl.t, f"{tag}_cl_pitch": cl.y["pitch"]}
axes[0, 0].legend(fontsize=7)
for ax in axes[1]:
    ax.set_xlabel("t (s)")
fig.suptitle(f"Scenario sea_level (factor {factor_sl:g}, instability {U_f_sl:.1f} m/s), nonlinear model")
fig.tight_layout()
out.figure(fig, "sea_level_responses", **arrays)
plt.show()

# %%
gaps_sl = [tc.twin_gap(model_sl, sims_sl[("dryden", U, "cl")], twin) for (U, _), twin in zip(twins_sl, twin_runs_sl)]
parted_sl = [U for (U, _), g in zip(twins_sl, gaps_sl) if g.largest_gap > PORTABLE_ATOL_SCALE]
out.table("sea_level_round_off_twins", ["run", "twins part (s)", "largest difference / peak"],
          [[g.name, g.parting_time, g.largest_gap] for g in gaps_sl],
          caption=f"Scenario sea_level: Dryden closed-loop runs against twins started {twin_strain_rate:g} 1/(m s) away")
print(f"sea level scenario: {len(cases_sl)} nonlinear runs; twins part at {parted_sl or 'no speed'}; "
      f"{time.perf_counter() - clock:.1f} s so far")

# %% [markdown]
# ## Every claim of the thesis in both scenarios
# Each claim of the thesis (data/paper: `bwb.claim.*` for the headline, `bwb.claim.sea_level.*` for the scenario)
# is evaluated on the same readings in both scenarios (`aselib.aircraft.bwb.thesis_cases.claim_evidence`; the
# `claims` table). A claim that holds in the headline only because its speed lies on the other side of our
# instability (120 and 125 m/s are pre-flutter there) is `coincident`. The thesis's numbers (periods, moments,
# elevon) are read the same way in both scenarios (table `quantitative_claims_by_scenario`; the headline's are the
# `bwb.*` results above, the scenario's `bwb.sea_level.*`, a scenario's numbers not being source results).
# A claim read from the Dryden closed loops is read again with each run replaced by its round-off twin
# (`thesis_cases.with_twins`); where the twin gives the other verdict, round-off decides it and our readings cannot:
# such a claim is `not-reproducible`, its note giving both readings.

# %%
from aselib.pipeline.provenance import load_all_paper_values

PAPER = load_all_paper_values(out.paper_dir)
open_loop_max = lambda lins_: {U: float(bwa.largest_root(lin.A).real) for U, lin in lins_.items()}
SCENARIO_READINGS = {"": (rl, studies, lins, responses, sims, U_f, dict(zip([U for U, _ in dryden_cl], twin_runs))),
                     "sea_level.": (rl_sl, studies_sl, lins_sl, responses_sl, sims_sl, U_f_sl,
                                    dict(zip([U for U, _ in twins_sl], twin_runs_sl)))}
EVIDENCE, TWIN_EVIDENCE = {}, {}      # the claims read on the runs, and with the Dryden closed loops' round-off twins
for prefix, (rl_, studies_, lins_, responses_, sims_, U_f_, twins_) in SCENARIO_READINGS.items():
    read = lambda rs, ss: tc.claim_evidence(rl_.speeds, rl_.roots, studies_, open_loop_max(lins_), rs, ss, U_f_,
                                            departure_pitch_deg)
    EVIDENCE[prefix] = (read(responses_, sims_), U_f_)
    TWIN_EVIDENCE[prefix] = read(*tc.with_twins(responses_, sims_, twins_))
for prefix, (evidence, instability) in EVIDENCE.items():
    for name in CLAIM_NAMES:
        e, cid = evidence[name], f"bwb.claim.{prefix}{name}"
        if e.values is None and e.observed is None:
            out.claim(cid, status="not-reproducible", note=e.note)
            continue
        args = dict(values=e.values, grid=e.grid) if e.observed is None else dict(observed=e.observed)
        other_side = any(v in name for v in ("120", "125", "post_flutter")) and instability > 120.0
        holds = PAPER[cid].form.evaluate(args.get("values"), args.get("grid"), args.get("observed")).holds
        twin = TWIN_EVIDENCE[prefix][name]
        twin_holds = PAPER[cid].form.evaluate(twin.values, twin.grid, twin.observed).holds
        if twin_holds != holds:   # the round-off twin gives the other verdict: our readings do not decide the claim
            verdict = lambda h: "holds" if h else "fails"
            out.claim(cid, status="not-reproducible",
                      note=e.note + f"; round-off decides it: it {verdict(holds)} on the run and "
                                    f"{verdict(twin_holds)} on its round-off twin ({twin.note})")
        elif holds and not other_side:
            out.claim(cid, **args, note=e.note)
        elif holds:             # holds, but at a speed that is pre-flutter in this scenario: not evidence
            out.claim(cid, **args, status="coincident",
                      note=e.note + f"; holds, but 120 and 125 m/s lie below this scenario's instability "
                                    f"({instability:.1f} m/s), unlike the thesis's post-flutter cases")
        else:
            out.claim(cid, **args, status="contradicted", note=e.note + "; does not hold on our values")
        if (parted_sl if prefix else parted) and name.startswith(("dryden", "gust_profile")):
            out.round_off_sensitive(cid, "read from Dryden closed-loop runs whose round-off twins part (tables "
                                         "round_off_twins, sea_level_round_off_twins)")
READINGS["sea_level"] = tc.quantitative_claims(responses_sl, sims_sl, trims_sl, period_window, departure_pitch_deg,
                                               scaled_sl, U_f_sl)
for r in READINGS["sea_level"]:
    if r.value is not None:
        out.result(f"bwb.sea_level.{r.key}", r.value, r.unit, note=f"scenario sea_level; thesis: {r.thesis}; {r.note}")
        if parted_sl and r.key.startswith(("dryden.", "elevator_jump.")):
            out.round_off_sensitive(f"bwb.sea_level.{r.key}", "read from the sea-level Dryden closed-loop runs, "
                                                              "whose round-off twins part")
by_key = {scenario: {r.key: r for r in readings} for scenario, readings in READINGS.items()}
fmt = lambda r: "none" if r is None or r.value is None else f"{r.value:.4g} {r.unit}"
admits = lambda r: ("" if r is None or r.value is None or ("bwb." + r.key) not in PAPER
                    else "yes" if PAPER["bwb." + r.key].admits(r.value) else "no")
rows = [[r.thesis, f"{PAPER['bwb.' + r.key].value:g}" if ("bwb." + r.key) in PAPER else "", fmt(r), admits(r),
         fmt(by_key["sea_level"].get(r.key)), admits(by_key["sea_level"].get(r.key))]
        for r in READINGS["altitude_6096"]]
out.table("quantitative_claims_by_scenario", ["claim of the thesis", "thesis value", "6096 m (headline)",
                                              "within tolerance", "sea level scenario", "within tolerance"], rows,
          caption=f"The thesis's numbers in both scenarios (headline factor {factor:g}, instability {U_f:.1f} m/s; "
                  f"sea_level factor {factor_sl:g}, {U_f_sl:.1f} m/s)")
if parted_sl or parted:
    out.round_off_sensitive(["sea_level_nonlinear_runs", "sea_level_round_off_twins", "sea_level_responses",
                             "quantitative_claims_by_scenario"],
                            "clipped shares, twin gaps and Dryden readings of closed-loop runs whose round-off twins "
                            "part")
print(f"total {time.perf_counter() - clock:.1f} s")

# %% [markdown]
# ## What the model says, plainly
# * **The peers, same data, and their convention adopted.** The default section is now the peers' (pitch about the
#   flow-normal axis, streamwise chord and coefficients: AeroBeams.jl's basis W, the formulation UM/NAST's trim
#   table shows; data file key `strip_section`). With it the baseline's sea-level instability is 136.0 m/s at
#   48.1 rad/s (`bwb.validation.sea_level_instability_speed`): 1.2 % below UM/NAST's 137.7 m/s (47.5 rad/s) and
#   2.6 % above AeroBeams.jl's 132.5 m/s, so the target "within 3 % of AeroBeams.jl" is met, narrowly; and its trim
#   is UM/NAST's to 0.03 deg of angle of attack and 0.2 deg of elevon (table `peers_trim`). The beam-normal section
#   of the earlier default (Chiego's w frame, the case `beam_normal`) gives 131.5 m/s: 0.8 % below AeroBeams.jl,
#   4.5 % below UM/NAST, with a trim 0.15-0.4 deg and up to 1.1 deg off UM/NAST's; so the choice moves the validation
#   point by 4.5 m/s, toward UM/NAST and away from AeroBeams.jl's own number. UM/NAST's structural damping (5e-4 s)
#   is not adopted (section above): on the default it gives 136.6 m/s, 0.8 % below UM/NAST but 3.1 % above
#   AeroBeams.jl, and read on UM/NAST's grid as its 137.7 m/s is, 137.4 m/s. Not explained: AeroBeams.jl's own
#   132.5 m/s, 2.6 % below ours with its own formulation. With the chord read normal to the beam (AeroBeams' later
#   reading, 118.1 m/s) the default section gives 124.2 m/s (+5.2 %) and the beam-normal one 119.1 m/s (+0.8 %);
#   which section those later versions use was not checked.
# * **No 112 m/s instability at 6096 m.** The default baseline's instability at 6096 m is at 180.9 m/s; over factors
#   1-8 it stays within 159-191 m/s (lowest 159.0 m/s at factor 5, the 7.9 Hz mode at 49.7 rad/s; 157.9 m/s at 5.5
#   in this investigation), so the calibration fails again (`bwb.flutter_speed` differs) and the headline uses
#   factor 5, nearest the target (the beam-normal section gave factor 3, 166.2 m/s, a 29 rad/s coupled mode). The
#   thesis's 120 and 125 m/s are far below it (pre-flutter): its post-flutter claims are tested on the "scaled"
#   runs and are `coincident` where they hold at the printed speeds. With factor 5 the LQR with the thesis's weights
#   does not alleviate the 1-cos gust: it swings the elevon to 18 deg and the root moment rises from 296 to
#   1132 N m at 90 m/s (the linear model the same, 1089 N m), so the headline's 1-cos claims of reduced moment and
#   tip motion now fail at 110 m/s too; the phugoid splits into a real pair and one root is unstable from
#   120 m/s (`rigid_modes_stable` contradicted).
# * **The sea-level hypothesis.** Under the default section sea-level density with the streamwise chord does not
#   bring the instability near 112 m/s (131 m/s at best, figure `sea_level_calibration`); with the chord read
#   normal it comes to 114.1 m/s at factor 3.5 (30.2 rad/s, the coupled first-bending/short-period mode) and no
#   lower (114.0-114.3 m/s for factors 3.25-5 in this investigation): 1.9 % from 112 m/s, just outside the 1.5 %
#   tolerance, so the scenario's calibration now differs (the beam-normal section reached 113.1 m/s). Its
#   stability boundary still lies between 110 and 120 m/s, as the thesis's does, and the claims read as before:
#   what the scenario bears out and the headline cannot: the bending modes stable at 100 m/s and unstable at 120
#   and 125 m/s, the LQR holding the post-flutter aircraft in the 1-cos gust and without gust, the root moment and
#   tip motion reduced at 90-120 m/s, the reduction growing with speed (best past flutter), the open loop unstable
#   at 110 m/s (through the phugoid's real root). What it does not: the phugoid is unstable already at 90 m/s
#   (table `sea_level_root_locus_summary`), so "phugoid and short period stable" fails; the open loop at 120 m/s
#   does not depart to -90 deg within 10 s; the LQR does not fail at 125 m/s; the order-of-magnitude reductions
#   appear only without gust (about 150x), not in the 1-cos (3.4x) or Dryden cases; the period counts differ
#   (17 -> 2 at 110 m/s against 11 -> 5); and the Dryden runs at sea level (sigma_w 6 m/s at twice the density)
#   leave the model's range within half a second, open and closed loop. The Dryden 120 m/s plunge no longer
#   exceeds the 110 m/s one in either scenario. So the sea-level hypothesis explains the thesis's stability
#   boundary and its post-flutter story up to the failure at 125 m/s, not the failure itself nor the phugoid.
# * **The thesis's controller (eq. 2.26).** The LQR designed on the strains and strain rates alone (the structure
#   clamped at the root, rigid body and inflow held) destabilises the free aircraft in both scenarios (tables
#   `strain_only_diagnosis`): its most unstable root (+16 to +20 1/s) is the coupled first-bending/plunge/pitch
#   mode at 31-34 rad/s; that root's motion lies mostly in the rigid-body velocities (50-60 % of the eigenvector) and
#   the inflow (30-35 %), hardly in the strains the design saw; holding the rigid body removes most of the growth
#   (+1.7 to +4.5 1/s left), holding the inflow none, and either the strain or the strain-rate columns alone
#   destabilise. The path is the body's freedom: the elevon command computed from wing strains moves the body in
#   plunge and pitch, which the clamped design model does not contain, and that motion feeds the strains back in
#   phase. The full-state gain with the same weights stabilises every speed. Of the output-feedback designs on
#   strains and strain rates, the LQ-optimal static gain (designed on the whole model) is found in the headline at
#   every speed (-0.006 to -0.007 1/s; at 120 and 125 m/s, where the open loop is weakly unstable, by continuation
#   from the 110 m/s gain) but not in the sea-level scenario, whose open loop is unstable already at 110 m/s (the
#   phugoid); there the LQG (the full-state gain on a Kalman estimate from strain and strain-rate measurements)
#   stabilises every speed, as in the headline.
# * **Gust responses, integration, the whole aircraft**: as the tables and figures above say; the round-off twins
#   of the headline's Dryden closed-loop runs part after the clipping bursts (the elevon command is clipped in
#   53-87 % of the steps with factor 5), so those time histories past the parting are one sample of a family
#   (table `round_off_twins`). The compiled residual now evaluates the strain-rate term J-dot zeta exactly (it was
#   a central difference whose own error, 1e-10 to 1e-8 of the generalised forces, is a round-off-sized change):
#   only these runs moved (the 120 m/s run now diverges at 9.4 s), and `bwb.claim.gust_profile_indifferent`, which
#   held on both the previous run and its twin, now holds on the run and fails on its twin, so round-off decides it
#   (`not-reproducible`; table `what_moved`). The whole aircraft, with the same flow-normal strips on both halves, reproduces the
#   half model's trim and eigenvalues to round-off; its lateral roots are predictions (the thesis flies symmetric
#   cases only).

# %%
before = {"bwb.validation.sea_level_instability_speed": (131.482, "the peers' section (flow-normal pitch axis, "
                                                         "streamwise coefficients) instead of the beam-normal one"),
          "bwb.validation.sea_level_instability_speed.chord_normal": (119.094, "the same reading of the chord with "
                                                                      "the peers' section instead of the beam-normal"),
          "bwb.calibration.flat_bending_factor": (3.0, "nearest the target of the wider sweep (1-8): the 7.9 Hz mode "
                                                  "instead of the coupled 29 rad/s one is critical there"),
          "bwb.flutter_speed": (166.200, "the peers' section; still out of reach of the factor (differs)"),
          "bwb.calibration.instability_frequency": (29.095, "another critical mode at the nearest factor"),
          "bwb.claim.sea_level.instability_speed": (113.068, "the peers' section: the factor reaches about 114 m/s, "
                                                    "no longer within the 1.5 % tolerance (calibrated -> differs)"),
          "bwb.claim.sea_level.flat_bending_factor": (3.5, "the nearest factor of the same sweep"),
          "bwb.lqr.speed_110.closed_loop_max_real": (-0.149707, "other model (section, factor)"),
          "bwb.lqr.speed_110.strain_only_max_real": (12.3369, "other model (section, factor)")}
rows = [[rid, b, out.results[rid].value, why] for rid, (b, why) in before.items()]
flipped = {"bwb.claim.discrete_110.root_moment_reduced": "calibrated",       # statuses of the previous version
           "bwb.claim.discrete_110.tip_reduced": "calibrated",
           "bwb.claim.rigid_modes_stable": "calibrated",
           "bwb.claim.dryden_120.quicker_than_110": "coincident",
           "bwb.claim.sea_level.dryden_120.quicker_than_110": "calibrated"}
rows += [[cid, was, out.results[cid].status, "other model (section, factor): the claim's verdict moved"]
         for cid, was in flipped.items()]
# this version: the compiled residual's exact J-dot zeta instead of a central difference (a round-off-sized change);
# only the Dryden closed-loop runs whose round-off twins part moved
exact_jdot = ("the compiled residual's exact strain-rate term J-dot zeta instead of a central difference: a "
              "round-off-sized change, and this run's round-off twin parts from it")
jdot_before = {"bwb.dryden.speed_90.peak_root_moment.closed_loop": 2460.25,
               "bwb.dryden.speed_90.peak_tip.closed_loop": 0.121332,
               "bwb.dryden.speed_120.peak_root_moment.closed_loop": 2896.25,
               "bwb.dryden.speed_120.peak_tip.closed_loop": 0.116622,
               "bwb.dryden.speed_120.root_moment_reduction_factor": 0.575960}
rows += [[rid, b, out.results[rid].value, exact_jdot] for rid, b in jdot_before.items()]
rows += [["bwb.claim.gust_profile_indifferent", "calibrated", out.results["bwb.claim.gust_profile_indifferent"].status,
          exact_jdot + ": the claim held on the previous run and its twin; now round-off decides it"]]
out.table("what_moved", ["result", "before (previous version)", "now", "why"], rows,
          caption="What moved in the last two versions of the notebook (the peers' section adopted by default; then "
                  "the compiled residual's exact strain-rate term), and why")

# %%
SWEEPS.close()
out.finish()
