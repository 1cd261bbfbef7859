// Journal and table: lines read back bit for bit, a cut last line ignored, a study stopped
// after some points and resumed gives the table of an uninterrupted run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "brace/core/error.hpp"
#include "brace/sbw/study_model.hpp"
#include "brace/study/results.hpp"

namespace {
using namespace brace::study;
namespace fs = std::filesystem;

brace::sbw::ReferenceResult fake(const brace::sbw::SbwConfiguration& c, const brace::sbw::ReferenceOptions&) {
  brace::sbw::ReferenceResult r;
  r.with_preload.flutter_speed = 1.0 / 3.0 + c.offset_length * c.offset_length;  // not a short decimal
  r.with_preload.flutter_frequency = 2.0;
  r.with_preload.flutter_branch = 0;
  return r;
}

Study study() {
  Study s;
  s.name = "offset";
  s.model = std::make_shared<brace::sbw::StudyModel>(brace::sbw::SbwConfiguration::seed_reference(),
                                                     brace::sbw::ReferenceOptions{}, false, fake);
  s.sample = grid_sample({"strut.offset_length", "fuel.mass"}, {linspace(0.3, 2.0, 5), {0.0, 1000.0}});
  s.outputs = {"with_pkg.flutter_speed", "with_pkg.flutter_ratio", "without_pkg.flutter_speed"};
  s.reference_from_base = true;
  return s;
}

TEST(Results, JournalLineRoundTripsBitForBit) {
  PointResult p;
  p.index = 7;
  p.parameters = {0.1, 1.0 / 3.0, 6.02214076e23};
  p.outputs = {std::nullopt, 2.0 / 3.0, -1e-300};
  p.status = PointStatus::kPartial;
  p.reason = "with_pkg.flutter_speed: no crossing, \"quoted\"";
  const PointResult q = point_from_json_line(point_to_json_line(p));
  EXPECT_EQ(q.index, 7);
  EXPECT_EQ(q.parameters, p.parameters);
  EXPECT_EQ(q.outputs, p.outputs);
  EXPECT_EQ(q.status, p.status);
  EXPECT_EQ(q.reason, p.reason);
  std::printf("%s\n", point_to_json_line(p).c_str());
}

TEST(Results, StoppedAndResumedStudyGivesTheSameTable) {
  // a folder of this process (parallel or leftover runs must not share the journal)
  const fs::path dir = fs::temp_directory_path() / ("brace_study_test_results_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path journal = dir / "journal.jsonl";
  const Study s = study();
  const auto outputs = resolved_outputs(s);

  RunnerOptions o;
  o.threads = 2;
  const StudyResult full = run_study(s, o);

  {  // part 1: the reference and 4 points, then "killed"
    JournalWriter w(journal, s.signature(), s.sample.names, outputs, false);
    RunnerOptions a = o;
    a.threads = 1;  // with 2 threads a point already started when the 5th ends also finishes: 5 or 6
    a.max_new_points = 5;
    a.on_point = [&](const PointResult& p) {
      w.append(p);
      return true;
    };
    const StudyResult part = run_study(s, a);
    EXPECT_FALSE(part.complete);
    std::printf("part 1: %s", part.report().c_str());
  }
  {  // a kill in the middle of a line
    std::ofstream cut(journal, std::ios::app);
    cut << "{\"index\": 9, \"parameters\": [2.0";
  }
  const JournalContents c = read_journal(journal);
  EXPECT_EQ(c.ignored_lines, 1);
  EXPECT_EQ(c.points.size(), 5u);
  EXPECT_EQ(c.signature, s.signature());
  int computed_again = 0;
  JournalWriter w(journal, s.signature(), s.sample.names, outputs, true);
  RunnerOptions b = o;
  b.completed = c.points;
  b.on_point = [&](const PointResult& p) {
    w.append(p);
    ++computed_again;
    return true;
  };
  const StudyResult resumed = run_study(s, b);
  std::printf("resumed: %s", resumed.report().c_str());
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(computed_again, 10 - 4);
  EXPECT_EQ(resumed.n_resumed, 4);
  EXPECT_EQ(table_csv(resumed), table_csv(full));
  std::printf("%s", table_csv(resumed).c_str());
  // the journal now holds every point: a third run computes nothing
  RunnerOptions d = o;
  d.completed = read_journal(journal).points;
  const StudyResult again = run_study(s, d);
  EXPECT_EQ(again.n_computed, 0);
  EXPECT_EQ(table_csv(again), table_csv(full));
  // another study refuses the journal
  Study other = s;
  other.sample.points[0][0] = 0.31;
  EXPECT_THROW(JournalWriter(journal, other.signature(), s.sample.names, outputs, true), brace::ArgumentError);
  RunnerOptions e = o;
  e.completed = d.completed;
  EXPECT_THROW((void)run_study(other, e), brace::ArgumentError);
  fs::remove_all(dir);
}

}  // namespace
