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
