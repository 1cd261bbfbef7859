#pragma once
/// \file
/// The two classic exponential fits of F(u) = 1 - u / sqrt(1 + u^2), u >= 0, used for the
/// incomplete cylindrical functions of the Landahl kernel (aero/kernel.hpp):
///   Laschka:   F ~ sum_{n=1}^{11} a_n e^{-n c u},        c = 0.372;
///   Desmarais: F ~ sum_{n=1}^{12} a_n e^{-2^n b u},      b = 0.009054814793 (D12.1);
/// coefficients as printed in ../shared/reference/README.md. Shared by the scalar kernel
/// (kernel.cpp) and the batched one (kernel_batch.cpp). Private to brace_aero.

#include <array>
#include <cstddef>

namespace brace::aero::detail {

inline constexpr double kLaschkaC = 0.372;
inline constexpr double kDesmaraisB = 0.009054814793;
inline constexpr std::array<double, 11> kLaschka{0.24186198, -2.7918027, 24.991079,  -111.59196,
                                                 271.43549,  -305.75288, -41.183630, 545.98537,
                                                 -644.78155, 328.72755,  -64.279511};
inline constexpr std::array<double, 12> kDesmarais{
    0.000319759140,  -0.000055461471, 0.002726074362, 0.005749551566, 0.031455895072,  0.106031126212,
    0.406838011567,  0.798112357155,  -0.417749229098, 0.077480713894, -0.012677284771, 0.001787032960};

/// The exponents p_n of either fit (n = 0 .. N-1).
template <std::size_t N>
constexpr std::array<double, N> fit_exponents(bool laschka) {
  std::array<double, N> p{};
  double two_n = 2.0;
  for (std::size_t n = 0; n < N; ++n, two_n *= 2.0)
    p[n] = laschka ? (static_cast<double>(n) + 1.0) * kLaschkaC : two_n * kDesmaraisB;
  return p;
}
inline constexpr auto kLaschkaP = fit_exponents<11>(true);
inline constexpr auto kDesmaraisP = fit_exponents<12>(false);

}  // namespace brace::aero::detail
