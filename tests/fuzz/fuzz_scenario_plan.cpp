// Scenario JSON on the bundled benchmark graph, and when it resolves, a plan for each side with a
// tiny iteration cap and a match game of a few decisions (the snapshot -> plan path and the
// match runner's validation).
#include "fuzz_input.h"
#include "staralgo/model/region_graph.h"
#include "staralgo/planner/match.h"
#include "staralgo/planner/planner.h"
#include "staralgo/planner/scenario.h"

namespace {
const staralgo::model::RegionGraph& graph() {
  static const staralgo::model::RegionGraph g = staralgo::model::RegionGraph::load(STARALGO_DATA_DIR "/maps/staralgo-benchmark.graph.json");
  return g;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace staralgo;
  static planner::Planner mctscd(graph());
  fuzz::expect_clean([&] {
    const planner::Scenario sc = planner::parse_scenario(fuzz::text_of(data, size), graph(), "<fuzz>", STARALGO_DATA_DIR "/scenarios");
    SearchBudget b;
    b.iterations = 3;
    for (int side = 0; side < 2; ++side) {
      const planner::Plan p = mctscd.plan(sc.snapshot(side), b);
      if (p.orders.size() != sc.sides[side].squads.size()) __builtin_trap();
    }
    planner::Scenario short_game = sc;
    short_game.frame_limit = std::min(sc.frame_limit, sc.frame + 24 * 5);
    planner::MatchConfig cfg;
    cfg.budget_ms = 0;
    cfg.iterations = 2;
    planner::PlannerConfig a, h;
    h.algorithm = "hold";
    (void)planner::play_game(short_game, graph(), a, h, 0, cfg);
  });
  return 0;
}
