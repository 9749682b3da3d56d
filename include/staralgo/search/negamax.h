// Negamax: alpha-beta considering durations (ABCD), with iterative deepening, a transposition
// table and capped, ordered children — and negamax-classic, the plain fixed-depth minimax the
// original intended, for comparison and tests.
//
// Reference: D. Churchill, A. Saffidine and M. Buro, "Fast Heuristic Search for RTS Game Combat
// Scenarios", AIIDE 2012 (ABCD); the original's "Negamax" and what we do instead: docs/algorithms.md, "Negamax".
//
// The game sequentialises simultaneous decisions (kMax first at the root, then alternating along a
// path), so the search follows whoever the game says moves; the same player may move twice in a
// row, so values are kept from kMax's view and each node maximises or minimises explicitly
// ("always negate" is wrong with durations). Depth counts decisions. Leaves (depth
// 0, terminal, horizon) are valued by the game, optionally after a short scripted playout (both
// sides play their most probable moves), times the time discount.
//
// Children: when a mover has at most `max_children` joint actions, all of them, in enumeration
// order; otherwise the most probable joint action, then distinct samples from the game's prior
// drawn with a generator seeded by the state's hash, so a state always gets the same child set.
// Ordering: the transposition-table move first, then the rest in candidate order.
//
// Transposition table: 2^tt_bits entries of 16 bytes (64-bit key, float value, depth, bound,
// move index, generation), depth-preferred replacement within the same generation, always
// replacing older generations.
//
// Blind opponent (`blind_opponent`): the opponent's decisions at the root's frame, which the
// turn-taking tree puts after ours as if it saw them, get one child, its policy's move (drawn
// with a generator seeded by the state's hash), instead of its best answer; later decisions are
// searched as usual. The same model as MCTSCD's (mctscd.h); the table keys those nodes apart.
//
// Anytime: the clock is read at every node (about 20 ns; a node costs microseconds). A stopped
// search returns the best root move of the last completed depth, or of the depth in progress
// once its first (principal) move was searched and a better one found.
#pragma once

#include <cstdint>
#include <memory>

#include "staralgo/core/budget.h"
#include "staralgo/core/types.h"
#include "staralgo/search/search_stats.h"

namespace staralgo::search {

struct NegamaxParams {
  int max_depth = 64;              ///< deepest iteration (negamax-classic: its fixed depth)
  int max_children = 8;            ///< children per node (SparCraft's default is 10)
  bool alpha_beta = true;          ///< false: no pruning (negamax-classic)
  bool iterative_deepening = true; ///< false: search max_depth at once
  bool use_tt = true;
  int tt_bits = 16;                ///< 2^16 entries x 16 B = 1 MiB
  Frame horizon_frames = 2880;     ///< leaves beyond root + horizon
  Frame playout_frames = 0;        ///< scripted playout before evaluating a leaf (0: static)
  double discount_per_10_frames = 0.999;
  std::uint64_t seed = 1;
  /// The opponent's decisions at the root's frame follow the game's policy (one child), not
  /// its best answer to ours (see the header comment).
  bool blind_opponent = false;
  /// Throws InvalidArgument naming the bad field.
  void validate() const;
  /// The plain fixed-depth minimax: no pruning, no table, no deepening.
  static NegamaxParams classic(int depth);
};

template <class G>
struct NegamaxResult {
  typename G::Move move{};
  typename G::Moves root_moves{};
  bool has_move = false;
  double value = 0;       ///< minimax value of the last completed depth (kMax's view)
  int depth = 0;          ///< last completed depth
  SearchStats stats;      ///< nodes, tt_hits, max_depth (= depth), elapsed
};

template <class G>
class Negamax {
 public:
  Negamax(const G& game, NegamaxParams params);
  ~Negamax();
  Negamax(const Negamax&) = delete;
  Negamax& operator=(const Negamax&) = delete;
  /// Searches within the budget (iterations = a node cap). Never throws.
  NegamaxResult<G> search(const typename G::State& root, const SearchBudget& budget) noexcept;
  const NegamaxParams& params() const noexcept { return params_; }
  /// blind_opponent for the searches from the next one on (the planner's passive-opponent rule).
  void set_blind_opponent(bool on) noexcept;

 private:
  struct Impl;
  const G* game_;
  NegamaxParams params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace staralgo::search
