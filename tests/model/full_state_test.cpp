// States at the model's capacity: kMaxGroups groups on a map of 256 regions, played out by both
// playout paths (squad scripts, and raw orders under the learned prior). The per-step lists and
// tables of the forward model and of the scripts are sized by kMaxGroups and by the region count;
// a state this full is where one sized too small shows, and the sanitizer builds of .ci/run run
// these tests (a list of regions sized by the groups once overflowed only with 65 groups leaving
// and arriving in one step: ForwardModel.AStepWhereEveryGroupLeavesAndArrivesListsEveryRegion).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iterator>

#include "model_fixture.h"
#include "staralgo/core/rng.h"
#include "staralgo/model/action_generator.h"
#include "staralgo/model/bias_policy.h"
#include "staralgo/model/evaluation.h"
#include "staralgo/model/forward_model.h"
#include "staralgo/model/portfolio_game.h"

namespace staralgo::model {
namespace {

constexpr int kSide = 16;  // a 16 x 16 grid of regions, 256 px apart

RegionGraph big_grid() {
  RegionGraph::Builder b;
  b.set_map("big-grid", kSide * 256, kSide * 256);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) b.add_region({128.0f + 256 * x, 128.0f + 256 * y}, 6e4f);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      const int r = y * kSide + x;
      if (x + 1 < kSide) b.add_chokepoint(r, r + 1, {256.0f * (x + 1), 128.0f + 256 * y}, 96.0f);
      if (y + 1 < kSide) b.add_chokepoint(r, r + kSide, {128.0f + 256 * x, 256.0f * (y + 1)}, 96.0f);
    }
  return std::move(b).build();
}

// 64 groups a side of every race's common units and static defences, each side's groups in
// distinct regions and the two sides sharing about half of them (fights from the first step).
GameState full_state(const ForwardModel& fm, std::uint64_t seed) {
  static const char* const kMobile[] = {
      "Terran_Marine",  "Terran_Firebat",   "Terran_Medic",   "Terran_Vulture", "Terran_Siege_Tank_Tank_Mode",
      "Terran_Goliath", "Terran_Wraith",    "Protoss_Zealot", "Protoss_Dragoon", "Protoss_Archon",
      "Zerg_Zergling",  "Zerg_Hydralisk",   "Zerg_Mutalisk",  "Zerg_Ultralisk", "Zerg_Overlord"};
  static const char* const kStatic[] = {"Terran_Command_Center", "Terran_Bunker", "Zerg_Sunken_Colony",
                                        "Protoss_Photon_Cannon", "Zerg_Hatchery"};
  const UnitCatalog& cat = fm.catalog();
  Rng rng(seed, 0);
  GameState s;
  s.set_frame(6000);
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < kMaxGroups / 2; ++i) {
      const auto region = static_cast<RegionId>((4 * i + (side == 1 ? 2 * static_cast<int>(rng.below(2)) : 0)) % (kSide * kSide));
      const char* type = i < 4 ? kStatic[rng.below(std::size(kStatic))] : kMobile[rng.below(std::size(kMobile))];
      const int count = i < 4 ? 1 : 1 + static_cast<int>(rng.below(12));
      EXPECT_TRUE(s.add(fm.make_group(side == 0 ? Player::kMax : Player::kMin, cat.by_name(type).id, count, region, s.frame())));
    }
  fm.normalize_root(s);
  return s;
}

struct FullStates : ::testing::Test {
  RegionGraph graph = big_grid();
  ForwardModel fm{UnitCatalog::standard(), graph};
  DestroyScoreEvaluation eval;

  void expect_sane(const GameState& s, const GameState& root, const char* where, int seed) const {
    for (const Group& g : s.groups()) {
      ASSERT_GT(g.count, 0) << where << " seed " << seed;
      ASSERT_GT(g.hp, 0) << where << " seed " << seed;
      ASSERT_LT(g.region, graph.size()) << where << " seed " << seed;
    }
    for (Player p : {Player::kMax, Player::kMin}) ASSERT_LE(s.unit_count(p), root.unit_count(p)) << where << " seed " << seed;
    const double v = eval.value(fm, s);
    ASSERT_TRUE(std::isfinite(v) && std::fabs(v) <= 1.0) << where << " seed " << seed << ": " << v;
  }
};

TEST_F(FullStates, TheStateIsFullAndBothSidesStandInSharedRegions) {
  const GameState s = full_state(fm, 1);
  EXPECT_EQ(s.size(), kMaxGroups);
  EXPECT_TRUE(s.full());
  int contested = 0;
  for (int r = 0; r < graph.size(); ++r) contested += fm.in_contact(s, static_cast<RegionId>(r));
  EXPECT_GE(contested, 8);
}

TEST_F(FullStates, ScriptPlayoutsKeepTheStateSane) {
  const PortfolioGame game(fm, eval);
  for (int seed = 1; seed <= 6; ++seed) {
    const GameState root = full_state(fm, static_cast<std::uint64_t>(seed));
    GameState s = root;
    game.infer_scripts(s, Player::kMin);
    SquadChoices buf;
    Rng rng(static_cast<std::uint64_t>(seed), 1);
    const Frame limit = s.frame() + 1440;
    long checked = 0;
    const long decisions = test::play_until(fm, s, limit, 20000, [&](Player p) {
      game.playout_step(s, p, buf, rng);
      if (++checked % 16 == 0) {
        ASSERT_NO_FATAL_FAILURE(expect_sane(s, root, "scripts", seed));
      }
    });
    EXPECT_TRUE(s.frame() >= limit || fm.terminal(s)) << "seed " << seed << ": the steps ran out at frame " << s.frame();
    // Each side's groups stand in regions of their own, so every mobile group is a squad of its
    // own, and each decides at the root before time moves on.
    long mobile = 0;
    for (const Group& g : root.groups()) mobile += !g.is_building();
    EXPECT_GE(decisions, mobile) << "seed " << seed;
    ASSERT_NO_FATAL_FAILURE(expect_sane(s, root, "scripts", seed));
    GameState settled = s;
    fm.settle_fights(settled);
    ASSERT_NO_FATAL_FAILURE(expect_sane(settled, root, "settled", seed));
  }
}

TEST_F(FullStates, RawOrderPlayoutsKeepTheStateSane) {
  ChoiceSet cs;
  JointAction j;
  BiasPolicy::Context ctx;
  for (int seed = 1; seed <= 4; ++seed) {
    const GameState root = full_state(fm, static_cast<std::uint64_t>(100 + seed));
    GameState s = root;
    Rng rng(static_cast<std::uint64_t>(seed), 2);
    const Frame limit = s.frame() + 1440;
    test::play_until(fm, s, limit, 20000, [&](Player p) {
      collect_choices(fm, s, p, cs);
      ASSERT_GT(cs.n, 0);
      if (seed % 2) {
        BiasPolicy::make_context(fm, s, p, ctx);
        BiasPolicy::sample(ctx, cs, rng, j);
      } else {
        sample_uniform(cs, rng, j);
      }
      apply_joint(fm, s, cs, j);
      ASSERT_NO_FATAL_FAILURE(expect_sane(s, root, "orders", seed));
    });
    EXPECT_TRUE(s.frame() >= limit || fm.terminal(s)) << "seed " << seed << ": the steps ran out at frame " << s.frame();
  }
}

}  // namespace
}  // namespace staralgo::model
