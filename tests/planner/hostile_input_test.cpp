// The hostile inputs of the reliability issue, one test each: every one is a named error (or, where
// the input is valid, a correct result), never undefined behaviour, a wrapped number or a crash.
// The fuzz targets' regression corpus (tests/fuzz/corpus/*/regress-*) replays the same inputs
// under the sanitizers; these tests pin down the answers.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "model/test_graphs.h"
#include "staralgo/core/checked.h"
#include "staralgo/core/error.h"
#include "staralgo/mapping/walk_grid.h"
#include "staralgo/model/region_graph.h"
#include "staralgo/model/unit_catalog.h"
#include "staralgo/planner/match.h"
#include "test_data.h"

namespace staralgo {
namespace {

template <class E, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(HostileInput, CheckedNumbersNameTheValueAndTheRange) {
  EXPECT_EQ(checked_integer(42.0, 0, 100, "x"), 42);
  EXPECT_NE(error_of<ParseError>([] { checked_integer(2147483648.0, 0, 1000, "count"); }).find("count = 2147483648: outside 0..1000"),
            std::string::npos);
  EXPECT_NE(error_of<ParseError>([] { checked_integer(1e300, 0, 1000, "w"); }).find("outside"), std::string::npos);
  EXPECT_NE(error_of<ParseError>([] { checked_integer(2.5, 0, 10, "n"); }).find("not an integer"), std::string::npos);
  EXPECT_NE(error_of<InvalidArgument>([] { checked_integer(std::numeric_limits<double>::quiet_NaN(), 0, 10, "n", InputError::kInvalidArgument); }).find("not an integer"),
            std::string::npos);
  EXPECT_NE(error_of<ParseError>([] { checked_number(std::numeric_limits<double>::infinity(), 0, 1, "r"); }).find("not finite"), std::string::npos);
  EXPECT_NE(error_of<ParseError>([] { checked_number(-0.5, 0, 1, "r"); }).find("outside [0, 1]"), std::string::npos);
}

TEST(HostileInput, RegionGraphSizesAreBoundedBeforeAnyCast) {
  const std::string good = test::grid_graph().to_json();
  auto with_width = [&](const std::string& value) {
    std::string s = good;
    const std::size_t k = s.find(":", s.find("\"width_px\"")) + 1;
    return s.replace(k, s.find_first_of(",}", k) - k, value);
  };
  EXPECT_EQ(model::RegionGraph::from_json(with_width("4096")).map_width_px(), 4096);
  // 1e300 px became "map size -2147483648" through an undefined cast.
  const std::string msg = error_of<ParseError>([&] { model::RegionGraph::from_json(with_width("1e300")); });
  EXPECT_NE(msg.find("map.width_px = 1e+300: outside 0..1048576"), std::string::npos) << msg;
  EXPECT_NE(error_of<ParseError>([&] { model::RegionGraph::from_json(with_width("-3")); }).find("outside"), std::string::npos);
  EXPECT_NE(error_of<ParseError>([&] { model::RegionGraph::from_json(with_width("\"wide\"")); }).find("not a number"), std::string::npos);
}

TEST(HostileInput, UnitTableIntegersBeyondTheBoundAreNamed) {
  const std::string units = read(STARALGO_DATA_DIR "/units/bw_units.csv"), weapons = read(STARALGO_DATA_DIR "/units/bw_weapons.csv");
  const std::size_t first_row = units.find('\n') + 1;
  // Terran_Marine's hit points (the 5th column) as 2^31: once a "negative statistic" by a wrapping cast.
  std::string big = units;
  std::size_t k = first_row;
  for (int comma = 0; comma < 4; ++comma) k = big.find(',', k) + 1;
  big.replace(k, big.find(',', k) - k, "2147483648");
  const std::string msg = error_of<ParseError>([&] { model::UnitCatalog::from_csv(big, weapons, "t"); });
  EXPECT_NE(msg.find("bw_units.csv:2: field 'hit_points': value = 2147483648: outside -1000000..1000000"), std::string::npos) << msg;
}

TEST(HostileInput, SidecarTilesOutsideTheMapAreNamed) {
  std::string m = "type octile\nheight 64\nwidth 64\nmap\n";
  for (int y = 0; y < 64; ++y) m += std::string(64, '.') + "\n";
  mapping::WalkGrid g = mapping::parse_octile_map(m, "m");
  // 1073741824 * 4 wrapped to 0 and passed the bounds check.
  EXPECT_NE(error_of<ParseError>([&] { mapping::parse_starts(g, "1073741824 1073741824\n", "s"); }).find("outside -1000000000..1000000000"),
            std::string::npos);
  EXPECT_NE(error_of<ParseError>([&] { mapping::parse_starts(g, "536870912 3\n", "s"); }).find("outside the map"), std::string::npos);
  EXPECT_NE(error_of<ParseError>([&] { mapping::parse_starts(g, "99999999999999999999 3\n", "s"); }).find("out of range"), std::string::npos);
  EXPECT_NE(error_of<ParseError>([&] { mapping::parse_neutrals(g, "176 1500 99999999 -5 2 1\n", "n"); }).find("outside the map"),
            std::string::npos);
  mapping::parse_starts(g, "2 2\n", "s");  // a good one still works
  EXPECT_EQ(g.starts.size(), 1u);
}

planner::Scenario scenario_with(const model::RegionGraph& g, const std::string& side0_squads, const std::string& extra = "") {
  return planner::parse_scenario(R"({"name": "hostile", "frame_limit": 2400, "sides": [{"squads": [)" + side0_squads + R"(]}, {"squads": [
      {"id": 1, "at": {"region": 14}, "units": [{"type": "Zerg_Zergling", "count": 4}]}])" + extra + "}]}", g);
}

TEST(HostileInput, MatchesRejectWhatPlanRejects) {
  const model::RegionGraph g = test::grid_graph();
  planner::PlannerConfig hold;
  hold.algorithm = "hold";
  planner::MatchConfig c;
  c.budget_ms = 0;
  c.iterations = 1;
  // Two squads with one id: plan() rejects it, and so must a game (it ran to a result before).
  const planner::Scenario dup = scenario_with(g, R"({"id": 3, "at": {"region": 1}, "units": [{"type": "Terran_Marine"}]},
                                                   {"id": 3, "at": {"region": 2}, "units": [{"type": "Terran_Marine"}]})");
  const std::string msg = error_of<InvalidArgument>([&] { planner::play_game(dup, g, hold, hold, 0, c); });
  EXPECT_NE(msg.find("scenario 'hostile', side 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("same id 3"), std::string::npos) << msg;
}

TEST(HostileInput, ProductionBeyondTheCapIsSkippedAndReported) {
  const model::RegionGraph g = test::grid_graph();
  const planner::Scenario flood = scenario_with(g, R"({"id": 1, "at": {"region": 1}, "units": [{"type": "Terran_Marine"}]})",
                                                R"(, "buildings": [{"type": "Zerg_Hatchery", "at": {"region": 14}}],
      "production": [{"every": 24, "at": {"region": 14}, "units": [{"type": "Zerg_Zergling", "count": 400}]}])");
  planner::PlannerConfig hold;
  hold.algorithm = "hold";
  planner::MatchConfig c;
  c.budget_ms = 0;
  c.iterations = 1;
  const planner::GameRecord r = planner::play_game(flood, g, hold, hold, 0, c);  // used to abort the match
  EXPECT_TRUE(r.production_capped);
  EXPECT_GT(r.decisions, 50);
  c.max_units_per_side = 0;
  EXPECT_THROW(planner::play_game(flood, g, hold, hold, 0, c), InvalidArgument);
}

}  // namespace
}  // namespace staralgo
