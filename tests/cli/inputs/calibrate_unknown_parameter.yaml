# Bad input: a misspelt parameter and bounds in the wrong order.
brace_calibrate: 1
parameters:
  wing.skin_scael: {start: 1.0, bounds: [0.5, 2.0]}
  strut.skin_thickness: {bounds: [20 mm, 2 mm]}
targets:
  - {output: with_pkg.f1, value: 2.233 Hz}
