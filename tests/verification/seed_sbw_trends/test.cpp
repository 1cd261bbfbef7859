// The seed's design trends of the strut-braced wing (Sulaeman 2001, Figs 2.13, 2.14, 5.9, 5.10)
// on brace's reference aircraft. Our inputs are partly our own (docs/sbw-reference.md), so the
// seed's curves are not numbers to match: what is asserted is the direction of each trend, and
// only where it holds on this model; everything else is printed (README.md here lists what does
// not reproduce, with the numbers). Model: the coarse fidelity below, Mach fixed at the cruise
// Mach 0.85 (the seed does not say which Mach its sweeps used), sea level, zero fuel, 10 modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "brace/sbw/generator.hpp"
#include "brace/sbw/study_model.hpp"
#include "brace/study/runner.hpp"
#include "brace/study/sampling.hpp"
#include "brace/study/study.hpp"
#include "support/sbw_coarse.hpp"
#include "support/verification_record.hpp"

namespace {

using namespace brace;

sbw::ReferenceOptions coarse_options() {
  sbw::ReferenceOptions o = brace::test::coarse_reference_options();
  o.velocities = study::linspace(60.0, 500.0, 89);  // 5 m/s steps
  o.mach = 0.85;
  o.cantilever = false;
  return o;
}

struct Row {
  std::vector<double> x;
  double with = 0.0, without = 0.0;
  int mode_with = 0, mode_without = 0;
};

// The flutter speeds with and without P Kg at every point of a grid (2 threads).
std::vector<Row> sweep(const std::string& name, const std::vector<std::string>& names,
                       const std::vector<std::vector<double>>& values) {
  study::Study s;
  s.name = name;
  s.model = std::make_shared<sbw::StudyModel>(sbw::SbwConfiguration::seed_reference(), coarse_options());
  s.sample = study::grid_sample(names, values);
  s.outputs = {"with_pkg.flutter_speed", "without_pkg.flutter_speed", "with_pkg.flutter_mode",
               "without_pkg.flutter_mode"};
  study::RunnerOptions ro;
  ro.threads = 2;
  const study::StudyResult r = study::run_study(s, ro);
  EXPECT_TRUE(r.complete);
  std::vector<Row> rows;
  for (const auto& p : r.points) {
    EXPECT_EQ(p.status, study::PointStatus::kSuccess) << name << " point " << p.index << ": " << p.reason;
    Row row;
    row.x = p.parameters;
    bool ok = true;
    for (const auto& o : p.outputs) ok = ok && o.has_value();
    EXPECT_TRUE(ok) << name << " point " << p.index << " has no flutter crossing in 60..500 m/s";
    if (!ok) continue;
    row.with = *p.outputs[0];
    row.without = *p.outputs[1];
    row.mode_with = static_cast<int>(*p.outputs[2]);
    row.mode_without = static_cast<int>(*p.outputs[3]);
    std::printf("%s:", name.c_str());
    for (std::size_t j = 0; j < names.size(); ++j) std::printf(" %s = %.6g", names[j].c_str(), row.x[j]);
    std::printf("  V_f with P Kg %.9g m/s (mode %d), without %.9g m/s (mode %d), change %+.4f %%\n", row.with,
                row.mode_with, row.without, row.mode_without, 100.0 * (row.with / row.without - 1.0));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

// Seed Figs 2.13 and 5.9: "the flutter speed decreases significantly as the junction location
// moves outboard from y = 0.8 L to the wing tip", and (Fig. 5.9) "for ys > 0.8, the flutter speed
// of the second plot [with P Kg] drops faster than the first": the reduction due to P Kg grows.
TEST(SeedSbwTrends, OutboardOfPoint8TheFlutterSpeedFallsAndTheCompressiveForceCostsMore) {
  const std::vector<double> etas{0.5, 0.8, 0.85, 0.9, 0.95, 1.0};
  const auto rows = sweep("junction", {"strut.junction.span_fraction"}, {etas});
  ASSERT_EQ(rows.size(), etas.size());
  std::vector<double> x, with, without;
  for (std::size_t i = 1; i < rows.size(); ++i) {  // from 0.8 outboard
    x.push_back(etas[i]);
    with.push_back(rows[i].with);
    without.push_back(rows[i].without);
    EXPECT_LT(rows[i].with, rows[i].without) << "junction " << etas[i];
    if (i == 1) continue;
    EXPECT_LT(rows[i].with, rows[i - 1].with) << "junction " << etas[i - 1] << " -> " << etas[i];
    EXPECT_LT(rows[i].without, rows[i - 1].without) << "junction " << etas[i - 1] << " -> " << etas[i];
    const double r0 = 1.0 - rows[i - 1].with / rows[i - 1].without, r1 = 1.0 - rows[i].with / rows[i].without;
    EXPECT_GT(r1, r0) << "reduction at junction " << etas[i] << " vs " << etas[i - 1];
  }
  brace::verification::series("seed_sbw_trends", "V_f with P Kg against the junction", "junction y / (b/2)",
                              "V_f [m/s]", x, with);
  brace::verification::series("seed_sbw_trends", "V_f without P Kg against the junction", "junction y / (b/2)",
                              "V_f [m/s]", x, without);
  // Seed Sec. 5.7: "the flutter speed at ys = 1.0 is almost one third of the flutter speed at
  // ys = 0.5" (with P Kg). Reported beside ours, not asserted (our inputs differ).
  brace::verification::record("seed_sbw_trends", "V_f(junction 1.0) / V_f(junction 0.5), with P Kg",
                              "Sulaeman 2001 Sec. 5.7 / Fig. 5.9 (\"almost one third\")", 1.0 / 3.0,
                              rows.back().with / rows.front().with, brace::verification::reported());
}

// Seed Fig. 2.14: "the strut support at the rear spar gives the lowest flutter speed ... the
// front spar gives the highest flutter speed, or at least the same as ... the elastic axis".
// Compared like with like (decision 3 of the issue "the strut-braced wing answer"): Fig. 2.14 is
// the chapter-2 model's, without P Kg and with the 3.17 ft offset of Sec. 2.4; here the beam model
// with those, 20 modes and the mode-count check at 30. The rule, fixed before the run: at a
// junction the order V_front >= V_axis > V_rear is asserted only when the three attachments
// flutter on the same mode and each is converged in the mode count (V_f at 20 and 30 modes
// within 2 %); V_front may fall short of V_axis by the larger mode-count band of the two ("at
// least the same"). Every other junction is printed with its numbers (README.md).
TEST(SeedSbwTrends, FrontSparAttachmentAboveElasticAxisAboveRearSpar) {
  sbw::SbwConfiguration base = sbw::SbwConfiguration::seed_reference();
  base.offset_length = 3.17 * 0.3048;  // Sec. 2.4
  base.n_modes = 20;
  const double front = base.wing_box.front_spar, rear = base.wing_box.rear_spar;
  sbw::ReferenceOptions o = coarse_options();
  o.mode_convergence.mode_counts = {20, 30};
  // the elastic axis of the generated wing (a line of constant chord fraction: the attachment
  // at this fraction needs no rigid arm)
  const double axis = sbw::build_sbw_model(base, o.generator).elastic_axis_fraction;
  std::printf("front spar %.6g c, elastic axis %.9g c, rear spar %.6g c; offset 3.17 ft, no P Kg, 20 modes\n", front,
              axis, rear);
  study::Study s;
  s.name = "Fig. 2.14";
  s.model = std::make_shared<sbw::StudyModel>(base, o);
  const std::vector<double> etas{0.69, 0.8, 0.9, 1.0};
  s.sample = study::grid_sample({"strut.junction.span_fraction", "strut.junction.chord_position"},
                                {etas, {front, axis, rear}});
  s.outputs = {"without_pkg.flutter_speed", "without_pkg.flutter_mode", "without_pkg.mode_count_change"};
  study::RunnerOptions ro;
  ro.threads = 2;
  const study::StudyResult r = study::run_study(s, ro);
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.points.size(), 12u);
  int asserted = 0;
  for (std::size_t j = 0; j < etas.size(); ++j) {
    double v[3] = {0, 0, 0}, band[3] = {0, 0, 0};
    int mode[3] = {0, 0, 0};
    bool complete = true;
    for (std::size_t a = 0; a < 3; ++a) {
      const auto& p = r.points[3 * j + a];
      complete = complete && p.outputs[0] && p.outputs[1] && p.outputs[2];
      if (!complete) {
        std::printf("junction %.2f: attachment %zu has no converged flutter answer (%s)\n", etas[j], a,
                    p.reason.c_str());
        break;
      }
      v[a] = *p.outputs[0];
      mode[a] = static_cast<int>(*p.outputs[1]);
      band[a] = *p.outputs[2];
    }
    if (!complete) continue;
    const bool same_mode = mode[0] == mode[1] && mode[1] == mode[2];
    const bool converged = band[0] <= 0.02 && band[1] <= 0.02 && band[2] <= 0.02;
    const bool check = same_mode && converged;
    std::printf("junction %.2f: V_f front %.9g (mode %d, band %.3f %%), axis %.9g (mode %d, %.3f %%), rear %.9g "
                "(mode %d, %.3f %%) m/s: %s\n",
                etas[j], v[0], mode[0], 100 * band[0], v[1], mode[1], 100 * band[1], v[2], mode[2], 100 * band[2],
                check ? "asserted" : same_mode ? "not asserted (not converged in the mode count)"
                                                : "not asserted (the critical mode differs)");
    if (!check) continue;
    ++asserted;
    EXPECT_GE(v[0], v[1] * (1.0 - std::max(band[0], band[1]))) << "front >= axis at junction " << etas[j];
    EXPECT_GT(v[1], v[2]) << "axis > rear at junction " << etas[j];
  }
  std::printf("the ordering was asserted at %d of %zu junctions\n", asserted, etas.size());
}

// Seed Figs 2.15 and 5.10: "the flutter speed decreases as the length of the offset beam
// increases" (5.10: at junctions 0.56, 0.69 and 1.0). Asserted at the reference junction 0.69
// over 0.5 .. 4 times the reference offset (2.74 ft); at 0.56 and at the tip printed (README.md).
TEST(SeedSbwTrends, LongerOffsetBeamLowersTheFlutterSpeedAtTheReferenceJunction) {
  const double h_ref = 2.74 * 0.3048;
  const std::vector<double> h{0.5 * h_ref, h_ref, 2.0 * h_ref, 3.0 * h_ref, 4.0 * h_ref};
  const auto rows = sweep("offset", {"strut.junction.span_fraction", "strut.offset_length"},
                          {{sbw::SbwConfiguration::seed_reference().junction_eta}, h});
  ASSERT_EQ(rows.size(), h.size());
  for (std::size_t i = 1; i < rows.size(); ++i)
    EXPECT_LT(rows[i].with, rows[i - 1].with) << "offset " << h[i - 1] << " -> " << h[i] << " m";
  (void)sweep("offset (not asserted)", {"strut.junction.span_fraction", "strut.offset_length"}, {{0.56, 1.0}, h});
}

// Decisions 2 and 3 of the issue "the strut-braced wing answer", on a converged modal basis.
// The seed (Sec. 5.7, Fig. 5.9) says the P Kg flutter speed "drops faster" for junctions beyond
// 0.8, is "identical" for inboard junctions and "almost always" below the one without. No law
// makes V_f fall always (Courant-Fischer: compressed members lower every frequency, tensioned
// ones raise every one; ReferenceAnalysis.CompressedMembersLowerAndTensionedMembersRaiseEvery-
// Frequency), so the laws asserted are the issue's, fixed before the run:
//  (a) junction >= 0.8: V_with < V_without by more than the mode-count band (the larger
//      relative change of V_f between 20 and 30 modes of the two cases);
//  (b) junction <= 0.3: |V_with / V_without - 1| <= 1.5 %;
//  (c) at least 80 % of the sweep 0.1 .. 1.0 has V_with <= 1.005 V_without;
//  (d) the reduction 1 - V_with / V_without grows from 0.8 to 0.9 to 1.0, and the tip's exceeds
//      the largest of the junctions inboard of 0.8.
// Every point where V_with > V_without is explained in the output by the frequency shift P Kg
// gives the fluttering mode. Model: the coarse fidelity, 20 modes in the headline, the check at
// 20 and 30, Mach 0.85, sea level.
TEST(SeedSbwTrends, DecisionsTwoAndThreeOnAConvergedModalBasis) {
  sbw::ReferenceOptions o = coarse_options();
  o.mode_convergence.mode_counts = {20, 30};
  sbw::SbwConfiguration base = sbw::SbwConfiguration::seed_reference();
  base.n_modes = 20;
  study::Study s;
  s.name = "decisions 2 and 3";
  s.model = std::make_shared<sbw::StudyModel>(base, o);
  std::vector<double> etas;
  for (int i = 1; i <= 10; ++i) etas.push_back(0.1 * i);
  s.sample = study::grid_sample({"strut.junction.span_fraction"}, {etas});
  s.outputs = {"with_pkg.flutter_speed",     "without_pkg.flutter_speed",     "with_pkg.flutter_mode",
               "without_pkg.flutter_mode",   "with_pkg.mode_count_change",    "without_pkg.mode_count_change"};
  for (int i = 1; i <= 20; ++i) {
    s.outputs.push_back("with_pkg.f" + std::to_string(i));
    s.outputs.push_back("without_pkg.f" + std::to_string(i));
  }
  study::RunnerOptions ro;
  ro.threads = 2;
  const study::StudyResult r = study::run_study(s, ro);
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.points.size(), etas.size());
  int below_bound = 0;
  double largest_inboard = -1e300;
  std::vector<double> reduction(etas.size());
  std::vector<double> with_all;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const auto& p = r.points[i];
    for (std::size_t j = 0; j < 6; ++j)
      ASSERT_TRUE(p.outputs[j].has_value()) << "junction " << etas[i] << ": " << s.outputs[j] << " " << p.reason;
    const double with = *p.outputs[0], without = *p.outputs[1];
    const int mode_with = static_cast<int>(*p.outputs[2]), mode_without = static_cast<int>(*p.outputs[3]);
    const double band = std::max(*p.outputs[4], *p.outputs[5]);
    with_all.push_back(with);
    reduction[i] = 1.0 - with / without;
    std::printf("junction %.1f: V_f with P Kg %.9g m/s (mode %d), without %.9g m/s (mode %d), change %+.4f %%, "
                "mode-count band %.4f %%\n",
                etas[i], with, mode_with, without, mode_without, -100.0 * reduction[i], 100.0 * band);
    if (with > without) {
      // the exception's cause: how P Kg moves the natural frequency of the fluttering mode
      const auto m = static_cast<std::size_t>(mode_with - 1);
      const double f_with = *p.outputs[6 + 2 * m], f_without = *p.outputs[7 + 2 * m];
      std::printf("  above: mode %d, the fluttering one, is at %.6g Hz with P Kg against %.6g Hz without (%+.3f %%)%s\n",
                  mode_with, f_with, f_without, 100.0 * (f_with / f_without - 1.0),
                  f_with > f_without ? ": the strut's tension stiffens it more than the inner wing's compression "
                                       "softens it"
                                     : "");
    }
    if (with <= 1.005 * without) ++below_bound;
    if (etas[i] >= 0.8 - 1e-9) EXPECT_LT(with, without * (1.0 - band)) << "(a) junction " << etas[i];
    if (etas[i] <= 0.3 + 1e-9) EXPECT_LE(std::abs(with / without - 1.0), 0.015) << "(b) junction " << etas[i];
    if (etas[i] < 0.8 - 1e-9) largest_inboard = std::max(largest_inboard, reduction[i]);
  }
  const double fraction = static_cast<double>(below_bound) / static_cast<double>(etas.size());
  std::printf("(c) %d of %zu junctions (%.0f %%) have V_with <= 1.005 V_without\n", below_bound, etas.size(),
              100.0 * fraction);
  EXPECT_GE(fraction, 0.8);
  EXPECT_GT(reduction[8], reduction[7]) << "(d) 0.8 -> 0.9";
  EXPECT_GT(reduction[9], reduction[8]) << "(d) 0.9 -> 1.0";
  EXPECT_GT(reduction[9], largest_inboard) << "(d) the tip against the largest inboard reduction";
  std::printf("(d) reduction 0.8 / 0.9 / 1.0: %.4f / %.4f / %.4f %%, largest inboard %.4f %%\n",
              100.0 * reduction[7], 100.0 * reduction[8], 100.0 * reduction[9], 100.0 * largest_inboard);
  brace::verification::record("seed_sbw_trends", "V_f(junction 1.0) / V_f(junction 0.5), with P Kg, 20 modes",
                              "Sulaeman 2001 Sec. 5.7 / Fig. 5.9 (\"almost one third\")", 1.0 / 3.0,
                              with_all[9] / with_all[4], brace::verification::reported());
}
