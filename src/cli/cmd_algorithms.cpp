// `staralgo algorithms`: every registered algorithm with its keys, defaults, ranges and help —
// generated from the schemas the spec parser checks against.
#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "json_output.h"
#include "staralgo/planner/algorithm_spec.h"

namespace staralgo::cli {

namespace {

nlohmann::ordered_json to_json(const planner::ParamInfo& p) {
  static const char* const kTypes[] = {"int", "real", "bool", "choice", "list"};
  nlohmann::ordered_json j{{"key", p.key}, {"type", kTypes[static_cast<int>(p.type)]}, {"default", p.default_value}};
  if (p.type == planner::ParamType::kInt || p.type == planner::ParamType::kReal) j["min"] = p.min, j["max"] = p.max;
  if (!p.choices.empty()) j["choices"] = p.choices;
  j["help"] = p.help;
  return j;
}

int run_algorithms(bool json) {
  if (!json) {
    fmt::print("{}", planner::algorithms_help());
    return 0;
  }
  nlohmann::ordered_json j = json_header("staralgo-algorithms");
  auto& algos = j["algorithms"] = nlohmann::ordered_json::array();
  for (const planner::AlgorithmInfo& a : planner::algorithm_catalog()) {
    nlohmann::ordered_json e{{"name", a.name}, {"description", a.description}};
    auto& keys = e["keys"] = nlohmann::ordered_json::array();
    for (const auto& p : a.params) keys.push_back(to_json(p));
    algos.push_back(std::move(e));
  }
  auto& common = j["planner_keys"] = nlohmann::ordered_json::array();
  for (const auto& p : planner::planner_params()) common.push_back(to_json(p));
  fmt::print("{}\n", j.dump(2));
  return 0;
}

}  // namespace

Command register_algorithms(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  auto* sub = app.add_subcommand("algorithms", "Every planning algorithm with its spec keys, defaults and ranges");
  sub->add_flag("--json", *json, "Print JSON");
  return {sub, [json] { return run_algorithms(*json); }};
}

}  // namespace staralgo::cli
