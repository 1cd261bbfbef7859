# Bad input: a flutter speed as a calibration target (an aeroelastic answer is a prediction).
brace_calibrate: 1
parameters:
  wing.skin_scale: {start: 1.0, bounds: [0.5, 2.0]}
targets:
  - {output: with_pkg.flutter_speed, value: 254 m/s}
