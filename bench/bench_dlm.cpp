// Doublet-lattice benchmarks: the complex AIC set of N = 1,000 panels at 10 reduced
// frequencies (the target: "a few seconds on 2 cores"), for the classic DLM
// (quadratic and quartic numerators), with the vortex-lattice fill of the same mesh as the
// baseline measured in the same run, the seed's DLM (Gauss points by Table 4.1), doublet hybrid
// (Table 4.3) and doublet-point methods on the same mesh and frequencies (their *_set functions:
// steady parts once per pair), and the kernel evaluation alone per method. Counter
// kernel_evals_per_pair: kernel evaluations per (receiver, sending panel) pair and frequency,
// images included.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <Eigen/Dense>
#include <vector>

#include "brace/aero/doublet_lattice.hpp"
#include "brace/aero/doublet_point.hpp"
#include "brace/aero/kernel.hpp"
#include "brace/aero/seed_doublet_lattice.hpp"
#include "brace/aero/vortex_lattice.hpp"
#include "brace/core/dense_lu.hpp"

using namespace brace;

namespace {
// A swept, tapered wing (AR about 8) as a symmetric half model, nc x ns panels.
geometry::Mesh wing(int nc, int ns) {
  geometry::LiftingSurface w;
  w.name = "wing";
  geometry::Section root, tip;
  root.chord = 2.0;
  tip.leading_edge = {2.0, 8.0, 0.5};
  tip.chord = 0.8;
  w.sections = {root, tip};
  w.chordwise = {geometry::Spacing::Kind::kUniform, nc, {}};
  w.spanwise = {{geometry::Spacing::Kind::kCosine, ns, {}}};
  return geometry::build_mesh({w}, geometry::Symmetry::kSymmetric);
}
geometry::Mesh wing_1000() { return wing(10, 100); }

const std::vector<double> kTen{0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0};

void BM_VlmFill1000(benchmark::State& state) {
  const geometry::Mesh mesh = wing_1000();
  for (auto _ : state) {
    const Eigen::MatrixXcd d = aero::doublet_lattice_aic(mesh, 0.0, {});  // k = 0: the VLM part only
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["panels"] = mesh.n_panel();
}

void BM_DlmSet1000(benchmark::State& state) {
  const geometry::Mesh mesh = wing_1000();
  aero::DlmOptions o;
  o.mach = 0.8;
  o.reference_semichord = 0.7;
  o.approximation =
      state.range(0) == 4 ? aero::DlmOptions::Approximation::kQuartic : aero::DlmOptions::Approximation::kQuadratic;
  o.simd = state.range(1) == 1;
  state.SetLabel(o.simd ? "SIMD" : "scalar");
  for (auto _ : state) {
    const auto set = aero::doublet_lattice_aic_set(mesh, kTen, o);
    benchmark::DoNotOptimize(set.front().data());
  }
  const double n = mesh.n_panel();
  const double samples = state.range(0) == 4 ? 5 : 3;
  // images double the sending lines of a symmetric half model
  state.counters["kernel_evals"] = 2.0 * n * n * samples * static_cast<double>(kTen.size());
  state.counters["kernel_evals_per_s"] = benchmark::Counter(2.0 * n * n * samples * static_cast<double>(kTen.size()),
                                                            benchmark::Counter::kIsIterationInvariantRate);
  state.counters["kernel_evals_per_pair"] = 2.0 * samples;  // at omega; the steady samples once per pair
}

// Scaling in N and threads: the quartic SIMD set of N = 1,000 (10 x 100), 2,000 (20 x 100) and
// 4,000 (20 x 200) panels at the ten k, on range(1) threads.
void BM_DlmScaling(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const geometry::Mesh mesh = n == 1000 ? wing(10, 100) : n == 2000 ? wing(20, 100) : wing(20, 200);
  aero::DlmOptions o;
  o.mach = 0.8;
  o.reference_semichord = 0.7;
  o.approximation = aero::DlmOptions::Approximation::kQuartic;
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    const auto set = aero::doublet_lattice_aic_set(mesh, kTen, o);
    benchmark::DoNotOptimize(set.front().data());
  }
  omp_set_num_threads(threads_before);
  const double np = mesh.n_panel();
  state.counters["panels"] = np;
  state.counters["threads"] = static_cast<double>(state.range(1));
  state.counters["kernel_evals"] = 2.0 * np * np * 5.0 * static_cast<double>(kTen.size());
}

// The solve of Q(k): one LU (zgetrf) and its condition estimate (zgecon) per k, then the
// pressures of 10 right-hand sides (zgetrs), for the ten 1,000 x 1,000 matrices.
void BM_DlmSolve1000(benchmark::State& state) {
  const geometry::Mesh mesh = wing_1000();
  aero::DlmOptions o;
  o.mach = 0.8;
  o.reference_semichord = 0.7;
  const auto set = aero::doublet_lattice_aic_set(mesh, kTen, o);
  const Eigen::MatrixXcd W = Eigen::MatrixXcd::Random(mesh.n_panel(), 10);
  for (auto _ : state) {
    for (const auto& D : set) {
      const auto f = factorise(D);
      const Eigen::MatrixXcd cp = f.lu.solve(W);
      benchmark::DoNotOptimize(cp.data());
    }
  }
  const double n = mesh.n_panel();
  state.counters["lu_flops"] = static_cast<double>(kTen.size()) * 8.0 / 3.0 * n * n * n;  // complex LU, real flops
}

// The machine's floating-point peak as BLAS reaches it: a 2,000 x 2,000 dgemm (2 n^3 flops) on
// the threads OpenBLAS uses.
void BM_Dgemm2000(benchmark::State& state) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Random(2000, 2000), B = Eigen::MatrixXd::Random(2000, 2000);
  Eigen::MatrixXd C(2000, 2000);
  for (auto _ : state) {
    C.noalias() = A * B;
    benchmark::DoNotOptimize(C.data());
  }
  state.counters["flops"] = 2.0 * 2000.0 * 2000.0 * 2000.0;
}

// The seed's methods on the same mesh, Mach number and frequencies: range(0) = 0 seed DLM,
// 1 DHM, 2 DPM.
void BM_SeedSet1000(benchmark::State& state) {
  const geometry::Mesh mesh = wing_1000();
  constexpr double kMach = 0.8, kB = 0.7;
  aero::KernelCount count;
  for (auto _ : state) {
    count = {};
    std::vector<Eigen::MatrixXcd> set;
    if (state.range(0) == 0) {
      aero::SeedDlmOptions o;
      o.mach = kMach;
      o.reference_semichord = kB;
      set = aero::seed_doublet_lattice_aic_set(mesh, kTen, o, {}, &count);
    } else if (state.range(0) == 1) {
      aero::DhmOptions o;
      o.mach = kMach;
      o.reference_semichord = kB;
      set = aero::doublet_hybrid_aic_set(mesh, kTen, o, {}, &count);
    } else {
      aero::DpmOptions o;
      o.mach = kMach;
      o.reference_semichord = kB;
      set = aero::doublet_point_aic_set(mesh, kTen, o, {}, &count);
    }
    benchmark::DoNotOptimize(set.front().data());
  }
  state.SetLabel(state.range(0) == 0 ? "seed DLM" : state.range(0) == 1 ? "DHM" : "DPM");
  state.counters["kernel_evals"] = static_cast<double>(count.evaluations);
  state.counters["kernel_evals_per_pair"] = static_cast<double>(count.evaluations) / static_cast<double>(count.pairs);
  state.counters["kernel_evals_per_s"] =
      benchmark::Counter(static_cast<double>(count.evaluations), benchmark::Counter::kIsIterationInvariantRate);
}

// One kernel evaluation (I1 and I2 and the K1, K2 assembly) per iteration, cycling over a
// spread of receiving points (u1 in about [-5, 5]); range(1) = 1: the Laplace-domain overload
// at s/U = (0.1 + i) 1.3.
void BM_Kernel(benchmark::State& state) {
  const auto method = static_cast<aero::KernelIntegrals>(state.range(0));
  const bool laplace = state.range(1) == 1;
  int i = 0;
  for (auto _ : state) {
    const double x0 = -1.0 + 2.0 * (i % 97) / 97.0, y0 = 0.05 + 0.5 * (i % 89) / 89.0;
    const aero::KernelParts k = laplace
                                    ? aero::landahl_kernel(x0, y0, 0.05, std::complex<double>(0.13, 1.3), 0.8, method)
                                    : aero::landahl_kernel(x0, y0, 0.05, 1.3, 0.8, method);
    benchmark::DoNotOptimize(k);
    ++i;
  }
}
}  // namespace

BENCHMARK(BM_VlmFill1000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DlmSet1000)->Args({2, 0})->Args({2, 1})->Args({4, 0})->Args({4, 1})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_SeedSet1000)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Kernel)
    ->Args({static_cast<int>(aero::KernelIntegrals::kDesmarais), 0})
    ->Args({static_cast<int>(aero::KernelIntegrals::kDesmarais), 1})
    ->Args({static_cast<int>(aero::KernelIntegrals::kLaschka), 0})
    ->Args({static_cast<int>(aero::KernelIntegrals::kSeries), 0})
    ->Args({static_cast<int>(aero::KernelIntegrals::kSeries), 1})
    ->Args({static_cast<int>(aero::KernelIntegrals::kQuadrature), 0})
    ->Unit(benchmark::kNanosecond);
BENCHMARK(BM_DlmScaling)
    ->Args({1000, 1})
    ->Args({1000, 2})
    ->Args({2000, 1})
    ->Args({2000, 2})
    ->Args({4000, 1})
    ->Args({4000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_DlmSolve1000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Dgemm2000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
