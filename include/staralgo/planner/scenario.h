// Scenario: a reproducible planning problem (and arena game) on a map — both sides' squads,
// buildings, upgrades and production schedules — read from JSON (docs/formats.md). Placements
// ("at") are resolved against the region graph: a region id, a pixel position, the i-th start
// location, the i-th other base, the natural expansion of the i-th start, or the map's middle.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "staralgo/model/region_graph.h"
#include "staralgo/planner/snapshot.h"

namespace staralgo::planner {

/// Every `every` frames from `start`, `units` appear (at their resolved regions).
struct Production {
  Frame start = 0;
  Frame every = 0;
  std::vector<UnitObservation> units;
};

struct ScenarioSide {
  std::string name;
  std::vector<SquadObservation> squads;
  std::vector<UnitObservation> buildings;
  model::Upgrades upgrades;
  std::vector<Production> production;
};

/// How long a scenario's games last when its file names no frame_limit: ten minutes.
inline constexpr Frame kDefaultGameFrames = 24 * 60 * 10;

struct Scenario {
  std::string name;
  std::string description;
  std::string map;            ///< map file resolved against the scenario's folder ("" when none)
  Frame frame = 0;
  /// Arena games end here (decided by destroy score); must lie after `frame`. A scenario file
  /// without one gets frame + kDefaultGameFrames.
  Frame frame_limit = kDefaultGameFrames;
  std::array<ScenarioSide, 2> sides;  ///< [0] plans by default ("own"), [1] is its enemy

  /// What side `side` (0 or 1) observes: its squads and buildings, the other side as enemies
  /// (squad units and buildings, seen now).
  Snapshot snapshot(int side) const;
};

/// The map a scenario file names, resolved against its folder ("" when it names none). Throws
/// ParseError for an unreadable or malformed file.
std::string scenario_map(const std::string& path);
/// Reads and resolves a scenario. Throws ParseError (malformed JSON, missing or unknown fields,
/// with the JSON path) or InvalidArgument (a placement the graph cannot satisfy).
Scenario load_scenario(const std::string& path, const model::RegionGraph& graph);
Scenario parse_scenario(const std::string& text, const model::RegionGraph& graph,
                        const std::string& source = "<scenario>", const std::string& folder = ".");

}  // namespace staralgo::planner
