#include <gtest/gtest.h>

#include "staralgo/core/check.h"

namespace staralgo {
namespace {

#ifdef NDEBUG
TEST(DCheck, CompiledAwayInReleaseBuilds) {
  int evaluated = 0;
  STARALGO_DCHECK(++evaluated > 100);  // false, but never evaluated: no abort, no side effect
  EXPECT_EQ(evaluated, 0);
}
#else
TEST(DCheckDeathTest, AFailedInvariantNamesItselfInDebugBuilds) {
  int evaluated = 0;
  STARALGO_DCHECK(++evaluated == 1);
  EXPECT_EQ(evaluated, 1);
  EXPECT_DEATH(STARALGO_DCHECK(evaluated == 2), "invariant failed: evaluated == 2");
}
#endif

}  // namespace
}  // namespace staralgo
