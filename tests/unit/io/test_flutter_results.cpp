// Flutter results as files (io/results/flutter_results.hpp): tables, JSON, the shape at a crossing, VTK.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "brace/core/error.hpp"
#include "brace/io/results/flutter_results.hpp"

using namespace brace;
using aeroelastic::FlutterBranch;
using aeroelastic::FlutterCrossing;
using aeroelastic::FlutterMethod;
using aeroelastic::FlutterPoint;
using aeroelastic::FlutterResult;
using cd = std::complex<double>;

namespace {
// Two branches over three velocities; branch 2 crosses g = 0 between V = 20 and 30 at t = 0.25.
FlutterResult two_branches() {
  FlutterResult r;
  r.method = FlutterMethod::kPK;
  for (int b = 0; b < 2; ++b) {
    FlutterBranch br;
    br.mode = b;
    for (int i = 0; i < 3; ++i) {
      FlutterPoint p;
      p.velocity = 10.0 * (i + 1);
      p.eas = p.velocity;
      p.density = 1.225;
      p.frequency_hz = 1.0 + b + 0.1 * i;
      p.damping_g = b == 0 ? -0.1 : (i < 2 ? -0.02 + 0.01 * i : 0.03);
      p.shape = Eigen::VectorXcd::Zero(2);
      p.shape[b] = 1.0;
      p.shape[1 - b] = cd(0.0, 0.1 * i);
      br.points.push_back(p);
    }
    r.branches.push_back(br);
  }
  r.crossings = aeroelastic::find_crossings(r.branches);
  return r;
}
}  // namespace

TEST(FlutterResults, TablesHaveOneColumnPerBranch) {
  const FlutterResult r = two_branches();
  const std::string vg = io::vg_csv(r).to_string(), vf = io::vf_csv(r).to_string();
  EXPECT_EQ(vg.substr(0, vg.find('\n')), "velocity_m_s,eas_m_s,density_kg_m3,g_branch1,g_branch2");
  EXPECT_EQ(vf.substr(0, vf.find('\n')), "velocity_m_s,eas_m_s,density_kg_m3,f_hz_branch1,f_hz_branch2");
  EXPECT_NE(vg.find("\n30,30,1.2250000000000001,-0.10000000000000001,0.029999999999999999\n"), std::string::npos) << vg;
  FlutterResult k = r;
  k.method = FlutterMethod::kK;
  const std::string kv = io::vg_csv(k).to_string();
  EXPECT_EQ(kv.substr(0, kv.find('\n')),
            "reduced_frequency,velocity_m_s_branch1,g_branch1,velocity_m_s_branch2,g_branch2");
}

TEST(FlutterResults, JsonCarriesBranchesAndCrossings) {
  io::FlutterCase c;
  c.condition = "sea level";
  c.tag = "pk_M0_sea_level";
  c.mode_numbers = {3, 7};
  c.result = two_branches();
  const nlohmann::json j = io::flutter_case_to_json(c);
  ASSERT_EQ(j["crossings"].size(), 1u);
  EXPECT_EQ(j["crossings"][0]["kind"], "flutter");
  EXPECT_EQ(j["crossings"][0]["branch"], 2);
  EXPECT_EQ(j["crossings"][0]["mode"], 7);
  // g from -0.01 (V 20) to 0.03 (V 30): zero at V = 22.5 (linear interpolation, find_crossings)
  EXPECT_NEAR(j["crossings"][0]["velocity_m_s"].get<double>(), 22.5, 1e-12);
  EXPECT_EQ(j["branches"][1]["damping_g"].size(), 3u);
  EXPECT_EQ(j["method"], "pk");
}

TEST(FlutterResults, ShapeAtTheCrossingInterpolatesThePhaseAlignedNeighbours) {
  const FlutterResult r = two_branches();
  ASSERT_EQ(r.crossings.size(), 1u);
  // neighbours: (0.1i, 1) and (0.2i, 1) at t = 0.25 -> (0.125i, 1), normalised
  const Eigen::VectorXcd s = io::crossing_shape(r, r.crossings[0]);
  const double n = std::sqrt(1.0 + 0.125 * 0.125);
  EXPECT_NEAR(std::abs(s[1] - cd(1.0 / n, 0.0)), 0.0, 1e-14);
  EXPECT_NEAR(std::abs(s[0] - cd(0.0, 0.125 / n)), 0.0, 1e-14);
  FlutterCrossing bad = r.crossings[0];
  bad.branch = 0;
  EXPECT_THROW((void)io::crossing_shape(r, bad), ArgumentError);
}

TEST(FlutterResults, NormaliseUsesTheLargestTranslation) {
  Eigen::VectorXcd u = Eigen::VectorXcd::Zero(12);
  u[3] = cd(0.0, 10.0);  // a rotation: ignored
  u[8] = cd(0.0, 2.0);
  const Eigen::VectorXcd v = io::normalise_shape(u, true);
  EXPECT_NEAR(std::abs(v[8] - 1.0), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(v[3] - 5.0), 0.0, 1e-15);
}

TEST(FlutterResults, StructureVtkHasNodesLinesAndComplexFields) {
  structure::Model m;
  m.nodes.push_back({structure::NodeId{1}, {0, 0, 0}});
  m.nodes.push_back({structure::NodeId{2}, {0, 1, 0}});
  structure::BeamElement e;
  e.node_a = structure::NodeId{1};
  e.node_b = structure::NodeId{2};
  m.beams.push_back(e);
  m.reindex();
  Eigen::VectorXcd u = Eigen::VectorXcd::Zero(12);
  u[8] = cd(0.5, -0.25);
  const auto path = std::filesystem::temp_directory_path() / "brace_flutter_mode_test.vtk";
  io::write_structure_shape_vtk(path, m, u, "test");
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string t = ss.str();
  EXPECT_NE(t.find("POINTS 2 double"), std::string::npos);
  EXPECT_NE(t.find("LINES 1 3\n2 0 1\n"), std::string::npos);
  EXPECT_NE(t.find("VECTORS displacement_re double\n0 0 0\n0 0 0.5\n"), std::string::npos) << t;
  EXPECT_NE(t.find("VECTORS displacement_im double\n0 0 0\n0 0 -0.25\n"), std::string::npos) << t;
  EXPECT_THROW(io::write_structure_shape_vtk(path, m, Eigen::VectorXcd::Zero(6), "x"), ArgumentError);
  std::filesystem::remove(path);
}
