// The strut-braced wing's study parameters addressed by name (sbw/study_model.hpp): every name
// sets the field it documents; unknown names are errors with a suggestion; fuel.fraction against
// a closed-form prism volume.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brace/core/error.hpp"
#include "brace/sbw/study_model.hpp"

namespace {
using namespace brace::sbw;

PointSettings base() { return {brace::sbw::SbwConfiguration::seed_reference(), {}}; }

TEST(Parameters, EachNameSetsItsField) {
  PointSettings s = base();
  set_parameter(s, "strut.junction.span_fraction", 0.6);
  EXPECT_EQ(s.config.junction_eta, 0.6);
  set_parameter(s, "strut.junction.chord_position", 0.4);
  EXPECT_EQ(*s.config.junction_chord_fraction, 0.4);
  set_parameter(s, "strut.offset_length", 1.25);
  EXPECT_EQ(s.config.offset_length, 1.25);
  set_parameter(s, "strut.offset_stiffness_factor", 10.0);
  EXPECT_EQ(s.config.offset_stiffness_factor, 10.0);
  set_parameter(s, "fuselage_junction.x", 7.5);
  EXPECT_EQ(s.config.fuselage_junction_x, 7.5);
  set_parameter(s, "fuel.mass", 1234.0);
  EXPECT_EQ(s.config.fuel_mass, 1234.0);
  set_parameter(s, "flight.altitude", 6000.0);
  EXPECT_EQ(s.config.analysis_altitude, 6000.0);
  set_parameter(s, "flight.mach", 0.6);
  EXPECT_EQ(*s.options.mach, 0.6);
  set_parameter(s, "structural_damping", 0.02);
  EXPECT_EQ(s.config.structural_damping, 0.02);
  set_parameter(s, "compressive_force", 0.0);
  EXPECT_FALSE(s.config.compressive_force);
  set_parameter(s, "n_modes", 8.0);
  EXPECT_EQ(s.config.n_modes, 8);
  for (const auto& p : study_parameters()) {
    EXPECT_FALSE(p.unit.empty()) << p.name;
    EXPECT_NO_THROW((void)get_parameter(s, p.name)) << p.name;
  }
  EXPECT_EQ(*get_parameter(s, "strut.offset_length"), 1.25);
  std::printf("%zu known parameters\n", study_parameters().size());
}

TEST(Parameters, UnknownNameSuggestsTheNearest) {
  PointSettings s = base();
  try {
    set_parameter(s, "strut.ofset_length", 1.0);
    FAIL();
  } catch (const brace::ArgumentError& e) {
    const std::string m = e.what();
    std::printf("%s\n", m.c_str());
    EXPECT_NE(m.find("did you mean 'strut.offset_length'"), std::string::npos);
    EXPECT_NE(m.find("fuselage_junction.x"), std::string::npos);  // the list of known names
  }
  EXPECT_THROW(set_parameter(s, "compressive_force", 0.5), brace::ArgumentError);
  EXPECT_THROW(set_parameter(s, "n_modes", 7.5), brace::ArgumentError);
  EXPECT_THROW(set_parameter(s, "fuel.mass", NAN), brace::ArgumentError);
}

// fuel.fraction = 1: 800 kg/m^3 x the prism between the spars. For a rectangular wing (c, tau
// constant) the prism is (x_r - x_f) c * tau c * y_f: closed form.
TEST(Parameters, FuelFractionOneIsTheFullSparBoxPrism) {
  PointSettings s = base();
  auto& c = s.config;
  c.tip_chord = c.root_chord;
  c.tip_thickness_ratio = c.root_thickness_ratio;
  const double expected = kFuelDensity * (c.wing_box.rear_spar - c.wing_box.front_spar) * c.root_chord *
                          c.root_thickness_ratio * c.root_chord * (c.fuel_outboard_eta * c.half_span - c.wing_root_y);
  const double got = fuel_capacity(c);
  std::printf("rectangular wing: capacity %.10g kg, closed form %.10g kg\n", got, expected);
  EXPECT_NEAR(got, expected, 1e-12 * expected);
  set_parameter(s, "fuel.fraction", 0.5);
  EXPECT_NEAR(c.fuel_mass, 0.5 * expected, 1e-12 * expected);
  EXPECT_NEAR(*get_parameter(s, "fuel.fraction"), 0.5, 1e-15);
  std::printf("seed aircraft: full-fuel mass (our definition) %.10g kg per half wing\n",
              fuel_capacity(brace::sbw::SbwConfiguration::seed_reference()));
}

}  // namespace

namespace {
brace::structure::ModeEnergy energy(double f, double wing_kinetic, double vertical, double in_plane, double torsion) {
  brace::structure::ModeEnergy e;
  e.frequency_hz = f;
  e.strain.vertical_bending = vertical;
  e.strain.in_plane_bending = in_plane;
  e.strain.torsion = torsion;
  e.strain.axial = 1.0 - vertical - in_plane - torsion;
  e.components = {{"wing", wing_kinetic, wing_kinetic}, {"strut", 1.0 - wing_kinetic, 1.0 - wing_kinetic}};
  return e;
}
}  // namespace

// Targets paired by mode type (issue "the strut-braced wing answer"): <case>.vertical_f<i>,
// in_plane_f<i>, torsion_f<i> are the i-th wing modes of that class, strut modes skipped, on
// mode energies built by hand (classes known by construction).
TEST(Outputs, ModeClassFrequenciesSkipStrutModesAndCountByClass) {
  ReferenceResult r;
  r.with_preload.mode_energy = {energy(1.9, 0.2, 0.9, 0.05, 0.0),   // strut vertical: skipped
                                energy(2.2, 0.8, 0.7, 0.2, 0.05),   // wing vertical 1
                                energy(3.7, 0.9, 0.3, 0.6, 0.05),   // wing in-plane 1
                                energy(4.8, 0.7, 0.8, 0.1, 0.05),   // wing vertical 2
                                energy(9.2, 0.9, 0.2, 0.1, 0.6)};   // wing torsion 1
  for (const char* n : {"with_pkg.vertical_f1", "without_pkg.torsion_f2", "cantilever.in_plane_f10"})
    EXPECT_NO_THROW(check_study_output(n)) << n;
  for (const char* n : {"with_pkg.torsion_f0", "with_pkg.torsion_g1", "with_pkg.vertical_"})
    EXPECT_THROW(check_study_output(n), brace::ArgumentError) << n;
  EXPECT_EQ(*extract_output(r, "with_pkg.vertical_f1", {}).value, 2.2);
  EXPECT_EQ(*extract_output(r, "with_pkg.vertical_f2", {}).value, 4.8);
  EXPECT_EQ(*extract_output(r, "with_pkg.in_plane_f1", {}).value, 3.7);
  EXPECT_EQ(*extract_output(r, "with_pkg.torsion_f1", {}).value, 9.2);
  const auto missing = extract_output(r, "with_pkg.torsion_f2", {});
  EXPECT_FALSE(missing.value.has_value());
  std::printf("%s\n", missing.missing.c_str());
  EXPECT_NE(missing.missing.find("only 1 wing torsion mode(s) among the 5 computed"), std::string::npos);
}
