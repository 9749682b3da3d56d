// SearchBudget: when an anytime search must stop — a wall-clock deadline, an iteration (or node)
// cap, or both, whichever comes first. Kept apart from algorithm parameters (as Stockfish keeps
// its LimitsType apart from its options): parameters say how to search, the budget how long.
#pragma once

#include <cstdint>
#include <limits>

#include "staralgo/core/clock.h"

namespace staralgo {

struct SearchBudget {
  /// Absolute deadline on now_ns(); INT64_MAX = none.
  std::int64_t deadline_ns = std::numeric_limits<std::int64_t>::max();
  /// Iterations (MCTS) or nodes (Negamax); 0 = none. Capped runs with a seed are deterministic.
  std::uint64_t iterations = 0;

  bool has_deadline() const noexcept { return deadline_ns != std::numeric_limits<std::int64_t>::max(); }
  bool unbounded() const noexcept { return !has_deadline() && iterations == 0; }

  /// A budget of `us` microseconds from now.
  static SearchBudget micros(std::int64_t us) noexcept {
    SearchBudget b;
    b.deadline_ns = now_ns() + us * 1000;
    return b;
  }
  static SearchBudget millis(double ms) noexcept { return micros(static_cast<std::int64_t>(ms * 1000.0)); }
  static SearchBudget capped(std::uint64_t n) noexcept {
    SearchBudget b;
    b.iterations = n;
    return b;
  }
  SearchBudget& with_iterations(std::uint64_t n) noexcept {
    iterations = n;
    return *this;
  }
};

}  // namespace staralgo
