// The strut-braced wing in YAML: every field round-trips bit for bit, omitted keys are the
// seed's reference, units convert, unknown keys are located errors with a suggestion.
#include <gtest/gtest.h>

#include <cstdio>

#include "brace/core/error.hpp"
#include "brace/io/yaml/sbw_yaml.hpp"

namespace {
using namespace brace;

TEST(SbwYaml, EveryFieldRoundTrips) {
  sbw::SbwConfiguration c = sbw::SbwConfiguration::seed_reference();
  // move every field away from the reference, so a field the reader ignores is caught
  c.name = "test \"wing\"";
  c.half_span *= 1.01;
  c.root_chord *= 1.02;
  c.tip_chord *= 0.98;
  c.sweep_three_quarter = 0.4;
  c.dihedral = 0.02;
  c.root_thickness_ratio = 0.14;
  c.tip_thickness_ratio = 0.07;
  c.wing_box = {0.16, 0.31, 0.64};
  c.wing_area_ratios.ratio[0][0] = 0.47;
  c.elastic_axis_fraction = 0.37;
  c.wing_root_y = 0.5;
  c.wing_skin.thickness[1] *= 1.1;
  c.wing_material.youngs_modulus = 70e9;
  c.wing_material.name = "2024-T3";
  c.junction_eta = 0.61;
  c.junction_chord_fraction = 0.42;
  c.strut_chord *= 1.1;
  c.strut_thickness_ratio = 0.09;
  c.fuselage_junction_x = 8.1;
  c.fuselage_junction_y = 0.3;
  c.fuselage_junction_z = -6.5;
  c.fuselage_diameter = 6.0;
  c.strut_box = {0.14, 0.3, 0.66};
  c.strut_area_ratios.ratio[13][2] = 0.06;
  c.strut_axis_fraction = 0.4;
  c.strut_skin_thickness = 0.007;
  c.strut_material.density = 2700.0;
  c.offset_length = 1.1;
  c.offset_stiffness_factor = 10.0;
  c.nonstructural_areal_density = 20.5;
  c.strut_nonstructural_mass_per_length = 3.0;
  c.fuel_mass = 5000.0;
  c.fuel_outboard_eta = 0.8;
  c.point_masses.push_back(
      {"engine", 0.3, 4000.0, Eigen::Vector3d(-2.0, 0.0, -1.0), Eigen::Matrix3d::Identity() * 900});
  c.gross_weight *= 0.9;
  c.reference_area *= 1.05;
  c.cruise_mach = 0.8;
  c.cruise_altitude = 11000.0;
  c.slack_load_factor = 0.7;
  c.analysis_altitude = 3000.0;
  c.n_modes = 8;
  c.structural_damping = 0.02;
  c.compressive_force = false;
  const std::string text = io::sbw_to_yaml(c);
  const sbw::SbwConfiguration r = io::read_sbw_yaml_string(text, "roundtrip");
  EXPECT_EQ(io::sbw_to_yaml(r), text);
  EXPECT_EQ(r.half_span, c.half_span);
  EXPECT_EQ(r.wing_skin.thickness, c.wing_skin.thickness);
  EXPECT_EQ(*r.junction_chord_fraction, 0.42);
  EXPECT_EQ(r.point_masses.size(), 1u);
  EXPECT_EQ(r.point_masses[0].inertia, c.point_masses[0].inertia);
  EXPECT_FALSE(r.compressive_force);
  std::printf("%s", text.substr(0, 400).c_str());
}

TEST(SbwYaml, OmittedKeysAreTheSeedReferenceAndUnitsConvert) {
  const auto r = io::read_sbw_yaml_string(
      "base: seed_reference\nstrut: {junction: {span_fraction: 0.6}, offset_length: 3 ft}\n"
      "wing: {sweep_three_quarter: 20 deg}\nmasses: {fuel: {mass: 1000 lb}}\n",
      "inline");
  const auto seed = sbw::SbwConfiguration::seed_reference();
  EXPECT_EQ(r.junction_eta, 0.6);
  EXPECT_NEAR(r.offset_length, 3 * 0.3048, 1e-15);
  EXPECT_NEAR(r.sweep_three_quarter, 20 * 0.017453292519943295, 1e-15);
  EXPECT_NEAR(r.fuel_mass, 453.59237, 1e-9);
  EXPECT_EQ(r.half_span, seed.half_span);
  EXPECT_EQ(io::sbw_to_yaml(io::read_sbw_yaml_string("", "empty")), io::sbw_to_yaml(seed));
}

TEST(SbwYaml, UnknownKeysAndBadValuesAreLocatedErrors) {
  try {
    (void)io::read_sbw_yaml_string("wing:\n  half_spam: 30\nstrut:\n  offset_length: 2 kg\n", "bad.yaml");
    FAIL();
  } catch (const InputErrors& e) {
    const std::string m = e.what();
    std::printf("%s\n", m.c_str());
    EXPECT_EQ(e.errors().size(), 2u);
    EXPECT_NE(m.find("bad.yaml:2"), std::string::npos);
    EXPECT_NE(m.find("did you mean 'half_span'"), std::string::npos);
    EXPECT_NE(m.find("bad.yaml:4"), std::string::npos);
  }
  // a configuration rule (SbwConfiguration::validate)
  EXPECT_THROW((void)io::read_sbw_yaml_string("strut: {junction: {span_fraction: 1.2}}\n", "rule.yaml"), InputErrors);
}

}  // namespace
