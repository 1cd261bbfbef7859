#include "cli_common.hpp"

#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>

#include "brace/core/text.hpp"
#include "brace/core/timing.hpp"
#include "brace/io/results/results.hpp"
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


void write_results_folder(const std::string& out, const std::string& json_name, nlohmann::json& results,
                          std::vector<std::string>& written, const std::string& model_path,
                          const nlohmann::json& options) {
  nlohmann::json o = options.is_object() ? options : nlohmann::json::object();
  o["output"] = out;
  results["provenance"] = provenance(arguments(), o, model_path);
  io::write_json_atomically(std::filesystem::path(out) / json_name, results);
  written.insert(written.begin(), json_name);
  std::cout << "\n";
  finish_results_folder(out, written);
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
  std::cout << "\n";
  finish_results_folder(out, written);
}

namespace fs = std::filesystem;

// The plotting script: next to the executable's install prefix, in the source tree, or in the
// working directory's scripts folder.
std::filesystem::path find_plot_script(const std::string& name) {
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path().parent_path() / "share" / "brace" / name);
    candidates.push_back(exe.parent_path() / name);
  }
#ifdef BRACE_SOURCE_DIR
  candidates.push_back(fs::path(BRACE_SOURCE_DIR) / "scripts" / name);
#endif
  candidates.push_back(fs::path("scripts") / name);
  for (const auto& c : candidates)
    if (fs::exists(c, ec)) return c;
  return {};
}


// Runs the plot script; returns the PNG files it reports (one per line on stdout).
std::vector<std::string> make_plots(const std::filesystem::path& json, const std::filesystem::path& out,
                                    const std::string& who, const std::string& script_name) {
  const fs::path python = "/usr/bin/python3";
  std::error_code ec;
  if (!fs::exists(python, ec)) {
    std::cerr << who + ": no plots: /usr/bin/python3 not found (the tables are written; --no-plots silences this)\n";
    return {};
  }
  const fs::path script = find_plot_script(script_name);
  if (script.empty()) {
    std::cerr << who + ": no plots: scripts/" + script_name +
                     " not found next to the executable, in the install prefix (share/brace) or in the source tree\n";
    return {};
  }
  const std::string cmd = shell_quote(python.string()) + " " + shell_quote(script.string()) + " " +
                          shell_quote(json.string()) + " " + shell_quote(out.string());
  const Stopwatch watch;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) {
    std::cerr << who + ": no plots: could not start " << cmd << "\n";
    return {};
  }
  std::vector<std::string> files;
  std::string line;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe) != nullptr) {
    line += buf;
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      if (!line.empty()) files.push_back(line);
      line.clear();
    }
  }
  const int rc = pclose(pipe);
  if (rc != 0) {
    std::cerr << who + ": no plots: " << script.string() << " failed (exit " << (WIFEXITED(rc) ? WEXITSTATUS(rc) : rc)
              << "; see its message above; matplotlib missing? apt-get install python3-matplotlib)\n";
    return {};
  }
  std::cerr << fmt::format("{}: {} plots in {:.2f} s\n", who, files.size(), watch.seconds());
  return files;
}

namespace {

std::string reason(const std::error_code& ec) { return ec ? ec.message() : std::string("unknown reason"); }

// Makes and removes a probe in `dir` (an existing folder): a subfolder when `folder`, else a file.
void probe(const fs::path& dir, bool folder, const std::string& who, const fs::path& target) {
  const fs::path p = dir / (".brace-write-check-" + std::to_string(::getpid()));
  std::error_code ec;
  if (folder) {
    if (!fs::create_directory(p, ec))
      throw OutputError(who + ": cannot write results to " + target.string() + ": cannot create a folder in " +
                        dir.string() + " (" + reason(ec) + ")");
    fs::remove(p, ec);
    return;
  }
  std::FILE* f = std::fopen(p.c_str(), "w");
  if (f == nullptr)
    throw OutputError(who + ": cannot write results to " + target.string() + ": cannot create a file in " +
                      dir.string() + " (" + std::strerror(errno) + ")");
  std::fclose(f);
  fs::remove(p, ec);
}

}  // namespace

void check_output_folder(const fs::path& dir, const std::string& who) {
  std::error_code ec;
  const fs::path target = dir.empty() ? fs::path(".") : dir;
  if (fs::exists(target, ec)) {
    if (!fs::is_directory(target, ec))
      throw OutputError(who + ": cannot write results to " + target.string() + ": it is a file, not a folder");
    probe(target, false, who, target);
    // the folder is about to change: an earlier run's manifest no longer describes it
    fs::remove(target / "manifest.json", ec);
    return;
  }
  fs::path up = fs::absolute(target, ec).parent_path();
  while (!up.empty() && !fs::exists(up, ec) && up != up.root_path()) up = up.parent_path();
  if (!fs::is_directory(up, ec))
    throw OutputError(who + ": cannot write results to " + target.string() + ": " + up.string() +
                      " is a file, not a folder");
  probe(up, true, who, target);
}

void finish_results_folder(const fs::path& dir, const std::vector<std::string>& written) {
  nlohmann::json files = nlohmann::json::array();
  std::string shown;
  for (const auto& w : written) {
    fs::path p(w);
    std::error_code ec;
    const fs::path rel = p.is_absolute() || p.parent_path() == dir ? fs::relative(p, dir, ec) : p;
    const fs::path name = ec || rel.empty() ? p.filename() : rel;
    shown += " " + name.string();
    const fs::path full = dir / name;
    std::ifstream f(full, std::ios::binary);
    if (!f) continue;  // a plot script may report a file it then failed to write
    std::ostringstream bytes;
    bytes << f.rdbuf();
    const std::string b = bytes.str();
    files.push_back({{"name", name.string()}, {"bytes", b.size()}, {"sha256", io::sha256_hex(b)}});
  }
  nlohmann::json m{{"brace_manifest", 1}, {"complete", true}, {"command", arguments()}, {"files", files}};
  io::write_json_atomically(dir / "manifest.json", m);
  std::cout << "results written to " << dir.string() << "/:" << shown << " manifest.json\n";
}

void check_output_file(const fs::path& file, const std::string& who) {
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw OutputError(who + ": cannot write " + file.string() + ": it is a folder");
  check_output_folder(file.parent_path(), who);
}

}  // namespace brace::cli
