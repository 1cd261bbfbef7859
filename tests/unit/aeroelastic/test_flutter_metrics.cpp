// Hard flutter versus hump, and the damping-criterion speed (aeroelastic/flutter_metrics.hpp), on
// constructed V-g branches whose crossings and peaks are known by construction: g(V) piecewise
// linear on a 10 m/s sweep, so every crossing of g = 0 and of g = -0.03 is exact under the linear
// interpolation both use.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "brace/aeroelastic/flutter_chain.hpp"
#include "brace/aeroelastic/flutter_metrics.hpp"
#include "brace/core/error.hpp"
#include "support/typical_section.hpp"

namespace {
using namespace brace::aeroelastic;

FlutterBranch branch(int mode, const std::function<double(double)>& g, double f_hz) {
  FlutterBranch b;
  b.mode = mode;
  for (double v = 100.0; v <= 400.0 + 1e-9; v += 10.0) {
    FlutterPoint p;
    p.velocity = v;
    p.eas = v;
    p.density = 1.225;
    p.frequency_hz = f_hz;
    p.damping_g = g(v);
    b.points.push_back(p);
  }
  return b;
}

// Mode 0: a hump: g = -0.02 + 0.025 (1 - |V - 250| / 50) between 200 and 300, peak +0.005 at
// 250; crosses 0 at 240, restabilises at 260. Mode 1: hard: g = -0.06 + 0.0004 (V - 200) above
// 200, crosses -0.03 at 275 and 0 at 350, +0.02 at 400. Mode 2: slow: g = -0.004 + 0.00004 (V -
// 300) above 300: crosses 0 at 400 (the sweep's last point), still rising.
FlutterResult constructed() {
  FlutterResult r;
  r.branches.push_back(branch(
      0,
      [](double v) { return std::abs(v - 250.0) < 50.0 ? -0.02 + 0.025 * (1.0 - std::abs(v - 250.0) / 50.0) : -0.02; },
      3.0));
  r.branches.push_back(branch(
      1, [](double v) { return v < 200.0 ? -0.06 : -0.06 + 0.0004 * (v - 200.0); }, 5.0));
  r.branches.push_back(branch(
      2, [](double v) { return v < 300.0 ? -0.004 : -0.004 + 0.00004 * (v - 300.0); }, 7.0));
  r.crossings = find_crossings(r.branches);
  return r;
}

TEST(FlutterMetrics, AHumpIsRejectedAndTheHardCrossingKept) {
  const FlutterResult r = constructed();
  const FlutterMetrics m = classify_crossings(r);
  for (const auto& c : m.crossings)
    std::printf("mode %d at %.12g m/s: %s (criterion %s)\n", c.mode + 1, c.crossing.velocity, c.description.c_str(),
                c.criterion_velocity ? std::to_string(*c.criterion_velocity).c_str() : "-");
  ASSERT_EQ(m.crossings.size(), 3u);
  const ClassifiedCrossing& hump = m.crossings[0];
  EXPECT_EQ(hump.mode, 0);
  EXPECT_NEAR(hump.crossing.velocity, 240.0, 1e-9);
  EXPECT_EQ(hump.kind, CrossingClass::kHump);
  EXPECT_NEAR(hump.peak_damping, 0.005, 1e-15);
  EXPECT_EQ(hump.peak_velocity, 250.0);
  ASSERT_TRUE(hump.restabilises_at.has_value());
  EXPECT_NEAR(*hump.restabilises_at, 260.0, 1e-9);
  EXPECT_FALSE(hump.criterion_velocity.has_value());  // its g never falls below -0.02

  const ClassifiedCrossing& hard = m.crossings[1];
  EXPECT_EQ(hard.mode, 1);
  EXPECT_NEAR(hard.crossing.velocity, 350.0, 1e-9);
  EXPECT_EQ(hard.kind, CrossingClass::kHard);
  EXPECT_NEAR(hard.peak_damping, 0.02, 1e-15);
  EXPECT_FALSE(hard.restabilises_at.has_value());
  ASSERT_TRUE(hard.criterion_velocity.has_value());
  EXPECT_NEAR(*hard.criterion_velocity, 275.0, 1e-9);

  // Still rising at the sweep's end with a peak below 0.01: not called a hump (peak unknown).
  const ClassifiedCrossing& slow = m.crossings[2];
  EXPECT_EQ(slow.mode, 2);
  EXPECT_TRUE(slow.rises_to_sweep_end);
  EXPECT_EQ(slow.kind, CrossingClass::kHard);

  ASSERT_TRUE(m.criterion_velocity.has_value());
  EXPECT_NEAR(*m.criterion_velocity, 275.0, 1e-9);
  EXPECT_EQ(m.criterion_branch, 1);

  // The chain's headline is the first hard crossing; the hump is listed, not headlined.
  const CriticalCrossings x = critical_crossings(r);
  ASSERT_TRUE(x.flutter && x.first_any);
  EXPECT_NEAR(x.flutter->velocity, 350.0, 1e-9);
  EXPECT_EQ(x.flutter_mode, 1);
  EXPECT_NEAR(x.first_any->velocity, 240.0, 1e-9);
}

TEST(FlutterMetrics, ThresholdsDecide) {
  const FlutterResult r = constructed();
  CrossingClassOptions o;
  o.hump_peak_damping = 0.004;  // the hump's peak 0.005 is above: hard
  EXPECT_EQ(classify_crossings(r, o).crossings[0].kind, CrossingClass::kHard);
  o.hump_speed_band = 0.1;  // restabilises at 260 <= 1.1 x 240: a hump again
  EXPECT_EQ(classify_crossings(r, o).crossings[0].kind, CrossingClass::kHump);
  o = {};
  o.criterion_damping = 0.05;  // g = -0.05 at V = 225 on mode 1
  EXPECT_NEAR(*classify_crossings(r, o).criterion_velocity, 225.0, 1e-9);
  o.criterion_damping = 0.0;
  EXPECT_THROW(o.validate(), brace::ArgumentError);
  o = {};
  o.hump_peak_damping = -1.0;
  EXPECT_THROW((void)classify_crossings(r, o), brace::ArgumentError);
}

}  // namespace

// Decision 4 of the issue: a crossing whose bracketing points took Q(k) from outside the table
// is flagged and never headlined; the next hard crossing on tabulated Q(k) is.
TEST(FlutterMetrics, ACrossingOnExtrapolatedQkIsNeverTheHeadline) {
  FlutterResult r = constructed();
  for (auto& p : r.branches[1].points)  // mode 1's hard crossing at 350 m/s: extrapolated
    if (p.velocity >= 340.0 && p.velocity <= 350.0) p.extrapolated = true;
  const FlutterMetrics m = classify_crossings(r);
  ASSERT_EQ(m.crossings.size(), 3u);
  std::printf("%s\n", m.crossings[1].description.c_str());
  EXPECT_TRUE(m.crossings[1].extrapolated);
  EXPECT_EQ(m.crossings[1].kind, CrossingClass::kHard);
  EXPECT_NE(m.crossings[1].description.find("on extrapolated Q(k)"), std::string::npos);
  EXPECT_FALSE(m.crossings[0].extrapolated);
  EXPECT_FALSE(m.crossings[2].extrapolated);
  const CriticalCrossings x = critical_crossings(r);
  ASSERT_TRUE(x.flutter.has_value());
  EXPECT_NEAR(x.flutter->velocity, 400.0, 1e-9);  // mode 2's crossing, on tabulated Q(k)
  EXPECT_EQ(x.flutter_mode, 2);
}

// The mode-count check (aeroelastic::mode_convergence) on the Theodorsen typical section (2
// modes, the headline) extended by two added modes. Decoupled added modes cannot change the
// answer: V_f is the headline's to the last digit and the check settles at the first added
// count. An added mode coupled to the plunge through the stiffness moves V_f by more than 2 %:
// flagged.
namespace {
struct Extended {
  brace::aeroelastic::ModalStructure s;
  brace::aeroelastic::GafTable gaf;
};
Extended extend(double coupling) {
  const brace::test_support::TypicalSection ts;
  const auto s2 = ts.structure();
  const auto g2 = ts.table(brace::test_support::linspace(0.0, 3.0, 301));
  Extended e;
  const double m = ts.mass();
  e.s.mass = Eigen::MatrixXd::Zero(4, 4);
  e.s.stiffness = Eigen::MatrixXd::Zero(4, 4);
  e.s.mass.topLeftCorner(2, 2) = s2.mass;
  e.s.stiffness.topLeftCorner(2, 2) = s2.stiffness;
  for (int i = 2; i < 4; ++i) {
    e.s.mass(i, i) = m;
    e.s.stiffness(i, i) = m * (1.5 + i) * (1.5 + i);  // 3.5 and 4.5 omega_alpha: above both
  }
  e.s.stiffness(0, 2) = e.s.stiffness(2, 0) = coupling * m;
  e.gaf = g2;
  for (auto& q : e.gaf.q) {
    Eigen::MatrixXcd q4 = Eigen::MatrixXcd::Zero(4, 4);
    q4.topLeftCorner(2, 2) = q;
    q = q4;
  }
  return e;
}
}  // namespace

TEST(ModeConvergence, DecoupledModesSettleAndACoupledOneIsFlagged) {
  const brace::test_support::TypicalSection ts;
  FlutterOptions fo;
  fo.method = FlutterMethod::kPK;
  fo.velocities = brace::test_support::linspace(0.5, 3.0, 251);
  fo.densities = {ts.rho};
  ModeConvergenceOptions mo;
  mo.mode_counts = {2, 3, 4};
  for (double coupling : {0.0, 0.6}) {
    const Extended e = extend(coupling);
    ModalStructure s2;
    s2.mass = e.s.mass.topLeftCorner(2, 2);
    s2.stiffness = e.s.stiffness.topLeftCorner(2, 2);
    GafTable g2 = e.gaf;
    for (auto& q : g2.q) q = Eigen::MatrixXcd(q.topLeftCorner(2, 2));
    const CriticalCrossings h = critical_crossings(solve_flutter(s2, g2, fo));
    ASSERT_TRUE(h.flutter.has_value());
    ModeCountFlutter headline;
    headline.n_modes = 2;
    headline.flutter_speed = h.flutter->velocity;
    headline.flutter_frequency = h.flutter->frequency_hz;
    headline.flutter_mode = h.flutter_mode;
    const ModeConvergence c = mode_convergence(e.s, e.gaf, fo, headline, mo);
    std::printf("coupling %.1f: %s\n", coupling, c.summary.c_str());
    ASSERT_GE(c.counts.size(), 2u);
    ASSERT_TRUE(c.counts[1].flutter_speed.has_value());
    if (coupling == 0.0) {
      EXPECT_EQ(c.counts.size(), 2u);  // settled at 3 modes: 4 not solved
      EXPECT_EQ(*c.counts[1].flutter_speed, *headline.flutter_speed);
      EXPECT_TRUE(c.settled);
      EXPECT_FALSE(c.flagged);
    } else {
      EXPECT_GT(*c.max_change, 0.02);
      EXPECT_TRUE(c.flagged);
      EXPECT_NE(c.summary.find("FLAGGED"), std::string::npos);
    }
  }
  mo.mode_counts = {3, 3};
  EXPECT_THROW((void)mode_convergence(extend(0.0).s, extend(0.0).gaf, fo, {}, mo), brace::ArgumentError);
}
