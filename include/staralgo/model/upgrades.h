// Per-player upgrade levels: weapon, armour and shield levels (0-3) and the one-level upgrades
// that change speed, range or cooldown.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace staralgo::model {

/// Upgrades the model uses. The first 16 are BWAPI's leveled upgrades in BWAPI's order.
enum class Upgrade : std::uint8_t {
  kTerranInfantryArmor, kTerranVehiclePlating, kTerranShipPlating, kZergCarapace,
  kZergFlyerCarapace, kProtossGroundArmor, kProtossAirArmor, kTerranInfantryWeapons,
  kTerranVehicleWeapons, kTerranShipWeapons, kZergMeleeAttacks, kZergMissileAttacks,
  kZergFlyerAttacks, kProtossGroundWeapons, kProtossAirWeapons, kProtossPlasmaShields,
  kU238Shells, kIonThrusters, kPneumatizedCarapace, kMetabolicBoost, kAdrenalGlands,
  kMuscularAugments, kGroovedSpines, kSingularityCharge, kLegEnhancements, kGraviticDrive,
  kGraviticBoosters, kGraviticThrusters, kChitinousPlating, kAnabolicSynthesis, kCharonBoosters,
  kScarabDamage,
  kCount,
  kNone = 0xFF
};
inline constexpr int kUpgradeCount = static_cast<int>(Upgrade::kCount);

/// BWAPI name of an upgrade ("Terran_Infantry_Weapons").
std::string_view upgrade_name(Upgrade u) noexcept;
/// The upgrade with that BWAPI name, or nullopt.
std::optional<Upgrade> upgrade_from_name(std::string_view name) noexcept;
/// Highest level of an upgrade (3 for the leveled ones, 1 for the others).
int upgrade_max_level(Upgrade u) noexcept;

/// Levels of one player. A small value type (32 bytes).
struct Upgrades {
  std::array<std::uint8_t, kUpgradeCount> level{};

  int operator[](Upgrade u) const noexcept {
    return u == Upgrade::kNone ? 0 : level[static_cast<int>(u)];
  }
  /// Sets a level; throws InvalidArgument when it exceeds the upgrade's maximum.
  void set(Upgrade u, int lvl);
  friend bool operator==(const Upgrades&, const Upgrades&) = default;
};

/// Parses "Terran_Infantry_Weapons=1, U_238_Shells" (a bare name means level 1). Throws
/// InvalidArgument naming the bad token (and the nearest known name).
Upgrades parse_upgrades(std::string_view text);

}  // namespace staralgo::model
