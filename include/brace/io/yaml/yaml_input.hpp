#pragma once
/// \file
/// A thin, location-aware layer over yaml-cpp for strict input readers.
///
/// Every value read through a YamlView knows where it came from: file, 1-based line and
/// column (yaml-cpp's Node::Mark()) and key path ("elements[3].EI_zz"), and every error it
/// throws is a brace::InputError carrying that location. Conversions are strict: "1.5" is
/// not an integer, "yes" is not a boolean, an empty value is not a number, and unknown keys
/// are errors with a "did you mean" suggestion. Readers gather errors in an ErrorCollector and
/// throw them all at once.
///
/// Typical reader:
///   auto doc = YamlDocument::load_file(path);
///   const YamlView root = doc.root();
///   ErrorCollector errors;
///   root.check_keys({"span", "elements"}, errors);
///   auto span = errors.attempt([&] { return root.quantity("span", Dimension::kLength); });
///   ...
///   errors.throw_if_any();

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "brace/core/error.hpp"
#include "brace/io/units.hpp"

namespace brace::io {

/// Gathers the InputErrors of a reader so that all are reported together.
class ErrorCollector {
 public:
  /// Records one error.
  void add(InputError error);
  /// Records every error of `errors`.
  void add(const InputErrors& errors);

  /// Runs `f()` (returning void); an InputError or InputErrors it throws is recorded instead
  /// of propagating. Returns true when f completed. Other exceptions propagate.
  template <class F>
  bool capture(F&& f) {
    try {
      std::forward<F>(f)();
      return true;
    } catch (const InputErrors& e) {
      add(e);
    } catch (const InputError& e) {
      add(e);
    }
    return false;
  }

  /// Runs `f()` and returns its value, or records the InputError(s) it throws and returns
  /// nullopt. Other exceptions propagate.
  template <class F>
  auto attempt(F&& f) -> std::optional<std::remove_cvref_t<std::invoke_result_t<F>>> {
    try {
      return std::forward<F>(f)();
    } catch (const InputErrors& e) {
      add(e);
    } catch (const InputError& e) {
      add(e);
    }
    return std::nullopt;
  }

  [[nodiscard]] bool empty() const noexcept { return errors_.empty(); }
  [[nodiscard]] std::size_t size() const noexcept { return errors_.size(); }
  [[nodiscard]] const std::vector<InputError>& errors() const noexcept { return errors_; }

  /// Throws brace::InputErrors listing every recorded error (in the order recorded) if there
  /// is at least one; does nothing otherwise.
  void throw_if_any() const;

 private:
  std::vector<InputError> errors_;
};

/// Scalar types a YamlView converts to: bool (true/false only), int, std::int64_t,
/// std::size_t (non-negative), double (finite decimal), std::string (any scalar, verbatim).
template <class T>
concept YamlScalar = std::same_as<T, bool> || std::same_as<T, int> || std::same_as<T, std::int64_t> ||
                     std::same_as<T, std::size_t> || std::same_as<T, double> ||
                     std::same_as<T, std::string>;

namespace detail {
template <class T>
struct IsYamlList : std::false_type {};
template <YamlScalar T>
struct IsYamlList<std::vector<T>> : std::true_type {};
}  // namespace detail

/// A YamlScalar, or a std::vector of one (read from a YAML sequence).
template <class T>
concept YamlValue = YamlScalar<T> || detail::IsYamlList<T>::value;

/// One node of a YamlDocument together with its file name and key path. Cheap to copy; keeps
/// the document alive. All accessors are const and never modify the document.
class YamlView {
 public:
  /// Key path from the document root: "" for the root, "wing.span", "elements[3].EI_zz".
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  /// Display name of the document (its path, or the name given to load_string).
  [[nodiscard]] const std::string& file() const noexcept { return *file_; }
  /// File, 1-based line and column of this node (0 when yaml-cpp knows none), and path.
  [[nodiscard]] SourceLocation location() const;
  /// An InputError located at this node with the given rule (for checks done by readers).
  [[nodiscard]] InputError error(const std::string& rule) const;

  [[nodiscard]] bool is_null() const;      ///< "~", "null" or an empty value
  [[nodiscard]] bool is_scalar() const;
  [[nodiscard]] bool is_sequence() const;
  [[nodiscard]] bool is_map() const;

  /// True if this is a map holding `key`. A null node counts as an empty map.
  [[nodiscard]] bool has(std::string_view key) const;
  /// The value under `key`, or nullopt if absent. Throws InputError if this node is neither
  /// a map nor null.
  [[nodiscard]] std::optional<YamlView> find(std::string_view key) const;
  /// The value under `key`. Throws InputError "missing required key 'key'" (located at this
  /// map) if absent, or if this node is neither a map nor null.
  [[nodiscard]] YamlView at(std::string_view key) const;
  /// Keys of a map in document order (empty for null). Throws InputError for other nodes
  /// and for keys that are not scalars.
  [[nodiscard]] std::vector<std::string> keys() const;
  /// Elements of a sequence, paths "path[i]". A null node is an empty sequence. Throws
  /// InputError for a scalar or map.
  [[nodiscard]] std::vector<YamlView> elements() const;

  /// This node converted to T (see YamlScalar; a std::vector<T> reads a sequence). Throws
  /// InputError naming the location, the expected type and what was found ("expected a
  /// number, got 'abc'"); for a sequence, InputErrors listing every bad element.
  template <YamlValue T>
  [[nodiscard]] T as() const;
  /// at(key).as<T>().
  template <YamlValue T>
  [[nodiscard]] T required(std::string_view key) const {
    return at(key).template as<T>();
  }
  /// find(key)->as<T>() if the key is present, `fallback` if it is absent. A key present
  /// with an empty value is an error, not the default.
  template <YamlValue T>
  [[nodiscard]] T optional(std::string_view key, T fallback) const {
    const auto child = find(key);
    return child ? child->template as<T>() : std::move(fallback);
  }

  /// This scalar as a quantity: "number [unit]" converted to the SI unit of `expected` by
  /// parse_quantity (a bare number is SI). Throws InputError as parse_quantity, located here.
  [[nodiscard]] double as_quantity(Dimension expected) const;
  /// at(key).as_quantity(expected).
  [[nodiscard]] double quantity(std::string_view key, Dimension expected) const;
  /// The quantity under `key` in SI, or `fallback_si` (already SI) if the key is absent.
  [[nodiscard]] double optional_quantity(std::string_view key, Dimension expected, double fallback_si) const;
  /// This sequence as quantities, each element a number or a "number unit" string with its
  /// own unit ("[0, 10 ft, 3.5 m]"). Throws InputErrors listing every bad element, or
  /// InputError if this is not a sequence.
  [[nodiscard]] std::vector<double> as_quantities(Dimension expected) const;
  /// at(key).as_quantities(expected).
  [[nodiscard]] std::vector<double> quantities(std::string_view key, Dimension expected) const;

  /// Checks that this is a map (or null) whose keys are all in `allowed` and none repeated.
  /// Records one InputError per offending key, located at the key: "unknown key 'EI_z', did
  /// you mean 'EI_zz'?" (or the list of allowed keys when none is close), "duplicate key
  /// 'x' (first at line 3)".
  void check_keys(std::span<const std::string_view> allowed, ErrorCollector& errors) const;
  void check_keys(std::initializer_list<std::string_view> allowed, ErrorCollector& errors) const;
  /// As above, but throws brace::InputErrors with every offending key if there is any.
  void check_keys(std::initializer_list<std::string_view> allowed) const;

  /// The underlying yaml-cpp node, for what this layer does not cover. Do not modify it.
  [[nodiscard]] const YAML::Node& node() const noexcept { return *node_; }

 private:
  friend class YamlDocument;
  YamlView(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);
  [[nodiscard]] YamlView child(const YAML::Node& node, std::string path) const;
  [[nodiscard]] std::string describe() const;  // "'abc'", "a map", "an empty value"
  [[nodiscard]] SourceLocation location_of(const YAML::Node& node, std::string path) const;

  // Held through a pointer: yaml-cpp's Node::operator= rebinds the *referenced* node, so a
  // copy-assigned view would otherwise write into the document.
  std::shared_ptr<const YAML::Node> node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
};

/// A parsed YAML document (exactly one per file).
class YamlDocument {
 public:
  /// Reads and parses the file at `path` (shown in messages as given). Throws InputError
  /// when the file cannot be read, has a YAML syntax error (with its line and column), or
  /// holds more than one document.
  [[nodiscard]] static YamlDocument load_file(const std::filesystem::path& path);
  /// Parses `text`; `display_name` stands for the file in messages (e.g. "<cli>" or a test
  /// name). Throws InputError as load_file.
  [[nodiscard]] static YamlDocument load_string(std::string_view text, std::string display_name);

  /// The root node (path ""). An empty document has a null root, which reads as an empty map.
  [[nodiscard]] YamlView root() const;
  /// The display name given at load.
  [[nodiscard]] const std::string& name() const noexcept { return *name_; }

 private:
  YamlDocument(YAML::Node root, std::string name);
  std::shared_ptr<const YAML::Node> root_;  // a pointer for the reason given in YamlView
  std::shared_ptr<const std::string> name_;
};

}  // namespace brace::io
