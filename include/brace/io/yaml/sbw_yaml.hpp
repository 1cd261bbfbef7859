#pragma once
/// \file
/// The strut-braced wing configuration (sbw::SbwConfiguration) in YAML, both ways.
///
/// Every key is optional: an omitted key keeps the value of sbw::SbwConfiguration::
/// seed_reference() (the seed's aircraft, Table 2.1, with the choices of docs/sbw-reference.md).
/// `base: seed_reference` may be written to say so (it is the only base). Quantities take a
/// unit ("108.44 ft", "25.98 deg", "13.6 mm"); a bare number is SI. The keys (docs/studies.md
/// lists them with their units and meaning):
///   name, base,
///   wing: {half_span, root_chord, tip_chord, sweep_three_quarter, dihedral, root_thickness_ratio,
///          tip_thickness_ratio, root_y, elastic_axis_fraction (number or "shear_centre"),
///          box: {front_spar, apex, rear_spar}, area_ratios ("default" or {eta: [...], t1: [...], ...
///          As4: [...]}), skin ({eta: [...], thickness: [...]} or "size_reference": re-sized for
///          this planform by sbw::size_reference_skins), material: {name, youngs_modulus,
///          shear_modulus, density, allowable_stress}},
///   strut: {junction: {span_fraction, chord_fraction (number or "elastic_axis")}, chord,
///           thickness_ratio, axis_fraction (number or "shear_centre"), skin_thickness (length or
///           "size_reference"), box, area_ratios, material, offset_length, offset_stiffness_factor,
///           nonstructural_mass_per_length},
///   fuselage: {junction: {x, y, z}, diameter},
///   masses: {nonstructural_areal_density (kg/m^2, a bare SI number), nonstructural_chord_position
///            (fraction of the chord, 0.5 = spread uniformly), nonstructural_radius_of_gyration
///            (about that centre, fraction of the chord, 0.2887 = uniform), fuel: {mass, outboard_eta},
///            point_masses: [{name, eta, mass, offset: [x, y, z], inertia: [9 values, row-major]}]},
///   aircraft: {gross_weight (force), reference_area, cruise_mach, cruise_altitude, slack_load_factor,
///             strut_force_target (force, or "none": the 1 g strut force the trim solves the gap for)},
///   analysis: {altitude, n_modes, structural_damping, compressive_force}.
/// Errors: every unknown key (with "did you mean"), bad value and configuration rule
/// (SbwConfiguration::validate, reported at the document root) is an InputError with file, line
/// and key; all are thrown together (InputErrors).

#include <filesystem>
#include <string>
#include <string_view>

#include "brace/io/yaml/yaml_input.hpp"
#include "brace/sbw/configuration.hpp"

namespace brace::io {

[[nodiscard]] sbw::SbwConfiguration read_sbw_yaml_file(const std::filesystem::path& path);
[[nodiscard]] sbw::SbwConfiguration read_sbw_yaml_string(std::string_view text, const std::string& display_name);
/// The configuration of a map node (e.g. a study file's inline `base`), errors recorded in
/// `errors` (the configuration's validate() is not run: the caller does).
[[nodiscard]] sbw::SbwConfiguration read_sbw_configuration(const YamlView& node, ErrorCollector& errors);

/// Every field, SI with units written, 17 significant digits: read_sbw_yaml_string gives back
/// the same configuration bit for bit.
[[nodiscard]] std::string sbw_to_yaml(const sbw::SbwConfiguration& config);

}  // namespace brace::io
