// DamageTable: effective damage per frame of one attacker unit against one target unit, for
// every pair of unit types, with both players' upgrades applied.
//
// "Effective" means measured in the target's pool (hit points + shields) and including Brood
// War's per-hit rules and overkill granularity: for a fresh target, count the hits one attacker
// needs (shields take full damage minus the shield upgrade; hit points take damage minus armour,
// times the damage-type x size ratio, at least 0.5 a hit), round up to whole attacks, and divide
// the pool by the frames those attacks take. 6-damage Marines need 6 hits (90 frames) to kill a
// 35-HP Zergling, so the effective rate is 35/90 = 0.389, not 6/15 = 0.4.
//
// Immutable after construction, shared by all threads. ~210 KB; build it once per upgrade state.
#pragma once

#include <array>
#include <vector>

#include "staralgo/core/types.h"
#include "staralgo/model/unit_catalog.h"
#include "staralgo/model/upgrades.h"

namespace staralgo::model {

struct DamageOptions {
  /// Siege Tanks in Tank Mode fight with the Siege Mode cannon. Off: a unit fights as the type
  /// it is named (`staralgo combat`, fidelity). "Tanks will siege" is a planning assumption,
  /// on in the planner's model (ModelParams::damage; spec key `siege`).
  bool tanks_fight_sieged = false;
  /// Use Brood War's per-hit damage and overkill granularity (false: naive damage x hits /
  /// cooldown with size ratio, no armour — the original StarAlgo's table, for comparisons).
  bool per_hit_rules = true;
  /// SparCraft's simplification: shields and hit points are one pool that armour and the size
  /// ratio apply to (Brood War lets shields take full damage). Only for comparisons with it.
  bool shields_as_hp = false;
};

class DamageTable {
 public:
  DamageTable(const UnitCatalog& catalog, const std::array<Upgrades, 2>& upgrades, DamageOptions options = {});

  /// Effective damage per frame of one unit of `attacker` (owned by `attacker_player`) against
  /// one unit of `target`; 0 when it cannot hit it.
  float dpf(Player attacker_player, UnitTypeId attacker, UnitTypeId target) const noexcept {
    const int a = dense_[attacker], t = dense_[target];
    if (a < 0 || t < 0) return 0.0f;
    return dpf_[index_of(attacker_player)][static_cast<std::size_t>(a) * n_ + t];
  }
  /// For loops over many targets: row[dense_index(target)] == dpf(p, attacker, target) for every
  /// target with dense_index(target) >= 0 (dpf is 0 for the others); nullptr when the attacker
  /// is not in the table (it hits nothing).
  const float* dpf_row(Player attacker_player, UnitTypeId attacker) const noexcept {
    const int a = dense_[attacker];
    return a < 0 ? nullptr : dpf_[index_of(attacker_player)].data() + static_cast<std::size_t>(a) * n_;
  }
  int dense_index(UnitTypeId type) const noexcept { return dense_[type]; }
  /// The weapon `attacker` uses against `target` (nullptr when none).
  const Weapon* weapon(UnitTypeId attacker, UnitTypeId target) const noexcept;
  /// Weapon range in px against that target (0 when none), with range upgrades of the player.
  float range_px(Player attacker_player, UnitTypeId attacker, UnitTypeId target) const noexcept;
  /// Top speed in px per frame with the player's speed upgrades.
  float speed(Player p, UnitTypeId type) const noexcept { return speed_[index_of(p)][type]; }

  const UnitCatalog& catalog() const noexcept { return *catalog_; }
  const std::array<Upgrades, 2>& upgrades() const noexcept { return upgrades_; }
  const DamageOptions& options() const noexcept { return options_; }

 private:
  float upgraded_range(Player attacker_player, UnitTypeId attacker, UnitTypeId target) const noexcept;

  const UnitCatalog* catalog_;
  std::array<Upgrades, 2> upgrades_;
  DamageOptions options_;
  std::array<int, kMaxUnitTypes> dense_{};
  int n_ = 0;
  std::array<std::vector<float>, 2> dpf_;
  std::array<std::vector<float>, 2> range_;  ///< range_px of the dense pairs (the search asks per fight step)
  std::array<std::array<float, kMaxUnitTypes>, 2> speed_{};
};

}  // namespace staralgo::model
