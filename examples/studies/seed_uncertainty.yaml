# Uncertainty of the strut-braced wing's flutter answer (issue "the strut-braced wing answer"):
# the seed does not publish its sizing, masses or strut attachment (docs/sbw-reference.md Sec.
# 1), so brace's aircraft fills them in. This Latin hypercube varies those unpublished inputs
# over physical bounds and gives the distribution of V_f and f_f with and without P Kg; where
# the seed's 834.6 ft/s (254.4 m/s) at 3.859 Hz falls in it is the question
# (docs/calibration.md, "Uncertainty"). Nothing here is fitted: a flutter speed is an output.
# Bounds (each with its reason):
#   wing.skin_scale 0.5 .. 2          the skins of size_reference_skins() halved to doubled (the
#                                     seed's wing.f also sized for deflection, ours does not)
#   wing.nonstructural_areal_density 0 .. 50 kg/m^2  0 to about 10 lb/ft^2 of secondary
#                                     structure and systems (ours 4 lb/ft^2)
#   wing.nonstructural_chord_position 0.3 .. 0.7  its centre, fraction of the chord
#   wing.nonstructural_radius_of_gyration 0.2 .. 0.45  uniform (0.29) to LE/TE-heavy
#   strut.skin_thickness 2.5 .. 16 mm  sized for 3.75 x P_s (2.7 mm) to the rigid prop (15.7 mm)
#   fuselage_junction.z -8 .. -4 m    the strut's fuselage attachment (not given; ours -6.2 m)
#   strut.offset_stiffness_factor 1 .. 100   the seed's own range (Fig. 3.12: EI, 10 EI, 100 EI)
#   strut.nonstructural_mass_per_length 0 .. 30 kg/m  fairings
# Model: the coarse fidelity, 20 modes in the headline (ten are not converged on this aircraft;
# 20 against 30 modes moves V_f by 0.04-2.0 % along the junction sweep of
# SeedSbwTrends.DecisionsTwoAndThreeOnAConvergedModalBasis, so the per-point check, which
# doubles the cost, is off here: mode_counts []), Mach fixed at 0.75 (the seed's flutter point at sea level is
# M 0.748), sea level, g = 0.
# Run: brace study examples/studies/seed_uncertainty.yaml -o seed-uncertainty
#      /usr/bin/python3 scripts/plot_uncertainty.py seed-uncertainty
# Time: 200 points at ~10 s (one thread) -> about 17 min on 2 cores (bench/RESULTS.md).
brace_study: 1
name: seed aircraft uncertainty (unpublished inputs)
base:
  name: seed aircraft, 20 modes
  analysis: {altitude: 0 m, n_modes: 20}
parameters:
  wing.skin_scale: {range: [0.5, 2.0]}
  wing.nonstructural_areal_density: {range: [0.0, 50.0]}
  wing.nonstructural_chord_position: {range: [0.3, 0.7]}
  wing.nonstructural_radius_of_gyration: {range: [0.2, 0.45]}
  strut.skin_thickness: {range: [2.5 mm, 16 mm]}
  fuselage_junction.z: {range: [-8 m, -4 m]}
  strut.offset_stiffness_factor: {range: [1.0, 100.0]}
  strut.nonstructural_mass_per_length: {range: [0 kg/m, 30 kg/m]}
sample: {kind: latin_hypercube, n: 200, seed: 2001}
analyses: [trim, buckling, modes, flutter]
outputs:
  - with_pkg.flutter_speed
  - without_pkg.flutter_speed
  - with_pkg.flutter_frequency
  - without_pkg.flutter_frequency
  - with_pkg.flutter_mode
  - without_pkg.flutter_mode
  - with_pkg.criterion_speed
  - trim.strut_force
  - with_pkg.f1
  - with_pkg.vertical_f1
  - with_pkg.torsion_f1
plots: false
options:
  mach: 0.75
  mode_counts: []
  velocities: {linspace: [60 m/s, 500 m/s, 89]}
  generator: {wing_elements_inboard: 12, wing_elements_outboard: 6, strut_elements: 6, wing_chordwise_boxes: 4,
              wing_spanwise_boxes_inboard: 10, wing_spanwise_boxes_outboard: 6, strut_chordwise_boxes: 2,
              strut_spanwise_boxes: 6}
