#pragma once
/// \file
/// The flutter boundary of the strut-braced wing over the 14 CFR 25.629 aeroelastic stability
/// envelope (seed Appendix B, Figs 2.16 and 5.11): matched flutter points per altitude, fuel
/// state and structural case (with and without the trimmed P Kg, the strutless wing for the
/// lost-strut failure case), each held to the requirement of brace/study/envelope.hpp (the
/// regulations' boundaries, units and conventions are stated there). SI: speeds [m/s],
/// altitudes geometric [m], masses [kg].

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brace/core/status.hpp"
#include "brace/sbw/configuration.hpp"
#include "brace/sbw/reference_analysis.hpp"
#include "brace/study/envelope.hpp"

namespace brace::sbw {

/// The reference aircraft's design speeds: study::DesignSpeeds::from_cruise(config.cruise_mach,
/// config.cruise_altitude, rules): the aircraft cruises at M_C at its cruise altitude and V_C is
/// that EAS, so the V_C/M_C crossover is the cruise altitude (39,000 ft for seed_reference():
/// V_C = 127.69 m/s EAS = 248.2 kt). Same V_C as ReferenceResult::dive_speed (V_D = 1.25 V_C =
/// 159.61 m/s).
[[nodiscard]] study::DesignSpeeds design_speeds(const SbwConfiguration& config, const study::EnvelopeRules& rules = {});

/// The full-fuel mass of the half wing [kg] we use (the seed gives none): the box between the
/// spars, as the rectangle (rear - front spar) c x t (t = t/c c, the shape sbw's generator
/// spreads fuel with), from wing_root_y to fuel_outboard_eta of the half span, times a usable
/// fraction 0.85 (ribs, stringers, expansion space: our assumption) times 804 kg/m^3 (Jet A at
/// 15 C, ASTM D1655: 775..840). seed_reference(): 75.69 m^3 -> 51.7 t (the 7,500 nm mission
/// of the seed's aircraft would burn about 40 % of its 229 t gross weight, 45.8 t per side).
/// Throws ArgumentError for an invalid planform.
[[nodiscard]] double full_fuel_mass(const SbwConfiguration& config, double usable_fraction = 0.85,
                                    double fuel_density = 804.0);

/// The structural cases of the flutter boundary.
enum class EnvelopeCase { kWithPreload, kWithoutPreload, kCantilever };
[[nodiscard]] std::string to_string(EnvelopeCase c);  ///< "with P Kg", "without P Kg", "cantilever"

struct FlutterEnvelopeOptions {
  /// Geometric altitudes [m], increasing; empty: 0 .. 45,000 ft every 5,000 ft (the seed's
  /// Figs 2.16 / 5.11 span 0 .. 45 kft).
  std::vector<double> altitudes;
  study::EnvelopeRules rules;
  std::optional<study::DesignSpeeds> speeds;  ///< empty: design_speeds(config, rules)
  /// Fuel states [kg in the half wing]; empty: {0, full_fuel_mass(config)}.
  std::vector<double> fuel_masses;
  std::vector<EnvelopeCase> cases{EnvelopeCase::kWithPreload, EnvelopeCase::kWithoutPreload, EnvelopeCase::kCantilever};
  /// The PK sweep at each altitude, in EAS [m/s] (true airspeeds follow from the density):
  /// from eas_min to eas_max by eas_step.
  double eas_min = 20.0, eas_max = 460.0, eas_step = 4.0;
  /// Generator, trim load factor, k list, Mach quantum / limit / iterations, AIC cache. The
  /// velocities, mach, k_method, run_flutter, run_buckling fields are set by the envelope.
  ReferenceOptions reference;
  void validate() const;  ///< throws ArgumentError
};

/// One matched flutter point.
struct EnvelopePoint {
  double altitude = 0.0;             ///< geometric [m]
  double density = 0.0;              ///< [kg/m^3]
  double speed_of_sound = 0.0;       ///< [m/s]
  Status status = Status::kSuccess;  ///< kNoSolution: no crossing in the sweep (message gives the range)
  std::string message;
  std::vector<std::string> pk_notes;               ///< of the last PK solution (unconverged roots, extrapolation)
  std::optional<double> flutter_tas, flutter_eas;  ///< [m/s]
  std::optional<double> flutter_frequency;         ///< [Hz]
  int flutter_mode = -1;                           ///< 0-based mode the fluttering branch starts from
  std::optional<double> flutter_mach;              ///< V_f / a (may exceed the DLM's Mach)
  double dlm_mach = 0.0;                           ///< Mach of Q(k) of the last solution
  int mach_iterations = 0;
  /// The fixed point is reached: |round(V_f / a) - dlm_mach| <= max(q, 1e-3) with q =
  /// ReferenceOptions::mach_quantum (0: no rounding), so |dlm_mach - V_f / a| <= max(1.5 q,
  /// q / 2 + 1e-3); or dlm_mach is the limit and V_f / a is above it.
  bool mach_converged = true;
  std::optional<double> divergence_tas;  ///< [m/s]
  double required_eas = 0.0;             ///< the requirement this case is held to [m/s]
  double required_mach = 0.0;
  std::optional<double> margin;  ///< V_f / V_req - 1 (same altitude: EAS ratio = TAS ratio)
  /// Linear subsonic DLM valid at the flutter point: V_f / a <= ReferenceOptions::mach_limit
  /// (then Q(k) is at the matched Mach). False: Q(k) was computed at the limit while the
  /// flutter speed is transonic or supersonic; the point is reported, not trusted.
  bool aero_valid = true;
  std::string note;  ///< why aero_valid is false (or the requirement itself is transonic)
};

/// One flutter curve (case x fuel state) over the altitudes.
struct EnvelopeCurve {
  EnvelopeCase kind = EnvelopeCase::kWithPreload;
  std::string label;        ///< e.g. "with P Kg, zero fuel"
  double fuel_mass = 0.0;   ///< [kg] half wing
  std::string requirement;  ///< "25.629(b)(1) nominal" or "25.629(b)(2) failure (strut lost)"
  std::vector<EnvelopePoint> points;
  std::optional<double> min_margin;           ///< over the points with a flutter speed
  std::optional<double> min_margin_altitude;  ///< [m]
  bool min_margin_aero_valid = true;          ///< the point of the minimum margin has aero_valid
};

struct FlutterEnvelopeResult {
  study::DesignSpeeds speeds;
  study::EnvelopeRules rules;
  study::EnvelopeCorners corners;
  std::vector<study::RequiredSpeeds> required;  ///< one per altitude
  std::vector<EnvelopeCurve> curves;
  double reference_chord = 0.0;                         ///< c_ref of k [m]
  std::vector<double> fuel_masses;                      ///< [kg]
  long aic_hits = 0, aic_misses = 0;                    ///< AIC sets reused / computed (all curves)
  long gaf_hits = 0, gaf_misses = 0;                    ///< GAF tables reused / computed
  std::vector<std::pair<std::string, double>> seconds;  ///< stage -> wall time [s]
  std::vector<std::string> notes;
  /// The smallest margin over the curves held to the nominal requirement and over all curves.
  [[nodiscard]] const EnvelopeCurve* critical_curve() const;
  [[nodiscard]] std::string report() const;  ///< the table of `brace envelope`
};

/// The flutter boundary: per fuel state, one run_reference_analysis without flutter (model,
/// trim at the cruise condition, modes with and without the trimmed P Kg) plus the strutless
/// model; then at each altitude and case the matched point: M_{n+1} = min(limit, V_f(M_n) / a(h))
/// rounded to ReferenceOptions::mach_quantum, from the previous altitude's Mach (the first
/// altitude: the last case's, at first M_C), up to mach_iterations, converged when
/// |M_{n+1} - M_n| <= max(quantum, 1e-3) (an adjacent quantum ends a 2-cycle); Q(k) by the classic DLM through the AIC
/// cache (one AIC set per Mach for all altitudes and fuel states; the strutless mesh has its own), PK only. `progress`
/// gets one line per altitude. Throws ArgumentError for invalid configurations or options (before any work); numerical
/// trouble is in each point's status.
[[nodiscard]] FlutterEnvelopeResult run_flutter_envelope(const SbwConfiguration& config,
                                                         const FlutterEnvelopeOptions& options = {},
                                                         const std::function<void(const std::string&)>& progress = {});

}  // namespace brace::sbw
