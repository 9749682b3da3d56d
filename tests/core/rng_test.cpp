#include "staralgo/core/rng.h"

#include <gtest/gtest.h>

#include <array>

namespace staralgo {
namespace {

TEST(Rng, SameSeedSameSequenceDifferentStreamsDiffer) {
  Rng a(42, 0), b(42, 0), c(42, 1);
  int same_c = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    same_c += x == c.next();
  }
  EXPECT_LT(same_c, 5);
}

TEST(Rng, BelowIsInRangeAndRoughlyUniform) {
  Rng r(7);
  std::array<int, 10> hist{};
  for (int i = 0; i < 100000; ++i) {
    const auto v = r.below(10);
    ASSERT_LT(v, 10u);
    ++hist[v];
  }
  for (int h : hist) EXPECT_NEAR(h, 10000, 600);
  for (int i = 0; i < 1000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace staralgo
