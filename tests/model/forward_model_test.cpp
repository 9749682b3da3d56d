#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "model_fixture.h"
#include "staralgo/model/bias_policy.h"
#include "staralgo/core/error.h"
#include "staralgo/model/evaluation.h"

namespace staralgo::model {
namespace {

using test::ModelFixture;

TEST(GameState, CopyIsEqualAndIndependent) {
  ModelFixture f;
  GameState s = f.typical();
  GameState c = s;
  EXPECT_EQ(c, s);
  EXPECT_EQ(c.hash(), s.hash());
  c.group(0).count = 7;
  EXPECT_FALSE(c == s);
  static_assert(sizeof(Group) == 24);
}

TEST(GameState, MergeReaveragesHitPoints) {
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMax, "Terran_Marine", 2, 3);
  f.add(s, Player::kMax, "Terran_Marine", 2, 3);
  s.group(1).hp = 20 * kHpOne;
  s.merge_groups();
  ASSERT_EQ(s.size(), 1);
  EXPECT_EQ(s.group(0).count, 4);
  EXPECT_EQ(s.group(0).hp, 30 * kHpOne);
  // Different targets never merge (the original lost one destination).
  GameState t;
  f.add(t, Player::kMax, "Terran_Marine", 2, 3);
  f.add(t, Player::kMax, "Terran_Marine", 2, 3);
  t.group(0).order = t.group(1).order = Order::kMove;
  t.group(0).target = 2;
  t.group(1).target = 7;
  t.group(0).end = t.group(1).end = 100;
  t.merge_groups();
  EXPECT_EQ(t.size(), 2);
}

TEST(GameState, BuildingsMergeUnlessTheCallerSaysNoneWasAdded) {
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMin, "Protoss_Photon_Cannon", 1, 4);
  f.add(s, Player::kMin, "Protoss_Photon_Cannon", 1, 4);
  f.fm->normalize_root(s);  // the root merges everything, buildings too
  ASSERT_EQ(s.size(), 1);
  EXPECT_EQ(s.group(0).count, 2);
  // After the root, the forward model's steps leave buildings out of the quick test: two
  // mobile groups still merge, two buildings (which only a production step could add) do not.
  f.add(s, Player::kMin, "Protoss_Photon_Cannon", 1, 4);
  GameState t = s;
  s.merge_groups(false);
  EXPECT_EQ(s.size(), 2);
  t.merge_groups(true);
  EXPECT_EQ(t.size(), 1);
  f.add(s, Player::kMax, "Terran_Marine", 2, 3);
  f.add(s, Player::kMax, "Terran_Marine", 3, 3);
  s.merge_groups(false);
  ASSERT_EQ(s.size(), 2);  // the marines merged; once the quadratic pass runs, so do the cannons
  EXPECT_EQ(s.group(1).count, 5);
}

TEST(ForwardModel, RootIsNormalisedForTheSearchingPlayer) {
  ModelFixture f;
  GameState s;
  s.set_frame(6000);
  f.add(s, Player::kMax, "Zerg_Zergling", 6, 0);
  f.add(s, Player::kMin, "Protoss_Zealot", 2, 5);
  s.group(0).end = 0;       // stale end frames as a bot might hand them in
  s.group(1).end = 10;
  s.set_first_mover(Player::kMin);
  f.fm->normalize_root(s);
  EXPECT_EQ(f.fm->to_move(s), Player::kMax);
  for (const Group& g : s.groups()) EXPECT_GE(g.end, s.frame());
}

TEST(ForwardModel, MoveTakesDistanceOverSpeed) {
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMax, "Terran_Marine", 4, 0);
  f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
  GroupAction a{0, {Order::kMove, 1}};
  f.fm->apply(s, Player::kMax, {&a, 1});
  EXPECT_EQ(s.group(0).end, 250);  // 1000 px at 4 px/frame
  f.fm->advance(s);
  EXPECT_EQ(s.frame(), 250);
  EXPECT_EQ(s.group(0).region, 1);
  EXPECT_EQ(f.fm->to_move(s), Player::kMax);
}

TEST(ForwardModel, ContactMeansCombatAndAttackEndsWhenDecided) {
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMax, "Terran_Marine", 12, 5);
  f.add(s, Player::kMin, "Zerg_Zergling", 6, 5);
  f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
  f.fm->normalize_root(s);
  Action acts[kMaxActionsPerGroup];
  const int n = f.fm->legal_actions(s, 0, acts);
  ASSERT_GE(n, 1);
  EXPECT_EQ(acts[0].order, Order::kAttack);
  ChoiceSet cs;
  collect_choices(*f.fm, s, Player::kMax, cs);
  JointAction j;
  j.n = cs.n;
  for (int i = 0; i < cs.n; ++i) j.pick[i] = 0;
  apply_joint(*f.fm, s, cs, j);
  // The Zerglings answer at the same frame (simultaneous point), then time advances.
  EXPECT_EQ(f.fm->to_move(s), Player::kMin);
  collect_choices(*f.fm, s, Player::kMin, cs);
  j.n = cs.n;
  for (int i = 0; i < cs.n; ++i) j.pick[i] = 0;
  apply_joint(*f.fm, s, cs, j);
  f.fm->advance(s);
  EXPECT_GT(s.frame(), 0);
  EXPECT_EQ(s.unit_count(Player::kMin), 1);  // only the Hatchery is left
  EXPECT_GT(s.unit_count(Player::kMax), 6);
}

TEST(ForwardModel, RetreatLeavesTheFightAfterTheExposureWindow) {
  ModelParams p;
  p.disengage_frames = 24;
  ModelFixture f(p);
  GameState s;
  f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
  f.add(s, Player::kMax, "Terran_Marine", 4, 5);
  f.add(s, Player::kMin, "Zerg_Hydralisk", 12, 5);
  f.fm->normalize_root(s);
  Action acts[kMaxActionsPerGroup];
  const int n = f.fm->legal_actions(s, 1, acts);
  ASSERT_EQ(n, 2);
  EXPECT_EQ(acts[1].order, Order::kRetreat);
  EXPECT_EQ(acts[1].target, 0);
  GroupAction a{1, acts[1]};
  f.fm->apply(s, Player::kMax, {&a, 1});
  GroupAction hold{2, {Order::kAttack, 5}};
  f.fm->apply(s, Player::kMin, {&hold, 1});
  f.fm->advance(s, 24);
  const int after_window = s.unit_count(Player::kMax);
  f.fm->advance(s, 200);
  // No losses once out of the window (the original kept retreating units in the fight).
  EXPECT_EQ(s.unit_count(Player::kMax), after_window);
  EXPECT_GT(after_window, 1);
}

// ModelParams::skip_quiet_exits: the end of a leaving group's exposure window is a step only
// where the other side stands. A group walking out of an empty region therefore does not cut a
// fight elsewhere into two steps: the fight ends as it does without that group on the map.
TEST(ForwardModel, AGroupLeavingAnEmptyRegionDoesNotCutAFightElsewhere) {
  for (bool skip : {true, false}) {
    ModelParams p;
    p.skip_quiet_exits = skip;
    ModelFixture f(p);
    GameState fight;
    f.add(fight, Player::kMax, "Terran_Marine", 9, 5);
    f.add(fight, Player::kMin, "Zerg_Zergling", 11, 5);
    f.fm->normalize_root(fight);
    GameState with_walker = fight;
    f.add(with_walker, Player::kMax, "Terran_Vulture", 2, 0);  // region 0 holds no enemy
    f.fm->normalize_root(with_walker);
    for (GameState* s : {&fight, &with_walker}) {
      GroupAction attack{0, {Order::kAttack, 5}};
      f.fm->apply(*s, Player::kMax, {&attack, 1});
      if (s == &with_walker) {
        GroupAction walk{2, {Order::kMove, 1}};
        f.fm->apply(*s, Player::kMax, {&walk, 1});
      }
      GroupAction answer{1, {Order::kAttack, 5}};
      f.fm->apply(*s, Player::kMin, {&answer, 1});
      // Before the Vulture arrives (1,000 px at its top speed) and past its 48-frame window.
      f.fm->advance(*s, 100);
    }
    const int walker = 2;
    ASSERT_EQ(with_walker.size(), 3);
    EXPECT_EQ(with_walker.group(walker).order, Order::kMove);
    EXPECT_GT(with_walker.group(walker).end, with_walker.frame());
    EXPECT_EQ(fight.frame(), with_walker.frame()) << "skip " << skip;
    if (!skip) continue;  // a step at the window's end may round the fight's counts differently
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(fight.group(i).count, with_walker.group(i).count) << "group " << i;
      EXPECT_EQ(fight.group(i).hp, with_walker.group(i).hp) << "group " << i;
    }
  }
}

// ... and where an enemy arrives in the region the group is leaving, the window counts again:
// the leaving group takes fire until it is over, as when every window's end is a step.
TEST(ForwardModel, AnEnemyArrivingWhileAGroupLeavesStillCatchesItInItsWindow) {
  GameState result[2];
  HitPoints full_hp = 0;
  for (bool skip : {true, false}) {
    ModelParams p;
    p.skip_quiet_exits = skip;
    ModelFixture f(p);
    GameState s;
    s.set_frame(1000);
    f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
    f.add(s, Player::kMax, "Terran_Marine", 8, 1);
    f.add(s, Player::kMin, "Zerg_Hydralisk", 10, 2);
    Group& coming = s.group(2);
    coming.order = Order::kMove;  // under way from region 2 to region 1, arriving at 1,010
    coming.target = 1;
    coming.start = 900;
    coming.end = 1010;
    f.fm->normalize_root(s);
    ASSERT_EQ(s.size(), 3);
    full_hp = s.group(1).hp;
    GroupAction leave{1, {Order::kMove, 0}};  // exposed in region 1 until 1,048
    f.fm->apply(s, Player::kMax, {&leave, 1});
    f.fm->advance(s, 2000);
    ASSERT_EQ(s.frame(), 1010);  // the Hydralisks arrive: their decision
    ASSERT_EQ(f.fm->to_move(s), Player::kMin);
    GroupAction fire{2, {Order::kAttack, 1}};
    f.fm->apply(s, Player::kMin, {&fire, 1});
    for (int step = 0; step < 16 && s.size() == 3 && s.group(1).region == 1 && s.frame() < 2000; ++step) {
      f.fm->advance(s, 2000);
      if (const Player mover = f.fm->to_move(s); mover == Player::kMin) {
        GroupAction hold{2, {Order::kIdle, s.group(2).region}};
        f.fm->apply(s, mover, {&hold, 1});
      } else if (mover == Player::kMax) {
        break;
      }
    }
    result[skip ? 0 : 1] = s;
  }
  // The Marines were hit in their window, and the state is the one a step at every window's
  // end gives.
  ASSERT_EQ(result[0].size(), result[1].size());
  const Group& hit = result[0].group(1);
  EXPECT_TRUE(hit.count < 8 || hit.hp < full_hp);
  for (int i = 0; i < result[0].size(); ++i) EXPECT_EQ(result[0].group(i), result[1].group(i)) << "group " << i;
  EXPECT_EQ(result[0].frame(), result[1].frame());
}

// A step whose end is both the end of many exposure windows and many arrivals lists two
// regions a group (the one it leaves, the one it reaches) among those whose fights may have
// changed: 66 groups on a line of 132 regions, each walking from region 2k to 2k + 1 in exactly
// the exposure window's length, so one step lists 132 regions, more than there are groups.
// (Under AddressSanitizer a list sized by the groups overflows here.)
TEST(ForwardModel, AStepWhereEveryGroupLeavesAndArrivesListsEveryRegion) {
  const RegionGraph line = test::line_graph(132);
  const UnitCatalog& catalog = UnitCatalog::standard();
  const UnitTypeId marine = catalog.by_name("Terran_Marine").id;
  const ForwardModel probe(catalog, line);
  const Frame walk = probe.travel_frames(probe.make_group(Player::kMax, marine, 1, 0), 1);
  ASSERT_GT(walk, 0);
  ModelParams p;
  p.disengage_frames = walk;
  const ForwardModel fm(catalog, line, {}, p);
  GameState s;
  std::vector<GroupAction> walks;
  for (int k = 0; k < 66; ++k) {
    s.add(fm.make_group(Player::kMax, marine, 1, static_cast<RegionId>(2 * k)));
    walks.push_back({static_cast<std::int16_t>(k), {Order::kMove, static_cast<RegionId>(2 * k + 1)}});
  }
  s.add(fm.make_group(Player::kMin, catalog.by_name("Zerg_Hatchery").id, 1, 131));
  fm.apply(s, Player::kMax, walks);
  ASSERT_EQ(s.group(0).end, walk);
  fm.advance(s);
  EXPECT_EQ(s.frame(), walk);
  for (int k = 0; k < 66; ++k) {
    EXPECT_EQ(s.group(k).region, 2 * k + 1) << "group " << k;
    EXPECT_EQ(s.group(k).order, Order::kIdle) << "group " << k;
  }
}

TEST(ModelParams, FrameLengthsOutsideAGameAreRejected) {
  const RegionGraph line = test::line_graph(2);
  for (int field = 0; field < 3; ++field) {
    ModelParams p;
    (field == 0 ? p.idle_frames : field == 1 ? p.disengage_frames : p.max_attack_frames) = std::numeric_limits<Frame>::max();
    try {
      ForwardModel fm(UnitCatalog::standard(), line, {}, p);
      ADD_FAILURE() << "field " << field << " accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("ModelParams."), std::string::npos) << e.what();
    }
  }
}

TEST(ForwardModel, SettleFightsPlaysFightsUnderWayToTheirEndAndLeavesTheRest) {
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMax, "Terran_Marine", 12, 5);
  f.add(s, Player::kMin, "Zerg_Zergling", 6, 5);    // a fight the Marines win
  f.add(s, Player::kMax, "Terran_Marine", 3, 7);
  f.add(s, Player::kMin, "Zerg_Hydralisk", 6, 7);   // one they lose, but the Marines are leaving
  f.add(s, Player::kMax, "Terran_Marine", 2, 0);    // no enemy here
  f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
  f.fm->normalize_root(s);
  s.group(2).order = Order::kRetreat;
  s.group(2).target = 0;
  s.group(2).start = s.frame();
  s.group(2).end = s.frame() + 200;
  GameState settled = s;
  f.fm->settle_fights(settled);
  EXPECT_EQ(settled.frame(), s.frame());  // time does not move
  int zerglings = 0, marines_at_5 = 0, marines_at_7 = 0, marines_at_0 = 0;
  double pool_at_5 = 0;
  for (const Group& g : settled.groups()) {
    if (g.player == Player::kMin && g.region == 5) zerglings += g.count;
    if (g.player == Player::kMax && g.region == 5) marines_at_5 += g.count, pool_at_5 += static_cast<double>(g.hp) * g.count;
    if (g.player == Player::kMax && g.region == 7) marines_at_7 += g.count;
    if (g.player == Player::kMax && g.region == 0) marines_at_0 += g.count;
  }
  EXPECT_EQ(zerglings, 0);
  EXPECT_GT(marines_at_5, 0);
  EXPECT_LT(pool_at_5, static_cast<double>(s.group(0).hp) * 12);  // the Marines took damage
  EXPECT_EQ(marines_at_7, 3);  // a fight with a leaving group is left as it is
  EXPECT_EQ(marines_at_0, 2);
  // The same fight advanced to its end by the forward model leaves the same survivors.
  GameState fought = s;
  fought.group(2).order = Order::kIdle;  // (keep the other fight out of the comparison)
  fought.group(2).region = 0;
  f.fm->resolve_combat(fought, 5, 0.0f);
  int marines_fought = 0;
  for (const Group& g : fought.groups())
    if (g.player == Player::kMax && g.region == 5) marines_fought += g.count;
  EXPECT_EQ(marines_at_5, marines_fought);
}

TEST(ForwardModel, FlyersUseAirNeighbours) {
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMax, "Zerg_Mutalisk", 3, 3);
  f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
  Action acts[kMaxActionsPerGroup];
  const int n = f.fm->legal_actions(s, 0, acts);
  bool to_island = false;
  for (int k = 0; k < n; ++k) to_island |= acts[k].order == Order::kMove && acts[k].target == 16;
  EXPECT_TRUE(to_island);
  GameState t;
  f.add(t, Player::kMax, "Zerg_Zergling", 3, 3);
  const int m = f.fm->legal_actions(t, 0, acts);
  for (int k = 0; k < m; ++k) EXPECT_NE(acts[k].target, 16);
}

// The concentration term: a side whose army stands in one region is worth more than the same
// army split, by w times the difference in shares; at w = 0 only material counts.
TEST(Evaluation, ConcentrationValuesAnArmyStandingTogether) {
  ModelFixture f;
  GameState together, split;
  f.add(together, Player::kMax, "Terran_Marine", 8, 3);
  f.add(together, Player::kMin, "Terran_Marine", 4, 5);
  f.add(together, Player::kMin, "Terran_Marine", 4, 6);
  split = together;
  split.group(0).count = 4;
  f.add(split, Player::kMax, "Terran_Marine", 4, 0);
  const DestroyScoreEvaluation material;
  EvaluationParams p;
  p.concentration = 0.2;
  const DestroyScoreEvaluation positional(p);
  EXPECT_DOUBLE_EQ(material.value(*f.fm, together), 0.0);
  EXPECT_DOUBLE_EQ(material.value(*f.fm, split), 0.0);
  EXPECT_DOUBLE_EQ(positional.concentration(*f.fm, together, Player::kMax), 1.0);
  EXPECT_DOUBLE_EQ(positional.concentration(*f.fm, together, Player::kMin), 0.5);
  EXPECT_DOUBLE_EQ(positional.value(*f.fm, together), 0.2 * 0.5);
  EXPECT_DOUBLE_EQ(positional.value(*f.fm, split), 0.0);
  // Buildings stay where they are built: they do not count towards an army's share.
  f.add(split, Player::kMax, "Terran_Bunker", 1, 7);
  EXPECT_DOUBLE_EQ(positional.concentration(*f.fm, split, Player::kMax), 0.5);
  // A side without mobile units has no share; values stay within [-1, 1].
  GameState empty;
  f.add(empty, Player::kMax, "Terran_Marine", 1, 3);
  EXPECT_DOUBLE_EQ(positional.value(*f.fm, empty), 1.0);
  EvaluationParams bad;
  bad.concentration = 1.5;
  EXPECT_THROW(DestroyScoreEvaluation{bad}, InvalidArgument);
  bad.concentration = std::nan("");
  EXPECT_THROW(DestroyScoreEvaluation{bad}, InvalidArgument);
}

// The threat term: a base that a stronger enemy army can walk to within threat_frames counts as
// lost by 1 - D/A of its worth (all of it when nothing defends it), nothing when the walk is a
// frame too long or its defence is stronger; the value moves by t times that over the total.
TEST(Evaluation, ThreatCountsBasesAStrongerArmyCanReachInTime) {
  ModelFixture f;
  GameState s;
  s.set_frame(8000);
  f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
  f.add(s, Player::kMax, "Terran_Marine", 12, 10);
  f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
  const Frame walk = f.fm->travel_frames(s.group(1), 15);
  ASSERT_GT(walk, 0);
  ASSERT_LT(walk, kFrameNever);
  const DestroyScoreEvaluation material;
  EvaluationParams p;
  p.threat = 0.5;
  p.threat_frames = walk;
  const DestroyScoreEvaluation threat(p);
  double loss[2];
  threat.threatened(*f.fm, s, loss);
  const double hatchery = material.side_score(*f.fm, s, Player::kMin);
  EXPECT_DOUBLE_EQ(loss[index_of(Player::kMin)], hatchery);  // undefended: all of it
  EXPECT_DOUBLE_EQ(loss[index_of(Player::kMax)], 0.0);        // no enemy army at all
  const double sum = hatchery + material.side_score(*f.fm, s, Player::kMax);
  EXPECT_NEAR(threat.value(*f.fm, s), material.value(*f.fm, s) + 0.5 * hatchery / sum, 1e-12);
  // One frame short of the walk: out of reach.
  EvaluationParams near = p;
  near.threat_frames = walk - 1;
  DestroyScoreEvaluation(near).threatened(*f.fm, s, loss);
  EXPECT_DOUBLE_EQ(loss[index_of(Player::kMin)], 0.0);
  // A weaker defence loses part of the base, a stronger one none.
  GameState weak = s, strong = s;
  f.add(weak, Player::kMin, "Zerg_Zergling", 6, 15);
  threat.threatened(*f.fm, weak, loss);
  EXPECT_GT(loss[index_of(Player::kMin)], 0.0);
  EXPECT_LT(loss[index_of(Player::kMin)], hatchery);
  f.add(strong, Player::kMin, "Zerg_Zergling", 40, 15);
  threat.threatened(*f.fm, strong, loss);
  EXPECT_DOUBLE_EQ(loss[index_of(Player::kMin)], 0.0);
  // Two buildings in one region: each counted once, so an undefended base loses exactly its
  // owner's worth, and at t = 1 the value reaches F / (F + E), inside [-1, 1] without a clamp.
  EvaluationParams full = p;
  full.threat = 1.0;
  GameState two = s;
  f.add(two, Player::kMin, "Zerg_Spawning_Pool", 1, 15);
  const DestroyScoreEvaluation all_in(full);
  all_in.threatened(*f.fm, two, loss);
  const double e = material.side_score(*f.fm, two, Player::kMin), fm = material.side_score(*f.fm, two, Player::kMax);
  EXPECT_GT(e, hatchery);
  EXPECT_DOUBLE_EQ(loss[index_of(Player::kMin)], e);
  EXPECT_NEAR(all_in.value(*f.fm, two), fm / (fm + e), 1e-12);
  EvaluationParams bad;
  bad.threat = -0.1;
  EXPECT_THROW(DestroyScoreEvaluation{bad}, InvalidArgument);
  bad.threat = std::nan("");
  EXPECT_THROW(DestroyScoreEvaluation{bad}, InvalidArgument);
}

// contact_among (the enemies of the group's region given as a list, in any order) answers what
// contact's scan of every group answers, along random playouts with fights and moves under way.
TEST(ForwardModel, ContactAmongAListOfTheRegionsEnemiesIsContact) {
  ModelFixture f;
  int compared = 0, fighting = 0;
  for (int seed = 0; seed < 40; ++seed) {
    Rng rng(seed);
    GameState s = f.typical();
    ChoiceSet cs;
    JointAction j;
    const Frame horizon = s.frame() + 2880;
    for (int steps = 0; steps < 200; ++steps) {
      for (int i = 0; i < s.size(); ++i) {
        std::uint8_t enemies[kMaxGroups];
        int n = 0;
        for (int e = s.size() - 1; e >= 0; --e)  // reversed, as the scripts' lists run
          if (s.group(e).player != s.group(i).player && s.group(e).region == s.group(i).region)
            enemies[n++] = static_cast<std::uint8_t>(e);
        const ForwardModel::Contact a = f.fm->contact(s, i), b = f.fm->contact_among(s, i, enemies, n);
        ASSERT_EQ(a.enemy_here, b.enemy_here) << "seed " << seed << " group " << i;
        ASSERT_EQ(a.can_hit, b.can_hit) << "seed " << seed << " group " << i;
        ASSERT_EQ(a.threatened, b.threatened) << "seed " << seed << " group " << i;
        ++compared;
        fighting += a.fighting();
      }
      const Player p = f.fm->to_move(s);
      if (p == Player::kNone) {
        if (f.fm->terminal(s) || s.frame() >= horizon) break;
        f.fm->advance(s, horizon);
        continue;
      }
      collect_choices(*f.fm, s, p, cs);
      sample_uniform(cs, rng, j);
      apply_joint(*f.fm, s, cs, j);
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(fighting, 50);  // the comparison saw groups in contact, not only quiet ones
}

// Conformance over many random playouts: time is monotone, counts never grow, playouts end.
TEST(ForwardModel, RandomPlayoutInvariants) {
  ModelFixture f;
  const DestroyScoreEvaluation eval;
  for (int seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    GameState s = f.typical();
    const GameState root = s;
    ChoiceSet cs;
    JointAction j;
    BiasPolicy::Context ctx;
    int units[2] = {s.unit_count(Player::kMax), s.unit_count(Player::kMin)};
    int steps = 0;
    const Frame horizon = root.frame() + 2880;
    while (steps < 5000) {
      Player p = f.fm->to_move(s);
      if (p == Player::kNone) {
        if (f.fm->terminal(s) || s.frame() >= horizon) break;
        const Frame before = s.frame();
        f.fm->advance(s, horizon);
        ASSERT_GE(s.frame(), before);
        continue;
      }
      if (s.frame() >= horizon) break;
      collect_choices(*f.fm, s, p, cs);
      ASSERT_GT(cs.n, 0);
      if (seed % 2) {
        BiasPolicy::make_context(*f.fm, s, p, ctx);
        BiasPolicy::sample(ctx, cs, rng, j);
      } else {
        sample_uniform(cs, rng, j);
      }
      const Frame before = s.frame();
      apply_joint(*f.fm, s, cs, j);
      f.fm->advance(s, horizon);
      ASSERT_GE(s.frame(), before);
      // advance stops at a decision point: someone may act, or the game is over, or the horizon.
      ASSERT_TRUE(f.fm->to_move(s) != Player::kNone || f.fm->terminal(s) || s.frame() >= horizon) << "seed " << seed;
      for (const Group& g : s.groups()) {
        ASSERT_GT(g.count, 0);
        ASSERT_GT(g.hp, 0);
        ASSERT_LT(g.region, f.graph.size());
      }
      const int now[2] = {s.unit_count(Player::kMax), s.unit_count(Player::kMin)};
      ASSERT_LE(now[0], units[0]);
      ASSERT_LE(now[1], units[1]);
      units[0] = now[0];
      units[1] = now[1];
      ++steps;
    }
    EXPECT_LT(steps, 5000) << "seed " << seed;
    const double v = eval.value(*f.fm, s);
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(std::fabs(v), 1.0);
  }
}

// The game concept's promise that play_out relies on (it asks terminal() only after an advance
// that moved no time): advance leaves a terminal state as it is — one side gone, only buildings
// left, and a game that ended in a wipe.
TEST(ForwardModel, AdvanceLeavesATerminalStateAsItIs) {
  ModelFixture f;
  const Frame horizon = 20000;
  GameState one_side;
  one_side.set_frame(8000);
  f.add(one_side, Player::kMax, "Terran_Marine", 4, 0);
  f.add(one_side, Player::kMax, "Terran_Command_Center", 1, 1);
  GameState buildings;
  buildings.set_frame(8000);
  f.add(buildings, Player::kMax, "Terran_Command_Center", 1, 0);
  f.add(buildings, Player::kMin, "Zerg_Hatchery", 1, 2);
  GameState wipe;
  wipe.set_frame(8000);
  f.add(wipe, Player::kMax, "Terran_Marine", 12, 0);
  f.add(wipe, Player::kMin, "Zerg_Zergling", 2, 0);
  ChoiceSet cs;
  JointAction j;
  Rng rng(5);
  for (int steps = 0; steps < 500 && !f.fm->terminal(wipe) && wipe.frame() < horizon; ++steps) {
    const Player p = f.fm->to_move(wipe);
    if (p == Player::kNone) {
      f.fm->advance(wipe, horizon);
      continue;
    }
    collect_choices(*f.fm, wipe, p, cs);
    sample_uniform(cs, rng, j);
    apply_joint(*f.fm, wipe, cs, j);
  }
  for (const GameState* t : {&one_side, &buildings, &wipe}) {
    ASSERT_TRUE(f.fm->terminal(*t));
    EXPECT_EQ(f.fm->to_move(*t), Player::kNone);
    GameState after = *t;
    f.fm->advance(after, horizon);
    EXPECT_TRUE(after == *t);
    EXPECT_EQ(after.frame(), t->frame());
  }
  EXPECT_EQ(wipe.unit_count(Player::kMin), 0);  // the fight ran to its end
}

TEST(Evaluation, DefinedWhenBothArmiesAreGone) {
  ModelFixture f;
  GameState empty;
  const DestroyScoreEvaluation eval;
  EXPECT_EQ(eval.value(*f.fm, empty), 0.0);
  GameState s;
  f.add(s, Player::kMax, "Terran_Marine", 1, 0);
  EXPECT_EQ(eval.value(*f.fm, s), 1.0);
  f.add(s, Player::kMin, "Terran_Marine", 1, 2);
  EXPECT_EQ(eval.value(*f.fm, s), 0.0);
  s.group(1).hp = 20 * kHpOne;  // half health counts half
  EXPECT_NEAR(eval.value(*f.fm, s), (100 - 50) / 150.0, 1e-9);
}

}  // namespace
}  // namespace staralgo::model
