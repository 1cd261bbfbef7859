#pragma once
/// \file
/// The `aerodynamics` part of a brace model file (docs/model-format.md): lifting surfaces,
/// paneling, symmetry, reference values, the method's options and the flight conditions.
/// Same rules as the structural part: units on values, unknown keys are errors with a "did
/// you mean", all errors of a file reported together with file, line and key.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/strip_theory.hpp"
#include "brace/aero/unsteady_method.hpp"
#include "brace/aero/unsteady_loads.hpp"
#include "brace/aero/vortex_lattice.hpp"
#include "brace/core/error.hpp"
#include "brace/geometry/lifting_surface.hpp"

namespace brace::io {

struct NamedCondition {
  std::string name;
  double mach = 0.0;
  aero::FlightCondition condition;
};

/// The `aerodynamics.unsteady` subsection (docs/model-format.md): the method, Mach number,
/// reference chord and reduced frequencies of the unsteady matrices, and the prescribed motions.
struct UnsteadyInput {
  aero::UnsteadyMethod method = aero::UnsteadyMethod::kDlm;  ///< aero/unsteady_method.hpp
  double mach = 0.0;                      ///< 0 <= M < 1
  std::optional<double> reference_chord;  ///< REFC [m], k = omega REFC / (2 U); absent: the reference chord
  std::vector<double> reduced_frequencies;  ///< k >= 0, in the order given
  aero::KernelIntegrals integrals = aero::KernelIntegrals::kDesmarais;
  aero::StripTheoryOptions strip;         ///< for kStrip (its mach is set to `mach`)
  std::vector<aero::Motion> motions;      ///< amplitudes in SI (m, rad)
  std::vector<std::string> motion_types;  ///< the YAML `type` of each motion
  SourceLocation location;                ///< of the `unsteady` map
  std::vector<SourceLocation> motion_locations;
};


struct AeroInput {
  bool present = true;  ///< false: the file has no aerodynamics section (and required was false)
  std::string source;
  std::string name;
  std::vector<geometry::LiftingSurface> surfaces;
  geometry::Symmetry symmetry = geometry::Symmetry::kNone;
  std::optional<aero::ReferenceValues> reference;  ///< absent: from the planform (planform_reference)
  aero::VlmOptions vlm;                             ///< mach is set per condition
  std::vector<NamedCondition> conditions;
  std::vector<SourceLocation> surface_locations;  ///< where each surface is defined
  std::optional<UnsteadyInput> unsteady;          ///< the `unsteady` subsection, if present
};

/// geometry::build_mesh of the input's surfaces; its geometry errors are re-thrown located
/// at the file and line of the surface they concern.
[[nodiscard]] geometry::Mesh build_mesh(const AeroInput& in);

/// Throws brace::InputErrors (all problems, with locations), brace::Error if unreadable, or
/// InputError if the file has no `aerodynamics` section.
/// With required = false a file without the section gives present = false instead.
[[nodiscard]] AeroInput read_aero_yaml_file(const std::filesystem::path& path, bool required = true);
[[nodiscard]] AeroInput read_aero_yaml_string(std::string_view text, const std::string& display_name,
                                              bool required = true);

}  // namespace brace::io
