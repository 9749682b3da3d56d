// `staralgo combat --a ARMY --b ARMY [--model M] [--upgrades-a U] [--upgrades-b U] [--json]`.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "json_output.h"
#include "staralgo/core/error.h"
#include "staralgo/model/fight.h"

namespace staralgo::cli {

namespace {

struct CombatOptions {
  std::string a, b, model = "decreased", target_order = "threat", upgrades_a, upgrades_b;
  float splash = 0.0f;
  bool json = false;
};

model::TargetOrder parse_order(const std::string& s) {
  if (s == "threat") return model::TargetOrder::kThreat;
  if (s == "learned") return model::TargetOrder::kLearnedPriority;
  if (s == "destroy-score") return model::TargetOrder::kDestroyScore;
  throw InvalidArgument(fmt::format("unknown target order '{}' (threat, learned or destroy-score)", s));
}

int run_combat(const CombatOptions& o) {
  const auto& cat = model::UnitCatalog::standard();
  model::FightOptions fo;
  fo.model = model::parse_combat_model(o.model);
  fo.combat.target_order = parse_order(o.target_order);
  fo.combat.splash_weight = o.splash;
  fo.upgrades = {model::parse_upgrades(o.upgrades_a), model::parse_upgrades(o.upgrades_b)};
  const model::Army a = model::parse_army(cat, o.a), b = model::parse_army(cat, o.b);
  const model::FightOutcome r = model::simulate_fight(cat, a, b, fo);
  const char* winner = r.winner == Player::kMax ? "a" : r.winner == Player::kMin ? "b" : "draw";
  if (o.json) {
    nlohmann::ordered_json j = json_header("staralgo-combat");
    j["model"] = o.model;
    j["winner"] = winner;
    j["frames"] = static_cast<int>(std::lround(r.frames));
    auto side = [&](int s) {
      auto arr = nlohmann::ordered_json::array();
      for (const auto& e : r.survivors[s])
        arr.push_back({{"type", cat.type(e.type).name}, {"count", e.count}, {"hp", std::round(e.hp * 10) / 10}});
      return arr;
    };
    j["survivors"] = {{"a", side(0)}, {"b", side(1)}};
    fmt::print("{}\n", j.dump());
    return 0;
  }
  fmt::print("model {}: winner {} after {} frames\n", o.model, winner, static_cast<int>(std::lround(r.frames)));
  for (int s = 0; s < 2; ++s) {
    fmt::print("  survivors {}:", s == 0 ? "a" : "b");
    if (r.survivors[s].empty()) fmt::print(" none");
    for (const auto& e : r.survivors[s]) fmt::print(" {} {} ({:.0f} hp each)", e.count, cat.type(e.type).name, e.hp);
    fmt::print("\n");
  }
  return 0;
}

}  // namespace

Command register_combat(CLI::App& app) {
  auto o = std::make_shared<CombatOptions>();
  auto* sub = app.add_subcommand("combat", "Predict the outcome of a fight between two armies");
  sub->add_option("--a", o->a, "Army a, e.g. \"12 Terran_Marine, 4 Terran_Medic\"")->required();
  sub->add_option("--b", o->b, "Army b")->required();
  sub->add_option("--model", o->model, "sustained | decreased | lanchester")->capture_default_str();
  sub->add_option("--target-order", o->target_order, "threat | learned | destroy-score")->capture_default_str();
  sub->add_option("--splash", o->splash, "splash weight in [0, 1] (0: no splash)")->capture_default_str();
  sub->add_option("--upgrades-a", o->upgrades_a, "e.g. \"Terran_Infantry_Weapons=1, U_238_Shells\"");
  sub->add_option("--upgrades-b", o->upgrades_b, "upgrades of army b");
  sub->add_flag("--json", o->json, "Print JSON");
  return {sub, [o] { return run_combat(*o); }};
}

}  // namespace staralgo::cli
