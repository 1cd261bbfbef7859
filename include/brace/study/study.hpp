#pragma once
/// \file
/// A design study (issue 9): a base strut-braced wing and reference-analysis options, a sample
/// of named parameters (parameters.hpp, sampling.hpp), the outputs to record, and what the
/// runner (runner.hpp) needs to evaluate one point.
///
/// Outputs (names as in the table; SI; speeds true airspeed [m/s]):
///   <case>.flutter_speed       lowest PK flutter crossing [m/s]
///   <case>.flutter_frequency   [Hz]
///   <case>.flutter_mode        1-based mode the fluttering branch starts from
///   <case>.divergence_speed    lowest PK divergence crossing [m/s]
///   <case>.flutter_ratio       flutter_speed / V_ref (the seed's V_f / V_ref, Figs 2.12-2.15, 5.9-5.10)
///   <case>.mach                Mach of the case's Q(k)
///   <case>.f<i>                natural frequency i (1-based) of the case's modes [Hz]
/// with <case> one of with_pkg (modes of K + Kg(N_n), the seed's K - P Kg), without_pkg (K),
/// cantilever (the strutless wing; needs the "cantilever" analysis), and
///   trim.alpha [rad], trim.strut_force [N, tension +], trim.iterations,
///   buckling_factor (multiple of the trimmed internal forces), dive_speed [m/s TAS].
/// An output that does not exist at a point (no crossing in the velocity range, a stage that
/// failed) is empty, never NaN; the point's status is then "partial" with the reason.
///
/// V_ref: `reference_speed` if given, else with `reference_from_base` the with_pkg flutter
/// speed of the base configuration (computed once, as point -1).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brace/sbw/configuration.hpp"
#include "brace/sbw/reference_analysis.hpp"
#include "brace/study/parameters.hpp"
#include "brace/study/sampling.hpp"

namespace brace::study {

/// Outcome of one point: kSuccess (all outputs present), kPartial (some empty: the reason
/// names them), kFailed (the analysis threw: the reason is its message; no outputs).
enum class PointStatus { kSuccess, kPartial, kFailed };
[[nodiscard]] std::string_view to_string(PointStatus s) noexcept;  ///< "success", "partial", "failed"
/// Inverse of to_string; throws ArgumentError for another word.
[[nodiscard]] PointStatus point_status_from_string(std::string_view s);

struct PointResult {
  int index = 0;                               ///< in the sample; -1: the reference (base) point
  std::vector<double> parameters;              ///< the point's values (SI), one per Study::sample.names
  std::vector<std::optional<double>> outputs;  ///< one per Study::outputs
  PointStatus status = PointStatus::kSuccess;
  std::string reason;                 ///< empty on success
  double seconds = 0.0;               ///< wall time of the point (not part of the table)
  long aic_hits = 0, aic_misses = 0;  ///< AIC sets reused / computed by this point
};

/// Response surface requested by a study (fitted over the successful points).
struct SurfaceRequest {
  std::string output;
  int degree = 2;
  bool interactions = true;
};

struct Study {
  std::string name = "study";
  sbw::SbwConfiguration base = sbw::SbwConfiguration::seed_reference();
  sbw::ReferenceOptions options;  ///< analyses: run_trim, run_buckling, run_flutter, cantilever
  Sample sample;
  std::vector<std::string> outputs;       ///< default_outputs() when empty at validate()
  std::optional<double> reference_speed;  ///< V_ref [m/s]
  bool reference_from_base = false;       ///< V_ref from the base point (see the file comment)
  /// Re-size the skins at every point (sbw::size_reference_skins) instead of keeping the base's.
  bool resize_skins = false;
  std::vector<SurfaceRequest> response_surfaces;

  /// Checks sample names (known parameters), outputs (known names; ratios need a V_ref source;
  /// cantilever outputs need options.cantilever), options.validate(), the base's validate()
  /// and each point applied to the base (so a bad point is an error before any work). Throws
  /// ArgumentError naming the point, parameter or output.
  void validate() const;
  /// The settings of point values `x` (one per sample name) applied to base and options.
  [[nodiscard]] PointSettings settings(const std::vector<double>& x) const;
  /// A text that changes whenever the sample, outputs, options or V_ref do (for the journal).
  [[nodiscard]] std::string signature() const;
};

/// The default outputs: flutter speed, frequency, mode and ratio (when a V_ref exists) with and
/// without P Kg, divergence with P Kg, buckling factor, strut force, trim alpha, f1..f4 with P Kg.
[[nodiscard]] std::vector<std::string> default_outputs(bool with_ratio, bool cantilever);

/// Throws ArgumentError naming the output and the known forms (with a suggestion) if `name`
/// is not an output of the file comment.
void check_output_name(std::string_view name);

/// The analysis behind a point: sbw::run_reference_analysis by default; tests substitute cheap
/// functions. Must be thread-safe and deterministic.
using Analysis = std::function<sbw::ReferenceResult(const sbw::SbwConfiguration&, const sbw::ReferenceOptions&)>;
[[nodiscard]] Analysis default_analysis();

/// An output of an analysis result: the value, or empty with why.
struct OutputValue {
  std::optional<double> value;
  std::string missing;  ///< why empty
};
[[nodiscard]] OutputValue extract_output(const sbw::ReferenceResult& r, std::string_view name,
                                         std::optional<double> reference_speed);

/// Evaluates one point: settings(x), the analysis (options.aic_cache = `cache` when given),
/// the outputs. Never throws for a failing analysis: an exception becomes kFailed with its
/// message (brace::Error and std::exception alike).
[[nodiscard]] PointResult evaluate_point(const Study& study, int index, const std::vector<double>& x,
                                         std::optional<double> reference_speed, const Analysis& analysis,
                                         const std::shared_ptr<aero::AicCache>& cache);

}  // namespace brace::study
