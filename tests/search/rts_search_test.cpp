// MCTSCD and Negamax on the real abstract game (the planner library's instances): exact
// agreement of alpha-beta, ID + TT and negamax-classic on small states, and capped determinism.
#include <gtest/gtest.h>

#include "model/test_graphs.h"
#include "staralgo/model/evaluation.h"
#include "staralgo/model/rts_game.h"
#include "staralgo/sched/executors.h"
#include "staralgo/search/mctscd.h"
#include "staralgo/search/negamax.h"

namespace staralgo::search {
namespace {

struct Rts {
  model::RegionGraph graph = test::line_graph(4);
  model::ForwardModel fm{model::UnitCatalog::standard(), graph};
  model::DestroyScoreEvaluation eval;
  model::RtsGame game{fm, eval};

  void add(model::GameState& s, Player p, const char* type, int n, RegionId r) const {
    s.add(fm.make_group(p, model::UnitCatalog::standard().by_name(type).id, n, r, s.frame()));
  }
  model::GameState small() const {
    model::GameState s;
    add(s, Player::kMax, "Terran_Marine", 8, 0);
    add(s, Player::kMax, "Terran_Vulture", 3, 1);
    add(s, Player::kMin, "Zerg_Zergling", 12, 2);
    add(s, Player::kMin, "Zerg_Hydralisk", 4, 3);
    fm.normalize_root(s);
    return s;
  }
};

TEST(RtsNegamax, AlphaBetaAndTableAgreeWithClassicMinimax) {
  const Rts rts;
  const model::GameState root = rts.small();
  for (int depth = 1; depth <= 3; ++depth) {
    NegamaxParams classic = NegamaxParams::classic(depth);
    classic.max_children = 6;
    NegamaxParams ab = classic;
    ab.alpha_beta = true;
    NegamaxParams tt = ab;
    tt.use_tt = true;
    tt.iterative_deepening = true;
    Negamax<model::RtsGame> c(rts.game, classic), a(rts.game, ab), t(rts.game, tt);
    const auto rc = c.search(root, SearchBudget{});
    const auto ra = a.search(root, SearchBudget{});
    const auto rt = t.search(root, SearchBudget{});
    ASSERT_TRUE(rc.has_move && ra.has_move && rt.has_move);
    EXPECT_EQ(rc.depth, depth);
    EXPECT_NEAR(ra.value, rc.value, 1e-6) << "depth " << depth;
    EXPECT_NEAR(rt.value, rc.value, 1e-6) << "depth " << depth;
    EXPECT_LE(ra.stats.nodes, rc.stats.nodes) << "pruning never searches more";
  }
}

TEST(RtsNegamax, NodeCappedRunsAreDeterministic) {
  const Rts rts;
  Negamax<model::RtsGame> a(rts.game, {}), b(rts.game, {});
  const auto ra = a.search(rts.small(), SearchBudget::capped(3000));
  const auto rb = b.search(rts.small(), SearchBudget::capped(3000));
  EXPECT_EQ(ra.move, rb.move);
  EXPECT_EQ(ra.depth, rb.depth);
  EXPECT_EQ(ra.stats.nodes, rb.stats.nodes);
}

TEST(RtsMctscd, RootParallelCappedRunsAreDeterministicAndLegal) {
  const Rts rts;
  for (int threads : {1, 2}) {
    MctscdParams p;
    p.threads = threads;
    auto ex = sched::make_executor(threads);
    Mctscd<model::RtsGame> a(rts.game, p), b(rts.game, p);
    const auto ra = a.search(rts.small(), SearchBudget::capped(400), *ex);
    const auto rb = b.search(rts.small(), SearchBudget::capped(400), *ex);
    ASSERT_TRUE(ra.has_move);
    EXPECT_EQ(ra.move, rb.move);
    EXPECT_EQ(ra.move_visits, rb.move_visits);
    EXPECT_EQ(ra.stats.iterations, 400u);
    // One action per ready kMax group, each among its legal ones.
    ASSERT_EQ(ra.move.n, ra.root_moves.n);
    EXPECT_EQ(ra.root_moves.n, 2);
    for (int i = 0; i < ra.move.n; ++i) EXPECT_LT(ra.move.pick[i], ra.root_moves.choice[i].n);
  }
}

TEST(RtsMctscd, TreeReuseKeepsNodesForTheSameObservation) {
  const Rts rts;
  InlineExecutor ex;
  Mctscd<model::RtsGame> m(rts.game, {});
  const auto first = m.search(rts.small(), SearchBudget::capped(300), ex);
  const auto again = m.search(rts.small(), SearchBudget::capped(300), ex);
  EXPECT_EQ(first.stats.reused_nodes, 0u);
  EXPECT_GT(again.stats.reused_nodes, 0u);
}

}  // namespace
}  // namespace staralgo::search
