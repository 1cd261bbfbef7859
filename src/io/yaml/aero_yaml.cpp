#include "brace/io/yaml/aero_yaml.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "brace/core/error.hpp"
#include "brace/io/yaml/yaml_input.hpp"
#include "brace/core/text.hpp"
#include "io/detail/model_common.hpp"
#include "io/detail/suggest.hpp"

namespace brace::io {

namespace {
using geometry::Spacing;

std::string fmt_number(double v) { return format_g(v, 10); }

Eigen::Vector3d read_vector(const YamlView& v, Dimension dim) { return detail::read_vector3(v, dim); }

Spacing read_spacing(const YamlView& v) {
  v.check_keys({"n", "spacing", "fractions"});
  Spacing s;
  if (auto f = v.find("fractions")) {
    if (v.has("n") || v.has("spacing")) throw v.error("give either 'fractions' or 'n' with 'spacing', not both");
    s.kind = Spacing::Kind::kUser;
    s.fractions = f->as<std::vector<double>>();
    try {
      (void)s.points();
    } catch (const ArgumentError& e) {
      throw f->error(e.what());
    }
    return s;
  }
  s.n = v.required<int>("n");
  if (s.n < 1) throw v.at("n").error("the number of panels must be >= 1");
  const std::string k = v.optional<std::string>("spacing", "uniform");
  if (k == "uniform") s.kind = Spacing::Kind::kUniform;
  else if (k == "cosine") s.kind = Spacing::Kind::kCosine;
  else if (k == "sine") s.kind = Spacing::Kind::kSine;
  else throw v.at("spacing").error("spacing must be uniform, cosine or sine (or give 'fractions'), got '" + k + "'");
  return s;
}

geometry::Camber read_camber(const YamlView& v) {
  if (v.is_scalar()) {
    std::string s = v.as<std::string>();
    if (s == "flat") return {};
    std::string digits = s;
    if (digits.rfind("NACA", 0) == 0) digits = digits.substr(4);
    while (!digits.empty() && digits.front() == ' ') digits.erase(digits.begin());
    try {
      return geometry::Camber::naca(digits);
    } catch (const ArgumentError& e) {
      throw v.error(std::string(e.what()) + " (write e.g. \"NACA 2412\", \"NACA 23012\", \"flat\" or {x: [...], z: [...]})");
    }
  }
  v.check_keys({"x", "z"});
  try {
    return geometry::Camber::table(v.required<std::vector<double>>("x"), v.required<std::vector<double>>("z"));
  } catch (const ArgumentError& e) {
    throw v.error(e.what());
  }
}

class Reader {
 public:
  explicit Reader(const YamlDocument& doc) : root_(doc.root()) {}

  AeroInput read(const std::string& source, bool required) {
    AeroInput in;
    in.source = source;
    detail::check_top_level(root_, errors_);
    errors_.capture([&] { in.name = root_.optional<std::string>("name", ""); });
    auto aero = root_.find("aerodynamics");
    if (!aero && !required) {
      errors_.throw_if_any();
      in.present = false;
      return in;
    }
    if (!aero) throw InputError(SourceLocation{source, 0, 0, "aerodynamics"}, "the model has no 'aerodynamics' section");
    const YamlView a = *aero;
    a.check_keys({"symmetry", "reference", "theory", "wake", "surfaces", "conditions", "unsteady"}, errors_);
    errors_.capture([&] {
      const std::string s = a.optional<std::string>("symmetry", "none");
      if (s == "none") in.symmetry = geometry::Symmetry::kNone;
      else if (s == "symmetric") in.symmetry = geometry::Symmetry::kSymmetric;
      else if (s == "antisymmetric") in.symmetry = geometry::Symmetry::kAntisymmetric;
      else throw a.at("symmetry").error("symmetry must be none, symmetric or antisymmetric, got '" + s + "'");
    });
    errors_.capture([&] {
      const std::string t = a.optional<std::string>("theory", "near_field");
      if (t == "near_field") in.vlm.theory = aero::VlmOptions::Theory::kNearField;
      else if (t == "linear") in.vlm.theory = aero::VlmOptions::Theory::kLinear;
      else throw a.at("theory").error("theory must be near_field or linear, got '" + t + "'");
    });
    errors_.capture([&] {
      const std::string w = a.optional<std::string>("wake", "body_x");
      if (w == "body_x") in.vlm.wake = aero::VlmOptions::Wake::kBodyX;
      else if (w == "freestream") in.vlm.wake = aero::VlmOptions::Wake::kFreestream;
      else throw a.at("wake").error("wake must be body_x or freestream, got '" + w + "'");
    });
    if (auto r = a.find("reference"))
      errors_.capture([&] {
        r->check_keys({"area", "chord", "span", "moment_point"});
        aero::ReferenceValues ref;
        ref.area = r->quantity("area", Dimension::kArea);
        ref.chord = r->quantity("chord", Dimension::kLength);
        ref.span = r->quantity("span", Dimension::kLength);
        if (!(ref.area > 0 && ref.chord > 0 && ref.span > 0)) throw r->error("area, chord and span must be > 0");
        if (auto m = r->find("moment_point")) ref.moment_point = read_vector(*m, Dimension::kLength);
        in.reference = ref;
      });
    if (auto s = a.find("surfaces")) {
      for (const YamlView& v : s->elements())
        errors_.capture([&] {
          in.surfaces.push_back(read_surface(v));
          in.surface_locations.push_back(v.location());
        });
    } else {
      errors_.add(a.error("missing 'surfaces'"));
    }
    if (auto c = a.find("conditions"))
      for (const YamlView& v : c->elements()) errors_.capture([&] { in.conditions.push_back(read_condition(v, in)); });
    if (auto u = a.find("unsteady")) in.unsteady = read_unsteady(*u);
    errors_.throw_if_any();
    return in;
  }

 private:
  geometry::LiftingSurface read_surface(const YamlView& v) {
    v.check_keys({"name", "sections", "chordwise", "spanwise", "controls"});
    geometry::LiftingSurface s;
    s.name = v.required<std::string>("name");
    if (!names_.insert(s.name).second) throw v.at("name").error("surface name '" + s.name + "' is used twice");
    for (const YamlView& sv : v.at("sections").elements()) {
      sv.check_keys({"leading_edge", "chord", "incidence", "camber"});
      geometry::Section sec;
      sec.leading_edge = read_vector(sv.at("leading_edge"), Dimension::kLength);
      sec.chord = sv.quantity("chord", Dimension::kLength);
      sec.incidence = sv.optional_quantity("incidence", Dimension::kAngle, 0.0);
      if (auto c = sv.find("camber")) sec.camber = read_camber(*c);
      s.sections.push_back(sec);
    }
    if (auto c = v.find("chordwise")) s.chordwise = read_spacing(*c);
    const YamlView sp = v.at("spanwise");
    const std::size_t bays = s.sections.empty() ? 0 : s.sections.size() - 1;
    if (sp.is_sequence()) {
      for (const YamlView& e : sp.elements()) s.spanwise.push_back(read_spacing(e));
      if (s.spanwise.size() != bays)
        throw sp.error("a list of spanwise spacings needs one per bay between sections: " + std::to_string(bays) + ", got " +
                       std::to_string(s.spanwise.size()));
    } else {
      const Spacing one = read_spacing(sp);
      s.spanwise.assign(bays, one);
    }
    if (auto cl = v.find("controls"))
      for (const YamlView& c : cl->elements()) {
        c.check_keys({"name", "hinge", "span_start", "span_end"});
        geometry::ControlSurface cs;
        cs.name = c.required<std::string>("name");
        if (!controls_.insert(cs.name).second) throw c.at("name").error("control name '" + cs.name + "' is used twice");
        cs.hinge_chord_fraction = c.required<double>("hinge");
        cs.span_start = c.optional<double>("span_start", 0.0);
        cs.span_end = c.optional<double>("span_end", 1.0);
        s.controls.push_back(cs);
      }
    return s;
  }

  NamedCondition read_condition(const YamlView& v, const AeroInput& in) {
    v.check_keys({"name", "mach", "alpha", "beta", "velocity", "density", "rates", "rotation_center", "controls"});
    NamedCondition c;
    c.name = v.required<std::string>("name");
    for (const auto& other : in.conditions)
      if (other.name == c.name) throw v.at("name").error("condition '" + c.name + "' is defined twice");
    c.mach = v.optional<double>("mach", 0.0);
    if (!(c.mach >= 0.0 && c.mach < 1.0)) throw v.at("mach").error("mach must be in [0, 1) for subsonic lifting-surface theory");
    c.condition.alpha = v.optional_quantity("alpha", Dimension::kAngle, 0.0);
    c.condition.beta = v.optional_quantity("beta", Dimension::kAngle, 0.0);
    c.condition.velocity = v.optional_quantity("velocity", Dimension::kVelocity, 1.0);
    c.condition.density = v.optional_quantity("density", Dimension::kDensity, 1.0);
    if (!(c.condition.velocity > 0 && c.condition.density > 0)) throw v.error("velocity and density must be > 0");
    if (auto r = v.find("rates")) c.condition.rates = read_vector(*r, Dimension::kAngularVelocity);
    if (auto r = v.find("rotation_center")) c.condition.rotation_center = read_vector(*r, Dimension::kLength);
    if (auto cs = v.find("controls"))
      for (const std::string& k : cs->keys()) {
        if (!controls_.count(k)) throw cs->at(k).error("control '" + k + "' is not defined on any surface");
        c.condition.controls[k] = cs->quantity(k, Dimension::kAngle);
      }
    if (in.symmetry == geometry::Symmetry::kSymmetric &&
        (c.condition.beta != 0 || c.condition.rates.x() != 0 || c.condition.rates.z() != 0))
      throw v.error("a symmetric half model cannot carry sideslip, roll or yaw rate");
    return c;
  }

  // A piecewise-linear table of `key` (values of dimension `dim`) against |y|, constant beyond its ends.
  static std::function<double(double)> read_table(const YamlView& t, const char* key, Dimension dim) {
    t.check_keys({"y", key});
    const std::vector<double> y = t.quantities("y", Dimension::kLength);
    const std::vector<double> v = t.quantities(key, dim);
    if (y.size() < 2 || y.size() != v.size())
      throw t.error(std::string("a table needs 'y' and '") + key + "' of the same length, at least 2 (got " +
                    std::to_string(y.size()) + " and " + std::to_string(v.size()) + ")");
    for (std::size_t i = 0; i < y.size(); ++i) {
      if (y[i] < 0.0) throw t.at("y").error("y must be >= 0 (the table is a function of |y|)");
      if (i > 0 && !(y[i] > y[i - 1])) throw t.at("y").error("y must increase strictly");
    }
    return [y, v](double yy) {
      const double a = std::abs(yy);
      if (a <= y.front()) return v.front();
      if (a >= y.back()) return v.back();
      std::size_t i = 1;
      while (y[i] < a) ++i;
      const double f = (a - y[i - 1]) / (y[i] - y[i - 1]);
      return v[i - 1] + f * (v[i] - v[i - 1]);
    };
  }

  aero::Motion read_motion(const YamlView& v) {
    const std::string type = v.required<std::string>("type");
    const std::string name = v.required<std::string>("name");
    if (name.empty()) throw v.at("name").error("a motion needs a non-empty name");
    if (!motions_.insert(name).second) throw v.at("name").error("motion name '" + name + "' is used twice");
    if (type == "plunge") {
      v.check_keys({"name", "type", "amplitude"});
      return aero::Motion::plunge(name, v.optional_quantity("amplitude", Dimension::kLength, 1.0));
    }
    if (type == "pitch") {
      v.check_keys({"name", "type", "amplitude", "axis_point", "axis_direction"});
      Eigen::Vector3d p = Eigen::Vector3d::Zero(), d = Eigen::Vector3d::UnitY();
      if (auto a = v.find("axis_point")) p = read_vector(*a, Dimension::kLength);
      if (auto a = v.find("axis_direction")) {
        d = read_vector(*a, Dimension::kDimensionless);
        if (!(d.norm() > 0.0)) throw a->error("axis_direction must be a non-zero vector");
      }
      return aero::Motion::pitch(name, v.optional_quantity("amplitude", Dimension::kAngle, 1.0), p, d);
    }
    if (type == "control") {
      v.check_keys({"name", "type", "amplitude", "control"});
      const std::string c = v.required<std::string>("control");
      if (!controls_.count(c)) throw v.at("control").error("control '" + c + "' is not defined on any surface");
      return aero::Motion::control_rotation(name, c, v.optional_quantity("amplitude", Dimension::kAngle, 1.0));
    }
    if (type == "shape") {
      v.check_keys({"name", "type", "bending", "torsion", "axis_x"});
      std::function<double(double)> bend, twist;
      if (auto b = v.find("bending")) bend = read_table(*b, "z", Dimension::kLength);
      if (auto t = v.find("torsion")) twist = read_table(*t, "angle", Dimension::kAngle);
      if (!bend && !twist) throw v.error("a shape motion needs 'bending' and/or 'torsion'");
      if (twist && !v.has("axis_x")) throw v.error("a shape with 'torsion' needs 'axis_x', the x of the torsion axis");
      const double xa = v.optional_quantity("axis_x", Dimension::kLength, 0.0);
      return aero::Motion::shape(name, [bend, twist, xa](const Eigen::Vector3d& r) {
        double z = bend ? bend(r.y()) : 0.0;
        if (twist) z -= twist(r.y()) * (r.x() - xa);  // nose-up twist about x = axis_x
        return Eigen::Vector3d(0.0, 0.0, z);
      });
    }
    throw v.at("type").error("motion type must be plunge, pitch, control or shape, got '" + type + "'");
  }

  UnsteadyInput read_unsteady(const YamlView& u) {
    UnsteadyInput r;
    r.location = u.location();
    u.check_keys({"method", "mach", "reference_chord", "reduced_frequencies", "kernel", "strip", "motions"}, errors_);
    errors_.capture([&] {
      const std::string m = u.optional<std::string>("method", "dlm");
      r.method = detail::read_unsteady_method(u, m);
    });
    errors_.capture([&] {
      r.mach = u.optional<double>("mach", 0.0);
      if (!(r.mach >= 0.0 && r.mach < 1.0))
        throw u.at("mach").error("mach must be in [0, 1) for subsonic lifting-surface theory, got " + fmt_number(r.mach));
    });
    errors_.capture([&] {
      if (u.has("reference_chord")) {
        r.reference_chord = u.quantity("reference_chord", Dimension::kLength);
        if (!(*r.reference_chord > 0.0)) throw u.at("reference_chord").error("reference_chord must be > 0");
      }
    });
    errors_.capture([&] {
      const std::string k = u.optional<std::string>("kernel", "desmarais");
      if (k == "desmarais") r.integrals = aero::KernelIntegrals::kDesmarais;
      else if (k == "laschka") r.integrals = aero::KernelIntegrals::kLaschka;
      else if (k == "quadrature") r.integrals = aero::KernelIntegrals::kQuadrature;
      else throw u.at("kernel").error("kernel must be desmarais, laschka or quadrature, got '" + k + "'");
    });
    if (auto s = u.find("strip"))
      errors_.capture([&] {
        s->check_keys({"prandtl_glauert", "lift_slope_factor"});
        r.strip.prandtl_glauert = s->optional<bool>("prandtl_glauert", false);
        r.strip.lift_slope_factor = s->optional<double>("lift_slope_factor", 1.0);
        if (!(r.strip.lift_slope_factor > 0.0)) throw s->at("lift_slope_factor").error("lift_slope_factor must be > 0");
      });
    r.strip.mach = r.mach;
    if (auto ks = u.find("reduced_frequencies")) {
      errors_.capture([&] {
        const std::vector<YamlView> el = ks->elements();
        if (el.empty()) throw ks->error("reduced_frequencies needs at least one value");
        for (const YamlView& e : el)
          errors_.capture([&] {
            const double k = e.as<double>();
            if (!(k >= 0.0)) throw e.error("a reduced frequency must be >= 0 (k = omega b / U), got " + fmt_number(k));
            r.reduced_frequencies.push_back(k);
          });
      });
    } else {
      errors_.add(u.error("missing required key 'reduced_frequencies'"));
    }
    if (auto ms = u.find("motions")) {
      errors_.capture([&] {
        const std::vector<YamlView> el = ms->elements();
        if (el.empty()) throw ms->error("motions needs at least one motion");
        for (const YamlView& e : el)
          errors_.capture([&] {
            r.motions.push_back(read_motion(e));
            r.motion_types.push_back(e.required<std::string>("type"));
            r.motion_locations.push_back(e.location());
          });
      });
    } else {
      errors_.add(u.error("missing required key 'motions'"));
    }
    return r;
  }

  YamlView root_;
  ErrorCollector errors_;
  std::set<std::string> motions_;
  std::set<std::string> names_, controls_;
};
}  // namespace

geometry::Mesh build_mesh(const AeroInput& in) {
  try {
    return geometry::build_mesh(in.surfaces, in.symmetry);
  } catch (const InputErrors& e) {
    std::vector<InputError> located;
    for (const InputError& x : e.errors()) {
      SourceLocation where = x.where();
      where.file = in.source;
      for (std::size_t k = 0; k < in.surfaces.size() && k < in.surface_locations.size(); ++k)
        if (where.path.find("surface '" + in.surfaces[k].name + "'") != std::string::npos) {
          where.line = in.surface_locations[k].line;
          where.column = in.surface_locations[k].column;
          break;
        }
      located.emplace_back(where, x.rule());
    }
    throw InputErrors(std::move(located));
  }
}

AeroInput read_aero_yaml_file(const std::filesystem::path& path, bool required) {
  return Reader(YamlDocument::load_file(path)).read(path.string(), required);
}
AeroInput read_aero_yaml_string(std::string_view text, const std::string& display_name, bool required) {
  return Reader(YamlDocument::load_string(text, display_name)).read(display_name, required);
}

}  // namespace brace::io
