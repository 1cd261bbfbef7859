// The `aerodynamics.unsteady` subsection of a model file (io/yaml/aero_yaml.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "brace/core/error.hpp"
#include "brace/io/yaml/aero_yaml.hpp"

using namespace brace;

namespace {
std::string model(const std::string& unsteady) {
  return R"(brace: 1
aerodynamics:
  surfaces:
    - name: wing
      sections:
        - {leading_edge: [0, 0, 0], chord: 2 m}
        - {leading_edge: [0, 6 m, 0], chord: 2 m}
      chordwise: {n: 4}
      spanwise: {n: 6}
      controls:
        - {name: aileron, hinge: 0.75, span_start: 0.5, span_end: 1}
  unsteady:
)" + unsteady;
}

// All messages of the InputErrors thrown by reading `text`.
std::string errors_of(const std::string& text) {
  try {
    (void)io::read_aero_yaml_string(text, "test.yaml");
  } catch (const InputErrors& e) {
    return e.what();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(AeroYamlUnsteady, ReadsMethodFrequenciesAndMotions) {
  const auto in = io::read_aero_yaml_string(model(R"(    method: dlm_quartic
    mach: 0.5
    reference_chord: 200 cm
    reduced_frequencies: [0, 0.1, 1.5]
    kernel: laschka
    motions:
      - {name: heave, type: plunge, amplitude: 10 cm}
      - {name: pitch, type: pitch, amplitude: 2 deg, axis_point: [0.5 m, 0, 0]}
      - {name: ail, type: control, control: aileron}
      - name: bend
        type: shape
        bending: {y: [0, 6 m], z: [0, 1 m]}
        torsion: {y: [0, 6 m], angle: [0, 1 deg]}
        axis_x: 0.8 m
)"),
                                            "test.yaml");
  ASSERT_TRUE(in.unsteady);
  const auto& u = *in.unsteady;
  EXPECT_EQ(u.method, aero::UnsteadyMethod::kDlmQuartic);
  EXPECT_EQ(u.mach, 0.5);
  EXPECT_DOUBLE_EQ(*u.reference_chord, 2.0);
  EXPECT_EQ(u.reduced_frequencies, (std::vector<double>{0, 0.1, 1.5}));
  EXPECT_EQ(u.integrals, aero::KernelIntegrals::kLaschka);
  ASSERT_EQ(u.motions.size(), 4u);
  EXPECT_DOUBLE_EQ(u.motions[0].amplitude, 0.1);
  EXPECT_DOUBLE_EQ(u.motions[1].amplitude, 2.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(u.motions[2].control, "aileron");
  EXPECT_DOUBLE_EQ(u.motions[2].amplitude, 1.0);
  // shape: z(y) = y/6 m, twist(y) = (y/6) deg nose up about x = 0.8: at (1.8, 3, 0)
  const Eigen::Vector3d d = u.motions[3].displacement({1.8, 3.0, 0.0});
  EXPECT_NEAR(d.z(), 0.5 - 0.5 * std::numbers::pi / 180.0 * 1.0, 1e-15);
  EXPECT_EQ(u.motion_types[3], "shape");
  EXPECT_EQ(u.motion_locations[1].line, 20);
}

TEST(AeroYamlUnsteady, ErrorsNameTheKeyAndLine) {
  const std::string e = errors_of(model(R"(    mach: 1.2
    reduced_frequencies: [0.1, -0.5]
    reference_chord: 0
    methd: dlm
    motions:
      - {name: a, type: control, control: flap}
      - {name: a, type: plunge}
      - {name: b, type: twist}
      - {name: c, type: pitch, amplitud: 1 deg}
)"));
  EXPECT_NE(e.find("test.yaml:13:"), std::string::npos) << e;
  EXPECT_NE(e.find("mach must be in [0, 1)"), std::string::npos) << e;
  EXPECT_NE(e.find("test.yaml:14:"), std::string::npos) << e;
  EXPECT_NE(e.find("reduced_frequencies[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("must be >= 0"), std::string::npos) << e;
  EXPECT_NE(e.find("reference_chord must be > 0"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'methd', did you mean 'method'"), std::string::npos) << e;
  EXPECT_NE(e.find("control 'flap' is not defined"), std::string::npos) << e;
  EXPECT_NE(e.find("motion name 'a' is used twice"), std::string::npos) << e;
  EXPECT_NE(e.find("motion type must be plunge, pitch, control or shape, got 'twist'"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'amplitud', did you mean 'amplitude'"), std::string::npos) << e;
}

TEST(AeroYamlUnsteady, MissingFrequenciesAndMotions) {
  const std::string e = errors_of(model("    method: strip\n"));
  EXPECT_NE(e.find("missing required key 'reduced_frequencies'"), std::string::npos) << e;
  EXPECT_NE(e.find("missing required key 'motions'"), std::string::npos) << e;
}
