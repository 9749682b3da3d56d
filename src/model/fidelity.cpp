#include "staralgo/model/fidelity.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "staralgo/core/checked.h"
#include "staralgo/core/error.h"

namespace staralgo::model {

namespace {

Army read_army(const UnitCatalog& cat, const nlohmann::json& arr, const std::string& where) {
  Army army;
  if (!arr.is_array()) throw ParseError(where + ": army is not an array");
  for (const auto& e : arr) {
    const UnitType* t = cat.find(e.at("type").get<std::string>());
    if (!t) throw ParseError(fmt::format("{}: unknown unit type '{:.64}'", where, e.at("type").get<std::string>()));
    const auto& c = e.at("count");
    if (!c.is_number()) throw ParseError(where + ": count is not a number");
    // As parse_army: 1..10,000 units (a count of 1e9 overflowed the naive rule's products).
    army.push_back({t->id, static_cast<int>(checked_integer(c.get<double>(), 1, 10000, where + ": count")), 0});
  }
  return army;
}

// The naive rule: total pool times total raw damage per frame of each unit's best weapon,
// blind to targets (air/ground), sizes, armour and range.
double naive_strength(const UnitCatalog& cat, const Army& mine) {
  double hp = 0, dpf = 0;
  for (const auto& e : mine) {
    const UnitType& t = cat.type(e.type);
    hp += e.count * t.max_pool();
    auto rate = [](const Weapon& w) { return w.present() ? static_cast<double>(w.damage * w.hits) / w.cooldown_frames : 0.0; };
    dpf += e.count * std::max(rate(t.ground), rate(t.air));
  }
  return hp * dpf;
}

}  // namespace

std::vector<FidelityPredictor> standard_fidelity_predictors() {
  std::vector<FidelityPredictor> out;
  FidelityPredictor naive;
  naive.name = "naive hp x dpf";
  naive.naive = true;
  naive.options.damage.per_hit_rules = false;
  out.push_back(naive);
  FidelityPredictor original;
  original.name = "original rules (decreased, no armour, learned order, no range, no volley, no walk, tanks siege)";
  original.options.model = CombatModelKind::kDecreased;
  original.options.damage.per_hit_rules = false;
  original.options.combat.target_order = TargetOrder::kLearnedPriority;
  original.options.combat.model_range = false;
  original.options.combat.first_volley = false;
  original.options.combat.retarget_range_px = 0;  // nor the walk to the next victim
  original.options.damage.tanks_fight_sieged = true;  // the original assumed tanks siege
  out.push_back(original);
  for (auto k : {CombatModelKind::kSustained, CombatModelKind::kDecreased, CombatModelKind::kLanchester}) {
    FidelityPredictor p;
    p.name = to_string(k);
    p.options.model = k;
    out.push_back(p);
  }
  // What the first volley is worth: the default model with the original's smooth rate.
  FidelityPredictor smooth;
  smooth.name = "decreased without the first volley";
  smooth.options.combat.first_volley = false;
  out.push_back(smooth);
  // How much of the remaining disagreement is SparCraft's shield rule, not Brood War's.
  FidelityPredictor sc;
  sc.name = "decreased with SparCraft's shields-as-hp rule";
  sc.options.damage.shields_as_hp = true;
  out.push_back(sc);
  return out;
}

std::vector<FidelityReport> evaluate_fidelity(const UnitCatalog& catalog, const std::string& jsonl,
                                              const std::vector<FidelityPredictor>& predictors, const std::string& source) {
  std::vector<FidelityReport> reports(predictors.size());
  for (std::size_t i = 0; i < predictors.size(); ++i) reports[i].predictor = predictors[i].name;

  std::istringstream in(jsonl);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = fmt::format("{}:{}", source, line_no);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      throw ParseError(fmt::format("{}: invalid JSON: {}", where, e.what()));
    }
    try {
      const std::string winner = j.at("winner").get<std::string>();
      bool skip = winner == "draw";
      if (j.contains("caveats"))
        for (const auto& c : j["caveats"]) {
          const std::string cv = c.get<std::string>();
          skip |= cv == "goliath_air_weapon" || cv == "scout_air_weapon" || cv == "one_sided";
        }
      if (skip) {
        for (auto& r : reports) ++r.skipped;
        continue;
      }
      const Army a = read_army(catalog, j.at("a"), where), b = read_army(catalog, j.at("b"), where);
      const std::string category = j.value("category", std::string("uncategorised"));
      const auto army_text = [&](const Army& army) {
        std::string out;
        for (const auto& e : army) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", e.count, catalog.type(e.type).name);
        return out;
      };
      for (std::size_t i = 0; i < predictors.size(); ++i) {
        const auto& p = predictors[i];
        const char* predicted = "draw";  // a literal, not a std::string (GCC 12's -Wrestrict false positive)
        if (p.naive) {
          const double sa = naive_strength(catalog, a), sb = naive_strength(catalog, b);
          predicted = sa > sb ? "a" : (sb > sa ? "b" : "draw");
        } else {
          const FightOutcome o = simulate_fight(catalog, a, b, p.options);
          predicted = o.winner == Player::kMax ? "a" : (o.winner == Player::kMin ? "b" : "draw");
        }
        const bool ok = predicted == winner;
        auto& r = reports[i];
        ++r.all.fights;
        r.all.agree += ok;
        ++r.by_category[category].fights;
        r.by_category[category].agree += ok;
        if (!ok) {
          const std::string id = j.contains("id") && j["id"].is_string() ? j["id"].get<std::string>() : fmt::format("line {}", line_no);
          r.disagreements.push_back({id, category, army_text(a), army_text(b), winner, predicted});
        }
      }
    } catch (const nlohmann::json::exception& e) {
      throw ParseError(fmt::format("{}: {}", where, e.what()));
    } catch (const ParseError&) {
      throw;
    } catch (const Error& e) {
      throw ParseError(fmt::format("{}: {}", where, e.what()));
    }
  }
  // Nothing to score is an error, not a 0 % agreement: an empty file, or one of only draws.
  if (!reports.empty() && reports.front().all.fights == 0)
    throw ParseError(fmt::format("{}: no fights to score ({} left out)", source, reports.front().skipped));
  return reports;
}

}  // namespace staralgo::model
