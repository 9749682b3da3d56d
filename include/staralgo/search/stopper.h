// Stopper: when a search stops — the one object both engines ask (as Stockfish's time manager
// and lc0's stoppers are). It owns the budget (deadline, iteration or node cap), the stop flag
// the workers share, and how often the clock is read.
//
// One worker is the timekeeper: it calls poll() once per unit of work (an iteration, a playout
// step, a node); poll() reads the clock every k-th call, k adapted so that reads come about
// every kPollNs of work (a clock read costs ~20 ns, a unit 0.1-10 us), and sets the flag once
// the deadline has passed. The other workers only read the flag (stopped()). Caps count units:
// share() splits a cap over workers that must stay deterministic (root parallelism), claim()
// draws from one counter shared by all (tree parallelism).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "staralgo/core/budget.h"
#include "staralgo/core/clock.h"

namespace staralgo::search {

class Stopper {
 public:
  /// Target time between two clock reads of the timekeeper.
  static constexpr std::int64_t kPollNs = 2000;
  static constexpr std::uint64_t kMaxStride = 256;

  /// Arms the stopper for one search. Not concurrent with the workers.
  void start(const SearchBudget& budget) noexcept {
    budget_ = budget;
    stop_.store(false, std::memory_order_relaxed);
    claimed_.store(0, std::memory_order_relaxed);
    stride_ = 1;
    since_ = 0;
    last_ns_ = now_ns();
  }
  const SearchBudget& budget() const noexcept { return budget_; }

  /// Any worker: whether the search must stop.
  bool stopped() const noexcept { return stop_.load(std::memory_order_relaxed); }
  /// Any worker: stops every worker at its next check.
  void stop() noexcept { stop_.store(true, std::memory_order_relaxed); }

  /// The timekeeper, once per unit of work: true when the search must stop. Reads the clock
  /// every stride-th call and adapts the stride to the measured cost of a unit.
  bool poll() noexcept {
    if (stopped()) return true;
    if (!budget_.has_deadline() || ++since_ < stride_) return false;
    const std::int64_t t = now_ns();
    if (t >= budget_.deadline_ns) {
      stop();
      return true;
    }
    const std::int64_t per_unit = std::max<std::int64_t>(1, (t - last_ns_) / static_cast<std::int64_t>(since_));
    stride_ = std::clamp<std::uint64_t>(static_cast<std::uint64_t>(kPollNs / per_unit), 1, kMaxStride);
    last_ns_ = t;
    since_ = 0;
    return false;
  }
  /// A worker's unit check: the timekeeper polls, the others read the flag.
  bool check(bool timekeeper) noexcept { return timekeeper ? poll() : stopped(); }

  /// The cap's share of worker `w` of `n` (0 when there is no cap): the first cap % n workers
  /// take one more.
  std::uint64_t share(int w, int n) const noexcept {
    if (!budget_.iterations) return 0;
    const auto un = static_cast<std::uint64_t>(n);
    return budget_.iterations / un + (static_cast<std::uint64_t>(w) < budget_.iterations % un ? 1 : 0);
  }
  /// True when `done` units reach a share (or the cap) `limit`; 0 means no cap.
  static bool reached(std::uint64_t done, std::uint64_t limit) noexcept { return limit != 0 && done >= limit; }
  /// Shared cap: claims one unit; false (and the flag set) once the cap is used up.
  bool claim() noexcept {
    if (!budget_.iterations) return true;
    if (claimed_.fetch_add(1, std::memory_order_relaxed) < budget_.iterations) return true;
    stop();
    return false;
  }

 private:
  // Three cache lines: what every worker reads at every check (the budget, the flag), the
  // counter tree-parallel workers all write, and the timekeeper's own counters, which it writes
  // at every poll. With the flag on the timekeeper's line, each ++since_ took the line from the
  // other workers, whose next check took it back: two workers ran 0.90 of the parallel ceiling.
  static constexpr std::size_t kLine = 64;
  alignas(kLine) SearchBudget budget_;
  std::atomic<bool> stop_{false};
  alignas(kLine) std::atomic<std::uint64_t> claimed_{0};
  alignas(kLine) std::uint64_t stride_ = 1;  // the timekeeper's own (never touched by other workers)
  std::uint64_t since_ = 0;
  std::int64_t last_ns_ = 0;
};

}  // namespace staralgo::search
