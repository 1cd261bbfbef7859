// E_n(z) against quadrature (Boost.Math as the oracle) and tabulated values (Abramowitz & Stegun
// Table 5.1 / 5.4).
#include <gtest/gtest.h>

#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/special_functions/expint.hpp>
#include <cmath>
#include <complex>
#include <cstdio>

#include "brace/core/error.hpp"
#include "brace/core/special_functions.hpp"

namespace {
using cd = std::complex<double>;
}

TEST(SpecialFunctions, ExponentialIntegralOnTheImaginaryAxisAgainstQuadrature) {
  // E3(-i phi) = i e^{i phi} int_0^inf e^{-phi s} (1 + i s)^{-3} ds (contour t = 1 + i s); phi
  // on both sides of the series / continued-fraction switch (|z| + Re z = 7).
  boost::math::quadrature::exp_sinh<double> q;
  for (double phi : {0.05, 0.5, 1.9, 2.1, 5.0, 6.9, 7.1, 30.0}) {
    auto f = [&](double s, bool re) {
      const cd v = std::exp(-phi * s) / std::pow(cd(1.0, s), 3);
      return re ? v.real() : v.imag();
    };
    const cd integral(q.integrate([&](double s) { return f(s, true); }),
                      q.integrate([&](double s) { return f(s, false); }));
    const cd ref = cd(0.0, 1.0) * std::exp(cd(0.0, phi)) * integral;
    const cd ours = brace::exponential_integral(3, cd(0.0, -phi));
    std::printf("E3(-i %g) = %.17g %+.17gi (quadrature %.17g %+.17gi)\n", phi, ours.real(), ours.imag(), ref.real(),
                ref.imag());
    EXPECT_LT(std::abs(ours - ref), 1e-12 * std::max(1.0, std::abs(ref))) << "phi = " << phi;
  }
}

TEST(SpecialFunctions, ExponentialIntegralOnTheRealAxis) {
  // Boost's expint(n, x) for real x > 0, both branches of the algorithm. The bound is the
  // header's: the series' cancellation, e^{2x} x roundings (below 1e-12 at the switch 2x = 7),
  // the continued fraction to 1e-14.
  double worst_series = 0.0, worst_cf = 0.0;
  for (int n : {1, 2, 3, 5, 9})
    for (double x : {0.01, 0.5, 1.0, 2.0, 3.0, 3.45, 3.55, 6.0, 8.0, 20.0}) {
      const double ref = boost::math::expint(n, x);
      const cd ours = brace::exponential_integral(n, x);
      const double rel = std::abs(ours.real() - ref) / ref;
      const double bound = 2.0 * x < 7.0 ? 2.2e-16 * std::exp(2.0 * x) * std::max(x, 1.0) * 4.0 : 1e-14;
      (2.0 * x < 7.0 ? worst_series : worst_cf) = std::max(2.0 * x < 7.0 ? worst_series : worst_cf, rel);
      EXPECT_LT(rel, bound) << "n = " << n << ", x = " << x;
      EXPECT_LT(rel, 1e-12) << "n = " << n << ", x = " << x;
      EXPECT_EQ(ours.imag(), 0.0);
    }
  std::printf("largest relative error against Boost: series %.3e, continued fraction %.3e\n", worst_series, worst_cf);
  // A&S Table 5.1: E1(1) = 0.219383934395520; E_n(0) = 1/(n-1)
  EXPECT_NEAR(brace::exponential_integral(1, 1.0).real(), 0.219383934395520, 1e-14);
  EXPECT_NEAR(brace::exponential_integral(3, 0.0).real(), 0.5, 1e-15);
  EXPECT_THROW(static_cast<void>(brace::exponential_integral(1, 0.0)), brace::ArgumentError);
  EXPECT_THROW(static_cast<void>(brace::exponential_integral(0, 1.0)), brace::ArgumentError);
}
