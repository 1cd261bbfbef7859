#include "cli_common.hpp"

#include "brace/core/text.hpp"

#include <cctype>
#include <iostream>

#include "brace/io/results.hpp"
#include "builtin_example.hpp"

namespace brace::cli {

namespace {
std::vector<std::string> g_arguments;
}

const std::vector<std::string>& arguments() { return g_arguments; }
void set_arguments(int argc, char** argv) { g_arguments = io::command_line(argc, argv); }

io::StructureInput load_model(const std::string& path) {
  if (path.empty()) return io::read_structure_yaml_string(kBuiltinExample, kBuiltinExampleName);
  return io::read_structure_yaml_file(path);
}

std::string file_safe(const std::string& name) { return brace::file_safe(name); }

void write_results_folder(const std::string& out, const std::string& json_name, nlohmann::json& results,
                          std::vector<std::string>& written, const std::string& model_path,
                          const nlohmann::json& options) {
  nlohmann::json o = options.is_object() ? options : nlohmann::json::object();
  o["output"] = out;
  results["provenance"] = provenance(arguments(), o, model_path);
  io::write_json_atomically(std::filesystem::path(out) / json_name, results);
  written.insert(written.begin(), json_name);
  std::cout << "\nresults written to " << out << "/:";
  for (const auto& w : written) std::cout << " " << w;
  std::cout << "\n";
}

io::AeroInput load_aero(const std::string& path) {
  if (path.empty()) return io::read_aero_yaml_string(kBuiltinExample, kBuiltinExampleName, false);
  return io::read_aero_yaml_file(path, false);
}

std::vector<std::filesystem::path> input_files(const std::string& path) {
  if (path.empty()) return {};
  return {std::filesystem::path(path)};
}

nlohmann::json provenance(const std::vector<std::string>& argv, const nlohmann::json& options,
                          const std::string& model_path) {
  const auto files = input_files(model_path);
  nlohmann::json j = io::make_provenance(argv, options, files).to_json();
  if (model_path.empty()) j["model"] = kBuiltinExampleName, j["model_sha256"] = io::sha256_hex(kBuiltinExample);
  return j;
}

void write_results_folder(const std::string& out, const std::string& json_name, nlohmann::json& results,
                          std::vector<std::string>& written, const std::string& model_path,
                          const nlohmann::json& options, const std::vector<std::filesystem::path>& extra_inputs) {
  nlohmann::json o = options.is_object() ? options : nlohmann::json::object();
  o["output"] = out;
  std::vector<std::filesystem::path> files = input_files(model_path);
  files.insert(files.end(), extra_inputs.begin(), extra_inputs.end());
  nlohmann::json p = io::make_provenance(arguments(), o, files).to_json();
  if (model_path.empty()) p["model"] = kBuiltinExampleName, p["model_sha256"] = io::sha256_hex(kBuiltinExample);
  results["provenance"] = p;
  io::write_json_atomically(std::filesystem::path(out) / json_name, results);
  written.insert(written.begin(), json_name);
  std::cout << "\nresults written to " << out << "/:";
  for (const auto& w : written) std::cout << " " << w;
  std::cout << "\n";
}

}  // namespace brace::cli
