// The strut-braced wing configuration in YAML (see sbw_yaml.hpp).
#include "brace/io/yaml/sbw_yaml.hpp"

#include <cstdio>
#include <sstream>

#include "brace/core/error.hpp"
#include "brace/core/text.hpp"
#include "brace/section/hexagonal_box.hpp"

namespace brace::io {

namespace {

using D = Dimension;

// A reader of optional keys into existing values, errors collected.
struct Reader {
  ErrorCollector& errors;

  void number(const YamlView& v, std::string_view key, double& out) {
    errors.capture([&] {
      if (auto c = v.find(key)) out = c->as<double>();
    });
  }
  void quantity(const YamlView& v, std::string_view key, D d, double& out) {
    errors.capture([&] {
      if (auto c = v.find(key)) out = c->as_quantity(d);
    });
  }
  void integer(const YamlView& v, std::string_view key, int& out) {
    errors.capture([&] {
      if (auto c = v.find(key)) out = c->as<int>();
    });
  }
  void boolean(const YamlView& v, std::string_view key, bool& out) {
    errors.capture([&] {
      if (auto c = v.find(key)) out = c->as<bool>();
    });
  }
  void text(const YamlView& v, std::string_view key, std::string& out) {
    errors.capture([&] {
      if (auto c = v.find(key)) out = c->as<std::string>();
    });
  }
  // a number, or the word `unset_word` for an empty optional
  void optional_number(const YamlView& v, std::string_view key, std::string_view unset_word,
                       std::optional<double>& out) {
    errors.capture([&] {
      auto c = v.find(key);
      if (!c) return;
      if (c->is_scalar() && c->as<std::string>() == unset_word) {
        out.reset();
        return;
      }
      try {
        out = c->as<double>();
      } catch (const InputError&) {
        throw c->error("expected a number or '" + std::string(unset_word) + "'");
      }
    });
  }
  std::optional<YamlView> map(const YamlView& v, std::string_view key, std::initializer_list<std::string_view> keys) {
    std::optional<YamlView> c;
    errors.capture([&] {
      c = v.find(key);
      if (c && !c->is_map() && !c->is_null()) throw c->error("expected a map");
    });
    if (c && c->is_map()) c->check_keys(keys, errors);
    return c && c->is_map() ? c : std::nullopt;
  }
  void box(const YamlView& v, section::HexagonalBoxLayout& b) {
    if (auto c = map(v, "box", {"front_spar", "apex", "rear_spar"})) {
      number(*c, "front_spar", b.front_spar);
      number(*c, "apex", b.apex);
      number(*c, "rear_spar", b.rear_spar);
    }
  }
  void material(const YamlView& v, section::Material& m) {
    if (auto c = map(v, "material", {"name", "youngs_modulus", "shear_modulus", "density", "allowable_stress"})) {
      text(*c, "name", m.name);
      quantity(*c, "youngs_modulus", D::kPressure, m.youngs_modulus);
      quantity(*c, "shear_modulus", D::kPressure, m.shear_modulus);
      quantity(*c, "density", D::kDensity, m.density);
      quantity(*c, "allowable_stress", D::kPressure, m.allowable_stress);
    }
  }
  void area_ratios(const YamlView& v, section::AreaRatioTable& t) {
    auto c = v.find("area_ratios");
    if (!c) return;
    if (c->is_scalar()) {
      errors.capture([&] {
        if (c->as<std::string>() != "default") throw c->error("expected 'default' or a table");
        t = section::AreaRatioTable::assumed_default();
      });
      return;
    }
    const auto& names = section::hexagonal_component_names();
    std::vector<std::string_view> keys{"eta"};
    for (const auto& n : names) keys.push_back(n);
    c->check_keys(std::span<const std::string_view>(keys), errors);
    errors.capture([&] {
      section::AreaRatioTable r = t;
      if (auto e = c->find("eta")) r.eta = e->as<std::vector<double>>();
      for (std::size_t i = 0; i < names.size(); ++i)
        if (auto e = c->find(names[i])) r.ratio[i] = e->as<std::vector<double>>();
      try {
        r.validate();
      } catch (const ArgumentError& ex) {
        throw c->error(ex.what());
      }
      t = r;
    });
  }
};

std::string num(double v) { return format_g(v, 17); }
std::string q(double v, const char* unit) {
  // appended piecewise: GCC 12 warns falsely (-Wrestrict, PR 105329) on "\"" + std::string&&
  std::string s = "\"";
  s += num(v);
  s += ' ';
  s += unit;
  s += '"';
  return s;
}
std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}
std::string quoted(const std::string& s) {
  std::string r = "\"";
  for (char c : s) r += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return r + "\"";
}

}  // namespace

sbw::SbwConfiguration read_sbw_configuration(const YamlView& root, ErrorCollector& errors) {
  sbw::SbwConfiguration c = sbw::SbwConfiguration::seed_reference();
  root.check_keys({"name", "base", "wing", "strut", "fuselage", "masses", "aircraft", "analysis"}, errors);
  Reader r{errors};
  errors.capture([&] {
    if (auto b = root.find("base"))
      if (b->as<std::string>() != "seed_reference")
        throw b->error("the only base of a strut-braced wing file is 'seed_reference' (omitted keys take its values)");
  });
  r.text(root, "name", c.name);
  bool resize_wing = false, resize_strut = false;
  if (auto w =
          r.map(root, "wing",
                {"half_span", "root_chord", "tip_chord", "sweep_three_quarter", "dihedral", "root_thickness_ratio",
                 "tip_thickness_ratio", "root_y", "elastic_axis_fraction", "box", "area_ratios", "skin", "material"})) {
    r.quantity(*w, "half_span", D::kLength, c.half_span);
    r.quantity(*w, "root_chord", D::kLength, c.root_chord);
    r.quantity(*w, "tip_chord", D::kLength, c.tip_chord);
    r.quantity(*w, "sweep_three_quarter", D::kAngle, c.sweep_three_quarter);
    r.quantity(*w, "dihedral", D::kAngle, c.dihedral);
    r.number(*w, "root_thickness_ratio", c.root_thickness_ratio);
    r.number(*w, "tip_thickness_ratio", c.tip_thickness_ratio);
    r.quantity(*w, "root_y", D::kLength, c.wing_root_y);
    r.optional_number(*w, "elastic_axis_fraction", "shear_centre", c.elastic_axis_fraction);
    r.box(*w, c.wing_box);
    r.area_ratios(*w, c.wing_area_ratios);
    r.material(*w, c.wing_material);
    if (auto s = w->find("skin")) {
      if (s->is_scalar()) {
        errors.capture([&] {
          if (s->as<std::string>() != "size_reference") throw s->error("expected 'size_reference' or {eta, thickness}");
          resize_wing = true;
        });
      } else {
        s->check_keys({"eta", "thickness"}, errors);
        errors.capture([&] {
          sbw::SkinThicknessTable t;
          t.eta = s->at("eta").as<std::vector<double>>();
          t.thickness = s->quantities("thickness", D::kLength);
          if (t.eta.size() != t.thickness.size())
            throw s->error("eta and thickness must have the same length (" + std::to_string(t.eta.size()) + " vs " +
                           std::to_string(t.thickness.size()) + ")");
          c.wing_skin = t;
        });
      }
    }
  }
  if (auto s = r.map(root, "strut",
                     {"junction", "chord", "thickness_ratio", "axis_fraction", "skin_thickness", "box", "area_ratios",
                      "material", "offset_length", "offset_stiffness_factor", "nonstructural_mass_per_length"})) {
    if (auto j = r.map(*s, "junction", {"span_fraction", "chord_fraction"})) {
      r.number(*j, "span_fraction", c.junction_eta);
      r.optional_number(*j, "chord_fraction", "elastic_axis", c.junction_chord_fraction);
    }
    r.quantity(*s, "chord", D::kLength, c.strut_chord);
    r.number(*s, "thickness_ratio", c.strut_thickness_ratio);
    r.optional_number(*s, "axis_fraction", "shear_centre", c.strut_axis_fraction);
    errors.capture([&] {
      if (auto t = s->find("skin_thickness")) {
        if (t->is_scalar() && t->as<std::string>() == "size_reference")
          resize_strut = true;
        else
          c.strut_skin_thickness = t->as_quantity(D::kLength);
      }
    });
    r.box(*s, c.strut_box);
    r.area_ratios(*s, c.strut_area_ratios);
    r.material(*s, c.strut_material);
    r.quantity(*s, "offset_length", D::kLength, c.offset_length);
    r.number(*s, "offset_stiffness_factor", c.offset_stiffness_factor);
    r.quantity(*s, "nonstructural_mass_per_length", D::kMassPerLength, c.strut_nonstructural_mass_per_length);
  }
  if (auto f = r.map(root, "fuselage", {"junction", "diameter"})) {
    if (auto j = r.map(*f, "junction", {"x", "y", "z"})) {
      r.quantity(*j, "x", D::kLength, c.fuselage_junction_x);
      r.quantity(*j, "y", D::kLength, c.fuselage_junction_y);
      r.quantity(*j, "z", D::kLength, c.fuselage_junction_z);
    }
    r.quantity(*f, "diameter", D::kLength, c.fuselage_diameter);
  }
  if (auto m = r.map(root, "masses",
                     {"nonstructural_areal_density", "nonstructural_chord_position", "nonstructural_radius_of_gyration",
                      "fuel", "point_masses"})) {
    r.number(*m, "nonstructural_areal_density", c.nonstructural_areal_density);
    r.number(*m, "nonstructural_chord_position", c.nonstructural_chord_position);
    r.number(*m, "nonstructural_radius_of_gyration", c.nonstructural_radius_of_gyration);
    if (auto f = r.map(*m, "fuel", {"mass", "outboard_eta"})) {
      r.quantity(*f, "mass", D::kMass, c.fuel_mass);
      r.number(*f, "outboard_eta", c.fuel_outboard_eta);
    }
    errors.capture([&] {
      auto p = m->find("point_masses");
      if (!p) return;
      c.point_masses.clear();
      for (const auto& e : p->elements()) {
        e.check_keys({"name", "eta", "mass", "offset", "inertia"}, errors);
        sbw::WingPointMass w;
        r.text(e, "name", w.name);
        r.number(e, "eta", w.eta);
        r.quantity(e, "mass", D::kMass, w.mass);
        errors.capture([&] {
          if (auto o = e.find("offset")) {
            const auto x = o->as_quantities(D::kLength);
            if (x.size() != 3) throw o->error("expected 3 components");
            w.offset = Eigen::Vector3d(x[0], x[1], x[2]);
          }
          if (auto i = e.find("inertia")) {
            const auto x = i->as_quantities(D::kInertia);
            if (x.size() != 9) throw i->error("expected 9 components (row-major 3x3)");
            for (int k = 0; k < 9; ++k) w.inertia(k / 3, k % 3) = x[static_cast<std::size_t>(k)];
          }
        });
        c.point_masses.push_back(w);
      }
    });
  }
  if (auto a = r.map(root, "aircraft",
                     {"gross_weight", "reference_area", "cruise_mach", "cruise_altitude", "slack_load_factor",
                      "strut_force_target"})) {
    r.quantity(*a, "gross_weight", D::kForce, c.gross_weight);
    r.quantity(*a, "reference_area", D::kArea, c.reference_area);
    r.number(*a, "cruise_mach", c.cruise_mach);
    r.quantity(*a, "cruise_altitude", D::kLength, c.cruise_altitude);
    r.number(*a, "slack_load_factor", c.slack_load_factor);
    errors.capture([&] {
      auto t = a->find("strut_force_target");
      if (!t) return;
      if (t->is_scalar() && t->as<std::string>() == "none")
        c.strut_force_target.reset();
      else
        c.strut_force_target = t->as_quantity(D::kForce);
    });
  }
  if (auto a = r.map(root, "analysis", {"altitude", "n_modes", "structural_damping", "compressive_force"})) {
    r.quantity(*a, "altitude", D::kLength, c.analysis_altitude);
    r.integer(*a, "n_modes", c.n_modes);
    r.number(*a, "structural_damping", c.structural_damping);
    r.boolean(*a, "compressive_force", c.compressive_force);
  }
  if ((resize_wing || resize_strut) && errors.empty()) {
    errors.capture([&] {
      try {
        const sbw::SkinSizing z = sbw::size_reference_skins(c);
        if (resize_wing) c.wing_skin = z.wing;
        if (resize_strut) c.strut_skin_thickness = z.strut_thickness;
      } catch (const ArgumentError& e) {
        throw root.error(std::string("skin sizing (size_reference): ") + e.what());
      }
    });
  }
  return c;
}

namespace {
sbw::SbwConfiguration read(const YamlDocument& doc) {
  ErrorCollector errors;
  const YamlView root = doc.root();
  sbw::SbwConfiguration c = read_sbw_configuration(root, errors);
  if (errors.empty()) {
    errors.capture([&] {
      try {
        c.validate();
      } catch (const ArgumentError& e) {
        throw root.error(std::string("strut-braced wing: ") + e.what());
      }
    });
  }
  errors.throw_if_any();
  return c;
}
}  // namespace

sbw::SbwConfiguration read_sbw_yaml_file(const std::filesystem::path& path) {
  return read(YamlDocument::load_file(path));
}

sbw::SbwConfiguration read_sbw_yaml_string(std::string_view text, const std::string& display_name) {
  return read(YamlDocument::load_string(text, display_name));
}

std::string sbw_to_yaml(const sbw::SbwConfiguration& c) {
  std::ostringstream o;
  auto box = [&](const section::HexagonalBoxLayout& b, const char* ind) {
    o << ind << "box: {front_spar: " << num(b.front_spar) << ", apex: " << num(b.apex)
      << ", rear_spar: " << num(b.rear_spar) << "}\n";
  };
  auto ratios = [&](const section::AreaRatioTable& t, const char* ind) {
    o << ind << "area_ratios:\n" << ind << "  eta: " << list(t.eta) << "\n";
    const auto& names = section::hexagonal_component_names();
    for (std::size_t i = 0; i < names.size(); ++i) o << ind << "  " << names[i] << ": " << list(t.ratio[i]) << "\n";
  };
  auto material = [&](const section::Material& m, const char* ind) {
    o << ind << "material: {name: " << quoted(m.name) << ", youngs_modulus: " << q(m.youngs_modulus, "Pa")
      << ", shear_modulus: " << q(m.shear_modulus, "Pa") << ", density: " << q(m.density, "kg/m^3")
      << ", allowable_stress: " << q(m.allowable_stress, "Pa") << "}\n";
  };
  o << "# strut-braced wing configuration (brace; SI, every field)\n";
  o << "base: seed_reference\nname: " << quoted(c.name) << "\n";
  o << "wing:\n  half_span: " << q(c.half_span, "m") << "\n  root_chord: " << q(c.root_chord, "m")
    << "\n  tip_chord: " << q(c.tip_chord, "m") << "\n  sweep_three_quarter: " << q(c.sweep_three_quarter, "rad")
    << "\n  dihedral: " << q(c.dihedral, "rad") << "\n  root_thickness_ratio: " << num(c.root_thickness_ratio)
    << "\n  tip_thickness_ratio: " << num(c.tip_thickness_ratio) << "\n  root_y: " << q(c.wing_root_y, "m")
    << "\n  elastic_axis_fraction: "
    << (c.elastic_axis_fraction ? num(*c.elastic_axis_fraction) : std::string("shear_centre")) << "\n";
  box(c.wing_box, "  ");
  ratios(c.wing_area_ratios, "  ");
  o << "  skin:\n    eta: " << list(c.wing_skin.eta) << "\n    thickness: " << list(c.wing_skin.thickness)
    << "   # [m]\n";
  material(c.wing_material, "  ");
  o << "strut:\n  junction: {span_fraction: " << num(c.junction_eta) << ", chord_fraction: "
    << (c.junction_chord_fraction ? num(*c.junction_chord_fraction) : std::string("elastic_axis")) << "}\n";
  o << "  chord: " << q(c.strut_chord, "m") << "\n  thickness_ratio: " << num(c.strut_thickness_ratio)
    << "\n  axis_fraction: " << (c.strut_axis_fraction ? num(*c.strut_axis_fraction) : std::string("shear_centre"))
    << "\n  skin_thickness: " << q(c.strut_skin_thickness, "m") << "\n";
  box(c.strut_box, "  ");
  ratios(c.strut_area_ratios, "  ");
  material(c.strut_material, "  ");
  o << "  offset_length: " << q(c.offset_length, "m")
    << "\n  offset_stiffness_factor: " << num(c.offset_stiffness_factor)
    << "\n  nonstructural_mass_per_length: " << q(c.strut_nonstructural_mass_per_length, "kg/m") << "\n";
  o << "fuselage:\n  junction: {x: " << q(c.fuselage_junction_x, "m") << ", y: " << q(c.fuselage_junction_y, "m")
    << ", z: " << q(c.fuselage_junction_z, "m") << "}\n  diameter: " << q(c.fuselage_diameter, "m") << "\n";
  o << "masses:\n  nonstructural_areal_density: " << num(c.nonstructural_areal_density) << "   # [kg/m^2]\n"
    << "  nonstructural_chord_position: " << num(c.nonstructural_chord_position) << "   # fraction of the chord\n"
    << "  nonstructural_radius_of_gyration: " << num(c.nonstructural_radius_of_gyration)
    << "   # about its centre, fraction of the chord\n"
    << "  fuel: {mass: " << q(c.fuel_mass, "kg") << ", outboard_eta: " << num(c.fuel_outboard_eta) << "}\n"
    << "  point_masses:" << (c.point_masses.empty() ? " []" : "") << "\n";
  for (const auto& p : c.point_masses) {
    o << "    - {name: " << quoted(p.name) << ", eta: " << num(p.eta) << ", mass: " << q(p.mass, "kg")
      << ", offset: " << list({p.offset.x(), p.offset.y(), p.offset.z()}) << ", inertia: [";
    for (int k = 0; k < 9; ++k) o << (k ? ", " : "") << num(p.inertia(k / 3, k % 3));
    o << "]}\n";
  }
  o << "aircraft:\n  gross_weight: " << q(c.gross_weight, "N") << "\n  reference_area: " << q(c.reference_area, "m^2")
    << "\n  cruise_mach: " << num(c.cruise_mach) << "\n  cruise_altitude: " << q(c.cruise_altitude, "m")
    << "\n  slack_load_factor: " << num(c.slack_load_factor)
    << "\n  strut_force_target: " << (c.strut_force_target ? q(*c.strut_force_target, "N") : std::string("none"))
    << "\n";
  o << "analysis:\n  altitude: " << q(c.analysis_altitude, "m") << "\n  n_modes: " << c.n_modes
    << "\n  structural_damping: " << num(c.structural_damping)
    << "\n  compressive_force: " << (c.compressive_force ? "true" : "false") << "\n";
  return o.str();
}

}  // namespace brace::io
