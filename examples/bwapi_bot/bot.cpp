// A minimal BWAPI AI module: every 24 frames its army is one squad, and staralgo says where it
// goes. Shows the adapter (staralgo/bwapi/bwem_adapter.h) and the Planner together; a real bot
// keeps its own squads, remembers enemies out of sight, and issues orders along o.via.
#include <BWAPI.h>
#include <bwem.h>

#include <memory>
#include <vector>

#include "staralgo/bwapi/bwem_adapter.h"
#include "staralgo/planner/planner.h"

namespace sa = staralgo;  // not `using namespace`: BWAPI and staralgo both have a Position

class StaralgoBot final : public BWAPI::AIModule {
 public:
  void onStart() override {
    BWEM::Map& map = BWEM::Map::Instance();
    map.Initialize(BWAPI::BroodwarPtr);
    map.EnableAutomaticPathAnalysis();
    map.FindBasesForStartingLocations();
    sa::planner::PlannerConfig config;
    config.algorithm = "mctscd";
    planner_ = std::make_unique<sa::planner::Planner>(
        sa::bwapi::region_graph(map, BWAPI::Broodwar->mapFileName(), 32 * BWAPI::Broodwar->mapWidth(), 32 * BWAPI::Broodwar->mapHeight()),
        config);
    planner_->set_region_locator(sa::bwapi::region_locator(map));
  }

  void onFrame() override {
    if (!planner_ || BWAPI::Broodwar->getFrameCount() % 24 != 0) return;
    std::vector<BWAPI::Unit> army, buildings, enemies;
    for (BWAPI::Unit u : BWAPI::Broodwar->self()->getUnits()) {
      if (!u->isCompleted()) continue;
      if (u->getType().isBuilding()) buildings.push_back(u);
      else if (!u->getType().isWorker()) army.push_back(u);
    }
    for (BWAPI::Unit u : BWAPI::Broodwar->enemy()->getUnits()) enemies.push_back(u);
    if (army.empty()) return;
    const sa::planner::Snapshot s = sa::bwapi::snapshot(BWAPI::Broodwar->getFrameCount(), {sa::bwapi::squad(1, army)}, buildings, enemies, {},
                                                        BWAPI::Broodwar->self(), BWAPI::Broodwar->enemy());
    try {
      // Once, on the first frame with an army: build the model for these upgrades and warm the
      // search (a few ms, untimed), so this and every later call search their whole budget.
      if (!prepared_) {
        planner_->prepare(s);
        prepared_ = true;
      }
      const sa::planner::Plan plan = planner_->plan(s, sa::SearchBudget::millis(5));
      for (const auto& o : plan.orders) {
        const BWAPI::Position to(static_cast<int>(o.target_position.x), static_cast<int>(o.target_position.y));
        for (BWAPI::Unit u : army) u->attack(to);  // attack-move: fights on the way
      }
    } catch (const sa::Error& e) {
      BWAPI::Broodwar->printf("staralgo: %s", e.what());  // a bad snapshot: skip this frame, never crash the game
    }
  }

 private:
  std::unique_ptr<sa::planner::Planner> planner_;
  bool prepared_ = false;
};

extern "C" __declspec(dllexport) void gameInit(BWAPI::Game* game) { BWAPI::BroodwarPtr = game; }
extern "C" __declspec(dllexport) BWAPI::AIModule* newAIModule() { return new StaralgoBot(); }
