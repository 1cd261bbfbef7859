// The thread runner: results bit-identical for 1 and 2 threads (stand-in analysis and the real
// small SBW), failing points recorded while the study goes on, the AIC cache shared.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "brace/sbw/study_model.hpp"
#include "brace/study/results.hpp"
#include "brace/study/runner.hpp"
#include "small_settings.hpp"

namespace {
using namespace brace::study;
using brace::sbw::ReferenceResult;

ReferenceResult fake(const brace::sbw::SbwConfiguration& c, const brace::sbw::ReferenceOptions&) {
  if (c.junction_eta > 0.75) throw std::runtime_error("junction too far out for the stand-in");
  ReferenceResult r;
  double v = 200.0;
  for (int i = 0; i < 1000; ++i) v += std::sin(c.junction_eta * i) * 1e-3;  // some arithmetic
  r.with_preload.flutter_speed = v;
  r.with_preload.flutter_frequency = 2.5;
  r.with_preload.flutter_branch = 0;
  if (c.junction_eta < 0.55) r.without_preload.flutter_speed = 1.05 * v;
  r.without_preload.flutter_frequency = 2.6;
  r.without_preload.flutter_branch = 1;
  return r;
}

Study fake_study() {
  Study s;
  s.name = "fake";
  s.model = std::make_shared<brace::sbw::StudyModel>(brace::sbw::SbwConfiguration::seed_reference(),
                                                     brace::sbw::ReferenceOptions{}, false, fake);
  s.sample = grid_sample({"strut.junction.span_fraction"}, {linspace(0.5, 0.8, 13)});
  s.outputs = {"with_pkg.flutter_speed", "with_pkg.flutter_ratio", "without_pkg.flutter_speed"};
  s.reference_from_base = true;
  return s;
}

TEST(Runner, OneAndTwoThreadsGiveTheSameTableAndFailuresAreRecorded) {
  RunnerOptions o;
  o.threads = 1;
  const StudyResult r1 = run_study(fake_study(), o);
  o.threads = 2;
  int progress_calls = 0;
  o.progress = [&](const Progress& p) {
    ++progress_calls;
    EXPECT_LE(p.done, p.total);
  };
  const StudyResult r2 = run_study(fake_study(), o);
  std::printf("%s%s", r1.report().c_str(), r2.report().c_str());
  EXPECT_TRUE(r1.complete);
  EXPECT_EQ(r1.points.size(), 13u);
  EXPECT_EQ(progress_calls, 13);
  EXPECT_EQ(table_csv(r1), table_csv(r2));
  int failed = 0;
  for (const auto& p : r1.points) failed += p.status == PointStatus::kFailed;
  EXPECT_EQ(failed, 2);  // eta 0.775, 0.8
  EXPECT_EQ(r1.n_failed, 2);
  ASSERT_TRUE(r1.reference_speed.has_value());
  EXPECT_EQ(*r1.points[0].outputs[1], *r1.points[0].outputs[0] / *r1.reference_speed);
}

TEST(Runner, RealSmallStrutBracedWingIsBitIdenticalOnOneAndTwoThreadsAndReusesAics) {
  Study s;
  s.name = "fuel";
  auto base = brace::sbw::SbwConfiguration::seed_reference();
  base.n_modes = 6;
  s.model = std::make_shared<brace::sbw::StudyModel>(base, small_reference_options());
  // Fuel does not move the aerodynamic mesh: the AIC set is computed once and reused.
  s.sample = grid_sample({"fuel.mass"}, {{0.0, 4000.0}});
  s.outputs = {"with_pkg.flutter_speed", "without_pkg.flutter_speed", "with_pkg.f1", "trim.strut_force"};
  RunnerOptions o;
  o.threads = 1;
  auto t0 = std::chrono::steady_clock::now();
  const StudyResult r1 = run_study(s, o);
  const double t1 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.threads = 2;
  t0 = std::chrono::steady_clock::now();
  const StudyResult r2 = run_study(s, o);
  const double t2 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s", table_csv(r1).c_str());
  std::printf("%s%s", r1.report().c_str(), r2.report().c_str());
  std::printf("wall: 1 thread %.3f s, 2 threads %.3f s for 2 points\n", t1, t2);
  EXPECT_EQ(table_csv(r1), table_csv(r2));
  for (const auto& p : r1.points) EXPECT_NE(p.status, PointStatus::kFailed) << p.reason;
  EXPECT_GE(r1.aic_hits, 1);    // shared by the cases and the points
  EXPECT_EQ(r1.aic_misses, 1);  // one mesh, one Mach, one k list
}

}  // namespace
