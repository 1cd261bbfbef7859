#include "brace/structure/shell.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "brace/core/error.hpp"
#include "brace/core/text.hpp"

namespace brace::structure {

namespace {

using Row24 = Eigen::Matrix<double, 1, 24>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

std::string num(double v) { return format_g(v, 6); }

// One integration point: shape functions and their Cartesian derivatives.
struct Point {
  std::array<double, 4> n{};
  std::array<double, 4> nx{}, ny{};
  double weight = 0.0;  // including det J
  double xi = 0.0, eta = 0.0;
  Eigen::Matrix2d jac = Eigen::Matrix2d::Zero();  // [[x,xi, y,xi], [x,eta, y,eta]]
};

constexpr double kTriangleShearStabilisation = 0.1;
constexpr double kXi[4] = {-1, 1, 1, -1}, kEta[4] = {-1, -1, 1, 1};

Point quad_point(const ShellGeometry& g, double xi, double eta, double w) {
  Point p;
  p.xi = xi;
  p.eta = eta;
  std::array<double, 4> dxi{}, deta{};
  for (int i = 0; i < 4; ++i) {
    p.n[i] = 0.25 * (1 + xi * kXi[i]) * (1 + eta * kEta[i]);
    dxi[i] = 0.25 * kXi[i] * (1 + eta * kEta[i]);
    deta[i] = 0.25 * kEta[i] * (1 + xi * kXi[i]);
    p.jac(0, 0) += dxi[i] * g.xy[i].x();
    p.jac(0, 1) += dxi[i] * g.xy[i].y();
    p.jac(1, 0) += deta[i] * g.xy[i].x();
    p.jac(1, 1) += deta[i] * g.xy[i].y();
  }
  const Eigen::Matrix2d ji = p.jac.inverse();
  for (int i = 0; i < 4; ++i) {
    p.nx[i] = ji(0, 0) * dxi[i] + ji(0, 1) * deta[i];
    p.ny[i] = ji(1, 0) * dxi[i] + ji(1, 1) * deta[i];
  }
  p.weight = w * p.jac.determinant();
  return p;
}

// Linear triangle at area coordinates (l1, l2, l3).
Point tri_point(const ShellGeometry& g, double l2, double l3, double w) {
  Point p;
  const Eigen::Vector2d &a = g.xy[0], &b = g.xy[1], &c = g.xy[2];
  const double a2 = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  p.n = {1.0 - l2 - l3, l2, l3, 0.0};
  // dN_i/dx = (y_j - y_k) / 2A, dN_i/dy = (x_k - x_j) / 2A, (i, j, k) cyclic
  const Eigen::Vector2d* q[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& pj = *q[(i + 1) % 3];
    const Eigen::Vector2d& pk = *q[(i + 2) % 3];
    p.nx[i] = (pj.y() - pk.y()) / a2;
    p.ny[i] = (pk.x() - pj.x()) / a2;
  }
  p.weight = w * a2;  // w sums to 1/2 over the reference triangle
  p.xi = l2;
  p.eta = l3;
  return p;
}

std::vector<Point> points(const ShellGeometry& g) {
  std::vector<Point> pts;
  if (g.n_nodes == 4) {
    const double s = 1.0 / std::sqrt(3.0);
    for (double eta : {-s, s})
      for (double xi : {-s, s}) pts.push_back(quad_point(g, xi, eta, 1.0));
  } else {
    // degree-2 rule, exact for the quadratic integrands of mass, MITC3 shear and Kg
    pts.push_back(tri_point(g, 1.0 / 6, 1.0 / 6, 1.0 / 6));
    pts.push_back(tri_point(g, 2.0 / 3, 1.0 / 6, 1.0 / 6));
    pts.push_back(tri_point(g, 1.0 / 6, 2.0 / 3, 1.0 / 6));
  }
  return pts;
}

// Generalised strains [eps_x, eps_y, gamma_xy, kappa_x, kappa_y, kappa_xy] of the compatible
// interpolation, kappa = [theta_y,x, -theta_x,y, theta_y,y - theta_x,x].
Eigen::Matrix<double, 6, 24> strain_rows(const ShellGeometry& g, const Point& p) {
  Eigen::Matrix<double, 6, 24> b = Eigen::Matrix<double, 6, 24>::Zero();
  for (int i = 0; i < g.n_nodes; ++i) {
    const int c = 6 * i;
    b(0, c) = p.nx[i];
    b(1, c + 1) = p.ny[i];
    b(2, c) = p.ny[i];
    b(2, c + 1) = p.nx[i];
    b(3, c + 4) = p.nx[i];
    b(4, c + 3) = -p.ny[i];
    b(5, c + 4) = p.ny[i];
    b(5, c + 3) = -p.nx[i];
  }
  return b;
}

// theta_z - omega, omega = (v,x - u,y) / 2.
Row24 drilling_row(const ShellGeometry& g, const Point& p) {
  Row24 r = Row24::Zero();
  for (int i = 0; i < g.n_nodes; ++i) {
    r(6 * i) = 0.5 * p.ny[i];
    r(6 * i + 1) = -0.5 * p.nx[i];
    r(6 * i + 5) = p.n[i];
  }
  return r;
}

// MITC4 covariant transverse shear gamma_dir = w,dir + beta . x,dir (beta = (theta_y,
// -theta_x)) at (xi, eta) of the compatible interpolation, dir 0 = xi, 1 = eta.
Row24 covariant_shear(const ShellGeometry& g, double xi, double eta, int dir) {
  Row24 r = Row24::Zero();
  double n[4], dn[4], xd = 0.0, yd = 0.0;
  for (int i = 0; i < 4; ++i) {
    n[i] = 0.25 * (1 + xi * kXi[i]) * (1 + eta * kEta[i]);
    dn[i] = dir == 0 ? 0.25 * kXi[i] * (1 + eta * kEta[i]) : 0.25 * kEta[i] * (1 + xi * kXi[i]);
    xd += dn[i] * g.xy[i].x();
    yd += dn[i] * g.xy[i].y();
  }
  for (int i = 0; i < 4; ++i) {
    r(6 * i + 2) += dn[i];
    r(6 * i + 4) += n[i] * xd;
    r(6 * i + 3) -= n[i] * yd;
  }
  return r;
}

struct Mitc4 {
  Row24 a, c, b, d;  // gamma_xi at (0, 1), (0, -1); gamma_eta at (1, 0), (-1, 0)
};
Mitc4 mitc4_tying(const ShellGeometry& g) {
  return {covariant_shear(g, 0, 1, 0), covariant_shear(g, 0, -1, 0), covariant_shear(g, 1, 0, 1),
          covariant_shear(g, -1, 0, 1)};
}
// Cartesian [gamma_xz, gamma_yz] = J^-1 [gamma_xi, gamma_eta] of the assumed field.
Eigen::Matrix<double, 2, 24> mitc4_shear(const Mitc4& t, const Point& p) {
  Eigen::Matrix<double, 2, 24> cov;
  cov.row(0) = 0.5 * (1 + p.eta) * t.a + 0.5 * (1 - p.eta) * t.c;
  cov.row(1) = 0.5 * (1 + p.xi) * t.b + 0.5 * (1 - p.xi) * t.d;
  return p.jac.inverse() * cov;
}

// MITC3: the tangential shear integrated along each edge, tau_e = int_e gamma . dx =
// w_j - w_i + (beta_i + beta_j)/2 . (x_j - x_i), reproduced exactly by the field
// gamma = (a1 + c y, a2 - c x) (origin at the centroid): rows [a1, a2, c] = E^-1 tau.
Eigen::Matrix<double, 3, 24> mitc3_coefficients(const ShellGeometry& g) {
  Eigen::Matrix3d e;
  Eigen::Matrix<double, 3, 24> tau = Eigen::Matrix<double, 3, 24>::Zero();
  for (int k = 0; k < 3; ++k) {
    const int i = k, j = (k + 1) % 3;
    const Eigen::Vector2d d = g.xy[j] - g.xy[i], m = 0.5 * (g.xy[i] + g.xy[j]);
    e.row(k) << d.x(), d.y(), m.y() * d.x() - m.x() * d.y();
    tau(k, 6 * j + 2) += 1.0;
    tau(k, 6 * i + 2) -= 1.0;
    for (int n : {i, j}) {
      tau(k, 6 * n + 4) += 0.5 * d.x();
      tau(k, 6 * n + 3) -= 0.5 * d.y();
    }
  }
  return e.inverse() * tau;
}
Eigen::Matrix<double, 2, 24> mitc3_shear(const Eigen::Matrix<double, 3, 24>& coef, const Eigen::Vector2d& x) {
  Eigen::Matrix<double, 2, 3> f;
  f << 1, 0, x.y(), 0, 1, -x.x();
  return f * coef;
}

Eigen::Vector2d point_xy(const ShellGeometry& g, const Point& p) {
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (int i = 0; i < g.n_nodes; ++i) x += p.n[i] * g.xy[i];
  return x;
}

Matrix6 section_matrix(const ShellSection& s) {
  Matrix6 c;
  c << s.a, s.b, s.b.transpose(), s.d;
  return c;
}

}  // namespace

ShellGeometry shell_geometry(const std::array<Eigen::Vector3d, 4>& p, int n_nodes, double warp_tolerance,
                             const std::string& name) {
  const std::string pre = name.empty() ? std::string() : name + ": ";
  if (n_nodes != 3 && n_nodes != 4)
    throw ArgumentError(pre + "" + std::to_string(n_nodes) + " nodes (3 or 4 expected)");
  if (!(warp_tolerance >= 0.0)) throw ArgumentError(pre + "warp tolerance " + num(warp_tolerance) + " must be >= 0");
  ShellGeometry g;
  g.n_nodes = n_nodes;
  double size = 0.0;
  for (int i = 0; i < n_nodes; ++i) {
    if (!p[i].allFinite()) throw ArgumentError(pre + "node " + std::to_string(i + 1) + " has a non-finite position");
    for (int j = 0; j < i; ++j) size = std::max(size, (p[i] - p[j]).norm());
  }
  for (int i = 0; i < n_nodes; ++i)
    for (int j = 0; j < i; ++j)
      if (!((p[i] - p[j]).norm() > 1e-10 * size))
        throw ArgumentError(pre + "nodes " + std::to_string(j + 1) + " and " + std::to_string(i + 1) +
                            " coincide (degenerate element)");
  Eigen::Vector3d nrm = n_nodes == 4 ? Eigen::Vector3d((p[2] - p[0]).cross(p[3] - p[1]))
                                     : Eigen::Vector3d((p[1] - p[0]).cross(p[2] - p[0]));
  if (!(nrm.norm() > 1e-10 * size * size))
    throw ArgumentError(pre + "zero area (" +
                        std::string(n_nodes == 4 ? "its diagonals are parallel" : "its nodes are collinear") +
                        "; degenerate element)");
  nrm.normalize();
  g.origin.setZero();
  for (int i = 0; i < n_nodes; ++i) g.origin += p[i] / n_nodes;
  for (int i = 0; i < n_nodes; ++i) g.height[i] = (p[i] - g.origin).dot(nrm);
  Eigen::Vector3d ex = (p[1] - p[0]) - (p[1] - p[0]).dot(nrm) * nrm;
  ex.normalize();
  const Eigen::Vector3d ey = nrm.cross(ex);
  g.rotation.row(0) = ex;
  g.rotation.row(1) = ey;
  g.rotation.row(2) = nrm;
  for (int i = 0; i < n_nodes; ++i) g.xy[i] = (g.rotation * (p[i] - g.origin)).head<2>();
  if (n_nodes == 4) {
    const double diag = 0.5 * ((p[2] - p[0]).norm() + (p[3] - p[1]).norm());
    g.warp = std::abs(g.height[0]) / diag;
    if (g.warp > warp_tolerance)
      throw ArgumentError(pre + "warped: its nodes lie " + num(std::abs(g.height[0])) +
                          " m off the mean plane, a warp of " + num(g.warp) + " of the mean diagonal (tolerance " +
                          num(warp_tolerance) + ")");
  }
  // Each corner must turn counterclockwise about the normal: otherwise the element is
  // non-convex or self-intersecting (an inverted isoparametric map).
  g.area = 0.0;
  for (int i = 0; i < n_nodes; ++i) {
    const Eigen::Vector2d& a = g.xy[i];
    const Eigen::Vector2d& b = g.xy[(i + 1) % n_nodes];
    const Eigen::Vector2d& c = g.xy[(i + n_nodes - 1) % n_nodes];
    const double cr = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (!(cr > 1e-8 * size * size))
      throw ArgumentError(pre + "the corner at its node " + std::to_string(i + 1) +
                          " is not convex (inverted, self-intersecting or degenerate element)");
    g.area += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  return g;
}

Matrix24 shell_stiffness(const ShellGeometry& g, const ShellSection& s, double drilling_factor) {
  const Matrix6 c = section_matrix(s);
  const double kd = drilling_factor * s.a(2, 2);
  const auto pts = points(g);
  Matrix24 k = Matrix24::Zero();
  if (g.n_nodes == 4) {
    const Mitc4 tie = mitc4_tying(g);
    // incompatible membrane modes P1 = 1 - xi^2, P2 = 1 - eta^2 (u and v), derivatives with the
    // centre Jacobian J0 and scaled by det J0 / det J (Taylor's correction: int B_inc dA = 0)
    const Point p0 = quad_point(g, 0.0, 0.0, 1.0);
    const Eigen::Matrix2d j0i = p0.jac.inverse();
    const double det0 = p0.jac.determinant();
    Eigen::Matrix<double, 24, 4> kua = Eigen::Matrix<double, 24, 4>::Zero();
    Eigen::Matrix4d kaa = Eigen::Matrix4d::Zero();
    for (const Point& p : pts) {
      const Eigen::Matrix<double, 6, 24> b = strain_rows(g, p);
      k.noalias() += b.transpose() * c * b * p.weight;
      const Eigen::Matrix<double, 2, 24> bs = mitc4_shear(tie, p);
      k.noalias() += bs.transpose() * s.shear * bs * p.weight;
      const Row24 rd = drilling_row(g, p);
      k.noalias() += rd.transpose() * rd * (kd * p.weight);
      const double scale = det0 / p.jac.determinant();
      const Eigen::Vector2d d1 = scale * (j0i * Eigen::Vector2d(-2.0 * p.xi, 0.0));
      const Eigen::Vector2d d2 = scale * (j0i * Eigen::Vector2d(0.0, -2.0 * p.eta));
      Eigen::Matrix<double, 6, 4> bi = Eigen::Matrix<double, 6, 4>::Zero();
      bi(0, 0) = d1.x(), bi(2, 0) = d1.y();  // u = P1 a0
      bi(0, 1) = d2.x(), bi(2, 1) = d2.y();  // u = P2 a1
      bi(1, 2) = d1.y(), bi(2, 2) = d1.x();  // v = P1 a2
      bi(1, 3) = d2.y(), bi(2, 3) = d2.x();  // v = P2 a3
      kua.noalias() += b.transpose() * c * bi * p.weight;
      kaa.noalias() += bi.transpose() * c * bi * p.weight;
      // the in-plane rotation of the incompatible modes enters the drilling penalty: with it,
      // theta_z follows omega exactly in pure in-plane bending (no membrane constraint)
      Eigen::Matrix<double, 1, 4> ri;
      ri << 0.5 * d1.y(), 0.5 * d2.y(), -0.5 * d1.x(), -0.5 * d2.x();
      kua.noalias() += rd.transpose() * ri * (kd * p.weight);
      kaa.noalias() += ri.transpose() * ri * (kd * p.weight);
    }
    k.noalias() -= kua * kaa.ldlt().solve(kua.transpose());
  } else {
    const Eigen::Matrix<double, 3, 24> coef = mitc3_coefficients(g);
    // shear stabilisation of Lyly, Stenberg & Vihinen (1993): G_s t -> G_s t t^2 / (t^2 +
    // alpha h_e^2), h_e the longest edge; without it the linear triangle locks as t -> 0
    double he = 0.0;
    for (int i = 0; i < 3; ++i) he = std::max(he, (g.xy[(i + 1) % 3] - g.xy[i]).norm());
    const double t2 = s.thickness * s.thickness;
    const Eigen::Matrix2d shear = s.shear * (t2 / (t2 + kTriangleShearStabilisation * he * he));
    for (const Point& p : pts) {
      const Eigen::Matrix<double, 6, 24> b = strain_rows(g, p);
      k.noalias() += b.transpose() * c * b * p.weight;
      const Eigen::Matrix<double, 2, 24> bs = mitc3_shear(coef, point_xy(g, p));
      k.noalias() += bs.transpose() * shear * bs * p.weight;
      const Row24 rd = drilling_row(g, p);
      k.noalias() += rd.transpose() * rd * (kd * p.weight);
    }
  }
  return 0.5 * (k + k.transpose());
}

Matrix24 shell_mass(const ShellGeometry& g, const ShellSection& s, ShellMassForm form) {
  const auto pts = points(g);
  Eigen::Matrix4d nn = Eigen::Matrix4d::Zero();
  for (const Point& p : pts)
    for (int i = 0; i < g.n_nodes; ++i)
      for (int j = 0; j < g.n_nodes; ++j) nn(i, j) += p.n[i] * p.n[j] * p.weight;
  if (form == ShellMassForm::kLumped) {
    const Eigen::Vector4d rs = nn.rowwise().sum();
    nn = rs.asDiagonal();
  }
  // kinetic energy density: rho (u + z theta_y)^2 + rho (v - z theta_x)^2 + rho w^2
  Matrix6 blk = Matrix6::Zero();
  blk(0, 0) = blk(1, 1) = blk(2, 2) = s.mass_per_area;
  blk(3, 3) = blk(4, 4) = s.mass_inertia;
  blk(0, 4) = blk(4, 0) = s.mass_moment;
  blk(1, 3) = blk(3, 1) = -s.mass_moment;
  Matrix24 m = Matrix24::Zero();
  for (int i = 0; i < g.n_nodes; ++i)
    for (int j = 0; j < g.n_nodes; ++j)
      if (nn(i, j) != 0.0) m.block<6, 6>(6 * i, 6 * j) = nn(i, j) * blk;
  return m;
}

Matrix24 shell_geometric_stiffness(const ShellGeometry& g, const Eigen::Vector3d& n) {
  Eigen::Matrix2d s;
  s << n[0], n[2], n[2], n[1];
  Eigen::Matrix4d kk = Eigen::Matrix4d::Zero();
  for (const Point& p : points(g))
    for (int i = 0; i < g.n_nodes; ++i)
      for (int j = 0; j < g.n_nodes; ++j) {
        const Eigen::Vector2d gi(p.nx[i], p.ny[i]), gj(p.nx[j], p.ny[j]);
        kk(i, j) += gi.dot(s * gj) * p.weight;
      }
  Matrix24 k = Matrix24::Zero();
  for (int i = 0; i < g.n_nodes; ++i)
    for (int j = 0; j < g.n_nodes; ++j)
      for (int c = 0; c < 3; ++c) k(6 * i + c, 6 * j + c) = kk(i, j);
  return k;
}

ShellResultants shell_resultants(const ShellGeometry& g, const ShellSection& s, const Vector24& u) {
  Point p;
  Eigen::Matrix<double, 2, 24> bs;
  if (g.n_nodes == 4) {
    p = quad_point(g, 0.0, 0.0, 1.0);
    bs = mitc4_shear(mitc4_tying(g), p);
  } else {
    p = tri_point(g, 1.0 / 3, 1.0 / 3, 1.0);
    bs = mitc3_shear(mitc3_coefficients(g), point_xy(g, p));
  }
  // the incompatible modes have zero strain at the centre (dP/dxi = -2 xi)
  const Eigen::Matrix<double, 6, 1> e = strain_rows(g, p) * u;
  ShellResultants r;
  r.membrane = s.a * e.head<3>() + s.b * e.tail<3>();
  r.moment = s.b.transpose() * e.head<3>() + s.d * e.tail<3>();
  r.shear = s.shear * (bs * u);
  return r;
}

Vector24 shell_surface_load(const ShellGeometry& g, const Eigen::Vector3d& q) {
  Vector24 f = Vector24::Zero();
  for (const Point& p : points(g))
    for (int i = 0; i < g.n_nodes; ++i) f.segment<3>(6 * i) += p.n[i] * p.weight * q;
  return f;
}

}  // namespace brace::structure
