#include "staralgo/model/unit_catalog.h"
#include "staralgo/core/file_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "csv_table.h"
#include "embedded_tables.h"
#include "staralgo/core/error.h"
#include "text_util.h"

namespace staralgo::model {

struct UnitCatalog::Index {
  std::unordered_map<std::string, UnitTypeId> by_name;  // normalized full and short names
  std::vector<std::string_view> names;                  // full names, for suggestions
};

UnitCatalog::UnitCatalog() : index_(std::make_unique<Index>()) {}
UnitCatalog::UnitCatalog(UnitCatalog&&) noexcept = default;
UnitCatalog& UnitCatalog::operator=(UnitCatalog&&) noexcept = default;
UnitCatalog::~UnitCatalog() = default;

namespace {

// BWAPI UnitType ids of the special cases below.
constexpr int kMarine = 0, kFirebat = 32, kScourge = 47, kInfestedTerran = 50, kCarrier = 72,
              kInterceptor = 73, kReaver = 83, kScarab = 85, kBunker = 125, kSpiderMine = 13,
              kNuke = 14;

DamageType parse_damage_type(const detail::CsvTable& t, std::size_t row, std::string_view col) {
  std::string_view s = t.str(row, col);
  if (s == "Normal" || s.empty()) return DamageType::kNormal;
  if (s == "Explosive") return DamageType::kExplosive;
  if (s == "Concussive") return DamageType::kConcussive;
  if (s == "Ignore_Armor") return DamageType::kIgnoreArmor;
  if (s == "Independent" || s == "None" || s == "Unknown") return DamageType::kIndependent;
  t.fail(row, col, fmt::format("unknown damage type '{}'", s));
}

Splash parse_splash(std::string_view s) {
  if (s == "Radial_Splash" || s == "Nuclear_Missile") return Splash::kRadial;
  if (s == "Enemy_Splash") return Splash::kEnemy;
  if (s == "Air_Splash") return Splash::kAir;
  return Splash::kNone;
}

UnitSize parse_size(const detail::CsvTable& t, std::size_t row) {
  std::string_view s = t.str(row, "size");
  if (s == "Small") return UnitSize::kSmall;
  if (s == "Medium") return UnitSize::kMedium;
  if (s == "Large") return UnitSize::kLarge;
  if (s == "Independent" || s == "None" || s == "Unknown" || s.empty()) return UnitSize::kIndependent;
  t.fail(row, "size", fmt::format("unknown unit size '{}'", s));
}

Race parse_race(std::string_view s) {
  if (s == "Terran") return Race::kTerran;
  if (s == "Zerg") return Race::kZerg;
  if (s == "Protoss") return Race::kProtoss;
  return Race::kOther;
}

Upgrade parse_upgrade_field(std::string_view s) {
  if (s.empty() || s == "Upgrade_60" || s == "None") return Upgrade::kNone;
  auto u = upgrade_from_name(s);
  return u ? *u : Upgrade::kNone;  // upgrades the model does not use
}

Weapon read_weapon(const detail::CsvTable& t, std::size_t row, const std::string& prefix,
                   const std::unordered_map<std::string, Upgrade>& weapon_upgrades) {
  Weapon w;
  std::string_view name = t.str(row, prefix + "weapon");
  if (name.empty() || name == "None") return w;
  w.name = std::string(name);
  const int max_hits = t.integer(row, prefix + "max_hits", true, 0);
  const int factor = t.integer(row, prefix + "damage_factor", true, 1);
  w.damage = t.integer(row, prefix + "damage", true, 0);
  w.bonus_per_upgrade = t.integer(row, prefix + "damage_bonus_per_upgrade", true, 0);
  w.hits = std::max(1, factor) * std::max(0, max_hits);
  w.cooldown_frames = t.integer(row, prefix + "cooldown_frames", true, 0);
  w.min_range_px = t.integer(row, prefix + "min_range_px", true, 0);
  w.max_range_px = t.integer(row, prefix + "max_range_px", true, 0);
  w.damage_type = parse_damage_type(t, row, prefix + "damage_type");
  w.splash = parse_splash(t.str(row, prefix + "explosion_type"));
  w.splash_outer_px = t.integer(row, prefix + "splash_outer_px", true, 0);
  if (w.damage < 0 || w.cooldown_frames < 0 || w.max_range_px < 0)
    t.fail(row, prefix + "damage", "negative weapon statistic");
  if (auto it = weapon_upgrades.find(w.name); it != weapon_upgrades.end()) w.upgrade = it->second;
  return w;
}


// Brood War's minimum of half a point per hit below (it also takes any negative difference);
// above, 2^30 (4 million points a hit), far beyond any real weapon, so the result fits an int.
int clamp_hit_256(std::int64_t dmg_256) noexcept {
  constexpr std::int64_t kMaxHit256 = std::int64_t{1} << 30;
  return static_cast<int>(std::clamp<std::int64_t>(dmg_256, 128, kMaxHit256));
}

}  // namespace

UnitCatalog UnitCatalog::from_csv(std::string_view units_csv, std::string_view weapons_csv,
                                  std::string_view source) {
  detail::CsvTable weapons(weapons_csv, std::string(source) + "/bw_weapons.csv");
  std::unordered_map<std::string, Upgrade> weapon_upgrades;
  for (std::size_t r = 0; r < weapons.rows(); ++r)
    weapon_upgrades[std::string(weapons.str(r, "name"))] = parse_upgrade_field(weapons.str(r, "upgrade_type"));

  detail::CsvTable t(units_csv, std::string(source) + "/bw_units.csv");
  UnitCatalog cat;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const int id = t.integer(r, "id");
    if (id < 0 || id >= kMaxUnitTypes) t.fail(r, "id", fmt::format("id {} outside 0..255", id));
    UnitType& u = cat.types_[id];
    if (u.valid()) t.fail(r, "id", fmt::format("duplicate id {}", id));
    u.id = static_cast<UnitTypeId>(id);
    u.name = std::string(t.str(r, "name"));
    if (u.name.empty()) t.fail(r, "name", "empty name");
    u.race = parse_race(t.str(r, "race"));
    u.category = std::string(t.str(r, "category"));
    u.hit_points = t.integer(r, "hit_points");
    u.shields = t.integer(r, "shields");
    u.armor = t.integer(r, "armor");
    if (u.hit_points < 0 || u.shields < 0 || u.armor < 0) t.fail(r, "hit_points", "negative statistic");
    u.armor_upgrade = parse_upgrade_field(t.str(r, "armor_upgrade"));
    u.size = parse_size(t, r);
    u.ground = read_weapon(t, r, "ground_", weapon_upgrades);
    u.air = read_weapon(t, r, "air_", weapon_upgrades);
    u.top_speed_px_per_frame = static_cast<float>(t.real(r, "top_speed_px_per_frame", true, 0));
    u.destroy_score = t.integer(r, "destroy_score", true, 0);
    u.width_px = t.integer(r, "width_px", true, 0);
    u.mineral_price = t.integer(r, "mineral_price", true, 0);
    u.gas_price = t.integer(r, "gas_price", true, 0);
    u.supply_half = t.integer(r, "supply_required_half", true, 0);
    u.space_provided = t.integer(r, "space_provided", true, 0);
    u.is_building = t.flag(r, "is_building");
    u.is_flyer = t.flag(r, "is_flyer");
    u.is_worker = t.flag(r, "is_worker");
    u.is_spellcaster = t.flag(r, "is_spellcaster");
    u.is_resource_depot = t.flag(r, "is_resource_depot");
    u.is_addon = t.flag(r, "is_addon");
    u.is_detector = t.flag(r, "is_detector");
    u.is_organic = t.flag(r, "is_organic");
    u.is_mechanical = t.flag(r, "is_mechanical");
    u.can_move = t.flag(r, "can_move") && u.top_speed_px_per_frame > 0;
    const bool subunit = t.flag(r, "is_subunit");
    u.is_plannable = (u.category == "unit" || u.category == "building" || u.category == "hero") &&
                     !subunit && id != kInterceptor && id != kScarab && id != kSpiderMine && id != kNuke;
  }

  // Special attackers, as they fight (docs/algorithms.md, "Damage and special attackers").
  auto& types = cat.types_;
  if (types[kFirebat].valid() && types[kFirebat].ground.present())
    types[kFirebat].ground.hits = 2;  // units.dat says 3; Brood War fires 2 x 8 per attack
  if (types[kBunker].valid() && types[kMarine].valid()) {
    Weapon w = types[kMarine].ground;
    w.hits *= 4;              // four Marines inside
    w.max_range_px += 32;     // a Bunker gives its Marines +1 range
    types[kBunker].ground = w;
    types[kBunker].air = w;
  }
  if (types[kReaver].valid() && types[kScarab].valid()) {
    Weapon w = types[kScarab].ground;
    w.cooldown_frames = 60;   // the Reaver's scarab launch interval
    w.max_range_px = 256;
    types[kReaver].ground = w;
  }
  if (types[kCarrier].valid() && types[kInterceptor].valid()) {
    Weapon w = types[kInterceptor].ground;
    w.hits *= 8;              // eight Interceptors
    w.cooldown_frames = 30;   // the Interceptor's cooldown field (1) is not its real rate
    w.max_range_px = 256;
    types[kCarrier].ground = w;
    types[kCarrier].air = w;
  }
  for (int id : {kScourge, kInfestedTerran}) {
    if (!types[id].valid()) continue;
    types[id].is_suicide = true;
    // One attack per unit life; spread over a nominal engagement time.
    if (types[id].ground.present()) types[id].ground.cooldown_frames = 24;
    if (types[id].air.present()) types[id].air.cooldown_frames = 24;
  }
  for (auto& u : types)
    if (u.valid()) u.can_attack = u.ground.present() || u.air.present();

  // Name index: full normalized names, and names without the race prefix when unambiguous.
  std::unordered_map<std::string, int> short_count;
  for (auto& u : types) {
    if (!u.valid()) continue;
    cat.index_->by_name[detail::normalize_name(u.name)] = u.id;
    cat.index_->names.push_back(u.name);
    if (auto us = u.name.find('_'); us != std::string::npos) ++short_count[detail::normalize_name(u.name.substr(us + 1))];
  }
  for (auto& u : types) {
    if (!u.valid()) continue;
    if (auto us = u.name.find('_'); us != std::string::npos) {
      std::string s = detail::normalize_name(u.name.substr(us + 1));
      if (short_count[s] == 1 && !cat.index_->by_name.count(s)) cat.index_->by_name[s] = u.id;
    }
  }
  return cat;
}

UnitCatalog UnitCatalog::load(const std::string& folder) {
  return from_csv(read_text_file(folder + "/bw_units.csv"), read_text_file(folder + "/bw_weapons.csv"), folder);
}

const UnitCatalog& UnitCatalog::standard() {
  static const UnitCatalog cat = from_csv(detail::embedded_units_csv(), detail::embedded_weapons_csv(), "<embedded>");
  return cat;
}

const UnitType* UnitCatalog::find(std::string_view name) const noexcept {
  try {
    auto it = index_->by_name.find(detail::normalize_name(name));
    return it == index_->by_name.end() ? nullptr : &types_[it->second];
  } catch (...) {
    return nullptr;
  }
}

std::string UnitCatalog::nearest_name(std::string_view name) const { return detail::nearest(name, index_->names); }

const UnitType& UnitCatalog::by_name(std::string_view name) const {
  if (const UnitType* t = find(name)) return *t;
  throw InvalidArgument(fmt::format("unknown unit type '{}' (did you mean {}?)", detail::shown(name), nearest_name(name)));
}

std::vector<UnitTypeId> UnitCatalog::ids() const {
  std::vector<UnitTypeId> out;
  for (auto& u : types_)
    if (u.valid()) out.push_back(u.id);
  return out;
}

int UnitCatalog::hp_damage_per_hit_256(const Weapon& w, int weapon_level, const UnitType& target,
                                       int armor_level) noexcept {
  static constexpr int kRatio[5][4] = {
      {256, 256, 256, 256},  // Normal
      {128, 192, 256, 256},  // Explosive
      {256, 128, 64, 256},   // Concussive
      {256, 256, 256, 256},  // Ignore_Armor
      {0, 0, 0, 0}};         // Independent
  // In 64 bits: table statistics reach 1e6 (csv_table.h), and 1e6 * 256 * 256 overflows an int.
  std::int64_t dmg = (std::int64_t{w.damage} + std::int64_t{w.bonus_per_upgrade} * weapon_level) * 256;
  if (w.damage_type != DamageType::kIgnoreArmor) dmg -= (std::int64_t{target.armor} + armor_level) * 256;
  dmg = dmg * kRatio[static_cast<int>(w.damage_type)][static_cast<int>(target.size)] / 256;
  return clamp_hit_256(dmg);
}

int UnitCatalog::shield_damage_per_hit_256(const Weapon& w, int weapon_level, int shield_level) noexcept {
  const std::int64_t dmg =
      (std::int64_t{w.damage} + std::int64_t{w.bonus_per_upgrade} * weapon_level - shield_level) * 256;
  return clamp_hit_256(dmg);
}

const char* to_string(Race r) noexcept {
  switch (r) {
    case Race::kTerran: return "Terran";
    case Race::kZerg: return "Zerg";
    case Race::kProtoss: return "Protoss";
    case Race::kOther: return "Other";
  }
  return "?";
}

const char* to_string(DamageType t) noexcept {
  switch (t) {
    case DamageType::kNormal: return "Normal";
    case DamageType::kExplosive: return "Explosive";
    case DamageType::kConcussive: return "Concussive";
    case DamageType::kIgnoreArmor: return "Ignore_Armor";
    case DamageType::kIndependent: return "Independent";
  }
  return "?";
}

const char* to_string(UnitSize s) noexcept {
  switch (s) {
    case UnitSize::kSmall: return "Small";
    case UnitSize::kMedium: return "Medium";
    case UnitSize::kLarge: return "Large";
    case UnitSize::kIndependent: return "Independent";
  }
  return "?";
}

}  // namespace staralgo::model
