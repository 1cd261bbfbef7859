// A design study and the evaluation of one point (see study.hpp).
#include "brace/study/study.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>

#include "brace/core/error.hpp"

namespace brace::study {

namespace {

constexpr std::string_view kCases[] = {"with_pkg", "without_pkg", "cantilever"};
constexpr std::string_view kCaseQuantities[] = {"flutter_speed",    "flutter_frequency", "flutter_mode",
                                                "divergence_speed", "flutter_ratio",     "mach"};
constexpr std::string_view kGlobal[] = {"trim.alpha", "trim.strut_force", "trim.iterations", "buckling_factor",
                                        "dive_speed"};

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

std::vector<std::string> output_examples() {
  std::vector<std::string> v;
  for (auto c : kCases) {
    for (auto q : kCaseQuantities) v.push_back(std::string(c) + "." + std::string(q));
    v.push_back(std::string(c) + ".f1");
  }
  for (auto g : kGlobal) v.emplace_back(g);
  return v;
}

const sbw::FlutterCase& case_of(const sbw::ReferenceResult& r, int i) {
  return i == 0 ? r.with_preload : i == 1 ? r.without_preload : r.cantilever;
}

}  // namespace

std::string_view to_string(PointStatus s) noexcept {
  switch (s) {
    case PointStatus::kSuccess:
      return "success";
    case PointStatus::kPartial:
      return "partial";
    case PointStatus::kFailed:
      return "failed";
  }
  return "failed";
}

PointStatus point_status_from_string(std::string_view s) {
  if (s == "success") return PointStatus::kSuccess;
  if (s == "partial") return PointStatus::kPartial;
  if (s == "failed") return PointStatus::kFailed;
  throw ArgumentError("unknown point status '" + std::string(s) + "' (success, partial, failed)");
}

void check_output_name(std::string_view name) {
  const auto [c, q] = split_case(name);
  bool ok = false;
  if (c >= 0) {
    for (auto k : kCaseQuantities) ok = ok || q == k;
    ok = ok || frequency_index(q).has_value();
  } else {
    for (auto g : kGlobal) ok = ok || name == g;
  }
  if (ok) return;
  const auto examples = output_examples();
  std::ostringstream os;
  os << "unknown study output '" << name << "'";
  if (auto s = nearest_name(name, examples)) os << " (did you mean '" << *s << "'?)";
  os << "; outputs are <case>.{flutter_speed, flutter_frequency, flutter_mode, divergence_speed, flutter_ratio, "
        "mach, f1, f2, ...} with <case> = with_pkg, without_pkg, cantilever, and trim.alpha, trim.strut_force, "
        "trim.iterations, buckling_factor, dive_speed";
  throw ArgumentError(os.str());
}

std::vector<std::string> default_outputs(bool with_ratio, bool cantilever) {
  std::vector<std::string> v;
  std::vector<std::string> cases = {"with_pkg", "without_pkg"};
  if (cantilever) cases.emplace_back("cantilever");
  for (const auto& c : cases) {
    v.push_back(c + ".flutter_speed");
    v.push_back(c + ".flutter_frequency");
    v.push_back(c + ".flutter_mode");
    if (with_ratio) v.push_back(c + ".flutter_ratio");
  }
  v.emplace_back("with_pkg.divergence_speed");
  v.emplace_back("buckling_factor");
  v.emplace_back("trim.strut_force");
  v.emplace_back("trim.alpha");
  for (int i = 1; i <= 4; ++i) v.push_back("with_pkg.f" + std::to_string(i));
  return v;
}

void Study::validate() const {
  sample.validate();
  if (sample.names.empty()) throw ArgumentError("study '" + name + "': no parameters");
  for (const auto& n : sample.names) (void)parameter_info(n);
  const bool ratio_source = reference_speed.has_value() || reference_from_base;
  if (reference_speed && !(*reference_speed > 0.0 && std::isfinite(*reference_speed)))
    throw ArgumentError("study '" + name + "': reference speed must be > 0 [m/s], got " +
                        std::to_string(*reference_speed));
  for (const auto& o : outputs) {
    check_output_name(o);
    const auto [c, q] = split_case(o);
    if (q == "flutter_ratio" && !ratio_source)
      throw ArgumentError("study '" + name + "': output '" + o +
                          "' needs a reference speed (reference: {speed: ...} or reference: base)");
    if (c == 2 && !options.cantilever)
      throw ArgumentError("study '" + name + "': output '" + o + "' needs the 'cantilever' analysis");
  }
  for (const auto& s : response_surfaces) {
    bool found = false;
    for (const auto& o : outputs.empty() ? default_outputs(ratio_source, options.cantilever) : outputs)
      found = found || o == s.output;
    if (!found) throw ArgumentError("study '" + name + "': response surface of '" + s.output + "', not a study output");
    if (s.degree < 1 || s.degree > 3)
      throw ArgumentError("study '" + name + "': response-surface degree must be 1..3, got " +
                          std::to_string(s.degree));
  }
  options.validate();
  base.validate();
  for (std::size_t i = 0; i < sample.points.size(); ++i) {
    try {
      const PointSettings s = settings(sample.points[i]);
      s.config.validate();
      s.options.validate();
    } catch (const Error& e) {
      std::ostringstream os;
      os << "study '" << name << "': point " << i << " (";
      for (std::size_t j = 0; j < sample.names.size(); ++j)
        os << (j ? ", " : "") << sample.names[j] << " = " << sample.points[i][j];
      os << "): " << e.what();
      throw ArgumentError(os.str());
    }
  }
}

PointSettings Study::settings(const std::vector<double>& x) const {
  PointSettings s{base, options};
  if (!x.empty() && x.size() != sample.names.size())
    throw ArgumentError("Study::settings: " + std::to_string(x.size()) + " values for " +
                        std::to_string(sample.names.size()) + " parameters");
  for (std::size_t j = 0; j < x.size(); ++j) set_parameter(s, sample.names[j], x[j]);
  if (resize_skins) {
    const sbw::SkinSizing z = sbw::size_reference_skins(s.config);
    s.config.wing_skin = z.wing;
    s.config.strut_skin_thickness = z.strut_thickness;
  }
  return s;
}

std::string Study::signature() const {
  std::ostringstream os;
  os << "names";
  for (const auto& n : sample.names) os << " " << n;
  os << "\npoints";
  for (const auto& p : sample.points) {
    for (double v : p) os << " " << hex(v);
    os << ";";
  }
  os << "\noutputs";
  for (const auto& o : outputs) os << " " << o;
  os << "\nreference " << (reference_speed ? hex(*reference_speed) : std::string("none")) << " " << reference_from_base
     << " resize " << resize_skins;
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

Analysis default_analysis() {
  return
      [](const sbw::SbwConfiguration& c, const sbw::ReferenceOptions& o) { return sbw::run_reference_analysis(c, o); };
}

OutputValue extract_output(const sbw::ReferenceResult& r, std::string_view name, std::optional<double> v_ref) {
  const auto [ci, q] = split_case(name);
  OutputValue out;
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
  const sbw::FlutterCase& c = case_of(r, ci);
  if (auto i = frequency_index(q)) {
    if (need(c.modes.frequency_hz.size() >= *i, "no mode " + std::to_string(*i) + " (" +
                                                    std::to_string(c.modes.frequency_hz.size()) + " modes, " +
                                                    std::string(brace::to_string(c.modes.status)) + ")"))
      out.value = c.modes.frequency_hz[*i - 1];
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
  } else if (q == "mach") {
    if (need(!c.pk.branches.empty(), not_solved)) out.value = c.mach;
  }
  return out;
}

PointResult evaluate_point(const Study& study, int index, const std::vector<double>& x,
                           std::optional<double> reference_speed, const Analysis& analysis,
                           const std::shared_ptr<aero::AicCache>& cache) {
  const auto t0 = std::chrono::steady_clock::now();
  PointResult p;
  p.index = index;
  p.parameters = x;
  const std::vector<std::string> outputs =
      index < 0 ? std::vector<std::string>{"with_pkg.flutter_speed"}
                : (study.outputs.empty()
                       ? default_outputs(study.reference_speed || study.reference_from_base, study.options.cantilever)
                       : study.outputs);
  try {
    PointSettings s = study.settings(x);
    if (cache) s.options.aic_cache = cache;
    const sbw::ReferenceResult r = analysis ? analysis(s.config, s.options) : default_analysis()(s.config, s.options);
    p.aic_hits = r.aic_hits;
    p.aic_misses = r.aic_misses;
    std::string why;
    for (const auto& o : outputs) {
      OutputValue v = extract_output(r, o, reference_speed);
      if (v.value && !std::isfinite(*v.value)) {
        v.value.reset();
        v.missing = o + ": not finite";
      }
      p.outputs.push_back(v.value);
      if (!v.value) why += (why.empty() ? "" : "; ") + v.missing;
    }
    p.status = why.empty() ? PointStatus::kSuccess : PointStatus::kPartial;
    p.reason = why;
  } catch (const std::exception& e) {
    p.outputs.assign(outputs.size(), std::nullopt);
    p.status = PointStatus::kFailed;
    p.reason = e.what();
  }
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

}  // namespace brace::study
