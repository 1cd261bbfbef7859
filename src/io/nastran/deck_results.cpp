// The results of a deck run as NASTRAN prints them, as JSON, and the GAF and modes as OP4 /
// DMIG / punch (see solve.hpp).
#include "brace/io/nastran/solve.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ostream>
#include <sstream>

#include "brace/io/nastran/op4.hpp"
#include "brace/io/results/results.hpp"

namespace brace::io::nastran {

namespace {

std::string e(double v) { return fmt::format("{:14.6E}", v); }

void print_modes(std::ostream& os, const DeckSubcaseResult& s) {
  os << fmt::format("\n                                              R E A L   E I G E N V A L U E S   (SUBCASE {})\n",
                    s.request.id);
  os << "   MODE    EXTRACTION      EIGENVALUE            RADIANS             CYCLES            GENERALIZED         "
        "GENERALIZED\n";
  os << "    NO.       ORDER                                                                       MASS              "
        "STIFFNESS\n";
  for (const DeckMode& m : s.mode_table)
    os << fmt::format("{:8d}{:10d}    {:18.6E}{:19.6E}{:19.6E}{:19.6E}{:19.6E}{}\n", m.mode, m.mode, m.eigenvalue,
                      std::copysign(std::sqrt(std::abs(m.eigenvalue)), m.eigenvalue), m.frequency_hz,
                      m.generalized_mass, m.generalized_stiffness, m.rigid_body ? "   (rigid body)" : "");
}


}  // namespace

void print_summary(std::ostream& os, const DeckResult& r, const std::vector<std::string>& files) {
  (void)files;
  os << fmt::format(
      "brace nastran: {} ({}), aerodynamics {}, PK interpolation in k {}; {} grids, {} elements, {} "
      "boxes\n",
      r.deck_path, to_string(r.solution), aero::to_string(r.aerodynamics), aeroelastic::to_string(r.pk_interpolation),
      r.n_grid, r.n_element, r.n_box);
  for (const DeckSubcaseResult& s : r.subcases) {
    print_modes(os, s);
    for (const DeckFlutterCase& c : s.flutter) {
      const auto& fr = c.result;
      for (std::size_t bi = 0; bi < fr.branches.size(); ++bi) {
        const auto& br = fr.branches[bi];
        const double ratio = c.density_ratios.size() == 1 ? c.density_ratios[0] : 0.0;
        os << fmt::format("\n                                  FLUTTER  SUMMARY   (SUBCASE {}, FLUTTER {})\n",
                          c.subcase, c.flutter_id);
        if (c.density_ratios.size() == 1)
          os << fmt::format(
              "    POINT = {:4d}     MACH NUMBER = {:7.4f}     DENSITY RATIO = {:11.4E}     METHOD = {}\n", br.mode + 1,
              c.mach, ratio, c.method);
        else
          os << fmt::format(
              "    POINT = {:4d}     MACH NUMBER = {:7.4f}     DENSITY RATIO = (per point)     METHOD = {}\n",
              br.mode + 1, c.mach, c.method);
        os << "\n     KFREQ          1./KFREQ       VELOCITY       DAMPING        FREQUENCY         COMPLEX   "
              "EIGENVALUE\n";
        for (const auto& p : br.points) {
          const double k = p.reduced_frequency;
          os << e(k) << " " << (k > 0.0 ? e(1.0 / k) : std::string("           INF")) << " " << e(p.velocity / c.vref)
             << " " << e(p.damping_g) << " " << e(p.frequency_hz) << " " << e(p.p.real()) << " " << e(p.p.imag())
             << (p.converged ? "" : "  (not converged)") << (p.extrapolated ? "  (k extrapolated)" : "") << "\n";
        }
      }
      std::string status = std::string(to_string(fr.status));
      if (!fr.message.empty()) status += ": " + fr.message;
      os << fmt::format("\n  subcase {} FLUTTER {} {} Mach {:g}: {} crossing(s) [{}]\n", c.subcase, c.flutter_id,
                        c.method, c.mach, fr.crossings.size(), status);
      for (const auto& x : fr.crossings)
        os << fmt::format("    {:12s} point {:3d}  V = {:.6g}  f = {:.6g} Hz  k = {:.6g}  density ratio = {:.5g}\n",
                          aeroelastic::to_string(x.kind), fr.branches[x.branch].mode + 1, x.velocity / c.vref, x.frequency_hz,
                          x.reduced_frequency, x.density / c.reference_density);
      for (const auto& n : c.notes) os << "    note: " << n << "\n";
      for (const auto& n : fr.notes) os << "    note: " << n << "\n";
    }
  }
}

std::vector<PunchVector> modes_as_punch(const DeckSubcaseResult& s) {
  std::vector<PunchVector> out;
  for (int j = 0; j < static_cast<int>(s.mode_table.size()); ++j) {
    PunchVector v;
    v.subcase = s.request.id;
    v.mode = j + 1;
    v.eigenvalue = s.mode_table[j].eigenvalue;
    const double gm = s.mode_table[j].generalized_mass;
    const double scale = gm > 0.0 ? std::sqrt(gm) : 1.0;  // phi_deck = phi_mass sqrt(m_deck)
    for (std::size_t i = 0; i < s.grid_ids.size(); ++i) {
      std::array<double, 6> d{};
      for (int c = 0; c < 6; ++c) d[c] = scale * s.modes.shapes(6 * static_cast<int>(i) + c, j);
      v.grids[GridId{s.grid_ids[i]}] = d;
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<GafExport> export_gaf(const DeckResult& r, const std::filesystem::path& op4_path,
                                  const std::filesystem::path& dmig_path) {
  std::vector<GafExport> list;
  std::vector<Op4Matrix> matrices;
  std::ostringstream dmig;
  int n_total = 0;
  for (const auto& s : r.subcases)
    for (const auto& t : s.gaf) n_total += static_cast<int>(t.k.size());
  int is = 0;
  for (const auto& s : r.subcases) {
    if (s.gaf.empty()) continue;
    ++is;
    for (std::size_t im = 0; im < s.gaf.size(); ++im) {
      const auto& t = s.gaf[im];
      for (std::size_t ik = 0; ik < t.k.size(); ++ik) {
        std::string name = n_total == 1 ? std::string("QHH") : fmt::format("Q{}{}{:02d}", is, im + 1, ik + 1);
        if (name.size() > 8)
          throw ArgumentError(
              "export_gaf: too many subcases, Machs or reduced frequencies to name within 8 characters");
        list.push_back({name, s.request.id, t.mach, t.k[ik]});
        Op4Matrix m;
        m.name = name;
        m.values = t.q[ik];
        m.complex = true;
        matrices.push_back(m);
        if (!dmig_path.empty()) {
          std::vector<DmigDof> dofs;
          for (int i = 0; i < t.n_mode(); ++i) dofs.push_back({100 + i + 1, 0});
          dmig << fmt::format(
              "$ {}: generalized aerodynamic forces per unit dynamic pressure, subcase {}, Mach "
              "{:.6g}, k = {:.6g} (b = {:.6g}); extra points 101.. = modes 1..\n",
              name, s.request.id, t.mach, t.k[ik], t.reference_semichord);
          write_dmig(dmig, name, t.q[ik], dofs, dofs, true);
        }
      }
    }
  }
  if (!op4_path.empty()) write_op4_file(op4_path, matrices);
  if (!dmig_path.empty()) write_text_atomically(dmig_path, dmig.str());
  return list;
}

nlohmann::json deck_result_to_json(const DeckResult& r, const std::vector<std::string>& files) {
  (void)files;
  nlohmann::json j;
  j["deck"] = r.deck_path;
  j["solution"] = to_string(r.solution);
  j["sol"] = r.sol;
  j["aerodynamics"] = aero::to_string(r.aerodynamics);
  j["k_interpolation"] = aeroelastic::to_string(r.pk_interpolation);
  j["units"] = "the deck's own (velocities / PARAM VREF, densities as ratios to AERO RHOREF, frequencies in Hz)";
  j["params"] = {
      {"wtmass", r.params.wtmass}, {"coupmass", r.params.coupmass}, {"vref", r.params.vref}, {"kdamp", r.params.kdamp}};
  if (r.params.lmodes) j["params"]["lmodes"] = *r.params.lmodes;
  auto modes_json = [](const std::vector<DeckMode>& t) {
    nlohmann::json a = nlohmann::json::array();
    for (const DeckMode& m : t)
      a.push_back({{"mode", m.mode},
                   {"frequency_hz", m.frequency_hz},
                   {"eigenvalue", m.eigenvalue},
                   {"generalized_mass", m.generalized_mass},
                   {"generalized_stiffness", m.generalized_stiffness},
                   {"rigid_body", m.rigid_body}});
    return a;
  };
  j["modes"] = r.subcases.empty() ? nlohmann::json::array() : modes_json(r.subcases.front().mode_table);
  j["flutter"] = nlohmann::json::array();
  j["subcases"] = nlohmann::json::array();
  for (const DeckSubcaseResult& s : r.subcases) {
    j["subcases"].push_back(
        {{"subcase", s.request.id},
         {"title", s.request.title},
         {"subtitle", s.request.subtitle},
         {"label", s.request.label},
         {"modes", modes_json(s.mode_table)},
         {"seconds", {{"modes", s.seconds_modes}, {"aero", s.seconds_aero}, {"flutter", s.seconds_flutter}}}});
    for (const DeckFlutterCase& c : s.flutter) {
      nlohmann::json f;
      f["subcase"] = c.subcase;
      f["flutter_id"] = c.flutter_id;
      f["method"] = c.method;
      f["mach"] = c.mach;
      const double rhoref = c.reference_density;
      if (c.density_ratios.size() == 1)
        f["density_ratio"] = c.density_ratios.front();
      else
        f["density_ratios"] = c.density_ratios;
      f["vref"] = c.vref;
      f["status"] = std::string(to_string(c.result.status));
      f["message"] = c.result.message;
      f["notes"] = c.notes;
      for (const auto& n : c.result.notes) f["notes"].push_back(n);
      f["branches"] = nlohmann::json::array();
      for (const auto& b : c.result.branches) {
        nlohmann::json pts = nlohmann::json::array();
        for (const auto& p : b.points)
          pts.push_back({{"velocity", p.velocity / c.vref},
                         {"damping", p.damping_g},
                         {"frequency_hz", p.frequency_hz},
                         {"k", p.reduced_frequency},
                         {"density_ratio", p.density / rhoref},
                         {"eigenvalue_re", p.p.real()},
                         {"eigenvalue_im", p.p.imag()},
                         {"converged", p.converged},
                         {"real_root", p.real_root},
                         {"extrapolated", p.extrapolated}});
        f["branches"].push_back({{"mode", b.mode + 1}, {"points", pts}});
      }
      f["crossings"] = nlohmann::json::array();
      for (const auto& x : c.result.crossings)
        f["crossings"].push_back({{"kind", aeroelastic::to_string(x.kind)},
                                  {"mode", c.result.branches[x.branch].mode + 1},
                                  {"velocity", x.velocity / c.vref},
                                  {"frequency_hz", x.frequency_hz},
                                  {"k", x.reduced_frequency},
                                  {"density_ratio", x.density / rhoref}});
      j["flutter"].push_back(f);
    }
  }
  j["notes"] = nlohmann::json::array();
  for (const Note& n : r.notes) j["notes"].push_back(n.text);
  return j;
}

}  // namespace brace::io::nastran
