// CalculiX deck writer, .dat eigenvalue reader and runner (see calculix.hpp for the mapping).
#include "brace/io/calculix/calculix.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <ostream>
#include <set>
#include <sstream>
#include <system_error>
#include <tuple>

#include "brace/core/error.hpp"
#include "brace/structure/material.hpp"
#include "brace/structure/shell.hpp"
#include "brace/core/text.hpp"

namespace brace::io {

namespace {

namespace fs = std::filesystem;
using structure::Model;

// Shortest of %.17g .. %.12g that fits CalculiX's 20-character real fields (ccx 2.20 refuses a
// card with a longer number: "*ERROR reading *NODE", measured).
std::string num(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[40];
  for (int digits = 17; digits >= 12; --digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strlen(buf) <= 20) break;
  }
  return buf;
}

// E, nu, rho, t of a homogeneous isotropic shell section, checked by rebuilding it.
struct ShellKey {
  double e = 0, nu = 0, g = 0, rho = 0, t = 0, offset = 0;
  auto operator<=>(const ShellKey&) const = default;
  // G is not E / 2(1 + nu): written as engineering constants in the element's material axes
  [[nodiscard]] bool independent_g() const { return std::abs(g * 2.0 * (1.0 + nu) - e) > 1e-10 * e; }
};

ShellKey shell_key(const structure::ShellElement& el) {
  const std::string fail = "shell element " + std::to_string(el.id.value) + ": not a homogeneous one-material section";
  const structure::ShellSection& s = el.section;
  if (!(s.thickness > 0.0) || !(s.a(0, 0) > 0.0) || !(s.d(0, 0) > 0.0))
    throw ArgumentError(fail + " (thickness, A_11 and D_11 must be > 0)");
  constexpr double kTol = 1e-10;
  const auto f = structure::recover_homogeneous_section(s, kTol);
  const bool plain = f && std::abs(f->options.bending_ratio - 1.0) <= kTol &&
                     std::abs(f->options.shear_ratio - 5.0 / 6.0) <= kTol && f->options.non_structural_mass == 0.0;
  if (!plain)
    throw ArgumentError(fail +
                        " (A, B, D, A_s and the mass terms must be those of homogeneous_section of one material with "
                        "E, G, nu (MAT1), bending ratio 1, shear ratio 5/6 and no non-structural mass)");
  ShellKey k;
  k.t = f->thickness;
  k.nu = f->material.poisson_ratio;
  k.e = f->material.youngs_modulus;
  k.g = f->material.shear_modulus;
  if (k.independent_g() && !(k.nu > -1.0 && k.nu < 0.5))
    throw ArgumentError(fail + " (with G independent of E and nu, nu = " + num(k.nu) +
                        " must lie in (-1, 0.5) for the 3-D engineering constants of CalculiX's expanded shell)");
  k.rho = f->material.density;
  k.offset = el.offset;
  if (el.mass_form != structure::ShellMassForm::kConsistent)
    throw ArgumentError("shell element " + std::to_string(el.id.value) +
                        ": lumped mass is not exported (CalculiX's frequency step uses the consistent mass)");
  return k;
}

bool same_poly(const Polynomial& p, double value, double tol) {
  const auto& c = p.coefficients();
  const double scale = std::max(std::abs(value), 1e-300);
  if (c.empty()) return value == 0.0;
  if (std::abs(c[0] - value) > tol * scale) return false;
  for (std::size_t i = 1; i < c.size(); ++i)
    if (std::abs(c[i]) > tol * scale) return false;
  return true;
}

void check_beam(const structure::BeamElement& b, const CalculixBeamSection& s) {
  const std::string what = "beam element " + std::to_string(b.id.value);
  const structure::BeamProperties r = rectangle_beam_properties(s);
  const structure::BeamProperties& p = b.properties;
  constexpr double kTol = 1e-9;
  const double ei = std::max(r.EI_yy(0.0), r.EI_zz(0.0));
  const auto mismatch = [&](const char* name) {
    return ArgumentError(what + ": " + name + " is not that of its CalculiX rectangle section (" + num(s.width) +
                         " x " + num(s.height) + " m, rectangle_beam_properties; uniform, to 1e-9)");
  };
  if (!same_poly(p.EA, r.EA(0.0), kTol)) throw mismatch("EA");
  if (!same_poly(p.EI_yy, r.EI_yy(0.0), kTol)) throw mismatch("EI_yy");
  if (!same_poly(p.EI_zz, r.EI_zz(0.0), kTol)) throw mismatch("EI_zz");
  if (p.EI_yz.max_abs_coefficient() > kTol * ei) throw mismatch("EI_yz");
  if (!same_poly(p.mass, r.mass(0.0), kTol)) throw mismatch("mass per length");
  if (!p.cg_y.is_zero() || !p.cg_z.is_zero())
    throw ArgumentError(what + ": a centre-of-gravity offset is not exported (SECTION=RECT)");
  if (b.offset_a != Eigen::Vector3d::Zero() || b.offset_b != Eigen::Vector3d::Zero())
    throw ArgumentError(what + ": end offsets are not exported");
}

bool is_identity(const Eigen::Matrix3d& m) { return (m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-14; }

// Contiguous runs [first, last] (1-based) of a DOF set.
std::vector<std::pair<int, int>> runs(const structure::DofSet& d) {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < 6; ++i) {
    if (!d[i]) continue;
    if (!out.empty() && out.back().second == i)
      out.back().second = i + 1;
    else
      out.emplace_back(i + 1, i + 1);
  }
  return out;
}

std::string trim(const std::string& s) { return std::string(brace::trim(s)); }

bool parse_int(const std::string& tok, int& v) {
  if (tok.empty()) return false;
  char* end = nullptr;
  const long x = std::strtol(tok.c_str(), &end, 10);
  if (*end != '\0') return false;
  v = static_cast<int>(x);
  return true;
}

bool parse_double(const std::string& tok, double& v) {
  if (tok.empty()) return false;
  char* end = nullptr;
  v = std::strtod(tok.c_str(), &end);
  return *end == '\0' && std::isfinite(v);
}


// The executable as a path, or empty when not found.
fs::path find_executable(const std::string& name) {
  const auto runnable = [](const fs::path& p) {
    std::error_code ec;
    const auto st = fs::status(p, ec);
    if (ec || !fs::is_regular_file(st)) return false;
    return (st.permissions() & (fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec)) !=
           fs::perms::none;
  };
  if (name.find('/') != std::string::npos) return runnable(name) ? fs::path(name) : fs::path();
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / name;
    if (runnable(p)) return p;
  }
  return {};
}

}  // namespace

structure::BeamProperties rectangle_beam_properties(const CalculixBeamSection& s) {
  if (!(s.width > 0.0) || !(s.height > 0.0))
    throw ArgumentError("CalculiX beam section: width " + num(s.width) + " and height " + num(s.height) +
                        " must be > 0");
  const structure::PlaneStressMaterial m = structure::plane_stress(s.material);  // validates E, G, nu
  const double e = s.material.youngs_modulus > 0.0 ? s.material.youngs_modulus
                                                   : 2.0 * s.material.shear_modulus * (1.0 + s.material.poisson_ratio);
  const double g =
      s.material.shear_modulus > 0.0 ? s.material.shear_modulus : e / (2.0 * (1.0 + s.material.poisson_ratio));
  const double rho = m.density;
  const double b = s.width, h = s.height;
  const double area = b * h, i_yy = b * h * h * h / 12.0, i_zz = h * b * b * b / 12.0;
  // Saint-Venant torsion constant (Timoshenko & Goodier Eq. 168), long side a, short side c
  const double a = std::max(b, h), c = std::min(b, h);
  double sum = 0.0;
  for (int n = 1; n < 200; n += 2) sum += std::tanh(n * std::numbers::pi * a / (2.0 * c)) / std::pow(n, 5);
  const double j = a * c * c * c / 3.0 * (1.0 - 192.0 * c / (std::pow(std::numbers::pi, 5) * a) * sum);
  structure::BeamProperties p;
  p.EA = Polynomial{e * area};
  p.GJ = Polynomial{g * j};
  p.EI_yy = Polynomial{e * i_yy};
  p.EI_zz = Polynomial{e * i_zz};
  p.EI_yz = Polynomial{0.0};
  p.mass = Polynomial{rho * area};
  p.mass_inertia_cg = Polynomial{rho * (i_yy + i_zz)};
  p.rotary_yy = Polynomial{rho * i_yy};
  p.rotary_zz = Polynomial{rho * i_zz};
  p.polar_radius_sq = (i_yy + i_zz) / area;
  return p;
}

void CalculixOptions::validate() const {
  if (n_modes < 1) throw ArgumentError("CalculixOptions::n_modes = " + std::to_string(n_modes) + " must be >= 1");
  if (n_threads < 1) throw ArgumentError("CalculixOptions::n_threads = " + std::to_string(n_threads) + " must be >= 1");
  if (job_name.empty() || job_name.find_first_of("/ \t'\"") != std::string::npos)
    throw ArgumentError("CalculixOptions::job_name '" + job_name +
                        "' must be a non-empty name without '/', quotes or blanks");
  if (executable.empty()) throw ArgumentError("CalculixOptions::executable must not be empty");
  for (const auto& [id, a] : rod_areas)
    if (!(a > 0.0))
      throw ArgumentError("CalculixOptions::rod_areas[" + std::to_string(id) + "] = " + num(a) + " must be > 0");
}

void write_calculix_input(std::ostream& out, const Model& model, const CalculixOptions& options) {
  options.validate();
  model.validate();
  if (!model.scalar_masses.empty())
    throw ArgumentError("CalculiX export: scalar masses are not exported (" +
                        std::to_string(model.scalar_masses.size()) + " in the model)");
  if (!model.springs.empty())
    throw ArgumentError("CalculiX export: springs are not exported (" + std::to_string(model.springs.size()) +
                        " in the model)");

  // Which nodes carry rotational DOFs in CalculiX (shells, beams) and which are used at all.
  std::set<int> used, rotational;
  for (const auto& s : model.shells)
    for (int i = 0; i < s.n_nodes(); ++i) used.insert(s.nodes[i].value), rotational.insert(s.nodes[i].value);
  std::set<int> beam_nodes;
  for (const auto& b : model.beams) {
    beam_nodes.insert(b.node_a.value), beam_nodes.insert(b.node_b.value);
    used.insert(b.node_a.value), used.insert(b.node_b.value);
    rotational.insert(b.node_a.value), rotational.insert(b.node_b.value);
  }
  for (const auto& r : model.rods) used.insert(r.node_a.value), used.insert(r.node_b.value);
  const auto position = [&](structure::NodeId id, const char* what) -> const Eigen::Vector3d& {
    return model.nodes[model.node_index(id, what)].position;
  };

  // Point masses -> MASS elements: translational mass only (ccx 2.20 does not read *ROTARY
  // INERTIA: measured, "card image cannot be interpreted"), at the node.
  for (const auto& pm : model.point_masses) {
    const std::string what = "point mass at node " + std::to_string(pm.node.value);
    if (pm.offset != Eigen::Vector3d::Zero())
      throw ArgumentError(what +
                          ": an offset centre of gravity is not exported (CalculiX's MASS element sits at its node)");
    if (pm.inertia.cwiseAbs().maxCoeff() != 0.0)
      throw ArgumentError(what +
                          ": rotary inertia is not exported (CalculiX 2.20 MASS elements carry translational "
                          "mass only; *ROTARY INERTIA is not read)");
    if (!(pm.mass > 0.0)) throw ArgumentError(what + ": mass " + num(pm.mass) + " must be > 0");
    (void)position(pm.node, "point mass");
    used.insert(pm.node.value);
  }

  // Rigid links -> *RIGID BODY (all six DOFs only), REF NODE = the independent node, ROT NODE =
  // a new node that carries the rigid rotation as its translations.
  std::set<int> in_link;
  for (std::size_t l = 0; l < model.rigid_links.size(); ++l) {
    const auto& link = model.rigid_links[l];
    const std::string what =
        "rigid link " + std::to_string(l + 1) + " (independent node " + std::to_string(link.independent.value) + ")";
    if (!(link.dofs[0] && link.dofs[1] && link.dofs[2] && link.dofs[3] && link.dofs[4] && link.dofs[5]))
      throw ArgumentError(what + ": only links of all six DOFs are exported (*RIGID BODY); DOFs " +
                          structure::to_string(link.dofs) + " have no CalculiX counterpart");
    std::vector<int> ids{link.independent.value};
    for (const auto& d : link.dependent) ids.push_back(d.value);
    std::vector<Eigen::Vector3d> p;
    for (int id : ids) {
      if (beam_nodes.contains(id) || (id == link.independent.value && rotational.contains(id)))
        throw ArgumentError(what + ": node " + std::to_string(id) + " belongs to a " +
                            (beam_nodes.contains(id) ? "beam" : "shell") +
                            ": *RIGID BODY ties only the translations of an expanded element's node (ccx 2.20; "
                            "measured: a beam hanging from a rigid body is hinged) and the rotations the link fixes "
                            "would be free");
      if (!in_link.insert(id).second)
        throw ArgumentError(what + ": node " + std::to_string(id) + " is in another rigid link");
      p.push_back(position(structure::NodeId{id}, "rigid link"));
    }
    // The nodes must span a plane: rotation about a line through all of them is not determined
    // by their translations.
    std::size_t a = 0, b = 0;
    double size = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if ((p[i] - p[j]).norm() > size) size = (p[i] - p[j]).norm(), a = i, b = j;
    double off = 0.0;
    if (size > 0.0) {
      const Eigen::Vector3d u = (p[a] - p[b]) / size;
      for (const auto& q : p) off = std::max(off, (q - p[b] - (q - p[b]).dot(u) * u).norm());
    }
    if (!(off > 1e-6 * size))
      throw ArgumentError(what +
                          ": its nodes are collinear (or coincide), so their translations do not fix the "
                          "rotation about that line; CalculiX has no rotational DOF at a rod or free node");
    for (int id : ids) used.insert(id);
  }

  // Check everything before writing anything.
  std::map<ShellKey, std::vector<const structure::ShellElement*>> shell_groups;
  for (const auto& s : model.shells) shell_groups[shell_key(s)].push_back(&s);
  for (const auto& b : model.beams) {
    const auto it = options.beam_sections.find(b.id.value);
    if (it == options.beam_sections.end())
      throw ArgumentError("beam element " + std::to_string(b.id.value) +
                          ": no CalculixOptions::beam_sections entry (B31 needs its solid rectangle)");
    check_beam(b, it->second);
  }
  for (const auto& r : model.rods) {
    const std::string what = "rod element " + std::to_string(r.id.value);
    if (!options.rod_areas.contains(r.id.value))
      throw ArgumentError(what + ": no CalculixOptions::rod_areas entry (T3D2 needs its area)");
    if (r.torsional_stiffness > 0.0)
      throw ArgumentError(what + ": GJ = " + num(r.torsional_stiffness) +
                          " > 0 is not representable by T3D2 (no torsion)");
  }
  std::map<int, int> rot_node;  // independent node of a rigid link -> its ROT NODE
  {
    int next = 0;
    for (const auto& n : model.nodes) next = std::max(next, n.id.value);
    for (const auto& link : model.rigid_links) rot_node[link.independent.value] = ++next;
  }
  for (const auto& sp : model.supports) {
    const int id = sp.node.value;
    if (!used.contains(id)) continue;
    if (in_link.contains(id) && !rot_node.contains(id))
      throw ArgumentError("support of node " + std::to_string(id) +
                          ": a dependent node of a rigid link cannot be supported in the deck (support its "
                          "independent node)");
    const auto& nd = model.nodes[model.node_index(sp.node, "support")];
    const auto& d = sp.dofs;
    const bool t_all = d[0] && d[1] && d[2], t_none = !d[0] && !d[1] && !d[2];
    const bool r_all = d[3] && d[4] && d[5], r_none = !d[3] && !d[4] && !d[5];
    if (!is_identity(nd.frame) && !((t_all || t_none) && (r_all || r_none)))
      throw ArgumentError("support of node " + std::to_string(id) + ": DOFs " + structure::to_string(d) +
                          " in a node frame other than the global one (only 123, 456 or 123456 are frame-invariant)");
  }

  const auto old_flags = out.flags();
  out << "*HEADING\n"
      << (options.heading.empty() ? (model.name.empty() ? "brace model" : model.name) : options.heading)
      << "\n** written by brace (io/calculix/calculix.hpp): SI units [m, kg, s, N]\n";
  out << "*NODE, NSET=NALL\n";
  for (const auto& n : model.nodes)
    if (used.contains(n.id.value))
      out << n.id.value << ", " << num(n.position[0]) << ", " << num(n.position[1]) << ", " << num(n.position[2])
          << "\n";
  for (const auto& [independent, rot] : rot_node) {  // ROT NODEs at their reference node
    const Eigen::Vector3d& q = position(structure::NodeId{independent}, "rigid link");
    out << rot << ", " << num(q[0]) << ", " << num(q[1]) << ", " << num(q[2]) << "\n";
  }

  const std::string quad = options.quad_element == CalculixQuad::kS4 ? "S4" : "S4R";
  int i_group = 0;
  std::vector<std::string> sections;
  for (const auto& [key, elements] : shell_groups) {
    ++i_group;
    const std::string elset = "SHELL" + std::to_string(i_group), mat = "MSHELL" + std::to_string(i_group);
    for (int n_nodes : {4, 3}) {
      bool header = false;
      for (const auto* e : elements) {
        if (e->n_nodes() != n_nodes) continue;
        if (!header) out << "*ELEMENT, TYPE=" << (n_nodes == 4 ? quad : "S3") << ", ELSET=" << elset << "\n";
        header = true;
        out << e->id.value;
        for (int i = 0; i < n_nodes; ++i) out << ", " << e->nodes[i].value;
        out << "\n";
      }
    }
    std::ostringstream s;
    s << "*MATERIAL, NAME=" << mat << "\n";
    if (!key.independent_g()) {
      s << "*ELASTIC\n" << num(key.e) << ", " << num(key.nu) << "\n";
    } else {
      // E1 = E2 = E3 = E, nu12 = nu13 = nu23 = nu, G12 = G13 = G23 = G: brace's plane-stress law
      // (Q66 = G) and transverse shear (G) in the material axes; the through-thickness values
      // are those of the same law (exact for nu = 0, where plane stress and 3-D coincide).
      s << "*ELASTIC, TYPE=ENGINEERING CONSTANTS\n"
        << num(key.e) << ", " << num(key.e) << ", " << num(key.e) << ", " << num(key.nu) << ", " << num(key.nu) << ", "
        << num(key.nu) << ", " << num(key.g) << ", " << num(key.g) << ",\n"
        << num(key.g) << "\n";
    }
    s << "*DENSITY\n" << num(key.rho) << "\n";
    const auto section_card = [&](const std::string& set, const std::string& orientation) {
      s << "*SHELL SECTION, ELSET=" << set << ", MATERIAL=" << mat;
      if (!orientation.empty()) s << ", ORIENTATION=" << orientation;
      if (key.offset != 0.0) s << ", OFFSET=" << num(key.offset / key.t);
      s << "\n" << num(key.t) << "\n";
    };
    if (!key.independent_g()) {
      section_card(elset, "");
    } else {
      // The law is not invariant under rotation about the normal (G != E / 2(1 + nu)): one
      // *ORIENTATION per element, its material axes (structure::shell_geometry's x = the G1 -> G2
      // edge projected, turned by material_angle about the normal).
      for (const auto* e : elements) {
        std::array<Eigen::Vector3d, 4> q;
        for (int i = 0; i < e->n_nodes(); ++i) q[i] = position(e->nodes[i], "shell");
        const structure::ShellGeometry g = structure::shell_geometry(
            q, e->n_nodes(), std::numeric_limits<double>::infinity(), "shell element " + std::to_string(e->id.value));
        const Eigen::Vector3d ex = g.rotation.row(0).transpose(), ey = g.rotation.row(1).transpose();
        const double c = std::cos(e->material_angle), sn = std::sin(e->material_angle);
        const Eigen::Vector3d a = c * ex + sn * ey, b = -sn * ex + c * ey;
        const std::string id = std::to_string(e->id.value);
        s << "*ELSET, ELSET=SO" << id << "\n"
          << id << "\n*ORIENTATION, NAME=OR" << id << "\n"
          << num(a[0]) << ", " << num(a[1]) << ", " << num(a[2]) << ", " << num(b[0]) << ", " << num(b[1]) << ", "
          << num(b[2]) << "\n";
        section_card("SO" + id, "OR" + id);
      }
    }
    sections.push_back(s.str());
  }
  // Beams with the same material, rectangle and direction 1 share one *BEAM SECTION.
  std::map<std::array<double, 8>, std::vector<const structure::BeamElement*>> beam_groups;
  for (const auto& b : model.beams) {
    const CalculixBeamSection& sec = options.beam_sections.at(b.id.value);
    const auto& pa = model.nodes[model.node_index(b.node_a, "beam")].position;
    const auto& pb = model.nodes[model.node_index(b.node_b, "beam")].position;
    const Eigen::Vector3d n1 = structure::element_rotation(pa, pb, b.orientation).row(1).transpose();
    const structure::PlaneStressMaterial pm = structure::plane_stress(sec.material);
    const double nu = pm.q(0, 1) / pm.q(0, 0), e = pm.q(0, 0) * (1.0 - nu * nu);
    beam_groups[{e, nu, pm.density, sec.width, sec.height, n1[0], n1[1], n1[2]}].push_back(&b);
  }
  int i_beam = 0;
  for (const auto& [k, beams] : beam_groups) {
    ++i_beam;
    const std::string elset = "BEAM" + std::to_string(i_beam), mat = "MBEAM" + std::to_string(i_beam);
    out << "*ELEMENT, TYPE=B31, ELSET=" << elset << "\n";
    for (const auto* b : beams) out << b->id.value << ", " << b->node_a.value << ", " << b->node_b.value << "\n";
    std::ostringstream s;
    s << "*MATERIAL, NAME=" << mat << "\n*ELASTIC\n"
      << num(k[0]) << ", " << num(k[1]) << "\n*DENSITY\n"
      << num(k[2]) << "\n*BEAM SECTION, ELSET=" << elset << ", MATERIAL=" << mat << ", SECTION=RECT\n"
      << num(k[3]) << ", " << num(k[4]) << "\n"
      << num(k[5]) << ", " << num(k[6]) << ", " << num(k[7]) << "\n";
    sections.push_back(s.str());
  }
  int i_rod = 0;
  for (const auto& r : model.rods) {
    ++i_rod;
    const double a = options.rod_areas.at(r.id.value);
    const std::string elset = "ROD" + std::to_string(i_rod), mat = "MROD" + std::to_string(i_rod);
    out << "*ELEMENT, TYPE=T3D2, ELSET=" << elset << "\n"
        << r.id.value << ", " << r.node_a.value << ", " << r.node_b.value << "\n";
    std::ostringstream s;
    s << "*MATERIAL, NAME=" << mat << "\n*ELASTIC\n"
      << num(r.axial_stiffness / a) << ", 0\n*DENSITY\n"
      << num(r.mass_per_length / a) << "\n*SOLID SECTION, ELSET=" << elset << ", MATERIAL=" << mat << "\n"
      << num(a) << "\n";
    sections.push_back(s.str());
  }
  if (!model.point_masses.empty()) {
    int next = 0;
    for (const auto& e : model.shells) next = std::max(next, e.id.value);
    for (const auto& e : model.beams) next = std::max(next, e.id.value);
    for (const auto& e : model.rods) next = std::max(next, e.id.value);
    std::ostringstream s;
    for (std::size_t k = 0; k < model.point_masses.size(); ++k) {
      const auto& pm = model.point_masses[k];
      const std::string elset = "PMASS" + std::to_string(k + 1);
      out << "*ELEMENT, TYPE=MASS, ELSET=" << elset << "\n" << ++next << ", " << pm.node.value << "\n";
      s << "*MASS, ELSET=" << elset << "\n" << num(pm.mass) << "\n";
    }
    sections.push_back(s.str());
  }
  for (const auto& s : sections) out << s;
  for (std::size_t l = 0; l < model.rigid_links.size(); ++l) {
    const auto& link = model.rigid_links[l];
    out << "*NSET, NSET=RIGID" << l + 1 << "\n";
    for (std::size_t i = 0; i < link.dependent.size(); ++i)
      out << link.dependent[i].value << ((i + 1) % 8 == 0 || i + 1 == link.dependent.size() ? "\n" : ", ");
    out << "*RIGID BODY, NSET=RIGID" << l + 1 << ", REF NODE=" << link.independent.value
        << ", ROT NODE=" << rot_node.at(link.independent.value) << "\n";
  }

  bool boundary = false;
  for (const auto& sp : model.supports) {
    const int id = sp.node.value;
    if (!used.contains(id)) continue;
    for (auto [first, last] : runs(sp.dofs)) {
      if (rot_node.contains(id)) {  // a rigid link's rotations are its ROT NODE's translations
        if (!boundary) out << "*BOUNDARY\n";
        boundary = true;
        if (first <= 3) out << id << ", " << first << ", " << std::min(last, 3) << "\n";
        if (last >= 4) out << rot_node.at(id) << ", " << std::max(first, 4) - 3 << ", " << last - 3 << "\n";
        continue;
      }
      if (!rotational.contains(id)) {
        if (first > 3) continue;
        last = std::min(last, 3);
      }
      if (!boundary) out << "*BOUNDARY\n";
      boundary = true;
      out << id << ", " << first << ", " << last << "\n";
    }
  }
  out << "*STEP\n*FREQUENCY\n" << options.n_modes << "\n*END STEP\n";
  out.flags(old_flags);
}

CalculixFrequencies read_calculix_frequencies(const fs::path& dat) {
  std::ifstream in(dat);
  if (!in) throw InputError(SourceLocation{dat.string(), 0, 0, ""}, "cannot open the CalculiX .dat file");
  CalculixFrequencies f;
  std::vector<InputError> errors;
  std::string line;
  int n_line = 0, title_line = 0;
  bool in_block = false, in_rows = false;
  const auto error = [&](int l, const std::string& rule) {
    errors.emplace_back(SourceLocation{dat.string(), l, 0, "eigenvalue output"}, rule);
  };
  while (std::getline(in, line)) {
    ++n_line;
    if (!in_block) {
      if (line.find("E I G E N V A L U E   O U T P U T") != std::string::npos) in_block = true, title_line = n_line;
      continue;
    }
    std::istringstream ls(trim(line));
    std::vector<std::string> tok;
    for (std::string t; ls >> t;) tok.push_back(t);
    int mode = 0;
    if (tok.empty() || !parse_int(tok[0], mode)) {
      if (in_rows) break;  // the end of the table
      continue;            // header lines
    }
    in_rows = true;
    std::array<double, 3> v{};
    bool ok = tok.size() >= 4;
    for (int i = 0; ok && i < 3; ++i) ok = parse_double(tok[1 + i], v[i]);
    if (!ok) {
      error(n_line, "row '" + trim(line) +
                        "': expected the mode number, the eigenvalue and the frequency in rad/time "
                        "and cycles/time");
      continue;
    }
    const int expected = static_cast<int>(f.mode.size()) + 1;
    if (mode != expected) {
      error(n_line, "mode number " + std::to_string(mode) + ", expected " + std::to_string(expected));
      continue;
    }
    f.mode.push_back(mode);
    f.eigenvalue.push_back(v[0]);
    f.omega.push_back(v[1]);
    f.frequency_hz.push_back(v[2]);
  }
  if (!in_block)
    error(0, "no 'E I G E N V A L U E   O U T P U T' block");
  else if (f.mode.empty() && errors.empty())
    error(title_line, "the eigenvalue block has no rows");
  if (!errors.empty()) throw InputErrors(std::move(errors));
  return f;
}

std::string to_string(CalculixRunStatus s) {
  switch (s) {
    case CalculixRunStatus::kSuccess:
      return "success";
    case CalculixRunStatus::kExecutableNotFound:
      return "executable_not_found";
    case CalculixRunStatus::kRunFailed:
      return "run_failed";
    case CalculixRunStatus::kFewerModes:
      return "fewer_modes";
  }
  return "unknown";
}

CalculixRun run_calculix(const Model& model, const CalculixOptions& options, const fs::path& work_dir) {
  options.validate();
  CalculixRun run;
  const fs::path exe = find_executable(options.executable);
  if (exe.empty()) {
    run.status = CalculixRunStatus::kExecutableNotFound;
    run.message = "CalculiX executable '" + options.executable +
                  "' not found (not on PATH or not executable; Debian/Ubuntu: apt-get install calculix-ccx)";
    return run;
  }
  std::error_code ec;
  fs::create_directories(work_dir, ec);
  if (ec)
    throw InputError(SourceLocation{work_dir.string(), 0, 0, ""}, "cannot create the work directory: " + ec.message());
  const fs::path dir = fs::absolute(work_dir);
  run.input = dir / (options.job_name + ".inp");
  run.dat = dir / (options.job_name + ".dat");
  run.log = dir / (options.job_name + ".log");
  {
    std::ofstream f(run.input);
    if (!f) throw InputError(SourceLocation{run.input.string(), 0, 0, ""}, "cannot write the CalculiX input");
    write_calculix_input(f, model, options);
  }
  fs::remove(run.dat, ec);  // a stale table must not pass for this run's
  const std::string n = std::to_string(options.n_threads);
  const std::string cmd = "cd " + shell_quote(dir.string()) + " && OMP_NUM_THREADS=" + n +
                          " CCX_NPROC_EQUATION_SOLVER=" + n + " CCX_NPROC_STIFFNESS=" + n + " " +
                          shell_quote(exe.string()) + " -i " + options.job_name + " > " +
                          shell_quote(run.log.string()) + " 2>&1 < /dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string errors;
  {
    std::ifstream log(run.log);
    std::string line;
    bool take = false;
    int extra = 0;
    while (std::getline(log, line)) {
      if (line.find("*ERROR") != std::string::npos) take = true, extra = 4;
      if (take && extra-- >= 0) errors += trim(line) + "\n";
    }
  }
  if (rc != 0 || !errors.empty()) {
    run.status = CalculixRunStatus::kRunFailed;
    run.message = "ccx failed (exit status " + std::to_string(rc) + ", log " + run.log.string() + ")" +
                  (errors.empty() ? std::string() : ":\n" + errors);
    return run;
  }
  try {
    run.frequencies = read_calculix_frequencies(run.dat);
  } catch (const Error& x) {
    run.status = CalculixRunStatus::kRunFailed;
    run.message = "ccx left no usable eigenvalue table (a singular matrix stops the frequency step silently; see " +
                  run.log.string() + " and " + (dir / "spooles.out").string() + "): " + x.what();
    return run;
  }
  const int got = static_cast<int>(run.frequencies.mode.size());
  if (got < options.n_modes) {
    run.status = CalculixRunStatus::kFewerModes;
    run.message = "ccx returned " + std::to_string(got) + " of " + std::to_string(options.n_modes) + " frequencies";
    return run;
  }
  run.message = "ccx: " + std::to_string(got) + " frequencies in " + num(run.seconds) + " s";
  return run;
}

}  // namespace brace::io
