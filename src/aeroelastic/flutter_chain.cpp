// The aeroelastic chain (see flutter_chain.hpp).
#include "brace/aeroelastic/flutter_chain.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "brace/core/text.hpp"
#include "brace/core/timing.hpp"

namespace brace::aeroelastic {

ModalModelResult modal_model_for_mesh(const structure::ModesResult& modes, const geometry::Mesh& mesh,
                                      const structure::Model& structure,
                                      const std::vector<SurfaceSpline>& surface_splines,
                                      const std::vector<BeamSpline>& beam_splines,
                                      const std::vector<int>& mode_indices) {
  ModalModelResult r;
  r.transfer = build_spline_transfer(mesh, structure, surface_splines, beam_splines);
  r.status = r.transfer.status;
  r.message = r.transfer.message;
  if (r.status == Status::kSuccess) r.model = modal_model_from_modes(modes, r.transfer, mode_indices);
  return r;
}

GafTable gaf_table(const ModalShapes& shapes, const geometry::Mesh& mesh, double mach, const GafOptions& options,
                   aero::AicCache* cache) {
  aero::UnsteadyAeroOptions ao = options.aero;
  ao.mach = mach;
  const std::vector<double>& ks = options.reduced_frequencies;
  const aero::UnsteadyMethodInfo& method = aero::method_info(ao.method);
  GafTable t;
  if (method.aic_set != nullptr) {
    if (cache != nullptr) {
      const auto aic = cache->get(mesh, ks, ao);
      t = generalized_aerodynamic_forces(shapes, mesh, *aic, ks, mach, ao.reference_semichord);
    } else {
      t = generalized_aerodynamic_forces(shapes, mesh, aero::unsteady_aic_set(mesh, ks, ao), ks, mach,
                                         ao.reference_semichord);
    }
  } else {
    ao.validate();
    std::vector<aero::MotionSamples> samples;
    samples.reserve(static_cast<std::size_t>(shapes.n_mode()));
    for (int j = 0; j < shapes.n_mode(); ++j)
      samples.push_back({shapes.h.col(j), shapes.dhdx.col(j), shapes.h_load.col(j)});
    t.mach = mach;
    t.reference_semichord = ao.reference_semichord;
    t.k = ks;
    t.q = method.gaf_set(mesh, ks, samples, ao);
    t.validate();  // (generalized_aerodynamic_forces validates its own table)
  }
  t.interpolation = options.interpolation;
  if (t.interpolation != GafInterpolation::kLinear) t.validate();  // what the interpolation adds (k > 0)
  return t;
}

CriticalCrossings critical_crossings(const FlutterResult& result, double min_frequency_hz,
                                     const CrossingClassOptions& classes) {
  CriticalCrossings c;
  c.metrics = classify_crossings(result, classes);
  if (const ClassifiedCrossing* h = c.metrics.first_hard(min_frequency_hz)) {
    c.hard = *h;
    c.flutter = h->crossing;
    c.flutter_mode = h->mode;
  }
  for (const auto& x : result.crossings) {
    if (x.kind == FlutterCrossing::Kind::kFlutter && !c.first_any && x.frequency_hz > min_frequency_hz) c.first_any = x;
    if (x.kind == FlutterCrossing::Kind::kDivergence && !c.divergence) c.divergence = x;
  }
  return c;
}

void MatchedMachOptions::validate() const {
  if (mach && !(*mach >= 0.0 && *mach < 1.0))
    throw ArgumentError("MatchedMachOptions.mach = " + format_g(*mach) + " must be in [0, 1)");
  if (!(mach_limit > 0.0 && mach_limit < 1.0))
    throw ArgumentError("MatchedMachOptions.mach_limit = " + format_g(mach_limit) + " must be in (0, 1)");
  if (max_iterations < 1) throw ArgumentError("MatchedMachOptions.max_iterations must be >= 1");
  if (!(quantum >= 0.0 && quantum <= 0.05))
    throw ArgumentError("MatchedMachOptions.quantum = " + format_g(quantum) + " must be in [0, 0.05]");
  if (!(speed_of_sound > 0.0) || !std::isfinite(speed_of_sound))
    throw ArgumentError("MatchedMachOptions.speed_of_sound = " + format_g(speed_of_sound) + " must be > 0 [m/s]");
}

namespace {

double quantize(double mach, const MatchedMachOptions& o) {
  double m = std::min(o.mach_limit, mach);
  if (o.quantum > 0.0) m = std::min(o.mach_limit, o.quantum * std::round(m / o.quantum));
  return std::max(0.0, m);
}

}  // namespace

MatchedMachResult match_mach(const std::function<std::optional<double>(double mach)>& flutter_speed_at,
                             const MatchedMachOptions& o) {
  o.validate();
  MatchedMachResult r;
  const double a = o.speed_of_sound;
  double mach = o.mach ? *o.mach : quantize(o.guess, o);
  r.matched = o.mach.has_value();
  double prev_mach = 0.0, prev_h = 0.0;
  bool have_prev = false;
  for (int it = 0; it < (o.mach ? 1 : o.max_iterations); ++it) {
    r.mach = mach;
    r.flutter_speed = flutter_speed_at(mach);
    ++r.evaluations;
    if (o.mach || !r.flutter_speed) {
      r.matched = true;  // nothing to match: given, or no flutter in the range
      break;
    }
    const double x = *r.flutter_speed / a;
    r.history.emplace_back(mach, x);
    const double h = x - mach;
    r.limited = x > o.mach_limit;
    double next = quantize(x, o);
    if (!have_prev && h > 0.0 && mach < o.mach_limit && x + h >= o.mach_limit) {
      next = o.mach_limit;
    } else if (have_prev && std::abs(h - prev_h) > 1e-12 && !(mach >= o.mach_limit && x >= o.mach_limit)) {
      const double secant = mach - h * (mach - prev_mach) / (h - prev_h);
      if (std::isfinite(secant) && secant >= 0.0 && secant <= o.mach_limit) next = quantize(secant, o);
    }
    if (std::abs(next - mach) < std::max(0.5 * o.quantum, 1e-3)) {
      r.matched = true;
      break;
    }
    prev_mach = mach;
    prev_h = h;
    have_prev = true;
    mach = next;
  }
  if (!r.matched && r.flutter_speed)
    r.notes.push_back("the matched Mach did not settle in " + std::to_string(o.max_iterations) +
                      " iterations (last Q(k) at M " + std::to_string(r.mach) +
                      ", V_f / a = " + std::to_string(*r.flutter_speed / a) + ")");
  if (!o.mach && r.flutter_speed && r.limited)
    r.notes.push_back("the matched Mach V_f / a = " + std::to_string(*r.flutter_speed / a) + " is above the limit " +
                      std::to_string(o.mach_limit) + " of the linear doublet lattice (transonic): Q(k) at M " +
                      std::to_string(r.mach));
  return r;
}

FlutterChainResult run_flutter_chain(const ModalModel& model, const geometry::Mesh& mesh,
                                     const FlutterChainOptions& options, aero::AicCache* cache,
                                     const Progress& progress) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  FlutterChainResult run;
  // 1. one Q(k) table per Mach (the AICs are computed once and reused by every solve)
  for (std::size_t i = 0; i < options.tables.size(); ++i) {
    const GafRequest& req = options.tables[i];
    Stopwatch watch;
    GafOptions go = options.gaf;
    if (!req.reduced_frequencies.empty()) go.reduced_frequencies = req.reduced_frequencies;
    go.interpolation = req.interpolation;
    try {
      run.gaf[req.mach] = gaf_table(model.shapes, mesh, req.mach, go, cache);
    } catch (const ArgumentError& e) {
      throw FlutterChainError(FlutterChainError::Stage::kGaf, i, e.what());
    }
    run.gaf_seconds.push_back(watch.seconds());
    if (aero::has_aic(go.aero.method))
      say(fmt::format("M {}: {} AIC matrices ({} x {}) by {} in {:.2f} s", req.mach, go.reduced_frequencies.size(),
                      mesh.n_panel(), mesh.n_panel(), aero::to_string(go.aero.method), run.gaf_seconds.back()));
    else
      say(fmt::format("M {}: {} GAF ({} strips, {} k) in {:.2f} s", req.mach, aero::to_string(go.aero.method),
                      mesh.strips.size(), go.reduced_frequencies.size(), run.gaf_seconds.back()));
  }
  // 2. divergence per Mach
  if (options.divergence)
    for (const GafRequest& req : options.tables)
      run.divergence.emplace_back(req.mach, solve_divergence(model.structure, run.gaf.at(req.mach)));
  // 3. flutter solves
  for (std::size_t i = 0; i < options.solves.size(); ++i) {
    const FlutterSolveRequest& s = options.solves[i];
    Stopwatch watch;
    const auto table = run.gaf.find(s.mach);
    if (table == run.gaf.end())
      throw FlutterChainError(
          FlutterChainError::Stage::kSolve, i,
          "no Q(k) table at Mach " + format_g(s.mach) + " (the tables' Machs are the requested ones)");
    try {
      run.solves.push_back(solve_flutter(model.structure, table->second, s.options));
    } catch (const ArgumentError& e) {
      throw FlutterChainError(FlutterChainError::Stage::kSolve, i, e.what());
    }
    run.solve_seconds.push_back(watch.seconds());
    const FlutterResult& r = run.solves.back();
    say(fmt::format("[{}/{}] {}: {} branches x {} points in {:.2f} s: {}", i + 1, options.solves.size(), s.label,
                    r.branches.size(), r.branches.empty() ? 0 : r.branches.front().points.size(),
                    run.solve_seconds.back(), brace::to_string(r.status)));
  }
  return run;
}

ModalModel select_modes(const ModalModel& m, const std::vector<int>& idx) {
  if (idx.empty()) return m;
  const auto n = static_cast<Eigen::Index>(idx.size());
  ModalModel r;
  r.structure.mass = Eigen::MatrixXd::Zero(n, n);
  r.structure.stiffness = Eigen::MatrixXd::Zero(n, n);
  r.structure.structural_damping = m.structure.structural_damping;
  r.shapes.h.resize(m.shapes.h.rows(), n);
  r.shapes.dhdx.resize(m.shapes.dhdx.rows(), n);
  r.shapes.h_load.resize(m.shapes.h_load.rows(), n);
  r.frequency_hz.resize(n);
  for (Eigen::Index c = 0; c < n; ++c) {
    const int i = idx[static_cast<std::size_t>(c)];
    for (Eigen::Index d = 0; d < n; ++d) {
      r.structure.mass(c, d) = m.structure.mass(i, idx[static_cast<std::size_t>(d)]);
      r.structure.stiffness(c, d) = m.structure.stiffness(i, idx[static_cast<std::size_t>(d)]);
    }
    r.shapes.h.col(c) = m.shapes.h.col(i);
    r.shapes.dhdx.col(c) = m.shapes.dhdx.col(i);
    r.shapes.h_load.col(c) = m.shapes.h_load.col(i);
    r.frequency_hz[c] = m.frequency_hz[i];
    r.mode_index.push_back(m.mode_index[static_cast<std::size_t>(i)]);
  }
  return r;
}

void ModeConvergenceOptions::validate() const {
  for (std::size_t i = 0; i < mode_counts.size(); ++i)
    if (mode_counts[i] < 1 || (i > 0 && mode_counts[i] <= mode_counts[i - 1]))
      throw ArgumentError("ModeConvergenceOptions.mode_counts must be >= 1 and increase strictly (entry " +
                          std::to_string(i) + ")");
  if (!(settled > 0.0) || !std::isfinite(settled))
    throw ArgumentError("ModeConvergenceOptions.settled = " + format_g(settled) + " must be > 0");
  if (!(flag > 0.0) || !std::isfinite(flag))
    throw ArgumentError("ModeConvergenceOptions.flag = " + format_g(flag) + " must be > 0");
}

ModeConvergence mode_convergence(const ModalStructure& structure, const GafTable& gaf, const FlutterOptions& flutter,
                                 const ModeCountFlutter& headline, const ModeConvergenceOptions& options,
                                 const CrossingClassOptions& classes, double min_frequency_hz) {
  options.validate();
  const int available = static_cast<int>(structure.mass.rows());
  if (gaf.n_mode() != available)
    throw ArgumentError("mode_convergence: the table has " + std::to_string(gaf.n_mode()) + " modes, the structure " +
                        std::to_string(available));
  ModeConvergence out;
  out.counts.push_back(headline);
  for (int n : options.mode_counts) {
    if (n <= out.counts.back().n_modes) continue;
    const bool last = n >= available;
    n = std::min(n, available);
    if (n <= out.counts.back().n_modes) break;
    ModalStructure s;
    s.mass = structure.mass.topLeftCorner(n, n);
    s.stiffness = structure.stiffness.topLeftCorner(n, n);
    if (structure.damping.size() > 0) s.damping = structure.damping.topLeftCorner(n, n);
    s.structural_damping = structure.structural_damping;
    GafTable t;
    t.mach = gaf.mach;
    t.reference_semichord = gaf.reference_semichord;
    t.k = gaf.k;
    t.interpolation = gaf.interpolation;
    for (const auto& q : gaf.q) t.q.push_back(q.topLeftCorner(n, n));
    FlutterOptions fo = flutter;
    if (!options.track_added_modes && fo.n_track_modes < 0) fo.n_track_modes = headline.n_modes;
    const FlutterResult r = solve_flutter(s, t, fo);
    const CriticalCrossings x = critical_crossings(r, min_frequency_hz, classes);
    ModeCountFlutter m;
    m.n_modes = n;
    m.status = r.status;
    if (x.flutter) {
      m.flutter_speed = x.flutter->velocity;
      m.flutter_frequency = x.flutter->frequency_hz;
      m.flutter_mode = x.flutter_mode;
    }
    const ModeCountFlutter& prev = out.counts.back();
    bool settled_now = false;
    if (m.flutter_speed && prev.flutter_speed) {
      const double change = std::abs(*m.flutter_speed / *prev.flutter_speed - 1.0);
      out.max_change = std::max(out.max_change.value_or(0.0), change);
      out.flagged = out.flagged || change > options.flag;
      settled_now = change < options.settled;
    } else if (m.flutter_speed.has_value() != prev.flutter_speed.has_value()) {
      out.flagged = true;
    } else {
      settled_now = true;  // no flutter at either count
    }
    out.counts.push_back(m);
    out.settled = settled_now;
    if (settled_now || last) break;
  }
  if (out.counts.size() == 1) out.settled = true;
  std::string ns, vs;
  for (const auto& c : out.counts) {
    ns += (ns.empty() ? "" : "/") + std::to_string(c.n_modes);
    vs += (vs.empty() ? "" : " / ") +
          (c.flutter_speed ? format_g(*c.flutter_speed, 5) + " m/s (mode " + std::to_string(c.flutter_mode + 1) + ", " +
                                 format_g(*c.flutter_frequency, 4) + " Hz)"
                           : std::string("none"));
  }
  out.summary = "V_f with " + ns + " modes: " + vs + " (Q(k) at M " + format_g(gaf.mach, 4) + ")";
  if (out.max_change) out.summary += " (max change " + format_g(100.0 * *out.max_change, 3) + " %)";
  if (out.flagged)
    out.summary += " -- FLAGGED: the flutter speed changes by more than " + format_g(100.0 * options.flag, 3) +
                   " % with the mode count (or flutter appears or vanishes)";
  else if (!out.settled && out.counts.size() > 1)
    out.summary += "; not settled below " + format_g(100.0 * options.settled, 3) + " %";
  return out;
}

}  // namespace brace::aeroelastic
