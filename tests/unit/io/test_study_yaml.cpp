// The study file: grid / list / Latin hypercube samples with units, base inline or from a
// file, analyses, outputs, options; unknown keys, parameter and output names are located
// errors with suggestions.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "brace/core/error.hpp"
#include "brace/io/yaml/study_yaml.hpp"

namespace {
using namespace brace;

TEST(StudyYaml, GridWithUnitsAndOptions) {
  const auto in = io::read_study_yaml_string(R"(brace_study: 1
name: offsets
base: {strut: {junction: {span_fraction: 0.65}}}
parameters:
  strut.offset_length: {linspace: [1 ft, 3 ft, 3]}
  compressive_force: [0, 1]
analyses: [trim, buckling, flutter, cantilever]
reference: {speed: 902 ft/s}
outputs: [with_pkg.flutter_ratio, cantilever.flutter_speed, with_pkg.f2]
options:
  mach: 0.6
  velocities: {linspace: [50 m/s, 450 m/s, 41]}
  reduced_frequencies: [0, 0.1, 0.3, 0.6, 1.0, 1.5]
  generator: {wing_elements_inboard: 10, formulation: hermite}
response_surfaces: [{output: with_pkg.flutter_ratio, degree: 1}]
plots: false
)",
                                             "grid.yaml");
  const auto& s = in.study;
  ASSERT_TRUE(in.sbw_model && s.model == in.sbw_model);
  const auto& m = *in.sbw_model;
  EXPECT_EQ(in.base_source, "inline");
  EXPECT_EQ(m.base.junction_eta, 0.65);
  ASSERT_EQ(s.sample.size(), 6u);
  EXPECT_NEAR(s.sample.points[2][0], 0.6096, 1e-15);  // 2 ft, then compressive 0
  EXPECT_EQ(s.sample.points[3][1], 1.0);
  EXPECT_NEAR(*s.reference_speed, 902 * 0.3048, 1e-12);
  EXPECT_TRUE(m.options.cantilever);
  EXPECT_FALSE(m.options.k_method);
  EXPECT_EQ(*m.options.mach, 0.6);
  EXPECT_EQ(m.options.velocities.size(), 41u);
  EXPECT_EQ(m.options.generator.wing_elements_inboard, 10);
  EXPECT_EQ(m.options.generator.formulation, structure::BeamFormulation::kHermite);
  EXPECT_FALSE(in.plots);
  EXPECT_EQ(s.response_surfaces.size(), 1u);
}

TEST(StudyYaml, ListAndLatinHypercubeAndBaseFile) {
  const auto dir = std::filesystem::temp_directory_path() / "brace_study_yaml_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "wing.yaml");
    f << "strut: {offset_length: 1.5 m}\n";
  }
  const auto l = io::read_study_yaml_string(
      "base: wing.yaml\nparameters: [fuel.fraction, flight.altitude]\nsample: {kind: list, points: [[0, 0], [0.5, "
      "20000 "
      "ft]]}\n",
      "list.yaml", dir);
  EXPECT_EQ(l.sbw_model->base.offset_length, 1.5);
  ASSERT_EQ(l.study.sample.size(), 2u);
  EXPECT_NEAR(l.study.sample.points[1][1], 6096.0, 1e-9);
  EXPECT_EQ(l.files.size(), 1u);
  const auto h = io::read_study_yaml_string(
      "parameters:\n  strut.junction.span_fraction: {range: [0.55, 0.8]}\n  fuselage_junction.x: {range: [7 m, 10 "
      "m]}\nsample: {kind: latin_hypercube, n: 12, seed: 5}\n",
      "lhs.yaml");
  EXPECT_EQ(h.study.sample.size(), 12u);
  for (const auto& p : h.study.sample.points) {
    EXPECT_GE(p[0], 0.55);
    EXPECT_LE(p[1], 10.0);
  }
  std::filesystem::remove_all(dir);
}

TEST(StudyYaml, ErrorsNameFileLineAndSuggest) {
  try {
    (void)io::read_study_yaml_string(R"(name: bad
parameters:
  strut.junction.span_fractoin: [0.5, 0.6]
outputs: [with_pkg.flutter_sped]
analyses: [trim, fluter]
optons: {}
)",
                                     "bad.yaml");
    FAIL();
  } catch (const InputErrors& e) {
    const std::string m = e.what();
    std::printf("%s\n", m.c_str());
    EXPECT_NE(m.find("bad.yaml:3"), std::string::npos);
    EXPECT_NE(m.find("did you mean 'strut.junction.span_fraction'"), std::string::npos);
    EXPECT_NE(m.find("did you mean 'with_pkg.flutter_speed'"), std::string::npos);
    EXPECT_NE(m.find("unknown analysis 'fluter'"), std::string::npos);
    EXPECT_NE(m.find("did you mean 'options'"), std::string::npos);
  }
}

}  // namespace

// Every example study file reads and validates (the long ones are run by users, not by the
// tests: examples/studies/seed_uncertainty.yaml is 200 reference analyses): its parameters,
// sample, outputs and options as the header comments state them.
TEST(StudyYaml, EveryExampleStudyFileReads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(BRACE_SOURCE_DIR "/examples/studies")) {
    if (e.path().extension() != ".yaml") continue;
    const auto in = io::read_study_yaml_file(e.path());
    EXPECT_NO_THROW(in.study.validate()) << e.path();
    EXPECT_GT(in.study.sample.points.size(), 0u) << e.path();
    std::printf("%s: %zu points, %zu outputs\n", e.path().filename().c_str(), in.study.sample.points.size(),
                in.study.outputs.size());
    ++n;
  }
  EXPECT_GE(n, 5);
  const auto u = io::read_study_yaml_file(BRACE_SOURCE_DIR "/examples/studies/seed_uncertainty.yaml");
  EXPECT_EQ(u.study.sample.points.size(), 200u);
  EXPECT_EQ(u.study.sample.names.size(), 8u);
  EXPECT_EQ(u.sbw_model->base.n_modes, 20);
  EXPECT_TRUE(u.sbw_model->options.mode_convergence.mode_counts.empty());
}
