// `brace calibrate FILE`: model updating of the strut-braced wing to structural data
// (docs/calibration.md; study/calibration.hpp).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "brace/core/text.hpp"
#include "brace/io/results/results.hpp"
#include "brace/io/yaml/sbw_yaml.hpp"
#include "brace/io/yaml/study_yaml.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
namespace fs = std::filesystem;

struct Args {
  std::string file, out;
  int threads = 0;
  bool quiet = false;
};

nlohmann::json result_json(const io::CalibrationInput& in, const study::CalibrationResult& r) {
  nlohmann::json ps = nlohmann::json::array();
  for (std::size_t j = 0; j < r.parameters.size(); ++j)
    ps.push_back({{"name", r.parameters[j].name},
                  {"start", r.parameters[j].start},
                  {"lower", r.parameters[j].lower},
                  {"upper", r.parameters[j].upper},
                  {"value", r.values[j]},
                  {"at_bound", static_cast<bool>(r.at_bound[j])},
                  {"identified", static_cast<bool>(r.identified[j])}});
  nlohmann::json ts = nlohmann::json::array();
  for (std::size_t i = 0; i < r.targets.size(); ++i)
    ts.push_back({{"output", r.targets[i].output},
                  {"value", r.targets[i].value},
                  {"weight", r.targets[i].weight},
                  {"source", r.targets[i].source},
                  {"start", r.initial_outputs[i]},
                  {"fit", r.final_outputs[i]},
                  {"relative_residual", r.residuals[i] / r.targets[i].weight}});
  std::vector<double> sv(r.singular_values.data(), r.singular_values.data() + r.singular_values.size());
  nlohmann::json vectors = nlohmann::json::array();
  for (Eigen::Index k = 0; k < r.singular_vectors.cols(); ++k) {
    std::vector<double> v(r.singular_vectors.rows());
    for (Eigen::Index j = 0; j < r.singular_vectors.rows(); ++j) v[j] = r.singular_vectors(j, k);
    vectors.push_back(v);
  }
  return {{"name", in.name},
          {"status", std::string(to_string(r.status))},
          {"message", r.message},
          {"parameters", ps},
          {"targets", ts},
          {"initial_cost", r.initial_cost},
          {"final_cost", r.final_cost},
          {"iterations", r.iterations},
          {"evaluations", r.evaluations},
          {"seconds", r.seconds},
          {"singular_values", sv},
          {"singular_vectors", vectors},
          {"solver_report", r.solver_report}};
}

int run(const Args& a) {
  io::CalibrationInput in = io::read_calibration_yaml_file(a.file);
  const fs::path dir = a.out.empty() ? fs::path("brace-calibrate-" + file_safe(in.name)) : fs::path(a.out);
  check_output_folder(dir, "brace calibrate");  // before any evaluation
  study::CalibrationOptions o = in.options;
  if (a.threads > 0) o.threads = a.threads;
  if (!a.quiet) {
    std::cerr << fmt::format("brace calibrate: '{}': {} parameters, {} targets, base {}\n", in.name,
                             in.parameters.size(), in.targets.size(), in.base_source);
    o.progress = [](const std::string& s) { std::cerr << "  " << s << "\n"; };
  }
  const study::CalibrationResult r = study::calibrate(*in.model, in.parameters, in.targets, o);
  std::cout << r.report();

  // the calibrated configuration: the base with the identified values
  std::vector<std::string> names;
  for (const auto& p : r.parameters) names.push_back(p.name);
  const sbw::PointSettings s = in.model->settings(names, r.values);
  fs::create_directories(dir);
  nlohmann::json opts{{"output", dir.string()},
                      {"base", in.base_source},
                      {"threads", o.threads},
                      {"max_iterations", o.max_iterations},
                      {"step", o.step}};
  nlohmann::json j = result_json(in, r);
  j["provenance"] = io::make_provenance(arguments(), opts, in.files).to_json();
  io::write_json_atomically(dir / "calibration.json", j);
  std::string yaml = "# The strut-braced wing calibrated by `brace calibrate " + a.file + "` (" +
                     std::string(to_string(r.status)) + ": " + r.message + ").\n# Identified:";
  for (std::size_t k = 0; k < names.size(); ++k) yaml += fmt::format(" {} = {:.8g};", names[k], r.values[k]);
  yaml += "\n" + io::sbw_to_yaml(s.config);
  io::write_text_atomically(dir / "calibrated.yaml", yaml);
  std::cout << "\n";
  finish_results_folder(dir, {"calibration.json", "calibrated.yaml"});
  return exit_code_of(r.status);
}

}  // namespace

void register_calibrate(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand(
      "calibrate",
      "model updating of the strut-braced wing to structural data (docs/calibration.md): named parameters with "
      "bounds identified from target frequencies and buckling factors by bounded least squares (Ceres); "
      "residuals, identifiability, the calibrated configuration as YAML");
  auto args = std::make_shared<Args>();
  sub->add_option("file", args->file, "calibration file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", args->out, "results folder (default brace-calibrate-<name>)");
  sub->add_option("--threads", args->threads, "parallel evaluations (default: the file's, else all cores)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--quiet", args->quiet, "no progress output");
  sub->callback([args, &exit_code] { exit_code = run(*args); });
}

}  // namespace brace::cli
