// The map sidecars (start locations, neutral units, ground heights) applied to a fixed 64 x 64
// walkable grid; the first byte picks the sidecar.
#include "fuzz_input.h"
#include "staralgo/mapping/map_analyzer.h"
#include "staralgo/mapping/walk_grid.h"

namespace {
std::string open_grid() {
  std::string m = "type octile\nheight 64\nwidth 64\nmap\n";
  for (int y = 0; y < 64; ++y) m += std::string(64, y == 32 ? '@' : '.') + "\n";
  return m;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace staralgo;
  if (size == 0) return 0;
  static const std::string base = open_grid();
  fuzz::expect_clean([&] {
    mapping::WalkGrid grid = mapping::parse_octile_map(base, "<grid>");
    const std::string text = fuzz::text_of(data + 1, size - 1);
    switch (data[0] % 3) {
      case 0: mapping::parse_starts(grid, text, "<starts>"); break;
      case 1: mapping::parse_neutrals(grid, text, "<neutrals>"); break;
      default: mapping::parse_heights(grid, text, "<heights>"); break;
    }
    grid.block_neutrals();
    (void)mapping::analyze(grid);
  });
  return 0;
}
