#pragma once
/// \file
/// The study file of `brace study FILE` (docs/studies.md): a base strut-braced wing, the
/// parameters and their sample, the analyses, outputs, reference speed, options of the
/// reference analysis, response surfaces and sensitivities. Quantities take units; bare numbers
/// are SI. Unknown keys, unknown parameter or output names (with suggestions) and bad values
/// are InputErrors with file, line and key, all reported together.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brace/sbw/study_model.hpp"
#include "brace/study/calibration.hpp"
#include "brace/study/sensitivity.hpp"
#include "brace/study/study.hpp"

namespace brace::io {

struct SensitivityRequest {
  std::vector<std::string> outputs;  ///< study outputs to differentiate
  study::FiniteDifferenceOptions options;
};

struct StudyInput {
  study::Study study;  ///< its model is `sbw_model`
  /// The strut-braced wing the file describes (base, analyses, options, resize_skins).
  std::shared_ptr<const sbw::StudyModel> sbw_model;
  std::string base_source = "seed_reference";  ///< "seed_reference", "inline" or the sbw file's path
  std::vector<std::filesystem::path> files;    ///< the study file and the base file (provenance)
  std::optional<SensitivityRequest> sensitivities;
  bool plots = true;
  int threads = 0;  ///< `threads:` of the file (0: all cores); the command line overrides
};

/// Reads a study file; a relative `base` path is relative to the file's folder.
[[nodiscard]] StudyInput read_study_yaml_file(const std::filesystem::path& path);
/// The same from text (`base_dir` resolves a relative base path).
[[nodiscard]] StudyInput read_study_yaml_string(std::string_view text, const std::string& display_name,
                                                const std::filesystem::path& base_dir = {});

/// The calibration file of `brace calibrate FILE` (docs/calibration.md): a base strut-braced wing
/// (as a study's `base`), the reference-analysis `options`, the parameters to identify
/// ({name: {start, bounds: [lower, upper]}}, quantities with units; start defaults to the base's
/// value), the targets ([{output, value, weight, source}]: frequencies in Hz, buckling factors;
/// never a flutter output) and the `solver` settings (max_iterations, step,
/// identifiability_ratio, threads). The model runs trim, modes and (when a buckling target asks)
/// buckling; never flutter.
struct CalibrationInput {
  std::string name = "calibration";
  std::shared_ptr<const sbw::StudyModel> model;
  std::string base_source = "seed_reference";
  std::vector<std::filesystem::path> files;  ///< the file and its base file (provenance)
  std::vector<study::CalibrationParameter> parameters;
  std::vector<study::CalibrationTarget> targets;
  study::CalibrationOptions options;
};
[[nodiscard]] CalibrationInput read_calibration_yaml_file(const std::filesystem::path& path);
[[nodiscard]] CalibrationInput read_calibration_yaml_string(std::string_view text, const std::string& display_name,
                                                            const std::filesystem::path& base_dir = {});

}  // namespace brace::io
