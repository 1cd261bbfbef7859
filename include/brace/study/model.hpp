#pragma once
/// \file
/// The parameterised model a study varies (issue "one aeroelastic chain": study knows no
/// aircraft). A model names its parameters (with SI units) and its outputs, checks a point
/// before any work, evaluates a point to output values, and gives a signature for the journal.
/// The strut-braced wing implements it in sbw (brace/sbw/study_model.hpp); the study layer
/// (study.hpp, runner.hpp, sensitivity.hpp, results.hpp) sees only this interface.
///
/// Contract of an implementation:
///  - parameters(): a stable list; values are SI, booleans 0 / 1, integers whole numbers.
///  - evaluate(): thread-safe and deterministic (the runner calls it from several threads and
///    the table must be bit-identical for any thread or rank count); it may throw (the point is
///    then recorded as failed with the message); an output it cannot give is empty with the
///    reason, never NaN.
///  - the AIC cache, when given, is shared by concurrent evaluations (aero::AicCache is).

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brace/aero/unsteady_method.hpp"

namespace brace::study {

enum class ParameterKind { kReal, kInteger, kBoolean };

struct ParameterInfo {
  std::string name;         ///< e.g. "strut.junction.span_fraction"
  std::string unit;         ///< SI unit of the value ("m", "kg", "1", "rad")
  std::string description;  ///< what it sets
  ParameterKind kind = ParameterKind::kReal;
};

/// An output of one evaluation: the value, or empty with why.
struct OutputValue {
  std::optional<double> value;
  std::string missing;  ///< why empty
};

/// What one evaluation returns.
struct ModelEvaluation {
  std::vector<OutputValue> outputs;   ///< one per requested output, in order
  long aic_hits = 0, aic_misses = 0;  ///< AIC sets reused / computed by this evaluation
};

class ParameterisedModel {
 public:
  virtual ~ParameterisedModel() = default;

  /// The model's parameters, in a stable order.
  [[nodiscard]] virtual const std::vector<ParameterInfo>& parameters() const = 0;
  /// The base value of `name` [SI]; nullopt when the model derives it (e.g. an unset option).
  /// Throws ArgumentError for an unknown name.
  [[nodiscard]] virtual std::optional<double> base_value(std::string_view name) const = 0;

  /// Throws ArgumentError naming `name` and the known outputs (with a suggestion) when `name`
  /// is not an output of the model.
  virtual void check_output(std::string_view name) const = 0;
  /// Empty when the model, with its options, computes output `name`; else why not ("needs the
  /// 'cantilever' analysis"). `name` has passed check_output.
  [[nodiscard]] virtual std::string unavailable(std::string_view name) const = 0;
  /// True when output `name` is a ratio to the study's reference speed V_ref.
  [[nodiscard]] virtual bool needs_reference_speed(std::string_view name) const = 0;
  /// True for an aeroelastic answer (a flutter or divergence speed, ...): never a calibration
  /// target (calibration.hpp). The default: no output is.
  [[nodiscard]] virtual bool is_aeroelastic_output(std::string_view /*name*/) const { return false; }
  /// The SI unit of output `name` ("Hz", "m/s", "N", "rad", "m", "1" = dimensionless), so that
  /// input files may give target values with units. The default: "1".
  [[nodiscard]] virtual std::string output_unit(std::string_view /*name*/) const { return "1"; }
  /// The outputs recorded when a study names none (`with_ratio`: a V_ref exists).
  [[nodiscard]] virtual std::vector<std::string> default_outputs(bool with_ratio) const = 0;
  /// The output of the base point that gives V_ref when a study takes it from the base.
  [[nodiscard]] virtual std::string reference_output() const = 0;

  /// Checks the base model and its options; throws ArgumentError.
  virtual void validate() const = 0;
  /// Checks the point `values` (one per `names`) applied to the base; throws ArgumentError
  /// naming the rule broken (the study adds the point).
  virtual void check_point(const std::vector<std::string>& names, const std::vector<double>& values) const = 0;
  /// Evaluates the point (empty `names`: the base) and returns `outputs` in order; ratios use
  /// `reference_speed`. `cache` (may be null) is shared by concurrent evaluations.
  [[nodiscard]] virtual ModelEvaluation evaluate(const std::vector<std::string>& names,
                                                 const std::vector<double>& values,
                                                 const std::vector<std::string>& outputs,
                                                 std::optional<double> reference_speed,
                                                 const std::shared_ptr<aero::AicCache>& cache) const = 0;
  /// A text that changes whenever the base model or its options do (the study journal).
  [[nodiscard]] virtual std::string signature() const = 0;
};

/// The entry of `name` in `parameters` (a model's parameters()). Throws ArgumentError "unknown
/// study parameter 'x' (did you mean 'y'?); known parameters: ..." listing every name.
[[nodiscard]] const ParameterInfo& find_parameter(const std::vector<ParameterInfo>& parameters, std::string_view name);

/// Checks `value` against the kind of `info`: finite; a boolean 0 or 1; an integer whole.
/// Throws ArgumentError naming the parameter.
void check_parameter_value(const ParameterInfo& info, double value);

/// The candidate nearest to `word` by edit distance (insertions, deletions, substitutions,
/// adjacent transpositions, ASCII case ignored), or nullopt when none is within
/// max(2, |word| / 3) edits.
[[nodiscard]] std::optional<std::string> nearest_name(std::string_view word,
                                                      const std::vector<std::string>& candidates);

}  // namespace brace::study
