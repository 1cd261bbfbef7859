// Mode names from energy shares (structure/mode_energy.hpp) on a beam whose modes are known by
// construction: a uniform cantilever along x with uncoupled properties (centroid, shear centre
// and mass centre on the axis) has pure modes: bending in the softer plane first, then the
// stiffer plane, torsion, axial (the stiffnesses are chosen so that the closed-form frequencies
// (1.875^2 / 2 pi) sqrt(EI / m L^4) = 1.24 and 3.91 Hz, sqrt(GJ / I_p) / 4 L = 13.98 Hz and
// sqrt(EA / m) / 4 L = 22.10 Hz fall among the first 8 modes).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brace/core/error.hpp"
#include "brace/structure/mode_energy.hpp"

namespace {
using namespace brace;
using namespace brace::structure;

// 8 elements, 8 m along x; the local x-y plane contains global z (orientation z).
Model cantilever() {
  Model m;
  const int n = 8;
  for (int i = 0; i <= n; ++i) m.nodes.push_back({NodeId{i + 1}, Eigen::Vector3d(1.0 * i, 0, 0)});
  for (int e = 0; e < n; ++e) {
    BeamElement b;
    b.id = ElementId{e + 1};
    b.node_a = NodeId{e + 1};
    b.node_b = NodeId{e + 2};
    b.orientation = Eigen::Vector3d::UnitZ();
    b.properties.EA = Polynomial{5e7};
    b.properties.GJ = Polynomial{2e5};
    b.properties.EI_yy = Polynomial{2e7};
    b.properties.EI_zz = Polynomial{2e6};
    b.properties.mass = Polynomial{100.0};
    b.properties.mass_inertia_cg = Polynomial{1.0};
    m.beams.push_back(b);
  }
  m.supports.push_back({NodeId{1}});
  m.reindex();
  return m;
}

TEST(ModeEnergy, PureModesOfAnUncoupledCantileverAreNamedByConstruction) {
  const AssembledModel am(cantilever());
  ModesOptions o;
  o.n_modes = 8;
  o.solver = ModesOptions::Solver::kDense;
  const ModesResult modes = solve_modes(am, o);
  ASSERT_EQ(modes.status, Status::kSuccess);
  const std::vector<ComponentGroup> groups = {{"inner", {ElementId{1}, ElementId{2}, ElementId{3}, ElementId{4}}},
                                              {"outer", {ElementId{5}, ElementId{6}, ElementId{7}, ElementId{8}}}};
  const auto e = mode_energies(am, modes, groups);
  ASSERT_EQ(e.size(), 8u);
  const int tip = 6 * 8;  // node 9's DOFs
  for (const auto& x : e) {
    std::printf("mode %d %.6f Hz: %s; kinetic %s; strain %s; inner %.4f / %.4f, outer %.4f / %.4f\n", x.mode + 1,
                x.frequency_hz, x.name.c_str(), describe(x.kinetic).c_str(), describe(x.strain).c_str(),
                x.components[0].kinetic, x.components[0].strain, x.components[1].kinetic, x.components[1].strain);
    const EnergyShares& s = x.strain;
    EXPECT_NEAR(s.axial + s.torsion + s.vertical_bending + s.in_plane_bending + s.other, 1.0, 1e-12);
    EXPECT_NEAR(x.components[0].kinetic + x.components[1].kinetic, 1.0, 1e-12);
    EXPECT_NEAR(x.components[0].strain + x.components[1].strain, 1.0, 1e-12);
    // Each mode is pure: one motion carries all its energy (to rounding).
    const double top = std::max({s.axial, s.torsion, s.vertical_bending, s.in_plane_bending});
    EXPECT_NEAR(top, 1.0, 1e-10) << x.name;
    const double k_top =
        std::max({x.kinetic.axial, x.kinetic.torsion, x.kinetic.vertical_bending, x.kinetic.in_plane_bending});
    EXPECT_NEAR(k_top, 1.0, 1e-10) << x.name;
    // The names agree with the shape: vertical bending moves the tip along z, in-plane along y.
    const double uy = std::abs(modes.shapes(tip + 1, x.mode)), uz = std::abs(modes.shapes(tip + 2, x.mode));
    if (s.vertical_bending > 0.5) EXPECT_GT(uz, 1e3 * uy) << x.name;
    if (s.in_plane_bending > 0.5) EXPECT_GT(uy, 1e3 * uz) << x.name;
  }
  // EI 2e6 about local z: deflection along local y = global z, the softer plane: vertical first.
  EXPECT_EQ(e[0].name, "outer vertical bending");
  EXPECT_NEAR(e[0].strain.vertical_bending, 1.0, 1e-10);
  // a cantilever's first mode: the outer half moves most, the inner half bends most
  EXPECT_GT(e[0].components[1].kinetic, e[0].components[0].kinetic);
  EXPECT_GT(e[0].components[0].strain, e[0].components[1].strain);
  // First torsion (and axial) mode of a uniform clamped-free bar: phi = sin(pi x / 2L); the
  // inner half holds int_0^{L/2} sin^2 / int_0^L sin^2 = 1/2 - 1/pi of the kinetic energy and
  // 1/2 + 1/pi of the strain energy (cos^2). Tolerance: 8 linear-interpolation elements, O(h^2).
  for (const auto& x : e) {
    if (x.strain.torsion < 0.5 && x.strain.axial < 0.5) continue;
    std::printf("mode %d inner half: kinetic %.6f (closed form %.6f), strain %.6f (%.6f)\n", x.mode + 1,
                x.components[0].kinetic, 0.5 - 1.0 / M_PI, x.components[0].strain, 0.5 + 1.0 / M_PI);
    EXPECT_NEAR(x.components[0].kinetic, 0.5 - 1.0 / M_PI, 1e-3);
    EXPECT_NEAR(x.components[0].strain, 0.5 + 1.0 / M_PI, 3e-3);
    break;
  }
  bool in_plane = false, torsion = false, axial = false;
  for (const auto& x : e) {
    in_plane = in_plane || x.name.find("in-plane bending") != std::string::npos;
    torsion = torsion || x.name.find("torsion") != std::string::npos;
    axial = axial || x.name.find("axial") != std::string::npos;
  }
  EXPECT_TRUE(in_plane && torsion && axial);
  EXPECT_THROW((void)mode_energies(am, modes, {{"bad", {ElementId{99}}}}), ArgumentError);
}

}  // namespace
