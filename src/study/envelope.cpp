// The 14 CFR 25.629 aeroelastic stability envelope and the flutter boundary (see envelope.hpp).
#include "brace/study/envelope.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include <cstdarg>
#include <cstdio>

#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/aeroelastic/flutter_chain.hpp"
#include "brace/core/error.hpp"
#include "brace/core/timing.hpp"
#include "brace/geometry/lifting_surface.hpp"
#include "brace/sbw/generator.hpp"
#include "brace/structure/assembly.hpp"

namespace brace::study {

namespace atm = brace::aeroelastic;

namespace {

using Clock = SteadyClock;

// printf into a std::string (the study module does not link fmt).
[[gnu::format(printf, 1, 2)]] std::string strf(const char* format, ...) {
  char buf[1024];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return std::string(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
}

std::string num(double v) { return strf("%.6g", v); }

void require(bool ok, const std::string& field, double value, const std::string& rule) {
  if (!ok) throw ArgumentError(field + " = " + num(value) + ": " + rule);
}

atm::AtmosphereState isa(double altitude) {
  if (!std::isfinite(altitude)) throw ArgumentError("altitude = " + num(altitude) + ": must be finite");
  return atm::standard_atmosphere(atm::GeometricAltitude{altitude});
}

// The geopotential altitude of an ISA pressure [Pa] (inverse of the hydrostatic closed forms of
// US SA 1976 Eqs 33a/33b in the two layers); empty outside -500 m' .. 20 km'.
std::optional<double> geopotential_of_pressure(double p) {
  const double p_top = atm::standard_atmosphere(atm::GeopotentialAltitude{atm::kMaximumAltitude}).pressure;
  const double p_bottom = atm::standard_atmosphere(atm::GeopotentialAltitude{atm::kMinimumAltitude}).pressure;
  if (!(p >= p_top && p <= p_bottom)) return std::nullopt;
  const double p11 = atm::standard_atmosphere(atm::GeopotentialAltitude{atm::kTropopauseAltitude}).pressure;
  const double g = atm::kStandardGravity, r = atm::kAirGasConstant, lapse = atm::kTroposphereLapseRate;
  double h = 0.0;
  if (p >= p11)  // troposphere: p = p0 (T / T0)^(-g0 / (L R)), T = T0 + L H
    h = atm::kSeaLevelTemperature / lapse * (std::pow(p / atm::kSeaLevelPressure, -lapse * r / g) - 1.0);
  else  // isothermal: p = p11 exp(-g0 (H - 11 km') / (R T11))
    h = atm::kTropopauseAltitude - r * atm::kTropopauseTemperature / g * std::log(p / p11);
  return std::clamp(h, atm::kMinimumAltitude, atm::kMaximumAltitude);
}

std::vector<double> default_altitudes() {
  std::vector<double> h;
  for (int ft = 0; ft <= 45000; ft += 5000) h.push_back(ft * sbw::kFoot);
  return h;
}

// sbw's default k list (reference_analysis.cpp, default_ks), used when the options give none.
std::vector<double> default_ks() {
  return {0.0, 0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.13, 0.16, 0.2, 0.25, 0.3, 0.4, 0.6, 0.9, 1.2};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Rules and design speeds

void EnvelopeRules::validate() const {
  require(dive_ratio > 0.0 && dive_ratio <= 1.0, "EnvelopeRules.dive_ratio", dive_ratio, "must be in (0, 1]");
  require(dive_mach_margin >= 0.0 && dive_mach_margin < 1.0, "EnvelopeRules.dive_mach_margin", dive_mach_margin,
          "must be in [0, 1)");
  require(enlargement >= 1.0 && enlargement < 2.0, "EnvelopeRules.enlargement", enlargement, "must be in [1, 2)");
  require(failure_cruise_factor >= 1.0 && failure_cruise_factor < 2.0, "EnvelopeRules.failure_cruise_factor",
          failure_cruise_factor, "must be in [1, 2)");
  require(failure_mach_increment >= 0.0 && failure_mach_increment < 1.0, "EnvelopeRules.failure_mach_increment",
          failure_mach_increment, "must be in [0, 1)");
}

void DesignSpeeds::validate() const {
  require(cruise_eas > 0.0 && std::isfinite(cruise_eas), "DesignSpeeds.cruise_eas", cruise_eas, "must be > 0 [m/s]");
  require(cruise_mach > 0.0 && cruise_mach < 1.0, "DesignSpeeds.cruise_mach", cruise_mach, "must be in (0, 1)");
  require(dive_eas >= cruise_eas && std::isfinite(dive_eas), "DesignSpeeds.dive_eas", dive_eas,
          "must be >= cruise_eas = " + num(cruise_eas) + " m/s");
  require(dive_mach >= cruise_mach && dive_mach < 3.0, "DesignSpeeds.dive_mach", dive_mach,
          "must be >= cruise_mach = " + num(cruise_mach) + " (and < 3)");
}

DesignSpeeds DesignSpeeds::from_cruise(double cruise_mach, double crossover_altitude, const EnvelopeRules& rules) {
  rules.validate();
  require(cruise_mach > 0.0 && cruise_mach < 1.0, "cruise_mach", cruise_mach, "must be in (0, 1)");
  DesignSpeeds s;
  s.cruise_mach = cruise_mach;
  s.cruise_eas = equivalent_airspeed_at_mach(cruise_mach, crossover_altitude);
  s.dive_eas = s.cruise_eas / rules.dive_ratio;
  s.dive_mach = rules.dive_mach_rule == DiveMachRule::kRatio ? cruise_mach / rules.dive_ratio
                                                             : cruise_mach + rules.dive_mach_margin;
  return s;
}

DesignSpeeds DesignSpeeds::from_aircraft(const sbw::SbwConfiguration& config, const EnvelopeRules& rules) {
  return from_cruise(config.cruise_mach, config.cruise_altitude, rules);
}

double equivalent_airspeed_at_mach(double mach, double altitude) {
  require(mach >= 0.0 && std::isfinite(mach), "mach", mach, "must be >= 0");
  const auto s = isa(altitude);
  return mach * std::sqrt(atm::kAirHeatCapacityRatio * s.pressure / atm::kSeaLevelDensity);
}

double mach_at_equivalent_airspeed(double equivalent_airspeed, double altitude) {
  require(equivalent_airspeed >= 0.0 && std::isfinite(equivalent_airspeed), "equivalent_airspeed", equivalent_airspeed,
          "must be >= 0 [m/s]");
  const auto s = isa(altitude);
  return equivalent_airspeed / std::sqrt(atm::kAirHeatCapacityRatio * s.pressure / atm::kSeaLevelDensity);
}

std::optional<double> crossover_altitude(double equivalent_airspeed, double mach) {
  require(equivalent_airspeed > 0.0 && std::isfinite(equivalent_airspeed), "equivalent_airspeed", equivalent_airspeed,
          "must be > 0 [m/s]");
  require(mach > 0.0 && std::isfinite(mach), "mach", mach, "must be > 0");
  const double p =
      atm::kSeaLevelDensity * equivalent_airspeed * equivalent_airspeed / (atm::kAirHeatCapacityRatio * mach * mach);
  const auto h = geopotential_of_pressure(p);
  if (!h) return std::nullopt;
  return atm::geometric_from_geopotential(*h);
}

// ---------------------------------------------------------------------------------------------
// The envelope

FlightEnvelope::FlightEnvelope(const DesignSpeeds& speeds, const EnvelopeRules& rules)
    : speeds_(speeds), rules_(rules) {
  speeds_.validate();
  rules_.validate();
  corners_.cruise = crossover_altitude(speeds_.cruise_eas, speeds_.cruise_mach);
  corners_.dive = crossover_altitude(speeds_.dive_eas, speeds_.dive_mach);
  corners_.nominal_mach = rules_.enlargement * speeds_.dive_mach;
  // 25.629(b)(1): "may be limited to Mach 1.0 when M_D is less than 1.0 at all design altitudes".
  if (rules_.limit_to_mach_one && speeds_.dive_mach < 1.0 && corners_.nominal_mach > 1.0) {
    corners_.nominal_mach = 1.0;
    corners_.nominal_capped = true;
  }
  corners_.nominal = crossover_altitude(rules_.enlargement * speeds_.dive_eas, corners_.nominal_mach);
  corners_.failure_low = crossover_altitude(rules_.failure_cruise_factor * speeds_.cruise_eas, speeds_.cruise_mach);
}

RequiredSpeeds FlightEnvelope::at(double altitude) const {
  const auto s = isa(altitude);
  RequiredSpeeds r;
  r.altitude = altitude;
  r.density = s.density;
  r.speed_of_sound = s.speed_of_sound;
  const double q = std::sqrt(atm::kAirHeatCapacityRatio * s.pressure / atm::kSeaLevelDensity);  // V_E at M 1
  const double to_tas = std::sqrt(atm::kSeaLevelDensity / s.density);
  auto boundary = [&](double eas_line, double mach_line) {
    BoundarySpeed b;
    b.mach_limited = mach_line * q < eas_line;
    b.eas = std::min(eas_line, mach_line * q);
    b.tas = b.eas * to_tas;
    b.mach = b.tas / s.speed_of_sound;
    return b;
  };
  r.cruise = boundary(speeds_.cruise_eas, speeds_.cruise_mach);
  r.dive = boundary(speeds_.dive_eas, speeds_.dive_mach);
  // Union of the enlargements at constant Mach (min(k V_D, V_E(M_D))) and at constant altitude
  // (min(k V_D, V_E(k M_D))): the latter contains the former; capped at M 1.0 when allowed.
  r.nominal = boundary(rules_.enlargement * speeds_.dive_eas, corners_.nominal_mach);

  // 25.629(b)(2)(ii): k V_C at constant altitude up to h_a (k V_C meets the M_C line), linear in
  // EAS to M_C + dM at the V_C/M_C crossover h_C, then M_C + dM.
  const double vc_k = rules_.failure_cruise_factor * speeds_.cruise_eas;
  const double m_inc = speeds_.cruise_mach + rules_.failure_mach_increment;
  BoundarySpeed ii;
  if (corners_.failure_low && corners_.cruise && altitude > *corners_.failure_low) {
    if (altitude >= *corners_.cruise || *corners_.cruise <= *corners_.failure_low) {
      ii.eas = m_inc * q;
      ii.mach_limited = true;
    } else {
      const double v_top = equivalent_airspeed_at_mach(m_inc, *corners_.cruise);
      const double t = (altitude - *corners_.failure_low) / (*corners_.cruise - *corners_.failure_low);
      ii.eas = vc_k + t * (v_top - vc_k);
    }
  } else {
    ii.eas = std::min(vc_k, m_inc * q);
    ii.mach_limited = m_inc * q < vc_k;
  }
  ii.tas = ii.eas * to_tas;
  ii.mach = ii.tas / s.speed_of_sound;
  // "any airspeed up to the greater airspeed defined by (i) the V_D/M_D envelope ... or (ii)"
  r.failure = r.dive.eas >= ii.eas ? r.dive : ii;
  return r;
}

// ---------------------------------------------------------------------------------------------
// The flutter boundary

double full_fuel_mass(const sbw::SbwConfiguration& c, double usable_fraction, double fuel_density) {
  require(usable_fraction > 0.0 && usable_fraction <= 1.0, "usable_fraction", usable_fraction, "must be in (0, 1]");
  require(fuel_density > 0.0 && std::isfinite(fuel_density), "fuel_density", fuel_density, "must be > 0 [kg/m^3]");
  require(c.half_span > 0.0 && c.root_chord > 0.0 && c.tip_chord > 0.0, "half_span", c.half_span,
          "the planform must be valid (half span and chords > 0)");
  const double y0 = c.wing_root_y, y1 = c.fuel_outboard_eta * c.half_span;
  require(y1 > y0, "fuel_outboard_eta", c.fuel_outboard_eta, "must put the outboard tank end beyond wing_root_y");
  const double box = c.wing_box.rear_spar - c.wing_box.front_spar;
  // A(y) = box c(y)^2 (t/c)(y) is a cubic in y: Simpson's rule is exact.
  auto area = [&](double y) { return box * c.chord(y) * c.chord(y) * c.thickness_ratio(y); };
  const double volume = (y1 - y0) / 6.0 * (area(y0) + 4.0 * area(0.5 * (y0 + y1)) + area(y1));
  return usable_fraction * fuel_density * volume;
}

std::string to_string(EnvelopeCase c) {
  switch (c) {
    case EnvelopeCase::kWithPreload:
      return "with P Kg";
    case EnvelopeCase::kWithoutPreload:
      return "without P Kg";
    case EnvelopeCase::kCantilever:
      return "cantilever";
  }
  return "?";
}

void FlutterEnvelopeOptions::validate() const {
  rules.validate();
  if (speeds) speeds->validate();
  for (std::size_t i = 0; i < altitudes.size(); ++i) {
    require(std::isfinite(altitudes[i]), "FlutterEnvelopeOptions.altitudes[" + std::to_string(i) + "]", altitudes[i],
            "must be finite [m]");
    if (i > 0)
      require(altitudes[i] > altitudes[i - 1], "FlutterEnvelopeOptions.altitudes[" + std::to_string(i) + "]",
              altitudes[i], "must increase strictly");
    (void)isa(altitudes[i]);  // domain
  }
  for (std::size_t i = 0; i < fuel_masses.size(); ++i)
    require(fuel_masses[i] >= 0.0 && std::isfinite(fuel_masses[i]),
            "FlutterEnvelopeOptions.fuel_masses[" + std::to_string(i) + "]", fuel_masses[i], "must be >= 0 [kg]");
  if (cases.empty()) throw ArgumentError("FlutterEnvelopeOptions.cases is empty: name at least one case");
  require(eas_min > 0.0, "FlutterEnvelopeOptions.eas_min", eas_min, "must be > 0 [m/s]");
  require(eas_max > eas_min, "FlutterEnvelopeOptions.eas_max", eas_max, "must be > eas_min = " + num(eas_min));
  require(eas_step > 0.0 && (eas_max - eas_min) / eas_step <= 5000.0, "FlutterEnvelopeOptions.eas_step", eas_step,
          "must be > 0 with at most 5000 steps");
  reference.validate();
}

const EnvelopeCurve* FlutterEnvelopeResult::critical_curve() const {
  const EnvelopeCurve* best = nullptr;
  for (const auto& c : curves)
    if (c.min_margin && (!best || *c.min_margin < *best->min_margin)) best = &c;
  return best;
}

namespace {

// One structural model of the boundary: modal model on its mesh, Q(k) per Mach (cached).
struct CaseModel {
  EnvelopeCase kind;
  const sbw::SbwModel* model = nullptr;
  aeroelastic::ModalModel modal;
  std::map<double, aeroelastic::GafTable> gaf;  // by DLM Mach
  std::optional<double> mach_guess;             // the Mach of this case's last point
};

struct Solver {
  const FlutterEnvelopeOptions& o;
  std::vector<double> ks;
  double b = 0.0;
  aero::AicCache& cache;
  double last_mach = 0.0;  // of the last matched point of any case: the first guess of a new case
  long gaf_hits = 0, gaf_misses = 0;

  const aeroelastic::GafTable& gaf(CaseModel& c, double mach) {
    auto it = c.gaf.find(mach);
    if (it != c.gaf.end()) {
      ++gaf_hits;
      return it->second;
    }
    ++gaf_misses;
    aeroelastic::GafOptions go;
    go.aero.method = aero::UnsteadyMethod::kDlm;
    go.aero.reference_semichord = b;
    go.reduced_frequencies = ks;
    return c.gaf.emplace(mach, aeroelastic::gaf_table(c.modal.shapes, c.model->mesh, mach, go, &cache)).first->second;
  }

  // PK at one density and DLM Mach; fills the flutter fields of p.
  void solve(CaseModel& c, double mach, EnvelopePoint& p) {
    aeroelastic::FlutterOptions fo;
    fo.method = aeroelastic::FlutterMethod::kPK;
    fo.densities = {p.density};
    fo.reference_density = atm::kSeaLevelDensity;
    const double to_tas = std::sqrt(atm::kSeaLevelDensity / p.density);
    for (double v = o.eas_min; v <= o.eas_max + 1e-9; v += o.eas_step) fo.velocities.push_back(v * to_tas);
    const aeroelastic::FlutterResult r = aeroelastic::solve_flutter(c.modal.structure, gaf(c, mach), fo);
    p.dlm_mach = mach;
    p.flutter_tas.reset();
    p.flutter_eas.reset();
    p.flutter_frequency.reset();
    p.divergence_tas.reset();
    p.flutter_mode = -1;
    p.status = r.status;
    p.message = r.message;
    p.pk_notes = r.notes;
    const aeroelastic::CriticalCrossings x = aeroelastic::critical_crossings(r);
    if (x.flutter) {
      p.flutter_tas = x.flutter->velocity;
      p.flutter_eas = x.flutter->velocity / to_tas;
      p.flutter_frequency = x.flutter->frequency_hz;
      p.flutter_mode = x.flutter_mode;
    }
    if (x.divergence) p.divergence_tas = x.divergence->velocity;
    if (!p.flutter_tas) {
      p.status = Status::kNoSolution;
      p.message = strf("no flutter crossing for EAS %g..%g m/s (TAS %.1f..%.1f m/s) at M %g", o.eas_min,
                       fo.velocities.back() / to_tas, fo.velocities.front(), fo.velocities.back(), mach);
    } else if (p.status == Status::kNoSolution) {
      p.status = Status::kSuccess;
    }
  }

  // The matched point: M = min(limit, V_f / a), from the case's last Mach.
  EnvelopePoint matched(CaseModel& c, const RequiredSpeeds& req) {
    EnvelopePoint p;
    p.altitude = req.altitude;
    p.density = req.density;
    p.speed_of_sound = req.speed_of_sound;
    const sbw::ReferenceOptions& ro = o.reference;
    aeroelastic::MatchedMachOptions mo;  // the matched-Mach loop of every front end
    mo.guess = c.mach_guess.value_or(last_mach);
    mo.speed_of_sound = req.speed_of_sound;
    mo.mach_limit = ro.mach_limit;
    mo.max_iterations = ro.mach_iterations;
    mo.quantum = ro.mach_quantum;
    const aeroelastic::MatchedMachResult m = aeroelastic::match_mach(
        [&](double mach) {
          solve(c, mach, p);
          return p.flutter_tas;
        },
        mo);
    p.mach_iterations = m.evaluations;
    p.mach_converged = m.matched;
    if (p.flutter_tas) {
      c.mach_guess = p.dlm_mach;
      last_mach = p.dlm_mach;
      p.flutter_mach = *p.flutter_tas / req.speed_of_sound;
    }
    return p;
  }
};

void finish_point(EnvelopePoint& p, const BoundarySpeed& need, const sbw::ReferenceOptions& ro, double eas_max) {
  p.required_eas = need.eas;
  p.required_mach = need.mach;
  std::vector<std::string> notes;
  if (p.flutter_eas) p.margin = *p.flutter_eas / need.eas - 1.0;
  if (p.flutter_mach && *p.flutter_mach > ro.mach_limit + 1e-12) {
    p.aero_valid = false;
    notes.push_back(strf("V_f/a = %.3f > %g: Q(k) at M %g; linear subsonic DLM not valid (%s)", *p.flutter_mach,
                         ro.mach_limit, p.dlm_mach, *p.flutter_mach >= 1.0 ? "supersonic" : "transonic"));
  }
  if (!p.mach_converged)
    notes.push_back(strf("matched Mach not converged in %d iterations (last M %g)", p.mach_iterations, p.dlm_mach));
  if (p.status == Status::kNotConverged)
    notes.push_back("PK: " + (p.pk_notes.empty() ? p.message : p.pk_notes.front()) +
                    (p.pk_notes.size() > 1 ? strf(" (+%zu more)", p.pk_notes.size() - 1) : std::string()));
  if (need.mach > ro.mach_limit)
    notes.push_back(strf("the requirement is at M %.3f (> %g, transonic)", need.mach, ro.mach_limit));
  if (p.status == Status::kNoSolution && p.flutter_eas == std::nullopt)
    notes.push_back(
        strf("no flutter up to EAS %g m/s: margin >= %.1f %%", eas_max, 100.0 * (eas_max / need.eas - 1.0)));
  for (std::size_t i = 0; i < notes.size(); ++i) p.note += (i ? "; " : "") + notes[i];
}

}  // namespace

FlutterEnvelopeResult run_flutter_envelope(const sbw::SbwConfiguration& config, const FlutterEnvelopeOptions& options,
                                           const std::function<void(const std::string&)>& progress) {
  config.validate();
  options.validate();
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  const auto t_all = Clock::now();
  FlutterEnvelopeResult out;
  out.rules = options.rules;
  out.speeds = options.speeds ? *options.speeds : DesignSpeeds::from_aircraft(config, options.rules);
  const FlightEnvelope env(out.speeds, out.rules);
  out.corners = env.corners();
  const std::vector<double> altitudes = options.altitudes.empty() ? default_altitudes() : options.altitudes;
  for (double h : altitudes) out.required.push_back(env.at(h));
  out.fuel_masses =
      options.fuel_masses.empty() ? std::vector<double>{0.0, full_fuel_mass(config)} : options.fuel_masses;

  const bool want_cantilever =
      std::find(options.cases.begin(), options.cases.end(), EnvelopeCase::kCantilever) != options.cases.end();
  sbw::ReferenceOptions ro = options.reference;
  ro.run_flutter = false;
  ro.run_buckling = false;
  ro.k_method = false;
  ro.cantilever = want_cantilever;
  auto cache = ro.aic_cache ? ro.aic_cache : std::make_shared<aero::AicCache>();
  const long hits0 = cache->hits(), misses0 = cache->misses();
  Solver solver{options, ro.reduced_frequencies.empty() ? default_ks() : ro.reduced_frequencies, 0.0, *cache,
                config.cruise_mach};

  // The strutless model does not depend on the fuel's effect on trim, only on its mass.
  for (double fuel : out.fuel_masses) {
    auto t0 = Clock::now();
    sbw::SbwConfiguration cf = config;
    cf.fuel_mass = fuel;
    const std::string fuel_label = fuel > 0.0 ? strf("fuel %.0f kg", fuel) : std::string("zero fuel");
    say(strf("%s: model, trim at the cruise condition, modes", fuel_label.c_str()));
    const sbw::ReferenceResult ref = sbw::run_reference_analysis(cf, ro);
    out.reference_chord = ref.reference_chord;
    solver.b = 0.5 * ref.reference_chord;
    if (ref.trim.status != Status::kSuccess)
      out.notes.push_back(fuel_label + ": trim " + std::string(to_string(ref.trim.status)) +
                          ": the 'with P Kg' modes are those without the preload");
    sbw::SbwModel cantilever_model;
    if (want_cantilever) {
      sbw::GeneratorOptions g = ro.generator;
      g.include_strut = false;
      cantilever_model = sbw::build_sbw_model(cf, g);
    }
    out.seconds.emplace_back(fuel_label + ": model, trim, modes", seconds_since(t0));

    t0 = Clock::now();
    std::vector<CaseModel> models;
    std::vector<std::size_t> curve_of;
    for (EnvelopeCase k : options.cases) {
      const sbw::SbwModel& m = k == EnvelopeCase::kCantilever ? cantilever_model : ref.model;
      const sbw::FlutterCase& fc = k == EnvelopeCase::kWithPreload      ? ref.with_preload
                                   : k == EnvelopeCase::kWithoutPreload ? ref.without_preload
                                                                        : ref.cantilever;
      aeroelastic::ModalModelResult mr = aeroelastic::modal_model_for_mesh(fc.modes, m.mesh, m.model, {}, m.splines);
      const aeroelastic::SplineTransfer& transfer = mr.transfer;
      EnvelopeCurve curve;
      curve.kind = k;
      curve.fuel_mass = fuel;
      curve.label = to_string(k) + ", " + fuel_label;
      curve.requirement = k == EnvelopeCase::kCantilever ? "25.629(b)(2) failure (strut lost)" : "25.629(b)(1) nominal";
      if (mr.status != Status::kSuccess || fc.modes.status != Status::kSuccess) {
        out.notes.push_back(curve.label + ": " +
                            (transfer.status != Status::kSuccess ? "spline transfer " + transfer.message
                                                                 : "modes " + fc.modes.message) +
                            "; no flutter boundary");
        for (const auto& req : out.required) {
          EnvelopePoint p;
          p.altitude = req.altitude;
          p.density = req.density;
          p.speed_of_sound = req.speed_of_sound;
          p.status = transfer.status != Status::kSuccess ? transfer.status : fc.modes.status;
          p.message = "not solved: " + (transfer.status != Status::kSuccess ? transfer.message : fc.modes.message);
          curve.points.push_back(p);
        }
        out.curves.push_back(std::move(curve));
        continue;
      }
      models.push_back({k, &m, std::move(mr.model), {}, std::nullopt});
      curve_of.push_back(out.curves.size());
      out.curves.push_back(std::move(curve));
    }
    for (const auto& req : out.required) {
      std::string line = strf("%s: %6.0f ft (%5.0f m), 1.15 V_D %.1f m/s EAS:", fuel_label.c_str(),
                              req.altitude / sbw::kFoot, req.altitude, req.nominal.eas);
      for (std::size_t i = 0; i < models.size(); ++i) {
        EnvelopePoint p = solver.matched(models[i], req);
        const BoundarySpeed& need = models[i].kind == EnvelopeCase::kCantilever ? req.failure : req.nominal;
        finish_point(p, need, ro, options.eas_max);
        line += p.flutter_eas ? strf("  %s %.1f (M %.3f%s)", to_string(models[i].kind).c_str(), *p.flutter_eas,
                                     *p.flutter_mach, p.aero_valid ? "" : "*")
                              : strf("  %s none", to_string(models[i].kind).c_str());
        out.curves[curve_of[i]].points.push_back(std::move(p));
      }
      say(line);
    }
    out.seconds.emplace_back(fuel_label + ": flutter", seconds_since(t0));
  }
  for (auto& c : out.curves)
    for (const auto& p : c.points)
      if (p.margin && (!c.min_margin || *p.margin < *c.min_margin)) {
        c.min_margin = p.margin;
        c.min_margin_altitude = p.altitude;
        c.min_margin_aero_valid = p.aero_valid;
      }
  out.aic_hits = cache->hits() - hits0;
  out.aic_misses = cache->misses() - misses0;
  out.gaf_hits = solver.gaf_hits;
  out.gaf_misses = solver.gaf_misses;
  out.seconds.emplace_back("total", seconds_since(t_all));
  return out;
}

std::string FlutterEnvelopeResult::report() const {
  std::ostringstream os;
  os << "flight envelope (14 CFR 25.335, 25.629) and flutter boundary\n";
  os << strf("  V_C %.2f m/s EAS (%.1f kt), M_C %.3f; V_D %.2f m/s EAS (%.1f kt), M_D %.4f\n", speeds.cruise_eas,
             speeds.cruise_eas / kKnot, speeds.cruise_mach, speeds.dive_eas, speeds.dive_eas / kKnot, speeds.dive_mach);
  auto alt = [](const std::optional<double>& h) {
    return h ? strf("%.0f m (%.0f ft)", *h, *h / sbw::kFoot) : std::string("outside the ISA domain");
  };
  os << "  corners: V_C/M_C " << alt(corners.cruise) << ", V_D/M_D " << alt(corners.dive) << ", "
     << strf("%g V_D / M %.4g%s ", rules.enlargement, corners.nominal_mach,
             corners.nominal_capped ? " (the Mach 1.0 limit)" : "")
     << alt(corners.nominal) << "\n";
  os << "  margins: V_f / V_req - 1 at the same altitude; V_req = the 25.629(b)(1) enlarged envelope (strut cases), "
        "(b)(2) at V_D/M_D (cantilever = strut lost); * = linear subsonic DLM not valid at the flutter point\n";
  for (double fuel : fuel_masses) {
    os << "\n  " << (fuel > 0.0 ? strf("fuel %.0f kg per half wing", fuel) : std::string("zero fuel")) << "\n";
    std::vector<const EnvelopeCurve*> cs;
    for (const auto& c : curves)
      if (c.fuel_mass == fuel) cs.push_back(&c);
    os << strf("  %7s %9s %9s %6s", "alt ft", "1.15VD kt", "(b)(2) kt", "M req");
    for (const auto* c : cs) os << strf(" | %-27s", to_string(c->kind).c_str());
    os << "\n" << strf("  %7s %9s %9s %6s", "", "EAS", "EAS", "");
    for (std::size_t i = 0; i < cs.size(); ++i) os << strf(" | %8s %7s %6s  ", "EAS kt", "margin", "M");
    os << "\n";
    for (std::size_t j = 0; j < required.size(); ++j) {
      const auto& r = required[j];
      os << strf("  %7.0f %9.1f %9.1f %6.3f", r.altitude / sbw::kFoot, r.nominal.eas / kKnot, r.failure.eas / kKnot,
                 r.nominal.mach);
      for (const auto* c : cs) {
        if (j >= c->points.size()) continue;
        const auto& p = c->points[j];
        if (p.flutter_eas)
          os << strf(" | %8.1f %6.1f%% %6.3f%c ", *p.flutter_eas / kKnot, 100.0 * *p.margin, *p.flutter_mach,
                     p.aero_valid ? ' ' : '*');
        else
          os << strf(" | %27s", std::string(to_string(p.status)).c_str());
      }
      os << "\n";
    }
  }
  os << "\n  minimum margins:\n";
  for (const auto& c : curves) {
    if (c.min_margin)
      os << strf("    %-34s %7.1f %% at %.0f ft (%s)%s\n", c.label.c_str(), 100.0 * *c.min_margin,
                 *c.min_margin_altitude / sbw::kFoot, c.requirement.c_str(),
                 c.min_margin_aero_valid ? "" : " [transonic point: not valid]");
    else
      os << strf("    %-34s no flutter found (%s)\n", c.label.c_str(), c.requirement.c_str());
  }
  os << strf("  reuse: AIC sets %ld computed, %ld reused; GAF tables %ld computed, %ld reused\n", aic_misses, aic_hits,
             gaf_misses, gaf_hits);
  for (const auto& n : notes) os << "  note: " << n << "\n";
  os << "  times:";
  for (const auto& [k, v] : seconds) os << strf(" %s %.2f s;", k.c_str(), v);
  os << "\n";
  return os.str();
}

}  // namespace brace::study
