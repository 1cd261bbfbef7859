// The YAML structural model reader: units, members split into elements with the member's
// polynomial restricted exactly, loads spread over the elements, errors collected with
// file/line/key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "brace/core/error.hpp"
#include "brace/io/yaml/structure_yaml.hpp"

using namespace brace;

namespace {
const char* kModel = R"(brace: 1
name: two-span
nodes:
  - {id: 1, position: [0 ft, 0, 0]}
  - {id: 2, position: [10 ft, 0, 0]}
members:
  - name: beam
    nodes: [1, 2]
    elements: 4
    node_ids_from: 10
    element_ids_from: 100
    properties:
      EA: 1e6 lbf
      GJ: 2e5 lbf*ft^2
      EI_zz: {stations: [0, 0.5, 1], values: [1.0e6 lbf*ft^2, 2.0e6 lbf*ft^2, 4.0e6 lbf*ft^2]}
      mass: 2 slug/ft
supports: [{node: 1}]
load_cases:
  - name: partial
    distributed:
      - {member: beam, component: pz, start: 0.3, end: 0.6, intensity: 100 lbf/ft}
)";
constexpr double kFt = 0.3048, kLbf = 4.4482216152605;
}  // namespace

TEST(StructureYaml, MembersAreSplitWithTheirPolynomialRestrictedExactly) {
  const io::StructureInput in = io::read_structure_yaml_string(kModel, "model.yaml");
  ASSERT_EQ(in.model.beams.size(), 4u);
  ASSERT_EQ(in.model.nodes.size(), 5u);  // 2 ends + 3 intermediate (ids 10, 11, 12)
  EXPECT_EQ(in.members[0].nodes[1].value, 10);
  EXPECT_NEAR(in.model.nodes[2].position.x(), 2.5 * kFt, 1e-12);
  // the member quadratic through (0, 1e6), (0.5, 2e6), (1, 4e6) lbf ft^2, at s = 0.6 (element 3, xi = 0.4)
  const double s = 0.6, a = 1e6, b = 2e6, c = 4e6;
  const double member_value = a * (s - 0.5) * (s - 1) / 0.5 + b * s * (s - 1) / -0.25 + c * s * (s - 0.5) / 0.5;
  EXPECT_NEAR(in.model.beams[2].properties.EI_zz(0.4), member_value * kLbf * kFt * kFt, 1e-6);
  EXPECT_NEAR(in.model.beams[0].properties.EA(0.3), 1e6 * kLbf, 1e-6);
  EXPECT_NEAR(in.model.beams[0].properties.mass(0.0), 2 * 14.593902937206364 / kFt, 1e-9);
}

TEST(StructureYaml, PartialLoadsAreSpreadOverTheElementsTheyTouch) {
  const io::StructureInput in = io::read_structure_yaml_string(kModel, "model.yaml");
  const auto& d = in.model.load_cases[0].distributed;
  ASSERT_EQ(d.size(), 2u);  // 0.3..0.5 on element 2 (0.25..0.5), 0.5..0.6 on element 3
  EXPECT_EQ(d[0].element.value, 101);
  EXPECT_NEAR(d[0].load.start, 0.2, 1e-12);
  EXPECT_NEAR(d[0].load.end, 1.0, 1e-12);
  EXPECT_EQ(d[1].element.value, 102);
  EXPECT_NEAR(d[1].load.end, 0.4, 1e-12);
  EXPECT_NEAR(d[1].load.intensity(0.1), 100 * kLbf / kFt, 1e-9);
}

TEST(StructureYaml, AllErrorsOfAFileAreReportedWithLineAndKey) {
  const char* bad = R"(brace: 1
nodes:
  - {id: 1, position: [0, 0, 0]}
  - {id: 1, position: [1, 0, 0]}
members:
  - name: beam
    nodes: [1, 3]
    element_ids_from: 1
    propertes: {}
supports: [{node: 9}]
)";
  try {
    (void)io::read_structure_yaml_string(bad, "bad.yaml");
    FAIL() << "expected InputErrors";
  } catch (const InputErrors& e) {
    const std::string w = e.what();
    EXPECT_GE(e.errors().size(), 3u) << w;
    EXPECT_NE(w.find("bad.yaml:4"), std::string::npos) << w;  // duplicate node id
    EXPECT_NE(w.find("used twice"), std::string::npos) << w;
    EXPECT_NE(w.find("did you mean 'properties'"), std::string::npos) << w;
    EXPECT_NE(w.find("node 9 is not defined"), std::string::npos) << w;
  }
}

TEST(StructureYaml, ABadNodePositionIsReportedWithoutAnInternalError) {
  // A node whose position has a unit of mass, two components or text: the position's error,
  // located, and no internal error from the member that uses the node (it reached map::at).
  for (const char* position : {"[1 kg, 0, 0]", "[1, 0]", "[one, 0, 0]"}) {
    const std::string bad = std::string("brace: 1\nnodes:\n  - {id: 1, position: [0, 0, 0]}\n  - {id: 2, position: ") +
                            position + "}\nmembers:\n  - name: beam\n    nodes: [1, 2]\n    element_ids_from: 1\n" +
                            "    properties: {EA: 1, GJ: 1, EI_zz: 1}\nsupports: [{node: 1}]\n";
    try {
      (void)io::read_structure_yaml_string(bad, "bad.yaml");
      FAIL() << "expected InputErrors for " << position;
    } catch (const InputErrors& e) {
      const std::string w = e.what();
      std::printf("position %s: %s\n", position, w.c_str());
      EXPECT_NE(w.find("bad.yaml:4"), std::string::npos) << w;
      EXPECT_NE(w.find("position"), std::string::npos) << w;
      EXPECT_EQ(w.find("map::at"), std::string::npos) << w;
    } catch (const std::exception& e) {
      FAIL() << "not an input error for " << position << ": " << e.what();
    }
  }
}

TEST(StructureYaml, UnknownFormatVersionIsAnError) {
  EXPECT_THROW((void)io::read_structure_yaml_string("brace: 2\nnodes: []\n", "v2.yaml"), InputErrors);
}
