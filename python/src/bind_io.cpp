// Model files (brace YAML): brace.load() and the flutter chain of `brace flutter MODEL.yaml`
// (io::run_flutter_chain, include/brace/io/yaml/flutter_chain.hpp: modes -> splines -> modal model
// -> AIC per Mach -> GAF -> divergence -> one flutter solve per condition, method and density).
// The CLI prints and writes files; this returns the same results as dataclasses.
#include <yaml-cpp/yaml.h>

#include <map>
#include <numeric>

#include "brace/io/yaml/aeroelastic_yaml.hpp"
#include "brace/io/yaml/flutter_chain.hpp"
#include "common.hpp"

namespace brace::python {

namespace {

using Progress = std::function<void(const std::string&)>;

/// Calls a Python progress callable from C++ code running without the GIL.
Progress progress_from(const py::object& callback) {
  if (callback.is_none()) return {};
  auto cb = std::make_shared<py::object>(callback);
  return [cb](const std::string& s) {
    py::gil_scoped_acquire acquire;
    (*cb)(s);
  };
}

struct ModelFile {
  std::string path;
  std::optional<StructureModel> structure;
  std::optional<AeroModel> aero;
  std::shared_ptr<const io::AeroelasticInput> aeroelastic;
};

template <class T>
Eigen::VectorXd vec(const std::vector<T>& v) {
  Eigen::VectorXd r(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) r[static_cast<Eigen::Index>(i)] = static_cast<double>(v[i]);
  return r;
}

// The chain (io::run_flutter_chain) on the sections of the file. Runs without the GIL; results
// are converted afterwards.
io::FlutterChainResult run_flutter_chain(const ModelFile& f, const Progress& progress) {
  io::FlutterChainInput in;
  in.path = f.path;
  in.aeroelastic = f.aeroelastic.get();
  if (f.aero) in.aero = f.aero->input.get(), in.mesh = f.aero->mesh.get();
  if (f.structure) in.structure = f.structure->input.get();
  return io::run_flutter_chain(in, progress);
}

py::object flutter_to_py(const ModelFile& f, const io::FlutterChainResult& run) {
  py::dict d;
  d["model"] = f.aero ? f.aero->input->name : std::string();
  d["modes_source"] = run.modes ? "structure" : "points";
  d["modes"] = run.modes ? to_py(*run.modes) : py::object(py::none());
  d["mode_numbers"] = run.mode_numbers;
  d["frequencies_hz"] = run.modal_model.frequency_hz;
  d["modal_model"] = to_py(run.modal_model);
  py::list gaf, div, cases;
  for (const auto& [mach, t] : run.gaf) gaf.append(to_py(t));
  for (const auto& dv : run.divergence) {
    py::dict x;
    x["mach"] = dv.mach;
    x["result"] = to_py(dv.result);
    x["densities"] = vec(dv.densities);
    Eigen::VectorXd sp(static_cast<Eigen::Index>(dv.densities.size()));
    for (std::size_t i = 0; i < dv.densities.size(); ++i)
      sp[static_cast<Eigen::Index>(i)] = dv.result.speed(dv.densities[i]);
    x["speeds"] = sp;
    div.append(make("DivergenceCase", x));
  }
  for (const io::FlutterCase& c : run.cases) {
    py::dict x;
    x["condition"] = c.condition;
    x["tag"] = c.tag;
    x["method"] = method_name(c.method);
    x["mach"] = c.mach;
    x["matched"] = c.matched;
    x["equivalent"] = c.equivalent;
    x["densities"] = vec(c.densities);
    x["altitudes"] = vec(c.altitudes);
    x["mode_numbers"] = c.mode_numbers;
    x["result"] = to_py(c.result);
    cases.append(make("FlutterCase", x));
  }
  d["gaf"] = gaf;
  d["divergence"] = div;
  d["cases"] = cases;
  d["mesh"] = py::cast(*f.aero->mesh);
  const io::FlutterChainTimings& t = run.seconds;
  d["seconds"] = std::map<std::string, double>{{"modes", t.modes + t.splines},
                                               {"gaf", std::accumulate(t.gaf.begin(), t.gaf.end(), 0.0)},
                                               {"flutter", std::accumulate(t.cases.begin(), t.cases.end(), 0.0)}};
  return make("FlutterAnalysis", d);
}

}  // namespace

void bind_io(py::module_& m) {
  py::class_<ModelFile>(m, "ModelFile",
                        "A brace YAML model file (docs/model-format.md): its structure, aerodynamics and aeroelastic "
                        "sections, each None when absent. Read by brace.load().")
      .def_readonly("path", &ModelFile::path)
      .def_readonly("structure", &ModelFile::structure, "StructureModel or None")
      .def_readonly("aero", &ModelFile::aero, "AeroModel or None")
      .def_property_readonly("has_aeroelastic",
                             [](const ModelFile& f) { return f.aeroelastic && f.aeroelastic->present; })
      .def_property_readonly(
          "flutter_conditions",
          [](const ModelFile& f) {
            py::list l;
            if (f.aeroelastic)
              for (const auto& c : f.aeroelastic->flutter) {
                std::vector<std::string> ms;
                for (auto mm : c.methods) ms.push_back(method_name(mm));
                py::dict d;
                d["name"] = c.name, d["methods"] = ms, d["mach"] = c.mach, d["densities"] = c.densities;
                d["altitudes"] = c.altitudes, d["velocities"] = c.velocities, d["equivalent"] = c.equivalent;
                d["matched"] = c.matched;
                l.append(d);
              }
            return l;
          },
          "the `aeroelastic.flutter` entries as dicts (SI)")
      .def(
          "spline_transfer",
          [](const ModelFile& f) {
            if (!f.aeroelastic || !f.aeroelastic->present || !f.structure || !f.aero)
              throw ArgumentError(
                  "spline_transfer: the model needs 'nodes', 'aerodynamics' and 'aeroelastic' sections");
            py::gil_scoped_release release;
            return io::build_spline_transfer(*f.aeroelastic, *f.aero->mesh, *f.structure->input);
          },
          "The SplineTransfer of the file's `aeroelastic.splines`.")
      .def(
          "flutter",
          [](const ModelFile& f, const py::object& progress) {
            const Progress p = progress_from(progress);
            io::FlutterChainResult run;
            {
              py::gil_scoped_release release;
              run = run_flutter_chain(f, p);
            }
            return flutter_to_py(f, run);
          },
          py::arg("progress") = py::none(),
          "What `brace flutter MODEL.yaml` computes (modes, splines, Q(k) per Mach, divergence, every flutter "
          "solve), as a FlutterAnalysis. `progress`: a callable receiving one line per stage. Numerical outcomes are "
          "statuses; bad input raises InputError located in the file.")
      .def("__repr__", [](const ModelFile& f) {
        return "<brace.ModelFile '" + f.path + "': structure " + (f.structure ? "yes" : "no") + ", aerodynamics " +
               (f.aero ? "yes" : "no") + ", aeroelastic " + (f.aeroelastic && f.aeroelastic->present ? "yes" : "no") +
               ">";
      });

  m.def(
      "load",
      [](const std::string& path) {
        ModelFile f;
        f.path = path;
        py::gil_scoped_release release;
        bool has_nodes = false;
        try {
          const YAML::Node root = YAML::LoadFile(path);
          has_nodes = root.IsMap() && root["nodes"];
        } catch (const YAML::Exception&) {
          (void)io::read_structure_yaml_file(path);  // throws the located brace error (or unreadable file)
          throw;
        }
        if (has_nodes)
          f.structure =
              StructureModel{std::make_shared<io::StructureInput>(io::read_structure_yaml_file(path)), nullptr};
        auto aero = std::make_shared<io::AeroInput>(io::read_aero_yaml_file(path, false));
        if (aero->present) f.aero = AeroModel{aero, std::make_shared<geometry::Mesh>(io::build_mesh(*aero))};
        f.aeroelastic = std::make_shared<io::AeroelasticInput>(io::read_aeroelastic_yaml_file(path, false));
        return f;
      },
      py::arg("path"),
      "Reads a brace YAML model file: every section it has (structure, aerodynamics, aeroelastic). Raises "
      "InputError listing every problem (file, line, key), brace.Error if unreadable.");
}

}  // namespace brace::python
