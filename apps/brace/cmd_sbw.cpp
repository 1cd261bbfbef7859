// brace sbw: the strut-braced wing's reference analysis on the built-in aircraft (seed Table
// 2.1 with the choices of docs/sbw-reference.md): model, trim with the slack strut, buckling
// margin, modes and flutter with and without the compressive force, the strutless wing.
#include <fmt/format.h>
#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "brace/io/results/flutter_results.hpp"
#include "brace/io/results/results.hpp"
#include "brace/io/results/structure_results.hpp"
#include "brace/io/results/vtk.hpp"
#include "brace/sbw/reference_analysis.hpp"
#include "brace/structure/assembly.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
namespace fs = std::filesystem;

// The reference analysis is a report: it succeeds when its stages ran. No hard flutter up to the
// end of the sweep is an answer (its line says so, humps listed), not a failure; a stage that
// could not run (no trim, no modes, a flutter case not solved) gives its status's code.
int reference_exit_code(const sbw::ReferenceResult& r) {
  int code = kExitSuccess;
  if (r.trim.status != Status::kSuccess) code = std::max(code, exit_code_of(r.trim.status));
  const sbw::FlutterCase& c = r.with_preload;
  if (c.modes.status != Status::kSuccess) code = std::max(code, exit_code_of(c.modes.status));
  if (c.pk.branches.empty())
    code = std::max(code, exit_code_of(c.pk.status == Status::kSuccess ? Status::kNoSolution : c.pk.status));
  return code;
}

nlohmann::json case_json(const sbw::FlutterCase& c) {
  nlohmann::json j{{"label", c.label},
                   {"mach", c.mach},
                   {"mach_iterations", c.mach_iterations},
                   {"mach_limited", c.mach_limited},
                   {"status", std::string(to_string(c.pk.status))},
                   {"message", c.pk.message}};
  nlohmann::json history = nlohmann::json::array();
  for (const auto& [m, x] : c.mach_history) history.push_back({{"mach", m}, {"flutter_mach", x}});
  j["mach_history"] = history;
  std::vector<double> f(c.modes.frequency_hz.data(), c.modes.frequency_hz.data() + c.modes.frequency_hz.size());
  j["frequencies_hz"] = f;
  if (c.flutter_speed) {
    j["flutter_speed_m_s"] = *c.flutter_speed;
    j["flutter_frequency_hz"] = *c.flutter_frequency;
    j["flutter_mode"] = c.flutter_branch + 1;
  }
  if (c.divergence_speed) j["divergence_speed_m_s"] = *c.divergence_speed;
  j["aero_valid"] = c.aero_valid();
  nlohmann::json names = nlohmann::json::array();
  for (const auto& e : c.mode_energy)
    names.push_back({{"mode", e.mode + 1},
                     {"frequency_hz", e.frequency_hz},
                     {"name", e.name},
                     {"energy", io::mode_energy_to_json(e)}});
  j["mode_names"] = names;
  const nlohmann::json m = io::flutter_metrics_to_json(c.metrics, [&](int mode) { return mode + 1; });
  j["crossings"] = m["crossings"];
  j["first_hard_flutter"] = m["first_hard_flutter"];
  j["damping_criterion"] = m["damping_criterion"];
  j["mode_convergence"] = c.mode_convergence ? io::mode_convergence_to_json(*c.mode_convergence) : nlohmann::json();
  return j;
}

io::FlutterCase plot_case(const sbw::FlutterCase& c, const std::string& tag, double density) {
  io::FlutterCase f;
  f.condition = c.label;
  f.tag = tag;
  f.method = aeroelastic::FlutterMethod::kPK;
  f.mach = c.mach;
  f.densities = {density};
  for (int i = 0; i < static_cast<int>(c.pk.branches.size()); ++i) f.mode_numbers.push_back(i + 1);
  f.result = c.pk;
  return f;
}

// The trimmed spanload per strip and the wing's internal forces (CSV files and the JSON block
// plot_flutter.py draws). Bending moments are recovered with K only (the P Kg part of the trim
// is left out of the element forces: a second-order term, P times the deflection).
nlohmann::json write_spanload(const sbw::ReferenceResult& r, const fs::path& dir, std::vector<std::string>& written) {
  const auto& mesh = r.model.mesh;
  const auto& trim = r.trim;
  nlohmann::json sl{
      {"title", "trimmed spanload at n = 1, cruise (" + std::string(to_string(trim.status)) + ")"},
      {"junction_y_m", r.model.model.nodes[r.model.model.node_index(r.model.junction_wing, "junction")].position.y()}};
  if (trim.panel_normal_force.size() != mesh.n_panel()) return nlohmann::json();
  const double q = 0.5 * r.trim_density * r.trim_velocity * r.trim_velocity;
  io::CsvWriter strips({"surface", "strip", "y_m", "z_m", "chord_m", "width_m", "normal_force_n",
                        "normal_force_per_span_n_m", "c_times_cn_m"});
  nlohmann::json surfaces = nlohmann::json::array();
  for (int s = 0; s < static_cast<int>(mesh.surface_names.size()); ++s) {
    nlohmann::json js{{"name", mesh.surface_names[s]}};
    std::vector<double> ys, fs;
    for (int i = 0; i < static_cast<int>(mesh.strips.size()); ++i) {
      const auto& st = mesh.strips[i];
      if (st.surface != s) continue;
      double f = 0.0;
      for (int p : st.panels) f += trim.panel_normal_force[p];
      const double per_span = st.width > 0.0 ? f / st.width : 0.0;
      strips.add_row({mesh.surface_names[s], static_cast<std::int64_t>(i), st.leading_edge_mid.y(),
                      st.leading_edge_mid.z(), st.chord, st.width, f, per_span, q > 0.0 ? per_span / q : 0.0});
      ys.push_back(st.leading_edge_mid.y());
      fs.push_back(per_span);
    }
    js["y_m"] = ys;
    js["normal_force_per_span_n_m"] = fs;
    surfaces.push_back(js);
  }
  sl["surfaces"] = surfaces;
  strips.write(dir / "spanload.csv");
  written.push_back("spanload.csv");

  const structure::AssembledModel am(r.model.model);
  io::CsvWriter wing(
      {"element", "y_a_m", "y_b_m", "axial_force_n", "shear_force_n", "flap_bending_moment_a_n_m", "torque_a_n_m"});
  std::vector<double> yw, nw, mw;
  for (const auto& id : r.model.wing_elements) {
    const int e = r.model.model.beam_index(id, "spanload");
    const auto& ed = am.elements()[e];
    Eigen::Matrix<double, 12, 1> ue;
    ue << trim.displacement.segment<6>(6 * ed.node_a), trim.displacement.segment<6>(6 * ed.node_b);
    const Eigen::Matrix<double, 12, 1> f = ed.k_local * (ed.to_local * ue);
    const Eigen::Vector3d ex = ed.rotation.row(0).transpose();
    const Eigen::Vector3d ez = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d perp = ez.cross(ex);
    if (perp.norm() > 0.0) perp.normalize();
    const Eigen::Vector3d m_global = ed.rotation.transpose() * f.segment<3>(3);
    const Eigen::Vector3d f_global = ed.rotation.transpose() * f.segment<3>(0);
    const double ya = r.model.model.nodes[ed.node_a].position.y(), yb = r.model.model.nodes[ed.node_b].position.y();
    const double axial = trim.axial_force.size() > e ? trim.axial_force[e] : 0.0;
    wing.add_row(
        {static_cast<std::int64_t>(id.value), ya, yb, axial, f_global.z(), m_global.dot(perp), m_global.dot(ex)});
    yw.push_back(ya);
    nw.push_back(axial);
    mw.push_back(m_global.dot(perp));
  }
  wing.write(dir / "wing_internal_forces.csv");
  written.push_back("wing_internal_forces.csv");
  sl["wing"] = {{"y_m", yw}, {"axial_force_n", nw}, {"bending_moment_n_m", mw}};
  return sl;
}

}  // namespace

int run_sbw_reference(const sbw::SbwConfiguration& c, const sbw::ReferenceOptions& o, const std::string& out,
                      bool plots, const std::string& model_path) {
  const auto r = sbw::run_reference_analysis(c, o, [](const std::string& s) { std::cerr << "brace: " << s << "\n"; });
  std::cout << r.report();
  nlohmann::json j{{"model", c.name},
                   {"junction_eta", c.junction_eta},
                   {"trim",
                    {{"status", std::string(to_string(r.trim.status))},
                     {"load_factor", o.load_factor},
                     {"alpha_deg", r.trim.alpha * 180.0 / 3.141592653589793},
                     {"strut_force_n", r.trim.strut_force},
                     {"strut_engaged", r.trim.strut_engaged},
                     {"velocity_m_s", r.trim_velocity},
                     {"density_kg_m3", r.trim_density},
                     {"iterations", r.trim.iterations}}},
                   {"buckling_factor", r.buckling_factor},
                   {"with_preload", case_json(r.with_preload)},
                   {"without_preload", case_json(r.without_preload)},
                   {"cantilever", case_json(r.cantilever)},
                   {"dive_speed_m_s", r.dive_speed},
                   {"analysis_density_kg_m3", r.analysis_density},
                   {"reference_chord_m", r.reference_chord}};
  nlohmann::json st = nlohmann::json::object();
  for (const auto& [k, v] : r.seconds) st[k] = v;
  j["seconds"] = st;
  if (out.empty()) return reference_exit_code(r);
  const fs::path dir(out);
  fs::create_directories(dir);
  std::vector<std::string> written;
  // the V-g / V-f of the three cases in brace flutter's layout, for the plots
  nlohmann::json fl{{"cases", nlohmann::json::array()}};
  int i = 0;
  for (const auto* fc : {&r.with_preload, &r.without_preload, &r.cantilever}) {
    ++i;
    if (fc->pk.branches.empty()) continue;
    fl["cases"].push_back(io::flutter_case_to_json(plot_case(*fc, "sbw_" + std::to_string(i), r.analysis_density)));
  }
  if (r.trim.status == Status::kSuccess || r.trim.status == Status::kNotConverged) {
    const nlohmann::json sl = write_spanload(r, dir, written);
    if (!sl.is_null()) fl["spanload"] = sl;
  }
  io::write_json_atomically(dir / "flutter.json", fl);
  written.push_back("flutter.json");
  // mode shapes for ParaView (full DOFs: the beam model's nodes)
  io::write_modes_vtk(dir / "modes.vtk", r.model.model, r.without_preload.modes,
                      "brace sbw: modes without the preload");
  written.push_back("modes.vtk");
  if (r.with_preload.modes.shapes.size() > 0) {
    io::write_modes_vtk(dir / "modes_preloaded.vtk", r.model.model, r.with_preload.modes,
                        "brace sbw: modes with the 1 g preload (K - P Kg)");
    written.push_back("modes_preloaded.vtk");
  }
  {
    io::CsvWriter summary({"case", "mach", "flutter_speed_m_s", "flutter_frequency_hz", "flutter_mode",
                           "divergence_speed_m_s", "f1_hz", "status"});
    // an empty cell: no crossing in the speed range (the status column says why)
    auto cell = [](const std::optional<double>& x) -> io::CsvWriter::Cell {
      if (x) return *x;
      return std::string();
    };
    for (const auto* fc : {&r.with_preload, &r.without_preload, &r.cantilever}) {
      if (fc->modes.frequency_hz.size() == 0) continue;
      summary.add_row({fc->label, fc->mach, cell(fc->flutter_speed), cell(fc->flutter_frequency),
                       static_cast<std::int64_t>(fc->flutter_branch + 1), cell(fc->divergence_speed),
                       fc->modes.frequency_hz[0], std::string(to_string(fc->pk.status))});
    }
    summary.write(dir / "flutter_summary.csv");
    written.push_back("flutter_summary.csv");
  }
  if (plots)
    for (const auto& f : make_plots(dir / "flutter.json", dir, "brace run")) written.push_back(f);
  std::vector<fs::path> inputs;
  if (!model_path.empty()) inputs.emplace_back(model_path);
  nlohmann::json p = io::make_provenance(arguments(),
                                         {{"junction_eta", c.junction_eta},
                                          {"load_factor", o.load_factor},
                                          {"slack_load_factor", c.slack_load_factor},
                                          {"output", out}},
                                         inputs)
                         .to_json();
  p["model"] = model_path.empty()
                   ? std::string("built-in strut-braced wing: seed Table 2.1 with the choices of docs/sbw-reference.md")
                   : model_path;
  j["provenance"] = p;
  io::write_json_atomically(dir / "results.json", j);
  written.insert(written.begin(), "results.json");
  std::cout << "\n";
  finish_results_folder(dir, written);
  return reference_exit_code(r);
}

void register_sbw(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand(
      "sbw",
      "the strut-braced wing reference analysis on the built-in aircraft (seed Table 2.1): trim with the slack "
      "strut, buckling margin, modes and flutter with and without the compressive force, the strutless wing");
  auto junction = std::make_shared<double>(0.0);
  auto json = std::make_shared<std::string>();
  auto k_method = std::make_shared<bool>(false);
  auto load_factor = std::make_shared<double>(1.0);
  sub->add_option("--junction", *junction, "wing-strut junction as a fraction of the half span (default: the seed's)")
      ->check(CLI::Range(0.05, 0.99));
  sub->add_option("--load-factor", *load_factor, "trim load factor of the preload (default 1)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--json", *json, "write the results as JSON (with provenance) to this file");
  sub->add_flag("--k-method", *k_method, "also solve flutter by the K method");
  auto out = std::make_shared<std::string>();
  auto slf = std::make_shared<double>(-1.0);
  sub->add_option("-o,--output", *out, "results folder (results.json with provenance, flutter.json, V-g/V-f PNGs)");
  sub->add_option("--slack-load-factor", *slf, "load factor at which the strut engages (default: the seed's 0.8)")
      ->check(CLI::Range(0.0, 10.0));
  sub->callback([=, &exit_code] {
    sbw::SbwConfiguration c = sbw::SbwConfiguration::seed_reference();
    if (*junction > 0.0) c.junction_eta = *junction;
    if (*slf >= 0.0) c.slack_load_factor = *slf;
    sbw::ReferenceOptions o;
    o.k_method = *k_method;
    o.load_factor = *load_factor;
    std::string folder = *out;
    if (folder.empty() && !json->empty()) folder = fs::path(*json).parent_path().string();
    if (!json->empty()) check_output_file(*json, "brace sbw");
    if (!folder.empty()) check_output_folder(folder, "brace sbw");
    exit_code = run_sbw_reference(c, o, folder.empty() && !json->empty() ? "." : folder, true);
    if (!json->empty() && fs::path(*json).filename() != "results.json") {
      const fs::path src = fs::path(folder.empty() ? "." : folder) / "results.json";
      std::error_code ec;
      fs::copy_file(src, *json, fs::copy_options::overwrite_existing, ec);
      if (!ec) std::cerr << "brace sbw: wrote " << *json << "\n";
    }
  });
}

}  // namespace brace::cli
