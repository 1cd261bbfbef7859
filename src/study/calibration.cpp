// Model updating by bounded nonlinear least squares (see calibration.hpp).
#include "brace/study/calibration.hpp"

#include <omp.h>

#include <Eigen/SVD>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <sstream>

#include <ceres/ceres.h>

#include "brace/core/error.hpp"
#include "brace/core/text.hpp"
#include "brace/core/timing.hpp"
#include "brace/study/runner.hpp"

namespace brace::study {

void CalibrationOptions::validate() const {
  if (max_iterations < 1) throw ArgumentError("CalibrationOptions.max_iterations must be >= 1");
  if (!(step > 0.0 && step < 0.1))
    throw ArgumentError("CalibrationOptions.step = " + format_g(step) + " must be in (0, 0.1)");
  if (!(function_tolerance > 0.0) || !(parameter_tolerance > 0.0) || !(gradient_tolerance > 0.0))
    throw ArgumentError("CalibrationOptions: the tolerances must be > 0");
  if (!(identifiability_ratio > 0.0 && identifiability_ratio < 1.0))
    throw ArgumentError("CalibrationOptions.identifiability_ratio = " + format_g(identifiability_ratio) +
                        " must be in (0, 1)");
  if (threads < 0) throw ArgumentError("CalibrationOptions.threads must be >= 0");
}

namespace {

struct Context {
  explicit Context(const ParameterisedModel& m) : model(m) {}
  const ParameterisedModel& model;
  std::vector<std::string> names, outputs;
  std::vector<double> lower, range, target, weight;
  double step = 1e-4;
  int threads = 1;
  std::shared_ptr<aero::AicCache> cache = std::make_shared<aero::AicCache>();
  mutable std::atomic<int> evaluations{0};

  std::vector<double> physical(const double* x) const {
    std::vector<double> p(names.size());
    for (std::size_t j = 0; j < p.size(); ++j) p[j] = lower[j] + x[j] * range[j];
    return p;
  }
  // The outputs at scaled point x; empty when the model cannot give them.
  std::optional<std::vector<double>> outputs_at(const double* x) const {
    ++evaluations;
    try {
      const ModelEvaluation e = model.evaluate(names, physical(x), outputs, std::nullopt, cache);
      std::vector<double> y;
      for (const auto& o : e.outputs) {
        if (!o.value || !std::isfinite(*o.value)) return std::nullopt;
        y.push_back(*o.value);
      }
      if (y.size() != outputs.size()) return std::nullopt;
      return y;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  void residuals(const std::vector<double>& y, double* r) const {
    for (std::size_t i = 0; i < y.size(); ++i) r[i] = weight[i] * (y[i] - target[i]) / std::abs(target[i]);
  }
};

class Residuals final : public ceres::CostFunction {
 public:
  explicit Residuals(const Context& c) : c_(c) {
    set_num_residuals(static_cast<int>(c.outputs.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(c.names.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* x = parameters[0];
    const auto y0 = c_.outputs_at(x);
    if (!y0) return false;
    c_.residuals(*y0, residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr) return true;
    const int np = static_cast<int>(c_.names.size()), nr = num_residuals();
    // the stencil: x + h e_j and x - h e_j, one-sided at a bound
    std::vector<std::vector<double>> pts;
    std::vector<double> denom(np);
    for (int j = 0; j < np; ++j) {
      std::vector<double> a(x, x + np), b(x, x + np);
      double hi = std::min(1.0, x[j] + c_.step), lo = std::max(0.0, x[j] - c_.step);
      a[j] = hi;
      b[j] = lo;
      denom[j] = hi - lo;
      pts.push_back(a);
      pts.push_back(b);
    }
    std::vector<std::optional<std::vector<double>>> ys(pts.size());
    {
      const SerialKernels serial;
      const int n_threads = std::max(1, std::min<int>(c_.threads, static_cast<int>(pts.size())));
#pragma omp parallel for num_threads(n_threads) schedule(dynamic)
      for (int k = 0; k < static_cast<int>(pts.size()); ++k) {
        omp_set_num_threads(1);
        ys[k] = c_.outputs_at(pts[k].data());
      }
    }
    for (int j = 0; j < np; ++j) {
      const auto& ya = ys[2 * j];
      const auto& yb = ys[2 * j + 1];
      if (!ya || !yb || !(denom[j] > 0.0)) return false;
      for (int i = 0; i < nr; ++i)
        jacobians[0][i * np + j] = c_.weight[i] * ((*ya)[i] - (*yb)[i]) / std::abs(c_.target[i]) / denom[j];
    }
    return true;
  }

 private:
  const Context& c_;
};

class ProgressCallback final : public ceres::IterationCallback {
 public:
  explicit ProgressCallback(const std::function<void(const std::string&)>& f) : f_(f) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (f_)
      f_("iteration " + std::to_string(s.iteration) + ": cost " + format_g(s.cost, 6) + ", |gradient| " +
         format_g(s.gradient_max_norm, 3) + (s.step_is_successful ? "" : " (step rejected)"));
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<void(const std::string&)>& f_;
};

std::string pct(double v) { return format_printf("%+.3f %%", 100.0 * v); }

}  // namespace

CalibrationResult calibrate(const ParameterisedModel& model, const std::vector<CalibrationParameter>& parameters,
                            const std::vector<CalibrationTarget>& targets, const CalibrationOptions& options) {
  options.validate();
  const auto t0 = SteadyClock::now();
  if (parameters.empty()) throw ArgumentError("calibrate: no parameters");
  if (targets.empty()) throw ArgumentError("calibrate: no targets");
  Context c(model);
  c.step = options.step;
  c.threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  for (const auto& p : parameters) {
    const ParameterInfo& info = find_parameter(model.parameters(), p.name);
    if (info.kind != ParameterKind::kReal)
      throw ArgumentError("calibrate: parameter '" + p.name + "' is not continuous (an integer or a switch)");
    if (!(std::isfinite(p.lower) && std::isfinite(p.upper) && p.lower < p.upper))
      throw ArgumentError("calibrate: parameter '" + p.name + "': bounds [" + format_g(p.lower) + ", " +
                          format_g(p.upper) + "] must be finite with lower < upper");
    if (!(p.start >= p.lower && p.start <= p.upper))
      throw ArgumentError("calibrate: parameter '" + p.name + "': start " + format_g(p.start) + " is outside [" +
                          format_g(p.lower) + ", " + format_g(p.upper) + "]");
    for (const auto& n : c.names)
      if (n == p.name) throw ArgumentError("calibrate: parameter '" + p.name + "' is given twice");
    c.names.push_back(p.name);
    c.lower.push_back(p.lower);
    c.range.push_back(p.upper - p.lower);
  }
  for (const auto& t : targets) {
    model.check_output(t.output);
    if (model.is_aeroelastic_output(t.output))
      throw ArgumentError("calibrate: target '" + t.output +
                          "' is an aeroelastic answer: calibrate to structural data (frequencies, a buckling "
                          "factor) and predict the flutter speed");
    if (const std::string why = model.unavailable(t.output); !why.empty())
      throw ArgumentError("calibrate: target '" + t.output + "' " + why);
    if (!(std::isfinite(t.value) && t.value != 0.0))
      throw ArgumentError("calibrate: target '" + t.output + "' = " + format_g(t.value) + " must be finite and != 0");
    if (!(t.weight > 0.0 && std::isfinite(t.weight)))
      throw ArgumentError("calibrate: target '" + t.output + "': weight must be > 0");
    c.outputs.push_back(t.output);
    c.target.push_back(t.value);
    c.weight.push_back(t.weight);
  }
  model.validate();

  CalibrationResult r;
  r.parameters = parameters;
  r.targets = targets;
  const int np = static_cast<int>(parameters.size()), nr = static_cast<int>(targets.size());
  std::vector<double> x(np);
  for (int j = 0; j < np; ++j) x[j] = (parameters[j].start - c.lower[j]) / c.range[j];
  {
    model.check_point(c.names, c.physical(x.data()));
    const auto y = c.outputs_at(x.data());
    if (!y) {
      // say why: evaluate once more for the message
      const ModelEvaluation e = model.evaluate(c.names, c.physical(x.data()), c.outputs, std::nullopt, c.cache);
      std::string why;
      for (const auto& o : e.outputs)
        if (!o.value) why += (why.empty() ? "" : "; ") + o.missing;
      throw ArgumentError("calibrate: the model cannot evaluate the start point: " + why);
    }
    r.initial_outputs = *y;
    std::vector<double> res(nr);
    c.residuals(*y, res.data());
    for (double v : res) r.initial_cost += 0.5 * v * v;
  }

  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(new Residuals(c), nullptr, x.data());
  for (int j = 0; j < np; ++j) {
    problem.SetParameterLowerBound(x.data(), j, 0.0);
    problem.SetParameterUpperBound(x.data(), j, 1.0);
  }
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.gradient_tolerance = options.gradient_tolerance;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  ProgressCallback cb(options.progress);
  so.callbacks.push_back(&cb);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  r.solver_report = summary.BriefReport();
  r.iterations = static_cast<int>(summary.iterations.size());

  // the solution: outputs, residuals, the scaled Jacobian and its singular values
  r.values.resize(np);
  r.at_bound.assign(np, false);
  for (int j = 0; j < np; ++j) {
    r.values[j] = c.lower[j] + x[j] * c.range[j];
    r.at_bound[j] = x[j] <= 1e-6 || x[j] >= 1.0 - 1e-6;
  }
  Eigen::MatrixXd J(nr, np);
  std::vector<double> res(nr);
  {
    const Residuals f(c);
    const double* blocks[] = {x.data()};
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Jr(nr, np);  // Ceres's layout
    double* jac[] = {Jr.data()};
    if (!f.Evaluate(blocks, res.data(), jac)) {
      r.status = Status::kNoSolution;
      r.message = "the model cannot be evaluated at the solver's last point";
      r.evaluations = c.evaluations.load();
      r.seconds = seconds_since(t0);
      return r;
    }
    J = Jr;
  }
  // the outputs at the solution from its residuals (r_i = w_i (y_i - t_i) / |t_i|)
  r.final_outputs.resize(nr);
  for (int i = 0; i < nr; ++i) r.final_outputs[i] = c.target[i] + res[i] * std::abs(c.target[i]) / c.weight[i];
  r.residuals = res;
  for (double v : res) r.final_cost += 0.5 * v * v;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  // one singular value per scaled parameter: the directions beyond the number of targets have 0
  r.singular_values = Eigen::VectorXd::Zero(np);
  r.singular_values.head(svd.singularValues().size()) = svd.singularValues();
  r.singular_vectors = svd.matrixV();
  r.identified.assign(np, true);
  const double s1 = r.singular_values.size() > 0 ? r.singular_values[0] : 0.0;
  for (int k = 0; k < np; ++k) {
    const double sk = k < r.singular_values.size() ? r.singular_values[k] : 0.0;
    if (sk >= options.identifiability_ratio * s1 && s1 > 0.0) continue;
    for (int j = 0; j < np; ++j)
      if (std::abs(r.singular_vectors(j, k)) > 0.3) r.identified[j] = false;
  }
  r.evaluations = c.evaluations.load();

  std::string issues;
  for (int j = 0; j < np; ++j) {
    if (r.at_bound[j])
      issues += (issues.empty() ? "" : "; ") + parameters[j].name + " is at its " + (x[j] <= 0.5 ? "lower" : "upper") +
                " bound " + format_g(x[j] <= 0.5 ? parameters[j].lower : parameters[j].upper);
    if (!r.identified[j])
      issues += (issues.empty() ? "" : "; ") + parameters[j].name + " is not identified by the data";
  }
  if (summary.termination_type == ceres::CONVERGENCE) {
    r.status = issues.empty() ? Status::kSuccess : Status::kPartial;
    r.message = issues.empty() ? "converged" : "converged, but " + issues;
  } else if (summary.termination_type == ceres::NO_CONVERGENCE) {
    r.status = Status::kNotConverged;
    r.message = "no convergence in " + std::to_string(options.max_iterations) + " iterations" +
                (issues.empty() ? "" : "; " + issues);
  } else {
    r.status = Status::kNoSolution;
    r.message = "the solver stopped: " + summary.message;
  }
  r.seconds = seconds_since(t0);
  return r;
}

std::string CalibrationResult::report() const {
  std::ostringstream os;
  os << "calibration: " << to_string(status) << " (" << message << "); cost " << format_g(initial_cost, 6) << " -> "
     << format_g(final_cost, 6) << ", " << iterations << " iterations, " << evaluations << " model evaluations, "
     << format_printf("%.1f", seconds) << " s\n";
  os << format_printf("  %-34s %12s %12s %12s %12s  %s\n", "parameter", "start", "value", "lower", "upper", "");
  for (std::size_t j = 0; j < parameters.size(); ++j)
    os << format_printf("  %-34s %12.6g %12.6g %12.6g %12.6g  %s%s\n", parameters[j].name.c_str(), parameters[j].start,
                        j < values.size() ? values[j] : 0.0, parameters[j].lower, parameters[j].upper,
                        j < at_bound.size() && at_bound[j] ? "AT BOUND " : "",
                        j < identified.size() && !identified[j] ? "NOT IDENTIFIED" : "");
  os << format_printf("  %-34s %12s %12s %12s %12s\n", "target", "value", "start", "fit", "residual");
  for (std::size_t i = 0; i < targets.size(); ++i)
    os << format_printf("  %-34s %12.6g %12.6g %12.6g %12s  %s\n", targets[i].output.c_str(), targets[i].value,
                        i < initial_outputs.size() ? initial_outputs[i] : 0.0,
                        i < final_outputs.size() ? final_outputs[i] : 0.0,
                        i < residuals.size() ? pct(residuals[i] / std::max(targets[i].weight, 1e-300)).c_str() : "",
                        targets[i].source.c_str());
  os << "  singular values of the scaled Jacobian:";
  for (Eigen::Index k = 0; k < singular_values.size(); ++k) os << " " << format_g(singular_values[k], 4);
  os << "\n";
  return os.str();
}

}  // namespace brace::study
