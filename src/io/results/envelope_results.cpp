// The FAR 25.629 envelope and flutter boundary as JSON and CSV (see envelope_results.hpp).
#include "brace/io/results/envelope_results.hpp"

#include <cstdint>
#include <limits>

#include "brace/sbw/configuration.hpp"

namespace brace::io {

namespace {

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

nlohmann::json point_json(const sbw::EnvelopePoint& p) {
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


}  // namespace

EnvelopeFiles envelope_files(const sbw::FlutterEnvelopeResult& r, const sbw::FlutterEnvelopeOptions& o) {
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
  for (const auto& c : r.curves) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : c.points) {
      pts.push_back(point_json(p));
      const double nan = std::numeric_limits<double>::quiet_NaN();
      csv.add_row({c.label,
                   sbw::to_string(c.kind),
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
                      {"case", sbw::to_string(c.kind)},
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

  return {std::move(j), std::move(csv)};
}

}  // namespace brace::io
