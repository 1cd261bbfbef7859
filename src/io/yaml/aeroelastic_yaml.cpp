#include "brace/io/yaml/aeroelastic_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/core/error.hpp"
#include "brace/io/yaml/yaml_input.hpp"
#include "brace/core/text.hpp"
#include "io/detail/model_common.hpp"

namespace brace::io {

namespace {
using aeroelastic::FlutterMethod;

std::string num(double v) { return format_g(v, 10); }

// A list of quantities: a sequence ("[50 m/s, 60 m/s]"), a single scalar, or a range map
// {from, to, step} / {from, to, n} (both ends included; step and n exclusive).
std::vector<double> read_values(const YamlView& v, Dimension dim) {
  if (v.is_sequence()) {
    std::vector<double> x = v.as_quantities(dim);
    if (x.empty()) throw v.error("the list is empty");
    return x;
  }
  if (v.is_scalar()) return {v.as_quantity(dim)};
  v.check_keys({"from", "to", "step", "n"});
  const double a = v.quantity("from", dim), b = v.quantity("to", dim);
  if (v.has("step") == v.has("n")) throw v.error("a range needs 'from', 'to' and one of 'step' or 'n'");
  std::vector<double> x;
  if (v.has("n")) {
    const int n = v.required<int>("n");
    if (n < 2) throw v.at("n").error("a range needs n >= 2 values, got " + std::to_string(n));
    for (int i = 0; i < n; ++i) x.push_back(a + (b - a) * i / (n - 1));
    return x;
  }
  const double h = v.quantity("step", dim);
  if (!(h > 0.0)) throw v.at("step").error("step must be > 0, got " + num(h));
  if (!(b >= a)) throw v.at("to").error("'to' (" + num(b) + ") must not be below 'from' (" + num(a) + ")");
  const auto n = static_cast<long>(std::floor((b - a) / h * (1.0 + 1e-12) + 1e-9));
  if (n > 100000) throw v.error("the range has " + std::to_string(n + 1) + " values; at most 100001");
  for (long i = 0; i <= n; ++i) x.push_back(a + h * static_cast<double>(i));
  if (b - x.back() > 1e-9 * std::max(1.0, std::abs(b))) x.push_back(b);
  return x;
}

// The element views of a value read by read_values, to locate an error at one element.
YamlView element_or_self(const YamlView& v, std::size_t i) {
  if (v.is_sequence()) {
    const auto el = v.elements();
    if (i < el.size()) return el[i];
  }
  return v;
}

void check_increasing(const YamlView& v, const std::vector<double>& x, const std::string& what, Dimension dim) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      throw element_or_self(v, i).error(what + " must increase strictly: entry " + std::to_string(i) + " (" +
                                        num(x[i]) + " " + std::string(si_unit(dim)) + ") follows " + num(x[i - 1]) +
                                        " " + std::string(si_unit(dim)));
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.push_back(cur), cur.clear();
    else if (c != '\r')
      cur += c;
  }
  out.push_back(cur);
  for (auto& s : out) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return out;
}

class Reader {
 public:
  Reader(const YamlDocument& doc, std::filesystem::path base) : root_(doc.root()), base_(std::move(base)) {}

  AeroelasticInput read(const std::string& source, bool required) {
    AeroelasticInput in;
    in.source = source;
    detail::check_top_level(root_, errors_);
    auto ae = root_.find("aeroelastic");
    if (!ae && !required) {
      errors_.throw_if_any();
      in.present = false;
      return in;
    }
    if (!ae) throw InputError(SourceLocation{source, 0, 0, "aeroelastic"}, "the model has no 'aeroelastic' section");
    const YamlView a = *ae;
    in.location = a.location();
    a.check_keys({"modes", "splines", "gaf", "structural_damping", "flutter", "divergence"}, errors_);
    if (auto m = a.find("modes"))
      errors_.capture([&] { in.modes = read_modes(*m); });
    else
      errors_.add(a.error("missing required key 'modes'"));
    if (in.modes.source == AeroelasticModesInput::Source::kStructure) {
      if (auto s = a.find("splines")) {
        errors_.capture([&] {
          const auto el = s->elements();
          if (el.empty()) throw s->error("splines needs at least one spline");
          for (const YamlView& e : el) errors_.capture([&] { in.splines.push_back(read_spline(e)); });
        });
      } else {
        errors_.add(a.error("missing required key 'splines' (the modes come from the structure)"));
      }
    } else if (a.has("splines")) {
      errors_.add(
          a.at("splines").error("modes from a file of points are interpolated by the plate spline of "
                                "'modes'; 'splines' connects structural nodes and is not used here"));
    }
    if (auto g = a.find("gaf"))
      errors_.capture([&] { in.gaf = read_gaf(*g); });
    else
      errors_.add(a.error("missing required key 'gaf'"));
    if (auto d = a.find("structural_damping")) errors_.capture([&] { in.damping = read_damping(*d); });
    errors_.capture([&] { in.divergence = a.optional<bool>("divergence", true); });
    if (auto f = a.find("flutter")) {
      errors_.capture([&] {
        const auto el = f->elements();
        if (el.empty()) throw f->error("flutter needs at least one condition");
        for (const YamlView& e : el) errors_.capture([&] { in.flutter.push_back(read_condition(e, in)); });
      });
    } else {
      errors_.add(a.error("missing required key 'flutter'"));
    }
    errors_.throw_if_any();
    return in;
  }

 private:
  AeroelasticModesInput read_modes(const YamlView& v) {
    AeroelasticModesInput m;
    m.location = v.location();
    if (v.has("file")) {
      m.source = AeroelasticModesInput::Source::kPoints;
      v.check_keys({"file", "columns", "unit", "frequencies", "generalized_masses", "merge_distance", "dz", "use"},
                   errors_);
      read_points(v, m);
    } else {
      v.check_keys({"n_modes", "solver", "preload", "use"}, errors_);
      errors_.capture([&] {
        m.options.n_modes = v.optional<int>("n_modes", 10);
        if (m.options.n_modes < 1) throw v.at("n_modes").error("n_modes must be >= 1");
      });
      errors_.capture([&] {
        const std::string s = v.optional<std::string>("solver", "automatic");
        if (s == "automatic")
          m.options.solver = structure::ModesOptions::Solver::kAutomatic;
        else if (s == "sparse")
          m.options.solver = structure::ModesOptions::Solver::kSparse;
        else if (s == "dense")
          m.options.solver = structure::ModesOptions::Solver::kDense;
        else
          throw v.at("solver").error("solver must be automatic, sparse or dense, got '" + s + "'");
      });
      if (auto p = v.find("preload"))
        errors_.capture([&] {
          p->check_keys({"load_case", "factor", "form"});
          m.options.preload_case = p->required<std::string>("load_case");
          m.options.preload_factor = p->optional<double>("factor", 1.0);
          const std::string f = p->optional<std::string>("form", "refined");
          if (f == "refined")
            m.options.preload_form = structure::GeometricStiffnessForm::kRefined;
          else if (f == "standard")
            m.options.preload_form = structure::GeometricStiffnessForm::kStandard;
          else
            throw p->at("form").error("form must be refined or standard, got '" + f + "'");
        });
    }
    if (auto u = v.find("use"))
      errors_.capture([&] {
        const int available = m.source == AeroelasticModesInput::Source::kStructure
                                  ? m.options.n_modes
                                  : static_cast<int>(m.points.frequency_hz.size());
        std::set<int> seen;
        const auto el = u->elements();
        if (el.empty()) throw u->error("use needs at least one mode number");
        for (const YamlView& e : el) {
          const int i = e.as<int>();
          if (i < 1 || i > available)
            throw e.error(
                "mode " + std::to_string(i) + " requested but " + std::to_string(available) + " modes are " +
                (m.source == AeroelasticModesInput::Source::kStructure ? "computed (n_modes)" : "in the file") +
                "; mode numbers start at 1");
          if (!seen.insert(i).second) throw e.error("mode " + std::to_string(i) + " is listed twice");
          m.selected.push_back(i - 1);
        }
      });
    return m;
  }

  void read_points(const YamlView& v, AeroelasticModesInput& m) {
    double unit = 1.0;
    errors_.capture([&] {
      if (auto u = v.find("unit")) {
        try {
          unit = to_si(1.0, u->as<std::string>(), Dimension::kLength);
        } catch (const InputError& e) {
          throw u->error(e.rule());
        }
      }
    });
    std::string cx = "x", cy = "y", cz = "z";
    errors_.capture([&] {
      if (auto c = v.find("columns")) {
        c->check_keys({"x", "y", "z", "modes"});
        cx = c->optional<std::string>("x", cx);
        cy = c->optional<std::string>("y", cy);
        cz = c->optional<std::string>("z", cz);
        if (c->has("modes")) m.mode_columns = c->required<std::vector<std::string>>("modes");
      }
    });
    errors_.capture([&] {
      const auto f = v.quantities("frequencies", Dimension::kFrequency);
      m.points.frequency_hz = Eigen::Map<const Eigen::VectorXd>(f.data(), static_cast<Eigen::Index>(f.size()));
      for (std::size_t i = 0; i < f.size(); ++i)
        if (!(f[i] > 0.0))
          throw element_or_self(v.at("frequencies"), i).error("frequency " + std::to_string(i + 1) + " must be > 0");
    });
    errors_.capture([&] {
      const auto g = v.quantities("generalized_masses", Dimension::kMass);
      m.points.generalized_mass = Eigen::Map<const Eigen::VectorXd>(g.data(), static_cast<Eigen::Index>(g.size()));
      for (std::size_t i = 0; i < g.size(); ++i)
        if (!(g[i] > 0.0))
          throw element_or_self(v.at("generalized_masses"), i)
              .error("generalized mass " + std::to_string(i + 1) + " must be > 0");
    });
    errors_.capture([&] {
      m.points.merge_distance = v.optional_quantity("merge_distance", Dimension::kLength, 1e-6);
      if (!(m.points.merge_distance >= 0.0)) throw v.at("merge_distance").error("merge_distance must be >= 0");
      m.points.dz_smoothing = v.optional_quantity("dz", Dimension::kArea, 0.0);
      if (!(m.points.dz_smoothing >= 0.0)) throw v.at("dz").error("dz must be >= 0");
    });
    errors_.capture([&] {
      const YamlView f = v.at("file");
      const std::filesystem::path rel = f.as<std::string>();
      m.file = rel.is_absolute() ? rel : base_ / rel;
      std::ifstream is(m.file);
      if (!is) throw f.error("cannot read the modes file '" + m.file.string() + "'");
      std::string line;
      if (!std::getline(is, line)) throw f.error("the modes file '" + m.file.string() + "' is empty");
      const auto header = split_csv_line(line);
      auto column = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        if (it == header.end()) {
          std::string all;
          for (const auto& h : header) all += (all.empty() ? "" : ", ") + h;
          throw f.error("the modes file has no column '" + name + "' (its columns: " + all + ")");
        }
        return static_cast<int>(it - header.begin());
      };
      const int ix = column(cx), iy = column(cy), iz = column(cz);
      if (m.mode_columns.empty())
        for (const auto& h : header)
          if (h != cx && h != cy && h != cz) m.mode_columns.push_back(h);
      std::vector<int> im;
      for (const auto& c : m.mode_columns) im.push_back(column(c));
      const auto n_mode = static_cast<Eigen::Index>(im.size());
      if (n_mode != m.points.frequency_hz.size() || n_mode != m.points.generalized_mass.size())
        throw f.error(std::to_string(n_mode) + " mode columns but " + std::to_string(m.points.frequency_hz.size()) +
                      " frequencies and " + std::to_string(m.points.generalized_mass.size()) +
                      " generalized masses: give one of each per mode (columns.modes selects the columns)");
      std::vector<std::vector<double>> rows;
      int line_no = 1;
      while (std::getline(is, line)) {
        ++line_no;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        const auto cells = split_csv_line(line);
        auto value = [&](int c) {
          const SourceLocation where{m.file.string(), line_no, 0, "column '" + header[c] + "'"};
          if (c >= static_cast<int>(cells.size())) throw InputError(where, "the row has too few cells");
          return parse_quantity(cells[c], Dimension::kDimensionless, where);
        };
        std::vector<double> r{value(ix), value(iy), value(iz)};
        for (int c : im) r.push_back(value(c));
        rows.push_back(std::move(r));
      }
      if (rows.size() < 3)
        throw f.error("the modes file needs at least 3 points, it has " + std::to_string(rows.size()));
      m.points.dz.resize(static_cast<Eigen::Index>(rows.size()), n_mode);
      for (std::size_t p = 0; p < rows.size(); ++p) {
        m.points.points.emplace_back(unit * rows[p][0], unit * rows[p][1], unit * rows[p][2]);
        for (Eigen::Index j = 0; j < n_mode; ++j) m.points.dz(static_cast<Eigen::Index>(p), j) = unit * rows[p][3 + j];
      }
    });
  }

  AeroelasticSplineInput read_spline(const YamlView& v) {
    AeroelasticSplineInput s;
    s.location = v.location();
    const std::string type = v.optional<std::string>("type", "beam");
    if (type == "beam")
      s.kind = AeroelasticSplineInput::Kind::kBeam;
    else if (type == "surface")
      s.kind = AeroelasticSplineInput::Kind::kSurface;
    else
      throw v.at("type").error("spline type must be beam (SPLINE2) or surface (SPLINE1), got '" + type + "'");
    if (s.kind == AeroelasticSplineInput::Kind::kBeam)
      v.check_keys(
          {"name", "type", "surface", "strips", "boxes", "nodes", "members", "axis", "dz", "dtor", "dthx", "dthy"});
    else
      v.check_keys({"name", "type", "surface", "strips", "boxes", "nodes", "members", "dz"});
    s.name = v.required<std::string>("name");
    if (!spline_names_.insert(s.name).second) throw v.at("name").error("spline name '" + s.name + "' is used twice");
    const YamlView sf = v.at("surface");
    if (sf.is_sequence())
      s.surfaces = sf.as<std::vector<std::string>>();
    else
      s.surfaces = {sf.as<std::string>()};
    if (s.surfaces.empty()) throw sf.error("a spline needs at least one surface");
    auto range = [&](const char* key) -> std::optional<std::pair<int, int>> {
      auto r = v.find(key);
      if (!r) return std::nullopt;
      const auto x = r->as<std::vector<int>>();
      if (x.size() != 2 || x[0] < 0 || x[1] < x[0])
        throw r->error(std::string(key) + " must be [first, last], 0-based, first <= last");
      return std::pair<int, int>{x[0], x[1]};
    };
    s.strips = range("strips");
    s.boxes = range("boxes");
    if (s.strips && s.boxes) throw v.error("give 'strips' or 'boxes', not both");
    if ((s.strips || s.boxes) && s.surfaces.size() != 1)
      throw v.error("'strips' and 'boxes' count within one surface: name a single surface");
    if (auto n = v.find("nodes"))
      for (int id : n->as<std::vector<int>>()) s.nodes.push_back(structure::NodeId{id});
    if (auto m = v.find("members")) {
      if (m->is_sequence())
        s.members = m->as<std::vector<std::string>>();
      else
        s.members = {m->as<std::string>()};
    }
    if (s.nodes.empty() && s.members.empty()) throw v.error("a spline needs 'nodes' (ids) or 'members' (names)");
    if (auto a = v.find("axis")) {
      a->check_keys({"point", "direction"});
      if (auto p = a->find("point")) s.axis_point = detail::read_vector3(*p, Dimension::kLength);
      if (auto d = a->find("direction")) {
        s.axis_direction = detail::read_vector3(*d, Dimension::kDimensionless);
        if (!(s.axis_direction->norm() > 0.0)) throw d->error("the axis direction must be a non-zero vector");
      }
    }
    if (s.kind == AeroelasticSplineInput::Kind::kSurface) {
      s.dz = v.optional_quantity("dz", Dimension::kArea, 0.0);
    } else {
      s.dz = v.optional_quantity("dz", Dimension::kVolume, 0.0);
      s.dtor = v.optional<double>("dtor", 1.0);
      if (!(s.dtor > 0.0)) throw v.at("dtor").error("dtor (EI/GJ) must be > 0");
      s.dthx = v.optional_quantity("dthx", Dimension::kLength, 0.0);
      s.dthy = v.optional_quantity("dthy", Dimension::kLength, 0.0);
    }
    if (!(s.dz >= 0.0)) throw v.at("dz").error("dz must be >= 0");
    return s;
  }

  GafInput read_gaf(const YamlView& v) {
    GafInput g;
    g.location = v.location();
    v.check_keys(
        {"method", "reference_chord", "mach_numbers", "reduced_frequencies", "kernel", "strip", "gauss_points"},
        errors_);
    errors_.capture([&] {
      const std::string m = v.optional<std::string>("method", "dlm");
      g.method = detail::read_unsteady_method(v, m);
    });
    errors_.capture([&] {
      if (v.has("reference_chord")) {
        g.reference_chord = v.quantity("reference_chord", Dimension::kLength);
        if (!(*g.reference_chord > 0.0)) throw v.at("reference_chord").error("reference_chord must be > 0");
      }
    });
    errors_.capture([&] {
      const YamlView ms = v.at("mach_numbers");
      const std::vector<double> all = read_values(ms, Dimension::kDimensionless);
      for (std::size_t i = 0; i < all.size(); ++i)  // only valid Mach numbers enter the list
        errors_.capture([&] {
          const double M = all[i];
          if (!(M >= 0.0 && M < 1.0))
            throw element_or_self(ms, i).error("mach must be in [0, 1) for subsonic lifting-surface theory, got " +
                                               num(M));
          if (std::find(g.mach_numbers.begin(), g.mach_numbers.end(), M) != g.mach_numbers.end())
            throw element_or_self(ms, i).error("mach " + num(M) + " is listed twice");
          g.mach_numbers.push_back(M);
        });
    });
    errors_.capture([&] {
      const YamlView ks = v.at("reduced_frequencies");
      g.reduced_frequencies = read_values(ks, Dimension::kDimensionless);
      for (std::size_t i = 0; i < g.reduced_frequencies.size(); ++i)
        if (!(g.reduced_frequencies[i] >= 0.0))
          throw element_or_self(ks, i).error("a reduced frequency must be >= 0 (k = omega b / U), got " +
                                             num(g.reduced_frequencies[i]));
      check_increasing(ks, g.reduced_frequencies, "reduced_frequencies", Dimension::kDimensionless);
      if (g.reduced_frequencies.size() < 2) throw ks.error("the table needs at least 2 reduced frequencies");
    });
    errors_.capture([&] {
      const std::string k = v.optional<std::string>("kernel", "desmarais");
      if (k == "desmarais")
        g.integrals = aero::KernelIntegrals::kDesmarais;
      else if (k == "laschka")
        g.integrals = aero::KernelIntegrals::kLaschka;
      else if (k == "quadrature")
        g.integrals = aero::KernelIntegrals::kQuadrature;
      else
        throw v.at("kernel").error("kernel must be desmarais, laschka or quadrature, got '" + k + "'");
    });
    if (auto s = v.find("strip"))
      errors_.capture([&] {
        s->check_keys({"prandtl_glauert", "lift_slope_factor"});
        g.strip.prandtl_glauert = s->optional<bool>("prandtl_glauert", false);
        g.strip.lift_slope_factor = s->optional<double>("lift_slope_factor", 1.0);
        if (!(g.strip.lift_slope_factor > 0.0)) throw s->at("lift_slope_factor").error("lift_slope_factor must be > 0");
      });
    errors_.capture([&] {
      g.gauss_points = v.optional<int>("gauss_points", 0);
      if (g.gauss_points < 0 || g.gauss_points > 64)
        throw v.at("gauss_points").error("gauss_points must be 0 (seed Table 4.1) or 1..64");
    });
    return g;
  }

  static aeroelastic::DampingTable read_damping(const YamlView& v) {
    v.check_keys({"frequencies", "g"});
    aeroelastic::DampingTable t;
    t.frequency_hz = read_values(v.at("frequencies"), Dimension::kFrequency);
    t.g = read_values(v.at("g"), Dimension::kDimensionless);
    if (t.frequency_hz.size() != t.g.size())
      throw v.error("structural_damping needs as many g as frequencies (" + std::to_string(t.frequency_hz.size()) +
                    " and " + std::to_string(t.g.size()) + ")");
    check_increasing(v.at("frequencies"), t.frequency_hz, "structural_damping.frequencies", Dimension::kFrequency);
    return t;
  }

  FlutterConditionInput read_condition(const YamlView& v, const AeroelasticInput& in) {
    v.check_keys({"name", "method", "mach", "density", "altitude", "matched", "velocities", "equivalent_velocities",
                  "reduced_frequencies", "n_modes", "max_iterations", "tolerance"});
    FlutterConditionInput c;
    c.location = v.location();
    c.name = v.required<std::string>("name");
    if (c.name.empty()) throw v.at("name").error("a flutter condition needs a non-empty name");
    if (!condition_names_.insert(c.name).second)
      throw v.at("name").error("flutter condition '" + c.name + "' is defined twice");
    const YamlView mv = v.at("method");
    const std::vector<std::string> methods =
        mv.is_sequence() ? mv.as<std::vector<std::string>>() : std::vector<std::string>{mv.as<std::string>()};
    if (methods.empty()) throw mv.error("give at least one method");
    for (const auto& m : methods) {
      const std::optional<FlutterMethod> parsed = aeroelastic::parse_flutter_method(m);
      if (!parsed)
        throw mv.error("flutter method must be " + aeroelastic::flutter_method_names() +
                       " (p-method on a rational approximation), got '" + m + "'");
      const FlutterMethod f = *parsed;
      if (std::find(c.methods.begin(), c.methods.end(), f) != c.methods.end())
        throw mv.error("method '" + m + "' is listed twice");
      c.methods.push_back(f);
    }
    const bool velocity_method = std::any_of(c.methods.begin(), c.methods.end(), [](FlutterMethod m) {
      return m == FlutterMethod::kPK || m == FlutterMethod::kPRational;
    });
    // the Mach number: one of the GAF table's
    errors_.capture([&] { read_condition_mach(v, in, c); });
    read_condition_rest(v, in, c, velocity_method);
    return c;
  }

  void read_condition_mach(const YamlView& v, const AeroelasticInput& in, FlutterConditionInput& c) {
    if (auto m = v.find("mach")) {
      c.mach = m->as<double>();
      if (!(c.mach >= 0.0 && c.mach < 1.0))
        throw m->error("mach must be in [0, 1) for subsonic lifting-surface theory, got " + num(c.mach));
      if (!in.gaf.mach_numbers.empty() &&
          std::find(in.gaf.mach_numbers.begin(), in.gaf.mach_numbers.end(), c.mach) == in.gaf.mach_numbers.end()) {
        std::string list;
        for (double x : in.gaf.mach_numbers) list += (list.empty() ? "" : ", ") + num(x);
        throw m->error("mach " + num(c.mach) + " has no aerodynamic table: gaf.mach_numbers lists " + list);
      }
    } else if (in.gaf.mach_numbers.size() == 1) {
      c.mach = in.gaf.mach_numbers.front();
    } else if (!in.gaf.mach_numbers.empty()) {
      throw v.error("missing required key 'mach' (gaf.mach_numbers has several)");
    }
  }

  void read_condition_rest(const YamlView& v, const AeroelasticInput& in, FlutterConditionInput& c,
                           bool velocity_method) {
    errors_.capture([&] { read_condition_atmosphere(v, c); });
    errors_.capture([&] { read_condition_velocities(v, c, velocity_method); });
    errors_.capture([&] { read_condition_options(v, in, c); });
  }

  void read_condition_atmosphere(const YamlView& v, FlutterConditionInput& c) {
    // the atmosphere: density, altitude, or matched point
    const int n_atm = (v.has("density") ? 1 : 0) + (v.has("altitude") ? 1 : 0) + (v.has("matched") ? 1 : 0);
    if (n_atm != 1)
      throw v.error("give exactly one of 'density', 'altitude' (ISA) or 'matched' (M a(h) at ISA altitudes)");
    if (auto d = v.find("density")) {
      c.densities = read_values(*d, Dimension::kDensity);
      for (std::size_t i = 0; i < c.densities.size(); ++i)
        if (!(c.densities[i] > 0.0))
          throw element_or_self(*d, i).error("density must be > 0, got " + num(c.densities[i]));
    }
    auto isa = [](const YamlView& where, double h) {
      try {
        return aeroelastic::standard_atmosphere(aeroelastic::GeopotentialAltitude{h});
      } catch (const ArgumentError& e) {
        throw where.error(e.what());
      }
    };
    if (auto h = v.find("altitude")) {
      c.altitudes = read_values(*h, Dimension::kLength);
      for (std::size_t i = 0; i < c.altitudes.size(); ++i)
        c.densities.push_back(isa(element_or_self(*h, i), c.altitudes[i]).density);
    }
    if (auto mt = v.find("matched")) {
      mt->check_keys({"altitudes"});
      const bool only_velocity_methods = std::all_of(c.methods.begin(), c.methods.end(), [](FlutterMethod m) {
        return m == FlutterMethod::kPK || m == FlutterMethod::kPRational;
      });
      if (!only_velocity_methods)
        throw mt->error(
            "a matched-point sweep needs the pk or p method (the K methods fix the density, not the speed)");
      if (v.has("velocities") || v.has("equivalent_velocities"))
        throw mt->error("a matched point sets the velocities (V = M a(h)): remove 'velocities'");
      if (!(c.mach > 0.0)) throw mt->error("a matched point needs mach > 0 (V = M a(h))");
      const YamlView hv = mt->at("altitudes");
      const std::vector<double> hs = read_values(hv, Dimension::kLength);
      std::vector<std::tuple<double, double, double, std::size_t>> pts;  // V, rho, h, index
      for (std::size_t i = 0; i < hs.size(); ++i) {
        const auto s = isa(element_or_self(hv, i), hs[i]);
        pts.emplace_back(c.mach * s.speed_of_sound, s.density, hs[i], i);
      }
      std::sort(pts.begin(), pts.end());
      for (std::size_t i = 1; i < pts.size(); ++i)
        if (!(std::get<0>(pts[i]) > std::get<0>(pts[i - 1]) * (1.0 + 1e-12)))
          throw element_or_self(hv, std::get<3>(pts[i]))
              .error("altitudes " + num(std::get<2>(pts[i - 1])) + " m and " + num(std::get<2>(pts[i])) +
                     " m give the same speed M a(h) = " + num(std::get<0>(pts[i])) +
                     " m/s (the isothermal stratosphere above 11 km, or a repeated altitude); a matched-point sweep "
                     "needs distinct speeds");
      c.matched = true;
      for (const auto& [V, rho, h, i] : pts) {
        c.velocities.push_back(V);
        c.densities.push_back(rho);
        c.altitudes.push_back(h);
      }
    }
  }

  static void read_condition_velocities(const YamlView& v, FlutterConditionInput& c, bool velocity_method) {
    if (c.matched) return;
    // velocities (TAS or EAS)
    if (v.has("velocities") && v.has("equivalent_velocities"))
      throw v.error("give 'velocities' (true airspeeds) or 'equivalent_velocities', not both");
    for (const char* key : {"velocities", "equivalent_velocities"})
      if (auto vv = v.find(key)) {
        c.equivalent = std::string(key) == "equivalent_velocities";
        c.velocities = read_values(*vv, Dimension::kVelocity);
        for (std::size_t i = 0; i < c.velocities.size(); ++i)
          if (!(c.velocities[i] > 0.0))
            throw element_or_self(*vv, i).error("a velocity must be > 0, got " + num(c.velocities[i]) + " m/s");
        check_increasing(*vv, c.velocities, key, Dimension::kVelocity);
      }
    if (velocity_method && c.velocities.empty())
      throw v.error("the pk and p methods need 'velocities' or 'equivalent_velocities' (or 'matched')");
  }

  static void read_condition_options(const YamlView& v, const AeroelasticInput& in, FlutterConditionInput& c) {
    if (auto ks = v.find("reduced_frequencies")) {
      c.reduced_frequencies = read_values(*ks, Dimension::kDimensionless);
      for (std::size_t i = 0; i < c.reduced_frequencies.size(); ++i)
        if (!(c.reduced_frequencies[i] > 0.0))
          throw element_or_self(*ks, i).error("the K method's reduced frequencies must be > 0, got " +
                                              num(c.reduced_frequencies[i]));
    }
    if (auto n = v.find("n_modes")) {
      c.n_track_modes = n->as<int>();
      const int available = in.modes.n_model_modes();
      if (c.n_track_modes < 1) throw n->error("n_modes (branches followed) must be >= 1");
      if (available > 0 && c.n_track_modes > available)
        throw n->error("n_modes = " + std::to_string(c.n_track_modes) +
                       " branches requested but the flutter model has " + std::to_string(available) +
                       " modes (aeroelastic.modes)");
    }
    c.max_iterations = v.optional<int>("max_iterations", 60);
    if (c.max_iterations < 1) throw v.at("max_iterations").error("max_iterations must be >= 1");
    c.tolerance = v.optional<double>("tolerance", 1e-7);
    if (!(c.tolerance > 0.0)) throw v.at("tolerance").error("tolerance must be > 0");
  }

  YamlView root_;
  std::filesystem::path base_;
  ErrorCollector errors_;
  std::set<std::string> spline_names_, condition_names_;
};

// The spline a library message names ("spline 'wing'"), or -1.
int spline_named_in(const std::string& what, const AeroelasticInput& in) {
  int best = -1;
  std::size_t best_len = 0;
  for (std::size_t i = 0; i < in.splines.size(); ++i) {
    const std::string key = "spline '" + in.splines[i].name + "'";
    if (what.find(key) != std::string::npos && key.size() > best_len) best = static_cast<int>(i), best_len = key.size();
  }
  return best;
}

SourceLocation splines_location(const AeroelasticInput& in) {
  SourceLocation w = in.location;
  w.file = in.source;
  w.path = "aeroelastic.splines";
  return w;
}
}  // namespace

int AeroelasticModesInput::n_model_modes() const {
  if (!selected.empty()) return static_cast<int>(selected.size());
  return source == Source::kStructure ? options.n_modes : static_cast<int>(points.frequency_hz.size());
}


AeroelasticInput read_aeroelastic_yaml_file(const std::filesystem::path& path, bool required) {
  return Reader(YamlDocument::load_file(path), path.parent_path()).read(path.string(), required);
}

AeroelasticInput read_aeroelastic_yaml_string(std::string_view text, const std::string& display_name,
                                              const std::filesystem::path& base_directory, bool required) {
  return Reader(YamlDocument::load_string(text, display_name), base_directory).read(display_name, required);
}

ResolvedSplines resolve_splines(const AeroelasticInput& in, const geometry::Mesh& mesh,
                                const StructureInput& structure) {
  ResolvedSplines out;
  ErrorCollector errors;
  for (const AeroelasticSplineInput& s : in.splines)
    errors.capture([&] {
      auto fail = [&](const std::string& rule) {
        SourceLocation w = s.location;
        w.file = in.source;
        throw InputError(w, "spline '" + s.name + "': " + rule);
      };
      std::vector<int> panels;
      for (const std::string& name : s.surfaces) {
        const auto it = std::find(mesh.surface_names.begin(), mesh.surface_names.end(), name);
        if (it == mesh.surface_names.end()) {
          std::string all;
          for (const auto& n : mesh.surface_names) all += (all.empty() ? "" : ", ") + n;
          fail("surface '" + name + "' is not an aerodynamic surface (the surfaces: " + all + ")");
        }
        const int surface = static_cast<int>(it - mesh.surface_names.begin());
        std::vector<int> strips;  // mesh strip indices of the surface, in order
        for (std::size_t k = 0; k < mesh.strips.size(); ++k)
          if (mesh.strips[k].surface == surface) strips.push_back(static_cast<int>(k));
        int local_box = 0;
        for (int j = 0; j < mesh.n_panel(); ++j) {
          const geometry::Panel& p = mesh.panels[j];
          if (p.surface != surface) continue;
          const int local_strip = static_cast<int>(std::find(strips.begin(), strips.end(), p.strip) - strips.begin());
          const bool in_range = s.strips  ? (local_strip >= s.strips->first && local_strip <= s.strips->second)
                                : s.boxes ? (local_box >= s.boxes->first && local_box <= s.boxes->second)
                                          : true;
          if (in_range) panels.push_back(j);
          ++local_box;
        }
        if (s.strips && s.strips->second >= static_cast<int>(strips.size()))
          fail("strips [" + std::to_string(s.strips->first) + ", " + std::to_string(s.strips->second) +
               "] is outside surface '" + name + "' (strips 0.." + std::to_string(strips.size() - 1) + ")");
        if (s.boxes && s.boxes->second >= local_box)
          fail("boxes [" + std::to_string(s.boxes->first) + ", " + std::to_string(s.boxes->second) +
               "] is outside surface '" + name + "' (boxes 0.." + std::to_string(local_box - 1) + ")");
      }
      std::vector<structure::NodeId> nodes;
      for (const structure::NodeId id : s.nodes) {
        bool found = false;
        for (const auto& n : structure.model.nodes) found = found || n.id == id;
        if (!found) fail("node " + std::to_string(id.value) + " is not a node of the structure");
        nodes.push_back(id);
      }
      for (const std::string& mname : s.members) {
        const auto it = std::find_if(structure.members.begin(), structure.members.end(),
                                     [&](const MemberInfo& m) { return m.name == mname; });
        if (it == structure.members.end()) {
          std::string all;
          for (const auto& m : structure.members) all += (all.empty() ? "" : ", ") + m.name;
          fail("member '" + mname + "' is not a member of the structure (the members: " + all + ")");
        }
        for (const structure::NodeId id : it->nodes)
          if (std::find(nodes.begin(), nodes.end(), id) == nodes.end()) nodes.push_back(id);
      }
      if (s.kind == AeroelasticSplineInput::Kind::kSurface) {
        out.surface.push_back({s.name, panels, nodes, s.dz});
      } else {
        aeroelastic::BeamSpline b;
        b.name = s.name;
        b.panels = panels;
        b.nodes = nodes;
        b.dz = s.dz, b.dtor = s.dtor, b.dthx = s.dthx, b.dthy = s.dthy;
        auto position = [&](structure::NodeId id) {
          return structure.model.nodes[structure.model.node_index(id, "spline '" + s.name + "'")].position;
        };
        b.axis_point =
            s.axis_point ? *s.axis_point : (nodes.empty() ? Eigen::Vector3d::Zero() : position(nodes.front()));
        if (s.axis_direction) {
          b.axis_direction = *s.axis_direction;
        } else if (nodes.size() >= 2 && (position(nodes.back()) - position(nodes.front())).norm() > 0.0) {
          b.axis_direction = (position(nodes.back()) - position(nodes.front())).normalized();
        }
        out.beam.push_back(b);
      }
    });
  errors.throw_if_any();
  return out;
}

aeroelastic::SplineTransfer build_spline_transfer(const AeroelasticInput& in, const geometry::Mesh& mesh,
                                                  const StructureInput& structure) {
  const ResolvedSplines r = resolve_splines(in, mesh, structure);
  auto located = [&](const std::string& what) {
    const int i = spline_named_in(what, in);
    SourceLocation w = i >= 0 ? in.splines[static_cast<std::size_t>(i)].location : splines_location(in);
    w.file = in.source;
    if (i < 0) w.path = "aeroelastic.splines";
    return InputError(w, what);
  };
  aeroelastic::SplineTransfer t;
  try {
    t = aeroelastic::build_spline_transfer(mesh, structure.model, r.surface, r.beam);
  } catch (const ArgumentError& e) {
    throw located(e.what());
  }
  if (t.status != Status::kSuccess) throw located(t.message);
  return t;
}

}  // namespace brace::io
