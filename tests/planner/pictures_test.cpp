// Pictures of plans, games and matches: well-formed SVG with the elements they must have — one
// marker per squad, one arrow per planned move, both players' timelines, the final frame.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "model/test_graphs.h"
#include "staralgo/planner/match.h"
#include "staralgo/planner/pictures.h"
#include "staralgo/planner/planner.h"
#include "planner/planner_test_util.h"

namespace staralgo::planner {
namespace {

using test_util::squad;
using test_util::unit;

// Tags open and close in order; returns "" or what is wrong.
std::string xml_problem(const std::string& svg) {
  std::vector<std::string> open;
  for (std::size_t i = svg.find('<'); i != std::string::npos; i = svg.find('<', i + 1)) {
    const std::size_t end = svg.find('>', i);
    if (end == std::string::npos) return "unterminated tag";
    const std::string tag = svg.substr(i + 1, end - i - 1);
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "</" + name + "> closes " + (open.empty() ? "nothing" : open.back());
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n")));
    }
    const std::size_t lt = tag.find('<');
    if (lt != std::string::npos) return "'<' inside a tag";
  }
  if (!open.empty()) return "<" + open.back() + "> never closed";
  if (svg.find("nan") != std::string::npos || svg.find("inf\"") != std::string::npos) return "a non-finite coordinate";
  return "";
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

Snapshot two_squads_and_enemies() {
  Snapshot s;
  s.frame = 1000;
  s.squads.push_back(squad(1, {unit("Terran_Marine", 12, 0), unit("Terran_Medic", 2, 0)}));
  s.squads.push_back(squad(2, {unit("Terran_Siege_Tank_Tank_Mode", 2, 5)}));
  s.squads.push_back(squad(3, {unit("Terran_Vulture", 4, 12)}));
  s.own_buildings.push_back(unit("Terran_Command_Center", 1, 0));
  s.enemies.push_back(unit("Zerg_Zergling", 20, 10));
  s.enemies.push_back(unit("Zerg_Hydralisk", 6, 10));
  s.enemies.push_back(unit("Zerg_Hatchery", 1, 15));
  return s;
}

TEST(Pictures, TheWellFormednessCheckCatchesBrokenTags) {
  EXPECT_EQ(xml_problem("<svg><g><circle r=\"1\"/></g></svg>"), "");
  EXPECT_NE(xml_problem("<svg><g></svg>"), "");
  EXPECT_NE(xml_problem("<svg><circle r=\"nan\"/></svg>"), "");
  EXPECT_NE(xml_problem("<svg><g>"), "");
}

TEST(Pictures, PlanHasOneMarkerPerSquadAndOneArrowPerMove) {
  const model::RegionGraph g = test::grid_graph();
  Planner p(g);
  const Snapshot snap = two_squads_and_enemies();
  SearchBudget b;
  b.iterations = 200;
  const Plan plan = p.plan(snap, b);
  const std::string svg = render_plan_svg(g, snap, plan);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "class=\"squad\""), 3);
  EXPECT_EQ(count(svg, "class=\"enemy\""), 2);  // one marker per region with enemies
  int moves = 0, attacks = 0, holds = 0;
  for (const auto& o : plan.orders) {
    moves += o.order == model::Order::kMove || o.order == model::Order::kRetreat;
    attacks += o.order == model::Order::kAttack;
    holds += o.order == model::Order::kIdle;
  }
  EXPECT_EQ(count(svg, "class=\"order-move\""), moves);
  EXPECT_EQ(count(svg, "class=\"order-attack\""), attacks);
  EXPECT_EQ(count(svg, "class=\"order-hold\""), holds);
  EXPECT_EQ(moves + attacks + holds, 3);
  // An order of every kind draws, whatever the search chose.
  Plan all = plan;
  all.orders[0].order = model::Order::kMove;
  all.orders[0].target_region = g.neighbours(0)[0];
  all.orders[1].order = model::Order::kAttack;
  all.orders[2].order = model::Order::kIdle;
  const std::string svg2 = render_plan_svg(g, snap, all);
  EXPECT_EQ(count(svg2, "class=\"order-move\""), 1);
  EXPECT_EQ(count(svg2, "class=\"order-attack\""), 1);
  EXPECT_EQ(count(svg2, "class=\"order-hold\""), 1);
  EXPECT_NE(svg2.find("marker-end=\"url(#arrow)\""), std::string::npos);
}

TEST(Pictures, GameAndMatchPictures) {
  const model::RegionGraph g = test::grid_graph();
  const Scenario s = parse_scenario(R"({"name": "pictured", "frame_limit": 4000, "sides": [
      {"buildings": [{"type": "Terran_Command_Center", "at": {"start": 0}}],
       "squads": [{"id": 1, "at": {"region": 10}, "units": [{"type": "Terran_Marine", "count": 20}]}]},
      {"buildings": [{"type": "Zerg_Hatchery", "at": {"start": 1}}],
       "squads": [{"id": 1, "at": {"start": 1}, "units": [{"type": "Zerg_Zergling", "count": 12}]}]}]})",
                                    g);
  MatchConfig c;
  c.budget_ms = 0;
  c.iterations = 1;
  c.timeline = true;
  PlannerConfig a, b;
  a.algorithm = "attack-nearest";
  b.algorithm = "hold";
  const GameRecord r = play_game(s, g, a, b, 0, c);
  ASSERT_GE(r.timeline.size(), 2u);
  EXPECT_EQ(r.timeline.front().frame, 0);
  EXPECT_GT(r.timeline.front().value[0], 0);
  EXPECT_FALSE(r.final_groups.empty());
  bool fought = false;
  for (const auto& t : r.timeline) fought |= t.fighting;
  EXPECT_TRUE(fought);
  const std::string svg = render_game_svg(g, r, "attack-nearest", "hold");
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "class=\"value-a\""), 1);
  EXPECT_EQ(count(svg, "class=\"value-b\""), 1);
  EXPECT_GE(count(svg, "class=\"fight\""), 1);
  EXPECT_GE(count(svg, "class=\"final-a\""), 1);
  // Without the timeline option the record stays small.
  c.timeline = false;
  EXPECT_TRUE(play_game(s, g, a, b, 0, c).timeline.empty());

  MatchResult m;
  for (int w : {0, 1, 0, -1, 0, 0}) {
    GameRecord rec;
    rec.winner = w;
    m.records.push_back(rec);
  }
  summarize(m);
  const std::string ms = render_match_svg(m, "A & co", "<B>");
  EXPECT_EQ(xml_problem(ms), "");
  EXPECT_EQ(count(ms, "class=\"game\""), 6);
  EXPECT_EQ(count(ms, "class=\"band\""), 1);
  EXPECT_NE(ms.find("A &amp; co"), std::string::npos);  // names are escaped
}

TEST(Pictures, LatencyHistogramCountsEveryCallButTheFirst) {
  const model::RegionGraph g = test::grid_graph();
  const Scenario s = parse_scenario(R"({"name": "timed", "frame_limit": 2400, "sides": [
      {"squads": [{"id": 1, "at": {"region": 1}, "units": [{"type": "Terran_Marine", "count": 4}]}]},
      {"squads": [{"id": 1, "at": {"region": 14}, "units": [{"type": "Zerg_Zergling", "count": 4}]}]}]})",
                                    g);
  MatchConfig c;
  c.budget_ms = 1;
  PlannerConfig a, b;
  a.algorithm = "mctscd";
  b.algorithm = "hold";
  const GameRecord r = play_game(s, g, a, b, 0, c);
  for (int side = 0; side < 2; ++side) {
    int calls = 0;
    for (int n : r.latency[side]) calls += n;
    EXPECT_EQ(calls, r.decisions - 1) << side;
    const LatencySummary& l = r.latency_summary[side];
    EXPECT_EQ(l.calls, calls);
    EXPECT_LE(l.p50, l.p99);
    EXPECT_LE(l.p99, l.p999);
    EXPECT_LE(l.p999, l.max);
    EXPECT_GT(l.max, 0);
    EXPECT_LE(l.over_twice_budget, l.calls);
  }
}

}  // namespace
}  // namespace staralgo::planner
