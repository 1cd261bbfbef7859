// The detailed SBW wing box with the 1 g preload (the seed's K - P Kg, Eq. 5.15, for shells and
// rods): the geometric-stiffness step on a closed form first (a shell box column's Euler
// buckling load), then the preload from the beam model's trim, its statics, and the seed's
// Table 5.3 (frequencies) and Table 5.4 (flutter speeds) side by side, with and without P Kg,
// for the beam and the detailed model. docs/verification/detailed-box.md explains the numbers.
// The seed's values (Table 2.2, 5.3, 5.4) come from its own unpublished sizing: printed for
// orientation, never asserted (ERRATA.md: Table 5.4 is not a with/without comparison).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/vortex_lattice.hpp"
#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/aeroelastic/trim.hpp"
#include "brace/core/error.hpp"
#include "brace/sbw/detailed_box.hpp"
#include "brace/sbw/reference_analysis.hpp"
#include "brace/structure/assembly.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/material.hpp"
#include "brace/structure/static_analysis.hpp"
#include "support/sbw_models.hpp"

namespace structure = brace::structure;
namespace aeroelastic = brace::aeroelastic;
using brace::sbw::DetailedBoxModel;
using brace::sbw::SbwConfiguration;
using brace::sbw::SbwModel;

namespace {

// ---------------------------------------------------------------------------------------
// 1. The closed form: a cantilever thin-walled square tube (shells + corner rods + rigid
// in-plane ribs, the detailed model's pieces) under axial compression.

struct BoxColumn {
  double a = 1.0;          // side (wall mid-lines) [m]
  double t = 0.05;         // wall thickness [m]
  double area_rod = 0.01;  // corner rod area [m^2]
  double length = 20.0;    // [m]
  double E = 70e9;         // [Pa], nu = 0 (the detailed model's thin-wall idealisation), G = E / 2
  int panels = 2;          // shells per wall across
  int bays = 40;           // along the length (rib spacing)
};

structure::Model box_column(const BoxColumn& b) {
  structure::Model m;
  m.name = "box column";
  structure::IsotropicMaterial mat;
  mat.youngs_modulus = b.E;
  mat.shear_modulus = 0.5 * b.E;
  mat.poisson_ratio = 0.0;
  mat.density = 2700.0;
  const structure::ShellSection sec = structure::homogeneous_section(structure::plane_stress(mat), b.t);
  // Perimeter points (x, z) clockwise from the upper front corner, `panels` per wall.
  std::vector<Eigen::Vector2d> per;
  const double h = 0.5 * b.a;
  const Eigen::Vector2d corner[4] = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
  for (int w = 0; w < 4; ++w)
    for (int j = 0; j < b.panels; ++j)
      per.push_back(corner[w] + (corner[(w + 1) % 4] - corner[w]) * (static_cast<double>(j) / b.panels));
  const int np = static_cast<int>(per.size());
  auto id = [&](int k, int j) { return structure::NodeId{1000 * (k + 1) + j % np}; };
  for (int k = 0; k <= b.bays; ++k) {
    const double y = b.length * k / b.bays;
    std::vector<structure::NodeId> ring;
    for (int j = 0; j < np; ++j) {
      m.nodes.push_back({id(k, j), Eigen::Vector3d(per[j].x(), y, per[j].y()), Eigen::Matrix3d::Identity()});
      ring.push_back(id(k, j));
    }
    if (k == 0) {
      for (const auto& n : ring) m.supports.push_back({n, structure::DofSet{true, true, true, true, true, true}});
      continue;
    }
    const structure::NodeId master{900000 + k};
    m.nodes.push_back({master, Eigen::Vector3d(0, y, 0), Eigen::Matrix3d::Identity()});
    if (k < b.bays) {  // a rib rigid in its plane (x, z), free out of plane, as the detailed box's
      m.rigid_links.push_back({master, ring, structure::DofSet{true, false, true, false, false, false}});
      m.supports.push_back({master, structure::DofSet{false, true, false, true, false, true}});
    } else {  // the loaded end: a rigid plate
      m.rigid_links.push_back({master, ring, structure::DofSet{true, true, true, true, true, true}});
    }
  }
  int eid = 1;
  for (int k = 0; k < b.bays; ++k) {
    for (int j = 0; j < np; ++j) {
      structure::ShellElement e;
      e.id = structure::ElementId{eid++};
      e.nodes = {id(k, j), id(k, j + 1), id(k + 1, j + 1), id(k + 1, j)};
      e.section = sec;
      m.shells.push_back(e);
    }
    for (int c = 0; c < 4; ++c) {
      structure::RodElement r;
      r.id = structure::ElementId{eid++};
      r.node_a = id(k, c * b.panels);
      r.node_b = id(k + 1, c * b.panels);
      r.axial_stiffness = b.E * b.area_rod;
      r.mass_per_length = mat.density * b.area_rod;
      m.rods.push_back(r);
    }
  }
  structure::LoadCase lc;
  lc.name = "compression";
  structure::NodalLoad p;
  p.node = structure::NodeId{900000 + b.bays};
  p.value[1] = -1e6;  // 1 MN along -y: compression
  lc.nodal.push_back(p);
  m.load_cases.push_back(lc);
  m.reindex();
  return m;
}

}  // namespace

// Euler (Timoshenko & Gere 1961, Theory of Elastic Stability, 2nd ed., Art. 2.1: the bar fixed
// at one end and free at the other, P_e = pi^2 E I / (4 L^2)) with the shear correction of Art.
// 2.18 (P = P_e / (1 + P_e / (G A_s)), Engesser's form), A_s from the complementary energy of the
// thin-walled shear flow of the square tube with corner booms (the open-section shear flow of
// a doubly symmetric closed tube, zero on the axis of symmetry: q(s) = -(V/I) (int t z ds +
// sum B z), Megson, Aircraft Structures for Engineering Students, shear of closed sections
// with booms; U = int q^2 / (2 G t) ds = V^2 / (2 G A_s)), integrated in closed form below. I of the wall mid-lines: 2
// a t (a/2)^2 (covers) + 2 t a^3 / 12 (side walls) + 2 a t^3 / 12 (the covers' own plate bending, D = E t^3 / 12 with
// nu = 0) + 4 A_c (a/2)^2. The shells (QM6 membrane: exact for in-plane bending of rectangles; MITC4 plate) and rods
// with their geometric stiffness (shell membrane resultants N_y, rod N / L) must give the
// shear-corrected load; local wall buckling (k = 4: sigma = 4 pi^2 E (t/a)^2 / 12 = 8.2e-3 E)
// is 7 times above the global stress (1.1e-3 E). Tolerance 0.1 %: a sixth of the shear
// correction (P_e / (G A_s) = 0.6 %), so the test tells Euler from Timoshenko; the 40-bay mesh's error on a
// half-wave of 2 L = 40 m is O((h / 2L)^2) ~ 2e-4; the clamp's warping restraint (all root
// nodes clamped) stiffens by O((a / L)^2 E / G) ~ 5e-3 of the shear correction.
TEST(DetailedPreload, BoxColumnEulerBucklingLoad) {
  const BoxColumn b;
  const double h = 0.5 * b.a;
  const double I = 2.0 * b.a * b.t * h * h + 2.0 * b.t * b.a * b.a * b.a / 12.0 + 2.0 * b.a * b.t * b.t * b.t / 12.0 +
                   4.0 * b.area_rod * h * h;
  const double pi = std::numbers::pi;
  const double p_euler = pi * pi * b.E * I / (4.0 * b.length * b.length);
  // Shear flow per unit V (c = 1 / I), symmetric about the covers' middle: half-covers
  // q = c t h x (x in [0, h]); webs q = Q + c t (h^2 - z^2) / 2, Q = c (t h^2 + A_c h).
  const double c = 1.0 / I, Q = c * (b.t * h * h + b.area_rod * h);
  const double covers = 4.0 * c * c * b.t * h * h * h * h * h / 3.0;  // 4 int_0^h (c t h x)^2 / t dx
  const double web = Q * Q * b.a / b.t + Q * c * b.a * b.a * b.a / 6.0 + c * c * b.t * std::pow(b.a, 5) / 120.0;
  const double inv_GAs = (covers + 2.0 * web) / (0.5 * b.E);
  const double p_timoshenko = p_euler / (1.0 + p_euler * inv_GAs);
  const structure::AssembledModel am(box_column(b));
  structure::BucklingOptions bo;
  bo.form = structure::GeometricStiffnessForm::kStandard;
  bo.n_modes = 2;
  const structure::BucklingResult r = structure::solve_buckling(am, am.model().load_case("compression"), bo);
  ASSERT_EQ(r.status, brace::Status::kSuccess) << r.message;
  const double p_fe = r.load_factors[0] * 1e6, p_fe2 = r.load_factors[1] * 1e6;
  std::printf(
      "box column: I = %.10g m^4, G A_s = %.10g N; P_e = %.10g N, P_e / (G A_s) = %.4g, Timoshenko %.10g N\n"
      "  shells + rods: P_1 = %.10g N (%+.4f %% vs Timoshenko, %+.4f %% vs Euler), P_2 = %.10g N (the other "
      "plane)\n",
      I, 1.0 / inv_GAs, p_euler, p_euler * inv_GAs, p_timoshenko, p_fe, 100.0 * (p_fe / p_timoshenko - 1.0),
      100.0 * (p_fe / p_euler - 1.0), p_fe2);
  EXPECT_NEAR(p_fe / p_timoshenko, 1.0, 1e-3);
  EXPECT_NEAR(p_fe2 / p_fe, 1.0, 1e-3);  // the square: both planes
}

namespace {

// ---------------------------------------------------------------------------------------
// 2. The strut-braced wing: the beam model, its 1 g trim, the detailed model and its preload.

const SbwConfiguration& reference() { return brace::test::sbw_reference(); }
const SbwModel& beam_model() { return brace::test::sbw_beam_model(); }
const DetailedBoxModel& box_model() { return brace::test::sbw_box_model(); }
const structure::AssembledModel& beam_assembled() {
  static const structure::AssembledModel a(beam_model().model);
  return a;
}
const structure::AssembledModel& box_assembled() {
  static const structure::AssembledModel a(box_model().model);
  return a;
}

// The trim of the reference analysis (reference_analysis.cpp, step 2): 1 g, cruise M 0.85 at
// the configuration's cruise altitude, linear VLM, P(x) Kg iterated, strut slack below SLF.
const aeroelastic::TrimResult& beam_trim() {
  static const aeroelastic::TrimResult t = [] {
    const SbwConfiguration& c = reference();
    const SbwModel& b = beam_model();
    const auto cruise = aeroelastic::standard_atmosphere(aeroelastic::GeometricAltitude{c.cruise_altitude});
    brace::aero::VlmOptions vo;
    vo.mach = c.cruise_mach;
    vo.theory = brace::aero::VlmOptions::Theory::kLinear;
    const brace::aero::VortexLattice vlm(b.mesh, vo);
    const auto transfer = aeroelastic::build_spline_transfer(b.mesh, b.model, {}, b.splines);
    aeroelastic::TrimOptions to;
    to.load_factor = 1.0;
    to.weight = c.gross_weight;
    to.density = cruise.density;
    to.velocity = c.cruise_mach * cruise.speed_of_sound;
    to.half_model = true;
    to.strut_elements = b.strut_elements;
    to.slack_load_factor = c.slack_load_factor;
    to.geometric_stiffness = c.compressive_force;
    return aeroelastic::solve_trim(beam_assembled(), vlm, transfer, to);
  }();
  return t;
}

const brace::sbw::DetailedPreload& preload() {
  static const brace::sbw::DetailedPreload p = brace::sbw::detailed_preload(box_model(), beam_model(), beam_trim());
  return p;
}

/// Spanwise (axial) force of bay k of the box: rods + shells' N along the span times their
/// width, from element-centre resultants [N], tension positive.
double box_bay_axial(const DetailedBoxModel& x, const structure::AssembledModel& am, const structure::Prestress& p,
                     int k) {
  const int per_bay = static_cast<int>(x.stations.front().nodes.size());
  const Eigen::Vector3d d = x.section_frame.col(1);
  double n = 0.0;
  for (int r = 0; r < 8; ++r) n += p.rod_axial[8 * k + r];
  for (int j = 0; j < per_bay; ++j) {
    const auto s = static_cast<std::size_t>(per_bay * k + j);
    const auto& g = am.shells()[s].geometry;
    // element x runs along the perimeter (node 1 -> 2), y = z x x along +-d
    const double width = 0.5 * ((g.xy[1] - g.xy[0]).norm() + (g.xy[2] - g.xy[3]).norm());
    // traction on the cut along element x: N_xy e_x + N_y e_y per length; its part along the
    // span (e_y is tilted from d by the taper, a few degrees)
    const Eigen::Vector3d ex = g.rotation.row(0).transpose(), ey = g.rotation.row(1).transpose();
    EXPECT_GT(std::abs(ey.dot(d)), 0.99);
    const double sign = ey.dot(d) > 0.0 ? 1.0 : -1.0;
    n += sign * width * (p.shell_membrane[s].z() * ex.dot(d) + p.shell_membrane[s].y() * ey.dot(d));
  }
  return n;
}

}  // namespace

// The preload's statics. Asserted: (1) the strut load taken from the trimmed offset beam is
// the one the beam model's wing carries: the beam wing alone (strut removed, its nodes held)
// under the trim's own loads plus that load reproduces the trim's wing deflection (to 1e-6:
// the trim stops when x changes by < 1e-9 per iteration); (2) the detailed static solution
// balances the applied loads (force and moment resultants) to 1e-8 and the rib masters'
// fictitious supports carry nothing (1e-8 of the applied force); (3) the box's spanwise force
// in the inboard bays equals the beam's wing axial force to 1 %: between the clamp and the
// junction the loads have no spanwise component, so that force is the strut's spanwise pull in
// both (statics); element-centre resultants are exact for the stress varying linearly across
// each flat wall; 1 % for the rest (shear lag); (4) the vertical load resultant of the two
// models to 0.5 %: the aerodynamic part is the same by virtual work (both wing splines
// reproduce a rigid translation), the inertia part differs by the box mass (0.05 %, and at
// most the 0.5 % of the mass test).
TEST(DetailedPreload, StaticsOfThePreload) {
  const aeroelastic::TrimResult& tr = beam_trim();
  ASSERT_EQ(tr.status, brace::Status::kSuccess) << tr.message;
  const SbwModel& b = beam_model();
  const DetailedBoxModel& x = box_model();
  std::printf("beam trim at 1 g: %s\n", tr.report().c_str());
  const auto& p = preload();
  ASSERT_EQ(p.status, brace::Status::kSuccess) << p.message;
  std::printf("%s\n", p.report().c_str());

  // (1) The beam wing alone under the trim's loads + the strut load.
  {
    structure::Model wm = b.model;
    std::vector<structure::NodeId> strut_side;
    for (const auto* l : {&b.strut_nodes, &b.offset_nodes})
      for (const auto& id : *l)
        if (id != b.junction_wing && id != b.junction_attachment) strut_side.push_back(id);
    auto is_strut_side = [&](structure::NodeId id) {
      return std::find(strut_side.begin(), strut_side.end(), id) != strut_side.end();
    };
    std::erase_if(wm.beams, [&](const structure::BeamElement& e) {
      return std::find(b.strut_elements.begin(), b.strut_elements.end(), e.id) != b.strut_elements.end() ||
             std::find(b.offset_elements.begin(), b.offset_elements.end(), e.id) != b.offset_elements.end();
    });
    std::erase_if(wm.supports, [&](const structure::Support& s) { return is_strut_side(s.node); });
    for (const auto& id : strut_side)
      wm.supports.push_back({id, structure::DofSet{true, true, true, true, true, true}});
    wm.reindex();
    const structure::AssembledModel wa(wm);
    const auto& ab = beam_assembled();
    Eigen::VectorXd ez = Eigen::VectorXd::Zero(ab.n_full());
    for (std::size_t i = 0; i < b.model.nodes.size(); ++i)
      ez.segment<3>(6 * static_cast<Eigen::Index>(i)) = b.model.nodes[i].frame.transpose() * Eigen::Vector3d::UnitZ();
    const auto transfer = aeroelastic::build_spline_transfer(b.mesh, b.model, {}, b.splines);
    Eigen::VectorXd f = -9.80665 * (ab.mass() * ez) + transfer.loads_from_force_points(tr.panel_normal_force);
    for (const auto& id : strut_side) f.segment<6>(6 * b.model.node_index(id, "test")).setZero();
    const int ia = b.model.node_index(b.junction_attachment, "test");
    const Eigen::Matrix3d& fr = b.model.nodes[static_cast<std::size_t>(ia)].frame;
    f.segment<3>(6 * ia) += fr.transpose() * p.strut_load.head<3>();
    f.segment<3>(6 * ia + 3) += fr.transpose() * p.strut_load.tail<3>();
    // K + Kg(N) of the wing elements (the trim's equilibrium includes its P Kg)
    Eigen::VectorXd axial = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(wm.beams.size()));
    for (std::size_t e = 0; e < wm.beams.size(); ++e)
      axial[static_cast<Eigen::Index>(e)] = tr.axial_force[b.model.beam_index(wm.beams[e].id, "test")];
    const structure::SparseMatrix k = wa.reduce(wa.stiffness() + wa.geometric_stiffness(axial));
    const Eigen::SimplicialLDLT<structure::SparseMatrix> ldlt(k);
    const Eigen::VectorXd u = wa.reduction() * ldlt.solve(Eigen::VectorXd(wa.reduction().transpose() * f));
    double num = 0.0, den = 0.0;
    for (const auto& id : b.wing_nodes) {
      const int i = b.model.node_index(id, "test");
      num = std::max(num, (u.segment<6>(6 * i) - tr.displacement.segment<6>(6 * i)).cwiseAbs().maxCoeff());
      den = std::max(den, tr.displacement.segment<6>(6 * i).cwiseAbs().maxCoeff());
    }
    std::printf("strut load on the wing at node %d: F = [%.10g %.10g %.10g] N, M = [%.10g %.10g %.10g] N m\n",
                b.junction_attachment.value, p.strut_load[0], p.strut_load[1], p.strut_load[2], p.strut_load[3],
                p.strut_load[4], p.strut_load[5]);
    std::printf("beam wing alone under the trim loads + the strut load vs the trim: max |du| / max |u| = %.3e\n",
                num / den);
    EXPECT_LT(num / den, 1e-6);
  }

  // (2) Balance and the fictitious supports.
  std::printf("detailed static: residual %.3e, balance %.3e, rib-master supports %.3e N (applied |F| %.10g N)\n",
              p.residual_norm, p.balance_error, p.rib_support_reaction, p.applied_resultant.head<3>().norm());
  EXPECT_LT(p.balance_error, 1e-8);
  EXPECT_LT(p.rib_support_reaction, 1e-8 * p.applied_resultant.head<3>().norm());

  // (3) The spanwise force bay by bay, beside the beam's wing element axial force.
  std::printf(" bay   box axial [N]      beam axial [N]     diff %%\n");
  for (int k = 0; k < x.junction_station; k += 4) {
    const double nb = box_bay_axial(x, box_assembled(), p.prestress, k);
    const double nw = tr.axial_force[b.model.beam_index(b.wing_elements[static_cast<std::size_t>(k)], "test")];
    std::printf(" %3d  %.10g  %.10g  %+.4f\n", k, nb, nw, 100.0 * (nb / nw - 1.0));
    EXPECT_NEAR(nb / nw, 1.0, 1e-2) << "bay " << k;
  }
  // Deflection at the junction and the tip: the box's section motion beside the beam's node.
  const Eigen::MatrixXd axis = brace::sbw::station_axis_motion(x, p.displacement);
  for (const int k : {x.junction_station, static_cast<int>(x.stations.size()) - 1}) {
    const int i = b.model.node_index(b.wing_nodes[static_cast<std::size_t>(k)], "test");
    const Eigen::Vector3d ub = b.model.nodes[static_cast<std::size_t>(i)].frame * tr.displacement.segment<3>(6 * i);
    const double twist_b = x.section_frame.col(1).dot(b.model.nodes[static_cast<std::size_t>(i)].frame *
                                                      tr.displacement.segment<3>(6 * i + 3));
    const double twist_x = x.section_frame.col(1).dot(Eigen::Vector3d(axis.block(3, k, 3, 1)));
    std::printf("station %2d: w box %.10g m, beam %.10g m (%+.3f %%); twist box %.6g, beam %.6g mrad\n", k, axis(2, k),
                ub.z(), 100.0 * (axis(2, k) / ub.z() - 1.0), 1e3 * twist_x, 1e3 * twist_b);
  }
  // (4) The vertical resultant of the two models' loads on the wing.
  {
    const auto& ab = beam_assembled();
    Eigen::VectorXd ez = Eigen::VectorXd::Zero(ab.n_full());
    for (std::size_t i = 0; i < b.model.nodes.size(); ++i)
      ez.segment<3>(6 * static_cast<Eigen::Index>(i)) = b.model.nodes[i].frame.transpose() * Eigen::Vector3d::UnitZ();
    const auto transfer = aeroelastic::build_spline_transfer(b.mesh, b.model, {}, b.splines);
    const Eigen::VectorXd fa = transfer.loads_from_force_points(tr.panel_normal_force);
    const Eigen::VectorXd fg = -9.80665 * (ab.mass() * ez);
    double fz = 0.0, fz_aero = 0.0;
    for (const auto& id : b.wing_nodes) {
      const int i = b.model.node_index(id, "test");
      const Eigen::Matrix3d& fr = b.model.nodes[static_cast<std::size_t>(i)].frame;
      fz += (fr * (fa + fg).segment<3>(6 * i)).z();
      fz_aero += (fr * fa.segment<3>(6 * i)).z();
    }
    if (b.junction_attachment != b.junction_wing) {
      const int i = b.model.node_index(b.junction_attachment, "test");
      fz += (b.model.nodes[static_cast<std::size_t>(i)].frame * (fa + fg).segment<3>(6 * i)).z();
    }
    fz += p.strut_load[2];
    std::printf("vertical load on the wing: beam %.10g N (aerodynamic %.10g N), detailed %.10g N (%+.4f %%)\n", fz,
                fz_aero, p.applied_resultant[2], 100.0 * (p.applied_resultant[2] / fz - 1.0));
    EXPECT_NEAR(p.applied_resultant[2] / fz, 1.0, 5e-3);
  }
}

namespace {

// ---------------------------------------------------------------------------------------
// 3. Modes (Table 5.3) and flutter (Table 5.4) with and without P Kg.

const structure::ModesResult& beam_modes(bool preloaded) {
  static const structure::ModesResult plain = brace::sbw::preloaded_modes(beam_assembled(), Eigen::VectorXd(), 10);
  static const structure::ModesResult pre = brace::sbw::preloaded_modes(beam_assembled(), beam_trim().axial_force, 10);
  return preloaded ? pre : plain;
}
const structure::ModesResult& box_modes(bool preloaded) {
  static const structure::ModesResult plain = brace::sbw::prestressed_modes(box_assembled(), {}, 10);
  static const structure::ModesResult pre = brace::sbw::prestressed_modes(box_assembled(), preload().prestress, 10);
  return preloaded ? pre : plain;
}

/// Axis motion (translation, twist x c_n / 2) at the box stations but the clamp, as in
/// test_detailed_box.cpp: the beam's nodes, the box's least-squares section motion.
Eigen::MatrixXd beam_axis_vectors(const structure::ModesResult& r) {
  return brace::test::beam_axis_vectors(beam_model(), box_model(), r);
}
Eigen::MatrixXd box_axis_vectors(const structure::ModesResult& r) { return brace::test::box_axis_vectors(box_model(), r); }
using brace::test::mac;

/// The a priori shear-flexibility estimate of the detailed model's frequency ratio for beam
/// mode j: the Euler-Bernoulli beam mode's shear forces V_y, V_z (element end forces k_e u_e)
/// strain the box's walls, U_s = sum L_e (V_z^2 / (G A_z) + V_y^2 / (G A_y)) / 2 with the
/// walls' projected shear areas A_z = sum t dz^2 / L, A_y = sum t dx^2 / L (station means),
/// against the bending energy U_b = omega^2 / 2 (mass-normalised); the same forces through a
/// series compliance: f_detailed / f_beam = 1 / sqrt(1 + U_s / U_b) (Rayleigh; Timoshenko's
/// shear correction in energy form).
double shear_estimate(int j) {
  const SbwModel& b = beam_model();
  const DetailedBoxModel& x = box_model();
  const auto& am = beam_assembled();
  const auto& r = beam_modes(false);
  const double G = reference().wing_material.shear_modulus;
  auto areas = [&](const brace::sbw::DetailedStation& st) {
    double az = 0.0, ay = 0.0;
    for (const auto& w : st.section.section.walls) {
      const Eigen::Vector2d dl = w.end - w.start;
      az += w.thickness * dl.y() * dl.y() / dl.norm();
      ay += w.thickness * dl.x() * dl.x() / dl.norm();
    }
    return Eigen::Vector2d(ay, az);
  };
  double us = 0.0;
  for (std::size_t k = 0; k < b.wing_elements.size(); ++k) {
    const auto e = static_cast<std::size_t>(b.model.beam_index(b.wing_elements[k], "test"));
    const auto& el = am.elements()[e];
    structure::Vector12 ue;
    ue << r.shapes.block(6 * el.node_a, j, 6, 1), r.shapes.block(6 * el.node_b, j, 6, 1);
    const structure::Vector12 fl = el.k_local * (el.to_local * ue);
    const double vy = 0.5 * (fl[7] - fl[1]), vz = 0.5 * (fl[8] - fl[2]);
    const Eigen::Vector2d a = 0.5 * (areas(x.stations[k]) + areas(x.stations[k + 1]));
    us += 0.5 * el.length * (vz * vz / (G * a.y()) + vy * vy / (G * a.x()));
  }
  const double ub = 0.5 * r.omega_squared[j];
  return 1.0 / std::sqrt(1.0 + us / ub);
}

struct FlutterPoint {
  double speed = 0.0, frequency = 0.0;
  int mode = -1;
};

FlutterPoint flutter(const structure::ModesResult& modes, const aeroelastic::SplineTransfer& transfer) {
  const SbwModel& b = beam_model();
  const double mach = 0.94;
  const double rho = aeroelastic::standard_atmosphere(aeroelastic::GeometricAltitude{0.0}).density;
  const double semichord = 0.5 * brace::geometry::planform_reference(b.mesh).chord;
  static const std::vector<double> ks = {0.0,  0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.13,
                                         0.16, 0.2,  0.25, 0.3,  0.4,  0.6,  0.9, 1.2};
  static const auto aic = [&] {
    brace::aero::DlmOptions dlm;
    dlm.mach = mach;
    dlm.reference_semichord = semichord;
    return brace::aero::doublet_lattice_aic_set(b.mesh, ks, dlm);
  }();
  aeroelastic::FlutterOptions fo;
  fo.method = aeroelastic::FlutterMethod::kPK;
  for (double v = 40.0; v <= 500.0 + 1e-9; v += 4.0) fo.velocities.push_back(v);
  fo.densities = {rho};
  const auto mm = aeroelastic::modal_model_from_modes(modes, transfer);
  const auto gaf = aeroelastic::generalized_aerodynamic_forces(mm.shapes, b.mesh, aic, ks, mach, semichord);
  const auto pk = aeroelastic::solve_flutter(mm.structure, gaf, fo);
  FlutterPoint out;
  if (const auto* f = pk.first_flutter()) {
    out.speed = f->velocity;
    out.frequency = f->frequency_hz;
    out.mode = pk.branches[f->branch].mode + 1;
  }
  return out;
}

}  // namespace

// Table 5.3 and Table 5.4 side by side (seed Sec. 5.5-5.6 and Table 2.2). Asserted (physics
// that must hold, not the seed's numbers):
//  - without preload, each detailed frequency within the a priori shear-flexibility estimate
//    of the beam's: 1 - f_x / f_b <= 2 (1 - r_j) + 1 % and >= -1 % (r_j = shear_estimate: the
//    detailed model adds shear strain the beam lacks; factor 2 for the projected-area
//    idealisation of the shear flow and shear lag, 1 % for the mesh (0.2 %, MeshAndPoisson
//    Sensitivity) and the stiffening the box has and the beam does not (the walls' own plate
//    bending, the rigid junction rib));
//  - the preload moves the first three frequencies the same way in both models (the strut in
//    tension stiffens, the compressed inner wing softens; the same forces in both).
TEST(DetailedPreload, Tables53And54WithAndWithoutPreload) {
  ASSERT_EQ(preload().status, brace::Status::kSuccess) << preload().message;
  const auto& b0 = beam_modes(false);
  const auto& b1 = beam_modes(true);
  const auto& x0 = box_modes(false);
  const auto& x1 = box_modes(true);
  for (const auto* r : {&b0, &b1, &x0, &x1}) ASSERT_EQ(r->status, brace::Status::kSuccess) << r->message;
  const Eigen::MatrixXd vb0 = beam_axis_vectors(b0), vb1 = beam_axis_vectors(b1);
  const Eigen::MatrixXd vx0 = box_axis_vectors(x0), vx1 = box_axis_vectors(x1);
  const double seed_beam[7] = {2.233, 3.073, 3.720, 4.784, 6.656, 8.538, 9.170};
  const double seed_detailed[10] = {2.33, 2.97, 3.74, 4.37, 6.76, 7.71, 9.09, 10.79, 12.24, 15.30};
  std::printf(
      "Table 5.3 side by side [Hz]: seed beam (Table 5.3) | seed detailed NASTRAN (Table 2.2) (seed d/b %%) || ours "
      "without P Kg: beam, detailed, d/b %%, MAC, shear estimate %% || ours with the 1 g P Kg: beam, detailed, d/b %%, "
      "MAC || P Kg effect beam %%, detailed %%\n");
  for (int i = 0; i < 10; ++i) {
    const double est = shear_estimate(i);
    const double d0 = x0.frequency_hz[i] / b0.frequency_hz[i], d1 = x1.frequency_hz[i] / b1.frequency_hz[i];
    std::printf(
        "%2d  %6.3f | %5.2f (%+6.2f) || %.10g  %.10g  %+7.3f  %.4f  %+6.2f || %.10g  %.10g  %+7.3f  %.4f || %+7.3f  "
        "%+7.3f\n",
        i + 1, i < 7 ? seed_beam[i] : 0.0, seed_detailed[i],
        i < 7 ? 100.0 * (seed_detailed[i] / seed_beam[i] - 1.0) : 0.0, b0.frequency_hz[i], x0.frequency_hz[i],
        100.0 * (d0 - 1.0), mac(vb0.col(i), vx0.col(i)), 100.0 * (est - 1.0), b1.frequency_hz[i], x1.frequency_hz[i],
        100.0 * (d1 - 1.0), mac(vb1.col(i), vx1.col(i)), 100.0 * (b1.frequency_hz[i] / b0.frequency_hz[i] - 1.0),
        100.0 * (x1.frequency_hz[i] / x0.frequency_hz[i] - 1.0));
    EXPECT_LE(1.0 - d0, 2.0 * (1.0 - est) + 0.01) << "mode " << i + 1;
    EXPECT_GE(1.0 - d0, -0.01) << "mode " << i + 1;
  }
  for (int i = 0; i < 3; ++i) {
    const double eb = b1.frequency_hz[i] - b0.frequency_hz[i], ex = x1.frequency_hz[i] - x0.frequency_hz[i];
    EXPECT_GT(eb * ex, 0.0) << "mode " << i + 1 << ": beam " << eb << " Hz, detailed " << ex << " Hz";
  }
  {
    // Sensitivity: the wing loads on the upper skin (surface spline) instead of the rib masters.
    brace::sbw::DetailedPreloadOptions o;
    o.wing_loads = brace::sbw::DetailedPreloadOptions::WingLoads::kUpperSkin;
    const auto pu = brace::sbw::detailed_preload(box_model(), beam_model(), beam_trim(), o);
    ASSERT_EQ(pu.status, brace::Status::kSuccess) << pu.message;
    const auto xu = brace::sbw::prestressed_modes(box_assembled(), pu.prestress, 10);
    std::printf("preload with the wing loads on the upper skin: balance %.3e; f1..f4 %.10g %.10g %.10g %.10g Hz\n",
                pu.balance_error, xu.frequency_hz[0], xu.frequency_hz[1], xu.frequency_hz[2], xu.frequency_hz[3]);
  }

  // Table 5.4: PK at M 0.94, sea level, g = 0, 10 modes, the same DLM mesh and Q(k) inputs as
  // test_detailed_box.cpp (FlutterOfBothWithoutPreload).
  const SbwModel& b = beam_model();
  const DetailedBoxModel& x = box_model();
  std::vector<aeroelastic::BeamSpline> box_beam_splines = x.beam_splines;
  box_beam_splines.insert(box_beam_splines.begin(), x.wing_beam_spline);
  const auto t_beam = aeroelastic::build_spline_transfer(b.mesh, b.model, {}, b.splines);
  const auto t_ribs = aeroelastic::build_spline_transfer(x.mesh, x.model, {}, box_beam_splines);
  const auto t_skin = aeroelastic::build_spline_transfer(x.mesh, x.model, x.surface_splines, x.beam_splines);
  struct Row {
    const char* name;
    FlutterPoint without, with;
  };
  Row rows[3] = {{"beam (SPLINE2 on the axis)", flutter(b0, t_beam), flutter(b1, t_beam)},
                 {"detailed (SPLINE2 on the rib masters)", flutter(x0, t_ribs), flutter(x1, t_ribs)},
                 {"detailed (SPLINE1 on the upper skin)", flutter(x0, t_skin), flutter(x1, t_skin)}};
  std::printf("Table 5.4 side by side (PK, M 0.94, sea level): without P Kg | with the 1 g P Kg | change\n");
  for (const auto& r : rows)
    std::printf(
        "  %-38s %.10g m/s = %.8g ft/s, %.5g Hz, mode %d | %.10g m/s = %.8g ft/s, %.5g Hz, mode %d | %+.3f %%\n",
        r.name, r.without.speed, r.without.speed / 0.3048, r.without.frequency, r.without.mode, r.with.speed,
        r.with.speed / 0.3048, r.with.frequency, r.with.mode,
        r.without.speed > 0 && r.with.speed > 0 ? 100.0 * (r.with.speed / r.without.speed - 1.0) : 0.0);
  for (int c = 1; c < 3; ++c)
    std::printf("  %s / beam: without %+.3f %%, with %+.3f %%\n", rows[c].name,
                100.0 * (rows[c].without.speed / rows[0].without.speed - 1.0),
                100.0 * (rows[c].with.speed / rows[0].with.speed - 1.0));
  std::printf(
      "  seed Table 5.4: beam, DLM + K-method, with P Kg 834.6 ft/s, 3.859 Hz; detailed, ZONA6 + g-method, without "
      "873.2 ft/s, 3.109 Hz (%+.2f %%); detailed, NASTRAN PK, without 902.0 ft/s, 3.93 Hz (%+.2f %%)\n",
      100.0 * (873.2 / 834.6 - 1.0), 100.0 * (902.0 / 834.6 - 1.0));
  std::printf(
      "  reference analysis (docs/sbw-reference.md Sec. 5, Mach matched): beam 330.3 m/s without, 320.2 with\n");
  for (const auto& r : rows) {
    EXPECT_GT(r.without.speed, 0.0) << r.name;
    EXPECT_GT(r.with.speed, 0.0) << r.name;
  }
}
