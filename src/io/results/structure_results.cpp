#include "brace/io/results/structure_results.hpp"

namespace brace::io {

namespace {
using nlohmann::json;
json vec(const Eigen::Ref<const Eigen::VectorXd>& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}
const char* form_name(structure::GeometricStiffnessForm f) {
  return f == structure::GeometricStiffnessForm::kRefined ? "refined" : "standard";
}
}  // namespace

json static_to_json(const structure::AssembledModel& model, const std::string& load_case,
                    const structure::StaticResult& r) {
  json j{{"load_case", load_case}, {"status", std::string(to_string(r.status))}, {"message", r.message}};
  if (r.status != Status::kSuccess) return j;
  j["residual"] = r.residual_norm;
  const auto& nodes = model.model().nodes;
  json jn = json::array(), jr = json::array();
  std::vector<bool> supported(nodes.size(), false);
  for (const auto& s : model.model().supports) supported[model.model().node_index(s.node, "support")] = true;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    jn.push_back({{"id", nodes[i].id.value}, {"displacement", vec(r.displacement.segment<6>(6 * i))}});
    if (supported[i])
      jr.push_back({{"id", nodes[i].id.value},
                    {"force_n", vec(r.reaction.segment<3>(6 * i))},
                    {"moment_nm", vec(r.reaction.segment<3>(6 * i + 3))}});
  }
  j["nodes"] = jn;
  j["displacement_units"] = "m (components 1-3), rad (4-6), node frames";
  j["reactions"] = jr;
  json je = json::array();
  for (std::size_t e = 0; e < model.elements().size(); ++e)
    je.push_back({{"id", model.model().beams[e].id.value},
                  {"axial_force_n", r.axial_force[static_cast<Eigen::Index>(e)]},
                  {"end_forces_local", vec(r.element_end_forces[e])}});
  j["elements"] = je;
  return j;
}

json modes_to_json(const structure::AssembledModel& model, const structure::ModesResult& r,
                   const structure::ModesOptions& options, bool shapes) {
  json j{{"status", std::string(to_string(r.status))}, {"message", r.message}, {"method", r.method}};
  if (!options.preload_case.empty())
    j["preload"] = {{"load_case", options.preload_case},
                    {"factor", options.preload_factor},
                    {"form", form_name(options.preload_form)}};
  else
    j["preload"] = nullptr;
  json jm = json::array();
  const std::vector<structure::ModeEnergy> energy =
      r.shapes.rows() == model.n_full() ? structure::mode_energies(model, r) : std::vector<structure::ModeEnergy>{};
  for (Eigen::Index i = 0; i < r.frequency_hz.size(); ++i) {
    json m{{"mode", i + 1},
           {"frequency_hz", r.frequency_hz[i]},
           {"omega_squared", r.omega_squared[i]},
           {"generalized_mass", 1.0},
           {"generalized_stiffness", r.omega_squared[i]},
           {"rigid_body", static_cast<bool>(r.rigid_body[i])}};
    if (static_cast<std::size_t>(i) < energy.size()) {
      m["name"] = energy[static_cast<std::size_t>(i)].name;
      m["energy"] = mode_energy_to_json(energy[static_cast<std::size_t>(i)]);
    }
    if (shapes) {
      json s = json::array();
      for (std::size_t n = 0; n < model.model().nodes.size(); ++n)
        s.push_back({{"id", model.model().nodes[n].id.value}, {"components", vec(r.shapes.col(i).segment<6>(6 * n))}});
      m["shape"] = s;
    }
    jm.push_back(m);
  }
  j["modes"] = jm;
  j["max_residual"] = r.max_residual;
  return j;
}

json mode_energy_to_json(const structure::ModeEnergy& e) {
  auto shares = [](const structure::EnergyShares& s) {
    return json{{"axial", s.axial},
                {"torsion", s.torsion},
                {"vertical_bending", s.vertical_bending},
                {"in_plane_bending", s.in_plane_bending},
                {"other", s.other}};
  };
  json c = json::array();
  for (const auto& x : e.components) c.push_back({{"name", x.name}, {"kinetic", x.kinetic}, {"strain", x.strain}});
  return {{"kinetic", shares(e.kinetic)}, {"strain", shares(e.strain)}, {"components", c}};
}

json buckling_to_json(const std::string& load_case, const structure::BucklingResult& r,
                      const structure::BucklingOptions& options) {
  json j{{"load_case", load_case},
         {"status", std::string(to_string(r.status))},
         {"message", r.message},
         {"form", form_name(options.form)}};
  json jm = json::array();
  for (std::size_t i = 0; i < r.load_factors.size(); ++i)
    jm.push_back({{"mode", i + 1},
                  {"load_factor", r.load_factors[i]},
                  {"iterations", r.history[i].size()},
                  {"history", r.history[i]}});
  j["modes"] = jm;
  return j;
}

CsvWriter modes_csv(const structure::ModesResult& r) {
  CsvWriter w({"mode", "frequency_hz", "omega_squared_rad2_s2", "rigid_body"});
  for (Eigen::Index i = 0; i < r.frequency_hz.size(); ++i)
    w.add_row({CsvWriter::Cell{static_cast<std::int64_t>(i + 1)}, r.frequency_hz[i], r.omega_squared[i],
               std::string(r.rigid_body[i] ? "yes" : "no")});
  return w;
}

CsvWriter displacements_csv(const structure::AssembledModel& model, const structure::StaticResult& r) {
  CsvWriter w({"node", "ux_m", "uy_m", "uz_m", "rx_rad", "ry_rad", "rz_rad"});
  for (std::size_t n = 0; n < model.model().nodes.size(); ++n) {
    std::vector<CsvWriter::Cell> row{static_cast<std::int64_t>(model.model().nodes[n].id.value)};
    for (int c = 0; c < 6; ++c) row.emplace_back(r.displacement[static_cast<Eigen::Index>(6 * n + c)]);
    w.add_row(std::move(row));
  }
  return w;
}

CsvWriter element_forces_csv(const structure::AssembledModel& model, const structure::StaticResult& r) {
  std::vector<std::string> h{"element", "axial_force_n"};
  for (const char* end : {"a", "b"})
    for (const char* c : {"fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm"}) h.push_back(std::string(end) + "_" + c);
  CsvWriter w(h);
  for (std::size_t e = 0; e < model.elements().size(); ++e) {
    std::vector<CsvWriter::Cell> row{static_cast<std::int64_t>(model.model().beams[e].id.value),
                                     r.axial_force[static_cast<Eigen::Index>(e)]};
    for (int c = 0; c < 12; ++c) row.emplace_back(r.element_end_forces[e][c]);
    w.add_row(std::move(row));
  }
  return w;
}

}  // namespace brace::io
