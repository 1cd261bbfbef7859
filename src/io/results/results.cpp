#include "brace/io/results/results.hpp"

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <system_error>
#include <utility>

#if __has_include(<unistd.h>)
#include <unistd.h>
#define BRACE_IO_HAVE_UNISTD 1
#endif

#include <fmt/format.h>

#include "brace/core/error.hpp"
#include "io/detail/sha256.hpp"

namespace brace::io {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// Provenance

nlohmann::json Provenance::to_json() const {
  nlohmann::json files = nlohmann::json::array();
  for (const InputFileRecord& f : inputs) {
    files.push_back({{"path", f.path}, {"sha256", f.sha256}, {"size_bytes", f.size_bytes}});
  }
  nlohmann::json j = {{"program", program},   {"version", version},     {"command_line", command_line},
                      {"options", options},   {"inputs", files},        {"timestamp_utc", timestamp_utc}};
  if (!hostname.empty()) j["hostname"] = hostname;
  return j;
}

std::string sha256_hex(std::string_view bytes) {
  detail::Sha256 hash;
  hash.update(bytes);
  return detail::to_hex(hash.finish());
}

namespace {

struct FileDigest {
  std::string hex;
  std::uintmax_t size = 0;
};

FileDigest digest_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path)) {
    throw Error(fmt::format("cannot read input file '{}' to record its SHA-256", path.string()));
  }
  detail::Sha256 hash;
  std::vector<char> chunk(std::size_t{1} << 16);
  std::uintmax_t size = 0;
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    hash.update(chunk.data(), n);
    size += n;
  }
  if (in.bad()) throw Error(fmt::format("error while reading input file '{}'", path.string()));
  return {detail::to_hex(hash.finish()), size};
}

}  // namespace

std::string sha256_file_hex(const fs::path& path) { return digest_file(path).hex; }

InputFileRecord record_input_file(const fs::path& path) {
  FileDigest d = digest_file(path);
  return {path.string(), std::move(d.hex), d.size};
}

std::string utc_timestamp(std::chrono::system_clock::time_point time) {
  using namespace std::chrono;
  const auto seconds_since_epoch = floor<seconds>(time);
  const auto day = floor<days>(seconds_since_epoch);
  const year_month_day date{day};
  const hh_mm_ss clock{seconds_since_epoch - day};
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", static_cast<int>(date.year()),
                     static_cast<unsigned>(date.month()), static_cast<unsigned>(date.day()), clock.hours().count(),
                     clock.minutes().count(), clock.seconds().count());
}

std::string host_name() {
#ifdef BRACE_IO_HAVE_UNISTD
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) == 0) return std::string(name.data());
#endif
  return "";
}

std::vector<std::string> command_line(int argc, const char* const* argv) {
  std::vector<std::string> out;
  for (int i = 0; i < argc; ++i) out.emplace_back(argv[i] != nullptr ? argv[i] : "");
  return out;
}

Provenance make_provenance(std::vector<std::string> command_line, nlohmann::json options,
                           std::span<const fs::path> input_files, bool record_hostname) {
  Provenance p;
  p.command_line = std::move(command_line);
  p.options = std::move(options);
  for (const fs::path& f : input_files) p.inputs.push_back(record_input_file(f));
  p.timestamp_utc = utc_timestamp();
  if (record_hostname) p.hostname = host_name();
  return p;
}

// ---------------------------------------------------------------------------------------
// Atomic writes

namespace {

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

// A fresh temporary file next to `target`, opened exclusively ("x": never an existing file).
std::pair<fs::path, std::FILE*> open_temporary(const fs::path& target) {
  static std::atomic<std::uint64_t> counter{0};
  static const std::uint64_t salt = [] {
    std::random_device device;
    return (std::uint64_t{device()} << 32) ^ device();
  }();
  const fs::path dir = target.parent_path();
  int err = 0;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::uint64_t id = salt ^ (counter.fetch_add(1) * 0x9e3779b97f4a7c15ULL);
    fs::path tmp = dir / fmt::format(".{}.{:016x}.tmp", target.filename().string(), id);
    if (std::FILE* f = std::fopen(tmp.c_str(), "wbx")) return {std::move(tmp), f};
    err = errno;
    if (err != EEXIST) break;
  }
  throw Error(fmt::format("cannot write '{}': cannot create a temporary file in '{}' ({})", target.string(),
                          dir.empty() ? "." : dir.string(), errno_text(err)));
}

}  // namespace

void write_text_atomically(const fs::path& path, std::string_view text) {
  if (path.filename().empty() || path.filename() == "." || path.filename() == "..") {
    throw Error(fmt::format("cannot write '{}': not a file name", path.string()));
  }
  auto [tmp, file] = open_temporary(path);
  bool ok = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  ok = ok && std::fflush(file) == 0;
#ifdef BRACE_IO_HAVE_UNISTD
  // Flush to disk before the rename, so that a crash cannot leave a renamed empty file.
  ok = ok && fsync(fileno(file)) == 0;
#endif
  int err = ok ? 0 : errno;
  if (std::fclose(file) != 0 && ok) {
    ok = false;
    err = errno;
  }
  std::error_code ec;
  if (!ok) {
    fs::remove(tmp, ec);
    throw Error(fmt::format("cannot write '{}': {}", path.string(), errno_text(err)));
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw Error(fmt::format("cannot write '{}': {}", path.string(), ec.message()));
  }
}

void write_json_atomically(const fs::path& path, const nlohmann::json& value, int indent) {
  std::string text;
  try {
    text = value.dump(indent);
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("cannot write '{}': {}", path.string(), e.what()));
  }
  text += '\n';
  write_text_atomically(path, text);
}

// ---------------------------------------------------------------------------------------
// CSV

std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 32> buffer{};
  const int n = std::snprintf(buffer.data(), buffer.size(), "%.17g", value);
  return std::string(buffer.data(), static_cast<std::size_t>(n));
}

std::string csv_escape(std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(field);
  std::string out = "\"";
  for (const char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

CsvWriter::CsvWriter(std::vector<std::string> header) : header_(std::move(header)) {
  if (header_.empty()) throw ArgumentError("CsvWriter: the header must name at least one column");
}

void CsvWriter::add_row(std::vector<Cell> row) {
  if (row.size() != header_.size()) {
    throw ArgumentError(fmt::format("CsvWriter: row {} has {} cells but the header has {} columns", rows_.size(),
                                    row.size(), header_.size()));
  }
  rows_.push_back(std::move(row));
}

void CsvWriter::add_row(std::span<const double> row) { add_row(std::vector<Cell>(row.begin(), row.end())); }

std::string CsvWriter::to_string() const {
  std::string out;
  for (std::size_t j = 0; j < header_.size(); ++j) {
    if (j > 0) out += ',';
    out += csv_escape(header_[j]);
  }
  out += '\n';
  for (const auto& row : rows_) {
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (j > 0) out += ',';
      const Cell& cell = row[j];
      if (const auto* d = std::get_if<double>(&cell)) {
        out += format_double(*d);
      } else if (const auto* i = std::get_if<std::int64_t>(&cell)) {
        out += std::to_string(*i);
      } else {
        out += csv_escape(std::get<std::string>(cell));
      }
    }
    out += '\n';
  }
  return out;
}

void CsvWriter::write(const fs::path& path) const { write_text_atomically(path, to_string()); }

}  // namespace brace::io
