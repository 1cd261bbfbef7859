// Export of a structural model as a NASTRAN deck (export.hpp) is the inverse of the NASTRAN
// translation: model -> to_deck -> write_deck -> read_deck_string -> translate_structure gives
// back the same assembled stiffness and mass matrices (the beams as the Hermite element, which
// is what a CBAR/CBEAM reads back as) and the same natural frequencies.
//
// These are round-trip property tests: the oracle is the original model itself, and the only
// loss allowed is the writer's rounding of each real to the digits a 16-column large field
// holds (11 to 15 significant digits, writer.hpp), hence the 1e-12 (matrices, relative to
// their largest entry) and 1e-10 (frequencies) tolerances of the brief.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "brace/core/error.hpp"
#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/nastran/export.hpp"
#include "brace/io/nastran/reader.hpp"
#include "brace/io/nastran/translate.hpp"
#include "brace/io/nastran/writer.hpp"
#include "brace/io/yaml/structure_yaml.hpp"
#include "brace/structure/assembly.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/material.hpp"

namespace {

using namespace brace::io::nastran;
namespace st = brace::structure;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string deck_text(const Deck& deck) {
  std::ostringstream os;
  write_deck(os, deck, {.format = WriteOptions::Format::kLarge, .significant_digits = 17});
  return os.str();
}

struct RoundTrip {
  Deck deck;
  std::string text;
  TranslatedStructure back;
  std::vector<Note> notes;
};

RoundTrip round_trip(const st::Model& model, const ExportOptions& options = {}) {
  RoundTrip r;
  r.deck = to_deck(model, options);
  r.text = deck_text(r.deck);
  const Deck read = read_deck_string(r.text, {}, "export.bdf");
  read.validate();
  const auto subcases = subcase_requests(read);
  r.back = translate_structure(read, StructureSelection{subcases.front().spc_set}, r.notes);
  return r;
}

st::Model hermite(st::Model m) {
  for (auto& b : m.beams) b.formulation = st::BeamFormulation::kHermite;
  return m;
}

// The full matrix of `b` in the DOF order of `a` (matched by node id and component).
Eigen::MatrixXd in_order_of(const st::AssembledModel& a, const st::AssembledModel& b, const st::SparseMatrix& mb) {
  std::map<int, int> index_b;
  for (int i = 0; i < b.n_full(); i += 6) index_b[b.dof(i).node.value] = i;
  std::vector<int> p(a.n_full());
  for (int i = 0; i < a.n_full(); ++i) p[i] = index_b.at(a.dof(i).node.value) + a.dof(i).component;
  const Eigen::MatrixXd d(mb);
  Eigen::MatrixXd out(a.n_full(), a.n_full());
  for (int i = 0; i < a.n_full(); ++i)
    for (int j = 0; j < a.n_full(); ++j) out(i, j) = d(p[i], p[j]);
  return out;
}

double relative_difference(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
  const double scale = x.cwiseAbs().maxCoeff();
  return scale > 0.0 ? (x - y).cwiseAbs().maxCoeff() / scale : (x - y).cwiseAbs().maxCoeff();
}

struct Comparison {
  double k = 0.0, m = 0.0, g = 0.0;
};

// K, M and the reduction G (constraints) of the two models, DOFs matched by node id.
Comparison compare(const st::Model& original, const st::Model& back) {
  const st::AssembledModel a(original), b(back);
  EXPECT_EQ(a.n_full(), b.n_full());
  EXPECT_EQ(a.n_free(), b.n_free());
  Comparison c;
  c.k = relative_difference(Eigen::MatrixXd(a.stiffness()), in_order_of(a, b, b.stiffness()));
  c.m = relative_difference(Eigen::MatrixXd(a.mass()), in_order_of(a, b, b.mass()));
  // G G^T (independent of the order of the free DOFs) compares the constraints.
  const st::SparseMatrix ga = a.reduction() * st::SparseMatrix(a.reduction().transpose());
  const st::SparseMatrix gb = b.reduction() * st::SparseMatrix(b.reduction().transpose());
  c.g = relative_difference(Eigen::MatrixXd(ga), in_order_of(a, b, gb));
  return c;
}

// ---------------------------------------------------------------- (1) the SBW frame example

TEST(NastranExport, StrutBracedWingFrameRoundTrip) {
  const auto input = brace::io::read_structure_yaml_file(BRACE_SOURCE_DIR "/examples/strut_braced_wing_frame.yaml");
  const st::Model model = input.model;
  // The example's wing carries a centre-of-gravity offset (cg_y) on 14 elements: written as
  // PBEAM M1/M2 with all the mass as NSM, read back exactly.
  int n_cg = 0;
  for (const auto& b : model.beams) n_cg += b.properties.cg_y.is_zero() ? 0 : 1;
  EXPECT_EQ(n_cg, 14);
  const RoundTrip r = round_trip(model, {.n_modes = 10});
  EXPECT_TRUE(has(r.text, "SOL 103"));
  EXPECT_TRUE(has(r.text, "METHOD = 1") || has(r.text, "METHOD=1"));
  EXPECT_TRUE(has(r.text, "PARAM*"));
  EXPECT_EQ(r.deck.bulk.cbeams.size(), model.beams.size());  // all have torsional inertia
  EXPECT_EQ(r.deck.bulk.spc1s.size(), 1u);
  bool load_note = false, exact_note = false;
  for (const Note& n : r.deck.notes) {
    load_note = load_note || has(n.text, "load case '1g lift' not written");
    exact_note = exact_note || has(n.text, "exact element");
  }
  EXPECT_TRUE(load_note);
  EXPECT_TRUE(exact_note);
  EXPECT_TRUE(r.back.coupled_mass);

  const st::Model reference = hermite(model);
  const Comparison c = compare(reference, r.back.model);
  std::printf("SBW frame: K rel. diff %.3e, M rel. diff %.3e, G G^T rel. diff %.3e\n", c.k, c.m, c.g);
  EXPECT_LT(c.k, 1e-12);
  EXPECT_LT(c.m, 1e-12);
  EXPECT_LT(c.g, 1e-12);

  st::ModesOptions mo;
  mo.n_modes = 10;
  mo.solver = st::ModesOptions::Solver::kDense;
  const auto ma = st::solve_modes(st::AssembledModel(reference), mo);
  const auto mb = st::solve_modes(st::AssembledModel(r.back.model), mo);
  ASSERT_EQ(ma.status, brace::Status::kSuccess);
  ASSERT_EQ(mb.status, brace::Status::kSuccess);
  double worst = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double rel = std::abs(mb.frequency_hz[i] - ma.frequency_hz[i]) / ma.frequency_hz[i];
    std::printf("  mode %2d: %.12g Hz (original) %.12g Hz (deck) rel. diff %.2e\n", i + 1, ma.frequency_hz[i],
                mb.frequency_hz[i], rel);
    worst = std::max(worst, rel);
  }
  EXPECT_LT(worst, 1e-10);
}

// ---------------------------------------------------------------- (2) tapered beam, cubic EI

st::Model cantilever(const st::BeamProperties& p) {
  st::Model m;
  m.name = "tapered cantilever";
  m.nodes = {{st::NodeId{1}, {0, 0, 0}}, {st::NodeId{2}, {0, 2.5, 0}}};
  st::BeamElement e;
  e.id = st::ElementId{10};
  e.node_a = st::NodeId{1};
  e.node_b = st::NodeId{2};
  e.orientation = {-1, 0, 0};
  e.properties = p;
  e.formulation = st::BeamFormulation::kHermite;
  m.beams = {e};
  m.supports = {{st::NodeId{1}, st::parse_dofs("123456")}};
  m.reindex();
  return m;
}

TEST(NastranExport, CubicStiffnessIsExactThroughPbeamStations) {
  st::BeamProperties p;
  p.EA = brace::Polynomial{2.0e9, -1.2e9};
  p.GJ = brace::Polynomial{3.0e6, -1.0e6, 0.25e6};
  p.EI_yy = brace::Polynomial{8.0e6, -9.0e6, 4.5e6, -0.9e6};  // cubic: 4 stations
  p.EI_zz = brace::Polynomial{4.0e7, -2.0e7};
  p.EI_yz = brace::Polynomial{1.0e5, 2.0e5};
  p.mass = brace::Polynomial{120.0, -150.0, 60.0};
  p.mass_inertia_cg = brace::Polynomial{4.0, -2.5};
  const st::Model model = cantilever(p);
  const RoundTrip r = round_trip(model);
  ASSERT_EQ(r.deck.bulk.pbeams.size(), 1u);
  const Pbeam& pb = r.deck.bulk.pbeams.begin()->second;
  ASSERT_EQ(pb.stations.size(), 4u);
  EXPECT_EQ(pb.stations[1].x_over_l, 1.0 / 3.0);
  EXPECT_EQ(pb.stations[3].x_over_l, 1.0);
  ASSERT_EQ(r.back.model.beams.size(), 1u);
  const st::BeamProperties& q = r.back.model.beams[0].properties;
  auto coefficient_error = [](const brace::Polynomial& a, const brace::Polynomial& b) {
    const auto& ca = a.coefficients();
    const auto& cb = b.coefficients();
    double e = 0.0;
    for (std::size_t i = 0; i < std::max(ca.size(), cb.size()); ++i) {
      const double x = i < ca.size() ? ca[i] : 0.0, y = i < cb.size() ? cb[i] : 0.0;
      e = std::max(e, std::abs(x - y));
    }
    return e / a.max_abs_coefficient();
  };
  const double e_yy = coefficient_error(p.EI_yy, q.EI_yy);
  const double e_gj = coefficient_error(p.GJ, q.GJ);
  const double e_m = coefficient_error(p.mass, q.mass);
  const double e_i = coefficient_error(p.mass_inertia_cg, q.mass_inertia_cg);
  std::printf("cubic EI_yy coefficients rel. error %.3e, GJ %.3e, mass %.3e, NSI %.3e\n", e_yy, e_gj, e_m, e_i);
  EXPECT_LT(e_yy, 1e-12);
  EXPECT_LT(e_gj, 1e-12);
  EXPECT_LT(e_m, 1e-12);
  EXPECT_LT(e_i, 1e-12);
  EXPECT_LE(q.EI_yy.degree(), 3);
  const Comparison c = compare(model, r.back.model);
  std::printf("tapered beam: K rel. diff %.3e, M rel. diff %.3e\n", c.k, c.m);
  EXPECT_LT(c.k, 1e-12);
  EXPECT_LT(c.m, 1e-12);
}

TEST(NastranExport, ConstantBeamWithoutTorsionalInertiaIsACbar) {
  st::BeamProperties p;
  p.EA = brace::Polynomial{1.0e9};
  p.GJ = brace::Polynomial{2.0e6};
  p.EI_yy = brace::Polynomial{3.0e6};
  p.EI_zz = brace::Polynomial{5.0e7};
  p.EI_yz = brace::Polynomial{-4.0e5};
  p.mass = brace::Polynomial{42.0};
  const st::Model model = cantilever(p);
  const RoundTrip r = round_trip(model);
  ASSERT_EQ(r.deck.bulk.cbars.size(), 1u);
  const Pbar& pb = r.deck.bulk.pbars.begin()->second;
  EXPECT_EQ(pb.a, 1.0e9);
  EXPECT_EQ(pb.i1, 5.0e7);
  EXPECT_EQ(pb.i2, 3.0e6);
  EXPECT_EQ(pb.i12, -4.0e5);
  EXPECT_EQ(pb.j, 4.0e6);  // GJ / G with G = 0.5
  EXPECT_EQ(pb.nsm, 42.0);
  const Mat1& mat = r.deck.bulk.mat1s.at(pb.mid);
  EXPECT_EQ(mat.nu, 0.0);
  const Comparison c = compare(model, r.back.model);
  std::printf("uniform CBAR: K rel. diff %.3e, M rel. diff %.3e\n", c.k, c.m);
  EXPECT_LT(c.k, 1e-15);
  EXPECT_LT(c.m, 1e-15);
}

// ---------------------------------------------------------------- (3) masses, springs, links, frames

st::Model small_model() {
  st::Model m;
  m.name = "small frame";
  const double c = std::cos(0.3), s = std::sin(0.3);
  Eigen::Matrix3d rz;
  rz << c, -s, 0, s, c, 0, 0, 0, 1;
  Eigen::Matrix3d rx;
  rx << 1, 0, 0, 0, std::cos(1.1), -std::sin(1.1), 0, std::sin(1.1), std::cos(1.1);
  m.nodes = {{st::NodeId{1}, {0, 0, 0}, Eigen::Matrix3d::Identity()},
             {st::NodeId{2}, {0.4, 1.5, 0.1}, rz},
             {st::NodeId{3}, {0.7, 3.0, 0.25}, rz * rx},
             {st::NodeId{4}, {0.7, 3.0, -0.6}, rz},
             {st::NodeId{5}, {0.2, 0.5, -1.2}, Eigen::Matrix3d::Identity()},
             {st::NodeId{6}, {1.2, 3.1, 0.25}, Eigen::Matrix3d::Identity()}};
  st::BeamProperties p;
  p.EA = brace::Polynomial{1.5e9, -0.5e9};
  p.GJ = brace::Polynomial{2.0e6, -0.8e6};
  p.EI_yy = brace::Polynomial{3.0e6, -1.0e6};
  p.EI_zz = brace::Polynomial{6.0e7};
  p.mass = brace::Polynomial{50.0, -20.0};
  st::BeamElement b1;
  b1.id = st::ElementId{1};
  b1.node_a = st::NodeId{1};
  b1.node_b = st::NodeId{2};
  b1.orientation = {-1, 0.1, 0};
  b1.properties = p;
  b1.formulation = st::BeamFormulation::kHermite;
  b1.offset_b = {0.0, 0.0, 0.05};
  st::BeamElement b2 = b1;  // from a rotated frame: OFFT BGG, offsets in both grid frames
  b2.id = st::ElementId{2};
  b2.node_a = st::NodeId{2};
  b2.node_b = st::NodeId{3};
  b2.offset_a = {0.02, -0.01, 0.03};
  b2.offset_b = {-0.01, 0.0, 0.02};
  st::BeamProperties u;  // a uniform CBAR without torsional inertia
  u.EA = brace::Polynomial{8.0e8};
  u.GJ = brace::Polynomial{1.0e6};
  u.EI_yy = brace::Polynomial{2.0e6};
  u.EI_zz = brace::Polynomial{2.5e6};
  u.mass = brace::Polynomial{10.0};
  st::BeamElement b3;
  b3.id = st::ElementId{3};
  b3.node_a = st::NodeId{3};
  b3.node_b = st::NodeId{4};
  b3.orientation = {1, 0, 0};
  b3.properties = u;
  b3.formulation = st::BeamFormulation::kHermite;
  m.beams = {b1, b2, b3};
  st::RodElement rod;
  rod.id = st::ElementId{4};
  rod.node_a = st::NodeId{5};
  rod.node_b = st::NodeId{4};
  rod.axial_stiffness = 4.0e8;
  rod.torsional_stiffness = 1.0e5;
  rod.mass_per_length = 3.5;
  m.rods = {rod};
  st::PointMass pm;
  pm.node = st::NodeId{3};
  pm.mass = 120.0;
  pm.offset = {0.3, -0.1, 0.05};
  pm.inertia << 12.0, 0.8, -0.5, 0.8, 20.0, 1.2, -0.5, 1.2, 25.0;
  m.point_masses = {pm};
  m.scalar_masses = {{st::NodeId{4}, 4, 0.7}};
  m.springs = {{st::NodeId{5}, 1, st::NodeId{0}, 0, 2.0e5}, {st::NodeId{4}, 0, st::NodeId{2}, 2, 3.0e6}};
  st::RigidLink link;
  link.independent = st::NodeId{3};
  link.dependent = {st::NodeId{6}};
  m.rigid_links = {link};
  m.supports = {{st::NodeId{1}, st::parse_dofs("123456")},
                {st::NodeId{5}, st::parse_dofs("123456")},
                {st::NodeId{4}, st::parse_dofs("4")}};
  m.reindex();
  return m;
}

TEST(NastranExport, MassesSpringsLinksSupportsAndFramesRoundTrip) {
  const st::Model model = small_model();
  const RoundTrip r = round_trip(model);
  const BulkData& b = r.deck.bulk;
  EXPECT_EQ(b.coords.size(), 2u);  // two distinct non-identity frames
  EXPECT_EQ(b.grids.at(GridId{2}).cd, CoordId{1});
  EXPECT_EQ(b.grids.at(GridId{4}).cd, CoordId{1});
  EXPECT_EQ(b.cbeams.at(ElementId{2}).offt, "BGG");
  EXPECT_EQ(b.cbeams.at(ElementId{1}).offt, "GGG");
  EXPECT_EQ(b.cbars.size(), 1u);
  EXPECT_EQ(b.crods.size(), 1u);
  EXPECT_EQ(b.conm2s.size(), 1u);
  EXPECT_EQ(b.cmass2s.size(), 1u);
  EXPECT_EQ(b.celas2s.size(), 2u);
  EXPECT_EQ(b.rbe2s.size(), 1u);
  EXPECT_EQ(b.spc1s.size(), 2u);  // "123456" for grids 1 and 5, "4" for grid 4
  // Element ids: the structural ones kept, the others numbered on from the largest.
  EXPECT_EQ(b.conm2s.begin()->first, ElementId{5});
  // NASTRAN's product-of-inertia sign: I21 = -J21.
  EXPECT_EQ(b.conm2s.begin()->second.inertia[1], -0.8);
  EXPECT_EQ(b.conm2s.begin()->second.inertia[3], 0.5);
  for (const auto& [id, n] : r.back.node_of_grid) {
    const st::Node& back = r.back.model.nodes[n];
    const st::Node& orig = model.nodes[model.node_index(back.id, "test")];
    EXPECT_LT((back.frame - orig.frame).cwiseAbs().maxCoeff(), 1e-15) << "node " << id.value;
  }
  const Comparison c = compare(model, r.back.model);
  std::printf("small model: K rel. diff %.3e, M rel. diff %.3e, G G^T rel. diff %.3e\n", c.k, c.m, c.g);
  EXPECT_LT(c.k, 1e-12);
  EXPECT_LT(c.m, 1e-12);
  EXPECT_LT(c.g, 1e-12);
}

TEST(NastranExport, WtmassScalesEveryMassTermBack) {
  const st::Model model = small_model();
  const RoundTrip r = round_trip(model, {.wtmass = 0.00259});
  EXPECT_TRUE(r.deck.bulk.param("WTMASS") != nullptr);
  EXPECT_DOUBLE_EQ(r.back.wtmass, 0.00259);
  EXPECT_NEAR(r.deck.bulk.conm2s.begin()->second.mass, 120.0 / 0.00259, 1e-9);
  const Comparison c = compare(model, r.back.model);
  std::printf("WTMASS 0.00259: M rel. diff %.3e\n", c.m);
  EXPECT_LT(c.m, 1e-12);
}

TEST(NastranExport, HomogeneousShellRoundTrips) {
  st::Model m;
  m.name = "plate";
  m.nodes = {{st::NodeId{1}, {0, 0, 0}},
             {st::NodeId{2}, {1, 0, 0}},
             {st::NodeId{3}, {1, 0.8, 0}},
             {st::NodeId{4}, {0, 0.8, 0}},
             {st::NodeId{5}, {1.5, 0.4, 0}}};
  st::IsotropicMaterial al;
  al.youngs_modulus = 70e9;
  al.poisson_ratio = 0.33;
  al.density = 2700.0;
  st::HomogeneousShellOptions ho;
  ho.non_structural_mass = 1.5;
  st::ShellElement q;
  q.id = st::ElementId{1};
  q.nodes = {st::NodeId{1}, st::NodeId{2}, st::NodeId{3}, st::NodeId{4}};
  q.section = st::homogeneous_section(st::plane_stress(al), 0.004, ho);
  q.offset = 0.001;
  st::ShellElement t = q;
  t.id = st::ElementId{2};
  t.nodes = {st::NodeId{2}, st::NodeId{5}, st::NodeId{3}, st::NodeId{0}};
  m.shells = {q, t};
  m.supports = {{st::NodeId{1}, st::parse_dofs("123456")}, {st::NodeId{4}, st::parse_dofs("123456")}};
  m.reindex();
  const RoundTrip r = round_trip(m);
  EXPECT_EQ(r.deck.bulk.cquad4s.size(), 1u);
  EXPECT_EQ(r.deck.bulk.ctria3s.size(), 1u);
  EXPECT_EQ(r.deck.bulk.pshells.size(), 1u);
  const Comparison c = compare(m, r.back.model);
  std::printf("shells: K rel. diff %.3e, M rel. diff %.3e\n", c.k, c.m);
  EXPECT_LT(c.k, 1e-12);
  EXPECT_LT(c.m, 1e-12);
}

TEST(NastranExport, LumpedMassKeepsTheTotalMass) {
  const st::Model model = small_model();
  const RoundTrip r = round_trip(model, {.coupled_mass = false});
  EXPECT_FALSE(r.back.coupled_mass);
  EXPECT_TRUE(r.deck.bulk.param("COUPMASS") == nullptr);
  // Rigid translation along x: u^T M u is the total mass in both models.
  auto total = [](const st::Model& mm) {
    const st::AssembledModel a(mm);
    Eigen::VectorXd u = Eigen::VectorXd::Zero(a.n_full());
    for (int i = 0; i < a.n_full(); i += 6) {
      const Eigen::Matrix3d& f = mm.nodes[i / 6].frame;
      u.segment<3>(i) = f.transpose() * Eigen::Vector3d::UnitX();
    }
    return u.dot(a.mass() * u);
  };
  const double m0 = total(model), m1 = total(r.back.model);
  std::printf("total mass: consistent %.12g, lumped deck %.12g\n", m0, m1);
  EXPECT_NEAR(m1, m0, 1e-12 * m0);
}

// ---------------------------------------------------------------- (5) aerodynamic mesh and splines

TEST(NastranExport, AeroMeshAndSplinesRoundTrip) {
  const std::string file = BRACE_SOURCE_DIR "/examples/strut_braced_wing_frame.yaml";
  st::Model model = brace::io::read_structure_yaml_file(file).model;
  for (auto& b : model.beams) b.properties.cg_y = brace::Polynomial{0.0};
  const auto aero_in = brace::io::read_aero_yaml_file(file);
  AeroExport aero;
  aero.surfaces = aero_in.surfaces;
  aero.symmetry = aero_in.symmetry;
  aero.reference_chord = 5.955792;
  aero.reference_density = 0.38;
  const brace::geometry::Mesh mesh = brace::geometry::build_mesh(aero.surfaces, aero.symmetry);
  ASSERT_EQ(mesh.n_panel(), 14 * 6 + 8 * 6 + 12 * 3);
  auto range = [](int a, int b) {
    std::vector<int> v;
    for (int i = a; i < b; ++i) v.push_back(i);
    return v;
  };
  auto ids = [](std::initializer_list<int> l) {
    std::vector<st::NodeId> v;
    for (int i : l) v.push_back(st::NodeId{i});
    return v;
  };
  auto pos = [&](int id) { return model.nodes[model.node_index(st::NodeId{id}, "test")].position; };
  // Inboard wing bay: a surface spline (wing and strut nodes, not collinear once projected).
  brace::aeroelastic::SurfaceSpline inboard{"inboard", range(0, 84),
                                            ids({1, 101, 102, 103, 104, 105, 106, 107, 2, 401, 403, 405, 407}), 0.0};
  // Outboard wing bay (sine spacing: an AEFACT) and the strut: beam splines on the elastic axes.
  brace::aeroelastic::BeamSpline outboard;
  outboard.name = "outboard";
  outboard.panels = range(84, 132);
  outboard.nodes = ids({2, 201, 202, 203, 204, 205, 3});
  outboard.axis_point = pos(2);
  outboard.axis_direction = pos(3) - pos(2);
  outboard.dthx = -1.0;
  outboard.dthy = -1.0;
  brace::aeroelastic::BeamSpline strut = outboard;
  strut.name = "strut";
  strut.panels = range(132, 168);
  strut.nodes = ids({5, 401, 402, 403, 404, 405, 406, 407, 4});
  strut.axis_point = pos(5);
  strut.axis_direction = pos(4) - pos(5);
  strut.dtor = 2.5;
  aero.surface_splines = {inboard};
  aero.beam_splines = {outboard, strut};
  ExportOptions o;
  o.sol = 145;
  const Deck deck = to_deck(model, aero, o);
  EXPECT_EQ(deck.bulk.caero1s.size(), 3u);
  EXPECT_EQ(deck.bulk.aefacts.size(), 1u);  // the sine spacing
  const std::string text = deck_text(deck);
  const Deck read = read_deck_string(text, {}, "export.bdf");
  read.validate();
  std::vector<Note> notes;
  const TranslatedStructure ts = translate_structure(read, StructureSelection{1}, notes);
  const TranslatedAero ta = translate_aero(read, ts, notes);
  ASSERT_EQ(ta.mesh.n_panel(), mesh.n_panel());
  EXPECT_EQ(ta.mesh.symmetry, mesh.symmetry);
  EXPECT_EQ(ta.reference_chord, 5.955792);
  double corner = 0.0;
  for (int p = 0; p < mesh.n_panel(); ++p)
    for (int k = 0; k < 4; ++k)
      corner = std::max(corner, (ta.mesh.panels[p].corners[k] - mesh.panels[p].corners[k]).norm());
  std::printf("aero: largest panel corner difference %.3e m\n", corner);
  EXPECT_LT(corner, 1e-12 * 40.0);  // 1e-12 of the half span (33 m)

  // The displacement transfer (structural DOFs -> boxes) of both, columns matched by node id.
  const auto ta0 = brace::aeroelastic::build_spline_transfer(mesh, model, aero.surface_splines, aero.beam_splines);
  const auto ta1 = brace::aeroelastic::build_spline_transfer(ta.mesh, ts.model, ta.surface_splines, ta.beam_splines);
  ASSERT_EQ(ta0.status, brace::Status::kSuccess);
  ASSERT_EQ(ta1.status, brace::Status::kSuccess);
  Eigen::MatrixXd w1(ta0.w_control.rows(), ta0.w_control.cols());
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const int m = ts.node_of_grid.at(GridId{model.nodes[n].id.value});
    w1.middleCols(6 * n, 6) = ta1.w_control.middleCols(6 * m, 6);
  }
  const double dw = relative_difference(ta0.w_control, w1);
  std::printf("aero: spline transfer (w at control points) rel. diff %.3e\n", dw);
  EXPECT_LT(dw, 1e-10);
}

TEST(NastranExport, SplineOverTwoCaeroPanelsIsAnError) {
  const std::string file = BRACE_SOURCE_DIR "/examples/strut_braced_wing_frame.yaml";
  st::Model model = brace::io::read_structure_yaml_file(file).model;
  for (auto& b : model.beams) b.properties.cg_y = brace::Polynomial{0.0};
  AeroExport aero;
  aero.surfaces = brace::io::read_aero_yaml_file(file).surfaces;
  std::vector<int> panels;
  for (int i = 80; i < 90; ++i) panels.push_back(i);  // across the kink: two CAERO1s
  aero.surface_splines = {{"across", panels, {st::NodeId{1}, st::NodeId{2}, st::NodeId{5}}, 0.0}};
  try {
    (void)to_deck(model, aero);
    FAIL() << "no error";
  } catch (const brace::ArgumentError& e) {
    EXPECT_TRUE(has(e.what(), "surface spline 1 'across'")) << e.what();
  }
}

// ---------------------------------------------------------------- (4) what the deck cannot hold

TEST(NastranExport, CentreOfGravityOffsetIsAnErrorWhenNotWritten) {
  st::BeamProperties p;
  p.cg_y = brace::Polynomial{-0.4};
  p.mass = brace::Polynomial{10.0};
  st::Model m = cantilever(p);
  m.beams[0].id = st::ElementId{7};
  m.reindex();
  ExportOptions no_cg;
  no_cg.write_cg_offsets = false;
  try {
    (void)to_deck(m, no_cg);
    FAIL() << "no error";
  } catch (const brace::ArgumentError& e) {
    EXPECT_TRUE(has(e.what(), "element 7")) << e.what();
    EXPECT_TRUE(has(e.what(), "cg_y")) << e.what();
  }
}

TEST(NastranExport, CentreOfGravityOffsetsAreWrittenAsPbeamM1M2) {
  const auto input = brace::io::read_structure_yaml_file(BRACE_SOURCE_DIR "/examples/strut_braced_wing_frame.yaml");
  ExportOptions o;
  o.write_cg_offsets = true;
  const Deck deck = to_deck(input.model, o);
  const Deck read = read_deck_string(deck_text(deck), {}, "export.bdf");
  ASSERT_EQ(read.bulk.pbeams.count(PropertyId{1}), 1u);
  const Pbeam& p = read.bulk.pbeams.at(PropertyId{1});  // wing_inboard: cg_y = -1.5 ft
  EXPECT_DOUBLE_EQ(p.m1a, -1.5 * 0.3048);
  EXPECT_DOUBLE_EQ(p.m1b, -1.5 * 0.3048);
  EXPECT_EQ(p.m2a, 0.0);
  bool cg_note = false;
  for (const Note& n : deck.notes) cg_note = cg_note || has(n.text, "14 beam element(s) have a centre-of-gravity");
  EXPECT_TRUE(cg_note);
}

TEST(NastranExport, OtherUnrepresentableInputsAreErrors) {
  st::BeamProperties p;
  p.rotary_yy = brace::Polynomial{0.1};
  EXPECT_THROW((void)to_deck(cantilever(p)), brace::ArgumentError);
  p = {};
  p.mass_inertia_cg = brace::Polynomial{1.0, 0.0, 1.0};  // quadratic: NSI is linear
  EXPECT_THROW((void)to_deck(cantilever(p)), brace::ArgumentError);
  p = {};
  p.EI_yy = brace::Polynomial({1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1});  // degree 11 > 10
  EXPECT_THROW((void)to_deck(cantilever(p)), brace::ArgumentError);
  // An orthotropic shell section.
  st::Model m;
  m.nodes = {{st::NodeId{1}, {0, 0, 0}}, {st::NodeId{2}, {1, 0, 0}}, {st::NodeId{3}, {1, 1, 0}}};
  st::OrthotropicMaterial cfrp;
  cfrp.e1 = 130e9;
  cfrp.e2 = 9e9;
  cfrp.nu12 = 0.3;
  cfrp.g12 = 5e9;
  cfrp.density = 1600;
  st::ShellElement t;
  t.id = st::ElementId{3};
  t.nodes = {st::NodeId{1}, st::NodeId{2}, st::NodeId{3}, st::NodeId{0}};
  t.section = st::homogeneous_section(st::plane_stress(cfrp), 0.002);
  m.shells = {t};
  m.reindex();
  try {
    (void)to_deck(m);
    FAIL() << "no error";
  } catch (const brace::ArgumentError& e) {
    EXPECT_TRUE(has(e.what(), "element 3: shell section not representable as PSHELL/MAT1")) << e.what();
  }
  // A left-handed node frame.
  st::Model f = cantilever(st::BeamProperties{});
  f.nodes[1].frame = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_THROW((void)to_deck(f), brace::ArgumentError);
  // Options.
  EXPECT_THROW((void)to_deck(cantilever({}), {.sol = 101}), brace::ArgumentError);
  EXPECT_THROW((void)to_deck(cantilever({}), {.n_modes = 0}), brace::ArgumentError);
  EXPECT_THROW((void)to_deck(cantilever({}), {.wtmass = 0.0}), brace::ArgumentError);
}

}  // namespace
