# Structural and aerodynamic model of the very flexible blended-wing-body (BWB) of notebook 09: the right half, as
# members of the strain-based beam (aselib.structures.strain_beam.StrainBeam.from_dict; aero surfaces for
# aselib.aero.strip.StripAerodynamics). SI units.
#
# Source: W. Su and C. E. S. Cesnik, "Nonlinear aeroelasticity of a very flexible blended-wing-body aircraft",
# J. Aircraft 47(5), 2010, 1539-1553 (doi 10.2514/1.47317), and W. Su, PhD thesis, University of Michigan, 2008.
# The thesis reproduced here (Chiego) prints none of these numbers (it refers to Su & Cesnik); the values were
# transcribed from the open AeroBeams.jl code (function create_BWB, which cites the two works above), read for
# facts only. Chiego's "larger flat bending rigidity in the wings" is not given: it is the named calibration of
# notebook 09 (factor on wing EI_flat), not applied here.
#
# Frame: base (body) frame at the aircraft centreline, x along the right wing, y forward (towards the nose),
# z up (thesis sec. 2.1.1, figure 2.1). Beam frames: w_x along the reference line, w_y towards the leading edge.
name: bwb_right_half
source: Su & Cesnik, J. Aircraft 47(5) 2010; Su PhD thesis 2008; transcribed via AeroBeams.jl create_BWB
units: SI
n_gauss: 3
sections:
  body:
    EA: {value: 1.69e8, unit: N, source: Su & Cesnik 2010 (via AeroBeams create_BWB)}
    GJ: {value: 2.25e6, unit: N m^2, source: Su & Cesnik 2010}
    EI_flat: {value: 7.5e5, unit: N m^2, source: Su & Cesnik 2010}
    EI_edge: {value: 3.5e7, unit: N m^2, source: Su & Cesnik 2010}
    mass_per_length: {value: 50.0, unit: kg/m, source: Su & Cesnik 2010}
    i_yy: {value: 0.7, unit: kg m, source: 'Su & Cesnik 2010 (rho I_y, flat-bending rotary inertia)'}
    i_zz: {value: 22.0, unit: kg m, source: 'Su & Cesnik 2010 (rho I_z, edge-bending rotary inertia)'}
    note: 'i_xx (torsion) = i_yy + i_zz by the perpendicular-axis theorem (assumption: source gives rho I_y, rho I_z
      only); mass centre on the reference axis (assumption: no offset printed)'
  wing:
    EA: {value: 1.55e8, unit: N, source: Su & Cesnik 2010}
    GJ: {value: 1.1e4, unit: N m^2, source: Su & Cesnik 2010}
    EI_flat: {value: 1.17e4, unit: N m^2, source: Su & Cesnik 2010}
    EI_edge: {value: 1.3e5, unit: N m^2, source: Su & Cesnik 2010}
    mass_per_length: {value: 6.2, unit: kg/m, source: Su & Cesnik 2010}
    i_yy: {value: 5.0e-4, unit: kg m, source: Su & Cesnik 2010}
    i_zz: {value: 4.62e-3, unit: kg m, source: Su & Cesnik 2010}
    note: i_xx = i_yy + i_zz (assumption, as for the body)
members:
  - name: body
    section: body
    n_elements: 3
    start: {value: [0.0, 0.0, 0.0], unit: m, source: 'centreline key point (AeroBeams kp1)'}
    end: {value: [0.889, 0.128524, 0.0], unit: m, source: 'body/wing junction, 0.889 m outboard, 0.1285 m forward
      (AeroBeams kp2 = (0.889, -0.997712 + 1.126236))'}
    leading_edge: [0.0, 1.0, 0.0]
  - name: wing
    section: wing
    n_elements: 8
    parent: body
    end: {value: [3.248152, -1.233678, 0.0], unit: m, source: 'wing tip (AeroBeams kp3 = (3.248152, -2.359914 +
      1.126236)); about 30 deg sweep'}
    leading_edge: [0.0, 1.0, 0.0]
lumped_masses:
  - {name: body mass, member: body, node: 0, mass: {value: 40.0, unit: kg, source: Su & Cesnik 2010},
     offset: {value: [0.0, 0.891968, 0.0], unit: m, source: 'on the centreline, 0.892 m forward of the reference
       line (AeroBeams create_BWB)'},
     note: 'one of the two 40 kg centreline masses; the half model carries one'}
  - {name: wing node 0, member: wing, node: 0, mass: 2.0, source: '2 kg at each of the 9 wing nodes (Su & Cesnik 2010)'}
  - {name: wing node 1, member: wing, node: 1, mass: 2.0}
  - {name: wing node 2, member: wing, node: 2, mass: 2.0}
  - {name: wing node 3, member: wing, node: 3, mass: 2.0}
  - {name: wing node 4, member: wing, node: 4, mass: 2.0}
  - {name: wing node 5, member: wing, node: 5, mass: 2.0}
  - {name: wing node 6, member: wing, node: 6, mass: 2.0}
  - {name: wing node 7, member: wing, node: 7, mass: 2.0}
  - {name: wing node 8, member: wing, node: 8, mass: 2.0}
strip_section:
  value: flow_normal
  source: 'the section of a swept member as both published codes of this aircraft formulate it: AeroBeams.jl
    (L. G. P. dos Santos, open Julia code, src/Aerodynamics.jl and src/AeroProperties.jl, the versions whose
    documented BWB flutter example docs/src/literate/BWBflutter.md finds 132.5 m/s at sea level) resolves each
    strip in a basis W, the beam basis yawed by the sweep, so the section pitches about the axis normal to the flight
    direction and its cm0, elevon and cd0 multiply the streamwise section''s 1/2 rho U^2 c cos^2(sweep); UM/NAST
    (2024 version, trim table shipped with AeroBeams.jl, test/referenceData/BWB/trimAoA.txt and trimDelta.txt)
    trims this aircraft as that formulation does (notebook 09, table peers_trim: within 0.03 deg of angle of
    attack and 0.2 deg of elevon at 80-160 m/s, the beam-normal section 0.15-0.4 deg and 1.1 deg off)'
  note: 'aselib.aero.strip.FlowNormalStrips; "beam_normal" (the section normal to the reference line pitching about
    it, the thesis''s w frame, sec. 2.1.1) is notebook 09''s comparison case (variants change "beam_normal")'
aero:
  - member: body
    chord: {value: [1.38557, 0.54864], unit: m, source: 'root to body/wing junction, linear (Su & Cesnik 2010)'}
    chord_direction: {value: streamwise, source: 'the tabulated chords read as streamwise (along the flight
      direction), so each strip normal to the reference line has the chord c cos(sweep), sweep from the member''s
      key points: the reading of AeroBeams.jl (L. G. P. dos Santos, open Julia code, create_BWB and the strip loads
      f = 1/2 rho U^2 c cos^2(sweep) of its 2024 versions, src/Aerodynamics.jl), whose documented BWB flutter
      example (docs/src/literate/BWBflutter.md) finds 132.5 m/s at sea level beside UM/NAST''s 137.7 m/s; the
      later AeroBeams versions read the chord as normal (streamwise chord c / cos(sweep); their example finds
      118.1 m/s): notebook 09 shows both readings. Su & Cesnik''s own definition could not be checked'}
    ref_axis: {value: [0.6438, 0.4560], unit: '-', source: 'reference line position from the leading edge, chord
      fraction, linear along the body'}
    lift_slope: {value: 6.2832, unit: 1/rad, source: '2 pi (Su & Cesnik 2010; compressibility correction not applied
      here)'}
    cd0: {value: 0.01, unit: '-', source: Su & Cesnik 2010}
    cm0: {value: 0.10, unit: '-', source: 'Su & Cesnik 2010 (about the aerodynamic centre, nose up)'}
  - member: wing
    chord: {value: 0.54864, unit: m, source: Su & Cesnik 2010}
    chord_direction: {value: streamwise, source: 'as for the body (AeroBeams.jl create_BWB: c = 0.54864 m, sweep
      from the key points, 30.0 deg)'}
    ref_axis: {value: 0.4560, unit: '-', source: Su & Cesnik 2010}
    lift_slope: {value: 6.2832, unit: 1/rad, source: 2 pi}
    cd0: {value: 0.01, unit: '-', source: Su & Cesnik 2010}
    cm0: {value: 0.10, unit: '-', source: Su & Cesnik 2010}
    flap:
      name: elevon
      span: {value: [0.0, 0.75], unit: '-', source: 'fractions of the wing length from its root: AeroBeams puts the
        right elevon on [0, 3/4] (hinge at 75 % chord); it can also be read as the outer 3/4 - ambiguous, not settled
        (Su & Cesnik 2010 fig. 1 not at hand); notebook 09 uses this one surface as its elevon'}
      cl_delta: {value: 3.518, unit: 1/rad, source: 'Su & Cesnik 2010 (c_n,delta)'}
      cm_delta: {value: -0.461, unit: 1/rad, source: Su & Cesnik 2010}
      cd_delta: {value: 0.0123, unit: 1/rad, source: Su & Cesnik 2010}
