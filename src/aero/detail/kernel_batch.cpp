// The batched Landahl kernel (kernel_batch.hpp). This file is compiled once per SIMD target by
// Highway's foreach_target (it includes itself); the code outside HWY_ONCE is the per-target
// kernel, the code inside it the scalar path and the dispatcher.
//
// Formulas (kernel.cpp, fitted_real and assemble, rewritten per lane). With k = omega r1 / U,
// u = |u1|, w_n = a_n e^{-p_n u}, d_n = 1 / (p_n^2 + k^2):
//   A = sum w_n p_n d_n, B = sum w_n d_n, C = sum w_n (p_n^2 - k^2) d_n^2, D = sum w_n p_n d_n^2,
//   i1' = (f - k^2 B) - i k A,
//   i2' = [2 f - u f3 - k^2 B + k^2 (u A + C)] / 3 + i [k u f - k A - k^3 (u B + 2 D)] / 3,
// and I = e i' (u1 >= 0) or I = 2 J - e conj(i') (u1 < 0, the reflection through u1 = 0, with
// J1 = 1 - k^2 B0, J2 = (2 - k^2 B0 + k^2 C0) / 3, B0 and C0 the sums with w_n = a_n), where
// e = e^{-i k u1} in both cases: I = G + e X with G = 2 J, X = -conj(i') (u1 < 0) or G = 0,
// X = i' (u1 >= 0). Then
//   K1 = -G1 + e (-X1 - g1),  K2 = 3 G2 + e (3 X2 + g3 + i k g2),
// and the outputs K e^{-i omega x0 / U}
// need the two phases theta1 = omega x0 / U and theta2 = k u1 + theta1.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "aero/detail/kernel_batch.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include <array>
#include <cmath>
#include <cstddef>

#include "aero/detail/kernel_batch.hpp"
#include "aero/detail/kernel_fits.hpp"

// The scalar formulas, compiled once (outside the per-target code): the reference of the SIMD
// lanes, and their fallback for a vector whose phase leaves the vector sine's range.
#ifndef BRACE_KERNEL_BATCH_SCALAR
#define BRACE_KERNEL_BATCH_SCALAR
#include <algorithm>

namespace brace::aero::detail::scalar {
// The frequency-independent part of sample i (KernelSamples::prepare), kernel.cpp's geometry:
// r1 = sqrt(y0^2 + z0^2), R = sqrt(x0^2 + beta^2 r1^2), u1 = (M R - x0) / (beta^2 r1).
inline void prepare_lane(KernelSamples& s, std::size_t i, double mach) {
  const double beta2 = 1.0 - mach * mach, x0 = s.x0_[i];
  const double r1 = std::sqrt(s.y0_[i] * s.y0_[i] + s.z0_[i] * s.z0_[i]);
  if (r1 <= 1e-12 * std::abs(x0)) {  // on the line through the sending point along x (kernel.cpp)
    s.r1_[i] = 1.0;
    s.u1_[i] = s.g1_[i] = s.g2_[i] = s.g3_[i] = s.f_[i] = s.f3_[i] = 0.0;
    s.online_[i] = 1.0;
    s.limit1_[i] = s.k1s_[i] = x0 > 0.0 ? -2.0 : 0.0;
    s.limit2_[i] = s.k2s_[i] = x0 > 0.0 ? 4.0 : 0.0;
    return;
  }
  const double R = std::sqrt(x0 * x0 + beta2 * r1 * r1), inv_R = 1.0 / R;
  const double u1 = (mach * R - x0) / (beta2 * r1);
  const double s2 = 1.0 + u1 * u1, sq = std::sqrt(s2), u = std::abs(u1), inv_s = 1.0 / sq;
  const double inv_s3 = inv_s * inv_s * inv_s, us = u1 * inv_s;  // s^-3, u1/s
  const double mr = mach * r1 * inv_R, r_R = r1 * inv_R;
  s.r1_[i] = r1;
  s.u1_[i] = u1;
  s.g1_[i] = mr * inv_s;
  s.g2_[i] = mr * mr * inv_s;
  s.g3_[i] = mr * (beta2 * r_R * r_R * s2 + 2.0 + mr * u1) * inv_s3;
  s.f_[i] = 1.0 / (sq * (sq + u));
  s.f3_[i] = inv_s3;
  s.online_[i] = s.limit1_[i] = s.limit2_[i] = 0.0;
  // omega = 0 (kernel.cpp's steady closed forms): I1 = 1 - u1/s, I2 = 2/3 - u1/s + u1^3/(3 s^3)
  s.k1s_[i] = -(1.0 - us) - s.g1_[i];
  s.k2s_[i] = 3.0 * (2.0 / 3.0 - us + us * us * us / 3.0) + s.g3_[i];
}

struct Lane {
  double p1r, p1i, p2r, p2i;
};

template <std::size_t N, bool kSquaring>
Lane scalar_fit(const KernelSamples& s, std::size_t i, double w, const std::array<double, N>& a,
                const std::array<double, N>& p) {
  const double k = w * s.r1_[i], k2 = k * k, u1 = s.u1_[i], u = std::abs(u1);
  const bool neg = u1 < 0.0;
  const double e0 = std::exp(std::max(-p[0] * u, -1001.0));
  double e = e0, A = 0, B = 0, C = 0, D = 0, B0 = 0, C0 = 0;
  for (std::size_t n = 0; n < N; ++n) {
    if (n > 0) e = kSquaring ? e * e : e * e0;
    const double pp = p[n] * p[n], dn = 1.0 / (pp + k2), pmk = pp - k2;
    const double wd = a[n] * e * dn, wdd = wd * dn;
    A += wd * p[n];
    B += wd;
    C += wdd * pmk;
    D += wdd * p[n];
    if (neg) {
      const double ad = a[n] * dn;
      B0 += ad;
      C0 += ad * dn * pmk;
    }
  }
  const double f = s.f_[i], f3 = s.f3_[i];
  const double i1r = f - k2 * B, i1i = -k * A;
  const double i2r = (2.0 * f - u * f3 + k2 * (u * A + C - B)) / 3.0;
  const double i2i = k * (u * f - A - k2 * (u * B + 2.0 * D)) / 3.0;
  const double x1r = neg ? -i1r : i1r, x2r = neg ? -i2r : i2r;
  const double g1r = neg ? 2.0 * (1.0 - k2 * B0) : 0.0;
  const double g2r = neg ? 2.0 * (2.0 + k2 * (C0 - B0)) / 3.0 : 0.0;
  const double h1r = -(x1r + s.g1_[i]), h1i = -i1i;
  const double h2r = 3.0 * x2r + s.g3_[i], h2i = 3.0 * i2i + k * s.g2_[i];
  const double theta1 = w * s.x0_[i], theta2 = k * u1 + theta1;
  const double c1 = std::cos(theta1), s1 = std::sin(theta1), c2 = std::cos(theta2), s2 = std::sin(theta2);
  if (s.online_[i] > 0.0) return {s.limit1_[i] * c1, -s.limit1_[i] * s1, s.limit2_[i] * c1, -s.limit2_[i] * s1};
  return {c2 * h1r + s2 * h1i - g1r * c1, c2 * h1i - s2 * h1r + g1r * s1, 3.0 * g2r * c1 + c2 * h2r + s2 * h2i,
          -3.0 * g2r * s1 + c2 * h2i - s2 * h2r};
}

// Stores lane i: the four parts, or (weighted) alpha P1 + beta P2 in out[0], out[1].
inline void store_lane(const KernelSamples& s, std::size_t i, const Lane& l, bool weighted, double* const* out) {
  if (weighted) {
    out[0][i] = s.alpha_[i] * l.p1r + s.beta_[i] * l.p2r;
    out[1][i] = s.alpha_[i] * l.p1i + s.beta_[i] * l.p2i;
    return;
  }
  out[0][i] = l.p1r;
  out[1][i] = l.p1i;
  out[2][i] = l.p2r;
  out[3][i] = l.p2i;
}

}  // namespace brace::aero::detail::scalar
#endif  // BRACE_KERNEL_BATCH_SCALAR

HWY_BEFORE_NAMESPACE();
namespace brace::aero::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Highway's sine and cosine are valid for |x| <= 39000 (contrib/math/math-inl.h).
constexpr double kTrigRange = 39000.0;

template <std::size_t N, bool kSquaring, bool kNeg, class D, class V = hn::Vec<D>>
HWY_INLINE void Sums(D d, const std::array<double, N>& a, const std::array<double, N>& p, V u, V k2, V& A, V& B,
                     V& C, V& Dv, V& B0, V& C0) {
  const V e0 = hn::Exp(d, hn::Max(hn::Mul(hn::Set(d, -p[0]), u), hn::Set(d, -1001.0)));
  V e = e0;
  for (std::size_t n = 0; n < N; ++n) {
    if (n > 0) e = kSquaring ? hn::Mul(e, e) : hn::Mul(e, e0);
    const V pn = hn::Set(d, p[n]);
    const V pp = hn::Set(d, p[n] * p[n]);
    const V dn = hn::Div(hn::Set(d, 1.0), hn::Add(pp, k2));
    const V pmk = hn::Sub(pp, k2);
    const V wd = hn::Mul(hn::Mul(hn::Set(d, a[n]), e), dn);
    const V wdd = hn::Mul(wd, dn);
    A = hn::MulAdd(wd, pn, A);
    B = hn::Add(B, wd);
    C = hn::MulAdd(wdd, pmk, C);
    Dv = hn::MulAdd(wdd, pn, Dv);
    if constexpr (kNeg) {
      const V ad = hn::Mul(hn::Set(d, a[n]), dn);
      B0 = hn::Add(B0, ad);
      C0 = hn::MulAdd(hn::Mul(ad, dn), pmk, C0);
    }
  }
}

template <std::size_t N, bool kSquaring, bool kWeighted>
void EvaluateFit(const KernelSamples& s, double w, const std::array<double, N>& a, const std::array<double, N>& p,
                 double* const* out, std::size_t& done) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t lanes = hn::Lanes(d), n = s.size();
  const V vw = hn::Set(d, w), zero = hn::Zero(d), one = hn::Set(d, 1.0), two = hn::Set(d, 2.0),
          three = hn::Set(d, 3.0), third = hn::Set(d, 1.0 / 3.0), range = hn::Set(d, kTrigRange);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    const V x0 = hn::LoadU(d, s.x0_.data() + i), r1 = hn::LoadU(d, s.r1_.data() + i),
            u1 = hn::LoadU(d, s.u1_.data() + i);
    const V k = hn::Mul(vw, r1), k2 = hn::Mul(k, k), u = hn::Abs(u1);
    const V theta1 = hn::Mul(vw, x0), theta2 = hn::MulAdd(k, u1, theta1);
    if (!hn::AllTrue(d, hn::And(hn::Le(hn::Abs(theta1), range), hn::Le(hn::Abs(theta2), range)))) {
      for (std::size_t j = i; j < i + lanes; ++j)
        scalar::store_lane(s, j, scalar::scalar_fit<N, kSquaring>(s, j, w, a, p), kWeighted, out);
      continue;  // a phase beyond the vector sine's range: these lanes by the scalar formulas
    }
    const auto neg = hn::Lt(u1, zero);
    V A = zero, B = zero, C = zero, Dv = zero, B0 = zero, C0 = zero;
    if (hn::AllFalse(d, neg))
      Sums<N, kSquaring, false>(d, a, p, u, k2, A, B, C, Dv, B0, C0);
    else
      Sums<N, kSquaring, true>(d, a, p, u, k2, A, B, C, Dv, B0, C0);
    const V f = hn::LoadU(d, s.f_.data() + i), f3 = hn::LoadU(d, s.f3_.data() + i);
    const V i1r = hn::NegMulAdd(k2, B, f);
    const V i1i = hn::Neg(hn::Mul(k, A));
    // [2 f - u f3 - k^2 B + k^2 (u A + C)] / 3
    const V i2r = hn::Mul(hn::MulAdd(k2, hn::Sub(hn::MulAdd(u, A, C), B), hn::NegMulAdd(u, f3, hn::Mul(two, f))), third);
    // [k u f - k A - k^3 (u B + 2 D)] / 3
    const V i2i = hn::Mul(
        hn::Mul(k, hn::NegMulAdd(k2, hn::MulAdd(u, B, hn::Mul(two, Dv)), hn::Sub(hn::Mul(u, f), A))), third);
    const V x1r = hn::IfThenElse(neg, hn::Neg(i1r), i1r), x2r = hn::IfThenElse(neg, hn::Neg(i2r), i2r);
    const V g1r = hn::IfThenElseZero(neg, hn::Mul(two, hn::NegMulAdd(k2, B0, one)));
    const V g2r = hn::IfThenElseZero(
        neg, hn::Mul(hn::Mul(two, third), hn::MulAdd(k2, hn::Sub(C0, B0), two)));  // 2 J2
    const V g1 = hn::LoadU(d, s.g1_.data() + i), g2 = hn::LoadU(d, s.g2_.data() + i),
            g3 = hn::LoadU(d, s.g3_.data() + i);
    const V h1r = hn::Neg(hn::Add(x1r, g1)), h1i = hn::Neg(i1i);
    const V h2r = hn::MulAdd(three, x2r, g3), h2i = hn::MulAdd(three, i2i, hn::Mul(k, g2));
    const V c1 = hn::Cos(d, theta1), s1 = hn::Sin(d, theta1);
    const V c2 = hn::Cos(d, theta2), s2 = hn::Sin(d, theta2);
    // (c2 - i s2)(hr + i hi) = c2 hr + s2 hi + i (c2 hi - s2 hr); ph = c1 - i s1
    V q1r = hn::Sub(hn::MulAdd(c2, h1r, hn::Mul(s2, h1i)), hn::Mul(g1r, c1));
    V q1i = hn::Add(hn::NegMulAdd(s2, h1r, hn::Mul(c2, h1i)), hn::Mul(g1r, s1));
    const V g2r3 = hn::Mul(three, g2r);
    V q2r = hn::MulAdd(g2r3, c1, hn::MulAdd(c2, h2r, hn::Mul(s2, h2i)));
    V q2i = hn::NegMulAdd(g2r3, s1, hn::NegMulAdd(s2, h2r, hn::Mul(c2, h2i)));
    const auto online = hn::Gt(hn::LoadU(d, s.online_.data() + i), zero);
    if (!hn::AllFalse(d, online)) {
      const V l1 = hn::LoadU(d, s.limit1_.data() + i), l2 = hn::LoadU(d, s.limit2_.data() + i);
      q1r = hn::IfThenElse(online, hn::Mul(l1, c1), q1r);
      q1i = hn::IfThenElse(online, hn::Neg(hn::Mul(l1, s1)), q1i);
      q2r = hn::IfThenElse(online, hn::Mul(l2, c1), q2r);
      q2i = hn::IfThenElse(online, hn::Neg(hn::Mul(l2, s1)), q2i);
    }
    if constexpr (kWeighted) {
      const V al = hn::LoadU(d, s.alpha_.data() + i), be = hn::LoadU(d, s.beta_.data() + i);
      hn::StoreU(hn::MulAdd(al, q1r, hn::Mul(be, q2r)), d, out[0] + i);
      hn::StoreU(hn::MulAdd(al, q1i, hn::Mul(be, q2i)), d, out[1] + i);
    } else {
      hn::StoreU(q1r, d, out[0] + i);
      hn::StoreU(q1i, d, out[1] + i);
      hn::StoreU(q2r, d, out[2] + i);
      hn::StoreU(q2i, d, out[3] + i);
    }
  }
  done = i;
}

// KernelSamples::prepare in SIMD lanes (prepare_lane's formulas); returns the samples done.
std::size_t PrepareBatch(KernelSamples& s, double mach) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t lanes = hn::Lanes(d), n = s.size();
  const V vm = hn::Set(d, mach), b2 = hn::Set(d, 1.0 - mach * mach), zero = hn::Zero(d), one = hn::Set(d, 1.0),
          two = hn::Set(d, 2.0), three = hn::Set(d, 3.0), third = hn::Set(d, 1.0 / 3.0),
          two_thirds = hn::Set(d, 2.0 / 3.0), tiny = hn::Set(d, 1e-12);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    const V x0 = hn::LoadU(d, s.x0_.data() + i), y0 = hn::LoadU(d, s.y0_.data() + i),
            z0 = hn::LoadU(d, s.z0_.data() + i);
    const V r1raw = hn::Sqrt(hn::MulAdd(y0, y0, hn::Mul(z0, z0)));
    const auto online = hn::Le(r1raw, hn::Mul(tiny, hn::Abs(x0)));
    const V r1 = hn::IfThenElse(online, one, r1raw);
    const V R = hn::Sqrt(hn::MulAdd(x0, x0, hn::Mul(b2, hn::Mul(r1, r1))));
    const V inv_R = hn::Div(one, R);
    const V u1 = hn::IfThenElseZero(hn::Not(online), hn::Div(hn::MulSub(vm, R, x0), hn::Mul(b2, r1)));
    const V s2 = hn::MulAdd(u1, u1, one), sq = hn::Sqrt(s2), u = hn::Abs(u1), inv_s = hn::Div(one, sq);
    const V inv_s3 = hn::Mul(hn::Mul(inv_s, inv_s), inv_s), us = hn::Mul(u1, inv_s);
    const V mr = hn::Mul(hn::Mul(vm, r1), inv_R), r_R = hn::Mul(r1, inv_R);
    const V g1 = hn::Mul(mr, inv_s), g2 = hn::Mul(hn::Mul(mr, mr), inv_s);
    const V g3 = hn::Mul(hn::Mul(mr, hn::Add(hn::Add(hn::Mul(hn::Mul(b2, hn::Mul(r_R, r_R)), s2), two), hn::Mul(mr, u1))),
                         inv_s3);
    const V f = hn::Div(one, hn::Mul(sq, hn::Add(sq, u)));
    const V k1s = hn::Sub(hn::Neg(hn::Sub(one, us)), g1);
    const V k2s = hn::Add(hn::Mul(three, hn::Add(hn::Sub(two_thirds, us), hn::Mul(hn::Mul(hn::Mul(us, us), us), third))), g3);
    const auto downstream = hn::Gt(x0, zero);
    const V l1 = hn::IfThenElseZero(hn::And(online, downstream), hn::Set(d, -2.0));
    const V l2 = hn::IfThenElseZero(hn::And(online, downstream), hn::Set(d, 4.0));
    const auto off = hn::Not(online);
    hn::StoreU(r1, d, s.r1_.data() + i);
    hn::StoreU(u1, d, s.u1_.data() + i);
    hn::StoreU(hn::IfThenElseZero(off, g1), d, s.g1_.data() + i);
    hn::StoreU(hn::IfThenElseZero(off, g2), d, s.g2_.data() + i);
    hn::StoreU(hn::IfThenElseZero(off, g3), d, s.g3_.data() + i);
    hn::StoreU(hn::IfThenElseZero(off, f), d, s.f_.data() + i);
    hn::StoreU(hn::IfThenElseZero(off, inv_s3), d, s.f3_.data() + i);
    hn::StoreU(hn::IfThenElseZero(online, one), d, s.online_.data() + i);
    hn::StoreU(l1, d, s.limit1_.data() + i);
    hn::StoreU(l2, d, s.limit2_.data() + i);
    hn::StoreU(hn::IfThenElse(online, l1, k1s), d, s.k1s_.data() + i);
    hn::StoreU(hn::IfThenElse(online, l2, k2s), d, s.k2s_.data() + i);
  }
  return i;
}

// Returns the number of leading samples done; the caller finishes the rest with the scalar path.
std::size_t EvaluateBatch(const KernelSamples& s, double w, int method, bool weighted, double* const* out) {
  std::size_t done = 0;
  const bool desmarais = method == static_cast<int>(KernelIntegrals::kDesmarais);
  if (desmarais && weighted)
    EvaluateFit<12, true, true>(s, w, kDesmarais, kDesmaraisP, out, done);
  else if (desmarais)
    EvaluateFit<12, true, false>(s, w, kDesmarais, kDesmaraisP, out, done);
  else if (weighted)
    EvaluateFit<11, false, true>(s, w, kLaschka, kLaschkaP, out, done);
  else
    EvaluateFit<11, false, false>(s, w, kLaschka, kLaschkaP, out, done);
  return done;
}

const char* TargetNameHere() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace brace::aero::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "brace/core/error.hpp"

namespace brace::aero::detail {

HWY_EXPORT(EvaluateBatch);
HWY_EXPORT(PrepareBatch);
HWY_EXPORT(TargetNameHere);

namespace {
void scalar_range(const KernelSamples& s, std::size_t from, double w, KernelIntegrals method, bool weighted,
                  double* const* out) {
  for (std::size_t i = from; i < s.size(); ++i)
    scalar::store_lane(s, i,
                       method == KernelIntegrals::kDesmarais
                           ? scalar::scalar_fit<12, true>(s, i, w, kDesmarais, kDesmaraisP)
                           : scalar::scalar_fit<11, false>(s, i, w, kLaschka, kLaschkaP),
                       weighted, out);
}

void require(const KernelSamples& s, KernelIntegrals method) {
  if (!kernel_batch_supports(method))
    throw ArgumentError("KernelSamples::evaluate: only the exponential fits (kDesmarais, kLaschka) are batched");
  if (!s.prepared()) throw ArgumentError("KernelSamples::evaluate: prepare() the samples first");
}
}  // namespace

void KernelSamples::clear() {
  x0_.clear();
  y0_.clear();
  z0_.clear();
  prepared_ = false;
}

std::size_t KernelSamples::add(double x0, double y0, double z0) {
  x0_.push_back(x0);
  y0_.push_back(y0);
  z0_.push_back(z0);
  prepared_ = false;
  return x0_.size() - 1;
}

void KernelSamples::prepare(double mach) {
  const std::size_t n = size();
  for (auto* v : {&r1_, &u1_, &g1_, &g2_, &g3_, &f_, &f3_, &online_, &limit1_, &limit2_, &k1s_, &k2s_})
    v->resize(n);
  alpha_.assign(n, 0.0);
  beta_.assign(n, 0.0);
  const std::size_t done = HWY_DYNAMIC_DISPATCH(PrepareBatch)(*this, mach);
  for (std::size_t i = done; i < n; ++i) scalar::prepare_lane(*this, i, mach);
  prepared_ = true;
}

void KernelSamples::set_weights(std::size_t i, double alpha, double beta) {
  alpha_[i] = alpha;
  beta_[i] = beta;
}

void KernelSamples::evaluate(double w, KernelIntegrals method, double* p1_re, double* p1_im, double* p2_re,
                             double* p2_im) const {
  require(*this, method);
  double* const out[4] = {p1_re, p1_im, p2_re, p2_im};
  const std::size_t done = HWY_DYNAMIC_DISPATCH(EvaluateBatch)(*this, w, static_cast<int>(method), false, out);
  scalar_range(*this, done, w, method, false, out);
}

void KernelSamples::evaluate_weighted(double w, KernelIntegrals method, double* re, double* im) const {
  require(*this, method);
  double* const out[4] = {re, im, nullptr, nullptr};
  const std::size_t done = HWY_DYNAMIC_DISPATCH(EvaluateBatch)(*this, w, static_cast<int>(method), true, out);
  scalar_range(*this, done, w, method, true, out);
}

void KernelSamples::evaluate_scalar(double w, KernelIntegrals method, double* p1_re, double* p1_im, double* p2_re,
                                    double* p2_im) const {
  require(*this, method);
  double* const out[4] = {p1_re, p1_im, p2_re, p2_im};
  scalar_range(*this, 0, w, method, false, out);
}

bool kernel_batch_supports(KernelIntegrals method) noexcept {
  return method == KernelIntegrals::kDesmarais || method == KernelIntegrals::kLaschka;
}

std::string kernel_batch_target() { return HWY_DYNAMIC_DISPATCH(TargetNameHere)(); }

}  // namespace brace::aero::detail
#endif  // HWY_ONCE
