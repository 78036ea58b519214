# Source numbers for notebook 09 (thesis: P. A. Chiego, LQR vibration control and gust alleviation of a very flexible
# BWB, all sections). Values as printed (units as printed), typos noted. The thesis prints no trim values (body angle,
# thrust, elevator), no LQR weight matrices beyond '12 compared to 1', and no BWB mass/stiffness/geometry data (it
# refers to Su and Cesnik [10]); the figures are absent from the text, so results are the claims of the prose (many
# printed in words: 'seven', 'an order of magnitude', 'a tenth of a second').
notebook: 09_bwb_lqr
verdict: "With the peers' section of a swept member adopted by default (AeroBeams.jl's flow-normal pitch axis with the streamwise section's coefficients) the sea-level instability (136.0 m/s) is 2.6 % above AeroBeams.jl and 1.2 % below UM/NAST, but the calibration to 112 m/s at 6096 m fails (159 m/s at best), so in the headline the thesis's post-flutter cases are pre-flutter and nearly every number differs; a second scenario (sea-level density, chord read normal) reaches 114 m/s at best (differs, 1.9 % off) and fits the thesis's stability boundary and post-flutter story, not its phugoid, its 125 m/s failure or its Dryden claims; claims that round-off decides are not-reproducible; nothing is an independent reproduction."
sources:
  thesis: 'P. A. Chiego, Vibration Control and Gust Alleviation of Highly Flexible Blended-Wing-Body Aircraft, M.S. thesis, The University of Alabama (committee chair W. Su)'
entries:
  - id: bwb.trim.altitude
    value: 6096
    unit: m
    seed: thesis
    where: 'section 2.1.6 Aircraft Model: ''trimmed at an altitude of 6096 m (20,000 ft)''; repeated in 2.1.7 (Dryden, ''at 6096 m of altitude'')'
    kind: input
    tolerance: {rel: 0.01}
    note: printed also as 20,000 ft
  - id: bwb.trim.speed_90
    value: 90
    unit: m/s
    seed: thesis
    where: 'section 2.1.6: ''for each flight speed: 90 m/s, 110 m/s and 120 m/s''; cases of sections 3.1-3.3 and 4.1'
    kind: input
    tolerance: {rel: 0.01}
    note: nominal speed; trim (body angle, thrust, elevator) values are not printed
  - id: bwb.trim.speed_110
    value: 110
    unit: m/s
    seed: thesis
    where: 'section 2.1.6: ''for each flight speed: 90 m/s, 110 m/s and 120 m/s''; cases of sections 3.1-3.3 and 4.1'
    kind: input
    tolerance: {rel: 0.01}
    note: pre-flutter speed; trim (body angle, thrust, elevator) values are not printed
  - id: bwb.trim.speed_120
    value: 120
    unit: m/s
    seed: thesis
    where: 'section 2.1.6: ''for each flight speed: 90 m/s, 110 m/s and 120 m/s''; cases of sections 3.1-3.3 and 4.1'
    kind: input
    tolerance: {rel: 0.01}
    note: post-flutter speed; trim (body angle, thrust, elevator) values are not printed
  - id: bwb.robustness.speed_125
    value: 125
    unit: m/s
    seed: thesis
    where: 'section 2.1.6: ''A 125 m/s case will be examined''; section 3.3.2 (no gust)'
    kind: input
    tolerance: {rel: 0.01}
    note: ''
  - id: bwb.root_locus.speed_min
    value: 100
    unit: m/s
    seed: thesis
    where: 'section 2.1.6, Figure 2.6 text: ''incrementing speeds from 100 m/s (triangle) to 125 m/s (square)'''
    kind: input
    tolerance: {rel: 0.01}
    note: ''
  - id: bwb.root_locus.speed_max
    value: 125
    unit: m/s
    seed: thesis
    where: 'section 2.1.6, Figure 2.6 text: ''from 100 m/s (triangle) to 125 m/s (square)'''
    kind: input
    tolerance: {rel: 0.01}
    note: ''
  - id: bwb.flutter_speed
    value: 112
    unit: m/s
    seed: thesis
    where: 'section 2.1.6: ''The coupled bending modes are stable initially but transition to unstable at 112 m/s''; section 3.1.3: ''past its flutter boundary of 112 m/s'''
    kind: result
    tolerance: {rel: 0.015}
    note: coupled bending-mode (body-freedom-type) instability from the root locus; tolerance tight (rel 0.015) because 110 m/s must stay stable and 120 m/s unstable; a natural calibration target
  - id: bwb.gust.discrete.length
    value: 25
    unit: m
    seed: thesis
    where: section 2.1.7, eq. 2.32 (w_g = (w_o/2)(1 - cos(2 pi x / 25c))) and text 'the gust has a maximum radius of 25 meters'
    kind: input
    tolerance: {rel: 0.01}
    note: 'ambiguous: eq. 2.32 writes 25c (25 chords?) while the text says ''maximum radius of 25 meters''; read as a 25 m gust length'
  - id: bwb.gust.discrete.amplitude
    value: 3.6
    unit: m/s
    seed: thesis
    where: 'section 2.1.7: ''a maximum gust speed center amplitude, w_o, of 3.6 m/s'''
    kind: input
    tolerance: {rel: 0.01}
    note: w_o of eq. 2.32 (the peak of the 1-cos profile); uniform along the span
  - id: bwb.gust.discrete.offset
    value: 18
    unit: m
    seed: thesis
    where: 'section 2.1.7: ''The gust is offset by 18 meters'''
    kind: input
    tolerance: {rel: 0.01}
    note: distance flown before the gust starts
  - id: bwb.gust.dryden.sigma_w
    value: 6
    unit: m/s
    seed: thesis
    where: 'section 2.1.7: ''The root mean square vertical gust velocity, sigma_w, is 6 m/s'''
    kind: input
    tolerance: {rel: 0.01}
    note: '''moderate'' at 6096 m per the thesis'' reference [13]; the printed PSD eq. 2.33 is garbled (U_o vs U_inf, 3 in the denominator): use the MIL-spec form'
  - id: bwb.lqr.q_weight.dryden_90
    value: 12
    unit: '-'
    seed: thesis
    where: 'section 3.2.1: ''the weighting matrices Q for this case is much larger, 12 compared to 1'''
    kind: input
    tolerance: {rel: 0.01}
    note: Q weight for the Dryden 90 m/s case; whether a scalar multiple of identity or a diagonal entry is not stated
  - id: bwb.lqr.q_weight.other_cases
    value: 1
    unit: '-'
    seed: thesis
    where: 'section 3.2.1: ''12 compared to 1'''
    kind: input
    tolerance: {rel: 0.01}
    note: Q weight of the other cases (same ambiguity)
  - id: bwb.analysis.period_count_window
    value: 4
    unit: s
    seed: thesis
    where: 'sections 3.1.1-3.1.2: ''in the first four seconds'''
    kind: input
    tolerance: {rel: 0.01}
    note: window over which vibration periods are counted; printed in words
  - id: bwb.discrete.speed_90.pitch_periods.open_loop
    value: 7
    unit: '-'
    seed: thesis
    where: 'section 3.1.1 (discrete gust, 90 m/s), Figure 3.1 text: ''the open loop response experiences seven periods of vibration ... in the first four seconds'''
    kind: result
    tolerance: {abs: 1.0}
    note: printed in words ('seven'); count of oscillation periods of pitch in the first 4 s; tolerance +-1 period
  - id: bwb.discrete.speed_90.pitch_periods.closed_loop
    value: 3
    unit: '-'
    seed: thesis
    where: 'section 3.1.1 (discrete gust, 90 m/s), Figure 3.1 text: ''Applying the LQR controller reduces the period count to three'''
    kind: result
    tolerance: {abs: 1.0}
    note: printed in words ('three'); tolerance +-1 period
  - id: bwb.discrete.speed_90.pitch_amplitude.open_loop
    value: 2
    unit: deg
    seed: thesis
    where: 'section 3.1.1 (discrete gust, 90 m/s), Figure 3.1 text: ''with amplitude of over two degrees'''
    kind: result
    tolerance: {abs: 0.0}
    note: lower bound (printed in words, 'over two degrees'); reproduced means the open-loop pitch amplitude exceeds 2 deg
    bound: lower
  - id: bwb.discrete.speed_90.pitch_amplitude.closed_loop
    value: 1
    unit: deg
    seed: thesis
    where: 'section 3.1.1 (discrete gust, 90 m/s), Figure 3.1 text: ''with an amplitude of less than one degree'''
    kind: result
    tolerance: {abs: 0.0}
    note: upper bound (printed in words, 'less than one degree'); reproduced means the closed-loop amplitude stays below 1 deg
    bound: upper
  - id: bwb.discrete.speed_90.frequency_ratio
    value: 0.5
    unit: '-'
    seed: thesis
    where: 'section 3.1.1 (discrete gust, 90 m/s), Figure 3.1 text: ''The frequency of vibration is reduced by half'''
    kind: result
    tolerance: {rel: 0.25}
    note: printed in words; read as closed/open-loop frequency ratio 0.5 (3/7 = 0.43 by the period counts)
  - id: bwb.discrete.speed_90.root_moment_reduction
    value: 100
    unit: N m
    seed: thesis
    where: 'section 3.1.1, Figure 3.3 text: ''The root bending moment of the wing ... is reduced by 100 newton meters'''
    kind: result
    tolerance: {rel: 0.25}
    note: approximate claim read from an absent figure (peak reduction assumed); tolerance rel 0.25
  - id: bwb.discrete.speed_90.elevator_max
    value: 4
    unit: deg
    seed: thesis
    where: 'section 3.1.1, Figure 3.4 text: ''a max outer elevator deflection of four degrees'''
    kind: result
    tolerance: {rel: 0.25}
    note: printed in words; outer elevon, closed loop
  - id: bwb.discrete.speed_90.elevator_swing_min
    value: -4
    unit: deg
    seed: thesis
    where: 'section 3.1.1: ''the elevator experiences a control input of -4 to 4 degrees within a tenth of a second'''
    kind: result
    tolerance: {rel: 0.25}
    note: ''
  - id: bwb.discrete.speed_90.elevator_swing_max
    value: 4
    unit: deg
    seed: thesis
    where: 'section 3.1.1: ''a control input of -4 to 4 degrees within a tenth of a second'''
    kind: result
    tolerance: {rel: 0.25}
    note: ''
  - id: bwb.discrete.speed_90.elevator_swing_time
    value: 0.1
    unit: s
    seed: thesis
    where: 'section 3.1.1: ''within a tenth of a second'''
    kind: result
    tolerance: {rel: 0.5}
    note: printed in words; upper bound on the duration of the -4 to 4 deg swing; depends on the integration step
    bound: upper
  - id: bwb.discrete.speed_110.pitch_periods.open_loop
    value: 11
    unit: '-'
    seed: thesis
    where: 'section 3.1.2 (discrete gust, 110 m/s): ''reducing the number of periods in the first four seconds of the pitch angle from 11 to 5'''
    kind: result
    tolerance: {abs: 1.0}
    note: tolerance +-1 period
  - id: bwb.discrete.speed_110.pitch_periods.closed_loop
    value: 5
    unit: '-'
    seed: thesis
    where: 'section 3.1.2 (discrete gust, 110 m/s): ''from 11 to 5'''
    kind: result
    tolerance: {abs: 1.0}
    note: tolerance +-1 period
  - id: bwb.discrete.speed_110.elevator_shift
    value: 8
    unit: deg
    seed: thesis
    where: 'section 3.1.2 (discrete gust, 110 m/s), Figure 3.8 text: ''the elevator ... experiences an 8-degree shift within a small amount of time'''
    kind: result
    tolerance: {rel: 0.25}
    note: peak-to-peak outer-elevon jump (read as -4 to +4 deg or similar)
  - id: bwb.discrete.speed_120.open_loop.pitch_final
    value: -90
    unit: deg
    seed: thesis
    where: 'section 3.1.3 (discrete gust, 120 m/s), Figure 3.10 text: ''the pitch settles at -90 degrees and oscillates around it, nose down'''
    kind: result
    tolerance: {rel: 0.1}
    note: open loop; tolerance rel 0.1 (it oscillates about -90 deg)
  - id: bwb.discrete.speed_120.open_loop.unflyable_time
    value: 10
    unit: s
    seed: thesis
    where: 'section 3.1.3 (discrete gust, 120 m/s): ''the aircraft becomes unflyable within 10 seconds'''
    kind: result
    tolerance: {abs: 0.0}
    note: upper bound; reproduced means the open-loop aircraft has departed (plunge, pitch near -90 deg) within 10 s
    bound: upper
  - id: bwb.discrete.speed_120.root_moment_reduction_factor
    value: 10
    unit: '-'
    seed: thesis
    where: 'section 3.1.3 (discrete gust, 120 m/s), Figure 3.12 text: ''the root bending moment ... is reduced by an order of magnitude'''
    kind: result
    tolerance: {rel: 0.5}
    note: 'printed in words ''an order of magnitude'': read as a factor of about 10 (open/closed-loop peak root bending moment); tolerance rel 0.5'
  - id: bwb.discrete.speed_120.elevator_shift
    value: 8
    unit: deg
    seed: thesis
    where: 'section 3.1.3 (discrete gust, 120 m/s), Figure 3.13 text: ''the elevator ... only experiences an 8 degree shift again'''
    kind: result
    tolerance: {rel: 0.25}
    note: peak-to-peak jump
  - id: bwb.dryden.speed_120.root_moment_reduction_factor
    value: 10
    unit: '-'
    seed: thesis
    where: 'section 3.2.3 (Dryden, 120 m/s), Figure 3.26 text: ''reducing the root bending moment ... by an order of magnitude'''
    kind: result
    tolerance: {rel: 0.5}
    note: 'printed in words ''an order of magnitude'': read as a factor of about 10 (open/closed-loop peak root bending moment); tolerance rel 0.5'
  - id: bwb.nogust.speed_120.root_moment_reduction_factor
    value: 10
    unit: '-'
    seed: thesis
    where: 'section 3.3.1 (no gust, 120 m/s), Figure 3.30 text: ''reducing the root bending moment ... by an order of magnitude'''
    kind: result
    tolerance: {rel: 0.5}
    note: 'printed in words ''an order of magnitude'': read as a factor of about 10 (open/closed-loop peak root bending moment); tolerance rel 0.5'
  - id: bwb.nogust.speed_120.past_flutter_pct
    value: 10
    unit: '%'
    seed: thesis
    where: 'section 3.3.2: ''post flutter but by 25% instead of the 10% for 120 m/s''; section 4.1: ''examined at 10% and 25% past the flutter boundary'''
    kind: input
    tolerance: {rel: 0.01}
    note: 'inconsistent with the 112 m/s flutter speed: 120 m/s is 7.1 % past it (10 % past would be 123.2 m/s). Recorded as printed'
  - id: bwb.nogust.speed_125.past_flutter_pct
    value: 25
    unit: '%'
    seed: thesis
    where: 'section 3.3.2: ''The 125 m/s case is post flutter but by 25%''; section 4.1: ''10% and 25% past the flutter boundary''; ''25% past the flutter boundary, 125 m/s'''
    kind: input
    tolerance: {rel: 0.01}
    note: 'inconsistent with the 112 m/s flutter speed: 125 m/s is 11.6 % past it (25 % past would be 140 m/s). Recorded as printed'
  - id: bwb.elevator_jump.min
    value: -8
    unit: deg
    seed: thesis
    where: 'section 4.1 Conclusions: ''reduce the sudden jumps from -8 to 8 degrees'''
    kind: result
    tolerance: {rel: 0.25}
    note: over all cases
  - id: bwb.elevator_jump.max
    value: 8
    unit: deg
    seed: thesis
    where: 'section 4.1 Conclusions: ''the sudden jumps from -8 to 8 degrees'''
    kind: result
    tolerance: {rel: 0.25}
    note: over all cases
  - id: bwb.literature.dillsaver_speed
    value: 14
    unit: m/s
    seed: thesis
    where: 'section 1.1: ''Their flight speed, 14 m/s, was an order of magnitude lower than what this paper uses'''
    kind: input
    tolerance: {rel: 0.01}
    note: 'literature context (Dillsaver, Cesnik and Kolmanovsky, the thesis'' reference [3]): not a model input or result of this thesis, nothing to reproduce'
  - id: bwb.claim.bending_stable_at_100
    kind: claim
    seed: thesis
    where: "sec. 2.1.6, fig. 2.6"
    says: "the coupled bending modes are stable at 100 m/s (initially stable)"
    form: {"stable": {"at": [100], "unit": "m/s"}}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.bending_unstable_at_125
    kind: claim
    seed: thesis
    where: "sec. 2.1.6, fig. 2.6 ('transition to unstable at 112 m/s')"
    says: "the coupled bending modes are unstable by 125 m/s"
    form: {"unstable": {"at": [125], "unit": "m/s"}}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.rigid_modes_stable
    kind: claim
    seed: thesis
    where: "sec. 2.1.6, fig. 2.7 ('the phugoid and short period modes are stable throughout the entire range')"
    says: "phugoid and short period stable from 100 to 125 m/s"
    form: {"stable": {"over": [100, 125], "unit": "m/s"}}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_90.open_loop_stable
    kind: claim
    seed: thesis
    where: "sec. 3.1.1 ('Although the open loop response is stable')"
    says: "open loop stable at 90 m/s in the 1-cos gust"
    form: {"holds": true}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_90.lqr_fewer_periods
    kind: claim
    seed: thesis
    where: "sec. 3.1.1, fig. 3.1 (seven periods reduced to three)"
    says: "the LQR reduces the pitch periods in the first 4 s"
    form: {"less_than": ["closed", "open"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_90.lqr_smaller_pitch
    kind: claim
    seed: thesis
    where: "sec. 3.1.1, fig. 3.1 (over 2 deg to under 1 deg)"
    says: "the LQR reduces the pitch amplitude"
    form: {"less_than": ["closed", "open"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_90.tip_reduced
    kind: claim
    seed: thesis
    where: "sec. 3.1.1, fig. 3.2"
    says: "less vibration and a reduced magnitude of the wing-tip displacement"
    form: {"less_than": ["closed", "open"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_90.root_moment_reduced
    kind: claim
    seed: thesis
    where: "sec. 3.1.1, fig. 3.3 ('reduced by 100 newton meters')"
    says: "the LQR reduces the root bending moment"
    form: {"less_than": ["closed", "open"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_110.frequency_higher_than_90
    kind: claim
    seed: thesis
    where: "sec. 3.1.2, fig. 3.5"
    says: "the open-loop pitch frequency is higher at 110 than at 90 m/s"
    form: {"greater_than": ["periods_110", "periods_90"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_110.loading_higher_than_90
    kind: claim
    seed: thesis
    where: "sec. 3.1.2, fig. 3.7"
    says: "the root moment is larger at 110 than at 90 m/s"
    form: {"greater_than": ["moment_110", "moment_90"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_110.lqr_fewer_periods
    kind: claim
    seed: thesis
    where: "sec. 3.1.2 ('from 11 to 5')"
    says: "the LQR reduces the pitch periods at 110 m/s"
    form: {"less_than": ["closed", "open"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_110.tip_reduced
    kind: claim
    seed: thesis
    where: "sec. 3.1.2, fig. 3.6"
    says: "the tip displacement is reduced at 110 m/s"
    form: {"less_than": ["closed", "open"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_110.root_moment_reduced
    kind: claim
    seed: thesis
    where: "sec. 3.1.2, fig. 3.7"
    says: "the root moment is reduced at 110 m/s"
    form: {"less_than": ["closed", "open"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_120.open_loop_unstable
    kind: claim
    seed: thesis
    where: "sec. 3.1.3 ('past its flutter boundary of 112 m/s and plunges'; 'unflyable within 10 seconds')"
    says: "the open loop is unstable at 120 m/s"
    form: {"unstable": {"at": [120], "unit": "m/s"}}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.discrete_120.lqr_controls
    kind: claim
    seed: thesis
    where: "sec. 3.1.3 ('The controller is able to effectively control this instability')"
    says: "the LQR holds the post-flutter aircraft in the 1-cos gust at 120 m/s"
    form: {"holds": true}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.dryden_90.open_loop_stable
    kind: claim
    seed: thesis
    where: "sec. 3.2.1 ('At 90 m/s the aircraft is still stable')"
    says: "open loop stable at 90 m/s in turbulence"
    form: {"holds": true}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.dryden_90.pitch_extremes_aligned
    kind: claim
    seed: thesis
    where: "sec. 3.2.1, fig. 3.14 ('minimum and maximum magnitudes of the open and closed response are closely aligned for the pitch angle')"
    says: "open and closed-loop pitch extremes closely aligned (Dryden, 90 m/s)"
    form: {"holds": true}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.dryden_90.reduced_less_than_discrete
    kind: claim
    seed: thesis
    where: "sec. 3.2.1 ('reduced but not as efficiently as the discrete gust cases')"
    says: "the root moment is reduced less in turbulence than in the 1-cos gust at 90 m/s"
    form: {"less_than": ["dryden", "discrete"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.dryden_110.open_loop_unstable
    kind: claim
    seed: thesis
    where: "sec. 3.2.2 ('the aircraft experiences instability'; amplitude 'growing in the open loop case')"
    says: "the open loop is unstable at 110 m/s in turbulence"
    form: {"unstable": {"at": [110], "unit": "m/s"}}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.dryden_110.lqr_suppresses
    kind: claim
    seed: thesis
    where: "sec. 3.2.2 ('the LQR controller is able to suppress this instability')"
    says: "the LQR suppresses the growth in turbulence at 110 m/s"
    form: {"holds": true}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.dryden_120.quicker_than_110
    kind: claim
    seed: thesis
    where: "sec. 3.2.3 ('plunges at a much greater rate than the 110 m/s case')"
    says: "in turbulence the open loop plunges more at 120 than at 110 m/s"
    form: {"greater_than": ["plunge_120", "plunge_110"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.dryden_120.lqr_suppresses
    kind: claim
    seed: thesis
    where: "sec. 3.2.3, fig. 3.26 ('reducing the root bending moment ... by an order of magnitude')"
    says: "the LQR holds the aircraft in turbulence at 120 m/s and reduces the root moment"
    form: {"holds": true}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.nogust_120.open_loop_unstable
    kind: claim
    seed: thesis
    where: "sec. 3.3.1 ('the aircraft will experience instability without any other perturbations')"
    says: "unstable at 120 m/s without a gust"
    form: {"unstable": {"at": [120], "unit": "m/s"}}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.nogust_120.plunges_faster_than_gust_cases
    kind: claim
    seed: thesis
    where: "sec. 3.3.1, fig. 3.28 ('plunges ... at a higher rate than either gust case')"
    says: "without a gust the aircraft plunges more than in either gust case at 120 m/s"
    form: {"greater_than": ["nogust", "gust"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.nogust_120.elevator_minimal
    kind: claim
    seed: thesis
    where: "sec. 3.3.1, fig. 3.31 ('minimal deflections')"
    says: "without a gust the elevator deflects less than in the gust cases at 120 m/s"
    form: {"less_than": ["nogust", "gust"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.controller_fails_125
    kind: claim
    seed: thesis
    where: "sec. 3.3.2, fig. 3.32 ('the controller fails in such an extreme condition'; 'the closed loop performance is worse than that of the open loop')"
    says: "the closed loop is unstable at 125 m/s"
    form: {"unstable": {"at": [125], "unit": "m/s"}}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.controller_125_reduces_vibration
    kind: claim
    seed: thesis
    where: "sec. 3.3.2 ('the controller reduces the magnitude of the vibration in both the tip displacement and root bending moment')"
    says: "at 125 m/s the LQR still reduces the tip vibration"
    form: {"less_than": ["closed", "open"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.best_post_flutter
    kind: claim
    seed: thesis
    where: "sec. 4.1 ('seemed to perform best at the post flutter speed')"
    says: "the root-moment reduction is largest at 120 m/s, then 110, then 90"
    form: {"ordering": ["120", "110", "90"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.gust_profile_indifferent
    kind: claim
    seed: thesis
    where: "sec. 4.1 ('The two different gust profiles did not seem to affect the performance')"
    says: "the reduction is about the same in the 1-cos and the Dryden gust"
    form: {"holds": true}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.dryden_90.pitch_not_reduced
    kind: claim
    seed: thesis
    where: "sec. 4.1 ('did reduce the frequency but did not reduce the magnitude of the pitch angle')"
    says: "in turbulence at 90 m/s the LQR does not reduce the pitch magnitude"
    form: {"holds": true}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.delays_instability
    kind: claim
    seed: thesis
    where: "abstract ('delay the onset of unstable behavior')"
    says: "the LQR delays the onset of the instability"
    form: {"greater_than": ["closed", "open"]}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.rigid_states_no_benefit
    kind: claim
    seed: thesis
    where: "sec. 2.1.5 ('The rigid body motion state beta was included in certain cases but was found to not have a beneficial impact')"
    says: "weighting the rigid-body states brings no benefit"
    form: {"holds": true}
    note: "headline scenario (6096 m, chord streamwise)"
  - id: bwb.claim.sea_level.bending_stable_at_100
    kind: claim
    seed: thesis
    where: "sec. 2.1.6, fig. 2.6"
    says: "the coupled bending modes are stable at 100 m/s (initially stable)"
    form: {"stable": {"at": [100], "unit": "m/s"}}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.bending_unstable_at_125
    kind: claim
    seed: thesis
    where: "sec. 2.1.6, fig. 2.6 ('transition to unstable at 112 m/s')"
    says: "the coupled bending modes are unstable by 125 m/s"
    form: {"unstable": {"at": [125], "unit": "m/s"}}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.rigid_modes_stable
    kind: claim
    seed: thesis
    where: "sec. 2.1.6, fig. 2.7 ('the phugoid and short period modes are stable throughout the entire range')"
    says: "phugoid and short period stable from 100 to 125 m/s"
    form: {"stable": {"over": [100, 125], "unit": "m/s"}}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_90.open_loop_stable
    kind: claim
    seed: thesis
    where: "sec. 3.1.1 ('Although the open loop response is stable')"
    says: "open loop stable at 90 m/s in the 1-cos gust"
    form: {"holds": true}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_90.lqr_fewer_periods
    kind: claim
    seed: thesis
    where: "sec. 3.1.1, fig. 3.1 (seven periods reduced to three)"
    says: "the LQR reduces the pitch periods in the first 4 s"
    form: {"less_than": ["closed", "open"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_90.lqr_smaller_pitch
    kind: claim
    seed: thesis
    where: "sec. 3.1.1, fig. 3.1 (over 2 deg to under 1 deg)"
    says: "the LQR reduces the pitch amplitude"
    form: {"less_than": ["closed", "open"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_90.tip_reduced
    kind: claim
    seed: thesis
    where: "sec. 3.1.1, fig. 3.2"
    says: "less vibration and a reduced magnitude of the wing-tip displacement"
    form: {"less_than": ["closed", "open"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_90.root_moment_reduced
    kind: claim
    seed: thesis
    where: "sec. 3.1.1, fig. 3.3 ('reduced by 100 newton meters')"
    says: "the LQR reduces the root bending moment"
    form: {"less_than": ["closed", "open"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_110.frequency_higher_than_90
    kind: claim
    seed: thesis
    where: "sec. 3.1.2, fig. 3.5"
    says: "the open-loop pitch frequency is higher at 110 than at 90 m/s"
    form: {"greater_than": ["periods_110", "periods_90"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_110.loading_higher_than_90
    kind: claim
    seed: thesis
    where: "sec. 3.1.2, fig. 3.7"
    says: "the root moment is larger at 110 than at 90 m/s"
    form: {"greater_than": ["moment_110", "moment_90"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_110.lqr_fewer_periods
    kind: claim
    seed: thesis
    where: "sec. 3.1.2 ('from 11 to 5')"
    says: "the LQR reduces the pitch periods at 110 m/s"
    form: {"less_than": ["closed", "open"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_110.tip_reduced
    kind: claim
    seed: thesis
    where: "sec. 3.1.2, fig. 3.6"
    says: "the tip displacement is reduced at 110 m/s"
    form: {"less_than": ["closed", "open"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_110.root_moment_reduced
    kind: claim
    seed: thesis
    where: "sec. 3.1.2, fig. 3.7"
    says: "the root moment is reduced at 110 m/s"
    form: {"less_than": ["closed", "open"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_120.open_loop_unstable
    kind: claim
    seed: thesis
    where: "sec. 3.1.3 ('past its flutter boundary of 112 m/s and plunges'; 'unflyable within 10 seconds')"
    says: "the open loop is unstable at 120 m/s"
    form: {"unstable": {"at": [120], "unit": "m/s"}}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.discrete_120.lqr_controls
    kind: claim
    seed: thesis
    where: "sec. 3.1.3 ('The controller is able to effectively control this instability')"
    says: "the LQR holds the post-flutter aircraft in the 1-cos gust at 120 m/s"
    form: {"holds": true}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.dryden_90.open_loop_stable
    kind: claim
    seed: thesis
    where: "sec. 3.2.1 ('At 90 m/s the aircraft is still stable')"
    says: "open loop stable at 90 m/s in turbulence"
    form: {"holds": true}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.dryden_90.pitch_extremes_aligned
    kind: claim
    seed: thesis
    where: "sec. 3.2.1, fig. 3.14 ('minimum and maximum magnitudes of the open and closed response are closely aligned for the pitch angle')"
    says: "open and closed-loop pitch extremes closely aligned (Dryden, 90 m/s)"
    form: {"holds": true}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.dryden_90.reduced_less_than_discrete
    kind: claim
    seed: thesis
    where: "sec. 3.2.1 ('reduced but not as efficiently as the discrete gust cases')"
    says: "the root moment is reduced less in turbulence than in the 1-cos gust at 90 m/s"
    form: {"less_than": ["dryden", "discrete"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.dryden_110.open_loop_unstable
    kind: claim
    seed: thesis
    where: "sec. 3.2.2 ('the aircraft experiences instability'; amplitude 'growing in the open loop case')"
    says: "the open loop is unstable at 110 m/s in turbulence"
    form: {"unstable": {"at": [110], "unit": "m/s"}}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.dryden_110.lqr_suppresses
    kind: claim
    seed: thesis
    where: "sec. 3.2.2 ('the LQR controller is able to suppress this instability')"
    says: "the LQR suppresses the growth in turbulence at 110 m/s"
    form: {"holds": true}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.dryden_120.quicker_than_110
    kind: claim
    seed: thesis
    where: "sec. 3.2.3 ('plunges at a much greater rate than the 110 m/s case')"
    says: "in turbulence the open loop plunges more at 120 than at 110 m/s"
    form: {"greater_than": ["plunge_120", "plunge_110"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.dryden_120.lqr_suppresses
    kind: claim
    seed: thesis
    where: "sec. 3.2.3, fig. 3.26 ('reducing the root bending moment ... by an order of magnitude')"
    says: "the LQR holds the aircraft in turbulence at 120 m/s and reduces the root moment"
    form: {"holds": true}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.nogust_120.open_loop_unstable
    kind: claim
    seed: thesis
    where: "sec. 3.3.1 ('the aircraft will experience instability without any other perturbations')"
    says: "unstable at 120 m/s without a gust"
    form: {"unstable": {"at": [120], "unit": "m/s"}}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.nogust_120.plunges_faster_than_gust_cases
    kind: claim
    seed: thesis
    where: "sec. 3.3.1, fig. 3.28 ('plunges ... at a higher rate than either gust case')"
    says: "without a gust the aircraft plunges more than in either gust case at 120 m/s"
    form: {"greater_than": ["nogust", "gust"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.nogust_120.elevator_minimal
    kind: claim
    seed: thesis
    where: "sec. 3.3.1, fig. 3.31 ('minimal deflections')"
    says: "without a gust the elevator deflects less than in the gust cases at 120 m/s"
    form: {"less_than": ["nogust", "gust"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.controller_fails_125
    kind: claim
    seed: thesis
    where: "sec. 3.3.2, fig. 3.32 ('the controller fails in such an extreme condition'; 'the closed loop performance is worse than that of the open loop')"
    says: "the closed loop is unstable at 125 m/s"
    form: {"unstable": {"at": [125], "unit": "m/s"}}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.controller_125_reduces_vibration
    kind: claim
    seed: thesis
    where: "sec. 3.3.2 ('the controller reduces the magnitude of the vibration in both the tip displacement and root bending moment')"
    says: "at 125 m/s the LQR still reduces the tip vibration"
    form: {"less_than": ["closed", "open"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.best_post_flutter
    kind: claim
    seed: thesis
    where: "sec. 4.1 ('seemed to perform best at the post flutter speed')"
    says: "the root-moment reduction is largest at 120 m/s, then 110, then 90"
    form: {"ordering": ["120", "110", "90"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.gust_profile_indifferent
    kind: claim
    seed: thesis
    where: "sec. 4.1 ('The two different gust profiles did not seem to affect the performance')"
    says: "the reduction is about the same in the 1-cos and the Dryden gust"
    form: {"holds": true}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.dryden_90.pitch_not_reduced
    kind: claim
    seed: thesis
    where: "sec. 4.1 ('did reduce the frequency but did not reduce the magnitude of the pitch angle')"
    says: "in turbulence at 90 m/s the LQR does not reduce the pitch magnitude"
    form: {"holds": true}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.delays_instability
    kind: claim
    seed: thesis
    where: "abstract ('delay the onset of unstable behavior')"
    says: "the LQR delays the onset of the instability"
    form: {"greater_than": ["closed", "open"]}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
  - id: bwb.claim.sea_level.rigid_states_no_benefit
    kind: claim
    seed: thesis
    where: "sec. 2.1.5 ('The rigid body motion state beta was included in certain cases but was found to not have a beneficial impact')"
    says: "weighting the rigid-body states brings no benefit"
    form: {"holds": true}
    note: "scenario sea_level (sea-level density, chord read normal to the reference line, the default flow-normal section, wing flat-bending factor of the sweep nearest 112 m/s there): the same claim read again"
