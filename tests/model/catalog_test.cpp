#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "staralgo/core/error.h"
#include "staralgo/model/unit_catalog.h"
#include "test_data.h"

namespace staralgo::model {
namespace {

const UnitCatalog& cat() { return UnitCatalog::standard(); }

TEST(UnitCatalog, KnownTypesMatchBwapi) {
  const UnitType& marine = cat().by_name("Terran_Marine");
  EXPECT_EQ(marine.id, 0);
  EXPECT_EQ(marine.hit_points, 40);
  EXPECT_EQ(marine.ground.damage, 6);
  EXPECT_EQ(marine.ground.cooldown_frames, 15);
  EXPECT_EQ(marine.destroy_score, 100);
  const UnitType& zealot = cat().by_name("Protoss_Zealot");
  EXPECT_EQ(zealot.id, 65);
  EXPECT_EQ(zealot.shields, 60);
  EXPECT_EQ(zealot.ground.hits, 2);
  EXPECT_FALSE(zealot.air.present());
  const UnitType& goliath = cat().by_name("Terran_Goliath");
  EXPECT_EQ(goliath.air.hits, 2);
  EXPECT_EQ(goliath.air.damage_type, DamageType::kExplosive);
  EXPECT_TRUE(cat().by_name("Zerg_Mutalisk").is_flyer);
  EXPECT_TRUE(cat().by_name("Protoss_Nexus").is_resource_depot);
}

TEST(UnitCatalog, SpecialAttackers) {
  const UnitType& bunker = cat().by_name("Terran_Bunker");
  EXPECT_TRUE(bunker.can_attack);
  EXPECT_EQ(bunker.ground.hits, 4);
  EXPECT_EQ(bunker.ground.max_range_px, 160);
  const UnitType& reaver = cat().by_name("Protoss_Reaver");
  EXPECT_EQ(reaver.ground.damage, 100);
  EXPECT_EQ(reaver.ground.cooldown_frames, 60);
  const UnitType& carrier = cat().by_name("Protoss_Carrier");
  EXPECT_EQ(carrier.air.hits, 8);
  EXPECT_EQ(cat().by_name("Terran_Firebat").ground.hits, 2);
  EXPECT_TRUE(cat().by_name("Zerg_Scourge").is_suicide);
  EXPECT_FALSE(cat().by_name("Protoss_Interceptor").is_plannable);
  EXPECT_FALSE(cat().by_name("Protoss_Scarab").is_plannable);
}

TEST(UnitCatalog, NameLookupIsForgiving) {
  EXPECT_EQ(cat().by_name("marine").id, 0);
  EXPECT_EQ(cat().by_name("  terran marine ").id, 0);
  EXPECT_EQ(cat().by_name("Siege_Tank_Tank_Mode").id, 5);
  EXPECT_EQ(cat().find("Terran_Marinee"), nullptr);
}

TEST(UnitCatalog, UnknownNameNamesTokenAndSuggestion) {
  try {
    cat().by_name("Terran_Marinee");
    FAIL() << "expected an error";
  } catch (const InvalidArgument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("Terran_Marinee"), std::string::npos);
    EXPECT_NE(msg.find("Terran_Marine"), std::string::npos);
  }
}

TEST(UnitCatalog, LoadFromFolderEqualsEmbedded) {
  const UnitCatalog loaded = UnitCatalog::load(test::data_path("units"));
  for (UnitTypeId id : cat().ids()) {
    ASSERT_TRUE(loaded.contains(id));
    EXPECT_EQ(loaded.type(id).name, cat().type(id).name);
    EXPECT_EQ(loaded.type(id).hit_points, cat().type(id).hit_points);
    EXPECT_EQ(loaded.type(id).ground.damage, cat().type(id).ground.damage);
  }
}

std::string read(const std::string& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(UnitCatalog, MalformedCsvNamesFileLineAndField) {
  const std::string weapons = read(test::data_path("units/bw_weapons.csv"));
  std::string units = read(test::data_path("units/bw_units.csv"));
  // Corrupt the hit points of the third data row (line 4 of the file).
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) pos = units.find('\n', pos) + 1;
  const std::size_t field = units.find(',', units.find(',', units.find(',', units.find(',', pos) + 1) + 1) + 1) + 1;
  units.replace(field, units.find(',', field) - field, "many");
  try {
    UnitCatalog::from_csv(units, weapons, "mods");
    FAIL() << "expected a parse error";
  } catch (const ParseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("mods/bw_units.csv:4"), std::string::npos) << msg;
    EXPECT_NE(msg.find("hit_points"), std::string::npos) << msg;
  }
  EXPECT_THROW(UnitCatalog::from_csv("id,name\n1\n", weapons, "x"), ParseError);   // ragged row
  EXPECT_THROW(UnitCatalog::from_csv("", weapons, "x"), ParseError);               // no header
  EXPECT_THROW(UnitCatalog::load("/nonexistent/folder"), ParseError);
}

TEST(Upgrades, ParseAndValidate) {
  const Upgrades u = parse_upgrades("Terran_Infantry_Weapons=2, U_238_Shells");
  EXPECT_EQ(u[Upgrade::kTerranInfantryWeapons], 2);
  EXPECT_EQ(u[Upgrade::kU238Shells], 1);
  EXPECT_THROW(parse_upgrades("Terran_Infantry_Weapons=4"), InvalidArgument);
  EXPECT_THROW(parse_upgrades("Terran_Infantry_Weapon=1"), InvalidArgument);
  EXPECT_THROW(parse_upgrades("Terran_Infantry_Weapons=x"), InvalidArgument);
}

}  // namespace
}  // namespace staralgo::model
