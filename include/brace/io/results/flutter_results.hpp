#pragma once
/// \file
/// Flutter results as files: JSON (every branch point, the crossings, notes, status), the V-g
/// and V-f tables (CSV), and flutter mode shapes as legacy VTK (the structure's nodes and beam
/// elements with the complex displacement at the flutter point as real and imaginary fields,
/// so that u(t) = Re(u e^{i phi}) = u_re cos(phi) - u_im sin(phi) animates the motion in
/// ParaView). Units: SI (m/s, kg/m^3, Hz, Pa); damping g as defined in aeroelastic/flutter.hpp.

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "brace/aeroelastic/divergence.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/aeroelastic/flutter_chain.hpp"
#include "brace/aeroelastic/flutter_metrics.hpp"
#include "brace/io/results/results.hpp"
#include "brace/structure/model.hpp"

namespace brace::io {

/// One flutter solve: a condition of the model, one method, one density (or a matched sweep).
struct FlutterCase {
  std::string condition;  ///< name of the condition in the model
  std::string tag;        ///< unique, file-safe: "<method>_M<mach>_<condition>[_h<altitude>|_rho<density>]"
  aeroelastic::FlutterMethod method = aeroelastic::FlutterMethod::kPK;
  double mach = 0.0;
  bool matched = false;           ///< velocity = M a(h), one density per velocity
  bool equivalent = false;        ///< velocities were given as EAS
  std::vector<double> densities;  ///< [kg/m^3]: one, or one per velocity (matched)
  std::vector<double> altitudes;  ///< geopotential [m'] matching `densities` when given by altitude; else empty
  std::vector<int> mode_numbers;  ///< 1-based number of each modal coordinate in its source (branch b starts at mode
                                  ///< mode_numbers[branch.mode])
  aeroelastic::FlutterResult result;
};

/// {condition, tag, method, mach, matched, equivalent_velocities, densities_kg_m3, altitudes_m,
/// status, message, report, notes, rational_fit_error, crossings: [{kind, branch (1-based), mode,
/// velocity_m_s, eas_m_s, density_kg_m3, frequency_hz, reduced_frequency, and for flutter
/// crossings class ("hard" / "hump"), peak_damping_g, peak_velocity_m_s, restabilises_at_m_s,
/// rises_to_sweep_end, extrapolated, criterion_velocity_m_s}], first_hard_flutter (the first
/// hard crossing on tabulated Q(k), its entry or null), damping_criterion {g, velocity_m_s, branch, frequency_hz} (default classes of
/// aeroelastic/flutter_metrics.hpp), branches: [{branch,
/// mode, velocity_m_s: [...], eas_m_s, density_kg_m3, reduced_frequency, frequency_hz, damping_g,
/// p_re, p_im, converged, real_root, extrapolated}]} (branch arrays: one entry per point, in
/// sweep order).
[[nodiscard]] nlohmann::json flutter_case_to_json(const FlutterCase& c);

/// The classified flutter crossings of `metrics` as above ({crossings: [...], first_hard_flutter,
/// damping_criterion}); `mode_of` maps a branch's 0-based mode index to the reported number.
[[nodiscard]] nlohmann::json flutter_metrics_to_json(const aeroelastic::FlutterMetrics& metrics,
                                                     const std::function<int(int)>& mode_of);

/// The mode-count check (aeroelastic::mode_convergence): {counts: [{n_modes, flutter_speed_m_s,
/// flutter_frequency_hz, flutter_mode (1-based), status}], max_change, flagged, settled,
/// summary}; absent values are null.
[[nodiscard]] nlohmann::json mode_convergence_to_json(const aeroelastic::ModeConvergence& c);

/// {mach, status, message, dynamic_pressures_pa, speeds: [{density_kg_m3, velocity_m_s}]} with
/// the divergence speed sqrt(2 q_D / rho) of the lowest root at each density.
[[nodiscard]] nlohmann::json divergence_to_json(const aeroelastic::DivergenceResult& r, double mach,
                                                const std::vector<double>& densities);

/// The V-g table: PK and p: one row per velocity, `velocity_m_s, eas_m_s, density_kg_m3,
/// g_branch1, ...`; K and KE: one row per reduced frequency, `reduced_frequency,
/// velocity_m_s_branch1, g_branch1, ...` (the K method's V differs by branch). Unconverged
/// points are written as "nan".
[[nodiscard]] CsvWriter vg_csv(const aeroelastic::FlutterResult& r);
/// The V-f table: the same layout with the frequencies f_hz_branchN [Hz].
[[nodiscard]] CsvWriter vf_csv(const aeroelastic::FlutterResult& r);

/// The modal participation at a crossing: the two branch points around it (consecutive
/// converged points whose g changes sign, interpolated to the crossing) with the second phase-
/// aligned to the first, interpolated linearly, scaled to unit norm with the largest component
/// real. Throws ArgumentError if the crossing's branch has no such pair.
[[nodiscard]] Eigen::VectorXcd crossing_shape(const aeroelastic::FlutterResult& r,
                                              const aeroelastic::FlutterCrossing& c);

/// Scales a complex vector so that its largest-modulus entry (over entries 6 i + 0..2 when
/// `translations_of_6` is true, else over all) is 1 (real).
[[nodiscard]] Eigen::VectorXcd normalise_shape(const Eigen::VectorXcd& u, bool translations_of_6);

/// The structure (POLYDATA: POINTS = the nodes in Model order, LINES = the beam elements) with
/// the complex nodal motion u (6 per node, node frames, as structure::AssembledModel's full
/// DOF vector) as POINT_DATA: node_id (int), VECTORS displacement_re, displacement_im,
/// rotation_re, rotation_im (global frame). Atomic; throws ArgumentError on a size mismatch,
/// brace::Error if the file cannot be written.
void write_structure_shape_vtk(const std::filesystem::path& path, const structure::Model& model,
                               const Eigen::VectorXcd& u, const std::string& title);

/// Points (POLYDATA VERTICES) with a complex normal displacement dz as POINT_DATA dz_re,
/// dz_im (the modes-from-points case). Same rules.
void write_points_shape_vtk(const std::filesystem::path& path, const std::vector<Eigen::Vector3d>& points,
                            const Eigen::VectorXcd& dz, const std::string& title);

}  // namespace brace::io
