// Flutter solvers (aeroelastic/flutter.hpp) on the Theodorsen typical section: limits,
// agreement between methods, invariances, the divergence closed form and the errors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "brace/aeroelastic/flutter.hpp"
#include "brace/core/error.hpp"
#include "support/typical_section.hpp"

using namespace brace;
using aeroelastic::FlutterMethod;
using test_support::linspace;
using test_support::TypicalSection;

namespace {
aeroelastic::FlutterOptions pk_options(const std::vector<double>& v, double rho) {
  aeroelastic::FlutterOptions o;
  o.method = FlutterMethod::kPK;
  o.velocities = v;
  o.densities = {rho};
  return o;
}
}  // namespace

TEST(Flutter, VanishingAirloadsGiveTheStructuralFrequencies) {
  // q -> 0 (and the apparent mass rho pi b^2 with it): the roots are the in-vacuo modes, with
  // zero damping. (V -> 0 at finite density keeps the apparent mass: not the same limit.)
  TypicalSection ts;
  const auto s = ts.structure();
  const auto gaf = ts.table(linspace(0.0, 4.0, 201));
  const auto r = aeroelastic::solve_flutter(s, gaf, pk_options({0.5}, 1e-12));
  const Eigen::VectorXd w = s.natural_frequencies();
  for (int i = 0; i < 2; ++i) {
    std::printf("branch %d: %.10f Hz vs structure %.10f Hz\n", i, r.branches[i].points[0].frequency_hz,
                w[i] / (2 * std::numbers::pi));
    EXPECT_NEAR(r.branches[i].points[0].frequency_hz * 2 * std::numbers::pi, w[i], 1e-9 * w[i]);
    EXPECT_NEAR(r.branches[i].points[0].damping_g, 0.0, 1e-9);
  }
}

TEST(Flutter, PkKAndRationalAgreeAtTheCrossing) {
  // At g = 0 all three solve the same harmonic problem: the flutter speed and frequency agree
  // to the resolution of the velocity grid / table interpolation.
  TypicalSection ts;
  const auto s = ts.structure();
  const auto gaf = ts.table(linspace(0.0, 3.0, 301));
  const auto pk = aeroelastic::solve_flutter(s, gaf, pk_options(linspace(0.05, 3.0, 300), ts.rho));
  ASSERT_NE(pk.first_flutter(), nullptr) << pk.report();
  aeroelastic::FlutterOptions ko;
  ko.method = FlutterMethod::kK;
  ko.densities = {ts.rho};
  ko.reduced_frequencies = linspace(0.05, 3.0, 600);
  const auto k = aeroelastic::solve_flutter(s, gaf, ko);
  ASSERT_NE(k.first_flutter(), nullptr) << k.report();
  auto po = pk_options(linspace(0.05, 3.0, 300), ts.rho);
  po.method = FlutterMethod::kPRational;
  const auto pr = aeroelastic::solve_flutter(s, gaf, po);
  ASSERT_NE(pr.first_flutter(), nullptr) << pr.report();
  const double vpk = pk.first_flutter()->velocity, vk = k.first_flutter()->velocity, vpr = pr.first_flutter()->velocity;
  std::printf("U_F/(b w_a): PK %.8f, K %.8f, p-RFA %.8f (fit error %.2e)\n", vpk, vk, vpr, pr.rational_fit_error);
  std::printf("w_F/w_a:     PK %.8f, K %.8f, p-RFA %.8f\n", pk.first_flutter()->frequency_hz * 2 * std::numbers::pi,
              k.first_flutter()->frequency_hz * 2 * std::numbers::pi,
              pr.first_flutter()->frequency_hz * 2 * std::numbers::pi);
  EXPECT_NEAR(vk, vpk, 2e-3 * vpk);
  EXPECT_NEAR(k.first_flutter()->frequency_hz, pk.first_flutter()->frequency_hz,
              2e-3 * pk.first_flutter()->frequency_hz);
  EXPECT_NEAR(vpr, vpk, 2e-2 * vpk);  // limited by the rational fit
}

TEST(Flutter, DivergenceOfTheTypicalSectionMatchesTheClosedForm) {
  // q_D = K_alpha / (2 pi c e): U_D / (b w_a) = sqrt(mu r^2 / (1 + 2 a)). A flutter-free case
  // (c.g. ahead of the elastic axis, x_alpha < 0) so that the torsion root reaches zero frequency.
  TypicalSection ts;
  ts.x_alpha = -0.1;
  ts.a = 0.2;
  const auto s = ts.structure();
  const auto gaf = ts.table(linspace(0.0, 3.0, 301));
  const double ud = std::sqrt(ts.mu * ts.r2 / (1.0 + 2.0 * ts.a));
  const auto r = aeroelastic::solve_flutter(s, gaf, pk_options(linspace(0.05, 1.5 * ud, 400), ts.rho));
  const aeroelastic::FlutterCrossing* d = nullptr;
  for (const auto& c : r.crossings)
    if (c.kind == aeroelastic::FlutterCrossing::Kind::kDivergence && d == nullptr) d = &c;
  ASSERT_NE(d, nullptr) << r.report();
  std::printf("divergence U_D/(b w_a) = %.8f, closed form %.8f\n", d->velocity, ud);
  EXPECT_NEAR(d->velocity, ud, 2e-3 * ud);  // the velocity step is 1.2e-3 of U_D
}

TEST(Flutter, IndependentOfModeOrderAndNormalisation) {
  TypicalSection ts;
  auto s = ts.structure();
  auto gaf = ts.table(linspace(0.0, 3.0, 151));
  const auto base = aeroelastic::solve_flutter(s, gaf, pk_options(linspace(0.05, 3.0, 120), ts.rho));
  ASSERT_NE(base.first_flutter(), nullptr);
  // swap the coordinates and scale them: u' = T u with T = [[0, 3], [0.5, 0]]
  Eigen::Matrix2d T;
  T << 0, 3, 0.5, 0;
  const Eigen::Matrix2d Ti = T.inverse();
  aeroelastic::ModalStructure s2 = s;
  s2.mass = Ti.transpose() * s.mass * Ti;
  s2.stiffness = Ti.transpose() * s.stiffness * Ti;
  aeroelastic::GafTable g2 = gaf;
  for (auto& q : g2.q) q = Ti.transpose().cast<std::complex<double>>() * q * Ti.cast<std::complex<double>>();
  const auto other = aeroelastic::solve_flutter(s2, g2, pk_options(linspace(0.05, 3.0, 120), ts.rho));
  ASSERT_NE(other.first_flutter(), nullptr);
  EXPECT_NEAR(other.first_flutter()->velocity, base.first_flutter()->velocity, 1e-8);
  EXPECT_NEAR(other.first_flutter()->frequency_hz, base.first_flutter()->frequency_hz, 1e-8);
}

TEST(Flutter, NoCrossingIsAStatusWithTheLeastDampedBranch) {
  TypicalSection ts;
  const auto r = aeroelastic::solve_flutter(ts.structure(), ts.table(linspace(0.0, 3.0, 31)),
                                            pk_options(linspace(0.05, 0.5, 10), ts.rho));
  EXPECT_EQ(r.status, Status::kNoSolution);
  EXPECT_NE(r.message.find("least damped: branch"), std::string::npos) << r.message;
  std::printf("%s\n", r.report().c_str());
}

TEST(Flutter, ExtrapolationIsReported) {
  TypicalSection ts;
  const auto r = aeroelastic::solve_flutter(ts.structure(), ts.table(linspace(0.5, 1.0, 6)),
                                            pk_options(linspace(0.05, 3.0, 30), ts.rho));
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.find("extrapolated") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(Flutter, BadInputsAreClearErrors) {
  TypicalSection ts;
  const auto s = ts.structure();
  const auto gaf = ts.table(linspace(0.0, 3.0, 31));
  EXPECT_THROW((void)aeroelastic::solve_flutter(s, gaf, pk_options({1.0, 0.5}, 1.0)), ArgumentError);
  EXPECT_THROW((void)aeroelastic::solve_flutter(s, gaf, pk_options({1.0, 2.0}, -1.0)), ArgumentError);
  auto o = pk_options({1.0, 2.0}, 1.0);
  o.n_track_modes = 3;
  try {
    (void)aeroelastic::solve_flutter(s, gaf, o);
    ADD_FAILURE();
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("but the model has 2 modes"), std::string::npos) << e.what();
  }
  auto bad = gaf;
  bad.k[3] = bad.k[2];
  EXPECT_THROW((void)aeroelastic::solve_flutter(s, bad, pk_options({1.0}, 1.0)), ArgumentError);
  EXPECT_THROW((void)gaf.at(-1.0), ArgumentError);
}

TEST(Flutter, DensitySweepAtConstantSpeedFindsTheSameFlutterPoint) {
  // At V = the flutter speed found for rho = 1, sweeping the density through 1 crosses g = 0 at
  // rho = 1 (the flutter dynamic pressure and k are those of the velocity sweep).
  TypicalSection ts;
  const auto s = ts.structure();
  const auto gaf = ts.table(linspace(0.0, 3.0, 301));
  const auto base = aeroelastic::solve_flutter(s, gaf, pk_options(linspace(0.05, 3.0, 300), ts.rho));
  ASSERT_NE(base.first_flutter(), nullptr);
  const double vf = base.first_flutter()->velocity;
  aeroelastic::FlutterOptions o;
  o.method = FlutterMethod::kPK;
  for (double rho : linspace(0.8, 1.2, 81)) {
    o.velocities.push_back(vf);
    o.densities.push_back(rho);
  }
  const auto r = aeroelastic::solve_flutter(s, gaf, o);
  ASSERT_NE(r.first_flutter(), nullptr) << r.report();
  std::printf("density sweep at V_F = %.8f: flutter density %.8f (velocity sweep at rho = 1)\n", vf,
              r.first_flutter()->density);
  // the velocity sweep's crossing is interpolated on a 1 % grid: its g(V) curvature sets the error
  EXPECT_NEAR(r.first_flutter()->density, 1.0, 2e-3);
}

TEST(Flutter, KAndPkDifferOffTheCrossing) {
  // Below the flutter speed the K-method's g is the artificial damping that makes harmonic
  // motion possible, not the decay rate of the motion: it is not PK's g (Hassig 1971).
  TypicalSection ts;
  const auto s = ts.structure();
  const auto gaf = ts.table(linspace(0.0, 3.0, 301));
  const auto pk = aeroelastic::solve_flutter(s, gaf, pk_options(linspace(0.05, 3.0, 300), ts.rho));
  aeroelastic::FlutterOptions ko;
  ko.method = FlutterMethod::kK;
  ko.densities = {ts.rho};
  ko.reduced_frequencies = linspace(0.05, 3.0, 600);
  const auto k = aeroelastic::solve_flutter(s, gaf, ko);
  // the torsion-like branch at about 60 % of the flutter speed, interpolated in V on both
  auto g_at = [](const aeroelastic::FlutterBranch& b, double v) {
    for (std::size_t i = 1; i < b.points.size(); ++i) {
      const auto &a = b.points[i - 1], &c = b.points[i];
      if ((a.velocity - v) * (c.velocity - v) <= 0.0 && a.velocity != c.velocity)
        return a.damping_g + (v - a.velocity) / (c.velocity - a.velocity) * (c.damping_g - a.damping_g);
    }
    return std::nan("");
  };
  const int br = pk.first_flutter()->branch;
  const double v = 0.6 * pk.first_flutter()->velocity;
  const double g_pk = g_at(pk.branches[br], v), g_k = g_at(k.branches[k.first_flutter()->branch], v);
  std::printf("at V = %.4f: PK g = %.6f, K g = %.6f\n", v, g_pk, g_k);
  ASSERT_TRUE(std::isfinite(g_pk) && std::isfinite(g_k));
  EXPECT_GT(std::abs(g_pk - g_k), 0.1 * std::abs(g_pk));
}

TEST(Flutter, StructuralDampingRaisesTheFlutterSpeedInBothMethods) {
  TypicalSection ts;
  auto s = ts.structure();
  const auto gaf = ts.table(linspace(0.0, 3.0, 301));
  const auto dry = aeroelastic::solve_flutter(s, gaf, pk_options(linspace(0.05, 3.0, 300), ts.rho));
  s.structural_damping.frequency_hz = {0.0, 10.0};
  s.structural_damping.g = {0.03, 0.03};
  const auto pk = aeroelastic::solve_flutter(s, gaf, pk_options(linspace(0.05, 3.0, 300), ts.rho));
  aeroelastic::FlutterOptions ko;
  ko.method = FlutterMethod::kK;
  ko.densities = {ts.rho};
  ko.reduced_frequencies = linspace(0.05, 3.0, 600);
  const auto k = aeroelastic::solve_flutter(s, gaf, ko);
  ASSERT_TRUE(dry.first_flutter() && pk.first_flutter() && k.first_flutter());
  std::printf("g = 0.03: PK %.6f (dry %.6f), K %.6f\n", pk.first_flutter()->velocity, dry.first_flutter()->velocity,
              k.first_flutter()->velocity);
  EXPECT_GT(pk.first_flutter()->velocity, dry.first_flutter()->velocity);
  EXPECT_GT(k.first_flutter()->velocity, dry.first_flutter()->velocity);
  // viscous (PK, g omega_i M) and hysteretic (K, i g K) damping are equal at the modes' own
  // frequencies only: the two flutter speeds differ by a small fraction of the increase
  EXPECT_NEAR(pk.first_flutter()->velocity, k.first_flutter()->velocity, 0.02 * dry.first_flutter()->velocity);
}

TEST(Flutter, FreePlungeRigidBodyModeIsHandledByPk) {
  // sigma = 0: the plunge spring removed, a rigid-body mode at zero frequency (NASTRAN SUPORT
  // semantics); PK follows it as a real root, and the K method refuses the singular stiffness.
  TypicalSection ts;
  ts.sigma = 0.0;
  const auto s = ts.structure();
  const auto gaf = ts.table(linspace(0.0, 3.0, 301));
  const auto r = aeroelastic::solve_flutter(s, gaf, pk_options(linspace(0.05, 3.0, 120), ts.rho));
  EXPECT_NE(r.status, Status::kNotConverged) << r.report();
  for (const auto& b : r.branches)
    for (const auto& p : b.points) EXPECT_TRUE(std::isfinite(p.damping_g) && std::isfinite(p.frequency_hz));
  std::printf("%s\n", r.report().c_str());
  aeroelastic::FlutterOptions ko;
  ko.method = FlutterMethod::kK;
  ko.densities = {ts.rho};
  EXPECT_THROW((void)aeroelastic::solve_flutter(s, gaf, ko), ArgumentError);
}

namespace {
// The light typical section whose flutter band restabilises (mu = 2, sigma = 0.6, x_alpha = 0.3,
// a = -0.6, r^2 = 0.25).
TypicalSection light_section() {
  TypicalSection ts;
  ts.sigma = 0.6;
  ts.x_alpha = 0.3;
  ts.a = -0.6;
  ts.mu = 2.0;
  ts.r2 = 0.25;
  return ts;
}
}  // namespace

TEST(Flutter, UnstableBandThatRestabilisesIsFoundByPkAndK) {
  // Regression, not verification (no published case found; docs/notes/flutter-verification-
  // research.md): a light typical section (mu = 2, sigma = 0.6, x_alpha = 0.3, a = -0.6,
  // r^2 = 0.25) flutters at U/(b w_a) = 2.4055 and restabilises at 6.33. The two methods
  // solve different problems off g = 0 but must find both crossings at the same speeds.
  const TypicalSection ts = light_section();
  const auto s = ts.structure();
  const auto gaf = ts.table(linspace(0.0, 4.0, 801));
  const auto pk = aeroelastic::solve_flutter(s, gaf, pk_options(linspace(0.05, 8.0, 800), ts.rho));
  aeroelastic::FlutterOptions ko;
  ko.method = FlutterMethod::kK;
  ko.densities = {ts.rho};
  ko.reduced_frequencies = linspace(0.02, 4.0, 2000);
  const auto k = aeroelastic::solve_flutter(s, gaf, ko);
  auto find = [](const aeroelastic::FlutterResult& r, aeroelastic::FlutterCrossing::Kind kind) {
    for (const auto& c : r.crossings)
      if (c.kind == kind) return c.velocity;
    return std::nan("");
  };
  using Kind = aeroelastic::FlutterCrossing::Kind;
  const double pk_up = find(pk, Kind::kFlutter), pk_down = find(pk, Kind::kRestabilises);
  const double k_up = find(k, Kind::kFlutter), k_down = find(k, Kind::kRestabilises);
  std::printf("unstable band: PK %.6f .. %.6f, K %.6f .. %.6f\n", pk_up, pk_down, k_up, k_down);
  EXPECT_NEAR(pk_up, k_up, 1e-3 * pk_up);
  EXPECT_NEAR(pk_down, k_down, 2e-3 * pk_down);
  EXPECT_NEAR(pk_up, 2.4055, 1e-3) << "regression value";
  EXPECT_NEAR(pk_down, 6.329, 5e-3) << "regression value";
}

namespace {
// Two modes at 100 and 104 rad/s whose aerodynamic stiffness (q = 1: rho = 2, V = 1) moves the
// first up to about 101 rad/s and the second down to about 97 rad/s, weakly coupled: both
// in-vacuo starts are nearer the 101 rad/s root, so that two branches continued from their own
// starts both converge onto it (PK's matching iteration has a fixed point per root, and each
// start reaches the nearer one). b = 0.01 makes k = omega / 100 ~ 1, inside the two-point table;
// Q^R varies with k (slope `dq_dk`) so that the two iterations approach the root from different
// k, and Q^I / k = -100 damps both roots (Re p = -1/2).
struct CrossedModes {
  double dq_dk = 2000.0, coupling = 100.0;
  double rho = 2.0, velocity = 1.0, b = 0.01;
  aeroelastic::ModalStructure structure() const {
    aeroelastic::ModalStructure s;
    s.mass = Eigen::Matrix2d::Identity();
    s.stiffness = Eigen::Vector2d(100.0 * 100.0, 104.0 * 104.0).asDiagonal();
    return s;
  }
  Eigen::Matrix2cd q_at(double k) const {
    using cd = std::complex<double>;
    Eigen::Matrix2cd q;
    q(0, 0) = cd(100.0 * 100.0 - 101.0 * 101.0 - (k - 1.0) * dq_dk, -100.0 * k);
    q(1, 1) = cd(104.0 * 104.0 - 97.0 * 97.0 - (k - 1.0) * dq_dk, -100.0 * k);
    q(0, 1) = q(1, 0) = cd(-coupling, 0.0);
    return q;
  }
  aeroelastic::GafTable table() const {
    aeroelastic::GafTable g;
    g.reference_semichord = b;
    for (double k : {0.5, 1.5}) {  // Q is linear in k: the linear interpolation is exact
      g.k.push_back(k);
      g.q.push_back(q_at(k));
    }
    return g;
  }
  // |det(M p^2 + B_eff p + K_eff)| / |p|^4 at k = Im(p) b / V: zero at a PK root
  double residual(std::complex<double> p) const {
    const double k = std::abs(p.imag()) * b / velocity, q = 0.5 * rho * velocity * velocity;
    const Eigen::Matrix2cd Q = q_at(k);
    const Eigen::Matrix2cd D = Eigen::Matrix2cd::Identity() * p * p -
                               (0.5 * rho * b * velocity / k) * Q.imag().cast<std::complex<double>>() * p +
                               structure().stiffness.cast<std::complex<double>>() -
                               q * Q.real().cast<std::complex<double>>();
    return std::abs(D.determinant()) / std::pow(std::abs(p), 4);
  }
};
}  // namespace

TEST(Flutter, PkKeepsTwoBranchesOnDistinctRoots) {
  // Before: branch 2 converged onto branch 1's root (|p1 - p2| ~ 1e-8 |p|), the mode-2 root
  // was lost. Now the branch farther from the shared root (in distance from its start and in
  // shape) is re-solved from the other eigenvalue at that k.
  const CrossedModes cm;
  const auto r = aeroelastic::solve_flutter(cm.structure(), cm.table(), pk_options({cm.velocity}, cm.rho));
  ASSERT_EQ(r.branches.size(), 2u);
  const auto &p1 = r.branches[0].points[0], &p2 = r.branches[1].points[0];
  std::printf("branch 1 p = %.10f %+.10fi, branch 2 p = %.10f %+.10fi\n", p1.p.real(), p1.p.imag(), p2.p.real(),
              p2.p.imag());
  for (const auto& n : r.notes) std::printf("note: %s\n", n.c_str());
  EXPECT_TRUE(p1.converged && p2.converged);
  EXPECT_NE(r.status, Status::kNotConverged) << r.report();
  EXPECT_GT(std::abs(p1.p - p2.p), 1e-2 * std::abs(p1.p));
  // both are roots of the flutter equation at their own k (PK's fixed point)
  EXPECT_LT(cm.residual(p1.p), 1e-6);
  EXPECT_LT(cm.residual(p2.p), 1e-6);
  // each branch keeps its mode: the weak coupling leaves the shapes 99 % one mode
  EXPECT_GT(std::norm(p1.shape[0]), 0.95 * p1.shape.squaredNorm());
  EXPECT_GT(std::norm(p2.shape[1]), 0.95 * p2.shape.squaredNorm());
  EXPECT_NEAR(p1.p.imag(), 101.0, 1.0);
  EXPECT_NEAR(p2.p.imag(), 97.0, 1.0);
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.find("re-solved") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(Flutter, PkRootSharedByTwoBranchesThatCannotBeSeparatedIsFlagged) {
  // A steep Q^R(k) makes the matching iteration diverge (|dk_new/dk| > 1) on both roots: the
  // branches end on one root and the re-solve cannot move either. It must not pass silently.
  CrossedModes cm;
  cm.dq_dk = 20000.0;
  const auto r = aeroelastic::solve_flutter(cm.structure(), cm.table(), pk_options({cm.velocity}, cm.rho));
  EXPECT_EQ(r.status, Status::kNotConverged);
  EXPECT_FALSE(r.branches[0].points[0].converged && r.branches[1].points[0].converged);
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.find("another branch's root") != std::string::npos;
  EXPECT_TRUE(noted) << r.report();
}

namespace {
// Every root of every branch and every crossing of two PK solutions of one problem.
// `bound`: the relative difference allowed; the state-matrix iteration stops when k changes by
// less than the tolerance, so its root lies within about that of the fixed point the
// continuation converges to (1e-12 in p).
void expect_same_pk(const aeroelastic::FlutterResult& a, const aeroelastic::FlutterResult& b, const char* what,
                    double bound) {
  ASSERT_EQ(a.branches.size(), b.branches.size()) << what;
  double worst = 0.0;
  for (std::size_t r = 0; r < a.branches.size(); ++r) {
    ASSERT_EQ(a.branches[r].points.size(), b.branches[r].points.size()) << what;
    for (std::size_t i = 0; i < a.branches[r].points.size(); ++i) {
      const auto &pa = a.branches[r].points[i], &pb = b.branches[r].points[i];
      EXPECT_EQ(pa.converged, pb.converged) << what << ", branch " << r + 1 << ", point " << i;
      EXPECT_EQ(pa.real_root, pb.real_root) << what << ", branch " << r + 1 << ", point " << i;
      worst = std::max(worst, std::abs(pa.p - pb.p) / std::max(std::abs(pb.p), 1e-12));
    }
  }
  ASSERT_EQ(a.crossings.size(), b.crossings.size()) << what;
  double worst_v = 0.0;
  for (std::size_t c = 0; c < a.crossings.size(); ++c) {
    EXPECT_EQ(a.crossings[c].kind, b.crossings[c].kind) << what;
    EXPECT_EQ(a.crossings[c].branch, b.crossings[c].branch) << what;
    worst_v = std::max(worst_v, std::abs(a.crossings[c].velocity - b.crossings[c].velocity) / b.crossings[c].velocity);
  }
  std::printf(
      "%s: max |p_cont - p_state| / |p| = %.3e over the branches, crossings %zu, max rel. velocity change %.3e\n", what,
      worst, a.crossings.size(), worst_v);
  EXPECT_LT(worst, bound) << what;
  EXPECT_LT(worst_v, bound) << what;
}
}  // namespace

// FlutterOptions::pk_continuation (Newton on the quadratic eigenproblem) against the
// state-matrix iteration: the same roots on the typical sections above, the restabilising band,
// the free plunge mode and the two crossing branches.
TEST(Flutter, PkContinuationGivesTheStateMatrixRoots) {
  auto both = [](const aeroelastic::ModalStructure& s, const aeroelastic::GafTable& gaf, aeroelastic::FlutterOptions o,
                 const char* what) {
    for (double tol : {1e-7, 1e-11}) {
      o.tolerance = tol;
      o.pk_continuation = true;
      const auto cont = aeroelastic::solve_flutter(s, gaf, o);
      o.pk_continuation = false;
      const auto state = aeroelastic::solve_flutter(s, gaf, o);
      std::printf("tolerance %.0e, ", tol);
      expect_same_pk(cont, state, what, tol == 1e-7 ? 1e-6 : 1e-9);
    }
  };
  {
    TypicalSection ts;
    both(ts.structure(), ts.table(linspace(0.0, 3.0, 301)), pk_options(linspace(0.05, 3.0, 300), ts.rho),
         "typical section");
  }
  {
    const TypicalSection ts = light_section();
    both(ts.structure(), ts.table(linspace(0.0, 4.0, 801)), pk_options(linspace(0.05, 8.0, 800), ts.rho),
         "restabilising band");
  }
  {
    TypicalSection ts;
    ts.sigma = 0.0;
    both(ts.structure(), ts.table(linspace(0.0, 3.0, 301)), pk_options(linspace(0.05, 3.0, 120), ts.rho),
         "free plunge");
  }
  {
    const CrossedModes cm;
    both(cm.structure(), cm.table(), pk_options(linspace(0.2, 1.6, 57), cm.rho), "crossed modes");
  }
}
