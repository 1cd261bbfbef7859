#pragma once
/// \file
/// The aeroelastic chain, in one place: from a modal model on a mesh (brace's modes, with or
/// without P Kg, carried to the boxes by splines, or modes given at points) through the
/// generalized aerodynamic forces Q(k) of any unsteady method (aero/unsteady_method.hpp), per
/// Mach, to flutter (K, KE, PK, p), static divergence and the matched-Mach point. Every front
/// end (the YAML model file, NASTRAN decks, the strut-braced wing, the Keldysh problem, studies,
/// the FAR 25.629 envelope, the CLI and Python) calls these functions and only translates its
/// input into their options.
///
///   modes --(splines: modal_model_for_mesh)--> ModalModel
///         --(gaf_table: D(k) of the method, cached; Q(k) = H^T S D^-1 W(k))--> GafTable per Mach
///         --(solve_divergence, solve_flutter; run_flutter_chain for a list of them)--> results
///         --(critical_crossings)--> first flutter and divergence
///   matched Mach: match_mach repeats gaf_table + solve at M until M = min(limit, V_f / a).
///
/// Units: SI (m, s, Hz, kg/m^3, m/s, Pa); k = omega b / V with b = the options' reference
/// semichord. Frames: the boxes in the aerodynamic frame of geometry/lifting_surface.hpp, the
/// mode shapes along each box's normal (modal_model.hpp). The library never prints: stages
/// report one line each through `progress`.

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brace/aero/unsteady_method.hpp"
#include "brace/aeroelastic/divergence.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/aeroelastic/flutter_metrics.hpp"
#include "brace/aeroelastic/generalized_forces.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/aeroelastic/spline.hpp"
#include "brace/core/error.hpp"
#include "brace/geometry/lifting_surface.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/model.hpp"

namespace brace::aeroelastic {

using Progress = std::function<void(const std::string&)>;

/// The modal model of structural modes on a mesh: spline transfer (build_spline_transfer) and
/// modal_model_from_modes. A transfer that is not kSuccess is returned as the status with its
/// message and an empty model.
struct ModalModelResult {
  Status status = Status::kSuccess;
  std::string message;
  SplineTransfer transfer;
  ModalModel model;
};
[[nodiscard]] ModalModelResult modal_model_for_mesh(const structure::ModesResult& modes, const geometry::Mesh& mesh,
                                                    const structure::Model& structure,
                                                    const std::vector<SurfaceSpline>& surface_splines,
                                                    const std::vector<BeamSpline>& beam_splines,
                                                    const std::vector<int>& mode_indices = {});

/// Q(k) of the modes at one Mach: the influence matrices of the method at every k (one set,
/// through `cache` when given: computed once per mesh, method, Mach and k list) and
/// generalized_aerodynamic_forces; or, for a method without D(k) (strip theory), its own loads
/// in the modes' motions. Throws ArgumentError as the method and generalized_aerodynamic_forces.
struct GafOptions {
  aero::UnsteadyAeroOptions aero;           ///< the method and its options; `mach` is set per table
  std::vector<double> reduced_frequencies;  ///< of the table, strictly increasing, >= 0
  GafInterpolation interpolation = GafInterpolation::kLinear;  ///< of the table in k
};
[[nodiscard]] GafTable gaf_table(const ModalShapes& shapes, const geometry::Mesh& mesh, double mach,
                                 const GafOptions& options, aero::AicCache* cache = nullptr);

/// The first crossings of a flutter result, by increasing velocity, with the classes of
/// flutter_metrics.hpp: the headline is the first **hard** crossing; humps below it are listed.
struct CriticalCrossings {
  std::optional<FlutterCrossing> flutter;     ///< the lowest hard flutter crossing (above the frequency floor)
  std::optional<FlutterCrossing> divergence;  ///< the lowest divergence crossing
  int flutter_mode = -1;                      ///< index of the structural mode its branch starts from
  std::optional<ClassifiedCrossing> hard;     ///< `flutter` with its class data
  std::optional<FlutterCrossing> first_any;   ///< the lowest flutter crossing of any class
  FlutterMetrics metrics;                     ///< every flutter crossing classified; the criterion speed
};
/// `min_frequency_hz`: flutter crossings at or below it are skipped (the Keldysh problem counts
/// only oscillatory ones: > 0). Throws ArgumentError for invalid `classes`.
[[nodiscard]] CriticalCrossings critical_crossings(const FlutterResult& result,
                                                   double min_frequency_hz = -std::numeric_limits<double>::infinity(),
                                                   const CrossingClassOptions& classes = {});

/// The matched Mach: M = min(limit, V_f(M) / a) at one altitude, where V_f(M) is the flutter
/// speed with Q(k) at Mach M. The first step is the fixed-point one (M1 = V_f(M0) / a); later
/// steps are secant steps on h(M) = V_f(M) / a - M through the last two iterates, falling back
/// to the fixed-point step when the secant is undefined or leaves [0, limit]. When the first step
/// points upward and its extrapolation reaches the cap, the cap is tried at once (if V_f / a >=
/// cap there, the cap is the answer; otherwise [M0, cap] brackets the root). Converged when the
/// step is below max(quantum / 2, 1e-3). Each step is one evaluation of `flutter_speed_at`.
struct MatchedMachOptions {
  std::optional<double> mach;  ///< given: one evaluation at it, nothing matched
  double guess = 0.5;          ///< M0 when not given
  double speed_of_sound = 340.294;  ///< a at the altitude [m/s]
  double mach_limit = 0.95;    ///< cap (the linear subsonic methods' validity)
  int max_iterations = 6;      ///< evaluations
  /// Matched Machs are rounded to a multiple of this (0: not rounded), so that points whose
  /// flutter Mach agree to it share one AIC set; the price is a staircase in V_f.
  double quantum = 0.0;
  void validate() const;  ///< throws ArgumentError naming the field
};
struct MatchedMachResult {
  double mach = 0.0;     ///< of the last evaluation
  bool matched = false;  ///< converged, given, or no flutter to match
  bool limited = false;  ///< V_f / a above the limit at the last evaluation: Q(k) at the cap, transonic
  int evaluations = 0;
  std::optional<double> flutter_speed;               ///< V_f at the last evaluation [m/s]
  std::vector<std::pair<double, double>> history;    ///< (Mach of Q(k), V_f / a) per evaluation
  /// The remarks a report prints (not settled; above the limit), without a case label.
  std::vector<std::string> notes;
};
/// `flutter_speed_at(M)` solves at Mach M (the caller keeps that solution) and returns V_f [m/s]
/// or empty when no flutter was found.
[[nodiscard]] MatchedMachResult match_mach(const std::function<std::optional<double>(double mach)>& flutter_speed_at,
                                           const MatchedMachOptions& options);

/// A list of Q(k) tables, divergence and flutter solves on one modal model: what a model file
/// or a deck asks for.
struct GafRequest {
  double mach = 0.0;
  std::vector<double> reduced_frequencies;  ///< empty: FlutterChainOptions::gaf's
  GafInterpolation interpolation = GafInterpolation::kLinear;
};
struct FlutterSolveRequest {
  double mach = 0.0;       ///< the table it uses (one of the requested Machs)
  FlutterOptions options;  ///< method, velocities, densities, k, tolerances
  std::string label;       ///< for the progress line
};
struct FlutterChainOptions {
  GafOptions gaf;                          ///< method and default k list
  std::vector<GafRequest> tables;          ///< one Q(k) table each; Machs distinct
  bool divergence = false;                 ///< solve_divergence on every table
  std::vector<FlutterSolveRequest> solves;
};
struct FlutterChainResult {
  std::map<double, GafTable> gaf;                          ///< by Mach
  std::vector<std::pair<double, DivergenceResult>> divergence;  ///< (Mach, result), in table order
  std::vector<FlutterResult> solves;                       ///< in request order
  std::vector<double> gaf_seconds, solve_seconds;          ///< wall time of each table and solve [s]
};

/// Where a FlutterChainError arose, so a front end can locate it in its input.
struct FlutterChainError : ArgumentError {
  enum class Stage { kGaf, kSolve } stage;
  std::size_t index;  ///< of the table or the solve request
  FlutterChainError(Stage s, std::size_t i, const std::string& what) : ArgumentError(what), stage(s), index(i) {}
};

/// Runs the tables, divergence and solves in order. The ArgumentErrors of gaf_table and
/// solve_flutter come out as FlutterChainError (same message). Numerical outcomes (no
/// crossing, not converged, no divergence) are statuses, never exceptions.
[[nodiscard]] FlutterChainResult run_flutter_chain(const ModalModel& model, const geometry::Mesh& mesh,
                                                   const FlutterChainOptions& options, aero::AicCache* cache = nullptr,
                                                   const Progress& progress = {});

/// Mode-count convergence of a flutter result (issue "the strut-braced wing answer", decision 4):
/// the first hard flutter crossing (critical_crossings) with the first n modes of a larger modal
/// basis, for increasing n. Q(k) of the first n modes is the leading n x n block of the larger
/// table (a generalized force couples two modes only), so one table serves every count.
struct ModeConvergenceOptions {
  std::vector<int> mode_counts{10, 20, 30};  ///< increasing, >= 1; empty: no convergence check
  double settled = 0.01;  ///< stop once the relative change of V_f between two counts is below it
  double flag = 0.02;     ///< a relative change above it (or flutter appearing or vanishing) is flagged
  /// false (default): the larger bases track the branches of the headline's modes only (the
  /// check asks whether more modes in the basis move them; a flutter of an added mode's own
  /// branch needs that mode in the headline); the cost of a count n is then about
  /// n_headline / n of tracking every branch. true: every branch is tracked.
  bool track_added_modes = false;
  void validate() const;  ///< throws ArgumentError naming the field
};
struct ModeCountFlutter {
  int n_modes = 0;
  std::optional<double> flutter_speed;      ///< first hard crossing [m/s]; empty: none in the sweep
  std::optional<double> flutter_frequency;  ///< [Hz]
  int flutter_mode = -1;                    ///< structural mode of its branch (0-based)
  Status status = Status::kSuccess;         ///< of the flutter solve
};
struct ModeConvergence {
  std::vector<ModeCountFlutter> counts;  ///< the headline's count first, then the larger ones solved
  std::optional<double> max_change;      ///< largest |V_f(n_i) / V_f(n_i-1) - 1| between consecutive counts
  bool flagged = false;  ///< a change above `flag`, or flutter at one count and none at the next
  bool settled = false;  ///< the last change is below `settled` (or no flutter at any count)
  std::string summary;   ///< "V_f with 10/20/30 modes: 301.2 m/s (mode 3, 4.1 Hz) / none / ...", then the largest change and the flag
};
/// `headline` is the result at its own mode count (the caller's flutter solve, kept as is); the
/// counts of `options` above it are solved with `structure` and `gaf` restricted to their first
/// n modes (a count above the available modes is replaced once by all of them). Velocities,
/// densities and the method come from `flutter`; crossings are classified by `classes`.
/// The Mach is the table's (the caller's headline Mach: not re-matched for the larger counts;
/// the summary names it). Throws ArgumentError for invalid options or sizes.
[[nodiscard]] ModeConvergence mode_convergence(const ModalStructure& structure, const GafTable& gaf,
                                               const FlutterOptions& flutter, const ModeCountFlutter& headline,
                                               const ModeConvergenceOptions& options,
                                               const CrossingClassOptions& classes = {},
                                               double min_frequency_hz = -std::numeric_limits<double>::infinity());

/// The modal model restricted to some of its modes (in that order); empty: unchanged.
[[nodiscard]] ModalModel select_modes(const ModalModel& model, const std::vector<int>& indices);

}  // namespace brace::aeroelastic
