// Negamax on the toy game: exact minimax values, pruning and tables change nothing but speed.
#include <gtest/gtest.h>

#include "search/negamax_impl.h"
#include "toy/toy_game.h"
#include "toy/two_pick_game.h"

namespace staralgo::search {
template class Negamax<test::ToyGame>;

namespace {

using test::ToyGame;
using test::ToyState;

ToyState pile(int n) {
  ToyState s;
  s.stones = n;
  return s;
}

NegamaxParams base(int depth) {
  NegamaxParams p;
  p.max_depth = depth;
  p.horizon_frames = 1000;
  p.discount_per_10_frames = 1.0;
  return p;
}

TEST(NegamaxToy, FullDepthEqualsExactMinimax) {
  const ToyGame g;
  for (int stones = 2; stones <= 11; ++stones) {  // 1 stone: a forced root returns at once
    Negamax<ToyGame> nm(g, base(40));
    const auto r = nm.search(pile(stones), SearchBudget{});
    EXPECT_DOUBLE_EQ(r.value, test::toy_minimax(g, pile(stones), 1000)) << stones;
  }
}

TEST(NegamaxToy, AlphaBetaAndTableMatchClassicAtEveryDepth) {
  const ToyGame g;
  for (int stones : {7, 10, 13}) {
    for (int depth = 1; depth <= 8; ++depth) {
      Negamax<ToyGame> classic(g, NegamaxParams::classic(depth));
      NegamaxParams ab = base(depth);
      ab.iterative_deepening = false;
      ab.use_tt = false;
      NegamaxParams id_tt = base(depth);
      NegamaxParams cp = NegamaxParams::classic(depth);
      cp.horizon_frames = 1000;
      cp.discount_per_10_frames = 1.0;
      Negamax<ToyGame> c(g, cp), a(g, ab), t(g, id_tt);
      const auto rc = c.search(pile(stones), SearchBudget{});
      const auto ra = a.search(pile(stones), SearchBudget{});
      const auto rt = t.search(pile(stones), SearchBudget{});
      EXPECT_DOUBLE_EQ(ra.value, rc.value) << stones << " depth " << depth;
      if (rt.depth == depth) {
        EXPECT_DOUBLE_EQ(rt.value, rc.value) << stones << " depth " << depth;
      }
      EXPECT_LE(ra.stats.nodes, rc.stats.nodes);
    }
  }
}

TEST(NegamaxToy, NodeCappedRunsAreDeterministicAndReturnALegalMove) {
  const ToyGame g;
  Negamax<ToyGame> a(g, base(40)), b(g, base(40));
  const auto ra = a.search(pile(30), SearchBudget::capped(500));
  const auto rb = b.search(pile(30), SearchBudget::capped(500));
  ASSERT_TRUE(ra.has_move);
  EXPECT_EQ(ra.move.take, rb.move.take);
  EXPECT_EQ(ra.depth, rb.depth);
  EXPECT_GE(ra.move.take, 1);
  EXPECT_LE(ra.move.take, 3);
}

TEST(NegamaxToy, DeadlineStopReturnsALegalMove) {
  const ToyGame g;
  Negamax<ToyGame> nm(g, base(100));
  const auto r = nm.search(pile(60), SearchBudget::millis(50));  // enough for depth 1 on a loaded machine
  ASSERT_TRUE(r.has_move);
  EXPECT_GE(r.move.take, 1);
  EXPECT_GT(r.depth, 0);
}

TEST(NegamaxToy, TableSavesNodes) {
  const ToyGame g;
  NegamaxParams with = base(12), without = base(12);
  without.use_tt = false;
  Negamax<ToyGame> a(g, with), b(g, without);
  const auto ra = a.search(pile(14), SearchBudget{});
  const auto rb = b.search(pile(14), SearchBudget{});
  EXPECT_DOUBLE_EQ(ra.value, rb.value);
  EXPECT_LT(ra.stats.nodes, rb.stats.nodes);
  EXPECT_GT(ra.stats.tt_hits, 0u);
}

}  // namespace
template class Negamax<test::HabitTwoPickGame>;
namespace {

// The trap with an opponent of habit (two_pick_game.h). Searched in full, the opponent refutes
// pick 1 and pick 2 is chosen; blind (its root-frame decision is its policy's move), pick 1
// meets the habitual answer and wins. The same engine switched back must not read the blind
// values from its table.
TEST(NegamaxToy, ABlindOpponentAnswersTheRootFramesPicksWithItsPolicy) {
  const test::HabitTwoPickGame g(test::trap_rules());
  NegamaxParams p = base(4);
  Negamax<test::HabitTwoPickGame> nm(g, p);
  const auto searched = nm.search(test::TwoPickState{}, SearchBudget{});
  ASSERT_TRUE(searched.has_move);
  EXPECT_EQ(searched.move.pick, 2);
  EXPECT_DOUBLE_EQ(searched.value, 0.2);
  nm.set_blind_opponent(true);
  const auto blind = nm.search(test::TwoPickState{}, SearchBudget{});
  ASSERT_TRUE(blind.has_move);
  EXPECT_EQ(blind.move.pick, 1);
  EXPECT_DOUBLE_EQ(blind.value, 1.0);
  nm.set_blind_opponent(false);
  const auto again = nm.search(test::TwoPickState{}, SearchBudget{});
  EXPECT_EQ(again.move.pick, 2);
  EXPECT_NEAR(again.value, 0.2, 1e-6);  // read back from the table, which keeps floats
}

// A two-pick game whose most probable first pick (for a squad: the script it follows) is not
// the first one listed.
class IncumbentTwoPickGame : public test::TwoPickGame {
 public:
  IncumbentTwoPickGame(const test::TwoPickRules& rules, std::uint8_t incumbent) : TwoPickGame(rules), incumbent_(incumbent) {}
  void most_probable(const State& s, const Moves&, Move& out) const noexcept { out.pick = s.picked == 0 ? incumbent_ : 1; }

 private:
  std::uint8_t incumbent_;
};

// Where every pick is worth the same (no playout reaches a fight), the plan in force stays:
// the tie goes to the most probable pick, not to whichever comes first in the list. A better
// pick still wins.
TEST(NegamaxToy, ATieKeepsTheMostProbablePickAndABetterPickStillWins) {
  test::TwoPickRules r;
  r.options[0] = 4;
  r.options[1] = 2;
  r.second = Player::kMin;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 2; ++b) r.value[a][b] = 0.25;
  for (std::uint8_t incumbent = 1; incumbent <= 4; ++incumbent) {
    const IncumbentTwoPickGame g(r, incumbent);
    for (bool tt : {true, false}) {
      NegamaxParams p = base(4);
      p.use_tt = tt;
      Negamax<IncumbentTwoPickGame> nm(g, p);
      const auto tie = nm.search(test::TwoPickState{}, SearchBudget{});
      ASSERT_TRUE(tie.has_move);
      EXPECT_EQ(tie.move.pick, incumbent) << "tt " << tt;
      EXPECT_DOUBLE_EQ(tie.value, 0.25);
    }
  }
  r.value[1][0] = r.value[1][1] = 0.5;  // pick 2 is better whatever the answer
  const IncumbentTwoPickGame g(r, 4);
  Negamax<IncumbentTwoPickGame> nm(g, base(4));
  const auto better = nm.search(test::TwoPickState{}, SearchBudget{});
  EXPECT_EQ(better.move.pick, 2);
  EXPECT_DOUBLE_EQ(better.value, 0.5);
}

}  // namespace
}  // namespace staralgo::search
