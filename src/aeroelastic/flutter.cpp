#include "brace/aeroelastic/flutter.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "brace/aeroelastic/flutter_metrics.hpp"
#include "brace/core/error.hpp"

namespace brace::aeroelastic {

namespace {
using cd = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

VectorXcd normalised(const VectorXcd& v) {
  Eigen::Index i_max = 0;
  v.cwiseAbs().maxCoeff(&i_max);
  const cd a = v[i_max];
  if (std::abs(a) == 0.0) return v;
  const VectorXcd u = v / a;  // largest component 1 (real)
  return u / u.norm();
}

// Modal assurance criterion of two complex shapes.
double mac(const VectorXcd& a, const VectorXcd& b) {
  const double d = a.squaredNorm() * b.squaredNorm();
  return d == 0.0 ? 0.0 : std::norm(a.dot(b)) / d;
}

double density_at(const FlutterOptions& o, std::size_t i) {
  return o.densities.size() == 1 ? o.densities[0] : o.densities[i];
}

// Modal structural damping g_i at the natural frequencies.
VectorXd modal_g(const ModalStructure& s) {
  const VectorXd w = s.natural_frequencies();
  VectorXd g(w.size());
  for (Eigen::Index i = 0; i < w.size(); ++i) g[i] = s.structural_damping.at(w[i] / kTwoPi);
  return g;
}

MatrixXd viscous(const ModalStructure& s) {
  MatrixXd B = s.damping.size() == 0 ? MatrixXd::Zero(s.n_mode(), s.n_mode()) : s.damping;
  if (!s.structural_damping.g.empty()) {  // KDAMP = 1: B_ii += g omega_i M_ii
    const VectorXd g = modal_g(s), w = s.natural_frequencies();
    for (int i = 0; i < s.n_mode(); ++i) B(i, i) += g[i] * w[i] * s.mass(i, i);
  }
  return B;
}

// Damping of a root p at airspeed V: g = 2 gamma for an oscillatory root, MSC's
// 2 p b / (V ln 2) for a real one.
double damping_of(cd p, double V, double b, bool real_root) {
  if (real_root) return 2.0 * p.real() * b / (V * std::log(2.0));
  return 2.0 * p.real() / std::abs(p.imag());
}

// Eigenvalues and right eigenvectors (first n components) of a real state matrix.
struct Roots {
  VectorXcd values;
  MatrixXcd shapes;  // n x (number of roots)
};

Roots state_roots(const MatrixXd& A, int n) {
  Eigen::EigenSolver<MatrixXd> es(A, true);
  Roots r;
  r.values = es.eigenvalues();
  r.shapes = es.eigenvectors().topRows(n);
  return r;
}

// The root that continues a branch: Im >= 0, not among `taken`, minimising the relative
// distance to `guess` plus (when the previous shape is known) 1 - MAC with it, so that
// branches keep their identity where their frequencies cross. -1 when none.
int nearest_root(const Roots& r, cd guess, const std::vector<cd>& taken, const VectorXcd* prev_shape = nullptr) {
  int best = -1;
  double best_d = 1e300;
  const double scale = std::max(std::abs(guess), 1e-12);
  for (Eigen::Index j = 0; j < r.values.size(); ++j) {
    const cd p = r.values[j];
    if (p.imag() < -1e-12 * std::max(1.0, std::abs(p))) continue;
    bool used = false;
    for (const cd& t : taken) used = used || std::abs(t - p) <= 1e-9 * std::max(scale, std::abs(p));
    if (used) continue;
    double d = std::abs(p - guess) / scale;
    if (prev_shape != nullptr && prev_shape->size() == r.shapes.rows()) d += 1.0 - mac(*prev_shape, r.shapes.col(j));
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(j);
    }
  }
  return best;
}

// When a branch's complex pair has just split into two real roots (the oscillation of a mode
// turned aperiodic), the branch continues with the less stable of the two, the root whose
// crossing of p = 0 is divergence (NASTRAN's PK prints that one too). `pick` is the root the
// distance rule chose; the partner is an untaken real root no farther from the guess than
// three times it, with a larger real part.
int least_stable_real(const Roots& r, int pick, cd guess, const std::vector<cd>& taken) {
  if (pick < 0) return pick;
  auto is_real = [](cd p) { return std::abs(p.imag()) <= 1e-9 * std::max(std::abs(p), 1e-12); };
  const cd p0 = r.values[pick];
  if (!is_real(p0)) return pick;
  const double reach = 3.0 * std::abs(p0 - guess) + 1e-12 * std::max(1.0, std::abs(guess));
  int best = pick;
  for (Eigen::Index j = 0; j < r.values.size(); ++j) {
    const cd p = r.values[j];
    if (!is_real(p) || p.real() <= r.values[best].real() || std::abs(p - guess) > reach) continue;
    bool used = false;
    for (const cd& t : taken) used = used || std::abs(t - p) <= 1e-9 * std::max(1.0, std::abs(p));
    if (!used) best = static_cast<int>(j);
  }
  return best;
}

// One PK root at one flight condition: the root, the state matrix's roots at its k, and how
// the matching iteration ended.
struct PkRoot {
  Roots roots;    // of the last state matrix
  int pick = -1;  // index of the root in `roots`; -1 when no root continues the branch
  cd p;           // the root [1/s]
  bool converged = false;
  bool extrapolated = false;
  int iterations = 0;
};

// Whether two roots of a velocity are one eigenvalue claimed by two branches: close to each
// other (relative `tol`), and each one's nearest eigenvalue of the other's state matrix is the
// other's own pick (two distinct eigenvalues that happen to be close, as a double root split
// by rounding, are each other's second-nearest).
bool same_root(const PkRoot& a, const PkRoot& c, double tol) {
  if (a.pick < 0 || c.pick < 0) return false;
  const double scale = std::max({std::abs(a.p), std::abs(c.p), 1e-300});
  if (std::abs(a.p - c.p) > tol * scale) return false;
  const int ja = nearest_root(a.roots, c.p, {}), jc = nearest_root(c.roots, a.p, {});
  return ja == a.pick && jc == c.pick;
}

// two PK roots closer than this (relative) may be one eigenvalue claimed twice
double coincide_tol_of(double tolerance) { return std::clamp(1e3 * tolerance, 1e-5, 1e-2); }

// ------------------------------------------------------------------------------------ PK
FlutterResult solve_pk(const ModalStructure& s, const GafTable& gaf, const FlutterOptions& o, int n_track) {
  FlutterResult res;
  const int n = s.n_mode();
  const double b = gaf.reference_semichord;
  const MatrixXd B = viscous(s);
  const MatrixXd Minv = s.mass.inverse();
  const VectorXd w0 = s.natural_frequencies();
  // Q^I / k at k -> 0: the slope of the table's first interval (the linear interpolant's limit)
  const double k_small = 1e-6 * std::max(gaf.k.back(), 1.0);
  // The state matrix of [M p^2 + (B - rho b V Q^I(k)/(2k)) p + (K - q Q^R(k))] u = 0 at k.
  // Below the first tabulated k > 0 (real and nearly real roots), Q^R and Q^I / k are held at
  // their values there. Q^I vanishes like k at k = 0, so extrapolating it linearly would divide
  // its intercept by a tiny k; and Q^R has an infinite slope at k = 0 (the k ln k terms of the
  // lift deficiency), so a linear extrapolation shifts it by more than the O(k_min) of holding
  // it, and breaks the consistency of the quasi-steady lift of plunge rate (Q^I/k) and of pitch
  // (Q^R) that keeps the kinematic zero roots of a free-free model at zero.
  auto effective = [&](double k, double V, double rho, double q, bool* ext, MatrixXd& Beff, MatrixXd& Keff) {
    const bool below = gaf.k.front() > 0.0 && k < gaf.k.front();
    const double k_eval = below ? gaf.k.front() : std::max(k, k_small);
    const MatrixXcd Q = gaf.at(k_eval, ext);
    Beff = B - (0.5 * rho * b * V / k_eval) * Q.imag();
    Keff = s.stiffness - q * Q.real();
  };
  auto roots_at = [&](double k, double V, double rho, double q, bool* ext) {
    MatrixXd Beff, Keff;
    effective(k, V, rho, q, ext, Beff, Keff);
    MatrixXd A = MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Minv * Keff;
    A.bottomRightCorner(n, n) = -Minv * Beff;
    return state_roots(A, n);
  };
  // NASTRAN's PK for one root: from the start p, iterate k = Im(p) b / V, p = the root of the
  // state matrix at k that continues the branch (nearest the last iterate, not among `taken`),
  // until k converges.
  auto iterate = [&](cd p, double V, double rho, double q, const std::vector<cd>& taken, const VectorXcd* prev,
                     bool oscillatory) {
    PkRoot out;
    double k_prev = std::abs(p.imag()) * b / V;
    int it = 0;
    for (it = 1; it <= o.max_iterations; ++it) {
      const double k = std::abs(p.imag()) * b / V;
      bool ext = false;
      out.roots = roots_at(k, V, rho, q, &ext);
      out.extrapolated = ext;
      out.pick = nearest_root(out.roots, p, taken, prev);
      if (out.pick < 0) break;
      if (oscillatory) out.pick = least_stable_real(out.roots, out.pick, p, taken);
      p = out.roots.values[out.pick];
      const double k_new = std::abs(p.imag()) * b / V;
      if (std::abs(k_new - k_prev) <= o.tolerance * std::max(k_new, 1e-3) && it > 1) {
        out.converged = true;
        break;
      }
      // a root that has become real stays at k = 0: one more pass confirms it
      if (k_new == 0.0 && k_prev == 0.0) {
        out.converged = true;
        break;
      }
      k_prev = k_new;
    }
    out.p = p;
    out.iterations = std::min(it, o.max_iterations);
    return out;
  };
  // The continuation (FlutterOptions::pk_continuation): from the start p and the branch's
  // previous shape u0, Newton steps x = T(p)^-1 T'(p) u, p <- p - 1/(c^H x), u <- x/(c^H x)
  // (c = u0, c^H u = 1) with T(p) = M p^2 + B_eff(k) p + K_eff(k) at k = |Im p| b / V of the
  // step. Converged when the step is below 1e-12 |p| and k agrees with the last to the
  // tolerance. False (the caller falls back) when it does not converge or the root is not
  // plainly this branch's.
  const MatrixXcd Mc = s.mass.cast<cd>();
  auto continue_root = [&](cd p, const VectorXcd& u0, double V, double rho, double q, const std::vector<cd>& taken,
                           PkRoot& out) {
    if (u0.size() != n || !(p.imag() > 0.0)) return false;
    const cd cn = u0.squaredNorm();
    VectorXcd u = u0 / cn;  // u0^H u = 1
    const cd start = p;
    double k_last = std::abs(p.imag()) * b / V;
    bool ext_any = false, converged = false;
    int it = 0;
    MatrixXd Beff, Keff;
    for (it = 1; it <= o.max_iterations; ++it) {
      const double k = std::abs(p.imag()) * b / V;
      bool ext = false;
      effective(k, V, rho, q, &ext, Beff, Keff);
      ext_any = ext;
      const MatrixXcd T = (p * p) * Mc + p * Beff.cast<cd>() + Keff.cast<cd>();
      const VectorXcd rhs = ((2.0 * p) * Mc + Beff.cast<cd>()) * u;
      const VectorXcd x = T.partialPivLu().solve(rhs);
      const cd denom = u0.dot(x);  // u0^H x
      if (!x.allFinite() || !(std::abs(denom) > 0.0) || !std::isfinite(std::abs(denom))) return false;
      const cd step = 1.0 / denom;
      p -= step;
      u = x / denom;
      const double k_new = std::abs(p.imag()) * b / V;
      if (std::abs(step) <= 1e-12 * std::abs(p) && std::abs(k_new - k) <= o.tolerance * std::max(k_new, 1e-3) &&
          std::abs(k_new - k_last) <= o.tolerance * std::max(k_new, 1e-3)) {
        converged = true;
        break;
      }
      k_last = k;
    }
    if (!converged) return false;
    // plainly this branch's: oscillatory, near the start, the shape like the previous one,
    // and no other branch's root near it
    if (!(p.imag() > 1e-3 * std::abs(p))) return false;
    const double scale = std::max(std::abs(start), 1e-12);
    if (std::abs(p - start) / scale + (1.0 - mac(u0, u)) > 0.05) return false;
    for (const cd& t : taken)
      if (std::abs(t - p) <= coincide_tol_of(o.tolerance) * std::max(scale, std::abs(p))) return false;
    out.roots.values = VectorXcd::Constant(1, p);
    out.roots.shapes = u;
    out.pick = 0;
    out.p = p;
    out.converged = true;
    out.extrapolated = ext_any;
    out.iterations = it;
    return true;
  };
  std::vector<cd> guess(n_track), before(n_track);  // the last two converged roots of each branch
  std::vector<bool> has_before(n_track, false);
  std::vector<VectorXcd> prev_shape(n_track);
  for (int r = 0; r < n_track; ++r) guess[r] = cd(0.0, std::max(w0[r], 1e-9));
  // in-vacuo mode shapes: the identity of a branch at the first condition, where it has no
  // previous root (used only to decide which of two branches on one root moves)
  std::vector<VectorXcd> vacuum_shape(n_track);
  {
    const Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(0.5 * (s.stiffness + s.stiffness.transpose()),
                                                                0.5 * (s.mass + s.mass.transpose()));
    for (int r = 0; r < n_track; ++r) vacuum_shape[r] = es.eigenvectors().col(r).cast<cd>();
  }
  // rigid-body modes: no stiffness of their own (frequency below 1e-6 of the highest)
  std::vector<bool> rigid(n_track, false);
  for (int r = 0; r < n_track; ++r) rigid[r] = w0[r] <= 1e-6 * std::max(w0.maxCoeff(), 1e-300);
  std::vector<cd> rigid_entries;                     // the start roots of the rigid-body branches (first velocity)
  std::vector<bool> was_oscillatory(n_track, true);  // the branch's last root was complex
  res.branches.resize(n_track);
  for (int r = 0; r < n_track; ++r) res.branches[r].mode = r;
  int n_unconverged = 0, n_extrapolated = 0, n_moved = 0, n_shared = 0;
  std::ostringstream moved_first, shared_first;
  // two roots closer than this (relative) may be one eigenvalue claimed twice
  const double coincide_tol = coincide_tol_of(o.tolerance);
  for (std::size_t iv = 0; iv < o.velocities.size(); ++iv) {
    const double V = o.velocities[iv], rho = density_at(o, iv), q = 0.5 * rho * V * V;
    std::vector<cd> taken;
    std::vector<PkRoot> sol(n_track);
    std::vector<cd> start(n_track);
    std::vector<bool> local(n_track, false);  // solved by the continuation
    const std::vector<bool> oscillatory = was_oscillatory;  // as the condition began
    for (int r = 0; r < n_track; ++r) {
      // start from the linear extrapolation of the branch's last two roots (in the sweep
      // parameter, the condition index): fewer iterations than the last root alone
      cd p = guess[r];
      if (iv == 0 && rigid[r]) {
        // A rigid-body mode has no frequency of its own: as NASTRAN, the j-th rigid mode takes
        // the j-th root by increasing frequency of the system at k -> 0. Roots are counted per
        // degree of freedom: a complex pair is one entry, and so is a pair of real roots (the
        // less stable of the two stands for it), so that zero-frequency (kinematic) roots do
        // not crowd out an oscillatory rigid-body mode such as the short period.
        if (rigid_entries.empty()) {
          const double k0 = gaf.k.front() > 0.0 ? gaf.k.front() : k_small;
          const MatrixXcd Q0 = gaf.at(k0);
          const MatrixXd QI0 = Q0.imag() / k0;
          MatrixXd A = MatrixXd::Zero(2 * n, 2 * n);
          A.topRightCorner(n, n).setIdentity();
          A.bottomLeftCorner(n, n) = -Minv * (s.stiffness - q * Q0.real());
          A.bottomRightCorner(n, n) = -Minv * (B - 0.5 * rho * b * V * QI0);
          const Roots r0 = state_roots(A, n);
          std::vector<double> reals;
          std::vector<cd> complex;
          for (Eigen::Index j = 0; j < r0.values.size(); ++j) {
            const cd c = r0.values[j];
            if (std::abs(c.imag()) <= 1e-9 * std::max(std::abs(c), 1e-12))
              reals.push_back(c.real());
            else if (c.imag() > 0.0)
              complex.push_back(c);
          }
          std::sort(reals.begin(), reals.end(), std::greater<>());
          for (std::size_t j = 0; j < reals.size(); j += 2) rigid_entries.emplace_back(reals[j], 0.0);
          std::sort(complex.begin(), complex.end(), [](const cd& x, const cd& y) { return x.imag() < y.imag(); });
          rigid_entries.insert(rigid_entries.end(), complex.begin(), complex.end());
        }
        int j_rigid = 0;
        for (int q2 = 0; q2 < r; ++q2) j_rigid += rigid[q2] ? 1 : 0;
        if (j_rigid < static_cast<int>(rigid_entries.size())) p = rigid_entries[j_rigid];
      }
      if (has_before[r] && iv >= 2) {
        const cd extrapolated = 2.0 * guess[r] - before[r];
        if (extrapolated.imag() >= 0.0) p = extrapolated;
      }
      start[r] = p;
      local[r] = o.pk_continuation && iv >= 1 && oscillatory[r] && prev_shape[r].size() == n &&
                 continue_root(p, prev_shape[r], V, rho, q, taken, sol[r]);
      if (!local[r])
        sol[r] = iterate(p, V, rho, q, taken, prev_shape[r].size() ? &prev_shape[r] : nullptr, oscillatory[r]);
      if (sol[r].pick >= 0) taken.push_back(sol[r].p);
    }
    // A continued root near another branch's root: solved again by the state-matrix iteration,
    // whose whole spectrum the two-branches-on-one-root check below needs.
    for (int r = 0; r < n_track; ++r) {
      if (!local[r]) continue;
      bool near = false;
      for (int c = 0; c < n_track && !near; ++c)
        near = c != r && sol[c].pick >= 0 &&
               std::abs(sol[c].p - sol[r].p) <= coincide_tol * std::max({std::abs(sol[r].p), std::abs(sol[c].p), 1e-300});
      if (!near) continue;
      std::vector<cd> others;
      for (int c = 0; c < r; ++c)
        if (sol[c].pick >= 0) others.push_back(sol[c].p);
      sol[r] = iterate(start[r], V, rho, q, others, &prev_shape[r], oscillatory[r]);
      local[r] = false;
    }
    // Two branches on one root: the matching iteration of each finds a fixed point of its own
    // k(p), and from two starts nearer the same root both may reach it (a mode lost, silently).
    // NASTRAN-95 cannot do this: its PK takes root j as the j-th eigenvalue by frequency at
    // every trial k (mis/fa1pke.f, "ROOT ACCEPTANCE"); brace's branches are continued from the
    // previous condition instead, so that crossing frequencies keep their identity, and the
    // distinctness is restored here. The branch whose start and shape (in-vacuo mode at the
    // first condition) are farther from the shared root moves: it is re-solved from the
    // nearest eigenvalue at that root's k that no other branch claims. One that still lands on
    // a claimed root is flagged converged = false, with a note.
    std::vector<bool> unresolved(n_track, false);
    auto claim_distance = [&](int r) {
      const VectorXcd& ref = prev_shape[r].size() ? prev_shape[r] : vacuum_shape[r];
      double d = std::abs(sol[r].p - start[r]) / std::max(std::abs(start[r]), 1e-12);
      if (ref.size() == sol[r].roots.shapes.rows()) d += 1.0 - mac(ref, sol[r].roots.shapes.col(sol[r].pick));
      return d;
    };
    auto duplicate_of = [&](int r) {
      for (int c = 0; c < n_track; ++c)
        if (c != r && !unresolved[c] && same_root(sol[r], sol[c], coincide_tol)) return c;
      return -1;
    };
    for (int pass = 0; pass < n_track; ++pass) {
      int a = -1, c = -1;
      for (int i = 0; i < n_track && a < 0; ++i) {
        if (unresolved[i]) continue;
        for (int j = i + 1; j < n_track; ++j)
          if (!unresolved[j] && same_root(sol[i], sol[j], coincide_tol)) {
            a = i;
            c = j;
            break;
          }
      }
      if (a < 0) break;
      const int mover = claim_distance(c) >= claim_distance(a) ? c : a, keeper = mover == c ? a : c;
      // the eigenvalues at the shared root's k that other branches claim
      const Roots& here = sol[mover].roots;
      std::vector<cd> claimed, others;
      for (int i = 0; i < n_track; ++i) {
        if (i == mover || sol[i].pick < 0) continue;
        others.push_back(sol[i].p);
        const int j = nearest_root(here, sol[i].p, {});
        if (j >= 0) claimed.push_back(here.values[j]);
      }
      const VectorXcd* prev = prev_shape[mover].size() ? &prev_shape[mover] : nullptr;
      const int j0 = nearest_root(here, start[mover], claimed, prev != nullptr ? prev : &vacuum_shape[mover]);
      PkRoot again;
      if (j0 >= 0) again = iterate(here.values[j0], V, rho, q, others, prev, oscillatory[mover]);
      const PkRoot old = sol[mover];
      if (again.pick >= 0) sol[mover] = again;
      if (again.pick < 0 || duplicate_of(mover) >= 0) {
        sol[mover] = old;
        unresolved[mover] = true;
        if (n_shared++ == 0)
          shared_first << " (first: branches " << keeper + 1 << " and " << mover + 1 << " at V = " << V << " m/s)";
      } else if (n_moved++ == 0) {
        moved_first << " (first: branch " << mover + 1 << " off branch " << keeper + 1 << "'s root at V = " << V
                    << " m/s)";
      }
    }
    for (int r = 0; r < n_track; ++r) {
      const PkRoot& sr = sol[r];
      FlutterPoint pt;
      pt.velocity = V;
      pt.density = rho;
      pt.eas = V * std::sqrt(rho / o.reference_density);
      pt.extrapolated = sr.extrapolated;
      if (sr.pick < 0) {
        pt.converged = false;
        ++n_unconverged;
        res.branches[r].points.push_back(pt);
        continue;
      }
      const cd p = sr.p;
      pt.p = p;
      pt.iterations = sr.iterations;
      pt.converged = sr.converged && !unresolved[r];
      if (!sr.converged) ++n_unconverged;
      if (pt.extrapolated) ++n_extrapolated;
      pt.real_root = std::abs(p.imag()) <= 1e-9 * std::max(std::abs(p), 1e-12);
      pt.reduced_frequency = pt.real_root ? 0.0 : std::abs(p.imag()) * b / V;
      pt.frequency_hz = pt.real_root ? 0.0 : std::abs(p.imag()) / kTwoPi;
      pt.damping_g = damping_of(p, V, b, pt.real_root);
      pt.shape = normalised(sr.roots.shapes.col(sr.pick));
      res.branches[r].points.push_back(pt);
      if (unresolved[r]) {
        // the branch continues from its own last root, not from the one it shares
        has_before[r] = false;
        continue;
      }
      was_oscillatory[r] = !pt.real_root;
      before[r] = guess[r];
      has_before[r] = iv >= 1;
      guess[r] = p;
      prev_shape[r] = pt.shape;
    }
  }
  if (n_unconverged > 0)
    res.notes.push_back(std::to_string(n_unconverged) + " PK root(s) did not converge in " +
                        std::to_string(o.max_iterations) + " iterations (flagged converged = false)");
  if (n_moved > 0)
    res.notes.push_back(std::to_string(n_moved) +
                        " PK root(s) had converged onto another branch's root and were re-solved from the nearest "
                        "unclaimed root at that k" +
                        moved_first.str());
  if (n_shared > 0)
    res.notes.push_back(std::to_string(n_shared) +
                        " PK root(s) stayed on another branch's root (a mode may be lost there; flagged converged = "
                        "false)" +
                        shared_first.str());
  if (n_extrapolated > 0)
    res.notes.push_back(std::to_string(n_extrapolated) +
                        " root(s) needed Q(k) outside the tabulated reduced frequencies: linearly extrapolated, as "
                        "NASTRAN does");
  res.status = n_unconverged + n_shared > 0 ? Status::kNotConverged : Status::kSuccess;
  return res;
}

// ------------------------------------------------------------------------------ K and KE
FlutterResult solve_k(const ModalStructure& s, const GafTable& gaf, const FlutterOptions& o, int n_track, bool ke) {
  FlutterResult res;
  const int n = s.n_mode();
  const double b = gaf.reference_semichord;
  std::vector<double> ks = o.reduced_frequencies;
  if (ks.empty())
    for (double k : gaf.k)
      if (k > 0.0) ks.push_back(k);
  std::sort(ks.begin(), ks.end(), std::greater<>());  // high k = low speed first
  const double rho = o.densities.front();
  MatrixXcd Kg = s.stiffness.cast<cd>();
  if (!s.structural_damping.g.empty()) {
    const VectorXd g = modal_g(s);
    for (int i = 0; i < n; ++i) Kg(i, i) *= cd(1.0, g[i]);
  }
  const Eigen::PartialPivLU<MatrixXcd> lu(Kg);
  if (std::abs(lu.determinant()) == 0.0 || !std::isfinite(std::abs(lu.determinant())))
    throw ArgumentError("flutter (K method): the generalized stiffness is singular (rigid-body modes need PK)");
  res.branches.resize(n_track);
  for (int r = 0; r < n_track; ++r) res.branches[r].mode = r;
  std::vector<VectorXcd> prev(n_track);
  int n_extrapolated = 0;
  for (std::size_t ik = 0; ik < ks.size(); ++ik) {
    const double k = ks[ik];
    bool ext = false;
    const MatrixXcd Q = gaf.at(k, &ext);
    if (ext) ++n_extrapolated;
    const MatrixXcd A = s.mass.cast<cd>() + (0.5 * rho * (b / k) * (b / k)) * Q;
    Eigen::ComplexEigenSolver<MatrixXcd> es(lu.solve(A), true);
    const VectorXcd lam = es.eigenvalues();
    // physical roots: Re lambda > 0 (a real frequency)
    std::vector<int> idx;
    for (int j = 0; j < n; ++j)
      if (lam[j].real() > 0.0) idx.push_back(j);
    std::sort(idx.begin(), idx.end(), [&](int a, int c) { return lam[a].real() > lam[c].real(); });  // ascending omega
    std::vector<int> assign(n_track, -1);
    if (ke || ik == 0) {
      for (int r = 0; r < n_track && r < static_cast<int>(idx.size()); ++r) assign[r] = idx[r];
    } else {  // eigenvector correlation with the previous k, greedy on the largest MAC
      std::vector<bool> used(n, false);
      std::vector<std::tuple<double, int, int>> pairs;
      for (int r = 0; r < n_track; ++r)
        for (int j : idx) pairs.emplace_back(prev[r].size() ? mac(prev[r], es.eigenvectors().col(j)) : 0.0, r, j);
      std::sort(pairs.begin(), pairs.end(),
                [](const auto& a, const auto& c) { return std::get<0>(a) > std::get<0>(c); });
      for (const auto& [m, r, j] : pairs) {
        if (assign[r] >= 0 || used[j]) continue;
        assign[r] = j;
        used[j] = true;
      }
    }
    for (int r = 0; r < n_track; ++r) {
      if (assign[r] < 0) continue;
      const cd l = lam[assign[r]];
      FlutterPoint pt;
      const double omega = 1.0 / std::sqrt(l.real());
      pt.damping_g = l.imag() / l.real();
      pt.velocity = omega * b / k;
      pt.density = rho;
      pt.eas = pt.velocity * std::sqrt(rho / o.reference_density);
      pt.reduced_frequency = k;
      pt.frequency_hz = omega / kTwoPi;
      pt.p = cd(0.0, omega) * cd(1.0, 0.5 * pt.damping_g);
      pt.extrapolated = ext;
      pt.shape = normalised(es.eigenvectors().col(assign[r]));
      prev[r] = pt.shape;
      res.branches[r].points.push_back(pt);
    }
  }
  if (n_extrapolated > 0)
    res.notes.push_back(std::to_string(n_extrapolated) +
                        " reduced frequencies outside the table: Q(k) linearly extrapolated, as NASTRAN does");
  res.notes.push_back(
      "K-method: g is the artificial structural damping needed for harmonic motion; only g = 0 is physical");
  return res;
}

// ------------------------------------------------------------------------ p on Roger RFA
struct RogerFit {
  std::vector<double> lags;
  std::vector<MatrixXd> A;  // A0, A1, A2, A3.. (one per lag)
  double error = 0.0;       // max |fit - Q| / max |Q| over the table
};

RogerFit fit_roger(const GafTable& gaf, std::vector<double> lags) {
  RogerFit f;
  if (lags.empty()) {
    const int nl = 4;
    for (int j = 1; j <= nl; ++j) lags.push_back(1.7 * gaf.k.back() * std::pow(static_cast<double>(j) / (nl + 1), 2));
  }
  f.lags = lags;
  const int nb = 3 + static_cast<int>(lags.size());
  const int nk = static_cast<int>(gaf.k.size());
  auto basis = [&](double k) {
    Eigen::VectorXcd r(nb);
    const cd p(0.0, k);
    r[0] = 1.0;
    r[1] = p;
    r[2] = p * p;
    for (std::size_t j = 0; j < lags.size(); ++j) r[3 + static_cast<int>(j)] = p / (p + lags[j]);
    return r;
  };
  MatrixXd L(2 * nk, nb);
  for (int m = 0; m < nk; ++m) {
    const Eigen::VectorXcd r = basis(gaf.k[m]);
    L.row(2 * m) = r.real().transpose();
    L.row(2 * m + 1) = r.imag().transpose();
  }
  const int n = gaf.n_mode();
  MatrixXd rhs(2 * nk, n * n);
  for (int m = 0; m < nk; ++m)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        rhs(2 * m, i + n * j) = gaf.q[m](i, j).real();
        rhs(2 * m + 1, i + n * j) = gaf.q[m](i, j).imag();
      }
  const MatrixXd c = L.colPivHouseholderQr().solve(rhs);
  f.A.assign(nb, MatrixXd(n, n));
  for (int t = 0; t < nb; ++t)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) f.A[t](i, j) = c(t, i + n * j);
  double qmax = 0.0, emax = 0.0;
  for (int m = 0; m < nk; ++m) {
    const Eigen::VectorXcd r = basis(gaf.k[m]);
    MatrixXcd fit = MatrixXcd::Zero(n, n);
    for (int t = 0; t < nb; ++t) fit += r[t] * f.A[t].cast<cd>();
    qmax = std::max(qmax, gaf.q[m].cwiseAbs().maxCoeff());
    emax = std::max(emax, (fit - gaf.q[m]).cwiseAbs().maxCoeff());
  }
  f.error = qmax > 0.0 ? emax / qmax : 0.0;
  return f;
}

FlutterResult solve_p_rational(const ModalStructure& s, const GafTable& gaf, const FlutterOptions& o, int n_track) {
  FlutterResult res;
  const int n = s.n_mode();
  const double b = gaf.reference_semichord;
  const RogerFit fit = fit_roger(gaf, o.rational_lags);
  res.rational_fit_error = fit.error;
  const int nl = static_cast<int>(fit.lags.size());
  const MatrixXd B = viscous(s);
  const VectorXd w0 = s.natural_frequencies();
  std::vector<cd> guess(n_track);
  std::vector<VectorXcd> prev(n_track);
  for (int r = 0; r < n_track; ++r) guess[r] = cd(0.0, std::max(w0[r], 1e-9));
  res.branches.resize(n_track);
  for (int r = 0; r < n_track; ++r) res.branches[r].mode = r;
  const int ns = (2 + nl) * n;
  for (std::size_t iv = 0; iv < o.velocities.size(); ++iv) {
    const double V = o.velocities[iv], rho = density_at(o, iv), q = 0.5 * rho * V * V;
    const MatrixXd Mbar = s.mass - q * (b / V) * (b / V) * fit.A[2];
    const MatrixXd Bbar = B - q * (b / V) * fit.A[1];
    const MatrixXd Kbar = s.stiffness - q * fit.A[0];
    const Eigen::PartialPivLU<MatrixXd> mlu(Mbar);
    MatrixXd A = MatrixXd::Zero(ns, ns);
    A.block(0, n, n, n).setIdentity();
    A.block(n, 0, n, n) = -mlu.solve(Kbar);
    A.block(n, n, n, n) = -mlu.solve(Bbar);
    for (int j = 0; j < nl; ++j) {
      A.block(n, (2 + j) * n, n, n) = mlu.solve(q * fit.A[3 + j]);
      A.block((2 + j) * n, n, n, n).setIdentity();  // x_j' = u' - beta_j V/b x_j
      A.block((2 + j) * n, (2 + j) * n, n, n) = -(fit.lags[j] * V / b) * MatrixXd::Identity(n, n);
    }
    const Roots roots = state_roots(A, n);
    {
      // the largest real root of the whole system (divergence is a property of the system, not
      // of a tracked branch): lag roots are real and negative, -beta_j V / b
      double largest = -std::numeric_limits<double>::infinity();
      for (Eigen::Index j = 0; j < roots.values.size(); ++j)
        if (std::abs(roots.values[j].imag()) <= 1e-9 * std::max(std::abs(roots.values[j]), 1e-12))
          largest = std::max(largest, roots.values[j].real());
      res.largest_real_root.push_back(largest);
    }
    std::vector<cd> taken;
    for (int r = 0; r < n_track; ++r) {
      FlutterPoint pt;
      pt.velocity = V;
      pt.density = rho;
      pt.eas = V * std::sqrt(rho / o.reference_density);
      int pick = nearest_root(roots, guess[r], taken, prev[r].size() ? &prev[r] : nullptr);
      if (std::abs(guess[r].imag()) > 1e-9 * std::max(std::abs(guess[r]), 1e-12))
        pick = least_stable_real(roots, pick, guess[r], taken);
      if (pick < 0) {
        pt.converged = false;
        res.branches[r].points.push_back(pt);
        continue;
      }
      const cd p = roots.values[pick];
      pt.p = p;
      pt.real_root = std::abs(p.imag()) <= 1e-9 * std::max(std::abs(p), 1e-12);
      pt.reduced_frequency = pt.real_root ? 0.0 : std::abs(p.imag()) * b / V;
      pt.frequency_hz = pt.real_root ? 0.0 : std::abs(p.imag()) / kTwoPi;
      pt.damping_g = damping_of(p, V, b, pt.real_root);
      pt.extrapolated = pt.reduced_frequency > gaf.k.back();
      pt.shape = normalised(roots.shapes.col(pick));
      taken.push_back(p);
      guess[r] = p;
      prev[r] = pt.shape;
      res.branches[r].points.push_back(pt);
    }
  }
  std::ostringstream os;
  os << "p-method on a Roger approximation with " << nl << " lags: max fit error " << fit.error
     << " of max |Q| on the table";
  res.notes.push_back(os.str());
  return res;
}

struct MethodName {
  FlutterMethod method;
  const char* name;
  const char* display;
};
constexpr MethodName kMethodNames[] = {{FlutterMethod::kPK, "pk", "PK"},
                                       {FlutterMethod::kK, "k", "K"},
                                       {FlutterMethod::kKE, "ke", "KE"},
                                       {FlutterMethod::kPRational, "p", "p (Roger RFA)"}};
}  // namespace

void FlutterOptions::validate(int n_mode) const {
  const bool velocity_method = method == FlutterMethod::kPK || method == FlutterMethod::kPRational;
  if (velocity_method) {
    if (velocities.empty()) throw ArgumentError("FlutterOptions.velocities: at least one velocity is needed");
    for (std::size_t i = 0; i < velocities.size(); ++i) {
      if (!(velocities[i] > 0.0) || !std::isfinite(velocities[i]))
        throw ArgumentError("FlutterOptions.velocities[" + std::to_string(i) + "] = " + std::to_string(velocities[i]) +
                            " must be > 0");
      // one density: a velocity sweep, strictly increasing; one density per point: any path of
      // flight conditions (altitude sweep at constant Mach, matched points), no repeated point
      if (i > 0 && densities.size() <= 1 && !(velocities[i] > velocities[i - 1]))
        throw ArgumentError("FlutterOptions.velocities must be strictly increasing (entry " + std::to_string(i) + ": " +
                            std::to_string(velocities[i]) + " after " + std::to_string(velocities[i - 1]) + ")");
      if (i > 0 && densities.size() == velocities.size() && velocities[i] == velocities[i - 1] &&
          densities[i] == densities[i - 1])
        throw ArgumentError("FlutterOptions: flight condition " + std::to_string(i) + " repeats the previous one");
    }
    if (densities.size() != 1 && densities.size() != velocities.size())
      throw ArgumentError("FlutterOptions.densities: give one density or one per velocity (" +
                          std::to_string(velocities.size()) + "), not " + std::to_string(densities.size()));
  } else {
    if (densities.size() != 1) throw ArgumentError("FlutterOptions.densities: the K and KE methods take one density");
    for (double k : reduced_frequencies)
      if (!(k > 0.0) || !std::isfinite(k))
        throw ArgumentError("FlutterOptions.reduced_frequencies: " + std::to_string(k) + " must be > 0");
  }
  for (double r : densities)
    if (!(r > 0.0) || !std::isfinite(r))
      throw ArgumentError("FlutterOptions.densities: " + std::to_string(r) + " must be > 0");
  if (n_track_modes > n_mode)
    throw ArgumentError("FlutterOptions.n_track_modes = " + std::to_string(n_track_modes) + " but the model has " +
                        std::to_string(n_mode) + " modes");
  if (n_track_modes == 0 || n_track_modes < -1) throw ArgumentError("FlutterOptions.n_track_modes must be >= 1 or -1");
  if (max_iterations < 1) throw ArgumentError("FlutterOptions.max_iterations must be >= 1");
  if (!(tolerance > 0.0)) throw ArgumentError("FlutterOptions.tolerance must be > 0");
  for (double l : rational_lags)
    if (!(l > 0.0)) throw ArgumentError("FlutterOptions.rational_lags must be > 0");
  if (!(reference_density > 0.0)) throw ArgumentError("FlutterOptions.reference_density must be > 0");
}

std::vector<FlutterCrossing> find_crossings(const std::vector<FlutterBranch>& branches) {
  std::vector<FlutterCrossing> out;
  constexpr double kZero = 1e-10;
  auto sign = [](double g) { return g > kZero ? 1 : (g < -kZero ? -1 : 0); };
  for (std::size_t ib = 0; ib < branches.size(); ++ib) {
    std::vector<FlutterPoint> pts;
    for (const FlutterPoint& p : branches[ib].points)
      if (p.converged && std::isfinite(p.damping_g)) pts.push_back(p);
    // consecutive points in sweep order (velocity for PK and p, decreasing k for K and KE,
    // where V(k) along a branch need not be monotonic)
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const FlutterPoint &a = pts[i - 1], &c = pts[i];
      const int sa = sign(a.damping_g), sc = sign(c.damping_g);
      if (sa == sc || (sa == 0 && i > 1)) continue;
      if (!(sa < 0 && sc >= 0) && !(sa > 0 && sc <= 0)) continue;
      const double t = a.damping_g == c.damping_g ? 0.0 : -a.damping_g / (c.damping_g - a.damping_g);
      FlutterCrossing x;
      x.branch = static_cast<int>(ib);
      x.velocity = a.velocity + t * (c.velocity - a.velocity);
      x.eas = a.eas + t * (c.eas - a.eas);
      x.density = a.density + t * (c.density - a.density);
      x.frequency_hz = a.frequency_hz + t * (c.frequency_hz - a.frequency_hz);
      x.reduced_frequency = a.reduced_frequency + t * (c.reduced_frequency - a.reduced_frequency);
      if (sa < 0)
        x.kind = (a.real_root && c.real_root) ? FlutterCrossing::Kind::kDivergence : FlutterCrossing::Kind::kFlutter;
      else
        x.kind = FlutterCrossing::Kind::kRestabilises;
      out.push_back(x);
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& c) { return a.velocity < c.velocity; });
  return out;
}

const FlutterCrossing* FlutterResult::first_flutter() const {
  for (const FlutterCrossing& c : crossings)
    if (c.kind == FlutterCrossing::Kind::kFlutter) return &c;
  return nullptr;
}

std::string FlutterResult::report() const {
  std::ostringstream os;
  os << display_name(method) << ": ";
  // The headline is the first hard crossing; humps below it are named (flutter_metrics.hpp).
  const FlutterMetrics metrics = classify_crossings(*this);
  const ClassifiedCrossing* hard = metrics.first_hard();
  const FlutterCrossing* f = hard != nullptr ? &hard->crossing : nullptr;
  const FlutterCrossing* d = nullptr;
  for (const FlutterCrossing& c : crossings)
    if (c.kind == FlutterCrossing::Kind::kDivergence && d == nullptr) d = &c;
  bool any = false;
  if (f != nullptr) {
    os << "flutter on branch " << f->branch + 1 << " at V = " << f->velocity << " m/s (EAS " << f->eas
       << " m/s), f = " << f->frequency_hz << " Hz, k = " << f->reduced_frequency;
    any = true;
  }
  for (const ClassifiedCrossing& c : metrics.crossings) {
    const bool hump = c.kind == CrossingClass::kHump;
    if ((!hump && !c.extrapolated) || (f != nullptr && c.crossing.velocity > f->velocity)) continue;
    os << (any ? "; " : "") << (f == nullptr && !any ? "no hard flutter; " : "")
       << (hump ? "hump on branch " : "crossing on extrapolated Q(k) on branch ") << c.crossing.branch + 1
       << " at V = " << c.crossing.velocity << " m/s ";
    if (hump)
      os << "(peak g " << c.peak_damping << ")";
    else
      os << "(k = " << c.crossing.reduced_frequency << " outside the table: not a result)";
    any = true;
  }
  if (d != nullptr) {
    os << (any ? "; " : "") << "divergence on branch " << d->branch + 1 << " at V = " << d->velocity << " m/s";
    any = true;
  }
  if (!any) os << message;
  os << " [" << to_string(status) << "]";
  return os.str();
}

// The p-method's divergence from the largest real root of the system (it need not lie on a
// tracked branch: heavily damped roots of the rational model may wander between branches).
// A crossing of p = 0 upward between consecutive conditions is a divergence unless a branch
// already reports one there; skipped for free-free structures, whose kinematic zero roots
// hover about p = 0.
void add_system_divergence(FlutterResult& res, const ModalStructure& s, const FlutterOptions& o) {
  const auto& lr = res.largest_real_root;
  const Eigen::VectorXd w0 = s.natural_frequencies();
  if (w0.minCoeff() <= 1e-6 * std::max(w0.maxCoeff(), 1e-300)) return;
  for (std::size_t i = 1; i < lr.size() && i < o.velocities.size(); ++i) {
    if (!(std::isfinite(lr[i - 1]) && std::isfinite(lr[i]) && lr[i - 1] < 0.0 && lr[i] >= 0.0)) continue;
    const double t = -lr[i - 1] / (lr[i] - lr[i - 1]);
    const double v = o.velocities[i - 1] + t * (o.velocities[i] - o.velocities[i - 1]);
    bool known = false;
    for (const auto& c : res.crossings)
      known = known || (c.kind == FlutterCrossing::Kind::kDivergence &&
                        std::abs(c.velocity - v) <= 0.5 * std::abs(o.velocities[i] - o.velocities[i - 1]) + 1e-12);
    if (known) continue;
    FlutterCrossing c;
    c.kind = FlutterCrossing::Kind::kDivergence;
    // the branch whose root at the upper condition is nearest to the diverging real root
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < res.branches.size(); ++b) {
      if (res.branches[b].points.size() <= i || !res.branches[b].points[i].converged) continue;
      const double d = std::abs(res.branches[b].points[i].p - cd(lr[i], 0.0));
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(b);
      }
    }
    c.branch = best;
    c.velocity = v;
    const double rho0 = density_at(o, i - 1), rho1 = density_at(o, i);
    c.density = rho0 + t * (rho1 - rho0);
    c.eas = v * std::sqrt(c.density / o.reference_density);
    res.crossings.push_back(c);
    res.notes.push_back("divergence found from the system's largest real root (not on a tracked branch)");
  }
  std::sort(res.crossings.begin(), res.crossings.end(),
            [](const FlutterCrossing& a, const FlutterCrossing& b) { return a.velocity < b.velocity; });
}

FlutterResult solve_flutter(const ModalStructure& structure, const GafTable& gaf, const FlutterOptions& options) {
  structure.validate();
  gaf.validate();
  if (gaf.n_mode() != structure.n_mode())
    throw ArgumentError("flutter: the aerodynamic table has " + std::to_string(gaf.n_mode()) +
                        " modes, the structure " + std::to_string(structure.n_mode()));
  options.validate(structure.n_mode());
  const int n_track = options.n_track_modes < 0 ? structure.n_mode() : options.n_track_modes;
  FlutterResult res;
  switch (options.method) {
    case FlutterMethod::kPK:
      res = solve_pk(structure, gaf, options, n_track);
      break;
    case FlutterMethod::kK:
      res = solve_k(structure, gaf, options, n_track, false);
      break;
    case FlutterMethod::kKE:
      res = solve_k(structure, gaf, options, n_track, true);
      break;
    case FlutterMethod::kPRational:
      res = solve_p_rational(structure, gaf, options, n_track);
      break;
  }
  res.method = options.method;
  res.crossings = find_crossings(res.branches);
  if (options.method == FlutterMethod::kPRational) add_system_divergence(res, structure, options);
  if (res.crossings.empty()) {
    // the least-damped branch over the range
    int best = -1;
    double g_best = -1e300, v_best = 0.0;
    for (std::size_t ib = 0; ib < res.branches.size(); ++ib)
      for (const FlutterPoint& p : res.branches[ib].points)
        if (p.converged && p.damping_g > g_best) {
          g_best = p.damping_g;
          v_best = p.velocity;
          best = static_cast<int>(ib);
        }
    std::ostringstream os;
    os << "no flutter or divergence crossing in range";
    if (best >= 0) os << "; least damped: branch " << best + 1 << ", g = " << g_best << " at V = " << v_best << " m/s";
    res.message = os.str();
    if (res.status == Status::kSuccess) res.status = Status::kNoSolution;
  } else if (res.message.empty()) {
    res.message = std::to_string(res.crossings.size()) + " crossing(s)";
  }
  return res;
}

const char* to_string(FlutterMethod method) noexcept {
  for (const auto& m : kMethodNames)
    if (m.method == method) return m.name;
  return "?";
}

const char* display_name(FlutterMethod method) noexcept {
  for (const auto& m : kMethodNames)
    if (m.method == method) return m.display;
  return "?";
}

std::optional<FlutterMethod> parse_flutter_method(std::string_view name) noexcept {
  for (const auto& m : kMethodNames)
    if (name == m.name) return m.method;
  return std::nullopt;
}

std::string flutter_method_names() {
  std::string s;
  const std::size_t n = std::size(kMethodNames);
  for (std::size_t i = 0; i < n; ++i) s += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + kMethodNames[i].name;
  return s;
}

const char* to_string(FlutterCrossing::Kind kind) noexcept {
  switch (kind) {
    case FlutterCrossing::Kind::kFlutter:
      return "flutter";
    case FlutterCrossing::Kind::kRestabilises:
      return "restabilises";
    case FlutterCrossing::Kind::kDivergence:
      return "divergence";
  }
  return "?";
}

}  // namespace brace::aeroelastic
