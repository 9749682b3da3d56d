// Helpers shared by the planner tests.
#pragma once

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

}  // namespace staralgo::planner::test_util
