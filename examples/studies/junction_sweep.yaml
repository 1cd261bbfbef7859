# Seed Fig. 5.9: flutter speed of the strut-braced wing against the spanwise position of the
# wing-strut junction, with and without the strut-induced compressive force (P Kg), normalised
# by the reference configuration's flutter speed (V_ref, the base point's with P Kg).
# Run: brace study examples/studies/junction_sweep.yaml -o junction-sweep
# Time: 17 points (0.2 .. 1.0, the seed's range; 1.0 = the strut at the tip) + the reference,
# ~10 s per point at the default fidelity -> about 1.5 min on 2 cores.
brace_study: 1
name: junction sweep (seed Fig. 5.9)
base: seed_reference
parameters:
  strut.junction.span_fraction: {linspace: [0.2, 1.0, 17]}
analyses: [trim, buckling, modes, flutter]
reference: base
outputs:
  - with_pkg.flutter_ratio
  - without_pkg.flutter_ratio
  - with_pkg.flutter_speed
  - without_pkg.flutter_speed
  - with_pkg.flutter_frequency
  - with_pkg.flutter_mode
  - without_pkg.flutter_mode
  - with_pkg.criterion_speed
  - without_pkg.criterion_speed
  - with_pkg.first_crossing_speed
  - with_pkg.divergence_speed
  - buckling_factor
  - trim.strut_force
  - trim.alpha
  - with_pkg.f1
  - with_pkg.f2
  - with_pkg.f3
options:
  velocities: {linspace: [40 m/s, 500 m/s, 116]}
  mach: matched
response_surfaces:
  - {output: with_pkg.flutter_ratio, degree: 3}
