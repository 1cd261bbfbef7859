#pragma once
/// \file
/// The native YAML model format for structures (docs/model-format.md): nodes, members split
/// into non-uniform beam elements, masses, springs, rigid links, supports, load cases and the
/// analyses to run. Values may carry units ("108.44 ft", "215387 lbf"); everything is SI
/// after reading. Unknown keys are errors with a "did you mean"; every error names the file,
/// line, column and key path, and all errors of a file are reported together
/// (brace::InputErrors).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/model.hpp"

namespace brace::io {

/// A straight member of the input and the elements/nodes it was split into.
struct MemberInfo {
  std::string name;
  std::vector<structure::ElementId> elements;
  std::vector<structure::NodeId> nodes;  ///< end A, intermediate nodes, end B
};

struct StaticRequest {
  std::vector<std::string> load_cases;
};
struct ModesRequest {
  structure::ModesOptions options;
};
struct BucklingRequest {
  std::string load_case;
  structure::BucklingOptions options;
};

struct StructureInput {
  std::string source;  ///< file path or display name
  std::string name;
  std::string description;
  structure::Model model;
  std::vector<MemberInfo> members;
  std::optional<StaticRequest> static_analysis;
  std::optional<ModesRequest> modes;
  std::optional<BucklingRequest> buckling;
};

/// Reads and validates a model file. Throws brace::InputErrors (every problem found) or
/// brace::Error (the file cannot be read).
[[nodiscard]] StructureInput read_structure_yaml_file(const std::filesystem::path& path);
/// The same from text; `display_name` stands for the file in messages.
[[nodiscard]] StructureInput read_structure_yaml_string(std::string_view text, const std::string& display_name);

}  // namespace brace::io
