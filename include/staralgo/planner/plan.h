// What the planner answers: one order per own squad, and the search statistics.
#pragma once

#include <string>
#include <vector>

#include "staralgo/core/types.h"
#include "staralgo/model/order.h"
#include "staralgo/search/search_stats.h"

namespace staralgo::planner {

struct SquadOrder {
  int squad = 0;
  model::Order order = model::Order::kIdle;  ///< attack, move, hold (kIdle), retreat
  RegionId region = 0;                       ///< where the squad is (its main group's region;
                                             ///< kNoRegion for a squad with no units)
  RegionId target_region = 0;                ///< where to go (== region for attack and hold)
  Position target_position;                  ///< the target region's centre, px
  Position via;                              ///< the chokepoint to cross for a move to a neighbour
  Frame expected_arrival = 0;                ///< frame the order should complete
  /// The squad script the order serves ("hold", "advance", ... see model/squad_scripts.h), or
  /// empty when the algorithm does not plan with scripts.
  std::string script;
};

/// One option of the first squad the search decided, with the statistics the search gave it
/// (MCTSCD over scripts): why the plan is what it is.
struct PlanOption {
  int squad_group = -1;      ///< index of the deciding squad's first group in the abstract state
  std::string script;        ///< the first script the option stands for
  RegionId goal = kNoRegion;
  bool fight = true;
  std::uint64_t visits = 0;
  double mean = 0;           ///< mean playout value, the bot's view
  bool chosen = false;
};

struct Plan {
  std::string algorithm;
  std::vector<SquadOrder> orders;  ///< one per squad of the snapshot, in snapshot order
  double value = 0;                ///< the search's estimate for the bot, in [-1, 1] (0 when none)
  int ignored_units = 0;           ///< observed units of non-plannable types (not in the model)
  int groups = 0;                  ///< groups of the abstract state the search saw (both sides)
  search::SearchStats stats;       ///< of the search; elapsed_us covers the whole plan() call
  std::vector<PlanOption> options; ///< the first decided squad's options (MCTSCD over scripts)
};

}  // namespace staralgo::planner
