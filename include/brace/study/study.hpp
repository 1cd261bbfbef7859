#pragma once
/// \file
/// A design study (issue 9): a parameterised model (model.hpp: the strut-braced wing of
/// brace/sbw/study_model.hpp, or any other implementation), a sample of its named parameters
/// (sampling.hpp), the outputs to record, and what the runner (runner.hpp) needs to evaluate
/// one point. The model names the parameters and outputs and their units; this layer knows no
/// aircraft.
///
/// V_ref (the reference speed of ratio outputs): `reference_speed` if given, else with
/// `reference_from_base` the model's reference_output() at the base (computed once, as point
/// -1).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brace/study/model.hpp"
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
  /// The model the study varies (required; validate() says so when it is missing).
  std::shared_ptr<const ParameterisedModel> model;
  Sample sample;
  std::vector<std::string> outputs;       ///< model->default_outputs() when empty
  std::optional<double> reference_speed;  ///< V_ref [m/s]
  bool reference_from_base = false;       ///< V_ref from the base point (see the file comment)
  std::vector<SurfaceRequest> response_surfaces;

  /// Checks the model is set, sample names (the model's parameters), outputs (the model's; ratios
  /// need a V_ref source; outputs the model's options cannot give), the model's validate() and
  /// each point applied to the base (so a bad point is an error before any work). Throws
  /// ArgumentError naming the point, parameter or output.
  void validate() const;
  /// The model; throws ArgumentError when none is set.
  [[nodiscard]] const ParameterisedModel& the_model() const;
  /// A text that changes whenever the sample, outputs, V_ref or the model do (for the journal).
  [[nodiscard]] std::string signature() const;
};

/// The outputs the study records: Study::outputs, or the model's default_outputs().
[[nodiscard]] std::vector<std::string> resolved_outputs(const Study& study);

/// Evaluates one point (index -1 with empty `x`: the base, recording the model's
/// reference_output()): the model's evaluate with `cache` (may be null), non-finite values made
/// empty. Never throws for a failing model: an exception becomes kFailed with its message
/// (brace::Error and std::exception alike).
[[nodiscard]] PointResult evaluate_point(const Study& study, int index, const std::vector<double>& x,
                                         std::optional<double> reference_speed,
                                         const std::shared_ptr<aero::AicCache>& cache);

}  // namespace brace::study
