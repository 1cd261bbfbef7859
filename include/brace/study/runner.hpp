#pragma once
/// \file
/// Runs the points of a study in parallel on the cores of one machine (OpenMP threads), with
/// one AIC cache shared by every point, restart from already finished points, and progress
/// reports. (MPI ranks: mpi_runner.hpp.)
///
/// Parallelism without oversubscription: the points are distributed dynamically (each thread
/// takes the next unstarted index) over `threads` OpenMP threads; while they run, everything
/// inside a point is serial: omp_set_num_threads(1) in each worker (the nested regions of the
/// DLM, the VLM fill, ... get one thread), Eigen::setNbThreads(1), openblas_set_num_threads(1)
/// (when OpenBLAS is linked) and max active levels 1; the previous values are restored after.
/// Each point's arithmetic is therefore the same whatever the thread (or rank) count: the
/// table is bit-identical for 1, 2, ... threads. An AIC cache hit returns the matrices a fresh
/// computation would (aero::AicCache), so reuse does not change results either.
///
/// Restart: `completed` holds finished points (from the journal, results.hpp); they are not
/// recomputed. `on_point` is called for each newly finished point, one at a time (under a
/// lock), in completion order: the caller appends it to the journal there. The final table is
/// sorted by index, so an interrupted and resumed study gives the same table as one run.

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brace/study/study.hpp"

namespace brace::study {

struct Progress {
  int total = 0;           ///< points in the study
  int done = 0;            ///< finished (resumed ones included)
  int failed = 0;          ///< of done: status failed
  int partial = 0;         ///< of done: status partial
  int resumed = 0;         ///< of done: from `completed`
  double elapsed = 0.0;    ///< [s] since the run started
  double rate = 0.0;       ///< points computed per second in this run
  double remaining = 0.0;  ///< estimated [s] to go (0 when unknown)
  int last_index = -1;     ///< the point just finished
};

struct RunnerOptions {
  int threads = 0;                     ///< 0: omp_get_max_threads(); points run in parallel on this many threads
  std::vector<PointResult> completed;  ///< finished points to reuse (restart); index -1 = reference
  /// Stop after computing this many new points (points already started finish): for tests and
  /// for running a study in parts. Empty: run all.
  std::optional<int> max_new_points;
  /// Called after each newly computed point (serialised); returning false stops the study as
  /// max_new_points does.
  std::function<bool(const PointResult&)> on_point;
  std::function<void(const Progress&)> progress;
  std::shared_ptr<aero::AicCache> aic_cache;  ///< empty: a new cache for the run
  /// false: no reuse between points (to measure what reuse saves): every point gets its own
  /// fresh aero::AicCache (aic_cache is then unused); the cases of one point (with / without
  /// P Kg) still share theirs. StudyResult's AIC counts are then the sums of the points' own.
  bool share_aic_cache = true;
};

struct StudyResult {
  std::string name;
  std::vector<std::string> parameter_names, output_names;
  std::vector<PointResult> points;        ///< finished points sorted by index (all, when complete)
  std::optional<PointResult> reference;   ///< the base point when V_ref comes from it
  std::optional<double> reference_speed;  ///< V_ref used for the ratios [m/s]
  int n_total = 0, n_computed = 0, n_resumed = 0, n_failed = 0, n_partial = 0;
  bool complete = false;  ///< every point finished
  int threads = 1;
  int ranks = 1;
  long aic_hits = 0, aic_misses = 0;         ///< of the shared cache over the points computed in this run
  std::size_t aic_sets = 0;                  ///< sets held by the cache at the end
  std::size_t aic_bytes = 0;                 ///< their memory [bytes] (aero::AicCache::set_max_bytes bounds it)
  long aic_evictions = 0;                    ///< sets the cache dropped to stay within its limit
  double seconds = 0.0;                      ///< wall time of this run
  double point_seconds = 0.0;                ///< sum of the computed points' wall times
  [[nodiscard]] std::string report() const;  ///< a few lines: counts, reuse, time per point
};

/// Validates the study (Study::validate) and runs it. Throws ArgumentError for an invalid study
/// or a `completed` point that does not belong to it (index out of range, other parameter
/// values, other output count). A failing point never throws: it is recorded (kFailed).
[[nodiscard]] StudyResult run_study(const Study& study, const RunnerOptions& options = {});

/// The serial-inside guard of the file comment (RAII): sets Eigen, OpenBLAS and OpenMP to
/// one thread for its lifetime and restores them. Use one per process-wide parallel loop.
class SerialKernels {
 public:
  SerialKernels();
  ~SerialKernels();
  SerialKernels(const SerialKernels&) = delete;
  SerialKernels& operator=(const SerialKernels&) = delete;

 private:
  int eigen_threads_ = 1, blas_threads_ = -1, max_levels_ = 1;
};

/// Internal pieces shared with the MPI runner.
namespace detail {
/// Checks `completed` against the study; returns them by index (-1 first).
std::vector<PointResult> check_completed(const Study& study, const std::vector<PointResult>& completed);
/// Builds the StudyResult (sorted points, counts) from finished points.
StudyResult assemble(const Study& study, std::vector<PointResult> points, std::optional<PointResult> reference,
                     std::optional<double> v_ref);
/// V_ref from the study (given) or from the reference point.
std::optional<double> reference_speed(const Study& study, const std::optional<PointResult>& reference);
}  // namespace detail

}  // namespace brace::study
