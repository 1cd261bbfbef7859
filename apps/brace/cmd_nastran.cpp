// brace nastran: read a NASTRAN deck, run its solution (SOL 103 modes, SOL 145 / NASTRAN-95
// rigid format 10 flutter), print a NASTRAN-like summary, write the JSON result and the V-g/V-f
// plots.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "brace/aero/unsteady_method.hpp"
#include "brace/io/nastran/reader.hpp"
#include "brace/io/nastran/solve.hpp"
#include "brace/io/results/results.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
namespace fs = std::filesystem;
namespace nas = brace::io::nastran;

int run_nastran(const std::string& deck_path, const std::string& json_path, const std::string& plot_dir,
                const std::string& aero, bool skip_unsupported, bool plots, bool quiet, bool p_method,
                const std::string& k_interpolation, const std::string& punch_path, const std::string& op4_path,
                const std::string& dmig_path, const std::string& punch_out) {
  nas::ReadOptions ro;
  ro.skip_unsupported = skip_unsupported;
  const nas::Deck deck = nas::read_deck_file(deck_path, ro);
  deck.validate();
  nas::DeckRunOptions opt;
  opt.aerodynamics = *aero::parse_unsteady_method(aero);  // --aero checks the name against the table
  opt.p_method = p_method;
  opt.pk_interpolation =
      k_interpolation == "linear" ? aeroelastic::GafInterpolation::kLinear : aeroelastic::GafInterpolation::kBeamSpline;
  std::optional<nas::PunchFile> punch;
  if (!punch_path.empty()) {
    punch = nas::read_punch_file(punch_path);
    opt.punch_modes = &*punch;
  }
  opt.progress = [](const std::string& s) { std::cerr << "brace nastran: " << s << "\n"; };
  const nas::DeckResult result = nas::run_deck(deck, opt);
  if (!quiet) nas::print_summary(std::cout, result, deck.files);
  for (const nas::Note& n : result.notes) {
    const auto where = nas::locate(deck.files, n.source);
    std::cerr << "brace nastran: note: " << (n.source.line > 0 ? where.to_string() + ": " : std::string()) << n.text
              << "\n";
  }
  nlohmann::json j = nas::deck_result_to_json(result, deck.files);
  if (!punch_out.empty()) {
    std::ostringstream os;
    std::vector<nas::PunchVector> all;
    for (const auto& s : result.subcases)
      for (auto& v : nas::modes_as_punch(s)) all.push_back(std::move(v));
    nas::write_punch_eigenvectors(os, all, result.subcases.empty() ? "BRACE MODES" : result.subcases[0].request.title);
    if (!fs::path(punch_out).parent_path().empty()) fs::create_directories(fs::path(punch_out).parent_path());
    io::write_text_atomically(punch_out, os.str());
    std::cerr << "brace nastran: wrote " << punch_out << " (" << all.size() << " eigenvectors)\n";
  }
  if (!op4_path.empty() || !dmig_path.empty()) {
    for (const auto& p : {op4_path, dmig_path})
      if (!p.empty() && !fs::path(p).parent_path().empty()) fs::create_directories(fs::path(p).parent_path());
    const auto list = nas::export_gaf(result, op4_path, dmig_path);
    nlohmann::json a = nlohmann::json::array();
    for (const auto& g : list) a.push_back({{"name", g.name}, {"subcase", g.subcase}, {"mach", g.mach}, {"k", g.k}});
    j["gaf_export"] = {{"op4", op4_path},
                       {"dmig", dmig_path},
                       {"matrices", a},
                       {"normalisation", "mass-normalised modes (generalized mass 1)"}};
    if (!op4_path.empty()) std::cerr << "brace nastran: wrote " << op4_path << " (" << list.size() << " matrices)\n";
    if (!dmig_path.empty()) std::cerr << "brace nastran: wrote " << dmig_path << " (" << list.size() << " DMIG)\n";
  }
  std::vector<fs::path> inputs;
  for (const auto& f : deck.files) inputs.emplace_back(f);
  if (!punch_path.empty()) inputs.emplace_back(punch_path);
  const nlohmann::json options{{"aerodynamics", aero},
                               {"skip_unsupported", skip_unsupported},
                               {"p_method", p_method},
                               {"k_interpolation", k_interpolation},
                               {"modes", punch_path.empty() ? "brace" : punch_path}};
  j["provenance"] = io::make_provenance(arguments(), options, inputs).to_json();
  int code = kExitSuccess;
  if (!json_path.empty()) {
    const fs::path parent = fs::path(json_path).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    io::write_json_atomically(json_path, j);
    std::cerr << "brace nastran: wrote " << json_path << "\n";
    if (plots && !j["flutter"].empty()) {
      const fs::path dir = plot_dir.empty()
                               ? fs::path(json_path).parent_path() / (fs::path(json_path).stem().string() + "_plots")
                               : fs::path(plot_dir);
      for (const auto& f : make_plots(json_path, dir, "brace nastran"))
        std::cerr << "brace nastran: wrote " << f << "\n";
    }
  }
  return code;
}

}  // namespace

void register_nastran(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand(
      "nastran",
      "run a NASTRAN deck (SOL 103 modes; SOL 145 / SEFLUTTR / NASTRAN-95 APP AERO SOL 10 flutter with K, KE, PK, "
      "PKNL) and print a NASTRAN-like summary (docs/nastran-cards.md lists the supported cards)");
  auto deck = std::make_shared<std::string>();
  auto json = std::make_shared<std::string>();
  auto plot_dir = std::make_shared<std::string>();
  auto aero = std::make_shared<std::string>("dlm");
  auto skip = std::make_shared<bool>(false);
  auto no_plots = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  auto p_method = std::make_shared<bool>(false);
  auto k_interpolation = std::make_shared<std::string>("linear");
  auto punch = std::make_shared<std::string>();
  auto op4 = std::make_shared<std::string>();
  auto dmig = std::make_shared<std::string>();
  auto punch_out = std::make_shared<std::string>();
  sub->add_option("deck", *deck, "the deck (.bdf, .dat, .nas; INCLUDE files are followed)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--json", *json, "write the result as JSON to this file (atomically)");
  sub->add_option("--plots", *plot_dir, "folder of the V-g/V-f plots (default: next to the JSON, <name>_plots)");
  std::vector<std::string> methods;
  for (const auto& m : aero::unsteady_methods()) methods.emplace_back(m.name);
  sub->add_option("--aero", *aero, "unsteady aerodynamics: " + aero::unsteady_method_names() + " (default dlm, NASTRAN's)")
      ->check(CLI::IsMember(methods));
  sub->add_flag("--skip-unsupported", *skip, "list cards brace does not model and go on (default: they are errors)");
  sub->add_flag("--no-plots", *no_plots, "do not run scripts/plot_flutter.py");
  sub->add_flag("--quiet", *quiet, "do not print the summary");
  sub->add_option("--modes", *punch, "use the SOL 103 eigenvectors of this punch file (.pch) instead of brace's modes")
      ->check(CLI::ExistingFile);
  sub->add_option("--op4", *op4, "write the generalized aerodynamic matrices Q(k) as OP4 text to this file");
  sub->add_option("--dmig", *dmig, "write the generalized aerodynamic matrices Q(k) as DMIG cards to this file");
  sub->add_option("--punch-modes", *punch_out, "write brace's modes as NASTRAN punch eigenvectors (.pch) to this file");
  sub->add_flag("--p-method", *p_method,
                "solve PK requests by brace's p-method on a rational approximation of Q(p) (a cross-check)");
  sub->add_option("--k-interpolation", *k_interpolation,
                  "interpolation of Q(k) in k for the PK methods: linear (piecewise linear in k; default) or spline "
                  "(NASTRAN's PK linear spline of Re Q and Im Q / k); K and KE interpolate linearly")
      ->check(CLI::IsMember({"spline", "linear"}));
  sub->callback([=, &exit_code] {
    for (const std::string* f : {json.get(), op4.get(), dmig.get(), punch_out.get()})
      if (!f->empty()) check_output_file(*f, "brace nastran");
    if (!plot_dir->empty()) check_output_folder(*plot_dir, "brace nastran");
    exit_code = run_nastran(*deck, *json, *plot_dir, *aero, *skip, !*no_plots, *quiet, *p_method, *k_interpolation,
                            *punch, *op4, *dmig, *punch_out);
  });
}

}  // namespace brace::cli
