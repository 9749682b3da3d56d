// The BWEM/BWAPI adapter against stand-in types (tests/bwapi/standins): the graph, the locator,
// observations, upgrades and a plan on the result.
#include <gtest/gtest.h>

#include "staralgo/bwapi/bwem_adapter.h"
#include "staralgo/planner/planner.h"

namespace BWAPI::UpgradeTypes {
const std::vector<UpgradeType>& allUpgradeTypes() {
  static const std::vector<UpgradeType> all = {UpgradeType("Terran_Infantry_Weapons"), UpgradeType("U_238_Shells"),
                                               UpgradeType("Protoss_Ground_Weapons"), UpgradeType("Not_In_The_Model")};
  return all;
}
}  // namespace BWAPI::UpgradeTypes

namespace staralgo::bwapi {
namespace {

// Three areas in a row (BWEM ids 1..3): 1-2 joined by one chokepoint, 2-3 by an open one and a
// blocked one (a mineral wall).
class FakeMap final : public BWEM::Map {
 public:
  FakeMap() {
    areas_.emplace_back(1, BWAPI::WalkPosition(50, 50), 4000);
    areas_.emplace_back(2, BWAPI::WalkPosition(150, 50), 3000);
    areas_.emplace_back(3, BWAPI::WalkPosition(250, 50), 2000);
    areas_[0].bases_.emplace_back(BWAPI::Position(400, 400), true);
    areas_[2].bases_.emplace_back(BWAPI::Position(2000, 400), false);
    c12_.emplace_back(BWAPI::WalkPosition(100, 40), BWAPI::WalkPosition(100, 50), BWAPI::WalkPosition(100, 60), false);
    c23_.emplace_back(BWAPI::WalkPosition(200, 45), BWAPI::WalkPosition(200, 50), BWAPI::WalkPosition(200, 55), false);
    c23_.emplace_back(BWAPI::WalkPosition(200, 80), BWAPI::WalkPosition(200, 82), BWAPI::WalkPosition(200, 84), true);
    areas_[0].by_area_[&areas_[1]] = &c12_;
    areas_[1].by_area_[&areas_[0]] = &c12_;
    areas_[1].by_area_[&areas_[2]] = &c23_;
    areas_[2].by_area_[&areas_[1]] = &c23_;
  }
  const std::vector<BWEM::Area>& Areas() const override { return areas_; }
  const BWEM::Area* GetNearestArea(BWAPI::WalkPosition w) const override { return &areas_[std::min(2, std::max(0, w.x / 100))]; }

 private:
  std::vector<BWEM::Area> areas_;
  std::vector<BWEM::ChokePoint> c12_, c23_;
};

struct FakeUnit final : BWAPI::UnitInterface {
  FakeUnit(int type, int hp, int shields, BWAPI::Position p, bool worker = false) : type_(type, worker), hp_(hp), sh_(shields), pos_(p) {}
  BWAPI::UnitType getType() const override { return type_; }
  int getHitPoints() const override { return hp_; }
  int getShields() const override { return sh_; }
  BWAPI::Position getPosition() const override { return pos_; }
  BWAPI::UnitType type_;
  int hp_, sh_;
  BWAPI::Position pos_;
};

struct FakePlayer final : BWAPI::PlayerInterface {
  int getUpgradeLevel(BWAPI::UpgradeType t) const override {
    if (t.getName() == "Terran_Infantry_Weapons") return 2;
    if (t.getName() == "U_238_Shells") return 1;
    if (t.getName() == "Not_In_The_Model") return 1;
    return 0;
  }
};

TEST(BwemAdapter, RegionGraphFromAreasAndChokepoints) {
  const FakeMap map;
  const model::RegionGraph g = region_graph(map, "Fake", 3200, 1600);
  ASSERT_EQ(g.size(), 3);
  EXPECT_EQ(g.map_name(), "Fake");
  EXPECT_FLOAT_EQ(g.region(0).center.x, 400.0f);  // Top() in walk cells x 8 px
  EXPECT_FLOAT_EQ(g.region(1).center.x, 1200.0f);
  EXPECT_FLOAT_EQ(g.region(0).size_px2, 4000.0f * 64.0f);
  ASSERT_EQ(g.region(0).bases.size(), 1u);
  EXPECT_TRUE(g.region(0).bases[0].is_start);
  EXPECT_FALSE(g.region(2).bases[0].is_start);
  // Each pair once, the blocked chokepoint left out: 1-2 and 2-3.
  ASSERT_EQ(g.chokepoints().size(), 2u);
  for (const auto& c : g.chokepoints()) {
    EXPECT_EQ(std::abs(static_cast<int>(c.a) - static_cast<int>(c.b)), 1);
    EXPECT_NEAR(c.width_px, c.a + c.b == 1 ? 160.0f : 80.0f, 0.01f);  // end1 to end2
  }
  EXPECT_LT(g.ground_distance(0, 2), model::kUnreachable);
}

TEST(BwemAdapter, LocatorLooksUpBwemsNearestArea) {
  const FakeMap map;
  const auto locate = region_locator(map);
  EXPECT_EQ(locate(Position{100, 300}), 0);
  EXPECT_EQ(locate(Position{1300, 300}), 1);
  EXPECT_EQ(locate(Position{9000, 300}), 2);
}

TEST(BwemAdapter, ObservationsUpgradesAndASnapshotThePlannerAccepts) {
  const FakeMap map;
  FakeUnit m1(0, 40, 0, BWAPI::Position(420, 380)), m2(0, 12, 0, BWAPI::Position(430, 390));
  FakeUnit depot(109, 500, 0, BWAPI::Position(300, 300));
  FakeUnit zealot(65, 100, 30, BWAPI::Position(2000, 420)), probe(64, 20, 20, BWAPI::Position(2010, 420), true);
  const planner::UnitObservation o = observe(&m2);
  EXPECT_EQ(o.type_id, 0);
  EXPECT_EQ(*o.hit_points, 12.0f);
  EXPECT_FLOAT_EQ(o.position->x, 430.0f);
  FakePlayer self, enemy;
  const model::Upgrades up = upgrades_of(&self);
  EXPECT_EQ(up[model::Upgrade::kTerranInfantryWeapons], 2);
  EXPECT_EQ(up[model::Upgrade::kU238Shells], 1);
  EXPECT_EQ(up[model::Upgrade::kProtossGroundWeapons], 0);
  planner::UnitObservation remembered;
  remembered.type = "Protoss_Dragoon";
  remembered.region = 2;
  remembered.last_seen = 900;
  const planner::Snapshot s = snapshot(1000, {squad(7, {&m1, &m2})}, {&depot}, {&zealot, &probe}, {remembered}, &self, &enemy);
  ASSERT_EQ(s.squads.size(), 1u);
  EXPECT_EQ(s.squads[0].units.size(), 2u);
  EXPECT_EQ(s.enemies.size(), 2u);  // the zealot and the remembered dragoon; the probe is a worker
  planner::Planner p(region_graph(map, "Fake", 3200, 1600));
  p.set_region_locator(region_locator(map));
  const planner::Plan plan = p.plan(s, SearchBudget::capped(30));
  ASSERT_EQ(plan.orders.size(), 1u);
  EXPECT_EQ(plan.orders[0].squad, 7);
  EXPECT_EQ(plan.orders[0].region, 0);
}

}  // namespace
}  // namespace staralgo::bwapi
