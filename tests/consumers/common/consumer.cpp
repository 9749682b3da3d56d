// A bot's first contact with staralgo, as built by the three consumer projects (add_subdirectory,
// find_package, pkg-config): analyse a bundled map, plan one frame, print the orders.
// Usage: consumer MAP   (a .map grid or a region-graph .json)
#include <cstdio>
#include <exception>

#include "staralgo/mapping/map_analyzer.h"
#include "staralgo/planner/planner.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MAP\n");
    return 2;
  }
  try {
    namespace sp = staralgo::planner;
    staralgo::model::RegionGraph graph = staralgo::mapping::load_graph(argv[1]);
    const staralgo::RegionId home = 0, away = static_cast<staralgo::RegionId>(graph.size() - 1);
    sp::Snapshot snap;
    snap.frame = 2000;
    sp::SquadObservation squad;
    squad.id = 1;
    sp::UnitObservation marines;
    marines.type = "Terran_Marine";
    marines.count = 12;
    marines.region = home;
    squad.units.push_back(marines);
    snap.squads.push_back(squad);
    sp::UnitObservation depot;
    depot.type = "Terran_Supply_Depot";
    depot.region = home;
    snap.own_buildings.push_back(depot);
    sp::UnitObservation lings;
    lings.type = "Zerg_Zergling";
    lings.count = 8;
    lings.region = away;
    snap.enemies.push_back(lings);
    sp::PlannerConfig config;
    config.algorithm = "mctscd:c=0.5";
    sp::Planner planner(std::move(graph), config);
    const sp::Plan plan = planner.plan(snap, staralgo::SearchBudget::capped(50));
    for (const auto& o : plan.orders)
      std::printf("squad %d: %s to region %d (%llu iterations)\n", o.squad, staralgo::model::to_string(o.order),
                  static_cast<int>(o.target_region), static_cast<unsigned long long>(plan.stats.iterations));
    return plan.orders.size() == 1 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
