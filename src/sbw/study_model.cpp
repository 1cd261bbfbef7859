// The strut-braced wing as a study model: its parameters by name, its outputs (see study_model.hpp).
#include "brace/sbw/study_model.hpp"

#include "brace/sbw/buckling_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "brace/core/error.hpp"
#include "brace/core/text.hpp"

namespace brace::sbw {

namespace {

using Setter = std::function<void(PointSettings&, double)>;
using Getter = std::function<std::optional<double>(const PointSettings&)>;

struct Entry {
  study::ParameterInfo info;
  Setter set;
  Getter get;
};

template <class F>
Getter always(F f) {
  return [f](const PointSettings& s) -> std::optional<double> { return f(s); };
}

std::vector<Entry> make_entries() {
  using K = study::ParameterKind;
  std::vector<Entry> e;
  auto real = [&](std::string name, std::string unit, std::string what, double SbwConfiguration::*field) {
    e.push_back({{std::move(name), std::move(unit), std::move(what), K::kReal},
                 [field](PointSettings& s, double v) { s.config.*field = v; },
                 [field](const PointSettings& s) -> std::optional<double> { return s.config.*field; }});
  };
  real("strut.junction.span_fraction", "1", "wing-strut junction y_j / (b/2) (junction_eta)",
       &SbwConfiguration::junction_eta);
  e.push_back({{"strut.junction.chord_position", "1",
                "chord fraction of the wing-strut junction, streamwise chord (junction_chord_fraction; unset: on the "
                "elastic axis)",
                K::kReal},
               [](PointSettings& s, double v) { s.config.junction_chord_fraction = v; },
               [](const PointSettings& s) { return s.config.junction_chord_fraction; }});
  real("strut.offset_length", "m", "vertical offset beam, wing axis to strut end (offset_length)",
       &SbwConfiguration::offset_length);
  real("strut.offset_stiffness_factor", "1", "multiplies EA, GJ, EI of the offset beam (offset_stiffness_factor)",
       &SbwConfiguration::offset_stiffness_factor);
  real("strut.chord", "m", "strut chord (strut_chord)", &SbwConfiguration::strut_chord);
  real("strut.thickness_ratio", "1", "strut t/c (strut_thickness_ratio)", &SbwConfiguration::strut_thickness_ratio);
  real("strut.skin_thickness", "m", "double-plate t_d of the strut box (strut_skin_thickness)",
       &SbwConfiguration::strut_skin_thickness);
  real("fuselage_junction.x", "m", "strut axis at the fuselage, x aft of the root LE (fuselage_junction_x)",
       &SbwConfiguration::fuselage_junction_x);
  real("fuselage_junction.y", "m", "strut axis at the fuselage, y (fuselage_junction_y)",
       &SbwConfiguration::fuselage_junction_y);
  real("fuselage_junction.z", "m", "strut axis at the fuselage, z (fuselage_junction_z)",
       &SbwConfiguration::fuselage_junction_z);
  real("fuel.mass", "kg", "fuel in the half wing's box (fuel_mass)", &SbwConfiguration::fuel_mass);
  e.push_back(
      {{"fuel.fraction", "1", "fuel_mass / fuel_capacity (1 = the spar-to-spar prism full at 800 kg/m^3)", K::kReal},
       [](PointSettings& s, double v) { s.config.fuel_mass = v * fuel_capacity(s.config); },
       always([](const PointSettings& s) { return s.config.fuel_mass / fuel_capacity(s.config); })});
  real("wing.nonstructural_areal_density", "kg/m^2",
       "non-structural wing mass per planform area (nonstructural_areal_density)",
       &SbwConfiguration::nonstructural_areal_density);
  real("wing.nonstructural_chord_position", "1",
       "chord fraction where the non-structural wing mass is centred (nonstructural_chord_position)",
       &SbwConfiguration::nonstructural_chord_position);
  real("wing.nonstructural_radius_of_gyration", "1",
       "radius of gyration of the non-structural wing mass about its centre / chord (nonstructural_radius_of_gyration)",
       &SbwConfiguration::nonstructural_radius_of_gyration);
  real("strut.nonstructural_mass_per_length", "kg/m", "non-structural strut mass (strut_nonstructural_mass_per_length)",
       &SbwConfiguration::strut_nonstructural_mass_per_length);
  real("fuel.outboard_eta", "1", "fuel from the root to this y / (b/2) (fuel_outboard_eta)",
       &SbwConfiguration::fuel_outboard_eta);
  e.push_back({{"wing.elastic_axis_fraction", "1", "chord fraction of the wing's elastic axis (unset: shear centres)",
                K::kReal},
               [](PointSettings& s, double v) { s.config.elastic_axis_fraction = v; },
               [](const PointSettings& s) { return s.config.elastic_axis_fraction; }});
  e.push_back({{"wing.skin_scale", "1", "multiplies every wing skin thickness t_d of the base (relative)", K::kReal},
               [](PointSettings& s, double v) {
                 for (double& t : s.config.wing_skin.thickness) t *= v;
               },
               [](const PointSettings&) -> std::optional<double> { return std::nullopt; }});
  real("flight.altitude", "m", "altitude of the flutter analysis (analysis_altitude)",
       &SbwConfiguration::analysis_altitude);
  e.push_back(
      {{"flight.mach", "1", "Mach of the DLM (ReferenceOptions::mach; unset: matched to the flutter speed)", K::kReal},
       [](PointSettings& s, double v) { s.options.mach = v; },
       [](const PointSettings& s) { return s.options.mach; }});
  e.push_back(
      {{"flight.load_factor", "1", "trim load factor n of the preload (ReferenceOptions::load_factor)", K::kReal},
       [](PointSettings& s, double v) { s.options.load_factor = v; },
       always([](const PointSettings& s) { return s.options.load_factor; })});
  real("flight.cruise_altitude", "m", "altitude of the trim (cruise_altitude)", &SbwConfiguration::cruise_altitude);
  real("structural_damping", "1", "structural damping g (structural_damping)", &SbwConfiguration::structural_damping);
  e.push_back({{"compressive_force", "1", "0 / 1: include the strut-induced P Kg (compressive_force)", K::kBoolean},
               [](PointSettings& s, double v) { s.config.compressive_force = v != 0.0; },
               always([](const PointSettings& s) { return s.config.compressive_force ? 1.0 : 0.0; })});
  real("slack_load_factor", "1", "load factor at which the strut engages (slack_load_factor)",
       &SbwConfiguration::slack_load_factor);
  e.push_back({{"n_modes", "1", "modes of the flutter analysis (n_modes)", K::kInteger},
               [](PointSettings& s, double v) { s.config.n_modes = static_cast<int>(v); },
               always([](const PointSettings& s) { return static_cast<double>(s.config.n_modes); })});
  return e;
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> e = make_entries();
  return e;
}

}  // namespace

const std::vector<study::ParameterInfo>& study_parameters();

namespace {

const Entry& entry(std::string_view name) {
  for (const auto& x : entries())
    if (x.info.name == name) return x;
  (void)study::find_parameter(study_parameters(), name);  // throws the message with the suggestion
  throw ArgumentError("unknown study parameter '" + std::string(name) + "'");
}

}  // namespace

const std::vector<study::ParameterInfo>& study_parameters() {
  static const std::vector<study::ParameterInfo> v = [] {
    std::vector<study::ParameterInfo> r;
    for (const auto& e : entries()) r.push_back(e.info);
    return r;
  }();
  return v;
}

void set_parameter(PointSettings& settings, std::string_view name, double value) {
  const Entry& e = entry(name);
  study::check_parameter_value(e.info, value);
  e.set(settings, value);
}

std::optional<double> get_parameter(const PointSettings& settings, std::string_view name) {
  return entry(name).get(settings);
}

double fuel_capacity(const SbwConfiguration& c) {
  const double y0 = c.wing_root_y, y1 = c.fuel_outboard_eta * c.half_span;
  if (!(y1 > y0)) return 0.0;
  const double box = c.wing_box.rear_spar - c.wing_box.front_spar;
  const double g = 0.5 / std::sqrt(3.0);
  double integral = 0.0;
  for (double xi : {0.5 - g, 0.5 + g}) {
    const double y = y0 + xi * (y1 - y0);
    const double ch = c.chord(y);
    integral += 0.5 * (y1 - y0) * box * ch * ch * c.thickness_ratio(y);
  }
  return kFuelDensity * integral;
}

namespace {

constexpr std::string_view kCases[] = {"with_pkg", "without_pkg", "cantilever"};
constexpr std::string_view kCaseQuantities[] = {"flutter_speed",    "flutter_frequency",   "flutter_mode",
                                                "divergence_speed", "flutter_ratio",       "mach",
                                                "criterion_speed",  "first_crossing_speed", "mode_count_change",
                                                "mode_count_flagged"};
constexpr std::string_view kGlobal[] = {"trim.alpha",      "trim.strut_force", "trim.iterations",
                                        "buckling_factor", "dive_speed",       "buckling.strut_force_ratio"};

std::string hex(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

// "<case>.<rest>" -> case index and rest; -1 when no case prefix.
std::pair<int, std::string_view> split_case(std::string_view name) {
  for (int i = 0; i < 3; ++i) {
    const std::string_view c = kCases[i];
    if (name.size() > c.size() + 1 && name.substr(0, c.size()) == c && name[c.size()] == '.')
      return {i, name.substr(c.size() + 1)};
  }
  return {-1, name};
}

// f<i> with i >= 1
std::optional<int> frequency_index(std::string_view q) {
  if (q.size() < 2 || q[0] != 'f') return std::nullopt;
  int i = 0;
  for (char c : q.substr(1)) {
    if (c < '0' || c > '9') return std::nullopt;
    i = 10 * i + (c - '0');
    if (i > 100000) return std::nullopt;
  }
  return i >= 1 ? std::optional<int>(i) : std::nullopt;
}

// <motion>_f<i> with motion vertical, in_plane, torsion: the i-th wing mode of that class.
constexpr std::string_view kMotions[] = {"vertical_f", "in_plane_f", "torsion_f"};
std::optional<std::pair<int, int>> class_frequency_index(std::string_view q) {
  for (int m = 0; m < 3; ++m) {
    const std::string_view p = kMotions[m];
    if (q.size() > p.size() && q.substr(0, p.size()) == p)
      if (auto i = frequency_index(q.substr(p.size() - 1))) return std::pair<int, int>{m, *i};
  }
  return std::nullopt;
}

// The class of a mode for the pairing outputs: -1 unless the wing has the largest kinetic
// share of the components; then the motion (0 vertical, 1 in-plane, 2 torsion, 3 axial/other)
// with the largest strain-energy share.
int wing_mode_class(const structure::ModeEnergy& e) {
  const structure::ComponentShare* top = nullptr;
  for (const auto& c : e.components)
    if (!top || c.kinetic > top->kinetic) top = &c;
  if (!top || top->name != "wing") return -1;
  const auto& s = e.strain;
  const double v[] = {s.vertical_bending, s.in_plane_bending, s.torsion, std::max(s.axial, s.other)};
  return static_cast<int>(std::max_element(std::begin(v), std::end(v)) - std::begin(v));
}

std::vector<std::string> output_examples() {
  std::vector<std::string> v;
  for (auto c : kCases) {
    for (auto q : kCaseQuantities) v.push_back(std::string(c) + "." + std::string(q));
    v.push_back(std::string(c) + ".f1");
    for (auto m : kMotions) v.push_back(std::string(c) + "." + std::string(m) + "1");
  }
  for (auto g : kGlobal) v.emplace_back(g);
  return v;
}

const FlutterCase& case_of(const ReferenceResult& r, int i) {
  return i == 0 ? r.with_preload : i == 1 ? r.without_preload : r.cantilever;
}

}  // namespace

void check_study_output(std::string_view name) {
  const auto [c, q] = split_case(name);
  bool ok = false;
  if (c >= 0) {
    for (auto k : kCaseQuantities) ok = ok || q == k;
    ok = ok || frequency_index(q).has_value() || class_frequency_index(q).has_value();
  } else {
    for (auto g : kGlobal) ok = ok || name == g;
  }
  if (ok) return;
  const auto examples = output_examples();
  std::ostringstream os;
  os << "unknown study output '" << name << "'";
  if (auto s = study::nearest_name(name, examples)) os << " (did you mean '" << *s << "'?)";
  os << "; outputs are <case>.{flutter_speed, flutter_frequency, flutter_mode, divergence_speed, flutter_ratio, "
        "criterion_speed, first_crossing_speed, mode_count_change, mode_count_flagged, "
        "mach, f1, f2, ..., vertical_f1, in_plane_f1, torsion_f1, ...} with <case> = with_pkg, without_pkg, cantilever, and trim.alpha, trim.strut_force, "
        "trim.iterations, buckling_factor, dive_speed, buckling.strut_force_ratio";
  throw ArgumentError(os.str());
}

std::vector<std::string> default_study_outputs(bool with_ratio, bool cantilever) {
  std::vector<std::string> v;
  std::vector<std::string> cases = {"with_pkg", "without_pkg"};
  if (cantilever) cases.emplace_back("cantilever");
  for (const auto& c : cases) {
    v.push_back(c + ".flutter_speed");
    v.push_back(c + ".flutter_frequency");
    v.push_back(c + ".flutter_mode");
    if (with_ratio) v.push_back(c + ".flutter_ratio");
    if (c != "cantilever") v.push_back(c + ".mode_count_flagged");
  }
  v.emplace_back("with_pkg.divergence_speed");
  v.emplace_back("buckling_factor");
  v.emplace_back("trim.strut_force");
  v.emplace_back("trim.alpha");
  for (int i = 1; i <= 4; ++i) v.push_back("with_pkg.f" + std::to_string(i));
  return v;
}

study::OutputValue extract_output(const ReferenceResult& r, std::string_view name, std::optional<double> v_ref) {
  const auto [ci, q] = split_case(name);
  study::OutputValue out;
  auto need = [&](bool ok, const std::string& why) {
    if (!ok) out.missing = std::string(name) + ": " + why;
    return ok;
  };
  if (ci < 0) {
    const bool trimmed = r.trim.status == Status::kSuccess;
    if (name == "buckling_factor") {
      if (need(trimmed && r.buckling_status == Status::kSuccess,
               "buckling " + std::string(brace::to_string(trimmed ? r.buckling_status : r.trim.status))))
        out.value = r.buckling_factor;
    } else if (name == "dive_speed") {
      out.value = r.dive_speed;
    } else if (name == "trim.iterations") {
      out.value = r.trim.iterations;
    } else if (need(trimmed, "trim " + std::string(brace::to_string(r.trim.status)) +
                                 (r.trim.message.empty() ? "" : " (" + r.trim.message + ")"))) {
      out.value = name == "trim.alpha" ? r.trim.alpha : r.trim.strut_force;
    }
    return out;
  }
  const FlutterCase& c = case_of(r, ci);
  if (auto i = frequency_index(q)) {
    if (need(c.modes.frequency_hz.size() >= *i, "no mode " + std::to_string(*i) + " (" +
                                                    std::to_string(c.modes.frequency_hz.size()) + " modes, " +
                                                    std::string(brace::to_string(c.modes.status)) + ")"))
      out.value = c.modes.frequency_hz[*i - 1];
    return out;
  }
  if (auto mi = class_frequency_index(q)) {
    // Pairing by mode type (issue "the strut-braced wing answer"): the mi->second-th wing mode
    // of the class among the computed modes, by increasing frequency.
    static constexpr const char* kWhat[] = {"vertical bending", "in-plane bending", "torsion"};
    int seen = 0;
    for (const auto& e : c.mode_energy)
      if (wing_mode_class(e) == mi->first && ++seen == mi->second) {
        out.value = e.frequency_hz;
        return out;
      }
    need(false, "only " + std::to_string(seen) + " wing " + kWhat[mi->first] + " mode(s) among the " +
                    std::to_string(c.mode_energy.size()) + " computed (analysis.n_modes)");
    return out;
  }
  const std::string not_solved = c.pk.message.empty() ? std::string("flutter not solved") : c.pk.message;
  const std::string no_flutter = c.pk.branches.empty() ? not_solved
                                                       : "no PK flutter crossing in the velocity range (" +
                                                             std::string(brace::to_string(c.pk.status)) +
                                                             (c.pk.message.empty() ? "" : ": ") + c.pk.message + ")";
  if (q == "flutter_speed") {
    if (need(c.flutter_speed.has_value(), no_flutter)) out.value = *c.flutter_speed;
  } else if (q == "flutter_frequency") {
    if (need(c.flutter_frequency.has_value(), no_flutter)) out.value = *c.flutter_frequency;
  } else if (q == "flutter_mode") {
    if (need(c.flutter_speed.has_value() && c.flutter_branch >= 0, no_flutter)) out.value = c.flutter_branch + 1;
  } else if (q == "divergence_speed") {
    if (need(c.divergence_speed.has_value(), "no PK divergence crossing in the velocity range"))
      out.value = *c.divergence_speed;
  } else if (q == "flutter_ratio") {
    if (need(v_ref.has_value(), "no reference speed (the base point has no flutter speed)") &&
        need(c.flutter_speed.has_value(), no_flutter))
      out.value = *c.flutter_speed / *v_ref;
  } else if (q == "criterion_speed") {
    if (need(c.metrics.criterion_velocity.has_value(),
             c.pk.branches.empty() ? not_solved
                                   : "no branch reaches the damping criterion g = -" +
                                         format_g(c.metrics.criterion_damping, 3) + " in the velocity range"))
      out.value = *c.metrics.criterion_velocity;
  } else if (q == "first_crossing_speed") {
    if (need(!c.metrics.crossings.empty(),
             c.pk.branches.empty() ? not_solved : "no PK flutter crossing of any class in the velocity range"))
      out.value = c.metrics.crossings.front().crossing.velocity;
  } else if (q == "mode_count_change" || q == "mode_count_flagged") {
    const auto& mc = c.mode_convergence;
    if (!need(mc.has_value(), c.pk.branches.empty() ? not_solved
                                                   : "the mode-count check did not run (mode_counts empty or no "
                                                     "larger basis than n_modes)"))
      return out;
    if (q == "mode_count_flagged")
      out.value = mc->flagged ? 1.0 : 0.0;
    else if (need(mc->max_change.has_value(), "no flutter speed at two consecutive mode counts (" + mc->summary + ")"))
      out.value = *mc->max_change;
  } else if (q == "mach") {
    if (need(!c.pk.branches.empty(), not_solved)) out.value = c.mach;
  }
  return out;
}

PointSettings StudyModel::settings(const std::vector<std::string>& names, const std::vector<double>& x) const {
  PointSettings s{base, options};
  if (x.size() != names.size())
    throw ArgumentError("StudyModel::settings: " + std::to_string(x.size()) + " values for " +
                        std::to_string(names.size()) + " parameters");
  for (std::size_t j = 0; j < x.size(); ++j) set_parameter(s, names[j], x[j]);
  if (resize_skins) {
    const SkinSizing z = size_reference_skins(s.config);
    s.config.wing_skin = z.wing;
    s.config.strut_skin_thickness = z.strut_thickness;
  }
  return s;
}

std::optional<double> StudyModel::base_value(std::string_view name) const {
  return get_parameter(PointSettings{base, options}, name);
}

std::string StudyModel::unavailable(std::string_view name) const {
  if (split_case(name).first == 2 && !options.cantilever) return "needs the 'cantilever' analysis";
  return {};
}

bool StudyModel::needs_reference_speed(std::string_view name) const {
  return split_case(name).second == "flutter_ratio";
}

std::string StudyModel::output_unit(std::string_view name) const {
  const auto [c, q] = split_case(name);
  if (c >= 0) {
    if (frequency_index(q) || class_frequency_index(q) || q == "flutter_frequency") return "Hz";
    if (q.size() > 6 && q.substr(q.size() - 6) == "_speed") return "m/s";
    return "1";
  }
  if (name == "trim.alpha") return "rad";
  if (name == "trim.strut_force") return "N";
  if (name == "dive_speed") return "m/s";
  return "1";
}

bool StudyModel::is_aeroelastic_output(std::string_view name) const {
  const auto [c, q] = split_case(name);
  return c >= 0 && !frequency_index(q).has_value() && !class_frequency_index(q).has_value();
}

void StudyModel::validate() const {
  options.validate();
  base.validate();
}

void StudyModel::check_point(const std::vector<std::string>& names, const std::vector<double>& values) const {
  const PointSettings s = settings(names, values);
  s.config.validate();
  s.options.validate();
}

study::ModelEvaluation StudyModel::evaluate(const std::vector<std::string>& names, const std::vector<double>& values,
                                            const std::vector<std::string>& outputs,
                                            std::optional<double> reference_speed,
                                            const std::shared_ptr<aero::AicCache>& cache) const {
  PointSettings s = settings(names, values);
  if (cache) s.options.aic_cache = cache;
  const ReferenceResult r = analysis ? analysis(s.config, s.options) : run_reference_analysis(s.config, s.options);
  study::ModelEvaluation e;
  e.aic_hits = r.aic_hits;
  e.aic_misses = r.aic_misses;
  std::optional<BucklingPoint> buckling;  // the seed's Sec. 3.9 safety factor, computed when asked
  for (const auto& o : outputs) {
    if (o != "buckling.strut_force_ratio") {
      e.outputs.push_back(extract_output(r, o, reference_speed));
      continue;
    }
    if (!buckling) {
      BucklingStudyOptions bo;
      bo.generator = s.options.generator;
      buckling = wing_strut_buckling(s.config, true, bo);
    }
    study::OutputValue v;
    if (buckling->status == Status::kSuccess)
      v.value = buckling->ratio;
    else
      v.missing = o + ": " + std::string(brace::to_string(buckling->status)) + " (" + buckling->message + ")";
    e.outputs.push_back(v);
  }
  return e;
}

std::string StudyModel::signature() const {
  // Continues the study's "reference ..." line (study::Study::signature), so the text is the
  // one studies wrote before the model interface: journals stay valid.
  std::ostringstream os;
  os << "resize " << resize_skins;
  const auto& o = options;
  os << "\noptions n " << hex(o.load_factor) << " mach " << (o.mach ? hex(*o.mach) : std::string("matched")) << " it "
     << o.mach_iterations << " k " << o.k_method << " cant " << o.cantilever << " trim " << o.run_trim << " buck "
     << o.run_buckling << " flut " << o.run_flutter << " v";
  for (double v : o.velocities) os << " " << hex(v);
  os << " k";
  for (double v : o.reduced_frequencies) os << " " << hex(v);
  const auto& g = o.generator;
  os << " gen " << g.wing_elements_inboard << " " << g.wing_elements_outboard << " " << g.strut_elements << " "
     << g.offset_elements << " " << g.section_stations << " " << g.polynomial_degree << " " << g.wing_chordwise_boxes
     << " " << g.wing_spanwise_boxes_inboard << " " << g.wing_spanwise_boxes_outboard << " " << g.strut_chordwise_boxes
     << " " << g.strut_spanwise_boxes << " " << static_cast<int>(g.formulation);
  // The base configuration: the fields a study most often changes (the command adds the
  // digest of the whole study file and base model to the signature it passes on).
  const auto& b = base;
  os << "\nbase " << b.name << " " << hex(b.junction_eta) << " " << hex(b.offset_length) << " " << hex(b.fuel_mass)
     << " " << hex(b.analysis_altitude) << " " << hex(b.half_span) << " " << hex(b.fuselage_junction_x) << " "
     << b.compressive_force << " " << b.n_modes;
  return os.str();
}

}  // namespace brace::sbw
