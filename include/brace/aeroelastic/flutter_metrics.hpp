#pragma once
/// \file
/// What a flutter result means for certification (issue "the strut-braced wing answer"): every
/// flutter crossing (g from - to +, flutter.hpp find_crossings) classified as hard flutter or a
/// hump, and the speed where a branch's damping margin reaches the MIL-A-8870C criterion.
///
/// Definitions (velocities true airspeed [m/s], g the V-g damping of FlutterPoint::damping_g:
/// g = 2 zeta for PK / p, the K method's g; g < 0 is stable):
///  - after a crossing at V_c on a branch, the excursion ends where the branch restabilises (its
///    next g + to - crossing, at V_r) or at the end of the sweep; its peak g_peak is the largest
///    g of the branch's converged points in [V_c, V_r] (or [V_c, end]);
///  - a **hump** is a crossing with g_peak < hump_peak_damping (default 0.01: a mode the air
///    barely drives unstable; a structural damping of that size, which every structure has,
///    stabilises it), or one that restabilises within V_r <= (1 + hump_speed_band) V_c (default
///    band 0: off). A crossing whose g is still rising at the last point of the sweep is never
///    a hump by its peak alone (`rises_to_sweep_end`: the peak is not known);
///  - **hard** flutter is every other crossing;
///  - a crossing is **on extrapolated Q(k)** when either branch point bracketing it took Q(k)
///    from outside the table (FlutterPoint::extrapolated): it is flagged and never the headline
///    (first_hard skips it), whatever its class;
///  - the criterion speed of a branch is the lowest V where its g rises through -criterion_damping
///    (default 0.03: MIL-A-8870C requires a total damping g >= 0.03 of the flutter modes up to the limit speed), by
///    linear interpolation between consecutive points, as a crossing of g = 0 is found; for the
///    whole result, the lowest over its oscillatory branches.
/// Real (zero-frequency) roots are divergence branches, not classified here.

#include <optional>
#include <string>
#include <vector>

#include "brace/aeroelastic/flutter.hpp"

namespace brace::aeroelastic {

struct CrossingClassOptions {
  double hump_peak_damping = 0.01;  ///< g_peak below it: a hump [-], >= 0
  double hump_speed_band = 0.0;     ///< restabilising within (1 + band) V_c: a hump [-], >= 0 (0: off)
  double criterion_damping = 0.03;  ///< MIL-A-8870C damping margin [-], > 0
  void validate() const;            ///< throws ArgumentError naming the field
};

enum class CrossingClass { kHard, kHump };
[[nodiscard]] const char* to_string(CrossingClass c) noexcept;  ///< "hard", "hump"

/// One flutter crossing with its class.
struct ClassifiedCrossing {
  FlutterCrossing crossing;  ///< kind kFlutter
  int mode = -1;             ///< structural mode its branch starts from (FlutterBranch::mode)
  CrossingClass kind = CrossingClass::kHard;
  double peak_damping = 0.0;                 ///< g_peak
  double peak_velocity = 0.0;                ///< where g_peak is [m/s]
  std::optional<double> restabilises_at;     ///< V_r [m/s]
  bool rises_to_sweep_end = false;           ///< no V_r and g_peak is the last point's
  bool extrapolated = false;                 ///< a bracketing point's Q(k) is outside the table
  std::optional<double> criterion_velocity;  ///< this branch's criterion speed, at or below V_c [m/s]
  std::string description;                   ///< one line: class, peak, restabilisation
};

struct FlutterMetrics {
  std::vector<ClassifiedCrossing> crossings;  ///< every flutter crossing, by increasing velocity
  double criterion_damping = 0.03;            ///< the criterion used (CrossingClassOptions)
  std::optional<double> criterion_velocity;   ///< lowest criterion speed over the branches [m/s]
  int criterion_branch = -1;
  double criterion_frequency_hz = 0.0;
  /// The first hard crossing with frequency above `min_frequency_hz` on tabulated Q(k)
  /// (nullptr: none).
  [[nodiscard]] const ClassifiedCrossing* first_hard(double min_frequency_hz = -1e300) const;
};

/// Classifies the flutter crossings of `result` (see the file comment). Throws ArgumentError for
/// invalid options.
[[nodiscard]] FlutterMetrics classify_crossings(const FlutterResult& result, const CrossingClassOptions& options = {});

}  // namespace brace::aeroelastic
