// brace.StructureModel and the structural analyses: static, modes, buckling
// (include/brace/structure/*.hpp, include/brace/io/yaml/structure_yaml.hpp).
#include "common.hpp"

namespace brace::python {

const structure::AssembledModel& StructureModel::assembled() const {
  if (!assembled_) {
    py::gil_scoped_release release;
    assembled_ = std::make_shared<const structure::AssembledModel>(input->model);
  }
  return *assembled_;
}

py::object to_py(const structure::ModesResult& r) {
  py::dict d;
  d["status"] = status_name(r.status);
  d["message"] = r.message;
  d["method"] = r.method;
  d["omega_squared"] = r.omega_squared;
  d["frequency_hz"] = r.frequency_hz;
  d["shapes"] = r.shapes;
  py::array_t<bool> rb(static_cast<py::ssize_t>(r.rigid_body.size()));
  for (std::size_t i = 0; i < r.rigid_body.size(); ++i) rb.mutable_at(i) = r.rigid_body[i];
  d["rigid_body"] = rb;
  d["n_iterations"] = r.n_iterations;
  d["max_residual"] = r.max_residual;
  d["singular_free_dof"] = r.singular_free_dof;
  d["report"] = r.report();
  return make("ModesResult", d);
}

structure::ModesResult modes_from(py::handle o) {
  structure::ModesResult r;
  r.omega_squared = o.attr("omega_squared").cast<Eigen::VectorXd>();
  r.frequency_hz = o.attr("frequency_hz").cast<Eigen::VectorXd>();
  r.shapes = o.attr("shapes").cast<Eigen::MatrixXd>();
  for (auto b : o.attr("rigid_body")) r.rigid_body.push_back(b.cast<bool>());
  if (r.rigid_body.size() != static_cast<std::size_t>(r.omega_squared.size()))
    r.rigid_body.assign(static_cast<std::size_t>(r.omega_squared.size()), false);
  r.method = o.attr("method").cast<std::string>();
  return r;
}

py::object to_py(const structure::StaticResult& r) {
  py::dict d;
  d["status"] = status_name(r.status);
  d["message"] = r.message;
  d["displacement"] = r.displacement;
  d["reaction"] = r.reaction;
  Eigen::MatrixXd f(static_cast<Eigen::Index>(r.element_end_forces.size()), 12);
  for (std::size_t e = 0; e < r.element_end_forces.size(); ++e)
    f.row(static_cast<Eigen::Index>(e)) = r.element_end_forces[e].transpose();
  d["element_end_forces"] = f;
  d["axial_force"] = r.axial_force;
  d["residual_norm"] = r.residual_norm;
  d["report"] = r.report();
  return make("StaticResult", d);
}

py::object to_py(const structure::BucklingResult& r) {
  py::dict d;
  d["status"] = status_name(r.status);
  d["message"] = r.message;
  d["load_factors"] = Eigen::VectorXd(
      Eigen::Map<const Eigen::VectorXd>(r.load_factors.data(), static_cast<Eigen::Index>(r.load_factors.size())));
  d["shapes"] = r.shapes;
  py::list h;
  for (const auto& v : r.history)
    h.append(
        py::cast(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())))));
  d["history"] = h;
  d["report"] = r.report();
  return make("BucklingResult", d);
}

namespace {

const std::vector<std::pair<structure::GeometricStiffnessForm, std::string>> kForms{
    {structure::GeometricStiffnessForm::kRefined, "refined"},
    {structure::GeometricStiffnessForm::kStandard, "standard"}};

const structure::LoadCase& pick_load_case(const structure::Model& m, const std::optional<std::string>& name) {
  if (name) return m.load_case(*name);  // throws naming the known cases
  if (m.load_cases.empty()) throw ArgumentError("the model has no load case");
  return m.load_cases.front();
}

}  // namespace

void bind_structure(py::module_& m) {
  using structure::ModesOptions;
  Options<ModesOptions>(m, "ModesOptions", "Options of the normal-mode analysis (structure::ModesOptions).")
      .rw("n_modes", &ModesOptions::n_modes, "number of modes (lowest)")
      .choice("solver", &ModesOptions::solver,
              {{ModesOptions::Solver::kAutomatic, "automatic"},
               {ModesOptions::Solver::kSparse, "sparse"},
               {ModesOptions::Solver::kDense, "dense"}},
              "automatic: dense below dense_threshold free DOFs, Spectra above")
      .rw("dense_threshold", &ModesOptions::dense_threshold)
      .rw("tolerance", &ModesOptions::tolerance, "Spectra's relative tolerance")
      .rw("max_iterations", &ModesOptions::max_iterations)
      .rw("rigid_body_fraction", &ModesOptions::rigid_body_fraction)
      .rw("preload_case", &ModesOptions::preload_case, "load case whose axial forces preload K (K - P Kg); '' = none")
      .rw("preload_factor", &ModesOptions::preload_factor)
      .choice("preload_form", &ModesOptions::preload_form, kForms, "'refined' (seed Eqs 3.66-3.73) or 'standard'")
      .done()
      .def("validate", &ModesOptions::validate, "raises ArgumentError");

  using structure::BucklingOptions;
  Options<BucklingOptions>(m, "BucklingOptions",
                           "Options of the linear buckling analysis (structure::BucklingOptions).")
      .rw("n_modes", &BucklingOptions::n_modes)
      .choice("form", &BucklingOptions::form, kForms, "'refined' (iterated, exact for uniform members) or 'standard'")
      .rw("max_iterations", &BucklingOptions::max_iterations)
      .rw("tolerance", &BucklingOptions::tolerance)
      .rw("initial_factor", &BucklingOptions::initial_factor)
      .done()
      .def("validate", &BucklingOptions::validate);

  using structure::StaticOptions;
  Options<StaticOptions>(m, "StaticOptions", "Options of the linear static analysis (structure::StaticOptions).")
      .rw("pivot_tolerance", &StaticOptions::pivot_tolerance)
      .done()
      .def("validate", &StaticOptions::validate);

  py::class_<StructureModel>(m, "StructureModel",
                             "A structural model (io::StructureInput): nodes, beams, supports, load cases; assembled "
                             "on first use. Units SI; DOFs 6 per node in the node's frame, in node order.")
      .def_property_readonly("name", [](const StructureModel& s) { return s.input->name; })
      .def_property_readonly("description", [](const StructureModel& s) { return s.input->description; })
      .def_property_readonly("source", [](const StructureModel& s) { return s.input->source; })
      .def_property_readonly("n_nodes", [](const StructureModel& s) { return s.model().nodes.size(); })
      .def_property_readonly("n_beams", [](const StructureModel& s) { return s.model().beams.size(); })
      .def_property_readonly("n_dof", [](const StructureModel& s) { return 6 * s.model().nodes.size(); })
      .def_property_readonly(
          "n_free", [](const StructureModel& s) { return s.assembled().n_free(); },
          "free, independent DOFs after supports and rigid links (assembles)")
      .def_property_readonly("node_ids",
                             [](const StructureModel& s) {
                               Eigen::VectorXi v(static_cast<Eigen::Index>(s.model().nodes.size()));
                               for (std::size_t i = 0; i < s.model().nodes.size(); ++i)
                                 v[static_cast<Eigen::Index>(i)] = s.model().nodes[i].id.value;
                               return v;
                             })
      .def_property_readonly(
          "node_positions",
          [](const StructureModel& s) {
            Eigen::MatrixXd p(static_cast<Eigen::Index>(s.model().nodes.size()), 3);
            for (std::size_t i = 0; i < s.model().nodes.size(); ++i)
              p.row(static_cast<Eigen::Index>(i)) = s.model().nodes[i].position.transpose();
            return p;
          },
          "n_nodes x 3 [m], global")
      .def_property_readonly(
          "beam_nodes",
          [](const StructureModel& s) {
            Eigen::MatrixXi e(static_cast<Eigen::Index>(s.model().beams.size()), 2);
            for (std::size_t i = 0; i < s.model().beams.size(); ++i)
              e.row(static_cast<Eigen::Index>(i)) << s.model().beams[i].node_a.value, s.model().beams[i].node_b.value;
            return e;
          },
          "node ids (A, B) of each beam element")
      .def_property_readonly("beam_ids",
                             [](const StructureModel& s) {
                               std::vector<int> v;
                               for (const auto& b : s.model().beams) v.push_back(b.id.value);
                               return v;
                             })
      .def_property_readonly(
          "members",
          [](const StructureModel& s) {
            py::list l;
            for (const auto& mi : s.input->members) {
              py::dict d;
              std::vector<int> e, n;
              for (auto id : mi.elements) e.push_back(id.value);
              for (auto id : mi.nodes) n.push_back(id.value);
              d["name"] = mi.name, d["elements"] = e, d["nodes"] = n;
              l.append(d);
            }
            return l;
          },
          "members of the YAML input: dicts {name, elements, nodes} (ids)")
      .def_property_readonly("load_cases",
                             [](const StructureModel& s) {
                               std::vector<std::string> v;
                               for (const auto& lc : s.model().load_cases) v.push_back(lc.name);
                               return v;
                             })
      .def_property_readonly("supports",
                             [](const StructureModel& s) {
                               std::vector<int> v;
                               for (const auto& sp : s.model().supports) v.push_back(sp.node.value);
                               return v;
                             })
      .def_property_readonly(
          "analyses",
          [](const StructureModel& s) {
            py::dict d;
            const io::StructureInput& in = *s.input;
            d["static"] = in.static_analysis ? py::cast(in.static_analysis->load_cases) : py::object(py::none());
            d["modes"] = in.modes ? py::cast(in.modes->options) : py::object(py::none());
            d["buckling"] = in.buckling ? py::object(py::make_tuple(in.buckling->load_case, in.buckling->options))
                                        : py::object(py::none());
            return d;
          },
          "what the file's `analyses` asks for: {'static': [cases] | None, 'modes': ModesOptions | None, "
          "'buckling': (case, BucklingOptions) | None}")
      .def(
          "dof_index",
          [](const StructureModel& s, int node_id, int component) {
            if (component < 0 || component > 5)
              throw ArgumentError("dof_index: component " + std::to_string(component) + " is not in 0..5");
            return 6 * s.model().node_index(structure::NodeId{node_id}, "dof_index") + component;
          },
          py::arg("node_id"), py::arg("component"),
          "index of a node's DOF (0..5 = x, y, z, rx, ry, rz) in full vectors")
      .def(
          "modes",
          [](const StructureModel& s, const py::object& options, const py::kwargs& kw) {
            const auto o = options_from<structure::ModesOptions>(options, kw, "ModesOptions");
            o.validate();
            if (!o.preload_case.empty()) (void)s.model().load_case(o.preload_case);
            const auto& am = s.assembled();
            structure::ModesResult r;
            {
              py::gil_scoped_release release;
              r = structure::solve_modes(am, o);
            }
            return to_py(r);
          },
          py::arg("options") = py::none(),
          "Normal modes (structure::solve_modes), optionally preloaded by a load case (K - P Kg). Keywords override "
          "ModesOptions fields. Returns ModesResult; its status says whether it worked.")
      .def(
          "static",
          [](const StructureModel& s, std::optional<std::string> load_case, const py::object& options,
             const py::kwargs& kw) {
            const auto o = options_from<structure::StaticOptions>(options, kw, "StaticOptions");
            const auto& am = s.assembled();
            const structure::LoadCase& lc = pick_load_case(am.model(), load_case);
            structure::StaticResult r;
            {
              py::gil_scoped_release release;
              r = structure::solve_static(am, lc, o);
            }
            return to_py(r);
          },
          py::arg("load_case") = py::none(), py::arg("options") = py::none(),
          "Linear static analysis of a load case (default: the first). Returns StaticResult.")
      .def(
          "buckling",
          [](const StructureModel& s, std::optional<std::string> load_case, const py::object& options,
             const py::kwargs& kw) {
            const auto o = options_from<structure::BucklingOptions>(options, kw, "BucklingOptions");
            o.validate();
            const auto& am = s.assembled();
            const structure::LoadCase& lc = pick_load_case(am.model(), load_case);
            structure::BucklingResult r;
            {
              py::gil_scoped_release release;
              r = structure::solve_buckling(am, lc, o);
            }
            return to_py(r);
          },
          py::arg("load_case") = py::none(), py::arg("options") = py::none(),
          "Linear buckling load factors of a reference load case (default: the first). Returns BucklingResult.")
      .def("__repr__", [](const StructureModel& s) {
        return "<brace.StructureModel '" + s.input->name + "': " + std::to_string(s.model().nodes.size()) + " nodes, " +
               std::to_string(s.model().beams.size()) + " beams, " + std::to_string(s.model().load_cases.size()) +
               " load cases>";
      });

  m.def(
      "read_structure",
      [](const std::string& path) {
        auto in = std::make_shared<io::StructureInput>();
        {
          py::gil_scoped_release release;
          *in = io::read_structure_yaml_file(path);
        }
        return StructureModel{in, nullptr};
      },
      py::arg("path"),
      "The structural part of a brace YAML model file (docs/model-format.md). Raises InputError listing every "
      "problem with file, line and key.");
  m.def(
      "structure_from_yaml",
      [](const std::string& text, const std::string& name) {
        auto in = std::make_shared<io::StructureInput>(io::read_structure_yaml_string(text, name));
        return StructureModel{in, nullptr};
      },
      py::arg("text"), py::arg("name") = "<string>",
      "The same from YAML text; `name` stands for the file in messages.");
}

}  // namespace brace::python
