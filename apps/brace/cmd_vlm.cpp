// `brace vlm MODEL.yaml`: steady vortex-lattice analysis of the model's lifting surfaces at
// each of its flight conditions: coefficients, stability derivatives, spanwise loading
// (CSV/JSON) and the mesh with the pressure jumps (VTK).
#include <fmt/core.h>

#include <filesystem>
#include <iostream>
#include <map>

#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/results/results.hpp"
#include "brace/io/results/vtk.hpp"
#include "cli_common.hpp"

namespace brace::cli {


int run_vlm(const io::AeroInput& in, const std::string& out, bool write_vtk, nlohmann::json& results,
            std::vector<std::string>& written) {
  const geometry::Mesh mesh = io::build_mesh(in);
  aero::ReferenceValues ref;
  if (in.reference) {
    ref = *in.reference;
  } else {
    const auto pr = geometry::planform_reference(mesh);
    ref.area = pr.area;
    ref.chord = pr.chord;
    ref.span = pr.span;
  }
  std::cout << fmt::format("steady aerodynamics (VLM): {} panels in {} strips, {} surfaces\n  reference: S {:.6g} m^2, c {:.6g} m, b {:.6g} m{}\n",
                           mesh.n_panel(), mesh.strips.size(), in.surfaces.size(), ref.area, ref.chord, ref.span,
                           in.reference ? "" : " (from the planform)");
  results["n_panels"] = mesh.n_panel();
  results["reference"] = {{"area_m2", ref.area}, {"chord_m", ref.chord}, {"span_m", ref.span},
                          {"moment_point_m", {ref.moment_point.x(), ref.moment_point.y(), ref.moment_point.z()}}};
  if (in.conditions.empty()) {
    std::cout << "  no flight conditions in the model: nothing to solve\n";
    return kExitSuccess;
  }
  std::filesystem::create_directories(out);
  std::map<double, std::unique_ptr<aero::VortexLattice>> by_mach;  // one AIC per Mach number
  std::vector<io::VtkField> fields;
  nlohmann::json jc = nlohmann::json::array();
  int worst = kExitSuccess;
  for (const auto& c : in.conditions) {
    auto& vlm = by_mach[c.mach];
    if (!vlm) {
      aero::VlmOptions o = in.vlm;
      o.mach = c.mach;
      vlm = std::make_unique<aero::VortexLattice>(mesh, o);
    }
    const aero::VlmSolution s = vlm->solve(c.condition, ref);
    worst = std::max(worst, exit_code_of(s.status));
    std::cout << fmt::format("\ncondition '{}': M {}, alpha {:.4f} deg, beta {:.4f} deg: {}\n", c.name, c.mach,
                             c.condition.alpha * 180 / 3.141592653589793, c.condition.beta * 180 / 3.141592653589793,
                             to_string(s.status));
    if (s.status != Status::kSuccess) {
      std::cout << "  " << s.message << "\n";
      continue;
    }
    const aero::StabilityDerivatives d = aero::stability_derivatives(*vlm, c.condition, ref);
    std::cout << fmt::format("  CL {:.6f}  CDi {:.6f} (Trefftz), {:.6f} (near field)  Cm {:.6f}  span efficiency {:.4f}\n",
                             s.CL, s.CD_trefftz, s.CD_near_field, s.Cm, s.span_efficiency);
    std::cout << fmt::format("  CY {:.6f}  Cl {:.6f}  Cn {:.6f}  centre of pressure x {:.5g} m\n", s.CY, s.Cl, s.Cn,
                             s.x_center_of_pressure);
    std::cout << fmt::format("  CL_alpha {:.5f} /rad  Cm_alpha {:.5f} /rad  neutral point x {:.5g} m\n", d.CL_alpha,
                             d.Cm_alpha, d.x_neutral_point);
    for (const auto& k : d.controls)
      std::cout << fmt::format("  control '{}': CL {:.5f}  Cl {:.5f}  Cm {:.5f}  Cn {:.5f} per rad\n", k.name, k.CL, k.Cl,
                               k.Cm, k.Cn);
    io::CsvWriter strips({"surface", "y_m", "z_m", "chord_m", "width_m", "cl", "cl_c_m", "cl_c_over_CL_cavg"});
    const double cavg = ref.area / ref.span;
    for (std::size_t k = 0; k < s.strips.size(); ++k) {
      const auto& st = s.strips[k];
      strips.add_row({in.surfaces[mesh.strips[k].surface].name, st.y, st.z, st.chord, st.width, st.cl, st.cl_c,
                      st.cl_c / (s.CL * cavg)});
    }
    const std::string sname = "strips_" + file_safe(c.name) + ".csv";
    strips.write(std::filesystem::path(out) / sname);
    written.push_back(sname);
    nlohmann::json controls = nlohmann::json::object();
    for (const auto& k : d.controls)
      controls[k.name] = {{"CL", k.CL}, {"CD", k.CD}, {"CY", k.CY}, {"Cl", k.Cl}, {"Cm", k.Cm}, {"Cn", k.Cn}};
    jc.push_back({{"name", c.name},
                  {"mach", c.mach},
                  {"alpha_rad", c.condition.alpha},
                  {"beta_rad", c.condition.beta},
                  {"status", std::string(to_string(s.status))},
                  {"CL", s.CL},
                  {"CD_trefftz", s.CD_trefftz},
                  {"CD_near_field", s.CD_near_field},
                  {"CY", s.CY},
                  {"Cl", s.Cl},
                  {"Cm", s.Cm},
                  {"Cn", s.Cn},
                  {"span_efficiency", s.span_efficiency},
                  {"x_center_of_pressure_m", s.x_center_of_pressure},
                  {"derivatives_per_rad",
                   {{"CL_alpha", d.CL_alpha}, {"Cm_alpha", d.Cm_alpha}, {"CY_beta", d.CY_beta}, {"Cl_beta", d.Cl_beta},
                    {"Cn_beta", d.Cn_beta}, {"controls", controls}}},
                  {"x_neutral_point_m", d.x_neutral_point},
                  {"strips_csv", sname}});
    fields.push_back({"delta_cp " + c.name, s.delta_cp});
  }
  results["conditions"] = jc;
  if (write_vtk) {
    io::write_mesh_vtk(std::filesystem::path(out) / "mesh.vtk", mesh, fields, in.symmetry != geometry::Symmetry::kNone);
    written.push_back("mesh.vtk");
  }
  return worst;
}

void register_vlm(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("vlm", "steady vortex-lattice analysis of the model's lifting surfaces");
  auto model = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("brace-results");
  auto no_vtk = std::make_shared<bool>(false);
  sub->add_option("model", *model, "model file with an 'aerodynamics' section (docs/model-format.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", *out, "results folder (created if needed)");
  sub->add_flag("--no-vtk", *no_vtk, "do not write the VTK mesh");
  sub->callback([model, out, no_vtk, &exit_code] {
    check_output_folder(*out, "brace vlm");
    const io::AeroInput in = io::read_aero_yaml_file(*model);
    std::cout << "brace vlm: " << (in.name.empty() ? *model : in.name) << "\n";
    nlohmann::json results{{"model", in.name}, {"source", in.source}};
    std::vector<std::string> written;
    const int code = run_vlm(in, *out, !*no_vtk, results, written);
    if (!in.conditions.empty()) {
      write_results_folder(*out, "vlm.json", results, written, *model);
    }
    exit_code = code;
  });
}

}  // namespace brace::cli
