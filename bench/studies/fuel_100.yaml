# Benchmark (bench/bench_study.sh): 100 fuel fractions, 0 .. 1 of study::fuel_capacity, at the
# fixed planform of the reference aircraft, fast fidelity (as junction_1000.yaml; Mach 0.5
# fixed). Mesh and Mach are the same at every point, so the AIC sets of the first point serve
# all others: the case where reuse between points applies (compare with --no-reuse).
# Run: brace study bench/studies/fuel_100.yaml -o DIR --no-plots --threads 2
brace_study: 1
name: fuel sweep 100 (fast)
base: seed_reference
parameters:
  fuel.fraction: {linspace: [0.0, 1.0, 100]}
analyses: [trim, buckling, modes, flutter]
outputs:
  - with_pkg.flutter_speed
  - without_pkg.flutter_speed
  - with_pkg.flutter_frequency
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
