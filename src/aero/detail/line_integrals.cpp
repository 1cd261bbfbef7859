#include "aero/detail/line_integrals.hpp"

#include <cmath>

namespace brace::aero::detail {

namespace {
// The antiderivatives from at = atan(v/z) and lq = ln(v^2 + z^2), z > 0.
std::array<double, 5> planar_from(double v, double z, double at, double lq) noexcept {
  const double z2 = z * z;
  return {at / z, 0.5 * lq, v - z * at, 0.5 * v * v - 0.5 * z2 * lq, v * v * v / 3.0 - z2 * v + z2 * z * at};
}

std::array<double, 5> nonplanar_from(double v, double z, double at, double lq) noexcept {
  const double z2 = z * z;
  const double q = v * v + z2;
  return {v / (2.0 * z2 * q) + at / (2.0 * z2 * z), -1.0 / (2.0 * q), at / (2.0 * z) - v / (2.0 * q),
          0.5 * lq + z2 / (2.0 * q), v - 1.5 * z * at + z2 * v / (2.0 * q)};
}
}  // namespace

std::array<double, 5> planar_antiderivatives(double v, double z) noexcept {
  if (z == 0.0) {
    if (v == 0.0) return {0.0, 0.0, v, 0.5 * v * v, v * v * v / 3.0};
    return {-1.0 / v, std::log(std::abs(v)), v, 0.5 * v * v, v * v * v / 3.0};
  }
  return planar_from(v, z, std::atan(v / z), std::log(v * v + z * z));
}

std::array<double, 5> nonplanar_antiderivatives(double v, double z) noexcept {
  return nonplanar_from(v, z, std::atan(v / z), std::log(v * v + z * z));
}

LineIntegrals line_integrals(double yb, double zb, double e) noexcept {
  LineIntegrals L;
  const double z = std::abs(zb);
  L.coplanar = z <= 1e-7 * e;
  auto planar = [&](double v) {
    if (L.coplanar && std::abs(v) <= 1e-12 * e) return std::array<double, 5>{0.0, 0.0, v, 0.5 * v * v, v * v * v / 3.0};
    return planar_antiderivatives(v, L.coplanar ? 0.0 : z);
  };
  const double v1 = e - yb, v0 = -e - yb;
  if (L.coplanar) {
    const auto p1 = planar(v1), p0 = planar(v0);
    for (int p = 0; p < 5; ++p) L.planar[p] = p1[p] - p0[p];
    return L;
  }
  // both families at once: one atan and one log per end
  for (int end = 0; end < 2; ++end) {
    const double v = end == 0 ? v1 : v0, sign = end == 0 ? 1.0 : -1.0;
    const double at = std::atan(v / z), lq = std::log(v * v + z * z);
    const auto pl = planar_from(v, z, at, lq), np = nonplanar_from(v, z, at, lq);
    for (int p = 0; p < 5; ++p) {
      L.planar[p] += sign * pl[p];
      L.nonplanar[p] += sign * np[p];
    }
  }
  return L;
}

}  // namespace brace::aero::detail
