#include <gtest/gtest.h>

#include <cmath>

#include "staralgo/core/error.h"
#include "staralgo/model/region_graph.h"
#include "test_graphs.h"

namespace staralgo::model {
namespace {

TEST(RegionGraph, DistancesAdjacencyComponents) {
  const RegionGraph g = test::grid_graph();
  EXPECT_EQ(g.size(), 17);
  EXPECT_EQ(g.components(), 2);
  EXPECT_EQ(g.region(16).component, 1);
  EXPECT_EQ(g.neighbours(0).size(), 2u);
  EXPECT_EQ(g.neighbours(5).size(), 4u);
  EXPECT_FLOAT_EQ(g.ground_distance(0, 1), 1000.0f);
  EXPECT_FLOAT_EQ(g.ground_distance(0, 15), 6000.0f);
  EXPECT_FALSE(std::isfinite(g.ground_distance(0, 16)));
  EXPECT_NEAR(g.air_distance(0, 15), std::hypot(3000.0f, 3000.0f), 1e-2);
  // The island is reachable by air from its nearest regions.
  bool island_by_air = false;
  for (RegionId r : g.air_neighbours(3)) island_by_air |= r == 16;
  EXPECT_TRUE(island_by_air);
  for (int a = 0; a < g.size(); ++a)
    for (int b = 0; b < g.size(); ++b) {
      EXPECT_EQ(g.ground_distance(a, b), g.ground_distance(b, a));
      for (int c = 0; c < g.size(); ++c) {
        if (std::isfinite(g.ground_distance(a, c)) && std::isfinite(g.ground_distance(c, b))) {
          EXPECT_LE(g.ground_distance(a, b), g.ground_distance(a, c) + g.ground_distance(c, b) + 1e-2f);
        }
      }
    }
}

TEST(RegionGraph, JsonRoundTrip) {
  const RegionGraph g = test::grid_graph();
  const RegionGraph h = RegionGraph::from_json(g.to_json());
  ASSERT_EQ(h.size(), g.size());
  ASSERT_EQ(h.chokepoints().size(), g.chokepoints().size());
  for (int r = 0; r < g.size(); ++r) {
    EXPECT_EQ(h.region(r).center, g.region(r).center);
    EXPECT_EQ(h.region(r).bases, g.region(r).bases);
    for (int t = 0; t < g.size(); ++t) EXPECT_EQ(h.ground_distance(r, t), g.ground_distance(r, t));
  }
  EXPECT_EQ(h.to_json(), g.to_json());
}

TEST(RegionGraph, RejectsInconsistentInput) {
  RegionGraph::Builder b;
  b.add_region({0, 0});
  b.add_region({100, 0});
  EXPECT_THROW(b.add_chokepoint(0, 0, {0, 0}, 10), InvalidArgument);          // self-loop
  EXPECT_THROW(b.add_chokepoint(0, 5, {0, 0}, 10), InvalidArgument);          // dangling
  EXPECT_THROW(b.add_chokepoint(0, 1, {0, 0}, -1), InvalidArgument);          // negative width
  EXPECT_THROW(b.add_chokepoint(0, 1, {NAN, 0}, 10), InvalidArgument);        // NaN position
  EXPECT_THROW(b.add_region({INFINITY, 0}), InvalidArgument);
  auto expect_msg = [](const std::string& json, const std::string& needle) {
    try {
      RegionGraph::from_json(json, "g.json");
      ADD_FAILURE() << "accepted: " << json;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_msg("{", "invalid JSON");
  expect_msg(R"({"regions":[{"id":0,"center":[1e999,0]}],"chokepoints":[]})", "g.json: invalid JSON");  // out of double range
  expect_msg(R"({"regions":[{"id":0,"center":[0,0]},{"id":0,"center":[1,1]}],"chokepoints":[]})", "duplicate region id 0");
  expect_msg(R"({"regions":[{"id":0,"center":[0,0]}],"chokepoints":[{"regions":[0,3],"center":[0,0],"width":5}]})", "region 3 does not exist");
  expect_msg(R"({"regions":[{"id":0,"center":[0,0]},{"id":1,"center":[9,0]}],"chokepoints":[{"regions":[0,1],"center":[0,0],"width":-5}]})", "chokepoints[0]");
  expect_msg(R"({"regions":[{"id":0,"center":"x"}],"chokepoints":[]})", "center");
  expect_msg(R"({"chokepoints":[]})", "regions");
  // Unknown fields are errors (a typo must not be ignored), naming the field and the known ones.
  expect_msg(R"({"regions":[{"id":0,"center":[0,0]}],"chokepionts":[]})", "unknown field 'chokepionts'");
  expect_msg(R"({"regions":[{"id":0,"center":[0,0],"centre":[1,1]}],"chokepoints":[]})", "regions[0]: unknown field 'centre'");
}

TEST(RegionGraph, AtLeast255Regions) {
  RegionGraph::Builder b;
  for (int i = 0; i < 600; ++i) b.add_region({static_cast<float>(i * 50), 0});
  for (int i = 0; i + 1 < 600; ++i) b.add_chokepoint(i, i + 1, {i * 50 + 25.0f, 0}, 40);
  const RegionGraph g = std::move(b).build();
  EXPECT_EQ(g.size(), 600);
  EXPECT_FLOAT_EQ(g.ground_distance(0, 599), 599 * 50.0f);
  RegionGraph::Builder big;
  for (int i = 0; i < kMaxRegions; ++i) big.add_region({0, 0});
  EXPECT_THROW(big.add_region({0, 0}), CapacityError);
}

}  // namespace
}  // namespace staralgo::model
