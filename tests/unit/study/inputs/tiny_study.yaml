# A small, fast study for the CLI and MPI tests (coarse model, fixed Mach): ~1 s per point.
brace_study: 1
name: tiny
parameters:
  strut.junction.span_fraction: [0.6, 0.65, 0.7]
  compressive_force: [0, 1]
analyses: [trim, buckling, flutter]
reference: base
outputs: [with_pkg.flutter_ratio, with_pkg.flutter_speed, without_pkg.flutter_speed, with_pkg.flutter_mode, buckling_factor, with_pkg.f1, with_pkg.mode_count_flagged]
plots: false
options:
  mach: 0.5
  velocities: {linspace: [60 m/s, 420 m/s, 37]}
  reduced_frequencies: [0.0, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0]
  mode_counts: [10, 20]
  generator:
    wing_elements_inboard: 12
    wing_elements_outboard: 6
    strut_elements: 6
    wing_chordwise_boxes: 3
    wing_spanwise_boxes_inboard: 6
    wing_spanwise_boxes_outboard: 4
    strut_chordwise_boxes: 2
    strut_spanwise_boxes: 4
