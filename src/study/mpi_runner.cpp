// A study across MPI ranks: master-worker dynamic load balancing (see mpi_runner.hpp).
#include "brace/study/mpi_runner.hpp"

#include <mpi.h>
#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "brace/core/error.hpp"
#include "brace/study/results.hpp"

namespace brace::study {

namespace {
constexpr int kTagRequest = 1;  // worker -> root: the finished row (journal line) or "" for the first request
constexpr int kTagAssign = 2;   // root -> worker: point index, or kStop
constexpr int kStop = -2;
using Clock = std::chrono::steady_clock;
}  // namespace

MpiSession::MpiSession() {
  if (!launched_under_mpi()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw Error("MPI: the library does not provide MPI_THREAD_SERIALIZED (rank 0 needs a dispatcher thread)");
    }
  }
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (!active_) return;
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Finalize();
}

StudyResult run_study_mpi(const Study& study, const RunnerOptions& options, const MpiSession& session) {
  if (!session.active() || session.size() == 1) {
    RunnerOptions o = options;
    o.threads = 1;
    return run_study(study, o);
  }
  study.validate();
  const auto t_start = Clock::now();
  // share_aic_cache false: a fresh cache per point, nothing reused between points (runner.hpp).
  const bool share = options.share_aic_cache;
  const std::shared_ptr<aero::AicCache> cache = !share              ? nullptr
                                                : options.aic_cache ? options.aic_cache
                                                                    : std::make_shared<aero::AicCache>();
  const long hits0 = share ? cache->hits() : 0, misses0 = share ? cache->misses() : 0;
  long own_hits = 0, own_misses = 0;  // without sharing: this rank's points' own counts
  // Evaluates a point on this rank (the only place points are computed).
  const auto evaluate = [&](int index, const std::vector<double>& x, std::optional<double> v) {
    PointResult p = evaluate_point(study, index, x, v, share ? cache : std::make_shared<aero::AicCache>());
    own_hits += p.aic_hits;
    own_misses += p.aic_misses;
    return p;
  };
  const bool root = session.rank() == 0;
  const SerialKernels serial;
  omp_set_num_threads(1);

  // V_ref: computed on rank 0 (or read from the journal), broadcast.
  std::vector<PointResult> finished;
  std::optional<PointResult> reference;
  std::vector<int> todo;
  int computed = 0;
  double point_seconds = 0.0;
  std::mutex lock;
  bool stop = false;
  Progress pr;
  auto record = [&](PointResult p) {  // under `lock`, rank 0
    ++computed;
    point_seconds += p.seconds;
    if (options.on_point && !options.on_point(p)) stop = true;
    if (options.max_new_points && computed >= *options.max_new_points) stop = true;
    if (p.index < 0) return;
    ++pr.done;
    pr.failed += p.status == PointStatus::kFailed;
    pr.partial += p.status == PointStatus::kPartial;
    pr.last_index = p.index;
    pr.elapsed = std::chrono::duration<double>(Clock::now() - t_start).count();
    pr.rate = pr.elapsed > 0.0 ? (pr.done - pr.resumed) / pr.elapsed : 0.0;
    pr.remaining = pr.rate > 0.0 ? (pr.total - pr.done) / pr.rate : 0.0;
    finished.push_back(std::move(p));
    if (options.progress) options.progress(pr);
  };
  if (root) {
    const auto done = detail::check_completed(study, options.completed);
    std::vector<char> have(study.sample.size(), 0);
    for (const auto& p : done) {
      if (p.index < 0) {
        reference = p;
      } else {
        have[static_cast<std::size_t>(p.index)] = 1;
        finished.push_back(p);
      }
    }
    for (std::size_t i = 0; i < have.size(); ++i)
      if (!have[i]) todo.push_back(static_cast<int>(i));
    pr.total = static_cast<int>(study.sample.size());
    pr.resumed = pr.done = static_cast<int>(finished.size());
    if (study.reference_from_base && !study.reference_speed && !reference) {
      PointResult p = evaluate(-1, {}, std::nullopt);
      reference = p;
      record(std::move(p));
    }
  }
  double vref_buf[2] = {0.0, 0.0};
  if (root) {
    const auto v = detail::reference_speed(study, reference);
    vref_buf[0] = v ? 1.0 : 0.0;
    vref_buf[1] = v ? *v : 0.0;
  }
  MPI_Bcast(vref_buf, 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  const std::optional<double> v_ref = vref_buf[0] != 0.0 ? std::optional<double>(vref_buf[1]) : std::nullopt;

  if (!root) {
    std::string row;
    for (;;) {
      MPI_Send(row.data(), static_cast<int>(row.size()), MPI_CHAR, 0, kTagRequest, MPI_COMM_WORLD);
      int index = kStop;
      MPI_Recv(&index, 1, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (index == kStop) break;
      const PointResult p = evaluate(index, study.sample.points[static_cast<std::size_t>(index)], v_ref);
      row = point_to_json_line(p);
    }
  } else {
    std::size_t next = 0;
    // The next index to compute, or -1 (under `lock`).
    auto take = [&]() -> int {
      if (stop || next >= todo.size()) return -1;
      return todo[next++];
    };
    std::exception_ptr failure;
    std::thread dispatcher([&] {
      try {
        int active = session.size() - 1;
        while (active > 0) {
          int flag = 0;
          MPI_Status st;
          MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &st);
          if (!flag) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            continue;
          }
          int count = 0;
          MPI_Get_count(&st, MPI_CHAR, &count);
          std::string row(static_cast<std::size_t>(count), '\0');
          MPI_Recv(row.data(), count, MPI_CHAR, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          int index = kStop;
          {
            std::lock_guard<std::mutex> g(lock);
            if (!row.empty()) record(point_from_json_line(row));
            const int i = take();
            if (i >= 0) index = i;
          }
          MPI_Send(&index, 1, MPI_INT, st.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
          if (index == kStop) --active;
        }
      } catch (...) {
        failure = std::current_exception();
      }
    });
    for (;;) {
      int i = -1;
      {
        std::lock_guard<std::mutex> g(lock);
        i = take();
      }
      if (i < 0) break;
      PointResult p = evaluate(i, study.sample.points[static_cast<std::size_t>(i)], v_ref);
      std::lock_guard<std::mutex> g(lock);
      record(std::move(p));
    }
    dispatcher.join();
    if (failure) std::rethrow_exception(failure);
  }
  long counts[2] = {share ? cache->hits() - hits0 : own_hits, share ? cache->misses() - misses0 : own_misses};
  long total[2] = {0, 0};
  MPI_Reduce(counts, total, 2, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  if (!root) {
    StudyResult r;
    r.name = study.name;
    r.ranks = session.size();
    return r;
  }
  StudyResult r = detail::assemble(study, std::move(finished), reference, v_ref);
  r.n_resumed = pr.resumed;
  r.n_computed = computed;
  r.threads = 1;
  r.ranks = session.size();
  r.aic_hits = total[0];
  r.aic_misses = total[1];
  r.aic_sets = share ? cache->size() : 0;
  r.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  r.point_seconds = point_seconds;
  return r;
}

}  // namespace brace::study
