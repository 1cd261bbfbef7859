#include "brace/io/nastran/lexer.hpp"
#include "brace/core/text.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <utility>

namespace brace::io::nastran {

namespace fs = std::filesystem;

SourceLocation locate(const std::vector<std::string>& files, CardSource source, std::string path) {
  SourceLocation where;
  if (source.file < files.size()) where.file = files[source.file];
  where.line = source.line;
  where.path = std::move(path);
  return where;
}

namespace {

constexpr std::size_t kCardColumns = 80;  // a card image; columns past 80 are ignored

struct Line {
  std::string_view text;  // without the line terminator
  std::uint32_t file = 0;
  int line = 0;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}


bool starts_with_ci(std::string_view s, std::string_view prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(s[i])) != prefix[i]) return false;
  }
  return true;
}

// The text before a `$` comment.
std::string_view strip_comment(std::string_view s) {
  const auto dollar = s.find('$');
  return dollar == std::string_view::npos ? s : s.substr(0, dollar);
}

bool is_cend(std::string_view raw) { return to_upper(trim(strip_comment(raw))) == "CEND"; }

// "BEGIN BULK", "BEGIN  BULK", "begin bulk": the words BEGIN and BULK.
bool is_begin(std::string_view raw, std::string* what) {
  std::string_view s = trim(strip_comment(raw));
  if (!starts_with_ci(s, "BEGIN")) return false;
  std::string_view rest = s.substr(5);
  if (!rest.empty() && !is_space(rest.front())) return false;
  rest = trim(rest);
  if (what != nullptr) *what = to_upper(rest);
  return true;
}

bool is_enddata(std::string_view raw) {
  std::string_view s = trim(strip_comment(raw));
  if (!starts_with_ci(s, "ENDDATA")) return false;
  return s.size() == 7 || is_space(s[7]);
}

// Expands tabs to 8-column stops.
std::string expand_tabs(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 32);
  for (char c : s) {
    if (c == '\t') {
      out.append(8 - out.size() % 8, ' ');
    } else {
      out.push_back(c);
    }
  }
  return out;
}

class Lexer {
 public:
  explicit Lexer(const LexOptions& options) : options_(options) {}

  void error(CardSource where, std::string rule) {
    if (errors_.size() < options_.max_errors) {
      errors_.emplace_back(locate(deck_.files, where), rule);
    } else if (errors_.size() == options_.max_errors) {
      errors_.emplace_back(locate(deck_.files, where),
                           "too many errors: stopped after " + std::to_string(options_.max_errors));
    }
  }

  std::uint32_t add_file(std::string name) {
    deck_.files.push_back(std::move(name));
    return static_cast<std::uint32_t>(deck_.files.size() - 1);
  }

  // Splits `content` into lines and expands its INCLUDE statements recursively.
  void load(std::uint32_t file, std::string content, const fs::path& directory, int depth,
            std::vector<fs::path>& stack) {
    buffers_.push_back(std::make_unique<std::string>(std::move(content)));
    const std::string_view text(*buffers_.back());
    std::vector<Line> own;
    std::size_t pos = 0;
    int number = 0;
    while (pos < text.size()) {
      std::size_t end = text.find_first_of("\r\n", pos);
      if (end == std::string_view::npos) end = text.size();
      own.push_back({text.substr(pos, end - pos), file, ++number});
      if (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') ++end;
      pos = end + 1;
    }
    for (std::size_t i = 0; i < own.size(); ++i) {
      const std::string_view s = own[i].text;
      if (!starts_with_ci(s, "INCLUDE") || (s.size() > 7 && !is_space(s[7]) && s[7] != '\'' && s[7] != '"')) {
        lines_.push_back(own[i]);
        continue;
      }
      const CardSource where{file, own[i].line};
      std::string name;
      if (!include_name(own, i, name)) continue;
      if (!options_.follow_includes) {
        error(where, "INCLUDE '" + name + "' is not allowed (includes are switched off for this input)");
        continue;
      }
      include(where, name, directory, depth, stack);
    }
  }

  // Reads the file name of the INCLUDE statement at own[i] (advancing i over the lines a
  // quoted name spans). Returns false (with an error) when there is none.
  bool include_name(const std::vector<Line>& own, std::size_t& i, std::string& name) {
    const CardSource where{own[i].file, own[i].line};
    std::string_view rest = trim(own[i].text.substr(7));
    if (rest.empty() || (rest.front() != '\'' && rest.front() != '"')) {
      rest = trim(strip_comment(rest));
      const auto space = std::find_if(rest.begin(), rest.end(), is_space);
      name = std::string(rest.begin(), space);
      if (name.empty()) {
        error(where, "INCLUDE without a file name");
        return false;
      }
      return true;
    }
    const char quote = rest.front();
    std::string collected(rest.substr(1));
    std::size_t j = i;
    while (collected.find(quote) == std::string::npos) {
      if (j + 1 >= own.size()) {
        error(where, "INCLUDE file name has no closing quote " + std::string(1, quote));
        i = j;
        return false;
      }
      ++j;
      collected += std::string(trim(own[j].text));
    }
    i = j;
    name = collected.substr(0, collected.find(quote));
    if (name.empty()) {
      error(where, "INCLUDE with an empty file name");
      return false;
    }
    return true;
  }

  void include(CardSource where, const std::string& name, const fs::path& directory, int depth,
               std::vector<fs::path>& stack) {
    fs::path path(name);
    if (path.is_relative()) path = directory / path;
    if (depth + 1 > options_.max_include_depth) {
      error(where,
            "INCLUDE '" + name + "' nested deeper than " + std::to_string(options_.max_include_depth) + " levels");
      return;
    }
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    if (ec) canonical = path;
    if (std::find(stack.begin(), stack.end(), canonical) != stack.end()) {
      error(where, "INCLUDE '" + name + "' includes itself (cycle through " + canonical.string() + ")");
      return;
    }
    std::string content;
    if (!read_file(path, content)) {
      error(where, "cannot open INCLUDE file '" + name + "' (looked for " + path.string() + ")");
      return;
    }
    const std::uint32_t file = add_file(path.string());
    stack.push_back(canonical);
    load(file, std::move(content), path.parent_path(), depth + 1, stack);
    stack.pop_back();
  }

  static bool read_file(const fs::path& path, std::string& content) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) return false;
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    content = std::move(ss).str();
    return true;
  }

  // Section split and bulk data assembly over the expanded lines.
  void split() {
    std::size_t cend = lines_.size(), begin = lines_.size();
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      std::string what;
      if (begin == lines_.size() && is_begin(lines_[i].text, &what)) {
        begin = i;
        if (what != "BULK")
          error({lines_[i].file, lines_[i].line}, "BEGIN " + what + " is not supported (only BEGIN BULK)");
        break;
      }
      if (cend == lines_.size() && is_cend(lines_[i].text)) cend = i;
    }
    if (cend < lines_.size() && begin == lines_.size()) {
      error({lines_[cend].file, lines_[cend].line}, "case control after CEND is not followed by BEGIN BULK");
      return;
    }
    std::size_t bulk_start = 0;
    if (begin < lines_.size()) {
      bulk_start = begin + 1;
      if (cend < begin) {
        deck_.has_executive = true;
        control(0, cend, deck_.executive);
        control(cend + 1, begin, deck_.case_control);
      } else {
        for (std::size_t i = 0; i < begin; ++i) {
          if (!trim(strip_comment(lines_[i].text)).empty()) {
            error({lines_[i].file, lines_[i].line},
                  "statements before BEGIN BULK but no CEND ending executive control");
            break;
          }
        }
      }
    }
    bulk(bulk_start);
  }

  void control(std::size_t from, std::size_t to, std::vector<ControlLine>& out) {
    bool joining = false;
    for (std::size_t i = from; i < to; ++i) {
      std::string_view s = trim(strip_comment(lines_[i].text));
      if (s.empty()) continue;
      if (joining) {
        out.back().text += " ";
        out.back().text += std::string(s);
      } else {
        out.push_back({std::string(s), {lines_[i].file, lines_[i].line}});
      }
      joining = !out.back().text.empty() && out.back().text.back() == ',';
    }
  }

  struct Assembly {
    std::size_t logical = 0;  // fields appended so far, blanks included
    std::string marker;       // field 10 of the last line, columns 2-8
  };

  void bulk(std::size_t from) {
    std::string expanded;
    for (std::size_t i = from; i < lines_.size(); ++i) {
      const Line& line = lines_[i];
      std::string_view s = strip_comment(line.text);
      if (trim(s).empty()) continue;
      if (is_enddata(s)) {
        deck_.has_enddata = true;
        std::size_t ignored = 0;
        for (std::size_t j = i + 1; j < lines_.size(); ++j)
          ignored += trim(strip_comment(lines_[j].text)).empty() ? 0 : 1;
        if (ignored > 0) {
          deck_.notes.push_back({{line.file, line.line}, std::to_string(ignored) + " line(s) after ENDDATA ignored"});
        }
        break;
      }
      if (is_begin(s, nullptr)) {
        error({line.file, line.line}, "a second BEGIN inside the bulk data");
        continue;
      }
      const bool free = s.find(',') != std::string_view::npos && !deqatn(s);
      if (free) {
        free_line(s, line);
      } else {
        if (s.find('\t') != std::string_view::npos) {
          expanded = expand_tabs(s);
          s = expanded;
        }
        fixed_line(s.substr(0, std::min(s.size(), kCardColumns)), line);
      }
    }
    for (RawCard& card : deck_.cards) {
      while (!card.fields.empty() && card.fields.back().text.empty()) card.fields.pop_back();
    }
  }

  // DEQATN equations contain commas: a DEQATN line (or a continuation of one) is fixed field.
  bool deqatn(std::string_view s) const {
    const std::string_view head = trim(s.substr(0, std::min<std::size_t>(8, s.size())));
    if (starts_with_ci(head, "DEQATN")) return true;
    const bool continuation = head.empty() || head.front() == '+' || head.front() == '*';
    return continuation && !deck_.cards.empty() && deck_.cards.back().name == "DEQATN" &&
           s.substr(0, std::min<std::size_t>(8, s.size())).find(',') == std::string_view::npos;
  }

  static std::string field_text(std::string_view raw) {
    raw = trim(raw);
    std::string out(raw);
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
  }

  // A fixed-field value: blanks inside a number are dropped, as COSMIC NASTRAN reads card
  // images ("1.6  E7" = 1.6E7); character values keep theirs.
  static std::string fixed_text(std::string_view raw) {
    std::string out = field_text(raw);
    if (!out.empty() && !std::isalpha(static_cast<unsigned char>(out[0])) && out.find(' ') != std::string::npos) {
      out.erase(std::remove(out.begin(), out.end(), ' '), out.end());
    }
    return out;
  }

  // The continuation id of a field: its columns 2-8 (the first character, usually + or *,
  // is not compared).
  static std::string marker_of(std::string_view field) {
    if (field.empty()) return {};
    return field_text(field.substr(1));
  }

  void fixed_line(std::string_view s, const Line& line) {
    const std::string head = field_text(s.substr(0, std::min<std::size_t>(8, s.size())));
    const bool large = (!head.empty() && (head.back() == '*' || head.front() == '*'));
    std::vector<RawField> fields;
    const std::size_t width = large ? 16 : 8;
    const std::size_t count = large ? 4 : 8;
    fields.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t col = 8 + k * width;
      std::string text = col < s.size() ? fixed_text(s.substr(col, width)) : std::string();
      fields.push_back({std::move(text), line.line, static_cast<std::uint8_t>(k + 2)});
    }
    const std::string_view field1 = s.substr(0, std::min<std::size_t>(8, s.size()));
    const std::string wanted = !field1.empty() && (field1[0] == '+' || field1[0] == '*') ? marker_of(field1)
                               : head.empty()                                            ? std::string()
                                                                                         : marker_of(head);
    const std::string field10 = s.size() > 72 ? marker_of(s.substr(72)) : std::string();
    add_line(head, wanted, std::move(fields), field10, large ? FieldFormat::kLarge : FieldFormat::kSmall, line);
  }

  void free_line(std::string_view s, const Line& line) {
    std::vector<std::string_view> tokens;
    std::size_t pos = 0;
    while (true) {
      const std::size_t comma = s.find(',', pos);
      tokens.push_back(s.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
      if (comma == std::string_view::npos) break;
      pos = comma + 1;
    }
    const std::string head = field_text(tokens[0]);
    const bool large = (!head.empty() && (head.back() == '*' || head.front() == '*'));
    const std::size_t count = large ? 4 : 8;
    if (tokens.size() > count + 2) {
      error({line.file, line.line}, "free-field line has " + std::to_string(tokens.size()) + " fields; at most " +
                                        std::to_string(count + 2) + " (name, " + std::to_string(count) +
                                        " data fields, continuation) fit on one line");
      tokens.resize(count + 2);
    }
    std::vector<RawField> fields;
    fields.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
      std::string text = k + 1 < tokens.size() ? field_text(tokens[k + 1]) : std::string();
      fields.push_back({std::move(text), line.line, static_cast<std::uint8_t>(k + 2)});
    }
    const std::string marker = tokens.size() > count + 1 ? marker_of(trim(tokens[count + 1])) : std::string();
    add_line(head, head.empty() ? std::string() : marker_of(head), std::move(fields), marker, FieldFormat::kFree, line);
  }

  // head: field 1 (trimmed, upper case); wanted: its continuation id when it continues a
  // card; marker: the continuation id in field 10 of this line.
  void add_line(const std::string& head, const std::string& wanted, std::vector<RawField> fields, std::string marker,
                FieldFormat format, const Line& line) {
    const CardSource where{line.file, line.line};
    const bool large = format == FieldFormat::kLarge || (!head.empty() && (head.back() == '*' || head.front() == '*'));
    std::size_t target = 0;
    if (head.empty() || head.front() == '+' || head.front() == '*') {
      if (deck_.cards.empty()) {
        error(where, "continuation line before any card");
        return;
      }
      target = deck_.cards.size() - 1;
      if (!wanted.empty() && assembly_[target].marker != wanted) {
        const auto it = open_.find(wanted);
        if (it == open_.end()) {
          error(where, "continuation '" + head + "' matches no earlier card (no field 10 reads '+" + wanted +
                           "'; the previous card " + deck_.cards[target].name + " ends with '" +
                           (assembly_[target].marker.empty() ? std::string() : "+" + assembly_[target].marker) + "')");
          return;
        }
        target = it->second;
      }
      if (deck_.cards[target].source.file != line.file) {
        error(where, "continuation of " + deck_.cards[target].name + " in another file than the card");
        return;
      }
      close_marker(target);
    } else {
      if (!std::isalpha(static_cast<unsigned char>(head.front()))) {
        error(where,
              "'" + head + "' is not a card name (names start with a letter; a continuation starts with + or *)");
        return;
      }
      RawCard card;
      card.name = large && head.back() == '*' ? head.substr(0, head.size() - 1) : head;
      card.source = where;
      card.format =
          format == FieldFormat::kFree ? FieldFormat::kFree : (large ? FieldFormat::kLarge : FieldFormat::kSmall);
      for (char c : card.name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) {
          error(where, "'" + head + "' is not a card name (letters and digits only)");
          return;
        }
      }
      deck_.cards.push_back(std::move(card));
      assembly_.emplace_back();
      target = deck_.cards.size() - 1;
    }
    RawCard& card = deck_.cards[target];
    Assembly& as = assembly_[target];
    // A small (or free small) line starts a new logical line of 8 fields; a large line
    // starts a half line of 4.
    const std::size_t align = large ? 4 : 8;
    if (as.logical % align != 0) {
      const std::size_t pad = align - as.logical % align;
      for (std::size_t k = 0; k < pad; ++k) card.fields.push_back({std::string(), line.line, 0});
      as.logical += pad;
    }
    for (RawField& f : fields) card.fields.push_back(std::move(f));
    as.logical += fields.size();
    as.marker = std::move(marker);
    if (!as.marker.empty()) open_[as.marker] = target;
  }

  void close_marker(std::size_t target) {
    const std::string& m = assembly_[target].marker;
    if (m.empty()) return;
    const auto it = open_.find(m);
    if (it != open_.end() && it->second == target) open_.erase(it);
  }

  LexedDeck finish() {
    if (!errors_.empty()) throw InputErrors(std::move(errors_));
    return std::move(deck_);
  }

  std::vector<Line>& lines() { return lines_; }

 private:
  LexOptions options_;
  LexedDeck deck_;
  std::vector<InputError> errors_;
  std::vector<std::unique_ptr<std::string>> buffers_;
  std::vector<Line> lines_;
  std::vector<Assembly> assembly_;
  std::unordered_map<std::string, std::size_t> open_;
};

}  // namespace

LexedDeck lex_deck_string(std::string_view text, const LexOptions& options, const std::string& name,
                          const fs::path& base_directory) {
  Lexer lexer(options);
  const std::uint32_t file = lexer.add_file(name);
  std::vector<fs::path> stack;
  lexer.load(file, std::string(text), base_directory, 0, stack);
  lexer.split();
  return lexer.finish();
}

LexedDeck lex_deck_file(const fs::path& path, const LexOptions& options) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(path, ec)) {
    throw InputErrors({InputError(SourceLocation{path.string(), 0, 0, ""}, "cannot open the NASTRAN deck")});
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  Lexer lexer(options);
  const std::uint32_t file = lexer.add_file(path.string());
  std::vector<fs::path> stack;
  std::error_code ec2;
  fs::path canonical = fs::weakly_canonical(path, ec2);
  stack.push_back(ec2 ? path : canonical);
  lexer.load(file, std::move(ss).str(), path.parent_path(), 0, stack);
  lexer.split();
  return lexer.finish();
}

}  // namespace brace::io::nastran
