#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <queue>
#include <string>

#include "staralgo/core/error.h"
#include "staralgo/mapping/map_analyzer.h"
#include "test_data.h"

namespace staralgo::mapping {
namespace {

// A synthetic octile map: '.' rooms carved from '@' with rectangles.
struct Canvas {
  int w, h;
  std::vector<std::string> rows;
  Canvas(int width, int height) : w(width), h(height), rows(height, std::string(width, '@')) {}
  Canvas& carve(int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) rows[y][x] = '.';
    return *this;
  }
  std::string text() const {
    std::string t = "type octile\nheight " + std::to_string(h) + "\nwidth " + std::to_string(w) + "\nmap\n";
    for (const auto& r : rows) t += r + "\n";
    return t;
  }
  WalkGrid grid() const { return parse_octile_map(text(), "synthetic.map"); }
};

TEST(MapAnalyzer, TwoRoomsAndACorridor) {
  Canvas c(160, 80);
  c.carve(5, 10, 65, 70).carve(95, 10, 155, 70).carve(65, 37, 95, 43);  // corridor 6 cells = 48 px wide
  const MapAnalysis a = analyze(c.grid());
  ASSERT_EQ(a.graph.size(), 2);
  ASSERT_EQ(a.graph.chokepoints().size(), 1u);
  EXPECT_NEAR(a.graph.chokepoints()[0].width_px, 48.0f, 8.0f);
  EXPECT_EQ(a.graph.components(), 1);
  EXPECT_GT(a.graph.ground_distance(0, 1), 600.0f);
}

TEST(MapAnalyzer, ThreeRoomsInARow) {
  Canvas c(250, 80);
  c.carve(5, 10, 65, 70).carve(95, 10, 155, 70).carve(185, 10, 245, 70).carve(65, 36, 95, 44).carve(155, 38, 185, 42);
  const MapAnalysis a = analyze(c.grid());
  ASSERT_EQ(a.graph.size(), 3);
  ASSERT_EQ(a.graph.chokepoints().size(), 2u);
  EXPECT_EQ(a.graph.neighbours(1).size(), 2u);
  EXPECT_NEAR(a.graph.chokepoints()[0].width_px, 64.0f, 8.0f);
  EXPECT_NEAR(a.graph.chokepoints()[1].width_px, 32.0f, 8.0f);
}

TEST(MapAnalyzer, AnIslandIsASecondLandComponent) {
  Canvas c(160, 80);
  c.carve(5, 10, 65, 70).carve(95, 10, 155, 70);
  const MapAnalysis a = analyze(c.grid());
  EXPECT_EQ(a.graph.size(), 2);
  EXPECT_EQ(a.graph.components(), 2);
  EXPECT_TRUE(a.graph.chokepoints().empty());
  EXPECT_FALSE(std::isfinite(a.graph.ground_distance(0, 1)));
  EXPECT_TRUE(std::isfinite(a.graph.air_distance(0, 1)));
}

TEST(MapAnalyzer, DegenerateInput) {
  auto parse = [](const std::string& t) { return parse_octile_map(t, "bad.map"); };
  EXPECT_THROW(parse(""), ParseError);
  EXPECT_THROW(parse("type octagon\nheight 1\nwidth 1\nmap\n.\n"), ParseError);
  EXPECT_THROW(parse("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"), ParseError);  // ragged
  EXPECT_THROW(parse("type octile\nheight 2\nwidth 2\nmap\n..\n"), ParseError);       // missing row
  EXPECT_THROW(parse("type octile\nheight 1\nwidth 2\nmap\n.x\n"), ParseError);       // unknown terrain
  EXPECT_THROW(parse("type octile\nheight 5000\nwidth 5000\nmap\n"), ParseError);     // over the limit
  EXPECT_THROW(parse("type octile\nheight 2049\nwidth 16\nmap\n"), ParseError);      // one cell over kMaxGridSide
  EXPECT_THROW(parse("type octile\nheight -1\nwidth 2\nmap\n"), ParseError);
  try {
    parse("type octile\nheight 2\nwidth 3\nmap\n...\n.q.\n");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.map:6: column 2"), std::string::npos) << e.what();
  }
  // All blocked: a clear error. A single cell: too small to be an area.
  EXPECT_THROW(analyze(parse("type octile\nheight 3\nwidth 3\nmap\n@@@\n@@@\n@@@\n")), InvalidArgument);
  EXPECT_THROW(analyze(parse("type octile\nheight 1\nwidth 1\nmap\n.\n")), InvalidArgument);
  // A one-cell-wide maze still gives a connected graph (or one region).
  Canvas maze(120, 120);
  for (int y = 2; y < 118; y += 4) maze.carve(2, y, 118, y + 1);
  for (int y = 2; y + 4 < 118; y += 8) maze.carve(117, y, 118, y + 5);
  for (int y = 6; y + 4 < 118; y += 8) maze.carve(2, y, 3, y + 5);
  const MapAnalysis m = analyze(maze.grid());
  EXPECT_EQ(m.graph.components(), 1);
  // Many islands: one component each.
  Canvas isl(200, 200);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) isl.carve(5 + x * 50, 5 + y * 50, 40 + x * 50, 40 + y * 50);
  const MapAnalysis i = analyze(isl.grid());
  EXPECT_EQ(i.graph.size(), 16);
  EXPECT_EQ(i.graph.components(), 16);
}

TEST(MapAnalyzer, SidecarErrorsNameTheLine) {
  WalkGrid g = Canvas(64, 64).carve(1, 1, 63, 63).grid();
  EXPECT_THROW(parse_starts(g, "3 x\n", "s.txt"), ParseError);
  EXPECT_THROW(parse_starts(g, "100 100\n", "s.txt"), ParseError);
  EXPECT_THROW(parse_neutrals(g, "176 1500 3 4 2\n", "n.txt"), ParseError);
  EXPECT_THROW(parse_heights(g, "0 2 2\n0 2\n", "h.txt"), ParseError);
  EXPECT_THROW(parse_heights(g, "0 9\n", "h.txt"), ParseError);
  try {
    parse_neutrals(g, "176 1500 3 4 2 1\n176 1500 3 4 2\n", "n.txt");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("n.txt:2"), std::string::npos);
  }
}

// Flood-fill components of the analysed walkable cells must equal the graph's land components.
int grid_components(const MapAnalysis& a) {
  std::vector<int> seen(a.cell_region.size(), 0);
  int comps = 0;
  for (std::size_t s = 0; s < seen.size(); ++s) {
    if (a.cell_region[s] < 0 || seen[s]) continue;
    ++comps;
    std::queue<int> q;
    q.push(static_cast<int>(s));
    seen[s] = 1;
    while (!q.empty()) {
      const int c = q.front();
      q.pop();
      const int x = c % a.width, y = c / a.width;
      const int nb[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
      for (auto& p : nb) {
        if (p[0] < 0 || p[1] < 0 || p[0] >= a.width || p[1] >= a.height) continue;
        const int nc = p[1] * a.width + p[0];
        if (a.cell_region[nc] >= 0 && !seen[nc]) {
          seen[nc] = 1;
          q.push(nc);
        }
      }
    }
  }
  return comps;
}

class RealMaps : public ::testing::TestWithParam<std::string> {};

TEST_P(RealMaps, StructureIsSound) {
  const std::string path = test::data_path(GetParam());
  const WalkGrid grid = load_map(path);
  const MapAnalysis a = analyze(grid);
  const auto& g = a.graph;
  ASSERT_GT(g.size(), 1);
  EXPECT_EQ(g.components(), grid_components(a));
  // Each start location in its own region, reachable from every other start by ground.
  std::vector<RegionId> start_regions;
  for (const auto& r : g.regions())
    for (const auto& b : r.bases)
      if (b.is_start) start_regions.push_back(r.id);
  EXPECT_EQ(start_regions.size(), grid.starts.size());
  for (std::size_t i = 0; i < start_regions.size(); ++i)
    for (std::size_t j = i + 1; j < start_regions.size(); ++j) {
      EXPECT_NE(start_regions[i], start_regions[j]);
      EXPECT_TRUE(std::isfinite(g.ground_distance(start_regions[i], start_regions[j])));
    }
  for (const auto& c : g.chokepoints()) {
    EXPECT_GT(c.width_px, 0.0f);
    EXPECT_NE(c.a, c.b);
  }
  for (int x = 0; x < g.size(); ++x)
    for (int y = 0; y < g.size(); ++y) {
      EXPECT_EQ(g.ground_distance(x, y), g.ground_distance(y, x));
      EXPECT_EQ(std::isfinite(g.ground_distance(x, y)), g.region(x).component == g.region(y).component);
    }
  // Deterministic: byte-identical JSON.
  EXPECT_EQ(analyze(grid).graph.to_json(), g.to_json());
  // And the SVG names every region.
  const std::string svg = render_svg(grid, a);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find(">" + std::to_string(g.size() - 1) + "</text>"), std::string::npos);
}

std::vector<std::string> bundled_maps() {
  std::vector<std::string> out;
  for (const char* dir : {"maps/sscait", "maps/sc1"})
    for (const auto& e : std::filesystem::directory_iterator(test::data_path(dir)))
      if (e.path().extension() == ".map") out.push_back(std::string(dir) + "/" + e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

INSTANTIATE_TEST_SUITE_P(Bundled, RealMaps, ::testing::ValuesIn(bundled_maps()), [](const auto& p) {
  std::string n = std::filesystem::path(p.param).stem().string();
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

TEST(MapAnalyzer, LoadGraphFromMapOrJson) {
  const auto g = load_graph(test::data_path("maps/sscait/FightingSpirit.map"));
  const std::string tmp = (std::filesystem::temp_directory_path() / "staralgo_fs_graph.json").string();
  g.save(tmp);
  const auto h = load_graph(tmp);
  EXPECT_EQ(h.to_json(), g.to_json());
  std::filesystem::remove(tmp);
  EXPECT_THROW(load_graph("/nonexistent.map"), ParseError);
}

// Every chokepoint of a bundled map joins two regions through a real passage: its centre is a
// walkable cell of one of its two regions with a cell of the other next to it, it is at least
// min_choke_width_px wide unless it is its pair's only passage, and one passage gives one
// chokepoint (no two of the same pair within choke_merge_cells).
TEST(MapAnalyzer, EveryChokepointIsARealPassage) {
  const AnalyzerParams params;
  for (const char* name : {"FightingSpirit", "Jade", "Python", "ElectricCircuit"}) {
    const WalkGrid grid = load_map(test::data_path(std::string("maps/sscait/") + name + ".map"));
    const MapAnalysis a = analyze(grid, params);
    const auto& chokes = a.graph.chokepoints();
    ASSERT_FALSE(chokes.empty()) << name;
    auto region_at_cell = [&](int x, int y) { return (x < 0 || y < 0 || x >= a.width || y >= a.height) ? -1 : a.cell_region[y * a.width + x]; };
    for (const auto& c : chokes) {
      EXPECT_NE(c.a, c.b) << name << " choke " << c.id;
      const int cx = static_cast<int>(c.center.x) / 8, cy = static_cast<int>(c.center.y) / 8;
      const int here = region_at_cell(cx, cy);
      EXPECT_TRUE(here == c.a || here == c.b) << name << " choke " << c.id << " centre in region " << here;
      const int other = here == c.a ? c.b : c.a;
      bool touches = false;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) touches |= region_at_cell(cx + dx, cy + dy) == other;
      EXPECT_TRUE(touches) << name << " choke " << c.id << " does not touch region " << other;
      int same_pair = 0;
      for (const auto& d : chokes) same_pair += (std::min(d.a, d.b) == std::min(c.a, c.b) && std::max(d.a, d.b) == std::max(c.a, c.b));
      if (same_pair > 1) {
        EXPECT_GE(c.width_px, params.min_choke_width_px) << name << " choke " << c.id << " is a sliver";
      }
      for (const auto& d : chokes) {
        if (d.id == c.id || std::min(d.a, d.b) != std::min(c.a, c.b) || std::max(d.a, d.b) != std::max(c.a, c.b)) continue;
        const float gap = std::hypot(d.center.x - c.center.x, d.center.y - c.center.y);
        EXPECT_GT(gap, params.choke_merge_cells * 8.0f) << name << " chokes " << c.id << " and " << d.id << " are one passage";
      }
    }
  }
}

// Thin slivers beside a passage do not make extra chokepoints: two rooms joined by a corridor,
// with a one-cell crack through the wall beside it (too narrow for any unit), have exactly one.
TEST(MapAnalyzer, OnePassageOneChokepoint) {
  Canvas c(120, 60);
  c.carve(2, 2, 50, 58).carve(70, 2, 118, 58).carve(50, 26, 70, 34);  // two rooms, one corridor
  c.carve(50, 18, 70, 19);                                             // a one-cell crack beside it
  const MapAnalysis a = analyze(c.grid(), AnalyzerParams{});
  int between = 0;
  for (const auto& ch : a.graph.chokepoints()) between += ch.a != ch.b;
  EXPECT_EQ(a.graph.size(), 2);
  EXPECT_EQ(between, 1);
  // The nick is a sliver: counted as its own run it would be a second chokepoint.
  AnalyzerParams raw;
  raw.choke_merge_cells = 0;
  raw.min_choke_width_px = 0;
  EXPECT_GT(analyze(c.grid(), raw).graph.chokepoints().size(), 1u);
}

}  // namespace
}  // namespace staralgo::mapping
