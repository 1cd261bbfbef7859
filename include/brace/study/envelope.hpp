#pragma once
/// \file
/// The aeroelastic stability envelope of 14 CFR 25.629 (seed Appendix B, Figs 2.16 and 5.11;
/// issue "design studies", section "Flight envelope"): the required boundary from the design
/// speeds of 14 CFR 25.335, for any aircraft. The flutter boundary of the strut-braced wing at
/// matched points, held to it, is brace/sbw/flutter_envelope.hpp.
///
/// Units and conventions. SI inside: speeds [m/s], altitudes [m], pressures [Pa]. Altitudes are
/// geometric (height above mean sea level, aeroelastic::GeometricAltitude); the ISA is
/// aeroelastic/atmosphere.hpp (domain -500 m' .. 20 km' geopotential). Equivalent airspeeds
/// (EAS) use rho0 = aeroelastic::kSeaLevelDensity = 1.2250 kg/m^3. Mach numbers are true
/// airspeed / ISA speed of sound. The identity used throughout (exact in the ISA):
///     V_E = M a sqrt(rho / rho0) = M sqrt(gamma p / rho0),
/// so the altitude at which a constant-EAS line meets a constant-Mach line is the altitude of
/// the pressure p = rho0 V_E^2 / (gamma M^2) (crossover_altitude()). Conversions for plots:
/// kKnot (and sbw::kFoot).
///
/// Rules implemented (docs/envelope.md quotes them):
///  - 14 CFR 25.335(b): "V_D must be selected so that V_C/M_C is not greater than 0.8 V_D/M_D,
///    or so that the minimum speed margin ... (2) ... at altitude where M_C is limited by
///    compressibility effects must not [be] less than 0.07M". We take V_D = V_C / 0.8 (EAS; the
///    seed's Eq. B.3) and M_D either M_C / 0.8 (kRatio, the seed's Eq. B.3 applied to Mach too)
///    or M_C + 0.07 (kMargin, the 25.335(b)(2) margin; our default, because M_C / 0.8 = 1.0625
///    for the seed's M_C = 0.85 is supersonic).
///  - 14 CFR 25.629(b)(1): the V_D/M_D envelope enlarged at all points by 15 % in EAS at
///    constant Mach and at constant altitude; "may be limited to Mach 1.0 when M_D is less than
///    1.0 at all design altitudes". Union of both enlargements:
///        V_E,req(h) = min(1.15 V_D, V_E(M_E, h)),  M_E = 1.15 M_D (capped at 1.0 when allowed).
///  - 14 CFR 25.629(b)(2) (failure conditions of 25.629(d); the seed counts the lost strut
///    among them): the greater of (i) the V_D/M_D envelope and (ii) 1.15 V_C at constant
///    altitude up to where 1.15 V_C meets the M_C line, then linear in EAS to M_C + 0.05 at the
///    V_C/M_C crossover altitude, then M_C + 0.05 above it.
/// The seed's text and Fig. 2.16 say "1.2 V_D" for the nominal case (the rule before
/// amendment 25-77); Appendix B Eq. B.1 says 1.15: EnvelopeRules::enlargement (default 1.15).

#include <optional>
#include <string>
#include <vector>

#include "brace/core/status.hpp"

namespace brace::study {

inline constexpr double kKnot = 1852.0 / 3600.0;  ///< international knot [m/s] (exact)

/// How the dive Mach number follows from M_C (14 CFR 25.335(b)).
enum class DiveMachRule {
  kRatio,   ///< M_D = M_C / dive_ratio (the seed's Eq. B.3: "M_D >= M_C / 0.8")
  kMargin,  ///< M_D = M_C + dive_mach_margin (25.335(b)(2): >= 0.07 where M_C is compressibility-limited)
};

/// The regulations' numbers, each with its paragraph.
struct EnvelopeRules {
  double dive_ratio = 0.8;  ///< 25.335(b): V_C <= 0.8 V_D, in (0, 1]
  DiveMachRule dive_mach_rule = DiveMachRule::kMargin;
  double dive_mach_margin = 0.07;        ///< 25.335(b)(2) [-], >= 0
  double enlargement = 1.15;             ///< 25.629(b)(1): 15 % in EAS, >= 1
  bool limit_to_mach_one = true;         ///< 25.629(b)(1), applied only when M_D < 1
  double failure_cruise_factor = 1.15;   ///< 25.629(b)(2)(ii): 1.15 V_C, >= 1
  double failure_mach_increment = 0.05;  ///< 25.629(b)(2)(ii): M_C + 0.05, >= 0
  void validate() const;                 ///< throws ArgumentError naming the field
};

/// Design cruise and dive speeds, EAS [m/s] and Mach: V_C/M_C (25.335(a)) and V_D/M_D (25.335(b)).
struct DesignSpeeds {
  double cruise_eas = 0.0;   ///< V_C [m/s EAS], > 0
  double cruise_mach = 0.0;  ///< M_C, in (0, 1)
  double dive_eas = 0.0;     ///< V_D [m/s EAS], >= V_C
  double dive_mach = 0.0;    ///< M_D, >= M_C
  void validate() const;     ///< throws ArgumentError

  /// V_C = V_E(M_C, h_C) (the V_C/M_C crossover at h_C), V_D = V_C / dive_ratio, M_D by the rule.
  [[nodiscard]] static DesignSpeeds from_cruise(double cruise_mach, double crossover_altitude,
                                                const EnvelopeRules& rules = {});
  /// (An aircraft's design speeds: e.g. sbw::design_speeds of the strut-braced wing.)
};

/// V_E = M sqrt(gamma p(h) / rho0) [m/s] at geometric altitude h [m]. Throws ArgumentError
/// outside the ISA domain or for M < 0.
[[nodiscard]] double equivalent_airspeed_at_mach(double mach, double altitude);
/// M = V_E sqrt(rho0 / (gamma p(h))). Throws as above (V_E < 0).
[[nodiscard]] double mach_at_equivalent_airspeed(double equivalent_airspeed, double altitude);
/// The geometric altitude [m] where V_E(M, h) = equivalent_airspeed: the ISA altitude of the
/// pressure rho0 V_E^2 / (gamma M^2) (closed form in each layer). Empty when that pressure is
/// outside the ISA domain. Throws ArgumentError for non-positive arguments.
[[nodiscard]] std::optional<double> crossover_altitude(double equivalent_airspeed, double mach);

/// A speed boundary at one altitude.
struct BoundarySpeed {
  double eas = 0.0;           ///< [m/s]
  double tas = 0.0;           ///< [m/s]
  double mach = 0.0;          ///< tas / a
  bool mach_limited = false;  ///< the boundary is on its constant-Mach part at this altitude
};

/// All the boundaries at one altitude.
struct RequiredSpeeds {
  double altitude = 0.0;        ///< geometric [m]
  double density = 0.0;         ///< [kg/m^3]
  double speed_of_sound = 0.0;  ///< [m/s]
  BoundarySpeed cruise;         ///< V_C/M_C
  BoundarySpeed dive;           ///< V_D/M_D
  BoundarySpeed nominal;        ///< 25.629(b)(1): enlarged V_D/M_D
  BoundarySpeed failure;        ///< 25.629(b)(2)
};

/// The corner altitudes [m, geometric] of the boundaries (empty: outside the ISA domain).
struct EnvelopeCorners {
  std::optional<double> cruise;       ///< V_C meets M_C
  std::optional<double> dive;         ///< V_D meets M_D
  std::optional<double> nominal;      ///< enlargement V_D meets M_E (the Mach-1 cap when it applies)
  double nominal_mach = 0.0;          ///< M_E: enlargement M_D, or 1.0 when capped
  bool nominal_capped = false;        ///< the Mach-1.0 limit of 25.629(b)(1) applies
  std::optional<double> failure_low;  ///< 1.15 V_C meets the M_C line ((b)(2)(ii), lower end of the ramp)
};

/// The envelope of a set of design speeds.
class FlightEnvelope {
 public:
  /// Throws ArgumentError when the speeds or rules are invalid.
  FlightEnvelope(const DesignSpeeds& speeds, const EnvelopeRules& rules = {});
  [[nodiscard]] const DesignSpeeds& speeds() const { return speeds_; }
  [[nodiscard]] const EnvelopeRules& rules() const { return rules_; }
  [[nodiscard]] const EnvelopeCorners& corners() const { return corners_; }
  /// The boundaries at a geometric altitude [m]. Throws ArgumentError outside the ISA domain.
  [[nodiscard]] RequiredSpeeds at(double altitude) const;

 private:
  DesignSpeeds speeds_;
  EnvelopeRules rules_;
  EnvelopeCorners corners_;
};

}  // namespace brace::study
