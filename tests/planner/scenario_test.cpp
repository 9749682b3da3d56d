// Scenario files: the bundled ones load and plan on their analysed maps; malformed ones fail
// with the file and JSON path in the message.
#include <gtest/gtest.h>

#include <filesystem>

#include "model/test_graphs.h"
#include "staralgo/core/error.h"
#include "staralgo/mapping/map_analyzer.h"
#include "planner/planner_test_util.h"
#include "staralgo/planner/planner.h"
#include "staralgo/planner/scenario.h"
#include "test_data.h"

namespace staralgo::planner {
namespace {

using test_util::make_config;

TEST(Scenario, BundledScenariosLoadAndPlan) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::data_path("scenarios"))) {
    if (e.path().extension() != ".json") continue;
    ++files;
    const std::string path = e.path().string();
    const std::string map = scenario_map(path);
    ASSERT_TRUE(std::filesystem::exists(map)) << path << " names " << map;
    const model::RegionGraph g = mapping::load_graph(map);
    const Scenario s = load_scenario(path, g);
    for (int side = 0; side < 2; ++side) {
      EXPECT_FALSE(s.sides[side].squads.empty()) << path;
      // Mirrors are whole games (bases, production); the benchmark state has no buildings.
      if (s.name.ends_with("-mirror")) {
        EXPECT_FALSE(s.sides[side].buildings.empty()) << path;
        EXPECT_FALSE(s.sides[side].production.empty()) << path;
      }
      Planner p(g, make_config([](PlannerConfig& c) { c.algorithm = "attack-nearest"; }));
      const Plan plan = p.plan(s.snapshot(side), SearchBudget::capped(10));
      EXPECT_EQ(plan.orders.size(), s.sides[side].squads.size()) << path;
    }
    EXPECT_GT(s.frame_limit, s.frame) << path;
  }
  EXPECT_GE(files, 4);
}

TEST(Scenario, PlacementsResolve) {
  const model::RegionGraph g = test::grid_graph();  // starts in regions 0 and 15
  const Scenario s = parse_scenario(R"({"sides": [
      {"squads": [{"id": 4, "at": {"start": 1}, "units": [{"type": "Terran_Marine", "count": 5, "hp": 20}]}],
       "buildings": [{"type": "Terran_Command_Center", "at": {"region": 3}}]},
      {"squads": [{"units": [{"type": 37, "at": {"position": [1500, 1500]}}]}],
       "production": [{"every": 240, "at": {"start": 0}, "units": [{"type": "Zerg_Zergling", "count": 2}]}]}]})",
                                    g);
  EXPECT_EQ(s.sides[0].squads[0].id, 4);
  EXPECT_EQ(s.sides[0].squads[0].units[0].region, 15);
  EXPECT_EQ(*s.sides[0].squads[0].units[0].hit_points, 20.0f);
  EXPECT_EQ(s.sides[0].buildings[0].region, 3);
  EXPECT_EQ(s.sides[1].squads[0].id, 1);
  EXPECT_EQ(s.sides[1].squads[0].units[0].type_id, 37);
  EXPECT_EQ(s.sides[1].squads[0].units[0].region, 5);
  ASSERT_EQ(s.sides[1].production.size(), 1u);
  EXPECT_EQ(s.sides[1].production[0].start, 240);
  EXPECT_EQ(s.sides[1].production[0].units[0].region, 0);
  const Snapshot snap = s.snapshot(1);
  EXPECT_EQ(snap.squads.size(), 1u);
  EXPECT_EQ(snap.enemies.size(), 2u);  // the marines and the command center
}

// Without a frame_limit a game lasts ten minutes from the scenario's start, whatever that start:
// a late-game scenario must not end before its first decision.
TEST(Scenario, GamesLastTenMinutesFromTheStartByDefault) {
  const model::RegionGraph g = test::grid_graph();
  EXPECT_EQ(parse_scenario(R"({"sides": [{}, {}]})", g).frame_limit, kDefaultGameFrames);
  const Scenario late = parse_scenario(R"({"frame": 20000, "sides": [{}, {}]})", g);
  EXPECT_EQ(late.frame_limit, 20000 + kDefaultGameFrames);
  EXPECT_EQ(parse_scenario(R"({"frame": 20000, "frame_limit": 20024, "sides": [{}, {}]})", g).frame_limit, 20024);
}

TEST(Scenario, MalformedFilesNameTheProblem) {
  const model::RegionGraph g = test::grid_graph();
  auto fails = [&](const char* text, const std::string& needle) {
    try {
      parse_scenario(text, g, "t.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  fails("{", "t.json: malformed JSON");
  fails(R"({"frame": 1e999, "sides": [{}, {}]})", "t.json: malformed JSON");  // out of double range: still our error
  fails(R"({"sides": []})", "needs exactly 2 sides");
  fails(R"({"sidez": []})", "unknown field 'sidez'");
  fails(R"({"sides": [{"squads": [{"units": [{"type": "Terran_Marine"}]}]}, {}]})", "sides[0].squads[0].units[0]: missing 'at'");
  fails(R"({"sides": [{"squads": [{"units": [{"type": "Terran_Marine", "count": -2, "at": {"region": 1}}]}]}, {}]})", "count: -2");
  fails(R"({"sides": [{"squads": [{"units": [{"type": "Terran_Marine", "at": {"start": 5}}]}]}, {}]})", "start 5 does not exist");
  fails(R"({"sides": [{"squads": [{"units": [{"type": "Terran_Marine", "at": {"region": 99}}]}]}, {}]})", "outside 0..16");
  fails(R"({"sides": [{"upgrades": "Terran_Infantry_Weapons=7"}, {}]})", "sides[0].upgrades");
  fails(R"({"sides": [{"production": [{"units": []}]}, {}]})", "missing 'every'");
  fails(R"({"frame": 9000, "frame_limit": 9000, "sides": [{}, {}]})", "t.json: frame_limit: 9000 is not after the scenario's start frame 9000");
  EXPECT_THROW(load_scenario("/nonexistent/s.json", g), ParseError);
}

}  // namespace
}  // namespace staralgo::planner
