// NaiveMC: the joint decision of several same-frame decisions, the incumbent first, budgets and
// determinism — on a two-squad coordination game and on the toy durative game.
#include <gtest/gtest.h>

#include <cstring>

#include "search/naive_mc_impl.h"
#include "staralgo/core/error.h"
#include "toy/toy_game.h"
#include "toy/two_pick_game.h"

namespace staralgo::test {

// Two squads of kMax each pick one of three options at frame 0, then the game ends. Only the
// pair (2, 2) wins outright; any pair with a 1 is worth half; the rest nothing. Per squad,
// options 1 and 2 look equally good (a mean of 0.5 against uniform partners): only the joint
// statistics tell that the two must pick 2 together. The most probable pick is 1 (the
// incumbent: "keep doing what you do").
inline TwoPickRules coordination_rules() {
  TwoPickRules r;
  r.options[0] = r.options[1] = 3;
  r.second = Player::kMax;
  for (int a = 1; a <= 3; ++a)
    for (int b = 1; b <= 3; ++b) r.value[a - 1][b - 1] = a == 2 && b == 2 ? 1.0 : a == 1 || b == 1 ? 0.5 : 0.0;
  return r;
}
struct CoordGame : TwoPickGame {
  CoordGame() : TwoPickGame(coordination_rules()) {}
};
using CoordState = TwoPickState;

}  // namespace staralgo::test

namespace staralgo::search {
static_assert(DurativeGame<test::CoordGame>);
template class NaiveMc<test::CoordGame>;
template class NaiveMc<test::ToyGame>;

namespace {

NaiveMcParams coord_params() {
  NaiveMcParams p;
  p.horizon_frames = 10;
  p.discount_per_10_frames = 1.0;
  return p;
}

SearchBudget iterations(std::uint64_t n) {
  SearchBudget b;
  b.iterations = n;
  return b;
}

TEST(NaiveMc, FindsTheJointActionThatOnlyWorksTogether) {
  const test::CoordGame g;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    NaiveMcParams p = coord_params();
    p.seed = seed;
    NaiveMc<test::CoordGame> engine(g, p);
    const auto r = engine.search(test::CoordState{}, iterations(400));
    ASSERT_TRUE(r.has_move);
    ASSERT_EQ(r.line_length, 2);
    EXPECT_EQ(r.line[0].pick, 2) << "seed " << seed;
    EXPECT_EQ(r.line[1].pick, 2) << "seed " << seed;
    EXPECT_DOUBLE_EQ(r.value, 1.0);
    EXPECT_GT(r.visits, 100u);  // exploited, not just found
    EXPECT_EQ(r.stats.iterations, 400u);
    // The incumbent is every decision's most probable move, played first.
    ASSERT_EQ(r.incumbent_length, 2);
    EXPECT_EQ(r.incumbent[0].pick, 1);
    EXPECT_EQ(r.incumbent[1].pick, 1);
    EXPECT_GE(r.incumbent_visits, 1u);
    EXPECT_DOUBLE_EQ(r.incumbent_mean, 0.5);
    // The first decision's bandit has tried every option.
    EXPECT_EQ(r.n_first_arms, 3);
    EXPECT_LE(r.joint_actions, 9);
  }
}

TEST(NaiveMc, IsDeterministicForASeedAndAnIterationCap) {
  const test::ToyGame g;
  NaiveMcParams p;
  p.horizon_frames = 200;
  p.seed = 9;
  NaiveMc<test::ToyGame> a(g, p), b(g, p);
  test::ToyState s;
  s.stones = 11;
  const auto ra = a.search(s, iterations(300)), rb = b.search(s, iterations(300));
  ASSERT_TRUE(ra.has_move);
  EXPECT_EQ(ra.line[0].take, rb.line[0].take);
  EXPECT_EQ(ra.visits, rb.visits);
  EXPECT_DOUBLE_EQ(ra.value, rb.value);
  EXPECT_EQ(ra.stats.iterations, 300u);
}

TEST(NaiveMc, TakesTheLastStonesWhenItCan) {
  const test::ToyGame g;
  NaiveMcParams p;
  p.horizon_frames = 200;
  NaiveMc<test::ToyGame> engine(g, p);
  for (int stones = 2; stones <= 3; ++stones) {
    test::ToyState s;
    s.stones = stones;
    const auto r = engine.search(s, iterations(200));
    ASSERT_TRUE(r.has_move);
    EXPECT_EQ(r.line[0].take, stones);
    EXPECT_GT(r.value, 0.99);
  }
}

TEST(NaiveMc, StopsOnTheDeadlineAndAnswersForcedAndFinishedRoots) {
  const test::ToyGame g;
  NaiveMcParams p;
  p.horizon_frames = 100000;
  NaiveMc<test::ToyGame> engine(g, p);
  test::ToyState s;
  s.stones = 40;
  SearchBudget b;
  b.deadline_ns = now_ns() + 2'000'000;  // 2 ms, no iteration cap
  const auto r = engine.search(s, b);
  EXPECT_TRUE(r.has_move);
  EXPECT_GT(r.stats.iterations, 0u);
  EXPECT_LT(r.stats.elapsed_us, 2'000'000);  // far below: it stopped, it did not run on
  test::ToyState one;
  one.stones = 1;  // a single choice: no search
  const auto f = engine.search(one, iterations(50));
  EXPECT_TRUE(f.has_move);
  EXPECT_EQ(f.line_length, 1);
  EXPECT_EQ(f.line[0].take, 1);
  EXPECT_EQ(f.stats.iterations, 0u);
  test::ToyState over;  // no stones: nothing to decide
  EXPECT_FALSE(engine.search(over, iterations(50)).has_move);
}

TEST(NaiveMc, RejectsBadParameters) {
  const test::ToyGame g;
  NaiveMcParams p;
  p.explore = 1.5;
  EXPECT_THROW((NaiveMc<test::ToyGame>(g, p)), InvalidArgument);
  p = {};
  p.epsilon_local = -0.1;
  EXPECT_THROW((NaiveMc<test::ToyGame>(g, p)), InvalidArgument);
  p = {};
  p.max_joint = 0;
  EXPECT_THROW((NaiveMc<test::ToyGame>(g, p)), InvalidArgument);
  p = {};
  p.horizon_frames = 0;
  EXPECT_THROW((NaiveMc<test::ToyGame>(g, p)), InvalidArgument);
}

}  // namespace
}  // namespace staralgo::search
