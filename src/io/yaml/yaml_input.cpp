#include "brace/io/yaml/yaml_input.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "io/detail/suggest.hpp"

namespace brace::io {

// ---------------------------------------------------------------------------------------
// ErrorCollector

void ErrorCollector::add(InputError error) { errors_.push_back(std::move(error)); }

void ErrorCollector::add(const InputErrors& errors) {
  errors_.insert(errors_.end(), errors.errors().begin(), errors.errors().end());
}

void ErrorCollector::throw_if_any() const {
  if (!errors_.empty()) throw InputErrors(errors_);
}

// ---------------------------------------------------------------------------------------
// YamlView

namespace {

std::string join_key(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

void set_mark(SourceLocation& where, const YAML::Mark& mark) {
  if (!mark.is_null() && mark.line >= 0) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
}

std::string quoted_excerpt(const std::string& s) {
  constexpr std::size_t kMax = 60;
  if (s.size() <= kMax) return "'" + s + "'";
  return "'" + s.substr(0, kMax) + "...'";
}

template <class T>
constexpr std::string_view type_phrase() {
  if constexpr (std::is_same_v<T, bool>) {
    return "a boolean (true or false)";
  } else if constexpr (std::is_same_v<T, std::size_t>) {
    return "a non-negative integer";
  } else if constexpr (std::is_integral_v<T>) {
    return "an integer";
  } else if constexpr (std::is_same_v<T, double>) {
    return "a number";
  } else {
    return "a string";
  }
}

// Whole-text integer; nullopt if `text` is not one (sign allowed, no decimal point).
std::optional<std::int64_t> parse_integer(std::string_view text, bool& out_of_range) {
  out_of_range = false;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) {
    out_of_range = true;
    return std::nullopt;
  }
  if (ec != std::errc{} || end != last || first == last) return std::nullopt;
  return value;
}

// Whole-text finite double; `end_of_number` tells how far a number could be read.
std::optional<double> parse_double(std::string_view text, std::size_t& end_of_number) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+' && first + 1 != last && first[1] != '-') ++first;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
  end_of_number = ec == std::errc{} ? static_cast<std::size_t>(end - text.data()) : 0;
  if (ec != std::errc{} || end != last || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

YamlView::YamlView(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::make_shared<const YAML::Node>(std::move(node))), file_(std::move(file)), path_(std::move(path)) {}

YamlView YamlView::child(const YAML::Node& node, std::string path) const {
  return YamlView(node, file_, std::move(path));
}

SourceLocation YamlView::location_of(const YAML::Node& node, std::string path) const {
  SourceLocation where;
  where.file = *file_;
  where.path = std::move(path);
  set_mark(where, node.Mark());
  return where;
}

SourceLocation YamlView::location() const { return location_of(*node_, path_); }

InputError YamlView::error(const std::string& rule) const { return InputError(location(), rule); }

bool YamlView::is_null() const { return node_->IsNull(); }
bool YamlView::is_scalar() const { return node_->IsScalar(); }
bool YamlView::is_sequence() const { return node_->IsSequence(); }
bool YamlView::is_map() const { return node_->IsMap(); }

std::string YamlView::describe() const {
  switch (node_->Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Scalar:
      return quoted_excerpt(node_->Scalar());
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

bool YamlView::has(std::string_view key) const {
  if (!node_->IsMap()) return false;
  for (auto it = node_->begin(); it != node_->end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  }
  return false;
}

std::optional<YamlView> YamlView::find(std::string_view key) const {
  if (node_->IsNull()) return std::nullopt;
  if (!node_->IsMap()) {
    throw error(fmt::format("expected a map with key '{}', got {}", key, describe()));
  }
  // A linear scan rather than operator[]: it never inserts and sees every key.
  for (auto it = node_->begin(); it != node_->end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return child(it->second, join_key(path_, key));
  }
  return std::nullopt;
}

YamlView YamlView::at(std::string_view key) const {
  if (auto found = find(key)) return *found;
  SourceLocation where = location();
  where.path = join_key(path_, key);
  throw InputError(std::move(where), fmt::format("missing required key '{}'", key));
}

std::vector<std::string> YamlView::keys() const {
  std::vector<std::string> out;
  if (node_->IsNull()) return out;
  if (!node_->IsMap()) throw error(fmt::format("expected a map, got {}", describe()));
  for (auto it = node_->begin(); it != node_->end(); ++it) {
    if (!it->first.IsScalar()) {
      throw InputError(location_of(it->first, path_), "a key must be a plain string, not a map or sequence");
    }
    out.push_back(it->first.Scalar());
  }
  return out;
}

std::vector<YamlView> YamlView::elements() const {
  std::vector<YamlView> out;
  if (node_->IsNull()) return out;
  if (!node_->IsSequence()) throw error(fmt::format("expected a sequence, got {}", describe()));
  std::size_t i = 0;
  for (auto it = node_->begin(); it != node_->end(); ++it, ++i) {
    out.push_back(child(*it, fmt::format("{}[{}]", path_, i)));
  }
  return out;
}

template <YamlValue T>
T YamlView::as() const {
  if constexpr (detail::IsYamlList<T>::value) {
    using Element = typename T::value_type;
    T out;
    ErrorCollector errors;
    for (const YamlView& e : elements()) {
      if (auto v = errors.attempt([&] { return e.as<Element>(); })) out.push_back(std::move(*v));
    }
    errors.throw_if_any();
    return out;
  } else {
    if (!node_->IsScalar()) {
      throw error(fmt::format("expected {}, got {}", type_phrase<T>(), describe()));
    }
    const std::string& text = node_->Scalar();
    if constexpr (std::is_same_v<T, std::string>) {
      return text;
    } else if constexpr (std::is_same_v<T, bool>) {
      if (text == "true" || text == "True" || text == "TRUE") return true;
      if (text == "false" || text == "False" || text == "FALSE") return false;
      throw error(fmt::format("expected {}, got {}", type_phrase<T>(), describe()));
    } else if constexpr (std::is_integral_v<T>) {
      bool out_of_range = false;
      const auto value = parse_integer(text, out_of_range);
      if (!value) {
        std::size_t end = 0;
        if (!out_of_range && parse_double(text, end)) {
          throw error(fmt::format("expected {}, got the non-integer {}", type_phrase<T>(), describe()));
        }
        throw error(out_of_range ? fmt::format("integer {} is out of range", describe())
                                 : fmt::format("expected {}, got {}", type_phrase<T>(), describe()));
      }
      if constexpr (std::is_same_v<T, std::size_t>) {
        if (*value < 0) throw error(fmt::format("expected {}, got {}", type_phrase<T>(), describe()));
        return static_cast<std::size_t>(*value);
      } else if constexpr (std::is_same_v<T, int>) {
        if (*value < std::numeric_limits<int>::min() || *value > std::numeric_limits<int>::max()) {
          throw error(fmt::format("integer {} is out of range", describe()));
        }
        return static_cast<int>(*value);
      } else {
        return *value;
      }
    } else {
      std::size_t end = 0;
      if (const auto value = parse_double(text, end)) return *value;
      if (end > 0 && end < text.size() && (text[end] == ' ' || text[end] == '\t')) {
        throw error(fmt::format("expected a plain number (this key takes no unit), got {}", describe()));
      }
      throw error(fmt::format("expected {}, got {}", type_phrase<T>(), describe()));
    }
  }
}

template bool YamlView::as<bool>() const;
template int YamlView::as<int>() const;
template std::int64_t YamlView::as<std::int64_t>() const;
template std::size_t YamlView::as<std::size_t>() const;
template double YamlView::as<double>() const;
template std::string YamlView::as<std::string>() const;
template std::vector<bool> YamlView::as<std::vector<bool>>() const;
template std::vector<int> YamlView::as<std::vector<int>>() const;
template std::vector<std::int64_t> YamlView::as<std::vector<std::int64_t>>() const;
template std::vector<std::size_t> YamlView::as<std::vector<std::size_t>>() const;
template std::vector<double> YamlView::as<std::vector<double>>() const;
template std::vector<std::string> YamlView::as<std::vector<std::string>>() const;

double YamlView::as_quantity(Dimension expected) const {
  if (!node_->IsScalar()) {
    throw error(fmt::format("expected a {} [{}] (a number with an optional unit), got {}", dimension_name(expected),
                            si_unit(expected), describe()));
  }
  return parse_quantity(node_->Scalar(), expected, location());
}

double YamlView::quantity(std::string_view key, Dimension expected) const { return at(key).as_quantity(expected); }

double YamlView::optional_quantity(std::string_view key, Dimension expected, double fallback_si) const {
  const auto child_view = find(key);
  return child_view ? child_view->as_quantity(expected) : fallback_si;
}

std::vector<double> YamlView::as_quantities(Dimension expected) const {
  std::vector<double> out;
  ErrorCollector errors;
  for (const YamlView& e : elements()) {
    if (auto v = errors.attempt([&] { return e.as_quantity(expected); })) out.push_back(*v);
  }
  errors.throw_if_any();
  return out;
}

std::vector<double> YamlView::quantities(std::string_view key, Dimension expected) const {
  return at(key).as_quantities(expected);
}

void YamlView::check_keys(std::span<const std::string_view> allowed, ErrorCollector& errors) const {
  if (node_->IsNull()) return;
  if (!node_->IsMap()) {
    errors.add(error(fmt::format("expected a map, got {}", describe())));
    return;
  }
  struct Seen {
    std::string key;
    int line;
  };
  std::vector<Seen> seen;
  for (auto it = node_->begin(); it != node_->end(); ++it) {
    // A copy: the iterator's operator-> returns a proxy that dies with the full expression.
    const YAML::Node key_node = it->first;
    if (!key_node.IsScalar()) {
      errors.add(InputError(location_of(key_node, path_), "a key must be a plain string, not a map or sequence"));
      continue;
    }
    const std::string& key = key_node.Scalar();
    SourceLocation where = location_of(key_node, join_key(path_, key));
    bool known = false;
    for (const std::string_view a : allowed) known = known || a == key;
    if (!known) {
      std::string rule = fmt::format("unknown key '{}'", key);
      if (auto best = detail::closest_match(key, allowed)) {
        rule += fmt::format(", did you mean '{}'?", *best);
      } else if (allowed.empty()) {
        rule += " (no keys are allowed here)";
      } else {
        rule += fmt::format(" (allowed here: {})", fmt::join(allowed, ", "));
      }
      errors.add(InputError(std::move(where), rule));
      continue;
    }
    bool duplicate = false;
    for (const Seen& s : seen) {
      if (s.key == key) {
        errors.add(InputError(where, s.line > 0 ? fmt::format("duplicate key '{}' (first at line {})", key, s.line)
                                                 : fmt::format("duplicate key '{}'", key)));
        duplicate = true;
        break;
      }
    }
    if (!duplicate) seen.push_back({key, where.line});
  }
}

void YamlView::check_keys(std::initializer_list<std::string_view> allowed, ErrorCollector& errors) const {
  check_keys(std::span<const std::string_view>(allowed.begin(), allowed.size()), errors);
}

void YamlView::check_keys(std::initializer_list<std::string_view> allowed) const {
  ErrorCollector errors;
  check_keys(allowed, errors);
  errors.throw_if_any();
}

// ---------------------------------------------------------------------------------------
// YamlDocument

YamlDocument::YamlDocument(YAML::Node root, std::string name)
    : root_(std::make_shared<const YAML::Node>(std::move(root))),
      name_(std::make_shared<const std::string>(std::move(name))) {}

YamlView YamlDocument::root() const { return YamlView(*root_, name_, ""); }

YamlDocument YamlDocument::load_string(std::string_view text, std::string display_name) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(std::string(text));
  } catch (const YAML::Exception& e) {
    SourceLocation where{display_name, 0, 0, ""};
    set_mark(where, e.mark);
    throw InputError(std::move(where), "YAML syntax error: " + e.msg);
  }
  if (documents.size() > 1) {
    SourceLocation where{display_name, 0, 0, ""};
    set_mark(where, documents[1].Mark());
    throw InputError(std::move(where), fmt::format("the input holds {} YAML documents (separated by '---'); "
                                                   "exactly one is expected",
                                                   documents.size()));
  }
  YAML::Node root = documents.empty() ? YAML::Node() : documents.front();
  return YamlDocument(std::move(root), std::move(display_name));
}

YamlDocument YamlDocument::load_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(SourceLocation{name, 0, 0, ""}, "no such file");
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(SourceLocation{name, 0, 0, ""}, "is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  if (in) buffer << in.rdbuf();
  if (!in || in.bad()) throw InputError(SourceLocation{name, 0, 0, ""}, "cannot read the file");
  return load_string(buffer.str(), name);
}

}  // namespace brace::io
