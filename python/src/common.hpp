#pragma once
// Shared pieces of the pybind11 bindings (python/src/bind_*.cpp): options classes with
// keyword constructors, the result dataclasses of brace/results.py, conversions both ways and
// the handles (structure model, aerodynamic model) several binding files use.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brace/aero/unsteady_method.hpp"
#include "brace/aero/vortex_lattice.hpp"
#include "brace/aeroelastic/divergence.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/aeroelastic/trim.hpp"
#include "brace/core/error.hpp"
#include "brace/core/status.hpp"
#include "brace/geometry/lifting_surface.hpp"
#include "brace/io/yaml/aero_yaml.hpp"
#include "brace/io/yaml/structure_yaml.hpp"
#include "brace/structure/assembly.hpp"
#include "brace/structure/eigen_analysis.hpp"
#include "brace/structure/static_analysis.hpp"

namespace brace::python {

namespace py = pybind11;

// --- results: instances of the dataclasses of brace/results.py ------------------------------
/// brace.results.<name>(**kw).
py::object make(const char* name, const py::dict& kw);
inline std::string status_name(Status s) { return std::string(to_string(s)); }

/// "did you mean" for a name among candidates ("" when nothing is close).
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

/// The unsteady method of a name of aero/unsteady_method.hpp's table; an ArgumentError
/// "<what> '<name>' is not one of dlm, ... (did you mean ...)" otherwise.
aero::UnsteadyMethod unsteady_method_from_name(const std::string& what, const std::string& name);

// --- options: pybind classes whose fields are read/write, built from keywords ---------------
/// Sets the attributes of `self` from `kw`; an unknown keyword is an ArgumentError naming it,
/// the class and the closest field.
void apply_keywords(py::handle self, const py::kwargs& kw, const std::vector<std::string>& fields,
                    const std::string& class_name);
/// "Name(field=value, ...)".
std::string repr_fields(py::handle self, const std::vector<std::string>& fields, const std::string& class_name);

template <class T>
class Options {
 public:
  Options(py::handle scope, const char* name, const char* doc) : cls_(scope, name, doc), name_(name) {}

  template <class M>
  Options& rw(const char* n, M T::*p, const char* doc = "") {
    cls_.def_readwrite(n, p, doc);
    fields_.emplace_back(n);
    return *this;
  }
  /// An enum member exposed as a string among `names`.
  template <class E>
  Options& choice(const char* n, E T::*p, std::vector<std::pair<E, std::string>> names, const char* doc = "") {
    const std::string field = n, cls = name_;
    cls_.def_property(
        n,
        [p, names](const T& t) {
          for (const auto& [e, s] : names)
            if (e == t.*p) return s;
          return std::string("?");
        },
        [p, names, field, cls](T& t, const std::string& v) {
          std::vector<std::string> allowed;
          for (const auto& [e, s] : names) {
            if (s == v) {
              t.*p = e;
              return;
            }
            allowed.push_back(s);
          }
          std::string list;
          for (const auto& a : allowed) list += (list.empty() ? "'" : ", '") + a + "'";
          throw ArgumentError(cls + "." + field + ": '" + v + "' is not one of " + list + did_you_mean(v, allowed));
        },
        doc);
    fields_.emplace_back(n);
    return *this;
  }
  template <class G, class S>
  Options& prop(const char* n, G g, S s, const char* doc = "") {
    cls_.def_property(n, g, s, doc);
    fields_.emplace_back(n);
    return *this;
  }
  /// Adds __init__(**keywords), __repr__, copy() and the tuple `fields`.
  py::class_<T>& done() {
    const std::vector<std::string> fields = fields_;
    const std::string name = name_;
    cls_.def(py::init([fields, name](const py::kwargs& kw) {
               py::object o = py::cast(T{});
               apply_keywords(o, kw, fields, name);
               return o.cast<T>();
             }),
             ("keywords: any of the fields (" + name + ".fields)").c_str());
    cls_.def("__repr__", [fields, name](py::handle self) { return repr_fields(self, fields, name); });
    cls_.def(
        "copy", [](const T& t) { return T(t); }, "an independent copy");
    py::tuple t(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) t[i] = py::str(fields[i]);
    cls_.attr("fields") = t;
    return cls_;
  }
  py::class_<T>& cls() { return cls_; }

 private:
  py::class_<T> cls_;
  std::string name_;
  std::vector<std::string> fields_;
};

/// An options struct from an optional instance plus keyword overrides (the Python calling
/// convention of every analysis: f(model, options=None, **keywords)).
template <class T>
T options_from(const py::object& options, const py::kwargs& kw, const std::string& class_name) {
  T t = options.is_none() ? T{} : options.cast<T>();
  if (kw.empty()) return t;
  py::object o = py::cast(t);
  std::vector<std::string> fields;
  for (auto f : o.attr("fields")) fields.push_back(f.cast<std::string>());
  apply_keywords(o, kw, fields, class_name);
  return o.cast<T>();
}

// --- handles shared between binding files ----------------------------------------------------
/// A structural model (from a YAML file, a NASTRAN deck or the SBW generator) and, on first
/// use, its assembly.
struct StructureModel {
  std::shared_ptr<const io::StructureInput> input;
  mutable std::shared_ptr<const structure::AssembledModel> assembled_;
  [[nodiscard]] const structure::Model& model() const { return input->model; }
  [[nodiscard]] const structure::AssembledModel& assembled() const;  // assembles (GIL released) once
};

/// The aerodynamic part of a model file and its mesh.
struct AeroModel {
  std::shared_ptr<const io::AeroInput> input;
  std::shared_ptr<const geometry::Mesh> mesh;
  [[nodiscard]] aero::ReferenceValues reference() const;  // given or from the planform
};

// --- conversions: C++ results -> dataclasses -----------------------------------------------
py::object to_py(const structure::ModesResult& r);
py::object to_py(const structure::StaticResult& r);
py::object to_py(const structure::BucklingResult& r);
py::object to_py(const aeroelastic::FlutterResult& r);
py::object to_py(const aeroelastic::DivergenceResult& r);
py::object to_py(const aeroelastic::GafTable& t);
py::object to_py(const aeroelastic::ModalModel& m);
py::object to_py(const aeroelastic::TrimResult& r);
py::object to_py(const aero::VlmSolution& s, const geometry::Mesh& mesh);
std::string method_name(aeroelastic::FlutterMethod m);
aeroelastic::FlutterMethod method_from_name(const std::string& s);

// --- conversions: dataclasses (or duck-typed objects) -> C++ ---------------------------------
aeroelastic::ModalStructure modal_structure_from(py::handle o);  // ModalStructure or ModalModel
aeroelastic::ModalShapes modal_shapes_from(py::handle o);        // ModalShapes or ModalModel
aeroelastic::GafTable gaf_from(py::handle o);
structure::ModesResult modes_from(py::handle o);
std::vector<Eigen::MatrixXcd> matrices_from(py::handle array3);  // (n, r, c) complex
py::array_t<std::complex<double>> to_array3(const std::vector<Eigen::MatrixXcd>& m);

// --- the binding files --------------------------------------------------------------------
void bind_core(py::module_& m);
void bind_structure(py::module_& m);
void bind_aero(py::module_& m);
void bind_aeroelastic(py::module_& m);
void bind_io(py::module_& m);
void bind_nastran(py::module_& m);
void bind_sbw(py::module_& m);
void bind_study(py::module_& m);  // when the study module is built (BRACE_PYTHON_HAVE_STUDY)

}  // namespace brace::python
