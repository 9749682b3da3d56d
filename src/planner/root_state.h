// From a bot's Snapshot to the abstract GameState the searches start from, and back from a root
// decision to one order per squad. Validation of snapshots lives here: every error names the
// squad (or enemy entry), the unit and the field.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "staralgo/model/action_generator.h"
#include "staralgo/model/forward_model.h"
#include "opponent_watch.h"
#include "staralgo/planner/plan.h"
#include "staralgo/planner/snapshot.h"

namespace staralgo::planner {

using RegionLocator = std::function<RegionId(Position)>;

/// A squad and the group it follows (its main group: most units; first on ties).
struct SquadLink {
  int id = 0;
  bool empty = true;
  UnitTypeId type = 0;
  RegionId region = kNoRegion;
  model::Order order = model::Order::kIdle;  ///< a committed order of its main group (kIdle: none)
  RegionId target = kNoRegion;
  Frame until = 0;
};

struct RootState {
  model::GameState state;         ///< normalised for a kMax search
  std::vector<SquadLink> squads;  ///< in snapshot order
  int ignored_units = 0;
  std::vector<model::Reinforcement> production;  ///< the snapshot's, validated
  OpponentHistory opponent;  ///< what the planner had seen of the enemy up to this root (set by the planner)
};

/// Validates `snapshot` and builds the root. Throws InvalidArgument naming the bad field, or
/// CapacityError when the armies need more than kMaxGroups groups.
RootState build_root(const Snapshot& snapshot, const model::ForwardModel& model, const RegionLocator& locate);
/// The snapshot's production as the model takes it (InvalidArgument naming the entry).
std::vector<model::Reinforcement> production_of(const Snapshot& snapshot, const model::UnitCatalog& catalog,
                                                const model::RegionGraph& graph, const RegionLocator& locate);

/// The group squad `l` follows in `s` (-1 when none).
int main_group(const model::GameState& s, const SquadLink& l) noexcept;

/// The orders of a root decision: the new orders of kMax's ready groups (empty: every ready
/// squad holds; committed squads keep their orders).
std::vector<SquadOrder> orders_from(const RootState& root, const model::ForwardModel& model,
                                    std::span<const model::GroupAction> actions);

}  // namespace staralgo::planner
