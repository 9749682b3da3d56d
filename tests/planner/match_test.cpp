// Matches: determinism under iteration caps, the obvious outcome of an attack against a
// planner that only holds, production, and the match summary.
#include <gtest/gtest.h>

#include "model/test_graphs.h"
#include "staralgo/core/error.h"
#include "staralgo/planner/match.h"

namespace staralgo::planner {
namespace {

// Side 0: a big Terran bio army next to the enemy base; side 1: a few zerglings at home.
Scenario lopsided(const model::RegionGraph& g) {
  return parse_scenario(R"({"name": "lopsided", "frame_limit": 9000, "sides": [
      {"buildings": [{"type": "Terran_Command_Center", "at": {"start": 0}}],
       "squads": [{"id": 1, "at": {"region": 10}, "units": [{"type": "Terran_Marine", "count": 20}, {"type": "Terran_Medic", "count": 4}]}]},
      {"buildings": [{"type": "Zerg_Hatchery", "at": {"start": 1}}],
       "squads": [{"id": 1, "at": {"start": 1}, "units": [{"type": "Zerg_Zergling", "count": 6}]}],
       "production": [{"every": 720, "at": {"start": 1}, "units": [{"type": "Zerg_Zergling", "count": 2}]}]}]})",
                        g);
}

PlannerConfig algo(const char* name) {
  PlannerConfig c;
  c.algorithm = name;
  return c;
}

MatchConfig capped(std::uint64_t iterations) {
  MatchConfig c;
  c.budget_ms = 0;
  c.iterations = iterations;
  c.combat_noise = 0.1;
  c.travel_noise = 0.1;
  return c;
}

TEST(Match, AttackBeatsHoldWhenAttackingWins) {
  const model::RegionGraph g = test::grid_graph();
  const Scenario s = lopsided(g);
  const GameRecord r = play_game(s, g, algo("attack-nearest"), algo("hold"), 0, capped(1));
  EXPECT_EQ(r.winner, 0);
  EXPECT_FALSE(r.by_limit) << "the attacker should destroy the base before the limit";
  EXPECT_DOUBLE_EQ(r.balance_a, 1.0);
  EXPECT_GT(r.decisions, 0);
  // Holding with the big army instead wins only on points at the limit (production keeps coming).
  const GameRecord h = play_game(s, g, algo("hold"), algo("hold"), 0, capped(1));
  EXPECT_TRUE(h.by_limit);
}

TEST(Match, SearchPlayersBeatHoldToo) {
  const model::RegionGraph g = test::grid_graph();
  const Scenario s = lopsided(g);
  for (const char* a : {"mctscd", "negamax", "simulate-retreat"}) {
    const GameRecord r = play_game(s, g, algo(a), algo("hold"), 0, capped(100));
    EXPECT_EQ(r.winner, 0) << a;
  }
}

TEST(Match, CappedGamesAreDeterministic) {
  const model::RegionGraph g = test::grid_graph();
  const Scenario s = lopsided(g);
  const GameRecord a = play_game(s, g, algo("mctscd"), algo("random"), 1, capped(20));
  const GameRecord b = play_game(s, g, algo("mctscd"), algo("random"), 1, capped(20));
  EXPECT_EQ(a.winner, b.winner);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_DOUBLE_EQ(a.balance_a, b.balance_a);
  EXPECT_EQ(a.a_iterations, b.a_iterations);
}

TEST(Match, MatchesAlternateSidesAndSummarize) {
  const model::RegionGraph g = test::grid_graph();
  MatchPlan mp;
  Scenario second = lopsided(g);
  second.name = "lopsided-again";
  mp.scenarios = {lopsided(g), second};
  mp.graphs = {&g, &g};
  mp.games = 6;
  mp.jobs = 2;
  int calls = 0, last_reported = 0;
  mp.progress = [&](const MatchResult& r, int total) {
    ++calls;
    EXPECT_EQ(total, 6);
    EXPECT_GT(r.games, last_reported);  // games finishing together are reported together
    last_reported = r.games;
  };
  const MatchResult r = play_match(mp, algo("attack-nearest"), algo("hold"), capped(1));
  EXPECT_EQ(r.games, 6);
  EXPECT_GE(calls, 1);
  EXPECT_EQ(last_reported, 6);
  EXPECT_EQ(r.a_wins + r.b_wins + r.draws, 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(r.records[i].a_side, i % 2);
    EXPECT_EQ(r.records[i].scenario_index, (i / 2) % 2);  // pairs cycle through the scenarios
    EXPECT_EQ(r.records[i].scenario, mp.scenarios[static_cast<std::size_t>(r.records[i].scenario_index)].name);
  }
  EXPECT_EQ(r.records[0].winner, 0);  // the strong side attacking wins
  EXPECT_GE(r.score_a, r.ci95_low);
  EXPECT_LE(r.score_a, r.ci95_high);
  // Same match on one job: identical records.
  mp.jobs = 1;
  mp.progress = nullptr;
  const MatchResult s = play_match(mp, algo("attack-nearest"), algo("hold"), capped(1));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(s.records[i].frames, r.records[i].frames);
}

TEST(Match, SummaryMath) {
  MatchResult r;
  // Winners, and the scenario each game was played in (none in scenario 1).
  const int winners[] = {0, 0, 0, 1, -1}, scenarios[] = {0, 2, 2, 0, 2};
  for (int i = 0; i < 5; ++i) {
    GameRecord g;
    g.winner = winners[i];
    g.scenario_index = scenarios[i];
    r.records.push_back(g);
  }
  summarize(r);
  EXPECT_EQ(r.a_wins, 3);
  EXPECT_EQ(r.b_wins, 1);
  EXPECT_EQ(r.draws, 1);
  EXPECT_DOUBLE_EQ(r.score_a, 0.7);
  ASSERT_EQ(r.per_scenario.size(), 3u);
  EXPECT_EQ(r.per_scenario[0].games, 2);
  EXPECT_EQ(r.per_scenario[0].a_wins, 1);
  EXPECT_EQ(r.per_scenario[0].b_wins, 1);
  EXPECT_DOUBLE_EQ(r.per_scenario[0].score_a, 0.5);
  EXPECT_EQ(r.per_scenario[1].games, 0);
  EXPECT_DOUBLE_EQ(r.per_scenario[1].score_a, 0.0);
  EXPECT_EQ(r.per_scenario[2].games, 3);
  EXPECT_EQ(r.per_scenario[2].a_wins, 2);
  EXPECT_EQ(r.per_scenario[2].draws, 1);
  EXPECT_DOUBLE_EQ(r.per_scenario[2].score_a, 2.5 / 3);
  EXPECT_NEAR(r.elo, -400 * std::log10(1 / 0.7 - 1), 1e-9);
  EXPECT_LT(r.ci95_low, 0.7);
  EXPECT_GT(r.ci95_high, 0.7);
}

TEST(Match, BadConfigurationsAreNamed) {
  const model::RegionGraph g = test::grid_graph();
  const Scenario s = lopsided(g);
  MatchConfig c;
  c.budget_ms = 0;
  EXPECT_THROW(play_game(s, g, algo("hold"), algo("hold"), 0, c), InvalidArgument);
  c = MatchConfig{};
  c.decision_interval = 0;
  EXPECT_THROW(play_game(s, g, algo("hold"), algo("hold"), 0, c), InvalidArgument);
  EXPECT_THROW(play_game(s, g, algo("hold"), algo("hold"), 2, MatchConfig{}), InvalidArgument);
  // A scenario built in code whose limit does not lie after its start: no game could be
  // played, so it is an error that names both frames, not a silent draw.
  Scenario late = s;
  late.frame = 20000;
  late.frame_limit = 14400;
  try {
    play_game(late, g, algo("hold"), algo("hold"), 0, capped(1));
    ADD_FAILURE() << "a game whose limit precedes its start was played";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("frame_limit 14400 is not after its start frame 20000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace staralgo::planner
