// The coarse fidelity of the strut-braced-wing reference analysis shared by the sbw tests and
// the seed-trend verification: 12 + 6 wing elements, 6 strut elements, 4 x (10 + 6) wing boxes,
// 2 x 6 strut boxes, PK only (no K method), no mode-count check (these tests assert laws of the
// 10-mode headline; the check has its own tests). About 0.7 s a point on 2 threads.
#pragma once
#include "brace/sbw/reference_analysis.hpp"

namespace brace::test {

inline sbw::ReferenceOptions coarse_reference_options() {
  sbw::ReferenceOptions o;
  o.generator.wing_elements_inboard = 12;
  o.generator.wing_elements_outboard = 6;
  o.generator.strut_elements = 6;
  o.generator.wing_chordwise_boxes = 4;
  o.generator.wing_spanwise_boxes_inboard = 10;
  o.generator.wing_spanwise_boxes_outboard = 6;
  o.generator.strut_chordwise_boxes = 2;
  o.generator.strut_spanwise_boxes = 6;
  o.k_method = false;
  o.mode_convergence.mode_counts = {};
  return o;
}

}  // namespace brace::test
