// Statistics every search result carries.
#pragma once

#include <cstdint>
#include <vector>

namespace staralgo::search {

struct SearchStats {
  std::uint64_t iterations = 0;    ///< completed iterations (MCTS) — or nodes (Negamax)
  std::uint64_t playouts = 0;      ///< playouts run to the horizon or the end
  std::uint64_t nodes = 0;         ///< tree nodes (MCTS) / nodes searched (Negamax)
  std::uint64_t reused_nodes = 0;  ///< nodes kept from the previous search (tree reuse)
  std::uint64_t arena_bytes = 0;   ///< bytes in arena blocks at the end
  std::uint64_t tt_hits = 0;       ///< Negamax transposition-table hits
  int max_depth = 0;               ///< deepest tree node / last completed Negamax depth
  std::int64_t horizon_frames = 0; ///< MCTS: the longest horizon its trees ended with (deepening), frames past the root
  std::int64_t elapsed_us = 0;
  int workers = 1;
  std::vector<std::uint64_t> worker_iterations;
  bool memory_capped = false;      ///< the arena cap stopped expansion
  bool aborted_iteration = false;  ///< the deadline cut an iteration short (its result discarded)
};

}  // namespace staralgo::search
