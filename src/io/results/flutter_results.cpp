#include "brace/io/results/flutter_results.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <sstream>

#include "brace/core/error.hpp"

namespace brace::io {

namespace {
using aeroelastic::FlutterBranch;
using aeroelastic::FlutterCrossing;
using aeroelastic::FlutterMethod;
using aeroelastic::FlutterPoint;
using aeroelastic::FlutterResult;
using cd = std::complex<double>;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

bool velocity_sweep(FlutterMethod m) { return m == FlutterMethod::kPK || m == FlutterMethod::kPRational; }

// A table keyed by the sweep step (velocity or k) with one or two values per branch.
CsvWriter wide_table(const FlutterResult& r, bool frequency) {
  const char* what = frequency ? "f_hz_branch" : "g_branch";
  auto value = [&](const FlutterPoint& p) {
    if (!p.converged) return kNan;
    return frequency ? p.frequency_hz : p.damping_g;
  };
  std::size_t n_step = 0;
  for (const FlutterBranch& b : r.branches) n_step = std::max(n_step, b.points.size());
  std::vector<std::string> header;
  if (velocity_sweep(r.method)) {
    header = {"velocity_m_s", "eas_m_s", "density_kg_m3"};
    for (std::size_t b = 0; b < r.branches.size(); ++b) header.push_back(what + std::to_string(b + 1));
    CsvWriter w(header);
    for (std::size_t i = 0; i < n_step; ++i) {
      const FlutterPoint* ref = nullptr;
      for (const FlutterBranch& b : r.branches)
        if (i < b.points.size()) ref = &b.points[i];
      std::vector<double> row{ref->velocity, ref->eas, ref->density};
      for (const FlutterBranch& b : r.branches) row.push_back(i < b.points.size() ? value(b.points[i]) : kNan);
      w.add_row(row);
    }
    return w;
  }
  header = {"reduced_frequency"};
  for (std::size_t b = 0; b < r.branches.size(); ++b) {
    header.push_back("velocity_m_s_branch" + std::to_string(b + 1));
    header.push_back(what + std::to_string(b + 1));
  }
  CsvWriter w(header);
  for (std::size_t i = 0; i < n_step; ++i) {
    double k = kNan;
    for (const FlutterBranch& b : r.branches)
      if (i < b.points.size()) k = b.points[i].reduced_frequency;
    std::vector<double> row{k};
    for (const FlutterBranch& b : r.branches) {
      const bool ok = i < b.points.size() && b.points[i].converged;
      row.push_back(ok ? b.points[i].velocity : kNan);
      row.push_back(ok ? value(b.points[i]) : kNan);
    }
    w.add_row(row);
  }
  return w;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void vectors(std::ostringstream& os, const char* name, const std::vector<Eigen::Vector3d>& v) {
  os << "VECTORS " << name << " double\n";
  for (const auto& x : v) os << number(x.x()) << " " << number(x.y()) << " " << number(x.z()) << "\n";
}
}  // namespace

namespace {

nlohmann::json crossing_json(const FlutterCrossing& x, int mode) {
  return {{"kind", aeroelastic::to_string(x.kind)},
          {"branch", x.branch + 1},
          {"mode", mode},
          {"velocity_m_s", x.velocity},
          {"eas_m_s", x.eas},
          {"density_kg_m3", x.density},
          {"frequency_hz", x.frequency_hz},
          {"reduced_frequency", x.reduced_frequency}};
}

void add_class(nlohmann::json& e, const aeroelastic::ClassifiedCrossing& c) {
  e["class"] = aeroelastic::to_string(c.kind);
  e["peak_damping_g"] = c.peak_damping;
  e["peak_velocity_m_s"] = c.peak_velocity;
  e["restabilises_at_m_s"] = c.restabilises_at ? nlohmann::json(*c.restabilises_at) : nlohmann::json();
  e["rises_to_sweep_end"] = c.rises_to_sweep_end;
  e["extrapolated"] = c.extrapolated;
  e["criterion_velocity_m_s"] = c.criterion_velocity ? nlohmann::json(*c.criterion_velocity) : nlohmann::json();
  e["description"] = c.description;
}

}  // namespace

nlohmann::json flutter_metrics_to_json(const aeroelastic::FlutterMetrics& m, const std::function<int(int)>& mode_of) {
  nlohmann::json xs = nlohmann::json::array();
  nlohmann::json first;
  for (const auto& c : m.crossings) {
    nlohmann::json e = crossing_json(c.crossing, mode_of(c.mode));
    add_class(e, c);
    if (first.is_null() && c.kind == aeroelastic::CrossingClass::kHard && !c.extrapolated) first = e;
    xs.push_back(e);
  }
  nlohmann::json crit{{"g", m.criterion_damping}};
  crit["velocity_m_s"] = m.criterion_velocity ? nlohmann::json(*m.criterion_velocity) : nlohmann::json();
  crit["branch"] = m.criterion_branch >= 0 ? nlohmann::json(m.criterion_branch + 1) : nlohmann::json();
  crit["frequency_hz"] = m.criterion_velocity ? nlohmann::json(m.criterion_frequency_hz) : nlohmann::json();
  return {{"crossings", xs}, {"first_hard_flutter", first}, {"damping_criterion", crit}};
}

nlohmann::json mode_convergence_to_json(const aeroelastic::ModeConvergence& c) {
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); };
  nlohmann::json counts = nlohmann::json::array();
  for (const auto& n : c.counts)
    counts.push_back({{"n_modes", n.n_modes},
                      {"flutter_speed_m_s", opt(n.flutter_speed)},
                      {"flutter_frequency_hz", opt(n.flutter_frequency)},
                      {"flutter_mode", n.flutter_speed ? nlohmann::json(n.flutter_mode + 1) : nlohmann::json()},
                      {"status", std::string(to_string(n.status))}});
  return {{"counts", counts},
          {"max_change", opt(c.max_change)},
          {"flagged", c.flagged},
          {"settled", c.settled},
          {"summary", c.summary}};
}

nlohmann::json flutter_case_to_json(const FlutterCase& c) {
  const FlutterResult& r = c.result;
  auto mode_of = [&](int branch_mode) {
    return branch_mode >= 0 && branch_mode < static_cast<int>(c.mode_numbers.size()) ? c.mode_numbers[branch_mode]
                                                                                     : branch_mode + 1;
  };
  nlohmann::json j{{"condition", c.condition},
                   {"tag", c.tag},
                   {"method", aeroelastic::to_string(c.method)},
                   {"mach", c.mach},
                   {"matched", c.matched},
                   {"equivalent_velocities", c.equivalent},
                   {"densities_kg_m3", c.densities},
                   {"altitudes_m", c.altitudes},
                   {"status", std::string(brace::to_string(r.status))},
                   {"message", r.message},
                   {"report", r.report()},
                   {"notes", r.notes}};
  if (c.method == FlutterMethod::kPRational) j["rational_fit_error"] = r.rational_fit_error;
  const aeroelastic::FlutterMetrics metrics = aeroelastic::classify_crossings(r);
  nlohmann::json xs = nlohmann::json::array();
  for (const FlutterCrossing& x : r.crossings) {
    nlohmann::json e = crossing_json(x, mode_of(r.branches[static_cast<std::size_t>(x.branch)].mode));
    for (const auto& c : metrics.crossings)
      if (c.crossing.branch == x.branch && c.crossing.velocity == x.velocity) add_class(e, c);
    xs.push_back(e);
  }
  j["crossings"] = xs;
  const nlohmann::json m = flutter_metrics_to_json(metrics, mode_of);
  j["first_hard_flutter"] = m["first_hard_flutter"];
  j["damping_criterion"] = m["damping_criterion"];
  nlohmann::json bs = nlohmann::json::array();
  for (std::size_t b = 0; b < r.branches.size(); ++b) {
    const FlutterBranch& br = r.branches[b];
    std::vector<double> V, E, rho, k, f, g, pr, pi;
    std::vector<bool> conv, real, extra;
    for (const FlutterPoint& p : br.points) {
      V.push_back(p.velocity), E.push_back(p.eas), rho.push_back(p.density), k.push_back(p.reduced_frequency);
      f.push_back(p.converged ? p.frequency_hz : kNan), g.push_back(p.converged ? p.damping_g : kNan);
      pr.push_back(p.p.real()), pi.push_back(p.p.imag());
      conv.push_back(p.converged), real.push_back(p.real_root), extra.push_back(p.extrapolated);
    }
    bs.push_back({{"branch", b + 1},
                  {"mode", mode_of(br.mode)},
                  {"velocity_m_s", V},
                  {"eas_m_s", E},
                  {"density_kg_m3", rho},
                  {"reduced_frequency", k},
                  {"frequency_hz", f},
                  {"damping_g", g},
                  {"p_re", pr},
                  {"p_im", pi},
                  {"converged", conv},
                  {"real_root", real},
                  {"extrapolated", extra}});
  }
  j["branches"] = bs;
  return j;
}

nlohmann::json divergence_to_json(const aeroelastic::DivergenceResult& r, double mach,
                                  const std::vector<double>& densities) {
  nlohmann::json speeds = nlohmann::json::array();
  if (!r.dynamic_pressures.empty())
    for (double rho : densities) speeds.push_back({{"density_kg_m3", rho}, {"velocity_m_s", r.speed(rho)}});
  return {{"mach", mach},
          {"status", std::string(brace::to_string(r.status))},
          {"message", r.message},
          {"dynamic_pressures_pa", r.dynamic_pressures},
          {"speeds", speeds}};
}

CsvWriter vg_csv(const FlutterResult& r) { return wide_table(r, false); }
CsvWriter vf_csv(const FlutterResult& r) { return wide_table(r, true); }

Eigen::VectorXcd normalise_shape(const Eigen::VectorXcd& u, bool translations_of_6) {
  Eigen::Index i_max = -1;
  double a_max = 0.0;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (translations_of_6 && i % 6 > 2) continue;
    if (std::abs(u[i]) > a_max) a_max = std::abs(u[i]), i_max = i;
  }
  if (i_max < 0 || a_max == 0.0) return u;
  return u / u[i_max];
}

Eigen::VectorXcd crossing_shape(const FlutterResult& r, const FlutterCrossing& c) {
  if (c.branch < 0 || c.branch >= static_cast<int>(r.branches.size()))
    throw ArgumentError("crossing_shape: branch " + std::to_string(c.branch) + " is not in the result");
  std::vector<const FlutterPoint*> pts;
  for (const FlutterPoint& p : r.branches[static_cast<std::size_t>(c.branch)].points)
    if (p.converged && std::isfinite(p.damping_g) && p.shape.size() > 0) pts.push_back(&p);
  const FlutterPoint *a = nullptr, *b = nullptr;
  double t_best = 0.0, d_best = 1e300;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double ga = pts[i - 1]->damping_g, gb = pts[i]->damping_g;
    if ((ga < 0) == (gb < 0) && ga != 0.0 && gb != 0.0) continue;
    const double t = ga == gb ? 0.0 : -ga / (gb - ga);
    const double v = pts[i - 1]->velocity + t * (pts[i]->velocity - pts[i - 1]->velocity);
    if (std::abs(v - c.velocity) < d_best) d_best = std::abs(v - c.velocity), a = pts[i - 1], b = pts[i], t_best = t;
  }
  if (a == nullptr)
    throw ArgumentError("crossing_shape: no sign change of g on branch " + std::to_string(c.branch + 1));
  const cd phase = a->shape.dot(b->shape);  // conj(a) . b
  const Eigen::VectorXcd bb =
      std::abs(phase) > 0.0 ? Eigen::VectorXcd(b->shape * (std::conj(phase) / std::abs(phase))) : b->shape;
  Eigen::VectorXcd s = (1.0 - t_best) * a->shape + t_best * bb;
  s = normalise_shape(s, false);
  const double n = s.norm();
  return n > 0.0 ? Eigen::VectorXcd(s / n) : s;
}

void write_structure_shape_vtk(const std::filesystem::path& path, const structure::Model& model,
                               const Eigen::VectorXcd& u, const std::string& title) {
  const auto n = static_cast<Eigen::Index>(model.nodes.size());
  if (u.size() != 6 * n)
    throw ArgumentError("write_structure_shape_vtk: " + std::to_string(u.size()) + " DOFs for " + std::to_string(n) +
                        " nodes (6 each)");
  std::ostringstream os;
  os << "# vtk DataFile Version 3.0\n" << (title.empty() ? "brace flutter mode" : title.substr(0, 250)) << "\nASCII\n";
  os << "DATASET POLYDATA\nPOINTS " << n << " double\n";
  for (const auto& node : model.nodes)
    os << number(node.position.x()) << " " << number(node.position.y()) << " " << number(node.position.z()) << "\n";
  std::vector<std::pair<int, int>> lines;
  for (const auto& e : model.beams)
    lines.emplace_back(model.node_index(e.node_a, "vtk"), model.node_index(e.node_b, "vtk"));
  os << "LINES " << lines.size() << " " << 3 * lines.size() << "\n";
  for (const auto& [a, b] : lines) os << "2 " << a << " " << b << "\n";
  std::vector<Eigen::Vector3d> ur(n), ui(n), rr(n), ri(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Matrix3d& F = model.nodes[static_cast<std::size_t>(i)].frame;  // node axes in global
    const Eigen::Vector3cd t = F.cast<cd>() * u.segment<3>(6 * i);
    const Eigen::Vector3cd q = F.cast<cd>() * u.segment<3>(6 * i + 3);
    ur[i] = t.real(), ui[i] = t.imag(), rr[i] = q.real(), ri[i] = q.imag();
  }
  os << "POINT_DATA " << n << "\nSCALARS node_id int 1\nLOOKUP_TABLE default\n";
  for (const auto& node : model.nodes) os << node.id.value << "\n";
  vectors(os, "displacement_re", ur);
  vectors(os, "displacement_im", ui);
  vectors(os, "rotation_re", rr);
  vectors(os, "rotation_im", ri);
  write_text_atomically(path, os.str());
}

void write_points_shape_vtk(const std::filesystem::path& path, const std::vector<Eigen::Vector3d>& points,
                            const Eigen::VectorXcd& dz, const std::string& title) {
  const auto n = static_cast<Eigen::Index>(points.size());
  if (dz.size() != n)
    throw ArgumentError("write_points_shape_vtk: " + std::to_string(dz.size()) + " values for " + std::to_string(n) +
                        " points");
  std::ostringstream os;
  os << "# vtk DataFile Version 3.0\n" << (title.empty() ? "brace flutter mode" : title.substr(0, 250)) << "\nASCII\n";
  os << "DATASET POLYDATA\nPOINTS " << n << " double\n";
  for (const auto& p : points) os << number(p.x()) << " " << number(p.y()) << " " << number(p.z()) << "\n";
  os << "VERTICES " << n << " " << 2 * n << "\n";
  for (Eigen::Index i = 0; i < n; ++i) os << "1 " << i << "\n";
  os << "POINT_DATA " << n << "\n";
  for (const char* part : {"re", "im"}) {
    os << "SCALARS dz_" << part << " double 1\nLOOKUP_TABLE default\n";
    for (Eigen::Index i = 0; i < n; ++i) os << number(part[0] == 'r' ? dz[i].real() : dz[i].imag()) << "\n";
  }
  write_text_atomically(path, os.str());
}

}  // namespace brace::io
