// From a bot's Snapshot to the abstract GameState the searches start from, and back from a root
// decision to one order per squad. Validation of snapshots lives here: every error names the
// squad (or enemy entry), the unit and the field.
#pragma once

#include <functional>
#include <vector>

#include "staralgo/model/action_generator.h"
#include "staralgo/model/forward_model.h"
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
};

struct RootState {
  model::GameState state;         ///< normalised for a kMax search
  std::vector<SquadLink> squads;  ///< in snapshot order
  int ignored_units = 0;
};

/// Validates `snapshot` and builds the root. Throws InvalidArgument naming the bad field, or
/// CapacityError when the armies need more than kMaxGroups groups.
RootState build_root(const Snapshot& snapshot, const model::ForwardModel& model, const RegionLocator& locate);

/// The orders of a root decision: `moves` are kMax's choices at `root.state`, `move` the pick
/// (nullptr: every squad holds).
std::vector<SquadOrder> orders_from(const RootState& root, const model::ForwardModel& model,
                                    const model::ChoiceSet* moves, const model::JointAction* move);

}  // namespace staralgo::planner
