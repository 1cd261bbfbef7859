// `brace envelope [MODEL.yaml]`: the 14 CFR 25.629 flutter boundary of the strut-braced wing
// (seed Appendix B, Figs 2.16 / 5.11): the required envelope (25.335 design speeds, the 15 %
// enlargement of 25.629(b)(1), the failure envelope of (b)(2)) and the flutter speed at matched
// points per altitude with and without P Kg, with and without the strut, with and without fuel.
// Writes envelope.json (provenance), envelope.csv and the plots of scripts/plot_envelope.py.
#include <fmt/format.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "brace/core/error.hpp"
#include "brace/io/results/envelope_results.hpp"
#include "brace/io/results/results.hpp"
#include "brace/sbw/flutter_envelope.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Args {
  std::string model;
  std::vector<double> altitudes_ft;
  std::vector<double> fuel_masses;
  std::string out = "brace-envelope";
  std::string dive_mach_rule = "margin";
  double mach_limit = 0.95;
  bool quiet = false, no_plots = false;
};

int run_envelope(const Args& a) {
  const auto t0 = Clock::now();
  if (!a.model.empty())
    throw InputError(SourceLocation{a.model, 0, 0, ""},
                     "YAML strut-braced-wing models are not read by this build (include/brace/io/yaml/sbw_yaml.hpp is not "
                     "there yet); run `brace envelope` without a model for the built-in aircraft");
  const sbw::SbwConfiguration config = sbw::SbwConfiguration::seed_reference();
  sbw::FlutterEnvelopeOptions o;
  for (double ft : a.altitudes_ft) o.altitudes.push_back(ft * sbw::kFoot);
  o.fuel_masses = a.fuel_masses;
  o.rules.dive_mach_rule = a.dive_mach_rule == "ratio" ? study::DiveMachRule::kRatio : study::DiveMachRule::kMargin;
  o.reference.mach_limit = a.mach_limit;
  o.reference.aic_cache = std::make_shared<aero::AicCache>();
  std::function<void(const std::string&)> progress;
  if (!a.quiet) progress = [](const std::string& s) { std::cerr << "brace envelope: " << s << "\n" << std::flush; };
  const sbw::FlutterEnvelopeResult r = sbw::run_flutter_envelope(config, o, progress);
  std::cout << r.report();

  io::EnvelopeFiles files = io::envelope_files(r, o);
  nlohmann::json& j = files.json;
  int worst = kExitSuccess;
  // A point that failed without a flutter speed sets the exit code; unconverged PK roots beside
  // a found crossing are a note of the point (and its status in the files).
  for (const auto& c : r.curves)
    for (const auto& p : c.points)
      if (!p.flutter_tas && p.status != Status::kSuccess && p.status != Status::kNoSolution)
        worst = std::max(worst, exit_code_of(p.status));
  const io::CsvWriter& csv = files.csv;

  const fs::path dir(a.out);
  fs::create_directories(dir);
  std::vector<std::string> written;
  csv.write(dir / "envelope.csv");
  written.push_back("envelope.csv");
  nlohmann::json options{{"altitudes_ft", a.altitudes_ft},
                         {"fuel_masses_kg", r.fuel_masses},
                         {"dive_mach_rule", a.dive_mach_rule},
                         {"mach_limit", a.mach_limit},
                         {"output", a.out}};
  nlohmann::json p = io::make_provenance(arguments(), options, {}).to_json();
  p["model"] = j["model"];
  j["provenance"] = p;
  io::write_json_atomically(dir / "envelope.json", j);
  written.insert(written.begin(), "envelope.json");
  if (!a.no_plots)
    for (const auto& f : make_plots(dir / "envelope.json", dir, "brace envelope", "plot_envelope.py")) written.push_back(fs::path(f).filename().string());
  std::cout << "\n";
  finish_results_folder(dir, written);
  std::cerr << fmt::format("brace envelope: done in {:.1f} s\n",
                           std::chrono::duration<double>(Clock::now() - t0).count());
  return worst;
}

}  // namespace

void register_envelope(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand(
      "envelope",
      "the 14 CFR 25.629 flutter boundary of the strut-braced wing (seed Appendix B, Figs 2.16 / 5.11): required "
      "envelope (25.335 V_C/V_D, 1.15 V_D, failure case) and matched-point flutter speeds vs altitude with and "
      "without P Kg, the strut and fuel; writes envelope.json/.csv and plots");
  auto a = std::make_shared<Args>();
  sub->add_option("model", a->model, "strut-braced wing model (YAML); omitted: the built-in aircraft (seed Table 2.1)")
      ->check(CLI::ExistingFile);
  sub->add_option("--altitudes", a->altitudes_ft,
                  "altitudes [ft, geometric], increasing (default 0 .. 45,000 every 5,000)")
      ->check(CLI::Range(-1600.0, 65000.0));
  sub->add_option("--fuel", a->fuel_masses,
                  "fuel masses in the half wing [kg] (default: 0 and the full tank of docs/envelope.md)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--dive-mach-rule", a->dive_mach_rule,
                  "M_D from 25.335(b): 'margin' (M_C + 0.07, default) or 'ratio' (M_C / 0.8, the seed's Eq. B.3)")
      ->check(CLI::IsMember({"margin", "ratio"}));
  sub->add_option("--mach-limit", a->mach_limit,
                  "largest Mach of the linear DLM; above it points are flagged transonic (default 0.95)")
      ->check(CLI::Range(0.5, 0.99));
  sub->add_option("-o,--output", a->out, "results folder (created if needed; default brace-envelope)");
  sub->add_flag("--quiet", a->quiet, "no progress lines");
  sub->add_flag("--no-plots", a->no_plots, "do not run scripts/plot_envelope.py");
  sub->callback([a, &exit_code] {
    check_output_folder(a->out, "brace envelope");
    exit_code = run_envelope(*a);
  });
}

}  // namespace brace::cli
