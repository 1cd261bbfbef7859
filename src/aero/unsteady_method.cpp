// The table of unsteady methods, the AIC factory and its cache (see unsteady_method.hpp).
#include "brace/aero/unsteady_method.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/doublet_point.hpp"
#include "brace/aero/seed_doublet_lattice.hpp"
#include "brace/core/error.hpp"
#include "brace/core/text.hpp"

namespace brace::aero {

namespace {

DlmOptions dlm_options(const UnsteadyAeroOptions& o) {
  DlmOptions d;
  d.mach = o.mach;
  d.reference_semichord = o.reference_semichord;
  d.integrals = o.integrals;
  d.approximation =
      o.method == UnsteadyMethod::kDlmQuartic ? DlmOptions::Approximation::kQuartic : DlmOptions::Approximation::kQuadratic;
  return d;
}

std::vector<Eigen::MatrixXcd> dlm_set(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                      const UnsteadyAeroOptions& o) {
  return doublet_lattice_aic_set(mesh, ks, dlm_options(o));
}

std::vector<Eigen::MatrixXcd> seed_dlm_set(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                           const UnsteadyAeroOptions& o) {
  SeedDlmOptions s;
  s.mach = o.mach, s.reference_semichord = o.reference_semichord, s.gauss_points = o.gauss_points;
  s.integrals = o.integrals;
  return seed_doublet_lattice_aic_set(mesh, ks, s);
}

std::vector<Eigen::MatrixXcd> dhm_set(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                      const UnsteadyAeroOptions& o) {
  DhmOptions s;
  s.mach = o.mach, s.reference_semichord = o.reference_semichord, s.integrals = o.integrals;
  return doublet_hybrid_aic_set(mesh, ks, s);
}

std::vector<Eigen::MatrixXcd> dpm_set(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                      const UnsteadyAeroOptions& o) {
  DpmOptions s;  // strip-sum (Eversman-Pitt) self term
  s.mach = o.mach, s.reference_semichord = o.reference_semichord, s.integrals = o.integrals;
  return doublet_point_aic_set(mesh, ks, s);
}

std::vector<Eigen::MatrixXcd> strip_gaf_set(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                            const std::vector<MotionSamples>& motions, const UnsteadyAeroOptions& o) {
  std::vector<std::string> names;
  for (std::size_t j = 0; j < motions.size(); ++j) names.push_back("mode " + std::to_string(j + 1));
  UnsteadyOptions uo;
  uo.reference_semichord = o.reference_semichord;
  uo.reference = o.reference;
  StripTheoryOptions so = o.strip;
  so.mach = o.mach;
  std::vector<Eigen::MatrixXcd> out;
  out.reserve(ks.size());
  for (double k : ks) out.push_back(strip_theory_loads(mesh, k, motions, names, uo, so).gaf);
  return out;
}

// The one registration of each method.
constexpr UnsteadyMethodInfo kMethods[] = {
    {UnsteadyMethod::kDlm, "dlm", "classic doublet lattice, quadratic numerator (Albano & Rodden 1969)", &dlm_set,
     nullptr},
    {UnsteadyMethod::kDlmQuartic, "dlm_quartic",
     "classic doublet lattice, quartic numerator (Rodden, Taylor & McIntosh 1998)", &dlm_set, nullptr},
    {UnsteadyMethod::kStrip, "strip", "Theodorsen strip theory (NACA Report 496)", nullptr, &strip_gaf_set},
    {UnsteadyMethod::kSeedDlm, "seed_dlm", "the seed's doublet lattice, Gauss points of seed Table 4.1", &seed_dlm_set,
     nullptr},
    {UnsteadyMethod::kDhm, "dhm", "the seed's doublet hybrid method, seed Table 4.3", &dhm_set, nullptr},
    {UnsteadyMethod::kDpm, "dpm", "the seed's doublet point method (seed Sec. 4.3)", &dpm_set, nullptr},
};

void push(std::vector<double>& key, const Eigen::Vector3d& v) { key.insert(key.end(), {v.x(), v.y(), v.z()}); }

// Everything an AIC set reads, as one vector compared bit for bit.
std::vector<double> aic_key(const geometry::Mesh& mesh, const std::vector<double>& ks, const UnsteadyAeroOptions& o) {
  std::vector<double> key;
  key.reserve(mesh.panels.size() * 26 + ks.size() + 8);
  key.insert(key.end(), {static_cast<double>(mesh.symmetry), static_cast<double>(mesh.panels.size()),
                         static_cast<double>(o.method), o.mach, o.reference_semichord,
                         static_cast<double>(o.integrals), static_cast<double>(o.gauss_points),
                         static_cast<double>(ks.size())});
  key.insert(key.end(), ks.begin(), ks.end());
  for (const auto& p : mesh.panels) {
    for (const auto& c : p.corners) push(key, c);
    push(key, p.vortex_a);
    push(key, p.vortex_b);
    push(key, p.control_point);
    push(key, p.normal);
    push(key, p.geometric_normal);
    key.insert(key.end(), {p.area, p.chord, p.width, p.x_over_c});
  }
  return key;
}

std::uint64_t fnv1a(const std::vector<double>& key) {
  std::uint64_t h = 1469598103934665603ULL;
  for (double d : key) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &d, sizeof bits);
    for (int i = 0; i < 8; ++i) {
      h ^= (bits >> (8 * i)) & 0xffU;
      h *= 1099511628211ULL;
    }
  }
  return h;
}

}  // namespace

void UnsteadyAeroOptions::validate() const {
  (void)method_info(method);
  if (!(mach >= 0.0 && mach < 1.0))
    throw ArgumentError("UnsteadyAeroOptions.mach = " + format_g(mach) + " must be in [0, 1)");
  if (!(reference_semichord > 0.0) || !std::isfinite(reference_semichord))
    throw ArgumentError("UnsteadyAeroOptions.reference_semichord = " + format_g(reference_semichord) +
                        " must be > 0 [m]");
  if (gauss_points < 0 || gauss_points > 64)
    throw ArgumentError("UnsteadyAeroOptions.gauss_points = " + std::to_string(gauss_points) +
                        " must be in [0, 64] (0: seed Table 4.1)");
}

std::span<const UnsteadyMethodInfo> unsteady_methods() noexcept { return kMethods; }

const UnsteadyMethodInfo& method_info(UnsteadyMethod method) {
  for (const auto& m : kMethods)
    if (m.method == method) return m;
  throw ArgumentError("unsteady method " + std::to_string(static_cast<int>(method)) + " is not registered");
}

const char* to_string(UnsteadyMethod method) noexcept {
  for (const auto& m : kMethods)
    if (m.method == method) return m.name.data();
  return "?";
}

std::optional<UnsteadyMethod> parse_unsteady_method(std::string_view name) noexcept {
  for (const auto& m : kMethods)
    if (m.name == name) return m.method;
  return std::nullopt;
}

std::string unsteady_method_names() {
  std::string s;
  const std::size_t n = std::size(kMethods);
  for (std::size_t i = 0; i < n; ++i) s += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string(kMethods[i].name);
  return s;
}

bool has_aic(UnsteadyMethod method) { return method_info(method).aic_set != nullptr; }

std::vector<Eigen::MatrixXcd> unsteady_aic_set(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                               const UnsteadyAeroOptions& options) {
  options.validate();
  const UnsteadyMethodInfo& m = method_info(options.method);
  if (m.aic_set == nullptr)
    throw ArgumentError(std::string("unsteady method '") + std::string(m.name) +
                        "' has no pressure influence matrix D(k): its generalized forces come from its own loads");
  return m.aic_set(mesh, ks, options);
}

AicProvider unsteady_aic_provider(const geometry::Mesh& mesh, const UnsteadyAeroOptions& options) {
  options.validate();
  if (!has_aic(options.method))
    throw ArgumentError(std::string("unsteady method '") + to_string(options.method) +
                        "' has no pressure influence matrix D(k)");
  if (options.method == UnsteadyMethod::kDlm || options.method == UnsteadyMethod::kDlmQuartic)
    return dlm_aic_provider(mesh, dlm_options(options));  // one k at a time, as doublet_lattice_aic
  return [mesh, options](double k) { return std::move(unsteady_aic_set(mesh, {k}, options).front()); };
}

AicSetProvider unsteady_aic_set_provider(const geometry::Mesh& mesh, const UnsteadyAeroOptions& options) {
  options.validate();
  if (!has_aic(options.method))
    throw ArgumentError(std::string("unsteady method '") + to_string(options.method) +
                        "' has no pressure influence matrix D(k)");
  auto m = std::make_shared<const geometry::Mesh>(mesh);
  return [m, options](const std::vector<double>& ks) { return unsteady_aic_set(*m, ks, options); };
}

struct AicCache::Entry {
  std::vector<double> key;
  std::mutex computing;
  std::shared_ptr<const AicSet> value;
  std::size_t bytes = 0;
  long last_use = 0;
};

namespace {
std::size_t set_bytes(const AicCache::AicSet& s) {
  std::size_t b = 0;
  for (const auto& m : s) b += static_cast<std::size_t>(m.size()) * sizeof(std::complex<double>);
  return b;
}
}  // namespace

void AicCache::evict_locked(const std::shared_ptr<Entry>& keep) {
  while (bytes_ > max_bytes_) {
    std::uint64_t victim_hash = 0;
    std::shared_ptr<Entry> victim;
    for (const auto& [h, bucket] : entries_)
      for (const auto& e : bucket)
        if (e != keep && e->value && (!victim || e->last_use < victim->last_use)) {
          victim = e;
          victim_hash = h;
        }
    if (!victim) return;
    auto& bucket = entries_[victim_hash];
    bucket.erase(std::remove(bucket.begin(), bucket.end(), victim), bucket.end());
    if (bucket.empty()) entries_.erase(victim_hash);
    bytes_ -= victim->bytes;
    ++evictions_;
  }
}

std::shared_ptr<const AicCache::AicSet> AicCache::get(const geometry::Mesh& mesh, const std::vector<double>& ks,
                                                      const UnsteadyAeroOptions& options) {
  std::vector<double> key = aic_key(mesh, ks, options);
  const std::uint64_t h = fnv1a(key);
  std::shared_ptr<Entry> entry;
  std::unique_lock<std::mutex> own;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto& bucket = entries_[h];
    for (const auto& e : bucket)
      if (e->key.size() == key.size() && std::memcmp(e->key.data(), key.data(), key.size() * sizeof(double)) == 0) {
        entry = e;
        break;
      }
    if (entry) {
      ++hits_;
      entry->last_use = ++tick_;
    } else {
      ++misses_;
      entry = std::make_shared<Entry>();
      entry->key = std::move(key);
      entry->last_use = ++tick_;
      own = std::unique_lock<std::mutex>(entry->computing);  // taken before the entry is visible
      bucket.push_back(entry);
    }
  }
  if (own.owns_lock()) {
    try {
      entry->value = std::make_shared<const AicSet>(unsteady_aic_set(mesh, ks, options));
      entry->bytes = set_bytes(*entry->value);
      const std::lock_guard<std::mutex> lock(mutex_);
      bytes_ += entry->bytes;
      evict_locked(entry);
    } catch (...) {
      own.unlock();
      const std::lock_guard<std::mutex> lock(mutex_);
      auto& bucket = entries_[h];
      bucket.erase(std::remove(bucket.begin(), bucket.end(), entry), bucket.end());
      throw;
    }
    return entry->value;
  }
  const std::lock_guard<std::mutex> wait(entry->computing);  // until the computing thread is done
  if (!entry->value) return get(mesh, ks, options);           // it failed: compute (and fail) here
  return entry->value;
}

long AicCache::hits() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}
long AicCache::misses() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return misses_;
}
std::size_t AicCache::bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}
long AicCache::evictions() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return evictions_;
}
void AicCache::set_max_bytes(std::size_t max_bytes) {
  const std::lock_guard<std::mutex> lock(mutex_);
  max_bytes_ = max_bytes;
  evict_locked(nullptr);
}
std::size_t AicCache::max_bytes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return max_bytes_;
}

std::size_t AicCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  for (const auto& [h, b] : entries_) n += b.size();
  return n;
}
void AicCache::clear() {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
  hits_ = misses_ = evictions_ = 0;
  bytes_ = 0;
}

}  // namespace brace::aero
