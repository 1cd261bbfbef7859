// Classification of flutter crossings and the damping-criterion speed (see flutter_metrics.hpp).
#include "brace/aeroelastic/flutter_metrics.hpp"

#include <cmath>

#include "brace/core/error.hpp"
#include "brace/core/text.hpp"

namespace brace::aeroelastic {

void CrossingClassOptions::validate() const {
  if (!(hump_peak_damping >= 0.0) || !std::isfinite(hump_peak_damping))
    throw ArgumentError("CrossingClassOptions.hump_peak_damping = " + format_g(hump_peak_damping) + " must be >= 0");
  if (!(hump_speed_band >= 0.0) || !std::isfinite(hump_speed_band))
    throw ArgumentError("CrossingClassOptions.hump_speed_band = " + format_g(hump_speed_band) + " must be >= 0");
  if (!(criterion_damping > 0.0) || !std::isfinite(criterion_damping))
    throw ArgumentError("CrossingClassOptions.criterion_damping = " + format_g(criterion_damping) + " must be > 0");
}

const char* to_string(CrossingClass c) noexcept { return c == CrossingClass::kHump ? "hump" : "hard"; }

const ClassifiedCrossing* FlutterMetrics::first_hard(double min_frequency_hz) const {
  for (const auto& c : crossings)
    if (c.kind == CrossingClass::kHard && !c.extrapolated && c.crossing.frequency_hz > min_frequency_hz) return &c;
  return nullptr;
}

namespace {

// The converged oscillatory points of a branch in sweep order.
std::vector<const FlutterPoint*> usable(const FlutterBranch& b) {
  std::vector<const FlutterPoint*> v;
  for (const auto& p : b.points)
    if (p.converged && std::isfinite(p.damping_g) && !p.real_root) v.push_back(&p);
  return v;
}

// Rises of g through `level` (from below to at-or-above), interpolated: (velocity, frequency).
std::vector<std::pair<double, double>> rises_through(const std::vector<const FlutterPoint*>& pts, double level) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const FlutterPoint &a = *pts[i - 1], &c = *pts[i];
    if (!(a.damping_g < level && c.damping_g >= level)) continue;
    const double t = (level - a.damping_g) / (c.damping_g - a.damping_g);
    out.emplace_back(a.velocity + t * (c.velocity - a.velocity),
                     a.frequency_hz + t * (c.frequency_hz - a.frequency_hz));
  }
  return out;
}

}  // namespace

FlutterMetrics classify_crossings(const FlutterResult& result, const CrossingClassOptions& options) {
  options.validate();
  FlutterMetrics m;
  m.criterion_damping = options.criterion_damping;
  const double level = -options.criterion_damping;
  for (std::size_t ib = 0; ib < result.branches.size(); ++ib) {
    const auto pts = usable(result.branches[ib]);
    const auto r = rises_through(pts, level);
    if (!r.empty() && (!m.criterion_velocity || r.front().first < *m.criterion_velocity)) {
      m.criterion_velocity = r.front().first;
      m.criterion_branch = static_cast<int>(ib);
      m.criterion_frequency_hz = r.front().second;
    }
  }
  for (const FlutterCrossing& x : result.crossings) {
    if (x.kind != FlutterCrossing::Kind::kFlutter) continue;
    ClassifiedCrossing c;
    c.crossing = x;
    const auto& branch = result.branches.at(static_cast<std::size_t>(x.branch));
    c.mode = branch.mode;
    for (const FlutterCrossing& y : result.crossings)
      if (y.kind == FlutterCrossing::Kind::kRestabilises && y.branch == x.branch && y.velocity > x.velocity &&
          (!c.restabilises_at || y.velocity < *c.restabilises_at))
        c.restabilises_at = y.velocity;
    const auto pts = usable(branch);
    const double end = c.restabilises_at ? *c.restabilises_at : std::numeric_limits<double>::infinity();
    c.peak_damping = 0.0;
    c.peak_velocity = x.velocity;
    const FlutterPoint* last_in = nullptr;
    {
      // The points bracketing the crossing: the last before V_c and the first at or after it.
      const FlutterPoint *before = nullptr, *after = nullptr;
      for (const FlutterPoint* p : pts) {
        if (p->velocity < x.velocity) before = p;
        else if (!after) after = p;
      }
      c.extrapolated = (before && before->extrapolated) || (after && after->extrapolated);
    }
    for (const FlutterPoint* p : pts) {
      if (p->velocity < x.velocity || p->velocity > end) continue;
      last_in = p;
      if (p->damping_g > c.peak_damping) {
        c.peak_damping = p->damping_g;
        c.peak_velocity = p->velocity;
      }
    }
    c.rises_to_sweep_end =
        !c.restabilises_at && last_in != nullptr && last_in == pts.back() && last_in->damping_g >= c.peak_damping;
    for (const auto& [v, f] : rises_through(pts, level))
      if (v <= x.velocity) c.criterion_velocity = v;  // the last rise through -criterion before V_c
    const bool low_peak = c.peak_damping < options.hump_peak_damping && !c.rises_to_sweep_end;
    const bool short_lived = options.hump_speed_band > 0.0 && c.restabilises_at &&
                             *c.restabilises_at <= (1.0 + options.hump_speed_band) * x.velocity;
    c.kind = low_peak || short_lived ? CrossingClass::kHump : CrossingClass::kHard;
    c.description = std::string(to_string(c.kind)) + ": peak g " + format_g(c.peak_damping, 3) + " at " +
                    format_g(c.peak_velocity, 5) + " m/s" +
                    (c.restabilises_at      ? ", restabilises at " + format_g(*c.restabilises_at, 5) + " m/s"
                     : c.rises_to_sweep_end ? ", still rising at the end of the sweep"
                                            : "") +
                    (c.extrapolated ? "; on extrapolated Q(k): k = " + format_g(x.reduced_frequency, 4) +
                                          " is outside the table (not a result)"
                                    : "");
    m.crossings.push_back(std::move(c));
  }
  return m;
}

}  // namespace brace::aeroelastic
