// The doublet-point method and the kernel pieces it shares with the seed's DLM: closed forms,
// limits, k -> 0, far pairs, near-coplanar continuity, mirror symmetry, argument checks.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/doublet_point.hpp"
#include "brace/aero/seed_doublet_lattice.hpp"
#include "brace/aero/vortex_lattice.hpp"
#include "brace/core/error.hpp"

using namespace brace;
using cd = std::complex<double>;
using aero::KernelIntegrals;
using geometry::Spacing;

namespace {
geometry::LiftingSurface box(const Eigen::Vector3d& le, double chord, double span, double sweep_dx = 0.0,
                             double dz = 0.0, const char* name = "box") {
  geometry::LiftingSurface s;
  s.name = name;
  geometry::Section a, b;
  a.leading_edge = le;
  a.chord = chord;
  b.leading_edge = le + Eigen::Vector3d(sweep_dx, span, dz);
  b.chord = chord;
  s.sections = {a, b};
  s.chordwise = {Spacing::Kind::kUniform, 1, {}};
  s.spanwise = {{Spacing::Kind::kUniform, 1, {}}};
  return s;
}

geometry::LiftingSurface wing(double y0, double y1, int nc, int ns, double x_tip, double z_tip = 0.0) {
  geometry::LiftingSurface w;
  w.name = "wing";
  geometry::Section a, b;
  a.leading_edge = {0.0, y0, 0.0};
  a.chord = 1.0;
  b.leading_edge = {x_tip, y1, z_tip};
  b.chord = 0.6;
  w.sections = {a, b};
  w.chordwise = {Spacing::Kind::kUniform, nc, {}};
  w.spanwise = {{Spacing::Kind::kUniform, ns, {}}};
  return w;
}

double max_abs(const Eigen::MatrixXcd& a) { return a.cwiseAbs().maxCoeff(); }
}  // namespace

TEST(DoubletPoint, RegularRemainderTendsToItsClosedFormLimit) {
  // G = K - S at lateral distance r behind the doublet point -> G0 (the closed form) like r^2 ln r
  const aero::detail::SendingLine line{{0.0, -0.1, 0.0}, {0.0, 0.1, 0.0}, 1.0};
  for (double mach : {0.0, 0.5, 0.8}) {
    for (double kappa : {0.0, 0.7, 3.0}) {
      double prev = 1e300;
      for (double r : {1e-1, 3e-2, 1e-2}) {
        const Eigen::Vector3d P(0.3, r, 0.0);
        const auto f = aero::detail::pair_frame(P, 0.0, line);
        const cd g = aero::detail::kernel(f, 0.0, kappa, mach, KernelIntegrals::kQuadrature) -
                     aero::detail::singular_value(f, 0.0, kappa);
        const cd g0 = aero::detail::regular_value(f, f.yb, kappa, mach, KernelIntegrals::kQuadrature);  // r = 0
        const double d = std::abs(g - g0) / std::max(1.0, std::abs(g0));
        std::printf("M %.1f kappa %.1f r %.0e: G %.8f%+.8fi  G0 %.8f%+.8fi  rel diff %.2e\n", mach, kappa, r, g.real(),
                    g.imag(), g0.real(), g0.imag(), d);
        EXPECT_LT(d, prev);
        prev = d;
      }
      EXPECT_LT(prev, 2e-3);
    }
  }
}

TEST(DoubletPoint, UpstreamLimitOnTheCentreLine) {
  // receiver straight upstream of the sending point: the kernel at r = 0 (closed form) is the
  // limit of the quadrature kernel at small r
  const aero::detail::SendingLine line{{0.0, -0.1, 0.0}, {0.0, 0.1, 0.0}, 1.0};
  for (double mach : {0.0, 0.6})
    for (double kappa : {0.0, 2.0}) {
      const auto f0 = aero::detail::pair_frame({-0.3, 0.0, 0.0}, 0.0, line);
      const auto f1 = aero::detail::pair_frame({-0.3, 1e-3, 0.0}, 0.0, line);
      const cd k0 = aero::detail::kernel(f0, 0.0, kappa, mach, KernelIntegrals::kQuadrature);
      const cd k1 = aero::detail::kernel(f1, 0.0, kappa, mach, KernelIntegrals::kQuadrature);
      std::printf("upstream M %.1f kappa %.1f: K(r=0) %.10f%+.10fi, K(r=1e-3) %.10f%+.10fi\n", mach, kappa, k0.real(),
                  k0.imag(), k1.real(), k1.imag());
      EXPECT_LT(std::abs(k0 - k1), 1e-4 * std::abs(k0));  // O((r/x0)^2) ~ 1e-5
    }
}

TEST(DoubletPoint, SingularIntegralIsContinuousAsTheGapCloses) {
  // parallel lines (cos d = 1): the closed-form integral of S at z -> 0 tends to Mangler's finite part
  const aero::detail::SendingLine line{{0.0, -0.1, 0.0}, {0.05, 0.1, 0.0}, 1.0};
  const auto f0 = aero::detail::pair_frame({0.3, 0.01, 0.0}, 0.0, line);
  const cd at0 = aero::detail::singular_integral(f0, 2.0).total;
  double prev = 1e300;
  for (double z : {1e-2, 1e-4, 1e-6}) {
    const auto f = aero::detail::pair_frame({0.3, 0.01, z}, 0.0, line);
    const double d = std::abs(aero::detail::singular_integral(f, 2.0).total - at0);
    std::printf("z %.0e: |int S(z) - int S(0)| = %.3e (|int S(0)| = %.4f)\n", z, d, std::abs(at0));
    EXPECT_LT(d, prev);
    prev = d;
  }
  EXPECT_LT(prev, 1e-4);
}

TEST(DoubletPoint, UedaDowellRuleForEqualStrips) {
  // For a long row of equal strips the strip-sum self term of the r^-2 part is pi^2/6 e^-2 in
  // place of Mangler's 2/e^2 (seed Eqs 4.49-4.50): check the difference of the two DPM kernels.
  const double e = 0.05;
  std::vector<aero::detail::RowMember> row;
  for (int n = -400; n <= 400; ++n) row.push_back({Eigen::Vector3d(0.0, 2 * e * n, 0.0), e});
  const aero::detail::SendingLine line{{0.0, -e, 0.0}, {0.0, e, 0.0}, 1.0};
  const auto f = aero::detail::pair_frame({0.2, 0.0, 0.0}, 0.0, line);
  const cd ep = aero::detail::dpm_kernel(f, Eigen::Vector3d::Zero(), &row, 0.0, 0.3, KernelIntegrals::kDesmarais);
  const cd ma = aero::detail::dpm_kernel(f, Eigen::Vector3d::Zero(), nullptr, 0.0, 0.3, KernelIntegrals::kDesmarais);
  const double expected = std::numbers::pi * std::numbers::pi / (6 * e * e) - 2.0 / (e * e);
  std::printf("EP - Mangler = %.10g, pi^2/(6 e^2) - 2/e^2 = %.10g\n", (ep - ma).real(), expected);
  EXPECT_NEAR((ep - ma).real(), expected, 1e-8 * std::abs(expected));  // tail by its integral: ~2e-9
}

TEST(DoubletPoint, SteadyLimitAndTheVortexLattice) {
  const auto mesh = geometry::build_mesh({wing(0.0, 3.0, 4, 8, 0.6)}, geometry::Symmetry::kSymmetric);
  aero::DpmOptions o;
  o.mach = 0.3;
  const Eigen::MatrixXcd d0 = aero::doublet_point_aic(mesh, 0.0, o), dk = aero::doublet_point_aic(mesh, 1e-7, o);
  EXPECT_LT(max_abs(dk - d0), 1e-6 * max_abs(d0));
  // by design the steady DPM is not the vortex lattice: report the difference in C_L
  aero::DlmOptions c;
  c.mach = 0.3;
  const Eigen::MatrixXcd dv = aero::doublet_lattice_aic(mesh, 0.0, c);
  Eigen::VectorXcd w = Eigen::VectorXcd::Constant(mesh.n_panel(), -1.0);  // alpha = 1 rad (linear)
  double area = 0.0;
  cd cl_p = 0.0, cl_v = 0.0;
  const Eigen::VectorXcd cp_p = d0.partialPivLu().solve(w), cp_v = dv.partialPivLu().solve(w);
  for (int j = 0; j < mesh.n_panel(); ++j) {
    area += mesh.panels[j].area;
    cl_p += cp_p(j) * mesh.panels[j].area;
    cl_v += cp_v(j) * mesh.panels[j].area;
  }
  std::printf(
      "steady C_L_alpha: DPM (Eversman-Pitt) %.6f, VLM %.6f (%+.2f %%), max|D_DPM - D_VLM| / max|D_VLM| = %.3f\n",
      cl_p.real() / area, cl_v.real() / area, 100 * (cl_p.real() / cl_v.real() - 1), max_abs(d0 - dv) / max_abs(dv));
  // a sanity bound only (the difference is the method's, not a tolerance of ours): the seed's
  // Table 4.4 has its DPM 1.5 % above its DLM on the delta wing; here the DPM is 5 % below
  EXPECT_NEAR(cl_p.real() / cl_v.real(), 1.0, 0.1);
}

TEST(DoubletPoint, FarPairEqualsTheLatticeMethods) {
  // A receiving box 3 m from a 0.1 m box: D ~ point value; the DLMs differ from it by the kernel's
  // variation over the line, O((e/r)^2) ~ 3e-4 relative.
  const auto mesh = geometry::build_mesh({box({0, 0, 0}, 0.1, 0.1, 0.02, 0.0, "s"), box({2.0, 2.0, 0.4}, 0.1, 0.1)});
  for (double k : {0.3, 1.5}) {
    aero::DpmOptions p;
    p.mach = 0.6;
    p.integrals = KernelIntegrals::kQuadrature;
    aero::SeedDlmOptions s;
    s.mach = 0.6;
    s.integrals = KernelIntegrals::kQuadrature;
    aero::DlmOptions c;
    c.mach = 0.6;
    c.integrals = KernelIntegrals::kQuadrature;
    c.approximation = aero::DlmOptions::Approximation::kQuartic;
    const cd dp = aero::doublet_point_aic(mesh, k, p, {1})(0, 0);
    const cd ds = aero::seed_doublet_lattice_aic(mesh, k, s, {1})(0, 0);
    const cd dc = aero::doublet_lattice_aic(mesh, k, c, {1})(0, 0);
    aero::DpmOptions p0 = p;
    const cd steady = aero::doublet_point_aic(mesh, 0.0, p0, {1})(0, 0);
    std::printf("k %.1f: DPM %.8e%+.8ei  seed DLM %.8e%+.8ei  classic %.8e%+.8ei\n", k, dp.real(), dp.imag(), ds.real(),
                ds.imag(), dc.real(), dc.imag());
    EXPECT_LT(std::abs(dp - ds), 1e-3 * std::abs(ds));
    EXPECT_LT(std::abs(ds - dc), 1e-6 * std::abs(dc));
    EXPECT_GT(std::abs(dp - steady), 10 * std::abs(dp - ds));  // the check is not vacuous
  }
}

TEST(DoubletPoint, NearCoplanarContinuity) {
  // a box directly behind another (in its wake strip) at a vertical gap z -> 0
  const double k = 1.2;
  aero::DpmOptions o;
  o.mach = 0.5;
  o.integrals = KernelIntegrals::kQuadrature;
  auto entry = [&](double z, aero::DpmOptions::SelfTerm t) {
    aero::DpmOptions oo = o;
    oo.self_term = t;
    const auto mesh =
        geometry::build_mesh({box({0, 0, 0}, 0.2, 0.4, 0.1, 0.0, "s"), box({0.2, 0.0, z}, 0.2, 0.4, 0.1)});
    return aero::doublet_point_aic(mesh, k, oo, {1})(0, 0);
  };
  for (auto t : {aero::DpmOptions::SelfTerm::kMangler, aero::DpmOptions::SelfTerm::kEversmanPitt}) {
    const cd at0 = entry(0.0, t);
    double prev = 1e300;
    for (double z : {1e-2, 1e-4, 1e-6}) {
      const double d = std::abs(entry(z, t) - at0) / std::abs(at0);
      std::printf("DPM self term %d, z %.0e: |D(z) - D(0)|/|D(0)| = %.3e (D(0) = %.8f%+.8fi)\n", int(t), z, d,
                  at0.real(), at0.imag());
      EXPECT_LT(d, prev);
      prev = d;
    }
    EXPECT_LT(prev, 1e-5);
  }
}

TEST(DoubletPoint, MirroredFullModelEqualsSymmetricHalf) {
  geometry::LiftingSurface right = wing(0.0, 2.0, 3, 5, 0.5, 0.2);
  geometry::LiftingSurface left = right;
  left.name = "left";
  for (auto& s : left.sections) s.leading_edge.y() *= -1;
  std::swap(left.sections[0], left.sections[1]);
  const auto half = geometry::build_mesh({right}, geometry::Symmetry::kSymmetric);
  const auto full = geometry::build_mesh({left, right}, geometry::Symmetry::kNone);
  const int n = half.n_panel();
  aero::DpmOptions o;
  o.mach = 0.4;
  const Eigen::MatrixXcd dh = aero::doublet_point_aic(half, 0.8, o), df = aero::doublet_point_aic(full, 0.8, o);
  // row i of the right half: the full model's right-wing columns plus its mirrored left-wing columns
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    int fi = -1;
    for (int q = 0; q < full.n_panel(); ++q)
      if ((full.panels[q].control_point - half.panels[i].control_point).norm() < 1e-12) fi = q;
    ASSERT_GE(fi, 0);
    for (int j = 0; j < n; ++j) {
      cd sum = 0.0;
      for (int q = 0; q < full.n_panel(); ++q) {
        Eigen::Vector3d c = full.panels[q].control_point;
        if ((c - half.panels[j].control_point).norm() < 1e-12) sum += df(fi, q);
        c.y() *= -1;
        if ((c - half.panels[j].control_point).norm() < 1e-12) sum += df(fi, q);
      }
      worst = std::max(worst, std::abs(sum - dh(i, j)));
    }
  }
  std::printf("max |half - folded full| = %.3e (max |D| %.3f)\n", worst, max_abs(dh));
  EXPECT_LT(worst, 1e-10 * max_abs(dh));
}

TEST(DoubletPoint, SplittingASurfaceLeavesTheRowsWhole) {
  // A swept wing as one surface of two bays, and as two surfaces meeting at y = 1.2 with the same chordwise
  // division: the doublet lines join end to end across the junction, so the strip-sum rows and
  // hence the AIC are the same (by surface and chordwise index they were cut at the junction).
  geometry::LiftingSurface one = wing(0.0, 2.0, 3, 5, 0.6);
  one.sections.insert(one.sections.begin() + 1, one.sections[0]);
  one.sections[1].leading_edge = {0.36, 1.2, 0.0};
  one.sections[1].chord = 1.0 - 0.4 * 0.6;
  one.spanwise = {{Spacing::Kind::kUniform, 3, {}}, {Spacing::Kind::kUniform, 4, {}}};  // widths 0.4, 0.2
  geometry::LiftingSurface in = one, out = one;
  in.name = "in";
  out.name = "out";
  in.sections.pop_back();
  in.spanwise.pop_back();
  out.sections.erase(out.sections.begin());
  out.spanwise.erase(out.spanwise.begin());
  const auto m1 = geometry::build_mesh({one}, geometry::Symmetry::kSymmetric);
  const auto m2 = geometry::build_mesh({in, out}, geometry::Symmetry::kSymmetric);
  ASSERT_EQ(m1.n_panel(), m2.n_panel());
  aero::DpmOptions o;
  o.mach = 0.3;
  const Eigen::MatrixXcd d1 = aero::doublet_point_aic(m1, 0.5, o), d2 = aero::doublet_point_aic(m2, 0.5, o);
  // panels are numbered strip by strip in both meshes
  std::printf("one surface vs two: max |dD| = %.3e (max |D| %.3f)\n", max_abs(d1 - d2), max_abs(d1));
  EXPECT_LT(max_abs(d1 - d2), 1e-12 * max_abs(d1));
}

TEST(DoubletPoint, SelfTermDoesNotSeeAnImageAcrossAGap) {
  // An outboard surface (y 1..2) and its mirror image across y = 0: the image is 2 m away and
  // its strips are no part of any row (a gap separates them), so the symmetric AIC is the
  // isolated surface's plus the image lines' point values. Rows by surface and chordwise index
  // put the image strips in the row and missed the gap's share of the strip-sum: that doubled
  // C_L of the seed's partial-flap wing (tests/verification/seed_partial_flap).
  const geometry::LiftingSurface w = wing(1.0, 2.0, 2, 4, 0.3);
  const auto sym = geometry::build_mesh({w}, geometry::Symmetry::kSymmetric);
  const auto iso = geometry::build_mesh({w}, geometry::Symmetry::kNone);
  aero::DpmOptions o;
  o.mach = 0.2;
  const double k = 0.7, kappa = k / o.reference_semichord;
  const Eigen::MatrixXcd ds = aero::doublet_point_aic(sym, k, o), di = aero::doublet_point_aic(iso, k, o);
  double worst = 0.0;
  for (int i = 0; i < sym.n_panel(); ++i)
    for (int j = 0; j < sym.n_panel(); ++j) {
      std::array<aero::detail::SendingLine, 2> ls;
      ASSERT_EQ(aero::detail::sending_lines(sym, j, ls), 2);
      const auto f =
          aero::detail::pair_frame(sym.panels[i].control_point, aero::detail::panel_dihedral(sym.panels[i]), ls[1]);
      ASSERT_FALSE(aero::detail::singular_case(f, o.mach));
      const cd image = -ls[1].sign * sym.panels[j].chord * 2.0 * f.e / (8.0 * std::numbers::pi) *
                       aero::detail::kernel(f, 0.0, kappa, o.mach, o.integrals);
      worst = std::max(worst, std::abs(ds(i, j) - di(i, j) - image));
    }
  std::printf("symmetric - isolated - image point values: max %.3e (max |D| %.3f)\n", worst, max_abs(ds));
  EXPECT_LT(worst, 1e-12 * max_abs(ds));
}

TEST(DoubletPoint, FrequencySetEqualsSingleFrequencies) {
  const auto mesh = geometry::build_mesh({wing(0.0, 2.0, 3, 5, 0.5, 0.2)}, geometry::Symmetry::kSymmetric);
  aero::DpmOptions o;
  o.mach = 0.4;
  const std::vector<double> ks{0.0, 0.3, 2.0};
  aero::KernelCount count;
  const auto set = aero::doublet_point_aic_set(mesh, ks, o, {}, &count);
  ASSERT_EQ(set.size(), ks.size());
  for (std::size_t q = 0; q < ks.size(); ++q)
    EXPECT_EQ(max_abs(set[q] - aero::doublet_point_aic(mesh, ks[q], o)), 0.0) << "k " << ks[q];
  // one evaluation per sending line (own and image), receiver and k
  const long long n = mesh.n_panel();
  EXPECT_EQ(count.evaluations, 2 * n * n * static_cast<long long>(ks.size()));
  EXPECT_EQ(count.pairs, n * n * static_cast<long long>(ks.size()));
  EXPECT_THROW(static_cast<void>(aero::doublet_point_aic_set(mesh, {0.1, -1.0}, o)), ArgumentError);
}

TEST(DoubletPoint, ArgumentErrors) {
  const auto mesh = geometry::build_mesh({box({0, 0, 0}, 0.1, 0.1)});
  aero::DpmOptions o;
  o.mach = 1.0;
  EXPECT_THROW(static_cast<void>(aero::doublet_point_aic(mesh, 0.1, o)), ArgumentError);
  o.mach = 0.5;
  o.reference_semichord = 0.0;
  EXPECT_THROW(static_cast<void>(aero::doublet_point_aic(mesh, 0.1, o)), ArgumentError);
  o.reference_semichord = 0.5;
  EXPECT_THROW(static_cast<void>(aero::doublet_point_aic(mesh, -0.1, o)), ArgumentError);
  EXPECT_THROW(static_cast<void>(aero::doublet_point_aic(mesh, std::nan(""), o)), ArgumentError);
  EXPECT_THROW(static_cast<void>(aero::doublet_point_aic(mesh, 0.1, o, {1})), ArgumentError);
}
