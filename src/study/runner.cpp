// The thread runner of a study (see runner.hpp).
#include "brace/study/runner.hpp"

#include <cstdlib>

#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <mutex>
#include <sstream>

#include "brace/core/error.hpp"
#include "brace/core/timing.hpp"
#include "brace/study/mpi_runner.hpp"

// OpenBLAS' thread control, when OpenBLAS is the BLAS linked (weak: absent otherwise).
extern "C" {
void openblas_set_num_threads(int) __attribute__((weak));
int openblas_get_num_threads() __attribute__((weak));
}

namespace brace::study {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

SerialKernels::SerialKernels() {
  eigen_threads_ = Eigen::nbThreads();
  Eigen::setNbThreads(1);
  if (openblas_get_num_threads != nullptr && openblas_set_num_threads != nullptr) {
    blas_threads_ = openblas_get_num_threads();
    openblas_set_num_threads(1);
  }
  max_levels_ = omp_get_max_active_levels();
  omp_set_max_active_levels(1);
}

SerialKernels::~SerialKernels() {
  Eigen::setNbThreads(eigen_threads_);
  if (blas_threads_ > 0 && openblas_set_num_threads != nullptr) openblas_set_num_threads(blas_threads_);
  omp_set_max_active_levels(max_levels_);
}

bool launched_under_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

namespace detail {

std::vector<PointResult> check_completed(const Study& study, const std::vector<PointResult>& completed) {
  const std::size_t n_out = resolved_outputs(study).size();
  std::map<int, PointResult> by_index;
  for (const auto& p : completed) {
    const std::string what = "restart: finished point " + std::to_string(p.index);
    if (p.index < -1 || p.index >= static_cast<int>(study.sample.size()))
      throw ArgumentError(what + " is not in the study (" + std::to_string(study.sample.size()) + " points)");
    if (p.index >= 0) {
      if (p.parameters != study.sample.points[static_cast<std::size_t>(p.index)])
        throw ArgumentError(what +
                            " has other parameter values than the study's point: the journal belongs to "
                            "another study (remove it or run without restart)");
      if (p.outputs.size() != n_out)
        throw ArgumentError(what + " has " + std::to_string(p.outputs.size()) + " outputs, the study " +
                            std::to_string(n_out));
    } else if (p.outputs.size() != 1) {
      throw ArgumentError(what + " (the reference) must have one output");
    }
    by_index[p.index] = p;  // a later line for the same index wins
  }
  std::vector<PointResult> r;
  for (auto& [k, v] : by_index) r.push_back(std::move(v));
  return r;
}

std::optional<double> reference_speed(const Study& study, const std::optional<PointResult>& reference) {
  if (study.reference_speed) return study.reference_speed;
  if (reference && !reference->outputs.empty()) return reference->outputs[0];
  return std::nullopt;
}

StudyResult assemble(const Study& study, std::vector<PointResult> points, std::optional<PointResult> reference,
                     std::optional<double> v_ref) {
  StudyResult r;
  r.name = study.name;
  r.parameter_names = study.sample.names;
  r.output_names = resolved_outputs(study);
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  r.points = std::move(points);
  r.reference = std::move(reference);
  r.reference_speed = v_ref;
  r.n_total = static_cast<int>(study.sample.size());
  for (const auto& p : r.points) {
    r.n_failed += p.status == PointStatus::kFailed;
    r.n_partial += p.status == PointStatus::kPartial;
  }
  r.complete = static_cast<int>(r.points.size()) == r.n_total;
  return r;
}

}  // namespace detail

StudyResult run_study(const Study& study, const RunnerOptions& options) {
  study.validate();
  const auto t_start = Clock::now();
  const std::vector<PointResult> done = detail::check_completed(study, options.completed);
  // share_aic_cache false: a fresh cache per point (point_cache), nothing reused between points.
  const bool share = options.share_aic_cache;
  const std::shared_ptr<aero::AicCache> cache = !share              ? nullptr
                                                : options.aic_cache ? options.aic_cache
                                                                    : std::make_shared<aero::AicCache>();
  const long hits0 = share ? cache->hits() : 0, misses0 = share ? cache->misses() : 0;
  const auto point_cache = [&] { return share ? cache : std::make_shared<aero::AicCache>(); };
  long own_hits = 0, own_misses = 0;  // without sharing: the sum of the points' own counts
  const int threads = std::max(1, options.threads > 0 ? options.threads : omp_get_max_threads());

  std::vector<PointResult> finished;
  std::optional<PointResult> reference;
  std::vector<char> have(study.sample.size(), 0);
  for (const auto& p : done) {
    if (p.index < 0) {
      reference = p;
    } else {
      have[static_cast<std::size_t>(p.index)] = 1;
      finished.push_back(p);
    }
  }
  std::vector<int> todo;
  for (std::size_t i = 0; i < have.size(); ++i)
    if (!have[i]) todo.push_back(static_cast<int>(i));

  std::mutex lock;
  bool stop = false;
  std::exception_ptr failure;
  int computed = 0;
  double point_seconds = 0.0;
  Progress pr;
  pr.total = static_cast<int>(study.sample.size());
  pr.resumed = static_cast<int>(finished.size());
  pr.done = pr.resumed;
  for (const auto& p : finished) {
    pr.failed += p.status == PointStatus::kFailed;
    pr.partial += p.status == PointStatus::kPartial;
  }
  // Called under `lock`.
  auto record = [&](PointResult p) {
    ++computed;
    point_seconds += p.seconds;
    own_hits += p.aic_hits;
    own_misses += p.aic_misses;
    try {
      if (options.on_point && !options.on_point(p)) stop = true;
    } catch (...) {  // e.g. the journal cannot be written: stop, rethrow after the loop
      if (!failure) failure = std::current_exception();
      stop = true;
    }
    if (options.max_new_points && computed >= *options.max_new_points) stop = true;
    if (p.index >= 0) {
      ++pr.done;
      pr.failed += p.status == PointStatus::kFailed;
      pr.partial += p.status == PointStatus::kPartial;
      pr.last_index = p.index;
      pr.elapsed = seconds_since(t_start);
      const int n_new = pr.done - pr.resumed;
      pr.rate = pr.elapsed > 0.0 ? n_new / pr.elapsed : 0.0;
      pr.remaining = pr.rate > 0.0 ? (pr.total - pr.done) / pr.rate : 0.0;
      finished.push_back(std::move(p));
      if (options.progress) options.progress(pr);
    }
  };

  {
    const SerialKernels serial;
    if (study.reference_from_base && !study.reference_speed && !reference &&
        !(options.max_new_points && *options.max_new_points <= 0)) {
      omp_set_num_threads(1);
      PointResult p = evaluate_point(study, -1, {}, std::nullopt, point_cache());
      reference = p;
      std::lock_guard<std::mutex> g(lock);
      record(std::move(p));
    }
    const std::optional<double> v_ref = detail::reference_speed(study, reference);
    if (options.max_new_points && computed >= *options.max_new_points) stop = true;
    std::atomic<std::size_t> next{0};
    const int n_threads = std::min<int>(threads, std::max<int>(1, static_cast<int>(todo.size())));
#pragma omp parallel num_threads(n_threads)
    {
      omp_set_num_threads(1);  // everything inside a point is serial (this thread's ICV)
      for (;;) {
        {
          std::lock_guard<std::mutex> g(lock);
          if (stop) break;
        }
        const std::size_t k = next.fetch_add(1);
        if (k >= todo.size()) break;
        const int i = todo[k];
        PointResult p =
            evaluate_point(study, i, study.sample.points[static_cast<std::size_t>(i)], v_ref, point_cache());
        std::lock_guard<std::mutex> g(lock);
        record(std::move(p));
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
  StudyResult r = detail::assemble(study, std::move(finished), reference, detail::reference_speed(study, reference));
  r.n_resumed = pr.resumed;
  r.n_computed = computed;
  r.threads = threads;
  r.aic_hits = share ? cache->hits() - hits0 : own_hits;
  r.aic_misses = share ? cache->misses() - misses0 : own_misses;
  r.aic_sets = share ? cache->size() : 0;  // without sharing each point's cache is gone
  r.aic_bytes = share ? cache->bytes() : 0;
  r.aic_evictions = share ? cache->evictions() : 0;
  r.seconds = seconds_since(t_start);
  r.point_seconds = point_seconds;
  return r;
}

std::string StudyResult::report() const {
  std::ostringstream os;
  os.precision(4);
  os << "study '" << name << "': " << points.size() << " of " << n_total << " points finished (" << n_computed
     << " computed now, " << n_resumed << " from the journal), " << n_failed << " failed, " << n_partial << " partial"
     << (complete ? "" : " -- INCOMPLETE, rerun with --restart") << "\n";
  os << "  " << threads << " thread(s) x " << ranks << " rank(s); " << seconds << " s wall";
  if (n_computed > 0) os << ", " << point_seconds / n_computed << " s per point";
  os << "\n  reuse: AIC sets " << aic_hits << " reused, " << aic_misses << " computed (" << aic_sets << " held, "
     << static_cast<double>(aic_bytes) / (1024.0 * 1024.0) << " MiB; " << aic_evictions
     << " dropped to stay within the cache's limit); points from the journal " << n_resumed << "\n";
  if (reference_speed) os << "  V_ref = " << *reference_speed << " m/s\n";
  return os.str();
}

}  // namespace brace::study
