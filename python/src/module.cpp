// The compiled part of the brace Python package: brace._brace. Errors, the ISA and the shared
// helpers live here; each module of the library has its bind_<module>.cpp.
#include <pybind11/pybind11.h>

#include <algorithm>

#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/core/version.hpp"
#include "common.hpp"

namespace brace::python {

py::object make(const char* name, const py::dict& kw) {
  static py::handle results = py::module_::import("brace.results").release();
  return results.attr(name)(**kw);
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  py::list c;
  for (const auto& s : candidates) c.append(s);
  py::list m = py::module_::import("difflib").attr("get_close_matches")(name, c, 1, 0.6);
  return m.empty() ? std::string() : " (did you mean '" + m[0].cast<std::string>() + "'?)";
}

aero::UnsteadyMethod unsteady_method_from_name(const std::string& what, const std::string& name) {
  if (const auto m = aero::parse_unsteady_method(name)) return *m;
  std::vector<std::string> names;
  for (const auto& m : aero::unsteady_methods()) names.emplace_back(m.name);
  throw ArgumentError(what + " '" + name + "' is not one of " + aero::unsteady_method_names() + did_you_mean(name, names));
}

void apply_keywords(py::handle self, const py::kwargs& kw, const std::vector<std::string>& fields,
                    const std::string& class_name) {
  for (auto item : kw) {
    const std::string k = py::str(item.first);
    if (std::find(fields.begin(), fields.end(), k) == fields.end()) {
      std::string all;
      for (const auto& f : fields) all += (all.empty() ? "" : ", ") + f;
      throw ArgumentError(class_name + " has no field '" + k + "'" + did_you_mean(k, fields) + "; fields: " + all);
    }
    self.attr(k.c_str()) = item.second;
  }
}

std::string repr_fields(py::handle self, const std::vector<std::string>& fields, const std::string& class_name) {
  std::string s = class_name + "(";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    py::object v = self.attr(fields[i].c_str());
    std::string r = py::repr(v);
    if (r.size() > 60) r = r.substr(0, 57) + "...";
    s += (i ? ", " : "") + fields[i] + "=" + r;
  }
  return s + ")";
}

namespace {

// The exception classes (leaked on purpose: they live as long as the interpreter).
py::handle g_error, g_argument_error, g_input_error;

py::handle new_exception(py::module_& m, const char* name, py::handle base, const char* doc) {
  py::handle t = PyErr_NewExceptionWithDoc((std::string("brace.") + name).c_str(), doc, base.ptr(), nullptr);
  if (!t) throw py::error_already_set();
  m.attr(name) = t;
  return t;
}

py::dict location_dict(const SourceLocation& w, const std::string& rule, const std::string& message) {
  py::dict d;
  d["file"] = w.file;
  d["line"] = w.line;
  d["column"] = w.column;
  d["path"] = w.path;
  d["rule"] = rule;
  d["message"] = message;
  return d;
}

void raise_input_error(const std::string& what, const std::vector<InputError>& errors) {
  py::object x = py::reinterpret_borrow<py::object>(g_input_error)(what);
  py::list l;
  for (const auto& e : errors) l.append(location_dict(e.where(), e.rule(), e.what()));
  x.attr("errors") = l;
  PyErr_SetObject(g_input_error.ptr(), x.ptr());
}

}  // namespace

void bind_core(py::module_& m) {
  g_error = new_exception(m, "Error", PyExc_ValueError,
                          "Base of brace's errors (brace::Error): bad arguments or input; a ValueError.");
  g_argument_error = new_exception(
      m, "ArgumentError", g_error,
      "A function argument outside its documented domain (brace::ArgumentError); the message names the value "
      "and the rule.");
  g_input_error = new_exception(
      m, "InputError", g_error,
      "Bad input (brace::InputError / InputErrors): the message lists every problem, one per line, with file, "
      "line, column and key. `errors` holds them as dicts (file, line, column, path, rule, message).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputErrors& e) {
      raise_input_error(e.what(), e.errors());
    } catch (const InputError& e) {
      raise_input_error(e.what(), {e});
    } catch (const ArgumentError& e) {
      PyErr_SetString(g_argument_error.ptr(), e.what());
    } catch (const Error& e) {
      PyErr_SetString(g_error.ptr(), e.what());
    }
  });

  m.attr("__version__") = kVersion;

  // --- the ISA (aeroelastic/atmosphere.hpp) -----------------------------------------------
  m.def(
      "standard_atmosphere",
      [](double altitude, bool geometric) {
        const aeroelastic::AtmosphereState s =
            geometric ? aeroelastic::standard_atmosphere(aeroelastic::GeometricAltitude{altitude})
                      : aeroelastic::standard_atmosphere(aeroelastic::GeopotentialAltitude{altitude});
        py::dict d;
        d["geometric_altitude"] = s.geometric_altitude;
        d["geopotential_altitude"] = s.geopotential_altitude;
        d["temperature"] = s.temperature;
        d["pressure"] = s.pressure;
        d["density"] = s.density;
        d["speed_of_sound"] = s.speed_of_sound;
        d["dynamic_viscosity"] = s.dynamic_viscosity;
        d["kinematic_viscosity"] = s.kinematic_viscosity;
        d["report"] = s.report();
        return make("AtmosphereState", d);
      },
      py::arg("altitude"), py::arg("geometric") = false,
      "The International Standard Atmosphere at a geopotential altitude H [m'] (or a geometric altitude Z [m] with "
      "geometric=True), -500 m <= H <= 20 km; ArgumentError outside (aeroelastic/atmosphere.hpp).");
  m.def(
      "altitude_from_density", [](double rho) { return aeroelastic::altitude_from_density(rho).value; },
      py::arg("density"), "Geopotential altitude [m'] whose ISA density is `density` [kg/m^3].");
  m.def("equivalent_airspeed", &aeroelastic::equivalent_airspeed, py::arg("true_airspeed"), py::arg("density"),
        "V_E = V sqrt(rho / rho0) [m/s].");
  m.def("true_airspeed_from_equivalent", &aeroelastic::true_airspeed_from_equivalent, py::arg("equivalent_airspeed"),
        py::arg("density"), "V = V_E sqrt(rho0 / rho) [m/s].");
  m.def("true_airspeed_from_mach", &aeroelastic::true_airspeed_from_mach, py::arg("mach"), py::arg("speed_of_sound"));
  m.def("mach_from_true_airspeed", &aeroelastic::mach_from_true_airspeed, py::arg("true_airspeed"),
        py::arg("speed_of_sound"));
  m.attr("SEA_LEVEL_DENSITY") = aeroelastic::kSeaLevelDensity;
}

}  // namespace brace::python

PYBIND11_MODULE(_brace, m) {
  namespace bp = brace::python;
  m.doc() = "brace: aeroelastic analysis of strut-braced and conventional wings (compiled part)";
  bp::bind_core(m);
  bp::bind_structure(m);
  bp::bind_aero(m);
  bp::bind_aeroelastic(m);
  bp::bind_io(m);
  bp::bind_nastran(m);
  bp::bind_sbw(m);
#ifdef BRACE_PYTHON_HAVE_STUDY
  bp::bind_study(m);
#endif
}
