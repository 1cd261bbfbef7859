// Export of a structural model as a NASTRAN deck (see export.hpp for the mapping).
#include "brace/io/nastran/export.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "brace/core/error.hpp"
#include "brace/io/nastran/writer.hpp"
#include "brace/structure/material.hpp"
#include "brace/core/text.hpp"

namespace brace::io::nastran {

namespace {

constexpr MaterialId kUnitMaterial{1};
constexpr double kUnitE = 1.0;
constexpr double kUnitG = 0.5;  // NU = E / (2 G) - 1 = 0
constexpr SetId kSpcSet{1};
constexpr SetId kEigrlSet{1};
constexpr int kMaxStations = 11;  // ends A and B and NASTRAN's 9 intermediate stations

std::string num(double v) { return format_g(v, 10); }

Vec3 vec3(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

std::string element_name(int id) { return "element " + std::to_string(id); }

// Highest power with a coefficient that matters (relative to the largest one): properties
// restricted to an element span can carry rounding-level leading coefficients.
int effective_degree(const Polynomial& p) {
  const double scale = p.max_abs_coefficient();
  const auto& c = p.coefficients();
  for (int i = static_cast<int>(c.size()) - 1; i > 0; --i)
    if (std::abs(c[i]) > 1e-13 * scale) return i;
  return 0;
}

bool is_zero(const Polynomial& p) { return p.max_abs_coefficient() == 0.0; }

bool is_identity(const Eigen::Matrix3d& m) { return m == Eigen::Matrix3d::Identity(); }

// Ids: properties share one name space (PBAR, PBEAM, PROD, PSHELL), cards with equal fields
// share one property.
template <class Key>
class PropertyTable {
 public:
  explicit PropertyTable(int& next) : next_(next) {}
  // The id of `key`, and whether it is new.
  std::pair<PropertyId, bool> id(const Key& key) {
    const auto it = ids_.find(key);
    if (it != ids_.end()) return {it->second, false};
    const PropertyId pid{next_++};
    ids_.emplace(key, pid);
    return {pid, true};
  }

 private:
  int& next_;
  std::map<Key, PropertyId> ids_;
};

class Exporter {
 public:
  Exporter(const structure::Model& model, const ExportOptions& options) : m_(model), o_(options) { m_.reindex(); }

  Deck run() {
    o_.validate();
    m_.validate();
    deck_.files = {"<brace export>"};
    for (const auto& e : m_.beams) max_element_ = std::max(max_element_, e.id.value);
    for (const auto& e : m_.rods) max_element_ = std::max(max_element_, e.id.value);
    for (const auto& e : m_.shells) max_element_ = std::max(max_element_, e.id.value);
    next_element_ = max_element_ + 1;
    grids();
    unit_material();
    beams();
    rods();
    shells();
    masses_springs_links();
    supports();
    control();
    for (const auto& lc : m_.load_cases)
      note("load case '" + lc.name +
           "' not written: FORCE / MOMENT / PLOAD cards are not read by brace's NASTRAN "
           "translation");
    if (n_exact_ > 0)
      note(std::to_string(n_exact_) +
           " beam element(s) use brace's exact element; the deck's CBAR/CBEAM read back "
           "as the Hermite (NASTRAN-like) element");
    if (n_polar_ > 0)
      note(std::to_string(n_polar_) +
           " beam element(s) have a polar_radius_sq or centroid offset other than the "
           "deck gives ((I1 + I2) / A at end A, zero): only the geometric stiffness "
           "(buckling, preload) differs");
    if (n_cg_ > 0)
      note(std::to_string(n_cg_) +
           " beam element(s) have a centre-of-gravity offset, written as PBEAM M1/M2 (the "
           "non-structural mass centre, all the mass being NSM), read back exactly by brace nastran");
    deck_.bulk.files = deck_.files;
    return std::move(deck_);
  }

 private:
  void note(const std::string& text) { deck_.notes.push_back({CardSource{}, text}); }
  BulkData& bulk() { return deck_.bulk; }
  double mass(double v) const { return v / o_.wtmass; }
  ElementId next_element() { return ElementId{next_element_++}; }

  const Eigen::Matrix3d& frame(structure::NodeId id) const { return m_.nodes[m_.node_index(id, "export")].frame; }

  void grids() {
    std::vector<Eigen::Matrix3d> frames;
    for (const auto& n : m_.nodes) {
      const std::string w = "node " + std::to_string(n.id.value);
      if (n.id.value <= 0) throw ArgumentError(w + ": NASTRAN GRID ids must be > 0");
      Grid g;
      g.id = GridId{n.id.value};
      g.x = vec3(n.position);
      if (!is_identity(n.frame)) {
        if (!(n.frame.determinant() > 0.0))
          throw ArgumentError(w + ": its frame is left-handed (determinant " + num(n.frame.determinant()) +
                              "); a CORD2R displacement system is right-handed");
        auto it = std::find(frames.begin(), frames.end(), n.frame);
        if (it == frames.end()) {
          frames.push_back(n.frame);
          it = std::prev(frames.end());
          Cord2 c;
          c.id = CoordId{static_cast<int>(frames.size())};
          c.kind = CoordKind::kRectangular;
          c.a = {0.0, 0.0, 0.0};
          c.b = vec3(n.frame.col(2));
          c.c = vec3(n.frame.col(0));
          bulk().coords[c.id] = c;
        }
        g.cd = CoordId{static_cast<int>(it - frames.begin()) + 1};
      }
      bulk().grids[g.id] = g;
    }
  }

  void unit_material() {
    if (m_.beams.empty() && m_.rods.empty()) return;
    Mat1 u;
    u.id = kUnitMaterial;
    u.e = kUnitE;
    u.g = kUnitG;
    u.nu = kUnitE / (2.0 * kUnitG) - 1.0;
    u.e_given = u.g_given = true;
    bulk().mat1s[u.id] = u;
    next_material_ = 2;
  }

  // The orientation and offset fields common to CBAR and CBEAM.
  template <class Card>
  void place(Card& c, const structure::BeamElement& e) {
    c.ga = GridId{e.node_a.value};
    c.gb = GridId{e.node_b.value};
    const Eigen::Matrix3d& fa = frame(e.node_a);
    const Eigen::Matrix3d& fb = frame(e.node_b);
    const bool basic = !is_identity(fa);
    c.orientation.x = vec3(e.orientation);
    c.offt = basic ? "BGG" : "GGG";
    c.wa = vec3(is_identity(fa) ? e.offset_a : Eigen::Vector3d(fa.transpose() * e.offset_a));
    c.wb = vec3(is_identity(fb) ? e.offset_b : Eigen::Vector3d(fb.transpose() * e.offset_b));
  }

  void beams() {
    PropertyTable<std::array<double, 7>> pbars(next_property_);
    PropertyTable<std::vector<double>> pbeams(next_property_);
    for (const auto& e : m_.beams) {
      const std::string w = element_name(e.id.value);
      if (e.id.value <= 0) throw ArgumentError(w + ": NASTRAN element ids must be > 0");
      const structure::BeamProperties& p = e.properties;
      const bool cg = !is_zero(p.cg_y) || !is_zero(p.cg_z);
      if (cg && !o_.write_cg_offsets)
        throw ArgumentError(w +
                            ": a centre-of-gravity offset (cg_y, cg_z) is not representable: PBEAM M1/M2 "
                            "would carry it, but brace's NASTRAN translation does not read them "
                            "(ExportOptions::write_cg_offsets writes them for NASTRAN)");
      if (cg && (effective_degree(p.cg_y) > 1 || effective_degree(p.cg_z) > 1))
        throw ArgumentError(w +
                            ": the centre-of-gravity offset (cg_y, cg_z) is not linear in x/L; PBEAM M1/M2 "
                            "are given at ends A and B only");
      if (cg) ++n_cg_;
      if (!is_zero(p.rotary_yy) || !is_zero(p.rotary_zz))
        throw ArgumentError(w +
                            ": rotary inertia (rotary_yy, rotary_zz) is not representable: NASTRAN's "
                            "CBAR/CBEAM coupled mass has none");
      if (effective_degree(p.mass_inertia_cg) > 1)
        throw ArgumentError(w + ": the torsional mass inertia mass_inertia_cg has degree " +
                            std::to_string(effective_degree(p.mass_inertia_cg)) +
                            " in x/L; PBEAM NSI(A), NSI(B) carry only a linear one");
      if (e.formulation == structure::BeamFormulation::kExact) ++n_exact_;
      const double ea0 = p.EA(0.0);
      const double derived_polar = ea0 > 0.0 ? (p.EI_zz(0.0) + p.EI_yy(0.0)) / ea0 : 0.0;
      if (std::abs(p.polar_radius_sq - derived_polar) > 1e-12 * std::abs(derived_polar) || p.centroid_y != 0.0 ||
          p.centroid_z != 0.0)
        ++n_polar_;

      const Polynomial* section[] = {&p.EA, &p.EI_zz, &p.EI_yy, &p.EI_yz, &p.GJ, &p.mass};
      int degree = 0;
      for (const Polynomial* q : section) degree = std::max(degree, effective_degree(*q));
      // Station values in PBEAM order: A I1 I2 I12 J NSM.
      auto station = [&](double x) {
        return std::array<double, 6>{p.EA(x) / kUnitE,    p.EI_zz(x) / kUnitE, p.EI_yy(x) / kUnitE,
                                     p.EI_yz(x) / kUnitE, p.GJ(x) / kUnitG,    mass(p.mass(x))};
      };
      if (degree == 0 && is_zero(p.mass_inertia_cg) && !cg) {
        const auto s = station(0.0);
        const std::array<double, 7> key{s[0], s[1], s[2], s[3], s[4], s[5], 0.0};
        const auto [pid, fresh] = pbars.id(key);
        if (fresh) {
          Pbar b;
          b.id = pid;
          b.mid = kUnitMaterial;
          b.a = s[0];
          b.i1 = s[1];
          b.i2 = s[2];
          b.i12 = s[3];
          b.j = s[4];
          b.nsm = s[5];
          bulk().pbars[pid] = b;
        }
        Cbar c;
        c.id = ElementId{e.id.value};
        c.pid = pid;
        place(c, e);
        bulk().cbars[c.id] = c;
        continue;
      }
      const int n = std::max(2, degree + 1);
      if (n > kMaxStations)
        throw ArgumentError(w + ": a property polynomial of degree " + std::to_string(degree) + " needs " +
                            std::to_string(n) + " PBEAM stations; NASTRAN allows at most " +
                            std::to_string(kMaxStations) + " (ends A and B and 9 intermediate)");
      Pbeam b;
      b.mid = kUnitMaterial;
      // K1 = K2 = 0: no transverse shear flexibility (QRG PBEAM), as brace's beams; PBAR's
      // blank K1/K2 mean the same.
      b.k1 = b.k2 = 0.0;
      std::vector<double> key;
      for (int i = 0; i < n; ++i) {
        // x/L = i / (n - 1), with the ends exactly 0 and 1.
        const double x = i == n - 1 ? 1.0 : static_cast<double>(i) / (n - 1);
        const auto s = station(x);
        BeamStation st;
        st.x_over_l = x;
        st.a = s[0];
        st.i1 = s[1];
        st.i2 = s[2];
        st.i12 = s[3];
        st.j = s[4];
        st.nsm = s[5];
        b.stations.push_back(st);
        key.push_back(x);
        key.insert(key.end(), s.begin(), s.end());
      }
      b.nsi_a = mass(p.mass_inertia_cg(0.0));
      b.nsi_b = mass(p.mass_inertia_cg(1.0));
      if (cg) {
        b.m1a = p.cg_y(0.0);
        b.m1b = p.cg_y(1.0);
        b.m2a = p.cg_z(0.0);
        b.m2b = p.cg_z(1.0);
      }
      key.insert(key.end(), {b.nsi_a, b.nsi_b, b.m1a, b.m1b, b.m2a, b.m2b});
      const auto [pid, fresh] = pbeams.id(key);
      if (fresh) {
        b.id = pid;
        bulk().pbeams[pid] = b;
      }
      Cbeam c;
      c.id = ElementId{e.id.value};
      c.pid = pid;
      place(c, e);
      bulk().cbeams[c.id] = c;
    }
  }

  void rods() {
    PropertyTable<std::array<double, 3>> prods(next_property_);
    for (const auto& r : m_.rods) {
      if (r.id.value <= 0) throw ArgumentError(element_name(r.id.value) + ": NASTRAN element ids must be > 0");
      const std::array<double, 3> key{r.axial_stiffness / kUnitE, r.torsional_stiffness / kUnitG,
                                      mass(r.mass_per_length)};
      const auto [pid, fresh] = prods.id(key);
      if (fresh) {
        Prod p;
        p.id = pid;
        p.mid = kUnitMaterial;
        p.a = key[0];
        p.j = key[1];
        p.nsm = key[2];
        bulk().prods[pid] = p;
      }
      Crod c;
      c.id = ElementId{r.id.value};
      c.pid = pid;
      c.g1 = GridId{r.node_a.value};
      c.g2 = GridId{r.node_b.value};
      bulk().crods[c.id] = c;
    }
  }

  // The MAT1 and PSHELL fields of a homogeneous isotropic section, checked by rebuilding it.
  struct ShellFields {
    structure::IsotropicMaterial material;
    double t = 0.0;
    structure::HomogeneousShellOptions options;
  };

  ShellFields shell_fields(const structure::ShellElement& e) const {
    const std::string fail = element_name(e.id.value) + ": shell section not representable as PSHELL/MAT1";
    const structure::ShellSection& s = e.section;
    if (!(s.thickness > 0.0) || !(s.a(0, 0) > 0.0) || !(s.shear(0, 0) > 0.0) || !(s.d(0, 0) > 0.0))
      throw ArgumentError(fail + " (thickness, A_11, D_11 and A_s must be > 0)");
    const auto f = structure::recover_homogeneous_section(s, 1e-12);
    if (!f)
      throw ArgumentError(fail +
                          " (not the section of one isotropic material: A, B, D, A_s and the mass terms "
                          "must be those of homogeneous_section)");
    return {f->material, f->thickness, f->options};
  }

  void shells() {
    PropertyTable<std::array<double, 8>> pshells(next_property_);
    std::map<std::array<double, 4>, MaterialId> materials;
    const structure::ShellElement defaults;
    int n_drill = 0, n_form = 0;
    const auto deck_form = o_.coupled_mass ? structure::ShellMassForm::kConsistent : structure::ShellMassForm::kLumped;
    for (const auto& e : m_.shells) {
      if (e.id.value <= 0) throw ArgumentError(element_name(e.id.value) + ": NASTRAN element ids must be > 0");
      const ShellFields f = shell_fields(e);
      const std::array<double, 4> mkey{f.material.youngs_modulus, f.material.shear_modulus, f.material.poisson_ratio,
                                       mass(f.material.density)};
      auto mit = materials.find(mkey);
      if (mit == materials.end()) {
        Mat1 m;
        m.id = MaterialId{next_material_++};
        m.e = mkey[0];
        m.g = mkey[1];
        m.nu = mkey[2];
        m.rho = mkey[3];
        m.e_given = m.g_given = m.nu_given = true;
        bulk().mat1s[m.id] = m;
        mit = materials.emplace(mkey, m.id).first;
      }
      const std::array<double, 8> pkey{static_cast<double>(mit->second.value),
                                       f.t,
                                       f.options.bending_ratio,
                                       f.options.shear_ratio,
                                       mass(f.options.non_structural_mass),
                                       0,
                                       0,
                                       0};
      const auto [pid, fresh] = pshells.id(pkey);
      if (fresh) {
        Pshell p;
        p.id = pid;
        p.mid1 = p.mid2 = p.mid3 = mit->second;
        p.t = f.t;
        p.bending_ratio = f.options.bending_ratio;
        p.ts_over_t = f.options.shear_ratio;
        p.nsm = pkey[4];
        bulk().pshells[pid] = p;
      }
      if (e.drilling_factor != defaults.drilling_factor || e.warp_tolerance != defaults.warp_tolerance) ++n_drill;
      if (e.mass_form != deck_form) ++n_form;
      if (e.n_nodes() == 4) {
        Cquad4 c;
        c.id = ElementId{e.id.value};
        c.pid = pid;
        for (int i = 0; i < 4; ++i) c.g[i] = GridId{e.nodes[i].value};
        c.zoffs = e.offset;
        if (e.material_angle != 0.0) c.theta = e.material_angle * 180.0 / 3.14159265358979323846;
        bulk().cquad4s[c.id] = c;
      } else {
        Ctria3 c;
        c.id = ElementId{e.id.value};
        c.pid = pid;
        for (int i = 0; i < 3; ++i) c.g[i] = GridId{e.nodes[i].value};
        c.zoffs = e.offset;
        if (e.material_angle != 0.0) c.theta = e.material_angle * 180.0 / 3.14159265358979323846;
        bulk().ctria3s[c.id] = c;
      }
    }
    if (n_drill > 0)
      note(std::to_string(n_drill) +
           " shell element(s) have a drilling factor or warp tolerance other than the "
           "defaults; the deck has no field for them (they read back as the defaults)");
    if (n_form > 0)
      note(std::to_string(n_form) +
           " shell element(s) have a mass form other than the deck's (PARAM COUPMASS); "
           "they read back with the deck's");
  }

  void masses_springs_links() {
    for (const auto& pm : m_.point_masses) {
      const Eigen::Matrix3d& j = pm.inertia;
      const double scale = j.cwiseAbs().maxCoeff();
      if ((j - j.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
        throw ArgumentError("point mass at node " + std::to_string(pm.node.value) +
                            ": its inertia matrix is not symmetric (CONM2 holds a symmetric one)");
      Conm2 c;
      c.id = next_element();
      c.grid = GridId{pm.node.value};
      c.cid = 0;
      c.mass = mass(pm.mass);
      c.x = vec3(pm.offset);
      c.inertia = {mass(j(0, 0)), mass(-j(1, 0)), mass(j(1, 1)), mass(-j(2, 0)), mass(-j(2, 1)), mass(j(2, 2))};
      bulk().conm2s[c.id] = c;
    }
    for (const auto& s : m_.scalar_masses) {
      Cmass2 c;
      c.id = next_element();
      c.mass = mass(s.value);
      c.g1 = GridId{s.node.value};
      c.c1 = std::to_string(s.component + 1);
      bulk().cmass2s[c.id] = c;
    }
    for (const auto& s : m_.springs) {
      Celas2 c;
      c.id = next_element();
      c.k = s.stiffness;
      c.g1 = GridId{s.node_1.value};
      c.c1 = std::to_string(s.component_1 + 1);
      if (s.node_2.value != 0) {
        c.g2 = GridId{s.node_2.value};
        c.c2 = std::to_string(s.component_2 + 1);
      }
      bulk().celas2s[c.id] = c;
    }
    for (const auto& l : m_.rigid_links) {
      Rbe2 r;
      r.id = next_element();
      r.gn = GridId{l.independent.value};
      r.cm = structure::to_string(l.dofs);
      for (const auto& d : l.dependent) r.gm.push_back(GridId{d.value});
      bulk().rbe2s[r.id] = r;
    }
  }

  void supports() {
    std::map<std::string, std::set<int>> by_dofs;
    for (const auto& s : m_.supports) {
      const std::string d = structure::to_string(s.dofs);
      if (!d.empty()) by_dofs[d].insert(s.node.value);
    }
    for (const auto& [d, nodes] : by_dofs) {
      Spc1 s;
      s.sid = kSpcSet;
      s.c = d;
      for (int n : nodes) s.grids.push_back(GridId{n});
      bulk().spc1s.push_back(s);
    }
  }

  void command(const std::string& name, const std::string& value) {
    deck_.case_control.defaults.commands[name] = CaseCommand{name, "", value, CardSource{}};
  }

  void param(const std::string& name, const std::string& value) {
    Param p;
    p.name = name;
    p.value = value;
    bulk().params[name] = p;
  }

  void control() {
    deck_.has_executive = true;
    ExecutiveControl& e = deck_.executive;
    e.sol = std::to_string(o_.sol);
    e.sol_number = o_.sol;
    std::string title = o_.title.empty() ? m_.name : o_.title;
    std::replace(title.begin(), title.end(), '$', ' ');
    if (title.size() > 64) title.resize(64);
    if (!title.empty()) command("TITLE", title);
    if (!bulk().spc1s.empty()) command("SPC", std::to_string(kSpcSet.value));
    command("METHOD", std::to_string(kEigrlSet.value));
    Eigrl r;
    r.sid = kEigrlSet;
    r.nd = o_.n_modes;
    bulk().eigrls[r.sid] = r;
    if (o_.coupled_mass) param("COUPMASS", "1");
    if (o_.wtmass != 1.0) param("WTMASS", format_real(o_.wtmass, 16, 17));
    if (o_.sol == 145)
      note(
          "SOL 145: only the structural part is written; the aerodynamic cards (AERO, CAERO1, PAERO1, SPLINE1/2, "
          "SET1, MKAERO1, FLFACT, FLUTTER) and case control FMETHOD must be added");
  }

  structure::Model m_;  // a copy: reindexed for the node lookups
  const ExportOptions& o_;
  Deck deck_;
  int max_element_ = 0, next_element_ = 1;
  int next_property_ = 1, next_material_ = 1;
  int n_exact_ = 0, n_polar_ = 0, n_cg_ = 0;
};

// ---------------------------------------------------------------- aerodynamics

std::string spline_name(const std::string& kind, std::size_t i, const std::string& name) {
  return kind + " " + std::to_string(i + 1) + (name.empty() ? std::string() : " '" + name + "'");
}

bool flat(const geometry::Camber& c) {
  for (int i = 0; i <= 20; ++i)
    if (c.slope(i / 20.0) != 0.0) return false;
  return true;
}

// A spacing as NSPAN/NCHORD (uniform) or an AEFACT of its points.
void spacing_fields(const geometry::Spacing& s, int& n, SetId& list, BulkData& bulk, int& next_aefact) {
  if (s.kind == geometry::Spacing::Kind::kUniform) {
    n = s.n;
    return;
  }
  Aefact a;
  a.sid = SetId{next_aefact++};
  a.values = s.points();
  bulk.aefacts[a.sid] = a;
  list = a.sid;
  n = 0;
}

void add_aero(Deck& deck, const AeroExport& in) {
  if (!(in.reference_chord > 0.0))
    throw ArgumentError("AeroExport::reference_chord = " + num(in.reference_chord) + ": must be > 0");
  if (!(in.reference_density > 0.0))
    throw ArgumentError("AeroExport::reference_density = " + num(in.reference_density) + ": must be > 0");
  const geometry::Mesh mesh = geometry::build_mesh(in.surfaces, in.symmetry);
  BulkData& b = deck.bulk;
  Aero aero;
  aero.refc = in.reference_chord;
  aero.rhoref = in.reference_density;
  aero.symxz = in.symmetry == geometry::Symmetry::kSymmetric       ? 1
               : in.symmetry == geometry::Symmetry::kAntisymmetric ? -1
                                                                   : 0;
  b.aero = aero;
  int next_property = 1;
  for (const auto& [id, p] : b.pbars) next_property = std::max(next_property, id.value + 1);
  for (const auto& [id, p] : b.pbeams) next_property = std::max(next_property, id.value + 1);
  for (const auto& [id, p] : b.prods) next_property = std::max(next_property, id.value + 1);
  for (const auto& [id, p] : b.pshells) next_property = std::max(next_property, id.value + 1);
  int next_coord = 1;
  for (const auto& [id, c] : b.coords) next_coord = std::max(next_coord, id.value + 1);
  int next_aefact = 201, next_set = 101;

  // Panels: one CAERO1 per bay; box of each mesh panel (surface, bay strip, chordwise).
  struct Bay {
    AeroId id;
    int nchord = 0, nstrip = 0;
  };
  std::vector<std::vector<Bay>> bays(in.surfaces.size());
  int next_caero = 1000;
  int n_shaped = 0, n_controls = 0;
  for (std::size_t s = 0; s < in.surfaces.size(); ++s) {
    const geometry::LiftingSurface& ls = in.surfaces[s];
    for (const auto& sec : ls.sections)
      if (sec.incidence != 0.0 || !flat(sec.camber)) ++n_shaped;
    n_controls += static_cast<int>(ls.controls.size());
    const int nchord = static_cast<int>(ls.chordwise.points().size()) - 1;
    for (std::size_t k = 0; k + 1 < ls.sections.size(); ++k) {
      const int nstrip = static_cast<int>(ls.spanwise[k].points().size()) - 1;
      Paero1 pa;
      pa.id = PropertyId{next_property++};
      b.paero1s[pa.id] = pa;
      Caero1 c;
      c.id = AeroId{next_caero};
      c.pid = pa.id;
      c.igid = 1;
      c.p1 = vec3(ls.sections[k].leading_edge);
      c.x12 = ls.sections[k].chord;
      c.p4 = vec3(ls.sections[k + 1].leading_edge);
      c.x43 = ls.sections[k + 1].chord;
      spacing_fields(ls.spanwise[k], c.nspan, c.lspan, b, next_aefact);
      spacing_fields(ls.chordwise, c.nchord, c.lchord, b, next_aefact);
      b.caero1s[c.id] = c;
      bays[s].push_back({c.id, nchord, nstrip});
      next_caero += ((nchord * nstrip) / 1000 + 1) * 1000;
    }
  }
  if (n_shaped > 0)
    deck.notes.push_back(
        {CardSource{}, std::to_string(n_shaped) +
                           " section(s) have an incidence or camber: not written (CAERO1 boxes are "
                           "flat, W2GJ is not read); the deck's mesh has the same boxes with flat normals"});
  if (n_controls > 0)
    deck.notes.push_back({CardSource{}, std::to_string(n_controls) +
                                            " control surface(s) not written (AESURF is not read by brace's NASTRAN "
                                            "translation)"});
  // (CAERO1 index, box id) of each panel, in mesh order.
  std::vector<std::pair<AeroId, AeroId>> box_of_panel(mesh.panels.size());
  {
    std::vector<int> first_strip(in.surfaces.size(), -1);
    for (std::size_t p = 0; p < mesh.panels.size(); ++p) {
      const geometry::Panel& panel = mesh.panels[p];
      if (first_strip[panel.surface] < 0) first_strip[panel.surface] = panel.strip;
      int local = panel.strip - first_strip[panel.surface];
      std::size_t k = 0;
      while (local >= bays[panel.surface][k].nstrip) local -= bays[panel.surface][k++].nstrip;
      const Bay& bay = bays[panel.surface][k];
      box_of_panel[p] = {bay.id, AeroId{bay.id.value + local * bay.nchord + panel.chordwise}};
    }
  }
  auto box_range = [&](const std::vector<int>& panels, const std::string& what, AeroId& caero, AeroId& box1,
                       AeroId& box2) {
    if (panels.empty()) throw ArgumentError(what + ": no boxes");
    std::vector<int> boxes;
    for (int p : panels) {
      if (p < 0 || p >= mesh.n_panel())
        throw ArgumentError(what + ": panel index " + std::to_string(p) + " is outside the mesh (0.." +
                            std::to_string(mesh.n_panel() - 1) + ")");
      if (box_of_panel[p].first != box_of_panel[panels.front()].first)
        throw ArgumentError(what +
                            ": its boxes belong to more than one CAERO1 panel (surface bay); NASTRAN fits a "
                            "spline per CAERO1: split it");
      boxes.push_back(box_of_panel[p].second.value);
    }
    std::sort(boxes.begin(), boxes.end());
    for (std::size_t i = 1; i < boxes.size(); ++i)
      if (boxes[i] != boxes[i - 1] + 1)
        throw ArgumentError(what + ": its boxes are not one contiguous range BOX1..BOX2 of CAERO1 " +
                            std::to_string(box_of_panel[panels.front()].first.value));
    caero = box_of_panel[panels.front()].first;
    box1 = AeroId{boxes.front()};
    box2 = AeroId{boxes.back()};
  };
  auto set_of = [&](const std::vector<structure::NodeId>& nodes) {
    Set1 s;
    s.sid = SetId{next_set++};
    for (const auto& n : nodes) s.ids.push_back(n.value);
    b.set1s[s.sid] = s;
    return s.sid;
  };
  int next_spline = 1;
  for (std::size_t i = 0; i < in.surface_splines.size(); ++i) {
    const auto& sp = in.surface_splines[i];
    Spline1 c;
    c.id = AeroId{next_spline++};
    box_range(sp.panels, spline_name("surface spline", i, sp.name), c.caero, c.box1, c.box2);
    c.setg = set_of(sp.nodes);
    c.dz = sp.dz;
    b.spline1s[c.id] = c;
  }
  for (std::size_t i = 0; i < in.beam_splines.size(); ++i) {
    const auto& sp = in.beam_splines[i];
    const std::string what = spline_name("beam spline", i, sp.name);
    Spline2 c;
    c.id = AeroId{next_spline++};
    box_range(sp.panels, what, c.caero, c.box1, c.box2);
    c.setg = set_of(sp.nodes);
    c.dz = sp.dz;
    c.dtor = sp.dtor;
    if (sp.dthx >= 0.0) c.dthx = sp.dthx;
    if (sp.dthy >= 0.0) c.dthy = sp.dthy;
    // The axis is the y axis of CID: a right-handed frame (x, y = axis, z).
    if (!(sp.axis_direction.norm() > 0.0)) throw ArgumentError(what + ": the axis direction is zero");
    const Eigen::Vector3d y = sp.axis_direction.normalized();
    const Eigen::Vector3d helper = std::abs(y.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x = y.cross(helper).normalized();
    const Eigen::Vector3d z = x.cross(y);
    Cord2 cs;
    cs.id = CoordId{next_coord++};
    cs.a = vec3(sp.axis_point);
    cs.b = vec3(sp.axis_point + z);
    cs.c = vec3(sp.axis_point + x);
    b.coords[cs.id] = cs;
    c.cid = cs.id;
    b.spline2s[c.id] = c;
  }
  if (in.surface_splines.empty() && in.beam_splines.empty())
    deck.notes.push_back({CardSource{},
                          "no spline given: the deck connects no box to the structure (brace's "
                          "translation of the aerodynamics needs SPLINE1/SPLINE2)"});
  deck.notes.push_back({CardSource{},
                        "MKAERO1, FLFACT, FLUTTER and case control FMETHOD are not written: add the "
                        "flutter request (Machs, reduced frequencies, densities, velocities)"});
}

}  // namespace

void ExportOptions::validate() const {
  if (sol != 103 && sol != 145)
    throw ArgumentError("ExportOptions::sol = " + std::to_string(sol) +
                        ": must be 103 (normal modes) or 145 (flutter)");
  if (n_modes < 1) throw ArgumentError("ExportOptions::n_modes = " + std::to_string(n_modes) + ": must be >= 1");
  if (!(wtmass > 0.0) || !std::isfinite(wtmass))
    throw ArgumentError("ExportOptions::wtmass = " + num(wtmass) + ": must be a finite value > 0");
}

Deck to_deck(const structure::Model& model, const ExportOptions& options) { return Exporter(model, options).run(); }

Deck to_deck(const structure::Model& model, const AeroExport& aero, const ExportOptions& options) {
  Deck deck = Exporter(model, options).run();
  // The structure-only SOL 145 note does not apply: the aerodynamic part follows.
  std::erase_if(deck.notes, [](const Note& n) { return n.text.starts_with("SOL 145: only the structural part"); });
  add_aero(deck, aero);
  return deck;
}

}  // namespace brace::io::nastran
