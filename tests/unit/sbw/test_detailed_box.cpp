// The detailed shell + rod wing box of the strut-braced wing (seed Sec. 2.3, ehexa.f; Table 2.2,
// Table 5.3, Table 5.4) beside the beam model built from the same hexagonal sections.
// The seed's numbers (630 nodes, 862 QUAD4, 3 TRIA3, 1,112 RODs; Table 5.3 frequencies; Table
// 5.4 flutter speeds) come from its own unpublished sizing and mesh: they are printed for
// orientation, never asserted. What is asserted is physics: the two idealisations of the same
// sections must carry the same mass and nearly the same bending stiffness.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/core/error.hpp"
#include "brace/sbw/detailed_box.hpp"
#include "brace/structure/assembly.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "support/sbw_models.hpp"
#ifdef BRACE_SBW_TEST_WITH_IO
#include <sstream>

#include "brace/io/nastran/export.hpp"
#include "brace/io/nastran/translate.hpp"
#include "brace/io/nastran/writer.hpp"
#endif

using brace::sbw::build_detailed_box;
using brace::sbw::build_sbw_model;
using brace::sbw::DetailedBoxModel;
using brace::sbw::DetailedBoxOptions;
using brace::sbw::SbwConfiguration;
using brace::sbw::SbwModel;
namespace structure = brace::structure;

namespace {

using brace::test::mac;
const SbwConfiguration& reference() { return brace::test::sbw_reference(); }
const SbwModel& beam_model() { return brace::test::sbw_beam_model(); }
const DetailedBoxModel& box_model() { return brace::test::sbw_box_model(); }

struct Modes {
  structure::AssembledModel assembled;
  structure::ModesResult result;
};
const Modes& beam_modes() {
  static const Modes m = [] {
    structure::AssembledModel a(beam_model().model);
    structure::ModesResult r = structure::solve_modes(a, {});
    return Modes{std::move(a), std::move(r)};
  }();
  return m;
}
const Modes& box_modes() {
  static const Modes m = [] {
    structure::AssembledModel a(box_model().model);
    structure::ModesOptions o;
    o.n_modes = 10;
    structure::ModesResult r = structure::solve_modes(a, o);
    return Modes{std::move(a), std::move(r)};
  }();
  return m;
}

/// Axis motion vectors for the MAC: at each box station but the clamp, the translation of
/// the elastic-axis point (3) and the twist times half the normal chord (the motion of the
/// section's edges relative to the axis), both in metres. The beam model's nodes sit at the
/// same stations (24 + 12 equal elements = 24 + 12 equal bays), checked here.
Eigen::MatrixXd beam_axis_vectors() {
  const SbwModel& b = beam_model();
  const DetailedBoxModel& x = box_model();
  for (std::size_t k = 1; k < x.stations.size(); ++k) {
    const int idx = b.model.node_index(b.wing_nodes[k], "test");
    EXPECT_LT((b.model.nodes[static_cast<std::size_t>(idx)].position - x.stations[k].axis_point).norm(), 1e-9);
  }
  return brace::test::beam_axis_vectors(b, x, beam_modes().result);
}

Eigen::MatrixXd box_axis_vectors() { return brace::test::box_axis_vectors(box_model(), box_modes().result); }

/// Flap (vertical) share of a mode's axis motion: sum w^2 / sum |u|^2 over the stations.
double vertical_share(const Eigen::MatrixXd& v, int j) {
  double w = 0.0, all = 0.0;
  for (Eigen::Index r = 0; r < v.rows(); r += 4) {
    w += v(r + 2, j) * v(r + 2, j);
    all += v.block(r, j, 3, 1).squaredNorm() + v(r + 3, j) * v(r + 3, j);
  }
  return w / all;
}

}  // namespace

TEST(SbwDetailedBox, Topology) {
  const DetailedBoxModel& x = box_model();
  const DetailedBoxOptions o;
  const int n_station = o.spanwise_bays_inboard + o.spanwise_bays_outboard + 1;
  const int per_station = 4 * o.chordwise_skin_panels + 2 * o.web_panels;
  const int n_box_nodes = n_station * per_station;
  std::printf("detailed box (brace default) vs the seed's ehexa.f model (Sec. 2.3):\n");
  std::printf("  nodes %zu (box %d, rib masters %d, strut/offset/junction %zu) | seed 630\n", x.model.nodes.size(),
              n_box_nodes, n_station - 2, x.model.nodes.size() - n_box_nodes - (n_station - 2));
  std::printf("  QUAD4 %d | seed 862;  TRIA3 %d | seed 3;  ROD %d | seed 1112;  beams %zu (strut %zu + offset %zu)\n",
              x.n_quad, x.n_tria, x.n_rod, x.model.beams.size(), x.strut_elements.size(), x.offset_elements.size());
  std::printf("%s\n", x.report().c_str());
  EXPECT_EQ(x.n_quad, (n_station - 1) * per_station);
  EXPECT_EQ(x.n_rod, (n_station - 1) * 8);
  EXPECT_EQ(static_cast<int>(x.model.shells.size()), x.n_quad);
  EXPECT_EQ(static_cast<int>(x.stations.size()), n_station);
  for (const auto& st : x.stations) EXPECT_EQ(static_cast<int>(st.nodes.size()), per_station);
  // Every rib but the clamp and the junction is an in-plane link, the junction a full one.
  EXPECT_EQ(static_cast<int>(x.model.rigid_links.size()),
            n_station - 2 + 1 + static_cast<int>(beam_model().model.rigid_links.size()));
  EXPECT_NO_THROW(x.model.validate());
}

TEST(SbwDetailedBox, OptionsAndConfigurationErrors) {
  DetailedBoxOptions o;
  o.chordwise_skin_panels = 3;
  EXPECT_THROW(build_detailed_box(reference(), beam_model(), o), brace::ArgumentError);
  o = {};
  o.web_panels = 0;
  EXPECT_THROW(build_detailed_box(reference(), beam_model(), o), brace::ArgumentError);
  SbwConfiguration fuel = reference();
  fuel.fuel_mass = 1000.0;
  EXPECT_THROW(build_detailed_box(fuel, beam_model()), brace::ArgumentError);
  // The cantilever (a beam model without the strut) builds: no strut, the junction rib stays.
  brace::sbw::GeneratorOptions g;
  g.include_strut = false;
  const DetailedBoxModel cant = build_detailed_box(reference(), build_sbw_model(reference(), g));
  EXPECT_TRUE(cant.strut_nodes.empty());
  EXPECT_TRUE(cant.model.beams.empty());
  EXPECT_TRUE(cant.beam_splines.empty());
}

// Mass: the shells and rods carry the 14 component areas of the same EHM 3 sections the beam
// model integrates (SbwModel::wing_structural_mass: the trapezoidal rule over its 21 section
// stations). Both are quadratures of the same smooth mass per length m(s); the box takes bay
// means over 36 bays (mean of the end areas times the developed panel area). For m ~ c(s)^2
// (areas ~ t L, both ~ c) with taper 0.21 the trapezoid over 20 intervals is off the exact
// integral by (dS/L)^2 / 12 * L^2 m'' / mean(m) ~ 0.06 %, the 36 bays by less; the skin
// table t_d (linear between its 21 sizing stations) puts kinks where the box's bays do not
// follow them. Tolerance 0.5 %: ten times the quadrature estimate. Ribs add no mass (rigid
// links). The non-structural mass: the same rho_A c_n per length, lumped by the trapezoid.
TEST(SbwDetailedBox, MassAgreesWithTheBeamModel) {
  const DetailedBoxModel& x = box_model();
  const SbwModel& b = beam_model();
  const double beam_box = b.wing_structural_mass;
  std::printf(
      "box mass: detailed %.10g kg (skins %.10g, webs %.10g, caps %.10g, stringers %.10g) vs beam %.10g kg: "
      "%+.4f %%\n",
      x.box_mass(), x.skin_mass, x.web_mass, x.cap_mass, x.stringer_mass, beam_box,
      100.0 * (x.box_mass() / beam_box - 1.0));
  const double beam_ns = b.wing_mass - b.wing_structural_mass;
  std::printf("non-structural: detailed %.10g kg (clamp station %.6g kg on clamped DOFs) vs beam %.10g kg\n",
              x.nonstructural_mass, x.stations.front().nonstructural_mass, beam_ns);
  EXPECT_NEAR(x.box_mass() / beam_box, 1.0, 5e-3);
  EXPECT_NEAR(x.nonstructural_mass / beam_ns, 1.0, 5e-3);
  // The assembled mass matrix carries the same total: rigid translation along x.
  const auto& a = box_modes().assembled;
  Eigen::VectorXd ux = Eigen::VectorXd::Zero(a.n_full());
  for (std::size_t i = 0; i < x.model.nodes.size(); ++i)
    ux.segment(6 * static_cast<Eigen::Index>(i), 3) = x.model.nodes[i].frame.transpose() * Eigen::Vector3d::UnitZ();
  const double m_assembled = ux.dot(a.mass() * ux);
  // z translation: all masses incl. the lumped non-structural ones (which have z inertia) but
  // the clamp station's share, which is not placed (its DOFs are clamped).
  const double expected = x.box_mass() + x.nonstructural_mass - x.stations.front().nonstructural_mass + x.strut_mass;
  std::printf("assembled vertical mass %.10g kg (box + non-structural off the clamp + strut/offset = %.10g)\n",
              m_assembled, expected);
  EXPECT_NEAR(m_assembled / expected, 1.0, 1e-9);
}

// Table 5.3 side by side: frequencies and the MAC of the axis motion.
TEST(SbwDetailedBox, ModesBesideTheBeamModel) {
  const auto& rb = beam_modes().result;
  const auto& rx = box_modes().result;
  ASSERT_EQ(rb.status, brace::Status::kSuccess) << rb.message;
  ASSERT_EQ(rx.status, brace::Status::kSuccess) << rx.message;
  const Eigen::MatrixXd vb = beam_axis_vectors(), vx = box_axis_vectors();
  Eigen::MatrixXd m(vb.cols(), vx.cols());
  for (int i = 0; i < vb.cols(); ++i)
    for (int j = 0; j < vx.cols(); ++j) m(i, j) = mac(vb.col(i), vx.col(j));
  const double seed_beam[7] = {2.233, 3.073, 3.720, 4.784, 6.656, 8.538, 9.170};
  const double seed_detailed[10] = {2.33, 2.97, 3.74, 4.37, 6.76, 7.71, 9.09, 10.79, 12.24, 15.30};
  std::printf(
      " i  beam [Hz]     detailed [Hz]  diff %%   MAC(i,i)  best j  MAC   w-share b/d | seed beam / detailed\n");
  for (int i = 0; i < 10; ++i) {
    Eigen::Index best = 0;
    m.row(i).maxCoeff(&best);
    std::printf("%2d  %.10g  %.10g  %+7.3f  %.4f    %2d    %.4f  %.2f/%.2f | %5.3f / %5.2f\n", i + 1,
                rb.frequency_hz[i], rx.frequency_hz[i], 100.0 * (rx.frequency_hz[i] / rb.frequency_hz[i] - 1.0),
                m(i, i), static_cast<int>(best) + 1, m(i, best), vertical_share(vb, i), vertical_share(vx, i),
                i < 7 ? seed_beam[i] : 0.0, seed_detailed[i]);
  }
  std::printf("MAC matrix (rows beam, columns detailed):\n");
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) std::printf(" %.2f", m(i, j));
    std::printf("\n");
  }
  // First mode: the same first bending mode in both (a flap mode).
  EXPECT_GT(vertical_share(vb, 0), 0.5);
  EXPECT_GT(m(0, 0), 0.9);
  // Within 15 %: the box's bending stiffness is the hexagon's (same EI to the shells' plate
  // terms), but the shell model adds shear deformation of the webs and skins, shear lag and
  // the junction's local flexibility, which the beam lacks (Euler-Bernoulli, plane
  // sections); those soften; the seed's two models differ by 4 % (Table 5.3, mode 1).
  EXPECT_NEAR(rx.frequency_hz[0] / rb.frequency_hz[0], 1.0, 0.15);
}

// Round trip through NASTRAN bulk data: to_deck -> write_deck (large field, 17 digits) ->
// read_deck_string -> translate_structure gives the same model: the same 10 frequencies to
// 1e-8 (the writer keeps 11 to 15 digits per field). Two things the deck cannot carry are
// removed from the compared model first, both in the beam model's strut and offset beams
// (export.hpp): their rotary inertia (CBAR/CBEAM coupled mass has none) and the exact
// formulation (the deck reads back as NASTRAN's cubic element; for these uniform beams the
// stiffness is the same); their effect is printed. Needs brace::io linked (compile
// definition BRACE_SBW_TEST_WITH_IO).
TEST(SbwDetailedBox, NastranRoundTrip) {
#ifndef BRACE_SBW_TEST_WITH_IO
  GTEST_SKIP() << "built without brace::io (define BRACE_SBW_TEST_WITH_IO and link brace::io)";
#else
  namespace nastran = brace::io::nastran;
  const DetailedBoxModel& x = box_model();
  structure::Model model = x.model;
  for (auto& bm : model.beams) {
    bm.formulation = structure::BeamFormulation::kHermite;
    bm.properties.rotary_yy = brace::Polynomial{0.0};
    bm.properties.rotary_zz = brace::Polynomial{0.0};
  }
  const nastran::Deck deck = nastran::to_deck(model, {.sol = 103, .n_modes = 10});
  std::ostringstream os;
  nastran::write_deck(os, deck, {.format = nastran::WriteOptions::Format::kLarge, .significant_digits = 17});
  const std::string text = os.str();
  const nastran::Deck read = nastran::read_deck_string(text, {}, "detailed_box.bdf");
  read.validate();
  std::vector<nastran::Note> notes;
  const auto subcases = nastran::subcase_requests(read);
  ASSERT_FALSE(subcases.empty());
  const nastran::TranslatedStructure back =
      nastran::translate_structure(read, nastran::StructureSelection{subcases.front().spc_set}, notes);
  int n_quad = 0, n_tria = 0;
  for (const auto& sh : back.model.shells) (sh.n_nodes() == 4 ? n_quad : n_tria) += 1;
  std::printf(
      "deck: %zu characters, %zu notes; read back %zu GRID, %d CQUAD4, %d CTRIA3, %zu CROD, %zu beams, %zu "
      "RBE2, %zu CONM2\n",
      text.size(), deck.notes.size(), back.model.nodes.size(), n_quad, n_tria, back.model.rods.size(),
      back.model.beams.size(), back.model.rigid_links.size(), back.model.point_masses.size());
  for (const auto& n : deck.notes) std::printf("  note: %s\n", n.text.c_str());
  EXPECT_EQ(back.model.nodes.size(), x.model.nodes.size());
  EXPECT_EQ(n_quad, x.n_quad);
  EXPECT_EQ(n_tria, x.n_tria);
  EXPECT_EQ(static_cast<int>(back.model.rods.size()), x.n_rod);
  structure::ModesOptions o;
  o.n_modes = 10;
  const structure::ModesResult r = structure::solve_modes(structure::AssembledModel(back.model), o);
  const structure::ModesResult r1 = structure::solve_modes(structure::AssembledModel(model), o);
  ASSERT_EQ(r.status, brace::Status::kSuccess) << r.message;
  const auto& r0 = box_modes().result;
  for (int i = 0; i < 10; ++i) {
    std::printf(
        "  mode %2d: deck %.12g Hz, model %.12g Hz (rel %+.2e); with the strut's rotary inertia and exact "
        "beams %.12g Hz\n",
        i + 1, r.frequency_hz[i], r1.frequency_hz[i], r.frequency_hz[i] / r1.frequency_hz[i] - 1.0, r0.frequency_hz[i]);
    EXPECT_NEAR(r.frequency_hz[i] / r1.frequency_hz[i], 1.0, 1e-8);
  }
#endif
}

// Table 5.4 without the compressive force: PK flutter of both models on the same DLM mesh
// (the beam model's: wing 8 x 26 boxes, strut 4 x 12, symmetric half), the same Q(k) table
// inputs (16 k, b = half the wing mesh's mean aerodynamic chord), sea level, g = 0, 10 modes,
// at one Mach for both: 0.94, the Mach the reference analysis matched to the beam model's
// flutter speed (docs/sbw-reference.md Sec. 5). Splines: the beam model's beam splines; the
// box's surface spline over its upper-skin nodes (wing) and the strut's beam spline.
// The seed's Table 5.4: beam model (K-method, with the compressive force) 834.6 ft/s, detailed
// models without it 873.2 ft/s (ZONA6, g-method) and 902.0 ft/s (NASTRAN PK): printed only.
TEST(SbwDetailedBox, FlutterOfBothWithoutPreload) {
  const SbwModel& b = beam_model();
  const DetailedBoxModel& x = box_model();
  const double mach = 0.94;
  const double rho = brace::aeroelastic::standard_atmosphere(brace::aeroelastic::GeometricAltitude{0.0}).density;
  const double semichord = 0.5 * brace::geometry::planform_reference(b.mesh).chord;
  const std::vector<double> ks = {0.0,  0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.13,
                                  0.16, 0.2,  0.25, 0.3,  0.4,  0.6,  0.9, 1.2};
  brace::aero::DlmOptions dlm;
  dlm.mach = mach;
  dlm.reference_semichord = semichord;
  const auto aic = brace::aero::doublet_lattice_aic_set(b.mesh, ks, dlm);
  brace::aeroelastic::FlutterOptions fo;
  fo.method = brace::aeroelastic::FlutterMethod::kPK;
  for (double v = 40.0; v <= 500.0 + 1e-9; v += 4.0) fo.velocities.push_back(v);
  fo.densities = {rho};
  struct Case {
    const char* name;
    const structure::ModesResult* modes;
    brace::aeroelastic::SplineTransfer transfer;
  };
  std::vector<brace::aeroelastic::BeamSpline> box_beam_splines = x.beam_splines;
  box_beam_splines.insert(box_beam_splines.begin(), x.wing_beam_spline);
  Case cases[3] = {
      {"beam", &beam_modes().result, brace::aeroelastic::build_spline_transfer(b.mesh, b.model, {}, b.splines)},
      {"detailed", &box_modes().result,
       brace::aeroelastic::build_spline_transfer(x.mesh, x.model, x.surface_splines, x.beam_splines)},
      {"detailed, wing beam spline", &box_modes().result,
       brace::aeroelastic::build_spline_transfer(x.mesh, x.model, {}, box_beam_splines)}};
  {
    // How far the two wing splines of the box differ, mode by mode, on the wing boxes.
    const auto ms = brace::aeroelastic::modal_model_from_modes(box_modes().result, cases[1].transfer);
    const auto mb = brace::aeroelastic::modal_model_from_modes(box_modes().result, cases[2].transfer);
    std::printf("box modes on the wing boxes, surface vs beam spline: ||dh|| / ||h||, ||d(dh/dx)|| / ||dh/dx||:\n");
    for (int j = 0; j < ms.shapes.n_mode(); ++j)
      std::printf("  mode %2d: %.3f  %.3f\n", j + 1,
                  (ms.shapes.h.col(j) - mb.shapes.h.col(j)).norm() / mb.shapes.h.col(j).norm(),
                  (ms.shapes.dhdx.col(j) - mb.shapes.dhdx.col(j)).norm() / mb.shapes.dhdx.col(j).norm());
  }
  double speed[3] = {0.0, 0.0, 0.0};
  for (int c = 0; c < 3; ++c) {
    ASSERT_EQ(cases[c].transfer.status, brace::Status::kSuccess) << cases[c].transfer.message;
    const auto mm = brace::aeroelastic::modal_model_from_modes(*cases[c].modes, cases[c].transfer);
    const auto gaf = brace::aeroelastic::generalized_aerodynamic_forces(mm.shapes, b.mesh, aic, ks, mach, semichord);
    const auto pk = brace::aeroelastic::solve_flutter(mm.structure, gaf, fo);
    const auto* f = pk.first_flutter();
    double g_max = -1.0;
    for (const auto& br : pk.branches)
      for (const auto& pt : br.points) g_max = std::max(g_max, pt.damping_g);
    std::printf("%s: max g over all branches and speeds %.4g\n", cases[c].name, g_max);
    if (f) {
      speed[c] = f->velocity;
      std::printf("%-8s PK flutter %.10g m/s = %.10g ft/s, %.6g Hz, branch of mode %d (M %.2f, sea level)\n",
                  cases[c].name, f->velocity, f->velocity / 0.3048, f->frequency_hz, pk.branches[f->branch].mode + 1,
                  mach);
    } else {
      std::printf("%-8s no PK flutter up to 500 m/s (%s)\n", cases[c].name, pk.message.c_str());
    }
    for (const auto& cr : pk.crossings)
      std::printf("    crossing: %s at %.6g m/s, %.5g Hz, branch of mode %d\n",
                  cr.kind == brace::aeroelastic::FlutterCrossing::Kind::kFlutter        ? "flutter"
                  : cr.kind == brace::aeroelastic::FlutterCrossing::Kind::kRestabilises ? "restabilises"
                                                                                        : "divergence",
                  cr.velocity, cr.frequency_hz, pk.branches[cr.branch].mode + 1);
  }
  std::printf(
      "seed Table 5.4: beam (K, with P Kg) 834.6 ft/s 3.859 Hz; detailed (ZONA6 g) 873.2 ft/s 3.109 Hz; "
      "detailed (NASTRAN PK) 902.0 ft/s 3.93 Hz\n");
  for (int c = 1; c < 3; ++c)
    if (speed[0] > 0.0 && speed[c] > 0.0)
      std::printf("%s / beam flutter speed: %+.3f %%\n", cases[c].name, 100.0 * (speed[c] / speed[0] - 1.0));
  // Asserted: with the same kind of spline (beam splines on the beam model, on the box's rib
  // masters) the two structures must flutter in the same mode near the same speed: their
  // modes agree to 4 % in frequency and MAC > 0.96 (ModesBesideTheBeamModel); 5 % allows for
  // that. The surface spline's result is printed: it differs through the spline, see
  // docs/sbw-reference.md Sec. 6.
  ASSERT_GT(speed[0], 0.0);
  ASSERT_GT(speed[2], 0.0);
  EXPECT_NEAR(speed[2] / speed[0], 1.0, 0.05);
}

// Discretisation and constitutive sensitivity of the detailed model (printed beside the
// default): a mesh twice as fine in every direction, and the shells' MAT1 with nu = 0.33 (the
// isotropic law instead of the thin-wall idealisation's uncoupled E, G; the rigid in-plane
// ribs then restrain the skins' lateral contraction, stiffening them towards E / (1 - nu^2)).
// Asserted: the default mesh's first frequency within 2 % of the refined one (a converged mesh
// is what makes the beam-vs-detailed comparison above a statement about the idealisation).
TEST(SbwDetailedBox, MeshAndPoissonSensitivity) {
  DetailedBoxOptions fine;
  fine.chordwise_skin_panels = 4;
  fine.web_panels = 2;
  fine.spanwise_bays_inboard = 48;
  fine.spanwise_bays_outboard = 24;
  DetailedBoxOptions nu;
  nu.poisson_ratio = 0.33;
  structure::ModesOptions o;
  o.n_modes = 10;
  const DetailedBoxModel xf = build_detailed_box(reference(), beam_model(), fine);
  const DetailedBoxModel xn = build_detailed_box(reference(), beam_model(), nu);
  const structure::ModesResult rf = structure::solve_modes(structure::AssembledModel(xf.model), o);
  const structure::ModesResult rn = structure::solve_modes(structure::AssembledModel(xn.model), o);
  ASSERT_EQ(rf.status, brace::Status::kSuccess) << rf.message;
  ASSERT_EQ(rn.status, brace::Status::kSuccess) << rn.message;
  const auto& r0 = box_modes().result;
  std::printf("fine mesh: %zu nodes, %d QUAD4, %d RODs; box mass %.10g kg\n", xf.model.nodes.size(), xf.n_quad,
              xf.n_rod, xf.box_mass());
  std::printf(" i  default [Hz]   fine mesh [Hz] (diff %%)   nu = 0.33 [Hz] (diff %%)\n");
  for (int i = 0; i < 10; ++i)
    std::printf("%2d  %.10g  %.10g (%+.3f)  %.10g (%+.3f)\n", i + 1, r0.frequency_hz[i], rf.frequency_hz[i],
                100.0 * (rf.frequency_hz[i] / r0.frequency_hz[i] - 1.0), rn.frequency_hz[i],
                100.0 * (rn.frequency_hz[i] / r0.frequency_hz[i] - 1.0));
  EXPECT_NEAR(r0.frequency_hz[0] / rf.frequency_hz[0], 1.0, 0.02);
}
