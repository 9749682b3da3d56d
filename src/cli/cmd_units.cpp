// `staralgo units [NAME] [--json]`: unit statistics from the compiled-in catalog.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "json_output.h"
#include "staralgo/model/damage_table.h"
#include "staralgo/model/unit_catalog.h"

namespace staralgo::cli {

namespace {

struct UnitsOptions {
  std::string name;
  bool json = false;
};

nlohmann::ordered_json weapon_json(const model::Weapon& w) {
  if (!w.present()) return nullptr;
  return {{"name", w.name}, {"damage", w.damage}, {"bonus_per_upgrade", w.bonus_per_upgrade}, {"hits", w.hits},
          {"cooldown_frames", w.cooldown_frames}, {"min_range_px", w.min_range_px}, {"max_range_px", w.max_range_px},
          {"damage_type", model::to_string(w.damage_type)}};
}

// Effective damage per frame against reference targets of each size (no armour, no shields):
// Marine (small), Vulture (medium), Siege Tank (large) on the ground; Mutalisk... for air we
// use Scourge (small), Corsair (medium), Battlecruiser (large) — armour shown separately.
struct SizeRefs { int small, medium, large; };

nlohmann::ordered_json dpf_json(const model::DamageTable& t, const model::UnitType& u, SizeRefs refs) {
  nlohmann::ordered_json o;
  o["small"] = t.dpf(Player::kMax, u.id, static_cast<UnitTypeId>(refs.small));
  o["medium"] = t.dpf(Player::kMax, u.id, static_cast<UnitTypeId>(refs.medium));
  o["large"] = t.dpf(Player::kMax, u.id, static_cast<UnitTypeId>(refs.large));
  return o;
}

int run_units(const UnitsOptions& opt) {
  const auto& cat = model::UnitCatalog::standard();
  const model::DamageTable table(cat, {});
  const SizeRefs ground{0, 2, 5}, air{47, 60, 12};
  if (opt.name.empty()) {
    if (opt.json) {
      nlohmann::ordered_json out = json_header("staralgo-units");
      auto& arr = out["units"] = nlohmann::ordered_json::array();
      for (UnitTypeId id : cat.ids())
        if (cat.type(id).is_plannable) arr.push_back({{"id", id}, {"name", cat.type(id).name}});
      fmt::print("{}\n", out.dump());
    } else {
      for (UnitTypeId id : cat.ids())
        if (cat.type(id).is_plannable) fmt::print("{:4d} {}\n", id, cat.type(id).name);
    }
    return 0;
  }
  const model::UnitType& u = cat.by_name(opt.name);
  if (opt.json) {
    nlohmann::ordered_json j = json_header("staralgo-unit");
    j["id"] = u.id;
    j["name"] = u.name;
    j["hit_points"] = u.hit_points;
    j["shields"] = u.shields;
    j["armor"] = u.armor;
    j["size"] = model::to_string(u.size);
    j["top_speed_px_per_frame"] = u.top_speed_px_per_frame;
    j["destroy_score"] = u.destroy_score;
    j["flyer"] = u.is_flyer;
    j["building"] = u.is_building;
    j["ground_weapon"] = weapon_json(u.ground);
    j["air_weapon"] = weapon_json(u.air);
    j["dpf_vs_ground"] = dpf_json(table, u, ground);
    j["dpf_vs_air"] = dpf_json(table, u, air);
    fmt::print("{}\n", j.dump(2));
    return 0;
  }
  fmt::print("{} (id {})\n", u.name, u.id);
  fmt::print("  hit points {}  shields {}  armor {}  size {}  speed {:.2f} px/frame  destroy score {}\n", u.hit_points,
             u.shields, u.armor, model::to_string(u.size), u.top_speed_px_per_frame, u.destroy_score);
  auto show = [&](const char* kind, const model::Weapon& w, SizeRefs refs) {
    if (!w.present()) {
      fmt::print("  {} weapon: none\n", kind);
      return;
    }
    fmt::print("  {} weapon: {}  {} x {} {}  cooldown {}  range {}-{} px\n", kind, w.name, w.damage, w.hits,
               model::to_string(w.damage_type), w.cooldown_frames, w.min_range_px, w.max_range_px);
    fmt::print("    damage per frame vs small {:.3f} ({}), medium {:.3f} ({}), large {:.3f} ({})\n",
               table.dpf(Player::kMax, u.id, static_cast<UnitTypeId>(refs.small)), cat.type(static_cast<UnitTypeId>(refs.small)).name,
               table.dpf(Player::kMax, u.id, static_cast<UnitTypeId>(refs.medium)), cat.type(static_cast<UnitTypeId>(refs.medium)).name,
               table.dpf(Player::kMax, u.id, static_cast<UnitTypeId>(refs.large)), cat.type(static_cast<UnitTypeId>(refs.large)).name);
  };
  show("ground", u.ground, ground);
  show("air", u.air, air);
  return 0;
}

}  // namespace

Command register_units(CLI::App& app) {
  auto opt = std::make_shared<UnitsOptions>();
  auto* sub = app.add_subcommand("units", "Unit type statistics (all plannable types when NAME is omitted)");
  sub->add_option("name", opt->name, "Unit type name, e.g. Terran_Marine or marine");
  sub->add_flag("--json", opt->json, "Print JSON");
  return {sub, [opt] { return run_units(*opt); }};
}

}  // namespace staralgo::cli
