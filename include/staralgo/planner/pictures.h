// Pictures of what the planner decided and how games went, as self-contained SVG (no new
// dependency): a plan on the region map, one game's army values over time with its final
// frame on the map, and a match's score with its interval. Drawn on the region graph alone
// (centres, chokepoints, bases), so they work for any map a bot hands the planner.
#pragma once

#include <string>

#include "staralgo/model/region_graph.h"
#include "staralgo/planner/match.h"
#include "staralgo/planner/plan.h"
#include "staralgo/planner/snapshot.h"

namespace staralgo::planner {

/// The region map with every squad of the snapshot (circle area by hit points, blue) and every
/// enemy it lists (red), and each squad's planned order: an arrow along its path (through the
/// chokepoint) for a move or retreat, a ring for an attack, a square for hold. Elements carry
/// classes ("squad", "enemy", "order-move", "order-attack", "order-hold") for tools and tests.
std::string render_plan_svg(const model::RegionGraph& graph, const Snapshot& snapshot, const Plan& plan);

/// One game (recorded with MatchConfig::timeline): both players' army value over the frames
/// with the fights shaded, and the final frame on the region map. `a`, `b` name the players.
std::string render_game_svg(const model::RegionGraph& graph, const GameRecord& game, const std::string& a, const std::string& b);

/// A match: the running score of A after each game with its Wilson 95 % band, and the final
/// score, Elo and SPRT verdict.
std::string render_match_svg(const MatchResult& result, const std::string& a, const std::string& b);

}  // namespace staralgo::planner
