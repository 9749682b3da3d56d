// Helpers shared by the planner tests.
#pragma once

#include <utility>
#include <vector>

#include "staralgo/planner/planner.h"

namespace staralgo::planner::test_util {

/// A default PlannerConfig changed by `set` (designated initialisers would warn for the
/// fields left out).
template <class F>
PlannerConfig make_config(F&& set) {
  PlannerConfig c;
  set(c);
  return c;
}

/// A squad of the given units.
inline SquadObservation squad(int id, std::vector<UnitObservation> units) {
  SquadObservation q;
  q.id = id;
  q.units = std::move(units);
  return q;
}

/// `count` units of a type (BWAPI name) in region `r`.
inline UnitObservation unit(const char* type, int count, RegionId r) {
  UnitObservation u;
  u.type = type;
  u.count = count;
  u.region = r;
  return u;
}

/// Terran at the top-left of the 4x4 test grid, Protoss at the bottom-right, a skirmish in
/// between: Marines and Medics in 1, Vultures in 5 with the Zealots, Wraiths in 0; Dragoons
/// in 10, a Nexus in 15.
inline Snapshot skirmish(Frame frame = 1000) {
  Snapshot s;
  s.frame = frame;
  s.squads.push_back(squad(7, {unit("Terran_Marine", 10, 1), unit("Terran_Medic", 2, 1)}));
  s.squads.push_back(squad(3, {unit("Terran_Vulture", 4, 5)}));
  s.squads.push_back(squad(9, {unit("Terran_Wraith", 2, 0)}));
  s.own_buildings.push_back(unit("Terran_Command_Center", 1, 0));
  s.enemies.push_back(unit("Protoss_Zealot", 4, 5));
  s.enemies.push_back(unit("Protoss_Dragoon", 3, 10));
  s.enemies.push_back(unit("Protoss_Nexus", 1, 15));
  return s;
}

}  // namespace staralgo::planner::test_util
