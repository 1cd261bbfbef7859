#pragma once
/// \file
/// The study's journal and table text (no file formats of io: the atomic CSV/JSON writing with
/// provenance is io/results/study_results.hpp).
///
/// Journal: JSON lines. The first line is a header {"journal": "brace study", "version": 1,
/// "signature": Study::signature() + extra, "parameters": [...], "outputs": [...]}; then one
/// line per finished point {"index", "parameters": [...], "outputs": [number or null, ...],
/// "status", "reason", "seconds", "aic_hits", "aic_misses"}, appended and flushed as each
/// point finishes. Doubles are written with 17 significant digits and read back bit for bit. A
/// last line cut by a kill is ignored when reading.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "brace/study/runner.hpp"

namespace brace::study {

/// One journal line (no newline).
[[nodiscard]] std::string point_to_json_line(const PointResult& p);
/// Parses a journal point line. Throws ArgumentError naming what is wrong.
[[nodiscard]] PointResult point_from_json_line(const std::string& line);

struct JournalContents {
  std::string signature;
  std::vector<std::string> parameters, outputs;
  std::vector<PointResult> points;
  int ignored_lines = 0;  ///< unreadable lines (a cut last line)
};

/// Reads a journal. Throws ArgumentError if the file cannot be read or its header is missing.
[[nodiscard]] JournalContents read_journal(const std::filesystem::path& path);

/// Appends points to a journal, one flushed line each.
class JournalWriter {
 public:
  /// With `resume` and an existing file: appends after checking its signature equals
  /// `signature` (ArgumentError otherwise, naming the file). Else: creates / truncates the file
  /// and writes the header. Throws ArgumentError if the file cannot be opened.
  JournalWriter(const std::filesystem::path& path, const std::string& signature,
                const std::vector<std::string>& parameters, const std::vector<std::string>& outputs, bool resume);
  void append(const PointResult& p);  ///< writes and flushes one line
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

/// The table as CSV: index, the parameters, the outputs, status, reason; doubles "%.17g",
/// empty cells for missing outputs; one row per finished point in index order. Nothing in it
/// depends on timing or on the thread / rank count.
[[nodiscard]] std::string table_csv(const StudyResult& r);

/// A value as "%.17g" (what table_csv writes).
[[nodiscard]] std::string format_number(double v);

}  // namespace brace::study
