# The published sea-level stability results of the same BWB (Su & Cesnik's data, wing EI_flat factor 1) by two
# other codes, used by notebook 09 to explain the difference between ours and theirs. Values as published.
#
# UM/NAST: the University of Michigan's Nonlinear Aeroelastic Simulation Tool, 2024 version (C. E. S. Cesnik's
# group; not the version of W. Su's 2008 thesis). Its trim and eigenvalue tables of this aircraft are published as
# reference data of the open AeroBeams.jl code (L. G. P. dos Santos, AeroBeams.jl, open Julia code,
# test/referenceData/BWB: trimAoA.txt, trimDelta.txt, freqs.txt, damps.txt; whole aircraft in free flight at sea
# level, 30-160 m/s in 5 m/s steps; frequencies in Hz, damping as the real part of the root in 1/s, as plotted by
# AeroBeams' documented example docs/src/literate/BWBflutter.md). The rows kept here are the modes notebook 09
# compares (numbering of the files: row 1 of the eigenvalue tables is the speed).
name: bwb_peers_sea_level
units: as given per entry
umnast:
  source: 'UM/NAST 2024 version, reference data shipped with AeroBeams.jl (L. G. P. dos Santos, open Julia code,
    test/referenceData/BWB)'
  speeds: {value: [30, 35, 40, 45, 50, 55, 60, 65, 70, 75, 80, 85, 90, 95, 100, 105, 110, 115, 120, 125, 130, 135,
                   140, 145, 150, 155, 160], unit: m/s, source: 'first row of each file'}
  flutter_speed: {value: 137.7, unit: m/s, source: 'AeroBeams.jl docs/src/literate/BWBflutter.md ("UM/NAST, which
      predicts the flutter speed at 137.7 m/s"); the linear interpolation of the damps.txt row below between 135 and
      140 m/s'}
  flutter_frequency: {value: 47.5, unit: rad/s, source: 'AeroBeams.jl test/examples/eigenAeroelastic/BWBflutter.jl
      (UM/NAST "around 137.7 m/s and 47.5 rad/s")'}
  trim_root_aoa: {unit: deg, source: trimAoA.txt, value: [1.5674e+01, 1.0817e+01, 7.7097e+00, 5.5977e+00,
      4.0969e+00, 2.9935e+00, 2.1599e+00, 1.5162e+00, 1.0099e+00, 6.0552e-01, 2.7821e-01, 1.0250e-02, -2.1133e-01,
      -3.9620e-01, -5.5166e-01, -6.8334e-01, -7.9562e-01, -8.9194e-01, -9.7504e-01, -1.0471e+00, -1.1100e+00,
      -1.1650e+00, -1.2134e+00, -1.2563e+00, -1.2943e+00, -1.3281e+00, -1.3585e+00]}
  trim_elevon: {unit: deg, source: trimDelta.txt, value: [-2.1524e+01, -1.3720e+01, -8.4713e+00, -4.8428e+00,
      -2.2603e+00, -3.7469e-01, 1.0320e+00, 2.1005e+00, 2.9246e+00, 3.5687e+00, 4.0783e+00, 4.4861e+00, 4.8164e+00,
      5.0872e+00, 5.3124e+00, 5.5026e+00, 5.6662e+00, 5.8097e+00, 5.9384e+00, 6.0563e+00, 6.1669e+00, 6.2728e+00,
      6.3763e+00, 6.4792e+00, 6.5829e+00, 6.6886e+00, 6.7972e+00]}
  modes:
    critical_7p9hz:
      note: 'the symmetric mode at 7.89 Hz at 30 m/s whose damping crosses zero between 135 and 140 m/s (row 5 of
        freqs.txt and damps.txt)'
      frequency: {unit: Hz, source: freqs.txt row 5, value: [7.8932, 7.8918, 7.8910, 7.8904, 7.8899, 7.8895,
          7.8892, 7.8888, 7.8884, 7.8879, 7.8873, 7.8864, 7.8852, 7.8834, 7.8810, 7.8774, 7.8722, 7.8644, 7.8521,
          7.8315, 7.7926, 7.6923, 7.4489, 7.6447, 7.9878, 8.6142, 9.1760]}
      real_part: {unit: 1/s, source: damps.txt row 5, value: [-0.62089, -0.61908, -0.61911, -0.61970, -0.62052,
          -0.62153, -0.62271, -0.62412, -0.62582, -0.62784, -0.63031, -0.63336, -0.63719, -0.64211, -0.64846,
          -0.65692, -0.66851, -0.68503, -0.70979, -0.74980, -0.82279, -0.98936, 0.86563, 2.8312, 4.0850, 5.8394,
          9.8637]}
    first_bending:
      note: 'the symmetric first bending mode, 3.26 Hz at 30 m/s, its frequency rising with speed (row 3)'
      frequency: {unit: Hz, source: freqs.txt row 3, value: [3.2562, 3.2824, 3.3119, 3.3454, 3.3833, 3.4265, 3.4758,
          3.5323, 3.5980, 3.6750, 3.7664, 3.8757, 4.0066, 4.1627, 4.3469, 4.5626, 4.8135, 5.1046, 5.4429, 5.8385,
          6.3087, 6.9032, 7.7060, 8.1212, 8.3919, 8.3062, 8.1739]}
      real_part: {unit: 1/s, source: damps.txt row 3, value: [-0.78078, -0.93848, -1.1008, -1.2718, -1.4548,
          -1.6532, -1.8706, -2.1105, -2.3761, -2.6690, -2.9877, -3.3256, -3.6695, -4.0017, -4.3019, -4.5508, -4.7292,
          -4.8160, -4.7829, -4.5851, -4.1434, -3.2946, -3.9862, -4.0626, -2.4735, -0.49655, -0.30548]}
    antisymmetric_13p8hz:
      note: 'the antisymmetric mode at 13.84 Hz (row 6): its real part does not change with speed (structural
        damping only)'
      frequency: {unit: Hz, source: freqs.txt row 6, value: [13.840, 13.839, 13.839, 13.838, 13.837, 13.836,
          13.835, 13.833, 13.831, 13.828, 13.824, 13.820, 13.815, 13.809, 13.802, 13.793, 13.783, 13.771, 13.757,
          13.740, 13.721, 13.699, 13.673, 13.642, 13.606, 13.563, 13.513]}
      real_part: {unit: 1/s, source: damps.txt row 6, value: [-1.8963, -1.8946, -1.8943, -1.8943, -1.8944, -1.8945,
          -1.8945, -1.8946, -1.8946, -1.8945, -1.8944, -1.8943, -1.8942, -1.8941, -1.8940, -1.8940, -1.8942, -1.8946,
          -1.8956, -1.8973, -1.9005, -1.9062, -1.9161, -1.9338, -1.9657, -2.0244, -2.1358]}
aerobeams:
  streamwise:
    flutter_speed: {value: 132.5, unit: m/s, source: 'AeroBeams.jl docs/src/literate/BWBflutter.md (commit 34510b07):
        "one of the modes crosses the zero-damping barrier at approximately 132.5 m/s"'}
    grid_step: {value: 5.0, unit: m/s, source: 'the same example: URange = collect(30:5:150)'}
    note: 'chord read streamwise (create_BWB: c = 0.54864 m, sweep from the key points, loads
      1/2 rho U^2 c cos^2(sweep) in a basis W yawed by the sweep); Indicial (two-state Wagner) unsteady aerodynamics;
      create_BWB called without updateAirfoilParameters, whose default there is false, so the lift slope is the
      BWBAirfoil value built at Mach 0 (bounded to 0.01): 2 pi / sqrt(1 - 0.01^2), i.e. 2 pi; no structural damping set by
      create_BWB or the example; whole aircraft on light springs (1e-2)'
  normal:
    flutter_speed: {value: 118.1, unit: m/s, source: 'AeroBeams.jl test/examples/eigenAeroelastic/BWBflutter.jl
        (commit 4762de86): "The lowest flutter speed is computed by AeroBeams at approximately 118.1 m/s, at a
        frequency of 47.9 rad/s"'}
    flutter_frequency: {value: 47.9, unit: rad/s, source: the same example}
    note: 'later versions: the same 0.54864 m read as the chord normal to the beam (streamwise chord c / cos(sweep));
      Inflow (Peters) unsteady aerodynamics, 2 m/s grid'
