# Source numbers for notebook 05 (talk, slides 65-77: control-integrated MDO; the slide-65 baseline geometry is in
# 02_unified_eom_hale.yaml). Values as printed (units as printed), typos noted. Slides 66-73 print algorithms and
# diagrams only (XDSM step numbers are not data). Slides 75-76 are figures: their axis ranges are figure-read values.
notebook: 05_mdo
verdict: "The slide-74 optimisation is rebuilt on OpenAeroStruct with a stand-in aircraft whose mass is calibrated to slide 74's C_L, and notebook 04's controller and notebook 03's MPC are designed on notebook 02's model of each optimum in a loop that computes the manoeuvre and gust load reductions (alternating with the optimisation to a fixed point): the OFF magnitudes match (calibrated) and the directions of change with load alleviation hold, but not the sizes (area, endurance factor, and the wing mass with the span bounded at the source's 55.35 m, all short of 14.5, 21.7 and 41.5 %); q_elastic and q_rigid, read as the synthesis weights of slide 66, are set rather than optimised and differ; the flying wing cannot be reproduced."
sources:
  talk: 'H. H. T. Liu, Active Control for Very Flexible Aircraft: An Aeroservoelastic Modeling and Control Study, talk (100 slides), University of Toronto Institute for Aerospace Studies, 5 August 2014'
entries:
  - id: mdo.s_ref.off
    value: 219.18
    unit: m^2
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row Sref (m2), column Off
    kind: result
    tolerance: {rel: 0.05}
    note: ''
  - id: mdo.s_ref.on
    value: 191.47
    unit: m^2
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row Sref (m2), column On
    kind: result
    tolerance: {rel: 0.05}
    note: ''
  - id: mdo.aspect_ratio.off
    value: 13.98
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row AR, column Off
    kind: result
    tolerance: {rel: 0.05}
    note: ''
  - id: mdo.aspect_ratio.on
    value: 14.03
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row AR, column On
    kind: result
    tolerance: {rel: 0.05}
    note: ''
  - id: mdo.lift_to_drag.off
    value: 34.29
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row L/D, column Off
    kind: result
    tolerance: {rel: 0.05}
    note: ''
  - id: mdo.lift_to_drag.on
    value: 34.37
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row L/D, column On
    kind: result
    tolerance: {rel: 0.05}
    note: ''
  - id: mdo.q_elastic.off
    value: 1499.95
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row qelastic, column Off
    kind: result
    tolerance: {rel: 0.05}
    note: "no unit printed and not defined on the slides; read as rho_elastic, which the XDSM (slide 66) passes from the optimiser (x) to the controller synthesis (step 5): the weight of the flexible channel z_flexible = {s, u} in the mixed-norm objective min ||T||_inf + sum_i rho_i ||T_zi w||_alpha_i (slides 53-54)"
  - id: mdo.q_elastic.on
    value: 1499.88
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row qelastic, column On
    kind: result
    tolerance: {rel: 0.05}
    note: "no unit printed and not defined on the slides; read as rho_elastic, which the XDSM (slide 66) passes from the optimiser (x) to the controller synthesis (step 5): the weight of the flexible channel z_flexible = {s, u} in the mixed-norm objective min ||T||_inf + sum_i rho_i ||T_zi w||_alpha_i (slides 53-54)"
  - id: mdo.q_rigid.off
    value: 90.63
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row qrigid, column Off
    kind: result
    tolerance: {rel: 0.05}
    note: "no unit printed and not defined on the slides; read as rho_rigid, which the XDSM (slide 66) passes from the optimiser (x) to the controller synthesis (step 5): the weight of the rigid-body channel z_rigid = {e, u} in the mixed-norm objective (slides 53-54)"
  - id: mdo.q_rigid.on
    value: 75.71
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row qrigid, column On
    kind: result
    tolerance: {rel: 0.05}
    note: "no unit printed and not defined on the slides; read as rho_rigid, which the XDSM (slide 66) passes from the optimiser (x) to the controller synthesis (step 5): the weight of the rigid-body channel z_rigid = {e, u} in the mixed-norm objective (slides 53-54)"
  - id: mdo.wing_mass.off
    value: 13378
    unit: kg
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row Wing mass (kg), column Off
    kind: result
    tolerance: {rel: 0.05}
    note: printed with a thousands separator
  - id: mdo.wing_mass.on
    value: 7817
    unit: kg
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row Wing mass (kg), column On
    kind: result
    tolerance: {rel: 0.05}
    note: printed with a thousands separator
  - id: mdo.endurance_factor.off
    value: 31.9
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row Endurance factor, column Off
    kind: result
    tolerance: {rel: 0.05}
    note: definition not printed (a Breguet-type CL^1.5/CD measure is usual)
  - id: mdo.endurance_factor.on
    value: 38.83
    unit: '-'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row Endurance factor, column On
    kind: result
    tolerance: {rel: 0.05}
    note: definition not printed (a Breguet-type CL^1.5/CD measure is usual)
  - id: mdo.s_ref.reduction_pct
    value: 14.5
    unit: '%'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row Sref, remark '14.5% smaller'
    kind: result
    tolerance: {abs: 2.0}
    note: 'basis ambiguous: (219.18-191.47)/191.47 = 14.5 % is relative to the On value; relative to the Off value the reduction is 12.6 %'
  - id: mdo.wing_mass.reduction_pct
    value: 41.5
    unit: '%'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row Wing mass, remark '41.5% lighter'
    kind: result
    tolerance: {abs: 2.0}
    note: (13378-7817)/13378 = 41.57 %, i.e. printed truncated (41.5 rather than 41.6); consistent
  - id: mdo.endurance_factor.improvement_pct
    value: 21.7
    unit: '%'
    seed: talk
    where: slide 74, table 'Optimization results with and without load alleviation system', row Endurance factor, remark '21.7% higher'; repeated on slide 77 ('a 21.7% improvement in the endurance')
    kind: result
    tolerance: {abs: 2.0}
    note: 38.83/31.90 - 1 = 21.7 %, consistent
  - id: mdo.flying_wing.power_reduction_pct
    value: 2.4
    unit: '%'
    seed: talk
    where: 'slide 77, Contributions: ''Load alleviation system in flying wing design optimization reduced power by 2.4%'''
    kind: result
    tolerance: {abs: 0.5}
    note: 'a flying-wing design case not otherwise described in the talk: no data to reproduce it'
  - id: mdo.flying_wing.structural_weight_reduction_pct
    value: 17.4
    unit: '%'
    seed: talk
    where: 'slide 77, Contributions: ''... the structural weight is lowered by 17.4%'''
    kind: result
    tolerance: {abs: 2.0}
    note: a flying-wing design case not otherwise described in the talk
  - id: mdo.spar_thickness.axis_min
    value: 0.02
    unit: m
    seed: talk
    where: slide 75, upper panel t_spar (m) vs span position, y-axis 0.02 to 0.10
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value
  - id: mdo.spar_thickness.axis_max
    value: 0.1
    unit: m
    seed: talk
    where: slide 75, upper panel t_spar (m) vs span position, y-axis 0.02 to 0.10
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value
  - id: mdo.twist.axis_min
    value: -8
    unit: deg
    seed: talk
    where: slide 75, lower panel twist (deg) vs span position, y-axis -8 to 2
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value; the twist symbol is garbled in the extraction
  - id: mdo.twist.axis_max
    value: 2
    unit: deg
    seed: talk
    where: slide 75, lower panel twist (deg) vs span position, y-axis -8 to 2
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value
  - id: mdo.maneuver_load_factor.duration
    value: 5
    unit: s
    seed: talk
    where: slide 76, upper-left panel Load factor (g), time axis 0-5 s
    kind: input
    tolerance: {rel: 0.25}
    note: time-axis extent printed on the figure (figure-read), taken as the simulated duration
  - id: mdo.maneuver_load_factor.axis_min
    value: -2
    unit: g
    seed: talk
    where: slide 76, upper-left panel Load factor (g), y-axis -2 to 3
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value
  - id: mdo.maneuver_load_factor.axis_max
    value: 3
    unit: g
    seed: talk
    where: slide 76, upper-left panel Load factor (g), y-axis -2 to 3
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value
  - id: mdo.gust_stress_max.axis_max
    value: 300000000.0
    unit: Pa
    seed: talk
    where: slide 76, upper-right panel Gust sigma_max (Pa) vs span position, y-axis 0.0 to 3.0 x 10^8
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value; printed as tick 3.0 with multiplier x10^8
  - id: mdo.altitude.duration
    value: 40
    unit: s
    seed: talk
    where: slide 76, lower-left panel Altitude (m), time axis 0-40 s
    kind: input
    tolerance: {rel: 0.25}
    note: time-axis extent printed on the figure (figure-read), taken as the simulated duration
  - id: mdo.altitude.axis_min
    value: 1800
    unit: m
    seed: talk
    where: slide 76, lower-left panel Altitude (m), y-axis 1800 to 3000
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value
  - id: mdo.altitude.axis_max
    value: 3000
    unit: m
    seed: talk
    where: slide 76, lower-left panel Altitude (m), y-axis 1800 to 3000
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value; suggests a climb manoeuvre between about 1800 and 3000 m; the command is not printed
  - id: mdo.maneuver_stress_max.axis_max
    value: 300000000.0
    unit: Pa
    seed: talk
    where: slide 76, lower-right panel Maneuver sigma_max (Pa) vs span position, y-axis 0.0 to 3.0 x 10^8
    kind: result
    tolerance: {abs: 0}
    note: axis limit printed on the figure (figure-read); bounds the plotted response, it is not a computed value; printed as tick 3.0 with multiplier x10^8
  # Claims of slides 68-74 without a number of their own: the direction of each change with load alleviation ON
  # (slide 74's OFF/ON columns), and what the methods of slides 68-72 are said to do. Checked in notebook 05.
  - id: mdo.claim.s_ref_smaller_on
    kind: claim
    seed: talk
    where: slide 74, row Sref ('14.5% smaller')
    says: "with load alleviation ON the optimum wing is smaller"
    form: {less_than: [mdo.s_ref.on, mdo.s_ref.off]}
    note: ''
  - id: mdo.claim.aspect_ratio_higher_on
    kind: claim
    seed: talk
    where: slide 74, row AR (13.98 OFF, 14.03 ON)
    says: "with load alleviation ON the aspect ratio is (slightly) higher"
    form: {greater_than: [mdo.aspect_ratio.on, mdo.aspect_ratio.off]}
    note: ''
  - id: mdo.claim.lift_to_drag_higher_on
    kind: claim
    seed: talk
    where: slide 74, row L/D (34.29 OFF, 34.37 ON)
    says: "with load alleviation ON the lift-to-drag ratio is (slightly) higher"
    form: {greater_than: [mdo.lift_to_drag.on, mdo.lift_to_drag.off]}
    note: ''
  - id: mdo.claim.wing_mass_lighter_on
    kind: claim
    seed: talk
    where: slide 74, row Wing mass ('41.5% lighter')
    says: "with load alleviation ON the wing is lighter"
    form: {less_than: [mdo.wing_mass.on, mdo.wing_mass.off]}
    note: ''
  - id: mdo.claim.endurance_higher_on
    kind: claim
    seed: talk
    where: slides 74 ('21.7% higher') and 77 ('the use of the active load alleviation system resulted in a 21.7% improvement in the endurance')
    says: "with load alleviation ON the endurance is longer"
    form: {greater_than: [mdo.endurance_factor.on, mdo.endurance_factor.off]}
    note: ''
  - id: mdo.claim.q_rigid_lower_on
    kind: claim
    seed: talk
    where: slide 74, rows q_elastic (1499.95, 1499.88) and q_rigid (90.63, 75.71)
    says: "with load alleviation ON q_rigid is lower and q_elastic unchanged"
    form: {less_than: [q_rigid_on, q_rigid_off]}
    note: q_elastic and q_rigid are not defined in the talk
  - id: mdo.claim.mpc_gust_alleviation_in_mdo
    kind: claim
    seed: talk
    where: slide 41 ('The developed controller is well suited to perform gust load alleviation, an integral part of the aeroservoelastic optimization')
    says: "the MPC of slides 40-42 performs gust load alleviation as part of the aeroservoelastic optimisation"
    form: {holds: true}
    note: "checked as: notebook 03's MPC, designed on notebook 02's model of each converged optimum of the controller loop, lowers the peak root stress of the design gust against the controls held (within its surface limits), and that reduction is the gust reduction the optimisation used (fixed point)"
  - id: mdo.claim.era_reconstructs
    kind: claim
    seed: talk
    where: slide 68 ('The recorded pulse responses ... are the Markov parameters that are required by the ERA technique to reconstruct the state matrices')
    says: "ERA reconstructs a state-space model from the pulse responses (its order from the rank of the Hankel matrix)"
    form: {holds: true}
    note: "checked as: on a known 5-state system, the order and the poles are recovered to round-off"
  - id: mdo.claim.corotational_large_rotation
    kind: claim
    seed: talk
    where: slides 69-72 ('This approach the geometric nonlinearities are captured')
    says: "the co-rotational formulation captures the geometric nonlinearities (large rotations) of the wing"
    form: {holds: true}
    note: "checked as: a tip moment 2 pi EI/L rolls a cantilever into a full circle (tip back at the clamp, rotation 2 pi)"
