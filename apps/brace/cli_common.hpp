#pragma once
// Shared pieces of the brace subcommands: exit codes, model loading, output files.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "brace/core/status.hpp"
#include "brace/core/text.hpp"
#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/yaml/structure_yaml.hpp"

namespace brace::cli {

/// Exit codes (docs/cli.md). Numerical statuses use brace::exit_code(Status): 3-7.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitUsage = 1;
inline constexpr int kExitInput = 2;
inline constexpr int kExitOutput = 8;
inline constexpr int kExitInternal = 10;
inline int exit_code_of(Status s) { return brace::exit_code(s); }

/// An output location that cannot be written (exit code 8): the message names the path and why.
class OutputError : public Error {
 public:
  explicit OutputError(const std::string& what) : Error(what) {}
};
/// Checks, before any computation, that the folder `dir` can hold results: it is a folder (or
/// can be created: the nearest existing ancestor is a folder where a subfolder can be made) and
/// a file can be written in it. Creates nothing that stays. Throws OutputError ("brace run:
/// cannot write results to /proc/x: ...") otherwise. `who` opens the message.
void check_output_folder(const std::filesystem::path& dir, const std::string& who);
/// Issue 19 item 7: a results folder is complete when its manifest.json, written last, lists
/// every file of the run with its size and SHA-256 ({brace_manifest: 1, complete: true,
/// command, files: [{name, bytes, sha256}]}). check_output_folder removes a manifest left by an
/// earlier run, so an interrupted run leaves a folder without one. Prints "results written to
/// DIR/: files" and writes the manifest; `written` are names in `dir` (or paths inside it).
void finish_results_folder(const std::filesystem::path& dir, const std::vector<std::string>& written);
/// The same for a file to be written: its folder, and the file itself is not a folder.
void check_output_file(const std::filesystem::path& file, const std::string& who);

/// Reads the model file, or the built-in example when `path` is empty.
io::StructureInput load_model(const std::string& path);
/// Paths of the input files of a run (for provenance): none for the built-in example.
std::vector<std::filesystem::path> input_files(const std::string& path);

/// The provenance block for a results file.
nlohmann::json provenance(const std::vector<std::string>& argv, const nlohmann::json& options,
                          const std::string& model_path);

/// The arguments of this process (set by main).
const std::vector<std::string>& arguments();
void set_arguments(int argc, char** argv);

/// Registration of the subcommands; each returns a callback that yields the exit code.
void register_run(CLI::App& app, int& exit_code);
void register_structure_commands(CLI::App& app, int& exit_code);
void register_vlm(CLI::App& app, int& exit_code);
void register_unsteady(CLI::App& app, int& exit_code);
void register_flutter(CLI::App& app, int& exit_code);
void register_nastran(CLI::App& app, int& exit_code);
void register_export_nastran(CLI::App& app, int& exit_code);
void register_sbw(CLI::App& app, int& exit_code);
void register_study(CLI::App& app, int& exit_code);     // cmd_study.cpp (when built)
void register_envelope(CLI::App& app, int& exit_code);  // cmd_envelope.cpp (when built)
void register_calibrate(CLI::App& app, int& exit_code);  // cmd_calibrate.cpp (when built)
}  // namespace brace::cli
#include "brace/sbw/reference_analysis.hpp"
namespace brace::cli {
/// The strut-braced wing reference analysis (brace sbw, and brace run without a model): prints
/// the report; with `out`, writes results.json (provenance), flutter.json and the V-g/V-f plots.
/// Returns the exit code (6 when no flutter crossing is found with the preload).
int run_sbw_reference(const sbw::SbwConfiguration& config, const sbw::ReferenceOptions& options, const std::string& out,
                      bool plots, const std::string& model_path = "");

/// Runs /usr/bin/python3 SCRIPT JSON OUT with a plot script of scripts/ (plot_flutter.py: brace
/// flutter's "cases" or brace nastran's "flutter" layout; plot_study.py; plot_envelope.py),
/// found next to the executable, in <prefix>/share/brace or in the source tree; returns the
/// files it reports (one per line on stdout). Problems (no python, no script, no matplotlib)
/// are printed to stderr prefixed by `who`, never thrown: plots are optional.
std::vector<std::string> make_plots(const std::filesystem::path& json, const std::filesystem::path& out,
                                    const std::string& who, const std::string& script_name = "plot_flutter.py");

/// Runs the VLM on every condition of `in`, prints the coefficients, writes the strip CSVs
/// (and the VTK mesh) into `out`, fills `results`; returns the exit code of the worst status.
int run_vlm(const io::AeroInput& in, const std::string& out, bool write_vtk, nlohmann::json& results,
            std::vector<std::string>& written);
/// Adds provenance to `results` (its options: {"output": out} merged with `options`), writes it
/// atomically as out/json_name (listed first in `written`) and prints where every file went.
void write_results_folder(const std::string& out, const std::string& json_name, nlohmann::json& results,
                          std::vector<std::string>& written, const std::string& model_path,
                          const nlohmann::json& options = nlohmann::json::object());

/// As above, with more input files (e.g. a CSV the model names) fingerprinted in the provenance.
void write_results_folder(const std::string& out, const std::string& json_name, nlohmann::json& results,
                          std::vector<std::string>& written, const std::string& model_path,
                          const nlohmann::json& options, const std::vector<std::filesystem::path>& extra_inputs);

/// The aerodynamics section of the model file (or of the built-in example), if any.
io::AeroInput load_aero(const std::string& path);

}  // namespace brace::cli
