#pragma once
/// \file
/// The Landahl kernel (aero/kernel.hpp) at many sample points and one frequency at a time, with
/// the frequency-independent part prepared once: the doublet lattice's hot loop. The incomplete
/// cylindrical functions are the exponential fits (Desmarais D12.1 or Laschka, the formulas of
/// kernel.cpp's fitted_real), evaluated across sample points in SIMD lanes (Highway, with
/// run-time dispatch to the widest instruction set of the machine: SSE4, AVX2 or AVX-512; the
/// default build stays portable, no -march). Per sample and frequency the output is
///     P1 = K1 e^{-i omega x0 / U},   P2 = K2 e^{-i omega x0 / U}
/// with K1, K2 of Rodden, Giesing & Kalman (kernel.hpp), the same numbers as landahl_kernel
/// times the phase to rounding (~1e-15 of |K|; tests/unit/aero/test_kernel_batch.cpp).
/// Operation count per sample and frequency (Desmarais): 12 divisions, ~190 multiply-adds, one
/// exp, two sin and two cos (Highway's contrib/math, <= 3 ULP). Private to brace_aero.

#include <cstddef>
#include <string>
#include <vector>

#include "brace/aero/kernel.hpp"

namespace brace::aero::detail {

/// The frequency-independent data of the kernel at a set of sample points, structure of arrays.
class KernelSamples {
 public:
  void clear();
  /// Adds the sample (x0, y0, z0) [m] (receiving minus sending point); returns its index.
  std::size_t add(double x0, double y0, double z0);
  /// Computes the frequency-independent part of every sample at Mach `mach` (0 <= M < 1,
  /// unchecked: the caller validated it), in SIMD lanes, and the steady kernel there (k1s_, k2s_:
  /// K1, K2 at omega = 0, landahl_kernel's closed form). Needed before evaluate; resets the weights.
  /// Coincident points count as on the line (limit 0), as in landahl_kernel.
  void prepare(double mach);
  [[nodiscard]] bool prepared() const { return prepared_; }
  [[nodiscard]] std::size_t size() const { return x0_.size(); }

  /// P1 and P2 (above) at omega/U = w > 0 [1/m] for every sample, by the fit `method`
  /// (kDesmarais or kLaschka: kernel_batch_supports). Outputs: four arrays of size().
  void evaluate(double w, KernelIntegrals method, double* p1_re, double* p1_im, double* p2_re,
                double* p2_im) const;

  /// Sets the weights of sample i for evaluate_weighted (0 when added).
  void set_weights(std::size_t i, double alpha, double beta);

  /// alpha_i P1_i + beta_i P2_i at every sample (real and imaginary parts), the combination the
  /// doublet lattice needs (its fit and line integral are linear in the samples).
  void evaluate_weighted(double w, KernelIntegrals method, double* re, double* im) const;

  /// The same as evaluate with scalar arithmetic only (the check of the SIMD path; also its fallback for a
  /// phase beyond the vector sine's valid range).
  void evaluate_scalar(double w, KernelIntegrals method, double* p1_re, double* p1_im, double* p2_re,
                       double* p2_im) const;

  // Per sample (public for the SIMD translation unit): x0, r1, u1; g1 = M r1 / (R s),
  // g2 = M^2 r1^2 / (R^2 s), g3 = M r1 (beta^2 r1^2/R^2 (1 + u1^2) + 2 + M r1 u1/R) / (R s^3) with
  // s = sqrt(1 + u1^2); f = 1 - u/s, f3 = s^-3 at u = |u1|; on-line samples (r1 <= 1e-12 |x0|)
  // carry limit1, limit2 (K1, K2 there) and online = 1, with harmless r1 = 1, u1 = 0 otherwise;
  // k1s, k2s the steady kernel; alpha, beta the weights of evaluate_weighted.
  std::vector<double> x0_, y0_, z0_, r1_, u1_, g1_, g2_, g3_, f_, f3_, online_, limit1_, limit2_, k1s_, k2s_, alpha_,
      beta_;
  bool prepared_ = false;
};

/// Whether KernelSamples::evaluate supports the method (the two exponential fits).
[[nodiscard]] bool kernel_batch_supports(KernelIntegrals method) noexcept;

/// The instruction set the dispatcher picked on this machine (e.g. "AVX3", "AVX2", "SSE4").
[[nodiscard]] std::string kernel_batch_target();

}  // namespace brace::aero::detail
