#pragma once
/// \file
/// Prescribed harmonic motions of a panel mesh and the unsteady loads they produce: the
/// normalwash of a motion, the pressures from any influence-matrix provider (the classic DLM
/// of doublet_lattice.hpp, the seed's methods later, or a user function), lift and moment
/// coefficients, and generalized aerodynamic forces (GAF) over a list of reduced frequencies.
///
/// Time dependence e^{i omega t}; reduced frequency k = omega b / U with b = REFC / 2
/// (NASTRAN's convention, as DlmOptions). Frame: the aerodynamic frame of lifting_surface.hpp
/// (x downstream, y starboard, z up), SI units.
///
/// Sign convention (the one of doublet_lattice.hpp and of the VLM). A motion is a displacement
/// field u(r) e^{i omega t} [m]; on each panel its normal displacement is h = n . u with n the
/// panel's flat normal (Panel::geometric_normal: linear theory about the planar mean surface;
/// camber and incidence belong to the steady problem and do not enter the oscillatory one).
/// Flow tangency on the moving surface, linearised (Bisplinghoff, Ashley & Halfman,
/// "Aeroelasticity", 1955, Eq. 5-4: w = dz/dt + U dz/dx) gives the normalwash that the
/// pressures must induce at the 3/4-chord control point:
///     w / U = n . du/dx + (i omega / U) n . u = dh/dx + i (k / b) h,
/// and the influence matrix D of doublet_lattice.hpp is solved as  D dCp = w / U.
/// dCp = Cp_lower - Cp_upper: a positive dCp pushes the panel along +n. Check: at k = 0 a
/// nose-up pitch theta about +y has h = -theta (x - x0), w/U = -theta, which is the VLM's
/// right-hand side -n.V/U of an angle of attack theta, and gives positive lift.
/// Positive senses: plunge along +z (up); pitch right-handed about its axis (about +y: nose
/// up); a control surface right-handed about its hinge line hinge_a -> hinge_b (the VLM's
/// sense: trailing edge down on a starboard surface).
///
/// Loads per unit dynamic pressure q = rho U^2 / 2 (so that a force is q times the value):
///  - panel force dCp_p A_p n_p acting at the load point (the midpoint of the bound vortex,
///    1/4 of the panel chord, where the DLM concentrates the pressure of a box);
///  - force and moment of the whole configuration (a symmetric or antisymmetric half counts
///    its mirror image), CL = F_z / S_ref, Cm = M_y / (S_ref c_ref) (nose up positive, about
///    ReferenceValues::moment_point), Cl = M_x / (S_ref b_ref);
///  - generalized aerodynamic forces, NASTRAN's QHH convention (generalized force on mode i
///    = q sum_j Q_ij xi_j, per unit amplitude of the motions as given):
///        Q_ij = sum over the panels of the mesh of h_i(load point) dCp_j A_p   [m^2 x units],
///    i.e. the virtual work of the pressures of motion j in the displacements of motion i.
///    Only the panels of the mesh are summed: a half model gives the GAF of the half model,
///    as NASTRAN's symmetric half models do.
///
/// Throws ArgumentError (message naming the value and the rule) for: k < 0 or non-finite, a
/// panel with a non-positive or non-finite area, an unknown control name, per-panel values of
/// the wrong size, an influence matrix of the wrong size, invalid options. A singular or
/// non-finite influence matrix is a Status in the result, never an exception.

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/vortex_lattice.hpp"
#include "brace/core/status.hpp"
#include "brace/geometry/lifting_surface.hpp"

namespace brace::aero {

/// A prescribed harmonic motion. Build it with the named constructors.
struct Motion {
  enum class Kind {
    kPlunge,       ///< rigid translation `amplitude` [m] along +z
    kPitch,        ///< rigid rotation `amplitude` [rad] about the axis through axis_point along axis_direction
    kControl,      ///< rotation `amplitude` [rad] of the panels of control `control` about its hinge line
    kShape,        ///< displacement field u(r) [m] given by `displacement`
    kPanelValues,  ///< normal displacement and its x slope given at each control point
  };
  std::string name;
  Kind kind = Kind::kPlunge;
  double amplitude = 1.0;  ///< [m] for kPlunge, [rad] for kPitch and kControl; unused otherwise
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();       ///< kPitch: a point of the axis [m]
  Eigen::Vector3d axis_direction = Eigen::Vector3d::UnitY();  ///< kPitch: axis direction (normalised on use)
  std::string control;                                        ///< kControl: name of a Mesh control surface
  /// kShape: u(r) [m] at a point r [m] of the aerodynamic frame. The x slope is taken by central
  /// differences with a step of 1e-5 of the panel chord (truncation ~1e-10 of the chord^2 u''').
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> displacement;
  Eigen::VectorXd normal_displacement;  ///< kPanelValues: h = n . u at each control point [m]
  Eigen::VectorXd slope;                ///< kPanelValues: dh/dx at each control point [-]

  [[nodiscard]] static Motion plunge(std::string name, double amplitude = 1.0);
  /// Nose-up pitch about the spanwise axis through `axis_point` with the default direction.
  [[nodiscard]] static Motion pitch(std::string name, double angle, const Eigen::Vector3d& axis_point,
                                    const Eigen::Vector3d& axis_direction = Eigen::Vector3d::UnitY());
  [[nodiscard]] static Motion control_rotation(std::string name, std::string control, double angle);
  [[nodiscard]] static Motion shape(std::string name, std::function<Eigen::Vector3d(const Eigen::Vector3d&)> u);
  /// h and dh/dx at the control points (one per panel). The displacement at the load point is
  /// extrapolated linearly: h_load = h - (x_cp - x_load) dh/dx.
  [[nodiscard]] static Motion panel_values(std::string name, Eigen::VectorXd h, Eigen::VectorXd dhdx);
};

/// A motion sampled on a mesh: everything the pressure solvers and the GAF need.
struct MotionSamples {
  Eigen::VectorXd h;       ///< normal displacement n . u at each control point [m]
  Eigen::VectorXd dhdx;    ///< n . du/dx at each control point [-]
  Eigen::VectorXd h_load;  ///< n . u at each load point (midpoint of the bound vortex) [m]
};

/// Samples `motion` on `mesh`. Throws ArgumentError for an unknown control, per-panel values
/// of the wrong size or non-finite, a kShape without a function, a zero pitch axis, or a panel
/// whose area is not > 0 (naming the panel).
[[nodiscard]] MotionSamples sample_motion(const Motion& motion, const geometry::Mesh& mesh);

/// w/U = dh/dx + i (k/b) h at each control point (see the file comment).
/// Throws ArgumentError for k < 0 or b <= 0.
[[nodiscard]] Eigen::VectorXcd normalwash(const MotionSamples& samples, double reduced_frequency, double semichord);

/// Any method that gives the influence matrix D(k) (N x N, D dCp = w/U) of a fixed mesh.
using AicProvider = std::function<Eigen::MatrixXcd(double reduced_frequency)>;

/// D(k) at several reduced frequencies in one call (a method's *_aic_set: the pair geometry
/// computed once for all of them), in the order given.
using AicSetProvider = std::function<std::vector<Eigen::MatrixXcd>(const std::vector<double>& reduced_frequencies)>;

/// The classic DLM (doublet_lattice_aic) of a copy of `mesh` with `options` (validated now).
[[nodiscard]] AicProvider dlm_aic_provider(const geometry::Mesh& mesh, const DlmOptions& options);

struct UnsteadyOptions {
  double reference_semichord = 0.5;  ///< b = REFC/2 [m], the length of k (must match the provider's)
  ReferenceValues reference;         ///< S_ref, c_ref, b_ref of the whole configuration, moment point
  void validate() const;             ///< throws ArgumentError
};

/// Loads of one motion at one reduced frequency, per unit dynamic pressure.
struct MotionLoads {
  std::string name;
  Eigen::VectorXcd delta_cp;                           ///< dCp on each panel (lower - upper)
  Eigen::Vector3cd force = Eigen::Vector3cd::Zero();   ///< whole configuration [m^2]
  Eigen::Vector3cd moment = Eigen::Vector3cd::Zero();  ///< whole configuration, about the moment point [m^3]
  std::complex<double> CL, Cm, Cl;                     ///< F_z / S, M_y / (S c), M_x / (S b)
};

/// Loads of every motion at one reduced frequency.
struct UnsteadyLoads {
  double reduced_frequency = 0.0;
  Status status = Status::kSuccess;
  std::string message;
  std::vector<MotionLoads> motions;
  Eigen::MatrixXcd gaf;  ///< Q (n_motion x n_motion), see the file comment
};

/// The GAF set over a list of reduced frequencies.
struct GafSet {
  Status status = Status::kSuccess;  ///< the worst status over the frequencies
  std::string message;
  std::vector<std::string> motion_names;
  std::vector<UnsteadyLoads> frequencies;    ///< in the order of the requested k
  [[nodiscard]] std::string report() const;  ///< one line
};

/// Force and moment of the whole configuration from forces applied at points (and couples),
/// the mirror half counted when the mesh has a symmetry plane: a symmetric image carries
/// (F_x, -F_y, F_z) at (x, -y, z) and the couple (-C_x, C_y, -C_z); an antisymmetric one
/// their negatives. points, forces, couples: 3 x m (couples may be empty).
struct Resultant {
  Eigen::Vector3cd force = Eigen::Vector3cd::Zero();
  Eigen::Vector3cd moment = Eigen::Vector3cd::Zero();
};
[[nodiscard]] Resultant whole_configuration_resultant(geometry::Symmetry symmetry, const Eigen::Matrix3Xd& points,
                                                      const Eigen::Matrix3Xcd& forces, const Eigen::Matrix3Xcd& couples,
                                                      const Eigen::Vector3d& moment_point);

/// Loads of given panel pressures (N x n_motion, one column per motion): forces, coefficients
/// and Q_ij = sum_p h_load_i(p) dCp_j(p) A_p. Throws ArgumentError on a size mismatch.
[[nodiscard]] UnsteadyLoads loads_from_pressures(const geometry::Mesh& mesh, const std::vector<MotionSamples>& samples,
                                                 const std::vector<std::string>& names,
                                                 const Eigen::MatrixXcd& delta_cp, double reduced_frequency,
                                                 const UnsteadyOptions& options);

/// Loads of `motions` at one k from the influence matrix D of that k: one LU factorisation,
/// every motion a right-hand side. Status kSingular (D singular to working precision, reciprocal
/// condition estimate < 1e-14) or kNoSolution (non-finite entries of D) instead of a result.
[[nodiscard]] UnsteadyLoads solve_unsteady(const geometry::Mesh& mesh, const Eigen::MatrixXcd& aic,
                                           double reduced_frequency, const std::vector<MotionSamples>& samples,
                                           const std::vector<std::string>& names, const UnsteadyOptions& options);

/// Called after each reduced frequency (for progress reports and for writing the matrices
/// without keeping them all): index of k, the influence matrix used, the loads.
using FrequencyObserver = std::function<void(std::size_t i_k, double reduced_frequency, const Eigen::MatrixXcd& aic,
                                             const UnsteadyLoads& loads)>;

/// The GAF set: for each k of `reduced_frequencies`, D = provider(k), then solve_unsteady.
/// Throws ArgumentError for an empty list, a k < 0, duplicate or empty motion names, no motion.
[[nodiscard]] GafSet compute_gaf_set(const geometry::Mesh& mesh, const AicProvider& provider,
                                     std::span<const double> reduced_frequencies, const std::vector<Motion>& motions,
                                     const UnsteadyOptions& options, const FrequencyObserver& observer = {});

/// The same with a set provider: the reduced frequencies in chunks of at most
/// `matrices_per_call` (>= 1; aic_chunk_size gives it from a memory budget), each chunk one
/// provider call, then one LU and solve per k. Same results as one k at a time.
[[nodiscard]] GafSet compute_gaf_set(const geometry::Mesh& mesh, const AicSetProvider& provider,
                                     std::span<const double> reduced_frequencies, const std::vector<Motion>& motions,
                                     const UnsteadyOptions& options, std::size_t matrices_per_call,
                                     const FrequencyObserver& observer = {});

/// How many complex N x N matrices fit in `budget_bytes` (16 N^2 bytes each), at least 1.
[[nodiscard]] std::size_t aic_chunk_size(int n_panel, double budget_bytes);

}  // namespace brace::aero
