// The table of unsteady methods, the AIC factory and its cache (aero/unsteady_method.hpp):
// every registered name round-trips, the factory gives each method's own matrices bit for bit,
// and the cache returns the very matrices a fresh computation would.
#include <gtest/gtest.h>

#include <cstdio>

#include <set>
#include <string>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/doublet_point.hpp"
#include "brace/aero/seed_doublet_lattice.hpp"
#include "brace/aero/unsteady_method.hpp"
#include "brace/core/error.hpp"

namespace {

using namespace brace;
using aero::UnsteadyMethod;

geometry::Mesh wing(int nc = 3, int ns = 4) {
  geometry::LiftingSurface w;
  w.name = "wing";
  geometry::Section a, b;
  a.leading_edge = {0.0, 0.0, 0.0};
  a.chord = 1.2;
  b.leading_edge = {0.6, 3.0, 0.0};
  b.chord = 0.6;
  w.sections = {a, b};
  w.chordwise = {geometry::Spacing::Kind::kUniform, nc, {}};
  w.spanwise = {{geometry::Spacing::Kind::kUniform, ns, {}}};
  return geometry::build_mesh({w}, geometry::Symmetry::kSymmetric);
}

double max_diff(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace

TEST(UnsteadyMethod, EveryRegisteredNameRoundTripsAndIsUnique) {
  std::set<std::string> names;
  for (const auto& m : aero::unsteady_methods()) {
    EXPECT_TRUE(names.insert(std::string(m.name)).second) << m.name;
    EXPECT_EQ(aero::parse_unsteady_method(m.name), m.method);
    EXPECT_EQ(std::string(aero::to_string(m.method)), m.name);
    EXPECT_NE(m.aic_set == nullptr, m.gaf_set == nullptr) << m.name << ": exactly one of D(k) and Q(k)";
    EXPECT_FALSE(m.description.empty());
  }
  EXPECT_EQ(names.size(), 6u);
  EXPECT_FALSE(aero::parse_unsteady_method("dmp").has_value());
  EXPECT_EQ(aero::unsteady_method_names(), "dlm, dlm_quartic, strip, seed_dlm, dhm or dpm");
  EXPECT_FALSE(aero::has_aic(UnsteadyMethod::kStrip));
  EXPECT_TRUE(aero::has_aic(UnsteadyMethod::kDpm));
}

TEST(UnsteadyMethod, TheFactoryGivesEachMethodsOwnMatrices) {
  const geometry::Mesh mesh = wing();
  const std::vector<double> ks{0.0, 0.3, 1.0};
  aero::UnsteadyAeroOptions o;
  o.mach = 0.5;
  o.reference_semichord = 0.45;
  aero::DlmOptions d;
  d.mach = o.mach;
  d.reference_semichord = o.reference_semichord;
  {
    o.method = UnsteadyMethod::kDlmQuartic;
    d.approximation = aero::DlmOptions::Approximation::kQuartic;
    const auto got = aero::unsteady_aic_set(mesh, ks, o);
    const auto ref = aero::doublet_lattice_aic_set(mesh, ks, d);
    for (std::size_t i = 0; i < ks.size(); ++i) EXPECT_EQ(max_diff(got[i], ref[i]), 0.0);
    // one k at a time: doublet_lattice_aic itself
    const auto one = aero::unsteady_aic_provider(mesh, o)(0.3);
    EXPECT_EQ(max_diff(one, aero::doublet_lattice_aic(mesh, 0.3, d)), 0.0);
  }
  {
    o.method = UnsteadyMethod::kDpm;
    aero::DpmOptions p;
    p.mach = o.mach;
    p.reference_semichord = o.reference_semichord;
    const auto got = aero::unsteady_aic_set(mesh, ks, o);
    for (std::size_t i = 0; i < ks.size(); ++i) EXPECT_EQ(max_diff(got[i], aero::doublet_point_aic(mesh, ks[i], p)), 0.0);
  }
  {
    o.method = UnsteadyMethod::kSeedDlm;
    o.gauss_points = 4;
    aero::SeedDlmOptions s;
    s.mach = o.mach;
    s.reference_semichord = o.reference_semichord;
    s.gauss_points = 4;
    const auto got = aero::unsteady_aic_set(mesh, ks, o);
    for (std::size_t i = 0; i < ks.size(); ++i)
      EXPECT_EQ(max_diff(got[i], aero::seed_doublet_lattice_aic(mesh, ks[i], s)), 0.0);
  }
  o.method = UnsteadyMethod::kStrip;
  EXPECT_THROW((void)aero::unsteady_aic_set(mesh, ks, o), ArgumentError);
  o.method = UnsteadyMethod::kDlm;
  o.mach = 1.0;
  EXPECT_THROW((void)aero::unsteady_aic_set(mesh, ks, o), ArgumentError);
}

TEST(UnsteadyMethod, AicCacheReturnsTheSameMatricesAsAFreshComputation) {
  const geometry::Mesh mesh = wing();
  aero::UnsteadyAeroOptions o;
  o.mach = 0.8;
  o.reference_semichord = 2.0;
  const std::vector<double> ks{0.0, 0.1, 0.5};
  aero::AicCache cache;
  const auto a = cache.get(mesh, ks, o);
  const auto b = cache.get(mesh, ks, o);
  EXPECT_EQ(cache.misses(), 1);
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(a.get(), b.get());
  const auto fresh = aero::unsteady_aic_set(mesh, ks, o);
  ASSERT_EQ(fresh.size(), a->size());
  for (std::size_t i = 0; i < fresh.size(); ++i) EXPECT_EQ(max_diff(fresh[i], (*a)[i]), 0.0);
  o.mach = 0.805;  // another key
  (void)cache.get(mesh, ks, o);
  EXPECT_EQ(cache.misses(), 2);
  o.method = UnsteadyMethod::kDlmQuartic;  // another method, another key
  (void)cache.get(mesh, ks, o);
  EXPECT_EQ(cache.misses(), 3);
  {  // any change of the geometry is another key
    geometry::Mesh moved = mesh;
    moved.panels[3].corners[0].x() += 1e-12;
    (void)cache.get(moved, ks, o);
    EXPECT_EQ(cache.misses(), 4);
  }
  EXPECT_EQ(cache.size(), 4u);
  cache.clear();
  EXPECT_EQ(cache.size(), 0u);
}

// The memory limit: least recently used sets go first, the newest is kept, a set a caller holds
// stays valid after its eviction, and a revisited evicted key is computed again (same numbers).
TEST(UnsteadyMethod, AicCacheKeepsWithinItsMemoryLimit) {
  const geometry::Mesh mesh = wing();
  aero::UnsteadyAeroOptions o;
  o.mach = 0.8;
  o.reference_semichord = 2.0;
  const std::vector<double> ks{0.1, 0.5};
  const std::size_t one = ks.size() * static_cast<std::size_t>(mesh.n_panel()) * mesh.n_panel() * 16;
  aero::AicCache cache;
  cache.set_max_bytes(2 * one);  // room for two sets
  const auto a = cache.get(mesh, ks, o);
  o.mach = 0.81;
  (void)cache.get(mesh, ks, o);
  o.mach = 0.8;
  (void)cache.get(mesh, ks, o);  // a hit: M 0.8 is now the most recently used
  o.mach = 0.82;
  (void)cache.get(mesh, ks, o);  // a third set: M 0.81 (least recently used) goes
  std::printf("held %zu sets, %zu bytes (limit %zu), %ld evicted, %ld hits, %ld misses\n", cache.size(), cache.bytes(),
              cache.max_bytes(), cache.evictions(), cache.hits(), cache.misses());
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_LE(cache.bytes(), 2 * one);
  EXPECT_EQ(cache.evictions(), 1);
  o.mach = 0.8;
  (void)cache.get(mesh, ks, o);
  EXPECT_EQ(cache.hits(), 2) << "M 0.8 was kept";
  o.mach = 0.81;
  const auto again = cache.get(mesh, ks, o);
  EXPECT_EQ(cache.misses(), 4) << "M 0.81 was evicted and is computed again";
  EXPECT_EQ(max_diff((*again)[1], aero::unsteady_aic_set(mesh, ks, o)[1]), 0.0);
  EXPECT_EQ(max_diff((*a)[0], aero::unsteady_aic_set(mesh, ks, [&] {
                               auto p = o;
                               p.mach = 0.8;
                               return p;
                             }())[0]),
            0.0)
      << "a set held by its caller stays valid";
  cache.set_max_bytes(0);  // only the newest... none is new now: everything not held goes
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(cache.bytes(), 0u);
}
