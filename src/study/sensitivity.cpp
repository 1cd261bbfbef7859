// Sensitivities: checked central differences and analytic eigenvalue derivatives (see sensitivity.hpp).
#include "brace/study/sensitivity.hpp"

#include <cmath>
#include <numbers>

#include "brace/core/error.hpp"
#include "brace/structure/beam_element.hpp"

namespace brace::study {

void FiniteDifferenceOptions::validate() const {
  if (!(relative_step_coarse > relative_step_fine && relative_step_fine > 0.0))
    throw ArgumentError("finite differences: need relative_step_coarse > relative_step_fine > 0");
  if (!(minimum_step > 0.0)) throw ArgumentError("finite differences: minimum_step must be > 0");
  if (!(tolerance > 0.0)) throw ArgumentError("finite differences: tolerance must be > 0");
}

namespace {
double step(double x, double relative, const FiniteDifferenceOptions& o) {
  return std::max(o.minimum_step * relative / o.relative_step_fine, relative * std::abs(x));
}
}  // namespace

std::vector<std::vector<double>> stencil(const std::vector<double>& x, const FiniteDifferenceOptions& o) {
  o.validate();
  std::vector<std::vector<double>> pts{x};
  for (std::size_t j = 0; j < x.size(); ++j)
    for (double rel : {o.relative_step_coarse, o.relative_step_fine})
      for (double sign : {1.0, -1.0}) {
        std::vector<double> p = x;
        p[j] = x[j] + sign * step(x[j], rel, o);
        pts.push_back(p);
      }
  return pts;
}

std::vector<Derivative> derivatives_from_stencil(const std::vector<double>& x,
                                                 const std::vector<std::vector<std::optional<double>>>& v,
                                                 const std::vector<std::string>& parameters,
                                                 const std::vector<std::string>& outputs,
                                                 const FiniteDifferenceOptions& o) {
  o.validate();
  if (parameters.size() != x.size()) throw ArgumentError("finite differences: one name per parameter needed");
  if (v.size() != 1 + 4 * x.size()) throw ArgumentError("finite differences: stencil values of the wrong size");
  for (const auto& row : v)
    if (row.size() != outputs.size()) throw ArgumentError("finite differences: one value per output needed");
  std::vector<Derivative> r;
  for (std::size_t k = 0; k < outputs.size(); ++k)
    for (std::size_t j = 0; j < x.size(); ++j) {
      Derivative d;
      d.output = outputs[k];
      d.parameter = parameters[j];
      d.step_coarse = step(x[j], o.relative_step_coarse, o);
      d.step_fine = step(x[j], o.relative_step_fine, o);
      const auto& f0 = v[0][k];
      const auto& cp = v[1 + 4 * j][k];
      const auto& cm = v[2 + 4 * j][k];
      const auto& fp = v[3 + 4 * j][k];
      const auto& fm = v[4 + 4 * j][k];
      if (f0) d.base_value = *f0;
      if (!(cp && cm && fp && fm)) {
        d.status = Status::kNoSolution;
        d.message = "output missing at a stencil point";
        r.push_back(d);
        continue;
      }
      d.coarse = (*cp - *cm) / (2.0 * d.step_coarse);
      d.fine = (*fp - *fm) / (2.0 * d.step_fine);
      d.value = d.fine;
      const double diff = std::abs(d.coarse - d.fine);
      const double scale = std::max(std::abs(d.fine), o.floor);
      if (diff > o.tolerance * scale) {
        d.status = Status::kNotConverged;
        d.message = "step study: D(h1) = " + std::to_string(d.coarse) + ", D(h2) = " + std::to_string(d.fine) +
                    " differ by " + std::to_string(100.0 * diff / scale) + " % (> " +
                    std::to_string(100.0 * o.tolerance) + " %): not smooth at this step";
      }
      r.push_back(d);
    }
  return r;
}

std::vector<Derivative> central_differences(const Function& f, const std::vector<double>& x,
                                            const std::vector<std::string>& parameters,
                                            const std::vector<std::string>& outputs, const FiniteDifferenceOptions& o) {
  const auto pts = stencil(x, o);
  std::vector<std::vector<std::optional<double>>> v;
  for (const auto& p : pts) {
    v.push_back(f(p));
    if (v.back().size() != outputs.size())
      throw ArgumentError("finite differences: f returned " + std::to_string(v.back().size()) + " values for " +
                          std::to_string(outputs.size()) + " outputs");
  }
  return derivatives_from_stencil(x, v, parameters, outputs, o);
}

std::vector<Derivative> study_sensitivities(const Study& study, std::optional<std::vector<double>> x,
                                            const FiniteDifferenceOptions& fd, const RunnerOptions& runner) {
  std::vector<double> x0;
  if (x) {
    x0 = *x;
  } else {
    for (const auto& n : study.sample.names) {
      const auto v = study.the_model().base_value(n);
      if (!v)
        throw ArgumentError("sensitivities: parameter '" + n +
                            "' has no base value (derived by the model): give the point");
      x0.push_back(*v);
    }
  }
  for (const auto& n : study.sample.names)
    if (find_parameter(study.the_model().parameters(), n).kind != ParameterKind::kReal)
      throw ArgumentError("sensitivities: parameter '" + n + "' is not continuous");
  Study s = study;
  s.sample = list_sample(study.sample.names, stencil(x0, fd));
  s.response_surfaces.clear();
  RunnerOptions ro = runner;
  ro.completed.clear();
  ro.max_new_points.reset();
  const StudyResult r = run_study(s, ro);
  std::vector<std::vector<std::optional<double>>> v;
  for (const auto& p : r.points) v.push_back(p.outputs);
  return derivatives_from_stencil(x0, v, s.sample.names, r.output_names, fd);
}

std::string_view to_string(ElementProperty p) noexcept {
  switch (p) {
    case ElementProperty::kAxial:
      return "EA";
    case ElementProperty::kTorsion:
      return "GJ";
    case ElementProperty::kBendingYY:
      return "EI_yy";
    case ElementProperty::kBendingZZ:
      return "EI_zz";
    case ElementProperty::kStiffness:
      return "stiffness";
    case ElementProperty::kMass:
      return "mass";
  }
  return "?";
}

structure::BeamProperties scaled_properties(const structure::BeamProperties& p, ElementProperty property, double s) {
  structure::BeamProperties q = p;
  switch (property) {
    case ElementProperty::kAxial:
      q.EA = s * p.EA;
      break;
    case ElementProperty::kTorsion:
      q.GJ = s * p.GJ;
      break;
    case ElementProperty::kBendingYY:
      q.EI_yy = s * p.EI_yy;
      break;
    case ElementProperty::kBendingZZ:
      q.EI_zz = s * p.EI_zz;
      break;
    case ElementProperty::kStiffness:
      q.EA = s * p.EA;
      q.GJ = s * p.GJ;
      q.EI_yy = s * p.EI_yy;
      q.EI_zz = s * p.EI_zz;
      q.EI_yz = s * p.EI_yz;
      break;
    case ElementProperty::kMass:
      q.mass = s * p.mass;
      q.mass_inertia_cg = s * p.mass_inertia_cg;
      q.rotary_yy = s * p.rotary_yy;
      q.rotary_zz = s * p.rotary_zz;
      break;
  }
  return q;
}

std::vector<EigenvalueDerivative> eigenvalue_derivatives(const structure::AssembledModel& model,
                                                         const structure::ModesResult& modes, std::size_t beam,
                                                         ElementProperty property) {
  if (beam >= model.elements().size())
    throw ArgumentError("eigenvalue_derivatives: beam index " + std::to_string(beam) + " out of range (" +
                        std::to_string(model.elements().size()) + " beams)");
  if (modes.shapes.rows() != model.n_full())
    throw ArgumentError("eigenvalue_derivatives: mode shapes must be over the full DOFs (" +
                        std::to_string(model.n_full()) + " rows), got " + std::to_string(modes.shapes.rows()));
  const structure::ElementData& d = model.elements()[beam];
  const structure::BeamElement& b = model.model().beams[beam];
  const bool stiff = property != ElementProperty::kMass;
  constexpr double h = 1e-3;
  auto local = [&](double s) -> structure::Matrix12 {
    const structure::BeamProperties q = scaled_properties(b.properties, property, s);
    if (!stiff) return structure::consistent_mass(d.length, q);
    return b.formulation == structure::BeamFormulation::kExact ? structure::exact_stiffness(d.length, q)
                                                               : structure::hermite_stiffness(d.length, q);
  };
  const structure::Matrix12 dlocal = (local(1.0 + h) - local(1.0 - h)) / (2.0 * h);
  const structure::Matrix12 dglobal = d.to_local.transpose() * dlocal * d.to_local;
  std::vector<EigenvalueDerivative> r;
  const auto n = modes.omega_squared.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    EigenvalueDerivative e;
    e.mode = static_cast<int>(i);
    e.omega_squared = modes.omega_squared[i];
    Eigen::Matrix<double, 12, 1> phi;
    phi.head<6>() = modes.shapes.col(i).segment<6>(6 * d.node_a);
    phi.tail<6>() = modes.shapes.col(i).segment<6>(6 * d.node_b);
    const double q = phi.dot(dglobal * phi);
    e.d_omega_squared = stiff ? q : -e.omega_squared * q;
    const double f = std::sqrt(std::abs(e.omega_squared)) / (2.0 * std::numbers::pi);
    e.d_frequency_hz = f > 0.0 ? e.d_omega_squared / (8.0 * std::numbers::pi * std::numbers::pi * f) : 0.0;
    for (Eigen::Index k : {i - 1, i + 1})
      if (k >= 0 && k < n &&
          std::abs(modes.omega_squared[k] - e.omega_squared) <= 1e-8 * std::max(1.0, std::abs(e.omega_squared)))
        e.status = Status::kPartial;
    r.push_back(e);
  }
  return r;
}

}  // namespace brace::study
