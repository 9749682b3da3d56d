// Loads the map a command plans on: a .map grid (analysed, with its exact cell -> region map)
// or a saved region-graph JSON (positions then go to the nearest region centre).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "staralgo/core/error.h"
#include "staralgo/mapping/map_analyzer.h"
#include "staralgo/planner/scenario.h"

namespace staralgo::cli {

struct MapSource {
  model::RegionGraph graph;
  std::function<RegionId(Position)> locate;  ///< empty for graph JSON
  std::string path;
};

inline MapSource load_map_source(const std::string& path) {
  MapSource m;
  m.path = path;
  const std::string json = ".json";
  if (path.size() >= json.size() && path.compare(path.size() - json.size(), json.size(), json) == 0) {
    m.graph = model::RegionGraph::load(path);
    return m;
  }
  auto analysis = std::make_shared<mapping::MapAnalysis>(mapping::analyze(mapping::load_map(path)));
  m.graph = analysis->graph;
  m.locate = [analysis](Position p) { return analysis->region_at(p); };
  return m;
}

/// The map to use: --map when given, else the scenario's own map. Throws when neither names one.
inline std::string pick_map(const std::string& map_option, const std::string& scenario_path) {
  if (!map_option.empty()) return map_option;
  std::string m = scenario_path.empty() ? std::string() : planner::scenario_map(scenario_path);
  if (m.empty()) throw InvalidArgument("no map: pass --map FILE (.map or graph .json) or name one in the scenario");
  return m;
}

}  // namespace staralgo::cli
