#pragma once
/// \file
/// Flutter solutions of a modal model with tabulated generalized aerodynamic forces
/// (generalized_forces.hpp), in NASTRAN's conventions (MSC Nastran Aeroelastic Analysis User's
/// Guide, Sec. 2.6; seed Sec. 5.2, Eqs 5.9-5.15).
///
/// Methods:
///  - kK (the seed's method, NASTRAN's K): harmonic motion with artificial structural damping g,
///        [-omega^2 M + (1 + i g) K - q Q(k)] u = 0, q = rho V^2/2, V = omega b / k, solved at each
///        tabulated-or-requested k as the eigenproblem (K_g^{-1} [M + rho/2 (b/k)^2 Q(k)]) u =
///        lambda u, lambda = (1 + i g)/omega^2 (K_g = K with the modal structural damping). Branches
///        are followed through k by eigenvector correlation; g is meaningful only where it is 0.
///  - kKE: the same eigenvalues, ranked by frequency at each k (NASTRAN's KE: no eigenvectors).
///  - kPK (NASTRAN's PK): at each velocity, for each root, iterate
///        [M p^2 + (B - rho b V Q^I(k)/(2k)) p + (K - q Q^R(k))] u = 0,   p = omega (gamma +- i),
///        k = omega b / V, until k converges; damping g = 2 gamma. A real root (k -> 0) reports
///        g = 2 p b / (V ln 2) as MSC does (ERRATA.md) and is flagged.
///  - kPRational: the p-method on a Roger rational-function approximation of Q(p),
///        Q(pbar) ~ A0 + A1 pbar + A2 pbar^2 + sum_j A_{2+j} pbar / (pbar + beta_j), pbar = p b / V,
///        fitted by least squares to the tabulated Q(ik), as a first-order state-space system
///        whose eigenvalues are the roots for any damping (no matching iteration; the augmented
///        aerodynamic lag states are separated from the structural roots by continuation from
///        the structure's own roots). Chosen over the g-method because its state-space model is
///        what aeroservoelastic and gust work reuse, and its fit error is measurable (reported).
/// Every velocity is a true airspeed [m/s]; equivalent airspeeds use rho0 = 1.225 kg/m^3.
/// Numerical failures (a PK root that does not converge, no crossing in range) are statuses.

#include <Eigen/Core>
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brace/aeroelastic/generalized_forces.hpp"
#include "brace/core/status.hpp"

namespace brace::aeroelastic {

enum class FlutterMethod { kK, kKE, kPK, kPRational };

/// The one name table of the flutter methods: stable names "pk", "k", "ke", "p" (YAML, JSON,
/// Python, file tags) and the display names of the one-line report ("K", "KE", "PK",
/// "p (Roger RFA)").
[[nodiscard]] const char* to_string(FlutterMethod method) noexcept;
[[nodiscard]] const char* display_name(FlutterMethod method) noexcept;
/// The method of a stable name; empty for an unknown name.
[[nodiscard]] std::optional<FlutterMethod> parse_flutter_method(std::string_view name) noexcept;
/// "pk, k, ke or p" (for error messages).
[[nodiscard]] std::string flutter_method_names();

struct FlutterOptions {
  FlutterMethod method = FlutterMethod::kPK;
  /// PK and PRational: true airspeeds [m/s], > 0; strictly increasing when one density is given.
  std::vector<double> velocities;
  /// Air density [kg/m^3]: one value for all velocities (a velocity sweep), or one per velocity:
  /// then (velocities[i], densities[i]) is any path of flight conditions followed in order
  /// (an altitude sweep at constant Mach, matched points); branches are continued along it and
  /// crossings interpolated between consecutive conditions.
  std::vector<double> densities;
  /// K and KE: reduced frequencies (b = the table's semichord), any order, > 0; empty = the
  /// table's nonzero k.
  std::vector<double> reduced_frequencies;
  int max_iterations = 60;           ///< PK: per root and velocity
  double tolerance = 1e-7;           ///< PK: on k, relative to max(k, 1e-3)
  /// PK after the first flight condition: each branch continued from its previous root and shape
  /// by Newton on the quadratic eigenproblem (M p^2 + B_eff(k) p + K_eff(k)) u = 0 with k updated
  /// each step (nonlinear inverse iteration, A. Ruhe, SIAM J. Numer. Anal. 10(4), 1973: one n x n
  /// complex LU per step instead of the 2n x 2n state matrix's eigensolve), accepted only where
  /// the branch's identity is plain (an oscillatory root near the extrapolated start, its shape
  /// like the previous one, no other branch near it); elsewhere the state-matrix iteration. Same
  /// roots to the tolerance (tests/unit/aeroelastic). false: the state-matrix iteration always.
  bool pk_continuation = true;
  /// Modal structural damping enters PK as the equivalent viscous B_ii += g omega_i M_ii
  /// (NASTRAN's KDAMP = 1) and K/KE as K_ii (1 + i g) (their definition of g).
  std::vector<double> rational_lags;  ///< PRational: beta_j (reduced); empty = 4 lags spread over the table
  int n_track_modes = -1;             ///< number of branches to follow (lowest); -1 = all
  double reference_density = 1.225;   ///< rho0 for equivalent airspeed [kg/m^3]
  void validate(int n_mode) const;
};

/// One root at one flight condition.
struct FlutterPoint {
  double velocity = 0.0;        ///< true airspeed [m/s]
  double density = 0.0;         ///< [kg/m^3]
  double eas = 0.0;             ///< equivalent airspeed [m/s]
  double reduced_frequency = 0.0;
  double frequency_hz = 0.0;
  double damping_g = 0.0;       ///< g = 2 gamma (PK, PRational) or the K-method's g
  std::complex<double> p;       ///< root [1/s] (PK, PRational); i omega (1 + i g/2) for K
  Eigen::VectorXcd shape;       ///< modal participation (unit norm, largest component real)
  bool converged = true;
  bool real_root = false;       ///< zero-frequency root (divergence branch)
  bool extrapolated = false;    ///< Q(k) came from outside the table
  int iterations = 0;
};

struct FlutterBranch {
  int mode = 0;                 ///< index of the structural mode it starts from
  std::vector<FlutterPoint> points;
};

struct FlutterCrossing {
  enum class Kind { kFlutter, kRestabilises, kDivergence };
  Kind kind = Kind::kFlutter;
  int branch = 0;
  double velocity = 0.0;        ///< interpolated where g = 0 (or the real root crosses 0) [m/s]
  double eas = 0.0;             ///< [m/s]
  double density = 0.0;         ///< [kg/m^3]
  double frequency_hz = 0.0;
  double reduced_frequency = 0.0;
};

/// "flutter", "restabilises", "divergence".
[[nodiscard]] const char* to_string(FlutterCrossing::Kind kind) noexcept;

struct FlutterResult {
  Status status = Status::kSuccess;  ///< kNoSolution: no crossing in range; kNotConverged: some PK roots failed (crossings still reported)
  std::string message;
  FlutterMethod method = FlutterMethod::kPK;
  std::vector<FlutterBranch> branches;
  std::vector<FlutterCrossing> crossings;   ///< by increasing velocity
  std::vector<std::string> notes;           ///< extrapolation, unconverged roots, fit error
  double rational_fit_error = 0.0;          ///< PRational: max |Q_fit - Q| / max |Q| on the table
  /// PRational: the largest real root of the whole system at each condition (-inf when none);
  /// its upward crossing of 0 is reported as divergence even when no tracked branch carries it.
  std::vector<double> largest_real_root;
  /// The lowest flutter crossing, if any.
  [[nodiscard]] const FlutterCrossing* first_flutter() const;
  /// One line: method, the first flutter and divergence points or the least-damped branch.
  [[nodiscard]] std::string report() const;
};

/// Solves the flutter problem. Throws ArgumentError for invalid options or inconsistent sizes
/// (the table's modes vs the structure's, velocities not increasing, densities <= 0).
[[nodiscard]] FlutterResult solve_flutter(const ModalStructure& structure, const GafTable& gaf,
                                          const FlutterOptions& options);

/// Crossings of a set of branches (g from - to + is flutter, + to - a hump that restabilises,
/// a real root whose p crosses 0 upward is divergence), linear interpolation in g (or p)
/// between consecutive points of each branch in its sweep order (increasing velocity for PK
/// and p, decreasing k for K and KE), as NASTRAN's users read the V-g table. Returned by
/// increasing velocity.
[[nodiscard]] std::vector<FlutterCrossing> find_crossings(const std::vector<FlutterBranch>& branches);

}  // namespace brace::aeroelastic
