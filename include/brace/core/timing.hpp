#pragma once
/// \file
/// Wall-clock timing of the stages of an analysis (reported in results, never used to decide).

#include <chrono>

namespace brace {

using SteadyClock = std::chrono::steady_clock;

/// Seconds elapsed since `t0` [s].
[[nodiscard]] inline double seconds_since(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

/// Started on construction; seconds() since then, restart() to begin a new stage.
class Stopwatch {
 public:
  Stopwatch() : t0_(SteadyClock::now()) {}
  [[nodiscard]] double seconds() const { return seconds_since(t0_); }
  /// The seconds of the stage that ends, and a new one begun.
  double restart() {
    const double s = seconds();
    t0_ = SteadyClock::now();
    return s;
  }

 private:
  SteadyClock::time_point t0_;
};

}  // namespace brace
