#include "brace/core/special_functions.hpp"

#include <cmath>
#include <string>

#include "brace/core/error.hpp"

namespace brace {

namespace {

using cd = std::complex<double>;
constexpr double kEulerGamma = 0.57721566490153286061;

// A&S 5.1.12: E_n(z) = (-z)^{n-1} / (n-1)! (-ln z + psi(n)) - sum_{m != n-1} (-z)^m / ((m - n + 1) m!).
cd series(int n, cd z) {
  cd sum = n > 1 ? cd(1.0 / (n - 1)) : -std::log(z) - kEulerGamma;
  cd fact = 1.0;
  for (int i = 1; i < 500; ++i) {
    fact *= -z / static_cast<double>(i);
    cd del;
    if (i != n - 1) {
      del = -fact / static_cast<double>(i - n + 1);
    } else {
      double psi = -kEulerGamma;
      for (int j = 1; j < n; ++j) psi += 1.0 / j;
      del = fact * (-std::log(z) + psi);
    }
    sum += del;
    if (std::abs(del) < 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

// A&S 5.1.22 by the modified Lentz method.
cd continued_fraction(int n, cd z) {
  cd b = z + static_cast<double>(n), c = 1e300, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -static_cast<double>(i) * (n - 1 + i);
    b += 2.0;
    d = 1.0 / (an * d + b);
    c = b + an / c;
    const cd del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  return h * std::exp(-z);
}

}  // namespace

std::complex<double> exponential_integral(int n, std::complex<double> z) {
  if (n < 1) throw ArgumentError("exponential_integral: n = " + std::to_string(n) + " must be >= 1");
  if (z == cd(0.0)) {
    if (n == 1) throw ArgumentError("exponential_integral: E_1(0) is infinite");
    return 1.0 / static_cast<double>(n - 1);
  }
  return std::abs(z) + z.real() < 7.0 ? series(n, z) : continued_fraction(n, z);
}

}  // namespace brace
