// Design studies (include/brace/study): parameters by name, samples, the point runner,
// response surfaces, sensitivities and the FAR 25.629 flutter envelope, as `brace study` and
// `brace envelope` run them. Built only when the study module is (python/CMakeLists.txt).
#include <cmath>
#include <limits>

#include "brace/sbw/flutter_envelope.hpp"
#include "brace/sbw/study_model.hpp"
#include "brace/study/response_surface.hpp"
#include "brace/study/results.hpp"
#include "brace/study/runner.hpp"
#include "brace/study/sampling.hpp"
#include "brace/study/sensitivity.hpp"
#include "brace/study/study.hpp"
#include "common.hpp"

namespace brace::python {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A Study's model as a strut-braced wing (a new default one when none is set): Python's Study
// keeps its base / options / resize_skins fields on top of the model interface.
std::shared_ptr<sbw::StudyModel> sbw_model_of(const study::Study& st) {
  if (!st.model) return std::make_shared<sbw::StudyModel>();
  auto m = std::dynamic_pointer_cast<const sbw::StudyModel>(st.model);
  if (!m) throw ArgumentError("Study.model is not a strut-braced wing model");
  return std::make_shared<sbw::StudyModel>(*m);
}
template <class F>
auto model_field(F field) {
  return std::make_pair([field](const study::Study& st) { return (*sbw_model_of(st)).*field; },
                        [field](study::Study& st, const std::decay_t<decltype(sbw::StudyModel{}.*field)>& v) {
                          auto m = sbw_model_of(st);
                          (*m).*field = v;
                          st.model = m;
                        });
}
// The study as the runner needs it: with the default strut-braced wing when no model is set.
study::Study with_model(study::Study st) {
  if (!st.model) st.model = std::make_shared<sbw::StudyModel>();
  return st;
}

double or_nan(const std::optional<double>& v) { return v ? *v : kNan; }

std::function<void(const std::string&)> line_callback(const py::object& cb) {
  if (cb.is_none()) return {};
  auto p = std::make_shared<py::object>(cb);
  return [p](const std::string& s) {
    py::gil_scoped_acquire acquire;
    (*p)(s);
  };
}

py::object study_result_to_py(const study::StudyResult& r) {
  const auto n = static_cast<Eigen::Index>(r.points.size());
  const auto np = static_cast<Eigen::Index>(r.parameter_names.size());
  const auto no = static_cast<Eigen::Index>(r.output_names.size());
  Eigen::MatrixXd x = Eigen::MatrixXd::Constant(n, np, kNan), y = Eigen::MatrixXd::Constant(n, no, kNan);
  std::vector<int> index;
  std::vector<std::string> status, reason;
  for (Eigen::Index i = 0; i < n; ++i) {
    const study::PointResult& p = r.points[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < np && j < static_cast<Eigen::Index>(p.parameters.size()); ++j)
      x(i, j) = p.parameters[static_cast<std::size_t>(j)];
    for (Eigen::Index j = 0; j < no && j < static_cast<Eigen::Index>(p.outputs.size()); ++j)
      y(i, j) = or_nan(p.outputs[static_cast<std::size_t>(j)]);
    index.push_back(p.index);
    status.emplace_back(study::to_string(p.status));
    reason.push_back(p.reason);
  }
  py::dict d;
  d["name"] = r.name;
  d["parameter_names"] = r.parameter_names;
  d["output_names"] = r.output_names;
  d["index"] = index;
  d["parameters"] = x;
  d["outputs"] = y;
  d["status"] = status;
  d["reason"] = reason;
  d["reference_speed"] = r.reference_speed ? py::cast(*r.reference_speed) : py::object(py::none());
  d["complete"] = r.complete;
  d["n_failed"] = r.n_failed;
  d["n_partial"] = r.n_partial;
  d["threads"] = r.threads;
  d["seconds"] = r.seconds;
  d["csv"] = study::table_csv(r);
  d["report"] = r.report();
  return make("StudyResult", d);
}

py::object envelope_to_py(const sbw::FlutterEnvelopeResult& r) {
  py::list curves;
  for (const auto& c : r.curves) {
    const auto n = static_cast<Eigen::Index>(c.points.size());
    Eigen::VectorXd h(n), tas(n), eas(n), f(n), req(n), margin(n), mach(n), div(n);
    std::vector<std::string> status, message;
    std::vector<bool> valid;
    for (Eigen::Index i = 0; i < n; ++i) {
      const sbw::EnvelopePoint& p = c.points[static_cast<std::size_t>(i)];
      h[i] = p.altitude, tas[i] = or_nan(p.flutter_tas), eas[i] = or_nan(p.flutter_eas);
      f[i] = or_nan(p.flutter_frequency), req[i] = p.required_eas, margin[i] = or_nan(p.margin);
      mach[i] = or_nan(p.flutter_mach), div[i] = or_nan(p.divergence_tas);
      status.push_back(status_name(p.status));
      message.push_back(p.message);
      valid.push_back(p.aero_valid);
    }
    py::dict d;
    d["kind"] = sbw::to_string(c.kind), d["label"] = c.label, d["fuel_mass"] = c.fuel_mass;
    d["requirement"] = c.requirement;
    d["altitude"] = h, d["flutter_tas"] = tas, d["flutter_eas"] = eas, d["flutter_frequency"] = f;
    d["flutter_mach"] = mach, d["divergence_tas"] = div, d["required_eas"] = req, d["margin"] = margin;
    d["status"] = status, d["message"] = message, d["aero_valid"] = valid;
    d["min_margin"] = c.min_margin ? py::cast(*c.min_margin) : py::object(py::none());
    d["min_margin_altitude"] = c.min_margin_altitude ? py::cast(*c.min_margin_altitude) : py::object(py::none());
    curves.append(make("EnvelopeCurve", d));
  }
  const auto m = static_cast<Eigen::Index>(r.required.size());
  Eigen::VectorXd h(m), vc(m), vd(m), vn(m), vf(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto& q = r.required[static_cast<std::size_t>(i)];
    h[i] = q.altitude, vc[i] = q.cruise.eas, vd[i] = q.dive.eas, vn[i] = q.nominal.eas, vf[i] = q.failure.eas;
  }
  py::dict d;
  d["curves"] = curves;
  d["altitude"] = h, d["cruise_eas"] = vc, d["dive_eas"] = vd, d["nominal_eas"] = vn, d["failure_eas"] = vf;
  d["reference_chord"] = r.reference_chord;
  d["fuel_masses"] = r.fuel_masses;
  d["notes"] = r.notes;
  d["report"] = r.report();
  return make("FlutterEnvelope", d);
}

}  // namespace

void bind_study(py::module_& m) {
  py::module_ s = m.def_submodule("study", "design studies (include/brace/study)");

  s.def(
      "known_parameters",
      [] {
        py::list l;
        for (const auto& p : sbw::study_parameters()) {
          py::dict d;
          d["name"] = p.name, d["unit"] = p.unit, d["description"] = p.description;
          d["kind"] = p.kind == study::ParameterKind::kReal      ? "real"
                      : p.kind == study::ParameterKind::kInteger ? "integer"
                                                                 : "boolean";
          l.append(d);
        }
        return l;
      },
      "The strut-braced wing's study parameters addressed by name (sbw/study_model.hpp), with units.");
  s.def(
      "apply_parameters",
      [](const sbw::SbwConfiguration& c, const sbw::ReferenceOptions& o, const std::map<std::string, double>& values) {
        sbw::PointSettings p{c, o};
        for (const auto& [k, v] : values) sbw::set_parameter(p, k, v);
        return py::make_tuple(p.config, p.options);
      },
      py::arg("configuration"), py::arg("options"), py::arg("values"),
      "(configuration, options) with the named parameters set (SI); ArgumentError for an unknown name.");

  using study::Sample;
  Options<Sample>(s, "Sample", "Points of a study: one value per parameter name (study::Sample).")
      .rw("names", &Sample::names)
      .rw("points", &Sample::points)
      .done()
      .def("validate", &Sample::validate)
      .def("__len__", &Sample::size);
  s.def("grid_sample", &study::grid_sample, py::arg("names"), py::arg("values"),
        "Cartesian product of one list of values per parameter (the first varies slowest).");
  s.def("list_sample", &study::list_sample, py::arg("names"), py::arg("points"));
  s.def(
      "latin_hypercube",
      [](const std::vector<std::tuple<std::string, double, double>>& ranges, int n, std::uint64_t seed, bool centered) {
        std::vector<study::ParameterRange> r;
        for (const auto& [name, lo, hi] : ranges) r.push_back({name, lo, hi});
        return study::latin_hypercube(r, n, seed, centered);
      },
      py::arg("ranges"), py::arg("n"), py::arg("seed") = 1, py::arg("centered") = false,
      "Latin hypercube of n points in the box of ranges [(name, lower, upper)], deterministic in the seed.");

  using study::Study;
  Options<Study>(s, "Study", "A design study (study::Study): base SBW, options, sample, outputs, V_ref.")
      .rw("name", &Study::name)
      .prop("base", model_field(&sbw::StudyModel::base).first, model_field(&sbw::StudyModel::base).second,
            "the base strut-braced wing (sbw::StudyModel::base)")
      .prop("options", model_field(&sbw::StudyModel::options).first, model_field(&sbw::StudyModel::options).second,
            "reference-analysis options (sbw::StudyModel::options)")
      .rw("sample", &Study::sample)
      .rw("outputs", &Study::outputs, "output names (study.hpp); empty: the defaults")
      .rw("reference_speed", &Study::reference_speed, "V_ref [m/s] of the flutter ratios")
      .rw("reference_from_base", &Study::reference_from_base)
      .prop("resize_skins", model_field(&sbw::StudyModel::resize_skins).first,
            model_field(&sbw::StudyModel::resize_skins).second, "re-size the skins at every point")
      .done()
      .def("validate", [](const Study& st) { with_model(st).validate(); });

  s.def(
      "run_study",
      [](const Study& st, int threads, std::optional<int> max_new_points, const py::object& progress) {
        study::RunnerOptions o;
        o.threads = threads;
        o.max_new_points = max_new_points;
        if (!progress.is_none()) {
          auto p = std::make_shared<py::object>(progress);
          o.progress = [p](const study::Progress& g) {
            py::gil_scoped_acquire acquire;
            (*p)(g.done, g.total);
          };
        }
        study::StudyResult r;
        {
          py::gil_scoped_release release;
          r = study::run_study(with_model(st), o);
        }
        return study_result_to_py(r);
      },
      py::arg("study"), py::arg("threads") = 0, py::arg("max_new_points") = py::none(),
      py::arg("progress") = py::none(),
      "Runs the points on `threads` OpenMP threads (0: all), one AIC cache shared; progress(done, total). "
      "Returns StudyResult (missing outputs are NaN, with the point's status and reason).");

  py::class_<study::ResponseSurface>(s, "ResponseSurface", "A least-squares polynomial fit (study::ResponseSurface).")
      .def_property_readonly("status", [](const study::ResponseSurface& r) { return status_name(r.status); })
      .def_readonly("message", &study::ResponseSurface::message)
      .def_readonly("output", &study::ResponseSurface::output)
      .def_readonly("variables", &study::ResponseSurface::variables)
      .def_readonly("exponents", &study::ResponseSurface::exponents)
      .def_readonly("coefficients", &study::ResponseSurface::coefficients, "per term, scaled variables")
      .def_readonly("n_points", &study::ResponseSurface::n_points)
      .def_readonly("r_squared", &study::ResponseSurface::r_squared)
      .def_readonly("adjusted_r_squared", &study::ResponseSurface::adjusted_r_squared)
      .def_readonly("rms", &study::ResponseSurface::rms)
      .def_readonly("loo_rms", &study::ResponseSurface::loo_rms)
      .def_readonly("r_squared_prediction", &study::ResponseSurface::r_squared_prediction)
      .def(
          "evaluate", [](const study::ResponseSurface& r, const std::vector<double>& x) { return r.evaluate(x); },
          py::arg("x"))
      .def("unscaled_coefficients", &study::ResponseSurface::unscaled_coefficients)
      .def("python_expression", &study::ResponseSurface::python_expression,
           py::arg("names") = std::vector<std::string>{})
      .def("c_expression", &study::ResponseSurface::c_expression, py::arg("names") = std::vector<std::string>{})
      .def("to_json", &study::ResponseSurface::to_json);
  s.def(
      "fit_response_surface",
      [](const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const std::vector<std::string>& variables, int degree,
         bool interactions, const std::string& output) {
        study::ResponseSurfaceOptions o;
        o.degree = degree;
        o.interactions = interactions;
        return study::fit_response_surface(x, y, variables, o, output);
      },
      py::arg("x"), py::arg("y"), py::arg("variables"), py::arg("degree") = 2, py::arg("interactions") = true,
      py::arg("output") = "y", "Fits y over x (n x p); status 'singular' for a rank-deficient design.");

  s.def(
      "study_sensitivities",
      [](const Study& st, std::optional<std::vector<double>> x, int threads) {
        study::RunnerOptions o;
        o.threads = threads;
        std::vector<study::Derivative> d;
        {
          py::gil_scoped_release release;
          d = study::study_sensitivities(with_model(st), x, {}, o);
        }
        py::list l;
        for (const auto& v : d) {
          py::dict e;
          e["output"] = v.output, e["parameter"] = v.parameter, e["status"] = status_name(v.status);
          e["message"] = v.message, e["value"] = v.value, e["coarse"] = v.coarse, e["fine"] = v.fine;
          e["step_coarse"] = v.step_coarse, e["step_fine"] = v.step_fine, e["base_value"] = v.base_value;
          l.append(e);
        }
        return l;
      },
      py::arg("study"), py::arg("x") = py::none(), py::arg("threads") = 0,
      "Central differences of the study's outputs w.r.t. its parameters at the base (dicts with status).");

  s.def(
      "run_flutter_envelope",
      [](const sbw::SbwConfiguration& c, const std::vector<double>& altitudes, const std::vector<double>& fuel_masses,
         const std::vector<std::string>& cases, double eas_min, double eas_max, double eas_step,
         const std::optional<sbw::ReferenceOptions>& reference, const py::object& progress) {
        sbw::FlutterEnvelopeOptions o;
        o.altitudes = altitudes;
        o.fuel_masses = fuel_masses;
        if (!cases.empty()) {
          o.cases.clear();
          for (const auto& k : cases) {
            if (k == "with P Kg")
              o.cases.push_back(sbw::EnvelopeCase::kWithPreload);
            else if (k == "without P Kg")
              o.cases.push_back(sbw::EnvelopeCase::kWithoutPreload);
            else if (k == "cantilever")
              o.cases.push_back(sbw::EnvelopeCase::kCantilever);
            else
              throw ArgumentError("run_flutter_envelope: case '" + k +
                                  "' is not one of 'with P Kg', 'without P Kg', 'cantilever'");
          }
        }
        o.eas_min = eas_min, o.eas_max = eas_max, o.eas_step = eas_step;
        if (reference) o.reference = *reference;
        const auto cb = line_callback(progress);
        sbw::FlutterEnvelopeResult r;
        {
          py::gil_scoped_release release;
          r = sbw::run_flutter_envelope(c, o, cb);
        }
        return envelope_to_py(r);
      },
      py::arg("configuration"), py::arg("altitudes") = std::vector<double>{},
      py::arg("fuel_masses") = std::vector<double>{}, py::arg("cases") = std::vector<std::string>{},
      py::arg("eas_min") = 20.0, py::arg("eas_max") = 460.0, py::arg("eas_step") = 4.0,
      py::arg("reference") = py::none(), py::arg("progress") = py::none(),
      "What `brace envelope` computes: matched-point flutter boundaries (PK) against geometric altitude [m] for "
      "each case and fuel state, with the 14 CFR 25.629 required speeds. Returns FlutterEnvelope.");
}

}  // namespace brace::python
