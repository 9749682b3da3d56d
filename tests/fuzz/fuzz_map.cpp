// An octile .map grid, analysed into regions when it is small enough to stay fast (the analyser's
// cost grows with the cells; the size bound is the loader's).
#include "fuzz_input.h"
#include "staralgo/mapping/map_analyzer.h"
#include "staralgo/mapping/walk_grid.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace staralgo;
  fuzz::expect_clean([&] {
    mapping::WalkGrid grid = mapping::parse_octile_map(fuzz::text_of(data, size), "<fuzz>");
    grid.block_neutrals();
    if (static_cast<long long>(grid.width) * grid.height <= 256 * 256) {
      const mapping::MapAnalysis a = mapping::analyze(grid);
      (void)mapping::render_svg(grid, a);
      for (const auto& r : a.graph.regions()) (void)a.region_at(r.center);
    }
  });
  return 0;
}
