// OpponentWatch: what the planner has seen the opponent do over the calls of one game. The
// searches see one observation at a time; whether the enemy has ever moved a squad is a fact
// about the game so far, which the passive-opponent model of MCTSCD and Negamax over scripts
// reads (key `passive`; mctscd_strategy.cpp, negamax_strategy.cpp). Kept by the planner, so it
// survives the strategy being rebuilt when upgrades or production change.
#pragma once

#include <vector>

#include "staralgo/core/types.h"
#include "staralgo/model/game_state.h"

namespace staralgo::planner {

/// What the strategies are told of the opponent's past (Strategy::observed).
struct OpponentHistory {
  /// A mobile enemy group has been seen on the move in this game: under a Move or Retreat
  /// order (the bot's movement estimate), or standing in a region where the observation before
  /// had no enemy group and where no enemy building stands (units appear only at buildings, so
  /// one found elsewhere walked or flew there).
  bool seen_moving = false;
};

class OpponentWatch {
 public:
  /// Takes the root of a new observation (normalised: the enemy is kMin) and returns the
  /// history up to and including it. A root earlier than the last one starts a new history
  /// (a new game on the same planner).
  OpponentHistory observe(const model::GameState& root);
  const OpponentHistory& history() const noexcept { return history_; }

 private:
  OpponentHistory history_;
  Frame last_frame_ = -1;
  std::vector<RegionId> last_regions_;  ///< regions holding a mobile enemy group at the last observation (sorted)
  std::vector<RegionId> regions_, buildings_;  // scratch
};

}  // namespace staralgo::planner
