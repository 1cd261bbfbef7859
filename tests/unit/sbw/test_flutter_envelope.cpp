// The flutter boundary of the strut-braced wing over the 14 CFR 25.629 envelope
// (sbw/flutter_envelope.hpp): the reference aircraft's design speeds, the full-fuel mass against a
// hand integration over the seed's Table 2.1 planform, the options' checks, and a small boundary
// for the matched-point logic (consistency of Mach and density) and the transonic flag. The
// regulations themselves: tests/unit/study/test_envelope.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brace/core/error.hpp"
#include "brace/sbw/flutter_envelope.hpp"

namespace {

using namespace brace::sbw;
using brace::study::DesignSpeeds;
// Sea-level density of US SA 1976 (NASA-TM-X-74335): P0 / (R T0).
const double kRho0 = 101325.0 / (287.05287 * 288.15);

TEST(Envelope, ReferenceAircraftDesignSpeedsAreTheCruisePoint) {
  // Table 2.1: M_C 0.85 at 39,000 ft; the V_C/M_C crossover is the cruise altitude.
  const SbwConfiguration c = SbwConfiguration::seed_reference();
  ASSERT_DOUBLE_EQ(c.cruise_mach, 0.85);
  ASSERT_NEAR(c.cruise_altitude, 39000.0 * kFoot, 1e-9);
  const DesignSpeeds s = design_speeds(c), d = DesignSpeeds::from_cruise(0.85, 39000.0 * kFoot);
  std::printf("V_C = %.10g m/s EAS, V_D = %.10g m/s EAS, M_D = %.10g\n", s.cruise_eas, s.dive_eas, s.dive_mach);
  EXPECT_EQ(s.cruise_eas, d.cruise_eas);
  EXPECT_EQ(s.dive_eas, d.dive_eas);
  EXPECT_EQ(s.dive_mach, d.dive_mach);
}

TEST(Envelope, FullFuelMassOfTheReferenceWing) {
  // Hand: midpoint rule over the Table 2.1 planform (108.44 ft half span, chords 32.31 / 6.77 ft,
  // t/c 0.1375 / 0.0644, spars 15 % / 65 %), tank from y = 0 to 0.85 b/2, x 0.85 x 804 kg/m^3.
  const double b = 108.44 * kFoot, cr = 32.31 * kFoot, ct = 6.77 * kFoot, yf = 0.85 * b;
  double v = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double y = (i + 0.5) * yf / n, ch = cr + (ct - cr) * y / b, tc = 0.1375 + (0.0644 - 0.1375) * y / b;
    v += 0.5 * ch * ch * tc * yf / n;
  }
  const double m = full_fuel_mass(SbwConfiguration::seed_reference());
  std::printf("full fuel: %.10g kg (hand %.10g kg, tank %.8g m^3)\n", m, 0.85 * 804.0 * v, v);
  EXPECT_NEAR(m, 0.85 * 804.0 * v, 1e-7 * m);  // midpoint error ~ (yf/n)^2: 1e-9 relative
}

TEST(Envelope, FlutterEnvelopeOptionsNameTheValue) {
  FlutterEnvelopeOptions o;
  o.altitudes = {1000.0, 0.0};
  EXPECT_THROW(o.validate(), brace::ArgumentError);
}

TEST(Envelope, MatchedFlutterPointsAreConsistentAndFlagged) {
  // Coarse model, two altitudes, zero fuel, with P Kg only: the Mach of Q(k) is V_f / a to the
  // quantum where V_f / a is below the limit, the limit (and a flag) where above.
  FlutterEnvelopeOptions o;
  o.altitudes = {0.0, 35000.0 * kFoot};
  o.fuel_masses = {0.0};
  o.cases = {EnvelopeCase::kWithPreload};
  auto& g = o.reference.generator;
  g.wing_elements_inboard = 12;
  g.wing_elements_outboard = 6;
  g.strut_elements = 6;
  g.wing_chordwise_boxes = 4;
  g.wing_spanwise_boxes_inboard = 10;
  g.wing_spanwise_boxes_outboard = 6;
  g.strut_chordwise_boxes = 2;
  g.strut_spanwise_boxes = 6;
  const FlutterEnvelopeResult r = run_flutter_envelope(SbwConfiguration::seed_reference(), o,
                                                       [](const std::string& s) { std::printf("  %s\n", s.c_str()); });
  std::printf("%s", r.report().c_str());
  ASSERT_EQ(r.curves.size(), 1u);
  ASSERT_EQ(r.curves[0].points.size(), 2u);
  for (const EnvelopePoint& p : r.curves[0].points) {
    ASSERT_TRUE(p.flutter_tas.has_value()) << p.message;
    EXPECT_NEAR(*p.flutter_eas, *p.flutter_tas * std::sqrt(p.density / kRho0), 1e-9 * *p.flutter_tas);
    EXPECT_NEAR(*p.flutter_mach, *p.flutter_tas / p.speed_of_sound, 1e-12);
    ASSERT_TRUE(p.margin.has_value());
    EXPECT_NEAR(*p.margin, *p.flutter_eas / p.required_eas - 1.0, 1e-12);
    EXPECT_TRUE(p.mach_converged) << p.note;
    if (*p.flutter_mach <= o.reference.mach_limit) {
      EXPECT_TRUE(p.aero_valid);
      // converged (envelope.hpp, EnvelopePoint::mach_converged): the fixed point to max(1.5 q, q/2 + 1e-3)
      const double q = o.reference.mach_quantum;
      EXPECT_LE(std::abs(p.dlm_mach - *p.flutter_mach), std::max(1.5 * q, 0.5 * q + 1e-3) + 1e-12);
    } else {
      EXPECT_FALSE(p.aero_valid);
      EXPECT_DOUBLE_EQ(p.dlm_mach, o.reference.mach_limit);
      EXPECT_NE(p.note.find("not valid"), std::string::npos);
    }
  }
  ASSERT_TRUE(r.curves[0].min_margin.has_value());
  EXPECT_GE(r.aic_hits + r.aic_misses, 2);
}

}  // namespace
