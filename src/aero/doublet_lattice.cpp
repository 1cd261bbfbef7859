#include "brace/aero/doublet_lattice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

#include "aero/detail/kernel_batch.hpp"
#include "aero/detail/line_integrals.hpp"
#include "brace/aero/vortex.hpp"
#include "brace/core/error.hpp"
#include "brace/core/memory.hpp"

namespace brace::aero {

namespace {
using cd = std::complex<double>;
using Eigen::Vector3d;
constexpr cd kI{0.0, 1.0};
constexpr int kMaxSamples = 5;

constexpr double kBinom[5][5] = {{1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};

// Coefficients (ascending) in v = eta - ybar of the polynomial sum_m c_m eta^m (binomial shift).
std::array<cd, 5> shift_to_v(const std::array<cd, 5>& c, double yb) {
  std::array<cd, 5> out{};
  std::array<double, 5> ypow{1.0, yb, yb * yb, yb * yb * yb, yb * yb * yb * yb};
  for (int m = 0; m < 5; ++m)
    for (int p = 0; p <= m; ++p) out[p] += c[m] * kBinom[m][p] * ypow[m - p];
  return out;
}

// Polynomial coefficients (ascending, in eta) through samples at eta = -e, 0, e (quadratic) or
// -e, -e/2, 0, e/2, e (quartic).
template <class T>
std::array<T, 5> fit(const T* f, int n, double e) {
  std::array<T, 5> c{};
  if (n == 3) {
    c[0] = f[1];
    c[1] = (f[2] - f[0]) / (2.0 * e);
    c[2] = (f[0] - 2.0 * f[1] + f[2]) / (2.0 * e * e);
    return c;
  }
  const double h = 0.5 * e;  // quartic through 5 equally spaced points (central differences)
  const T fm2 = f[0], fm1 = f[1], f0 = f[2], fp1 = f[3], fp2 = f[4];
  c[0] = f0;
  c[1] = (8.0 * (fp1 - fm1) - (fp2 - fm2)) / (12.0 * h);
  c[2] = (16.0 * (fp1 + fm1) - (fp2 + fm2) - 30.0 * f0) / (24.0 * h * h);
  c[3] = ((fp2 - fm2) - 2.0 * (fp1 - fm1)) / (12.0 * h * h * h);
  c[4] = ((fp2 + fm2) - 4.0 * (fp1 + fm1) + 6.0 * f0) / (24.0 * h * h * h * h);
  return c;
}

// The line's integrals of eta^m, m = 0..4, from those of v^p (eta = v + ybar): the same numbers
// as apply() of the unit polynomial eta^m.
std::array<double, 5> eta_moments(const std::array<double, 5>& integrals, double yb) {
  const std::array<double, 5> ypow{1.0, yb, yb * yb, yb * yb * yb, yb * yb * yb * yb};
  std::array<double, 5> J{};
  for (int m = 0; m < 5; ++m)
    for (int p = 0; p <= m; ++p) J[m] += kBinom[m][p] * ypow[m - p] * integrals[p];
  return J;
}

cd apply(const std::array<cd, 5>& c, const std::array<double, 5>& integrals, double yb) {
  const std::array<cd, 5> a = shift_to_v(c, yb);
  cd s = 0.0;
  for (int p = 0; p < 5; ++p) s += a[p] * integrals[p];
  return s;
}

// Everything of one (receiver, sending line) pair that does not depend on the frequency.
struct PairGeometry {
  int n_sample = 0;
  std::array<double, kMaxSamples> x0{}, y0{}, z0{}, t2{};
  std::array<double, kMaxSamples> k1_steady{}, k2_steady{};
  double T1 = 0.0, yb = 0.0, e = 0.0, factor = 0.0;  // factor = -sign dx / (8 pi)
  detail::LineIntegrals integrals;
};

struct Line {
  Vector3d a, b;
  double sign;
};

// What of a sending doublet line does not depend on the receiver: its midpoint S, its unit
// vector s in the y-z plane, its semi-span e there, its sweep dx_line / (2 e), its dihedral gs
// (as cos and sin), and the fit's coefficients of each unit sample (F[q][m], a function of e).
struct LineFrame {
  Line line;
  Vector3d S, s;
  double e = 0.0, slope = 0.0, cgs = 1.0, sgs = 0.0;
  int n_sample = 3;
  std::array<std::array<double, 5>, kMaxSamples> F{};
};

LineFrame line_frame(const Line& L, bool quartic) {
  LineFrame f;
  f.line = L;
  f.S = 0.5 * (L.a + L.b);
  Vector3d span = L.b - L.a;
  const double dx_line = span.x();
  span.x() = 0.0;
  f.e = 0.5 * span.norm();
  f.s = span / (2.0 * f.e);
  f.slope = dx_line / (2.0 * f.e);
  const double gs = std::atan2(f.s.z(), f.s.y());
  f.cgs = std::cos(gs);
  f.sgs = std::sin(gs);
  f.n_sample = quartic ? 5 : 3;
  for (int q = 0; q < f.n_sample; ++q) {
    std::array<double, kMaxSamples> unit{};
    unit[q] = 1.0;
    f.F[q] = fit(unit.data(), f.n_sample, f.e);
  }
  return f;
}

// The pair (receiver P with dihedral gr, as cos and sin; sending line frame F, box chord dx).
// steady_kernel = false leaves k1_steady, k2_steady to the caller (the batched fill has them
// from KernelSamples::add).
PairGeometry pair_geometry(const Vector3d& P, double cgr, double sgr, const LineFrame& F, double dx, double mach,
                           KernelIntegrals method, bool steady_kernel = true) {
  PairGeometry g;
  const Vector3d& s = F.s;
  const Vector3d rel = P - F.S;
  const double yb = rel.dot(s), zb = rel.z() * s.y() - rel.y() * s.z();  // t = s rotated +90 deg in y-z
  const double e = F.e;
  g.T1 = cgr * F.cgs + sgr * F.sgs;                 // cos(gr - gs)
  const double sin_sr = F.sgs * cgr - F.cgs * sgr;  // sin(gs - gr)
  g.yb = yb;
  g.e = e;
  g.factor = -F.line.sign * dx / (8.0 * std::numbers::pi);
  g.integrals = detail::line_integrals(yb, zb, e);
  g.n_sample = F.n_sample;
  const bool quartic = F.n_sample == 5;
  for (int q = 0; q < g.n_sample; ++q) {
    const double eta = quartic ? e * (0.5 * q - 1.0) : e * (q - 1.0);
    g.x0[q] = rel.x() - eta * F.slope;
    const Vector3d off = rel - eta * s;
    g.y0[q] = off.y();
    g.z0[q] = off.z();
    g.t2[q] = zb * ((yb - eta) * sin_sr + zb * g.T1);
    if (!steady_kernel) continue;
    const KernelParts k0 = landahl_kernel(g.x0[q], g.y0[q], g.z0[q], 0.0, mach, method);
    g.k1_steady[q] = k0.k1.real();
    g.k2_steady[q] = k0.k2.real();
  }
  return g;
}

// The incremental (oscillatory minus steady) contribution of one line at s/U [1/m] (s = i omega
// for harmonic motion, the real overload of the kernel then): the planar and non-planar
// numerators sampled at 3 or 5 points of the line, fitted, and integrated in closed form. Per
// sample: one kernel evaluation (two incomplete cylindrical functions) and one complex exponential.
template <class Frequency>
cd increment(const PairGeometry& g, Frequency s_over_u, double mach, KernelIntegrals method) {
  std::array<cd, kMaxSamples> f1{}, f2{};
  for (int q = 0; q < g.n_sample; ++q) {
    cd ph;
    KernelParts kw;
    if constexpr (std::is_same_v<Frequency, double>) {  // s_over_u holds omega / U
      kw = landahl_kernel(g.x0[q], g.y0[q], g.z0[q], s_over_u, mach, method);
      ph = std::exp(-kI * s_over_u * g.x0[q]);
    } else {
      kw = landahl_kernel(g.x0[q], g.y0[q], g.z0[q], s_over_u, mach, method);
      ph = std::exp(-s_over_u * g.x0[q]);
    }
    f1[q] = (kw.k1 * ph - g.k1_steady[q]) * g.T1;
    f2[q] = (kw.k2 * ph - g.k2_steady[q]) * g.t2[q];
  }
  cd inc = apply(fit(f1.data(), g.n_sample, g.e), g.integrals.planar, g.yb);
  if (!g.integrals.coplanar) inc += apply(fit(f2.data(), g.n_sample, g.e), g.integrals.nonplanar, g.yb);
  return g.factor * inc;
}

// The receiving point lies on the sending doublet line (where the kernel's integral is
// infinite): within a relative distance of 1e-9 of the line's length.
bool on_line(const Vector3d& P, const Line& L) {
  const Vector3d d = L.b - L.a;
  const double len2 = d.squaredNorm();
  const double t = std::clamp((P - L.a).dot(d) / len2, 0.0, 1.0);
  return (P - (L.a + t * d)).squaredNorm() <= 1e-18 * len2;
}
}  // namespace

void DlmOptions::validate() const {
  if (!(mach >= 0.0 && mach < 1.0))
    throw ArgumentError("DlmOptions.mach = " + std::to_string(mach) + ": subsonic theory needs 0 <= M < 1");
  if (!(reference_semichord > 0.0) || !std::isfinite(reference_semichord))
    throw ArgumentError("DlmOptions.reference_semichord must be a finite length > 0");
}

void check_doublet_lattice_mesh(const geometry::Mesh& mesh) {
  if (mesh.n_panel() == 0) throw ArgumentError("doublet lattice: the mesh has no panels");
  for (int j = 0; j < mesh.n_panel(); ++j) {
    const geometry::Panel& p = mesh.panels[j];
    const double len = (p.vortex_b - p.vortex_a).norm();
    if (!(p.area > 0.0) || !(p.chord > 0.0) || !(len > 0.0) || !std::isfinite(p.area))
      throw ArgumentError("doublet lattice: panel " + std::to_string(j) + " (surface " + std::to_string(p.surface) +
                          ", strip " + std::to_string(p.strip) + ", chordwise " + std::to_string(p.chordwise) +
                          ") has zero area, chord or doublet-line length");
    Vector3d span = p.vortex_b - p.vortex_a;
    span.x() = 0.0;
    if (!(span.norm() > 1e-12 * len))
      throw ArgumentError("doublet lattice: panel " + std::to_string(j) +
                          " has a doublet line along the free stream (no span in the y-z plane)");
  }
}

namespace {
// The sending lines of panel j seen from receiver P (the panel's own and, with a symmetry plane,
// its mirror image, reversed so that the image's doublet line also runs inboard to outboard) and
// the steady (vortex-lattice) coefficient d0. Returns false when P lies on one of the lines.
struct SendingPanel {
  std::array<Line, 2> lines{};
  int n_line = 1;
  cd d0 = 0.0;
};
bool sending_panel(const geometry::Mesh& mesh, const geometry::Panel& pr, const geometry::Panel& ps, double beta,
                   SendingPanel& out) {
  const Vector3d P = pr.control_point;
  const double isign = mesh.symmetry == geometry::Symmetry::kSymmetric ? -1.0 : 1.0;
  out.lines[0] = Line{ps.vortex_a, ps.vortex_b, 1.0};
  out.n_line = 1;
  Vector3d v = horseshoe_velocity(P, ps.vortex_a, ps.vortex_b, Vector3d::UnitX(), beta);
  if (mesh.symmetry != geometry::Symmetry::kNone) {
    const Vector3d ma(ps.vortex_a.x(), -ps.vortex_a.y(), ps.vortex_a.z()),
        mb(ps.vortex_b.x(), -ps.vortex_b.y(), ps.vortex_b.z());
    v += isign * horseshoe_velocity(P, ma, mb, Vector3d::UnitX(), beta);
    out.lines[out.n_line++] = Line{mb, ma, -isign};
  }
  for (int l = 0; l < out.n_line; ++l)
    if (on_line(P, out.lines[l])) return false;
  out.d0 = 0.5 * ps.chord * pr.normal.dot(v);
  return true;
}

std::string on_line_error(int receiver, int sender) {
  return "doublet lattice: the control point of panel " + std::to_string(receiver) +
         " lies on the doublet line of panel " + std::to_string(sender) + " (or its image)";
}

std::vector<int> receiver_rows(const geometry::Mesh& mesh, const DlmOptions& options,
                               const std::vector<int>& receivers) {
  options.validate();
  check_doublet_lattice_mesh(mesh);
  const int n = mesh.n_panel();
  std::vector<int> rows = receivers;
  if (rows.empty())
    for (int i = 0; i < n; ++i) rows.push_back(i);
  for (int r : rows)
    if (r < 0 || r >= n) throw ArgumentError("doublet lattice: receiver index " + std::to_string(r) + " out of range");
  return rows;
}

// n_k matrices of m x n, uninitialised, with the huge-page hint before their first write.
std::vector<Eigen::MatrixXcd> allocate_set(int n_k, int m, int n) {
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(static_cast<std::size_t>(n_k));
  for (int f = 0; f < n_k; ++f) {
    out.emplace_back(m, n);
    advise_huge_pages(out.back().data(), static_cast<std::size_t>(out.back().size()) * sizeof(cd));
  }
  return out;
}

double receiver_dihedral(const geometry::Panel& pr) {
  return -std::atan2(pr.geometric_normal.y(), pr.geometric_normal.z());
}

// The general fill (any frequency type and kernel method), one pair at a time.
template <class Frequency>
std::vector<Eigen::MatrixXcd> fill(const geometry::Mesh& mesh, const std::vector<Frequency>& ks,
                                   const DlmOptions& options, const std::vector<int>& receivers) {
  const std::vector<int> rows = receiver_rows(mesh, options, receivers);
  const int n = mesh.n_panel();
  const int m = static_cast<int>(rows.size());
  const int n_k = static_cast<int>(ks.size());
  const double beta = std::sqrt(1.0 - options.mach * options.mach);
  const bool quartic = options.approximation == DlmOptions::Approximation::kQuartic;
  std::vector<Eigen::MatrixXcd> out = allocate_set(n_k, m, n);
  bool unsteady = false;
  for (const Frequency& k : ks) unsteady = unsteady || k != Frequency(0.0);
  std::string error;
#pragma omp parallel for schedule(dynamic, 4)
  for (int row = 0; row < m; ++row) {
    const geometry::Panel& pr = mesh.panels[rows[row]];
    const double gr = receiver_dihedral(pr), cgr = std::cos(gr), sgr = std::sin(gr);
    for (int j = 0; j < n; ++j) {
      SendingPanel sp;
      if (!sending_panel(mesh, pr, mesh.panels[j], beta, sp)) {
#pragma omp critical(brace_dlm_error)
        if (error.empty()) error = on_line_error(rows[row], j);
        continue;
      }
      std::array<PairGeometry, 2> geo;
      if (unsteady)
        for (int l = 0; l < sp.n_line; ++l)
          geo[l] = pair_geometry(pr.control_point, cgr, sgr, line_frame(sp.lines[l], quartic), mesh.panels[j].chord,
                                 options.mach, options.integrals);
      for (int f = 0; f < n_k; ++f) {
        cd d = sp.d0;
        if (ks[f] != Frequency(0.0)) {
          const Frequency s_over_u = ks[f] / options.reference_semichord;  // omega / U, or s / U
          KernelIntegrals method = options.integrals;
          if constexpr (!std::is_same_v<Frequency, double>)
            if (ks[f].real() < 0.0) method = options.decaying_integrals;
          for (int l = 0; l < sp.n_line; ++l) d += increment(geo[l], s_over_u, options.mach, method);
        }
        out[f](row, j) = d;
      }
    }
  }
  if (!error.empty()) throw ArgumentError(error);
  return out;
}

// One sending line of a receiving row in the batched fill. The fit of the samples (c = F f) and
// the closed-form integral of the fitted polynomial (sum_m c_m J_m) are linear and independent of
// the frequency, so the increment is a fixed real combination of the samples:
//   D_inc = factor [sum_q W1_q T1 (P1_q - K1s_q) + sum_q W2_q T2_q (P2_q - K2s_q)]
//         = sum_q (alpha_q P1_q + beta_q P2_q) - steady,
// W_q = sum_m J_m F_mq; per frequency 4 multiply-adds per sample instead of the fit and the
// binomial shift in complex arithmetic.
struct RowLine {
  int j = 0;
  int n_sample = 0;
  std::size_t first = 0;  // its first sample in the row's KernelSamples
  std::array<double, kMaxSamples> alpha{}, beta{};
  double steady = 0.0;
};

RowLine row_line(const PairGeometry& g, const LineFrame& frame, int j, std::size_t first) {
  RowLine r;
  r.j = j;
  r.n_sample = g.n_sample;
  r.first = first;
  const auto& F = frame.F;  // F[q] = the fit's coefficients of the q-th unit sample
  auto weights = [&](const std::array<double, 5>& integrals, std::array<double, kMaxSamples>& w) {
    const std::array<double, 5> J = eta_moments(integrals, g.yb);
    for (int q = 0; q < g.n_sample; ++q) {
      double s = 0.0;
      for (int m = 0; m < 5; ++m) s += J[m] * F[q][m];
      w[q] = s;
    }
  };
  std::array<double, kMaxSamples> w1{}, w2{};
  weights(g.integrals.planar, w1);
  if (!g.integrals.coplanar) weights(g.integrals.nonplanar, w2);
  for (int q = 0; q < g.n_sample; ++q) {
    r.alpha[q] = g.factor * w1[q] * g.T1;
    r.beta[q] = g.factor * w2[q] * g.t2[q];
    r.steady += r.alpha[q] * g.k1_steady[q] + r.beta[q] * g.k2_steady[q];
  }
  return r;
}

// The frequency-domain fill with the batched kernel (aero/detail/kernel_batch.hpp): per receiving
// row, the samples of every sending line are prepared once, then each reduced frequency is one
// SIMD pass over the row's samples followed by the fit and closed-form integral of each line.
std::vector<Eigen::MatrixXcd> fill_batched(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                           const DlmOptions& options, const std::vector<int>& receivers) {
  const std::vector<int> rows = receiver_rows(mesh, options, receivers);
  const int n = mesh.n_panel();
  const int m = static_cast<int>(rows.size());
  const int n_k = static_cast<int>(ks.size());
  const double beta = std::sqrt(1.0 - options.mach * options.mach);
  const bool quartic = options.approximation == DlmOptions::Approximation::kQuartic;
  std::vector<Eigen::MatrixXcd> out = allocate_set(n_k, m, n);
  // the sending lines' frames, once per panel (its own line and its image)
  std::vector<std::array<LineFrame, 2>> frames(static_cast<std::size_t>(n));
  {
    const geometry::Panel& any = mesh.panels[rows.front()];
    for (int j = 0; j < n; ++j) {
      SendingPanel sp;
      sending_panel(mesh, any, mesh.panels[j], beta, sp);
      for (int l = 0; l < sp.n_line; ++l) frames[j][l] = line_frame(sp.lines[l], quartic);
    }
  }
  std::string error;
#pragma omp parallel
  {
    struct Pending {
      int j, l;
      std::size_t first;
    };
    std::vector<RowLine> lines;
    std::vector<PairGeometry> geos;
    std::vector<Pending> pending;
    std::vector<cd> d0(n), acc(n);
    detail::KernelSamples samples;
    std::vector<double> p1r, p1i;  // the weighted samples, real and imaginary parts
    // Rows in tiles of kTile: a tile's entries of each column are contiguous in the column-major
    // output, so it is written column by column instead of one strided entry per row.
    constexpr int kTile = 16, kBlock = 256;
    std::vector<cd> tile(static_cast<std::size_t>(n_k) * kTile * static_cast<std::size_t>(n));
#pragma omp for schedule(dynamic, 1)
    for (int row0 = 0; row0 < m; row0 += kTile) {
      const int rows_here = std::min(kTile, m - row0);
      for (int t = 0; t < rows_here; ++t) {
        const int row = row0 + t;
        const geometry::Panel& pr = mesh.panels[rows[row]];
        const double gr = receiver_dihedral(pr), cgr = std::cos(gr), sgr = std::sin(gr);
        // the sending panels in blocks of kBlock, so that a block's samples (~350 kB) stay in cache
        for (int j0 = 0; j0 < n; j0 += kBlock) {
          const int j1 = std::min(n, j0 + kBlock);
          lines.clear();
          geos.clear();
          pending.clear();
          samples.clear();
          for (int j = j0; j < j1; ++j) {
            SendingPanel sp;
            d0[j] = 0.0;
            if (!sending_panel(mesh, pr, mesh.panels[j], beta, sp)) {
#pragma omp critical(brace_dlm_error)
              if (error.empty()) error = on_line_error(rows[row], j);
              continue;
            }
            d0[j] = sp.d0;
            for (int l = 0; l < sp.n_line; ++l) {
              geos.push_back(pair_geometry(pr.control_point, cgr, sgr, frames[j][l], mesh.panels[j].chord, options.mach,
                                           options.integrals, false));
              const PairGeometry& g = geos.back();
              pending.push_back({j, l, samples.size()});
              for (int q = 0; q < g.n_sample; ++q) samples.add(g.x0[q], g.y0[q], g.z0[q]);
            }
          }
          samples.prepare(options.mach);
          for (std::size_t k = 0; k < pending.size(); ++k) {
            PairGeometry& g = geos[k];
            const Pending& pd = pending[k];
            for (int q = 0; q < g.n_sample; ++q) {
              g.k1_steady[q] = samples.k1s_[pd.first + static_cast<std::size_t>(q)];
              g.k2_steady[q] = samples.k2s_[pd.first + static_cast<std::size_t>(q)];
            }
            lines.push_back(row_line(g, frames[pd.j][pd.l], pd.j, pd.first));
            for (int q = 0; q < g.n_sample; ++q)
              samples.set_weights(pd.first + static_cast<std::size_t>(q), lines.back().alpha[q], lines.back().beta[q]);
          }
          const std::size_t n_s = samples.size();
          p1r.resize(n_s);
          p1i.resize(n_s);
          for (int f = 0; f < n_k; ++f) {
            std::copy(d0.begin() + j0, d0.begin() + j1, acc.begin() + j0);
            if (ks[f] != 0.0) {
              samples.evaluate_weighted(ks[f] / options.reference_semichord, options.integrals, p1r.data(), p1i.data());
              for (const RowLine& rl : lines) {
                double re = -rl.steady, im = 0.0;
                for (int q = 0; q < rl.n_sample; ++q) {
                  re += p1r[rl.first + static_cast<std::size_t>(q)];
                  im += p1i[rl.first + static_cast<std::size_t>(q)];
                }
                acc[rl.j] += cd(re, im);
              }
            }
            cd* dst = tile.data() + static_cast<std::size_t>(f) * kTile * n;
            for (int j = j0; j < j1; ++j) dst[static_cast<std::size_t>(j) * kTile + t] = acc[j];
          }
        }
      }
      for (int f = 0; f < n_k; ++f) {
        const cd* src = tile.data() + static_cast<std::size_t>(f) * kTile * n;
        for (int j = 0; j < n; ++j)
          for (int t = 0; t < rows_here; ++t) out[f](row0 + t, j) = src[static_cast<std::size_t>(j) * kTile + t];
      }
    }
  }
  if (!error.empty()) throw ArgumentError(error);
  return out;
}

}  // namespace

std::vector<Eigen::MatrixXcd> doublet_lattice_aic_set(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                                      const DlmOptions& options, const std::vector<int>& receivers) {
  for (double k : ks)
    if (!(k >= 0.0) || !std::isfinite(k))
      throw ArgumentError("doublet lattice: reduced frequency " + std::to_string(k) + " must be finite and >= 0");
  const bool unsteady = std::any_of(ks.begin(), ks.end(), [](double k) { return k != 0.0; });
  if (unsteady && options.simd && detail::kernel_batch_supports(options.integrals))
    return fill_batched(mesh, ks, options, receivers);
  return fill(mesh, ks, options, receivers);
}

std::vector<Eigen::MatrixXcd> doublet_lattice_aic_laplace(const geometry::Mesh& mesh,
                                                          const std::vector<std::complex<double>>& ps,
                                                          const DlmOptions& options,
                                                          const std::vector<int>& receivers) {
  for (const cd& p : ps)
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag()))
      throw ArgumentError("doublet lattice: the complex reduced frequency must be finite");
  if (options.decaying_integrals == KernelIntegrals::kQuadrature)
    for (const cd& p : ps)
      if (p.real() < 0.0)
        throw ArgumentError("doublet lattice: p = (" + std::to_string(p.real()) + ", " + std::to_string(p.imag()) +
                            ") has Re p < 0, where the kernel's defining integral diverges; kQuadrature cannot "
                            "continue it (DlmOptions.decaying_integrals: use kSeries)");
  std::vector<cd> s_hat;  // the kernel takes s/U = p/b: p itself is passed and divided by b inside
  for (const cd& p : ps) s_hat.push_back(p);
  return fill(mesh, s_hat, options, receivers);
}

Eigen::MatrixXcd doublet_lattice_aic(const geometry::Mesh& mesh, double k, const DlmOptions& options,
                                     const std::vector<int>& receivers) {
  return std::move(doublet_lattice_aic_set(mesh, {k}, options, receivers).front());
}

}  // namespace brace::aero
