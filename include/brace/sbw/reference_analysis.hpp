#pragma once
/// \file
/// The strut-braced wing's reference analysis (seed Ch. 5; issue "the strut-braced wing"):
/// from a configuration to a flutter speed that includes the compressive force.
///
///  1. The beam model, lifting surfaces and splines (generator.hpp), with and without the strut.
///  2. Trim at load factor n at the cruise condition (aeroelastic/trim.hpp: VLM, P(x) Kg
///     iterated, the strut slack below the slack load factor): strut force, wing axial force.
///  3. Buckling margin: the smallest lambda with (K + lambda Kg(N_n)) phi = 0 for the trimmed
///     axial forces N_n (Gallagher-Lee Kg): the multiple of the n-g internal forces at which
///     the wing-strut system buckles (dense, the model is a few hundred DOFs).
///  4. Modes at the analysis condition with and without the trimmed preload:
///     (K + Kg(N_n)) phi = omega^2 M phi (the seed's K - P Kg, Eq. 5.15) and K phi = omega^2 M phi.
///  5. Generalized aerodynamic forces by the classic DLM (symmetric half model) at the Mach of
///     the analysis, and flutter by PK (and K) over a velocity sweep at the analysis altitude,
///     with and without the preload. The Mach is matched to the flutter speed (M = V_f / a,
///     iterated) unless given. At that Mach, V_f with more modes (10, 20, 30: the mode-count
///     check) on the Q(k) of the larger basis.
/// SI units; velocities true airspeeds [m/s]; equivalent airspeeds with rho0 = 1.225 kg/m^3.
/// Numerical trouble is in the statuses of each stage, never thrown.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brace/aero/unsteady_method.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/aeroelastic/flutter_chain.hpp"
#include "brace/aeroelastic/flutter_metrics.hpp"
#include "brace/aeroelastic/trim.hpp"
#include "brace/sbw/configuration.hpp"
#include "brace/sbw/generator.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/mode_energy.hpp"

namespace brace::sbw {

struct ReferenceOptions {
  GeneratorOptions generator;
  double load_factor = 1.0;                 ///< trim load factor n [-] (the preload of the modes)
  std::vector<double> velocities;           ///< PK sweep, true airspeed [m/s]; empty: 40..500 step 4
  std::vector<double> reduced_frequencies;  ///< of Q(k), b = c_ref / 2; empty: 0 .. 1.2 (16 values)
  std::optional<double> mach;               ///< DLM Mach; empty: matched to the flutter speed at the altitude
  int mach_iterations = 6;                  ///< for the matched Mach (fixed point, |dM| < 1e-3)
  /// The matched Mach is rounded to a multiple of this (0: not rounded, the default), so that
  /// cases and study points whose flutter Mach agree to it share one AIC set (aero::AicCache). The
  /// price is a step in V_f: near M 0.94 on the reference aircraft V_f moves by about 0.7 %
  /// per 0.005 of Mach (330.25 m/s at M 0.9413, 334.62 at 0.95, without P Kg), so rounding
  /// makes V_f(parameter) a staircase; keep 0 for response surfaces and sensitivities.
  double mach_quantum = 0.0;
  double mach_limit = 0.95;  ///< cap of the matched Mach (beyond it the linear DLM is not valid)
  /// Shared between runs (a study); empty: a cache local to the run (still shared by its cases).
  std::shared_ptr<aero::AicCache> aic_cache;
  bool run_trim = true;      ///< trim at the cruise condition (without it: no preload, no strut force)
  bool run_buckling = true;  ///< buckling factor of the trimmed forces (needs run_trim)
  bool run_flutter = true;   ///< modes are always computed; GAF + flutter only with this
  bool k_method = true;      ///< also solve with K (same Q)
  bool cantilever = true;    ///< also the strutless wing (modes and flutter)
  /// Hard flutter versus hump, and the damping criterion (aeroelastic/flutter_metrics.hpp): the
  /// flutter speed of a case is its first hard crossing; humps are listed beside it.
  aeroelastic::CrossingClassOptions crossing_classes;
  /// Mode-count check of every flutter case (aeroelastic::mode_convergence; decision 4 of the
  /// strut-braced wing issue): V_f at 10, 20 and 30 modes (stopping once the change is below
  /// 1 %), flagged above 2 %. Counts at or below SbwConfiguration::n_modes are the headline
  /// itself; empty mode_counts: not checked.
  aeroelastic::ModeConvergenceOptions mode_convergence;
  /// Also trim with this 1 g strut force [N] (decision 1 of the strut-braced wing issue: the
  /// seed's P_s = 215,387 lbf is the MDO's design value, not a trim output): the gap and the
  /// slack load factor that deliver it are reported beside the seed's procedure. Empty: no.
  std::optional<double> strut_force_variant;
  void validate() const;  ///< throws ArgumentError
};

/// One aeroelastic model: modes and flutter.
struct FlutterCase {
  std::string label;                        ///< "with P Kg", "without P Kg", "cantilever"
  structure::ModesResult modes;             ///< full DOFs, mass-normalised
  aeroelastic::FlutterResult pk, k;         ///< k: empty branches when not solved
  double mach = 0.0;                        ///< of Q(k)
  std::optional<double> flutter_speed;      ///< lowest hard PK flutter crossing [m/s TAS]
  std::optional<double> flutter_frequency;  ///< [Hz]
  std::optional<double> divergence_speed;   ///< lowest PK divergence crossing [m/s]
  int flutter_branch = -1;                  ///< mode index the fluttering branch starts from
  bool mach_limited = false;  ///< the matched Mach hit ReferenceOptions::mach_limit: V_f / a is above it, transonic
  int mach_iterations = 0;    ///< GAF evaluations of the matched-Mach loop
  /// (Mach of Q(k), V_f / a) of each evaluation of the matched-Mach loop, in order
  std::vector<std::pair<double, double>> mach_history;
  /// Every PK flutter crossing of the last evaluation classified (hard / hump) and the speed
  /// where the damping margin reaches ReferenceOptions::crossing_classes.criterion_damping.
  aeroelastic::FlutterMetrics metrics;
  /// Energy shares and names of `modes` (structure/mode_energy.hpp; components wing, strut,
  /// offset beam).
  std::vector<structure::ModeEnergy> mode_energy;
  /// V_f at SbwConfiguration::n_modes (the headline) and at the larger counts of
  /// ReferenceOptions::mode_convergence, at the headline's Mach (empty: not checked).
  std::optional<aeroelastic::ModeConvergence> mode_convergence;
  /// The Q(k) is valid at the flutter speed: the matched Mach was not capped (V_f / a <= limit).
  [[nodiscard]] bool aero_valid() const { return !mach_limited; }
};

struct ReferenceResult {
  SbwModel model;                ///< with the strut
  aeroelastic::TrimResult trim;  ///< at the load factor, cruise condition
  /// ReferenceOptions::strut_force_variant: the trim with that 1 g strut force (gap solved)
  std::optional<aeroelastic::TrimResult> variant_trim;
  double variant_force = 0.0;                      ///< the variant's target [N]
  double trim_velocity = 0.0, trim_density = 0.0;  ///< cruise TAS [m/s], density [kg/m^3]
  Status buckling_status = Status::kSuccess;
  double buckling_factor = 0.0;  ///< multiple of the trimmed internal forces at buckling
  FlutterCase with_preload, without_preload, cantilever;
  double analysis_density = 0.0, speed_of_sound = 0.0;
  double reference_chord = 0.0;                         ///< c_ref of k (mean aerodynamic chord of the wing mesh) [m]
  double dive_speed = 0.0;                              ///< V_D = 1.25 V_C as EAS at the analysis altitude... [m/s TAS]
  std::vector<std::pair<std::string, double>> seconds;  ///< stage -> wall time [s]
  long aic_hits = 0, aic_misses = 0;                    ///< AIC sets reused / computed by this run
  std::vector<std::string> notes;
  [[nodiscard]] std::string report() const;  ///< the short report of `brace run`
};

/// Runs the chain. Throws ArgumentError for invalid configurations or options (before any work).
[[nodiscard]] ReferenceResult run_reference_analysis(const SbwConfiguration& config,
                                                     const ReferenceOptions& options = {},
                                                     const std::function<void(const std::string&)>& progress = {});

/// The buckling factor of step 3 for given axial forces (per beam, tension positive): the
/// smallest lambda > 0 with (K + lambda Kg(N)) phi = 0 on the free DOFs. kNoSolution when no
/// positive lambda exists (no compression).
struct BucklingFactor {
  Status status = Status::kSuccess;
  double factor = 0.0;
};
[[nodiscard]] BucklingFactor buckling_factor(const structure::AssembledModel& model, const Eigen::VectorXd& axial);

/// The k list of Q(k) when ReferenceOptions::reduced_frequencies is empty (also the envelope's).
[[nodiscard]] std::vector<double> default_reduced_frequencies();

/// Modes of (K + Kg(N)) phi = omega^2 M phi for given beam axial forces (empty: none), shapes
/// over the full DOFs.
[[nodiscard]] structure::ModesResult preloaded_modes(const structure::AssembledModel& model,
                                                     const Eigen::VectorXd& axial, int n_modes);

}  // namespace brace::sbw
