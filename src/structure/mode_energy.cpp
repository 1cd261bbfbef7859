// Energy shares and names of structural modes (see mode_energy.hpp).
#include "brace/structure/mode_energy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "brace/core/error.hpp"

namespace brace::structure {

namespace {

// Local DOF groups of a 12-DOF element (end a: 0-5, end b: 6-11; u_x u_y u_z th_x th_y th_z).
constexpr std::array<int, 2> kAxial{0, 6};
constexpr std::array<int, 2> kTorsion{3, 9};
constexpr std::array<int, 4> kBendY{1, 5, 7, 11};  // deflection along local y, rotation about z
constexpr std::array<int, 4> kBendZ{2, 4, 8, 10};  // deflection along local z, rotation about y

template <std::size_t N>
double block(const Matrix12& k, const Vector12& u, const std::array<int, N>& d) {
  double s = 0.0;
  for (int i : d)
    for (int j : d) s += u[i] * k(i, j) * u[j];
  return std::max(0.0, s);
}

struct Split {
  double total = 0.0;
  double axial = 0.0, torsion = 0.0, vertical = 0.0, in_plane = 0.0;
};

// The element's energy u^T k u split over the motions by its diagonal blocks.
Split split(const Matrix12& k, const Vector12& u, bool y_is_vertical) {
  Split s;
  s.total = std::max(0.0, u.dot(k * u));
  const double a = block(k, u, kAxial), t = block(k, u, kTorsion), by = block(k, u, kBendY), bz = block(k, u, kBendZ);
  const double sum = a + t + by + bz;
  if (!(sum > 0.0)) return s;
  s.axial = s.total * a / sum;
  s.torsion = s.total * t / sum;
  s.vertical = s.total * (y_is_vertical ? by : bz) / sum;
  s.in_plane = s.total * (y_is_vertical ? bz : by) / sum;
  return s;
}

const char* motion_name(int i) {
  static const char* names[] = {"axial", "torsion", "vertical bending", "in-plane bending"};
  return names[i];
}

EnergyShares shares(const std::array<double, 4>& motion, double total) {
  EnergyShares e;
  if (!(total > 0.0)) return e;
  e.axial = motion[0] / total;
  e.torsion = motion[1] / total;
  e.vertical_bending = motion[2] / total;
  e.in_plane_bending = motion[3] / total;
  e.other = std::max(0.0, 1.0 - e.axial - e.torsion - e.vertical_bending - e.in_plane_bending);
  return e;
}

std::string percent(double v) {
  char b[16];
  std::snprintf(b, sizeof b, "%.0f %%", 100.0 * v);
  return b;
}

}  // namespace

std::string describe(const EnergyShares& s) {
  const std::pair<double, const char*> parts[] = {{s.vertical_bending, "vertical bending"},
                                                  {s.in_plane_bending, "in-plane bending"},
                                                  {s.torsion, "torsion"},
                                                  {s.axial, "axial"},
                                                  {s.other, "other"}};
  std::vector<std::pair<double, const char*>> v(std::begin(parts), std::end(parts));
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out;
  for (const auto& [x, n] : v)
    if (x >= 0.05) out += (out.empty() ? "" : ", ") + percent(x) + " " + n;
  return out;
}

std::vector<ModeEnergy> mode_energies(const AssembledModel& model, const ModesResult& modes,
                                      const std::vector<ComponentGroup>& groups, const Eigen::Vector3d& vertical) {
  const Model& m = model.model();
  if (modes.shapes.rows() != model.n_full())
    throw ArgumentError("mode_energies: the shapes have " + std::to_string(modes.shapes.rows()) + " rows, the model " +
                        std::to_string(model.n_full()) + " DOFs");
  if (!(vertical.norm() > 0.0)) throw ArgumentError("mode_energies: the vertical direction is zero");
  const Eigen::Vector3d up = vertical.normalized();
  // element -> group index (groups.size(): ungrouped)
  std::map<int, std::size_t> group_of;
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (ElementId id : groups[g].elements) {
      bool found = false;
      for (const auto& b : m.beams) found = found || b.id == id;
      for (const auto& r : m.rods) found = found || r.id == id;
      if (!found)
        throw ArgumentError("mode_energies: component '" + groups[g].name + "' names element " +
                            std::to_string(id.value) + ", which is not a beam or rod of the model");
      group_of[id.value] = g;
    }
  auto group_index = [&](ElementId id) {
    const auto it = group_of.find(id.value);
    return it == group_of.end() ? groups.size() : it->second;
  };
  const auto& beams = model.elements();
  const auto& rods = model.rods();
  std::vector<bool> y_vertical(beams.size());
  for (std::size_t e = 0; e < beams.size(); ++e)
    y_vertical[e] = std::abs(beams[e].rotation.row(1).dot(up)) >= std::abs(beams[e].rotation.row(2).dot(up));
  std::vector<bool> rod_y_vertical(rods.size());
  for (std::size_t e = 0; e < rods.size(); ++e)
    rod_y_vertical[e] = std::abs(rods[e].rotation.row(1).dot(up)) >= std::abs(rods[e].rotation.row(2).dot(up));

  std::vector<ModeEnergy> out;
  for (Eigen::Index j = 0; j < modes.shapes.cols(); ++j) {
    const Eigen::VectorXd phi = modes.shapes.col(j);
    ModeEnergy me;
    me.mode = static_cast<int>(j);
    me.frequency_hz = j < modes.frequency_hz.size() ? modes.frequency_hz[j] : 0.0;
    const double t_total = phi.dot(model.mass() * phi), v_total = phi.dot(model.stiffness() * phi);
    std::array<double, 4> kin{}, str{};
    std::vector<double> g_kin(groups.size() + 1, 0.0), g_str(groups.size() + 1, 0.0);
    auto add = [&](const Matrix12& to_local, int na, int nb, const Matrix12& k, const Matrix12& mm, bool yv,
                   std::size_t g) {
      Vector12 node;
      node << phi.segment<6>(6 * na), phi.segment<6>(6 * nb);
      const Vector12 u = to_local * node;
      const Split sk = split(mm, u, yv), ss = split(k, u, yv);
      kin[0] += sk.axial, kin[1] += sk.torsion, kin[2] += sk.vertical, kin[3] += sk.in_plane;
      str[0] += ss.axial, str[1] += ss.torsion, str[2] += ss.vertical, str[3] += ss.in_plane;
      g_kin[g] += sk.total;
      g_str[g] += ss.total;
    };
    for (std::size_t e = 0; e < beams.size(); ++e)
      add(beams[e].to_local, beams[e].node_a, beams[e].node_b, beams[e].k_local, beams[e].m_local, y_vertical[e],
          group_index(m.beams[e].id));
    for (std::size_t e = 0; e < rods.size(); ++e)
      add(rods[e].to_local, rods[e].node_a, rods[e].node_b, rods[e].k_local, rods[e].m_local, rod_y_vertical[e],
          group_index(m.rods[e].id));
    me.kinetic = shares(kin, t_total);
    me.strain = shares(str, v_total);
    for (std::size_t g = 0; g <= groups.size(); ++g) {
      if (g == groups.size() && g_kin[g] == 0.0 && g_str[g] == 0.0 && !groups.empty()) break;
      ComponentShare c;
      c.name = g < groups.size() ? groups[g].name : (groups.empty() ? "structure" : "other elements");
      c.kinetic = t_total > 0.0 ? g_kin[g] / t_total : 0.0;
      c.strain = v_total > 0.0 ? g_str[g] / v_total : 0.0;
      me.components.push_back(c);
    }
    // the name
    const bool rigid = j < static_cast<Eigen::Index>(modes.rigid_body.size()) && modes.rigid_body[j];
    if (rigid) {
      me.name = "rigid body";
    } else {
      std::vector<std::size_t> order(me.components.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return me.components[a].kinetic > me.components[b].kinetic;
      });
      std::string who = me.components.empty() ? std::string() : me.components[order[0]].name;
      if (order.size() > 1 && me.components[order[1]].kinetic >= 0.25) who += " + " + me.components[order[1]].name;
      const std::array<double, 4> s = {me.strain.axial, me.strain.torsion, me.strain.vertical_bending,
                                       me.strain.in_plane_bending};
      std::array<int, 4> idx{0, 1, 2, 3};
      std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return s[a] > s[b]; });
      std::string what = motion_name(idx[0]);
      for (int k = 1; k < 4; ++k)
        if (s[idx[k]] >= 0.25) what += std::string(" + ") + motion_name(idx[k]);
      me.name = who.empty() ? what : who + " " + what;
    }
    out.push_back(std::move(me));
  }
  return out;
}

}  // namespace brace::structure
