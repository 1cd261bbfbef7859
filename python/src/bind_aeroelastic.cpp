// Splines, modal models, generalized aerodynamic forces, flutter, divergence and trim
// (include/brace/aeroelastic/*.hpp).
#include "brace/aero/doublet_lattice.hpp"
#include "brace/aeroelastic/flutter_chain.hpp"
#include "common.hpp"

namespace brace::python {

namespace {
// The choices of FlutterOptions.method: the names of aeroelastic::to_string (the one table).
const std::vector<std::pair<aeroelastic::FlutterMethod, std::string>> kMethods = [] {
  using aeroelastic::FlutterMethod;
  std::vector<std::pair<FlutterMethod, std::string>> v;
  for (FlutterMethod m : {FlutterMethod::kPK, FlutterMethod::kK, FlutterMethod::kKE, FlutterMethod::kPRational})
    v.emplace_back(m, aeroelastic::to_string(m));
  return v;
}();

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, 1> vec(const std::vector<T>& v) {
  return Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<int> ids(const std::vector<structure::NodeId>& v) {
  std::vector<int> r;
  for (auto i : v) r.push_back(i.value);
  return r;
}
std::vector<structure::NodeId> node_ids(const std::vector<int>& v) {
  std::vector<structure::NodeId> r;
  for (int i : v) r.push_back({i});
  return r;
}

py::object branch_to_py(const aeroelastic::FlutterBranch& b) {
  const auto n = static_cast<py::ssize_t>(b.points.size());
  const Eigen::Index nm = b.points.empty() ? 0 : b.points.front().shape.size();
  Eigen::VectorXd v(n), rho(n), eas(n), k(n), f(n), g(n);
  Eigen::VectorXcd p(n);
  Eigen::MatrixXcd shape = Eigen::MatrixXcd::Zero(n, nm);
  py::array_t<bool> conv(n), real(n), extr(n);
  Eigen::VectorXi it(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const aeroelastic::FlutterPoint& q = b.points[static_cast<std::size_t>(i)];
    v[i] = q.velocity, rho[i] = q.density, eas[i] = q.eas, k[i] = q.reduced_frequency, f[i] = q.frequency_hz;
    g[i] = q.damping_g, p[i] = q.p, it[i] = q.iterations;
    if (q.shape.size() == nm) shape.row(i) = q.shape.transpose();
    conv.mutable_at(i) = q.converged, real.mutable_at(i) = q.real_root, extr.mutable_at(i) = q.extrapolated;
  }
  py::dict d;
  d["mode"] = b.mode;
  d["velocity"] = v, d["density"] = rho, d["eas"] = eas, d["reduced_frequency"] = k, d["frequency_hz"] = f;
  d["damping_g"] = g, d["p"] = p, d["shape"] = shape, d["converged"] = conv, d["real_root"] = real;
  d["extrapolated"] = extr, d["iterations"] = it;
  return make("FlutterBranch", d);
}

}  // namespace

std::string method_name(aeroelastic::FlutterMethod m) { return aeroelastic::to_string(m); }
aeroelastic::FlutterMethod method_from_name(const std::string& s) {
  if (const auto m = aeroelastic::parse_flutter_method(s)) return *m;
  throw ArgumentError("flutter method '" + s + "' is not one of 'pk', 'k', 'ke', 'p'" +
                      did_you_mean(s, {"pk", "k", "ke", "p"}));
}

py::object to_py(const aeroelastic::FlutterResult& r) {
  py::dict d;
  d["status"] = status_name(r.status);
  d["message"] = r.message;
  d["method"] = method_name(r.method);
  py::list br, cr;
  for (const auto& b : r.branches) br.append(branch_to_py(b));
  for (const auto& c : r.crossings) {
    py::dict x;
    x["kind"] = aeroelastic::to_string(c.kind), x["branch"] = c.branch, x["velocity"] = c.velocity, x["eas"] = c.eas;
    x["density"] = c.density, x["frequency_hz"] = c.frequency_hz, x["reduced_frequency"] = c.reduced_frequency;
    cr.append(make("FlutterCrossing", x));
  }
  d["branches"] = br;
  d["crossings"] = cr;
  d["notes"] = r.notes;
  d["rational_fit_error"] = r.rational_fit_error;
  d["largest_real_root"] = vec(r.largest_real_root);
  d["report"] = r.report();
  return make("FlutterResult", d);
}

py::object to_py(const aeroelastic::DivergenceResult& r) {
  py::dict d;
  d["status"] = status_name(r.status);
  d["message"] = r.message;
  d["dynamic_pressures"] = vec(r.dynamic_pressures);
  py::list s;
  for (const auto& v : r.shapes) s.append(py::cast(v));
  d["shapes"] = s;
  return make("DivergenceResult", d);
}

py::object to_py(const aeroelastic::GafTable& t) {
  py::dict d;
  d["mach"] = t.mach;
  d["reference_semichord"] = t.reference_semichord;
  d["k"] = vec(t.k);
  d["q"] = to_array3(t.q);
  return make("GafTable", d);
}

py::object to_py(const aeroelastic::ModalModel& mm) {
  py::dict s;
  s["mass"] = mm.structure.mass, s["stiffness"] = mm.structure.stiffness, s["damping"] = mm.structure.damping;
  s["damping_frequency_hz"] = vec(mm.structure.structural_damping.frequency_hz);
  s["damping_g"] = vec(mm.structure.structural_damping.g);
  py::dict h;
  h["h"] = mm.shapes.h, h["dhdx"] = mm.shapes.dhdx, h["h_load"] = mm.shapes.h_load;
  py::dict d;
  d["structure"] = make("ModalStructure", s);
  d["shapes"] = make("ModalShapes", h);
  d["frequency_hz"] = mm.frequency_hz;
  d["mode_index"] = vec(mm.mode_index);
  d["structural_shapes"] = mm.structural_shapes;
  return make("ModalModel", d);
}

py::object to_py(const aeroelastic::TrimResult& r) {
  py::dict d;
  d["status"] = status_name(r.status);
  d["message"] = r.message;
  d["alpha"] = r.alpha, d["lift"] = r.lift, d["displacement"] = r.displacement, d["axial_force"] = r.axial_force;
  d["strut_force"] = r.strut_force, d["strut_engaged"] = r.strut_engaged, d["strut_gap"] = r.strut_gap;
  d["panel_normal_force"] = r.panel_normal_force, d["residual_history"] = vec(r.residual_history);
  d["iterations"] = r.iterations;
  d["implied_slack_load_factor"] = r.implied_slack_load_factor, d["target_iterations"] = r.target_iterations;
  d["report"] = r.report();
  return make("TrimResult", d);
}

aeroelastic::ModalStructure modal_structure_from(py::handle o) {
  py::object s = py::reinterpret_borrow<py::object>(o);
  if (py::hasattr(s, "structure")) s = s.attr("structure");
  aeroelastic::ModalStructure r;
  r.mass = s.attr("mass").cast<Eigen::MatrixXd>();
  r.stiffness = s.attr("stiffness").cast<Eigen::MatrixXd>();
  if (py::hasattr(s, "damping")) {
    Eigen::MatrixXd b = s.attr("damping").cast<Eigen::MatrixXd>();
    if (b.size() > 0) r.damping = b;
  }
  if (py::hasattr(s, "damping_g")) {
    r.structural_damping.frequency_hz = s.attr("damping_frequency_hz").cast<std::vector<double>>();
    r.structural_damping.g = s.attr("damping_g").cast<std::vector<double>>();
  }
  return r;
}

aeroelastic::ModalShapes modal_shapes_from(py::handle o) {
  py::object s = py::reinterpret_borrow<py::object>(o);
  if (py::hasattr(s, "shapes") && !py::hasattr(s, "h")) s = s.attr("shapes");
  aeroelastic::ModalShapes r;
  r.h = s.attr("h").cast<Eigen::MatrixXd>();
  r.dhdx = s.attr("dhdx").cast<Eigen::MatrixXd>();
  r.h_load = s.attr("h_load").cast<Eigen::MatrixXd>();
  return r;
}

aeroelastic::GafTable gaf_from(py::handle o) {
  aeroelastic::GafTable t;
  t.mach = o.attr("mach").cast<double>();
  t.reference_semichord = o.attr("reference_semichord").cast<double>();
  t.k = o.attr("k").cast<std::vector<double>>();
  t.q = matrices_from(o.attr("q"));
  return t;
}

void bind_aeroelastic(py::module_& m) {
  using aeroelastic::FlutterOptions;
  Options<FlutterOptions>(m, "FlutterOptions", "Options of the flutter solution (aeroelastic::FlutterOptions).")
      .choice("method", &FlutterOptions::method, kMethods, "'pk' (default), 'k', 'ke' or 'p' (rational p-method)")
      .rw("velocities", &FlutterOptions::velocities, "pk, p: true airspeeds [m/s]")
      .rw("densities", &FlutterOptions::densities, "[kg/m^3]: one, or one per velocity (a path)")
      .rw("reduced_frequencies", &FlutterOptions::reduced_frequencies, "k, ke: k of the sweep; empty = the table's")
      .rw("max_iterations", &FlutterOptions::max_iterations, "pk: per root and velocity")
      .rw("tolerance", &FlutterOptions::tolerance, "pk: on k")
      .rw("pk_continuation", &FlutterOptions::pk_continuation,
          "pk: continue branches by Newton on the quadratic eigenproblem (True) or always the state matrix")
      .rw("rational_lags", &FlutterOptions::rational_lags, "p: lag roots beta_j; empty = 4 spread over the table")
      .rw("n_track_modes", &FlutterOptions::n_track_modes, "branches followed (lowest); -1 = all")
      .rw("reference_density", &FlutterOptions::reference_density, "rho0 of the EAS [kg/m^3]")
      .done()
      .def("validate", &FlutterOptions::validate, py::arg("n_mode"));

  m.def(
      "solve_flutter",
      [](py::handle structure, py::handle gaf, const py::object& options, const py::kwargs& kw) {
        const auto s = modal_structure_from(structure);
        const auto t = gaf_from(gaf);
        const auto o = options_from<FlutterOptions>(options, kw, "FlutterOptions");
        aeroelastic::FlutterResult r;
        {
          py::gil_scoped_release release;
          r = aeroelastic::solve_flutter(s, t, o);
        }
        return to_py(r);
      },
      py::arg("structure"), py::arg("gaf"), py::arg("options") = py::none(),
      "Flutter of a modal structure (ModalStructure or ModalModel) with a GafTable: K, KE, PK or the p-method "
      "(aeroelastic::solve_flutter). Keywords override FlutterOptions fields. Returns FlutterResult; 'no_solution' "
      "when nothing crosses in range. ArgumentError for bad options or sizes.");

  m.def(
      "solve_divergence",
      [](py::handle structure, py::handle gaf) {
        const auto s = modal_structure_from(structure);
        const auto t = gaf_from(gaf);
        aeroelastic::DivergenceResult r;
        {
          py::gil_scoped_release release;
          r = aeroelastic::solve_divergence(s, t);
        }
        return to_py(r);
      },
      py::arg("structure"), py::arg("gaf"),
      "Static divergence K u = q Re Q(0) u of a modal structure with a GafTable (aeroelastic::solve_divergence): "
      "DivergenceResult; speed(rho) gives V_D.");

  m.def(
      "modal_model_from_points",
      [](const Eigen::MatrixXd& points, const Eigen::MatrixXd& dz, const Eigen::VectorXd& frequency_hz,
         const Eigen::VectorXd& generalized_mass, const geometry::Mesh& mesh, double merge_distance,
         double dz_smoothing) {
        if (points.cols() != 3)
          throw ArgumentError("modal_model_from_points: points must be n x 3, got " + std::to_string(points.rows()) +
                              " x " + std::to_string(points.cols()));
        aeroelastic::PointModes pm;
        for (Eigen::Index i = 0; i < points.rows(); ++i) pm.points.emplace_back(points.row(i).transpose());
        pm.dz = dz, pm.frequency_hz = frequency_hz, pm.generalized_mass = generalized_mass;
        pm.merge_distance = merge_distance, pm.dz_smoothing = dz_smoothing;
        aeroelastic::ModalModel mm;
        {
          py::gil_scoped_release release;
          mm = aeroelastic::modal_model_from_points(pm, mesh);
        }
        return to_py(mm);
      },
      py::arg("points"), py::arg("dz"), py::arg("frequency_hz"), py::arg("generalized_mass"), py::arg("mesh"),
      py::arg("merge_distance") = 1e-6, py::arg("dz_smoothing") = 0.0,
      "A ModalModel from modes given at points (another code's modes): points n x 3 [m], dz n x n_mode normal "
      "displacements, frequencies [Hz], generalized masses; interpolated to the boxes by the infinite-plate spline "
      "(aeroelastic::modal_model_from_points). Stiffness = m (2 pi f)^2.");

  m.def(
      "generalized_aerodynamic_forces",
      [](py::handle shapes, const geometry::Mesh& mesh, py::handle aic, const std::vector<double>& ks, double mach,
         double b) {
        const auto s = modal_shapes_from(shapes);
        const auto d = matrices_from(aic);
        aeroelastic::GafTable t;
        {
          py::gil_scoped_release release;
          t = aeroelastic::generalized_aerodynamic_forces(s, mesh, d, ks, mach, b);
        }
        return to_py(t);
      },
      py::arg("shapes"), py::arg("mesh"), py::arg("aic"), py::arg("reduced_frequencies"), py::arg("mach"),
      py::arg("reference_semichord"),
      "Q(k) from the AICs D(k) (n_k x n_panel x n_panel) and the shapes on the boxes (ModalShapes or ModalModel): "
      "GafTable.");

  m.def(
      "dlm_gaf",
      [](py::handle shapes, const geometry::Mesh& mesh, const std::vector<double>& ks, double mach, double b,
         const std::string& approximation, const std::string& integrals) {
        const auto s = modal_shapes_from(shapes);
        aero::DlmOptions o;
        o.mach = mach;
        o.reference_semichord = b;
        py::object po = py::cast(o);
        po.attr("approximation") = approximation;
        po.attr("integrals") = integrals;
        o = po.cast<aero::DlmOptions>();
        aeroelastic::GafOptions go;  // the chain's Q(k) step (aeroelastic/flutter_chain.hpp)
        go.aero.method = o.approximation == aero::DlmOptions::Approximation::kQuartic
                             ? aero::UnsteadyMethod::kDlmQuartic
                             : aero::UnsteadyMethod::kDlm;
        go.aero.reference_semichord = b;
        go.aero.integrals = o.integrals;
        go.reduced_frequencies = ks;
        aeroelastic::GafTable t;
        {
          py::gil_scoped_release release;
          t = aeroelastic::gaf_table(s, mesh, mach, go);
        }
        return to_py(t);
      },
      py::arg("shapes"), py::arg("mesh"), py::arg("reduced_frequencies"), py::arg("mach"),
      py::arg("reference_semichord"), py::arg("approximation") = "quadratic", py::arg("integrals") = "desmarais",
      "The classic DLM's AIC set and Q(k) in one call (no AIC copies through Python): GafTable.");

  // --- splines -------------------------------------------------------------------------------
  using aeroelastic::SurfaceSpline;
  Options<SurfaceSpline>(m, "SurfaceSpline", "Infinite-plate spline, SPLINE1 (aeroelastic::SurfaceSpline).")
      .rw("name", &SurfaceSpline::name)
      .rw("panels", &SurfaceSpline::panels, "box indices")
      .prop(
          "nodes", [](const SurfaceSpline& s) { return ids(s.nodes); },
          [](SurfaceSpline& s, const std::vector<int>& v) { s.nodes = node_ids(v); }, "node ids")
      .rw("dz", &SurfaceSpline::dz, "attachment flexibility [m^2]")
      .done();
  using aeroelastic::BeamSpline;
  Options<BeamSpline>(m, "BeamSpline", "Beam spline, SPLINE2 (aeroelastic::BeamSpline).")
      .rw("name", &BeamSpline::name)
      .rw("panels", &BeamSpline::panels, "box indices")
      .prop(
          "nodes", [](const BeamSpline& s) { return ids(s.nodes); },
          [](BeamSpline& s, const std::vector<int>& v) { s.nodes = node_ids(v); }, "node ids")
      .rw("axis_point", &BeamSpline::axis_point, "[m]")
      .rw("axis_direction", &BeamSpline::axis_direction)
      .rw("dz", &BeamSpline::dz)
      .rw("dtor", &BeamSpline::dtor)
      .rw("dthx", &BeamSpline::dthx)
      .rw("dthy", &BeamSpline::dthy)
      .done();
  using aeroelastic::SplineTransfer;
  py::class_<SplineTransfer>(m, "SplineTransfer",
                             "Displacement transfer structure -> boxes (aeroelastic::SplineTransfer): matrices "
                             "n_panel x 6 n_node over the full structural DOFs.")
      .def_property_readonly("status", [](const SplineTransfer& t) { return status_name(t.status); })
      .def_readonly("message", &SplineTransfer::message)
      .def_readonly("n_node", &SplineTransfer::n_node)
      .def_readonly("n_panel", &SplineTransfer::n_panel)
      .def_readonly("w_control", &SplineTransfer::w_control)
      .def_readonly("slope_control", &SplineTransfer::slope_control)
      .def_readonly("w_centre", &SplineTransfer::w_centre)
      .def_readonly("slope_centre", &SplineTransfer::slope_centre)
      .def_readonly("w_force", &SplineTransfer::w_force)
      .def_readonly("normal", &SplineTransfer::normal)
      .def_readonly("spline_of_panel", &SplineTransfer::spline_of_panel)
      .def_readonly("spline_names", &SplineTransfer::spline_names)
      .def("loads_from_force_points", &SplineTransfer::loads_from_force_points, py::arg("force"))
      .def("report", &SplineTransfer::report);
  m.def(
      "build_spline_transfer",
      [](const geometry::Mesh& mesh, const StructureModel& s, const std::vector<SurfaceSpline>& surface,
         const std::vector<BeamSpline>& beam, double plane_tolerance) {
        aeroelastic::SplineOptions o;
        o.plane_tolerance = plane_tolerance;
        py::gil_scoped_release release;
        return aeroelastic::build_spline_transfer(mesh, s.model(), surface, beam, o);
      },
      py::arg("mesh"), py::arg("structure"), py::arg("surface_splines") = std::vector<SurfaceSpline>{},
      py::arg("beam_splines") = std::vector<BeamSpline>{}, py::arg("plane_tolerance") = 0.0175,
      "The transfer of a set of splines (every box in exactly one): ArgumentError naming the box or spline.");
  m.def(
      "modal_model_from_modes",
      [](py::handle modes, const SplineTransfer& transfer, const std::vector<int>& mode_indices) {
        const auto r = modes_from(modes);
        aeroelastic::ModalModel mm;
        {
          py::gil_scoped_release release;
          mm = aeroelastic::modal_model_from_modes(r, transfer, mode_indices);
        }
        return to_py(mm);
      },
      py::arg("modes"), py::arg("transfer"), py::arg("mode_indices") = std::vector<int>{},
      "A ModalModel from structural modes (ModesResult) and a SplineTransfer; mode_indices 0-based, empty = all.");

  // --- trim ----------------------------------------------------------------------------------
  using aeroelastic::TrimOptions;
  Options<TrimOptions>(m, "TrimOptions", "Static aeroelastic trim at a load factor (aeroelastic::TrimOptions).")
      .rw("load_factor", &TrimOptions::load_factor)
      .rw("weight", &TrimOptions::weight, "gross weight W [N]")
      .rw("density", &TrimOptions::density, "[kg/m^3]")
      .rw("velocity", &TrimOptions::velocity, "[m/s]")
      .rw("gravity", &TrimOptions::gravity, "[m/s^2]")
      .rw("half_model", &TrimOptions::half_model)
      .prop(
          "strut_elements",
          [](const TrimOptions& o) {
            std::vector<int> v;
            for (auto e : o.strut_elements) v.push_back(e.value);
            return v;
          },
          [](TrimOptions& o, const std::vector<int>& v) {
            o.strut_elements.clear();
            for (int e : v) o.strut_elements.push_back({e});
          },
          "element ids of the strut")
      .rw("slack_load_factor", &TrimOptions::slack_load_factor)
      .rw("strut_force_target", &TrimOptions::strut_force_target,
          "1 g strut force [N] the gap is solved for (None: from slack_load_factor)")
      .rw("geometric_stiffness", &TrimOptions::geometric_stiffness)
      .rw("max_iterations", &TrimOptions::max_iterations)
      .rw("tolerance", &TrimOptions::tolerance)
      .done()
      .def("validate", &TrimOptions::validate);
  m.def(
      "solve_trim",
      [](const StructureModel& s, const aero::VortexLattice& vlm, const SplineTransfer& transfer,
         const py::object& options, const py::kwargs& kw) {
        const auto o = options_from<TrimOptions>(options, kw, "TrimOptions");
        const auto& am = s.assembled();
        aeroelastic::TrimResult r;
        {
          py::gil_scoped_release release;
          r = aeroelastic::solve_trim(am, vlm, transfer, o);
        }
        return to_py(r);
      },
      py::arg("structure"), py::arg("vlm"), py::arg("transfer"), py::arg("options") = py::none(),
      "Static aeroelastic trim of a wing (aeroelastic::solve_trim): TrimResult.");
}

}  // namespace brace::python
