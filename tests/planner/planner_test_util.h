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

}  // namespace staralgo::planner::test_util
