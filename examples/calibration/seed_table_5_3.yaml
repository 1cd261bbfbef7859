# Model updating of the seed's strut-braced wing to its published structural data (issue "the
# strut-braced wing answer"): the beam model's natural frequencies with the 1 g preload (seed
# Table 5.3, beam model with P, modes 1-7) and the buckling safety factor 2.52 at the junction
# 0.68 (seed Sec. 3.9, on P_s = 215,387 lbf). The parameters are inputs the seed does not
# publish, with physical bounds (docs/calibration.md). A flutter speed is never a target: it is
# predicted afterwards (brace run OUT/calibrated.yaml).
# Run: brace calibrate examples/calibration/seed_table_5_3.yaml -o seed-calibration
brace_calibrate: 1
name: seed Table 5.3 and Sec. 3.9
base: seed_reference
parameters:
  wing.skin_scale: {start: 1.0, bounds: [0.3, 3.0]}          # every wing skin thickness x
  wing.nonstructural_areal_density: {bounds: [0.0, 150.0]}   # kg/m^2 (base 19.53 = 4 lb/ft^2)
  wing.nonstructural_chord_position: {bounds: [0.2, 0.8]}    # chord fraction of its centre
  strut.skin_thickness: {bounds: [2 mm, 30 mm]}              # the strut's area
  fuselage_junction.z: {bounds: [-8 m, -3 m]}                # strut attachment height
  strut.offset_stiffness_factor: {bounds: [0.5, 100.0]}
targets:
  - {output: with_pkg.f1, value: 2.233 Hz, source: "seed Table 5.3, beam with P, mode 1"}
  - {output: with_pkg.f2, value: 3.073 Hz, source: "seed Table 5.3, mode 2"}
  - {output: with_pkg.f3, value: 3.720 Hz, source: "seed Table 5.3, mode 3"}
  - {output: with_pkg.f4, value: 4.784 Hz, source: "seed Table 5.3, mode 4"}
  - {output: with_pkg.f5, value: 6.656 Hz, source: "seed Table 5.3, mode 5"}
  - {output: with_pkg.f6, value: 8.538 Hz, source: "seed Table 5.3, mode 6"}
  - {output: with_pkg.f7, value: 9.170 Hz, source: "seed Table 5.3, mode 7"}
  - {output: buckling.strut_force_ratio, value: 2.52, source: "seed Sec. 3.9 (junction 0.68, on P_s)"}
solver: {max_iterations: 40}
