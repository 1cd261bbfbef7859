// The 14 CFR 25.335 / 25.629 flight envelope: design speeds and the required boundaries (see envelope.hpp).
#include "brace/study/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <cstdio>

#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/core/error.hpp"
#include "brace/core/text.hpp"

namespace brace::study {

namespace atm = brace::aeroelastic;

namespace {

std::string num(double v) { return format_printf("%.6g", v); }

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

}  // namespace brace::study
