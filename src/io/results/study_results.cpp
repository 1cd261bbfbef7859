// Writing a study's results (see study_results.hpp).
#include "brace/io/results/study_results.hpp"

#include "brace/core/error.hpp"
#include "brace/io/results/results.hpp"
#include "brace/study/results.hpp"

namespace brace::io {

using nlohmann::json;

json study_rows_json(const study::StudyResult& r) {
  json rows = json::array();
  for (const auto& p : r.points) {
    json par = json::object(), out = json::object();
    for (std::size_t j = 0; j < r.parameter_names.size() && j < p.parameters.size(); ++j)
      par[r.parameter_names[j]] = p.parameters[j];
    for (std::size_t k = 0; k < r.output_names.size() && k < p.outputs.size(); ++k)
      out[r.output_names[k]] = p.outputs[k] ? json(*p.outputs[k]) : json(nullptr);
    rows.push_back({{"index", p.index},
                    {"parameters", par},
                    {"outputs", out},
                    {"status", std::string(study::to_string(p.status))},
                    {"reason", p.reason}});
  }
  return rows;
}

json study_table_json(const study::StudyResult& r, const json& provenance) {
  json j{{"study", r.name},
         {"parameters", r.parameter_names},
         {"outputs", r.output_names},
         {"reference_speed_m_s", r.reference_speed ? json(*r.reference_speed) : json(nullptr)},
         {"rows", study_rows_json(r)},
         {"run",
          {{"points", r.n_total},
           {"finished", r.points.size()},
           {"complete", r.complete},
           {"computed", r.n_computed},
           {"failed", r.n_failed},
           {"partial", r.n_partial},
           {"threads", r.threads},
           {"ranks", r.ranks},
           {"seconds", r.seconds},
           {"seconds_per_point", r.n_computed > 0 ? r.point_seconds / r.n_computed : 0.0},
           {"reuse",
            {{"aic_hits", r.aic_hits},
             {"aic_misses", r.aic_misses},
             {"aic_sets", r.aic_sets},
             {"points_from_journal", r.n_resumed},
             {"what",
              "DLM AIC sets (aero::AicCache keyed by mesh, Mach and k list) shared by all points and cases; "
              "finished points read from the journal"}}}}},
         {"provenance", provenance}};
  if (r.reference)
    j["reference_point"] = {{"status", std::string(study::to_string(r.reference->status))},
                            {"reason", r.reference->reason}};
  return j;
}

std::vector<study::ResponseSurface> fit_study_surfaces(const study::StudyResult& r,
                                                       const std::vector<study::SurfaceRequest>& req) {
  std::vector<study::ResponseSurface> out;
  for (const auto& q : req) {
    std::size_t k = 0;
    while (k < r.output_names.size() && r.output_names[k] != q.output) ++k;
    std::vector<const study::PointResult*> use;
    for (const auto& p : r.points)
      if (k < p.outputs.size() && p.outputs[k]) use.push_back(&p);
    Eigen::MatrixXd x(static_cast<Eigen::Index>(use.size()), static_cast<Eigen::Index>(r.parameter_names.size()));
    Eigen::VectorXd y(static_cast<Eigen::Index>(use.size()));
    for (std::size_t i = 0; i < use.size(); ++i) {
      for (std::size_t j = 0; j < r.parameter_names.size(); ++j)
        x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = use[i]->parameters[j];
      y[static_cast<Eigen::Index>(i)] = *use[i]->outputs[k];
    }
    study::ResponseSurfaceOptions o;
    o.degree = q.degree;
    o.interactions = q.interactions;
    try {
      out.push_back(study::fit_response_surface(x, y, r.parameter_names, o, q.output));
    } catch (const ArgumentError& e) {
      study::ResponseSurface s;
      s.status = Status::kNoSolution;
      s.output = q.output;
      s.variables = r.parameter_names;
      s.message = e.what();
      out.push_back(s);
    }
  }
  return out;
}

std::vector<std::string> write_study_tables(const std::filesystem::path& dir, const study::StudyResult& r,
                                            const json& provenance) {
  write_text_atomically(dir / "table.csv", study::table_csv(r));
  write_json_atomically(dir / "table.json", study_table_json(r, provenance));
  return {"table.csv", "table.json"};
}

std::string write_response_surfaces(const std::filesystem::path& dir, const std::vector<study::ResponseSurface>& s,
                                    const json& provenance) {
  json a = json::array();
  for (const auto& x : s) a.push_back(json::parse(x.to_json()));
  write_json_atomically(dir / "response_surfaces.json", {{"response_surfaces", a}, {"provenance", provenance}});
  return "response_surfaces.json";
}

std::string write_sensitivities(const std::filesystem::path& dir, const std::vector<study::Derivative>& d,
                                const json& provenance) {
  json a = json::array();
  for (const auto& x : d)
    a.push_back({{"output", x.output},
                 {"parameter", x.parameter},
                 {"status", std::string(brace::to_string(x.status))},
                 {"message", x.message},
                 {"derivative", x.value},
                 {"coarse", x.coarse},
                 {"fine", x.fine},
                 {"step_coarse", x.step_coarse},
                 {"step_fine", x.step_fine},
                 {"base_value", x.base_value}});
  write_json_atomically(dir / "sensitivities.json",
                        {{"sensitivities", a},
                         {"method", "central differences at two steps (study/sensitivity.hpp)"},
                         {"provenance", provenance}});
  return "sensitivities.json";
}

}  // namespace brace::io
