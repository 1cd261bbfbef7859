// Translation of NASTRAN bulk data into brace models (see translate.hpp for the semantics).
#include "brace/io/nastran/translate.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>

#include "brace/structure/material.hpp"
#include "brace/core/text.hpp"

namespace brace::io::nastran {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string num(double v) { return format_g(v, 8); }

// Collects located errors and notes.
class Log {
 public:
  Log(const Deck& deck, std::vector<Note>& notes) : deck_(deck), notes_(notes) {}
  void fail(CardSource s, const std::string& path, const std::string& rule) {
    errors_.emplace_back(deck_.bulk.locate(s, path), rule);
  }
  void note(CardSource s, const std::string& text) { notes_.push_back({s, text}); }
  void throw_if_any() {
    if (!errors_.empty()) throw InputErrors(std::move(errors_));
  }
  [[nodiscard]] bool ok() const { return errors_.empty(); }

 private:
  const Deck& deck_;
  std::vector<Note>& notes_;
  std::vector<InputError> errors_;
};

Eigen::Vector3d vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

std::string card(const char* name, int id) { return std::string(name) + " " + std::to_string(id); }

}  // namespace

// ---------------------------------------------------------------- coordinate systems

Eigen::Vector3d ResolvedCoord::to_basic(const Eigen::Vector3d& x) const {
  Eigen::Vector3d local = x;
  if (kind == CoordKind::kCylindrical) {
    const double t = x[1] * kDeg;
    local = {x[0] * std::cos(t), x[0] * std::sin(t), x[2]};
  } else if (kind == CoordKind::kSpherical) {
    const double t = x[1] * kDeg, p = x[2] * kDeg;
    local = {x[0] * std::sin(t) * std::cos(p), x[0] * std::sin(t) * std::sin(p), x[0] * std::cos(t)};
  }
  return origin + axes * local;
}

Eigen::Matrix3d ResolvedCoord::axes_at(const Eigen::Vector3d& basic) const {
  if (kind == CoordKind::kRectangular) return axes;
  const Eigen::Vector3d p = axes.transpose() * (basic - origin);
  Eigen::Matrix3d e;
  if (kind == CoordKind::kCylindrical) {
    const double t = std::atan2(p[1], p[0]);
    e.col(0) = Eigen::Vector3d(std::cos(t), std::sin(t), 0.0);
    e.col(1) = Eigen::Vector3d(-std::sin(t), std::cos(t), 0.0);
    e.col(2) = Eigen::Vector3d::UnitZ();
  } else {
    const double r = p.norm();
    const double t = r > 0.0 ? std::acos(std::clamp(p[2] / r, -1.0, 1.0)) : 0.0;
    const double f = std::atan2(p[1], p[0]);
    e.col(0) = Eigen::Vector3d(std::sin(t) * std::cos(f), std::sin(t) * std::sin(f), std::cos(t));
    e.col(1) = Eigen::Vector3d(std::cos(t) * std::cos(f), std::cos(t) * std::sin(f), -std::sin(t));
    e.col(2) = Eigen::Vector3d(-std::sin(f), std::cos(f), 0.0);
  }
  return axes * e;
}

std::map<CoordId, ResolvedCoord> resolve_coordinates(const BulkData& bulk) {
  std::map<CoordId, ResolvedCoord> out;
  out[CoordId{0}] = ResolvedCoord{};
  std::vector<InputError> errors;
  std::set<int> visiting;
  std::function<bool(CoordId)> resolve = [&](CoordId id) -> bool {
    if (out.count(id)) return true;
    const auto it = bulk.coords.find(id);
    if (it == bulk.coords.end()) return false;  // reported by dangling_references
    const Cord2& c = it->second;
    const std::string path = std::string(c.kind == CoordKind::kRectangular   ? "CORD2R "
                                         : c.kind == CoordKind::kCylindrical ? "CORD2C "
                                                                             : "CORD2S ") +
                             std::to_string(id.value);
    if (visiting.count(id.value)) {
      errors.emplace_back(bulk.locate(c.source, path), "its reference system chain (RID) is a cycle");
      return false;
    }
    visiting.insert(id.value);
    const bool ok = resolve(c.rid);
    visiting.erase(id.value);
    if (!ok) return false;
    const ResolvedCoord& r = out.at(c.rid);
    const Eigen::Vector3d a = r.to_basic(vec(c.a)), b = r.to_basic(vec(c.b)), cc = r.to_basic(vec(c.c));
    const double scale = std::max({1.0, a.norm(), b.norm(), cc.norm()});
    Eigen::Vector3d z = b - a;
    Eigen::Vector3d y = z.cross(cc - a);
    if (z.norm() <= 1e-12 * scale || y.norm() <= 1e-12 * scale * scale) {
      errors.emplace_back(bulk.locate(c.source, path),
                          "points A, B and C are coincident or collinear: they define no coordinate system");
      return false;
    }
    z.normalize();
    y.normalize();
    ResolvedCoord rc;
    rc.kind = c.kind;
    rc.origin = a;
    rc.axes.col(0) = y.cross(z);
    rc.axes.col(1) = y;
    rc.axes.col(2) = z;
    out[id] = rc;
    return true;
  };
  for (const auto& [id, c] : bulk.coords) (void)resolve(id);
  if (!errors.empty()) throw InputErrors(std::move(errors));
  return out;
}

// ---------------------------------------------------------------- parameters and requests

AnalysisParams analysis_params(const Deck& deck, std::vector<Note>& notes) {
  AnalysisParams p;
  Log log(deck, notes);
  const BulkData& b = deck.bulk;
  auto real = [&](const char* name, double& target, bool positive) {
    const Param* q = b.param(name);
    if (!q) return;
    const auto v = q->as_real();
    if (!v || (positive && !(*v > 0.0))) {
      log.fail(q->source, std::string("PARAM ") + name,
               "the value must be a " + std::string(positive ? "positive " : "") + "real, not '" + q->value + "'");
      return;
    }
    target = *v;
  };
  auto integer = [&](const char* name, auto assign) {
    const Param* q = b.param(name);
    if (!q) return;
    const auto v = q->as_integer();
    std::string value = q->value;
    if (!v) {
      if (value == "YES" || value == "ON") return assign(1);
      if (value == "NO" || value == "OFF") return assign(-1);
      log.fail(q->source, std::string("PARAM ") + name, "the value must be an integer, not '" + value + "'");
      return;
    }
    assign(*v);
  };
  real("WTMASS", p.wtmass, true);
  real("VREF", p.vref, true);
  integer("COUPMASS", [&](int v) { p.coupmass = v; });
  integer("KDAMP", [&](int v) { p.kdamp = v; });
  integer("LMODES", [&](int v) {
    if (v > 0) p.lmodes = v;
  });
  if (const Param* q = b.param("LMODES"); q && p.lmodes && *p.lmodes <= 0)
    log.fail(q->source, "PARAM LMODES", "must be > 0");
  if (const Param* q = b.param("COUPMASS"); q && q->value == "AUTO") p.coupmass = -1;
  // PARAMs that only change printing or post-processing, or that brace does not need.
  static const std::set<std::string> kPrintOnly = {"POST",     "GUSTAERO", "OPPHIPA", "PRTMAXIM", "POSTEXT",
                                                   "GRDPNT",   "AUTOSPC",  "NOCOMPS", "AUNITS",   "K6ROT",
                                                   "MAXRATIO", "PRGPST",   "OGEOM",   "AUTOSPCR", "SNORM"};
  for (const auto& [name, q] : b.params) {
    if (name == "WTMASS" || name == "VREF" || name == "COUPMASS" || name == "KDAMP" || name == "LMODES") continue;
    if (kPrintOnly.count(name))
      log.note(q.source, "PARAM " + name + " " + q.value +
                             " ignored (printing, post-processing or singularity "
                             "processing that brace does not need)");
    else
      log.note(q.source, "PARAM " + name + " " + q.value + " is not used by brace");
  }
  log.throw_if_any();
  return p;
}

std::vector<SubcaseRequest> subcase_requests(const Deck& deck) {
  std::vector<SubcaseRequest> out;
  std::vector<Note> notes;
  Log log(deck, notes);
  const CaseControl& cc = deck.case_control;
  const BulkData& b = deck.bulk;
  for (const int id : cc.subcase_ids()) {
    SubcaseRequest r;
    r.id = id;
    auto text = [&](const char* name) {
      const CaseCommand* c = cc.find(id, name);
      return c ? c->value : std::string();
    };
    r.title = text("TITLE");
    r.subtitle = text("SUBTITLE");
    r.label = text("LABEL");
    try {
      r.spc_set = cc.integer(id, "SPC", deck.files).value_or(0);
      r.method_set = cc.integer(id, "METHOD", deck.files).value_or(0);
      r.sdamp_set = cc.integer(id, "SDAMP", deck.files).value_or(0);
      const auto fmethod = cc.integer(id, "FMETHOD", deck.files);
      if (fmethod) {
        const CaseCommand* c = cc.find(id, "FMETHOD");
        const auto it = b.flutters.find(SetId{*fmethod});
        if (it == b.flutters.end()) {
          log.fail(c->source, "FMETHOD", "FLUTTER " + std::to_string(*fmethod) + " does not exist");
        } else {
          const Flutter& f = it->second;
          FlutterRequest q;
          q.subcase = id;
          q.flutter_id = f.sid;
          q.method = f.method;
          q.imeth = f.imeth;
          q.nvalue = f.nvalue;
          q.eps = f.eps;
          q.source = f.source;
          auto list = [&](SetId s, const char* field, std::vector<double>& target) {
            const auto fl = b.flfacts.find(s);
            if (fl == b.flfacts.end() || fl->second.values.empty()) {
              log.fail(f.source, card("FLUTTER", f.sid.value) + " " + field,
                       "FLFACT " + std::to_string(s.value) + " does not exist or is empty");
              return;
            }
            target = fl->second.values;
          };
          list(f.density, "DENS", q.density_ratios);
          list(f.mach, "MACH", q.machs);
          list(f.rfreq, f.method.starts_with("PK") ? "VELOCITIES (RFREQ)" : "RFREQ", q.values);
          static const std::set<std::string> kMethods = {"K", "KE", "PK", "PKNB", "PKS", "PKNL", "PKNLS"};
          if (!kMethods.count(f.method))
            log.fail(f.source, card("FLUTTER", f.sid.value) + " field 3 (METHOD)",
                     "method '" + f.method + "' is not one of K, KE, PK, PKNB, PKS, PKNL, PKNLS");
          if (f.method.starts_with("PKNL")) {
            if (q.density_ratios.size() != q.machs.size() || q.machs.size() != q.values.size())
              log.fail(f.source, card("FLUTTER", f.sid.value),
                       "PKNL needs FLFACT lists of equal length (densities " + std::to_string(q.density_ratios.size()) +
                           ", Machs " + std::to_string(q.machs.size()) + ", velocities " +
                           std::to_string(q.values.size()) + ")");
          }
          for (double d : q.density_ratios)
            if (!(d > 0.0)) {
              log.fail(f.source, card("FLUTTER", f.sid.value) + " DENS", "density ratios must be > 0, got " + num(d));
              break;
            }
          for (double m : q.machs)
            if (!(m >= 0.0 && m < 1.0)) {
              log.fail(f.source, card("FLUTTER", f.sid.value) + " MACH",
                       "Mach " + num(m) + " is outside [0, 1): brace's doublet lattice is subsonic");
              break;
            }
          if (!f.method.starts_with("PK"))
            for (double k : q.values)
              if (!(k > 0.0)) {
                log.fail(f.source, card("FLUTTER", f.sid.value) + " RFREQ",
                         "reduced frequencies must be > 0, got " + num(k));
                break;
              }
          r.flutter = std::move(q);
        }
      }
    } catch (const InputError& e) {
      log.fail(CardSource{}, e.where().path, e.rule());
    }
    out.push_back(std::move(r));
  }
  log.throw_if_any();
  return out;
}

// ---------------------------------------------------------------- structure

namespace {

struct Frames {
  std::map<CoordId, ResolvedCoord> coords;
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();  // basic -> global
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  [[nodiscard]] Eigen::Vector3d point(const Eigen::Vector3d& basic) const { return r * (basic - o); }
  [[nodiscard]] Eigen::Matrix3d axes(const Eigen::Matrix3d& basic_axes) const { return r * basic_axes; }
};

Frames make_frames(const Deck& deck) {
  Frames f;
  f.coords = resolve_coordinates(deck.bulk);
  if (deck.bulk.aero && deck.bulk.aero->acsid.value != 0) {
    const auto it = f.coords.find(deck.bulk.aero->acsid);
    if (it == f.coords.end())
      throw InputErrors(
          {InputError(deck.bulk.locate(deck.bulk.aero->source, "AERO field 2 (ACSID)"),
                      "coordinate system " + std::to_string(deck.bulk.aero->acsid.value) + " does not exist")});
    if (it->second.kind != CoordKind::kRectangular)
      throw InputErrors({InputError(deck.bulk.locate(deck.bulk.aero->source, "AERO field 2 (ACSID)"),
                                    "the aerodynamic coordinate system must be rectangular")});
    f.r = it->second.axes.transpose();
    f.o = it->second.origin;
  }
  return f;
}

structure::DofSet dofs_of(const std::string& c, Log& log, CardSource s, const std::string& path) {
  if (c.empty()) return structure::DofSet{};
  if (c == "0") {
    log.fail(s, path, "component 0 (a scalar point) is not supported: brace has no scalar points");
    return structure::DofSet{};
  }
  return structure::parse_dofs(c);
}

int single_component(const std::string& c, Log& log, CardSource s, const std::string& path) {
  if (c.size() != 1 || c[0] < '1' || c[0] > '6') {
    log.fail(s, path, "needs one component 1..6 of a grid, got '" + c + "' (scalar points are not supported)");
    return -1;
  }
  return c[0] - '1';
}

}  // namespace

TranslatedStructure translate_structure(const Deck& deck, const StructureSelection& selection,
                                        std::vector<Note>& notes) {
  const BulkData& b = deck.bulk;
  Log log(deck, notes);
  const AnalysisParams params = analysis_params(deck, notes);
  const Frames fr = make_frames(deck);
  TranslatedStructure out;
  out.wtmass = params.wtmass;
  out.coupled_mass = params.coupmass > 0;
  out.basic_to_global = fr.r;
  out.global_origin = fr.o;
  structure::Model& m = out.model;
  m.name = deck.case_control.find(1, "TITLE") ? deck.case_control.find(1, "TITLE")->value : std::string("nastran deck");
  const double wt = params.wtmass;

  auto coord = [&](CoordId id) -> const ResolvedCoord* {
    const auto it = fr.coords.find(id);
    return it == fr.coords.end() ? nullptr : &it->second;
  };

  // Grids.
  std::map<GridId, Eigen::Vector3d> basic_of;
  std::map<int, structure::DofSet> supports;
  for (const auto& [id, g] : b.grids) {
    const std::string path = card("GRID", id.value);
    const ResolvedCoord* cp = coord(g.cp);
    const ResolvedCoord* cd = coord(g.cd);
    if (!cp || !cd) {
      log.fail(g.source, path, "its CP or CD coordinate system does not exist");
      continue;
    }
    if (g.seid != 0) log.fail(g.source, path + " field 9 (SEID)", "superelements are not supported");
    const Eigen::Vector3d xb = cp->to_basic(vec(g.x));
    basic_of[id] = xb;
    structure::Node n;
    n.id = structure::NodeId{id.value};
    n.position = fr.point(xb);
    n.frame = fr.axes(cd->axes_at(xb));
    out.node_of_grid[id] = static_cast<int>(m.nodes.size());
    m.nodes.push_back(n);
    if (!g.ps.empty()) {
      const auto d = dofs_of(g.ps, log, g.source, path + " field 8 (PS)");
      auto& s = supports[id.value];
      for (int i = 0; i < 6; ++i) s[i] = s[i] || d[i];
    }
  }
  auto node_frame = [&](GridId g) -> Eigen::Matrix3d {
    const auto it = out.node_of_grid.find(g);
    return it == out.node_of_grid.end() ? Eigen::Matrix3d::Identity() : m.nodes[it->second].frame;
  };
  auto node_pos = [&](GridId g) -> Eigen::Vector3d {
    const auto it = out.node_of_grid.find(g);
    return it == out.node_of_grid.end() ? Eigen::Vector3d::Zero() : m.nodes[it->second].position;
  };
  auto has_grid = [&](GridId g, CardSource s, const std::string& path) {
    if (out.node_of_grid.count(g)) return true;
    log.fail(s, path, "GRID " + std::to_string(g.value) + " does not exist");
    return false;
  };
  auto material = [&](MaterialId id, CardSource s, const std::string& path) -> const Mat1* {
    const auto it = b.mat1s.find(id);
    if (it == b.mat1s.end()) {
      log.fail(s, path, "MAT1 " + std::to_string(id.value) + " does not exist");
      return nullptr;
    }
    return &it->second;
  };

  // Bars and beams: the common part (frames, offsets, lumped masses).
  auto place = [&](structure::BeamElement& e, const std::string& path, CardSource s, GridId ga, GridId gb,
                   const Orientation& o, const std::string& offt, const Vec3& wa, const Vec3& wb, const std::string& pa,
                   const std::string& pb) -> bool {
    if (!has_grid(ga, s, path + " field 4 (GA)") || !has_grid(gb, s, path + " field 5 (GB)")) return false;
    e.node_a = structure::NodeId{ga.value};
    e.node_b = structure::NodeId{gb.value};
    const std::string t = offt.empty() ? std::string("GGG") : offt;
    if (t.size() != 3 || (t[0] != 'G' && t[0] != 'B') || (t[1] != 'G' && t[1] != 'O' && t[1] != 'E') ||
        (t[2] != 'G' && t[2] != 'O' && t[2] != 'E')) {
      log.fail(s, path + " field 9 (OFFT)", "'" + t + "' is not a valid OFFT (GGG, BGG, GGO, BGO, GOG, BOG, GOO, BOO)");
      return false;
    }
    if (o.g0) {
      if (!has_grid(*o.g0, s, path + " field 6 (G0)")) return false;
      e.orientation = node_pos(*o.g0) - node_pos(ga);
    } else {
      e.orientation = t[0] == 'G' ? Eigen::Vector3d(node_frame(ga) * vec(o.x)) : Eigen::Vector3d(fr.r * vec(o.x));
    }
    auto offset = [&](char kind, const Vec3& w, GridId g, const char* end) -> Eigen::Vector3d {
      const Eigen::Vector3d v = vec(w);
      if (v.isZero(0.0)) return Eigen::Vector3d::Zero();
      if (kind == 'G') return node_frame(g) * v;
      log.fail(s, path + " OFFT",
               std::string("offsets in the element system (end ") + end +
                   ") are not supported; give them in the grid's displacement system (G)");
      return Eigen::Vector3d::Zero();
    };
    e.offset_a = offset(t[1], wa, ga, "A");
    e.offset_b = offset(t[2], wb, gb, "B");
    if (!pa.empty() || !pb.empty()) {
      log.fail(s, path + " PA/PB", "pin flags (released end DOFs) are not supported");
      return false;
    }
    return true;
  };
  auto lump = [&](const structure::BeamElement& e, double mass_per_length, double torsion_per_length) {
    const Eigen::Vector3d a = node_pos(GridId{e.node_a.value}) + e.offset_a;
    const Eigen::Vector3d bb = node_pos(GridId{e.node_b.value}) + e.offset_b;
    const double L = (bb - a).norm();
    const Eigen::Vector3d ex = (bb - a).normalized();
    for (int end = 0; end < 2; ++end) {
      structure::PointMass pm;
      pm.node = end == 0 ? e.node_a : e.node_b;
      pm.mass = 0.5 * mass_per_length * L;
      pm.offset = end == 0 ? e.offset_a : e.offset_b;
      pm.inertia = 0.5 * torsion_per_length * L * ex * ex.transpose();
      if (pm.mass > 0.0 || torsion_per_length > 0.0) m.point_masses.push_back(pm);
    }
  };

  for (const auto& [id, c] : b.cbars) {
    const std::string path = card("CBAR", id.value);
    structure::BeamElement e;
    e.id = structure::ElementId{id.value};
    e.formulation = structure::BeamFormulation::kHermite;
    if (!place(e, path, c.source, c.ga, c.gb, c.orientation, c.offt, c.wa, c.wb, c.pa, c.pb)) continue;
    const auto pit = b.pbars.find(c.pid);
    if (pit == b.pbars.end()) {
      log.fail(c.source, path + " field 3 (PID)", "PBAR " + std::to_string(c.pid.value) + " does not exist");
      continue;
    }
    const Pbar& p = pit->second;
    const Mat1* mat = material(p.mid, p.source, card("PBAR", p.id.value) + " field 3 (MID)");
    if (!mat) continue;
    if (p.k1 || p.k2)
      log.note(p.source, card("PBAR", p.id.value) + ": shear factors K1/K2 ignored (brace's beams are shear-rigid)");
    structure::BeamProperties& q = e.properties;
    q.EA = Polynomial{mat->e * p.a};
    q.GJ = Polynomial{mat->g * p.j};
    q.EI_zz = Polynomial{mat->e * p.i1};
    q.EI_yy = Polynomial{mat->e * p.i2};
    q.EI_yz = Polynomial{mat->e * p.i12};
    q.polar_radius_sq = p.a > 0.0 ? (p.i1 + p.i2) / p.a : 0.0;
    const double mass = wt * (mat->rho * p.a + p.nsm);
    if (out.coupled_mass) {
      q.mass = Polynomial{mass};
    } else {
      q.mass = Polynomial{0.0};
      lump(e, mass, 0.0);
    }
    m.beams.push_back(e);
  }

  for (const auto& [id, c] : b.cbeams) {
    const std::string path = card("CBEAM", id.value);
    structure::BeamElement e;
    e.id = structure::ElementId{id.value};
    e.formulation = structure::BeamFormulation::kHermite;
    if (!place(e, path, c.source, c.ga, c.gb, c.orientation, c.offt, c.wa, c.wb, c.pa, c.pb)) continue;
    if (c.bit && *c.bit != 0.0) log.fail(c.source, path + " field 9 (BIT)", "built-in twist is not supported");
    if (c.sa.value != 0 || c.sb.value != 0)
      log.note(c.source, path + ": warping scalar points SA/SB ignored (no warping DOFs)");
    const auto pit = b.pbeams.find(c.pid);
    if (pit == b.pbeams.end()) {
      log.fail(c.source, path + " field 3 (PID)", "PBEAM " + std::to_string(c.pid.value) + " does not exist");
      continue;
    }
    const Pbeam& p = pit->second;
    const Mat1* mat = material(p.mid, p.source, card("PBEAM", p.id.value) + " field 3 (MID)");
    if (!mat) continue;
    if (p.stations.size() > 2)
      log.note(p.source, card("PBEAM", p.id.value) +
                             ": intermediate stations interpolated by the polynomial through all stations");
    if (p.n1a != 0.0 || p.n2a != 0.0 || p.n1b != 0.0 || p.n2b != 0.0)
      log.fail(p.source, card("PBEAM", p.id.value), "neutral-axis offsets N1/N2 are not supported");
    if (p.cw_a != 0.0 || p.cw_b != 0.0)
      log.note(p.source, card("PBEAM", p.id.value) + ": warping coefficients CW ignored");
    if (p.k1 != 0.0 || p.k2 != 0.0)  // QRG PBEAM: K = 0 is shear-rigid, brace's element
      log.note(p.source, card("PBEAM", p.id.value) + ": shear flexibility (K1 = " + num(p.k1) + ", K2 = " +
                             num(p.k2) + ") not modelled (brace's beams are shear-rigid)");
    // Polynomial through the station values (Lagrange form expanded by Newton's scheme).
    auto through = [&](auto value) {
      const std::size_t n = p.stations.size();
      std::vector<double> x(n), coef(n);
      for (std::size_t i = 0; i < n; ++i) {
        x[i] = p.stations[i].x_over_l;
        coef[i] = value(p.stations[i]);
      }
      for (std::size_t j = 1; j < n; ++j)
        for (std::size_t i = n - 1; i >= j; --i) coef[i] = (coef[i] - coef[i - 1]) / (x[i] - x[i - j]);
      Polynomial poly{coef[n - 1]};
      for (std::size_t i = n - 1; i-- > 0;) poly = poly * Polynomial({-x[i], 1.0}) + Polynomial{coef[i]};
      return poly;
    };
    structure::BeamProperties& q = e.properties;
    q.EA = mat->e * through([](const BeamStation& s) { return s.a; });
    q.GJ = mat->g * through([](const BeamStation& s) { return s.j; });
    q.EI_zz = mat->e * through([](const BeamStation& s) { return s.i1; });
    q.EI_yy = mat->e * through([](const BeamStation& s) { return s.i2; });
    q.EI_yz = mat->e * through([](const BeamStation& s) { return s.i12; });
    const BeamStation& s0 = p.stations.front();
    q.polar_radius_sq = s0.a > 0.0 ? (s0.i1 + s0.i2) / s0.a : 0.0;
    const Polynomial mass = wt * (mat->rho * through([](const BeamStation& s) { return s.a; }) +
                                  through([](const BeamStation& s) { return s.nsm; }));
    Polynomial torsion = wt * (mat->rho * through([](const BeamStation& s) { return s.i1 + s.i2; }) +
                               Polynomial({p.nsi_a, p.nsi_b - p.nsi_a}));
    // NSM centre of gravity M1/M2 (element y, z; QRG PBEAM: NSI is about that centre). With all
    // the mass non-structural (RHO = 0) the section's centre of gravity is M itself and NSI its
    // inertia about it: brace's cg_y/cg_z and mass_inertia_cg exactly. With structural mass too,
    // uniform members only: cg = NSM M / m, the inertia moved to that centre.
    if (p.m1a != 0.0 || p.m2a != 0.0 || p.m1b != 0.0 || p.m2b != 0.0) {
      if (!out.coupled_mass) {
        log.fail(p.source, card("PBEAM", p.id.value), "NSM centres of gravity M1/M2 need the coupled mass (COUPMASS 1)");
      } else if (mat->rho == 0.0) {
        q.cg_y = Polynomial({p.m1a, p.m1b - p.m1a});
        q.cg_z = Polynomial({p.m2a, p.m2b - p.m2a});
      } else {
        bool uniform = p.m1a == p.m1b && p.m2a == p.m2b && p.nsi_a == p.nsi_b;
        for (const auto& st : p.stations)
          uniform = uniform && st.a == s0.a && st.nsm == s0.nsm && st.i1 == s0.i1 && st.i2 == s0.i2;
        if (!uniform) {
          log.fail(p.source, card("PBEAM", p.id.value),
                   "NSM centres of gravity M1/M2 with structural mass (RHO > 0) are supported for uniform members "
                   "only");
        } else {
          const double m_total = mat->rho * s0.a + s0.nsm;
          const double cy = m_total > 0.0 ? s0.nsm * p.m1a / m_total : 0.0;
          const double cz = m_total > 0.0 ? s0.nsm * p.m2a / m_total : 0.0;
          q.cg_y = Polynomial{cy};
          q.cg_z = Polynomial{cz};
          const double about_axis = mat->rho * (s0.i1 + s0.i2) + p.nsi_a + s0.nsm * (p.m1a * p.m1a + p.m2a * p.m2a);
          torsion = Polynomial{wt * (about_axis - m_total * (cy * cy + cz * cz))};
        }
      }
    }
    if (out.coupled_mass) {
      q.mass = mass;
      q.mass_inertia_cg = torsion;
    } else {
      q.mass = Polynomial{0.0};
      lump(e, mass.integrate(0.0, 1.0), torsion.integrate(0.0, 1.0));
    }
    m.beams.push_back(e);
  }

  for (const auto& [id, c] : b.crods) {
    const std::string path = card("CROD", id.value);
    if (!has_grid(c.g1, c.source, path + " field 4 (G1)") || !has_grid(c.g2, c.source, path + " field 5 (G2)"))
      continue;
    const auto pit = b.prods.find(c.pid);
    if (pit == b.prods.end()) {
      log.fail(c.source, path + " field 3 (PID)", "PROD " + std::to_string(c.pid.value) + " does not exist");
      continue;
    }
    const Prod& p = pit->second;
    const Mat1* mat = material(p.mid, p.source, card("PROD", p.id.value) + " field 3 (MID)");
    if (!mat) continue;
    structure::RodElement r;
    r.id = structure::ElementId{id.value};
    r.node_a = structure::NodeId{c.g1.value};
    r.node_b = structure::NodeId{c.g2.value};
    r.axial_stiffness = mat->e * p.a;
    r.torsional_stiffness = mat->g * p.j;
    const double mass = wt * (mat->rho * p.a + p.nsm);
    if (out.coupled_mass) {
      r.mass_per_length = mass;
    } else {
      const double L = (node_pos(c.g2) - node_pos(c.g1)).norm();
      for (GridId g : {c.g1, c.g2}) {
        structure::PointMass pm;
        pm.node = structure::NodeId{g.value};
        pm.mass = 0.5 * mass * L;
        if (pm.mass > 0.0) m.point_masses.push_back(pm);
      }
    }
    m.rods.push_back(r);
  }

  // Shells.
  auto shell_section =
      [&](PropertyId pid, CardSource s, const std::string& path,
          const std::vector<std::optional<double>>& corners) -> std::optional<structure::ShellSection> {
    const auto pit = b.pshells.find(pid);
    if (pit == b.pshells.end()) {
      log.fail(s, path + " field 3 (PID)", "PSHELL " + std::to_string(pid.value) + " does not exist");
      return std::nullopt;
    }
    const Pshell& p = pit->second;
    const std::string pp = card("PSHELL", p.id.value);
    if (!p.t || !(*p.t > 0.0)) {
      log.fail(p.source, pp + " field 4 (T)", "a thickness T > 0 is required");
      return std::nullopt;
    }
    for (const auto& t : corners)
      if (t && std::abs(*t - *p.t) > 1e-12 * *p.t) {
        log.fail(s, path + " T1..T4", "corner thicknesses different from PSHELL T (tapered shells) are not supported");
        return std::nullopt;
      }
    if (!p.mid2.is_set()) {
      log.fail(p.source, pp + " field 5 (MID2)", "membrane-only shells (MID2 blank) are not supported");
      return std::nullopt;
    }
    if (p.mid2 != p.mid1 || (p.mid3.is_set() && p.mid3 != p.mid1) || p.mid4.is_set()) {
      log.fail(p.source, pp, "only one material (MID1 = MID2 [= MID3], MID4 blank) is supported");
      return std::nullopt;
    }
    if (p.z1 || p.z2) log.note(p.source, pp + ": fibre distances Z1/Z2 only affect stresses; ignored");
    if (!p.mid3.is_set())
      log.note(p.source, pp +
                             ": MID3 blank means no transverse shear flexibility in NASTRAN; brace's shells "
                             "include it with TS/T = " +
                             num(p.ts_over_t) + " (negligible for thin shells)");
    const Mat1* mat = material(p.mid1, p.source, pp + " field 3 (MID1)");
    if (!mat) return std::nullopt;
    structure::IsotropicMaterial iso;
    iso.youngs_modulus = mat->e;
    iso.shear_modulus = mat->g;
    iso.poisson_ratio = mat->nu;
    iso.density = mat->rho;
    structure::HomogeneousShellOptions ho;
    ho.bending_ratio = p.bending_ratio;
    ho.shear_ratio = p.ts_over_t;
    ho.non_structural_mass = p.nsm;
    try {
      structure::ShellSection sec = structure::homogeneous_section(structure::plane_stress(iso), *p.t, ho);
      sec.mass_per_area *= wt;
      sec.mass_moment *= wt;
      sec.mass_inertia *= wt;
      return sec;
    } catch (const ArgumentError& e) {
      log.fail(p.source, pp, e.what());
      return std::nullopt;
    }
  };
  auto add_shell = [&](ElementId id, const char* name, PropertyId pid, const std::vector<GridId>& g, double zoffs,
                       int tflag, const std::vector<std::optional<double>>& t, CardSource s) {
    const std::string path = card(name, id.value);
    bool ok = true;
    for (std::size_t i = 0; i < g.size(); ++i)
      ok = has_grid(g[i], s, path + " field " + std::to_string(4 + i) + " (G" + std::to_string(i + 1) + ")") && ok;
    if (tflag != 0) {
      log.fail(s, path + " TFLAG", "relative corner thicknesses (TFLAG = 1) are not supported");
      ok = false;
    }
    if (!ok) return;
    const auto sec = shell_section(pid, s, path, t);
    if (!sec) return;
    structure::ShellElement e;
    e.id = structure::ElementId{id.value};
    for (std::size_t i = 0; i < g.size(); ++i) e.nodes[i] = structure::NodeId{g[i].value};
    e.section = *sec;
    e.offset = zoffs;
    e.mass_form = out.coupled_mass ? structure::ShellMassForm::kConsistent : structure::ShellMassForm::kLumped;
    m.shells.push_back(e);
  };
  for (const auto& [id, c] : b.cquad4s)
    add_shell(id, "CQUAD4", c.pid, {c.g[0], c.g[1], c.g[2], c.g[3]}, c.zoffs, c.tflag, {c.t[0], c.t[1], c.t[2], c.t[3]},
              c.source);
  for (const auto& [id, c] : b.ctria3s)
    add_shell(id, "CTRIA3", c.pid, {c.g[0], c.g[1], c.g[2]}, c.zoffs, c.tflag, {c.t[0], c.t[1], c.t[2]}, c.source);

  // Masses, springs and rigid elements.
  for (const auto& [id, c] : b.conm2s) {
    const std::string path = card("CONM2", id.value);
    if (!has_grid(c.grid, c.source, path + " field 3 (G)")) continue;
    structure::PointMass pm;
    pm.node = structure::NodeId{c.grid.value};
    pm.mass = wt * c.mass;
    Eigen::Matrix3d frame;
    if (c.cid == -1) {
      frame = fr.r;
      pm.offset = fr.point(vec(c.x)) - node_pos(c.grid);
    } else {
      const ResolvedCoord* rc = coord(CoordId{c.cid});
      if (!rc) {
        log.fail(c.source, path + " field 4 (CID)", "coordinate system " + std::to_string(c.cid) + " does not exist");
        continue;
      }
      frame = fr.axes(rc->axes_at(basic_of[c.grid]));
      pm.offset = frame * vec(c.x);
    }
    const auto& in = c.inertia;  // I11 I21 I22 I31 I32 I33
    Eigen::Matrix3d j;
    j << in[0], -in[1], -in[3], -in[1], in[2], -in[4], -in[3], -in[4], in[5];
    pm.inertia = wt * frame * j * frame.transpose();
    m.point_masses.push_back(pm);
  }
  for (const auto& [id, c] : b.conm1s)
    log.fail(c.source, card("CONM1", id.value), "CONM1 (a general 6x6 mass matrix) is not supported; use CONM2");
  for (const auto& [id, c] : b.cmass2s) {
    const std::string path = card("CMASS2", id.value);
    if (c.g2.value != 0 && c.g1.value != 0) {
      log.fail(c.source, path, "a mass between two DOFs (G1 and G2 both given) is not supported");
      continue;
    }
    const GridId g = c.g1.value != 0 ? c.g1 : c.g2;
    const std::string comp = c.g1.value != 0 ? c.c1 : c.c2;
    if (!has_grid(g, c.source, path + " field 4 (G1)")) continue;
    const int k = single_component(comp, log, c.source, path + " field 5 (C1)");
    if (k < 0) continue;
    m.scalar_masses.push_back({structure::NodeId{g.value}, k, wt * c.mass});
  }
  for (const auto& [id, c] : b.celas2s) {
    const std::string path = card("CELAS2", id.value);
    if (!has_grid(c.g1, c.source, path + " field 4 (G1)")) continue;
    structure::Spring s;
    s.node_1 = structure::NodeId{c.g1.value};
    s.component_1 = single_component(c.c1, log, c.source, path + " field 5 (C1)");
    if (c.g2.value != 0) {
      if (!has_grid(c.g2, c.source, path + " field 6 (G2)")) continue;
      s.node_2 = structure::NodeId{c.g2.value};
      s.component_2 = single_component(c.c2, log, c.source, path + " field 7 (C2)");
    }
    s.stiffness = c.k;
    if (c.ge != 0.0)
      log.note(c.source, path + ": element damping GE = " + num(c.ge) +
                             " ignored (use SDAMP / TABDMP1 for modal structural damping)");
    if (s.component_1 >= 0 && s.component_2 >= 0) m.springs.push_back(s);
  }
  for (const auto& [id, c] : b.rbe2s) {
    const std::string path = card("RBE2", id.value);
    bool ok = has_grid(c.gn, c.source, path + " field 3 (GN)");
    structure::RigidLink l;
    l.independent = structure::NodeId{c.gn.value};
    for (GridId g : c.gm) {
      ok = has_grid(g, c.source, path + " GM") && ok;
      l.dependent.push_back(structure::NodeId{g.value});
    }
    l.dofs = dofs_of(c.cm, log, c.source, path + " field 4 (CM)");
    if (c.alpha != 0.0) log.note(c.source, path + ": thermal expansion ALPHA ignored");
    if (ok) m.rigid_links.push_back(l);
  }
  for (const auto& [id, c] : b.rbars) {
    const std::string path = card("RBAR", id.value);
    if (!has_grid(c.ga, c.source, path + " field 3 (GA)") || !has_grid(c.gb, c.source, path + " field 4 (GB)"))
      continue;
    // The supported forms: all six independent at one end, the other end dependent.
    auto all = [](const std::string& s) { return s == "123456"; };
    structure::RigidLink l;
    std::string dependent;
    if (all(c.cna) && c.cnb.empty() && c.cma.empty()) {
      l.independent = structure::NodeId{c.ga.value};
      l.dependent = {structure::NodeId{c.gb.value}};
      dependent = c.cmb.empty() ? "123456" : c.cmb;
    } else if (all(c.cnb) && c.cna.empty() && c.cmb.empty()) {
      l.independent = structure::NodeId{c.gb.value};
      l.dependent = {structure::NodeId{c.ga.value}};
      dependent = c.cma.empty() ? "123456" : c.cma;
    } else {
      log.fail(c.source, path,
               "only the forms with all six DOFs independent at one end (CNA = 123456 or CNB = 123456) and "
               "dependent DOFs at the other are supported; got CNA '" +
                   c.cna + "' CNB '" + c.cnb + "' CMA '" + c.cma + "' CMB '" + c.cmb + "'");
      continue;
    }
    l.dofs = structure::parse_dofs(dependent);
    m.rigid_links.push_back(l);
  }

  // Supports: GRID PS, SPC1 and SPC of the selected set.
  if (selection.spc_set != 0) {
    bool found = false;
    for (const Spc1& s : b.spc1s) {
      if (s.sid.value != selection.spc_set) continue;
      found = true;
      const auto d = dofs_of(s.c, log, s.source, "SPC1 " + std::to_string(s.sid.value) + " field 3 (C)");
      for (GridId g : s.grids) {
        if (!has_grid(g, s.source, "SPC1 " + std::to_string(s.sid.value))) continue;
        auto& t = supports[g.value];
        for (int i = 0; i < 6; ++i) t[i] = t[i] || d[i];
      }
    }
    for (const Spc& s : b.spcs) {
      if (s.sid.value != selection.spc_set) continue;
      found = true;
      for (const auto& e : s.entries) {
        if (!has_grid(e.grid, s.source, "SPC " + std::to_string(s.sid.value))) continue;
        if (e.d != 0.0)
          log.fail(s.source, "SPC " + std::to_string(s.sid.value),
                   "enforced displacements (D != 0) are not supported in modes and flutter");
        const auto d = dofs_of(e.c, log, s.source, "SPC " + std::to_string(s.sid.value));
        auto& t = supports[e.grid.value];
        for (int i = 0; i < 6; ++i) t[i] = t[i] || d[i];
      }
    }
    if (!found)
      log.fail(CardSource{}, "case control SPC = " + std::to_string(selection.spc_set),
               "no SPC or SPC1 card has set id " + std::to_string(selection.spc_set));
  }
  for (const auto& [g, d] : supports) {
    bool any = false;
    for (bool x : d) any = any || x;
    if (any) m.supports.push_back({structure::NodeId{g}, d});
  }
  for (const Suport& s : b.suports)
    for (const auto& [g, c] : s.entries) {
      if (!has_grid(g, s.source, "SUPORT")) continue;
      out.suport_grids.push_back(g);
    }
  if (!b.suports.empty())
    log.note(b.suports.front().source,
             "SUPORT: the rigid-body modes come out of the eigenvalue solution (free-free model); their "
             "generalized stiffness is set to zero in flutter, as NASTRAN's SUPORT does");
  for (const Aset1& a : b.aset1s) log.note(a.source, "ASET1 ignored: brace solves the full model (no Guyan reduction)");

  log.throw_if_any();
  m.reindex();
  return out;
}

// ---------------------------------------------------------------- aerodynamics

TranslatedAero translate_aero(const Deck& deck, const TranslatedStructure& structure, std::vector<Note>& notes) {
  const BulkData& b = deck.bulk;
  Log log(deck, notes);
  TranslatedAero out;
  if (!b.aero) {
    log.fail(CardSource{}, "AERO", "a flutter solution needs an AERO card (REFC, RHOREF, symmetry)");
    log.throw_if_any();
  }
  const Aero& aero = *b.aero;
  out.reference_chord = aero.refc;
  out.reference_density = aero.rhoref;
  out.symxz = aero.symxz;
  if (!(aero.refc > 0.0)) log.fail(aero.source, "AERO field 4 (REFC)", "the reference chord must be > 0");
  if (!(aero.rhoref > 0.0)) log.fail(aero.source, "AERO field 5 (RHOREF)", "the reference density must be > 0");
  if (aero.symxy != 0)
    log.fail(aero.source, "AERO field 7 (SYMXY)", "ground effect / x-y plane symmetry is not supported");
  if (b.caero1s.empty()) log.fail(aero.source, "AERO", "no CAERO1 panel in the deck (CAERO4 strips are not solved)");
  for (const auto& [id, c] : b.caero4s)
    log.fail(c.source, card("CAERO4", id.value), "strip-theory panels (CAERO4) are read but not solved yet");
  const Frames fr = make_frames(deck);
  auto coord = [&](CoordId id) -> const ResolvedCoord* {
    const auto it = fr.coords.find(id);
    return it == fr.coords.end() ? nullptr : &it->second;
  };
  std::set<int> groups;
  struct PanelInfo {
    AeroId first;
    int nspan = 0, nchord = 0;
    int surface = 0;
  };
  std::map<AeroId, PanelInfo> info;
  for (const auto& [id, c] : b.caero1s) {
    const std::string path = card("CAERO1", id.value);
    const ResolvedCoord* cp = coord(c.cp);
    if (!cp) {
      log.fail(c.source, path + " field 4 (CP)", "coordinate system " + std::to_string(c.cp.value) + " does not exist");
      continue;
    }
    if (const auto pit = b.paero1s.find(c.pid); pit != b.paero1s.end() && !pit->second.bodies.empty())
      log.fail(pit->second.source, card("PAERO1", c.pid.value), "interfering bodies (B1..B6) are not supported");
    groups.insert(c.igid);
    auto spacing = [&](int n, SetId list, const char* field) {
      geometry::Spacing s;
      if (n > 0) {
        s.kind = geometry::Spacing::Kind::kUniform;
        s.n = n;
        return s;
      }
      const auto it = b.aefacts.find(list);
      if (it == b.aefacts.end()) {
        log.fail(c.source, path + " " + field, "AEFACT " + std::to_string(list.value) + " does not exist");
        return s;
      }
      s.kind = geometry::Spacing::Kind::kUser;
      s.fractions = it->second.values;
      s.n = static_cast<int>(s.fractions.size()) - 1;
      const auto& f = s.fractions;
      bool ok = f.size() >= 2 && std::abs(f.front()) < 1e-9 && std::abs(f.back() - 1.0) < 1e-9;
      for (std::size_t i = 1; ok && i < f.size(); ++i) ok = f[i] > f[i - 1];
      if (!ok)
        log.fail(it->second.source, card("AEFACT", list.value),
                 "division fractions must increase strictly from 0.0 to 1.0 (as " + path + " " + field + " uses them)");
      s.fractions.front() = 0.0;
      s.fractions.back() = 1.0;
      return s;
    };
    geometry::LiftingSurface ls;
    ls.name = path;
    geometry::Section s1, s4;
    s1.leading_edge = fr.point(cp->to_basic(vec(c.p1)));
    s1.chord = c.x12;
    s4.leading_edge = fr.point(cp->to_basic(vec(c.p4)));
    s4.chord = c.x43;
    if (!(c.x12 > 0.0) && !(c.x43 > 0.0)) {
      log.fail(c.source, path + " X12/X43", "both chords are zero");
      continue;
    }
    if (!(c.x12 > 0.0) || !(c.x43 > 0.0)) {
      log.fail(c.source, path + " X12/X43", "a zero chord (pointed tip) is not supported: chords must be > 0");
      continue;
    }
    ls.sections = {s1, s4};
    ls.chordwise = spacing(c.nchord, c.lchord, "NCHORD/LCHORD");
    ls.spanwise = {spacing(c.nspan, c.lspan, "NSPAN/LSPAN")};
    PanelInfo pi;
    pi.first = id;
    pi.nspan = ls.spanwise[0].n;
    pi.nchord = ls.chordwise.n;
    pi.surface = static_cast<int>(out.surfaces.size());
    info[id] = pi;
    out.surfaces.push_back(std::move(ls));
  }
  if (groups.size() > 1)
    log.note(b.caero1s.begin()->second.source,
             "CAERO1 panels have " + std::to_string(groups.size()) +
                 " interference groups (IGID); brace couples every box with every other (NASTRAN would not couple "
                 "boxes of different groups)");
  log.throw_if_any();
  const geometry::Symmetry sym = aero.symxz == 1    ? geometry::Symmetry::kSymmetric
                                 : aero.symxz == -1 ? geometry::Symmetry::kAntisymmetric
                                                    : geometry::Symmetry::kNone;
  try {
    out.mesh = geometry::build_mesh(out.surfaces, sym);
  } catch (const InputErrors& e) {
    throw;
  }
  // Box numbering: EID + strip * NCHORD + chordwise (NASTRAN's), panels in the mesh are by
  // surface, strip, chordwise.
  std::vector<int> first_strip(out.surfaces.size(), -1);
  for (int s = 0; s < static_cast<int>(out.mesh.strips.size()); ++s) {
    const int surf = out.mesh.strips[s].surface;
    if (first_strip[surf] < 0) first_strip[surf] = s;
  }
  out.box_of_panel.resize(out.mesh.n_panel());
  for (int p = 0; p < out.mesh.n_panel(); ++p) {
    const geometry::Panel& panel = out.mesh.panels[p];
    const auto it = std::next(info.begin(), panel.surface);
    const int local_strip = panel.strip - first_strip[panel.surface];
    const AeroId box{it->first.value + local_strip * it->second.nchord + panel.chordwise};
    out.box_of_panel[p] = box;
    out.panel_of_box[box] = p;
  }
  // Boxes of a spline: those of its CAERO1 with ids in [box1, box2].
  auto boxes = [&](AeroId caero, AeroId box1, AeroId box2, CardSource s, const std::string& path) {
    std::vector<int> panels;
    const auto it = info.find(caero);
    if (it == info.end()) {
      log.fail(s, path + " field 3 (CAERO)", "CAERO1 " + std::to_string(caero.value) + " does not exist");
      return panels;
    }
    const int first = caero.value, last = caero.value + it->second.nspan * it->second.nchord - 1;
    if (box1.value < first || box2.value > last || box2.value < box1.value) {
      log.fail(s, path + " fields 4-5 (BOX1, BOX2)",
               "boxes " + std::to_string(box1.value) + ".." + std::to_string(box2.value) +
                   " are not a range of CAERO1 " + std::to_string(caero.value) + "'s boxes " + std::to_string(first) +
                   ".." + std::to_string(last));
      return panels;
    }
    for (int id = box1.value; id <= box2.value; ++id) panels.push_back(out.panel_of_box.at(AeroId{id}));
    return panels;
  };
  auto grids = [&](SetId setg, CardSource s, const std::string& path) {
    std::vector<structure::NodeId> nodes;
    const auto it = b.set1s.find(setg);
    if (it == b.set1s.end()) {
      log.fail(s, path + " field 6 (SETG)", "SET1 " + std::to_string(setg.value) + " does not exist");
      return nodes;
    }
    for (int g : it->second.ids) {
      if (!structure.node_of_grid.count(GridId{g})) {
        log.fail(it->second.source, card("SET1", setg.value), "GRID " + std::to_string(g) + " does not exist");
        continue;
      }
      nodes.push_back(structure::NodeId{g});
    }
    return nodes;
  };
  for (const auto& [id, s] : b.spline1s) {
    const std::string path = card("SPLINE1", id.value);
    if (s.method != "IPS" && s.method != "TPS")
      log.fail(s.source, path + " field 8 (METH)", "method '" + s.method + "' is not supported (IPS or TPS)");
    if (s.method == "TPS") log.note(s.source, path + ": METH = TPS solved as the infinite-plate spline (IPS)");
    if (s.usage != "BOTH")
      log.fail(s.source, path + " field 9 (USAGE)",
               "USAGE '" + s.usage + "': only BOTH (force = transpose) is supported");
    aeroelastic::SurfaceSpline sp;
    sp.name = path;
    sp.panels = boxes(s.caero, s.box1, s.box2, s.source, path);
    sp.nodes = grids(s.setg, s.source, path);
    sp.dz = s.dz;
    if (s.dz < 0.0) log.fail(s.source, path + " field 7 (DZ)", "DZ must be >= 0");
    out.surface_splines.push_back(std::move(sp));
  }
  for (const auto& [id, s] : b.spline2s) {
    const std::string path = card("SPLINE2", id.value);
    if (s.usage != "BOTH")
      log.fail(s.source, path + " USAGE", "USAGE '" + s.usage + "': only BOTH (force = transpose) is supported");
    const ResolvedCoord* cid = coord(s.cid);
    if (!cid) {
      log.fail(s.source, path + " field 9 (CID)",
               "coordinate system " + std::to_string(s.cid.value) + " does not exist");
      continue;
    }
    if (cid->kind != CoordKind::kRectangular)
      log.fail(s.source, path + " field 9 (CID)", "the spline axis system must be rectangular");
    aeroelastic::BeamSpline sp;
    sp.name = path;
    sp.panels = boxes(s.caero, s.box1, s.box2, s.source, path);
    sp.nodes = grids(s.setg, s.source, path);
    if (sp.nodes.size() == 1)
      log.fail(s.source, path + " field 6 (SETG)",
               "SET1 " + std::to_string(s.setg.value) +
                   " has 1 grid: a beam spline needs at least 2 grids (stations along its axis)");
    sp.axis_point = fr.point(cid->origin);
    sp.axis_direction = fr.r * cid->axes.col(1);
    sp.dz = s.dz;
    sp.dtor = s.dtor;
    sp.dthx = s.dthx ? *s.dthx : -1.0;
    sp.dthy = s.dthy ? *s.dthy : -1.0;
    if (s.dz < 0.0) log.fail(s.source, path + " field 7 (DZ)", "DZ must be >= 0");
    if (!(s.dtor > 0.0)) log.fail(s.source, path + " field 8 (DTOR)", "DTOR must be > 0");
    out.beam_splines.push_back(std::move(sp));
  }
  if (b.spline1s.empty() && b.spline2s.empty())
    log.fail(aero.source, "SPLINE1/SPLINE2", "no spline connects the structure to the aerodynamic boxes");
  log.throw_if_any();
  return out;
}

}  // namespace brace::io::nastran
