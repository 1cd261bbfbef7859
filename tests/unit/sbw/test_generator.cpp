// The strut-braced-wing model generator on the seed's reference aircraft (Sulaeman 2001,
// Table 2.1, Sec. 3.9 Fig. 3.10): topology, section properties, mass, modes, the cantilever
// comparison, and the aerodynamic mesh with its splines. Numbers are printed unrounded; the
// seed's Table 5.3 frequencies come from its own (unpublished) sizing and are printed for
// orientation only: our sizing is documented in docs/sbw-reference.md, not tuned to them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brace/aeroelastic/spline.hpp"
#include "brace/core/error.hpp"
#include "support/sbw_models.hpp"
#include "brace/sbw/generator.hpp"
#include "brace/structure/assembly.hpp"
#include "brace/structure/eigen_analysis.hpp"

using brace::sbw::build_sbw_model;
using brace::sbw::GeneratorOptions;
using brace::sbw::kDegree;
using brace::sbw::kFoot;
using brace::sbw::SbwConfiguration;
using brace::sbw::SbwModel;
namespace structure = brace::structure;

namespace {

const SbwConfiguration& reference() { return brace::test::sbw_reference(); }
const SbwModel& reference_model() { return brace::test::sbw_beam_model(); }

const structure::Node& node(const SbwModel& m, structure::NodeId id) {
  return m.model.nodes[static_cast<std::size_t>(m.model.node_index(id, "test"))];
}

const structure::BeamElement& beam(const SbwModel& m, structure::ElementId id) {
  return m.model.beams[static_cast<std::size_t>(m.model.beam_index(id, "test"))];
}

/// Index of the first mode whose tip motion is mostly vertical (flap bending).
int first_vertical_mode(const structure::AssembledModel& a, const structure::ModesResult& r, structure::NodeId tip) {
  const int i_tip = a.model().node_index(tip, "test");
  for (int k = 0; k < r.shapes.cols(); ++k) {
    const double u = std::abs(r.shapes(6 * i_tip + 0, k)), v = std::abs(r.shapes(6 * i_tip + 1, k));
    const double w = std::abs(r.shapes(6 * i_tip + 2, k));
    if (w > u && w > v) return k;
  }
  return -1;
}

}  // namespace

TEST(SbwGenerator, Topology) {
  const SbwModel& m = reference_model();
  const GeneratorOptions o;
  std::printf("%s\n", m.report().c_str());
  EXPECT_EQ(m.wing_elements.size(), static_cast<std::size_t>(o.wing_elements_inboard + o.wing_elements_outboard));
  EXPECT_EQ(m.strut_elements.size(), static_cast<std::size_t>(o.strut_elements));
  EXPECT_EQ(m.offset_elements.size(), static_cast<std::size_t>(o.offset_elements));
  // Nodes: wing (n_in + n_out + 1), offset (n_off, its top is the wing's junction node),
  // strut (n_strut, its end is the offset's bottom).
  const std::size_t n_nodes = static_cast<std::size_t>(o.wing_elements_inboard + o.wing_elements_outboard + 1 +
                                                       o.offset_elements + o.strut_elements);
  EXPECT_EQ(m.model.nodes.size(), n_nodes);
  EXPECT_EQ(m.model.beams.size(), m.wing_elements.size() + m.strut_elements.size() + m.offset_elements.size());
  EXPECT_TRUE(m.model.rigid_links.empty());  // junction on the elastic axis: no arm

  // The junction node is shared: two wing elements and the offset beam meet at junction_wing,
  // the offset beam and the strut at junction_strut.
  int at_jw = 0, at_js = 0;
  for (const auto& b : m.model.beams) {
    at_jw += (b.node_a == m.junction_wing) + (b.node_b == m.junction_wing);
    at_js += (b.node_a == m.junction_strut) + (b.node_b == m.junction_strut);
  }
  EXPECT_EQ(at_jw, 3);
  EXPECT_EQ(at_js, 2);
  EXPECT_EQ(beam(m, m.strut_elements.back()).node_b, m.junction_strut);
  EXPECT_EQ(beam(m, m.offset_elements.front()).node_a, m.junction_wing);
  EXPECT_NEAR(node(m, m.junction_wing).position.y(), reference().junction_y(), 1e-9);

  // Supports: the wing root and the strut root, clamped.
  ASSERT_EQ(m.model.supports.size(), 2u);
  EXPECT_EQ(m.model.supports[0].node, m.wing_root);
  EXPECT_EQ(m.model.supports[1].node, m.strut_root);
  for (const auto& s : m.model.supports)
    for (bool b : s.dofs) EXPECT_TRUE(b);

  // The offset beam is vertical and as long as the configuration says.
  const Eigen::Vector3d top = node(m, m.junction_wing).position, bottom = node(m, m.junction_strut).position;
  EXPECT_NEAR((top - bottom).head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(top.z() - bottom.z(), reference().offset_length, 1e-12);

  // The strut: from the fuselage junction (29.01 ft aft of the root LE, one diameter below
  // the wing) up to the offset end; inclined, rising outboard.
  const Eigen::Vector3d root = node(m, m.strut_root).position;
  EXPECT_NEAR(root.x(), 29.01 * kFoot, 1e-12);
  EXPECT_NEAR(root.z(), -20.33 * kFoot, 1e-12);
  EXPECT_GT(m.strut.dihedral, 0.0);
  EXPECT_NEAR(std::tan(m.strut.dihedral), (bottom.z() - root.z()) / (bottom.y() - root.y()), 1e-12);
  std::printf(
      "strut: length %.10g m (%.10g ft), plan sweep of its 3/4-chord line %.10g deg (Table 2.1: 19.01), "
      "dihedral %.10g deg, angle to the wing axis %.10g deg, normal chord %.10g m\n",
      m.strut.length, m.strut.length / kFoot, m.strut.plan_sweep / kDegree, m.strut.dihedral / kDegree,
      m.strut.angle_to_wing / kDegree, m.strut.normal_chord);
  std::printf(
      "wing elastic axis at %.10g c (max shear-centre deviation %.3g c), sweep %.10g deg; "
      "3/4-chord sweep %.10g deg\n",
      m.elastic_axis_fraction, m.max_shear_centre_deviation, m.elastic_axis_sweep / kDegree,
      reference().sweep_three_quarter / kDegree);
  EXPECT_GT(m.elastic_axis_fraction, reference().wing_box.front_spar);
  EXPECT_LT(m.elastic_axis_fraction, reference().wing_box.rear_spar);
  // The elastic axis is straight and reaches the tip at its chord fraction.
  const Eigen::Vector3d tip = node(m, m.tip).position;
  EXPECT_NEAR(tip.y(), reference().half_span, 1e-9);
  EXPECT_NEAR(tip.x(),
              reference().leading_edge_x(reference().half_span) + m.elastic_axis_fraction * reference().tip_chord,
              1e-9);
}

TEST(SbwGenerator, SectionPropertiesPositiveAndTapering) {
  const SbwModel& m = reference_model();
  const auto& first = beam(m, m.wing_elements.front()).properties;
  const auto& mid = beam(m, m.wing_elements[m.wing_elements.size() / 2]).properties;
  const auto& last = beam(m, m.wing_elements.back()).properties;
  std::printf(
      "wing root/mid/tip: EI_yy %.6g %.6g %.6g N m^2, EI_zz %.6g %.6g %.6g, GJ %.6g %.6g %.6g, "
      "m %.6g %.6g %.6g kg/m, cg_y %.4g %.4g %.4g m\n",
      first.EI_yy(0.0), mid.EI_yy(0.5), last.EI_yy(1.0), first.EI_zz(0.0), mid.EI_zz(0.5), last.EI_zz(1.0),
      first.GJ(0.0), mid.GJ(0.5), last.GJ(1.0), first.mass(0.0), mid.mass(0.5), last.mass(1.0), first.cg_y(0.0),
      mid.cg_y(0.5), last.cg_y(1.0));
  for (const auto& b : m.model.beams) {
    for (double xi : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      EXPECT_GT(b.properties.EA(xi), 0.0);
      EXPECT_GT(b.properties.GJ(xi), 0.0);
      EXPECT_GT(b.properties.EI_yy(xi), 0.0);
      EXPECT_GT(b.properties.EI_zz(xi), 0.0);
      EXPECT_GT(b.properties.mass(xi), 0.0);
      EXPECT_GT(b.properties.mass_inertia_cg(xi), 0.0);
    }
  }
  // Tapering: stiffness and mass fall from root to tip (chord, depth and skin all decrease).
  EXPECT_GT(first.EI_yy(0.0), mid.EI_yy(0.5));
  EXPECT_GT(mid.EI_yy(0.5), last.EI_yy(1.0));
  EXPECT_GT(first.GJ(0.0), mid.GJ(0.5));
  EXPECT_GT(mid.GJ(0.5), last.GJ(1.0));
  EXPECT_GT(first.mass(0.0), last.mass(1.0));
  // Chordwise bending stiffer than flap bending (box 0.5 c wide, 0.06-0.14 c deep).
  EXPECT_GT(first.EI_zz(0.0), first.EI_yy(0.0));
  // Element polynomials match the section table at the element ends (continuity).
  for (std::size_t k = 0; k + 1 < m.wing_elements.size(); ++k) {
    const auto& a = beam(m, m.wing_elements[k]).properties;
    const auto& b = beam(m, m.wing_elements[k + 1]).properties;
    EXPECT_NEAR(a.EI_yy(1.0), b.EI_yy(0.0), 1e-6 * a.EI_yy(1.0));
    EXPECT_NEAR(a.GJ(1.0), b.GJ(0.0), 1e-6 * a.GJ(1.0));
  }
}

TEST(SbwGenerator, Mass) {
  const SbwModel& m = reference_model();
  // The element integrals vs an independent trapezoid rule over the 21 section stations
  // (sections normal to the axis, y = s): the trapezoid error for a smooth quadratic-like
  // m(s) over 20 intervals is about (1/20)^2 / 12 of the curvature term, below 1e-3.
  const auto& t = m.wing_sections.table;
  double trapezoid = 0.0;
  for (std::size_t k = 1; k < t.y.size(); ++k)
    trapezoid += 0.5 * (t.y[k] - t.y[k - 1]) * (t.sections[k].mass + t.sections[k - 1].mass);
  std::printf(
      "mass [kg]: wing %.10g (trapezoid over stations %.10g; box only %.10g), offset %.10g, strut %.10g, "
      "half-model total %.10g (= %.10g lb); W/2 = %.10g N; wing mass / (W/2g) = %.4g\n",
      m.wing_mass, trapezoid, m.wing_structural_mass, m.offset_mass, m.strut_mass, m.total_mass(),
      m.total_mass() / brace::sbw::kPoundMass, m.half_weight,
      m.wing_mass / (m.half_weight / brace::sbw::kStandardGravity));
  EXPECT_NEAR(m.wing_mass, trapezoid, 1e-3 * trapezoid);
  EXPECT_GT(m.wing_structural_mass, 0.0);
  EXPECT_LT(m.wing_structural_mass, m.wing_mass);
  EXPECT_GT(m.strut_mass, 0.0);
  EXPECT_NEAR(m.half_weight, 0.5 * 504833.0 * brace::sbw::kPoundForce, 1e-6);
}

TEST(SbwGenerator, ModesAndCantilever) {
  const SbwModel& m = reference_model();
  const structure::AssembledModel a(m.model);
  structure::ModesOptions mo;
  mo.n_modes = reference().n_modes;
  const structure::ModesResult r = structure::solve_modes(a, mo);
  ASSERT_EQ(r.status, brace::Status::kSuccess) << r.message;
  std::printf("SBW modes (%s, residual %.3g):", r.method.c_str(), r.max_residual);
  for (int k = 0; k < r.frequency_hz.size(); ++k) std::printf(" %.10g", r.frequency_hz(k));
  std::printf(
      " Hz\n  (seed Table 5.3 beam model, its own sizing, for orientation: 2.233 3.073 3.720 4.784 "
      "6.656 8.538 Hz)\n");
  EXPECT_LT(r.max_residual, 1e-6);
  for (int k = 0; k < r.frequency_hz.size(); ++k) EXPECT_GT(r.frequency_hz(k), 0.0);

  GeneratorOptions cantilever;
  cantilever.include_strut = false;
  const SbwModel mc = build_sbw_model(reference(), cantilever);
  EXPECT_TRUE(mc.strut_elements.empty());
  EXPECT_TRUE(mc.offset_elements.empty());
  EXPECT_EQ(mc.surfaces.size(), 1u);
  EXPECT_EQ(mc.model.supports.size(), 1u);
  const structure::AssembledModel ac(mc.model);
  const structure::ModesResult rc = structure::solve_modes(ac, mo);
  ASSERT_EQ(rc.status, brace::Status::kSuccess) << rc.message;
  std::printf("cantilever modes:");
  for (int k = 0; k < rc.frequency_hz.size(); ++k) std::printf(" %.10g", rc.frequency_hz(k));
  std::printf(" Hz\n");
  const int k_sbw = first_vertical_mode(a, r, m.tip), k_cant = first_vertical_mode(ac, rc, mc.tip);
  ASSERT_GE(k_sbw, 0);
  ASSERT_GE(k_cant, 0);
  std::printf("first vertical bending: SBW mode %d at %.10g Hz, cantilever mode %d at %.10g Hz\n", k_sbw + 1,
              r.frequency_hz(k_sbw), k_cant + 1, rc.frequency_hz(k_cant));
  // Physics: the strut adds a support, so the cantilever is softer (Rayleigh: a constraint
  // cannot lower the fundamental frequency; the strut also adds mass, hence the comparison
  // of the first vertical bending modes, with a clear margin).
  EXPECT_LT(rc.frequency_hz(k_cant), r.frequency_hz(k_sbw));
  EXPECT_LT(rc.frequency_hz(0), r.frequency_hz(0));
}

TEST(SbwGenerator, MeshAndSplines) {
  const SbwModel& m = reference_model();
  const GeneratorOptions o;
  const int n_wing = o.wing_chordwise_boxes * (o.wing_spanwise_boxes_inboard + o.wing_spanwise_boxes_outboard);
  const int n_strut = o.strut_chordwise_boxes * o.strut_spanwise_boxes;
  EXPECT_EQ(m.mesh.n_panel(), n_wing + n_strut);
  ASSERT_EQ(m.splines.size(), 2u);
  EXPECT_EQ(m.splines[0].panels.size() + m.splines[1].panels.size(), static_cast<std::size_t>(m.mesh.n_panel()));
  // Non-planar: the strut boxes are inclined by the strut's dihedral.
  const auto& strut_panel = m.mesh.panels[static_cast<std::size_t>(m.splines[1].panels.front())];
  EXPECT_NEAR(std::acos(strut_panel.geometric_normal.z()), m.strut.dihedral, 1e-9);
  const auto& wing_panel = m.mesh.panels[static_cast<std::size_t>(m.splines[0].panels.front())];
  EXPECT_NEAR(wing_panel.geometric_normal.z(), 1.0, 1e-12);
  // The strut surface: constant chord, its 3/4-chord line parallel to the strut axis.
  const auto& ss = m.surfaces[1].sections;
  EXPECT_NEAR(ss[0].chord, reference().strut_chord, 1e-12);
  EXPECT_NEAR(ss[1].leading_edge.z(), -reference().offset_length, 1e-12);
  // The transfer builds: every box belongs to exactly one spline.
  const brace::aeroelastic::SplineTransfer t =
      brace::aeroelastic::build_spline_transfer(m.mesh, m.model, {}, m.splines);
  EXPECT_EQ(t.status, brace::Status::kSuccess) << t.message;
  EXPECT_EQ(t.n_panel, m.mesh.n_panel());
  // A rigid plunge of all nodes moves every box by its normal component.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6 * static_cast<Eigen::Index>(m.model.nodes.size()));
  for (std::size_t i = 0; i < m.model.nodes.size(); ++i) u(6 * static_cast<Eigen::Index>(i) + 2) = 1.0;
  const Eigen::VectorXd w = t.w_control * u;
  for (int p = 0; p < t.n_panel; ++p) EXPECT_NEAR(w(p), t.normal(2, p), 1e-9);
  // splines_for on the cantilever mesh gives one spline.
  GeneratorOptions cantilever;
  cantilever.include_strut = false;
  const SbwModel mc = build_sbw_model(reference(), cantilever);
  ASSERT_EQ(mc.splines.size(), 1u);
  EXPECT_EQ(brace::aeroelastic::build_spline_transfer(mc.mesh, mc.model, {}, mc.splines).status,
            brace::Status::kSuccess);
  EXPECT_THROW((void)mc.splines_for(m.mesh), brace::ArgumentError);  // a strut surface it does not have
}

TEST(SbwGenerator, JunctionOffTheAxisGetsARigidArm) {
  SbwConfiguration c = reference();
  c.junction_chord_fraction = c.wing_box.front_spar;  // the seed's Fig. 2.14 "front spar" case
  const SbwModel m = build_sbw_model(c);
  ASSERT_EQ(m.model.rigid_links.size(), 1u);
  EXPECT_EQ(m.model.rigid_links[0].independent, m.junction_wing);
  EXPECT_EQ(m.model.rigid_links[0].dependent.front(), m.junction_attachment);
  const Eigen::Vector3d arm = node(m, m.junction_attachment).position;
  EXPECT_NEAR(arm.x(), c.leading_edge_x(c.junction_y()) + 0.15 * c.chord(c.junction_y()), 1e-12);
  EXPECT_EQ(beam(m, m.offset_elements.front()).node_a, m.junction_attachment);
  const structure::AssembledModel a(m.model);
  const structure::ModesResult r = structure::solve_modes(a, {});
  EXPECT_EQ(r.status, brace::Status::kSuccess) << r.message;
  std::printf("front-spar junction: f1 = %.10g Hz\n", r.frequency_hz(0));
}

TEST(SbwGenerator, JunctionAtTheTipHasNoOutboardWing) {
  // junction_eta = 1 (the last point of the seed's Figs 5.9 and 5.10): the wing ends at the
  // junction node, the lifting surface has one spanwise segment, and the model is connected.
  SbwConfiguration c = reference();
  c.junction_eta = 1.0;
  GeneratorOptions o;
  const SbwModel m = build_sbw_model(c, o);
  EXPECT_EQ(m.junction_wing, m.tip);
  EXPECT_EQ(m.wing_elements.size(), static_cast<std::size_t>(o.wing_elements_inboard));
  EXPECT_NEAR(node(m, m.tip).position.y(), c.half_span, 1e-9);
  int wing_boxes = 0;
  for (const auto& p : m.mesh.panels)
    if (p.surface == 0) ++wing_boxes;
  EXPECT_EQ(wing_boxes, o.wing_chordwise_boxes * o.wing_spanwise_boxes_inboard);
  const structure::AssembledModel a(m.model);
  const structure::ModesResult r = structure::solve_modes(a, {});
  ASSERT_EQ(r.status, brace::Status::kSuccess) << r.message;
  EXPECT_GT(r.frequency_hz(0), 0.0);
  std::printf("tip junction: f1 = %.10g Hz, %d wing boxes\n", r.frequency_hz(0), wing_boxes);
}

TEST(SbwGenerator, OptionErrors) {
  GeneratorOptions o;
  o.wing_elements_inboard = 0;
  EXPECT_THROW((void)build_sbw_model(reference(), o), brace::ArgumentError);
  o = {};
  o.polynomial_degree = 9;
  EXPECT_THROW((void)build_sbw_model(reference(), o), brace::ArgumentError);
  o = {};
  o.section_stations = 2;
  EXPECT_THROW((void)build_sbw_model(reference(), o), brace::ArgumentError);
  SbwConfiguration bad = reference();
  bad.strut_chord = 0.0;
  EXPECT_THROW((void)build_sbw_model(bad), brace::ArgumentError);
}

TEST(SbwGenerator, HermiteFormulationAgrees) {
  // The exact non-uniform element and the cubic (Hermite) element converge to the same
  // structure: on the default mesh their fundamental frequencies agree to the discretisation
  // error of the Hermite element with piecewise-cubic properties (about 1e-3 here).
  GeneratorOptions o;
  o.formulation = structure::BeamFormulation::kHermite;
  const SbwModel mh = build_sbw_model(reference(), o);
  structure::ModesOptions mo;
  mo.n_modes = 3;
  const structure::ModesResult rh = structure::solve_modes(structure::AssembledModel(mh.model), mo);
  const structure::ModesResult re = structure::solve_modes(structure::AssembledModel(reference_model().model), mo);
  ASSERT_EQ(rh.status, brace::Status::kSuccess);
  ASSERT_EQ(re.status, brace::Status::kSuccess);
  std::printf("f1 exact %.10g Hz, Hermite %.10g Hz\n", re.frequency_hz(0), rh.frequency_hz(0));
  EXPECT_NEAR(rh.frequency_hz(0), re.frequency_hz(0), 1e-2 * re.frequency_hz(0));
}
