# Inputs of the control-integrated design optimisation of the HALE wing (notebook 05, talk slides 65-77).
# Each parameter: value, unit, and either `source` (a citation) or `assumption` (the reason for the value).
# The baseline geometry, material and flight condition repeat data/02_unified_eom_hale_aircraft.yaml (slide 65) so
# that this file is complete on its own; aselib.aircraft.hale.mdo checks that the shared values agree.

baseline:
  wing_span: {value: 58.6, unit: m, source: "talk slide 65"}
  wing_area: {value: 196.0, unit: m^2, source: "talk slide 65"}
  wing_taper_ratio: {value: 0.48, unit: "-", source: "talk slide 65 (kept fixed: slide 66 varies area, AR, twist,
    thickness only)"}
  spar_chord_fraction: {value: 0.45, unit: "-", source: "talk slide 65 (chord-wise location of the spar)"}
  thickness_to_chord: {value: 0.15, unit: "-", source: "talk slide 65 (NACA 4415: 15 % thick); sets the tube radius
    r = 0.075 c (OpenAeroStruct's tube fills the section depth) and the viscous form factor"}

material:
  youngs_modulus: {value: 7.17e+10, unit: Pa, source: "7075-T6, MMPDS-01 (as in data/02)"}
  shear_modulus: {value: 2.69e+10, unit: Pa, source: "7075-T6, MMPDS-01 (as in data/02)"}
  density: {value: 2810.0, unit: kg/m^3, source: "7075-T6, MMPDS-01 (as in data/02)"}
  ultimate_strength: {value: 5.72e+8, unit: Pa, source: "7075-T6 tensile ultimate strength, MMPDS-01 (as in data/02)"}
  safety_factor: {value: 1.5, unit: "-", source: "14 CFR 25.303: factor of safety 1.5 on limit loads (the limit
    von Mises stress must stay below ultimate / 1.5)"}

mass:
  fixed_mass: {value: 42365.0, unit: kg, assumption: "everything but the wing: notebook 02's design mass 55,700 kg
    minus its sized wing (13,335 kg); held fixed while the wing changes"}
  wing_nonstructural_areal_weight: {value: 147.1, unit: Pa, assumption: "15 kg/m^2 x g, as data/02 (skins, ribs,
    systems; written as a weight per area because the data-file units have no kg/m^2); carried with the fixed mass
    in OpenAeroStruct's W0 (no inertia relief from it: conservative)"}

aerodynamics:
  other_drag_area: {value: 1.1, unit: m^2, assumption: "fuselage and tails, D = q f: flat-plate turbulent
    skin friction ~0.003-0.0035 times form factor 1.1 over ~200 m^2 fuselage and ~125 m^2 tail wetted area
    (slide-65 tail areas x 2); component build-up as in Raymer, Aircraft Design, ch. 12"}
  section_lift_curve_slope: {value: 6.0, unit: 1/rad, source: "as data/02 (Abbott & von Doenhoff); used only in
    the Helmbold lift slope of the gust formula"}
  cruise_cl_max: {value: 0.903, unit: "-", assumption: "cruise at no less than 1.2 x the 1-g stall speed with the
    usable C_L,max = 1.3 of data/02: C_L <= 1.3 / 1.2^2"}
  num_y: {value: 15, unit: "-", assumption: "OpenAeroStruct spanwise mesh nodes over the full span (7 beam elements
    per half wing); the rigid baseline lift slope is 1.5 % above that of a 61-node mesh (notebook)"}
  num_x: {value: 3, unit: "-", assumption: "chordwise nodes (2 vortex-lattice panels): straight unswept wing"}

flight:
  cruise_speed: {value: 80.0, unit: m/s, source: "talk slide 65"}
  altitude: {value: 2000.0, unit: m, assumption: "as data/02 (slide 76 altitude history spans 1800-3000 m)"}

loads:
  limit_load_factor: {value: 2.5, unit: "-", source: "14 CFR 25.337(b): positive limit manoeuvring load factor"}
  gust_velocity: {value: 15.24, unit: m/s, source: "derived gust velocity U_de = 50 ft/s (EAS) at cruise speed,
    14 CFR 23.333(c) / 25.341 pre-amendment 25-86, with Pratt's gust alleviation factor K_g = 0.88 mu / (5.3 + mu)
    (Pratt & Walker, NACA Report 1206, 1954)"}
  load_alleviation_reduction: {value: 0.31, unit: "-", source: "notebook 03 (figures/03_mpc_gla/stress_reduction.md,
    commit 592f3a6): the MPC gust-load-alleviation controller on the HALE model lowers the peak root stress of the
    5 m/s, 1-s 1-cos gust by 31.2 % (LQR 32.3 %; the talk's slide 44 prints 41.6 % for MPC). Applied to the
    incremental gust load above 1 g; the manoeuvre point takes the same fraction (an assumption: notebook 03 measured
    gusts only; the talk's slide 76 shows both envelopes lowered). The assumed value of the runs at an assumed r
    (the sweeps, the slide-65 planform, the start of the controller loops, which compute both reductions on each
    optimum); swept in the notebook"}

design:
  span_min: {value: 40.0, unit: m, assumption: "design-variable bound, wide enough not to bind at the optimum"}
  span_max: {value: 75.0, unit: m, assumption: "design-variable bound, wide enough not to bind at the optimum"}
  chord_scale_min: {value: 0.5, unit: "-", assumption: "multiplier of the baseline chord distribution (taper
    fixed): with the span it sets the area"}
  chord_scale_max: {value: 1.8, unit: "-", assumption: "see chord_scale_min"}
  twist_min: {value: -10.0, unit: deg, assumption: "twist control points (root fixed at 0: the angle of attack
    carries the mean incidence)"}
  twist_max: {value: 10.0, unit: deg, assumption: "see twist_min"}
  thickness_min: {value: 0.003, unit: m, assumption: "minimum gauge of the tube wall (data/02)"}
  thickness_max: {value: 0.15, unit: m, assumption: "beyond the talk's 0.10 m (slide 75 axis); the wall may not
    exceed the radius (a constraint)"}
  n_twist_cp: {value: 4, unit: "-", assumption: "B-spline control points of the twist (slide 75 shows smooth
    distributions)"}
  n_thickness_cp: {value: 4, unit: "-", assumption: "B-spline control points of the spar wall thickness"}
  initial_thickness: {value: 0.05, unit: m, assumption: "uniform starting wall, feasible at the baseline"}
  optimizer_tol: {value: 1.0e-6, unit: "-", assumption: "SLSQP accuracy (scaled objective)"}
  optimizer_maxiter: {value: 200, unit: "-", assumption: "SLSQP iteration limit (converges in far fewer)"}

dynamics:
  maneuver_altitude_command: {value: 100.0, unit: m, assumption: "notebook 04's altitude step (data/04,
    manoeuvre.altitude_command), flown by each optimum's controllers in the slide-76 time histories; the talk prints
    no command, and slide 76's altitude axis (1800-3000 m) suggests a larger climb than this"}
  maneuver_duration: {value: 40.0, unit: s, assumption: "as notebook 04 (the time axes of slides 59 and 63)"}
  maneuver_step: {value: 0.02, unit: s, assumption: "output step of the linear manoeuvre simulation, as notebook 04"}
  gust_length_chords: {value: 25.0, unit: "-", source: "1-cos gust of gradient distance 12.5 mean chords: the gust
    shape behind Pratt's load factor (Pratt & Walker, NACA Report 1206, 1954), with loads.gust_velocity as its
    equivalent airspeed (true airspeed U_de / sqrt(sigma) in the simulation)"}
  gust_duration: {value: 10.0, unit: s, assumption: "window of the gust simulation, as notebook 04"}
  gust_step: {value: 0.005, unit: s, assumption: "output step of the linear gust simulation, as notebook 04"}
  gust_start_time: {value: 0.5, unit: s, assumption: "the gust front reaches the wing 0.5 s in, as notebook 04"}
  gla_notebook03_duration: {value: 1.0, unit: s, source: "notebook 03's longest slide-44 1-cos gust (talk slide 44:
    L_g = 1.0 s, read as a duration; 5 m/s, slide 43), the gust of the MPC reduction (31.2 %) that
    loads.load_alleviation_reduction assumed; the loop's MPC is also flown in it on the converged wings"}
  stress_weight_factor_on: {value: 100.0, unit: "-", assumption: "the ON controller's rho_s is this factor times
    notebook 04's (data/04 weights.rho_stress): with 04's value the mixed H2/Hg design lowers the ON wing's
    manoeuvre stress peak by 4 % only; 100 is the smallest of 1, 10, 100, 1000 (the notebook's sweep table) that
    brings it to the wing's allowable sigma_ult / 1.5, a controller design choice made on the ON optimum
    (2026-12-18), not a fit to a published number"}
