// Small, fast settings of the SBW reference analysis for the study tests (a point in ~1 s).
#pragma once
#include "brace/sbw/reference_analysis.hpp"
#include "brace/study/sampling.hpp"

inline brace::sbw::ReferenceOptions small_reference_options() {
  brace::sbw::ReferenceOptions o;
  o.generator.wing_elements_inboard = 12;
  o.generator.wing_elements_outboard = 6;
  o.generator.strut_elements = 6;
  o.generator.wing_chordwise_boxes = 3;
  o.generator.wing_spanwise_boxes_inboard = 6;
  o.generator.wing_spanwise_boxes_outboard = 4;
  o.generator.strut_chordwise_boxes = 2;
  o.generator.strut_spanwise_boxes = 4;
  o.velocities = brace::study::linspace(60.0, 420.0, 37);
  o.reduced_frequencies = {0.0, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0};
  o.mach = 0.5;
  o.k_method = false;
  o.cantilever = false;
  o.mode_convergence.mode_counts = {};  // the check has its own tests; these test the runner
  return o;
}
