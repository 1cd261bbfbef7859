// A study's validation, outputs and one point's evaluation (with a stand-in analysis, and a
// failing one: the failure is recorded, not thrown).
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "brace/core/error.hpp"
#include "brace/sbw/study_model.hpp"
#include "brace/study/study.hpp"

namespace {
using namespace brace::study;
using brace::sbw::ReferenceResult;

// V_f = 200 + 100 eta (m/s) with P Kg, 10 % more without; no cantilever flutter.
ReferenceResult fake(const brace::sbw::SbwConfiguration& c, const brace::sbw::ReferenceOptions&) {
  ReferenceResult r;
  r.with_preload.flutter_speed = 200.0 + 100.0 * c.junction_eta;
  r.with_preload.flutter_frequency = 3.0;
  r.with_preload.flutter_branch = 1;
  r.without_preload.flutter_speed = 1.1 * *r.with_preload.flutter_speed;
  r.without_preload.flutter_frequency = 3.1;
  r.without_preload.flutter_branch = 1;
  r.with_preload.modes.frequency_hz = Eigen::Vector3d(1.0, 2.0, 3.0);
  r.trim.alpha = 0.05;
  r.trim.strut_force = 1e5;
  r.buckling_factor = 4.0;
  return r;
}

std::shared_ptr<brace::sbw::StudyModel> model_with(const brace::sbw::StudyAnalysis& analysis, bool cantilever = false) {
  brace::sbw::ReferenceOptions o;
  o.cantilever = cantilever;
  return std::make_shared<brace::sbw::StudyModel>(brace::sbw::SbwConfiguration::seed_reference(), o, false, analysis);
}

Study junction_study(const brace::sbw::StudyAnalysis& analysis = fake) {
  Study s;
  s.name = "junction";
  s.model = model_with(analysis);
  s.sample = grid_sample({"strut.junction.span_fraction"}, {{0.5, 0.6, 0.7}});
  s.outputs = {
      "with_pkg.flutter_speed", "with_pkg.flutter_ratio", "without_pkg.flutter_mode", "with_pkg.f3", "with_pkg.f4",
      "buckling_factor"};
  s.reference_speed = 250.0;
  return s;
}

TEST(Study, OutputsOfAPointAndTheRatio) {
  const Study s = junction_study();
  s.validate();
  const PointResult p = evaluate_point(s, 1, {0.6}, 250.0, nullptr);
  std::printf("point 1: status %s, reason: %s\n", std::string(to_string(p.status)).c_str(), p.reason.c_str());
  ASSERT_EQ(p.outputs.size(), 6u);
  EXPECT_DOUBLE_EQ(*p.outputs[0], 260.0);
  EXPECT_DOUBLE_EQ(*p.outputs[1], 260.0 / 250.0);
  EXPECT_EQ(*p.outputs[2], 2.0);  // 1-based
  EXPECT_EQ(*p.outputs[3], 3.0);
  EXPECT_FALSE(p.outputs[4].has_value());  // only 3 modes
  EXPECT_EQ(p.status, PointStatus::kPartial);
  EXPECT_NE(p.reason.find("with_pkg.f4"), std::string::npos);
  // the fake's trim status is success but buckling too: present
  EXPECT_EQ(*p.outputs[5], 4.0);
}

TEST(Study, AFailingAnalysisIsRecordedWithItsReason) {
  const brace::sbw::StudyAnalysis boom = [](const brace::sbw::SbwConfiguration&,
                                            const brace::sbw::ReferenceOptions&) -> ReferenceResult {
    throw std::runtime_error("model generator: element 1007 not positive definite");
  };
  const Study s = junction_study(boom);
  const PointResult p = evaluate_point(s, 0, {0.5}, 250.0, nullptr);
  EXPECT_EQ(p.status, PointStatus::kFailed);
  EXPECT_EQ(p.reason, "model generator: element 1007 not positive definite");
  EXPECT_EQ(p.outputs.size(), 6u);
  for (const auto& o : p.outputs) EXPECT_FALSE(o.has_value());
}

TEST(Study, ValidationNamesTheProblem) {
  Study s = junction_study();
  s.outputs = {"with_pkg.fluter_speed"};
  try {
    s.validate();
    FAIL();
  } catch (const brace::ArgumentError& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("did you mean 'with_pkg.flutter_speed'"), std::string::npos);
  }
  s = junction_study();
  s.reference_speed.reset();
  EXPECT_THROW(s.validate(), brace::ArgumentError);  // a ratio without V_ref
  s = junction_study();
  s.sample = grid_sample({"strut.junction.span_fraction"}, {{0.5, 1.5}});
  try {
    s.validate();
    FAIL();
  } catch (const brace::ArgumentError& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("point 1"), std::string::npos);
  }
  s = junction_study();
  s.outputs = {"cantilever.flutter_speed"};
  EXPECT_THROW(s.validate(), brace::ArgumentError);  // the model's options have no cantilever analysis
  s.model = model_with(fake, true);
  EXPECT_NO_THROW(s.validate());
  EXPECT_NE(junction_study().signature(), s.signature());  // the model's options are in it
  s.model.reset();
  EXPECT_THROW(s.validate(), brace::ArgumentError);  // no model
}

}  // namespace
