#include "brace/aero/doublet_point.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "aero/detail/line_integrals.hpp"
#include "brace/core/error.hpp"
#include "brace/core/special_functions.hpp"

namespace brace::aero {

namespace {
using cd = std::complex<double>;
using Eigen::Vector3d;
constexpr cd kI{0.0, 1.0};
constexpr double kEulerGamma = 0.57721566490153286061;
constexpr double kPi = std::numbers::pi;

// |z| atan(v/|z|), 0 for z = 0: the bounded combinations of the closed-form integrals.
double zatan(double v, double z) {
  const double az = std::abs(z);
  return az > 0.0 ? az * std::atan(v / az) : 0.0;
}
// ln(v^2 + z^2) times a factor that vanishes with it (0 log 0 = 0).
double xlog(double x, double r2) { return r2 > 0.0 ? x * std::log(r2) : 0.0; }

// Antiderivative (in v) of the singular part S of the kernel divided by p_s (see the header),
// split in its q0 part and the rest.
struct Antiderivative {
  cd q0, rest;
};
Antiderivative singular_antiderivative(double v, double z, double cos_d, double sin_d, double a, double kappa) {
  const double r2 = v * v + z * z;
  // A_m = int v^m / r^2 (m = 1..4), zB_n = z int v^n / r^4 (n = 1..5): bounded as z -> 0, 0 at z = 0
  const std::array<double, 5> A = detail::planar_antiderivatives(v, std::abs(z));
  const double A1 = A[1], A2 = A[2], A3 = A[3], A4 = A[4];
  double zB[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  if (z != 0.0) {
    const std::array<double, 5> B = detail::nonplanar_antiderivatives(v, std::abs(z));
    for (int n = 1; n <= 4; ++n) zB[n - 1] = z * B[n];
    zB[4] = z * A3 - z * z * zB[2];  // v^5/r^4 = v^3/r^2 - z^2 v^3/r^4
  }
  // J_m = int v^m (z^2 - v^2)/r^4 = v^{m+1}/r^2 - m A_m
  const double vr = v / r2;
  const double J[5] = {vr, v * vr - A1, v * v * vr - 2.0 * A2, v * v * v * vr - 3.0 * A3,
                       v * v * v * v * vr - 4.0 * A4};
  Antiderivative out;
  cd q = 1.0;  // (i a)^m / m!
  for (int m = 0; m < 5; ++m) {
    const cd term = q * (2.0 * cos_d * J[m] - 4.0 * sin_d * zB[m]);
    if (m == 0)
      out.q0 = term;
    else
      out.rest += term;
    q *= kI * a / double(m + 1);
  }
  if (kappa > 0.0) {
    const double cl = std::log(0.5 * kappa) + kEulerGamma - 0.5;
    const double lin =
        cos_d * (0.5 * (xlog(v, r2) - 2.0 * v + 2.0 * zatan(v, z)) + cl * v) + cos_d * zatan(v, z) - sin_d * z * A1;
    const double quad =
        cos_d * (0.5 * (0.5 * xlog(r2, r2) - 0.5 * v * v) + 0.5 * cl * v * v) + cos_d * z * z * A1 - sin_d * z * A2;
    out.rest -= kappa * kappa * (lin + kI * a * quad);
  }
  return out;
}

using detail::RowMember;

// The self average of the constant-phase r^-2 part by the strip-sum rule: a uniform line of
// doublets made of the row (continued to infinity by strips of the end widths) induces its
// integral, zero. Returns the average of 2 cos d (z^2 - v^2)/r^4 - 4 sin d z v / r^4.
double eversman_pitt_self(const detail::PairFrame& f, const Vector3d& line_mid, const std::vector<RowMember>& row) {
  auto g = [&](double v, double z) {
    const double r2 = v * v + z * z;
    return (2.0 * f.cos_d * (z * z - v * v) - 4.0 * f.sin_d * z * v) / (r2 * r2);
  };
  auto antider = [&](double v, double z) {  // int g dv
    const double r2 = v * v + z * z;
    return 2.0 * f.cos_d * v / r2 + 2.0 * f.sin_d * z / r2;
  };
  double sum = 0.0, y_lo = 0.0, e_lo = f.e, y_hi = 0.0, e_hi = f.e;
  for (const RowMember& m : row) {
    // the member's doublet point in the sending frame (relative to the line middle)
    const Vector3d d = m.mid - line_mid;
    const double yn = d.dot(f.s), zn = d.dot(f.t);
    if (std::abs(zn) > 1e-6 * f.e) continue;  // not on the line
    if (std::abs(yn) < 1e-9 * f.e) continue;  // the box itself
    sum += 2.0 * m.e * g(yn - f.yb, f.zb - zn);
    if (yn < y_lo) y_lo = yn, e_lo = m.e;
    if (yn > y_hi) y_hi = yn, e_hi = m.e;
  }
  // continuation beyond the row ends: 64 explicit strips, then the integral of the rest
  constexpr int kTail = 64;
  for (int m = 1; m <= kTail; ++m) {
    sum += 2.0 * e_hi * g(y_hi + 2.0 * e_hi * m - f.yb, f.zb);
    sum += 2.0 * e_lo * g(y_lo - 2.0 * e_lo * m - f.yb, f.zb);
  }
  const double a_hi = y_hi + 2.0 * e_hi * kTail + e_hi - f.yb, a_lo = y_lo - 2.0 * e_lo * kTail - e_lo - f.yb;
  sum += -antider(a_hi, f.zb) + antider(a_lo, f.zb);
  return -sum / (2.0 * f.e);
}
}  // namespace

void DpmOptions::validate() const {
  if (!(mach >= 0.0 && mach < 1.0))
    throw ArgumentError("DpmOptions.mach = " + std::to_string(mach) + " must be in [0, 1)");
  if (!(reference_semichord > 0.0) || !std::isfinite(reference_semichord))
    throw ArgumentError("DpmOptions.reference_semichord = " + std::to_string(reference_semichord) +
                        " must be finite and > 0");
}

namespace detail {

int sending_lines(const geometry::Mesh& mesh, int panel, std::array<SendingLine, 2>& lines) {
  const geometry::Panel& p = mesh.panels[panel];
  lines[0] = {p.vortex_a, p.vortex_b, 1.0};
  if (mesh.symmetry == geometry::Symmetry::kNone) return 1;
  const double isign = mesh.symmetry == geometry::Symmetry::kSymmetric ? -1.0 : 1.0;
  const Vector3d ma(p.vortex_a.x(), -p.vortex_a.y(), p.vortex_a.z()),
      mb(p.vortex_b.x(), -p.vortex_b.y(), p.vortex_b.z());
  lines[1] = {mb, ma, -isign};  // reversed: the image's inboard-to-outboard sense (as the classic DLM)
  return 2;
}

double panel_dihedral(const geometry::Panel& panel) {
  return -std::atan2(panel.geometric_normal.y(), panel.geometric_normal.z());
}

PairFrame pair_frame(const Vector3d& receiver, double gr, const SendingLine& line) {
  PairFrame f;
  const Vector3d mid = 0.5 * (line.a + line.b);
  Vector3d span = line.b - line.a;
  const double dx = span.x();
  span.x() = 0.0;
  f.e = 0.5 * span.norm();
  f.s = span / (2.0 * f.e);
  f.t = Vector3d(0.0, -f.s.z(), f.s.y());
  f.tan_sweep = dx / (2.0 * f.e);
  f.rel = receiver - mid;
  f.yb = f.rel.dot(f.s);
  f.zb = f.rel.dot(f.t);
  const double gs = std::atan2(f.s.z(), f.s.y());
  f.cos_d = std::cos(gs - gr);
  f.sin_d = std::sin(gs - gr);
  return f;
}

cd kernel(const PairFrame& f, double eta, double kappa, double mach, KernelIntegrals method) {
  const double x0 = f.x0(eta);
  const double y = f.yb - eta, z = f.zb;  // receiver minus sending point, in the line's frame
  const double r2 = y * y + z * z;
  if (x0 < 0.0 && r2 < 1e-12 * x0 * x0) {
    // straight upstream (r -> 0, u1 -> +inf): K1 -> -r^2 [E3(i kappa |X|)/X^2 + M e^{-i kappa |X|}/(|x0| |X|)],
    // X = x0 / (1 - M), and K2 T2*/r^4 -> 0 (docs/theory/doublet-point-hybrid.md)
    const double ax = -x0, X = ax / (1.0 - mach);
    const cd k1_over_r2 =
        -(exponential_integral(3, cd(0.0, kappa * X)) / (X * X) + mach * std::exp(-kI * kappa * X) / (ax * X));
    return std::exp(-kI * kappa * x0) * k1_over_r2 * f.cos_d;
  }
  const Vector3d q = f.rel - eta * f.s;
  const KernelParts k = landahl_kernel(x0, q.y(), q.z(), kappa, mach, method);
  const double t2 = z * (y * f.sin_d + z * f.cos_d);
  return std::exp(-kI * kappa * x0) * (k.k1 * f.cos_d / r2 + k.k2 * t2 / (r2 * r2));
}

bool singular_case(const PairFrame& f, double mach) {
  const double beta2 = 1.0 - mach * mach;
  const double r = std::hypot(f.yb, f.zb);
  if (!(r < f.e)) return false;
  const double x0 = f.rel.x(), R = std::sqrt(x0 * x0 + beta2 * r * r);
  return (x0 - mach * R) > 0.0 && f.x0(f.yb) > 0.0;
}

cd singular_value(const PairFrame& f, double eta, double kappa) {
  const double v = eta - f.yb, z = f.zb, r2 = v * v + z * z;
  const double a = kappa * f.tan_sweep;
  const cd ps = std::exp(-kI * kappa * f.x0(f.yb));
  cd q4 = 0.0, term = 1.0;
  for (int m = 0; m < 5; ++m) {
    q4 += term;
    term *= kI * a * v / double(m + 1);
  }
  cd s = q4 * (2.0 * f.cos_d * (z * z - v * v) - 4.0 * z * v * f.sin_d) / (r2 * r2);
  if (kappa > 0.0) {
    const double L = 0.5 * std::log(r2) + std::log(0.5 * kappa) + kEulerGamma - 0.5;
    s -= kappa * kappa * (1.0 + kI * a * v) * (f.cos_d * L + z * (z * f.cos_d - v * f.sin_d) / r2);
  }
  return ps * s;
}

SingularIntegral singular_integral(const PairFrame& f, double kappa) {
  const double a = kappa * f.tan_sweep;
  const cd ps = std::exp(-kI * kappa * f.x0(f.yb));
  const Antiderivative hi = singular_antiderivative(f.e - f.yb, f.zb, f.cos_d, f.sin_d, a, kappa);
  const Antiderivative lo = singular_antiderivative(-f.e - f.yb, f.zb, f.cos_d, f.sin_d, a, kappa);
  SingularIntegral out;
  out.q0_part = ps * (hi.q0 - lo.q0);
  out.total = out.q0_part + ps * (hi.rest - lo.rest);
  return out;
}

cd regular_value(const PairFrame& f, double eta, double kappa, double mach, KernelIntegrals method) {
  const double v = eta - f.yb, r = std::hypot(v, f.zb);
  if (r < 1e-5 * f.e) {
    const double x0 = f.x0(eta), X = x0 / (1.0 + mach);
    const cd c1 = ((1.0 + mach) * (1.0 + mach) * exponential_integral(3, cd(0.0, -kappa * X)) -
                   mach * (1.0 + mach) * std::exp(kI * kappa * X)) /
                  (x0 * x0);
    return std::exp(-kI * kappa * x0) * c1 * f.cos_d;
  }
  return kernel(f, eta, kappa, mach, method) - singular_value(f, eta, kappa);
}

std::vector<std::vector<RowMember>> doublet_rows(const geometry::Mesh& mesh) {
  // Every sending line of the mesh (images included), id 2 j + l.
  const int n = mesh.n_panel();
  struct L {
    Vector3d a, b, span;  // span: the unit direction in the y-z plane
    double e = 0.0;
    bool used = false;
  };
  std::vector<L> lines(2 * static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    std::array<SendingLine, 2> ls;
    const int nl = sending_lines(mesh, j, ls);
    for (int l = 0; l < nl; ++l) {
      L& q = lines[2 * j + l];
      q.a = ls[l].a;
      q.b = ls[l].b;
      Vector3d s = q.b - q.a;
      s.x() = 0.0;
      q.e = 0.5 * s.norm();
      q.span = s / (2.0 * q.e);
      q.used = true;
    }
  }
  // The row of a line is the chain of coplanar doublet lines joined end to end through it (the
  // end of one is the start of the next: neighbouring strips of the same chordwise row, on
  // one surface or on adjacent ones, and across the symmetry plane). A change of chordwise
  // division, of dihedral, or a spanwise gap ends the chain; eversman_pitt_self continues it
  // there by strips of the end width.
  auto joined = [&](const L& p, const L& q) {  // q starts where p ends, in p's plane
    const double tol = 1e-8 * std::min(p.e, q.e);
    return q.used && (q.a - p.b).norm() <= tol && std::abs(p.span.y() * q.span.z() - p.span.z() * q.span.y()) <= 1e-8 &&
           p.span.dot(q.span) > 0.0;
  };
  // next / previous line of each (O(lines^2) once per AIC; -1 at a chain end)
  const int n_line = static_cast<int>(lines.size());
  std::vector<int> next(n_line, -1), prev(n_line, -1);
#pragma omp parallel for schedule(static)
  for (int p = 0; p < n_line; ++p) {
    if (!lines[p].used) continue;
    for (int q = 0; q < n_line; ++q)
      if (q != p && joined(lines[p], lines[q])) {
        next[p] = q;
        break;
      }
  }
  for (int p = 0; p < n_line; ++p)
    if (next[p] >= 0) prev[next[p]] = p;
  std::vector<std::vector<RowMember>> rows(n_line);
  for (int p = 0; p < n_line; ++p) {
    if (!lines[p].used) continue;
    std::vector<RowMember>& row = rows[p];
    auto add = [&](int q) { row.push_back({0.5 * (lines[q].a + lines[q].b), lines[q].e}); };
    add(p);
    for (int q = next[p], guard = 0; q >= 0 && q != p && guard < n_line; q = next[q], ++guard) add(q);
    for (int q = prev[p], guard = 0; q >= 0 && q != p && guard < n_line; q = prev[q], ++guard) add(q);
  }
  return rows;
}

cd dpm_kernel(const PairFrame& f, const Vector3d& line_mid, const std::vector<RowMember>* row, double kappa,
              double mach, KernelIntegrals method) {
  if (!singular_case(f, mach)) return kernel(f, 0.0, kappa, mach, method);
  const SingularIntegral si = singular_integral(f, kappa);
  cd avg = si.total / (2.0 * f.e);
  if (row != nullptr) {
    const cd ps = std::exp(-kI * kappa * f.x0(f.yb));
    avg += ps * eversman_pitt_self(f, line_mid, *row) - si.q0_part / (2.0 * f.e);
  }
  return avg + regular_value(f, 0.0, kappa, mach, method);
}


}  // namespace detail

std::vector<Eigen::MatrixXcd> doublet_point_aic_set(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                                    const DpmOptions& options, const std::vector<int>& receivers,
                                                    KernelCount* count) {
  options.validate();
  for (double k : ks)
    if (!(k >= 0.0) || !std::isfinite(k))
      throw ArgumentError("doublet_point_aic: reduced frequency k = " + std::to_string(k) + " must be finite and >= 0");
  const int n = mesh.n_panel();
  std::vector<int> rows = receivers;
  if (rows.empty())
    for (int i = 0; i < n; ++i) rows.push_back(i);
  for (int r : rows)
    if (r < 0 || r >= n)
      throw ArgumentError("doublet_point_aic: receiver index " + std::to_string(r) + " out of range [0, " +
                          std::to_string(n) + ")");
  const int m = static_cast<int>(rows.size());
  const std::size_t n_k = ks.size();
  const bool ep = options.self_term == DpmOptions::SelfTerm::kEversmanPitt;

  std::vector<std::vector<RowMember>> row_of;
  if (ep) row_of = detail::doublet_rows(mesh);
  std::vector<Eigen::MatrixXcd> D(n_k, Eigen::MatrixXcd(m, n));
  long long evaluations = 0;
#pragma omp parallel for schedule(dynamic, 4) reduction(+ : evaluations)
  for (int row = 0; row < m; ++row) {
    const geometry::Panel& pr = mesh.panels[rows[row]];
    const double gr = detail::panel_dihedral(pr);
    std::vector<cd> d(n_k);
    for (int j = 0; j < n; ++j) {
      const geometry::Panel& ps = mesh.panels[j];
      std::array<detail::SendingLine, 2> lines;
      const int nl = detail::sending_lines(mesh, j, lines);
      std::fill(d.begin(), d.end(), cd(0.0));
      for (int l = 0; l < nl; ++l) {
        const detail::PairFrame f = detail::pair_frame(pr.control_point, gr, lines[l]);
        const Vector3d mid = 0.5 * (lines[l].a + lines[l].b);
        const double factor = lines[l].sign * ps.chord * 2.0 * f.e / (8.0 * kPi);
        for (std::size_t q = 0; q < n_k; ++q) {
          const double kappa = ks[q] / options.reference_semichord;  // omega / U [1/m]
          d[q] -= factor *
                  detail::dpm_kernel(f, mid, ep ? &row_of[2 * j + l] : nullptr, kappa, options.mach, options.integrals);
        }
        evaluations += static_cast<long long>(n_k);
      }
      for (std::size_t q = 0; q < n_k; ++q) D[q](row, j) = d[q];
    }
  }
  if (count != nullptr) {
    count->evaluations += evaluations;
    count->pairs += static_cast<long long>(m) * n * static_cast<long long>(n_k);
  }
  return D;
}

Eigen::MatrixXcd doublet_point_aic(const geometry::Mesh& mesh, double k, const DpmOptions& options,
                                   const std::vector<int>& receivers) {
  return std::move(doublet_point_aic_set(mesh, {k}, options, receivers).front());
}

}  // namespace brace::aero
