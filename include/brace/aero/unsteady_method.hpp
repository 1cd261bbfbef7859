#pragma once
/// \file
/// The unsteady aerodynamic methods of brace, in one place: their names (one table, used by
/// the YAML reader, `brace nastran --aerodynamics`, `brace unsteady`, Python and the results),
/// and the one factory that gives the influence matrices D(k) (AIC, D dCp = w/U of
/// unsteady_loads.hpp) of a mesh for a method and a Mach number, with a cache keyed by the
/// mesh, the method, the Mach and the reduced frequencies.
///
/// Methods (each implemented in its own header; this file only registers them):
///  - "dlm"          the classic doublet lattice, quadratic numerator (Albano & Rodden, AIAA J.
///                   7(2), 1969), doublet_lattice.hpp; NASTRAN's method;
///  - "dlm_quartic"  the same with the quartic numerator (Rodden, Taylor & McIntosh, J. Aircraft
///                   35(5), 1998);
///  - "strip"        Theodorsen strip theory (NACA Report 496), strip_theory.hpp: no pressure
///                   influence matrix; its generalized forces come from the strip loads;
///  - "seed_dlm"     the seed's DLM, Gauss points of seed Table 4.1 (seed Sec. 4.4),
///                   seed_doublet_lattice.hpp;
///  - "dhm"          the seed's doublet hybrid method (seed Table 4.3), seed_doublet_lattice.hpp;
///  - "dpm"          the seed's doublet point method (seed Sec. 4.3), doublet_point.hpp.
/// Reduced frequency k = omega b / U with b = UnsteadyAeroOptions::reference_semichord [m];
/// frames and signs as unsteady_loads.hpp.
///
/// Adding a method: its own header and source, one enumerator below, one row of the table in
/// unsteady_method.cpp (name, description, and its AIC-set or GAF function), its tests and its
/// doc page (docs/ARCHITECTURE.md, "Where to add").

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "brace/aero/kernel.hpp"
#include "brace/aero/strip_theory.hpp"
#include "brace/aero/unsteady_loads.hpp"
#include "brace/geometry/lifting_surface.hpp"

namespace brace::aero {

enum class UnsteadyMethod { kDlm, kDlmQuartic, kStrip, kSeedDlm, kDhm, kDpm };

/// What a method needs besides the mesh and the reduced frequencies.
struct UnsteadyAeroOptions {
  UnsteadyMethod method = UnsteadyMethod::kDlm;
  double mach = 0.0;                                        ///< 0 <= M < 1
  double reference_semichord = 0.5;                         ///< b = REFC / 2 [m], the length of k
  KernelIntegrals integrals = KernelIntegrals::kDesmarais;  ///< the kernel's incomplete cylindrical functions
  int gauss_points = 0;            ///< seed_dlm: Gauss points per line, 0 = seed Table 4.1
  StripTheoryOptions strip;        ///< strip (its mach is set to `mach` on use)
  ReferenceValues reference;       ///< strip: the reference values of its loads (the GAF does not depend on them)
  void validate() const;           ///< throws ArgumentError naming the field
};

/// D(k) (N x N) of `mesh` at every k of `ks`, in order.
using AicSetFunction = std::vector<Eigen::MatrixXcd> (*)(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                                         const UnsteadyAeroOptions& options);
/// Q(k) (n x n, NASTRAN's QHH per unit dynamic pressure, unsteady_loads.hpp) of the motions at
/// every k, for methods without a pressure influence matrix.
using GafSetFunction = std::vector<Eigen::MatrixXcd> (*)(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                                         const std::vector<MotionSamples>& motions,
                                                         const UnsteadyAeroOptions& options);

/// One row of the method table.
struct UnsteadyMethodInfo {
  UnsteadyMethod method;
  std::string_view name;         ///< stable name (YAML, CLI, JSON)
  std::string_view description;  ///< one line, with its source
  AicSetFunction aic_set;        ///< null for methods without D(k) (strip theory)
  GafSetFunction gaf_set;        ///< null for methods with D(k): their Q(k) comes from D(k)
};

/// The table, in the enumerators' order.
[[nodiscard]] std::span<const UnsteadyMethodInfo> unsteady_methods() noexcept;
[[nodiscard]] const UnsteadyMethodInfo& method_info(UnsteadyMethod method);
[[nodiscard]] const char* to_string(UnsteadyMethod method) noexcept;
/// The method of a name of the table; empty for an unknown name.
[[nodiscard]] std::optional<UnsteadyMethod> parse_unsteady_method(std::string_view name) noexcept;
/// "dlm, dlm_quartic, strip, seed_dlm, dhm or dpm" (for error messages and --help).
[[nodiscard]] std::string unsteady_method_names();
/// True when the method gives D(k) (everything but strip theory).
[[nodiscard]] bool has_aic(UnsteadyMethod method);

/// D(k) of the method at every k (one call: the methods share the geometry over k). Throws
/// ArgumentError for a method without D(k), invalid options, or what the method throws.
[[nodiscard]] std::vector<Eigen::MatrixXcd> unsteady_aic_set(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                                             const UnsteadyAeroOptions& options);
/// D(k) one k at a time (compute_gaf_set's provider): the method at a single k. Throws as above.
[[nodiscard]] AicProvider unsteady_aic_provider(const geometry::Mesh& mesh, const UnsteadyAeroOptions& options);

/// D(k) at a set of k per call (compute_gaf_set's set provider): unsteady_aic_set on a copy of
/// the mesh. Throws as above.
[[nodiscard]] AicSetProvider unsteady_aic_set_provider(const geometry::Mesh& mesh, const UnsteadyAeroOptions& options);

/// Reuse of AIC sets between analyses (the with/without-P Kg cases of one run, the points of a
/// study that keep the planform, the Machs an envelope revisits). The key is the exact geometry
/// of every panel (corners, vortex points, control points, normals, bit for bit), the
/// symmetry, the reduced frequencies, the method and every option it reads: a hit returns the
/// very matrices a fresh computation would. Thread-safe; two threads asking for the same missing
/// key compute it once (the second waits).
class AicCache {
 public:
  using AicSet = std::vector<Eigen::MatrixXcd>;
  /// The set of unsteady_aic_set(mesh, ks, options), computed on a miss.
  [[nodiscard]] std::shared_ptr<const AicSet> get(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                                  const UnsteadyAeroOptions& options);
  [[nodiscard]] long hits() const;
  [[nodiscard]] long misses() const;
  [[nodiscard]] std::size_t size() const;  ///< sets held
  [[nodiscard]] std::size_t bytes() const;  ///< memory of the matrices held [bytes]
  [[nodiscard]] long evictions() const;     ///< sets dropped to keep within the limit
  /// The memory the cache may hold [bytes] (default 64 MiB: four sets of 256 boxes at 16 k, what
  /// a point of a study reuses; the example junction sweep then peaks at 173 MB instead of 862 MB
  /// with unchanged reuse, 55 of 109 sets): after each new set, the least
  /// recently used sets are dropped until the matrices held fit (a set in use by a caller stays
  /// alive with its caller; the newest set is always kept).
  void set_max_bytes(std::size_t max_bytes);
  [[nodiscard]] std::size_t max_bytes() const;
  void clear();

 private:
  struct Entry;
  void evict_locked(const std::shared_ptr<Entry>& keep);
  mutable std::mutex mutex_;
  std::map<std::uint64_t, std::vector<std::shared_ptr<Entry>>> entries_;  // by hash; exact key inside
  long hits_ = 0, misses_ = 0, evictions_ = 0, tick_ = 0;
  std::size_t bytes_ = 0, max_bytes_ = std::size_t{64} << 20;
};

}  // namespace brace::aero
