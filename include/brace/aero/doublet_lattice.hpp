#pragma once
/// \file
/// The classic doublet-lattice method (E. Albano and W. P. Rodden, AIAA J. 7(2), 1969; with
/// the non-planar terms of W. P. Rodden, J. P. Giesing and T. P. Kalman, AGARD CP-80-71,
/// 1971): the lifting pressure coefficient is constant on each box and concentrated on its
/// quarter-chord doublet line; the normalwash at the 3/4-chord point of every box is
///     w_i / U = sum_j D_ij dCp_j,   D = D0 + D1 + D2,
/// where D0 is the steady part (the vortex lattice: D0_ij = dx_j/2 A_ij with the VLM's
/// normalwash per unit circulation), and D1, D2 integrate the incremental (oscillatory minus
/// steady) planar and non-planar kernels along the doublet line,
///     D1_ij = dx_j/(8 pi) int P1(eta)/r1^2 deta,  P1 = (K1 e^{-i omega x0/U} - K1(omega = 0)) T1,
///     D2_ij = dx_j/(8 pi) int P2(eta)/r1^4 deta,  P2 = (K2 e^{-i omega x0/U} - K2(omega = 0)) T2*,
/// with P1 and P2 replaced by the parabola through their values at the two ends and the middle
/// of the doublet line (the quadratic approximation), then integrated in closed form (the
/// coplanar planar integral in Mangler's finite-part sense). Kernel: aero/kernel.hpp.
/// Reduced frequency k = omega b / U with b = REFC / 2 (NASTRAN's convention).
/// The same sign as the VLM: D Cp = -n . V / U gives the steady solution of the VLM at k = 0.

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "brace/aero/kernel.hpp"
#include "brace/geometry/lifting_surface.hpp"

namespace brace::aero {

struct DlmOptions {
  double mach = 0.0;                  ///< 0 <= M < 1
  double reference_semichord = 0.5;   ///< b = REFC/2 [m], the length of the reduced frequency
  KernelIntegrals integrals = KernelIntegrals::kDesmarais;  ///< NASTRAN's choice
  /// Laplace domain, Re p < 0 (decaying motion): the analytic continuation. The exponential
  /// fits continue with an error growing like e^{-Re(s) r u1 / U} (up to 1e2 relative measured
  /// in tests/unit/aero/test_kernel.cpp), so the series is the default there.
  KernelIntegrals decaying_integrals = KernelIntegrals::kSeries;
  /// Numerator approximation along the doublet line: the parabola through 3 points (Albano &
  /// Rodden 1969) or the quartic through 5 (Rodden, Taylor & McIntosh, J. Aircraft 35(5), 1998).
  enum class Approximation { kQuadratic, kQuartic } approximation = Approximation::kQuadratic;
  /// Frequency domain with a fitted kernel (kDesmarais, kLaschka): the kernel evaluated across
  /// sample points in SIMD lanes with run-time dispatch (Highway; aero/detail/kernel_batch.hpp),
  /// the same AIC as the scalar path to ~1e-15 of its largest entry (tests/unit/aero). false: the
  /// scalar path, one pair at a time (the reference of that check).
  bool simd = true;
  void validate() const;
};

/// The complex AIC D(k) (N x N) of a mesh; images across y = 0 as its symmetry says.
/// With `receivers` non-empty, only those rows (in that order): |receivers| x N.
/// Throws ArgumentError for k < 0, invalid options, a receiver index out of range, a panel
/// with zero area, chord or doublet-line length, or a control point on a doublet line.
[[nodiscard]] Eigen::MatrixXcd doublet_lattice_aic(const geometry::Mesh& mesh, double reduced_frequency,
                                                   const DlmOptions& options, const std::vector<int>& receivers = {});

/// D(k) at several reduced frequencies in one pass: the geometry of every pair, the steady
/// (vortex-lattice) part and the steady kernel at the sample points are computed once and
/// reused at each k. Cost per pair and frequency: 3 (quadratic) or 5 (quartic) kernel
/// evaluations per sending line (two with a symmetry plane). Same errors as above.
[[nodiscard]] std::vector<Eigen::MatrixXcd> doublet_lattice_aic_set(const geometry::Mesh& mesh,
                                                                    const std::vector<double>& reduced_frequencies,
                                                                    const DlmOptions& options,
                                                                    const std::vector<int>& receivers = {});

/// The Laplace-domain AIC D(p) at complex reduced frequencies p = a + i k (s = p U / b the
/// Laplace variable; motion e^{s t}): the kernel with s/U = p/b (aero/kernel.hpp) and the phase
/// e^{-s x0/U}. D(i k) equals doublet_lattice_aic(k) exactly; p = 0 is the vortex lattice. For
/// Re p < 0 (decaying motion) the defining integral of the kernel diverges and
/// options.decaying_integrals (the series by default) gives its analytic continuation;
/// kQuadrature is refused there (ArgumentError), as are non-finite p.
[[nodiscard]] std::vector<Eigen::MatrixXcd> doublet_lattice_aic_laplace(const geometry::Mesh& mesh,
                                                                        const std::vector<std::complex<double>>& p,
                                                                        const DlmOptions& options,
                                                                        const std::vector<int>& receivers = {});

/// The checks every doublet method makes on its mesh: at least one panel, every panel with
/// positive area and chord and a doublet line with a span in the y-z plane. Throws
/// ArgumentError naming the panel (index, surface, strip, chordwise position).
void check_doublet_lattice_mesh(const geometry::Mesh& mesh);

}  // namespace brace::aero
