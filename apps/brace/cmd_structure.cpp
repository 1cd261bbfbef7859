// Subcommands on a structural model: check, static, modes, buckling.
#include <fmt/core.h>

#include <iostream>

#include "brace/core/error.hpp"
#include "brace/io/results/results.hpp"
#include "brace/io/results/structure_results.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
structure::GeometricStiffnessForm parse_form(const std::string& s) {
  return s == "standard" ? structure::GeometricStiffnessForm::kStandard : structure::GeometricStiffnessForm::kRefined;
}

void write_outputs(const std::string& json_path, const nlohmann::json& result, const std::string& csv_path,
                   const io::CsvWriter* csv) {
  if (!json_path.empty()) {
    io::write_json_atomically(json_path, result);
    std::cout << "wrote " << json_path << "\n";
  }
  if (!csv_path.empty() && csv) {
    csv->write(csv_path);
    std::cout << "wrote " << csv_path << "\n";
  }
}

struct Common {
  std::string model;
  std::string json;
  std::string csv;
};

// The output files of a structural command, checked before any computation.
void check_outputs(const Common& c, const std::string& who) {
  for (const std::string* f : {&c.json, &c.csv})
    if (!f->empty()) check_output_file(*f, who);
}

void add_common(CLI::App* sub, Common& c) {
  sub->add_option("model", c.model, "model file (YAML, docs/model-format.md)")->required()->check(CLI::ExistingFile);
  sub->add_option("--json", c.json, "write the result as JSON (with provenance) to this file");
  sub->add_option("--csv", c.csv, "write the main table as CSV to this file");
}
}  // namespace

void register_structure_commands(CLI::App& app, int& exit_code) {
  // check
  {
    auto* sub = app.add_subcommand("check", "read and validate a model; print what it contains");
    auto model = std::make_shared<std::string>();
    sub->add_option("model", *model, "model file (YAML)")->required()->check(CLI::ExistingFile);
    sub->callback([model, &exit_code] {
      const io::StructureInput in = load_model(*model);
      const structure::AssembledModel am(in.model);
      std::cout << fmt::format("{}: valid. {} nodes, {} beam elements in {} members, {} load cases, {} free DOFs\n",
                               *model, in.model.nodes.size(), in.model.beams.size(), in.members.size(),
                               in.model.load_cases.size(), am.n_free());
      exit_code = kExitSuccess;
    });
  }
  // static
  {
    auto* sub = app.add_subcommand("static", "linear static analysis of one load case");
    auto c = std::make_shared<Common>();
    auto lc = std::make_shared<std::string>();
    add_common(sub, *c);
    sub->add_option("--load-case", *lc, "load case name (default: the first of the model)");
    sub->callback([c, lc, &exit_code] {
      check_outputs(*c, "brace static");
      const io::StructureInput in = load_model(c->model);
      const structure::AssembledModel am(in.model);
      if (am.model().load_cases.empty()) throw InputError({c->model, 0, 0, "load_cases"}, "the model has no load case");
      const std::string name = lc->empty() ? am.model().load_cases.front().name : *lc;
      const structure::StaticResult r = structure::solve_static(am, am.model().load_case(name));
      std::cout << r.report() << "\n";
      nlohmann::json j = io::static_to_json(am, name, r);
      j["provenance"] = provenance(arguments(), {{"load_case", name}}, c->model);
      const io::CsvWriter csv = r.status == Status::kSuccess ? io::displacements_csv(am, r) : io::CsvWriter({"node"});
      write_outputs(c->json, j, c->csv, &csv);
      exit_code = exit_code_of(r.status);
    });
  }
  // modes
  {
    auto* sub = app.add_subcommand("modes", "normal modes, optionally preloaded by a static load case (K - P Kg)");
    auto c = std::make_shared<Common>();
    auto o = std::make_shared<structure::ModesOptions>();
    auto form = std::make_shared<std::string>("refined");
    auto shapes = std::make_shared<bool>(false);
    add_common(sub, *c);
    sub->add_option("-n,--modes", o->n_modes, "number of modes (lowest)")->check(CLI::PositiveNumber);
    sub->add_option("--preload", o->preload_case, "load case whose axial forces preload the structure");
    sub->add_option("--factor", o->preload_factor, "factor on the preload");
    sub->add_option("--form", *form, "geometric stiffness: refined (seed Eqs 3.66-3.73) or standard")
        ->check(CLI::IsMember({"refined", "standard"}));
    sub->add_flag("--shapes", *shapes, "include the mode shapes in the JSON");
    sub->callback([c, o, form, shapes, &exit_code] {
      check_outputs(*c, "brace modes");
      const io::StructureInput in = load_model(c->model);
      const structure::AssembledModel am(in.model);
      o->preload_form = parse_form(*form);
      if (!o->preload_case.empty()) (void)am.model().load_case(o->preload_case);  // throws with the names
      const structure::ModesResult r = structure::solve_modes(am, *o);
      std::cout << r.report() << "\n";
      nlohmann::json j = io::modes_to_json(am, r, *o, *shapes);
      j["provenance"] = provenance(arguments(), {{"n_modes", o->n_modes}, {"preload", o->preload_case}, {"form", *form}},
                                   c->model);
      const io::CsvWriter csv = io::modes_csv(r);
      write_outputs(c->json, j, c->csv, &csv);
      exit_code = exit_code_of(r.status);
    });
  }
  // buckling
  {
    auto* sub = app.add_subcommand("buckling", "linear buckling load factors of a reference load case");
    auto c = std::make_shared<Common>();
    auto o = std::make_shared<structure::BucklingOptions>();
    auto lc = std::make_shared<std::string>();
    auto form = std::make_shared<std::string>("refined");
    add_common(sub, *c);
    sub->add_option("--load-case", *lc, "reference load case (default: the first)");
    sub->add_option("-n,--modes", o->n_modes, "number of buckling modes")->check(CLI::PositiveNumber);
    sub->add_option("--form", *form, "refined (iterated, seed Eqs 3.66-3.73) or standard (Gallagher-Lee)")
        ->check(CLI::IsMember({"refined", "standard"}));
    sub->callback([c, o, lc, form, &exit_code] {
      check_outputs(*c, "brace buckling");
      const io::StructureInput in = load_model(c->model);
      const structure::AssembledModel am(in.model);
      if (am.model().load_cases.empty()) throw InputError({c->model, 0, 0, "load_cases"}, "the model has no load case");
      const std::string name = lc->empty() ? am.model().load_cases.front().name : *lc;
      o->form = parse_form(*form);
      const structure::BucklingResult r = structure::solve_buckling(am, am.model().load_case(name), *o);
      std::cout << r.report() << "\n";
      nlohmann::json j = io::buckling_to_json(name, r, *o);
      j["provenance"] = provenance(arguments(), {{"load_case", name}, {"n_modes", o->n_modes}, {"form", *form}}, c->model);
      write_outputs(c->json, j, "", nullptr);
      exit_code = exit_code_of(r.status);
    });
  }
}

}  // namespace brace::cli
