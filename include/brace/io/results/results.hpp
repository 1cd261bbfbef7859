#pragma once
/// \file
/// Writing results: provenance records, atomic file writes, and CSV tables.
///
/// Files are written atomically: the content goes to a temporary file in the target's
/// directory, is flushed to disk, and is then renamed over the target, so a reader (or a run
/// that is killed) sees either the old file or the complete new one, never a partial file.
/// The parent directory must exist; it is not created. A replaced file takes the default
/// permissions of a new file.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "brace/core/version.hpp"

namespace brace::io {

// ---------------------------------------------------------------------------------------
// Provenance

/// Fingerprint of one input file.
struct InputFileRecord {
  std::string path;              ///< as given by the caller
  std::string sha256;            ///< SHA-256 of the file's bytes, 64 lower-case hex digits
  std::uintmax_t size_bytes = 0; ///< file size [bytes]
};

/// What produced a results file: enough to rerun it and to detect a changed input.
struct Provenance {
  std::string program = "brace";
  std::string version = kVersion;          ///< brace version (the build's by default)
  std::vector<std::string> command_line;   ///< argv as given, argv[0] first
  nlohmann::json options = nlohmann::json::object();  ///< resolved options of the run
  std::vector<InputFileRecord> inputs;     ///< input files with their digests
  std::string timestamp_utc;               ///< ISO 8601, e.g. "2024-05-01T12:34:56Z"
  std::string hostname;                    ///< "" when not recorded

  /// {"program", "version", "command_line": [...], "options", "inputs": [{"path", "sha256",
  /// "size_bytes"}], "timestamp_utc", "hostname" (only if recorded)}.
  [[nodiscard]] nlohmann::json to_json() const;
};

/// SHA-256 (FIPS 180-4) of `bytes`, as 64 lower-case hex digits.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);

/// SHA-256 of the bytes of the file at `path`, read in chunks. Throws brace::Error naming the
/// path if the file cannot be read.
[[nodiscard]] std::string sha256_file_hex(const std::filesystem::path& path);

/// Path, digest and size of an input file. Throws brace::Error naming the path if the file
/// cannot be read.
[[nodiscard]] InputFileRecord record_input_file(const std::filesystem::path& path);

/// `time` as UTC ISO 8601 with whole seconds: "2024-05-01T12:34:56Z".
[[nodiscard]] std::string utc_timestamp(std::chrono::system_clock::time_point time = std::chrono::system_clock::now());

/// Name of this machine, or "" if the system does not tell.
[[nodiscard]] std::string host_name();

/// argv[0..argc) as strings.
[[nodiscard]] std::vector<std::string> command_line(int argc, const char* const* argv);

/// A Provenance for a run now: version kVersion, the given command line and options, a
/// record of every input file (throws brace::Error if one cannot be read), the current UTC
/// time, and the host name only if `record_hostname` (it can identify a person or site).
[[nodiscard]] Provenance make_provenance(std::vector<std::string> command_line, nlohmann::json options,
                                         std::span<const std::filesystem::path> input_files,
                                         bool record_hostname = false);

// ---------------------------------------------------------------------------------------
// Atomic writes

/// Writes `text` to `path` atomically (see the file comment). Throws brace::Error naming the
/// path and the reason on failure, after removing the temporary file.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

/// Writes `value` as JSON (indented by `indent` spaces, -1 for one line, then a newline) to
/// `path` atomically. Non-finite numbers are written as null (JSON has no NaN). Throws
/// brace::Error naming the path on failure, including strings that are not valid UTF-8.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& value, int indent = 2);

// ---------------------------------------------------------------------------------------
// CSV

/// `value` with 17 significant digits ("%.17g"), enough to read back the same double;
/// non-finite values as "nan", "inf", "-inf".
[[nodiscard]] std::string format_double(double value);

/// `field` quoted per RFC 4180 if it holds a comma, a double quote, CR or LF (inner quotes
/// doubled); otherwise unchanged.
[[nodiscard]] std::string csv_escape(std::string_view field);

/// A CSV table built in memory: a header row, then rows of numbers and strings. Doubles are
/// written by format_double, integers exactly, strings by csv_escape; lines end with "\n".
class CsvWriter {
 public:
  using Cell = std::variant<double, std::int64_t, std::string>;

  /// Throws brace::ArgumentError if `header` is empty.
  explicit CsvWriter(std::vector<std::string> header);

  /// Appends a row. Throws brace::ArgumentError unless it has one cell per header column.
  void add_row(std::vector<Cell> row);
  /// Appends a row of doubles. Throws as above.
  void add_row(std::span<const double> row);

  [[nodiscard]] std::size_t n_column() const noexcept { return header_.size(); }
  [[nodiscard]] std::size_t n_row() const noexcept { return rows_.size(); }

  /// The whole table as CSV text.
  [[nodiscard]] std::string to_string() const;
  /// Writes to_string() to `path` atomically. Throws brace::Error as write_text_atomically.
  void write(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace brace::io
