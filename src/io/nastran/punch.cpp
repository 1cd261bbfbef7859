#include "brace/io/nastran/punch.hpp"

#include <ostream>

#include <cstdio>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "brace/io/nastran/value.hpp"
#include "brace/core/text.hpp"

namespace brace::io::nastran {

double PunchVector::frequency_hz() const noexcept {
  return std::sqrt(std::max(eigenvalue, 0.0)) / (2.0 * std::numbers::pi);
}

namespace {

constexpr std::size_t kDataColumns = 72;  // columns 73-80 hold the line counter

// Value fields of a point record: 0-based start column and width (E18.6 in 19-36, 37-54, 55-72).
constexpr std::array<std::size_t, 3> kValueColumn = {18, 36, 54};
constexpr std::size_t kValueWidth = 18;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}


std::string_view columns(std::string_view line, std::size_t begin, std::size_t width) {
  if (begin >= line.size()) return {};
  return line.substr(begin, width);
}

void add_distinct(std::vector<std::string>& list, const std::string& text) {
  if (std::find(list.begin(), list.end(), text) == list.end()) list.push_back(text);
}

enum class BlockKind { kNone, kEigenvector, kDisplacement, kOther };

class PunchParser {
 public:
  explicit PunchParser(std::string name) { out_.file = std::move(name); }

  PunchFile parse(std::string_view text) {
    std::size_t pos = 0;
    int number = 0;
    while (pos <= text.size()) {
      const std::size_t end = text.find('\n', pos);
      std::string_view line = text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++number;
      if (!(end == std::string_view::npos && line.empty()))
        this->line(line.substr(0, std::min(line.size(), kDataColumns)), number);
      if (end == std::string_view::npos) break;
      pos = end + 1;
    }
    finish_point();
    finish_skip();
    if (!errors_.empty()) throw InputErrors(std::move(errors_));
    return std::move(out_);
  }

 private:
  // A point record waiting for its -CONT- line.
  struct Pending {
    GridId id;
    char type = 'G';
    int line = 0;
    std::array<double, 6> values{};
  };

  void error(int line, int column, const std::string& path, const std::string& rule) {
    if (errors_.size() >= kMaxErrors) return;
    errors_.emplace_back(SourceLocation{out_.file, line, column, path}, rule);
  }

  void line(std::string_view s, int number) {
    if (trim(s).empty()) return;
    if (s.front() == '$') {
      finish_point();
      header(s, number);
      return;
    }
    switch (kind_) {
      case BlockKind::kNone:
        skip(number, "line outside a result block (before any $TITLE): not read");
        return;
      case BlockKind::kOther:
        skip(number, "block " + block_name_ + " is not an eigenvector or displacement result: not read");
        return;
      case BlockKind::kEigenvector:
      case BlockKind::kDisplacement:
        if (refused_) return;  // the block's header was already reported
        record(s, number);
        return;
    }
  }

  // --- header lines ---------------------------------------------------------------------

  static std::string after_equals(std::string_view s) {
    const std::size_t eq = s.find('=');
    return eq == std::string_view::npos ? std::string() : std::string(trim(s.substr(eq + 1)));
  }

  void header(std::string_view s, int number) {
    const std::string head = to_upper(trim(s.substr(1)));
    auto starts = [&](std::string_view key) { return head.rfind(key, 0) == 0; };
    if (starts("TITLE")) {
      finish_skip();
      kind_ = BlockKind::kNone;
      refused_ = false;
      current_ = -1;
      subcase_ = 0;
      title_ = after_equals(s);
      subtitle_.clear();
      label_.clear();
      after_title_ = true;
      add_distinct(out_.titles, title_);
    } else if (starts("SUBTITLE")) {
      subtitle_ = after_equals(s);
      add_distinct(out_.subtitles, subtitle_);
    } else if (starts("LABEL")) {
      label_ = after_equals(s);
      add_distinct(out_.labels, label_);
    } else if (starts("EIGENVECTOR")) {
      start_block(BlockKind::kEigenvector, "$EIGENVECTOR");
    } else if (starts("DISPLACEMENT")) {
      start_block(BlockKind::kDisplacement, "$DISPLACEMENTS");
    } else if (head == "REAL OUTPUT") {
      // the only supported output form
    } else if (starts("REAL-IMAGINARY OUTPUT") || starts("MAGNITUDE-PHASE OUTPUT")) {
      if (readable()) {
        error(number, 1, block_name_,
              "complex output ('$" + head +
                  "') is not supported: only $REAL OUTPUT eigenvectors and displacements "
                  "are read (request real modes, e.g. SOL 103)");
        refused_ = true;
      }
    } else if (starts("SUBCASE ID")) {
      const std::string value = after_equals(s);
      const auto id = parse_integer(value);
      if (!id) {
        error(number, 1, "$SUBCASE ID", "expected an integer subcase id, got '" + value + "'");
      } else {
        subcase_ = *id;
      }
    } else if (starts("EIGENVALUE")) {
      eigenvalue(s, number);
    } else if (starts("POINT ID")) {
      if (readable()) {
        error(number, 1, block_name_, "SORT2 output ('$POINT ID =') is not supported: punch the vectors in SORT1");
        refused_ = true;
      }
    } else if (starts("TIME") || starts("FREQUENCY")) {
      if (readable()) {
        error(number, 1, block_name_,
              "transient or frequency-response output ('$" + std::string(trim(head.substr(0, head.find('=')))) +
                  "') is not supported: only real modes and static displacements are read");
        refused_ = true;
      }
    } else if (kind_ == BlockKind::kNone && after_title_ && head.find('=') == std::string::npos &&
               starts_result_name(head)) {
      start_block(BlockKind::kOther, "$" + std::string(trim(head)));
    }
    // Anything else ($ELEMENT TYPE, comment lines) carries nothing that is read.
  }

  // A header of the form "$NAME" right after the labels names the result of the block.
  static bool starts_result_name(const std::string& head) {
    return !head.empty() && std::isalpha(static_cast<unsigned char>(head.front()));
  }

  bool readable() const { return (kind_ == BlockKind::kEigenvector || kind_ == BlockKind::kDisplacement) && !refused_; }

  void start_block(BlockKind kind, std::string name) {
    finish_skip();
    kind_ = kind;
    block_name_ = std::move(name);
    refused_ = false;
    current_ = -1;
  }

  void eigenvalue(std::string_view s, int number) {
    if (kind_ != BlockKind::kEigenvector) {
      if (readable()) error(number, 1, block_name_, "$EIGENVALUE in a " + block_name_ + " block");
      return;
    }
    if (refused_) return;
    const std::string text = to_upper(s);
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos) {
      error(number, 1, "$EIGENVALUE", "expected '$EIGENVALUE = lambda  MODE = n'");
      refused_ = true;
      return;
    }
    const std::size_t mode_at = text.find("MODE");
    const std::string value(trim(
        std::string_view(text).substr(eq + 1, mode_at == std::string::npos ? std::string::npos : mode_at - eq - 1)));
    if (!value.empty() && value.front() == '(') {
      error(number, 1, "$EIGENVALUE",
            "complex eigenvalue '" + value + "' (complex modes) is not supported: only real eigenvectors are read");
      refused_ = true;
      return;
    }
    const auto lambda = parse_real(value);
    std::optional<int> mode;
    if (mode_at != std::string::npos) {
      const std::size_t eq2 = text.find('=', mode_at);
      if (eq2 != std::string::npos) mode = parse_integer(trim(std::string_view(text).substr(eq2 + 1)));
    }
    if (!lambda) error(number, 15, "$EIGENVALUE", "expected a real eigenvalue, got '" + value + "'");
    if (!mode || *mode <= 0) error(number, 1, "$EIGENVALUE", "expected 'MODE = n' with a positive integer n");
    if (!lambda || !mode || *mode <= 0) {
      refused_ = true;
      return;
    }
    PunchVector v;
    v.kind = PunchResultKind::kEigenvector;
    v.subcase = subcase_;
    v.mode = *mode;
    v.eigenvalue = *lambda;
    v.title = title_;
    v.subtitle = subtitle_;
    v.label = label_;
    v.source = CardSource{0, number};
    out_.vectors.push_back(std::move(v));
    current_ = static_cast<int>(out_.vectors.size()) - 1;
  }

  // --- point records --------------------------------------------------------------------

  std::string mode_text() const {
    if (current_ < 0) return "";
    const PunchVector& v = out_.vectors[static_cast<std::size_t>(current_)];
    return v.kind == PunchResultKind::kEigenvector ? "mode " + std::to_string(v.mode) : "the displacement vector";
  }

  // Reads the value of field k (0..2) of a record; nullopt (and an error) when not a number.
  std::optional<double> value(std::string_view s, std::size_t k, int number, const std::string& what, bool required) {
    const std::string text = to_upper(trim(columns(s, kValueColumn[k], kValueWidth)));
    if (text.empty()) {
      if (required) {
        error(number, static_cast<int>(kValueColumn[k]) + 1, what,
              "blank value (columns " + std::to_string(kValueColumn[k] + 1) + "-" +
                  std::to_string(kValueColumn[k] + kValueWidth) + ")");
      }
      return required ? std::nullopt : std::optional<double>(0.0);
    }
    const auto v = parse_real(text);
    if (!v || !std::isfinite(*v)) {
      error(number, static_cast<int>(kValueColumn[k]) + 1, what,
            "'" + text + "' is not a number (columns " + std::to_string(kValueColumn[k] + 1) + "-" +
                std::to_string(kValueColumn[k] + kValueWidth) + " hold one E18.6 value)");
      return std::nullopt;
    }
    return v;
  }

  void record(std::string_view s, int number) {
    static constexpr std::array<const char*, 6> kComponent = {"T1", "T2", "T3", "R1", "R2", "R3"};
    if (to_upper(trim(columns(s, 0, 6))) == "-CONT-") {
      if (!pending_) {
        if (!broken_record_) {
          error(number, 1, "-CONT-", "-CONT- line without its grid record (a 'id  G  T1 T2 T3' line must precede it)");
        }
        broken_record_ = false;
        return;
      }
      const Pending p = *pending_;
      pending_.reset();
      const std::string who = std::string(p.type == 'S' ? "scalar point " : "grid ") + std::to_string(p.id.value);
      std::array<double, 6> values = p.values;
      bool ok = true;
      for (std::size_t k = 0; k < 3; ++k) {
        const auto v = value(s, k, number, who + " " + kComponent[k + 3], p.type == 'G');
        if (!v) {
          ok = false;
        } else if (p.type == 'S' && *v != 0.0) {
          error(number, static_cast<int>(kValueColumn[k]) + 1, who,
                "a scalar point record holds one value; a non-zero -CONT- value is not read (packed scalar points "
                "are not supported)");
        } else {
          values[k + 3] = *v;
        }
      }
      if (ok && p.type == 'G') store(p.id, p.type, p.line, values);
      return;
    }
    finish_point();
    broken_record_ = false;
    // "      101       G      ..." : id in columns 1-10, type in 11-18.
    const std::string id_text(trim(columns(s, 0, 10)));
    const std::string type(to_upper(trim(columns(s, 10, 8))));
    const auto id = parse_integer(id_text);
    if (!id || type.empty()) {
      error(number, 1, block_name_,
            "not a point record: expected the point id in columns 1-10, its type (G or S) in columns 11-18 and "
            "values in columns 19-72, or a -CONT- line, got '" +
                std::string(trim(s)) + "'");
      broken_record_ = true;
      return;
    }
    if (*id <= 0) {
      error(number, 1, "point " + id_text, "point ids are positive integers");
      broken_record_ = true;
      return;
    }
    if (type != "G" && type != "S") {
      error(number, 11, "point " + id_text,
            "point type '" + type + "' is not supported (G = grid point, S = scalar point)");
      broken_record_ = true;
      return;
    }
    if (current_ < 0) {
      if (kind_ == BlockKind::kEigenvector) {
        error(number, 1, "point " + id_text, "point record before the $EIGENVALUE line of its mode");
        broken_record_ = true;
        return;
      }
      PunchVector v;
      v.kind = PunchResultKind::kDisplacement;
      v.subcase = subcase_;
      v.title = title_;
      v.subtitle = subtitle_;
      v.label = label_;
      v.source = CardSource{0, number};
      out_.vectors.push_back(std::move(v));
      current_ = static_cast<int>(out_.vectors.size()) - 1;
    }
    Pending p;
    p.id = GridId{*id};
    p.type = type[0];
    p.line = number;
    const std::string who = std::string(p.type == 'S' ? "scalar point " : "grid ") + id_text;
    bool ok = true;
    for (std::size_t k = 0; k < 3; ++k) {
      const bool required = p.type == 'G' || k == 0;
      const auto v = value(s, k, number, who + " " + (p.type == 'S' && k == 0 ? "value" : kComponent[k]), required);
      if (!v) {
        ok = false;
      } else if (p.type == 'S' && k > 0 && *v != 0.0) {
        error(number, static_cast<int>(kValueColumn[k]) + 1, who,
              "a scalar point record holds one value in columns 19-36; a non-zero value in columns " +
                  std::to_string(kValueColumn[k] + 1) + "-" + std::to_string(kValueColumn[k] + kValueWidth) +
                  " is not read (packed scalar points are not supported)");
        ok = false;
      } else {
        p.values[k] = *v;
      }
    }
    if (!ok) {
      broken_record_ = true;  // its -CONT- line is then skipped silently
      return;
    }
    // A scalar point is complete now; it stays pending so that a -CONT- line of zeros after
    // it (the six-component layout) is consumed.
    if (p.type == 'S') store(p.id, p.type, p.line, p.values);
    pending_ = p;
  }

  void store(GridId id, char type, int line, const std::array<double, 6>& values) {
    if (current_ < 0) return;
    PunchVector& v = out_.vectors[static_cast<std::size_t>(current_)];
    const bool twice = type == 'G' ? !v.grids.emplace(id, values).second : !v.scalars.emplace(id, values[0]).second;
    if (twice) {
      error(line, 1, std::string(type == 'S' ? "scalar point " : "grid ") + std::to_string(id.value),
            "appears twice in " + mode_text() + " (each point is punched once per vector)");
    }
  }

  // A grid record whose -CONT- line never came.
  void finish_point() {
    if (!pending_) return;
    if (pending_->type == 'G') {
      error(pending_->line, 1, "grid " + std::to_string(pending_->id.value),
            "grid record without its -CONT- line (R1 R2 R3 must follow on the next line)");
    }
    pending_.reset();
  }

  void skip(int number, const std::string& why) {
    if (skip_line_ == 0) {
      skip_line_ = number;
      skip_text_ = why;
    }
    ++skip_count_;
  }

  void finish_skip() {
    if (skip_line_ == 0) return;
    out_.skipped.push_back(Note{CardSource{0, skip_line_}, skip_text_ + " (" + std::to_string(skip_count_) +
                                                               (skip_count_ == 1 ? " line)" : " lines)")});
    skip_line_ = 0;
    skip_count_ = 0;
  }

  static constexpr std::size_t kMaxErrors = 200;
  PunchFile out_;
  std::vector<InputError> errors_;
  BlockKind kind_ = BlockKind::kNone;
  std::string block_name_;
  bool refused_ = false;
  int current_ = -1;
  int subcase_ = 0;
  std::string title_, subtitle_, label_;
  std::optional<Pending> pending_;
  bool broken_record_ = false;  // the last point record was refused: skip its -CONT- quietly
  bool after_title_ = false;    // inside the header lines that follow $TITLE
  int skip_line_ = 0;
  int skip_count_ = 0;
  std::string skip_text_;
};

}  // namespace

PunchFile read_punch_string(std::string_view text, const std::string& name) { return PunchParser(name).parse(text); }

PunchFile read_punch_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputErrors({InputError(SourceLocation{path.string(), 0, 0, ""}, "cannot open the punch file")});
  std::ostringstream s;
  s << in.rdbuf();
  return read_punch_string(s.str(), path.string());
}

Eigen::MatrixXd punch_shapes(const PunchFile& punch, const std::vector<GridId>& grid_order, int subcase) {
  std::set<GridId> seen;
  for (const GridId& g : grid_order) {
    if (!seen.insert(g).second) {
      throw ArgumentError("punch_shapes: grid " + std::to_string(g.value) +
                          " appears twice in grid_order (each grid owns one block of 6 rows)");
    }
  }
  std::vector<const PunchVector*> selected;
  std::set<int> subcases;
  for (const PunchVector& v : punch.vectors) {
    subcases.insert(v.subcase);
    if (v.subcase == subcase) selected.push_back(&v);
  }
  if (selected.empty()) {
    std::string list;
    for (int s : subcases) list += (list.empty() ? "" : ", ") + std::to_string(s);
    throw ArgumentError("punch_shapes: " + punch.file + " has no vector of subcase " + std::to_string(subcase) +
                        (list.empty() ? " (it has no vectors)" : " (its subcases: " + list + ")"));
  }
  Eigen::MatrixXd shapes = Eigen::MatrixXd::Zero(6 * static_cast<Eigen::Index>(grid_order.size()),
                                                 static_cast<Eigen::Index>(selected.size()));
  std::vector<InputError> errors;
  for (std::size_t j = 0; j < selected.size(); ++j) {
    const PunchVector& v = *selected[j];
    const std::string which =
        v.kind == PunchResultKind::kEigenvector ? "mode " + std::to_string(v.mode) : "the displacement vector";
    for (std::size_t i = 0; i < grid_order.size(); ++i) {
      const auto it = v.grids.find(grid_order[i]);
      if (it == v.grids.end()) {
        if (errors.size() < 200) {
          const bool scalar = v.scalars.count(grid_order[i]) > 0;
          errors.emplace_back(
              SourceLocation{punch.file, v.source.line, 0, "subcase " + std::to_string(v.subcase) + " " + which},
              "grid " + std::to_string(grid_order[i].value) + " of the structure model is missing from " + which +
                  (scalar ? " (the punch has it as a scalar point)" : ""));
        }
        continue;
      }
      for (int c = 0; c < 6; ++c) {
        shapes(6 * static_cast<Eigen::Index>(i) + c, static_cast<Eigen::Index>(j)) =
            it->second[static_cast<std::size_t>(c)];
      }
    }
  }
  if (!errors.empty()) throw InputErrors(std::move(errors));
  return shapes;
}

void write_punch_eigenvectors(std::ostream& out, const std::vector<PunchVector>& vectors, const std::string& title) {
  int counter = 0;
  auto record = [&](const std::string& text) {
    std::string line = text.substr(0, 72);
    line.resize(72, ' ');
    char tail[16];
    std::snprintf(tail, sizeof tail, "%8d", ++counter);
    out << line << tail << '\n';
  };
  auto value = [](double v) {
    if (!std::isfinite(v)) throw ArgumentError("write_punch_eigenvectors: a non-finite value");
    char b[32];
    std::snprintf(b, sizeof b, "%18.6E", v);
    return std::string(b);
  };
  int last_subcase = -1;
  for (const PunchVector& v : vectors) {
    if (v.subcase != last_subcase) {
      record("$TITLE   = " + title);
      record("$EIGENVECTOR");
      record("$REAL OUTPUT");
      char b[64];
      std::snprintf(b, sizeof b, "$SUBCASE ID = %11d", v.subcase);
      record(b);
      last_subcase = v.subcase;
    }
    {
      char b[80];
      std::snprintf(b, sizeof b, "$EIGENVALUE = %14.7E  MODE = %5d", v.eigenvalue, v.mode);
      record(b);
    }
    for (const auto& [g, d] : v.grids) {
      char id[16];
      std::snprintf(id, sizeof id, "%10d", g.value);
      record(std::string(id) + "       G" + value(d[0]) + value(d[1]) + value(d[2]));
      record("-CONT-            " + value(d[3]) + value(d[4]) + value(d[5]));
    }
    for (const auto& [g, d] : v.scalars) {
      char id[16];
      std::snprintf(id, sizeof id, "%10d", g.value);
      record(std::string(id) + "       S" + value(d));
    }
  }
}

}  // namespace brace::io::nastran
