// Model updating (study/calibration.hpp) on a synthetic structural model: a cantilever beam whose
// bending stiffness, torsional stiffness and mass are scaled by named parameters. Targets are the
// model's own frequencies at known parameters; the calibration must recover those parameters
// (to 1e-6) from another start, say when a parameter is not identified by the data (frequencies
// fix only stiffness / mass ratios: scaling all three together changes nothing), name an active
// bound, and refuse an aeroelastic target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brace/core/error.hpp"
#include "brace/structure/assembly.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/study/calibration.hpp"

namespace {
using namespace brace;
using namespace brace::study;

class ScaledCantilever final : public ParameterisedModel {
 public:
  const std::vector<ParameterInfo>& parameters() const override {
    static const std::vector<ParameterInfo> p = {
        {"bending_scale", "1", "EI multiplier", ParameterKind::kReal},
        {"torsion_scale", "1", "GJ multiplier", ParameterKind::kReal},
        {"mass_scale", "1", "mass and inertia multiplier", ParameterKind::kReal},
        {"elements", "1", "element count", ParameterKind::kInteger}};
    return p;
  }
  std::optional<double> base_value(std::string_view name) const override {
    (void)find_parameter(parameters(), name);
    return name == "elements" ? 6.0 : 1.0;
  }
  void check_output(std::string_view name) const override {
    if (name == "f1" || name == "f2" || name == "f3" || name == "f4" || name == "flutter_speed") return;
    throw ArgumentError("unknown output '" + std::string(name) + "'");
  }
  std::string unavailable(std::string_view) const override { return {}; }
  bool needs_reference_speed(std::string_view) const override { return false; }
  bool is_aeroelastic_output(std::string_view name) const override { return name == "flutter_speed"; }
  std::vector<std::string> default_outputs(bool) const override { return {"f1", "f2", "f3", "f4"}; }
  std::string reference_output() const override { return "f1"; }
  void validate() const override {}
  void check_point(const std::vector<std::string>&, const std::vector<double>&) const override {}
  ModelEvaluation evaluate(const std::vector<std::string>& names, const std::vector<double>& x,
                           const std::vector<std::string>& outputs, std::optional<double>,
                           const std::shared_ptr<aero::AicCache>&) const override {
    double b = 1.0, t = 1.0, m = 1.0;
    for (std::size_t j = 0; j < names.size(); ++j) {
      if (names[j] == "bending_scale") b = x[j];
      if (names[j] == "torsion_scale") t = x[j];
      if (names[j] == "mass_scale") m = x[j];
    }
    structure::Model s;
    const int n = 6;
    for (int i = 0; i <= n; ++i) s.nodes.push_back({structure::NodeId{i + 1}, Eigen::Vector3d(1.0 * i, 0, 0)});
    for (int e = 0; e < n; ++e) {
      structure::BeamElement be;
      be.id = structure::ElementId{e + 1};
      be.node_a = structure::NodeId{e + 1};
      be.node_b = structure::NodeId{e + 2};
      be.orientation = Eigen::Vector3d::UnitZ();
      be.properties.EA = Polynomial{1e9};
      be.properties.GJ = Polynomial{4.35e4 * t};
      be.properties.EI_yy = Polynomial{4e9 * b};
      be.properties.EI_zz = Polynomial{2e6 * b};
      be.properties.mass = Polynomial{80.0 * m};
      be.properties.mass_inertia_cg = Polynomial{2.0 * m};
      s.beams.push_back(be);
    }
    s.supports.push_back({structure::NodeId{1}});
    s.reindex();
    structure::ModesOptions o;
    o.n_modes = 4;
    o.solver = structure::ModesOptions::Solver::kDense;
    const structure::ModesResult r = structure::solve_modes(structure::AssembledModel(s), o);
    ModelEvaluation ev;
    for (const auto& out : outputs) {
      OutputValue v;
      if (out[0] == 'f') v.value = r.frequency_hz[out[1] - '1'];
      ev.outputs.push_back(v);
    }
    return ev;
  }
  std::string signature() const override { return "scaled cantilever"; }
};

// f1: first vertical bending, (1.875^2 / 2 pi) sqrt(EI_zz / m L^4) = 2.46 sqrt(b / m) Hz; f2: first
// torsion, sqrt(GJ / I) / 4 L = 6.14 sqrt(t / m) Hz. Over the boxes [0.5, 2] of the tests the two
// never exchange places with each other or with the next modes (in-plane bending near 110 Hz,
// second bending above 10.9 Hz), so f1 and f2 are smooth functions of the parameters.
std::vector<CalibrationTarget> targets_at(const ScaledCantilever& m, double b, double t, double mass) {
  const auto e =
      m.evaluate({"bending_scale", "torsion_scale", "mass_scale"}, {b, t, mass}, {"f1", "f2"}, std::nullopt, nullptr);
  std::vector<CalibrationTarget> v;
  for (int i = 0; i < 2; ++i) v.push_back({"f" + std::to_string(i + 1), *e.outputs[i].value, 1.0, "synthetic"});
  return v;
}

TEST(Calibration, RecoversKnownParametersFromTheModelsOwnFrequencies) {
  const ScaledCantilever model;
  const auto targets = targets_at(model, 1.3, 0.7, 1.0);  // mass known: not a parameter
  CalibrationOptions o;
  o.progress = [](const std::string& s) { std::printf("  %s\n", s.c_str()); };
  const CalibrationResult r =
      calibrate(model, {{"bending_scale", 1.0, 0.5, 2.0}, {"torsion_scale", 1.0, 0.5, 2.0}}, targets, o);
  std::printf("%s", r.report().c_str());
  std::printf("recovered: bending %.12f (1.3), torsion %.12f (0.7)\n", r.values[0], r.values[1]);
  EXPECT_EQ(r.status, Status::kSuccess) << r.message;
  EXPECT_NEAR(r.values[0], 1.3, 1e-6);
  EXPECT_NEAR(r.values[1], 0.7, 1e-6);
  EXPECT_TRUE(r.identified[0] && r.identified[1]);
  EXPECT_FALSE(r.at_bound[0] || r.at_bound[1]);
  EXPECT_LT(r.final_cost, 1e-16);
}

TEST(Calibration, SaysWhichParametersTheDataDoNotIdentify) {
  const ScaledCantilever model;
  // Frequencies depend on EI / m and GJ / I only: (b, t, m) -> (s b, s t, s m) leaves them unchanged.
  const auto targets = targets_at(model, 1.2, 0.9, 1.1);
  const CalibrationResult r = calibrate(
      model, {{"bending_scale", 1.0, 0.5, 2.0}, {"torsion_scale", 1.0, 0.5, 2.0}, {"mass_scale", 1.0, 0.5, 2.0}},
      targets);
  std::printf("%s", r.report().c_str());
  const double s_min = r.singular_values[2] / r.singular_values[0];
  std::printf("smallest / largest singular value %.3e; null direction (%.3f, %.3f, %.3f)\n", s_min,
              r.singular_vectors(0, 2), r.singular_vectors(1, 2), r.singular_vectors(2, 2));
  EXPECT_EQ(r.status, Status::kPartial);
  EXPECT_NE(r.message.find("not identified"), std::string::npos);
  EXPECT_FALSE(r.identified[0] || r.identified[1] || r.identified[2]);
  EXPECT_EQ(s_min, 0.0);  // 2 targets, 3 parameters: the third direction is the null one
  // the null direction is the common scaling: (b, t, m) / range in the scaled variables
  const Eigen::Vector3d expect = Eigen::Vector3d(r.values[0], r.values[1], r.values[2]).normalized();
  EXPECT_NEAR(std::abs(r.singular_vectors.col(2).dot(expect)), 1.0, 1e-6);
  // the ratios are still fitted
  EXPECT_NEAR(r.values[0] / r.values[2], 1.2 / 1.1, 1e-6);
  EXPECT_NEAR(r.values[1] / r.values[2], 0.9 / 1.1, 1e-6);
}

TEST(Calibration, AnActiveBoundIsNamedAndBadRequestsAreRefused) {
  const ScaledCantilever model;
  const auto targets = targets_at(model, 1.9, 0.7, 1.0);
  const CalibrationResult r =
      calibrate(model, {{"bending_scale", 1.0, 0.5, 1.5}, {"torsion_scale", 1.0, 0.5, 2.0}}, targets);
  std::printf("%s", r.report().c_str());
  EXPECT_EQ(r.status, Status::kPartial);
  EXPECT_TRUE(r.at_bound[0]);
  EXPECT_NE(r.message.find("bending_scale is at its upper bound 1.5"), std::string::npos) << r.message;
  EXPECT_THROW((void)calibrate(model, {{"bending_scale", 1.0, 0.5, 2.0}}, {{"flutter_speed", 250.0}}),
               ArgumentError);  // an aeroelastic answer is never a target
  EXPECT_THROW((void)calibrate(model, {{"bending_scale", 3.0, 0.5, 2.0}}, targets), ArgumentError);  // start
  EXPECT_THROW((void)calibrate(model, {{"elements", 6.0, 2.0, 10.0}}, targets), ArgumentError);      // integer
  EXPECT_THROW((void)calibrate(model, {{"stiffness", 1.0, 0.5, 2.0}}, targets), ArgumentError);      // unknown
  EXPECT_THROW((void)calibrate(model, {{"bending_scale", 1.0, 0.5, 2.0}}, {}), ArgumentError);
}

}  // namespace
