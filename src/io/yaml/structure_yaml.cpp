#include "brace/io/yaml/structure_yaml.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <map>
#include <set>

#include "brace/core/error.hpp"
#include "brace/io/yaml/yaml_input.hpp"
#include "io/detail/model_common.hpp"

namespace brace::io {

namespace {
using structure::BeamFormulation;
using structure::ElementId;
using structure::NodeId;

constexpr std::string_view kPropertyKeys[] = {"EA",   "GJ",           "EI_yy", "EI_zz", "EI_yz",     "mass",
                                              "mass_inertia", "cg_y",  "cg_z",  "rotary_yy", "rotary_zz",
                                              "polar_radius_sq"};

Dimension property_dimension(std::string_view key) {
  if (key == "EA") return Dimension::kForce;
  if (key == "GJ" || key.substr(0, 2) == "EI") return Dimension::kStiffnessEI;
  if (key == "mass") return Dimension::kMassPerLength;
  if (key == "mass_inertia" || key == "rotary_yy" || key == "rotary_zz") return Dimension::kMassMomentPerLength;
  if (key == "cg_y" || key == "cg_z") return Dimension::kLength;
  return Dimension::kArea;  // polar_radius_sq
}

// A distribution over a member: a constant quantity, {stations, values} (the polynomial
// through them, stations as fractions of the member) or {coefficients} (ascending powers of
// the member fraction s).
Polynomial read_distribution(const YamlView& v, Dimension dim) {
  if (v.is_scalar()) return Polynomial{v.as_quantity(dim)};
  if (!v.is_map()) throw v.error("expected a quantity, {stations: [...], values: [...]} or {coefficients: [...]}");
  v.check_keys({"stations", "values", "coefficients"});
  if (v.has("coefficients")) {
    if (v.has("stations") || v.has("values"))
      throw v.error("give either 'coefficients' or 'stations' with 'values', not both");
    const auto c = v.quantities("coefficients", dim);
    if (c.empty()) throw v.at("coefficients").error("needs at least one coefficient");
    return Polynomial(c);
  }
  const auto s = v.at("stations").as<std::vector<double>>();
  const auto y = v.quantities("values", dim);
  if (s.size() != y.size())
    throw v.error("'stations' has " + std::to_string(s.size()) + " entries but 'values' has " + std::to_string(y.size()));
  if (s.empty()) throw v.error("needs at least one station");
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] < 0.0 || s[i] > 1.0) throw v.at("stations").error("stations are fractions of the member, in [0, 1]");
    if (i > 0 && !(s[i] > s[i - 1])) throw v.at("stations").error("stations must be strictly increasing");
  }
  return Polynomial::interpolate(s, y);
}

Eigen::Vector3d read_vector(const YamlView& v, Dimension dim) { return detail::read_vector3(v, dim); }

structure::DofSet read_dofs(const YamlView& v) {
  const std::string s = v.is_scalar() ? v.as<std::string>() : std::string();
  try {
    return structure::parse_dofs(s);
  } catch (const ArgumentError& e) {
    throw v.error(e.what());
  }
}

int read_component(const YamlView& v) {
  const int c = v.as<int>();
  if (c < 1 || c > 6) throw v.error("component must be 1-6 (1-3 translations, 4-6 rotations)");
  return c - 1;
}

structure::GeometricStiffnessForm read_form(const YamlView& v) {
  const auto s = v.as<std::string>();
  if (s == "refined") return structure::GeometricStiffnessForm::kRefined;
  if (s == "standard") return structure::GeometricStiffnessForm::kStandard;
  throw v.error("form must be 'refined' (seed Eqs 3.66-3.73) or 'standard' (Gallagher-Lee), got '" + s + "'");
}

class Reader {
 public:
  explicit Reader(const YamlDocument& doc) : root_(doc.root()) {}

  StructureInput read(const std::string& source) {
    StructureInput in;
    in.source = source;
    detail::check_top_level(root_, errors_);
    errors_.capture([&] { in.name = root_.optional<std::string>("name", ""); });
    errors_.capture([&] { in.description = root_.optional<std::string>("description", ""); });
    read_list("nodes", [&](const YamlView& v) { read_node(v, in); });
    read_list("members", [&](const YamlView& v) { read_member(v, in); });
    read_list("point_masses", [&](const YamlView& v) { read_point_mass(v, in); });
    read_list("scalar_masses", [&](const YamlView& v) { read_scalar_mass(v, in); });
    read_list("springs", [&](const YamlView& v) { read_spring(v, in); });
    read_list("rigid_links", [&](const YamlView& v) { read_rigid_link(v, in); });
    read_list("supports", [&](const YamlView& v) { read_support(v, in); });
    read_list("load_cases", [&](const YamlView& v) { read_load_case(v, in); });
    if (auto a = root_.find("analyses")) errors_.capture([&] { read_analyses(*a, in); });
    errors_.throw_if_any();
    // Model-level rules (references, lengths, positivity) with the key paths we know.
    in.model.reindex();
    in.model.validate();
    return in;
  }

 private:
  template <class F>
  void read_list(std::string_view key, F f) {
    auto list = root_.find(key);
    if (!list) return;
    if (!list->is_sequence()) {
      errors_.add(list->error("expected a list"));
      return;
    }
    for (const YamlView& v : list->elements()) errors_.capture([&] { f(v); });
  }

  NodeId node_ref(const YamlView& v) {
    const NodeId id{v.as<int>()};
    if (!node_ids_.count(id.value)) throw v.error("node " + std::to_string(id.value) + " is not defined in 'nodes'");
    return id;
  }

  void new_node_id(const YamlView& where, int id) {
    if (id <= 0) throw where.error("node ids must be positive integers");
    if (!node_ids_.insert(id).second) throw where.error("node id " + std::to_string(id) + " is used twice");
  }

  void read_node(const YamlView& v, StructureInput& in) {
    v.check_keys({"id", "position", "frame"});
    structure::Node n;
    n.id = {v.required<int>("id")};
    new_node_id(v.at("id"), n.id.value);
    n.position = read_vector(v.at("position"), Dimension::kLength);
    positions_[n.id.value] = n.position;
    if (auto f = v.find("frame")) {
      f->check_keys({"x_axis", "xy_plane"});
      const Eigen::Vector3d ex = read_vector(f->at("x_axis"), Dimension::kDimensionless).normalized();
      Eigen::Vector3d ez = ex.cross(read_vector(f->at("xy_plane"), Dimension::kDimensionless));
      if (!(ez.norm() > 1e-9)) throw f->error("x_axis and xy_plane must not be parallel");
      ez.normalize();
      n.frame.col(0) = ex;
      n.frame.col(1) = ez.cross(ex);
      n.frame.col(2) = ez;
    }
    in.model.nodes.push_back(n);
  }

  void read_member(const YamlView& v, StructureInput& in) {
    v.check_keys({"name", "nodes", "elements", "fractions", "node_ids_from", "element_ids_from", "orientation",
                  "formulation", "offset_a", "offset_b", "properties"});
    MemberInfo info;
    info.name = v.required<std::string>("name");
    if (members_.count(info.name)) throw v.at("name").error("member name '" + info.name + "' is used twice");
    const YamlView ends = v.at("nodes");
    const auto ids = ends.as<std::vector<int>>();
    if (ids.size() != 2) throw ends.error("a member joins exactly 2 nodes, [end_a, end_b]");
    const NodeId a = node_ref(ends.elements()[0]), b = node_ref(ends.elements()[1]);
    std::vector<double> s;  // element boundaries as member fractions
    if (auto fr = v.find("fractions")) {
      if (v.has("elements")) throw fr->error("give either 'elements' or 'fractions', not both");
      s = fr->as<std::vector<double>>();
      if (s.size() < 2 || s.front() != 0.0 || s.back() != 1.0)
        throw fr->error("fractions must start at 0, end at 1 and have at least 2 entries");
      for (std::size_t i = 1; i < s.size(); ++i)
        if (!(s[i] > s[i - 1])) throw fr->error("fractions must be strictly increasing");
    } else {
      const int n = v.optional<int>("elements", 1);
      if (n < 1) throw v.at("elements").error("a member has at least 1 element");
      for (int i = 0; i <= n; ++i) s.push_back(static_cast<double>(i) / n);
    }
    const int n = static_cast<int>(s.size()) - 1;
    const int first_element = v.required<int>("element_ids_from");
    const int first_node = n > 1 ? v.required<int>("node_ids_from") : 0;
    BeamFormulation form = BeamFormulation::kExact;
    if (auto f = v.find("formulation")) {
      const auto t = f->as<std::string>();
      if (t == "hermite") form = BeamFormulation::kHermite;
      else if (t != "exact") throw f->error("formulation must be 'exact' or 'hermite', got '" + t + "'");
    }
    const Eigen::Vector3d orientation =
        v.has("orientation") ? read_vector(v.at("orientation"), Dimension::kDimensionless) : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d off_a = v.has("offset_a") ? read_vector(v.at("offset_a"), Dimension::kLength) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d off_b = v.has("offset_b") ? read_vector(v.at("offset_b"), Dimension::kLength) : Eigen::Vector3d::Zero();
    // Member-wide property distributions in the member fraction s.
    std::map<std::string, Polynomial> props;
    const YamlView pv = v.at("properties");
    pv.check_keys(std::span<const std::string_view>(kPropertyKeys), errors_);
    for (std::string_view key : kPropertyKeys)
      if (auto p = pv.find(key)) errors_.capture([&] { props[std::string(key)] = read_distribution(*p, property_dimension(key)); });
    for (std::string_view key : {"EA", "GJ"})
      if (!pv.has(key)) errors_.add(pv.error("missing required property '" + std::string(key) + "'"));
    if (!pv.has("EI_yy") && !pv.has("EI_zz"))
      errors_.add(pv.error("missing bending stiffness: give EI_yy and EI_zz (or one of them for both)"));
    const auto ia = positions_.find(a.value), ib = positions_.find(b.value);
    if (ia == positions_.end() || ib == positions_.end())
      return;  // an end node's position had an error (recorded where it is): nothing to build on it
    const Eigen::Vector3d pa = ia->second, pb = ib->second;
    info.nodes.push_back(a);
    for (int i = 1; i < n; ++i) {
      structure::Node nd;
      nd.id = {first_node + i - 1};
      new_node_id(v.at("node_ids_from"), nd.id.value);
      nd.position = pa + s[i] * (pb - pa);
      positions_[nd.id.value] = nd.position;
      in.model.nodes.push_back(nd);
      info.nodes.push_back(nd.id);
    }
    info.nodes.push_back(b);
    auto piece = [&](const std::string& key, double s0, double s1, double fallback) {
      auto it = props.find(key);
      return it == props.end() ? Polynomial{fallback} : it->second.compose_affine(s0, s1 - s0);
    };
    for (int i = 0; i < n; ++i) {
      structure::BeamElement e;
      e.id = {first_element + i};
      if (!element_ids_.insert(e.id.value).second)
        throw v.at("element_ids_from").error("element id " + std::to_string(e.id.value) + " is used twice");
      e.node_a = info.nodes[i];
      e.node_b = info.nodes[i + 1];
      e.orientation = orientation;
      e.formulation = form;
      if (i == 0) e.offset_a = off_a;
      if (i == n - 1) e.offset_b = off_b;
      const double s0 = s[i], s1 = s[i + 1];
      auto& p = e.properties;
      p.EA = piece("EA", s0, s1, 1.0);
      p.GJ = piece("GJ", s0, s1, 1.0);
      const bool has_yy = props.count("EI_yy"), has_zz = props.count("EI_zz");
      p.EI_yy = piece(has_yy ? "EI_yy" : "EI_zz", s0, s1, 1.0);
      p.EI_zz = piece(has_zz ? "EI_zz" : "EI_yy", s0, s1, 1.0);
      p.EI_yz = piece("EI_yz", s0, s1, 0.0);
      p.mass = piece("mass", s0, s1, 0.0);
      p.mass_inertia_cg = piece("mass_inertia", s0, s1, 0.0);
      p.cg_y = piece("cg_y", s0, s1, 0.0);
      p.cg_z = piece("cg_z", s0, s1, 0.0);
      p.rotary_yy = piece("rotary_yy", s0, s1, 0.0);
      p.rotary_zz = piece("rotary_zz", s0, s1, 0.0);
      if (props.count("polar_radius_sq")) {
        const Polynomial& r = props["polar_radius_sq"];
        if (r.degree() > 0) throw pv.at("polar_radius_sq").error("polar_radius_sq must be a constant");
        p.polar_radius_sq = r.coefficients()[0];
      }
      try {
        p.validate("");
      } catch (const ArgumentError& x) {
        throw pv.error("member '" + info.name + "', element " + std::to_string(e.id.value) + " (member fraction " +
                       std::to_string(s0) + " to " + std::to_string(s1) + "): " + x.what());
      }
      in.model.beams.push_back(e);
      info.elements.push_back(e.id);
    }
    members_[info.name] = {s, info.elements};
    in.members.push_back(std::move(info));
  }

  void read_point_mass(const YamlView& v, StructureInput& in) {
    v.check_keys({"node", "mass", "offset", "inertia"});
    structure::PointMass m;
    m.node = node_ref(v.at("node"));
    m.mass = v.quantity("mass", Dimension::kMass);
    if (m.mass < 0) throw v.at("mass").error("mass must be >= 0");
    if (auto o = v.find("offset")) m.offset = read_vector(*o, Dimension::kLength);
    if (auto iv = v.find("inertia")) {
      iv->check_keys({"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"});
      auto g = [&](const char* k) { return iv->optional_quantity(k, Dimension::kInertia, 0.0); };
      m.inertia << g("Ixx"), g("Ixy"), g("Ixz"), g("Ixy"), g("Iyy"), g("Iyz"), g("Ixz"), g("Iyz"), g("Izz");
      if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.inertia).eigenvalues().minCoeff() < -1e-12 * m.inertia.norm())
        throw iv->error("the inertia tensor must be positive semi-definite");
    }
    in.model.point_masses.push_back(m);
  }

  void read_scalar_mass(const YamlView& v, StructureInput& in) {
    v.check_keys({"node", "component", "value"});
    structure::ScalarMass m;
    m.node = node_ref(v.at("node"));
    m.component = read_component(v.at("component"));
    m.value = v.quantity("value", m.component < 3 ? Dimension::kMass : Dimension::kInertia);
    in.model.scalar_masses.push_back(m);
  }

  void read_spring(const YamlView& v, StructureInput& in) {
    v.check_keys({"node", "component", "to_node", "to_component", "stiffness"});
    structure::Spring s;
    s.node_1 = node_ref(v.at("node"));
    s.component_1 = read_component(v.at("component"));
    if (auto t = v.find("to_node")) {
      s.node_2 = node_ref(*t);
      s.component_2 = v.has("to_component") ? read_component(v.at("to_component")) : s.component_1;
    }
    s.stiffness = v.quantity("stiffness", s.component_1 < 3 ? Dimension::kForcePerLength : Dimension::kRotationalStiffness);
    in.model.springs.push_back(s);
  }

  void read_rigid_link(const YamlView& v, StructureInput& in) {
    v.check_keys({"independent", "dependent", "dofs"});
    structure::RigidLink r;
    r.independent = node_ref(v.at("independent"));
    for (const YamlView& d : v.at("dependent").elements()) r.dependent.push_back(node_ref(d));
    if (r.dependent.empty()) throw v.at("dependent").error("a rigid link needs at least one dependent node");
    if (auto d = v.find("dofs")) r.dofs = read_dofs(*d);
    in.model.rigid_links.push_back(r);
  }

  void read_support(const YamlView& v, StructureInput& in) {
    v.check_keys({"node", "nodes", "dofs"});
    std::vector<NodeId> nodes;
    if (auto n = v.find("node")) nodes.push_back(node_ref(*n));
    if (auto n = v.find("nodes"))
      for (const YamlView& e : n->elements()) nodes.push_back(node_ref(e));
    if (nodes.empty()) throw v.error("a support needs 'node' or 'nodes'");
    const structure::DofSet d = v.has("dofs") ? read_dofs(v.at("dofs")) : structure::parse_dofs("123456");
    for (NodeId id : nodes) in.model.supports.push_back({id, d});
  }

  void read_load_case(const YamlView& v, StructureInput& in) {
    v.check_keys({"name", "nodal", "distributed"});
    structure::LoadCase lc;
    lc.name = v.required<std::string>("name");
    for (const auto& other : in.model.load_cases)
      if (other.name == lc.name) throw v.at("name").error("load case '" + lc.name + "' is defined twice");
    if (auto nl = v.find("nodal"))
      for (const YamlView& e : nl->elements())
        errors_.capture([&] {
          e.check_keys({"node", "force", "moment"});
          structure::NodalLoad l;
          l.node = node_ref(e.at("node"));
          if (auto f = e.find("force")) l.value.head<3>() = read_vector(*f, Dimension::kForce);
          if (auto m = e.find("moment")) l.value.tail<3>() = read_vector(*m, Dimension::kMoment);
          lc.nodal.push_back(l);
        });
    if (auto dl = v.find("distributed"))
      for (const YamlView& e : dl->elements())
        errors_.capture([&] { read_distributed(e, lc); });
    in.model.load_cases.push_back(std::move(lc));
  }

  void read_distributed(const YamlView& e, structure::LoadCase& lc) {
    e.check_keys({"member", "component", "start", "end", "intensity"});
    const auto name = e.required<std::string>("member");
    auto it = members_.find(name);
    if (it == members_.end()) throw e.at("member").error("member '" + name + "' is not defined (members must come before load cases)");
    const auto comp = e.required<std::string>("component");
    static const std::map<std::string, int> kComp{{"px", 0}, {"py", 1}, {"pz", 2}, {"mx", 3}, {"my", 4}, {"mz", 5}};
    auto c = kComp.find(comp);
    if (c == kComp.end()) throw e.at("component").error("component must be px, py, pz (force per length) or mx, my, mz (moment per length), local axes");
    const double start = e.optional<double>("start", 0.0), end = e.optional<double>("end", 1.0);
    if (!(start >= 0.0 && end <= 1.0 && start < end)) throw e.error("need 0 <= start < end <= 1 (fractions of the member)");
    const Polynomial q = read_distribution(e.at("intensity"), c->second < 3 ? Dimension::kForcePerLength : Dimension::kMomentPerLength);
    const auto& [s, els] = it->second;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      const double lo = std::max(start, s[i]), hi = std::min(end, s[i + 1]);
      if (!(hi > lo)) continue;
      const double d = s[i + 1] - s[i];
      structure::ElementLoad l;
      l.element = els[i];
      l.load.component = c->second;
      l.load.start = (lo - s[i]) / d;
      l.load.end = (hi - s[i]) / d;
      l.load.intensity = q.compose_affine(s[i], d);
      lc.distributed.push_back(l);
    }
  }

  void read_analyses(const YamlView& a, StructureInput& in) {
    a.check_keys({"static", "modes", "buckling"}, errors_);
    if (auto s = a.find("static"))
      errors_.capture([&] {
        s->check_keys({"load_cases"});
        StaticRequest r;
        r.load_cases = s->required<std::vector<std::string>>("load_cases");
        for (std::size_t i = 0; i < r.load_cases.size(); ++i) check_case(s->at("load_cases").elements()[i], r.load_cases[i], in);
        in.static_analysis = r;
      });
    if (auto m = a.find("modes"))
      errors_.capture([&] {
        m->check_keys({"n_modes", "solver", "preload"});
        ModesRequest r;
        r.options.n_modes = m->optional<int>("n_modes", 10);
        if (r.options.n_modes < 1) throw m->at("n_modes").error("n_modes must be >= 1");
        if (auto sv = m->find("solver")) {
          const auto t = sv->as<std::string>();
          if (t == "sparse") r.options.solver = structure::ModesOptions::Solver::kSparse;
          else if (t == "dense") r.options.solver = structure::ModesOptions::Solver::kDense;
          else if (t != "automatic") throw sv->error("solver must be automatic, sparse or dense");
        }
        if (auto p = m->find("preload")) {
          p->check_keys({"load_case", "factor", "form"});
          r.options.preload_case = p->required<std::string>("load_case");
          check_case(p->at("load_case"), r.options.preload_case, in);
          r.options.preload_factor = p->optional<double>("factor", 1.0);
          if (auto f = p->find("form")) r.options.preload_form = read_form(*f);
        }
        in.modes = r;
      });
    if (auto b = a.find("buckling"))
      errors_.capture([&] {
        b->check_keys({"load_case", "n_modes", "form", "max_iterations", "tolerance"});
        BucklingRequest r;
        r.load_case = b->required<std::string>("load_case");
        check_case(b->at("load_case"), r.load_case, in);
        r.options.n_modes = b->optional<int>("n_modes", 3);
        if (r.options.n_modes < 1) throw b->at("n_modes").error("n_modes must be >= 1");
        if (auto f = b->find("form")) r.options.form = read_form(*f);
        r.options.max_iterations = b->optional<int>("max_iterations", 30);
        r.options.tolerance = b->optional<double>("tolerance", 1e-12);
        if (!(r.options.tolerance > 0)) throw b->at("tolerance").error("tolerance must be > 0");
        in.buckling = r;
      });
  }

  static void check_case(const YamlView& where, const std::string& name, const StructureInput& in) {
    for (const auto& lc : in.model.load_cases)
      if (lc.name == name) return;
    std::string names;
    for (const auto& lc : in.model.load_cases) names += (names.empty() ? "" : ", ") + lc.name;
    throw where.error("load case '" + name + "' is not defined (defined: " + (names.empty() ? "none" : names) + ")");
  }

  YamlView root_;
  ErrorCollector errors_;
  std::set<int> node_ids_, element_ids_;
  std::map<int, Eigen::Vector3d> positions_;
  std::map<std::string, std::pair<std::vector<double>, std::vector<ElementId>>> members_;
};

StructureInput read(const YamlDocument& doc, const std::string& source) {
  Reader r(doc);
  try {
    return r.read(source);
  } catch (const ArgumentError& e) {  // model-level rules without a line: name the file
    throw InputError(SourceLocation{source, 0, 0, ""}, e.what());
  }
}
}  // namespace

StructureInput read_structure_yaml_file(const std::filesystem::path& path) {
  return read(YamlDocument::load_file(path), path.string());
}

StructureInput read_structure_yaml_string(std::string_view text, const std::string& display_name) {
  return read(YamlDocument::load_string(text, display_name), display_name);
}

}  // namespace brace::io
