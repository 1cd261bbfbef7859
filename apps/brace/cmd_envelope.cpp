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
#include "brace/io/results.hpp"
#include "brace/study/envelope.hpp"
#include "cli_common.hpp"

namespace brace::cli {

namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

nlohmann::json speed_json(const study::BoundarySpeed& b) {
  return {{"eas_m_s", b.eas}, {"eas_kt", b.eas / study::kKnot}, {"tas_m_s", b.tas}, {"tas_kt", b.tas / study::kKnot},
          {"mach", b.mach},   {"mach_limited", b.mach_limited}};
}

nlohmann::json required_json(const study::RequiredSpeeds& r) {
  return {{"altitude_m", r.altitude},         {"altitude_ft", r.altitude / sbw::kFoot},
          {"density_kg_m3", r.density},       {"speed_of_sound_m_s", r.speed_of_sound},
          {"cruise", speed_json(r.cruise)},   {"dive", speed_json(r.dive)},
          {"nominal", speed_json(r.nominal)}, {"failure", speed_json(r.failure)}};
}

nlohmann::json optional_json(const std::optional<double>& v, double scale = 1.0) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}

nlohmann::json point_json(const study::EnvelopePoint& p) {
  return {{"altitude_m", p.altitude},
          {"altitude_ft", p.altitude / sbw::kFoot},
          {"density_kg_m3", p.density},
          {"speed_of_sound_m_s", p.speed_of_sound},
          {"status", std::string(to_string(p.status))},
          {"message", p.message},
          {"flutter_tas_m_s", optional_json(p.flutter_tas)},
          {"flutter_eas_m_s", optional_json(p.flutter_eas)},
          {"flutter_eas_kt", optional_json(p.flutter_eas, 1.0 / study::kKnot)},
          {"flutter_mach", optional_json(p.flutter_mach)},
          {"flutter_frequency_hz", optional_json(p.flutter_frequency)},
          {"flutter_mode", p.flutter_mode >= 0 ? nlohmann::json(p.flutter_mode + 1) : nlohmann::json(nullptr)},
          {"divergence_tas_m_s", optional_json(p.divergence_tas)},
          {"dlm_mach", p.dlm_mach},
          {"mach_iterations", p.mach_iterations},
          {"mach_converged", p.mach_converged},
          {"required_eas_m_s", p.required_eas},
          {"required_eas_kt", p.required_eas / study::kKnot},
          {"required_mach", p.required_mach},
          {"margin", optional_json(p.margin)},
          {"aero_valid", p.aero_valid},
          {"note", p.note}};
}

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
                     "YAML strut-braced-wing models are not read by this build (include/brace/io/sbw_yaml.hpp is not "
                     "there yet); run `brace envelope` without a model for the built-in aircraft");
  const sbw::SbwConfiguration config = sbw::SbwConfiguration::seed_reference();
  study::FlutterEnvelopeOptions o;
  for (double ft : a.altitudes_ft) o.altitudes.push_back(ft * sbw::kFoot);
  o.fuel_masses = a.fuel_masses;
  o.rules.dive_mach_rule = a.dive_mach_rule == "ratio" ? study::DiveMachRule::kRatio : study::DiveMachRule::kMargin;
  o.reference.mach_limit = a.mach_limit;
  o.reference.aic_cache = std::make_shared<aero::AicCache>();
  std::function<void(const std::string&)> progress;
  if (!a.quiet) progress = [](const std::string& s) { std::cerr << "brace envelope: " << s << "\n" << std::flush; };
  const study::FlutterEnvelopeResult r = study::run_flutter_envelope(config, o, progress);
  std::cout << r.report();

  // A dense boundary for the plots (every 500 ft from sea level to the top altitude).
  const study::FlightEnvelope env(r.speeds, r.rules);
  const double top = r.required.empty() ? 45000.0 * sbw::kFoot : r.required.back().altitude;
  nlohmann::json boundary = nlohmann::json::array();
  for (double ft = 0.0; ft * sbw::kFoot <= top + 1e-6; ft += 500.0)
    boundary.push_back(required_json(env.at(ft * sbw::kFoot)));

  auto corner = [](const std::optional<double>& h) {
    return h ? nlohmann::json{{"altitude_m", *h}, {"altitude_ft", *h / sbw::kFoot}} : nlohmann::json(nullptr);
  };
  nlohmann::json j{{"model", "built-in strut-braced wing: seed Table 2.1 with the choices of docs/sbw-reference.md"},
                   {"rules",
                    {{"dive_ratio", r.rules.dive_ratio},
                     {"dive_mach_rule", r.rules.dive_mach_rule == study::DiveMachRule::kRatio ? "ratio" : "margin"},
                     {"dive_mach_margin", r.rules.dive_mach_margin},
                     {"enlargement", r.rules.enlargement},
                     {"limit_to_mach_one", r.rules.limit_to_mach_one},
                     {"failure_cruise_factor", r.rules.failure_cruise_factor},
                     {"failure_mach_increment", r.rules.failure_mach_increment},
                     {"cite", "14 CFR 25.335(b), 25.629(b)(1), 25.629(b)(2); seed Appendix B (docs/envelope.md)"}}},
                   {"design_speeds",
                    {{"cruise_eas_m_s", r.speeds.cruise_eas},
                     {"cruise_eas_kt", r.speeds.cruise_eas / study::kKnot},
                     {"cruise_mach", r.speeds.cruise_mach},
                     {"dive_eas_m_s", r.speeds.dive_eas},
                     {"dive_eas_kt", r.speeds.dive_eas / study::kKnot},
                     {"dive_mach", r.speeds.dive_mach}}},
                   {"corners",
                    {{"cruise", corner(r.corners.cruise)},
                     {"dive", corner(r.corners.dive)},
                     {"nominal", corner(r.corners.nominal)},
                     {"nominal_mach", r.corners.nominal_mach},
                     {"nominal_capped_at_mach_1", r.corners.nominal_capped},
                     {"failure_low", corner(r.corners.failure_low)}}},
                   {"mach_limit", o.reference.mach_limit},
                   {"mach_quantum", o.reference.mach_quantum},
                   {"pk_sweep_eas_m_s", {o.eas_min, o.eas_max, o.eas_step}},
                   {"reference_chord_m", r.reference_chord},
                   {"fuel_masses_kg", r.fuel_masses},
                   {"boundary", boundary},
                   {"notes", r.notes},
                   {"reuse",
                    {{"aic_computed", r.aic_misses},
                     {"aic_reused", r.aic_hits},
                     {"gaf_computed", r.gaf_misses},
                     {"gaf_reused", r.gaf_hits}}}};
  nlohmann::json req = nlohmann::json::array();
  for (const auto& q : r.required) req.push_back(required_json(q));
  j["required"] = req;
  nlohmann::json curves = nlohmann::json::array();
  io::CsvWriter csv({"curve",
                     "case",
                     "fuel_kg",
                     "requirement",
                     "altitude_m",
                     "altitude_ft",
                     "density_kg_m3",
                     "speed_of_sound_m_s",
                     "required_eas_m_s",
                     "required_eas_kt",
                     "required_mach",
                     "flutter_tas_m_s",
                     "flutter_eas_m_s",
                     "flutter_eas_kt",
                     "flutter_mach",
                     "dlm_mach",
                     "flutter_frequency_hz",
                     "flutter_mode",
                     "margin",
                     "status",
                     "aero_valid",
                     "note"});
  int worst = kExitSuccess;
  for (const auto& c : r.curves) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : c.points) {
      pts.push_back(point_json(p));
      // A point that failed without a flutter speed sets the exit code; unconverged PK roots
      // beside a found crossing are a note of the point (and its status in the files).
      if (!p.flutter_tas && p.status != Status::kSuccess && p.status != Status::kNoSolution)
        worst = std::max(worst, exit_code_of(p.status));
      const double nan = std::numeric_limits<double>::quiet_NaN();
      csv.add_row({c.label,
                   study::to_string(c.kind),
                   c.fuel_mass,
                   c.requirement,
                   p.altitude,
                   p.altitude / sbw::kFoot,
                   p.density,
                   p.speed_of_sound,
                   p.required_eas,
                   p.required_eas / study::kKnot,
                   p.required_mach,
                   p.flutter_tas.value_or(nan),
                   p.flutter_eas.value_or(nan),
                   p.flutter_eas ? *p.flutter_eas / study::kKnot : nan,
                   p.flutter_mach.value_or(nan),
                   p.dlm_mach,
                   p.flutter_frequency.value_or(nan),
                   static_cast<std::int64_t>(p.flutter_mode + 1),
                   p.margin.value_or(nan),
                   std::string(to_string(p.status)),
                   static_cast<std::int64_t>(p.aero_valid ? 1 : 0),
                   p.note});
    }
    curves.push_back({{"label", c.label},
                      {"case", study::to_string(c.kind)},
                      {"fuel_mass_kg", c.fuel_mass},
                      {"requirement", c.requirement},
                      {"min_margin", optional_json(c.min_margin)},
                      {"min_margin_altitude_m", optional_json(c.min_margin_altitude)},
                      {"min_margin_altitude_ft", optional_json(c.min_margin_altitude, 1.0 / sbw::kFoot)},
                      {"min_margin_aero_valid", c.min_margin_aero_valid},
                      {"points", pts}});
  }
  j["curves"] = curves;
  if (const auto* crit = r.critical_curve())
    j["minimum_margin"] = {{"curve", crit->label},
                           {"margin", *crit->min_margin},
                           {"altitude_m", *crit->min_margin_altitude},
                           {"altitude_ft", *crit->min_margin_altitude / sbw::kFoot},
                           {"aero_valid", crit->min_margin_aero_valid}};
  nlohmann::json st = nlohmann::json::object();
  for (const auto& [k, v] : r.seconds) st[k] = v;
  j["seconds"] = st;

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
  std::cout << "\nresults written to " << a.out << "/:";
  for (const auto& w : written) std::cout << " " << w;
  std::cout << "\n";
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
  sub->callback([a, &exit_code] { exit_code = run_envelope(*a); });
}

}  // namespace brace::cli
