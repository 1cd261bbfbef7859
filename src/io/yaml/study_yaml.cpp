// The study file (see study_yaml.hpp and docs/studies.md).
#include "brace/io/yaml/study_yaml.hpp"

#include "brace/core/error.hpp"
#include "brace/io/yaml/sbw_yaml.hpp"
#include "brace/sbw/study_model.hpp"

namespace brace::io {

namespace {

Dimension dimension_of(const std::string& unit) {
  if (unit == "m") return Dimension::kLength;
  if (unit == "kg") return Dimension::kMass;
  if (unit == "rad") return Dimension::kAngle;
  if (unit == "kg/m") return Dimension::kMassPerLength;
  if (unit == "Hz") return Dimension::kFrequency;
  if (unit == "m/s") return Dimension::kVelocity;
  if (unit == "N") return Dimension::kForce;
  // "kg/m^2" (no dimension of its own: a bare SI number) and "1"
  return Dimension::kDimensionless;
}

// Values of a list, or {linspace: [a, b, n]} with a, b quantities.
std::vector<double> read_values(const YamlView& v, Dimension d) {
  if (v.is_sequence()) return v.as_quantities(d);
  if (v.is_map()) {
    v.check_keys({"linspace"});
    const auto l = v.at("linspace");
    const auto e = l.elements();
    if (e.size() != 3) throw l.error("linspace: expected [first, last, count]");
    const int n = e[2].as<int>();
    if (n < 1) throw e[2].error("linspace: count must be >= 1");
    return study::linspace(e[0].as_quantity(d), e[1].as_quantity(d), n);
  }
  throw v.error("expected a list of values or {linspace: [first, last, count]}");
}

void read_options(const YamlView& o, sbw::ReferenceOptions& r, ErrorCollector& errors) {
  o.check_keys({"velocities", "reduced_frequencies", "mach", "mach_iterations", "mach_quantum", "mach_limit",
                "load_factor", "mode_counts", "generator"},
               errors);
  errors.capture([&] {
    if (auto v = o.find("mode_counts")) {
      std::vector<int> counts;
      for (const auto& e : v->elements()) counts.push_back(e.as<int>());
      sbw::ReferenceOptions check;
      check.mode_convergence.mode_counts = counts;
      try {
        check.mode_convergence.validate();
      } catch (const ArgumentError& x) {
        throw v->error(std::string(x.what()) + " (mode_counts: [] turns the mode-count check off)");
      }
      r.mode_convergence.mode_counts = counts;
    }
  });
  errors.capture([&] {
    if (auto v = o.find("velocities")) r.velocities = read_values(*v, Dimension::kVelocity);
  });
  errors.capture([&] {
    if (auto v = o.find("reduced_frequencies")) r.reduced_frequencies = read_values(*v, Dimension::kDimensionless);
  });
  errors.capture([&] {
    if (auto v = o.find("mach")) {
      if (v->is_scalar() && v->as<std::string>() == "matched")
        r.mach.reset();
      else
        r.mach = v->as<double>();
    }
  });
  errors.capture([&] { r.mach_iterations = o.optional<int>("mach_iterations", r.mach_iterations); });
  errors.capture([&] { r.mach_quantum = o.optional<double>("mach_quantum", r.mach_quantum); });
  errors.capture([&] { r.mach_limit = o.optional<double>("mach_limit", r.mach_limit); });
  errors.capture([&] { r.load_factor = o.optional<double>("load_factor", r.load_factor); });
  if (auto g = o.find("generator")) {
    g->check_keys({"wing_elements_inboard", "wing_elements_outboard", "strut_elements", "offset_elements",
                   "section_stations", "polynomial_degree", "wing_chordwise_boxes", "wing_spanwise_boxes_inboard",
                   "wing_spanwise_boxes_outboard", "strut_chordwise_boxes", "strut_spanwise_boxes", "formulation"},
                  errors);
    auto& x = r.generator;
    auto i = [&](const char* k, int& f) { errors.capture([&] { f = g->optional<int>(k, f); }); };
    i("wing_elements_inboard", x.wing_elements_inboard);
    i("wing_elements_outboard", x.wing_elements_outboard);
    i("strut_elements", x.strut_elements);
    i("offset_elements", x.offset_elements);
    i("section_stations", x.section_stations);
    i("polynomial_degree", x.polynomial_degree);
    i("wing_chordwise_boxes", x.wing_chordwise_boxes);
    i("wing_spanwise_boxes_inboard", x.wing_spanwise_boxes_inboard);
    i("wing_spanwise_boxes_outboard", x.wing_spanwise_boxes_outboard);
    i("strut_chordwise_boxes", x.strut_chordwise_boxes);
    i("strut_spanwise_boxes", x.strut_spanwise_boxes);
    errors.capture([&] {
      if (auto f = g->find("formulation")) {
        const auto s = f->as<std::string>();
        if (s == "exact")
          x.formulation = structure::BeamFormulation::kExact;
        else if (s == "hermite")
          x.formulation = structure::BeamFormulation::kHermite;
        else
          throw f->error("formulation: 'exact' or 'hermite', got '" + s + "'");
      }
    });
  }
}

// An ArgumentError of the study module as an InputError at `v`.
template <class F>
void located(const YamlView& v, ErrorCollector& errors, F f) {
  errors.capture([&] {
    try {
      f();
    } catch (const ArgumentError& e) {
      throw v.error(e.what());
    }
  });
}

// `base:` of a study or calibration file: seed_reference, an inline configuration or a file.
void read_base(const YamlView& root, const std::filesystem::path& base_dir, sbw::SbwConfiguration& base,
               std::string& source, std::vector<std::filesystem::path>& files, ErrorCollector& errors) {
  if (auto b = root.find("base")) {
    if (b->is_map()) {
      source = "inline";
      base = read_sbw_configuration(*b, errors);
    } else {
      errors.capture([&] {
        const auto text = b->as<std::string>();
        if (text != "seed_reference") {
          std::filesystem::path p(text);
          if (p.is_relative()) p = base_dir / p;
          source = p.string();
          files.push_back(p);
          base = read_sbw_yaml_file(p);
        }
      });
    }
  }
}

StudyInput read(const YamlDocument& doc, const std::filesystem::path& base_dir) {
  ErrorCollector errors;
  const YamlView root = doc.root();
  root.check_keys({"brace_study", "name", "description", "base", "parameters", "sample", "analyses", "outputs",
                   "reference", "resize_skins", "options", "response_surfaces", "sensitivities", "plots", "threads"},
                  errors);
  StudyInput in;
  study::Study& s = in.study;
  // The study file describes a strut-braced wing study: the model the study varies.
  auto model = std::make_shared<sbw::StudyModel>();
  auto& base = model->base;
  auto& options = model->options;
  errors.capture([&] {
    if (auto v = root.find("brace_study"))
      if (v->as<int>() != 1) throw v->error("study format version " + v->as<std::string>() + " is not known (1)");
  });
  errors.capture([&] { s.name = root.optional<std::string>("name", "study"); });
  read_base(root, base_dir, base, in.base_source, in.files, errors);
  // analyses
  options.cantilever = false;
  options.k_method = false;
  errors.capture([&] {
    auto a = root.find("analyses");
    if (!a) return;
    options.run_trim = options.run_buckling = options.run_flutter = false;
    for (const auto& e : a->elements()) {
      const auto w = e.as<std::string>();
      if (w == "trim")
        options.run_trim = true;
      else if (w == "buckling")
        options.run_buckling = true;
      else if (w == "flutter")
        options.run_flutter = true;
      else if (w == "modes") {
        // modes are always computed
      } else if (w == "cantilever")
        options.cantilever = true;
      else if (w == "k_method")
        options.k_method = true;
      else
        errors.add(e.error("unknown analysis '" + w + "' (trim, buckling, modes, flutter, cantilever, k_method)"));
    }
  });
  if (auto o = root.find("options")) read_options(*o, options, errors);
  errors.capture([&] { model->resize_skins = root.optional<bool>("resize_skins", false); });
  // reference
  if (auto r = root.find("reference")) {
    errors.capture([&] {
      if (r->is_scalar()) {
        if (r->as<std::string>() != "base") throw r->error("reference: 'base' or {speed: ...}");
        s.reference_from_base = true;
      } else {
        r->check_keys({"speed"});
        s.reference_speed = r->quantity("speed", Dimension::kVelocity);
      }
    });
  }
  // parameters and sample
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
  std::vector<study::ParameterRange> ranges;
  std::string kind = "grid";
  std::optional<YamlView> sample_node = root.find("sample");
  if (sample_node) {
    sample_node->check_keys({"kind", "points", "n", "seed", "centered"}, errors);
    errors.capture([&] { kind = sample_node->optional<std::string>("kind", "grid"); });
    if (kind != "grid" && kind != "list" && kind != "latin_hypercube")
      errors.add(sample_node->at("kind").error("sample kind: grid, list or latin_hypercube, got '" + kind + "'"));
  }
  errors.capture([&] {
    const YamlView p = root.at("parameters");
    if (p.is_sequence()) {
      for (const auto& e : p.elements()) {
        names.push_back(e.as<std::string>());
        located(e, errors, [&] { (void)study::find_parameter(model->parameters(), names.back()); });
      }
      return;
    }
    for (const auto& name : p.keys()) {
      const YamlView v = p.at(name);
      names.push_back(name);
      Dimension d = Dimension::kDimensionless;
      bool known = true;
      located(v, errors, [&] {
        try {
          d = dimension_of(study::find_parameter(model->parameters(), name).unit);
        } catch (...) {
          known = false;
          throw;
        }
      });
      if (!known) continue;
      if (v.is_map()) v.check_keys({"values", "linspace", "range"}, errors);
      errors.capture([&] {
        if (kind == "latin_hypercube") {
          const auto r = v.at("range").as_quantities(d);
          if (r.size() != 2) throw v.at("range").error("range: expected [lower, upper]");
          ranges.push_back({name, r[0], r[1]});
        } else if (kind == "grid") {
          if (v.is_map() && v.has("values"))
            values.push_back(read_values(v.at("values"), d));
          else if (v.is_map() && v.has("linspace"))
            values.push_back(read_values(v, d));
          else
            values.push_back(read_values(v, d));
        }
      });
    }
  });
  if (errors.empty()) {
    const YamlView where = sample_node ? *sample_node : root;
    located(where, errors, [&] {
      if (kind == "grid") {
        s.sample = study::grid_sample(names, values);
      } else if (kind == "list") {
        std::vector<std::vector<double>> pts;
        for (const auto& e : sample_node->at("points").elements()) {
          const auto x = e.elements();
          if (x.size() != names.size())
            throw e.error("a point needs " + std::to_string(names.size()) + " values, got " + std::to_string(x.size()));
          std::vector<double> pt;
          for (std::size_t j = 0; j < x.size(); ++j)
            pt.push_back(x[j].as_quantity(dimension_of(study::find_parameter(model->parameters(), names[j]).unit)));
          pts.push_back(pt);
        }
        s.sample = study::list_sample(names, pts);
      } else {
        const int n = sample_node->required<int>("n");
        const auto seed = static_cast<std::uint64_t>(sample_node->optional<std::int64_t>("seed", 1));
        s.sample = study::latin_hypercube(ranges, n, seed, sample_node->optional<bool>("centered", false));
      }
    });
  }
  // outputs
  if (auto o = root.find("outputs")) {
    for (const auto& e : o->elements()) {
      errors.capture([&] {
        const auto n = e.as<std::string>();
        located(e, errors, [&] { model->check_output(n); });
        s.outputs.push_back(n);
      });
    }
  }
  // response surfaces
  if (auto r = root.find("response_surfaces")) {
    for (const auto& e : r->elements()) {
      e.check_keys({"output", "degree", "interactions"}, errors);
      errors.capture([&] {
        study::SurfaceRequest q;
        q.output = e.required<std::string>("output");
        q.degree = e.optional<int>("degree", 2);
        q.interactions = e.optional<bool>("interactions", true);
        if (q.degree < 1 || q.degree > 3) throw e.at("degree").error("degree must be 1, 2 or 3");
        s.response_surfaces.push_back(q);
      });
    }
  }
  if (auto z = root.find("sensitivities")) {
    z->check_keys({"outputs", "relative_steps", "tolerance"}, errors);
    errors.capture([&] {
      SensitivityRequest q;
      q.outputs = z->required<std::vector<std::string>>("outputs");
      for (const auto& n : q.outputs) located(*z, errors, [&] { model->check_output(n); });
      if (auto h = z->find("relative_steps")) {
        const auto v = h->as<std::vector<double>>();
        if (v.size() != 2 || !(v[0] > v[1] && v[1] > 0.0))
          throw h->error("relative_steps: [coarse, fine] with coarse > fine > 0");
        q.options.relative_step_coarse = v[0];
        q.options.relative_step_fine = v[1];
      }
      q.options.tolerance = z->optional<double>("tolerance", q.options.tolerance);
      in.sensitivities = q;
    });
  }
  errors.capture([&] { in.plots = root.optional<bool>("plots", true); });
  errors.capture([&] { in.threads = root.optional<int>("threads", 0); });
  s.model = model;
  in.sbw_model = model;
  if (errors.empty()) located(root, errors, [&] { s.validate(); });
  errors.throw_if_any();
  return in;
}

CalibrationInput read_calibration(const YamlDocument& doc, const std::filesystem::path& base_dir) {
  ErrorCollector errors;
  const YamlView root = doc.root();
  root.check_keys({"brace_calibrate", "name", "description", "base", "options", "parameters", "targets", "solver"},
                  errors);
  CalibrationInput in;
  errors.capture([&] {
    if (auto v = root.find("brace_calibrate"))
      if (v->as<int>() != 1) throw v->error("calibration format version " + v->as<std::string>() + " is not known (1)");
  });
  errors.capture([&] { in.name = root.optional<std::string>("name", "calibration"); });
  auto model = std::make_shared<sbw::StudyModel>();
  read_base(root, base_dir, model->base, in.base_source, in.files, errors);
  // structural data only: trim (the preload), buckling and modes; never flutter
  model->options.run_flutter = false;
  model->options.cantilever = false;
  model->options.k_method = false;
  if (auto o = root.find("options")) read_options(*o, model->options, errors);
  errors.capture([&] {
    const YamlView p = root.at("parameters");
    if (!p.is_map()) throw p.error("parameters: a map of name: {start, bounds: [lower, upper]}");
    for (const auto& name : p.keys()) {
      const YamlView v = p.at(name);
      located(v, errors, [&] {
        const study::ParameterInfo& info = study::find_parameter(model->parameters(), name);
        v.check_keys({"start", "bounds"});
        const Dimension d = dimension_of(info.unit);
        study::CalibrationParameter c;
        c.name = name;
        const auto b = v.at("bounds").as_quantities(d);
        if (b.size() != 2) throw v.at("bounds").error("bounds: expected [lower, upper]");
        c.lower = b[0];
        c.upper = b[1];
        if (!(c.lower < c.upper)) throw v.at("bounds").error("bounds: lower must be < upper");
        if (v.has("start")) {
          c.start = v.at("start").as_quantity(d);
        } else {
          const auto base_value = model->base_value(name);
          if (!base_value) throw v.error("'" + name + "' has no base value (derived): give start");
          c.start = *base_value;
        }
        if (!(c.start >= c.lower && c.start <= c.upper))
          throw v.error("start " + std::to_string(c.start) + " is outside the bounds");
        in.parameters.push_back(c);
      });
    }
  });
  errors.capture([&] {
    const YamlView t = root.at("targets");
    for (const auto& e : t.elements()) {
      located(e, errors, [&] {
        e.check_keys({"output", "value", "weight", "source"});
        study::CalibrationTarget c;
        c.output = e.required<std::string>("output");
        model->check_output(c.output);
        if (model->is_aeroelastic_output(c.output))
          throw e.at("output").error("'" + c.output +
                                     "' is an aeroelastic answer: never a calibration target (calibrate to "
                                     "frequencies or a buckling factor, predict the flutter speed)");
        c.value = e.at("value").as_quantity(dimension_of(model->output_unit(c.output)));
        c.weight = e.optional<double>("weight", 1.0);
        c.source = e.optional<std::string>("source", "");
        if (!(c.weight > 0.0)) throw e.at("weight").error("weight must be > 0");
        if (c.value == 0.0) throw e.at("value").error("a target value must be != 0 (the residual is relative)");
        if (c.output == "buckling_factor" || c.output == "buckling.strut_force_ratio")
          model->options.run_buckling = true;
        in.targets.push_back(c);
      });
    }
  });
  if (auto z = root.find("solver")) {
    z->check_keys({"max_iterations", "step", "identifiability_ratio", "threads"}, errors);
    errors.capture([&] {
      in.options.max_iterations = z->optional<int>("max_iterations", in.options.max_iterations);
      in.options.step = z->optional<double>("step", in.options.step);
      in.options.identifiability_ratio = z->optional<double>("identifiability_ratio", in.options.identifiability_ratio);
      in.options.threads = z->optional<int>("threads", in.options.threads);
      in.options.validate();
    });
  }
  if (errors.empty())
    located(root, errors, [&] {
      model->validate();
      if (in.targets.empty()) throw root.error("targets: none given");
    });
  errors.throw_if_any();
  in.model = model;
  return in;
}
}  // namespace

StudyInput read_study_yaml_file(const std::filesystem::path& path) {
  StudyInput in = read(YamlDocument::load_file(path), path.parent_path());
  in.files.insert(in.files.begin(), path);
  return in;
}

StudyInput read_study_yaml_string(std::string_view text, const std::string& display_name,
                                  const std::filesystem::path& base_dir) {
  return read(YamlDocument::load_string(text, display_name), base_dir);
}

CalibrationInput read_calibration_yaml_file(const std::filesystem::path& path) {
  CalibrationInput in = read_calibration(YamlDocument::load_file(path), path.parent_path());
  in.files.insert(in.files.begin(), path);
  return in;
}

CalibrationInput read_calibration_yaml_string(std::string_view text, const std::string& display_name,
                                              const std::filesystem::path& base_dir) {
  return read_calibration(YamlDocument::load_string(text, display_name), base_dir);
}

}  // namespace brace::io
