// BWEM/BWAPI adapter: the region graph from BWEM's areas and chokepoints, a region locator, and
// snapshot pieces from BWAPI units and players. Header-only and optional: only a bot includes it,
// after making BWAPI's and BWEM's headers findable (<BWAPI.h>, <bwem.h>); the rest of staralgo
// never includes it and does not depend on either library.
//
// Written against the public accessors BWEM 1.4 and BWAPI 4 document (Map::Areas,
// Map::GetNearestArea, Area::Id/Top/MiniTiles/Bases/ChokePointsByArea, Base::Center/Starting,
// ChokePoint::Center/Pos/Blocked; Unit getType/getHitPoints/getShields/getPosition, UnitType
// getID/isBuilding, Player getUpgradeLevel, UpgradeTypes::allUpgradeTypes). Tested in CI against
// stand-in types that declare only those members (tests/bwapi/standins); not compiled against
// the real headers here (neither library is in the project).
//
// Ids: BWEM area ids start at 1, staralgo region ids at 0 (region = area id - 1, areas in id order).
// Use `namespace sa = staralgo;` rather than `using namespace` for both (both have a Position).
#pragma once

#include <BWAPI.h>
#include <bwem.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "staralgo/model/region_graph.h"
#include "staralgo/model/upgrades.h"
#include "staralgo/planner/snapshot.h"

namespace staralgo::bwapi {

/// staralgo's region id of a BWEM area.
inline RegionId region_of(const BWEM::Area& area) { return static_cast<RegionId>(area.Id() - 1); }

/// A BWAPI pixel position as staralgo's.
inline Position to_position(const BWAPI::Position& p) { return Position{static_cast<float>(p.x), static_cast<float>(p.y)}; }

/// The region graph of BWEM's map: one region per area (centre: its highest minitile, size: its
/// minitiles × 64 px², its bases with their start flags) and one chokepoint per chokepoint BWEM
/// found between two areas, blocked ones (behind a blocking neutral) left out. A chokepoint's
/// width is the distance between its two ends. `width_px`/`height_px`: the map in pixels
/// (32 × BWAPI's mapWidth()/mapHeight()). Throws staralgo::InvalidArgument when BWEM has no areas.
inline model::RegionGraph region_graph(const BWEM::Map& map, std::string name, int width_px, int height_px) {
  model::RegionGraph::Builder b;
  b.set_map(std::move(name), width_px, height_px);
  for (const BWEM::Area& area : map.Areas()) {
    std::vector<model::Base> bases;
    for (const BWEM::Base& base : area.Bases()) bases.push_back(model::Base{to_position(base.Center()), base.Starting()});
    b.add_region(to_position(BWAPI::Position(area.Top())), static_cast<float>(area.MiniTiles()) * 64.0f, std::move(bases));
  }
  for (const BWEM::Area& area : map.Areas())
    for (const auto& entry : area.ChokePointsByArea()) {
      const BWEM::Area* other = entry.first;
      if (other->Id() < area.Id()) continue;  // each pair of areas once
      for (const BWEM::ChokePoint& cp : *entry.second) {
        if (cp.Blocked()) continue;
        const BWAPI::Position c(cp.Center()), e1(cp.Pos(BWEM::ChokePoint::end1)), e2(cp.Pos(BWEM::ChokePoint::end2));
        const float width = std::hypot(static_cast<float>(e1.x - e2.x), static_cast<float>(e1.y - e2.y));
        b.add_chokepoint(region_of(area), region_of(*other), to_position(c), std::max(width, 8.0f), to_position(e1), to_position(e2));
      }
    }
  return std::move(b).build();
}

/// For Planner::set_region_locator: the area nearest to a pixel position (BWEM's own answer, so
/// units on unwalkable spots or in gaps still get the area a player would name).
inline std::function<RegionId(Position)> region_locator(const BWEM::Map& map) {
  const BWEM::Map* m = &map;
  return [m](Position p) {
    const BWAPI::WalkPosition w(BWAPI::Position(static_cast<int>(p.x), static_cast<int>(p.y)));
    const BWEM::Area* area = m->GetNearestArea(w);
    return area ? region_of(*area) : kNoRegion;
  };
}

/// One unit as the planner sees it: BWAPI type id, current hit points and shields, position.
inline planner::UnitObservation observe(BWAPI::Unit unit) {
  planner::UnitObservation o;
  o.type_id = unit->getType().getID();
  o.count = 1;
  o.hit_points = static_cast<float>(std::max(1, unit->getHitPoints()));
  o.shields = static_cast<float>(std::max(0, unit->getShields()));
  o.position = to_position(unit->getPosition());
  return o;
}

/// A squad as the bot defines it: its units (workers and buildings are the bot's to leave out).
inline planner::SquadObservation squad(int id, const std::vector<BWAPI::Unit>& units) {
  planner::SquadObservation s;
  s.id = id;
  for (BWAPI::Unit u : units) s.units.push_back(observe(u));
  return s;
}

/// A player's upgrade levels, for every upgrade the model knows (matched by BWAPI name).
inline model::Upgrades upgrades_of(BWAPI::Player player) {
  model::Upgrades up;
  for (const BWAPI::UpgradeType& t : BWAPI::UpgradeTypes::allUpgradeTypes())
    if (const auto u = model::upgrade_from_name(t.getName())) {
      const int level = player->getUpgradeLevel(t);
      if (level > 0) up.set(*u, std::min(level, model::upgrade_max_level(*u)));
    }
  return up;
}

/// A snapshot from the bot's squads, its buildings, the enemies it sees and those it remembers
/// (`remembered`: units out of sight, with the frame they were last seen), and both players'
/// upgrades. Enemy workers are left out; the bot decides what its squads are.
inline planner::Snapshot snapshot(int frame, const std::vector<planner::SquadObservation>& squads,
                                  const std::vector<BWAPI::Unit>& own_buildings, const std::vector<BWAPI::Unit>& visible_enemies,
                                  const std::vector<planner::UnitObservation>& remembered, BWAPI::Player self, BWAPI::Player enemy) {
  planner::Snapshot s;
  s.frame = frame;
  s.squads = squads;
  for (BWAPI::Unit b : own_buildings) s.own_buildings.push_back(observe(b));
  for (BWAPI::Unit e : visible_enemies)
    if (!e->getType().isWorker()) s.enemies.push_back(observe(e));
  s.enemies.insert(s.enemies.end(), remembered.begin(), remembered.end());
  s.own_upgrades = upgrades_of(self);
  s.enemy_upgrades = upgrades_of(enemy);
  return s;
}

}  // namespace staralgo::bwapi
