#include "brace/sbw/generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "brace/core/error.hpp"

namespace brace::sbw {
namespace {

constexpr int kWingBase = 1000, kArmNode = 2001, kOffsetBase = 3000, kStrutBase = 4000;

/// Section frame (x aft, z up) -> element axes (local y aft, local z = x cross y); see the header.
const Eigen::Vector2d kEy(1.0, 0.0), kEz(0.0, -1.0);

structure::BeamProperties to_structure(const section::BeamSectionPolynomials& b, double stiffness_factor = 1.0) {
  structure::BeamProperties p;
  p.EA = stiffness_factor * b.EA;
  p.GJ = stiffness_factor * b.GJ;
  p.EI_yy = stiffness_factor * b.EI_yy;
  p.EI_zz = stiffness_factor * b.EI_zz;
  p.EI_yz = stiffness_factor * b.EI_yz;
  p.mass = b.mass;
  p.mass_inertia_cg = b.mass_inertia_cg;
  p.cg_y = b.cg_y;
  p.cg_z = b.cg_z;
  p.rotary_yy = b.rotary_yy;
  p.rotary_zz = b.rotary_zz;
  p.polar_radius_sq = b.polar_radius_sq;
  p.centroid_y = b.centroid_y;
  p.centroid_z = b.centroid_z;
  return p;
}

/// Normal-section chord of a streamwise chord c for a unit axis direction d.
double normal_chord(double c, const Eigen::Vector3d& d) { return c * std::sqrt(1.0 - d.x() * d.x()); }

section::EquivalentHexagonalOptions box_options(const section::HexagonalBoxLayout& layout,
                                                const section::AreaRatioTable& ratios, const section::Material& m) {
  section::EquivalentHexagonalOptions o;
  o.layout = layout;
  o.ratios = ratios;
  o.materials = section::uniform_materials(m);
  o.reference = m;
  return o;
}

/// The wing's unit axis direction for the line at chord fraction f.
Eigen::Vector3d wing_axis_direction(const SbwConfiguration& c, double f) {
  return Eigen::Vector3d(std::tan(c.sweep(f)), 1.0, std::tan(c.dihedral)).normalized();
}

struct WingTable {
  section::HexagonalWingTable table;
  std::vector<section::WingStation> stations;
  std::vector<double> y;
  std::vector<double> normal_chords;
};

/// Stations uniform in y from the clamp to the tip, sections normal to the axis direction d.
WingTable wing_table(const SbwConfiguration& c, const Eigen::Vector3d& d, int n) {
  WingTable w;
  const double y0 = c.wing_root_y, b = c.half_span;
  const auto opt = box_options(c.wing_box, c.wing_area_ratios, c.wing_material);
  std::vector<double> fuel_weight;
  for (int i = 0; i < n; ++i) {
    const double y = y0 + (b - y0) * i / (n - 1);
    const double cs = c.chord(y), cn = normal_chord(cs, d);
    w.y.push_back(y);
    w.normal_chords.push_back(cn);
    w.stations.push_back({(y - y0) / d.y(), cn, c.thickness_ratio(y) * cs / cn});
    const bool fuel = y / b <= c.fuel_outboard_eta + 1e-12;
    fuel_weight.push_back(fuel ? (c.wing_box.rear_spar - c.wing_box.front_spar) * cn * c.thickness_ratio(y) * cs : 0.0);
  }
  double fuel_integral = 0.0;
  for (int i = 1; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    fuel_integral += 0.5 * (w.stations[k].y - w.stations[k - 1].y) * (fuel_weight[k] + fuel_weight[k - 1]);
  }
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double cn = w.normal_chords[k];
    std::vector<section::PointMass> ns;
    if (c.nonstructural_areal_density > 0.0) {
      // Centred at nonstructural_chord_position (0.5: spread uniformly over the chord), polar
      // inertia about its centre m (r c)^2 (r = 1/sqrt(12): a uniform spread).
      const double m = c.nonstructural_areal_density * cn;
      const double rc = c.nonstructural_radius_of_gyration * cn;
      ns.push_back({"non-structural", Eigen::Vector2d(c.nonstructural_chord_position * cn, 0.0), m, m * rc * rc});
    }
    if (c.fuel_mass > 0.0 && fuel_weight[k] > 0.0) {
      const double m = c.fuel_mass * fuel_weight[k] / fuel_integral;
      ns.push_back({"fuel", Eigen::Vector2d(0.5 * (c.wing_box.front_spar + c.wing_box.rear_spar) * cn, 0.0), m, 0.0});
    }
    const double eta_ratio = (w.y[k] - y0) / (b - y0);
    w.table.stations.push_back(section::equivalent_hexagonal_section(
        w.stations[k], eta_ratio, c.wing_skin.at(w.y[k] / b), section::EhmProcedure::kProcedure3, opt, ns));
    w.table.table.y.push_back(w.stations[k].y);
    w.table.table.sections.push_back(w.table.stations.back().properties);
  }
  return w;
}

/// Mean and max deviation of the shear-centre chord fractions of a table.
std::pair<double, double> shear_centre_fraction(const WingTable& w) {
  double sum = 0.0;
  for (std::size_t k = 0; k < w.y.size(); ++k) sum += w.table.table.sections[k].shear_centre.x() / w.normal_chords[k];
  const double mean = sum / static_cast<double>(w.y.size());
  double dev = 0.0;
  for (std::size_t k = 0; k < w.y.size(); ++k)
    dev = std::max(dev, std::abs(w.table.table.sections[k].shear_centre.x() / w.normal_chords[k] - mean));
  return {mean, dev};
}

structure::NodeId add_node(structure::Model& m, int id, const Eigen::Vector3d& p) {
  m.nodes.push_back({structure::NodeId{id}, p, Eigen::Matrix3d::Identity()});
  return structure::NodeId{id};
}

double element_mass(const structure::BeamProperties& p, double length) { return p.mass.integrate(0.0, 1.0) * length; }

void check_fit(const section::ElementPolynomials& e, const std::string& what) {
  if (e.status != Status::kSuccess)
    throw ArgumentError("build_sbw_model: " + what + ": " + e.message +
                        " (use more section stations or a lower polynomial degree)");
}

}  // namespace

void GeneratorOptions::validate() const {
  auto at_least = [](int v, int lo, const std::string& name) {
    if (v < lo)
      throw ArgumentError("GeneratorOptions." + name + " = " + std::to_string(v) +
                          ": must be >= " + std::to_string(lo));
  };
  at_least(wing_elements_inboard, 1, "wing_elements_inboard");
  at_least(wing_elements_outboard, 1, "wing_elements_outboard");
  at_least(strut_elements, 1, "strut_elements");
  at_least(offset_elements, 1, "offset_elements");
  at_least(section_stations, 3, "section_stations");
  at_least(polynomial_degree, 0, "polynomial_degree");
  if (polynomial_degree > 8)
    throw ArgumentError("GeneratorOptions.polynomial_degree = " + std::to_string(polynomial_degree) + ": must be <= 8");
  at_least(wing_chordwise_boxes, 1, "wing_chordwise_boxes");
  at_least(wing_spanwise_boxes_inboard, 1, "wing_spanwise_boxes_inboard");
  at_least(wing_spanwise_boxes_outboard, 1, "wing_spanwise_boxes_outboard");
  at_least(strut_chordwise_boxes, 1, "strut_chordwise_boxes");
  at_least(strut_spanwise_boxes, 1, "strut_spanwise_boxes");
}

std::vector<aeroelastic::BeamSpline> SbwModel::splines_for(const geometry::Mesh& panels) const {
  const bool has_strut = !strut_nodes.empty();
  const int n_surface = has_strut ? 2 : 1;
  std::vector<aeroelastic::BeamSpline> out(static_cast<std::size_t>(n_surface));
  out[0].name = "wing";
  out[0].nodes = wing_nodes;
  const auto& nodes = model.nodes;
  auto position = [&](structure::NodeId id) -> Eigen::Vector3d {
    for (const auto& n : nodes)
      if (n.id == id) return n.position;
    throw ArgumentError("SbwModel::splines_for: node " + std::to_string(id.value) + " is not in the model");
  };
  out[0].axis_point = position(wing_root);
  out[0].axis_direction = (position(tip) - position(wing_root)).normalized();
  if (has_strut) {
    out[1].name = "strut";
    out[1].nodes = strut_nodes;
    out[1].axis_point = position(strut_root);
    out[1].axis_direction = (position(junction_strut) - position(strut_root)).normalized();
  }
  for (int i = 0; i < panels.n_panel(); ++i) {
    const int s = panels.panels[static_cast<std::size_t>(i)].surface;
    if (s < 0 || s >= n_surface)
      throw ArgumentError("SbwModel::splines_for: panel " + std::to_string(i) + " belongs to surface " +
                          std::to_string(s) + ", the model has " + std::to_string(n_surface) + " (0 wing, 1 strut)");
    out[static_cast<std::size_t>(s)].panels.push_back(i);
  }
  for (const auto& sp : out)
    if (sp.panels.empty()) throw ArgumentError("SbwModel::splines_for: surface '" + sp.name + "' has no panels");
  return out;
}

std::string SbwModel::report() const {
  std::ostringstream s;
  s.precision(6);
  s << "SBW model: " << model.nodes.size() << " nodes, " << model.beams.size() << " beams (wing "
    << wing_elements.size() << ", offset " << offset_elements.size() << ", strut " << strut_elements.size() << "), "
    << mesh.n_panel() << " boxes\n";
  s << "  elastic axis at " << elastic_axis_fraction << " c (shear centres within +-" << max_shear_centre_deviation
    << " c), sweep " << elastic_axis_sweep * 180.0 / std::numbers::pi << " deg, length " << elastic_axis_length
    << " m\n";
  if (!strut_nodes.empty())
    s << "  strut: length " << strut.length << " m, plan sweep " << strut.plan_sweep * 180.0 / std::numbers::pi
      << " deg, dihedral " << strut.dihedral * 180.0 / std::numbers::pi << " deg, angle to wing "
      << strut.angle_to_wing * 180.0 / std::numbers::pi << " deg, axis at " << strut_axis_fraction << " c\n";
  s << "  mass [kg]: wing " << wing_mass << " (box " << wing_structural_mass << "), offset " << offset_mass
    << ", strut " << strut_mass << ", point " << point_mass << ", total " << total_mass() << "; W/2 = " << half_weight
    << " N";
  return s.str();
}

SbwModel build_sbw_model(const SbwConfiguration& c, const GeneratorOptions& o) {
  c.validate();
  o.validate();
  SbwModel out;
  out.model.name = c.name + (o.include_strut ? "" : " (cantilever)");
  out.half_weight = 0.5 * c.gross_weight;
  const double y0 = c.wing_root_y, b = c.half_span, yj = c.junction_y();
  const double tan_g = std::tan(c.dihedral);

  // 1. Wing sections normal to the elastic axis. The axis fraction, when not given, is the
  //    mean shear-centre fraction; the sections depend on the axis sweep only through the
  //    normal chord, so one pass from the mid-box line and one from the result settle it.
  const double f_mid = 0.5 * (c.wing_box.front_spar + c.wing_box.rear_spar);
  double f = c.elastic_axis_fraction.value_or(f_mid);
  WingTable w = wing_table(c, wing_axis_direction(c, f), o.section_stations);
  if (!c.elastic_axis_fraction) {
    f = shear_centre_fraction(w).first;
    w = wing_table(c, wing_axis_direction(c, f), o.section_stations);
  }
  out.max_shear_centre_deviation = 0.0;
  for (std::size_t k = 0; k < w.y.size(); ++k)
    out.max_shear_centre_deviation = std::max(
        out.max_shear_centre_deviation, std::abs(w.table.table.sections[k].shear_centre.x() / w.normal_chords[k] - f));
  out.elastic_axis_fraction = f;
  const Eigen::Vector3d d = wing_axis_direction(c, f);
  out.elastic_axis_sweep = std::atan(d.x() / d.y());
  const Eigen::Vector3d p0(c.leading_edge_x(y0) + f * c.chord(y0), y0, y0 * tan_g);
  const double length = (b - y0) / d.y(), s_j = (yj - y0) / d.y();
  out.elastic_axis_length = length;
  out.wing_sections = w.table;
  out.wing_stations = w.stations;
  out.wing_station_y = w.y;
  for (std::size_t k = 1; k < w.y.size(); ++k)
    out.wing_structural_mass +=
        0.5 * (w.stations[k].y - w.stations[k - 1].y) *
        (w.table.table.sections[k].structural_mass + w.table.table.sections[k - 1].structural_mass);

  // 2. Wing nodes (a node at the junction station) and elements.
  structure::Model& m = out.model;
  std::vector<double> s_node;
  for (int k = 0; k <= o.wing_elements_inboard; ++k) s_node.push_back(s_j * k / o.wing_elements_inboard);
  // A junction at the tip (junction_eta = 1, the end of the seed's Figs 5.9 and 5.10) has no
  // outboard wing: the inboard elements reach the tip and the outboard options are unused.
  const bool tip_junction = yj >= b * (1.0 - 1e-12);
  if (!tip_junction)
    for (int k = 1; k <= o.wing_elements_outboard; ++k)
      s_node.push_back(s_j + (length - s_j) * k / o.wing_elements_outboard);
  for (std::size_t k = 0; k < s_node.size(); ++k)
    out.wing_nodes.push_back(add_node(m, kWingBase + 1 + static_cast<int>(k), p0 + s_node[k] * d));
  out.wing_root = out.wing_nodes.front();
  out.tip = out.wing_nodes.back();
  out.junction_wing = out.wing_nodes[static_cast<std::size_t>(o.wing_elements_inboard)];
  auto normal_chord_at_s = [&](double s) { return normal_chord(c.chord(y0 + s * d.y()), d); };
  for (std::size_t k = 0; k + 1 < s_node.size(); ++k) {
    const double sa = s_node[k], sb = s_node[k + 1];
    const std::string what = "wing element " + std::to_string(kWingBase + 1 + static_cast<int>(k));
    const section::ElementPolynomials e = section::element_polynomials(w.table.table, sa, sb, o.polynomial_degree);
    check_fit(e, what);
    const Polynomial axis_x{f * normal_chord_at_s(sa), f * (normal_chord_at_s(sb) - normal_chord_at_s(sa))};
    structure::BeamElement el;
    el.id = structure::ElementId{kWingBase + 1 + static_cast<int>(k)};
    el.node_a = out.wing_nodes[k];
    el.node_b = out.wing_nodes[k + 1];
    el.orientation = Eigen::Vector3d::UnitX();
    el.properties = to_structure(section::to_beam_axes(e, kEy, kEz, axis_x, Polynomial{0.0}));
    el.formulation = o.formulation;
    out.wing_mass += element_mass(el.properties, sb - sa);
    m.beams.push_back(el);
    out.wing_elements.push_back(el.id);
  }
  m.supports.push_back({out.wing_root, structure::DofSet{true, true, true, true, true, true}});

  // 3. Engines and other point masses: at the nearest wing node.
  for (const auto& pm : c.point_masses) {
    const double y = pm.eta * b;
    std::size_t best = 0;
    for (std::size_t k = 0; k < s_node.size(); ++k)
      if (std::abs(y0 + s_node[k] * d.y() - y) < std::abs(y0 + s_node[best] * d.y() - y)) best = k;
    const Eigen::Vector3d axis_point = p0 + (y - y0) / d.y() * d;
    structure::PointMass p;
    p.node = out.wing_nodes[best];
    p.mass = pm.mass;
    p.offset = pm.offset + axis_point - (p0 + s_node[best] * d);
    p.inertia = pm.inertia;
    m.point_masses.push_back(p);
    out.point_mass += pm.mass;
  }

  // 4. Lifting surface of the wing (from the plane of symmetry, a section at the junction).
  geometry::LiftingSurface wing_surface;
  wing_surface.name = "wing";
  const std::vector<double> section_y = tip_junction ? std::vector<double>{0.0, b} : std::vector<double>{0.0, yj, b};
  for (double y : section_y)
    wing_surface.sections.push_back({Eigen::Vector3d(c.leading_edge_x(y), y, y * tan_g), c.chord(y), 0.0, {}});
  wing_surface.chordwise = {geometry::Spacing::Kind::kUniform, o.wing_chordwise_boxes, {}};
  wing_surface.spanwise = {{geometry::Spacing::Kind::kUniform, o.wing_spanwise_boxes_inboard, {}}};
  if (!tip_junction)
    wing_surface.spanwise.push_back({geometry::Spacing::Kind::kUniform, o.wing_spanwise_boxes_outboard, {}});
  out.surfaces.push_back(wing_surface);

  if (o.include_strut) {
    // 5. The junction: on the axis, or a rigid arm to the given chord position.
    out.junction_attachment = out.junction_wing;
    const Eigen::Vector3d pj = m.nodes[static_cast<std::size_t>(o.wing_elements_inboard)].position;
    Eigen::Vector3d top = pj;
    if (c.junction_chord_fraction && std::abs(*c.junction_chord_fraction - f) > 1e-9) {
      top = Eigen::Vector3d(c.leading_edge_x(yj) + *c.junction_chord_fraction * c.chord(yj), yj, yj * tan_g);
      out.junction_attachment = add_node(m, kArmNode, top);
      m.rigid_links.push_back({out.junction_wing, {out.junction_attachment}, {true, true, true, true, true, true}});
    }
    const Eigen::Vector3d bottom = top - c.offset_length * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d root(c.fuselage_junction_x, c.fuselage_junction_y, c.fuselage_junction_z);
    const Eigen::Vector3d ds = (bottom - root).normalized();

    // 6. The strut's box, normal to its axis; the offset beam uses the same box.
    const double cn_s = normal_chord(c.strut_chord, ds);
    std::vector<section::PointMass> ns;
    if (c.strut_nonstructural_mass_per_length > 0.0)
      ns.push_back({"non-structural", Eigen::Vector2d(0.5 * cn_s, 0.0), c.strut_nonstructural_mass_per_length,
                    c.strut_nonstructural_mass_per_length * cn_s * cn_s / 12.0});
    out.strut_section = section::equivalent_hexagonal_section(
        {0.0, cn_s, c.strut_thickness_ratio * c.strut_chord / cn_s}, 0.5, c.strut_skin_thickness,
        section::EhmProcedure::kProcedure3, box_options(c.strut_box, c.strut_area_ratios, c.strut_material), ns);
    const double f_s = c.strut_axis_fraction.value_or(out.strut_section.properties.shear_centre.x() / cn_s);
    out.strut_axis_fraction = f_s;
    section::SpanwiseTable st;
    st.y = {0.0, 1.0};
    st.sections = {out.strut_section.properties, out.strut_section.properties};
    const section::ElementPolynomials es = section::element_polynomials(st, 0.0, 1.0, 1);
    check_fit(es, "strut section");
    const section::BeamSectionPolynomials bs =
        section::to_beam_axes(es, kEy, kEz, Polynomial{f_s * cn_s}, Polynomial{0.0});
    const structure::BeamProperties strut_props = to_structure(bs);
    const structure::BeamProperties offset_props = to_structure(bs, c.offset_stiffness_factor);

    // 7. Offset beam: vertical, from the attachment down to the strut end.
    out.offset_nodes.push_back(out.junction_attachment);
    for (int k = 1; k <= o.offset_elements; ++k)
      out.offset_nodes.push_back(add_node(m, kOffsetBase + k, top + (bottom - top) * k / o.offset_elements));
    out.junction_strut = out.offset_nodes.back();
    for (int k = 0; k < o.offset_elements; ++k) {
      structure::BeamElement el;
      el.id = structure::ElementId{kOffsetBase + 1 + k};
      el.node_a = out.offset_nodes[static_cast<std::size_t>(k)];
      el.node_b = out.offset_nodes[static_cast<std::size_t>(k + 1)];
      el.orientation = Eigen::Vector3d::UnitX();
      el.properties = offset_props;
      el.formulation = o.formulation;
      out.offset_mass += element_mass(el.properties, c.offset_length / o.offset_elements);
      m.beams.push_back(el);
      out.offset_elements.push_back(el.id);
    }

    // 8. Strut: from the fuselage (clamped) to the offset beam's lower end.
    const double ls = (bottom - root).norm();
    out.strut_root = add_node(m, kStrutBase + 1, root);
    out.strut_nodes.push_back(out.strut_root);
    for (int k = 1; k < o.strut_elements; ++k)
      out.strut_nodes.push_back(add_node(m, kStrutBase + 1 + k, root + (bottom - root) * k / o.strut_elements));
    out.strut_nodes.push_back(out.junction_strut);
    for (int k = 0; k < o.strut_elements; ++k) {
      structure::BeamElement el;
      el.id = structure::ElementId{kStrutBase + 1 + k};
      el.node_a = out.strut_nodes[static_cast<std::size_t>(k)];
      el.node_b = out.strut_nodes[static_cast<std::size_t>(k + 1)];
      el.orientation = Eigen::Vector3d::UnitX();
      el.properties = strut_props;
      el.formulation = o.formulation;
      out.strut_mass += element_mass(el.properties, ls / o.strut_elements);
      m.beams.push_back(el);
      out.strut_elements.push_back(el.id);
    }
    m.supports.push_back({out.strut_root, structure::DofSet{true, true, true, true, true, true}});
    out.strut.length = ls;
    out.strut.plan_sweep = std::atan(ds.x() / ds.y());
    out.strut.dihedral = std::atan(ds.z() / ds.y());
    out.strut.angle_to_wing = std::acos(std::clamp(ds.dot(d), -1.0, 1.0));
    out.strut.normal_chord = cn_s;

    // 9. The strut's lifting surface: its axis at f_s of the streamwise chord.
    geometry::LiftingSurface strut_surface;
    strut_surface.name = "strut";
    for (const Eigen::Vector3d& p : {root, bottom})
      strut_surface.sections.push_back({p - f_s * c.strut_chord * Eigen::Vector3d::UnitX(), c.strut_chord, 0.0, {}});
    strut_surface.chordwise = {geometry::Spacing::Kind::kUniform, o.strut_chordwise_boxes, {}};
    strut_surface.spanwise = {{geometry::Spacing::Kind::kUniform, o.strut_spanwise_boxes, {}}};
    out.surfaces.push_back(strut_surface);
  }

  m.reindex();
  m.validate();
  out.mesh = geometry::build_mesh(out.surfaces, geometry::Symmetry::kSymmetric);
  out.splines = out.splines_for(out.mesh);
  return out;
}

}  // namespace brace::sbw
