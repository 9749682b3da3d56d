// A free-standing fight between two armies in one region: the combat models without a map.
// Used by `staralgo combat`, the fidelity check against SparCraft, and bot authors who want a
// quick "do we win this?" (the simulate-retreat heuristic).
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "staralgo/model/combat_model.h"
#include "staralgo/model/unit_catalog.h"

namespace staralgo::model {

struct ArmyEntry {
  UnitTypeId type = 0;
  int count = 0;
  float hp = 0;  ///< average hit points + shields per unit (0 = full)
  friend bool operator==(const ArmyEntry&, const ArmyEntry&) = default;
};
using Army = std::vector<ArmyEntry>;

/// Parses "12 Terran_Marine, 4 Medic" (count then name; a bare name means 1; names as in
/// UnitCatalog::by_name). Throws InvalidArgument naming the bad token and suggesting the nearest
/// unit name; counts must be 1..10000; only plannable types are accepted.
Army parse_army(const UnitCatalog& catalog, std::string_view text);

struct FightOptions {
  CombatModelKind model = CombatModelKind::kDecreased;
  CombatParams combat;
  DamageOptions damage;
  std::array<Upgrades, 2> upgrades{};
};

struct FightOutcome {
  Player winner = Player::kNone;  ///< kMax = army a, kMin = army b, kNone = draw
  float frames = 0;               ///< combat length
  std::array<Army, 2> survivors;  ///< per side, per type, with average hp
};

/// Plays the fight to the end with the chosen model. Throws InvalidArgument on empty armies
/// or more than kMaxGroups distinct types.
FightOutcome simulate_fight(const UnitCatalog& catalog, const Army& a, const Army& b, const FightOptions& options = {});

}  // namespace staralgo::model
