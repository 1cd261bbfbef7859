#pragma once
/// \file
/// Static aeroelastic trim of a (strut-braced) wing at a load factor (seed Sec. 5.4, Eq. 5.16):
///     [K - P(x) Kg] x + q A x = F_g(n) + F_a(alpha),   L(x, alpha) = n W / 2 (half model),
/// with K the beam model, P Kg the geometric stiffness of the element axial forces of the
/// current solution (updated every iteration; Gallagher-Lee form), A the aerodynamic stiffness
/// of the vortex lattice through the spline (loads at the 1/4-chord force points from the
/// circulation induced by the structural slopes dh/dx at the 3/4-chord control points),
/// F_g = -n g M e_z the inertia of the structure at load factor n, F_a the rigid-wing loads at
/// angle of attack alpha, and alpha adjusted so that the lift balances n W (W the gross
/// weight; half of it on a symmetric half model).
///
/// The strut: its elements carry load only above the slack load factor (SLF). Below it (and at
/// negative n) the strut's axial stiffness is removed exactly: the axial directions of its
/// inner nodes that nothing else holds are condensed onto its ends (they follow the ends as
/// the bar would), its elements carry only their own weight along the axis, and the wing is the
/// cantilever; above it the strut is installed with the gap
/// delta0 it would need at n = SLF: an initial strain of its elements, N = k (delta - delta0),
/// with the gap distributed along the strut in proportion to the elements' compliance. A strut
/// that would go into compression is slack (bilinear law). Linear aerodynamics, small angles.
///
/// Strut-force target (issue "the strut-braced wing answer", decision 1): with
/// `strut_force_target` = F_t > 0 the gap delta0 is not taken from the slack load factor but
/// solved so that the strut force at `load_factor` is F_t (secant steps on F(delta0), each a full
/// trim; F is affine in delta0 up to the P Kg and aerodynamic coupling, so two or three steps
/// reach 1e-6 F_t). The slack load factor this gap implies is reported: the n at which the
/// strutless wing elongates the strut's chord by delta0, by linear interpolation between its
/// trims at n = 0 and n = load_factor (exact for the linear strutless system without P Kg); a
/// negative value is a pre-tension (the strut pulls already at n = 0).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "brace/aero/vortex_lattice.hpp"
#include "brace/aeroelastic/spline.hpp"
#include "brace/core/status.hpp"
#include "brace/structure/assembly.hpp"

namespace brace::aeroelastic {

struct TrimOptions {
  double load_factor = 1.0;                          ///< n [-]
  double weight = 0.0;                               ///< W, gross weight of the aircraft [N] (> 0)
  double density = 1.225;                            ///< [kg/m^3]
  double velocity = 100.0;                           ///< true airspeed [m/s]
  double gravity = 9.80665;                          ///< [m/s^2], along -z of the model
  bool half_model = true;                            ///< the lift to trim is n W / 2
  std::vector<structure::ElementId> strut_elements;  ///< empty: no strut
  double slack_load_factor = 0.0;                    ///< SLF: the strut engages above it
  /// F_t [N], > 0: solve the gap for this strut force at load_factor (slack_load_factor unused).
  std::optional<double> strut_force_target;
  bool geometric_stiffness = true;  ///< include P(x) Kg
  int max_iterations = 50;
  double tolerance = 1e-9;  ///< on the relative change of alpha, the strut force and x
  void validate() const;    ///< throws ArgumentError
};

struct TrimResult {
  Status status = Status::kSuccess;  ///< kNotConverged: iteration limit; kSingular: unsolvable system
  std::string message;
  double alpha = 0.0;            ///< trimmed angle of attack [rad]
  double lift = 0.0;             ///< [N] (of the half model when half_model)
  Eigen::VectorXd displacement;  ///< full DOFs [m, rad]
  Eigen::VectorXd axial_force;   ///< per element, tension positive [N]
  double strut_force = 0.0;      ///< axial force of the strut, tension positive [N]
  bool strut_engaged = false;
  double strut_gap = 0.0;  ///< delta0 [m]
  /// With a strut-force target: the slack load factor the solved gap implies (see the file
  /// comment); otherwise the options' slack load factor.
  double implied_slack_load_factor = 0.0;
  int target_iterations = 0;             ///< trims of the strut-force-target search
  Eigen::VectorXd panel_normal_force;    ///< [N] per panel (along the spline normal)
  std::vector<double> residual_history;  ///< relative change per iteration
  int iterations = 0;
  [[nodiscard]] std::string report() const;
};

/// Trims the wing. `transfer` maps the model's full DOFs to the boxes of `vlm`'s mesh.
/// Throws ArgumentError for invalid options or inconsistent sizes, an unknown strut element.
[[nodiscard]] TrimResult solve_trim(const structure::AssembledModel& model, const aero::VortexLattice& vlm,
                                    const SplineTransfer& transfer, const TrimOptions& options);

}  // namespace brace::aeroelastic
