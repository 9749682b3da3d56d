// NaiveMC: the joint decision of several same-frame decisions, the incumbent first, budgets and
// determinism — on a two-squad coordination game and on the toy durative game.
#include <gtest/gtest.h>

#include <cstring>

#include "search/naive_mc_impl.h"
#include "staralgo/core/error.h"
#include "toy/toy_game.h"

namespace staralgo::test {

// Two squads of kMax each pick one of three options at frame 0, then the game ends. Only the
// pair (2, 2) wins outright; any pair with a 1 is worth half; the rest nothing. Per squad,
// options 1 and 2 look equally good (a mean of 0.5 against uniform partners): only the joint
// statistics tell that the two must pick 2 together. The most probable pick is 1 (the
// incumbent: "keep doing what you do").
struct CoordState {
  int picked = 0;
  int pick[2] = {0, 0};
  Frame frame = 0;
};
struct CoordMoves {
  int n = 3;
};
struct CoordMove {
  std::uint8_t pick = 1;
};

class CoordGame {
 public:
  using State = CoordState;
  using Moves = CoordMoves;
  using Move = CoordMove;
  Player to_move(const State& s) const noexcept { return s.picked < 2 ? Player::kMax : Player::kNone; }
  bool terminal(const State& s) const noexcept { return s.picked >= 2 && s.frame > 0; }
  Frame frame(const State& s) const noexcept { return s.frame; }
  void advance(State& s, Frame) const noexcept {
    if (s.picked >= 2) s.frame = 1;
  }
  void moves(const State&, Player, Moves& out) const noexcept { out.n = 3; }
  std::uint64_t move_count(const Moves& m) const noexcept { return static_cast<std::uint64_t>(m.n); }
  void decode(const Moves&, std::uint64_t i, Move& out) const noexcept { out.pick = static_cast<std::uint8_t>(i + 1); }
  void sample_uniform(const Moves& m, Rng& rng, Move& out) const noexcept { out.pick = static_cast<std::uint8_t>(1 + rng.below(m.n)); }
  void sample_policy(const State&, const Moves& m, Rng& rng, Move& out) const noexcept { sample_uniform(m, rng, out); }
  void most_probable(const State&, const Moves&, Move& out) const noexcept { out.pick = 1; }
  void apply(State& s, const Moves&, const Move& m) const noexcept { s.pick[s.picked++] = m.pick; }
  double value(const State& s) const noexcept {
    if (s.pick[0] == 2 && s.pick[1] == 2) return 1.0;
    return s.pick[0] == 1 || s.pick[1] == 1 ? 0.5 : 0.0;
  }
  std::uint64_t move_hash(const Move& m) const noexcept { return 0x9E37u + m.pick; }
  std::size_t state_bytes(const State&) const noexcept { return sizeof(State); }
  void store_state(const State& s, void* out) const noexcept { std::memcpy(out, &s, sizeof s); }
  void load_state(const void* in, State& s) const noexcept { std::memcpy(&s, in, sizeof s); }
  std::size_t move_bytes(const Move&) const noexcept { return sizeof(Move); }
  void store_move(const Move& m, void* out) const noexcept { std::memcpy(out, &m, sizeof m); }
  void load_move(const void* in, Move& m) const noexcept { std::memcpy(&m, in, sizeof m); }
  std::uint64_t state_key(const State& s) const noexcept { return state_hash(s); }
  std::uint64_t state_hash(const State& s) const noexcept {
    return static_cast<std::uint64_t>(s.picked) * 131 + static_cast<std::uint64_t>(s.pick[0]) * 17 + static_cast<std::uint64_t>(s.pick[1]);
  }
};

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
