// `brace flutter MODEL.yaml`: flutter (SOL 145-like) of the model's `aeroelastic` section, by
// io::run_flutter_chain (include/brace/io/yaml/flutter_chain.hpp): structure -> modes (optionally
// preloaded, K - P Kg) -> spline transfer -> one AIC set per Mach -> GAF tables -> static
// divergence -> solve_flutter per condition, method and density. This file prints the results
// and writes flutter.json (all branches, crossings, notes, provenance), V-g and V-f tables,
// plots (scripts/plot_flutter.py) and the flutter mode shapes as VTK.
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>

#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/core/text.hpp"
#include "brace/core/timing.hpp"
#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/yaml/aeroelastic_yaml.hpp"
#include "brace/io/yaml/flutter_chain.hpp"
#include "brace/io/results/flutter_results.hpp"
#include "brace/io/results/results.hpp"
#include "brace/io/results/vtk.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
namespace fs = std::filesystem;
using Clock = SteadyClock;


}  // namespace

namespace {

int run_flutter(const std::string& model_path, const std::string& out, bool plots, bool vtk, nlohmann::json& results,
                std::vector<std::string>& written) {
  const auto t_all = Clock::now();
  const io::AeroelasticInput ae = io::read_aeroelastic_yaml_file(model_path);
  const io::AeroInput aero_in = io::read_aero_yaml_file(model_path);
  const bool from_structure = ae.modes.source == io::AeroelasticModesInput::Source::kStructure;
  std::optional<io::StructureInput> st;
  if (from_structure) st = io::read_structure_yaml_file(model_path);
  const geometry::Mesh mesh = io::build_mesh(aero_in);
  const io::FlutterReference reference = io::flutter_reference(ae, aero_in, mesh);
  const double refc = reference.chord, b = reference.semichord;
  std::cout << fmt::format(
      "brace flutter: {}\n  aerodynamics: {} boxes on {} surfaces, GAF by {}, REFC {:.6g} m (b = {:.6g} m), "
      "{} reduced frequencies {:g}..{:g}, Mach {}\n",
      aero_in.name.empty() ? model_path : aero_in.name, mesh.n_panel(), mesh.surface_names.size(),
      aero::to_string(ae.gaf.method), refc, b, ae.gaf.reduced_frequencies.size(), ae.gaf.reduced_frequencies.front(),
      ae.gaf.reduced_frequencies.back(), fmt::join(ae.gaf.mach_numbers, ", "));

  // modes -> splines -> modal model -> GAF per Mach -> divergence -> flutter solves (progress on stderr)
  const io::FlutterChainInput input{model_path, &ae, &aero_in, &mesh, st ? &*st : nullptr};
  const io::FlutterChainResult run =
      io::run_flutter_chain(input, [](const std::string& line) { std::cerr << "brace flutter: " << line << "\n"; });
  const aeroelastic::ModalModel& mm = run.modal_model;
  const std::vector<int>& mode_numbers = run.mode_numbers;

  // the modes
  nlohmann::json jmodes;
  if (from_structure) {
    const structure::ModesResult& modes = *run.modes;
    const structure::ModesOptions& mo = ae.modes.options;
    const int n_got = static_cast<int>(modes.omega_squared.size());
    jmodes = {{"source", "structure"},
              {"method", modes.method},
              {"n_computed", n_got},
              {"preload", mo.preload_case},
              {"preload_factor", mo.preload_factor},
              {"all_frequencies_hz", std::vector<double>(modes.frequency_hz.data(), modes.frequency_hz.data() + n_got)},
              {"splines", run.spline_names}};
  } else {
    jmodes = {{"source", "points"},
              {"file", ae.modes.file.string()},
              {"columns", ae.modes.mode_columns},
              {"n_points", ae.modes.points.points.size()}};
  }
  jmodes["modes"] = mode_numbers;
  jmodes["frequencies_hz"] =
      std::vector<double>(mm.frequency_hz.data(), mm.frequency_hz.data() + mm.frequency_hz.size());
  std::cout << fmt::format("  modes ({}):", from_structure ? "structure" : ae.modes.file.filename().string());
  for (Eigen::Index i = 0; i < mm.frequency_hz.size(); ++i)
    std::cout << fmt::format(" {}: {:.5g} Hz;", mode_numbers[static_cast<std::size_t>(i)], mm.frequency_hz[i]);
  std::cout << "\n";
  for (const std::string& n : run.notes) std::cout << "  note: " << n << "\n";

  // divergence per Mach
  int worst = kExitSuccess;
  nlohmann::json jdiv = nlohmann::json::array();
  if (ae.divergence) {
    std::cout << "\ndivergence (K u = q Q(0) u):\n";
    for (const io::FlutterChainDivergence& dv : run.divergence) {
      const aeroelastic::DivergenceResult& d = dv.result;
      jdiv.push_back(io::divergence_to_json(d, dv.mach, dv.densities));
      if (d.dynamic_pressures.empty()) {
        std::cout << fmt::format("  M {}: no divergence ({})\n", dv.mach, d.message);
      } else {
        std::cout << fmt::format("  M {}: q_D = {:.6g} Pa", dv.mach, d.dynamic_pressures.front());
        for (double r : dv.densities) std::cout << fmt::format("; V_D = {:.6g} m/s at rho {:.6g}", d.speed(r), r);
        std::cout << "\n";
      }
    }
  }

  // flutter cases
  fs::create_directories(fs::path(out));
  nlohmann::json jcases = nlohmann::json::array();
  for (const io::FlutterCase& fc : run.cases) {
    const aeroelastic::FlutterResult& r = fc.result;
    worst = std::max(worst, exit_code_of(r.status));
    std::cout << fmt::format("\ncondition '{}', {}, M {}, {}:\n  {}\n", fc.condition,
                             aeroelastic::to_string(fc.method), fc.mach, io::describe_atmosphere(fc), r.report());
    nlohmann::json jc = io::flutter_case_to_json(fc);
    nlohmann::json jx = jc["crossings"];
    for (std::size_t ix = 0; ix < r.crossings.size(); ++ix) {
      const aeroelastic::FlutterCrossing& x = r.crossings[ix];
      std::string line =
          fmt::format("  {}: branch {} (mode {}) at V = {:.6g} m/s (EAS {:.6g} m/s), rho {:.6g} kg/m^3",
                      aeroelastic::to_string(x.kind), x.branch + 1,
                      mode_numbers[static_cast<std::size_t>(r.branches[x.branch].mode)], x.velocity, x.eas, x.density);
      if (x.kind != aeroelastic::FlutterCrossing::Kind::kDivergence)
        line += fmt::format(", f = {:.6g} Hz ({:.6g} rad/s), k = {:.6g}", x.frequency_hz,
                            2.0 * std::numbers::pi * x.frequency_hz, x.reduced_frequency);
      if (fc.matched && x.density >= 0.0880347 && x.density <= 1.28489)
        line += fmt::format(", ISA altitude {:.6g} m", aeroelastic::altitude_from_density(x.density).value);
      std::cout << line << "\n";
      if (vtk && x.kind == aeroelastic::FlutterCrossing::Kind::kFlutter) {
        const Eigen::VectorXcd q = io::crossing_shape(r, x);
        const std::string stem = fmt::format("mode_{}_{}", fc.tag, ix + 1);
        const std::string title =
            fmt::format("brace flutter mode: {} at V = {:.6g} m/s, f = {:.6g} Hz", fc.tag, x.velocity, x.frequency_hz);
        const io::FlutterModeShapeFiles files = io::write_flutter_mode_vtk(out, stem, title, input, run, q);
        for (const auto& [key, file] : {std::pair{"structure_vtk", files.structure_vtk},
                                        std::pair{"points_vtk", files.points_vtk}, std::pair{"aero_vtk", files.aero_vtk}})
          if (!file.empty()) {
            written.push_back(file);
            jx[ix][key] = file;
          }
        jx[ix]["modal_participation_re"] = std::vector<double>(q.size());
        jx[ix]["modal_participation_im"] = std::vector<double>(q.size());
        for (Eigen::Index k = 0; k < q.size(); ++k)
          jx[ix]["modal_participation_re"][k] = q[k].real(), jx[ix]["modal_participation_im"][k] = q[k].imag();
      }
    }
    jc["crossings"] = jx;
    if (r.crossings.empty()) std::cout << "  " << r.message << "\n";
    for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
    const std::string vg = "vg_" + fc.tag + ".csv", vf = "vf_" + fc.tag + ".csv";
    io::vg_csv(r).write(fs::path(out) / vg);
    io::vf_csv(r).write(fs::path(out) / vf);
    written.push_back(vg);
    written.push_back(vf);
    jc["vg_csv"] = vg;
    jc["vf_csv"] = vf;
    jcases.push_back(jc);
  }

  results["modes"] = jmodes;
  results["gaf"] = {{"method", aero::to_string(ae.gaf.method)},
                    {"reference_chord_m", refc},
                    {"reference_semichord_m", b},
                    {"mach_numbers", ae.gaf.mach_numbers},
                    {"reduced_frequencies", ae.gaf.reduced_frequencies},
                    {"n_boxes", mesh.n_panel()}};
  results["structural_damping"] = {{"frequencies_hz", ae.damping.frequency_hz}, {"g", ae.damping.g}};
  results["divergence"] = jdiv;
  results["cases"] = jcases;
  int n_flutter = 0;
  for (const auto& jc : jcases)
    for (const auto& x : jc["crossings"]) n_flutter += x["kind"] == "flutter" ? 1 : 0;
  results["status"] = worst == kExitSuccess ? "success" : "see cases";
  results["summary"] = fmt::format("{} solves, {} flutter crossings", run.cases.size(), n_flutter);
  if (plots) {
    // the plot script reads the complete JSON: write it once now (provenance added later)
    io::write_json_atomically(fs::path(out) / "flutter.json", results);
    for (const std::string& f : make_plots(fs::path(out) / "flutter.json", fs::path(out), "brace flutter"))
      written.push_back(f);
  }
  std::cerr << fmt::format("brace flutter: done in {:.2f} s\n", seconds_since(t_all));
  return worst;
}
}  // namespace

void register_flutter(CLI::App& app, int& exit_code) {
  auto* sub =
      app.add_subcommand("flutter",
                         "flutter (V-g, V-f, crossings, mode shapes) and divergence of the model's 'aeroelastic' "
                         "section: modes, splines, GAF by DLM/strip/seed methods, PK, K, KE, p");
  auto model = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("brace-flutter");
  auto no_plots = std::make_shared<bool>(false);
  auto no_vtk = std::make_shared<bool>(false);
  sub->add_option("model", *model, "model file with 'aerodynamics' and 'aeroelastic' sections (docs/model-format.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", *out, "results folder (created if needed)");
  sub->add_flag("--no-plots", *no_plots, "do not run scripts/plot_flutter.py (python3 + matplotlib) for the V-g plots");
  sub->add_flag("--no-vtk", *no_vtk, "do not write the flutter mode shapes as VTK");
  sub->callback([model, out, no_plots, no_vtk, &exit_code] {
    check_output_folder(*out, "brace flutter");
    nlohmann::json results{{"model", *model}};
    std::vector<std::string> written;
    const int code = run_flutter(*model, *out, !*no_plots, !*no_vtk, results, written);
    nlohmann::json options{{"plots", !*no_plots}, {"vtk", !*no_vtk}, {"gaf", results["gaf"]}};
    std::vector<std::filesystem::path> extra;
    if (results["modes"].value("source", "") == "points") extra.push_back(results["modes"]["file"].get<std::string>());
    write_results_folder(*out, "flutter.json", results, written, *model, options, extra);
    exit_code = code;
  });
}

}  // namespace brace::cli
