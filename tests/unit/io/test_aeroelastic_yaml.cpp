// The `aeroelastic` section of a model file (io/yaml/aeroelastic_yaml.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "brace/aero/vortex_lattice.hpp"
#include "brace/core/error.hpp"
#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/yaml/aeroelastic_yaml.hpp"
#include "brace/io/yaml/structure_yaml.hpp"

using namespace brace;
using aeroelastic::FlutterMethod;

namespace {
const char* kHead = R"(brace: 1
nodes:
  - {id: 1, position: [0.4 m, 0, 0]}
  - {id: 2, position: [0.4 m, 3 m, 0]}
members:
  - name: spar
    nodes: [1, 2]
    elements: 4
    node_ids_from: 11
    element_ids_from: 1
    properties: {EA: 1e9 N, EI_zz: 1e5 N*m^2, GJ: 1e5 N*m^2, mass: 10 kg/m}
supports: [{node: 1}]
aerodynamics:
  surfaces:
    - name: wing
      sections:
        - {leading_edge: [0, 0, 0], chord: 1 m}
        - {leading_edge: [0, 3 m, 0], chord: 1 m}
      chordwise: {n: 2}
      spanwise: {n: 6}
aeroelastic:
)";

const char* kBody = R"(  modes: {n_modes: 5, use: [1, 3, 2]}
  splines:
    - {name: s, type: beam, surface: wing, members: spar}
  gaf:
    method: dlm
    reference_chord: 2 ft
    mach_numbers: [0, 0.5]
    reduced_frequencies: {from: 0, to: 1, n: 5}
  structural_damping: {frequencies: [0 Hz, 10 Hz], g: [0.01, 0.03]}
  flutter:
    - name: tas
      method: [pk, k]
      mach: 0.5
      density: 0.002 slug/ft^3
      velocities: [100 kt, 200 kt, 300 kt]
      n_modes: 2
    - name: eas
      method: p
      mach: 0
      altitude: [0, 3000 m]
      equivalent_velocities: {from: 10 m/s, to: 20 m/s, step: 5 m/s}
    - name: matched
      method: pk
      mach: 0.5
      matched: {altitudes: [3000 m, 0 m]}
)";

io::AeroelasticInput read(const std::string& body) {
  return io::read_aeroelastic_yaml_string(std::string(kHead) + body, "test.yaml");
}

std::string errors_of(const std::string& body, const std::filesystem::path& dir = {}) {
  try {
    (void)io::read_aeroelastic_yaml_string(std::string(kHead) + body, "test.yaml", dir);
  } catch (const InputErrors& e) {
    return e.what();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  if (i != std::string::npos) s.replace(i, from.size(), to);
  return s;
}
}  // namespace

TEST(AeroelasticYaml, ReadsEverySectionInSi) {
  const io::AeroelasticInput in = read(kBody);
  EXPECT_EQ(in.modes.source, io::AeroelasticModesInput::Source::kStructure);
  EXPECT_EQ(in.modes.options.n_modes, 5);
  EXPECT_EQ(in.modes.selected, (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(in.modes.n_model_modes(), 3);
  ASSERT_EQ(in.splines.size(), 1u);
  EXPECT_EQ(in.splines[0].kind, io::AeroelasticSplineInput::Kind::kBeam);
  EXPECT_EQ(in.splines[0].members, std::vector<std::string>{"spar"});
  EXPECT_DOUBLE_EQ(*in.gaf.reference_chord, 0.6096);  // 2 ft, exact
  EXPECT_EQ(in.gaf.reduced_frequencies, (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(in.damping.g, (std::vector<double>{0.01, 0.03}));
  ASSERT_EQ(in.flutter.size(), 3u);
  const auto& tas = in.flutter[0];
  EXPECT_EQ(tas.methods, (std::vector<FlutterMethod>{FlutterMethod::kPK, FlutterMethod::kK}));
  EXPECT_EQ(tas.mach, 0.5);
  // 1 kt = 1852/3600 m/s; 1 slug/ft^3 = 14.59390294 kg / 0.3048^3 m^3 (exact definitions)
  EXPECT_NEAR(tas.velocities[1], 200.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(tas.densities[0], 0.002 * 14.593902937206364 / (0.3048 * 0.3048 * 0.3048), 1e-12);
  EXPECT_EQ(tas.n_track_modes, 2);
  const auto& eas = in.flutter[1];
  EXPECT_TRUE(eas.equivalent);
  EXPECT_EQ(eas.velocities, (std::vector<double>{10, 15, 20}));
  // ISA troposphere in closed form (US SA 1976 Eqs 33a, 42): rho = rho0 (T/T0)^(g0/(R L) - 1),
  // T = 288.15 K - 6.5 K/km H, H geopotential
  ASSERT_EQ(eas.densities.size(), 2u);
  const double T = 288.15 - 0.0065 * 3000.0;
  const double rho = 101325.0 / (287.05287 * 288.15) * std::pow(T / 288.15, 9.80665 / (287.05287 * 0.0065) - 1.0);
  std::printf("ISA density at 3000 m': %.10g kg/m^3 (closed form %.10g)\n", eas.densities[1], rho);
  EXPECT_NEAR(eas.densities[0], 1.2250, 0.00005);  // US SA 1976 Table I, 5 digits
  EXPECT_NEAR(eas.densities[1], rho, 1e-12 * rho);
  const auto& m = in.flutter[2];
  EXPECT_TRUE(m.matched);
  // sorted by speed: 3000 m' first (a = 328.58 m/s), then sea level (a = 340.29 m/s), Table I
  ASSERT_EQ(m.velocities.size(), 2u);
  std::printf("matched speeds: %.10g, %.10g m/s\n", m.velocities[0], m.velocities[1]);
  EXPECT_NEAR(m.velocities[0], 0.5 * 328.58, 0.005);
  EXPECT_NEAR(m.velocities[1], 0.5 * 340.29, 0.005);
  EXPECT_EQ(m.altitudes, (std::vector<double>{3000.0, 0.0}));
}

TEST(AeroelasticYaml, GathersErrorsWithLocations) {
  std::string body = replaced(kBody, "mach_numbers: [0, 0.5]", "mach_numbers: [0, 1.5]");
  body = replaced(body, "velocities: [100 kt, 200 kt, 300 kt]", "velocities: [100 kt, 300 kt, 200 kt]");
  body = replaced(body, "n_modes: 2", "n_modes: 4");
  const std::string e = errors_of(body);
  EXPECT_NE(e.find("test.yaml:28:23: aeroelastic.gaf.mach_numbers[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("mach_numbers[1]: mach must be in [0, 1)"), std::string::npos) << e;
  EXPECT_NE(e.find("velocities[2]: velocities must increase strictly"), std::string::npos) << e;
  EXPECT_NE(e.find("n_modes = 4 branches requested but the flutter model has 3 modes"), std::string::npos) << e;
}

TEST(AeroelasticYaml, RejectsBadValues) {
  EXPECT_NE(errors_of(replaced(kBody, "{from: 0, to: 1, n: 5}", "[0, 0.5, 0.4]")).find("must increase strictly"),
            std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "{from: 0, to: 1, n: 5}", "[0, -0.5]")).find("must be >= 0"), std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "use: [1, 3, 2]", "use: [1, 6]")).find("mode 6 requested but 5 modes"),
            std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "method: [pk, k]", "method: [pk, g]")).find("must be pk, k, ke or p"),
            std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "      mach: 0\n", "")).find("missing required key 'mach'"), std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "mach: 0.5\n      density", "mach: 0.3\n      density"))
                .find("mach 0.3 has no aerodynamic table"),
            std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "method: pk\n      mach: 0.5\n      matched",
                               "method: k\n      mach: 0.5\n      matched"))
                .find("matched-point sweep needs the pk or p method"),
            std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "[3000 m, 0 m]", "[12000 m, 15000 m]")).find("the same speed"),
            std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "altitude: [0, 3000 m]", "altitude: [0, 30000 m]")).find("30000"),
            std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "type: beam", "type: bean")).find("beam (SPLINE2) or surface"),
            std::string::npos);
  EXPECT_NE(
      errors_of(replaced(kBody, "structural_damping:", "structural_dampng:")).find("did you mean 'structural_damping'"),
      std::string::npos);
  EXPECT_NE(errors_of(replaced(kBody, "  gaf:", "  gafs:")).find("missing required key 'gaf'"), std::string::npos);
}

TEST(AeroelasticYaml, ResolvesSplinesAgainstMeshAndStructure) {
  const std::string text = std::string(kHead) + replaced(kBody, "{name: s, type: beam, surface: wing, members: spar}",
                                                         "{name: in, type: beam, surface: wing, strips: [0, 2], "
                                                         "members: spar}\n    - {name: out, type: beam, surface: "
                                                         "wing, boxes: [6, 11], nodes: [12, 13, 2]}");
  const io::AeroelasticInput in = io::read_aeroelastic_yaml_string(text, "test.yaml");
  const io::AeroInput aero = io::read_aero_yaml_string(text, "test.yaml");
  const io::StructureInput st = io::read_structure_yaml_string(text, "test.yaml");
  const geometry::Mesh mesh = io::build_mesh(aero);
  const io::ResolvedSplines r = io::resolve_splines(in, mesh, st);
  ASSERT_EQ(r.beam.size(), 2u);
  EXPECT_EQ(r.beam[0].panels, (std::vector<int>{0, 1, 2, 3, 4, 5}));  // 3 strips x 2 boxes
  EXPECT_EQ(r.beam[1].panels, (std::vector<int>{6, 7, 8, 9, 10, 11}));
  EXPECT_EQ(r.beam[0].nodes.size(), 5u);  // the member's nodes, end A to end B
  EXPECT_NEAR((r.beam[0].axis_direction - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-15);
  const aeroelastic::SplineTransfer t = io::build_spline_transfer(in, mesh, st);
  EXPECT_EQ(t.status, Status::kSuccess);
  EXPECT_EQ(t.n_panel, 12);
  // the outer half left uncovered: the library's error comes back located at the splines
  // a surface spline on the collinear nodes of a beam: singular, reported at the spline
  const io::AeroelasticInput in1 = io::read_aeroelastic_yaml_string(
      replaced(text, "name: out, type: beam", "name: out, type: surface"), "test.yaml");
  try {
    (void)io::build_spline_transfer(in1, mesh, st);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:25:7: aeroelastic.splines[1]: spline 'out'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
  const std::string half =
      replaced(text, "    - {name: out, type: beam, surface: wing, boxes: [6, 11], nodes: [12, 13, 2]}\n", "");
  const io::AeroelasticInput in2 = io::read_aeroelastic_yaml_string(half, "test.yaml");
  try {
    (void)io::build_spline_transfer(in2, mesh, st);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("covered by no spline"), std::string::npos) << e.what();
  }
  // a strip range outside the surface
  const std::string bad = replaced(text, "strips: [0, 2]", "strips: [0, 9]");
  const io::AeroelasticInput in3 = io::read_aeroelastic_yaml_string(bad, "test.yaml");
  try {
    (void)io::resolve_splines(in3, mesh, st);
    ADD_FAILURE() << "no error";
  } catch (const InputErrors& e) {
    EXPECT_NE(std::string(e.what()).find("strips [0, 9] is outside surface 'wing' (strips 0..5)"), std::string::npos)
        << e.what();
  }
}

TEST(AeroelasticYaml, ReadsModesFromCsvRelativeToTheYaml) {
  const auto dir = std::filesystem::temp_directory_path() / "brace_aeroelastic_yaml_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "modes.csv");
    f << "\"id\", \"x\", \"y\", \"z\", \"m1\", \"m2\"\n1, 0, 0, 0, 0, 0\n2, 10, 0, 0, 1, 2\n3, 0, 10, 0, 3, 4\n"
         "4, 10, 10, 0, 5, 6\n";
  }
  const std::string body = R"(  modes:
    file: modes.csv
    columns: {modes: [m2, m1]}
    unit: cm
    frequencies: [2 Hz, 1 Hz]
    generalized_masses: [1 kg, 2 kg]
  gaf: {mach_numbers: [0], reduced_frequencies: [0, 1]}
  flutter: [{name: a, method: k, density: 1.2}]
)";
  const io::AeroelasticInput in = io::read_aeroelastic_yaml_string(std::string(kHead) + body, "test.yaml", dir);
  EXPECT_EQ(in.modes.source, io::AeroelasticModesInput::Source::kPoints);
  ASSERT_EQ(in.modes.points.points.size(), 4u);
  EXPECT_DOUBLE_EQ(in.modes.points.points[3].x(), 0.1);
  EXPECT_DOUBLE_EQ(in.modes.points.dz(3, 0), 0.06);  // m2 in cm
  EXPECT_DOUBLE_EQ(in.modes.points.dz(3, 1), 0.05);
  EXPECT_EQ(in.modes.mode_columns, (std::vector<std::string>{"m2", "m1"}));
  const std::string e = errors_of(replaced(body, "[m2, m1]", "[m2, m3]"), dir);
  EXPECT_NE(e.find("no column 'm3'"), std::string::npos) << e;
  std::filesystem::remove_all(dir);
}
