#pragma once
// Pieces shared by the readers of the parts of a brace model file.
#include <Eigen/Core>
#include <string>
#include <string_view>

#include <vector>

#include "brace/aero/unsteady_method.hpp"
#include "brace/io/yaml/yaml_input.hpp"
#include "io/detail/suggest.hpp"

namespace brace::io::detail {

// The top-level keys of a model file: each part's reader checks the whole top level, so an
// unknown key is reported whichever part is read.
inline constexpr std::string_view kTopLevelKeys[] = {
    "brace",   "name",        "description", "nodes",      "members",  "point_masses", "scalar_masses",
    "springs", "rigid_links", "supports",    "load_cases", "analyses", "aerodynamics", "aeroelastic"};

// The top level's unknown keys and its format version, recorded in `errors`.
inline void check_top_level(const YamlView& root, ErrorCollector& errors) {
  root.check_keys(std::span<const std::string_view>(kTopLevelKeys), errors);
  errors.capture([&] {
    const int version = root.required<int>("brace");
    if (version != 1)
      throw root.at("brace").error("format version " + std::to_string(version) + " is not known (this brace reads 1)");
  });
}

// The unsteady method named `name` at v's key "method" (aero/unsteady_method.hpp's table), or an
// error listing the names, with a "did you mean".
inline aero::UnsteadyMethod read_unsteady_method(const YamlView& v, const std::string& name) {
  if (const auto m = aero::parse_unsteady_method(name)) return *m;
  std::vector<std::string_view> names;
  for (const auto& info : aero::unsteady_methods()) names.push_back(info.name);
  const auto best = closest_match(name, names);
  throw v.at("method").error("method must be " + aero::unsteady_method_names() + ", got '" + name + "'" +
                             (best ? ", did you mean '" + *best + "'?" : std::string()));
}

// A 3-vector of quantities, each element with its own unit.
inline Eigen::Vector3d read_vector3(const YamlView& v, Dimension dim) {
  const auto x = v.as_quantities(dim);
  if (x.size() != 3) throw v.error("expected 3 components, got " + std::to_string(x.size()));
  return {x[0], x[1], x[2]};
}

}  // namespace brace::io::detail
