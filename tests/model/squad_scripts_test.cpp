// Squad scripts, the portfolio game, convoys and fights advanced in steps: what the portfolio
// search stands on.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <string>

#include "model/model_fixture.h"
#include "staralgo/core/error.h"
#include "staralgo/core/rng.h"
#include "staralgo/model/evaluation.h"
#include "staralgo/model/portfolio_game.h"
#include "staralgo/model/squad_scripts.h"
#include "staralgo/search/game.h"

namespace staralgo::model {
namespace {

using test::ModelFixture;

UnitTypeId id(const char* name) { return UnitCatalog::standard().by_name(name).id; }

TEST(SquadScripts, NamesRoundTrip) {
  for (int s = 1; s < kScriptCount; ++s) EXPECT_EQ(script_from_string(to_string(static_cast<Script>(s))), static_cast<Script>(s));
  EXPECT_EQ(script_from_string("charge"), Script::kNone);
}

TEST(SquadScripts, SquadIsTheLargestReadyClusterOfOneRegionAndClass) {
  ModelFixture f;
  ScriptPortfolio p(*f.fm);
  GameState s;
  f.add(s, Player::kMax, "Terran_Marine", 4, 1);
  f.add(s, Player::kMax, "Terran_Marine", 12, 2);
  f.add(s, Player::kMax, "Terran_Medic", 3, 2);
  f.add(s, Player::kMax, "Terran_Wraith", 2, 2);
  f.add(s, Player::kMin, "Zerg_Zergling", 6, 15);
  f.fm->normalize_root(s);
  Squad q;
  p.next_squad(s, Player::kMax, q);
  ASSERT_EQ(q.n, 2);  // marines and medics in region 2; the wraiths fly: a squad of their own
  EXPECT_EQ(q.region, 2);
  EXPECT_FALSE(q.flyer);
}

TEST(SquadScripts, HoldComesFirstAndAdvanceHeadsForTheEnemy) {
  ModelFixture f;
  ScriptPortfolio p(*f.fm);
  GameState s;
  f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
  f.add(s, Player::kMax, "Terran_Marine", 12, 5);
  f.add(s, Player::kMin, "Zerg_Zergling", 6, 15);
  f.fm->normalize_root(s);
  Squad q;
  p.next_squad(s, Player::kMax, q);
  ScriptOption opts[kScriptCount];
  Action acts[kScriptCount * kMaxGroups];
  const int n = p.options(s, q, opts, acts);
  ASSERT_GE(n, 3);
  EXPECT_EQ(opts[0].script, Script::kHold);
  EXPECT_EQ(acts[0].order, Order::kIdle);
  int advance = -1, back = -1;
  for (int o = 0; o < n; ++o) {
    if (opts[o].scripts & (1u << static_cast<int>(Script::kAdvance))) advance = o;
    if (opts[o].scripts & (1u << static_cast<int>(Script::kFallBack))) back = o;
  }
  ASSERT_GE(advance, 0);
  ASSERT_GE(back, 0);
  EXPECT_EQ(opts[advance].goal, 15);
  ASSERT_EQ(acts[advance * q.n].order, Order::kMove);
  const auto& g = f.graph;
  EXPECT_LT(g.ground_distance(acts[advance * q.n].target, 15), g.ground_distance(5, 15));
  EXPECT_EQ(opts[back].goal, 0);
  EXPECT_FALSE(opts[back].fight);
  // Options are distinct in what the members do.
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) EXPECT_FALSE(acts[a * q.n] == acts[b * q.n]);
}

TEST(SquadScripts, InContactASquadCanOnlyFightOrLeave) {
  ModelFixture f;
  ScriptPortfolio p(*f.fm);
  GameState s;
  f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
  f.add(s, Player::kMax, "Terran_Marine", 8, 5);
  f.add(s, Player::kMin, "Zerg_Zergling", 10, 5);
  f.fm->normalize_root(s);
  Squad q;
  p.next_squad(s, Player::kMax, q);
  ScriptOption opts[kScriptCount];
  Action acts[kScriptCount * kMaxGroups];
  const int n = p.options(s, q, opts, acts);
  ASSERT_EQ(n, 2);
  EXPECT_EQ(acts[0].order, Order::kAttack);
  EXPECT_EQ(acts[1].order, Order::kRetreat);
}

TEST(SquadScripts, UnmergedEveryScriptWithAGoalIsAnOptionOfItsOwn) {
  // The fight of the test above: merged, two options stand for every script; unmerged, each
  // script with a goal is its own option (hold first), with the actions its merged option had.
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
  f.add(s, Player::kMax, "Terran_Marine", 8, 5);
  f.add(s, Player::kMin, "Zerg_Zergling", 10, 5);
  f.fm->normalize_root(s);
  ScriptParams unmerged;
  unmerged.merge = ScriptParams::Merge::kNone;
  const ScriptPortfolio merged_p(*f.fm), unmerged_p(*f.fm, unmerged);
  Squad q;
  merged_p.next_squad(s, Player::kMax, q);
  ScriptOption merged[kScriptCount], each[kScriptCount];
  Action merged_acts[kScriptCount * kMaxGroups], each_acts[kScriptCount * kMaxGroups];
  const int nm = merged_p.options(s, q, merged, merged_acts);
  const int ne = unmerged_p.options(s, q, each, each_acts);
  ASSERT_EQ(nm, 2);
  ScriptMask covered = 0;
  for (int o = 0; o < nm; ++o) covered |= merged[o].scripts;
  ASSERT_EQ(ne, std::popcount(covered));  // the scripts with a goal here, one option each
  EXPECT_GT(ne, nm);
  EXPECT_EQ(each[0].script, Script::kHold);
  for (int o = 0; o < ne; ++o) {
    EXPECT_EQ(each[o].scripts, 1u << static_cast<int>(each[o].script)) << o;
    int m = 0;
    while (m < nm && !(merged[m].scripts & each[o].scripts)) ++m;
    ASSERT_LT(m, nm) << o;
    EXPECT_EQ(each[o].goal, merged[m].goal) << to_string(each[o].script);
    EXPECT_EQ(each[o].fight, merged[m].fight) << to_string(each[o].script);
    EXPECT_EQ(each_acts[o * q.n], merged_acts[m * q.n]) << to_string(each[o].script);
    // option_for gives the same option as options() when unmerged.
    ScriptOption one;
    Action one_acts[kMaxGroups];
    ASSERT_TRUE(unmerged_p.option_for(s, q, each[o].script, one, one_acts));
    EXPECT_EQ(one, each[o]);
  }
}

TEST(SquadScripts, AllOptionsAgreeWithEachScriptAskedAlone) {
  // options() orders the regions by distance once and asks every script's goal of that list;
  // option_for() asks one script with a pass over the regions. Over random positions on the grid
  // (ties in distance between regions, the unreachable region 16, flyers, buildings, both sides)
  // the two must name the same goal, fight and actions for every script.
  ModelFixture f;
  ScriptParams unmerged;
  unmerged.merge = ScriptParams::Merge::kNone;
  unmerged.enabled = kAllScripts;  // weakest too (off by default)
  const ScriptPortfolio p(*f.fm, unmerged);
  const char* types[] = {"Terran_Marine",   "Terran_Vulture", "Terran_Wraith",       "Terran_Bunker",       "Terran_Command_Center",
                         "Zerg_Zergling",   "Zerg_Mutalisk",  "Zerg_Sunken_Colony",  "Zerg_Hatchery",       "Zerg_Overlord",
                         "Protoss_Zealot", "Protoss_Dragoon", "Terran_Siege_Tank_Tank_Mode"};
  Rng rng(20261224);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    GameState s;
    s.set_frame(1000);
    const int groups = 2 + static_cast<int>(rng.below(18));
    for (int g = 0; g < groups; ++g)
      f.add(s, g % 2 == 0 ? Player::kMax : Player::kMin, types[rng.below(std::size(types))], 1 + static_cast<int>(rng.below(12)),
            static_cast<RegionId>(rng.below(17)));
    f.fm->normalize_root(s);
    for (const Player side : {Player::kMax, Player::kMin}) {
      Squad q;
      p.next_squad(s, side, q);
      if (q.n == 0) continue;
      ScriptOption each[kScriptCount];
      Action acts[kScriptCount * kMaxGroups];
      const int n = p.options(s, q, each, acts);
      ScriptMask covered = 0;
      for (int o = 0; o < n; ++o) covered |= each[o].scripts;
      for (int sc = 1; sc < kScriptCount; ++sc) {
        ScriptOption one;
        Action one_acts[kMaxGroups];
        const bool has = p.option_for(s, q, static_cast<Script>(sc), one, one_acts);
        ASSERT_EQ(has, (covered >> sc & 1) != 0) << "trial " << trial << " " << to_string(static_cast<Script>(sc));
        if (!has) continue;
        int o = 0;
        while (each[o].script != static_cast<Script>(sc)) ++o;
        EXPECT_EQ(one, each[o]) << "trial " << trial << " " << to_string(one.script);
        for (int m = 0; m < q.n; ++m) EXPECT_EQ(one_acts[m], acts[o * q.n + m]) << "trial " << trial << " member " << m;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

// weakest strikes the region the squad beats by the widest margin, raid the nearest it beats:
// with a few Zerglings two borders away and a bare Hatchery far off, raid goes for the
// Zerglings, weakest for the Hatchery. Off unless enabled.
TEST(SquadScripts, WeakestStrikesTheRegionItBeatsByTheWidestMargin) {
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
  f.add(s, Player::kMax, "Terran_Marine", 12, 0);
  f.add(s, Player::kMin, "Zerg_Zergling", 3, 2);
  f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
  f.add(s, Player::kMin, "Zerg_Zergling", 30, 5);  // not beaten: neither strikes here
  f.fm->normalize_root(s);
  ScriptParams all;
  all.enabled = kAllScripts;
  all.merge = ScriptParams::Merge::kNone;
  const ScriptPortfolio p(*f.fm, all);
  Squad q;
  p.next_squad(s, Player::kMax, q);
  ASSERT_GT(q.n, 0);
  ScriptOption raid, weakest;
  Action acts[kMaxGroups];
  ASSERT_TRUE(p.option_for(s, q, Script::kRaid, raid, acts));
  ASSERT_TRUE(p.option_for(s, q, Script::kWeakest, weakest, acts));
  EXPECT_EQ(raid.goal, 2);
  EXPECT_EQ(weakest.goal, 15);
  EXPECT_TRUE(weakest.fight);
  ASSERT_EQ(acts[0].order, Order::kMove);
  EXPECT_LT(f.graph.ground_distance(acts[0].target, 15), f.graph.ground_distance(0, 15));
  // Nothing it beats: no goal.
  GameState strong = s;
  f.add(strong, Player::kMin, "Zerg_Sunken_Colony", 6, 15);
  f.add(strong, Player::kMin, "Zerg_Zergling", 20, 2);
  f.fm->normalize_root(strong);
  Squad q2;
  p.next_squad(strong, Player::kMax, q2);
  EXPECT_FALSE(p.option_for(strong, q2, Script::kWeakest, weakest, acts));
  // Not offered by default.
  const ScriptPortfolio dflt(*f.fm);
  ScriptOption opts[kScriptCount];
  Action all_acts[kScriptCount * kMaxGroups];
  const int n = dflt.options(s, q, opts, all_acts);
  for (int o = 0; o < n; ++o) EXPECT_FALSE(opts[o].scripts >> static_cast<int>(Script::kWeakest) & 1);
  EXPECT_FALSE(dflt.option_for(s, q, Script::kWeakest, weakest, acts));
}

TEST(SquadScripts, MergedByGoalScriptsWithOneFirstStepStayApart) {
  // Twelve Marines at home in region 0 of the grid; 30 Zerglings in region 2 and 2 in region 3,
  // both reached through region 1. Advance heads for the nearest enemy (2), raid and gather
  // (the whole army stands together) for the one they beat (3): one first step, two goals.
  ModelFixture f;
  GameState s;
  f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
  f.add(s, Player::kMax, "Terran_Marine", 12, 0);
  f.add(s, Player::kMin, "Zerg_Zergling", 30, 2);
  f.add(s, Player::kMin, "Zerg_Zergling", 2, 3);
  f.fm->normalize_root(s);
  auto options_of = [&](ScriptParams::Merge merge, ScriptOption* out, Action* acts) {
    ScriptParams params;
    params.merge = merge;
    const ScriptPortfolio p(*f.fm, params);
    Squad q;
    p.next_squad(s, Player::kMax, q);
    EXPECT_EQ(q.n, 1);
    return p.options(s, q, out, acts);
  };
  auto option_of = [](const ScriptOption* opts, int n, Script sc) {
    for (int o = 0; o < n; ++o)
      if (opts[o].scripts & (1u << static_cast<int>(sc))) return o;
    return -1;
  };
  ScriptOption by_actions[kScriptCount], by_goals[kScriptCount];
  Action acts_a[kScriptCount * kMaxGroups], acts_g[kScriptCount * kMaxGroups];
  const int na = options_of(ScriptParams::Merge::kActions, by_actions, acts_a);
  const int ng = options_of(ScriptParams::Merge::kGoals, by_goals, acts_g);
  const int adv_a = option_of(by_actions, na, Script::kAdvance), raid_a = option_of(by_actions, na, Script::kRaid);
  const int adv_g = option_of(by_goals, ng, Script::kAdvance), raid_g = option_of(by_goals, ng, Script::kRaid);
  ASSERT_GE(adv_a, 0);
  ASSERT_GE(raid_a, 0);
  ASSERT_GE(adv_g, 0);
  ASSERT_GE(raid_g, 0);
  // By actions: one move to region 1 stands for both (the goal is advance's, the first script).
  EXPECT_EQ(adv_a, raid_a);
  EXPECT_EQ(by_actions[adv_a].goal, 2);
  EXPECT_EQ(acts_a[adv_a], (Action{Order::kMove, 1}));
  // By goals: two options with the same first step, and raid shares its goal with gather.
  EXPECT_NE(adv_g, raid_g);
  EXPECT_EQ(by_goals[adv_g].goal, 2);
  EXPECT_EQ(by_goals[raid_g].goal, 3);
  EXPECT_EQ(acts_g[adv_g], (Action{Order::kMove, 1}));
  EXPECT_EQ(acts_g[raid_g], (Action{Order::kMove, 1}));
  EXPECT_EQ(option_of(by_goals, ng, Script::kGather), raid_g);
  EXPECT_GT(ng, na);
  for (int a = 0; a < ng; ++a)
    for (int b = a + 1; b < ng; ++b) EXPECT_FALSE(by_goals[a].goal == by_goals[b].goal && by_goals[a].fight == by_goals[b].fight);
}

// What a member does under an option, the long way: its legal actions, then the one that serves
// the option (the definition member_action must keep).
Action reference_action(const ForwardModel& fm, const GameState& s, int gi, bool fight, RegionId goal) {
  Action legal[kMaxActionsPerGroup];
  const int n = fm.legal_actions(s, gi, legal);
  bool contact = false;
  for (int a = 0; a < n; ++a) contact |= legal[a].order == Order::kAttack || legal[a].order == Order::kRetreat;
  if (contact) {
    const Order want = fight ? Order::kAttack : Order::kRetreat;
    for (int a = 0; a < n; ++a)
      if (legal[a].order == want) return legal[a];
    return legal[0];
  }
  Action idle = legal[0];
  for (int a = 0; a < n; ++a)
    if (legal[a].order == Order::kIdle) idle = legal[a];
  const Group& g = s.group(gi);
  if (goal == kNoRegion || goal == g.region) return idle;
  auto dist = [&](RegionId a, RegionId b) { return g.is_flyer() ? fm.graph().air_distance(a, b) : fm.graph().ground_distance(a, b); };
  const Action* best = nullptr;
  float best_d = dist(g.region, goal);
  for (int a = 0; a < n; ++a) {
    if (legal[a].order != Order::kMove) continue;
    const float d = dist(legal[a].target, goal);
    if (d < best_d) best_d = d, best = &legal[a];
  }
  return best ? *best : idle;
}

TEST(SquadScripts, MemberActionIsTheLegalActionThatServesTheOption) {
  // Random crowded states (fights, groups leaving, flyers, buildings), both retreat rules: the
  // direct computation must pick what the legal-action list would.
  const char* types[] = {"Terran_Marine", "Terran_Siege_Tank_Tank_Mode", "Terran_Wraith", "Terran_Bunker", "Zerg_Zergling",
                         "Zerg_Mutalisk", "Zerg_Hatchery", "Protoss_Dragoon", "Zerg_Overlord", "Protoss_Zealot"};
  int checked = 0, in_contact = 0, retreats = 0;
  for (const bool allow_retreat : {true, false}) {
    ModelParams mp;
    mp.allow_retreat = allow_retreat;
    ModelFixture f(mp);
    ScriptPortfolio p(*f.fm);
    Rng rng(11);
    for (int trial = 0; trial < 200; ++trial) {
      GameState s;
      s.set_frame(1000);
      const int groups = 2 + static_cast<int>(rng.below(14));
      for (int k = 0; k < groups; ++k)
        f.add(s, k % 2 ? Player::kMin : Player::kMax, types[rng.below(10)], 1 + static_cast<int>(rng.below(8)),
              static_cast<RegionId>(rng.below(6)));
      f.fm->normalize_root(s);
      for (Group& g : s.groups())  // some groups are on their way out, some just left
        if (!g.is_building() && rng.below(4) == 0) {
          g.order = Order::kMove;
          g.target = static_cast<RegionId>(rng.below(f.graph.size()));
          g.start = s.frame() - static_cast<Frame>(rng.below(100));
          g.end = s.frame() + 50;
        }
      for (int gi = 0; gi < s.size(); ++gi)
        for (const bool fight : {true, false})
          for (const RegionId goal : {kNoRegion, s.group(gi).region, static_cast<RegionId>(rng.below(f.graph.size()))}) {
            const Action want = reference_action(*f.fm, s, gi, fight, goal);
            const Action got = p.member_action(s, gi, fight, goal);
            ASSERT_EQ(got, want) << "trial " << trial << " group " << gi << " fight " << fight << " goal " << goal;
            ++checked;
            in_contact += want.order == Order::kAttack || want.order == Order::kRetreat;
            retreats += want.order == Order::kRetreat;
          }
    }
  }
  EXPECT_GT(checked, 5000);
  EXPECT_GT(in_contact, 500);  // the contact rules were exercised, not only the moves
  EXPECT_GT(retreats, 100);
}

TEST(SquadScripts, ALongMoveWalksOnUntilTheFirstRegionWithEnemies) {
  ModelFixture f;
  ScriptPortfolio p(*f.fm);
  GameState s;
  f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
  f.add(s, Player::kMax, "Terran_Marine", 12, 0);
  f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
  f.fm->normalize_root(s);
  const int marines = 1;
  const Action first = p.member_action(s, marines, true, 15);
  ASSERT_EQ(first.order, Order::kMove);
  // Nothing on the way: the walk goes on to the goal.
  EXPECT_EQ(p.long_move(s, marines, first.target, 15), 15);
  // The goal itself, or a region with enemies, is where a walk ends.
  EXPECT_EQ(p.long_move(s, marines, 15, 15), 15);
  GameState blocked = s;
  f.add(blocked, Player::kMin, "Zerg_Zergling", 2, first.target);
  EXPECT_EQ(p.long_move(blocked, marines, first.target, 15), first.target);
  // An enemy one region further: the walk stops there, one step nearer the goal.
  GameState s2 = s;
  s2.group(marines).region = first.target;
  const Action second = p.member_action(s2, marines, true, 15);
  ASSERT_EQ(second.order, Order::kMove);
  GameState later = s;
  f.add(later, Player::kMin, "Zerg_Zergling", 2, second.target);
  EXPECT_EQ(p.long_move(later, marines, first.target, 15), second.target);
  EXPECT_LT(f.graph.ground_distance(second.target, 15), f.graph.ground_distance(first.target, 15));
}

// Playout decisions (playout_step calls) over 30 seeded 1,440-frame playouts from the fixture's
// typical state.
long playout_decisions(const ModelFixture& f, const PortfolioGame& game) {
  long total = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    GameState s = f.typical();
    game.infer_scripts(s, Player::kMin);
    SquadChoices buf;
    Rng rng(seed, 0);
    total += test::play_until(*f.fm, s, s.frame() + 1440, 10000, [&](Player pl) { game.playout_step(s, pl, buf, rng); });
  }
  return total;
}

TEST(PortfolioGame, LongMovesMakePlayoutsOfFewerDecisions) {
  ModelFixture f;
  DestroyScoreEvaluation eval;
  PortfolioParams pp;
  auto decisions = [&](bool long_moves) {
    pp.long_moves = long_moves;
    return playout_decisions(f, PortfolioGame(*f.fm, eval, pp));
  };
  const long short_walks = decisions(false), long_walks = decisions(true);
  EXPECT_LT(long_walks, short_walks * 9 / 10) << long_walks << " vs " << short_walks;
}

TEST(PortfolioGame, PlayoutNoiseScalesOnlyFightingPoolsByTheTimeElapsed) {
  ModelFixture f;
  DestroyScoreEvaluation eval;
  PortfolioParams pp;
  pp.playout_noise = 0.1;
  PortfolioGame game(*f.fm, eval, pp);
  GameState s;
  f.add(s, Player::kMax, "Terran_Marine", 10, 1);
  f.add(s, Player::kMin, "Zerg_Zergling", 10, 1);   // a fight in region 1
  f.add(s, Player::kMax, "Terran_Marine", 10, 5);   // nobody to fight in 5
  f.fm->normalize_root(s);
  for (Group& g : s.groups()) g.hp /= 2;  // wounded: a draw up is not cut at full health
  const GameState before = s;
  SquadChoices buf;
  Rng rng(7, 0);
  buf.noise_frame = s.frame() + 100;  // a later frame (the previous playout's end): nothing drawn
  game.perturb_fights(s, buf, rng);
  EXPECT_EQ(s.hash(), before.hash());
  EXPECT_EQ(buf.noise_frame, s.frame());
  double spread_short = 0, spread_long = 0;
  for (int trial = 0; trial < 200; ++trial) {
    for (const Frame elapsed : {24, 24 * 16}) {
      GameState t = before;
      buf.noise_frame = t.frame() - elapsed;
      game.perturb_fights(t, buf, rng);
      for (int i = 0; i < t.size(); ++i) {
        const Group& g = t.group(i);
        const HitPoints max_pool = f.fm->catalog().type(g.type).max_pool() * kHpOne;
        EXPECT_GE(g.hp, 1);
        EXPECT_LE(g.hp, max_pool);
        if (g.region == 5) {
          EXPECT_EQ(g.hp, before.group(i).hp) << "not fighting: untouched";
        }
        const double f_hp = static_cast<double>(g.hp) / before.group(i).hp;
        if (g.region == 1) (elapsed == 24 ? spread_short : spread_long) += std::abs(1.0 - f_hp) / 2;
      }
    }
  }
  // A second's draw moves a fighting pool by 5 % on average (|U(-0.1, 0.1)|); sixteen seconds'
  // by four times as much (sqrt(16)), less where the factor is cut at 0.25 and 1.75.
  EXPECT_GT(spread_short / 200, 0.03);
  EXPECT_LT(spread_short / 200, 0.07);
  EXPECT_GT(spread_long, 2.5 * spread_short);
  // Off by default, and bounded.
  EXPECT_EQ(PortfolioParams{}.playout_noise, 0.0);
  pp.playout_noise = 0.6;
  EXPECT_THROW(pp.validate(), InvalidArgument);
  pp.playout_noise = std::nan("");
  EXPECT_THROW(pp.validate(), InvalidArgument);
}

TEST(SquadScripts, StrengthRatioFavoursTheLargerArmy) {
  ModelFixture f;
  ScriptPortfolio p(*f.fm);
  GameState s;
  f.add(s, Player::kMax, "Protoss_Zealot", 12, 5);
  f.add(s, Player::kMin, "Protoss_Zealot", 6, 5);
  const std::int16_t a[] = {0}, b[] = {1};
  EXPECT_NEAR(p.strength_ratio(s, a, 1, b, 1), 4.0, 1e-6);  // square law: twice the army, four times the strength
  EXPECT_NEAR(p.strength_ratio(s, b, 1, a, 1), 0.25, 1e-6);
}

TEST(PortfolioGame, KMaxDecidesAllItsSquadsFirstAtTheRoot) {
  ModelFixture f;
  DestroyScoreEvaluation eval;
  PortfolioGame game(*f.fm, eval);
  GameState s = f.typical();
  ASSERT_EQ(game.to_move(s), Player::kMax);
  SquadChoices ch;
  ScriptMove mv;
  int squads = 0;
  const Frame root = s.frame();
  while (game.to_move(s) == Player::kMax && s.frame() == root) {
    game.moves(s, Player::kMax, ch);
    ASSERT_GE(ch.n, 1);
    game.decode(ch, 0, mv);
    game.apply(s, ch, mv);
    ++squads;
    ASSERT_LT(squads, 20);
  }
  EXPECT_EQ(squads, 5);  // marines+medics, tanks, vultures, goliaths, wraiths: one region or class each
  EXPECT_FALSE(s.has_ready(Player::kMax));
  EXPECT_EQ(game.to_move(s), Player::kMin);  // then the opponent answers at the same frame
}

TEST(PortfolioGame, PlayoutsKeepScriptsAndInferTheOpponent) {
  ModelFixture f;
  DestroyScoreEvaluation eval;
  PortfolioParams pp;
  pp.keep = 1.0;
  PortfolioGame game(*f.fm, eval, pp);
  GameState s = f.typical();
  game.infer_scripts(s, Player::kMin);
  for (const Group& g : s.groups())
    if (g.player == Player::kMin && !g.is_building()) {
      EXPECT_EQ(static_cast<Script>(g.script), Script::kHold);  // idle enemies are taken to hold
    }
  SquadChoices ch;
  ScriptMove mv;
  Rng rng(3, 0);
  // A squad following advance keeps it under keep = 1.
  game.moves(s, Player::kMax, ch);
  const int adv = PortfolioGame::option_of(ch, Script::kAdvance);
  ASSERT_GE(adv, 0);
  for (int m = 0; m < ch.squad.n; ++m) s.group(ch.squad.members[m]).script = static_cast<std::uint8_t>(Script::kAdvance);
  for (int k = 0; k < 20; ++k) {
    game.sample_policy(s, ch, rng, mv);
    EXPECT_EQ(mv.pick, adv);
  }
}

// default_scripts gives the default to our mobile groups without a script, and to nothing else.
TEST(PortfolioGame, DefaultScriptsGoToOurUnscriptedMobileGroupsOnly) {
  ModelFixture f;
  DestroyScoreEvaluation eval;
  PortfolioParams pp;
  pp.default_script = Script::kGather;
  PortfolioGame game(*f.fm, eval, pp);
  GameState s = f.typical();
  int advancing = -1;
  for (int i = 0; i < s.size(); ++i)
    if (s.group(i).player == Player::kMax && !s.group(i).is_building()) advancing = i;
  ASSERT_GE(advancing, 0);
  s.group(advancing).script = static_cast<std::uint8_t>(Script::kAdvance);
  game.default_scripts(s, Player::kMax);
  for (int i = 0; i < s.size(); ++i) {
    const Group& g = s.group(i);
    const Script want = g.player != Player::kMax || g.is_building() ? Script::kNone
                        : i == advancing                            ? Script::kAdvance
                                                                    : Script::kGather;
    EXPECT_EQ(static_cast<Script>(g.script), want) << "group " << i;
  }
  // Hold is what a squad without a script does anyway: nothing is written.
  PortfolioGame holding(*f.fm, eval);
  GameState h = f.typical();
  holding.default_scripts(h, Player::kMax);
  for (const Group& g : h.groups()) EXPECT_EQ(g.script, 0);
  pp.default_script = Script::kAdvance;
  EXPECT_THROW(PortfolioGame(*f.fm, eval, pp), InvalidArgument);
}

// The opponent model reads an observed move towards our buildings as advance, a retreat as
// fall-back, and any other move (going home, gathering) as hold: a defender that walks home
// fights there when attacked (fall-back would have it leave its own base in contact).
TEST(PortfolioGame, InferredScriptsReadMovesTowardsUsAsAdvanceRetreatsAsFallBackOtherMovesAsHold) {
  ModelFixture f;
  DestroyScoreEvaluation eval;
  PortfolioGame game(*f.fm, eval);
  const RegionGraph& graph = f.fm->graph();
  GameState base = f.typical();
  int zerglings = -1;
  for (int i = 0; i < base.size(); ++i)
    if (base.group(i).player == Player::kMin && base.group(i).region == 10) zerglings = i;
  ASSERT_GE(zerglings, 0);
  auto to_us = [&](RegionId r) { return std::min(graph.ground_distance(r, 0), graph.ground_distance(r, 1)); };  // our buildings
  RegionId nearer = kNoRegion, farther = kNoRegion;
  for (RegionId n : graph.neighbours(10)) {
    if (to_us(n) < to_us(10)) nearer = n;
    if (to_us(n) > to_us(10)) farther = n;
  }
  ASSERT_NE(nearer, kNoRegion);
  ASSERT_NE(farther, kNoRegion);
  auto inferred = [&](Order order, RegionId target) {
    GameState s = base;
    Group& g = s.group(zerglings);
    g.order = order;
    g.target = target;
    g.start = s.frame();
    g.end = s.frame() + 100;
    game.infer_scripts(s, Player::kMin);
    return static_cast<Script>(s.group(zerglings).script);
  };
  EXPECT_EQ(inferred(Order::kMove, nearer), Script::kAdvance);
  EXPECT_EQ(inferred(Order::kMove, farther), Script::kHold);
  EXPECT_EQ(inferred(Order::kRetreat, farther), Script::kFallBack);
  EXPECT_EQ(inferred(Order::kRetreat, nearer), Script::kAdvance);  // (towards us all the same)
}

// The tree policy's cached summary of a node's choices draws exactly what the choices do, with
// the same random numbers (search/game.h, HasChoiceSummary): along random playouts of both
// sides, every decision point compared under the three draws.
TEST(PortfolioGame, TheChoiceSummaryDrawsWhatTheChoicesDraw) {
  static_assert(search::HasChoiceSummary<PortfolioGame>);
  for (bool defends : {false, true}) {
  SCOPED_TRACE(defends ? "opponent defends" : "opponent keeps its script");
  ModelFixture f;
  DestroyScoreEvaluation eval;
  PortfolioParams pp;
  pp.keep_opponent = 0.6;
  pp.opponent_defends = defends;
  PortfolioGame game(*f.fm, eval, pp);
  Rng walk(17, 0);
  int compared = 0;
  for (int game_no = 0; game_no < 10; ++game_no) {
    GameState s = f.typical();
    game.infer_scripts(s, Player::kMin);
    for (int step = 0; step < 60 && !game.terminal(s); ++step) {
      const Player p = game.to_move(s);
      if (p == Player::kNone) {
        game.advance(s, s.frame() + 2000);
        continue;
      }
      SquadChoices ch;
      game.moves(s, p, ch);
      ChoiceSummary sum;
      game.summarize(s, ch, sum);
      EXPECT_EQ(game.move_count(sum), game.move_count(ch));
      ScriptMove a, b;
      game.most_probable(s, ch, a);
      game.most_probable(sum, b);
      EXPECT_EQ(a.pick, b.pick);
      EXPECT_TRUE(a == b);
      for (int draw = 0; draw < 8; ++draw) {
        Rng r1(100 + static_cast<std::uint64_t>(draw), 0), r2 = r1;
        game.sample_policy(s, ch, r1, a);
        game.sample_policy(sum, r2, b);
        EXPECT_EQ(a.pick, b.pick);
        EXPECT_TRUE(a == b);
        game.sample_uniform(ch, r1, a);
        game.sample_uniform(sum, r2, b);
        EXPECT_EQ(a.pick, b.pick);
        EXPECT_EQ(r1.next(), r2.next());  // the same random numbers consumed
      }
      ++compared;
      ScriptMove mv;
      game.sample_uniform(ch, walk, mv);
      game.apply(s, ch, mv);
    }
  }
  EXPECT_GT(compared, 100);
  }
}

// The opponent that answers attacks: in playouts an enemy squad keeping its script defends a
// base we are in, and holds once the threat is gone.
// steady_holds: a holding opponent out of contact stays idle to the end of the playout; in
// contact it still attacks (and decides again when the fight ends); nothing changes where its
// later decisions could differ (keep_opponent < 1, or an opponent that defends).
TEST(PortfolioGame, SteadyHoldsDropOnlyTheOpponentsRepeatedHolds) {
  ModelFixture f;
  DestroyScoreEvaluation eval;
  auto game_with = [&](bool steady, double keep_opponent, bool defends) {
    PortfolioParams pp;
    pp.steady_holds = steady;
    pp.keep_opponent = keep_opponent;
    pp.opponent_defends = defends;
    return PortfolioGame(*f.fm, eval, pp);
  };
  auto make = [&](RegionId zerglings_at) {
    GameState s;
    f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
    f.add(s, Player::kMax, "Terran_Marine", 2, 9);
    f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
    f.add(s, Player::kMin, "Zerg_Zergling", 12, zerglings_at);
    f.fm->normalize_root(s);
    for (Group& g : s.groups())
      if (g.player == Player::kMax && !g.is_building()) g.end = s.frame() + 1000;  // busy: the Zerglings decide
      else if (!g.is_building()) g.script = static_cast<std::uint8_t>(Script::kHold);
    return s;
  };
  auto zergling_end = [&](const PortfolioGame& game, RegionId at, Order& order) {
    GameState s = make(at);
    SquadChoices ch;
    Rng rng(1, 0);
    EXPECT_EQ(game.to_move(s), Player::kMin);
    game.playout_step(s, Player::kMin, ch, rng);
    for (const Group& g : s.groups())
      if (g.player == Player::kMin && !g.is_building()) {
        order = g.order;
        return g.end == kFrameNever ? kFrameNever : g.end - s.frame();
      }
    return Frame{-1};
  };
  Order order{};
  const Frame idle = f.fm->params().idle_frames;
  EXPECT_EQ(zergling_end(game_with(false, 1, false), 10, order), idle);
  EXPECT_EQ(order, Order::kIdle);
  EXPECT_EQ(zergling_end(game_with(true, 1, false), 10, order), kFrameNever);
  EXPECT_EQ(order, Order::kIdle);
  EXPECT_EQ(zergling_end(game_with(true, 1, true), 10, order), idle);  // it may defend later
  // In contact (the Marines' region) it attacks as before, to the end of the fight.
  const Frame fight = zergling_end(game_with(false, 1, false), 9, order);
  EXPECT_EQ(order, Order::kAttack);
  EXPECT_EQ(zergling_end(game_with(true, 1, false), 9, order), fight);
  EXPECT_LT(fight, idle);
  // Over whole playouts: fewer decisions.
  EXPECT_LT(playout_decisions(f, game_with(true, 1, false)), playout_decisions(f, game_with(false, 1, false)));
}

TEST(PortfolioGame, AnOpponentThatDefendsAnswersAnAttackOnItsBaseThenHolds) {
  ModelFixture f;
  DestroyScoreEvaluation eval;
  PortfolioParams pp;
  pp.opponent_defends = true;
  PortfolioGame defends(*f.fm, eval, pp), keeps(*f.fm, eval);
  auto make = [&](bool threat) {
    GameState s;
    f.add(s, Player::kMax, "Terran_Command_Center", 1, 0);
    f.add(s, Player::kMax, "Terran_Marine", 2, 9);               // next to the Zerglings
    if (threat) f.add(s, Player::kMax, "Terran_Marine", 6, 15);  // in the enemy's base, two steps away
    f.add(s, Player::kMin, "Zerg_Hatchery", 1, 15);
    f.add(s, Player::kMin, "Zerg_Zergling", 12, 10);
    f.fm->normalize_root(s);
    for (Group& g : s.groups())
      if (g.player == Player::kMax && !g.is_building()) g.end = s.frame() + 1000;  // busy: the Zerglings decide
    return s;
  };
  auto zerglings_of = [](const GameState& s) {
    for (int i = 0; i < s.size(); ++i)
      if (s.group(i).player == Player::kMin && !s.group(i).is_building()) return i;
    return -1;
  };
  GameState s = make(true);
  const int z = zerglings_of(s);
  ASSERT_GE(z, 0);
  s.group(z).script = static_cast<std::uint8_t>(Script::kAdvance);
  SquadChoices ch;
  defends.moves(s, Player::kMin, ch);
  const int defend = PortfolioGame::option_of(ch, Script::kDefend), advance = PortfolioGame::option_of(ch, Script::kAdvance);
  ASSERT_GE(defend, 0);
  ASSERT_GE(advance, 0);
  ASSERT_NE(defend, advance);
  EXPECT_EQ(ch.option[defend].goal, 15);
  EXPECT_EQ(ch.option[advance].goal, 9);
  Rng rng(5, 0);
  ScriptMove mv;
  defends.sample_policy(s, ch, rng, mv);  // keep_opponent = 1: the kept script, here defend
  EXPECT_EQ(mv.pick, defend);
  keeps.sample_policy(s, ch, rng, mv);    // without the option: advance, as observed
  EXPECT_EQ(mv.pick, advance);
  GameState p = s;
  defends.playout_step(p, Player::kMin, ch, rng);
  EXPECT_EQ(static_cast<Script>(p.group(z).script), Script::kDefend);
  EXPECT_EQ(p.group(z).order, Order::kMove);
  EXPECT_TRUE(p.group(z).target == 11 || p.group(z).target == 14);  // on the way to 15
  // The threat gone, a squad that defended holds.
  GameState q = make(false);
  const int zq = zerglings_of(q);
  q.group(zq).script = static_cast<std::uint8_t>(Script::kDefend);
  defends.moves(q, Player::kMin, ch);
  EXPECT_LT(PortfolioGame::option_of(ch, Script::kDefend), 0);
  defends.sample_policy(q, ch, rng, mv);
  EXPECT_EQ(mv.pick, PortfolioGame::option_of(ch, Script::kHold));
  defends.playout_step(q, Player::kMin, ch, rng);
  EXPECT_EQ(q.group(zq).order, Order::kIdle);
  EXPECT_EQ(q.group(zq).region, 10);
}

TEST(Convoy, GroupsSentTogetherArriveTogether) {
  for (bool convoy : {true, false}) {
    ModelParams mp;
    mp.convoy = convoy;
    ModelFixture f(mp);
    GameState s;
    f.add(s, Player::kMax, "Protoss_Zealot", 6, 5);
    f.add(s, Player::kMax, "Protoss_Dragoon", 4, 5);
    f.add(s, Player::kMin, "Protoss_Nexus", 1, 15);
    f.fm->normalize_root(s);
    const Frame now = s.frame();
    const Frame zealot = f.fm->travel_frames(s.group(0), 6), dragoon = f.fm->travel_frames(s.group(1), 6);
    ASSERT_NE(zealot, dragoon);
    const GroupAction acts[] = {{0, {Order::kMove, 6}}, {1, {Order::kMove, 6}}};
    f.fm->apply(s, Player::kMax, acts);
    if (convoy) {
      EXPECT_EQ(s.group(0).end, now + std::max(zealot, dragoon));
      EXPECT_EQ(s.group(1).end, now + std::max(zealot, dragoon));
    } else {
      EXPECT_EQ(s.group(0).end, now + zealot);
      EXPECT_EQ(s.group(1).end, now + dragoon);
    }
  }
}

// A fight advanced in steps of any size ends as it does when advanced at once: the approach
// delay a group has served is kept from one step to the next (melee units facing a longer
// range used to restart it every step and never fire), and the wound on a group's front unit
// survives the step (it used to be spread over the group's average, postponing every death:
// over 300 such fights survivors differed by 1.0-2.3 units on average and 6-17 winners
// flipped; now 0.02-0.3 and 0-2).
TEST(SteppedFights, HaveTheWinnerOfTheFightAdvancedAtOnce) {
  ModelFixture f;
  const char* kinds[] = {"Protoss_Zealot", "Protoss_Dragoon", "Zerg_Zergling", "Zerg_Hydralisk", "Terran_Marine",
                         "Terran_Firebat", "Terran_Vulture", "Zerg_Sunken_Colony"};
  Rng rng(11, 0);
  constexpr int kTrials = 100;
  int drift = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    GameState s;
    s.set_frame(1000);
    const int groups = 1 + trial % 2;  // one or two types a side
    for (Player p : {Player::kMax, Player::kMin})
      for (int k = 0; k < groups; ++k) {
        const char* t = kinds[rng.below(p == Player::kMax ? 7 : 8)];
        f.add(s, p, t, 1 + static_cast<int>(rng.below(12)), 5);
      }
    f.fm->normalize_root(s);
    for (Group& g : s.groups())
      if (!g.is_building()) g.order = Order::kIdle, g.end = kFrameNever / 2;  // nobody decides: the fight runs
    const Frame step = 1 + static_cast<Frame>(rng.below(30));
    GameState once = s, stepped = s;
    const Frame limit = s.frame() + 1500;
    f.fm->advance(once, limit);
    while (stepped.frame() < limit && !f.fm->terminal(stepped)) f.fm->advance(stepped, std::min(limit, stepped.frame() + step));
    const int a0 = once.unit_count(Player::kMax), b0 = once.unit_count(Player::kMin);
    const int a1 = stepped.unit_count(Player::kMax), b1 = stepped.unit_count(Player::kMin);
    std::string fight;
    for (const Group& g : s.groups()) fight += UnitCatalog::standard().type(g.type).name + " x" + std::to_string(g.count) + "; ";
    const std::string why = fmt::format("trial {} step {}: {}at once {}/{}, stepped {}/{}", trial, step, fight, a0, b0, a1, b1);
    EXPECT_EQ(a0 > 0, a1 > 0) << why;
    EXPECT_EQ(b0 > 0, b1 > 0) << why;
    // Survivors may differ by a unit where merged groups re-average their pools.
    EXPECT_LE(std::abs(a0 - a1), 4) << why;
    EXPECT_LE(std::abs(b0 - b1), 4) << why;
    drift += std::abs(a0 - a1) + std::abs(b0 - b1);
  }
  EXPECT_LE(drift, kTrials / 4) << "survivors drift by " << drift << " units over " << kTrials << " fights";
}

// A group fires its first volley once per fight, however the fight is cut into steps: three
// Siege Mode tanks one-shot three Zerglings at once, and 24 one-frame steps kill no more than one
// 24-frame step (re-firing the volley every step would kill three more each frame).
// Two armies in region 5 at frame 1000, holding for good: nobody decides, the fight runs.
GameState standing_fight(ModelFixture& f, const char* a, int na, const char* b, int nb) {
  GameState s;
  s.set_frame(1000);
  f.add(s, Player::kMax, a, na, 5);
  f.add(s, Player::kMin, b, nb, 5);
  f.fm->normalize_root(s);
  for (Group& g : s.groups()) g.order = Order::kIdle, g.end = kFrameNever / 2;
  return s;
}

TEST(SteppedFights, TheFirstVolleyIsFiredOncePerFight) {
  ModelFixture f;
  const GameState s = standing_fight(f, "Terran_Siege_Tank_Siege_Mode", 3, "Zerg_Zergling", 40);
  GameState once = s, stepped = s;
  f.fm->advance(once, s.frame() + 24);
  for (int k = 0; k < 24; ++k) f.fm->advance(stepped, stepped.frame() + 1);
  const int killed_once = 40 - once.unit_count(Player::kMin), killed_stepped = 40 - stepped.unit_count(Player::kMin);
  EXPECT_GE(killed_once, 3);  // the volley
  EXPECT_EQ(killed_stepped, killed_once);
  // The shooters carry the mark between steps.
  for (const Group& g : stepped.groups()) {
    if (g.player != Player::kMax) continue;
    EXPECT_TRUE(g.flags & Group::kFlagFired);
  }
}

// Suicide units strike once whatever the steps: twelve Scourges against six Mutalisks end the
// same in one-frame steps as at once (units struck by a Scourge die with it in the same step).
TEST(SteppedFights, SuicideUnitsStrikeOnceHoweverTheFightIsCut) {
  ModelFixture f;
  const GameState s = standing_fight(f, "Zerg_Scourge", 12, "Zerg_Mutalisk", 6);
  GameState once = s, stepped = s;
  f.fm->advance(once, s.frame() + 200);
  for (int k = 0; k < 200 && !f.fm->terminal(stepped); ++k) f.fm->advance(stepped, stepped.frame() + 1);
  EXPECT_EQ(once.unit_count(Player::kMax), 0);  // every Scourge struck or was shot down
  EXPECT_EQ(stepped.unit_count(Player::kMax), 0);
  EXPECT_LT(once.unit_count(Player::kMin), 6);
  EXPECT_NEAR(stepped.unit_count(Player::kMin), once.unit_count(Player::kMin), 1);
}

TEST(SteppedFights, TenZealotsBeatSixDragoonsInOneFrameSteps) {
  ModelFixture f;
  GameState s = standing_fight(f, "Protoss_Zealot", 10, "Protoss_Dragoon", 6);
  for (int k = 0; k < 2000 && !f.fm->terminal(s); ++k) f.fm->advance(s, s.frame() + 1);
  EXPECT_EQ(s.unit_count(Player::kMin), 0);
  EXPECT_GE(s.unit_count(Player::kMax), 5);
}

}  // namespace
}  // namespace staralgo::model

namespace staralgo::model {
namespace {

// Production: units appear on schedule while their side owns a building, and the arrival is a
// decision point; a side with no building gets nothing.
TEST(Production, ReinforcementsArriveOnScheduleWhileABuildingStands) {
  ModelFixture base;
  const UnitTypeId ling = id("Zerg_Zergling");
  ForwardModel fm(UnitCatalog::standard(), base.graph, {}, {},
                  {Reinforcement{Player::kMin, ling, 4, 15, 1000, 480}, Reinforcement{Player::kMax, id("Terran_Marine"), 2, 0, 0, 240}});
  GameState s;
  s.set_frame(1100);
  s.add(fm.make_group(Player::kMin, id("Zerg_Hatchery"), 1, 15, 1100));
  s.add(fm.make_group(Player::kMin, ling, 6, 14, 1100));
  s.add(fm.make_group(Player::kMax, id("Terran_Marine"), 5, 3, 1100));  // no building: no marines
  fm.normalize_root(s);
  for (Group& g : s.groups())
    if (!g.is_building()) g.order = Order::kIdle, g.end = 5000;
  fm.advance(s, 4000);
  EXPECT_EQ(s.frame(), 1480);  // the next spawn: 1000 + 480
  int lings_at_15 = 0, marines = 0;
  for (const Group& g : s.groups()) {
    if (g.type == ling && g.region == 15) {
      lings_at_15 += g.count;
      EXPECT_EQ(g.end, 1480);
    }
    if (g.player == Player::kMax) marines += g.count;
  }
  EXPECT_EQ(lings_at_15, 4);
  EXPECT_EQ(marines, 5);
  EXPECT_EQ(fm.to_move(s), Player::kMin);  // the new units decide
}

// with_production: the same rules under another schedule play exactly as a model built afresh
// with that schedule, and a bad schedule is refused as the constructor refuses it.
TEST(Production, AModelWithNewProductionPlaysAsOneBuiltAfresh) {
  ModelFixture base;
  const UnitTypeId ling = id("Zerg_Zergling"), marine = id("Terran_Marine");
  std::array<Upgrades, 2> up{};
  up[0].set(Upgrade::kMetabolicBoost, 1);
  const ForwardModel first(UnitCatalog::standard(), base.graph, up, {}, {Reinforcement{Player::kMax, marine, 2, 0, 0, 240}});
  const std::vector<Reinforcement> later = {Reinforcement{Player::kMin, ling, 4, 15, 1000, 480}};
  const std::unique_ptr<ForwardModel> moved = first.with_production(later);
  const ForwardModel fresh(UnitCatalog::standard(), base.graph, up, {}, later);
  EXPECT_EQ(moved->production(), later);
  EXPECT_EQ(first.production().size(), 1u);  // the original keeps its own
  EXPECT_EQ(moved->damage().upgrades(), fresh.damage().upgrades());
  EXPECT_FLOAT_EQ(moved->damage().speed(Player::kMax, ling), fresh.damage().speed(Player::kMax, ling));
  auto start = [&](const ForwardModel& fm) {
    GameState s;
    s.set_frame(1100);
    s.add(fm.make_group(Player::kMin, id("Zerg_Hatchery"), 1, 15, 1100));
    s.add(fm.make_group(Player::kMin, ling, 6, 14, 1100));
    s.add(fm.make_group(Player::kMax, marine, 5, 14, 1100));
    fm.normalize_root(s);
    return s;
  };
  GameState a = start(*moved), b = start(fresh);
  for (int step = 0; step < 40 && !fresh.terminal(b); ++step) {
    moved->advance(a, 6000);
    fresh.advance(b, 6000);
    ASSERT_EQ(a.size(), b.size()) << "step " << step;
    EXPECT_EQ(a.frame(), b.frame()) << "step " << step;
    for (int g = 0; g < a.size(); ++g) {
      EXPECT_EQ(a.group(g).count, b.group(g).count) << "step " << step;
      EXPECT_EQ(a.group(g).hp, b.group(g).hp) << "step " << step;
    }
    for (Group& g : a.groups())
      if (!g.is_building() && g.end <= a.frame()) g.order = Order::kIdle, g.end = a.frame() + 200;
    for (Group& g : b.groups())
      if (!g.is_building() && g.end <= b.frame()) g.order = Order::kIdle, g.end = b.frame() + 200;
  }
  EXPECT_THROW((void)first.with_production({Reinforcement{Player::kMin, id("Zerg_Hatchery"), 1, 0, 0, 480}}), InvalidArgument);
  EXPECT_THROW((void)first.with_production({Reinforcement{Player::kMin, ling, 1, 999, 0, 480}}), InvalidArgument);
}

TEST(Production, BadEntriesAreNamedErrors) {
  ModelFixture base;
  EXPECT_THROW(ForwardModel(UnitCatalog::standard(), base.graph, {}, {}, {Reinforcement{Player::kMin, id("Zerg_Hatchery"), 1, 0, 0, 480}}),
               InvalidArgument);
  EXPECT_THROW(ForwardModel(UnitCatalog::standard(), base.graph, {}, {}, {Reinforcement{Player::kMin, id("Zerg_Zergling"), 1, 999, 0, 480}}),
               InvalidArgument);
  EXPECT_THROW(ForwardModel(UnitCatalog::standard(), base.graph, {}, {}, {Reinforcement{Player::kMin, id("Zerg_Zergling"), 1, 0, 0, 3}}),
               InvalidArgument);
}

}  // namespace
}  // namespace staralgo::model
