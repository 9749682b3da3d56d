// Small region graphs for model tests.
#pragma once

#include "staralgo/model/region_graph.h"

namespace staralgo::test {

/// A line of n regions 1000 px apart, joined by 100-px chokepoints.
inline model::RegionGraph line_graph(int n) {
  model::RegionGraph::Builder b;
  b.set_map("line", n * 1000, 1000);
  for (int i = 0; i < n; ++i) b.add_region({500.0f + 1000.0f * i, 500.0f}, 1e6f);
  for (int i = 0; i + 1 < n; ++i) b.add_chokepoint(i, i + 1, {1000.0f * (i + 1), 500.0f}, 100.0f);
  return std::move(b).build();
}

/// A 4x4 grid of regions (a small "map") with an island region 16 reachable only by air.
inline model::RegionGraph grid_graph() {
  model::RegionGraph::Builder b;
  b.set_map("grid", 4096, 4096);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      std::vector<model::Base> bases;
      if ((x == 0 && y == 0) || (x == 3 && y == 3)) bases.push_back({{512.0f + 1000 * x, 512.0f + 1000 * y}, true});
      b.add_region({512.0f + 1000 * x, 512.0f + 1000 * y}, 9e5f, bases);
    }
  b.add_region({3900.0f, 200.0f}, 1e5f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const int r = y * 4 + x;
      if (x + 1 < 4) b.add_chokepoint(r, r + 1, {1012.0f + 1000 * x, 512.0f + 1000 * y}, 96.0f + 16 * x);
      if (y + 1 < 4) b.add_chokepoint(r, r + 4, {512.0f + 1000 * x, 1012.0f + 1000 * y}, 128.0f);
    }
  return std::move(b).build();
}

}  // namespace staralgo::test
