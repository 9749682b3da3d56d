#include <gtest/gtest.h>

#include "staralgo/model/damage_table.h"

namespace staralgo::model {
namespace {

const UnitCatalog& cat() { return UnitCatalog::standard(); }

TEST(Damage, PerHitFollowsBroodWarRules) {
  const UnitType& dragoon = cat().by_name("Protoss_Dragoon");
  const UnitType& zergling = cat().by_name("Zerg_Zergling");   // small, armour 0
  const UnitType& vulture = cat().by_name("Terran_Vulture");   // medium, armour 0
  const UnitType& ultra = cat().by_name("Zerg_Ultralisk");     // large, armour 1
  // Explosive: 50 % vs small, 75 % vs medium, 100 % vs large (after armour).
  EXPECT_EQ(UnitCatalog::hp_damage_per_hit_256(dragoon.ground, 0, zergling, 0), 10 * 256);
  EXPECT_EQ(UnitCatalog::hp_damage_per_hit_256(dragoon.ground, 0, vulture, 0), 15 * 256);
  EXPECT_EQ(UnitCatalog::hp_damage_per_hit_256(dragoon.ground, 0, ultra, 0), 19 * 256);
  // Armour upgrades reduce every hit; weapon upgrades add the bonus.
  EXPECT_EQ(UnitCatalog::hp_damage_per_hit_256(dragoon.ground, 0, ultra, 3), 16 * 256);
  EXPECT_EQ(UnitCatalog::hp_damage_per_hit_256(dragoon.ground, 1, ultra, 0), 21 * 256);
  // Never below half a point.
  const UnitType& bc = cat().by_name("Terran_Battlecruiser");  // armour 3
  EXPECT_EQ(UnitCatalog::hp_damage_per_hit_256(zergling.ground, 0, bc, 3), 128);
  EXPECT_EQ(UnitCatalog::hp_damage_per_hit_256(zergling.ground, 0, ultra, 3), 256);
  // Shields take full damage whatever the size, minus the shield upgrade.
  EXPECT_EQ(UnitCatalog::shield_damage_per_hit_256(dragoon.ground, 0, 0), 20 * 256);
  EXPECT_EQ(UnitCatalog::shield_damage_per_hit_256(dragoon.ground, 0, 2), 18 * 256);
}

// A table may hold statistics up to 1e6 (the CSV bound): the fixed-point arithmetic must not
// overflow on them (UBSan found it did, through the unit-table fuzzer), and keeps its order.
TEST(Damage, PerHitStaysDefinedAtTheTablesBounds) {
  Weapon huge = cat().by_name("Protoss_Dragoon").ground;
  huge.damage = 1000000;
  huge.bonus_per_upgrade = 1000000;
  huge.damage_type = DamageType::kNormal;
  const UnitType& zergling = cat().by_name("Zerg_Zergling");
  const int base = UnitCatalog::hp_damage_per_hit_256(huge, 0, zergling, 0);
  const int upgraded = UnitCatalog::hp_damage_per_hit_256(huge, 3, zergling, 0);
  EXPECT_EQ(base, 1000000 * 256);
  EXPECT_GE(upgraded, base);
  EXPECT_GT(UnitCatalog::shield_damage_per_hit_256(huge, 3, 0), 0);
  huge.bonus_per_upgrade = -1000000;
  EXPECT_EQ(UnitCatalog::hp_damage_per_hit_256(huge, 3, zergling, 0), 128);
  EXPECT_EQ(UnitCatalog::shield_damage_per_hit_256(huge, 3, 0), 128);
}

TEST(Damage, EffectiveRateCountsWholeHits) {
  const DamageTable t(cat(), {});
  // Marine vs Zergling: 6 hits of 6 to kill 35 HP, 15 frames each -> 35 / 90.
  EXPECT_NEAR(t.dpf(Player::kMax, 0, 37), 35.0 / 90.0, 1e-5);
  // Zealot vs Marine: 16 per attack, 3 attacks for 40 HP, 22 frames each.
  EXPECT_NEAR(t.dpf(Player::kMax, 65, 0), 40.0 / 66.0, 1e-5);
  // A Zealot cannot hit a Mutalisk; a Mutalisk can hit a Zealot.
  EXPECT_EQ(t.dpf(Player::kMax, 65, 43), 0.0f);
  EXPECT_GT(t.dpf(Player::kMax, 43, 65), 0.0f);
}

TEST(Damage, UpgradesApplyPerPlayer) {
  Upgrades weapons;
  weapons.set(Upgrade::kTerranInfantryWeapons, 1);
  const DamageTable t(cat(), {weapons, Upgrades{}});
  // Max's Marines do 7 a hit: a Zergling takes 5 hits; Min's Marines still need 6.
  EXPECT_NEAR(t.dpf(Player::kMax, 0, 37), 35.0 / 75.0, 1e-5);
  EXPECT_NEAR(t.dpf(Player::kMin, 0, 37), 35.0 / 90.0, 1e-5);
}

TEST(Damage, SpeedAndRangeUpgrades) {
  Upgrades up;
  up.set(Upgrade::kMetabolicBoost, 1);
  up.set(Upgrade::kSingularityCharge, 1);
  const DamageTable t(cat(), {up, Upgrades{}});
  EXPECT_GT(t.speed(Player::kMax, 37), t.speed(Player::kMin, 37) * 1.4f);
  EXPECT_EQ(t.range_px(Player::kMax, 66, 0), 192.0f);
  EXPECT_EQ(t.range_px(Player::kMin, 66, 0), 128.0f);
}

TEST(Damage, EqualUpgradesGiveBothPlayersTheSameTable) {
  // The table is computed once for both players when their upgrades are equal: the second
  // player's rows must be there, and be what its upgrades give.
  Upgrades up;
  up.set(Upgrade::kTerranInfantryWeapons, 1);
  up.set(Upgrade::kTerranInfantryArmor, 1);
  up.set(Upgrade::kMetabolicBoost, 1);
  up.set(Upgrade::kSingularityCharge, 1);
  const DamageTable t(cat(), {up, up});
  EXPECT_NEAR(t.dpf(Player::kMin, 0, 37), 35.0 / 75.0, 1e-5);  // +1 Marines: 5 hits, as in UpgradesApplyPerPlayer
  EXPECT_EQ(t.range_px(Player::kMin, 66, 0), 192.0f);
  int pairs = 0;
  for (UnitTypeId a : cat().ids())
    for (UnitTypeId b : cat().ids()) {
      ASSERT_EQ(t.dpf(Player::kMin, a, b), t.dpf(Player::kMax, a, b)) << int{a} << " on " << int{b};
      ASSERT_EQ(t.range_px(Player::kMin, a, b), t.range_px(Player::kMax, a, b)) << int{a} << " on " << int{b};
      pairs += t.dpf(Player::kMin, a, b) > 0;
    }
  EXPECT_GT(pairs, 1000);
  for (UnitTypeId a : cat().ids()) EXPECT_EQ(t.speed(Player::kMin, a), t.speed(Player::kMax, a));
  EXPECT_GT(t.speed(Player::kMin, 37), DamageTable(cat(), {}).speed(Player::kMin, 37) * 1.4f);
}

}  // namespace
}  // namespace staralgo::model
