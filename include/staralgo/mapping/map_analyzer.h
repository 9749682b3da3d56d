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
//    border with; with `max_choke_width_px` set, areas joined by a wider passage merge (off by
//    default). Regions are numbered by centre (x, then y), as the original numbered BWTA's.
// 5. Bases: mineral/geyser clusters and start locations, placed in the region they stand in.
// 6. Chokepoints: one per passage — the connected runs of border cells between two regions,
//    runs of the same two regions within `choke_merge_cells` joined, runs narrower than
//    `min_choke_width_px` dropped beside a wider one; its width is twice the largest altitude on
//    it, its ends the two border cells farthest apart.
// Deterministic (integer arithmetic, fixed orders): the same grid gives byte-identical JSON.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "staralgo/mapping/walk_grid.h"
#include "staralgo/model/region_graph.h"

namespace staralgo::mapping {

struct AnalyzerParams {
  int min_region_cells = 256;        ///< smaller areas merge into a neighbour (walk cells = minitiles; 256 = 16 build tiles)
  int min_island_cells = 256;        ///< walkable components below this are ignored
  int max_speck_cells = 64;          ///< blocked components below this count as walkable
  int min_peak_altitude = 40;        ///< chamfer units (10 = one cell = 8 px): lower peaks always merge
  float merge_altitude_ratio = 0.9f; ///< floods meeting at >= ratio x the lower peak merge (BWEM's rule of thumb)
  /// Regions joined by a passage at least this wide merge (open ground); 0: never (the default,
  /// as BWEM: open ground is cut where its floods meet, like any other area).
  float max_choke_width_px = 0.0f;
  bool split_on_height = true;       ///< floods on different ground levels do not merge
  /// Border runs between the same two regions closer than this (walk cells) are one passage:
  /// finer regions leave thin slivers beside the main run.
  int choke_merge_cells = 24;
  /// A border run narrower than this is no passage when the same two regions have a wider one
  /// (a diagonal touch of two regions, not a way through).
  float min_choke_width_px = 40.0f;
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
