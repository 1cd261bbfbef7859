# Benchmark (bench/bench_study.sh, the default part): junction_1000.yaml with 100 positions over
# the same range, 0.3 .. 1.0 of the half span, same fast fidelity (Mach 0.5 fixed, no
# cantilever, no K method): flutter with and without P Kg.
# Run: brace study bench/studies/junction_100.yaml -o DIR --no-plots --threads 2
# Time: ~0.3 s per point on 2 threads -> ~30 s.
brace_study: 1
name: junction sweep 100 (fast)
base: seed_reference
parameters:
  strut.junction.span_fraction: {linspace: [0.3, 1.0, 100]}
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
