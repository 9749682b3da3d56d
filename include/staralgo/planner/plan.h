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
};

struct Plan {
  std::string algorithm;
  std::vector<SquadOrder> orders;  ///< one per squad of the snapshot, in snapshot order
  double value = 0;                ///< the search's estimate for the bot, in [-1, 1] (0 when none)
  int ignored_units = 0;           ///< observed units of non-plannable types (not in the model)
  int groups = 0;                  ///< groups of the abstract state the search saw (both sides)
  search::SearchStats stats;       ///< of the search; elapsed_us covers the whole plan() call
};

}  // namespace staralgo::planner
