#pragma once
/// \file
/// The `aeroelastic` part of a brace model file (docs/model-format.md, "aeroelastic"): the
/// modes (from the model's structure, optionally preloaded, or from a CSV of points), the
/// splines between the structure and the aerodynamic boxes (SPLINE1 / SPLINE2 semantics), the
/// method, Mach numbers and reduced frequencies of the generalized aerodynamic forces (MKAERO),
/// the structural damping table g(f) (TABDMP1) and the flutter conditions (FLUTTER + FLFACT:
/// methods, velocities TAS or EAS, densities or ISA altitudes, matched-point sweeps).
/// Same rules as the other parts: units on values, SI after reading, unknown keys are errors
/// with a "did you mean", every error names the file, line and key, all errors of a file are
/// reported together (brace::InputErrors).

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brace/aero/kernel.hpp"
#include "brace/aero/strip_theory.hpp"
#include "brace/aero/unsteady_method.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/aeroelastic/generalized_forces.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/aeroelastic/spline.hpp"
#include "brace/core/error.hpp"
#include "brace/geometry/lifting_surface.hpp"
#include "brace/io/yaml/structure_yaml.hpp"
#include "brace/structure/eigen_analysis.hpp"

namespace brace::io {

/// `aeroelastic.modes`: where the modes come from.
struct AeroelasticModesInput {
  enum class Source {
    kStructure,  ///< structure::solve_modes of the model's structure (mass-normalised)
    kPoints,     ///< a CSV of points with normal displacements, frequencies and generalized masses
  } source = Source::kStructure;
  /// kStructure: the modes computed (n_modes, preload = the seed's K - P Kg).
  structure::ModesOptions options;
  /// 0-based indices of the computed (or tabulated) modes that enter the flutter model, in the
  /// order given; empty = all.
  std::vector<int> selected;
  /// kPoints: the CSV's path (resolved against the YAML's folder) and its content.
  std::filesystem::path file;
  aeroelastic::PointModes points;
  std::vector<std::string> mode_columns;  ///< the CSV columns of the modes
  SourceLocation location;                ///< of the `modes` map
  /// Number of modes the flutter model will have (selected.size() or all available).
  [[nodiscard]] int n_model_modes() const;
};

/// One spline of `aeroelastic.splines`, before it is resolved against the mesh and the model.
struct AeroelasticSplineInput {
  std::string name;
  enum class Kind { kSurface, kBeam } kind = Kind::kBeam;
  std::vector<std::string> surfaces;              ///< aerodynamic surfaces whose boxes it covers
  std::optional<std::pair<int, int>> strips;      ///< spanwise strips within the surface, 0-based, inclusive
  std::optional<std::pair<int, int>> boxes;       ///< boxes within the surface (panels.csv order), 0-based, inclusive
  std::vector<structure::NodeId> nodes;           ///< node ids given directly
  std::vector<std::string> members;               ///< ... or every node of these members
  std::optional<Eigen::Vector3d> axis_point;      ///< beam: a point of the axis [m]
  std::optional<Eigen::Vector3d> axis_direction;  ///< beam: the axis direction
  double dz = 0.0, dtor = 1.0, dthx = 0.0, dthy = 0.0;  ///< SPLINE1 DZ [m^2], SPLINE2 DZ [m^3], DTOR, DTHX, DTHY [m]
  SourceLocation location;
};

/// `aeroelastic.gaf`: the unsteady aerodynamic method and its table (MKAERO1 + AERO).
struct GafInput {
  aero::UnsteadyMethod method = aero::UnsteadyMethod::kDlm;  ///< aero/unsteady_method.hpp (strip: Theodorsen strips)
  std::optional<double> reference_chord;    ///< REFC [m]; b = REFC / 2; absent: the aerodynamic reference chord
  std::vector<double> mach_numbers;         ///< each in [0, 1), distinct
  std::vector<double> reduced_frequencies;  ///< strictly increasing, >= 0 (k = omega b / U)
  aero::KernelIntegrals integrals = aero::KernelIntegrals::kDesmarais;
  aero::StripTheoryOptions strip;  ///< kStrip (mach set per table)
  int gauss_points = 0;            ///< kSeedDlm: Gauss points per line, 0 = seed Table 4.1
  SourceLocation location;
};

/// One entry of `aeroelastic.flutter`: a FLUTTER card with its FLFACT lists.
struct FlutterConditionInput {
  std::string name;
  std::vector<aeroelastic::FlutterMethod> methods;  ///< at least one
  double mach = 0.0;                                ///< the GAF table used (one of GafInput::mach_numbers)
  /// The densities of the sweep [kg/m^3]: one solve per density (altitude sweeps give one per
  /// altitude). For a matched point: one density per velocity, a single solve.
  std::vector<double> densities;
  std::vector<double>
      altitudes;         ///< geopotential altitudes [m'] when given as altitudes (same size as densities), else empty
  bool matched = false;  ///< velocity = M a(h) at each altitude (velocities then one per altitude)
  std::vector<double> velocities;  ///< as given: TAS, or EAS when `equivalent` [m/s]; strictly increasing
  bool equivalent = false;
  std::vector<double> reduced_frequencies;  ///< K, KE: the k of the sweep; empty = the table's nonzero k
  int n_track_modes = -1;                   ///< branches followed (lowest); -1 = all
  int max_iterations = 60;
  double tolerance = 1e-7;
  SourceLocation location;
};

struct AeroelasticInput {
  bool present = true;  ///< false: the file has no aeroelastic section (and required was false)
  std::string source;
  AeroelasticModesInput modes;
  std::vector<AeroelasticSplineInput> splines;
  GafInput gaf;
  aeroelastic::DampingTable damping;  ///< g(f); empty = none
  std::vector<FlutterConditionInput> flutter;
  bool divergence = true;   ///< solve static divergence at every Mach of the table
  SourceLocation location;  ///< of the `aeroelastic` map
};


/// Reads the `aeroelastic` section (and the CSV of point modes it names, relative to the
/// YAML's folder). Throws brace::InputErrors (all problems, located), brace::Error if the file
/// cannot be read, InputError if the section is absent and `required`.
[[nodiscard]] AeroelasticInput read_aeroelastic_yaml_file(const std::filesystem::path& path, bool required = true);
/// The same from text; a CSV file is looked for relative to `base_directory`.
[[nodiscard]] AeroelasticInput read_aeroelastic_yaml_string(std::string_view text, const std::string& display_name,
                                                            const std::filesystem::path& base_directory = {},
                                                            bool required = true);

/// The splines resolved against the mesh (surface names, strip and box ranges -> panel indices)
/// and the structure (member names -> node ids). Throws InputErrors located at the spline for
/// an unknown surface or member, a range outside the surface, a node id not in the model.
struct ResolvedSplines {
  std::vector<aeroelastic::SurfaceSpline> surface;
  std::vector<aeroelastic::BeamSpline> beam;
};
[[nodiscard]] ResolvedSplines resolve_splines(const AeroelasticInput& in, const geometry::Mesh& mesh,
                                              const StructureInput& structure);

/// aeroelastic::build_spline_transfer of the resolved splines; its ArgumentErrors (a box covered
/// by no spline or by two, a tilted box, too few nodes ...) and a singular spline system are
/// re-thrown as InputError located at the spline they name (or at `aeroelastic.splines`).
[[nodiscard]] aeroelastic::SplineTransfer build_spline_transfer(const AeroelasticInput& in, const geometry::Mesh& mesh,
                                                                const StructureInput& structure);

}  // namespace brace::io
