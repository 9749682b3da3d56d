// Region-graph JSON (docs/formats.md): parsed, and when accepted written back and re-read to the
// same graph.
#include "fuzz_input.h"
#include "staralgo/model/region_graph.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace staralgo;
  fuzz::expect_clean([&] {
    const model::RegionGraph g = model::RegionGraph::from_json(fuzz::text_of(data, size), "<fuzz>");
    const model::RegionGraph again = model::RegionGraph::from_json(g.to_json(), "<round trip>");
    if (again.size() != g.size() || again.chokepoints().size() != g.chokepoints().size()) __builtin_trap();
    for (int a = 0; a < g.size(); ++a) (void)g.nearest_region(g.region(static_cast<RegionId>(a)).center);
  });
  return 0;
}
