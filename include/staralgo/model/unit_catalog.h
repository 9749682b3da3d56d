// UnitCatalog: every Brood War unit type with its weapons, from BWAPI's tables.
//
// The catalog is immutable after construction and safe to share between threads. The standard
// catalog is compiled into the library (generated from data/units/*.csv at build time), so a bot
// needs no data file at run time; `load` reads the same CSV format from a folder (for modded
// data). Unit type ids are BWAPI's numeric UnitType ids.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "staralgo/core/types.h"
#include "staralgo/model/upgrades.h"

namespace staralgo::model {

enum class DamageType : std::uint8_t { kNormal, kExplosive, kConcussive, kIgnoreArmor, kIndependent };
enum class UnitSize : std::uint8_t { kSmall, kMedium, kLarge, kIndependent };
enum class Splash : std::uint8_t { kNone, kRadial, kEnemy, kAir, kBounce };
enum class Race : std::uint8_t { kTerran, kZerg, kProtoss, kOther };

/// One weapon as the model uses it. `hits` is hits per attack (weapons.dat damage factor times
/// units.dat max hits; Zealot 2, Goliath air 2, Valkyrie 8).
struct Weapon {
  std::string name;             ///< BWAPI WeaponType name, empty when the unit has none
  int damage = 0;               ///< base damage per hit
  int bonus_per_upgrade = 0;    ///< added per weapon-upgrade level, per hit
  int hits = 0;                 ///< hits per attack
  int cooldown_frames = 0;      ///< frames between attacks
  int min_range_px = 0;
  int max_range_px = 0;
  DamageType damage_type = DamageType::kNormal;
  Splash splash = Splash::kNone;
  int splash_outer_px = 0;
  Upgrade upgrade = Upgrade::kNone;  ///< upgrade that raises `damage`
  bool present() const noexcept { return hits > 0 && damage > 0 && cooldown_frames > 0; }
};

/// Static data of one unit type.
struct UnitType {
  UnitTypeId id = 0;
  std::string name;
  Race race = Race::kOther;
  std::string category;  ///< unit, building, hero, special, critter, powerup, resource, spell
  int hit_points = 0;
  int shields = 0;
  int armor = 0;
  Upgrade armor_upgrade = Upgrade::kNone;
  UnitSize size = UnitSize::kIndependent;
  Weapon ground;  ///< as the unit fights (Bunker = 4 Marines, Reaver = Scarabs, Carrier = 8 Interceptors)
  Weapon air;
  float top_speed_px_per_frame = 0.0f;
  int width_px = 0;             ///< footprint width (the unit's dimensions box)
  int destroy_score = 0;
  int mineral_price = 0;
  int gas_price = 0;
  int supply_half = 0;
  int space_provided = 0;
  bool is_building = false;
  bool is_flyer = false;
  bool is_worker = false;
  bool is_spellcaster = false;
  bool is_resource_depot = false;
  bool is_addon = false;
  bool is_detector = false;
  bool is_organic = false;
  bool is_mechanical = false;
  bool is_suicide = false;    ///< Scourge, Infested Terran: the attack consumes the unit
  bool can_move = false;
  bool can_attack = false;    ///< has a ground or air weapon as it fights (Bunker included)
  /// True for types a planner imports as combatants or targets: real units and buildings, not
  /// spells, powerups, critters, resources, Interceptors, Scarabs, turrets or mines.
  bool is_plannable = false;

  bool valid() const noexcept { return !name.empty(); }
  /// Total hit points plus shields of one fresh unit.
  int max_pool() const noexcept { return hit_points + shields; }
};

/// The catalog: unit types indexed by BWAPI id, and name lookup.
class UnitCatalog {
 public:
  /// The standard Brood War catalog, compiled in. Built once, thread-safe, never throws after the
  /// first successful call.
  static const UnitCatalog& standard();

  /// Reads `bw_units.csv` and `bw_weapons.csv` from a folder. Throws ParseError naming the file,
  /// line and field on malformed input.
  static UnitCatalog load(const std::string& folder);
  /// Builds from CSV text (the embedded tables use this). `source` names the text in errors.
  static UnitCatalog from_csv(std::string_view units_csv, std::string_view weapons_csv,
                              std::string_view source = "<memory>");

  UnitCatalog(const UnitCatalog&) = delete;
  UnitCatalog& operator=(const UnitCatalog&) = delete;
  UnitCatalog(UnitCatalog&&) noexcept;
  UnitCatalog& operator=(UnitCatalog&&) noexcept;
  ~UnitCatalog();

  /// The type with that id; an invalid (empty) type when the id is unknown.
  const UnitType& type(UnitTypeId id) const noexcept { return types_[id]; }
  bool contains(int id) const noexcept { return id >= 0 && id < kMaxUnitTypes && types_[id].valid(); }

  /// Lookup by BWAPI name, case-insensitive, with or without the race prefix
  /// ("Terran_Marine", "marine", "Siege_Tank_Tank_Mode"). Throws InvalidArgument naming the token
  /// and the nearest known name when there is no match.
  const UnitType& by_name(std::string_view name) const;
  /// Same, without throwing: nullptr when unknown.
  const UnitType* find(std::string_view name) const noexcept;
  /// Nearest known name by edit distance (for error messages).
  std::string nearest_name(std::string_view name) const;

  std::vector<UnitTypeId> ids() const;

  /// Damage of one hit (in 1/256 points) from `attacker`'s weapon against the hit points of
  /// `target`, with upgrade levels, Brood War's order: damage + bonus*level, minus armour (plus
  /// armour upgrades), times the damage-type x size ratio, at least 0.5. Shields are separate.
  static int hp_damage_per_hit_256(const Weapon& w, int weapon_level, const UnitType& target,
                                   int armor_level) noexcept;
  /// Damage of one hit to shields (in 1/256): damage + bonus*level minus the shield-upgrade level.
  /// Shields take full damage whatever the damage type and size.
  static int shield_damage_per_hit_256(const Weapon& w, int weapon_level, int shield_level) noexcept;

 private:
  UnitCatalog();
  std::array<UnitType, kMaxUnitTypes> types_;
  struct Index;
  std::unique_ptr<Index> index_;
};

const char* to_string(DamageType t) noexcept;
const char* to_string(UnitSize s) noexcept;
/// "Terran", "Zerg", "Protoss" or "Other", as the unit table names races.
const char* to_string(Race r) noexcept;

}  // namespace staralgo::model
