// The reference analysis of the strut-braced wing on the seed's aircraft (coarse options for
// speed): physics that must hold whatever our partly own inputs are (issue: "Asserted, because
// they follow from the physics"); the seed's numbers are printed beside ours, not asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/vortex_lattice.hpp"
#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/aeroelastic/spline.hpp"
#include "brace/aeroelastic/trim.hpp"
#include "brace/core/error.hpp"
#include "brace/sbw/reference_analysis.hpp"
#include "brace/structure/assembly.hpp"
#include "support/sbw_coarse.hpp"

namespace {

using namespace brace::sbw;

ReferenceOptions coarse() { return brace::test::coarse_reference_options(); }

TEST(ReferenceAnalysis, SeedAircraftCompressiveForceNeverRaisesTheFlutterSpeed) {
  const ReferenceResult r = run_reference_analysis(SbwConfiguration::seed_reference(), coarse(),
                                                   [](const std::string& s) { std::printf("  %s\n", s.c_str()); });
  std::printf("%s", r.report().c_str());
  ASSERT_EQ(r.trim.status, brace::Status::kSuccess) << r.trim.message;
  EXPECT_TRUE(r.trim.strut_engaged);
  EXPECT_GT(r.trim.strut_force, 0.0);  // the strut is in tension at 1 g, above the slack load factor
  ASSERT_EQ(r.buckling_status, brace::Status::kSuccess);
  EXPECT_GT(r.buckling_factor, 1.0);  // the aircraft does not buckle at 1 g
  ASSERT_TRUE(r.with_preload.flutter_speed.has_value());
  ASSERT_TRUE(r.without_preload.flutter_speed.has_value());
  // the inner wing in compression is softer: the preloaded flutter speed is not higher
  EXPECT_LE(*r.with_preload.flutter_speed, *r.without_preload.flutter_speed * (1.0 + 1e-9));
  // the strut in tension puts the inner wing in compression (the seed's premise)
  const auto& beams = r.model.model.beams;
  int n_inner = 0;
  for (std::size_t e = 0; e < beams.size(); ++e)
    for (std::size_t w = 0; w < r.model.wing_elements.size() / 2; ++w)
      if (beams[e].id == r.model.wing_elements[w]) {
        EXPECT_LT(r.trim.axial_force[static_cast<Eigen::Index>(e)], 0.0) << "wing element " << beams[e].id.value;
        ++n_inner;
      }
  EXPECT_GT(n_inner, 0);
  std::printf("inner wing root element axial force %.6g N\n", r.trim.axial_force[0]);
}

TEST(ReferenceAnalysis, BelowTheSlackLoadFactorTheStrutCarriesNothing) {
  ReferenceOptions o = coarse();
  o.load_factor = 0.5;  // SLF 0.8
  o.cantilever = false;
  o.velocities = {100.0, 200.0};
  const ReferenceResult r = run_reference_analysis(SbwConfiguration::seed_reference(), o);
  std::printf("n = 0.5: strut force %.6g N, engaged %d\n", r.trim.strut_force, r.trim.strut_engaged ? 1 : 0);
  EXPECT_FALSE(r.trim.strut_engaged);
  // slack, the strut transmits nothing; its elements carry only their own weight along the axis,
  // tension and compression about zero (aeroelastic/trim.cpp, slack_basis)
  EXPECT_LT(std::abs(r.trim.strut_force), 1e-6 * r.model.half_weight);
  EXPECT_EQ(r.trim.status, brace::Status::kSuccess) << r.trim.message;
}

TEST(ReferenceAnalysis, TheStrutForceLawsOfTheSlackLoadFactorAndTheTarget) {
  // Decision 1 of the strut-braced wing issue: F(1 g, SLF 0.8) = 0.2 F(1 g, SLF 0) within 3 %
  // (exact for a linear strut without P Kg; P Kg and the aerodynamic coupling move it), and a
  // strut-force target (the seed's P_s = 215,387 lbf) met within 0.5 %, with its implied SLF.
  ReferenceOptions o = coarse();
  o.run_flutter = false;
  o.run_buckling = false;
  o.cantilever = false;
  SbwConfiguration c = SbwConfiguration::seed_reference();
  const ReferenceResult r08 = run_reference_analysis(c, o);
  c.slack_load_factor = 0.0;
  const ReferenceResult r0 = run_reference_analysis(c, o);
  const double ratio = r08.trim.strut_force / r0.trim.strut_force;
  std::printf("F(1 g, SLF 0.8) = %.9g N, F(1 g, SLF 0) = %.9g N, ratio %.6f (law 0.2 within 3 %%)\n",
              r08.trim.strut_force, r0.trim.strut_force, ratio);
  EXPECT_NEAR(ratio, 0.2, 0.03 * 0.2);
  c.slack_load_factor = 0.8;
  c.strut_force_target = 215387.0 * kPoundForce;
  const ReferenceResult t = run_reference_analysis(c, o);
  std::printf("target %.9g N: trimmed %.9g N, implied slack load factor %.6f, gap %.6g m [%s]\n", *c.strut_force_target,
              t.trim.strut_force, t.trim.implied_slack_load_factor, t.trim.strut_gap,
              std::string(brace::to_string(t.trim.status)).c_str());
  ASSERT_EQ(t.trim.status, brace::Status::kSuccess) << t.trim.message;
  EXPECT_NEAR(t.trim.strut_force, *c.strut_force_target, 5e-3 * *c.strut_force_target);
  // between the SLF-0 and SLF-0.8 forces, so its implied SLF lies in (0, 0.8)
  EXPECT_GT(t.trim.implied_slack_load_factor, 0.0);
  EXPECT_LT(t.trim.implied_slack_load_factor, 0.8);
}

TEST(ReferenceAnalysis, CompressedMembersLowerAndTensionedMembersRaiseEveryFrequency) {
  // Decision 2 of the strut-braced wing issue, as a law: Kg(N) of a member is N times a positive
  // semi-definite matrix (the Gallagher-Lee form, the integral of the transverse slopes squared),
  // so with only the compressed members' Kg (N < 0) the stiffness falls in the Loewner order and,
  // by Courant-Fischer, no eigenvalue rises; with only the tensioned members' none falls. The 1 g
  // trim's own forces on the seed's aircraft (strut in tension, inner wing compressed).
  ReferenceOptions o = coarse();
  o.run_flutter = false;
  o.run_buckling = false;
  o.cantilever = false;
  const ReferenceResult r = run_reference_analysis(SbwConfiguration::seed_reference(), o);
  ASSERT_EQ(r.trim.status, brace::Status::kSuccess) << r.trim.message;
  const brace::structure::AssembledModel am(r.model.model);
  const Eigen::VectorXd n = r.trim.axial_force;
  const Eigen::VectorXd compressed = n.cwiseMin(0.0), tensioned = n.cwiseMax(0.0);
  const int modes = 8;
  const auto plain = preloaded_modes(am, Eigen::VectorXd(), modes);
  const auto soft = preloaded_modes(am, compressed, modes), stiff = preloaded_modes(am, tensioned, modes);
  ASSERT_EQ(plain.omega_squared.size(), modes);
  for (int i = 0; i < modes; ++i) {
    std::printf("mode %d: K %.9f Hz, K + Kg(compressed) %.9f Hz, K + Kg(tensioned) %.9f Hz\n", i + 1,
                plain.frequency_hz[i], soft.frequency_hz[i], stiff.frequency_hz[i]);
    // eigenvalues to the solver's relative accuracy (residuals <= 1e-10 of ||K phi||)
    EXPECT_LE(soft.omega_squared[i], plain.omega_squared[i] * (1.0 + 1e-9)) << "mode " << i + 1;
    EXPECT_GE(stiff.omega_squared[i], plain.omega_squared[i] * (1.0 - 1e-9)) << "mode " << i + 1;
  }
}

TEST(ReferenceAnalysis, CompressiveForceNeverRaisesTheFlutterSpeedAlongAJunctionSweep) {
  // The seed's thesis (Ch. 5): at every junction position the P Kg flutter speed is not above
  // the one without it (asserted). The seed also finds the reduction growing as the junction
  // moves outboard; here the critical mechanism changes along the sweep (at 0.7 on this coarse
  // model the weakly unstable hump branch no longer crosses and a higher mode is critical), so
  // the reduction is printed, not asserted (docs/sbw-reference.md).
  ReferenceOptions o = coarse();
  o.cantilever = false;
  std::vector<double> velocities;
  for (double v = 100.0; v <= 500.0; v += 5.0) velocities.push_back(v);
  o.velocities = velocities;
  double previous = -1.0;
  for (double eta : {0.5, 0.6, 0.7, 0.8}) {
    SbwConfiguration c = SbwConfiguration::seed_reference();
    c.junction_eta = eta;
    const ReferenceResult r = run_reference_analysis(c, o);
    ASSERT_TRUE(r.with_preload.flutter_speed && r.without_preload.flutter_speed) << "junction " << eta;
    const double with = *r.with_preload.flutter_speed, without = *r.without_preload.flutter_speed;
    const double reduction = 1.0 - with / without;
    std::printf("junction %.2f: strut force %.6g N, V_f %.6g m/s without P Kg, %.6g m/s with (reduction %.4f %%)\n",
                eta, r.trim.strut_force, without, with, 100.0 * reduction);
    EXPECT_LE(with, without * (1.0 + 1e-9)) << "junction " << eta;
    if (reduction < previous) std::printf("  (the reduction is smaller than at the previous junction)\n");
    previous = reduction;
  }
}

TEST(ReferenceAnalysis, AicCacheReturnsTheSameMatricesAndIsSharedBetweenRuns) {
  // (the cache itself: tests/unit/aero/test_unsteady_method.cpp)
  // Two runs of the same point with one shared cache: the second computes no AIC set and gives
  // the same flutter speeds bit for bit.
  ReferenceOptions o = coarse();
  o.cantilever = false;
  o.velocities.clear();
  for (double v = 200.0; v <= 420.0; v += 10.0) o.velocities.push_back(v);
  o.aic_cache = std::make_shared<brace::aero::AicCache>();
  o.mach_quantum = 0.005;
  const ReferenceResult r1 = run_reference_analysis(SbwConfiguration::seed_reference(), o);
  const ReferenceResult r2 = run_reference_analysis(SbwConfiguration::seed_reference(), o);
  std::printf("run 1: %ld AIC sets computed, %ld reused; run 2: %ld computed, %ld reused; V_f %.10g / %.10g m/s\n",
              r1.aic_misses, r1.aic_hits, r2.aic_misses, r2.aic_hits, r1.with_preload.flutter_speed.value_or(0.0),
              r2.with_preload.flutter_speed.value_or(0.0));
  EXPECT_GE(r1.aic_misses, 1);
  EXPECT_EQ(r2.aic_misses, 0);
  EXPECT_GE(r2.aic_hits, 2);
  ASSERT_TRUE(r1.with_preload.flutter_speed && r2.with_preload.flutter_speed);
  EXPECT_EQ(*r1.with_preload.flutter_speed, *r2.with_preload.flutter_speed);
  EXPECT_EQ(*r1.without_preload.flutter_speed, *r2.without_preload.flutter_speed);
  // the matched Mach is a multiple of the quantum
  EXPECT_NEAR(r1.with_preload.mach / o.mach_quantum, std::round(r1.with_preload.mach / o.mach_quantum), 1e-9);
}

// Trim of the seed aircraft at 1 g on its own: the iteration converges (the residual history
// falls to the tolerance), the answer does not depend on the tolerance beyond it, and the strut
// force settles as the structural and aerodynamic meshes are refined.
brace::aeroelastic::TrimResult trim_at(const SbwConfiguration& c, const GeneratorOptions& g, double tolerance,
                                       double load_factor = 1.0) {
  const SbwModel m = build_sbw_model(c, g);
  const brace::structure::AssembledModel am(m.model);
  const auto cruise = brace::aeroelastic::standard_atmosphere(brace::aeroelastic::GeometricAltitude{c.cruise_altitude});
  brace::aero::VlmOptions vo;
  vo.mach = c.cruise_mach;
  vo.theory = brace::aero::VlmOptions::Theory::kLinear;
  const brace::aero::VortexLattice vlm(m.mesh, vo);
  const auto transfer = brace::aeroelastic::build_spline_transfer(m.mesh, m.model, {}, m.splines);
  brace::aeroelastic::TrimOptions to;
  to.weight = c.gross_weight;
  to.density = cruise.density;
  to.velocity = c.cruise_mach * cruise.speed_of_sound;
  to.strut_elements = m.strut_elements;
  to.slack_load_factor = c.slack_load_factor;
  to.tolerance = tolerance;
  to.max_iterations = 100;
  to.load_factor = load_factor;
  to.geometric_stiffness = c.compressive_force;
  return brace::aeroelastic::solve_trim(am, vlm, transfer, to);
}

brace::aeroelastic::TrimResult trim_at(const GeneratorOptions& g, double tolerance) {
  return trim_at(SbwConfiguration::seed_reference(), g, tolerance);
}

GeneratorOptions refined(int f) {
  GeneratorOptions g = coarse().generator;
  g.wing_elements_inboard *= f;
  g.wing_elements_outboard *= f;
  g.strut_elements *= f;
  g.wing_chordwise_boxes *= f;
  g.wing_spanwise_boxes_inboard *= f;
  g.wing_spanwise_boxes_outboard *= f;
  g.strut_chordwise_boxes *= f;
  g.strut_spanwise_boxes *= f;
  return g;
}

TEST(ReferenceAnalysis, TrimConvergesAndIsStableUnderToleranceAndMeshRefinement) {
  const auto loose = trim_at(refined(1), 1e-6);
  const auto tight = trim_at(refined(1), 1e-12);
  ASSERT_EQ(loose.status, brace::Status::kSuccess) << loose.message;
  ASSERT_EQ(tight.status, brace::Status::kSuccess) << tight.message;
  std::printf("tolerance 1e-6: %d iterations, strut force %.12g N; 1e-12: %d iterations, %.12g N\n  residuals:",
              loose.iterations, loose.strut_force, tight.iterations, tight.strut_force);
  for (double r : tight.residual_history) std::printf(" %.2e", r);
  std::printf("\n");
  ASSERT_FALSE(tight.residual_history.empty());
  EXPECT_LE(tight.residual_history.back(), 1e-12);
  // a contraction: the last change is far below the first
  EXPECT_LT(tight.residual_history.back(), 1e-6 * tight.residual_history.front());
  // beyond the tolerance the answer does not move (a converged fixed point: |dx| ~ tol)
  EXPECT_NEAR(loose.strut_force / tight.strut_force, 1.0, 1e-5);
  EXPECT_NEAR(loose.alpha / tight.alpha, 1.0, 1e-5);

  // mesh refinement: 1x, 2x, 3x the coarse mesh (beams and boxes together)
  double f[3];
  for (int i = 0; i < 3; ++i) {
    const auto t = trim_at(refined(i + 1), 1e-10);
    ASSERT_EQ(t.status, brace::Status::kSuccess) << "refinement " << i + 1 << ": " << t.message;
    f[i] = t.strut_force;
    std::printf("mesh x%d: strut force %.10g N, alpha %.10g deg, %d iterations\n", i + 1, t.strut_force,
                t.alpha * 180.0 / 3.141592653589793, t.iterations);
  }
  // the changes shrink as the mesh is refined (convergence), and the last is small
  EXPECT_LT(std::abs(f[2] - f[1]), std::abs(f[1] - f[0]));
  EXPECT_LT(std::abs(f[2] / f[1] - 1.0), 0.02);
}

TEST(ReferenceAnalysis, TrimsWithTheJunctionFarInboardAndNearTheTip) {
  // At the slack load factor the strut is slack; its inner nodes then have no stiffness along
  // it. Kept on 1e-9 of the axial stiffness they made the system near-singular (condition
  // ~1e14, "the trim system is singular" at these junctions, default fidelity at <= 0.25 and
  // the coarse model at 0.993-0.9986 of the half span); eliminated, the trim converges.
  const double slf = SbwConfiguration::seed_reference().slack_load_factor;
  auto check = [&](double eta, const GeneratorOptions& g, const char* fidelity) {
    SbwConfiguration c = SbwConfiguration::seed_reference();
    c.junction_eta = eta;
    const double w2 = 0.5 * c.gross_weight;
    const auto at_slf = trim_at(c, g, 1e-9, slf);
    const auto at_1g = trim_at(c, g, 1e-9, 1.0);
    std::printf(
        "junction %.4f (%s): n = SLF: %s, strut force %.6g N, alpha %.10g deg, %d iterations; n = 1: %s, strut "
        "force %.10g N, alpha %.10g deg, %d iterations\n",
        eta, fidelity, std::string(brace::to_string(at_slf.status)).c_str(), at_slf.strut_force,
        at_slf.alpha * 180.0 / 3.141592653589793, at_slf.iterations,
        std::string(brace::to_string(at_1g.status)).c_str(), at_1g.strut_force, at_1g.alpha * 180.0 / 3.141592653589793,
        at_1g.iterations);
    ASSERT_EQ(at_slf.status, brace::Status::kSuccess) << "junction " << eta << ": " << at_slf.message;
    ASSERT_EQ(at_1g.status, brace::Status::kSuccess) << "junction " << eta << ": " << at_1g.message;
    EXPECT_FALSE(at_slf.strut_engaged);
    EXPECT_LT(std::abs(at_slf.strut_force), 1e-6 * w2);
    EXPECT_NEAR(at_slf.lift, slf * w2, 1e-6 * w2);
    EXPECT_TRUE(at_1g.strut_engaged);
    EXPECT_GT(at_1g.strut_force, 0.0);
    EXPECT_NEAR(at_1g.lift, w2, 1e-6 * w2);
  };
  for (double eta : {0.20, 0.25}) check(eta, GeneratorOptions{}, "default fidelity");
  for (double eta : {0.993, 0.995}) check(eta, coarse().generator, "coarse");
}

TEST(ReferenceAnalysis, EveryCaseNotSolvedCarriesItsReason) {
  // Junction 0.9993 on the coarse model: the outboard wing's 6 elements span 0.07 % of the half
  // span and the wing's beam spline finds coincident stations. Nothing can be solved, and
  // every status says why.
  SbwConfiguration c = SbwConfiguration::seed_reference();
  c.junction_eta = 0.9993;
  ReferenceOptions o = coarse();
  o.velocities = {100.0, 200.0};
  const ReferenceResult r = run_reference_analysis(c, o);
  std::printf("%s", r.report().c_str());
  EXPECT_NE(r.trim.status, brace::Status::kSuccess);
  EXPECT_NE(r.trim.message.find("spline"), std::string::npos) << r.trim.message;
  for (const FlutterCase* fc : {&r.with_preload, &r.without_preload, &r.cantilever}) {
    ASSERT_TRUE(fc->pk.branches.empty()) << fc->label;
    EXPECT_NE(fc->pk.status, brace::Status::kSuccess) << fc->label;
    EXPECT_NE(fc->pk.message.find("spline"), std::string::npos) << fc->label << ": '" << fc->pk.message << "'";
  }
}

TEST(ReferenceAnalysis, StructuralDampingDelaysTheFlutterCrossing) {
  // g of SbwConfiguration::structural_damping enters PK as B_ii += g omega_i M_ii: with
  // positive damping added to every mode the crossing cannot come earlier.
  ReferenceOptions o = coarse();
  o.cantilever = false;
  o.mach = 0.9;
  o.velocities.clear();
  for (double v = 150.0; v <= 500.0; v += 5.0) o.velocities.push_back(v);
  SbwConfiguration c = SbwConfiguration::seed_reference();
  const ReferenceResult r0 = run_reference_analysis(c, o);
  c.structural_damping = 0.02;
  const ReferenceResult r1 = run_reference_analysis(c, o);
  ASSERT_TRUE(r0.without_preload.flutter_speed.has_value());
  std::printf("g = 0: V_f %.10g m/s; g = 0.02: %s%.10g m/s\n", *r0.without_preload.flutter_speed,
              r1.without_preload.flutter_speed ? "" : "no crossing below 500 m/s, ",
              r1.without_preload.flutter_speed.value_or(500.0));
  EXPECT_GT(r1.without_preload.flutter_speed.value_or(1e9), *r0.without_preload.flutter_speed);
}

TEST(ReferenceAnalysis, StagesCanBeSwitchedOff) {
  ReferenceOptions o = coarse();
  o.run_trim = false;
  o.run_buckling = false;
  o.run_flutter = false;
  o.cantilever = false;
  const ReferenceResult r = run_reference_analysis(SbwConfiguration::seed_reference(), o);
  EXPECT_EQ(r.trim.iterations, 0);
  EXPECT_FALSE(r.with_preload.flutter_speed.has_value());
  ASSERT_GT(r.without_preload.modes.frequency_hz.size(), 0);
  o.run_buckling = true;  // needs the trim
  EXPECT_THROW((void)run_reference_analysis(SbwConfiguration::seed_reference(), o), brace::ArgumentError);
}

// Decision 4 of the strut-braced wing issue: every flutter case carries V_f at its own mode count
// (the headline, unchanged) and at the larger counts, with the flag when they differ by > 2 %.
TEST(ReferenceAnalysis, EveryFlutterCaseCarriesTheModeCountCheck) {
  ReferenceOptions o = coarse();
  o.mode_convergence.mode_counts = {10, 20};
  o.cantilever = false;
  const ReferenceResult r = run_reference_analysis(SbwConfiguration::seed_reference(), o);
  for (const FlutterCase* c : {&r.with_preload, &r.without_preload}) {
    ASSERT_TRUE(c->mode_convergence.has_value()) << c->label;
    const auto& mc = *c->mode_convergence;
    std::printf("%s: %s\n", c->label.c_str(), mc.summary.c_str());
    ASSERT_EQ(mc.counts.size(), 2u);
    EXPECT_EQ(mc.counts[0].n_modes, 10);
    EXPECT_EQ(mc.counts[1].n_modes, 20);
    EXPECT_EQ(mc.counts[0].flutter_speed, c->flutter_speed);  // the headline itself
    const bool both = mc.counts[0].flutter_speed && mc.counts[1].flutter_speed;
    if (both) {
      const double change = std::abs(*mc.counts[1].flutter_speed / *mc.counts[0].flutter_speed - 1.0);
      EXPECT_DOUBLE_EQ(*mc.max_change, change);
      EXPECT_EQ(mc.flagged, change > 0.02);
    } else {
      EXPECT_EQ(mc.flagged, mc.counts[0].flutter_speed.has_value() != mc.counts[1].flutter_speed.has_value());
    }
    EXPECT_NE(r.report().find("mode count: V_f with 10/20 modes"), std::string::npos);
  }
  o.mode_convergence.mode_counts = {};
  const ReferenceResult off = run_reference_analysis(SbwConfiguration::seed_reference(), o);
  EXPECT_FALSE(off.with_preload.mode_convergence.has_value());
  EXPECT_EQ(off.with_preload.flutter_speed, r.with_preload.flutter_speed);
}

TEST(ReferenceAnalysis, BadOptionsAreErrors) {
  ReferenceOptions o;
  o.velocities = {100.0, 90.0};
  EXPECT_THROW((void)run_reference_analysis(SbwConfiguration::seed_reference(), o), brace::ArgumentError);
  o = {};
  o.mach = 1.2;
  EXPECT_THROW((void)run_reference_analysis(SbwConfiguration::seed_reference(), o), brace::ArgumentError);
  o = {};
  o.mode_convergence.mode_counts = {20, 10};
  EXPECT_THROW((void)run_reference_analysis(SbwConfiguration::seed_reference(), o), brace::ArgumentError);
}

}  // namespace
