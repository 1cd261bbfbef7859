// Flutter benchmarks: one flutter solution of a 10-mode model with 15 tabulated reduced
// frequencies and 200 velocities, per method (PK iterations counted), on generalized
// aerodynamic forces from the classic DLM of a 400-box wing with polynomial mode shapes.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aeroelastic/flutter.hpp"
#include "brace/aeroelastic/modal_model.hpp"
#include "brace/structure/eigen_analysis.hpp"

using namespace brace;
using cd = std::complex<double>;

namespace {
// A swept wing (semispan 8 m, chords 2 -> 1 m) as a symmetric half model, 10 x 40 boxes.
geometry::Mesh wing_400() {
  geometry::LiftingSurface w;
  w.name = "wing";
  geometry::Section root, tip;
  root.chord = 2.0;
  tip.leading_edge = {1.5, 8.0, 0.0};
  tip.chord = 1.0;
  w.sections = {root, tip};
  w.chordwise = {geometry::Spacing::Kind::kUniform, 10, {}};
  w.spanwise = {{geometry::Spacing::Kind::kUniform, 40, {}}};
  return geometry::build_mesh({w}, geometry::Symmetry::kSymmetric);
}

struct Model {
  aeroelastic::ModalStructure structure;
  aeroelastic::GafTable gaf;
};

// A swept wing (semispan 8 m, chords 2 -> 1 m), 10 x 40 boxes, and 10 shapes: bending
// y^2, y^3, y^4, y^5, y^6 and torsion (x - x_ea) y^1..5, with frequencies 2..30 Hz and unit
// generalized masses (the shapes are not orthogonal: the aerodynamics couple them).
const Model& model() {
  static const Model m = [] {
    Model r;
    const auto mesh = wing_400();
    const int n = mesh.n_panel(), nm = 10;
    auto shape = [&](int i, double x, double y, double& h, double& dhdx) {
      const double eta = y / 8.0, xea = 0.8 + 0.19 * y;
      if (i < 5) {
        h = std::pow(eta, i + 2);
        dhdx = 0.0;
      } else {
        h = (x - xea) * std::pow(eta, i - 4);
        dhdx = std::pow(eta, i - 4);
      }
    };
    Eigen::MatrixXd h(n, nm), s(n, nm), hl(n, nm);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < nm; ++i) {
        const auto& p = mesh.panels[j];
        const Eigen::Vector3d f = 0.5 * (p.vortex_a + p.vortex_b);
        double d = 0.0;
        shape(i, p.control_point.x(), p.control_point.y(), h(j, i), s(j, i));
        shape(i, f.x(), f.y(), hl(j, i), d);
      }
    const double b = 0.75;
    aero::DlmOptions o;
    o.mach = 0.6;
    o.reference_semichord = b;
    r.gaf.mach = o.mach;
    r.gaf.reference_semichord = b;
    for (int i = 0; i < 15; ++i) r.gaf.k.push_back(i == 0 ? 0.0 : 0.02 * std::pow(1.3, i));
    const auto D = aero::doublet_lattice_aic_set(mesh, r.gaf.k, o);
    Eigen::VectorXd area(n);
    for (int j = 0; j < n; ++j) area[j] = mesh.panels[j].area;
    for (std::size_t i = 0; i < r.gaf.k.size(); ++i) {
      const Eigen::MatrixXcd wv = s.cast<cd>() + cd(0.0, r.gaf.k[i] / b) * h.cast<cd>();
      r.gaf.q.push_back(hl.transpose().cast<cd>() * area.asDiagonal() * D[i].partialPivLu().solve(wv));
    }
    r.structure.mass = Eigen::MatrixXd::Identity(nm, nm) * 50.0;
    r.structure.stiffness = Eigen::MatrixXd::Zero(nm, nm);
    for (int i = 0; i < nm; ++i) r.structure.stiffness(i, i) = 50.0 * std::pow(2.0 * std::numbers::pi * (2.0 + 3.0 * i), 2);
    return r;
  }();
  return m;
}

void BM_Flutter(benchmark::State& state) {
  const Model& m = model();
  aeroelastic::FlutterOptions o;
  o.method = static_cast<aeroelastic::FlutterMethod>(state.range(0));
  o.pk_continuation = state.range(1) == 1;
  if (o.method == aeroelastic::FlutterMethod::kPK) state.SetLabel(o.pk_continuation ? "continuation" : "state matrix");
  o.densities = {0.5};
  for (int i = 0; i < 200; ++i) o.velocities.push_back(20.0 + 2.0 * i);
  if (o.method == aeroelastic::FlutterMethod::kK || o.method == aeroelastic::FlutterMethod::kKE)
    for (int i = 0; i < 200; ++i) o.reduced_frequencies.push_back(0.02 + 0.005 * i);
  long iterations = 0;
  for (auto _ : state) {
    const auto r = aeroelastic::solve_flutter(m.structure, m.gaf, o);
    iterations = 0;
    for (const auto& br : r.branches)
      for (const auto& p : br.points) iterations += p.iterations;
    benchmark::DoNotOptimize(r.branches.data());
  }
  state.counters["pk_iterations"] = static_cast<double>(iterations);
  state.counters["points"] = 200 * 10;
}
// The whole chain on a 60-node cantilever beam (59 exact elements, uniform, bending-torsion
// coupled by a CG offset) and a 10 x 40-box wing: modes (10) -> beam spline -> DLM set at 15 k
// -> GAF -> PK at 200 velocities. range(0): 0 = everything, 1 = from the GAF on (flutter only).
void BM_Chain(benchmark::State& state) {
  structure::Model m;
  const int n_el = 59;
  for (int i = 0; i <= n_el; ++i) {
    structure::Node nd;
    nd.id = {i + 1};
    nd.position = {1.0 + 0.19 * 8.0 * i / n_el, 8.0 * i / n_el, 0.0};
    m.nodes.push_back(nd);
  }
  for (int i = 0; i < n_el; ++i) {
    structure::BeamElement e;
    e.id = {i + 1};
    e.node_a = {i + 1};
    e.node_b = {i + 2};
    e.properties.EA = Polynomial{1e9};
    e.properties.EI_yy = e.properties.EI_zz = Polynomial{2e6};
    e.properties.GJ = Polynomial{1.5e6};
    e.properties.mass = Polynomial{40.0};
    e.properties.mass_inertia_cg = Polynomial{8.0};
    e.properties.cg_y = Polynomial{0.15};
    m.beams.push_back(e);
  }
  m.supports.push_back({structure::NodeId{1}, {true, true, true, true, true, true}});
  m.reindex();
  const auto mesh = wing_400();
  std::vector<double> ks;
  for (int i = 0; i < 15; ++i) ks.push_back(i == 0 ? 0.0 : 0.02 * std::pow(1.3, i));
  aero::DlmOptions o;
  o.mach = 0.6;
  o.reference_semichord = 0.75;
  aeroelastic::FlutterOptions fo;
  fo.densities = {0.5};
  for (int i = 0; i < 200; ++i) fo.velocities.push_back(20.0 + 2.0 * i);
  auto gaf_of = [&] {
    const structure::AssembledModel am(m);
    structure::ModesOptions mo;
    mo.n_modes = 10;
    const auto modes = structure::solve_modes(am, mo);
    aeroelastic::BeamSpline sp;
    sp.name = "wing";
    for (int j = 0; j < mesh.n_panel(); ++j) sp.panels.push_back(j);
    for (const auto& nd : m.nodes) sp.nodes.push_back(nd.id);
    sp.axis_point = m.nodes.front().position;
    sp.axis_direction = m.nodes.back().position - m.nodes.front().position;
    const auto tr = aeroelastic::build_spline_transfer(mesh, m, {}, {sp});
    const auto mm = aeroelastic::modal_model_from_modes(modes, tr);
    return std::make_pair(mm.structure,
                          aeroelastic::generalized_aerodynamic_forces(
                              mm.shapes, mesh, aero::doublet_lattice_aic_set(mesh, ks, o), ks, o.mach, o.reference_semichord));
  };
  const bool flutter_only = state.range(0) == 1;
  const auto pre = flutter_only ? gaf_of() : std::pair<aeroelastic::ModalStructure, aeroelastic::GafTable>{};
  for (auto _ : state) {
    const auto [s, g] = flutter_only ? pre : gaf_of();
    const auto r = aeroelastic::solve_flutter(s, g, fo);
    benchmark::DoNotOptimize(r.branches.data());
  }
  state.counters["boxes"] = mesh.n_panel();
  state.counters["nodes"] = static_cast<double>(m.nodes.size());
}
}  // namespace

BENCHMARK(BM_Chain)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Flutter)
    ->Args({static_cast<int>(aeroelastic::FlutterMethod::kPK), 0})
    ->Args({static_cast<int>(aeroelastic::FlutterMethod::kPK), 1})
    ->Args({static_cast<int>(aeroelastic::FlutterMethod::kK), 0})
    ->Args({static_cast<int>(aeroelastic::FlutterMethod::kKE), 0})
    ->Args({static_cast<int>(aeroelastic::FlutterMethod::kPRational), 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
