// The 14 CFR 25.629 envelope (study/envelope.hpp) against hand computations: the ISA closed
// forms of the U.S. Standard Atmosphere 1976 (NASA-TM-X-74335, Eqs 18, 33a, 33b; the constants
// typed here from the standard, not taken from our atmosphere header), the identity
// V_E = M sqrt(gamma p / rho0), and the rules of 14 CFR 25.335(b) and 25.629(b). Published table
// values where a boundary reduces to one: a0 = 340.294 m/s (US SA 1976 Table III, sea level) and
// a = 295.07 m/s above the tropopause (Table III, 216.65 K). The design point is the seed's
// aircraft (M_C 0.85 at 39,000 ft, Table 2.1) given as numbers: the regulations know no aircraft
// (the strut-braced wing's flutter boundary is tested in tests/unit/sbw/test_flutter_envelope.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brace/core/error.hpp"
#include "brace/study/envelope.hpp"

namespace {

using namespace brace::study;
constexpr double kFoot = 0.3048;  // international foot [m] (exact)
// The seed's design cruise point (Table 2.1): M_C 0.85 at 39,000 ft.
constexpr double kCruiseMach = 0.85;
const double kCruiseAltitude = 39000.0 * kFoot;

// US SA 1976 constants (Table 1 / Eqs 18, 33a, 33b of NASA-TM-X-74335).
constexpr double kG0 = 9.80665, kR = 287.05287, kGamma = 1.4, kR0 = 6356766.0;
constexpr double kT0 = 288.15, kP0 = 101325.0, kLapse = 0.0065, kT11 = 216.65;
const double kRho0 = kP0 / (kR * kT0);

double hand_geopotential(double z) { return kR0 * z / (kR0 + z); }
double hand_geometric(double h) { return kR0 * h / (kR0 - h); }
double hand_pressure_h(double h) {  // geopotential H [m']
  if (h <= 11000.0) return kP0 * std::pow((kT0 - kLapse * h) / kT0, kG0 / (kR * kLapse));
  const double p11 = kP0 * std::pow(kT11 / kT0, kG0 / (kR * kLapse));
  return p11 * std::exp(-kG0 * (h - 11000.0) / (kR * kT11));
}
double hand_pressure(double z) { return hand_pressure_h(hand_geopotential(z)); }
double hand_altitude_of_pressure(double p) {  // geometric Z [m]
  const double p11 = hand_pressure_h(11000.0);
  const double h = p >= p11 ? kT0 / kLapse * (1.0 - std::pow(p / kP0, kR * kLapse / kG0))
                            : 11000.0 - kR * kT11 / kG0 * std::log(p / p11);
  return hand_geometric(h);
}
double hand_eas(double mach, double z) { return mach * std::sqrt(kGamma * hand_pressure(z) / kRho0); }

// 1e-9 relative: both sides are double-precision evaluations of the same closed forms.
constexpr double kClosedForm = 1e-9;

TEST(Envelope, EquivalentAirspeedOfMachAgainstTheStandardTable) {
  // At sea level V_E(M 1) = a0: printed 340.294 m/s (3 decimals -> 0.5e-3).
  const double v0 = equivalent_airspeed_at_mach(1.0, 0.0);
  std::printf("V_E(M 1, 0 m) = %.10g m/s (US SA 1976 Table III a0 = 340.294)\n", v0);
  EXPECT_NEAR(v0, 340.294, 0.5e-3);
  // At H = 11 km' the printed pressure 22632 Pa (truncated: [22632, 22633)) gives
  // V_E(M 1) = sqrt(1.4 p / rho0) in [160.8292, 160.8327] m/s.
  const double z11 = hand_geometric(11000.0);
  const double v11 = equivalent_airspeed_at_mach(1.0, z11);
  std::printf("V_E(M 1, 11 km') = %.10g m/s (from p = 22632 Pa: %.10g)\n", v11, std::sqrt(1.4 * 22632.0 / 1.225));
  EXPECT_GE(v11, std::sqrt(1.4 * 22632.0 / kRho0) - 1e-9);
  EXPECT_LT(v11, std::sqrt(1.4 * 22633.0 / kRho0));
  for (double ft : {0.0, 10000.0, 25000.0, 36000.0, 39000.0, 45000.0}) {
    const double z = ft * kFoot;
    EXPECT_NEAR(equivalent_airspeed_at_mach(0.85, z), hand_eas(0.85, z), kClosedForm * hand_eas(0.85, z)) << ft;
    EXPECT_NEAR(mach_at_equivalent_airspeed(hand_eas(0.85, z), z), 0.85, kClosedForm) << ft;
  }
}

TEST(Envelope, ReferenceAircraftDesignSpeedsAndCorners) {
  const DesignSpeeds s = DesignSpeeds::from_cruise(kCruiseMach, kCruiseAltitude);
  // Hand: Z = 11887.2 m, H = 11865.01 m', p = 19745.9 Pa; V_C = 0.85 sqrt(1.4 p / rho0).
  const double zc = 39000.0 * kFoot, pc = hand_pressure(zc);
  const double vc = 0.85 * std::sqrt(kGamma * pc / kRho0);
  std::printf("p(39,000 ft) = %.10g Pa; V_C = %.10g m/s EAS (%.6g kt), hand %.10g\n", pc, s.cruise_eas,
              s.cruise_eas / kKnot, vc);
  EXPECT_NEAR(s.cruise_eas, vc, kClosedForm * vc);
  EXPECT_NEAR(s.dive_eas, vc / 0.8, kClosedForm * vc);  // 25.335(b): V_C <= 0.8 V_D
  EXPECT_NEAR(s.dive_mach, 0.92, 1e-15);                // 25.335(b)(2): M_C + 0.07

  const FlightEnvelope env(s);
  const EnvelopeCorners& k = env.corners();
  ASSERT_TRUE(k.cruise && k.dive && k.nominal && k.failure_low);
  // V_C/M_C crossover = the cruise altitude by construction.
  EXPECT_NEAR(*k.cruise, zc, 1e-6);
  // V_D/M_D: p_D = rho0 V_D^2 / (gamma M_D^2) = p_C (0.85 / (0.8 * 0.92))^2.
  const double zd = hand_altitude_of_pressure(pc * std::pow(0.85 / (0.8 * 0.92), 2));
  // 1.15 V_D against M 1.0 (the cap applies: 1.15 M_D = 1.058 > 1, M_D < 1): p = p_C (1.15 * 0.85 / 0.8)^2.
  const double ze = hand_altitude_of_pressure(pc * std::pow(1.15 * 0.85 / 0.8, 2));
  // 25.629(b)(2)(ii): 1.15 V_C meets the M_C line at p = 1.15^2 p_C.
  const double za = hand_altitude_of_pressure(pc * 1.15 * 1.15);
  std::printf(
      "corners [ft]: V_C/M_C %.8g, V_D/M_D %.8g (hand %.8g), 1.15 V_D / M 1.0 %.8g (hand %.8g), "
      "1.15 V_C / M_C %.8g (hand %.8g)\n",
      *k.cruise / kFoot, *k.dive / kFoot, zd / kFoot, *k.nominal / kFoot, ze / kFoot, *k.failure_low / kFoot,
      za / kFoot);
  EXPECT_NEAR(*k.dive, zd, 1e-6);
  EXPECT_TRUE(k.nominal_capped);
  EXPECT_DOUBLE_EQ(k.nominal_mach, 1.0);
  EXPECT_NEAR(*k.nominal, ze, 1e-6);
  EXPECT_NEAR(*k.failure_low, za, 1e-6);
  EXPECT_LT(*k.nominal, *k.dive);
  EXPECT_LT(*k.dive, *k.cruise);
}

TEST(Envelope, BoundariesAtAltitude) {
  const DesignSpeeds s = DesignSpeeds::from_cruise(kCruiseMach, kCruiseAltitude);
  const FlightEnvelope env(s);
  // Sea level: 1.15 V_D in EAS = TAS (sigma = 1); failure (b)(2) = max(V_D, 1.15 V_C) = V_D.
  const RequiredSpeeds r0 = env.at(0.0);
  EXPECT_NEAR(r0.nominal.eas, 1.15 * s.dive_eas, 1e-12);
  EXPECT_NEAR(r0.nominal.tas, 1.15 * s.dive_eas, 1e-9);
  EXPECT_NEAR(r0.nominal.mach, 1.15 * s.dive_eas / 340.294, 1e-5 * r0.nominal.mach);
  EXPECT_NEAR(r0.failure.eas, s.dive_eas, 1e-12);
  EXPECT_FALSE(r0.nominal.mach_limited);
  std::printf("sea level: 1.15 V_D = %.10g m/s (%.6g kt), M %.6g; (b)(2) %.10g m/s\n", r0.nominal.eas,
              r0.nominal.eas / kKnot, r0.nominal.mach, r0.failure.eas);
  // 45,000 ft (stratosphere): the nominal boundary is M 1.0, TAS = a = sqrt(1.4 R 216.65) =
  // 295.0696 m/s (US SA 1976 Table III prints 295.07, 2 decimals -> 0.005).
  const RequiredSpeeds r45 = env.at(45000.0 * kFoot);
  std::printf("45,000 ft: nominal TAS %.10g m/s, EAS %.10g m/s, M %.10g; dive EAS %.10g (M_D line)\n", r45.nominal.tas,
              r45.nominal.eas, r45.nominal.mach, r45.dive.eas);
  EXPECT_TRUE(r45.nominal.mach_limited);
  EXPECT_NEAR(r45.nominal.tas, 295.07, 0.005);
  EXPECT_NEAR(r45.nominal.mach, 1.0, 1e-12);
  EXPECT_NEAR(r45.nominal.eas, hand_eas(1.0, 45000.0 * kFoot), kClosedForm * r45.nominal.eas);
  EXPECT_NEAR(r45.dive.eas, hand_eas(0.92, 45000.0 * kFoot), kClosedForm * r45.dive.eas);
  // Failure above h_C: the greater of M_D = 0.92 and M_C + 0.05 = 0.90 -> the V_D/M_D envelope.
  EXPECT_NEAR(r45.failure.mach, 0.92, 1e-12);
  // Between the corners: h between 1.15 V_D / M 1 and V_D/M_D corners is on the M 1 line.
  const double z = 31000.0 * kFoot;
  const RequiredSpeeds r31 = env.at(z);
  EXPECT_NEAR(r31.nominal.eas, std::min(1.15 * s.dive_eas, hand_eas(1.0, z)), kClosedForm * r31.nominal.eas);
  EXPECT_NEAR(r31.dive.eas, std::min(s.dive_eas, hand_eas(0.92, z)), kClosedForm * r31.dive.eas);
}

TEST(Envelope, FailureEnvelopeRampOf25_629b2ii) {
  // With M_D = M_C + 0.02 (a rule-compliant smaller margin chosen to make (ii) govern), the
  // (b)(2)(ii) ramp exceeds the V_D/M_D envelope near the V_C/M_C crossover.
  EnvelopeRules rules;
  rules.dive_mach_margin = 0.02;
  const double zc = 30000.0 * kFoot;
  const DesignSpeeds s = DesignSpeeds::from_cruise(0.80, zc, rules);
  const FlightEnvelope env(s, rules);
  const double vc = hand_eas(0.80, zc);
  const double za = hand_altitude_of_pressure(hand_pressure(zc) * 1.15 * 1.15);
  const double v_top = hand_eas(0.85, zc);
  for (double f : {0.25, 0.5, 0.75}) {
    const double z = za + f * (zc - za);
    const double ramp = 1.15 * vc + f * (v_top - 1.15 * vc);
    const double vdmd = std::min(vc / 0.8, hand_eas(0.82, z));
    const RequiredSpeeds r = env.at(z);
    std::printf("z = %.8g m: (b)(2) %.10g m/s EAS, ramp %.10g, V_D/M_D %.10g\n", z, r.failure.eas, ramp, vdmd);
    EXPECT_NEAR(r.failure.eas, std::max(ramp, vdmd), kClosedForm * ramp);
  }
  EXPECT_NEAR(env.at(zc + 1000.0).failure.mach, std::max(0.85, 0.82), 1e-12);
}

TEST(Envelope, SeedRatioRuleKeepsTheCornerAndIsNotCapped) {
  // The seed's Eq. B.3 for Mach too: M_D = 0.85 / 0.8 = 1.0625 > 1, so the Mach-1.0 limit of
  // 25.629(b)(1) may not be used and the enlarged envelope reaches 1.15 M_D = 1.221875.
  EnvelopeRules rules;
  rules.dive_mach_rule = DiveMachRule::kRatio;
  const FlightEnvelope env(DesignSpeeds::from_cruise(kCruiseMach, kCruiseAltitude, rules), rules);
  EXPECT_NEAR(env.speeds().dive_mach, 1.0625, 1e-15);
  EXPECT_FALSE(env.corners().nominal_capped);
  EXPECT_NEAR(env.corners().nominal_mach, 1.221875, 1e-12);
  EXPECT_NEAR(*env.corners().dive, kCruiseAltitude, 1e-6);
  EXPECT_NEAR(*env.corners().nominal, kCruiseAltitude, 1e-6);
}

TEST(Envelope, ArgumentErrorsNameTheValue) {
  EnvelopeRules bad;
  bad.dive_ratio = 1.2;
  EXPECT_THROW(bad.validate(), brace::ArgumentError);
  try {
    bad.validate();
  } catch (const brace::ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("dive_ratio = 1.2"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)equivalent_airspeed_at_mach(0.8, 30000.0), brace::ArgumentError);  // above 20 km'
  EXPECT_THROW((void)crossover_altitude(-1.0, 0.8), brace::ArgumentError);
  EXPECT_FALSE(crossover_altitude(1000.0, 0.1).has_value());  // p far above sea level
  DesignSpeeds s{100.0, 0.8, 90.0, 0.9};
  EXPECT_THROW(FlightEnvelope{s}, brace::ArgumentError);  // V_D < V_C
}

}  // namespace
