// Buckling of the wing-strut system vs junction position and offset beam (see buckling_study.hpp).
#include "brace/sbw/buckling_study.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "brace/core/error.hpp"
#include "brace/sbw/reference_analysis.hpp"
#include "brace/structure/assembly.hpp"
#include "brace/structure/static_analysis.hpp"
#include "brace/core/text.hpp"

namespace brace::sbw {

namespace {

std::string num(double v) { return format_g(v, 10); }

// The wing node nearest to the station y (the generator puts one exactly at the junction).
structure::NodeId nearest_wing_node(const SbwModel& m, double y) {
  structure::NodeId best = m.wing_nodes.front();
  double d = std::numeric_limits<double>::infinity();
  for (const auto id : m.wing_nodes) {
    const double dy =
        std::abs(m.model.nodes[static_cast<std::size_t>(m.model.node_index(id, "wing"))].position.y() - y);
    if (dy < d) d = dy, best = id;
  }
  return best;
}

double mean_axial(const SbwModel& m, const std::vector<structure::ElementId>& ids, const Eigen::VectorXd& n) {
  double s = 0.0;
  for (const auto id : ids) s += n[m.model.beam_index(id, "buckling study")];
  return ids.empty() ? 0.0 : s / static_cast<double>(ids.size());
}

}  // namespace

void BucklingStudyOptions::validate() const {
  generator.validate();
  if (!(std::isfinite(reference_force) && reference_force > 0.0))
    throw ArgumentError("BucklingStudyOptions.reference_force must be > 0 [N], got " + num(reference_force));
  if (load_eta && !(std::isfinite(*load_eta) && *load_eta > 0.0 && *load_eta <= 1.0))
    throw ArgumentError("BucklingStudyOptions.load_eta must be in (0, 1] (y / half_span), got " + num(*load_eta));
}

BucklingPoint wing_strut_buckling(const SbwConfiguration& c, bool with_strut, const BucklingStudyOptions& o) {
  c.validate();
  o.validate();
  if (o.load_eta && !(*o.load_eta * c.half_span > c.wing_root_y))
    throw ArgumentError("BucklingStudyOptions.load_eta must lie outboard of the wing clamp (y > " + num(c.wing_root_y) +
                        " m), got " + num(*o.load_eta));
  GeneratorOptions g = o.generator;
  g.include_strut = with_strut;
  const SbwModel m = build_sbw_model(c, g);
  BucklingPoint p;
  p.with_strut = with_strut;
  p.junction_eta = c.junction_eta;
  p.offset_length = c.offset_length;
  p.offset_stiffness_factor = c.offset_stiffness_factor;

  // The reference load: a unit concentrated lift (with the strut) or a unit axial compression
  // along the elastic axis (without), at the junction station.
  structure::Model model = m.model;
  structure::LoadCase lc;
  lc.name = "buckling reference";
  structure::NodalLoad f;
  if (with_strut) {
    f.node = o.load_eta ? nearest_wing_node(m, *o.load_eta * c.half_span) : m.junction_wing;
    f.value[2] = 1.0;
  } else {
    const auto& nodes = model.nodes;
    const Eigen::Vector3d a = nodes[static_cast<std::size_t>(model.node_index(m.wing_root, "root"))].position;
    const Eigen::Vector3d b = nodes[static_cast<std::size_t>(model.node_index(m.tip, "tip"))].position;
    f.node = m.junction_wing;
    f.value.head<3>() = -(b - a).normalized();  // towards the root: compression of the inner wing
  }
  lc.nodal.push_back(f);
  model.load_cases.push_back(lc);
  model.reindex();
  const structure::AssembledModel am(model);
  const structure::StaticResult s = structure::solve_static(am, model.load_cases.back());
  if (s.status != Status::kSuccess) {
    p.status = s.status;
    p.message = "static: " + s.message;
    return p;
  }
  const BucklingFactor bf = buckling_factor(am, s.axial_force);
  if (bf.status != Status::kSuccess) {
    p.status = bf.status;
    p.message = "no positive buckling factor of the reference internal forces";
    return p;
  }
  p.buckling_factor = bf.factor;
  const double root_n = s.axial_force[model.beam_index(m.wing_elements.front(), "wing root")];
  p.critical_root_compression = -bf.factor * root_n;
  if (with_strut) {
    p.strut_force_per_lift = mean_axial(m, m.strut_elements, s.axial_force);
    p.critical_lift = bf.factor;
    p.critical_load = bf.factor * p.strut_force_per_lift;
  } else {
    p.critical_load = bf.factor;
  }
  p.ratio = p.critical_load / o.reference_force;
  return p;
}

std::vector<BucklingPoint> buckling_vs_junction(const SbwConfiguration& c, const std::vector<double>& etas,
                                                bool with_strut, const BucklingStudyOptions& o) {
  std::vector<BucklingPoint> out;
  out.reserve(etas.size());
  for (double eta : etas) {
    SbwConfiguration ci = c;
    ci.junction_eta = eta;  // skins, strut gauge and strut root unchanged
    out.push_back(wing_strut_buckling(ci, with_strut, o));
  }
  return out;
}

std::vector<BucklingPoint> buckling_vs_offset(const SbwConfiguration& c, const std::vector<double>& ratios,
                                              const std::vector<double>& factors, const BucklingStudyOptions& o) {
  for (double r : ratios)
    if (!(std::isfinite(r) && r > 0.0))
      throw ArgumentError("buckling_vs_offset: an offset length ratio must be > 0, got " + num(r));
  for (double f : factors)
    if (!(std::isfinite(f) && f > 0.0))
      throw ArgumentError("buckling_vs_offset: an offset stiffness factor must be > 0, got " + num(f));
  std::vector<BucklingPoint> out;
  out.reserve(ratios.size() * factors.size());
  for (double f : factors)
    for (double r : ratios) {
      SbwConfiguration ci = c;
      ci.offset_length = r * c.offset_length;
      ci.offset_stiffness_factor = f * c.offset_stiffness_factor;
      out.push_back(wing_strut_buckling(ci, true, o));  // validate() rejects an offset below the strut root
    }
  return out;
}

}  // namespace brace::sbw
