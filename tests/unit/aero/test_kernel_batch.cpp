// The batched (SIMD) Landahl kernel (aero/detail/kernel_batch.hpp) against the scalar kernel of
// aero/kernel.hpp, on every instruction set Highway compiled and this machine runs, and the
// doublet-lattice AIC it fills against the scalar fill (issue 20: "the vectorised kernel agrees
// with the scalar one to 1e-13 relative"): normwise 1e-13, or the rounding floor both paths share
// where that is higher (long phases, Laschka's cancelling coefficients, the quartic's far field).
#include <gtest/gtest.h>

#include <hwy/targets.h>

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <vector>

#include "aero/detail/kernel_batch.hpp"
#include "aero/detail/kernel_fits.hpp"
#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/kernel.hpp"
#include "brace/geometry/lifting_surface.hpp"

using namespace brace;
using cd = std::complex<double>;

namespace {
struct Sample {
  double x0, y0, z0;
};

// Receiving minus sending points as a lattice makes them: near and far, upstream and downstream,
// coplanar (z0 = 0), and on the line through the sending point along x (y0 = z0 = 0).
std::vector<Sample> samples() {
  std::mt19937 rng(20);
  std::uniform_real_distribution<double> ux(-30.0, 30.0), uy(-12.0, 12.0), uz(-3.0, 3.0), small(-1e-3, 1e-3);
  std::vector<Sample> s;
  for (int i = 0; i < 700; ++i) s.push_back({ux(rng), uy(rng), i % 3 == 0 ? 0.0 : uz(rng)});
  for (int i = 0; i < 100; ++i) s.push_back({small(rng), small(rng), i % 2 == 0 ? 0.0 : small(rng)});
  s.push_back({2.0, 0.0, 0.0});
  s.push_back({-2.0, 0.0, 0.0});
  return s;
}

// max over samples of |P_batch - P_scalar| / max over samples of |P_scalar| (normwise: single
// samples can be small differences of O(1) terms, e.g. f - k^2 B in I1 upstream, where either
// path's rounding is ~1e-16 of the terms, not of the result)
double max_relative(const std::vector<double>& re, const std::vector<double>& im, const std::vector<cd>& ref,
                    std::size_t n) {
  double big = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    big = std::max(big, std::abs(ref[i]));
    worst = std::max(worst, std::abs(cd(re[i], im[i]) - ref[i]));
  }
  return worst / big;
}
}  // namespace

TEST(KernelBatch, EveryInstructionSetAgreesWithTheScalarKernel) {
  const auto pts = samples();
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  std::printf("dispatched target: %s; targets compiled and supported here:",
              aero::detail::kernel_batch_target().c_str());
  for (int64_t t : targets) std::printf(" %s", hwy::TargetName(t));
  std::printf("\n");
  for (const auto method : {aero::KernelIntegrals::kDesmarais, aero::KernelIntegrals::kLaschka}) {
    for (double mach : {0.0, 0.5, 0.8, 0.95}) {
      aero::detail::KernelSamples ks;
      for (const Sample& p : pts) ks.add(p.x0, p.y0, p.z0);
      ks.prepare(mach);
      for (double w : {0.01, 0.7, 5.0, 40.0}) {
        std::vector<cd> r1, r2;
        double theta = 0.0;  // the largest phase, w |x0| + k |u1|
        for (std::size_t i = 0; i < pts.size(); ++i)
          theta = std::max(theta, w * (std::abs(pts[i].x0) + ks.r1_[i] * std::abs(ks.u1_[i])));
        // Rounding floor of either path: the phases' argument rounding (eps theta) and the fit's
        // sums (eps sum |a_n|: 1.86 Desmarais, 2372 Laschka, whose alternating terms cancel)
        double sum_a = 0.0;
        for (double a_n : method == aero::KernelIntegrals::kDesmarais
                              ? std::vector<double>(aero::detail::kDesmarais.begin(), aero::detail::kDesmarais.end())
                              : std::vector<double>(aero::detail::kLaschka.begin(), aero::detail::kLaschka.end()))
          sum_a += std::abs(a_n);
        const double tol = std::max(1e-13, 4.0 * 2.2e-16 * (sum_a + theta));
        for (const Sample& p : pts) {
          const aero::KernelParts k = aero::landahl_kernel(p.x0, p.y0, p.z0, w, mach, method);
          const cd ph = std::exp(cd(0.0, -w * p.x0));
          r1.push_back(k.k1 * ph);
          r2.push_back(k.k2 * ph);
        }
        const std::size_t n = pts.size();
        std::vector<double> a(n), b(n), c(n), d(n);
        ks.evaluate_scalar(w, method, a.data(), b.data(), c.data(), d.data());
        const double scalar = std::max(max_relative(a, b, r1, n), max_relative(c, d, r2, n));
        EXPECT_LT(scalar, tol) << "scalar formulas, M " << mach << ", w " << w;
        double worst = 0.0;
        for (int64_t t : targets) {
          hwy::SetSupportedTargetsForTest(t);
          ks.prepare(mach);                                                // the set-up in this target's lanes too
          if (w == 0.01 && method == aero::KernelIntegrals::kDesmarais) {  // the steady kernel of prepare
            double es = 0.0, big = 0.0;
            for (std::size_t i = 0; i < n; ++i) {
              const aero::KernelParts k0 = aero::landahl_kernel(pts[i].x0, pts[i].y0, pts[i].z0, 0.0, mach, method);
              es = std::max({es, std::abs(ks.k1s_[i] - k0.k1.real()), std::abs(ks.k2s_[i] - k0.k2.real())});
              big = std::max({big, std::abs(k0.k1), std::abs(k0.k2)});
            }
            EXPECT_LT(es, 1e-14 * big) << "steady kernel, " << hwy::TargetName(t) << ", M " << mach;
          }
          ks.evaluate(w, method, a.data(), b.data(), c.data(), d.data());
          const double e = std::max(max_relative(a, b, r1, n), max_relative(c, d, r2, n));
          worst = std::max(worst, e);
          EXPECT_LT(e, tol) << hwy::TargetName(t) << ", M " << mach << ", omega/U " << w;
        }
        hwy::SetSupportedTargetsForTest(0);
        std::printf("%s M %.2f omega/U %5.2f: scalar formulas %.3e, SIMD (worst target) %.3e, tolerance %.1e\n",
                    method == aero::KernelIntegrals::kDesmarais ? "Desmarais" : "Laschka  ", mach, w, scalar, worst,
                    tol);
      }
    }
  }
}

// A phase omega x0 / U beyond the vector sine's valid range (|x| <= 39000): that vector's lanes are
// computed by the scalar formulas, bit for bit those of evaluate_scalar.
TEST(KernelBatch, PhasesBeyondTheVectorSineRangeFallBackToTheScalarFormulas) {
  aero::detail::KernelSamples ks;
  for (int i = 0; i < 64; ++i) ks.add(i == 37 ? 1e4 : 0.3 * i - 9.0, 2.0 + 0.01 * i, 0.1);
  ks.prepare(0.7);
  const std::size_t n = ks.size();
  std::vector<double> a(n), b(n), c(n), d(n), a2(n), b2(n), c2(n), d2(n);
  ks.evaluate(40.0, aero::KernelIntegrals::kDesmarais, a.data(), b.data(), c.data(), d.data());
  ks.evaluate_scalar(40.0, aero::KernelIntegrals::kDesmarais, a2.data(), b2.data(), c2.data(), d2.data());
  EXPECT_EQ(a[37], a2[37]);
  EXPECT_EQ(b[37], b2[37]);
  EXPECT_EQ(c[37], c2[37]);
  EXPECT_EQ(d[37], d2[37]);
  const aero::KernelParts k = aero::landahl_kernel(1e4, 2.37, 0.1, 40.0, 0.7, aero::KernelIntegrals::kDesmarais);
  const cd p1 = k.k1 * std::exp(cd(0.0, -4e5));
  std::printf("omega x0 / U = 4e5: P1 %.15e %+.15ei, landahl_kernel x phase %.15e %+.15ei\n", a[37], b[37], p1.real(),
              p1.imag());
  EXPECT_LT(std::abs(cd(a[37], b[37]) - p1), 1e-9 * std::abs(p1)) << "phase conditioning: 4e5 x 1.1e-16";
}

namespace {
// A two-section surface with its leading edges and chords scaled by `scale`.
geometry::LiftingSurface surface(const char* name, Eigen::Vector3d le0, double c0, Eigen::Vector3d le1, double c1,
                                 int nc, geometry::Spacing::Kind spanwise, int ns, double scale) {
  geometry::LiftingSurface w;
  geometry::Section a, b;
  a.leading_edge = le0 * scale;
  a.chord = c0 * scale;
  b.leading_edge = le1 * scale;
  b.chord = c1 * scale;
  w.name = name;
  w.sections = {a, b};
  w.chordwise = {geometry::Spacing::Kind::kUniform, nc, {}};
  w.spanwise = {{spanwise, ns, {}}};
  return w;
}

// a swept, tapered wing with dihedral (non-planar pairs) and a coplanar tail, half model
geometry::Mesh wing_and_tail(double scale) {
  using geometry::Spacing;
  return geometry::build_mesh(
      {surface("wing", {0.0, 0.0, 0.0}, 1.2, {0.9, 4.0, 0.4}, 0.6, 4, Spacing::Kind::kCosine, 8, scale),
       surface("tail", {4.0, 0.0, 0.6}, 0.7, {4.5, 1.5, 0.6}, 0.4, 3, Spacing::Kind::kUniform, 4, scale)},
      geometry::Symmetry::kSymmetric);
}

double max_relative_difference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}
}  // namespace

// D is dimensionless: scaling every length and b by 3 leaves it unchanged in exact arithmetic, so
// the scalar fill's change under that scaling is its own rounding floor. The SIMD fill must agree
// with the scalar one to 1e-13 of max |D|, or to that floor where the floor is higher (the quartic
// fit's fourth difference over a short doublet line at large k amplifies the samples' rounding).
TEST(KernelBatch, TheSimdFillEqualsTheScalarFill) {
  const auto mesh = wing_and_tail(1.0), mesh3 = wing_and_tail(3.0);
  const std::vector<double> ks{0.0, 0.05, 0.5, 2.0, 6.0};
  for (const auto approx : {aero::DlmOptions::Approximation::kQuadratic, aero::DlmOptions::Approximation::kQuartic}) {
    aero::DlmOptions o;
    o.mach = 0.8;
    o.reference_semichord = 0.45;
    o.approximation = approx;
    o.simd = false;
    const auto scalar = aero::doublet_lattice_aic_set(mesh, ks, o);
    o.reference_semichord *= 3.0;
    const auto scaled = aero::doublet_lattice_aic_set(mesh3, ks, o);
    o.reference_semichord /= 3.0;
    o.simd = true;
    const auto simd = aero::doublet_lattice_aic_set(mesh, ks, o);
    ASSERT_EQ(simd.size(), ks.size());
    for (std::size_t m = 0; m < ks.size(); ++m) {
      const double e = max_relative_difference(simd[m], scalar[m]);
      const double floor = max_relative_difference(scaled[m], scalar[m]);
      std::printf("%s k %.2f: max |D_simd - D_scalar| / max |D| = %.3e; scalar rounding floor (lengths x 3) %.3e\n",
                  approx == aero::DlmOptions::Approximation::kQuartic ? "quartic  " : "quadratic", ks[m], e, floor);
      EXPECT_LT(e, std::max(1e-13, floor));
    }
  }
}
