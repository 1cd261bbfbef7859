#pragma once
/// \file
/// Special functions the kernels need and the standard library lacks for complex arguments.

#include <complex>

namespace brace {

/// The generalized exponential integral E_n(z) = int_1^inf e^{-z t} t^{-n} dt, n >= 1, on the
/// principal branch (cut along z < 0; Im z = -0 lies below it): by its power series where
/// |z| + Re z < 7 (Abramowitz & Stegun 5.1.12) and by the continued fraction otherwise (A&S
/// 5.1.22, modified Lentz). Accuracy: the series' terms grow to about e^{|z|} while the sum is
/// of the size e^{-Re z} / |z|, so its cancellation costs up to e^{|z| + Re z} |z| roundings,
/// below 1e-12 relative at the switch (measured against Boost.Math in
/// tests/unit/core/test_special_functions.cpp); the continued fraction is good to ~1e-15.
/// E_n(0) = 1/(n-1) for n >= 2. Throws ArgumentError for n < 1 and for E_1(0) (infinite).
[[nodiscard]] std::complex<double> exponential_integral(int n, std::complex<double> z);

}  // namespace brace
