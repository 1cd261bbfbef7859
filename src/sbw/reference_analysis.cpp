// The strut-braced wing's reference analysis (see reference_analysis.hpp).
#include "brace/sbw/reference_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/vortex_lattice.hpp"
#include "brace/aeroelastic/atmosphere.hpp"
#include "brace/aeroelastic/flutter_chain.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/aeroelastic/spline.hpp"
#include "brace/core/error.hpp"
#include "brace/core/text.hpp"
#include "brace/core/timing.hpp"
#include "brace/structure/assembly.hpp"

namespace brace::sbw {

std::vector<double> default_reduced_frequencies() {
  return {0.0, 0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.13, 0.16, 0.2, 0.25, 0.3, 0.4, 0.6, 0.9, 1.2};
}

namespace {

using Clock = SteadyClock;

std::vector<double> default_velocities() {
  std::vector<double> v;
  for (double x = 40.0; x <= 500.0 + 1e-9; x += 4.0) v.push_back(x);
  return v;
}

std::vector<double> default_ks() { return default_reduced_frequencies(); }

}  // namespace

void ReferenceOptions::validate() const {
  generator.validate();
  crossing_classes.validate();
  mode_convergence.validate();
  if (!(load_factor > 0.0) || !std::isfinite(load_factor))
    throw ArgumentError("ReferenceOptions.load_factor must be > 0, got " + std::to_string(load_factor));
  for (std::size_t i = 0; i < velocities.size(); ++i)
    if (!(velocities[i] > 0.0) || (i > 0 && !(velocities[i] > velocities[i - 1])))
      throw ArgumentError("ReferenceOptions.velocities must be > 0 and increase strictly (entry " + std::to_string(i) +
                          ")");
  if (mach && !(*mach >= 0.0 && *mach < 1.0))
    throw ArgumentError("ReferenceOptions.mach must be in [0, 1), got " + std::to_string(*mach));
  if (mach_iterations < 1) throw ArgumentError("ReferenceOptions.mach_iterations must be >= 1");
  if (!(mach_quantum >= 0.0 && mach_quantum <= 0.05))
    throw ArgumentError("ReferenceOptions.mach_quantum must be in [0, 0.05], got " + std::to_string(mach_quantum));
  if (!(mach_limit > 0.0 && mach_limit < 1.0))
    throw ArgumentError("ReferenceOptions.mach_limit must be in (0, 1), got " + std::to_string(mach_limit));
  if (run_buckling && !run_trim)
    throw ArgumentError(
        "ReferenceOptions.run_buckling needs run_trim (the buckling factor multiplies the trimmed forces)");
}

BucklingFactor buckling_factor(const structure::AssembledModel& model, const Eigen::VectorXd& axial) {
  BucklingFactor r;
  const Eigen::MatrixXd k = Eigen::MatrixXd(model.reduce(model.stiffness()));
  const Eigen::MatrixXd kg = Eigen::MatrixXd(model.reduce(model.geometric_stiffness(axial)));
  // (K + lambda Kg) phi = 0  <=>  K^-1 Kg phi = mu phi with lambda = -1 / mu.
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  if (llt.info() != Eigen::Success) {
    r.status = Status::kNotPositiveDefinite;
    return r;
  }
  const Eigen::MatrixXd l = llt.matrixL();
  // symmetric form: L^-1 Kg L^-T
  const Eigen::MatrixXd a =
      l.triangularView<Eigen::Lower>().solve(l.triangularView<Eigen::Lower>().solve(kg).transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (a + a.transpose()), Eigen::EigenvaluesOnly);
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const double mu = es.eigenvalues()[i];
    if (mu < -1e-14 * es.eigenvalues().cwiseAbs().maxCoeff()) best = std::min(best, -1.0 / mu);
  }
  if (!std::isfinite(best)) {
    r.status = Status::kNoSolution;
    return r;
  }
  r.factor = best;
  return r;
}

structure::ModesResult preloaded_modes(const structure::AssembledModel& model, const Eigen::VectorXd& axial,
                                       int n_modes) {
  structure::ModesOptions mo;
  mo.n_modes = std::min(n_modes, model.n_free());
  if (axial.size() == 0) return structure::solve_modes(model, mo);
  const structure::SparseMatrix k = model.reduce(model.stiffness() + model.geometric_stiffness(axial));
  const structure::SparseMatrix m = model.reduce(model.mass());
  structure::ModesResult r = structure::solve_modes(k, m, mo);
  if (r.shapes.rows() == model.n_free()) r.shapes = model.reduction() * r.shapes;
  return r;
}

namespace {

aeroelastic::GafOptions gaf_options(const ReferenceOptions& o, double b) {
  aeroelastic::GafOptions go;
  go.aero.method = aero::UnsteadyMethod::kDlm;
  go.aero.reference_semichord = b;
  go.reduced_frequencies = o.reduced_frequencies.empty() ? default_ks() : o.reduced_frequencies;
  return go;
}

aeroelastic::FlutterOptions pk_options(const ReferenceOptions& o, double rho) {
  aeroelastic::FlutterOptions fo;
  fo.method = aeroelastic::FlutterMethod::kPK;
  fo.velocities = o.velocities.empty() ? default_velocities() : o.velocities;
  fo.densities = {rho};
  return fo;
}

// Flutter of one structural model: GAF at `mach`, PK (and K) at the analysis density.
void solve_case(FlutterCase& c, const SbwModel& m, const aeroelastic::ModalModel& mm, double mach, double rho, double b,
                const ReferenceOptions& o, aero::AicCache& cache) {
  c.mach = mach;
  const aeroelastic::GafTable gaf = aeroelastic::gaf_table(mm.shapes, m.mesh, mach, gaf_options(o, b), &cache);
  c.pk = aeroelastic::solve_flutter(mm.structure, gaf, pk_options(o, rho));
  if (o.k_method) {
    aeroelastic::FlutterOptions ko;
    ko.method = aeroelastic::FlutterMethod::kK;
    ko.densities = {rho};
    for (double k = 1.0; k >= 0.02 - 1e-12; k -= 0.0025) ko.reduced_frequencies.push_back(k);
    c.k = aeroelastic::solve_flutter(mm.structure, gaf, ko);
  }
  aeroelastic::CriticalCrossings x =
      aeroelastic::critical_crossings(c.pk, -std::numeric_limits<double>::infinity(), o.crossing_classes);
  c.metrics = std::move(x.metrics);
  c.flutter_speed.reset();
  c.flutter_frequency.reset();
  c.divergence_speed.reset();
  c.flutter_branch = x.flutter_mode;
  if (x.flutter) {
    c.flutter_speed = x.flutter->velocity;
    c.flutter_frequency = x.flutter->frequency_hz;
  }
  if (x.divergence) c.divergence_speed = x.divergence->velocity;
}

// The components of the mode names: wing, strut, offset beam (those the model has).
std::vector<structure::ComponentGroup> component_groups(const SbwModel& m) {
  std::vector<structure::ComponentGroup> g{{"wing", m.wing_elements}};
  if (!m.strut_elements.empty()) g.push_back({"strut", m.strut_elements});
  if (!m.offset_elements.empty()) g.push_back({"offset beam", m.offset_elements});
  return g;
}

// Flutter with the Mach matched to the flutter speed at the analysis altitude (or given), from
// `guess` (the previous case's Mach saves a step): aeroelastic::match_mach.
void solve_matched(FlutterCase& c, const SbwModel& m, const structure::ModesResult& modes,
                   const structure::ModesResult& more_modes, double rho, double a, double b, double guess,
                   double damping_g, const ReferenceOptions& o, aero::AicCache& cache, ReferenceResult& out) {
  c.modes = modes;
  // Not solved: the reason goes with the case's status (a reader of c.pk alone sees it), and
  // into the notes of the report.
  auto not_solved = [&](Status status, const std::string& why) {
    c.pk = {};
    c.pk.status = status;
    c.pk.message = "flutter not solved: " + why;
    c.k = {};
    c.k.status = status;
    c.k.message = c.pk.message;
    out.notes.push_back(c.label + ": " + c.pk.message);
  };
  if (modes.shapes.cols() == 0) {
    not_solved(modes.status == Status::kSuccess ? Status::kNoSolution : modes.status,
               "no modes (" + std::string(to_string(modes.status)) + (modes.message.empty() ? "" : ": ") +
                   modes.message + ")");
    return;
  }
  aeroelastic::ModalModelResult mr = aeroelastic::modal_model_for_mesh(modes, m.mesh, m.model, {}, m.splines);
  if (mr.status != Status::kSuccess) {
    not_solved(mr.status, "the spline transfer: " + mr.message);
    return;
  }
  aeroelastic::ModalModel& mm = mr.model;
  if (damping_g > 0.0)  // SbwConfiguration::structural_damping: the same g on every mode
    mm.structure.structural_damping = aeroelastic::DampingTable{{0.0, 1.0e4}, {damping_g, damping_g}};
  aeroelastic::MatchedMachOptions mo;
  mo.mach = o.mach;
  mo.guess = guess;
  mo.speed_of_sound = a;
  mo.mach_limit = o.mach_limit;
  mo.max_iterations = o.mach_iterations;
  mo.quantum = o.mach_quantum;
  const aeroelastic::MatchedMachResult r = aeroelastic::match_mach(
      [&](double mach) {
        solve_case(c, m, mm, mach, rho, b, o, cache);
        return c.flutter_speed;
      },
      mo);
  c.mach_iterations = r.evaluations;
  c.mach_history = r.history;
  c.mach_limited = r.limited;
  for (const auto& n : r.notes) out.notes.push_back(c.label + ": " + n);

  // Decision 4: V_f with more modes, at the Mach of the headline, on one table of all modes.
  const auto& counts = o.mode_convergence.mode_counts;
  if (counts.empty() || more_modes.shapes.cols() <= modes.shapes.cols() || c.pk.branches.empty()) return;
  aeroelastic::ModalModelResult big = aeroelastic::modal_model_for_mesh(more_modes, m.mesh, m.model, {}, m.splines);
  if (big.status != Status::kSuccess) {
    out.notes.push_back(c.label + ": mode convergence not checked: the spline transfer: " + big.message);
    return;
  }
  big.model.structure.structural_damping = mm.structure.structural_damping;
  const aeroelastic::GafTable gaf =
      aeroelastic::gaf_table(big.model.shapes, m.mesh, c.mach, gaf_options(o, b), &cache);
  aeroelastic::ModeCountFlutter headline;
  headline.n_modes = static_cast<int>(modes.shapes.cols());
  headline.flutter_speed = c.flutter_speed;
  headline.flutter_frequency = c.flutter_frequency;
  headline.flutter_mode = c.flutter_branch;
  headline.status = c.pk.status;
  c.mode_convergence = aeroelastic::mode_convergence(big.model.structure, gaf, pk_options(o, rho), headline,
                                                     o.mode_convergence, o.crossing_classes);
}

}  // namespace

ReferenceResult run_reference_analysis(const SbwConfiguration& config, const ReferenceOptions& options,
                                       const std::function<void(const std::string&)>& progress) {
  config.validate();
  options.validate();
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  ReferenceResult r;
  auto t0 = Clock::now();
  r.model = build_sbw_model(config, options.generator);
  r.seconds.emplace_back("model", seconds_since(t0));
  say("model: " + std::to_string(r.model.model.nodes.size()) + " nodes, " + std::to_string(r.model.model.beams.size()) +
      " beams, " + std::to_string(r.model.mesh.n_panel()) + " boxes");

  // 2. trim at the cruise condition
  t0 = Clock::now();
  const auto cruise = aeroelastic::standard_atmosphere(aeroelastic::GeometricAltitude{config.cruise_altitude});
  r.trim_density = cruise.density;
  r.trim_velocity = config.cruise_mach * cruise.speed_of_sound;
  const structure::AssembledModel am(r.model.model);
  if (options.run_trim) {
    aero::VlmOptions vo;
    vo.mach = config.cruise_mach;
    vo.theory = aero::VlmOptions::Theory::kLinear;
    const aero::VortexLattice vlm(r.model.mesh, vo);
    const auto transfer = aeroelastic::build_spline_transfer(r.model.mesh, r.model.model, {}, r.model.splines);
    aeroelastic::TrimOptions to;
    to.load_factor = options.load_factor;
    to.weight = config.gross_weight;
    to.density = r.trim_density;
    to.velocity = r.trim_velocity;
    to.half_model = true;
    to.strut_elements = r.model.strut_elements;
    to.slack_load_factor = config.slack_load_factor;
    to.strut_force_target = config.strut_force_target;
    to.geometric_stiffness = config.compressive_force;
    r.trim = aeroelastic::solve_trim(am, vlm, transfer, to);
    if (options.strut_force_variant && !r.model.strut_elements.empty()) {
      to.strut_force_target = options.strut_force_variant;
      r.variant_force = *options.strut_force_variant;
      r.variant_trim = aeroelastic::solve_trim(am, vlm, transfer, to);
    }
  }
  r.seconds.emplace_back("trim", seconds_since(t0));
  say("trim: " + r.trim.report());

  // 3. buckling margin of the trimmed internal forces
  t0 = Clock::now();
  if (!options.run_buckling) {
    r.buckling_status = Status::kNoSolution;
  } else if (r.trim.status == Status::kSuccess) {
    const BucklingFactor bf = buckling_factor(am, r.trim.axial_force);
    r.buckling_status = bf.status;
    r.buckling_factor = bf.factor;
  } else {
    r.buckling_status = r.trim.status;
  }
  r.seconds.emplace_back("buckling", seconds_since(t0));

  // 4-5. modes and flutter at the analysis condition
  const auto analysis = aeroelastic::standard_atmosphere(aeroelastic::GeometricAltitude{config.analysis_altitude});
  r.analysis_density = analysis.density;
  r.speed_of_sound = analysis.speed_of_sound;
  r.reference_chord = geometry::planform_reference(r.model.mesh).chord;
  const double b = 0.5 * r.reference_chord;
  t0 = Clock::now();
  const Eigen::VectorXd none;
  const structure::ModesResult m_plain = preloaded_modes(am, none, config.n_modes);
  const structure::ModesResult m_pre = config.compressive_force && options.run_trim && r.trim.status == Status::kSuccess
                                           ? preloaded_modes(am, r.trim.axial_force, config.n_modes)
                                           : m_plain;
  // The larger bases of the mode-count check (ReferenceOptions::mode_convergence).
  const auto& counts = options.mode_convergence.mode_counts;
  const int more_count = counts.empty() ? 0 : counts.back();
  const bool more = options.run_flutter && more_count > config.n_modes;
  const structure::ModesResult m_plain_more = more ? preloaded_modes(am, none, more_count) : structure::ModesResult{};
  const structure::ModesResult m_pre_more = !more ? structure::ModesResult{}
                                            : config.compressive_force && options.run_trim &&
                                                      r.trim.status == Status::kSuccess
                                                ? preloaded_modes(am, r.trim.axial_force, more_count)
                                                : m_plain_more;
  r.seconds.emplace_back("modes", seconds_since(t0));
  say("modes: f1 = " + std::to_string(m_plain.frequency_hz[0]) + " Hz (with the 1 g preload " +
      std::to_string(m_pre.frequency_hz[0]) + " Hz)");
  aero::AicCache local;
  aero::AicCache& cache = options.aic_cache ? *options.aic_cache : local;
  const long hits0 = cache.hits(), misses0 = cache.misses();
  if (config.compressive_force && options.run_trim && r.trim.status != Status::kSuccess)
    r.notes.push_back("with P Kg: no preload (the trim is " + std::string(to_string(r.trim.status)) +
                      (r.trim.message.empty() ? "" : ": " + r.trim.message) + "), its modes are those without it");
  r.with_preload.label = "with P Kg";
  r.without_preload.label = "without P Kg";
  r.cantilever.label = "cantilever (no strut)";
  if (options.run_flutter) {
    t0 = Clock::now();
    const double guess = config.cruise_mach;
    solve_matched(r.with_preload, r.model, m_pre, m_pre_more, r.analysis_density, r.speed_of_sound, b, guess,
                  config.structural_damping, options, cache, r);
    solve_matched(r.without_preload, r.model, m_plain, m_plain_more, r.analysis_density, r.speed_of_sound, b,
                  r.with_preload.flutter_speed ? r.with_preload.mach : guess, config.structural_damping, options, cache,
                  r);
    r.seconds.emplace_back("flutter", seconds_since(t0));
  } else {
    r.with_preload.modes = m_pre;
    r.without_preload.modes = m_plain;
  }
  if (options.cantilever) {
    t0 = Clock::now();
    GeneratorOptions g = options.generator;
    g.include_strut = false;
    const SbwModel cant = build_sbw_model(config, g);
    const structure::AssembledModel ac(cant.model);
    const structure::ModesResult m_cant = preloaded_modes(ac, none, config.n_modes);
    if (options.run_flutter)
      solve_matched(r.cantilever, cant, m_cant,
                    options.run_flutter && more_count > config.n_modes ? preloaded_modes(ac, none, more_count)
                                                                       : structure::ModesResult{},
                    r.analysis_density, r.speed_of_sound, b,
                    r.without_preload.flutter_speed ? r.without_preload.mach : config.cruise_mach,
                    config.structural_damping, options, cache, r);
    else
      r.cantilever.modes = m_cant;
    r.cantilever.mode_energy = structure::mode_energies(ac, r.cantilever.modes, component_groups(cant));
    r.seconds.emplace_back("cantilever", seconds_since(t0));
  }
  r.with_preload.mode_energy = structure::mode_energies(am, r.with_preload.modes, component_groups(r.model));
  r.without_preload.mode_energy = structure::mode_energies(am, r.without_preload.modes, component_groups(r.model));
  r.aic_hits = cache.hits() - hits0;
  r.aic_misses = cache.misses() - misses0;
  // Dive speed: our assumption V_D = 1.25 V_C in EAS (the usual preliminary-design margin; FAR
  // 25.335(b) sets V_D by an upset manoeuvre, docs/sbw-reference.md), as TAS at the analysis
  // altitude; FAR 25.629 asks for no flutter up to 1.15 V_D.
  const double vc_eas = aeroelastic::equivalent_airspeed(r.trim_velocity, r.trim_density);
  r.dive_speed = aeroelastic::true_airspeed_from_equivalent(1.25 * vc_eas, r.analysis_density);
  return r;
}

std::string ReferenceResult::report() const {
  std::ostringstream os;
  os.precision(6);
  os << "strut-braced wing reference analysis\n";
  os << "  model: " << model.model.nodes.size() << " nodes, " << model.model.beams.size() << " beams, "
     << model.mesh.n_panel() << " boxes; half-model mass " << model.total_mass() << " kg\n";
  os << "  trim at n = " << (trim.lift > 0.0 ? trim.lift / model.half_weight : 0.0) << " (V = " << trim_velocity
     << " m/s, rho = " << trim_density << " kg/m^3): " << trim.report() << "\n";
  constexpr double kLbf = 4.4482216152605;
  os << "  strut force " << trim.strut_force << " N (" << trim.strut_force / kLbf << " lbf"
     << (trim.strut_force > 0.0 && trim.strut_gap != 0.0 ? ", engagement gap " + format_g(trim.strut_gap, 6) + " m"
                                                         : std::string())
     << ", slack load factor " << trim.implied_slack_load_factor
     << "; the seed's P_s, Table 2.1: 215387 lbf, is the MDO's design value)\n";
  if (variant_trim)
    os << "  with the strut force P = " << variant_force << " N (" << variant_force / kLbf
       << " lbf) at 1 g: engagement gap " << variant_trim->strut_gap << " m, implied slack load factor "
       << variant_trim->implied_slack_load_factor
       << (variant_trim->implied_slack_load_factor < 0.0 ? " (a pre-tension)" : "") << ", alpha "
       << variant_trim->alpha * 180.0 / 3.14159265358979323846 << " deg [" << to_string(variant_trim->status) << "]\n";
  if (buckling_status == Status::kSuccess)
    os << "  buckling: the trimmed internal forces x " << buckling_factor << "\n";
  else
    os << "  buckling: " << to_string(buckling_status) << "\n";
  auto name_of = [](const FlutterCase& c, int mode) {
    return mode >= 0 && static_cast<std::size_t>(mode) < c.mode_energy.size()
               ? " (" + c.mode_energy[static_cast<std::size_t>(mode)].name + ")"
               : std::string();
  };
  auto line = [&](const FlutterCase& c) {
    if (c.modes.frequency_hz.size() == 0) return;
    os << "  " << c.label << ": f1..f3 = " << c.modes.frequency_hz[0] << ", "
       << (c.modes.frequency_hz.size() > 1 ? c.modes.frequency_hz[1] : 0.0) << ", "
       << (c.modes.frequency_hz.size() > 2 ? c.modes.frequency_hz[2] : 0.0) << " Hz; ";
    if (c.flutter_speed)
      os << "PK flutter (hard) " << *c.flutter_speed << " m/s (" << *c.flutter_speed / 0.3048 << " ft/s), "
         << *c.flutter_frequency << " Hz, branch of mode " << c.flutter_branch + 1 << name_of(c, c.flutter_branch)
         << ", M " << c.mach
         << (c.aero_valid() ? "" : " -- NOT VALID: V_f / a is above the Mach limit of the linear doublet lattice");
    else if (c.pk.branches.empty())
      os << (c.pk.message.empty() ? std::string("flutter not solved") : c.pk.message);
    else {
      double v_max = 0.0;
      for (const auto& b : c.pk.branches)
        if (!b.points.empty()) v_max = std::max(v_max, b.points.back().velocity);
      std::size_t n_humps = 0;
      for (const auto& h : c.metrics.crossings) n_humps += h.kind == aeroelastic::CrossingClass::kHump;
      os << "no hard PK flutter up to " << v_max << " m/s (Q(k) at M " << c.mach << "; " << n_humps
         << " hump(s) below)";
    }
    if (c.divergence_speed) os << "; divergence " << *c.divergence_speed << " m/s";
    if (c.mode_convergence && c.mode_convergence->flagged)
      os << " -- MODE COUNT NOT CONVERGED (the mode-count line below)";
    os << "\n";
    std::string humps, extrapolated;
    for (const auto& h : c.metrics.crossings) {
      std::string& list = h.kind == aeroelastic::CrossingClass::kHump ? humps : extrapolated;
      if (h.kind == aeroelastic::CrossingClass::kHump || h.extrapolated)
        list += (list.empty() ? "" : "; ") + ("mode " + std::to_string(h.mode + 1) + name_of(c, h.mode) + " at " +
                                              format_g(h.crossing.velocity, 6) + " m/s, " +
                                              format_g(h.crossing.frequency_hz, 4) + " Hz (" + h.description + ")");
    }
    if (!humps.empty()) os << "      humps (not flutter): " << humps << "\n";
    if (!extrapolated.empty()) os << "      crossings on extrapolated Q(k) (not headlined): " << extrapolated << "\n";
    if (!c.mode_energy.empty()) {
      os << "      modes:";
      for (std::size_t i = 0; i < c.mode_energy.size() && i < 8; ++i)
        os << (i ? ";" : "") << " " << i + 1 << " " << format_g(c.mode_energy[i].frequency_hz, 4) << " Hz "
           << c.mode_energy[i].name;
      os << "\n";
    }
    if (c.mode_convergence) os << "      mode count: " << c.mode_convergence->summary << "\n";
    if (c.metrics.criterion_velocity)
      os << "      damping g reaches -" << c.metrics.criterion_damping << " (MIL-A-8870C margin) at "
         << *c.metrics.criterion_velocity << " m/s, branch of mode "
         << c.pk.branches[static_cast<std::size_t>(c.metrics.criterion_branch)].mode + 1 << "\n";
  };
  line(with_preload);
  line(without_preload);
  line(cantilever);
  if (with_preload.flutter_speed && without_preload.flutter_speed)
    os << "  compressive force: flutter speed changes by "
       << 100.0 * (*with_preload.flutter_speed / *without_preload.flutter_speed - 1.0) << " %\n";
  if (with_preload.flutter_speed)
    os << "  margin to 1.15 V_D (V_D = " << dive_speed
       << " m/s TAS here): " << 100.0 * (*with_preload.flutter_speed / (1.15 * dive_speed) - 1.0) << " %\n";
  if (aic_hits + aic_misses > 0)
    os << "  doublet-lattice AIC sets: " << aic_misses << " computed, " << aic_hits << " reused\n";
  for (const auto& n : notes) os << "  note: " << n << "\n";
  os << "  times:";
  for (const auto& [k, v] : seconds) os << " " << k << " " << v << " s";
  os << "\n";
  return os.str();
}

}  // namespace brace::sbw
