#pragma once
/// \file
/// The strut-braced wing as a study model (issue 9; issue "one aeroelastic chain": the study layer
/// knows no aircraft, this file registers the aircraft's parameters and outputs with it through
/// study::ParameterisedModel).
///
/// Parameters. A parameter acts on a PointSettings: the configuration (sbw::SbwConfiguration) and the
/// options of the reference analysis (sbw::ReferenceOptions) of one study point. Values are
/// SI (lengths [m], masses [kg], altitudes [m], angles [rad]); booleans are 0 / 1, integers are
/// whole numbers. The known names (known_parameters() lists them with units and meaning):
///
///   strut.junction.span_fraction     junction_eta = y_j / (b/2) [-]
///   strut.junction.chord_position    junction_chord_fraction: chord fraction of the junction
///                                    (streamwise chord; unset = on the elastic axis) [-]
///   strut.offset_length              offset_length [m]
///   strut.offset_stiffness_factor    offset_stiffness_factor [-] (EA, GJ, EI of the offset beam)
///   strut.chord, strut.thickness_ratio, strut.skin_thickness
///   fuselage_junction.x / .y / .z    fuselage_junction_x / _y / _z [m]
///   fuel.mass                        fuel_mass [kg] in the half wing's box
///   fuel.fraction                    fuel_mass / fuel_capacity(config) [-] (1.0 = full box, see below)
///   fuel.outboard_eta                fuel_outboard_eta [-]
///   wing.nonstructural_areal_density nonstructural_areal_density [kg/m^2]
///   wing.nonstructural_chord_position nonstructural_chord_position [-] (0.5: spread uniformly)
///   wing.nonstructural_radius_of_gyration nonstructural_radius_of_gyration [-] (pitch inertia)
///   strut.nonstructural_mass_per_length strut_nonstructural_mass_per_length [kg/m]
///   wing.elastic_axis_fraction       elastic_axis_fraction [-]
///   wing.skin_scale                  multiplies every wing skin thickness t_d [-]
///   flight.altitude                  analysis_altitude [m] (the flutter analysis; not the trim)
///   flight.mach                      ReferenceOptions::mach (DLM Mach, fixed) [-]
///   flight.load_factor               ReferenceOptions::load_factor (trim, preload) [-]
///   flight.cruise_altitude           cruise_altitude [m] (the trim condition)
///   structural_damping               g [-]
///   compressive_force                0 / 1: include the strut-induced P Kg
///   slack_load_factor                SLF of the strut [-]
///   n_modes                          modes of the flutter analysis (integer)
///
/// fuel.fraction: 1.0 is the volume of the prism the generator puts the fuel in (between the
/// spars, full section depth t(y) c(y), streamwise, from the wing clamp to fuel_outboard_eta)
/// filled with fuel of kFuelDensity. It is an upper bound of a real tank (no allowance for
/// ribs, stringers or expansion space): our definition, the seed gives no full-fuel mass.
///
/// Outputs (names as in the table; SI; speeds true airspeed [m/s]):
///   <case>.flutter_speed       lowest hard PK flutter crossing [m/s] (humps are not flutter:
///                              aeroelastic/flutter_metrics.hpp)
///   <case>.flutter_frequency   [Hz]
///   <case>.flutter_mode        1-based mode the fluttering branch starts from
///   <case>.divergence_speed    lowest PK divergence crossing [m/s]
///   <case>.flutter_ratio       flutter_speed / V_ref (the seed's V_f / V_ref, Figs 2.12-2.15, 5.9-5.10)
///   <case>.mach                Mach of the case's Q(k)
///   <case>.criterion_speed     lowest speed where a branch's g rises through -0.03 (MIL-A-8870C) [m/s]
///   <case>.first_crossing_speed lowest PK flutter crossing of any class (a hump included) [m/s]
///   <case>.f<i>                natural frequency i (1-based) of the case's modes [Hz]
/// with <case> one of with_pkg (modes of K + Kg(N_n), the seed's K - P Kg), without_pkg (K),
/// cantilever (the strutless wing; needs the "cantilever" analysis), and
///   trim.alpha [rad], trim.strut_force [N, tension +], trim.iterations,
///   buckling_factor (multiple of the trimmed internal forces), dive_speed [m/s TAS],
///   buckling.strut_force_ratio (the seed's Sec. 3.9 safety factor: the strut force at buckling
///   under a concentrated lift at the junction over P_s = 215,387 lbf; sbw/buckling_study.hpp).
/// An output that does not exist at a point (no crossing in the velocity range, a stage that
/// failed) is empty, never NaN; the point's status is then "partial" with the reason.
/// V_ref from the base (a study's `reference: base`) is the base's with_pkg.flutter_speed.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brace/sbw/configuration.hpp"
#include "brace/sbw/reference_analysis.hpp"
#include "brace/study/model.hpp"

namespace brace::sbw {

/// Jet A density at 15 C [kg/m^3] (ASTM D1655 allows 775-840; our nominal value).
inline constexpr double kFuelDensity = 800.0;

/// What a study point varies: the configuration and the analysis options.
struct PointSettings {
  SbwConfiguration config;
  ReferenceOptions options;
};

/// Every parameter of the file comment, in a stable order.
[[nodiscard]] const std::vector<study::ParameterInfo>& study_parameters();

/// Sets parameter `name` to `value` (SI). Throws ArgumentError for an unknown name (with a
/// suggestion and the known names), a non-finite value, a boolean not 0 or 1, an integer that
/// is not whole. The domain (e.g. junction in (root, 1)) is checked later by
/// SbwConfiguration::validate / ReferenceOptions::validate.
void set_parameter(PointSettings& settings, std::string_view name, double value);

/// The current value of `name`; nullopt when the quantity is derived by the generator (e.g.
/// the junction chord position or elastic axis when unset, the Mach when matched). Throws
/// ArgumentError for an unknown name.
[[nodiscard]] std::optional<double> get_parameter(const PointSettings& settings, std::string_view name);

/// Mass of fuel.fraction = 1 [kg] (see the file comment): kFuelDensity times the integral of
/// (rear_spar - front_spar) c(y)^2 tau(y) dy from wing_root_y to fuel_outboard_eta b/2
/// (2-point Gauss, exact for this cubic).
[[nodiscard]] double fuel_capacity(const SbwConfiguration& config);

/// Throws ArgumentError naming the output and the known forms (with a suggestion) if `name`
/// is not an output of the file comment.
void check_study_output(std::string_view name);

/// The default outputs: flutter speed, frequency, mode and ratio (when a V_ref exists) with and
/// without P Kg (and the cantilever), divergence with P Kg, buckling factor, strut force, trim
/// alpha, f1..f4 with P Kg.
[[nodiscard]] std::vector<std::string> default_study_outputs(bool with_ratio, bool cantilever);

/// An output of a reference-analysis result: the value, or empty with why.
[[nodiscard]] study::OutputValue extract_output(const ReferenceResult& r, std::string_view name,
                                                std::optional<double> reference_speed);

/// The analysis behind a point: run_reference_analysis by default; tests substitute cheap
/// functions. Must be thread-safe and deterministic.
using StudyAnalysis = std::function<ReferenceResult(const SbwConfiguration&, const ReferenceOptions&)>;

/// The strut-braced wing of a study: a base configuration, the reference-analysis options
/// (analyses: run_trim, run_buckling, run_flutter, cantilever) and the skin resizing.
class StudyModel final : public study::ParameterisedModel {
 public:
  SbwConfiguration base = SbwConfiguration::seed_reference();
  ReferenceOptions options;
  /// Re-size the skins at every point (size_reference_skins) instead of keeping the base's.
  bool resize_skins = false;
  StudyAnalysis analysis;  ///< empty: run_reference_analysis

  StudyModel() = default;
  StudyModel(SbwConfiguration base_, ReferenceOptions options_, bool resize_skins_ = false,
             StudyAnalysis analysis_ = {})
      : base(std::move(base_)),
        options(std::move(options_)),
        resize_skins(resize_skins_),
        analysis(std::move(analysis_)) {}

  /// The settings of point `values` (one per `names`) applied to base and options, the skins
  /// re-sized when resize_skins.
  [[nodiscard]] PointSettings settings(const std::vector<std::string>& names, const std::vector<double>& values) const;

  [[nodiscard]] const std::vector<study::ParameterInfo>& parameters() const override { return study_parameters(); }
  [[nodiscard]] std::optional<double> base_value(std::string_view name) const override;
  void check_output(std::string_view name) const override { check_study_output(name); }
  [[nodiscard]] std::string output_unit(std::string_view name) const override;
  [[nodiscard]] std::string unavailable(std::string_view name) const override;
  [[nodiscard]] bool needs_reference_speed(std::string_view name) const override;
  /// The <case>.{flutter_*, divergence_speed, criterion_speed, first_crossing_speed, mach} outputs.
  [[nodiscard]] bool is_aeroelastic_output(std::string_view name) const override;
  [[nodiscard]] std::vector<std::string> default_outputs(bool with_ratio) const override {
    return default_study_outputs(with_ratio, options.cantilever);
  }
  [[nodiscard]] std::string reference_output() const override { return "with_pkg.flutter_speed"; }
  void validate() const override;
  void check_point(const std::vector<std::string>& names, const std::vector<double>& values) const override;
  [[nodiscard]] study::ModelEvaluation evaluate(const std::vector<std::string>& names,
                                                const std::vector<double>& values,
                                                const std::vector<std::string>& outputs,
                                                std::optional<double> reference_speed,
                                                const std::shared_ptr<aero::AicCache>& cache) const override;
  [[nodiscard]] std::string signature() const override;
};

}  // namespace brace::sbw
