// The strut-braced wing: the parametric configuration (sbw/configuration.hpp), the model
// generator (sbw/generator.hpp) and the reference analysis (sbw/reference_analysis.hpp) that
// `brace sbw` / `brace run` run.
#include "brace/sbw/configuration.hpp"
#include "brace/sbw/generator.hpp"
#include "brace/sbw/reference_analysis.hpp"
#include "common.hpp"

namespace brace::python {

namespace {

std::vector<int> ids(const std::vector<structure::NodeId>& v) {
  std::vector<int> r;
  for (auto i : v) r.push_back(i.value);
  return r;
}

StructureModel structure_of(const sbw::SbwModel& s, const std::string& name) {
  auto in = std::make_shared<io::StructureInput>();
  in->source = "sbw generator";
  in->name = name;
  in->model = s.model;
  return StructureModel{in, nullptr};
}

py::object optional_double(const std::optional<double>& v) { return v ? py::cast(*v) : py::object(py::none()); }

py::object case_to_py(const sbw::FlutterCase& c) {
  py::dict d;
  d["label"] = c.label;
  d["modes"] = to_py(c.modes);
  d["pk"] = to_py(c.pk);
  d["k"] = to_py(c.k);
  d["mach"] = c.mach;
  d["flutter_speed"] = optional_double(c.flutter_speed);
  d["flutter_frequency"] = optional_double(c.flutter_frequency);
  d["divergence_speed"] = optional_double(c.divergence_speed);
  d["flutter_branch"] = c.flutter_branch;
  d["aero_valid"] = c.aero_valid();
  py::list xs;
  for (const auto& x : c.metrics.crossings) {
    py::dict e;
    e["class"] = aeroelastic::to_string(x.kind), e["mode"] = x.mode, e["branch"] = x.crossing.branch;
    e["velocity"] = x.crossing.velocity, e["frequency_hz"] = x.crossing.frequency_hz;
    e["peak_damping"] = x.peak_damping, e["peak_velocity"] = x.peak_velocity;
    e["restabilises_at"] = optional_double(x.restabilises_at), e["rises_to_sweep_end"] = x.rises_to_sweep_end;
    e["extrapolated"] = x.extrapolated;
    e["criterion_velocity"] = optional_double(x.criterion_velocity), e["description"] = x.description;
    xs.append(e);
  }
  d["crossings"] = xs;
  py::list names;
  for (const auto& e : c.mode_energy) {
    py::dict m;
    m["mode"] = e.mode, m["frequency_hz"] = e.frequency_hz, m["name"] = e.name;
    auto shares = [](const structure::EnergyShares& x) {
      py::dict s;
      s["axial"] = x.axial, s["torsion"] = x.torsion, s["vertical_bending"] = x.vertical_bending;
      s["in_plane_bending"] = x.in_plane_bending, s["other"] = x.other;
      return s;
    };
    m["kinetic"] = shares(e.kinetic), m["strain"] = shares(e.strain);
    py::dict comp;
    for (const auto& k : e.components) comp[py::str(k.name)] = py::make_tuple(k.kinetic, k.strain);
    m["components"] = comp;
    names.append(m);
  }
  d["mode_energy"] = names;
  d["criterion_damping"] = c.metrics.criterion_damping;
  d["criterion_velocity"] = optional_double(c.metrics.criterion_velocity);
  if (c.mode_convergence) {
    py::list counts;
    for (const auto& n : c.mode_convergence->counts) {
      py::dict e;
      e["n_modes"] = n.n_modes, e["flutter_speed"] = optional_double(n.flutter_speed);
      e["flutter_frequency"] = optional_double(n.flutter_frequency);
      e["flutter_mode"] = n.flutter_speed ? py::object(py::int_(n.flutter_mode + 1)) : py::object(py::none());
      counts.append(e);
    }
    py::dict mc;
    mc["counts"] = counts, mc["max_change"] = optional_double(c.mode_convergence->max_change);
    mc["flagged"] = c.mode_convergence->flagged, mc["settled"] = c.mode_convergence->settled;
    mc["summary"] = c.mode_convergence->summary;
    d["mode_convergence"] = mc;
  } else {
    d["mode_convergence"] = py::none();
  }
  return make("SbwFlutterCase", d);
}

py::dict model_dict(const sbw::SbwModel& s, const std::string& name) {
  py::dict d;
  d["structure"] = structure_of(s, name);
  d["mesh"] = s.mesh;
  d["report"] = s.report();
  d["wing_nodes"] = ids(s.wing_nodes);
  d["strut_nodes"] = ids(s.strut_nodes);
  d["offset_nodes"] = ids(s.offset_nodes);
  d["elastic_axis_fraction"] = s.elastic_axis_fraction;
  d["wing_mass"] = s.wing_mass, d["strut_mass"] = s.strut_mass, d["offset_mass"] = s.offset_mass;
  d["total_mass"] = s.total_mass();
  d["half_weight"] = s.half_weight;
  d["splines"] = s.splines;
  return d;
}

}  // namespace

void bind_sbw(py::module_& m) {
  py::module_ s = m.def_submodule("sbw", "the strut-braced wing (include/brace/sbw)");

  using section::HexagonalBoxLayout;
  Options<HexagonalBoxLayout>(s, "HexagonalBoxLayout",
                              "Chord fractions of spars and apex (section::HexagonalBoxLayout).")
      .rw("front_spar", &HexagonalBoxLayout::front_spar)
      .rw("apex", &HexagonalBoxLayout::apex)
      .rw("rear_spar", &HexagonalBoxLayout::rear_spar)
      .done()
      .def("validate", &HexagonalBoxLayout::validate);
  using section::Material;
  Options<Material>(s, "Material", "Isotropic material (section::Material), SI.")
      .rw("name", &Material::name)
      .rw("youngs_modulus", &Material::youngs_modulus, "E [Pa]")
      .rw("shear_modulus", &Material::shear_modulus, "G [Pa]")
      .rw("density", &Material::density, "[kg/m^3]")
      .rw("allowable_stress", &Material::allowable_stress, "[Pa]")
      .done();
  using section::AreaRatioTable;
  Options<AreaRatioTable>(s, "AreaRatioTable", "Area ratios r_i of the 14 hexagonal-box components (seed Eq. 2.7).")
      .rw("eta", &AreaRatioTable::eta)
      .prop(
          "ratio",
          [](const AreaRatioTable& t) {
            std::vector<std::vector<double>> r(t.ratio.begin(), t.ratio.end());
            return r;
          },
          [](AreaRatioTable& t, const std::vector<std::vector<double>>& r) {
            if (r.size() != t.ratio.size())
              throw ArgumentError("AreaRatioTable.ratio: 14 rows (one per component) expected, got " +
                                  std::to_string(r.size()));
            for (std::size_t i = 0; i < r.size(); ++i) t.ratio[i] = r[i];
          },
          "14 lists (t1..t6, Ac1..Ac4, As1..As4), one value per eta")
      .done()
      .def_static("assumed_default", &AreaRatioTable::assumed_default)
      .def("validate", &AreaRatioTable::validate);
  using sbw::SkinThicknessTable;
  Options<SkinThicknessTable>(s, "SkinThicknessTable", "Double-plate cover thickness t_d [m] along the span.")
      .rw("eta", &SkinThicknessTable::eta)
      .rw("thickness", &SkinThicknessTable::thickness, "[m]")
      .done()
      .def("at", &SkinThicknessTable::at, py::arg("eta"));
  using sbw::WingPointMass;
  Options<WingPointMass>(s, "WingPointMass", "Engine / pylon mass on the wing (sbw::WingPointMass).")
      .rw("name", &WingPointMass::name)
      .rw("eta", &WingPointMass::eta)
      .rw("mass", &WingPointMass::mass, "[kg]")
      .rw("offset", &WingPointMass::offset, "[m]")
      .rw("inertia", &WingPointMass::inertia, "[kg m^2]")
      .done();

  using sbw::SbwConfiguration;
  using C = SbwConfiguration;
  Options<C>(s, "SbwConfiguration",
             "The parametric strut-braced wing (sbw::SbwConfiguration), SI and radians; "
             "SbwConfiguration.seed_reference() is the seed's aircraft (Table 2.1) with docs/sbw-reference.md's "
             "choices. Nested values (wing_box, materials, tables) are copies: assign them back after editing.")
      .rw("name", &C::name)
      .rw("half_span", &C::half_span, "[m]")
      .rw("root_chord", &C::root_chord, "[m]")
      .rw("tip_chord", &C::tip_chord, "[m]")
      .rw("sweep_three_quarter", &C::sweep_three_quarter, "[rad]")
      .rw("dihedral", &C::dihedral, "[rad]")
      .rw("root_thickness_ratio", &C::root_thickness_ratio)
      .rw("tip_thickness_ratio", &C::tip_thickness_ratio)
      .rw("wing_box", &C::wing_box)
      .rw("wing_area_ratios", &C::wing_area_ratios)
      .rw("elastic_axis_fraction", &C::elastic_axis_fraction, "None: from the shear centres")
      .rw("wing_root_y", &C::wing_root_y, "[m]")
      .rw("wing_skin", &C::wing_skin)
      .rw("wing_material", &C::wing_material)
      .rw("junction_eta", &C::junction_eta, "wing-strut junction y / half_span")
      .rw("junction_chord_fraction", &C::junction_chord_fraction, "None: on the elastic axis")
      .rw("strut_chord", &C::strut_chord, "[m]")
      .rw("strut_thickness_ratio", &C::strut_thickness_ratio)
      .rw("fuselage_junction_x", &C::fuselage_junction_x, "[m]")
      .rw("fuselage_junction_y", &C::fuselage_junction_y, "[m]")
      .rw("fuselage_junction_z", &C::fuselage_junction_z, "[m]")
      .rw("fuselage_diameter", &C::fuselage_diameter, "[m]")
      .rw("strut_box", &C::strut_box)
      .rw("strut_area_ratios", &C::strut_area_ratios)
      .rw("strut_axis_fraction", &C::strut_axis_fraction)
      .rw("strut_skin_thickness", &C::strut_skin_thickness, "[m]")
      .rw("strut_material", &C::strut_material)
      .rw("offset_length", &C::offset_length, "[m]")
      .rw("offset_stiffness_factor", &C::offset_stiffness_factor)
      .rw("nonstructural_areal_density", &C::nonstructural_areal_density, "[kg/m^2]")
      .rw("strut_nonstructural_mass_per_length", &C::strut_nonstructural_mass_per_length, "[kg/m]")
      .rw("fuel_mass", &C::fuel_mass, "[kg]")
      .rw("fuel_outboard_eta", &C::fuel_outboard_eta)
      .rw("point_masses", &C::point_masses)
      .rw("gross_weight", &C::gross_weight, "[N]")
      .rw("reference_area", &C::reference_area, "[m^2]")
      .rw("cruise_mach", &C::cruise_mach)
      .rw("cruise_altitude", &C::cruise_altitude, "[m]")
      .rw("slack_load_factor", &C::slack_load_factor)
      .rw("strut_force_target", &C::strut_force_target,
          "1 g strut force the trim solves the gap for [N]; None: the slack load factor")
      .rw("analysis_altitude", &C::analysis_altitude, "[m]")
      .rw("n_modes", &C::n_modes)
      .rw("structural_damping", &C::structural_damping)
      .rw("compressive_force", &C::compressive_force)
      .done()
      .def_static("seed_reference", &C::seed_reference)
      .def("validate", &C::validate, "raises ArgumentError naming the field, its value and the rule")
      .def("chord", &C::chord, py::arg("y"))
      .def("thickness_ratio", &C::thickness_ratio, py::arg("y"))
      .def("leading_edge_x", &C::leading_edge_x, py::arg("y"))
      .def("sweep", &C::sweep, py::arg("chord_fraction"))
      .def_property_readonly("junction_y", &C::junction_y)
      .def_property_readonly("planform_area", &C::planform_area)
      .def_property_readonly("aspect_ratio", &C::aspect_ratio)
      .def_property_readonly("taper_ratio", &C::taper_ratio);

  using sbw::GeneratorOptions;
  Options<GeneratorOptions>(s, "GeneratorOptions", "Discretisation of the SBW model (sbw::GeneratorOptions).")
      .rw("wing_elements_inboard", &GeneratorOptions::wing_elements_inboard)
      .rw("wing_elements_outboard", &GeneratorOptions::wing_elements_outboard)
      .rw("strut_elements", &GeneratorOptions::strut_elements)
      .rw("offset_elements", &GeneratorOptions::offset_elements)
      .rw("section_stations", &GeneratorOptions::section_stations)
      .rw("polynomial_degree", &GeneratorOptions::polynomial_degree)
      .rw("wing_chordwise_boxes", &GeneratorOptions::wing_chordwise_boxes)
      .rw("wing_spanwise_boxes_inboard", &GeneratorOptions::wing_spanwise_boxes_inboard)
      .rw("wing_spanwise_boxes_outboard", &GeneratorOptions::wing_spanwise_boxes_outboard)
      .rw("strut_chordwise_boxes", &GeneratorOptions::strut_chordwise_boxes)
      .rw("strut_spanwise_boxes", &GeneratorOptions::strut_spanwise_boxes)
      .rw("include_strut", &GeneratorOptions::include_strut)
      .choice("formulation", &GeneratorOptions::formulation,
              {{structure::BeamFormulation::kExact, "exact"}, {structure::BeamFormulation::kHermite, "hermite"}})
      .done()
      .def("validate", &GeneratorOptions::validate);

  using sbw::ReferenceOptions;
  Options<ReferenceOptions>(s, "ReferenceOptions", "Options of the reference analysis (sbw::ReferenceOptions).")
      .rw("generator", &ReferenceOptions::generator)
      .rw("load_factor", &ReferenceOptions::load_factor, "trim load factor n (the preload of the modes)")
      .rw("velocities", &ReferenceOptions::velocities, "PK sweep [m/s TAS]; empty: 40..500 step 4")
      .rw("reduced_frequencies", &ReferenceOptions::reduced_frequencies, "of Q(k); empty: 0..1.2 (16 values)")
      .rw("mach", &ReferenceOptions::mach, "DLM Mach; None: matched to the flutter speed")
      .rw("mach_iterations", &ReferenceOptions::mach_iterations)
      .rw("k_method", &ReferenceOptions::k_method, "also solve with K")
      .rw("cantilever", &ReferenceOptions::cantilever, "also the strutless wing")
      .rw("strut_force_variant", &ReferenceOptions::strut_force_variant, "also trim with this 1 g strut force [N]")
      .rw("run_trim", &ReferenceOptions::run_trim, "trim at cruise (without it: no preload, no strut force)")
      .rw("run_buckling", &ReferenceOptions::run_buckling, "buckling factor of the trimmed forces")
      .rw("run_flutter", &ReferenceOptions::run_flutter, "GAF + flutter (modes are always computed)")
      .prop(
          "mode_counts", [](const ReferenceOptions& o) { return o.mode_convergence.mode_counts; },
          [](ReferenceOptions& o, const std::vector<int>& v) { o.mode_convergence.mode_counts = v; },
          "the mode-count check: V_f at these numbers of modes (default [10, 20, 30]; []: off)")
      .done()
      .def("validate", &ReferenceOptions::validate);

  s.def(
      "build_model",
      [](const C& c, const py::object& options, const py::kwargs& kw) {
        const auto o = options_from<GeneratorOptions>(options, kw, "GeneratorOptions");
        sbw::SbwModel sm;
        {
          py::gil_scoped_release release;
          sm = sbw::build_sbw_model(c, o);
        }
        return model_dict(sm, c.name);
      },
      py::arg("configuration"), py::arg("options") = py::none(),
      "The SBW beam model, lifting surfaces and splines (sbw::build_sbw_model) as a dict: structure "
      "(StructureModel), mesh, report, wing_nodes, strut_nodes, offset_nodes, masses, splines.");

  s.def(
      "run_reference_analysis",
      [](const C& c, const py::object& options, const py::object& progress, const py::kwargs& kw) {
        const auto o = options_from<ReferenceOptions>(options, kw, "ReferenceOptions");
        std::function<void(const std::string&)> p;
        if (!progress.is_none()) {
          auto cb = std::make_shared<py::object>(progress);
          p = [cb](const std::string& line) {
            py::gil_scoped_acquire acquire;
            (*cb)(line);
          };
        }
        sbw::ReferenceResult r;
        {
          py::gil_scoped_release release;
          r = sbw::run_reference_analysis(c, o, p);
        }
        py::dict d;
        d["model"] = structure_of(r.model, c.name);
        d["model_report"] = r.model.report();
        d["wing_nodes"] = ids(r.model.wing_nodes);
        d["strut_nodes"] = ids(r.model.strut_nodes);
        d["trim"] = to_py(r.trim);
        d["variant_trim"] = r.variant_trim ? to_py(*r.variant_trim) : py::object(py::none());
        d["variant_force"] = r.variant_force;
        d["trim_velocity"] = r.trim_velocity, d["trim_density"] = r.trim_density;
        d["buckling_status"] = status_name(r.buckling_status);
        d["buckling_factor"] = r.buckling_factor;
        d["with_preload"] = case_to_py(r.with_preload);
        d["without_preload"] = case_to_py(r.without_preload);
        d["cantilever"] = case_to_py(r.cantilever);
        d["analysis_density"] = r.analysis_density, d["speed_of_sound"] = r.speed_of_sound;
        d["reference_chord"] = r.reference_chord, d["dive_speed"] = r.dive_speed;
        py::dict sec;
        for (const auto& [k, v] : r.seconds) sec[py::str(k)] = v;
        d["seconds"] = sec;
        d["notes"] = r.notes;
        d["report"] = r.report();
        return make("SbwReferenceResult", d);
      },
      py::arg("configuration"), py::arg("options") = py::none(), py::arg("progress") = py::none(),
      "What `brace sbw` runs: model, trim with the slack strut, buckling margin, modes and flutter with and "
      "without the compressive force (and the strutless wing). Keywords override ReferenceOptions fields. "
      "Returns SbwReferenceResult; numerical trouble is in the statuses.");
}

}  // namespace brace::python
