// `brace unsteady MODEL.yaml`: the unsteady aerodynamic matrices of the model's lifting
// surfaces at each reduced frequency of its `aerodynamics.unsteady` section, and the loads and
// generalized aerodynamic forces of its prescribed motions: AIC files (.npy or CSV), GAF and
// coefficient tables (CSV + JSON index with provenance), complex pressures (VTK).
#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "brace/aero/unsteady_method.hpp"
#include "brace/aero/strip_theory.hpp"
#include "brace/aero/unsteady_loads.hpp"
#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/results/results.hpp"
#include "brace/io/results/unsteady_results.hpp"
#include "brace/io/results/vtk.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
namespace fs = std::filesystem;

enum class AicFormat { kNpy, kCsv, kNone };

int run_unsteady(const io::AeroInput& in, const std::string& out, AicFormat format, bool write_vtk,
                 double aic_memory_mib, nlohmann::json& results, std::vector<std::string>& written) {
  if (!in.unsteady)
    throw InputError(SourceLocation{in.source, 0, 0, "aerodynamics.unsteady"},
                     "the aerodynamics section has no 'unsteady' subsection (docs/model-format.md)");
  const io::UnsteadyInput& u = *in.unsteady;
  const geometry::Mesh mesh = io::build_mesh(in);
  aero::UnsteadyOptions opt;
  if (in.reference) {
    opt.reference = *in.reference;
  } else {
    const auto pr = geometry::planform_reference(mesh);
    opt.reference.area = pr.area;
    opt.reference.chord = pr.chord;
    opt.reference.span = pr.span;
  }
  const double refc = u.reference_chord ? *u.reference_chord : opt.reference.chord;
  opt.reference_semichord = 0.5 * refc;
  const std::string method = aero::to_string(u.method);
  std::cout << fmt::format(
      "unsteady aerodynamics ({}): {} panels in {} strips, M {}, REFC {:.6g} m (b = {:.6g} m), {} reduced frequencies, "
      "{} "
      "motions\n  reference: S {:.6g} m^2, c {:.6g} m, b {:.6g} m{}\n",
      method, mesh.n_panel(), mesh.strips.size(), u.mach, refc, opt.reference_semichord, u.reduced_frequencies.size(),
      u.motions.size(), opt.reference.area, opt.reference.chord, opt.reference.span,
      in.reference ? "" : " (from the planform)");
  if (u.method == aero::UnsteadyMethod::kStrip && u.mach > 0.0 && !u.strip.prandtl_glauert)
    std::cout << "  note: strip theory is incompressible; mach enters only with strip.prandtl_glauert: true\n";
  fs::create_directories(fs::path(out));
  if (format != AicFormat::kNone) fs::create_directories(fs::path(out) / "aic");
  io::panels_csv(mesh).write(fs::path(out) / "panels.csv");
  written.push_back("panels.csv");

  nlohmann::json index = nlohmann::json::array();
  const std::size_t nk = u.reduced_frequencies.size();
  auto last = std::chrono::steady_clock::now();
  const aero::FrequencyObserver observer = [&](std::size_t i, double k, const Eigen::MatrixXcd& aic,
                                               const aero::UnsteadyLoads& loads) {
    const auto now = std::chrono::steady_clock::now();
    std::cerr << fmt::format("brace unsteady: k {}/{} = {}: {} x {} matrix, {:.2f} s, {}\n", i + 1, nk, k, aic.rows(),
                             aic.cols(), std::chrono::duration<double>(now - last).count(), to_string(loads.status));
    last = now;
    nlohmann::json e{
        {"k", k}, {"status", std::string(to_string(loads.status))}, {"rows", aic.rows()}, {"cols", aic.cols()}};
    const std::string stem = fmt::format("aic_k{:03d}", i);
    if (format == AicFormat::kNpy) {
      io::write_npy(fs::path(out) / "aic" / (stem + ".npy"), aic);
      e["file"] = "aic/" + stem + ".npy";
    } else if (format == AicFormat::kCsv) {
      io::complex_matrix_csv(aic).write(fs::path(out) / "aic" / (stem + ".csv"));
      e["file"] = "aic/" + stem + ".csv";
    }
    if (e.contains("file")) written.push_back(e["file"].get<std::string>());
    if (write_vtk && loads.status == Status::kSuccess) {
      std::vector<io::VtkField> fields;
      for (const auto& m : loads.motions) {
        fields.push_back({"dcp_" + file_safe(m.name) + "_re", m.delta_cp.real()});
        fields.push_back({"dcp_" + file_safe(m.name) + "_im", m.delta_cp.imag()});
      }
      const std::string vtk = fmt::format("pressure_k{:03d}.vtk", i);
      io::write_mesh_vtk(fs::path(out) / vtk, mesh, fields, mesh.symmetry != geometry::Symmetry::kNone);
      e["vtk"] = vtk;
      written.push_back(vtk);
    }
    index.push_back(e);
  };

  aero::GafSet set;
  if (!aero::has_aic(u.method)) {  // strip theory: loads of the strips, no D(k)
    set = aero::strip_theory_gaf_set(mesh, u.reduced_frequencies, u.motions, opt, u.strip, observer);
  } else {
    aero::UnsteadyAeroOptions ao;
    ao.method = u.method;
    ao.mach = u.mach;
    ao.reference_semichord = opt.reference_semichord;
    ao.integrals = u.integrals;
    // D(k) in sets (the pair geometry once per set), as many matrices per set as the memory budget holds
    const std::size_t chunk = aero::aic_chunk_size(mesh.n_panel(), aic_memory_mib * 1024.0 * 1024.0);
    const double mib = 16.0 * mesh.n_panel() * static_cast<double>(mesh.n_panel()) / (1024.0 * 1024.0);
    std::cout << fmt::format("  influence matrices: {:.1f} MiB each, {} per set (--aic-memory {} MiB)\n", mib,
                             std::min(chunk, nk), aic_memory_mib);
    set = aero::compute_gaf_set(mesh, aero::unsteady_aic_set_provider(mesh, ao), u.reduced_frequencies, u.motions,
                                opt, chunk, observer);
  }

  for (const auto& f : set.frequencies) {
    std::cout << fmt::format("\nk {}: {}\n", f.reduced_frequency, to_string(f.status));
    if (f.status != Status::kSuccess) {
      std::cout << "  " << f.message << "\n";
      continue;
    }
    for (const auto& m : f.motions)
      std::cout << fmt::format("  {:<16} CL {:+.6f} {:+.6f}i   Cm {:+.6f} {:+.6f}i\n", m.name, m.CL.real(), m.CL.imag(),
                               m.Cm.real(), m.Cm.imag());
  }
  if (!set.message.empty() && set.status == Status::kSuccess) std::cout << "\nnote: " << set.message << "\n";
  io::gaf_csv(set).write(fs::path(out) / "gaf.csv");
  io::unsteady_coefficients_csv(set).write(fs::path(out) / "coefficients.csv");
  written.push_back("gaf.csv");
  written.push_back("coefficients.csv");

  nlohmann::json motions = nlohmann::json::array();
  for (std::size_t i = 0; i < u.motions.size(); ++i) {
    const aero::Motion& m = u.motions[i];
    nlohmann::json j{{"name", m.name}, {"type", u.motion_types[i]}};
    if (u.motion_types[i] == "plunge") j["amplitude_m"] = m.amplitude;
    if (u.motion_types[i] == "pitch" || u.motion_types[i] == "control") j["amplitude_rad"] = m.amplitude;
    if (u.motion_types[i] == "pitch") {
      j["axis_point_m"] = {m.axis_point.x(), m.axis_point.y(), m.axis_point.z()};
      j["axis_direction"] = {m.axis_direction.x(), m.axis_direction.y(), m.axis_direction.z()};
    }
    if (u.motion_types[i] == "control") j["control"] = m.control;
    motions.push_back(j);
  }
  results["options"] = {{"method", method},
                        {"mach", u.mach},
                        {"reference_chord_m", refc},
                        {"reference_semichord_m", opt.reference_semichord},
                        {"reduced_frequencies", u.reduced_frequencies},
                        {"aic_memory_mib", aic_memory_mib},
                        {"aic_format", format == AicFormat::kNpy   ? "npy"
                                       : format == AicFormat::kCsv ? "csv"
                                                                   : "none"}};
  if (u.method == aero::UnsteadyMethod::kStrip)
    results["options"]["strip"] = {{"prandtl_glauert", u.strip.prandtl_glauert},
                                   {"lift_slope_factor", u.strip.lift_slope_factor}};
  results["n_panels"] = mesh.n_panel();
  results["n_strips"] = mesh.strips.size();
  results["symmetry"] = mesh.symmetry == geometry::Symmetry::kNone        ? "none"
                        : mesh.symmetry == geometry::Symmetry::kSymmetric ? "symmetric"
                                                                          : "antisymmetric";
  results["reference"] = {
      {"area_m2", opt.reference.area},
      {"chord_m", opt.reference.chord},
      {"span_m", opt.reference.span},
      {"moment_point_m",
       {opt.reference.moment_point.x(), opt.reference.moment_point.y(), opt.reference.moment_point.z()}}};
  results["motions"] = motions;
  results["matrices"] = index;
  results["matrix_convention"] =
      method == "strip"
          ? "strip theory: block-diagonal T (2 n_strip square), [L'_s; M'_s] = T_s [z0_s; z1_s] per strip "
            "(aero/strip_theory.hpp)"
          : "D (n_panel square): D dCp = w/U, rows = receiving panels, columns = sending panels "
            "(panels.csv order; aero/doublet_lattice.hpp, the seed's methods in the same convention)";
  results["gaf"] = io::gaf_set_to_json(set);
  results["status"] = std::string(to_string(set.status));
  results["gaf_csv"] = "gaf.csv";
  results["coefficients_csv"] = "coefficients.csv";
  results["panels_csv"] = "panels.csv";
  return exit_code_of(set.status);
}
}  // namespace

void register_unsteady(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand(
      "unsteady",
      "unsteady aerodynamics: AIC and GAF sets over reduced frequencies for prescribed motions (DLM, the seed's "
      "DLM/DHM/DPM, or strip theory)");
  auto model = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("brace-unsteady");
  auto format = std::make_shared<std::string>("npy");
  auto no_vtk = std::make_shared<bool>(false);
  auto aic_memory = std::make_shared<double>(1024.0);
  sub->add_option("model", *model, "model file with an 'aerodynamics.unsteady' section (docs/model-format.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", *out, "results folder (created if needed)");
  sub->add_option("--format", *format, "format of the influence matrices: npy (NumPy, default), csv, none")
      ->check(CLI::IsMember({"npy", "csv", "none"}));
  sub->add_flag("--no-vtk", *no_vtk, "do not write the complex pressures as VTK");
  sub->add_option("--aic-memory", *aic_memory,
                  "memory for influence matrices computed together [MiB] (default 1024): the k in sets of as many "
                  "N x N complex matrices as fit, the pair geometry once per set")
      ->check(CLI::PositiveNumber);
  sub->callback([model, out, format, no_vtk, aic_memory, &exit_code] {
    check_output_folder(*out, "brace unsteady");
    const io::AeroInput in = io::read_aero_yaml_file(*model);
    std::cout << "brace unsteady: " << (in.name.empty() ? *model : in.name) << "\n";
    nlohmann::json results{{"model", in.name}, {"source", in.source}};
    std::vector<std::string> written;
    const AicFormat f = *format == "csv" ? AicFormat::kCsv : *format == "none" ? AicFormat::kNone : AicFormat::kNpy;
    const int code = run_unsteady(in, *out, f, !*no_vtk, *aic_memory, results, written);
    write_results_folder(*out, "unsteady.json", results, written, *model, results["options"]);
    exit_code = code;
  });
}

}  // namespace brace::cli
