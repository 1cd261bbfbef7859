// Cross-check of brace's shell and beam models against CalculiX 2.20 (see README.md): the
// model exported by io::write_calculix_input, run by ccx (*FREQUENCY), the first 10
// frequencies compared on two meshes. Skipped, with the runner's message, when ccx is absent.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "brace/core/error.hpp"
#include "brace/io/calculix/calculix.hpp"
#include "brace/sbw/detailed_box.hpp"
#include "brace/sbw/generator.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "support/verification_record.hpp"

using namespace brace;
using namespace brace::structure;
namespace fs = std::filesystem;

namespace {

constexpr int kModes = 10;
// Tolerances on max |brace/ccx - 1| over the 10 modes on the finest mesh, from the measured
// convergence (README.md): the difference on the previous mesh divided by the h^2 factor of
// the refinement step (4 for 16 -> 32, 2.25 for the box's 32x8x4 -> 48x12x6), rounded up:
// 2.30e-2 / 4 -> 6e-3 (measured 3.3e-3) and 1.40e-1 / 2.25 -> 6.5e-2 (measured 4.2e-2).
constexpr double kPlateTolerance = 6e-3, kBoxTolerance = 6.5e-2;
const std::vector<int> kPlateMeshes = {8, 16, 32};     // n x n
const std::vector<int> kBoxMeshes = {1, 2, 3};         // refinement r: 16 r spanwise, 4 r chordwise, 2 r on the webs
constexpr double kE = 70e9, kNu = 0.3, kRho = 2700.0;  // aluminium
const IsotropicMaterial kAl{kE, 0.0, kNu, kRho};

ShellElement shell(int id, std::array<int, 4> n, double t) {
  ShellElement e;
  e.id = {id};
  e.nodes = {NodeId{n[0]}, NodeId{n[1]}, NodeId{n[2]}, NodeId{n[3]}};
  e.section = homogeneous_section(plane_stress(kAl), t);
  return e;
}

// (a) Square cantilever plate a x a, thickness t, n x n QUAD4, clamped along x = 0.
constexpr double kPlateA = 1.0, kPlateT = 0.01;  // t / a = 0.01
Model cantilever_plate(int n) {
  Model m;
  m.name = "cantilever plate " + std::to_string(n) + "x" + std::to_string(n);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      Node nd;
      nd.id = {1 + i + (n + 1) * j};
      nd.position = {kPlateA * i / n, kPlateA * j / n, 0.0};
      m.nodes.push_back(nd);
      if (i == 0) m.supports.push_back({nd.id, parse_dofs("123456")});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int n1 = 1 + i + (n + 1) * j;
      m.shells.push_back(shell(1 + i + n * j, {n1, n1 + 1, n1 + n + 2, n1 + n + 1}, kPlateT));
    }
  m.reindex();
  return m;
}

// (b) Wing box: chord x in [0, c], span y in [0, L], height z in [-h/2, h/2]; skins (top,
// bottom) and spar webs (x = 0, c) of shells, four spar caps of square beams at the corners,
// clamped at the root y = 0.
constexpr double kBoxC = 0.3, kBoxH = 0.1, kBoxL = 1.5, kSkinT = 0.003, kWebT = 0.002, kCapB = 0.015;
const io::CalculixBeamSection kCap{kAl, kCapB, kCapB};

struct Box {
  Model model;
  io::CalculixOptions options;
};

Box wing_box(int ns, int nc, int nh, bool caps = true) {
  Box b;
  Model& m = b.model;
  m.name = "wing box " + std::to_string(ns) + "x" + std::to_string(nc) + "x" + std::to_string(nh);
  // perimeter points around the section: bottom skin (+x), rear web (+z), top skin (-x),
  // front web (-z): the shell normals (edge direction x span direction) all point inwards
  const int np = 2 * nc + 2 * nh;
  std::vector<Eigen::Vector2d> xz;
  for (int k = 0; k < nc; ++k) xz.push_back({kBoxC * k / nc, -kBoxH / 2});
  for (int k = 0; k < nh; ++k) xz.push_back({kBoxC, -kBoxH / 2 + kBoxH * k / nh});
  for (int k = 0; k < nc; ++k) xz.push_back({kBoxC - kBoxC * k / nc, kBoxH / 2});
  for (int k = 0; k < nh; ++k) xz.push_back({0.0, kBoxH / 2 - kBoxH * k / nh});
  const auto id = [&](int p, int j) { return 1 + (p % np) + np * j; };
  for (int j = 0; j <= ns; ++j)
    for (int p = 0; p < np; ++p) {
      Node nd;
      nd.id = {id(p, j)};
      nd.position = {xz[p][0], kBoxL * j / ns, xz[p][1]};
      m.nodes.push_back(nd);
      if (j == 0) m.supports.push_back({nd.id, parse_dofs("123456")});
    }
  int eid = 0;
  for (int j = 0; j < ns; ++j)
    for (int p = 0; p < np; ++p) {
      const bool web = (p >= nc && p < nc + nh) || p >= 2 * nc + nh;
      m.shells.push_back(shell(++eid, {id(p, j), id(p + 1, j), id(p + 1, j + 1), id(p, j + 1)}, web ? kWebT : kSkinT));
    }
  const BeamProperties cap = io::rectangle_beam_properties(kCap);
  for (int corner : {0, nc, nc + nh, 2 * nc + nh})
    if (caps)
      for (int j = 0; j < ns; ++j) {
        BeamElement be;
        be.id = {++eid};
        be.node_a = {id(corner, j)};
        be.node_b = {id(corner, j + 1)};
        be.orientation = Eigen::Vector3d::UnitX();
        be.properties = cap;
        m.beams.push_back(be);
        b.options.beam_sections[be.id.value] = kCap;
      }
  m.reindex();
  return b;
}

std::vector<double> brace_hz(const Model& m) {
  const AssembledModel am(m);
  ModesOptions o;
  o.n_modes = kModes;
  const ModesResult r = solve_modes(am, o);
  EXPECT_EQ(r.status, Status::kSuccess) << r.message;
  std::printf("  brace: %d free DOFs, %s\n", am.n_free(), r.method.c_str());
  return {r.frequency_hz.data(), r.frequency_hz.data() + r.frequency_hz.size()};
}

fs::path work_dir(const std::string& name) { return fs::current_path() / "calculix_cross_check" / name; }

// Runs ccx; skips the calling test when ccx is absent (returns false).
bool ccx_hz(const Model& m, io::CalculixOptions o, const std::string& name, std::vector<double>& hz) {
  o.n_modes = kModes;
  o.n_threads = 2;
  const io::CalculixRun run = io::run_calculix(m, o, work_dir(name));
  if (run.status == io::CalculixRunStatus::kExecutableNotFound) return false;
  EXPECT_EQ(run.status, io::CalculixRunStatus::kSuccess) << run.message;
  std::printf("  ccx: %.3f s wall (%s)\n", run.seconds, run.input.string().c_str());
  hz = run.frequencies.frequency_hz;
  return true;
}

// Prints every pair; returns the largest |brace / ccx - 1| over the modes.
double compare(const char* what, const std::vector<double>& b, const std::vector<double>& c) {
  double worst = 0.0;
  std::printf("  %-28s mode   brace [Hz]          ccx [Hz]            brace/ccx - 1\n", what);
  for (int k = 0; k < kModes && k < static_cast<int>(b.size()) && k < static_cast<int>(c.size()); ++k) {
    const double d = b[k] / c[k] - 1.0;
    worst = std::max(worst, std::abs(d));
    std::printf("  %-28s %4d   %-18.10g  %-18.10g  %+.4e\n", what, k + 1, b[k], c[k], d);
  }
  std::printf("  %-28s max |brace/ccx - 1| = %.4e\n", what, worst);
  return worst;
}

#define SKIP_WITHOUT_CCX(ok)                                                                     \
  if (!(ok))                                                                                     \
  GTEST_SKIP() << "CalculiX 'ccx' not found on PATH (install the Debian package calculix-ccx): " \
                  "cross-check not run"

}  // namespace

// The deck of a small model: the cards the mapping promises (no ccx needed).
TEST(CalculixCrossCheck, DeckCarriesTheModel) {
  Box b = wing_box(2, 2, 1);
  std::ostringstream os;
  io::write_calculix_input(os, b.model, b.options);
  const std::string deck = os.str();
  for (const char* card : {"*NODE, NSET=NALL", "*ELEMENT, TYPE=S4, ELSET=SHELL", "*SHELL SECTION, ELSET=SHELL",
                           "*ELASTIC\n70000000000, 0.29999999999999", "*DENSITY\n2700", "*ELEMENT, TYPE=B31",
                           "SECTION=RECT\n0.014999999999999999, 0.014999999999999999\n1, 0, 0", "*BOUNDARY\n1, 1, 6",
                           "*STEP\n*FREQUENCY\n10\n*END STEP"})
    EXPECT_NE(deck.find(card), std::string::npos) << "missing: " << card << "\n" << deck;
  // two shell sections (skin 3 mm, web 2 mm)
  EXPECT_NE(deck.find("\n0.003\n"), std::string::npos);  // 20-character fields
  EXPECT_NE(deck.find("\n0.002\n"), std::string::npos);
}

// Masses, a rigid link and a shell law with an independent G: the cards of the mapping.
TEST(CalculixCrossCheck, DeckCarriesMassesRigidLinksAndIndependentShear) {
  Box nb = wing_box(2, 2, 1, false);
  Model m = nb.model;
  const int np = 6, tip0 = 1 + np * 2;
  m.nodes.push_back({NodeId{1000}, {0.5 * kBoxC, kBoxL, 0.0}});
  RigidLink link{NodeId{1000}, {}};
  for (int p = 0; p < np; ++p) link.dependent.push_back(NodeId{tip0 + p});
  m.rigid_links.push_back(link);
  m.point_masses.push_back({NodeId{1000}, 2.5});
  m.supports.push_back({NodeId{1000}, parse_dofs("56")});
  const IsotropicMaterial shear{kE, 10e9, 0.0, kRho};  // G != E / 2(1 + nu)
  m.shells[0].section = homogeneous_section(plane_stress(shear), kSkinT);
  m.reindex();
  std::ostringstream os;
  io::write_calculix_input(os, m, nb.options);
  const std::string deck = os.str();
  // ROT NODE 1001 = the largest node id + 1, at the reference node
  for (const char* card : {"1001, 0.14999999999999999, 1.5, 0\n", "*ELEMENT, TYPE=MASS, ELSET=PMASS1\n",
                           "*MASS, ELSET=PMASS1\n2.5\n", "*NSET, NSET=RIGID1\n13, 14, 15, 16, 17, 18\n",
                           "*RIGID BODY, NSET=RIGID1, REF NODE=1000, ROT NODE=1001\n", "1001, 2, 3\n",
                           "*ELASTIC, TYPE=ENGINEERING CONSTANTS\n70000000000, 70000000000, 70000000000, 0, 0, 0, "
                           "10000000000, 10000000000,\n10000000000\n",
                           "*ORIENTATION, NAME=OR1\n1, 0, 0, 0, 1, 0\n", "ELSET=SO1, MATERIAL=MSHELL"})
    EXPECT_NE(deck.find(card), std::string::npos) << "missing: " << card << "\n" << deck;
}

TEST(CalculixCrossCheck, RefusesWhatTheDeckCannotCarry) {
  Box b = wing_box(2, 2, 1);
  std::ostringstream os;
  {
    Model m = b.model;
    m.shells[0].mass_form = ShellMassForm::kLumped;
    EXPECT_THROW(io::write_calculix_input(os, m, b.options), ArgumentError);
  }
  {
    Model m = b.model;
    m.shells[0].section = homogeneous_section(plane_stress(kAl), kSkinT, {.bending_ratio = 0.5});
    EXPECT_THROW(io::write_calculix_input(os, m, b.options), ArgumentError);
  }
  {
    Model m = b.model;
    m.point_masses.push_back({m.nodes[5].id, 1.0});
    io::write_calculix_input(os, m, b.options);  // translational mass: a MASS element
    m.point_masses[0].inertia = Eigen::Matrix3d::Identity();
    EXPECT_THROW(io::write_calculix_input(os, m, b.options), ArgumentError);  // no *ROTARY INERTIA in ccx 2.20
    m.point_masses[0].inertia.setZero();
    m.point_masses[0].offset = {0.0, 0.0, 0.1};
    EXPECT_THROW(io::write_calculix_input(os, m, b.options), ArgumentError);  // offset CG
  }
  {
    // rigid links: all six DOFs to a free node only, nodes not collinear, no beam node
    Box nb = wing_box(2, 2, 1, false);
    Model m = nb.model;
    const int np = 2 * 2 + 2 * 1, tip0 = 1 + np * 2;
    m.nodes.push_back({NodeId{1000}, {0.5 * kBoxC, kBoxL, 0.0}});
    RigidLink link{NodeId{1000}, {}};
    for (int p = 0; p < np; ++p) link.dependent.push_back(NodeId{tip0 + p});
    m.rigid_links.push_back(link);
    m.reindex();
    io::write_calculix_input(os, m, nb.options);
    Model partial = m;
    partial.rigid_links[0].dofs = parse_dofs("13");
    EXPECT_THROW(io::write_calculix_input(os, partial, nb.options), ArgumentError);
    Model collinear = m;
    collinear.rigid_links[0].dependent = {NodeId{tip0}, NodeId{tip0 + 1}};  // bottom skin line through...
    collinear.nodes.back().position =
        0.5 * (collinear.nodes[static_cast<std::size_t>(collinear.node_index(NodeId{tip0}, "t"))].position +
               collinear.nodes[static_cast<std::size_t>(collinear.node_index(NodeId{tip0 + 1}, "t"))].position);
    collinear.reindex();
    EXPECT_THROW(io::write_calculix_input(os, collinear, nb.options), ArgumentError);
    Model supported = m;
    supported.supports.push_back({NodeId{tip0}, parse_dofs("123")});
    EXPECT_THROW(io::write_calculix_input(os, supported, nb.options), ArgumentError);
    Model on_beam = b.model;  // the caps' corner nodes are beam nodes
    on_beam.nodes.push_back({NodeId{1000}, {0.5 * kBoxC, kBoxL, 0.0}});
    on_beam.rigid_links.push_back(link);
    on_beam.reindex();
    EXPECT_THROW(io::write_calculix_input(os, on_beam, b.options), ArgumentError);
  }
  {
    io::CalculixOptions o = b.options;
    o.beam_sections.begin()->second.width *= 1.01;  // not the beam's EA / EI
    EXPECT_THROW(io::write_calculix_input(os, b.model, o), ArgumentError);
    o.beam_sections.clear();
    EXPECT_THROW(io::write_calculix_input(os, b.model, o), ArgumentError);
  }
  {
    Model m = cantilever_plate(2);
    m.rods.push_back({ElementId{100}, NodeId{1}, NodeId{2}, 1e6, 1.0, 1.0});
    m.reindex();
    io::CalculixOptions o;
    o.rod_areas[100] = 1e-4;
    EXPECT_THROW(io::write_calculix_input(os, m, o), ArgumentError);  // GJ > 0: T3D2 has no torsion
    m.rods[0].torsional_stiffness = 0.0;
    io::write_calculix_input(os, m, o);
    EXPECT_NE(os.str().find("*ELEMENT, TYPE=T3D2"), std::string::npos);
  }
}

TEST(CalculixCrossCheck, ReadsTheEigenvalueTableAndNamesBadLines) {
  const fs::path dir = work_dir("reader");
  fs::create_directories(dir);
  const std::string head =
      "\n     E I G E N V A L U E   O U T P U T\n\n MODE NO    EIGENVALUE                       FREQUENCY   \n"
      "                                     REAL PART            IMAGINARY PART\n"
      "                           (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)\n\n";
  const fs::path good = dir / "good.dat", bad = dir / "bad.dat", none = dir / "none.dat";
  std::ofstream(good) << head << "      1   0.2005184E+03   0.1416045E+02   0.2253706E+01   0.0000000E+00\n"
                      << "      2   0.2363352E+05   0.1537320E+03   0.2446720E+02   0.0000000E+00\n\n"
                      << "     P A R T I C I P A T I O N   F A C T O R S\n\n      1   0.1E+01\n";
  std::ofstream(bad) << head << "      1   0.2005184E+03   0.1416045E+02   0.2253706E+01   0.0000000E+00\n"
                     << "      2   0.23633**E+05   0.1537320E+03\n"
                     << "      4   0.2363352E+05   0.1537320E+03   0.2446720E+02   0.0000000E+00\n";
  std::ofstream(none) << "nothing here\n";
  const io::CalculixFrequencies f = io::read_calculix_frequencies(good);
  ASSERT_EQ(f.mode.size(), 2u);  // the participation factors are not rows of the table
  EXPECT_DOUBLE_EQ(f.eigenvalue[1], 0.2363352E+05);
  EXPECT_DOUBLE_EQ(f.omega[0], 0.1416045E+02);
  EXPECT_DOUBLE_EQ(f.frequency_hz[1], 0.2446720E+02);
  try {
    (void)io::read_calculix_frequencies(bad);
    ADD_FAILURE() << "malformed table accepted";
  } catch (const InputErrors& e) {
    ASSERT_EQ(e.errors().size(), 2u) << e.what();
    EXPECT_EQ(e.errors()[0].where().line, 9);   // the unreadable row
    EXPECT_EQ(e.errors()[1].where().line, 10);  // mode 4 where 2 was expected
    EXPECT_NE(std::string(e.what()).find("bad.dat:9"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)io::read_calculix_frequencies(none), InputErrors);
  EXPECT_THROW((void)io::read_calculix_frequencies(dir / "absent.dat"), InputError);
}

TEST(CalculixCrossCheck, MissingExecutableIsAStatus) {
  io::CalculixOptions o;
  o.executable = "ccx-that-does-not-exist";
  const io::CalculixRun run = io::run_calculix(cantilever_plate(2), o, work_dir("missing"));
  EXPECT_EQ(run.status, io::CalculixRunStatus::kExecutableNotFound);
  EXPECT_NE(run.message.find("ccx-that-does-not-exist"), std::string::npos) << run.message;
}

// (a) Cantilever plate, t/a = 0.01: brace MITC4 vs CalculiX S4 (C3D8I) on two meshes; Leissa's
// lambda printed beside them.
TEST(CalculixCrossCheck, CantileverPlate) {
  const double d = kE * kPlateT * kPlateT * kPlateT / (12 * (1 - kNu * kNu));
  const double to_lambda = 2 * std::numbers::pi * kPlateA * kPlateA * std::sqrt(kRho * kPlateT / d);
  // Leissa, Vibration of Plates (NASA SP-160, 1969), Ch. 4, and J. Sound Vib. 31 (1973)
  // 257-293 (C-F-F-F square, 36-term Ritz, nu = 0.3); Barton (1951): 3.492 8.525 21.43 27.33 31.11
  const std::vector<double> leissa = {3.4917, 8.5246, 21.429, 27.331, 31.111};
  std::vector<double> worst, last_b, last_c;
  for (int n : kPlateMeshes) {
    const Model m = cantilever_plate(n);
    std::printf("cantilever plate %dx%d\n", n, n);
    std::vector<double> c;
    SKIP_WITHOUT_CCX(ccx_hz(m, {}, "plate_" + std::to_string(n), c));
    const std::vector<double> b = brace_hz(m);
    ASSERT_EQ(c.size(), static_cast<std::size_t>(kModes));
    worst.push_back(compare(m.name.c_str(), b, c));
    for (int k = 0; k < 5; ++k)
      std::printf("  lambda mode %d: brace %.10g  ccx %.10g  Leissa %.5g\n", k + 1, b[k] * to_lambda, c[k] * to_lambda,
                  leissa[k]);
    last_b = b;
    last_c = c;
  }
  for (int k = 0; k < kModes; ++k)
    brace::verification::record("calculix_cross_check",
                                "plate 32 x 32 mode " + std::to_string(k + 1) + " vs CalculiX S4",
                                "CalculiX ccx 2.20 run by the test (cross-code, tolerance from convergence)", last_c[k],
                                last_b[k], brace::verification::relative(kPlateTolerance), "Hz");
  for (int k = 0; k < 5; ++k)
    brace::verification::record(
        "calculix_cross_check", "plate 32 x 32 lambda" + std::to_string(k + 1) + " vs Leissa (Ritz upper bound)",
        "Leissa, NASA SP-160 (1969), Ch. 4", leissa[k], last_b[k] * to_lambda, brace::verification::reported());
  brace::verification::series(
      "calculix_cross_check", "plate, max |brace/ccx - 1|", "elements per side", "max |brace/ccx - 1| (10 modes)",
      std::vector<double>(kPlateMeshes.begin(), kPlateMeshes.end()), worst, std::nan(""), true, true);
  for (std::size_t i = 1; i < worst.size(); ++i)
    EXPECT_LT(worst[i], worst[i - 1]) << "the difference must shrink with the mesh";
  EXPECT_LT(worst.back(), kPlateTolerance) << "fine mesh (README.md)";
}

// (b) Wing box: skins and spar webs of shells, spar caps of beams (B31 in CalculiX).
TEST(CalculixCrossCheck, WingBox) {
  std::vector<double> worst, last_b, last_c;
  for (int r : kBoxMeshes) {
    const Box box = wing_box(16 * r, 4 * r, 2 * r);
    std::printf("%s\n", box.model.name.c_str());
    std::vector<double> c;
    SKIP_WITHOUT_CCX(ccx_hz(box.model, box.options, "box_" + std::to_string(r), c));
    const std::vector<double> b = brace_hz(box.model);
    ASSERT_EQ(c.size(), static_cast<std::size_t>(kModes));
    worst.push_back(compare(box.model.name.c_str(), b, c));
    last_b = b;
    last_c = c;
  }
  for (int k = 0; k < kModes; ++k)
    brace::verification::record("calculix_cross_check",
                                "wing box r = 3 mode " + std::to_string(k + 1) + " vs CalculiX S4 + B31",
                                "CalculiX ccx 2.20 run by the test (cross-code, tolerance from convergence)", last_c[k],
                                last_b[k], brace::verification::relative(kBoxTolerance), "Hz");
  brace::verification::series(
      "calculix_cross_check", "wing box, max |brace/ccx - 1|", "refinement r", "max |brace/ccx - 1| (10 modes)",
      std::vector<double>(kBoxMeshes.begin(), kBoxMeshes.end()), worst, std::nan(""), false, true);
  for (std::size_t i = 1; i < worst.size(); ++i)
    EXPECT_LT(worst[i], worst[i - 1]) << "the difference must shrink with the mesh";
  EXPECT_LT(worst.back(), kBoxTolerance) << "fine mesh (README.md)";
}

// (c) The cantilever plate of (a), 32 x 32, with a shell law whose G is independent of E and nu
// (E = 70 GPa, G = 10 GPa, nu = 0: the detailed strut-braced wing box's kind of MAT1), laid in
// the plane rotated by 30 deg about z. The law is not invariant under rotation in its plane, so
// CalculiX gets one *ORIENTATION per element (the element's material axes): the rotated plate
// must give the unrotated one's frequencies in both codes, to the 7 digits of the .dat file
// (two values each rounded to half a unit in the 7th digit: 1e-6), and brace and ccx must agree
// as on the plate of (a) at the same mesh (kPlateTolerance).
TEST(CalculixCrossCheck, PlateWithIndependentShearModulusInRotatedAxes) {
  constexpr int n = 32;
  constexpr double kRotationInvariance = 1e-6;
  const IsotropicMaterial law{kE, 10e9, 0.0, kRho};
  std::vector<double> hz[2][2];  // [rotated][code: 0 brace, 1 ccx]
  for (int rotated = 0; rotated < 2; ++rotated) {
    Model m = cantilever_plate(n);
    const double a = rotated ? 30.0 * std::numbers::pi / 180.0 : 0.0;
    const Eigen::Matrix3d r = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (Node& nd : m.nodes) nd.position = r * nd.position;
    for (ShellElement& e : m.shells) e.section = homogeneous_section(plane_stress(law), kPlateT);
    m.name = std::string("plate, G independent, ") + (rotated ? "rotated 30 deg" : "unrotated");
    std::printf("%s\n", m.name.c_str());
    SKIP_WITHOUT_CCX(ccx_hz(m, {}, std::string("plate_shear_") + (rotated ? "rotated" : "plain"), hz[rotated][1]));
    hz[rotated][0] = brace_hz(m);
    ASSERT_EQ(hz[rotated][1].size(), static_cast<std::size_t>(kModes));
    compare(m.name.c_str(), hz[rotated][0], hz[rotated][1]);
  }
  double worst = 0.0;
  for (int k = 0; k < kModes; ++k) {
    const double db = hz[1][0][k] / hz[0][0][k] - 1.0, dc = hz[1][1][k] / hz[0][1][k] - 1.0;
    std::printf("  mode %2d rotated / unrotated - 1: brace %+.3e  ccx %+.3e\n", k + 1, db, dc);
    EXPECT_LT(std::abs(db), kRotationInvariance) << "brace, mode " << k + 1;
    EXPECT_LT(std::abs(dc), kRotationInvariance) << "ccx, mode " << k + 1 << ": the *ORIENTATION cards";
    worst = std::max(worst, std::abs(hz[1][0][k] / hz[1][1][k] - 1.0));
  }
  for (int k = 0; k < kModes; ++k)
    brace::verification::record("calculix_cross_check",
                                "plate 32 x 32, G independent, rotated 30 deg, mode " + std::to_string(k + 1) +
                                    " vs CalculiX S4 (engineering constants, *ORIENTATION per element)",
                                "CalculiX ccx 2.20 run by the test (cross-code, tolerance of (a) at this mesh)",
                                hz[1][1][k], hz[1][0][k], brace::verification::relative(kPlateTolerance), "Hz");
  EXPECT_LT(worst, kPlateTolerance) << "as the plate of (a) at 32 x 32 (README.md)";
}

// (d) The wing box of (b) without its caps (skins and webs only), with a rigid tip rib: an
// RBE2 of all six DOFs from a free node at the section centre to every tip node (*RIGID BODY in
// CalculiX), and a point mass there of kTipMassRatio of the box's mass (a MASS element). Two
// meshes; the difference must shrink and end below the box tolerance of (b). brace's RBE2 also
// ties the rotations of the tip's shell nodes, *RIGID BODY only their translations (CalculiX
// has no rotational DOF at an expanded shell node): a difference local to the tip rib that
// refinement makes smaller, not a different rib.
TEST(CalculixCrossCheck, WingBoxWithRigidTipRibAndPointMass) {
  constexpr double kTipMassRatio = 0.5;
  const std::vector<int> meshes = {2, 3};
  std::vector<double> worst, last_b, last_c;
  for (int r : meshes) {
    const int ns = 16 * r, nc = 4 * r, nh = 2 * r, np = 2 * nc + 2 * nh;
    Box box = wing_box(ns, nc, nh, false);
    Model& m = box.model;
    double mass = 0.0;
    for (const ShellElement& e : m.shells) {
      std::array<Eigen::Vector3d, 4> q;
      for (int i = 0; i < 4; ++i) q[i] = m.nodes[static_cast<std::size_t>(m.node_index(e.nodes[i], "t"))].position;
      mass += e.section.mass_per_area * 0.5 * ((q[2] - q[0]).cross(q[3] - q[1])).norm();
    }
    const int centre = 1 + np * (ns + 1);
    m.nodes.push_back({NodeId{centre}, {0.5 * kBoxC, kBoxL, 0.0}});
    RigidLink link{NodeId{centre}, {}};
    for (int p = 0; p < np; ++p) link.dependent.push_back(NodeId{1 + p + np * ns});
    m.rigid_links.push_back(link);
    m.point_masses.push_back({NodeId{centre}, kTipMassRatio * mass});
    m.name += " + rigid tip rib + tip mass";
    m.reindex();
    std::printf("%s: box mass %.6g kg, tip mass %.6g kg\n", m.name.c_str(), mass, kTipMassRatio * mass);
    std::vector<double> c;
    SKIP_WITHOUT_CCX(ccx_hz(m, box.options, "box_rib_" + std::to_string(r), c));
    const std::vector<double> b = brace_hz(m);
    ASSERT_EQ(c.size(), static_cast<std::size_t>(kModes));
    worst.push_back(compare(m.name.c_str(), b, c));
    last_b = b;
    last_c = c;
  }
  for (int k = 0; k < kModes; ++k)
    brace::verification::record("calculix_cross_check",
                                "wing box r = 3 + rigid tip rib + tip mass, mode " + std::to_string(k + 1) +
                                    " vs CalculiX S4 + *RIGID BODY + MASS",
                                "CalculiX ccx 2.20 run by the test (cross-code, tolerance of (b))", last_c[k],
                                last_b[k], brace::verification::relative(kBoxTolerance), "Hz");
  for (std::size_t i = 1; i < worst.size(); ++i)
    EXPECT_LT(worst[i], worst[i - 1]) << "the difference must shrink with the mesh";
  EXPECT_LT(worst.back(), kBoxTolerance) << "fine mesh, as (b) (README.md)";
}

// (e) The strut-braced wing's detailed box (sbw::build_detailed_box, seed reference
// configuration, docs/sbw-reference.md Sec. 6; README.md section (e)). What ccx cannot carry
// is converted; brace solves the converted ("compared") model, and the cost of the conversion
// is printed (brace, as built -> compared):
//  - rods (caps, stringers) -> solid square B31 beams of the same area, E and mass (T3D2 on
//    shells is singular in ccx 2.20);
//  - strut and offset beams -> solid rectangles with their EA, EI_yy, EI_zz and mass per length
//    (GJ becomes the rectangle's; the centre of gravity goes on the axis);
//  - the junction's six-DOF RBE2 to the beam node from which the offset beam hangs (a beam
//    node in a ccx rigid body is hinged) -> stiff square spokes from that node to the junction
//    station's perimeter, plus an in-plane rib like the others carrying the junction's CONM2
//    at its centre of gravity;
// and, in ccx only, exactly: the in-plane ribs (RBE2 DOFs 1, 3 to a master whose DOFs 2, 4, 6
// are supported, CONM2 of mass m and inertia I about the span axis) as *EQUATIONs of the rib's
// in-plane rigid motion through two of its perimeter nodes, the CONM2 as two masses m/2 at the
// master +- sqrt(I / m) along the chord moving with the rib (not spanwise). The shells keep the
// box's law (E, G, nu = 0: engineering constants). The box alone (strut, offset beam and
// spokes removed) is asserted; the model with the strut is reported (README.md: ccx's knots
// stiffen the 0.84 m offset beam).
namespace {

struct SbwCompared {
  Model original;     // as built
  Model compared;     // what both codes solve (brace as is; ccx through `ccx_model` + `extra`)
  Model ccx_model;    // `compared` without the in-plane ribs, their masters and masses
  std::string extra;  // ccx cards for those: *NODE, MASS elements, *EQUATION
  io::CalculixOptions options;
  double rod_beam_change = 0.0;  // max relative change of brace's 10 frequencies, rods -> square beams
};

// Coefficients of sum_k e[k] u_node[k] added to an equation's term list.
using Terms = std::vector<std::tuple<int, int, double>>;  // node, dof 1..3, coefficient
void add(Terms& t, int node, const Eigen::Vector3d& e, double f) {
  for (int k = 0; k < 3; ++k)
    if (e[k] * f != 0.0) t.emplace_back(node, k + 1, e[k] * f);
}
// One *EQUATION: the dependent term first (the largest |coefficient| on `dep_node`, not in
// `taken`), terms on the same DOF merged, negligible ones dropped.
std::string equation(Terms t, int dep_node, std::set<std::pair<int, int>>& taken) {
  std::map<std::pair<int, int>, double> sum;
  for (auto [n, d, c] : t) sum[{n, d}] += c;
  double big = 0.0;
  for (auto& [k, c] : sum) big = std::max(big, std::abs(c));
  std::pair<int, int> dep{0, 0};
  double best = 0.0;
  for (auto& [k, c] : sum)
    if (k.first == dep_node && !taken.contains(k) && std::abs(c) > best) best = std::abs(c), dep = k;
  EXPECT_GT(best, 1e-3 * big) << "no dependent DOF on node " << dep_node;
  taken.insert(dep);
  std::vector<std::pair<std::pair<int, int>, double>> terms{{dep, sum[dep]}};
  for (auto& [k, c] : sum)
    if (k != dep && std::abs(c) > 1e-13 * big) terms.emplace_back(k, c);
  std::ostringstream os;
  os.precision(17);
  os << "*EQUATION\n" << terms.size() << "\n";
  for (std::size_t i = 0; i < terms.size(); ++i)
    os << terms[i].first.first << ", " << terms[i].first.second << ", " << terms[i].second
       << ((i + 1) % 4 == 0 || i + 1 == terms.size() ? "\n" : ", ");
  return os.str();
}

SbwCompared sbw_compared(int r, bool with_strut) {
  const sbw::SbwConfiguration cfg = sbw::SbwConfiguration::seed_reference();
  const sbw::SbwModel beam = sbw::build_sbw_model(cfg);
  sbw::DetailedBoxOptions o;
  o.chordwise_skin_panels = 2 * r;
  o.web_panels = r;
  o.spanwise_bays_inboard = 24 * r;
  o.spanwise_bays_outboard = 12 * r;
  const sbw::DetailedBoxModel box = build_detailed_box(cfg, beam, o);
  SbwCompared out;
  out.original = box.model;
  Model m = box.model;
  const Eigen::Vector3d e_c = box.section_frame.col(0), e_s = box.section_frame.col(1), e_u = box.section_frame.col(2);
  const double e_mod = cfg.wing_material.youngs_modulus, rho = cfg.wing_material.density;
  const IsotropicMaterial beam_law{e_mod, 0.0, 0.3, rho};
  // 1. rods -> solid square beams of the same area (E, rho of the rod)
  for (const RodElement& rod : m.rods) {
    io::CalculixBeamSection s{beam_law, std::sqrt(rod.axial_stiffness / e_mod), std::sqrt(rod.axial_stiffness / e_mod)};
    s.material.density = rod.mass_per_length / (s.width * s.height);
    BeamElement be;
    be.id = rod.id;
    be.node_a = rod.node_a;
    be.node_b = rod.node_b;
    be.orientation = e_u;
    be.properties = io::rectangle_beam_properties(s);
    m.beams.push_back(be);
    out.options.beam_sections[be.id.value] = s;
  }
  m.rods.clear();
  // 2. strut and offset beams -> solid rectangles with their EA, EI_yy, EI_zz and mass
  for (BeamElement& be : m.beams) {
    if (out.options.beam_sections.contains(be.id.value)) continue;
    const BeamProperties& p = be.properties;
    const double ea = p.EA(0.5), eiy = p.EI_yy(0.5), eiz = p.EI_zz(0.5), mass = p.mass(0.5);
    EXPECT_TRUE(p.EA.coefficients().size() <= 1 && p.uniform_bending() && p.mass.coefficients().size() <= 1)
        << "beam " << be.id.value << " is not uniform";
    EXPECT_TRUE(be.offset_a.isZero() && be.offset_b.isZero()) << "beam " << be.id.value << " has end offsets";
    const double h = std::sqrt(12.0 * eiy / ea), b = std::sqrt(12.0 * eiz / ea);
    if (with_strut && (be.id == box.offset_elements.front() || be.id == box.strut_elements.front()))
      std::printf("  beam %d (%s): centre of gravity (%.4g, %.4g) m put on the axis (SECTION=RECT)\n", be.id.value,
                  be.id == box.offset_elements.front() ? "offset" : "strut, as all of its elements", p.cg_y(0.5),
                  p.cg_z(0.5));
    io::CalculixBeamSection s{beam_law, b, h};
    s.material.youngs_modulus = ea / (b * h);
    s.material.density = mass / (b * h);
    if (with_strut && (be.id == box.offset_elements.front() || be.id == box.strut_elements.front()))
      std::printf("  beam %d: %.4g x %.4g m rectangle, GJ' / GJ = %.4g\n", be.id.value, b, h,
                  io::rectangle_beam_properties(s).GJ(0.5) / p.GJ(0.5));
    be.properties = io::rectangle_beam_properties(s);
    out.options.beam_sections[be.id.value] = s;
  }
  // 3. the junction's six-DOF RBE2 (to the beam node of the offset beam) -> stiff spokes to the
  //    perimeter + an in-plane rib like the others, carrying the junction's CONM2 at its centre
  const sbw::DetailedStation& sj = box.stations[static_cast<std::size_t>(box.junction_station)];
  std::erase_if(m.rigid_links, [&](const RigidLink& l) { return l.independent == box.junction_wing; });
  EXPECT_EQ(m.rigid_links.size(), box.stations.size() - 2) << "an arm link: not converted";
  int eid = 900000;
  io::CalculixBeamSection spoke{beam_law, 0.1, 0.1};
  spoke.material.youngs_modulus = 10.0 * e_mod;
  spoke.material.density = 0.0;
  for (const NodeId& id : sj.nodes) {
    BeamElement be;
    be.id = {++eid};
    be.node_a = box.junction_wing;
    be.node_b = id;
    be.orientation = e_s;
    be.properties = io::rectangle_beam_properties(spoke);
    m.beams.push_back(be);
    out.options.beam_sections[be.id.value] = spoke;
  }
  const NodeId jm{899999};
  m.nodes.push_back({jm, sj.axis_point + (0.5 - box.elastic_axis_fraction) * sj.normal_chord * e_c, box.section_frame});
  m.rigid_links.push_back({jm, sj.nodes, parse_dofs("13")});
  m.supports.push_back({jm, parse_dofs("246")});
  for (PointMass& pm : m.point_masses)
    if (pm.node == box.junction_wing) pm.node = jm, pm.offset.setZero();
  m.name = "SBW detailed box r = " + std::to_string(r) + " (compared)";
  if (!with_strut) {  // the box alone: strut, offset beam and spokes removed
    std::erase_if(m.beams, [&](const BeamElement& be) { return !m.beams.empty() && be.id.value >= 900000; });
    std::erase_if(m.beams, [&](const BeamElement& be) {
      return std::find(box.strut_elements.begin(), box.strut_elements.end(), be.id) != box.strut_elements.end() ||
             std::find(box.offset_elements.begin(), box.offset_elements.end(), be.id) != box.offset_elements.end();
    });
    std::set<int> used;
    for (const auto& be : m.beams) used.insert(be.node_a.value), used.insert(be.node_b.value);
    for (const auto& sh : m.shells)
      for (const auto& n : sh.nodes) used.insert(n.value);
    for (const auto& l : m.rigid_links) used.insert(l.independent.value);
    std::erase_if(m.supports, [&](const Support& sp) { return !used.contains(sp.node.value); });
    std::erase_if(m.point_masses, [&](const PointMass& pm) { return !used.contains(pm.node.value); });
    std::erase_if(m.nodes, [&](const Node& n) { return !used.contains(n.id.value); });
    m.name = "SBW detailed box r = " + std::to_string(r) + ", box alone";
  }
  m.reindex();
  out.compared = m;

  // 4. ccx: the in-plane ribs as equations (exact): with A, B two perimeter nodes of a station,
  //    the rib's in-plane motion is u_A + omega e_s x (p - p_A), omega from (u_B - u_A) and |AB|
  //    fixed; its CONM2 (mass m, inertia I about e_s at the rib master) as two masses m/2 at
  //    the master +- sqrt(I/m) e_c, moving with the rib and not spanwise (the master's T2 is
  //    supported).
  Model c = m;
  std::set<int> masters;
  for (const RigidLink& l : c.rigid_links) masters.insert(l.independent.value);
  std::ostringstream nodes, elems, eqs;
  std::set<std::pair<int, int>> taken;
  int dummy = 800000;
  for (const RigidLink& l : m.rigid_links) {
    EXPECT_EQ(to_string(l.dofs), "13");
    const auto pos = [&](NodeId id) { return m.nodes[static_cast<std::size_t>(m.node_index(id, "t"))].position; };
    const int a = l.dependent.front().value;
    int b = a;
    double far = 0.0;
    for (const NodeId& id : l.dependent)
      if ((pos(id) - pos(NodeId{a})).norm() > far) far = (pos(id) - pos(NodeId{a})).norm(), b = id.value;
    const Eigen::Vector3d pa = pos(NodeId{a}), dr = pos(NodeId{b}) - pa;
    const double drc = dr.dot(e_c), dru = dr.dot(e_u), l2 = drc * drc + dru * dru;
    const Eigen::Vector3d w = dru * e_c - drc * e_u;  // omega = w . (u_B - u_A) / l2
    const auto rigid = [&](int node, const Eigen::Vector3d& p) {
      const double rc = (p - pa).dot(e_c), ru = (p - pa).dot(e_u);
      Terms t1, t2;
      add(t1, node, e_c, 1.0), add(t1, a, e_c, -1.0), add(t1, b, w, -ru / l2), add(t1, a, w, ru / l2);
      add(t2, node, e_u, 1.0), add(t2, a, e_u, -1.0), add(t2, b, w, rc / l2), add(t2, a, w, -rc / l2);
      eqs << equation(t1, node, taken) << equation(t2, node, taken);
    };
    Terms tr;
    add(tr, b, drc * e_c + dru * e_u, 1.0), add(tr, a, drc * e_c + dru * e_u, -1.0);
    eqs << equation(tr, b, taken);
    for (const NodeId& id : l.dependent)
      if (id.value != a && id.value != b) rigid(id.value, pos(id));
    for (const PointMass& pm : m.point_masses) {
      if (pm.node != l.independent) continue;
      const double arm = std::sqrt(e_s.dot(pm.inertia * e_s) / pm.mass);
      EXPECT_LT((pm.inertia - e_s.dot(pm.inertia * e_s) * e_s * e_s.transpose()).norm(), 1e-9 * pm.inertia.norm());
      for (double sgn : {-1.0, 1.0}) {
        const Eigen::Vector3d p = pos(pm.node) + sgn * arm * e_c;
        ++dummy;
        nodes << dummy << ", " << p[0] << ", " << p[1] << ", " << p[2] << "\n";
        elems << "*ELEMENT, TYPE=MASS, ELSET=RIBM" << dummy << "\n"
              << dummy << ", " << dummy << "\n*MASS, ELSET=RIBM" << dummy << "\n"
              << 0.5 * pm.mass << "\n";
        rigid(dummy, p);
        Terms ts;
        add(ts, dummy, e_s, 1.0);
        eqs << equation(ts, dummy, taken);
      }
    }
  }
  std::erase_if(c.point_masses, [&](const PointMass& pm) { return masters.contains(pm.node.value); });
  std::erase_if(c.supports, [&](const Support& s) { return masters.contains(s.node.value); });
  std::erase_if(c.nodes, [&](const Node& n) { return masters.contains(n.id.value); });
  c.rigid_links.clear();
  c.reindex();
  out.ccx_model = c;
  std::ostringstream x;
  x.precision(17);
  x << "*NODE, NSET=RIBMASS\n" << nodes.str() << elems.str() << eqs.str();
  out.extra = x.str();
  return out;
}

// Runs ccx on the deck of `s` (the writer's, with the equation cards inserted before the step);
// false when ccx is not on PATH.
bool ccx_sbw(const SbwCompared& s, const std::string& name, std::vector<double>& hz) {
  if (std::system("command -v ccx > /dev/null 2>&1") != 0) return false;
  io::CalculixOptions o = s.options;
  o.n_modes = kModes;
  std::ostringstream deck;
  io::write_calculix_input(deck, s.ccx_model, o);
  std::string text = deck.str();
  const auto step = text.find("*STEP\n");
  EXPECT_NE(step, std::string::npos);
  text.insert(step, s.extra);
  const fs::path dir = work_dir(name);
  fs::create_directories(dir);
  std::ofstream(dir / "sbw.inp") << text;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cmd =
      "cd '" + dir.string() + "' && OMP_NUM_THREADS=2 CCX_NPROC_EQUATION_SOLVER=2 ccx -i sbw > sbw.log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << (dir / "sbw.log");
  hz = io::read_calculix_frequencies(dir / "sbw.dat").frequency_hz;
  std::printf("  ccx: %.3f s wall (%s)\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              (dir / "sbw.inp").string().c_str());
  EXPECT_EQ(hz.size(), static_cast<std::size_t>(kModes));
  return true;
}

}  // namespace

// The detailed box of the strut-braced wing (README.md, section (e)). Asserted: the box alone
// (shells with the box's E, G, nu = 0; caps and stringers; the in-plane ribs and their masses,
// exact in ccx as equations) agrees better on the finer mesh and within the wing box tolerance
// of (b). With the strut system the comparison is printed and recorded, not asserted: ccx's
// strut is a chain of single C3D8I bricks through a 1.1 x 0.24 m rectangle (README.md).
TEST(CalculixCrossCheck, StrutBracedWingDetailedBox) {
  std::vector<double> worst_box, worst_full, last_b, last_c, full_b, full_c;
  const std::vector<int> meshes = {1, 2};
  for (int r : meshes) {
    for (bool with_strut : {false, true}) {
      const SbwCompared s = sbw_compared(r, with_strut);
      std::printf("%s: %zu nodes, %zu shells, %zu beams, %zu rigid links (%zu in ccx), %zu point masses\n",
                  s.compared.name.c_str(), s.compared.nodes.size(), s.compared.shells.size(), s.compared.beams.size(),
                  s.compared.rigid_links.size(), s.ccx_model.rigid_links.size(), s.compared.point_masses.size());
      std::vector<double> c;
      if (!ccx_sbw(s, "sbw_box_" + std::to_string(r) + (with_strut ? "_strut" : "_alone"), c))
        GTEST_SKIP()
            << "CalculiX 'ccx' not found on PATH (install the Debian package calculix-ccx): cross-check not run";
      const std::vector<double> b = brace_hz(s.compared);
      if (with_strut) {
        const std::vector<double> b0 = brace_hz(s.original);
        std::printf("  brace, the box as built (rods, RBE2 junction, strut beams) -> compared model:\n");
        for (int k = 0; k < kModes; ++k)
          std::printf("  mode %2d  %-16.10g -> %-16.10g (%+.3e)\n", k + 1, b0[k], b[k], b[k] / b0[k] - 1.0);
        worst_full.push_back(compare(s.compared.name.c_str(), b, c));
        full_b = b, full_c = c;
      } else {
        worst_box.push_back(compare(s.compared.name.c_str(), b, c));
        last_b = b, last_c = c;
      }
    }
  }
  for (int k = 0; k < kModes; ++k) {
    brace::verification::record("calculix_cross_check",
                                "SBW detailed box alone r = 2, mode " + std::to_string(k + 1) + " vs CalculiX",
                                "CalculiX ccx 2.20 run by the test (cross-code, tolerance of (b))", last_c[k],
                                last_b[k], brace::verification::relative(kBoxTolerance), "Hz");
    brace::verification::record("calculix_cross_check",
                                "SBW detailed box with the strut r = 2, mode " + std::to_string(k + 1) + " vs CalculiX",
                                "CalculiX ccx 2.20 run by the test (reported: ccx's knots stiffen the offset beam, README.md)",
                                full_c[k], full_b[k], brace::verification::reported(), "Hz");
  }
  brace::verification::series("calculix_cross_check", "SBW detailed box alone, max |brace/ccx - 1|", "refinement r",
                              "max |brace/ccx - 1| (10 modes)", std::vector<double>(meshes.begin(), meshes.end()),
                              worst_box, std::nan(""), false, true);
  for (std::size_t i = 1; i < worst_box.size(); ++i)
    EXPECT_LT(worst_box[i], worst_box[i - 1]) << "the difference must shrink with the mesh";
  EXPECT_LT(worst_box.back(), kBoxTolerance) << "the box alone, as (b) (README.md)";
  std::printf("with the strut system: max |brace/ccx - 1| = %.4e (r = 1), %.4e (r = 2), reported\n", worst_full[0],
              worst_full.back());
}
