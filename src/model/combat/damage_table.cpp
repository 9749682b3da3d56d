#include "staralgo/model/damage_table.h"

#include <cmath>

namespace staralgo::model {

namespace {
constexpr int kTankMode = 5, kSiegeMode = 30, kProtossPlasma = static_cast<int>(Upgrade::kProtossPlasmaShields);

// Speed upgrade of a type, if any: (upgrade, multiplier) as BWAPI applies them.
float upgraded_speed(const UnitType& t, const Upgrades& up) {
  float s = t.top_speed_px_per_frame;
  struct SpeedUp { int type; Upgrade u; };
  static constexpr SpeedUp kUps[] = {{2, Upgrade::kIonThrusters},       {42, Upgrade::kPneumatizedCarapace},
                                     {37, Upgrade::kMetabolicBoost},    {38, Upgrade::kMuscularAugments},
                                     {65, Upgrade::kLegEnhancements},   {69, Upgrade::kGraviticDrive},
                                     {84, Upgrade::kGraviticBoosters},  {39, Upgrade::kAnabolicSynthesis}};
  for (auto& k : kUps)
    if (t.id == k.type && up[k.u] > 0) s = std::max(s * 1.5f, 853.0f / 256.0f);
  if (t.id == 70 && up[Upgrade::kGraviticThrusters] > 0) s = std::max(s + 427.0f / 256.0f, 853.0f / 256.0f);
  return s;
}
}  // namespace

DamageTable::DamageTable(const UnitCatalog& catalog, const std::array<Upgrades, 2>& upgrades, DamageOptions options)
    : catalog_(&catalog), upgrades_(upgrades), options_(options) {
  dense_.fill(-1);
  std::vector<UnitTypeId> plannable;  // in id order, as dense_ numbers them
  for (UnitTypeId id : catalog.ids())
    if (catalog.type(id).is_plannable) {
      dense_[id] = n_++;
      plannable.push_back(id);
    }
  for (int p = 0; p < 2; ++p) {
    // Both players' rows depend only on (their upgrades, the other's): with equal upgrades, as
    // at every game's start, the second player's table is the first's. The model is rebuilt
    // whenever upgrades change, so this halves what a plan call waits for then.
    if (p == 1 && upgrades_[0] == upgrades_[1]) {
      dpf_[1] = dpf_[0];
      range_[1] = range_[0];
      speed_[1] = speed_[0];
      break;
    }
    dpf_[p].assign(static_cast<std::size_t>(n_) * n_, 0.0f);
    range_[p].assign(static_cast<std::size_t>(n_) * n_, 0.0f);
    const Upgrades& mine = upgrades_[p];
    const Upgrades& theirs = upgrades_[1 - p];
    for (UnitTypeId aid : plannable) {
      speed_[p][aid] = upgraded_speed(catalog.type(aid), mine);
      for (UnitTypeId tid : plannable) {
        const UnitType& target = catalog.type(tid);
        const Weapon* w = weapon(aid, tid);
        if (!w) continue;
        range_[p][static_cast<std::size_t>(dense_[aid]) * n_ + dense_[tid]] = upgraded_range(static_cast<Player>(p), aid, tid);
        const int wl = mine[w->upgrade];
        float value;
        if (!options_.per_hit_rules) {
          static constexpr float kRatio[5][4] = {{1, 1, 1, 1}, {0.5f, 0.75f, 1, 1}, {1, 0.5f, 0.25f, 1}, {1, 1, 1, 1}, {0, 0, 0, 0}};
          value = static_cast<float>(w->damage * w->hits) * kRatio[static_cast<int>(w->damage_type)][static_cast<int>(target.size)] /
                  static_cast<float>(w->cooldown_frames);
        } else {
          const int armor_lvl = theirs[target.armor_upgrade] + (tid == 39 && theirs[Upgrade::kChitinousPlating] ? 2 : 0);
          const std::int64_t hd = UnitCatalog::hp_damage_per_hit_256(*w, wl, target, armor_lvl);
          const std::int64_t sd = UnitCatalog::shield_damage_per_hit_256(*w, wl, target.shields > 0 ? theirs.level[kProtossPlasma] : 0);
          std::int64_t shields = static_cast<std::int64_t>(target.shields) * 256, hp = static_cast<std::int64_t>(target.hit_points) * 256;
          if (options_.shields_as_hp) {
            hp += shields;
            shields = 0;
          }
          if (hp <= 0) hp = 256;
          // Hits on shields; the overflow of the breaking hit carries into hit points in proportion.
          std::int64_t hits = 0;
          if (shields > 0) {
            hits = (shields + sd - 1) / sd;
            const std::int64_t overflow = hits * sd - shields;
            hp -= overflow * hd / sd;
          }
          if (hp > 0) hits += (hp + hd - 1) / hd;
          const std::int64_t attacks = (hits + w->hits - 1) / w->hits;
          // The first attack lands at once; `attacks` cooldowns is the sustained rate.
          value = static_cast<float>(target.max_pool() > 0 ? target.max_pool() : 1) /
                  static_cast<float>(attacks * w->cooldown_frames);
        }
        dpf_[p][static_cast<std::size_t>(dense_[aid]) * n_ + dense_[tid]] = value;
      }
    }
  }
}

const Weapon* DamageTable::weapon(UnitTypeId attacker, UnitTypeId target) const noexcept {
  const UnitType* a = &catalog_->type(attacker);
  const UnitType& t = catalog_->type(target);
  if (options_.tanks_fight_sieged && attacker == kTankMode && catalog_->contains(kSiegeMode) && !t.is_flyer)
    a = &catalog_->type(kSiegeMode);
  const Weapon& w = t.is_flyer ? a->air : a->ground;
  return w.present() ? &w : nullptr;
}

float DamageTable::range_px(Player p, UnitTypeId attacker, UnitTypeId target) const noexcept {
  const int a = dense_[attacker], t = dense_[target];
  if (a >= 0 && t >= 0) return range_[index_of(p)][static_cast<std::size_t>(a) * n_ + t];
  return upgraded_range(p, attacker, target);
}

float DamageTable::upgraded_range(Player p, UnitTypeId attacker, UnitTypeId target) const noexcept {
  const Weapon* w = weapon(attacker, target);
  if (!w) return 0.0f;
  float r = static_cast<float>(w->max_range_px);
  const Upgrades& up = upgrades_[index_of(p)];
  const bool air = catalog_->type(target).is_flyer;
  if (attacker == 0 && up[Upgrade::kU238Shells]) r += 32;
  if (attacker == 38 && up[Upgrade::kGroovedSpines]) r += 32;
  if (attacker == 66 && up[Upgrade::kSingularityCharge]) r += 64;
  if (attacker == 3 && air && up[Upgrade::kCharonBoosters]) r += 96;
  return r;
}

}  // namespace staralgo::model
