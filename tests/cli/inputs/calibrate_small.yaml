# A small calibration for the CLI tests: one parameter, one target, a coarse beam model.
brace_calibrate: 1
name: small
base: seed_reference
options:
  generator: {wing_elements_inboard: 8, wing_elements_outboard: 4, strut_elements: 4,
              wing_chordwise_boxes: 2, wing_spanwise_boxes_inboard: 4, wing_spanwise_boxes_outboard: 2,
              strut_chordwise_boxes: 1, strut_spanwise_boxes: 2}
parameters:
  wing.skin_scale: {start: 1.0, bounds: [0.5, 2.0]}
targets:
  - {output: with_pkg.f3, value: 3.6 Hz, source: "a test value"}
