// What a bot hands the planner each time it plans: plain structs a BWAPI/BWEM bot fills in a few
// lines, with no BWAPI types. Unit types by BWAPI id or name; places by region id or pixel
// position (mapped by the planner's region locator: the nearest region centre unless the bot or
// the map analysis gave a cell map, see Planner::set_region_locator).
//
// Units whose type is real but not plannable (spells, Interceptors, Scarabs, mines, critters,
// resources) are skipped and counted in Plan::ignored_units; unknown types are errors.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "staralgo/core/types.h"
#include "staralgo/model/order.h"
#include "staralgo/model/upgrades.h"

namespace staralgo::planner {

/// An order the bot knows units are carrying out (its own squads: what it ordered; enemies: a
/// movement estimate). Committed units are not decision variables: the search lets them finish
/// (a move arrives at `until`, an attack lasts until `until`) instead of re-planning them, and
/// it sees enemies in transit as moving, not parked.
struct OrderObservation {
  model::Order order = model::Order::kMove;  ///< kMove, kRetreat or kAttack; kIdle: not committed
  RegionId target = kNoRegion;               ///< Move/Retreat: the destination region, or
  std::optional<Position> target_position;   ///< its position (used when target == kNoRegion)
  Frame until = -1;                          ///< expected end (arrival) frame; <= frame: done
  Frame issued = -1;                         ///< frame it was issued (-1: long enough ago that
                                             ///< the units have left the fight they were in)
};

/// One unit (or `count` identical units) as observed.
struct UnitObservation {
  int type_id = -1;                  ///< BWAPI UnitType id; when < 0, `type` names it
  std::string type;                  ///< BWAPI name ("Terran_Marine"), used when type_id < 0
  int count = 1;                     ///< identical units (scenarios); bots usually pass 1
  std::optional<float> hit_points;   ///< current hit points per unit (0 < hp <= max); none = full
  std::optional<float> shields;      ///< current shields per unit (0 <= s <= max); none = full
  RegionId region = kNoRegion;       ///< where it is, or
  std::optional<Position> position;  ///< its position in px (used when region == kNoRegion)
  Frame last_seen = -1;              ///< enemies: frame last seen (-1: now). Kept as present.
  std::optional<OrderObservation> order;  ///< what it is doing (own units: overrides the squad's)
};

/// One of the bot's squads: its own id and its units (types may be mixed).
struct SquadObservation {
  int id = 0;
  std::vector<UnitObservation> units;
  std::optional<OrderObservation> order;  ///< the squad's current order, when it has one
};

/// Units that keep arriving (own: what the bot is building; enemy: an estimate): `count` units of
/// the type appear at the place every `every` frames from frame `start` (absolute) while the
/// side still owns a building. The search plays them into its futures, so a defender's
/// reinforcements and the time an attack gives the other side are part of what it weighs.
struct ProductionObservation {
  bool enemy = false;
  int type_id = -1;                  ///< BWAPI UnitType id; when < 0, `type` names it
  std::string type;
  int count = 1;
  RegionId region = kNoRegion;       ///< where they appear, or
  std::optional<Position> position;  ///< its position in px
  Frame start = 0;
  Frame every = 0;                   ///< 24..86400 frames
};

/// A snapshot of the game from the planning bot's side.
struct Snapshot {
  Frame frame = 0;
  std::vector<SquadObservation> squads;         ///< own mobile squads (workers: leave them out)
  std::vector<UnitObservation> own_buildings;   ///< own buildings (bases make retreat targets)
  std::vector<UnitObservation> enemies;         ///< known enemy units and buildings
  model::Upgrades own_upgrades;
  model::Upgrades enemy_upgrades;
  std::vector<ProductionObservation> production;  ///< both sides' (optional)
};

}  // namespace staralgo::planner
