#pragma once
/// \file
/// Model updating (issue "the strut-braced wing answer", calibration): the named parameters of a
/// ParameterisedModel (model.hpp) identified from measured or published structural data
/// (natural frequencies, a buckling factor: any output of the model), as engineers update a
/// finite-element model to a ground vibration test before they trust a flutter prediction.
/// An aeroelastic answer (a flutter speed) is never a target, always a prediction: calibrate()
/// refuses a target the model's is_aeroelastic_output() names (flutter, divergence, damping
/// criterion and Mach outputs of the strut-braced wing).
///
/// Problem. Parameters p_j in [lower_j, upper_j], scaled x_j = (p_j - lower_j) / (upper_j -
/// lower_j) in [0, 1]; residuals r_i = w_i (y_i(p) - t_i) / |t_i| (relative, weighted); minimise
/// 1/2 sum r_i^2 by Ceres Solver's trust-region Levenberg-Marquardt with the bounds (Agarwal,
/// Mierle et al., Ceres Solver, ceres-solver.org; Debian libceres-dev). The Jacobian is by
/// central differences in x with step h (CalibrationOptions::step, in the scaled variables,
/// one-sided inside a bound), the 2 n_p evaluations run in parallel (each serial inside, as the
/// study runner does: runner.hpp). A point the model cannot evaluate (it throws, an output is
/// missing) is an infeasible step for the solver (Ceres shrinks the trust region).
///
/// Identifiability. At the solution, the scaled Jacobian J (residuals x scaled parameters) has
/// singular values s_1 >= ... ; a direction with s_k < identifiability_ratio s_1 (or beyond the
/// number of targets) is not determined by the data; a parameter whose component in such a
/// direction exceeds 0.3 (|V_jk|) is reported as not identified. A parameter at a bound
/// (within 1e-6 of the scaled range) is reported: the fit is then `partial` with the bound
/// named, never a silent success.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "brace/core/status.hpp"
#include "brace/study/model.hpp"

namespace brace::study {

struct CalibrationParameter {
  std::string name;                 ///< a parameter of the model
  double start = 0.0;               ///< initial value [SI], within the bounds
  double lower = 0.0, upper = 0.0;  ///< physical bounds [SI], lower < upper
};

struct CalibrationTarget {
  std::string output;   ///< an output of the model (e.g. "with_pkg.f1", "buckling_factor")
  double value = 0.0;   ///< measured / published value, != 0 [SI]
  double weight = 1.0;  ///< of the relative residual, > 0
  std::string source;   ///< where the value comes from (reported)
};

struct CalibrationOptions {
  int max_iterations = 50;                           ///< Ceres iterations
  double step = 1e-4;                                ///< central-difference step in the scaled variables, > 0
  double function_tolerance = 1e-12;                 ///< Ceres: relative change of the cost
  double parameter_tolerance = 1e-10;                ///< Ceres: relative step
  double gradient_tolerance = 1e-14;                 ///< Ceres: max-norm of the projected gradient
  double identifiability_ratio = 1e-4;               ///< s_k / s_1 below it: a direction the data do not determine
  int threads = 0;                                   ///< parallel evaluations of the differences (0: all cores)
  std::function<void(const std::string&)> progress;  ///< one line per iteration
  void validate() const;                             ///< throws ArgumentError naming the field
};

struct CalibrationResult {
  /// kSuccess: converged, every parameter identified and inside its bounds; kPartial: converged
  /// with a parameter at a bound or not identified (message names it); kNotConverged: the
  /// iteration limit; kNoSolution: the solver found no better point than an unusable start.
  Status status = Status::kSuccess;
  std::string message;
  std::vector<CalibrationParameter> parameters;  ///< as given
  std::vector<double> values;                    ///< identified [SI]
  std::vector<bool> at_bound, identified;
  std::vector<CalibrationTarget> targets;
  std::vector<double> initial_outputs, final_outputs;  ///< y_i at the start and at the solution
  std::vector<double> residuals;                       ///< r_i at the solution (relative, weighted)
  double initial_cost = 0.0, final_cost = 0.0;         ///< 1/2 sum r_i^2
  int iterations = 0, evaluations = 0;
  /// Of the scaled Jacobian at the solution, decreasing, one per parameter (0 for the directions
  /// beyond the number of targets).
  Eigen::VectorXd singular_values;
  Eigen::MatrixXd singular_vectors;  ///< right singular vectors (scaled parameters x directions)
  std::string solver_report;         ///< Ceres's brief report
  double seconds = 0.0;
  [[nodiscard]] std::string report() const;  ///< the table of `brace calibrate`
};

/// Identifies the parameters (see the file comment). Throws ArgumentError for unknown names,
/// bad bounds or starts, an empty target list, an output the model does not have, or a start
/// the model cannot evaluate.
[[nodiscard]] CalibrationResult calibrate(const ParameterisedModel& model,
                                          const std::vector<CalibrationParameter>& parameters,
                                          const std::vector<CalibrationTarget>& targets,
                                          const CalibrationOptions& options = {});

}  // namespace brace::study
