#pragma once
/// \file
/// The flutter chain of a brace model file (docs/model-format.md, "aeroelastic"), as
/// `brace flutter MODEL.yaml` and brace.ModelFile.flutter() run it (SOL 145-like):
///  1. modes: structure::solve_modes of the file's structure (mass-normalised, optionally
///     preloaded: K - P Kg), carried to the boxes by the file's splines
///     (io::build_spline_transfer, aeroelastic::modal_model_from_modes); or the modes the file
///     gives at points (aeroelastic::modal_model_from_points); then `modes.use` and the
///     structural damping table g(f);
///  2. one GAF table per Mach of `gaf.mach_numbers`, at the k of `gaf.reduced_frequencies`:
///     the doublet AICs D(k) (aero::doublet_lattice_aic_set for the classic DLM, one call for
///     every k; the seed's DLM / DHM / DPM one k at a time) and
///     aeroelastic::generalized_aerodynamic_forces, or Theodorsen strip theory
///     (aero::strip_theory_loads); Q(k) per unit dynamic pressure (NASTRAN's QHH);
///  3. static divergence per Mach (aeroelastic::solve_divergence, K u = q Q(0) u) when
///     `aeroelastic.divergence` is on;
///  4. one aeroelastic::solve_flutter per condition, method and density (altitude sweeps: one
///     solve per altitude; matched points: one solve over the sweep), velocities converted
///     from EAS to TAS at each density when given as EAS. Extrapolated k, unconverged roots
///     and fit errors are in each result's notes.
/// Units: SI throughout (m, s, Hz, kg/m^3, m/s, Pa); the reduced frequency k = omega b / V
/// with b = REFC / 2 (`gaf.reference_chord`, else the aerodynamic reference chord: given, or
/// geometry::planform_reference of the mesh). Frames: the boxes in the aerodynamic frame of
/// geometry/lifting_surface.hpp (x downstream, y to starboard, z up), the mode shapes h on them
/// along each box's normal (aeroelastic/modal_model.hpp); the structural mode shapes in the
/// node frames (6 DOFs per node, as structure::AssembledModel's full DOF vector).
/// The library does not print: the stages report through `progress` (one line each, with
/// their timings) and the caller prints the results.

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "brace/aero/vortex_lattice.hpp"
#include "brace/aeroelastic/divergence.hpp"
#include "brace/aeroelastic/generalized_forces.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/geometry/lifting_surface.hpp"
#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/yaml/aeroelastic_yaml.hpp"
#include "brace/io/results/flutter_results.hpp"
#include "brace/io/yaml/structure_yaml.hpp"
#include "brace/structure/eigen_analysis.hpp"

namespace brace::io {

/// The sections of a model file the chain reads (not owned; they must outlive the call).
struct FlutterChainInput {
  std::string path;                               ///< the model file, for the location of a missing section
  const AeroelasticInput* aeroelastic = nullptr;  ///< read_aeroelastic_yaml_file; required, `present`
  const AeroInput* aero = nullptr;                ///< read_aero_yaml_file; required
  const geometry::Mesh* mesh = nullptr;           ///< build_mesh(*aero); required
  const StructureInput* structure = nullptr;      ///< read_structure_yaml_file; required for modes from the structure
};

/// The reference lengths of the GAF.
struct FlutterReference {
  aero::ReferenceValues aero;  ///< `aerodynamics.reference`, else geometry::planform_reference of the mesh [m^2, m]
  double chord = 0.0;          ///< REFC: `gaf.reference_chord`, else aero.chord [m]
  double semichord = 0.0;      ///< b = REFC / 2, the length of k = omega b / V [m]
};
[[nodiscard]] FlutterReference flutter_reference(const AeroelasticInput& ae, const AeroInput& aero,
                                                 const geometry::Mesh& mesh);

/// Divergence at one Mach.
struct FlutterChainDivergence {
  double mach = 0.0;
  aeroelastic::DivergenceResult result;
  std::vector<double> densities;  ///< the distinct densities of the conditions at this Mach [kg/m^3], in input order
};

/// Wall-clock times of the stages [s].
struct FlutterChainTimings {
  double modes = 0.0;         ///< structure::solve_modes, or the modes from points and `use`
  double splines = 0.0;       ///< spline transfer and modal model (modes from the structure)
  std::vector<double> gaf;    ///< one per entry of `gaf.mach_numbers`: AICs and Q(k)
  std::vector<double> cases;  ///< one per case
};

struct FlutterChainResult {
  std::optional<structure::ModesResult> modes;  ///< every computed mode (modes from the structure); else empty
  std::vector<std::string> spline_names;        ///< of the spline transfer (modes from the structure)
  aeroelastic::ModalModel modal_model;          ///< the flutter model: selected modes, with the damping table
  std::vector<int> mode_numbers;                ///< 1-based number of each modal coordinate in its source
  FlutterReference reference;
  std::map<double, aeroelastic::GafTable> gaf;     ///< Q(k) by Mach, ascending
  std::vector<FlutterChainDivergence> divergence;  ///< by Mach, ascending; empty when divergence is off
  /// One per solve, in the order of the conditions, their methods, then densities; each with
  /// its unique file-safe tag "<method>_M<mach>_<condition>[_h<altitude>|_rho<density>][_<n>]".
  std::vector<FlutterCase> cases;
  /// Remarks on the model (a mode that does not move the boxes: no aerodynamic force); the
  /// remarks of each solve are in cases[i].result.notes.
  std::vector<std::string> notes;
  FlutterChainTimings seconds;
};

/// Runs the chain above. `progress`, when given, receives one line per stage (modes, spline
/// transfer, AICs or Q(k) per Mach, each solve with its status and time), from the calling
/// thread. Throws InputError located in the file: a missing section (or no structure for modes
/// from the structure); a preload case the structure does not have; fewer modes computed than
/// `n_modes` / `use` ask, or a modes solve that neither succeeded nor was partial; what
/// io::build_spline_transfer throws; and, re-thrown located at their key, the ArgumentErrors
/// of modal_model_from_points (`modes`), generalized_aerodynamic_forces (`gaf`) and
/// solve_flutter (the condition). Numerical outcomes (no crossing, not converged, no
/// divergence) are statuses in the results, never exceptions.
[[nodiscard]] FlutterChainResult run_flutter_chain(const FlutterChainInput& in,
                                                   const std::function<void(const std::string&)>& progress = {});

/// The files of one flutter mode shape (VTK legacy), relative to the folder they were written to;
/// empty when not written.
struct FlutterModeShapeFiles {
  std::string structure_vtk;  ///< <stem>_structure.vtk: the structure's DOFs (modes from the structure)
  std::string points_vtk;     ///< <stem>_points.vtk: the points of the modes given at points
  std::string aero_vtk;       ///< <stem>_aero.vtk: h on the boxes
};
/// Writes the flutter mode of modal participation `q` (io::crossing_shape of a crossing) of a run
/// of run_flutter_chain(in): on the structure or on the points, normalised so that the largest
/// translation is 1 and real (io::normalise_shape), and h on the boxes with the same complex
/// factor. `title` goes into each file's header. Throws brace::Error when a file cannot be written.
FlutterModeShapeFiles write_flutter_mode_vtk(const std::filesystem::path& dir, const std::string& stem,
                                             const std::string& title, const FlutterChainInput& in,
                                             const FlutterChainResult& run, const Eigen::VectorXcd& q);

/// The atmosphere of a case, as the CLI prints it: "ISA 3000 m (rho 0.909122 kg/m^3)",
/// "rho 1.225 kg/m^3", or "matched point, M 0.45 at 41 altitudes 0..10000 m".
[[nodiscard]] std::string describe_atmosphere(const FlutterCase& c);

}  // namespace brace::io
