// The monotonic clock every budget is measured on.
//
// A read costs about 20 ns here (steady_clock through the vDSO); the searches read it every k
// iterations, with k adapted to the measured iteration time, never per node.
#pragma once

#include <chrono>
#include <cstdint>

namespace staralgo {

/// Nanoseconds on a monotonic clock with an unspecified epoch.
inline std::int64_t now_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// Measures elapsed time from its construction (or the last restart).
class Stopwatch {
 public:
  Stopwatch() noexcept : start_(now_ns()) {}
  void restart() noexcept { start_ = now_ns(); }
  std::int64_t elapsed_ns() const noexcept { return now_ns() - start_; }
  std::int64_t elapsed_us() const noexcept { return elapsed_ns() / 1000; }
  double elapsed_ms() const noexcept { return static_cast<double>(elapsed_ns()) / 1e6; }

 private:
  std::int64_t start_;
};

}  // namespace staralgo
