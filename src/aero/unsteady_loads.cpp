#include "brace/aero/unsteady_loads.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <sstream>

#include "brace/core/dense_lu.hpp"
#include "brace/core/error.hpp"
#include "brace/core/text.hpp"

namespace brace::aero {

namespace {
using cd = std::complex<double>;
using Eigen::Vector3d;
constexpr cd kI{0.0, 1.0};

std::string num(double v) { return format_g(v, 10); }

Vector3d load_point(const geometry::Panel& p) { return 0.5 * (p.vortex_a + p.vortex_b); }

// r x F for a real arm and a complex force (Eigen's cross() conjugates complex results).
Eigen::Vector3cd cross(const Vector3d& r, const Eigen::Vector3cd& f) {
  return {r.y() * f.z() - r.z() * f.y(), r.z() * f.x() - r.x() * f.z(), r.x() * f.y() - r.y() * f.x()};
}

void check_panels(const geometry::Mesh& mesh) {
  if (mesh.panels.empty()) throw ArgumentError("unsteady loads: the mesh has no panels");
  for (int i = 0; i < mesh.n_panel(); ++i) {
    const double a = mesh.panels[i].area;
    if (!(a > 0.0) || !std::isfinite(a))
      throw ArgumentError("unsteady loads: panel " + std::to_string(i) + " has area " + num(a) + " (must be > 0)");
  }
}

// Samples of a rigid rotation `angle` about the axis (point p, direction a) on the panels
// selected by `on` (others stay at rest): u = angle a x (r - p), du/dx = angle a x x_hat.
template <class Select>
MotionSamples rotation_samples(const geometry::Mesh& mesh, const Vector3d& p, const Vector3d& a, double angle,
                               Select on) {
  const int n = mesh.n_panel();
  MotionSamples s{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  const Vector3d dudx = angle * a.cross(Vector3d::UnitX());
  for (int i = 0; i < n; ++i) {
    const geometry::Panel& q = mesh.panels[i];
    if (!on(q)) continue;
    const Vector3d& nrm = q.geometric_normal;
    s.h[i] = nrm.dot(angle * a.cross(q.control_point - p));
    s.h_load[i] = nrm.dot(angle * a.cross(load_point(q) - p));
    s.dhdx[i] = nrm.dot(dudx);
  }
  return s;
}
}  // namespace

Motion Motion::plunge(std::string name, double amplitude) {
  Motion m;
  m.name = std::move(name);
  m.kind = Kind::kPlunge;
  m.amplitude = amplitude;
  return m;
}

Motion Motion::pitch(std::string name, double angle, const Eigen::Vector3d& axis_point,
                     const Eigen::Vector3d& axis_direction) {
  Motion m;
  m.name = std::move(name);
  m.kind = Kind::kPitch;
  m.amplitude = angle;
  m.axis_point = axis_point;
  m.axis_direction = axis_direction;
  return m;
}

Motion Motion::control_rotation(std::string name, std::string control, double angle) {
  Motion m;
  m.name = std::move(name);
  m.kind = Kind::kControl;
  m.control = std::move(control);
  m.amplitude = angle;
  return m;
}

Motion Motion::shape(std::string name, std::function<Eigen::Vector3d(const Eigen::Vector3d&)> u) {
  Motion m;
  m.name = std::move(name);
  m.kind = Kind::kShape;
  m.displacement = std::move(u);
  return m;
}

Motion Motion::panel_values(std::string name, Eigen::VectorXd h, Eigen::VectorXd dhdx) {
  Motion m;
  m.name = std::move(name);
  m.kind = Kind::kPanelValues;
  m.normal_displacement = std::move(h);
  m.slope = std::move(dhdx);
  return m;
}

MotionSamples sample_motion(const Motion& motion, const geometry::Mesh& mesh) {
  check_panels(mesh);
  const int n = mesh.n_panel();
  const std::string who = "motion '" + motion.name + "'";
  if (!std::isfinite(motion.amplitude)) throw ArgumentError(who + ": amplitude must be finite");
  switch (motion.kind) {
    case Motion::Kind::kPlunge: {
      MotionSamples s{Eigen::VectorXd(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd(n)};
      for (int i = 0; i < n; ++i) s.h[i] = s.h_load[i] = motion.amplitude * mesh.panels[i].geometric_normal.z();
      return s;
    }
    case Motion::Kind::kPitch: {
      const double len = motion.axis_direction.norm();
      if (!(len > 0.0) || !std::isfinite(len))
        throw ArgumentError(who + ": the pitch axis direction must be a non-zero vector");
      return rotation_samples(mesh, motion.axis_point, motion.axis_direction / len, motion.amplitude,
                              [](const geometry::Panel&) { return true; });
    }
    case Motion::Kind::kControl: {
      int index = -1;
      for (std::size_t c = 0; c < mesh.controls.size(); ++c)
        if (mesh.controls[c].name == motion.control) index = static_cast<int>(c);
      if (index < 0) throw ArgumentError(who + ": control surface '" + motion.control + "' does not exist in the mesh");
      const geometry::MeshControl& c = mesh.controls[index];
      const Vector3d axis = c.hinge_b - c.hinge_a;
      if (!(axis.norm() > 0.0)) throw ArgumentError(who + ": the hinge line of '" + c.name + "' has zero length");
      return rotation_samples(mesh, c.hinge_a, axis.normalized(), motion.amplitude,
                              [index](const geometry::Panel& p) { return p.control == index; });
    }
    case Motion::Kind::kShape: {
      if (!motion.displacement) throw ArgumentError(who + ": a shape motion needs a displacement function");
      MotionSamples s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
      for (int i = 0; i < n; ++i) {
        const geometry::Panel& q = mesh.panels[i];
        const Vector3d& nrm = q.geometric_normal;
        const double d = 1e-5 * q.chord;
        const Vector3d dx = d * Vector3d::UnitX();
        s.h[i] = nrm.dot(motion.displacement(q.control_point));
        s.h_load[i] = nrm.dot(motion.displacement(load_point(q)));
        s.dhdx[i] =
            nrm.dot(motion.displacement(q.control_point + dx) - motion.displacement(q.control_point - dx)) / (2.0 * d);
        if (!std::isfinite(s.h[i]) || !std::isfinite(s.h_load[i]) || !std::isfinite(s.dhdx[i]))
          throw ArgumentError(who + ": the displacement is not finite at panel " + std::to_string(i));
      }
      return s;
    }
    case Motion::Kind::kPanelValues: {
      if (motion.normal_displacement.size() != n || motion.slope.size() != n)
        throw ArgumentError(who + ": needs one normal displacement and one slope per panel (" + std::to_string(n) +
                            "), got " + std::to_string(motion.normal_displacement.size()) + " and " +
                            std::to_string(motion.slope.size()));
      if (!motion.normal_displacement.allFinite() || !motion.slope.allFinite())
        throw ArgumentError(who + ": per-panel values must be finite");
      MotionSamples s{motion.normal_displacement, motion.slope, Eigen::VectorXd(n)};
      for (int i = 0; i < n; ++i) {
        const geometry::Panel& q = mesh.panels[i];
        s.h_load[i] = s.h[i] - (q.control_point.x() - load_point(q).x()) * s.dhdx[i];
      }
      return s;
    }
  }
  throw ArgumentError(who + ": unknown kind");
}

Eigen::VectorXcd normalwash(const MotionSamples& s, double k, double b) {
  if (!(k >= 0.0) || !std::isfinite(k))
    throw ArgumentError("normalwash: reduced frequency must be finite and >= 0, got " + num(k));
  if (!(b > 0.0) || !std::isfinite(b))
    throw ArgumentError("normalwash: reference semichord must be > 0, got " + num(b));
  return s.dhdx.cast<cd>() + (kI * (k / b)) * s.h.cast<cd>();
}

AicProvider dlm_aic_provider(const geometry::Mesh& mesh, const DlmOptions& options) {
  options.validate();
  auto m = std::make_shared<const geometry::Mesh>(mesh);
  return [m, options](double k) { return doublet_lattice_aic(*m, k, options); };
}

void UnsteadyOptions::validate() const {
  if (!(reference_semichord > 0.0) || !std::isfinite(reference_semichord))
    throw ArgumentError("UnsteadyOptions.reference_semichord must be > 0, got " + num(reference_semichord));
  if (!(reference.area > 0.0 && reference.chord > 0.0 && reference.span > 0.0))
    throw ArgumentError("UnsteadyOptions.reference: area, chord and span must be > 0");
}

Resultant whole_configuration_resultant(geometry::Symmetry symmetry, const Eigen::Matrix3Xd& points,
                                        const Eigen::Matrix3Xcd& forces, const Eigen::Matrix3Xcd& couples,
                                        const Eigen::Vector3d& moment_point) {
  if (points.cols() != forces.cols() || (couples.cols() != 0 && couples.cols() != points.cols()))
    throw ArgumentError("whole_configuration_resultant: points, forces and couples need the same number of columns");
  Resultant r;
  const double sign = symmetry == geometry::Symmetry::kAntisymmetric ? -1.0 : 1.0;
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    const Eigen::Vector3cd F = forces.col(j);
    const Eigen::Vector3cd C = couples.cols() ? Eigen::Vector3cd(couples.col(j)) : Eigen::Vector3cd::Zero();
    const Vector3d arm = points.col(j) - moment_point;
    r.force += F;
    r.moment += cross(arm, F) + C;
    if (symmetry != geometry::Symmetry::kNone) {
      const Eigen::Vector3cd Fm = sign * Eigen::Vector3cd(F.x(), -F.y(), F.z());
      const Eigen::Vector3cd Cm = sign * Eigen::Vector3cd(-C.x(), C.y(), -C.z());
      const Vector3d pm(points(0, j), -points(1, j), points(2, j));
      r.force += Fm;
      r.moment += cross(pm - moment_point, Fm) + Cm;
    }
  }
  return r;
}

UnsteadyLoads loads_from_pressures(const geometry::Mesh& mesh, const std::vector<MotionSamples>& samples,
                                   const std::vector<std::string>& names, const Eigen::MatrixXcd& delta_cp, double k,
                                   const UnsteadyOptions& options) {
  options.validate();
  check_panels(mesh);
  const int n = mesh.n_panel();
  const int m = static_cast<int>(samples.size());
  if (static_cast<int>(names.size()) != m || delta_cp.rows() != n || delta_cp.cols() != m)
    throw ArgumentError(
        "loads_from_pressures: need one name and one pressure column per motion and one row per panel (" +
        std::to_string(n) + " x " + std::to_string(m) + "), got " + std::to_string(delta_cp.rows()) + " x " +
        std::to_string(delta_cp.cols()));
  for (const MotionSamples& s : samples)
    if (s.h_load.size() != n) throw ArgumentError("loads_from_pressures: motion samples of the wrong size");
  UnsteadyLoads out;
  out.reduced_frequency = k;
  Eigen::Matrix3Xd points(3, n);
  Eigen::VectorXd area(n);
  for (int p = 0; p < n; ++p) {
    points.col(p) = load_point(mesh.panels[p]);
    area[p] = mesh.panels[p].area;
  }
  const ReferenceValues& ref = options.reference;
  for (int j = 0; j < m; ++j) {
    MotionLoads L;
    L.name = names[j];
    L.delta_cp = delta_cp.col(j);
    Eigen::Matrix3Xcd forces(3, n);
    for (int p = 0; p < n; ++p) forces.col(p) = (L.delta_cp[p] * area[p]) * mesh.panels[p].geometric_normal.cast<cd>();
    const Resultant r =
        whole_configuration_resultant(mesh.symmetry, points, forces, Eigen::Matrix3Xcd(3, 0), ref.moment_point);
    L.force = r.force;
    L.moment = r.moment;
    L.CL = r.force.z() / ref.area;
    L.Cm = r.moment.y() / (ref.area * ref.chord);
    L.Cl = r.moment.x() / (ref.area * ref.span);
    out.motions.push_back(std::move(L));
  }
  Eigen::MatrixXd H(n, m);
  for (int i = 0; i < m; ++i) H.col(i) = samples[i].h_load.cwiseProduct(area);
  out.gaf = H.cast<cd>().transpose() * delta_cp;
  return out;
}

UnsteadyLoads solve_unsteady(const geometry::Mesh& mesh, const Eigen::MatrixXcd& aic, double k,
                             const std::vector<MotionSamples>& samples, const std::vector<std::string>& names,
                             const UnsteadyOptions& options) {
  options.validate();
  const int n = mesh.n_panel();
  if (aic.rows() != n || aic.cols() != n)
    throw ArgumentError("solve_unsteady: the influence matrix is " + std::to_string(aic.rows()) + " x " +
                        std::to_string(aic.cols()) + ", the mesh has " + std::to_string(n) + " panels");
  if (!(k >= 0.0) || !std::isfinite(k))
    throw ArgumentError("solve_unsteady: reduced frequency must be finite and >= 0, got " + num(k));
  UnsteadyLoads out;
  out.reduced_frequency = k;
  if (!aic.allFinite()) {
    out.status = Status::kNoSolution;
    out.message = "the influence matrix at k = " + num(k) + " has non-finite entries";
    return out;
  }
  Eigen::MatrixXcd W(n, static_cast<Eigen::Index>(samples.size()));
  for (std::size_t j = 0; j < samples.size(); ++j)
    W.col(static_cast<Eigen::Index>(j)) = normalwash(samples[j], k, options.reference_semichord);
  const DenseLu<Eigen::MatrixXcd> f = factorise(aic);
  const double rcond = f.rcond;
  if (!(rcond > 1e-14)) {
    out.status = Status::kSingular;
    out.message = "the influence matrix at k = " + num(k) + " is singular (reciprocal condition estimate " +
                  num(rcond) + "): coincident or overlapping panels?";
    return out;
  }
  const Eigen::MatrixXcd cp = f.lu.solve(W);
  if (!cp.allFinite()) {
    out.status = Status::kNoSolution;
    out.message = "the pressures at k = " + num(k) + " are not finite";
    return out;
  }
  return loads_from_pressures(mesh, samples, names, cp, k, options);
}

namespace {
std::vector<MotionSamples> sample_all(const geometry::Mesh& mesh, const std::vector<Motion>& motions,
                                      std::vector<std::string>& names) {
  if (motions.empty()) throw ArgumentError("compute_gaf_set: no motion given");
  std::set<std::string> seen;
  std::vector<MotionSamples> s;
  for (const Motion& m : motions) {
    if (m.name.empty()) throw ArgumentError("compute_gaf_set: a motion has an empty name");
    if (!seen.insert(m.name).second) throw ArgumentError("compute_gaf_set: motion name '" + m.name + "' is used twice");
    names.push_back(m.name);
    s.push_back(sample_motion(m, mesh));
  }
  return s;
}
}  // namespace

GafSet compute_gaf_set(const geometry::Mesh& mesh, const AicProvider& provider, std::span<const double> ks,
                       const std::vector<Motion>& motions, const UnsteadyOptions& options,
                       const FrequencyObserver& observer) {
  if (!provider) throw ArgumentError("compute_gaf_set: no influence-matrix provider");
  const AicSetProvider one_at_a_time = [&provider](const std::vector<double>& chunk) {
    std::vector<Eigen::MatrixXcd> out;
    for (double k : chunk) out.push_back(provider(k));
    return out;
  };
  return compute_gaf_set(mesh, one_at_a_time, ks, motions, options, 1, observer);
}

GafSet compute_gaf_set(const geometry::Mesh& mesh, const AicSetProvider& provider, std::span<const double> ks,
                       const std::vector<Motion>& motions, const UnsteadyOptions& options,
                       std::size_t matrices_per_call, const FrequencyObserver& observer) {
  options.validate();
  if (!provider) throw ArgumentError("compute_gaf_set: no influence-matrix provider");
  if (ks.empty()) throw ArgumentError("compute_gaf_set: no reduced frequency given");
  if (matrices_per_call == 0) throw ArgumentError("compute_gaf_set: matrices_per_call must be >= 1");
  for (double k : ks)
    if (!(k >= 0.0) || !std::isfinite(k))
      throw ArgumentError("compute_gaf_set: reduced frequency " + num(k) + " must be finite and >= 0");
  GafSet set;
  const std::vector<MotionSamples> samples = sample_all(mesh, motions, set.motion_names);
  for (std::size_t i0 = 0; i0 < ks.size(); i0 += matrices_per_call) {
    const std::size_t i1 = std::min(ks.size(), i0 + matrices_per_call);
    std::vector<Eigen::MatrixXcd> chunk = provider(std::vector<double>(ks.begin() + static_cast<std::ptrdiff_t>(i0),
                                                                       ks.begin() + static_cast<std::ptrdiff_t>(i1)));
    if (chunk.size() != i1 - i0)
      throw ArgumentError("compute_gaf_set: the provider returned " + std::to_string(chunk.size()) +
                          " matrices for " + std::to_string(i1 - i0) + " reduced frequencies");
    for (std::size_t i = i0; i < i1; ++i) {
      Eigen::MatrixXcd D = std::move(chunk[i - i0]);
      UnsteadyLoads L = solve_unsteady(mesh, D, ks[i], samples, set.motion_names, options);
      if (observer) observer(i, ks[i], D, L);
      if (L.status != Status::kSuccess && set.status == Status::kSuccess) {
        set.status = L.status;
        set.message = L.message;
      }
      set.frequencies.push_back(std::move(L));
      D = Eigen::MatrixXcd();  // its memory back before the next
    }
  }
  return set;
}

std::size_t aic_chunk_size(int n_panel, double budget_bytes) {
  const double one = 16.0 * static_cast<double>(n_panel) * static_cast<double>(n_panel);
  return static_cast<std::size_t>(std::max(1.0, std::floor(budget_bytes / std::max(one, 1.0))));
}

std::string GafSet::report() const {
  std::ostringstream s;
  s << "GAF set: " << motion_names.size() << " motions x " << frequencies.size()
    << " reduced frequencies: " << to_string(status);
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

}  // namespace brace::aero
