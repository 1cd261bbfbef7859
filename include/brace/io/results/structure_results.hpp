#pragma once
/// \file
/// Results of the structural analyses as JSON (nlohmann) and CSV tables, in SI units with the
/// unit named in every key ("frequency_hz", "displacement_m"). Node and element ids are the
/// model's own. Provenance is added by the caller (results.hpp).

#include <nlohmann/json.hpp>
#include <string>

#include "brace/io/results/results.hpp"
#include "brace/io/yaml/structure_yaml.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/mode_energy.hpp"
#include "brace/structure/static_analysis.hpp"

namespace brace::io {

/// {"load_case", "status", "message", "residual", "nodes": [{"id", "displacement": [6]}],
///  "reactions": [{"id", "force_n": [3], "moment_nm": [3]}] (supported nodes only),
///  "elements": [{"id", "axial_force_n", "end_forces_local": [12]}]}
[[nodiscard]] nlohmann::json static_to_json(const structure::AssembledModel& model, const std::string& load_case,
                                            const structure::StaticResult& r);
/// {"status", "message", "method", "preload", "modes": [{"mode", "frequency_hz",
///  "omega_squared", "generalized_mass", "rigid_body", "name", "energy"}], "max_residual"}
/// ("name" and "energy" of structure/mode_energy.hpp, as mode_energy_to_json); with shapes=true
/// each mode also carries "shape": [{"id", "components": [6]}].
[[nodiscard]] nlohmann::json modes_to_json(const structure::AssembledModel& model, const structure::ModesResult& r,
                                           const structure::ModesOptions& options, bool shapes);
/// {"load_case", "status", "message", "form", "modes": [{"mode", "load_factor", "iterations",
///  "history": [...]}]}
/// {"kinetic": {axial, torsion, vertical_bending, in_plane_bending, other}, "strain": {...},
///  "components": [{"name", "kinetic", "strain"}]} (shares, sum 1).
[[nodiscard]] nlohmann::json mode_energy_to_json(const structure::ModeEnergy& e);
[[nodiscard]] nlohmann::json buckling_to_json(const std::string& load_case, const structure::BucklingResult& r,
                                              const structure::BucklingOptions& options);

/// CSV: mode, frequency_hz, omega_squared_rad2_s2, rigid_body
[[nodiscard]] CsvWriter modes_csv(const structure::ModesResult& r);
/// CSV: node, ux_m, uy_m, uz_m, rx_rad, ry_rad, rz_rad (node frames)
[[nodiscard]] CsvWriter displacements_csv(const structure::AssembledModel& model, const structure::StaticResult& r);
/// CSV: element, axial_force_n, then the 12 local end forces
[[nodiscard]] CsvWriter element_forces_csv(const structure::AssembledModel& model, const structure::StaticResult& r);

}  // namespace brace::io
