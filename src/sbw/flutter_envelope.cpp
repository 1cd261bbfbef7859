// The flutter boundary of the strut-braced wing over the 14 CFR 25.629 envelope (see
// flutter_envelope.hpp).
#include "brace/sbw/flutter_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/aeroelastic/flutter_chain.hpp"
#include "brace/core/error.hpp"
#include "brace/core/text.hpp"
#include "brace/core/timing.hpp"
#include "brace/geometry/lifting_surface.hpp"
#include "brace/sbw/generator.hpp"
#include "brace/structure/assembly.hpp"

namespace brace::sbw {

using study::BoundarySpeed;
using study::DesignSpeeds;
using study::FlightEnvelope;
using study::kKnot;
using study::RequiredSpeeds;

namespace {

using Clock = SteadyClock;

std::string num(double v) { return format_printf("%.6g", v); }

void require(bool ok, const std::string& field, double value, const std::string& rule) {
  if (!ok) throw ArgumentError(field + " = " + num(value) + ": " + rule);
}

std::vector<double> default_altitudes() {
  std::vector<double> h;
  for (int ft = 0; ft <= 45000; ft += 5000) h.push_back(ft * kFoot);
  return h;
}

}  // namespace

DesignSpeeds design_speeds(const SbwConfiguration& config, const study::EnvelopeRules& rules) {
  return DesignSpeeds::from_cruise(config.cruise_mach, config.cruise_altitude, rules);
}

// ---------------------------------------------------------------------------------------------
// The flutter boundary

double full_fuel_mass(const SbwConfiguration& c, double usable_fraction, double fuel_density) {
  require(usable_fraction > 0.0 && usable_fraction <= 1.0, "usable_fraction", usable_fraction, "must be in (0, 1]");
  require(fuel_density > 0.0 && std::isfinite(fuel_density), "fuel_density", fuel_density, "must be > 0 [kg/m^3]");
  require(c.half_span > 0.0 && c.root_chord > 0.0 && c.tip_chord > 0.0, "half_span", c.half_span,
          "the planform must be valid (half span and chords > 0)");
  const double y0 = c.wing_root_y, y1 = c.fuel_outboard_eta * c.half_span;
  require(y1 > y0, "fuel_outboard_eta", c.fuel_outboard_eta, "must put the outboard tank end beyond wing_root_y");
  const double box = c.wing_box.rear_spar - c.wing_box.front_spar;
  // A(y) = box c(y)^2 (t/c)(y) is a cubic in y: Simpson's rule is exact.
  auto area = [&](double y) { return box * c.chord(y) * c.chord(y) * c.thickness_ratio(y); };
  const double volume = (y1 - y0) / 6.0 * (area(y0) + 4.0 * area(0.5 * (y0 + y1)) + area(y1));
  return usable_fraction * fuel_density * volume;
}

std::string to_string(EnvelopeCase c) {
  switch (c) {
    case EnvelopeCase::kWithPreload:
      return "with P Kg";
    case EnvelopeCase::kWithoutPreload:
      return "without P Kg";
    case EnvelopeCase::kCantilever:
      return "cantilever";
  }
  return "?";
}

void FlutterEnvelopeOptions::validate() const {
  rules.validate();
  if (speeds) speeds->validate();
  for (std::size_t i = 0; i < altitudes.size(); ++i) {
    require(std::isfinite(altitudes[i]), "FlutterEnvelopeOptions.altitudes[" + std::to_string(i) + "]", altitudes[i],
            "must be finite [m]");
    if (i > 0)
      require(altitudes[i] > altitudes[i - 1], "FlutterEnvelopeOptions.altitudes[" + std::to_string(i) + "]",
              altitudes[i], "must increase strictly");
    (void)aeroelastic::standard_atmosphere(aeroelastic::GeometricAltitude{altitudes[i]});  // domain
  }
  for (std::size_t i = 0; i < fuel_masses.size(); ++i)
    require(fuel_masses[i] >= 0.0 && std::isfinite(fuel_masses[i]),
            "FlutterEnvelopeOptions.fuel_masses[" + std::to_string(i) + "]", fuel_masses[i], "must be >= 0 [kg]");
  if (cases.empty()) throw ArgumentError("FlutterEnvelopeOptions.cases is empty: name at least one case");
  require(eas_min > 0.0, "FlutterEnvelopeOptions.eas_min", eas_min, "must be > 0 [m/s]");
  require(eas_max > eas_min, "FlutterEnvelopeOptions.eas_max", eas_max, "must be > eas_min = " + num(eas_min));
  require(eas_step > 0.0 && (eas_max - eas_min) / eas_step <= 5000.0, "FlutterEnvelopeOptions.eas_step", eas_step,
          "must be > 0 with at most 5000 steps");
  reference.validate();
}

const EnvelopeCurve* FlutterEnvelopeResult::critical_curve() const {
  const EnvelopeCurve* best = nullptr;
  for (const auto& c : curves)
    if (c.min_margin && (!best || *c.min_margin < *best->min_margin)) best = &c;
  return best;
}

namespace {

// One structural model of the boundary: modal model on its mesh, Q(k) per Mach (cached).
struct CaseModel {
  EnvelopeCase kind;
  const SbwModel* model = nullptr;
  aeroelastic::ModalModel modal;
  std::map<double, aeroelastic::GafTable> gaf;  // by DLM Mach
  std::optional<double> mach_guess;             // the Mach of this case's last point
};

struct Solver {
  const FlutterEnvelopeOptions& o;
  std::vector<double> ks;
  double b = 0.0;
  aero::AicCache& cache;
  double last_mach = 0.0;  // of the last matched point of any case: the first guess of a new case
  long gaf_hits = 0, gaf_misses = 0;

  const aeroelastic::GafTable& gaf(CaseModel& c, double mach) {
    auto it = c.gaf.find(mach);
    if (it != c.gaf.end()) {
      ++gaf_hits;
      return it->second;
    }
    ++gaf_misses;
    aeroelastic::GafOptions go;
    go.aero.method = aero::UnsteadyMethod::kDlm;
    go.aero.reference_semichord = b;
    go.reduced_frequencies = ks;
    return c.gaf.emplace(mach, aeroelastic::gaf_table(c.modal.shapes, c.model->mesh, mach, go, &cache)).first->second;
  }

  // PK at one density and DLM Mach; fills the flutter fields of p.
  void solve(CaseModel& c, double mach, EnvelopePoint& p) {
    aeroelastic::FlutterOptions fo;
    fo.method = aeroelastic::FlutterMethod::kPK;
    fo.densities = {p.density};
    fo.reference_density = aeroelastic::kSeaLevelDensity;
    const double to_tas = std::sqrt(aeroelastic::kSeaLevelDensity / p.density);
    for (double v = o.eas_min; v <= o.eas_max + 1e-9; v += o.eas_step) fo.velocities.push_back(v * to_tas);
    const aeroelastic::FlutterResult r = aeroelastic::solve_flutter(c.modal.structure, gaf(c, mach), fo);
    p.dlm_mach = mach;
    p.flutter_tas.reset();
    p.flutter_eas.reset();
    p.flutter_frequency.reset();
    p.divergence_tas.reset();
    p.flutter_mode = -1;
    p.status = r.status;
    p.message = r.message;
    p.pk_notes = r.notes;
    const aeroelastic::CriticalCrossings x = aeroelastic::critical_crossings(r);
    if (x.flutter) {
      p.flutter_tas = x.flutter->velocity;
      p.flutter_eas = x.flutter->velocity / to_tas;
      p.flutter_frequency = x.flutter->frequency_hz;
      p.flutter_mode = x.flutter_mode;
    }
    if (x.divergence) p.divergence_tas = x.divergence->velocity;
    if (!p.flutter_tas) {
      p.status = Status::kNoSolution;
      p.message = format_printf("no flutter crossing for EAS %g..%g m/s (TAS %.1f..%.1f m/s) at M %g", o.eas_min,
                                fo.velocities.back() / to_tas, fo.velocities.front(), fo.velocities.back(), mach);
    } else if (p.status == Status::kNoSolution) {
      p.status = Status::kSuccess;
    }
  }

  // The matched point: M = min(limit, V_f / a), from the case's last Mach.
  EnvelopePoint matched(CaseModel& c, const RequiredSpeeds& req) {
    EnvelopePoint p;
    p.altitude = req.altitude;
    p.density = req.density;
    p.speed_of_sound = req.speed_of_sound;
    const ReferenceOptions& ro = o.reference;
    aeroelastic::MatchedMachOptions mo;  // the matched-Mach loop of every front end
    mo.guess = c.mach_guess.value_or(last_mach);
    mo.speed_of_sound = req.speed_of_sound;
    mo.mach_limit = ro.mach_limit;
    mo.max_iterations = ro.mach_iterations;
    mo.quantum = ro.mach_quantum;
    const aeroelastic::MatchedMachResult m = aeroelastic::match_mach(
        [&](double mach) {
          solve(c, mach, p);
          return p.flutter_tas;
        },
        mo);
    p.mach_iterations = m.evaluations;
    p.mach_converged = m.matched;
    if (p.flutter_tas) {
      c.mach_guess = p.dlm_mach;
      last_mach = p.dlm_mach;
      p.flutter_mach = *p.flutter_tas / req.speed_of_sound;
    }
    return p;
  }
};

void finish_point(EnvelopePoint& p, const BoundarySpeed& need, const ReferenceOptions& ro, double eas_max) {
  p.required_eas = need.eas;
  p.required_mach = need.mach;
  std::vector<std::string> notes;
  if (p.flutter_eas) p.margin = *p.flutter_eas / need.eas - 1.0;
  if (p.flutter_mach && *p.flutter_mach > ro.mach_limit + 1e-12) {
    p.aero_valid = false;
    notes.push_back(format_printf("V_f/a = %.3f > %g: Q(k) at M %g; linear subsonic DLM not valid (%s)",
                                  *p.flutter_mach, ro.mach_limit, p.dlm_mach,
                                  *p.flutter_mach >= 1.0 ? "supersonic" : "transonic"));
  }
  if (!p.mach_converged)
    notes.push_back(
        format_printf("matched Mach not converged in %d iterations (last M %g)", p.mach_iterations, p.dlm_mach));
  if (p.status == Status::kNotConverged)
    notes.push_back("PK: " + (p.pk_notes.empty() ? p.message : p.pk_notes.front()) +
                    (p.pk_notes.size() > 1 ? format_printf(" (+%zu more)", p.pk_notes.size() - 1) : std::string()));
  if (need.mach > ro.mach_limit)
    notes.push_back(format_printf("the requirement is at M %.3f (> %g, transonic)", need.mach, ro.mach_limit));
  if (p.status == Status::kNoSolution && p.flutter_eas == std::nullopt)
    notes.push_back(
        format_printf("no flutter up to EAS %g m/s: margin >= %.1f %%", eas_max, 100.0 * (eas_max / need.eas - 1.0)));
  for (std::size_t i = 0; i < notes.size(); ++i) p.note += (i ? "; " : "") + notes[i];
}

}  // namespace

FlutterEnvelopeResult run_flutter_envelope(const SbwConfiguration& config, const FlutterEnvelopeOptions& options,
                                           const std::function<void(const std::string&)>& progress) {
  config.validate();
  options.validate();
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  const auto t_all = Clock::now();
  FlutterEnvelopeResult out;
  out.rules = options.rules;
  out.speeds = options.speeds ? *options.speeds : design_speeds(config, options.rules);
  const FlightEnvelope env(out.speeds, out.rules);
  out.corners = env.corners();
  const std::vector<double> altitudes = options.altitudes.empty() ? default_altitudes() : options.altitudes;
  for (double h : altitudes) out.required.push_back(env.at(h));
  out.fuel_masses =
      options.fuel_masses.empty() ? std::vector<double>{0.0, full_fuel_mass(config)} : options.fuel_masses;

  const bool want_cantilever =
      std::find(options.cases.begin(), options.cases.end(), EnvelopeCase::kCantilever) != options.cases.end();
  ReferenceOptions ro = options.reference;
  ro.run_flutter = false;
  ro.run_buckling = false;
  ro.k_method = false;
  ro.cantilever = want_cantilever;
  auto cache = ro.aic_cache ? ro.aic_cache : std::make_shared<aero::AicCache>();
  const long hits0 = cache->hits(), misses0 = cache->misses();
  Solver solver{options, ro.reduced_frequencies.empty() ? default_reduced_frequencies() : ro.reduced_frequencies, 0.0,
                *cache, config.cruise_mach};

  // The strutless model does not depend on the fuel's effect on trim, only on its mass.
  for (double fuel : out.fuel_masses) {
    auto t0 = Clock::now();
    SbwConfiguration cf = config;
    cf.fuel_mass = fuel;
    const std::string fuel_label = fuel > 0.0 ? format_printf("fuel %.0f kg", fuel) : std::string("zero fuel");
    say(format_printf("%s: model, trim at the cruise condition, modes", fuel_label.c_str()));
    const ReferenceResult ref = run_reference_analysis(cf, ro);
    out.reference_chord = ref.reference_chord;
    solver.b = 0.5 * ref.reference_chord;
    if (ref.trim.status != Status::kSuccess)
      out.notes.push_back(fuel_label + ": trim " + std::string(to_string(ref.trim.status)) +
                          ": the 'with P Kg' modes are those without the preload");
    SbwModel cantilever_model;
    if (want_cantilever) {
      GeneratorOptions g = ro.generator;
      g.include_strut = false;
      cantilever_model = build_sbw_model(cf, g);
    }
    out.seconds.emplace_back(fuel_label + ": model, trim, modes", seconds_since(t0));

    t0 = Clock::now();
    std::vector<CaseModel> models;
    std::vector<std::size_t> curve_of;
    for (EnvelopeCase k : options.cases) {
      const SbwModel& m = k == EnvelopeCase::kCantilever ? cantilever_model : ref.model;
      const FlutterCase& fc = k == EnvelopeCase::kWithPreload      ? ref.with_preload
                              : k == EnvelopeCase::kWithoutPreload ? ref.without_preload
                                                                   : ref.cantilever;
      aeroelastic::ModalModelResult mr = aeroelastic::modal_model_for_mesh(fc.modes, m.mesh, m.model, {}, m.splines);
      const aeroelastic::SplineTransfer& transfer = mr.transfer;
      EnvelopeCurve curve;
      curve.kind = k;
      curve.fuel_mass = fuel;
      curve.label = to_string(k) + ", " + fuel_label;
      curve.requirement = k == EnvelopeCase::kCantilever ? "25.629(b)(2) failure (strut lost)" : "25.629(b)(1) nominal";
      if (mr.status != Status::kSuccess || fc.modes.status != Status::kSuccess) {
        out.notes.push_back(curve.label + ": " +
                            (transfer.status != Status::kSuccess ? "spline transfer " + transfer.message
                                                                 : "modes " + fc.modes.message) +
                            "; no flutter boundary");
        for (const auto& req : out.required) {
          EnvelopePoint p;
          p.altitude = req.altitude;
          p.density = req.density;
          p.speed_of_sound = req.speed_of_sound;
          p.status = transfer.status != Status::kSuccess ? transfer.status : fc.modes.status;
          p.message = "not solved: " + (transfer.status != Status::kSuccess ? transfer.message : fc.modes.message);
          curve.points.push_back(p);
        }
        out.curves.push_back(std::move(curve));
        continue;
      }
      models.push_back({k, &m, std::move(mr.model), {}, std::nullopt});
      curve_of.push_back(out.curves.size());
      out.curves.push_back(std::move(curve));
    }
    for (const auto& req : out.required) {
      std::string line = format_printf("%s: %6.0f ft (%5.0f m), 1.15 V_D %.1f m/s EAS:", fuel_label.c_str(),
                                       req.altitude / kFoot, req.altitude, req.nominal.eas);
      for (std::size_t i = 0; i < models.size(); ++i) {
        EnvelopePoint p = solver.matched(models[i], req);
        const BoundarySpeed& need = models[i].kind == EnvelopeCase::kCantilever ? req.failure : req.nominal;
        finish_point(p, need, ro, options.eas_max);
        line += p.flutter_eas ? format_printf("  %s %.1f (M %.3f%s)", to_string(models[i].kind).c_str(), *p.flutter_eas,
                                              *p.flutter_mach, p.aero_valid ? "" : "*")
                              : format_printf("  %s none", to_string(models[i].kind).c_str());
        out.curves[curve_of[i]].points.push_back(std::move(p));
      }
      say(line);
    }
    out.seconds.emplace_back(fuel_label + ": flutter", seconds_since(t0));
  }
  for (auto& c : out.curves)
    for (const auto& p : c.points)
      if (p.margin && (!c.min_margin || *p.margin < *c.min_margin)) {
        c.min_margin = p.margin;
        c.min_margin_altitude = p.altitude;
        c.min_margin_aero_valid = p.aero_valid;
      }
  out.aic_hits = cache->hits() - hits0;
  out.aic_misses = cache->misses() - misses0;
  out.gaf_hits = solver.gaf_hits;
  out.gaf_misses = solver.gaf_misses;
  out.seconds.emplace_back("total", seconds_since(t_all));
  return out;
}

std::string FlutterEnvelopeResult::report() const {
  std::ostringstream os;
  os << "flight envelope (14 CFR 25.335, 25.629) and flutter boundary\n";
  os << format_printf("  V_C %.2f m/s EAS (%.1f kt), M_C %.3f; V_D %.2f m/s EAS (%.1f kt), M_D %.4f\n",
                      speeds.cruise_eas, speeds.cruise_eas / kKnot, speeds.cruise_mach, speeds.dive_eas,
                      speeds.dive_eas / kKnot, speeds.dive_mach);
  auto alt = [](const std::optional<double>& h) {
    return h ? format_printf("%.0f m (%.0f ft)", *h, *h / kFoot) : std::string("outside the ISA domain");
  };
  os << "  corners: V_C/M_C " << alt(corners.cruise) << ", V_D/M_D " << alt(corners.dive) << ", "
     << format_printf("%g V_D / M %.4g%s ", rules.enlargement, corners.nominal_mach,
                      corners.nominal_capped ? " (the Mach 1.0 limit)" : "")
     << alt(corners.nominal) << "\n";
  os << "  margins: V_f / V_req - 1 at the same altitude; V_req = the 25.629(b)(1) enlarged envelope (strut cases), "
        "(b)(2) at V_D/M_D (cantilever = strut lost); * = linear subsonic DLM not valid at the flutter point\n";
  for (double fuel : fuel_masses) {
    os << "\n  " << (fuel > 0.0 ? format_printf("fuel %.0f kg per half wing", fuel) : std::string("zero fuel")) << "\n";
    std::vector<const EnvelopeCurve*> cs;
    for (const auto& c : curves)
      if (c.fuel_mass == fuel) cs.push_back(&c);
    os << format_printf("  %7s %9s %9s %6s", "alt ft", "1.15VD kt", "(b)(2) kt", "M req");
    for (const auto* c : cs) os << format_printf(" | %-27s", to_string(c->kind).c_str());
    os << "\n" << format_printf("  %7s %9s %9s %6s", "", "EAS", "EAS", "");
    for (std::size_t i = 0; i < cs.size(); ++i) os << format_printf(" | %8s %7s %6s  ", "EAS kt", "margin", "M");
    os << "\n";
    for (std::size_t j = 0; j < required.size(); ++j) {
      const auto& r = required[j];
      os << format_printf("  %7.0f %9.1f %9.1f %6.3f", r.altitude / kFoot, r.nominal.eas / kKnot, r.failure.eas / kKnot,
                          r.nominal.mach);
      for (const auto* c : cs) {
        if (j >= c->points.size()) continue;
        const auto& p = c->points[j];
        if (p.flutter_eas)
          os << format_printf(" | %8.1f %6.1f%% %6.3f%c ", *p.flutter_eas / kKnot, 100.0 * *p.margin, *p.flutter_mach,
                              p.aero_valid ? ' ' : '*');
        else
          os << format_printf(" | %27s", std::string(to_string(p.status)).c_str());
      }
      os << "\n";
    }
  }
  os << "\n  minimum margins:\n";
  for (const auto& c : curves) {
    if (c.min_margin)
      os << format_printf("    %-34s %7.1f %% at %.0f ft (%s)%s\n", c.label.c_str(), 100.0 * *c.min_margin,
                          *c.min_margin_altitude / kFoot, c.requirement.c_str(),
                          c.min_margin_aero_valid ? "" : " [transonic point: not valid]");
    else
      os << format_printf("    %-34s no flutter found (%s)\n", c.label.c_str(), c.requirement.c_str());
  }
  os << format_printf("  reuse: AIC sets %ld computed, %ld reused; GAF tables %ld computed, %ld reused\n", aic_misses,
                      aic_hits, gaf_misses, gaf_hits);
  for (const auto& n : notes) os << "  note: " << n << "\n";
  os << "  times:";
  for (const auto& [k, v] : seconds) os << format_printf(" %s %.2f s;", k.c_str(), v);
  os << "\n";
  return os.str();
}

}  // namespace brace::sbw
