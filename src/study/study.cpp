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

std::string hex(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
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

const ParameterisedModel& Study::the_model() const {
  if (!model) throw ArgumentError("study '" + name + "': no model (the parameterised model the study varies)");
  return *model;
}

std::vector<std::string> resolved_outputs(const Study& study) {
  return study.outputs.empty() ? study.the_model().default_outputs(study.reference_speed || study.reference_from_base)
                               : study.outputs;
}

void Study::validate() const {
  const ParameterisedModel& m = the_model();
  sample.validate();
  if (sample.names.empty()) throw ArgumentError("study '" + name + "': no parameters");
  for (const auto& n : sample.names) (void)find_parameter(m.parameters(), n);
  const bool ratio_source = reference_speed.has_value() || reference_from_base;
  if (reference_speed && !(*reference_speed > 0.0 && std::isfinite(*reference_speed)))
    throw ArgumentError("study '" + name + "': reference speed must be > 0 [m/s], got " +
                        std::to_string(*reference_speed));
  for (const auto& o : outputs) {
    m.check_output(o);
    if (m.needs_reference_speed(o) && !ratio_source)
      throw ArgumentError("study '" + name + "': output '" + o +
                          "' needs a reference speed (reference: {speed: ...} or reference: base)");
    if (const std::string why = m.unavailable(o); !why.empty())
      throw ArgumentError("study '" + name + "': output '" + o + "' " + why);
  }
  for (const auto& s : response_surfaces) {
    bool found = false;
    for (const auto& o : outputs.empty() ? m.default_outputs(ratio_source) : outputs) found = found || o == s.output;
    if (!found) throw ArgumentError("study '" + name + "': response surface of '" + s.output + "', not a study output");
    if (s.degree < 1 || s.degree > 3)
      throw ArgumentError("study '" + name + "': response-surface degree must be 1..3, got " +
                          std::to_string(s.degree));
  }
  m.validate();
  for (std::size_t i = 0; i < sample.points.size(); ++i) {
    try {
      m.check_point(sample.names, sample.points[i]);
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
     << " " << the_model().signature();
  return os.str();
}

PointResult evaluate_point(const Study& study, int index, const std::vector<double>& x,
                           std::optional<double> reference_speed, const std::shared_ptr<aero::AicCache>& cache) {
  const auto t0 = std::chrono::steady_clock::now();
  PointResult p;
  p.index = index;
  p.parameters = x;
  std::vector<std::string> outputs;
  try {
    const ParameterisedModel& m = study.the_model();
    outputs = index < 0 ? std::vector<std::string>{m.reference_output()} : resolved_outputs(study);
    const ModelEvaluation e =
        m.evaluate(x.empty() ? std::vector<std::string>{} : study.sample.names, x, outputs, reference_speed, cache);
    if (e.outputs.size() != outputs.size())
      throw ArgumentError("the study model returned " + std::to_string(e.outputs.size()) + " outputs for " +
                          std::to_string(outputs.size()));
    p.aic_hits = e.aic_hits;
    p.aic_misses = e.aic_misses;
    std::string why;
    for (std::size_t j = 0; j < outputs.size(); ++j) {
      const std::string& o = outputs[j];
      OutputValue v = e.outputs[j];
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
