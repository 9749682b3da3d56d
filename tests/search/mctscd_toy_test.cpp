// MCTSCD on the toy durative game: convergence to the proven best move, determinism, budgets.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "search/mctscd_impl.h"
#include "staralgo/core/error.h"
#include "staralgo/sched/executors.h"
#include "toy/toy_game.h"
#include "toy/two_pick_game.h"

namespace staralgo::search {
template class Mctscd<test::ToyGame>;
template class Mctscd<test::TwoPickGame>;
static_assert(DurativeGame<test::ToyGame>);

namespace {

using test::ToyGame;
using test::ToyState;

ToyState pile(int stones) {
  ToyState s;
  s.stones = stones;
  return s;
}

// The same pile at frame f, both players ready (the state key ignores the frame).
ToyState pile_at(int stones, Frame f) {
  ToyState s = pile(stones);
  s.frame = f;
  s.ready[0] = s.ready[1] = f;
  return s;
}

// The unique optimal first move of a pile, or 0 when there is none.
int optimal_take(const ToyGame& g, int stones, Frame limit) {
  int best = 0, winners = 0;
  for (int k = 1; k <= std::min(3, stones); ++k) {
    ToyState s = pile(stones);
    test::ToyMoves m;
    g.moves(s, Player::kMax, m);
    g.apply(s, m, test::ToyMove{static_cast<std::uint8_t>(k)});
    if (test::toy_minimax(g, s, limit) > 0.5) {
      best = k;
      ++winners;
    }
  }
  return winners == 1 ? best : 0;
}

MctscdParams toy_params() {
  MctscdParams p;
  p.tree_policy = TreePolicy::kUcb1;
  p.exploration_c = 1.0;
  p.horizon_frames = 200;
  p.max_depth = 0;
  p.discount_per_10_frames = 1.0;
  p.pw_c = 4;
  p.informed_playouts = false;
  return p;
}

TEST(MctscdToy, ConvergesToTheProvenBestMove) {
  const ToyGame g;
  int checked = 0;
  for (int stones = 4; stones <= 12; ++stones) {
    const int want = optimal_take(g, stones, 200);
    if (want == 0) continue;
    for (auto policy : {TreePolicy::kUcb1, TreePolicy::kEpsilonGreedy}) {
      MctscdParams p = toy_params();
      p.tree_policy = policy;
      p.epsilon = 0.3;
      Mctscd<ToyGame> mcts(g, p);
      InlineExecutor ex;
      const auto r = mcts.search(pile(stones), SearchBudget::capped(20000), ex);
      ASSERT_TRUE(r.has_move);
      EXPECT_EQ(r.move.take, want) << "stones " << stones << " policy " << static_cast<int>(policy);
      EXPECT_GT(r.value, 0.3);
    }
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(MctscdToy, IterationCappedRunsAreDeterministic) {
  const ToyGame g;
  for (int threads : {1, 2}) {
    MctscdParams p = toy_params();
    p.threads = threads;
    p.parallel = ParallelMode::kRoot;
    p.reuse_tree = false;
    auto ex = sched::make_executor(threads, sched::Backend::kThreads);
    Mctscd<ToyGame> a(g, p), b(g, p);
    const auto ra = a.search(pile(11), SearchBudget::capped(3000), *ex);
    const auto rb = b.search(pile(11), SearchBudget::capped(3000), *ex);
    EXPECT_EQ(ra.move.take, rb.move.take);
    EXPECT_EQ(ra.move_visits, rb.move_visits);
    EXPECT_EQ(ra.stats.nodes, rb.stats.nodes);
    EXPECT_DOUBLE_EQ(ra.value, rb.value);
    EXPECT_EQ(ra.stats.iterations, 3000u);
    EXPECT_EQ(ra.stats.worker_iterations.size(), static_cast<std::size_t>(threads));
  }
}

TEST(MctscdToy, TerminalAndSingleChoiceRootsReturnAtOnce) {
  const ToyGame g;
  Mctscd<ToyGame> mcts(g, toy_params());
  InlineExecutor ex;
  const auto done = mcts.search(pile(0), SearchBudget::capped(1000), ex);
  EXPECT_FALSE(done.has_move);
  EXPECT_EQ(done.stats.iterations, 0u);
  const auto one = mcts.search(pile(1), SearchBudget::capped(1000), ex);
  EXPECT_TRUE(one.has_move);
  EXPECT_EQ(one.move.take, 1);
  EXPECT_EQ(one.stats.iterations, 0u);
}

TEST(MctscdToy, DeadlineIsHonouredLoosely) {
  const ToyGame g;
  MctscdParams p = toy_params();
  p.threads = 2;
  for (auto mode : {ParallelMode::kRoot, ParallelMode::kTree}) {
    p.parallel = mode;
    Mctscd<ToyGame> mcts(g, p);
    auto ex = sched::make_executor(2);
    const auto t0 = now_ns();
    // 100 ms, not less: on a saturated machine (a sanitizer build beside this one) a worker
    // was once not scheduled within 20 ms and the search rightly stopped with no iteration.
    const auto r = mcts.search(pile(40), SearchBudget::millis(100), *ex);
    const double ms = (now_ns() - t0) / 1e6;
    EXPECT_TRUE(r.has_move);
    EXPECT_GT(r.stats.iterations, 0u);
    EXPECT_LT(ms, 100 + 1000);  // generous: this machine is shared (bench/ measures the overrun)
  }
}

TEST(MctscdToy, TreeParallelFindsTheBestMoveToo) {
  const ToyGame g;
  MctscdParams p = toy_params();
  p.threads = 2;
  p.parallel = ParallelMode::kTree;
  Mctscd<ToyGame> mcts(g, p);
  auto ex = sched::make_executor(2);
  int stones = 6, want = 0;
  while ((want = optimal_take(g, stones, 200)) == 0) ++stones;
  const auto r = mcts.search(pile(stones), SearchBudget::capped(30000), *ex);
  EXPECT_EQ(r.move.take, want);
  EXPECT_GE(r.stats.iterations, 29990u);  // every claimed iteration ran
}

}  // namespace

// The two-pick game with a slow apply: two workers of one shared tree that draw the same new
// move are then both building its child at once, the window in which a publication that does
// not re-check the list it read would leave two children for one move. Outside the anonymous
// namespace, so the explicit instantiation below has external linkage (an internal one warns
// about each member no test calls).
class SlowApplyTwoPickGame : public test::TwoPickGame {
 public:
  using test::TwoPickGame::TwoPickGame;
  void apply(State& s, const Moves& m, const Move& mv) const noexcept {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    test::TwoPickGame::apply(s, m, mv);
  }
};
template class Mctscd<SlowApplyTwoPickGame>;
namespace {

TEST(MctscdToy, TreeParallelExpansionsLeaveOneChildAMove) {
  test::TwoPickRules r;
  r.options[0] = 3;
  r.options[1] = 3;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r.value[a][b] = 0.1 * (a - b);
  const SlowApplyTwoPickGame g(r);
  MctscdParams p = toy_params();
  p.pw_c = 100;
  p.threads = 2;
  p.parallel = ParallelMode::kTree;
  auto ex = sched::make_executor(2);
  for (int run = 0; run < 20; ++run) {
    p.seed = 1 + static_cast<std::uint64_t>(run);
    Mctscd<SlowApplyTwoPickGame> engine(g, p);
    const auto res = engine.search(test::TwoPickState{}, SearchBudget::capped(24), *ex);
    // line_from follows the first child with a move's hash, the merged root children sum every
    // child with it: they agree on every move only when no move has two children.
    for (int k = 0; k < res.n_children; ++k) {
      auto line = res;
      for (std::uint8_t pick = 1; pick <= 3; ++pick)
        if (g.move_hash(test::TwoPickMove{pick}) == res.children[k].move_hash) {
          ASSERT_TRUE(engine.line_from(test::TwoPickMove{pick}, line));
          EXPECT_EQ(line.line_visits[0], res.children[k].visits) << "run " << run << ", pick " << int{pick};
        }
    }
  }
}

TEST(MctscdToy, MemoryCapHolds) {
  const ToyGame g;
  MctscdParams p = toy_params();
  p.memory_cap_bytes = std::size_t{1} << 20;
  p.pw_c = 50;
  Mctscd<ToyGame> mcts(g, p);
  InlineExecutor ex;
  const auto r = mcts.search(pile(200), SearchBudget::capped(60000), ex);
  EXPECT_TRUE(r.has_move);
  EXPECT_LE(r.stats.arena_bytes, std::size_t{1} << 20);
  EXPECT_TRUE(r.stats.memory_capped);
  EXPECT_EQ(r.stats.iterations, 60000u);  // statistics keep being refined
}

TEST(MctscdToy, TreeReuseStopsWhenTheTreeIsOlderThanTheBound) {
  // The same position later (the key ignores the frame): the tree matches, unless it was built
  // more than reuse_max_age frames before the new root; then a fresh tree starts the clock again.
  const ToyGame g;
  InlineExecutor ex;
  auto reused_at = [&](Frame bound, std::initializer_list<Frame> frames) {
    MctscdParams p = toy_params();
    p.reuse_max_age = bound;
    Mctscd<ToyGame> mcts(g, p);
    std::vector<std::uint64_t> out;
    for (Frame f : frames) out.push_back(mcts.search(pile_at(10, f), SearchBudget::capped(300), ex).stats.reused_nodes);
    return out;
  };
  const std::vector<std::uint64_t> unbounded = reused_at(0, {0, 100, 200});
  EXPECT_EQ(unbounded[0], 0u);
  EXPECT_GT(unbounded[1], 0u);
  EXPECT_GT(unbounded[2], 0u);  // still the first tree, 200 frames on
  const std::vector<std::uint64_t> bounded = reused_at(150, {0, 100, 200, 300});
  EXPECT_GT(bounded[1], 0u);   // 100 frames old: kept
  EXPECT_EQ(bounded[2], 0u);   // 200: rebuilt, born at 200
  EXPECT_GT(bounded[3], 0u);   // 100 frames after the rebuild: kept
  MctscdParams bad;
  bad.reuse_max_age = -1;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

// A tree reused at its old root keeps its descendants' frames. Taking the observed, later
// frame at the root lets playouts from those descendants run to the later horizon, past what
// they were expanded for; reuse_frozen searches from the old root's frame instead. With a
// 6-frame horizon no game of 40 stones ends (at most 12 are taken), so every value is 0; the
// same pile 100 frames later reuses the tree, and only the unfrozen search plays games to
// their end from the old descendants.
TEST(MctscdToy, AFrozenReuseSearchesFromTheOldRootsFrame) {
  const ToyGame g;
  InlineExecutor ex;
  for (const bool frozen : {false, true}) {
    MctscdParams p = toy_params();
    p.horizon_frames = 6;
    p.reuse_frozen = frozen;
    Mctscd<ToyGame> mcts(g, p);
    const auto first = mcts.search(pile_at(40, 0), SearchBudget::capped(300), ex);
    for (int k = 0; k < first.n_children; ++k) EXPECT_EQ(first.children[k].mean, 0.0);
    const auto later = mcts.search(pile_at(40, 100), SearchBudget::capped(300), ex);
    EXPECT_GT(later.stats.reused_nodes, 0u) << "frozen " << frozen;
    bool decided = false;
    for (int k = 0; k < later.n_children; ++k) decided |= later.children[k].mean != 0.0;
    EXPECT_EQ(decided, !frozen);
    EXPECT_EQ(later.stats.horizon_frames, 6);
  }
}

// A tree re-rooted at a descendant takes the observed state and frame there; a later frozen
// reuse of that root must search from that frame, not from the frame the tree was first built
// at. Eight iterations from 12 stones at frame 0 leave the node "9 stones, kMax to move, kMin
// busy one frame more" a leaf; the same position observed at frame 50 re-roots the tree there
// and expands its children from frame 50; observed again at frame 150 (frozen), the search
// runs from the root's state at frame 50. With a 6-frame horizon and half the value lost every
// 10 frames, a search that took frame 0 as its root frame would stop every playout at once and
// discount every end by at least 0.5^5: its new iterations would average at most 0.031 in size.
TEST(MctscdToy, AFrozenReuseOfAReRootedTreeSearchesFromTheNewRootsFrame) {
  const ToyGame g;
  InlineExecutor ex;
  MctscdParams p = toy_params();
  p.horizon_frames = 6;
  p.discount_per_10_frames = 0.5;
  p.reuse_frozen = true;
  Mctscd<ToyGame> mcts(g, p);
  auto observed = [](Frame f) {
    ToyState s = pile_at(9, f);
    s.ready[1] = f + 1;
    return s;
  };
  auto sum_and_visits = [](const auto& r) {
    double sum = 0;
    std::uint64_t visits = 0;
    for (int k = 0; k < r.n_children; ++k) sum += r.children[k].mean * r.children[k].visits, visits += r.children[k].visits;
    return std::pair{sum, visits};
  };
  mcts.search(pile_at(12, 0), SearchBudget::capped(8), ex);
  const auto rerooted = mcts.search(observed(50), SearchBudget::capped(300), ex);
  ASSERT_EQ(rerooted.stats.reused_nodes, 1u) << "the matched node should be a leaf of the first tree";
  const auto frozen = mcts.search(observed(150), SearchBudget::capped(300), ex);
  ASSERT_GT(frozen.stats.reused_nodes, 1u);
  const auto [sum_before, visits_before] = sum_and_visits(rerooted);
  const auto [sum_after, visits_after] = sum_and_visits(frozen);
  ASSERT_GT(visits_after, visits_before);
  const double new_mean = (sum_after - sum_before) / static_cast<double>(visits_after - visits_before);
  EXPECT_GT(std::abs(new_mean), 0.1) << "the frozen search ran from a frame before its root's";
}

TEST(MctscdToy, TreeReuseKeepsTheMatchingSubtree) {
  const ToyGame g;
  MctscdParams p = toy_params();
  Mctscd<ToyGame> mcts(g, p);
  InlineExecutor ex;
  const auto first = mcts.search(pile(10), SearchBudget::capped(5000), ex);
  // Play our move and an enemy reply, then search again from the resulting state.
  ToyState s = pile(10);
  test::ToyMoves m;
  g.moves(s, Player::kMax, m);
  g.apply(s, m, first.move);
  // The enemy replies 1 whenever it may; time runs until we decide again.
  for (int guard = 0; guard < 20 && g.to_move(s) != Player::kMax && !g.terminal(s); ++guard) {
    if (g.to_move(s) == Player::kNone) {
      g.advance(s, 1000);
      continue;
    }
    g.moves(s, Player::kMin, m);
    g.apply(s, m, test::ToyMove{1});
  }
  ASSERT_EQ(g.to_move(s), Player::kMax);
  const auto second = mcts.search(s, SearchBudget::capped(100), ex);
  EXPECT_GT(second.stats.reused_nodes, 0u);
  MctscdParams fresh = p;
  fresh.reuse_tree = false;
  Mctscd<ToyGame> other(g, fresh);
  other.search(pile(10), SearchBudget::capped(5000), ex);
  EXPECT_EQ(other.search(s, SearchBudget::capped(100), ex).stats.reused_nodes, 0u);
}

// The trap (two_pick_game.h): minimax picks 2; a mean over the opponent's replies flatters 1
// until the refutation has nearly all the visits.
using test::trap_rules;

// The mean of a root child, kMax's view.
double root_mean(const MctscdResult<test::TwoPickGame>& r, std::uint8_t pick) {
  const test::TwoPickGame g(trap_rules());
  for (int k = 0; k < r.n_children; ++k)
    if (r.children[k].move_hash == g.move_hash(test::TwoPickMove{pick})) return r.children[k].mean;
  return 99;
}

TEST(MctscdToy, MinimaxBackupsSeeTheRefutationThatMeansAverageAway) {
  const test::TwoPickGame g(trap_rules());
  InlineExecutor ex;
  MctscdParams p = toy_params();
  p.pw_c = 100;  // every option at once
  const auto plain = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(40), ex);
  p.minimax_weight = 1.0;
  p.minimax_visits = 1;
  const auto minimax = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(40), ex);
  ASSERT_TRUE(plain.has_move && minimax.has_move);
  // Plain means: the refuted move's mean still averages the refutation with the five replies
  // that lose (UCB1 finds the refutation, but its first visits stay in the mean).
  EXPECT_GT(root_mean(plain, 1), -0.9);
  // Minimax backups: the refuted move is worth its refutation, and the safe move is chosen.
  EXPECT_NEAR(root_mean(minimax, 1), -1.0, 1e-6);
  EXPECT_NEAR(root_mean(minimax, 2), 0.2, 1e-6);
  EXPECT_EQ(minimax.move.pick, 2);
  EXPECT_NEAR(minimax.value, 0.2, 1e-6);
  // At the opponent's nodes only: the same here (the refutation is the opponent's move).
  p.minimax_weight = 1.0;
  p.minimax_min_only = true;
  const auto min_only = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(40), ex);
  EXPECT_NEAR(root_mean(min_only, 1), -1.0, 1e-6);
  EXPECT_EQ(min_only.move.pick, 2);
  p.minimax_min_only = false;
  p.minimax_weight = 0.5;
  const auto half = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(40), ex);
  // Half weight: between the two.
  EXPECT_LT(root_mean(half, 1), root_mean(plain, 1) + 1e-9);
  EXPECT_GT(root_mean(half, 1), -1.0);
  EXPECT_EQ(half.move.pick, 2);
}

}  // namespace
// The trap of the test above, with an opponent of habit (two_pick_game.h).
template class Mctscd<test::HabitTwoPickGame>;
namespace {

using test::HabitTwoPickGame;

// Both picks are made at frame 0, the root's frame: in the game they would be simultaneous, and
// the turn-taking tree shows the opponent our pick. A blind opponent (blind_opponent) answers
// with its policy instead, so pick 1 is worth its habitual answer (+1) and is chosen; with the
// opponent searched, pick 1 is refuted and pick 2 chosen.
TEST(MctscdToy, ABlindOpponentAnswersTheRootFramesPicksWithItsPolicy) {
  const HabitTwoPickGame g(trap_rules());
  InlineExecutor ex;
  MctscdParams p = toy_params();
  p.pw_c = 100;
  p.minimax_weight = 1.0;
  p.minimax_visits = 1;
  const auto searched = Mctscd<HabitTwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(60), ex);
  p.blind_opponent = true;
  const auto blind = Mctscd<HabitTwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(60), ex);
  ASSERT_TRUE(searched.has_move && blind.has_move);
  EXPECT_EQ(searched.move.pick, 2);
  EXPECT_EQ(blind.move.pick, 1);
  auto mean_of = [&](const MctscdResult<HabitTwoPickGame>& r, std::uint8_t pick) {
    for (int k = 0; k < r.n_children; ++k)
      if (r.children[k].move_hash == g.move_hash(test::TwoPickMove{pick})) return r.children[k].mean;
    return 99.0;
  };
  EXPECT_NEAR(mean_of(blind, 1), 1.0, 1e-6);  // only the habitual answer is ever played
  EXPECT_NEAR(mean_of(blind, 2), 0.2, 1e-6);
  EXPECT_NEAR(mean_of(searched, 1), -1.0, 1e-6);
}

// Matching pennies at the root's frame: kMax picks 1 or 2, kMin replies 1 or 2 and wins (-1)
// when it matches, else loses (+1). A tree that shows kMin our pick refutes either (-1); searched
// as simultaneous (simultaneous_opponent), kMin's replies share their statistics over both of
// our picks, neither reply can be the answer to one pick, and each pick is worth about 0.
TEST(MctscdToy, ASimultaneousOpponentCannotAnswerAPickItDoesNotSee) {
  test::TwoPickRules r;
  r.options[0] = 2;
  r.options[1] = 2;
  r.second = Player::kMin;
  r.value[0][0] = r.value[1][1] = -1.0;
  r.value[0][1] = r.value[1][0] = 1.0;
  const test::TwoPickGame g(r);
  InlineExecutor ex;
  MctscdParams p = toy_params();
  p.pw_c = 100;
  p.minimax_weight = 1.0;
  p.minimax_visits = 1;
  auto mean_of = [&](const MctscdResult<test::TwoPickGame>& res, std::uint8_t pick) {
    for (int k = 0; k < res.n_children; ++k)
      if (res.children[k].move_hash == g.move_hash(test::TwoPickMove{pick})) return res.children[k].mean;
    return 99.0;
  };
  const auto seen = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(400), ex);
  EXPECT_NEAR(mean_of(seen, 1), -1.0, 1e-6);
  EXPECT_NEAR(mean_of(seen, 2), -1.0, 1e-6);
  p.simultaneous_opponent = true;
  const auto simultaneous = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(400), ex);
  ASSERT_TRUE(simultaneous.has_move);
  for (const std::uint8_t pick : {1, 2}) {
    EXPECT_GT(mean_of(simultaneous, pick), -0.6) << "pick " << int{pick};
    EXPECT_LT(mean_of(simultaneous, pick), 0.6) << "pick " << int{pick};
  }
}

// Both opponent-at-the-root-frame keys in both parallel modes (run under TSan in CI): the shared
// statistics of simultaneous_opponent are written by two workers of one tree at once.
TEST(MctscdToy, TheRootFrameOpponentKeysRunInParallel) {
  const ToyGame g;
  auto ex = sched::make_executor(2);
  for (const ParallelMode mode : {ParallelMode::kRoot, ParallelMode::kTree})
    for (const bool simultaneous : {false, true}) {
      MctscdParams p = toy_params();
      p.threads = 2;
      p.parallel = mode;
      p.simultaneous_opponent = simultaneous;
      p.blind_opponent = !simultaneous;
      p.minimax_weight = 0.5;
      Mctscd<ToyGame> mcts(g, p);
      const auto r = mcts.search(pile(12), SearchBudget::capped(4000), *ex);
      EXPECT_TRUE(r.has_move);
      EXPECT_GE(r.stats.iterations, 3990u);
      std::uint64_t visits = 0;
      for (int k = 0; k < r.n_children; ++k) visits += r.children[k].visits;
      EXPECT_GT(visits, 3000u) << "simultaneous " << simultaneous;
    }
  MctscdParams both = toy_params();
  both.blind_opponent = both.simultaneous_opponent = true;
  EXPECT_THROW(both.validate(), InvalidArgument);
}

// Two moves 0.1 apart, each followed by a die (the playout's draw among eight) worth up to
// 0.8 either way: the dice hide the move from a few playouts unless siblings share them.
test::TwoPickRules dice_rules() {
  test::TwoPickRules r;
  r.options[0] = 2;
  r.options[1] = 8;
  r.second = Player::kMax;
  const double die[8] = {-0.8, -0.5, -0.3, -0.1, 0.1, 0.3, 0.5, 0.8};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 8; ++b) r.value[a][b] = 0.1 * a + die[b];
  return r;
}

TEST(MctscdToy, CommonRandomNumbersLetSiblingsShareTheirDice) {
  const test::TwoPickGame g(dice_rules());
  InlineExecutor ex;
  MctscdParams p = toy_params();
  p.pw_c = 100;      // both moves at once
  p.max_depth = 1;   // the die is always the playout's
  p.final_choice = FinalChoice::kBestMean;
  p.exploration_c = 10;  // visits shared evenly, so means are over the same dice
  int plain_right = 0, crn_right = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    p.seed = seed;
    p.common_random = false;
    plain_right += Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(8), ex).move.pick == 2;
    p.common_random = true;
    const auto r = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(8), ex);
    crn_right += r.move.pick == 2;
    // Four playouts each: the k-th of both moves threw the same die, so the means differ by
    // the move's worth exactly.
    ASSERT_EQ(r.n_children, 2);
    ASSERT_EQ(r.children[0].visits, 4u);
    ASSERT_EQ(r.children[1].visits, 4u);
    EXPECT_NEAR(std::abs(r.children[0].mean - r.children[1].mean), 0.1, 1e-9) << "seed " << seed;
  }
  EXPECT_EQ(crn_right, 40);
  EXPECT_LT(plain_right, 36) << plain_right;  // independent dice: four throws often hide a 0.1 edge
}

// One pick at frame 0 whose consequence shows only at frame 1,000: +0.5 for pick 2, -0.5 for
// pick 1, and 0 (nothing has happened) before.
test::TwoPickRules late_rules() {
  test::TwoPickRules r;
  r.options[0] = 2;
  r.options[1] = 1;
  r.value[0][0] = -0.5;
  r.value[1][0] = 0.5;
  r.end_frame = 1000;
  return r;
}

// A 400-frame horizon before late_rules()'s consequence, every move tried, undiscounted means.
MctscdParams late_params() {
  MctscdParams p = toy_params();
  p.pw_c = 100;
  p.horizon_frames = 400;
  p.discount_per_10_frames = 1.0;
  p.final_choice = FinalChoice::kBestMean;
  return p;
}

TEST(MctscdToy, AQuietExtensionValuesAChoiceByConsequencesPastTheHorizon) {
  const test::TwoPickGame g(late_rules());
  InlineExecutor ex;
  MctscdParams p = late_params();
  const auto flat = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(20), ex);
  ASSERT_EQ(flat.n_children, 2);
  // The horizon falls before anything happens: both choices are worth nothing.
  EXPECT_EQ(flat.children[0].mean, 0.0);
  EXPECT_EQ(flat.children[1].mean, 0.0);
  p.quiet_extension_frames = 400;
  p.quiet_max_frames = 800;  // not far enough
  const auto short_ext = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(20), ex);
  EXPECT_EQ(short_ext.children[0].mean, 0.0);
  p.quiet_max_frames = 1200;
  const auto ext = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(20), ex);
  ASSERT_EQ(ext.n_children, 2);
  EXPECT_EQ(ext.move.pick, 2);
  EXPECT_NEAR(ext.value, 0.5, 1e-9);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(std::abs(ext.children[k].mean), 0.5, 1e-9);
}

TEST(MctscdToy, HorizonDeepeningLooksFurtherOnlyWhereTheOptionsTie) {
  const test::TwoPickGame g(late_rules());
  InlineExecutor ex;
  MctscdParams p = late_params();  // horizon 400, the consequence at frame 1,000
  const auto off = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(40), ex);
  ASSERT_EQ(off.n_children, 2);
  EXPECT_EQ(off.children[0].mean, 0.0);
  EXPECT_EQ(off.stats.horizon_frames, 400);
  p.deepen_after = 4;
  p.deepen_max_frames = 800;  // 400 -> 800: still before the consequence, so the tie stays
  const auto capped = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(40), ex);
  EXPECT_EQ(capped.stats.horizon_frames, 800);
  EXPECT_EQ(capped.children[0].mean, 0.0);
  EXPECT_EQ(capped.stats.iterations, 40u);  // a discarded tree's iterations still count against the cap
  p.deepen_max_frames = 1600;  // 400 -> 800 -> 1,600: past frame 1,000
  const auto deep = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(40), ex);
  ASSERT_EQ(deep.n_children, 2);
  EXPECT_EQ(deep.stats.horizon_frames, 1600);
  EXPECT_EQ(deep.move.pick, 2);
  EXPECT_NEAR(deep.value, 0.5, 1e-9);
  // Only the last tree's visits are in the result: 40 less the 2 x 4 of the discarded trees.
  EXPECT_EQ(deep.children[0].visits + deep.children[1].visits, 32u);
  // Where the options differ within the horizon, the tree keeps it.
  test::TwoPickRules soon = late_rules();
  soon.end_frame = 300;
  const test::TwoPickGame g_soon(soon);
  const auto kept = Mctscd<test::TwoPickGame>(g_soon, p).search(test::TwoPickState{}, SearchBudget::capped(40), ex);
  EXPECT_EQ(kept.stats.horizon_frames, 400);
  EXPECT_EQ(kept.move.pick, 2);
  EXPECT_EQ(kept.children[0].visits + kept.children[1].visits, 40u);
  // Root-parallel workers deepen each its own tree (40 iterations each): both trees end at
  // 1,600 frames with 32 visits, so the merged root holds 64 (72 if one had kept its first tree).
  p.threads = 2;
  auto pool = sched::make_executor(2);
  const auto two = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(80), *pool);
  EXPECT_EQ(two.stats.horizon_frames, 1600);
  EXPECT_EQ(two.move.pick, 2);
  EXPECT_EQ(two.children[0].visits + two.children[1].visits, 64u);
  p.deepen_max_frames = 0;
  EXPECT_THROW(p.validate(), InvalidArgument);
}

TEST(MctscdToy, LeafRelativePlayoutsRunPastTheHorizonFromTheirLeaf) {
  const test::TwoPickGame g(late_rules());
  InlineExecutor ex;
  MctscdParams p = late_params();
  // Both picks made, nothing is left to decide: the tree settles each child at the horizon
  // (frame 400), so playouts from there end at 900, before the consequence shows.
  p.leaf_playout_frames = 500;
  const auto short_leaf = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(20), ex);
  ASSERT_EQ(short_leaf.n_children, 2);
  EXPECT_EQ(short_leaf.children[0].mean, 0.0);
  EXPECT_EQ(short_leaf.children[1].mean, 0.0);
  p.leaf_playout_frames = 700;  // to 1,100: past frame 1,000 although the horizon is 400
  const auto leaf = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(20), ex);
  ASSERT_EQ(leaf.n_children, 2);
  EXPECT_EQ(leaf.move.pick, 2);
  EXPECT_NEAR(leaf.value, 0.5, 1e-9);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(std::abs(leaf.children[k].mean), 0.5, 1e-9);
  p.leaf_playout_frames = -1;
  EXPECT_THROW(p.validate(), InvalidArgument);
}

TEST(MctscdToy, TheLineReportsEachMoveBesideTheDefaultSibling) {
  // Two picks of kMax at the root frame (two squads): the second's default (most_probable,
  // pick 1) is worth 0.2, its pick 2 0.25, pick 3 -0.5, whatever the first pick.
  test::TwoPickRules r;
  r.options[0] = 2;
  r.options[1] = 3;
  r.second = Player::kMax;
  for (int a = 0; a < 2; ++a) r.value[a][0] = 0.2, r.value[a][1] = 0.25, r.value[a][2] = -0.5;
  const test::TwoPickGame g(r);
  InlineExecutor ex;
  MctscdParams p = toy_params();
  p.pw_c = 100;
  const auto res = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(400), ex);
  ASSERT_EQ(res.line_length, 2);
  EXPECT_EQ(res.line[1].pick, 2);
  const auto& mine = res.line_move_stat[1];
  const auto& dflt = res.line_default_stat[1];
  EXPECT_FALSE(dflt.same);
  EXPECT_GT(dflt.visits, 0u);
  EXPECT_EQ(mine.visits, res.line_visits[1]);
  EXPECT_NEAR(mine.mean, 0.25, 1e-9);
  EXPECT_NEAR(dflt.mean, 0.2, 1e-9);
  EXPECT_NEAR(mine.stddev, 0.0, 1e-6);  // every playout below it gives 0.25
  EXPECT_NEAR(dflt.stddev, 0.0, 1e-6);
}

// Two picks of kMax at the root frame. First pick 1 is best (0.6), answered by second pick 1;
// below first pick 2 the best answer is pick 3 (0.3).
test::TwoPickRules better_first_pick() {
  test::TwoPickRules r;
  r.options[0] = 2;
  r.options[1] = 3;
  r.second = Player::kMax;
  r.value[0][0] = 0.6, r.value[0][1] = -0.4, r.value[0][2] = 0.1;
  r.value[1][0] = -0.4, r.value[1][1] = -0.3, r.value[1][2] = 0.3;
  return r;
}

TEST(MctscdToy, TheLineFromAnotherRootMoveIsTheTreesAnswerBelowIt) {
  // A caller that keeps first pick 2 (plan stability) should get pick 3, the best answer to it.
  const test::TwoPickGame g(better_first_pick());
  // Searches, then checks the chosen line and the line from pick 2; returns the search's result.
  auto search_and_check = [&](Mctscd<test::TwoPickGame>& engine, Executor& ex, std::uint64_t iterations) {
    const auto res = engine.search(test::TwoPickState{}, SearchBudget::capped(iterations), ex);
    EXPECT_EQ(res.line_length, 2);
    EXPECT_EQ(res.line[0].pick, 1);
    EXPECT_EQ(res.line[1].pick, 1);
    auto kept = res;
    EXPECT_TRUE(engine.line_from(test::TwoPickMove{2}, kept));
    EXPECT_EQ(kept.line_length, 2);
    EXPECT_EQ(kept.line[0].pick, 2);
    EXPECT_EQ(kept.line[1].pick, 3);
    EXPECT_NEAR(kept.line_move_stat[1].mean, 0.3, 1e-9);
    EXPECT_NEAR(kept.line_default_stat[1].mean, -0.4, 1e-9);  // pick 1, the default, below pick 2
    std::uint64_t visits = 0;  // the root child's, merged over the trees
    for (int k = 0; k < res.n_children; ++k)
      if (res.children[k].move_hash == g.move_hash(test::TwoPickMove{2})) visits = res.children[k].visits;
    EXPECT_GT(visits, 0u);
    EXPECT_EQ(kept.line_visits[0], visits);
    EXPECT_EQ(kept.move.pick, res.move.pick);  // only the line changes
    return res;
  };
  MctscdParams p = toy_params();
  p.pw_c = 100;
  InlineExecutor ex;
  Mctscd<test::TwoPickGame> engine(g, p);
  const auto res = search_and_check(engine, ex, 400);
  // A move no tree has, or no tree at all: false, the result untouched.
  auto none = res;
  EXPECT_FALSE(engine.line_from(test::TwoPickMove{7}, none));
  EXPECT_EQ(none.line[0].pick, 1);
  EXPECT_EQ(none.line_length, 2);
  engine.clear();
  EXPECT_FALSE(engine.line_from(test::TwoPickMove{2}, none));
  EXPECT_EQ(none.line[0].pick, 1);
  // With one tree per worker (root parallel) and with one shared tree: the same answers.
  for (const ParallelMode mode : {ParallelMode::kRoot, ParallelMode::kTree}) {
    MctscdParams q = p;
    q.threads = 2;
    q.parallel = mode;
    Mctscd<test::TwoPickGame> two(g, q);
    auto ex2 = sched::make_executor(2);
    search_and_check(two, *ex2, 800);
  }
}

// Visits of the worse root move (pick 2) in a 400-iteration search of the two-pick game with
// wide progressive widening and `tune` applied to the toy parameters; the search must still
// choose the better move (pick 1) and return its two-decision line.
template <class Tune>
std::uint64_t worse_move_visits(Tune tune) {
  const test::TwoPickGame g(better_first_pick());
  InlineExecutor ex;
  MctscdParams p = toy_params();
  p.pw_c = 100;
  tune(p);
  const auto res = Mctscd<test::TwoPickGame>(g, p).search(test::TwoPickState{}, SearchBudget::capped(400), ex);
  EXPECT_EQ(res.move.pick, 1);
  EXPECT_EQ(res.line_length, 2);
  std::uint64_t v = 0;
  for (int k = 0; k < res.n_children; ++k)
    if (res.children[k].move_hash == g.move_hash(test::TwoPickMove{2})) v = res.children[k].visits;
  return v;
}

TEST(MctscdToy, TheRootsOwnExplorationConstantSpreadsTheRootsVisits) {
  auto worse_visits = [](double root_c, double c) {
    SCOPED_TRACE(testing::Message() << "root_c " << root_c << " c " << c);
    return worse_move_visits([&](MctscdParams& p) {
      p.exploration_c = c;
      p.root_exploration_c = root_c;
    });
  };
  // Negative: the same search as with c at the root.
  EXPECT_EQ(worse_visits(-1, 0.5), worse_visits(0.5, 0.5));
  // More exploration at the root gives the worse move more visits, with c below unchanged, and
  // the search still chooses the better one.
  const std::uint64_t narrow = worse_visits(0.25, 0.5), wide = worse_visits(3.0, 0.5);
  EXPECT_GT(wide, 2 * narrow);
  MctscdParams bad;
  bad.root_exploration_c = std::nan("");
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

TEST(MctscdToy, AGrowingExplorationConstantWidensOnlyNodesPastItsBase) {
  auto worse_visits = [](double growth, double base) {
    SCOPED_TRACE(testing::Message() << "growth " << growth << " base " << base);
    return worse_move_visits([&](MctscdParams& p) {
      p.exploration_growth = growth;
      p.exploration_base = base;
    });
  };
  const std::uint64_t plain = worse_visits(0, 1000);
  // No node of a 400-iteration search passes a base of 1,000 visits: the same search.
  EXPECT_EQ(worse_visits(2, 1000), plain);
  // Past a base of 20 visits the root explores wider, and still chooses the better move.
  EXPECT_GT(worse_visits(2, 20), plain + plain / 2);
  MctscdParams bad;
  bad.exploration_growth = -1;
  EXPECT_THROW(bad.validate(), InvalidArgument);
  bad = MctscdParams{};
  bad.exploration_base = std::nan("");
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

TEST(MctscdToy, ParamsValidateNamesTheField) {
  MctscdParams p;
  p.epsilon = 2;
  try {
    p.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("epsilon"), std::string::npos);
  }
  p = MctscdParams{};
  p.minimax_weight = std::nan("");
  EXPECT_THROW(p.validate(), InvalidArgument);
  p.minimax_weight = 0.5;
  p.minimax_visits = 0;
  EXPECT_THROW(p.validate(), InvalidArgument);
  p.minimax_visits = 4;
  p.quiet_extension_frames = -1;
  EXPECT_THROW(p.validate(), InvalidArgument);
  p.quiet_extension_frames = 0;
  p.quiet_epsilon = std::nan("");
  EXPECT_THROW(p.validate(), InvalidArgument);
}

}  // namespace
}  // namespace staralgo::search

