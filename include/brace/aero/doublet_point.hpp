#pragma once
/// \file
/// The doublet-point method (DPM) as the seed improves it (Sulaeman 2001, Sec. 4.6, Eqs 4.73-4.90;
/// original: M. Ueda and E. H. Dowell, AIAA J. 20(3), 1982; non-planar and unequal strips:
/// W. Eversman and D. M. Pitt, J. Aircraft 28(9), 1991), and the kernel pieces that the seed's
/// doublet-lattice and hybrid methods (seed_doublet_lattice.hpp) share with it.
///
/// The lifting pressure of each box is concentrated at its doublet point, the middle of its
/// quarter-chord line; the normalwash is collocated at the 3/4-chord point of every box:
///     w_i / U = sum_j D_ij dCp_j,   D_ij = -(dx_j 2 e_j) / (8 pi) K(x_i - xi_j),
/// with K = e^{-i omega x0/U} (K1 T1 / r^2 + K2 T2* / r^4) Landahl's kernel (aero/kernel.hpp,
/// notation of doublet_lattice.hpp), dx_j the box chord and 2 e_j the length of its doublet line
/// in the y-z plane. The minus sign is the convention of the classic DLM (doublet_lattice.hpp):
/// the kernel integrates to minus the VLM normalwash, and D dCp = w/U with the same w. The kernel
/// is evaluated once per sending line and receiver (twice with a symmetry image).
///
/// Singular case (seed's Case 2): receiver downstream of the doublet point (X > 0) and closer to
/// it than e laterally (r = sqrt(ybar^2 + zbar^2) < e, in the sending line's frame). There the
/// point value is replaced by the average over the doublet line of the kernel's singular part
/// (exact, with the phase of the swept line: the seed's sweep correction, Eq. 4.76, and the
/// k^2 ln r term, Eq. 4.49) plus its regular remainder at the doublet point (limit r -> 0 in
/// closed form). The average of the r^-2 part is either Mangler's finite part over the box
/// (kMangler) or the strip-sum rule (kEversmanPitt, default): the self term is chosen so that a
/// uniform doublet line made of the box's row of strips (same surface, same chordwise index, the
/// symmetry images, continued beyond the row ends by strips of the end width) induces exactly
/// its integral; for equal strips this is Ueda & Dowell's pi^2/6 rule (seed Eq. 4.50). The
/// planar and non-planar singular parts are combined analytically, so the coefficients are
/// continuous as a vertical gap between parallel boxes closes (docs/theory/doublet-point-hybrid.md).
///
/// At k = 0 the DPM is NOT the vortex lattice (a point doublet is not a horseshoe): its steady
/// answer differs by design.
/// Reduced frequency k = omega b / U, b = REFC / 2. Frame and units: geometry/lifting_surface.hpp.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <vector>

#include "brace/aero/kernel.hpp"
#include "brace/geometry/lifting_surface.hpp"

namespace brace::aero {

struct DpmOptions {
  double mach = 0.0;                 ///< 0 <= M < 1
  double reference_semichord = 0.5;  ///< b = REFC/2 [m], the length of the reduced frequency
  /// Incomplete cylindrical functions of the kernel: the Desmarais fit (NASTRAN's; ~0.1 us per
  /// kernel, ~1e-5 relative) or kQuadrature (exact to ~1e-13, ~3000 times slower: tests).
  KernelIntegrals integrals = KernelIntegrals::kDesmarais;
  enum class SelfTerm {
    kMangler,       ///< Mangler's finite part averaged over the box (seed Eq. 4.76 as printed)
    kEversmanPitt,  ///< strip-sum rule (Eversman & Pitt 1991; = Ueda & Dowell's pi^2/6 for equal strips)
  } self_term = SelfTerm::kEversmanPitt;
  /// Throws ArgumentError naming the field for M outside [0, 1), b <= 0 or non-finite values.
  void validate() const;
};

/// Work counter of the seed's AIC functions (the benchmark's): kernel evaluations (Landahl's
/// kernel at one point of a line, at omega or at k = 0; closed-form singular parts and the
/// vortex lattice not counted) and (receiver, sending panel, frequency) triples, summed.
struct KernelCount {
  long long evaluations = 0;
  long long pairs = 0;
};

/// The complex AIC D(k) (N x N) of a mesh by the DPM; images across y = 0 as its symmetry says.
/// With `receivers` non-empty, only those rows (in that order): |receivers| x N.
/// Throws ArgumentError for k < 0 or non-finite, invalid options or a receiver out of range.
[[nodiscard]] Eigen::MatrixXcd doublet_point_aic(const geometry::Mesh& mesh, double reduced_frequency,
                                                 const DpmOptions& options, const std::vector<int>& receivers = {});

/// The AICs at several reduced frequencies (one matrix per k, in order), the geometry of every
/// pair (frames, singular cases, strip-sum rows) computed once. Entry q equals
/// doublet_point_aic(mesh, ks[q], ...). `count`, if given, is incremented (one evaluation per
/// sending line, receiver and k). Throws as doublet_point_aic.
[[nodiscard]] std::vector<Eigen::MatrixXcd> doublet_point_aic_set(const geometry::Mesh& mesh,
                                                                  const std::vector<double>& reduced_frequencies,
                                                                  const DpmOptions& options,
                                                                  const std::vector<int>& receivers = {},
                                                                  KernelCount* count = nullptr);

/// Building blocks shared with seed_doublet_lattice.cpp. Not a stable API: they belong in
/// src/aero/detail once that folder may be edited.
namespace detail {

/// One sending doublet line (a panel's quarter-chord line, or its image across y = 0, reversed
/// so that it runs inboard to outboard of the image surface) with the sign of its image.
struct SendingLine {
  Eigen::Vector3d a, b;
  double sign = 1.0;
};
/// The panel's own line and, with a symmetry plane, its image; returns how many (1 or 2).
int sending_lines(const geometry::Mesh& mesh, int panel, std::array<SendingLine, 2>& lines);

/// A receiving point seen from a sending line, in the line's frame: origin at the line's middle,
/// s along the line in the y-z plane (eta), t = s rotated +90 deg in the y-z plane.
struct PairFrame {
  Eigen::Vector3d rel;              ///< receiver minus line middle [m]
  Eigen::Vector3d s, t;             ///< unit vectors in the y-z plane
  double e = 0.0;                   ///< half length of the line in the y-z plane [m]
  double tan_sweep = 0.0;           ///< dx/deta along the line
  double yb = 0.0, zb = 0.0;        ///< receiver coordinates along s and t [m]
  double cos_d = 1.0, sin_d = 0.0;  ///< cos, sin of (gamma_s - gamma_r): T1 and T2* of the kernel
  [[nodiscard]] double x0(double eta) const noexcept { return rel.x() - eta * tan_sweep; }
};
[[nodiscard]] PairFrame pair_frame(const Eigen::Vector3d& receiver, double receiver_dihedral, const SendingLine& line);
/// Dihedral of a panel, atan2(-n_y, n_z) of its flat normal [rad] (the classic DLM's gamma).
[[nodiscard]] double panel_dihedral(const geometry::Panel& panel);

/// The full kernel K(eta) = e^{-i kappa x0} (K1 T1/r^2 + K2 T2*/r^4) at the point eta of the
/// line [1/m^2]; kappa = omega/U [1/m].
[[nodiscard]] std::complex<double> kernel(const PairFrame& f, double eta, double kappa, double mach,
                                          KernelIntegrals method);

/// True when the receiver is in the seed's singular configuration (Case 2): X > 0 at the line's
/// middle and r = sqrt(ybar^2 + zbar^2) < e.
[[nodiscard]] bool singular_case(const PairFrame& f, double mach);

/// The singular part S of the kernel near r -> 0 downstream (docs/theory/doublet-point-hybrid.md):
///   S = p_s Q4(v) [2 cos d (z^2 - v^2) - 4 z v sin d] / r^4
///       - kappa^2 p_s (1 + i a v) [cos d (ln(kappa r/2) + gamma_E - 1/2) + z (z cos d - v sin d)/r^2],
/// v = eta - ybar, z = zbar, a = kappa tan(sweep), p_s = e^{-i kappa x0(ybar)}, Q4 the quartic Taylor
/// polynomial of e^{i a v}. `singular_value` is S at eta; `singular_integral` its integral over
/// [-e, e] in closed form (Mangler's finite part when zbar = 0), with the constant-phase r^-2 part
/// (the q0 term) returned separately in `q0_part` so the DPM can replace its average.
[[nodiscard]] std::complex<double> singular_value(const PairFrame& f, double eta, double kappa);
struct SingularIntegral {
  std::complex<double> total;    ///< integral of S over [-e, e] [1/m]
  std::complex<double> q0_part;  ///< the part p_s * 2 cos d int (z^2 - v^2)/r^4 + the sin d term
};
[[nodiscard]] SingularIntegral singular_integral(const PairFrame& f, double kappa);

/// The regular remainder G = K - S at eta (singular case only); for r below 1e-5 e its limit
/// r -> 0, G0 = p_s T1 [(1+M)^2 E3(-i kappa X) - M (1+M) e^{i kappa X}] / x0^2, X = x0/(1+M).
[[nodiscard]] std::complex<double> regular_value(const PairFrame& f, double eta, double kappa, double mach,
                                                 KernelIntegrals method);

/// A doublet point of a row (for the Eversman-Pitt self term): the middle of a sending line
/// and its half length in the y-z plane.
struct RowMember {
  Eigen::Vector3d mid;
  double e = 0.0;
};
/// The row of every sending line, indexed 2 j + l (panel j, line l of sending_lines; an empty
/// row for l = 1 without a symmetry image): the line itself and the chain of coplanar doublet
/// lines joined to it end to end (the end of one is the start of the next, within 1e-8 e), on
/// any surface and across the symmetry plane. A change of chordwise division, of dihedral or a
/// spanwise gap ends the chain. (Rows by surface and chordwise index, as before, put the two
/// halves of an outboard surface and its image in one row across the empty gap between them:
/// the strip-sum rule then missed the gap's part of the integral and doubled C_L of the
/// partial-flap wing, docs/theory/doublet-point-hybrid.md.)
[[nodiscard]] std::vector<std::vector<RowMember>> doublet_rows(const geometry::Mesh& mesh);

/// The DPM kernel of one line and receiver: the point value, or in the singular case the
/// average of S over the line plus G at the doublet point; `row` = nullptr averages the r^-2
/// part by Mangler's finite part, otherwise by the strip-sum rule over that row.
[[nodiscard]] std::complex<double> dpm_kernel(const PairFrame& f, const Eigen::Vector3d& line_mid,
                                              const std::vector<RowMember>* row, double kappa, double mach,
                                              KernelIntegrals method);


}  // namespace detail

}  // namespace brace::aero
