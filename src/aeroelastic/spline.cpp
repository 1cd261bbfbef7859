#include "brace/aeroelastic/spline.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "brace/core/error.hpp"

namespace brace::aeroelastic {

using Eigen::MatrixXd;
using Eigen::RowVectorXd;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Relative size of the smallest pivot of the reduced kernel matrix below which a spline
// system counts as singular (coincident points).
constexpr double kPivotThreshold = 1e-12;

// Solves the saddle-point system of a conditionally positive definite kernel,
//   [K P; P^T 0] [c; a] = [Y; 0],
// by the null space of P^T: c = Q2 g with (Q2^T K Q2) g = Q2^T Y (positive definite when the
// points are unisolvent and distinct), then P a = Y - K c. Returns false (singular) if P has
// deficient rank (e.g. collinear points of a plate spline) or the reduced matrix is not
// positive definite to the threshold (coincident points). X = [c; a].
bool solve_saddle(const MatrixXd& k, const MatrixXd& p, const MatrixXd& y, MatrixXd& x) {
  const Eigen::Index n = k.rows(), np = p.cols();
  Eigen::ColPivHouseholderQR<MatrixXd> qr(p);
  qr.setThreshold(1e-10);
  if (qr.rank() < np) return false;
  const MatrixXd q = qr.householderQ() * MatrixXd::Identity(n, n);
  const MatrixXd q2 = q.rightCols(n - np);
  MatrixXd c = MatrixXd::Zero(n, y.cols());
  if (n > np) {
    const MatrixXd s = q2.transpose() * k * q2;
    Eigen::LDLT<MatrixXd> ldlt(s);
    if (ldlt.info() != Eigen::Success) return false;
    const Eigen::VectorXd d = ldlt.vectorD();
    if (!(d.minCoeff() > kPivotThreshold * d.cwiseAbs().maxCoeff())) return false;
    c = q2 * ldlt.solve(q2.transpose() * y);
  }
  x.resize(n + np, y.cols());
  x.topRows(n) = c;
  x.bottomRows(np) = qr.solve(y - k * c);
  return x.allFinite();
}

// Infinite-plate kernel r^2 ln r^2 as a function of q = r^2 (-> 0 as q -> 0).
double plate_kernel(double q) { return q > 0.0 ? q * std::log(q) : 0.0; }

// Infinite-beam kernel |r|^3 / 12 (EI = 1) and its derivatives.
double beam_kernel(double r) { return std::abs(r) * r * r / 12.0; }
double beam_kernel_d1(double r) { return r * std::abs(r) / 4.0; }
double beam_kernel_d2(double r) { return std::abs(r) / 2.0; }
double sign(double r) { return r > 0.0 ? 1.0 : (r < 0.0 ? -1.0 : 0.0); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// PlateSpline

PlateSpline::PlateSpline(std::vector<Vector2d> points, double dz) : points_(std::move(points)) {
  const int n = n_point();
  if (n < 3) throw ArgumentError("PlateSpline: " + std::to_string(n) + " points given, at least 3 are needed");
  if (!std::isfinite(dz) || dz < 0.0)
    throw ArgumentError("PlateSpline: dz = " + format(dz) + " must be finite and >= 0");
  for (int i = 0; i < n; ++i)
    if (!points_[i].allFinite()) throw ArgumentError("PlateSpline: point " + std::to_string(i) + " is not finite");
  for (const Vector2d& p : points_) centre_ += p;
  centre_ /= n;
  scale_ = 0.0;
  for (const Vector2d& p : points_) scale_ = std::max(scale_, (p - centre_).norm());
  if (!(scale_ > 0.0)) scale_ = 1.0;
  for (Vector2d& p : points_) p = (p - centre_) / scale_;
  const double dz_hat = dz / (scale_ * scale_);

  // [A + dz I, R; R^T, 0] [F; a] = [w; 0], R = [1 x y]
  MatrixXd a(n, n), r(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) a(i, k) = plate_kernel((points_[i] - points_[k]).squaredNorm());
    a(i, i) += dz_hat;
    r.row(i) << 1.0, points_[i].x(), points_[i].y();
  }
  if (!solve_saddle(a, r, MatrixXd::Identity(n, n), coefficients_)) {
    status_ = Status::kSingular;
    message_ = "infinite-plate spline over " + std::to_string(n) +
               " points is singular (coincident points, or all points on one line)";
    coefficients_ = MatrixXd::Zero(n + 3, n);
  }
}

RowVectorXd PlateSpline::value_weights(const Vector2d& p) const {
  const int n = n_point();
  const Vector2d q = (p - centre_) / scale_;
  RowVectorXd r = coefficients_.row(n) + q.x() * coefficients_.row(n + 1) + q.y() * coefficients_.row(n + 2);
  for (int i = 0; i < n; ++i) r += plate_kernel((q - points_[i]).squaredNorm()) * coefficients_.row(i);
  return r;
}

RowVectorXd PlateSpline::slope_weights(const Vector2d& p, const Vector2d& d) const {
  const int n = n_point();
  const Vector2d q = (p - centre_) / scale_;
  RowVectorXd r = d.x() * coefficients_.row(n + 1) + d.y() * coefficients_.row(n + 2);
  for (int i = 0; i < n; ++i) {
    const Vector2d dq = q - points_[i];
    const double r2 = dq.squaredNorm();
    if (r2 > 0.0) r += 2.0 * dq.dot(d) * (std::log(r2) + 1.0) * coefficients_.row(i);  // grad of r^2 ln r^2
  }
  return r / scale_;
}

// ---------------------------------------------------------------------------------------------
// LineSpline

LineSpline::LineSpline(std::vector<double> s, Options options) : s_(std::move(s)), options_(options) {
  const int n = n_station();
  if (n < 1) throw ArgumentError("LineSpline: no station given");
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(s_[i])) throw ArgumentError("LineSpline: station " + std::to_string(i) + " is not finite");
  if (!std::isfinite(options.dz) || options.dz < 0.0)
    throw ArgumentError("LineSpline: dz = " + format(options.dz) + " must be finite and >= 0");
  if (!std::isfinite(options.dthx) || !std::isfinite(options.dthy))
    throw ArgumentError("LineSpline: dthx and dthy must be finite (negative = not attached)");
  if (!std::isfinite(options.dtor) || !(options.dtor > 0.0))
    throw ArgumentError("LineSpline: dtor = " + format(options.dtor) + " must be finite and > 0");

  for (double v : s_) centre_ += v;
  centre_ /= n;
  scale_ = 0.0;
  for (double v : s_) scale_ = std::max(scale_, std::abs(v - centre_));
  if (!(scale_ > 0.0)) scale_ = 1.0;
  for (double& v : s_) v = (v - centre_) / scale_;

  for (int i = 0; i < n; ++i) {
    if (slopes_attached()) slope_index_.push_back(i);
    if (twist_attached()) twist_index_.push_back(i);
  }
  const int m = static_cast<int>(slope_index_.size()), t = static_cast<int>(twist_index_.size());
  const double dz_hat = options.dz / (scale_ * scale_ * scale_);
  const double dthx_hat = options.dthx / scale_, dthy_hat = options.dthy / scale_;

  // Bending: unknowns [P (n); M (m)] and [a0; a1], rows [w_i; L theta_j].
  const int nb = n + m;
  MatrixXd b = MatrixXd::Zero(nb, nb), pb = MatrixXd::Zero(nb, 2), rb = MatrixXd::Zero(nb, 3 * n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) b(i, k) = beam_kernel(s_[i] - s_[k]);
    b(i, i) += dz_hat;
    for (int jj = 0; jj < m; ++jj) {
      const int j = slope_index_[jj];
      b(i, n + jj) = -beam_kernel_d1(s_[i] - s_[j]);
      b(n + jj, i) = beam_kernel_d1(s_[j] - s_[i]);
    }
    pb.row(i) << 1.0, s_[i];
    rb(i, 3 * i) = 1.0;
  }
  for (int jj = 0; jj < m; ++jj) {
    const int j = slope_index_[jj];
    for (int ll = 0; ll < m; ++ll) b(n + jj, n + ll) = -beam_kernel_d2(s_[j] - s_[slope_index_[ll]]);
    b(n + jj, n + jj) += dthx_hat;
    pb.row(n + jj) << 0.0, 1.0;
    rb(n + jj, 3 * j + 1) = scale_;  // slope data in scaled coordinates: dw/ds_hat = L dw/ds
  }
  if (!solve_saddle(b, pb, rb, bending_)) {
    status_ = Status::kSingular;
    message_ = "beam spline bending over " + std::to_string(n) + " stations is singular (" +
               (m == 0 ? "fewer than 2 distinct stations without attached slopes" : "coincident stations") + ")";
    bending_ = MatrixXd::Zero(nb + 2, 3 * n);
  }

  // Torsion: unknowns [T (t); b0].
  if (t > 0) {
    MatrixXd a = MatrixXd::Zero(t, t), pt = MatrixXd::Ones(t, 1), rt = MatrixXd::Zero(t, 3 * n);
    for (int kk = 0; kk < t; ++kk) {
      for (int ll = 0; ll < t; ++ll)
        a(kk, ll) = -options.dtor * std::abs(s_[twist_index_[kk]] - s_[twist_index_[ll]]) / 2.0;
      a(kk, kk) += dthy_hat;
      rt(kk, 3 * twist_index_[kk] + 2) = 1.0;
    }
    if (!solve_saddle(a, pt, rt, torsion_)) {
      status_ = Status::kSingular;
      message_ += std::string(message_.empty() ? "" : "; ") + "beam spline torsion over " + std::to_string(t) +
                  " stations is singular (coincident stations)";
      torsion_ = MatrixXd::Zero(t + 1, 3 * n);
    }
  }
}

RowVectorXd LineSpline::bending_weights(double s) const {
  const int n = n_station(), m = static_cast<int>(slope_index_.size());
  const double q = (s - centre_) / scale_;
  RowVectorXd r = bending_.row(n + m) + q * bending_.row(n + m + 1);
  for (int k = 0; k < n; ++k) r += beam_kernel(q - s_[k]) * bending_.row(k);
  for (int jj = 0; jj < m; ++jj) r -= beam_kernel_d1(q - s_[slope_index_[jj]]) * bending_.row(n + jj);
  return r;
}

RowVectorXd LineSpline::bending_slope_weights(double s) const {
  const int n = n_station(), m = static_cast<int>(slope_index_.size());
  const double q = (s - centre_) / scale_;
  RowVectorXd r = bending_.row(n + m + 1);
  for (int k = 0; k < n; ++k) r += beam_kernel_d1(q - s_[k]) * bending_.row(k);
  for (int jj = 0; jj < m; ++jj) r -= beam_kernel_d2(q - s_[slope_index_[jj]]) * bending_.row(n + jj);
  return r / scale_;
}

RowVectorXd LineSpline::twist_weights(double s) const {
  const int t = static_cast<int>(twist_index_.size());
  if (t == 0) return RowVectorXd::Zero(3 * n_station());
  const double q = (s - centre_) / scale_;
  RowVectorXd r = torsion_.row(t);
  for (int kk = 0; kk < t; ++kk) r -= options_.dtor * std::abs(q - s_[twist_index_[kk]]) / 2.0 * torsion_.row(kk);
  return r;
}

RowVectorXd LineSpline::twist_rate_weights(double s) const {
  const int t = static_cast<int>(twist_index_.size());
  RowVectorXd r = RowVectorXd::Zero(3 * n_station());
  if (t == 0) return r;
  const double q = (s - centre_) / scale_;
  for (int kk = 0; kk < t; ++kk) r -= options_.dtor * sign(q - s_[twist_index_[kk]]) / 2.0 * torsion_.row(kk);
  return r / scale_;
}

// ---------------------------------------------------------------------------------------------
// Transfer

void SplineOptions::validate() const {
  if (!std::isfinite(plane_tolerance) || plane_tolerance < 0.0 || plane_tolerance >= std::numbers::pi / 2)
    throw ArgumentError("SplineOptions: plane_tolerance = " + format(plane_tolerance) + " rad must be in [0, pi/2)");
}

namespace {

std::string box_name(const geometry::Mesh& mesh, int i) {
  std::string s = "box " + std::to_string(i);
  if (i < 0 || i >= mesh.n_panel()) return s;
  const geometry::Panel& p = mesh.panels[i];
  const std::string surface = p.surface >= 0 && p.surface < static_cast<int>(mesh.surface_names.size())
                                  ? "'" + mesh.surface_names[p.surface] + "'"
                                  : std::to_string(p.surface);
  return s + " (surface " + surface + ", strip " + std::to_string(p.strip) + ", chordwise " +
         std::to_string(p.chordwise) + ")";
}

struct PlaneFrame {
  Vector3d origin, normal, x, y;  // x: flow direction in the plane; y = normal x x
};

// The plane of a spline's boxes; checks every box lies in it within the tolerance.
PlaneFrame spline_plane(const geometry::Mesh& mesh, const std::vector<int>& panels, const std::string& spline,
                        double tolerance) {
  PlaneFrame f;
  Vector3d sum = Vector3d::Zero(), origin = Vector3d::Zero();
  for (int i : panels) {
    sum += mesh.panels[i].geometric_normal;
    const auto& c = mesh.panels[i].corners;
    origin += 0.25 * (c[0] + c[1] + c[2] + c[3]);
  }
  if (!(sum.norm() > 1e-12 * static_cast<double>(panels.size())))
    throw ArgumentError("spline '" + spline + "': the normals of its boxes cancel (boxes facing opposite ways)");
  f.normal = sum.normalized();
  f.origin = origin / static_cast<double>(panels.size());
  const double cos_tol = std::cos(tolerance);
  for (int i : panels) {
    const double c = mesh.panels[i].geometric_normal.dot(f.normal);
    if (c < cos_tol) {
      throw ArgumentError("spline '" + spline + "': " + box_name(mesh, i) + " is tilted " +
                          format(std::acos(std::clamp(c, -1.0, 1.0))) + " rad from the spline plane (tolerance " +
                          format(tolerance) + " rad): split the spline by plane");
    }
  }
  const Vector3d ex = Vector3d::UnitX() - Vector3d::UnitX().dot(f.normal) * f.normal;
  if (!(ex.norm() > 1e-6))
    throw ArgumentError("spline '" + spline + "': its plane is normal to the flow (x axis); no slope dw/dx exists");
  f.x = ex.normalized();
  f.y = f.normal.cross(f.x);
  return f;
}

std::vector<int> node_indices(const structure::Model& model, const std::vector<structure::NodeId>& ids,
                              const std::string& spline) {
  std::vector<int> idx;
  std::set<int> seen;
  for (const structure::NodeId& id : ids) {
    const int k = model.node_index(id, "spline '" + spline + "'");
    if (!seen.insert(id.value).second)
      throw ArgumentError("spline '" + spline + "': node " + std::to_string(id.value) + " is listed twice");
    idx.push_back(k);
  }
  return idx;
}

// The three points of a box at which the transfer is evaluated: control, centre, force.
std::array<Vector3d, 3> box_points(const geometry::Panel& p) {
  return {p.control_point, 0.25 * (p.corners[0] + p.corners[1] + p.corners[2] + p.corners[3]),
          0.5 * (p.vortex_a + p.vortex_b)};
}

void fail_singular(SplineTransfer& t, const std::string& spline, const std::string& why) {
  t.status = Status::kSingular;
  t.message += std::string(t.message.empty() ? "" : "; ") + "spline '" + spline + "': " + why;
}

}  // namespace

SplineTransfer build_spline_transfer(const geometry::Mesh& mesh, const structure::Model& model,
                                     const std::vector<SurfaceSpline>& surface_splines,
                                     const std::vector<BeamSpline>& beam_splines, const SplineOptions& options) {
  options.validate();
  const int n_panel = mesh.n_panel(), n_node = static_cast<int>(model.nodes.size());
  if (n_panel == 0) throw ArgumentError("build_spline_transfer: the mesh has no box");

  SplineTransfer t;
  t.n_node = n_node;
  t.n_panel = n_panel;
  for (const auto& s : surface_splines) t.spline_names.push_back(s.name);
  for (const auto& s : beam_splines) t.spline_names.push_back(s.name);

  // Coverage: every box in exactly one spline.
  t.spline_of_panel.assign(n_panel, -1);
  auto cover = [&](const std::vector<int>& panels, int spline) {
    const std::string& name = t.spline_names[spline];
    if (panels.empty()) throw ArgumentError("spline '" + name + "' lists no box");
    for (int i : panels) {
      if (i < 0 || i >= n_panel)
        throw ArgumentError("spline '" + name + "': box index " + std::to_string(i) + " is outside the mesh (" +
                            std::to_string(n_panel) + " boxes)");
      const int other = t.spline_of_panel[i];
      if (other == spline) throw ArgumentError("spline '" + name + "' lists " + box_name(mesh, i) + " twice");
      if (other >= 0)
        throw ArgumentError(box_name(mesh, i) + " is covered by two splines: '" + t.spline_names[other] + "' and '" +
                            name + "'");
      t.spline_of_panel[i] = spline;
    }
  };
  const int n_surface = static_cast<int>(surface_splines.size());
  for (int k = 0; k < n_surface; ++k) cover(surface_splines[k].panels, k);
  for (std::size_t k = 0; k < beam_splines.size(); ++k) cover(beam_splines[k].panels, n_surface + static_cast<int>(k));
  {
    std::string missing;
    int n_missing = 0;
    for (int i = 0; i < n_panel; ++i)
      if (t.spline_of_panel[i] < 0) {
        if (n_missing < 5) missing += (n_missing ? ", " : "") + box_name(mesh, i);
        ++n_missing;
      }
    if (n_missing > 0)
      throw ArgumentError(missing + (n_missing > 5 ? " and " + std::to_string(n_missing - 5) + " more" : "") +
                          (n_missing == 1 ? " is" : " are") + " covered by no spline");
  }

  t.w_control = MatrixXd::Zero(n_panel, 6 * n_node);
  t.slope_control = MatrixXd::Zero(n_panel, 6 * n_node);
  t.w_centre = MatrixXd::Zero(n_panel, 6 * n_node);
  t.slope_centre = MatrixXd::Zero(n_panel, 6 * n_node);
  t.w_force = MatrixXd::Zero(n_panel, 6 * n_node);
  t.normal = Eigen::Matrix3Xd::Zero(3, n_panel);
  MatrixXd* w_rows[3] = {&t.w_control, &t.w_centre, &t.w_force};
  MatrixXd* slope_rows[3] = {&t.slope_control, &t.slope_centre, nullptr};

  // Surface splines: data = normal translation of each node.
  for (const SurfaceSpline& sp : surface_splines) {
    if (sp.nodes.size() < 3)
      throw ArgumentError("surface spline '" + sp.name + "': " + std::to_string(sp.nodes.size()) +
                          " nodes, at least 3 are needed");
    if (!std::isfinite(sp.dz) || sp.dz < 0.0)
      throw ArgumentError("surface spline '" + sp.name + "': dz = " + format(sp.dz) + " must be finite and >= 0");
    const PlaneFrame f = spline_plane(mesh, sp.panels, sp.name, options.plane_tolerance);
    const std::vector<int> nodes = node_indices(model, sp.nodes, sp.name);
    std::vector<Vector2d> xy;
    for (int k : nodes) {
      const Vector3d d = model.nodes[k].position - f.origin;
      xy.emplace_back(d.dot(f.x), d.dot(f.y));
    }
    const PlateSpline plate(xy, sp.dz);
    for (int i : sp.panels) t.normal.col(i) = f.normal;
    if (plate.status() != Status::kSuccess) {
      fail_singular(t, sp.name, plate.message());
      continue;
    }
    for (int i : sp.panels) {
      const auto pts = box_points(mesh.panels[i]);
      for (int q = 0; q < 3; ++q) {
        const Vector3d d = pts[q] - f.origin;
        const Vector2d p(d.dot(f.x), d.dot(f.y));
        const RowVectorXd wv = plate.value_weights(p);
        const RowVectorXd sv = slope_rows[q] ? plate.slope_weights(p, Vector2d::UnitX()) : RowVectorXd();
        for (std::size_t a = 0; a < nodes.size(); ++a) {
          const Eigen::RowVector3d tn = (model.nodes[nodes[a]].frame.transpose() * f.normal).transpose();
          w_rows[q]->block<1, 3>(i, 6 * nodes[a]) += wv(a) * tn;
          if (slope_rows[q]) slope_rows[q]->block<1, 3>(i, 6 * nodes[a]) += sv(a) * tn;
        }
      }
    }
  }

  // Beam splines: data per station = [w at the axis, bending slope, twist].
  for (const BeamSpline& sp : beam_splines) {
    if (sp.nodes.size() < 2)
      throw ArgumentError("beam spline '" + sp.name + "': " + std::to_string(sp.nodes.size()) +
                          " nodes, at least 2 are needed (stations along its axis)");
    if (!std::isfinite(sp.dz) || sp.dz < 0.0)
      throw ArgumentError("beam spline '" + sp.name + "': dz = " + format(sp.dz) + " must be finite and >= 0");
    if (!std::isfinite(sp.dtor) || !(sp.dtor > 0.0))
      throw ArgumentError("beam spline '" + sp.name + "': dtor = " + format(sp.dtor) + " must be finite and > 0");
    if (!std::isfinite(sp.dthx) || !std::isfinite(sp.dthy))
      throw ArgumentError("beam spline '" + sp.name + "': dthx and dthy must be finite (negative = not attached)");
    if (!sp.axis_point.allFinite() || !sp.axis_direction.allFinite())
      throw ArgumentError("beam spline '" + sp.name + "': the axis point and direction must be finite");
    const PlaneFrame f = spline_plane(mesh, sp.panels, sp.name, options.plane_tolerance);
    const Vector3d dir = sp.axis_direction - sp.axis_direction.dot(f.normal) * f.normal;
    if (!(dir.norm() > 1e-6 * sp.axis_direction.norm()) || !(sp.axis_direction.norm() > 0.0))
      throw ArgumentError("beam spline '" + sp.name + "': the axis direction is zero or normal to the spline plane");
    const Vector3d es = dir.normalized(), ec = es.cross(f.normal);
    const std::vector<int> nodes = node_indices(model, sp.nodes, sp.name);
    std::vector<double> s, xi;
    for (int k : nodes) {
      const Vector3d d = model.nodes[k].position - sp.axis_point;
      s.push_back(d.dot(es));
      xi.push_back(d.dot(ec));
    }
    const LineSpline line(s, {sp.dz, sp.dthx, sp.dthy, sp.dtor});
    for (int i : sp.panels) t.normal.col(i) = f.normal;
    if (line.status() != Status::kSuccess) {
      fail_singular(t, sp.name, line.message());
      continue;
    }
    // Data -> DOFs (3 rows per station).
    MatrixXd data_to_dof = MatrixXd::Zero(3 * static_cast<int>(nodes.size()), 6 * n_node);
    for (std::size_t a = 0; a < nodes.size(); ++a) {
      const Eigen::Matrix3d& fr = model.nodes[nodes[a]].frame;
      const int c = 6 * nodes[a], r = 3 * static_cast<int>(a);
      data_to_dof.block<1, 3>(r, c) = (fr.transpose() * f.normal).transpose();
      if (line.twist_attached()) data_to_dof.block<1, 3>(r, c + 3) = xi[a] * (fr.transpose() * es).transpose();
      data_to_dof.block<1, 3>(r + 1, c + 3) = (fr.transpose() * ec).transpose();
      data_to_dof.block<1, 3>(r + 2, c + 3) = (fr.transpose() * es).transpose();
    }
    const double alpha = f.x.dot(ec), beta = f.x.dot(es);  // flow direction in the (e_c, e_s) frame
    for (int i : sp.panels) {
      const auto pts = box_points(mesh.panels[i]);
      for (int q = 0; q < 3; ++q) {
        const Vector3d d = pts[q] - sp.axis_point;
        const double sq = d.dot(es), xq = d.dot(ec);
        const RowVectorXd theta = line.twist_weights(sq);
        const RowVectorXd w = line.bending_weights(sq) - xq * theta;
        w_rows[q]->row(i) += w * data_to_dof;
        if (slope_rows[q]) {
          const RowVectorXd slope =
              -alpha * theta + beta * (line.bending_slope_weights(sq) - xq * line.twist_rate_weights(sq));
          slope_rows[q]->row(i) += slope * data_to_dof;
        }
      }
    }
  }
  if (t.status == Status::kSuccess) t.message = "ok";
  return t;
}

Eigen::VectorXd SplineTransfer::loads_from_force_points(const Eigen::VectorXd& force) const {
  if (force.size() != n_panel)
    throw ArgumentError("loads_from_force_points: " + std::to_string(force.size()) + " forces for " +
                        std::to_string(n_panel) + " boxes");
  return w_force.transpose() * force;
}

Eigen::VectorXd SplineTransfer::loads_from_centres(const Eigen::VectorXd& force, const Eigen::VectorXd& moment) const {
  if (force.size() != n_panel || moment.size() != n_panel)
    throw ArgumentError("loads_from_centres: " + std::to_string(force.size()) + " forces and " +
                        std::to_string(moment.size()) + " moments for " + std::to_string(n_panel) + " boxes");
  return w_centre.transpose() * force - slope_centre.transpose() * moment;
}

std::string SplineTransfer::report() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "splines: %zu, %d boxes, %d nodes (%d DOFs); %s: %s", spline_names.size(), n_panel,
                n_node, 6 * n_node, std::string(to_string(status)).c_str(), message.c_str());
  return buf;
}

}  // namespace brace::aeroelastic
