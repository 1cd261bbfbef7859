#include "brace/aeroelastic/modal_model.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <string>

#include "brace/core/dense_lu.hpp"
#include "brace/core/error.hpp"

namespace brace::aeroelastic {

namespace {
using cd = std::complex<double>;
}

ModalModel modal_model_from_modes(const structure::ModesResult& modes, const SplineTransfer& transfer,
                                  std::vector<int> mode_indices) {
  const int n_avail = static_cast<int>(modes.omega_squared.size());
  if (mode_indices.empty())
    for (int i = 0; i < n_avail; ++i) mode_indices.push_back(i);
  for (int i : mode_indices)
    if (i < 0 || i >= n_avail)
      throw ArgumentError("modal model: mode " + std::to_string(i + 1) + " requested but the analysis has " +
                          std::to_string(n_avail) + " modes");
  if (modes.shapes.rows() != transfer.w_control.cols())
    throw ArgumentError("modal model: the mode shapes have " + std::to_string(modes.shapes.rows()) +
                        " DOFs, the spline transfer " + std::to_string(transfer.w_control.cols()));
  const int n = static_cast<int>(mode_indices.size());
  ModalModel m;
  m.mode_index = mode_indices;
  m.structural_shapes.resize(modes.shapes.rows(), n);
  m.frequency_hz.resize(n);
  m.structure.mass = Eigen::MatrixXd::Identity(n, n);  // mass-normalised shapes
  m.structure.stiffness = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < n; ++c) {
    const int i = mode_indices[c];
    m.structural_shapes.col(c) = modes.shapes.col(i);
    m.structure.stiffness(c, c) = modes.rigid_body.size() > static_cast<std::size_t>(i) && modes.rigid_body[i]
                                      ? 0.0
                                      : modes.omega_squared[i];
    m.frequency_hz[c] = modes.frequency_hz[i];
  }
  m.shapes.h = transfer.w_control * m.structural_shapes;
  m.shapes.dhdx = transfer.slope_control * m.structural_shapes;
  m.shapes.h_load = transfer.w_force * m.structural_shapes;
  return m;
}

ModalModel modal_model_from_points(const PointModes& pm, const geometry::Mesh& mesh) {
  const auto n_point = static_cast<Eigen::Index>(pm.points.size());
  const Eigen::Index n = pm.frequency_hz.size();
  if (pm.dz.rows() != n_point || pm.dz.cols() != n || pm.generalized_mass.size() != n)
    throw ArgumentError("modal model from points: " + std::to_string(n_point) + " points and " + std::to_string(n) +
                        " frequencies need a " + std::to_string(n_point) + " x " + std::to_string(n) +
                        " displacement table and " + std::to_string(n) + " generalized masses");
  if (n == 0) throw ArgumentError("modal model from points: no modes");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(pm.generalized_mass[i] > 0.0) || !std::isfinite(pm.frequency_hz[i]))
      throw ArgumentError("modal model from points: mode " + std::to_string(i + 1) +
                          " needs a generalized mass > 0 and a finite frequency");
  if (!(pm.merge_distance >= 0.0)) throw ArgumentError("modal model from points: merge_distance must be >= 0");
  // merge coincident (x, y): upper and lower skin -> the mean plane
  std::map<std::pair<long long, long long>, std::pair<Eigen::VectorXd, int>> merged;
  std::map<std::pair<long long, long long>, Eigen::Vector2d> where;
  const double cell = pm.merge_distance > 0.0 ? pm.merge_distance : 1e-12;
  for (Eigen::Index p = 0; p < n_point; ++p) {
    const Eigen::Vector3d& x = pm.points[p];
    const std::pair<long long, long long> key{std::llround(x.x() / cell), std::llround(x.y() / cell)};
    auto& [sum, count] = merged[key];
    if (count == 0) sum = Eigen::VectorXd::Zero(n);
    sum += pm.dz.row(p).transpose();
    ++count;
    where.emplace(key, Eigen::Vector2d(x.x(), x.y()));
  }
  std::vector<Eigen::Vector2d> pts;
  Eigen::MatrixXd values(static_cast<Eigen::Index>(merged.size()), n);
  Eigen::Index r = 0;
  for (const auto& [key, v] : merged) {
    pts.push_back(where.at(key));
    values.row(r++) = (v.first / v.second).transpose();
  }
  const PlateSpline ips(pts, pm.dz_smoothing);
  if (ips.status() != Status::kSuccess)
    throw ArgumentError("modal model from points: the plate spline through the " + std::to_string(pts.size()) +
                        " merged points is singular (" + ips.message() + ")");
  const int np = mesh.n_panel();
  ModalModel m;
  m.shapes.h.resize(np, n);
  m.shapes.dhdx.resize(np, n);
  m.shapes.h_load.resize(np, n);
  for (int j = 0; j < np; ++j) {
    const geometry::Panel& p = mesh.panels[j];
    const Eigen::Vector2d cp(p.control_point.x(), p.control_point.y());
    const Eigen::Vector3d f = 0.5 * (p.vortex_a + p.vortex_b);
    m.shapes.h.row(j) = ips.value_weights(cp) * values;
    m.shapes.dhdx.row(j) = ips.slope_weights(cp, Eigen::Vector2d::UnitX()) * values;
    m.shapes.h_load.row(j) = ips.value_weights(Eigen::Vector2d(f.x(), f.y())) * values;
  }
  m.structure.mass = pm.generalized_mass.asDiagonal();
  m.structure.stiffness = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    m.structure.stiffness(i, i) = pm.generalized_mass[i] * std::pow(2.0 * std::numbers::pi * pm.frequency_hz[i], 2);
  m.frequency_hz = pm.frequency_hz;
  for (Eigen::Index i = 0; i < n; ++i) m.mode_index.push_back(static_cast<int>(i));
  return m;
}

namespace {
// Q = (A h_load)^T D^{-1} W for each matrix D and normalwash W(i).
template <class Normalwash>
std::vector<Eigen::MatrixXcd> gaf_each(const ModalShapes& s, const geometry::Mesh& mesh,
                                       const std::vector<Eigen::MatrixXcd>& aic, std::size_t n_frequency,
                                       Normalwash normalwash, const std::function<std::string(std::size_t)>& label) {
  const int np = mesh.n_panel();
  if (s.h.rows() != np || s.dhdx.rows() != np || s.h_load.rows() != np || s.dhdx.cols() != s.h.cols() ||
      s.h_load.cols() != s.h.cols())
    throw ArgumentError("generalized forces: the shapes have " + std::to_string(s.h.rows()) + " rows, the mesh " +
                        std::to_string(np) + " panels");
  if (aic.size() != n_frequency)
    throw ArgumentError("generalized forces: " + std::to_string(aic.size()) + " influence matrices for " +
                        std::to_string(n_frequency) + " reduced frequencies");
  Eigen::VectorXd area(np);
  for (int j = 0; j < np; ++j) area[j] = mesh.panels[j].area;
  const Eigen::MatrixXcd hl = (area.asDiagonal() * s.h_load).transpose().cast<cd>();
  std::vector<Eigen::MatrixXcd> out;
  for (std::size_t m = 0; m < n_frequency; ++m) {
    if (aic[m].rows() != np || aic[m].cols() != np)
      throw ArgumentError("generalized forces: influence matrix " + std::to_string(m) + " is not " +
                          std::to_string(np) + " x " + std::to_string(np));
    const DenseLu<Eigen::MatrixXcd> f = factorise(aic[m]);
    const double rc = f.rcond;
    if (!(rc > 1e-14))
      throw ArgumentError("generalized forces: D(" + label(m) + ") is singular (reciprocal condition " +
                          std::to_string(rc) + ")");
    out.push_back(hl * f.lu.solve(normalwash(m)));
  }
  return out;
}
}  // namespace

GafTable generalized_aerodynamic_forces(const ModalShapes& s, const geometry::Mesh& mesh,
                                        const std::vector<Eigen::MatrixXcd>& aic, const std::vector<double>& ks,
                                        double mach, double b) {
  GafTable t;
  t.mach = mach;
  t.reference_semichord = b;
  t.k = ks;
  t.q = gaf_each(
      s, mesh, aic, ks.size(),
      [&](std::size_t m) -> Eigen::MatrixXcd { return s.dhdx.cast<cd>() + cd(0.0, ks[m] / b) * s.h.cast<cd>(); },
      [&](std::size_t m) { return "k = " + std::to_string(ks[m]); });
  t.validate();
  return t;
}

std::vector<Eigen::MatrixXcd> generalized_aerodynamic_forces_laplace(const ModalShapes& s, const geometry::Mesh& mesh,
                                                                     const std::vector<Eigen::MatrixXcd>& aic,
                                                                     const std::vector<cd>& ps, double b) {
  if (!(b > 0.0)) throw ArgumentError("generalized forces: the reference semichord must be > 0");
  return gaf_each(
      s, mesh, aic, ps.size(),
      [&](std::size_t m) -> Eigen::MatrixXcd { return s.dhdx.cast<cd>() + (ps[m] / b) * s.h.cast<cd>(); },
      [&](std::size_t m) { return "p = " + std::to_string(ps[m].real()) + " + " + std::to_string(ps[m].imag()) + "i"; });
}

}  // namespace brace::aeroelastic
