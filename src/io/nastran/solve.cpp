// Running a deck's modes and flutter solutions (see solve.hpp).
#include "brace/io/nastran/solve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <ostream>
#include <set>
#include <sstream>

#include "brace/aeroelastic/flutter_chain.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/core/timing.hpp"
#include "brace/io/nastran/op4.hpp"
#include "brace/io/results/results.hpp"
#include "brace/structure/assembly.hpp"

namespace brace::io::nastran {

namespace {


InputErrors one_error(const Deck& deck, CardSource s, const std::string& path, const std::string& rule) {
  return InputErrors({InputError(deck.bulk.locate(s, path), rule)});
}

// The modes a METHOD asks for: count and frequency range.
struct ModeRequest {
  int n = 10;
  std::optional<double> f1, f2;
  bool count_given = false;
  std::string norm = "MASS";
  GridId point_grid;
  std::string point_component;
  CardSource source;
  std::string card;
};

ModeRequest mode_request(const Deck& deck, int method_set, int subcase) {
  ModeRequest r;
  const BulkData& b = deck.bulk;
  if (method_set == 0)
    throw InputErrors({InputError(SourceLocation{deck.files.empty() ? "" : deck.files[0], 0, 0,
                                                 "case control, subcase " + std::to_string(subcase)},
                                  "METHOD is required: it selects the EIGR or EIGRL card of the modes")});
  if (const auto it = b.eigrs.find(SetId{method_set}); it != b.eigrs.end()) {
    const Eigr& e = it->second;
    r.source = e.source;
    r.card = "EIGR " + std::to_string(method_set);
    r.f1 = e.f1;
    r.f2 = e.f2;
    if (e.nd) {
      r.n = *e.nd;
      r.count_given = true;
    } else if (e.ne) {
      r.n = *e.ne;
      r.count_given = true;
    }
    r.norm = e.norm.empty() ? "MASS" : e.norm;
    r.point_grid = e.g;
    r.point_component = e.c;
  } else if (const auto jt = b.eigrls.find(SetId{method_set}); jt != b.eigrls.end()) {
    const Eigrl& e = jt->second;
    r.source = e.source;
    r.card = "EIGRL " + std::to_string(method_set);
    r.f1 = e.v1;
    r.f2 = e.v2;
    if (e.nd) {
      r.n = *e.nd;
      r.count_given = true;
    }
    r.norm = e.norm.empty() ? "MASS" : e.norm;
  } else {
    throw InputErrors({InputError(SourceLocation{deck.files.empty() ? "" : deck.files[0], 0, 0,
                                                 "case control METHOD = " + std::to_string(method_set)},
                                  "no EIGR or EIGRL card has id " + std::to_string(method_set))});
  }
  if (r.norm != "MASS" && r.norm != "MAX" && r.norm != "POINT")
    throw one_error(deck, r.source, r.card + " NORM", "normalisation '" + r.norm + "' is not MASS, MAX or POINT");
  if (r.n <= 0) throw one_error(deck, r.source, r.card + " ND", "the number of modes must be > 0");
  return r;
}

// Generalized mass of each mass-normalised mode in the requested normalisation.
std::vector<DeckMode> mode_table(const structure::AssembledModel& am, const structure::ModesResult& modes,
                                 const ModeRequest& req, const Deck& deck) {
  std::vector<DeckMode> out;
  int point_row = -1;
  if (req.norm == "POINT") {
    const auto& nodes = am.model().nodes;
    for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
      if (nodes[i].id.value == req.point_grid.value) point_row = 6 * i;
    if (point_row < 0 || req.point_component.size() != 1 || req.point_component[0] < '1' ||
        req.point_component[0] > '6')
      throw one_error(deck, req.source, req.card + " G/C",
                      "NORM = POINT needs an existing grid G and one component C (1..6)");
    point_row += req.point_component[0] - '1';
  }
  for (int j = 0; j < modes.shapes.cols(); ++j) {
    DeckMode m;
    m.mode = j + 1;
    m.eigenvalue = modes.omega_squared[j];
    m.frequency_hz = modes.frequency_hz[j];
    m.rigid_body = j < static_cast<int>(modes.rigid_body.size()) && modes.rigid_body[j];
    double scale = 1.0;  // phi_deck = phi / scale
    if (req.norm == "MAX") scale = modes.shapes.col(j).cwiseAbs().maxCoeff();
    if (req.norm == "POINT") scale = std::abs(modes.shapes(point_row, j));
    m.generalized_mass = scale > 0.0 ? 1.0 / (scale * scale) : std::numeric_limits<double>::quiet_NaN();
    m.generalized_stiffness = m.eigenvalue * m.generalized_mass;
    out.push_back(m);
  }
  return out;
}

// MKAERO reduced frequencies of a Mach number (NASTRAN pairs every Mach of an MKAERO1 with
// every k of the same card).
std::vector<double> mkaero_ks(const BulkData& b, double mach, double& used_mach) {
  std::map<double, std::set<double>> table;
  for (const Mkaero1& m : b.mkaero1s)
    for (double ma : m.machs)
      for (double k : m.kfreqs) table[ma].insert(k);
  for (const Mkaero2& m : b.mkaero2s)
    for (const auto& [ma, k] : m.pairs) table[ma].insert(k);
  if (table.empty()) return {};
  auto best = table.begin();
  for (auto it = table.begin(); it != table.end(); ++it)
    if (std::abs(it->first - mach) < std::abs(best->first - mach)) best = it;
  used_mach = best->first;
  return {best->second.begin(), best->second.end()};
}

aeroelastic::DampingTable damping_table(const Deck& deck, int sdamp, std::vector<std::string>& notes) {
  aeroelastic::DampingTable t;
  if (sdamp == 0) return t;
  const auto it = deck.bulk.tabdmp1s.find(SetId{sdamp});
  if (it == deck.bulk.tabdmp1s.end())
    throw InputErrors({InputError(
        SourceLocation{deck.files.empty() ? "" : deck.files[0], 0, 0, "case control SDAMP = " + std::to_string(sdamp)},
        "no TABDMP1 has id " + std::to_string(sdamp))});
  const Tabdmp1& d = it->second;
  for (const auto& [f, v] : d.points) {
    double g = v;
    if (d.type == "CRIT")
      g = 2.0 * v;
    else if (d.type == "Q") {
      if (!(v > 0.0)) throw one_error(deck, d.source, "TABDMP1 " + std::to_string(sdamp), "Q values must be > 0");
      g = 1.0 / v;
    } else if (d.type != "G" && !d.type.empty()) {
      throw one_error(deck, d.source, "TABDMP1 " + std::to_string(sdamp) + " TYPE",
                      "type '" + d.type + "' is not G, CRIT or Q");
    }
    t.frequency_hz.push_back(f);
    t.g.push_back(g);
  }
  notes.push_back("modal damping from TABDMP1 " + std::to_string(sdamp) + " (type " + d.type +
                  "), interpolated linearly in frequency, constant beyond the table");
  t.validate();
  return t;
}

aeroelastic::FlutterMethod flutter_method(const std::string& m) {
  if (m == "K") return aeroelastic::FlutterMethod::kK;
  if (m == "KE") return aeroelastic::FlutterMethod::kKE;
  return aeroelastic::FlutterMethod::kPK;
}

// Modes read from a punch file, as a ModesResult over the model's full DOFs: mass-normalised
// with the model's M; eigenvalues as punched.
structure::ModesResult punch_modes_result(const PunchFile& punch, int subcase, const structure::AssembledModel& am) {
  if (subcase <= 0) {
    subcase = std::numeric_limits<int>::max();
    for (const auto& v : punch.vectors)
      if (v.kind == PunchResultKind::kEigenvector) subcase = std::min(subcase, v.subcase);
    if (subcase == std::numeric_limits<int>::max())
      throw InputErrors({InputError(SourceLocation{punch.file, 0, 0, "punch file"}, "it holds no eigenvector")});
  }
  std::vector<GridId> order;
  for (const auto& n : am.model().nodes) order.push_back(GridId{n.id.value});
  const Eigen::MatrixXd shapes = punch_shapes(punch, order, subcase);
  structure::ModesResult r;
  r.method = "punch file " + punch.file;
  std::vector<double> lambda;
  for (const auto& v : punch.vectors)
    if (v.kind == PunchResultKind::kEigenvector && v.subcase == subcase) lambda.push_back(v.eigenvalue);
  const int n = static_cast<int>(shapes.cols());
  r.omega_squared.resize(n);
  r.frequency_hz.resize(n);
  r.shapes = shapes;
  double scale = 0.0;
  for (int j = 0; j < n; ++j) scale = std::max(scale, std::abs(lambda[j]));
  for (int j = 0; j < n; ++j) {
    const double mass = shapes.col(j).dot(am.mass() * shapes.col(j));
    if (!(mass > 0.0))
      throw InputErrors({InputError(SourceLocation{punch.file, 0, 0, "mode " + std::to_string(j + 1)},
                                    "its generalized mass with the deck's mass matrix is not positive (" +
                                        std::to_string(mass) + "): the punch file does not belong to this deck")});
    r.shapes.col(j) /= std::sqrt(mass);
    r.omega_squared[j] = lambda[j];
    r.frequency_hz[j] = std::copysign(std::sqrt(std::abs(lambda[j])), lambda[j]) / (2.0 * std::numbers::pi);
    r.rigid_body.push_back(std::abs(lambda[j]) <= 1e-8 * std::max(scale, 1.0));
  }
  return r;
}

}  // namespace

DeckResult run_deck(const Deck& deck, const DeckRunOptions& options) {
  auto progress = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };
  DeckResult out;
  out.deck_path = deck.files.empty() ? std::string() : deck.files.front();
  out.solution = deck.executive.solution();
  out.sol = deck.executive.sol;
  out.aerodynamics = options.aerodynamics;
  out.p_method = options.p_method;
  out.pk_interpolation = options.pk_interpolation;
  out.notes = deck.notes;
  const std::string sol_text = deck.executive.app.empty() ? "SOL " + deck.executive.sol
                                                          : "APP " + deck.executive.app + " SOL " + deck.executive.sol;
  if (out.solution != Solution::kNormalModes && out.solution != Solution::kFlutter) {
    throw InputError(SourceLocation{out.deck_path, 0, 0, "executive control " + sol_text},
                     std::string("solution '") + to_string(out.solution) +
                         "' is not supported by brace nastran; supported: SOL 103 (normal modes), SOL 145 / "
                         "SEFLUTTR (flutter), NASTRAN-95 APP AERO SOL 10 (modal flutter)");
  }
  out.params = analysis_params(deck, out.notes);
  const std::vector<SubcaseRequest> requests = subcase_requests(deck);
  out.n_grid = static_cast<int>(deck.bulk.grids.size());

  std::map<int, std::unique_ptr<TranslatedStructure>> structures;
  std::unique_ptr<TranslatedAero> aero;
  for (const SubcaseRequest& req : requests) {
    DeckSubcaseResult sr;
    sr.request = req;
    Stopwatch watch;
    auto& ts = structures[req.spc_set];
    if (!ts) {
      std::vector<Note> structure_notes;
      ts = std::make_unique<TranslatedStructure>(translate_structure(deck, {req.spc_set}, structure_notes));
      if (structures.size() == 1)  // the same notes for every SPC set: keep the first
        for (auto& n : structure_notes)
          if (!n.text.starts_with("PARAM ")) out.notes.push_back(std::move(n));
    }
    out.n_element = static_cast<int>(ts->model.beams.size() + ts->model.rods.size() + ts->model.shells.size());
    const structure::AssembledModel am(ts->model);
    const ModeRequest mr = mode_request(deck, req.method_set, req.id);
    structure::ModesOptions mo;
    const int n_free = am.n_free();
    int wanted = mr.count_given ? mr.n : std::max(mr.n, 40);
    if (out.solution == Solution::kFlutter && req.flutter && out.params.lmodes && *out.params.lmodes > wanted) {
      // MSC Nastran computes (augments) modes up to LMODES when the METHOD asks for fewer.
      out.notes.push_back({mr.source, fmt::format("{} asks for {} modes and PARAM LMODES for {}: {} computed, as MSC "
                                                  "Nastran does",
                                                  mr.card, wanted, *out.params.lmodes, *out.params.lmodes)});
      wanted = *out.params.lmodes;
    }
    mo.n_modes = std::min(n_free, wanted);
    if (options.punch_modes != nullptr) {
      sr.modes = punch_modes_result(*options.punch_modes, options.punch_subcase, am);
      sr.modes_source = options.punch_modes->file;
    } else {
      sr.modes = structure::solve_modes(am, mo);
      if (sr.modes.status != Status::kSuccess)
        throw one_error(deck, mr.source, mr.card, "the eigenvalue solution failed: " + sr.modes.message);
    }
    // Range filter when the count is not given (EIGR F1..F2, EIGRL V1..V2).
    if (options.punch_modes == nullptr && !mr.count_given && (mr.f1 || mr.f2)) {
      std::vector<int> keep;
      for (int j = 0; j < sr.modes.frequency_hz.size(); ++j) {
        const double f = sr.modes.frequency_hz[j];
        if ((!mr.f1 || f >= *mr.f1 - 1e-9) && (!mr.f2 || f <= *mr.f2 + 1e-9)) keep.push_back(j);
      }
      structure::ModesResult k = sr.modes;
      k.omega_squared.resize(static_cast<int>(keep.size()));
      k.frequency_hz.resize(static_cast<int>(keep.size()));
      k.shapes.resize(sr.modes.shapes.rows(), static_cast<int>(keep.size()));
      k.rigid_body.clear();
      for (int i = 0; i < static_cast<int>(keep.size()); ++i) {
        k.omega_squared[i] = sr.modes.omega_squared[keep[i]];
        k.frequency_hz[i] = sr.modes.frequency_hz[keep[i]];
        k.shapes.col(i) = sr.modes.shapes.col(keep[i]);
        k.rigid_body.push_back(sr.modes.rigid_body[keep[i]]);
      }
      sr.modes = std::move(k);
    }
    sr.mode_table = mode_table(am, sr.modes, mr, deck);
    for (const auto& n : am.model().nodes) sr.grid_ids.push_back(n.id.value);
    sr.seconds_modes = watch.seconds();
    progress(fmt::format("subcase {}: {} modes of {} free DOFs in {:.3f} s", req.id, sr.mode_table.size(), n_free,
                         sr.seconds_modes));

    if (out.solution == Solution::kFlutter && req.flutter) {
      const FlutterRequest& fq = *req.flutter;
      watch.restart();
      if (!aero) aero = std::make_unique<TranslatedAero>(translate_aero(deck, *ts, out.notes));
      out.n_box = aero->mesh.n_panel();
      const auto transfer =
          aeroelastic::build_spline_transfer(aero->mesh, ts->model, aero->surface_splines, aero->beam_splines);
      if (transfer.status != Status::kSuccess)
        throw InputErrors({InputError(SourceLocation{out.deck_path, 0, 0, "splines"},
                                      "a spline system is singular: " + transfer.message)});
      const int n_avail = static_cast<int>(sr.modes.shapes.cols());
      int n_use = n_avail;
      if (out.params.lmodes) {
        n_use = std::min(*out.params.lmodes, n_avail);
        if (*out.params.lmodes > n_avail)
          out.notes.push_back({deck.bulk.param("LMODES")->source,
                               fmt::format("PARAM LMODES {} but only {} modes are available (free DOFs or range): {} "
                                           "used",
                                           *out.params.lmodes, n_avail, n_avail)});
      }
      if (n_use < 1) throw one_error(deck, mr.source, mr.card, "no mode in the requested range");
      std::vector<int> idx(n_use);
      for (int i = 0; i < n_use; ++i) idx[i] = i;
      aeroelastic::ModalModel mm = aeroelastic::modal_model_from_modes(sr.modes, transfer, idx);
      std::vector<std::string> case_notes;
      if (ts->suport_grids.empty()) {
        // Issue 19 item 1: rigid-body modes without SUPORT are not a flutter model (their roots
        // hover about p = 0: "no flutter, least damped g = +0.405" from a free-free deck).
        std::string rigid;
        int n_rigid = 0;
        for (int i = 0; i < n_use; ++i)
          if (sr.modes.rigid_body[i]) rigid += (n_rigid++ ? ", " : "") + std::to_string(i + 1);
        // As MSC Nastran, which solves such decks (the BAH plane, free in plunge and pitch, no
        // SUPORT): the modes are kept as they come out; the PK solver treats zero-stiffness
        // modes as rigid-body branches. Said, so that a user who meant to hold the model knows.
        if (n_rigid > 0)
          case_notes.push_back(fmt::format("{} of the {} modes are rigid-body modes (mode(s) {}) and the deck has no "
                                           "SUPORT: kept as computed, as NASTRAN does (a SUPORT card sets their "
                                           "stiffness to zero; SPCs would hold the structure)",
                                           n_rigid, n_use, rigid));
      }
      if (!ts->suport_grids.empty())
        for (int i = 0; i < n_use; ++i)
          if (sr.modes.rigid_body[i]) {
            mm.structure.stiffness.row(i).setZero();
            mm.structure.stiffness.col(i).setZero();
            case_notes.push_back(fmt::format("mode {} is a rigid-body mode ({:.3g} Hz): stiffness set to 0 (SUPORT)",
                                             i + 1, sr.modes.frequency_hz[i]));
          }
      mm.structure.structural_damping = damping_table(deck, req.sdamp_set, case_notes);
      if (out.params.kdamp != 1)
        case_notes.push_back("PARAM KDAMP " + std::to_string(out.params.kdamp) +
                             ": PK uses the viscous equivalent of g (KDAMP = 1) in brace");
      const double b = 0.5 * aero->reference_chord;
      // The interpolation in k: NASTRAN's PK linear spline for the PK methods (whatever IMETH
      // says: NASTRAN-95 mis/fa1.f, "PK METHOD HAS LINEAR SPLINE ONLY"), piecewise linear for
      // K and KE (brace's; NASTRAN's IMETH L there is another spline, LSPLIN through MINTRP).
      const bool pk_family = fq.method.starts_with("PK");
      if (pk_family && fq.imeth != "L")
        case_notes.push_back("IMETH " + fq.imeth +
                             " ignored: NASTRAN's PK methods interpolate Q(k) by the linear spline only");
      if (pk_family && options.pk_interpolation == aeroelastic::GafInterpolation::kLinear)
        case_notes.push_back(
            "Q(k) interpolated piecewise linearly in k (k-interpolation linear), not by NASTRAN's "
            "PK linear spline");
      // The aeroelastic chain: one Q(k) table per Mach (MKAERO's k), then every flutter solve.
      aeroelastic::FlutterChainOptions co;
      co.gaf.aero.method = options.aerodynamics;
      co.gaf.aero.reference_semichord = b;
      for (double mach : fq.machs) {
        if (std::any_of(co.tables.begin(), co.tables.end(), [&](const auto& t) { return t.mach == mach; })) continue;
        double used = mach;
        const std::vector<double> ks = mkaero_ks(deck.bulk, mach, used);
        if (ks.size() < 2)
          throw one_error(
              deck, fq.source, "FLUTTER " + std::to_string(fq.flutter_id.value),
              "the MKAERO1/MKAERO2 cards give fewer than 2 reduced frequencies for Mach " + fmt::format("{:g}", mach));
        if (std::abs(used - mach) > 1e-6)
          case_notes.push_back(
              fmt::format("Mach {:g} is not on MKAERO; its AIC is computed at Mach {:g} with the "
                          "reduced frequencies of MKAERO Mach {:g}",
                          mach, mach, used));
        aeroelastic::GafRequest t{mach, ks, aeroelastic::GafInterpolation::kLinear};
        if (pk_family) {
          t.interpolation = options.pk_interpolation;
          if (t.interpolation == aeroelastic::GafInterpolation::kBeamSpline && !(ks.front() > 0.0)) {
            t.interpolation = aeroelastic::GafInterpolation::kLinear;
            case_notes.push_back(
                fmt::format("MKAERO k = 0 at Mach {:g}: NASTRAN's PK spline of Im Q / k needs k > 0; "
                            "Q(k) interpolated piecewise linearly",
                            used));
          }
        }
        co.tables.push_back(std::move(t));
      }
      const double rhoref = aero->reference_density;
      std::vector<DeckFlutterCase> cases;
      auto solve = [&](double mach, std::vector<double> ratios, std::vector<double> values) {
        DeckFlutterCase c;
        c.subcase = req.id;
        c.flutter_id = fq.flutter_id.value;
        c.method = fq.method;
        c.mach = mach;
        c.density_ratios = ratios;
        c.vref = out.params.vref;
        c.reference_density = rhoref;
        c.notes = case_notes;
        aeroelastic::FlutterSolveRequest q;
        q.mach = mach;
        aeroelastic::FlutterOptions& fo = q.options;
        fo.method = flutter_method(fq.method);
        if (options.p_method && fo.method == aeroelastic::FlutterMethod::kPK) {
          fo.method = aeroelastic::FlutterMethod::kPRational;
          c.method = fq.method + " (solved by the p-method)";
        }
        fo.reference_density = rhoref;
        for (double r : ratios) fo.densities.push_back(r * rhoref);
        if (fo.method == aeroelastic::FlutterMethod::kPK || fo.method == aeroelastic::FlutterMethod::kPRational) {
          fo.velocities = std::move(values);
        } else {
          fo.reduced_frequencies = std::move(values);
        }
        if (!pk_family && fq.imeth != "L")
          c.notes.push_back("IMETH " + fq.imeth + ": brace interpolates Q(k) piecewise linearly in k");
        q.label = fmt::format("subcase {} FLUTTER {} {} Mach {:g}", req.id, fq.flutter_id.value, c.method, mach);
        co.solves.push_back(std::move(q));
        cases.push_back(std::move(c));
      };
      if (fq.method.starts_with("PKNL")) {
        // Matched points, grouped by Mach in the order written.
        std::vector<double> machs_seen;
        for (double m : fq.machs)
          if (std::find(machs_seen.begin(), machs_seen.end(), m) == machs_seen.end()) machs_seen.push_back(m);
        for (double mach : machs_seen) {
          std::vector<double> r, v;
          for (std::size_t i = 0; i < fq.machs.size(); ++i)
            if (fq.machs[i] == mach) {
              r.push_back(fq.density_ratios[i]);
              v.push_back(std::abs(fq.values[i]));
            }
          solve(mach, r, v);
        }
      } else if (fq.method.starts_with("PK")) {
        std::vector<double> v;
        bool negative = false;
        for (double x : fq.values) {
          negative = negative || x < 0.0;
          v.push_back(std::abs(x));
        }
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
        if (negative)
          case_notes.push_back("negative FLFACT velocities (mode-shape requests) taken as their magnitudes");
        for (double rho : fq.density_ratios)
          for (double mach : fq.machs) solve(mach, {rho}, v);
      } else {
        for (double rho : fq.density_ratios)
          for (double mach : fq.machs) solve(mach, {rho}, fq.values);
      }
      const aeroelastic::FlutterChainResult chain = aeroelastic::run_flutter_chain(
          mm, aero->mesh, co, nullptr, [&](const std::string& line) { progress(fmt::format("subcase {}: {}", req.id, line)); });
      for (const auto& t : co.tables) sr.gaf.push_back(chain.gaf.at(t.mach));
      for (std::size_t i = 0; i < cases.size(); ++i) {
        cases[i].result = chain.solves[i];
        sr.flutter.push_back(std::move(cases[i]));
      }
      for (double x : chain.solve_seconds) sr.seconds_flutter += x;
      sr.seconds_aero = watch.seconds() - sr.seconds_flutter;  // translation, splines, modal model and Q(k)

      progress(fmt::format("subcase {}: {} flutter solutions ({}) in {:.3f} s", req.id, sr.flutter.size(), fq.method,
                           sr.seconds_flutter));
    }
    out.subcases.push_back(std::move(sr));
  }
  // the same note from several subcases once
  std::vector<Note> unique;
  for (auto& n : out.notes) {
    bool seen = false;
    for (const auto& u : unique) seen = seen || (u.text == n.text && u.source.line == n.source.line);
    if (!seen) unique.push_back(std::move(n));
  }
  out.notes = std::move(unique);
  return out;
}

}  // namespace brace::io::nastran
