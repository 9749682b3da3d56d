#include "staralgo/model/fight.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "staralgo/core/error.h"
#include "text_util.h"

namespace staralgo::model {

Army parse_army(const UnitCatalog& catalog, std::string_view text) {
  Army army;
  for (std::string_view item : detail::split_list(text)) {
    int count = 1;
    std::string_view name = item;
    if (!item.empty() && std::isdigit(static_cast<unsigned char>(item.front()))) {
      const auto space = item.find_first_of(" \tx*");
      if (space == std::string_view::npos)
        throw InvalidArgument(fmt::format("army entry '{}': a count needs a unit name after it", item));
      std::string_view num = item.substr(0, space);
      auto [p, ec] = std::from_chars(num.data(), num.data() + num.size(), count);
      if (ec != std::errc() || p != num.data() + num.size())
        throw InvalidArgument(fmt::format("army entry '{}': '{}' is not a count", item, num));
      name = detail::trim(item.substr(space + 1));
    }
    if (count < 1 || count > 10000)
      throw InvalidArgument(fmt::format("army entry '{}': count {} is outside 1..10000", item, count));
    const UnitType& t = catalog.by_name(name);
    if (!t.is_plannable)
      throw InvalidArgument(fmt::format("army entry '{}': {} is not a unit the planner models", item, t.name));
    bool merged = false;
    for (auto& e : army)
      if (e.type == t.id) {
        e.count += count;
        merged = true;
      }
    if (!merged) army.push_back({t.id, count, 0});
  }
  return army;
}

FightOutcome simulate_fight(const UnitCatalog& catalog, const Army& a, const Army& b, const FightOptions& options) {
  if (a.empty() || b.empty()) throw InvalidArgument(fmt::format("army {} is empty", a.empty() ? "a" : "b"));
  if (a.size() > static_cast<std::size_t>(kMaxGroups) || b.size() > static_cast<std::size_t>(kMaxGroups))
    throw CapacityError(fmt::format("more than {} unit types in one army", kMaxGroups));
  const DamageTable table(catalog, options.upgrades, options.damage);
  const auto model = CombatModel::create(options.model, options.combat);
  CombatInput in;
  in.table = &table;
  const Army* armies[2] = {&a, &b};
  for (int s = 0; s < 2; ++s)
    for (const ArmyEntry& e : *armies[s]) {
      if (!catalog.contains(e.type)) throw InvalidArgument(fmt::format("unknown unit type id {}", e.type));
      if (e.count < 0 || !(e.hp >= 0) || !std::isfinite(e.hp))
        throw InvalidArgument(fmt::format("{}: negative count or hit points not finite", catalog.type(e.type).name));
      Combatant& c = in.add(s);
      c.type = e.type;
      c.count = static_cast<float>(e.count);
      c.hp = e.hp > 0 ? e.hp : static_cast<float>(std::max(1, catalog.type(e.type).max_pool()));
    }
  model->prepare(in);
  const CombatResult r = model->simulate(in, 0);
  FightOutcome out;
  out.winner = r.winner;
  out.frames = r.frames;
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < in.n[s]; ++k) {
      const Combatant& c = in.side[s][k];
      const int n = static_cast<int>(std::lround(c.count));
      if (n > 0) out.survivors[s].push_back({c.type, n, c.hp});
    }
  return out;
}

}  // namespace staralgo::model
