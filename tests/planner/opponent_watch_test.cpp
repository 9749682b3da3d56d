// OpponentWatch: when the planner counts the enemy as having moved, and the passive-opponent
// model that reads it (`mctscd:passive`, on by default; passive=0 searches the opponent's
// answers at the root's frame whatever it has been seen doing).
#include <gtest/gtest.h>

#include "model/test_graphs.h"
#include "planner/opponent_watch.h"
#include "planner/planner_test_util.h"
#include "staralgo/core/error.h"
#include "staralgo/planner/planner.h"

namespace staralgo::planner {
namespace {

model::Group enemy(RegionId region, model::Order order = model::Order::kIdle, bool building = false) {
  model::Group g;
  g.player = Player::kMin;
  g.count = 3;
  g.region = g.target = region;
  g.order = building ? model::Order::kNothing : order;
  g.flags = building ? model::Group::kFlagBuilding : 0;
  return g;
}

model::GameState state(Frame frame, std::initializer_list<model::Group> groups) {
  model::GameState s;
  s.set_frame(frame);
  model::Group own;  // our side is never watched
  own.count = 5;
  own.region = 2;
  own.order = model::Order::kMove;
  s.add(own);
  for (const model::Group& g : groups) s.add(g);
  return s;
}

TEST(OpponentWatch, AnEnemyThatHoldsAndProducesAtItsBuildingsIsNotSeenMoving) {
  OpponentWatch w;
  EXPECT_FALSE(w.observe(state(100, {enemy(7), enemy(9, model::Order::kAttack), enemy(9, model::Order::kIdle, true)})).seen_moving);
  // Reinforcements appear where its buildings stand; a group that dies leaves no trace.
  EXPECT_FALSE(w.observe(state(124, {enemy(7), enemy(9), enemy(9, model::Order::kIdle, true)})).seen_moving);
  EXPECT_FALSE(w.observe(state(148, {enemy(9), enemy(9, model::Order::kIdle, true)})).seen_moving);
  EXPECT_FALSE(w.history().seen_moving);
}

TEST(OpponentWatch, AMoveOrderOrAGroupWhereNoneStoodBeforeIsMovement) {
  for (const model::Order o : {model::Order::kMove, model::Order::kRetreat}) {
    OpponentWatch w;
    EXPECT_FALSE(w.observe(state(100, {enemy(7)})).seen_moving);
    model::Group under_way = enemy(7, o);
    under_way.target = 8;
    EXPECT_TRUE(w.observe(state(124, {under_way})).seen_moving) << model::to_string(o);
    // Once seen, for the rest of the game.
    EXPECT_TRUE(w.observe(state(148, {enemy(7)})).seen_moving) << model::to_string(o);
  }
  OpponentWatch w;
  EXPECT_FALSE(w.observe(state(100, {enemy(7), enemy(9, model::Order::kIdle, true)})).seen_moving);
  EXPECT_TRUE(w.observe(state(124, {enemy(8), enemy(9, model::Order::kIdle, true)})).seen_moving);  // no move order seen: it arrived
  // The first observation has nothing to compare with: wherever the enemy stands, it stood.
  OpponentWatch fresh;
  EXPECT_FALSE(fresh.observe(state(100, {enemy(3), enemy(12)})).seen_moving);
}

TEST(OpponentWatch, AnEarlierFrameStartsANewGame) {
  OpponentWatch w;
  model::Group moving = enemy(7, model::Order::kMove);
  moving.target = 8;
  EXPECT_TRUE(w.observe(state(5000, {moving})).seen_moving);
  EXPECT_FALSE(w.observe(state(24, {enemy(7)})).seen_moving);
  EXPECT_FALSE(w.observe(state(48, {enemy(7)})).seen_moving);
}

using test_util::skirmish;  // the enemy holds: Zealots in 5, Dragoons in 10, a Nexus in 15

// The same, with the Dragoons seen walking from 10 to 11.
Snapshot skirmish_dragoons_moving(Frame frame) {
  Snapshot s = skirmish(frame);
  OrderObservation o;
  o.order = model::Order::kMove;
  o.target = 11;
  o.until = frame + 100;
  s.enemies[1].order = o;
  return s;
}

Plan plan_with(const char* algorithm, const std::vector<Snapshot>& calls) {
  PlannerConfig cfg;
  cfg.algorithm = algorithm;
  cfg.seed = 5;
  Planner planner(test::grid_graph(), cfg);
  Plan last;
  for (const Snapshot& s : calls) last = planner.plan(s, SearchBudget::capped(400));
  return last;
}

void expect_same(const Plan& a, const Plan& b, const char* what) {
  EXPECT_DOUBLE_EQ(a.value, b.value) << what;
  EXPECT_EQ(a.stats.nodes, b.stats.nodes) << what;
  ASSERT_EQ(a.orders.size(), b.orders.size()) << what;
  for (std::size_t i = 0; i < a.orders.size(); ++i) EXPECT_EQ(a.orders[i].target_region, b.orders[i].target_region) << what;
}

TEST(PassiveOpponent, SearchesAsBlindUntilTheEnemyMovesThenAsTheDefault) {
  // The two models must differ on this position, or the comparisons below would not tell them apart.
  const Plan blind = plan_with("mctscd:blind=1", {skirmish(1000)});
  const Plan answers = plan_with("mctscd:passive=0", {skirmish(1000)});
  ASSERT_TRUE(blind.value != answers.value || blind.stats.nodes != answers.stats.nodes);
  expect_same(plan_with("mctscd:passive=1", {skirmish(1000)}), blind, "an enemy never seen moving");
  expect_same(plan_with("mctscd:passive=1", {skirmish_dragoons_moving(1000)}), plan_with("mctscd:passive=0", {skirmish_dragoons_moving(1000)}),
              "an enemy under a move order");
  // Seen once, remembered: the later call finds the enemy holding again and still searches
  // its answers, also after new upgrades rebuilt the strategy.
  Snapshot upgraded = skirmish(1048);
  upgraded.enemy_upgrades.set(model::Upgrade::kProtossGroundWeapons, 1);
  const std::vector<Snapshot> calls = {skirmish_dragoons_moving(1000), upgraded};
  expect_same(plan_with("mctscd:passive=1", calls), plan_with("mctscd:passive=0", calls), "an enemy seen moving before");
  const std::vector<Snapshot> still = {skirmish(1000), upgraded};
  expect_same(plan_with("mctscd:passive=1", still), plan_with("mctscd:blind=1", still), "an enemy still never seen moving");
  expect_same(plan_with("mctscd", still), plan_with("mctscd:passive=1", still), "the default");
}

// Negamax over scripts keeps the same model of the opponent (key `passive`, on).
TEST(PassiveOpponent, NegamaxSearchesAsBlindUntilTheEnemyMoves) {
  const Plan blind = plan_with("negamax:blind=1", {skirmish(1000)});
  const Plan answers = plan_with("negamax:passive=0", {skirmish(1000)});
  ASSERT_TRUE(blind.value != answers.value || blind.stats.nodes != answers.stats.nodes);
  expect_same(plan_with("negamax", {skirmish(1000)}), blind, "an enemy never seen moving");
  const std::vector<Snapshot> calls = {skirmish_dragoons_moving(1000), skirmish(1048)};
  expect_same(plan_with("negamax", calls), plan_with("negamax:passive=0", calls), "an enemy seen moving before");
}

TEST(PassiveOpponent, PrepareAndObserveDoNotRecordTheEnemy) {
  // Neither may change a plan: an enemy they saw moving is not remembered by the next plan().
  PlannerConfig cfg;
  cfg.algorithm = "mctscd";
  cfg.seed = 5;
  Planner prepared(test::grid_graph(), cfg), observed(test::grid_graph(), cfg);
  prepared.prepare(skirmish_dragoons_moving(1000));
  (void)observed.observe(skirmish_dragoons_moving(1000));
  const Plan alone = plan_with("mctscd", {skirmish(1000)});
  expect_same(prepared.plan(skirmish(1000), SearchBudget::capped(400)), alone, "after prepare()");
  expect_same(observed.plan(skirmish(1000), SearchBudget::capped(400)), alone, "after observe()");
}

TEST(PassiveOpponent, ExcludesTheSimultaneousModelWithANamedError) {
  // By default passive gives way: simultaneous=1 alone is the simultaneous model.
  PlannerConfig plain;
  plain.algorithm = "mctscd:simultaneous=1";
  plain.seed = 5;
  Planner simultaneous(test::grid_graph(), plain);
  const Plan p = simultaneous.plan(skirmish(1000), SearchBudget::capped(400));
  EXPECT_EQ(p.orders.size(), 3u);
  expect_same(p, plan_with("mctscd:simultaneous=1,passive=0", {skirmish(1000)}), "simultaneous=1 alone");
  // Asked for both: a named error.
  PlannerConfig cfg;
  cfg.algorithm = "mctscd:passive=1,simultaneous=1";
  try {
    Planner planner(test::grid_graph(), cfg);
    FAIL() << "accepted passive=1 with simultaneous=1";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'passive' excludes 'simultaneous'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace staralgo::planner
