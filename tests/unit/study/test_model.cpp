// The study layer on a model that is not an aircraft (study/model.hpp): a toy parameterised
// model with closed-form outputs runs through validation, the thread runner (1 and 2 threads,
// bit-identical), the reference from the base, failures and missing outputs, and the central
// differences of study_sensitivities against the analytic derivatives. It is the proof that
// study knows no aircraft: this test links brace::study alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "brace/core/error.hpp"
#include "brace/study/results.hpp"
#include "brace/study/runner.hpp"
#include "brace/study/sensitivity.hpp"

namespace {
using namespace brace::study;

// A spring-mass oscillator: stiffness k [N/m], mass m [kg], an integer mode count n.
// Outputs: frequency = sqrt(k / m) / (2 pi) [Hz]; speed = 10 sqrt(k) [m/s]; ratio = speed / V_ref;
// energy = k m (empty when m > 4: "energy: not defined above 4 kg"). k < 0 throws.
class Oscillator final : public ParameterisedModel {
 public:
  double k = 100.0, m = 1.0, n = 2.0;

  const std::vector<ParameterInfo>& parameters() const override {
    static const std::vector<ParameterInfo> p = {{"stiffness", "N/m", "spring stiffness", ParameterKind::kReal},
                                                 {"mass", "kg", "mass", ParameterKind::kReal},
                                                 {"modes", "1", "mode count", ParameterKind::kInteger}};
    return p;
  }
  std::optional<double> base_value(std::string_view name) const override {
    if (name == "stiffness") return k;
    if (name == "mass") return m;
    if (name == "modes") return n;
    (void)find_parameter(parameters(), name);
    return std::nullopt;
  }
  void check_output(std::string_view name) const override {
    for (const char* o : {"frequency", "speed", "ratio", "energy"})
      if (name == o) return;
    std::string msg = "unknown output '" + std::string(name) + "'";
    if (auto s = nearest_name(name, {"frequency", "speed", "ratio", "energy"})) msg += " (did you mean '" + *s + "'?)";
    throw brace::ArgumentError(msg);
  }
  std::string unavailable(std::string_view) const override { return {}; }
  bool needs_reference_speed(std::string_view name) const override { return name == "ratio"; }
  std::vector<std::string> default_outputs(bool with_ratio) const override {
    std::vector<std::string> v = {"frequency", "speed"};
    if (with_ratio) v.emplace_back("ratio");
    return v;
  }
  std::string reference_output() const override { return "speed"; }
  void validate() const override {
    if (!(m > 0.0)) throw brace::ArgumentError("mass must be > 0");
  }
  void check_point(const std::vector<std::string>& names, const std::vector<double>& x) const override {
    const auto [kk, mm, nn] = apply(names, x);
    if (!(mm > 0.0)) throw brace::ArgumentError("mass must be > 0");
    (void)kk, (void)nn;
  }
  ModelEvaluation evaluate(const std::vector<std::string>& names, const std::vector<double>& x,
                           const std::vector<std::string>& outputs, std::optional<double> v_ref,
                           const std::shared_ptr<brace::aero::AicCache>&) const override {
    const auto [kk, mm, nn] = apply(names, x);
    if (kk < 0.0) throw std::runtime_error("negative stiffness");
    ModelEvaluation e;
    for (const auto& o : outputs) {
      OutputValue v;
      if (o == "frequency") v.value = std::sqrt(kk / mm) / (2.0 * M_PI);
      if (o == "speed") v.value = 10.0 * std::sqrt(kk);
      if (o == "ratio") {
        if (v_ref)
          v.value = 10.0 * std::sqrt(kk) / *v_ref;
        else
          v.missing = "ratio: no reference speed";
      }
      if (o == "energy") {
        if (mm <= 4.0)
          v.value = kk * mm;
        else
          v.missing = "energy: not defined above 4 kg";
      }
      e.outputs.push_back(v);
    }
    return e;
  }
  std::string signature() const override {
    return "oscillator " + std::to_string(k) + " " + std::to_string(m) + " " + std::to_string(n);
  }

 private:
  std::tuple<double, double, double> apply(const std::vector<std::string>& names, const std::vector<double>& x) const {
    double kk = k, mm = m, nn = n;
    for (std::size_t j = 0; j < names.size() && j < x.size(); ++j) {
      check_parameter_value(find_parameter(parameters(), names[j]), x[j]);
      if (names[j] == "stiffness") kk = x[j];
      if (names[j] == "mass") mm = x[j];
      if (names[j] == "modes") nn = x[j];
    }
    return {kk, mm, nn};
  }
};

Study oscillator_study() {
  Study s;
  s.name = "oscillator";
  s.model = std::make_shared<Oscillator>();
  s.sample = grid_sample({"stiffness", "mass"}, {{-50.0, 25.0, 100.0, 400.0}, {1.0, 2.0, 8.0}});
  s.outputs = {"frequency", "ratio", "energy"};
  s.reference_from_base = true;
  return s;
}

TEST(StudyModel, ValidationUsesTheModelsNamesAndRules) {
  Study s = oscillator_study();
  EXPECT_NO_THROW(s.validate());
  s.sample = grid_sample({"stifness"}, {{1.0}});
  try {
    s.validate();
    FAIL();
  } catch (const brace::ArgumentError& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("did you mean 'stiffness'"), std::string::npos);
  }
  s = oscillator_study();
  s.sample = grid_sample({"modes"}, {{2.5}});
  EXPECT_THROW(s.validate(), brace::ArgumentError);  // an integer parameter
  s = oscillator_study();
  s.sample = grid_sample({"mass"}, {{1.0, -1.0}});
  try {
    s.validate();
    FAIL();
  } catch (const brace::ArgumentError& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("point 1 (mass = -1): mass must be > 0"), std::string::npos);
  }
  s = oscillator_study();
  s.reference_from_base = false;
  EXPECT_THROW(s.validate(), brace::ArgumentError);  // a ratio without V_ref
  s = oscillator_study();
  s.outputs = {"frequncy"};
  EXPECT_THROW(s.validate(), brace::ArgumentError);
  s.model.reset();
  EXPECT_THROW(s.validate(), brace::ArgumentError);  // no model
}

TEST(StudyModel, RunnerGivesTheClosedFormsOnOneAndTwoThreads) {
  RunnerOptions o;
  o.threads = 1;
  const StudyResult r1 = run_study(oscillator_study(), o);
  o.threads = 2;
  const StudyResult r2 = run_study(oscillator_study(), o);
  std::printf("%s%s", table_csv(r1).c_str(), r1.report().c_str());
  EXPECT_EQ(table_csv(r1), table_csv(r2));
  ASSERT_TRUE(r1.complete);
  ASSERT_TRUE(r1.reference_speed.has_value());
  EXPECT_EQ(*r1.reference_speed, 100.0);  // 10 sqrt(100) at the base
  ASSERT_EQ(r1.points.size(), 12u);
  int failed = 0, partial = 0;
  for (const auto& p : r1.points) {
    const double k = p.parameters[0], m = p.parameters[1];
    if (k < 0.0) {
      EXPECT_EQ(p.status, PointStatus::kFailed);
      EXPECT_EQ(p.reason, "negative stiffness");
      ++failed;
      continue;
    }
    EXPECT_EQ(*p.outputs[0], std::sqrt(k / m) / (2.0 * M_PI));
    EXPECT_EQ(*p.outputs[1], 10.0 * std::sqrt(k) / 100.0);
    if (m > 4.0) {
      EXPECT_EQ(p.status, PointStatus::kPartial);
      EXPECT_FALSE(p.outputs[2].has_value());
      EXPECT_EQ(p.reason, "energy: not defined above 4 kg");
      ++partial;
    } else {
      EXPECT_EQ(*p.outputs[2], k * m);
    }
  }
  EXPECT_EQ(failed, 3);
  EXPECT_EQ(partial, 3);
  EXPECT_EQ(r1.n_failed, 3);
  EXPECT_EQ(r1.n_partial, 3);
}

TEST(StudyModel, SensitivitiesOfTheBaseMatchTheAnalyticDerivatives) {
  Study s;
  s.name = "oscillator_sensitivities";
  s.model = std::make_shared<Oscillator>();
  s.sample = grid_sample({"stiffness", "mass"}, {{100.0}, {1.0}});
  s.outputs = {"frequency", "energy"};
  const auto d = study_sensitivities(s, std::nullopt, {});
  ASSERT_EQ(d.size(), 4u);
  // d f / d k = f / (2 k), d f / d m = -f / (2 m); d(k m)/dk = m, d(k m)/dm = k.
  const double f = std::sqrt(100.0) / (2.0 * M_PI);
  const double exact[4] = {f / 200.0, -f / 2.0, 1.0, 100.0};
  for (std::size_t i = 0; i < d.size(); ++i) {
    std::printf("d %s / d %s = %.12g (exact %.12g), %s\n", d[i].output.c_str(), d[i].parameter.c_str(), d[i].value,
                exact[i], std::string(brace::to_string(d[i].status)).c_str());
    EXPECT_EQ(d[i].status, brace::Status::kSuccess);
    // central differences at the fine step h = 1e-2 x: truncation f''' h^2 / 6 relative to f' is
    // h^2 / 8 = 1.25e-5 for sqrt(k), 5 h^2 / 8 = 6.25e-5 for 1 / sqrt(m), 0 for k m
    EXPECT_NEAR(d[i].value, exact[i], 1e-4 * std::abs(exact[i]));
  }
}

}  // namespace
