#include "brace/aero/kernel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "aero/detail/kernel_fits.hpp"
#include "brace/core/error.hpp"
#include "brace/core/gauss_legendre.hpp"
#include "brace/core/special_functions.hpp"

namespace brace::aero {

namespace {
using cd = std::complex<double>;
constexpr cd kI{0.0, 1.0};

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[320];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// The exponential fits of 1 - u / sqrt(1 + u^2) (aero/detail/kernel_fits.hpp).
using detail::kDesmarais;
using detail::kDesmaraisP;
using detail::kLaschka;
using detail::kLaschkaP;

// ---------------------------------------------------------------------------------------------
// Quadrature (the reference)

// Complex adaptive Gauss-Legendre of f over [a, b] (real and imaginary parts together).
template <class F>
cd integrate_complex(F f, double a, double b) {
  const auto re = integrate_adaptive([&](double x) { return f(x).real(); }, a, b, 1e-14, 4000);
  const auto im = integrate_adaptive([&](double x) { return f(x).imag(); }, a, b, 1e-14, 4000);
  return {re.value, im.value};
}

// (1 + u^2)^{-p/2} for complex u, on the principal branch (cuts on the imaginary axis beyond +-i).
cd power_factor(cd u, double p) { return std::exp(-0.5 * p * std::log(1.0 + u * u)); }

// I(u1, k) for u1 >= 0, k >= 0 real, by the real segment [u1, a] and the ray a - i t.
cd quadrature(double u1, double k, double p) {
  const double a = std::max(u1, 1.0);
  cd s = 0.0;
  if (a > u1) s += integrate_complex([&](double u) { return std::exp(-kI * k * u) * power_factor(u, p); }, u1, a);
  // ray: u = a - i t, du = -i dt, e^{-i k u} = e^{-i k a} e^{-k t}; map t = c tau / (1 - tau)
  const double c = 1.0 / (1.0 + k);
  const cd ray = integrate_complex(
      [&](double tau) -> cd {
        if (tau >= 1.0) return 0.0;
        const double t = c * tau / (1.0 - tau), dt = c / ((1.0 - tau) * (1.0 - tau));
        return std::exp(-k * t) * power_factor(cd(a, -t), p) * dt;
      },
      0.0, 1.0);
  return s - kI * std::exp(-kI * k * a) * ray;
}

// I(u1, sigma) for any real u1 and Re sigma >= 0, sigma != 0: the real segment [u1, a], a =
// max(u1, 1), then the ray u = a + t d, d = conj(sigma)/|sigma|, on which e^{-sigma u} =
// e^{-sigma a} e^{-|sigma| t}. The ray stays in Re u >= a > 0, so it crosses no branch cut and
// the sector between it and the real axis holds no singularity (+-i).
cd quadrature_complex(double u1, cd sigma, double p) {
  const double a = std::max(u1, 1.0), m = std::abs(sigma);
  const cd d = std::conj(sigma) / m;
  cd s = 0.0;
  if (a > u1) s += integrate_complex([&](double u) { return std::exp(-sigma * u) * power_factor(u, p); }, u1, a);
  const double c = 1.0 / (1.0 + m);
  const cd ray = integrate_complex(
      [&](double tau) -> cd {
        if (tau >= 1.0) return 0.0;
        const double t = c * tau / (1.0 - tau), dt = c / ((1.0 - tau) * (1.0 - tau));
        return std::exp(-m * t) * power_factor(a + t * d, p) * dt;
      },
      0.0, 1.0);
  return s + d * std::exp(-sigma * a) * ray;
}

// ---------------------------------------------------------------------------------------------
// Exponential fits. F(u) = 1 - u/sqrt(1+u^2) ~ sum a_n e^{-p_n u} (u >= 0); with
// J0 = int_{u1}^inf e^{-sigma u} F du, J1 = int_{u1}^inf u e^{-sigma u} F du (sigma = i k1):
//   I1   = e^{-sigma u1} F(u1) - sigma J0,
//   3 I2 = e^{-sigma u1} [(2 + sigma u1) F(u1) - u1 (1+u1^2)^{-3/2}] - sigma J0 - sigma^2 J1,
// (integration by parts with F' = -(1+u^2)^{-3/2} and 3 (1+u^2)^{-5/2} = 2 (1+u^2)^{-3/2} +
// d/du[u (1+u^2)^{-3/2}]), and for the fit, with q_n = p_n + sigma and E = e^{-sigma u1},
//   J0 = E S0, J1 = E (u1 S0 + S1), S0 = sum w_n / q_n, S1 = sum w_n / q_n^2, w_n = a_n e^{-p_n u1}.

// Real k >= 0, u1 >= 0; optionally (neg) also the value at 0 for the u1 < 0 reflection
// I(-u) = I(0) + conj(I(0)) - conj(I(u)) (real k: int_{-u}^{0} = conj int_0^{u}).
// Desmarais: e^{-2^n b u1} = (e^{-2 b u1})^{2^(n-1)}, one exp and 11 squarings; Laschka:
// e^{-n c u1} = (e^{-c u1})^n, one exp and 10 products. With 1/q = (p - i k) d, d = 1/(p^2 + k^2):
//   S0 = A - i k B,  S1 = C - 2 i k D,  A = sum w p d, B = sum w d, C = sum w (p^2 - k^2) d^2,
//   D = sum w p d^2.
// Flops for Desmarais (u1 >= 0): 11 (squarings) + 12 x [1 mul w, 1 fma p^2+k^2, 1 div, 1 mul wd,
// 2 (A), 1 (B), 1 mul wd^2, 2 (C, p^2-k^2 from a precomputed p^2 and k^2 once), 2 (D)] = 11 + 12 x 12
// = 155, plus 1 exp, 1 sincos, 1 sqrt, 1 div and ~35 for F, f3 and the complex assembly: ~190
// flops and three transcendental calls. u1 < 0 adds 12 x 7 for the sums at u1 = 0 (w = a_n).
template <std::size_t N>
IncompleteCylindrical fitted_real(double u, double k, const std::array<double, N>& a, const std::array<double, N>& p,
                                  bool squaring, bool neg) {
  const double k2 = k * k;
  std::array<double, N> e;
  e[0] = std::exp(-p[0] * u);
  for (std::size_t n = 1; n < N; ++n) e[n] = squaring ? e[n - 1] * e[n - 1] : e[n - 1] * e[0];
  double A = 0, B = 0, C = 0, D = 0, A0 = 0, B0 = 0, C0 = 0, D0 = 0;
  for (std::size_t n = 0; n < N; ++n) {
    const double pp = p[n] * p[n];
    const double d = 1.0 / (pp + k2);
    const double dd = d * d, pmk = pp - k2;
    const double wd = a[n] * e[n] * d, wdd = wd * d;
    A += wd * p[n];
    B += wd;
    C += wdd * pmk;
    D += wdd * p[n];
    if (neg) {
      const double ad = a[n] * d, add = a[n] * dd;
      A0 += ad * p[n];
      B0 += ad;
      C0 += add * pmk;
      D0 += add * p[n];
    }
  }
  const double s2 = 1.0 + u * u, s = std::sqrt(s2);
  const double f = 1.0 / (s * (s + u));  // 1 - u/s without cancellation
  const double f3 = 1.0 / (s2 * s);
  const cd S0(A, -k * B), S1(C, -2.0 * k * D);
  const cd E(std::cos(k * u), -std::sin(k * u));
  IncompleteCylindrical r;
  r.i1 = E * (f - kI * k * S0);
  r.i2 = E * (cd(2.0 * f - u * f3, k * u * f) - kI * k * S0 + k2 * (u * S0 + S1)) / 3.0;
  if (neg) {
    const cd T0(A0, -k * B0), T1(C0, -2.0 * k * D0);
    const cd j1 = 1.0 - kI * k * T0, j2 = (2.0 - kI * k * T0 + k2 * T1) / 3.0;
    r.i1 = 2.0 * j1.real() - std::conj(r.i1);
    r.i2 = 2.0 * j2.real() - std::conj(r.i2);
  }
  return r;
}

// Complex sigma: the same sums with complex q_n = p_n + sigma (1/q by conj(q)/|q|^2, not the
// library's careful complex division). For u1 < 0,
//   I(u1, sigma) = I(0, sigma) + I(0, -sigma) - I(|u1|, -sigma)
// (the last two are int_0^{|u1|} e^{sigma v} f(v) dv by the same fit); one loop for the three.
cd inverse(cd q) {
  const double d = 1.0 / (q.real() * q.real() + q.imag() * q.imag());
  return {q.real() * d, -q.imag() * d};
}

IncompleteCylindrical from_sums(double u, cd sigma, cd S0, cd S1) {
  const double s2 = 1.0 + u * u, s = std::sqrt(s2);
  const double f = 1.0 / (s * (s + u)), f3 = 1.0 / (s2 * s);
  const cd E = std::exp(-sigma * u);
  return {E * (f - sigma * S0),
          E * ((2.0 + sigma * u) * f - u * f3 - sigma * S0 - sigma * sigma * (u * S0 + S1)) / 3.0};
}

template <std::size_t N>
IncompleteCylindrical fitted_complex(double u1, cd sigma, const std::array<double, N>& a,
                                     const std::array<double, N>& p, bool squaring) {
  const double u = std::abs(u1);
  const double e1 = std::exp(-p[0] * u);
  double e = e1;
  if (u1 >= 0.0) {
    cd S0 = 0.0, S1 = 0.0;
    for (std::size_t n = 0; n < N; ++n) {
      const cd iq = inverse(p[n] + sigma), w = a[n] * e * iq;
      S0 += w;
      S1 += w * iq;
      e = squaring ? e * e : e * e1;
    }
    return from_sums(u, sigma, S0, S1);
  }
  cd P0 = 0.0, P1 = 0.0, M0 = 0.0, M1 = 0.0, U0 = 0.0, U1 = 0.0;  // at (0, sigma), (0, -sigma), (|u1|, -sigma)
  for (std::size_t n = 0; n < N; ++n) {
    const cd ip = inverse(p[n] + sigma), im = inverse(p[n] - sigma);
    const cd wp = a[n] * ip, wm = a[n] * im, wu = e * wm;
    P0 += wp;
    P1 += wp * ip;
    M0 += wm;
    M1 += wm * im;
    U0 += wu;
    U1 += wu * im;
    e = squaring ? e * e : e * e1;
  }
  const auto z = from_sums(0.0, sigma, P0, P1), zm = from_sums(0.0, -sigma, M0, M1), um = from_sums(u, -sigma, U0, U1);
  return {z.i1 + zm.i1 - um.i1, z.i2 + zm.i2 - um.i2};
}

IncompleteCylindrical steady(double u1);

// ---------------------------------------------------------------------------------------------
// kSeries (docs/theory/kernel-series.md). sigma = i k1, f_p(u) = (1 + u^2)^{-p/2}, p = 3 (I1), 5 (I2).
// Computed for Im sigma >= 0 (omega >= 0); Im sigma < 0 by conjugation.
constexpr double kEulerGamma = 0.57721566490153286061;
constexpr double kTailStart = 2.0;    // |u1| >= this: the inverse-power (tail) series
constexpr double kSplitSigma = 2.0;   // |sigma| <= this (and |u1| < kTailStart): split at u1 = 0
constexpr double kAsymptotic = 40.0;  // |sigma| sqrt(1 + u1^2) >= this: the asymptotic form
constexpr double kEps = 1e-17;

// E_n(z): brace::exponential_integral (core/special_functions.hpp).
cd expint(int n, cd z) { return exponential_integral(n, z); }

// E_n(z) for n = n_lo .. n_hi: one direct value at n0 ~ |z| and the recurrence
// E_{n+1} = (e^{-z} - z E_n)/n upward (stable for n > |z|) and downward (stable for n < |z|).
void expint_table(int n_lo, int n_hi, cd z, cd* e) {
  const int n0 = std::clamp(static_cast<int>(std::abs(z)), n_lo, n_hi);
  const cd ez = std::exp(-z);
  e[n0 - n_lo] = expint(n0, z);
  for (int n = n0; n < n_hi; ++n) e[n + 1 - n_lo] = (ez - z * e[n - n_lo]) / static_cast<double>(n);
  for (int n = n0 - 1; n >= n_lo; --n) e[n - n_lo] = (ez - static_cast<double>(n) * e[n + 1 - n_lo]) / z;
}

// Tail series, |u| >= kTailStart: f_p(u) = sum_m c_m |u|^{-p-2m}, c_m = binom(-p/2, m), so
// int_{|u|}^inf e^{-z t / |u|} f_p(t) dt = sum_m c_m |u|^{1-p-2m} E_{p+2m}(z), z = sigma u.
// Returns {p = 3, p = 5} at z = sigma u: I(u) for u > 0 and J(u) = int_{-inf}^{u} for u < 0.
std::array<cd, 2> tail(double u, cd sigma) {
  const double a = std::abs(u), x = 1.0 / (a * a);
  const cd z = sigma * u;
  constexpr int kMax = 60;
  std::array<cd, kMax + 6> e;
  // terms fall like x^m |E_{p+2m}|; enough terms for 1e-17 at a = kTailStart, with margin
  const int m_max = std::min(kMax / 2, 4 + static_cast<int>(std::ceil(-39.0 / std::log(x))));
  expint_table(3, 5 + 2 * m_max, z, e.data());
  std::array<cd, 2> out{};
  for (int ip = 0; ip < 2; ++ip) {
    const double p = ip == 0 ? 3.0 : 5.0;
    double c = 1.0, w = std::pow(a, 1.0 - p);
    cd sum = 0.0;
    for (int m = 0; m <= m_max; ++m) {
      const cd term = c * w * e[static_cast<std::size_t>(2 * m + 2 * ip)];
      sum += term;
      if (m > 2 && std::abs(term) < kEps * std::abs(sum)) break;
      c *= (-0.5 * p - m) / (m + 1.0);
      w *= x;
    }
    out[static_cast<std::size_t>(ip)] = sum;
  }
  return out;
}

// K0(z), K1(z) for Re z >= 0, z != 0: ascending series (|z| <= 2, with the logarithm explicit) or
// Steed's continued fraction CF2 (Temme 1975; Numerical Recipes' bessik) for |z| > 2.
void bessel_k01(cd z, cd& k0, cd& k1) {
  if (std::abs(z) <= 2.0) {
    const cd t = 0.25 * z * z, lg = std::log(0.5 * z);
    cd term = 1.0, i0 = 1.0, s0 = 0.0, zk1 = 1.0;  // zk1 = z K1(z)
    double h = 0.0;                                // harmonic number H_j
    for (int j = 0; j < 60; ++j) {
      // term = t^j / (j!)^2
      const double psi1 = -kEulerGamma + h, psi2 = psi1 + 1.0 / (j + 1.0);
      const cd t1 = term * t / (j + 1.0);  // t^{j+1} / (j! (j+1)!)
      zk1 += t1 * (2.0 * lg - psi1 - psi2);
      term *= t / ((j + 1.0) * (j + 1.0));
      h += 1.0 / (j + 1.0);
      i0 += term;
      s0 += term * h;
      if (std::abs(term) < kEps) break;
    }
    k0 = -(lg + kEulerGamma) * i0 + s0;
    k1 = zk1 / z;
    return;
  }
  cd b = 2.0 * (1.0 + z), d = 1.0 / b, h = d, delh = d, q1 = 0.0, q2 = 1.0;
  const double a1 = 0.25;
  cd q = a1, c = a1, s = 1.0 + q * delh;
  double a = -a1;
  for (int i = 1; i < 2000; ++i) {
    a -= 2.0 * i;
    c = -a * c / (i + 1.0);
    const cd qnew = (q1 - b * q2) / a;
    q1 = q2;
    q2 = qnew;
    q += c * qnew;
    b += 2.0;
    d = 1.0 / (b + a * d);
    delh = (b * d - 1.0) * delh;
    h += delh;
    const cd dels = q * delh;
    s += dels;
    if (std::abs(dels) < 1e-17 * std::abs(s)) break;
  }
  h = a1 * h;
  k0 = std::sqrt(std::numbers::pi / (2.0 * z)) * std::exp(-z) / s;
  k1 = k0 * (z + 0.5 - h) / z;
}

// W_p(sigma) = int_{-inf}^{inf} e^{-sigma u} f_p(u) du (continued from sigma = i k): Basset's
// integral, W3 = 2 k K1(k), W5 = (2/3) k^2 K2(k) = (2/3) (k^2 K0 + 2 k K1), k = -i sigma.
// It holds the whole non-analytic (log sigma = log r1 + const) part of I.
std::array<cd, 2> whole_line(cd sigma) {
  const cd k = -kI * sigma;
  cd k0, k1;
  bessel_k01(k, k0, k1);
  const cd kk1 = k * k1;
  return {2.0 * kk1, (2.0 / 3.0) * (k * k * k0 + 2.0 * kk1)};
}

// L_p(sigma) = I_p(0, sigma), the Laplace transform of f_p, |sigma| small. For p = 1 it is
// (pi/2)[H_0(sigma) - Y_0(sigma)] (Struve, Bessel; Gradshteyn & Ryzhik 3.752); f_3 = d/du[u f_1]
// gives L_3 = -sigma L_1' = (pi/2) sigma [H_1 - Y_1] - sigma, and 3 f_5 = 2 f_3 + d/du[u f_3] gives
// 3 L_5 = 2 L_3 - sigma L_3'. With the ascending series of H_1, Y_1 (A&S 12.1.3, 9.1.11), t = sigma^2/4:
//   L_3 = 1 - sigma + sum_m h_m sigma^{2m+3} + sum_k c_k sigma^{2k+2} [d_k - 2 ln(sigma/2)],
//   3 L_5 = 2 - sigma - sum_m (2m+1) h_m sigma^{2m+3} + sum_k c_k sigma^{2k+2} [2 - 2k (d_k - 2 ln(sigma/2))],
// h_0 = 1/3, h_{m+1} = -h_m / (4 (m+3/2)(m+5/2)); c_k = (-1)^k / (4^{k+1} k! (k+1)!);
// d_k = psi(k+1) + psi(k+2). The singular part is the logarithm: -ln(sigma/2) sigma J_1(sigma) in L_3,
// with ln sigma = ln r1 + ln(s/U); the rest is a regular power series.
std::array<cd, 2> laplace_at_zero(cd sigma) {
  const cd s2 = sigma * sigma, lg = 2.0 * std::log(0.5 * sigma);
  cd l3 = 1.0 - sigma, l5 = 2.0 - sigma;
  cd hm = sigma * s2 / 3.0;             // h_m sigma^{2m+3}
  cd ck = 0.25 * s2;                    // c_k sigma^{2k+2}
  double dk = 1.0 - 2.0 * kEulerGamma;  // psi(1) + psi(2)
  for (int j = 0; j < 60; ++j) {
    const cd a = hm, b = ck * (dk - lg);
    l3 += a + b;
    l5 += -(2.0 * j + 1.0) * a + ck * 2.0 - 2.0 * j * b;
    if (std::abs(a) + std::abs(ck) * (1.0 + std::abs(dk - lg)) < kEps * std::abs(l3)) break;
    hm *= -s2 / (4.0 * (j + 1.5) * (j + 2.5));
    ck *= -s2 / (4.0 * (j + 1.0) * (j + 2.0));
    dk += 1.0 / (j + 1.0) + 1.0 / (j + 2.0);
  }
  return {l3, l5 / 3.0};
}

// int_a^b e^{-sigma u} f_p(u) du on the real axis, p = 3 and 5 together: composite 12-point
// Gauss-Legendre on panels of length <= min(0.5, 3/|sigma|). The integrand is entire in u but for
// the poles-branch points +-i, at distance >= 1 from every panel (Bernstein ellipse parameter >= 7.9,
// error < 7.9^-24), and |sigma| h / 2 <= 1.5 bounds the exponential's part by 1.5^24 / 24! ~ 3e-20.
std::array<cd, 2> segment(double a, double b, cd sigma) {
  std::array<cd, 2> out{};
  if (a == b) return out;
  const double len = b - a;
  const int n_panel =
      std::max(1, static_cast<int>(std::ceil(std::abs(len) / std::min(0.5, 3.0 / (std::abs(sigma) + 1e-300)))));
  const double h = len / n_panel;
  const GaussRule& g = gauss_legendre(12);
  std::array<cd, 12> node_factor;  // e^{-sigma h (x_i + 1)/2} (the same on every panel)
  for (std::size_t i = 0; i < 12; ++i)
    node_factor[i] = 0.5 * h * g.weights[i] * std::exp(-sigma * (0.5 * h * (g.nodes[i] + 1.0)));
  const cd step = std::exp(-sigma * h);
  cd start = std::exp(-sigma * a);
  for (int j = 0; j < n_panel; ++j) {
    const double u0 = a + j * h;
    cd s3 = 0.0, s5 = 0.0;
    for (std::size_t i = 0; i < 12; ++i) {
      const double u = u0 + 0.5 * h * (g.nodes[i] + 1.0), q = 1.0 + u * u;
      const double f3 = 1.0 / (q * std::sqrt(q));
      s3 += node_factor[i] * f3;
      s5 += node_factor[i] * (f3 / q);
    }
    out[0] += start * s3;
    out[1] += start * s5;
    start *= step;
  }
  return out;
}

// Asymptotic form for |sigma| rho >> 1, rho = sqrt(1 + u1^2) (the distance to +-i):
//   I_p(u1) ~ e^{-sigma u1} sum_n f_p^{(n)}(u1) / sigma^{n+1}  [+ W_p(sigma) when the steepest-descent
// ray from u1 (direction conj(sigma)) has swept past -i], with
//   (1+u^2) f^{(n+1)} + (2n+p) u f^{(n)} + n (n+p-1) f^{(n-1)} = 0, truncated at its smallest term.
std::array<cd, 2> asymptotic(double u1, cd sigma, bool& ok) {
  std::array<cd, 2> out{};
  const double q = 1.0 + u1 * u1;
  const cd inv = 1.0 / sigma;
  ok = true;
  for (int ip = 0; ip < 2; ++ip) {
    const double p = ip == 0 ? 3.0 : 5.0;
    cd gm = 0.0, g = std::pow(q, -0.5 * p) * inv;  // g_n = f^{(n)} / sigma^{n+1}
    cd sum = g;
    double last = std::abs(g), prev = last;  // (odd terms vanish at u1 = 0: compare pairs)
    bool converged = false;
    for (int n = 0; n < 200; ++n) {
      const cd gn = -((2.0 * n + p) * u1 * g + n * (n + p - 1.0) * gm * inv) * inv / q;
      const double a = std::abs(gn);
      if (n > 0 && a + last > last + prev) break;  // smallest (pair of) terms reached
      sum += gn;
      gm = g;
      g = gn;
      prev = last;
      last = a;
      if (a + prev < 1e-17 * std::abs(sum)) {
        converged = true;
        break;
      }
    }
    if (!converged && last > 1e-14 * std::abs(sum)) ok = false;
    out[static_cast<std::size_t>(ip)] = std::exp(-sigma * u1) * sum;
  }
  // -i swept: arg(-i - u1) lies between -arg(sigma) and 0 (Im sigma >= 0 here)
  if (std::atan2(-1.0, -u1) > -std::arg(sigma)) {
    const auto w = whole_line(sigma);
    out[0] += w[0];
    out[1] += w[1];
  }
  return out;
}

IncompleteCylindrical series_upper(double u1, cd sigma) {
  const double a = std::abs(u1);
  if (a >= kTailStart) {
    const auto t = tail(u1, sigma);
    if (u1 > 0.0) return {t[0], t[1]};
    const auto w = whole_line(sigma);
    return {w[0] - t[0], w[1] - t[1]};
  }
  const double m = std::abs(sigma);
  if (m * std::sqrt(1.0 + u1 * u1) >= kAsymptotic) {
    bool ok = false;
    const auto r = asymptotic(u1, sigma, ok);
    if (ok) return {r[0], r[1]};
  }
  if (m <= kSplitSigma) {  // I(u1) = I(0) - int_0^{u1}
    const auto l = laplace_at_zero(sigma), g = segment(0.0, u1, sigma);
    return {l[0] - g[0], l[1] - g[1]};
  }
  if (sigma.real() >= 0.0) {  // I(u1) = I(U0) + int_{u1}^{U0}
    const auto t = tail(kTailStart, sigma), g = segment(u1, kTailStart, sigma);
    return {t[0] + g[0], t[1] + g[1]};
  }
  // Re sigma < 0 (e^{-sigma u} grows with u): I(u1) = W - J(-U0) - int_{-U0}^{u1}
  const auto w = whole_line(sigma), t = tail(-kTailStart, sigma), g = segment(-kTailStart, u1, sigma);
  return {w[0] - t[0] - g[0], w[1] - t[1] - g[1]};
}

IncompleteCylindrical series(double u1, cd sigma) {
  if (sigma == 0.0) return steady(u1);
  if (sigma.imag() < 0.0) {  // (the cut sigma < 0 is taken from above: omega -> +0)
    const auto r = series_upper(u1, std::conj(sigma));
    return {std::conj(r.i1), std::conj(r.i2)};
  }
  return series_upper(u1, cd(sigma.real(), std::abs(sigma.imag())));
}

IncompleteCylindrical steady(double u1) {  // k1 = 0: closed forms (reference/README.md)
  const double s = std::sqrt(1.0 + u1 * u1);
  return {cd(1.0 - u1 / s), cd(2.0 / 3.0 - u1 / s + u1 * u1 * u1 / (3.0 * s * s * s))};
}

IncompleteCylindrical real_frequency(double u1, double k, KernelIntegrals m) {
  if (k == 0.0) return steady(u1);
  const bool neg = u1 < 0.0;
  const double u = std::abs(u1);
  switch (m) {
    case KernelIntegrals::kQuadrature: {
      const IncompleteCylindrical at{quadrature(u, k, 3.0), quadrature(u, k, 5.0)};
      if (!neg) return at;
      const IncompleteCylindrical at0{quadrature(0.0, k, 3.0), quadrature(0.0, k, 5.0)};
      return {cd(2.0 * at0.i1.real() - at.i1.real(), at.i1.imag()),
              cd(2.0 * at0.i2.real() - at.i2.real(), at.i2.imag())};
    }
    case KernelIntegrals::kLaschka:
      return fitted_real(u, k, kLaschka, kLaschkaP, false, neg);
    case KernelIntegrals::kDesmarais:
      return fitted_real(u, k, kDesmarais, kDesmaraisP, true, neg);
    case KernelIntegrals::kSeries:
      return series(u1, cd(0.0, k));
  }
  throw ArgumentError("incomplete_cylindrical: unknown KernelIntegrals method");
}

IncompleteCylindrical complex_frequency(double u1, cd sigma, KernelIntegrals m) {
  switch (m) {
    case KernelIntegrals::kQuadrature:
      if (sigma.real() < 0.0)
        throw ArgumentError(
            fmt("incomplete_cylindrical: kQuadrature needs Re(i k1) >= 0 (Re s >= 0, where the "
                "defining integral converges); got i k1 = %g%+gi: use kDesmarais or kLaschka for "
                "the analytic continuation",
                sigma.real(), sigma.imag()));
      return {quadrature_complex(u1, sigma, 3.0), quadrature_complex(u1, sigma, 5.0)};
    case KernelIntegrals::kLaschka:
      return fitted_complex(u1, sigma, kLaschka, kLaschkaP, false);
    case KernelIntegrals::kDesmarais:
      return fitted_complex(u1, sigma, kDesmarais, kDesmaraisP, true);
    case KernelIntegrals::kSeries:
      return series(u1, sigma);
  }
  throw ArgumentError("incomplete_cylindrical: unknown KernelIntegrals method");
}

// The RGK kernel for a given (complex) k1 and the integrals at (u1, k1).
KernelParts assemble(double r1, double R, double u1, double beta2, double mach, cd k1,
                     const IncompleteCylindrical& ic) {
  const double s = std::sqrt(1.0 + u1 * u1);
  const cd e = std::exp(-kI * k1 * u1);
  KernelParts k;
  k.k1 = -ic.i1 - mach * r1 / R * e / s;
  k.k2 = 3.0 * ic.i2 + kI * k1 * mach * mach * r1 * r1 / (R * R) * e / s +
         mach * r1 / R * (beta2 * r1 * r1 / (R * R) * (1.0 + u1 * u1) + 2.0 + mach * r1 * u1 / R) * e / (s * s * s);
  return k;
}

struct KernelGeometry {
  bool on_line = false;
  KernelParts limit{};
  double beta2 = 0, r1 = 0, R = 0, u1 = 0;
};

KernelGeometry kernel_geometry(double x0, double y0, double z0, double mach) {
  if (!(mach >= 0.0 && mach < 1.0)) throw ArgumentError(fmt("landahl_kernel: need 0 <= M < 1, got M = %g", mach));
  KernelGeometry g;
  g.beta2 = 1.0 - mach * mach;
  g.r1 = std::sqrt(y0 * y0 + z0 * z0);
  if (g.r1 <= 1e-12 * std::abs(x0)) {
    // On the line through the sending point along x: u1 -> -inf (downstream) or +inf
    // (upstream) while k1 -> 0 (k1 u1 stays finite), so I1 -> 2, 3 I2 -> 4 downstream and both
    // -> 0 upstream, for every s; the other terms vanish with r1.
    g.on_line = true;
    g.limit = x0 > 0.0 ? KernelParts{cd(-2.0), cd(4.0)} : KernelParts{cd(0.0), cd(0.0)};
    return g;
  }
  if (!(g.r1 > 0.0)) throw ArgumentError("landahl_kernel: the receiving point coincides with the sending point");
  g.R = std::sqrt(x0 * x0 + g.beta2 * g.r1 * g.r1);
  g.u1 = (mach * g.R - x0) / (g.beta2 * g.r1);
  return g;
}
}  // namespace

IncompleteCylindrical incomplete_cylindrical(double u1, double k1, KernelIntegrals method) {
  if (!std::isfinite(u1) || !std::isfinite(k1) || k1 < 0.0)
    throw ArgumentError(fmt("incomplete_cylindrical: need finite u1 and finite k1 >= 0, got u1 = %g, k1 = %g", u1, k1));
  return real_frequency(u1, k1, method);
}

IncompleteCylindrical incomplete_cylindrical(double u1, std::complex<double> k1, KernelIntegrals method) {
  if (!std::isfinite(u1) || !std::isfinite(k1.real()) || !std::isfinite(k1.imag()))
    throw ArgumentError(fmt("incomplete_cylindrical: need finite u1 and k1, got u1 = %g, |k1| = %g", u1, std::abs(k1)));
  if (k1.imag() == 0.0) {  // the frequency domain: exactly the real overload's value
    if (k1.real() >= 0.0) return real_frequency(u1, k1.real(), method);
    const auto r = real_frequency(u1, -k1.real(), method);
    return {std::conj(r.i1), std::conj(r.i2)};
  }
  const IncompleteCylindrical r = complex_frequency(u1, kI * k1, method);
  if (!std::isfinite(std::abs(r.i1)) || !std::isfinite(std::abs(r.i2)))
    throw ArgumentError(
        fmt("incomplete_cylindrical: I1, I2 overflow double precision (they grow like "
            "e^{-Re(i k1) u1}, here Re(i k1) u1 = %g; need |Re(i k1) u1| below ~700), u1 = %g",
            (kI * k1).real() * u1, u1));
  return r;
}

KernelParts landahl_kernel(double x0, double y0, double z0, double omega_over_u, double mach, KernelIntegrals method) {
  const KernelGeometry g = kernel_geometry(x0, y0, z0, mach);
  if (g.on_line) return g.limit;
  const double k1 = omega_over_u * g.r1;
  return assemble(g.r1, g.R, g.u1, g.beta2, mach, cd(k1), incomplete_cylindrical(g.u1, k1, method));
}

KernelParts landahl_kernel(double x0, double y0, double z0, std::complex<double> s_over_u, double mach,
                           KernelIntegrals method) {
  const KernelGeometry g = kernel_geometry(x0, y0, z0, mach);
  if (g.on_line) return g.limit;
  const cd k1 = -kI * s_over_u * g.r1;
  return assemble(g.r1, g.R, g.u1, g.beta2, mach, k1, incomplete_cylindrical(g.u1, k1, method));
}

}  // namespace brace::aero
