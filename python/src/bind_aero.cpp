// Lifting surfaces and meshes (geometry/lifting_surface.hpp), the vortex lattice
// (aero/vortex_lattice.hpp), the doublet-lattice AIC (aero/doublet_lattice.hpp) and the
// aerodynamic part of model files (io/yaml/aero_yaml.hpp).
#include <map>

#include "brace/aero/doublet_lattice.hpp"
#include "common.hpp"

namespace brace::python {

aero::ReferenceValues AeroModel::reference() const {
  if (input->reference) return *input->reference;
  const geometry::Reference pr = geometry::planform_reference(*mesh);
  aero::ReferenceValues r;
  r.area = pr.area, r.chord = pr.chord, r.span = pr.span;
  return r;
}

py::array_t<std::complex<double>> to_array3(const std::vector<Eigen::MatrixXcd>& m) {
  const py::ssize_t n = static_cast<py::ssize_t>(m.size());
  const py::ssize_t r = n ? m.front().rows() : 0, c = n ? m.front().cols() : 0;
  py::array_t<std::complex<double>> a({n, r, c});
  auto v = a.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (py::ssize_t j = 0; j < r; ++j)
      for (py::ssize_t k = 0; k < c; ++k) v(i, j, k) = m[static_cast<std::size_t>(i)](j, k);
  return a;
}

std::vector<Eigen::MatrixXcd> matrices_from(py::handle array3) {
  auto a = py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>::ensure(array3);
  if (!a) throw ArgumentError("expected an array of complex matrices (n x rows x cols)");
  if (a.ndim() == 2) {  // a single matrix
    a = a.reshape({py::ssize_t(1), a.shape(0), a.shape(1)});
  }
  if (a.ndim() != 3)
    throw ArgumentError("expected an array of complex matrices (n x rows x cols), got " + std::to_string(a.ndim()) +
                        " dimensions");
  auto v = a.unchecked<3>();
  std::vector<Eigen::MatrixXcd> out;
  for (py::ssize_t i = 0; i < v.shape(0); ++i) {
    Eigen::MatrixXcd q(v.shape(1), v.shape(2));
    for (py::ssize_t j = 0; j < v.shape(1); ++j)
      for (py::ssize_t k = 0; k < v.shape(2); ++k) q(j, k) = v(i, j, k);
    out.push_back(std::move(q));
  }
  return out;
}

py::object to_py(const aero::VlmSolution& s, const geometry::Mesh& mesh) {
  py::dict d;
  d["status"] = status_name(s.status);
  d["message"] = s.message;
  d["gamma"] = s.gamma;
  d["delta_cp"] = s.delta_cp;
  d["panel_force"] = s.panel_force;
  d["CL"] = s.CL, d["CD_near_field"] = s.CD_near_field, d["CY"] = s.CY;
  d["CD_trefftz"] = s.CD_trefftz, d["CL_trefftz"] = s.CL_trefftz;
  d["Cl"] = s.Cl, d["Cm"] = s.Cm, d["Cn"] = s.Cn;
  d["span_efficiency"] = s.span_efficiency;
  d["force"] = s.force;
  d["moment"] = s.moment;
  d["x_center_of_pressure"] = s.x_center_of_pressure;
  const auto n = static_cast<Eigen::Index>(s.strips.size());
  Eigen::VectorXi surf(n);
  Eigen::VectorXd y(n), z(n), c(n), w(n), cl(n), clc(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const aero::StripLoad& st = s.strips[static_cast<std::size_t>(k)];
    surf[k] = static_cast<std::size_t>(k) < mesh.strips.size() ? mesh.strips[static_cast<std::size_t>(k)].surface : 0;
    y[k] = st.y, z[k] = st.z, c[k] = st.chord, w[k] = st.width, cl[k] = st.cl, clc[k] = st.cl_c;
  }
  py::dict sd;
  sd["surface"] = surf, sd["y"] = y, sd["z"] = z, sd["chord"] = c, sd["width"] = w, sd["cl"] = cl, sd["cl_c"] = clc;
  d["strips"] = make("SpanLoad", sd);
  d["report"] = s.report();
  return make("VlmResult", d);
}

namespace {

py::object derivatives_to_py(const aero::StabilityDerivatives& s) {
  py::dict d;
  d["CL_alpha"] = s.CL_alpha, d["CD_alpha"] = s.CD_alpha, d["Cm_alpha"] = s.Cm_alpha;
  d["CY_beta"] = s.CY_beta, d["Cl_beta"] = s.Cl_beta, d["Cn_beta"] = s.Cn_beta;
  d["x_neutral_point"] = s.x_neutral_point;
  py::list c;
  for (const auto& k : s.controls) {
    py::dict e;
    e["name"] = k.name, e["CL"] = k.CL, e["CD"] = k.CD, e["CY"] = k.CY, e["Cl"] = k.Cl, e["Cm"] = k.Cm, e["Cn"] = k.Cn;
    c.append(make("ControlDerivatives", e));
  }
  d["controls"] = c;
  return make("StabilityDerivatives", d);
}

const std::vector<std::pair<geometry::Symmetry, std::string>> kSymmetries{
    {geometry::Symmetry::kNone, "none"},
    {geometry::Symmetry::kSymmetric, "symmetric"},
    {geometry::Symmetry::kAntisymmetric, "antisymmetric"}};

geometry::Symmetry symmetry_from(const std::string& s) {
  std::vector<std::string> names;
  for (const auto& [e, n] : kSymmetries) {
    if (n == s) return e;
    names.push_back(n);
  }
  throw ArgumentError("symmetry '" + s + "' is not one of 'none', 'symmetric', 'antisymmetric'" +
                      did_you_mean(s, names));
}
std::string symmetry_name(geometry::Symmetry s) {
  for (const auto& [e, n] : kSymmetries)
    if (e == s) return n;
  return "?";
}

template <class F>
Eigen::VectorXd per_panel(const geometry::Mesh& m, F f) {
  Eigen::VectorXd v(m.n_panel());
  for (int i = 0; i < m.n_panel(); ++i) v[i] = f(m.panels[static_cast<std::size_t>(i)]);
  return v;
}
template <class F>
Eigen::VectorXi per_panel_int(const geometry::Mesh& m, F f) {
  Eigen::VectorXi v(m.n_panel());
  for (int i = 0; i < m.n_panel(); ++i) v[i] = f(m.panels[static_cast<std::size_t>(i)]);
  return v;
}
template <class F>
Eigen::MatrixXd per_panel3(const geometry::Mesh& m, F f) {
  Eigen::MatrixXd v(m.n_panel(), 3);
  for (int i = 0; i < m.n_panel(); ++i) v.row(i) = f(m.panels[static_cast<std::size_t>(i)]).transpose();
  return v;
}

py::object solve_vlm(const aero::VortexLattice& vlm, const aero::FlightCondition& fc, const aero::ReferenceValues& ref,
                     bool derivatives) {
  aero::VlmSolution s;
  std::optional<aero::StabilityDerivatives> d;
  {
    py::gil_scoped_release release;
    s = vlm.solve(fc, ref);
    if (derivatives && s.status == Status::kSuccess) d = aero::stability_derivatives(vlm, fc, ref);
  }
  py::object r = to_py(s, vlm.mesh());
  r.attr("mach") = vlm.options().mach;
  r.attr("alpha") = fc.alpha;
  r.attr("beta") = fc.beta;
  if (d) r.attr("derivatives") = derivatives_to_py(*d);
  return r;
}

}  // namespace

void bind_aero(py::module_& m) {
  using geometry::Section;
  using geometry::Spacing;
  Options<Spacing>(m, "Spacing", "Division points over [0, 1] (geometry::Spacing).")
      .choice("kind", &Spacing::kind,
              {{Spacing::Kind::kUniform, "uniform"},
               {Spacing::Kind::kCosine, "cosine"},
               {Spacing::Kind::kSine, "sine"},
               {Spacing::Kind::kUser, "user"}})
      .rw("n", &Spacing::n, "number of intervals")
      .rw("fractions", &Spacing::fractions, "kind 'user': 0 = f0 < ... < fn = 1")
      .done()
      .def("points", &Spacing::points);
  Options<Section>(m, "Section", "A section of a lifting surface (geometry::Section), aerodynamic frame [m, rad].")
      .rw("leading_edge", &Section::leading_edge, "[m]")
      .rw("chord", &Section::chord, "[m], along x")
      .rw("incidence", &Section::incidence, "[rad], nose up")
      .prop(
          "camber", [](const Section& s) { return s.camber.name(); },
          [](Section& s, const std::string& v) {
            s.camber = (v.empty() || v == "flat") ? geometry::Camber() : geometry::Camber::naca(v);
          },
          "'flat' or a NACA 4/5-digit designation ('2412', '23012')")
      .done();
  using geometry::ControlSurface;
  Options<ControlSurface>(m, "ControlSurface", "A trailing-edge control surface (geometry::ControlSurface).")
      .rw("name", &ControlSurface::name)
      .rw("hinge_chord_fraction", &ControlSurface::hinge_chord_fraction)
      .rw("span_start", &ControlSurface::span_start)
      .rw("span_end", &ControlSurface::span_end)
      .done();
  using geometry::LiftingSurface;
  Options<LiftingSurface>(m, "LiftingSurface",
                          "A chain of sections, root to tip (geometry::LiftingSurface). List fields are copied: "
                          "assign whole lists.")
      .rw("name", &LiftingSurface::name)
      .rw("sections", &LiftingSurface::sections)
      .rw("chordwise", &LiftingSurface::chordwise)
      .rw("spanwise", &LiftingSurface::spanwise, "one Spacing per bay between consecutive sections")
      .rw("controls", &LiftingSurface::controls)
      .done();

  py::class_<geometry::Mesh>(m, "Mesh",
                             "Panels (boxes) of the lifting surfaces (geometry::Mesh); arrays have one row per panel. "
                             "Corners: leading edge inboard, LE outboard, trailing edge outboard, TE inboard.")
      .def_property_readonly("n_panel", &geometry::Mesh::n_panel)
      .def_property_readonly("n_strip", [](const geometry::Mesh& g) { return g.strips.size(); })
      .def_property_readonly("surface_names", [](const geometry::Mesh& g) { return g.surface_names; })
      .def_property_readonly("symmetry", [](const geometry::Mesh& g) { return symmetry_name(g.symmetry); })
      .def_property_readonly(
          "corners",
          [](const geometry::Mesh& g) {
            py::array_t<double> a({static_cast<py::ssize_t>(g.n_panel()), py::ssize_t(4), py::ssize_t(3)});
            auto v = a.mutable_unchecked<3>();
            for (int i = 0; i < g.n_panel(); ++i)
              for (int c = 0; c < 4; ++c)
                for (int k = 0; k < 3; ++k) v(i, c, k) = g.panels[static_cast<std::size_t>(i)].corners[c][k];
            return a;
          },
          "n_panel x 4 x 3 [m]")
      .def_property_readonly(
          "control_points",
          [](const geometry::Mesh& g) { return per_panel3(g, [](const auto& p) { return p.control_point; }); })
      .def_property_readonly("force_points",
                             [](const geometry::Mesh& g) {
                               return per_panel3(
                                   g, [](const auto& p) -> Eigen::Vector3d { return 0.5 * (p.vortex_a + p.vortex_b); });
                             })
      .def_property_readonly(
          "normals", [](const geometry::Mesh& g) { return per_panel3(g, [](const auto& p) { return p.normal; }); })
      .def_property_readonly("area",
                             [](const geometry::Mesh& g) { return per_panel(g, [](const auto& p) { return p.area; }); })
      .def_property_readonly(
          "chord", [](const geometry::Mesh& g) { return per_panel(g, [](const auto& p) { return p.chord; }); })
      .def_property_readonly(
          "width", [](const geometry::Mesh& g) { return per_panel(g, [](const auto& p) { return p.width; }); })
      .def_property_readonly(
          "surface", [](const geometry::Mesh& g) { return per_panel_int(g, [](const auto& p) { return p.surface; }); })
      .def_property_readonly(
          "strip", [](const geometry::Mesh& g) { return per_panel_int(g, [](const auto& p) { return p.strip; }); })
      .def_property_readonly(
          "chordwise",
          [](const geometry::Mesh& g) { return per_panel_int(g, [](const auto& p) { return p.chordwise; }); })
      .def("__repr__", [](const geometry::Mesh& g) {
        return "<brace.Mesh: " + std::to_string(g.n_panel()) + " panels, " + std::to_string(g.strips.size()) +
               " strips, " + std::to_string(g.surface_names.size()) + " surfaces, symmetry " +
               symmetry_name(g.symmetry) + ">";
      });

  m.def(
      "build_mesh",
      [](const std::vector<geometry::LiftingSurface>& surfaces, const std::string& symmetry) {
        return geometry::build_mesh(surfaces, symmetry_from(symmetry));
      },
      py::arg("surfaces"), py::arg("symmetry") = "none",
      "Panels the surfaces; symmetry 'none', 'symmetric' or 'antisymmetric' (images across y = 0). Raises "
      "InputError for bad geometry.");

  using aero::ReferenceValues;
  Options<ReferenceValues>(m, "ReferenceValues", "Reference area, chord, span, moment point (aero::ReferenceValues).")
      .rw("area", &ReferenceValues::area, "[m^2], of the whole configuration")
      .rw("chord", &ReferenceValues::chord, "[m]")
      .rw("span", &ReferenceValues::span, "[m]")
      .rw("moment_point", &ReferenceValues::moment_point, "[m]")
      .done();
  m.def(
      "planform_reference",
      [](const geometry::Mesh& mesh) {
        const geometry::Reference pr = geometry::planform_reference(mesh);
        ReferenceValues r;
        r.area = pr.area, r.chord = pr.chord, r.span = pr.span;
        return r;
      },
      py::arg("mesh"), "Projected area, mean aerodynamic chord and span of a mesh (doubled for a symmetric half).");

  using aero::VlmOptions;
  Options<VlmOptions>(m, "VlmOptions", "Options of the vortex lattice (aero::VlmOptions).")
      .rw("mach", &VlmOptions::mach)
      .choice("wake", &VlmOptions::wake,
              {{VlmOptions::Wake::kBodyX, "body_x"}, {VlmOptions::Wake::kFreestream, "freestream"}})
      .choice("theory", &VlmOptions::theory,
              {{VlmOptions::Theory::kNearField, "near_field"}, {VlmOptions::Theory::kLinear, "linear"}})
      .rw("threads", &VlmOptions::threads)
      .done()
      .def("validate", &VlmOptions::validate);
  using aero::FlightCondition;
  Options<FlightCondition>(m, "FlightCondition", "A steady flight condition (aero::FlightCondition), SI and radians.")
      .rw("alpha", &FlightCondition::alpha, "[rad]")
      .rw("beta", &FlightCondition::beta, "[rad]")
      .rw("velocity", &FlightCondition::velocity, "[m/s]")
      .rw("density", &FlightCondition::density, "[kg/m^3]")
      .rw("rates", &FlightCondition::rates, "p, q, r [rad/s]")
      .rw("rotation_center", &FlightCondition::rotation_center, "[m]")
      .rw("controls", &FlightCondition::controls, "deflections [rad] by control name")
      .done();

  py::class_<aero::VortexLattice>(m, "VortexLattice",
                                  "The steady vortex lattice of a mesh: the AIC and its LU, built once "
                                  "(aero::VortexLattice).")
      .def(py::init([](const geometry::Mesh& mesh, const py::object& options, const py::kwargs& kw) {
             const auto o = options_from<VlmOptions>(options, kw, "VlmOptions");
             py::gil_scoped_release release;
             return std::make_unique<aero::VortexLattice>(mesh, o);
           }),
           py::arg("mesh"), py::arg("options") = py::none())
      .def_property_readonly("mesh", &aero::VortexLattice::mesh)
      .def_property_readonly("options", &aero::VortexLattice::options)
      .def_property_readonly("aic", &aero::VortexLattice::aic, "normal velocity per unit circulation")
      .def("rhs", &aero::VortexLattice::rhs, py::arg("condition"))
      .def(
          "solve",
          [](const aero::VortexLattice& v, const FlightCondition& fc, const std::optional<ReferenceValues>& ref,
             bool derivatives) {
            ReferenceValues r;
            if (ref) {
              r = *ref;
            } else {
              const auto pr = geometry::planform_reference(v.mesh());
              r.area = pr.area, r.chord = pr.chord, r.span = pr.span;
            }
            return solve_vlm(v, fc, r, derivatives);
          },
          py::arg("condition"), py::arg("reference") = py::none(), py::arg("derivatives") = false,
          "Loads of one flight condition: VlmResult (with stability derivatives when asked).");

  using aero::DlmOptions;
  Options<DlmOptions>(m, "DlmOptions", "Options of the classic doublet lattice (aero::DlmOptions).")
      .rw("mach", &DlmOptions::mach)
      .rw("reference_semichord", &DlmOptions::reference_semichord, "b = REFC / 2 [m]")
      .choice("integrals", &DlmOptions::integrals,
              {{aero::KernelIntegrals::kDesmarais, "desmarais"},
               {aero::KernelIntegrals::kLaschka, "laschka"},
               {aero::KernelIntegrals::kSeries, "series"},
               {aero::KernelIntegrals::kQuadrature, "quadrature"}})
      .choice("approximation", &DlmOptions::approximation,
              {{DlmOptions::Approximation::kQuadratic, "quadratic"}, {DlmOptions::Approximation::kQuartic, "quartic"}})
      .rw("simd", &DlmOptions::simd, "the kernel in SIMD lanes (True) or one pair at a time (False, the check)")
      .done()
      .def("validate", &DlmOptions::validate);
  m.def(
      "doublet_lattice_aic",
      [](const geometry::Mesh& mesh, double k, const py::object& options, const py::kwargs& kw) {
        const auto o = options_from<DlmOptions>(options, kw, "DlmOptions");
        py::gil_scoped_release release;
        return Eigen::MatrixXcd(aero::doublet_lattice_aic(mesh, k, o));
      },
      py::arg("mesh"), py::arg("reduced_frequency"), py::arg("options") = py::none(),
      "The complex AIC D(k) (n_panel x n_panel) of the classic DLM: w/U = D dCp.");
  m.def(
      "doublet_lattice_aic_set",
      [](const geometry::Mesh& mesh, const std::vector<double>& ks, const py::object& options, const py::kwargs& kw) {
        const auto o = options_from<DlmOptions>(options, kw, "DlmOptions");
        std::vector<Eigen::MatrixXcd> d;
        {
          py::gil_scoped_release release;
          d = aero::doublet_lattice_aic_set(mesh, ks, o);
        }
        return to_array3(d);
      },
      py::arg("mesh"), py::arg("reduced_frequencies"), py::arg("options") = py::none(),
      "D(k) at several reduced frequencies in one pass: n_k x n_panel x n_panel complex.");

  py::class_<AeroModel>(m, "AeroModel", "The `aerodynamics` section of a model file (io::AeroInput) and its mesh.")
      .def_property_readonly("name", [](const AeroModel& a) { return a.input->name; })
      .def_property_readonly("source", [](const AeroModel& a) { return a.input->source; })
      .def_property_readonly("mesh", [](const AeroModel& a) { return *a.mesh; })
      .def_property_readonly("surfaces", [](const AeroModel& a) { return a.input->surfaces; })
      .def_property_readonly("symmetry", [](const AeroModel& a) { return symmetry_name(a.input->symmetry); })
      .def_property_readonly("reference", &AeroModel::reference, "given, or from the planform")
      .def_property_readonly("vlm_options", [](const AeroModel& a) { return a.input->vlm; })
      .def_property_readonly(
          "conditions",
          [](const AeroModel& a) {
            py::list l;
            for (const auto& c : a.input->conditions)
              l.append(py::make_tuple<py::return_value_policy::copy>(c.name, c.mach, c.condition));
            return l;
          },
          "(name, mach, FlightCondition) of each condition of the file")
      .def(
          "vlm",
          [](const AeroModel& a, bool derivatives) {
            std::map<double, std::unique_ptr<aero::VortexLattice>> by_mach;  // one AIC per Mach, as `brace vlm`
            const ReferenceValues ref = a.reference();
            py::list out;
            for (const auto& c : a.input->conditions) {
              auto& v = by_mach[c.mach];
              if (!v) {
                VlmOptions o = a.input->vlm;
                o.mach = c.mach;
                py::gil_scoped_release release;
                v = std::make_unique<aero::VortexLattice>(*a.mesh, o);
              }
              py::object r = solve_vlm(*v, c.condition, ref, derivatives);
              r.attr("name") = c.name;
              out.append(r);
            }
            return out;
          },
          py::arg("derivatives") = true,
          "What `brace vlm` computes: a VlmResult per flight condition of the file (with stability derivatives).")
      .def("__repr__", [](const AeroModel& a) {
        return "<brace.AeroModel '" + a.input->name + "': " + std::to_string(a.mesh->n_panel()) + " panels, " +
               std::to_string(a.input->conditions.size()) + " conditions>";
      });
  m.def(
      "read_aero",
      [](const std::string& path) {
        auto in = std::make_shared<io::AeroInput>();
        std::shared_ptr<geometry::Mesh> mesh;
        {
          py::gil_scoped_release release;
          *in = io::read_aero_yaml_file(path);
          mesh = std::make_shared<geometry::Mesh>(io::build_mesh(*in));
        }
        return AeroModel{in, mesh};
      },
      py::arg("path"), "The `aerodynamics` section of a model file; InputError if absent or invalid.");
}

}  // namespace brace::python
