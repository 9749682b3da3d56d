#include "staralgo/model/upgrades.h"

#include <fmt/format.h>

#include <charconv>
#include <string>

#include "staralgo/core/error.h"
#include "text_util.h"

namespace staralgo::model {

namespace {
constexpr std::string_view kNames[kUpgradeCount] = {
    "Terran_Infantry_Armor", "Terran_Vehicle_Plating", "Terran_Ship_Plating", "Zerg_Carapace",
    "Zerg_Flyer_Carapace", "Protoss_Ground_Armor", "Protoss_Air_Armor", "Terran_Infantry_Weapons",
    "Terran_Vehicle_Weapons", "Terran_Ship_Weapons", "Zerg_Melee_Attacks", "Zerg_Missile_Attacks",
    "Zerg_Flyer_Attacks", "Protoss_Ground_Weapons", "Protoss_Air_Weapons", "Protoss_Plasma_Shields",
    "U_238_Shells", "Ion_Thrusters", "Pneumatized_Carapace", "Metabolic_Boost", "Adrenal_Glands",
    "Muscular_Augments", "Grooved_Spines", "Singularity_Charge", "Leg_Enhancements", "Gravitic_Drive",
    "Gravitic_Boosters", "Gravitic_Thrusters", "Chitinous_Plating", "Anabolic_Synthesis",
    "Charon_Boosters", "Scarab_Damage"};
}  // namespace

std::string_view upgrade_name(Upgrade u) noexcept {
  const int i = static_cast<int>(u);
  return i < kUpgradeCount ? kNames[i] : std::string_view("None");
}

std::optional<Upgrade> upgrade_from_name(std::string_view name) noexcept {
  const std::string want = detail::normalize_name(name);
  for (int i = 0; i < kUpgradeCount; ++i)
    if (detail::normalize_name(kNames[i]) == want) return static_cast<Upgrade>(i);
  return std::nullopt;
}

int upgrade_max_level(Upgrade u) noexcept {
  return static_cast<int>(u) <= static_cast<int>(Upgrade::kProtossPlasmaShields) ? 3 : 1;
}

void Upgrades::set(Upgrade u, int lvl) {
  if (u == Upgrade::kNone || static_cast<int>(u) >= kUpgradeCount)
    throw InvalidArgument("unknown upgrade");
  if (lvl < 0 || lvl > upgrade_max_level(u))
    throw InvalidArgument(fmt::format("upgrade {} level {} is outside 0..{}", upgrade_name(u), lvl,
                                      upgrade_max_level(u)));
  level[static_cast<int>(u)] = static_cast<std::uint8_t>(lvl);
}

Upgrades parse_upgrades(std::string_view text) {
  Upgrades out;
  for (std::string_view token : detail::split_list(text)) {
    std::string_view name = token, value;
    if (auto eq = token.find('='); eq != std::string_view::npos) {
      name = detail::trim(token.substr(0, eq));
      value = detail::trim(token.substr(eq + 1));
    }
    auto u = upgrade_from_name(name);
    if (!u) {
      std::vector<std::string_view> names(std::begin(kNames), std::end(kNames));
      throw InvalidArgument(fmt::format("unknown upgrade '{}' (did you mean {}?)", detail::shown(name),
                                        detail::nearest(name, names)));
    }
    int lvl = 1;
    if (!value.empty()) {
      auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), lvl);
      if (ec != std::errc() || p != value.data() + value.size())
        throw InvalidArgument(fmt::format("upgrade '{}': level '{}' is not an integer", name, value));
    }
    out.set(*u, lvl);
  }
  return out;
}

}  // namespace staralgo::model
