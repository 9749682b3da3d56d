// Map analysis: a region graph from a walkability grid, in the spirit of BWEM/BWTA.
//
// 1. Blocked specks smaller than `max_speck_cells` count as walkable (doodads); walkable islands
//    smaller than `min_island_cells` are ignored.
// 2. Altitude: chamfer distance (10 per straight step, 14 per diagonal) of every walkable cell to
//    the nearest obstacle or the map edge.
// 3. Watershed: cells in decreasing altitude flood the areas grown from altitude maxima. Where two
//    floods meet, they merge unless both are large, both have a high peak, the meeting point is
//    narrow (altitude < `merge_altitude_ratio` x the lower peak), or (with heights) they lie on
//    different ground levels; otherwise the meeting cell is a frontier.
// 4. Areas still smaller than `min_region_cells` merge into the neighbour they share the longest
//    border with; areas joined by a passage wider than `max_choke_width_px` merge (no chokepoint
//    in open ground). Regions are numbered by centre (x, then y), as the original numbered BWTA's.
// 5. Chokepoints: each connected run of border cells between two regions; its width is twice the
//    largest altitude on it, its ends the two border cells farthest apart.
// 6. Bases: mineral/geyser clusters and start locations, placed in the region they stand in.
// Deterministic (integer arithmetic, fixed orders): the same grid gives byte-identical JSON.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "staralgo/mapping/walk_grid.h"
#include "staralgo/model/region_graph.h"

namespace staralgo::mapping {

struct AnalyzerParams {
  int min_region_cells = 600;        ///< smaller areas merge into a neighbour (walk cells; 600 = 37 build tiles)
  int min_island_cells = 256;        ///< walkable components below this are ignored
  int max_speck_cells = 64;          ///< blocked components below this count as walkable
  int min_peak_altitude = 40;        ///< chamfer units (10 = one cell = 8 px): lower peaks always merge
  float merge_altitude_ratio = 0.75f;///< floods meeting at >= ratio x the lower peak merge
  float max_choke_width_px = 384.0f; ///< regions joined by a wider passage merge (open ground)
  bool split_on_height = true;       ///< floods on different ground levels do not merge
  /// Throws InvalidArgument naming the bad field.
  void validate() const;
};

struct MapAnalysis {
  model::RegionGraph graph;
  int width = 0, height = 0;             ///< walk cells
  std::vector<std::int16_t> cell_region; ///< region of each cell, -1 when none
  std::vector<std::uint16_t> altitude;   ///< chamfer units (10 per cell)
  double elapsed_ms = 0;
  /// The region at a pixel position (nearest labelled cell within 32 cells), or kNoRegion.
  RegionId region_at(Position px) const noexcept;
};

/// Analyses a grid. Throws InvalidArgument when nothing walkable is left (an all-blocked map)
/// and CapacityError when the map would need more than kMaxRegions regions.
MapAnalysis analyze(const WalkGrid& grid, const AnalyzerParams& params = {});

/// An SVG picture: regions in distinct colours, chokepoints with their widths, bases, start
/// locations and region ids.
std::string render_svg(const WalkGrid& grid, const MapAnalysis& analysis);

/// Loads a region graph from a `.map` file (analysing it) or a saved graph `.json`.
model::RegionGraph load_graph(const std::string& path, const AnalyzerParams& params = {});

}  // namespace staralgo::mapping
