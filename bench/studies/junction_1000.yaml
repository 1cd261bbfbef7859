# Benchmark (bench/bench_study.sh, issue 9 "Speed"): 1,000 junction positions of the reference
# aircraft, 0.3 .. 1.0 of the half span, flutter with and without P Kg, at the fast fidelity
# of tests/unit/study/small_settings.hpp (coarse beams and boxes, 37 velocities, 7 reduced
# frequencies, Mach 0.5 fixed; no cantilever, no K method). Each position has its own mesh, so
# the AIC cache reuses only within a point (the without-P Kg case hits the with-P Kg set).
# Run: brace study bench/studies/junction_1000.yaml -o DIR --no-plots --threads 2
# Time: ~0.3 s per point on 2 threads -> ~5 min.
brace_study: 1
name: junction sweep 1000 (fast)
base: seed_reference
parameters:
  strut.junction.span_fraction: {linspace: [0.3, 1.0, 1000]}
analyses: [trim, buckling, modes, flutter]
outputs:
  - with_pkg.flutter_speed
  - without_pkg.flutter_speed
  - with_pkg.flutter_frequency
  - without_pkg.flutter_frequency
  - with_pkg.flutter_mode
  - without_pkg.flutter_mode
  - buckling_factor
  - trim.strut_force
  - with_pkg.f1
  - without_pkg.f1
options:
  mode_counts: []          # the fast fidelity: no mode-count check (as tests/unit/study/small_settings.hpp)
  mach: 0.5
  velocities: {linspace: [60 m/s, 420 m/s, 37]}
  reduced_frequencies: [0.0, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0]
  generator:
    wing_elements_inboard: 12
    wing_elements_outboard: 6
    strut_elements: 6
    wing_chordwise_boxes: 3
    wing_spanwise_boxes_inboard: 6
    wing_spanwise_boxes_outboard: 4
    strut_chordwise_boxes: 2
    strut_spanwise_boxes: 4
plots: false
