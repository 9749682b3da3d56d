// Readable fights from the real tables that every combat model must agree with.
#include <gtest/gtest.h>

#include <limits>

#include "staralgo/core/error.h"
#include "staralgo/model/fight.h"
#include "staralgo/model/forward_model.h"

namespace staralgo::model {
namespace {

const UnitCatalog& cat() { return UnitCatalog::standard(); }

class EveryModel : public ::testing::TestWithParam<CombatModelKind> {
 protected:
  FightOutcome fight(const char* a, const char* b) {
    FightOptions o;
    o.model = GetParam();
    return simulate_fight(cat(), parse_army(cat(), a), parse_army(cat(), b), o);
  }
};

TEST_P(EveryModel, TwoMarinesBeatOne) {
  const auto r = fight("2 Terran_Marine", "1 Terran_Marine");
  EXPECT_EQ(r.winner, Player::kMax);
  ASSERT_EQ(r.survivors[0].size(), 1u);
  EXPECT_GE(r.survivors[0][0].count, 1);
  EXPECT_TRUE(r.survivors[1].empty());
}

TEST_P(EveryModel, ZealotBeatsMarine) { EXPECT_EQ(fight("1 Protoss_Zealot", "1 Terran_Marine").winner, Player::kMax); }

TEST_P(EveryModel, ZealotCannotDamageMutalisk) {
  const auto r = fight("1 Protoss_Zealot", "1 Zerg_Mutalisk");
  EXPECT_EQ(r.winner, Player::kMin);
  ASSERT_EQ(r.survivors[1].size(), 1u);
  EXPECT_FLOAT_EQ(r.survivors[1][0].hp, 120.0f);  // untouched
}

TEST_P(EveryModel, TwelveZerglingsBeatOneZealot) {
  EXPECT_EQ(fight("12 Zerg_Zergling", "1 Protoss_Zealot").winner, Player::kMax);
}

TEST_P(EveryModel, EqualArmiesDrawOrNearlySo) {
  const auto r = fight("10 Terran_Marine", "10 Terran_Marine");
  // Symmetric: neither side may keep more than one unit.
  int left = 0;
  for (const auto& s : r.survivors)
    for (const auto& e : s) left += e.count;
  EXPECT_LE(left, 1);
}

TEST_P(EveryModel, MoreIsBetter) {
  EXPECT_EQ(fight("12 Zerg_Hydralisk", "6 Zerg_Hydralisk").winner, Player::kMax);
  EXPECT_EQ(fight("6 Protoss_Dragoon", "12 Protoss_Dragoon").winner, Player::kMin);
}

TEST_P(EveryModel, ArmourUpgradesHelpTheArmouredSide) {
  // Zerglings do 5 a hit; +3 infantry armour on the Marines takes 3 of it away.
  FightOptions up, plain;
  up.model = plain.model = GetParam();
  up.upgrades[1].set(Upgrade::kTerranInfantryArmor, 3);
  const Army lings = parse_army(cat(), "14 Zerg_Zergling"), marines = parse_army(cat(), "9 Terran_Marine");
  auto pool = [](const Army& a) {
    float p = 0;
    for (const auto& e : a) p += e.count * e.hp;
    return p;
  };
  const auto with = simulate_fight(cat(), lings, marines, up), without = simulate_fight(cat(), lings, marines, plain);
  EXPECT_LT(pool(with.survivors[0]), pool(without.survivors[0]));
  EXPECT_GE(pool(with.survivors[1]), pool(without.survivors[1]));
}

TEST_P(EveryModel, LengthIsPositiveAndFinite) {
  const auto r = fight("8 Zerg_Hydralisk", "4 Protoss_Dragoon");
  EXPECT_GT(r.frames, 0.0f);
  EXPECT_LT(r.frames, 24.0f * 60);
}

// A suicide unit strikes once and is gone. An Overlord (200 points, no armour, no weapon) takes
// a Scourge's 110 twice, so two of five dive and three are left; before, the Scourges fired
// every second and all five survived.
TEST_P(EveryModel, SuicideUnitsStrikeOnceAndAreConsumed) {
  const auto r = fight("5 Zerg_Scourge", "1 Zerg_Overlord");
  EXPECT_EQ(r.winner, Player::kMax);
  ASSERT_EQ(r.survivors[0].size(), 1u);
  EXPECT_EQ(r.survivors[0][0].count, 3);
  EXPECT_TRUE(r.survivors[1].empty());
  // Two Battlecruisers (500 points, armour 3) need ten; four Scourges only wound one.
  const auto few = fight("4 Zerg_Scourge", "2 Terran_Battlecruiser");
  EXPECT_EQ(few.winner, Player::kMin);
  EXPECT_TRUE(few.survivors[0].empty());
  int bcs = 0;
  for (const auto& e : few.survivors[1]) bcs += e.count;
  EXPECT_EQ(bcs, 2);
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel,
                         ::testing::Values(CombatModelKind::kSustained, CombatModelKind::kDecreased, CombatModelKind::kLanchester),
                         [](const auto& p) { return std::string(to_string(p.param)); });

TEST(CombatModels, ParseArmyErrors) {
  EXPECT_THROW(parse_army(cat(), "3 Terran_Marin"), InvalidArgument);
  EXPECT_THROW(parse_army(cat(), "0 Terran_Marine"), InvalidArgument);
  EXPECT_THROW(parse_army(cat(), "99999 Terran_Marine"), InvalidArgument);
  EXPECT_THROW(parse_army(cat(), "3x"), InvalidArgument);
  EXPECT_THROW(parse_army(cat(), "2 Protoss_Scarab"), InvalidArgument);
  EXPECT_THROW(simulate_fight(cat(), {}, parse_army(cat(), "1 Marine")), InvalidArgument);
  const Army a = parse_army(cat(), "12 Terran_Marine, 4 Terran_Medic, 2 marine");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].count, 14);
}

TEST(CombatModels, DecreasedKeepsPartialDamage) {
  // Repeated short fights must add up: 12 short rounds kill like one long one (the original
  // threw the front unit's damage away and never killed high-HP units this way).
  const DamageTable t(cat(), {});
  const auto model = CombatModel::create(CombatModelKind::kDecreased);
  CombatInput in;
  in.table = &t;
  in.side[0][0] = Combatant{0, 0, true, false, 4, 40};          // 4 Marines
  in.side[1][0] = Combatant{0, 39, true, false, 1, 400};        // 1 Ultralisk
  in.n = {1, 1};
  // The Ultralisk cannot reach in time if it is far: strip its damage by making it leave.
  in.side[1][0].shoots = false;
  model->prepare(in);
  for (int i = 0; i < 40; ++i) model->simulate(in, 5);
  EXPECT_LT(in.side[1][0].count * in.side[1][0].hp, 400.0f - 4 * 0.35f * 200 * 0.5f);
}

// The first volley: a unit in range fires at once, so a one-shot kill happens at frame 0, not one
// cooldown later (a Siege Mode shell, 70 explosive, takes a 35-hp Zergling at 50 %).
TEST(FirstVolley, AOneShotKillHappensAtFrameZero) {
  FightOptions o;
  const Army tank = parse_army(cat(), "1 Terran_Siege_Tank_Siege_Mode"), ling = parse_army(cat(), "1 Zerg_Zergling");
  const FightOutcome with = simulate_fight(cat(), tank, ling, o);
  EXPECT_EQ(with.winner, Player::kMax);
  EXPECT_EQ(with.frames, 0.0f);
  o.combat.first_volley = false;  // the original's smooth rate: the kill lands one cooldown (75 f) late
  const FightOutcome without = simulate_fight(cat(), tank, ling, o);
  EXPECT_EQ(without.winner, Player::kMax);
  EXPECT_NEAR(without.frames, 75.0f, 1.0f);
}

// Decreased DPF strikes with suicide units when their approach is served: six Mutalisks (range
// 96) shoot at Scourges (range 3) closing in, so fewer than all six Scourges strike, each pair
// that does kills one Mutalisk (110 + 110 of 120), and no Scourge is left.
TEST(SuicideUnits, ScourgesClosingInOnMutalisksAreShotOnTheWay) {
  const FightOutcome r = simulate_fight(cat(), parse_army(cat(), "6 Zerg_Scourge"), parse_army(cat(), "6 Zerg_Mutalisk"), {});
  EXPECT_EQ(r.winner, Player::kMin);
  EXPECT_TRUE(r.survivors[0].empty());
  int mutas = 0;
  for (const auto& e : r.survivors[1]) mutas += e.count;
  EXPECT_GE(mutas, 4);  // at most two pairs struck
  EXPECT_LT(mutas, 6);  // and at least one did
  EXPECT_GT(r.frames, 0.0f);
  EXPECT_LT(r.frames, 30.0f);  // the approach, (96 - 3) / 6.67 frames, then the strike
}

// A unit fights as the type it is named: a Siege Tank in Tank Mode fires its tank cannon in a
// free-standing fight; the planner's model assumes tanks siege (ModelParams::damage).
TEST(UnitsFightAsNamed, TankModeFiresTheTankCannonUnlessThePlannerAssumesSiege) {
  const UnitTypeId tank = cat().by_name("Terran_Siege_Tank_Tank_Mode").id, siege = cat().by_name("Terran_Siege_Tank_Siege_Mode").id;
  const UnitTypeId marine = cat().by_name("Terran_Marine").id;
  const DamageTable named(cat(), {});
  EXPECT_FALSE(DamageOptions{}.tanks_fight_sieged);
  EXPECT_NE(named.dpf(Player::kMax, tank, marine), named.dpf(Player::kMax, siege, marine));
  EXPECT_EQ(named.weapon(tank, marine)->max_range_px, cat().type(tank).ground.max_range_px);
  EXPECT_TRUE(ModelParams{}.damage.tanks_fight_sieged);
  const DamageTable planning(cat(), {}, ModelParams{}.damage);
  EXPECT_EQ(planning.dpf(Player::kMax, tank, marine), planning.dpf(Player::kMax, siege, marine));
}

}  // namespace
}  // namespace staralgo::model

namespace staralgo::model {
namespace {

// Time for `attacker` (side 0) to kill `victims` units that do not fire back.
float time_to_kill(const char* attacker, int attackers, const char* victim, int victims, CombatParams p) {
  const DamageTable t(cat(), {});
  const auto model = CombatModel::create(CombatModelKind::kDecreased, p);
  CombatInput in;
  in.table = &t;
  in.side[0][0] = Combatant{0, cat().by_name(attacker).id, true, false, static_cast<float>(attackers),
                            static_cast<float>(cat().by_name(attacker).max_pool())};
  in.side[1][0] = Combatant{1, cat().by_name(victim).id, false, false, static_cast<float>(victims),
                            static_cast<float>(cat().by_name(victim).max_pool())};
  in.n = {1, 1};
  model->prepare(in);
  return model->simulate(in, 0).frames;
}

// Melee units walk to their next victim after each kill: four Zealots (speed 4 px/frame) cutting
// down ten Marines (17 px wide) spend 17 / 4 = 4.25 frames per kill walking, for the Zealots that
// stood around the victim — a Zealot's attack (2 x 8) needs three to kill a 40-HP Marine, so
// three of the four walk, the fourth strikes the next Marine (no overkill): 0.75 of a walk per
// kill, ten kills, the last needs no walk after it but the first volley saves none either. Marines
// shooting Zealots keep firing at the next unit in range.
TEST(RetargetWalk, MeleeUnitsWalkToTheirNextVictimRangedUnitsDoNot) {
  CombatParams off;
  off.retarget_range_px = 0;
  const float walking = time_to_kill("Protoss_Zealot", 4, "Terran_Marine", 10, {});
  const float standing = time_to_kill("Protoss_Zealot", 4, "Terran_Marine", 10, off);
  const float walk = static_cast<float>(cat().by_name("Terran_Marine").width_px) / cat().by_name("Protoss_Zealot").top_speed_px_per_frame;
  EXPECT_GT(walk, 4.0f);
  EXPECT_NEAR(walking - standing, 10 * 0.75f * walk, 1.5f * walk);
  EXPECT_EQ(time_to_kill("Terran_Marine", 10, "Protoss_Zealot", 4, {}), time_to_kill("Terran_Marine", 10, "Protoss_Zealot", 4, off));
  // A large group shares the walk: only the units around the victim stop.
  const float crowd = time_to_kill("Protoss_Zealot", 24, "Terran_Marine", 10, {}) - time_to_kill("Protoss_Zealot", 24, "Terran_Marine", 10, off);
  EXPECT_GT(crowd, 0.0f);
  EXPECT_LT(crowd, 10 * walk * 0.5f);
}

// Around one victim stand at most retarget_ring attackers and no more than the attacks it takes
// to kill it. An Ultralisk kills a Marine in two blows, so a ring of two or of six walks the
// same; a Zergling needs eight, so there the ring decides how many walk.
TEST(RetargetWalk, NoMoreAttackersWalkThanTheKillTakes) {
  CombatParams two, six;
  two.retarget_ring = 2;
  six.retarget_ring = 6;
  EXPECT_EQ(time_to_kill("Zerg_Ultralisk", 4, "Terran_Marine", 12, two), time_to_kill("Zerg_Ultralisk", 4, "Terran_Marine", 12, six));
  EXPECT_LT(time_to_kill("Zerg_Zergling", 6, "Terran_Marine", 12, two), time_to_kill("Zerg_Zergling", 6, "Terran_Marine", 12, six));
  // Two Ultralisks both walk after every kill; of four, two do (the other two are striking the
  // next Marine), so the walk adds half as much time to the fight.
  CombatParams off;
  off.retarget_range_px = 0;
  const float walk2 = time_to_kill("Zerg_Ultralisk", 2, "Terran_Marine", 12, {}) - time_to_kill("Zerg_Ultralisk", 2, "Terran_Marine", 12, off);
  const float walk4 = time_to_kill("Zerg_Ultralisk", 4, "Terran_Marine", 12, {}) - time_to_kill("Zerg_Ultralisk", 4, "Terran_Marine", 12, off);
  EXPECT_GT(walk4, 0.0f);
  EXPECT_NEAR(walk4, walk2 / 2, walk2 * 0.2f);
}

TEST(RetargetWalk, BadParametersAreNamed) {
  CombatParams p;
  p.retarget_ring = 0;
  EXPECT_THROW(CombatModel::create(CombatModelKind::kDecreased, p), InvalidArgument);
  p = {};
  p.retarget_range_px = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(CombatModel::create(CombatModelKind::kDecreased, p), InvalidArgument);
}

}  // namespace
}  // namespace staralgo::model
