// `staralgo fidelity [--data FILE] [--json] [--disagreements]`: combat-model winner agreement with
// SparCraft fights, and the fights a model gets wrong.
#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "json_output.h"
#include "staralgo/core/error.h"
#include "staralgo/core/file_io.h"
#include "staralgo/model/fidelity.h"

namespace staralgo::cli {

namespace {
struct FidelityOptions {
  std::string data = "data/combats/sparcraft_dev.jsonl";
  float splash = 0.0f;
  bool json = false;
  bool disagreements = false;  ///< list the fights each model gets wrong
};

// The predictor that scores the model `staralgo combat` runs (Decreased DPF, its defaults).
constexpr const char* kCombatModel = "decreased";

int run_fidelity(const FidelityOptions& o) {
  const std::string text = read_text_file(o.data);
  auto predictors = model::standard_fidelity_predictors();
  for (auto& p : predictors)
    if (!p.naive && p.options.damage.per_hit_rules) p.options.combat.splash_weight = o.splash;
  const auto reports = model::evaluate_fidelity(model::UnitCatalog::standard(), text, predictors, o.data);
  if (o.json) {
    nlohmann::ordered_json out = json_header("staralgo-fidelity");
    out["data"] = o.data;
    auto& arr = out["predictors"] = nlohmann::ordered_json::array();
    for (const auto& r : reports) {
      nlohmann::ordered_json j;
      j["predictor"] = r.predictor;
      j["fights"] = r.all.fights;
      j["agreement"] = r.all.rate();
      for (const auto& [cat, s] : r.by_category) j["by_category"][cat] = {{"fights", s.fights}, {"agreement", s.rate()}};
      if (o.disagreements) {
        auto& list = j["disagreements"] = nlohmann::ordered_json::array();
        for (const auto& d : r.disagreements)
          list.push_back({{"id", d.id}, {"category", d.category}, {"a", d.a}, {"b", d.b}, {"winner", d.winner}, {"predicted", d.predicted}});
      }
      arr.push_back(j);
    }
    fmt::print("{}\n", out.dump(1));
    return 0;
  }
  std::vector<std::string> cats;
  for (const auto& [c, s] : reports.front().by_category) cats.push_back(c);
  fmt::print("{:<64} {:>7}", "predictor", "all");
  for (const auto& c : cats) fmt::print(" {:>12.12}", c);
  fmt::print("\n");
  for (const auto& r : reports) {
    fmt::print("{:<64.64} {:>6.1f}%", r.predictor, 100 * r.all.rate());
    for (const auto& c : cats) fmt::print(" {:>11.1f}%", 100 * r.by_category.at(c).rate());
    fmt::print("\n");
  }
  fmt::print("fights scored: {} (left out: {})\n", reports.front().all.fights, reports.front().skipped);
  if (o.disagreements)
    for (const auto& r : reports) {
      if (r.predictor != kCombatModel) continue;
      fmt::print("\nfights '{}' gets wrong ({} of {}): id, category, winner / predicted, armies\n", r.predictor,
                 r.disagreements.size(), r.all.fights);
      for (const auto& d : r.disagreements)
        fmt::print("{} {} {} / {}: {}  vs  {}\n", d.id, d.category, d.winner, d.predicted, d.a, d.b);
    }
  return 0;
}
}  // namespace

Command register_fidelity(CLI::App& app) {
  auto o = std::make_shared<FidelityOptions>();
  auto* sub = app.add_subcommand("fidelity", "Winner agreement of the combat models with SparCraft fights");
  sub->add_option("--data", o->data, "JSON-lines fights file")->capture_default_str();
  sub->add_option("--splash", o->splash, "splash weight for the Brood War models")->capture_default_str();
  sub->add_flag("--json", o->json, "Print JSON");
  sub->add_flag("--disagreements", o->disagreements,
                "List the fights the model `combat` runs gets wrong (with --json: every model's)");
  return {sub, [o] { return run_fidelity(*o); }};
}

}  // namespace staralgo::cli
