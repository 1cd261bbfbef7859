// Static aeroelastic trim with a slack strut (aeroelastic/trim.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brace/aeroelastic/trim.hpp"
#include "brace/core/error.hpp"
#include "support/frames.hpp"

using namespace brace;

namespace {
constexpr double kSpan = 10.0, kChord = 1.5, kXea = 0.6;

// A cantilever wing (20 elements along its elastic axis) and, optionally, a strut from below
// the fuselage to the wing node at y = 6 m (two elements, `strut_mass` per length [kg/m]).
// `clamped_root = false` pins the wing root (translations only): a mechanism.
structure::Model sbw(bool with_strut, double stiffness_scale = 1.0, double strut_mass = 0.0, bool clamped_root = true) {
  structure::Model m;
  test_support::add_line(m, {kXea, 0, 0}, {kXea, kSpan, 0}, 20, 1, 1, [&](double, double) {
    auto p = test_support::uniform_section(4.0e6 * stiffness_scale, 5e8, 2.0e6 * stiffness_scale, 30.0);
    p.mass_inertia_cg = Polynomial{2.0};
    return p;
  });
  m.supports.push_back({structure::NodeId{1}, {true, true, true, clamped_root, clamped_root, clamped_root}});
  if (with_strut) {
    structure::Node a, b;
    a.id = {101};
    a.position = {kXea, 0.5, -1.5};
    b.id = {102};
    b.position = {kXea, 3.25, -0.75};
    m.nodes.push_back(a);
    m.nodes.push_back(b);
    for (int i = 0; i < 2; ++i) {
      structure::BeamElement e;
      e.id = {101 + i};
      e.node_a = {101 + i};
      e.node_b = {i == 0 ? 102 : 13};  // node 13 is at y = 6 m
      e.orientation = Eigen::Vector3d::UnitX();
      // a truss-like strut: axial stiffness only (negligible bending and torsion, no mass), as
      // the seed's bilinear strut law assumes
      e.properties = test_support::uniform_section(1.0, 4.0e7, 1.0, strut_mass);
      m.beams.push_back(e);
    }
    m.supports.push_back({structure::NodeId{101}, {true, true, true, false, false, false}});  // pinned
  }
  m.reindex();
  return m;
}

struct TrimCase {
  structure::AssembledModel am;
  aero::VortexLattice vlm;
  aeroelastic::SplineTransfer tr;
};

TrimCase make_case(bool with_strut, double stiffness_scale = 1.0, double strut_mass = 0.0, bool clamped_root = true) {
  const structure::Model m = sbw(with_strut, stiffness_scale, strut_mass, clamped_root);
  geometry::LiftingSurface w;
  w.name = "wing";
  geometry::Section root, tip;
  root.chord = tip.chord = kChord;
  tip.leading_edge = {0.0, kSpan, 0.0};
  w.sections = {root, tip};
  w.chordwise = {geometry::Spacing::Kind::kUniform, 4, {}};
  w.spanwise = {{geometry::Spacing::Kind::kUniform, 20, {}}};
  const auto mesh = geometry::build_mesh({w}, geometry::Symmetry::kSymmetric);
  aeroelastic::BeamSpline s;
  s.name = "wing";
  for (int j = 0; j < mesh.n_panel(); ++j) s.panels.push_back(j);
  for (int i = 1; i <= 21; ++i) s.nodes.push_back(structure::NodeId{i});
  s.axis_point = {kXea, 0, 0};
  auto tr = aeroelastic::build_spline_transfer(mesh, m, {}, {s});
  return {structure::AssembledModel(m), aero::VortexLattice(mesh, {}), std::move(tr)};
}

aeroelastic::TrimOptions options(double n, bool strut) {
  aeroelastic::TrimOptions o;
  o.load_factor = n;
  o.weight = 5.0e4;
  o.velocity = 120.0;
  o.density = 1.0;
  if (strut) {
    o.strut_elements = {structure::ElementId{101}, structure::ElementId{102}};
    o.slack_load_factor = 0.8;
  }
  return o;
}
}  // namespace

TEST(Trim, StiffWingTrimsAtTheRigidAngleOfAttack) {
  const TrimCase s = make_case(false, 1e6);
  const auto r = aeroelastic::solve_trim(s.am, s.vlm, s.tr, options(1.0, false));
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  // rigid lattice: alpha = (n W / 2) / (dL/dalpha)
  aero::FlightCondition fc;
  fc.velocity = 120.0;
  fc.density = 1.0;
  fc.alpha = 1e-3;
  const auto sol = s.vlm.solve(fc, {});
  const double lift_per_alpha = sol.panel_force.row(2).sum() / 1e-3;
  std::printf("%s; rigid alpha %.10f rad\n", r.report().c_str(), 2.5e4 / lift_per_alpha);
  EXPECT_NEAR(r.lift, 2.5e4, 1e-6 * 2.5e4);
  EXPECT_NEAR(r.alpha, 2.5e4 / lift_per_alpha, 1e-4 * r.alpha);
}

TEST(Trim, BelowTheSlackLoadFactorTheStrutCarriesNothing) {
  const TrimCase with = make_case(true), without = make_case(false);
  auto o = options(0.5, true);
  const auto r = aeroelastic::solve_trim(with.am, with.vlm, with.tr, o);
  auto oc = options(0.5, false);
  const auto c = aeroelastic::solve_trim(without.am, without.vlm, without.tr, oc);
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  std::printf("n 0.5: strut %s, force %.3e N; tip deflection %.9f vs cantilever %.9f m, alpha %.9f vs %.9f\n",
              r.strut_engaged ? "engaged" : "slack", r.strut_force, r.displacement[6 * 20 + 2],
              c.displacement[6 * 20 + 2], r.alpha, c.alpha);
  EXPECT_FALSE(r.strut_engaged);
  EXPECT_LT(std::abs(r.strut_force), 1e-6 * 2.5e4);
  EXPECT_NEAR(r.displacement[6 * 20 + 2], c.displacement[6 * 20 + 2], 1e-6 * std::abs(c.displacement[6 * 20 + 2]));
  EXPECT_NEAR(r.alpha, c.alpha, 1e-6 * std::abs(c.alpha));
}

TEST(Trim, AboveTheSlackLoadFactorTheStrutForceGrowsWithTheExcess) {
  // Without P Kg the problem is linear above the SLF: N(n) = N' (n - SLF).
  const TrimCase s = make_case(true);
  auto o1 = options(1.5, true), o2 = options(2.5, true);
  o1.geometric_stiffness = o2.geometric_stiffness = false;
  const auto r1 = aeroelastic::solve_trim(s.am, s.vlm, s.tr, o1), r2 = aeroelastic::solve_trim(s.am, s.vlm, s.tr, o2);
  ASSERT_TRUE(r1.strut_engaged && r2.strut_engaged);
  std::printf("strut force n 1.5: %.6f N, n 2.5: %.6f N (ratio %.10f, expected %.10f); gap %.6e m\n", r1.strut_force,
              r2.strut_force, r2.strut_force / r1.strut_force, (2.5 - 0.8) / (1.5 - 0.8), r1.strut_gap);
  EXPECT_GT(r1.strut_force, 0.0) << "tension";
  // linear in n - SLF to round-off (the slack state at the SLF that sets the gap keeps no
  // residual axial stiffness)
  EXPECT_NEAR(r2.strut_force / r1.strut_force, (2.5 - 0.8) / (1.5 - 0.8), 1e-9);
}

TEST(Trim, GeometricStiffnessIterationConverges) {
  const TrimCase s = make_case(true);
  const auto r = aeroelastic::solve_trim(s.am, s.vlm, s.tr, options(2.5, true));
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  std::printf("%s; history:", r.report().c_str());
  for (double h : r.residual_history) std::printf(" %.2e", h);
  std::printf("\n");
  EXPECT_LE(r.residual_history.back(), 1e-9);
  // the inner wing is in compression (the strut's vertical pull is reacted by the wing root)
  EXPECT_LT(r.axial_force[5], 0.0) << "inner wing element axial force " << r.axial_force[5];
}

TEST(Trim, ASlackStrutWithWeightIsNoMechanism) {
  // Slack, the strut's inner node (102) has no stiffness along the strut: its weight along the
  // axis used to slide it by O(1 / 1e-9) on the residual axial stiffness (a near-singular system
  // whose P Kg iteration never settled). Now that direction follows the strut's ends and the
  // weight reaches them as through a vanishing axial stiffness: each of the two equal elements
  // carries half the inner node's axial weight, one in tension, one in compression.
  constexpr double kStrutMass = 40.0;  // [kg/m]
  const TrimCase s = make_case(true, 1.0, kStrutMass);
  const double dy = 2.75, dz = 0.75, length = std::hypot(dy, dz);  // each strut element
  for (const double n : {0.5, 0.8}) {                              // below and at the slack load factor
    const auto r = aeroelastic::solve_trim(s.am, s.vlm, s.tr, options(n, true));
    ASSERT_EQ(r.status, Status::kSuccess) << r.message;
    const auto& x = r.displacement;
    const int inner = s.am.model().node_index(structure::NodeId{102}, "test"),
              end = s.am.model().node_index(structure::NodeId{13}, "test");
    const double axis_inner = (x[6 * inner + 1] * dy + x[6 * inner + 2] * dz) / length;
    const double axis_end = (x[6 * end + 1] * dy + x[6 * end + 2] * dz) / length;
    const Eigen::Index e1 = s.am.model().beam_index(structure::ElementId{101}, "test"),
                       e2 = s.am.model().beam_index(structure::ElementId{102}, "test");
    const double half_weight_along = 0.5 * n * 9.80665 * kStrutMass * length * dz / length;
    std::printf(
        "n %.1f: %d iterations, inner node along the strut %.9f m (end %.9f m), element forces %.9f %.9f N "
        "(+-%.9f expected), strut force %.3e N\n",
        n, r.iterations, axis_inner, axis_end, r.axial_force[e1], r.axial_force[e2], half_weight_along, r.strut_force);
    EXPECT_FALSE(r.strut_engaged);
    EXPECT_LT(r.iterations, 20);
    // half way between the ends (the root is pinned), not sliding away
    EXPECT_NEAR(axis_inner, 0.5 * axis_end, 1e-9 * std::abs(axis_end));
    EXPECT_NEAR(std::abs(r.axial_force[e1]), half_weight_along, 1e-6 * half_weight_along);
    EXPECT_NEAR(r.axial_force[e1] + r.axial_force[e2], 0.0, 1e-9 * half_weight_along);
  }
  // and above it the strut engages from the gap of that slack state
  const auto r = aeroelastic::solve_trim(s.am, s.vlm, s.tr, options(1.5, true));
  ASSERT_EQ(r.status, Status::kSuccess) << r.message;
  EXPECT_TRUE(r.strut_engaged);
  EXPECT_GT(r.strut_force, 0.0);
}

TEST(Trim, ASingularSystemNamesItsMechanism) {
  // the wing root pinned, not clamped: the wing turns about it freely
  const TrimCase s = make_case(false, 1.0, 0.0, false);
  const auto r = aeroelastic::solve_trim(s.am, s.vlm, s.tr, options(1.0, false));
  std::printf("%s\n", r.message.c_str());
  EXPECT_EQ(r.status, Status::kSingular);
  EXPECT_NE(r.message.find("singular"), std::string::npos);
  // the near-null vector's largest DOFs are named (here the yaw about the pin: the tip's x)
  EXPECT_NE(r.message.find("node 21 component 1"), std::string::npos);
}

TEST(Trim, AnUnusableSplineTransferIsAStatusWithItsReason) {
  TrimCase s = make_case(false);
  s.tr.status = Status::kSingular;
  s.tr.message = "spline 'wing': a test's reason";
  const auto r = aeroelastic::solve_trim(s.am, s.vlm, s.tr, options(1.0, false));
  EXPECT_EQ(r.status, Status::kSingular);
  EXPECT_NE(r.message.find("a test's reason"), std::string::npos) << r.message;
}

TEST(Trim, BadOptionsAreErrors) {
  const TrimCase s = make_case(false);
  auto o = options(1.0, false);
  o.weight = 0.0;
  EXPECT_THROW((void)aeroelastic::solve_trim(s.am, s.vlm, s.tr, o), ArgumentError);
  o = options(1.0, false);
  o.strut_elements = {structure::ElementId{999}};
  EXPECT_THROW((void)aeroelastic::solve_trim(s.am, s.vlm, s.tr, o), ArgumentError);
}

TEST(Trim, AStrutForceTargetIsMetAndImpliesTheSlackLoadFactor) {
  // Linear (no P Kg): F(n = 1) = N' (1 - SLF), so the law F(1, SLF 0.8) = 0.2 F(1, SLF 0) holds
  // to round-off, and the target F(1, SLF 0.8) must give back the gap of SLF 0.8 and imply 0.8.
  const TrimCase s = make_case(true);
  auto o = options(1.0, true);
  o.geometric_stiffness = false;
  const auto r08 = aeroelastic::solve_trim(s.am, s.vlm, s.tr, o);
  o.slack_load_factor = 0.0;
  const auto r0 = aeroelastic::solve_trim(s.am, s.vlm, s.tr, o);
  ASSERT_TRUE(r08.strut_engaged && r0.strut_engaged);
  std::printf("F(1 g, SLF 0.8) = %.9g N, F(1 g, SLF 0) = %.9g N, ratio %.12f (law: 0.2)\n", r08.strut_force,
              r0.strut_force, r08.strut_force / r0.strut_force);
  EXPECT_NEAR(r08.strut_force / r0.strut_force, 0.2, 1e-9);
  o.slack_load_factor = 0.3;  // unused with a target
  o.strut_force_target = r08.strut_force;
  const auto t = aeroelastic::solve_trim(s.am, s.vlm, s.tr, o);
  std::printf("target %.9g N: force %.9g N, gap %.9e m (SLF 0.8: %.9e m), implied SLF %.12f, %d trims\n",
              *o.strut_force_target, t.strut_force, t.strut_gap, r08.strut_gap, t.implied_slack_load_factor,
              t.target_iterations);
  ASSERT_EQ(t.status, Status::kSuccess) << t.message;
  EXPECT_NEAR(t.strut_force, r08.strut_force, 1e-6 * r08.strut_force);
  EXPECT_NEAR(t.implied_slack_load_factor, 0.8, 1e-6);
  EXPECT_NEAR(t.strut_gap, r08.strut_gap, 1e-6 * std::abs(r08.strut_gap));
  // A target above F(1, SLF 0) needs a pre-tension: a negative implied slack load factor.
  o.strut_force_target = 1.5 * r0.strut_force;
  const auto p = aeroelastic::solve_trim(s.am, s.vlm, s.tr, o);
  std::printf("target 1.5 F(SLF 0): force %.9g N, implied SLF %.9f\n", p.strut_force, p.implied_slack_load_factor);
  EXPECT_NEAR(p.strut_force, 1.5 * r0.strut_force, 1e-6 * r0.strut_force);
  EXPECT_NEAR(p.implied_slack_load_factor, -0.5, 1e-6);
  // With P Kg the force is no longer affine in the gap; the target is still met (issue: 0.5 %).
  o.geometric_stiffness = true;
  o.strut_force_target = r08.strut_force;
  const auto g = aeroelastic::solve_trim(s.am, s.vlm, s.tr, o);
  std::printf("with P Kg: force %.9g N (target %.9g), implied SLF %.9f, %d trims\n", g.strut_force,
              *o.strut_force_target, g.implied_slack_load_factor, g.target_iterations);
  EXPECT_NEAR(g.strut_force, r08.strut_force, 5e-3 * r08.strut_force);
  o.strut_force_target = -1.0;
  EXPECT_THROW((void)aeroelastic::solve_trim(s.am, s.vlm, s.tr, o), ArgumentError);
}
